"""A small ARKit-named test head (issue 24), built here with pygltflib: no third-party asset.

A Ready Player Me avatar carries the 52 ARKit targets and the 15 Oculus visemes; this head has
the ones the mouth and eyes show, authored to ARKit's semantics so a lip gap can be measured
on the mesh: a skin-coloured head, two eyes with lids (``eyeBlinkLeft/Right`` close them), an
upper and a lower lip that touch at rest. ``jawOpen`` 1 drops the lower lip (and chin) by
``JAW_M`` (30 mm); ``mouthClose`` raises the lower lip by the same, so the lips meet when
mouthClose equals jawOpen (ARKit's definition); mouthLowerDown / mouthUpperUp part the lips,
mouthFunnel rounds them forward and parts them a little, mouthPucker pushes them forward closed, mouthStretch widens them. Units: metres, +y up,
facing +z.

``lip_gap(weights)`` is the gap between the lips' centres for a (T, targets) array of
influences, by the same linear blend three.js draws (base + sum of influence x target).
"""

from __future__ import annotations

import numpy as np
import pygltflib as g

JAW_M = 0.03
LIP_PART_M = 0.012
MOUTH_TARGETS = ("jawOpen", "mouthClose", "mouthFunnel", "mouthPucker", "mouthLowerDownLeft",
                 "mouthLowerDownRight", "mouthUpperUpLeft", "mouthUpperUpRight",
                 "mouthStretchLeft", "mouthStretchRight", "mouthSmileLeft", "mouthSmileRight")
VISEMES = ("viseme_sil", "viseme_PP", "viseme_FF", "viseme_TH", "viseme_DD", "viseme_kk",
           "viseme_CH", "viseme_SS", "viseme_nn", "viseme_RR", "viseme_aa", "viseme_E",
           "viseme_I", "viseme_O", "viseme_U")
# Per viseme: (jaw opening share, rounding share) of the lower lip's travel.
_VISEME_SHAPE = {"sil": (0, 0), "PP": (0, 0), "FF": (0.1, 0), "TH": (0.25, 0), "DD": (0.3, 0),
                 "kk": (0.35, 0), "CH": (0.25, 0.4), "SS": (0.15, 0), "nn": (0.25, 0),
                 "RR": (0.3, 0.5), "aa": (0.9, 0), "E": (0.5, 0), "I": (0.3, 0), "O": (0.6, 0.8),
                 "U": (0.3, 1.0)}


def _sphere(r: tuple[float, float, float], c: tuple[float, float, float], n: int = 16):
    """(V, 3) positions, (V, 3) normals and (F, 3) triangles of an ellipsoid."""
    th, ph = np.meshgrid(np.linspace(0, np.pi, n + 1), np.linspace(0, 2 * np.pi, 2 * n + 1), indexing="ij")
    u = np.stack([np.sin(th) * np.sin(ph), np.cos(th), np.sin(th) * np.cos(ph)], -1).reshape(-1, 3)
    P = u * np.array(r) + np.array(c)
    idx = np.arange((n + 1) * (2 * n + 1)).reshape(n + 1, 2 * n + 1)
    a, b, c2, d = idx[:-1, :-1], idx[1:, :-1], idx[1:, 1:], idx[:-1, 1:]
    F = np.concatenate([np.stack([a, b, c2], -1).reshape(-1, 3), np.stack([a, c2, d], -1).reshape(-1, 3)])
    return P, u, F


def _lip(upper: bool):
    """A lip: a flattened half-ellipsoid bar 50 mm wide, open along its inner edge at y = 0
    (one surface: folding a whole ellipsoid made two coincident ones, striped on screen)."""
    from animeme_formats.stand_in import ellipsoid

    P, N, F = ellipsoid((0.025, 0.006, 0.008), (0.0, 0.0, 0.0), 6, top=True)
    if not upper:
        P[:, 1] *= -1
        N[:, 1] *= -1
    P[:, 2] += 0.0 - 0.004 * (P[:, 0] / 0.025) ** 2           # follows the face's curve
    return P, N, F


def _lip_targets(P: np.ndarray, upper: bool) -> dict[str, np.ndarray]:
    """The lip's displacement per target (metres)."""
    x = P[:, 0] / 0.025
    centre = np.exp(-2.0 * x * x)
    left, right = np.clip(x, 0, None) ** 0.5, np.clip(-x, 0, None) ** 0.5   # avatar's left is +x
    d = {n: np.zeros_like(P) for n in (*MOUTH_TARGETS, *VISEMES)}
    sgn = 1.0 if upper else -1.0
    if not upper:
        d["jawOpen"][:, 1] = -JAW_M * (0.6 + 0.4 * centre)
        d["mouthClose"][:, 1] = JAW_M * (0.6 + 0.4 * centre)
        d["mouthLowerDownLeft"][:, 1] = -LIP_PART_M * centre * (0.5 + left)
        d["mouthLowerDownRight"][:, 1] = -LIP_PART_M * centre * (0.5 + right)
    else:
        d["mouthUpperUpLeft"][:, 1] = LIP_PART_M * centre * (0.5 + left)
        d["mouthUpperUpRight"][:, 1] = LIP_PART_M * centre * (0.5 + right)
    for name, k in (("mouthFunnel", 1.0), ("mouthPucker", 0.6)):   # forward and narrower
        d[name][:, 2] = 0.012 * k
        d[name][:, 0] = -0.35 * k * P[:, 0]
    d["mouthFunnel"][:, 1] = sgn * 0.004 * centre             # a funnel parts the lips; a pucker not
    d["mouthStretchLeft"][:, 0] = 0.008 * left
    d["mouthStretchRight"][:, 0] = -0.008 * right
    d["mouthSmileLeft"][:, 1] = 0.006 * left ** 2
    d["mouthSmileRight"][:, 1] = 0.006 * right ** 2
    for v, (jaw, rnd) in _VISEME_SHAPE.items():
        t = d[f"viseme_{v}"]
        if not upper:
            t[:, 1] = -0.8 * JAW_M * jaw * (0.6 + 0.4 * centre)
        t[:, 2] = 0.012 * rnd
        t[:, 0] = -0.35 * rnd * P[:, 0]
    return d


class _Blob:
    def __init__(self) -> None:
        self.data, self.views, self.accessors = bytearray(), [], []

    def add(self, a: np.ndarray, kind: str, ctype: int, target: int | None, minmax: bool = False) -> int:
        while len(self.data) % 4:
            self.data += b"\0"
        raw = a.tobytes()
        self.views.append(g.BufferView(buffer=0, byteOffset=len(self.data), byteLength=len(raw), target=target))
        self.data += raw
        acc = g.Accessor(bufferView=len(self.views) - 1, componentType=ctype, count=len(a), type=kind)
        if minmax:
            acc.min, acc.max = a.min(axis=0).tolist(), a.max(axis=0).tolist()
        self.accessors.append(acc)
        return len(self.accessors) - 1


def _mesh(blob: _Blob, P, N, F, material: int, targets: dict[str, np.ndarray] | None):
    attrs = g.Attributes(POSITION=blob.add(P.astype(np.float32), g.VEC3, g.FLOAT, g.ARRAY_BUFFER, True),
                         NORMAL=blob.add(N.astype(np.float32), g.VEC3, g.FLOAT, g.ARRAY_BUFFER))
    prim = g.Primitive(attributes=attrs, material=material,
                       indices=blob.add(F.astype(np.uint16).reshape(-1), g.SCALAR, g.UNSIGNED_SHORT,
                                        g.ELEMENT_ARRAY_BUFFER))
    names = list(targets or {})
    if names:
        prim.targets = [{"POSITION": blob.add(targets[n].astype(np.float32), g.VEC3, g.FLOAT, None, True)}
                        for n in names]
    return g.Mesh(primitives=[prim], weights=[0.0] * len(names) or None,
                  extras={"targetNames": names} if names else {})


def head_parts() -> list[tuple[str, np.ndarray, np.ndarray, np.ndarray, int, dict | None, tuple]]:
    """(name, P, N, F, material, targets, translation) of every part."""
    head = _sphere((0.075, 0.1, 0.085), (0.0, 0.0, 0.0), 20)
    parts = [("Head", *head, 0, None, (0.0, 0.0, -0.085))]
    inside = _sphere((0.018, 0.0055, 0.002), (0.0, 0.0, 0.0), 10)
    parts.append(("MouthInside", *inside, 3, None, (0.0, -0.047, -0.008)))   # dark, behind the lips
    for upper in (True, False):
        P, N, F = _lip(upper)
        parts.append(("UpperLip" if upper else "LowerLip", P, N, F, 1, _lip_targets(P, upper),
                      (0.0, -0.045, 0.0)))
    for side, sx in (("Left", 1.0), ("Right", -1.0)):
        eye = _sphere((0.013, 0.013, 0.013), (0.0, 0.0, 0.0), 10)
        parts.append((f"Eye{side}", *eye, 2, None, (0.03 * sx, 0.025, -0.006)))
        pupil = _sphere((0.006, 0.006, 0.003), (0.0, 0.0, 0.0), 8)
        parts.append((f"Pupil{side}", *pupil, 3, None, (0.03 * sx, 0.025, 0.0065)))
        P, N, F = _sphere((0.0145, 0.0145, 0.0145), (0.0, 0.0, 0.0), 10)
        closed = P[:, 1].copy()                              # closed: a ball over the eye
        P[:, 1] = 0.0145 * 0.85 + 0.15 * np.abs(closed)      # open: folded into a cap on top
        lid = {f"eyeBlink{side}": np.stack([np.zeros_like(closed), closed - P[:, 1],
                                            np.zeros_like(closed)], axis=1)}
        parts.append((f"Lid{side}", P, N, F, 0, lid, (0.03 * sx, 0.025, -0.006)))
    return parts


def arkit_head_glb() -> bytes:
    """The head as a GLB (no animation: the demo page drives it by target name)."""
    blob = _Blob()
    colours = [(0.88, 0.7, 0.6, 1.0), (0.72, 0.33, 0.35, 1.0), (0.97, 0.97, 0.97, 1.0), (0.08, 0.1, 0.15, 1.0)]
    materials = [g.Material(pbrMetallicRoughness=g.PbrMetallicRoughness(baseColorFactor=list(c),
                 metallicFactor=0.0, roughnessFactor=0.6), doubleSided=True) for c in colours]
    meshes, nodes = [], []
    for name, P, N, F, mat, targets, t in head_parts():
        meshes.append(_mesh(blob, P, N, F, mat, targets))
        nodes.append(g.Node(mesh=len(meshes) - 1, name=name, translation=list(t)))
    gltf = g.GLTF2(asset=g.Asset(version="2.0", generator="animeme tests/demo arkit_head"), scene=0,
                   scenes=[g.Scene(nodes=list(range(len(nodes))))], nodes=nodes, meshes=meshes,
                   accessors=blob.accessors, bufferViews=blob.views,
                   buffers=[g.Buffer(byteLength=len(blob.data))], materials=materials)
    gltf.set_binary_blob(bytes(blob.data))
    return b"".join(gltf.save_to_bytes())


def lip_gap(channels: list[str], frames: np.ndarray) -> np.ndarray:
    """(T,) gap in metres between the lips' centres (negative: pressed together) for curves
    with these channel names, drawn as three.js draws morph targets."""
    parts = {p[0]: p for p in head_parts()}
    col = {c: j for j, c in enumerate(channels)}
    out = []
    for key in ("UpperLip", "LowerLip"):
        _, P, _, _, _, targets, _ = parts[key]
        mid = np.abs(P[:, 0]) < 0.004
        inner = mid & (np.abs(P[:, 1]) < 1e-3)               # the inner edge, at y = 0
        y = np.tile(P[inner, 1], (len(frames), 1))
        for name, d in targets.items():
            if name in col:
                y += np.asarray(frames)[:, [col[name]]] * d[inner, 1]
        out.append(y.min(axis=1) if key == "UpperLip" else y.max(axis=1))
    return out[0] - out[1]
