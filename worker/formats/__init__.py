"""Formats users already have: text (TTS timings), vendor timing files, and engine outputs.

    text_to_segments(text, model=None, *, engine="auto", voice="en-us") -> TextResult
    read_timings(path_or_bytes, fmt=None) -> (segments, inventory)
    render(synthesis, model, fmt) -> (bytes, media_type)        fmt: "json" | "csv" | "glb"
    format_for_path("out.glb") -> "glb"
    warm() -> "espeak-ng" | "cmudict"      # load the text engine before the first request

Typical use::

    result = text_to_segments("Don't be afraid", model)
    syn = synthesize(model, result.segments, fps=60)
    body, media_type = render(syn, model, "glb")

    segments, inventory = read_timings("speech.marks")      # Polly -> "visemes:polly"
    syn = synthesize(model, segments, fps=60, inventory=inventory)

See docs/formats.md.
"""

from worker.formats.outputs import OUTPUT_FORMATS, format_for_path, render
from worker.formats.text import TextResult, text_to_segments, warm
from worker.formats.timings import FORMATS as TIMING_FORMATS
from worker.formats.timings import read_timings

__all__ = ["OUTPUT_FORMATS", "TIMING_FORMATS", "TextResult", "format_for_path", "read_timings",
           "render", "text_to_segments", "warm"]
