"""Driving avatars (issue 12): rest, speech channels, blinks, visemes, intensity.

The face model is the SYNTHETIC virtual speaker with an upper face as a tracker reads it
(``synthetic_corpus(face=True)``: blinking eyelids resting at 0.25, an eye-look channel that
follows the jaw, a noisy brow); the real model's figures are in tests/unit/test_avatar_grid.py.
"""

from __future__ import annotations

import numpy as np
import pytest

from animeme.assemble import build_untuned
from animeme.avatar import BlinkStats, blink_curve, blink_times, measure_blinks
from animeme.drive import drive
from animeme.errors import InvalidInput
from animeme.synthesis import synthesize
from animeme.visemes import OCULUS_VISEMES
from model_store.synthetic import FACE_BLINK_HZ, FACE_BLINK_S, FACE_CHANNELS, synthetic_corpus

MOUTH = ["jawOpen", "mouthFunnel", "mouthPucker", "mouthSmileLeft", "mouthSmileRight",
         "mouthClose", "mouthPressLeft", "mouthUpperUpLeft"]


@pytest.fixture(scope="module")
def face_model(synthetic_face_model):
    return synthetic_face_model


@pytest.fixture(scope="module")
def sentence():
    return synthetic_corpus(1, seed=22, kind="weights", face=True).utterances[0].phones


def _long_phones(seconds: float) -> list[tuple[str, float, float]]:
    """Virtual-speaker sentences one after another, ``seconds`` long."""
    out, t0 = [], 0.0
    for u in synthetic_corpus(int(seconds) // 2 + 10, seed=23, kind="weights").utterances:
        out += [(p, s + t0, e + t0) for p, s, e in u.phones]
        t0 = out[-1][2]
        if t0 >= seconds:
            break
    return out


def _col(syn, name: str) -> np.ndarray:
    return syn.values[:, list(syn.channels).index(name)]


# ------------------------------------------------------------------------------ learning


def test_measure_blinks_recovers_planted_blinks() -> None:
    fps, rng = 30.0, np.random.default_rng(0)
    tracks, phones, planted_in_pause = [], [], 0
    for k in range(12):
        t = np.arange(int(6 * fps)) / fps
        peaks = (1.0 + 0.1 * k, 4.0)                         # the second one in a pause
        lid = sum(np.exp(-0.5 * ((t - c) / (0.2 / 2.355)) ** 2) for c in peaks)
        tracks.append(0.3 + 0.6 * lid + rng.normal(0, 0.01, t.size))
        phones.append([("SIL", 0.0, 0.5), ("AA", 0.5, 3.8), ("SP", 3.8, 4.3), ("AA", 4.3, 5.5),
                       ("SIL", 5.5, 6.0)])
        planted_in_pause += 1
    stats = measure_blinks(tracks, [fps] * 12, phones)
    assert stats.n_blinks == 24 and stats.seconds == pytest.approx(72.0)
    assert stats.rate_hz == pytest.approx(24 / 72)
    assert abs(stats.dur_median_s - 0.2) <= 1 / fps            # the half-height width
    assert stats.pause_share == pytest.approx(planted_in_pause / 24)
    assert measure_blinks([np.full(60, 0.3)], [fps], [[("SIL", 0, 2)]]) is None


def test_speech_channels_are_chosen_from_held_out_data(face_model) -> None:
    av = face_model.avatar
    speech = dict(zip(face_model.channels, av.speech))
    r2 = dict(zip(face_model.channels, av.explained))
    assert all(speech[c] for c in MOUTH) and all(r2[c] > 0.5 for c in MOUTH)
    # the tracker's eye-look follows the jaw, so phones "explain" it; it is still not driven
    assert r2["eyeLookDownLeft"] > av.threshold and not speech["eyeLookDownLeft"]
    assert r2["browInnerUp"] < av.threshold and not speech["browInnerUp"]
    reasons = dict(zip(face_model.channels, av.reasons(face_model.channels)))
    assert reasons["eyeBlinkLeft"] == "upper face: rest + blinks"
    assert reasons["jawOpen"].startswith("speech (held-out R^2")


def test_blink_statistics_are_the_capture_speakers(face_model) -> None:
    b = face_model.avatar.blinks
    assert b.rate_hz == pytest.approx(FACE_BLINK_HZ, rel=0.2)
    assert b.rate_lo < b.rate_hz < b.rate_hi
    assert b.dur_median_s == pytest.approx(FACE_BLINK_S, abs=0.03)


# ------------------------------------------------------------------------------ output


def test_rest_is_the_avatars_neutral_and_the_upper_face_is_still(face_model, sentence) -> None:
    syn = synthesize(face_model, sentence, fps=60)
    raw_rest = syn.values[syn.times < 0.08]
    assert raw_rest[:, list(face_model.channels).index("eyeBlinkLeft")].min() > 0.2   # speaker's
    out = drive(syn, blinks=False)
    assert out.channels == face_model.channels
    assert out.values[out.times < 0.08].max() <= 0.05
    upper = [list(out.channels).index(c) for c in FACE_CHANNELS]
    assert np.all(out.values[:, upper] == 0.0)
    jaw = _col(out, "jawOpen")
    assert jaw.max() - jaw.min() > 0.3                      # the mouth still speaks


def test_blinks_are_seeded_full_and_at_the_speakers_rate(face_model) -> None:
    phones = _long_phones(300.0)
    syn = synthesize(face_model, phones, fps=25)
    a, b = drive(syn, seed=7, blink_rate="speaker"), drive(syn, seed=7, blink_rate="speaker")
    assert np.array_equal(a.values, b.values) and a.extras["blinks"] == b.extras["blinks"]
    c = drive(syn, seed=8, blink_rate="speaker")
    assert c.extras["blinks"] != a.extras["blinks"]
    stats = face_model.avatar.blinks
    n = len(a.extras["blinks"])
    assert stats.rate_lo <= n / syn.duration <= stats.rate_hi, (n, syn.duration, stats)
    lid = _col(a, "eyeBlinkLeft")
    assert np.array_equal(lid, _col(a, "eyeBlinkRight"))
    for blink in a.extras["blinks"]:                        # every blink closes the eye
        near = np.abs(syn.times - blink["time"]) <= blink["width"]
        assert lid[near].max() >= 0.8
    runs = np.count_nonzero(np.diff(np.r_[0, (lid >= 0.8).astype(int), 0]) == 1)
    assert runs == n


def test_blinks_prefer_pauses(face_model) -> None:
    phones = _long_phones(300.0)
    syn = synthesize(face_model, phones, fps=60)
    placed = drive(syn, seed=3).extras["blinks"]
    pauses = [(s["start"], s["end"]) for s in syn.segments if s["phoneme"] in ("SIL", "SP")]
    in_pause = np.mean([any(s <= b["time"] <= e for s, e in pauses) for b in placed])
    pause_time = sum(e - s for s, e in pauses) / syn.duration
    assert in_pause > pause_time + 0.2


@pytest.mark.parametrize("fps", [24.0, 25.0, 30.0, 60.0])
def test_every_blink_reaches_one_at_any_frame_rate(fps) -> None:
    t = np.arange(int(4 * fps)) / fps
    blinks = [(0.5 + 0.013 * k, 0.12) for k in range(0, 300, 100)]
    stats = BlinkStats(0.3, 0.2, 0.4, 0.15, 0.2, 0.5, 10, 30.0)
    for c, w in blinks:
        lid = blink_curve(t, [(c, w)], fps)
        assert lid.max() == 1.0 and lid.min() == 0.0
        assert 0.8 * w <= np.count_nonzero(lid > 0.5) / fps <= w + 2 / fps
    assert blink_times(stats, 4.0, [], seed=1) == blink_times(stats, 4.0, [], seed=1)


def test_intensity_scales_the_speech_channels(face_model, sentence) -> None:
    syn = synthesize(face_model, sentence, fps=60)
    one, half, two, zero = (drive(syn, blinks=False, intensity=k) for k in (1.0, 0.5, 2.0, 0.0))
    speech = np.asarray(face_model.avatar.speech)
    assert one.values[:, speech].max() > 0.3
    np.testing.assert_allclose(half.values, 0.5 * one.values, atol=1e-12)
    np.testing.assert_allclose(two.values, np.minimum(2 * one.values, 1.0), atol=1e-12)
    assert np.all(zero.values == 0.0)
    for bad in (-0.1, 2.5, float("nan"), True, "1"):
        with pytest.raises(InvalidInput, match="`intensity`"):
            drive(syn, intensity=bad)


def test_visemes_are_named_sum_to_one_and_follow_the_phones(face_model) -> None:
    segs = [("SIL", 0.0, 0.3), ("M", 0.3, 0.45), ("AA", 0.45, 0.85), ("M", 0.85, 1.0),
            ("UW", 1.0, 1.4), ("SIL", 1.4, 1.8)]
    syn = synthesize(face_model, segs, fps=60)
    vis = drive(syn, channels="visemes")
    assert vis.channels == OCULUS_VISEMES and len(OCULUS_VISEMES) == 15
    V = vis.values
    assert V.min() >= 0.0
    np.testing.assert_allclose(V.sum(axis=1), 1.0, atol=1e-9)
    top = {name: OCULUS_VISEMES[int(np.argmax(V[np.argmin(np.abs(syn.times - t))]))]
           for name, t in (("sil", 0.05), ("aa", 0.65), ("pp", 0.93), ("u", 1.25))}
    assert top == {"sil": "viseme_sil", "aa": "viseme_aa", "pp": "viseme_PP", "u": "viseme_U"}
    both = drive(syn, channels="both", seed=1)
    assert both.channels == face_model.channels + OCULUS_VISEMES
    np.testing.assert_allclose(both.values[:, len(face_model.channels):], V)
    assert np.array_equal(both.values[:, :len(face_model.channels)], drive(syn, seed=1).values)
    half = drive(syn, channels="visemes", intensity=0.5).values
    np.testing.assert_allclose(half[:, 1:], 0.5 * V[:, 1:], atol=1e-12)
    np.testing.assert_allclose(half.sum(axis=1), 1.0, atol=1e-9)


def test_bad_options_name_the_field(face_model, sentence, synthetic_model) -> None:
    syn = synthesize(face_model, sentence)
    for kw, field in (({"seed": -1}, "seed"), ({"seed": 2**31}, "seed"), ({"seed": 1.5}, "seed"),
                      ({"channels": "all"}, "channels"), ({"blinks": "yes"}, "blinks")):
        with pytest.raises(InvalidInput, match=f"`{field}`"):
            drive(syn, **kw)
    pts = synthesize(synthetic_model, sentence)
    with pytest.raises(InvalidInput, match="`blinks`.*points model"):
        drive(pts, blinks=True)
    with pytest.raises(InvalidInput, match="`channels` 'visemes' needs a weights"):
        drive(pts, channels="visemes")
    no_lids = build_untuned(synthetic_corpus(20, seed=3, kind="weights"), name="old")
    plain = synthesize(no_lids, sentence)
    assert drive(plain).extras["blinks"] == []               # null: no statistics, no blinks
    with pytest.raises(InvalidInput, match="`blinks`: model 'old' has no blink statistics"):
        drive(plain, blinks=True)


def test_points_intensity_scales_the_displacement_from_neutral(synthetic_model, sentence) -> None:
    syn = synthesize(synthetic_model, sentence)
    v0, v1, v2 = (drive(syn, intensity=k).values.astype(np.float64) for k in (0.0, 1.0, 2.0))
    np.testing.assert_allclose(v1, syn.values, atol=1e-4)
    np.testing.assert_allclose(v2 - v1, v1 - v0, atol=1e-3)            # linear in intensity
    assert np.ptp(v0, axis=0).max() < 1e-3                               # 0: one still face
    assert np.abs(v0[0] - synthetic_model.neutral).max() < 0.5           # ... near the neutral



def test_simplex_qp_is_the_constrained_optimum() -> None:
    """Against scipy's NNLS on the same objective (H = R^T R, the sum held by a heavy row)."""
    from scipy.optimize import nnls

    from animeme.drive import simplex_qp

    rng = np.random.default_rng(0)
    A = rng.normal(size=(8, 4))
    H = A.T @ A + 0.01 * np.eye(4)
    G = rng.normal(size=(200, 4))
    used = np.ones((200, 4), dtype=bool)
    used[100:, 3] = False                                   # these rows have 3 variables
    W = simplex_qp(np.broadcast_to(H, (200, 4, 4)), G, used)
    for t in range(200):
        k = 4 if t < 100 else 3
        Rk = np.linalg.cholesky(H[:k, :k]).T
        ref = nnls(np.vstack([Rk, 1e4 * np.ones((1, k))]), np.r_[np.linalg.solve(Rk.T, G[t, :k]), 1e4])[0]
        np.testing.assert_allclose(W[t, :k], ref, atol=1e-6)
    assert np.all(W[100:, 3] == 0.0) and np.all(W >= 0.0)
    np.testing.assert_allclose(W.sum(axis=1), 1.0, atol=1e-12)
