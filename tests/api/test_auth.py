"""API keys and scopes: synthesize for synthesis, admin for upload and delete, either for reads."""

from __future__ import annotations

import pytest
from fastapi.testclient import TestClient

from service.app import create_app
from service.settings import Settings
from tests.api.conftest import make_settings, phonemes, wait_job

KEYS = "synth-key:synthesize,admin-key:admin"
OWNERS = "alice:synthesize,bob:synthesize,root:admin"


@pytest.fixture
def secured(tmp_path, builtin_dir):
    with TestClient(create_app(make_settings(tmp_path, builtin_dir, api_keys=KEYS))) as c:
        yield c


def test_keys_parse_from_env_forms(monkeypatch) -> None:
    monkeypatch.setenv("ANIMEME_API_KEYS", "a:synthesize+admin, b")
    assert Settings().api_keys == {"a": ["synthesize", "admin"], "b": ["synthesize"]}
    monkeypatch.setenv("ANIMEME_API_KEYS", '{"c": ["admin"]}')
    assert Settings().api_keys == {"c": ["admin"]}
    monkeypatch.setenv("ANIMEME_API_KEYS", "d:root")
    with pytest.raises(ValueError, match="synthesize"):
        Settings()


def test_missing_and_unknown_keys_are_401(secured: TestClient) -> None:
    body = {"phonemes": phonemes()}
    r = secured.post("/v1/synthesize", json=body)
    assert r.status_code == 401 and "API key" in r.json()["error"]["message"]
    assert r.headers["www-authenticate"] == "Bearer"
    r = secured.post("/v1/synthesize", json=body, headers={"X-API-Key": "wrong"})
    assert r.status_code == 401 and "unknown API key" in r.json()["error"]["message"]
    assert secured.get("/v1/models").status_code == 401
    assert secured.get("/v1/jobs/abc").status_code == 401


def test_bearer_and_header_keys_work(secured: TestClient) -> None:
    body = {"phonemes": phonemes()}
    assert secured.post("/v1/synthesize", json=body,
                        headers={"Authorization": "Bearer synth-key"}).status_code == 200
    assert secured.post("/v1/synthesize", json=body,
                        headers={"X-API-Key": "synth-key"}).status_code == 200


def test_scopes_are_separate_as_documented(secured: TestClient) -> None:
    """docs/service.md: an admin-only key cannot synthesize (nor batch nor stream); it reads
    jobs, models and metrics, as a synthesize key does."""
    admin = {"X-API-Key": "admin-key"}
    r = secured.post("/v1/synthesize", json={"phonemes": phonemes()}, headers=admin)
    assert r.status_code == 403, r.text
    assert "`synthesize` scope" in r.json()["error"]["message"]
    r = secured.post("/v1/synthesize/batch", headers=admin,
                     files={"file": ("l.zip", b"PK\x05\x06" + b"\0" * 18)})
    assert r.status_code == 403, r.text
    with secured.websocket_connect("/v1/stream", headers=admin) as ws:
        msg = ws.receive_json()  # then closed with 1008
    assert msg["type"] == "error" and "`synthesize` scope" in msg["error"]["message"], msg
    for path in ("/v1/models", "/v1/models/grid-s1", "/metrics"):
        for key in ("admin-key", "synth-key"):
            assert secured.get(path, headers={"X-API-Key": key}).status_code == 200, (path, key)
    assert secured.get("/v1/jobs/abc", headers=admin).status_code == 404  # admitted


def test_admin_scope_needed_for_upload_and_delete(secured: TestClient) -> None:
    h = {"X-API-Key": "synth-key"}
    r = secured.post("/v1/models", headers=h, data={"name": "x"},
                     files={"file": ("c.zip", b"PK\x05\x06" + b"\0" * 18)})
    assert r.status_code == 403 and "`admin` scope" in r.json()["error"]["message"]
    r = secured.delete("/v1/models/grid-s1/v1", headers=h)
    assert r.status_code == 403
    r = secured.delete("/v1/models/grid-s1/builtin", headers={"X-API-Key": "admin-key"})
    assert r.status_code == 409  # admitted, then refused: built in


def test_health_needs_no_key_metrics_do(secured: TestClient) -> None:
    assert secured.get("/healthz").status_code == 200
    assert secured.get("/readyz").status_code == 200
    assert secured.get("/metrics").status_code == 401
    assert secured.get("/metrics", headers={"X-API-Key": "wrong"}).status_code == 401
    r = secured.get("/metrics", headers={"X-API-Key": "synth-key"})
    assert r.status_code == 200 and "animeme_http_requests_total" in r.text


def test_anonymous_readyz_shows_no_internal_addresses(tmp_path, builtin_dir) -> None:
    s = make_settings(tmp_path, builtin_dir, api_keys=KEYS, redis_url="redis://10.9.8.7:6399/3")
    with TestClient(create_app(s)) as c:   # an unreachable Redis: the check fails
        r = c.get("/readyz")
        assert r.status_code == 503
        assert r.json()["checks"]["queue"] == "failed"
        assert "10.9.8.7" not in r.text and "6399" not in r.text
        r = c.get("/readyz", headers={"X-API-Key": "admin-key"})   # an operator sees why
        assert r.status_code == 503 and "failed: " in r.json()["checks"]["queue"]


def test_jobs_belong_to_the_key_that_made_them(tmp_path, builtin_dir) -> None:
    s = make_settings(tmp_path, builtin_dir, api_keys=OWNERS)
    with TestClient(create_app(s, inprocess_workers=1)) as c:
        r = c.post("/v1/synthesize", json={"phonemes": phonemes(), "wait_s": 0},
                   headers={"X-API-Key": "alice"})
        assert r.status_code == 202, r.text
        job = r.json()["id"]
        mine = wait_job(c, job, headers={"X-API-Key": "alice"})
        assert mine["status"] == "succeeded"
        for path in (f"/v1/jobs/{job}", f"/v1/jobs/{job}/result"):
            r = c.get(path, headers={"X-API-Key": "bob"})
            assert r.status_code == 404, (path, r.text)          # as an unknown id
            assert r.json()["error"]["type"] == "JobNotFound"
            assert c.get(path, headers={"X-API-Key": "alice"}).status_code == 200
            assert c.get(path, headers={"X-API-Key": "root"}).status_code == 200  # admin: all


def test_build_details_are_for_admins(tmp_path, builtin_dir) -> None:
    s = make_settings(tmp_path, builtin_dir, api_keys=OWNERS)
    with TestClient(create_app(s)) as c:
        c.app.state.runtime.registry.register(
            "spk", builtin_dir / "grid-s1.h5",
            meta={"job": "0123abcd", "source": "acme-voice-actors.tar.gz", "kind": "points"})
        for path in ("/v1/models", "/v1/models/spk"):
            r = c.get(path, headers={"X-API-Key": "alice"})
            assert r.status_code == 200
            assert "0123abcd" not in r.text and "acme-voice-actors" not in r.text, path
            r = c.get(path, headers={"X-API-Key": "root"})
            assert "0123abcd" in r.text and "acme-voice-actors" in r.text, path
