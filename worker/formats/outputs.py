"""Curves as JSON or CSV, and the one entry point :func:`render` for every output format.

CSV layouts:

* **ARKit models** (weight models whose channels are ARKit blendshape names, any case): the
  Live Link Face layout, ``Timecode,BlendShapeCount,EyeBlinkLeft,...,TongueOut,HeadYaw,...,
  RightEyeRoll`` - the 52 blendshapes in the app's column order followed by the 9 head/eye
  rotation columns LLF writes (zeros here), ``BlendShapeCount`` = 61. Blendshapes the
  model lacks are 0. ``Timecode`` is ``HH:MM:SS:FF.fff`` (frames at the synthesis fps, with the
  sub-frame fraction), counted from 00:00:00:00.
* **other models**: ``time`` in seconds, then one column per channel under its own name.
"""

from __future__ import annotations

import csv
import io
import json
from typing import Any

import numpy as np

from animeme.errors import InvalidInput

# The column order of the CSV the Live Link Face app records (ARKit names, capitalised). It is
# Unreal's EARFaceBlendShape order except that the app writes JawRight before JawLeft and
# MouthRight before MouthLeft; importers match columns by name, position-based tools by this.
LLF_BLENDSHAPES: tuple[str, ...] = tuple(
    "EyeBlinkLeft EyeLookDownLeft EyeLookInLeft EyeLookOutLeft EyeLookUpLeft EyeSquintLeft "
    "EyeWideLeft EyeBlinkRight EyeLookDownRight EyeLookInRight EyeLookOutRight EyeLookUpRight "
    "EyeSquintRight EyeWideRight JawForward JawRight JawLeft JawOpen MouthClose MouthFunnel "
    "MouthPucker MouthRight MouthLeft MouthSmileLeft MouthSmileRight MouthFrownLeft "
    "MouthFrownRight MouthDimpleLeft MouthDimpleRight MouthStretchLeft MouthStretchRight "
    "MouthRollLower MouthRollUpper MouthShrugLower MouthShrugUpper MouthPressLeft "
    "MouthPressRight MouthLowerDownLeft MouthLowerDownRight MouthUpperUpLeft MouthUpperUpRight "
    "BrowDownLeft BrowDownRight BrowInnerUp BrowOuterUpLeft BrowOuterUpRight CheekPuff "
    "CheekSquintLeft CheekSquintRight NoseSneerLeft NoseSneerRight TongueOut".split()
)
LLF_ROTATIONS: tuple[str, ...] = tuple(
    "HeadYaw HeadPitch HeadRoll LeftEyeYaw LeftEyePitch LeftEyeRoll RightEyeYaw RightEyePitch "
    "RightEyeRoll".split()
)
# ARKit's own spelling (ARFaceAnchor.BlendShapeLocation raw values): lower camel case.
ARKIT_NAMES: tuple[str, ...] = tuple(n[0].lower() + n[1:] for n in LLF_BLENDSHAPES)
_BY_LOWER = {n.lower(): n for n in ARKIT_NAMES}

MEDIA_TYPES = {"json": "application/json", "csv": "text/csv", "glb": "model/gltf-binary"}
OUTPUT_FORMATS = tuple(MEDIA_TYPES)


def arkit_name(channel: str) -> str | None:
    """The ARKit spelling of ``channel`` (``"JawOpen"`` -> ``"jawOpen"``), or None."""
    return _BY_LOWER.get(channel.lower())


def is_arkit(model: Any) -> bool:
    """Whether ``model`` is a weight model whose channels are all ARKit blendshapes."""
    chans = [c for c in model.channels if c != "_neutral"]
    return model.kind == "weights" and bool(chans) and all(arkit_name(c) for c in chans)


def format_for_path(path: str) -> str:
    """Output format from a file name's extension (``x.glb`` -> ``"glb"``)."""
    ext = str(path).rsplit(".", 1)[-1].lower() if "." in str(path) else ""
    if ext not in MEDIA_TYPES:
        raise InvalidInput(f"output {str(path)!r}: extension must be one of "
                           f".{', .'.join(OUTPUT_FORMATS)}")
    return ext


def render(synthesis: Any, model: Any, fmt: str = "json") -> tuple[bytes, str]:
    """Serialise a synthesis for a user: ``(body, media_type)``.

    fmt : "json" (the core's curves document), "csv" (Live Link Face layout for ARKit models,
        else time + one column per channel) or "glb" (glTF 2.0 binary, see
        :mod:`worker.formats.gltf`).
    """
    if fmt == "json":
        doc = synthesis.to_json(model.name, model.channels)
        return json.dumps(doc, separators=(",", ":")).encode(), MEDIA_TYPES["json"]
    if fmt == "csv":
        return to_csv(synthesis, model).encode(), MEDIA_TYPES["csv"] + "; charset=utf-8"
    if fmt == "glb":
        from worker.formats.gltf import to_glb  # pygltflib only when asked for

        return to_glb(synthesis, model), MEDIA_TYPES["glb"]
    raise InvalidInput(f"`output` {fmt!r} is unknown; allowed: {', '.join(OUTPUT_FORMATS)}")


def timecode(t: float, fps: float) -> str:
    """``HH:MM:SS:FF.fff`` for ``t`` seconds at ``fps`` (frames and their fraction)."""
    whole = int(np.floor(t + 1e-9))
    frames = (t - whole) * fps
    h, rem = divmod(whole, 3600)
    m, s = divmod(rem, 60)
    ff = int(np.floor(frames + 1e-6))
    return f"{h:02d}:{m:02d}:{s:02d}:{ff:02d}.{int(round((frames - ff) * 1000)) % 1000:03d}"


def to_csv(synthesis: Any, model: Any) -> str:
    """The CSV text for ``synthesis`` (layout chosen by :func:`is_arkit`)."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    V = np.asarray(synthesis.values, dtype=float)
    if is_arkit(model):
        col = {arkit_name(c): j for j, c in enumerate(model.channels) if arkit_name(c)}
        idx = [col.get(n) for n in ARKIT_NAMES]
        w.writerow(["Timecode", "BlendShapeCount", *LLF_BLENDSHAPES, *LLF_ROTATIONS])
        count = len(LLF_BLENDSHAPES) + len(LLF_ROTATIONS)
        for t, row in zip(synthesis.times, V):
            vals = [f"{row[j]:.6f}" if j is not None else "0" for j in idx]
            w.writerow([timecode(float(t), synthesis.fps), count, *vals, *["0"] * len(LLF_ROTATIONS)])
    else:
        w.writerow(["time", *model.channels])
        for t, row in zip(synthesis.times, V):
            w.writerow([f"{float(t):.6f}", *(f"{v:.6f}" for v in row)])
    return buf.getvalue()
