"""The per-app runtime: settings, metrics and the app's own ``WorkerContext`` (job store,
queue, registry with its model cache).

``create_app`` builds one and keeps it in ``app.state.runtime``; routes reach it through
``RuntimeDep``. The API process never runs queued jobs unless ``inprocess_workers`` is set
(tests); ``animeme serve`` starts worker processes and ``animeme worker`` is one.
"""

from __future__ import annotations

import logging
import threading
import time
from typing import Annotated, Any

from fastapi import Depends, Request

from model_store.registry import Registry
from service.settings import Settings
from worker import tasks
from worker.jobs import JobStore, ResultsFull, StoreUnavailable
from worker.queue import queue_depth

logger = logging.getLogger("animeme.service")


def queue_config(settings: Settings) -> tasks.QueueConfig:
    """The worker-side configuration from the service settings."""
    return tasks.QueueConfig(
        redis_url=settings.redis_url, data_dir=settings.data_dir,
        model_dir=settings.models_path, builtin_dir=settings.builtin_model_dir,
        queue_name=settings.queue_name, stale_s=settings.job_stale_s,
        heartbeat_s=settings.job_heartbeat_s, max_attempts=settings.job_max_attempts,
        ttl_s=settings.job_ttl_s, result_ttl_s=settings.result_ttl_s,
        max_results_bytes=settings.max_results_bytes, max_records=settings.max_job_records,
        maintain_s=settings.job_maintain_s)


class Runtime:
    def __init__(self, settings: Settings, inprocess_workers: int = 0) -> None:
        from service.metrics import Metrics

        self.settings = settings
        self.metrics = Metrics()
        self.ctx = tasks.WorkerContext(queue_config(settings))
        self.ctx.registry.cache.on_lookup = self.metrics.cache_lookup
        self.ctx.job_observers.append(self.metrics.observe_job("queue"))
        self.metrics.track_queue(lambda: queue_depth(self.ctx.huey), self.ctx.jobs.counts)
        self.inprocess_workers = inprocess_workers
        self._stop = threading.Event()
        self._threads: list[threading.Thread] = []
        self.warmed = threading.Event()

    @property
    def registry(self) -> Registry:
        return self.ctx.registry

    @property
    def jobs(self) -> JobStore:
        return self.ctx.jobs

    def start(self) -> None:
        """Start the reaper (and in-process job threads when asked)."""
        self._stop.clear()
        self._threads = [tasks.start_reaper(self.ctx, self._stop)]
        warm = threading.Thread(target=self._warm, daemon=True, name="animeme-warm")
        warm.start()
        self._threads.append(warm)  # joined by stop(): no HDF5 reads left at shutdown
        for i in range(self.inprocess_workers):
            t = threading.Thread(target=self._consume, daemon=True, name=f"animeme-job-{i}")
            t.start()
            self._threads.append(t)

    def _warm(self) -> None:
        """Load the method, the default and the built-in models, and the text path, before
        the first request needs them (scipy and a landmark model take a few hundred ms)."""
        import animeme.synthesis  # noqa: F401  (the solve: scipy.linalg)
        import animeme_formats.outputs  # noqa: F401

        refs = ["default"] + [v.ref for n in self.registry.names()
                              for v in self.registry._all_versions(n) if v.builtin]
        for ref in dict.fromkeys(refs):
            if self._stop.is_set():
                break
            try:
                self.registry.load(ref)
            except Exception as e:  # reported by /readyz and by the requests themselves
                logger.warning("could not preload model %s: %s", ref, e)
        _warm_text()
        self.warmed.set()

    def stop(self) -> None:
        self._stop.set()
        for t in self._threads:
            t.join(timeout=30)
        self._threads = []

    def _consume(self) -> None:
        """A minimal huey consumer loop (no signal handling: it runs off the main thread) over
        the main queue, then the build queue."""
        delay = 0.002
        while not self._stop.is_set():
            try:
                huey, task = next(((h, t) for h in (self.ctx.huey, self.ctx.build_huey)
                                   if (t := h.dequeue()) is not None), (None, None))
            except Exception:
                logger.exception("dequeue failed")
                task = None
            if task is None:
                self._stop.wait(delay)
                delay = min(delay * 2, 0.05)
                continue
            delay = 0.002
            try:
                huey.execute(task)
            except Exception:
                logger.exception("task %s crashed", task)

    def create_job(self, kind: str, params: dict[str, Any]) -> Any:
        """Record a job and send its message (blocking: call it off the event loop). A
        message that cannot be sent is not lost: the reaper sends it once the queue is back
        (``tasks.resend_stranded``). ResultsFull (503) while results nobody has read fill
        ``max_results_bytes``: the cap never drops those, so new work would overshoot it."""
        unread = self.jobs.unread_bytes()
        if unread >= self.settings.max_results_bytes:
            raise ResultsFull(f"results nobody has read yet fill the store ({unread} bytes, "
                              f"`max_results_bytes` {self.settings.max_results_bytes}): read "
                              "them (GET /v1/jobs/{id}/result) or retry after Retry-After s")
        job = self.jobs.create(kind, params)
        try:
            self.ctx.enqueue(job.id, kind)
        except StoreUnavailable as e:
            logger.warning("job %s recorded but not sent (%s); the reaper will send it", job.id, e)
        return job

    def ready(self) -> dict[str, str]:
        """Readiness checks: default model loaded, job store and queue reachable."""
        checks: dict[str, str] = {}
        try:
            ref, _model = self.registry.load("default")
            checks["default_model"] = f"ok ({ref})"
        except Exception as e:
            checks["default_model"] = f"failed: {type(e).__name__}: {e}"
        try:
            self.jobs.ping()
            checks["queue"] = f"ok ({self.settings.backend}, depth {queue_depth(self.ctx.huey)})"
        except Exception as e:
            checks["queue"] = f"failed: {type(e).__name__}: {e}"
        if self.settings.worker_status_file is not None:
            checks["workers"] = embedded_workers_check(self.settings.worker_status_file,
                                                       self.settings.data_dir)
        return checks

    async def wait(self, job_id: str, timeout: float) -> Any:
        """Poll the job store until the job is done or ``timeout`` seconds passed."""
        import asyncio

        from fastapi.concurrency import run_in_threadpool

        deadline = time.monotonic() + timeout
        delay = 0.001
        while True:
            job = await run_in_threadpool(self.jobs.get, job_id)  # never blocks the loop
            if job.done or time.monotonic() >= deadline:
                return job
            await asyncio.sleep(min(delay, max(0.0, deadline - time.monotonic())))
            delay = min(delay * 1.5, 0.05)


def _alive(pid: int) -> bool:
    """The process exists and is not a zombie (an exited child nobody reaped)."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] not in ("Z", "X")
    except (OSError, IndexError):
        return False


def _beat_age(data_dir: Any, pid: int) -> float | None:
    """Seconds since worker ``pid`` last wrote its liveness file (None: never)."""
    try:
        return time.time() - float(tasks.beat_path(data_dir, pid).read_text())
    except (OSError, ValueError):
        return None


def embedded_workers_check(status_file: Any, data_dir: Any) -> str:
    """/readyz's view of the worker processes ``animeme serve`` supervises: alive means the
    process exists and wrote its liveness file within ``BEAT_STALE_S`` (a stopped or hung
    process stays in the table but is not ready)."""
    import json

    try:
        doc = json.loads(open(status_file).read())
    except (OSError, ValueError) as e:
        return f"failed: no report from the worker supervisor ({type(e).__name__})"
    if not _alive(int(doc.get("supervisor_pid", 0))):
        return "failed: the worker supervisor is gone"
    slots = doc.get("workers", [])
    for s in slots:
        age = _beat_age(data_dir, int(s.get("pid", 0)))
        if s.get("alive") and (age is None or age > tasks.BEAT_STALE_S):
            s["last_exit"] = ("has not beaten yet" if age is None
                              else f"sent no heartbeat for {age:.0f} s (hung or stopped)")
            s["alive"] = False
    alive = [s for s in slots if s.get("alive") and _alive(int(s.get("pid", 0)))]
    restarts = sum(int(s.get("restarts", 0)) for s in slots)
    what = f"{len(alive)}/{doc.get('expected', len(slots))} embedded worker(s) alive, " \
           f"{restarts} restart(s)"
    if len(alive) == doc.get("expected", len(slots)):
        return f"ok ({what})"
    dead = [f"worker pid {s.get('pid')} {s.get('last_exit') or 'has exited'}"
            for s in slots if s not in alive]
    return f"failed: {what}; {', '.join(dead)} (restarting)"


def _warm_text() -> None:
    """Load the text path (eSpeak NG or the dictionary) before the first text request."""
    try:
        from animeme_formats.text import warm

        logger.info("text input: %s", warm())
    except Exception:  # text input is optional; a failure shows on the first text request
        logger.warning("text input could not be warmed up", exc_info=True)


def get_runtime(request: Request) -> Runtime:
    return request.app.state.runtime


def get_registry(request: Request) -> Registry:
    return request.app.state.runtime.registry


def get_job_store(request: Request) -> JobStore:
    return request.app.state.runtime.jobs


RuntimeDep = Annotated[Runtime, Depends(get_runtime)]
RegistryDep = Annotated[Registry, Depends(get_registry)]
JobStoreDep = Annotated[JobStore, Depends(get_job_store)]
