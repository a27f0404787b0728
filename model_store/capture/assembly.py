"""``ingest-video`` stage 2, in the main process: the corpus's neutral-face template from every
clip's leading silence, each clip head-aligned onto it in millimetres (``headalign``), checked
for implausible tracking and lightly filtered; the mesh and the ingest report.
"""

from __future__ import annotations

from collections import Counter

import numpy as np
from scipy.signal import savgol_filter

from animeme.errors import CaptureError
from animeme.phones import SIL
from model_store.capture import headalign
from model_store.capture.tracking import ClipResult, Options, fill_gaps

# MediaPipe lip points (METHOD.md, = the points of FaceLandmarksConnections.FACE_LANDMARKS_LIPS)
LIP_POINTS = (0, 13, 14, 17, 37, 39, 40, 61, 78, 80, 81, 82, 84, 87, 88, 91, 95, 146, 178, 181,
              185, 191, 267, 269, 270, 291, 308, 310, 311, 312, 314, 317, 318, 321, 324, 375, 402,
              405, 409, 415)
CLOSURE_PAIR = (13, 14)
SCALE_REFERENCE = ("outer eye corners (MediaPipe points 33 and 263) of the neutral face set to "
                   "90 mm; origin at the neutral face's centroid; x right (image), y up, z towards "
                   "the camera")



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


def affine_pose(P: np.ndarray, template: np.ndarray, stable=headalign.STABLE_POINTS) -> np.ndarray:
    """(T, 4, 3) per frame the 3D affine map (rows: x, y, z, 1) of the stable points of ``P``
    (T, K, 3) onto the template's, by least squares: rotation, scale, translation, and the
    shear that a head turn gives image-space landmarks, whose depth is an estimate."""
    idx = list(stable)
    A = _homogeneous(np.asarray(P, np.float64)[:, idx])            # (T, K, 4)
    AtA = A.transpose(0, 2, 1) @ A + 1e-9 * np.eye(4)
    return np.linalg.solve(AtA, A.transpose(0, 2, 1) @ np.asarray(template, np.float64)[idx])


def _homogeneous(S: np.ndarray) -> np.ndarray:
    return np.concatenate([S, np.ones(S.shape[:2] + (1,))], axis=2)


def pose_free_residual(X: np.ndarray, template: np.ndarray, stable=headalign.STABLE_POINTS) -> np.ndarray:
    """(T,) RMS distance (mm) of each frame's stable points from the template's after the head's
    pose is removed (``affine_pose``). What is left is what the tracker got wrong.

    On a GRID s1 clip turned by 27 degrees (its frames rotated and foreshortened) the similarity
    residual rises to 3.6 mm at the turn; this one stays at 0.4-1.2 mm, as on the clip unturned.
    """
    idx = list(stable)
    S = _homogeneous(np.asarray(X, np.float64)[:, idx])
    fit = S @ affine_pose(X, template, stable)
    return np.sqrt(((fit - np.asarray(template, np.float64)[idx]) ** 2).sum(-1).mean(-1))


def align_turns(P: np.ndarray, X: np.ndarray, template: np.ndarray, turn_mm: float,
                stable=headalign.STABLE_POINTS, gain: float = 2.0) -> tuple[np.ndarray, int]:
    """Frames of the similarity-aligned ``X`` that show a head turn re-aligned by
    ``affine_pose`` from the raw ``P``; returns X and their number. A frame shows a turn when
    its stable points sit more than ``turn_mm`` off the template after the similarity fit and
    the affine fit leaves less than 1/``gain`` of that.

    A head turn seen by one camera foreshortens the face: the similarity fit leaves it in the
    shape (a GRID s1 clip turned by 27 degrees: basis-projection LVE 5.0 mm), the affine fit
    takes it out (0.75 mm). Elsewhere the similarity fit is the better (untouched GRID clips
    0.32 against 0.38 mm with the affine everywhere), so it stays where the affine fit does
    not explain much more."""
    idx = list(stable)
    tmpl = np.asarray(template, np.float64)
    rms = np.sqrt(((X[:, idx] - tmpl[idx]) ** 2).sum(-1).mean(-1))
    cand = np.flatnonzero(rms > turn_mm)
    if not cand.size:
        return X, 0
    Pc = np.asarray(P[cand], np.float64)
    fit = _homogeneous(Pc) @ affine_pose(Pc, template, stable)
    aff = np.sqrt(((fit[:, idx] - tmpl[idx]) ** 2).sum(-1).mean(-1))
    turn = aff * gain < rms[cand]
    X[cand[turn]] = fit[turn]
    return X, int(turn.sum())


def drop_bad_frames(X: np.ndarray, W: np.ndarray, template: np.ndarray, opts: Options,
                    fps: float, stable=headalign.STABLE_POINTS) -> tuple[np.ndarray, np.ndarray, list[list[int]]]:
    """Replace the implausible frames of aligned points ``X`` (T, K, 3) and weights ``W`` (T, 52)
    by interpolation from their neighbours; return both and the dropped runs ``[[first, last]]``.

    A frame is implausible when its stable points sit more than ``opts.max_stable_rms_mm`` off
    the neutral face with the pose removed (``pose_free_residual``): the tracker followed a
    damaged picture. Raises CaptureError when more than ``opts.max_bad_share`` of the frames
    are, or a run of them is longer than ``opts.max_gap_s``.
    """
    bad = pose_free_residual(X, template, stable) > opts.max_stable_rms_mm
    if not bad.any():
        return X, W, []
    T = len(X)
    if bad.sum() > opts.max_bad_share * T:
        raise CaptureError(
            f"implausible tracking: stable points more than {opts.max_stable_rms_mm:g} mm (RMS) "
            f"off the neutral face with the head's pose removed in {int(bad.sum())} of {T} frames "
            f"(at most {opts.max_bad_share:.0%}; damaged video?)")
    max_gap = max(1, int(round(opts.max_gap_s * fps)))
    try:
        X, _ = fill_gaps(X, ~bad, max_gap)
        W, _ = fill_gaps(W, ~bad, max_gap)
    except CaptureError as exc:
        raise CaptureError(f"implausible tracking: {str(exc).replace('tracking lost', 'bad frames')}") from None
    return X, W, _runs(bad)


def _runs(mask: np.ndarray) -> list[list[int]]:
    """``[[first, last], ...]`` of the runs of True in ``mask``."""
    edges = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    return [[int(a), int(b) - 1] for a, b in zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1))]


def finish_clip(res: ClipResult, template: np.ndarray, opts: Options,
                stable=headalign.STABLE_POINTS) -> tuple[np.ndarray, np.ndarray, dict]:
    """Head-aligned, filtered points (T, 1434) in mm, clipped ARKit weights (T, 52) and the
    stable-point jitter before filtering; the frames dropped as implausible go to
    ``res.dropped_frames``.

    Raises CaptureError (``drop_bad_frames``) for a clip tracked on a damaged picture.
    """
    X = headalign.align_frames(res.P, template, stable)
    X, res.turn_frames = align_turns(res.P, X, template, opts.turn_mm, stable)
    W = res.blend.astype(np.float64)
    X, W, res.dropped_frames = drop_bad_frames(X, W, template, opts, res.fps, stable)
    jitter = headalign.stable_jitter(X)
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




def filter_text(opts: Options) -> str:
    """The filter as the corpus meta names it."""
    if opts.filter_window <= 1:
        return "none"
    return f"Savitzky-Golay, window {opts.filter_window} frames, order {opts.filter_order}"


def ingest_report(results, good, clips, jit_raw, jit_out, mm_per_px, wall, jobs) -> dict:
    """``ingest_report.json``: what was ingested and skipped (by reason), tracking and alignment
    figures and the time per clip."""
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
        "turn_frames": int(sum(r.turn_frames for r in good)),
        "dropped_frames": int(sum(b - a + 1 for r in good for a, b in r.dropped_frames)),
        "dropped_frames_by_clip": {r.id: r.dropped_frames for r in good if r.dropped_frames},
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
    for key in ("another speaker", "video too short", "tracking lost", "no face", "implausible tracking", "disagrees", "not in the pronouncing dictionary",
                "alignment", "no transcript", "cannot open", "no audio"):
        if key in r:
            return key
    return r.split(":")[0][:60]
