"""Rhubarb 1.14's animation rules (animeme.rhubarb): each expected cue list below was worked
out by hand from Rhubarb's rule tables (animationRules.cpp, roughAnimation.cpp,
pauseAnimation.cpp), not computed by the code under test."""

import pytest

from animeme.rhubarb import closest, occurrence_label, pause_shape, rhubarb_cues, shape_sets, unit


def cues(phones):
    return [(shape, round(s, 2), round(e, 2)) for shape, s, e, _ in rhubarb_cues(phones)]


def test_plosive_occlusion_starts_before_the_phone_by_half_the_previous_clamped():
    # SIL 50 cs: occlusion clamp(25, 4, 12) = 12 cs, A from 38 cs to the B's start at 50;
    # the B itself ("any") is first A (closest to the A before), then the AA (D) anticipates
    # back over rules starting at most 20 cs before it: the B body (10 cs back) becomes D, the
    # occlusion (22 cs back) stays A.
    assert cues([("SIL", 0, 0.5), ("B", 0.5, 0.6), ("AA", 0.6, 0.85), ("SIL", 0.85, 1.5)]) == [
        ("X", 0, 0.38), ("A", 0.38, 0.5), ("D", 0.5, 0.85), ("X", 0.85, 1.5)]


@pytest.mark.parametrize("prev_cs, occlusion_cs", [(4, 4), (10, 5), (30, 12)])
def test_occlusion_clamped_to_4_and_12_cs(prev_cs, occlusion_cs):
    assert shape_sets("P", 10, prev_cs) == [(-occlusion_cs, 0, "A"), (0, 10, "ABCDEFGHX")]


def test_occlusion_of_t_and_k_are_their_own_sets():
    assert shape_sets("T", 8, 20) == [(-10, 0, "BF"), (0, 8, "BCDEFGH")]
    assert shape_sets("G", 8, 6) == [(-4, 0, "BCEFH"), (0, 8, "BCDEFGH")]


@pytest.mark.parametrize("phone, d, expected", [
    ("EY", 20, [(0, 12, "C"), (12, 20, "B")]),
    ("EY", 15, [(0, 9, "C"), (9, 15, "B")]),
    ("AY", 19, [(0, 11, "C"), (11, 19, "B")]),       # 19 * 0.6 = 11.4 -> 11 cs
    ("AY", 20, [(0, 12, "D"), (12, 20, "B")]),
    ("OW", 25, [(0, 15, "E"), (15, 25, "F")]),
    ("AW", 29, [(0, 17, "C"), (17, 29, "E")]),
    ("AW", 30, [(0, 18, "D"), (18, 30, "E")]),
    ("OY", 10, [(0, 6, "E"), (6, 10, "B")]),
])
def test_diphthongs_split_at_60_percent(phone, d, expected):
    assert shape_sets(phone, d, 10) == expected


@pytest.mark.parametrize("phone, d, shapes", [
    ("AH", 19, "C"), ("AH", 20, "D"), ("ER", 6, "BC"), ("ER", 7, "E"),
    ("L", 19, "BEFH"), ("L", 20, "H"), ("AO", 10, "E"), ("IY", 10, "B"), ("UW", 10, "F"),
    ("EH", 10, "C"), ("IH", 10, "B"), ("UH", 10, "F"), ("AE", 10, "C"), ("M", 10, "A"),
    ("N", 10, "BCFH"), ("NG", 10, "BCEF"), ("R", 10, "BEF"), ("Y", 10, "BCF"), ("W", 10, "F"),
    ("F", 10, "G"), ("V", 10, "G"), ("S", 10, "BF"), ("SH", 10, "BF"), ("JH", 10, "BF"),
    ("HH", 10, "ABCDEFGHX"),
])
def test_single_shape_sets_and_duration_thresholds(phone, d, shapes):
    assert shape_sets(phone, d, 10) == [(0, d, shapes)]


def test_sets_resolve_by_effort_from_the_previous_shape():
    assert closest("A", "BF") == "B"          # A: A X G B ...
    assert closest("F", "BCFH") == "F"
    assert closest("D", "BCEFH") == "C"       # D: D C H ...
    assert closest("E", "BEF") == "E"


def test_diphthong_split_in_context():
    # "say": S (BF) then EY 30 cs: C for 18 cs, B for 12 cs. S is 10 cs back from the EY:
    # anticipated as closest(C, BF) = B, whose basic shape differs from C: the walk stops there.
    assert cues([("SIL", 0, 0.2), ("S", 0.2, 0.3), ("EY", 0.3, 0.6), ("SIL", 0.6, 1.0)]) == [
        ("X", 0, 0.2), ("B", 0.2, 0.3), ("C", 0.3, 0.48), ("B", 0.48, 0.6), ("X", 0.6, 1.0)]


def test_short_pauses_hold_or_relax():
    assert pause_shape("D", "B", 11) == "D"          # < 12 cs: hold
    assert pause_shape("D", "B", 20) == "C"          # relax(D) = C
    assert pause_shape("D", "C", 20) == "B"          # relax(D) = C is the next: relax again
    assert pause_shape("D", "B", 36) == "X"          # > 35 cs: close
    # a 10 cs SP between two vowels holds the first vowel's shape (joined into one cue)
    assert cues([("SIL", 0, 0.3), ("AA", 0.3, 0.5), ("SP", 0.5, 0.6), ("IY", 0.6, 0.8),
                 ("SIL", 0.8, 1.2)]) == [
        ("X", 0, 0.3), ("D", 0.3, 0.6), ("B", 0.6, 0.8), ("X", 0.8, 1.2)]


def test_closure_cue_labels_keep_the_bilabial():
    out = rhubarb_cues([("SIL", 0, 0.5), ("M", 0.5, 0.6), ("AA", 0.6, 0.9), ("SIL", 0.9, 1.2)])
    assert [(c[0], c[3]) for c in out][:2] == [("X", ()), ("A", ("M",))]
    assert occurrence_label("A", ("M",)) == "M" and occurrence_label("B", ("S",)) == "rh:B"
    assert [unit(x) for x in ("P", "M", "rh:B", "rh:X")] == ["A", "A", "B", "X"]


def test_model_rhubarb_inventory_is_learned_from_rhubarb_cues(synthetic_model, synthetic_train):
    import numpy as np

    from animeme.rhubarb import RHUBARB_LABELS

    inv = synthetic_model.inventories["visemes:rhubarb"]
    a = [e - s for u in synthetic_train.utterances for shape, s, e, _ in rhubarb_cues(u.phones)
         if shape == "A"]
    bilabial = [e - s for u in synthetic_train.utterances for p, s, e in u.phones if p in "PBM"]
    row = inv.dur_keys.index("A")
    assert inv.dur_count[row] == len(a) != len(bilabial)
    assert np.isclose(inv.dur_mean[row], np.mean(a)) and not np.isclose(np.mean(a), np.mean(bilabial))
    assert "A" in inv.keyposes["phone"].keys          # closures still get their keypose
    assert synthetic_model.meta["rhubarb_labels"] == RHUBARB_LABELS


def test_a_model_with_phone_map_rhubarb_tables_still_loads_and_animates_cues(tmp_path, synthetic_test):
    """Models built before the rules hold phones relabelled by the map: still usable."""
    import numpy as np

    from animeme.assemble import assemble, prepare
    from animeme.synthesis import synthesize
    from animeme.visemes import RHUBARB
    from animeme_formats.timings import read_timings
    from model_store.format import load_model, save_model

    old = assemble(prepare(synthetic_test), label_maps={"visemes:rhubarb": RHUBARB.__getitem__})
    path = save_model(old, tmp_path / "old.h5")
    model = load_model(path)
    assert "rhubarb_labels" not in model.meta
    segs, inventory = read_timings(b"0.00\tX\n0.21\tA\n0.35\tC\n0.56\tE\n0.70\tB\n0.91\tX\n")
    Y = synthesize(model, segs, fps=30, inventory=inventory).values
    assert Y.shape[0] > 20 and np.isfinite(Y).all()


def test_viseme_cues_keep_their_biphone_under_a_model_that_chose_the_additive_level(synthetic_model):
    """A viseme inventory has no additive (or class) tables: under ``contexts = additive`` a
    cue triple the corpus never had must still fall back to its biphone, not to the bare shape."""
    from animeme.synthesis import synthesize

    model = synthetic_model.with_params(synthetic_model.params.replace(contexts="additive"))
    inv = model.inventories["visemes:rhubarb"]
    tri, bi = set(inv.triphone.keys), inv.biphone
    seen = [k for k, n in zip(bi.keys, bi.count) if n >= 2 and not k.startswith("X-")]
    shapes = sorted(set(inv.phone.keys) - {"X"})
    # a seen biphone (a, b) and a next shape c with "a-b+c" never seen
    a, b, c = next((k.split("-")[0], k.split("-")[1], c) for k in seen for c in shapes
                   if f"{k}+{c}" not in tri)
    cues = [("X", 0.0, 0.2), (a, 0.2, 0.3), (b, 0.3, 0.45), (c, 0.45, 0.6), ("X", 0.6, 0.8)]
    r = synthesize(model, cues, fps=60, inventory="visemes:rhubarb")
    assert r.segments[2]["phoneme"] == b
    assert r.segments[2]["context"] == "biphone"
