"""``bench/audio.py validate``: the audio path's choices, on training clips of the committed split.

- recogniser: the phone loop at several language weights, and word decoding with the general
  language model, each scored by the distance (mean over frames of the largest lip-point
  error, mm) of its audio-only animation from the audio+transcript animation of the same clip
  (the best the audio path can do: the forced alignment);
- confidence threshold: each clip aligned to its own transcript and to another clip's (same
  number of words or not); the own-transcript minimum and the wrong-transcript maximum.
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
    from animeme_formats._segments import make_segments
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
                for s in make_segments(phones, source="validate")]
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
