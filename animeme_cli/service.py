"""``animeme serve``, ``animeme worker`` and ``animeme models`` (registered by ``animeme_cli.main``).

``serve`` runs the API under uvicorn. On the embedded backend (no ``ANIMEME_REDIS_URL``) it
also starts ``--workers`` worker processes on the SQLite queue and stops them when it
exits; with Redis, run ``animeme worker`` processes anywhere that shares the model
directory. With no API keys configured the service is open and binds to localhost only.
"""

from __future__ import annotations

import argparse
import contextlib
import ipaddress
import logging
import os
import signal
import subprocess
import sys
from typing import Any

WS_MAX_FACTOR = 4   # the WebSocket protocol's message cap, in max_stream_message_bytes
KEEP_ALIVE_S = 75     # as nginx's keepalive_timeout; idle connections are cheap, reconnect races are not

logger = logging.getLogger("animeme.service")


def register(subparsers: Any) -> None:
    """Add ``serve`` and ``worker`` to the ``animeme`` command's subparsers."""
    s = subparsers.add_parser("serve", help="run the HTTP API (embedded queue unless "
                              "ANIMEME_REDIS_URL is set)")
    s.add_argument("--host", default="127.0.0.1", help="bind address (default 127.0.0.1)")
    s.add_argument("--port", type=int, default=8000, help="port (default 8000)")
    s.add_argument("--workers", type=int, default=None,
                   help="job worker processes to start (default: ANIMEME_EMBEDDED_WORKERS on "
                   "the embedded queue, 0 with Redis)")
    s.add_argument("--api-workers", type=int, default=None,
                   help="uvicorn worker processes for the API (default ANIMEME_API_WORKERS, 1)")
    s.add_argument("--access-log", action="store_true", help="log every request")
    s.set_defaults(func=cmd_serve)

    w = subparsers.add_parser("worker", help="consume queued jobs (synthesis, model builds)")
    w.add_argument("--threads", type=int, default=None,
                   help="job threads in this process (default ANIMEME_WORKER_THREADS)")
    w.add_argument("--metrics-port", type=int, default=None,
                   help="serve this worker's Prometheus metrics on this port")
    w.set_defaults(func=cmd_worker)

    m = subparsers.add_parser("models", help="the model registry: list, add a version, set "
                              "the default, delete a version")
    msub = m.add_subparsers(dest="models_command", required=True)
    msub.add_parser("list", help="every version (name@version, kind, default)").set_defaults(
        func=cmd_models_list)
    a = msub.add_parser("add", help="register MODEL.h5 as the next version of NAME")
    a.add_argument("name")
    a.add_argument("file")
    a.add_argument("--default", action="store_true", help="then point `default` at it")
    a.set_defaults(func=cmd_models_add)
    d = msub.add_parser("default", help="point `default` at REF (name or name@version)")
    d.add_argument("ref")
    d.set_defaults(func=cmd_models_default)
    r = msub.add_parser("rm", help="delete NAME VERSION (not the default, not a built-in)")
    r.add_argument("name")
    r.add_argument("version")
    r.set_defaults(func=cmd_models_rm)


def _registry() -> Any:
    from model_store.registry import Registry
    from service.settings import get_settings

    s = get_settings()
    return Registry(s.models_path, s.builtin_model_dir)


def cmd_models_list(args: argparse.Namespace) -> int:
    reg = _registry()
    default = reg.get("default").path if reg._default_resolves() else None
    for v in reg.list():
        mark = "  (default)" if v.path == default else ""
        print(f"{v.ref}\t{v.meta.get('kind', '?')}\t{len(v.meta.get('channels', []))} channels"
              f"\t{v.meta.get('created', '')}{mark}")
    return 0


def cmd_models_add(args: argparse.Namespace) -> int:
    from model_store.format import load_model
    from model_store.registry import describe_model

    meta = describe_model(load_model(args.file))  # refuses a file that is not a model
    v = _registry().register(args.name, args.file, meta=meta, make_default=args.default)
    print(f"registered {v.ref}" + (" (default)" if args.default else ""), file=sys.stderr)
    return 0


def cmd_models_default(args: argparse.Namespace) -> int:
    v = _registry().set_default(args.ref)
    print(f"default -> {v.ref}", file=sys.stderr)
    return 0


def cmd_models_rm(args: argparse.Namespace) -> int:
    v = _registry().delete(args.name, args.version)
    print(f"deleted {v.ref}", file=sys.stderr)
    return 0


def _is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def _child_env() -> dict[str, str]:
    env = dict(os.environ)
    for k in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        env.setdefault(k, "1")
    return env


def start_workers(n: int) -> list[subprocess.Popen]:
    """Start ``n`` ``animeme worker`` processes with this process's environment; each gets
    the parent-death signal, so none outlives this process."""
    from service.lifecycle import set_parent_death_signal

    cmd = [sys.executable, "-m", "animeme_cli.main", "worker"]
    return [subprocess.Popen(cmd, env=_child_env(), preexec_fn=set_parent_death_signal)
            for _ in range(n)]


class WorkerSupervisor:
    """Keeps ``n`` embedded ``animeme worker`` processes running for ``serve``.

    A worker that exits (a crash, ``kill -9``, the OOM killer) is reaped at once (no
    zombie) and started again after a back-off (1 s, doubling while it keeps dying young,
    at most 30 s); its job is retried by the reaper as for any lost worker. The state is
    written to ``status_file`` (JSON) for ``/readyz``, which reports a dead worker.
    """

    def __init__(self, n: int, status_file: Any, poll_s: float = 0.2) -> None:
        import threading

        self.n, self.status_file, self.poll_s = n, status_file, poll_s
        self.procs: list[subprocess.Popen] = []
        self.slots: list[dict[str, Any]] = []
        self._stop, self._stopped = threading.Event(), threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True, name="worker-supervisor")

    def start(self) -> "WorkerSupervisor":
        self._thread.start()  # the children are the thread's (PR_SET_PDEATHSIG follows it)
        return self

    def _spawn(self, i: int) -> None:
        import time

        p = start_workers(1)[0]
        self.procs[i] = p
        self.slots[i].update(pid=p.pid, alive=True, started_at=time.time(), restart_at=None)

    def _run(self) -> None:
        import time

        self.procs = [None] * self.n  # type: ignore[list-item]
        self.slots = [{"restarts": 0, "last_exit": None, "backoff_s": 1.0} for _ in range(self.n)]
        for i in range(self.n):
            self._spawn(i)
        self._write()
        while not self._stop.wait(self.poll_s):
            changed = False
            for i, p in enumerate(self.procs):
                slot = self.slots[i]
                rc = p.poll() if p is not None else None  # poll() reaps: no zombie
                if slot["alive"] and rc is not None:
                    young = time.time() - slot["started_at"] < 30
                    delay = slot["backoff_s"] if young else 1.0
                    slot["backoff_s"] = min(30.0, delay * 2)
                    slot.update(alive=False, last_exit=_exit_text(rc),
                                restart_at=time.time() + delay)
                    logger.warning("embedded worker %d (pid %d) %s; restarting in %g s", i,
                                   p.pid, slot["last_exit"], delay)
                    changed = True
                elif not slot["alive"] and time.time() >= slot["restart_at"]:
                    self._spawn(i)
                    slot["restarts"] += 1
                    logger.warning("embedded worker %d restarted (pid %d)", i, slot["pid"])
                    changed = True
            if changed:
                self._write()
        self._stopped.wait()  # the children die with this thread: wait for stop()

    def _write(self) -> None:
        import json
        import time

        doc = {"supervisor_pid": os.getpid(), "expected": self.n, "updated_at": time.time(),
               "workers": [{k: v for k, v in s.items() if k != "backoff_s"} for s in self.slots]}
        tmp = f"{self.status_file}.tmp"
        with open(tmp, "w") as f:
            json.dump(doc, f)
        os.replace(tmp, self.status_file)

    def stop(self) -> None:
        self._stop.set()
        try:
            stop_workers([p for p in self.procs if p is not None])
        finally:
            self._stopped.set()
            self._thread.join(5)
            with contextlib.suppress(OSError):
                os.unlink(self.status_file)


def _exit_text(rc: int) -> str:
    if rc < 0:
        with contextlib.suppress(ValueError):
            return f"was killed by {signal.Signals(-rc).name}"
    return f"exited with status {rc}"


def stop_workers(procs: list[subprocess.Popen], timeout: float = 10.0) -> None:
    for p in procs:
        if p.poll() is None:
            p.send_signal(signal.SIGINT)  # huey: graceful, finishes the running task
    for p in procs:
        try:
            p.wait(timeout)
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait()


def cmd_serve(args: argparse.Namespace) -> int:
    import uvicorn

    from service.lifecycle import SERVE_PID_ENV
    from service.settings import get_settings

    from worker.tasks import install_outage_log_filter

    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(levelname)s %(message)s")
    install_outage_log_filter()
    settings = get_settings()
    if settings.open_mode:
        if not _is_loopback(args.host):
            print(f"animeme serve: refusing to bind {args.host}: no API keys are configured "
                  "(set ANIMEME_API_KEYS, e.g. 'KEY:synthesize+admin'), and an open server "
                  "binds to localhost only", file=sys.stderr)
            return 2
        print(f"animeme serve: running OPEN (no ANIMEME_API_KEYS): anyone on this machine can "
              f"call it; bound to {args.host} only", file=sys.stderr)
    n = args.workers if args.workers is not None else (
        0 if settings.redis_url else settings.embedded_workers)
    print(f"animeme serve: backend {settings.backend}, models in {settings.models_path}, "
          f"{n} worker process(es), http://{args.host}:{args.port}", file=sys.stderr)
    _multiprocess_metrics(settings.data_dir / "prometheus")
    supervisor = None
    if n:
        status = settings.data_dir / "embedded-workers.json"
        settings.data_dir.mkdir(parents=True, exist_ok=True)
        os.environ["ANIMEME_WORKER_STATUS_FILE"] = str(status)  # read by /readyz
        get_settings.cache_clear()
        supervisor = WorkerSupervisor(n, status).start()
    os.environ[SERVE_PID_ENV] = str(os.getpid())  # uvicorn's worker processes end with this one
    try:
        uvicorn.run("service.app:app_factory", factory=True, host=args.host, port=args.port,
                    workers=args.api_workers or settings.api_workers,
                    access_log=args.access_log, log_level="info",
                    loop="auto", http="auto", timeout_graceful_shutdown=10,
                    # an idle keep-alive connection is closed after KEEP_ALIVE_S, not uvicorn's 5 s:
                    # a client reusing one the moment the server closes it gets a ReadError (5 of
                    # 77,000 requests in a 20-minute soak whose bursts left connections idle 5-13 s)
                    timeout_keep_alive=KEEP_ALIVE_S,
                    # a WS /v1/stream message over 4x its limit is refused by the protocol (close
                    # 1009) before it is read whole; up to that, the route's error names the limit
                    ws_max_size=WS_MAX_FACTOR * settings.max_stream_message_bytes)
    finally:
        if supervisor is not None:
            supervisor.stop()
    return 0


def _multiprocess_metrics(folder: Any) -> None:
    """Let /metrics add up this process, its uvicorn workers and its job workers."""
    import shutil

    if os.environ.get("PROMETHEUS_MULTIPROC_DIR"):
        return  # the operator chose a folder
    if "prometheus_client" in sys.modules:  # too late: values of this process would be lost
        logger.warning("prometheus_client already imported: /metrics shows one process only")
        return
    shutil.rmtree(folder, ignore_errors=True)  # figures of a previous run
    folder.mkdir(parents=True, exist_ok=True)
    os.environ["PROMETHEUS_MULTIPROC_DIR"] = str(folder)


def cmd_worker(args: argparse.Namespace) -> int:
    from service.runtime import queue_config
    from service.settings import get_settings
    from worker import malloc, memtrace, tasks

    malloc.tune(mmap_threshold=None)  # few malloc arenas (worker/malloc.py: builds' large arrays)
    memtrace.start("worker")  # debug only: ANIMEME_MEMTRACE_DIR
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(levelname)s %(message)s")
    tasks.install_outage_log_filter()
    settings = get_settings()
    threads = args.threads or settings.worker_threads
    ctx = tasks.WorkerContext(queue_config(settings))
    _worker_metrics(ctx, args.metrics_port)
    logger.info("worker: backend %s, %d thread(s), models in %s", settings.backend, threads,
                settings.models_path)
    tasks.run_consumer(ctx, threads)
    return 0


def _worker_metrics(ctx: Any, port: int | None) -> None:
    """Record job durations and model cache lookups (into the shared multiprocess folder
    when ``serve`` started us; on ``--metrics-port`` when asked)."""
    from prometheus_client import start_http_server

    from service.metrics import Metrics

    metrics = Metrics()
    ctx.job_observers.append(metrics.observe_job("queue"))
    ctx.registry.cache.on_lookup = metrics.cache_lookup
    if port:
        start_http_server(port, registry=metrics.registry)
