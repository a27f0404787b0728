"""Job records: status, progress, heartbeats and results, on SQLite or Redis.

The queue (huey) only carries job ids; this store is what the API reads. Both backends keep
the same record and the same transitions, each one atomic (a SQL ``UPDATE ... WHERE status``
or a Redis Lua script), so several API processes and workers can share a store:

    queued --claim--> running --finish--> succeeded
                         |  \\--fail----> failed
                         \\-- no heartbeat for stale_s --> queued (attempts < max) | failed

Records and results survive a restart of every process (SQLite file; Redis persistence).

**Storage is bounded.** A result is stored gzip-compressed (``result_raw`` hands the
compressed bytes to a client that accepts gzip); ``maintain`` (run by the reaper thread, off
the event loop, in short transactions of ``batch`` rows) forgets finished jobs after
``ttl_s`` (and the oldest beyond ``max_records``, never one with an unread result), drops
results after ``result_ttl_s`` or, oldest first, once their total passes
``max_results_bytes`` (results already read only: an unread one stays until
``result_ttl_s``; a new result makes room the same way as it is written), and gives the
freed pages back to the file system (SQLite ``auto_vacuum=INCREMENTAL``). Redis keys carry
TTLs; the result cap uses sorted sets. A result dropped before its job record answers
``ResultExpired`` (410); when unread results fill the cap, new jobs are refused
(``ResultsFull``, 503 with Retry-After).

**No job is stranded.** Queued jobs are indexed (SQLite ``status``; Redis sorted set
``{prefix}:queued``) so the reaper can find one whose queue message was lost (a worker took
the message and died before claiming it) and send it again (``queued_before``).
"""

from __future__ import annotations

from pathlib import Path

from worker.jobs.redis_store import RedisJobStore
from worker.jobs.sqlite_store import SqliteJobStore
from worker.jobs.store import (
    GZIP,
    Job,
    JobKind,
    JobStatus,
    JobStore,
    ResultExpired,
    ResultsFull,
    StoreUnavailable,
    compress,
    new_job_id,
    outage_errors,
    unavailable_as,
    worker_id,
)
from worker.queue import KEY_PREFIX

__all__ = ["GZIP", "Job", "JobKind", "JobStatus", "JobStore", "RedisJobStore", "ResultExpired",
           "ResultsFull", "SqliteJobStore", "StoreUnavailable", "compress", "new_job_id", "open_job_store",
           "outage_errors", "unavailable_as", "worker_id"]


def open_job_store(redis_url: str | None, data_dir: Path, *, prefix: str = KEY_PREFIX,
                   ttl_s: float = 7 * 86400, result_ttl_s: float | None = None,
                   max_results_bytes: int | None = None) -> JobStore:
    """The job store of the configured backend (``max_results_bytes``: the cap a new result
    makes room under as it is written; None: only ``maintain`` applies a cap)."""
    if redis_url:
        return RedisJobStore(redis_url, prefix=prefix, ttl_s=ttl_s, result_ttl_s=result_ttl_s,
                             max_results_bytes=max_results_bytes)
    return SqliteJobStore(Path(data_dir) / "jobs.db", max_results_bytes=max_results_bytes)
