"""What users read and write: text (TTS timings), voice lines, vendor timing files (one
module per format in ``timings``), engine outputs (curves, CSV, GLB) and the evaluation report.

Imports point down to the method (``animeme``) and ``animeme_audio`` only; storage, queue and
HTTP use these.

    text_to_segments(text, model=None, *, engine="auto", voice="en-us") -> TextResult
    audio_to_segments(audio, model=None, *, transcript=None, max_s=None) -> AudioResult
    read_timings(path_or_bytes, fmt=None) -> (segments, inventory)
    render(synthesis, model_ref, fmt, attach=None) -> (bytes, media_type)   fmt: "curves" | "csv" | "glb"
    format_for_path("out.glb") -> "glb"
    warm() -> "espeak-ng" | "cmudict"      # load the text engine before the first request

Typical use::

    result = text_to_segments("Don't be afraid", model)
    syn = synthesize(model, result.segments, fps=60)
    body, media_type = render(syn, "default", "glb")

    out = pipeline.run(model, ref, segments, pipeline.check(model, pipeline.Options()))

    segments, inventory = read_timings("speech.marks")      # Polly -> "visemes:polly"
    syn = synthesize(model, segments, fps=60, inventory=inventory)

See docs/formats.md.
"""

import importlib
from typing import Any

# name -> the module that defines it; imported on first use, so that ``import
# animeme_formats.pipeline`` (the CLI's and the worker's path) does not load the text,
# timing-file and audio readers it does not need
_LAZY = {
    "AudioResult": "audio", "audio_to_segments": "audio",
    "OUTPUT_FORMATS": "outputs", "curves_document": "outputs", "format_for_path": "outputs",
    "render": "outputs",
    "TextResult": "text", "text_to_segments": "text", "warm": "text",
    "read_timings": "timings",
}
__all__ = ["AudioResult", "OUTPUT_FORMATS", "audio_to_segments", "TIMING_FORMATS", "TextResult",
           "curves_document", "format_for_path", "read_timings", "render", "text_to_segments",
           "warm"]


def __getattr__(name: str) -> Any:
    if name == "TIMING_FORMATS":
        return importlib.import_module("animeme_formats.timings").FORMATS
    if name not in _LAZY:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f"animeme_formats.{_LAZY[name]}"), name)
