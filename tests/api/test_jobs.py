"""Jobs: status, results, persistence across an API restart, lost workers."""

from __future__ import annotations

import time

from fastapi.testclient import TestClient

from service.app import create_app
from tests.api.conftest import make_settings, phonemes, wait_job
from worker.jobs import SqliteJobStore, compress


def test_unknown_job_is_404(client: TestClient) -> None:
    r = client.get("/v1/jobs/nope")
    assert r.status_code == 404 and "nope" in r.json()["error"]["message"]
    assert client.get("/v1/jobs/nope/result").status_code == 404


def test_result_of_unfinished_job_is_409(tmp_path, builtin_dir) -> None:
    s = make_settings(tmp_path, builtin_dir)
    with TestClient(create_app(s, inprocess_workers=0)) as c:
        job = c.post("/v1/synthesize", json={"phonemes": phonemes(), "wait_s": 0}).json()
        r = c.get(f"/v1/jobs/{job['id']}/result")
        assert r.status_code == 409 and "queued" in r.json()["error"]["message"]
        assert r.json()["error"]["job"]["status"] == "queued"


def test_jobs_and_results_survive_an_api_restart(tmp_path, builtin_dir) -> None:
    s = make_settings(tmp_path, builtin_dir)
    with TestClient(create_app(s, inprocess_workers=0)) as c:  # queued, nobody consumes
        job_id = c.post("/v1/synthesize", json={"phonemes": phonemes(), "wait_s": 0}).json()["id"]
    with TestClient(create_app(s, inprocess_workers=1)) as c:  # restarted, with a worker
        done = wait_job(c, job_id)
        assert done["status"] == "succeeded"
        first = c.get(f"/v1/jobs/{job_id}/result").content
    with TestClient(create_app(s)) as c:  # and again: the result is still there
        assert c.get(f"/v1/jobs/{job_id}").json()["status"] == "succeeded"
        assert c.get(f"/v1/jobs/{job_id}/result").content == first


def _claim_as_dead_worker(s, job_id: str) -> None:
    store = SqliteJobStore(s.data_dir / "jobs.db")
    assert store.claim(job_id, "deadhost:1:1") is not None  # a worker took it, then died
    assert store.get(job_id).status == "running"             # as the next API will find it


def test_lost_worker_job_is_retried(tmp_path, builtin_dir) -> None:
    s = make_settings(tmp_path, builtin_dir, job_stale_s=0.6, job_max_attempts=2)
    with TestClient(create_app(s, inprocess_workers=0)) as c:
        job_id = c.post("/v1/synthesize", json={"phonemes": phonemes(), "wait_s": 0}).json()["id"]
    # the queued message is consumed by a worker that dies mid-job:
    from worker import tasks
    ctx = tasks.WorkerContext(tasks.QueueConfig(None, s.data_dir, s.models_path, builtin_dir))
    assert ctx.huey.dequeue() is not None
    _claim_as_dead_worker(s, job_id)
    with TestClient(create_app(s, inprocess_workers=1)) as c:
        # its record says running (checked above: on a loaded machine the reaper may already
        # have retried it by the time the app answers, job_stale_s being 0.6 s)
        done = wait_job(c, job_id)
        assert done["status"] == "succeeded", done
        assert done["attempts"] == 2


def test_lost_worker_job_fails_with_reason_after_max_attempts(tmp_path, builtin_dir) -> None:
    s = make_settings(tmp_path, builtin_dir, job_stale_s=0.5, job_max_attempts=1)
    with TestClient(create_app(s, inprocess_workers=0)) as c:
        job_id = c.post("/v1/synthesize", json={"phonemes": phonemes(), "wait_s": 0}).json()["id"]
        c.app.state.runtime.ctx.huey.dequeue()
        _claim_as_dead_worker(s, job_id)
        job = wait_job(c, job_id)
        assert job["status"] == "failed"
        assert "worker lost" in job["error"] and "1 attempt" in job["error"]
        r = c.get(f"/v1/jobs/{job_id}/result")
        assert r.status_code == 409 and "worker lost" in r.json()["error"]["message"]


def test_a_finished_job_cannot_be_claimed_again(tmp_path) -> None:
    store = SqliteJobStore(tmp_path / "jobs.db")
    job = store.create("synthesize", {})
    assert store.claim(job.id, "w1") is not None
    assert store.claim(job.id, "w2") is None  # duplicate delivery is skipped
    assert not store.finish(job.id, "w2", "text/plain", b"x")  # only the holder may finish
    assert store.finish(job.id, "w1", "text/plain", b"ok")
    assert store.result(job.id) == ("text/plain", b"ok")
    assert store.reap(0.0, 5) == []  # finished jobs are never reaped


def test_finished_jobs_are_purged_after_their_ttl(tmp_path) -> None:
    store = SqliteJobStore(tmp_path / "jobs.db")
    old, new, running = (store.create("synthesize", {}) for _ in range(3))
    for job in (old, new):
        store.claim(job.id, "w")
        store.finish(job.id, "w", "text/plain", b"x")
    store.claim(running.id, "w")
    store._all("UPDATE jobs SET finished_at = finished_at - 100 WHERE id = ?", (old.id,))
    assert store.purge(50) == 1
    import pytest
    from animeme.errors import JobNotFound
    with pytest.raises(JobNotFound):
        store.get(old.id)
    assert store.get(new.id).status == "succeeded" and store.get(running.id).status == "running"


def test_a_stalled_worker_does_not_register_a_taken_over_build(tmp_path, builtin_dir,
                                                               corpus_dir) -> None:
    """Worker A stalls past stale_s, the job is re-queued and B holds it: A must not
    register a version (nor finish the job) when it wakes up."""
    from tests.api.conftest import tar_gz
    from worker import tasks

    s = make_settings(tmp_path, builtin_dir)
    with TestClient(create_app(s, inprocess_workers=0)) as c:
        r = c.post("/v1/models", data={"name": "spk"}, files={"file": ("c.tgz", tar_gz(corpus_dir))})
        job_id = r.json()["id"]
        ctx = c.app.state.runtime.ctx
        store = ctx.jobs
        assert store.claim(job_id, "A") is not None
        store._all("UPDATE jobs SET status='queued', worker=NULL WHERE id=?", (job_id,))
        assert store.claim(job_id, "B") is not None  # re-queued and taken by B meanwhile
        hb = tasks.Heartbeat(store, job_id, "A", 60)
        job = store.get(job_id)
        import pytest
        with pytest.raises(tasks.JobLost):
            tasks.build_job(ctx, job_id, job.params, lambda f, st: None, hb.still_mine)
        assert c.get("/v1/models/spk").status_code == 404
        assert store.get(job_id).worker == "B"


def test_a_failed_queued_synthesis_answers_with_its_error_class_status(tmp_path, builtin_dir) -> None:
    """The worker stores the exception class; the reply's status is that class's, and a bad
    request that only the method can see is a 422 whether it ran inline or on the queue."""
    s = make_settings(tmp_path, builtin_dir, inline_max_duration_s=0.0)   # every request queued
    bad = {"phonemes": [{"phoneme": "x", "start": 0.0, "end": 0.2}], "inventory": "visemes:nope",
           "wait_s": 20}
    with TestClient(create_app(s, inprocess_workers=1)) as c:
        r = c.post("/v1/synthesize", json=bad)
        assert r.status_code == 422, r.text
        body = r.json()["error"]
        assert body["type"] == "JobFailed" and "visemes:nope" in body["message"]
        job = c.get(f"/v1/jobs/{body['job']}").json()
        assert job["status"] == "failed" and job["error_type"] == "InvalidInput"
    with TestClient(create_app(make_settings(tmp_path / "inline", builtin_dir),
                               inprocess_workers=0)) as c:
        r = c.post("/v1/synthesize", json=bad)                            # solved inline
        assert r.status_code == 422 and r.json()["error"]["type"] == "InvalidInput", r.text


def _open_files() -> int:
    import os

    return len(os.listdir("/proc/self/fd"))


def test_short_lived_threads_leave_no_open_files(tmp_path) -> None:
    """Issue 26 item 1: the API's worker threads come and go; bursts of 60 threads reading a
    job at once must not leave a connection (and its files) behind per thread (a connection
    per thread: 61 -> 181 open files after 8 bursts of GET /v1/jobs/{id})."""
    import os
    import threading

    import pytest

    if not os.path.isdir("/proc/self/fd"):
        pytest.skip("counts open files in /proc")
    store = SqliteJobStore(tmp_path / "jobs.db")
    job = store.create("synthesize", {})
    before = _open_files()
    for _ in range(4):
        gate = threading.Barrier(60)

        def read() -> None:
            gate.wait()
            assert store.get(job.id).id == job.id

        threads = [threading.Thread(target=read) for _ in range(60)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    assert _open_files() - before <= 2 * 8, "more open files than the pool keeps"
    store.close()


def test_a_build_killed_after_registering_ends_succeeded_once(tmp_path, builtin_dir,
                                                             corpus_dir) -> None:
    """Issue 26 item 2: the worker of a build on its last attempt dies right after its version
    is registered (the version's metadata names the job) and before the job's result is
    written: the reaper finishes the job with that version (it ended ``failed``, result 409,
    although ``spk@v1`` was listed), no second version appears, and the temporary file the
    kill left in the model directory is removed by maintenance."""
    from tests.api.conftest import tar_gz
    from worker import reaper

    s = make_settings(tmp_path, builtin_dir)
    with TestClient(create_app(s, inprocess_workers=0)) as c:
        job_id = c.post("/v1/models", data={"name": "spk"},
                        files={"file": ("c.tgz", tar_gz(corpus_dir))}).json()["id"]
        ctx = c.app.state.runtime.ctx
        assert ctx.jobs.claim(job_id, "dead-worker") is not None
        ctx.registry.register("spk", builtin_dir / "grid-s1.h5", job=job_id)  # then SIGKILL
        left = ctx.registry.root / "spk" / ".tmp-killed.h5"
        left.write_bytes(b"half a model")
        ctx.jobs._all("UPDATE jobs SET attempts=?, heartbeat_at=heartbeat_at-1000 WHERE id=?",
                      (ctx.config.max_attempts, job_id))
        assert reaper.reap(ctx) == [(job_id, "settled")]
        job = c.get(f"/v1/jobs/{job_id}").json()
        assert job["status"] == "succeeded", job
        assert c.get(f"/v1/jobs/{job_id}/result").json()["model"] == "spk@v1"
        assert [v["version"] for v in c.get("/v1/models/spk").json()["versions"]] == ["v1"]
        assert reaper.maintain(ctx)["temp_files"] == 1 and not left.exists()


def _stores(tmp_path, **kw):
    """The SQLite store and, when the local Redis answers, the Redis one (``kw``: their shared
    constructor arguments). Not the e2e tests' database: they run beside this group and flush
    theirs between tests (``tests/e2e/conftest.redis_db``), which emptied this test's keys."""
    import os

    import pytest

    from tests.e2e.conftest import REDIS_URL
    from worker.jobs import RedisJobStore

    url = os.environ.get("ANIMEME_API_REDIS_URL", REDIS_URL.rsplit("/", 1)[0] + "/8")
    yield SqliteJobStore(tmp_path / "jobs.db", **kw)
    redis = pytest.importorskip("redis")
    try:
        redis.Redis.from_url(url).ping()
    except redis.ConnectionError:
        return
    yield RedisJobStore(url, prefix=f"t26-{time.time_ns()}", **kw)


def test_a_worker_back_from_a_store_outage_keeps_its_job(tmp_path) -> None:
    """Issue 26 item 3: A's heartbeats could not reach the store for longer than stale_s and
    a reaper re-queued its job; nobody took it since, so A's next heartbeat takes it back and
    its result is stored (it discarded its own healthy build: "taken over ... not
    registering"). Once B has claimed a re-queued job, A's heartbeat and result are refused."""
    for store in _stores(tmp_path):
        mine, taken = store.create("build", {}), store.create("build", {})
        for job in (mine, taken):
            assert store.claim(job.id, "A") is not None
        time.sleep(0.05)
        assert sorted(store.reap(0.01, 2)) == sorted([(mine.id, "requeued"), (taken.id, "requeued")])
        assert store.claim(taken.id, "B") is not None
        assert store.heartbeat(mine.id, "A", 0.5, "building")
        assert store.get(mine.id).status == "running" and store.claim(mine.id, "B") is None
        assert store.finish(mine.id, "A", "application/json", b"{}")
        assert store.get(mine.id).status == "succeeded", type(store).__name__
        assert not store.heartbeat(taken.id, "A") and not store.finish(taken.id, "A", "x", b"")
        assert store.get(taken.id).worker == "B"
        if hasattr(store, "r"):  # remove this test's keys
            store.r.delete(*store.r.keys(store.prefix + ":*"))


def test_job_waits_follow_the_job_not_the_clock(monkeypatch) -> None:
    """Issue 26 item 11: the suite's job waits end on a condition. A job that keeps moving is
    waited for past any fixed bound (here 4x the stall limit; a tuned upload build outlived
    ``wait_job(..., timeout=30)`` on a loaded box), one that stops moving fails, naming it."""
    import pytest

    import tests.e2e.conftest as e2e

    monkeypatch.setattr(e2e, "STALL_S", 0.25)
    t0 = time.monotonic()

    def moving() -> dict:
        t = time.monotonic() - t0
        if t > 1.0:
            return {"id": "j", "status": "succeeded"}
        return {"id": "j", "status": "running", "stage": "tuning", "progress": round(t, 1)}

    assert e2e.wait_job_done(moving)["status"] == "succeeded"
    with pytest.raises(AssertionError, match="job j stalled"):
        e2e.wait_job_done(lambda: {"id": "j", "status": "running", "progress": 0.5})


def test_a_new_result_makes_room_under_the_cap_as_it_is_written(tmp_path) -> None:
    """Issue 26 item 6: the cap overshot between maintenance passes (a 192 MB file for a
    150 MB cap; Redis +63 MB for 20 MB). With the cap given to the store, each result drops
    read ones (oldest first) as it is written; unread ones are never dropped for it."""
    import os

    one = len(compress(os.urandom(5000)))
    for store in _stores(tmp_path, max_results_bytes=4 * one):
        ids = []
        for i in range(12):
            job = store.create("synthesize", {})
            store.claim(job.id, "w")
            store.finish(job.id, "w", "application/octet-stream", os.urandom(5000))
            ids.append(job.id)
            if i < 10:   # the last two stay unread
                store.result(job.id)
            assert store.result_bytes() <= 4 * one, (type(store).__name__, i)
        assert store.unread_bytes() == 2 * one
        assert [len(store.result(j)[1]) for j in ids[-2:]] == [5000, 5000]
        if hasattr(store, "r"):
            store.r.delete(*store.r.keys(store.prefix + ":*"))


def test_unread_results_are_kept_and_new_work_waits_for_room(tmp_path, builtin_dir) -> None:
    """Issue 26 item 6: the cap evicted results nobody had read (10 of 70 first reads 410 on
    SQLite, 47 of 50 on Redis). Unread results are kept; once they fill the cap a new job is
    refused (503, Retry-After, ResultsFull) until some are read."""
    s = make_settings(tmp_path, builtin_dir, max_results_bytes=20_000)
    with TestClient(create_app(s, inprocess_workers=1)) as c:
        ids = []
        while True:
            r = c.post("/v1/synthesize", json={"phonemes": phonemes(), "wait_s": 0})
            if r.status_code != 202:
                break
            ids.append(r.json()["id"])
            assert wait_job(c, ids[-1])["status"] == "succeeded"
            assert len(ids) < 50, "never refused"
        assert r.status_code == 503 and r.json()["error"]["type"] == "ResultsFull", r.text
        assert int(r.headers["retry-after"]) > 0
        c.app.state.runtime.jobs.maintain(ttl_s=1e6, result_ttl_s=1e6, max_results_bytes=0)
        assert [c.get(f"/v1/jobs/{j}/result").status_code for j in ids] == [200] * len(ids)
        r = c.post("/v1/synthesize", json={"phonemes": phonemes(), "wait_s": 0})
        assert r.status_code == 202, r.text
