"""``animeme report-free-english``: the free-English protocol (issue 22) as a command."""

from __future__ import annotations

import json
import shlex
import sys
from pathlib import Path

from animeme.errors import InvalidInput
from animeme_cli.common import load_model


def register(sub) -> None:
    f = sub.add_parser("report-free-english", help="speech-frame correlations of jawOpen and the mouth "
                                                   "channels on other faces (docs/evaluation.md section)")
    f.add_argument("--pair", action="append", required=True,
                   help="LABEL=MODEL=CORPUS (repeatable): a weights model and a captured corpus it never saw")
    f.add_argument("--plot", default=None, help="LABEL of the pair whose first clips are plotted")
    f.add_argument("--before", default=None, help="another model drawn beside it in the plot")
    f.add_argument("-o", "--output", default="docs/evaluation.md", help="page whose section is rewritten")
    f.add_argument("--json", action="store_true", help="print the figures as JSON too")
    f.set_defaults(func=run)


def _pairs(items):
    out = []
    for item in items:
        parts = item.split("=")
        if len(parts) != 3 or not all(parts):
            raise InvalidInput(f"`--pair` must be LABEL=MODEL=CORPUS, got {item!r}")
        out.append(tuple(parts))
    return out


def run(args) -> int:
    from animeme.speech_r import speech_correlations
    from animeme_formats.free_english import BEGIN, END, plot_jaw, section
    from animeme_formats.report import replace_section
    from model_store.corpus import load_corpus

    rows, results, corpora = [], {}, {}
    for label, mref, cpath in _pairs(args.pair):
        ref, model = load_model(mref)
        if model.kind != "weights":
            raise InvalidInput(f"`--pair` {label}: the protocol needs a weights (ARKit) model, {mref} is {model.kind}")
        corpus = load_corpus(cpath, kind="weights")
        res = speech_correlations(model, corpus)
        rows.append((label, ref, res))
        results[label] = {"model": ref, "corpus": cpath, **res}
        corpora[label] = (model, corpus)
        print(f"{label}: jaw cstv {res['jaw']['cstv']:.3f} flat {res['jaw']['flat']:.3f} "
              f"rule {res['jaw']['rule']:.3f}; mouth cstv {res['mouth']['cstv']:.3f}", file=sys.stderr)
    page = Path(args.output)
    plot = None
    if args.plot:
        if args.plot not in corpora:
            raise InvalidInput(f"`--plot` {args.plot!r} is none of the pairs' labels: {sorted(corpora)}")
        model, corpus = corpora[args.plot]
        models = [("this model", model)] + ([("before", load_model(args.before)[1])] if args.before else [])
        fig = page.parent / "figures" / "free-english-jaw.png"
        fig.parent.mkdir(parents=True, exist_ok=True)
        plot_jaw(models, corpus, fig)
        plot = str(fig.relative_to(page.parent))
    q = shlex.quote
    command = "animeme report-free-english " + " ".join(f"--pair {q(p)}" for p in args.pair) + (
        f" --plot {q(args.plot)}" if args.plot else "") + (f" --before {q(args.before)}" if args.before else "")
    replace_section(page, section(rows, command, plot), BEGIN, END)
    page.with_name("evaluation-free-english.json").write_text(json.dumps(results, indent=1) + "\n")
    if args.json:
        print(json.dumps(results))
    print(f"wrote {page}", file=sys.stderr)
    return 0
