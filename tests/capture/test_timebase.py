"""Frame-rate estimation and resampling onto the uniform k / fps grid (planted times)."""

from __future__ import annotations

import numpy as np
import pytest

from model_store.capture.video import nominal_fps, to_uniform_grid


def test_nominal_fps_ignores_drops_and_jitter_and_snaps_to_common_rates():
    k = np.arange(90, dtype=float)
    t = k / 30.0 + np.where(k % 2 == 1, 0.004, -0.003)
    keep = k % 5 != 2                                  # 20 % of the frames dropped
    assert nominal_fps(t[keep], stream_fps=24.1) == 30.0
    assert nominal_fps(np.arange(75) / 25.0, 25.0) == 25.0
    assert nominal_fps(np.arange(40) / 29.97, 29.0) == 29.97
    assert nominal_fps(np.arange(40) / 17.0, 17.0) == pytest.approx(17.0)   # uncommon: kept
    assert nominal_fps(np.array([0.0, 0.04]), 25.0) == 25.0


def test_uniform_grid_keeps_constant_rate_arrays_untouched():
    X = np.random.default_rng(0).normal(size=(10, 3, 2)).astype(np.float32)
    (out,) = to_uniform_grid(np.arange(10) / 25.0 + 0.5, 25.0, X)
    assert out is X


def test_uniform_grid_interpolates_dropped_frames():
    t = np.array([0.0, 0.1, 0.3, 0.4])                 # frame at 0.2 s missing
    X = (t * 10)[:, None, None] * np.ones((1, 2, 3))
    W = np.stack([t, 2 * t], axis=1)
    P, Q = to_uniform_grid(t, 10.0, X, W)
    assert P.shape == (5, 2, 3) and Q.shape == (5, 2)
    np.testing.assert_allclose(P[:, 0, 0], [0, 1, 2, 3, 4])
    np.testing.assert_allclose(Q[:, 1], [0, 0.2, 0.4, 0.6, 0.8])
