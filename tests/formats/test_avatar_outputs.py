"""Avatar channel sets in the GLB (issue 12): one morph target per output channel, by name,
and every such file passes the Khronos glTF-Validator."""

from __future__ import annotations

import json

import numpy as np

from animeme.drive import drive
from animeme.synthesis import synthesize
from animeme.visemes import OCULUS_VISEMES
from animeme_formats.outputs import render
from tests.formats.conftest import validate_glbs

SEGS = [("SIL", 0.0, 0.2), ("M", 0.2, 0.3), ("AA", 0.3, 0.6), ("P", 0.6, 0.7), ("SIL", 0.7, 1.0)]


def _json_length(glb: bytes) -> int:
    return int.from_bytes(glb[12:16], "little")


def _gltf(glb: bytes) -> dict:
    return json.loads(glb[20:20 + _json_length(glb)])


def test_viseme_and_both_glbs_validate_and_carry_the_curves(tmp_path, synthetic_face_model) -> None:
    syn = synthesize(synthetic_face_model, SEGS, fps=30)
    paths = []
    for channels in ("visemes", "both"):
        out = drive(syn, channels=channels, seed=2)
        glb, media = render(out, "syn-face", "glb")
        gltf = _gltf(glb)
        names = gltf["meshes"][0]["extras"]["targetNames"]
        assert names == list(out.channels)
        assert names[-15:] == list(OCULUS_VISEMES)
        # the animation's weights are the driven values, frame by frame
        acc = gltf["accessors"][gltf["animations"][0]["samplers"][0]["output"]]
        assert acc["count"] == out.values.size
        view = gltf["bufferViews"][acc["bufferView"]]
        blob = glb[20 + _json_length(glb) + 8:]
        W = np.frombuffer(blob[view["byteOffset"]:view["byteOffset"] + view["byteLength"]],
                          dtype=np.float32).reshape(out.values.shape)
        np.testing.assert_allclose(W, out.values, atol=1e-6)
        # a viseme target moves the stand-in (viseme_sil is the rest: no shape)
        prim = gltf["meshes"][0]["primitives"][0]
        aa = gltf["accessors"][prim["targets"][names.index("viseme_aa")]["POSITION"]]
        assert max(abs(v) for v in aa["min"] + aa["max"]) > 0.005
        paths.append(tmp_path / f"{channels}.glb")
        paths[-1].write_bytes(glb)
    for report in validate_glbs(paths):
        assert report["errors"] == 0 and report["warnings"] == 0, report

