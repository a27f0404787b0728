"""Backpressure (issue 14, minor): past `max_queue_depth` waiting jobs, 429/503 + Retry-After."""

from __future__ import annotations

from fastapi.testclient import TestClient

from service.app import create_app
from tests.api.conftest import make_settings, phonemes, tar_gz


def test_a_deep_queue_refuses_new_jobs_but_not_inline(tmp_path, builtin_dir, corpus_dir) -> None:
    s = make_settings(tmp_path, builtin_dir, max_queue_depth=3)
    with TestClient(create_app(s, inprocess_workers=0)) as c:  # nobody consumes the queue
        queued = {"phonemes": phonemes(), "wait_s": 0}
        for _ in range(3):
            assert c.post("/v1/synthesize", json=queued).status_code == 202
        r = c.post("/v1/synthesize", json=queued)
        assert r.status_code == 429, r.text
        assert r.headers["retry-after"] == "2"
        err = r.json()["error"]
        assert err["limit"] == "max_queue_depth" and "3 waiting jobs" in err["message"]
        # a short request is solved in the API process: no queue, no refusal
        assert c.post("/v1/synthesize", json={"phonemes": phonemes()}).status_code == 200
        r = c.post("/v1/models", data={"name": "spk"},
                   files={"file": ("c.tgz", tar_gz(corpus_dir), "application/gzip")})
        assert r.status_code == 503 and int(r.headers["retry-after"]) > 0, r.text
        assert r.json()["error"]["limit"] == "max_queue_depth"
        uploads = s.models_path / ".uploads"
        assert not uploads.exists() or not any(uploads.iterdir())  # nothing staged
        assert c.get("/readyz").status_code == 200  # a full queue is busy, not broken


def test_zero_means_no_limit(tmp_path, builtin_dir) -> None:
    s = make_settings(tmp_path, builtin_dir, max_queue_depth=0)
    with TestClient(create_app(s, inprocess_workers=0)) as c:
        for _ in range(5):
            assert c.post("/v1/synthesize", json={"phonemes": phonemes(), "wait_s": 0}).status_code == 202
