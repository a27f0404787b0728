"""What the CLI's commands share: loading a model by reference, reading a flag's file, a
progress bar. Standard library only at import: the commands load what they use."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from animeme.errors import InvalidInput


def progress_bar(desc: str):
    """A tqdm bar on stderr and ``note(stage, frac)`` moving it; close the bar when done."""
    from tqdm import tqdm

    bar = tqdm(total=100, desc=desc, unit="%", file=sys.stderr, leave=False,
               bar_format="{desc}: {percentage:3.0f}%|{bar}| {postfix}")

    def note(stage: str, frac: float) -> None:
        bar.set_postfix_str(stage)
        bar.n = int(round(100 * frac))
        bar.refresh()

    return bar, note


def load_model(ref: str):
    """``(name@version, Model)`` behind a path or a registered reference (``default``,
    ``name``, ``name@version``): the reference a reply names, as the API's do."""
    from model_store.registry import Registry

    return Registry().load(ref, field="--model", allow_paths=True)


def to_float(text: str, flag: str) -> float:
    """``text`` as a number; InvalidInput naming ``flag`` otherwise."""
    try:
        return float(text)
    except ValueError:
        raise InvalidInput(f"`{flag}` must be a number (or 'auto'), got {text!r}") from None


def read_json(path: str, flag: str):
    """The JSON document in the file ``path`` given to ``flag``."""
    try:
        return json.loads(Path(path).read_text())
    except OSError as exc:
        raise InvalidInput(f"`{flag}`: cannot read {path} ({exc.strerror})") from None
    except json.JSONDecodeError as exc:
        raise InvalidInput(f"`{flag}`: {path} is not valid JSON (line {exc.lineno}: {exc.msg})") from None


def read_bytes(path: str, flag: str) -> bytes:
    """The bytes of the file ``path`` given to ``flag``."""
    try:
        return Path(path).read_bytes()
    except OSError as exc:
        raise InvalidInput(f"`{flag}`: cannot read {path} ({exc.strerror})") from None
