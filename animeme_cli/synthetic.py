"""``animeme synthetic-corpus -o DIR``: a SYNTHETIC virtual-speaker corpus (tests, benchmarks)."""

from __future__ import annotations

import sys

from animeme.errors import InvalidInput


def register(sub) -> None:
    """Add ``synthetic-corpus`` to an argparse ``add_subparsers()`` object."""
    g = sub.add_parser("synthetic-corpus", help="write a SYNTHETIC virtual-speaker corpus (tests, benchmarks)")
    g.add_argument("-o", "--output", required=True)
    g.add_argument("--utterances", type=int, default=100)
    g.add_argument("--seed", type=int, default=0)
    g.add_argument("--kind", choices=("points", "weights"), default="points")
    g.set_defaults(func=run)


def run(args) -> int:
    """Write the corpus and say what it holds."""
    from model_store.corpus import write_corpus
    from model_store.synthetic import synthetic_corpus

    if args.utterances < 1:
        raise InvalidInput(f"`--utterances` must be >= 1, got {args.utterances}")
    c = synthetic_corpus(args.utterances, seed=args.seed, kind=args.kind)
    write_corpus(args.output, c)
    frames = sum(u.n_frames for u in c.utterances)
    print(f"wrote SYNTHETIC corpus {args.output}: {len(c.utterances)} utterances, {frames} frames "
          f"({c.kind}, virtual speaker, seed {args.seed})", file=sys.stderr)
    return 0
