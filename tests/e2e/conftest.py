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
from typing import Iterator

import httpx
import pytest

REDIS_URL = os.environ.get("ANIMEME_E2E_REDIS_URL", "redis://127.0.0.1:6379/7")
REPO = Path(__file__).resolve().parents[2]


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
        deadline = time.monotonic() + 60
        while True:
            try:
                if httpx.get(self.url + "/readyz", timeout=2).status_code == 200:
                    return
            except httpx.HTTPError:
                pass
            if self.server.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError("animeme serve did not become ready:\n" + self.log("serve"))
            time.sleep(0.1)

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


def wait_status(c: httpx.Client, job_id: str, statuses: tuple[str, ...], timeout: float = 60,
                interval: float = 0.05) -> dict:
    deadline = time.monotonic() + timeout
    while True:
        job = c.get(f"/v1/jobs/{job_id}").json()
        if job["status"] in statuses:
            return job
        if time.monotonic() > deadline:
            raise AssertionError(f"job {job_id} still {job['status']} after {timeout} s: {job}")
        time.sleep(interval)
