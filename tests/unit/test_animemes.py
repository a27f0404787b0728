"""Animeme sampling and quintic fitting: planted coefficients are recovered."""

import numpy as np
import pytest

from animeme.animemes import build_inventory, collect_occurrences, fit_quintics, sample_trajectory
from animeme.tables import N_SAMPLES, powers


def test_planted_quintic_recovered_at_high_rate():
    """Frames follow a planted quintic over the phone (extended smoothly beyond it)."""
    rng = np.random.default_rng(3)
    fps, s, e = 1000.0, 0.3, 0.42
    phones = [("SIL", 0.0, s), ("B", s, e), ("SIL", e, 1.0)]
    coef = rng.normal(size=(6, 2)) * 0.3
    t = np.arange(1001) / fps
    W = powers((t - s) / (e - s)) @ coef
    got = fit_quintics(sample_trajectory(W, fps, phones))[1]
    np.testing.assert_allclose(got, coef, atol=1e-3)


def test_low_frame_rate_two_frame_phone_still_sampled():
    """A phone of two frames at 25 fps yields M samples, never a fit to 2 points."""
    phones = [("SIL", 0.0, 0.04), ("P", 0.04, 0.08), ("SIL", 0.08, 0.2)]
    W = np.linspace(0, 1, 6)[:, None]            # linear ramp: interpolation is exact
    S = sample_trajectory(W, 25.0, phones)
    assert S.shape == (3, N_SAMPLES, 1)
    c = fit_quintics(S)[1, :, 0]
    np.testing.assert_allclose(c, [0.2, 0.2, 0, 0, 0, 0], atol=1e-9)


def test_lead_reads_earlier_frames():
    W = np.arange(11.0)[:, None]                 # value = frame index, fps 10 -> value = 10 t
    S = sample_trajectory(W, 10.0, [("AA", 0.5, 0.9)], lead_s=0.2)
    np.testing.assert_allclose(S[0, [0, -1], 0], [3.0, 7.0])


def test_context_tables_counts_means_and_variance():
    phones = [[("SIL", 0, .2), ("B", .2, .3), ("AA", .3, .5), ("SIL", .5, .7)]] * 3 + \
             [[("SIL", 0, .2), ("M", .2, .3), ("AA", .3, .5), ("SIL", .5, .7)]]
    rng = np.random.default_rng(0)
    Ws = [rng.normal(size=(71, 2)) for _ in phones]
    occ = collect_occurrences(Ws, [100.0] * 4, phones)
    inv = build_inventory(occ)
    tri = dict(zip(inv.triphone.keys, inv.triphone.count))
    assert tri["B-AA+SIL"] == 3 and tri["M-AA+SIL"] == 1 and tri["SIL-B+AA"] == 3
    bi = dict(zip(inv.biphone.keys, inv.biphone.count))
    assert bi["B-AA"] == 3 and bi["AA-SIL"] == 4 and bi["SIL-B"] == 3
    uni = inv.phone.index()
    assert inv.phone.count[uni["AA"]] == 4
    # the AA mean coefficient is the mean over its 4 occurrences
    aa = [i for i, p in enumerate(occ.phone) if p == "AA"]
    np.testing.assert_allclose(inv.phone.coef[uni["AA"]], occ.coef[aa].mean(axis=0))
    # single occurrences have zero variance (the synthesis floors it), groups do not
    assert np.all(inv.triphone.var[inv.triphone.index()["M-AA+SIL"]] == 0)
    assert np.all(inv.phone.var[uni["AA"]] > 0)
    # durations
    d = dict(zip(inv.dur_keys, inv.dur_mean))
    assert d["AA"] == pytest.approx(0.2)


def test_label_map_groups_visemes():
    phones = [[("SIL", 0, .2), ("B", .2, .3), ("AA", .3, .5), ("SIL", .5, .7)],
              [("SIL", 0, .2), ("M", .2, .3), ("AA", .3, .5), ("SIL", .5, .7)]]
    occ = collect_occurrences([np.zeros((71, 1))] * 2, [100.0] * 2, phones)
    inv = build_inventory(occ, lambda p: "PP" if p in ("B", "M", "P") else p)
    assert dict(zip(inv.triphone.keys, inv.triphone.count))["SIL-PP+AA"] == 2


def test_shrinkage_pulls_sparse_contexts_to_their_parent():
    from animeme.animemes import shrink_inventory
    from animeme.tables import Level
    phones = [[("SIL", 0, .2), ("B", .2, .3), ("AA", .3, .5), ("SIL", .5, .7)]] * 2 + \
             [[("SIL", 0, .2), ("M", .2, .3), ("AA", .3, .5), ("SIL", .5, .7)]] * 4
    rng = np.random.default_rng(1)
    occ = collect_occurrences([rng.normal(size=(71, 2)) for _ in phones], [100.0] * 6, phones)
    inv = build_inventory(occ)
    s = shrink_inventory(inv, 2.0)
    bi, sbi, uni = inv.biphone.index(), s.biphone.index(), inv.phone.index()
    n = 2.0                                                        # B-AA occurs twice
    expect = (n * inv.biphone.coef[bi["B-AA"]] + 2.0 * inv.phone.coef[uni["AA"]]) / (n + 2.0)
    np.testing.assert_allclose(s.biphone.coef[sbi["B-AA"]], expect)
    v = ((n - 1) * inv.biphone.var[bi["B-AA"]] + 2.0 * inv.phone.var[uni["AA"]]) / (n - 1 + 2.0)
    np.testing.assert_allclose(s.biphone.var[sbi["B-AA"]], v)
    tri = s.triphone.index()["B-AA+SIL"]                              # toward the shrunk biphone
    np.testing.assert_allclose(s.triphone.coef[tri], (2 * inv.triphone.coef[inv.triphone.index()["B-AA+SIL"]]
                                                 + 2 * s.biphone.coef[sbi["B-AA"]]) / 4)
    assert shrink_inventory(inv, 0.0) is inv                      # kappa 0 is the paper
    assert isinstance(s.triphone, Level) and tuple(s.triphone.count) == tuple(inv.triphone.count)


def test_closure_keypose_is_the_tightest_frame_near_the_bilabial():
    from animeme.keyposes import closure_keyposes
    W = np.arange(20.0)[:, None] * np.array([[1.0, -1.0]])
    aperture = np.full(20, 5.0)
    aperture[9] = 0.2                                            # closure at frame 9 = 0.09 s
    phones = [("SIL", 0.0, 0.08), ("B", 0.08, 0.12), ("AA", 0.12, 0.2)]
    pose, tau = closure_keyposes(W, 100.0, phones, aperture)
    np.testing.assert_allclose(pose[1], [9.0, -9.0])
    assert tau[1] == pytest.approx(0.25)
    assert np.isnan(tau[0]) and np.isnan(tau[2])
    # lips that never close below the threshold give no keypose
    assert np.isnan(closure_keyposes(W, 100.0, phones, aperture, closed_below=0.1)[1][1])
    occ = collect_occurrences([W], [100.0], [phones], apertures=[aperture])
    inv = build_inventory(occ)
    assert inv.keyposes["phone"].keys == ("B",)
    assert inv.keyposes["triphone"].keys == ("SIL-B+AA",)
