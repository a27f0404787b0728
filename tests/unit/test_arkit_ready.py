"""ARKit output in ARKit's semantics (issue 24): the MediaPipe -> ARKit scale and sealed lips,
on tiny arrays and on the committed ``grid-s1-arkit`` model from text."""

from __future__ import annotations

import numpy as np
import pytest

from animeme.arkit import (ARKIT_NAMES, ARKIT_SPEECH_PEAK, MAX_GAIN, MEDIAPIPE_P99, arkit_gains,
                           seal_curve, seal_lips)
from animeme.drive import drive
from animeme.synthesis import synthesize
from animeme_formats import text_to_segments
from model_store.format import load_model
from tests.conftest import REPO

SENTENCES = ["Place blue at B nine now.", "My mom made a map of Bombay.", "Far above the dark barn."]


def test_gains_only_for_a_mediapipe_capture() -> None:
    assert arkit_gains(ARKIT_NAMES, "live link face") == [1.0] * 52
    g = dict(zip(ARKIT_NAMES, arkit_gains(ARKIT_NAMES, "mediapipe face landmarker blendshapes")))
    assert g["jawOpen"] == pytest.approx(0.65 / 0.348)
    assert g["mouthFunnel"] == MAX_GAIN                          # 0.40 / 0.021, capped
    assert g["mouthStretchLeft"] == g["mouthStretchRight"] > 1
    assert g["eyeBlinkLeft"] == g["mouthSmileLeft"] == 1.0       # not in the tables
    assert all(1.0 <= v <= MAX_GAIN for v in g.values())
    assert set(MEDIAPIPE_P99) == set(ARKIT_SPEECH_PEAK)


def test_seal_reaches_one_inside_each_bilabial_only() -> None:
    fps = 60.0
    t = np.arange(30) / fps
    segs = [{"phoneme": "AA", "start": 0.0, "end": 0.2}, {"phoneme": "M", "start": 0.2, "end": 0.24},
            {"phoneme": "AA", "start": 0.24, "end": 0.5}]
    s = seal_curve(t, segs, fps)
    inside = (t >= 0.2) & (t <= 0.24)
    assert s[inside].max() == 1.0 and s[~inside].max() == 0.0
    out = np.zeros((30, 3))
    out[:, 0], out[:, 1], out[:, 2] = 0.4, 0.05, 0.3              # jawOpen, mouthClose, lowerDown
    seal_lips(out, ["jawOpen", "mouthClose", "mouthLowerDownLeft"], s)
    k = int(np.argmax(s))
    assert out[k, 1] == pytest.approx(0.4) and out[k, 2] == 0.0   # lips meet; nothing parts them
    assert out[0, 1] == 0.05 and out[0, 2] == 0.3                 # the vowel is left alone


@pytest.fixture(scope="module")
def driven():
    grid = load_model(REPO / "model_store" / "models" / "grid-s1-arkit.h5")
    out = []
    for text in SENTENCES:
        segs = text_to_segments(text, grid, engine="cmudict").segments
        out.append(drive(synthesize(grid, segs, fps=60), channels="both"))
    return out


def _phones(syn, names):
    for s in syn.segments:
        if s["phoneme"] in names:
            a, z = np.searchsorted(syn.times, [s["start"], s["end"]])
            yield slice(int(a), int(max(z, a + 1)))


def test_grid_lips_seal_on_every_bilabial_and_open_vowels_open(driven) -> None:
    peaks = []
    for syn in driven:
        ch = list(syn.channels)
        jaw, close = syn.values[:, ch.index("jawOpen")], syn.values[:, ch.index("mouthClose")]
        for sl in _phones(syn, ("P", "B", "M")):
            assert np.any(close[sl] >= jaw[sl] - 0.02)
        peaks += [jaw[sl].max() for sl in _phones(syn, ("AA", "AE", "AW", "AY", "AO"))]
    assert len(peaks) >= 6 and np.median(peaks) >= 0.35


@pytest.mark.parametrize("bad", [-1, 61, "often", True, float("nan")])
def test_blink_rate_names_the_field(bad) -> None:
    from animeme.drive import check_blink_rate
    from animeme.errors import InvalidInput

    with pytest.raises(InvalidInput, match="`blink_rate` must be blinks per minute"):
        check_blink_rate(bad)


def test_an_idle_clip_rests_and_blinks_after_the_line() -> None:
    from animeme.errors import InvalidInput
    from animeme_formats.pipeline import Options, check, run

    grid = load_model(REPO / "model_store" / "models" / "grid-s1-arkit.h5")
    segs = text_to_segments("Bob bought a map.", grid, engine="cmudict").segments
    end = segs[-1].end
    out = run(grid, "grid-s1-arkit@builtin", segs, check(grid, Options(idle_s=10.0))).synthesis
    assert out.duration == pytest.approx(end + 10.0, abs=0.02)
    ch, idle = list(out.channels), out.times > end + 0.3
    assert out.values[idle][:, ch.index("jawOpen")].max() <= 0.05              # at rest
    assert sum(b["time"] > end for b in out.extras["blinks"]) >= 1              # and blinking
    with pytest.raises(InvalidInput, match="`idle_s` must be seconds in"):
        check(grid, Options(idle_s=31.0))
