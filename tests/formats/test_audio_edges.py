"""The audio path's pure parts: edge-phone trimming and batch discovery (no decoder needed)."""

from __future__ import annotations

import pytest

from animeme.errors import InvalidInput
from animeme_formats.audio import trim_edges
from animeme_formats.batch import discover_lines


def test_an_initial_plosive_stretched_over_the_room_noise_gives_it_back():
    phones = [("SIL", 0.0, 0.2), ("B", 0.2, 0.9), ("IH", 0.9, 1.0), ("N", 1.0, 1.9), ("SIL", 1.9, 2.5)]
    durations = {"B": (0.07, 0.03, 600), "N": (0.09, 0.04, 1500)}
    got = trim_edges(phones, durations)
    assert got[1] == ("B", pytest.approx(0.9 - 0.16), 0.9)          # mean + 3 std = 0.16 s
    assert got[0] == ("SIL", 0.0, pytest.approx(0.74))
    assert got[3] == ("N", 1.0, pytest.approx(1.21)) and got[4][1] == pytest.approx(1.21)
    assert got[2] == ("IH", 0.9, 1.0)                                  # the inside is untouched


def test_plausible_edges_and_edges_without_silence_stay():
    ok = [("SIL", 0.0, 0.3), ("B", 0.3, 0.37), ("AH", 0.37, 0.5), ("SIL", 0.5, 0.9)]
    assert trim_edges(ok, {}) == ok
    no_sil = [("B", 0.0, 0.8), ("AH", 0.8, 0.9)]                     # nothing to give it to
    assert trim_edges(no_sil, {}) == no_sil


def test_batch_lines_pair_audio_with_its_transcript(tmp_path):
    (tmp_path / "act1").mkdir()
    (tmp_path / "act1" / "a.wav").write_bytes(b"x")
    (tmp_path / "act1" / "a.txt").write_text("hello")
    (tmp_path / "b.mp3").write_bytes(b"x")
    (tmp_path / "notes.md").write_text("not a line")
    (tmp_path / "__MACOSX").mkdir()
    (tmp_path / "__MACOSX" / "c.wav").write_bytes(b"x")
    lines = discover_lines(tmp_path)
    assert [(x.name, x.transcript is not None) for x in lines] == [("act1/a", True), ("b", False)]
    (tmp_path / "b.wav").write_bytes(b"x")
    with pytest.raises(InvalidInput, match="two audio files for the line 'b'"):
        discover_lines(tmp_path)


def test_a_folder_without_lines_is_refused(tmp_path):
    with pytest.raises(InvalidInput, match="no voice lines"):
        discover_lines(tmp_path)
