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
``ttl_s``, drops results after ``result_ttl_s`` or, oldest first, once their total passes
``max_results_bytes``, and gives the freed pages back to the file system (SQLite
``auto_vacuum=INCREMENTAL``). Redis keys carry TTLs; the result cap uses a sorted set.
A result dropped before its job record answers ``ResultExpired`` (410).

**No job is stranded.** Queued jobs are indexed (SQLite ``status``; Redis sorted set
``{prefix}:queued``) so the reaper can find one whose queue message was lost (a worker took
the message and died before claiming it) and send it again (``queued_before``).
"""

from __future__ import annotations

import contextlib
import enum
import gzip
import json
import os
import sqlite3
import threading
import time
import uuid
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Iterator

from animeme.errors import AnimemeError, JobNotFound

from worker.queue import KEY_PREFIX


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


_COLUMNS = [f for f in Job.__dataclass_fields__]
_JSON_COLUMNS = {"params", "summary"}


def new_job_id() -> str:
    return uuid.uuid4().hex


def worker_id() -> str:
    return f"{os.uname().nodename}:{os.getpid()}:{threading.get_ident()}"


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

    def reap(self, stale_s: float, max_attempts: int) -> list[tuple[str, str]]: ...
    def queued_before(self, cutoff: float, limit: int = 1000) -> list[str]:
        """Ids of jobs queued since before ``cutoff`` (candidates for a lost message)."""
        ...

    def counts(self) -> dict[str, int]: ...
    def result_bytes(self) -> int:
        """Bytes of stored results (what ``max_results_bytes`` caps)."""
        ...

    def maintain(self, ttl_s: float, result_ttl_s: float, max_results_bytes: int,
                 batch: int = 200, pause_s: float = 0.005) -> dict[str, int]:
        """Apply retention and the result cap in short batches; {"jobs": n, "results": n}."""
        ...

    def purge(self, ttl_s: float) -> int:
        """Forget finished jobs older than ``ttl_s`` (Redis expires them by itself)."""
        return self.maintain(ttl_s, ttl_s, 2**62)["jobs"]

    def ping(self) -> None: ...
    def close(self) -> None: ...


# ---- SQLite ------------------------------------------------------------------------------
class SqliteJobStore(JobStore):
    """Jobs in a SQLite file (WAL): the embedded backend. One connection per thread."""

    def __init__(self, path: Path | str) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._local = threading.local()
        with self._db() as db:
            db.execute(
                "CREATE TABLE IF NOT EXISTS jobs (id TEXT PRIMARY KEY, kind TEXT, status TEXT, "
                "progress REAL, stage TEXT, error TEXT, error_type TEXT, params TEXT, "
                "summary TEXT, media_type TEXT, attempts INTEGER, worker TEXT, created_at REAL, "
                "started_at REAL, finished_at REAL, heartbeat_at REAL, result_bytes INTEGER, "
                "result_encoding TEXT)"
            )
            cols = {row[1] for row in db.execute("PRAGMA table_info(jobs)")}
            for col, kind in (("error_type", "TEXT"), ("result_bytes", "INTEGER"),
                              ("result_encoding", "TEXT")):
                if col not in cols:  # a job database of an earlier version
                    db.execute(f"ALTER TABLE jobs ADD COLUMN {col} {kind}")
            db.execute("CREATE INDEX IF NOT EXISTS jobs_status ON jobs (status, created_at)")
            db.execute("CREATE INDEX IF NOT EXISTS jobs_finished ON jobs (finished_at)")
            db.execute("CREATE TABLE IF NOT EXISTS results (id TEXT PRIMARY KEY, body BLOB)")

    def _db(self) -> sqlite3.Connection:
        db = getattr(self._local, "db", None)
        if db is None or getattr(self._local, "pid", None) != os.getpid():
            db = sqlite3.connect(self.path, timeout=30, isolation_level=None,
                                 check_same_thread=False)
            # before the first table exists (a new file): freed pages can be given back
            db.execute("PRAGMA auto_vacuum=INCREMENTAL")
            db.execute("PRAGMA journal_mode=WAL")
            db.execute("PRAGMA synchronous=NORMAL")
            self._local.db, self._local.pid = db, os.getpid()
        return db

    def _row(self, row: tuple) -> Job:
        d = dict(zip(_COLUMNS, row))
        for k in _JSON_COLUMNS:
            d[k] = json.loads(d[k]) if d[k] else {}
        return Job(**d)

    def create(self, kind: str, params: dict[str, Any]) -> Job:
        job = Job(id=new_job_id(), kind=kind, params=params, created_at=time.time())
        d = asdict(job)
        for k in _JSON_COLUMNS:
            d[k] = json.dumps(d[k])
        cols = ",".join(_COLUMNS)
        self._db().execute(f"INSERT INTO jobs ({cols}) VALUES ({','.join('?' * len(_COLUMNS))})",
                           [d[c] for c in _COLUMNS])
        return job

    def get(self, job_id: str) -> Job:
        row = self._db().execute(f"SELECT {','.join(_COLUMNS)} FROM jobs WHERE id=?",
                                 (job_id,)).fetchone()
        if row is None:
            raise JobNotFound(f"no job with id {job_id!r}")
        return self._row(row)

    def _update(self, sql: str, args: tuple) -> bool:
        return self._db().execute(sql, args).rowcount == 1

    def claim(self, job_id: str, worker: str) -> Job | None:
        now = time.time()
        ok = self._update(
            "UPDATE jobs SET status='running', stage='starting', worker=?, attempts=attempts+1, "
            "started_at=?, heartbeat_at=? WHERE id=? AND status='queued'",
            (worker, now, now, job_id))
        return self.get(job_id) if ok else None

    def heartbeat(self, job_id, worker, progress=None, stage=None) -> bool:
        return self._update(
            "UPDATE jobs SET heartbeat_at=?, progress=COALESCE(?, progress), "
            "stage=COALESCE(?, stage) WHERE id=? AND status='running' AND worker=?",
            (time.time(), progress, stage, job_id, worker))

    def finish(self, job_id, worker, media_type, body, summary=None) -> bool:
        stored = compress(body)
        db = self._db()
        db.execute("BEGIN IMMEDIATE")
        try:
            n = db.execute(
                "UPDATE jobs SET status='succeeded', progress=1, stage='done', media_type=?, "
                "summary=?, finished_at=?, result_bytes=?, result_encoding=? "
                "WHERE id=? AND status='running' AND worker=?",
                (media_type, json.dumps(summary or {}), time.time(), len(stored), GZIP, job_id,
                 worker)).rowcount
            if n == 1:
                db.execute("INSERT OR REPLACE INTO results (id, body) VALUES (?, ?)",
                           (job_id, stored))
            db.execute("COMMIT")
        except BaseException:
            db.execute("ROLLBACK")
            raise
        return n == 1

    def fail(self, job_id, error, worker=None, error_type=None) -> bool:
        sql = ("UPDATE jobs SET status='failed', stage='failed', error=?, error_type=?, "
               "finished_at=? WHERE id=? AND status IN ('queued','running')")
        args: tuple = (error, error_type, time.time(), job_id)
        if worker is not None:
            sql += " AND worker=?"
            args += (worker,)
        return self._update(sql, args)

    def result_raw(self, job_id: str) -> tuple[str, bytes, str | None]:
        job = self.get(job_id)
        row = self._db().execute(
            "SELECT r.body, j.result_encoding FROM results r JOIN jobs j ON j.id = r.id "
            "WHERE r.id=?", (job_id,)).fetchone()
        if row is None:
            raise _no_result(job)
        return job.media_type or "application/octet-stream", bytes(row[0]), row[1]

    def reap(self, stale_s: float, max_attempts: int) -> list[tuple[str, str]]:
        now = time.time()
        out = []
        rows = self._db().execute(
            "SELECT id, attempts, worker FROM jobs WHERE status='running' AND heartbeat_at < ?",
            (now - stale_s,)).fetchall()
        for job_id, attempts, worker in rows:
            if attempts < max_attempts:
                if self._update("UPDATE jobs SET status='queued', stage='retrying', worker=NULL "
                                "WHERE id=? AND status='running' AND worker=?", (job_id, worker)):
                    out.append((job_id, "requeued"))
            elif self.fail(job_id, _lost(worker, stale_s, attempts), worker, "WorkerLost"):
                out.append((job_id, "failed"))
        return out

    def queued_before(self, cutoff: float, limit: int = 1000) -> list[str]:
        rows = self._db().execute(
            "SELECT id FROM jobs WHERE status='queued' AND created_at < ? LIMIT ?",
            (cutoff, limit)).fetchall()
        return [r[0] for r in rows]

    def result_bytes(self) -> int:
        row = self._db().execute("SELECT COALESCE(SUM(result_bytes), 0) FROM jobs "
                                 "WHERE result_bytes > 0").fetchone()
        return int(row[0])

    def _batch(self, select: str, args: tuple, *, records: bool) -> int:
        """Drop one batch of results (and, with ``records``, their job records) in one
        short write transaction: other writers wait for at most one batch."""
        db = self._db()
        db.execute("BEGIN IMMEDIATE")
        try:
            ids = [r[0] for r in db.execute(select, args).fetchall()]
            if ids:
                marks = ",".join("?" * len(ids))
                db.execute(f"DELETE FROM results WHERE id IN ({marks})", ids)
                if records:
                    db.execute(f"DELETE FROM jobs WHERE id IN ({marks})", ids)
                else:
                    db.execute(f"UPDATE jobs SET result_bytes=0 WHERE id IN ({marks})", ids)
            db.execute("COMMIT")
        except BaseException:
            db.execute("ROLLBACK")
            raise
        return len(ids)

    def maintain(self, ttl_s, result_ttl_s, max_results_bytes, batch=200, pause_s=0.005):
        now = time.time()
        done = {"jobs": 0, "results": 0}
        finished = "status IN ('succeeded','failed') AND finished_at < ?"
        while n := self._batch(f"SELECT id FROM jobs WHERE {finished} LIMIT ?",
                               (now - ttl_s, batch), records=True):
            done["jobs"] += n
            time.sleep(pause_s)  # let a waiting writer in between batches
        while n := self._batch("SELECT id FROM jobs WHERE result_bytes > 0 AND finished_at < ? "
                               "LIMIT ?", (now - result_ttl_s, batch), records=False):
            done["results"] += n
            time.sleep(pause_s)
        excess = self.result_bytes() - max_results_bytes
        while excess > 0:  # oldest first, until the results fit the cap
            rows = self._db().execute("SELECT id, result_bytes FROM jobs WHERE result_bytes > 0 "
                                      "ORDER BY finished_at LIMIT ?", (batch,)).fetchall()
            take, freed = [], 0
            for job_id, size in rows:
                if freed >= excess:
                    break
                take.append(job_id)
                freed += size
            if not take:
                break
            marks = ",".join("?" * len(take))
            done["results"] += self._batch(f"SELECT id FROM jobs WHERE id IN ({marks})",
                                           tuple(take), records=False)
            excess -= freed
            time.sleep(pause_s)
        self._give_back_pages(batch * 16, pause_s)
        return done

    def _give_back_pages(self, pages: int, pause_s: float) -> None:
        """Return free pages to the file system, ``pages`` at a time (incremental vacuum);
        a database made before auto_vacuum was on is converted once (VACUUM)."""
        db = self._db()
        if db.execute("PRAGMA auto_vacuum").fetchone()[0] != 2:
            db.execute("PRAGMA auto_vacuum=INCREMENTAL")
            db.execute("VACUUM")  # one-off for a file of an earlier version
        free = db.execute("PRAGMA freelist_count").fetchone()[0]
        while free > 0:
            db.executescript(f"PRAGMA incremental_vacuum({int(pages)})")
            left = db.execute("PRAGMA freelist_count").fetchone()[0]
            if left >= free:
                break
            free = left
            time.sleep(pause_s)
        db.execute("PRAGMA wal_checkpoint(TRUNCATE)").fetchall()

    def counts(self) -> dict[str, int]:
        rows = self._db().execute("SELECT status, COUNT(*) FROM jobs GROUP BY status").fetchall()
        return {s.value: 0 for s in JobStatus} | dict(rows)

    def ping(self) -> None:
        self._db().execute("SELECT 1").fetchone()

    def close(self) -> None:
        db = getattr(self._local, "db", None)
        if db is not None:
            db.close()
            self._local.db = None


def _no_result(job: Job) -> JobNotFound:
    if job.status == JobStatus.succeeded.value:
        return ResultExpired(f"the result of job {job.id!r} is no longer stored (results are "
                             "kept for `result_ttl_s` and within `max_results_bytes`)")
    return JobNotFound(f"job {job.id!r} has no result (status {job.status})")


def _lost(worker: str | None, stale_s: float, attempts: int) -> str:
    return (f"worker lost: {worker} sent no heartbeat for {stale_s:g} s; "
            f"gave up after {attempts} attempt(s)")


# ---- Redis -------------------------------------------------------------------------------
# KEYS of every script: [job hash, running set, queued zset, result key, results zset,
# result sizes hash, result bytes counter]; see RedisJobStore._keys.
_CLAIM = """
if redis.call('HGET', KEYS[1], 'status') ~= 'queued' then return 0 end
redis.call('HSET', KEYS[1], 'status', 'running', 'stage', 'starting', 'worker', ARGV[1],
           'started_at', ARGV[2], 'heartbeat_at', ARGV[2])
redis.call('HINCRBY', KEYS[1], 'attempts', 1)
redis.call('SADD', KEYS[2], ARGV[3])
redis.call('ZREM', KEYS[3], ARGV[3])
return 1
"""
_HEARTBEAT = """
if redis.call('HGET', KEYS[1], 'status') ~= 'running' then return 0 end
if redis.call('HGET', KEYS[1], 'worker') ~= ARGV[1] then return 0 end
redis.call('HSET', KEYS[1], 'heartbeat_at', ARGV[2])
if ARGV[3] ~= '' then redis.call('HSET', KEYS[1], 'progress', ARGV[3]) end
if ARGV[4] ~= '' then redis.call('HSET', KEYS[1], 'stage', ARGV[4]) end
return 1
"""
_FINISH = """
if redis.call('HGET', KEYS[1], 'status') ~= 'running' then return 0 end
if redis.call('HGET', KEYS[1], 'worker') ~= ARGV[1] then return 0 end
redis.call('SET', KEYS[4], ARGV[2], 'EX', ARGV[8])
redis.call('HSET', KEYS[1], 'status', 'succeeded', 'progress', '1', 'stage', 'done',
           'media_type', ARGV[3], 'summary', ARGV[4], 'finished_at', ARGV[5],
           'result_encoding', 'gzip')
redis.call('EXPIRE', KEYS[1], ARGV[6])
redis.call('SREM', KEYS[2], ARGV[7])
local size = string.len(ARGV[2])
redis.call('ZADD', KEYS[5], ARGV[5], ARGV[7])
redis.call('HSET', KEYS[6], ARGV[7], size)
redis.call('INCRBY', KEYS[7], size)
return 1
"""
_FAIL = """
local s = redis.call('HGET', KEYS[1], 'status')
if s ~= 'queued' and s ~= 'running' then return 0 end
if ARGV[1] ~= '' and redis.call('HGET', KEYS[1], 'worker') ~= ARGV[1] then return 0 end
redis.call('HSET', KEYS[1], 'status', 'failed', 'stage', 'failed', 'error', ARGV[2],
           'finished_at', ARGV[3], 'error_type', ARGV[6])
redis.call('EXPIRE', KEYS[1], ARGV[4])
redis.call('SREM', KEYS[2], ARGV[5])
redis.call('ZREM', KEYS[3], ARGV[5])
return 1
"""
_REQUEUE = """
if redis.call('HGET', KEYS[1], 'status') ~= 'running' then return 0 end
if redis.call('HGET', KEYS[1], 'worker') ~= ARGV[1] then return 0 end
redis.call('HSET', KEYS[1], 'status', 'queued', 'stage', 'retrying', 'worker', '')
redis.call('SREM', KEYS[2], ARGV[2])
redis.call('ZADD', KEYS[3], ARGV[3], ARGV[2])
return 1
"""
# Drop results, oldest first, while they are older than ARGV[1] or their total passes
# ARGV[2]; at most ARGV[3] of them. ARGV[4]: the job key prefix.
_EVICT = """
local n = 0
while n < tonumber(ARGV[3]) do
  local first = redis.call('ZRANGE', KEYS[5], 0, 0, 'WITHSCORES')
  if #first == 0 then break end
  local total = tonumber(redis.call('GET', KEYS[7]) or '0')
  if tonumber(first[2]) >= tonumber(ARGV[1]) and total <= tonumber(ARGV[2]) then break end
  local id = first[1]
  local size = tonumber(redis.call('HGET', KEYS[6], id) or '0')
  redis.call('ZREM', KEYS[5], id)
  redis.call('HDEL', KEYS[6], id)
  redis.call('DECRBY', KEYS[7], size)
  redis.call('DEL', ARGV[4] .. id .. ':result')
  n = n + 1
end
return n
"""


class RedisJobStore(JobStore):
    """Jobs as Redis hashes ``{prefix}:job:{id}``; running ids in ``{prefix}:running``,
    queued ones in the sorted set ``{prefix}:queued`` (score: when queued), results as
    ``{prefix}:job:{id}:result`` with their sizes in ``{prefix}:results`` (by finish time),
    ``{prefix}:results:sizes`` and the total in ``{prefix}:results:bytes``."""

    def __init__(self, url: str, prefix: str = KEY_PREFIX, ttl_s: float = 7 * 86400,
                 result_ttl_s: float | None = None) -> None:
        import redis  # lazy: the embedded backend does not need it

        self.r = redis.Redis.from_url(url, socket_timeout=10, socket_connect_timeout=2)
        self.prefix = prefix
        self.ttl = int(ttl_s)
        self.result_ttl = max(1, int(min(ttl_s, result_ttl_s or ttl_s)))
        self._claim = self.r.register_script(_CLAIM)
        self._hb = self.r.register_script(_HEARTBEAT)
        self._finish = self.r.register_script(_FINISH)
        self._fail = self.r.register_script(_FAIL)
        self._requeue = self.r.register_script(_REQUEUE)
        self._evict = self.r.register_script(_EVICT)

    def _k(self, job_id: str) -> str:
        return f"{self.prefix}:job:{job_id}"

    @property
    def _running(self) -> str:
        return f"{self.prefix}:running"

    def _keys(self, job_id: str) -> list[str]:
        p = self.prefix
        return [self._k(job_id), self._running, f"{p}:queued", self._k(job_id) + ":result",
                f"{p}:results", f"{p}:results:sizes", f"{p}:results:bytes"]

    def create(self, kind: str, params: dict[str, Any]) -> Job:
        job = Job(id=new_job_id(), kind=kind, params=params, created_at=time.time())
        d = {k: _enc(v) for k, v in asdict(job).items()}
        pipe = self.r.pipeline()  # MULTI/EXEC: the record and its queued index together
        pipe.hset(self._k(job.id), mapping=d)
        pipe.expire(self._k(job.id), self.ttl)
        pipe.zadd(f"{self.prefix}:queued", {job.id: job.created_at})
        pipe.execute()
        return job

    def get(self, job_id: str) -> Job:
        raw = self.r.hgetall(self._k(job_id))
        if not raw:
            raise JobNotFound(f"no job with id {job_id!r}")
        d = {k.decode(): v.decode() for k, v in raw.items()}
        return _dec(d)

    def claim(self, job_id: str, worker: str) -> Job | None:
        ok = self._claim(keys=self._keys(job_id), args=[worker, time.time(), job_id])
        return self.get(job_id) if ok else None

    def heartbeat(self, job_id, worker, progress=None, stage=None) -> bool:
        return bool(self._hb(keys=[self._k(job_id)], args=[
            worker, time.time(), "" if progress is None else progress, stage or ""]))

    def finish(self, job_id, worker, media_type, body, summary=None) -> bool:
        return bool(self._finish(
            keys=self._keys(job_id),
            args=[worker, compress(body), media_type, json.dumps(summary or {}), time.time(),
                  self.ttl, job_id, self.result_ttl]))

    def fail(self, job_id, error, worker=None, error_type=None) -> bool:
        return bool(self._fail(keys=self._keys(job_id),
                               args=[worker or "", error, time.time(), self.ttl, job_id,
                                     error_type or ""]))

    def result_raw(self, job_id: str) -> tuple[str, bytes, str | None]:
        job = self.get(job_id)
        body, encoding = self.r.get(self._k(job_id) + ":result"), self.r.hget(
            self._k(job_id), "result_encoding")
        if body is None:
            raise _no_result(job)
        return job.media_type or "application/octet-stream", body, (
            encoding.decode() if encoding else None)

    def queued_before(self, cutoff: float, limit: int = 1000) -> list[str]:
        return [x.decode() for x in self.r.zrangebyscore(f"{self.prefix}:queued", "-inf",
                                                         cutoff, start=0, num=limit)]

    def result_bytes(self) -> int:
        return int(self.r.get(f"{self.prefix}:results:bytes") or 0)

    def maintain(self, ttl_s, result_ttl_s, max_results_bytes, batch=200, pause_s=0.005):
        # records expire by their TTL; results by theirs, and here by age and the cap
        done = {"jobs": 0, "results": 0}
        cutoff = time.time() - min(result_ttl_s, self.result_ttl)
        while n := int(self._evict(keys=self._keys(""), args=[
                cutoff, int(max_results_bytes), batch, f"{self.prefix}:job:"])):
            done["results"] += n
            time.sleep(pause_s)
        for job_id in self.queued_before(time.time()):  # queued ids whose record expired
            if not self.r.exists(self._k(job_id)):
                self.r.zrem(f"{self.prefix}:queued", job_id)
        return done

    def reap(self, stale_s: float, max_attempts: int) -> list[tuple[str, str]]:
        now = time.time()
        out = []
        for raw in self.r.smembers(self._running):
            job_id = raw.decode()
            try:
                job = self.get(job_id)
            except JobNotFound:
                self.r.srem(self._running, job_id)
                continue
            if job.status != JobStatus.running.value:
                self.r.srem(self._running, job_id)
                continue
            if (job.heartbeat_at or 0) >= now - stale_s:
                continue
            if job.attempts < max_attempts:
                if self._requeue(keys=self._keys(job_id),
                                 args=[job.worker or "", job_id, now]):
                    out.append((job_id, "requeued"))
            elif self.fail(job_id, _lost(job.worker, stale_s, job.attempts), job.worker,
                               "WorkerLost"):
                out.append((job_id, "failed"))
        return out

    def counts(self) -> dict[str, int]:
        # Only running is indexed; the rest would need a scan (metrics use queue depth).
        return {JobStatus.running.value: int(self.r.scard(self._running))}

    def ping(self) -> None:
        self.r.ping()

    def close(self) -> None:
        self.r.close()


def _enc(v: Any) -> str:
    if isinstance(v, dict):
        return json.dumps(v)
    return "" if v is None else str(v)


def _dec(d: dict[str, str]) -> Job:
    def num(k: str) -> float | None:
        return float(d[k]) if d.get(k) else None

    return Job(
        id=d["id"], kind=d["kind"], status=d["status"], progress=float(d.get("progress") or 0),
        stage=d.get("stage") or "", error=d.get("error") or None,
        error_type=d.get("error_type") or None,
        params=json.loads(d.get("params") or "{}"), summary=json.loads(d.get("summary") or "{}"),
        media_type=d.get("media_type") or None, attempts=int(d.get("attempts") or 0),
        worker=d.get("worker") or None, created_at=float(d.get("created_at") or 0),
        started_at=num("started_at"), finished_at=num("finished_at"),
        heartbeat_at=num("heartbeat_at"),
    )


def _guard(cls: type) -> type:
    """Every store operation of ``cls`` raises StoreUnavailable (503) during an outage."""
    import functools

    for name in ("create", "get", "claim", "heartbeat", "finish", "fail", "result_raw",
                 "reap", "queued_before", "counts", "result_bytes", "maintain", "ping"):
        fn = cls.__dict__.get(name)
        if fn is None:
            continue

        def wrapped(*a: Any, _fn: Any = fn, **kw: Any) -> Any:
            with unavailable_as("job store"):
                return _fn(*a, **kw)

        setattr(cls, name, functools.wraps(fn)(wrapped))
    return cls


_guard(SqliteJobStore)
_guard(RedisJobStore)


def open_job_store(redis_url: str | None, data_dir: Path, *, prefix: str = KEY_PREFIX,
                   ttl_s: float = 7 * 86400, result_ttl_s: float | None = None) -> JobStore:
    """The job store of the configured backend."""
    if redis_url:
        return RedisJobStore(redis_url, prefix=prefix, ttl_s=ttl_s, result_ttl_s=result_ttl_s)
    return SqliteJobStore(Path(data_dir) / "jobs.db")
