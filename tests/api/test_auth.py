"""API keys and scopes: synthesize for synthesis and reads, admin for upload and delete."""

from __future__ import annotations

import pytest
from fastapi.testclient import TestClient

from service.app import create_app
from service.settings import Settings
from tests.api.conftest import make_settings, phonemes

KEYS = "synth-key:synthesize,admin-key:admin"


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
    # admin includes synthesize
    assert secured.post("/v1/synthesize", json=body,
                        headers={"X-API-Key": "admin-key"}).status_code == 200


def test_admin_scope_needed_for_upload_and_delete(secured: TestClient) -> None:
    h = {"X-API-Key": "synth-key"}
    r = secured.post("/v1/models", headers=h, data={"name": "x"},
                     files={"file": ("c.zip", b"PK\x05\x06" + b"\0" * 18)})
    assert r.status_code == 403 and "`admin` scope" in r.json()["error"]["message"]
    r = secured.delete("/v1/models/grid-s1/v1", headers=h)
    assert r.status_code == 403
    r = secured.delete("/v1/models/grid-s1/builtin", headers={"X-API-Key": "admin-key"})
    assert r.status_code == 409  # admitted, then refused: built in


def test_health_and_metrics_need_no_key(secured: TestClient) -> None:
    assert secured.get("/healthz").status_code == 200
    assert secured.get("/readyz").status_code == 200
    assert secured.get("/metrics").status_code == 200
