"""Basis selection (paper 3.3) and the internal representation (paper 3.4).

Basis selection is the modified Chuang-Bregler scheme of METHOD.md step 2: PCA of the
frames about their mean ``x0``; for each of the first N principal axes ``p_i`` take the
captured frame lying farthest along it (largest ``|p_i . (x - x0)|``) and project that
expression onto its axis, ``b_i = (p_i . (x_f - x0)) p_i``. The basis rows are therefore
orthogonal, and the bounded least-squares problem of 3.4,

    min_w || x - (x0 + B^T w) ||^2   subject to   lower <= w <= upper,

separates into one scalar problem per dimension whose exact solution is the clipped
projection. ``fit_weights`` uses that closed form when the rows are orthogonal and falls
back to scipy's bounded-variable least squares (BVLS) per frame otherwise (bench/build.py
measures both, and osqp, on our shapes). With the farthest frame scaled to weight +-1, every
training frame lies in [-1, 1]; the bounds are [-1, 1].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from animeme.errors import InvalidInput


@dataclass(frozen=True)
class Basis:
    """x = x0 + W @ B. ``B`` : (N, C); ``lower``/``upper`` : (N,) weight bounds."""

    x0: np.ndarray
    B: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    explained: np.ndarray  # (N,) share of variance along each axis (weights: NaN)

    @property
    def n(self) -> int:
        return int(self.B.shape[0])


def select_basis(X: np.ndarray, n_basis: int | None = None, var_share: float = 0.99,
                 max_basis: int = 40) -> Basis:
    """PCA-farthest-projected basis of the stacked frames.

    Parameters
    ----------
    X : (F, C) float array, all training frames.
    n_basis : number of basis expressions; ``None`` takes the fewest explaining ``var_share``
        of the variance, at most ``max_basis``.
    """
    X = np.asarray(X, dtype=np.float64)
    if X.ndim != 2 or X.shape[0] < 2:
        raise InvalidInput("`X` must be (F, C) with at least 2 frames")
    x0 = X.mean(axis=0)
    Xc = X - x0
    cov = Xc.T @ Xc / X.shape[0]                       # (C, C); C is small next to F
    evals, evecs = np.linalg.eigh(cov)
    order = np.argsort(evals)[::-1]
    evals, P = np.clip(evals[order], 0, None), evecs[:, order].T   # rows are axes
    share = evals / max(evals.sum(), 1e-300)
    if n_basis is None:
        n_basis = int(np.searchsorted(np.cumsum(share), var_share) + 1)
        n_basis = min(n_basis, max_basis)
    if not 1 <= n_basis <= min(X.shape):
        raise InvalidInput(f"`n_basis` must be between 1 and {min(X.shape)}, got {n_basis}")
    P = P[:n_basis]
    S = Xc @ P.T                                       # (F, N) scores along each axis
    far = np.argmax(np.abs(S), axis=0)
    scale = S[far, np.arange(n_basis)]                 # signed extent of the farthest frame
    B = scale[:, None] * P                             # projection of that frame onto its axis
    ones = np.ones(n_basis)
    return Basis(x0, B, -ones, ones, share[:n_basis])


def identity_basis(n_channels: int, lower: float = 0.0, upper: float = 1.0) -> Basis:
    """The basis of a blendshape-weight corpus: the named channels themselves."""
    return Basis(np.zeros(n_channels), np.eye(n_channels), np.full(n_channels, lower),
                 np.full(n_channels, upper), np.full(n_channels, np.nan))


def _is_orthogonal(B: np.ndarray) -> bool:
    G = B @ B.T
    d = np.diag(G)
    off = G - np.diag(d)
    return bool(np.all(np.abs(off) <= 1e-9 * np.sqrt(np.outer(d, d)) + 1e-12))


def fit_weights(X: np.ndarray, basis: Basis, method: str = "auto") -> tuple[np.ndarray, np.ndarray]:
    """Per-frame bounded least-squares weights and the fit residual.

    Parameters
    ----------
    X : (T, C) frames.
    method : "auto" (closed form for orthogonal rows, else BVLS), "closed" or "bvls".

    Returns
    -------
    W : (T, N) weights within [lower, upper].
    residual : (T,) per-frame ``|| x - (x0 + w B) ||``.
    """
    X = np.asarray(X, dtype=np.float64)
    B = basis.B
    if method == "auto":
        method = "closed" if _is_orthogonal(B) else "bvls"
    Xc = X - basis.x0
    if method == "closed":
        norms = np.einsum("nc,nc->n", B, B)
        W = np.clip(Xc @ B.T / norms, basis.lower, basis.upper)
    elif method == "bvls":
        from scipy.optimize import lsq_linear  # 0.3 s to import; only non-orthogonal bases

        W = np.empty((X.shape[0], basis.n))
        for t in range(X.shape[0]):
            W[t] = lsq_linear(B.T, Xc[t], bounds=(basis.lower, basis.upper), method="bvls").x
    else:
        raise InvalidInput(f"`method` must be 'auto', 'closed' or 'bvls', got {method!r}")
    residual = np.linalg.norm(Xc - W @ B, axis=1)
    return W, residual
