"""The demo's streaming mode (issue 25) in real headless Chromium against a real `animeme serve`
that requires an API key (typed into the page; the socket sends it in `start`): the sentence
goes word by word over WS /v1/stream and the face moves before it ends.

tests/demo/stream_mode.mjs drives the page and records; the screenshot taken mid-sentence is
tests/artifacts/demo/streaming.png.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))
from test_demo_page import ARTIFACTS, CHROMIUM, ROOT, _need, run_server  # noqa: E402

pytestmark = pytest.mark.slow
KEY = "demo-stream-key"


@pytest.fixture(scope="module")
def keyed_server(tmp_path_factory: pytest.TempPathFactory):
    yield from run_server(tmp_path_factory, ANIMEME_API_KEYS=f"{KEY}:synthesize")


@pytest.fixture(scope="module")
def seen(keyed_server: str) -> dict:
    _need(shutil.which("node") is not None, "node")
    _need((ROOT / "node_modules" / "playwright-core").is_dir(), "node_modules/playwright-core")
    _need(CHROMIUM.exists(), f"chromium at {CHROMIUM}")
    run = subprocess.run(["node", str(ROOT / "tests" / "demo" / "stream_mode.mjs"),
                          keyed_server + "/", str(ARTIFACTS), KEY],
                         capture_output=True, text=True, timeout=180)
    assert run.returncode == 0, run.stderr[-3000:]
    out = json.loads(run.stdout)
    (ARTIFACTS / "stream_observed.json").write_text(json.dumps(out, indent=1))
    return out


def test_face_gets_frames_before_the_sentence_ends(seen: dict) -> None:
    assert "failure" not in seen, seen.get("failure")
    mid = seen["mid"]
    assert mid["frames"] > 30 and mid["sent"] < mid["words"]     # frames while words remain
    # and the face showed them: its morph targets (read back from the meshes) moved
    assert mid["faceMax"] - mid["faceMin"] > 0.05, mid
    assert (ARTIFACTS / "streaming.png").stat().st_size > 10_000


def test_stream_ends_with_every_frame_and_no_page_error(seen: dict) -> None:
    end = seen["end"]
    assert end["state"] == "done", end
    assert end["framesBeforeLastWord"] > 0
    assert end["frames"] > seen["mid"]["frames"]
    assert not seen["pageErrors"] and not seen["console"], (seen["pageErrors"], seen["console"])
