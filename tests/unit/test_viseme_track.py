"""Viseme weights solved over time (issue 24): the banded ADMM solve equals osqp's on the same
problem, and the committed grid-s1-arkit model's visemes move no faster than speech."""

from __future__ import annotations

import numpy as np
import osqp
import pytest
from scipy import sparse

from animeme.drive import drive
from animeme.solver import normal_matrix
from animeme.synthesis import synthesize
from animeme.viseme_track import project_simplex, track
from animeme.visemes import OCULUS_VISEMES
from animeme_formats import text_to_segments
from model_store.format import load_model
from tests.conftest import REPO


def _osqp(P, Y, own, lo, hi, beta, lam, k):
    """The same problem, written densely and handed to osqp."""
    T, V = Y.shape[0], P.shape[0]
    K = normal_matrix(np.zeros(T), 1.0, k)
    H = np.kron(np.eye(T), P @ P.T + beta * np.eye(V)) + lam * np.kron(K, np.eye(V))
    B = Y @ P.T
    B[np.arange(T), own] += beta
    A = sparse.vstack([sparse.eye(T * V), sparse.kron(sparse.eye(T), np.ones((1, V)))]).tocsc()
    solver = osqp.OSQP()
    solver.setup(sparse.csc_matrix(H), -B.reshape(-1), A, np.r_[lo.reshape(-1), np.ones(T)],
                 np.r_[hi.reshape(-1), np.ones(T)], eps_abs=1e-10, eps_rel=1e-10,
                 max_iter=200000, polishing=True, verbose=False)
    return solver.solve(raise_error=True).x.reshape(T, V)


def test_track_equals_osqp_on_a_small_problem() -> None:
    rng = np.random.default_rng(3)
    T, V, S = 12, 5, 4
    P = rng.random((V, S))
    P[0] = 0.0                                             # the rest pose
    Y = rng.random((T, S)) * 0.8
    own = rng.integers(1, V, size=T)
    hi = (rng.random((T, V)) < 0.7).astype(float)
    hi[:, 0] = 1.0
    hi[np.arange(T), own] = 1.0
    lo = np.zeros((T, V))
    lo[5, own[5]] = 0.5                                    # a floor, as on a bilabial
    W = track(P, Y, own, lo, hi, beta=0.05, lam=0.3, k=2, tol=1e-10, max_iter=50000)
    ref = _osqp(P, Y, own, lo, hi, 0.05, 0.3, 2)
    assert np.abs(W - ref).max() < 1e-5
    assert np.allclose(W.sum(axis=1), 1.0) and W.min() >= 0.0 and W[5, own[5]] >= 0.5 - 1e-12
    assert np.all(W[hi == 0] == 0.0)


def test_projection_is_the_nearest_point_of_the_bounded_simplex() -> None:
    x = np.array([[0.9, 0.8, -0.3, 0.1]])
    lo = np.array([[0.0, 0.0, 0.5, 0.0]])
    hi = np.array([[1.0, 1.0, 1.0, 0.0]])
    # by hand: w3 = 0.5 + max(-0.8 - tau, 0); the support {1, 2} takes 0.5: tau = 0.6
    assert project_simplex(x, lo, hi) == pytest.approx(np.array([[0.3, 0.2, 0.5, 0.0]]))


@pytest.mark.parametrize("fps, step", [(60, 0.2), (30, 0.4)])
def test_grid_visemes_move_no_faster_than_speech(fps, step) -> None:
    grid = load_model(REPO / "model_store" / "models" / "grid-s1-arkit.h5")
    pp = OCULUS_VISEMES.index("viseme_PP")
    for text in ("Don't be afraid of the boat.", "My mom made a map of Bombay."):
        segs = text_to_segments(text, grid, engine="cmudict").segments
        syn = drive(synthesize(grid, segs, fps=fps), channels="visemes")
        V = np.asarray(syn.values)
        assert np.abs(np.diff(V, axis=0)).max() <= step
        assert np.allclose(V.sum(axis=1), 1.0)
        for s in syn.segments:
            if s["phoneme"] in ("P", "B", "M"):
                a, z = np.searchsorted(syn.times, [s["start"], s["end"]])
                assert V[a:max(z, a + 1), pp].max() >= 0.5
