"""The demo page in real headless Chromium against a real `animeme serve` (issue 6).

Starts `animeme serve` (uvicorn, embedded queue) on a free port, then runs tests/demo/drive.mjs
(playwright-core driving Debian's /usr/bin/chromium; no browser download), which loads the page,
speaks a sentence, turns on side-by-side, drops an avatar GLB built here (ARKit targets, blinks and
Oculus visemes), works its controls (drive mode, intensity, blinks) on a long sentence, drops the
same avatar meshopt-, Draco- and KTX2-compressed (tests/demo/compress.mjs), a viseme-only avatar
and two VRM avatars, provokes an API error, and reports what it saw as JSON. Screenshots and the
downloaded CSV are written to tests/artifacts/demo/ (gitignored).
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
from glb_fixtures import (  # noqa: E402
    AVATAR_TARGETS,
    BLINK_TARGETS,
    DECOY_TARGET,
    TEETH_TARGETS,
    VISEMES,
    VRM0_GROUPS,
    VRM0_MORPHS,
    VRM1_MORPHS,
    VRM1_PRESETS,
    write_avatars,
)

ROOT = Path(__file__).resolve().parents[2]
ARTIFACTS = ROOT / "tests" / "artifacts" / "demo"
CHROMIUM = Path(os.environ.get("CHROMIUM", "/usr/bin/chromium"))
MOVES = 0.02  # an influence that varies by less than this over a sentence did not move
BLINK = 0.8   # a full blink closes the eye at least this far (issue 12)
REST = 0.05   # a channel at the avatar's neutral stays under this (issue 12)
# Long enough (about 8 s, three phrases) that the speaker's blink rate gives it blinks.
LONG = ("Welcome back, traveller. The king has been waiting for you, and the road to the castle "
        "is long. Rest here tonight, and at dawn we ride.")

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


def _has_blinks(path: Path) -> bool:
    """Whether the weights model at `path` carries an avatar layer with the speaker's blinks
    (model_store/format.py `/avatar`, attrs `blinks`); files written before issue 12 do not."""
    import h5py

    with h5py.File(path, "r") as f:
        return "avatar" in f and json.loads(f["avatar"].attrs.get("blinks", "null")) is not None


def _builtin_models(tmp: Path) -> Path | None:
    """The built-in model folder to serve: None (the package's own) when it ships `grid-s1` and
    a `grid-s1-arkit` with blinks, else a folder with the shipped `grid-s1` (or a small
    virtual-speaker one) and a small virtual-speaker `grid-s1-arkit` with an upper face and the
    avatar layer learned as `animeme build` learns it."""
    shipped = ROOT / "model_store" / "models"
    points, weights = shipped / "grid-s1.h5", shipped / "grid-s1-arkit.h5"
    if points.exists() and weights.exists() and _has_blinks(weights):
        return None
    from animeme.assemble import assemble, build_untuned, prepare
    from animeme.build import learn_avatar
    from model_store.format import save_model
    from model_store.synthetic import synthetic_corpus

    if points.exists():
        shutil.copyfile(points, tmp / "grid-s1.h5")
    else:
        save_model(build_untuned(synthetic_corpus(40, seed=3), name="grid-s1"), tmp / "grid-s1.h5")
    prep = prepare(synthetic_corpus(60, seed=4, kind="weights", face=True))
    prep.avatar = learn_avatar(prep)
    save_model(assemble(prep, name="grid-s1-arkit"), tmp / "grid-s1-arkit.h5")
    return tmp


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory):
    if os.environ.get("ANIMEME_DEMO_URL"):  # a server already running (e.g. stub_server.py)
        yield os.environ["ANIMEME_DEMO_URL"].rstrip("/")
        return
    yield from run_server(tmp_path_factory)


def run_server(tmp_path_factory: pytest.TempPathFactory, **extra_env: str):
    """A real ``animeme serve`` with the demo's models (``extra_env`` added, e.g. API keys):
    yields its URL, stops it after."""
    exe = Path(sys.executable).with_name("animeme")
    _need(exe.exists(), "the `animeme` console script")
    port = _free_port()
    data = tmp_path_factory.mktemp("serve")
    env = {k: v for k, v in os.environ.items()
           if k not in ("ANIMEME_REDIS_URL", "ANIMEME_API_KEYS", "ANIMEME_MODEL_DIR",
                        "ANIMEME_BUILTIN_MODEL_DIR", "PROMETHEUS_MULTIPROC_DIR")}
    env.update(OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", ANIMEME_DATA_DIR=str(data / "var"))
    env.update(extra_env)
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
    folder = tmp_path_factory.mktemp("avatar")
    made = write_avatars(folder)
    # The main avatar as avatar pipelines write it: meshopt, Draco, KTX2 textures (npm tools).
    squeeze = subprocess.run(["node", str(ROOT / "tests" / "demo" / "compress.mjs"),
                              made["my-avatar.glb"], str(folder)],
                             cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert squeeze.returncode == 0, squeeze.stderr[-4000:]
    others = {f"my-avatar-{kind}.glb": str(folder / f"my-avatar-{kind}.glb")
              for kind in ("meshopt", "draco", "ktx2")}
    others.update({n: made[n] for n in ("visemes-only.glb", "perfect-sync-vrm0.vrm",
                                        "vroid-vrm1.vrm")})
    manifest = folder / "avatars.json"
    manifest.write_text(json.dumps({"main": made["my-avatar.glb"], "long": LONG,
                                    "others": others}))
    if ARTIFACTS.exists():
        shutil.rmtree(ARTIFACTS)
    env = {**os.environ, "CHROMIUM": str(CHROMIUM)}
    run = subprocess.run(["node", str(ROOT / "tests" / "demo" / "drive.mjs"), server + "/",
                          str(manifest), str(ARTIFACTS)],
                         cwd=ROOT, env=env, capture_output=True, text=True, timeout=360)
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


def _range(scrub: dict, key: str) -> float:
    return scrub["max"][key] - scrub["min"][key]


def test_avatar_with_visemes_speaks_with_them_by_name(seen: dict) -> None:
    """The dropped avatar has ARKit targets and the Oculus visemes: by default (what it has) it
    speaks with the visemes, by name, while it plays; its ARKit mouth targets and the decoy rest."""
    av = seen["phases"]["avatar"]
    assert av["state"] == "done" and av["error"] is None, av
    assert av["mode"] == "visemes" and av["via"] == "morphs", av
    assert set(VISEMES) <= set(av["matched"]), av["matched"]
    moving = [v for v in VISEMES if av["ranges"][f"AvatarHead/{v}"] > MOVES]
    assert len(moving) >= 5, av["ranges"]
    for name, arkit in AVATAR_TARGETS.items():
        if not arkit.startswith("eyeBlink"):
            assert name not in av["matched"] and av["ranges"][f"AvatarHead/{name}"] == 0, name
    assert set(BLINK_TARGETS) <= set(av["matched"]), "the blinks are driven with the visemes"
    assert av["ranges"][f"AvatarHead/{DECOY_TARGET}"] == 0, "a target with no known name was driven"
    assert DECOY_TARGET not in av["matched"]


def test_avatar_is_driven_by_arkit_name_when_asked(seen: dict) -> None:
    arkit = seen["phases"]["controls"]["arkit"]
    assert arkit["state"] == "playing" and arkit["error"] is None, arkit
    assert arkit["mode"] == "arkit", arkit
    model_channels = {c.lower() for c in arkit["channels"]}
    assert "jawopen" in model_channels, arkit["channels"]
    # Each target whose ARKit name the model drives is matched, whatever its spelling, and moves
    # with the sentence; the visemes and the decoy stay at rest.
    for name, channel in AVATAR_TARGETS.items():
        driven = channel.lower() in model_channels
        assert (name in arkit["matched"]) == driven, (name, arkit["matched"])
        if not driven:
            assert _range(arkit, f"AvatarHead/{name}") == 0, name
    assert _range(arkit, "AvatarHead/jawOpen") > MOVES, arkit["max"]
    for v in VISEMES + (DECOY_TARGET,):
        assert arkit["max"][f"AvatarHead/{v}"] == 0, v
    # A second mesh with the same name (teeth) is driven too, identically.
    for name in TEETH_TARGETS:
        assert arkit["max"][f"AvatarTeeth/{name}"] == arkit["max"][f"AvatarHead/{name}"], arkit["max"]


def test_avatar_blinks_and_rests_at_neutral(seen: dict) -> None:
    """On the long sentence the avatar blinks full blinks (the model's blink layer, on by default);
    with the Blinks box unticked its eyes stay open (at the avatar's neutral)."""
    c = seen["phases"]["controls"]
    for mode in ("auto", "arkit"):
        for name in BLINK_TARGETS:
            assert c[mode]["max"][f"AvatarHead/{name}"] >= BLINK, (mode, name, c[mode]["max"])
            assert c[mode]["min"][f"AvatarHead/{name}"] <= REST, (mode, name, c[mode]["min"])
    off = c["noBlinks"]
    assert off["state"] == "playing" and off["error"] is None, off
    for name in BLINK_TARGETS:
        assert off["max"][f"AvatarHead/{name}"] <= REST, (name, off["max"])
    # Blinks off changes the eyes only: the mouth moves as before.
    assert off["max"]["AvatarHead/jawOpen"] == pytest.approx(c["arkit"]["max"]["AvatarHead/jawOpen"],
                                                             rel=0.02)


def test_intensity_slider_scales_the_speech(seen: dict) -> None:
    c = seen["phases"]["controls"]
    half, full = c["half"], c["arkit"]
    assert half["state"] == "playing" and half["error"] is None, half
    assert half["label"].startswith("0.50"), half["label"]
    for name in ("jawOpen", "mouthFunnel"):
        key = f"AvatarHead/{name}"
        # intensity scales the displacement from neutral: half of it is half as far
        assert half["max"][key] == pytest.approx(0.5 * full["max"][key], rel=0.1, abs=2e-3), key
    # ...and leaves the blinks alone
    for name in BLINK_TARGETS:
        assert half["max"][f"AvatarHead/{name}"] >= BLINK, name


def _speaks(av: dict, keys: list[str]) -> list[str]:
    assert av.get("state") == "playing" and av.get("error") is None, av
    moving = [k for k in keys if _range(av, k) > MOVES]
    assert len(moving) >= 3, av["max"]
    return moving


@pytest.mark.parametrize("kind,extension", [("meshopt", "EXT_meshopt_compression"),
                                            ("draco", "KHR_draco_mesh_compression"),
                                            ("ktx2", "KHR_texture_basisu")])
def test_compressed_avatar_loads_and_speaks(seen: dict, kind: str, extension: str) -> None:
    av = seen["phases"]["avatars"][f"my-avatar-{kind}.glb"]
    assert extension in av.get("extensions", []), av
    main = seen["phases"]["avatar"]
    assert av["mode"] == "visemes" and sorted(av["matched"]) == sorted(main["matched"]), av
    _speaks(av, [f"AvatarHead/{v}" for v in VISEMES])
    for name in BLINK_TARGETS:
        assert av["max"][f"AvatarHead/{name}"] >= BLINK, (name, av["max"])
    assert av["texture"] is not None and av["texture"]["width"] == 64, av["texture"]
    assert av["texture"]["compressed"] == (kind == "ktx2"), av["texture"]


def test_viseme_only_avatar_speaks(seen: dict) -> None:
    av = seen["phases"]["avatars"]["visemes-only.glb"]
    assert av["mode"] == "visemes" and set(av["matched"]) == set(VISEMES), av
    _speaks(av, [f"VisemeHead/{v}" for v in VISEMES])
    assert av["max"][f"VisemeHead/{DECOY_TARGET}"] == 0


def test_vrm0_perfect_sync_avatar_is_driven_through_its_expressions(seen: dict) -> None:
    av = seen["phases"]["avatars"]["perfect-sync-vrm0.vrm"]
    assert "VRM" in av["extensions"], av
    assert av["via"] == "expressions" and av["mode"] == "arkit", av
    # Its ARKit-named groups are driven (the morphs' own names match nothing); its "a" and
    # "blink" presets are not, as perfect sync already drives the mouth and the eyes.
    channels = {c.lower() for c in av["channels"]}
    expected = {n for n in VRM0_GROUPS if n.lower() in channels}
    assert {"JawOpen", "EyeBlinkLeft", "EyeBlinkRight"} <= expected
    assert set(av["matched"]) == expected, av["matched"]
    assert av.get("state") == "playing" and _range(av, "Face/m_jaw") > MOVES, av
    for lid in ("Face/m_blink_l", "Face/m_blink_r"):
        assert av["max"][lid] >= BLINK and av["max"][lid] <= 1.0, (lid, av["max"])
    assert av["max"][f"Face/{VRM0_MORPHS[-1]}"] == 0


def test_vrm1_avatar_speaks_with_its_vowel_and_blink_presets(seen: dict) -> None:
    av = seen["phases"]["avatars"]["vroid-vrm1.vrm"]
    assert "VRMC_vrm" in av["extensions"], av
    assert av["via"] == "expressions" and av["mode"] == "visemes", av
    assert set(av["matched"]) == set(VRM1_PRESETS), av["matched"]
    _speaks(av, [f"Face/{m}" for m in VRM1_MORPHS[:5]])
    assert av["max"]["Face/Fcl_EYE_Close"] >= BLINK, av["max"]
    assert av["max"]["Face/Fcl_HA_Hide"] == 0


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
    assert q["jobsFollowed"] >= 1, q  # the GLB was a 202, polled to its result (the speech is GET /v1/speech)
    assert q["spread"]["a"] > MOVES, q


def test_screenshot_saved(seen: dict) -> None:
    png = ARTIFACTS / "demo.png"
    assert png.exists() and png.stat().st_size > 10_000
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
