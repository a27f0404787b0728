"""``ingest-video`` discovery: the clips of a directory, their transcripts and word alignments."""

from __future__ import annotations

import csv
import os
from dataclasses import dataclass
from pathlib import Path

from animeme.errors import CaptureError


@dataclass(frozen=True)
class Clip:
    id: str
    video: str
    transcript: str | None
    words: str | None = None      # path of a GRID-style .align word alignment
    sha256: str | None = None



def discover_clips(root: str | os.PathLike) -> list[Clip]:
    """Clips of ``root``: GRID layout (``manifest.csv``, ``video/``, ``align/``) or ``ID.mp4``
    files with ``ID.txt`` transcripts (and optional ``ID.align``) side by side.

    Raises CaptureError if the directory holds no videos.
    """
    root = Path(root)
    if not root.is_dir():
        raise CaptureError(f"{root} is not a directory")
    vdir = root / "video" if (root / "video").is_dir() else root
    adir = root / "align" if (root / "align").is_dir() else vdir
    manifest = _read_manifest(root / "manifest.csv")
    clips = []
    for video in sorted(vdir.glob("*.mp4")) + sorted(vdir.glob("*.mov")):
        cid = video.stem
        row = manifest.get(cid, {})
        txt = row.get("transcript")
        if txt is None and (vdir / f"{cid}.txt").is_file():
            txt = (vdir / f"{cid}.txt").read_text().strip()
        words = adir / f"{cid}.align"
        clips.append(Clip(cid, str(video), txt, str(words) if words.is_file() else None,
                          row.get("sha256") or None))
    if not clips:
        raise CaptureError(f"{root}: no .mp4/.mov videos found (looked in {vdir})")
    return clips


def _read_manifest(path: Path) -> dict[str, dict]:
    if not path.is_file():
        return {}
    with open(path, newline="") as f:
        return {row["id"]: row for row in csv.DictReader(f) if row.get("id")}


