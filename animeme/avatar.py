"""What a weights model knows about driving an avatar: rest, speech channels, blinks.

A blendshape capture (ARKit scores from a face tracker) carries the speaker's own resting
scores and the tracker's upper-face readings; an avatar's targets rest at 0. A weights model
therefore keeps an ``AvatarLayer``, learned at build time (``animeme.build``):

- **rest**: the speaker's rest scores are ``Model.neutral`` (the mean of the frames inside the
  capture's SIL segments); output is ``clip(score - rest, 0, 1)`` (``animeme.drive``).
- **speech channels**: a channel is driven by phones when the phone context explains at
  least ``SPEECH_R2`` of its variance on held-out *training* utterances (``explained``, the
  R^2 of a cstv model fitted on the rest of the training part, ``animeme.tuning``), and it is
  not of the upper face (eyes, brows: ``UPPER_FACE``), which speech does not drive even where
  a tracker's readings follow the jaw. Every other channel stays at rest.
- **blinks**: rate and duration measured on the speaker's eyeBlink tracks
  (``measure_blinks``); ``blink_curve`` places seeded full blinks, preferably in pauses.

Older model files have no layer (``Model.avatar`` is None): every non-upper-face channel
counts as a speech channel and blinks are off unless asked for (then an InvalidInput).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass

import numpy as np

from animeme.phones import SIL, SP

UPPER_FACE = ("eye", "brow")                        # ARKit name prefixes of the upper face
BLINK_CHANNELS = ("eyeBlinkLeft", "eyeBlinkRight")
SPEECH_R2 = 0.1            # held-out share of a channel's variance the phones must explain
BLINK_HEIGHT = 0.25        # a captured blink rises this much above its utterance's median
RATE_WINDOW_S = 30.0       # the rate range: 10th-90th percentile over windows this long
SNAP_S = 0.6               # a blink moves into a pause this close (s)
MIN_GAP_S = 0.25           # between two blinks' peaks (s)
DURATION_S = (0.05, 0.5)   # blink half-height width bounds (s)
# Blinks that look natural on an avatar (the default): about 17 a minute, as in conversation
# (15-20), each closing and reopening in ~130 ms (a half-height width of 65 ms). A tracked
# speaker's own (GRID s1: 41 a minute, widths near 0.2 s, what a 25 fps tracker smears) is
# the option ``blink_rate="speaker"``.
NATURAL_RATE_PER_MIN = 17.0
NATURAL_WIDTH_S = 0.065
NATURAL_WIDTH_LOG_SD = 0.15
BLINK_RATE_MAX = 60.0      # per minute


def is_upper_face(name: str) -> bool:
    """Whether ``name`` is an eye or brow channel (``eyeSquintLeft``, ``BrowInnerUp``)."""
    return name.lower().startswith(UPPER_FACE)


@dataclass(frozen=True)
class BlinkStats:
    """A speaker's blinks, measured on the capture's eyeBlink tracks.

    rate_hz : blinks per second over all the capture; rate_lo, rate_hi : its 10th and 90th
    percentiles over ``RATE_WINDOW_S`` windows (the speaker's range). dur_median_s,
    dur_log_sd : log-normal half-height width of a blink (s). pause_share : share of the
    captured blinks that peak in a pause (SIL/SP). n_blinks, seconds : what was measured.
    """

    rate_hz: float
    rate_lo: float
    rate_hi: float
    dur_median_s: float
    dur_log_sd: float
    pause_share: float
    n_blinks: int
    seconds: float

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> "BlinkStats":
        return cls(**{k: d[k] for k in cls.__dataclass_fields__})


@dataclass(frozen=True)
class AvatarLayer:
    """speech : (C,) bool, the channels phones drive; explained : (C,) held-out R^2 of each
    channel (nan: constant in the capture); threshold : the R^2 a speech channel needs;
    blinks : the speaker's blink statistics, or None (no eyeBlink channels)."""

    speech: np.ndarray
    explained: np.ndarray
    threshold: float = SPEECH_R2
    blinks: BlinkStats | None = None

    def reasons(self, channels: Sequence[str]) -> list[str]:
        """Per channel, why it is or is not a speech channel (``animeme info``)."""
        out = []
        for name, s, r2 in zip(channels, self.speech, self.explained):
            if s:
                out.append(f"speech (held-out R^2 {r2:.2f})")
            elif is_upper_face(name):
                out.append("upper face: rest + blinks" if name in BLINK_CHANNELS else "upper face: rest")
            elif not np.isfinite(r2):
                out.append("constant in the capture: rest")
            else:
                out.append(f"rest (held-out R^2 {r2:.2f} < {self.threshold:g})")
        return out


def choose_speech(channels: Sequence[str], explained: np.ndarray,
                  threshold: float = SPEECH_R2) -> np.ndarray:
    """(C,) bool: not an upper-face channel, and explained >= threshold, a ``...Left`` /
    ``...Right`` pair judged together on its mean (an avatar does not smile on one side
    because one side's tracking was noisier)."""
    r2 = np.nan_to_num(np.asarray(explained, dtype=np.float64), nan=-np.inf)
    index = {c: j for j, c in enumerate(channels)}
    score = r2.copy()
    for j, c in enumerate(channels):
        for a, b in (("Left", "Right"), ("Right", "Left")):
            k = index.get(c[:-len(a)] + b) if c.endswith(a) else None
            if k is not None and np.isfinite(r2[j]) and np.isfinite(r2[k]):
                score[j] = 0.5 * (r2[j] + r2[k])
    return (score >= threshold) & ~np.array([is_upper_face(c) for c in channels], dtype=bool)


def speech_mask(model) -> np.ndarray:
    """(C,) bool speech channels of a weights model (older files: every non-upper-face one)."""
    if model.avatar is not None:
        return np.asarray(model.avatar.speech, dtype=bool)
    return ~np.array([is_upper_face(c) for c in model.channels], dtype=bool)


# ------------------------------------------------------------------------------ measuring


def _events(b: np.ndarray, height: float) -> list[tuple[int, int, int]]:
    """(first, peak, last) frames of each run above the median + height / 2 whose peak
    reaches the median + height; first..last is the run above half the blink's own height."""
    base = float(np.median(b))
    above = b > base + 0.5 * height
    edges = np.flatnonzero(np.diff(np.r_[False, above, False].astype(np.int8)))
    out = []
    for a, z in zip(edges[::2], edges[1::2]):
        k = a + int(np.argmax(b[a:z]))
        if b[k] < base + height:
            continue
        half = base + 0.5 * (b[k] - base)
        lo, hi = k, k
        while lo > 0 and b[lo - 1] > half:
            lo -= 1
        while hi + 1 < b.size and b[hi + 1] > half:
            hi += 1
        out.append((lo, k, hi))
    return out


def measure_blinks(tracks: Sequence[np.ndarray], fps: Sequence[float],
                   phones: Sequence[Sequence[tuple[str, float, float]]],
                   height: float = BLINK_HEIGHT) -> BlinkStats | None:
    """Blink statistics of a speaker from per-utterance blink tracks.

    Parameters
    ----------
    tracks : per utterance, (T,) eyeBlink score (the mean of left and right).
    fps : per utterance, its frame rate.
    phones : per utterance, its (phone, start_s, end_s) alignment (pauses: SIL, SP).
    height : a blink rises at least this much above its utterance's median score.

    Returns None when no blink was found.
    """
    widths, in_pause, counts, secs = [], [], [], []
    for b, f, ph in zip(tracks, fps, phones):
        b = np.asarray(b, dtype=np.float64)
        ev = _events(b, height)
        pauses = [(s, e) for p, s, e in ph if p in (SIL, SP)]
        for lo, k, hi in ev:
            widths.append((hi - lo + 1) / f)
            t = k / f
            in_pause.append(any(s <= t < e for s, e in pauses))
        counts.append(len(ev))
        secs.append(b.size / f)
    if not widths:
        return None
    total = float(np.sum(secs))
    rate = len(widths) / total
    lo, hi = _rate_range(np.asarray(counts, float), np.asarray(secs), rate, total)
    logw = np.log(np.clip(widths, *DURATION_S))
    return BlinkStats(rate_hz=float(rate), rate_lo=lo, rate_hi=hi,
                      dur_median_s=float(np.exp(np.median(logw))), dur_log_sd=float(np.std(logw)),
                      pause_share=float(np.mean(in_pause)), n_blinks=len(widths), seconds=total)


def _rate_range(counts: np.ndarray, secs: np.ndarray, rate: float, total: float) -> tuple[float, float]:
    """10th-90th percentile of the rate over consecutive ~RATE_WINDOW_S windows of
    utterances; with fewer than 5 windows, the Poisson 90 % interval of the pooled rate."""
    cut = np.floor(np.cumsum(secs) / RATE_WINDOW_S).astype(int)
    n_win = int(cut.max()) + 1 if cut.size else 0
    if n_win >= 5:
        c = np.bincount(cut, weights=counts, minlength=n_win)
        s = np.bincount(cut, weights=secs, minlength=n_win)
        keep = s >= 0.5 * RATE_WINDOW_S
        r = c[keep] / s[keep]
        return float(np.percentile(r, 10)), float(np.percentile(r, 90))
    half = 1.645 * np.sqrt(max(rate * total, 1.0)) / total
    return float(max(rate - half, 0.0)), float(rate + half)


# ------------------------------------------------------------------------------ placing


def natural_blinks(rate_per_min: float = NATURAL_RATE_PER_MIN,
                   speaker: "BlinkStats | None" = None) -> "BlinkStats":
    """Blink statistics for an avatar: ``rate_per_min`` blinks a minute (its 10th-90th
    window range +-30 %), natural widths, the speaker's share of blinks in pauses (0.5
    without one)."""
    r = rate_per_min / 60.0
    return BlinkStats(rate_hz=r, rate_lo=0.7 * r, rate_hi=1.3 * r, dur_median_s=NATURAL_WIDTH_S,
                      dur_log_sd=NATURAL_WIDTH_LOG_SD,
                      pause_share=speaker.pause_share if speaker is not None else 0.5,
                      n_blinks=0, seconds=0.0)


def _pauses(segments: Sequence[dict], duration: float) -> np.ndarray:
    """(P, 2) start, end of the pauses (SIL/SP, the utterance's edges included)."""
    out = [(float(s["start"]), float(s["end"])) for s in segments
           if s.get("substituted", s["phoneme"]) in (SIL, SP) or s["phoneme"] in (SIL, SP)]
    return np.array(out, dtype=np.float64).reshape(-1, 2)


def blink_times(stats: BlinkStats, duration: float, segments: Sequence[dict],
                seed: int) -> list[tuple[float, float]]:
    """Seeded blinks over [0, duration]: (peak time, half-height width) each.

    Intervals are ``MIN_GAP_S`` plus a gamma (shape 2), so their mean is the speaker's
    ``1 / rate_hz`` (the process starts well before 0, so the first blink is as likely
    anywhere). A blink within ``SNAP_S`` of a pause moves into it (the pause point nearest
    to it, at least half a blink inside), unless that brings it closer than ``MIN_GAP_S`` to
    the previous one; widths are the speaker's log-normal. The same (stats, duration,
    segments, seed) give the same blinks.
    """
    rng = np.random.default_rng(seed)
    if stats.rate_hz <= 0 or duration <= 0:
        return []
    mean = max(1.0 / stats.rate_hz, 2 * MIN_GAP_S)
    pauses = _pauses(segments, duration)
    t = -20.0 * mean
    out: list[tuple[float, float]] = []
    while t < duration:
        w = float(np.clip(np.exp(np.log(stats.dur_median_s) + stats.dur_log_sd * rng.standard_normal()),
                          *DURATION_S))
        if t >= 0.0 and w <= duration - w:
            for c in (_snap(t, w, pauses), t):
                c = float(np.clip(c, w, duration - w))       # the whole blink inside
                if not out or c - out[-1][0] >= MIN_GAP_S:
                    out.append((c, w))
                    break
        t += MIN_GAP_S + rng.gamma(2.0, (mean - MIN_GAP_S) / 2.0)
    return out


def _snap(t: float, w: float, pauses: np.ndarray) -> float:
    """``t`` moved into the nearest pause within SNAP_S (at least w/2 inside it), else t."""
    if not pauses.size:
        return t
    a, z = pauses[:, 0] + 0.5 * w, pauses[:, 1] - 0.5 * w
    ok = a <= z
    if not ok.any():
        return t
    a, z = a[ok], z[ok]
    near = np.clip(t, a, z)
    k = int(np.argmin(np.abs(near - t)))
    return float(near[k]) if abs(near[k] - t) <= SNAP_S else t


def blink_curve(times: np.ndarray, blinks: Sequence[tuple[float, float]], fps: float) -> np.ndarray:
    """(T,) eyelid closure in [0, 1] at ``times``: each blink closes in 0.8 w, holds 1 for
    one frame (so every blink shows a frame at 1 at any fps) and reopens in 1.2 w (w its
    half-height width: the closure is above 0.5 for ~w)."""
    out = np.zeros(np.shape(times))
    hold = 1.0 / fps
    for c, w in blinks:
        close, open_ = 0.8 * w, 1.2 * w
        t0, t1 = c - 0.5 * hold, c + 0.5 * hold
        x = np.ones_like(out)
        up = (times >= t0 - close) & (times < t0)
        x[up] = np.sin(0.5 * np.pi * (times[up] - (t0 - close)) / close) ** 2
        down = (times > t1) & (times <= t1 + open_)
        x[down] = np.cos(0.5 * np.pi * (times[down] - t1) / open_) ** 2
        x[(times < t0 - close) | (times > t1 + open_)] = 0.0
        np.maximum(out, x, out=out)
    return out
