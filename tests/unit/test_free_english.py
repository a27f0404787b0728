"""Issue 22: what GRID's grammar hides. The duration term and the phonetic prior recover effects
planted in hand-made occurrences (and find none where none was planted); the free-English
protocol's figures come from captured truth and a model-free rule, never from the model scored.
Expected values are worked out here, never by the code under test."""

from __future__ import annotations

import numpy as np
import pytest

from animeme.duration import fit_duration
from animeme.prior import SPEECH, features, regress, with_prior_phones
from animeme.tables import Occurrences


def _occurrences(effect: float, seed: int = 0) -> Occurrences:
    """AA and IY in four contexts each, 30 occurrences per context, of random durations; every
    coefficient of AA's dimension 0 is ``effect * log(d)`` plus its context's offset plus noise
    (IY: no duration effect at all)."""
    rng = np.random.default_rng(seed)
    phone, prev, nxt, coef, dur = [], [], [], [], []
    for ph in ("AA", "IY"):
        for c, (a, b) in enumerate((("B", "T"), ("M", "S"), ("K", "D"), ("SIL", "N"))):
            for _ in range(30):
                d = float(rng.uniform(0.04, 0.3))
                x = np.zeros((6, 2))
                x[0, 0] = 0.3 * c + (effect * np.log(d) if ph == "AA" else 0.0) + 0.01 * rng.normal()
                x[1, 1] = 0.01 * rng.normal()
                phone.append(ph), prev.append(a), nxt.append(b), coef.append(x), dur.append(d)
    n = len(phone)
    return Occurrences(phone, prev, nxt, np.array(coef), np.zeros((n, 2)), np.array(dur), np.zeros(n, int))


def test_a_planted_duration_effect_is_recovered_and_none_is_found_where_none_was() -> None:
    t = fit_duration(_occurrences(effect=0.2), ridge=0.0)
    aa, iy = t.index()["AA"], t.index()["IY"]
    assert t.slope[aa, 0, 0] == pytest.approx(0.2, abs=0.01)       # the planted slope
    assert abs(t.slope[iy, 0, 0]) < 0.01                            # IY has none
    assert np.abs(t.slope[aa, 1:]).max() < 0.01                     # nor do the other coefficients
    # the context offsets (0.3 per context) never enter: the slope is fitted within triphones
    none = fit_duration(_occurrences(effect=0.0), ridge=0.0)
    assert np.abs(none.slope).max() < 0.01
    assert t.mean[aa] == pytest.approx(np.mean(np.log(_occurrences(0.2).duration[:120])))


def test_the_phonetic_prior_recovers_a_linear_feature_map_for_a_phone_it_never_saw() -> None:
    """Statistics planted as a linear function of the features are predicted for a phone left
    out of the fit (ER from the others)."""
    B0 = np.random.default_rng(1).normal(size=(features("AA").size, 3))
    keys = [p for p in SPEECH if p != "ER"]
    values = np.array([features(p) @ B0 for p in keys])
    predict = regress(keys, values, np.full(len(keys), 50), ridge=0.0)
    np.testing.assert_allclose(predict(["ER"])[0], features("ER") @ B0, atol=1e-8)


def test_prior_rows_give_a_missing_phone_its_own_target() -> None:
    from pathlib import Path

    from model_store.format import load_model

    inv = load_model(Path(__file__).resolve().parents[2] / "model_store/models/grid-s1-arkit.h5").inventories["phones"]
    missing = [p for p in SPEECH if p not in inv.phone.index()]
    assert {"ER", "NG", "SH"} <= set(missing)            # GRID's 51 words never have them
    out = with_prior_phones(inv)
    assert set(missing) <= set(out.phone.keys) and set(missing) <= set(out.flat.keys)
    assert list(out.phone.keys) == sorted(out.phone.keys)
    for p in inv.phone.keys:                       # the phones it has keep their rows
        np.testing.assert_array_equal(out.phone.coef[out.phone.index()[p]], inv.phone.coef[inv.phone.index()[p]])
    assert all(out.phone.count[out.phone.index()[p]] == 0 for p in missing)
