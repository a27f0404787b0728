"""Animemes (paper 4.2) and the context tables (paper 4.3).

Every phone occurrence's weight trajectory is sampled at ``M`` evenly spaced normalised
times in [0, 1] by linear interpolation of the frame sequence (frame k at ``k / fps``; a
phone of one or two frames still yields M samples), then fitted per basis dimension with a
degree-5 polynomial in the normalised time ``tau`` (monomials ``tau^0..tau^5``; with M >= 11
samples on [0, 1] the least-squares problem is well conditioned, cond ~ 1e4).

Context tables group the occurrences three ways in the paper (``PAPER_LEVELS``): ``triphone``
``prev-ph+next`` (the paper's bi-sensitive context), left ``biphone`` ``prev-ph``
(uni-sensitive) and ``phone`` alone (context-insensitive). For text beyond the corpus's
words, three more (``LEVELS`` holds all six, most specific first): ``class-triphone``
``c(prev)-ph+c(next)`` and ``class-biphone`` ``c(prev)-ph`` name the neighbours by their
articulatory class (``animeme.phones.PHONE_CLASSES``), ``right-biphone`` ``ph+next`` keeps the
right neighbour (anticipatory rounding) and ``class-right`` ``ph+c(next)`` its class. Which of them synthesis consults, in ``LEVELS``'s
order, is the model's ``Params.contexts`` (a name of ``CONTEXTS``), chosen on validation at
build time. Each group stores its count, the mean coefficients
(so the instantaneous mean ``mu(tau)`` is the mean polynomial) and the instantaneous
variance ``V(tau)`` sampled on a grid of ``G`` normalised times (the across-occurrence
variance of the fitted trajectories, ddof=1 where count >= 2; linear interpolation between
grid points at synthesis). Flat (Ezzat) statistics are the mean and variance of each
occurrence's mean pose. Unit labels can be mapped (e.g. phones -> visemes) before grouping.

``fallback`` is the one rule (4.3) that picks a level for a phone in its context, used for
the animeme targets and for the closure keyposes alike: the most specific level whose row
has ``count >= min_count``; the phone level needs only to exist.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from animeme.phones import BILABIALS, SIL, phone_class

DEGREE = 5
N_COEF = DEGREE + 1
N_SAMPLES = 21
GRID = 11
ADDITIVE_RIDGE = 10.0   # default ridge of ``fit_additive`` (pseudo-occurrences per effect)
# How many phones beyond each neighbour the additive level's pose slopes read (issue 11f):
# ``prev2 .. prev{1+OUTER_DEPTH}`` before the left neighbour, ``next2 ..`` after the right one.
OUTER_DEPTH = 2
# the neighbour-pose slopes' rows ``side:j``: the left and the right neighbour, then (models
# since issue 11f) the phones beyond them, nearest first (a model has a prefix of these)
SLOPE_SIDES = ("left", "right") + tuple(f"{side}{d}" for d in range(2, 6) for side in ("left", "right"))
POSE_RIDGE = 1e-3       # ``_pose_slopes``: share of the normal equations' diagonal added to it
PAPER_LEVELS = ("triphone", "biphone", "phone")       # the paper's (4.3); every inventory has them
CLASS_LEVELS = ("class-triphone", "right-biphone", "class-biphone", "class-right")   # phones only
LEVELS = ("triphone", "class-triphone", "biphone", "right-biphone", "class-biphone", "class-right",
          "additive", "phone")
# The level sequences synthesis may consult (``Params.contexts``), each in LEVELS's order.
CONTEXTS: dict[str, tuple[str, ...]] = {
    "paper": PAPER_LEVELS,
    "classes": ("triphone", "class-triphone", "biphone", "class-biphone", "class-right", "phone"),
    "right": ("triphone", "biphone", "right-biphone", "phone"),
    "classes+right": tuple(lv for lv in LEVELS if lv != "additive"),
    "additive": ("triphone", "additive", "phone"),
    "biphone+additive": ("triphone", "biphone", "additive", "phone"),
    "classes+additive": ("triphone", "class-triphone", "additive", "phone"),
}


def tri_key(prev: str, ph: str, nxt: str) -> str:
    return f"{prev}-{ph}+{nxt}"


def bi_key(prev: str, ph: str) -> str:
    return f"{prev}-{ph}"


def right_key(ph: str, nxt: str) -> str:
    return f"{ph}+{nxt}"


def context_keys(prev: str, ph: str, nxt: str) -> dict[str, str]:
    """The key of ``ph`` between ``prev`` and ``nxt`` at every level of ``LEVELS``."""
    cp, cn = phone_class(prev), phone_class(nxt)
    return {"triphone": tri_key(prev, ph, nxt), "class-triphone": tri_key(cp, ph, cn),
            "biphone": bi_key(prev, ph), "right-biphone": right_key(ph, nxt),
            "class-biphone": bi_key(cp, ph), "class-right": right_key(ph, cn), "additive": ph,
            "phone": ph}


def neighbours(units: Sequence[str], edge: str) -> list[tuple[str, str, str]]:
    """``(prev, unit, next)`` of every unit of a sequence; ``edge`` (silence) pads both ends."""
    units = list(units)
    return list(zip([edge] + units[:-1], units, units[1:] + [edge]))


def fallback(tables: Mapping[str, "_Keyed"], keys: Mapping[str, str], min_count: int,
             levels: Sequence[str] = LEVELS) -> tuple[str, int] | None:
    """``(level, row)`` of the first of ``levels`` whose table has ``keys[level]`` with
    ``count >= min_count`` (the ``phone`` level: any count); None if none has it."""
    for level in levels:
        table = tables.get(level)
        row = None if table is None else table.index().get(keys[level])
        if row is not None and (level == "phone" or table.count[row] >= min_count):
            return level, row
    return None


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
    key_pose: np.ndarray | None = None   # (n, N) pose at the bilabial closure (NaN elsewhere)
    key_tau: np.ndarray | None = None    # (n,) its normalised time within the phone
    # the phones beyond the neighbours, one list per side of ``SLOPE_SIDES[2:]`` (prev2, next2,
    # prev3, ...; SIL beyond the edge), ``OUTER_DEPTH`` each way
    beyond: tuple[list[str], ...] | None = None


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


def collect_occurrences(weights: Sequence[np.ndarray], fps: Sequence[float],
                        phones: Sequence[Sequence[tuple[str, float, float]]],
                        lead_s: float = 0.0,
                        apertures: Sequence[np.ndarray] | None = None,
                        closed_below: float = np.inf) -> Occurrences:
    """Occurrences of every phone of every utterance (SIL pads both edges as context).

    With ``apertures`` (per utterance (T,) lip openings), bilabial closure keyposes too.
    """
    labels, prevs, nexts, coefs, poses, durs, utt = [], [], [], [], [], [], []
    beyond: list[list[str]] = [[] for _ in range(2 * OUTER_DEPTH)]
    kposes, ktaus = [], []
    for u, (W, f, ph) in enumerate(zip(weights, fps, phones)):
        S = sample_trajectory(W, f, ph, lead_s)
        coefs.append(fit_quintics(S))
        poses.append(S.mean(axis=1))
        if apertures is not None:
            kp, kt = closure_keyposes(W, f, ph, apertures[u], lead_s, closed_below)
            kposes.append(kp)
            ktaus.append(kt)
        names = [p[0] for p in ph]
        labels += names
        prevs += ["SIL"] + names[:-1]
        nexts += names[1:] + ["SIL"]
        for d in range(2, 2 + OUTER_DEPTH):
            beyond[2 * d - 4] += (["SIL"] * d + names)[:len(names)]
            beyond[2 * d - 3] += (names[d:] + ["SIL"] * d)[:len(names)]
        durs.append([p[2] - p[1] for p in ph])
        utt.append(np.full(len(ph), u))
    return Occurrences(labels, prevs, nexts, np.concatenate(coefs), np.concatenate(poses),
                       np.concatenate(durs).astype(np.float64), np.concatenate(utt),
                       np.concatenate(kposes) if kposes else None,
                       np.concatenate(ktaus) if ktaus else None, tuple(beyond))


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


@dataclass(frozen=True)
class Flat(_Keyed):
    keys: tuple[str, ...]
    count: np.ndarray       # (K,)
    mean: np.ndarray        # (K, N)
    var: np.ndarray         # (K, N)


@dataclass(frozen=True)
class KeyLevel(_Keyed):
    """Closure keyposes of one context level: keys, counts, mean pose, its variance, tau."""

    keys: tuple[str, ...]
    count: np.ndarray       # (K,)
    pose: np.ndarray        # (K, N)
    var: np.ndarray         # (K, N)
    tau: np.ndarray         # (K,)


@dataclass(frozen=True)
class Inventory:
    """The statistics of one unit inventory (phones, or the visemes of one scheme)."""

    triphone: Level
    biphone: Level
    phone: Level
    flat: Flat
    dur_keys: tuple[str, ...]
    dur_mean: np.ndarray    # (K,) seconds
    dur_std: np.ndarray     # (K,)
    dur_count: np.ndarray   # (K,)
    keyposes: Mapping[str, KeyLevel] | None = None   # PAPER_LEVELS -> KeyLevel, bilabial units
    classes: Mapping[str, Level] | None = None       # CLASS_LEVELS -> Level (phones inventory)
    additive: Additive | None = None                 # the additive level (phones inventory)

    @property
    def units(self) -> tuple[str, ...]:
        return self.phone.keys

    @property
    def levels(self) -> dict[str, Level]:
        """The context tables by level name (``LEVELS``; the class levels when built)."""
        out = {"triphone": self.triphone, "biphone": self.biphone, "phone": self.phone}
        out.update(self.classes or {})
        if self.additive is not None:          # rows by phone; ``Additive.predict`` makes the target
            out["additive"] = self.additive.intercept
        return out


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


def build_inventory(occ: Occurrences, label_map: Callable[[str], str] | None = None,
                    additive_ridge: float = ADDITIVE_RIDGE) -> Inventory:
    """Context tables, flat and duration statistics, with labels mapped by ``label_map``.

    The class levels (``CLASS_LEVELS``) are built for the phones themselves (no
    ``label_map``): a viseme label has no articulatory class of its own.
    """
    m = label_map or (lambda p: p)
    ph = [m(p) for p in occ.phone]
    pv = [m(p) for p in occ.prev]
    nx = [m(p) for p in occ.next]
    keys = {"triphone": [tri_key(a, b, c) for a, b, c in zip(pv, ph, nx)],
            "biphone": [bi_key(a, b) for a, b in zip(pv, ph)], "phone": ph}
    traj = np.einsum("gk,nkd->ngd", _GRID_PHI, occ.coef)        # (n, G, N) fitted trajectories
    levels = {lvl: _level(keys[lvl], occ.coef, traj) for lvl in PAPER_LEVELS}
    classes = additive = None
    if label_map is None:
        every = [context_keys(a, b, c) for a, b, c in zip(pv, ph, nx)]
        classes = {lvl: _level([k[lvl] for k in every], occ.coef, traj) for lvl in CLASS_LEVELS}
    names, groups = _group(ph)
    fcount = np.array([len(g) for g in groups], dtype=np.int64)
    flat = Flat(tuple(names), fcount, *_mean_var(occ.pose, groups))
    if label_map is None:
        additive = additive_from(occ, additive_ridge, dict(zip(flat.keys, flat.mean)))
    dmean, dvar = _mean_var(occ.duration[:, None], groups)
    keyposes = _key_levels(occ, keys, ph) if occ.key_pose is not None else None
    return Inventory(**levels, flat=flat, dur_keys=tuple(names), dur_mean=dmean[:, 0],
                     dur_std=np.sqrt(dvar[:, 0]), dur_count=fcount, keyposes=keyposes,
                     classes=classes, additive=additive)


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


def _append(acc: tuple[list, list, list, list], key: str, count: int, coef, var) -> None:
    for lst, x in zip(acc, (key, count, coef, var)):
        lst.append(x)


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


def _shrink_level(child: Level, parent: Level, parent_key, kappa: float) -> Level:
    """Shrink each child group toward its parent group (empirical-Bayes style).

    mu' = (n mu + kappa mu_parent) / (n + kappa);  V' = ((n-1) V + kappa V_parent) / (n-1+kappa).
    The counts stay the raw counts (they decide which level synthesis uses).
    """
    pix = parent.index()
    coef, var = child.coef.copy(), child.var.copy()
    for k, key in enumerate(child.keys):
        r = pix.get(parent_key(key))
        if r is None:
            continue
        n = float(child.count[k])
        coef[k] = (n * child.coef[k] + kappa * parent.coef[r]) / (n + kappa)
        var[k] = ((n - 1) * child.var[k] + kappa * parent.var[r]) / max(n - 1 + kappa, 1e-12)
    return Level(child.keys, child.count, coef, var)


def shrink_inventory(inv: Inventory, kappa: float) -> Inventory:
    """Context tables whose sparse groups borrow strength from the coarser level.

    ``kappa`` = 0 is the paper (each level's own statistics); kappa > 0 shrinks biphones toward
    their phone and triphones toward their (shrunk) left biphone, by kappa pseudo-occurrences;
    likewise class biphones and (class) right biphones toward their phone and class triphones toward
    their (shrunk) class biphone.
    """
    if kappa <= 0:
        return inv
    left = lambda k: k.split("+", 1)[0]                        # noqa: E731  a-b+c -> a-b
    centre = lambda k: k.split("-", 1)[1]                      # noqa: E731  a-b -> b
    bi = _shrink_level(inv.biphone, inv.phone, centre, kappa)
    tri = _shrink_level(inv.triphone, bi, left, kappa)
    classes = None
    if inv.classes:
        cbi = _shrink_level(inv.classes["class-biphone"], inv.phone, centre, kappa)
        classes = {"class-biphone": cbi,
                   "class-triphone": _shrink_level(inv.classes["class-triphone"], cbi, left, kappa),
                   "right-biphone": _shrink_level(inv.classes["right-biphone"], inv.phone, left, kappa),
                   "class-right": _shrink_level(inv.classes["class-right"], inv.phone, left, kappa)}
    return Inventory(tri, bi, inv.phone, inv.flat, inv.dur_keys, inv.dur_mean, inv.dur_std,
                     inv.dur_count, inv.keyposes, classes, inv.additive)
