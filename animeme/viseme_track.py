"""Viseme weights solved over time: the method's regularised banded least squares on the
simplex (issue 24).

Per frame t the 15 Oculus viseme weights ``w_t`` fit the frame's neutral-relative speech
channels ``y_t`` by the viseme poses ``P`` (``animeme.drive.viseme_poses``), with the small
pull ``beta`` toward the frame's own class; over time the k-th differences of each viseme's
track are penalised, as the method penalises its trajectories (``animeme.solver``, Eq. 2)::

    min_W  sum_t ||P^T w_t - y_t||^2 + beta ||w_t - e_c(t)||^2 + lam sum_v ||Delta^k w_v||^2
    s.t.   w_t >= l_t,  w_t <= u_t (0 off the frame's support, else 1),  sum_v w_t,v = 1

The bounds carry the rest: a viseme outside the frame's phone and its two neighbours is 0,
and every P/B/M holds ``viseme_PP >= PP_FLOOR`` at its middle frame, so every bilabial shows.

The core takes numpy and scipy only, so the constrained problem is solved by ADMM (what
osqp, the design card's QP solver, runs): the quadratic step is one banded system, frame-major
(bandwidth k V), factored once by banded Cholesky; the other step projects each frame onto
its bounded simplex. ``tests/unit/test_viseme_track.py`` holds the result equal to osqp's.
"""

from __future__ import annotations

import numpy as np

from animeme.solver import _k_bands

PP_FLOOR = 0.5
ADMM_TOL = 1e-4        # stop when the iterate and its projection agree this closely
ADMM_MAX_ITER = 300
ADMM_RHO = 10.0        # the penalty, x the mean diagonal of P P^T (fewest iterations here)
ADMM_ALPHA = 1.6       # over-relaxation (Boyd et al. 2011, 3.4.3; osqp's default)


def _normal_bands(P: np.ndarray, beta: float, lam: float, T: int, k: int, rho: float) -> np.ndarray:
    """Upper bands (k V + 1, T V) of ``blockdiag_t(P P^T + (beta + rho) I) + lam K (x) I_V``,
    unknowns ordered frame-major (index t V + v)."""
    V = P.shape[0]
    n, u = T * V, k * V
    ab = np.zeros((u + 1, n))
    G = P @ P.T + (beta + rho) * np.eye(V)
    for d in range(V):        # the per-frame block: A[j - d, j] = G[w - d, w], j = t V + w
        ab[u - d] = np.tile(np.r_[np.zeros(d), np.diag(G, d)], T)
    kb = _k_bands(T, k)
    for m in range(k + 1):                               # lam K between frames t and t+m
        ab[u - m * V, m * V:] += lam * np.repeat(kb[m, : T - m], V)
    return ab


def project_simplex(X: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Per row, the Euclidean projection of ``X`` onto ``{lo <= w <= hi, sum w = 1}`` where
    ``hi`` is 0 (off the support) or 1 and ``sum lo <= 1`` (then no upper bound of 1 binds):
    ``lo`` plus the projection of ``X - lo`` onto the simplex of radius ``1 - sum lo`` over
    the support, by sorting (Held, Wolfe and Crowder's rule), all rows at once."""
    r = 1.0 - lo.sum(axis=1, keepdims=True)
    Xs = np.where(hi > 0, X - lo, -np.inf)
    S = -np.sort(-Xs, axis=1)
    fin = np.isfinite(S)
    C = np.cumsum(np.where(fin, S, 0.0), axis=1) - r
    j = np.arange(1, X.shape[1] + 1)
    ok = fin & (S - C / j > 0)
    n = ok.sum(axis=1, keepdims=True)                    # size of the positive part
    tau = np.take_along_axis(C, np.maximum(n - 1, 0), axis=1) / np.maximum(n, 1)
    return lo + np.where(hi > 0, np.maximum(Xs - tau, 0.0), 0.0)


def track(P: np.ndarray, Y: np.ndarray, own: np.ndarray, lo: np.ndarray, hi: np.ndarray,
          beta: float, lam: float, k: int = 2, start: np.ndarray | None = None,
          tol: float = ADMM_TOL, max_iter: int = ADMM_MAX_ITER) -> np.ndarray:
    """Viseme weights over time (the problem above).

    Parameters
    ----------
    P : (V, S) viseme poses; Y : (T, S) neutral-relative speech channels.
    own : (T,) index of each frame's own class (the pull ``beta`` toward it).
    lo, hi : (T, V) bounds (each row feasible on the simplex).
    beta, lam : the pull and the smoothness weight; k : the difference order.
    start : (T, V) a starting point (e.g. the per-frame fits), else the projection of 1/V.
    tol, max_iter : stop when no weight moves more than ``tol`` in one step (and the split
        agrees), or after ``max_iter`` steps.

    Returns
    -------
    W : (T, V) rows on the simplex within their bounds.
    """
    keep = hi.max(axis=0) > 0                   # visemes no frame may use are left out
    if not keep.all():
        W = np.zeros(hi.shape)
        pos = np.cumsum(keep) - 1
        W[:, keep] = track(P[keep], Y, pos[own], lo[:, keep], hi[:, keep], beta, lam, k,
                           None if start is None else start[:, keep], tol, max_iter)
        return W
    T, V = Y.shape[0], P.shape[0]
    B = Y @ P.T
    B[np.arange(T), own] += beta
    rho = ADMM_RHO * (float(np.mean(np.diag(P @ P.T))) + beta) + 1e-9
    from scipy.linalg import cho_solve_banded, cholesky_banded  # only where visemes are asked for

    cb = cholesky_banded(_normal_bands(P, beta, lam, T, k, rho), lower=False, check_finite=False)
    Z = project_simplex(np.full((T, V), 1.0 / V) if start is None else start, lo, hi)
    U = np.zeros((T, V))
    for it in range(max_iter):
        X = cho_solve_banded((cb, False), (B + rho * (Z - U)).reshape(-1),
                             check_finite=False).reshape(T, V)
        Xr = ADMM_ALPHA * X + (1.0 - ADMM_ALPHA) * Z
        Z_old = Z
        Z = project_simplex(Xr + U, lo, hi)
        U += Xr - Z
        if max(np.abs(X - Z).max(), np.abs(Z - Z_old).max()) < tol:
            break
    track.iterations = it + 1
    return Z
