"""Re-encode real clips for the capture tests and the before/after measurement: another
container, and a head turn made by rotating (and foreshortening) a real clip's frames.

Nothing here is shipped: the clips stay in ../shared, the copies go to a temporary or var/
folder.
"""

from __future__ import annotations

import fractions
from pathlib import Path

import numpy as np

# container suffix -> (video codec, audio codec)
CODECS = {".mp4": ("libx264", "aac"), ".mkv": ("libx264", "aac"), ".webm": ("libvpx", "libopus"),
          ".avi": ("mpeg4", "mp3"), ".mpg": ("mpeg1video", "mp2"), ".flv": ("flv", "mp3"),
          ".mov": ("libx264", "aac")}


def head_turn(k: int, n: int, roll_deg: float = 25.0, yaw_squeeze: float = 0.8):
    """Frame ``k`` of ``n`` of a head turn: roll up to ``roll_deg`` and back, with the face
    foreshortened horizontally down to ``yaw_squeeze`` (a turn away from the camera) at the
    peak; returns the 2x3 affine map about the picture's centre (cv2 convention)."""
    import cv2

    a = np.sin(np.pi * k / max(1, n - 1))          # 0 -> 1 -> 0 over the clip
    return cv2.getRotationMatrix2D((0.0, 0.0), roll_deg * a, 1.0), 1.0 - (1.0 - yaw_squeeze) * a


def turned(frame: np.ndarray, k: int, n: int, **kw) -> np.ndarray:
    """``frame`` (H, W, 3) under ``head_turn(k, n)``, about its centre."""
    import cv2

    h, w = frame.shape[:2]
    M, sx = head_turn(k, n, **kw)
    A = M[:, :2] @ np.diag([sx, 1.0])
    c = np.array([w / 2.0, h / 2.0])
    full = np.hstack([A, (c - A @ c)[:, None]])
    return cv2.warpAffine(frame, full, (w, h), borderMode=cv2.BORDER_REPLICATE)


def reencode(src: str | Path, dst: str | Path, transform=None, rate: int = 25) -> Path:
    """Write ``src``'s frames (through ``transform(frame, k, n)`` if given) and sound to ``dst``,
    in the container its suffix names (``CODECS``)."""
    import av

    from model_store.capture.align import read_audio
    from model_store.capture.extract import decode_frames

    dst = Path(dst)
    vcodec, acodec = CODECS[dst.suffix]
    frames = [f for _, f in decode_frames(src)[1]]
    audio = read_audio(src)
    with av.open(str(dst), "w") as out:
        vs = out.add_stream(vcodec, rate=rate)
        vs.width, vs.height, vs.pix_fmt = frames[0].shape[1], frames[0].shape[0], "yuv420p"
        vs.bit_rate = 2_000_000
        aus = out.add_stream(acodec, rate=48000 if acodec == "libopus" else 16000)
        aus.layout = "mono"
        for k, f in enumerate(frames):
            f = transform(f, k, len(frames)) if transform else f
            for p in vs.encode(av.VideoFrame.from_ndarray(np.ascontiguousarray(f), format="rgb24")):
                out.mux(p)
        for p in vs.encode(None):
            out.mux(p)
        _encode_audio(out, aus, audio)
    return dst


def _encode_audio(out, stream, audio: np.ndarray) -> None:
    """16 kHz int16 mono ``audio`` into ``stream`` (resampled by PyAV to the codec's rate)."""
    import av

    resampler = av.AudioResampler(format=stream.codec_context.format.name, layout="mono",
                                  rate=stream.codec_context.sample_rate)
    size = stream.codec_context.frame_size or 1024
    pts = 0
    chunks = []
    for i in range(0, len(audio), 1024):
        af = av.AudioFrame.from_ndarray(audio[None, i:i + 1024], format="s16", layout="mono")
        af.sample_rate, af.pts, af.time_base = 16000, i, fractions.Fraction(1, 16000)
        chunks += resampler.resample(af)
    chunks += resampler.resample(None)
    fifo = av.AudioFifo()
    for c in chunks:
        c.pts = None
        fifo.write(c)
    while True:
        frame = fifo.read(size) if fifo.samples >= size else fifo.read()
        if frame is None:
            break
        frame.pts, pts = pts, pts + frame.samples
        for p in stream.encode(frame):
            out.mux(p)
    for p in stream.encode(None):
        out.mux(p)
