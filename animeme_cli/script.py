"""``animeme script -o SCRIPT.txt --minutes 20``: a recording script for a studio's own actor.

Sentences of a public-domain list (default: the Harvard sentences in docs/free-text), chosen
to record the diphones and triphones of English, weighted by their frequency, in the given
length (``animeme_formats.coverage.choose_script``); read the script in docs/capture.md.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from animeme.errors import InvalidInput

DEFAULT_SENTENCES = Path(__file__).resolve().parents[1] / "docs" / "free-text" / "harvard-1-5.txt"


def register(sub) -> None:
    """Add ``script`` to an argparse ``add_subparsers()`` object."""
    s = sub.add_parser("script", help="a recording script covering the contexts of English")
    s.add_argument("-o", "--output", required=True, help="script to write (one sentence a line)")
    s.add_argument("--minutes", type=float, default=20.0, help="length of the session (default 20)")
    s.add_argument("--sentences", default=str(DEFAULT_SENTENCES),
                   help="the sentence list to choose from (one a line; # comments)")
    s.add_argument("--reference", default=None, help="text whose context frequencies weight the "
                                                     "choice (default: the sentence list itself)")
    s.add_argument("--target", type=int, default=3, help="times each context should be recorded")
    s.add_argument("--json", action="store_true", help="print the figures as JSON")
    s.set_defaults(func=run)


def read_pool(path: str, flag: str):
    """The sentences of a list file, read into phones; InvalidInput naming ``flag``."""
    from animeme_formats.coverage import Sentence, sentence_phones
    from animeme_formats.report import read_sentences

    if not Path(path).is_file():
        raise InvalidInput(f"`{flag}`: no file {path} (a sentence list, one a line)")
    pool = [Sentence(t, sentence_phones(t)) for t in dict.fromkeys(read_sentences(path))]
    if not pool:
        raise InvalidInput(f"`{flag}`: {path} holds no sentences")
    return pool


def run(args) -> int:
    """Choose and write the script; print its figures."""
    from animeme_formats.coverage import choose_script, frequencies, script_figures

    if not 0 < args.minutes <= 600:
        raise InvalidInput(f"`--minutes` must be in (0, 600], got {args.minutes:g}")
    if args.target < 1:
        raise InvalidInput(f"`--target` must be >= 1, got {args.target}")
    pool = read_pool(args.sentences, "--sentences")
    weights = frequencies(read_pool(args.reference, "--reference") if args.reference else pool)
    script = choose_script(pool, args.minutes * 60.0, weights, args.target)
    if not script:
        raise InvalidInput(f"`--minutes`: {args.minutes:g} min holds no sentence of the list")
    figures = {"sentences_file": args.sentences, **script_figures(script),
               "pool": script_figures(pool)}
    Path(args.output).write_text(_header(figures) + "".join(f"{s.text}\n" for s in script))
    print(json.dumps(figures) if args.json else _text(figures, args.output))
    return 0


def _header(f: dict) -> str:
    return (f"# recording script: {f['takes']} takes ({f['distinct_sentences']} sentences), about "
            f"{f['minutes']:.1f} min with a second of rest face before and after each take;\n"
            f"# from {f['sentences_file']}; {f['distinct_diphones']} diphones, "
            f"{f['distinct_triphones']} triphones. Read each line as one take (docs/capture.md).\n")


def _text(f: dict, out: str) -> str:
    p = f["pool"]
    lines = [f"wrote {out}: {f['takes']} takes of {f['distinct_sentences']} distinct sentences, "
             f"{f['minutes']:.1f} min, {f['phones']} phones",
             f"contexts: {f['distinct_diphones']} diphones ({f['diphones_recorded_2x']} recorded "
             f"twice or more), {f['distinct_triphones']} triphones ({f['triphones_recorded_2x']} twice "
             f"or more); {f['diphones_per_minute']:.1f} distinct diphones per minute",
             f"the list ({p['distinct_sentences']} sentences, {p['minutes']:.1f} min read once) holds "
             f"{p['distinct_diphones']} diphones and {p['distinct_triphones']} triphones"]
    if f["distinct_sentences"] == p["distinct_sentences"]:
        lines.append("every sentence of the list is in the script: a longer list (--sentences) "
                     "would cover more contexts; the rest of the time repeats them")
    return "\n".join(lines)
