"""Synthesis: context hierarchy, edge shapes, the normal equations, and held-out ordering."""

import numpy as np
import pytest

from animeme.errors import InvalidInput
from animeme.tables import bi_key, tri_key
from animeme.segments import Segment, parse_phonemes
from animeme.solver import normal_matrix
from animeme.choice import choose
from animeme.synthesis import METHODS, TAU0_S, _tile, synthesize
from animeme.targets import targets


def _seq(phones, dur=0.08):
    return [Segment(p, i * dur, (i + 1) * dur) for i, p in enumerate(phones)]


def test_context_levels_follow_the_hierarchy(synthetic_model):
    m = synthetic_model
    inv = m.inventories["phones"]
    tri = {k for k, c in zip(inv.triphone.keys, inv.triphone.count) if c >= 2}
    bi = {k for k, c in zip(inv.biphone.keys, inv.biphone.count) if c >= 2}
    # a triphone that exists, one whose triphone is missing but biphone exists, one with neither
    k = next(iter(sorted(tri)))
    a, rest = k.split("-")
    p, c = rest.split("+")
    r = synthesize(m, _seq([a, p, c]), method="cstv")
    assert r.segments[1]["context"] == "triphone"
    # force fallbacks with contexts the speaker never produced
    seq = ["ZH", "ZH", "OY", "OY"]
    r = synthesize(m, _seq(seq), method="cstv")
    for i, s in enumerate(r.segments[1:], start=1):
        prev = r.segments[i - 1]["phoneme"]
        nxt = r.segments[i + 1]["phoneme"] if i + 1 < len(r.segments) else "SIL"
        expect = ("triphone" if tri_key(prev, s["phoneme"], nxt) in tri else
                  "biphone" if bi_key(prev, s["phoneme"]) in bi else "phone")
        assert s["context"] == expect
    assert "phone" in {s["context"] for s in r.segments}
    assert all(s["context"] == "phone" for s in synthesize(m, _seq(seq), method="citv").segments)
    assert all(s["context"] == "flat" for s in synthesize(m, _seq(seq), method="flat").segments)


def test_gaps_become_silence_and_edges_pad():
    phones = _tile([Segment("B", 0.1, 0.2), Segment("AA", 0.25, 0.4)], "phones")
    assert phones == [("SIL", 0.0, 0.1), ("B", 0.1, 0.2), ("SIL", 0.2, 0.25), ("AA", 0.25, 0.4)]


@pytest.mark.parametrize("method", ["cstv", "citv", "flat"])
def test_solution_satisfies_its_normal_equations(synthetic_model, method):
    m = synthetic_model
    phones = _tile(_seq(["B", "IY", "M", "AA", "P"], 0.07), "phones")
    rate = 100.0
    t = np.arange(int(np.ceil(phones[-1][2] * rate)) + 1) / rate
    a, b = targets(m, phones, choose(m, phones, {}, method, "phones"), t, 0.0)
    r = synthesize(m, phones, fps=rate, method=method, n_frames=t.size)
    lam_d = m.lam[method] * (TAU0_S * rate) ** 3 / m.weight_var
    inside = np.all((r.weights > m.lower + 1e-9) & (r.weights < m.upper - 1e-9), axis=0)
    for d in np.flatnonzero(inside):                 # dimensions the bounds did not touch
        A = normal_matrix(a[:, d], lam_d[d])
        np.testing.assert_allclose(A @ r.weights[:, d], b[:, d], rtol=1e-6, atol=1e-6 * np.abs(b[:, d]).max())


def test_edge_shapes(synthetic_model):
    m = synthetic_model
    one = synthesize(m, [Segment("AA", 0.0, 0.2)], fps=30)
    assert one.values.shape == (6, len(m.channels)) and len(one.segments) == 1
    frame = synthesize(m, [Segment("AA", 0.0, 0.01)], fps=25)
    assert frame.values.shape[0] == 1
    # a zero-length phone still contributes its target: the curve differs from leaving it out
    with_b = synthesize(m, [Segment("AA", 0, .2), Segment("B", .2, .2), Segment("AA", .2, .4)], method="citv")
    without = synthesize(m, [Segment("AA", 0, .2), Segment("AA", .2, .4)], method="citv")
    assert with_b.segments[1]["phoneme"] == "B"
    assert np.abs(with_b.weights - without.weights).max() > 1e-3


def test_a_short_bilabial_keeps_its_target_at_low_fps(synthetic_model):
    """A 30 ms /B/ at 25 fps owns no output frame but must still pull the lips closed."""
    m = synthetic_model
    seq = [Segment("AA", 0, .3), Segment("B", .3, .33), Segment("AA", .33, .6)]
    ref = [Segment("AA", 0, .3), Segment("AA", .3, .6)]
    d = np.abs(synthesize(m, seq, fps=25, method="cstv").values - synthesize(m, ref, fps=25, method="cstv").values)
    assert d.max() > 0.5                                 # mm


def test_any_output_rate_samples_the_same_curve(synthetic_model):
    seq = _seq(["SIL", "M", "AA", "P", "SIL"], 0.1)
    grid = synthesize(synthetic_model, seq, fps=60)          # the internal grid itself
    lo = synthesize(synthetic_model, seq, fps=20)            # resampled from the same grid
    np.testing.assert_allclose(lo.values, grid.values[::3][: lo.values.shape[0]], atol=1e-4)
    # a finer output rate solves on its own grid: the same curve up to discretisation
    # (citv: no closure-hold window, whose edges snap to each grid's frames)
    g = synthesize(synthetic_model, seq, fps=60, method="citv").values
    hi = synthesize(synthetic_model, seq, fps=120, method="citv").values
    assert np.abs(hi[::2][: g.shape[0]] - g).max() < 0.05 * np.ptp(g, axis=0).max()


def test_largest_lambda_solves_finite(synthetic_model):
    """LAM_MAX stays far inside what the banded solve handles: a 20 s utterance at the
    highest service frame rate gives finite curves, and a nearly flat (smoothest) one."""
    from animeme.params import LAM_MAX

    seq = _seq(["AA", "B", "IY", "M", "OW", "P", "UW"] * 24, dur=0.12)
    r = synthesize(synthetic_model, seq, fps=240, method="cstv", lam=LAM_MAX)
    assert np.isfinite(r.values).all() and np.isfinite(r.weights).all()
    rough = synthesize(synthetic_model, seq, fps=240, method="cstv", lam=1e-3)
    assert np.abs(np.diff(r.weights, 2, axis=0)).max() < np.abs(np.diff(rough.weights, 2, axis=0)).max()


def test_bad_inputs_are_named(synthetic_model):
    m = synthetic_model
    with pytest.raises(InvalidInput, match="method"):
        synthesize(m, _seq(["AA"]), method="magic")
    with pytest.raises(InvalidInput, match="fps"):
        synthesize(m, _seq(["AA"]), fps=0)
    with pytest.raises(InvalidInput, match="lambda"):
        synthesize(m, _seq(["AA"]), lam=-1.0)
    for lam in (1e15, 1e305, float("inf")):
        with pytest.raises(InvalidInput, match=r"`lam` \(lambda\) must be a number from 0 to 10000"):
            synthesize(m, _seq(["AA"]), lam=lam)
    with pytest.raises(InvalidInput, match="inventory"):
        synthesize(m, _seq(["AA"]), inventory="visemes:nope")
    with pytest.raises(InvalidInput, match=r"`phonemes\[1\].phoneme` 'XX' is not a known phone"):
        parse_phonemes({"phonemes": [{"phoneme": "B", "start": 0, "end": 0.1},
                                     {"phoneme": "XX", "start": 0.1, "end": 0.2}]})
    with pytest.raises(InvalidInput, match="items 0 and 1 overlap"):
        parse_phonemes([{"phoneme": "B", "start": 0, "end": 0.1}, {"phoneme": "AA", "start": 0.05, "end": 0.2}])
    with pytest.raises(InvalidInput, match=r"`phonemes\[0\]` is reversed"):
        parse_phonemes([{"phoneme": "B", "start": 0.2, "end": 0.1}])
    with pytest.raises(InvalidInput, match="sorted by start"):
        parse_phonemes([{"phoneme": "B", "start": 0.2, "end": 0.3}, {"phoneme": "B", "start": 0.0, "end": 0.1}])
    with pytest.raises(InvalidInput, match=r"`phonemes\[0\].end` must be a number"):
        parse_phonemes([{"phoneme": "B", "start": 0, "end": False}])
    with pytest.raises(InvalidInput, match=r"`phonemes\[0\].start` is required"):
        parse_phonemes([{"phoneme": "B", "end": 0.1}])
    with pytest.raises(InvalidInput, match="must not be empty"):
        parse_phonemes({"phonemes": []})
    assert parse_phonemes([{"phoneme": "ah1", "start": 0, "end": 0.1}])[0].phoneme == "AH"


def _heldout_error(model, corpus, method):
    errs = []
    for u in corpus.utterances:
        r = synthesize(model, u.phones, fps=u.fps, method=method, n_frames=u.n_frames)
        errs.append(np.sqrt(np.mean((r.values - u.X) ** 2)))
    return float(np.mean(errs))


def test_heldout_ordering_points(synthetic_tuned_model, synthetic_test):
    e = {m: _heldout_error(synthetic_tuned_model, synthetic_test, m) for m in METHODS}
    assert e["cstv"] < e["citv"] < e["flat"]
    assert e["cstv"] < e["dominance"]


def test_heldout_ordering_weights(synthetic_weights_model):
    from model_store.synthetic import synthetic_corpus
    test = synthetic_corpus(30, seed=12, kind="weights")
    e = {m: _heldout_error(synthetic_weights_model, test, m) for m in METHODS}
    assert e["cstv"] < e["citv"] < e["flat"]
    assert e["cstv"] < e["dominance"]
    r = synthesize(synthetic_weights_model, test.utterances[0].phones, fps=60)
    assert r.values.min() >= 0 and r.values.max() <= 1


def test_closure_keyposes_close_the_lips(synthetic_model):
    """With the keypose target the inner-lip gap over a bilabial gets tighter (cstv only)."""
    p = synthetic_model.params
    m0 = synthetic_model.with_params(p.replace(closure_weight=0.0))
    m1 = synthetic_model.with_params(p.replace(closure_weight=100.0, closure_hold_s=0.03))
    i, j = m0.meta["closure_pair"]
    seq = [Segment("AA", 0, .25), Segment("B", .25, .31), Segment("AA", .31, .6)]

    def min_gap(m, method):
        v = synthesize(m, seq, fps=100, method=method).values.reshape(-1, len(m.channels) // 3, 3)
        return np.linalg.norm(v[20:40, i] - v[20:40, j], axis=1).min()

    assert min_gap(m1, "cstv") < min_gap(m0, "cstv") - 0.1
    assert min_gap(m1, "citv") == pytest.approx(min_gap(m0, "citv"))   # baselines unchanged


def test_phones_without_data_are_substituted_and_reported(synthetic_model):
    from dataclasses import replace
    from types import MappingProxyType
    from animeme.animemes import Inventory
    m = synthetic_model
    inv = m.inventories["phones"]
    keep = [i for i, k in enumerate(inv.phone.keys) if k != "SH"]
    uni = type(inv.phone)(tuple(inv.phone.keys[i] for i in keep), inv.phone.count[keep], inv.phone.coef[keep],
                        inv.phone.var[keep])
    no_sh = replace(m, inventories=MappingProxyType({"phones": Inventory(
        inv.triphone, inv.biphone, uni, inv.flat, inv.dur_keys, inv.dur_mean, inv.dur_std, inv.dur_count)}))
    r = synthesize(no_sh, _seq(["SH", "UW"]), method="citv")
    assert r.segments[0]["phoneme"] == "SH" and r.segments[0]["substituted"] not in (None, "SH")
    assert "substituted" not in r.segments[1]
    with pytest.raises(InvalidInput, match="'nope' has no data"):
        synthesize(m, [Segment("nope", 0, .1)])
