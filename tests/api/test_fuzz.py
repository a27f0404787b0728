"""Property-based fuzzing of every route from our own OpenAPI document (schemathesis):
whatever a client sends, the service never answers 5xx."""

from __future__ import annotations

import atexit
import shutil
import tempfile
from pathlib import Path

import pytest

schemathesis = pytest.importorskip("schemathesis")
from hypothesis import HealthCheck, settings  # noqa: E402

from service.app import create_app  # noqa: E402
from service.settings import Settings  # noqa: E402


def _app():
    from animeme.assemble import build_untuned
    from model_store.format import save_model
    from model_store.synthetic import synthetic_corpus

    root = Path(tempfile.mkdtemp(prefix="animeme-fuzz-"))
    atexit.register(shutil.rmtree, root, True)
    builtin = root / "builtin"
    builtin.mkdir()
    save_model(build_untuned(synthetic_corpus(20, seed=3), name="grid-s1"), builtin / "grid-s1.h5")
    save_model(build_untuned(synthetic_corpus(20, seed=4, kind="weights"), name="grid-s1-arkit"),
               builtin / "grid-s1-arkit.h5")                 # the default
    return create_app(Settings(data_dir=root / "var", builtin_model_dir=builtin,
                               allowed_hosts=["testserver", "localhost"]))


schema = schemathesis.openapi.from_asgi("/openapi.json", _app())


@schema.parametrize()
@settings(max_examples=40, deadline=None, suppress_health_check=list(HealthCheck))
def test_no_server_errors(case) -> None:
    r = case.call()
    assert r.status_code < 500, (case.method, case.path, r.status_code, r.text[:500])
