"""A full-body avatar in a T-pose, as one merged mesh (as some avatar exports write it: head,
body and arms in one primitive, the morph targets moving only the face), built from the ARKit
test head (``arkit_head.head_parts``) raised to standing height. The demo page must frame its
head, not the figure with its arms out."""

from __future__ import annotations

import numpy as np
import pygltflib as g

from arkit_head import _Blob, _mesh, _sphere, head_parts

HEAD_Y = 1.6          # the head's centre, metres above the feet
HAND_X = 0.95         # the finger tips, either side
# (radii, centre) of the body's parts: torso, arms out, legs
_BODY = [((0.17, 0.32, 0.11), (0.0, 1.12, -0.085)),
         ((0.4, 0.045, 0.045), (0.55, 1.38, -0.085)), ((0.4, 0.045, 0.045), (-0.55, 1.38, -0.085)),
         ((0.06, 0.42, 0.06), (0.09, 0.42, -0.085)), ((0.06, 0.42, 0.06), (-0.09, 0.42, -0.085))]


def full_body_glb() -> bytes:
    """The avatar as a GLB: one mesh, the head's ARKit targets (zero on the body)."""
    pieces = [(P + np.array(t) + np.array([0.0, HEAD_Y, 0.0]), N, F, targets or {})
              for _, P, N, F, _, targets, t in head_parts()]
    pieces += [(*_sphere(r, c, 10), {}) for r, c in _BODY]
    names = sorted({n for *_, targets in pieces for n in targets})
    P = np.concatenate([p[0] for p in pieces])
    N = np.concatenate([p[1] for p in pieces])
    offsets = np.cumsum([0] + [len(p[0]) for p in pieces])
    F = np.concatenate([p[2] + o for p, o in zip(pieces, offsets)])
    targets = {n: np.concatenate([p[3].get(n, np.zeros_like(p[0])) for p in pieces]) for n in names}
    blob = _Blob()
    mesh = _mesh(blob, P, N, F, 0, targets)
    gltf = g.GLTF2(asset=g.Asset(version="2.0", generator="animeme tests/demo body_fixture"), scene=0,
                   scenes=[g.Scene(nodes=[0])], nodes=[g.Node(mesh=0, name="Avatar")], meshes=[mesh],
                   accessors=blob.accessors, bufferViews=blob.views,
                   buffers=[g.Buffer(byteLength=len(blob.data))],
                   materials=[g.Material(pbrMetallicRoughness=g.PbrMetallicRoughness(
                       baseColorFactor=[0.88, 0.7, 0.6, 1.0], metallicFactor=0.0), doubleSided=True)])
    gltf.set_binary_blob(bytes(blob.data))
    return b"".join(gltf.save_to_bytes())
