"""Docker does not run here: keep Dockerfile and docker-compose.yml honest by reading them."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def test_dockerfile_copies_what_exists_and_runs_the_cli() -> None:
    text = (REPO / "Dockerfile").read_text()
    for src in re.findall(r"^COPY (\S+) ", text, flags=re.M):
        assert (REPO / src).exists(), f"Dockerfile copies {src}, which is not in the repo"
    assert 'CMD ["animeme", "serve", "--host", "0.0.0.0", "--port", "8000"]' in text
    include = re.search(r"^include = \[(.*)\]", (REPO / "pyproject.toml").read_text(), re.M)
    for package in re.findall(r'"(\w+)\*"', include.group(1)):   # every installed package
        assert f"COPY {package} ./{package}" in text, f"Dockerfile does not copy {package}"
    assert "OPENBLAS_NUM_THREADS=1" in text


def test_compose_has_redis_api_two_workers_and_a_shared_model_volume() -> None:
    yaml = pytest.importorskip("yaml")
    doc = yaml.safe_load((REPO / "docker-compose.yml").read_text())
    svc = doc["services"]
    assert set(svc) == {"redis", "api", "worker"}
    assert svc["worker"]["deploy"]["replicas"] == 2
    assert svc["worker"]["command"][:2] == ["animeme", "worker"]
    assert svc["api"]["command"][:2] == ["animeme", "serve"]
    for name in ("api", "worker"):
        env = svc[name]["environment"]
        assert env["ANIMEME_REDIS_URL"].startswith("redis://redis:")
        assert "models:/data" in svc[name]["volumes"]
        assert env["ANIMEME_MODEL_DIR"].startswith("/data")
    assert "ANIMEME_API_KEYS" in svc["api"]["environment"]  # 0.0.0.0 needs keys
    assert "models" in doc["volumes"]
