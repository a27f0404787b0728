"""``bench/audio.py validate``: the audio path's choices, on training clips of the committed split.

- recogniser: the phone loop at several language weights, and word decoding with the general
  language model, each scored by the distance (mean over frames of the largest lip-point
  error, mm) of its audio-only animation from the audio+transcript animation of the same clip
  (the best the audio path can do: the forced alignment);
- confidence threshold: each clip aligned to its own transcript and to another clip's (same
  number of words or not); the own-transcript minimum and the wrong-transcript maximum;
- ``--part rhubarb``: the Rhubarb inventory (phone map or Rhubarb's rules) and a cue shift
  (``validate_rhubarb``); ``--part rhubarb-sim``: how close the simulated rules come to
  Rhubarb's own cues on the held-out clips (a diagnostic; nothing is chosen on it).

Only ``validate_rhubarb`` scores captured points: it puts the training corpus into the
committed model's face frame first, as ``animeme evaluate`` does (a no-op for the corpus the
model was built from); the others compare animations with animations, or cues with cues.
"""

from __future__ import annotations

import csv
import dataclasses
import json
import random
import statistics
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
WEIGHTS = (2.0, 4.0, 6.0, 8.0, 12.0)


def validate(args) -> dict:
    import animeme_audio.align as A
    from animeme.synthesis import synthesize
    from animeme.visemes import substitute
    from animeme_audio.decode import decode_audio
    from animeme.segments import segments_from_triples
    from model_store.format import load_model

    split = json.loads((REPO / "model_store/models/grid-s1-split.json").read_text())
    held = set(split["heldout"])
    rows = {r["id"]: r["transcript"] for r in csv.DictReader(open(Path(args.video).parent / "manifest.csv"))}
    ids = random.Random(13).sample(sorted(i for i in rows if i not in held), args.clips)
    model = load_model(args.model)
    lips = np.asarray(model.meta["lip_points"])
    units = set(model.phones)

    def lip_curves(phones, n):
        segs = [dataclasses.replace(s, phoneme=substitute(s.phoneme, units))
                for s in segments_from_triples(phones, source="validate")]
        return synthesize(model, segs, fps=25, n_frames=n).values.reshape(n, -1, 3)[:, lips]

    al = A.PhoneAligner()
    variants = [("phones", w) for w in WEIGHTS] + [("words", None)]
    if args.part == "confidence":
        variants = []
    dist = {v: [] for v in variants}
    secs = {v: 0.0 for v in variants}
    own, other = [], []
    for k, cid in enumerate(ids):
        x = decode_audio(Path(args.video) / f"{cid}.mp4")
        dur, n = len(x) / 16000, int(round(len(x) / 16000 * 25))
        ref = al.align(x, rows[cid], dur, confidence=True)
        own.append(ref.confidence)
        try:
            other.append(al.align(x, rows[ids[(k + 1) % len(ids)]], dur, confidence=True).confidence)
        except A.AlignmentFailed:
            other.append(0.0)
        target = lip_curves(ref.phones, n) if variants else None
        for how, w in variants:
            if w is not None:
                A.PHONE_LM_WEIGHT, al._rec = w, None
            t0 = time.perf_counter()
            try:
                phones = al.recognize(x, dur, how).phones
            except A.AlignmentFailed:
                phones = [("SIL", 0.0, dur)]
            secs[(how, w)] += (time.perf_counter() - t0) / dur
            got = lip_curves(phones, n)
            dist[(how, w)].append(float(np.linalg.norm(got - target, axis=2).max(axis=1).mean()))
    own_sorted = sorted(own)
    return {"clips": len(ids), "weight_in_use": A.PHONE_LM_WEIGHT,
            "confidence_own_lowest": [round(c, 4) for c in own_sorted[:5]],
            "confidence_other_highest": [round(c, 4) for c in sorted(other)[-5:]],
            "recogniser_mm": {f"{h}" + (f" lw={w:g}" if w else ""): round(statistics.mean(d), 3)
                              for (h, w), d in dist.items()},
            "recogniser_rtf": {f"{h}" + (f" lw={w:g}" if w else ""): round(secs[(h, w)] / len(ids), 3)
                               for (h, w) in variants},
            "confidence_own_min": round(min(own), 4), "confidence_own_p05": round(float(np.quantile(own, 0.05)), 4),
            "confidence_other_max": round(max(other), 4),
            "other_failed": sum(c == 0.0 for c in other)}


SHIFTS_S = (-0.06, -0.04, -0.02, 0.0, 0.02, 0.04, 0.06)


def shift_cues(cues, delta: float, shapes: str | None = None):
    """``(shape, start, end)`` cues with the edges of the cues whose shape is in ``shapes``
    (every cue: None) moved by ``delta`` s (> 0: later), kept in order, empty cues dropped."""
    edges = [c[1] for c in cues] + [cues[-1][2]]
    moved = list(edges)
    for k, (shape, _, _) in enumerate(cues):
        if shapes is None or shape in shapes:
            moved[k], moved[k + 1] = edges[k] + delta, edges[k + 1] + delta
    moved[0], moved[-1] = edges[0], edges[-1]
    for k in range(1, len(moved)):          # a moved edge never passes its neighbours
        moved[k] = min(max(moved[k], moved[k - 1]), moved[-1])
    return [(c[0], a, b) for c, a, b in zip(cues, moved[:-1], moved[1:]) if b > a]


def validate_rhubarb(args) -> dict:
    """The Rhubarb inventory and a cue shift, on the tuning's own validation utterances of the
    training corpus (``animeme.folds._split``: 15 %, seed 0).

    Rhubarb's output exists only for held-out clips, so the validation input is Rhubarb's
    rules simulated on each validation utterance's aligned phones (``animeme.rhubarb``). Two
    inventories, each learned from the other 85 % with the committed model's parameters: the
    phone -> shape map (``animeme.visemes.RHUBARB``, what models before this one hold) and
    the corpus labelled by Rhubarb's rules; each scored (cstv, ``animeme evaluate``'s
    figures, in the committed model's face frame) with the cues as given and shifted by ``SHIFTS_S`` (every cue, or the A cues only).
    """
    from animeme.assemble import assemble, prepare
    from animeme.evaluate import _summarise, in_model_frame, utterance_figures
    from animeme.rhubarb import rhubarb_cues
    from animeme.synthesis import synthesize
    from animeme.folds import _split
    from animeme.visemes import RHUBARB
    from model_store.corpus import load_corpus
    from model_store.format import load_model

    base = load_model(args.model)
    corpus = in_model_frame(base, load_corpus(args.train, kind=base.kind))[0]
    t0 = time.perf_counter()
    prep = prepare(corpus)
    fit, val = _split(len(prep.W), 0.15, 0)
    models = {"phone map": assemble(prep, base.params, subset=fit,
                                    label_maps={"visemes:rhubarb": lambda p: RHUBARB.get(p, p)}),
              "rules": assemble(prep, base.params, subset=fit)}
    meta = {**dict(base.meta), **corpus.meta}
    variants = [(None, 0.0)] + [(sel, d) for sel in (None, "A") for d in SHIFTS_S if d != 0.0]
    per = {(m, sel, d): ([], []) for m in models for sel, d in variants}
    for i in val:
        u = corpus.utterances[i]
        cues = [(shape, s, e) for shape, s, e, _ in rhubarb_cues(u.phones)]
        for name, model in models.items():
            for sel, d in variants:
                Y = synthesize(model, shift_cues(cues, d, sel), fps=u.fps, method="cstv",
                               n_frames=u.n_frames, inventory="visemes:rhubarb").values
                f, c = utterance_figures(model, u, Y, meta)
                per[(name, sel, d)][0].append(f)
                per[(name, sel, d)][1].extend(c)
    rows = {}
    for (name, sel, d), (figs, clos) in per.items():
        s = _summarise(figs, clos, base.kind)
        rows[f"{name} | {'all' if sel is None else sel} {1000 * d:+.0f} ms"] = {
            k: round(s[k], 4) for k in ("gamma", "lip_disp_error", "lve_mm", "closure_rate")}
    return {"val_utterances": len(val), "fit_utterances": len(fit),
            "seconds": round(time.perf_counter() - t0, 1), "rows": rows}


def simulated_vs_peer(args) -> dict:
    """A diagnostic, not a choice: how close Rhubarb's rules simulated on the held-out clips'
    aligned phones (``animeme.rhubarb``) come to Rhubarb 1.14's own cues for those clips
    (``--rhubarb``, with the dialog file): the share of 10 ms frames with the same shape (and
    the same for the phone -> shape map ``animeme.visemes.RHUBARB``), and the median offset of each real A cue's start from the nearest simulated A start."""
    from animeme.rhubarb import rhubarb_cues
    from animeme_formats.timings import read_timings
    from model_store.corpus import load_corpus

    from animeme.visemes import RHUBARB

    corpus = load_corpus(args.heldout, kind="points")
    same = mapped = total = 0
    offsets = []
    for u in corpus.utterances:
        sim = [(c[0], c[1], c[2]) for c in rhubarb_cues(u.phones)]
        by_map = [(RHUBARB[p], s, e) for p, s, e in u.phones]
        peer = [(c.phoneme, c.start, c.end) for c in
                read_timings(Path(args.rhubarb) / "dialog" / f"{u.id}.json", "rhubarb")[0]]
        t = np.arange(0.005, min(sim[-1][2], peer[-1][2]), 0.01)
        a, m, b = (np.array([c[0] for c in cues])[np.searchsorted([c[1] for c in cues], t, "right") - 1]
                   for cues in (sim, by_map, peer))
        same, mapped, total = same + int((a == b).sum()), mapped + int((m == b).sum()), total + len(t)
        sim_a = np.array([c[1] for c in sim if c[0] == "A"])
        offsets += [c[1] - sim_a[np.argmin(abs(sim_a - c[1]))] for c in peer if c[0] == "A" and sim_a.size]
    return {"utterances": len(corpus.utterances), "frame_agreement": round(same / total, 4),
            "frame_agreement_phone_map": round(mapped / total, 4),
            "A_start_offset_median_s": round(float(np.median(offsets)), 3),
            "A_start_offset_iqr_s": [round(float(q), 3) for q in np.quantile(offsets, [0.25, 0.75])],
            "A_cues": len(offsets)}
