"""Eq. 2's data terms from a request's chosen statistics: per grid frame ``a = sum D/V`` and
``b = sum D mu/V`` (``targets``), or the Cohen-Massaro curves that need no solve (``dominance``).

mu(tau) is each phone's mean quintic (4.2) at the frame's normalised time tau in its phone (by
Horner's rule), V(tau) linear between its G grid points (flat statistics are constant); D the
phone-length weight ``n_i^-d_power`` of a frame of phone i (n_i frames). A phone too short to own
a grid frame still adds its target at tau = 0.5 to the nearest frame. The contributions of
``animeme.choice`` enter here: each bilabial's closure keypose held over +-closure_hold_s around
its own time, weighted ``closure_weight`` times the phone's per-frame weight, and each phone's
V times its missing-phone factor.
"""

from __future__ import annotations

import numpy as np

from animeme.choice import Choice
from animeme.model import Model
from animeme.tables import GRID, N_COEF

# The data terms' parameters that tuning chooses (``animeme.tuning``): the variance floor and
# the phone-length weight's exponent, (name, candidates, what a candidate rebuilds: nothing).
STAGES = (("var_floor", (0.005, 0.02, 0.08), False), ("d_power", (1.0, 0.5, 0.0), False))

def targets(model: Model, phones, choice: Choice, t: np.ndarray, lead: float):
    """Per grid frame: a = sum D/V and b = sum D mu/V, (J, N) each.

    These are the data terms of Eq. 2's normal equations, ``(diag(a) + lam K) y = b``: D is
    the phone-length weight ``n_i^-d_power`` of a frame of phone i (n_i frames), mu and V the
    animeme's mean and (floored) variance at the frame's normalised time tau in its phone.
    The choice's keyposes add each bilabial's closure pose at its own time, weighted
    ``closure_weight`` times the phone's per-frame weight; its ``v_scale`` multiplies V.

    Parameters
    ----------
    model : the model (its parameters and weight variance).
    phones : (unit, start, end) per phone, tiling the utterance (``_tile``).
    choice : every phone's statistics and contributions (``animeme.choice.choose``).
    t : (J,) grid frame times, evenly spaced from 0.
    lead : audio-visual lead (s): phone windows move this much earlier.

    Returns
    -------
    a, b : (J, N) arrays.
    """
    s = np.array([p[1] for p in phones]) - lead
    e = np.array([p[2] for p in phones]) - lead
    L, J = len(phones), t.shape[0]
    i = np.searchsorted(e, t, side="right")                         # owning phone per frame
    np.minimum(i, L - 1, out=i)
    dur = e - s
    di = dur[i]
    with np.errstate(divide="ignore", invalid="ignore"):             # zero-length phones: tau 0.5
        tau = np.where(di > 0, np.clip((t - s[i]) / di, 0.0, 1.0), 0.5)
    n = np.bincount(i, minlength=L)
    empty = np.flatnonzero(n == 0)
    # (phone, tau) pairs: frames 0..J-1, then each phone that owns no grid frame at tau 0.5
    pi, ti = i, tau
    if empty.size:
        pi, ti = np.concatenate([i, empty]), np.concatenate([tau, np.full(empty.size, 0.5)])
    n[empty] = 1
    Dphone = n.astype(np.float64) ** -float(model.params.d_power)   # D per frame of phone i
    mu, V = eval_stats(choice, pi, ti)                        # (J + E, N) each
    floor = model.params.var_floor * model.weight_var
    np.maximum(V, floor, out=V)
    if choice.v_scale is not None:
        V *= choice.v_scale[pi][:, None]
    # per (phone, tau) pair: ab[:, 0] = D / V (its part of a), ab[:, 1] = D mu / V (of b)
    ab = np.empty((pi.size, 2, mu.shape[1]))
    np.divide(Dphone[pi][:, None], V, out=ab[:, 0])
    np.multiply(ab[:, 0], mu, out=ab[:, 1])
    frames = ab.reshape(pi.size, -1)                  # (J + E, 2N): row j holds a_j and b_j
    rate = 1.0 / (t[1] - t[0]) if J > 1 else 1.0
    if empty.size:
        # phones that own no grid frame add their tau=0.5 target to the nearest frame
        near = np.clip(np.rint((0.5 * (s[empty] + e[empty]) - t[0]) * rate).astype(int), 0, J - 1)
        np.add.at(frames, near, frames[J:].copy())
    cw = float(model.params.closure_weight)
    if choice.keys is not None and cw > 0:
        ph, pose, kvar, ktau = choice.keys                          # (K,), (K, N), (K, N), (K,)
        kvar = np.maximum(kvar, floor)
        tk = s[ph] + ktau * dur[ph]
        # hold the closure over +-closure_hold_s (a bilabial closure lasts tens of ms, and a
        # one-frame target could fall between output frames): H frames of D / (V H) each
        h = int(round(float(model.params.closure_hold_s) * rate))
        offs = np.arange(-h, h + 1)
        fk = np.clip(np.rint((tk - t[0]) * rate).astype(int)[:, None] + offs, 0, J - 1)   # (K, H)
        wk = cw * Dphone[ph][:, None] / kvar / offs.size
        np.add.at(frames, fk.ravel(), np.repeat(np.hstack([wk, wk * pose]), offs.size, axis=0))
    return ab[:J, 0], ab[:J, 1]


def eval_stats(choice: Choice, pi: np.ndarray, ti: np.ndarray):
    """mu and V, (len(pi), N) each, of phone ``pi[j]``'s statistics at tau ``ti[j]``.

    mu(tau) is the animeme's mean quintic (4.2), ``sum_k coef_k tau^k`` by Horner's rule;
    V(tau) is linear between its G grid points. Flat statistics are constant in tau.
    """
    if choice.flat:
        return np.take(choice.coef, pi, axis=0), np.take(choice.var, pi, axis=0)   # (L, N) each
    coef = np.ascontiguousarray(choice.coef.transpose(1, 0, 2))    # (6, L, N): rows gather fast
    grid = choice.var                                               # (L, G, N)
    tau = ti[:, None]
    mu = np.take(coef[N_COEF - 1], pi, axis=0)
    for k in range(N_COEF - 2, -1, -1):
        mu *= tau
        mu += np.take(coef[k], pi, axis=0)
    g = ti * (GRID - 1)
    g0 = np.minimum(np.floor(g).astype(int), GRID - 2)              # grid interval of tau
    f = (g - g0)[:, None]
    grid = grid.reshape(-1, grid.shape[2])                          # row l G + g: V(tau_g) of l
    r = pi * GRID + g0
    V = np.take(grid, r, axis=0)
    V *= 1 - f
    V += np.take(grid, r + 1, axis=0) * f
    return mu, V


def dominance(model: Model, phones, choice: Choice, t: np.ndarray, lead: float) -> np.ndarray:
    """Cohen-Massaro: y(t) = sum_i g_i(t) T_i / sum_i g_i(t), g_i = exp(-theta (|t-c_i|/w_i)^c)
    (the dominance functions; ``g``, as ``D`` is the phone-length weight)."""
    theta = float(model.params.dominance_theta)
    c = float(model.params.dominance_c)
    T = choice.coef                                                 # (L, N) flat targets
    s = np.array([p[1] for p in phones]) - lead
    e = np.array([p[2] for p in phones]) - lead
    centre, half = 0.5 * (s + e), np.maximum(0.5 * (e - s), 0.01)
    out = np.empty((t.size, T.shape[1]))
    for a in range(0, t.size, 2048):                                # bounded memory
        tt = t[a:a + 2048]
        dist = np.abs(tt[None, :] - centre[:, None]) / half[:, None]
        log_g = -theta * dist ** c
        log_g -= log_g.max(axis=0, keepdims=True)
        g = np.exp(log_g)
        out[a:a + 2048] = (g.T @ T) / g.sum(axis=0)[:, None]
    return out
