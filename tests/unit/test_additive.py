"""The additive context level (issue 11): phone intercept + left- and right-neighbour effects,
its storage, its use by synthesis, and the unseen-words validation inside the training part.

Planted effects are recovered from occurrences built by hand; the expected trajectories are
the planted sums, never values computed by the code under test.
"""

from __future__ import annotations

import h5py
import numpy as np
import pytest

from animeme.additive import fit_additive
from animeme.animemes import CONTEXTS
from animeme.tables import Flat, N_COEF
from animeme.corpus import Corpus, Utterance
from animeme.segments import Segment
from animeme.synthesis import synthesize
from animeme.folds import word_split

rng = np.random.default_rng(3)
N = 2
# planted: intercept of AA, effects of its left and right neighbours (coefficient space)
A = rng.normal(size=(N_COEF, N))
LEFT = {"B": rng.normal(size=(N_COEF, N)), "T": rng.normal(size=(N_COEF, N)),
        "K": rng.normal(size=(N_COEF, N))}
RIGHT = {"M": rng.normal(size=(N_COEF, N)), "S": rng.normal(size=(N_COEF, N)),
         "G": rng.normal(size=(N_COEF, N))}
# every left neighbour seen with two of the right ones; (K, M) never together
PAIRS = [("B", "M"), ("B", "S"), ("T", "S"), ("T", "G"), ("K", "G"), ("K", "S"), ("B", "G")]


def _occurrences(repeat: int = 3, noise: float = 0.0):
    prev, nxt, coef = [], [], []
    for a, c in PAIRS * repeat:
        prev.append(a)
        nxt.append(c)
        coef.append(A + LEFT[a] + RIGHT[c] + noise * rng.normal(size=(N_COEF, N)))
    return ["AA"] * len(prev), prev, nxt, np.array(coef)


def test_an_unseen_pair_of_seen_neighbours_gets_the_sum_of_their_effects() -> None:
    add = fit_additive(*_occurrences(), ridge=1e-9)
    row = add.predict([("K", "AA", "M")])             # K-AA+M never occurred
    np.testing.assert_allclose(row.coef[0], A + LEFT["K"] + RIGHT["M"], atol=1e-5)
    assert row.keys == ("K-AA+M",) and row.count[0] == len(PAIRS) * 3
    np.testing.assert_allclose(row.var[0], 0.0, atol=1e-12)     # the planted model is exact


def test_a_neighbour_never_seen_borrows_its_class_and_a_new_class_adds_nothing() -> None:
    add = fit_additive(*_occurrences(), ridge=1e-9)
    # D (alveolar, like T) never preceded AA: it gets the class effect, which the ridge gives
    # all of T's effect to be shared with T itself; so D's prediction lies between none and T's
    d = add.predict([("D", "AA", "S")]).coef[0]
    t = add.predict([("T", "AA", "S")]).coef[0]
    np.testing.assert_allclose(t, A + LEFT["T"] + RIGHT["S"], atol=1e-5)
    none = add.predict([("W", "AA", "S")]).coef[0]     # rounded: no left neighbour of that class
    share = np.sum((d - none) * (t - none)) / np.sum((t - none) ** 2)
    assert 0.2 < share < 0.8
    np.testing.assert_allclose(add.predict([("SIL", "AA", "SIL")]).coef[0],
                               add.intercept.coef[0], atol=1e-12)     # no effect at all: intercept


def test_a_large_ridge_leaves_the_phone_mean() -> None:
    ph, prev, nxt, coef = _occurrences(noise=0.1)
    add = fit_additive(ph, prev, nxt, coef, ridge=1e9)
    np.testing.assert_allclose(add.predict([("B", "AA", "M")]).coef[0], coef.mean(axis=0), atol=1e-5)


def test_neighbour_pose_slopes_are_recovered_and_move_a_never_seen_neighbour() -> None:
    """Plant ``coef = a_ph + S_l P(prev) + S_r P(next)`` over three phones and eight neighbours
    (random poses); the slopes are shared, so a neighbour never seen next to a phone (but next
    to another) still gets its pose's effect."""
    units = [f"X{k}" for k in range(8)]
    pose = {u: rng.normal(size=N) for u in units}
    a = {ph: rng.normal(size=(N_COEF, N)) for ph in ("AA", "IY", "UW")}
    S = rng.normal(size=(2 * N, N_COEF, N))
    ph, prev, nxt, coef = [], [], [], []
    for i in range(300):
        p = ("AA", "IY", "UW")[i % 3]
        left = units[rng.integers(0, 7) if p != "AA" else rng.integers(0, 4)]   # AA never after X4..X7
        right = units[rng.integers(0, 8)]
        z = np.concatenate([pose[left], pose[right]])
        ph.append(p), prev.append(left), nxt.append(right)
        coef.append(a[p] + np.einsum("j,jkd->kd", z, S))
    add = fit_additive(ph, prev, nxt, np.array(coef), ridge=1e9, pose=pose)
    flat = Flat(tuple(units), np.ones(8, dtype=np.int64), np.array([pose[u] for u in units]), np.zeros((8, N)))
    got = add.predict([("X6", "AA", "X1")], flat).coef[0]
    want = a["AA"] + np.einsum("j,jkd->kd", np.concatenate([pose["X6"], pose["X1"]]), S)
    np.testing.assert_allclose(got, want, rtol=0, atol=0.02 * np.abs(want).max())


def test_the_phones_beyond_the_neighbours_get_slopes_of_their_own() -> None:
    """Plant ``coef = a_ph + S [P(prev), P(next), P(prev2), P(next2)]``: with the outer phones
    the fit recovers all four slopes and predicts a new five-phone context; without them (the
    tables before issue 11f) the slopes have the two neighbours' rows only and ``predict``
    reads no outer phone."""
    units = [f"X{k}" for k in range(8)]
    pose = {u: rng.normal(size=N) for u in units}
    a = {ph: rng.normal(size=(N_COEF, N)) for ph in ("AA", "IY", "UW")}
    S = rng.normal(size=(4 * N, N_COEF, N))
    ph, sides, coef = [], ([], [], [], []), []
    for i in range(400):
        p = ("AA", "IY", "UW")[i % 3]
        ctx = [units[k] for k in rng.integers(0, 8, size=4)]        # prev, next, prev2, next2
        for lst, u in zip(sides, ctx):
            lst.append(u)
        ph.append(p)
        coef.append(a[p] + np.einsum("j,jkd->kd", np.concatenate([pose[u] for u in ctx]), S))
    prev, nxt, prev2, next2 = sides
    add = fit_additive(ph, prev, nxt, np.array(coef), ridge=1e9, pose=pose, outer=(prev2, next2))
    assert add.slopes.keys[-1] == f"right2:{N - 1}" and len(add.slopes.keys) == 4 * N
    flat = Flat(tuple(units), np.ones(8, dtype=np.int64), np.array([pose[u] for u in units]), np.zeros((8, N)))
    got = add.predict([("X6", "AA", "X1")], flat, [("X3", "X7")]).coef[0]
    want = a["AA"] + np.einsum("j,jkd->kd", np.concatenate([pose[u] for u in ("X6", "X1", "X3", "X7")]), S)
    np.testing.assert_allclose(got, want, rtol=0, atol=0.005 * np.abs(want).max())   # POSE_RIDGE's bias
    old = fit_additive(ph, prev, nxt, np.array(coef), ridge=1e9, pose=pose)
    assert len(old.slopes.keys) == 2 * N
    np.testing.assert_array_equal(old.predict([("X6", "AA", "X1")], flat, [("X3", "X7")]).coef,
                                  old.predict([("X6", "AA", "X1")], flat, [("X0", "X2")]).coef)


def test_each_occurrence_weighs_its_duration() -> None:
    """A phone's intercept (a huge ridge: no neighbour effect) is its occurrences' mean weighted
    by their durations, and the left-out V the duration-weighted squared deviation."""
    ph, prev, nxt, coef = _occurrences(noise=1.0)
    dur = rng.uniform(0.03, 0.3, size=len(ph))
    add = fit_additive(ph, prev, nxt, coef, ridge=1e12, duration=dur)
    want = np.einsum("n,nkd->kd", dur, coef) / dur.sum()
    np.testing.assert_allclose(add.intercept.coef[0], want, atol=1e-6)
    assert not np.allclose(add.intercept.coef[0], coef.mean(axis=0), atol=1e-3)
    np.testing.assert_allclose(fit_additive(ph, prev, nxt, coef, ridge=1e12).intercept.coef[0],
                               coef.mean(axis=0), atol=1e-6)


def test_synthesis_names_the_additive_level_and_follows_its_target(synthetic_model) -> None:
    inv = synthetic_model.inventories["phones"]
    tri = inv.triphone.index()
    units = [u for u in inv.units if u not in ("SIL", "SP")]
    ctx = next((a, b, c) for a in units for b in units for c in units
               if f"{a}-{b}+{c}" not in tri)
    outer = (units[0], units[1])                   # the phones beyond the neighbours
    segs = [Segment(p, 0.5 * i, 0.5 * (i + 1)) for i, p in enumerate((outer[0],) + ctx + (outer[1],))]
    p = synthetic_model.params.replace(lam={"cstv": 0.0}, closure_weight=0.0, av_lead_s=0.0,
                                       contexts="additive")
    m = synthetic_model.with_params(p)
    r = synthesize(m, segs, fps=60)
    assert r.segments[2]["context"] == "additive"
    assert synthesize(m.with_params(p.replace(contexts="paper")), segs, fps=60).segments[2]["context"] != "additive"
    # the target: intercept + the stored effects of the two neighbours (and of their classes)
    from animeme.phones import phone_class
    add = inv.additive
    row = add.intercept.index()[ctx[1]]
    coef = add.intercept.coef[row].copy()
    fx = inv.flat.index()
    sx = add.slopes.index()
    # the neighbours' poses, and those of the phones beyond them
    for side, nb in (("left", ctx[0]), ("right", ctx[2]), ("left2", outer[0]), ("right2", outer[1]),
                     ("left3", "SIL"), ("right3", "SIL")):      # three beyond: the edges' silence
        for j, p_j in enumerate(inv.flat.mean[fx[nb]]):
            coef += add.slopes.coef[sx[f"{side}:{j}"]] * p_j
    for table, keys in ((add.left, (f"{ctx[0]}-{ctx[1]}", f"{phone_class(ctx[0])}-{ctx[1]}")),
                        (add.right, (f"{ctx[1]}+{ctx[2]}", f"{ctx[1]}+{phone_class(ctx[2])}"))):
        for k in keys:
            if k in table.index():
                coef += table.coef[table.index()[k]]
    sel = np.flatnonzero((r.times > 1.05) & (r.times < 1.45))
    tau = (r.times[sel] - 1.0) / 0.5
    mu = np.stack([np.polynomial.polynomial.polyval(tau, coef[:, d]) for d in range(coef.shape[1])], axis=1)
    np.testing.assert_allclose(r.weights[sel], np.clip(mu, m.lower, m.upper), atol=1e-6)


def test_the_additive_tables_are_saved_and_a_file_without_them_loads(synthetic_model, tmp_path) -> None:
    from model_store.format import load_model, save_model

    m = synthetic_model.with_params(synthetic_model.params.replace(contexts="additive"))
    back = load_model(save_model(m, tmp_path / "m.h5"))
    for part in ("intercept", "left", "right", "slopes"):
        a, b = getattr(m.inventories["phones"].additive, part), getattr(back.inventories["phones"].additive, part)
        assert a.keys == b.keys and np.array_equal(a.count, b.count)
        np.testing.assert_allclose(a.coef, b.coef, rtol=1e-6, atol=1e-6)
    from animeme.errors import ModelFormatError

    with h5py.File(tmp_path / "m.h5", "a") as f:
        del f["inventories/phones/addl"]
    with pytest.raises(ModelFormatError, match="addl"):
        load_model(tmp_path / "m.h5")
    with h5py.File(tmp_path / "m.h5", "a") as f:
        for grp in ("add", "addr", "adds"):
            del f[f"inventories/phones/{grp}"]
    old = load_model(tmp_path / "m.h5")
    assert old.inventories["phones"].additive is None
    segs = [Segment("B", 0.0, 0.2), Segment("AA", 0.2, 0.5)]
    assert synthesize(old, segs).segments[1]["context"] in CONTEXTS["additive"]


def _corpus(transcripts: list[str]) -> Corpus:
    utts = [Utterance(f"u{i}", 25.0, np.zeros((3, 1)), [("SIL", 0.0, 0.1)], t) for i, t in enumerate(transcripts)]
    return Corpus("weights", ["c"], utts)


def test_word_split_holds_out_whole_words_within_the_share() -> None:
    words = [f"w{k}" for k in range(12)]
    transcripts = [f"common {words[i % 12]} {words[(i * 5) % 12]}" for i in range(60)]
    fit, val, held = word_split(_corpus(transcripts), 0.2)
    assert 0 < len(val) <= 12 and "common" not in held
    assert sorted(fit + val) == list(range(60))
    for i in val:
        assert set(transcripts[i].split()) & set(held)
    for i in fit:
        assert not set(transcripts[i].split()) & set(held)
    assert word_split(_corpus(transcripts), 0.2) == (fit, val, held)      # deterministic
    assert word_split(_corpus(["a"] * 5), 0.2) == ([], [], [])             # no word fits the share


def test_additive_var_scales_the_variance_of_built_targets_only(synthetic_model) -> None:
    """Eq. 2's data weight a = D / V: multiplying the additive level's V by 4 quarters a on
    that phone's frames and leaves the others (no variance floor, no keypose)."""
    from animeme.synthesis import _plan

    inv = synthetic_model.inventories["phones"]
    tri = inv.triphone.index()
    units = [u for u in inv.units if u not in ("SIL", "SP")]
    ctx = next((a, b, c) for a in units for b in units for c in units if f"{a}-{b}+{c}" not in tri)
    segs = [Segment(p, 0.5 * i, 0.5 * (i + 1)) for i, p in enumerate(ctx)]
    p = synthetic_model.params.replace(var_floor=0.0, closure_weight=0.0, av_lead_s=0.0, contexts="additive")
    one = _plan(synthetic_model.with_params(p), segs, 60.0, "cstv", "phones", None)
    four = _plan(synthetic_model.with_params(p.replace(additive_var=4.0)), segs, 60.0, "cstv", "phones", None)
    assert one.choice.levels[1] == "additive"
    mid = (one.t > 0.52) & (one.t < 0.98)
    np.testing.assert_allclose(four.a[mid], one.a[mid] / 4.0, rtol=1e-12)
    np.testing.assert_allclose(four.b[mid], one.b[mid] / 4.0, rtol=1e-12)
    for i, level in enumerate(one.choice.levels):  # a phone whose triphone was seen: unchanged
        if level != "additive":
            inside = (one.t > 0.5 * i + 0.02) & (one.t < 0.5 * (i + 1) - 0.02)
            np.testing.assert_allclose(four.a[inside], one.a[inside], rtol=1e-12)


def test_a_constant_pose_dimension_gets_no_slope() -> None:
    """A weights corpus may have a channel that never moves: the slopes stay finite (0 there)."""
    pose = {u: np.array([rng.normal(), 0.0]) for u in ("B", "T", "K", "M", "S", "G")}
    add = fit_additive(*_occurrences(), ridge=1.0, pose=pose)
    assert np.all(np.isfinite(add.slopes.coef))
    np.testing.assert_allclose(add.slopes.coef[[1, 3]], 0.0, atol=1e-9)     # rows left:1, right:1


def test_unseen_score_is_the_largest_lip_error_on_unseen_triphone_frames_only(synthetic_model) -> None:
    """The generalising stages' word-validation score counts only the frames of phones whose
    triphone the tables never had, as the largest lip-point error (the issue-11 target)."""
    from types import SimpleNamespace

    from animeme.synthesis import weights_for_lambdas
    from animeme.tuning import _unseen_score

    m = synthetic_model
    inv = m.inventories["phones"]
    tri = inv.triphone.index()
    units = [u for u in inv.units if u not in ("SIL", "SP")]
    ctx = next((a, b, c) for a in units for b in units for c in units if f"{a}-{b}+{c}" not in tri)
    seen = next(k for k in tri if "SIL" not in k and "SP" not in k)          # a seen triphone
    a, rest = seen.split("-")
    b, c = rest.split("+")
    phones = [("SIL", 0.0, 0.4), (a, 0.4, 0.6), (b, 0.6, 0.8), (c, 0.8, 1.0), ("SIL", 1.0, 1.2),
              (ctx[0], 1.2, 1.4), (ctx[1], 1.4, 1.8), (ctx[2], 1.8, 2.0), ("SIL", 2.0, 2.4)]
    fps, n = 25.0, 60
    utt = SimpleNamespace(phones=phones, fps=fps, n_frames=n)
    W = weights_for_lambdas(m, phones, fps, "cstv", [0.1], n)[0]
    t = np.arange(n) / fps
    own = (t >= 1.4) & (t < 1.8)                       # the unseen triphone's phone
    unseen_tri = np.zeros(n, dtype=bool)
    ph = ["SIL"] + [p for p, _, _ in phones] + ["SIL"]        # the edges see silence
    for k, (_, s, e) in enumerate(phones):
        if f"{ph[k]}-{ph[k + 1]}+{ph[k + 2]}" not in tri:
            unseen_tri |= (t >= s) & (t < e)
    assert own.any() and not unseen_tri[(t >= 0.6) & (t < 0.8)].any()
    delta = np.zeros(m.n_basis)
    delta[0] = 0.3
    truth = W.copy()
    truth[unseen_tri] += delta
    truth[~unseen_tri] += 5.0 * rng.normal(size=(int((~unseen_tri).sum()), m.n_basis))   # ignored
    prep = SimpleNamespace(corpus=SimpleNamespace(utterances=[utt]), W=[truth])
    lips = m.meta["lip_points"]
    B = m.B.reshape(m.n_basis, -1, 3)[:, lips]
    expected = np.linalg.norm(np.einsum("n,npc->pc", delta, B), axis=1).max()
    assert _unseen_score(m, prep, [0], 0.1) == pytest.approx(expected, rel=1e-9)
    empty = SimpleNamespace(corpus=SimpleNamespace(utterances=[SimpleNamespace(phones=[], fps=fps, n_frames=n)]),
                            W=[truth])
    assert _unseen_score(m, empty, [0], 0.1) is None


def test_a_generalising_choice_is_the_median_over_folds_not_the_sum() -> None:
    """A candidate better on two folds of three wins though the third fold's loss is larger
    than both gains; a candidate that costs the random part more than the slack never wins."""
    from animeme.tuning import GENERALISE_SLACK, _pick_generalising

    rows = [{"err": 1.0, "word_unseen": [2.0, 2.0, 2.0]},
            {"err": 1.0, "word_unseen": [1.9, 1.9, 2.6]},      # sum 6.4 > 6.0, median 0.95
            {"err": 1.0, "word_unseen": [2.1, 1.95, 1.95]}]    # median 0.975
    assert _pick_generalising(rows) == 1
    assert rows[1]["word_rel"] == pytest.approx(0.95)
    rows[1]["err"] = GENERALISE_SLACK * 1.01                   # seen contexts pay for it
    assert _pick_generalising(rows) == 2


def test_additive_blend_moves_the_built_target_toward_the_paper_rule(synthetic_model) -> None:
    """additive_blend w: the additive phone's target is w * built + (1 - w) * the paper rule's
    (biphone/phone) target; w = 1 is the built target alone, and a stored model without the
    parameter reads w = 1."""
    from animeme.params import Params

    inv = synthetic_model.inventories["phones"]
    tri = inv.triphone.index()
    units = [u for u in inv.units if u not in ("SIL", "SP")]
    ctx = next((a, b, c) for a in units for b in units for c in units if f"{a}-{b}+{c}" not in tri)
    outer = (units[0], units[1])                   # the phones beyond the neighbours
    segs = [Segment(p, 0.5 * i, 0.5 * (i + 1)) for i, p in enumerate((outer[0],) + ctx + (outer[1],))]
    p = synthetic_model.params.replace(lam={"cstv": 0.0}, closure_weight=0.0, av_lead_s=0.0,
                                       contexts="additive")
    m = synthetic_model.with_params(p)
    built = synthesize(m, segs, fps=60)
    paper = synthesize(m.with_params(p.replace(contexts="paper")), segs, fps=60)
    half = synthesize(m.with_params(p.replace(additive_blend=0.25)), segs, fps=60)
    assert half.segments[1]["context"] == "additive"
    sel = (built.times > 0.55) & (built.times < 0.95)
    inside = lambda W: (W > m.lower + 1e-9) & (W < m.upper - 1e-9)          # noqa: E731
    ok = sel[:, None] & inside(built.weights) & inside(paper.weights)
    assert ok.sum() > 10 and np.abs(built.weights - paper.weights)[ok].max() > 1e-3
    expected = 0.25 * built.weights + 0.75 * paper.weights
    np.testing.assert_allclose(half.weights[ok], np.clip(expected, m.lower, m.upper)[ok], atol=1e-6)
    d = p.to_dict()
    d.pop("additive_blend")
    assert Params.from_dict(d).additive_blend == 1.0


def test_the_build_weighs_occurrences_by_duration_and_reads_the_outer_phones(synthetic_train) -> None:
    """``additive_from`` (what ``assemble`` and the tuning's refit call) is ``fit_additive``
    with the occurrences' durations and their phones beyond the neighbours."""
    from animeme.additive import additive_from
    from animeme.animemes import collect_occurrences

    utts = synthetic_train.utterances[:40]
    rng_w = np.random.default_rng(0)
    W = [rng_w.normal(size=(u.n_frames, 3)) for u in utts]
    occ = collect_occurrences(W, [u.fps for u in utts], [u.phones for u in utts])
    names = [p[0] for p in utts[0].phones]
    prev2, next2, prev3, next3 = occ.beyond                     # OUTER_DEPTH 2
    assert prev2[:3] == ["SIL", "SIL", names[0]] and next2[:2] == names[2:4]
    assert prev3[:4] == ["SIL", "SIL", "SIL", names[0]] and next3[:2] == names[3:5]
    pose = {u: rng_w.normal(size=3) for u in set(occ.phone) | {"SIL"}}
    got = additive_from(occ, 10.0, pose)
    plain = fit_additive(occ.phone, occ.prev, occ.next, occ.coef, 10.0, pose, outer=occ.beyond)
    want = fit_additive(occ.phone, occ.prev, occ.next, occ.coef, 10.0, pose, np.array(occ.duration),
                        occ.beyond)
    np.testing.assert_array_equal(got.intercept.coef, want.intercept.coef)
    np.testing.assert_array_equal(got.slopes.coef, want.slopes.coef)
    assert len(got.slopes.keys) == 6 * 3 and got.slopes.keys[-1] == "right3:2"
    assert not np.allclose(got.intercept.coef, plain.intercept.coef)
