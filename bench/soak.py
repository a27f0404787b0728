"""Soak: N clients for S seconds against a real ``animeme serve``, a share of them long
(queued) jobs, a share text requests, and bursts of job reads; open files, RSS and the
store's size sampled every 10 s; then every job must be done once, the store within its
cap, the samples flat, and no error.

    OPENBLAS_NUM_THREADS=1 .venv/bin/python bench/soak.py                      # embedded
    .venv/bin/python bench/soak.py --backend redis --clients 50 --seconds 60 --long 0.2
    .venv/bin/python bench/soak.py --repo /work/main --python /work/main/.venv/bin/python

``--backend redis`` starts a private ``redis-server`` on a free port and two ``animeme
worker`` processes. Its store figure is the service's own keys (``MEMORY USAGE`` of each
``animeme:*`` key): the results' (what the cap bounds, judged flat) and the rest; Redis's
``used_memory`` is printed beside it but not judged (buffers, allocator slack, clients).

Short requests (a 3 s utterance) and text requests (a sentence) are solved inline; long ones
(15 s, over ``INLINE_MAX_DURATION_S``) are jobs: the request waits for its result (``wait_s`` default)
and, when answered 202, the client polls the job and reads ``/v1/jobs/{id}/result``. The
server runs with a small result cap (``--cap-mb``) and a short maintenance period so the
retention path runs under load. Prints figures; exits 1 when a check fails. Not part of
the test suite (it takes a minute); its figures are in docs/service.md and the issue note.
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import json
import os
import random
import sys
import tempfile
import threading
import time
from pathlib import Path

import httpx

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from bench.ops import Env, Redis, children, serve, stop  # noqa: E402
from bench.service import utterance  # noqa: E402
from worker.queue import KEY_PREFIX  # noqa: E402

SAMPLE_S = 10.0
BURST_S, BURST_READS = 13.0, 60   # a burst of job reads every 13 s (anyio's idle threads go)
TEXT = "Place the red ball at the end of the table, please, and bring the blue one back."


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
        return {"results_mem": results, "other_keys_mem": sum(v or 0 for v in sizes.values())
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


class Sampler:
    """Every ``SAMPLE_S``: open files and RSS summed over the server's process tree (and the
    Redis workers), and the store's size."""

    def __init__(self, pids: list[int], redis_url: str | None, data: Path) -> None:
        self.pids, self.redis_url, self.data = pids, redis_url, data
        self.rows: list[dict] = []
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def sample(self, t0: float) -> None:
        figs = [_proc_figures(p) for p in _tree(self.pids)]
        self.rows.append({"t": round(time.monotonic() - t0), "files": sum(f for f, _ in figs),
                          "rss_mb": round(sum(r for _, r in figs)),
                          **store_bytes(self.redis_url, self.data)})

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


async def soak(url: str, clients: int, seconds: float, long_share: float, model: str,
               text_share: float = 0.1, seed: int = 0) -> dict:
    short = json.dumps({"phonemes": utterance(3.0), "model": model}).encode()
    long = json.dumps({"phonemes": utterance(15.0), "model": model}).encode()
    text = json.dumps({"text": TEXT, "model": model}).encode()
    rng = random.Random(seed)
    stats = {"short": [], "long": [], "text": [], "errors": {}, "jobs": [], "reads": 0}
    limits = httpx.Limits(max_connections=clients + 5, max_keepalive_connections=clients + 5)
    hdrs = {"content-type": "application/json"}

    def error(what: str) -> None:
        stats["errors"][what] = stats["errors"].get(what, 0) + 1

    async with httpx.AsyncClient(base_url=url, limits=limits, timeout=120) as c:
        t_end = time.perf_counter() + seconds

        async def finish_job(job_id: str) -> bool:
            while True:
                job = (await c.get(f"/v1/jobs/{job_id}")).json()
                if job["status"] in ("succeeded", "failed"):
                    break
                await asyncio.sleep(0.1)
            if job["status"] != "succeeded":
                error(f"job {job['status']}: {job.get('error')}")
                return False
            r = await c.get(f"/v1/jobs/{job_id}/result")
            if r.status_code != 200:
                error(f"result {r.status_code}")
            return r.status_code == 200

        async def bursts() -> None:  # many reads of job records at once, then quiet
            while time.perf_counter() < t_end:
                await asyncio.sleep(BURST_S)
                ids = stats["jobs"][-BURST_READS:]
                if not ids:
                    continue
                rs = await asyncio.gather(*(c.get(f"/v1/jobs/{rng.choice(ids)}")
                                            for _ in range(BURST_READS)), return_exceptions=True)
                for r in rs:
                    if isinstance(r, Exception) or r.status_code != 200:
                        error(f"burst read {getattr(r, 'status_code', type(r).__name__)}")
                stats["reads"] += len(rs)

        async def client() -> None:
            while time.perf_counter() < t_end:
                draw = rng.random()
                kind = "long" if draw < long_share else (
                    "text" if draw < long_share + text_share else "short")
                t0 = time.perf_counter()
                try:
                    r = await c.post("/v1/synthesize", content={"long": long, "text": text,
                                                                "short": short}[kind],
                                     headers=hdrs)
                    if r.status_code == 202:
                        stats["jobs"].append(r.json()["id"])
                        ok = await finish_job(r.json()["id"])
                    else:
                        ok = r.status_code == 200
                        if not ok:
                            error(f"HTTP {r.status_code}: {r.text[:120]}")
                        elif "x-animeme-job" in r.headers:
                            stats["jobs"].append(r.headers["x-animeme-job"])
                except httpx.HTTPError as e:
                    ok = False
                    error(type(e).__name__)
                if ok:
                    stats[kind].append(time.perf_counter() - t0)

        t0 = time.perf_counter()
        await asyncio.gather(bursts(), *(client() for _ in range(clients)))
        stats["wall_s"] = time.perf_counter() - t0
        statuses: dict[str, int] = {}
        doubled = 0
        for job_id in stats["jobs"]:   # lost: not succeeded; doubled: run more than once
            job = (await c.get(f"/v1/jobs/{job_id}")).json()
            statuses[job["status"]] = statuses.get(job["status"], 0) + 1
            doubled += job.get("attempts", 1) > 1
        stats["job_statuses"], stats["doubled"] = statuses, doubled
        stats["distinct_jobs"] = len(set(stats["jobs"]))
    return stats


def flat(rows: list[dict], key: str, slack: float) -> bool:
    """The last third of the samples stays within ``slack`` (relative) of the middle
    third's peak: no growth once warm."""
    n = len(rows)
    if n < 6:
        return True
    mid = max(r[key] for r in rows[n // 3: 2 * n // 3])
    return max(r[key] for r in rows[2 * n // 3:]) <= mid * (1 + slack) + 8


def pct(xs: list[float], p: float) -> float:
    xs = sorted(xs)
    return 1e3 * xs[min(len(xs) - 1, int(p * len(xs)))] if xs else float("nan")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--backend", choices=["embedded", "redis"], default="embedded")
    ap.add_argument("--clients", type=int, default=50)
    ap.add_argument("--seconds", type=float, default=60)
    ap.add_argument("--long", type=float, default=0.2, help="share of long (queued) jobs")
    ap.add_argument("--text", type=float, default=0.1, help="share of text requests")
    ap.add_argument("--model", default="grid-s1-arkit")
    ap.add_argument("--workers", type=int, default=2, help="worker processes")
    ap.add_argument("--api-workers", type=int, default=2)
    ap.add_argument("--cap-mb", type=float, default=8.0, help="ANIMEME_MAX_RESULTS_BYTES")
    ap.add_argument("--repo", type=Path, default=Path(__file__).resolve().parents[1],
                    help="the checkout to run (first on PYTHONPATH)")
    ap.add_argument("--python", default=sys.executable)
    args = ap.parse_args(argv)

    cap = int(args.cap_mb * 2**20)
    limits = dict(ANIMEME_MAX_RESULTS_BYTES=str(cap), ANIMEME_JOB_MAINTAIN_S="5",
                  ANIMEME_JOB_STALE_S="30", ANIMEME_JOB_HEARTBEAT_S="2")
    with tempfile.TemporaryDirectory(prefix="animeme-soak-") as tmp:
        data = Path(tmp)
        env = Env(args.repo.resolve(), args.python, data)
        redis = Redis(data).start() if args.backend == "redis" else None
        url_env = {"ANIMEME_REDIS_URL": redis.url} if redis else {}
        workers: list = []
        srv = None
        try:
            n_embedded = 0 if redis else args.workers
            srv, url = serve(env, data, "--workers", str(n_embedded), "--api-workers",
                             str(args.api_workers), **limits, **url_env)
            if redis:
                workers = [env.spawn(["worker"], data, f"w{i}", **limits, **url_env)
                           for i in range(args.workers)]
            with Sampler([srv.pid] + [w.pid for w in workers],
                         redis.url if redis else None, data) as sampler:
                res = asyncio.run(soak(url, args.clients, args.seconds, args.long, args.model,
                                       args.text))
                time.sleep(6)  # one maintenance pass after the load
            size = store_bytes(redis.url if redis else None, data)
        finally:
            stop(srv, *workers)
            if redis:
                redis.stop()
    n_short, n_long, n_text = len(res["short"]), len(res["long"]), len(res["text"])
    print(f"soak: {args.repo}, backend {args.backend}, {args.clients} clients, {res['wall_s']:.1f} s, "
          f"{args.long:.0%} long (15 s, queued), model {args.model}")
    print(f"  short (3 s, inline): {n_short} ok, p50 {pct(res['short'], .5):.1f} ms, "
          f"p99 {pct(res['short'], .99):.1f} ms")
    print(f"  long (15 s, jobs):   {n_long} ok, p50 {pct(res['long'], .5):.1f} ms, "
          f"p99 {pct(res['long'], .99):.1f} ms; job statuses at the end {res['job_statuses']}")
    print(f"  text (inline):       {n_text} ok, p50 {pct(res['text'], .5):.1f} ms, "
          f"p99 {pct(res['text'], .99):.1f} ms; {res['reads']} job reads in bursts of "
          f"{BURST_READS} every {BURST_S:g} s")
    print(f"  requests/s {(n_short + n_long + n_text) / res['wall_s']:.1f}; errors "
          f"{sum(res['errors'].values())} {res['errors'] or ''}")
    print(f"  jobs: {len(res['jobs'])} accepted, {res['distinct_jobs']} distinct, "
          f"{res['doubled']} run more than once")
    print(f"  store after the run: {size}; result cap {cap} bytes")
    print("  samples every 10 s (t s: open files, RSS MB, store):")
    for r in sampler.rows:
        print("   ", " ".join(f"{k}={v}" for k, v in r.items()))
    # Redis: the results' own memory (what the cap bounds), not the server's used_memory
    store_key = "results_mem" if redis else "jobs_db_bytes"
    steady = {k: flat(sampler.rows, k, slack) for k, slack in
              (("files", 0.1), ("rss_mb", 0.15), (store_key, 0.25))}
    # the cap is on results; SQLite's file also holds the job records (kept JOB_TTL_S)
    ok = (not res["errors"] and set(res["job_statuses"]) <= {"succeeded"} and not res["doubled"]
          and res["distinct_jobs"] == len(res["jobs"]) and all(steady.values())
          and size.get("result_bytes", size.get("jobs_db_bytes", 0)) <= cap + 8 * 2**20)
    print(f"  flat: {steady}")
    print("  checks:", "all jobs done once, store within its cap, flat, 0 errors" if ok
          else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
