"""Building the core's segments from parsed (label, start, end) triples, validated once."""

from __future__ import annotations

import math

from animeme.errors import InvalidInput
from animeme.segments import Segment


def make_segments(triples: list[tuple[str, float, float]], *, source: str) -> list[Segment]:
    """``Segment`` objects for ``triples``, which must be finite, ordered and non-overlapping.

    Zero-length items are dropped (vendors emit them at word joins); ``source`` names the input
    in error messages.
    """
    out: list[Segment] = []
    prev_end = 0.0
    for k, (label, start, end) in enumerate(triples):
        if not (math.isfinite(start) and math.isfinite(end)):
            raise InvalidInput(f"{source}: item {k} has a non-finite time")
        if end < start:
            raise InvalidInput(f"{source}: item {k} ({label!r}) ends at {end} before it starts at {start}")
        if start < prev_end - 1e-6:
            raise InvalidInput(f"{source}: item {k} ({label!r}) starts at {start}, before the previous item ends ({prev_end})")
        if end - start <= 1e-9:
            continue
        out.append(Segment(label, float(start), float(end)))
        prev_end = end
    if not out:
        raise InvalidInput(f"{source}: no timed units with a positive duration")
    return out
