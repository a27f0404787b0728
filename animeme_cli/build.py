"""``animeme build CORPUS -o MODEL.h5``: the one tuned build (``animeme.build.build``)."""

from __future__ import annotations

import sys
from pathlib import Path

from animeme_cli.common import progress_bar, to_float


def register(sub) -> None:
    """Add ``build`` to an argparse ``add_subparsers()`` object."""
    b = sub.add_parser("build", help="corpus -> model (HDF5), lambda chosen on held-out data")
    b.add_argument("corpus")
    b.add_argument("-o", "--output", required=True)
    b.add_argument("--basis", type=int, default=None, help="basis size (points; default: 99%% variance)")
    b.add_argument("--lam", "--lambda", dest="lam", default="auto", help="auto (held-out) or a number")
    b.add_argument("--name", default=None)
    b.add_argument("--channel-set", default=None)
    b.add_argument("--kind", choices=("points", "weights"), default=None)
    b.add_argument("--leads", default=None, help="audio-visual lead candidates in s, e.g. 0,0.02,0.04")
    b.add_argument("--heldout", default=None, help="score this held-out corpus and store the figures in the model")
    b.add_argument("--attribution", default=None, help="data attribution stored in the model")
    b.add_argument("--prior-blend", default=None,
                   help="the additive intercepts' share of the phonetic prior (0-1) instead of the tuned one")
    b.set_defaults(func=run)


def run(args) -> int:
    """Build, optionally score a held-out corpus into the model's meta, and save."""
    from animeme.build import build
    from model_store.corpus import load_corpus
    from model_store.format import save_model

    corpus = load_corpus(args.corpus, channel_set=args.channel_set, kind=args.kind)
    lam = None if args.lam == "auto" else to_float(args.lam, "--lambda")
    leads = tuple(to_float(x, "--leads") for x in args.leads.split(",")) if args.leads else (0.0,)
    name = args.name or Path(args.output).stem
    bar, note = progress_bar(f"build {name}")
    try:
        blend = None if args.prior_blend is None else to_float(args.prior_blend, "--prior-blend")
        model = build(corpus, n_basis=args.basis, lam=lam, name=name, leads=leads, progress=note,
                      prior_blend=blend)
    finally:
        bar.close()
    extra = {}
    if args.attribution:
        extra["attribution"] = args.attribution
    if args.heldout:
        from animeme.evaluate import evaluate_model
        held = load_corpus(args.heldout, kind=model.kind)
        res = evaluate_model(model, held)
        extra["evaluation"] = {"corpus": Path(args.heldout).name, "n_utterances": res["n_utterances"],
                               **({"frame": res["frame"]} if res.get("frame") else {}),
                               **{m: {k: v for k, v in f.items() if v is not None}
                                  for m, f in {**res["methods"], "basis": res["references"]["basis"]}.items()}}
    if extra:
        from dataclasses import replace
        from types import MappingProxyType
        model = replace(model, meta=MappingProxyType({**model.meta, **extra}))
    save_model(model, args.output)
    info = model.info()
    print(f"wrote {args.output}: {info['kind']} model, {info['channels']} channels, basis {info['basis']}, "
          f"lambda {info['lam']}, {info['triphones_ge2']} triphones with >= 2 occurrences, "
          f"{info['train_utterances']} training utterances", file=sys.stderr)
    return 0
