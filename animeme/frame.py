"""The face frame of a points model, and putting a corpus of the same face into it.

Each ingest computes its own neutral template (generalised Procrustes over its clips' rest
faces, docs/capture.md) and head-aligns every frame onto it, so every corpus lands in its own
*face frame*: the same speaker captured twice comes out a few degrees and millimetres apart.
A ``Frame`` is that frame: the neutral ``template`` (K, 3) in mm and the ``stable`` points
(indices) head alignment fits on. A points model keeps the frame of its training corpus
(``Model.frame``); ``fit_frame`` puts another corpus into it by one similarity transform
(rotation, translation, uniform scale: Umeyama 1991) of its stable points onto the model's.

The fit's residual (RMS distance over the stable points after the fit, mm) tells a corpus of
the same face from another face; above ``MAX_RESIDUAL_MM`` the corpus is refused with
``FrameMismatch`` naming both figures. docs/capture.md ("One face frame") gives the
measurement the limit comes from.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace

import numpy as np

from animeme.corpus import Corpus
from animeme.errors import CorpusError, FrameMismatch
from animeme.phones import SIL

# Stable-point residual above which a corpus is another face. GRID s1 templates made from a
# single clip reach 1.33 mm (from 5 clips 0.49 mm); MediaPipe's canonical face sits 3.6 mm
# from s1's, a face 5 % wider and 5 % shorter 1.95 mm (docs/capture.md, "One face frame").
MAX_RESIDUAL_MM = 1.5


@dataclass(frozen=True)
class Frame:
    """A face frame: the neutral ``template`` (K, 3) in mm and the ``stable`` point indices."""

    template: np.ndarray
    stable: tuple[int, ...]

    @property
    def n_points(self) -> int:
        return int(self.template.shape[0])

    def to_meta(self) -> dict:
        """JSON form for a corpus channel set's meta (exact: JSON floats round-trip)."""
        return {"stable_points": [int(i) for i in self.stable],
                "template": np.asarray(self.template, np.float64).tolist()}

    @classmethod
    def from_meta(cls, meta: Mapping, where: str = "corpus meta") -> "Frame":
        """The ``frame`` entry of a channel set's meta; CorpusError naming what is wrong."""
        try:
            T = np.asarray(meta["template"], dtype=np.float64)
            stable = tuple(int(i) for i in meta["stable_points"])
        except (KeyError, TypeError, ValueError) as exc:
            raise CorpusError(f"{where}: `frame` needs `template` [[x, y, z], ...] and "
                              f"`stable_points` [i, ...] ({exc})") from None
        return check_frame(T, stable, where)


def check_frame(template: np.ndarray, stable: Sequence[int], where: str) -> Frame:
    """A validated Frame: a finite (K, 3) template and >= 3 distinct stable indices < K."""
    T = np.asarray(template, dtype=np.float64)
    if T.ndim != 2 or T.shape[1] != 3 or not np.isfinite(T).all():
        raise CorpusError(f"{where}: frame `template` must be finite (K, 3), got shape {T.shape}")
    stable = tuple(int(i) for i in stable)
    if len(set(stable)) < 3 or min(stable) < 0 or max(stable) >= T.shape[0]:
        raise CorpusError(f"{where}: frame `stable_points` must be >= 3 distinct indices "
                          f"below {T.shape[0]}, got {list(stable)[:20]}")
    return Frame(T, stable)


def similarity_fit(A: np.ndarray, B: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
    """Least-squares ``s, R, t`` with ``s * A @ R.T + t ~ B`` (Umeyama), proper rotation.

    A, B : (K, 3) corresponding points. Returns s (float), R (3, 3), t (3,).
    """
    ma, mb = A.mean(0), B.mean(0)
    A0, B0 = A - ma, B - mb
    U, S, Vt = np.linalg.svd(B0.T @ A0)
    d = np.sign(np.linalg.det(U @ Vt))
    D = np.array([1.0, 1.0, d])
    R = (U * D) @ Vt
    s = float((S * D).sum() / (A0 ** 2).sum())
    return s, R, mb - s * ma @ R.T


@dataclass(frozen=True)
class FrameFit:
    """The similarity transform ``x -> scale * x @ R.T + t`` from a corpus's frame into a
    model's, with its stable-point residual (mm) and the limit it was held to."""

    scale: float
    R: np.ndarray
    t: np.ndarray
    residual_mm: float
    limit_mm: float
    source: str                 # what the corpus side was: its frame template or its rest face

    @property
    def rotation_deg(self) -> float:
        return float(np.degrees(np.arccos(np.clip((np.trace(self.R) - 1) / 2, -1.0, 1.0))))

    def apply(self, X: np.ndarray) -> np.ndarray:
        """(T, 3K) point frames in the corpus's frame -> the same in the model's."""
        P = X.reshape(X.shape[0], -1, 3)
        return (self.scale * P @ self.R.T + self.t).reshape(X.shape)

    def summary(self) -> dict:
        return {"aligned": True, "source": self.source,
                "residual_mm": round(self.residual_mm, 4), "limit_mm": self.limit_mm,
                "rotation_deg": round(self.rotation_deg, 3), "scale": round(self.scale, 5),
                "translation_mm": round(float(np.linalg.norm(self.t)), 3)}


def fit_frame(shape: np.ndarray, frame: Frame, source: str = "frame template",
              limit_mm: float = MAX_RESIDUAL_MM, what: str = "corpus") -> FrameFit:
    """Fit ``shape`` (K, 3), a corpus's neutral face, onto ``frame`` by its stable points.

    Raises FrameMismatch (naming the residual and the limit) when the residual says that
    ``shape`` is another face or another point layout.
    """
    if shape.shape != frame.template.shape:
        raise FrameMismatch(f"{what} has {shape.shape[0]} points, the model's face frame "
                            f"{frame.n_points}: another landmark layout", float("inf"), limit_mm)
    idx = list(frame.stable)
    s, R, t = similarity_fit(shape[idx], frame.template[idx])
    moved = s * shape[idx] @ R.T + t
    residual = float(np.sqrt(((moved - frame.template[idx]) ** 2).sum(-1).mean()))
    if not residual <= limit_mm:
        raise FrameMismatch(
            f"{what} does not fit the model's face frame: stable-point residual "
            f"{residual:.2f} mm after a similarity fit (limit {limit_mm:g} mm); it is another "
            "face or another landmark layout, not new takes of the model's speaker",
            residual, limit_mm)
    return FrameFit(s, R, t, residual, limit_mm, source)


def rest_face(corpus: Corpus) -> np.ndarray:
    """The corpus's rest face (C,): mean of the frames inside SIL segments (all frames if
    there are none), as ``Model.neutral`` is made."""
    rows = []
    for u in corpus.utterances:
        t = np.arange(u.n_frames) / u.fps
        sel = np.zeros(u.n_frames, bool)
        for p, s, e in u.phones:
            if p == SIL:
                sel |= (t >= s) & (t < e)
        if sel.any():
            rows.append(u.X[sel])
    if not rows:
        return np.concatenate([u.X for u in corpus.utterances]).mean(axis=0)
    return np.concatenate(rows).mean(axis=0)


def corpus_frame(corpus: Corpus) -> Frame | None:
    """The frame a points corpus was written in (its meta's ``frame``), or None."""
    meta = corpus.meta.get("frame")
    return None if meta is None else Frame.from_meta(meta, f"channel set {corpus.channel_set!r}")


def to_frame(corpus: Corpus, frame: Frame, limit_mm: float = MAX_RESIDUAL_MM) -> tuple[Corpus, FrameFit]:
    """``corpus`` (points) moved into ``frame``, and the fit that moved it.

    The corpus side is its own frame template when its meta has one, else its rest face. A
    corpus already in ``frame`` (the same template) is returned as it is.
    """
    own = corpus_frame(corpus)
    if own is not None and own.template.shape == frame.template.shape \
            and np.array_equal(own.template, frame.template):
        eye = FrameFit(1.0, np.eye(3), np.zeros(3), 0.0, limit_mm, "frame template (the model's own)")
        return corpus, eye
    if own is not None:
        fit = fit_frame(own.template, frame, "frame template", limit_mm)
    else:
        fit = fit_frame(rest_face(corpus).reshape(-1, 3), frame, "rest face", limit_mm)
    utts = [replace(u, X=fit.apply(u.X)) for u in corpus.utterances]
    meta = {**corpus.meta, "frame": frame.to_meta()}
    return Corpus(corpus.kind, corpus.channels, utts, meta, corpus.channel_set, corpus.synthetic), fit
