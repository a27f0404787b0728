"""Any audio file (WAV, FLAC, MP3, OGG/Opus, the audio track of a video) -> mono int16 samples.

PyAV (FFmpeg in the wheel) reads the container from a path or from bytes in memory, so an
upload is never written to disk; its resampler converts any rate and channel layout.
"""

from __future__ import annotations

import io
import os

import numpy as np

from animeme.errors import InvalidInput, UndecodableAudio

SAMPLE_RATE = 16000


class AudioTooLong(InvalidInput):
    """The audio lasts longer than the caller's bound (``max_s``); ``seconds`` is how long."""

    def __init__(self, seconds: float, max_s: float) -> None:
        super().__init__(f"the audio lasts {seconds:.1f} s or more; at most {max_s:g} s are allowed")
        self.seconds, self.max_s = seconds, max_s

    def __reduce__(self):  # pickled back from the aligner process with its two numbers
        return type(self), (self.seconds, self.max_s)


def _open(source: str | os.PathLike | bytes, what: str):
    import av

    try:
        return av.open(io.BytesIO(source) if isinstance(source, (bytes, bytearray)) else str(source))
    except (av.error.FFmpegError, OSError, ValueError) as exc:
        raise UndecodableAudio(f"{what} cannot be decoded as audio ({type(exc).__name__}: "
                               f"{getattr(exc, 'strerror', None) or exc})") from None


def decode_audio(source: str | os.PathLike | bytes, rate: int = SAMPLE_RATE, *,
                 start_at: float | None = None, max_s: float | None = None,
                 what: str = "`audio`") -> np.ndarray:
    """Decode the first audio stream of ``source`` (a path, or the file's bytes) to mono
    int16 at ``rate`` Hz.

    With ``start_at`` (seconds on the container's timeline, e.g. the first video frame's
    time) the samples are trimmed or zero-padded so that sample 0 is at ``start_at``: then
    alignment times are video times even when the two streams start apart. With ``max_s``,
    decoding stops as soon as the audio is known to be longer (AudioTooLong). ``what`` names
    the input in messages. Raises UndecodableAudio for anything that is not readable audio.

    Returns
    -------
    x : (N,) int16 array
    """
    import av

    container = _open(source, what)
    limit = None if max_s is None else int(max_s * rate)
    with container:
        if not container.streams.audio:
            raise UndecodableAudio(f"{what} has no audio stream")
        stream = container.streams.audio[0]
        if max_s is not None and stream.duration and stream.time_base:
            if float(stream.duration * stream.time_base) > max_s + 0.5:
                raise AudioTooLong(float(stream.duration * stream.time_base), max_s)
        resampler = av.AudioResampler(format="s16", layout="mono", rate=rate)
        chunks, first_time, n = [], None, 0
        try:
            for frame in container.decode(stream):
                if first_time is None and frame.time is not None:
                    first_time = float(frame.time)
                for g in resampler.resample(frame):
                    chunks.append(g.to_ndarray().reshape(-1))
                    n += len(chunks[-1])
                if limit is not None and n > limit:
                    raise AudioTooLong(n / rate, float(max_s))
            chunks.extend(g.to_ndarray().reshape(-1) for g in resampler.resample(None))
        except av.error.FFmpegError as exc:
            raise UndecodableAudio(f"{what} cannot be decoded as audio ({exc})") from None
    if not chunks or sum(len(c) for c in chunks) == 0:
        raise UndecodableAudio(f"{what}: the audio stream decoded to no samples")
    x = np.concatenate(chunks).astype(np.int16)
    if start_at is not None and first_time is not None:
        shift = int(round((first_time - start_at) * rate))
        x = np.concatenate([np.zeros(shift, np.int16), x]) if shift > 0 else x[-shift:]
    return x


def speech_level_db(x: np.ndarray, rate: int = SAMPLE_RATE, frame_s: float = 0.02) -> float:
    """Loudness of the loudest 10 % of ``frame_s`` frames in dB full scale (-inf: digital zero).

    A voice line is speech when this is well above the noise floor; pure silence, room tone
    and a muted track are far below (``animeme_formats.audio`` uses -45 dBFS).
    """
    n = max(1, int(rate * frame_s))
    k = len(x) // n
    if k == 0:
        return float("-inf")
    frames = x[: k * n].astype(np.float64).reshape(k, n) / 32768.0
    rms = np.sqrt(np.mean(frames ** 2, axis=1))
    top = np.quantile(rms, 0.9)
    with np.errstate(divide="ignore"):  # log10(0) is -inf: digital silence
        return float(20 * np.log10(top))
