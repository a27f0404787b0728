"""Head alignment of tracked landmarks: rigid motion out, a metric face frame in.

Frame convention (the *face frame*, in millimetres): x to the image's right (the speaker's
left), y up, z towards the camera (right-handed, glTF's convention); origin at the centroid of
the neutral face (all 478 points); scale set so that the outer eye corners (MediaPipe 33 and
263) of the neutral face are ``EYE_CORNER_MM`` = 90 mm apart.

Per frame a similarity transform (rotation, translation, uniform scale: the image scale
changes as the head moves towards or away from the camera) maps the frame's *stable points*
onto the template's by orthogonal Procrustes (Umeyama 1991). The template is the corpus's
neutral face: the mean, after generalised Procrustes, of the frames in each clip's leading
silence (mouth at rest). ``docs/capture.md`` gives the jitter measured for this choice against
MediaPipe's facial transformation matrix.
"""

from __future__ import annotations

import numpy as np

from animeme.frame import similarity_fit  # noqa: F401  (the one Umeyama fit; tests use it from here)

EYE_OUTER = (33, 263)
EYE_CORNER_MM = 90.0
# Forehead, nose bridge and the eye corners: points that move with the skull, not the jaw,
# lips or brows. (Nose tip 1/4 follows the upper lip a little and is left out.)
STABLE_POINTS = (10, 151, 9, 8, 168, 6, 197, 195, 33, 133, 362, 263, 127, 356, 234, 454)


def to_face_axes(P: np.ndarray) -> np.ndarray:
    """Image coordinates (x right, y down, z away from the camera) -> x right, y up, z towards."""
    return P * np.array([1.0, -1.0, -1.0], dtype=P.dtype)


def align_frames(P: np.ndarray, template: np.ndarray, stable=STABLE_POINTS) -> np.ndarray:
    """Map every frame of ``P`` (T, K, 3) onto ``template`` (K, 3) by its stable points.

    Computed and returned in float64 whatever the input precision.
    """
    out = np.empty(P.shape, np.float64)
    idx = list(stable)
    template = np.asarray(template, np.float64)
    for t in range(P.shape[0]):
        Pt = P[t].astype(np.float64)
        s, R, tr = similarity_fit(Pt[idx], template[idx])
        out[t] = s * Pt @ R.T + tr
    return out


def align_by_matrix(P: np.ndarray, M: np.ndarray, template: np.ndarray,
                    stable=STABLE_POINTS) -> np.ndarray:
    """Alternative: undo the rotation of MediaPipe's facial transformation matrices ``M``
    (T, 4, 4); translation and scale still come from the stable points (the matrix is in
    metric camera space, the landmarks in image space). Kept for the measurement only.
    """
    flip = np.diag([1.0, -1.0, -1.0])
    out = np.empty_like(P)
    idx = list(stable)
    for t in range(P.shape[0]):
        R = M[t, :3, :3]
        R = R / np.cbrt(np.linalg.det(R))
        R = flip @ R @ flip  # the matrix's camera frame is y up, z towards: ours already
        Q = P[t] @ R  # rotate back: R.T applied to row vectors
        s, _, _ = similarity_fit(Q[idx], template[idx])
        Q = s * Q
        out[t] = Q - Q[idx].mean(0) + template[idx].mean(0)
    return out


def generalized_procrustes(frames: np.ndarray, stable=STABLE_POINTS, iters: int = 5) -> np.ndarray:
    """Mean shape (K, 3) of ``frames`` (F, K, 3) after iterated similarity alignment."""
    ref = frames[0]
    for _ in range(iters):
        ref = align_frames(frames, ref, stable).mean(0)
    return ref


def metric_template(shape: np.ndarray) -> tuple[np.ndarray, float]:
    """Scale ``shape`` (K, 3) so that the outer eye corners are 90 mm apart; centre it.

    Returns the template in mm (centroid at the origin) and the mm-per-input-unit factor.
    """
    i, j = EYE_OUTER
    mm = EYE_CORNER_MM / float(np.linalg.norm(shape[i] - shape[j]))
    out = shape * mm
    return out - out.mean(0), mm


def stable_jitter(P: np.ndarray, points=STABLE_POINTS) -> dict[str, float]:
    """Wander of ``points`` of aligned frames ``P`` (T, K, 3), in the units of ``P``.

    ``rms``: RMS distance from each point's own mean over the clip; ``hf``: RMS of the
    frame-to-frame second difference / sqrt(6) (the white-noise level it implies).
    """
    X = P[:, list(points)]
    rms = float(np.sqrt(((X - X.mean(0)) ** 2).sum(-1).mean()))
    d2 = X[2:] - 2 * X[1:-1] + X[:-2]
    hf = float(np.sqrt((d2 ** 2).sum(-1).mean() / 6.0)) if len(X) > 2 else 0.0
    return {"rms": rms, "hf": hf}
