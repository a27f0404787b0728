"""In-process synthesis time per method for 1, 10 and 60 s utterances.

    python bench/synthesis.py [--json] [--model REF] [--fps 60] [--repeat 30]

Prints one JSON object ``{"cstv": {"1": ms, "10": ms, "60": ms}, ...}`` (median ms of the
synthesis to basis weights, which is what a GLB carries) with --json, else a table; the
model, the 60 s / 10 s cost ratio and the time to decode the weights to channel values (a
landmark model has ~1400 channels; `Synthesis.values` decodes on first use) go to stderr.

Also to stderr, for cstv at 1, 10 and 60 s: the median time of ``synthesize`` against the
median time of a bare ``scipy.linalg.solveh_banded`` call on the banded system it solves (the
same system, captured from ``animeme.solver``, timed alone in the same run) and of the whole
``smooth_solve`` (which also builds the bands), with their ratios: what synthesis costs beyond
the one banded Cholesky it needs.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time

from _common import load_or_build_model, random_utterance


def solve_share(model, phones, fps: float, repeat: int) -> dict[str, float]:
    """Median ms of ``synthesize(cstv)``, of its ``smooth_solve`` and of a bare
    ``scipy.linalg.solveh_banded`` call on the same banded system, timed in alternating blocks.

    The system is captured from one synthesis: ``smooth_solve``'s arguments and the exact
    ``(ab, rhs)`` it hands LAPACK (``animeme.solver.pbsv``, what ``solveh_banded`` calls).
    """
    from scipy.linalg import solveh_banded

    import animeme.solver as solver
    import animeme.synthesis as synthesis

    seen: dict = {}
    real_pbsv, real_smooth = solver.pbsv, solver.smooth_solve

    def record_pbsv(ab, rhs):
        seen["banded"] = (ab.copy(), rhs.copy())
        return real_pbsv(ab, rhs)

    def record_smooth(a, b, lam, k=2):
        seen["smooth"] = (a.copy(), b.copy(), lam.copy(), k)
        return real_smooth(a, b, lam, k)

    solver.pbsv, synthesis.smooth_solve = record_pbsv, record_smooth
    try:
        synthesis.synthesize(model, phones, fps=fps, method="cstv")
    finally:
        solver.pbsv, synthesis.smooth_solve = real_pbsv, real_smooth
    (ab, rhs), (a, b, lam, k) = seen["banded"], seen["smooth"]
    kw = dict(overwrite_ab=True, overwrite_b=True, check_finite=False)
    times: dict[str, list[float]] = {"synthesize": [], "smooth_solve": [], "solveh_banded": []}
    for _ in range(5):                  # alternating blocks: warm caches, drift shared by all
        for _ in range(max(1, repeat // 5)):
            t0 = time.perf_counter()
            synthesis.synthesize(model, phones, fps=fps, method="cstv")
            times["synthesize"].append(time.perf_counter() - t0)
        for _ in range(max(1, repeat // 5)):
            t0 = time.perf_counter()
            real_smooth(a, b, lam, k)
            times["smooth_solve"].append(time.perf_counter() - t0)
        for _ in range(max(1, repeat // 5)):
            ab_in, rhs_in = ab.copy(), rhs.copy()        # solveh_banded overwrites its inputs
            t0 = time.perf_counter()
            solveh_banded(ab_in, rhs_in, **kw)
            times["solveh_banded"].append(time.perf_counter() - t0)
    return {name: statistics.median(v) * 1e3 for name, v in times.items()}


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--model", default=None)
    ap.add_argument("--fps", type=float, default=60.0)
    ap.add_argument("--repeat", type=int, default=30)
    args = ap.parse_args()
    from animeme.synthesis import METHODS, synthesize

    model = load_or_build_model(args.model)
    out: dict[str, dict[str, float]] = {}
    decoded: dict[str, float] = {}
    for method in METHODS:
        out[method] = {}
        for sec in (1, 10, 60):
            phones = random_utterance(model, sec, seed=sec)
            synthesize(model, phones, fps=args.fps, method=method)          # warm up
            n = args.repeat if sec < 60 else max(5, args.repeat // 3)
            times, decode = [], []
            for _ in range(n):
                t0 = time.perf_counter()
                r = synthesize(model, phones, fps=args.fps, method=method)
                times.append((time.perf_counter() - t0) * 1e3)
            for _ in range(n if method == "cstv" else 0):     # decoding is the same for every method
                r = synthesize(model, phones, fps=args.fps, method=method)
                t1 = time.perf_counter()
                r.values                                                    # decode to channels
                decode.append((time.perf_counter() - t1) * 1e3)
            out[method][str(sec)] = round(statistics.median(times), 3)
            if decode:
                decoded[str(sec)] = round(statistics.median(decode), 3)
    print(f"model {model.name} ({model.kind}, basis {model.n_basis}, {len(model.channels)} channels), "
          f"{args.fps:g} fps; cstv 60 s / 10 s = {out['cstv']['60'] / out['cstv']['10']:.2f}x; "
          f"decoding weights to channel values adds (ms) {decoded}", file=sys.stderr)
    for sec in (1, 10, 60):                                     # the utterances above
        utt = random_utterance(model, sec, seed=sec)
        share = solve_share(model, utt, args.fps, max(args.repeat, 100) if sec < 60 else args.repeat)
        bare = share["solveh_banded"]
        print(f"cstv {sec} s, {args.fps:g} fps (median ms): synthesize {share['synthesize']:.3f}, "
              f"its smooth_solve {share['smooth_solve']:.3f}, bare solveh_banded {bare:.3f}; "
              f"synthesize / solveh_banded = {share['synthesize'] / bare:.2f}x, "
              f"smooth_solve / solveh_banded = {share['smooth_solve'] / bare:.2f}x", file=sys.stderr)
    if args.json:
        print(json.dumps(out))
    else:
        print(f"{'method':<10} {'1 s':>9} {'10 s':>9} {'60 s':>9}   (median ms)")
        for m, r in out.items():
            print(f"{m:<10} {r['1']:>9.3f} {r['10']:>9.3f} {r['60']:>9.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
