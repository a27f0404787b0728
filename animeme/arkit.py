"""The 52 ARKit blendshape names, in Apple's / Live Link Face's order, and name mapping.

Channel names are lowerCamelCase (``eyeBlinkLeft``), as ARKit's Swift API, MediaPipe's
blendshape categories and most avatar rigs spell them. Live Link Face writes the same names
capitalised (``EyeBlinkLeft``). MediaPipe gives 51 of the 52 (no ``tongueOut``) plus its own
``_neutral``; a video capture fills ``tongueOut`` with 0 and says so in the channel-set meta.
"""

from __future__ import annotations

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
