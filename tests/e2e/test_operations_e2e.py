"""Faults that need real processes (issue 14): a worker stopped with a message in hand and
killed, a killed embedded worker, a Redis outage (a private ``redis-server`` stopped and
restarted), a store write lock held while inline requests arrive."""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import socket
import sqlite3
import subprocess
import threading
import time
from pathlib import Path
from typing import Iterator

import httpx
import pytest

from tests.api.conftest import phonemes, tar_gz
from tests.e2e.conftest import (HANG_S, REDIS_URL, WAIT_SCALE, Stack, free_port, wait_status,
                                wait_until)

pytestmark = pytest.mark.e2e


def test_a_job_taken_by_a_worker_that_is_stopped_and_killed_is_not_stranded(
        tmp_path, builtin_dir, redis_db) -> None:
    """SIGSTOP the only worker; its blocking pop still takes the next message; SIGKILL it.
    The job must not stay ``queued`` forever: another worker runs it."""
    stack = Stack(tmp_path / "var", builtin_dir, REDIS_URL)
    stack.data_dir.mkdir()
    try:
        stack.start_server("--workers", "0")
        w = stack.start_worker()
        with stack.client() as c:
            r = c.post("/v1/synthesize", json={"phonemes": phonemes(), "wait_s": 0})
            assert wait_status(c, r.json()["id"], ("succeeded",))  # the worker is up
            # stop it inside its blocking pop (a loaded machine may still find it recording
            # the first job's result, and a stopped worker outside the pop takes nothing)
            db = str(redis_db.connection_pool.connection_kwargs.get("db", 0))
            wait_until(lambda: any("b" in cl.get("flags", "") and cl.get("db") == db
                                   for cl in redis_db.client_list()), "the worker blocked in its pop")
            os.kill(w.pid, signal.SIGSTOP)
            job_id = c.post("/v1/synthesize", json={"phonemes": phonemes(),
                                                    "wait_s": 0}).json()["id"]
            wait_until(lambda: redis_db.llen("huey.redis.animeme") == 0,  # the stopped worker
                       "the message taken by the stopped worker")
            os.kill(w.pid, signal.SIGKILL)
            w.wait()
            assert c.get(f"/v1/jobs/{job_id}").json()["status"] == "queued"
            stack.start_worker()
            job = wait_status(c, job_id, ("succeeded", "failed"))
            assert job["status"] == "succeeded", job
    finally:
        stack.stop()


def _children(pid: int) -> list[int]:
    """The worker processes of the server ``pid``: its children, less multiprocessing's resource
    tracker (which the spawn context may start beside them)."""
    out = []
    for p in os.listdir("/proc"):
        if p.isdigit():
            try:
                with open(f"/proc/{p}/stat") as f:
                    if int(f.read().rsplit(")", 1)[1].split()[1]) != pid:
                        continue
                with open(f"/proc/{p}/cmdline", "rb") as f:
                    if b"resource_tracker" not in f.read():
                        out.append(int(p))
            except (OSError, ValueError, IndexError):
                pass
    return out


def _state(pid: int) -> str | None:
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0]
    except OSError:
        return None


def test_a_killed_embedded_worker_is_reported_reaped_and_restarted(tmp_path, builtin_dir) -> None:
    stack = Stack(tmp_path / "var", builtin_dir, None)
    stack.data_dir.mkdir()
    try:
        stack.start_server("--workers", "1")
        with stack.client() as c:
            assert "1/1 embedded worker(s) alive" in c.get("/readyz").json()["checks"]["workers"]
            seen_dead, killed = None, []
            deadline = time.monotonic() + HANG_S * WAIT_SCALE
            while seen_dead is None:  # each quick death doubles the restart delay (1, 2, 4 s)
                (old,) = _children(stack.server.pid)
                os.kill(old, signal.SIGKILL)
                killed.append(old)
                while True:
                    r = c.get("/readyz", timeout=30)
                    if r.status_code == 503 and seen_dead is None:
                        seen_dead = r.json()["checks"]["workers"]
                    if r.status_code == 200 and f"{len(killed)} restart(s)" in \
                            r.json()["checks"]["workers"]:
                        break
                    assert time.monotonic() < deadline, f"never restarted: {r.json()}"
                    time.sleep(0.02)
            assert "0/1 embedded worker(s) alive" in seen_dead
            assert any(f"worker pid {pid} " in seen_dead for pid in killed), seen_dead
            assert all(_state(pid) is None for pid in killed)  # reaped, not zombies
            (new,) = _children(stack.server.pid)
            assert new not in killed
            job_id = c.post("/v1/synthesize", json={"phonemes": phonemes(),
                                                    "wait_s": 0}).json()["id"]
            assert wait_status(c, job_id, ("succeeded", "failed"))["status"] == "succeeded"
    finally:
        stack.stop()


def test_a_stopped_embedded_worker_is_not_ready(tmp_path, builtin_dir) -> None:
    """Issue 26 item 4: a worker process that exists but does nothing (SIGSTOP) made /readyz
    answer 200 "1/1 alive" for 40 s while a job stayed queued. Readiness comes from the
    worker's heartbeat: 503 within a few seconds, ready again once it runs (SIGCONT)."""
    stack = Stack(tmp_path / "var", builtin_dir, None)
    stack.data_dir.mkdir()
    try:
        stack.start_server("--workers", "1")
        with stack.client() as c:
            (worker,) = _children(stack.server.pid)
            os.kill(worker, signal.SIGSTOP)
            try:
                r = wait_until(lambda: (r := c.get("/readyz")).status_code == 503 and r,
                               "503 from /readyz for a stopped worker", bound_s=15)
                assert "no heartbeat" in r.json()["checks"]["workers"], r.json()
            finally:
                os.kill(worker, signal.SIGCONT)
            wait_until(lambda: c.get("/readyz").status_code == 200, "ready again")
    finally:
        stack.stop()


def test_a_build_does_not_hold_up_queued_synthesis(tmp_path, builtin_dir, corpus_dir) -> None:
    """Issue 26 item 4: with the default single embedded worker, a queued 15 s utterance
    waited 22 s behind a build. Builds have their own queue and consumer thread: the
    synthesis queued after the build starts finishes before the build does."""
    stack = Stack(tmp_path / "var", builtin_dir, None)
    stack.data_dir.mkdir()
    try:
        stack.start_server("--workers", "1")
        with stack.client() as c:
            build = c.post("/v1/models", data={"name": "spk"},
                           files={"file": ("c.tgz", tar_gz(corpus_dir))}).json()["id"]
            wait_status(c, build, ("running", "succeeded", "failed"))
            job = c.post("/v1/synthesize", json={"phonemes": phonemes(15.0), "wait_s": 0,
                                                 "model": "grid-s1-arkit"}).json()["id"]
            synth = wait_status(c, job, ("succeeded", "failed"))
            built = wait_status(c, build, ("succeeded", "failed"))
            assert synth["status"] == built["status"] == "succeeded", (synth, built)
            assert synth["finished_at"] < built["finished_at"], (synth, built)
    finally:
        stack.stop()


def test_inline_requests_do_not_wait_for_a_busy_job_store(tmp_path, builtin_dir) -> None:
    """Another process holds the SQLite write lock (as a long purge did). A request that
    creates a job waits for it; inline synthesis, which never touches the store, must not."""
    stack = Stack(tmp_path / "var", builtin_dir, None)
    stack.data_dir.mkdir()
    try:
        stack.start_server("--workers", "0")
        with stack.client() as c:
            assert c.post("/v1/synthesize", json={"phonemes": phonemes()}).status_code == 200
            db = sqlite3.connect(stack.data_dir / "jobs.db", isolation_level=None)
            db.execute("BEGIN IMMEDIATE")  # the write lock, held for 3 s
            queued: list = []
            t = threading.Thread(target=lambda: queued.append(httpx.post(
                stack.url + "/v1/synthesize", json={"phonemes": phonemes(), "wait_s": 0},
                timeout=60)))
            t.start()
            time.sleep(0.3)  # the job request is now waiting for the lock
            t0 = time.monotonic()
            inline = c.post("/v1/synthesize", json={"phonemes": phonemes()})
            took = time.monotonic() - t0
            time.sleep(max(0.0, 3.0 - took))
            db.execute("COMMIT")
            db.close()
            t.join(60)
            assert inline.status_code == 200
            assert took < 1.0, f"inline request waited {took:.2f} s for the store's lock"
            assert queued and queued[0].status_code == 202
    finally:
        stack.stop()


# ---- a Redis outage ----------------------------------------------------------------------
class PrivateRedis:
    def __init__(self, folder: Path) -> None:
        if shutil.which("redis-server") is None:
            pytest.skip("redis-server is not installed")
        self.folder, self.port = folder, free_port()
        self.url = f"redis://127.0.0.1:{self.port}/0"
        self.proc: subprocess.Popen | None = None

    def start(self) -> None:
        self.proc = subprocess.Popen(
            ["redis-server", "--port", str(self.port), "--bind", "127.0.0.1", "--save", "",
             "--appendonly", "yes", "--dir", str(self.folder)], stdout=subprocess.DEVNULL)
        def pong() -> bool:
            try:
                with socket.create_connection(("127.0.0.1", self.port), 0.2) as s:
                    s.sendall(b"PING\r\n")
                    return s.recv(16).startswith(b"+PONG")
            except OSError:
                return False

        wait_until(pong, "redis-server started")

    def stop(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.terminate()  # SIGTERM: appendonly file flushed, like a restart
            self.proc.wait(10)


def _raw(sock: socket.socket, request: bytes) -> tuple[int, dict[str, str], bytes]:
    """One HTTP/1.1 exchange on an open keep-alive socket."""
    sock.sendall(request)
    data = b""
    while b"\r\n\r\n" not in data:
        chunk = sock.recv(65536)
        assert chunk, "the server closed the connection"
        data += chunk
    head, _, body = data.partition(b"\r\n\r\n")
    lines = head.decode().split("\r\n")
    headers = {k.lower(): v.strip() for k, v in (x.split(":", 1) for x in lines[1:])}
    while len(body) < int(headers.get("content-length", 0)):
        body += sock.recv(65536)
    return int(lines[0].split()[1]), headers, body


@contextlib.contextmanager
def _on_private_redis(tmp_path: Path, builtin_dir: Path,
                      workers: int) -> Iterator[tuple[PrivateRedis, Stack]]:
    """A redis-server of the test's own, ``animeme serve`` on it and ``workers`` workers."""
    redis = PrivateRedis(tmp_path)
    redis.start()
    stack = Stack(tmp_path / "var", builtin_dir, redis.url)
    stack.data_dir.mkdir()
    try:
        stack.start_server("--workers", "0")
        for _ in range(workers):
            stack.start_worker()
        yield redis, stack
    finally:
        stack.stop()
        redis.stop()


def test_a_redis_outage_is_503_with_the_envelope_and_the_connection_kept(
        tmp_path, builtin_dir, corpus_dir) -> None:
    with _on_private_redis(tmp_path, builtin_dir, workers=1) as (redis, stack):
        port = stack.port
        body = httpx.Request("POST", "/", json={"phonemes": phonemes(), "wait_s": 0}).read()
        post = (f"POST /v1/synthesize HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n"
                f"Content-Type: application/json\r\nContent-Length: {len(body)}\r\n\r\n"
                ).encode() + body
        health = f"GET /healthz HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n\r\n".encode()
        with socket.create_connection(("127.0.0.1", port)) as sock:
            assert _raw(sock, post)[0] == 202
            redis.stop()
            outage_t0 = time.monotonic()
            status, headers, text = _raw(sock, post)
            assert status == 503, text
            assert headers["content-type"] == "application/json" and "retry-after" in headers
            import json
            err = json.loads(text)["error"]
            assert err["type"] == "StoreUnavailable" and "unavailable" in err["message"]
            assert _raw(sock, health)[0] == 200  # same connection, still open
        with httpx.Client(base_url=stack.url, timeout=30) as c:
            r = c.post("/v1/models", data={"name": "spk"},
                       files={"file": ("c.tgz", tar_gz(corpus_dir))})
            assert r.status_code == 503 and r.json()["error"]["type"] == "StoreUnavailable"
            uploads = stack.data_dir / "models" / ".uploads"
            assert not uploads.exists() or list(uploads.iterdir()) == []  # nothing left staged
            assert c.get("/readyz").status_code == 503
            time.sleep(max(0.0, 4.0 - (time.monotonic() - outage_t0)))  # a 4 s outage
            redis.start()
            wait_until(lambda: c.get("/readyz").status_code == 200,
                       "ready after Redis came back", interval=0.2)
            job_id = c.post("/v1/synthesize", json={"phonemes": phonemes(),
                                                    "wait_s": 0}).json()["id"]
            assert wait_status(c, job_id, ("succeeded", "failed"))["status"] == "succeeded"
        log = stack.log("worker0")
        assert log.count("Traceback") <= 1, log  # one line per outage, not a flood


def test_readyz_answers_in_a_second_or_two_while_redis_hangs(tmp_path, builtin_dir) -> None:
    """Issue 26 item 8: with Redis hung (SIGSTOP: connections open, no answers) /readyz took
    10 s (the store's socket timeout); its probe has its own 1 s timeout."""
    with _on_private_redis(tmp_path, builtin_dir, workers=0) as (redis, stack), \
            stack.client() as c:
        os.kill(redis.proc.pid, signal.SIGSTOP)
        try:
            t0 = time.monotonic()
            r = c.get("/readyz")
            took = time.monotonic() - t0
        finally:
            os.kill(redis.proc.pid, signal.SIGCONT)
        assert r.status_code == 503 and took < 4.0, (r.status_code, took)


def test_redis_results_are_compressed_capped_oldest_first_and_queued_jobs_indexed(redis_db):
    from worker.jobs import RedisJobStore, ResultExpired

    store = RedisJobStore(REDIS_URL, result_ttl_s=3600)
    ids = []
    for _ in range(30):
        job = store.create("synthesize", {})
        assert store.queued_before(time.time() + 1)[-1] == job.id
        store.claim(job.id, "w")
        store.finish(job.id, "w", "application/json", b"[" + b"0.125," * 4000 + b"1]")
        ids.append(job.id)
    assert store.queued_before(time.time() + 1) == []  # claimed jobs leave the index
    one = store.result_bytes() / 30
    assert one < 24_001 / 5  # stored compressed
    assert redis_db.ttl(f"animeme:job:{ids[0]}:result") <= 3600
    for job_id in ids:  # the cap drops read results only (issue 26 item 6)
        store.result(job_id)
    store.maintain(ttl_s=7 * 86400, result_ttl_s=3600, max_results_bytes=int(10.5 * one))
    kept = [j for j in ids if redis_db.exists(f"animeme:job:{j}:result")]
    assert kept == ids[-10:] and store.result_bytes() <= 10.5 * one
    with pytest.raises(ResultExpired):
        store.result(ids[0])
    assert store.result(ids[-1])[1] == b"[" + b"0.125," * 4000 + b"1]"
    queued = store.create("synthesize", {})
    assert store.fail(queued.id, "cancelled") and store.queued_before(time.time() + 1) == []


def test_redis_finished_records_are_kept_within_the_count_cap_oldest_first(redis_db):
    """max_records bounds the job hashes by count (besides their TTL): the oldest finished
    go first with their results; a running job and a record whose result nobody has read
    stay; index entries of records that expired by their TTL are dropped."""
    from worker.jobs import RedisJobStore

    store = RedisJobStore(REDIS_URL, ttl_s=3600)
    ids = []
    for i in range(30):
        job = store.create("synthesize", {})
        store.claim(job.id, "w")
        store.finish(job.id, "w", "application/json", b"[1]")
        if i != 2:
            store.result(job.id)
        ids.append(job.id)
    running = store.create("synthesize", {})
    store.claim(running.id, "w")
    failed = store.create("synthesize", {})
    store.fail(failed.id, "bad input")  # the newest finished record
    redis_db.zadd("animeme:finished", {"expired-long-ago": time.time() - 7200})
    done = store.maintain(ttl_s=3600, result_ttl_s=3600, max_results_bytes=1 << 40,
                          max_records=10, batch=7)
    left = {k.decode().split(":")[2] for k in redis_db.scan_iter("animeme:job:*")
            if not k.endswith(b":result")}
    assert left == {ids[2], *ids[-8:], failed.id, running.id} and done["jobs"] == 21
    results = {k.decode().split(":")[2] for k in redis_db.scan_iter("animeme:job:*:result")}
    assert results == {ids[2], *ids[-8:]}
    assert store.result_bytes() == 9 * int(redis_db.hget("animeme:results:sizes", ids[2]))
    assert redis_db.zcard("animeme:finished") == 10
    assert store.maintain(ttl_s=3600, result_ttl_s=3600, max_results_bytes=1 << 40,
                          max_records=10)["jobs"] == 0
