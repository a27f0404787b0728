"""One build: a corpus uploaded through the API and the same corpus given to ``animeme
build`` make the same model (every tuned parameter, every table), on both queue backends."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from fastapi.testclient import TestClient

from animeme_cli.main import main
from model_store.format import load_model
from model_store.registry import Registry
from service.app import create_app
from tests.api.conftest import make_settings, tar_gz, wait_job
from tests.e2e.conftest import REDIS_URL


def _upload_and_build(settings, corpus_dir: Path):
    with TestClient(create_app(settings, inprocess_workers=1)) as c:
        r = c.post("/v1/models", data={"name": "spk"},
                   files={"file": ("c.tgz", tar_gz(corpus_dir), "application/gzip")})
        assert r.status_code == 202, r.text
        done = wait_job(c, r.json()["id"])
        assert done["status"] == "succeeded", done
    return load_model(Registry(settings.models_path, settings.builtin_model_dir).get("spk").path)


def _same_model(api, cli) -> None:
    assert api.params == cli.params          # lambda per method, floor, lead, every tuned value
    assert api.meta["tuning"]["chosen"] == cli.meta["tuning"]["chosen"]
    assert api.train_ids == cli.train_ids
    np.testing.assert_array_equal(api.B, cli.B)
    for name, inv in cli.inventories.items():
        got = api.inventories[name]
        for level in ("triphone", "biphone", "phone"):
            assert getattr(got, level).keys == getattr(inv, level).keys
            np.testing.assert_array_equal(getattr(got, level).coef, getattr(inv, level).coef)


@pytest.fixture(scope="module")
def cli_model(corpus_dir, tmp_path_factory):
    out = tmp_path_factory.mktemp("cli") / "spk.h5"
    assert main(["build", str(corpus_dir), "-o", str(out), "--name", "spk"]) == 0
    model = load_model(out)
    assert model.meta["tuning"].get("search"), "the CLI build tuned nothing"
    return model


def test_api_upload_on_sqlite_builds_what_the_cli_builds(tmp_path, builtin_dir, corpus_dir,
                                                        cli_model) -> None:
    api = _upload_and_build(make_settings(tmp_path, builtin_dir), corpus_dir)
    _same_model(api, cli_model)
    assert api.params != type(api.params)()     # tuned: not the defaults


def test_api_upload_on_redis_builds_what_the_cli_builds(tmp_path, builtin_dir, corpus_dir,
                                                       cli_model, redis_db) -> None:
    settings = make_settings(tmp_path, builtin_dir, redis_url=REDIS_URL)
    _same_model(_upload_and_build(settings, corpus_dir), cli_model)
