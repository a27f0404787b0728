"""Fixtures: small models built from the virtual speaker, and the Khronos validator."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import pytest

from animeme.assemble import build_untuned
from model_store.synthetic import synthetic_corpus

ROOT = Path(__file__).resolve().parents[2]
VALIDATOR = ROOT / "node_modules" / "gltf-validator"
SCRIPT = Path(__file__).with_name("validate_gltf.mjs")


@pytest.fixture(scope="session")
def points_model():
    return build_untuned(synthetic_corpus(40, seed=1, kind="points"), name="syn-points")


@pytest.fixture(scope="session")
def weights_model():
    return build_untuned(synthetic_corpus(40, seed=1, kind="weights"), name="syn-arkit")


def validate_glbs(paths: list[Path]) -> list[dict]:
    """Run the Khronos glTF-Validator (npm gltf-validator) on GLB files; one report each."""
    if shutil.which("node") is None or not VALIDATOR.is_dir():
        pytest.fail("the Khronos validator is not installed: run `npm install` (scripts/bootstrap.sh)")
    out = subprocess.run(["node", str(SCRIPT), *map(str, paths)], cwd=ROOT, capture_output=True,
                         text=True, timeout=120, check=True)
    return json.loads(out.stdout)
