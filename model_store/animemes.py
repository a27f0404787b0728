"""Animemes (paper 4.2) and the context tables (paper 4.3).

Every phone occurrence's weight trajectory is sampled at ``M`` evenly spaced normalised
times in [0, 1] by linear interpolation of the frame sequence (frame k at ``k / fps``; a
phone of one or two frames still yields M samples), then fitted per basis dimension with a
degree-5 polynomial in the normalised time ``tau`` (monomials ``tau^0..tau^5``; with M >= 11
samples on [0, 1] the least-squares problem is well conditioned, cond ~ 1e4).

Context tables group the occurrences three ways: triphone ``prev-ph+next``, left biphone
``prev-ph`` and the phone alone ``ph``. Each group stores its count, the mean coefficients
(so the instantaneous mean ``mu(tau)`` is the mean polynomial) and the instantaneous
variance ``V(tau)`` sampled on a grid of ``G`` normalised times (the across-occurrence
variance of the fitted trajectories, ddof=1 where count >= 2; linear interpolation between
grid points at synthesis). Flat (Ezzat) statistics are the mean and variance of each
occurrence's mean pose. Unit labels can be mapped (e.g. phones -> visemes) before grouping.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

DEGREE = 5
N_COEF = DEGREE + 1
N_SAMPLES = 21
GRID = 11


def tri_key(prev: str, ph: str, nxt: str) -> str:
    return f"{prev}-{ph}+{nxt}"


def bi_key(prev: str, ph: str) -> str:
    return f"{prev}-{ph}"


def powers(tau: np.ndarray) -> np.ndarray:
    """(len(tau), 6) monomial design matrix ``tau^0..tau^5``."""
    return np.asarray(tau, dtype=np.float64)[:, None] ** np.arange(N_COEF)


_TAU = np.linspace(0.0, 1.0, N_SAMPLES)
_PINV = np.linalg.pinv(powers(_TAU))          # (6, M): least-squares quintic fit
_GRID_TAU = np.linspace(0.0, 1.0, GRID)
_GRID_PHI = powers(_GRID_TAU)                 # (G, 6)


@dataclass
class Occurrences:
    """All phone occurrences of a set of utterances, in basis-weight space."""

    phone: list[str]
    prev: list[str]
    next: list[str]
    coef: np.ndarray        # (n, 6, N) quintic coefficients
    pose: np.ndarray        # (n, N) mean pose over the occurrence (flat statistics)
    duration: np.ndarray    # (n,) seconds
    utt: np.ndarray         # (n,) index of the utterance each came from


def sample_trajectory(W: np.ndarray, fps: float, phones: Sequence[tuple[str, float, float]],
                      lead_s: float = 0.0) -> np.ndarray:
    """(n_phones, M, N) samples of ``W`` over each phone at the normalised times.

    ``lead_s`` > 0 reads the frames that much earlier than the phone times (lips lead sound).
    """
    s = np.array([p[1] for p in phones]) - lead_s
    e = np.array([p[2] for p in phones]) - lead_s
    t = s[:, None] + _TAU[None, :] * (e - s)[:, None]            # (n, M)
    flat_t = t.ravel()
    # linear interpolation in one pass for every dimension: index and weight once
    pos = np.clip(flat_t * fps, 0.0, W.shape[0] - 1.0)
    i0 = np.minimum(np.floor(pos).astype(int), max(W.shape[0] - 2, 0))
    frac = (pos - i0)[:, None]
    i1 = np.minimum(i0 + 1, W.shape[0] - 1)
    Y = W[i0] * (1 - frac) + W[i1] * frac
    return Y.reshape(len(phones), N_SAMPLES, W.shape[1])


def fit_quintics(samples: np.ndarray) -> np.ndarray:
    """(n, M, N) samples -> (n, 6, N) least-squares quintic coefficients."""
    return np.einsum("km,nmd->nkd", _PINV, samples)


def collect_occurrences(weights: Sequence[np.ndarray], fps: Sequence[float],
                        phones: Sequence[Sequence[tuple[str, float, float]]],
                        lead_s: float = 0.0) -> Occurrences:
    """Occurrences of every phone of every utterance (SIL pads both edges as context)."""
    labels, prevs, nexts, coefs, poses, durs, utt = [], [], [], [], [], [], []
    for u, (W, f, ph) in enumerate(zip(weights, fps, phones)):
        S = sample_trajectory(W, f, ph, lead_s)
        coefs.append(fit_quintics(S))
        poses.append(S.mean(axis=1))
        names = [p[0] for p in ph]
        labels += names
        prevs += ["SIL"] + names[:-1]
        nexts += names[1:] + ["SIL"]
        durs.append([p[2] - p[1] for p in ph])
        utt.append(np.full(len(ph), u))
    return Occurrences(labels, prevs, nexts, np.concatenate(coefs), np.concatenate(poses),
                       np.concatenate(durs).astype(np.float64), np.concatenate(utt))


@dataclass(frozen=True)
class Level:
    """One context level: keys, counts, mean coefficients and V on the grid."""

    keys: tuple[str, ...]
    count: np.ndarray       # (K,)
    coef: np.ndarray        # (K, 6, N)
    var: np.ndarray         # (K, G, N)

    def index(self) -> dict[str, int]:
        return {k: i for i, k in enumerate(self.keys)}


@dataclass(frozen=True)
class Flat:
    keys: tuple[str, ...]
    count: np.ndarray       # (K,)
    mean: np.ndarray        # (K, N)
    var: np.ndarray         # (K, N)


@dataclass(frozen=True)
class Inventory:
    """The statistics of one unit inventory (phones, or the visemes of one scheme)."""

    tri: Level
    bi: Level
    uni: Level
    flat: Flat
    dur_keys: tuple[str, ...]
    dur_mean: np.ndarray    # (K,) seconds
    dur_std: np.ndarray     # (K,)
    dur_count: np.ndarray   # (K,)

    @property
    def units(self) -> tuple[str, ...]:
        return self.uni.keys


def _group(keys: list[str]) -> tuple[list[str], list[np.ndarray]]:
    order: dict[str, list[int]] = {}
    for i, k in enumerate(keys):
        order.setdefault(k, []).append(i)
    names = sorted(order)
    return names, [np.asarray(order[k]) for k in names]


def _level(keys: list[str], coef: np.ndarray) -> Level:
    names, groups = _group(keys)
    K, N = len(names), coef.shape[2]
    count = np.array([len(g) for g in groups], dtype=np.int64)
    mean = np.empty((K, N_COEF, N))
    var = np.zeros((K, GRID, N))
    for k, g in enumerate(groups):
        c = coef[g]
        mean[k] = c.mean(axis=0)
        if len(g) >= 2:
            traj = np.einsum("gk,nkd->ngd", _GRID_PHI, c)       # (n, G, N) fitted trajectories
            var[k] = traj.var(axis=0, ddof=1)
    return Level(tuple(names), count, mean, var)


def build_inventory(occ: Occurrences, label_map: Callable[[str], str] | None = None) -> Inventory:
    """Context tables, flat and duration statistics, with labels mapped by ``label_map``."""
    m = label_map or (lambda p: p)
    ph = [m(p) for p in occ.phone]
    pv = [m(p) for p in occ.prev]
    nx = [m(p) for p in occ.next]
    tri = _level([tri_key(a, b, c) for a, b, c in zip(pv, ph, nx)], occ.coef)
    bi = _level([bi_key(a, b) for a, b in zip(pv, ph)], occ.coef)
    uni = _level(ph, occ.coef)
    names, groups = _group(ph)
    fcount = np.array([len(g) for g in groups], dtype=np.int64)
    fmean = np.stack([occ.pose[g].mean(axis=0) for g in groups])
    fvar = np.stack([occ.pose[g].var(axis=0, ddof=1) if len(g) > 1 else np.zeros(occ.pose.shape[1])
                     for g in groups])
    dmean = np.array([occ.duration[g].mean() for g in groups])
    dstd = np.array([occ.duration[g].std(ddof=1) if len(g) > 1 else 0.0 for g in groups])
    flat = Flat(tuple(names), fcount, fmean, fvar)
    return Inventory(tri, bi, uni, flat, tuple(names), dmean, dstd, fcount)
