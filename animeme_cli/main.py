"""The ``animeme`` command line: the top floor, which may import every package.

One module per command (``build``, ``synthesize``, ``evaluate``, ``info``, ``report`` with
``report-contexts``, ``synthetic``, ``script``, ``coverage``), plus ``capture`` (ingest-video, ingest-arkit,
split-corpus) and ``service`` (serve, worker, models); each has ``register(subparsers)``.
Every module imports only the standard library and small pieces of the core at import: the
commands load what they use, so ``animeme --help`` is quick and ``animeme synthesize`` loads
only the synthesis path. Every AnimemeError becomes one line on stderr and exit status 2.
"""

from __future__ import annotations

import argparse
import os
import sys

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from animeme.errors import AnimemeError  # noqa: E402
from animeme_cli import (build, capture, coverage, evaluate, free_english, info, report, script,  # noqa: E402
                         service, synthesize, synthetic)

COMMANDS = (build, synthesize, evaluate, info, report, free_english, synthetic, capture, script, coverage,
            service)


def build_parser() -> argparse.ArgumentParser:
    """The ``animeme`` parser with every command's subparser."""
    p = argparse.ArgumentParser(prog="animeme", description="Data-faithful 3D lip-sync.")
    sub = p.add_subparsers(dest="command", required=True)
    for command in COMMANDS:
        command.register(sub)
    return p


def main(argv: list[str] | None = None) -> int:
    """Run the command ``argv`` names; its exit status (2 for an AnimemeError)."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except AnimemeError as exc:
        print(f"animeme: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:                      # `animeme ... | head`: the reader left
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1


if __name__ == "__main__":
    sys.exit(main())
