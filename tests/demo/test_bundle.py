"""service/static/app.js is committed (the service needs no node): it must be the build of web/src."""

from __future__ import annotations

import json
import os
import shlex
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def test_committed_bundle_matches_a_fresh_build(tmp_path: Path) -> None:
    esbuild = ROOT / "node_modules" / ".bin" / "esbuild"
    if not esbuild.exists():
        if os.environ.get("CI"):
            pytest.fail("node_modules/.bin/esbuild is missing; scripts/bootstrap.sh runs npm ci")
        pytest.skip("node_modules/.bin/esbuild is missing (run npm ci)")
    script = json.loads((ROOT / "package.json").read_text())["scripts"]["build:web"]
    args = shlex.split(script)
    assert args[0] == "esbuild", script
    out = tmp_path / "app.js"
    args = [str(esbuild)] + [f"--outfile={out}" if a.startswith("--outfile=") else a
                             for a in args[1:]]
    subprocess.run(args, cwd=ROOT, check=True, capture_output=True, timeout=120)
    built = out.read_bytes()
    committed = (ROOT / "service" / "static" / "app.js").read_bytes()
    assert built == committed, "service/static/app.js is stale: run `npm run build:web` and commit it"
