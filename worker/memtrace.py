"""Where a long-running process's memory goes: a debug hook, off unless asked for.

With ``ANIMEME_MEMTRACE_DIR`` set, ``start(role)`` (called by every API and worker process)
starts ``tracemalloc`` and a daemon thread that, every ``ANIMEME_MEMTRACE_S`` seconds
(default 60), dumps a snapshot ``{role}-{pid}-{n:03d}.snap`` into the folder and appends a
line to ``{role}-{pid}.tsv``: time, RSS, bytes traced by tracemalloc, and glibc's own view
(``mallinfo2``: bytes in use, free in the heap, in mmapped chunks, number of arenas).
RSS growing while the traced bytes stay flat is the allocator (fragmentation, arenas), not a
Python object kept. ``python -m worker.memtrace DIR`` prints, per process, the RSS/traced
lines and the allocation sites that grew most between the second snapshot and the last.

Tracing costs CPU (every allocation is recorded): never on in production figures.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import sys
import threading
import time
import tracemalloc
from pathlib import Path

ENV_DIR, ENV_PERIOD, ENV_FRAMES = "ANIMEME_MEMTRACE_DIR", "ANIMEME_MEMTRACE_S", "ANIMEME_MEMTRACE_FRAMES"


class _Mallinfo2(ctypes.Structure):
    _fields_ = [(n, ctypes.c_size_t) for n in (
        "arena", "ordblks", "smblks", "hblks", "hblkhd", "usmblks", "fsmblks", "uordblks",
        "fordblks", "keepcost")]


def mallinfo() -> dict[str, int]:
    """glibc's heap figures (bytes): in use, free inside the heap, mmapped; {} elsewhere."""
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c"))
        fn = libc.mallinfo2
    except (OSError, AttributeError, TypeError):
        return {}
    fn.restype = _Mallinfo2
    m = fn()
    return {"heap": m.arena, "in_use": m.uordblks + m.hblkhd, "free": m.fordblks,
            "mmapped": m.hblkhd}


def rss_bytes() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def _arenas() -> int:
    """How many malloc arenas this process has (glibc's ``malloc_info`` XML)."""
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c"))
        import tempfile

        libc.fdopen.restype = ctypes.c_void_p
        libc.fdopen.argtypes = [ctypes.c_int, ctypes.c_char_p]
        libc.malloc_info.argtypes = [ctypes.c_int, ctypes.c_void_p]
        libc.fclose.argtypes = [ctypes.c_void_p]
        with tempfile.TemporaryFile() as f:
            fp = libc.fdopen(os.dup(f.fileno()), b"w")
            libc.malloc_info(0, fp)
            libc.fclose(fp)
            f.seek(0)
            return f.read().count(b"<heap nr=")
    except (OSError, AttributeError):
        return -1


def start(role: str) -> bool:
    """Trace this process when ``ANIMEME_MEMTRACE_DIR`` is set; True if tracing started."""
    folder = os.environ.get(ENV_DIR)
    if not folder or tracemalloc.is_tracing():
        return False
    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    period = float(os.environ.get(ENV_PERIOD, "60"))
    tracemalloc.start(int(os.environ.get(ENV_FRAMES, "6")))
    stem = out / f"{role}-{os.getpid()}"
    t0 = time.monotonic()

    def run() -> None:
        n = 0
        while True:
            snap = tracemalloc.take_snapshot().filter_traces(
                [tracemalloc.Filter(False, tracemalloc.__file__)])
            snap.dump(f"{stem}-{n:03d}.snap")
            m = mallinfo()
            with open(f"{stem}.tsv", "a") as f:
                f.write(f"{time.monotonic() - t0:.0f}\t{rss_bytes()}\t"
                        f"{tracemalloc.get_traced_memory()[0]}\t{m.get('in_use', -1)}\t"
                        f"{m.get('free', -1)}\t{m.get('mmapped', -1)}\t{_arenas()}\n")
            n += 1
            time.sleep(period)

    threading.Thread(target=run, daemon=True, name="animeme-memtrace").start()
    return True


def report(folder: Path, top: int = 12) -> None:
    """Per traced process: its lines, and the sites that grew from snapshot 1 to the last."""
    mb = 2**20
    for tsv in sorted(folder.glob("*.tsv")):
        stem = tsv.with_suffix("")
        print(f"== {stem.name}: t s, RSS MB, traced MB, malloc in use MB, malloc free MB, "
              "mmapped MB, arenas")
        for line in tsv.read_text().splitlines():
            t, *v, arenas = line.split("\t")
            print("   ", t, *(f"{int(x) / mb:.1f}" for x in v), arenas)
        snaps = sorted(folder.glob(f"{stem.name}-*.snap"))
        if len(snaps) < 3:
            continue
        first, last = (tracemalloc.Snapshot.load(str(p)) for p in (snaps[1], snaps[-1]))
        for key in ("lineno", "traceback"):
            print(f"  grew most, {snaps[1].name} -> {snaps[-1].name} (by {key}):")
            for d in last.compare_to(first, key)[:top if key == "lineno" else 4]:
                print(f"    {d.size_diff / 1e3:+.0f} kB ({d.count_diff:+d} blocks) "
                      + ("\n      ".join(d.traceback.format()) if key == "traceback"
                         else str(d.traceback[0])))


if __name__ == "__main__":
    report(Path(sys.argv[1]))
