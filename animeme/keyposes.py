"""Bilabial closure keyposes: the pose at the tightest lip closure of every P/B/M occurrence.

Averaging trajectories whose closures are not simultaneous fills the closure in; a keypose
table per context level (the paper's three) keeps it, and synthesis adds it as a target
(``Params.closure_weight``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from animeme.phones import BILABIALS
from animeme.tables import Occurrences, _Keyed, _group, _mean_var

KEY_WINDOW_S = 0.04    # the closure is looked for this far beyond each side of the phone


def closure_keyposes(W: np.ndarray, fps: float, phones, aperture: np.ndarray,
                     lead_s: float = 0.0, closed_below: float = np.inf) -> tuple[np.ndarray, np.ndarray]:
    """Pose and normalised time of the tightest lip closure of every bilabial occurrence.

    ``aperture`` : (T,) lip opening per frame (e.g. the inner-lip gap). Averaging trajectories
    whose closures are not simultaneous fills the closure in; the keypose keeps it. An
    occurrence whose lips never get below ``closed_below`` (a tracking miss or a reduced
    closure) gives no keypose (NaN): the target is what a closure looks like.
    """
    n, N = len(phones), W.shape[1]
    pose, tau = np.full((n, N), np.nan), np.full(n, np.nan)
    t = np.arange(W.shape[0]) / fps
    for k, (p, s, e) in enumerate(phones):
        if p not in BILABIALS:
            continue
        s, e = s - lead_s, e - lead_s
        sel = np.flatnonzero((t >= s - KEY_WINDOW_S) & (t <= e + KEY_WINDOW_S))
        if sel.size == 0:
            sel = np.array([int(np.clip(round(0.5 * (s + e) * fps), 0, W.shape[0] - 1))])
        f = sel[np.argmin(aperture[sel])]
        if aperture[f] >= closed_below:
            continue
        pose[k] = W[f]
        tau[k] = (t[f] - s) / (e - s) if e > s else 0.5
    return pose, tau



@dataclass(frozen=True)
class KeyLevel(_Keyed):
    """Closure keyposes of one context level: keys, counts, mean pose, its variance, tau."""

    keys: tuple[str, ...]
    count: np.ndarray       # (K,)
    pose: np.ndarray        # (K, N)
    var: np.ndarray         # (K, N)
    tau: np.ndarray         # (K,)



def _key_levels(occ: Occurrences, keys: dict[str, list[str]], units: list[str]) -> dict | None:
    """Keypose tables for the units all of whose occurrences are bilabial phones (averaging
    the occurrences that have a keypose)."""
    other = {u for u, p in zip(units, occ.phone) if p not in BILABIALS}
    has = ~np.isnan(occ.key_tau)
    sel = [i for i, u in enumerate(units) if u not in other and has[i]]
    if not sel:
        return None
    out = {}
    for level, lk in keys.items():
        names, groups = _group([lk[i] for i in sel])
        idx = [np.asarray(sel)[g] for g in groups]
        out[level] = KeyLevel(tuple(names), np.array([len(g) for g in idx], dtype=np.int64),
                              *_mean_var(occ.key_pose, idx),
                              np.array([occ.key_tau[g].mean() for g in idx]))
    return out

