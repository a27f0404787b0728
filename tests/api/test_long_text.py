"""Issue 26 item 5: a long text is timed by the worker, not in the API process, and its job
record keeps no speech audio; the reply still carries the speech, in time with the phones."""

from __future__ import annotations

import base64
import io
import sqlite3
import time
import wave
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from service.app import create_app
from service.settings import Settings
from tests.api.conftest import make_settings, wait_job

# 190 letters: at least 7.6 s to speak at the bound's 25 letters/s (about 14 s at eSpeak
# NG's normal rate), over the 2 s inline limit these tests set
LONG = ("The birch canoe slid on the smooth planks. Glue the sheet to the dark blue "
        "background. It is easy to tell the depth of a well. These days a chicken leg is a "
        "rare dish. Rice is often served in round bowls.")


@pytest.fixture
def espeak_required() -> None:
    from animeme_formats import espeak

    if not espeak.available():
        pytest.skip("espeak-ng is not installed")


def _app(tmp_path: Path, builtin_dir: Path, **kw) -> tuple[Settings, TestClient]:
    s = make_settings(tmp_path, builtin_dir, inline_max_duration_s=2.0, **kw)
    return s, TestClient(create_app(s, inprocess_workers=1))


def _record_bytes(s: Settings, job_id: str) -> int:
    """The stored job record's parameters, as the SQLite job store keeps them."""
    with sqlite3.connect(Path(s.data_dir) / "jobs.db") as db:
        (n,) = db.execute("SELECT length(params) FROM jobs WHERE id = ?", (job_id,)).fetchone()
    return n


def test_long_text_is_queued_untimed_and_the_record_keeps_no_audio(
        tmp_path: Path, builtin_dir: Path, espeak_required: None) -> None:
    s, c = _app(tmp_path, builtin_dir)
    with c:
        r = c.post("/v1/synthesize", json={"text": LONG, "wait_s": 0})
        assert r.status_code == 202, r.text
        job_id = r.json()["id"]
        # the text and the request's options: a few hundred bytes, no WAV (a 14 s WAV is
        # ~600 kB, ~800 kB in base64) and no phones (timed by the worker)
        assert _record_bytes(s, job_id) < 2000
        job = wait_job(c, job_id)
        assert job["status"] == "succeeded", job
        assert _record_bytes(s, job_id) < 2000
        out = c.get(f"/v1/jobs/{job_id}/result").json()
    assert out["text_path"] == "espeak-ng" and out["audio"]["media_type"] == "audio/wav"
    with wave.open(io.BytesIO(base64.b64decode(out["audio"]["base64"]))) as w:
        audio_s = w.getnframes() / w.getframerate()
    assert audio_s > 8.0  # the whole text was spoken
    # the phones tile the speech: they end where the audio does (within a frame at 60 fps)
    assert abs(out["phonemes"][-1]["end"] - audio_s) < 1 / 60
    assert [w["word"] for w in out["text"]["words"]][:3] == ["the", "birch", "canoe"]


def test_a_worker_timed_text_keeps_the_size_limits(tmp_path: Path, builtin_dir: Path,
                                                    espeak_required: None) -> None:
    """The limits that need the phones are checked where the phones are known: a long text
    with more phones than ``max_phonemes`` fails its job with 422 naming the limit."""
    s, c = _app(tmp_path, builtin_dir, max_phonemes=60)
    with c:
        t0 = time.monotonic()
        r = c.post("/v1/synthesize", json={"text": LONG, "wait_s": 30})
        assert time.monotonic() - t0 < 30
    assert r.status_code == 422, r.text
    err = r.json()["error"]
    assert err["type"] == "JobFailed" and "`max_phonemes` is 60" in err["message"], err


def test_short_text_is_still_answered_inline(tmp_path: Path, builtin_dir: Path,
                                            espeak_required: None) -> None:
    """A text that fits ``inline_max_duration_s`` is timed and solved in the API process
    (no job: no ``X-Animeme-Job``), with its speech."""
    _, c = _app(tmp_path, builtin_dir)
    with c:
        r = c.post("/v1/synthesize", json={"text": "Don't be afraid."})
    assert r.status_code == 200, r.text
    assert "x-animeme-job" not in r.headers
    assert base64.b64decode(r.json()["audio"]["base64"])[:4] == b"RIFF"


def test_borderline_text_timed_in_the_api_is_queued_without_audio(
        tmp_path: Path, builtin_dir: Path, espeak_required: None) -> None:
    """A text that might have fitted (its letters' bound is under the inline limit) but
    spoke longer is queued as text: its record keeps no WAV either."""
    s, c = _app(tmp_path, builtin_dir)
    text = "Glue the sheet to the dark blue background."  # 35 letters: >= 1.4 s; ~2.6 s
    with c:
        r = c.post("/v1/synthesize", json={"text": text})
        assert r.status_code == 200, r.text
        job_id = r.headers["x-animeme-job"]
        assert _record_bytes(s, job_id) < 2000
    assert r.json()["duration"] > 2.0 and r.json()["audio"]["base64"]
