"""Job records in Redis: hashes, indexes and results changed by Lua scripts, each atomic.

Any number of API processes and ``animeme worker`` processes on any host share one store.
"""

from __future__ import annotations

import json
import time
from dataclasses import asdict
from typing import Any

from animeme.errors import JobNotFound

from worker.jobs.store import (
    Job,
    JobStatus,
    JobStore,
    compress,
    guard,
    lost_message,
    new_job_id,
    no_result,
)
from worker.queue import KEY_PREFIX


PROBE_TIMEOUT_S = 1.0

# KEYS of every script: [job hash, running set, queued zset, result key, results zset,
# result sizes hash, result bytes counter, read results zset, unread bytes counter,
# finished records zset]; see RedisJobStore._keys.
_CLAIM = """
if redis.call('HGET', KEYS[1], 'status') ~= 'queued' then return 0 end
redis.call('HSET', KEYS[1], 'status', 'running', 'stage', 'starting', 'worker', ARGV[1],
           'started_at', ARGV[2], 'heartbeat_at', ARGV[2])
redis.call('HINCRBY', KEYS[1], 'attempts', 1)
redis.call('SADD', KEYS[2], ARGV[3])
redis.call('ZREM', KEYS[3], ARGV[3])
return 1
"""
# A job re-queued while its worker could not reach the store (an outage past stale_s) and
# not claimed since still names that worker: its heartbeat or result takes it back.
_RECLAIM = """
local s = redis.call('HGET', KEYS[1], 'status')
if s ~= 'running' and s ~= 'queued' then return 0 end
if redis.call('HGET', KEYS[1], 'worker') ~= ARGV[1] then return 0 end
if s == 'queued' then
  redis.call('HSET', KEYS[1], 'status', 'running')
  redis.call('SADD', KEYS[2], ARGV[5])
  redis.call('ZREM', KEYS[3], ARGV[5])
end
"""
_HEARTBEAT = _RECLAIM + """
redis.call('HSET', KEYS[1], 'heartbeat_at', ARGV[2])
if ARGV[3] ~= '' then redis.call('HSET', KEYS[1], 'progress', ARGV[3]) end
if ARGV[4] ~= '' then redis.call('HSET', KEYS[1], 'stage', ARGV[4]) end
return 1
"""
_FINISH = _RECLAIM.replace("ARGV[5]", "ARGV[7]") + """
redis.call('SET', KEYS[4], ARGV[2], 'EX', ARGV[8])
redis.call('HSET', KEYS[1], 'status', 'succeeded', 'progress', '1', 'stage', 'done',
           'media_type', ARGV[3], 'summary', ARGV[4], 'finished_at', ARGV[5],
           'result_encoding', 'gzip')
redis.call('EXPIRE', KEYS[1], ARGV[6])
redis.call('SREM', KEYS[2], ARGV[7])
redis.call('ZADD', KEYS[10], ARGV[5], ARGV[7])
local size = string.len(ARGV[2])
redis.call('ZADD', KEYS[5], ARGV[5], ARGV[7])
redis.call('HSET', KEYS[6], ARGV[7], size)
redis.call('INCRBY', KEYS[7], size)
redis.call('INCRBY', KEYS[9], size)
return 1
"""
# The first read of a stored result: from now on the cap may drop it. ARGV[1]: the job id.
_READ = """
local at = redis.call('ZSCORE', KEYS[5], ARGV[1])
if not at or redis.call('ZSCORE', KEYS[8], ARGV[1]) then return 0 end
redis.call('ZADD', KEYS[8], at, ARGV[1])
redis.call('DECRBY', KEYS[9], tonumber(redis.call('HGET', KEYS[6], ARGV[1]) or '0'))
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
redis.call('ZADD', KEYS[10], ARGV[3], ARGV[5])
return 1
"""
_REQUEUE = """
if redis.call('HGET', KEYS[1], 'status') ~= 'running' then return 0 end
if redis.call('HGET', KEYS[1], 'worker') ~= ARGV[1] then return 0 end
redis.call('HSET', KEYS[1], 'status', 'queued', 'stage', 'retrying')  -- worker: see _RECLAIM
redis.call('SREM', KEYS[2], ARGV[2])
redis.call('ZADD', KEYS[3], ARGV[3], ARGV[2])
return 1
"""
_DROP_RESULT = """
local function drop(id)
  local size = tonumber(redis.call('HGET', KEYS[6], id) or '0')
  if redis.call('ZREM', KEYS[8], id) == 0 then redis.call('DECRBY', KEYS[9], size) end
  redis.call('ZREM', KEYS[5], id)
  redis.call('HDEL', KEYS[6], id)
  redis.call('DECRBY', KEYS[7], size)
  redis.call('DEL', ARGV[4] .. id .. ':result')
end
"""
# The count cap on finished records: while more than ARGV[1] are indexed, drop the oldest
# (record and result), at most ARGV[2] of them; one whose result nobody has read is kept
# (those are bounded by the result cap). ARGV[3]: records finished before it have expired
# by their TTL (only their index entries are left). ARGV[4]: the job key prefix.
_TRIM = _DROP_RESULT + """
redis.call('ZREMRANGEBYSCORE', KEYS[10], '-inf', '(' .. ARGV[3])
local excess = redis.call('ZCARD', KEYS[10]) - tonumber(ARGV[1])
local n, i = 0, 0
while n < excess and n < tonumber(ARGV[2]) do
  local first = redis.call('ZRANGE', KEYS[10], i, i)
  if #first == 0 then break end
  local id = first[1]
  if redis.call('ZSCORE', KEYS[5], id) and not redis.call('ZSCORE', KEYS[8], id) then
    i = i + 1
  else
    if redis.call('ZSCORE', KEYS[5], id) then drop(id) end
    redis.call('DEL', ARGV[4] .. id)
    redis.call('ZREM', KEYS[10], id)
    n = n + 1
  end
end
return n
"""
# Drop results, oldest first: any older than ARGV[1] (unread ones too), then read ones
# while their total passes ARGV[2] (an unread result is never dropped for the cap); at most
# ARGV[3] of them. ARGV[4]: the job key prefix.
_EVICT = _DROP_RESULT + """
local n = 0
while n < tonumber(ARGV[3]) do
  local first = redis.call('ZRANGE', KEYS[5], 0, 0, 'WITHSCORES')
  if #first == 0 or tonumber(first[2]) >= tonumber(ARGV[1]) then break end
  drop(first[1])
  n = n + 1
end
while n < tonumber(ARGV[3]) do
  if tonumber(redis.call('GET', KEYS[7]) or '0') <= tonumber(ARGV[2]) then break end
  local first = redis.call('ZRANGE', KEYS[8], 0, 0)
  if #first == 0 then break end
  drop(first[1])
  n = n + 1
end
return n
"""


class RedisJobStore(JobStore):
    """Jobs as Redis hashes ``{prefix}:job:{id}``; running ids in ``{prefix}:running``,
    queued ones in the sorted set ``{prefix}:queued`` (score: when queued), results as
    ``{prefix}:job:{id}:result`` with their sizes in ``{prefix}:results`` (by finish time),
    ``{prefix}:results:sizes`` and the total in ``{prefix}:results:bytes``; finished ids
    in ``{prefix}:finished`` (score: when finished), for the count cap on records."""

    def __init__(self, url: str, prefix: str = KEY_PREFIX, ttl_s: float = 7 * 86400,
                 result_ttl_s: float | None = None, max_results_bytes: int | None = None) -> None:
        import redis  # lazy: the embedded backend does not need it

        self.r = redis.Redis.from_url(url, socket_timeout=10, socket_connect_timeout=2)
        # /readyz pings through this one: a hung Redis is "not ready" in 1 s, not in 10
        self._probe = redis.Redis.from_url(url, socket_timeout=PROBE_TIMEOUT_S,
                                           socket_connect_timeout=PROBE_TIMEOUT_S)
        self.prefix = prefix
        self.ttl = int(ttl_s)
        self.result_ttl = max(1, int(min(ttl_s, result_ttl_s or ttl_s)))
        self._claim = self.r.register_script(_CLAIM)
        self._hb = self.r.register_script(_HEARTBEAT)
        self._finish = self.r.register_script(_FINISH)
        self._fail = self.r.register_script(_FAIL)
        self._requeue = self.r.register_script(_REQUEUE)
        self._evict = self.r.register_script(_EVICT)
        self._read = self.r.register_script(_READ)
        self._trim = self.r.register_script(_TRIM)
        self.max_results_bytes = max_results_bytes

    def _k(self, job_id: str) -> str:
        return f"{self.prefix}:job:{job_id}"

    @property
    def _running(self) -> str:
        return f"{self.prefix}:running"

    def _keys(self, job_id: str) -> list[str]:
        p = self.prefix
        return [self._k(job_id), self._running, f"{p}:queued", self._k(job_id) + ":result",
                f"{p}:results", f"{p}:results:sizes", f"{p}:results:bytes",
                f"{p}:results:read", f"{p}:results:unread", f"{p}:finished"]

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
        return bool(self._hb(keys=self._keys(job_id), args=[
            worker, time.time(), "" if progress is None else progress, stage or "", job_id]))

    def finish(self, job_id, worker, media_type, body, summary=None) -> bool:
        done = bool(self._finish(
            keys=self._keys(job_id),
            args=[worker, compress(body), media_type, json.dumps(summary or {}), time.time(),
                  self.ttl, job_id, self.result_ttl]))
        if done and self.max_results_bytes is not None:  # the cap, as the result is written
            self._evict(keys=self._keys(""), args=[0, int(self.max_results_bytes), 1000,
                                                   f"{self.prefix}:job:"])
        return done

    def fail(self, job_id, error, worker=None, error_type=None) -> bool:
        return bool(self._fail(keys=self._keys(job_id),
                               args=[worker or "", error, time.time(), self.ttl, job_id,
                                     error_type or ""]))

    def result_raw(self, job_id: str) -> tuple[str, bytes, str | None]:
        job = self.get(job_id)
        body, encoding = self.r.get(self._k(job_id) + ":result"), self.r.hget(
            self._k(job_id), "result_encoding")
        if body is None:
            raise no_result(job)
        self._read(keys=self._keys(job_id), args=[job_id])
        return job.media_type or "application/octet-stream", body, (
            encoding.decode() if encoding else None)

    def queued_before(self, cutoff: float, limit: int = 1000) -> list[str]:
        return [x.decode() for x in self.r.zrangebyscore(f"{self.prefix}:queued", "-inf",
                                                         cutoff, start=0, num=limit)]

    def result_bytes(self) -> int:
        return int(self.r.get(f"{self.prefix}:results:bytes") or 0)

    def unread_bytes(self) -> int:
        return int(self.r.get(f"{self.prefix}:results:unread") or 0)

    def maintain(self, ttl_s, result_ttl_s, max_results_bytes, batch=200, pause_s=0.005,
                 max_records=None):
        # records expire by their TTL (and here by the count cap); results by theirs, and
        # here by age and the cap
        done = {"jobs": 0, "results": 0}
        expired = time.time() - self.ttl  # these records' hashes have expired by now
        while n := int(self._trim(keys=self._keys(""), args=[
                2**62 if max_records is None else int(max_records), batch, expired,
                f"{self.prefix}:job:"])):
            done["jobs"] += n
            time.sleep(pause_s)
        cutoff = time.time() - min(result_ttl_s, self.result_ttl)
        while n := int(self._evict(keys=self._keys(""), args=[
                cutoff, int(max_results_bytes), batch, f"{self.prefix}:job:"])):
            done["results"] += n
            time.sleep(pause_s)
        for job_id in self.queued_before(time.time()):  # queued ids whose record expired
            if not self.r.exists(self._k(job_id)):
                self.r.zrem(f"{self.prefix}:queued", job_id)
        return done

    def reap(self, stale_s, max_attempts, settle=None) -> list[tuple[str, str]]:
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
            if settle is not None and settle(job_id, job.worker):
                out.append((job_id, "settled"))
            elif job.attempts < max_attempts:
                if self._requeue(keys=self._keys(job_id),
                                 args=[job.worker or "", job_id, now]):
                    out.append((job_id, "requeued"))
            elif self.fail(job_id, lost_message(job.worker, stale_s, job.attempts), job.worker,
                               "WorkerLost"):
                out.append((job_id, "failed"))
        return out

    def counts(self) -> dict[str, int]:
        # Only running is indexed; the rest would need a scan (metrics use queue depth).
        return {JobStatus.running.value: int(self.r.scard(self._running))}

    def ping(self) -> None:
        self._probe.ping()

    def close(self) -> None:
        self.r.close()
        self._probe.close()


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


guard(RedisJobStore)
