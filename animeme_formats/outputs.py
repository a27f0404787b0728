"""The one render: a synthesis as the curves document (JSON), CSV or GLB (:func:`render`).

The curves document (the CLI's OUT.json and the API's reply) is built once, from the array:
``frames`` is the (T, C) channel values rounded to 5 decimals in float64 (float32 values
print with float64 noise, 2.6x the bytes) and serialised by orjson straight from numpy.

Its compact form for points models (``frames="basis"``, :data:`FRAME_FORMS`) carries, instead
of ``frames``, ``basis``: the basis weights (T, N) and the basis (``x0`` (C,), ``B`` (N, C))
once, all float32 (printed in the shortest form that reads back to the same float32), so
``x0 + weights @ B`` is ``frames`` (docs/formats.md): a landmark model has ~1400 channels and
~20 basis vectors, so the document is ~30x smaller.

CSV layouts:

* **ARKit models** (weight models whose channels are ARKit blendshape names, any case): the
  Live Link Face layout, ``Timecode,BlendShapeCount,EyeBlinkLeft,...,TongueOut,HeadYaw,...,
  RightEyeRoll`` - the 52 blendshapes in the app's column order followed by the 9 head/eye
  rotation columns LLF writes (zeros here), ``BlendShapeCount`` = 61. Blendshapes the
  model lacks are 0. ``Timecode`` is ``HH:MM:SS:FF.fff`` (frames at the synthesis fps, with the
  sub-frame fraction), counted from 00:00:00:00.
* **other models**: ``time`` in seconds, then one column per channel under its own name.
* **visemes** (``channels: "visemes"``): ``time``, then the 15 ``viseme_*`` columns;
  ``"both"`` on an ARKit model: the Live Link Face layout followed by the 15 viseme columns.

A driven synthesis (``animeme.drive``) names its own columns (``synthesis.channels``); the
curves document then also carries ``drive``: the options used and the blinks placed.
"""

from __future__ import annotations

import csv
import io
from typing import Any

import numpy as np
import orjson

from animeme.arkit import ARKIT_NAMES, arkit_name
from animeme.errors import InvalidInput

# The column order of the CSV the Live Link Face app records: the 52 ARKit names of
# ``animeme.arkit`` (the app's own order) capitalised, then the 9 head/eye rotations.
LLF_BLENDSHAPES: tuple[str, ...] = tuple(n[0].upper() + n[1:] for n in ARKIT_NAMES)
LLF_ROTATIONS: tuple[str, ...] = tuple(
    "HeadYaw HeadPitch HeadRoll LeftEyeYaw LeftEyePitch LeftEyeRoll RightEyeYaw RightEyePitch "
    "RightEyeRoll".split()
)

MEDIA_TYPES = {"curves": "application/json", "csv": "text/csv; charset=utf-8",
               "glb": "model/gltf-binary"}
OUTPUT_FORMATS = tuple(MEDIA_TYPES)
_EXTENSIONS = {"json": "curves", "csv": "csv", "glb": "glb"}
# How the curves document carries the frames: the (T, C) values, or basis weights + basis.
FRAME_FORMS = ("full", "basis")


def is_arkit(model: Any) -> bool:
    """Whether ``model`` is a weight model whose channels are all ARKit blendshapes."""
    chans = [c for c in model.channels if c != "_neutral"]
    return model.kind == "weights" and bool(chans) and all(arkit_name(c) for c in chans)


def format_for_path(path: str) -> str:
    """Output format from a file name's extension (``x.glb`` -> ``"glb"``, ``x.json`` ->
    ``"curves"``)."""
    ext = str(path).rsplit(".", 1)[-1].lower() if "." in str(path) else ""
    if ext not in _EXTENSIONS:
        raise InvalidInput(f"output {str(path)!r}: extension must be one of "
                           f".{', .'.join(_EXTENSIONS)}")
    return _EXTENSIONS[ext]


def check_frames(model: Any, frames: str, fmt: str = "curves") -> None:
    """Validate the ``frames`` option (:data:`FRAME_FORMS`) for ``model`` and output ``fmt``.

    ``"basis"`` needs the curves reply of a points model: a weights model's curves are the
    avatar layer's (clipped, neutral-relative, visemes), not a linear map of the weights.
    """
    if frames not in FRAME_FORMS:
        raise InvalidInput(f"`frames` must be one of {', '.join(FRAME_FORMS)}; got {frames!r}")
    if frames == "full":
        return
    if fmt != "curves":
        raise InvalidInput(f"`frames` 'basis' is a form of the curves reply; with `output` "
                           f"{fmt!r} allowed: full")
    if model.kind != "points":
        raise InvalidInput(f"`frames` 'basis' needs a points model; model {model.name!r} is a "
                           f"{model.kind} model (its curves are not a linear map of the basis "
                           "weights): allowed: full")


def _frames_fields(synthesis: Any, frames: str) -> dict[str, Any]:
    """The document's ``frames`` (rounded (T, C) values) or ``basis`` (float32 weights and
    basis, whose ``x0 + weights @ B`` the model decodes the values from)."""
    if frames == "full":
        return {"frames": np.round(np.asarray(synthesis.values, dtype=np.float64), 5)}
    model = synthesis.model
    return {"basis": {name: np.asarray(a, dtype=np.float32) for name, a in
                      (("x0", model.x0), ("B", model.B), ("weights", synthesis.weights))}}


def curves_document(synthesis: Any, model_ref: str, attach: dict[str, Any] | None = None,
                    frames: str = "full") -> dict:
    """The curves document: model, method, fps, duration, inventory, lam, clipped, channels,
    frames ((T, C) float64 array) or, with ``frames="basis"`` (points models), basis
    (``x0`` (C,), ``B`` (N, C), ``weights`` (T, N), float32), phonemes, plus the ``attach``
    fields (text input: ``text``, ``text_path``, ``audio``)."""
    doc = {
        "model": model_ref, "method": synthesis.method, "fps": synthesis.fps,
        "duration": synthesis.duration, "inventory": synthesis.inventory,
        "lam": synthesis.lam, "clipped": synthesis.clipped,
        "channels": list(synthesis.channels),
        **_frames_fields(synthesis, frames),
        "phonemes": synthesis.segments,
    }
    if synthesis.extras:
        doc["drive"] = synthesis.extras
    return doc | (attach or {})


def glb_extras(synthesis: Any, attach: dict[str, Any] | None) -> dict[str, Any]:
    """What a GLB's ``asset.extras`` carries besides its model, method, fps and units: the
    phones with their times (a player labels its timeline with them, and re-times another
    model's request from them) and the ``attach`` summaries (``text``, ``text_path``,
    ``audio_input``), never the speech audio itself (its own resource: ``GET /v1/speech``)."""
    return {"phonemes": synthesis.segments} | {k: v for k, v in (attach or {}).items()
                                                if k != "audio"}


def render(synthesis: Any, model_ref: str, fmt: str = "curves",
           attach: dict[str, Any] | None = None, frames: str = "full") -> tuple[bytes, str]:
    """Serialise a synthesis for a user: ``(body, media_type)``.

    fmt : "curves" (:func:`curves_document` as JSON, with ``attach``), "csv" (Live Link Face
        layout for ARKit models, else time + one column per channel) or "glb" (glTF 2.0
        binary, see :mod:`animeme_formats.gltf`).
    frames : "full" or, for the curves of a points model, "basis" (:func:`check_frames`).
    """
    if frames != "full":
        check_frames(synthesis.model, frames, fmt)
    if fmt == "curves":
        doc = curves_document(synthesis, model_ref, attach, frames)
        return orjson.dumps(doc, option=orjson.OPT_SERIALIZE_NUMPY), MEDIA_TYPES["curves"]
    if fmt == "csv":
        return to_csv(synthesis, synthesis.model).encode(), MEDIA_TYPES["csv"]
    if fmt == "glb":
        from animeme_formats.gltf import to_glb  # pygltflib only when asked for

        return to_glb(synthesis, synthesis.model, glb_extras(synthesis, attach)), MEDIA_TYPES["glb"]
    raise InvalidInput(f"`output` {fmt!r} is not one of: {', '.join(OUTPUT_FORMATS)}")


def output_channels(synthesis: Any, model: Any) -> tuple[str, ...]:
    """Names of ``synthesis.values``' columns: a driven synthesis' own (``animeme.drive``),
    else ``model``'s channels."""
    return tuple(synthesis.channels) if synthesis.driven is not None else tuple(model.channels)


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
    names = list(output_channels(synthesis, model))
    if is_arkit(model) and names[:len(model.channels)] == list(model.channels):
        col = {arkit_name(c): j for j, c in enumerate(model.channels) if arkit_name(c)}
        idx = [col.get(n) for n in ARKIT_NAMES]
        extra = list(range(len(model.channels), len(names)))      # "both": the visemes
        w.writerow(["Timecode", "BlendShapeCount", *LLF_BLENDSHAPES, *LLF_ROTATIONS,
                    *(names[j] for j in extra)])
        count = len(LLF_BLENDSHAPES) + len(LLF_ROTATIONS)
        for t, row in zip(synthesis.times, V):
            vals = [f"{row[j]:.6f}" if j is not None else "0" for j in idx]
            w.writerow([timecode(float(t), synthesis.fps), count, *vals, *["0"] * len(LLF_ROTATIONS),
                        *(f"{row[j]:.6f}" for j in extra)])
    else:
        w.writerow(["time", *names])
        for t, row in zip(synthesis.times, V):
            w.writerow([f"{float(t):.6f}", *(f"{v:.6f}" for v in row)])
    return buf.getvalue()
