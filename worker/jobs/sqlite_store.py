"""Job records in a SQLite file (WAL): the embedded backend, no server."""

from __future__ import annotations

import contextlib
import json
import os
import sqlite3
import threading
import time
from dataclasses import asdict
from pathlib import Path
from typing import Any, Iterator

from animeme.errors import JobNotFound

from worker.jobs.store import (
    GZIP,
    Job,
    JobStatus,
    JobStore,
    StoreUnavailable,
    compress,
    guard,
    lost_message,
    new_job_id,
    no_result,
)

_COLUMNS = [f for f in Job.__dataclass_fields__]
# A job re-queued while its worker could not reach the store (an outage past stale_s) and
# not claimed since still names that worker: its heartbeat or result takes it back.
_MINE = "worker=? AND status IN ('running','queued')"
_JSON_COLUMNS = {"params", "summary"}
_FINISHED = "status IN ('succeeded','failed')"
# A finished record the count cap may drop: no result nobody has read (those are bounded by
# max_results_bytes, and dropping one would lose work nobody collected).
_DROPPABLE = (f"{_FINISHED} AND (COALESCE(result_bytes, 0) = 0 OR result_read_at IS NOT NULL)")


class SqliteJobStore(JobStore):
    """Jobs in a SQLite file (WAL): the embedded backend.

    At most ``pool_size`` connections, checked out for one operation (or one transaction) by
    whichever thread runs it: the API's worker threads come and go (anyio ends an idle one
    after 10 s), and a connection per thread outlived its thread (44 -> 1262 open files,
    271 -> 521 MB over a long probe of ``GET /v1/jobs``).
    """

    def __init__(self, path: Path | str, pool_size: int = 8,
                 max_results_bytes: int | None = None) -> None:
        self.path = Path(path)
        self.max_results_bytes = max_results_bytes
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._pool_size = pool_size
        self._pool: list[sqlite3.Connection] = []   # idle connections
        self._open = 0                               # connections made (idle or in use)
        self._free = threading.Condition()
        self._pid = os.getpid()
        with self._db() as db:
            db.execute(
                "CREATE TABLE IF NOT EXISTS jobs (id TEXT PRIMARY KEY, kind TEXT, status TEXT, "
                "progress REAL, stage TEXT, error TEXT, error_type TEXT, params TEXT, "
                "summary TEXT, media_type TEXT, attempts INTEGER, worker TEXT, created_at REAL, "
                "started_at REAL, finished_at REAL, heartbeat_at REAL, result_bytes INTEGER, "
                "result_encoding TEXT, result_read_at REAL)"
            )
            cols = {row[1] for row in db.execute("PRAGMA table_info(jobs)")}
            for col, kind in (("error_type", "TEXT"), ("result_bytes", "INTEGER"),
                              ("result_encoding", "TEXT"), ("result_read_at", "REAL")):
                if col not in cols:  # a job database of an earlier version
                    db.execute(f"ALTER TABLE jobs ADD COLUMN {col} {kind}")
            db.execute("CREATE INDEX IF NOT EXISTS jobs_status ON jobs (status, created_at)")
            db.execute("CREATE INDEX IF NOT EXISTS jobs_finished ON jobs (finished_at)")
            db.execute("CREATE TABLE IF NOT EXISTS results (id TEXT PRIMARY KEY, body BLOB)")

    def _connect(self) -> sqlite3.Connection:
        db = sqlite3.connect(self.path, timeout=30, isolation_level=None,
                             check_same_thread=False)
        # before the first table exists (a new file): freed pages can be given back
        db.execute("PRAGMA auto_vacuum=INCREMENTAL")
        db.execute("PRAGMA journal_mode=WAL")
        db.execute("PRAGMA synchronous=NORMAL")
        return db

    @contextlib.contextmanager
    def _db(self) -> Iterator[sqlite3.Connection]:
        """A connection for one operation or transaction, back to the pool afterwards. At
        most ``pool_size`` exist: a thread waits (up to 30 s, then StoreUnavailable) for one
        rather than opening more (SQLite keeps a closed connection's file open while others
        hold locks on the file, so only a bounded count bounds the open files). A forked
        child never uses its parent's connections."""
        with self._free:
            if self._pid != os.getpid():
                self._pool, self._open, self._pid = [], 0, os.getpid()
            if not self._free.wait_for(lambda: self._pool or self._open < self._pool_size, 30):
                raise StoreUnavailable("all job store connections are busy; retry shortly")
            db = self._pool.pop() if self._pool else None
            self._open += db is None
        try:
            db = db or self._connect()
        except BaseException:
            with self._free:
                self._open -= 1
                self._free.notify()
            raise
        try:
            yield db
        finally:
            with self._free:
                self._pool.append(db)
                self._free.notify()

    def _one(self, sql: str, args: tuple = ()) -> tuple | None:
        with self._db() as db:
            return db.execute(sql, args).fetchone()

    def _all(self, sql: str, args: tuple = ()) -> list[tuple]:
        with self._db() as db:
            return db.execute(sql, args).fetchall()

    @contextlib.contextmanager
    def _transaction(self) -> Iterator[sqlite3.Connection]:
        """``BEGIN IMMEDIATE`` ... ``COMMIT`` on one connection (ROLLBACK on any error)."""
        with self._db() as db:
            db.execute("BEGIN IMMEDIATE")
            try:
                yield db
                db.execute("COMMIT")
            except BaseException:
                db.execute("ROLLBACK")
                raise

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
        with self._db() as db:
            db.execute(f"INSERT INTO jobs ({cols}) VALUES ({','.join('?' * len(_COLUMNS))})",
                       [d[c] for c in _COLUMNS])
        return job

    def get(self, job_id: str) -> Job:
        row = self._one(f"SELECT {','.join(_COLUMNS)} FROM jobs WHERE id=?", (job_id,))
        if row is None:
            raise JobNotFound(f"no job with id {job_id!r}")
        return self._row(row)

    def _update(self, sql: str, args: tuple) -> bool:
        with self._db() as db:
            return db.execute(sql, args).rowcount == 1

    def claim(self, job_id: str, worker: str) -> Job | None:
        now = time.time()
        ok = self._update(
            "UPDATE jobs SET status='running', stage='starting', worker=?, attempts=attempts+1, "
            "started_at=?, heartbeat_at=? WHERE id=? AND status='queued'",
            (worker, now, now, job_id))
        return self.get(job_id) if ok else None

    def heartbeat(self, job_id, worker, progress=None, stage=None) -> bool:
        return self._update(
            "UPDATE jobs SET status='running', heartbeat_at=?, progress=COALESCE(?, progress), "
            f"stage=COALESCE(?, stage) WHERE id=? AND {_MINE}",
            (time.time(), progress, stage, job_id, worker))

    def finish(self, job_id, worker, media_type, body, summary=None) -> bool:
        stored = compress(body)
        with self._transaction() as db:
            n = db.execute(
                "UPDATE jobs SET status='succeeded', progress=1, stage='done', media_type=?, "
                "summary=?, finished_at=?, result_bytes=?, result_encoding=? "
                f"WHERE id=? AND {_MINE}",
                (media_type, json.dumps(summary or {}), time.time(), len(stored), GZIP, job_id,
                 worker)).rowcount
            if n == 1:
                db.execute("INSERT OR REPLACE INTO results (id, body) VALUES (?, ?)",
                           (job_id, stored))
                if self.max_results_bytes is not None:
                    self._drop_read(db, self.max_results_bytes)
        return n == 1

    @staticmethod
    def _drop_read(db: sqlite3.Connection, cap: int, batch: int = 200) -> int:
        """Drop results that were read, oldest first, until all results fit ``cap`` (or no
        read one is left): an unread result is never dropped for the cap. In ``db``'s
        transaction; returns how many were dropped."""
        excess = db.execute("SELECT COALESCE(SUM(result_bytes), 0) FROM jobs "
                            "WHERE result_bytes > 0").fetchone()[0] - cap
        if excess <= 0:
            return 0
        take, freed = [], 0
        for job_id, size in db.execute(
                "SELECT id, result_bytes FROM jobs WHERE result_bytes > 0 AND result_read_at "
                "IS NOT NULL ORDER BY finished_at LIMIT ?", (batch,)).fetchall():
            if freed >= excess:
                break
            take.append(job_id)
            freed += size
        if take:
            marks = ",".join("?" * len(take))
            db.execute(f"DELETE FROM results WHERE id IN ({marks})", take)
            db.execute(f"UPDATE jobs SET result_bytes=0 WHERE id IN ({marks})", take)
        return len(take)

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
        row = self._one("SELECT r.body, j.result_encoding, j.result_read_at FROM results r "
                        "JOIN jobs j ON j.id = r.id WHERE r.id=?", (job_id,))
        if row is None:
            raise no_result(job)
        if row[2] is None:  # the first read: from now on the cap may drop it
            self._update("UPDATE jobs SET result_read_at=? WHERE id=?", (time.time(), job_id))
        return job.media_type or "application/octet-stream", bytes(row[0]), row[1]

    def unread_bytes(self) -> int:
        row = self._one("SELECT COALESCE(SUM(result_bytes), 0) FROM jobs "
                        "WHERE result_bytes > 0 AND result_read_at IS NULL")
        return int(row[0])

    def reap(self, stale_s, max_attempts, settle=None) -> list[tuple[str, str]]:
        now = time.time()
        out = []
        rows = self._all("SELECT id, attempts, worker FROM jobs WHERE status='running' "
                         "AND heartbeat_at < ?", (now - stale_s,))
        for job_id, attempts, worker in rows:
            if settle is not None and settle(job_id, worker):
                out.append((job_id, "settled"))
            elif attempts < max_attempts:
                if self._update("UPDATE jobs SET status='queued', stage='retrying' "  # see _MINE
                                "WHERE id=? AND status='running' AND worker=?", (job_id, worker)):
                    out.append((job_id, "requeued"))
            elif self.fail(job_id, lost_message(worker, stale_s, attempts), worker, "WorkerLost"):
                out.append((job_id, "failed"))
        return out

    def queued_before(self, cutoff: float, limit: int = 1000) -> list[str]:
        rows = self._all("SELECT id FROM jobs WHERE status='queued' AND created_at < ? LIMIT ?",
                         (cutoff, limit))
        return [r[0] for r in rows]

    def result_bytes(self) -> int:
        row = self._one("SELECT COALESCE(SUM(result_bytes), 0) FROM jobs WHERE result_bytes > 0")
        return int(row[0])

    def _batch(self, select: str, args: tuple, *, records: bool) -> int:
        """Drop one batch of results (and, with ``records``, their job records) in one
        short write transaction: other writers wait for at most one batch."""
        with self._transaction() as db:
            ids = [r[0] for r in db.execute(select, args).fetchall()]
            if ids:
                marks = ",".join("?" * len(ids))
                db.execute(f"DELETE FROM results WHERE id IN ({marks})", ids)
                if records:
                    db.execute(f"DELETE FROM jobs WHERE id IN ({marks})", ids)
                else:
                    db.execute(f"UPDATE jobs SET result_bytes=0 WHERE id IN ({marks})", ids)
        return len(ids)

    def maintain(self, ttl_s, result_ttl_s, max_results_bytes, batch=200, pause_s=0.005,
                 max_records=None):
        now = time.time()
        done = {"jobs": 0, "results": 0}
        finished = "status IN ('succeeded','failed') AND finished_at < ?"
        while n := self._batch(f"SELECT id FROM jobs WHERE {finished} LIMIT ?",
                               (now - ttl_s, batch), records=True):
            done["jobs"] += n
            time.sleep(pause_s)  # let a waiting writer in between batches
        while max_records is not None and (n := self._batch(
                f"SELECT id FROM jobs WHERE {_DROPPABLE} ORDER BY finished_at LIMIT "
                f"MAX(0, MIN(?, (SELECT COUNT(*) FROM jobs WHERE {_FINISHED}) - ?))",
                (batch, max_records), records=True)):
            done["jobs"] += n
            time.sleep(pause_s)
        while n := self._batch("SELECT id FROM jobs WHERE result_bytes > 0 AND finished_at < ? "
                               "LIMIT ?", (now - result_ttl_s, batch), records=False):
            done["results"] += n
            time.sleep(pause_s)
        while n := self._cap_batch(max_results_bytes, batch):  # read ones, oldest first
            done["results"] += n
            time.sleep(pause_s)
        self._give_back_pages(batch * 16, pause_s)
        return done

    def _cap_batch(self, cap: int, batch: int) -> int:
        with self._transaction() as db:
            return self._drop_read(db, cap, batch)

    def _give_back_pages(self, pages: int, pause_s: float) -> None:
        """Return free pages to the file system, ``pages`` at a time (incremental vacuum);
        a database made before auto_vacuum was on is converted once (VACUUM)."""
        with self._db() as db:
            self._vacuum(db, pages, pause_s)

    @staticmethod
    def _vacuum(db: sqlite3.Connection, pages: int, pause_s: float) -> None:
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
        rows = self._all("SELECT status, COUNT(*) FROM jobs GROUP BY status")
        return {s.value: 0 for s in JobStatus} | dict(rows)

    def ping(self) -> None:
        self._one("SELECT 1")

    def close(self) -> None:
        """Close the idle connections (the store stays usable: it opens new ones)."""
        with self._free:
            idle, self._pool = self._pool, []
            self._open -= len(idle)
            self._free.notify_all()
        for db in idle:
            db.close()


guard(SqliteJobStore)
