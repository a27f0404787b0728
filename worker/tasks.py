"""Queue jobs: synthesis and model builds, the same code on the embedded and Redis backends.

A job function takes its context and a job id; its parameters (JSON) are in the job store.
A worker claims the job atomically, sends heartbeats from a side thread while it runs, and
stores the result or the failure (with the exception's class name as data). A worker that
dies leaves a ``running`` job without heartbeats: ``reap`` (run periodically by the API and
by every worker) re-queues it while attempts are left, else marks it ``failed`` with the
reason, so no job stays ``running`` forever.

Each ``WorkerContext`` registers the job function on its own huey instance, bound to itself:
two apps (or an app and a worker) in one process never share or overwrite a context.
"""

from __future__ import annotations

import logging
import shutil
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable

from animeme.errors import AnimemeError, CorpusError, InvalidInput, ModelNotFound, redact_paths
from animeme.segments import parse_phonemes
from animeme_formats.pipeline import Options, run
from model_store.registry import Registry, describe_model
from worker import queue as q
from worker.jobs import (
    JobKind,
    JobStore,
    StoreUnavailable,
    open_job_store,
    outage_errors,
    unavailable_as,
    worker_id,
)

# The method (scipy), the render and the HDF5 writer are imported by the job functions that
# use them: an API process or a worker starts in half the time, and ``Runtime`` warms them.
if TYPE_CHECKING:
    from animeme.frame import Frame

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
    maintain_s: float = 60.0


class WorkerContext:
    """What job code needs in one process: job store, queue, registry (with its model cache)."""

    def __init__(self, config: QueueConfig) -> None:
        self.config = config
        self.jobs: JobStore = open_job_store(config.redis_url, config.data_dir,
                                             prefix=config.queue_name, ttl_s=config.ttl_s,
                                             result_ttl_s=config.result_ttl_s)
        self.huey = q.make_huey(config.redis_url, config.data_dir, name=config.queue_name)
        self.task = q.register_task(self.huey, self._run)
        self.registry = Registry(config.model_dir, config.builtin_dir)
        self.job_observers: list[Callable[[str, str, float], None]] = []

    def _run(self, job_id: str) -> None:
        run_job(self, job_id)

    def enqueue(self, job_id: str) -> None:
        with unavailable_as("queue"):
            self.task(job_id)

    def pending_ids(self) -> set[str]:
        """Job ids of the messages waiting in the queue."""
        with unavailable_as("queue"):
            return {str(t.args[0]) for t in self.huey.pending() if t.args}

    def uploads_dir(self) -> Path:
        return self.config.model_dir / ".uploads"


# ---- synthesis ---------------------------------------------------------------------------
def synthesize_job(ctx: WorkerContext, params: dict[str, Any]) -> tuple[str, bytes, dict[str, Any]]:
    """Run one queued synthesis request; returns (media type, body, summary).

    ``params``: ``phonemes`` (list of dicts), ``model`` (a pinned ``name@version``),
    ``attach``, and the ``animeme_formats.pipeline.Options`` fields the API validated before
    queueing (``method``, ``fps``, ``output``, ``lam``, ``inventory``, ``blinks``, ``seed``,
    ``intensity``, ``channels``; defaults if absent: a job queued before they existed).
    """
    ref, model = ctx.registry.load(params["model"])
    segments = parse_phonemes(params["phonemes"], normalize=params["inventory"] == "phones")
    out = run(model, ref, segments, Options.from_params(params), params.get("attach"))
    return out.media_type, out.body, out.summary


# ---- voice-line batches ------------------------------------------------------------------
def batch_job(ctx: WorkerContext, params: dict[str, Any],
              progress: Callable[[float, str], None]) -> tuple[str, bytes, dict[str, Any]]:
    """Animate an uploaded folder of voice lines (``animeme_formats.batch``): the result is a
    zip of one output per line plus ``report.json``; a failed line is an entry of the report,
    never the job's failure. ``run_job`` removes the staging folder once the job's result
    (or failure) is stored by the worker that holds it: a re-queued run still finds it."""
    import io
    import zipfile

    from animeme_formats.batch import discover_lines, run_batch

    staging = ctx.uploads_dir() / params["upload"]
    if not staging.is_dir():
        raise InvalidInput(f"upload {params['upload']!r} is gone (already run or cleaned)")
    ref, model = ctx.registry.load(params["model"])
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as zf:
        report = run_batch(discover_lines(staging), model, ref, write=zf.writestr,
                           options=Options.from_params(params), max_s=params.get("max_s"),
                           progress=progress)
    summary = {k: v for k, v in report.items() if k != "items"}
    summary["failed_lines"] = [i["line"] for i in report["items"] if not i["ok"]][:50]
    return "application/zip", buf.getvalue(), summary


# ---- builds ------------------------------------------------------------------------------
def find_corpus_root(folder: Path) -> Path | None:
    """The directory holding ``corpus.json`` (the upload's root or a single sub-folder)."""
    hits = sorted(folder.rglob("corpus.json"), key=lambda p: len(p.parts))
    return hits[0].parent if hits else None


class JobLost(AnimemeError):
    """This worker no longer holds the job (it was re-queued after missed heartbeats)."""


def build_job(ctx: WorkerContext, job_id: str, params: dict[str, Any],
              progress: Callable[[float, str], None],
              still_mine: Callable[[], bool] = lambda: True
              ) -> tuple[str, bytes, dict[str, Any]]:
    """Build a model from an uploaded corpus folder (``animeme.build.build``: the same tuned
    build as ``animeme build``) and register it as a new version, exactly once.

    ``still_mine()`` is asked right before registering: a worker whose job was taken over
    (it stalled past ``stale_s``) must not register a second version of the same build.
    The registration is idempotent on the job id (the version's metadata names its job):
    a retry of a job whose worker died after registering finds that version and only
    writes the job's final state."""
    import orjson

    done = ctx.registry.version_of_job(params["name"], job_id)
    if done is None:  # a retry after the version was registered goes straight to the end
        staging = ctx.uploads_dir() / params["upload"]
        if not staging.is_dir():
            raise CorpusError(f"upload {params['upload']!r} is gone (already built or cleaned)")
        done = _build_and_register(ctx, job_id, staging, params, progress, still_mine)
    _cleanup_upload(params, ctx)
    summary = {"model": done.ref, "name": done.name, "version": done.version,
               "default": bool(params.get("make_default"))}
    return "application/json", orjson.dumps(summary | {"meta": done.meta}), summary


def _build_and_register(ctx: WorkerContext, job_id: str, staging: Path, params: dict[str, Any],
                        progress: Callable[[float, str], None],
                        still_mine: Callable[[], bool]) -> Any:
    from animeme.build import build
    from model_store.corpus import load_corpus
    from model_store.format import save_model

    progress(0.02, "reading corpus")
    frame_ref, frame = existing_frame(ctx.registry, params["name"])
    root = find_corpus_root(staging)
    if root is None:
        root = _capture(staging, progress, frame_ref, frame)
    corpus = load_corpus(root, channel_set=params.get("channel_set"))
    if frame is not None and corpus.kind == "points" and corpus.n_channels == 3 * frame.n_points:
        from animeme.frame import to_frame
        corpus = to_frame(corpus, frame)[0]     # a new version of a model shares its frame
    progress(0.1, f"building from {len(corpus.utterances)} utterances")

    def on_build(stage: str, frac: float) -> None:  # build's progress(stage, frac)
        progress(0.1 + 0.8 * float(frac), str(stage))

    model = build(corpus, n_basis=params.get("n_basis"), name=params["name"], progress=on_build)
    progress(0.92, "saving")
    path = staging / ".model.h5"  # inside the staging folder: removed with it, never left over
    save_model(model, path)
    meta = describe_model(model) | {"source": params.get("filename"), "job": job_id,
                                    "n_utterances": len(corpus.utterances),
                                    "channel_set": corpus.channel_set}
    if not still_mine():
        raise JobLost(f"job {job_id} was taken over by another worker; not registering")
    return ctx.registry.register(params["name"], path, meta=meta, job=job_id,
                                 make_default=bool(params.get("make_default")))


def existing_frame(registry: Registry, name: str) -> tuple[str | None, "Frame | None"]:
    """``(name@version, face frame)`` of the latest version of ``name`` if it is a points
    model with a frame, else ``(None, None)``. An upload that becomes a new version of a
    model uses that frame (videos are captured in it, a prepared point corpus of the same
    layout is moved into it; FrameMismatch for another face), so every version shares one."""
    try:
        ref, model = registry.load(name)
    except ModelNotFound:
        return None, None
    return (ref, model.frame) if model.kind == "points" and model.frame is not None else (None, None)


def _capture(folder: Path, progress: Callable[[float, str], None], frame_ref: str | None = None,
             frame: "Frame | None" = None) -> Path:
    """Turn raw videos + transcripts into a corpus with ``model_store.capture`` (face
    landmarks, ARKit scores, forced alignment), in ``frame`` if given (the face frame of
    model ``frame_ref``); CaptureError when capture cannot run here."""
    try:
        from model_store.capture.video import ingest_video
    except ImportError:
        raise CorpusError(
            "the upload holds no corpus.json (a prepared corpus) and video capture is not "
            "installed here (pip install 'animeme[capture]')"
        ) from None
    progress(0.03, "capturing video (face tracking, alignment)")
    out = folder / "_corpus"
    ingest_video(_video_root(folder), out, jobs=1, progress=False, frame=frame,
                 frame_of=f"the face frame of model {frame_ref}")
    return out


def _video_root(folder: Path) -> Path:
    """The upload's folder that holds ``video/`` (GRID layout) or the videos themselves."""
    def holds(d: Path) -> bool:
        return (d / "video").is_dir() or any(d.glob("*.mp4")) or any(d.glob("*.mov"))

    for d in [folder, *sorted(p for p in folder.rglob("*") if p.is_dir())]:
        if holds(d):
            return d
    return folder


# ---- the job function --------------------------------------------------------------------
class _Heartbeat:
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

    def __enter__(self) -> "_Heartbeat":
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
    with _Heartbeat(ctx.jobs, job_id, me, ctx.config.heartbeat_s) as hb:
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
                _cleanup_upload(job.params, ctx)  # not when another worker holds the job
        except Exception as e:
            logger.exception("job %s (%s) crashed", job_id, job.kind)
            if _settle(lambda: ctx.jobs.fail(job_id, "internal error: " + public_error(
                    ctx, job.params, e), me, type(e).__name__), ctx.config.stale_s):
                _cleanup_upload(job.params, ctx)
        else:
            if _settle(lambda: ctx.jobs.finish(job_id, me, media, body, summary),
                       ctx.config.stale_s):
                outcome = "succeeded"
                if job.kind == JobKind.batch.value:
                    _cleanup_upload(job.params, ctx)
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


def _cleanup_upload(params: dict[str, Any], ctx: WorkerContext) -> None:
    if params.get("upload"):
        shutil.rmtree(ctx.uploads_dir() / params["upload"], ignore_errors=True)


def reap(ctx: WorkerContext) -> list[tuple[str, str]]:
    """Re-queue or fail running jobs whose worker stopped sending heartbeats, and send
    again the message of a job queued for longer than ``stale_s`` that is not in the queue
    (a worker took the message and died before claiming the job)."""
    done = ctx.jobs.reap(ctx.config.stale_s, ctx.config.max_attempts)
    for job_id, action in done:
        logger.warning("job %s: worker lost, %s", job_id, action)
        if action == "requeued":
            ctx.enqueue(job_id)
        else:
            job = ctx.jobs.get(job_id)
            _cleanup_upload(job.params, ctx)
    return done + resend_stranded(ctx)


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
            ctx.enqueue(job_id)
            out.append((job_id, "resent"))
    return out


def maintain(ctx: WorkerContext) -> dict[str, int]:
    """Retention and the result cap (``JobStore.maintain``, in short batches)."""
    c = ctx.config
    done = ctx.jobs.maintain(c.ttl_s, c.result_ttl_s, c.max_results_bytes)
    if any(done.values()):
        logger.info("store maintenance: %d job record(s), %d result(s) dropped",
                    done["jobs"], done["results"])
    return done


def start_reaper(ctx: WorkerContext, stop: threading.Event) -> threading.Thread:
    """A daemon thread calling ``reap`` every few seconds and ``maintain`` every
    ``maintain_s`` (off the event loop; the store's maintenance writes in short batches)
    until ``stop`` is set. An outage is logged once, not at every pass."""
    interval = max(0.5, min(5.0, ctx.config.stale_s / 3))

    def loop() -> None:
        last_maintain = time.monotonic()
        down = False
        while not stop.wait(interval):
            try:
                reap(ctx)
                if time.monotonic() - last_maintain > ctx.config.maintain_s:
                    last_maintain = time.monotonic()
                    maintain(ctx)
                if down:
                    logger.warning("job store reachable again")
                down = False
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


def run_consumer(ctx: WorkerContext, threads: int) -> None:
    """The ``animeme worker`` loop: a huey consumer with ``threads`` job threads, and the
    reaper, until the process is told to stop (SIGINT: finish the running jobs; SIGTERM)."""
    stop = threading.Event()
    start_reaper(ctx, stop)
    consumer = ctx.huey.create_consumer(workers=threads, worker_type="thread", periodic=False,
                                        initial_delay=0.005, backoff=1.5, max_delay=0.1,
                                        check_worker_health=True)
    try:
        consumer.run()
    finally:
        stop.set()
