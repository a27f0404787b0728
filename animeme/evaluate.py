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

References, reported beside the methods: ``basis`` (the captured frames projected onto the
basis: the floor any synthesis in this basis has) and ``neutral`` (the rest face throughout).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from animeme.avatar import speech_mask
from animeme.errors import InvalidInput
from animeme.phones import BILABIALS
from animeme.basis import Basis, fit_weights
from animeme.corpus import Corpus, Utterance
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
                   progress: Callable[[int, int], None] | None = None) -> dict:
    """Score ``methods`` on every utterance of ``corpus`` (held out from ``model``)."""
    for m in methods:
        if m not in METHODS:
            raise InvalidInput(f"`methods`: {m!r} is not one of {', '.join(METHODS)}")
    _check(model, corpus, allow_train)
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
              "methods": {m: _summarise(per[m], clos[m], model.kind) for m in methods}}
    if references:
        result["references"] = {m: _summarise(per[m], clos[m], model.kind) for m in ("basis", "neutral")}
    return result
