"""Shared fixtures: the repo, ../shared, and SYNTHETIC virtual-speaker models built once."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
# the model cache (model_store.snapshot) of this test session: not the user's, removed at exit
if "ANIMEME_MODEL_CACHE_DIR" not in os.environ:
    import atexit
    import shutil
    import tempfile

    os.environ["ANIMEME_MODEL_CACHE_DIR"] = _cache = tempfile.mkdtemp(prefix="animeme-model-cache-")
    atexit.register(shutil.rmtree, _cache, True)

REPO = Path(__file__).resolve().parents[1]
SHARED = REPO.parent / "shared"


@pytest.fixture(scope="session")
def repo() -> Path:
    return REPO


@pytest.fixture(scope="session")
def shared() -> Path:
    if not (SHARED / "corpora").is_dir():
        pytest.skip(f"../shared is not beside the checkout ({SHARED})")
    return SHARED


@pytest.fixture(scope="session")
def corpus_dir(tmp_path_factory) -> Path:
    """A SYNTHETIC 30-utterance point corpus on disk (what an operator uploads)."""
    from model_store.corpus import write_corpus
    from model_store.synthetic import synthetic_corpus

    d = tmp_path_factory.mktemp("corpus") / "speaker"
    write_corpus(d, synthetic_corpus(30, seed=5))
    return d


@pytest.fixture(scope="session")
def synthetic_train():
    from model_store.synthetic import synthetic_corpus
    return synthetic_corpus(300, seed=1)


@pytest.fixture(scope="session")
def synthetic_test():
    from model_store.synthetic import synthetic_corpus
    return synthetic_corpus(40, seed=2)


@pytest.fixture(scope="session")
def synthetic_model(synthetic_train):
    """A point model of the SYNTHETIC virtual speaker (300 utterances), untuned (default
    ``Params``): what tests of the mechanics need, fast."""
    from animeme.assemble import build_untuned
    return build_untuned(synthetic_train, name="synthetic")


@pytest.fixture(scope="session")
def classes_model(synthetic_train):
    """The same untuned model with the class levels of issue 11 fitted too (a build fits them
    only for a ``Params.contexts`` that names them: validation never chose them)."""
    from animeme.assemble import build_untuned
    from animeme.params import Params
    return build_untuned(synthetic_train, name="synthetic", params=Params(contexts="classes+right"))


@pytest.fixture(scope="session")
def synthetic_tuned_model(synthetic_train):
    """Its first 150 utterances through the one (tuned) build: for the tests that assert how
    the methods order on held-out data (150 order them as 300 do, in half the build time)."""
    from animeme.build import build
    return build(synthetic_train.subset(synthetic_train.ids[:150]), name="synthetic")


@pytest.fixture(scope="session")
def synthetic_model_path(synthetic_model, tmp_path_factory) -> Path:
    from model_store.format import save_model
    return save_model(synthetic_model, tmp_path_factory.mktemp("models") / "synthetic.h5")


@pytest.fixture(scope="session")
def synthetic_weights_model():
    """A tuned weight (ARKit-named) model of the SYNTHETIC virtual speaker (ordering tests)."""
    from model_store.synthetic import synthetic_corpus
    from animeme.build import build
    return build(synthetic_corpus(120, seed=11, kind="weights"), name="synthetic-arkit")


@pytest.fixture(scope="session")
def builtin_dir(tmp_path_factory) -> Path:
    """Built-in model files named like the shipped ones, from the SYNTHETIC virtual speaker
    (small and fast: the API and e2e tests check the service, not the shipped models)."""
    from animeme.assemble import build_untuned
    from model_store.format import save_model
    from model_store.synthetic import synthetic_corpus

    d = tmp_path_factory.mktemp("builtin")
    save_model(build_untuned(synthetic_corpus(60, seed=3), name="grid-s1"), d / "grid-s1.h5")
    save_model(build_untuned(synthetic_corpus(60, seed=4, kind="weights"), name="grid-s1-arkit"),
               d / "grid-s1-arkit.h5")
    return d


@pytest.fixture(scope="session")
def synthetic_face_model():
    """An untuned weights model of the SYNTHETIC virtual speaker with an upper face
    (``synthetic_corpus(face=True)``) and its avatar layer learned as ``build`` learns it."""
    from animeme.assemble import assemble, prepare
    from animeme.build import learn_avatar
    from model_store.synthetic import synthetic_corpus

    prep = prepare(synthetic_corpus(80, seed=21, kind="weights", face=True))
    prep.avatar = learn_avatar(prep)
    return assemble(prep, name="syn-face")
