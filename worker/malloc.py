"""glibc's allocator in the long-running processes (API and workers): few arenas, and free
memory given back to the system.

Found by the issue 26 soak with ``worker/memtrace.py``: the API processes' RSS grew while the
bytes Python had allocated (tracemalloc) and the bytes malloc had handed out stayed flat;
what grew was memory *free* inside malloc's heaps. glibc gives each thread that allocates
under contention an arena of its own, up to 8 per core (16 here: anyio's pool of 40 threads,
the text pool, the reaper), and a freed chunk stays in its arena, where other threads'
requests cannot use it and from which the heap's top is seldom freed whole.

``tune()`` caps the arenas (``mallopt(M_ARENA_MAX)``, as ``MALLOC_ARENA_MAX`` would, but
for arenas made from now on: call it first thing in the process) and starts a thread that
calls ``malloc_trim(0)`` every ``trim_s`` seconds: glibc then returns every whole free page
of every arena to the kernel (``madvise``), not only the heap's top. Both are no-ops where
the C library is not glibc. An operator's own ``MALLOC_ARENA_MAX`` is left as it is.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import logging
import os
import threading

logger = logging.getLogger("animeme.malloc")

M_ARENA_MAX = -8   # glibc's malloc.h
ARENAS = 2
TRIM_S = 30.0

_started = False


def _libc() -> ctypes.CDLL | None:
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        libc.mallopt.argtypes = [ctypes.c_int, ctypes.c_int]
        libc.malloc_trim.argtypes = [ctypes.c_size_t]
        return libc
    except (OSError, AttributeError):  # not glibc (musl, macOS)
        return None


def trim() -> bool:
    """Give every whole free page of malloc's heaps back to the kernel; True if any was."""
    libc = _libc()
    return bool(libc is not None and libc.malloc_trim(0))


def tune(arenas: int = ARENAS, trim_s: float | None = TRIM_S) -> bool:
    """Cap malloc's arenas at ``arenas`` (unless ``MALLOC_ARENA_MAX`` is set) and trim every
    ``trim_s`` seconds in a daemon thread (None: never). True if glibc took the settings;
    a second call in the same process does nothing."""
    global _started
    libc = _libc()
    if libc is None or _started:
        return False
    _started = True
    if "MALLOC_ARENA_MAX" not in os.environ:
        libc.mallopt(M_ARENA_MAX, arenas)
    if trim_s:
        stop = threading.Event()  # never set: the thread ends with the process

        def run() -> None:
            while not stop.wait(trim_s):
                libc.malloc_trim(0)

        threading.Thread(target=run, daemon=True, name="animeme-malloc-trim").start()
    return True
