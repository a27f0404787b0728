"""Corpus -> model: basis, per-frame weights, animemes, context tables (METHOD.md Build).

``prepare`` does the expensive, parameter-free part once (basis selection and the
per-frame bounded weights); ``assemble`` turns a prepared corpus (or a subset of its
utterances, for held-out tuning) into a ``Model`` with given synthesis parameters. The
parameters that need held-out error (lambda per method, the variance floor, the
audio-visual lead, the dominance baseline's constants) are chosen in ``worker.tuning``,
which calls these two; ``model_store`` itself never runs a synthesis.
"""

from __future__ import annotations

import datetime as _dt
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from animeme.errors import InvalidInput
from animeme.phones import SIL
from model_store.animemes import build_inventory, collect_occurrences, shrink_inventory
from model_store.basis import Basis, fit_weights, identity_basis, select_basis
from model_store.corpus import Corpus
from model_store.format import Model, freeze

CLOSED_MM = 1.5                 # lips closer than this are closed (METHOD.md's closure rate)

DEFAULT_PARAMS = {
    "lam": {"cstv": 1.0, "citv": 1.0, "flat": 1.0},
    "var_floor": 0.02,          # V_t >= var_floor * weight_var (per dimension)
    "av_lead_s": 0.0,           # lips lead the sound by this much (s)
    "dominance": {"theta": 1.0, "c": 1.0},
    "solve_rate": 60.0,         # internal synthesis grid (Hz); held-out LVE equal to 100 Hz, 40 % fewer unknowns
    "diff_order": 2,            # k of the Delta^k smoothness term
    "min_count": 2,             # a context level is used when its count >= min_count
    "shrink": 0.0,              # pseudo-occurrences pulling sparse contexts to their parent
    "d_power": 1.0,             # D_t = n_i^-d_power (1: equal total weight per phone)
    "closure_weight": 0.0,      # weight of the bilabial closure keypose target (0: paper)
    "closure_hold_s": 0.02,     # the keypose target covers +- this around its time
}


@dataclass
class Prepared:
    """A corpus in basis-weight space."""

    corpus: Corpus
    basis: Basis
    W: list[np.ndarray]          # per utterance (T, N)
    residual: np.ndarray         # (F,) per-frame fit residual over the whole corpus
    neutral: np.ndarray          # (C,)


def prepare(corpus: Corpus, n_basis: int | None = None, var_share: float = 0.99,
            progress: Callable[[str, float], None] | None = None) -> Prepared:
    """Select the basis (points) or take the channels (weights) and fit per-frame weights."""
    if not corpus.utterances:
        raise InvalidInput("`corpus` has no utterances")
    note = progress or (lambda stage, frac: None)
    note("basis", 0.0)
    X = np.concatenate([u.X for u in corpus.utterances])
    if corpus.kind == "points":
        basis = select_basis(X, n_basis=n_basis, var_share=var_share)
    else:
        if n_basis not in (None, corpus.n_channels):
            raise InvalidInput("`n_basis` does not apply to a weight corpus (its basis is its channels)")
        basis = identity_basis(corpus.n_channels)
    note("weights", 0.3)
    Wall, residual = fit_weights(X, basis)
    bounds = np.cumsum([0] + [u.n_frames for u in corpus.utterances])
    W = [Wall[a:b] for a, b in zip(bounds[:-1], bounds[1:])]
    neutral = _neutral(corpus, X)
    note("weights", 0.6)
    return Prepared(corpus, basis, W, residual, neutral)


def _neutral(corpus: Corpus, X: np.ndarray) -> np.ndarray:
    """The rest face: mean of the frames inside SIL segments (all frames if there are none)."""
    rows = []
    for u in corpus.utterances:
        t = np.arange(u.n_frames) / u.fps
        sel = np.zeros(u.n_frames, bool)
        for p, s, e in u.phones:
            if p == SIL:
                sel |= (t >= s) & (t < e)
        if sel.any():
            rows.append(u.X[sel])
    return np.concatenate(rows).mean(axis=0) if rows else X.mean(axis=0)


def assemble(prep: Prepared, params: dict | None = None, name: str = "model",
             subset: Sequence[int] | None = None, label_maps: dict[str, Callable[[str], str]] | None = None,
             meta: dict | None = None) -> Model:
    """A model from the prepared corpus (all utterances, or the indices in ``subset``)."""
    p = _merge(DEFAULT_PARAMS, params or {})
    idx = range(len(prep.W)) if subset is None else list(subset)
    utts = [prep.corpus.utterances[i] for i in idx]
    Ws = [prep.W[i] for i in idx]
    aperture = aperture_fn(prep.corpus.kind, prep.corpus.channels, prep.corpus.meta, prep.basis)
    occ = collect_occurrences(Ws, [u.fps for u in utts], [u.phones for u in utts],
                              lead_s=p["av_lead_s"],
                              apertures=None if aperture is None else [aperture(W) for W in Ws],
                              closed_below=CLOSED_MM if prep.corpus.kind == "points" else np.inf)
    kappa = float(p["shrink"])
    inventories = {"phones": shrink_inventory(build_inventory(occ), kappa)}
    for inv_name, fn in (label_maps if label_maps is not None else _viseme_maps()).items():
        inventories[inv_name] = shrink_inventory(build_inventory(occ, fn), kappa)
    Wsub = np.concatenate([prep.W[i] for i in idx])
    weight_var = np.maximum(Wsub.var(axis=0), 1e-12)
    m = dict(prep.corpus.meta)
    m.update(meta or {})
    m.setdefault("synthetic", prep.corpus.synthetic)
    m["fit_residual_rms"] = float(np.sqrt(np.mean(prep.residual ** 2)))
    m["train_frames"] = int(Wsub.shape[0])
    m["train_fps"] = sorted({u.fps for u in utts})
    b = prep.basis
    model = Model(
        name=name, kind=prep.corpus.kind, channels=tuple(prep.corpus.channels),
        x0=b.x0.copy(), B=b.B.copy(), lower=b.lower.copy(), upper=b.upper.copy(),
        explained=np.asarray(b.explained, dtype=np.float64).copy(), neutral=prep.neutral.copy(),
        weight_var=weight_var, inventories=MappingProxyType(inventories),
        params=MappingProxyType(p), train_ids=tuple(u.id for u in utts),
        meta=MappingProxyType(m),
        created=_dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
    )
    return freeze(model)


def aperture_fn(kind: str, channels, meta: dict, basis: Basis):
    """Lip opening per frame as a function of the weights W (T, N), or None.

    Points: the distance between the ``closure_pair`` inner-lip points (mm), computed from
    the weights through the basis. Weights: the ``jawOpen`` channel, if the model has one.
    """
    if kind == "points" and meta.get("closure_pair"):
        i, j = meta["closure_pair"]
        d0 = basis.x0[3 * i:3 * i + 3] - basis.x0[3 * j:3 * j + 3]
        dB = basis.B[:, 3 * i:3 * i + 3] - basis.B[:, 3 * j:3 * j + 3]
        return lambda W: np.linalg.norm(d0 + W @ dB, axis=1)
    if kind == "weights" and "jawOpen" in channels:
        c = list(channels).index("jawOpen")
        return lambda W: W[:, c]
    return None


def _merge(base: dict, over: dict) -> dict:
    out = {k: (dict(v) if isinstance(v, dict) else v) for k, v in base.items()}
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k].update(v)
        else:
            out[k] = v
    return out


def _viseme_maps() -> dict[str, Callable[[str], str]]:
    """Phone -> viseme label maps of every scheme in ``animeme.visemes`` (if present)."""
    try:
        from animeme.visemes import SCHEMES
    except ImportError:
        return {}
    return {f"visemes:{name}": (lambda p, m=mapping: m.get(p, p)) for name, mapping in SCHEMES.items()}


def build_model(corpus: Corpus, n_basis: int | None = None, params: dict | None = None,
                name: str = "model", progress: Callable[[str, float], None] | None = None) -> Model:
    """Build with fixed parameters (no held-out tuning): ``prepare`` then ``assemble``."""
    prep = prepare(corpus, n_basis=n_basis, progress=progress)
    return assemble(prep, params, name=name)
