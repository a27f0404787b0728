"""Cold start of ``animeme synthesize``: Python start, imports and model load, per checkout.

    python bench/cold_start.py [--repeat 9] [--model default] CHECKOUT [CHECKOUT ...]

Each CHECKOUT (a folder holding the project, e.g. this one and an exported older commit) is
run with this interpreter, the checkout first on ``sys.path``, in alternating rounds (so a
loaded machine slows every checkout alike). Per checkout, the minimum and median over the
rounds of, each in a fresh process:

- ``python``: ``python -c pass`` (the interpreter's own start, wall);
- ``imports``: in one process, the modules ``animeme synthesize --phonemes`` imports (the CLI,
  its parser and what the command imports while it runs), wall and CPU measured in the child;
- ``load``: then the model load (``Registry().load(model)``), in the same child;
- ``command``: the whole ``animeme synthesize --phonemes P.json -o out.json`` (wall and
  CPU seconds of the child).

Figures in milliseconds. On a shared machine the CPU figures are the steadier ones.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

PHONEMES = {"phonemes": [{"phoneme": p, "start": s, "end": e} for p, s, e in (
    ("SIL", 0.0, 0.1), ("B", 0.1, 0.18), ("AA1", 0.18, 0.4), ("M", 0.4, 0.48), ("SIL", 0.48, 0.7))]}

# What the synthesize command imports, whatever the checkout's module layout.
PROBE = """
import json, sys, time
t0, c0 = time.perf_counter(), time.process_time()
import animeme_cli.main
from animeme_cli.main import build_parser
build_parser()
import animeme.synthesis, animeme.drive, animeme.segments, animeme_formats.outputs
import model_store.registry, model_store.format
t1, c1 = time.perf_counter(), time.process_time()
from model_store.registry import Registry
Registry().load(sys.argv[1], allow_paths=True)
t2, c2 = time.perf_counter(), time.process_time()
print(json.dumps({"imports_wall": 1e3 * (t1 - t0), "imports_cpu": 1e3 * (c1 - c0),
                  "load_wall": 1e3 * (t2 - t1), "load_cpu": 1e3 * (c2 - c1)}))
"""


def _child(cmd: list[str], cwd: Path) -> tuple[float, float, str]:
    """(wall ms, CPU ms, stdout) of one child process."""
    env = dict(os.environ, PYTHONPATH=str(cwd), OPENBLAS_NUM_THREADS="1")
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    out = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, check=True)
    wall = 1e3 * (time.perf_counter() - t0)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = 1e3 * ((after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime))
    return wall, cpu, out.stdout


def one_round(checkout: Path, model: str, phonemes: Path, out: Path) -> dict[str, float]:
    """Every figure of one checkout, once."""
    py = sys.executable
    row: dict[str, float] = {}
    row["python"] = _child([py, "-c", "pass"], checkout)[0]
    _, _, text = _child([py, "-c", PROBE, model], checkout)
    row |= json.loads(text)
    wall, cpu, _ = _child([py, "-m", "animeme_cli.main", "synthesize", "--model", model,
                           "--phonemes", str(phonemes), "-o", str(out)], checkout)
    row["command_wall"], row["command_cpu"] = wall, cpu
    return row


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("checkouts", nargs="+", type=Path)
    p.add_argument("--repeat", type=int, default=9)
    p.add_argument("--model", default="default")
    args = p.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        phonemes = Path(tmp) / "P.json"
        phonemes.write_text(json.dumps(PHONEMES))
        rows: dict[Path, list[dict[str, float]]] = {c: [] for c in args.checkouts}
        for _ in range(args.repeat):
            for c in args.checkouts:
                rows[c].append(one_round(c.resolve(), args.model, phonemes, Path(tmp) / "out.json"))
    keys = ("python", "imports_wall", "imports_cpu", "load_wall", "load_cpu", "command_wall",
            "command_cpu")
    print("min / median ms over the rounds")
    print(f"{'checkout':<24}" + "".join(f"{k:>16}" for k in keys))
    for c, rs in rows.items():
        cells = [f"{min(r[k] for r in rs):.0f} / {statistics.median(r[k] for r in rs):.0f}"
                 for k in keys]
        print(f"{str(c)[-24:]:<24}" + "".join(f"{x:>16}" for x in cells))


if __name__ == "__main__":
    main()
