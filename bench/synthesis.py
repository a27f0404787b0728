"""In-process synthesis time per method for 1, 10 and 60 s utterances.

    python bench/synthesis.py [--json] [--model REF] [--fps 60] [--repeat 30]

Prints one JSON object ``{"cstv": {"1": ms, "10": ms, "60": ms}, ...}`` (median ms of the
synthesis to basis weights, which is what a GLB carries) with --json, else a table; the
model, the 60 s / 10 s cost ratio and the time to decode the weights to channel values (a
landmark model has ~1400 channels; `Synthesis.values` decodes on first use) go to stderr.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time

from _common import load_or_build_model, random_utterance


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
    if args.json:
        print(json.dumps(out))
    else:
        print(f"{'method':<10} {'1 s':>9} {'10 s':>9} {'60 s':>9}   (median ms)")
        for m, r in out.items():
            print(f"{m:<10} {r['1']:>9.3f} {r['10']:>9.3f} {r['60']:>9.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
