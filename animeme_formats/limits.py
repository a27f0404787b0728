"""The size limits of a synthesis request, wherever its phones are known: in the API (timed
phones, text or a voice line timed there, a stream so far) or in the worker (a long text the
worker times itself, ``worker.job_functions.synthesize_job``).

``limits`` is anything with the attributes ``max_phonemes``, ``max_duration_s`` and
``max_output_values``: the service's ``Settings``, or ``as_limits`` of the dict a queued job
carries (``job_limits``). A violation is a ``LimitExceeded`` (422) naming the setting.
"""

from __future__ import annotations

import math
from types import SimpleNamespace
from typing import Any

from animeme.errors import LimitExceeded

NAMES = ("max_phonemes", "max_duration_s", "max_output_values")


def job_limits(settings: Any) -> dict[str, float]:
    """What a queued job that times its own phones needs of the settings (JSON)."""
    return {k: getattr(settings, k) for k in NAMES}


def as_limits(stored: dict[str, Any]) -> Any:
    return SimpleNamespace(**{k: stored[k] for k in NAMES})


def size_limits(limits: Any, n: int, count: str, duration: float, lasts: str) -> None:
    """``max_phonemes`` and ``max_duration_s`` (a request's, or a stream's so far);
    ``count``/``lasts`` say what was sent."""
    if n > limits.max_phonemes:
        raise LimitExceeded("max_phonemes", f"{count}; the limit `max_phonemes` is "
                            f"{limits.max_phonemes}")
    if duration > limits.max_duration_s:
        raise LimitExceeded("max_duration_s", f"{lasts}; the limit `max_duration_s` is "
                            f"{limits.max_duration_s:g} s")


def segment_limits(limits: Any, segments: list, what: str, fps: float,
                   n_channels: int) -> float:
    """All three limits for ``segments`` (``what``: "`text` gives", ...); the duration."""
    n = len(segments)
    duration = max(seg.end for seg in segments)
    size_limits(limits, n, f"{what} {n} phonemes", duration, f"the utterance lasts {duration:g} s")
    frames = max(1, math.ceil(duration * fps - 1e-9))  # what the synthesis will make
    if frames * n_channels > limits.max_output_values:
        raise LimitExceeded("max_output_values", f"the result would hold {frames} frames x "
                            f"{n_channels} channels = {frames * n_channels} values; the limit "
                            f"`max_output_values` is {limits.max_output_values} (lower `fps`, "
                            "split the utterance, or use a model with fewer channels)")
    return duration
