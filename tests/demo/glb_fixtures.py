"""Small GLB files for the demo-page test, built with pygltflib.

`avatar_glb` is a stand-in for a user's ARKit-rigged avatar: a face-ish disc whose morph targets
carry ARKit names (and one decoy name no model drives), with no animation of its own.
`face_glb` mimics the service's output=glb (morph targets + `mesh.extras.targetNames` + one
animation with a `weights` channel); only the development stub server uses it.
"""

from __future__ import annotations

import numpy as np
import pygltflib as g

# The avatar's morph targets, as avatars spell them, and the ARKit name each should be driven
# by; plus one target no model drives. A second mesh (teeth) shares jawOpen, as in Ready Player Me.
AVATAR_TARGETS: dict[str, str] = {
    "jawOpen": "jawOpen",
    "mouthClose": "mouthClose",
    "mouthFunnel": "mouthFunnel",
    "mouthPucker": "mouthPucker",
    "mouthSmile_L": "mouthSmileLeft",                        # Blender/VRM-style side suffix
    "ARKit_mouthSmileRight": "mouthSmileRight",              # exporter prefix
    "blendShape1.mouthLowerDownLeft": "mouthLowerDownLeft",  # Maya blendShape node prefix
    "MouthUpperUpRight": "mouthUpperUpRight",                # capitalised (Unreal/Live Link)
}
ARKIT_TARGETS = tuple(AVATAR_TARGETS.values())  # the ARKit names (stub server channels)
DECOY_TARGET = "hairBounce"
TEETH_TARGETS = ("jawOpen",)


def _disc(n_ring: int = 24, n_rad: int = 6) -> tuple[np.ndarray, np.ndarray]:
    """A unit disc in the z=0 plane facing +z: (V, 3) float32 positions, (F, 3) uint16 faces."""
    pts = [(0.0, 0.0, 0.0)]
    for r in range(1, n_rad + 1):
        rho = r / n_rad
        for k in range(n_ring):
            a = 2 * np.pi * k / n_ring
            pts.append((rho * np.cos(a), rho * np.sin(a), 0.15 * (1 - rho * rho)))
    faces = []
    for k in range(n_ring):
        faces.append((0, 1 + k, 1 + (k + 1) % n_ring))
    for r in range(1, n_rad):
        a0, a1 = 1 + (r - 1) * n_ring, 1 + r * n_ring
        for k in range(n_ring):
            k1 = (k + 1) % n_ring
            faces.append((a0 + k, a1 + k, a1 + k1))
            faces.append((a0 + k, a1 + k1, a0 + k1))
    return np.asarray(pts, np.float32), np.asarray(faces, np.uint16)


def _target_offsets(P: np.ndarray, i: int) -> np.ndarray:
    """A distinct smooth displacement of the disc for target i: (V, 3) float32."""
    x, y = P[:, 0], P[:, 1]
    lower = np.clip(-y, 0, None)
    side = x if i % 2 else -x
    d = np.zeros_like(P)
    d[:, 1] = -0.4 * lower * np.exp(-2 * x * x) * (1 + 0.3 * i / 8)
    d[:, 0] = 0.15 * side * np.exp(-3 * y * y) * ((i % 3) - 1)
    d[:, 2] = 0.1 * np.exp(-4 * (x * x + y * y)) * ((i % 4) - 1.5)
    return d.astype(np.float32)


class _Buffers:
    """Accessors over one binary blob, 4-byte aligned."""

    def __init__(self) -> None:
        self.blobs: list[bytes] = []
        self.views: list[g.BufferView] = []
        self.accessors: list[g.Accessor] = []

    def add(self, arr: np.ndarray, kind: str, ctype: int, target: int | None,
            minmax: bool = False) -> int:
        data = arr.tobytes()
        offset = sum(len(b) for b in self.blobs)
        self.blobs.append(data + b"\0" * (-len(data) % 4))
        self.views.append(g.BufferView(buffer=0, byteOffset=offset, byteLength=len(data),
                                       target=target))
        acc = g.Accessor(bufferView=len(self.views) - 1, componentType=ctype, count=len(arr),
                         type=kind)
        if minmax:
            flat = arr.reshape(len(arr), -1)
            acc.min = flat.min(axis=0).tolist()
            acc.max = flat.max(axis=0).tolist()
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def mesh(self, target_names, scale: float, offset: tuple[float, float, float]) -> g.Mesh:
        """A disc of radius `scale` at `offset` with one morph target per name."""
        P, F = _disc()
        P = P * scale + np.asarray(offset, np.float32)
        pos = self.add(P, g.VEC3, g.FLOAT, g.ARRAY_BUFFER, minmax=True)
        idx = self.add(F.reshape(-1), g.SCALAR, g.UNSIGNED_SHORT, g.ELEMENT_ARRAY_BUFFER)
        targets = [{"POSITION": self.add(_target_offsets((P - offset) / scale, i) * scale,
                                         g.VEC3, g.FLOAT, g.ARRAY_BUFFER, minmax=True)}
                   for i in range(len(target_names))]
        prim = g.Primitive(attributes=g.Attributes(POSITION=pos), indices=idx, targets=targets)
        return g.Mesh(primitives=[prim], weights=[0.0] * len(target_names),
                      extras={"targetNames": list(target_names)})


def build_glb(parts: list[tuple[str, list[str], float, tuple[float, float, float]]], *,
              times: np.ndarray | None = None, weights: np.ndarray | None = None) -> bytes:
    """A GLB with one node per part ``(node_name, target_names, scale, offset)``, each a disc
    mesh whose morph targets carry those names.

    times : (T,) float array and weights : (T, N) float array, optional: one animation with a
    `weights` channel (linear) on the first node.
    """
    buf = _Buffers()
    meshes = [buf.mesh(names, scale, offset) for _, names, scale, offset in parts]
    nodes = [g.Node(mesh=i, name=name) for i, (name, *_) in enumerate(parts)]
    animations = []
    if times is not None and weights is not None:
        t_acc = buf.add(np.asarray(times, np.float32), g.SCALAR, g.FLOAT, None, minmax=True)
        w_acc = buf.add(np.asarray(weights, np.float32).reshape(-1), g.SCALAR, g.FLOAT, None)
        animations.append(g.Animation(
            name="speech",
            samplers=[g.AnimationSampler(input=t_acc, output=w_acc, interpolation="LINEAR")],
            channels=[g.AnimationChannel(sampler=0, target=g.AnimationChannelTarget(
                node=0, path="weights"))],
        ))
    blob = b"".join(buf.blobs)
    gltf = g.GLTF2(
        asset=g.Asset(version="2.0", generator="animeme tests/demo"),
        scene=0, scenes=[g.Scene(nodes=list(range(len(nodes))))], nodes=nodes,
        meshes=meshes, accessors=buf.accessors, bufferViews=buf.views,
        buffers=[g.Buffer(byteLength=len(blob))], animations=animations,
    )
    gltf.set_binary_blob(blob)
    return b"".join(gltf.save_to_bytes())


def avatar_glb() -> bytes:
    """The dropped avatar: a head with ARKit targets in assorted spellings plus a decoy, and
    teeth with their own jawOpen; no animation."""
    return build_glb([("AvatarHead", [*AVATAR_TARGETS, DECOY_TARGET], 0.1, (0.0, 0.0, 0.0)),
                      ("AvatarTeeth", list(TEETH_TARGETS), 0.03, (0.0, -0.04, 0.02))])


def face_glb(times: np.ndarray, weights: np.ndarray) -> bytes:
    """A stand-in for the service's GLB: targets b0..b{N-1} animated by `weights` (T, N)."""
    return build_glb([("Face", [f"b{i}" for i in range(weights.shape[1])], 0.1, (0.0, 0.0, 0.0))],
                     times=times, weights=weights)
