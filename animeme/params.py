"""A model's parameters: typed, frozen objects with their defaults written once.

Every parameter that held-out tuning chooses (METHOD.md step 7 and the extensions of
docs/method.md) is a field of one of two types: ``TableParams`` shape the tables the build
fits (a model made with other ones has other tables: ``animeme.assemble`` again), and
``SynthesisParams`` only shape synthesis from the same tables (``Model.with_params`` changes
these and refuses the others). ``Params`` holds one of each, reads either's fields by name
(``params.lam``, ``params.shrink``) and is what a model stores (``Model.params``); the HDF5
file keeps it as one flat JSON object (``to_dict`` / ``from_dict``; a file written before a
field existed reads that field's default, which is the value that file's synthesis used).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

from animeme.additive import ADDITIVE_RIDGE
from animeme.animemes import CONTEXTS
from animeme.errors import InvalidInput

SOLVED_METHODS = ("cstv", "citv", "flat")     # the methods that use lambda (dominance does not)
METHODS = SOLVED_METHODS + ("dominance",)     # every synthesis method (``animeme.synthesis``)
FPS_MAX = 1000.0                              # output frame rates synthesis accepts: (0, FPS_MAX]
# Largest lambda synthesis accepts: 3 decades above the tuning grid's top (10), 6 below where
# the banded Cholesky first failed on the shipped models (1e10 at 240 fps; 1e305 overflowed).
LAM_MAX = 1e4
MISSING_CONTEXTS = ("stand-in", "skip")       # ``Params.missing_context``


def _lams(value: float = 1.0) -> Mapping[str, float]:
    return MappingProxyType({m: float(value) for m in SOLVED_METHODS})


TABLE_FIELDS = ("av_lead_s", "shrink", "additive_ridge", "prior_phones", "prior_blend")


@dataclass(frozen=True)
class TableParams:
    """Parameters that shape the tables (the build fits with them).

    av_lead_s : lips lead the sound by this much (s): the occurrences are cut this much early
        (synthesis moves the phone windows likewise).
    shrink : pseudo-occurrences pulling sparse contexts toward their parent level (paper: 0).
    additive_ridge : ridge of the ``additive`` level's per-phone regression
        (``animeme.additive.fit_additive``).
    prior_phones : the phones the corpus lacks get rows from the phonetic prior
        (``animeme.prior``) instead of a stand-in (False: models before it).
    prior_blend : the additive level's intercepts move toward the phonetic prior by this share
        (0: as fitted, models before it).
    """

    av_lead_s: float = 0.0
    shrink: float = 0.0
    additive_ridge: float = ADDITIVE_RIDGE
    prior_phones: bool = False
    prior_blend: float = 0.0


@dataclass(frozen=True)
class SynthesisParams:
    """Parameters that shape synthesis from a model's tables.

    lam : smoothness weight per solved method (Eq. 2's lambda, scaled as in ``synthesis``).
    var_floor : ``V_t >= var_floor * weight_var_d``.
    dominance_theta, dominance_c : the Cohen-Massaro baseline's constants.
    solve_rate : internal synthesis grid (Hz).
    diff_order : k of the ``Delta^k`` smoothness term.
    min_count : a context level is used when its count >= min_count (paper: 2).
    d_power : ``D_t = n_i^-d_power`` for the n_i frames of phone i (paper: 1).
    closure_weight : weight of the bilabial closure keypose target (paper: 0, none).
    closure_hold_s : the keypose target covers +- this around its time.
    contexts : the context levels cstv consults, a name of ``animeme.animemes.CONTEXTS``
        (paper: ``"paper"``, triphone -> biphone -> phone).
    additive_var : the ``additive`` level's residual V is multiplied by this (a target built
        for a context never seen is less sure than its residual says; 1: as fitted).
    additive_blend : the ``additive`` level's mean is ``w * built + (1 - w) * fallback`` with w
        this and fallback the paper rule's target below the triphone (the left biphone if seen
        ``min_count`` times, else the phone); 1: the built target alone (models before it).
    missing_var : a phone the model has no data for is animated by its stand-in
        (``animeme.visemes.substitute``); when the stand-in does not look alike
        (``visemes.looks_alike``: Y by IY, HH by AH, ER by R) cstv multiplies the stand-in's V
        by this over the phone, so its neighbours shape it (1: the stand-in as it is, models
        before it).
    missing_context : such a phone is its neighbours' context as its stand-in (``"stand-in"``,
        models before it) or as nothing (``"skip"``: they see each other across it).
    duration_gain : cstv adds this times the duration term (``animeme.duration``: how far a
        phone reaches with its length) to each phone's target (0: off, models before it).
    reduction : cstv moves a reduced vowel's target (``animeme.phones.REDUCED``: the unstressed
        AX, IX, AXR) this share of the way to the neutral face (0: as the corpus shows it,
        models before it; ``animeme.choice.REDUCTION`` for new builds).
    """

    lam: Mapping[str, float] = field(default_factory=_lams)
    var_floor: float = 0.02
    dominance_theta: float = 1.0
    dominance_c: float = 1.0
    solve_rate: float = 60.0
    diff_order: int = 2
    min_count: int = 2
    d_power: float = 1.0
    closure_weight: float = 0.0
    closure_hold_s: float = 0.02
    contexts: str = "paper"
    additive_var: float = 1.0
    additive_blend: float = 1.0
    missing_var: float = 1.0
    missing_context: str = "stand-in"
    duration_gain: float = 0.0
    reduction: float = 0.0

    def __post_init__(self) -> None:
        if self.missing_context not in MISSING_CONTEXTS:
            raise InvalidInput(f"`missing_context` must be one of {', '.join(MISSING_CONTEXTS)}; "
                               f"got {self.missing_context!r}")
        if self.contexts not in CONTEXTS:
            raise InvalidInput(f"`contexts` must be one of {', '.join(CONTEXTS)}; got {self.contexts!r}")
        lam = {**_lams(), **{m: float(v) for m, v in dict(self.lam).items()}}  # missing: default
        object.__setattr__(self, "lam", MappingProxyType(lam))


_TABLE = frozenset(f.name for f in dataclasses.fields(TableParams))
# the stored order of the fields (a file's ``params`` JSON, as written before the two types)
_ORDER = ("lam", "var_floor", "av_lead_s", "dominance_theta", "dominance_c", "solve_rate", "diff_order",
          "min_count", "shrink", "d_power", "closure_weight", "closure_hold_s", "contexts", "additive_ridge",
          "additive_var", "additive_blend", "missing_var", "missing_context", "duration_gain",
          "prior_phones", "prior_blend", "reduction")
_SYNTHESIS = frozenset(f.name for f in dataclasses.fields(SynthesisParams))


class Params:
    """A model's parameters: ``tables`` (``TableParams``) and ``synthesis``
    (``SynthesisParams``); either's fields read by name. Immutable.

    ``Params(shrink=1.0, lam={"cstv": 0.1})`` takes any fields of both by name.
    """

    __slots__ = ("tables", "synthesis")

    def __init__(self, tables: TableParams | None = None, synthesis: SynthesisParams | None = None,
                 **fields: Any) -> None:
        unknown = sorted(set(fields) - _TABLE - _SYNTHESIS)
        if unknown:
            raise InvalidInput(f"unknown model parameters {unknown}; known: {sorted(_TABLE | _SYNTHESIS)}")
        t = dataclasses.replace(tables or TableParams(), **{k: v for k, v in fields.items() if k in _TABLE})
        s = dataclasses.replace(synthesis or SynthesisParams(),
                                **{k: v for k, v in fields.items() if k in _SYNTHESIS})
        object.__setattr__(self, "tables", t)
        object.__setattr__(self, "synthesis", s)

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError(f"Params is immutable; use replace({name}=...)")

    def __getattr__(self, name: str) -> Any:
        if name in _SYNTHESIS:
            return getattr(self.synthesis, name)
        if name in _TABLE:
            return getattr(self.tables, name)
        raise AttributeError(name)

    def __eq__(self, other: object) -> bool:
        return (isinstance(other, Params) and self.tables == other.tables
                and self.synthesis == other.synthesis)

    __hash__ = None     # lam is a mapping

    def __repr__(self) -> str:
        return f"Params({self.tables!r}, {self.synthesis!r})"

    def replace(self, **changes: Any) -> "Params":
        """A copy with ``changes`` (``lam`` may be a partial mapping, merged into this one)."""
        if "lam" in changes:
            changes["lam"] = {**self.lam, **dict(changes["lam"])}
        return Params(self.tables, self.synthesis, **changes)

    def to_dict(self) -> dict[str, Any]:
        """The JSON form stored in a model file: one flat object (``lam`` and ``dominance``
        nested), the same as before the two types."""
        d = {name: getattr(self, name) for name in _ORDER}
        d["lam"] = dict(self.lam)
        d["dominance"] = {"theta": d.pop("dominance_theta"), "c": d.pop("dominance_c")}
        return d

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "Params":
        """Read ``to_dict``'s form; unknown keys are an InvalidInput naming them."""
        d = dict(d)
        dom = d.pop("dominance", None) or {}
        if "theta" in dom:
            d["dominance_theta"] = dom["theta"]
        if "c" in dom:
            d["dominance_c"] = dom["c"]
        return cls(**d)
