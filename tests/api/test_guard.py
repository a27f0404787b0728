"""Host allow-list and Origin check (issue 14 item 6): web pages cannot drive the service.

These use the default hosts (no ``allowed_hosts``): a loopback base URL, as a browser or
curl on the same machine sends it.
"""

from __future__ import annotations

import pytest
from fastapi.testclient import TestClient

from service.app import create_app
from service.settings import Settings
from tests.api.conftest import make_settings, phonemes, tar_gz

LOCAL = "http://localhost:8000"


def _client(tmp_path, builtin_dir, **kw) -> TestClient:
    s = make_settings(tmp_path, builtin_dir, **kw)
    s = s.model_copy(update={"allowed_hosts": kw.get("allowed_hosts", [])})
    return TestClient(create_app(s, inprocess_workers=1), base_url=LOCAL)


def _upload(c: TestClient, corpus_dir, **headers):
    return c.post("/v1/models", data={"name": "evil", "make_default": "true"}, headers=headers,
                  files={"file": ("c.tgz", tar_gz(corpus_dir), "application/gzip")})


def test_open_mode_refuses_a_foreign_page(tmp_path, builtin_dir, corpus_dir) -> None:
    with _client(tmp_path, builtin_dir) as c:
        # a plain multipart form POST from another site (a browser sends it without preflight)
        r = _upload(c, corpus_dir, Origin="http://attacker.example")
        assert r.status_code == 403, r.text
        assert r.json()["error"]["type"] == "OriginNotAllowed"
        assert "allowed_origins" in r.json()["error"]["message"]
        r = _upload(c, corpus_dir, Origin="null")          # sandboxed frame, file:// page
        assert r.status_code == 403
        r = _upload(c, corpus_dir, **{"Sec-Fetch-Site": "cross-site"})
        assert r.status_code == 403
        # DNS rebinding: the attacker's name resolves to 127.0.0.1, so Host carries it
        r = c.delete("/v1/models/grid-s1/builtin", headers={"Host": "attacker.example"})
        assert r.status_code == 400 and "allowed_hosts" in r.json()["error"]["message"]
        assert c.get("/v1/models", headers={"Host": "attacker.example:8000"}).status_code == 400
        # nothing was staged or queued, `default` did not move
        uploads = tmp_path / "var" / "models" / ".uploads"
        assert not uploads.exists() or not any(uploads.iterdir())
        assert c.get("/v1/models").json()["default"] == "grid-s1-arkit@builtin"


def test_curl_backends_and_the_demo_page_still_work(tmp_path, builtin_dir) -> None:
    body = {"phonemes": phonemes()}
    with _client(tmp_path, builtin_dir) as c:
        assert c.post("/v1/synthesize", json=body).status_code == 200          # curl: no Origin
        assert c.post("/v1/synthesize", json=body,                            # the demo page
                      headers={"Origin": LOCAL, "Sec-Fetch-Site": "same-origin"}).status_code == 200
        for host in ("127.0.0.1:8000", "[::1]:8000", "LOCALHOST"):
            assert c.get("/healthz", headers={"Host": host}).status_code == 200, host
        assert c.get("/").status_code in (200, 404)  # the page itself is a GET: never refused
        # another port of the same host is another origin
        r = c.post("/v1/synthesize", json=body, headers={"Origin": "http://localhost:9999"})
        assert r.status_code == 403


def test_the_origin_check_compares_the_scheme(tmp_path, builtin_dir) -> None:
    """Issue 26 item 8: an Origin of the same host and port but another scheme (an https
    page posting to the plain-http service, or the reverse) is another origin."""
    body = {"phonemes": phonemes()}
    with _client(tmp_path, builtin_dir) as c:
        other = LOCAL.replace("http://", "https://", 1)
        r = c.post("/v1/synthesize", json=body, headers={"Origin": other})
        assert r.status_code == 403 and r.json()["error"]["type"] == "OriginNotAllowed", r.text[:200]
        assert c.post("/v1/synthesize", json=body, headers={"Origin": LOCAL}).status_code == 200


def test_allowed_origins_and_hosts_settings(tmp_path, builtin_dir) -> None:
    body = {"phonemes": phonemes()}
    with _client(tmp_path, builtin_dir, allowed_hosts=["api.example", "localhost"],
                 allowed_origins=["https://app.example"]) as c:
        r = c.post("/v1/synthesize", json=body, headers={"Origin": "https://app.example"})
        assert r.status_code == 200
        assert c.get("/healthz", headers={"Host": "api.example"}).status_code == 200
        assert c.get("/healthz", headers={"Host": "127.0.0.1"}).status_code == 400


def test_keys_mode_answers_any_host_but_checks_origin(tmp_path, builtin_dir) -> None:
    h = {"X-API-Key": "k"}
    with _client(tmp_path, builtin_dir, api_keys="k:synthesize+admin") as c:
        r = c.post("/v1/synthesize", json={"phonemes": phonemes()},
                   headers=h | {"Host": "api.internal:8000"})
        assert r.status_code == 200
        r = c.delete("/v1/models/grid-s1/builtin", headers=h | {"Origin": "http://attacker.example"})
        assert r.status_code == 403


def test_settings_parse_from_env(monkeypatch) -> None:
    monkeypatch.setenv("ANIMEME_ALLOWED_HOSTS", "api.example, [::1]")
    monkeypatch.setenv("ANIMEME_ALLOWED_ORIGINS", '["https://a.example"]')
    s = Settings()
    assert s.hosts == {"api.example", "::1"} and s.allowed_origins == ["https://a.example"]
    assert Settings(allowed_hosts=[]).hosts == {"localhost", "127.0.0.1", "::1"}
    assert Settings(allowed_hosts=[], api_keys="k:admin").hosts == {"*"}


@pytest.mark.parametrize("host", ["attacker.example", "localhost.attacker.example", ""])
def test_foreign_hosts(tmp_path, builtin_dir, host) -> None:
    with _client(tmp_path, builtin_dir) as c:
        assert c.get("/healthz", headers={"Host": host}).status_code == 400
