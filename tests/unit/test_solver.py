"""The banded solve: known answers, normal equations, structure."""

import numpy as np
import pytest

from animeme.solver import _k_bands, difference_stencil, normal_matrix, smooth_solve


def test_difference_stencils():
    assert difference_stencil(1).tolist() == [-1, 1]
    assert difference_stencil(2).tolist() == [1, -2, 1]
    assert difference_stencil(3).tolist() == [-1, 3, -3, 1]


@pytest.mark.parametrize("k", [1, 2, 3])
@pytest.mark.parametrize("J", [1, 2, 3, 6, 17])
def test_bands_match_dense_DtD(J, k):
    K = normal_matrix(np.zeros(J), 1.0, k)
    bands = _k_bands(J, k)
    for m in range(k + 1):
        np.testing.assert_allclose(bands[m, : max(J - m, 0)], np.diagonal(K, m))


@pytest.mark.parametrize("k", [1, 2, 3])
def test_solution_satisfies_normal_equations(k):
    rng = np.random.default_rng(0)
    J, N = 40, 4
    a = rng.uniform(0.1, 3.0, size=(J, N))
    b = rng.normal(size=(J, N))
    lam = np.array([0.0, 0.5, 3.0, 40.0])
    y = smooth_solve(a, b, lam, k)
    for d in range(N):
        A = normal_matrix(a[:, d], lam[d], k)
        np.testing.assert_allclose(A @ y[:, d], b[:, d], rtol=1e-8, atol=1e-8)


def test_dimensions_do_not_couple():
    """Stacking the dimensions into one banded system must not leak across blocks."""
    rng = np.random.default_rng(1)
    a = rng.uniform(0.5, 1.5, size=(10, 3))
    b = rng.normal(size=(10, 3))
    lam = np.array([2.0, 2.0, 2.0])
    y = smooth_solve(a, b, lam)
    for d in range(3):
        alone = smooth_solve(a[:, [d]], b[:, [d]], lam[[d]])
        np.testing.assert_allclose(y[:, d], alone[:, 0], rtol=1e-10)


def test_known_answers():
    # lam = 0: y = b / a
    a = np.array([[2.0], [4.0], [1.0]])
    b = np.array([[2.0], [2.0], [3.0]])
    np.testing.assert_allclose(smooth_solve(a, b, np.array([0.0]))[:, 0], [1.0, 0.5, 3.0])
    # huge lam with k=2: the least-squares straight line through the targets
    t = np.arange(8.0)
    mu = 0.3 * t + 1 + np.array([0.1, -0.1] * 4)
    y = smooth_solve(np.ones((8, 1)), mu[:, None], np.array([1e9]))[:, 0]
    np.testing.assert_allclose(y, np.polyval(np.polyfit(t, mu, 1), t), atol=1e-5)


def test_one_frame_and_only_one_target():
    y = smooth_solve(np.array([[1.0]]), np.array([[0.7]]), np.array([5.0]))
    assert y.shape == (1, 1) and y[0, 0] == pytest.approx(0.7)
    # one frame with data among three: the smooth (linear, k=2) fill is flat at that value
    a = np.array([[0.0], [1.0], [0.0]])
    b = np.array([[0.0], [2.0], [0.0]])
    np.testing.assert_allclose(smooth_solve(a, b, np.array([1.0]))[:, 0], [2.0, 2.0, 2.0], atol=1e-6)
