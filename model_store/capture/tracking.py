"""``ingest-video`` stage 1, one clip per worker process: face tracking through the cache
(``extract``), short tracking losses interpolated, the frames put on a uniform time grid, and
phone alignment of the audio (``align``) cross-checked against given word alignments.

The result (:class:`ClipResult`) is in face axes and image units; stage 2 (``assembly``)
head-aligns it in millimetres.
"""

from __future__ import annotations

import multiprocessing as mp
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field

import numpy as np

from animeme.arkit import ARKIT_NAMES
from animeme.errors import AnimemeError, CaptureError
from animeme_audio.normalize import spoken_words
from model_store.capture import headalign
from model_store.capture.discovery import Clip
from model_store.capture.extract import extract_clip


@dataclass(frozen=True)
class Options:
    """Ingest settings (defaults are the measured choices of docs/capture.md)."""

    max_gap_s: float = 0.2           # longest tracking loss that is interpolated
    max_disagreement_s: float = 0.1  # mean word-boundary disagreement above which a clip is skipped
    filter_window: int = 5           # Savitzky-Golay window (frames); 0 or 1 = no filtering
    filter_order: int = 2
    max_stable_rms_mm: float = 3.0   # stable points this far off the neutral face: a bad frame
    max_bad_share: float = 0.1       # more bad frames than this share: skip the clip
    turn_mm: float = 1.5             # stable points this far off after the similarity fit: a turn
    same_speaker_mm: float = 3.0     # rest faces further apart than this: another speaker
    min_video_cover: float = 0.9     # the frames must span this share of the clip's sound
    snap_to_given_words: bool = False  # phones moved onto given word boundaries (measured worse on GRID)
    bundle: str | None = None
    cache: str | None = None



@dataclass
class ClipResult:
    """Stage-1 output of one clip (face axes, image units; not yet head-aligned)."""

    id: str
    ok: bool
    reason: str | None = None
    fps: float = 0.0
    P: np.ndarray | None = None            # (T, 478, 3) interpolated landmarks
    blend: np.ndarray | None = None        # (T, 52) ARKit-ordered scores
    phones: list = field(default_factory=list)
    words: list = field(default_factory=list)
    disagreement_s: float | None = None
    n_interpolated: int = 0
    track_s: float = 0.0
    align_s: float = 0.0
    cached: bool = False
    turn_frames: int = 0                 # frames aligned with a head turn's foreshortening removed
    dropped_frames: list = field(default_factory=list)  # [[first, last]] replaced as implausible (stage 2)



_ALIGNER = None


def _aligner():
    global _ALIGNER
    if _ALIGNER is None:
        from model_store.capture.align import PhoneAligner

        _ALIGNER = PhoneAligner()
    return _ALIGNER


def fill_gaps(values: np.ndarray, detected: np.ndarray, max_gap: int) -> tuple[np.ndarray, int]:
    """Linearly interpolate undetected frames of ``values`` (T, ...) along time.

    Losses at the clip's ends hold the nearest detected frame. Returns the filled array and
    the number of filled frames; raises CaptureError if a loss is longer than ``max_gap``
    frames or nothing was detected.
    """
    T = len(detected)
    if not detected.any():
        raise CaptureError("no face detected in any frame")
    start, longest = _longest_run(~detected)
    if longest > max_gap:
        where = ("at the start" if start == 0 else "at the end" if start + longest == T
                 else "mid-clip")
        raise CaptureError(f"tracking lost for {longest} consecutive frames {where} (frames "
                           f"{start}-{start + longest - 1}; max {max_gap})")
    if detected.all():
        return values, 0
    t = np.arange(T)
    flat = values.reshape(T, -1).astype(np.float64)
    good = np.flatnonzero(detected)
    for j in range(flat.shape[1]):
        flat[:, j] = np.interp(t, good, flat[good, j])
    return flat.reshape(values.shape).astype(values.dtype), int((~detected).sum())


def _longest_run(mask: np.ndarray) -> tuple[int, int]:
    """``(start, length)`` of the longest run of True in ``mask``."""
    best, best_start, run = 0, 0, 0
    for i, m in enumerate(mask):
        run = run + 1 if m else 0
        if run > best:
            best, best_start = run, i - run + 1
    return best_start, best


COMMON_RATES = (23.976, 24.0, 25.0, 29.97, 30.0, 48.0, 50.0, 59.94, 60.0)


def nominal_fps(times: np.ndarray, stream_fps: float) -> float:
    """The frame rate to resample to, snapped to a common rate within 2 %.

    A first period is the mean interval over intervals within 0.5-1.5x the median (dropped
    frames and stalls left out). Each interval then counts ``round(d / period)`` frame slots;
    the least-squares slope of the times over their slot numbers is the period, free of the
    jitter and of the drops (a variable-frame-rate stream's average rate is lowered by its
    drops; this is not). Falls back to ``stream_fps`` for fewer than 3 frames.
    """
    t = np.asarray(times, np.float64)
    d = np.diff(t)
    if len(t) < 3 or np.median(d) <= 0:
        return float(stream_fps)
    med = float(np.median(d))
    p0 = float(d[(d > 0.5 * med) & (d < 1.5 * med)].mean())
    slots = np.concatenate([[0.0], np.cumsum(np.maximum(1.0, np.round(d / p0)))])
    fps = 1.0 / float(np.polyfit(slots, t, 1)[0])
    best = min(COMMON_RATES, key=lambda r: abs(r - fps))
    return best if abs(best - fps) <= 0.02 * best else fps


def to_uniform_grid(times: np.ndarray, fps: float, *arrays: np.ndarray,
                    tol_frames: float = 0.25) -> tuple[np.ndarray, ...]:
    """Resample per-frame ``arrays`` (T, ...) from frame ``times`` onto ``t0 + k / fps``.

    A constant-frame-rate video (every frame within ``tol_frames`` of its grid time, none
    missing) is returned as is; a variable-frame-rate one (phone cameras) is linearly
    interpolated, so that frame k of the corpus really is at ``k / fps``.
    """
    rel = (np.asarray(times, np.float64) - times[0]) * fps
    n = int(np.floor(rel[-1] + 0.5)) + 1
    if len(rel) == n and np.abs(rel - np.arange(n)).max() <= tol_frames:
        return arrays
    grid = np.arange(n, dtype=np.float64)
    out = []
    for A in arrays:
        flat = A.reshape(len(A), -1).astype(np.float64)
        R = np.stack([np.interp(grid, rel, flat[:, j]) for j in range(flat.shape[1])], axis=1)
        out.append(R.reshape((n,) + A.shape[1:]).astype(A.dtype))
    return tuple(out)


def arkit_from_mediapipe(scores: np.ndarray, names: list[str]) -> np.ndarray:
    """(T, K) MediaPipe blendshape scores -> (T, 52) in ARKIT_NAMES order (tongueOut = 0)."""
    idx = {n: i for i, n in enumerate(names)}
    out = np.zeros((scores.shape[0], len(ARKIT_NAMES)), np.float32)
    for j, n in enumerate(ARKIT_NAMES):
        if n in idx:
            out[:, j] = scores[:, idx[n]]
    return out


def check_video_cover(n_frames: int, fps: float, audio_s: float, min_cover: float) -> None:
    """Raise CaptureError when ``n_frames`` at ``fps`` span less than ``min_cover`` of the
    ``audio_s`` seconds of sound from the first frame on: a truncated or damaged video
    would otherwise become a few frames of face for a whole sentence."""
    video_s = n_frames / fps
    if video_s < min_cover * audio_s:
        raise CaptureError(f"video too short: its {n_frames} frame(s) cover {video_s:.2f} s of "
                           f"the clip's {audio_s:.2f} s of sound (at least {min_cover:.0%} "
                           "needed; a truncated or damaged video?)")


def process_clip(clip: Clip, opts: Options) -> ClipResult:
    """Stage 1 for one clip; any failure becomes ``ok=False`` with the reason."""
    try:
        return _process_clip(clip, opts)
    except AnimemeError as exc:
        return ClipResult(clip.id, False, str(exc))
    except Exception as exc:  # noqa: BLE001 -- one bad clip must not end a 900-clip run
        return ClipResult(clip.id, False, f"unexpected {type(exc).__name__}: {exc}")


def _process_clip(clip: Clip, opts: Options) -> ClipResult:
    from model_store.capture.align import (SAMPLE_RATE, read_audio, read_grid_align,
                                           snap_to_words, word_boundary_disagreement)

    if not clip.transcript:
        raise CaptureError("no transcript (manifest.csv row or ID.txt beside the video)")
    t0 = time.perf_counter()
    track, cached = extract_clip(clip.video, bundle=opts.bundle, cache=opts.cache, sha256=clip.sha256)
    t1 = time.perf_counter()
    max_gap = int(round(opts.max_gap_s * track.fps))
    P, n_fill = fill_gaps(track.landmarks, track.detected, max_gap)
    blend, _ = fill_gaps(track.blendshapes, track.detected, max_gap)
    fps = nominal_fps(track.times, track.fps)
    P, blend = to_uniform_grid(track.times, fps, P, blend)
    duration = len(P) / fps
    audio = read_audio(clip.video, start_at=float(track.times[0]))
    check_video_cover(len(P), fps, len(audio) / SAMPLE_RATE, opts.min_video_cover)
    alignment = _aligner().align(audio, " ".join(spoken_words(clip.transcript)), duration)
    t2 = time.perf_counter()
    dis, phones = None, alignment.phones
    if clip.words:
        given = read_grid_align(clip.words)
        dis = word_boundary_disagreement(alignment.words, given)
        if dis is not None and dis > opts.max_disagreement_s:
            raise CaptureError(
                f"pocketsphinx disagrees with the given word alignment by {dis * 1000:.0f} ms on "
                f"average (max {opts.max_disagreement_s * 1000:.0f} ms)")
        if opts.snap_to_given_words:
            phones = snap_to_words(alignment.phones, alignment.words, given, duration) or phones
    return ClipResult(
        clip.id, True, fps=fps, P=headalign.to_face_axes(P.astype(np.float32)),  # float32: 900 clips ~ 390 MB
        blend=arkit_from_mediapipe(blend, track.blendshape_names), phones=phones,
        words=alignment.words, disagreement_s=dis, n_interpolated=n_fill,
        track_s=t1 - t0, align_s=t2 - t1, cached=cached)




def run_stage1(clips: list[Clip], opts: Options, jobs: int = 1, progress: bool = True) -> list[ClipResult]:
    """``process_clip`` over ``clips`` with ``jobs`` worker processes (results in clip order)."""
    from tqdm import tqdm

    bar = tqdm(total=len(clips), desc="ingest", unit="clip", disable=not progress)
    out: dict[str, ClipResult] = {}
    if jobs <= 1:
        for c in clips:
            out[c.id] = process_clip(c, opts)
            bar.update()
    else:
        # spawn, not fork: a parent that already ran MediaPipe or pocketsphinx (a test, a
        # notebook) holds their threads' locks, and forked children deadlock on them.
        with ProcessPoolExecutor(max_workers=jobs, mp_context=mp.get_context("spawn")) as pool:
            futs = {pool.submit(process_clip, c, opts): c for c in clips}
            for f in as_completed(futs):
                out[futs[f].id] = f.result()
                bar.update()
    bar.close()
    return [out[c.id] for c in clips]
