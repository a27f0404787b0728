"""Real processes: ``animeme serve`` + ``animeme worker`` on Redis, and the embedded backend."""

from __future__ import annotations

import json
import os
import signal

import pytest

from tests.api.conftest import phonemes, tar_gz
from tests.e2e.conftest import REDIS_URL, Stack, wait_status, wait_until

pytestmark = pytest.mark.e2e


def _corpus_archive(tmp_path, n: int, seed: int) -> bytes:
    from model_store.corpus import write_corpus
    from model_store.synthetic import synthetic_corpus

    d = tmp_path / f"corpus-{n}-{seed}"
    write_corpus(d, synthetic_corpus(n, seed=seed))
    return tar_gz(d)


def test_synthesis_on_redis_workers(redis_stack: Stack, redis_db) -> None:
    with redis_stack.client() as c:
        inline = c.post("/v1/synthesize", json={"phonemes": phonemes()})
        assert inline.status_code == 200 and inline.json()["model"] == "grid-s1-arkit@builtin"
        r = c.post("/v1/synthesize", json={"phonemes": phonemes(), "wait_s": 0})
        assert r.status_code == 202
        job_id = r.json()["id"]
        job = wait_status(c, job_id, ("succeeded", "failed"))
        assert job["status"] == "succeeded", job
        assert c.get(f"/v1/jobs/{job_id}/result").json() == inline.json()
        # the job lives in Redis, under the animeme prefix, claimed by a worker process
        rec = redis_db.hgetall(f"animeme:job:{job_id}")
        assert rec[b"status"] == b"succeeded"
        pids = {str(p.pid) for p in redis_stack.workers}
        assert rec[b"worker"].decode().split(":")[1] in pids
        # a waiting request is answered by a worker too (queue path, wait_s > 0)
        r = c.post("/v1/synthesize", json={"phonemes": phonemes(12.0)})  # > inline limit
        assert r.status_code == 200 and "x-animeme-job" in r.headers
        assert len(r.json()["frames"]) == 720


def test_model_upload_is_built_by_a_worker(redis_stack: Stack, tmp_path) -> None:
    with redis_stack.client() as c:
        r = c.post("/v1/models", data={"name": "spk", "make_default": "true"},
                   files={"file": ("c.tar.gz", _corpus_archive(tmp_path, 30, 5))})
        assert r.status_code == 202, r.text
        job = wait_status(c, r.json()["id"], ("succeeded", "failed"))
        assert job["status"] == "succeeded", job
        assert job["summary"]["model"] == "spk@v1"
        assert c.get("/v1/models").json()["default"] == "spk@v1"
        out = c.post("/v1/synthesize", json={"phonemes": phonemes()}).json()
        assert out["model"] == "spk@v1"


def test_worker_killed_mid_build_is_retried_by_another(redis_stack: Stack, redis_db,
                                                        tmp_path) -> None:
    archive = _corpus_archive(tmp_path, 80, 6)  # a (tuned) build of a few seconds
    with redis_stack.client() as c:
        r = c.post("/v1/models", data={"name": "big"}, files={"file": ("c.tar.gz", archive)})
        assert r.status_code == 202, r.text
        job_id = r.json()["id"]
        wait_status(c, job_id, ("running", "succeeded", "failed"), interval=0.01)
        holder = redis_db.hget(f"animeme:job:{job_id}", "worker").decode()
        pid = int(holder.split(":")[1])
        assert pid in {p.pid for p in redis_stack.workers}
        assert c.get(f"/v1/jobs/{job_id}").json()["status"] == "running", \
            "the build ended before the worker could be killed: make the corpus bigger"
        os.kill(pid, signal.SIGKILL)
        # no heartbeat for job_stale_s (2 s): re-queued and built by the surviving worker
        job = wait_status(c, job_id, ("succeeded", "failed"))
        assert job["status"] == "succeeded", job
        assert job["attempts"] == 2
        survivor = redis_db.hget(f"animeme:job:{job_id}", "worker").decode()
        assert int(survivor.split(":")[1]) != pid
        versions = [v["ref"] for v in c.get("/v1/models/big").json()["versions"]]
        assert versions == ["big@v1"]  # built once, registered once


def test_worker_lost_with_no_attempts_left_fails_with_reason(tmp_path, builtin_dir,
                                                            redis_db) -> None:
    stack = Stack(tmp_path / "var", builtin_dir, REDIS_URL, ANIMEME_JOB_MAX_ATTEMPTS="1")
    stack.data_dir.mkdir()
    try:
        stack.start_server("--workers", "0")
        worker = stack.start_worker()
        with stack.client() as c:
            archive = _corpus_archive(tmp_path, 80, 7)
            job_id = c.post("/v1/models", data={"name": "lost"},
                            files={"file": ("c.tar.gz", archive)}).json()["id"]
            wait_status(c, job_id, ("running", "succeeded", "failed"), interval=0.01)
            assert c.get(f"/v1/jobs/{job_id}").json()["status"] == "running"
            worker.kill()
            job = wait_status(c, job_id, ("succeeded", "failed"))
            assert job["status"] == "failed"
            assert "worker lost" in job["error"] and "1 attempt" in job["error"]
            assert c.get("/v1/models/lost").status_code == 404  # nothing registered
            uploads = stack.data_dir / "models" / ".uploads"
            wait_until(lambda: not list(uploads.glob("*")),  # the reaper removes it next
                       "the staged upload removed")
    finally:
        stack.stop()


def test_jobs_survive_an_api_restart_on_redis(redis_stack: Stack) -> None:
    with redis_stack.client() as c:
        job_id = c.post("/v1/synthesize", json={"phonemes": phonemes(), "wait_s": 0}).json()["id"]
        wait_status(c, job_id, ("succeeded",))
        before = c.get(f"/v1/jobs/{job_id}/result").content
    redis_stack.kill_server()  # SIGKILL: no graceful shutdown
    redis_stack.start_server("--workers", "0")
    with redis_stack.client() as c:
        assert c.get(f"/v1/jobs/{job_id}").json()["status"] == "succeeded"
        assert c.get(f"/v1/jobs/{job_id}/result").content == before


def test_embedded_serve_runs_its_own_workers(tmp_path, builtin_dir) -> None:
    """The new user's path: `animeme serve` with no Redis, then curl a synthesis."""
    stack = Stack(tmp_path / "var", builtin_dir, None)
    stack.data_dir.mkdir()
    try:
        stack.start_server()  # default: one embedded worker process
        assert "running OPEN" in stack.log("serve")
        with stack.client() as c:
            (stack.data_dir / "phonemes.json").write_text(json.dumps({"phonemes": phonemes()}))
            r = c.post("/v1/synthesize", content=(stack.data_dir / "phonemes.json").read_bytes(),
                       headers={"content-type": "application/json"})
            assert r.status_code == 200 and r.json()["model"] == "grid-s1-arkit@builtin"
            r = c.post("/v1/synthesize", json={"phonemes": phonemes(), "wait_s": 0})
            job = wait_status(c, r.json()["id"], ("succeeded", "failed"))
            assert job["status"] == "succeeded"
            r = c.post("/v1/models", data={"name": "emb"},
                       files={"file": ("c.tar.gz", _corpus_archive(tmp_path, 20, 8))})
            assert wait_status(c, r.json()["id"], ("succeeded", "failed"))["status"] == "succeeded"
        server_pid = stack.server.pid
        stack.kill_server()
        # its worker children go with it (no orphan consuming the queue)
        wait_until(lambda: not [p for p in os.listdir("/proc")
                                if p.isdigit() and _ppid(int(p)) == server_pid],
                   "the server's worker children gone")
        stack.start_server()  # restarted: jobs and models are still there
        with stack.client() as c:
            assert c.get(f"/v1/jobs/{job['id']}").json()["status"] == "succeeded"
            assert [v["ref"] for v in c.get("/v1/models/emb").json()["versions"]] == ["emb@v1"]
    finally:
        stack.stop()


def _ppid(pid: int) -> int | None:
    try:
        with open(f"/proc/{pid}/stat") as f:
            return int(f.read().rsplit(")", 1)[1].split()[1])
    except (OSError, ValueError, IndexError):
        return None


def _sample(text: str, name: str, **labels: str) -> float:
    for line in text.splitlines():
        if line.startswith(name + "{") and all(f'{k}="{v}"' in line for k, v in labels.items()):
            return float(line.rsplit(" ", 1)[1])
    return 0.0


def test_metrics_add_up_api_processes_and_workers(tmp_path, builtin_dir) -> None:
    stack = Stack(tmp_path / "var", builtin_dir, None)
    stack.data_dir.mkdir()
    try:
        stack.start_server("--api-workers", "2", "--workers", "1")
        with stack.client() as c:
            for _ in range(30):  # a new connection each: either uvicorn process may answer
                with stack.client() as one:
                    assert one.post("/v1/synthesize", json={"phonemes": phonemes()}).status_code == 200
            job = c.post("/v1/synthesize", json={"phonemes": phonemes(), "wait_s": 0}).json()
            wait_status(c, job["id"], ("succeeded",))
            text = c.get("/metrics").text
        ok = _sample(text, "animeme_http_requests_total", route="/v1/synthesize", status="200")
        assert ok == 30, text[:2000]
        assert _sample(text, "animeme_job_duration_seconds_count", kind="synthesize",
                       where="inline", outcome="succeeded") == 30
        # the embedded worker process's job shows up too
        assert _sample(text, "animeme_job_duration_seconds_count", kind="synthesize",
                       where="queue", outcome="succeeded") == 1
        assert "animeme_queue_depth 0.0" in text
    finally:
        stack.stop()


def test_open_server_refuses_a_public_address(tmp_path, builtin_dir) -> None:
    import subprocess
    import sys

    stack = Stack(tmp_path, builtin_dir, None)
    run = subprocess.run([sys.executable, "-m", "animeme_cli.main", "serve", "--host", "0.0.0.0",
                          "--port", str(stack.port)], env=stack.env, cwd=tmp_path,
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 2
    assert "no API keys are configured" in run.stderr and "localhost only" in run.stderr


def test_keys_are_enforced_by_a_real_server(tmp_path, builtin_dir) -> None:
    stack = Stack(tmp_path / "var", builtin_dir, None, ANIMEME_API_KEYS="s3cret:synthesize")
    stack.data_dir.mkdir()
    try:
        stack.start_server("--workers", "0")
        assert "running OPEN" not in stack.log("serve")
        with stack.client() as c:
            body = {"phonemes": phonemes()}
            assert c.post("/v1/synthesize", json=body).status_code == 401
            assert c.post("/v1/synthesize", json=body,
                          headers={"Authorization": "Bearer s3cret"}).status_code == 200
            assert c.delete("/v1/models/grid-s1/builtin",
                            headers={"X-API-Key": "s3cret"}).status_code == 403
    finally:
        stack.stop()
