"""Formats users already have: text (TTS timings), vendor timing files, and engine outputs.

    text_to_segments(text, model=None, *, engine="auto", voice="en-us") -> TextResult
    read_timings(path_or_bytes, fmt=None) -> (segments, inventory)
    render(synthesis, model, fmt) -> (bytes, media_type)        fmt: "json" | "csv" | "glb"

See docs/formats.md.
"""

from worker.formats.text import TextResult, text_to_segments
from worker.formats.timings import FORMATS as TIMING_FORMATS, read_timings

__all__ = ["TextResult", "text_to_segments", "read_timings", "TIMING_FORMATS"]
