"""Phones the corpus lacks (issue 11e) and the additive level's left-out variance.

A phone with no data is animated by its stand-in (``visemes.substitute``); when the stand-in
does not look alike, cstv lets the neighbours shape it (``Params.missing_var``) and may make it
nobody's context (``missing_context = "skip"``); the build chooses both on validations of a
phone its fit part never had (``tuning.phone_folds``). Expected values are worked out here by
hand or by a brute-force refit, never by the code under test.
"""

from __future__ import annotations

import numpy as np
import pytest

from animeme.additive import _left_out
from animeme.corpus import Corpus, Utterance
from animeme.errors import InvalidInput
from animeme.params import Params
from animeme.segments import Segment
from animeme.choice import missing_scale, request_contexts
from animeme.synthesis import _plan
from animeme.folds import phone_folds
from animeme.visemes import looks_alike


def test_left_out_prediction_is_the_fit_refitted_without_the_rows_of_its_key() -> None:
    rng = np.random.default_rng(0)
    keys = list("aabbbcdddde")
    feats = {"a": [0, 2], "b": [1, 2], "c": [0, 3], "d": [1, 3], "e": [0, 1]}   # one-hot columns
    X = np.zeros((len(keys), 5))
    X[:, 4] = 1.0                                                            # intercept, last
    for r, k in enumerate(keys):
        X[r, feats[k]] = 1.0
    Y = rng.normal(size=(len(keys), 3))
    R = np.diag([2.0, 2.0, 2.0, 2.0, 0.0])                                  # ridge; none on the intercept
    A = X.T @ X + R
    beta = np.linalg.solve(A, X.T @ Y)
    got = _left_out(X, Y, beta, A, keys)
    for r, k in enumerate(keys):
        keep = [i for i, kk in enumerate(keys) if kk != k]
        b = np.linalg.solve(X[keep].T @ X[keep] + R, X[keep].T @ Y[keep])    # brute force
        np.testing.assert_allclose(got[r], X[r] @ b, atol=1e-10)


def test_left_out_keeps_the_in_sample_fit_where_a_key_holds_all_the_evidence() -> None:
    X = np.ones((4, 1))                                   # intercept only, one key: nothing left
    Y = np.arange(8.0).reshape(4, 2)
    A = X.T @ X
    beta = np.linalg.solve(A, X.T @ Y)
    np.testing.assert_allclose(_left_out(X, Y, beta, A, ["k"] * 4), X @ beta)


def test_look_alikes_are_same_place_phones_and_nothing_else() -> None:
    for a, b in (("P", "B"), ("M", "P"), ("F", "V"), ("SH", "CH"), ("ZH", "JH"), ("NG", "K"), ("N", "T")):
        assert looks_alike(a, b) and looks_alike(b, a)
    for a, b in (("Y", "IY"), ("HH", "AH"), ("ER", "R"), ("UH", "UW"), ("OY", "AO"), ("L", "D"), ("S", "T")):
        assert not looks_alike(a, b)


def _spelled(model, names, subs, missing_context="skip", method="cstv"):
    m = model.with_params(model.params.replace(missing_context=missing_context))
    c, ctx = request_contexts(m, names, subs, method, "phones")
    return c.spell(ctx)


@pytest.fixture()
def _ctx(synthetic_model):
    return lambda names, subs, missing_context="skip", method="cstv": _spelled(
        synthetic_model, names, subs, missing_context, method)[0]


def test_the_phones_beyond_the_neighbours_follow_the_same_chain(synthetic_model) -> None:
    """``_contexts``' second list: per phone the phones beyond its neighbours, (prev2, next2,
    prev3, next3) (``OUTER_DEPTH`` 2; silence beyond the edges); a skipped stand-in is in no
    one's."""
    names = ["K", "IY", "UW", "S", "T"]
    assert _spelled(synthetic_model, names, {})[1] == [
        ("SIL", "UW", "SIL", "S"), ("SIL", "S", "SIL", "T"), ("K", "T", "SIL", "SIL"),
        ("IY", "SIL", "K", "SIL"), ("UW", "SIL", "IY", "SIL")]
    assert _spelled(synthetic_model, names, {1: ("Y", "IY")})[1] == [
        ("SIL", "S", "SIL", "T"), ("SIL", "S", "SIL", "T"), ("SIL", "T", "SIL", "SIL"),
        ("K", "SIL", "SIL", "SIL"), ("UW", "SIL", "K", "SIL")]


def test_a_skipped_stand_in_is_no_ones_context_but_keeps_its_own(_ctx) -> None:
    names = ["K", "IY", "UW", "S"]                         # Y asked, IY stands in
    subs = {1: ("Y", "IY")}
    assert _ctx(names, subs) == [("SIL", "K", "UW"), ("K", "IY", "UW"), ("K", "UW", "S"), ("UW", "S", "SIL")]
    plain = [("SIL", "K", "IY"), ("K", "IY", "UW"), ("IY", "UW", "S"), ("UW", "S", "SIL")]
    assert _ctx(names, subs, "stand-in") == plain
    assert _ctx(names, subs, method="citv") == plain
    assert _ctx(["S", "SH", "AA"], {1: ("ZH", "SH")}) == [("SIL", "S", "SH"), ("S", "SH", "AA"), ("SH", "AA", "SIL")]
    # two in a row and one at the edge: the neighbours reach past all of them
    assert _ctx(["IY", "AH", "T"], {0: ("Y", "IY"), 1: ("HH", "AH")}) == [
        ("SIL", "IY", "T"), ("SIL", "AH", "T"), ("SIL", "T", "SIL")]


@pytest.fixture(scope="module")
def no_y_model(synthetic_train):
    """The synthetic speaker's model from 120 of its utterances without a Y: Y is missing."""
    from animeme.assemble import build_untuned

    ids = [u.id for u in synthetic_train.utterances if all(p[0] != "Y" for p in u.phones)][:120]
    model = build_untuned(synthetic_train.subset(ids), name="no-y")
    assert "Y" not in model.inventories["phones"].phone.index()
    return model


def test_missing_var_scales_the_data_weight_of_a_phone_without_a_look_alike_only(no_y_model) -> None:
    """Eq. 2's a = D / V: on the frames of Y (no data; IY stands in) missing_var 8 divides a by
    8 for cstv, and leaves every other phone's frames and the baselines as they were."""
    synthetic_model = no_y_model
    p = synthetic_model.params.replace(var_floor=0.0, closure_weight=0.0, av_lead_s=0.0)
    segs = [Segment("K", 0.0, 0.3), Segment("Y", 0.3, 0.6), Segment("UW", 0.6, 0.9)]
    for method in ("cstv", "flat", "citv"):
        one = _plan(synthetic_model.with_params(p), segs, 60.0, method, "phones", None)
        eight = _plan(synthetic_model.with_params(p.replace(missing_var=8.0)), segs, 60.0, method, "phones", None)
        assert one.subs == {1: ("Y", "IY")}
        mid = (one.t > 0.32) & (one.t < 0.58)
        rest = (one.t < 0.28) | (one.t > 0.62)
        factor = 8.0 if method == "cstv" else 1.0
        np.testing.assert_allclose(eight.a[mid], one.a[mid] / factor, rtol=1e-12)
        np.testing.assert_allclose(eight.b[mid], one.b[mid] / factor, rtol=1e-12)
        np.testing.assert_allclose(eight.a[rest], one.a[rest], rtol=1e-12)
    assert missing_scale(synthetic_model.with_params(p.replace(missing_var=8.0)), {0: ("ZH", "SH")}, 2) is None


def test_a_huge_missing_var_leaves_the_phone_to_the_smoothness_term(no_y_model) -> None:
    """With no data term over Y's frames, Eq. 2's rows there are lam (D^T D y) = 0 with D the
    second difference: the fourth difference of the solution vanishes inside the gap (a cubic
    between the neighbours), which the stand-in's own target breaks."""
    from animeme.synthesis import weights_for_lambdas

    synthetic_model = no_y_model
    segs = [Segment("SIL", 0.0, 0.2), Segment("K", 0.2, 0.4), Segment("Y", 0.4, 0.8),
            Segment("UW", 0.8, 1.0), Segment("SIL", 1.0, 1.2)]
    p = synthetic_model.params.replace(var_floor=0.0, closure_weight=0.0, av_lead_s=0.0, solve_rate=60.0)
    t = np.arange(72) / 60.0
    gap = (t > 0.44) & (t < 0.76)
    d4 = {}
    for k in (1.0, 1e12):
        W = weights_for_lambdas(synthetic_model.with_params(p.replace(missing_var=k)), segs, 60.0,
                                "cstv", [0.1], 72)[0]
        d4[k] = np.abs(np.diff(W[gap], 4, axis=0)).max() / np.abs(np.diff(W, 1, axis=0)).max()
    assert d4[1e12] < 1e-6 < 1e-3 < d4[1.0]


def _phone_corpus(phone_lists: list[list[str]]) -> Corpus:
    utts = []
    for i, names in enumerate(phone_lists):
        phones = [(p, 0.1 * k, 0.1 * (k + 1)) for k, p in enumerate(names)]
        utts.append(Utterance(f"u{i}", 25.0, np.zeros((3, 1)), phones, None))
    return Corpus("weights", ["c"], utts)


def test_phone_folds_hold_out_a_phone_whose_stand_in_does_not_look_alike() -> None:
    lists = [["SIL", "T", "AH", "SH", "SIL"]] * 30
    lists += [["SIL", "HH", "AH", "T", "SIL"]] * 3          # HH -> AH: a phone fold
    lists += [["SIL", "ZH", "AH", "SIL"]] * 3               # ZH -> SH looks alike: nothing to choose
    lists += [["SIL", "OW", "T", "SIL"]] * 12               # OW in 25 % of them: over the share
    folds = phone_folds(_phone_corpus(lists), 0.15, 4)
    assert [w for _, _, w in folds] == [["HH"]]
    fit, val, _ = folds[0]
    assert val == [30, 31, 32] and sorted(fit + val) == list(range(len(lists)))
    assert phone_folds(_phone_corpus(lists), 0.15, 0) == []


def test_the_missing_phone_parameters_round_trip_and_old_models_read_the_stand_in() -> None:
    p = Params(missing_var=256.0, missing_context="skip")
    assert Params.from_dict(p.to_dict()) == p
    old = {k: v for k, v in p.to_dict().items() if not k.startswith("missing")}
    assert Params.from_dict(old).missing_var == 1.0 and Params.from_dict(old).missing_context == "stand-in"
    with pytest.raises(InvalidInput, match="missing_context.*stand-in, skip"):
        Params(missing_context="neighbours")


def test_refit_additive_is_what_assemble_gives_at_that_ridge(synthetic_train) -> None:
    """The tuning's additive_ridge stage refits the additive level alone (``refit_additive``):
    its tables are those of a full re-assembly at the new ridge, and differ from the old ones."""
    from animeme.assemble import assemble, prepare, refit_additive

    prep = prepare(synthetic_train.subset(synthetic_train.ids[:60]))
    sub = list(range(0, 60, 2))
    p = Params(additive_ridge=10.0, av_lead_s=0.02, shrink=1.0)
    old = assemble(prep, p, subset=sub, label_maps={})
    full = assemble(prep, p.replace(additive_ridge=100.0), subset=sub, label_maps={})
    with pytest.raises(InvalidInput, match="additive_ridge shape the tables"):
        old.with_params(p.replace(additive_ridge=100.0))      # a table parameter: refused
    refit = refit_additive(prep, old, 100.0, sub)
    assert refit.params.additive_ridge == 100.0
    for name in ("intercept", "left", "right", "slopes"):
        a, b = getattr(full.inventories["phones"].additive, name), getattr(refit.inventories["phones"].additive, name)
        assert a.keys == b.keys
        np.testing.assert_allclose(b.coef, a.coef, rtol=1e-12, atol=1e-14)
        np.testing.assert_allclose(b.var, a.var, rtol=1e-12, atol=1e-14)
    assert not np.allclose(old.inventories["phones"].additive.left.coef, refit.inventories["phones"].additive.left.coef)
    assert refit.inventories["phones"].triphone is old.inventories["phones"].triphone


def test_the_text_path_leaves_a_missing_phone_to_synthesis_which_lets_the_neighbours_shape_it(no_y_model) -> None:
    """Text with a Y for a model without one: the timings keep Y (naming IY as its stand-in),
    so synthesis reports it per phone and missing_var changes the curves over its frames; had
    the text path put IY in already, synthesis could not tell and missing_var would do nothing."""
    from animeme.synthesis import synthesize
    from animeme_formats.text import text_to_segments

    res = text_to_segments("you", no_y_model, engine="cmudict")
    assert "Y" in [s.phoneme for s in res.segments]
    p = no_y_model.params.replace(closure_weight=0.0)
    one, huge = (synthesize(no_y_model.with_params(p.replace(missing_var=k)), res.segments, fps=60.0)
                 for k in (1.0, 4096.0))
    y = next(s for s in one.segments if s["phoneme"] == "Y")
    assert y["substituted"] == "IY"
    t = np.arange(len(one.weights)) / 60.0
    inside = (t >= y["start"]) & (t < y["end"])
    assert np.abs(huge.weights[inside] - one.weights[inside]).max() > 1e-3 * np.abs(one.weights).max()


def test_the_free_text_report_names_the_stand_ins_the_neighbours_shape(no_y_model) -> None:
    from animeme_formats.report import _shaped

    subs = {"ER": "R", "SH": "CH", "NG": "N"}
    text = _shaped(no_y_model.with_params(no_y_model.params.replace(missing_var=4096.0)), subs)
    assert text.startswith("; ER, NG (") and "SH" not in text and "x 4096" in text
    assert _shaped(no_y_model, subs) == ""          # missing_var 1: the stand-ins as they are
