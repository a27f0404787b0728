"""Make the folder of real clips that issue 23's before/after figures are measured on.

    .venv/bin/python bench/real_clips.py var/real23

From ../shared (never copied into the repo; written under var/): CREMA-D actor 1001's six
``.flv`` clips as they are, and GRID s1 held-out clips (not in the default model) re-encoded
into other containers, with transcripts written with digits, and turned (the frames rotated
and foreshortened: a head turn). ``OUT/crema`` and ``OUT/grid`` hold one speaker each,
``OUT/mixed`` both.
"""

from __future__ import annotations

import csv
import json
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from tests.capture.video_tools import reencode, turned  # noqa: E402

SHARED = REPO.parent / "shared" / "corpora"
DIGITS = {w: str(i) for i, w in enumerate("zero one two three four five six seven eight nine".split())}
# held-out id -> (container, how): "words" as GRID writes them, "digits", or "turn"
PLAN = {"bbaf4p": (".mpg", "words"), "bbas1s": (".mkv", "digits"), "bbaz5s": (".webm", "words"),
        "bgan7a": (".avi", "digits"), "bgbu3s": (".mp4", "turn"), "bgia2n": (".mp4", "turn"),
        "bgin3a": (".mov", "words"), "bgwizp": (".mp4", "digits")}


def with_digits(text: str) -> str:
    """GRID's spoken digit as a numeral: 'bin blue at f two now' -> 'bin blue at f 2 now'."""
    return " ".join(DIGITS.get(w, w) for w in text.split())


def make(out: Path) -> dict:
    """Write OUT/{crema,grid,mixed}; return what was made."""
    with open(SHARED / "grid-s1" / "manifest.csv", newline="") as f:
        manifest = {r["id"]: r["transcript"] for r in csv.DictReader(f)}
    made = {}
    for sub in ("crema", "grid", "mixed"):
        (out / sub).mkdir(parents=True, exist_ok=True)
    for flv in sorted((SHARED / "crema-d-1001").glob("*.flv")):
        for sub in ("crema", "mixed"):
            _link(flv, out / sub / flv.name)
            (out / sub / f"{flv.stem}.txt").write_text(flv.with_suffix(".txt").read_text())
        made[flv.stem] = "flv as shipped"
    for cid, (suffix, how) in PLAN.items():
        dst = out / "grid" / f"{cid}{suffix}"
        if not dst.exists():
            reencode(SHARED / "grid-s1" / "video" / f"{cid}.mp4", dst,
                     transform=turned if how == "turn" else None)
        text = with_digits(manifest[cid]) if how == "digits" else manifest[cid]
        (out / "grid" / f"{cid}.txt").write_text(text)
        _link(dst.resolve(), out / "mixed" / dst.name)
        (out / "mixed" / f"{cid}.txt").write_text(text)
        made[cid] = f"{suffix} {how}: {text!r}"
    (out / "clips.json").write_text(json.dumps(made, indent=1))
    return made


def _link(src: Path, dst: Path) -> None:
    if not dst.exists():
        dst.symlink_to(src)


if __name__ == "__main__":
    print(json.dumps(make(Path(sys.argv[1] if len(sys.argv) > 1 else "var/real23")), indent=1))
