"""Fixtures of the audio tests: real recorded speech, GRID s1 clips of the committed split's
held-out part (read from ../shared at test time, converted here; no clip is committed)."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
GRID = REPO.parent / "shared" / "corpora" / "grid-s1"
SPLIT = REPO / "model_store" / "models" / "grid-s1-split.json"


@pytest.fixture(scope="session")
def grid() -> Path:
    if not (GRID / "manifest.csv").is_file():
        pytest.skip(f"../shared (GRID s1) is not beside the checkout ({GRID})")
    pytest.importorskip("av")
    pytest.importorskip("pocketsphinx")
    return GRID


@pytest.fixture(scope="session")
def transcripts(grid) -> dict[str, str]:
    with open(grid / "manifest.csv", newline="") as f:
        return {r["id"]: r["transcript"] for r in csv.DictReader(f)}


@pytest.fixture(scope="session")
def heldout_ids() -> list[str]:
    """The committed split's held-out clips (the default models never saw them)."""
    return json.loads(SPLIT.read_text())["heldout"]


def encode(x: np.ndarray, rate: int, fmt: str, *, to_rate: int | None = None,
           channels: int = 1) -> bytes:
    """int16 mono ``x`` at ``rate`` -> a file in ``fmt`` ("wav", "flac", "mp3", "ogg"
    (Opus)), resampled to ``to_rate`` and duplicated to ``channels``, by PyAV."""
    import av

    codec = {"wav": "pcm_s16le", "flac": "flac", "mp3": "mp3", "ogg": "libopus"}[fmt]
    buf = io.BytesIO()
    out_rate = to_rate or rate
    layout = "stereo" if channels == 2 else "mono"
    with av.open(buf, "w", format=fmt) as c:
        s = c.add_stream(codec, rate=out_rate)
        s.layout = layout
        fmt_in = s.codec_context.codec.audio_formats[0].name if s.codec_context.codec.audio_formats else "s16"
        res = av.AudioResampler(format=fmt_in, layout=layout, rate=out_rate)
        frame = av.AudioFrame.from_ndarray(x.reshape(1, -1).astype(np.int16), format="s16",
                                           layout="mono")
        frame.sample_rate = rate
        for f in res.resample(frame) + res.resample(None):
            for p in s.encode(f):
                c.mux(p)
        for p in s.encode(None):
            c.mux(p)
    return buf.getvalue()


def wav(x: np.ndarray, rate: int = 16000) -> bytes:
    """int16 mono ``x`` -> a WAV file (standard library)."""
    import wave

    buf = io.BytesIO()
    with wave.open(buf, "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(rate)
        w.writeframes(np.ascontiguousarray(x, dtype="<i2").tobytes())
    return buf.getvalue()


@pytest.fixture(scope="session")
def clip(grid, heldout_ids, transcripts):
    """The first held-out clip: (id, its video path, 16 kHz int16 samples, transcript)."""
    from animeme_audio.decode import decode_audio

    cid = heldout_ids[0]
    video = grid / "video" / f"{cid}.mp4"
    return cid, video, decode_audio(video), transcripts[cid]
