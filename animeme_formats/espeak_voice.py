"""A steady eSpeak NG voice: the same text gives the same audio and phoneme events every time.

**Why identical requests differed.** eSpeak NG adds pitch *flutter* (a slow wobble read from
a table) to every voice whose ``flutter`` attribute is not 0 (``en-us``'s is). The table's
read position (``Flutter_ix`` in ``wavegen.c``) is a static that is never reset: each
synthesis starts where the previous one stopped. Voiced stretches end on whole pitch cycles,
so a different pitch contour moves phoneme events by up to a cycle (5-15 ms at 22 kHz), and a
request's phone starts (and its curves) depended on what the process had spoken before. The
first synthesis of a fresh process was always the same; the second was not.

**The fix.** Speak with a voice *variant* that sets ``flutter 0`` and nothing else, so the
pitch no longer depends on that static. The library reads variants only from its data
directory (``voices/!v``), which is read-only system data; :func:`steady_data_root` builds,
once per machine, a private copy made of symlinks to the system directory plus the one
variant file, and the library is initialised on it. A voice named with its own variant
(``en-us+Andy``) keeps that variant (and its flutter).
"""

from __future__ import annotations

import hashlib
import os
import tempfile
from pathlib import Path

STEADY_VARIANT = "animeme-steady"
_VARIANT_TEXT = f"language variant\nname {STEADY_VARIANT}\nflutter 0\n"


def cache_dir() -> Path:
    """Where the private data directory lives (``$XDG_CACHE_HOME/animeme/espeak``)."""
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "animeme" / "espeak"


def _link_tree(src: Path, dst: Path, keep: tuple[str, ...]) -> None:
    """``dst`` with a symlink to each entry of ``src`` except the names in ``keep``."""
    dst.mkdir(parents=True, exist_ok=True)
    for entry in src.iterdir():
        if entry.name not in keep:
            (dst / entry.name).symlink_to(entry)


def steady_data_root(system_data: str, where: Path | None = None) -> str:
    """The directory holding an ``espeak-ng-data`` that is ``system_data`` plus the steady
    variant (the ``path`` argument of ``espeak_Initialize``).

    Built atomically (a temporary directory renamed into place) so processes starting
    together agree; keyed by the system path, so another installation gets its own.
    """
    src = Path(system_data)
    key = hashlib.sha1(str(src.resolve()).encode()).hexdigest()[:12]
    root = (where or cache_dir()) / f"data-{key}"
    if (root / "espeak-ng-data" / "voices" / "!v" / STEADY_VARIANT).is_file():
        return str(root)
    root.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=root.parent, prefix=".build-"))
    data = tmp / "espeak-ng-data"
    _link_tree(src, data, keep=("voices",))
    _link_tree(src / "voices", data / "voices", keep=("!v",))
    _link_tree(src / "voices" / "!v", data / "voices" / "!v", keep=(STEADY_VARIANT,))
    (data / "voices" / "!v" / STEADY_VARIANT).write_text(_VARIANT_TEXT)
    try:
        tmp.rename(root)
    except OSError:                      # another process got there first: use theirs
        _remove(tmp)
    return str(root)


def _remove(tree: Path) -> None:
    """Remove a tree of symlinks and small files (no symlink is followed)."""
    for path in sorted(tree.rglob("*"), key=lambda p: len(p.parts), reverse=True):
        path.unlink() if path.is_symlink() or path.is_file() else path.rmdir()
    tree.rmdir()


def steady_voice(voice: str) -> str:
    """``voice`` with the steady variant (``en-us`` -> ``en-us+animeme-steady``); a voice
    that names its own variant is kept as it is."""
    return voice if "+" in voice else f"{voice}+{STEADY_VARIANT}"
