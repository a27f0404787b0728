"""``animeme evaluate --model M --corpus C``: held-out figures per method (a table or JSON)."""

from __future__ import annotations

import json
import sys

from animeme.errors import InvalidInput
from animeme.params import METHODS
from animeme_cli.common import load_model


def register(sub) -> None:
    """Add ``evaluate`` to an argparse ``add_subparsers()`` object."""
    e = sub.add_parser("evaluate", help="held-out figures per method")
    e.add_argument("--model", default="default")
    e.add_argument("--corpus", required=True)
    e.add_argument("--methods", default=",".join(METHODS))
    e.add_argument("--json", action="store_true")
    e.add_argument("--plot", default=None, help="write the Figure 1 analogue (PNG)")
    e.add_argument("--utterance", default=None, help="utterance for --plot")
    e.add_argument("--allow-train", action="store_true", help="score training utterances too")
    e.add_argument("--allow-other-face", action="store_true",
                   help="score a points corpus whose basis projection error says it is another "
                        "face than the model's speaker (refused by default), with a warning")
    e.set_defaults(func=run)


def run(args) -> int:
    """Score the corpus held out; print a table (or JSON), optionally plot Figure 1."""
    from tqdm import tqdm

    from model_store.corpus import load_corpus
    from animeme.evaluate import evaluate_model
    from animeme_formats.report import plot_figure1

    model = load_model(args.model)[1]
    corpus = load_corpus(args.corpus, kind=model.kind)
    methods = [m.strip() for m in args.methods.split(",") if m.strip()]
    for m in methods:
        if m not in METHODS:
            raise InvalidInput(f"`--methods`: {m!r} is not one of {', '.join(METHODS)}")
    projection = projection_check(model, corpus, args.allow_other_face)
    bar = tqdm(total=len(corpus.utterances), desc="evaluate", unit="utt", file=sys.stderr, leave=False)

    def step(n, total):
        bar.n = n
        bar.refresh()

    try:
        result = evaluate_model(model, corpus, methods, allow_train=args.allow_train, progress=step)
    finally:
        bar.close()
    if projection is not None:
        result["projection"] = projection.summary()
    if args.plot:
        from animeme.evaluate import in_model_frame
        corpus = in_model_frame(model, corpus)[0]  # the plot shows what was scored
        u = corpus.utterances[0]
        if args.utterance:
            u = next((x for x in corpus.utterances if x.id == args.utterance), None)
            if u is None:
                raise InvalidInput(f"`--utterance` {args.utterance!r} is not in the corpus")
        plot_figure1(model, u, methods, args.plot)
    if args.json:
        print(json.dumps(result))
    else:
        print(format_table(result))
    return 0


def projection_check(model, corpus, allow: bool):
    """The basis projection test of a points corpus (``animeme.projection``), printed; None
    for weights. Raises OtherFace for another face unless ``allow``, which warns instead."""
    from animeme.evaluate import in_model_frame
    from animeme.projection import check_projection

    if model.kind != "points":
        return None
    p = check_projection(model, in_model_frame(model, corpus)[0], allow=allow)
    warn = "warning: " if p.other_face or p.floor_mm is None else ""
    print(f"animeme: {warn}{p.message()}", file=sys.stderr)
    return p


def format_table(result: dict) -> str:
    """A plain-text table of an evaluation result."""
    cols = ("gamma", "disp_error", "lip_disp_error", "lve_mm", "closure_rate", "rmse", "rmse_speech")
    rows = [("method",) + cols]
    allm = dict(result["methods"]) | dict(result.get("references", {}))
    for m, f in allm.items():
        rows.append((m,) + tuple("-" if f.get(c) is None else f"{f[c]:.3f}" for c in cols))
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    lines = [f"{result['n_utterances']} held-out utterances, model {result.get('model')}"]
    fr = result.get("frame")
    if fr:
        lines.append(f"corpus put into the model's face frame (from its {fr['source']}): rotation "
                     f"{fr['rotation_deg']:.2f} deg, scale {fr['scale']:.4f}, translation "
                     f"{fr['translation_mm']:.2f} mm; stable-point residual {fr['residual_mm']:.3f} mm "
                     f"(limit {fr['limit_mm']:g} mm)")
    elif result.get("kind") == "points":
        lines.append("the model has no face frame (an older file): the corpus is scored in its own frame")
    lines += ["  ".join(c.ljust(w) for c, w in zip(r, widths)) for r in rows]
    return "\n".join(lines)
