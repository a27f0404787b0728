"""Fixtures of the capture tests: a few real GRID s1 clips from ../shared, a session cache."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
GRID = REPO.parent / "shared" / "corpora" / "grid-s1"
BUNDLE = REPO.parent / "shared" / "models" / "face_landmarker.task"
# A handful of clips: two commands, a letter spoken as a name ("a" -> EY), a 74-frame original.
CLIPS = ("bbaf2n", "bgaa6n", "lrae3s")


@pytest.fixture(scope="session")
def grid() -> Path:
    if not (GRID / "manifest.csv").is_file() or not BUNDLE.is_file():
        pytest.skip(f"../shared (GRID s1 and face_landmarker.task) is not beside the checkout ({GRID})")
    pytest.importorskip("mediapipe")
    pytest.importorskip("pocketsphinx")
    return GRID


@pytest.fixture(scope="session")
def manifest(grid) -> dict[str, dict]:
    with open(grid / "manifest.csv", newline="") as f:
        return {r["id"]: r for r in csv.DictReader(f)}


@pytest.fixture(scope="session")
def capture_cache(tmp_path_factory) -> Path:
    """One tracking cache for the session: each clip is tracked once."""
    return tmp_path_factory.mktemp("capture-cache")


@pytest.fixture(scope="session")
def mini_grid(grid, manifest, tmp_path_factory) -> Path:
    """A GRID-layout directory of symlinks to CLIPS (the clips themselves stay in ../shared)."""
    root = tmp_path_factory.mktemp("mini-grid")
    (root / "video").mkdir()
    (root / "align").mkdir()
    for cid in CLIPS:
        (root / "video" / f"{cid}.mp4").symlink_to(grid / "video" / f"{cid}.mp4")
        (root / "align" / f"{cid}.align").symlink_to(grid / "align" / f"{cid}.align")
    with open(root / "manifest.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["id", "transcript", "frames", "duration_s", "sha256"])
        for cid in CLIPS:
            r = manifest[cid]
            w.writerow([cid, r["transcript"], r["frames"], r["duration_s"], r["sha256"]])
    return root
