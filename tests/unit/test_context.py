"""The one context rule (paper 4.3) on its values: which row a phone's statistics come from.

Expected values are written out by hand (the tables) or evaluated here from the stored
coefficients (numpy's own polynomial evaluation), never by the synthesis code under test.
"""

from __future__ import annotations

import dataclasses
from types import MappingProxyType

import numpy as np
import pytest

from animeme.animemes import fallback, PAPER_LEVELS
from animeme.tables import GRID, Level, N_COEF
from animeme.segments import Segment
from animeme.synthesis import synthesize


def _level(keys: list[str], counts: list[int]) -> Level:
    K = len(keys)
    return Level(tuple(keys), np.array(counts), np.zeros((K, N_COEF, 1)), np.zeros((K, GRID, 1)))


TABLES = {
    "triphone": _level(["A-B+C", "A-B+D"], [3, 1]),
    "biphone": _level(["A-B", "E-B"], [2, 1]),
    "phone": _level(["B"], [1]),
}


@pytest.mark.parametrize("keys, expect", [
    ({"triphone": "A-B+C", "biphone": "A-B", "phone": "B"}, ("triphone", 0)),   # count 3 >= 2
    ({"triphone": "A-B+D", "biphone": "A-B", "phone": "B"}, ("biphone", 0)),    # sparse triphone
    ({"triphone": "A-B+X", "biphone": "A-B", "phone": "B"}, ("biphone", 0)),    # unseen triphone
    ({"triphone": "E-B+C", "biphone": "E-B", "phone": "B"}, ("phone", 0)),      # sparse biphone
    ({"triphone": "Q-B+Q", "biphone": "Q-B", "phone": "B"}, ("phone", 0)),      # one occurrence
])
def test_most_specific_level_with_enough_occurrences(keys, expect) -> None:
    assert fallback(TABLES, keys, min_count=2) == expect


def test_min_count_and_the_levels_allowed() -> None:
    keys = {"triphone": "A-B+C", "biphone": "A-B", "phone": "B"}
    assert fallback(TABLES, keys, min_count=4) == ("phone", 0)      # 3 and 2 are too few
    assert fallback(TABLES, keys, min_count=3) == ("triphone", 0)
    assert fallback(TABLES, keys, 2, levels=("biphone", "phone")) == ("biphone", 0)
    assert fallback(TABLES, keys, 2, levels=("phone",)) == ("phone", 0)
    assert fallback(TABLES, {"triphone": "-", "biphone": "-", "phone": "Z"}, 2) is None
    assert fallback({"phone": TABLES["phone"]}, keys, 2) == ("phone", 0)   # missing levels


def _exact(model):
    """The model with lambda 0 and no closure target: the solve then returns each frame's
    target mu(tau) itself, so the synthesis shows which row it used."""
    p = model.params.replace(lam={"cstv": 0.0, "citv": 0.0}, closure_weight=0.0, av_lead_s=0.0)
    return model.with_params(p)


def _mu(level: Level, key: str, tau: np.ndarray) -> np.ndarray:
    """mu(tau) of row ``key``: the mean quintic, evaluated with numpy's polyval."""
    coef = level.coef[level.index()[key]]                       # (6, N), tau^0..tau^5
    return np.stack([np.polynomial.polynomial.polyval(tau, coef[:, d])
                     for d in range(coef.shape[1])], axis=1)


def _middle_phone_curve(model, seq, method="cstv"):
    segs = [Segment(p, 0.5 * i, 0.5 * (i + 1)) for i, p in enumerate(seq)]   # 0.5 s phones
    r = synthesize(model, segs, fps=60, method=method)
    sel = np.flatnonzero((r.times > 0.55) & (r.times < 0.95))               # inside phone 1
    tau = (r.times[sel] - 0.5) / 0.5
    return r, r.weights[sel], tau


def _a_frequent_triphone(inv):
    for k, c in zip(inv.triphone.keys, inv.triphone.count):
        if c >= 5 and not k.startswith("SIL") and not k.endswith("SIL"):
            a, rest = k.split("-")
            b, c_ = rest.split("+")
            if inv.biphone.count[inv.biphone.index()[f"{a}-{b}"]] >= 2 and b not in "PBM":
                return a, b, c_
    raise AssertionError("the virtual speaker has no frequent inner triphone")


def test_synthesis_uses_the_triphone_values_then_falls_to_the_biphone(synthetic_model) -> None:
    m = _exact(synthetic_model)
    inv = m.inventories["phones"]
    a, b, c = _a_frequent_triphone(inv)
    r, W, tau = _middle_phone_curve(m, [a, b, c])
    assert r.segments[1]["context"] == "triphone"
    expect = np.clip(_mu(inv.triphone, f"{a}-{b}+{c}", tau), m.lower, m.upper)
    np.testing.assert_allclose(W, expect, atol=1e-6)
    # the same triphone seen once: its row is not used, the left biphone's is
    row = inv.triphone.index()[f"{a}-{b}+{c}"]
    sparse_count = inv.triphone.count.copy()
    sparse_count[row] = 1
    sparse = dataclasses.replace(inv, triphone=dataclasses.replace(inv.triphone, count=sparse_count))
    m1 = dataclasses.replace(m, inventories=MappingProxyType({"phones": sparse}))
    r1, W1, _ = _middle_phone_curve(m1, [a, b, c])
    assert r1.segments[1]["context"] == "biphone"
    np.testing.assert_allclose(W1, np.clip(_mu(inv.biphone, f"{a}-{b}", tau), m.lower, m.upper),
                               atol=1e-6)
    # citv: the phone alone, whatever the context
    r2, W2, _ = _middle_phone_curve(m, [a, b, c], method="citv")
    assert r2.segments[1]["context"] == "phone"
    np.testing.assert_allclose(W2, np.clip(_mu(inv.phone, b, tau), m.lower, m.upper), atol=1e-6)


def test_keyposes_follow_the_same_rule(synthetic_model) -> None:
    """A bilabial's closure keypose comes from the level its animeme used, or a coarser one
    when that level's keypose row is too sparse."""
    from animeme.choice import choose
    from animeme.synthesis import _tile

    def closure_of(model, phones, n):
        """The keypose (pose, tau) cstv's choice gives phone ``n``."""
        ph, pose, _, tau = choose(model, phones, {}, "cstv", "phones").keys
        (j,) = np.flatnonzero(ph == n)
        return pose[j], tau[j]

    m = synthetic_model
    m = m.with_params(m.params.replace(closure_weight=1.0))
    inv = m.inventories["phones"]
    kp = inv.keyposes
    assert kp is not None and set(kp) == set(PAPER_LEVELS)
    key = next(k for k, c in zip(kp["triphone"].keys, kp["triphone"].count) if c >= 2
               and inv.triphone.count[inv.triphone.index()[k]] >= 2)
    a, rest = key.split("-")
    b, c = rest.split("+")
    phones = _tile([Segment(a, 0, .2), Segment(b, .2, .3), Segment(c, .3, .5)], "phones")
    assert choose(m, phones, {}, "cstv", "phones").levels[1] == "triphone"
    row = kp["triphone"].index()[key]
    pose, tau = closure_of(m, phones, 1)
    np.testing.assert_array_equal(pose, kp["triphone"].pose[row])
    assert tau == kp["triphone"].tau[row]
    # a keypose triphone seen once: the biphone's keypose (or the phone's) stands in
    count = kp["triphone"].count.copy()
    count[row] = 1
    thin = dict(kp, triphone=dataclasses.replace(kp["triphone"], count=count))
    m1 = dataclasses.replace(m, inventories=MappingProxyType(
        {"phones": dataclasses.replace(inv, keyposes=thin)}))
    pose1, _ = closure_of(m1, phones, 1)
    bi_row = kp["biphone"].index().get(f"{a}-{b}")
    if bi_row is not None and kp["biphone"].count[bi_row] >= 2:
        np.testing.assert_array_equal(pose1, kp["biphone"].pose[bi_row])
    else:
        np.testing.assert_array_equal(pose1, kp["phone"].pose[kp["phone"].index()[b]])
