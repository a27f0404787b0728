"""Outputs: curves JSON, CSV (Live Link Face layout for ARKit models), GLB checked by Khronos."""

from __future__ import annotations

import csv
import dataclasses
import io
import json

import numpy as np
import pygltflib
import pytest

from animeme.errors import InvalidInput
from animeme_formats import format_for_path, read_timings, render, text_to_segments
from animeme_formats.outputs import ARKIT_NAMES, LLF_BLENDSHAPES, is_arkit, timecode
from animeme.synthesis import synthesize

from .conftest import validate_glbs
from .test_timings import AZURE, POLLY, RHUBARB_JSON, RHUBARB_TSV, RHUBARB_XML, TEXTGRID


def _render(syn, model, fmt):
    """``render`` of ``syn`` as synthesised by ``model`` (a rig renamed from the model that
    made it decodes the same weights under its own channel names)."""
    return render(dataclasses.replace(syn, model=model), model.name, fmt)


def _synth(model, text="Don't be afraid", fps=30, engine="cmudict"):
    return synthesize(model, text_to_segments(text, model, engine=engine).segments, fps=fps)


def test_json_is_the_core_document(points_model):
    syn = _synth(points_model)
    body, media = _render(syn, points_model, "curves")
    doc = json.loads(body)
    assert media == "application/json"
    assert doc["model"] == "syn-points" and len(doc["frames"]) == len(syn.times)
    assert len(doc["frames"][0]) == len(points_model.channels)


def test_csv_live_link_face_layout_for_arkit_models(weights_model):
    assert is_arkit(weights_model)
    syn = _synth(weights_model)
    body, media = _render(syn, weights_model, "csv")
    rows = list(csv.reader(io.StringIO(body.decode())))
    assert media.startswith("text/csv")
    assert rows[0][:2] == ["Timecode", "BlendShapeCount"]
    assert rows[0][2:54] == list(LLF_BLENDSHAPES) and len(rows[0]) == 2 + 61
    # as the Live Link Face app records them (its CSV differs from Unreal's enum order here)
    assert rows[0][16:27] == ["JawForward", "JawRight", "JawLeft", "JawOpen", "MouthClose",
                              "MouthFunnel", "MouthPucker", "MouthRight", "MouthLeft",
                              "MouthSmileLeft", "MouthSmileRight"]
    assert rows[0][53:] == ["TongueOut", "HeadYaw", "HeadPitch", "HeadRoll", "LeftEyeYaw",
                            "LeftEyePitch", "LeftEyeRoll", "RightEyeYaw", "RightEyePitch",
                            "RightEyeRoll"]
    assert len(rows) - 1 == len(syn.times)
    assert rows[1][0] == "00:00:00:00.000" and rows[2][0] == "00:00:00:01.000"
    assert all(r[1] == "61" for r in rows[1:])
    jaw = rows[0].index("JawOpen")
    col = list(weights_model.channels).index("jawOpen")
    assert [float(r[jaw]) for r in rows[1:]] == pytest.approx(syn.values[:, col], abs=1e-6)
    assert float(rows[5][rows[0].index("EyeBlinkLeft")]) == 0.0  # not in the model: 0


def test_csv_one_column_per_channel_otherwise(points_model):
    syn = _synth(points_model)
    rows = list(csv.reader(io.StringIO(_render(syn, points_model, "csv")[0].decode())))
    assert rows[0] == ["time", *points_model.channels]
    assert len(rows) - 1 == len(syn.times)
    assert float(rows[-1][0]) == pytest.approx(syn.times[-1], abs=1e-6)


def test_csv_for_a_rig_that_is_not_arkit(weights_model):
    custom = dataclasses.replace(weights_model, channels=("a", "b", "c", "d", "e", "f", "g", "h"))
    assert not is_arkit(custom)
    rows = list(csv.reader(io.StringIO(_render(_synth(weights_model), custom, "csv")[0].decode())))
    assert rows[0] == ["time", "a", "b", "c", "d", "e", "f", "g", "h"]


def test_mediapipe_neutral_channel_keeps_a_model_arkit(weights_model):
    chans = ("_neutral", *weights_model.channels[1:])
    mp = dataclasses.replace(weights_model, channels=chans)
    assert is_arkit(mp)
    syn = _synth(weights_model)
    g = pygltflib.GLTF2.load_from_bytes(_render(syn, mp, "glb")[0])
    neutral = _floats(g, g.meshes[0].primitives[0].targets[0]["POSITION"], (-1, 3))
    assert not neutral.any()  # "_neutral" moves nothing
    header = _render(syn, mp, "csv")[0].decode().splitlines()[0]
    assert "_neutral" not in header


def test_timecode():
    assert timecode(0.0, 60) == "00:00:00:00.000"
    assert timecode(61.5, 60) == "00:01:01:30.000"
    assert timecode(3725 + 1 / 24 + 0.5 / 24, 24) == "01:02:05:01.500"


def test_format_for_path():
    assert format_for_path("out/x.GLB") == "glb" and format_for_path("a.csv") == "csv"
    assert format_for_path("out.json") == "curves"
    with pytest.raises(InvalidInput, match=r"extension must be one of \.json, \.csv, \.glb"):
        format_for_path("x.fbx")
    with pytest.raises(InvalidInput, match="`output` 'fbx' is not one of: curves, csv, glb"):
        render(None, None, "fbx")


def _glb_checks(body: bytes, syn, n_targets: int, names=None):
    g = pygltflib.GLTF2.load_from_bytes(body)
    mesh = g.meshes[0]
    assert len(mesh.primitives[0].targets) == n_targets == len(mesh.extras["targetNames"])
    if names is not None:
        assert mesh.extras["targetNames"] == names
    (anim,) = g.animations
    (ch,) = anim.channels
    assert ch.target.path == "weights" and ch.target.node == 0
    sampler = anim.samplers[ch.sampler]
    assert g.accessors[sampler.input].count == len(syn.times)  # keyframes == frames
    assert g.accessors[sampler.output].count == len(syn.times) * n_targets
    return g


def _floats(g, acc_index, shape):
    """An accessor's floats as glTF defines them: its view (zeros without one), then its
    sparse substitutions (the stand-in's targets)."""
    acc = g.accessors[acc_index]
    width = 3 if acc.type == "VEC3" else 1
    blob = g.binary_blob()

    def read(view_index, dtype, count):
        view = g.bufferViews[view_index]
        return np.frombuffer(blob[view.byteOffset: view.byteOffset + view.byteLength], dtype=dtype,
                             count=count)

    out = (np.zeros(acc.count * width, dtype=np.float32) if acc.bufferView is None else
           read(acc.bufferView, np.float32, acc.count * width).copy()).reshape(acc.count, width)
    if acc.sparse is not None:
        idx = read(acc.sparse.indices.bufferView, np.uint16, acc.sparse.count)
        out[idx] = read(acc.sparse.values.bufferView, np.float32, acc.sparse.count * width).reshape(-1, width)
    return out.reshape(shape)


def test_glbs_pass_the_khronos_validator(tmp_path, points_model, weights_model):
    cases = {}
    syn = _synth(points_model)
    cases["points"] = (points_model, syn, points_model.n_basis + 1)
    cases["arkit"] = (weights_model, _synth(weights_model), len(weights_model.channels))
    # a stored face-mesh topology (here: a fan over the first points) is used as is
    K = len(points_model.channels) // 3
    faces = [[0, i, i + 1] for i in range(1, K - 1)]
    meshed = dataclasses.replace(points_model, meta={**points_model.meta, "mesh_faces": faces})
    cases["mesh_faces"] = (meshed, syn, points_model.n_basis + 1)
    one = synthesize(points_model, [("SIL", 0.0, 0.01)], fps=30)  # a single frame
    cases["one_frame"] = (points_model, one, points_model.n_basis + 1)
    custom = dataclasses.replace(weights_model, channels=tuple(f"rig_{i}" for i in range(
        len(weights_model.channels))))  # a rig that is not ARKit-named
    cases["custom_rig"] = (custom, cases["arkit"][1], len(custom.channels))
    paths = []
    for name, (model, s, n_targets) in cases.items():
        body, media = _render(s, model, "glb")
        assert media == "model/gltf-binary"
        g = _glb_checks(body, s, n_targets)
        if name == "mesh_faces":
            assert g.accessors[g.meshes[0].primitives[0].indices].count == 3 * len(faces)
        (tmp_path / f"{name}.glb").write_bytes(body)
        paths.append(tmp_path / f"{name}.glb")
    for report in validate_glbs(paths):
        assert report["errors"] == 0, report
        assert report["warnings"] == 0, report


def test_arkit_glb_targets_are_arkit_names(weights_model):
    syn = _synth(weights_model)
    g = _glb_checks(_render(syn, weights_model, "glb")[0], syn, len(weights_model.channels),
                    names=list(weights_model.channels))
    assert set(g.meshes[0].extras["targetNames"]) <= set(ARKIT_NAMES)
    out = _floats(g, g.animations[0].samplers[0].output, (len(syn.times), -1))
    assert out == pytest.approx(syn.values.astype(np.float32), abs=1e-6)


def test_point_glb_reproduces_the_decoded_frames(points_model):
    """base + sum_i w_i target_i (the glTF morph equation) == the synthesis' points, in metres."""
    syn = _synth(points_model)
    g = pygltflib.GLTF2.load_from_bytes(_render(syn, points_model, "glb")[0])
    prim = g.meshes[0].primitives[0]
    K = len(points_model.channels) // 3
    base = _floats(g, prim.attributes.POSITION, (K, 3))
    T = np.stack([_floats(g, t["POSITION"], (K, 3)) for t in prim.targets])
    W = _floats(g, g.animations[0].samplers[0].output, (len(syn.times), len(prim.targets)))
    frames = base[None] + np.einsum("tn,nkc->tkc", W, T)
    assert frames.reshape(len(syn.times), -1) * 1000 == pytest.approx(syn.values, abs=1e-3)
    assert base.reshape(-1) * 1000 == pytest.approx(points_model.neutral, abs=1e-3)


@pytest.mark.parametrize("sample", [POLLY, AZURE, TEXTGRID, RHUBARB_JSON, RHUBARB_TSV, RHUBARB_XML])
def test_timing_files_produce_curves(sample, weights_model):
    segs, inventory = read_timings(sample.encode())
    syn = synthesize(weights_model, segs, fps=30, inventory=inventory)
    assert syn.inventory == inventory
    assert len(syn.times) >= int(segs[-1].end * 30) and np.isfinite(syn.values).all()
    doc = json.loads(_render(syn, weights_model, "curves")[0])
    assert doc["inventory"] == inventory and len(doc["frames"]) == len(syn.times)
    assert syn.values.std(axis=0).max() > 1e-3  # the mouth moves
