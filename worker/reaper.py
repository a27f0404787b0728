"""Upkeep of the job store and the worker loop: the reaper (jobs whose worker died, messages
that were lost), retention, one log line per outage instead of a traceback per poll, and
``run_consumer`` (the ``animeme worker`` process: huey's consumer beside the reaper).

A worker that dies leaves a ``running`` job without heartbeats: ``reap`` (run periodically by
the API and by every worker) re-queues it while attempts are left, else marks it ``failed``
with the reason, so no job stays ``running`` forever.
"""

from __future__ import annotations

import logging
import os
import threading
import time
from pathlib import Path

from worker.job_functions import build_result, cleanup_upload
from worker.jobs import JobKind, outage_errors
from worker.runner import WorkerContext

logger = logging.getLogger("animeme.worker")


def reap(ctx: WorkerContext) -> list[tuple[str, str]]:
    """Settle, re-queue or fail running jobs whose worker stopped sending heartbeats, and
    send again the message of a job queued for longer than ``stale_s`` that is not in the
    queue (a worker took the message and died before claiming the job)."""
    done = ctx.jobs.reap(ctx.config.stale_s, ctx.config.max_attempts,
                         lambda job_id, worker: settle_registered(ctx, job_id, worker))
    for job_id, action in done:
        logger.warning("job %s: worker lost, %s", job_id, action)
        if action == "requeued":
            ctx.enqueue(job_id, ctx.jobs.get(job_id).kind)
        else:
            job = ctx.jobs.get(job_id)
            cleanup_upload(job.params, ctx)
    return done + resend_stranded(ctx)


def settle_registered(ctx: WorkerContext, job_id: str, worker: str | None) -> bool:
    """Finish a dead worker's build job that already registered its version (killed between
    the registration and writing the job's result): its result is that version, not a
    failure, and no retry builds it again. False for any other job."""
    job = ctx.jobs.get(job_id)
    if job.kind != JobKind.build.value or worker is None:
        return False
    version = ctx.registry.version_of_job(job.params["name"], job_id)
    if version is None:
        return False
    media, body, summary = build_result(version, job.params)
    return ctx.jobs.finish(job_id, worker, media, body, summary)


def resend_stranded(ctx: WorkerContext) -> list[tuple[str, str]]:
    """Enqueue again every job queued since before ``now - stale_s`` whose message is gone.

    A duplicate message is harmless (``claim`` is atomic; a second delivery is skipped),
    so at-least-once delivery holds even when a worker dies between taking a message and
    claiming its job."""
    old = ctx.jobs.queued_before(time.time() - ctx.config.stale_s)
    if not old:
        return []
    pending = ctx.pending_ids()
    out = []
    for job_id in old:
        if job_id not in pending:
            logger.warning("job %s: queued with no message in the queue; sent again", job_id)
            ctx.enqueue(job_id, ctx.jobs.get(job_id).kind)
            out.append((job_id, "resent"))
    return out


def maintain(ctx: WorkerContext) -> dict[str, int]:
    """Retention, the result cap and the record cap (``JobStore.maintain``, in short
    batches), and the temporary files a killed registration left in the model directory."""
    c = ctx.config
    done = ctx.jobs.maintain(c.ttl_s, c.result_ttl_s, c.max_results_bytes,
                             max_records=c.max_records)
    if any(done.values()):
        logger.info("store maintenance: %d job record(s), %d result(s) dropped",
                    done["jobs"], done["results"])
    done["temp_files"] = remove_temp_files(ctx)
    return done


def remove_temp_files(ctx: WorkerContext) -> int:
    """``Registry.remove_temp_files``, logged (at start-up and in every maintenance pass)."""
    n = ctx.registry.remove_temp_files()
    if n:
        logger.warning("model directory: removed %d temporary file(s) of killed registrations", n)
    return n


def start_reaper(ctx: WorkerContext, stop: threading.Event) -> threading.Thread:
    """A daemon thread calling ``reap`` every few seconds and ``maintain`` every
    ``maintain_s`` (off the event loop; the store's maintenance writes in short batches)
    until ``stop`` is set. An outage is logged once, not at every pass; after one, reaping
    waits ``stale_s`` so that workers whose heartbeats could not get through beat again
    first (a worker whose job was re-queued meanwhile takes it back: ``JobStore.heartbeat``)."""
    interval = max(0.5, min(5.0, ctx.config.stale_s / 3))

    def loop() -> None:
        last_maintain = time.monotonic()
        down, grace_until = False, 0.0
        try:
            remove_temp_files(ctx)  # left by a process killed while registering
        except OSError:
            logger.exception("removing temporary files of the model directory failed")
        while not stop.wait(interval):
            try:
                ctx.jobs.ping()
                if down:  # heartbeats missed during the outage were not the workers' fault
                    logger.warning("job store reachable again; reaping resumes in %g s",
                                   ctx.config.stale_s)
                    grace_until = time.monotonic() + ctx.config.stale_s
                down = False
                if time.monotonic() >= grace_until:
                    reap(ctx)
                if time.monotonic() - last_maintain > ctx.config.maintain_s:
                    last_maintain = time.monotonic()
                    maintain(ctx)
            except outage_errors() as e:
                if not down:
                    logger.warning("job store or queue unavailable (%s: %s); retrying every "
                                   "%g s", type(e).__name__, e, interval)
                down = True
            except Exception:
                logger.exception("reaper pass failed")

    t = threading.Thread(target=loop, daemon=True, name="animeme-reaper")
    t.start()
    return t


class OutageLogFilter(logging.Filter):
    """Collapse the tracebacks huey (and anything else) logs for an unreachable Redis into
    one line per ``every_s`` seconds, saying how many were left out."""

    def __init__(self, every_s: float = 30.0) -> None:
        super().__init__()
        self.every_s = every_s
        self._last = -1e9
        self._dropped = 0

    def filter(self, record: logging.LogRecord) -> bool:
        exc = record.exc_info[1] if record.exc_info else None
        if exc is None or not isinstance(exc, outage_errors()):
            return True
        now = time.monotonic()
        if now - self._last < self.every_s:
            self._dropped += 1
            return False
        record.msg = f"{record.getMessage()}: {type(exc).__name__}: {exc}" + (
            f" ({self._dropped} similar message(s) left out)" if self._dropped else "")
        record.args, record.exc_info, record.exc_text = None, None, None
        self._last, self._dropped = now, 0
        return True


def install_outage_log_filter() -> None:
    """Put one OutageLogFilter on every handler of the root logger."""
    f = OutageLogFilter()
    for h in logging.getLogger().handlers:
        h.addFilter(f)


BEAT_S = 1.0        # a worker process writes its liveness file this often
BEAT_STALE_S = 5.0  # older than this: the process is hung or stopped (not ready)


def beat_path(data_dir: Path, pid: int) -> Path:
    """The liveness file of worker process ``pid`` (read by ``/readyz`` of ``animeme serve``)."""
    return Path(data_dir) / "workers" / f"{pid}.alive"


def start_beat(ctx: WorkerContext, stop: threading.Event) -> threading.Thread:
    """A daemon thread writing the time to ``beat_path`` every ``BEAT_S`` until ``stop``:
    a process that is stopped (SIGSTOP) or starved stops writing, so readiness comes from
    heartbeats, not from the process existing. The file goes when the loop ends."""
    path = beat_path(ctx.config.data_dir, os.getpid())
    path.parent.mkdir(parents=True, exist_ok=True)

    def loop() -> None:
        while True:
            path.write_text(f"{time.time():.3f}")
            if stop.wait(BEAT_S):
                break
        path.unlink(missing_ok=True)

    t = threading.Thread(target=loop, daemon=True, name="animeme-beat")
    t.start()
    return t


def run_consumer(ctx: WorkerContext, threads: int) -> None:
    """The ``animeme worker`` loop: a huey consumer with ``threads`` job threads, one more
    for the build queue (a build never holds up a synthesis), the reaper and the liveness
    beat, until the process is told to stop (SIGINT: finish the running jobs; SIGTERM)."""
    stop = threading.Event()
    start_reaper(ctx, stop)
    beat = start_beat(ctx, stop)
    consumer = ctx.huey.create_consumer(workers=threads, worker_type="thread", periodic=False,
                                        initial_delay=0.005, backoff=1.5, max_delay=0.1,
                                        check_worker_health=True)
    builds = ctx.build_huey.create_consumer(workers=1, worker_type="thread", periodic=False,
                                            initial_delay=0.05, backoff=1.5, max_delay=0.5,
                                            check_worker_health=True)
    builds.start()  # its threads; the main consumer's run() owns the signals
    try:
        consumer.run()
    finally:
        builds.stop(graceful=True)
        stop.set()
        beat.join(2 * BEAT_S)
