"""The job record, its statuses and errors, and the ``JobStore`` interface both backends keep.

``unavailable_as`` turns an outage of a store or the queue into ``StoreUnavailable`` (503);
``guard`` wraps every operation of a backend in it.
"""

from __future__ import annotations

import contextlib
import enum
import functools
import gzip
import os
import sqlite3
import threading
import uuid
from dataclasses import dataclass, field
from typing import Any, Callable, Iterator

from animeme.errors import AnimemeError, JobNotFound


class JobStatus(str, enum.Enum):
    queued = "queued"
    running = "running"
    succeeded = "succeeded"
    failed = "failed"


class JobKind(str, enum.Enum):
    synthesize = "synthesize"
    build = "build"
    batch = "batch"  # voice lines -> one result each (worker.tasks.batch_job)


@dataclass
class Job:
    id: str
    kind: str
    status: str = JobStatus.queued.value
    progress: float = 0.0
    stage: str = "queued"
    error: str | None = None
    error_type: str | None = None       # class name of the exception that failed the job
    params: dict[str, Any] = field(default_factory=dict)
    summary: dict[str, Any] = field(default_factory=dict)
    media_type: str | None = None
    attempts: int = 0
    worker: str | None = None
    created_at: float = 0.0
    started_at: float | None = None
    finished_at: float | None = None
    heartbeat_at: float | None = None

    @property
    def done(self) -> bool:
        return self.status in (JobStatus.succeeded.value, JobStatus.failed.value)


class StoreUnavailable(AnimemeError):
    """The job store or the queue cannot be reached (Redis down, SQLite locked): retry."""

    status_code = 503
    retry_after = 2


class ResultsFull(AnimemeError):
    """Results nobody has read yet fill ``max_results_bytes``: no new job until some are
    read or expire (``result_ttl_s``); retry later."""

    status_code = 503
    retry_after = 30


class ResultExpired(JobNotFound):
    """The job succeeded but its result was dropped (retention time or size cap)."""

    status_code = 410


def outage_errors() -> tuple[type[BaseException], ...]:
    """Exceptions that mean "the store or queue is unreachable", not "the request is bad"."""
    errs: list[type[BaseException]] = [sqlite3.OperationalError, StoreUnavailable]
    with contextlib.suppress(ImportError):
        import redis

        errs += [redis.exceptions.ConnectionError, redis.exceptions.TimeoutError,
                 redis.exceptions.BusyLoadingError]
    return tuple(errs)


@contextlib.contextmanager
def unavailable_as(what: str) -> Iterator[None]:
    """Turn an outage of the store or queue into ``StoreUnavailable`` (a 503, not a 500)."""
    try:
        yield
    except StoreUnavailable:
        raise
    except outage_errors() as e:
        if isinstance(e, sqlite3.OperationalError) and not any(
                w in str(e) for w in ("locked", "busy", "unable to open", "disk")):
            raise  # a bug, not an outage
        raise StoreUnavailable(f"the {what} is unavailable ({type(e).__name__}); retry "
                               "shortly") from e


GZIP = "gzip"


def compress(body: bytes) -> bytes:
    """The stored form of a result (results are JSON/CSV/GLB: JSON shrinks 3-5x)."""
    return gzip.compress(body, compresslevel=5, mtime=0)


def new_job_id() -> str:
    return uuid.uuid4().hex


def worker_id() -> str:
    return f"{os.uname().nodename}:{os.getpid()}:{threading.get_ident()}"


Settle = Callable[[str, "str | None"], bool]


class JobStore:
    """Interface; see SqliteJobStore and RedisJobStore."""

    def create(self, kind: str, params: dict[str, Any]) -> Job: ...
    def get(self, job_id: str) -> Job: ...
    def claim(self, job_id: str, worker: str) -> Job | None: ...
    def heartbeat(self, job_id: str, worker: str, progress: float | None = None,
                  stage: str | None = None) -> bool: ...
    def finish(self, job_id: str, worker: str, media_type: str, body: bytes,
               summary: dict[str, Any] | None = None) -> bool: ...
    def fail(self, job_id: str, error: str, worker: str | None = None,
             error_type: str | None = None) -> bool: ...
    def result_raw(self, job_id: str) -> tuple[str, bytes, str | None]:
        """(media type, stored bytes, their encoding: ``gzip`` or None)."""
        ...

    def result(self, job_id: str) -> tuple[str, bytes]:
        """(media type, the result's bytes); ResultExpired once it was dropped."""
        media, body, encoding = self.result_raw(job_id)
        return media, gzip.decompress(body) if encoding == GZIP else body

    def reap(self, stale_s: float, max_attempts: int,
             settle: "Settle | None" = None) -> list[tuple[str, str]]:
        """Running jobs without a heartbeat for ``stale_s``: ``settle(job_id, worker)`` is
        asked first (True: it recorded the job's final state, e.g. a build that registered
        its version before its worker died: ``"settled"``), else re-queued while attempts
        are left (``"requeued"``), else failed (``"failed"``)."""
        ...
    def queued_before(self, cutoff: float, limit: int = 1000) -> list[str]:
        """Ids of jobs queued since before ``cutoff`` (candidates for a lost message)."""
        ...

    def counts(self) -> dict[str, int]: ...
    def result_bytes(self) -> int:
        """Bytes of stored results (what ``max_results_bytes`` caps)."""
        ...

    def unread_bytes(self) -> int:
        """Bytes of stored results not read yet (the cap never drops those)."""
        ...

    def maintain(self, ttl_s: float, result_ttl_s: float, max_results_bytes: int,
                 batch: int = 200, pause_s: float = 0.005,
                 max_records: int | None = None) -> dict[str, int]:
        """Apply retention, the result cap and, with ``max_records``, the count cap on
        finished job records (the oldest first, never one whose result nobody has read) in
        short batches; {"jobs": n, "results": n}."""
        ...

    def purge(self, ttl_s: float) -> int:
        """Forget finished jobs older than ``ttl_s`` (Redis expires them by itself)."""
        return self.maintain(ttl_s, ttl_s, 2**62)["jobs"]

    def ping(self) -> None: ...
    def close(self) -> None: ...


def no_result(job: Job) -> JobNotFound:
    """The error for a job without a stored result: expired (410) or not finished (404)."""
    if job.status == JobStatus.succeeded.value:
        return ResultExpired(f"the result of job {job.id!r} is no longer stored (results are "
                             "kept for `result_ttl_s` and within `max_results_bytes`)")
    return JobNotFound(f"job {job.id!r} has no result (status {job.status})")


def lost_message(worker: str | None, stale_s: float, attempts: int) -> str:
    """The error stored on a job whose worker stopped sending heartbeats."""
    return (f"worker lost: {worker} sent no heartbeat for {stale_s:g} s; "
            f"gave up after {attempts} attempt(s)")


def guard(cls: type) -> type:
    """Every store operation of ``cls`` raises StoreUnavailable (503) during an outage."""
    for name in ("create", "get", "claim", "heartbeat", "finish", "fail", "result_raw",
                 "reap", "queued_before", "counts", "result_bytes", "unread_bytes", "maintain",
                 "ping"):
        fn = cls.__dict__.get(name)
        if fn is None:
            continue

        def wrapped(*a: Any, _fn: Any = fn, **kw: Any) -> Any:
            with unavailable_as("job store"):
                return _fn(*a, **kw)

        setattr(cls, name, functools.wraps(fn)(wrapped))
    return cls

