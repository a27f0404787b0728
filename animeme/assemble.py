"""Corpus -> model: basis, per-frame weights, animemes, context tables (METHOD.md Build).

``prepare`` does the expensive, parameter-free part once (basis selection and the
per-frame bounded weights); ``assemble`` turns a prepared corpus (or a subset of its
utterances, for held-out tuning) into a ``Model`` with given ``Params``. Choosing those
parameters on held-out error is ``animeme.tuning``; the one build every user's model comes
from (prepare, tune, assemble) is ``animeme.build.build``.
"""

from __future__ import annotations

import dataclasses
import datetime as _dt
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from animeme.animemes import CONTEXTS, FITTED, build_inventory, collect_occurrences, shrink_inventory
from animeme.tables import Occurrences
from animeme.avatar import AvatarLayer
from animeme.basis import Basis, fit_weights, identity_basis, select_basis
from animeme.corpus import Corpus
from animeme.errors import InvalidInput
from animeme.evaluate import CLOSED_MM
from animeme.levels import LEVEL_OBJECTS
from animeme.frame import Frame, rest_face
from animeme.model import Model, freeze
from animeme.params import Params
from animeme.prior import blend_intercepts, with_prior_phones
from animeme.rhubarb import RHUBARB_LABELS, occurrence_label, rhubarb_cues, unit
from animeme.visemes import SCHEMES

Progress = Callable[[str, float], None]


@dataclass
class Prepared:
    """A corpus in basis-weight space."""

    corpus: Corpus
    basis: Basis
    W: list[np.ndarray]          # per utterance (T, N)
    residual: np.ndarray         # (F,) per-frame fit residual over the whole corpus
    neutral: np.ndarray          # (C,)
    avatar: AvatarLayer | None = None   # weights: speech channels, blinks (``animeme.build``)


def prepare(corpus: Corpus, n_basis: int | None = None, var_share: float = 0.99,
            progress: Progress | None = None) -> Prepared:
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
    neutral = rest_face(corpus)
    note("weights", 0.6)
    return Prepared(corpus, basis, W, residual, neutral)


def assemble(prep: Prepared, params: Params | None = None, name: str = "model",
             subset: Sequence[int] | None = None, label_maps: dict[str, Callable[[str], str]] | None = None,
             meta: dict | None = None) -> Model:
    """A model from the prepared corpus (all utterances, or the indices in ``subset``).

    ``label_maps``: extra inventories (name -> phone label map); default one
    ``visemes:SCHEME`` inventory per scheme of ``animeme.visemes``, the ``rhubarb`` one
    learned from the corpus labelled by Rhubarb's rules (``animeme.rhubarb``).
    """
    p = params or Params()
    idx = range(len(prep.W)) if subset is None else list(subset)
    utts = [prep.corpus.utterances[i] for i in idx]

    def occurrences(phones):
        return _occurrences(prep, idx, p.av_lead_s, phones)

    occ = occurrences([u.phones for u in utts])
    kappa = float(p.shrink)
    levels = FITTED + CONTEXTS[p.contexts]            # what validation kept, and what p names
    inventories = {"phones": with_prior(shrink_inventory(build_inventory(
        occ, additive_ridge=p.additive_ridge, levels=levels), kappa), p)}
    for inv_name, fn in (label_maps if label_maps is not None else _viseme_maps()).items():
        inventories[inv_name] = shrink_inventory(build_inventory(occ, fn), kappa)
    if label_maps is None:
        # Rhubarb cues are not relabelled phones (split diphthongs, closures before the
        # plosive): its inventory is learned from the corpus labelled by Rhubarb's own rules.
        cues = [[(occurrence_label(shape, src), s, e) for shape, s, e, src in rhubarb_cues(u.phones)]
                for u in utts]
        inventories["visemes:rhubarb"] = shrink_inventory(build_inventory(occurrences(cues), unit), kappa)
    Wsub = np.concatenate([prep.W[i] for i in idx])
    weight_var = np.maximum(Wsub.var(axis=0), 1e-12)
    m = dict(prep.corpus.meta)
    frame = _frame(prep.corpus, m.pop("frame", None))
    if label_maps is None:
        m["rhubarb_labels"] = RHUBARB_LABELS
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
        params=p, train_ids=tuple(u.id for u in utts),
        meta=MappingProxyType(m),
        created=_dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
        frame=frame,
        avatar=prep.avatar,
    )
    return freeze(model)


def _occurrences(prep: Prepared, idx: Sequence[int], lead_s: float, phones=None) -> Occurrences:
    """The occurrences of the utterances ``idx`` of ``prep`` cut ``lead_s`` early, labelled by
    ``phones`` (per utterance; default their own phones), with the closure keyposes."""
    utts = [prep.corpus.utterances[i] for i in idx]
    Ws = [prep.W[i] for i in idx]
    aperture = aperture_fn(prep.corpus.kind, prep.corpus.channels, prep.corpus.meta, prep.basis)
    return collect_occurrences(Ws, [u.fps for u in utts],
                               [u.phones for u in utts] if phones is None else phones, lead_s=lead_s,
                               apertures=None if aperture is None else [aperture(W) for W in Ws],
                               closed_below=CLOSED_MM if prep.corpus.kind == "points" else np.inf)


def refit_additive(prep: Prepared, model: Model, ridge: float, subset: Sequence[int] | None = None) -> Model:
    """``model``, assembled from ``subset`` of ``prep``, with its phones inventory's additive
    level fitted again at ``ridge`` (and its params saying so): what ``assemble`` gives with
    that ``additive_ridge``, without rebuilding the tables the ridge does not change (the
    tuning's ``additive_ridge`` stage tries four ridges on four fit parts)."""
    idx = range(len(prep.W)) if subset is None else list(subset)
    occ = _occurrences(prep, idx, model.params.av_lead_s)
    inv = model.inventories["phones"]
    additive = LEVEL_OBJECTS["additive"].fit_additive(occ, inv.flat, ridge)
    inventories = {**model.inventories, "phones": dataclasses.replace(inv, additive=additive)}
    return dataclasses.replace(model, inventories=MappingProxyType(inventories),
                               params=model.params.replace(additive_ridge=ridge))


def with_prior(inv, p: Params):
    """The phones inventory ``inv`` with the phonetic prior as ``p`` asks (``animeme.prior``:
    rows for the phones it lacks, its additive intercepts blended toward the prior)."""
    if p.prior_phones:
        inv = with_prior_phones(inv)
    return blend_intercepts(inv, float(p.prior_blend))


def apply_prior(model: Model, params: Params) -> Model:
    """``model`` with the phonetic prior of ``params`` and those params: what ``assemble`` gives
    with them, without re-assembling (the tuning's prior stages). Only what ``params`` adds to
    ``model.params`` can be applied (prior rows where there were none, a blend where there was
    none); anything else is a ValueError (assemble again)."""
    old, inv = model.params, model.inventories["phones"]
    if (old.prior_phones and not params.prior_phones) or (old.prior_blend and params.prior_blend != old.prior_blend):
        raise ValueError("the prior can be added to a model, not taken back: assemble it again")
    if params.prior_phones and not old.prior_phones:
        inv = with_prior_phones(inv)
    if params.prior_blend != old.prior_blend:
        inv = blend_intercepts(inv, float(params.prior_blend))
    inventories = {**model.inventories, "phones": inv}
    return dataclasses.replace(model, inventories=MappingProxyType(inventories), params=params)


def _frame(corpus: Corpus, meta: dict | None) -> Frame | None:
    """The face frame a points corpus names in its meta (``frame``), checked against its
    channels; None if it names none."""
    if meta is None or corpus.kind != "points":
        return None
    frame = Frame.from_meta(meta, f"channel set {corpus.channel_set!r}")
    if 3 * frame.n_points != corpus.n_channels:
        raise InvalidInput(f"channel set {corpus.channel_set!r}: its `frame` template has "
                           f"{frame.n_points} points, the channels {corpus.n_channels // 3}")
    return frame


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


def _viseme_maps() -> dict[str, Callable[[str], str]]:
    """Phone -> viseme label maps of the schemes in ``animeme.visemes`` whose units are
    relabelled phones (every one but ``rhubarb``, whose cues ``animeme.rhubarb`` makes)."""
    return {f"visemes:{name}": (lambda p, m=mapping: m.get(p, p))
            for name, mapping in SCHEMES.items() if name != "rhubarb"}


def build_untuned(corpus: Corpus, n_basis: int | None = None, params: Params | None = None,
                  name: str = "model", progress: Progress | None = None) -> Model:
    """``prepare`` then ``assemble`` with fixed ``params`` (default ``Params()``), no tuning.

    For tests and benchmarks that need some model fast; every model a user gets (the CLI's
    ``build``, an upload through the API) comes from ``animeme.build.build``, which tunes.
    """
    prep = prepare(corpus, n_basis=n_basis, progress=progress)
    return assemble(prep, params, name=name)
