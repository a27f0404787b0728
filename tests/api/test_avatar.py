"""POST /v1/synthesize with the avatar options (issue 12): blinks, seed, intensity, channels.

The ARKit built-in here is the SYNTHETIC virtual speaker with an upper face and its avatar
layer (tests/conftest.py ``synthetic_face_model``), so blinks are on by default.
"""

from __future__ import annotations

import csv
import io
import json
import re
import shutil

import pytest
from fastapi.testclient import TestClient

from animeme.visemes import OCULUS_VISEMES
from service.app import create_app
from tests.api.conftest import make_settings, phonemes, wait_job


@pytest.fixture(scope="module")
def face_dir(tmp_path_factory, builtin_dir, synthetic_face_model):
    from dataclasses import replace

    from model_store.format import save_model

    d = tmp_path_factory.mktemp("face-builtin")
    shutil.copy(builtin_dir / "grid-s1.h5", d / "grid-s1.h5")
    save_model(replace(synthetic_face_model, name="grid-s1-arkit"), d / "grid-s1-arkit.h5")
    return d


@pytest.fixture
def fc(tmp_path, face_dir):
    with TestClient(create_app(make_settings(tmp_path, face_dir), inprocess_workers=1)) as c:
        yield c


def _post(c: TestClient, **kw):
    body = {"phonemes": phonemes(6.0), "model": "grid-s1-arkit"} | kw
    return c.post("/v1/synthesize", json=body)


def test_defaults_are_neutral_relative_with_seeded_blinks(fc) -> None:
    r = _post(fc)
    assert r.status_code == 200, r.text
    doc = r.json()
    assert doc["drive"]["seed"] == 0 and doc["drive"]["intensity"] == 1.0
    assert doc["drive"]["channel_set"] == "model" and doc["drive"]["blinks"]
    lid = [f[doc["channels"].index("eyeBlinkLeft")] for f in doc["frames"]]
    assert max(lid) >= 0.8
    brow = [f[doc["channels"].index("browInnerUp")] for f in doc["frames"]]
    assert set(brow) == {0.0}
    lids = [doc["channels"].index(c) for c in ("eyeBlinkLeft", "eyeBlinkRight")]
    assert max(v for j, v in enumerate(doc["frames"][0]) if j not in lids) <= 0.05   # rest
    again = _post(fc).json()
    assert again["frames"] == doc["frames"]                          # same request, same blinks
    other = _post(fc, seed=12345).json()
    assert other["drive"]["blinks"] != doc["drive"]["blinks"]
    off = _post(fc, blinks=False).json()
    assert off["drive"]["blinks"] == [] and max(f[off["channels"].index("eyeBlinkLeft")]
                                                for f in off["frames"]) == 0.0


def test_the_queued_job_gives_the_inline_result(fc) -> None:
    body = {"seed": 99, "intensity": 1.5, "channels": "both"}
    inline = _post(fc, **body).json()
    r = _post(fc, wait_s=0, **body)
    assert r.status_code == 202, r.text
    done = wait_job(fc, r.json()["id"])
    assert done["status"] == "succeeded", done
    assert fc.get(done["result_url"]).json() == inline


def test_visemes_in_curves_csv_and_glb(fc) -> None:
    doc = _post(fc, channels="visemes").json()
    assert doc["channels"] == list(OCULUS_VISEMES)
    assert all(abs(sum(f) - 1.0) < 1e-4 for f in doc["frames"])
    rows = list(csv.reader(io.StringIO(_post(fc, channels="visemes", output="csv").text)))
    assert rows[0] == ["time", *OCULUS_VISEMES] and len(rows) == 1 + len(doc["frames"])
    both = list(csv.reader(io.StringIO(_post(fc, channels="both", output="csv").text)))
    assert both[0][:3] == ["Timecode", "BlendShapeCount", "EyeBlinkLeft"]
    assert both[0][-15:] == list(OCULUS_VISEMES) and len(both[0]) == 2 + 61 + 15
    glb = _post(fc, channels="both", output="glb").content
    n = int.from_bytes(glb[12:16], "little")
    gltf = json.loads(glb[20:20 + n])
    names = gltf["meshes"][0]["extras"]["targetNames"]
    assert names[-15:] == list(OCULUS_VISEMES) and names[0] == "jawOpen"
    assert len(gltf["meshes"][0]["primitives"][0]["targets"]) == len(names)


def test_bad_options_fail_before_any_job_is_queued(fc) -> None:
    r = _post(fc, wait_s=0, blinks=True, model="grid-s1")
    assert r.status_code == 422 and "x-animeme-job" not in r.headers, r.text


@pytest.mark.parametrize("extra, pattern", [
    ({"seed": -1}, r"`seed`"), ({"seed": 2**31}, r"`seed`"), ({"seed": 1.5}, r"`seed`"),
    ({"intensity": 2.5}, r"`intensity`"), ({"intensity": -1}, r"`intensity`"),
    ({"intensity": "1"}, r"`intensity`"), ({"channels": "all"}, r"`channels`.*'model', 'visemes'"),
    ({"blinks": "yes"}, r"`blinks`"), ({"blinks": 1}, r"`blinks`"),
    ({"blinks": True, "model": "grid-s1"}, r"`blinks`: model 'grid-s1' is a points model"),
    ({"channels": "visemes", "model": "grid-s1"}, r"`channels` 'visemes' needs a weights"),
])
def test_bad_options_are_422_naming_the_field(fc, extra, pattern) -> None:
    r = _post(fc, **extra)
    assert r.status_code == 422, r.text
    assert re.search(pattern, r.json()["error"]["message"]), r.json()
