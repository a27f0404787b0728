"""/healthz, /readyz, /metrics and the static demo mount."""

from __future__ import annotations

from fastapi.testclient import TestClient

from service.app import STATIC_DIR, create_app
from tests.api.conftest import make_settings, phonemes


def test_healthz(client: TestClient) -> None:
    assert client.get("/healthz").json() == {"status": "ok"}


def test_readyz_ready(client: TestClient) -> None:
    r = client.get("/readyz")
    assert r.status_code == 200
    body = r.json()
    assert body["status"] == "ready"
    assert body["checks"]["default_model"] == "ok (grid-s1-arkit@builtin)"
    assert body["checks"]["queue"].startswith("ok (sqlite")


def test_readyz_not_ready_without_default_model(tmp_path) -> None:
    empty = tmp_path / "no-models"
    empty.mkdir()
    with TestClient(create_app(make_settings(tmp_path, empty))) as c:
        r = c.get("/readyz")
        assert r.status_code == 503
        assert r.json()["checks"]["default_model"].startswith("failed: ModelNotFound")
        r = c.post("/v1/synthesize", json={"phonemes": phonemes()})
        assert r.status_code == 422 and "no models installed" in r.json()["error"]["message"]


def test_readyz_not_ready_when_the_queue_is_unreachable(tmp_path, builtin_dir) -> None:
    s = make_settings(tmp_path, builtin_dir, redis_url="redis://127.0.0.1:1/0")
    with TestClient(create_app(s)) as c:
        r = c.get("/readyz")
        assert r.status_code == 503 and r.json()["checks"]["queue"].startswith("failed")


def _value(text: str, line_start: str) -> float:
    return next((float(x.rsplit(" ", 1)[1]) for x in text.splitlines()
                 if x.startswith(line_start)), 0.0)


def test_models_are_preloaded_then_cached(client: TestClient) -> None:
    assert client.app.state.runtime.warmed.wait(30)
    before = client.get("/metrics").text
    assert _value(before, 'animeme_model_cache_lookups_total{result="miss"}') == 2  # 2 built-ins
    client.post("/v1/synthesize", json={"phonemes": phonemes()})
    client.post("/v1/synthesize", json={"phonemes": phonemes(), "model": "grid-s1-arkit"})
    after = client.get("/metrics").text
    assert _value(after, 'animeme_model_cache_lookups_total{result="miss"}') == 2
    assert _value(after, 'animeme_model_cache_lookups_total{result="hit"}') == \
        _value(before, 'animeme_model_cache_lookups_total{result="hit"}') + 2


def test_metrics(client: TestClient) -> None:
    assert client.app.state.runtime.warmed.wait(30)
    client.post("/v1/synthesize", json={"phonemes": phonemes()})
    client.post("/v1/synthesize", json={"phonemes": phonemes()})
    client.post("/v1/synthesize", json={"phonemes": []})
    client.get("/v1/jobs/nope")
    text = client.get("/metrics").text
    assert 'animeme_http_requests_total{method="POST",route="/v1/synthesize",status="200"} 2.0' in text
    assert 'animeme_http_requests_total{method="POST",route="/v1/synthesize",status="422"} 1.0' in text
    assert 'route="/v1/jobs/{job_id}",status="404"' in text
    assert 'animeme_http_request_duration_seconds_bucket{le="0.01",method="POST",route="/v1/synthesize"}' in text
    assert 'animeme_job_duration_seconds_count{kind="synthesize",outcome="succeeded",where="inline"} 2.0' in text
    assert 'animeme_model_cache_lookups_total{result="miss"} 2.0' in text
    assert _value(text, 'animeme_model_cache_lookups_total{result="hit"}') >= 2
    assert "animeme_queue_depth 0.0" in text
    assert 'animeme_jobs{status="succeeded"}' in text


def test_static_demo_is_mounted_when_present(client: TestClient) -> None:
    r = client.get("/")
    if (STATIC_DIR / "index.html").is_file():
        assert r.status_code == 200 and "html" in r.headers["content-type"]
    else:
        assert r.status_code == 404
    assert client.get("/v1/nothing").status_code == 404
