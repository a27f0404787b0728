"""``animeme coverage CORPUS``: which contexts of free English a corpus covers, and what falls
to which level (``animeme_formats.coverage.coverage``)."""

from __future__ import annotations

import json

from animeme_cli.script import DEFAULT_SENTENCES, read_pool


def register(sub) -> None:
    """Add ``coverage`` to an argparse ``add_subparsers()`` object."""
    c = sub.add_parser("coverage", help="contexts of free English a corpus covers, and their levels")
    c.add_argument("corpus", help="a corpus directory")
    c.add_argument("--reference", default=str(DEFAULT_SENTENCES),
                   help="free English to measure against: sentences, one a line (default: the "
                        "Harvard sentences of docs/free-text; a script from `animeme script`)")
    c.add_argument("--min-count", type=int, default=2, help="occurrences a context level needs")
    c.add_argument("--json", action="store_true")
    c.set_defaults(func=run)


def run(args) -> int:
    """Print the coverage report of the corpus against the reference text."""
    from animeme.errors import InvalidInput
    from animeme_formats.coverage import coverage
    from model_store.corpus import load_corpus

    if args.min_count < 1:
        raise InvalidInput(f"`--min-count` must be >= 1, got {args.min_count}")
    corpus = load_corpus(args.corpus)
    ref = read_pool(args.reference, "--reference")
    report = {"corpus_path": args.corpus, "utterances": len(corpus.utterances),
              "reference_path": args.reference,
              **coverage(([p for p, _, _ in u.phones] for u in corpus.utterances), ref, args.min_count)}
    print(json.dumps(report) if args.json else format_report(report))
    return 0


def format_report(r: dict) -> str:
    """The coverage report as text."""
    c, ref = r["corpus"], r["reference"]
    lines = [f"corpus {r['corpus_path']}: {r['utterances']} utterances, {c['phones']} phones, "
             f"{c['distinct_phones']} distinct phones, {c['distinct_diphones']} diphones, "
             f"{c['distinct_triphones']} triphones",
             f"against {r['reference_path']}: {ref['sentences']} sentences, {ref['phones']} phones, "
             f"{ref['distinct_diphones']} diphones, {ref['distinct_triphones']} triphones"]
    for kind in ("diphones", "triphones"):
        k = r[kind]
        lines.append(f"{kind}: {k['seen']} of {k['types']} seen ({k['seen_share']:.0%}), "
                     f"{k['enough']} at least {r['min_count']} times ({k['enough_share']:.0%}; "
                     f"{k['occurrences_enough_share']:.0%} of the text's occurrences)")
    lv = r["levels"]
    lines.append("each phone of the text falls to: " + ", ".join(
        f"{name} {lv[name]['share']:.1%}" for name in ("triphone", "biphone", "phone", "none")))
    if r["missing_phones"]:
        lines.append("phones the corpus lacks (a stand-in animates them): " + " ".join(r["missing_phones"]))
    lines.append("most frequent diphones to record: " + " ".join(r["most_frequent_uncovered_diphones"]))
    return "\n".join(lines)
