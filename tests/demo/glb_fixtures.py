"""Small GLB files for the demo-page test, built with pygltflib (no third-party asset).

`avatar_glb` is a stand-in for a user's Ready Player Me-style avatar: a textured face-ish disc
whose morph targets carry ARKit names in assorted spellings, the ARKit blinks and the 15 Oculus
visemes (and one decoy name no model drives), with no animation of its own. `viseme_avatar_glb`
has only the visemes. `vrm0_avatar_glb` and `vrm1_avatar_glb` are VRM avatars whose morph targets
have no usable names and are reached only through their expressions: VRM 0.x "perfect sync"
(ARKit-named blendShapeGroups) and VRM 1.0 (the VRMC_vrm vowel and blink presets, as VRoid
exports). tests/demo/compress.mjs writes `avatar_glb` meshopt-, Draco- and KTX2-compressed.
`face_glb` mimics the service's output=glb (morph targets + `mesh.extras.targetNames` + one
animation with a `weights` channel); only the development stub server uses it.
"""

from __future__ import annotations

import struct
import zlib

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
    "eyeBlinkLeft": "eyeBlinkLeft",
    "EyeBlink_R": "eyeBlinkRight",
}
ARKIT_TARGETS = tuple(AVATAR_TARGETS.values())  # the ARKit names (stub server channels)
BLINK_TARGETS = ("eyeBlinkLeft", "EyeBlink_R")
# The Oculus/Meta viseme set, in the service's order (channels: "visemes").
VISEMES = ("viseme_sil", "viseme_PP", "viseme_FF", "viseme_TH", "viseme_DD", "viseme_kk",
           "viseme_CH", "viseme_SS", "viseme_nn", "viseme_RR", "viseme_aa", "viseme_E",
           "viseme_I", "viseme_O", "viseme_U")
DECOY_TARGET = "hairBounce"
TEETH_TARGETS = ("jawOpen",)

# VRM 0.x perfect sync: blendShapeGroup name -> the head's morph target it binds (by index into
# VRM0_MORPHS, whose names match nothing). The "A" and "Blink" presets are there too, and must be
# left alone: an avatar with perfect sync is driven by its ARKit names.
VRM0_MORPHS = ("m_jaw", "m_funnel", "m_smile_l", "m_blink_l", "m_blink_r", "m_hair")
VRM0_GROUPS = {"JawOpen": 0, "MouthFunnel": 1, "MouthSmileLeft": 2, "EyeBlinkLeft": 3,
               "EyeBlinkRight": 4}
# VRM 1.0 as VRoid exports it: VRoid's morph names, reached through the VRMC_vrm presets.
VRM1_MORPHS = ("Fcl_MTH_A", "Fcl_MTH_I", "Fcl_MTH_U", "Fcl_MTH_E", "Fcl_MTH_O", "Fcl_EYE_Close",
               "Fcl_HA_Hide")
VRM1_PRESETS = {"aa": 0, "ih": 1, "ou": 2, "ee": 3, "oh": 4, "blink": 5}


def _disc(n_ring: int = 32, n_rad: int = 8) -> tuple[np.ndarray, np.ndarray]:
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


def _target_offsets(P: np.ndarray, i: int, name: str = "") -> np.ndarray:
    """A distinct smooth displacement of the unit disc for target i: (V, 3) float32. A blink
    target (by name) closes a lid over its eye instead."""
    x, y = P[:, 0], P[:, 1]
    if "blink" in name.lower() or "eye_close" in name.lower():
        sides = [-1, 1] if not name.lower().rstrip("_").endswith(("l", "left", "r", "right")) else (
            [1] if name.lower().endswith(("l", "left")) else [-1])
        d = np.zeros_like(P)
        for sx in sides:  # the avatar's left eye is on +x seen from the front (-x on screen left)
            near = np.exp(-((x - 0.38 * sx) ** 2 + (y - 0.3) ** 2) / 0.02)
            d[:, 1] -= 0.12 * near * (y > 0.3)
            d[:, 2] += 0.05 * near
        return d.astype(np.float32)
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
        self.images: list[g.Image] = []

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

    def image(self, png: bytes) -> int:
        """An embedded PNG image (in the binary blob); returns its index."""
        offset = sum(len(b) for b in self.blobs)
        self.blobs.append(png + b"\0" * (-len(png) % 4))
        self.views.append(g.BufferView(buffer=0, byteOffset=offset, byteLength=len(png)))
        self.images.append(g.Image(bufferView=len(self.views) - 1, mimeType="image/png"))
        return len(self.images) - 1

    def mesh(self, target_names, scale: float, offset: tuple[float, float, float],
             material: int | None = None, facing: float = 1.0) -> g.Mesh:
        """A disc of radius `scale` at `offset` with one morph target per name, facing +z
        (facing=1) or -z (facing=-1, turned round about y, as VRM 0.x avatars stand)."""
        P, F = _disc()
        uv = np.stack([0.5 + 0.5 * P[:, 0], 0.5 - 0.5 * P[:, 1]], axis=1).astype(np.float32)
        turn = np.asarray([facing, 1.0, facing], np.float32)
        pos = self.add(P * scale * turn + np.asarray(offset, np.float32), g.VEC3, g.FLOAT,
                       g.ARRAY_BUFFER, minmax=True)
        if facing < 0:
            F = F[:, ::-1].copy()  # keep the winding front-facing
        idx = self.add(F.reshape(-1), g.SCALAR, g.UNSIGNED_SHORT, g.ELEMENT_ARRAY_BUFFER)
        tex = self.add(uv, g.VEC2, g.FLOAT, g.ARRAY_BUFFER)
        targets = [{"POSITION": self.add(_target_offsets(P, i, name) * scale * turn,
                                         g.VEC3, g.FLOAT, g.ARRAY_BUFFER, minmax=True)}
                   for i, name in enumerate(target_names)]
        prim = g.Primitive(attributes=g.Attributes(POSITION=pos, TEXCOORD_0=tex), indices=idx,
                           targets=targets, material=material)
        return g.Mesh(primitives=[prim], weights=[0.0] * len(target_names),
                      extras={"targetNames": list(target_names)})


def face_png(size: int = 64) -> bytes:
    """A size x size RGBA PNG of a face: skin, two dark eyes, red lips (a texture to compress)."""
    v, u = np.mgrid[0:size, 0:size] / (size - 1) * 2 - 1  # u right, v down, in -1..1
    img = np.empty((size, size, 4), np.uint8)
    img[...] = (224, 179, 154, 255)
    for sx in (-1, 1):
        img[(u - 0.38 * sx) ** 2 + (v + 0.3) ** 2 < 0.012] = (40, 30, 30, 255)
    img[((u / 0.45) ** 2 + ((v - 0.45) / 0.12) ** 2) < 1] = (170, 60, 60, 255)
    raw = b"".join(b"\0" + row.tobytes() for row in img)

    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    header = struct.pack(">IIBBBBB", size, size, 8, 6, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw)) + \
        chunk(b"IEND", b"")


def build_glb(parts: list[tuple[str, list[str], float, tuple[float, float, float]]], *,
              times: np.ndarray | None = None, weights: np.ndarray | None = None,
              textured: bool = False, facing: float = 1.0,
              extensions: dict | None = None) -> bytes:
    """A GLB with one node per part ``(node_name, target_names, scale, offset)``, each a disc
    mesh whose morph targets carry those names.

    times : (T,) float array and weights : (T, N) float array, optional: one animation with a
    `weights` channel (linear) on the first node. textured: the first part wears `face_png`.
    facing: +1 faces +z, -1 faces -z. extensions: top-level glTF extensions (e.g. VRM's), each
    also listed in extensionsUsed.
    """
    buf = _Buffers()
    materials, textures, samplers = [], [], []
    if textured:
        image = buf.image(face_png())
        samplers.append(g.Sampler(magFilter=g.LINEAR, minFilter=g.LINEAR))
        textures.append(g.Texture(source=image, sampler=0))
        materials.append(g.Material(name="Skin", pbrMetallicRoughness=g.PbrMetallicRoughness(
            baseColorTexture=g.TextureInfo(index=0), metallicFactor=0.0, roughnessFactor=0.7)))
    meshes = [buf.mesh(names, scale, offset, material=0 if textured and i == 0 else None,
                       facing=facing)
              for i, (_, names, scale, offset) in enumerate(parts)]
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
        materials=materials, textures=textures, samplers=samplers, images=buf.images,
        extensions=dict(extensions or {}), extensionsUsed=list(extensions or {}),
    )
    gltf.set_binary_blob(blob)
    return b"".join(gltf.save_to_bytes())


def avatar_glb() -> bytes:
    """The dropped avatar: a textured head with ARKit targets in assorted spellings, the ARKit
    blinks, the Oculus visemes and a decoy, and teeth with their own jawOpen; no animation."""
    return build_glb([("AvatarHead", [*AVATAR_TARGETS, *VISEMES, DECOY_TARGET], 0.1,
                       (0.0, 0.0, 0.0)),
                      ("AvatarTeeth", list(TEETH_TARGETS), 0.03, (0.0, -0.04, -0.01))],
                     textured=True)


def viseme_avatar_glb() -> bytes:
    """A VRChat/TalkingHead-style avatar with only the 15 Oculus visemes (and a decoy)."""
    return build_glb([("VisemeHead", [*VISEMES, DECOY_TARGET], 0.1, (0.0, 0.0, 0.0))],
                     textured=True)


def vrm0_avatar_glb() -> bytes:
    """A VRM 0.x "perfect sync" avatar: ARKit-named blendShapeGroups bind morph targets whose
    own names match nothing; it also has the "a" and "blink" presets. It faces -z, as VRM 0.x
    avatars do."""
    groups = [{"name": n, "presetName": "unknown", "isBinary": False,
               "binds": [{"mesh": 0, "index": i, "weight": 100}], "materialValues": []}
              for n, i in VRM0_GROUPS.items()]
    groups += [{"name": "A", "presetName": "a", "binds": [{"mesh": 0, "index": 0, "weight": 100}]},
               {"name": "Blink", "presetName": "blink",
                "binds": [{"mesh": 0, "index": 3, "weight": 100},
                          {"mesh": 0, "index": 4, "weight": 100}]}]
    vrm = {"exporterVersion": "animeme-tests", "specVersion": "0.0",
           "meta": {"title": "animeme test avatar (VRM 0.x)", "version": "1",
                    "author": "animeme tests", "allowedUserName": "Everyone",
                    "licenseName": "CC0"},
           "blendShapeMaster": {"blendShapeGroups": groups}}
    return build_glb([("Face", list(VRM0_MORPHS), 0.1, (0.0, 0.0, 0.0))], textured=True,
                     facing=-1.0, extensions={"VRM": vrm})


def vrm1_avatar_glb() -> bytes:
    """A VRM 1.0 avatar as VRoid exports it: VRoid morph names (Fcl_MTH_A...), driven through
    the VRMC_vrm expression presets aa, ih, ou, ee, oh and blink."""
    preset = {n: {"morphTargetBinds": [{"node": 0, "index": i, "weight": 1.0}], "isBinary": False}
              for n, i in VRM1_PRESETS.items()}
    vrmc = {"specVersion": "1.0",
            "meta": {"name": "animeme test avatar (VRM 1.0)", "version": "1",
                     "authors": ["animeme tests"], "licenseUrl": "https://vrm.dev/licenses/1.0/",
                     "avatarPermission": "everyone", "commercialUsage": "corporation",
                     "creditNotation": "unnecessary", "allowRedistribution": True,
                     "modification": "allowModificationRedistribution"},
            "expressions": {"preset": preset}}
    return build_glb([("Face", list(VRM1_MORPHS), 0.1, (0.0, 0.0, 0.0))], textured=True,
                     extensions={"VRMC_vrm": vrmc})


def write_avatars(folder) -> dict[str, str]:
    """Write the uncompressed avatars into `folder`; returns {file name: path}."""
    from pathlib import Path

    out = {}
    for name, make in (("my-avatar.glb", avatar_glb), ("visemes-only.glb", viseme_avatar_glb),
                       ("perfect-sync-vrm0.vrm", vrm0_avatar_glb),
                       ("vroid-vrm1.vrm", vrm1_avatar_glb)):
        path = Path(folder) / name
        path.write_bytes(make())
        out[name] = str(path)
    return out


def face_glb(times: np.ndarray, weights: np.ndarray) -> bytes:
    """A stand-in for the service's GLB: targets b0..b{N-1} animated by `weights` (T, N)."""
    return build_glb([("Face", [f"b{i}" for i in range(weights.shape[1])], 0.1, (0.0, 0.0, 0.0))],
                     times=times, weights=weights)
