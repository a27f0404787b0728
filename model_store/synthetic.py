"""A synthetic "virtual speaker", for tests and scale benchmarks only. NOT real data.

The speaker (articulator targets per phone, context effects, the face geometry) is fixed:
it is drawn from ``SPEAKER_SEED`` whatever the corpus seed, which only picks the sentences,
the speaking-rate jitter and the noise. Its motion has what the method is meant to exploit:

- five articulators (jaw open, lip rounding, lip spread, lip closure, upper-lip raise) with a
  target per phone that *moves within the phone* (an onset and an offset pose);
- context-dependent coarticulation: each phone's pose is pulled toward its neighbours' by an
  amount that depends on the phone pair (so triphone statistics are informative);
- articulator inertia (a critically damped smoothing), speaking-rate jitter per utterance,
  per-phone duration jitter and measurement noise.

Points are 24 face points in millimetres (ring of outer lips, inner lips, chin, nose, eye
corners); weights are 8 ARKit-named blendshape channels in [0, 1].
"""

from __future__ import annotations

import numpy as np

from animeme.phones import ARPABET, BILABIALS, REDUCED, SIL, SP
from animeme.phones import VOWELS as _ALL_VOWELS
from animeme.corpus import Corpus, Utterance, point_channels

SPEAKER_SEED = 20070101
FPS = 50.0
N_ART = 5  # jaw, round, spread, close, raise

# A small lexicon (ARPAbet) with every phone in it; sentences draw from it.
LEXICON: dict[str, str] = {
    "bin": "B IH N", "blue": "B L UW", "at": "AE T", "four": "F AO R", "now": "N AW",
    "place": "P L EY S", "green": "G R IY N", "by": "B AY", "seven": "S EH V AH N",
    "soon": "S UW N", "lay": "L EY", "red": "R EH D", "with": "W IH DH", "zero": "Z IH R OW",
    "please": "P L IY Z", "set": "S EH T", "white": "W AY T", "in": "IH N", "again": "AH G EH N",
    "measure": "M EH ZH ER", "church": "CH ER CH", "judge": "JH AH JH", "thing": "TH IH NG",
    "shoe": "SH UW", "boy": "B OY", "good": "G UH D", "yes": "Y EH S", "house": "HH AW S",
    "mother": "M AH DH ER", "father": "F AA DH ER", "thought": "TH AO T", "apple": "AE P AH L",
    "kite": "K AY T", "vote": "V OW T", "bath": "B AE TH", "map": "M AE P", "king": "K IH NG",
    "moon": "M UW N", "pie": "P AY", "toy": "T OY", "wave": "W EY V", "bird": "B ER D",
    "put": "P UH T", "beam": "B IY M", "cheese": "CH IY Z", "azure": "AE ZH ER", "hot": "HH AA T",
}


VOWELS = _ALL_VOWELS - set(REDUCED)   # the virtual speaker's words name full vowels only


def _speaker() -> dict:
    rng = np.random.default_rng(SPEAKER_SEED)
    phones = ARPABET + [SIL, SP]
    idx = {p: i for i, p in enumerate(phones)}
    n = len(phones)
    onset = rng.uniform(0.0, 0.5, size=(n, N_ART))
    for p in phones:
        i = idx[p]
        if p in VOWELS:
            onset[i, 0] = rng.uniform(0.5, 1.0)           # jaw opens for vowels
        if p in BILABIALS:
            onset[i, 3] = 1.0                             # lips close
            onset[i, 0] = 0.05
        if p in ("UW", "OW", "W", "UH", "OY", "SH", "ZH", "CH", "JH", "R"):
            onset[i, 1] = rng.uniform(0.7, 1.0)           # rounding
        if p in ("IY", "EY", "IH", "S", "Z"):
            onset[i, 2] = rng.uniform(0.6, 1.0)           # spreading
        if p in ("F", "V"):
            onset[i, 4] = 0.9
            onset[i, 3] = 0.4
    onset[idx[SIL]] = [0.02, 0.1, 0.1, 0.4, 0.0]
    onset[idx[SP]] = [0.05, 0.1, 0.1, 0.5, 0.0]
    offset = np.clip(onset + rng.normal(0, 0.18, size=onset.shape), 0, 1)
    for p in sorted(BILABIALS):
        offset[idx[p], 3] = 0.6                           # the release starts inside the phone
    offset[idx[SIL]] = onset[idx[SIL]]
    # pair-specific coarticulation: how much phone j pulls toward its left/right neighbour.
    carry = rng.uniform(0.0, 0.55, size=(n, n))
    antic = rng.uniform(0.0, 0.55, size=(n, n))
    for p in sorted(BILABIALS):                           # bilabials resist coarticulation
        carry[:, idx[p]] *= 0.3
        antic[idx[p], :] *= 0.3
    dur = {p: rng.uniform(0.05, 0.09) for p in ARPABET}
    for p in sorted(VOWELS):
        dur[p] = rng.uniform(0.09, 0.16)
    dur[SIL], dur[SP] = 0.3, 0.06
    # face geometry: 24 points, base shape and per-articulator displacement fields (mm).
    base = rng.normal(0, 1, size=(24, 3)) * np.array([25.0, 20.0, 8.0])
    modes = rng.normal(0, 1, size=(N_ART, 24, 3)) * 2.0
    modes[0, :, 1] -= np.linspace(0, 8.0, 24)             # jaw drops the lower points
    # the inner-lip pair (12 upper, 16 lower): 3 mm apart when relaxed, the jaw opens it, closure
    # shuts it (< 1.5 mm at full closure), so the closure rate means something here.
    base[12], base[16] = [0.0, 1.5, 5.0], [0.0, -1.5, 5.0]
    modes[:, [12, 16], 1] = 0.0
    modes[0, 12, 1], modes[0, 16, 1] = -1.0, -12.0
    modes[3, 12, 1], modes[3, 16, 1] = -1.8, 1.8
    return dict(phones=phones, idx=idx, onset=onset, offset=offset, carry=carry, antic=antic,
                dur=dur, base=base, modes=modes)


_SPK: dict | None = None


def speaker() -> dict:
    """The fixed virtual speaker (cached)."""
    global _SPK
    if _SPK is None:
        _SPK = _speaker()
    return _SPK


WEIGHT_CHANNELS = [
    "jawOpen", "mouthFunnel", "mouthPucker", "mouthSmileLeft", "mouthSmileRight",
    "mouthClose", "mouthPressLeft", "mouthUpperUpLeft",
]
# ``face=True`` adds an upper face as a face tracker reads it: eyelids that blink (gamma
# intervals of mean 1 / FACE_BLINK_HZ, FACE_BLINK_S wide at half height, resting at 0.25),
# an eye-look channel that follows the jaw (tracker crosstalk) and a brow that is noise.
FACE_CHANNELS = ["eyeBlinkLeft", "eyeBlinkRight", "eyeLookDownLeft", "browInnerUp"]
FACE_BLINK_HZ = 0.4
FACE_BLINK_S = 0.16
LIP_POINTS = list(range(0, 20))   # outer ring 0-11, inner ring 12-19
CLOSURE_PAIR = [12, 16]           # inner upper / inner lower lip


# The lexicon's unstressed vowels (CMUdict: AH0, ER0): a corpus with ``reduced`` names them as
# the reduced vowels (``animeme.phones.REDUCED``) and moves them as planted.
UNSTRESSED: dict[str, str] = {"seven": "S EH V AX N", "apple": "AE P AX L", "mother": "M AH DH AXR",
                              "father": "F AA DH AXR", "measure": "M EH ZH AXR", "azure": "AE ZH AXR"}


def _sentence(rng: np.random.Generator, reduced: bool = False) -> tuple[str, list[tuple[str, float, float]]]:
    spk = speaker()
    words = list(rng.choice(list(LEXICON), size=int(rng.integers(3, 8))))
    rate = rng.uniform(0.85, 1.15)
    phones: list[tuple[str, float]] = [(SIL, rng.uniform(0.15, 0.4))]
    for k, w in enumerate(words):
        for p in (UNSTRESSED.get(w, LEXICON[w]) if reduced else LEXICON[w]).split():
            phones.append((p, spk["dur"][REDUCED.get(p, p)] * rate * rng.lognormal(0, 0.12)))
        if k < len(words) - 1 and rng.random() < 0.2:
            phones.append((SP, spk["dur"][SP] * rate))
    phones.append((SIL, rng.uniform(0.15, 0.4)))
    out, t = [], 0.0
    for p, d in phones:
        out.append((p, t, t + d))
        t += d
    return " ".join(words), out


def _articulators(phones: list[tuple[str, float, float]], fps: float, n: int,
                  reduced: float = 1.0) -> np.ndarray:
    """(n, N_ART) articulator trajectory for the phone sequence; a reduced vowel is its full
    vowel with the jaw's opening times ``reduced``."""
    spk = speaker()
    idx = {**spk["idx"], **{r: spk["idx"][f] for r, f in REDUCED.items()}}
    t = np.arange(n) / fps
    target = np.zeros((n, N_ART))
    for i, (p, s, e) in enumerate(phones):
        sel = (t >= s) & (t < e) if i < len(phones) - 1 else (t >= s)
        if not sel.any():
            continue
        tau = ((t[sel] - s) / max(e - s, 1e-6))[:, None]
        j = idx[p]
        prev = idx[phones[i - 1][0]] if i > 0 else idx[SIL]
        nxt = idx[phones[i + 1][0]] if i + 1 < len(phones) else idx[SIL]
        pose = spk["onset"][j] * (1 - tau) + spk["offset"][j] * tau
        if p in REDUCED:
            pose = pose * np.array([reduced] + [1.0] * (N_ART - 1))
        pose = pose + spk["carry"][prev, j] * (spk["offset"][prev] - pose) * (1 - tau) ** 2
        pose = pose + spk["antic"][j, nxt] * (spk["onset"][nxt] - pose) * tau ** 2
        target[sel] = pose
    # articulator inertia: two cascaded first-order lags (time constant 15 ms each), a
    # critically damped response that is stable at any frame rate.
    alpha = 1.0 - np.exp(-1.0 / (fps * 0.015))
    y = target
    for _ in range(2):
        out = np.empty_like(y)
        acc = y[0].copy()
        for k in range(n):
            acc += alpha * (y[k] - acc)
            out[k] = acc
        y = out
    return y


def synthetic_corpus(
    n_utterances: int = 100,
    seed: int = 0,
    kind: str = "points",
    fps: float = FPS,
    noise: float | None = None,
    face: bool = False,
    reduced: float | None = None,
) -> Corpus:
    """A corpus from the virtual speaker; ``seed`` picks the utterances, not the speaker.
    ``face`` (weights only): also the upper-face channels ``FACE_CHANNELS``. ``reduced``: the
    unstressed vowels of ``UNSTRESSED`` are named AX/AXR and open the jaw this share of their
    full vowel's (1: named, no effect; None: named as full vowels, corpora before it)."""
    if kind not in ("points", "weights"):
        raise ValueError("`kind` must be 'points' or 'weights'")
    rng = np.random.default_rng(seed)
    spk = speaker()
    utts = []
    for k in range(n_utterances):
        transcript, phones = _sentence(rng, reduced is not None)
        n = int(np.floor(phones[-1][2] * fps)) + 1
        art = _articulators(phones, fps, n, 1.0 if reduced is None else float(reduced))
        if kind == "points":
            pts = spk["base"][None] + np.einsum("ta,apc->tpc", art, spk["modes"])
            pts[:, :, 1] -= 1.5 * art[:, :1] ** 2                        # a little nonlinearity
            X = pts.reshape(n, -1) + rng.normal(0, 0.05 if noise is None else noise, size=(n, 72))
        else:
            jaw, rnd, spr, close, raise_ = art.T
            W = np.stack([jaw, 0.8 * rnd, rnd * (1 - jaw), spr, 0.95 * spr, close * (1 - jaw),
                          0.7 * close, raise_], axis=1)
            if face:
                W = np.hstack([W, _upper_face(rng, jaw, fps)])
            X = np.clip(W + rng.normal(0, 0.01 if noise is None else noise, size=W.shape), 0, 1)
        utts.append(Utterance(f"syn{seed:04d}_{k:05d}", fps, X, phones, transcript))
    if kind == "points":
        meta = {"lip_points": LIP_POINTS, "closure_pair": CLOSURE_PAIR, "units": "mm",
                "scale_reference": "synthetic virtual speaker (already in mm)", "synthetic": True}
        return Corpus("points", point_channels(24), utts, meta, "landmarks", synthetic=True)
    channels = list(WEIGHT_CHANNELS) + (FACE_CHANNELS if face else [])
    return Corpus("weights", channels, utts, {"synthetic": True}, "arkit", synthetic=True)


def _upper_face(rng: np.random.Generator, jaw: np.ndarray, fps: float) -> np.ndarray:
    """(n, 4) eyeBlinkLeft, eyeBlinkRight, eyeLookDownLeft, browInnerUp (see FACE_CHANNELS)."""
    n = jaw.size
    t = np.arange(n) / fps
    lid = np.zeros(n)
    c = -10.0 / FACE_BLINK_HZ                      # started long before: stationary at 0
    while c < t[-1] + 1:
        lid = np.maximum(lid, np.exp(-0.5 * ((t - c) / (FACE_BLINK_S / 2.355)) ** 2))
        c += rng.gamma(2.0, 0.5 / FACE_BLINK_HZ)
    blink = 0.25 + 0.65 * lid
    return np.stack([blink, blink, 0.2 + 0.3 * jaw, 0.1 + rng.normal(0, 0.03, n)], axis=1)
