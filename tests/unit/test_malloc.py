"""worker/malloc.py: the long-running processes cap glibc's arenas and give large freed
blocks back (issue 26's soak: the API processes' RSS grew with memory free inside 16 malloc
arenas)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

# Threads that allocate 512 kB blocks (reply-sized) and 200-byte-ish small ones, keep one
# block in 25 and a small object after each, and free the rest: glibc's default raises its
# mmap threshold after the first free, carves the next blocks from the heap, and the kept
# ones pin the pages between them.
PROGRAM = """
import json, sys, threading, time
from worker import malloc, memtrace
if sys.argv[1] == "tuned":
    assert malloc.tune()
kept = []
def churn():
    for _ in range(4):
        blocks = []
        for i in range(100):
            blocks.append(bytearray(512 * 1024))
            blocks.append(bytearray(600))
        kept.extend(blocks[::50] + blocks[1::50])
        del blocks
ts = [threading.Thread(target=churn) for _ in range(6)]
for t in ts: t.start()
for t in ts: t.join()
print(json.dumps({"rss": memtrace.rss_bytes(), "arenas": memtrace._arenas()}))
"""


def _run(mode: str) -> dict:
    env = {"PATH": "/usr/bin:/bin", "PYTHONPATH": str(ROOT)}
    out = subprocess.run([sys.executable, "-c", PROGRAM, mode], env=env, capture_output=True,
                         text=True, check=True, timeout=120).stdout
    return json.loads(out)


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="glibc only")
def test_tuned_processes_keep_few_arenas_and_give_large_freed_blocks_back():
    plain, tuned = _run("plain"), _run("tuned")
    if plain["arenas"] < 0:
        pytest.skip("not glibc")
    assert tuned["arenas"] <= 2 < plain["arenas"], (plain, tuned)
    # 6 threads x 4 rounds x 100 x 512 kB = 1.2 GB allocated, 2 % of it kept (24 MB)
    assert tuned["rss"] < plain["rss"] / 2, (plain, tuned)
