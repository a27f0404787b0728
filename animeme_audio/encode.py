"""Speech audio for a browser: mono int16 samples -> Ogg Opus (PyAV's libopus).

eSpeak NG's 22.05 kHz WAV of a 4 s line is 176 kB and gzip takes only 30-40 % off it (its
pauses); Opus at 32 kbit/s is 17 kB and sounds the same for speech. Opus runs at 48 kHz
(libopus takes 8-48 kHz input), so the samples are resampled to 48 kHz first.
"""

from __future__ import annotations

import io

import numpy as np

OPUS_RATE = 48000
OPUS_BITRATE = 32000


def to_ogg_opus(x: np.ndarray, rate: int, bitrate: int = OPUS_BITRATE) -> bytes:
    """Ogg Opus bytes of mono int16 samples ``x`` (N,) at ``rate`` Hz."""
    import av

    buf = io.BytesIO()
    with av.open(buf, "w", format="ogg") as out:
        stream = out.add_stream("libopus", rate=OPUS_RATE, layout="mono")
        stream.bit_rate = bitrate
        frame = av.AudioFrame.from_ndarray(np.ascontiguousarray(x, dtype=np.int16)[None, :],
                                           format="s16", layout="mono")
        frame.sample_rate = rate
        resampler = av.AudioResampler(format="s16", layout="mono", rate=OPUS_RATE)
        for part in [*resampler.resample(frame), *resampler.resample(None)]:
            for packet in stream.encode(part):
                out.mux(packet)
        for packet in stream.encode(None):
            out.mux(packet)
    return buf.getvalue()


def wav_samples(wav: bytes) -> tuple[np.ndarray, int]:
    """(mono int16 samples, rate) of a PCM WAV as eSpeak NG writes it (16-bit mono)."""
    import wave

    with wave.open(io.BytesIO(wav)) as w:
        if w.getsampwidth() != 2 or w.getnchannels() != 1:
            raise ValueError("wav_samples reads 16-bit mono PCM only")
        return np.frombuffer(w.readframes(w.getnframes()), dtype="<i2"), w.getframerate()
