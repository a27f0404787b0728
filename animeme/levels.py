"""Context levels as objects: what each fits, stores, compiles and answers (paper 4.3, extended).

A level names a phone's statistics by some of its context (the phone, its neighbours, their
articulatory classes). Each level is one object of ``LEVEL_OBJECTS`` that declares

- ``slots``: the context positions its keys spell, in key order (``prev``, ``ph``, ``next``,
  or ``cprev``/``cnext`` for a neighbour's class, ``animeme.phones.phone_class``);
- ``groups``: its HDF5 groups (``model_store.format`` writes and reads what levels declare);
- ``params`` and ``stages``: the ``Params`` fields it reads and the tuning stages it adds
  (``animeme.tuning`` runs the stages the levels and contributions declare);

and it fits its tables from the occurrences (``fit``), compiles them into integer-indexed arrays
(``compile``) and, for arrays of context ids, returns a found-mask and the rows (``find``) and
the targets (``targets``). Compiling happens once per inventory (``animeme.compiled``): every unit,
neighbour and class becomes a symbol id, every key an integer code ``sum_k id_k S^(n-1-k)``
over its slots, and a table's codes are sorted, so a request's lookups are one
``np.searchsorted`` per level for all its phones, not a string key per phone.

The rule is the paper's (``animeme.animemes.fallback``, kept as the reference the compiled
lookup is tested against): the first level of a model's sequence (``Params.contexts``) whose row
has ``count >= min_count``; the ``phone`` level needs only to exist.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from animeme.additive import ADDITIVE_RIDGE, Additive, additive_from
from animeme.codes import _SPLIT, Contexts, Symbols, Table, _flat_rows, _size, compile_keys, encode
from animeme.phones import phone_class
from animeme.tables import N_COEF, Flat, Level, _level, tri_key


@dataclass(frozen=True)
class ContextLevel:
    """A level whose rows are keyed by ``slots`` of the context (``Level`` tables)."""

    name: str
    group: str                       # HDF5 group
    slots: tuple[str, ...]
    phones_only: bool = False        # built for the phones inventory only (class names)
    params: tuple[str, ...] = ()
    stages: tuple = ()

    @property
    def groups(self) -> dict[str, str]:
        return {"table": self.group}

    def key(self, prev: str, ph: str, nxt: str) -> str:
        """The string key of ``ph`` between ``prev`` and ``nxt`` (the reference spelling)."""
        v = {"prev": prev, "ph": ph, "next": nxt, "cprev": phone_class(prev), "cnext": phone_class(nxt)}
        if len(self.slots) == 3:
            return tri_key(*(v[s] for s in self.slots))
        if len(self.slots) == 1:
            return v[self.slots[0]]
        a, b = (v[s] for s in self.slots)
        return f"{a}-{b}" if self.slots[1] == "ph" else f"{a}+{b}"

    def keys_of(self, ph, pv, nx) -> list[str]:
        """The key of every occurrence (labels: phone, previous, next)."""
        return [self.key(a, b, c) for a, b, c in zip(pv, ph, nx)]

    def fit(self, ph, pv, nx, coef: np.ndarray, traj: np.ndarray) -> Level:
        """The table from occurrence labels (phone, previous, next) and (n, 6, N) coefficients
        (``traj``: their (n, G, N) trajectories on the grid)."""
        return _level(self.keys_of(ph, pv, nx), coef, traj)

    def table(self, inv) -> Level | None:
        return inv.levels.get(self.name)

    def tokens(self, inv) -> list[str]:
        t = self.table(inv)
        return [] if t is None else [s for k in t.keys for s in _SPLIT.split(k)]

    def compile(self, inv, sym: Symbols):
        t = self.table(inv)
        return None if t is None else (compile_keys(t.keys, t.count, self.slots, sym), t)

    def find(self, compiled, ctx: Contexts, min_count: int) -> np.ndarray:
        """(L,) rows of the contexts ``ctx`` whose row has count >= min_count (the phone level:
        any count), -1 elsewhere."""
        table, _ = compiled
        rows = table.find(encode([ctx.slot(s) for s in self.slots], _size(ctx)))
        if self.name != "phone":
            hit = rows >= 0
            rows[hit & (table.count[np.maximum(rows, 0)] < min_count)] = -1
        return rows

    @property
    def answers_without_right(self) -> bool:
        """Whether the level can answer while the phones after its own are not known yet (a
        stream's newest phone, ``animeme.choice.unknown_right``): it reads no right context."""
        return not {"next", "cnext"} & set(self.slots)

    def targets(self, compiled, ctx: Contexts, sel: np.ndarray, rows: np.ndarray, model, inv_c,
                right_known: bool = True):
        """(n, 6, N) mean coefficients and (n, G, N) V of the phones ``sel`` at ``rows``
        (``right_known``: only the additive level answers without it)."""
        _, t = compiled
        return t.coef[rows], t.var[rows]


@dataclass(frozen=True)
class AdditiveLevel(ContextLevel):
    """The additive level (``animeme.additive.Additive``): found where the phone's intercept has
    ``min_count`` occurrences; its target is built for the context from the phone's intercept, the
    pose slopes on the neighbours' and the farther phones' flat poses, and the neighbours' effects
    (as themselves and as their class); V the intercept's residual V times ``additive_var``; the
    mean moved toward the paper rule's biphone/phone target by ``additive_blend``."""

    @property
    def groups(self) -> dict[str, str]:
        return {"intercept": "add", "left": "addl", "right": "addr", "slopes": "adds"}

    def fit_additive(self, occ, flat: Flat, ridge: float = ADDITIVE_RIDGE) -> Additive:
        """The tables from the occurrences (``additive.additive_from``), the flat poses under
        the slopes."""
        return additive_from(occ, ridge, dict(zip(flat.keys, flat.mean)))

    def table(self, inv) -> Additive | None:
        return inv.additive

    def tokens(self, inv) -> list[str]:
        a = inv.additive
        if a is None:
            return []
        return [s for t in (a.intercept, a.left, a.right) for k in t.keys for s in _SPLIT.split(k)]

    def compile(self, inv, sym: Symbols):
        """Dense tables over the request units' symbols (ids below ``sym.n_units``): per (prev,
        phone) the intercept plus both left effects and the left pose slopes times prev's flat
        pose, per (phone, next) both right effects and the right pose term, per farther side
        and unit the pose slopes times that unit's flat pose; so a request's targets are a few
        row gathers, whatever its contexts."""
        a = inv.additive
        if a is None:
            return None
        U, S, N = sym.n_units, sym.size, a.intercept.coef.shape[2]
        flat6 = lambda t: np.asarray(t.coef, dtype=np.float64).reshape(len(t.keys), -1)  # noqa: E731
        x, y = (g.ravel() for g in np.meshgrid(np.arange(U), np.arange(U), indexing="ij"))
        inter = compile_keys(a.intercept.keys, a.intercept.count, ("ph",), sym)
        left = compile_keys(a.left.keys, a.left.count, ("prev", "ph"), sym)
        right = compile_keys(a.right.keys, a.right.count, ("ph", "next"), sym)
        IL = np.zeros((U * U, N_COEF * N))       # row p U + h: a_h + l_{p,h} + l_{c(p),h}
        R = np.zeros((U * U, N_COEF * N))        # row h U + n: r_{h,n} + r_{h,c(n)}
        for out, table, src, q in ((IL, inter, a.intercept, y),
                                   (IL, left, a.left, encode([x, y], S)),
                                   (IL, left, a.left, encode([sym.cls[x], y], S)),
                                   (R, right, a.right, encode([x, y], S)),
                                   (R, right, a.right, encode([x, sym.cls[y]], S))):
            r = table.find(q)
            hit = np.flatnonzero(r >= 0)
            out[hit] += flat6(src)[r[hit]]
        slopes = expected = None
        count = np.zeros(U)                     # how often each unit occurs: the expectations' weights
        rows = _flat_rows(inv.flat, sym)[:U]
        count[rows >= 0] = inv.flat.count[rows[rows >= 0]]
        share = count / max(count.sum(), 1.0)
        if a.slopes is not None:                # per side, every unit's flat pose times its slopes
            k = len(a.slopes.keys) // N
            pose = np.zeros((U, N))
            rows = _flat_rows(inv.flat, sym)[:U]
            pose[rows >= 0] = inv.flat.mean[rows[rows >= 0]]
            slopes = np.stack([pose @ a.slopes.coef[j * N:(j + 1) * N].reshape(N, -1) for j in range(k)])
            IL += np.repeat(slopes[0], U, axis=0)       # the left neighbour's pose: row p U + h
            R += np.tile(slopes[1], (U, 1))             # the right neighbour's: row h U + n
            slopes = slopes[2:]                         # the phones beyond them
            # each side's term for a phone not known: its expectation over the corpus's units
            expected = np.einsum("u,juc->jc", share, slopes)
        R_expected = np.einsum("n,hnc->hc", share, R.reshape(U, U, -1))   # per phone, over its next
        return _AdditiveCompiled(inter, IL, R, slopes, a, expected, R_expected)

    def find(self, compiled, ctx: Contexts, min_count: int) -> np.ndarray:
        rows = compiled.intercept.find(ctx.ph)
        hit = rows >= 0
        rows[hit & (compiled.intercept.count[np.maximum(rows, 0)] < min_count)] = -1
        return rows

    @property
    def answers_without_right(self) -> bool:
        """It does: each term on the phones after its own at its expectation (``targets``)."""
        return True

    def targets(self, compiled, ctx: Contexts, sel, rows, model, inv_c, right_known: bool = True):
        """(n, 6, N) mean coefficients and (n, G, N) V of the phones ``sel``. ``right_known``
        False: the right neighbour and the phones beyond it are not known yet (a stream's newest
        phone, ``animeme.choice.unknown_right``): each term that reads them at its expectation
        over the corpus's units."""
        a = compiled.tables
        ph, pv, nx = ctx.ph[sel], ctx.prev[sel], ctx.next[sel]
        U = compiled.n_units
        coef = compiled.IL[pv * U + ph]                                       # (n, 6N)
        coef += compiled.R[ph * U + nx] if right_known else compiled.R_expected[ph]
        if compiled.slopes is not None:                                        # (k - 2, U, 6N)
            for j, P in enumerate(compiled.slopes):                            # prev2, next2, ...
                coef += P[ctx.outer[sel, j]] if right_known or j % 2 == 0 else compiled.expected[j]
        N = a.intercept.coef.shape[2]
        coef = coef.reshape(len(sel), N_COEF, N)
        var = np.asarray(a.intercept.var[rows], dtype=np.float64) * float(model.params.additive_var)
        w = float(model.params.additive_blend)
        if w != 1.0:                        # toward the paper rule's target below the triphone
            fb = compiled.fallback(inv_c, int(model.params.min_count))
            coef = w * coef + (1.0 - w) * fb[pv * U + ph].reshape(coef.shape)
        return coef, var


@dataclass(frozen=True)
class _AdditiveCompiled:
    intercept: Table
    IL: np.ndarray                  # (U U, 6N) per (prev, phone): intercept, left effects, left pose slopes
    R: np.ndarray                   # (U U, 6N) per (phone, next): right effects, right pose slopes
    slopes: np.ndarray | None       # (k - 2, U, 6N): the slopes of the phones beyond the
    #                                 neighbours (prev2, next2, ...) times every unit's flat pose
    tables: Additive
    # for phones not known yet: each farther side's term (k - 2, 6N) and per phone R (U, 6N),
    # expected over the corpus's units (weighted by how often each occurs)
    expected: np.ndarray | None = None
    R_expected: np.ndarray | None = None
    _fallback: dict = field(default_factory=dict, compare=False)

    @property
    def n_units(self) -> int:
        return int(round(np.sqrt(self.IL.shape[0])))

    def fallback(self, inv_c, min_count: int) -> np.ndarray:
        """(U U, 6N) the paper rule's target below the triphone per (prev, phone): the left
        biphone's mean if seen ``min_count`` times, else the phone's (built once per count)."""
        fb = self._fallback.get(min_count)
        if fb is None:
            U = self.n_units
            x, y = (g.ravel() for g in np.meshgrid(np.arange(U), np.arange(U), indexing="ij"))
            ctx = Contexts(y, x, y, np.zeros((U * U, 0), dtype=np.int64), inv_c.sym.cls)
            coef, _ = inv_c.first_hit(ctx, ("biphone", "phone"), min_count)
            fb = self._fallback[min_count] = coef.reshape(U * U, -1)
        return fb


_SHRINK = ("shrink", (0.0, 1.0, 3.0, 10.0), True)
_MIN_COUNT = ("min_count", (2, 3, 5), False)
LEVEL_OBJECTS: dict[str, ContextLevel] = {lv.name: lv for lv in (
    ContextLevel("triphone", "tri", ("prev", "ph", "next"), params=("shrink", "min_count"),
                 stages=(_SHRINK, _MIN_COUNT)),
    ContextLevel("class-triphone", "ctri", ("cprev", "ph", "cnext"), phones_only=True),
    ContextLevel("biphone", "bi", ("prev", "ph"), params=("shrink", "min_count")),
    ContextLevel("right-biphone", "rbi", ("ph", "next"), phones_only=True),
    ContextLevel("class-biphone", "cbi", ("cprev", "ph"), phones_only=True),
    ContextLevel("class-right", "crt", ("ph", "cnext"), phones_only=True),
    AdditiveLevel("additive", "add", ("ph",), phones_only=True,
                  params=("additive_ridge", "additive_blend", "additive_var", "prior_blend"),
                  stages=(("additive_ridge", (10.0, 3.0, 30.0, 100.0), "additive"),
                          ("additive_blend", (1.0, 0.75, 0.5, 0.25), False),
                          ("additive_var", (1.0, 2.0, 4.0, 8.0), False),
                          ("prior_blend", (0.0, 0.5, 1.0), "prior"))),
    ContextLevel("phone", "uni", ("ph",), params=("shrink", "min_count")),
)}
