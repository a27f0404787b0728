"""The viseme solve (``animeme.viseme_track.track``) on a line of speech: milliseconds per
call, ADMM iterations, and the rest of ``viseme_weights`` (the per-frame fits that start it).

    .venv/bin/python bench/viseme_solve.py [--text "..."] [--repeat 7]
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

TEXT = "Place blue at B nine now, and bring the map of the old bay back to me soon."


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--text", default=TEXT)
    ap.add_argument("--model", default="model_store/models/grid-s1-arkit.h5")
    ap.add_argument("--repeat", type=int, default=7)
    a = ap.parse_args()
    from animeme import drive as dr
    from animeme import viseme_track as vt
    from animeme.synthesis import synthesize
    from animeme_formats import text_to_segments
    from model_store.format import load_model

    model = load_model(a.model)
    syn = synthesize(model, text_to_segments(a.text, model).segments, fps=60)
    calls: list[tuple] = []
    real = vt.track

    def spy(*args, **kw):
        calls.append((args, kw))
        return real(*args, **kw)

    dr.track = spy
    dr.drive(syn, channels="visemes")
    dr.track = real
    args, kw = calls[-1]
    T = args[1].shape[0]
    solve, cpu, whole = [], [], []
    for _ in range(a.repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        W = real(*args, **kw)
        solve.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
        t0 = time.perf_counter()
        dr.drive(syn, channels="visemes")
        whole.append(time.perf_counter() - t0)
    print(f"load {os.getloadavg()[0]:.2f}; {syn.duration:.2f} s line, {T} frames, "
          f"{vt.track.iterations} ADMM iterations")
    print(f"track: median {1000 * np.median(solve):.1f} ms, best {1000 * min(solve):.1f} ms "
          f"(CPU time median {1000 * np.median(cpu):.1f} ms); "
          f"drive(channels='visemes'): median {1000 * np.median(whole):.1f} ms")
    print(f"rows on the simplex: {bool(np.allclose(W.sum(axis=1), 1.0))}")


if __name__ == "__main__":
    main()
