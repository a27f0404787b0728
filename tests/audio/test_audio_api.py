"""Voice lines through the API: ``POST /v1/synthesize`` multipart and JSON base64, limits and
bad input (each a 4xx naming what is wrong, nothing left on disk), and the batch job."""

from __future__ import annotations

import base64
import io
import json
import os
import tempfile
import zipfile

import numpy as np
import pytest
from fastapi.testclient import TestClient

from service.app import create_app
from tests.api.conftest import make_settings, wait_job
from tests.audio.conftest import encode, wav

pytestmark = pytest.mark.capture


@pytest.fixture(scope="module")
def api(tmp_path_factory, builtin_dir, grid):
    """The app, with this process's temporary files (Starlette's spooled upload parts) in a
    folder of its own, so that a test can see that nothing stays behind."""
    tmp = tmp_path_factory.mktemp("audio-api")
    settings = make_settings(tmp, builtin_dir, max_audio_bytes=400_000, max_audio_s=20.0,
                             max_batch_lines=5, job_stale_s=30.0)
    spool = tmp / "spool"
    spool.mkdir()
    old, tempfile.tempdir = tempfile.tempdir, str(spool)
    try:
        with TestClient(create_app(settings, inprocess_workers=1)) as c:
            yield c, settings
    finally:
        tempfile.tempdir = old


def _files_under(*roots) -> set[str]:
    return {os.path.join(d, f) for r in roots for d, _, fs in os.walk(r) for f in fs}


def test_multipart_with_transcript(api, clip):
    c, _ = api
    r = c.post("/v1/synthesize", files={"audio": ("line.flac", encode(clip[2], 16000, "flac"))},
               data={"transcript": clip[3], "fps": "30", "model": "grid-s1-arkit"})
    assert r.status_code == 200, r.text
    out = r.json()
    a = out["audio_input"]
    assert a["path"] == "aligned" and [w["word"] for w in a["words"]] == clip[3].split()
    assert 0.92 < a["confidence"] <= 1 and a["phones"][0]["phoneme"] == "SIL"
    assert out["fps"] == 30 and len(out["frames"]) == pytest.approx(a["duration"] * 30, abs=1)
    assert [p["phoneme"] for p in out["phonemes"]] == [p["phoneme"] for p in a["phones"]]


def test_json_base64_without_transcript_and_glb(api, clip):
    c, _ = api
    body = {"audio": base64.b64encode(wav(clip[2])).decode()}
    r = c.post("/v1/synthesize", json=body)
    assert r.status_code == 200, r.text
    assert r.json()["audio_input"]["path"] == "recognized"
    r = c.post("/v1/synthesize", json=body | {"output": "glb"})
    assert r.status_code == 200 and r.content[:4] == b"glTF"


def test_video_file_part(api, clip):
    c, _ = api
    r = c.post("/v1/synthesize", files={"audio": ("clip.mp4", clip[1].read_bytes())},
               data={"transcript": clip[3], "output": "csv"})
    assert r.status_code == 200, r.text
    assert r.headers["content-type"].startswith("text/csv")


@pytest.mark.parametrize("case", ["undecodable", "silence", "mismatch", "bad-base64",
                                  "unknown-field", "no-audio-part", "too-big", "too-long"])
def test_bad_voice_lines_are_named(api, clip, transcripts, case):
    c, settings = api
    other = next(t for t in transcripts.values() if not set(t.split()) & set(clip[3].split()))
    before = _files_under(settings.data_dir, tempfile.gettempdir())
    long_line = encode(np.tile(clip[2], 8), 16000, "mp3")     # 24 s > max_audio_s = 20
    want = {"undecodable": (422, "UndecodableAudio", "cannot be decoded"),
            "silence": (422, "SilentAudio", "silence only"),
            "mismatch": (422, "TranscriptMismatch", "does not match"),
            "bad-base64": (422, "InvalidInput", "not valid base64"),
            "unknown-field": (422, "InvalidInput", "unknown form field"),
            "no-audio-part": (422, "InvalidInput", "file part `audio`"),
            "too-big": (413, "LimitExceeded", "max_audio_bytes"),
            "too-long": (422, "LimitExceeded", "max_audio_s")}[case]
    if case == "bad-base64":
        r = c.post("/v1/synthesize", json={"audio": "not base64!"})
    else:
        part = {"undecodable": b"ID3 this is no mp3" * 30, "silence": wav(np.zeros(16000, np.int16)),
                "mismatch": wav(clip[2]), "unknown-field": wav(clip[2]),
                "too-big": wav(np.tile(clip[2], 6)), "too-long": long_line}.get(case)
        data = {"transcript": other} if case == "mismatch" else {"phonemez": "x"} \
            if case == "unknown-field" else {}
        files = {"audio": ("x.wav", part)} if part is not None else {"other": ("x.txt", b"hi")}
        r = c.post("/v1/synthesize", files=files, data=data)
    assert r.status_code == want[0], r.text
    err = r.json()["error"]
    assert err["type"] == want[1] and want[2] in err["message"] + str(err.get("limit")), err
    if want[1] == "LimitExceeded":
        assert err["limit"] == want[2]
    assert _files_under(settings.data_dir, tempfile.gettempdir()) <= before  # nothing left


def test_openapi_documents_both_request_forms(api):
    c, _ = api
    op = c.get("/openapi.json").json()["paths"]["/v1/synthesize"]["post"]
    content = op["requestBody"]["content"]
    assert {"application/json", "multipart/form-data"} <= set(content)
    assert content["multipart/form-data"]["schema"]["properties"]["audio"]["format"] == "binary"
    assert "audio" in c.get("/openapi.json").json()["components"]["schemas"]["SynthesisRequest"]["properties"]


def _batch(clip, transcripts) -> bytes:
    """Three lines: one with its script, one without, one broken file."""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as zf:
        zf.writestr("act1/hello.wav", wav(clip[2]))
        zf.writestr("act1/hello.txt", clip[3])
        zf.writestr("act1/noscript.mp3", encode(clip[2], 16000, "mp3"))
        zf.writestr("broken.wav", b"RIFF....WAVEfmt broken")
        zf.writestr("broken.txt", "whatever")
    return buf.getvalue()


def test_batch_job_gives_one_result_per_line_and_survives_a_broken_one(api, clip, transcripts):
    c, settings = api
    r = c.post("/v1/synthesize/batch", files={"file": ("lines.zip", _batch(clip, transcripts))},
               data={"output": "curves", "fps": "25"})
    assert r.status_code == 202, r.text
    job = wait_job(c, r.json()["id"])
    assert job["status"] == "succeeded", job
    assert job["kind"] == "batch" and job["progress"] == 1.0
    assert job["summary"]["succeeded"] == 2 and job["summary"]["failed_lines"] == ["broken"]
    res = c.get(f"/v1/jobs/{job['id']}/result")
    assert res.headers["content-type"] == "application/zip"
    zf = zipfile.ZipFile(io.BytesIO(res.content))
    assert set(zf.namelist()) == {"act1/hello.json", "act1/noscript.json", "report.json"}
    report = json.loads(zf.read("report.json"))
    items = {i["line"]: i for i in report["items"]}
    assert items["broken"]["error"]["type"] == "UndecodableAudio" and not items["broken"]["ok"]
    assert items["act1/hello"]["path"] == "aligned" and items["act1/noscript"]["path"] == "recognized"
    hello = json.loads(zf.read("act1/hello.json"))
    assert hello["fps"] == 25 and hello["audio_input"]["transcript"] == clip[3]
    assert not list((settings.models_path / ".uploads").glob("batch-*"))  # staging removed


def test_batch_limits(api, clip, transcripts):
    c, settings = api
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as zf:
        for k in range(6):
            zf.writestr(f"l{k}.wav", wav(clip[2][:8000]))
    r = c.post("/v1/synthesize/batch", files={"file": ("many.zip", buf.getvalue())})
    assert r.status_code == 413 and r.json()["error"]["limit"] == "max_batch_lines"
    r = c.post("/v1/synthesize/batch", files={"file": ("none.zip", _zip({"readme.md": b"hi"}))})
    assert r.status_code == 422 and "no voice lines" in r.json()["error"]["message"]
    assert not list((settings.models_path / ".uploads").iterdir())


def _zip(members: dict[str, bytes]) -> bytes:
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as zf:
        for k, v in members.items():
            zf.writestr(k, v)
    return buf.getvalue()


def test_a_form_with_too_many_fields_is_a_422_naming_the_fields(api):
    """Issue 26 item 8: a multipart request with more fields than the form takes answered
    Starlette's bare 400, which the API description does not list; now a 422 InvalidInput
    naming the fields the form takes, as the description says."""
    c, _ = api
    data = {"transcript": ["x"] * 30}
    r = c.post("/v1/synthesize", files={"audio": ("line.wav", wav(np.zeros(1600, np.int16)))},
               data=data)
    assert r.status_code == 422 and r.json()["error"]["type"] == "InvalidInput", r.text[:300]
    assert "at most" in r.json()["error"]["message"] and "transcript" in r.json()["error"]["message"]
    doc = c.get("/openapi.json").json()["paths"]["/v1/synthesize"]["post"]
    form = doc["requestBody"]["content"]["multipart/form-data"]["schema"]["description"]
    assert "more fields: 422" in form and "422" in doc["responses"]
