"""Load test of the HTTP service on loopback: N concurrent clients (async httpx) posting a
3 s utterance to /v1/synthesize; prints p50/p90/p99 latency and requests/s.

    OPENBLAS_NUM_THREADS=1 .venv/bin/python bench/service.py                 # embedded + redis
    .venv/bin/python bench/service.py --backend embedded --clients 50 --rate 300 --seconds 10
    .venv/bin/python bench/service.py --url http://127.0.0.1:8000             # a running server

Two ways to load it:
- ``--rate R`` (open loop): the clients together send R requests/s on a fixed schedule, and
  latency is measured from each request's scheduled time (no coordinated omission). This is
  what the targets mean: p50 <= 10 ms, p99 <= 30 ms with 50 clients at >= 300 req/s.
- no ``--rate`` (closed loop): each client sends its next request when the last returns;
  this finds the throughput ceiling (latency is then clients / throughput by Little's law).

``--path queue`` sets ``ANIMEME_INLINE_MAX_DURATION_S=0`` so every request is a queued job
(to measure the queue round trip); the default ``inline`` is what the service does for
short utterances. The load generator shares the machine's cores with the server: on a
2-core box it takes a large share of one core, so figures are conservative. Never asserted
in tests.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx
from _common import wait_ready  # noqa: E402  (bench/ is this script's folder)

REPO = Path(__file__).resolve().parents[1]
REDIS_BENCH_URL = "redis://127.0.0.1:6379/8"


# A GRID-style sentence ("bin blue at f two now"): 3 s, phones every GRID model knows.
GRID_SENTENCE = "B IH N B L UW AE T EH F T UW N AW".split()


def utterance(seconds: float = 3.0) -> list[dict]:
    """SIL, the sentence's 16 phones spread evenly, SIL: ``seconds`` long."""
    lead, tail = 0.5, 0.3
    step = (seconds - lead - tail) / len(GRID_SENTENCE)
    out = [{"phoneme": "SIL", "start": 0.0, "end": lead}]
    for i, p in enumerate(GRID_SENTENCE):
        out.append({"phoneme": p, "start": round(lead + i * step, 4),
                    "end": round(lead + (i + 1) * step, 4)})
    out.append({"phoneme": "SIL", "start": out[-1]["end"], "end": seconds})
    return out


def tree_cpu(pid: int) -> float:
    """CPU seconds (user + system) of ``pid`` and its descendants, from /proc."""
    tck = os.sysconf("SC_CLK_TCK")
    stats = {}
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                with open(f"/proc/{d}/stat") as fh:
                    f = fh.read().rsplit(")", 1)[1].split()
            except OSError:
                continue
            stats[int(d)] = (int(f[1]), (int(f[11]) + int(f[12])) / tck)
    keep, total, frontier = {pid}, 0.0, [pid]
    while frontier:
        parent = frontier.pop()
        total += stats.get(parent, (0, 0.0))[1]
        for child, (ppid, _) in stats.items():
            if ppid == parent and child not in keep:
                keep.add(child)
                frontier.append(child)
    return total


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def synthetic_builtin(folder: Path) -> Path:
    """SYNTHETIC stand-ins for the built-in models, when the real ones are not installed."""
    from animeme.assemble import build_untuned
    from model_store.format import save_model
    from model_store.synthetic import synthetic_corpus

    folder.mkdir(parents=True, exist_ok=True)
    save_model(build_untuned(synthetic_corpus(100, seed=3), name="grid-s1"), folder / "grid-s1.h5")
    save_model(build_untuned(synthetic_corpus(100, seed=4, kind="weights"), name="grid-s1-arkit"),
               folder / "grid-s1-arkit.h5")
    return folder


class Server:
    """``animeme serve`` (+ workers) in a subprocess, on a free port, in a temp data dir."""

    def __init__(self, backend: str, path: str, api_workers: int, workers: int,
                 builtin: Path | None, data_dir: Path) -> None:
        self.backend = backend
        self.port = free_port()
        env = dict(os.environ, OPENBLAS_NUM_THREADS="1", ANIMEME_DATA_DIR=str(data_dir))
        env.pop("ANIMEME_REDIS_URL", None)
        env.pop("ANIMEME_API_KEYS", None)
        if builtin is not None:
            env["ANIMEME_BUILTIN_MODEL_DIR"] = str(builtin)
        if path == "queue":
            env["ANIMEME_INLINE_MAX_DURATION_S"] = "0"
        if backend == "redis":
            import redis

            redis.Redis.from_url(REDIS_BENCH_URL).flushdb()
            env["ANIMEME_REDIS_URL"] = REDIS_BENCH_URL
        cmd = [sys.executable, "-m", "animeme_cli.main", "serve", "--port", str(self.port),
               "--api-workers", str(api_workers), "--workers", str(workers)]
        self.log = open(data_dir / "serve.log", "wb")
        self.proc = subprocess.Popen(cmd, env=env, stdout=self.log, stderr=subprocess.STDOUT,
                                     cwd=data_dir)
        self.url = f"http://127.0.0.1:{self.port}"
        wait_ready(self.proc, self.url, data_dir / "serve.log", timeout_s=60)

    def stop(self) -> None:
        self.proc.send_signal(signal.SIGINT)
        try:
            self.proc.wait(20)
        except subprocess.TimeoutExpired:
            self.proc.kill()
        self.log.close()
        if self.backend == "redis":
            import redis

            redis.Redis.from_url(REDIS_BENCH_URL).flushdb()


class RawConnection:
    """A minimal keep-alive HTTP/1.1 client on asyncio streams.

    httpx's AsyncClient costs ~5 ms of CPU per request with 50 pooled connections here,
    more than the server's work, so on a 2-core box it would measure itself; this costs
    ~0.1 ms. It only speaks what the bench needs: POST with Content-Length, replies with
    Content-Length.
    """

    def __init__(self, host: str, port: int, headers: dict) -> None:
        self.host, self.port = host, port
        self.extra = "".join(f"{k}: {v}\r\n" for k, v in headers.items())
        self.reader: asyncio.StreamReader | None = None
        self.writer: asyncio.StreamWriter | None = None

    async def post(self, path: str, payload: bytes) -> int:
        if self.writer is None:
            self.reader, self.writer = await asyncio.open_connection(self.host, self.port)
        head = (f"POST {path} HTTP/1.1\r\nHost: {self.host}\r\nContent-Type: application/json"
                f"\r\nContent-Length: {len(payload)}\r\n{self.extra}\r\n").encode()
        self.writer.write(head + payload)
        assert self.reader is not None
        raw = await self.reader.readuntil(b"\r\n\r\n")
        status = int(raw[9:12])
        length = 0
        for line in raw.split(b"\r\n")[1:]:
            if line[:15].lower() == b"content-length:":
                length = int(line[15:])
        await self.reader.readexactly(length)
        return status

    def close(self) -> None:
        if self.writer is not None:
            self.writer.close()


async def run_load(url: str, body: dict, clients: int, seconds: float, rate: float | None,
                   headers: dict, server_pid: int | None = None, client_kind: str = "raw"
                   ) -> dict:
    lat: list[float] = []
    errors: dict[str, int] = {}
    limits = httpx.Limits(max_connections=clients, max_keepalive_connections=clients)
    u = httpx.URL(url)
    conns = [RawConnection(u.host, u.port or 80, headers) for _ in range(clients)]
    async with httpx.AsyncClient(base_url=url, limits=limits, timeout=30, headers=headers) as c:
        payload = json.dumps(body).encode()
        for _ in range(3):  # warm up every connection (and so every API process)
            await asyncio.gather(*(conn.post("/v1/synthesize", payload) for conn in conns))
        hdrs = {"content-type": "application/json"}
        cpu0 = time.process_time()
        srv0 = tree_cpu(server_pid) if server_pid else 0.0
        t_start = time.perf_counter()
        t_end = t_start + seconds

        async def one(scheduled: float, i: int) -> None:
            try:
                if client_kind == "raw":
                    key = str(await conns[i].post("/v1/synthesize", payload))
                else:
                    key = str((await c.post("/v1/synthesize", content=payload,
                                            headers=hdrs)).status_code)
            except (httpx.HTTPError, OSError, asyncio.IncompleteReadError) as e:
                key = type(e).__name__
                conns[i].close()
                conns[i] = RawConnection(u.host, u.port or 80, headers)
            if key == "200":
                lat.append(time.perf_counter() - scheduled)
            else:
                errors[key] = errors.get(key, 0) + 1

        async def client(i: int) -> None:
            if rate is None:
                while time.perf_counter() < t_end:
                    await one(time.perf_counter(), i)
                return
            period = clients / rate
            nxt = t_start + period * i / clients
            while nxt < t_end:
                delay = nxt - time.perf_counter()
                if delay > 0:
                    await asyncio.sleep(delay)
                await one(nxt, i)
                nxt += period

        await asyncio.gather(*(client(i) for i in range(clients)))
        wall = time.perf_counter() - t_start
        client_cpu = time.process_time() - cpu0
        server_cpu = tree_cpu(server_pid) - srv0 if server_pid else float("nan")
        for conn in conns:
            conn.close()
    lat.sort()
    n = max(1, len(lat) + sum(errors.values()))

    def q(p: float) -> float:
        return 1e3 * lat[min(len(lat) - 1, int(p * len(lat)))] if lat else float("nan")

    return {"requests": len(lat), "errors": errors, "rps": len(lat) / wall,
            "p50_ms": q(0.50), "p90_ms": q(0.90), "p99_ms": q(0.99), "max_ms": q(1.0),
            "mean_ms": 1e3 * statistics.fmean(lat) if lat else float("nan"),
            "client_cpu_ms": 1e3 * client_cpu / n, "server_cpu_ms": 1e3 * server_cpu / n}


def report(label: str, res: dict) -> None:
    err = f" errors {res['errors']}" if res["errors"] else ""
    print(f"{label:<48} {res['rps']:7.1f} req/s  p50 {res['p50_ms']:6.1f} ms  "
          f"p90 {res['p90_ms']:6.1f} ms  p99 {res['p99_ms']:6.1f} ms  max {res['max_ms']:6.1f} ms"
          f"  (n={res['requests']}; cpu/req server {res['server_cpu_ms']:.2f} ms, "
          f"client {res['client_cpu_ms']:.2f} ms){err}", flush=True)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--url", help="bench a running server instead of starting one")
    ap.add_argument("--backend", choices=("embedded", "redis", "both"), default="both")
    ap.add_argument("--path", choices=("inline", "queue", "both"), default="inline")
    ap.add_argument("--clients", type=int, default=50)
    ap.add_argument("--rate", type=float, action="append",
                    help="open-loop total req/s (repeatable); omit for closed loop")
    ap.add_argument("--closed", action="store_true", help="also run a closed-loop pass")
    ap.add_argument("--seconds", type=float, default=8.0)
    ap.add_argument("--model", default="default", help="model reference to synthesise with")
    ap.add_argument("--output", default="curves", choices=("curves", "csv", "glb"))
    ap.add_argument("--api-workers", type=int, default=1)
    ap.add_argument("--workers", type=int, default=1, help="queue worker processes")
    ap.add_argument("--builtin-dir", type=Path, default=None,
                    help="serve the built-in models from this folder (NAME.h5 files)")
    ap.add_argument("--synthetic", action="store_true",
                    help="use SYNTHETIC stand-in built-in models even if real ones exist")
    ap.add_argument("--api-key", default=None)
    ap.add_argument("--client", choices=("raw", "httpx"), default="raw",
                    help="load generator: a minimal asyncio HTTP/1.1 client (default) or "
                    "httpx.AsyncClient (heavier: ~5 ms CPU per request at 50 connections)")
    args = ap.parse_args(argv)
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

    body = {"phonemes": utterance(3.0), "model": args.model, "output": args.output}
    headers = {"X-API-Key": args.api_key} if args.api_key else {}
    rates = args.rate or []
    passes: list[float | None] = list(rates) + ([None] if args.closed or not rates else [])
    print(f"# {os.cpu_count()} CPUs, {args.clients} clients, {args.seconds:g} s per pass, "
          f"3 s utterance ({len(body['phonemes'])} phones, 60 fps), model {args.model}, "
          f"output {args.output}", flush=True)

    if args.url:
        for rate in passes:
            res = asyncio.run(run_load(args.url, body, args.clients, args.seconds, rate, headers,
                                       client_kind=args.client))
            report(f"{args.url} {'closed' if rate is None else f'rate {rate:g}'}", res)
        return 0

    with tempfile.TemporaryDirectory(prefix="animeme-bench-") as tmp:
        tmp_path = Path(tmp)
        builtin = args.builtin_dir
        from model_store.registry import BUILTIN_DIR

        if builtin is None and (args.synthetic or not (BUILTIN_DIR / "grid-s1.h5").is_file()):
            builtin = synthetic_builtin(tmp_path / "builtin")
            print("# built-in models missing (or --synthetic): using SYNTHETIC stand-ins",
                  flush=True)
        backends = ("embedded", "redis") if args.backend == "both" else (args.backend,)
        paths = ("inline", "queue") if args.path == "both" else (args.path,)
        for backend in backends:
            for path in paths:
                data = tmp_path / f"{backend}-{path}"
                data.mkdir()
                server = Server(backend, path, args.api_workers, args.workers, builtin, data)
                try:
                    for rate in passes:
                        res = asyncio.run(run_load(server.url, body, args.clients, args.seconds,
                                                   rate, headers, server.proc.pid,
                                                   args.client))
                        mode = "closed loop" if rate is None else f"open loop {rate:g}/s"
                        report(f"{backend}/{path} api={args.api_workers} {mode}", res)
                finally:
                    server.stop()
    return 0


if __name__ == "__main__":
    sys.exit(main())
