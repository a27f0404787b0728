"""The compiled context levels (``animeme.levels``) against the reference rule.

The reference is the string-keyed rule the paper states (``animemes.fallback`` over
``animemes.context_keys``, one context at a time) and the additive level's reference prediction
(``additive.Additive.predict``); the compiled lookup answers arrays of context ids at once. They
must agree on random contexts for every level, every inventory, every context sequence and
minimum count, and for the closure keyposes; requests with phones the model lacks go through
both paths too.
"""

from __future__ import annotations

import numpy as np
import pytest

from animeme.animemes import CONTEXTS, PAPER_LEVELS, context_keys, fallback
from animeme.choice import choose, keyposes, request_contexts, silence_unit
from animeme.compiled import compiled
from animeme.levels import LEVEL_OBJECTS
from animeme.synthesis import _check_units, _tile


def _random_contexts(inv, edge: str, n: int, seed: int):
    rng = np.random.default_rng(seed)
    units = list(inv.units) + [edge]
    seen = [tuple(_split(k)) for k in inv.triphone.keys]       # half seen triphones, half random
    out = []
    for i in range(n):
        if i % 2 and seen:
            out.append(seen[rng.integers(len(seen))])
        else:
            out.append((units[rng.integers(len(units))], inv.units[rng.integers(len(inv.units))],
                        units[rng.integers(len(units))]))
    return out


def _split(key: str):
    a, rest = key.split("-", 1)
    b, c = rest.split("+", 1)
    return a, b, c


def _contexts_of(c, triples):
    from animeme.codes import Contexts
    ids = c.sym.ids
    prev, ph, nxt = (np.array([ids[t[k]] for t in triples], dtype=np.int64) for k in range(3))
    outer = np.full((len(triples), 4), c.edge, dtype=np.int64)
    return Contexts(ph, prev, nxt, outer, c.sym.cls)


@pytest.fixture(scope="module")
def models(synthetic_model, classes_model):
    return {"synthetic": synthetic_model, "with classes": classes_model}


@pytest.mark.parametrize("which", ["synthetic", "with classes"])
def test_compiled_choice_equals_the_reference_rule(models, which) -> None:
    model = models[which]
    for name, inv in model.inventories.items():
        edge = silence_unit(name)
        c = compiled(inv, edge)
        triples = _random_contexts(inv, edge, 400, seed=len(name))
        ctx = _contexts_of(c, triples)
        tables = inv.levels
        sequences = [seq for seq in CONTEXTS.values() if all(lv in tables for lv in seq)]
        assert PAPER_LEVELS in sequences
        for seq in sequences:
            for min_count in (1, 2, 3, 5):
                which_, rows = c.choose(ctx, seq, min_count)
                got = [(seq[w], r) for w, r in zip(which_.tolist(), rows.tolist())]
                want = [fallback(tables, context_keys(*t), min_count, seq) for t in triples]
                assert got == want, (name, seq, min_count)


@pytest.mark.parametrize("which", ["synthetic", "with classes"])
def test_compiled_additive_targets_equal_the_reference_prediction(models, which) -> None:
    model = models[which]
    inv = model.inventories["phones"]
    if inv.additive is None:
        pytest.skip("no additive level")
    m = model.with_params(model.params.replace(additive_blend=1.0, additive_var=1.0))
    c = compiled(inv, "SIL")
    rng = np.random.default_rng(3)
    units = list(inv.units)
    triples = [(units[rng.integers(len(units))], ph, units[rng.integers(len(units))])
               for ph in rng.choice(inv.additive.intercept.keys, 300)]
    far = [tuple(units[rng.integers(len(units))] for _ in range(4)) for _ in triples]
    ctx = _contexts_of(c, triples)
    ids = c.sym.ids
    ctx.outer[:] = [[ids[u] for u in f] for f in far]
    level = LEVEL_OBJECTS["additive"]
    sel = np.arange(len(triples))
    rows = level.find(c.levels["additive"], ctx, 1)
    coef, var = level.targets(c.levels["additive"], ctx, sel, rows, m, c)
    ref = inv.additive.predict(triples, inv.flat, far)
    np.testing.assert_allclose(coef, ref.coef, rtol=1e-12, atol=1e-12 * np.abs(ref.coef).max())
    np.testing.assert_array_equal(var, ref.var)


def test_compiled_keyposes_follow_the_reference_rule(synthetic_model) -> None:
    inv = synthetic_model.inventories["phones"]
    kp = inv.keyposes
    assert kp
    c = compiled(inv, "SIL")
    bilabial = [u for u in kp["phone"].keys]
    rng = np.random.default_rng(5)
    units = list(inv.units)
    triples = [(units[rng.integers(len(units))], bilabial[rng.integers(len(bilabial))],
                units[rng.integers(len(units))]) for _ in range(200)]
    ctx = _contexts_of(c, triples)
    levels = CONTEXTS["paper"]
    for min_count in (1, 2, 4):
        which, _ = c.choose(ctx, levels, min_count)
        ph, pose, var, tau = keyposes(c, ctx, levels, which, min_count)
        got = {int(n): (p, t) for n, p, t in zip(ph, pose, tau)}
        for n, t in enumerate(triples):
            ref = fallback(kp, context_keys(*t), min_count, levels[which[n]:])
            if ref is None:
                assert n not in got
                continue
            table = kp[ref[0]]
            np.testing.assert_array_equal(got[n][0], table.pose[ref[1]])
            assert got[n][1] == table.tau[ref[1]]


def test_requests_with_missing_phones_choose_as_the_reference(synthetic_model) -> None:
    """Phones the model lacks are stood in (``visemes.substitute``) before the choice; with
    ``missing_context = "skip"`` a stand-in that does not look alike is no one's context. The
    levels chosen equal the reference rule applied to the contexts spelled by name."""
    from animeme.segments import Segment

    inv = synthetic_model.inventories["phones"]
    names = ["K", "Y", "UW", "HH", "AH", "ZH", "T", "OY", "B"]
    segs = [Segment(p, 0.1 * i, 0.1 * (i + 1)) for i, p in enumerate(names)]
    for mc in ("stand-in", "skip"):
        m = synthetic_model.with_params(synthetic_model.params.replace(missing_context=mc))
        phones, subs = _check_units(m, _tile(segs, "phones"), "phones")
        ch = choose(m, phones, subs, "cstv", "phones")
        c, ctx = request_contexts(m, [p[0] for p in phones], subs, "cstv", "phones")
        tri, _ = c.spell(ctx)
        levels = CONTEXTS[m.params.contexts]
        want = [fallback(inv.levels, context_keys(*t), m.params.min_count, levels)[0] for t in tri]
        assert ch.levels == want


def test_a_default_build_fits_no_class_levels_and_with_params_keeps_its_tables(synthetic_model) -> None:
    """Validation never chose the class levels (issue 11): a build fits the paper's levels and
    the additive one; ``with_params`` changes synthesis parameters only."""
    from animeme.errors import InvalidInput
    from animeme.params import SynthesisParams

    inv = synthetic_model.inventories["phones"]
    assert inv.classes is None and inv.additive is not None
    assert set(inv.levels) == {"triphone", "biphone", "phone", "additive"}
    m = synthetic_model.with_params(SynthesisParams(contexts="additive"))
    assert m.params.contexts == "additive" and m.params.tables == synthetic_model.params.tables
    for change in ({"shrink": 3.0}, {"av_lead_s": 0.02}, {"additive_ridge": 1.0}):
        with pytest.raises(InvalidInput, match=next(iter(change))):
            synthetic_model.with_params(synthetic_model.params.replace(**change))


@pytest.mark.parametrize("which", ["synthetic", "with classes"])
def test_right_blind_additive_is_the_reference_prediction_expected_over_the_phones_after(models, which) -> None:
    """A stream's newest phone does not know what follows it (``choice.unknown_right``): its
    additive target is the reference prediction averaged over the right neighbour and the two
    phones beyond it, each drawn independently with the corpus's unit frequencies (the flat
    table's counts); the target is linear in each of them, so three one-phone averages give it."""
    model = models[which]
    inv = model.inventories["phones"]
    if inv.additive is None or inv.additive.slopes is None:
        pytest.skip("no additive level with pose slopes")
    m = model.with_params(model.params.replace(additive_blend=1.0, additive_var=1.0))
    c = compiled(inv, "SIL")
    rng = np.random.default_rng(8)
    units = list(inv.units)
    flat = dict(zip(inv.flat.keys, inv.flat.count.tolist()))
    share = np.array([flat.get(u, 0) for u in units], dtype=np.float64)
    share /= share.sum()
    pairs = [(units[rng.integers(len(units))], ph) for ph in rng.choice(inv.additive.intercept.keys, 40)]
    left = [(units[rng.integers(len(units))], units[rng.integers(len(units))]) for _ in pairs]
    base = "SIL"
    want = []
    for (prev, ph), (p2, p3) in zip(pairs, left):
        ref = lambda nxt, n2, n3: inv.additive.predict([(prev, ph, nxt)], inv.flat, [(p2, n2, p3, n3)]).coef[0]  # noqa: E731
        at_base = ref(base, base, base)
        e = at_base.copy()
        for side in range(3):                   # next, next2, next3 in turn
            args = lambda u: [u if k == side else base for k in range(3)]  # noqa: E731
            e += sum(w * (ref(*args(u)) - at_base) for w, u in zip(share, units))
        want.append(e)
    ctx = _contexts_of(c, [(prev, ph, base) for prev, ph in pairs])
    ids = c.sym.ids
    ctx.outer[:] = [[ids[p2], c.edge, ids[p3], c.edge] for p2, p3 in left]
    level = LEVEL_OBJECTS["additive"]
    rows = level.find(c.levels["additive"], ctx, 1)
    coef, _ = level.targets(c.levels["additive"], ctx, np.arange(len(pairs)), rows, m, c, right_known=False)
    want = np.array(want)
    np.testing.assert_allclose(coef, want, rtol=1e-9, atol=1e-9 * np.abs(want).max())


def test_a_streams_newest_phone_reads_its_right_context_as_unknown(models) -> None:
    """``choose(open_end=True)``: the last phone takes the first level that reads no right
    context (the paper rule's biphone, else the phone: the reference rule over those levels),
    not its triphone with silence after it; the phones before it are as closed."""
    model = models["synthetic"]
    inv = model.inventories["phones"]
    m = model.with_params(model.params.replace(contexts="paper"))
    add = models["with classes"].with_params(models["with classes"].params.replace(contexts="additive"))
    tri = [_split(k) for k in inv.triphone.keys if not k.endswith("+SIL") and "SIL" not in k]
    rng = np.random.default_rng(2)
    checked = 0
    for prev, ph, nxt in (tri[i] for i in rng.permutation(len(tri))[:30]):
        phones = [("SIL", 0.0, 0.2), (prev, 0.2, 0.3), (ph, 0.3, 0.4)]
        closed = choose(m, phones, {}, "cstv", "phones")
        opened = choose(m, phones, {}, "cstv", "phones", open_end=True)
        ref = fallback(inv.levels, context_keys(prev, ph, "SIL"), m.params.min_count, ("biphone", "phone"))
        table = inv.levels[ref[0]]
        np.testing.assert_array_equal(opened.coef[2], table.coef[ref[1]])
        assert opened.levels[2] == ref[0]
        np.testing.assert_array_equal(opened.coef[:2], closed.coef[:2])
        checked += closed.levels[2] == "triphone"        # closed: the triphone with SIL after
        paused = phones + [("SIL", 0.4, 0.6)]             # a pause may be the end: read as closed
        np.testing.assert_array_equal(choose(add, paused, {}, "cstv", "phones", open_end=True).coef,
                                      choose(add, paused, {}, "cstv", "phones").coef)
        assert not np.array_equal(choose(add, phones, {}, "cstv", "phones", open_end=True).coef,
                                  choose(add, phones, {}, "cstv", "phones").coef)
    assert checked > 0


def test_the_phones_beyond_a_streams_end_enter_the_additive_target_at_their_expectation(models) -> None:
    """The phone two before a stream's end knows its neighbour but not next2 and next3: its
    additive target is the closed choice's averaged over each (the corpus's unit frequencies);
    the phone three before knows next2 and averages next3 only."""
    model = models["with classes"]
    inv = model.inventories["phones"]
    if inv.additive is None or inv.additive.slopes is None:
        pytest.skip("no additive level with pose slopes")
    m = model.with_params(model.params.replace(contexts="additive", additive_blend=0.5))
    units = [u for u in inv.units if u != "SIL"]
    flat = dict(zip(inv.flat.keys, inv.flat.count.tolist()))
    all_units = list(inv.units)
    share = np.array([flat.get(u, 0) for u in all_units], dtype=np.float64)
    share /= share.sum()
    rng = np.random.default_rng(11)
    done = 0
    for _ in range(12):
        names = ["SIL"] + [units[i] for i in rng.integers(len(units), size=4)]
        ph = [(u, 0.1 * i, 0.1 * (i + 1)) for i, u in enumerate(names)]
        opened = choose(m, ph, {}, "cstv", "phones", open_end=True)

        def closed(extra):
            return choose(m, ph + [(u, 0.5 + 0.1 * k, 0.6 + 0.1 * k) for k, u in enumerate(extra)],
                          {}, "cstv", "phones")

        base = closed(["SIL", "SIL"])
        for pos, sides in ((3, (0, 1)), (2, (0,))):       # the extra phones are pos 3's next2, next3; pos 2's next3
            if base.levels[pos] != "additive":
                continue
            want = base.coef[pos].copy()
            for side in sides:
                for w, u in zip(share, all_units):
                    extra = ["SIL", "SIL"]
                    extra[side] = u
                    want += w * (closed(extra).coef[pos] - base.coef[pos])
            np.testing.assert_allclose(opened.coef[pos], want, rtol=1e-9, atol=1e-9 * np.abs(want).max())
            done += 1
    assert done >= 4
