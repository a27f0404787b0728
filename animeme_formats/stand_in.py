"""The weights models' GLB stand-in face: a smooth head with lips, a mouth and eyes with lids.

Small on purpose (about 1,300 vertices; the targets stored sparse, only the vertices each
moves): it shows what an ARKit-named curve does, it is not an avatar. Units metres, +y up,
facing +z. Parts (one glTF primitive each, one material each, all in one mesh so that one
``weights`` animation drives them): the head (an ellipsoid), an upper and a lower lip that
touch at rest along the mouth line, a dark mouth inside behind them, two eyes (white, pupil)
and two lids. ``jawOpen`` 1 drops the lower lip and chin by ``JAW_M``; ``mouthClose`` raises
the lower lip by as much, so the lips meet when mouthClose equals jawOpen (ARKit's "lips
together"); ``eyeBlinkLeft/Right`` 1 close the lids over the eyes; the other ARKit shapes are
local bumps (``_BUMPS``), the Oculus visemes mixes of them (``_VISEME_SHAPES``).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

MOUTH_Y = -0.045      # the mouth line, below the head's centre
MOUTH_W = 0.024       # half the mouth's width
JAW_M = 0.025
EYE_Y, EYE_X, EYE_R = 0.025, 0.03, 0.012
MATERIALS = (("skin", (0.85, 0.66, 0.58, 1.0)), ("lips", (0.72, 0.36, 0.37, 1.0)),
             ("eye", (0.95, 0.95, 0.93, 1.0)), ("dark", (0.08, 0.06, 0.07, 1.0)))


@dataclass(frozen=True)
class Part:
    """One primitive: positions (V, 3), normals (V, 3), triangles (F, 3), material index, and
    per target name its displacement (V, 3)."""

    name: str
    P: np.ndarray
    N: np.ndarray
    F: np.ndarray
    material: int
    targets: tuple[np.ndarray, ...]


def ellipsoid(r: tuple[float, float, float], c: tuple[float, float, float], rings: int,
              top: bool = False):
    """Positions, unit normals and triangles of an ellipsoid with ``rings`` latitude bands
    (``top``: its upper half only, open at y = c_y)."""
    lat = np.linspace(0.0, np.pi / 2 if top else np.pi, rings + 1)
    lon = np.linspace(np.pi, 3.0 * np.pi, 2 * (rings if not top else 2 * rings) + 1)  # seam at the back
    th, ph = np.meshgrid(lat, lon, indexing="ij")
    u = np.stack([np.sin(th) * np.sin(ph), np.cos(th), np.sin(th) * np.cos(ph)], axis=-1)
    u = u.reshape(-1, 3)
    radii = np.asarray(r, dtype=np.float64)
    n = u / radii
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    grid = np.arange(len(u)).reshape(len(lat), len(lon))
    q0, q1, q2, q3 = grid[:-1, :-1], grid[1:, :-1], grid[1:, 1:], grid[:-1, 1:]
    tris = np.concatenate([np.stack([q0, q1, q2], -1).reshape(-1, 3),
                           np.stack([q0, q2, q3], -1).reshape(-1, 3)])
    area = np.linalg.norm(np.cross(u[tris[:, 1]] - u[tris[:, 0]], u[tris[:, 2]] - u[tris[:, 0]]), axis=1)
    return u * radii + np.asarray(c), n, tris[area > 1e-9]       # the poles' empty triangles out


def _lip(upper: bool):
    """A lip: half a flattened ellipsoid, open along the mouth line (the lower lip mirrored)."""
    P, N, F = ellipsoid((MOUTH_W + 0.002, 0.0065, 0.0075), (0.0, 0.0, 0.0), 6, top=True)
    sign = 1.0 if upper else -1.0
    N[:, 1] *= sign
    P[:, 1] = sign * P[:, 1] + MOUTH_Y
    P[:, 2] += -0.006 - 0.006 * (P[:, 0] / MOUTH_W) ** 2          # follows the head's curve
    return P, N, F


def _lid(side: float):
    """A lid over one eye: open, a cap folded onto the eye's top; its blink target closes it."""
    P, N, F = ellipsoid((EYE_R * 1.12,) * 3, (0.0, 0.0, 0.0), 6)
    closed = P.copy()
    P[:, 1] = EYE_R * 1.12 * (0.55 + 0.225 * (closed[:, 1] / (EYE_R * 1.12) + 1.0))
    centre = np.array([side * EYE_X, EYE_Y, -0.007])
    return P + centre, N, F, closed - P


def _jaw_weight(P: np.ndarray, lower: np.ndarray) -> np.ndarray:
    """How far each vertex goes with the jaw: the chin and lower lip fully, the sides less."""
    return lower * (1.0 - 0.7 * np.clip(np.abs(P[:, 0]) / 0.075, 0.0, 1.0) ** 2)


# name -> (anchor x, anchor y, radius, dx, dy, dz) in metres; "Left" = the face's own left (+x)
_BUMPS = {
    "mouthFunnel": (0.0, MOUTH_Y, 0.022, 0.0, 0.0, 0.010),
    "mouthPucker": (0.0, MOUTH_Y, 0.02, 0.0, 0.0, 0.013),
    "mouthLeft": (0.0, MOUTH_Y, 0.03, 0.01, 0.0, 0.0),
    "mouthRight": (0.0, MOUTH_Y, 0.03, -0.01, 0.0, 0.0),
    "mouthSmileLeft": (MOUTH_W, MOUTH_Y, 0.015, 0.005, 0.007, 0.0),
    "mouthSmileRight": (-MOUTH_W, MOUTH_Y, 0.015, -0.005, 0.007, 0.0),
    "mouthFrownLeft": (MOUTH_W, MOUTH_Y, 0.015, 0.0, -0.006, 0.0),
    "mouthFrownRight": (-MOUTH_W, MOUTH_Y, 0.015, 0.0, -0.006, 0.0),
    "mouthDimpleLeft": (MOUTH_W, MOUTH_Y, 0.012, 0.003, 0.0, -0.003),
    "mouthDimpleRight": (-MOUTH_W, MOUTH_Y, 0.012, -0.003, 0.0, -0.003),
    "mouthStretchLeft": (MOUTH_W, MOUTH_Y, 0.015, 0.007, -0.002, 0.0),
    "mouthStretchRight": (-MOUTH_W, MOUTH_Y, 0.015, -0.007, -0.002, 0.0),
    "mouthRollLower": (0.0, MOUTH_Y - 0.004, 0.013, 0.0, 0.002, -0.004),
    "mouthRollUpper": (0.0, MOUTH_Y + 0.004, 0.013, 0.0, -0.002, -0.004),
    "mouthShrugLower": (0.0, MOUTH_Y - 0.01, 0.018, 0.0, 0.004, 0.002),
    "mouthShrugUpper": (0.0, MOUTH_Y + 0.008, 0.018, 0.0, 0.003, 0.002),
    "mouthPressLeft": (0.012, MOUTH_Y, 0.012, 0.0, 0.0, -0.002),
    "mouthPressRight": (-0.012, MOUTH_Y, 0.012, 0.0, 0.0, -0.002),
    "mouthLowerDownLeft": (0.01, MOUTH_Y - 0.004, 0.013, 0.0, -0.008, 0.0),
    "mouthLowerDownRight": (-0.01, MOUTH_Y - 0.004, 0.013, 0.0, -0.008, 0.0),
    "mouthUpperUpLeft": (0.01, MOUTH_Y + 0.004, 0.013, 0.0, 0.008, 0.0),
    "mouthUpperUpRight": (-0.01, MOUTH_Y + 0.004, 0.013, 0.0, 0.008, 0.0),
    "browDownLeft": (EYE_X, 0.05, 0.018, 0.0, -0.005, 0.0),
    "browDownRight": (-EYE_X, 0.05, 0.018, 0.0, -0.005, 0.0),
    "browInnerUp": (0.0, 0.05, 0.018, 0.0, 0.006, 0.0),
    "browOuterUpLeft": (0.045, 0.05, 0.018, 0.0, 0.006, 0.0),
    "browOuterUpRight": (-0.045, 0.05, 0.018, 0.0, 0.006, 0.0),
    "cheekPuff": (0.0, -0.035, 0.035, 0.0, 0.0, 0.01),
    "cheekSquintLeft": (0.04, 0.0, 0.018, 0.0, 0.004, 0.0),
    "cheekSquintRight": (-0.04, 0.0, 0.018, 0.0, 0.004, 0.0),
    "noseSneerLeft": (0.01, 0.0, 0.01, 0.0, 0.003, 0.0),
    "noseSneerRight": (-0.01, 0.0, 0.01, 0.0, 0.003, 0.0),
    "tongueOut": (0.0, MOUTH_Y - 0.004, 0.01, 0.0, -0.003, 0.01),
}
_VISEME_SHAPES = {
    "viseme_sil": {}, "viseme_PP": {"mouthPressLeft": 0.5, "mouthPressRight": 0.5},
    "viseme_FF": {"jawOpen": 0.1, "mouthRollLower": 1.0, "mouthUpperUpLeft": 0.3, "mouthUpperUpRight": 0.3},
    "viseme_TH": {"jawOpen": 0.2, "tongueOut": 0.6},
    "viseme_DD": {"jawOpen": 0.25, "mouthStretchLeft": 0.3, "mouthStretchRight": 0.3},
    "viseme_kk": {"jawOpen": 0.3, "mouthStretchLeft": 0.2, "mouthStretchRight": 0.2},
    "viseme_CH": {"jawOpen": 0.2, "mouthFunnel": 0.6},
    "viseme_SS": {"jawOpen": 0.1, "mouthSmileLeft": 0.4, "mouthSmileRight": 0.4},
    "viseme_nn": {"jawOpen": 0.2, "mouthClose": 0.1},
    "viseme_RR": {"jawOpen": 0.2, "mouthPucker": 0.5, "mouthFunnel": 0.3},
    "viseme_aa": {"jawOpen": 0.8},
    "viseme_E": {"jawOpen": 0.4, "mouthStretchLeft": 0.5, "mouthStretchRight": 0.5},
    "viseme_I": {"jawOpen": 0.25, "mouthSmileLeft": 0.6, "mouthSmileRight": 0.6},
    "viseme_O": {"jawOpen": 0.5, "mouthFunnel": 0.8},
    "viseme_U": {"jawOpen": 0.15, "mouthPucker": 1.0},
}
_EYE_LOOK = {"Up": (0.0, 1.0), "Down": (0.0, -1.0), "In": (-1.0, 0.0), "Out": (1.0, 0.0)}


def _bump(P: np.ndarray, ax: float, ay: float, r: float, d) -> np.ndarray:
    w = np.exp(-((P[:, 0] - ax) ** 2 + (P[:, 1] - ay) ** 2) / (2 * r * r))
    return w[:, None] * np.asarray(d, dtype=np.float64)[None, :]


def _mouth_shape(name: str, P: np.ndarray, lower: np.ndarray, lip: np.ndarray) -> np.ndarray:
    """A target's displacement of the head, lips and mouth inside (zeros for what it leaves)."""
    jaw = _jaw_weight(P, lower)[:, None]
    moves = {"jawOpen": (0.0, -JAW_M, -0.003), "jawForward": (0.0, 0.0, 0.006),
             "jawLeft": (0.006, 0.0, 0.0), "jawRight": (-0.006, 0.0, 0.0)}
    if name in moves:
        return jaw * np.asarray(moves[name])[None, :]
    if name == "mouthClose":        # the lower lip back up to the upper: -jawOpen's lift there
        return (jaw * lip[:, None]) * np.array([0.0, JAW_M, 0.003])[None, :]
    if name in _BUMPS:
        ax, ay, r, *d = _BUMPS[name]
        out = _bump(P, ax, ay, r, d)
        if name.startswith(("mouthLower", "mouthShrugLower", "mouthRollLower")):
            out *= lower[:, None]
        elif name.startswith(("mouthUpper", "mouthShrugUpper", "mouthRollUpper")):
            out *= ~lower[:, None]
        return out
    if name in _VISEME_SHAPES:
        return sum((w * _mouth_shape(n, P, lower, lip) for n, w in _VISEME_SHAPES[name].items()),
                   np.zeros_like(P))
    if name.startswith("eye") or name.startswith("_"):
        return np.zeros_like(P)     # the eyes' own parts; MediaPipe's "_neutral": no shape
    k = sum(map(ord, name)) % 7     # not an ARKit name: a small distinct bump at the mouth
    return _bump(P, (k - 3) * 0.007, MOUTH_Y, 0.01, (0.0, 0.0, 0.003))


def _eye_shape(name: str, side: str, P: np.ndarray, part: str, blink: np.ndarray | None) -> np.ndarray:
    """A target's displacement of one eye's white, pupil or lid."""
    if not name.startswith("eye") or not name.endswith(side):
        return np.zeros_like(P)
    kind = name[3:-len(side)]
    if part == "lid":
        k = {"Blink": 1.0, "Squint": 0.3, "Wide": -0.25}.get(kind, 0.0)
        return k * blink
    if part == "pupil" and kind.startswith("Look"):
        dx, dy = _EYE_LOOK[kind[4:]]
        out_x = 1.0 if side == "Left" else -1.0      # "out" is away from the nose
        return np.tile([0.003 * dx * out_x, 0.003 * dy, 0.0], (len(P), 1))
    return np.zeros_like(P)


@functools.lru_cache(maxsize=8)
def stand_in_face(names: tuple[str, ...]) -> tuple[Part, ...]:
    """The stand-in's parts with one target per name, in ``names``' order."""
    parts = []
    head_P, head_N, head_F = ellipsoid((0.075, 0.1, 0.085), (0.0, 0.0, -0.085), 14)
    inside_P, inside_N, inside_F = ellipsoid((MOUTH_W - 0.004, 0.004, 0.002), (0.0, MOUTH_Y, -0.007), 6)
    mouth = [("head", head_P, head_N, head_F, 0, head_P[:, 1] < MOUTH_Y, False),
             ("mouth", inside_P, inside_N, inside_F, 3, inside_P[:, 1] < MOUTH_Y, True)]
    for upper in (True, False):
        P, N, F = _lip(upper)
        mouth.append(("upper lip" if upper else "lower lip", P, N, F, 1,
                      np.full(len(P), not upper), True))
    for label, P, N, F, mat, lower, lip in mouth:
        lipmask = lower & lip
        front = np.clip((P[:, 2] + 0.07) / 0.03, 0.0, 1.0)[:, None]   # the back of the head stays
        parts.append(Part(label, P, N, F, mat, tuple(front * _mouth_shape(n, P, lower, lipmask)
                                                      for n in names)))
    for side, sx in (("Left", 1.0), ("Right", -1.0)):
        centre = (sx * EYE_X, EYE_Y, -0.007)
        P, N, F = ellipsoid((EYE_R,) * 3, centre, 6)
        parts.append(Part(f"eye {side}", P, N, F, 2, tuple(_eye_shape(n, side, P, "eye", None) for n in names)))
        P, N, F = ellipsoid((0.005, 0.005, 0.0025), (sx * EYE_X, EYE_Y, -0.007 + EYE_R - 0.001), 4)
        parts.append(Part(f"pupil {side}", P, N, F, 3, tuple(_eye_shape(n, side, P, "pupil", None) for n in names)))
        P, N, F, blink = _lid(sx)
        parts.append(Part(f"lid {side}", P, N, F, 0, tuple(_eye_shape(n, side, P, "lid", blink) for n in names)))
    return tuple(parts)
