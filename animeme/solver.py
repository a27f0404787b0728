"""The banded regularised least-squares solve shared by every method.

For each basis dimension ``d`` independently (METHOD.md, Synthesis)::

    E_d = sum_t a_t (y_t - mu_t)^2 + lam_d * sum_t (Delta^k y_t)^2,   a_t = sum D_t / V_t

whose normal equations are ``(diag(a) + lam_d K) y = b`` with ``K = (Delta^k)^T Delta^k``
(symmetric positive semi-definite, bandwidth k) and ``b_t = sum D_t mu_t / V_t``. All N
dimensions are stacked into one block-diagonal banded system (no coupling between blocks)
and solved with one banded Cholesky (LAPACK ``pbsv``, what ``scipy.linalg.solveh_banded``
calls): cost O(N T k^2).
"""

from __future__ import annotations

import glob
import importlib.machinery
import importlib.util
import math
import os
import sys
from functools import lru_cache

import numpy as np

from animeme.errors import SolverError


def difference_stencil(k: int) -> np.ndarray:
    """Coefficients of the k-th forward difference: k=2 -> [1, -2, 1]."""
    return np.array([(-1.0) ** (k - j) * math.comb(k, j) for j in range(k + 1)])


@lru_cache(maxsize=64)
def _k_bands(J: int, k: int) -> np.ndarray:
    """(k+1, J) bands of K = Delta^T Delta: row m holds K[i, i+m] at column i (upper diagonals)."""
    c = difference_stencil(k)
    bands = np.zeros((k + 1, J))
    rows = J - k                       # rows of the difference operator Delta
    if rows <= 0:
        bands.setflags(write=False)
        return bands
    for m in range(k + 1):
        for a in range(k + 1 - m):
            # row r of Delta touches columns r..r+k: contributes c[a] c[a+m] to K[r+a, r+a+m]
            bands[m, a:a + rows] += c[a] * c[a + m]
    bands.setflags(write=False)
    return bands


def smooth_solve(a: np.ndarray, b: np.ndarray, lam: np.ndarray, k: int = 2) -> np.ndarray:
    """Solve ``(diag(a[:, d]) + lam[d] K) y[:, d] = b[:, d]`` for every dimension d.

    Parameters
    ----------
    a : (J, N) non-negative data weights (``sum D/V`` per frame).
    b : (J, N) right-hand sides (``sum D mu / V`` per frame).
    lam : (N,) smoothness weight per dimension (already scaled).
    k : order of the difference operator.

    Returns
    -------
    y : (J, N)
    """
    J, N = a.shape
    ab = bands(a, lam, k)
    return pbsv(ab, np.ascontiguousarray(b.T).reshape(-1)).reshape(N, J).T


def bands(a: np.ndarray, lam: np.ndarray, k: int = 2) -> np.ndarray:
    """(k+1, N J) upper bands of the stacked block-diagonal system ``diag(a) + lam_d K``
    (``solveh_banded``'s upper form: ``ab[k - m, col] = A[col - m, col]``)."""
    J, N = a.shape
    kb = _k_bands(J, k)
    ab = np.empty((k + 1, N, J))
    for m in range(1, k + 1):
        # the first m columns of each block stay 0, so the stacked blocks do not couple
        ab[k - m, :, :m] = 0.0
        np.multiply(lam[:, None], kb[m, None, : J - m], out=ab[k - m, :, m:])
    # a ridge of 1e-12 of the largest data weight keeps the system definite when fewer than
    # k frames carry data (it moves the solution by ~1e-12 relative otherwise)
    np.multiply(lam[:, None], kb[0][None, :], out=ab[k])
    ab[k] += a.T
    ab[k] += 1e-12 * (a.max(axis=0)[:, None] + 1e-300)
    return ab.reshape(k + 1, N * J)


@lru_cache(maxsize=1)
def _lapack_pbsv():
    """LAPACK's ``dpbsv`` from scipy's own Fortran wrappers (``scipy.linalg._flapack``), the
    routine ``solveh_banded`` calls. Loaded from its file without ``scipy.linalg``'s package
    (whose import costs ~0.3 s of a cold ``animeme synthesize``: it brings numpy.testing and f2py
    along); where that is not possible (another layout, a frozen build) through
    ``scipy.linalg.get_lapack_funcs``, the same routine."""
    name = "scipy.linalg._flapack"
    mod = sys.modules.get(name)
    if mod is None:
        try:
            import scipy

            (path,) = glob.glob(os.path.join(os.path.dirname(scipy.__file__), "linalg", "_flapack*.so"))
            loader = importlib.machinery.ExtensionFileLoader(name, path)
            mod = importlib.util.module_from_spec(importlib.util.spec_from_file_location(name, path, loader=loader))
            loader.exec_module(mod)
        except (ImportError, OSError, ValueError):
            from scipy.linalg import get_lapack_funcs
            return get_lapack_funcs(("pbsv",), (np.zeros((3, 2)),))[0]
    return mod.dpbsv


def pbsv(ab: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """The banded Cholesky solve of ``ab`` (upper form, float64, C order) for ``rhs``: what
    ``scipy.linalg.solveh_banded(ab, rhs, overwrite_ab=True, overwrite_b=True,
    check_finite=False)`` computes, without its per-call checks and look-ups (the inputs are
    built here, validated once at the boundary); overwrites both."""
    _, x, info = _lapack_pbsv()(ab, rhs, lower=0, overwrite_ab=1, overwrite_b=1)
    if info > 0:
        raise SolverError(f"banded Cholesky failed ({info}th leading minor not positive "
                          f"definite); the data weights are degenerate")
    if info < 0:
        raise SolverError(f"banded Cholesky: illegal value in argument {-info}")
    return x


def normal_matrix(a: np.ndarray, lam: float, k: int = 2) -> np.ndarray:
    """Dense ``diag(a) + lam K`` for one dimension (tests only; never used to solve)."""
    J = a.shape[0]
    Delta = np.zeros((max(J - k, 0), J))
    c = difference_stencil(k)
    for r in range(J - k):
        Delta[r, r:r + k + 1] = c
    return np.diag(a) + lam * Delta.T @ Delta
