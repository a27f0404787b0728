"""Soak: N clients for S seconds against a real ``animeme serve``, a share of them long
(queued) jobs, a share text requests, and bursts of job reads; open files, RSS (in all and
per kind of process: ``api``, ``worker``, ``serve``) and the store's size sampled every 10 s;
then every job must be done once, the store within its bounds, the samples flat, and no
error.

    OPENBLAS_NUM_THREADS=1 .venv/bin/python bench/soak.py --seconds 600                  # embedded
    .venv/bin/python bench/soak.py --backend redis --clients 50 --seconds 600 --long 0.2
    .venv/bin/python bench/soak.py --repo /work/main --python /work/main/.venv/bin/python
    .venv/bin/python bench/soak.py --env MALLOC_ARENA_MAX=8 --env ANIMEME_MEMTRACE_DIR=/tmp/t

``--backend redis`` starts a private ``redis-server`` on a free port and two ``animeme
worker`` processes. Its store figure is the service's own keys (``MEMORY USAGE`` of each
``animeme:*`` key): the results' (what the cap bounds) and the rest (records, indexes,
queue), both judged flat; Redis's ``used_memory`` is printed beside them but not judged
(buffers, allocator slack, clients).

Short requests (a 3 s utterance) and text requests (a sentence) are solved inline; long ones
(15 s, over ``INLINE_MAX_DURATION_S``) are jobs: the request waits for its result (``wait_s``
default) and, when answered 202, the client polls the job and reads ``/v1/jobs/{id}/result``.
The server runs with a small result cap (``--cap-mb``), a short maintenance period and a
short ``JOB_TTL_S`` (``--job-ttl-s``, 120 s) so that retention runs under load and the job
records reach their steady state (about TTL x rate) within the soak: at every sample they
must be within the jobs accepted in the TTL (plus a maintenance period and a job's run
time) before it, and flat. Each job's record is read when the job is done (status,
attempts) and again at the end (a record gone before its TTL: lost). Growth of RSS after
the first third is printed per kind of process (least squares, MB per 10 min); the flat
check is the last third against the middle third's peak. ``--env`` passes e.g.
``ANIMEME_MEMTRACE_DIR`` (``worker/memtrace.py``) to the server and workers. Prints figures;
exits 1 when a check fails. Not part of the test suite; its figures are in docs/service.md
and the issue note.
"""

from __future__ import annotations

import argparse
import asyncio
import bisect
import json
import random
import sys
import tempfile
import time
from pathlib import Path

import httpx

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from bench._soak_samples import Sampler, flat, slope, store_bytes  # noqa: E402
from bench.ops import Env, Redis, serve, stop  # noqa: E402
from bench.service import utterance  # noqa: E402

MAINTAIN_S = 5.0      # the server's ANIMEME_JOB_MAINTAIN_S
RECORD_SLACK_S = 60.0  # a job's longest time from accepted to finished, plus one pass
STRANDED_S = 300.0   # a job not done this long after it was accepted is stranded
BURST_S, BURST_READS = 13.0, 60   # a burst of job reads every 13 s (anyio's idle threads go)
TEXT = "Place the red ball at the end of the table, please, and bring the blue one back."


async def soak(url: str, clients: int, seconds: float, long_share: float, model: str,
               text_share: float = 0.1, seed: int = 0, ttl_s: float = 7 * 86400) -> dict:
    """The load; each job's record is read as soon as the job is done (its status and
    attempts, before ``ttl_s`` can drop it) and again at the end: a record gone before
    ``ttl_s`` is a lost job, one done twice or changed since a doubled one."""
    short = json.dumps({"phonemes": utterance(3.0), "model": model}).encode()
    long = json.dumps({"phonemes": utterance(15.0), "model": model}).encode()
    text = json.dumps({"text": TEXT, "model": model}).encode()
    rng = random.Random(seed)
    stats = {"short": [], "long": [], "text": [], "errors": {}, "jobs": [], "reads": 0,
             "seen": {}, "created": {}, "finished": {}}
    limits = httpx.Limits(max_connections=clients + 5, max_keepalive_connections=clients + 5)
    hdrs = {"content-type": "application/json"}

    def error(what: str) -> None:
        stats["errors"][what] = stats["errors"].get(what, 0) + 1

    async with httpx.AsyncClient(base_url=url, limits=limits, timeout=120) as c:
        t_end = time.perf_counter() + seconds

        async def record(job_id: str) -> dict:
            """The job's record once done (or after STRANDED_S: stranded)."""
            deadline = time.perf_counter() + STRANDED_S
            while True:
                job = (await c.get(f"/v1/jobs/{job_id}")).json()
                if job["status"] in ("succeeded", "failed") or time.perf_counter() > deadline:
                    break
                await asyncio.sleep(0.1)
            stats["seen"][job_id] = (job["status"], job.get("attempts", 1))
            stats["created"][job_id] = job.get("created_at", time.time())
            stats["finished"][job_id] = job.get("finished_at") or time.time()
            return job

        def accepted(job_id: str) -> None:
            stats["jobs"].append(job_id)

        async def finish_job(job_id: str) -> bool:
            job = await record(job_id)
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
                        accepted(r.json()["id"])
                        ok = await finish_job(r.json()["id"])
                    else:
                        ok = r.status_code == 200
                        if not ok:
                            error(f"HTTP {r.status_code}: {r.text[:120]}")
                        elif "x-animeme-job" in r.headers:
                            accepted(r.headers["x-animeme-job"])
                            await record(r.headers["x-animeme-job"])
                except httpx.HTTPError as e:
                    ok = False
                    error(type(e).__name__)
                if ok:
                    stats[kind].append(time.perf_counter() - t0)

        t0 = time.perf_counter()
        await asyncio.gather(bursts(), *(client() for _ in range(clients)))
        stats["wall_s"] = time.perf_counter() - t0
        statuses: dict[str, int] = {}
        doubled = expired = 0
        for job_id in stats["jobs"]:   # lost: not succeeded; doubled: run more than once
            status, attempts = stats["seen"].get(job_id, ("never seen", 0))
            statuses[status] = statuses.get(status, 0) + 1
            r = await c.get(f"/v1/jobs/{job_id}")
            if r.status_code == 404 and stats["finished"].get(job_id, 0) < time.time() - ttl_s:
                expired += 1   # its record was kept job_ttl_s, as designed
            elif r.status_code != 200:
                statuses[f"record {r.status_code}"] = statuses.get(f"record {r.status_code}",
                                                                   0) + 1
            doubled += attempts > 1 or (r.status_code == 200 and (
                r.json()["status"], r.json().get("attempts", 1)) != (status, attempts))
        stats["job_statuses"], stats["doubled"], stats["expired"] = statuses, doubled, expired
        stats["distinct_jobs"] = len(set(stats["jobs"]))
    return stats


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
    ap.add_argument("--job-ttl-s", type=float, default=120.0,
                    help="ANIMEME_JOB_TTL_S (and RESULT_TTL_S): short, so that the job records "
                    "reach their steady state (about TTL x rate) within the soak")
    ap.add_argument("--repo", type=Path, default=Path(__file__).resolve().parents[1],
                    help="the checkout to run (first on PYTHONPATH)")
    ap.add_argument("--python", default=sys.executable)
    ap.add_argument("--env", action="append", default=[], metavar="NAME=VALUE",
                    help="extra environment of the server and workers (e.g. MALLOC_ARENA_MAX=2, "
                    "ANIMEME_MEMTRACE_DIR=/tmp/trace: worker/memtrace.py); repeatable")
    args = ap.parse_args(argv)

    cap = int(args.cap_mb * 2**20)
    limits = dict(ANIMEME_MAX_RESULTS_BYTES=str(cap), ANIMEME_JOB_MAINTAIN_S=str(MAINTAIN_S),
                  ANIMEME_JOB_STALE_S="30", ANIMEME_JOB_HEARTBEAT_S="2",
                  ANIMEME_JOB_TTL_S=str(args.job_ttl_s), ANIMEME_RESULT_TTL_S=str(args.job_ttl_s))
    limits.update(kv.split("=", 1) for kv in args.env)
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
                                       args.text, ttl_s=args.job_ttl_s))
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
          f"{res['doubled']} run more than once; {res['expired']} records gone at the end "
          f"after their JOB_TTL_S ({args.job_ttl_s:g} s), as designed")
    print(f"  store after the run: {size}; result cap {cap} bytes")
    # records at a sample: at most the jobs created (the record's created_at) within TTL + a
    # maintenance period + the longest a job takes to finish (slack) before it
    horizon = args.job_ttl_s + MAINTAIN_S + RECORD_SLACK_S
    accepted = sorted(res["created"].values())
    for r in sampler.rows:
        r["record_bound"] = bisect.bisect_right(accepted, r["wall"]) - bisect.bisect_left(
            accepted, r["wall"] - horizon)
        if redis:
            r["other_per_record"] = round(r["other_keys_mem"] / max(1, r["job_records"]))
    over = [r["t"] for r in sampler.rows if r["job_records"] > r["record_bound"]]
    print("  samples every 10 s (t s: open files, RSS MB in all and per kind of process, "
          "store; record_bound: jobs created in the JOB_TTL_S + "
          f"{MAINTAIN_S + RECORD_SLACK_S:g} s before):")
    for r in sampler.rows:
        print("   ", " ".join(f"{k}={v}" for k, v in r.items() if k != "wall"))
    print("  RSS growth after the first third, MB per 10 min (least squares):",
          {k: round(slope(sampler.rows, k) * 600, 1) for k in sampler.rows[-1]
           if k.endswith("_mb")})
    # Flat: files, RSS, and the store: SQLite's file; Redis's own keys (the results, what the
    # cap bounds; the rest, records, indexes and queue, per record), not its used_memory. The
    # records' count follows the rate of jobs, which a shared box changes (it rose by half in
    # the last third of one run): it is judged against its bound instead.
    store_keys = ("results_mem", "other_per_record") if redis else ("jobs_db_bytes",)
    steady = {k: flat(sampler.rows, k, slack) for k, slack in
              (("files", 0.1), ("rss_mb", 0.05), *((k, 0.25) for k in store_keys))}
    ok = (not res["errors"] and set(res["job_statuses"]) <= {"succeeded"} and not res["doubled"]
          and res["distinct_jobs"] == len(res["jobs"]) and all(steady.values()) and not over
          and size.get("result_bytes", size.get("jobs_db_bytes", 0)) <= cap + 8 * 2**20)
    print(f"  flat: {steady}; job records over their bound at t = {over or 'never'}")
    print("  checks:", "all jobs done once, store within its cap, flat, 0 errors" if ok
          else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
