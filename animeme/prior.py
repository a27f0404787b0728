"""A phonetic prior: what a phone looks like from its articulatory features (issue 22).

GRID's 51 words give some phones one or two contexts (JH only before EY, AE mostly in "at")
and none at all to others (ER, NG, SH, UH, OY, ZH); shrinking such a phone toward the corpus
mean, or standing in a neighbour of it, loses what phonetics already knows. Each phone here has
a few features (jaw openness, lip rounding, lip spreading, reduced, and whether the lips close:
``features``); a weighted ridge regression over the phones the corpus has (weight: the
square root of their count) maps features to a phone's statistics (the phone level's mean
coefficients and V, its flat pose and variance, the additive level's intercept), so every phone
of the set gets a prior in the model's own basis: the corpus says how openness or rounding look
on this face, the features say how open or round each phone is.

Two uses, each chosen on held-out training utterances (``animeme.tuning``):
- ``Params.prior_phones``: the phones the corpus lacks get the prior's rows (phone level, flat
  table, the additive level's intercept) instead of a stand-in (``visemes.substitute``),
  validated on the phone folds (utterances holding a phone the fit part never had);
- ``Params.prior_blend``: the additive level's intercepts move toward the prior by this share
  (a target built for a context the corpus never had leans on phonetics), validated on the
  word folds with the other generalising stages.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from animeme.phones import PHONE_CLASS, PHONES, REDUCED, SIL, SP
from animeme.tables import _GRID_PHI, Flat, Level

# jaw openness (0 closed .. 3 open), lip rounding and spreading (0 .. 1), from the phonetics
# textbooks' vowel chart and consonant places; ``_CLASSES`` adds whether the lips close
OPENNESS = {"IY": 0.0, "IH": 1.0, "EY": 1.5, "EH": 2.0, "AE": 3.0, "AA": 3.0, "AH": 2.0, "AO": 2.5,
            "OW": 1.5, "UH": 1.0, "UW": 0.0, "ER": 1.0, "AY": 2.5, "AW": 3.0, "OY": 2.0,
            "P": 0.0, "B": 0.0, "M": 0.0, "F": 0.3, "V": 0.3, "TH": 0.6, "DH": 0.6, "T": 0.5,
            "D": 0.5, "N": 0.5, "S": 0.3, "Z": 0.3, "L": 0.8, "SH": 0.4, "ZH": 0.4, "CH": 0.4,
            "JH": 0.4, "K": 1.0, "G": 1.0, "NG": 1.0, "HH": 1.5, "W": 0.5, "Y": 0.6, "R": 0.8,
            "AX": 1.0, "IX": 0.7, "AXR": 0.8}
ROUNDING = {"UW": 1.0, "UH": 0.7, "OW": 1.0, "AO": 0.7, "OY": 0.7, "W": 1.0, "SH": 0.5, "ZH": 0.5,
            "CH": 0.5, "JH": 0.5, "R": 0.5, "ER": 0.5, "AW": 0.4, "AXR": 0.4}
SPREADING = {"IY": 1.0, "IH": 0.7, "EY": 0.7, "EH": 0.5, "AE": 0.5, "Y": 0.7, "S": 0.4, "Z": 0.4,
             "IX": 0.4}
# Of the places of articulation only the lips' closure: the other classes (alveolar, back, the
# vowel classes) let the regression copy what one corpus's speaker does with a class (GRID s1's
# jaw stays as open on T, S, K as on his vowels: 0.24, 0.21, 0.27 against EY 0.30, IY 0.19),
# and a phone the corpus lacks, or a context it never had, then speaks as he does, not as
# English does. Without them (the free-English protocol, CREMA-D jawOpen r at prior_blend 1:
# all classes 0.656, the vowel classes 0.696, none 0.730, bilabial only 0.727; GRID s1 held
# out 0.870 in every case) the features say how open, round or spread a phone is, and the
# corpus says how that looks on its face.
_CLASSES = ["bilabial"]
PRIOR_RIDGE = 0.1        # on every feature but the intercept, in units of the weighted counts
SPEECH = tuple(p for p in PHONES if p not in (SIL, SP))


def features(phone: str) -> np.ndarray:
    """(F,) the phone's feature row: 1, openness, rounding, spreading, reduced (a reduced vowel:
    what a corpus's schwa shows of stress reaches the reduced vowels it lacks), and a one-hot of
    the classes in ``_CLASSES`` (the lips' closure)."""
    return np.array([1.0, OPENNESS.get(phone, 0.0), ROUNDING.get(phone, 0.0), SPREADING.get(phone, 0.0),
                     float(phone in REDUCED)] + [float(PHONE_CLASS.get(phone) == c) for c in _CLASSES])


def regress(keys, values: np.ndarray, count: np.ndarray, ridge: float = PRIOR_RIDGE):
    """``predict(phones) -> (len(phones), ...)``: the ridge regression of ``values`` (one row per
    key of ``keys``; only speech phones are used) on the keys' features, weighted by sqrt(count)."""
    use = [i for i, k in enumerate(keys) if k in SPEECH]
    F = np.array([features(keys[i]) for i in use])
    Y = np.asarray(values, dtype=np.float64)[use].reshape(len(use), -1)
    w = np.asarray(count, dtype=np.float64)[use]                  # sqrt(count)^2
    R = ridge * np.eye(F.shape[1]) * max(float(w.mean()), 1.0)
    R[0, 0] = 0.0
    B = np.linalg.solve(F.T @ (w[:, None] * F) + R, F.T @ (w[:, None] * Y))
    shape = np.shape(values)[1:]
    return lambda phones: (np.array([features(p) for p in phones]) @ B).reshape((len(phones),) + shape)


def with_prior_phones(inv, phones=SPEECH):
    """``inv`` (a phones inventory) with prior rows for the ``phones`` it has no data for: its
    phone level and flat table, count 0 (the phone level needs no count; no other level has
    them). The mean is the prior's; V is the prior's V plus how far the prior misses the
    phones the corpus has (the mean squared left-out error of their trajectories on the grid),
    so a phone the features place badly leaves more to its neighbours."""
    new = [p for p in phones if p not in inv.phone.index()]
    if not new:
        return inv
    ph, fl = inv.phone, inv.flat
    coef = regress(ph.keys, ph.coef, ph.count)(new)
    var = regress(ph.keys, ph.var, ph.count)(new) + _miss(ph.keys, ph.coef, ph.count, _GRID_PHI)
    var = np.maximum(var, ph.var.min(axis=0))
    mean = regress(fl.keys, fl.mean, fl.count)(new)
    fvar = regress(fl.keys, fl.var, fl.count)(new) + _miss(fl.keys, fl.mean, fl.count)
    fvar = np.maximum(fvar, fl.var.min(axis=0))
    zeros = np.zeros(len(new), dtype=np.int64)
    out = dataclasses.replace(inv, phone=_merged(ph, new, zeros, coef, var, Level),
                              flat=_merged(fl, new, zeros, mean, fvar, Flat))
    a = inv.additive
    if a is None:
        return out
    # the additive level's intercept too, so the prior phone takes its neighbours' poses through
    # the pose slopes as any phone does (counted as a typical phone, found at any min_count)
    it = a.intercept
    icoef = regress(it.keys, it.coef, it.count)(new)
    ivar = np.maximum(regress(it.keys, it.var, it.count)(new) + _miss(it.keys, it.coef, it.count, _GRID_PHI),
                      it.var.min(axis=0))
    typical = np.full(len(new), int(np.median(it.count)), dtype=np.int64)
    return dataclasses.replace(out, additive=dataclasses.replace(a, intercept=_merged(it, new, typical, icoef, ivar, Level)))


def _miss(keys, values: np.ndarray, count: np.ndarray, phi: np.ndarray | None = None) -> np.ndarray:
    """The prior's mean squared error over the speech phones of ``keys``, each predicted
    without itself (weighted by count); for quintic coefficients (``phi``: the grid's design
    matrix) the error of the trajectories on the grid, (G, N), else of the rows, (N,)."""
    use = [i for i, k in enumerate(keys) if k in SPEECH]
    errs, w = [], []
    for i in use:
        rest = [j for j in use if j != i]
        pred = regress([keys[j] for j in rest], np.asarray(values)[rest], np.asarray(count)[rest])([keys[i]])[0]
        d = np.asarray(values[i], dtype=np.float64) - pred
        errs.append((phi @ d) ** 2 if phi is not None else d ** 2)
        w.append(float(count[i]))
    return np.average(np.array(errs), axis=0, weights=np.array(w))


def _merged(table, new, count, a, b, cls):
    """``table`` (a Level or a Flat) with rows ``new`` added, keys kept sorted."""
    keys = table.keys + tuple(new)
    order = np.argsort(np.array(keys, dtype=str), kind="stable")
    first, second = ("coef", "var") if cls is Level else ("mean", "var")
    cat = lambda x, y: np.concatenate([x, y])[order]              # noqa: E731
    return cls(tuple(keys[i] for i in order), cat(table.count, count),
               cat(getattr(table, first), a), cat(getattr(table, second), b))


def blend_intercepts(inv, share: float):
    """``inv`` with its additive intercepts moved toward the prior by ``share`` (0: as fitted)."""
    a = inv.additive
    if a is None or share <= 0:
        return inv
    it = a.intercept
    prior = regress(it.keys, it.coef, it.count)(list(it.keys))
    speech = np.array([k in SPEECH for k in it.keys])
    coef = np.array(it.coef, dtype=np.float64)
    coef[speech] = (1.0 - share) * coef[speech] + share * prior[speech]
    return dataclasses.replace(inv, additive=dataclasses.replace(a, intercept=dataclasses.replace(it, coef=coef)))
