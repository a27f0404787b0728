"""Which statistics each phone of a request gets: the context choice of synthesis.

Per phone: the level of the model's context sequence that answers first (``animeme.levels``,
compiled once per inventory: one vectorised lookup per level for the whole request), its mean
coefficients and V, and for cstv the two contributions beyond the animeme targets:

- **closure keyposes** (``Params.closure_weight``): each bilabial's closure pose by the same rule,
  starting at the level its animeme came from (``keyposes``);
- **missing phones** (``Params.missing_var``, ``missing_context``): a phone the model has no data
  for is animated by its stand-in (``visemes.substitute``); when the stand-in does not look alike
  (``visemes.looks_alike``) its V is multiplied by ``missing_var`` (``missing_scale``), and with
  ``missing_context = "skip"`` it is no one's context;
- **duration** (``Params.duration_gain``): each phone's coefficients move along its duration
  slope by how much longer or shorter than usual it is (``animeme.duration``);
- **reduction** (``Params.reduction``): a reduced vowel (``animeme.phones.REDUCED``, the
  unstressed AX, IX, AXR) moves its target toward the neutral face (``reduce_vowels``).

citv reads the phone level alone, flat and dominance the flat (Ezzat) table.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from animeme.additive import OUTER_DEPTH
from animeme.animemes import CONTEXTS, PAPER_LEVELS
from animeme.codes import Contexts, encode
from animeme.compiled import KEY_SLOTS, CompiledInventory, compiled
from animeme.levels import LEVEL_OBJECTS
from animeme.model import Model
from animeme.params import MISSING_CONTEXTS
from animeme.phones import REDUCED, SIL
from animeme.visemes import SCHEMES, looks_alike

# The contributions to cstv's targets beyond the animemes: the Params fields each reads and the
# tuning stages it declares (``animeme.tuning``; the closure stage is its own search).
CONTRIBUTIONS = {
    # the stand-in rule is tuned first, so the prior is ranked against the best stand-in
    "missing": {"params": ("missing_var", "missing_context", "prior_phones"),
                "stages": (("missing_var", (1.0, 16.0, 256.0, 4096.0), False),
                           ("missing_context", MISSING_CONTEXTS, False),
                           ("prior_phones", (False, True), "prior"))},
    "closure": {"params": ("closure_weight", "closure_hold_s"), "stages": ()},
    # the duration term is not tuned: the random validation's squared error chose gain 1 on
    # GRID, the free-English protocol judged it worse (mouth-channel r, GRID held out 0.701 ->
    # 0.680, CREMA-D 0.387 -> 0.367): kept at 0, available to a caller (docs/method.md)
    "duration": {"params": ("duration_gain",), "stages": ()},
    # not tuned either: GRID s1's command-voice schwas open as far as his AH ("again", "seven":
    # jawOpen 0.190 against 0.187), so his held-out utterances cannot ask for it; other speakers
    # reduce them (CREMA-D: 0.062). New builds take REDUCTION, chosen by the free-English
    # protocol (docs/method.md, "Lexical stress")
    "reduction": {"params": ("reduction",), "stages": ()},
}
REDUCTION = 0.4


def silence_unit(inventory: str) -> str:
    """The unit that stands for silence in ``inventory`` (``SIL``, or a scheme's label)."""
    if inventory == "phones":
        return SIL
    scheme = SCHEMES.get(inventory.split(":", 1)[-1])
    return scheme[SIL] if scheme else SIL


def context_levels(model: Model, inventory: str) -> tuple[str, ...]:
    """The levels cstv consults in ``inventory``, most specific first: the model's
    ``Params.contexts``; the paper's (triphone, biphone, phone) for an inventory that lacks a
    level of it (a viseme inventory has no class or additive tables: without this, a viseme
    triphone the corpus never had would drop past its biphone to the bare unit)."""
    levels = CONTEXTS[model.params.contexts]
    tables = model.inventories[inventory].levels
    return levels if all(lv in tables for lv in levels) else PAPER_LEVELS


def near(subs: dict) -> list[int]:
    """Positions of ``subs`` ({position: (asked, used)}) whose stand-in does not look alike
    (``visemes.looks_alike``): the phones the missing-phone rule lets the neighbours shape."""
    return [i for i, (asked, used) in subs.items() if not looks_alike(asked, used)]


def missing_scale(model: Model, subs: dict, n: int) -> np.ndarray | None:
    """(n,) factor on each phone's V: ``Params.missing_var`` for a phone whose stand-in does not
    look alike (``visemes.looks_alike``), else 1; None when no phone needs one."""
    k = float(model.params.missing_var)
    where = near(subs)
    if k == 1.0 or not where:
        return None
    scale = np.ones(n)
    scale[where] = k
    return scale


@dataclass
class Choice:
    """The statistics of every phone of a request.

    levels : per phone the level name that answered (``"flat"`` for flat and dominance).
    coef, var : (L, 6, N) mean coefficients and (L, G, N) V (animeme methods), or (L, N) mean
        pose and its variance (``flat``: flat and dominance).
    keys : the closure keyposes ``(phone index (K,), pose (K, N), var (K, N), tau (K,))`` or None.
    v_scale : (L,) factor on each phone's V (missing phones), or None.
    """

    levels: list[str]
    coef: np.ndarray
    var: np.ndarray
    flat: bool = False
    keys: tuple | None = None
    v_scale: np.ndarray | None = None


def skipped(model: Model, subs: dict, method: str) -> list[int]:
    """Positions that are no one's context: the stand-ins that do not look alike, under cstv
    with ``missing_context = "skip"`` (their neighbours see each other across them)."""
    return near(subs) if method == "cstv" and model.params.missing_context == "skip" else []


def request_contexts(model: Model, names, subs: dict, method: str, inventory: str) -> tuple[CompiledInventory, Contexts]:
    """The compiled inventory and the request's contexts (the missing-phone skip applied)."""
    c = compiled(model.inventories[inventory], silence_unit(inventory))
    return c, c.contexts(names, skipped(model, subs, method))


def choose(model: Model, phones, subs: dict, method: str, inventory: str,
           open_end: bool = False) -> Choice:
    """Every phone's statistics by the context rule (``phones``: (unit, start, end), every unit in
    the inventory; ``subs``: the stand-ins, {position: (asked, used)}). ``open_end``: the phones
    after the last are not known yet (a stream's provisional frames): a context that reaches
    past the end reads them as unknown (``unknown_right``), not as the utterance's end; unless
    the newest phone is a silence: what follows a pause may be the end, as offline reads it."""
    names = [p[0] for p in phones]
    c, ctx = request_contexts(model, names, subs, method, inventory)
    if method in ("flat", "dominance"):
        r = c.flat_rows[ctx.ph]
        return Choice(["flat"] * len(names), c.flat.mean[r], c.flat.var[r], flat=True)
    levels = context_levels(model, inventory) if method == "cstv" else ("phone",)
    min_count = model.params.min_count
    which, rows = c.choose(ctx, levels, min_count)
    coef, var = c.stats(ctx, levels, which, rows, model)
    if open_end and method == "cstv" and names and names[-1] != silence_unit(inventory):
        which, coef, var = unknown_right(model, c, ctx, subs, levels, which, rows, coef, var)
    gain = float(model.params.duration_gain)
    if method == "cstv" and gain and c.duration is not None:          # how far each phone reaches
        d = np.array([p[2] - p[1] for p in phones])
        coef = coef + c.duration.term(ctx.ph, d, gain).reshape(coef.shape)
    if method == "cstv" and model.params.reduction:
        coef = reduce_vowels(model, names, subs, coef)
    out = Choice([levels[i] for i in which.tolist()], coef, var)
    if method == "cstv":
        if model.params.closure_weight > 0:
            out.keys = keyposes(c, ctx, levels, which, min_count)
        out.v_scale = missing_scale(model, subs, len(names))
    return out


def unknown_right(model: Model, c: CompiledInventory, ctx, subs: dict, levels, which, rows, coef, var):
    """The statistics of phones whose right context reaches past the last phone known (a
    stream's newest; ``choose``'s ``open_end``), read as not known rather than as silence: the
    phone right before the end takes the first of the model's levels that reads no right
    context, the additive level in its right-blind form (each term on the phones after it at
    its expectation over the corpus's units, ``AdditiveLevel.targets``); a phone at the
    additive level whose farther right phones (next2, next3) lie past the end takes those terms'
    expectations. Returns ``which`` (the blind level's index into ``levels``), coef and var."""
    L = ctx.ph.size
    skip = set(skipped(model, subs, "cstv"))
    ahead, n = {}, 0                       # kept phones after each of the last positions
    for i in range(L - 1, -1, -1):
        ahead[i] = n
        n += i not in skip
        if n > OUTER_DEPTH + 1:
            break
    coef, var, which = np.array(coef), np.array(var), which.copy()
    add = c.levels.get("additive")
    if "additive" in levels and add is not None and add.slopes is not None:
        w, at = float(model.params.additive_blend), levels.index("additive")
        for i, k in ahead.items():
            if k == 0 or which[i] != at:
                continue
            for j in range(1, add.slopes.shape[0], 2):             # next2, next3: sides 1, 3
                if k < (j + 1) // 2 + 1:                           # next_{d} past the end
                    dev = add.expected[j] - add.slopes[j][ctx.outer[i, j]]
                    coef[i] += w * dev.reshape(coef.shape[1:])
    last = np.array(sorted(i for i, k in ahead.items() if k == 0), dtype=np.intp)
    blind = [lv for lv in levels if LEVEL_OBJECTS[lv].answers_without_right]
    sub = Contexts(ctx.ph[last], ctx.prev[last], ctx.next[last], ctx.outer[last], ctx.cls)
    bw, brows = c.choose(sub, blind, int(model.params.min_count))
    for i, name in enumerate(blind):
        sel = np.flatnonzero(bw == i)
        if sel.size == 0:
            continue
        coef[last[sel]], var[last[sel]] = LEVEL_OBJECTS[name].targets(
            c.levels[name], sub, sel, brows[sel], model, c, right_known=False)
        which[last[sel]] = levels.index(name)
    return which, coef, var


def reduce_vowels(model: Model, names, subs: dict, coef: np.ndarray) -> np.ndarray:
    """``coef`` (L, 6, N) with every reduced vowel asked for (``names``, or the phone a stand-in
    replaced: ``subs``) moved ``Params.reduction`` of the way to the neutral face: its mean
    trajectory ``n + (1 - k) (mu - n)``, n the neutral face in basis weights (a quintic's
    constant term carries n)."""
    asked = [subs[i][0] if i in subs else p for i, p in enumerate(names)]
    rows = [i for i, p in enumerate(asked) if p in REDUCED]
    if not rows:
        return coef
    k = float(model.params.reduction)
    coef = np.array(coef, dtype=np.float64)
    coef[rows] *= 1.0 - k
    coef[rows, 0] += k * model.neutral_weights
    return coef


def keyposes(c: CompiledInventory, ctx: Contexts, levels, which: np.ndarray, min_count: int):
    """The closure keypose of every bilabial phone, by the same rule: the first keypose level
    found among ``levels`` from the one its animeme came from (``which``) on (keyposes exist at
    the paper's levels only; every keypose level groups the same bilabial occurrences, so a unit
    without a phone-level keypose has none). Returns (phone index, pose, var, tau) or None."""
    if not c.keyposes:
        return None
    L = ctx.ph.size
    rows = np.full(L, -1, dtype=np.intp)
    table_of = np.full(L, -1, dtype=np.intp)
    names = [lv for lv in levels if lv in c.keyposes]
    open_ = np.ones(L, dtype=bool)
    if "phone" in c.keyposes:
        open_ &= c.keyposes["phone"][0].find(ctx.ph) >= 0
    for lv in names:
        table, kl = c.keyposes[lv]
        start_ok = which <= levels.index(lv)
        r = table.find(encode([ctx.slot(s) for s in KEY_SLOTS[lv]], c.sym.size))
        ok = r >= 0
        if lv != "phone":
            ok &= kl.count[np.maximum(r, 0)] >= min_count
        hit = open_ & start_ok & ok
        rows[hit], table_of[hit] = r[hit], names.index(lv)
        open_ &= ~hit
    ph = np.flatnonzero(table_of >= 0)
    if ph.size == 0:
        return None
    N = c.flat.mean.shape[1]
    pose, var, tau = np.empty((ph.size, N)), np.empty((ph.size, N)), np.empty(ph.size)
    for j, lv in enumerate(names):
        sel = table_of[ph] == j
        kl = c.keyposes[lv][1]
        r = rows[ph[sel]]
        pose[sel], var[sel], tau[sel] = kl.pose[r], kl.var[r], kl.tau[r]
    return ph, pose, var, tau

