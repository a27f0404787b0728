"""The soak's samples (bench/soak.py): open files and RSS of the server's process tree, per
kind of process, and the store's size every ``SAMPLE_S``; and how they are judged (``flat``,
``slope``)."""

from __future__ import annotations

import contextlib
import os
import threading
import time
from pathlib import Path

from bench.ops import children
from worker.queue import KEY_PREFIX

SAMPLE_S = 10.0


def store_bytes(redis_url: str | None, data_dir: Path) -> dict[str, int]:
    """The store's size. Redis: the service's own keys (``animeme:*``, by ``MEMORY USAGE``)
    split into the results (``animeme:job:*:result``, what ``max_results_bytes`` caps) and
    the rest (job records, indexes, queue), beside the server's whole ``used_memory`` (which
    also holds Redis's own buffers, allocator slack and what its clients cost: not the
    store's). SQLite: the job database's files and the results' own bytes in them."""
    if redis_url:
        import redis

        r = redis.Redis.from_url(redis_url)
        keys = list(r.scan_iter(match=f"{KEY_PREFIX}:*", count=1000))
        pipe = r.pipeline(transaction=False)
        for k in keys:
            pipe.memory_usage(k, samples=0)
        sizes = dict(zip(keys, pipe.execute()))
        results = sum(v or 0 for k, v in sizes.items() if k.endswith(b":result"))
        records = sum(k.startswith(f"{KEY_PREFIX}:job:".encode()) and not k.endswith(b":result")
                      for k in keys)
        return {"job_records": records, "results_mem": results, "other_keys_mem": sum(v or 0 for v in sizes.values())
                - results, "n_keys": len(keys),
                "result_bytes": int(r.get(f"{KEY_PREFIX}:results:bytes") or 0),
                "redis_used_memory": int(r.info("memory")["used_memory"])}
    files = [data_dir / n for n in ("jobs.db", "jobs.db-wal")]
    out = {"jobs_db_bytes": sum(p.stat().st_size for p in files if p.exists())}
    if (data_dir / "jobs.db").exists():
        import sqlite3

        with contextlib.closing(sqlite3.connect(f"file:{data_dir / 'jobs.db'}?mode=ro",
                                                uri=True, timeout=10)) as db:
            out["result_bytes"] = int(db.execute("SELECT COALESCE(SUM(LENGTH(body)), 0) FROM "
                                                 "results").fetchone()[0])
            out["job_records"] = int(db.execute("SELECT COUNT(*) FROM jobs").fetchone()[0])
    return out


def _proc_figures(pid: int) -> tuple[int, float]:
    """(open files, RSS MB) of one process (0, 0 once it is gone)."""
    try:
        fds = len(os.listdir(f"/proc/{pid}/fd"))
        rss = next(int(x.split()[1]) for x in open(f"/proc/{pid}/status")
                   if x.startswith("VmRSS")) / 1024
        return fds, rss
    except (OSError, StopIteration):
        return 0, 0.0


def _tree(pids: list[int]) -> list[int]:
    out, todo = [], list(pids)
    while todo:
        p = todo.pop()
        out.append(p)
        todo += children(p)
    return out


def role(pid: int) -> str:
    """What a process of the soak is: ``serve`` (uvicorn's supervisor), ``api`` (a uvicorn
    worker process), ``worker`` (a job worker) or ``other`` (multiprocessing's tracker)."""
    try:
        cmd = open(f"/proc/{pid}/cmdline").read().split("\0")
    except OSError:
        return "other"
    if "worker" in cmd:
        return "worker"
    if "serve" in cmd:
        return "serve"
    return "api" if any("spawn_main" in c for c in cmd) else "other"


class Sampler:
    """Every ``SAMPLE_S``: open files and RSS summed over the server's process tree (and the
    Redis workers), the RSS of each kind of process (``role``), and the store's size."""

    def __init__(self, pids: list[int], redis_url: str | None, data: Path) -> None:
        self.pids, self.redis_url, self.data = pids, redis_url, data
        self.rows: list[dict] = []
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def sample(self, t0: float) -> None:
        pids = _tree(self.pids)
        figs = [_proc_figures(p) for p in pids]
        by_role: dict[str, float] = {}
        for p, (_, rss) in zip(pids, figs):
            by_role[role(p)] = by_role.get(role(p), 0.0) + rss
        store = store_bytes(self.redis_url, self.data)
        self.rows.append({"t": round(time.monotonic() - t0),
                          "wall": time.time(),  # after the store was read: its records' bound
                          "files": sum(f for f, _ in figs),
                          "rss_mb": round(sum(r for _, r in figs)),
                          **{f"{k}_mb": round(v) for k, v in sorted(by_role.items())
                             if k != "other"},
                          **store})

    def _run(self) -> None:
        t0 = time.monotonic()
        self.sample(t0)
        while not self._stop.wait(SAMPLE_S):
            self.sample(t0)

    def __enter__(self) -> "Sampler":
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join()


def flat(rows: list[dict], key: str, slack: float) -> bool:
    """The last third of the samples stays within ``slack`` (relative) of the middle
    third's peak: no growth once warm."""
    n = len(rows)
    if n < 6:
        return True
    mid = max(r[key] for r in rows[n // 3: 2 * n // 3])
    return max(r[key] for r in rows[2 * n // 3:]) <= mid * (1 + slack) + 8


def slope(rows: list[dict], key: str) -> float:
    """Least-squares growth of ``key`` per second over the last two thirds of the samples."""
    pts = [(r["t"], r[key]) for r in rows[len(rows) // 3:]]
    if len(pts) < 3:
        return float("nan")
    mt, mv = sum(t for t, _ in pts) / len(pts), sum(v for _, v in pts) / len(pts)
    return sum((t - mt) * (v - mv) for t, v in pts) / sum((t - mt) ** 2 for t, _ in pts)
