"""Phone alignment: real pocketsphinx on real GRID clips, and the tiling rules."""

from __future__ import annotations

import numpy as np
import pytest

from animeme.phones import PHONE_SET, SIL
from model_store.capture.align import (AlignmentFailed, tile_phones, word_boundary_disagreement)


def _assert_tiles(phones, duration):
    assert phones[0][0] == SIL and phones[-1][0] == SIL
    assert phones[0][1] == 0.0 and phones[-1][2] == pytest.approx(duration)
    for (_, _, e), (_, s, _) in zip(phones, phones[1:]):
        assert s == e
    assert all(e >= s for _, s, e in phones)
    assert {p for p, _, _ in phones} <= PHONE_SET


def test_tile_merges_silences_closes_small_gaps_and_fills_large_ones():
    segs = [("sil", 0.0, 0.3), ("SIL", 0.3, 0.5), ("B", 0.5, 0.6), ("ih1", 0.61, 0.7),
            ("N", 0.9, 1.0), ("sil", 1.0, 1.2)]
    out = tile_phones(segs, 1.5)
    assert [p for p, _, _ in out] == ["SIL", "B", "IH", "SP", "N", "SIL"]
    assert out[1][2] == out[2][1] == pytest.approx(0.605)   # 10 ms gap: closed at its middle
    assert out[3][1:] == (0.7, 0.9)                           # 200 ms gap: a pause
    _assert_tiles(out, 1.5)


def test_tile_adds_edge_silence_and_cuts_to_duration():
    out = tile_phones([("HH", 0.0, 0.2), ("AY", 0.2, 0.8)], 0.5)
    assert [p for p, _, _ in out] == ["SIL", "HH", "AY", "SIL"]
    assert out[0][2] > 0.0 and out[-1][1] < 0.5   # never zero-length edges
    _assert_tiles(out, 0.5)


def test_tile_ends_early_speech_with_silence_instead_of_stretching_it():
    out = tile_phones([("M", 0.3, 0.45), ("AA1", 0.45, 0.9)], 2.0)
    assert out == [("SIL", 0.0, 0.3), ("M", 0.3, 0.45), ("AA", 0.45, 0.9), ("SIL", 0.9, 2.0)]


def test_snap_moves_word_phones_onto_given_boundaries():
    from model_store.capture.align import snap_to_words

    phones = [("SIL", 0.0, 0.5), ("B", 0.5, 0.6), ("IH", 0.6, 0.7), ("N", 0.7, 0.8),
              ("SIL", 0.8, 1.0), ("UW", 1.0, 1.2), ("SIL", 1.2, 2.0)]
    ours = [("bin", 0.5, 0.8), ("two", 1.0, 1.2)]
    given = [("sil", 0.0, 0.4), ("bin", 0.4, 1.0), ("two", 1.0, 1.3), ("sil", 1.3, 2.0)]
    out = snap_to_words(phones, ours, given, 2.0)
    assert [p for p, _, _ in out] == ["SIL", "B", "IH", "N", "UW", "SIL"]
    np.testing.assert_allclose([s for _, s, _ in out], [0.0, 0.4, 0.6, 0.8, 1.0, 1.3])
    assert snap_to_words(phones, ours[:1], given, 2.0) is None


def test_tile_rejects_unknown_phone():
    from animeme.errors import InvalidInput

    with pytest.raises(InvalidInput, match="XX"):
        tile_phones([("XX", 0.0, 0.2)], 0.2)


def test_disagreement_ignores_silence_and_needs_same_words():
    ours = [("bin", 0.5, 0.7), ("blue", 0.7, 0.9)]
    given = [("sil", 0.0, 0.52), ("bin", 0.52, 0.7), ("sp", 0.7, 0.7), ("blue", 0.7, 0.94)]
    assert word_boundary_disagreement(ours, given) == pytest.approx((0.02 + 0.04) / 4)
    assert word_boundary_disagreement(ours[:1], given) is None


@pytest.mark.capture
def test_grid_clips_align_to_tiling_phones_close_to_grid_words(grid, manifest):
    from model_store.capture.align import PhoneAligner, read_audio, read_grid_align

    aligner = PhoneAligner()
    for cid in ("bbaf2n", "bgaa6n", "lrae3s"):
        r = manifest[cid]
        duration = int(r["frames"]) / 25.0
        a = aligner.align(read_audio(grid / "video" / f"{cid}.mp4"), r["transcript"], duration)
        _assert_tiles(a.phones, duration)
        assert [w for w, _, _ in a.words] == r["transcript"].split()
        d = word_boundary_disagreement(a.words, read_grid_align(grid / "align" / f"{cid}.align"))
        assert d is not None and d < 0.06, (cid, d)
    # "a" spoken as a letter name: the grammar pass picks the EY variant
    assert "a(2)" in aligner.align(read_audio(grid / "video" / "bgaa6n.mp4"),
                                   manifest["bgaa6n"]["transcript"], 3.0).pronunciations
    assert [p for p, _, _ in a.phones][:5] == [SIL, "L", "EY", "R", "EH"]   # lrae3s: "lay red"


@pytest.mark.capture
def test_unalignable_input_fails_with_reason_not_crash(grid):
    from model_store.capture.align import PhoneAligner, read_audio

    aligner = PhoneAligner()
    audio = read_audio(grid / "video" / "bbaf2n.mp4")
    with pytest.raises(AlignmentFailed, match="pronouncing dictionary: qxzvrk"):
        aligner.align(audio, "bin blue qxzvrk", 3.0)
    with pytest.raises(AlignmentFailed, match="empty transcript"):
        aligner.align(audio, "  ", 3.0)
    # the decoder is still usable afterwards
    assert aligner.align(audio, "bin blue at f two now", 3.0).words[0][0] == "bin"
