"""POST /v1/synthesize: results, the queue path, and every bad input a client can send."""

from __future__ import annotations

import math

import pytest
from fastapi.testclient import TestClient

from service.app import create_app
from tests.api.conftest import make_settings, phonemes, wait_job


def test_curves_from_default_model(client: TestClient) -> None:
    # the default answers what avatar users want: the ARKit (weights) model's named curves
    r = client.post("/v1/synthesize", json={"phonemes": phonemes(0.9)})
    assert r.status_code == 200, r.text
    assert r.headers["content-type"].startswith("application/json")
    assert r.headers["x-animeme-model"] == "grid-s1-arkit@builtin"
    out = r.json()
    assert out["model"] == "grid-s1-arkit@builtin" and out["method"] == "cstv" and out["fps"] == 60
    assert "jawOpen" in out["channels"] and not any(c.startswith("p0.") for c in out["channels"])
    assert len(out["frames"]) == math.ceil(0.9 * 60)
    assert all(len(f) == len(out["channels"]) for f in out["frames"])
    pts = client.post("/v1/synthesize", json={"phonemes": phonemes(0.9), "model": "grid-s1"}).json()
    assert len(pts["channels"]) == 72  # the points model stays, by name: 24 points x 3
    assert [p["phoneme"] for p in out["phonemes"]][:3] == ["SIL", "HH", "AX"]   # AH0: the schwa


def test_model_method_fps_and_version(client: TestClient) -> None:
    r = client.post("/v1/synthesize", json={"phonemes": phonemes(), "model": "grid-s1-arkit@builtin",
                                            "method": "flat", "fps": 30})
    assert r.status_code == 200, r.text
    out = r.json()
    assert out["model"] == "grid-s1-arkit@builtin" and out["method"] == "flat"
    assert len(out["frames"]) == math.ceil(0.9 * 30) and "jawOpen" in out["channels"]
    for method in ("citv", "dominance"):
        assert client.post("/v1/synthesize", json={"phonemes": phonemes(), "method": method}
                           ).status_code == 200


def test_csv_and_glb_outputs(client: TestClient) -> None:
    r = client.post("/v1/synthesize", json={"phonemes": phonemes(), "output": "csv",
                                            "model": "grid-s1-arkit"})
    assert r.status_code == 200, r.text
    assert r.headers["content-type"].startswith("text/csv")
    lines = r.text.strip().splitlines()
    assert len(lines) >= 1 + math.ceil(0.9 * 60) - 1
    pytest.importorskip("pygltflib")
    r = client.post("/v1/synthesize", json={"phonemes": phonemes(), "output": "glb",
                                            "model": "grid-s1-arkit"})
    assert r.status_code == 200, r.text
    assert r.headers["content-type"] == "model/gltf-binary" and r.content[:4] == b"glTF"


def test_async_job_then_result_matches_inline(client: TestClient) -> None:
    body = {"phonemes": phonemes()}
    inline = client.post("/v1/synthesize", json=body).json()
    r = client.post("/v1/synthesize", json=body | {"wait_s": 0})
    assert r.status_code == 202, r.text
    job = r.json()
    assert r.headers["location"] == f"/v1/jobs/{job['id']}" and job["status"] == "queued"
    done = wait_job(client, job["id"])
    assert done["status"] == "succeeded" and done["progress"] == 1 and done["attempts"] == 1
    res = client.get(done["result_url"])
    assert res.status_code == 200 and res.json() == inline


def test_long_utterance_goes_through_queue_and_waits(tmp_path, builtin_dir) -> None:
    s = make_settings(tmp_path, builtin_dir, inline_max_duration_s=0.5)
    with TestClient(create_app(s, inprocess_workers=1)) as c:
        r = c.post("/v1/synthesize", json={"phonemes": phonemes(2.0)})
        assert r.status_code == 200, r.text
        assert "x-animeme-job" in r.headers  # it was a job
        assert len(r.json()["frames"]) == 120


def test_wait_expires_gives_202(tmp_path, builtin_dir) -> None:
    s = make_settings(tmp_path, builtin_dir, inline_max_duration_s=0)
    with TestClient(create_app(s, inprocess_workers=0)) as c:  # nobody consumes the queue
        r = c.post("/v1/synthesize", json={"phonemes": phonemes(), "wait_s": 0.2})
        assert r.status_code == 202
        assert r.json()["status"] == "queued"
        assert r.headers["location"].startswith("/v1/jobs/")


def _err(r) -> str:
    assert r.headers["content-type"].startswith("application/json")
    return r.json()["error"]["message"]


@pytest.mark.parametrize("items, pattern", [
    ([{"phoneme": "XX", "start": 0, "end": 0.1}],
     r"`phonemes\[0\]\.phoneme` 'XX' is not a known phone.*AA AE AH.*SIL SP"),
    ([{"phoneme": "AH", "start": 0, "end": 0.3}, {"phoneme": "B", "start": 0.2, "end": 0.4}],
     r"items 0 and 1 overlap"),
    ([{"phoneme": "AH", "start": 0.3, "end": 0.1}], r"`phonemes\[0\]` is reversed"),
    ([{"phoneme": "AH", "start": 0.3, "end": 0.4}, {"phoneme": "B", "start": 0.1, "end": 0.2}],
     r"sorted by start"),
    ([{"phoneme": "AH", "start": 0, "end": False}], r"`phonemes\[0\]\.end`.*got False"),
    ([{"phoneme": "AH", "start": "0", "end": 0.1}], r"`phonemes\[0\]\.start`.*got '0'"),
    ([{"phoneme": "AH", "start": 0}], r"`phonemes\[0\]\.end`: Field required"),
    ([{"phoneme": "AH", "start": 0, "end": 0.1, "stress": 1}], r"`phonemes\[0\]\.stress`"),
    ([{"phoneme": "AH", "start": -1, "end": 0.1}], r"`phonemes\[0\]\.start`"),
    ([], r"`phonemes`"),
])
def test_bad_phonemes_are_422_naming_the_item(client: TestClient, items, pattern) -> None:
    r = client.post("/v1/synthesize", json={"phonemes": items})
    assert r.status_code == 422, r.text
    assert _err(r) and __import__("re").search(pattern, _err(r)), _err(r)


@pytest.mark.parametrize("extra, pattern", [
    ({"model": "nope"}, r"`model` 'nope'.*available: default \(grid-s1-arkit@builtin\), "
                        r"grid-s1@builtin, grid-s1-arkit@builtin"),
    ({"model": "grid-s1@7"}, r"`model` 'grid-s1@7'.*available"),
    ({"model": "../etc/passwd"}, r"`model`"),
    ({"model": "/tmp/x.h5"}, r"`model`"),
    ({"method": "magic"}, r"`method`.*cstv.*(got 'magic')"),
    ({"output": "mp4"}, r"`output`.*(got 'mp4')"),
    ({"fps": 0}, r"`fps`"),
    ({"fps": "60"}, r"`fps`"),
    ({"lam": -1}, r"`lam`"),
    ({"lam": 1e15}, r"`lam`.*less than or equal to 10000"),   # was a 500 (Cholesky failed)
    ({"lam": 1e305}, r"`lam`.*less than or equal to 10000"),  # was a 200 full of nulls
    ({"wait_s": -1}, r"`wait_s`"),
    ({"inventory": "visemes:nope"}, r"inventor"),
    ({"phonems": []}, r"`phonems`"),
])
def test_bad_fields_are_422_naming_the_field(client: TestClient, extra, pattern) -> None:
    r = client.post("/v1/synthesize", json={"phonemes": phonemes()} | extra)
    assert r.status_code == 422, r.text
    assert __import__("re").search(pattern, _err(r)), _err(r)


def test_not_json_and_wrong_shape(client: TestClient) -> None:
    r = client.post("/v1/synthesize", content=b"{nope", headers={"content-type": "application/json"})
    assert r.status_code == 422
    r = client.post("/v1/synthesize", json=[1, 2])
    assert r.status_code == 422


@pytest.mark.parametrize("kw, body, limit", [
    ({"max_phonemes": 3}, {}, "max_phonemes"),
    ({"max_duration_s": 0.5}, {}, "max_duration_s"),
    ({"max_fps": 100}, {"fps": 120}, "max_fps"),
    ({"max_wait_s": 5}, {"wait_s": 6}, "max_wait_s"),
])
def test_limits_are_4xx_naming_the_limit(tmp_path, builtin_dir, kw, body, limit) -> None:
    with TestClient(create_app(make_settings(tmp_path, builtin_dir, **kw))) as c:
        r = c.post("/v1/synthesize", json={"phonemes": phonemes()} | body)
        assert r.status_code == 422, r.text
        err = r.json()["error"]
        assert err["limit"] == limit and limit in err["message"]
        ok = c.post("/v1/synthesize", json={"phonemes": phonemes(0.45)[:3]})
        assert ok.status_code == 200 or limit in ("max_fps", "max_wait_s")


def test_text_input_by_dictionary(client: TestClient) -> None:
    r = client.post("/v1/synthesize", json={"text": "bin blue at four now", "engine": "cmudict"})
    assert r.status_code == 200, r.text
    out = r.json()
    assert out["text_path"] == "cmudict" and out["text"]["audio"] is False
    assert [w["word"] for w in out["text"]["words"]][:2] == ["bin", "blue"]
    assert "B" in [p["phoneme"] for p in out["phonemes"]]
    assert len(out["frames"]) == math.ceil(out["duration"] * 60 - 1e-9)


def test_text_input_by_espeak_carries_the_speech(client: TestClient) -> None:
    from animeme_formats import espeak
    if not espeak.available():
        pytest.skip("espeak-ng is not installed")
    r = client.post("/v1/synthesize", json={"text": "Don't be afraid", "wait_s": 5})
    assert r.status_code == 200, r.text
    out = r.json()
    assert out["text_path"] == "espeak-ng" and out["audio"]["media_type"] == "audio/wav"
    import base64
    assert base64.b64decode(out["audio"]["base64"])[:4] == b"RIFF"


def test_text_as_a_queued_job_keeps_the_speech(client: TestClient) -> None:
    r = client.post("/v1/synthesize", json={"text": "bin blue", "engine": "cmudict", "wait_s": 0})
    assert r.status_code == 202
    job = wait_job(client, r.json()["id"])
    assert job["status"] == "succeeded"
    assert client.get(job["result_url"]).json()["text_path"] == "cmudict"


@pytest.mark.parametrize("body, pattern", [
    ({"text": "hello", "phonemes": phonemes()}, "exactly one of `phonemes`, `text` or `audio`"),
    ({}, "exactly one of `phonemes`, `text` or `audio`"),
    ({"text": ""}, "`text`"),
    ({"text": "hello", "engine": "sam"}, "`engine`"),
    ({"text": "hello", "voice": "../x"}, "`voice`"),
    ({"text": "... !!!"}, "no words"),
])
def test_bad_text_requests(client: TestClient, body, pattern) -> None:
    r = client.post("/v1/synthesize", json=body)
    assert r.status_code == 422, r.text
    assert pattern in r.json()["error"]["message"]


def test_text_limit_names_the_limit(tmp_path, builtin_dir) -> None:
    with TestClient(create_app(make_settings(tmp_path, builtin_dir, max_text_chars=10))) as c:
        r = c.post("/v1/synthesize", json={"text": "a sentence longer than ten"})
        assert r.status_code == 422 and r.json()["error"]["limit"] == "max_text_chars"


def test_an_overlong_text_is_refused_before_any_tts(client: TestClient, monkeypatch) -> None:
    """5,000 characters (~290 s of speech): 422 naming `max_duration_s`, and neither eSpeak
    NG nor the dictionary ran (they cost ~0.5 s and ~0.1 s for it, under a lock)."""
    from animeme_formats import espeak, text

    calls: list[str] = []
    for mod, name in ((espeak, "synthesize_speech"), (text, "_dictionary_path"),
                      (text, "normalize_text")):
        real = getattr(mod, name)
        monkeypatch.setattr(mod, name, lambda *a, _real=real, _n=name, **k: (calls.append(_n),
                                                                            _real(*a, **k))[1])
    long = ("The quick brown fox jumps over the lazy dog. " * 120)[:5000]
    for engine in ("auto", "cmudict"):
        r = client.post("/v1/synthesize", json={"text": long, "engine": engine})
        assert r.status_code == 422, r.text
        err = r.json()["error"]
        assert err["limit"] == "max_duration_s" and "at least" in err["message"], err
    assert calls == []
    r = client.post("/v1/synthesize", json={"text": "hello world"})
    assert r.status_code == 200 and calls  # the spies do see a text that is spoken


def test_request_body_limit_names_the_limit(tmp_path, builtin_dir) -> None:
    with TestClient(create_app(make_settings(tmp_path, builtin_dir, max_request_bytes=2000))) as c:
        r = c.post("/v1/synthesize", json={"phonemes": phonemes() * 20})
        assert r.status_code == 413 and r.json()["error"]["limit"] == "max_request_bytes"
        assert c.post("/v1/synthesize", json={"phonemes": phonemes()}).status_code == 200


@pytest.mark.parametrize("body", [
    {"phonemes": phonemes(), "model": "m" * 1_000_000},           # unknown model name
    {"text": "word " * 200_000},                                  # text over max_text_chars
    {"phonemes": phonemes(), "fps": "x" * 1_000_000},             # wrong type, validated
    {"phonemes": [{"phoneme": "q" * 1_000_000, "start": 0, "end": 0.2}]},   # unknown phone
])
def test_error_bodies_cut_what_they_echo(client: TestClient, body: dict) -> None:
    """Issue 26 item 7: an error names the field and a few hundred characters of the value,
    never the whole of it (a 3.9 MB `model` came back as a 7.8 MB 422, 1 MB of text as 2.1 MB)."""
    r = client.post("/v1/synthesize", json=body)
    assert 400 <= r.status_code < 500, r.text[:300]
    assert len(r.content) < 4000, (r.status_code, len(r.content), r.text[:300])
    assert r.json()["error"]["message"]


@pytest.mark.parametrize("fps", [1e-300, 0.5])
def test_fps_below_one_frame_a_second_is_refused(client: TestClient, fps: float) -> None:
    """Issue 26 item 8: ``fps: 1e-300`` was accepted (a one-frame reply)."""
    r = client.post("/v1/synthesize", json={"phonemes": phonemes(), "fps": fps})
    assert r.status_code == 422 and "`fps`" in r.json()["error"]["message"], r.text
    assert "greater than or equal to 1" in r.json()["error"]["message"]
