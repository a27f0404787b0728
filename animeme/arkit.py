"""The 52 ARKit blendshape names, in Apple's / Live Link Face's order, and name mapping.

Channel names are lowerCamelCase (``eyeBlinkLeft``), as ARKit's Swift API, MediaPipe's
blendshape categories and most avatar rigs spell them. Live Link Face writes the same names
capitalised (``EyeBlinkLeft``). MediaPipe gives 51 of the 52 (no ``tongueOut``) plus its own
``_neutral``; a video capture fills ``tongueOut`` with 0 and says so in the channel-set meta.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

ARKIT_NAMES: tuple[str, ...] = tuple("""
eyeBlinkLeft eyeLookDownLeft eyeLookInLeft eyeLookOutLeft eyeLookUpLeft eyeSquintLeft eyeWideLeft
eyeBlinkRight eyeLookDownRight eyeLookInRight eyeLookOutRight eyeLookUpRight eyeSquintRight
eyeWideRight jawForward jawRight jawLeft jawOpen mouthClose mouthFunnel mouthPucker mouthRight
mouthLeft mouthSmileLeft mouthSmileRight mouthFrownLeft mouthFrownRight mouthDimpleLeft
mouthDimpleRight mouthStretchLeft mouthStretchRight mouthRollLower mouthRollUpper mouthShrugLower
mouthShrugUpper mouthPressLeft mouthPressRight mouthLowerDownLeft mouthLowerDownRight
mouthUpperUpLeft mouthUpperUpRight browDownLeft browDownRight browInnerUp browOuterUpLeft
browOuterUpRight cheekPuff cheekSquintLeft cheekSquintRight noseSneerLeft noseSneerRight tongueOut
""".split())
assert len(ARKIT_NAMES) == 52

_BY_LOWER = {n.lower(): n for n in ARKIT_NAMES}


def arkit_name(name: str) -> str | None:
    """The canonical ARKit name for ``name`` in any case (``EyeBlinkLeft`` -> ``eyeBlinkLeft``),
    or None if it is not one of the 52."""
    return _BY_LOWER.get(name.strip().lower())


# ------------------------------------------------------------------ MediaPipe scores -> ARKit
# MediaPipe's face-landmarker blendshape scores are compressed against ARKit's on the mouth:
# on GRID s1 (grid-s1_train, 800 utterances, 28,637 speech frames, scores minus the speaker's
# rest) jawOpen's 99th percentile is 0.35 and mouthFunnel's 0.02, where an avatar authored for
# ARKit opens its jaw fully at jawOpen 1 and rounds its lips visibly at mouthFunnel 0.4. A
# model captured with MediaPipe (``Model.meta["source"]`` starts with ``"mediapipe"``) is
# therefore put on ARKit's scale per channel: ``gain = ARKIT_SPEECH_PEAK / MEDIAPIPE_P99``
# (the capture's 99th speech percentile goes to the peak an ARKit capture of speech reaches),
# between 1 (never compressed) and MAX_GAIN (so tracker noise is not blown up). Both tables
# are stated here once; a Live Link Face (ARKit) capture keeps its own scale (gain 1).
MEDIAPIPE_P99: dict[str, float] = {
    "jawOpen": 0.348, "mouthClose": 0.142, "mouthFunnel": 0.021, "mouthPucker": 0.522,
    "mouthLowerDown": 0.0405, "mouthUpperUp": 0.0075, "mouthStretch": 0.0325,
    "mouthRollUpper": 0.189, "mouthPress": 0.089,
}
ARKIT_SPEECH_PEAK: dict[str, float] = {
    "jawOpen": 0.65, "mouthClose": 0.30, "mouthFunnel": 0.40, "mouthPucker": 0.70,
    "mouthLowerDown": 0.40, "mouthUpperUp": 0.30, "mouthStretch": 0.30,
    "mouthRollUpper": 0.30, "mouthPress": 0.30,
}
MAX_GAIN = 16.0


def _stem(name: str) -> str:
    """``mouthStretchLeft`` -> ``mouthStretch`` (a Left/Right pair shares one gain)."""
    for side in ("Left", "Right"):
        if name.endswith(side):
            return name[: -len(side)]
    return name


def arkit_gains(channels, source: str | None) -> list[float]:
    """Per channel, the factor that puts a capture's scores on ARKit's scale (1 for a
    channel not in the tables, and for every channel of a capture that is not MediaPipe's)."""
    return list(_gains(tuple(channels), str(source or "").lower().startswith("mediapipe")))


@lru_cache(maxsize=64)
def _gains(channels: tuple[str, ...], mediapipe: bool) -> tuple[float, ...]:
    """``arkit_gains`` once per model's channels (a stream asks it per message)."""
    if not mediapipe:
        return (1.0,) * len(channels)
    out = []
    for c in channels:
        s = _stem(c)
        g = ARKIT_SPEECH_PEAK[s] / MEDIAPIPE_P99[s] if s in MEDIAPIPE_P99 else 1.0
        out.append(float(min(max(g, 1.0), MAX_GAIN)))
    return tuple(out)


# ------------------------------------------------------------------ sealed lips on P, B, M
# ARKit's lips meet when mouthClose equals jawOpen (mouthClose closes the lips against the
# jaw's opening). A bilabial's closure is timed from its phone: ``seal_curve`` is 1 over the
# phone but its edges (SEAL_RAMP_S raised-cosine ramps inside it, and always at least one
# frame at 1), and ``seal_lips`` raises mouthClose to jawOpen by it while the lip-parting
# channels (mouthLowerDown, mouthUpperUp, mouthFunnel) give way.
BILABIALS = ("P", "B", "M")
SEAL_RAMP_S = 0.025
LIP_PARTING = ("mouthLowerDownLeft", "mouthLowerDownRight", "mouthUpperUpLeft", "mouthUpperUpRight",
               "mouthFunnel")


def seal_curve(times: np.ndarray, segments, fps: float) -> np.ndarray:
    """(T,) closure of the lips in [0, 1] at ``times`` over the P/B/M of ``segments``
    (dicts with ``phoneme``, ``start``, ``end``)."""
    t = np.asarray(times, dtype=np.float64)
    out = np.zeros(t.shape)
    half_frame = 0.5 / fps
    for s in segments:
        if s["phoneme"] not in BILABIALS:
            continue
        a, z = float(s["start"]), float(s["end"])
        r = min(SEAL_RAMP_S, 0.25 * (z - a))
        mid = 0.5 * (a + z)
        p0, p1 = min(a + r, mid - half_frame), max(z - r, mid + half_frame)   # the plateau
        x = np.where((t >= p0) & (t <= p1), 1.0, 0.0)
        up = (t >= p0 - r) & (t < p0)
        x[up] = np.sin(0.5 * np.pi * (t[up] - (p0 - r)) / r) ** 2
        down = (t > p1) & (t <= p1 + r)
        x[down] = np.cos(0.5 * np.pi * (t[down] - p1) / r) ** 2
        np.maximum(out, x, out=out)
    return out


def seal_lips(out: np.ndarray, channels, seal: np.ndarray) -> None:
    """Raise ``mouthClose`` to ``jawOpen`` by ``seal`` (T,) in place in ``out`` (T, C), the
    lip-parting channels scaled by ``1 - seal``; a channel set without jawOpen and
    mouthClose is left as it is."""
    index = {c: j for j, c in enumerate(channels)}
    if "jawOpen" not in index or "mouthClose" not in index:
        return
    jaw, close = index["jawOpen"], index["mouthClose"]
    out[:, close] = (1.0 - seal) * out[:, close] + seal * out[:, jaw]    # = jawOpen when sealed
    for c in LIP_PARTING:
        if c in index:
            out[:, index[c]] *= 1.0 - seal
