"""``ingest-video``: a directory of clips with transcripts -> a corpus with two channel sets.

Per clip (in parallel worker processes): face tracking through the cache (``extract``),
short tracking losses interpolated, phone alignment of the audio (``align``) cross-checked
against given word alignments. Then, in the main process, the corpus's neutral-face template
is made from every clip's leading silence, each clip is head-aligned onto it in millimetres
(``headalign``), lightly filtered, and the corpus is written:

- ``landmarks`` (kind ``points``): 478 MediaPipe points, channels ``p{i}.x/y/z``, mm, face frame;
- ``arkit`` (kind ``weights``): the 52 ARKit blendshape scores, clipped to [0, 1].

A clip that cannot be used is skipped with its reason; the run never stops for one clip.
"""

from __future__ import annotations

import csv
import multiprocessing as mp
import os
import time
from collections import Counter
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy.signal import savgol_filter

from animeme.errors import AnimemeError, CaptureError
from animeme.phones import SIL
from model_store.capture import headalign
from animeme.arkit import ARKIT_NAMES
from model_store.capture.extract import N_LANDMARKS, extract_clip, find_bundle

# MediaPipe lip points (METHOD.md, = the points of FaceLandmarksConnections.FACE_LANDMARKS_LIPS)
LIP_POINTS = (0, 13, 14, 17, 37, 39, 40, 61, 78, 80, 81, 82, 84, 87, 88, 91, 95, 146, 178, 181,
              185, 191, 267, 269, 270, 291, 308, 310, 311, 312, 314, 317, 318, 321, 324, 375, 402,
              405, 409, 415)
CLOSURE_PAIR = (13, 14)
SCALE_REFERENCE = ("outer eye corners (MediaPipe points 33 and 263) of the neutral face set to "
                   "90 mm; origin at the neutral face's centroid; x right (image), y up, z towards "
                   "the camera")


@dataclass(frozen=True)
class Options:
    """Ingest settings (defaults are the measured choices of docs/capture.md)."""

    max_gap_s: float = 0.2           # longest tracking loss that is interpolated
    max_disagreement_s: float = 0.1  # mean word-boundary disagreement above which a clip is skipped
    filter_window: int = 5           # Savitzky-Golay window (frames); 0 or 1 = no filtering
    filter_order: int = 2
    max_stable_rms_mm: float = 3.0   # stable points this far off the neutral face: a bad frame
    max_bad_share: float = 0.1       # more bad frames than this share: skip the clip
    min_video_cover: float = 0.9     # the frames must span this share of the clip's sound
    snap_to_given_words: bool = False  # phones moved onto given word boundaries (measured worse on GRID)
    bundle: str | None = None
    cache: str | None = None


@dataclass(frozen=True)
class Clip:
    id: str
    video: str
    transcript: str | None
    words: str | None = None      # path of a GRID-style .align word alignment
    sha256: str | None = None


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


# ----------------------------------------------------------------------------- discovery


def discover_clips(root: str | os.PathLike) -> list[Clip]:
    """Clips of ``root``: GRID layout (``manifest.csv``, ``video/``, ``align/``) or ``ID.mp4``
    files with ``ID.txt`` transcripts (and optional ``ID.align``) side by side.

    Raises CaptureError if the directory holds no videos.
    """
    root = Path(root)
    if not root.is_dir():
        raise CaptureError(f"{root} is not a directory")
    vdir = root / "video" if (root / "video").is_dir() else root
    adir = root / "align" if (root / "align").is_dir() else vdir
    manifest = _read_manifest(root / "manifest.csv")
    clips = []
    for video in sorted(vdir.glob("*.mp4")) + sorted(vdir.glob("*.mov")):
        cid = video.stem
        row = manifest.get(cid, {})
        txt = row.get("transcript")
        if txt is None and (vdir / f"{cid}.txt").is_file():
            txt = (vdir / f"{cid}.txt").read_text().strip()
        words = adir / f"{cid}.align"
        clips.append(Clip(cid, str(video), txt, str(words) if words.is_file() else None,
                          row.get("sha256") or None))
    if not clips:
        raise CaptureError(f"{root}: no .mp4/.mov videos found (looked in {vdir})")
    return clips


def _read_manifest(path: Path) -> dict[str, dict]:
    if not path.is_file():
        return {}
    with open(path, newline="") as f:
        return {row["id"]: row for row in csv.DictReader(f) if row.get("id")}


# ----------------------------------------------------------------------------- stage 1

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
    alignment = _aligner().align(audio, clip.transcript, duration)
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


# ----------------------------------------------------------------------------- stage 2


def rest_frames(res: ClipResult, guard_s: float = 0.08) -> np.ndarray:
    """Frames (F, 478, 3) of the leading silence, stopping ``guard_s`` before speech onset
    (lips move ahead of the sound); the first frame if the silence is too short."""
    p, s, e = res.phones[0]
    n = int(np.floor((e - guard_s) * res.fps)) if p == SIL else 0
    return res.P[: max(1, min(n, len(res.P)))]


def make_template(results: list[ClipResult]) -> tuple[np.ndarray, float]:
    """The corpus neutral face in mm (centroid at 0) and the mm per image pixel at it."""
    rest = np.stack([rest_frames(r).mean(0) for r in results])
    return headalign.metric_template(headalign.generalized_procrustes(rest))


def check_plausible(X: np.ndarray, template: np.ndarray, opts: Options) -> None:
    """Raise CaptureError if the aligned stable points of too many frames sit far from the
    neutral face: the tracker followed a damaged picture (GRID has a few damaged originals).
    On GRID s1 the per-frame RMS is 1.3 mm at the median clip's worst frame, 2.3 mm at the
    99th percentile; a damaged clip sits near 5 mm throughout."""
    idx = list(headalign.STABLE_POINTS)
    rms = np.sqrt(((X[:, idx] - template[idx]) ** 2).sum(-1).mean(-1))
    bad = int((rms > opts.max_stable_rms_mm).sum())
    if bad > opts.max_bad_share * len(X):
        raise CaptureError(
            f"implausible tracking: stable points more than {opts.max_stable_rms_mm:g} mm (RMS) "
            f"off the neutral face in {bad} of {len(X)} frames (damaged video?)")


def finish_clip(res: ClipResult, template: np.ndarray, opts: Options) -> tuple[np.ndarray, np.ndarray, dict]:
    """Head-aligned, filtered points (T, 1434) in mm, clipped ARKit weights (T, 52) and the
    stable-point jitter before filtering.

    Raises CaptureError (``check_plausible``) for a clip tracked on a damaged picture.
    """
    X = headalign.align_frames(res.P, template)
    check_plausible(X, template, opts)
    jitter = headalign.stable_jitter(X)
    W = res.blend.astype(np.float64)
    if opts.filter_window > 1 and len(X) >= opts.filter_window:
        X = savgol_filter(X, opts.filter_window, opts.filter_order, axis=0, mode="interp")
        W = savgol_filter(W, opts.filter_window, opts.filter_order, axis=0, mode="interp")
    return X.reshape(len(X), -1).astype(np.float32), np.clip(W, 0.0, 1.0).astype(np.float32), jitter


def mesh_faces(template: np.ndarray | None = None) -> list[list[int]] | None:
    """MediaPipe's face-mesh triangles (852; the iris points 468-477 are not meshed) from the
    installed package; None if the package does not have them.

    The package's winding is consistent (no directed edge repeats); on ``template`` it is
    flipped as a whole if most normals face away from +z (the camera), never per triangle.
    On GRID s1 850 of 852 face +z as shipped (the other 2 are edge-on)."""
    try:
        from mediapipe.tasks.python.vision import FaceLandmarksConnections
    except ImportError:
        return None
    edges = FaceLandmarksConnections.FACE_LANDMARKS_TESSELATION
    F = np.array([[edges[k].start, edges[k + 1].start, edges[k + 2].start]
                  for k in range(0, len(edges) - 2, 3)], dtype=np.int64)
    if template is not None:
        a, b, c = template[F[:, 0]], template[F[:, 1]], template[F[:, 2]]
        if (np.cross(b - a, c - a)[:, 2] < 0).mean() > 0.5:
            F = F[:, ::-1].copy()
    return F.tolist()


# ----------------------------------------------------------------------------- orchestration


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


def ingest_video(root: str | os.PathLike, out: str | os.PathLike, *, jobs: int = 1,
                 limit: int | None = None, ids: list[str] | None = None,
                 opts: Options = Options(), progress: bool = True) -> dict:
    """Ingest the clips of ``root`` into the corpus directory ``out``; returns the report
    (also written to ``out/ingest_report.json``). Raises CaptureError if no clip survives."""
    from animeme.corpus import Corpus, Utterance, point_channels
    from model_store.corpus import write_corpus

    find_bundle(opts.bundle)  # fail before any work if the bundle is missing
    t0 = time.perf_counter()
    clips = discover_clips(root)
    if ids is not None:
        keep = set(ids)
        clips = [c for c in clips if c.id in keep]
    if limit is not None:
        clips = clips[:limit]
    results = run_stage1(clips, opts, jobs, progress)
    good = [r for r in results if r.ok]
    if not good:
        reasons = Counter(r.reason for r in results)
        raise CaptureError(f"no clip could be ingested; reasons: {dict(reasons)}")
    template, mm_per_px = make_template(good)
    L, A = [], []
    jit_raw, jit_out = [], []
    finished = []
    for r in good:
        try:
            finished.append((r, *finish_clip(r, template, opts)))
        except CaptureError as exc:
            r.ok, r.reason = False, str(exc)
    good = [r for r in good if r.ok]
    if not good:
        raise CaptureError("no clip passed the tracking plausibility check")
    for r, X, W, jitter in finished:
        meta = dict(fps=r.fps, phones=r.phones, transcript=_transcript(clips, r.id),
                    audio=_video(clips, r.id), words=r.words)
        L.append(Utterance(r.id, X=X, **meta))
        A.append(Utterance(r.id, X=W, **meta))
        jit_raw.append(jitter)
        jit_out.append(headalign.stable_jitter(X.reshape(len(X), N_LANDMARKS, 3)))
    lm_meta = {
        "lip_points": list(LIP_POINTS), "closure_pair": list(CLOSURE_PAIR), "units": "mm",
        "scale_reference": SCALE_REFERENCE, "n_points": N_LANDMARKS, "source": "mediapipe face landmarker",
        "head_alignment": "similarity Procrustes on stable points " + " ".join(map(str, headalign.STABLE_POINTS)),
        "filter": _filter_text(opts),
    }
    faces = mesh_faces(template)
    if faces is not None:
        lm_meta["mesh_faces"] = faces
    ar_meta = {"source": "mediapipe face landmarker blendshapes", "constant_zero": ["tongueOut"],
               "range": [0.0, 1.0], "filter": _filter_text(opts)}
    sets = {
        "landmarks": Corpus("points", point_channels(N_LANDMARKS), L, lm_meta, "landmarks"),
        "arkit": Corpus("weights", list(ARKIT_NAMES), A, ar_meta, "arkit"),
    }
    write_corpus(out, sets, default="landmarks")
    np.save(Path(out) / "landmarks.neutral_template.npy", template.astype(np.float32))
    report = _report(results, good, clips, jit_raw, jit_out, mm_per_px, time.perf_counter() - t0, jobs)
    _write_json(Path(out) / "ingest_report.json", report)
    return report


def _transcript(clips: list[Clip], cid: str) -> str | None:
    return next(c.transcript for c in clips if c.id == cid)


def _video(clips: list[Clip], cid: str) -> str:
    return next(c.video for c in clips if c.id == cid)


def _filter_text(opts: Options) -> str:
    if opts.filter_window <= 1:
        return "none"
    return f"Savitzky-Golay, window {opts.filter_window} frames, order {opts.filter_order}"


def _report(results, good, clips, jit_raw, jit_out, mm_per_px, wall, jobs) -> dict:
    skipped = [r for r in results if not r.ok]
    dis = np.array([r.disagreement_s for r in good if r.disagreement_s is not None])
    fresh = [r.track_s for r in good if not r.cached]
    return {
        "clips": len(clips),
        "ingested": len(good),
        "skipped": len(skipped),
        "skipped_by_reason": dict(Counter(_reason_kind(r.reason) for r in skipped)),
        "skipped_clips": {r.id: r.reason for r in skipped},
        "frames": int(sum(len(r.P) for r in good)),
        "phones": int(sum(len(r.phones) for r in good)),
        "interpolated_frames": int(sum(r.n_interpolated for r in good)),
        "word_boundary_disagreement_ms": None if not len(dis) else {
            "mean": round(float(dis.mean() * 1000), 2), "median": round(float(np.median(dis) * 1000), 2),
            "p90": round(float(np.percentile(dis, 90) * 1000), 2), "n_utterances": int(len(dis))},
        "stable_point_jitter_mm": {
            "rms_before_filter": round(float(np.mean([j["rms"] for j in jit_raw])), 4),
            "hf_before_filter": round(float(np.mean([j["hf"] for j in jit_raw])), 4),
            "rms_after_filter": round(float(np.mean([j["rms"] for j in jit_out])), 4),
            "hf_after_filter": round(float(np.mean([j["hf"] for j in jit_out])), 4)},
        "mm_per_pixel_at_template": round(float(mm_per_px), 4),
        "time_per_clip_s": {
            "tracking_uncached": round(float(np.mean(fresh)), 3) if fresh else None,
            "n_tracked": len(fresh), "n_from_cache": len(good) - len(fresh),
            "alignment": round(float(np.mean([r.align_s for r in good])), 3),
            "wall_per_clip": round(wall / max(1, len(clips)), 3), "jobs": jobs},
        "wall_s": round(wall, 1),
    }


def _reason_kind(reason: str | None) -> str:
    """Group skip reasons: the text before the first number or colon."""
    r = reason or "unknown"
    for key in ("video too short", "tracking lost", "no face", "implausible tracking", "disagrees", "not in the pronouncing dictionary",
                "alignment", "no transcript", "cannot open", "no audio"):
        if key in r:
            return key
    return r.split(":")[0][:60]


def _write_json(path: Path, obj) -> None:
    import json

    path.write_text(json.dumps(obj, indent=1))
