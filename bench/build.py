"""Model build time on SYNTHETIC corpora of 10k, 75k and 300k frames, the bounded-weights
solvers on our shapes, and the load time of a model with 10,000 triphones.

    python bench/build.py [--json] [--sizes 10000,75000,300000]
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from _common import random_utterance  # noqa: F401  (sets sys.path and BLAS threads)


def _corpus_of(frames: int):
    from model_store.synthetic import synthetic_corpus
    n = max(1, frames // 100)
    c = synthetic_corpus(n, seed=frames)
    while sum(u.n_frames for u in c.utterances) < frames:
        n = int(n * 1.1) + 1
        c = synthetic_corpus(n, seed=frames)
    return c


def bench_build(frames: int) -> dict:
    from animeme.assemble import assemble, prepare
    from animeme.tuning import tune
    c = _corpus_of(frames)
    F = sum(u.n_frames for u in c.utterances)
    t0 = time.perf_counter()
    prep = prepare(c)
    t1 = time.perf_counter()
    params, _ = tune(prep)
    t2 = time.perf_counter()
    assemble(prep, params)
    t3 = time.perf_counter()
    return {"frames": F, "utterances": len(c.utterances), "prepare_s": round(t1 - t0, 2),
            "tune_s": round(t2 - t1, 2), "assemble_s": round(t3 - t2, 2), "total_s": round(t3 - t0, 2)}


def bench_weights() -> dict:
    """Per-frame bounded least squares, 30 basis rows over 200 channels (ms per frame).

    osqp runs without polishing (its C code prints a line per solve otherwise); the closed
    form is exact for our orthogonal PCA-farthest basis, BVLS exact for any basis.
    """
    from animeme.basis import fit_weights, select_basis
    rng = np.random.default_rng(0)
    X = rng.normal(size=(3000, 8)) @ rng.normal(size=(8, 200)) + rng.normal(0, 0.1, (3000, 200))
    b = select_basis(X, n_basis=30)
    Xt = X[:300]
    out = {}
    for method in ("closed", "bvls"):
        t0 = time.perf_counter()
        fit_weights(Xt, b, method=method)
        out[f"{method}_ms_per_frame"] = round((time.perf_counter() - t0) * 1e3 / len(Xt), 4)
    try:
        import osqp
        import scipy.sparse as sp
        Bt = b.B.T
        P = sp.csc_matrix(Bt.T @ Bt)
        solver = osqp.OSQP()
        q0 = -(Bt.T @ (Xt[0] - b.x0))
        solver.setup(P, q0, sp.identity(b.n, format="csc"), b.lower, b.upper, verbose=False,
                     polishing=False, eps_abs=1e-9, eps_rel=1e-9)
        t0 = time.perf_counter()
        for x in Xt:
            solver.update(q=-(Bt.T @ (x - b.x0)))
            solver.solve()
        out["osqp_ms_per_frame"] = round((time.perf_counter() - t0) * 1e3 / len(Xt), 4)
    except ImportError:
        out["osqp_ms_per_frame"] = None
    return out


def bench_load_10k() -> dict:
    """Save and load a model whose phone inventory has 10,000 triphones."""
    from types import MappingProxyType
    from dataclasses import replace
    from animeme.animemes import Inventory
    from animeme.tables import GRID, Level, N_COEF
    from model_store.format import load_model, save_model
    from model_store.synthetic import synthetic_corpus
    from animeme.assemble import build_untuned
    base = build_untuned(synthetic_corpus(20, seed=5), name="load-bench")
    inv = base.inventories["phones"]
    N, K, C = 40, 10_000, len(base.channels)            # a realistic basis size
    rng = np.random.default_rng(0)

    def level(keys):
        n = len(keys)
        return Level(tuple(keys), rng.integers(1, 9, n), rng.normal(size=(n, N_COEF, N)),
                     rng.random((n, GRID, N)))

    tri = level([f"P{i // 400}-Q{i % 400}+R{i % 7}" for i in range(K)])
    flat = replace(inv.flat, mean=rng.normal(size=(len(inv.flat.keys), N)),
                   var=rng.random((len(inv.flat.keys), N)))
    big = Inventory(tri, level(inv.biphone.keys), level(inv.phone.keys), flat, inv.dur_keys,
                    inv.dur_mean, inv.dur_std, inv.dur_count)
    model = replace(base, B=rng.normal(size=(N, C)), lower=-np.ones(N), upper=np.ones(N),
                    explained=np.ones(N) / N, weight_var=np.ones(N),
                    inventories=MappingProxyType({"phones": big}))
    with tempfile.TemporaryDirectory() as d:
        p = save_model(model, Path(d) / "big.h5")
        t0 = time.perf_counter()
        m = load_model(p)
        _ = [lv.index() for i in m.inventories.values() for lv in i.levels.values()]
        dt = time.perf_counter() - t0
        size = p.stat().st_size
    return {"triphones": K, "basis": N, "load_s": round(dt, 3), "file_mb": round(size / 1e6, 2)}


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--sizes", default="10000,75000,300000")
    args = ap.parse_args()
    res = {"build": {s: bench_build(int(s)) for s in args.sizes.split(",")},
           "weights": bench_weights(), "load": bench_load_10k()}
    if args.json:
        print(json.dumps(res))
    else:
        for s, r in res["build"].items():
            print(f"build {r['frames']:>7} frames ({r['utterances']} utt): prepare {r['prepare_s']} s, "
                  f"tune {r['tune_s']} s, assemble {r['assemble_s']} s, total {r['total_s']} s")
        print("bounded weights (ms/frame):", res["weights"])
        print("load 10k-triphone model:", res["load"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
