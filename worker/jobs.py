"""Job records: status, progress, heartbeats and results, on SQLite or Redis.

The queue (huey) only carries job ids; this store is what the API reads. Both backends keep
the same record and the same transitions, each one atomic (a SQL ``UPDATE ... WHERE status``
or a Redis Lua script), so several API processes and workers can share a store:

    queued --claim--> running --finish--> succeeded
                         |  \\--fail----> failed
                         \\-- no heartbeat for stale_s --> queued (attempts < max) | failed

Records and results survive a restart of every process (SQLite file; Redis persistence).
"""

from __future__ import annotations

import enum
import json
import os
import sqlite3
import threading
import time
import uuid
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from animeme.errors import JobNotFound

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
    def result(self, job_id: str) -> tuple[str, bytes]: ...
    def reap(self, stale_s: float, max_attempts: int) -> list[tuple[str, str]]: ...
    def counts(self) -> dict[str, int]: ...
    def purge(self, ttl_s: float) -> int:
        """Forget finished jobs older than ``ttl_s`` (Redis expires them by itself)."""
        return 0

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
                "started_at REAL, finished_at REAL, heartbeat_at REAL)"
            )
            cols = {row[1] for row in db.execute("PRAGMA table_info(jobs)")}
            if "error_type" not in cols:  # a job database of an earlier version
                db.execute("ALTER TABLE jobs ADD COLUMN error_type TEXT")
            db.execute("CREATE INDEX IF NOT EXISTS jobs_status ON jobs (status)")
            db.execute("CREATE TABLE IF NOT EXISTS results (id TEXT PRIMARY KEY, body BLOB)")

    def _db(self) -> sqlite3.Connection:
        db = getattr(self._local, "db", None)
        if db is None or getattr(self._local, "pid", None) != os.getpid():
            db = sqlite3.connect(self.path, timeout=30, isolation_level=None,
                                 check_same_thread=False)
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
        db = self._db()
        db.execute("BEGIN IMMEDIATE")
        try:
            n = db.execute(
                "UPDATE jobs SET status='succeeded', progress=1, stage='done', media_type=?, "
                "summary=?, finished_at=? WHERE id=? AND status='running' AND worker=?",
                (media_type, json.dumps(summary or {}), time.time(), job_id, worker)).rowcount
            if n == 1:
                db.execute("INSERT OR REPLACE INTO results (id, body) VALUES (?, ?)",
                           (job_id, body))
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

    def result(self, job_id: str) -> tuple[str, bytes]:
        job = self.get(job_id)
        row = self._db().execute("SELECT body FROM results WHERE id=?", (job_id,)).fetchone()
        if row is None:
            raise JobNotFound(f"job {job_id!r} has no result (status {job.status})")
        return job.media_type or "application/octet-stream", bytes(row[0])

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

    def purge(self, ttl_s: float) -> int:
        db = self._db()
        cutoff = time.time() - ttl_s
        db.execute("BEGIN IMMEDIATE")
        try:
            db.execute("DELETE FROM results WHERE id IN (SELECT id FROM jobs WHERE "
                       "status IN ('succeeded','failed') AND finished_at < ?)", (cutoff,))
            n = db.execute("DELETE FROM jobs WHERE status IN ('succeeded','failed') AND "
                           "finished_at < ?", (cutoff,)).rowcount
            db.execute("COMMIT")
        except BaseException:
            db.execute("ROLLBACK")
            raise
        return n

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


def _lost(worker: str | None, stale_s: float, attempts: int) -> str:
    return (f"worker lost: {worker} sent no heartbeat for {stale_s:g} s; "
            f"gave up after {attempts} attempt(s)")


# ---- Redis -------------------------------------------------------------------------------
_CLAIM = """
if redis.call('HGET', KEYS[1], 'status') ~= 'queued' then return 0 end
redis.call('HSET', KEYS[1], 'status', 'running', 'stage', 'starting', 'worker', ARGV[1],
           'started_at', ARGV[2], 'heartbeat_at', ARGV[2])
redis.call('HINCRBY', KEYS[1], 'attempts', 1)
redis.call('SADD', KEYS[2], ARGV[3])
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
redis.call('SET', KEYS[2], ARGV[2], 'EX', ARGV[6])
redis.call('HSET', KEYS[1], 'status', 'succeeded', 'progress', '1', 'stage', 'done',
           'media_type', ARGV[3], 'summary', ARGV[4], 'finished_at', ARGV[5])
redis.call('EXPIRE', KEYS[1], ARGV[6])
redis.call('SREM', KEYS[3], ARGV[7])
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
return 1
"""
_REQUEUE = """
if redis.call('HGET', KEYS[1], 'status') ~= 'running' then return 0 end
if redis.call('HGET', KEYS[1], 'worker') ~= ARGV[1] then return 0 end
redis.call('HSET', KEYS[1], 'status', 'queued', 'stage', 'retrying', 'worker', '')
redis.call('SREM', KEYS[2], ARGV[2])
return 1
"""


class RedisJobStore(JobStore):
    """Jobs as Redis hashes ``{prefix}:job:{id}``; running ids in ``{prefix}:running``."""

    def __init__(self, url: str, prefix: str = KEY_PREFIX, ttl_s: float = 7 * 86400) -> None:
        import redis  # lazy: the embedded backend does not need it

        self.r = redis.Redis.from_url(url)
        self.prefix = prefix
        self.ttl = int(ttl_s)
        self._claim = self.r.register_script(_CLAIM)
        self._hb = self.r.register_script(_HEARTBEAT)
        self._finish = self.r.register_script(_FINISH)
        self._fail = self.r.register_script(_FAIL)
        self._requeue = self.r.register_script(_REQUEUE)

    def _k(self, job_id: str) -> str:
        return f"{self.prefix}:job:{job_id}"

    @property
    def _running(self) -> str:
        return f"{self.prefix}:running"

    def create(self, kind: str, params: dict[str, Any]) -> Job:
        job = Job(id=new_job_id(), kind=kind, params=params, created_at=time.time())
        d = {k: _enc(v) for k, v in asdict(job).items()}
        pipe = self.r.pipeline()
        pipe.hset(self._k(job.id), mapping=d)
        pipe.expire(self._k(job.id), self.ttl)
        pipe.execute()
        return job

    def get(self, job_id: str) -> Job:
        raw = self.r.hgetall(self._k(job_id))
        if not raw:
            raise JobNotFound(f"no job with id {job_id!r}")
        d = {k.decode(): v.decode() for k, v in raw.items()}
        return _dec(d)

    def claim(self, job_id: str, worker: str) -> Job | None:
        ok = self._claim(keys=[self._k(job_id), self._running], args=[worker, time.time(), job_id])
        return self.get(job_id) if ok else None

    def heartbeat(self, job_id, worker, progress=None, stage=None) -> bool:
        return bool(self._hb(keys=[self._k(job_id)], args=[
            worker, time.time(), "" if progress is None else progress, stage or ""]))

    def finish(self, job_id, worker, media_type, body, summary=None) -> bool:
        return bool(self._finish(
            keys=[self._k(job_id), self._k(job_id) + ":result", self._running],
            args=[worker, body, media_type, json.dumps(summary or {}), time.time(), self.ttl,
                  job_id]))

    def fail(self, job_id, error, worker=None, error_type=None) -> bool:
        return bool(self._fail(keys=[self._k(job_id), self._running],
                               args=[worker or "", error, time.time(), self.ttl, job_id,
                                     error_type or ""]))

    def result(self, job_id: str) -> tuple[str, bytes]:
        job = self.get(job_id)
        body = self.r.get(self._k(job_id) + ":result")
        if body is None:
            raise JobNotFound(f"job {job_id!r} has no result (status {job.status})")
        return job.media_type or "application/octet-stream", body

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
                if self._requeue(keys=[self._k(job_id), self._running],
                                 args=[job.worker or "", job_id]):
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


def open_job_store(redis_url: str | None, data_dir: Path, *, prefix: str = KEY_PREFIX,
                   ttl_s: float = 7 * 86400) -> JobStore:
    """The job store of the configured backend."""
    if redis_url:
        return RedisJobStore(redis_url, prefix=prefix, ttl_s=ttl_s)
    return SqliteJobStore(Path(data_dir) / "jobs.db")
