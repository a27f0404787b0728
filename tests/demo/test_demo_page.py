"""The demo page in real headless Chromium against a real `animeme serve` (issue 6).

Starts `animeme serve` (uvicorn, embedded queue) on a free port, then runs tests/demo/drive.mjs
(playwright-core driving Debian's /usr/bin/chromium; no browser download), which loads the page,
speaks a sentence, turns on side-by-side, drops an ARKit-named avatar GLB built here, provokes
an API error, and reports what it saw as JSON. Screenshots and the downloaded CSV are written
to tests/artifacts/demo/ (gitignored).
"""

from __future__ import annotations

import json
import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))
from glb_fixtures import AVATAR_TARGETS, DECOY_TARGET, TEETH_TARGETS, avatar_glb  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
ARTIFACTS = ROOT / "tests" / "artifacts" / "demo"
CHROMIUM = Path(os.environ.get("CHROMIUM", "/usr/bin/chromium"))
MOVES = 0.02  # an influence that varies by less than this over a sentence did not move

pytestmark = pytest.mark.slow


def _need(ok: bool, what: str) -> None:
    """Skip on a developer machine without `what`; fail in CI, where bootstrap installs it."""
    if ok:
        return
    if os.environ.get("CI"):
        pytest.fail(f"{what} is missing; scripts/bootstrap.sh should have installed it")
    pytest.skip(f"{what} is missing (run scripts/bootstrap.sh)")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait_ready(url: str, proc: subprocess.Popen, timeout_s: float = 90.0) -> None:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise AssertionError(f"`animeme serve` exited with {proc.returncode} before it was ready")
        try:
            with urllib.request.urlopen(url + "/healthz", timeout=2) as r:
                if r.status == 200:
                    return
        except OSError:
            pass
        time.sleep(0.3)
    raise AssertionError(f"`animeme serve` was not up at {url} after {timeout_s:.0f} s")


def _builtin_models(tmp: Path) -> Path | None:
    """The built-in model folder to serve: None (the package's own) when it ships both
    `grid-s1` and `grid-s1-arkit`, else small virtual-speaker models under those names."""
    shipped = ROOT / "model_store" / "models"
    if all((shipped / f"{n}.h5").exists() for n in ("grid-s1", "grid-s1-arkit")):
        return None
    from animeme.assemble import build_untuned
    from model_store.format import save_model
    from model_store.synthetic import synthetic_corpus

    save_model(build_untuned(synthetic_corpus(40, seed=3), name="grid-s1"), tmp / "grid-s1.h5")
    save_model(build_untuned(synthetic_corpus(40, seed=4, kind="weights"), name="grid-s1-arkit"),
               tmp / "grid-s1-arkit.h5")
    return tmp


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory):
    if os.environ.get("ANIMEME_DEMO_URL"):  # a server already running (e.g. stub_server.py)
        yield os.environ["ANIMEME_DEMO_URL"].rstrip("/")
        return
    exe = Path(sys.executable).with_name("animeme")
    _need(exe.exists(), "the `animeme` console script")
    port = _free_port()
    data = tmp_path_factory.mktemp("serve")
    env = {k: v for k, v in os.environ.items()
           if k not in ("ANIMEME_REDIS_URL", "ANIMEME_API_KEYS", "ANIMEME_MODEL_DIR",
                        "ANIMEME_BUILTIN_MODEL_DIR", "PROMETHEUS_MULTIPROC_DIR")}
    env.update(OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", ANIMEME_DATA_DIR=str(data / "var"))
    builtin = _builtin_models(tmp_path_factory.mktemp("builtin"))
    if builtin is not None:
        env["ANIMEME_BUILTIN_MODEL_DIR"] = str(builtin)
    log = open(data / "serve.log", "wb")
    proc = subprocess.Popen([str(exe), "serve", "--host", "127.0.0.1", "--port", str(port),
                             "--workers", "1"],
                            cwd=data, env=env, stdout=log, stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}"
    try:
        _wait_ready(url, proc)
        yield url
    except AssertionError as e:
        log.flush()
        raise AssertionError(f"{e}\n--- serve log ---\n{(data / 'serve.log').read_text()[-4000:]}")
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        log.close()


@pytest.fixture(scope="module")
def seen(server: str, tmp_path_factory: pytest.TempPathFactory) -> dict:
    """Everything drive.mjs observed in the browser, as a dict."""
    _need(CHROMIUM.exists(), str(CHROMIUM))
    _need(shutil.which("node") is not None, "node")
    _need((ROOT / "node_modules" / "playwright-core").is_dir(), "node_modules/playwright-core")
    avatar = tmp_path_factory.mktemp("avatar") / "my-avatar.glb"
    avatar.write_bytes(avatar_glb())
    if ARTIFACTS.exists():
        shutil.rmtree(ARTIFACTS)
    env = {**os.environ, "CHROMIUM": str(CHROMIUM)}
    run = subprocess.run(["node", str(ROOT / "tests" / "demo" / "drive.mjs"), server + "/",
                          str(avatar), str(ARTIFACTS)],
                         cwd=ROOT, env=env, capture_output=True, text=True, timeout=150)
    assert run.returncode == 0, run.stderr[-4000:]
    out = json.loads(run.stdout)
    (ARTIFACTS / "observed.json").write_text(json.dumps(out, indent=1))
    assert "crash" not in out, out["crash"]
    return out


def test_page_loads_without_console_errors(seen: dict) -> None:
    load = seen["phases"]["load"]
    assert load["state"] == "ready", load
    assert load["error"] is None, load["error"]
    assert "grid-s1" in load["models"] and "grid-s1-arkit" in load["models"], load["models"]
    assert {"cstv", "flat"} <= set(load["methods"]), load["methods"]
    # Only the deliberate bad request at the end may log (the browser's own 4xx line).
    errors = [c for c in seen["console"] if c["type"] == "error"
              and not (c["phase"] == "error" and c["text"].startswith("Failed to load resource"))]
    assert errors == [], errors
    assert seen["pageErrors"] == [], seen["pageErrors"]


def test_speak_animates_the_face_in_sync_with_the_speech(seen: dict) -> None:
    speak = seen["phases"]["speak"]
    assert speak["state"] == "done" and speak["error"] is None, speak
    assert speak["targetCount"] > 0
    assert speak["n"] >= 10 and speak["distinct"]["a"] >= 5, speak
    assert speak["spread"]["a"] > MOVES, speak
    assert speak["tLast"] > 0.5, speak
    assert speak["curvesInk"] > 500, "the weight curves were not drawn"
    assert speak["glbHref"].startswith("blob:"), speak["glbHref"]
    assert speak["csv"]["rows"] > 10, speak["csv"]
    if speak["audioNote"].startswith("Speech:"):
        # The service sent the speech: the face must follow the audio clock.
        assert speak["clockSource"] == "audio", speak
        # ...and the speech and the animation cover the same utterance.
        d = speak["durations"]
        assert abs(d["audio"] - d["face"]) < 0.1, d


def test_side_by_side_shows_cstv_and_flat(seen: dict) -> None:
    cmp_ = seen["phases"]["compare"]
    assert cmp_["state"] == "done" and cmp_["error"] is None, cmp_
    assert any("cstv" in t for t in cmp_["titles"]) and any("flat" in t for t in cmp_["titles"])
    assert cmp_["spread"]["a"] > MOVES and cmp_["spread"]["b"] > MOVES, cmp_
    assert cmp_["maxDiff"] > 1e-3, "cstv and flat gave the same pose throughout"


def test_dropped_avatar_is_driven_by_target_name(seen: dict) -> None:
    av = seen["phases"]["avatar"]
    assert av["state"] == "done" and av["error"] is None, av
    model_channels = {c.lower() for c in av["channels"] + av["unmatched"]}
    assert "jawopen" in model_channels, f"{av['unmatched']}"
    # Each target whose ARKit name the model drives is matched, whatever its spelling, and moves
    # with the sentence; the others (and the decoy) stay at rest.
    for name, arkit in AVATAR_TARGETS.items():
        driven = arkit.lower() in model_channels
        assert (name in av["matched"]) == driven, (name, av["matched"])
        if not driven:
            assert av["ranges"][f"AvatarHead/{name}"] == 0, name
    assert av["ranges"]["AvatarHead/jawOpen"] > MOVES, av["ranges"]
    moving = [n for n in AVATAR_TARGETS if n in av["matched"] and av["ranges"][f"AvatarHead/{n}"] > 1e-4]
    assert len(moving) >= 3, av["ranges"]
    assert av["ranges"][f"AvatarHead/{DECOY_TARGET}"] == 0, "a target with no ARKit name was driven"
    assert DECOY_TARGET not in av["matched"]
    # A second mesh with the same name (teeth) is driven too, identically.
    for name in TEETH_TARGETS:
        assert av["ranges"][f"AvatarTeeth/{name}"] == av["ranges"][f"AvatarHead/{name}"], av["ranges"]


def test_wrong_drops_are_explained(seen: dict) -> None:
    bad = seen["phases"]["badDrop"]
    assert "notes.txt" in bad["txt"] and ".glb" in bad["txt"], bad
    assert "broken.glb" in bad["glb"] and "glTF" in bad["glb"], bad


def test_api_error_is_shown_in_words(seen: dict) -> None:
    err = seen["phases"]["error"]
    assert err["shown"], err
    assert "no-such-model" in err["text"] and "HTTP 4" in err["text"], err["text"]


def test_requests_through_the_job_queue_are_followed(seen: dict) -> None:
    q = seen["phases"]["queue"]
    assert q["state"] == "done" and q["error"] is None, q
    assert q["jobsFollowed"] >= 2, q  # the curves and the GLB were 202s, polled to their result
    assert q["spread"]["a"] > MOVES, q


def test_screenshot_saved(seen: dict) -> None:
    png = ARTIFACTS / "demo.png"
    assert png.exists() and png.stat().st_size > 10_000
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
