"""The free-English protocol's figures (issue 22): do the curves follow the syllables of speech?

Per utterance, over the frames of speech (no SIL/SP), the Pearson r between a captured channel
and the synthesised one (jawOpen, and the mean over the mouth channels the model and the corpus
share that move in the utterance); averaged over utterances. Beside the methods, a rule that
needs no model, the baseline a learned model must beat (``vowel_rule``): each vowel's frames get
its openness (``RULE_OPENNESS``) times min(1, duration / 120 ms), consonants 0, smoothed by a
Gaussian of 1.5 frames (a reduced vowel, ``animeme.phones.REDUCED``, counts as its full
vowel: the rule knows no stress). Every figure is computed from captured truth; the rule never reads the
model, and nothing here is fitted.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from animeme.corpus import Corpus, Utterance
from animeme.model import Model
from animeme.phones import REDUCED, SIL, SP
from animeme.synthesis import synthesize

# openness of each vowel for the rule (a phonetics textbook's vowel chart; r ignores the scale)
RULE_OPENNESS = {"AA": 1.0, "AE": 0.9, "AH": 0.7, "AO": 0.9, "AW": 0.9, "AY": 0.9, "EH": 0.7,
                 "ER": 0.5, "EY": 0.6, "IH": 0.45, "IY": 0.3, "OW": 0.7, "OY": 0.7, "UH": 0.4, "UW": 0.3}
RULE_FULL_S = 0.12
RULE_SMOOTH_FRAMES = 1.5
JAW = "jawOpen"
MOUTH = ("jawOpen", "mouthClose", "mouthFunnel", "mouthPucker", "mouthStretchLeft",
         "mouthStretchRight", "mouthLowerDownLeft", "mouthLowerDownRight", "mouthUpperUpLeft",
         "mouthUpperUpRight", "mouthSmileLeft", "mouthSmileRight", "mouthRollLower", "mouthRollUpper")
MIN_FRAMES = 5          # an utterance with fewer frames of speech is not scored


def speech_mask(u: Utterance) -> np.ndarray:
    """(T,) True on the frames of a phone that is not silence."""
    t = np.arange(u.n_frames) / u.fps
    m = np.zeros(u.n_frames, dtype=bool)
    for p, s, e in u.phones:
        if p not in (SIL, SP):
            m |= (t >= s) & (t < e)
    return m


def vowel_rule(u: Utterance) -> np.ndarray:
    """(T,) the three-line rule's jaw curve for ``u``'s phones (see the module docstring)."""
    t = np.arange(u.n_frames) / u.fps
    y = np.zeros(u.n_frames)
    for p, s, e in u.phones:
        p = REDUCED.get(p, p)
        if p in RULE_OPENNESS:
            y[(t >= s) & (t < e)] = RULE_OPENNESS[p] * min(1.0, (e - s) / RULE_FULL_S)
    return _gaussian(y, RULE_SMOOTH_FRAMES)


def _gaussian(y: np.ndarray, sigma: float) -> np.ndarray:
    """``y`` smoothed by a Gaussian of ``sigma`` samples (truncated at 4 sigma, edges mirrored:
    what ``scipy.ndimage.gaussian_filter1d`` does, without its extension modules)."""
    r = int(4.0 * sigma + 0.5)
    x = np.arange(-r, r + 1)
    k = np.exp(-0.5 * (x / sigma) ** 2)
    return np.convolve(np.pad(y, r, mode="symmetric"), k / k.sum(), mode="valid")


def pearson(a: np.ndarray, b: np.ndarray) -> float:
    """Pearson r of two (n,) arrays; 0 when either is constant."""
    a, b = a - a.mean(), b - b.mean()
    d = float(np.sqrt((a * a).sum() * (b * b).sum()))
    return float((a * b).sum()) / d if d > 0 else 0.0


def speech_correlations(model: Model, corpus: Corpus, methods: Sequence[str] = ("cstv", "flat")) -> dict:
    """``{"n_utterances", "jaw": {method: r, "rule": r}, "mouth": {method: r}, "channels": [...]}``:
    the mean over utterances of the speech-frame Pearson r of jawOpen and of the mouth channels
    (those of ``MOUTH`` both have), ``model`` synthesising each utterance's own phones."""
    ch, mc = list(corpus.channels), list(model.channels)
    if JAW not in ch or JAW not in mc:
        raise ValueError(f"`{JAW}` must be a channel of the model and of the corpus")
    shared = [c for c in MOUTH if c in ch and c in mc]
    jaw = {m: [] for m in (*methods, "rule")}
    mouth = {m: [] for m in methods}
    for u in corpus.utterances:
        sm = speech_mask(u)
        if sm.sum() < MIN_FRAMES:
            continue
        cap = u.X[sm]
        jaw["rule"].append(pearson(cap[:, ch.index(JAW)], vowel_rule(u)[sm]))
        for m in methods:
            y = synthesize(model, u.phones, fps=u.fps, method=m, n_frames=u.n_frames).values[sm]
            jaw[m].append(pearson(cap[:, ch.index(JAW)], y[:, mc.index(JAW)]))
            moving = [c for c in shared if cap[:, ch.index(c)].std() > 1e-6]
            mouth[m].append(float(np.mean([pearson(cap[:, ch.index(c)], y[:, mc.index(c)]) for c in moving])))
    mean = lambda v: float(np.mean(v)) if v else float("nan")          # noqa: E731
    return {"n_utterances": len(jaw["rule"]), "channels": shared,
            "jaw": {m: mean(v) for m, v in jaw.items()}, "mouth": {m: mean(v) for m, v in mouth.items()}}
