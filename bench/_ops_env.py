"""What ``bench/ops.py``'s items share: processes of a checkout (``animeme serve``/``worker``
with a private data dir), a private ``redis-server``, and their state read from ``/proc``."""

from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx
from _common import wait_ready  # noqa: E402  (bench/ is this script's folder)

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from bench.service import free_port  # noqa: E402


class Env:
    def __init__(self, repo: Path, python: str, root: Path) -> None:
        self.repo, self.python, self.root = repo, python, root

    def env(self, data: Path, **kw: str) -> dict[str, str]:
        e = {k: v for k, v in os.environ.items() if not k.startswith("ANIMEME_")}
        e.update(PYTHONPATH=str(self.repo), OPENBLAS_NUM_THREADS="1", ANIMEME_DATA_DIR=str(data),
                 ANIMEME_JOB_STALE_S="2", ANIMEME_JOB_HEARTBEAT_S="0.3")
        e.update(kw)
        return e

    def spawn(self, args: list[str], data: Path, name: str, **kw: str) -> subprocess.Popen:
        log = open(data / f"{name}.log", "ab")
        return subprocess.Popen([self.python, "-m", "animeme_cli.main", *args], cwd=data,
                                env=self.env(data, **kw), stdout=log, stderr=subprocess.STDOUT)

    def py(self, code: str, data: Path, **kw: str) -> str:
        return subprocess.run([self.python, "-c", code], cwd=data, env=self.env(data, **kw),
                              capture_output=True, text=True, check=True).stdout


def serve(env: Env, data: Path, *extra: str, **kw: str) -> tuple[subprocess.Popen, str]:
    port = free_port()
    p = env.spawn(["serve", "--port", str(port), *extra], data, "serve", **kw)
    url = f"http://127.0.0.1:{port}"
    wait_ready(p, url, data / "serve.log")
    return p, url


def stop(*procs: subprocess.Popen | None) -> None:
    for p in procs:
        if p is not None and p.poll() is None:
            p.send_signal(signal.SIGINT)
    for p in procs:
        if p is not None:
            try:
                p.wait(20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


def children(pid: int) -> list[int]:
    out = []
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                f = open(f"/proc/{d}/stat").read().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(f[1]) == pid:
                out.append(int(d))
    return out


def state(pid: int) -> str:
    try:
        return open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()[0]
    except OSError:
        return "gone"


def hwm_mb(pid: int) -> float:
    try:
        for line in open(f"/proc/{pid}/status"):
            if line.startswith("VmHWM"):
                return int(line.split()[1]) / 1024
    except OSError:
        pass
    return float("nan")


def db_mb(data: Path) -> float:
    return sum(p.stat().st_size for p in (data / "jobs.db", data / "jobs.db-wal")
               if p.exists()) / 2**20


def wait_job(c: httpx.Client, job_id: str, timeout: float) -> dict:
    deadline = time.monotonic() + timeout
    while True:
        job = c.get(f"/v1/jobs/{job_id}").json()
        if job.get("status") in ("succeeded", "failed") or time.monotonic() > deadline:
            return job
        time.sleep(0.1)


class Redis:
    def __init__(self, folder: Path) -> None:
        self.folder, self.port = folder, free_port()
        self.url = f"redis://127.0.0.1:{self.port}/0"
        self.proc: subprocess.Popen | None = None

    def start(self) -> "Redis":
        self.proc = subprocess.Popen(["redis-server", "--port", str(self.port), "--save", "",
                                      "--appendonly", "yes", "--dir", str(self.folder)],
                                     stdout=subprocess.DEVNULL)
        for _ in range(100):
            try:
                with socket.create_connection(("127.0.0.1", self.port), 0.2):
                    time.sleep(0.2)
                    return self
            except OSError:
                time.sleep(0.05)
        raise RuntimeError("redis-server did not start")

    def stop(self) -> None:
        if self.proc and self.proc.poll() is None:
            self.proc.terminate()
            self.proc.wait()


def redis_stack(env: Env, tmp: Path, name: str, corpus_utterances: int = 0) -> tuple:
    """A private redis-server, ``serve --workers 0`` on it and one ``animeme worker``:
    (data dir, redis, server, url, worker, corpus archive or None)."""
    data = tmp / name
    data.mkdir()
    archive = None
    if corpus_utterances:
        env.py(f"from model_store.corpus import write_corpus; from model_store.synthetic import "
               f"synthetic_corpus; write_corpus({str(data / 'corpus')!r}, "
               f"synthetic_corpus({corpus_utterances}, seed=5))", data)
        archive = Path(shutil.make_archive(str(data / "corpus"), "gztar", data, "corpus"))
    redis = Redis(data).start()
    srv, url = serve(env, data, "--workers", "0", ANIMEME_REDIS_URL=redis.url)
    w = env.spawn(["worker"], data, "w1", ANIMEME_REDIS_URL=redis.url)
    return data, redis, srv, url, w, archive


def replace_worker(env: Env, data: Path, w: subprocess.Popen, redis: Redis) -> subprocess.Popen:
    """SIGKILL worker ``w`` and start another on the same Redis."""
    os.kill(w.pid, signal.SIGKILL)
    w.wait()
    return env.spawn(["worker"], data, "w2", ANIMEME_REDIS_URL=redis.url)


def phones(n: int, each: float) -> list[dict]:
    cyc = ["B", "AA1", "M", "IY1", "S", "OW1"]
    return [{"phoneme": cyc[i % 6], "start": round(i * each, 6), "end": round((i + 1) * each, 6)}
            for i in range(n)]



def exchange(sock: socket.socket, req: bytes) -> str:
    """Send one raw HTTP request on ``sock``; the reply's status and content type, or what failed."""
    sock.sendall(req)
    data = b""
    try:
        while b"\r\n\r\n" not in data:
            chunk = sock.recv(65536)
            if not chunk:
                return "connection closed"
            data += chunk
    except OSError as e:
        return type(e).__name__
    head = data.split(b"\r\n\r\n")[0].decode(errors="replace").split("\r\n")
    ctype = next((h.split(":", 1)[1].strip() for h in head if h.lower().startswith("content-type")), "")
    return f"{head[0].split(' ', 1)[1]} ({ctype})"
