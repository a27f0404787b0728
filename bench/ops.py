"""Issue 14's faults, provoked the way an operator would, against a given checkout: prints
one line of figures per item, so a run against today's main and one against a branch
give the before and after on the same machine.

    OPENBLAS_NUM_THREADS=1 .venv/bin/python bench/ops.py --repo /work/main --python /work/main/.venv/bin/python
    OPENBLAS_NUM_THREADS=1 .venv/bin/python bench/ops.py --repo . --items 1,2,3,4,5,7

``--repo`` is put first on PYTHONPATH of every process started (``animeme serve``,
``animeme worker``, store helpers); ``--python`` runs them (default: this interpreter).
Item 3, 4 and 7 need ``redis-server`` (a private one on a free port). Figures only, never
asserted; the tests in tests/api/test_operations.py and tests/e2e/test_operations_e2e.py
hold the behaviour.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import httpx
from _ops_env import (  # noqa: E402  (bench/ is this script's folder)
    Env,
    Redis,
    children,
    db_mb,
    exchange,
    hwm_mb,
    phones,
    redis_stack,
    replace_worker,
    serve,
    state,
    stop,
    wait_job,
)

from bench.service import utterance  # noqa: E402  (_ops_env put the checkout on sys.path)


def item1(env: Env, tmp: Path) -> None:
    data = tmp / "i1"
    data.mkdir()  # the default stale time: a long render must not count as a lost worker
    srv, url = serve(env, data, "--workers", "1", ANIMEME_JOB_STALE_S="30",
                     ANIMEME_JOB_HEARTBEAT_S="2")
    try:
        with httpx.Client(base_url=url, timeout=300) as c:
            (worker,) = children(srv.pid)
            req = {"phonemes": phones(800, 0.15), "fps": 240, "model": "grid-s1", "wait_s": 0}
            t0 = time.perf_counter()
            r = c.post("/v1/synthesize", json=req)
            took = 1e3 * (time.perf_counter() - t0)
            line = (f"item 1a: 800 phones x 0.15 s at 240 fps on grid-s1 "
                    f"({len(json.dumps(req)) / 1e3:.0f} kB request): HTTP {r.status_code} in "
                    f"{took:.0f} ms")
            if r.status_code == 202:
                db0 = db_mb(data)
                job = wait_job(c, r.json()["id"], 300)
                t1 = time.perf_counter()
                res = c.get(f"/v1/jobs/{job['id']}/result", headers={"Accept-Encoding": "identity"})
                line += (f"; job {job['status']} {job.get('error') or ''}, result {len(res.content) / 2**20:.0f} MB "
                         f"(read in {1e3 * (time.perf_counter() - t1):.0f} ms), jobs.db "
                         f"+{db_mb(data) - db0:.0f} MB, worker peak RSS {hwm_mb(worker):.0f} MB")
            else:
                line += f" ({r.json()['error'].get('limit')}), no job, worker RSS {hwm_mb(worker):.0f} MB"
            print(line, flush=True)
            # ordinary 15 s ARKit jobs: stored bytes per job, then a purge
            body = {"phonemes": utterance(15.0), "model": "grid-s1-arkit", "wait_s": 60}
            db0 = db_mb(data)
            n = 200
            for _ in range(n):
                r = c.post("/v1/synthesize", json=body)
                if r.status_code == 202:
                    wait_job(c, r.json()["id"], 120)
            per_job = (db_mb(data) - db0) * 2**20 / n / 1e3
            raw = len(c.post("/v1/synthesize", json=body | {"wait_s": 20}).content) / 1e3
    finally:
        stop(srv)
    before = db_mb(data)
    env.py("from worker.jobs import SqliteJobStore as S; print(S('jobs.db').purge(0))", data)
    print(f"item 1b: {n} ordinary 15 s ARKit jobs ({raw:.0f} kB reply): {per_job:.0f} kB stored "
          f"per job; purging every finished job: jobs.db {before:.1f} MB -> "
          f"{db_mb(data):.1f} MB", flush=True)


def item2(env: Env, tmp: Path, n_jobs: int = 1500) -> None:
    data = tmp / "i2"
    data.mkdir()
    env.py(f"""
import random, time
from worker.jobs import SqliteJobStore
s = SqliteJobStore('jobs.db')
random.seed(0)  # a 15 s ARKit curves reply is ~46,800 numbers
body = (b'[' + b','.join(b'%.6f' % random.random() for _ in range(46800)) + b']')
for i in range({n_jobs}):
    j = s.create('synthesize', {{}}); s.claim(j.id, 'w'); s.finish(j.id, 'w', 'application/json', body)
s._all('UPDATE jobs SET finished_at = finished_at - 1e6')
""", data)
    srv, url = serve(env, data, "--workers", "0")
    lat_inline: list[float] = []
    lat_job: list[float] = []
    stop_ev = threading.Event()

    def load(path_body: dict, out: list[float], period: float) -> None:
        with httpx.Client(base_url=url, timeout=120) as c:
            while not stop_ev.is_set():
                t0 = time.perf_counter()
                c.post("/v1/synthesize", json=path_body)
                out.append(time.perf_counter() - t0)
                time.sleep(period)

    try:
        size0 = db_mb(data)
        threads = [threading.Thread(target=load, args=({"phonemes": utterance(3.0),
                                                        "model": "grid-s1-arkit"}, lat_inline, 0.02)),
                   threading.Thread(target=load, args=({"phonemes": utterance(3.0), "wait_s": 0,
                                                        "model": "grid-s1-arkit"}, lat_job, 0.2))]
        for t in threads:
            t.start()
        time.sleep(2)
        mark = len(lat_inline), len(lat_job)
        t0 = time.perf_counter()
        env.py("from worker.jobs import SqliteJobStore as S; S('jobs.db').purge(1000)", data)
        purge_s = time.perf_counter() - t0
        time.sleep(1)
        stop_ev.set()
        for t in threads:
            t.join()
        during_i, during_j = lat_inline[mark[0]:], lat_job[mark[1]:]
        base_i = lat_inline[:mark[0]]

        def fig(xs: list[float]) -> str:
            return (f"max {1e3 * max(xs):.0f} ms, p50 {1e3 * sorted(xs)[len(xs) // 2]:.0f} ms, "
                    f"n={len(xs)}") if xs else "none answered"

        print(f"item 2: {n_jobs} finished jobs ({size0:.0f} MB) purged in {purge_s:.1f} s while "
              f"serving: inline during the purge {fig(during_i)} (the 2 s before: "
              f"{fig(base_i)}); job creation during the purge max "
              f"{1e3 * max(during_j):.0f} ms; jobs.db after {db_mb(data):.0f} MB", flush=True)
    finally:
        stop_ev.set()
        stop(srv)


def item3(env: Env, tmp: Path) -> None:
    data, redis, srv, url, w, _ = redis_stack(env, tmp, "i3")
    w2 = None
    try:
        with httpx.Client(base_url=url, timeout=60) as c:
            j = c.post("/v1/synthesize", json={"phonemes": utterance(3.0), "wait_s": 0}).json()
            wait_job(c, j["id"], 60)
            os.kill(w.pid, signal.SIGSTOP)
            job_id = c.post("/v1/synthesize", json={"phonemes": utterance(3.0),
                                                    "wait_s": 0}).json()["id"]
            time.sleep(1.0)
            depth = c.get("/readyz").json()["checks"]["queue"]
            w2 = replace_worker(env, data, w, redis)
            t0 = time.monotonic()
            job = wait_job(c, job_id, 20)
            print(f"item 3: worker SIGSTOPped with the message ({depth}), SIGKILLed, a new worker "
                  f"started: after {time.monotonic() - t0:.1f} s the job is {job['status']} "
                  f"(attempts {job['attempts']})", flush=True)
    finally:
        stop(srv, w2)
        redis.stop()


def item4(env: Env, tmp: Path) -> None:
    data, redis, srv, url, w, archive = redis_stack(env, tmp, "i4", corpus_utterances=30)
    w2 = None
    try:
        with httpx.Client(base_url=url, timeout=60) as c:
            r = c.post("/v1/models", data={"name": "spk"},
                       files={"file": ("c.tgz", open(archive, "rb").read())})
            job_id = r.json()["id"]
            v1 = data / "models" / "spk" / "v1.h5"
            deadline = time.monotonic() + 300
            while not v1.exists() and time.monotonic() < deadline:
                time.sleep(0.001)
            w2 = replace_worker(env, data, w, redis)
            state_at_kill = c.get(f"/v1/jobs/{job_id}").json()["status"]
            job = wait_job(c, job_id, 300)
            versions = [v["ref"] for v in c.get("/v1/models/spk").json().get("versions", [])]
            left = [p.name for p in (data / "models" / ".uploads").iterdir()] \
                if (data / "models" / ".uploads").exists() else []
            print(f"item 4: worker SIGKILLed as v1.h5 appeared (job {state_at_kill} then); "
                  f"retry: job {job['status']} {job.get('error') or ''}, versions {versions}, "
                  f"left in .uploads: {left}", flush=True)
    finally:
        stop(srv, w2)
        redis.stop()


def item5(env: Env, tmp: Path) -> None:
    data = tmp / "i5"
    data.mkdir()
    srv, url = serve(env, data, "--workers", "1")
    try:
        with httpx.Client(base_url=url, timeout=60) as c:
            (old,) = children(srv.pid)
            os.kill(old, signal.SIGKILL)
            time.sleep(0.3)
            r0 = c.get("/readyz")
            job_id = c.post("/v1/synthesize", json={"phonemes": utterance(3.0),
                                                    "wait_s": 0}).json()["id"]
            job = wait_job(c, job_id, 15)
            r = c.get("/readyz")
            print(f"item 5: kill -9 of the embedded worker: old pid {state(old)}; /readyz 0.3 s "
                  f"later {r0.status_code} {r0.json()['checks'].get('workers', '(no check)')}; "
                  f"a new job after 15 s: {job['status']}; /readyz then {r.status_code}; "
                  f"worker processes {children(srv.pid)}", flush=True)
    finally:
        stop(srv)


def item7(env: Env, tmp: Path) -> None:
    data, redis, srv, url, w, archive = redis_stack(env, tmp, "i7", corpus_utterances=10)
    try:
        time.sleep(3)
        port = int(url.rsplit(":", 1)[1])
        body = json.dumps({"phonemes": utterance(3.0), "wait_s": 0}).encode()
        post = (f"POST /v1/synthesize HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: "
                f"application/json\r\nContent-Length: {len(body)}\r\n\r\n").encode() + body
        health = b"GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"
        log0 = (data / "w1.log").stat().st_size
        with socket.create_connection(("127.0.0.1", port)) as sock:
            exchange(sock, post)
            redis.stop()
            t0 = time.monotonic()
            during = exchange(sock, post)
            after = exchange(sock, health)
        with httpx.Client(base_url=url, timeout=60) as c:
            up = c.post("/v1/models", data={"name": "spk"},
                        files={"file": ("c.tgz", open(archive, "rb").read())})
        uploads = data / "models" / ".uploads"
        staged = len(list(uploads.iterdir())) if uploads.exists() else 0
        time.sleep(max(0.0, 8 - (time.monotonic() - t0)))
        log = (data / "w1.log").read_bytes()[log0:].decode(errors="replace")
        redis.start()
        print(f"item 7: Redis stopped for 8 s: job request -> {during}; next request on the same "
              f"connection (/healthz) -> {after}; upload -> {up.status_code}, staged folders left "
              f"{staged}; worker log: {log.count('Traceback')} tracebacks, "
              f"{len(log.splitlines())} lines in 8 s", flush=True)
    finally:
        stop(srv, w)
        redis.stop()


ITEMS = {"1": item1, "2": item2, "3": item3, "4": item4, "5": item5, "7": item7}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repo", type=Path, default=Path(__file__).resolve().parents[1])
    ap.add_argument("--python", default=sys.executable)
    ap.add_argument("--items", default="1,2,3,4,5,7")
    args = ap.parse_args(argv)
    print(f"bench/ops.py: repo {args.repo.resolve()} ({subprocess.run(['git', '-C', str(args.repo), 'rev-parse', '--short', 'HEAD'], capture_output=True, text=True).stdout.strip()}), "
          f"{time.strftime('%Y-%m-%d %H:%M:%S UTC', time.gmtime())}, load {os.getloadavg()[0]:.1f}",
          flush=True)
    with tempfile.TemporaryDirectory(prefix="animeme-ops-") as tmp:
        env = Env(args.repo.resolve(), args.python, Path(tmp))
        for k in args.items.split(","):
            try:
                ITEMS[k](env, Path(tmp))
            except Exception as e:  # one item's failure does not hide the others' figures
                print(f"item {k}: bench failed: {type(e).__name__}: {e}", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
