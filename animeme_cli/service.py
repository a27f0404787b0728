"""``animeme serve``, ``animeme worker`` and ``animeme models`` (registered by ``animeme_cli.main``).

``serve`` runs the API under uvicorn. On the embedded backend (no ``ANIMEME_REDIS_URL``) it
also starts ``--workers`` worker processes on the SQLite queue and stops them when it
exits; with Redis, run ``animeme worker`` processes anywhere that shares the model
directory. With no API keys configured the service is open and binds to localhost only.
"""

from __future__ import annotations

import argparse
import ipaddress
import logging
import os
import signal
import subprocess
import sys
from typing import Any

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


def _die_with_parent() -> None:  # runs in the child before exec (Linux): no orphan workers
    try:
        import ctypes

        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except OSError:
        pass


def start_workers(n: int) -> list[subprocess.Popen]:
    """Start ``n`` ``animeme worker`` processes with this process's environment."""
    cmd = [sys.executable, "-m", "animeme_cli.main", "worker"]
    return [subprocess.Popen(cmd, env=_child_env(), preexec_fn=_die_with_parent)
            for _ in range(n)]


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

    from service.settings import get_settings

    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(levelname)s %(message)s")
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
    procs = start_workers(n)
    try:
        uvicorn.run("service.app:app_factory", factory=True, host=args.host, port=args.port,
                    workers=args.api_workers or settings.api_workers,
                    access_log=args.access_log, log_level="info",
                    loop="auto", http="auto", timeout_graceful_shutdown=10)
    finally:
        stop_workers(procs)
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
    from worker import tasks

    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(levelname)s %(message)s")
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
