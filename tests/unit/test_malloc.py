"""worker/malloc.py: the long-running processes cap glibc's arenas and give free pages back
(issue 26's soak: the API processes' RSS grew with memory free inside 16 malloc arenas)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

# Threads that allocate 2 kB blocks (malloc's, not Python's small-object allocator), keep one
# in 50 and free the rest: the heap's top stays pinned, so plain free() returns nothing.
PROGRAM = """
import json, os, sys, threading, time
from worker import malloc, memtrace
if sys.argv[1] == "tuned":
    malloc.tune(trim_s=0.2)
kept = []
def churn():
    blocks = [bytes(2048) for _ in range(30_000)]
    kept.extend(blocks[::50])
ts = [threading.Thread(target=churn) for _ in range(6)]
for t in ts: t.start()
for t in ts: t.join()
time.sleep(1.0)
print(json.dumps({"rss": memtrace.rss_bytes(), "arenas": memtrace._arenas()}))
"""


def _run(mode: str) -> dict:
    env = {"PATH": "/usr/bin:/bin", "PYTHONPATH": str(ROOT)}
    out = subprocess.run([sys.executable, "-c", PROGRAM, mode], env=env, capture_output=True,
                         text=True, check=True, timeout=120).stdout
    return json.loads(out)


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="glibc only")
def test_tuned_processes_keep_few_arenas_and_give_free_pages_back():
    plain, tuned = _run("plain"), _run("tuned")
    if plain["arenas"] < 0:
        pytest.skip("not glibc")
    assert tuned["arenas"] <= 2 < plain["arenas"], (plain, tuned)
    # 6 x 30,000 x 2 kB = 369 MB allocated, 2 % of it kept
    assert tuned["rss"] < plain["rss"] - 150 * 2**20, (plain, tuned)
