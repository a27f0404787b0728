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
def grid_subset(grid, manifest):
    """Make a GRID-layout directory of symlinks to some clips (the clips stay in ../shared):
    ``grid_subset(root, ids, columns)`` writes ``root/video``, ``root/align`` and a
    ``manifest.csv`` of the given manifest columns (``id`` first), and returns ``root``."""

    def make(root: Path, ids, columns) -> Path:
        (root / "video").mkdir()
        (root / "align").mkdir()
        for cid in ids:
            (root / "video" / f"{cid}.mp4").symlink_to(grid / "video" / f"{cid}.mp4")
            (root / "align" / f"{cid}.align").symlink_to(grid / "align" / f"{cid}.align")
        with open(root / "manifest.csv", "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["id", *columns])
            for cid in ids:
                w.writerow([cid, *(manifest[cid][c] for c in columns)])
        return root

    return make


@pytest.fixture(scope="session")
def mini_grid(grid_subset, tmp_path_factory) -> Path:
    """A GRID-layout directory of symlinks to CLIPS (the clips themselves stay in ../shared)."""
    return grid_subset(tmp_path_factory.mktemp("mini-grid"), CLIPS,
                       ("transcript", "frames", "duration_s", "sha256"))
