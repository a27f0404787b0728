"""Holding up in production (issue 14): bounded results and stores, retention that frees
disk, no stranded queued job, builds registered exactly once. Real SQLite files, the real
app, the real build; the faults are made by hand (a message taken and never claimed, a
worker that registered and died before writing the job's state)."""

from __future__ import annotations

import gzip
import os
import shutil
import time

import pytest
from fastapi.testclient import TestClient

from service.app import create_app
from tests.api.conftest import make_settings, phonemes, tar_gz, wait_job
from worker import tasks
from worker.jobs import ResultExpired, SqliteJobStore


def _long_phonemes(n: int, each: float) -> list[dict]:
    cycle = ["B", "AA1", "M", "IY1", "S", "OW1"]
    return [{"phoneme": cycle[i % len(cycle)], "start": round(i * each, 6),
             "end": round((i + 1) * each, 6)} for i in range(n)]


# ---- 1. output size and stored results ---------------------------------------------------
def test_a_result_over_max_output_values_is_refused_before_any_work(tmp_path, builtin_dir):
    """800 phones of 0.15 s at 240 fps on the landmark model: a 38 kB request that would
    make a result of hundreds of MB. Refused at once (422 naming the limit), no job made."""
    s = make_settings(tmp_path, builtin_dir)
    with TestClient(create_app(s, inprocess_workers=1)) as c:
        req = {"phonemes": _long_phonemes(800, 0.15), "fps": 240, "model": "grid-s1"}
        r = c.post("/v1/synthesize", json=req)
        assert r.status_code == 422, r.text
        err = r.json()["error"]
        assert err["limit"] == "max_output_values"
        assert "28800 frames" in err["message"], err["message"]
        assert c.app.state.runtime.jobs.counts() == {"queued": 0, "running": 0,
                                                     "succeeded": 0, "failed": 0}
        # the same request at a size the limit allows is served
        small = req | {"phonemes": _long_phonemes(20, 0.15), "fps": 30}
        assert c.post("/v1/synthesize", json=small).status_code == 200


def test_results_are_stored_compressed_and_served_as_stored(tmp_path, builtin_dir):
    s = make_settings(tmp_path, builtin_dir, inline_max_duration_s=0.0)
    with TestClient(create_app(s, inprocess_workers=1)) as c:
        req = {"phonemes": phonemes(6.0), "model": "grid-s1-arkit", "wait_s": 20}
        r = c.post("/v1/synthesize", json=req)
        assert r.status_code == 200, r.text
        job_id = r.headers["X-Animeme-Job"]
        raw = r.content
        store = c.app.state.runtime.jobs
        media, stored, encoding = store.result_raw(job_id)
        assert encoding == "gzip" and gzip.decompress(stored) == raw
        assert len(stored) < len(raw) / 2, (len(stored), len(raw))
        assert store.result_bytes() == len(stored)
        plain = c.get(f"/v1/jobs/{job_id}/result", headers={"Accept-Encoding": "identity"})
        assert plain.content == raw and "content-encoding" not in plain.headers
        zipped = c.get(f"/v1/jobs/{job_id}/result", headers={"Accept-Encoding": "gzip"})
        assert zipped.headers["content-encoding"] == "gzip" and zipped.content == raw


def _finished_store(path, n: int, size: int, age_s: float = 0.0) -> tuple[SqliteJobStore, list]:
    store = SqliteJobStore(path)
    ids = []
    for _ in range(n):
        job = store.create("synthesize", {})
        store.claim(job.id, "w")
        store.finish(job.id, "w", "application/octet-stream", os.urandom(size))
        ids.append(job.id)
    if age_s:
        store._all("UPDATE jobs SET finished_at = finished_at - ?", (age_s,))
    return store, ids


def _file_bytes(path) -> int:
    return sum(os.path.getsize(p) for p in (path, f"{path}-wal") if os.path.exists(p))


def test_purged_jobs_give_their_disk_back(tmp_path):
    """Thousands of finished jobs past their TTL: purging them shrinks the file."""
    path = tmp_path / "jobs.db"
    store, _ = _finished_store(path, 2000, 8000, age_s=100)
    store._all("PRAGMA wal_checkpoint(TRUNCATE)")
    before = _file_bytes(path)
    assert before > 16e6
    done = store.maintain(ttl_s=50, result_ttl_s=50, max_results_bytes=1 << 40)
    assert done["jobs"] == 2000
    after = _file_bytes(path)
    assert after < before / 10, (before, after)


def test_results_are_dropped_by_age_and_cap_oldest_first(tmp_path, builtin_dir):
    path = tmp_path / "jobs.db"
    store, ids = _finished_store(path, 40, 10_000)
    t0 = time.time()
    for i, job_id in enumerate(ids):  # finished one second apart, ids[0] the oldest
        store._all("UPDATE jobs SET finished_at = ? WHERE id = ?", (t0 - 1000 + i, job_id))
    for job_id in ids:  # the cap drops read results only (issue 26 item 6)
        store.result(job_id)
    cap = 200_000  # room for about 20 of the 40
    done = store.maintain(ttl_s=1e6, result_ttl_s=1e6, max_results_bytes=cap)
    assert store.result_bytes() <= cap
    kept = [j for j in ids if store._one(
        "SELECT 1 FROM results WHERE id = ?", (j,))]
    assert kept == ids[-len(kept):] and 15 <= len(kept) <= 20 and done["results"] == 40 - len(kept)
    with pytest.raises(ResultExpired):
        store.result(ids[0])
    assert store.get(ids[0]).status == "succeeded"  # the record stays until job_ttl_s
    # by age: i >= 37 kept (the cutoff from t0: the steps above may take seconds when loaded)
    store.maintain(ttl_s=1e6, result_ttl_s=time.time() - (t0 - 1000 + 36.5), max_results_bytes=cap)
    left = [j for j in ids if store._one("SELECT 1 FROM results WHERE id = ?", (j,))]
    assert left == ids[-3:]


def test_finished_records_are_kept_within_the_count_cap_oldest_first(tmp_path):
    """max_records bounds the job table by count (besides job_ttl_s): the oldest finished
    records go first, with their results; a running job and a record whose result nobody
    has read stay (the result cap bounds those)."""
    store, ids = _finished_store(tmp_path / "jobs.db", 30, 100)
    for i, job_id in enumerate(ids):  # finished one second apart, ids[0] the oldest
        store._all("UPDATE jobs SET finished_at = ? WHERE id = ?", (time.time() - 100 + i, job_id))
        if i != 2:
            store.result(job_id)
    running = store.create("synthesize", {})
    store.claim(running.id, "w")
    failed = store.create("synthesize", {})
    store.fail(failed.id, "bad input")  # finished now: the newest record
    done = store.maintain(ttl_s=1e6, result_ttl_s=1e6, max_results_bytes=1 << 40,
                          max_records=10, batch=7)
    left = {r[0] for r in store._all("SELECT id FROM jobs")}
    assert left == {ids[2], *ids[-8:], failed.id, running.id} and done["jobs"] == 21
    assert {r[0] for r in store._all("SELECT id FROM results")} == {ids[2], *ids[-8:]}
    assert store.maintain(ttl_s=1e6, result_ttl_s=1e6, max_results_bytes=1 << 40,
                          max_records=10)["jobs"] == 0


def test_an_expired_result_is_410_naming_the_retention(tmp_path, builtin_dir):
    s = make_settings(tmp_path, builtin_dir)
    with TestClient(create_app(s, inprocess_workers=1)) as c:
        job_id = c.post("/v1/synthesize", json={"phonemes": phonemes(), "wait_s": 0}).json()["id"]
        assert wait_job(c, job_id)["status"] == "succeeded"
        c.app.state.runtime.jobs.maintain(ttl_s=1e6, result_ttl_s=0, max_results_bytes=0)
        r = c.get(f"/v1/jobs/{job_id}/result")
        assert r.status_code == 410, r.text
        assert "result_ttl_s" in r.json()["error"]["message"]


# ---- 3. a lost message does not strand a job ---------------------------------------------
def test_a_job_whose_message_was_taken_and_never_claimed_is_sent_again(tmp_path, builtin_dir):
    s = make_settings(tmp_path, builtin_dir, job_stale_s=0.6)
    with TestClient(create_app(s, inprocess_workers=0)) as c:
        job_id = c.post("/v1/synthesize", json={"phonemes": phonemes(), "wait_s": 0}).json()["id"]
        assert c.app.state.runtime.ctx.huey.dequeue() is not None  # taken by a worker that dies
    with TestClient(create_app(s, inprocess_workers=1)) as c:
        done = wait_job(c, job_id)
        assert done["status"] == "succeeded", done
        assert done["attempts"] == 1


def test_a_queued_job_with_its_message_waiting_is_not_sent_twice(tmp_path, builtin_dir):
    s = make_settings(tmp_path, builtin_dir, job_stale_s=0.01)
    c = TestClient(create_app(s, inprocess_workers=0))  # no lifespan: no reaper thread racing us
    job_id = c.post("/v1/synthesize", json={"phonemes": phonemes(), "wait_s": 0}).json()["id"]
    ctx = c.app.state.runtime.ctx
    time.sleep(0.05)
    assert tasks.resend_stranded(ctx) == []
    assert ctx.huey.pending_count() == 1
    ctx.huey.dequeue()
    assert tasks.resend_stranded(ctx) == [(job_id, "resent")]
    assert ctx.pending_ids() == {job_id}


# ---- 4. a build is registered exactly once -----------------------------------------------
@pytest.mark.parametrize("staging_left", [False, True], ids=["after-cleanup", "before-cleanup"])
def test_a_build_retried_after_its_worker_registered_and_died_registers_once(
        tmp_path, builtin_dir, corpus_dir, staging_left):
    """Worker A registers ``spk@v1`` and dies before writing the job's state (SIGKILL right
    after ``v1.h5`` appears, or a store outage). The retry must end ``succeeded`` with
    that same version: no ``spk@v2``, no ``failed: upload is gone``, no staging left."""
    s = make_settings(tmp_path, builtin_dir, job_stale_s=0.5, job_max_attempts=2)
    with TestClient(create_app(s, inprocess_workers=0)) as c:
        r = c.post("/v1/models", data={"name": "spk"}, files={"file": ("c.tgz", tar_gz(corpus_dir))})
        job_id = r.json()["id"]
        ctx = c.app.state.runtime.ctx
        ctx.huey.dequeue()
        job = ctx.jobs.claim(job_id, "A")
        staging = ctx.uploads_dir() / job.params["upload"]
        if staging_left:
            shutil.copytree(staging, tmp_path / "kept")
        tasks.build_job(ctx, job_id, job.params, lambda f, st: None)  # ... and A dies here
        if staging_left:
            shutil.copytree(tmp_path / "kept", staging)
        assert [v.ref for v in ctx.registry.versions("spk")] == ["spk@v1"]
    with TestClient(create_app(s, inprocess_workers=1)) as c:
        done = wait_job(c, job_id)
        assert done["status"] == "succeeded", done
        assert done["attempts"] == 2 and done["summary"]["model"] == "spk@v1"
        assert [v["ref"] for v in c.get("/v1/models/spk").json()["versions"]] == ["spk@v1"]
        assert list((s.models_path / ".uploads").iterdir()) == []


def test_registering_twice_for_one_job_returns_the_first_version(tmp_path, builtin_dir):
    from model_store.registry import Registry

    reg = Registry(tmp_path / "models", builtin_dir)
    src = builtin_dir / "grid-s1-arkit.h5"
    first = reg.register("spk", src, meta={}, job="job-1")
    again = reg.register("spk", src, meta={}, job="job-1", make_default=True)
    other = reg.register("spk", src, meta={}, job="job-2")
    assert (first.ref, again.ref, other.ref) == ("spk@v1", "spk@v1", "spk@v2")
    assert reg.default_ref() == "spk@v1"
