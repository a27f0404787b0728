"""The demo page takes a voice line (issue 24) and fetches only what it shows; a full-body
avatar is framed by its head; the points model's plot names its curves in words.

Against the real `animeme serve` of tests/demo/test_demo_page.py, tests/demo/voice_line.mjs
drives headless Chromium: Speak on a typed sentence (the faces' GLBs and GET /v1/speech, no
curves reply), then a real voice line (espeak-ng's WAV of a sentence) dropped on the page
with its transcript, side by side, then a full-body T-pose avatar (tests/demo/body_fixture.py)
dropped while the line is set, then the points model, then a line recorded from Chromium's
fake microphone (playing the same WAV). Screenshots: tests/artifacts/demo/.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))
from body_fixture import HAND_X, HEAD_Y, full_body_glb  # noqa: E402
from test_demo_page import ARTIFACTS, CHROMIUM, MOVES, ROOT, _need, server  # noqa: E402,F401

pytestmark = pytest.mark.slow
LINE = "Please put the big box down now."  # aligns with its transcript at 0.95 (pocketsphinx)


@pytest.fixture(scope="module")
def seen(server: str, tmp_path_factory: pytest.TempPathFactory) -> dict:  # noqa: F811
    _need(shutil.which("node") is not None, "node")
    _need(CHROMIUM.exists(), f"chromium at {CHROMIUM}")
    _need(shutil.which("espeak-ng") is not None, "the espeak-ng command")
    tmp = tmp_path_factory.mktemp("voice")
    subprocess.run(["espeak-ng", "-w", str(tmp / "line.wav"), LINE], check=True)
    (tmp / "body.glb").write_bytes(full_body_glb())
    fixtures = {"wav": str(tmp / "line.wav"), "transcript": LINE, "body": str(tmp / "body.glb"),
                "head": {"centre": [0.0, HEAD_Y, -0.085], "radius": 0.1},
                "hands": [[HAND_X, 1.38, -0.085], [-HAND_X, 1.38, -0.085]]}
    (tmp / "fixtures.json").write_text(json.dumps(fixtures))
    run = subprocess.run(["node", str(ROOT / "tests" / "demo" / "voice_line.mjs"), server + "/",
                          str(tmp / "fixtures.json"), str(ARTIFACTS)],
                         cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr[-4000:]
    out = json.loads(run.stdout)
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    (ARTIFACTS / "voice_line.json").write_text(json.dumps(out, indent=1))
    assert "crash" not in out, out["crash"]
    assert out["pageErrors"] == [], out["pageErrors"]
    return out


def _posts(reqs: list[dict]) -> list[dict]:
    return [r for r in reqs if r["method"] == "POST" and r["path"].startswith("/v1/synthesize")]


def test_a_sentence_fetches_the_glb_and_the_speech_not_the_curves(seen: dict) -> None:
    text = seen["phases"]["text"]
    assert text["state"] == "done" and text["error"] is None, text
    assert text["clockSource"] == "audio" and text["audioMax"] > 1.0, text
    assert [r["output"] for r in _posts(text["requests"])] == ["glb"], text["requests"]
    speech = [r for r in text["requests"] if r["path"].startswith("/v1/speech")]
    assert len(speech) == 1 and speech[0]["status"] == 200, text["requests"]


def test_a_dropped_voice_line_is_spoken_with_its_own_audio(seen: dict) -> None:
    v = seen["phases"]["voice"]
    assert v["state"] == "done" and v["error"] is None, v
    assert v["spread"]["a"] > MOVES and v["spread"]["b"] > MOVES, v     # cstv and flat moved
    # the line itself played (a blob: URL of the dropped file), and the face followed it
    assert v["audioSrc"] == "blob:" and v["clockSource"] == "audio", v
    assert v["audioMax"] > 1.0 and abs(v["audioDuration"] - v["faceDuration"]) < 0.15, v
    assert "line.wav" in v["note"] and "aligned" in v["note"], v["note"]
    assert v["textDisabled"], "the sentence box stays editable while a voice line is set"
    posts = _posts(v["requests"])
    forms = [r for r in posts if r["type"] == "multipart/form-data"]
    assert len(forms) == 1, posts           # the line is uploaded and aligned once...
    others = [r for r in posts if r["type"] == "application/json"]
    assert others and all("phonemes" in r["has"] and "text" not in r["has"] for r in others), posts
    assert not [r for r in v["requests"] if r["path"].startswith("/v1/speech")], v["requests"]


def test_a_full_body_avatar_is_framed_by_its_head(seen: dict) -> None:
    b = seen["phases"]["body"]
    assert b["state"] == "done" and b["error"] is None, b
    assert b["spread"]["avatar"] > MOVES, b                              # it speaks the line
    ndc = b["ndc"]
    assert all(abs(c) < 0.3 for c in ndc["centre"]), ndc
    assert -1 < ndc["chin"][1] and ndc["top"][1] < 1, ndc               # the whole head shows
    assert ndc["top"][1] - ndc["chin"][1] > 0.8, ndc                     # and fills the view
    assert all(abs(h[0]) > 1 for h in ndc["hands"]), ndc                 # the arms do not


def test_the_points_plot_names_its_curves_in_words(seen: dict) -> None:
    p = seen["phases"]["points"]
    assert p["state"] == "done" and p["error"] is None, p
    legend = p["legend"]
    assert len(legend) >= 4 and not [n for n in legend if n.startswith(("basis", "w"))], legend
    assert "jaw open/close" in legend, legend


def test_a_recorded_line_is_spoken_with_its_audio(seen: dict) -> None:
    """The Record button (MediaRecorder on Chromium's fake microphone, which plays the WAV):
    the recording becomes the voice line, its phones are recognised (no transcript) and the
    face speaks it to the recording's own audio."""
    r = seen["phases"]["record"]
    assert r["line"].startswith("recording."), r
    assert r["state"] == "done" and r["error"] is None, r
    assert r["spread"]["a"] > MOVES and r["audioSrc"] == "blob:" and r["clockSource"] == "audio", r
    assert "recognised" in r["note"], r["note"]
    forms = [q for q in _posts(r["requests"]) if q["type"] == "multipart/form-data"]
    assert len(forms) == 1, r["requests"]
