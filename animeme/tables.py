"""Context tables: rows of statistics named by string keys, and how they are grouped.

A ``Level`` is one context table (count, mean quintic coefficients, V on the grid); ``Flat``
the Ezzat baseline's per-phone mean pose and variance. Keys spell a context: ``prev-ph+next``
(``tri_key``), ``prev-ph`` (``bi_key``), ``ph+next`` (``right_key``); no unit of any inventory
holds ``-`` or ``+``, so a key parses back into its units (``animeme.levels`` compiles the
tables into integer codes that way).
"""

from __future__ import annotations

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


def right_key(ph: str, nxt: str) -> str:
    return f"{ph}+{nxt}"


def powers(tau: np.ndarray) -> np.ndarray:
    """(len(tau), 6) monomial design matrix ``tau^0..tau^5``."""
    return np.asarray(tau, dtype=np.float64)[:, None] ** np.arange(N_COEF)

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
    key_pose: np.ndarray | None = None   # (n, N) pose at the bilabial closure (NaN elsewhere)
    key_tau: np.ndarray | None = None    # (n,) its normalised time within the phone
    # the phones beyond the neighbours, one list per side of ``SLOPE_SIDES[2:]`` (prev2, next2,
    # prev3, ...; SIL beyond the edge), ``OUTER_DEPTH`` each way
    beyond: tuple[list[str], ...] | None = None


class _Keyed:
    """A table of rows named by ``keys``."""

    keys: tuple[str, ...]

    def index(self) -> dict[str, int]:
        """Key -> row (built once per table; the table is immutable)."""
        ix = self.__dict__.get("_ix")
        if ix is None:
            ix = {k: i for i, k in enumerate(self.keys)}
            object.__setattr__(self, "_ix", ix)
        return ix


@dataclass(frozen=True)
class Level(_Keyed):
    """One context level: keys, counts, mean coefficients and V on the grid."""

    keys: tuple[str, ...]
    count: np.ndarray       # (K,)
    coef: np.ndarray        # (K, 6, N)
    var: np.ndarray         # (K, G, N)



@dataclass(frozen=True)
class Flat(_Keyed):
    keys: tuple[str, ...]
    count: np.ndarray       # (K,)
    mean: np.ndarray        # (K, N)
    var: np.ndarray         # (K, N)




def _group(keys: list[str]) -> tuple[list[str], list[np.ndarray]]:
    order: dict[str, list[int]] = {}
    for i, k in enumerate(keys):
        order.setdefault(k, []).append(i)
    names = sorted(order)
    return names, [np.asarray(order[k]) for k in names]


def _mean_var(x: np.ndarray, groups: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Per group the mean of the rows of ``x`` and their variance (ddof 1; 0 for one row)."""
    mean = np.stack([x[g].mean(axis=0) for g in groups])
    var = np.stack([x[g].var(axis=0, ddof=1) if len(g) > 1 else np.zeros(x.shape[1:]) for g in groups])
    return mean, var


def _grouped_mean_var(keys: list[str], *xs: np.ndarray):
    """``_group`` + ``_mean_var`` without a Python loop over the keys (a level of a
    900-utterance corpus has ~1000 of them, and a build assembles its tables ~20 times while
    it tunes): the sorted distinct keys, their counts, then per array of ``xs`` (rows = the
    keys' items) the per-key mean of its rows and their variance (ddof 1; 0 for one row)."""
    names, inv = np.unique(np.asarray(keys, dtype=str), return_inverse=True)
    order = np.argsort(inv, kind="stable")
    count = np.bincount(inv, minlength=len(names))
    starts = np.concatenate([[0], np.cumsum(count)[:-1]])
    out = []
    for x in xs:
        shape = (-1,) + (1,) * (x.ndim - 1)
        rows = x[order]
        mean = np.add.reduceat(rows, starts, axis=0) / count.reshape(shape)
        dev = rows - np.repeat(mean, count, axis=0)
        ss = np.add.reduceat(dev * dev, starts, axis=0)
        out.append((mean, np.where(count.reshape(shape) > 1,
                                   ss / np.maximum(count - 1, 1).reshape(shape), 0.0)))
    return [str(k) for k in names], count.astype(np.int64), out


def _level(keys: list[str], coef: np.ndarray, traj: np.ndarray | None = None) -> Level:
    """One context table: per key the mean quintic coefficients and the variance of the fitted
    trajectories on the grid. ``traj``: the (n, G, N) fitted trajectories of ``coef`` when the
    caller has them (the same for every level of an inventory)."""
    if traj is None:
        traj = np.einsum("gk,nkd->ngd", _GRID_PHI, coef)
    names, count, ((mean, _), (_, var)) = _grouped_mean_var(keys, coef, traj)
    return Level(tuple(names), count, mean, var)



def _append(acc: tuple[list, list, list, list], key: str, count: int, coef, var) -> None:
    for lst, x in zip(acc, (key, count, coef, var)):
        lst.append(x)

