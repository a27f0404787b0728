"""Phone timings -> basis-weight curves -> channel values (METHOD.md, Synthesis).

Decisions the paper leaves open, fixed here:

- **Internal grid.** The solve runs on a grid of ``max(solve_rate, fps)`` Hz (60 Hz by
  default: on GRID's held-out training utterances 60, 75 and 100 Hz scored alike, 50 Hz a
  little worse) and is resampled linearly to the output frame times ``k / fps``; so a 40 ms
  phone never loses its target at 25 fps and lambda means the same at every output rate.
  A phone too short to own a grid frame still contributes its target (at tau = 0.5) to the
  nearest frame.
- **Weights.** ``D_t = n_i^-d_power`` for the n_i grid frames of phone i (d_power = 1, the
  paper's "equal total weight per phone", unless held-out tuning chose otherwise). The smoothness term is scaled to be independent of the grid and of each
  dimension's scale: ``lam * (tau0 * rate)^(2k-1) / weight_var_d`` with tau0 = 0.1 s, i.e. lam
  weighs the integrated squared k-th derivative, in units of a typical phone and of the
  dimension's spread, against the per-phone normalised target error.
- **Variance floor.** ``V_t >= var_floor * weight_var_d``.
- **Audio-visual lead.** Phone windows are moved ``av_lead_s`` earlier (lips lead sound),
  the same shift the build applied when it cut the occurrences.
- **Context.** cstv takes, per phone, the triphone statistics when their count >= min_count,
  else the left biphone's, else the phone's (silence pads both edges); a model whose
  ``contexts`` is not ``"paper"`` consults the class levels of ``animeme.animemes.CONTEXTS``
  in between (``class-triphone`` before the left biphone, ``class-biphone`` after it), or the
  ``additive`` level, whose targets are built per request for the contexts that need them
  (``animemes.Additive.predict``, from the phone's neighbours and the phones beyond them,
  V times ``additive_var``, the mean moved toward the paper
  rule's biphone/phone target by ``additive_blend``). citv takes the phone's,
  flat its constant mean/variance (Ezzat's MMM). ``dominance`` is a Cohen-Massaro blend of
  the flat targets (no solve). The level used is returned per phone.
- **Missing phones.** A phone the model has no data for is animated by its stand-in
  (``visemes.substitute``, reported per phone as ``substituted``); when the stand-in does not
  look alike (``visemes.looks_alike``), cstv multiplies its V by ``missing_var`` there, so the
  neighbours' animemes shape the phone through the smoothness term, and with
  ``missing_context = "skip"`` the neighbours take each other as context across it.
- **Beyond the paper** (each chosen on held-out data at build time, off when 0): sparse
  contexts shrunk toward their parent level (``shrink``, applied to the stored tables), and
  for cstv a **bilabial closure keypose**: the mean pose at the tightest lip closure of the
  context's P/B/M occurrences, added as a target held over +-closure_hold_s around its mean
  time, weighted ``closure_weight`` times the phone's frame weight. Averaging trajectories
  whose closures are not simultaneous fills the closure in; the keypose restores it.

Cost. A 10 s utterance is ~120 phones and ~600 grid frames of N ~ 20-50 dimensions: the
per-phone work is one pass over the phones (each distinct context looked up once), the
per-frame targets a few numpy calls on (J, N) arrays (no (J, 6, N) temporaries), and the
banded solve (``bench/synthesis.py`` prints its share).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from animeme.choice import Choice, choose, silence_unit
from animeme.errors import InvalidInput
from animeme.model import Model
from animeme.params import FPS_MAX, LAM_MAX, METHODS
from animeme.segments import Segment
from animeme.solver import smooth_solve
from animeme.targets import dominance, targets
from animeme.visemes import substitute

TAU0_S = 0.1


@dataclass
class Synthesis:
    """The result of one synthesis."""

    times: np.ndarray                 # (T,) seconds
    weights: np.ndarray               # (T, N) basis weights
    model: Model = field(repr=False)  # decodes ``values`` on first use
    phones: list[tuple[str, float, float]]   # (unit, start, end) as solved (the tiling)
    levels: list[str]                 # per phone, the context level that answered
    method: str
    fps: float
    duration: float
    inventory: str = "phones"
    clipped: float = 0.0              # share of weight samples the bounds changed by > 1 %
    lam: float | None = None
    extras: dict = field(default_factory=dict)
    channels: tuple[str, ...] = ()    # names of ``values``' columns (default: the model's)
    driven: np.ndarray | None = field(default=None, repr=False)   # (T, C') from animeme.drive
    subs: dict = field(default_factory=dict)   # {position: (asked, used)}: stand-ins

    def __post_init__(self) -> None:
        if not self.channels:
            self.channels = tuple(self.model.channels)

    @cached_property
    def values(self) -> np.ndarray:
        """(T, C) channel values (decoded from the weights on first use: a landmark model has
        ~1400 channels, and a GLB carries the weights, not the points); after
        ``animeme.drive.drive``, the avatar's curves (``channels`` names their columns)."""
        return self.model.decode(self.weights) if self.driven is None else self.driven

    @cached_property
    def segments(self) -> list[dict]:
        """Per phone ``{"phoneme", "start", "end", "context"}`` (times to 6 decimals), and
        ``"substituted"`` with the stand-in where the model had no data for the phone asked
        (built on first use: tuning, evaluation and a GLB never read them)."""
        segs = [{"phoneme": p, "start": round(s, 6), "end": round(e, 6), "context": lv}
                for (p, s, e), lv in zip(self.phones, self.levels)]
        for i, (asked, used) in self.subs.items():   # say what was asked and what stood in for it
            segs[i]["phoneme"], segs[i]["substituted"] = asked, used
        return segs


def _tile(segments: Sequence, inventory: str) -> list[tuple[str, float, float]]:
    """Segments as (unit, start, end) tiling [0, end]; gaps become silence.

    Parameters
    ----------
    segments : ``Segment`` objects or (unit, start_s, end_s) tuples, sorted.
    inventory : the unit inventory (names the silence unit that fills gaps).

    Returns
    -------
    phones : (unit, start, end) per phone; a start before the previous end is moved to it,
        an end before its start to the start (so the phones never overlap).
    """
    sil = silence_unit(inventory)
    out: list[tuple[str, float, float]] = []
    append = out.append
    t = 0.0                                   # end of the tiling so far
    for sg in segments:
        ph, s, e = (sg.phoneme, sg.start, sg.end) if isinstance(sg, Segment) else sg
        if s > t + 1e-6:
            append((sil, t, s))
        if t > s:                             # s = max(s, t), keeping s's own type on ties
            s = t
        if s > e:                             # e = max(e, s)
            e = s
        append((ph, s, e))
        t = e
    return out


def _check_units(model: Model, phones: list[tuple[str, float, float]], inventory: str):
    """Phones with each unit the model has no data for replaced by a visually close one.

    Returns (phones, substitutions) with substitutions {position: (asked, used)}. A unit with
    no close stand-in (or any unknown viseme label) is an InvalidInput naming it and listing
    the model's units.
    """
    if inventory not in model.inventories:
        raise InvalidInput(f"`inventory` {inventory!r} is not in model {model.name!r}; "
                           f"available: {sorted(model.inventories)}")
    units = model.inventories[inventory].phone.index()          # unit -> row, built once
    if units.keys() >= {p[0] for p in phones}:                   # the usual case: all known
        return phones, {}
    out, subs = [], {}
    for i, (p, s, e) in enumerate(phones):
        if p not in units:
            used = substitute(p, set(units)) if inventory == "phones" else None
            if used is None:
                raise InvalidInput(f"`phonemes`: {p!r} has no data in model {model.name!r} "
                                   f"(inventory {inventory}); its units are: {' '.join(sorted(units))}")
            subs[i] = (p, used)
            p = used
        out.append((p, s, e))
    return out, subs


def _resampler(t_in: np.ndarray, t_out: np.ndarray):
    """``resample(y)``: (T_out, N) linear interpolation of ``y`` (on the even grid ``t_in``)
    at ``t_out``, its indices computed once (tuning resamples the same grid per lambda).

    When every output time is a grid time (the grid rate a whole multiple of fps, both grids
    from 0) the frames are read directly.
    """
    if t_in.size == t_out.size and np.allclose(t_in, t_out):
        return lambda y: y
    rate = 1.0 / (t_in[1] - t_in[0]) if t_in.size > 1 else 1.0
    step = max(1, round((t_out[1] - t_out[0]) * rate)) if t_out.size > 1 else 1
    last = (t_out.size - 1) * step
    if last < t_in.size and np.array_equal(t_out, t_in[:last + 1:step]):
        return lambda y: y[:last + 1:step]
    pos = np.clip((t_out - t_in[0]) * rate, 0, t_in.size - 1)
    i0 = np.minimum(np.floor(pos).astype(int), max(t_in.size - 2, 0))
    i1 = np.minimum(i0 + 1, t_in.size - 1)
    f = (pos - i0)[:, None]
    g = 1 - f
    return lambda y: y[i0] * g + y[i1] * f


@dataclass
class _Plan:
    """Everything of a synthesis that does not depend on lambda: the tiled phones, the
    context picks, the grids and Eq. 2's data terms (a, b), or the dominance curves."""

    phones: list[tuple[str, float, float]]
    subs: dict
    choice: Choice
    t: np.ndarray                     # (J,) solve grid
    t_out: np.ndarray                 # (T,) output frame times
    resample: object                  # solve grid -> output frames (``_resampler``)
    rate: float
    duration: float
    a: np.ndarray | None = None       # (J, N) sum D/V
    b: np.ndarray | None = None       # (J, N) sum D mu/V
    y: np.ndarray | None = None       # (T, N) dominance curves (no solve)


def _plan(model: Model, segments: Sequence, fps: float, method: str, inventory: str,
          n_frames: int | None) -> _Plan:
    """Validate the request once and build what every lambda shares."""
    if method not in METHODS:
        raise InvalidInput(f"`method` must be one of {', '.join(METHODS)}; got {method!r}")
    if isinstance(fps, bool) or not isinstance(fps, (int, float)) or not (0 < fps <= FPS_MAX):
        raise InvalidInput(f"`fps` must be a number in (0, {FPS_MAX:g}], got {fps!r}")
    if not segments:
        raise InvalidInput("`phonemes` must not be empty")
    phones, subs = _check_units(model, _tile(segments, inventory), inventory)
    duration = phones[-1][2]
    if n_frames is None:
        n_frames = max(1, int(np.ceil(duration * fps - 1e-9)))
    t_out = np.arange(n_frames) / fps
    rate = max(float(model.params.solve_rate), float(fps))
    J = max(2, int(np.ceil(max(duration, t_out[-1]) * rate - 1e-9)) + 1)
    t = np.arange(J) / rate
    lead = float(model.params.av_lead_s)
    choice = choose(model, phones, subs, method, inventory)
    plan = _Plan(phones, subs, choice, t, t_out, _resampler(t, t_out), rate, float(duration))
    if method == "dominance":
        plan.y = dominance(model, phones, choice, t_out, lead)
    else:
        plan.a, plan.b = targets(model, phones, choice, t, lead)
    return plan


def _check_lam(lam) -> None:
    if lam is not None and (isinstance(lam, bool) or not np.isfinite(lam)
                            or not 0 <= lam <= LAM_MAX):
        raise InvalidInput(f"`lam` (lambda) must be a number from 0 to {LAM_MAX:g}, got {lam!r}")


def _solve(model: Model, plan: _Plan, method: str, lam: float | None) -> tuple[np.ndarray, float | None]:
    """(T, N) weights before clipping, and the lambda used (None for dominance)."""
    if plan.y is not None:
        return plan.y, None
    k = int(model.params.diff_order)
    used_lam = float(model.lam[method] if lam is None else lam)
    lam_d = used_lam * (TAU0_S * plan.rate) ** (2 * k - 1) / model.weight_var
    return plan.resample(smooth_solve(plan.a, plan.b, lam_d, k)), used_lam


def _clip(model: Model, y: np.ndarray) -> tuple[np.ndarray, float]:
    """Weights clipped to the bounds, and the share of samples the bounds moved by > 1 %.

    A weights model's channels that speech does not drive (``animeme.avatar``: the upper
    face, channels the phones do not explain) are held at the speaker's rest.
    """
    W = np.clip(y, model.lower, model.upper, out=np.empty(y.shape))    # C order, whatever y's
    span = np.maximum(model.upper - model.lower, 1e-12)
    moved = W - y
    clipped = float(np.count_nonzero(np.abs(moved, out=moved) > 0.01 * span) / W.size)
    if model.avatar is not None and model.kind == "weights":
        still = ~np.asarray(model.avatar.speech, dtype=bool)
        W[:, still] = model.neutral[still]          # identity basis: weights are the channels
    return W, clipped


def synthesize(model: Model, segments: Sequence, fps: float = 60.0, method: str = "cstv",
               lam: float | None = None, inventory: str = "phones",
               n_frames: int | None = None) -> Synthesis:
    """Synthesise basis-weight curves for timed phones.

    Parameters
    ----------
    model : the built model.
    segments : ``Segment`` list (from ``animeme.segments.parse_phonemes``) or (unit, start_s,
        end_s) tuples, sorted and non-overlapping; gaps are filled with silence.
    fps : output frame rate (> 0); frame k is at ``k / fps``.
    method : one of METHODS.
    lam : override the model's lambda for this method (>= 0).
    inventory : "phones" or a model's "visemes:SCHEME" inventory (viseme-labelled input).
    n_frames : output frame count (default ``ceil(duration * fps)``, at least 1).
    """
    _check_lam(lam)
    plan = _plan(model, segments, fps, method, inventory, n_frames)
    y, used_lam = _solve(model, plan, method, lam)
    W, clipped = _clip(model, y)
    return Synthesis(plan.t_out, W, model, plan.phones, plan.choice.levels, method, float(fps),
                     plan.duration, inventory, clipped, used_lam, subs=plan.subs)


def weights_for_lambdas(model: Model, segments: Sequence, fps: float, method: str,
                        lams: Sequence[float], n_frames: int | None = None) -> list[np.ndarray]:
    """``synthesize(...).weights`` for each lambda of ``lams``, with the targets built once.

    For held-out tuning (``animeme.tuning``): the same numbers as one ``synthesize`` per
    lambda, at the cost of one target assembly and ``len(lams)`` solves.
    """
    for lam in lams:
        _check_lam(lam)
    plan = _plan(model, segments, fps, method, "phones", n_frames)
    return [_clip(model, _solve(model, plan, method, lam)[0])[0] for lam in lams]
