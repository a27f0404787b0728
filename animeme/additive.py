"""The additive level: a target for a phone in a context the corpus may never have had.

``Additive`` holds the tables (per phone an intercept, per neighbour an effect, pose slopes
shared by every phone), ``fit_additive`` fits them by ridge regression over a phone's
occurrences, and ``Additive.predict`` is the reference prediction, string-keyed, one context at
a time (synthesis reads the compiled form in ``animeme.levels``, held equal to this by tests).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from animeme.phones import SIL, phone_class
from animeme.tables import (GRID, N_COEF, _GRID_PHI, Flat, Level, Occurrences, _append, _group, bi_key, right_key,
                            tri_key)

ADDITIVE_RIDGE = 10.0   # default ridge of ``fit_additive`` (pseudo-occurrences per effect)
# How many phones beyond each neighbour the additive level's pose slopes read (issue 11f):
# ``prev2 .. prev{1+OUTER_DEPTH}`` before the left neighbour, ``next2 ..`` after the right one.
OUTER_DEPTH = 2
# the neighbour-pose slopes' rows ``side:j``: the left and the right neighbour, then (models
# since issue 11f) the phones beyond them, nearest first (a model has a prefix of these)
SLOPE_SIDES = ("left", "right") + tuple(f"{side}{d}" for d in range(2, 6) for side in ("left", "right"))
POSE_RIDGE = 1e-3       # ``_pose_slopes``: share of the normal equations' diagonal added to it


@dataclass(frozen=True)
class Additive:
    """The additive (factorial) animeme of a phone in a context the corpus may never have had.

    ``mu(tau | prev, ph, next) = a_ph(tau) + S_l(tau) P(prev) + S_r(tau) P(next) + sum_d (S_ld(tau)
    P(prev_d) + S_rd(tau) P(next_d)) + l_{c(prev),ph} + l_{prev,ph} + r_{ph,c(next)} + r_{ph,next}``
    in quintic coefficients (per basis dimension): the phone's intercept; the neighbours' flat
    mean poses ``P`` (the inventory's flat table) times slopes shared by every phone (how far a
    phone's ends move toward its neighbours), and likewise the poses of the phones beyond them,
    ``prev_d`` d phones before and ``next_d`` d phones after (d = 2 .. 1 + ``OUTER_DEPTH``;
    coarticulation reaches past one phone: anticipatory rounding, a jaw that opens for the
    vowel after next; tables since issue 11f, older ones have the neighbours' slopes only); and a
    left- and a right-neighbour effect, each as the neighbour's articulatory class
    (``phone_class``) and as the neighbour itself, per phone by one ridge regression over all its
    occurrences (``fit_additive``), so an effect is learned from every occurrence with that
    neighbour whatever the other one was. A neighbour never seen next to the phone contributes its
    pose and its class's effect, an unseen class its pose only. ``V(tau)`` is the phone's residual
    variance about the fit, each occurrence left out with its triphone (times
    ``Params.additive_var`` at synthesis).

    intercept : keyed by phone: count, ``a_ph`` coefficients, residual V on the grid.
    left : keyed ``prev-ph`` and ``c(prev)-ph``: count, effect coefficients (var unused, zero).
    right : keyed ``ph+next`` and ``ph+c(next)``, likewise.
    slopes : rows ``left:j`` and ``right:j`` (j < N): the effect of the left (right) neighbour's
        pose in dimension j on the coefficients of every dimension, ``S_l``, ``S_r``; then (since
        issue 11f) rows ``left2:j``, ``right2:j``, ``left3:j``, ... (``SLOPE_SIDES``; var
        unused); None: no pose term.
    """

    intercept: "Level"
    left: "Level"
    right: "Level"
    slopes: "Level | None" = None      # rows "left:j", "right:j", "left2:j", ...: pose slopes, (6, N) each

    def predict(self, contexts: Sequence[tuple[str, str, str]], pose: "Flat | None" = None,
                outer: Sequence[tuple[str, ...]] | None = None) -> "Level":
        """A table with one row per ``(prev, ph, next)`` of ``contexts`` (ph in ``intercept``),
        keyed by the triphone. ``pose``: the inventory's flat table, whose mean poses the
        neighbour-pose slopes multiply (when the tables have them). ``outer``: per context the
        phones beyond its neighbours in ``SLOPE_SIDES[2:]``'s order ``(prev2, next2, prev3,
        ...)``, as many as the slopes of the model have sides (None: silence beyond)."""
        ix, lx, rx = self.intercept.index(), self.left.index(), self.right.index()
        rows = [ix[ph] for _, ph, _ in contexts]
        coef = np.array(self.intercept.coef[rows], dtype=np.float64)
        if pose is not None and self.slopes is not None:
            px = pose.index()            # every unit of a request is in it (``_check_units``)
            N = pose.mean.shape[1]
            k = len(self.slopes.keys) // N                         # sides: 2, 4, 6, ...
            beyond = outer if outer is not None else [(SIL,) * (k - 2)] * len(contexts)
            at = np.array([[px[u] for u in (prev, nxt) + tuple(far[:k - 2])]
                           for (prev, _, nxt), far in zip(contexts, beyond)], dtype=np.intp)
            z = pose.mean[at].reshape(len(contexts), k * N)                 # (L, kN) side after side
            coef += np.einsum("lj,jkd->lkd", z, self.slopes.coef)
        for n, (prev, ph, nxt) in enumerate(contexts):
            for table, index, keys in (
                    (self.left, lx, (bi_key(prev, ph), bi_key(phone_class(prev), ph))),
                    (self.right, rx, (right_key(ph, nxt), right_key(ph, phone_class(nxt))))):
                for k in keys:
                    r = index.get(k)
                    if r is not None:
                        coef[n] += table.coef[r]
        return Level(tuple(tri_key(*c) for c in contexts), self.intercept.count[rows], coef,
                     np.array(self.intercept.var[rows], dtype=np.float64))



def additive_from(occ: Occurrences, ridge: float = ADDITIVE_RIDGE,
                  pose: Mapping[str, np.ndarray] | None = None) -> Additive:
    """``fit_additive`` on a set of phone occurrences: each weighted by its duration, and the
    phones beyond the neighbours in the pose slopes when ``occ`` has them."""
    return fit_additive(occ.phone, occ.prev, occ.next, occ.coef, ridge, pose, occ.duration, occ.beyond)


def fit_additive(phone: Sequence[str], prev: Sequence[str], nxt: Sequence[str], coef: np.ndarray,
                 ridge: float = ADDITIVE_RIDGE, pose: Mapping[str, np.ndarray] | None = None,
                 duration: np.ndarray | None = None,
                 outer: Sequence[Sequence[str]] | None = None) -> Additive:
    """The ``Additive`` tables from occurrences (labels and (n, 6, N) quintic coefficients).

    With ``pose`` (unit -> (N,) mean pose, the flat table), first the neighbour-pose slopes,
    shared by every phone (``_pose_slopes``): the least squares of the occurrences'
    coefficients, centred per phone, on the left and the right neighbour's poses (all N
    dimensions each), and with ``outer`` (one sequence per side of ``SLOPE_SIDES[2:]``, prev2,
    next2, ...: per occurrence that phone) those of the phones beyond them, centred likewise.
    Then per phone, on what the slopes leave, the least-squares fit by one-hot features (intercept; left neighbour's class, left neighbour;
    right neighbour's class, right neighbour) with ``ridge`` times the identity added to the
    normal equations of every feature but the intercept: ``(X^T X + ridge P) beta = X^T Y``,
    P = diag(0, 1, ..., 1). The ridge splits a neighbour's effect between its class and itself
    (more to the class when the neighbour is rare) and shrinks a rarely seen effect toward none.
    The slopes carry what one-hot effects cannot: a neighbour never seen next to the phone
    still moves its ends toward its own pose. The intercept's V is the phone's residual
    variance about the fit *left out by triphone* (``_left_out``: each occurrence predicted by
    the fit without its own triphone's occurrences), since the built target stands for
    contexts the corpus never had (issue 11e: on the three word folds of the unseen split's
    training part, unseen-triphone frames 2.310/2.316/2.607 -> 2.301/2.300/2.594 mm).

    ``duration`` (seconds per occurrence): every sum above (slopes, ridge fit, left-out V) weighs
    each occurrence by its duration over its phone's mean duration, so the fit minimises the
    error per frame, as lip-sync is judged (and tuning scores), not per occurrence, in which a
    two-frame phone whose resampled trajectory is mostly interpolation counts as much as a long
    vowel. Issue 11f, on the same three word folds (the build's other parameters fixed):
    2.306/2.302/2.567 mm, with the durations 2.293/2.297/2.562, with them and the slopes of the
    phone beyond each neighbour 2.289/2.267/2.509; the depth ``OUTER_DEPTH`` likewise
    (docs/method.md).
    """
    names, groups = _group(list(phone))
    N = coef.shape[2]
    wt = np.ones(len(phone))
    if duration is not None:               # each occurrence weighs its length, a phone's mean 1
        d = np.asarray(duration, dtype=np.float64)
        for g in groups:
            m = float(d[g].mean())
            if m > 0:
                wt[g] = d[g] / m
    out = {"intercept": ([], [], [], []), "left": ([], [], [], []), "right": ([], [], [], [])}
    slopes = None
    if pose is not None:
        sides = [prev, nxt] + (list(outer) if outer is not None else [])
        Z = np.hstack([np.array([pose[u] for u in side]) for side in sides])      # (n, sides x N)
        slopes = _pose_slopes(coef, Z, groups, wt)
        coef = coef - np.einsum("nj,jkd->nkd", Z, slopes)
    for ph, g in zip(names, groups):
        feats = [[("left", bi_key(phone_class(prev[i]), ph)), ("left", bi_key(prev[i], ph)),
                  ("right", right_key(ph, phone_class(nxt[i]))), ("right", right_key(ph, nxt[i]))]
                 for i in g]
        cols = sorted({f for row in feats for f in row})
        col = {f: j + 1 for j, f in enumerate(cols)}
        X = np.zeros((len(g), len(cols) + 1))
        X[:, 0] = 1.0
        for r, row in enumerate(feats):
            X[r, [col[f] for f in row]] = 1.0
        w = wt[g]
        A = X.T @ (w[:, None] * X)
        A[np.arange(1, A.shape[0]), np.arange(1, A.shape[0])] += ridge
        Y = coef[g].reshape(len(g), -1)
        beta = np.linalg.lstsq(A, X.T @ (w[:, None] * Y), rcond=None)[0]
        tri = [tri_key(prev[i], ph, nxt[i]) for i in g]
        resid = np.einsum("gk,nkd->ngd", _GRID_PHI,
                          (Y - _left_out(X, Y, beta, A, tri, w)).reshape(len(g), N_COEF, N))
        beta = beta.reshape(-1, N_COEF, N)
        var = np.einsum("n,ngd->gd", w, resid ** 2) / w.sum() * len(g) / max(len(g) - 1, 1)
        _append(out["intercept"], ph, len(g), beta[0], var)
        counts = X[:, 1:].sum(axis=0)
        for (side, key), j in col.items():
            _append(out[side], key, int(counts[j - 1]), beta[j], np.zeros((GRID, N)))
    tables = {side: Level(tuple(k), np.array(c, dtype=np.int64), np.array(m).reshape(-1, N_COEF, N),
                          np.array(v).reshape(-1, GRID, N)) for side, (k, c, m, v) in out.items()}
    if slopes is not None:
        keys = tuple(f"{side}:{j}" for side in SLOPE_SIDES[:len(slopes) // N] for j in range(N))
        tables["slopes"] = Level(keys, np.full(len(keys), len(phone), dtype=np.int64), slopes,
                                 np.zeros((len(keys), GRID, N)))
    return Additive(**tables)


def _left_out(X: np.ndarray, Y: np.ndarray, beta: np.ndarray, A: np.ndarray,
              keys: Sequence[str], w: np.ndarray | None = None) -> np.ndarray:
    """(n, D) each row's prediction by the ridge fit ``beta = A^-1 X^T W Y`` refitted without
    the rows of its own key (its triphone: the rows of one key share one feature row ``x``);
    ``w``: the rows' weights (W = diag(w); None: 1).

    Closed form (Sherman-Morrison): without the rows of weight sum ``n_k`` and weighted sum
    ``s`` the fit predicts ``(x beta - h s) / (1 - n_k h)`` at ``x``, ``h = x A^-1 x``. Where
    that is undefined (a key that holds all the rows' evidence for a direction of ``A``:
    ``1 - n_k h`` ~ 0) the in-sample prediction stands. So a phone's built-target variance is
    what its unseen contexts leave, not its seen ones' scatter (which the fit has absorbed)."""
    fitted = X @ beta
    out = fitted.copy()
    w = np.ones(len(X)) if w is None else w
    Ainv = np.linalg.pinv(A)
    rows: dict[str, list[int]] = {}
    for r, k in enumerate(keys):
        rows.setdefault(k, []).append(r)
    for rr in rows.values():
        x = X[rr[0]]
        h = float(x @ Ainv @ x)
        den = 1.0 - float(w[rr].sum()) * h
        if den > 1e-6:
            out[rr] = (fitted[rr[0]] - h * (w[rr, None] * Y[rr]).sum(axis=0)) / den
    return out


def _pose_slopes(coef: np.ndarray, Z: np.ndarray, groups, w=None) -> np.ndarray:
    """(J, 6, N) slopes ``S`` of ``coef[:, k, d] ~ a_ph[k, d] + sum_j S[j, k, d] z[:, j]`` with
    ``z`` the rows of ``Z`` (n, J: the poses of the sides of ``SLOPE_SIDES``, every dimension,
    side after side), by least squares over all occurrences weighted by ``w`` (None: 1; the
    phone intercepts ``a_ph`` removed by centring every variable within each phone's
    ``groups``, weighted likewise); ``POSE_RIDGE`` times the diagonal of ``z^T z`` is added to
    it (the poses' dimensions are few and well spread: a safeguard, not a prior), and a tiny
    constant, so a dimension constant over the corpus gets slope 0."""
    Y, Z = coef.copy(), Z.copy()
    w = np.ones(len(Y)) if w is None else w
    for g in groups:
        for x in (Y, Z):
            x[g] -= np.tensordot(w[g], x[g], axes=1) / w[g].sum()
    Zw = w[:, None] * Z
    G = Zw.T @ Z
    d = np.diag_indices_from(G)
    G[d] = G[d] * (1.0 + POSE_RIDGE) + 1e-9 * max(float(G[d].mean()), 1e-12)   # a constant channel: slope 0
    S = np.linalg.solve(G, Zw.T @ Y.reshape(len(Y), -1))           # (J, 6N)
    return S.reshape(Z.shape[1], N_COEF, -1)

