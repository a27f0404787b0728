"""Integer codes for contexts: symbol ids, keyed tables compiled into sorted codes.

Every unit, neighbour and class of an inventory becomes a symbol id (``Symbols``); a key over
``n`` slots becomes the code ``sum_k id_k S^(n-1-k)`` (``encode``); a table's codes are sorted
(``compile_keys``), so looking up an array of contexts is one ``np.searchsorted``
(``Table.find``). Keys are spelled as ``animeme.tables.tri_key`` spells them; no unit holds
``-`` or ``+``, so a key splits back into its slots.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import numpy as np

from animeme.phones import phone_class
from animeme.tables import Flat

_SPLIT = re.compile(r"[-+]")


@dataclass(frozen=True)
class Table:
    """A keyed table compiled: sorted integer codes and, per code, the row it names."""

    codes: np.ndarray       # (K,) int64, sorted
    rows: np.ndarray        # (K,) intp, row of each code in the table
    count: np.ndarray       # (K_rows,) the table's counts (by row)

    def find(self, q: np.ndarray) -> np.ndarray:
        """(L,) row of each code of ``q`` (-1 where the table has none)."""
        if self.codes.size == 0:
            return np.full(q.shape, -1, dtype=np.intp)
        pos = np.searchsorted(self.codes, q)
        np.minimum(pos, self.codes.size - 1, out=pos)
        return np.where(self.codes[pos] == q, self.rows[pos], -1)


@dataclass
class Symbols:
    """Symbol ids of one inventory's units, classes and key tokens; ``cls[i]`` is the id of
    symbol i's class (``phone_class``)."""

    ids: dict[str, int] = field(default_factory=dict)
    cls: np.ndarray | None = None
    n_units: int = 0        # ids below this are units (the edge, the inventory's, the flat table's)

    def add(self, token: str) -> int:
        i = self.ids.get(token)
        if i is None:
            i = self.ids[token] = len(self.ids)
        return i

    def seal(self) -> "Symbols":
        """Add every symbol's class, then fix ``cls``."""
        for t in list(self.ids):
            self.add(phone_class(t))
        self.cls = np.array([self.ids[phone_class(t)] for t in self.ids], dtype=np.int64)
        return self

    @property
    def size(self) -> int:
        return len(self.ids)


@dataclass(frozen=True)
class Contexts:
    """A request's contexts as symbol ids: (L,) each; ``outer`` (L, 2 OUTER_DEPTH) the phones
    beyond the neighbours, ``prev2, next2, prev3, next3`` (``animeme.additive.SLOPE_SIDES``)."""

    ph: np.ndarray
    prev: np.ndarray
    next: np.ndarray
    outer: np.ndarray
    cls: np.ndarray         # (S,) class id of each symbol

    def slot(self, name: str) -> np.ndarray:
        if name == "cprev":
            return self.cls[self.prev]
        if name == "cnext":
            return self.cls[self.next]
        return getattr(self, name)


def encode(cols, S: int) -> np.ndarray:
    """Integer codes ``sum_k cols[k] S^(n-1-k)`` of columns of symbol ids (S symbols)."""
    out = np.asarray(cols[0], dtype=np.int64).copy()
    for c in cols[1:]:
        out *= S
        out += c
    return out


def compile_keys(keys, count, slots: tuple[str, ...], sym: Symbols) -> Table:
    """A table's string keys (``tables.tri_key``'s spelling) as a sorted code ``Table``."""
    parts = [_SPLIT.split(k) for k in keys]
    if any(len(p) != len(slots) for p in parts):
        bad = next(k for k, p in zip(keys, parts) if len(p) != len(slots))
        raise ValueError(f"context key {bad!r} does not spell the slots {slots}")
    ids = np.array([[sym.ids[t] for t in p] for p in parts], dtype=np.int64).reshape(-1, len(slots))
    codes = encode(ids.T, sym.size)
    order = np.argsort(codes, kind="stable")
    return Table(codes[order], order.astype(np.intp), np.asarray(count))


def _size(ctx: Contexts) -> int:
    return ctx.cls.size


def _flat_rows(flat: Flat, sym: Symbols) -> np.ndarray:
    """(S,) row of each symbol in the flat table, -1 if none."""
    out = np.full(sym.size, -1, dtype=np.intp)
    out[[sym.ids[k] for k in flat.keys]] = np.arange(len(flat.keys))
    return out
