"""The committed ``grid-s1-arkit`` model drives an avatar well (issue 12), on the issue's
sentence through the text path, as a user gets it: rest at the avatar's neutral, a still
upper face with full blinks, a speaking jaw; and its learned layer is the capture's."""

from __future__ import annotations

import numpy as np
import pytest

from animeme.avatar import BLINK_CHANNELS, is_upper_face
from animeme.drive import drive
from animeme.synthesis import synthesize
from animeme.visemes import OCULUS, OCULUS_VISEMES
from animeme_formats import text_to_segments
from model_store.format import load_model
from tests.conftest import REPO

SENTENCE = "Welcome back, traveller. The king has been waiting for you..."


@pytest.fixture(scope="module")
def grid():
    return load_model(REPO / "model_store" / "models" / "grid-s1-arkit.h5")


@pytest.fixture(scope="module")
def spoken(grid):
    res = text_to_segments(SENTENCE, grid, engine="cmudict")     # the same on every machine
    return synthesize(grid, res.segments, fps=60)


def test_the_layer_is_learned_from_the_capture(grid) -> None:
    av = grid.avatar
    speech = {c for c, s in zip(grid.channels, av.speech) if s}
    assert {"jawOpen", "mouthClose", "mouthFunnel", "mouthPucker"} <= speech
    assert not any(is_upper_face(c) for c in speech)
    b = av.blinks
    assert b.n_blinks > 500 and b.seconds > 2000                  # ~800 clips of 3 s
    assert 5 / 60 < b.rate_lo < b.rate_hz < b.rate_hi < 60 / 60   # a human blink rate
    assert 0.08 <= b.dur_median_s <= 0.4


def test_the_sentence_rests_at_neutral_with_a_still_upper_face_and_full_blinks(grid, spoken) -> None:
    out = drive(spoken)                                           # the defaults: blinks on
    names = list(out.channels)
    lids = [names.index(c) for c in BLINK_CHANNELS]
    others = [j for j in range(len(names)) if j not in lids]
    assert out.values[out.times < 0.08][:, others].max() <= 0.05
    upper = [j for j, c in enumerate(names) if is_upper_face(c) and j not in lids]
    assert np.all(out.values[:, upper] == 0.0)
    lid = out.values[:, lids].mean(axis=1)
    assert np.mean((lid > 0.15) & (lid < 0.6)) < 0.15            # main: 67 % half-closed
    runs = np.count_nonzero(np.diff(np.r_[0, (lid >= 0.8).astype(int), 0]) == 1)
    assert runs == len(out.extras["blinks"]) >= 1
    jaw = out.values[:, names.index("jawOpen")]
    assert jaw.max() - jaw.min() > 0.15


def test_a_long_utterance_blinks_at_the_speakers_rate(grid, spoken) -> None:
    segs, t0 = [], 0.0
    for _ in range(40):                                           # ~150 s of the sentence
        segs += [(s["phoneme"], s["start"] + t0, s["end"] + t0) for s in spoken.segments]
        t0 = segs[-1][2]
    syn = synthesize(grid, segs, fps=30)
    b = grid.avatar.blinks
    for seed in (0, 1):
        n = len(drive(syn, seed=seed, blink_rate="speaker").extras["blinks"])
        assert b.rate_lo <= n / syn.duration <= b.rate_hi, (n, syn.duration, b)
        natural = drive(syn, seed=seed)                           # the default: ~17 a minute
        assert 13 <= 60 * len(natural.extras["blinks"]) / syn.duration <= 21
        lid = natural.values[:, list(natural.channels).index("eyeBlinkLeft")]
        assert np.mean(lid > 0.5) <= 0.05                          # short closures
        widths = [b["width"] for b in natural.extras["blinks"]]
        assert 0.05 <= np.median(widths) <= 0.08                   # half-shut ~130 ms in all


def test_visemes_speak_the_sentence(spoken) -> None:
    vis = drive(spoken, channels="visemes")
    V = vis.values
    np.testing.assert_allclose(V.sum(axis=1), 1.0, atol=1e-9)
    own = []                          # the top viseme at each phone's middle is its class
    for s in spoken.segments:
        top = OCULUS_VISEMES[int(np.argmax(V[np.argmin(np.abs(vis.times - 0.5 * (s["start"] + s["end"])))]))]
        own.append(top == f"viseme_{OCULUS[s['phoneme']]}")
        if s["phoneme"] in ("B", "M", "F", "V", "SIL"):
            assert own[-1], (s, top)
    assert np.mean(own) >= 0.7
