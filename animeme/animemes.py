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

import dataclasses
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from animeme.additive import ADDITIVE_RIDGE, OUTER_DEPTH, Additive
from animeme.duration import DurationTable, fit_duration
from animeme.keyposes import KeyLevel, _key_levels, closure_keyposes
from animeme.levels import LEVEL_OBJECTS
from animeme.phones import phone_class
from animeme.tables import (N_SAMPLES, Occurrences, _GRID_PHI, Flat, Level, _Keyed, _group, _level, _mean_var,
                            bi_key, powers, right_key, tri_key)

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


_TAU = np.linspace(0.0, 1.0, N_SAMPLES)
_PINV = np.linalg.pinv(powers(_TAU))          # (6, M): least-squares quintic fit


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
    duration: DurationTable | None = None            # duration slopes (phones inventory, issue 22)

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



# The levels beyond the paper's a build fits for the phones inventory unless asked for more: the
# additive level, the one held-out validation chose on GRID (both shipped models; the class
# levels of issue 11 were never chosen, so they are fitted only for a ``Params.contexts`` that
# names them, and a file that has them still loads and synthesises with them).
FITTED = ("additive",)


def build_inventory(occ: Occurrences, label_map: Callable[[str], str] | None = None,
                    additive_ridge: float = ADDITIVE_RIDGE, levels: Sequence[str] = FITTED) -> Inventory:
    """Context tables, flat and duration statistics, with labels mapped by ``label_map``.

    Every inventory gets the paper's levels; the phones inventory (no ``label_map``: a viseme
    label has no articulatory class of its own) also the ``levels`` named (class levels,
    ``additive``), each fitted by its level object (``animeme.levels.LEVEL_OBJECTS``).
    """
    m = label_map or (lambda p: p)
    ph = [m(p) for p in occ.phone]
    pv = [m(p) for p in occ.prev]
    nx = [m(p) for p in occ.next]
    traj = np.einsum("gk,nkd->ngd", _GRID_PHI, occ.coef)        # (n, G, N) fitted trajectories
    keys = {lvl: LEVEL_OBJECTS[lvl].keys_of(ph, pv, nx) for lvl in PAPER_LEVELS}
    tables = {lvl: _level(keys[lvl], occ.coef, traj) for lvl in PAPER_LEVELS}
    extra = [lv for lv in LEVELS if lv in levels] if label_map is None else []
    classes = {lv: LEVEL_OBJECTS[lv].fit(ph, pv, nx, occ.coef, traj) for lv in extra if lv in CLASS_LEVELS} or None
    names, groups = _group(ph)
    fcount = np.array([len(g) for g in groups], dtype=np.int64)
    flat = Flat(tuple(names), fcount, *_mean_var(occ.pose, groups))
    additive = LEVEL_OBJECTS["additive"].fit_additive(occ, flat, additive_ridge) if "additive" in extra else None
    dmean, dvar = _mean_var(occ.duration[:, None], groups)
    keyposes = _key_levels(occ, keys, ph) if occ.key_pose is not None else None
    return Inventory(**tables, flat=flat, dur_keys=tuple(names), dur_mean=dmean[:, 0],
                     dur_std=np.sqrt(dvar[:, 0]), dur_count=fcount, keyposes=keyposes,
                     classes=classes, additive=additive,
                     duration=fit_duration(occ) if label_map is None else None)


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
    return dataclasses.replace(inv, triphone=tri, biphone=bi, classes=classes)

