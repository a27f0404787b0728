"""A synthesis as an avatar's curves: the request fields ``blinks``, ``seed``, ``intensity``
and ``channels`` (docs/formats.md).

Weights models (``animeme.avatar`` holds what the build learned):

- every channel is ``clip(intensity * gain * (score - rest), 0, 1)``, rest the speaker's mean
  score in the capture's silences (``Model.neutral``): silence is the avatar's neutral; gain
  puts a MediaPipe capture's scores on ARKit's scale (``animeme.arkit.arkit_gains``: 1.9 on
  jawOpen, 16 on mouthFunnel, ...; 1 for an ARKit capture);
- the lips seal on P, B and M: mouthClose is raised to jawOpen over each bilabial's closure,
  timed from its phone (``animeme.arkit.seal_lips``);
- channels speech does not drive (``speech_mask``: the upper face, channels the phones do not
  explain on held-out data) are 0, plus, on ``eyeBlinkLeft``/``eyeBlinkRight``, the seeded
  blink layer (``animeme.avatar.blink_times``): full blinks, by default at a natural rate
  (``blink_rate``, 17 a minute, ~130 ms each), or at the speaker's own (``"speaker"``);
- ``channels``: ``"model"`` the model's channels; ``"visemes"`` the 15 Oculus/Meta visemes
  (``animeme.visemes.OCULUS_VISEMES``); ``"both"`` the model's followed by the visemes.

**Visemes from the same synthesis.** Each viseme class has a pose: the count-weighted mean,
over the model's phones of that class (``animeme.visemes.OCULUS``), of the phone's flat mean
made neutral-relative on the speech channels; ``viseme_sil`` is the rest (0). Per frame the
weights ``w`` (15, >= 0, summing to 1) are the least-squares fit of the frame's
neutral-relative speech channels by the poses over the simplex, non-zero only on
``viseme_sil`` and the classes of the frame's phone and its two neighbours (coarticulation
spans them; a viseme two phones away would fit tracker noise), with a small pull
(``VISEME_PRIOR``) toward the frame's own class (poses of some classes are alike, e.g. DD
and nn; the pull decides between them). ``simplex_qp`` solves the <= 4-variable problems
exactly, all frames at once; those fits start the solve over time
(``animeme.viseme_track``): the same objective plus the method's smoothness penalty on every
viseme's track, on the simplex, with viseme_PP / viseme_FF held >= 0.5 mid-phone on every
P/B/M and F/V. So the visemes move as the solved trajectory does, no faster than speech. ``intensity`` scales the 14 speaking visemes (each clipped to 1) and ``viseme_sil``
takes what is left of 1 (0 if nothing is).

Points models: ``intensity`` scales the displacement from the neutral face (the basis
weights about the neutral face's own); ``blinks`` and the viseme channel sets need a weights
model (an InvalidInput names the field).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from animeme.arkit import arkit_gains, seal_curve, seal_lips
from animeme.avatar import (BLINK_CHANNELS, BLINK_RATE_MAX, NATURAL_RATE_PER_MIN, blink_curve,
                            blink_times, natural_blinks, speech_mask)
from animeme.errors import InvalidInput
from animeme.model import Model
from animeme.synthesis import Synthesis
from animeme.viseme_track import PP_FLOOR, track
from animeme.visemes import OCULUS, OCULUS_VISEMES, SCHEMES, substitute

CHANNEL_SETS = ("model", "visemes", "both")
SEED_MAX = 2**31 - 1
INTENSITY_MAX = 2.0
VISEME_PRIOR = 0.05      # pull toward the frame's own class, x the mean squared pose size
VISEME_LAM = 30.0        # smoothness of the viseme tracks at 60 fps, x the mean squared pose size
REST_FADE_S = 0.3        # an idle clip's fade from the line's last frame to rest
FLOORED = ("viseme_PP", "viseme_FF")   # lip contacts: held >= PP_FLOOR mid-phone


def check_blink_rate(blink_rate: float | str) -> None:
    """``blink_rate``: blinks a minute in 0..BLINK_RATE_MAX, or ``"speaker"``."""
    if blink_rate == "speaker":
        return
    if (isinstance(blink_rate, bool) or not isinstance(blink_rate, (int, float, np.floating))
            or not np.isfinite(blink_rate) or not 0 <= blink_rate <= BLINK_RATE_MAX):
        raise InvalidInput(f"`blink_rate` must be blinks per minute in [0, {BLINK_RATE_MAX:g}] or "
                           f"\"speaker\" (the capture speaker's own), got {blink_rate!r}")


def check_options(model: Model, blinks: bool | None, seed: int, intensity: float,
                  channels: str, blink_rate: float | str = NATURAL_RATE_PER_MIN) -> bool:
    """Validate the drive options once; return whether blinks are on."""
    check_blink_rate(blink_rate)
    if blinks is not None and not isinstance(blinks, bool):
        raise InvalidInput(f"`blinks` must be true, false or null, got {blinks!r}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= seed <= SEED_MAX:
        raise InvalidInput(f"`seed` must be an integer in 0..{SEED_MAX}, got {seed!r}")
    if (isinstance(intensity, bool) or not isinstance(intensity, (int, float, np.floating))
            or not np.isfinite(intensity) or not 0 <= intensity <= INTENSITY_MAX):
        raise InvalidInput(f"`intensity` must be a number in [0, {INTENSITY_MAX:g}], got {intensity!r}")
    if channels not in CHANNEL_SETS:
        raise InvalidInput(f"`channels` must be one of {', '.join(CHANNEL_SETS)}; got {channels!r}")
    if model.kind != "weights":
        if blinks:
            raise InvalidInput(f"`blinks`: model {model.name!r} is a points model (no eyelid "
                               "channels); allowed: false or null")
        if channels != "model":
            raise InvalidInput(f"`channels` {channels!r} needs a weights (blendshape) model; "
                               f"model {model.name!r} is a points model: allowed: model")
        return False
    stats = model.avatar.blinks if model.avatar is not None else None
    if blinks and stats is None:
        raise InvalidInput(f"`blinks`: model {model.name!r} has no blink statistics (its capture "
                           "has no eyeBlink channels, or it was built before blinks were "
                           "learned); allowed: false or null")
    return stats is not None if blinks is None else blinks


def drive(syn: Synthesis, blinks: bool | None = None, seed: int = 0, intensity: float = 1.0,
          channels: str = "model", blink_rate: float | str = NATURAL_RATE_PER_MIN,
          rest_from: float | None = None) -> Synthesis:
    """The synthesis as the avatar's curves (a new ``Synthesis``; ``values`` and ``channels``
    are the output's, ``extras`` records the options and the blinks placed).

    Parameters
    ----------
    syn : a ``synthesize`` result.
    blinks : add the blink layer (None: when the model has blink statistics).
    seed : 0..2**31-1; the same request and seed give the same blinks.
    intensity : 0..2, scales the speech channels' displacement from neutral.
    channels : "model", "visemes" or "both".
    blink_rate : blinks a minute (natural widths), or "speaker": the capture speaker's own
        rate and widths (``Model.avatar.blinks``).
    rest_from : a time (s) after which the face idles: the speech channels fade to rest over
        ``REST_FADE_S`` (a clip of idle after a line; blinks go on).
    """
    model = syn.model
    on = check_options(model, blinks, seed, intensity, channels, blink_rate)
    k = float(intensity)
    extras = {"intensity": k, "seed": int(seed), "channel_set": channels, "blinks": [],
              "blink_rate": blink_rate}
    if model.kind != "weights":
        return replace(syn, weights=_scale_points(model, syn.weights, k), extras=extras)
    rel = np.clip(np.asarray(syn.values, dtype=np.float64) - model.neutral, 0.0, 1.0)
    speech = speech_mask(model)
    rel[:, ~speech] = 0.0
    if rest_from is not None:
        x = np.clip((syn.times - rest_from) / REST_FADE_S, 0.0, 1.0)
        rel *= (np.cos(0.5 * np.pi * x) ** 2)[:, None]
    cols, names = [], []
    if channels in ("model", "both"):
        out = np.clip(k * rel * np.asarray(arkit_gains(model.channels, model.meta.get("source"))),
                      0.0, 1.0)
        seal_lips(out, model.channels, seal_curve(syn.times, syn.segments, syn.fps))
        if on:
            stats = (model.avatar.blinks if blink_rate == "speaker"
                     else natural_blinks(float(blink_rate), model.avatar.blinks))
            placed = blink_times(stats, syn.duration, syn.segments, int(seed))
            extras["blinks"] = [{"time": round(c, 4), "width": round(w, 4)} for c, w in placed]
            lid = blink_curve(syn.times, placed, syn.fps)
            for j, c in enumerate(model.channels):
                if c in BLINK_CHANNELS:
                    np.maximum(out[:, j], lid, out=out[:, j])
        cols.append(out)
        names += list(model.channels)
    if channels in ("visemes", "both"):
        V = viseme_weights(model, rel[:, speech], syn.segments, syn.times, syn.inventory, syn.fps)
        V[:, 1:] = np.clip(k * V[:, 1:], 0.0, 1.0)
        V[:, 0] = np.clip(1.0 - V[:, 1:].sum(axis=1), 0.0, 1.0)
        cols.append(V)
        names += list(OCULUS_VISEMES)
    return replace(syn, channels=tuple(names), driven=np.hstack(cols), extras=extras)


def _scale_points(model: Model, W: np.ndarray, k: float) -> np.ndarray:
    """Basis weights whose decoded points are ``neutral + k (points - neutral)`` (up to the
    neutral face's residual off the basis)."""
    if k == 1.0:
        return W
    w_n = np.linalg.lstsq(model.B.T, model.neutral - model.x0, rcond=None)[0]
    return w_n + k * (np.asarray(W) - w_n)


def viseme_poses(model: Model, speech: np.ndarray) -> np.ndarray:
    """(15, S) neutral-relative pose of each Oculus viseme on the speech channels (row 0,
    ``viseme_sil``, is 0). A class none of whose phones the model has takes the pose of a
    stand-in phone (``animeme.visemes.substitute``); with none, its pose is 0."""
    flat = model.inventories["phones"].flat
    row = {p: i for i, p in enumerate(flat.keys)}
    rel = np.clip(np.asarray(flat.mean) - model.neutral, 0.0, 1.0)[:, speech]
    P = np.zeros((len(OCULUS_VISEMES), int(speech.sum())))
    for v, name in enumerate(OCULUS_VISEMES[1:], start=1):
        cls = name.removeprefix("viseme_")
        members = [p for p, c in OCULUS.items() if c == cls]
        have = [p for p in members if p in row]
        if not have:
            sub = substitute(members[0], set(row))
            have = [sub] if sub is not None else []
        if have:
            n = np.array([max(int(flat.count[row[p]]), 1) for p in have], dtype=np.float64)
            P[v] = (n[:, None] * rel[[row[p] for p in have]]).sum(axis=0) / n.sum()
    return P


def _classes(segments, inventory: str = "phones") -> np.ndarray:
    """(L,) index into OCULUS_VISEMES of each segment's unit (a viseme-scheme unit counts as
    the first phone of the phone set it stands for)."""
    index = {n.removeprefix("viseme_"): i for i, n in enumerate(OCULUS_VISEMES)}
    phone_of: dict[str, str] = {}
    scheme = SCHEMES.get(inventory.split(":", 1)[-1]) if inventory != "phones" else None
    if scheme:
        for p, label in scheme.items():
            phone_of.setdefault(label, p)
    return np.array([index[OCULUS.get(phone_of.get(s["phoneme"], s["phoneme"]), "sil")]
                     for s in segments])


def viseme_weights(model: Model, Y: np.ndarray, segments, times: np.ndarray,
                   inventory: str = "phones", fps: float = 60.0) -> np.ndarray:
    """(T, 15) Oculus viseme weights (>= 0, each row summing to 1) of the neutral-relative
    speech channels ``Y`` (T, S), solved over time (``animeme.viseme_track.track``).

    Per frame, ``||w P - y||^2 + beta ||w - e_c||^2`` with w non-zero only on ``viseme_sil``
    and the classes of the frame's phone (c) and of its two neighbours, plus ``lam`` times the
    k-th differences of every viseme's track (``VISEME_LAM`` at 60 fps, scaled so the same
    motion costs the same at any fps), and the lip contacts (``FLOORED``: viseme_PP, viseme_FF)
    at least 0.5 at the middle frame of every P/B/M and F/V. The per-frame fits (``simplex_qp``) start the solve.
    """
    P = viseme_poses(model, speech_mask(model))
    n_vis = P.shape[0]
    size = float(np.mean((P[1:] ** 2).sum(axis=1))) or 1.0
    beta = VISEME_PRIOR * size
    cls = _classes(segments, inventory)
    ends = np.array([float(s["end"]) for s in segments])
    own = np.minimum(np.searchsorted(ends, times, side="right"), len(segments) - 1)
    V, U = _support(cls, own)
    rows = np.arange(len(times))[:, None]
    G = Y @ P.T
    G[np.arange(len(times)), cls[own]] += beta
    H = P @ P.T + beta * np.eye(n_vis)                  # 1/2 w H w - g w, the same objective
    Wv = simplex_qp(H[V[:, :, None], V[:, None, :]], G[rows, V], U)
    W0 = np.zeros((len(times), n_vis))
    np.add.at(W0, (np.broadcast_to(rows, V.shape), V), np.where(U, Wv, 0.0))
    hi = np.zeros_like(W0)
    np.maximum.at(hi, (np.broadcast_to(rows, V.shape), V), U.astype(float))
    lo = np.zeros_like(W0)
    for i in np.flatnonzero(np.isin(cls, [OCULUS_VISEMES.index(v) for v in FLOORED])):
        mid = 0.5 * (float(segments[i]["start"]) + float(segments[i]["end"]))
        t = int(np.argmin(np.abs(times - mid)))
        if hi[t, cls[i]] > 0:
            lo[t, cls[i]] = PP_FLOOR
    k = int(model.params.diff_order)
    lam = VISEME_LAM * size * (fps / 60.0) ** (2 * k)
    return track(P, Y, cls[own], lo, hi, beta, lam, k, start=W0)


def _support(cls: np.ndarray, own: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(T, 4) viseme indices a frame may use (sil, then the distinct classes of its phone and
    its neighbours) and (T, 4) whether each slot is used."""
    L = len(cls)
    nb = np.stack([cls[np.maximum(np.arange(L) - 1, 0)], cls, cls[np.minimum(np.arange(L) + 1, L - 1)]],
                  axis=1)
    slots = np.zeros((L, 4), dtype=int)                 # sil, then the distinct others
    used = np.ones((L, 4), dtype=bool)
    for i in range(L):
        rest = sorted(set(nb[i].tolist()) - {0})
        slots[i, 1:1 + len(rest)] = rest
        used[i, 1 + len(rest):] = False
    return slots[own], used[own]


def simplex_qp(H: np.ndarray, G: np.ndarray, used: np.ndarray | None = None) -> np.ndarray:
    """Per row t, ``argmin_w 1/2 w H_t w - g_t w`` s.t. ``w >= 0``, ``sum w = 1`` over the
    row's used variables (a few: n <= ~6). Every non-empty support F is solved by its KKT
    system ``[[H_FF, 1], [1^T, 0]] [w_F; nu] = [g_F; 1]`` for all rows at once, and each row
    takes the feasible (w_F >= 0) candidate of least objective, which is the optimum (H
    positive definite: the optimum is unique and its own support is one of the candidates).

    Parameters
    ----------
    H : (T, n, n) symmetric positive definite (on the used variables) per row.
    G : (T, n) linear terms.
    used : (T, n) bool, the row's variables (default all); the others are 0.

    Returns
    -------
    W : (T, n), rows on the simplex.
    """
    T, n = G.shape
    used = np.ones((T, n), dtype=bool) if used is None else used
    best, W = np.full(T, np.inf), np.zeros((T, n))
    for mask in range(1, 2 ** n):
        f = np.array([j for j in range(n) if mask >> j & 1])
        ok = used[:, f].all(axis=1)
        if not ok.any():
            continue
        r = np.flatnonzero(ok)
        k = f.size
        K = np.zeros((r.size, k + 1, k + 1))
        K[:, :k, :k] = H[r][:, f][:, :, f]
        K[:, :k, k] = K[:, k, :k] = 1.0
        g = G[r][:, f]
        sol = np.linalg.solve(K, np.concatenate([g, np.ones((r.size, 1))], axis=1)[:, :, None])[:, :k, 0]
        obj = 0.5 * np.einsum("ti,tij,tj->t", sol, K[:, :k, :k], sol) - np.einsum("ti,ti->t", g, sol)
        take = (sol.min(axis=1) >= -1e-12) & (obj < best[r])
        t = r[take]
        best[t] = obj[take]
        W[t] = 0.0
        W[np.ix_(t, f)] = np.maximum(sol[take], 0.0)
    return W
