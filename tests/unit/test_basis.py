"""Basis selection and bounded weights."""

import numpy as np
import pytest

from animeme.basis import fit_weights, identity_basis, select_basis


def _frames(seed=0):
    rng = np.random.default_rng(seed)
    lat = rng.normal(size=(400, 3)) * np.array([5.0, 2.0, 0.5])
    A = rng.normal(size=(3, 12))
    return 10 + lat @ A + rng.normal(0, 0.01, size=(400, 12))


def test_basis_rows_are_projected_farthest_frames():
    X = _frames()
    b = select_basis(X, n_basis=3)
    G = b.B @ b.B.T
    np.testing.assert_allclose(G - np.diag(np.diag(G)), 0, atol=1e-8)      # orthogonal rows
    W, res = fit_weights(X, b)
    # the farthest frame along each axis has weight exactly +-1; all others within bounds
    np.testing.assert_allclose(np.abs(W).max(axis=0), 1.0)
    assert np.all(res < 0.1)                                          # 3 axes explain it all
    assert b.explained.sum() > 0.99


def test_variance_share_picks_size():
    b = select_basis(_frames(), var_share=0.9)
    assert b.n in (1, 2)


def test_closed_form_equals_bvls_including_active_bounds():
    X = _frames(1)
    b = select_basis(X[:200], n_basis=3)
    Wc, rc = fit_weights(X[200:], b, method="closed")
    Wb, rb = fit_weights(X[200:], b, method="bvls")
    np.testing.assert_allclose(Wc, Wb, atol=1e-6)
    np.testing.assert_allclose(rc, rb, atol=1e-6)
    assert (np.abs(Wc) == 1).any()                                    # some bounds were active


def test_identity_basis_clips_weights():
    W, res = fit_weights(np.array([[0.5, 1.2, -0.1]]), identity_basis(3))
    np.testing.assert_allclose(W, [[0.5, 1.0, 0.0]])
    assert res[0] == pytest.approx(np.hypot(0.2, 0.1))
