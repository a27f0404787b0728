"""``animeme report`` (Table 1 and Figure 1 analogues) and ``animeme report-contexts``
(the unseen-words and free-text section of docs/evaluation.md)."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from animeme.errors import InvalidInput
from animeme_cli.common import load_model, read_json


def register(sub) -> None:
    """Add ``report`` and ``report-contexts`` to an argparse ``add_subparsers()`` object."""
    r = sub.add_parser("report", help="held-out report: Table 1 and Figure 1 analogues (Markdown + PNG)")
    r.add_argument("--pair", action="append", required=True, help="MODEL=HELDOUT_CORPUS (repeatable)")
    r.add_argument("-o", "--output", default="docs", help="folder for evaluation.md and figures")
    r.set_defaults(func=run)

    c = sub.add_parser("report-contexts", help="unseen-words split and free-text context levels: "
                                               "the section of docs/evaluation.md (issue 11)")
    c.add_argument("--model", required=True, help="model built from the unseen-words split's training part")
    c.add_argument("--heldout", required=True, help="the split's held-out corpus")
    c.add_argument("--split", required=True, help="the unseen-words split JSON (split-corpus --hold-out-words)")
    c.add_argument("--free-text", required=True, help="sentences, one a line (e.g. docs/free-text/harvard-1-5.txt)")
    c.add_argument("--free-text-model", default="default", help="model the free text is synthesised with")
    c.add_argument("--standard", default=None, help="MODEL=HELDOUT_CORPUS: also the chosen contexts "
                                                    "against the paper's on the standard held-out split")
    c.add_argument("-o", "--output", default="docs/evaluation.md", help="page whose section is rewritten")
    c.set_defaults(func=run_contexts)


def run(args) -> int:
    """Write evaluation.md (Table 1 and Figure 1 analogues) for MODEL=CORPUS pairs."""
    from model_store.corpus import load_corpus
    from animeme_formats.report import write_report

    pairs = []
    for item in args.pair:
        ref, sep, corpus = item.partition("=")
        if not sep or not ref or not corpus:
            raise InvalidInput(f"`--pair` must be MODEL=CORPUS, got {item!r}")
        model = load_model(ref)[1]
        pairs.append((model, load_corpus(corpus, kind=model.kind)))
    page = write_report(pairs, args.output, command="animeme report " + " ".join(
        f"--pair {p}" for p in args.pair) + f" -o {args.output}")
    print(f"wrote {page}", file=sys.stderr)
    return 0


def run_contexts(args) -> int:
    """Rewrite the context-levels section of docs/evaluation.md (and its JSON beside it)."""
    from tqdm import tqdm

    from animeme.evaluate import evaluate_contexts
    from animeme_formats.report import (PAPER_LABEL, context_systems, contexts_section,
                                        free_text_contexts, read_sentences, replace_section)
    from model_store.corpus import load_corpus

    model = load_model(args.model)[1]
    split = read_json(args.split, "--split")
    if not isinstance(split, dict) or not isinstance(split.get("words"), list):
        raise InvalidInput(f"`--split`: {args.split} is not an unseen-words split (no `words`; "
                           "write one with `animeme split-corpus --hold-out-words`)")
    split["path"] = args.split
    corpus = load_corpus(args.heldout, kind=model.kind)
    bar = tqdm(total=len(corpus.utterances), desc="unseen words", unit="utt", file=sys.stderr, leave=False)

    def step(n, total):
        bar.n = n
        bar.refresh()

    try:
        unseen = evaluate_contexts(context_systems(model), corpus, ["cstv", PAPER_LABEL], progress=step)
    finally:
        bar.close()
    free_model = load_model(args.free_text_model)[1]
    sentences = read_sentences(args.free_text)
    paper = free_model.with_params(free_model.params.replace(contexts="paper"))
    free = {"file": args.free_text, "chosen": free_text_contexts(free_model, sentences),
            "paper": free_text_contexts(paper, sentences)}
    standard = None
    if args.standard:
        ref, sep, held = args.standard.partition("=")
        if not sep or not ref or not held:
            raise InvalidInput(f"`--standard` must be MODEL=HELDOUT_CORPUS, got {args.standard!r}")
        std_model = load_model(ref)[1]
        systems = {k: v for k, v in context_systems(std_model).items() if k in ("cstv", PAPER_LABEL, "flat")}
        standard = evaluate_contexts(systems, load_corpus(held, kind=std_model.kind), ["cstv"])
        standard["model"], standard["contexts"] = std_model.name, std_model.params.contexts
    command = (f"animeme report-contexts --model {args.model} --heldout {args.heldout} --split "
               f"{args.split} --free-text {args.free_text} --free-text-model {args.free_text_model} "
               + (f"--standard {args.standard} " if args.standard else "") + f"-o {args.output}")
    page = replace_section(args.output, contexts_section(unseen, split, model, free, free_model, command,
                                                         standard))
    Path(page).with_name(Path(page).stem + "-contexts.json").write_text(
        json.dumps({"unseen_words": unseen, "free_text": free, "standard": standard}, indent=1))
    print(f"wrote {page}", file=sys.stderr)
    return 0
