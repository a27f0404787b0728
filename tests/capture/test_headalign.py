"""Head alignment and gap filling on small planted arrays (no capture dependencies)."""

from __future__ import annotations

import numpy as np
import pytest

from animeme.errors import CaptureError
from model_store.capture import headalign as H
from model_store.capture.video import fill_gaps


def _rotation(rx: float, ry: float, rz: float) -> np.ndarray:
    cx, sx, cy, sy, cz, sz = np.cos(rx), np.sin(rx), np.cos(ry), np.sin(ry), np.cos(rz), np.sin(rz)
    Rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    Ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    Rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def test_similarity_fit_recovers_planted_transform():
    rng = np.random.default_rng(0)
    A = rng.normal(size=(6, 3))
    R = _rotation(0.2, -0.4, 0.1)
    B = 1.7 * A @ R.T + np.array([3.0, -2.0, 5.0])
    s, R_hat, t = H.similarity_fit(A, B)
    assert s == pytest.approx(1.7)
    np.testing.assert_allclose(R_hat, R, atol=1e-10)
    np.testing.assert_allclose(t, [3.0, -2.0, 5.0], atol=1e-10)
    assert np.linalg.det(R_hat) == pytest.approx(1.0)


def test_align_frames_removes_rigid_motion_but_keeps_mouth_motion():
    rng = np.random.default_rng(1)
    face = rng.normal(scale=40.0, size=(478, 3))
    T = 8
    frames = np.repeat(face[None], T, axis=0)
    frames[:, 14, 1] -= np.linspace(0, 10, T)       # the lower lip opens 10 units
    moved = np.stack([(0.5 + 0.1 * t) * frames[t] @ _rotation(0.05 * t, 0.1 * t, -0.03 * t).T
                      + [t, 2 * t, -t] for t in range(T)])
    out = H.align_frames(moved, face)
    np.testing.assert_allclose(out, frames, atol=1e-8)
    assert H.stable_jitter(out)["rms"] < 1e-8


def test_metric_template_sets_eye_corners_to_90mm_and_centres():
    rng = np.random.default_rng(2)
    shape = rng.normal(size=(478, 3)) + 7.0
    tmpl, mm = H.metric_template(shape)
    assert np.linalg.norm(tmpl[33] - tmpl[263]) == pytest.approx(90.0)
    np.testing.assert_allclose(tmpl.mean(0), 0.0, atol=1e-9)
    assert mm == pytest.approx(90.0 / np.linalg.norm(shape[33] - shape[263]))


def test_to_face_axes_flips_y_and_z_keeping_handedness():
    P = np.array([[1.0, 2.0, 3.0]])
    np.testing.assert_array_equal(H.to_face_axes(P), [[1.0, -2.0, -3.0]])
    assert np.linalg.det(np.diag([1.0, -1.0, -1.0])) == 1.0


def test_fill_gaps_interpolates_short_losses_and_holds_the_ends():
    v = np.arange(8, dtype=np.float32)[:, None] * 2.0
    det = np.array([False, True, True, False, False, True, True, False])
    out, n = fill_gaps(np.where(det[:, None], v, np.nan), det, max_gap=2)
    np.testing.assert_allclose(out[:, 0], [2, 2, 4, 6, 8, 10, 12, 12])
    assert n == 4


def test_fill_gaps_rejects_long_losses_and_says_where():
    det = np.ones(20, bool)
    det[5:12] = False
    with pytest.raises(CaptureError, match=r"lost for 7 consecutive frames mid-clip \(frames 5-11"):
        fill_gaps(np.zeros((20, 3)), det, max_gap=5)
    det = np.ones(20, bool)
    det[:9] = False
    with pytest.raises(CaptureError, match="at the start"):
        fill_gaps(np.zeros((20, 3)), det, max_gap=5)
    with pytest.raises(CaptureError, match="no face detected"):
        fill_gaps(np.zeros((20, 3)), np.zeros(20, bool), max_gap=5)


def test_bad_frames_are_judged_with_the_pose_removed_dropped_and_reported():
    from model_store.capture.video import Options, drop_bad_frames

    rng = np.random.default_rng(3)
    template = rng.normal(scale=40.0, size=(478, 3))
    X = np.repeat(template[None], 20, axis=0) + rng.normal(scale=0.3, size=(20, 478, 3))
    W = np.zeros((20, 52))
    shear = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.3, 0.0, 0.8]])   # a turn seen in depth
    X[8:14] = X[8:14] @ shear.T + 5.0
    out, _, dropped = drop_bad_frames(X, W, template, Options(), fps=25.0)
    assert dropped == [] and out is X                       # pose and foreshortening are not damage
    stable = list(H.STABLE_POINTS)
    X[3, stable] += rng.normal(scale=6.0, size=(16, 3))     # one damaged frame: dropped, reported
    out, _, dropped = drop_bad_frames(X, W, template, Options(), fps=25.0)
    assert dropped == [[3, 3]]
    np.testing.assert_allclose(out[3], 0.5 * (X[2] + X[4]))
    X[5:12, stable] += rng.normal(scale=6.0, size=(7, 16, 3))   # 8 of 20 frames damaged: refused
    with pytest.raises(CaptureError, match="implausible tracking.*pose removed in 8 of 20 frames"):
        drop_bad_frames(X, W, template, Options(), fps=25.0)
    with pytest.raises(CaptureError, match="implausible tracking: bad frames for 7 consecutive"):
        drop_bad_frames(X, W, template, Options(max_bad_share=0.5), fps=25.0)
