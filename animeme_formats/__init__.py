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

    segments, inventory = read_timings("speech.marks")      # Polly -> "visemes:polly"
    syn = synthesize(model, segments, fps=60, inventory=inventory)

See docs/formats.md.
"""

from animeme_formats.audio import AudioResult, audio_to_segments
from animeme_formats.outputs import OUTPUT_FORMATS, curves_document, format_for_path, render
from animeme_formats.text import TextResult, text_to_segments, warm
from animeme_formats.timings import FORMATS as TIMING_FORMATS
from animeme_formats.timings import read_timings

__all__ = ["AudioResult", "OUTPUT_FORMATS", "audio_to_segments", "TIMING_FORMATS", "TextResult", "curves_document", "format_for_path", "read_timings",
           "render", "text_to_segments", "warm"]
