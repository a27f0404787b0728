"""Time to produce the curves reply (synthesis + the one render) for one utterance.

    python bench/render.py [--model grid-s1] [--seconds 10] [--fps 60] [--repeat 30] [--output curves]
                           [--frames full|basis]

Prints the median ms of the synthesis (to basis weights), of the render (decode to channel
values, round, serialise) and of the two together, and the reply size, for the model's
cstv curves at ``--fps`` (``--frames basis``: the compact curves form of a points model,
docs/formats.md). Figures are printed, never asserted; compare ratios within a run.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time

from _common import load_or_build_model, random_utterance


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--model", default="grid-s1")
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--fps", type=float, default=60.0)
    ap.add_argument("--repeat", type=int, default=30)
    ap.add_argument("--output", default="curves", choices=("curves", "csv", "glb"))
    ap.add_argument("--frames", default="full", choices=("full", "basis"))
    args = ap.parse_args()
    from animeme.synthesis import synthesize
    from animeme_formats.outputs import render

    model = load_or_build_model(args.model)
    phones = random_utterance(model, args.seconds, seed=10)
    synth, rend, total = [], [], []
    body = b""
    for _ in range(args.repeat + 1):                    # the first round warms up
        t0 = time.perf_counter()
        syn = synthesize(model, phones, fps=args.fps, method="cstv")
        t1 = time.perf_counter()
        body, _media = render(syn, model.name, args.output, frames=args.frames)
        t2 = time.perf_counter()
        synth.append((t1 - t0) * 1e3)
        rend.append((t2 - t1) * 1e3)
        total.append((t2 - t0) * 1e3)
    med = {k: statistics.median(v[1:]) for k, v in
           (("synthesis", synth), ("render", rend), ("total", total))}
    print(f"model {model.name} ({model.kind}, {len(model.channels)} channels), {args.seconds:g} s "
          f"at {args.fps:g} fps, {args.output} ({args.frames}): synthesis {med['synthesis']:.2f} ms, render "
          f"{med['render']:.2f} ms, reply {med['total']:.2f} ms (median of {args.repeat}), "
          f"{len(body) / 1e6:.2f} MB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
