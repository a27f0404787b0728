"""Timed units, validated once here: the CLI's P.json and the API's `phonemes`
(:func:`parse_phonemes`) and the triples of timing files, text and audio
(:func:`segments_from_triples`) go through the one check, :func:`validate_timed`."""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from animeme.errors import InvalidInput
from animeme.phones import normalize_phone

OVERLAP_TOL_S = 1e-6


@dataclass(frozen=True)
class Segment:
    phoneme: str
    start: float
    end: float

    @property
    def duration(self) -> float:
        return self.end - self.start


def _number(v, field: str) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise InvalidInput(f"`{field}` must be a number of seconds, got {v!r}")
    if not math.isfinite(v) or v < 0:
        raise InvalidInput(f"`{field}` must be a finite number >= 0, got {v!r}")
    return float(v)


def parse_phonemes(obj, *, normalize: bool = True, field: str = "phonemes") -> list[Segment]:
    """Validate ``{"phonemes": [{"phoneme", "start", "end"}, ...]}`` (or the bare list).

    Phones are ARPAbet (stress digits dropped, case-insensitive) plus SIL/SP unless
    ``normalize`` is False (viseme labels, checked later against the model's inventory).
    Items must be sorted by start and must not overlap; gaps are allowed (synthesis fills
    them with silence). Every error names the item and the field.
    """
    items = obj.get(field) if isinstance(obj, dict) else obj
    if isinstance(obj, dict) and field not in obj:
        raise InvalidInput(f"`{field}` is required: a list of {{\"phoneme\", \"start\", \"end\"}}")
    if not isinstance(items, Sequence) or isinstance(items, (str, bytes)):
        raise InvalidInput(f"`{field}` must be a list of {{\"phoneme\", \"start\", \"end\"}} objects")
    if not items:
        raise InvalidInput(f"`{field}` must not be empty")
    return validate_timed((_item(it, f"{field}[{i}]", normalize) for i, it in enumerate(items)),
                          field=field)


def segments_from_triples(triples: Iterable[tuple[str, float, float]], *,
                          source: str) -> list[Segment]:
    """``Segment`` objects for the (label, start_s, end_s) triples a parser or engine made.

    The same checks as :func:`parse_phonemes` (``source`` names the input in errors); the
    zero-length items vendors emit at word joins are dropped.
    """
    return validate_timed(((label, float(s), float(e)) for label, s, e in triples),
                          field=source, drop_empty=True)


def _item(it, where: str, normalize: bool) -> tuple[str, object, object]:
    """One ``{"phoneme", "start", "end"}`` object -> (phone, raw start, raw end)."""
    if not isinstance(it, dict):
        raise InvalidInput(f"`{where}` must be an object with phoneme, start, end; got {it!r}")
    for key in ("phoneme", "start", "end"):
        if key not in it:
            raise InvalidInput(f"`{where}.{key}` is required")
    ph = it["phoneme"]
    if normalize:
        ph = normalize_phone(ph, field=f"{where}.phoneme")
    elif not isinstance(ph, str) or not ph:
        raise InvalidInput(f"`{where}.phoneme` must be a non-empty string, got {ph!r}")
    return ph, it["start"], it["end"]


def validate_timed(items: Iterable[tuple[str, object, object]], *, field: str,
                   drop_empty: bool = False) -> list[Segment]:
    """The one check of timed units: times finite and >= 0, each item forward, sorted by
    start and not overlapping (within ``OVERLAP_TOL_S``), at least one kept.

    Parameters
    ----------
    items : (label, start_s, end_s) triples, in order
    field : what the error messages name (``phonemes``, a timing format, ``audio``, ...)
    drop_empty : leave out items of zero length (they still must be in order)
    """
    out: list[Segment] = []
    for i, (ph, start, end) in enumerate(items):
        where = f"{field}[{i}]"
        s, e = _number(start, f"{where}.start"), _number(end, f"{where}.end")
        if e < s:
            raise InvalidInput(f"`{where}` is reversed: end {e} is before start {s}")
        if out and s < out[-1].start:
            raise InvalidInput(f"`{field}` must be sorted by start time; item {i} starts before item {i - 1}")
        if out and s < out[-1].end - OVERLAP_TOL_S:
            raise InvalidInput(f"`{field}` items {i - 1} and {i} overlap: item {i - 1} ends at "
                               f"{out[-1].end} s, item {i} starts at {s} s")
        if not (drop_empty and e - s <= 1e-9):
            out.append(Segment(ph, s, e))
    if not out:
        raise InvalidInput(f"`{field}` has no timed units with a positive duration")
    return out
