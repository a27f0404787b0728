"""Held-out tuning: lambda per method, variance floor, audio-visual lead and the rest.

METHOD.md step 7: lambda is chosen at build time by held-out error. The training
utterances are split (seeded) into a fit part and a validation part (``val_share``); tables
are assembled from the fit part and every candidate is scored on the validation part by
the squared weight error through the basis, ``(y - w*) G (y - w*)^T`` with ``G`` giving the
mean squared point error over all points plus that over the lip points (``score_matrix``;
the lips are what lip-sync is judged by); for a weight model the squared channel error. The audio-visual lead, the variance floor, the context
shrinkage, the phone-length weight exponent, the minimum context count and the context
levels consulted (``Params.contexts``: the paper's, or with the class or additive levels) and
the additive level's ridge and variance factor are chosen for cstv by coordinate descent (each with its best
lambda; the additive level's ridge, blend and variance factor and then the contexts on a second
validation, of words the fit part never had: ``word_folds``, ranked on each fold's unseen-triphone
frames, ``GENERALISING``, ``_unseen_score``; the additive ridge by refitting that level alone,
``assemble.refit_additive``), then how a phone the model lacks is animated (``missing_var``,
``missing_context``) on a third, of phones the fit part never had: ``phone_folds``,
``MISSING_STAGES``), then the bilabial closure keypose
weight (``_tune_closure``), then each method's lambda at that
setting, and the dominance baseline's (theta, c) likewise, so every baseline's own free
constant is tuned on the same data as our method's. The final model
is assembled from all training utterances with the chosen parameters (``animeme.build``);
the search table is kept in ``model.meta["tuning"]``.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from animeme.animemes import CONTEXTS, FITTED, PAPER_LEVELS, neighbours
from animeme.choice import CONTRIBUTIONS
from animeme.levels import LEVEL_OBJECTS
from animeme.tables import tri_key
from animeme.assemble import Prepared, Progress, apply_prior, assemble, refit_additive
from animeme.evaluate import utterance_figures
from animeme.folds import _split, phone_folds, word_folds
from animeme.model import Model
from animeme.params import SOLVED_METHODS, Params
from animeme.phones import SIL
from animeme.synthesis import synthesize, weights_for_lambdas
from animeme.targets import STAGES as TARGET_STAGES

LAMBDAS = tuple(float(x) for x in np.logspace(-4, 1, 11))
LEADS = (0.0,)
# Coordinate descent, in this order, each stage at the best values found so far: the stages the
# parts of synthesis declare (the data terms' ``targets.STAGES``, each context level's
# ``stages``, the context sequence, then the missing-phone contribution's). A stage's third item
# says what a candidate rebuilds: True the whole model (``assemble``), ADDITIVE_REFIT only the
# additive level (``assemble.refit_additive``), False nothing (synthesis parameters only).
ADDITIVE_REFIT = "additive"
PRIOR = "prior"                 # the phonetic prior applied to the model (``assemble.apply_prior``)
# the context sequences whose levels a build fits (``animemes.FITTED``): what validation compares
CONTEXT_CANDIDATES = tuple(name for name, seq in CONTEXTS.items() if set(seq) <= set(PAPER_LEVELS + FITTED))
_DECLARED = (TARGET_STAGES + tuple(st for lv in LEVEL_OBJECTS.values() for st in lv.stages)
             + (("contexts", CONTEXT_CANDIDATES, False),) + CONTRIBUTIONS["missing"]["stages"]
             + CONTRIBUTIONS["duration"]["stages"])
# The paper's own choices first, in the order the builds before the declarations ran them (the
# data terms' and the paper levels' stages interleaved), then the rest as declared.
_FIRST = ("var_floor", "shrink", "d_power", "min_count")
STAGES: tuple[tuple[str, tuple, bool | str], ...] = tuple(
    sorted(_DECLARED, key=lambda st: _FIRST.index(st[0]) if st[0] in _FIRST else len(_FIRST)))
# Stages that decide how a context the fit part never had is animated. They are scored on the
# validation of words the fit part never saw (``word_split``): on a random validation part
# nearly every triphone is seen (GRID's grammar), so no generalisation could win there. There
# they are scored by what they decide (``_unseen_score``): the mean per-frame largest lip-point
# error over the frames of the phones whose triphone the word fit part never had, at the lambda
# the candidate gets on the random part (the lambda the build will use). A candidate is eligible
# only if its error on the random validation part stays within GENERALISE_SLACK of the stage's
# first candidate (seen contexts must not pay for it).
ADDITIVE_STAGES = frozenset(name for name, _, _ in LEVEL_OBJECTS["additive"].stages)
GENERALISING = ADDITIVE_STAGES | {"contexts"}
GENERALISE_SLACK = 1.005
# Stages whose later candidates lean further on phonetics than on the corpus (the prior's share,
# ascending). One corpus's unseen words cannot tell them apart (GRID s1's word folds: prior_blend
# 0, 0.5 and 1 within 0.2 % of each other), but other speakers can (the free-English protocol:
# CREMA-D jawOpen r 0.66 -> 0.73 from 0 to 1, docs/method.md): among the candidates whose
# median relative score is within PRIOR_TIE of the best, the one leaning furthest is kept.
PRIOR_LEANING = frozenset({"prior_blend"})
PRIOR_TIE = 1.005
# The additive stages come before ``contexts`` and are scored with the additive level consulted
# (``ADDITIVE_PROBE``), so the contexts stage compares the paper's rule with a tuned additive level.
ADDITIVE_PROBE = "additive"
# Word validations of disjoint word sets (``word_folds``). One set of words is noisy (on GRID's
# unseen split one fold's unseen-triphone frames favour the additive level, two the paper's
# rule), so a generalising candidate is ranked by the median over folds of its score relative
# to the stage's first candidate on that fold (no fold dominates by its size or error scale).
WORD_FOLDS = 3
# The stages that decide how a phone the model has no data for is animated (``missing_var``,
# ``missing_context``) are scored likewise on phone validations (``phone_folds``): the
# utterances holding a phone whose stand-in in the rest does not look alike are the validation
# part, the rest the fit part.
MISSING_STAGES = frozenset(name for name, _, _ in CONTRIBUTIONS["missing"]["stages"])
PHONE_FOLDS = 4
# Bilabial closure keyposes (cstv): (closure_weight, closure_hold_s) candidates. The error
# objective barely sees a closure, so this stage maximises the validation closure rate among
# the candidates whose squared error is within CLOSURE_ERR_SLACK (2 %, i.e. ~1 % RMS) of the
# no-keypose error: a missing p/b/m closure is among the most visible lip-sync faults.
CLOSURE = ((0.0, 0.02),) + tuple((w, h) for w in (10.0, 30.0, 100.0, 300.0) for h in (0.02, 0.04))
CLOSURE_ERR_SLACK = 1.02
DOMINANCE = tuple((th, c) for th in (0.25, 0.5, 1.0, 2.0, 4.0) for c in (1.0, 2.0))


def score_matrix(model: Model) -> np.ndarray:
    """(N, N) G with ``err = (y - w*) G (y - w*)^T`` the per-point mean squared error over
    all points plus that over the lip points (points models); for weights the identity on
    the speech channels (``animeme.avatar``; the others are held at rest)."""
    if model.kind != "points":
        if model.avatar is not None:
            return np.diag(np.asarray(model.avatar.speech, dtype=np.float64))
        return np.eye(model.n_basis)
    B = model.B.reshape(model.n_basis, -1, 3)
    G = np.einsum("npc,mpc->nm", B, B) / B.shape[1]
    lips = model.meta.get("lip_points")
    if lips:
        Bl = B[:, lips]
        G = G + np.einsum("npc,mpc->nm", Bl, Bl) / len(lips)
    return G


def _scores(model: Model, prep: Prepared, val: Sequence[int], method: str,
            lams: Sequence[float | None]) -> list[float]:
    """Held-out error of ``method`` for each lambda of ``lams`` (None: the model's own)."""
    G = score_matrix(model)
    totals, frames = np.zeros(len(lams)), 0
    for i in val:
        u = prep.corpus.utterances[i]
        for j, W in enumerate(weights_for_lambdas(model, u.phones, u.fps, method, lams, u.n_frames)):
            diff = W - prep.W[i]
            totals[j] += float(np.einsum("tn,nm,tm->", diff, G, diff))
        frames += u.n_frames
    return [float(x) / max(frames, 1) for x in totals]


def _score(model: Model, prep: Prepared, val: Sequence[int], method: str, lam=None) -> float:
    return _scores(model, prep, val, method, [lam])[0]


def _unseen_score(model: Model, prep: Prepared, val: Sequence[int], lam: float) -> float | None:
    """cstv's mean per-frame error at ``lam`` over the frames of ``val`` owned by phones whose
    triphone ``model``'s tables never had (any count): points models with lip points, the
    largest lip-point error through the basis (``evaluate.frame_errors``' term without the
    basis residual, which no candidate changes); otherwise the per-frame root of the
    ``score_matrix`` error. None when ``val`` has no such frame."""
    seen = model.inventories["phones"].triphone.index()
    lips = model.meta.get("lip_points") if model.kind == "points" else None
    Bl = model.B.reshape(model.n_basis, -1, 3)[:, lips] if lips else None
    G = None if lips else score_matrix(model)
    total, frames = 0.0, 0
    for i in val:
        u = prep.corpus.utterances[i]
        t = np.arange(u.n_frames) / u.fps
        mask = np.zeros(u.n_frames, dtype=bool)
        for (_, s, e), ctx in zip(u.phones, neighbours([p[0] for p in u.phones], SIL)):
            if tri_key(*ctx) not in seen:
                mask |= (t >= s) & (t < e)
        if not mask.any():
            continue
        W = weights_for_lambdas(model, u.phones, u.fps, "cstv", [lam], u.n_frames)[0]
        d = (W - prep.W[i])[mask]
        if Bl is not None:
            err = np.linalg.norm(np.einsum("tn,npc->tpc", d, Bl), axis=2).max(axis=1)
        else:
            err = np.sqrt(np.maximum(np.einsum("tn,nm,tm->t", d, G, d), 0.0))
        total += float(err.sum())
        frames += int(mask.sum())
    return total / frames if frames else None


def _pick_generalising(rows: Sequence[dict], key: str = "word", lean: bool = False) -> int:
    """Index of the chosen row of a generalising stage: among the rows whose random-part
    ``err`` is within GENERALISE_SLACK of the first row's, the lowest median over folds of
    ``{key}_unseen`` relative to the first row's on the same fold (ties: the lowest mean);
    ``lean`` (a ``PRIOR_LEANING`` stage): the last of them within PRIOR_TIE of that median.
    Adds ``{key}_rel`` (the median) and ``{key}_rel_mean`` to every row."""
    first = np.asarray(rows[0][f"{key}_unseen"], dtype=np.float64)
    for r in rows:
        rel = np.asarray(r[f"{key}_unseen"], dtype=np.float64) / first
        r[f"{key}_rel"], r[f"{key}_rel_mean"] = float(np.median(rel)), float(np.mean(rel))
    ok = [j for j, r in enumerate(rows) if r["err"] <= GENERALISE_SLACK * rows[0]["err"]]
    best = min(ok, key=lambda j: (rows[j][f"{key}_rel"], rows[j][f"{key}_rel_mean"]))
    if lean:
        return max(j for j in ok if rows[j][f"{key}_rel"] <= PRIOR_TIE * rows[best][f"{key}_rel"])
    return best


def _with(model: Model, **params) -> Model:
    """The same tables with other synthesis-only parameters."""
    return model.with_params(model.params.replace(**params))


def tune(prep: Prepared, lambdas=LAMBDAS, leads=LEADS, stages=STAGES,
         val_share: float = 0.15, seed: int = 0, methods=SOLVED_METHODS,
         progress: Progress | None = None, word_folds_n: int = WORD_FOLDS) -> tuple[Params | None, dict]:
    """Chosen parameters and the search table, from held-out error within ``prep``.

    The paper's choices (shrink 0, d_power 1, min_count 2) are candidates like any other:
    a departure from them is kept only when it lowers the held-out error. Returns None (and
    a note) when the corpus is too small to hold any utterance out.
    """
    note = progress or (lambda stage, frac: None)
    fit, val = _split(len(prep.W), val_share, seed)
    if not val:
        return None, {"note": "too few utterances to tune; defaults kept"}
    table: dict = {"val_utterances": len(val), "fit_utterances": len(fit), "search": [], "lam": {}}
    all_stages = (("av_lead_s", tuple(leads), True),) + tuple(stages)
    current = Params().replace(**{name: values[0] for name, values, _ in all_stages})
    base = assemble(prep, current, subset=fit, label_maps={})
    folds = word_folds(prep.corpus, val_share, word_folds_n)
    table["word_validation"] = [{"words": w, "val_utterances": len(v), "fit_utterances": len(f)}
                                for f, v, w in folds]
    pfolds = phone_folds(prep.corpus, val_share, PHONE_FOLDS)
    table["phone_validation"] = [{"phones": w, "val_utterances": len(v), "fit_utterances": len(f)}
                                 for f, v, w in pfolds]

    def remake(model: Model, trial: Params, subset, how) -> Model:
        """``model`` (at ``current``, fit on ``subset``) at ``trial``, rebuilt as a stage needs."""
        if how is True:
            return assemble(prep, trial, subset=subset, label_maps={})
        if how == ADDITIVE_REFIT:
            return refit_additive(prep, model, trial.additive_ridge, subset).with_params(trial)
        if how == PRIOR:                # the prior added to the model, else assembled with it
            try:
                return apply_prior(model, trial)
            except ValueError:
                return assemble(prep, trial, subset=subset, label_maps={})
        return model.with_params(trial)

    # per fold of the last stage's kind ("word" or "phone"), the fold's fit-part model at
    # ``current``: a stage of the same kind starts from them, any other stage makes them stale
    fbases: dict[str, list[Model]] = {}
    best_lam = None
    n_steps = sum(len(v) for _, v, _ in all_stages)
    step = 0
    for name, values, rebuild in all_stages:
        # the folds a stage is ranked on: words (GENERALISING), phones (MISSING_STAGES) or none
        key = ("word" if name in GENERALISING and folds else
               "phone" if name in MISSING_STAGES and pfolds else None)
        sfolds = folds if key == "word" else pfolds
        probe = {"contexts": ADDITIVE_PROBE} if name in ADDITIVE_STAGES else {}
        if key and key not in fbases:
            fbases = {key: [assemble(prep, current, subset=f, label_maps={}) for f, _, _ in sfolds]}
        rows = []
        for v in values:
            trial = current.replace(**{name: v})
            m = remake(base, trial, fit, rebuild)
            scores = _scores(_with(m, **probe) if probe else m, prep, val, "cstv", lambdas)
            k = int(np.argmin(scores))
            row = {"param": name, "value": v, "lam": lambdas[k], "err": scores[k]}
            wm = None
            if key:
                wm = [remake(b, trial, f, rebuild) for (f, _, _), b in zip(sfolds, fbases[key])]
                per = []
                for mf, (_, vf, _) in zip(wm, sfolds):
                    mf = _with(mf, **probe) if probe else mf
                    e = _unseen_score(mf, prep, vf, row["lam"])
                    per.append(e if e is not None else _score(mf, prep, vf, "cstv", row["lam"]))
                row[f"{key}_unseen"] = per     # per fold; no unseen triphone: every frame, squared
            table["search"].append(row)
            rows.append((row, m, wm))
            step += 1
            note("tune", 0.1 + 0.6 * step / n_steps)
        if key:
            row, m, wm = rows[_pick_generalising([r[0] for r in rows], key, name in PRIOR_LEANING)]
        else:
            row, m, wm = min(rows, key=lambda r: r[0]["err"])
        fbases = {key: wm} if key else {}
        current = current.replace(**{name: row["value"]})
        base, best_lam = m, row["lam"]
    closure = _tune_closure(base, prep, val, best_lam)
    if closure:
        table["closure"] = closure["table"]
        current = current.replace(**closure["chosen"])
        base = _with(base, **closure["chosen"])
    lam = {}
    for j, method in enumerate(methods):
        scores = _scores(base, prep, val, method, lambdas)
        k = int(np.argmin(scores))
        lam[method] = lambdas[k]
        table["lam"][method] = {"lambdas": list(lambdas), "err": scores, "chosen": lambdas[k]}
        note("tune", 0.7 + 0.2 * (j + 1) / len(methods))
    dom = [(_score(_with(base, dominance_theta=th, dominance_c=c), prep, val, "dominance"), th, c)
           for th, c in DOMINANCE]
    err, th, c = min(dom)
    params = current.replace(lam=lam, dominance_theta=th, dominance_c=c)
    table["dominance"] = [{"theta": t_, "c": c_, "err": e_} for e_, t_, c_ in dom]
    table["chosen"] = params.to_dict()
    return params, table


EXPLAINED_LAMBDAS = (0.01, 0.1, 1.0)


def explained_variance(prep: Prepared, val_share: float = 0.15, seed: int = 0,
                       lams: Sequence[float] = EXPLAINED_LAMBDAS) -> np.ndarray:
    """(C,) share of each channel's variance that the phone context explains on held-out
    training utterances: ``1 - SSE / SST`` of cstv (default ``Params``, the best of ``lams``
    per channel) on the validation part of ``tune``'s split, with tables from the fit part;
    SST about the fit part's channel mean. NaN for a channel constant in the validation part.
    For a weights corpus (its basis is its channels)."""
    fit, val = _split(len(prep.W), val_share, seed)
    if not val:                              # too small to hold out: score in-sample
        fit = val = list(range(len(prep.W)))
    model = assemble(prep, Params(), subset=fit, label_maps={})
    mean = np.concatenate([prep.W[i] for i in fit]).mean(axis=0)
    sse = np.zeros((len(lams), prep.W[0].shape[1]))
    sst = np.zeros(prep.W[0].shape[1])
    for i in val:
        u = prep.corpus.utterances[i]
        for j, W in enumerate(weights_for_lambdas(model, u.phones, u.fps, "cstv", lams, u.n_frames)):
            sse[j] += ((W - prep.W[i]) ** 2).sum(axis=0)
        sst += ((prep.W[i] - mean) ** 2).sum(axis=0)
    with np.errstate(divide="ignore", invalid="ignore"):       # constant channels: NaN
        r2 = 1.0 - sse.min(axis=0) / sst
    r2[sst <= 1e-12 * max(len(val), 1)] = np.nan
    return r2


def _closure_rate(model: Model, prep: Prepared, val: Sequence[int], lam: float) -> float | None:
    meta = dict(model.meta)
    hits: list[bool] = []
    for i in val:
        u = prep.corpus.utterances[i]
        r = synthesize(model, u.phones, fps=u.fps, method="cstv", lam=lam, n_frames=u.n_frames)
        hits += utterance_figures(model, u, r.values, meta)[1]
    return float(np.mean(hits)) if hits else None


def _tune_closure(model: Model, prep: Prepared, val: Sequence[int], lam: float) -> dict | None:
    """Choose the closure keypose weight and hold on validation (points models with keyposes)."""
    inv = model.inventories["phones"]
    if model.kind != "points" or not model.meta.get("closure_pair") or not inv.keyposes:
        return None
    rows = []
    for w, h in CLOSURE:
        m = _with(model, closure_weight=w, closure_hold_s=h)
        rows.append({"closure_weight": w, "closure_hold_s": h, "err": _score(m, prep, val, "cstv", lam),
                     "closure_rate": _closure_rate(m, prep, val, lam)})
    if rows[0]["closure_rate"] is None:
        return None
    ok = [r for r in rows if r["err"] <= CLOSURE_ERR_SLACK * rows[0]["err"]]
    pick = max(ok, key=lambda r: (r["closure_rate"], -r["err"]))
    return {"table": rows, "chosen": {"closure_weight": pick["closure_weight"],
                                      "closure_hold_s": pick["closure_hold_s"]}}
