"""e2e: real ``animeme serve`` (uvicorn) and ``animeme worker`` processes, real Redis.

Redis is the local server at 127.0.0.1:6379, database 7 (``ANIMEME_E2E_REDIS_URL`` to
change it), flushed before and after. Without a reachable Redis the Redis tests are skipped
with the reason (CI must start redis-server first).
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path
from typing import Callable, Iterator, TypeVar

import httpx
import pytest

T = TypeVar("T")

REDIS_URL = os.environ.get("ANIMEME_E2E_REDIS_URL", "redis://127.0.0.1:6379/7")
REPO = Path(__file__).resolve().parents[2]
# Waits are on conditions; their bounds only catch a hang, so they are generous for a loaded
# machine (a tuned upload build took over 30 s with four other suites on 2 cores) and
# scale with ANIMEME_TEST_WAIT_SCALE.
WAIT_SCALE = float(os.environ.get("ANIMEME_TEST_WAIT_SCALE", "1"))
STALL_S = 180.0    # a job whose status, stage and progress do not change for this long hangs
HANG_S = 120.0     # any other condition (a process starts, a file goes) within this


def wait_until(condition: Callable[[], T], what: str, bound_s: float = HANG_S,
               interval: float = 0.05) -> T:
    """Poll ``condition`` until it returns a truthy value (returned); AssertionError naming
    ``what`` after ``bound_s * WAIT_SCALE`` seconds."""
    deadline = time.monotonic() + bound_s * WAIT_SCALE
    while not (got := condition()):
        if time.monotonic() > deadline:
            raise AssertionError(f"{what}: not within {bound_s * WAIT_SCALE:g} s")
        time.sleep(interval)
    return got


def wait_job_done(read: Callable[[], dict], statuses: tuple[str, ...] = ("succeeded", "failed"),
                  interval: float = 0.05) -> dict:
    """Poll a job (``read()`` -> its JSON) until its status is one of ``statuses``. It may
    take as long as it needs while it moves; AssertionError once its status, stage and
    progress stayed the same for ``STALL_S * WAIT_SCALE`` seconds (a hang, not a slow box)."""
    last, since = None, time.monotonic()
    while True:
        job = read()   # an error reply (a 503 of a busy store) is not the job: read again
        if job.get("status") in statuses:
            return job
        state = (job.get("status"), job.get("stage"), job.get("progress"), job.get("attempts"))
        if state != last:
            last, since = state, time.monotonic()
        elif time.monotonic() - since > STALL_S * WAIT_SCALE:
            raise AssertionError(f"job {job.get('id')} stalled {STALL_S * WAIT_SCALE:g} s "
                                 f"as {job.get('status')}: {str(job)[:500]}")
        time.sleep(interval)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def redis_db():
    redis = pytest.importorskip("redis")
    r = redis.Redis.from_url(REDIS_URL)
    try:
        r.ping()
    except redis.ConnectionError as e:
        pytest.skip(f"no Redis at {REDIS_URL}: {e}")
    r.flushdb()
    yield r
    r.flushdb()
    r.close()


class Stack:
    """Processes of one deployment sharing a data dir (and Redis, when set)."""

    def __init__(self, data_dir: Path, builtin: Path, redis_url: str | None, **env: str) -> None:
        self.data_dir = data_dir
        self.env = {k: v for k, v in os.environ.items() if k not in (
            "ANIMEME_REDIS_URL", "ANIMEME_API_KEYS", "ANIMEME_MODEL_DIR",
            "PROMETHEUS_MULTIPROC_DIR")}
        self.env.update(OPENBLAS_NUM_THREADS="1", ANIMEME_DATA_DIR=str(data_dir),
                        ANIMEME_BUILTIN_MODEL_DIR=str(builtin), ANIMEME_JOB_STALE_S="2",
                        ANIMEME_JOB_HEARTBEAT_S="0.3", **env)
        if redis_url:
            self.env["ANIMEME_REDIS_URL"] = redis_url
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.server: subprocess.Popen | None = None
        self.workers: list[subprocess.Popen] = []
        self._logs: list = []

    def _spawn(self, args: list[str], name: str) -> subprocess.Popen:
        log = open(self.data_dir / f"{name}.log", "ab")
        self._logs.append(log)
        return subprocess.Popen([sys.executable, "-m", "animeme_cli.main", *args], env=self.env,
                                cwd=self.data_dir, stdout=log, stderr=subprocess.STDOUT)

    def start_server(self, *extra: str) -> None:
        self.server = self._spawn(["serve", "--port", str(self.port), *extra], "serve")

        def ready() -> bool:
            if self.server.poll() is not None:
                raise RuntimeError("animeme serve exited:\n" + self.log("serve"))
            try:
                return httpx.get(self.url + "/readyz", timeout=2).status_code == 200
            except httpx.HTTPError:
                return False

        wait_until(ready, "animeme serve ready", interval=0.1)

    def start_worker(self) -> subprocess.Popen:
        p = self._spawn(["worker"], f"worker{len(self.workers)}")
        self.workers.append(p)
        return p

    def log(self, name: str) -> str:
        p = self.data_dir / f"{name}.log"
        return p.read_text(errors="replace")[-4000:] if p.exists() else ""

    def kill_server(self) -> None:
        if self.server is not None and self.server.poll() is None:
            self.server.kill()
            self.server.wait()

    def stop(self) -> None:
        for p in [self.server, *self.workers]:
            if p is not None and p.poll() is None:
                p.send_signal(signal.SIGINT)
        for p in [self.server, *self.workers]:
            if p is None:
                continue
            try:
                p.wait(15)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        for log in self._logs:
            log.close()

    def client(self) -> httpx.Client:
        return httpx.Client(base_url=self.url, timeout=30)


@pytest.fixture
def redis_stack(tmp_path, builtin_dir, redis_db) -> Iterator[Stack]:
    """``animeme serve`` on Redis (no embedded workers) + 2 ``animeme worker`` processes."""
    stack = Stack(tmp_path / "var", builtin_dir, REDIS_URL)
    stack.data_dir.mkdir()
    try:
        stack.start_server("--workers", "0")
        stack.start_worker()
        stack.start_worker()
        yield stack
    finally:
        stack.stop()


def wait_status(c: httpx.Client, job_id: str, statuses: tuple[str, ...],
                interval: float = 0.05) -> dict:
    """Wait until the job's status is one of ``statuses`` (``wait_job_done``)."""
    return wait_job_done(lambda: c.get(f"/v1/jobs/{job_id}").json(), statuses, interval)
