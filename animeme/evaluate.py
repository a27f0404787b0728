"""Held-out evaluation (METHOD.md, Evaluation).

Point models (millimetres, face frame), per utterance with frames and points pooled:

- ``gamma``  = 100 ||v* - v|| / ||v* - o||, o the centroid of the neutral face (paper Eq. 3);
- ``disp_error`` = 100 ||d* - d|| / ||d*||, d = v - neutral; ``lip_disp_error`` on lip points;
- ``lve_mm`` = mean over frames of the largest lip-point error (mm).

then averaged over utterances. ``closure_rate`` pools P/B/M occurrences over the whole
corpus: of those whose captured inner-lip gap closes below 1.5 mm within the phone, the share
whose synthesis closes below 1.5 mm too. Weight models get ``rmse`` over all channels and
``rmse_speech`` over the speech channels (``animeme.avatar.speech_mask``: the ones phones
drive; the others are held at rest), each pooled per utterance, then averaged. A figure
that does not apply is ``None``.

A points corpus is first put into the model's face frame (``animeme.frame.to_frame``: a
similarity fit of its stable points; a corpus of another face is refused with
``FrameMismatch``), and the result says so under ``frame`` with the fit's residual; a model
without a frame (an older file) scores the corpus as it is (``frame`` None).

References, reported beside the methods: ``basis`` (the captured frames projected onto the
basis: the floor any synthesis in this basis has) and ``neutral`` (the rest face throughout).

``evaluate_contexts`` scores where the context was lost: the per-frame error (points: the
largest lip-point error, mm; weights: the channel RMSE) of each system, averaged over the
frames of the phones whose triphone the model never saw in training, and over the frames of
the phones at each context level the model's cstv used (free text's situation, measured on
captured truth), with each level's share of the phones.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence

import numpy as np

from animeme.avatar import speech_mask
from animeme.errors import InvalidInput
from animeme.animemes import neighbours
from animeme.tables import tri_key
from animeme.phones import BILABIALS, SIL
from animeme.basis import Basis, fit_weights
from animeme.corpus import Corpus, Utterance
from animeme.frame import FrameFit, to_frame
from animeme.model import Model
from animeme.synthesis import METHODS, synthesize

CLOSED_MM = 1.5
FIGURES = ("gamma", "disp_error", "lip_disp_error", "lve_mm", "closure_rate", "rmse", "rmse_speech")


def model_basis(model: Model) -> Basis:
    return Basis(model.x0, model.B, model.lower, model.upper, model.explained)


def _pts(X: np.ndarray) -> np.ndarray:
    return X.reshape(X.shape[0], -1, 3)


def _phone_frames(u: Utterance, s: float, e: float) -> np.ndarray:
    t = np.arange(u.n_frames) / u.fps
    sel = np.flatnonzero((t >= s) & (t < e))
    if sel.size == 0:
        sel = np.array([min(int(round(0.5 * (s + e) * u.fps)), u.n_frames - 1)])
    return sel


def utterance_figures(model: Model, u: Utterance, Y: np.ndarray, meta: dict) -> tuple[dict, list]:
    """Figures of one utterance (captured ``u.X`` vs synthesised channel values ``Y``, (T, C))
    and its closure records."""
    if model.kind == "weights":
        sq = (u.X - Y) ** 2
        return {"rmse": float(np.sqrt(np.mean(sq))),
                "rmse_speech": float(np.sqrt(np.mean(sq[:, speech_mask(model)])))}, []
    P, Q = _pts(u.X), _pts(Y)
    neutral = model.neutral.reshape(-1, 3)
    origin = neutral.mean(axis=0)
    err = np.linalg.norm(P - Q, axis=2)                          # (T, K) per point error
    lips = np.asarray(meta.get("lip_points") or range(P.shape[1]))
    f = {
        "gamma": 100 * np.sqrt((err ** 2).sum()) / np.linalg.norm(P - origin),
        "disp_error": 100 * np.sqrt((err ** 2).sum()) / max(np.linalg.norm(P - neutral), 1e-12),
        "lip_disp_error": 100 * np.sqrt((err[:, lips] ** 2).sum())
        / max(np.linalg.norm(P[:, lips] - neutral[lips]), 1e-12),
        "lve_mm": float(err[:, lips].max(axis=1).mean()),
    }
    closures = []
    pair = meta.get("closure_pair")
    if pair:
        i, j = pair
        gap_true = np.linalg.norm(P[:, i] - P[:, j], axis=1)
        gap_syn = np.linalg.norm(Q[:, i] - Q[:, j], axis=1)
        for ph, s, e in u.phones:
            if ph in BILABIALS:
                fr = _phone_frames(u, s, e)
                if gap_true[fr].min() < CLOSED_MM:
                    closures.append(bool(gap_syn[fr].min() < CLOSED_MM))
    return {k: float(v) for k, v in f.items()}, closures


def _check(model: Model, corpus: Corpus, allow_train: bool) -> None:
    if corpus.kind != model.kind:
        raise InvalidInput(f"corpus channel set {corpus.channel_set!r} is {corpus.kind}, "
                           f"model {model.name!r} is {model.kind}: evaluate against the same kind")
    if tuple(corpus.channels) != tuple(model.channels):
        raise InvalidInput(f"corpus channels ({corpus.n_channels}) differ from the model's "
                           f"({len(model.channels)})")
    if not allow_train:
        seen = sorted(set(corpus.ids) & set(model.train_ids))
        if seen:
            raise InvalidInput(f"{len(seen)} corpus utterances were used to build model "
                               f"{model.name!r} (e.g. {seen[:5]}); evaluation is held out: "
                               "pass allow_train (--allow-train) to score them anyway")


def in_model_frame(model: Model, corpus: Corpus) -> tuple[Corpus, FrameFit | None]:
    """A points ``corpus`` put into ``model``'s face frame and the fit (None: the model has no
    frame, or is a weights model, and the corpus is returned as it is)."""
    if model.kind != "points" or model.frame is None:
        return corpus, None
    return to_frame(corpus, model.frame)


def _summarise(per_utt: list[dict], closures: list[bool], kind: str) -> dict:
    out = {}
    for k in FIGURES:
        vals = [d[k] for d in per_utt if k in d]
        out[k] = float(np.mean(vals)) if vals else None
    out["closure_rate"] = float(np.mean(closures)) if closures else None
    out["closure_n"] = len(closures) if kind == "points" else None
    return out


def evaluate_model(model: Model, corpus: Corpus, methods: Sequence[str] = METHODS,
                   allow_train: bool = False, references: bool = True,
                   progress: Callable[[int, int], None] | None = None,
                   frame_fit: bool = True) -> dict:
    """Score ``methods`` on every utterance of ``corpus`` (held out from ``model``).

    ``frame_fit=False`` scores a points corpus in its own frame, as it is (for comparison
    only: figures of a corpus in another frame measure the frames' difference too).
    """
    for m in methods:
        if m not in METHODS:
            raise InvalidInput(f"`methods`: {m!r} is not one of {', '.join(METHODS)}")
    _check(model, corpus, allow_train)
    corpus, fit = in_model_frame(model, corpus) if frame_fit else (corpus, None)
    meta = {**dict(model.meta), **corpus.meta}
    basis = model_basis(model)
    names = list(methods) + (["basis", "neutral"] if references else [])
    per = {m: [] for m in names}
    clos = {m: [] for m in names}
    for n, u in enumerate(corpus.utterances):
        for m in names:
            if m == "basis":
                Y = model.decode(fit_weights(u.X, basis)[0])
            elif m == "neutral":
                Y = np.broadcast_to(model.neutral, u.X.shape)
            else:
                Y = synthesize(model, u.phones, fps=u.fps, method=m, n_frames=u.n_frames).values
            f, c = utterance_figures(model, u, Y, meta)
            per[m].append(f)
            clos[m] += c
        if progress:
            progress(n + 1, len(corpus.utterances))
    result = {"n_utterances": len(corpus.utterances), "model": model.name, "kind": model.kind,
              "frame": None if fit is None else fit.summary(),
              "methods": {m: _summarise(per[m], clos[m], model.kind) for m in methods}}
    if references:
        result["references"] = {m: _summarise(per[m], clos[m], model.kind) for m in ("basis", "neutral")}
    return result


UNSEEN = "unseen-triphone"   # the group of phones whose triphone never occurred in training


def frame_errors(model: Model, u: Utterance, Y: np.ndarray, meta: dict) -> np.ndarray:
    """(T,) per-frame error of ``Y`` against ``u.X``: points, the largest lip-point error (mm,
    the per-frame term of ``lve_mm``); weights, the RMSE over channels."""
    if model.kind == "weights":
        return np.sqrt(np.mean((u.X - Y) ** 2, axis=1))
    lips = np.asarray(meta.get("lip_points") or range(u.X.shape[1] // 3))
    return np.linalg.norm(_pts(u.X)[:, lips] - _pts(Y)[:, lips], axis=2).max(axis=1)


def _phone_owner(u: Utterance, segments: list[dict]) -> np.ndarray:
    """(T,) per frame: the index of the phone (of ``segments``) whose window holds it, -1 none."""
    t = np.arange(u.n_frames) / u.fps
    owner = np.full(u.n_frames, -1)
    for k, sg in enumerate(segments):
        owner[(t >= sg["start"]) & (t < sg["end"])] = k
    return owner


def evaluate_contexts(systems: Mapping[str, tuple[Model, str]], corpus: Corpus,
                      group_by: Sequence[str], allow_train: bool = False,
                      progress: Callable[[int, int], None] | None = None) -> dict:
    """The usual figures and the per-context frame errors of several systems on ``corpus``.

    Parameters
    ----------
    systems : label -> (model, method); e.g. ``{"cstv": (m, "cstv"), "flat": (m, "flat"),
        "cstv, paper contexts": (m.with_params(...contexts="paper"), "cstv")}``. Every model
        must be held out from ``corpus`` and share one kind and channel set.
    group_by : labels whose synthesis's per-phone context level groups the frames (group
        ``"LABEL: LEVEL"``). The first one's model's training triphones decide which phones
        are ``unseen-triphone`` (all models must share the training utterances for that to
        mean the same for every system).

    Returns
    -------
    ``{"n_utterances", "kind", "systems": {label: figures}, "levels": {label: {level:
    {"phones", "share"}}}, "groups": {group: {"phones", "frames", "error": {label: mean}}}}``:
    figures as ``evaluate_model``'s; levels for every label of ``group_by``; error in mm
    (points: the largest lip error per frame, whose mean over all frames is ``lve_mm``) or
    weight units (weights: RMSE over channels).
    """
    ref_model = systems[group_by[0]][0]
    for model, method in systems.values():
        if method not in METHODS:
            raise InvalidInput(f"`methods`: {method!r} is not one of {', '.join(METHODS)}")
        _check(model, corpus, allow_train)
    meta = {**dict(ref_model.meta), **corpus.meta}
    seen = ref_model.inventories["phones"].triphone.index()
    per = {k: [] for k in systems}
    clos = {k: [] for k in systems}
    sums: dict[str, dict[str, float]] = {}
    frames: dict[str, int] = {}
    phones: dict[str, int] = {}
    levels: dict[str, dict[str, int]] = {k: {} for k in group_by}
    for n, u in enumerate(corpus.utterances):
        syn = {k: synthesize(m, u.phones, fps=u.fps, method=meth, n_frames=u.n_frames)
               for k, (m, meth) in systems.items()}
        segs = syn[group_by[0]].segments
        owner = _phone_owner(u, segs)
        ctx = neighbours([sg["phoneme"] for sg in segs], SIL)
        groups = [[UNSEEN] if tri_key(*c) not in seen else [] for c in ctx]   # per phone
        for label in group_by:
            for g, sg in zip(groups, syn[label].segments):
                g.append(f"{label}: {sg['context']}")
                levels[label][sg["context"]] = levels[label].get(sg["context"], 0) + 1
        err = {k: frame_errors(systems[k][0], u, syn[k].values, meta) for k in systems}
        for k, (m, _) in systems.items():
            f, c = utterance_figures(m, u, syn[k].values, meta)
            per[k].append(f)
            clos[k] += c
        for ph, g in enumerate(groups):
            sel = owner == ph
            nf = int(sel.sum())
            for name in g:
                phones[name] = phones.get(name, 0) + 1
                frames[name] = frames.get(name, 0) + nf
                acc = sums.setdefault(name, dict.fromkeys(systems, 0.0))
                for k in systems:
                    acc[k] += float(err[k][sel].sum())
        if progress:
            progress(n + 1, len(corpus.utterances))
    return {
        "n_utterances": len(corpus.utterances), "kind": ref_model.kind,
        "systems": {k: _summarise(per[k], clos[k], ref_model.kind) for k in systems},
        "levels": {label: {lv: {"phones": c, "share": c / max(sum(lv_counts.values()), 1)}
                           for lv, c in lv_counts.items()} for label, lv_counts in levels.items()},
        "groups": {g: {"phones": phones[g], "frames": frames[g],
                       "error": {k: sums[g][k] / max(frames[g], 1) for k in systems}}
                   for g in sorted(sums)},
    }
