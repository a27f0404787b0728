"""An inventory's context levels compiled for requests (``animeme.levels``' objects, once per
inventory and edge unit): symbol ids, each level's code table, the flat rows by symbol and the
keypose tables; ``CompiledInventory.choose`` is the vectorised first hit of a level sequence,
``stats`` the chosen levels' targets.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from animeme.additive import OUTER_DEPTH
from animeme.codes import _SPLIT, Contexts, Symbols, Table, _flat_rows, compile_keys
from animeme.duration import CompiledDuration
from animeme.levels import LEVEL_OBJECTS
from animeme.tables import Flat


@dataclass
class CompiledInventory:
    """One inventory's levels compiled for one edge (silence) unit: symbol ids, each level's
    code table, the flat rows by symbol, the keypose tables."""

    sym: Symbols
    edge: int
    levels: dict[str, object]
    flat: Flat
    flat_rows: np.ndarray               # (S,) row of each symbol in the flat table, -1 if none
    keyposes: dict[str, tuple[Table, object]]
    duration: CompiledDuration | None = None   # the duration slopes by symbol (``animeme.duration``)

    def ids(self, names) -> np.ndarray:
        ids = self.sym.ids
        return np.fromiter((ids[n] for n in names), dtype=np.int64, count=len(names))

    def contexts(self, names, skip=()) -> Contexts:
        """``(prev, unit, next)`` and the phones beyond (``OUTER_DEPTH`` each way) of every unit of
        ``names`` (inventory units), the edge unit padding both ends; the positions in ``skip``
        are no one's context (their neighbours see each other across them)."""
        ph = self.ids(names)
        L, D = len(names), OUTER_DEPTH
        keep = np.setdiff1d(np.arange(L), np.asarray(list(skip), dtype=np.int64)) if skip else np.arange(L)
        pad = np.concatenate([np.full(D + 1, self.edge), ph[keep], np.full(D + 1, self.edge)])
        at = np.arange(L)
        k = np.searchsorted(keep, at, side="left") + D          # pad index of the previous kept
        j = np.searchsorted(keep, at, side="right") + D + 1     # pad index of the next kept
        outer = np.empty((L, 2 * D), dtype=np.int64)
        for d in range(2, D + 2):
            outer[:, 2 * d - 4] = pad[k - d + 1]
            outer[:, 2 * d - 3] = pad[j + d - 1]
        return Contexts(ph, pad[k], pad[j], outer, self.sym.cls)

    def spell(self, ctx: Contexts) -> tuple[list[tuple[str, str, str]], list[tuple[str, ...]]]:
        """The contexts by name: per phone ``(prev, unit, next)`` and the phones beyond
        ``(prev2, next2, prev3, next3)`` (for tests and reports; synthesis reads the ids)."""
        name = list(self.sym.ids)
        tri = [(name[a], name[b], name[c]) for a, b, c in zip(ctx.prev.tolist(), ctx.ph.tolist(), ctx.next.tolist())]
        return tri, [tuple(name[i] for i in row) for row in ctx.outer.tolist()]

    def first_hit(self, ctx: Contexts, levels, min_count: int, model=None):
        """Coefficients and V of the first of ``levels`` found for each context (the additive
        level's targets need ``model``)."""
        which, rows = self.choose(ctx, levels, min_count)
        return self.stats(ctx, levels, which, rows, model)

    def choose(self, ctx: Contexts, levels, min_count: int) -> tuple[np.ndarray, np.ndarray]:
        """(L,) index into ``levels`` of each context's first level found, and its row there
        (-1 where none is: a request's units are all in the phone level, which closes every
        sequence, ``synthesis._check_units``)."""
        L = ctx.ph.size
        which = np.full(L, -1, dtype=np.intp)
        rows = np.full(L, -1, dtype=np.intp)
        open_ = np.ones(L, dtype=bool)
        for i, name in enumerate(levels):
            r = LEVEL_OBJECTS[name].find(self.levels[name], ctx, min_count)
            hit = open_ & (r >= 0)
            which[hit], rows[hit] = i, r[hit]
            open_ &= ~hit
            if not open_.any():
                break
        return which, rows

    def stats(self, ctx: Contexts, levels, which, rows, model):
        """(L, 6, N) coefficients and (L, G, N) V of each context at its chosen level."""
        out = None
        for i, name in enumerate(levels):
            sel = np.flatnonzero(which == i)
            if sel.size == 0:
                continue
            coef, var = LEVEL_OBJECTS[name].targets(self.levels[name], ctx, sel, rows[sel], model, self)
            if out is None:
                if sel.size == which.size:
                    return np.asarray(coef, dtype=np.float64), np.asarray(var, dtype=np.float64)
                new = np.empty if (which >= 0).all() else np.zeros      # none found: zeros
                out = (new((which.size,) + coef.shape[1:]), new((which.size,) + var.shape[1:]))
            out[0][sel], out[1][sel] = coef, var
        return out


KEY_SLOTS = {"triphone": ("prev", "ph", "next"), "biphone": ("prev", "ph"), "phone": ("ph",)}


def compiled(inv, edge: str) -> CompiledInventory:
    """``inv`` compiled for the edge unit ``edge`` (built once per inventory and edge; the
    inventory is immutable)."""
    cache = inv.__dict__.setdefault("_compiled", {})
    c = cache.get(edge)
    if c is None:
        c = cache[edge] = _compile(inv, edge)
    return c


def _compile(inv, edge: str) -> CompiledInventory:
    sym = Symbols()
    for t in (edge, *inv.units, *inv.flat.keys):
        sym.add(t)
    sym.n_units = sym.size
    for lv in LEVEL_OBJECTS.values():
        for t in lv.tokens(inv):
            sym.add(t)
    for kl in (inv.keyposes or {}).values():
        for k in kl.keys:
            for t in _SPLIT.split(k):
                sym.add(t)
    sym.seal()
    levels = {name: lv.compile(inv, sym) for name, lv in LEVEL_OBJECTS.items()}
    levels = {k: v for k, v in levels.items() if v is not None}
    flat_rows = _flat_rows(inv.flat, sym)
    keyposes = {lv: (compile_keys(kl.keys, kl.count, KEY_SLOTS[lv], sym), kl)
                for lv, kl in (inv.keyposes or {}).items()}
    duration = (CompiledDuration.of(inv.duration, sym.ids, sym.n_units)
                if getattr(inv, "duration", None) is not None else None)
    return CompiledInventory(sym, sym.ids[edge], levels, inv.flat, flat_rows, keyposes, duration)
