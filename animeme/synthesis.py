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
from dataclasses import dataclass, field, replace
from functools import cached_property

import numpy as np

from animeme.additive import OUTER_DEPTH
from animeme.animemes import context_keys, CONTEXTS, fallback, neighbours, PAPER_LEVELS
from animeme.tables import GRID, N_COEF
from animeme.errors import InvalidInput
from animeme.model import Model
from animeme.params import FPS_MAX, LAM_MAX, METHODS
from animeme.phones import SIL
from animeme.segments import Segment
from animeme.solver import smooth_solve
from animeme.visemes import SCHEMES, looks_alike, substitute

TAU0_S = 0.1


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
    channels: tuple[str, ...] = ()    # names of ``values``' columns (default: the model's)
    driven: np.ndarray | None = field(default=None, repr=False)   # (T, C') from animeme.drive

    def __post_init__(self) -> None:
        if not self.channels:
            self.channels = tuple(self.model.channels)

    @cached_property
    def values(self) -> np.ndarray:
        """(T, C) channel values (decoded from the weights on first use: a landmark model has
        ~1400 channels, and a GLB carries the weights, not the points); after
        ``animeme.drive.drive``, the avatar's curves (``channels`` names their columns)."""
        return self.model.decode(self.weights) if self.driven is None else self.driven


def silence_unit(inventory: str) -> str:
    """The unit that stands for silence in ``inventory`` (``SIL``, or a scheme's label)."""
    if inventory == "phones":
        return SIL
    scheme = SCHEMES.get(inventory.split(":", 1)[-1])
    return scheme[SIL] if scheme else SIL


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


def context_levels(model: Model, inventory: str) -> tuple[str, ...]:
    """The levels cstv consults in ``inventory``, most specific first: the model's
    ``Params.contexts``; the paper's (triphone, biphone, phone) for an inventory that lacks a
    level of it (a viseme inventory has no class or additive tables: without this, a viseme
    triphone the corpus never had would drop past its biphone to the bare unit)."""
    levels = CONTEXTS[model.params.contexts]
    tables = model.inventories[inventory].levels
    return levels if all(lv in tables for lv in levels) else PAPER_LEVELS


def _contexts(model: Model, phones, subs: dict, method: str,
              inventory: str) -> tuple[list[tuple[str, str, str]], list[tuple[str, ...]]]:
    """``(prev, unit, next)`` per phone (silence pads both ends), and the phones beyond those
    neighbours ``(prev2, next2, prev3, ...)``, ``animemes.OUTER_DEPTH`` each way (the additive
    level's outer pose slopes read them). With cstv and ``missing_context = "skip"``, a phone
    standing in for one it does not look like (the phones ``_missing_scale`` lets the
    neighbours shape) is no one's context: its neighbours see each other across it."""
    names = [p[0] for p in phones]
    edge = silence_unit(inventory)
    skip = set(_near(subs)) if method == "cstv" and model.params.missing_context == "skip" else ()
    keep = [i for i in range(len(names)) if i not in skip]
    D = OUTER_DEPTH
    pad = [edge] * (D + 1) + [names[i] for i in keep] + [edge] * (D + 1)   # kept m at m + D + 1
    at = np.arange(len(names))
    before = np.searchsorted(keep, at, side="left").tolist()     # kept phones before i
    after = np.searchsorted(keep, at, side="right").tolist()     # index in keep of the first after i
    ctx = [(pad[k + D], ph, pad[j + D + 1]) for ph, k, j in zip(names, before, after)]
    outer = [tuple(q for d in range(2, D + 2) for q in (pad[k - d + D + 1], pad[j + d + D]))
             for k, j in zip(before, after)]
    return ctx, outer


def _choose(model: Model, phones, method: str, inventory: str, contexts=None, outer=None):
    """Per phone: (level name, table, row) by the context rule ``animemes.fallback``.

    ``contexts``: per phone (prev, unit, next) (``_contexts``; default its neighbours), and
    ``outer`` the phones beyond them (``_contexts``; default silence), which only an additive
    target reads. Each distinct context (the phone alone for citv) is looked up once.
    """
    inv = model.inventories[inventory]
    names = [p[0] for p in phones]
    ctxs = contexts if contexts is not None else neighbours(names, silence_unit(inventory))
    if method in ("flat", "dominance"):
        ix = inv.flat.index()
        return [("flat", inv.flat, ix[p]) for p in names]
    levels = context_levels(model, inventory) if method == "cstv" else ("phone",)
    tables = inv.levels
    min_count = model.params.min_count
    by_context = method == "cstv"                               # citv reads the phone alone
    seen: dict = {}
    picks = []
    for ctx in ctxs:
        key = ctx if by_context else ctx[1]
        pick = seen.get(key)
        if pick is None:
            level, row = fallback(tables, context_keys(*ctx), min_count, levels)
            pick = seen[key] = (level, tables[level], row)
        picks.append(pick)
    add = [n for n, pick in enumerate(picks) if pick[0] == "additive"]
    if add:                            # one table of this request's additive targets
        keys = [(ctxs[n], None if outer is None else outer[n]) for n in add]
        rows = {k: r for r, k in enumerate(dict.fromkeys(keys))}
        table = inv.additive.predict([c for c, _ in rows], inv.flat,
                                     None if outer is None else [o for _, o in rows])
        w = float(model.params.additive_blend)
        coef = table.coef
        if w != 1.0:                   # toward the paper rule's target below the triphone
            coef = coef.copy()
            for (ctx, _), r in rows.items():
                level, row = fallback(tables, context_keys(*ctx), min_count, ("biphone", "phone"))
                coef[r] = w * coef[r] + (1.0 - w) * tables[level].coef[row]
        table = replace(table, coef=coef, var=table.var * float(model.params.additive_var))
        for n, k in zip(add, keys):
            picks[n] = ("additive", table, rows[k])
    return picks


def _keyposes(model: Model, phones, picks, inventory: str, contexts=None) -> list[tuple[int, object, int]]:
    """(phone index, KeyLevel, row) of the closure keypose of every bilabial phone, by the
    same context rule (``contexts``: ``_contexts``; default the neighbours), starting at the
    level its animeme came from.

    Only units with a phone-level keypose are looked up: every keypose level groups the same
    bilabial occurrences (``animemes._key_levels``), so no other unit has one at any level.
    """
    kp = model.inventories[inventory].keyposes
    if not kp:
        return []
    names = [p[0] for p in phones]
    contexts = contexts if contexts is not None else neighbours(names, silence_unit(inventory))
    has = kp["phone"].index() if "phone" in kp else None      # None: look every phone up
    min_count = model.params.min_count
    order = context_levels(model, inventory)      # keyposes exist at the paper's levels only
    out = []
    for n, ph in enumerate(names):
        if has is not None and ph not in has:
            continue
        found = fallback(kp, context_keys(*contexts[n]), min_count, order[order.index(picks[n][0]):])
        if found is not None:
            out.append((n, kp[found[0]], found[1]))
    return out


def _targets(model: Model, phones, picks, t: np.ndarray, lead: float, keys=(), v_scale=None):
    """Per grid frame: a = sum D/V and b = sum D mu/V, (J, N) each.

    These are the data terms of Eq. 2's normal equations, ``(diag(a) + lam K) y = b``: D is
    the phone-length weight ``n_i^-d_power`` of a frame of phone i (n_i frames), mu and V the
    animeme's mean and (floored) variance at the frame's normalised time tau in its phone.
    ``keys`` (from ``_keyposes``) add each bilabial's closure pose at its own time, weighted
    ``closure_weight`` times the phone's per-frame weight.

    Parameters
    ----------
    model : the model (its parameters and weight variance).
    phones : (unit, start, end) per phone, tiling the utterance (``_tile``).
    picks : per phone (level, table, row), from ``_choose``.
    t : (J,) grid frame times, evenly spaced from 0.
    lead : audio-visual lead (s): phone windows move this much earlier.
    keys : (phone index, KeyLevel, row) closure keyposes, from ``_keyposes``.
    v_scale : (L,) factor on each phone's (floored) V, or None (``_missing_scale``).

    Returns
    -------
    a, b : (J, N) arrays.
    """
    s = np.array([p[1] for p in phones]) - lead
    e = np.array([p[2] for p in phones]) - lead
    L, J = len(phones), t.shape[0]
    i = np.searchsorted(e, t, side="right")                         # owning phone per frame
    np.minimum(i, L - 1, out=i)
    dur = e - s
    di = dur[i]
    with np.errstate(divide="ignore", invalid="ignore"):             # zero-length phones: tau 0.5
        tau = np.where(di > 0, np.clip((t - s[i]) / di, 0.0, 1.0), 0.5)
    n = np.bincount(i, minlength=L)
    empty = np.flatnonzero(n == 0)
    # (phone, tau) pairs: frames 0..J-1, then each phone that owns no grid frame at tau 0.5
    pi, ti = i, tau
    if empty.size:
        pi, ti = np.concatenate([i, empty]), np.concatenate([tau, np.full(empty.size, 0.5)])
    n[empty] = 1
    Dphone = n.astype(np.float64) ** -float(model.params.d_power)   # D per frame of phone i
    mu, V = _eval_stats(model, picks, pi, ti)                        # (J + E, N) each
    floor = model.params.var_floor * model.weight_var
    np.maximum(V, floor, out=V)
    if v_scale is not None:
        V *= v_scale[pi][:, None]
    # per (phone, tau) pair: ab[:, 0] = D / V (its part of a), ab[:, 1] = D mu / V (of b)
    ab = np.empty((pi.size, 2, mu.shape[1]))
    np.divide(Dphone[pi][:, None], V, out=ab[:, 0])
    np.multiply(ab[:, 0], mu, out=ab[:, 1])
    frames = ab.reshape(pi.size, -1)                  # (J + E, 2N): row j holds a_j and b_j
    rate = 1.0 / (t[1] - t[0]) if J > 1 else 1.0
    if empty.size:
        # phones that own no grid frame add their tau=0.5 target to the nearest frame
        near = np.clip(np.rint((0.5 * (s[empty] + e[empty]) - t[0]) * rate).astype(int), 0, J - 1)
        np.add.at(frames, near, frames[J:].copy())
    cw = float(model.params.closure_weight)
    if keys and cw > 0:
        ph = np.array([k[0] for k in keys])
        pose = np.array([k[1].pose[k[2]] for k in keys])           # (K, N) closure poses
        kvar = np.maximum(np.array([k[1].var[k[2]] for k in keys]), floor)
        tk = s[ph] + np.array([k[1].tau[k[2]] for k in keys]) * dur[ph]
        # hold the closure over +-closure_hold_s (a bilabial closure lasts tens of ms, and a
        # one-frame target could fall between output frames): H frames of D / (V H) each
        h = int(round(float(model.params.closure_hold_s) * rate))
        offs = np.arange(-h, h + 1)
        fk = np.clip(np.rint((tk - t[0]) * rate).astype(int)[:, None] + offs, 0, J - 1)   # (K, H)
        wk = cw * Dphone[ph][:, None] / kvar / offs.size
        np.add.at(frames, fk.ravel(), np.repeat(np.hstack([wk, wk * pose]), offs.size, axis=0))
    return ab[:J, 0], ab[:J, 1]


def _gather(picks, *attrs: str) -> list[np.ndarray]:
    """Stack each of ``attrs`` over the picks' rows, one fancy index per table (not per pick).

    ``picks`` are (level, table, row) tuples; returns float64 arrays (len(picks), ...).
    """
    groups: dict[int, tuple[object, list[int], list[int]]] = {}
    for n, (_, table, row) in enumerate(picks):
        g = groups.get(id(table))
        if g is None:
            g = groups[id(table)] = (table, [], [])
        g[1].append(n)
        g[2].append(row)
    if len(groups) == 1:
        ((table, _, rows),) = groups.values()
        return [np.asarray(getattr(table, a)[rows], dtype=np.float64) for a in attrs]
    out = [np.empty((len(picks),) + getattr(picks[0][1], a).shape[1:]) for a in attrs]
    for table, where, rows in groups.values():
        where, rows = np.array(where), np.array(rows)
        for o, a in zip(out, attrs):
            o[where] = getattr(table, a)[rows]
    return out


def _eval_stats(model: Model, picks, pi: np.ndarray, ti: np.ndarray):
    """mu and V, (len(pi), N) each, of phone ``pi[j]``'s statistics at tau ``ti[j]``.

    mu(tau) is the animeme's mean quintic (4.2), ``sum_k coef_k tau^k`` by Horner's rule;
    V(tau) is linear between its G grid points. Flat statistics are constant in tau.
    """
    if all(p[0] == "flat" for p in picks):
        mean, var = _gather(picks, "mean", "var")                   # (L, N) each
        return np.take(mean, pi, axis=0), np.take(var, pi, axis=0)
    coef, grid = _gather(picks, "coef", "var")                      # (L, 6, N), (L, G, N)
    tau = ti[:, None]
    mu = np.take(coef[:, N_COEF - 1], pi, axis=0)
    for k in range(N_COEF - 2, -1, -1):
        mu *= tau
        mu += np.take(coef[:, k], pi, axis=0)
    g = ti * (GRID - 1)
    g0 = np.minimum(np.floor(g).astype(int), GRID - 2)              # grid interval of tau
    f = (g - g0)[:, None]
    grid = grid.reshape(-1, grid.shape[2])                          # row l G + g: V(tau_g) of l
    r = pi * GRID + g0
    V = np.take(grid, r, axis=0)
    V *= 1 - f
    V += np.take(grid, r + 1, axis=0) * f
    return mu, V


def _dominance(model: Model, phones, picks, t: np.ndarray, lead: float) -> np.ndarray:
    """Cohen-Massaro: y(t) = sum_i g_i(t) T_i / sum_i g_i(t), g_i = exp(-theta (|t-c_i|/w_i)^c)
    (the dominance functions; ``g``, as ``D`` is the phone-length weight)."""
    theta = float(model.params.dominance_theta)
    c = float(model.params.dominance_c)
    (T,) = _gather(picks, "mean")                                   # (L, N) flat targets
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
    picks: list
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
    contexts, outer = _contexts(model, phones, subs, method, inventory)
    picks = _choose(model, phones, method, inventory, contexts, outer)
    plan = _Plan(phones, subs, picks, t, t_out, _resampler(t, t_out), rate, float(duration))
    if method == "dominance":
        plan.y = _dominance(model, phones, picks, t_out, lead)
    else:
        # the keyposes only matter when they carry weight
        keys = (_keyposes(model, phones, picks, inventory, contexts)
                if method == "cstv" and model.params.closure_weight > 0 else [])
        plan.a, plan.b = _targets(model, phones, picks, t, lead, keys,
                                  _missing_scale(model, subs, len(phones)) if method == "cstv" else None)
    return plan


def _near(subs: dict) -> list[int]:
    """Positions of ``subs`` ({position: (asked, used)}) whose stand-in does not look alike
    (``visemes.looks_alike``): the phones the missing-phone rule lets the neighbours shape."""
    return [i for i, (asked, used) in subs.items() if not looks_alike(asked, used)]


def _missing_scale(model: Model, subs: dict, n: int) -> np.ndarray | None:
    """(n,) factor on each phone's V: ``Params.missing_var`` for a phone whose stand-in does not
    look alike (``visemes.looks_alike``), else 1; None when no phone needs one."""
    k = float(model.params.missing_var)
    near = _near(subs)
    if k == 1.0 or not near:
        return None
    scale = np.ones(n)
    scale[near] = k
    return scale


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
    segs = [{"phoneme": p, "start": round(s, 6), "end": round(e, 6), "context": pk[0]}
            for (p, s, e), pk in zip(plan.phones, plan.picks)]
    for i, (asked, used) in plan.subs.items():   # say what was asked and what stood in for it
        segs[i]["phoneme"], segs[i]["substituted"] = asked, used
    return Synthesis(plan.t_out, W, model, segs, method, float(fps), plan.duration,
                     inventory, clipped, used_lam)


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
