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
  else the left biphone's, else the phone's (silence pads both edges). citv takes the phone's,
  flat its constant mean/variance (Ezzat's MMM). ``dominance`` is a Cohen-Massaro blend of
  the flat targets (no solve). The level used is returned per phone.
- **Beyond the paper** (each chosen on held-out data at build time, off when 0): sparse
  contexts shrunk toward their parent level (``shrink``, applied to the stored tables), and
  for cstv a **bilabial closure keypose**: the mean pose at the tightest lip closure of the
  context's P/B/M occurrences, added as a target held over +-closure_hold_s around its mean
  time, weighted ``closure_weight`` times the phone's frame weight. Averaging trajectories
  whose closures are not simultaneous fills the closure in; the keypose restores it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from animeme.animemes import GRID, LEVELS, N_COEF, context_keys, fallback, neighbours
from animeme.errors import InvalidInput
from animeme.model import Model
from animeme.phones import SIL
from animeme.segments import Segment
from animeme.solver import smooth_solve
from animeme.visemes import SCHEMES, substitute

METHODS = ("cstv", "citv", "flat", "dominance")
FPS_MAX = 1000.0               # the output frame rates synthesis accepts: (0, FPS_MAX]
TAU0_S = 0.1
_POW = np.arange(N_COEF)


@dataclass
class Synthesis:
    """The result of one synthesis."""

    times: np.ndarray                 # (T,) seconds
    weights: np.ndarray               # (T, N) basis weights
    model: Model = field(repr=False)  # decodes ``values`` on first use
    segments: list[dict]              # {"phoneme", "start", "end", "context"}
    method: str
    fps: float
    duration: float
    inventory: str = "phones"
    clipped: float = 0.0              # share of weight samples the bounds changed by > 1 %
    lam: float | None = None
    extras: dict = field(default_factory=dict)

    @cached_property
    def values(self) -> np.ndarray:
        """(T, C) channel values (decoded from the weights on first use: a landmark model has
        ~1400 channels, and a GLB carries the weights, not the points)."""
        return self.model.decode(self.weights)


def silence_unit(inventory: str) -> str:
    """The unit that stands for silence in ``inventory`` (``SIL``, or a scheme's label)."""
    if inventory == "phones":
        return SIL
    scheme = SCHEMES.get(inventory.split(":", 1)[-1])
    return scheme[SIL] if scheme else SIL


def _tile(segments: Sequence, inventory: str) -> list[tuple[str, float, float]]:
    """Segments as (unit, start, end) tiling [0, end]; gaps become silence."""
    sil = silence_unit(inventory)
    out: list[tuple[str, float, float]] = []
    t = 0.0
    for sg in segments:
        ph, s, e = (sg.phoneme, sg.start, sg.end) if isinstance(sg, Segment) else sg
        if s > t + 1e-6:
            out.append((sil, t, s))
        s = max(s, t)
        out.append((ph, s, max(e, s)))
        t = max(e, s)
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
    units = set(model.inventories[inventory].units)
    out, subs = [], {}
    for i, (p, s, e) in enumerate(phones):
        if p not in units:
            used = substitute(p, units) if inventory == "phones" else None
            if used is None:
                raise InvalidInput(f"`phonemes`: {p!r} has no data in model {model.name!r} "
                                   f"(inventory {inventory}); its units are: {' '.join(sorted(units))}")
            subs[i] = (p, used)
            p = used
        out.append((p, s, e))
    return out, subs


def _choose(model: Model, phones, method: str, inventory: str):
    """Per phone: (level name, table, row) by the context rule ``animemes.fallback``."""
    inv = model.inventories[inventory]
    names = [p[0] for p in phones]
    if method in ("flat", "dominance"):
        ix = inv.flat.index()
        return [("flat", inv.flat, ix[p]) for p in names]
    levels = LEVELS if method == "cstv" else ("phone",)
    tables = inv.levels
    picks = []
    for ctx in neighbours(names, silence_unit(inventory)):
        level, row = fallback(tables, context_keys(*ctx), model.params.min_count, levels)
        picks.append((level, tables[level], row))
    return picks


def _keyposes(model: Model, phones, picks, inventory: str) -> list[tuple[int, object, int]]:
    """(phone index, KeyLevel, row) of the closure keypose of every bilabial phone, by the
    same context rule, starting at the level its animeme came from."""
    kp = model.inventories[inventory].keyposes
    if not kp:
        return []
    names = [p[0] for p in phones]
    out = []
    for n, (ctx, pick) in enumerate(zip(neighbours(names, silence_unit(inventory)), picks)):
        found = fallback(kp, context_keys(*ctx), model.params.min_count,
                         LEVELS[LEVELS.index(pick[0]):])
        if found is not None:
            out.append((n, kp[found[0]], found[1]))
    return out


def _targets(model: Model, phones, picks, t: np.ndarray, lead: float, keys=()):
    """Per grid frame: a = sum D/V and b = sum D mu/V, (J, N) each.

    ``keys`` (from ``_keyposes``) add each bilabial's closure pose at its own time, weighted
    ``closure_weight`` times the phone's per-frame weight.
    """
    s = np.array([p[1] for p in phones]) - lead
    e = np.array([p[2] for p in phones]) - lead
    L, J = len(phones), t.shape[0]
    i = np.clip(np.searchsorted(e, t, side="right"), 0, L - 1)       # owning phone per frame
    dur = e - s
    with np.errstate(divide="ignore", invalid="ignore"):             # zero-length phones: tau 0.5
        tau = np.where(dur[i] > 0, np.clip((t - s[i]) / dur[i], 0.0, 1.0), 0.5)
    n = np.bincount(i, minlength=L)
    empty = np.flatnonzero(n == 0)
    # phones that own no grid frame add their tau=0.5 target to the nearest frame
    rate = 1.0 / (t[1] - t[0]) if J > 1 else 1.0
    near = np.clip(np.rint((0.5 * (s[empty] + e[empty]) - t[0]) * rate).astype(int), 0, J - 1)
    fi = np.concatenate([np.arange(J), near])
    pi = np.concatenate([i, empty])
    ti = np.concatenate([tau, np.full(empty.size, 0.5)])
    n[empty] = 1
    Dphone = n.astype(np.float64) ** -float(model.params.d_power)   # per frame of phone i
    D = Dphone[pi]
    mu, V = _eval_stats(model, picks, pi, ti)
    floor = model.params.var_floor * model.weight_var
    V = np.maximum(V, floor)
    w = D[:, None] / V
    a, b = w[:J].copy(), (w * mu)[:J]                    # the first J pairs are frames 0..J-1
    if empty.size:
        np.add.at(a, fi[J:], w[J:])
        np.add.at(b, fi[J:], (w * mu)[J:])
    cw = float(model.params.closure_weight)
    if keys and cw > 0:
        ph = np.array([k[0] for k in keys])
        pose = np.stack([k[1].pose[k[2]] for k in keys])
        kvar = np.maximum(np.stack([k[1].var[k[2]] for k in keys]), floor)
        tk = s[ph] + np.array([k[1].tau[k[2]] for k in keys]) * dur[ph]
        # hold the closure over +-closure_hold_s (a bilabial closure lasts tens of ms, and a
        # one-frame target could fall between output frames)
        h = int(round(float(model.params.closure_hold_s) * rate))
        offs = np.arange(-h, h + 1)
        fk = np.clip(np.rint((tk - t[0]) * rate).astype(int)[:, None] + offs, 0, J - 1)   # (K, H)
        wk = cw * Dphone[ph][:, None] / kvar
        wk = np.repeat(wk / offs.size, offs.size, axis=0)
        np.add.at(a, fk.ravel(), wk)
        np.add.at(b, fk.ravel(), wk * np.repeat(pose, offs.size, axis=0))
    return a, b


def _gather(picks, attr: str) -> np.ndarray:
    """Stack ``attr`` of every pick's row, one fancy index per table (not one per phone)."""
    first = getattr(picks[0][1], attr)
    out = np.empty((len(picks),) + first.shape[1:])
    by_table: dict[int, tuple[object, list[int], list[int]]] = {}
    for n, (_, table, row) in enumerate(picks):
        entry = by_table.setdefault(id(table), (table, [], []))
        entry[1].append(n)
        entry[2].append(row)
    for table, where, rows in by_table.values():
        out[where] = getattr(table, attr)[rows]
    return out


def _eval_stats(model: Model, picks, pi: np.ndarray, ti: np.ndarray):
    """mu and V (len(pi), N) for the (phone index, tau) pairs."""
    if all(p[0] == "flat" for p in picks):
        return _gather(picks, "mean")[pi], _gather(picks, "var")[pi]
    coef = _gather(picks, "coef")                                   # (L, 6, N)
    grid = _gather(picks, "var")                                    # (L, G, N)
    mu = np.einsum("jk,jkd->jd", ti[:, None] ** _POW, coef[pi])
    g = ti * (GRID - 1)
    g0 = np.minimum(np.floor(g).astype(int), GRID - 2)
    f = (g - g0)[:, None]
    V = grid[pi, g0] * (1 - f) + grid[pi, g0 + 1] * f
    return mu, V


def _dominance(model: Model, phones, picks, t: np.ndarray, lead: float) -> np.ndarray:
    """Cohen-Massaro: y(t) = sum_i g_i(t) T_i / sum_i g_i(t), g_i = exp(-theta (|t-c_i|/w_i)^c)
    (the dominance functions; ``g``, as ``D`` is the phone-length weight)."""
    theta = float(model.params.dominance_theta)
    c = float(model.params.dominance_c)
    T = _gather(picks, "mean")                                      # (L, N) flat targets
    s = np.array([p[1] for p in phones]) - lead
    e = np.array([p[2] for p in phones]) - lead
    centre, half = 0.5 * (s + e), np.maximum(0.5 * (e - s), 0.01)
    out = np.empty((t.size, T.shape[1]))
    for a in range(0, t.size, 2048):                                # bounded memory
        tt = t[a:a + 2048]
        dist = np.abs(tt[None, :] - centre[:, None]) / half[:, None]
        log_g = -theta * dist ** c
        log_g -= log_g.max(axis=0, keepdims=True)
        g = np.exp(log_g)
        out[a:a + 2048] = (g.T @ T) / g.sum(axis=0)[:, None]
    return out


def _resample(y: np.ndarray, t_in: np.ndarray, t_out: np.ndarray) -> np.ndarray:
    if t_in.size == t_out.size and np.allclose(t_in, t_out):
        return y
    rate = 1.0 / (t_in[1] - t_in[0]) if t_in.size > 1 else 1.0
    pos = np.clip((t_out - t_in[0]) * rate, 0, t_in.size - 1)
    i0 = np.minimum(np.floor(pos).astype(int), max(t_in.size - 2, 0))
    i1 = np.minimum(i0 + 1, t_in.size - 1)
    f = (pos - i0)[:, None]
    return y[i0] * (1 - f) + y[i1] * f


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
    if method not in METHODS:
        raise InvalidInput(f"`method` must be one of {', '.join(METHODS)}; got {method!r}")
    if isinstance(fps, bool) or not isinstance(fps, (int, float)) or not (0 < fps <= FPS_MAX):
        raise InvalidInput(f"`fps` must be a number in (0, {FPS_MAX:g}], got {fps!r}")
    if lam is not None and (isinstance(lam, bool) or not np.isfinite(lam) or lam < 0):
        raise InvalidInput(f"`lambda` must be a finite number >= 0, got {lam!r}")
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
    picks = _choose(model, phones, method, inventory)
    used_lam = None
    if method == "dominance":
        y = _dominance(model, phones, picks, t_out, lead)
    else:
        keys = _keyposes(model, phones, picks, inventory) if method == "cstv" else []
        a, b = _targets(model, phones, picks, t, lead, keys)
        k = int(model.params.diff_order)
        used_lam = float(model.lam[method] if lam is None else lam)
        lam_d = used_lam * (TAU0_S * rate) ** (2 * k - 1) / model.weight_var
        y = _resample(smooth_solve(a, b, lam_d, k), t, t_out)
    W = np.clip(y, model.lower, model.upper)
    span = np.maximum(model.upper - model.lower, 1e-12)
    clipped = float(np.mean(np.abs(W - y) > 0.01 * span))
    segs = [{"phoneme": p, "start": round(s, 6), "end": round(e, 6), "context": pk[0]}
            for (p, s, e), pk in zip(phones, picks)]
    for i, (asked, used) in subs.items():       # say what was asked and what stood in for it
        segs[i]["phoneme"], segs[i]["substituted"] = asked, used
    return Synthesis(t_out, W, model, segs, method, float(fps), float(duration),
                     inventory, clipped, used_lam)
