"""Corpora in memory: captured utterances with frames, channels and a phone alignment.

``validate_utterance`` checks one utterance once (fps, frame shape, finite values, phones
that tile the utterance) and names the utterance and the problem. ``model_store.corpus``
reads and writes corpora on disk and validates through here.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import numpy as np

from animeme.errors import CorpusError, InvalidInput
from animeme.phones import normalize_phone

KINDS = ("points", "weights")
# Phones may end up to this long after the last frame (GRID's alignments end at 2.98 s of a
# 75-frame, 3.00 s clip); beyond it the frames are shorter than the alignment.
_END_SLACK_FRAMES = 1.0
_TILE_TOL_S = 1e-4


@dataclass(frozen=True)
class Utterance:
    """One captured utterance.

    Parameters
    ----------
    id : str
    fps : float, frames per second (> 0). Frame k is at time ``k / fps``.
    X : (T, C) float array of channel values.
    phones : list of (phone, start_s, end_s), contiguous, tiling ``[0, end]``.
    """

    id: str
    fps: float
    X: np.ndarray
    phones: list[tuple[str, float, float]]
    transcript: str | None = None
    audio: str | None = None
    words: list[tuple[str, float, float]] = field(default_factory=list)

    @property
    def n_frames(self) -> int:
        return int(self.X.shape[0])

    @property
    def duration(self) -> float:
        return float(self.phones[-1][2]) if self.phones else self.n_frames / self.fps


@dataclass(frozen=True)
class Corpus:
    """Utterances sharing one channel set.

    ``meta`` for points: ``lip_points`` (point indices), ``closure_pair`` ([i, j], the inner
    lip points whose distance is the lip gap), ``units`` ("mm"), ``scale_reference``.
    """

    kind: str
    channels: list[str]
    utterances: list[Utterance]
    meta: dict = field(default_factory=dict)
    channel_set: str = "default"
    synthetic: bool = False

    @property
    def n_channels(self) -> int:
        return len(self.channels)

    @property
    def ids(self) -> list[str]:
        return [u.id for u in self.utterances]

    def subset(self, ids: Iterable[str]) -> "Corpus":
        """The corpus restricted to ``ids`` (kept in corpus order)."""
        keep = set(ids)
        missing = keep - set(self.ids)
        if missing:
            raise CorpusError(f"utterance ids not in the corpus: {sorted(missing)[:10]}")
        utts = [u for u in self.utterances if u.id in keep]
        return Corpus(self.kind, self.channels, utts, self.meta, self.channel_set, self.synthetic)


def validate_utterance(u: Utterance, n_channels: int) -> Utterance:
    """Check one utterance and return it with normalised phones and float64 frames."""
    where = f"utterance {u.id!r}"
    if not isinstance(u.fps, (int, float)) or not math.isfinite(u.fps) or u.fps <= 0:
        raise CorpusError(f"{where}: `fps` must be a positive number, got {u.fps!r}")
    X = np.asarray(u.X, dtype=np.float64)
    if X.ndim != 2 or X.shape[1] != n_channels:
        raise CorpusError(f"{where}: frames must be (T, {n_channels}), got shape {X.shape}")
    if X.shape[0] == 0:
        raise CorpusError(f"{where}: has no frames")
    bad = ~np.isfinite(X)
    if bad.any():
        t = int(np.argwhere(bad)[0][0])
        raise CorpusError(f"{where}: frames contain NaN or inf (first at frame {t})")
    phones = _validate_phones(u.phones, where)
    last_end = phones[-1][2]
    if last_end > (X.shape[0] - 1 + _END_SLACK_FRAMES) / u.fps + _TILE_TOL_S:
        raise CorpusError(
            f"{where}: frames are shorter than the alignment: {X.shape[0]} frames at "
            f"{u.fps:g} fps end at {X.shape[0] / u.fps:.3f} s, phones end at {last_end:.3f} s"
        )
    return Utterance(u.id, float(u.fps), X, phones, u.transcript, u.audio, list(u.words))


def _validate_phones(phones: Sequence, where: str) -> list[tuple[str, float, float]]:
    if not phones:
        raise CorpusError(f"{where}: has no phones")
    out: list[tuple[str, float, float]] = []
    prev_end = 0.0
    for i, item in enumerate(phones):
        try:
            p, s, e = item
            s, e = float(s), float(e)
        except (TypeError, ValueError):
            raise CorpusError(f"{where}: phone {i} must be [phone, start_s, end_s], got {item!r}")
        try:
            ph = normalize_phone(p, field=f"{where} phone {i}")
        except InvalidInput as exc:
            raise CorpusError(str(exc)) from None
        if not (math.isfinite(s) and math.isfinite(e)) or e < s:
            raise CorpusError(f"{where}: phone {i} ({p}) has end {e} before start {s}")
        if i == 0 and s < -_TILE_TOL_S:
            raise CorpusError(f"{where}: phone 0 starts before 0 s ({s})")
        if i > 0 and s < prev_end - _TILE_TOL_S:
            raise CorpusError(
                f"{where}: phones {i - 1} and {i} overlap ({out[-1][0]} ends at {prev_end:.4f} s, "
                f"{ph} starts at {s:.4f} s)"
            )
        if i > 0 and s > prev_end + _TILE_TOL_S:
            raise CorpusError(
                f"{where}: gap between phones {i - 1} and {i} ({prev_end:.4f} s to {s:.4f} s); "
                "phones must tile the utterance (label pauses SP or SIL)"
            )
        s = prev_end if i > 0 else max(s, 0.0)
        out.append((ph, s, e))
        prev_end = e
    return out


def point_channels(n_points: int) -> list[str]:
    """Channel names of a point set: ``p0.x p0.y p0.z p1.x ...``."""
    return [f"p{i}.{a}" for i in range(n_points) for a in "xyz"]
