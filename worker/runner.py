"""The runner: claims a job, runs its job function with heartbeats, records the outcome.

A worker claims the job atomically, sends heartbeats from a side thread while it runs, and
stores the result or the failure (with the exception's class name as data). Each
``WorkerContext`` registers ``run_job`` on its own huey instance, bound to itself: two apps
(or an app and a worker) in one process never share or overwrite a context.
``worker.reaper`` keeps jobs from staying ``running`` when a worker dies and runs the
``animeme worker`` loop.
"""

from __future__ import annotations

import logging
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

from animeme.errors import AnimemeError, InvalidInput, redact_paths
from model_store.registry import Registry
from worker import queue as q
from worker.job_functions import JobLost, batch_job, build_job, cleanup_upload, synthesize_job
from worker.jobs import JobKind, JobStore, StoreUnavailable, open_job_store, unavailable_as, worker_id

logger = logging.getLogger("animeme.worker")


@dataclass(frozen=True)
class QueueConfig:
    """Plain values a worker needs (the service builds this from its settings)."""

    redis_url: str | None
    data_dir: Path
    model_dir: Path
    builtin_dir: Path | None = None
    queue_name: str = q.KEY_PREFIX
    stale_s: float = 30.0
    heartbeat_s: float = 2.0
    max_attempts: int = 2
    ttl_s: float = 7 * 86400.0
    result_ttl_s: float = 86400.0
    max_results_bytes: int = 1 << 30
    max_records: int | None = 100_000
    maintain_s: float = 60.0


class WorkerContext:
    """What job code needs in one process: job store, queue, registry (with its model cache)."""

    def __init__(self, config: QueueConfig) -> None:
        self.config = config
        self.jobs: JobStore = open_job_store(config.redis_url, config.data_dir,
                                             prefix=config.queue_name, ttl_s=config.ttl_s,
                                             result_ttl_s=config.result_ttl_s,
                                             max_results_bytes=config.max_results_bytes)
        self.huey = q.make_huey(config.redis_url, config.data_dir, name=config.queue_name)
        self.task = q.register_task(self.huey, self._run)
        self.build_huey = q.make_huey(config.redis_url, config.data_dir,
                                      name=config.queue_name + q.BUILD_QUEUE_SUFFIX)
        self.build_task = q.register_task(self.build_huey, self._run)
        self.registry = Registry(config.model_dir, config.builtin_dir)
        self.job_observers: list[Callable[[str, str, float], None]] = []

    def _run(self, job_id: str) -> None:
        run_job(self, job_id)

    def enqueue(self, job_id: str, kind: str) -> None:
        """Send job ``job_id``'s message: to the build queue for a build, else the main one."""
        with unavailable_as("queue"):
            (self.build_task if kind == JobKind.build.value else self.task)(job_id)

    def pending_ids(self) -> set[str]:
        """Job ids of the messages waiting in the queues."""
        with unavailable_as("queue"):
            return {str(t.args[0]) for h in (self.huey, self.build_huey)
                    for t in h.pending() if t.args}

    def uploads_dir(self) -> Path:
        return self.config.model_dir / ".uploads"


class Heartbeat:
    """Sends heartbeats (with the latest progress and stage) while a job runs."""

    def __init__(self, jobs: JobStore, job_id: str, worker: str, interval: float) -> None:
        self.jobs, self.job_id, self.worker, self.interval = jobs, job_id, worker, interval
        self.progress: float | None = None
        self.stage: str | None = None
        self.lost = False
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True, name=f"hb-{job_id[:8]}")

    def update(self, progress: float, stage: str) -> None:
        self.progress, self.stage = max(0.0, min(1.0, progress)), stage

    def _run(self) -> None:
        while not self._stop.wait(self.interval):
            self.beat()

    def beat(self) -> None:
        try:
            if not self.jobs.heartbeat(self.job_id, self.worker, self.progress, self.stage):
                self.lost = True
        except Exception:  # a store hiccup must not kill the job; the next beat retries
            logger.warning("heartbeat for job %s failed", self.job_id, exc_info=True)

    def still_mine(self) -> bool:
        """Beat now; False once the job was re-queued or taken by another worker."""
        self.beat()
        return not self.lost

    def __enter__(self) -> "Heartbeat":
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join()


def run_job(ctx: WorkerContext, job_id: str) -> None:
    """Claim, run and record one job (the huey task, bound to ``ctx``)."""
    me = worker_id()
    job = ctx.jobs.claim(job_id, me)
    if job is None:  # finished, or another worker holds it: a duplicate delivery
        logger.info("job %s: not claimable, skipped", job_id)
        return
    t0 = time.perf_counter()
    outcome = "failed"
    with Heartbeat(ctx.jobs, job_id, me, ctx.config.heartbeat_s) as hb:
        def progress(frac: float, stage: str) -> None:
            hb.update(frac, stage)

        try:
            if job.kind == JobKind.synthesize.value:
                media, body, summary = synthesize_job(ctx, job.params)
            elif job.kind == JobKind.batch.value:
                media, body, summary = batch_job(ctx, job.params, progress)
            elif job.kind == JobKind.build.value:
                media, body, summary = build_job(ctx, job_id, job.params, progress, hb.still_mine)
            else:
                raise InvalidInput(f"job kind {job.kind!r} is unknown")
        except JobLost as e:
            outcome = "lost"
            logger.warning("job %s: %s", job_id, e)
        except AnimemeError as e:
            logger.warning("job %s (%s) failed: %s", job_id, job.kind, e)
            if _settle(lambda: ctx.jobs.fail(job_id, public_error(ctx, job.params, e), me,
                                             type(e).__name__), ctx.config.stale_s):
                cleanup_upload(job.params, ctx)  # not when another worker holds the job
        except Exception as e:
            logger.exception("job %s (%s) crashed", job_id, job.kind)
            if _settle(lambda: ctx.jobs.fail(job_id, "internal error: " + public_error(
                    ctx, job.params, e), me, type(e).__name__), ctx.config.stale_s):
                cleanup_upload(job.params, ctx)
        else:
            if _settle(lambda: ctx.jobs.finish(job_id, me, media, body, summary),
                       ctx.config.stale_s):
                outcome = "succeeded"
                if job.kind == JobKind.batch.value:
                    cleanup_upload(job.params, ctx)
            else:
                outcome = "lost"
                logger.warning("job %s finished but was taken over (no heartbeat in time)", job_id)
    for observe in ctx.job_observers:
        observe(job.kind, outcome, time.perf_counter() - t0)


def _settle(write: Callable[[], bool], patience_s: float) -> bool:
    """Write a job's final state, retrying through a store outage for up to
    ``max(patience_s, 30)`` seconds (the work is done; losing its result to a short
    outage would run it again). False when the job is no longer this worker's."""
    deadline = time.monotonic() + max(patience_s, 30.0)
    delay = 0.1
    while True:
        try:
            return write()
        except StoreUnavailable:
            if time.monotonic() > deadline:
                raise
            time.sleep(delay)
            delay = min(delay * 2, 2.0)


def public_error(ctx: WorkerContext, params: dict[str, Any], e: Exception) -> str:
    """``Class: message`` as a job's caller may read it: paths inside the upload are
    relative to the archive, other server directories are labels (``<models>``)."""
    roots = {str(ctx.config.model_dir): "<models>", str(ctx.config.data_dir): "<data>"}
    if ctx.config.builtin_dir is not None:
        roots[str(ctx.config.builtin_dir)] = "<builtin>"
    if params.get("upload"):
        staging = ctx.uploads_dir() / params["upload"]
        roots |= {str(staging / "_corpus"): "", str(staging): ""}
    return redact_paths(f"{type(e).__name__}: {e}", roots)
