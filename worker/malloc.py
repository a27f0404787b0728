"""glibc's allocator in the long-running processes (API and workers): few arenas, and large
blocks given back to the system when freed.

Found by the issue 26 soak with ``worker/memtrace.py``: the API processes' RSS grew while the
bytes Python had allocated (tracemalloc) and the bytes malloc had handed out stayed flat;
what grew was memory *free* inside malloc's heaps (81 -> 132 MB in 400 s in one process).
Two glibc defaults make it so:

- each thread that allocates gets an arena of its own, up to 8 per core (16 here: anyio's
  pool of 40 threads, the text pool, the reaper), and a freed chunk stays in its arena,
  where other threads' requests cannot use it;
- a block over ``M_MMAP_THRESHOLD`` (128 KiB) is mmapped and unmapped on free, but the
  first such free raises the threshold to that block's size (up to 32 MiB): from then on
  the replies, request bodies and arrays of a few MB are carved from the heaps, and one
  small block still in use above them keeps the pages from going back.

``tune()`` caps the arenas at ``ARENAS`` and fixes the threshold at ``MMAP_THRESHOLD`` (the
API processes; the workers keep the dynamic one, ``tune``)
(``mallopt``, as ``MALLOC_ARENA_MAX`` / ``MALLOC_MMAP_THRESHOLD_`` would; it applies to
arenas made from then on: call it first thing in the process). An operator's own
environment variables win. A no-op where the C library is not glibc.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os

M_MMAP_THRESHOLD, M_ARENA_MAX = -3, -8   # glibc's malloc.h
ARENAS = 2
MMAP_THRESHOLD = 256 * 1024

_done = False


def tune(arenas: int = ARENAS, mmap_threshold: int | None = MMAP_THRESHOLD) -> bool:
    """Cap malloc's arenas and fix its mmap threshold (unless ``MALLOC_ARENA_MAX`` or
    ``MALLOC_MMAP_THRESHOLD_`` is set; ``mmap_threshold`` None: leave glibc's dynamic one);
    True if glibc took them. Once per process.

    The fixed threshold costs arrays over it: every numpy temporary of more than 256 KiB is
    mapped and unmapped, its pages faulted in anew (a loop over 2 MB temporaries: 1.3-1.6 s
    plain, 2.0-3.0 s with it, on this 2-core box): the API processes take it (their arrays are
    small, their replies and bodies are the blocks that pinned the heaps), the workers, whose
    builds and long texts are numpy on large arrays, cap the arenas only."""
    global _done
    if _done:
        return False
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        mallopt = libc.mallopt
    except (OSError, AttributeError):  # not glibc (musl, macOS)
        return False
    mallopt.argtypes = [ctypes.c_int, ctypes.c_int]
    _done = True
    ok = True
    if "MALLOC_ARENA_MAX" not in os.environ:
        ok &= mallopt(M_ARENA_MAX, arenas) == 1
    if mmap_threshold is not None and "MALLOC_MMAP_THRESHOLD_" not in os.environ:
        ok &= mallopt(M_MMAP_THRESHOLD, mmap_threshold) == 1
    return ok
