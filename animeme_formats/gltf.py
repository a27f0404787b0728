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
    A small procedural stand-in face (a domed oval with a mouth slit), one morph target per
    channel named by the channel - ARKit's spelling (``jawOpen``) when the channel is an ARKit
    blendshape - whose displacement moves the stand-in roughly as that blendshape moves a face.
    The animation is the synthesis' channel values, so its ``weights`` channel drives any
    ARKit-rigged avatar whose morph targets carry the same names; with the Oculus visemes
    (``channels: "visemes"`` or ``"both"``) one target per ``viseme_*`` name too, each moving
    the stand-in as a mix of ARKit shapes (``_VISEME_SHAPES``).

Both: ``mesh.extras.targetNames`` lists the target names (the convention three.js, Babylon and
Blender read), the animation has one sampler (LINEAR) with exactly one keyframe per synthesis
frame, and ``asset.extras`` records the model, method, fps and units.
"""

from __future__ import annotations

import functools
from typing import Any

import numpy as np
import pygltflib as gl

from animeme.errors import InvalidInput
from animeme.arkit import arkit_name

_ARRAY_BUFFER = 34962
_ELEMENT_ARRAY_BUFFER = 34963
MM_TO_M = 1e-3


class _Blob:
    """One binary buffer assembled from 4-byte-aligned views."""

    def __init__(self) -> None:
        self.data = bytearray()
        self.views: list[gl.BufferView] = []
        self.accessors: list[gl.Accessor] = []

    def add(self, arr: np.ndarray, acc_type: str, *, target: int | None = None,
            minmax: bool = False) -> int:
        arr = np.ascontiguousarray(arr)
        comp = {np.dtype("float32"): gl.FLOAT, np.dtype("uint32"): gl.UNSIGNED_INT,
                np.dtype("uint16"): gl.UNSIGNED_SHORT}[arr.dtype]
        while len(self.data) % 4:
            self.data.append(0)
        self.views.append(gl.BufferView(buffer=0, byteOffset=len(self.data),
                                        byteLength=arr.nbytes, target=target))
        self.data += arr.tobytes()
        width = {"SCALAR": 1, "VEC3": 3}[acc_type]
        flat = arr.reshape(-1, width)
        acc = gl.Accessor(bufferView=len(self.views) - 1, componentType=comp, count=len(flat),
                          type=acc_type)
        if minmax:
            acc.min = [float(v) for v in flat.min(axis=0)]
            acc.max = [float(v) for v in flat.max(axis=0)]
        self.accessors.append(acc)
        return len(self.accessors) - 1


def to_glb(synthesis: Any, model: Any, extras: dict | None = None) -> bytes:
    """The GLB for ``synthesis`` of ``model`` (see the module docstring for the layout);
    ``extras`` are added to ``asset.extras`` (the render adds the phones)."""
    if model.kind == "points":
        base, targets, names, faces = _point_mesh(model)
        W = np.asarray(synthesis.weights, dtype=np.float64)
        W = np.hstack([W, np.ones((W.shape[0], 1))])  # the "origin" target, always on
        units = "m (model mm x 0.001)"
    elif model.kind == "weights":
        chans = synthesis.channels if synthesis.driven is not None else model.channels
        names = [arkit_name(c) or c for c in chans]
        base, faces, targets = _stand_in_face(tuple(names))
        W = np.asarray(synthesis.values, dtype=np.float64)
        units = "m (stand-in face)"
    else:
        raise InvalidInput(f"model kind {model.kind!r} cannot be written as glTF")
    times = np.asarray(synthesis.times, dtype=np.float32)
    if len(times) != len(W):
        raise InvalidInput("synthesis times and frames differ in length")
    return _assemble(base, faces, targets, names, times, W, {
        "generator": "animeme", "model": model.name, "method": synthesis.method,
        "fps": synthesis.fps, "units": units, "kind": model.kind, **(extras or {}),
    })


def _assemble(base: np.ndarray, faces: np.ndarray, targets: list[np.ndarray], names: list[str],
              times: np.ndarray, W: np.ndarray, extras: dict) -> bytes:
    blob = _Blob()
    pos = blob.add(base.astype(np.float32), "VEC3", target=_ARRAY_BUFFER, minmax=True)
    idx_dtype = np.uint16 if len(base) < 65535 else np.uint32
    ind = blob.add(faces.astype(idx_dtype).reshape(-1), "SCALAR", target=_ELEMENT_ARRAY_BUFFER)
    tgt = [{"POSITION": blob.add(d.astype(np.float32), "VEC3", target=_ARRAY_BUFFER, minmax=True)}
           for d in targets]
    t_in = blob.add(times, "SCALAR", minmax=True)
    w_out = blob.add(W.astype(np.float32).reshape(-1), "SCALAR")
    prim = gl.Primitive(attributes=gl.Attributes(POSITION=pos), indices=ind, targets=tgt,
                        mode=gl.TRIANGLES, material=0)
    mesh = gl.Mesh(name="face", primitives=[prim], weights=[0.0] * len(targets),
                   extras={"targetNames": list(names)})
    anim = gl.Animation(name="speech", samplers=[gl.AnimationSampler(input=t_in, output=w_out,
                                                                     interpolation="LINEAR")],
                        channels=[gl.AnimationChannel(sampler=0, target=gl.AnimationChannelTarget(
                            node=0, path="weights"))])
    doc = gl.GLTF2(
        asset=gl.Asset(version="2.0", generator="animeme", extras=extras),
        scene=0, scenes=[gl.Scene(nodes=[0])], nodes=[gl.Node(name="face", mesh=0)],
        meshes=[mesh], animations=[anim], accessors=blob.accessors, bufferViews=blob.views,
        buffers=[gl.Buffer(byteLength=len(blob.data))],
        materials=[gl.Material(name="skin", doubleSided=True, pbrMetallicRoughness=gl.PbrMetallicRoughness(
            baseColorFactor=[0.85, 0.66, 0.58, 1.0], metallicFactor=0.0, roughnessFactor=0.7))],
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


# ------------------------------------------------------------------------------ stand-in face

_MOUTH_Y = -0.045  # metres below the face centre
_MOUTH_W = 0.026


@functools.lru_cache(maxsize=8)
def _stand_in_face(names: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray, list[np.ndarray]]:
    """A domed oval face 0.15 x 0.21 m with a mouth slit, and one target per name."""
    nx, ny = 25, 33
    xs = np.linspace(-0.075, 0.075, nx)
    ys = np.linspace(-0.105, 0.105, ny)
    # put a grid row exactly on the mouth line so the slit is straight
    ys = np.sort(np.append(ys[np.abs(ys - _MOUTH_Y) > 0.002], _MOUTH_Y))
    ny = len(ys)
    gx, gy = np.meshgrid(xs, ys)
    r2 = (gx / 0.075) ** 2 + (gy / 0.105) ** 2
    gz = 0.04 * np.sqrt(np.clip(1.0 - r2, 0.0, 1.0))
    verts = np.stack([gx, gy, gz], axis=-1).reshape(-1, 3)
    m_row = int(np.argmin(np.abs(ys - _MOUTH_Y)))
    # split the mouth row: the upper lip keeps row m_row, the lower lip gets copies
    slit = [i for i in range(nx) if abs(xs[i]) < _MOUTH_W]
    lower_copy = {i: len(verts) + k for k, i in enumerate(slit)}
    verts = np.vstack([verts, verts[[m_row * nx + i for i in slit]]])
    inside = r2.reshape(-1) <= 1.0
    faces = []
    for j in range(ny - 1):
        for i in range(nx - 1):
            q = [j * nx + i, j * nx + i + 1, (j + 1) * nx + i + 1, (j + 1) * nx + i]
            if j + 1 == m_row:  # the cell row just below the mouth: its top edge is the lower lip (the copies)
                q[2] = lower_copy.get(i + 1, q[2])
                q[3] = lower_copy.get(i, q[3])
            if not all(inside[v] if v < len(inside) else True for v in q):
                continue
            faces += [[q[0], q[1], q[2]], [q[0], q[2], q[3]]]
    faces = np.asarray(faces, dtype=np.int64)
    used = np.unique(faces)
    remap = -np.ones(len(verts), dtype=np.int64)
    remap[used] = np.arange(len(used))
    verts, faces = verts[used], remap[faces]
    lower = np.zeros(len(remap), dtype=bool)
    lower[list(lower_copy.values())] = True
    lower[np.arange(m_row * nx)] = True  # rows below the mouth line
    is_lower = lower[used]
    return verts, faces, [_displacement(n, verts, is_lower) for n in names]


# name -> (anchor x, anchor y, radius, dx, dy, dz) in metres; "L"/"R" = the face's own side (+x = left)
_BUMPS = {
    "mouthClose": (0.0, _MOUTH_Y - 0.004, 0.02, 0.0, 0.006, 0.0),
    "mouthFunnel": (0.0, _MOUTH_Y, 0.025, 0.0, 0.0, 0.012),
    "mouthPucker": (0.0, _MOUTH_Y, 0.022, 0.0, 0.0, 0.015),
    "mouthLeft": (0.0, _MOUTH_Y, 0.03, 0.01, 0.0, 0.0),
    "mouthRight": (0.0, _MOUTH_Y, 0.03, -0.01, 0.0, 0.0),
    "mouthSmileLeft": (_MOUTH_W, _MOUTH_Y, 0.02, 0.006, 0.008, 0.0),
    "mouthSmileRight": (-_MOUTH_W, _MOUTH_Y, 0.02, -0.006, 0.008, 0.0),
    "mouthFrownLeft": (_MOUTH_W, _MOUTH_Y, 0.02, 0.0, -0.007, 0.0),
    "mouthFrownRight": (-_MOUTH_W, _MOUTH_Y, 0.02, 0.0, -0.007, 0.0),
    "mouthDimpleLeft": (_MOUTH_W, _MOUTH_Y, 0.015, 0.004, 0.0, -0.003),
    "mouthDimpleRight": (-_MOUTH_W, _MOUTH_Y, 0.015, -0.004, 0.0, -0.003),
    "mouthStretchLeft": (_MOUTH_W, _MOUTH_Y, 0.02, 0.008, -0.003, 0.0),
    "mouthStretchRight": (-_MOUTH_W, _MOUTH_Y, 0.02, -0.008, -0.003, 0.0),
    "mouthRollLower": (0.0, _MOUTH_Y - 0.006, 0.015, 0.0, 0.003, -0.004),
    "mouthRollUpper": (0.0, _MOUTH_Y + 0.006, 0.015, 0.0, -0.003, -0.004),
    "mouthShrugLower": (0.0, _MOUTH_Y - 0.012, 0.02, 0.0, 0.005, 0.002),
    "mouthShrugUpper": (0.0, _MOUTH_Y + 0.01, 0.02, 0.0, 0.004, 0.002),
    "mouthPressLeft": (0.012, _MOUTH_Y, 0.015, 0.0, 0.0, -0.003),
    "mouthPressRight": (-0.012, _MOUTH_Y, 0.015, 0.0, 0.0, -0.003),
    "mouthLowerDownLeft": (0.01, _MOUTH_Y - 0.006, 0.015, 0.0, -0.006, 0.0),
    "mouthLowerDownRight": (-0.01, _MOUTH_Y - 0.006, 0.015, 0.0, -0.006, 0.0),
    "mouthUpperUpLeft": (0.01, _MOUTH_Y + 0.006, 0.015, 0.0, 0.006, 0.0),
    "mouthUpperUpRight": (-0.01, _MOUTH_Y + 0.006, 0.015, 0.0, 0.006, 0.0),
    "eyeBlinkLeft": (0.03, 0.03, 0.015, 0.0, -0.008, 0.0),
    "eyeBlinkRight": (-0.03, 0.03, 0.015, 0.0, -0.008, 0.0),
    "eyeWideLeft": (0.03, 0.035, 0.015, 0.0, 0.004, 0.0),
    "eyeWideRight": (-0.03, 0.035, 0.015, 0.0, 0.004, 0.0),
    "eyeSquintLeft": (0.03, 0.022, 0.015, 0.0, 0.003, 0.0),
    "eyeSquintRight": (-0.03, 0.022, 0.015, 0.0, 0.003, 0.0),
    "browDownLeft": (0.03, 0.055, 0.02, 0.0, -0.006, 0.0),
    "browDownRight": (-0.03, 0.055, 0.02, 0.0, -0.006, 0.0),
    "browInnerUp": (0.0, 0.055, 0.02, 0.0, 0.007, 0.0),
    "browOuterUpLeft": (0.045, 0.055, 0.02, 0.0, 0.007, 0.0),
    "browOuterUpRight": (-0.045, 0.055, 0.02, 0.0, 0.007, 0.0),
    "cheekPuff": (0.0, -0.03, 0.045, 0.0, 0.0, 0.012),
    "cheekSquintLeft": (0.04, 0.0, 0.02, 0.0, 0.005, 0.0),
    "cheekSquintRight": (-0.04, 0.0, 0.02, 0.0, 0.005, 0.0),
    "noseSneerLeft": (0.01, 0.0, 0.012, 0.0, 0.004, 0.0),
    "noseSneerRight": (-0.01, 0.0, 0.012, 0.0, 0.004, 0.0),
    "tongueOut": (0.0, _MOUTH_Y - 0.004, 0.012, 0.0, -0.004, 0.012),
}
# Oculus/Meta visemes on the stand-in, as mixes of its ARKit shapes (viseme_sil: no shape)
_VISEME_SHAPES = {
    "viseme_sil": {}, "viseme_PP": {"mouthClose": 1.0, "mouthPressLeft": 0.5, "mouthPressRight": 0.5},
    "viseme_FF": {"jawOpen": 0.1, "mouthRollLower": 1.0, "mouthUpperUpLeft": 0.3, "mouthUpperUpRight": 0.3},
    "viseme_TH": {"jawOpen": 0.2, "tongueOut": 0.6},
    "viseme_DD": {"jawOpen": 0.25, "mouthStretchLeft": 0.3, "mouthStretchRight": 0.3},
    "viseme_kk": {"jawOpen": 0.3, "mouthStretchLeft": 0.2, "mouthStretchRight": 0.2},
    "viseme_CH": {"jawOpen": 0.2, "mouthFunnel": 0.6},
    "viseme_SS": {"jawOpen": 0.1, "mouthSmileLeft": 0.4, "mouthSmileRight": 0.4},
    "viseme_nn": {"jawOpen": 0.2, "mouthClose": 0.2},
    "viseme_RR": {"jawOpen": 0.2, "mouthPucker": 0.5, "mouthFunnel": 0.3},
    "viseme_aa": {"jawOpen": 0.8},
    "viseme_E": {"jawOpen": 0.4, "mouthStretchLeft": 0.5, "mouthStretchRight": 0.5},
    "viseme_I": {"jawOpen": 0.25, "mouthSmileLeft": 0.6, "mouthSmileRight": 0.6},
    "viseme_O": {"jawOpen": 0.5, "mouthFunnel": 0.8},
    "viseme_U": {"jawOpen": 0.15, "mouthPucker": 1.0},
}
_EYE_LOOK = {"Up": (0.0, 0.002), "Down": (0.0, -0.002), "In": (-1.0, 0.0), "Out": (1.0, 0.0)}


def _bump(v: np.ndarray, ax: float, ay: float, r: float, d: tuple[float, float, float]) -> np.ndarray:
    w = np.exp(-((v[:, 0] - ax) ** 2 + (v[:, 1] - ay) ** 2) / (2 * r * r))
    return w[:, None] * np.asarray(d)[None, :]


def _displacement(name: str, v: np.ndarray, is_lower: np.ndarray) -> np.ndarray:
    """The stand-in's displacement for one target (jaw targets move everything below the mouth)."""
    # the jaw carries the lower lip and chin fully, the sides of the face less
    if name.startswith("_"):  # MediaPipe's "_neutral" score: no shape of its own
        return np.zeros_like(v)
    below = is_lower.astype(float) * (1.0 - 0.7 * np.clip(np.abs(v[:, 0]) / 0.075, 0.0, 1.0) ** 2)
    jaw = {"jawOpen": (0.0, -0.025, -0.004), "jawForward": (0.0, 0.0, 0.008),
           "jawLeft": (0.008, 0.0, 0.0), "jawRight": (-0.008, 0.0, 0.0)}
    if name in jaw:
        return below[:, None] * np.asarray(jaw[name])[None, :]
    if name in _BUMPS:
        ax, ay, r, *d = _BUMPS[name]
        out = _bump(v, ax, ay, r, tuple(d))
        if name.startswith("mouthLower") or name == "mouthShrugLower":
            out *= is_lower[:, None]
        if name.startswith("mouthUpper") or name == "mouthShrugUpper":
            out *= ~is_lower[:, None]
        return out
    if name in _VISEME_SHAPES:
        return sum((w * _displacement(n, v, is_lower) for n, w in _VISEME_SHAPES[name].items()),
                   np.zeros_like(v))
    if name.startswith("eyeLook"):
        for key, (dx, dy) in _EYE_LOOK.items():
            side = 1.0 if name.endswith("Left") else -1.0
            if name[7:].startswith(key):
                return _bump(v, 0.03 * side, 0.03, 0.01, (0.002 * dx * side, dy, 0.0))
    # a channel that is not an ARKit blendshape: a small forward bump at the mouth, so the
    # target is visible and distinct
    k = sum(map(ord, name)) % 7
    return _bump(v, (k - 3) * 0.008, _MOUTH_Y, 0.012, (0.0, 0.0, 0.004))
