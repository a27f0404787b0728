"""Capture's alignment: ``animeme_audio`` aligns; here are GRID's word alignments and the
cross-check against them.

Given word alignments (GRID's ``.align``) are the cross-check: ``word_boundary_disagreement``
is the mean absolute difference of word starts and ends, and an utterance whose disagreement
exceeds a bound is rejected by the caller (``ingest``) rather than trusted.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from animeme.errors import AnimemeError, CaptureError
from animeme.phones import SIL, SP
from animeme_audio.align import (SAMPLE_RATE, AlignmentFailed, Alignment, PhoneAligner,  # noqa: F401
                                 normalize_words, tile_phones)


def read_audio(path: str | os.PathLike, rate: int = SAMPLE_RATE, start_at: float | None = None) -> np.ndarray:
    """``animeme_audio.decode.decode_audio`` of a clip; a failure is a CaptureError naming it."""
    from animeme_audio.decode import decode_audio

    try:
        return decode_audio(path, rate, start_at=start_at, what=str(path))
    except AnimemeError as exc:
        raise CaptureError(str(exc)) from None


def read_grid_align(path: str | os.PathLike) -> list[tuple[str, float, float]]:
    """GRID ``.align`` lines ``start end word`` (1/25000 s) -> ``[(word, start_s, end_s)]``."""
    out = []
    for line in Path(path).read_text().splitlines():
        parts = line.split()
        if len(parts) == 3:
            out.append((parts[2], int(parts[0]) / 25000.0, int(parts[1]) / 25000.0))
    return out




def word_boundary_disagreement(ours: list[tuple[str, float, float]],
                               given: list[tuple[str, float, float]]) -> float | None:
    """Mean |difference| in seconds of word starts and ends between ``ours`` and ``given``.

    Silence entries (``sil``, ``sp``) of ``given`` are ignored; returns None when the word
    sequences differ (then they cannot be compared boundary by boundary).
    """
    g = [(w.lower(), s, e) for w, s, e in given if w.lower() not in ("sil", "sp", "<sil>")]
    if [w for w, _, _ in ours] != [w for w, _, _ in g]:
        return None
    if not g:
        return None
    d = [abs(a[1] - b[1]) for a, b in zip(ours, g)] + [abs(a[2] - b[2]) for a, b in zip(ours, g)]
    return float(np.mean(d))


def snap_to_words(phones: list[tuple[str, float, float]], ours: list[tuple[str, float, float]],
                  given: list[tuple[str, float, float]], duration: float) -> list[tuple[str, float, float]] | None:
    """Move each word's phones onto the given word boundaries (linear map per word).

    The phone sequence inside a word stays pocketsphinx's; the word's start and end become
    the given alignment's, and what lies between given words becomes a pause. Returns None
    when the word sequences differ.
    """
    g = [(w.lower(), s, e) for w, s, e in given if w.lower() not in ("sil", "sp", "<sil>")]
    if [w for w, _, _ in ours] != [w for w, _, _ in g]:
        return None
    out: list[tuple[str, float, float]] = []
    for (_, a, b), (_, s, e) in zip(ours, g):
        scale = (e - s) / (b - a) if b > a else 0.0
        inside = [(p, ps, pe) for p, ps, pe in phones if ps >= a - 1e-6 and pe <= b + 1e-6
                  and p not in (SIL, SP)]
        out.extend((p, s + (ps - a) * scale, s + (pe - a) * scale) for p, ps, pe in inside)
    return tile_phones(out, duration, max_close_s=0.0)
