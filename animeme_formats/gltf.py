"""Synthesis -> glTF 2.0 binary (GLB): a face mesh with morph targets and one weights animation.

Point models (landmarks in mm)
    The mesh's vertices are the model's K points, in metres (glTF's unit), axes as the face frame
    (x right, y up, z out of the face). The base shape is the neutral face ``model.neutral``.
    Target ``i`` (named ``basis<i>``) is basis row ``B[i]`` reshaped to (K, 3). The basis weights
    are coordinates about the model's origin ``x0`` (the mean face), not about the neutral face,
    so one more target, ``origin``, holds ``x0 - neutral``: it is 0 in ``mesh.weights`` (the mesh
    at rest shows the neutral face) and 1 in every keyframe, which makes each animated frame
    exactly ``x0 + B^T w_t`` = the synthesis' decoded points. Triangles come from
    ``model.meta["mesh_faces"]`` when the capture stored MediaPipe's face-mesh triangles (indices
    into the landmark list), else from a Delaunay triangulation of the frontal (x, y) projection.
Weight models
    A small stand-in head (``animeme_formats.stand_in``: lips, a mouth, eyes with lids; one
    primitive per part, targets stored sparse, made once per channel list), one morph target per
    channel named by the channel - ARKit's spelling (``jawOpen``) when the channel is an ARKit
    blendshape - whose displacement moves the stand-in roughly as that blendshape moves a face.
    The animation is the synthesis' channel values, so its ``weights`` channel drives any
    ARKit-rigged avatar whose morph targets carry the same names; with the Oculus visemes
    (``channels: "visemes"`` or ``"both"``) one target per ``viseme_*`` name too, each moving
    the stand-in as a mix of ARKit shapes (``_VISEME_SHAPES``).

Both: ``mesh.extras.targetNames`` lists the target names (the convention three.js, Babylon and
Blender read; a points model's ``mesh.extras.targetLabels`` says in words what each moves), the animation has one sampler (LINEAR) with exactly one keyframe per synthesis
frame, and ``asset.extras`` records the model, method, fps and units.
"""

from __future__ import annotations

import functools
from typing import Any

import numpy as np
import pygltflib as gl

from animeme.errors import InvalidInput
from animeme.arkit import arkit_name
from animeme_formats.stand_in import MATERIALS, Part, stand_in_face

_ARRAY_BUFFER = 34962
_ELEMENT_ARRAY_BUFFER = 34963
MM_TO_M = 1e-3


SPARSE_BELOW_M = 2e-5   # a stand-in target's displacement under 20 um is stored as none


class _Blob:
    """One binary buffer assembled from 4-byte-aligned views."""

    def __init__(self) -> None:
        self.data = bytearray()
        self.views: list[gl.BufferView] = []
        self.accessors: list[gl.Accessor] = []

    def view(self, arr: np.ndarray, target: int | None = None) -> int:
        while len(self.data) % 4:
            self.data.append(0)
        self.views.append(gl.BufferView(buffer=0, byteOffset=len(self.data),
                                        byteLength=arr.nbytes, target=target))
        self.data += arr.tobytes()
        return len(self.views) - 1

    def add(self, arr: np.ndarray, acc_type: str, *, target: int | None = None,
            minmax: bool = False) -> int:
        arr = np.ascontiguousarray(arr)
        comp = {np.dtype("float32"): gl.FLOAT, np.dtype("uint32"): gl.UNSIGNED_INT,
                np.dtype("uint16"): gl.UNSIGNED_SHORT}[arr.dtype]
        width = {"SCALAR": 1, "VEC3": 3}[acc_type]
        flat = arr.reshape(-1, width)
        acc = gl.Accessor(bufferView=self.view(arr, target), componentType=comp,
                          count=len(flat), type=acc_type)
        if minmax:
            acc.min = [float(v) for v in flat.min(axis=0)]
            acc.max = [float(v) for v in flat.max(axis=0)]
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def add_sparse_targets(self, sparse: tuple, count: int) -> list[int]:
        """One part's morph-target accessors, from ``_sparse_parts``: a sparse accessor over
        zeros per target that moves the part (their indices in one view, their values in
        another), one shared all-zero accessor for the targets that leave it where it is."""
        moving = [e for e in sparse if e is not None]
        views = [self.view(np.concatenate([e[k] for e in moving])) for k in (0, 1)] if moving else []
        zero, out, offsets = None, [], [0, 0]
        for e in sparse:
            if e is None:
                if zero is None:
                    self.accessors.append(gl.Accessor(componentType=gl.FLOAT, count=count, type="VEC3",
                                                      byteOffset=None, min=[0.0] * 3, max=[0.0] * 3))
                    zero = len(self.accessors) - 1
                out.append(zero)
                continue
            idx, vals, lo, hi = e
            self.accessors.append(gl.Accessor(
                componentType=gl.FLOAT, count=count, type="VEC3", byteOffset=None, min=lo, max=hi,
                sparse=gl.Sparse(count=len(idx), indices=gl.AccessorSparseIndices(
                    bufferView=views[0], byteOffset=offsets[0], componentType=gl.UNSIGNED_SHORT),
                    values=gl.AccessorSparseValues(bufferView=views[1], byteOffset=offsets[1]))))
            offsets[0] += idx.nbytes
            offsets[1] += vals.nbytes
            out.append(len(self.accessors) - 1)
        return out


@functools.lru_cache(maxsize=8)
def _sparse_parts(names: tuple[str, ...]) -> tuple[tuple, ...]:
    """Per stand-in part, per target: None (it does not move the part) or the vertices it
    moves by ``SPARSE_BELOW_M`` or more, their float32 displacements and the min/max of the
    whole (zero-filled) target. Made once per channel list: a GLB per request only copies it."""
    out = []
    for part in stand_in_face(names):
        row = []
        for d in part.targets:
            d = d.astype(np.float32)
            moved = np.flatnonzero(np.abs(d).max(axis=1) >= SPARSE_BELOW_M)
            if not len(moved):
                row.append(None)
                continue
            kept = np.zeros_like(d)
            kept[moved] = d[moved]
            row.append((moved.astype(np.uint16), np.ascontiguousarray(d[moved]),
                        [float(v) for v in kept.min(axis=0)], [float(v) for v in kept.max(axis=0)]))
        out.append(tuple(row))
    return tuple(out)


def to_glb(synthesis: Any, model: Any, extras: dict | None = None) -> bytes:
    """The GLB for ``synthesis`` of ``model`` (see the module docstring for the layout);
    ``extras`` are added to ``asset.extras`` (the render adds the phones)."""
    if model.kind == "points":
        base, targets, names, faces = _point_mesh(model)
        parts = [Part("face", base, None, faces, 0, tuple(targets))]
        labels = _point_labels(model)
        W = np.asarray(synthesis.weights, dtype=np.float64)
        W = np.hstack([W, np.ones((W.shape[0], 1))])  # the "origin" target, always on
        units = "m (model mm x 0.001)"
    elif model.kind == "weights":
        chans = synthesis.channels if synthesis.driven is not None else model.channels
        names = [arkit_name(c) or c for c in chans]
        parts = list(stand_in_face(tuple(names)))
        labels = None
        W = np.asarray(synthesis.values, dtype=np.float64)
        units = "m (stand-in face)"
    else:
        raise InvalidInput(f"model kind {model.kind!r} cannot be written as glTF")
    times = np.asarray(synthesis.times, dtype=np.float32)
    if len(times) != len(W):
        raise InvalidInput("synthesis times and frames differ in length")
    return _assemble(parts, names, labels, times, W, {
        "generator": "animeme", "model": model.name, "method": synthesis.method,
        "fps": synthesis.fps, "units": units, "kind": model.kind, **(extras or {}),
    })


def _primitive(blob: _Blob, part: Part, sparse: tuple | None) -> gl.Primitive:
    """One part: dense targets for a points model's face (every basis vector moves most
    points), sparse ones for the stand-in's parts (normals given: it is shaded smooth)."""
    attrs = gl.Attributes(POSITION=blob.add(part.P.astype(np.float32), "VEC3",
                                            target=_ARRAY_BUFFER, minmax=True))
    if part.N is not None:
        attrs.NORMAL = blob.add(part.N.astype(np.float32), "VEC3", target=_ARRAY_BUFFER)
        tgt = [{"POSITION": i} for i in blob.add_sparse_targets(sparse, len(part.P))]
    else:
        tgt = [{"POSITION": blob.add(d.astype(np.float32), "VEC3", target=_ARRAY_BUFFER,
                                     minmax=True)} for d in part.targets]
    idx_dtype = np.uint16 if len(part.P) < 65535 else np.uint32
    ind = blob.add(part.F.astype(idx_dtype).reshape(-1), "SCALAR", target=_ELEMENT_ARRAY_BUFFER)
    return gl.Primitive(attributes=attrs, indices=ind, targets=tgt, mode=gl.TRIANGLES,
                        material=part.material)


def _assemble(parts: list[Part], names: list[str], labels: list[str] | None,
              times: np.ndarray, W: np.ndarray, extras: dict) -> bytes:
    blob = _Blob()
    sparse = _sparse_parts(tuple(names)) if parts[0].N is not None else [None] * len(parts)
    prims = [_primitive(blob, p, sp) for p, sp in zip(parts, sparse)]
    t_in = blob.add(times, "SCALAR", minmax=True)
    w_out = blob.add(W.astype(np.float32).reshape(-1), "SCALAR")
    mesh = gl.Mesh(name="face", primitives=prims, weights=[0.0] * len(names),
                   extras={"targetNames": list(names)} | ({"targetLabels": labels} if labels else {}))
    anim = gl.Animation(name="speech", samplers=[gl.AnimationSampler(input=t_in, output=w_out,
                                                                     interpolation="LINEAR")],
                        channels=[gl.AnimationChannel(sampler=0, target=gl.AnimationChannelTarget(
                            node=0, path="weights"))])
    materials = [gl.Material(name=n, doubleSided=True, pbrMetallicRoughness=gl.PbrMetallicRoughness(
        baseColorFactor=list(c), metallicFactor=0.0, roughnessFactor=0.7))
        for n, c in MATERIALS[:1 + max(p.material for p in parts)]]
    doc = gl.GLTF2(
        asset=gl.Asset(version="2.0", generator="animeme", extras=extras),
        scene=0, scenes=[gl.Scene(nodes=[0])], nodes=[gl.Node(name="face", mesh=0)],
        meshes=[mesh], animations=[anim], accessors=blob.accessors, bufferViews=blob.views,
        buffers=[gl.Buffer(byteLength=len(blob.data))], materials=materials,
    )
    doc.set_binary_blob(bytes(blob.data))
    return b"".join(doc.save_to_bytes())


# ------------------------------------------------------------------------------ point models


def _point_mesh(model: Any) -> tuple[np.ndarray, list[np.ndarray], list[str], np.ndarray]:
    C = len(model.channels)
    if C % 3:
        raise InvalidInput(f"point model {model.name!r} has {C} channels, not a multiple of 3")
    K = C // 3
    neutral = np.asarray(model.neutral, dtype=np.float64).reshape(K, 3) * MM_TO_M
    targets = [np.asarray(b, dtype=np.float64).reshape(K, 3) * MM_TO_M for b in model.B]
    origin = (np.asarray(model.x0, dtype=np.float64) - np.asarray(model.neutral)).reshape(K, 3)
    targets.append(origin * MM_TO_M)
    names = [f"basis{i}" for i in range(len(model.B))] + ["origin"]
    return neutral, targets, names, _faces(model, neutral)


def _point_labels(model: Any) -> list[str] | None:
    """Words for the targets (``jaw open/close``, ``lip corners in/out``...: what each basis
    vector moves most, ``animeme.basis_names``), when the model knows its lips."""
    meta = model.meta or {}
    if not meta.get("lip_points") or not meta.get("closure_pair"):
        return None
    from animeme.basis_names import basis_labels

    return [*basis_labels(model.neutral, model.B, meta["lip_points"], meta["closure_pair"]),
            "mean face"]


def _faces(model: Any, pts: np.ndarray) -> np.ndarray:
    """Triangles: the capture's face-mesh topology if stored, else Delaunay of (x, y)."""
    stored = (model.meta or {}).get("mesh_faces")
    if stored is not None:
        faces = np.asarray(stored, dtype=np.int64).reshape(-1, 3)
        if faces.size and (faces.min() < 0 or faces.max() >= len(pts)):
            raise InvalidInput(f"model {model.name!r}: meta.mesh_faces indexes beyond its {len(pts)} points")
        return faces
    from scipy.spatial import Delaunay

    tri = Delaunay(pts[:, :2])
    faces = tri.simplices.astype(np.int64)
    # Delaunay winds triangles either way; make them face +z (out of the face).
    a, b, c = pts[faces[:, 0], :2], pts[faces[:, 1], :2], pts[faces[:, 2], :2]
    cross = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
    faces[cross < 0] = faces[cross < 0][:, [0, 2, 1]]
    return faces[np.abs(cross) > 1e-12]
