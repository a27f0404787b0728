"""``ingest-video`` discovery: the clips of a directory, their transcripts and word alignments."""

from __future__ import annotations

import csv
import os
from dataclasses import dataclass
from pathlib import Path

from animeme.errors import CaptureError

# Containers PyAV (FFmpeg) decodes that cameras, TV and corpora use; matched case-insensitively.
VIDEO_SUFFIXES = (".mp4", ".m4v", ".mov", ".qt", ".mkv", ".webm", ".avi", ".flv", ".f4v", ".mpg",
                  ".mpeg", ".m2v", ".vob", ".ts", ".mts", ".m2ts", ".3gp", ".3g2", ".wmv", ".asf",
                  ".ogv", ".ogg", ".mxf", ".dv", ".y4m", ".nut")


@dataclass(frozen=True)
class Clip:
    id: str
    video: str
    transcript: str | None
    words: str | None = None      # path of a GRID-style .align word alignment
    sha256: str | None = None



def discover_clips(root: str | os.PathLike) -> list[Clip]:
    """Clips of ``root``: GRID layout (``manifest.csv``, ``video/``, ``align/``) or video files
    (any of ``VIDEO_SUFFIXES``: ``ID.mp4``, ``ID.flv``, ``ID.mkv`` ...) with ``ID.txt``
    transcripts (and optional ``ID.align``) side by side.

    Raises CaptureError if the directory holds no videos.
    """
    root = Path(root)
    if not root.is_dir():
        raise CaptureError(f"{root} is not a directory")
    vdir = root / "video" if (root / "video").is_dir() else root
    adir = root / "align" if (root / "align").is_dir() else vdir
    manifest = _read_manifest(root / "manifest.csv")
    clips = []
    for video in video_files(vdir):
        cid = video.stem
        row = manifest.get(cid, {})
        txt = row.get("transcript")
        if txt is None and (vdir / f"{cid}.txt").is_file():
            txt = (vdir / f"{cid}.txt").read_text().strip()
        words = adir / f"{cid}.align"
        clips.append(Clip(cid, str(video), txt, str(words) if words.is_file() else None,
                          row.get("sha256") or None))
    if not clips:
        raise CaptureError(f"{root}: no videos found (looked in {vdir} for "
                           f"{', '.join(VIDEO_SUFFIXES)})")
    return clips


def video_files(folder: Path) -> list[Path]:
    """The video files of ``folder`` by name; two files of one id (``a.mp4``, ``a.flv``) are
    refused, as the corpus cannot hold both."""
    found = sorted(p for p in folder.iterdir() if p.suffix.lower() in VIDEO_SUFFIXES and p.is_file())
    seen: dict[str, Path] = {}
    for p in found:
        if p.stem in seen:
            raise CaptureError(f"{folder}: two videos of one id {p.stem!r} ({seen[p.stem].name}, "
                               f"{p.name}); keep one")
        seen[p.stem] = p
    return found


def _read_manifest(path: Path) -> dict[str, dict]:
    if not path.is_file():
        return {}
    with open(path, newline="") as f:
        return {row["id"]: row for row in csv.DictReader(f) if row.get("id")}


