"""The house: the method imports no storage, web or queue code, and every import points down.

Floors, lowest first: ``animeme`` (the method) -> ``animeme_audio`` (audio decoding and
alignment, shared by the two above it) -> ``model_store`` (storage) and
``animeme_formats`` (user formats), side by side and independent -> ``worker`` (the queue)
-> ``service`` (HTTP) -> ``animeme_cli`` (the command line).
"""

from __future__ import annotations

import ast
import json
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
FLOOR = {"animeme": 1, "animeme_audio": 1.5, "model_store": 2, "animeme_formats": 2, "worker": 3,
         "service": 4, "animeme_cli": 5}
NOT_IN_CORE = ("h5py", "fastapi", "starlette", "pydantic", "pydantic_settings", "huey", "redis",
               "uvicorn", "prometheus_client", "orjson", "matplotlib", "pygltflib", "tqdm",
               "model_store", "animeme_formats", "worker", "service", "animeme_cli", "animeme_audio", "av",
               "pocketsphinx")


def test_every_core_module_imports_only_numpy_scipy_and_stdlib() -> None:
    """Import every module of ``animeme`` in a fresh interpreter, then read ``sys.modules``."""
    code = f"""
import importlib, json, pkgutil, sys
import numpy, scipy.linalg, scipy.optimize, scipy.special
base = {{m.split(".")[0] for m in sys.modules}}
import animeme
names = ["animeme"] + [m.name for m in pkgutil.walk_packages(animeme.__path__, "animeme.")]
for n in names:
    importlib.import_module(n)
top = sorted({{m.split(".")[0] for m in sys.modules}})
print(json.dumps({{"modules": names, "top": top, "added": sorted(set(top) - base),
                  "stdlib": sorted(sys.stdlib_module_names)}}))
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO,
                         check=True)
    got = json.loads(out.stdout)
    assert "animeme.synthesis" in got["modules"] and "animeme.build" in got["modules"]
    assert not [m for m in NOT_IN_CORE if m in got["top"]], got["top"]
    # beyond what numpy and scipy bring along, only the standard library
    foreign = [m for m in got["added"] if m not in got["stdlib"] and m != "animeme"]
    assert not foreign, foreign


def _imports(path: Path) -> list[tuple[int, str]]:
    tree = ast.parse(path.read_text(), filename=str(path))
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name.split(".")[0]) for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            out.append((node.lineno, node.module.split(".")[0]))
    return out


@pytest.mark.parametrize("package", sorted(FLOOR))
def test_imports_point_down(package: str) -> None:
    """No module imports a package on its own floor's other side or on a floor above it
    (lazy imports inside functions count too)."""
    wrong = []
    for path in sorted((REPO / package).rglob("*.py")):
        for line, top in _imports(path):
            if top in FLOOR and top != package and FLOOR[top] >= FLOOR[package]:
                wrong.append(f"{path.relative_to(REPO)}:{line} imports {top}")
    assert not wrong, wrong


def test_no_import_cycle_between_modules() -> None:
    """The module graph of the project (every ``import``/``from`` of a project module, lazy
    ones too) has no cycle."""
    graph: dict[str, set[str]] = {}
    names = {}
    for package in FLOOR:
        for path in (REPO / package).rglob("*.py"):
            rel = path.relative_to(REPO).with_suffix("")
            mod = ".".join(rel.parts[:-1] if rel.name == "__init__" else rel.parts)
            names[mod] = path
    for mod, path in names.items():
        tree = ast.parse(path.read_text())
        deps = set()
        for node in ast.walk(tree):
            targets = []
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                # ``from pkg import mod`` depends on the module, ``from mod import name`` on mod
                subs = [f"{node.module}.{a.name}" for a in node.names]
                targets = [t for t in subs if t in names] or [node.module]
            deps |= {t for t in targets if t in names and t != mod}
        graph[mod] = deps
    state: dict[str, int] = {}

    def visit(m: str, stack: list[str]) -> None:
        state[m] = 1
        for d in sorted(graph[m]):
            if state.get(d) == 1:
                raise AssertionError("import cycle: " + " -> ".join(stack[stack.index(d):] + [d]))
            if d not in state:
                visit(d, stack + [d])
        state[m] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m, [m])


LINE_LIMIT = 400
# Generated or vendored files the limit does not apply to (the demo's bundle is built by esbuild
# from web/src).
GENERATED = {"service/static/app.js"}


def _source_files() -> list[str]:
    out = subprocess.run(["git", "ls-files", "*.py", "*.js", "*.mjs", "*.sh"], capture_output=True,
                         text=True, cwd=REPO, check=True).stdout.split()
    return [f for f in out if f not in GENERATED and "node_modules/" not in f and (REPO / f).is_file()]


def test_no_source_module_is_over_the_line_limit() -> None:
    """Files split along their seams (issue 21): no tracked source file, tests and benchmarks
    included, holds more than ``LINE_LIMIT`` lines."""
    files = _source_files()
    assert "animeme/synthesis.py" in files and "tests/unit/test_layout.py" in files
    long = {f: n for f in files if (n := len((REPO / f).read_text(errors="replace").splitlines())) > LINE_LIMIT}
    assert not long, f"over {LINE_LIMIT} lines (split them along their seams): {long}"
