"""Real footage (issue 23): another container (CREMA-D's .flv), numbers in a transcript, a head
turn made by turning a real clip's frames, and two speakers in one folder."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest

from animeme_cli.main import main
from tests.capture.video_tools import reencode, turned

pytestmark = pytest.mark.capture


@pytest.fixture(scope="module")
def crema(grid):
    root = grid.parent / "crema-d-1001"
    if not root.is_dir():
        pytest.skip(f"{root} is not beside the checkout")
    return root


def _damaged(frame, k, n):
    """The head turn, and frames 40-41 of the picture torn (its upper half shifted 30 px)."""
    out = turned(frame, k, n)
    if k in (40, 41):
        out = out.copy()
        out[: out.shape[0] // 2] = np.roll(out[: out.shape[0] // 2], 30, axis=1)
    return out


@pytest.fixture(scope="module")
def folder(crema, grid, tmp_path_factory):
    """Two CREMA-D .flv clips; GRID s1 clips as .mkv with digits, turned (.mp4), turned and torn."""
    src = tmp_path_factory.mktemp("real")
    for stem in ("1001_DFA_NEU_XX", "1001_DFA_SAD_XX"):
        (src / f"{stem}.flv").symlink_to(crema / f"{stem}.flv")
        shutil.copy(crema / f"{stem}.txt", src / f"{stem}.txt")
    video = grid / "video"
    reencode(video / "bbaf2n.mp4", src / "bbaf2n.mkv")
    (src / "bbaf2n.txt").write_text("bin blue at F 2 now.")
    reencode(video / "bgaa6n.mp4", src / "bgaa6n.mp4", transform=turned)
    (src / "bgaa6n.txt").write_text("bin green at a 6 now")
    reencode(video / "lrae3s.mp4", src / "lrae3s.mp4", transform=_damaged)
    (src / "lrae3s.txt").write_text("lay red at e three soon")
    return src


def _ingest(src, out, cache, monkeypatch, *flags) -> dict:
    monkeypatch.setenv("ANIMEME_CACHE_DIR", str(cache))
    assert main(["ingest-video", str(src), "-o", str(out), "--split", "none", *flags]) == 0
    return json.loads((out / "ingest_report.json").read_text())


def test_flv_clips_are_ingested(crema, capture_cache, tmp_path, monkeypatch):
    from model_store.corpus import load_corpus

    src = tmp_path / "crema"
    src.mkdir()
    for f in crema.glob("1001_DFA_[NS]*"):
        (src / f.name).symlink_to(f)
    r = _ingest(src, tmp_path / "c", capture_cache, monkeypatch)
    assert r["ingested"] == 2, r["skipped_clips"]
    u = load_corpus(tmp_path / "c").utterances[0]
    assert u.fps == 29.97
    words = [w for w, _, _ in u.words]
    assert words == ["don't", "forget", "a", "jacket"]


def test_numbers_head_turn_and_two_speakers(folder, capture_cache, tmp_path, monkeypatch):
    from model_store.corpus import load_corpus

    # MediaPipe fits a plausible face even to the torn picture (2.6-3.0 mm there, 0.4-1.2 mm
    # elsewhere): a limit of 2 mm makes it a bad frame to drop
    r = _ingest(folder, tmp_path / "c", capture_cache, monkeypatch, "--max-bad-frame-mm", "2")
    assert r["clips"] == 5
    # the folder's main speaker is GRID s1 (3 clips); CREMA-D's actor is told apart
    assert r["speakers"][0] == {"clips": 3, "ids": ["bbaf2n", "bgaa6n", "lrae3s"], "kept": True}
    assert r["speakers"][1]["clips"] == 2 and not r["speakers"][1]["kept"]
    for stem in ("1001_DFA_NEU_XX", "1001_DFA_SAD_XX"):
        assert r["skipped_clips"][stem].startswith("another speaker: its rest face is")
    assert r["skipped_by_reason"] == {"another speaker": 2}
    # "2" and "6" read as words; the turned clips are kept, the torn frames dropped and named
    utts = {u.id: u for u in load_corpus(tmp_path / "c").utterances}
    assert [w for w, _, _ in utts["bbaf2n"].words] == ["bin", "blue", "at", "f", "two", "now"]
    assert [w for w, _, _ in utts["bgaa6n"].words][4] == "six"
    assert "bgaa6n" not in r["dropped_frames_by_clip"]
    torn = r["dropped_frames_by_clip"]["lrae3s"]
    assert any(a <= 40 <= b for a, b in torn) and sum(b - a + 1 for a, b in torn) <= 5, torn
