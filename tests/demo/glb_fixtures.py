"""Small GLB files for the demo-page test, built with pygltflib.

`avatar_glb` is a stand-in for a user's ARKit-rigged avatar: a face-ish disc whose morph targets
carry ARKit names (and one decoy name no model drives), with no animation of its own.
`face_glb` mimics the service's output=glb (morph targets + `mesh.extras.targetNames` + one
animation with a `weights` channel); only the development stub server uses it.
"""

from __future__ import annotations

import numpy as np
import pygltflib as g

# A few of ARKit's 52 names, in the spellings avatars use, and one target nothing should drive.
ARKIT_TARGETS = ("jawOpen", "mouthClose", "mouthFunnel", "mouthPucker", "mouthSmileLeft",
                 "mouthSmileRight", "mouthLowerDownLeft", "mouthUpperUpRight")
DECOY_TARGET = "hairBounce"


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


def build_glb(target_names: list[str] | tuple[str, ...], *, node_name: str = "Face",
              times: np.ndarray | None = None, weights: np.ndarray | None = None,
              scale: float = 0.1) -> bytes:
    """A GLB with one disc mesh whose morph targets are named `target_names`.

    times : (T,) float array and weights : (T, N) float array, optional: one animation with a
    `weights` channel (linear) on the mesh's node.
    """
    P, F = _disc()
    P = P * scale
    blobs: list[bytes] = []
    views: list[g.BufferView] = []
    accessors: list[g.Accessor] = []

    def add(arr: np.ndarray, kind: str, ctype: int, target: int | None, minmax: bool = False) -> int:
        data = arr.tobytes()
        offset = sum(len(b) for b in blobs)
        blobs.append(data + b"\0" * (-len(data) % 4))
        views.append(g.BufferView(buffer=0, byteOffset=offset, byteLength=len(data), target=target))
        acc = g.Accessor(bufferView=len(views) - 1, componentType=ctype, count=len(arr), type=kind)
        if minmax:
            flat = arr.reshape(len(arr), -1)
            acc.min = flat.min(axis=0).tolist()
            acc.max = flat.max(axis=0).tolist()
        accessors.append(acc)
        return len(accessors) - 1

    pos = add(P, g.VEC3, g.FLOAT, g.ARRAY_BUFFER, minmax=True)
    idx = add(F.reshape(-1), g.SCALAR, g.UNSIGNED_SHORT, g.ELEMENT_ARRAY_BUFFER)
    targets = [{"POSITION": add(_target_offsets(P, i) * scale / 0.1, g.VEC3, g.FLOAT,
                                g.ARRAY_BUFFER, minmax=True)}
               for i in range(len(target_names))]
    prim = g.Primitive(attributes=g.Attributes(POSITION=pos), indices=idx, targets=targets)
    mesh = g.Mesh(primitives=[prim], weights=[0.0] * len(target_names),
                  extras={"targetNames": list(target_names)})
    animations = []
    if times is not None and weights is not None:
        t_acc = add(np.asarray(times, np.float32), g.SCALAR, g.FLOAT, None, minmax=True)
        w_acc = add(np.asarray(weights, np.float32).reshape(-1), g.SCALAR, g.FLOAT, None)
        animations.append(g.Animation(
            name="speech",
            samplers=[g.AnimationSampler(input=t_acc, output=w_acc, interpolation="LINEAR")],
            channels=[g.AnimationChannel(sampler=0, target=g.AnimationChannelTarget(node=0, path="weights"))],
        ))
    blob = b"".join(blobs)
    gltf = g.GLTF2(
        asset=g.Asset(version="2.0", generator="animeme tests/demo"),
        scene=0, scenes=[g.Scene(nodes=[0])], nodes=[g.Node(mesh=0, name=node_name)],
        meshes=[mesh], accessors=accessors, bufferViews=views,
        buffers=[g.Buffer(byteLength=len(blob))], animations=animations,
    )
    gltf.set_binary_blob(blob)
    return b"".join(gltf.save_to_bytes())


def avatar_glb() -> bytes:
    """The dropped avatar: ARKit-named targets plus a decoy, no animation."""
    return build_glb(list(ARKIT_TARGETS) + [DECOY_TARGET], node_name="AvatarHead")


def face_glb(times: np.ndarray, weights: np.ndarray) -> bytes:
    """A stand-in for the service's GLB: targets b0..b{N-1} animated by `weights` (T, N)."""
    return build_glb([f"b{i}" for i in range(weights.shape[1])], times=times, weights=weights)
