"""Build with held-out tuning: lambda per method, variance floor, audio-visual lead.

METHOD.md step 7: lambda is chosen at build time by held-out error. The training
utterances are split (seeded) into a fit part and a validation part (``val_share``); tables
are assembled from the fit part and every candidate is scored on the validation part by
the basis-weighted squared weight error ``sum_d |b_d|^2 (y_d - w*_d)^2`` (for an orthogonal
basis this is the point-space error minus the constant basis residual; for a weight model
the plain squared channel error). The variance floor and the audio-visual lead are chosen
for cstv, then each method's lambda at that setting, and the dominance baseline's
(theta, c) likewise, so every baseline is tuned as carefully as our method. The final model
is assembled from all training utterances with the chosen parameters; the search table is
kept in ``model.meta["tuning"]``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from model_store.build import Prepared, assemble, prepare
from model_store.corpus import Corpus
from model_store.format import Model
from worker.synthesis import synthesize

LAMBDAS = tuple(float(x) for x in np.logspace(-4, 1, 11))
VAR_FLOORS = (0.005, 0.02, 0.08)
LEADS = (0.0,)
DOMINANCE = tuple((th, c) for th in (0.25, 0.5, 1.0, 2.0, 4.0) for c in (1.0, 2.0))


def _split(n: int, val_share: float, seed: int) -> tuple[list[int], list[int]]:
    rng = np.random.default_rng(seed)
    order = rng.permutation(n)
    n_val = max(1, int(round(n * val_share))) if n >= 4 else 0
    return sorted(order[n_val:].tolist()), sorted(order[:n_val].tolist())


def _score(model: Model, prep: Prepared, val: Sequence[int], method: str, lam=None) -> float:
    w = np.einsum("nc,nc->n", model.B, model.B)
    total, frames = 0.0, 0
    for i in val:
        u = prep.corpus.utterances[i]
        r = synthesize(model, u.phones, fps=u.fps, method=method, lam=lam, n_frames=u.n_frames)
        total += float((((r.weights - prep.W[i]) ** 2) * w).sum())
        frames += u.n_frames
    return total / max(frames, 1)


def tune(prep: Prepared, lambdas=LAMBDAS, var_floors=VAR_FLOORS, leads=LEADS,
         val_share: float = 0.15, seed: int = 0, methods=("cstv", "citv", "flat"),
         progress: Callable[[str, float], None] | None = None) -> tuple[dict, dict]:
    """Chosen parameters and the search table, from held-out error within ``prep``."""
    note = progress or (lambda stage, frac: None)
    fit, val = _split(len(prep.W), val_share, seed)
    if not val:
        return {}, {"note": "too few utterances to tune; defaults kept"}
    table: dict = {"val_utterances": len(val), "cstv_setting": [], "lam": {}, "dominance": []}
    best = None
    settings = [(lead, vf) for lead in leads for vf in var_floors]
    for n, (lead, vf) in enumerate(settings):
        m = assemble(prep, {"av_lead_s": lead, "var_floor": vf}, subset=fit, label_maps={})
        scores = [_score(m, prep, val, "cstv", lam) for lam in lambdas]
        k = int(np.argmin(scores))
        table["cstv_setting"].append({"av_lead_s": lead, "var_floor": vf, "lam": lambdas[k],
                                      "err": scores[k]})
        if best is None or scores[k] < best[0]:
            best = (scores[k], lead, vf, m)
        note("tune", 0.1 + 0.5 * (n + 1) / len(settings))
    _, lead, vf, m = best
    params: dict = {"av_lead_s": lead, "var_floor": vf, "lam": {}}
    for j, method in enumerate(methods):
        scores = [_score(m, prep, val, method, lam) for lam in lambdas]
        k = int(np.argmin(scores))
        params["lam"][method] = lambdas[k]
        table["lam"][method] = {"lambdas": list(lambdas), "err": scores, "chosen": lambdas[k]}
        note("tune", 0.6 + 0.3 * (j + 1) / len(methods))
    dom = []
    for th, c in DOMINANCE:
        md = assemble(prep, {"av_lead_s": lead, "var_floor": vf, "dominance": {"theta": th, "c": c}},
                      subset=fit, label_maps={})
        dom.append((_score(md, prep, val, "dominance"), th, c))
    err, th, c = min(dom)
    params["dominance"] = {"theta": th, "c": c}
    table["dominance"] = [{"theta": t_, "c": c_, "err": e_} for e_, t_, c_ in dom]
    return params, table


def build_tuned(corpus: Corpus, n_basis: int | None = None, lam: float | None = None,
                name: str = "model", leads: Sequence[float] = LEADS,
                params: dict | None = None,
                progress: Callable[[str, float], None] | None = None) -> Model:
    """Prepare, tune on held-out training utterances (unless ``lam`` is fixed), assemble.

    ``lam`` given: every method uses it and only the variance floor / lead defaults apply.
    """
    note = progress or (lambda stage, frac: None)
    prep = prepare(corpus, n_basis=n_basis, progress=note)
    chosen, table = ({}, {"note": f"lambda fixed at {lam}"}) if lam is not None else \
        tune(prep, leads=leads, progress=note)
    if lam is not None:
        chosen = {"lam": {"cstv": lam, "citv": lam, "flat": lam}}
    merged = {**chosen, **(params or {})}
    note("assemble", 0.95)
    model = assemble(prep, merged, name=name, meta={"tuning": table})
    note("done", 1.0)
    return model
