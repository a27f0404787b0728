"""The one segment validator (``animeme.segments``): timing files, text and audio triples go
through the same checks as the API's ``phonemes``."""

from __future__ import annotations

import pytest

from animeme.errors import InvalidInput
from animeme.segments import Segment, parse_phonemes, segments_from_triples


def test_triples_drop_zero_length_items_and_keep_the_rest_exactly():
    got = segments_from_triples([("SIL", 0.0, 0.1), ("B", 0.1, 0.1), ("AA", 0.1, 0.25)],
                                source="espeak-ng")
    assert got == [Segment("SIL", 0.0, 0.1), Segment("AA", 0.1, 0.25)]


@pytest.mark.parametrize("triples,match", [
    ([("B", 0.0, 0.2), ("AA", 0.1, 0.3)], r"`polly` items 0 and 1 overlap"),
    ([("B", 0.2, 0.1)], r"`polly\[0\]` is reversed"),
    ([("B", 0.0, float("nan"))], r"`polly\[0\].end` must be a finite number"),
    ([("B", 0.1, 0.1)], r"`polly` has no timed units with a positive duration"),
    ([("B", 0.0, 0.1), ("M", 0.05, 0.05)], r"`polly` items 0 and 1 overlap"),  # dropped, still checked
])
def test_triples_are_checked_with_the_source_named(triples, match):
    with pytest.raises(InvalidInput, match=match):
        segments_from_triples(triples, source="polly")


def test_both_entries_give_the_same_segments_for_the_same_units():
    items = [{"phoneme": "B", "start": 0.0, "end": 0.1}, {"phoneme": "AA", "start": 0.1, "end": 0.3}]
    assert parse_phonemes(items) == segments_from_triples([("B", 0.0, 0.1), ("AA", 0.1, 0.3)],
                                                          source="phonemes")


def test_the_old_formats_path_is_the_core_validator():
    from animeme_formats._segments import make_segments

    assert make_segments is segments_from_triples
