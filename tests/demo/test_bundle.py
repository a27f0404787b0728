"""service/static/app.js and service/static/decoders/ are committed (the service needs no node):
they must be the build of web/src and the decoders three.js ships (web/copy-decoders.mjs)."""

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
    script = json.loads((ROOT / "package.json").read_text())["scripts"]["bundle:web"]
    args = shlex.split(script)
    assert args[0] == "esbuild", script
    out = tmp_path / "app.js"
    args = [str(esbuild)] + [f"--outfile={out}" if a.startswith("--outfile=") else a
                             for a in args[1:]]
    subprocess.run(args, cwd=ROOT, check=True, capture_output=True, timeout=120)
    built = out.read_bytes()
    committed = (ROOT / "service" / "static" / "app.js").read_bytes()
    assert built == committed, "service/static/app.js is stale: run `npm run build:web` and commit it"


# service/static/decoders/ <- node_modules/three/examples/jsm/libs/ (web/copy-decoders.mjs)
DECODERS = {
    "draco/draco_wasm_wrapper.js": "draco/gltf/draco_wasm_wrapper.js",
    "draco/draco_decoder.wasm": "draco/gltf/draco_decoder.wasm",
    "basis/basis_transcoder.js": "basis/basis_transcoder.js",
    "basis/basis_transcoder.wasm": "basis/basis_transcoder.wasm",
}


def test_committed_decoders_are_three_s_own() -> None:
    libs = ROOT / "node_modules" / "three" / "examples" / "jsm" / "libs"
    if not libs.is_dir():
        if os.environ.get("CI"):
            pytest.fail("node_modules/three is missing; scripts/bootstrap.sh runs npm ci")
        pytest.skip("node_modules/three is missing (run npm ci)")
    served = ROOT / "service" / "static" / "decoders"
    shipped = {p.relative_to(served).as_posix() for p in served.rglob("*")
               if p.is_file() and p.suffix in (".js", ".wasm")}
    assert shipped == set(DECODERS), "web/copy-decoders.mjs and this test disagree on the files"
    for dst, src in DECODERS.items():
        assert (served / dst).read_bytes() == (libs / src).read_bytes(), \
            f"service/static/decoders/{dst} is stale: run `npm run build:web` and commit it"
    version = json.loads((ROOT / "node_modules" / "three" / "package.json").read_text())["version"]
    assert (served / "VERSION").read_text().strip() == f"three {version}"
