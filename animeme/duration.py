"""How far a phone reaches with its duration: the duration term of cstv's targets (issue 22).

Animemes are time-normalised (4.2), so a phone's trajectory is the same whether it lasts 40 ms
or 200 ms; real speech is not: a short vowel undershoots (the jaw has no time to open), a long
stressed one opens wide, a long nasal or fricative closes further. GRID s1 shows it within a
phone (jawOpen's peak against log duration: EH r = +0.44, EY +0.37, OW +0.54, W +0.65, N -0.08,
Z -0.25 over the training part), and free English, slower and less regular than GRID's
commands, needs it more. The term is learned per phone from the occurrences of the corpus:

    c_i - cbar_tri(i)  ~  (log d_i - mean_tri(i) log d) S_ph        (quintic coefficients, 6 x N)

the slope ``S_ph`` of each occurrence's coefficients on its log duration, both centred within
its triphone, so the context's own effect never enters (a triphone seen once says nothing of
duration), by ridge regression (``ridge`` pseudo-occurrences at one log unit: a rarely varied
phone gets a small slope). At synthesis cstv adds ``gain * clip(log d - m_ph, +-CLIP sd_ph)
S_ph`` to the phone's chosen coefficients, ``m_ph`` and ``sd_ph`` the phone's mean and spread
of log duration in the corpus (a duration beyond the corpus's range is not extrapolated
further than ``CLIP`` spreads). ``Params.duration_gain`` (0: off, models before it) is chosen
on held-out training utterances.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from animeme.tables import N_COEF, Occurrences, _Keyed, _group, tri_key

DURATION_RIDGE = 2.0     # pseudo-occurrences at one log unit of duration, per phone
CLIP = 2.0               # log durations beyond the corpus's mean +- CLIP spreads are clipped
MIN_S = 0.01             # seconds: shorter phones count as this long (log of 0)


@dataclass(frozen=True)
class DurationTable(_Keyed):
    """Per phone: its occurrences' count, mean and spread of log duration (log s) and the slope
    of its quintic coefficients on log duration (within triphones)."""

    keys: tuple[str, ...]
    count: np.ndarray        # (P,)
    mean: np.ndarray         # (P,) mean log duration
    sd: np.ndarray           # (P,) its standard deviation
    slope: np.ndarray        # (P, 6, N)


def log_duration(d) -> np.ndarray:
    return np.log(np.maximum(np.asarray(d, dtype=np.float64), MIN_S))


def fit_duration(occ: Occurrences, ridge: float = DURATION_RIDGE) -> DurationTable:
    """The duration slopes of every phone of ``occ`` (its labels, coefficients, durations)."""
    ld = log_duration(occ.duration)
    coef = occ.coef.reshape(len(ld), -1)
    tri = [tri_key(a, b, c) for a, b, c in zip(occ.prev, occ.phone, occ.next)]
    names, groups = _group(list(occ.phone))
    count, mean, sd, slope = [], [], [], []
    for g in groups:
        x, y = np.zeros(len(g)), np.zeros((len(g), coef.shape[1]))
        _, within = _group([tri[i] for i in g])
        for w in within:                   # centre within each triphone of the phone
            rows = g[w]
            x[w] = ld[rows] - ld[rows].mean()
            y[w] = coef[rows] - coef[rows].mean(axis=0)
        count.append(len(g))
        mean.append(ld[g].mean())
        sd.append(ld[g].std())
        slope.append(x @ y / (x @ x + ridge))
    N = occ.coef.shape[2]
    return DurationTable(tuple(names), np.array(count, dtype=np.int64), np.array(mean), np.array(sd),
                         np.array(slope).reshape(len(names), N_COEF, N))


@dataclass(frozen=True)
class CompiledDuration:
    """A duration table by symbol id (``animeme.codes.Symbols``: ids below ``n_units``)."""

    mean: np.ndarray         # (U,) mean log duration (0 where the phone has none)
    lo: np.ndarray           # (U,) clip range of log d - mean
    hi: np.ndarray
    slope: np.ndarray        # (U, 6N) zero where the phone has none

    @classmethod
    def of(cls, table: DurationTable, ids: dict[str, int], n_units: int) -> "CompiledDuration":
        U, k = n_units, table.slope[0].size if len(table.keys) else 0
        mean, spread, slope = np.zeros(U), np.zeros(U), np.zeros((U, k))
        for r, key in enumerate(table.keys):
            i = ids.get(key)
            if i is not None and i < U:
                mean[i], spread[i], slope[i] = table.mean[r], CLIP * table.sd[r], table.slope[r].ravel()
        return cls(mean, -spread, spread, slope)

    def term(self, ph: np.ndarray, durations: np.ndarray, gain: float) -> np.ndarray:
        """(L, 6N) ``gain * clip(log d - m) S`` of the phones ``ph`` (symbol ids) lasting ``durations``."""
        x = np.clip(log_duration(durations) - self.mean[ph], self.lo[ph], self.hi[ph])
        return (gain * x)[:, None] * self.slope[ph]
