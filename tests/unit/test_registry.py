"""The model registry: names, immutable versions, the default alias, atomic registration."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from animeme.errors import InvalidInput, ModelNotFound
from model_store import registry as reg
from model_store.registry import ModelInUse, Registry


def fake_describe(path: Path) -> dict:
    return {"kind": "weights", "channels": ["a", "b"], "bytes": path.stat().st_size}


@pytest.fixture
def builtin(tmp_path: Path) -> Path:
    d = tmp_path / "builtin"
    d.mkdir()
    (d / "grid-s1.h5").write_bytes(b"builtin-grid")
    (d / "grid-s1-arkit.h5").write_bytes(b"builtin-arkit")
    return d


@pytest.fixture
def r(tmp_path: Path, builtin: Path) -> Registry:
    return Registry(tmp_path / "models", builtin, describe=fake_describe)


def src(tmp_path: Path, content: bytes) -> Path:
    p = tmp_path / f"src-{len(list(tmp_path.iterdir()))}.h5"
    p.write_bytes(content)
    return p


def test_default_is_builtin_grid_s1_arkit(r: Registry, builtin: Path) -> None:
    assert r.resolve("default") == builtin / "grid-s1-arkit.h5"
    assert r.get("grid-s1").version == "builtin"
    assert r.resolve("grid-s1-arkit@builtin") == builtin / "grid-s1-arkit.h5"


def test_register_versions_are_numbered_and_immutable(r: Registry, tmp_path: Path) -> None:
    v1 = r.register("spk", src(tmp_path, b"one"))
    v2 = r.register("spk", src(tmp_path, b"two"))
    assert (v1.version, v2.version) == ("v1", "v2")
    assert r.resolve("spk") == v2.path  # name alone: the newest version
    assert r.resolve("spk@1").read_bytes() == b"one"
    assert r.resolve("spk@v2").read_bytes() == b"two"
    meta = json.loads(v1.path.with_suffix(".json").read_text())
    assert meta["kind"] == "weights" and meta["version"] == "v1" and "created" in meta
    assert not [p for p in v1.path.parent.iterdir() if p.name.startswith(".tmp-")]
    # a version is never overwritten, even by a racing writer that picked the same number
    with pytest.raises(FileExistsError):
        os.link(src(tmp_path, b"evil"), v1.path)
    assert v1.path.read_bytes() == b"one"


def test_default_moves_only_when_asked_and_on_success(r: Registry, tmp_path: Path,
                                                     builtin: Path) -> None:
    r.register("spk", src(tmp_path, b"one"))
    assert r.default_ref() == "grid-s1-arkit@builtin"
    v2 = r.register("spk", src(tmp_path, b"two"), make_default=True)
    assert r.default_ref() == "spk@v2" and r.resolve("default") == v2.path
    with pytest.raises(FileNotFoundError):  # failed registration: alias untouched
        r.register("spk", tmp_path / "missing.h5", meta={}, make_default=True)
    assert r.default_ref() == "spk@v2"
    assert [v.version for v in r.versions("spk")] == ["v1", "v2"]


def test_unknown_refs_list_available(r: Registry, tmp_path: Path) -> None:
    r.register("spk", src(tmp_path, b"one"))
    for ref in ("nope", "spk@7", "spk@x", "grid-s1@3", str(tmp_path / "missing.h5")):
        with pytest.raises(ModelNotFound, match="available: default .*grid-s1@builtin.*spk@v1"):
            r.resolve(ref)


def test_path_reference(r: Registry, tmp_path: Path) -> None:
    p = src(tmp_path, b"file")
    assert r.resolve(str(p)) == p.resolve()


def test_delete(r: Registry, tmp_path: Path) -> None:
    r.register("spk", src(tmp_path, b"one"))
    r.register("spk", src(tmp_path, b"two"), make_default=True)
    with pytest.raises(ModelInUse, match="default"):
        r.delete("spk", "v2")
    with pytest.raises(ModelInUse, match="built in"):
        r.delete("grid-s1", "builtin")
    r.delete("spk", "1")
    assert [v.version for v in r.versions("spk")] == ["v2"]
    with pytest.raises(ModelNotFound):
        r.delete("spk", "v1")
    # numbering never reuses a deleted version's number past the newest one
    assert r.register("spk", src(tmp_path, b"three")).version == "v3"


def test_invalid_names(r: Registry, tmp_path: Path) -> None:
    for bad in ("default", "../x", "a/b", "", ".hidden", "x" * 65):
        with pytest.raises(InvalidInput, match="name"):
            r.register(bad, src(tmp_path, b"x"))


def test_listing_and_module_resolve(r: Registry, tmp_path: Path, monkeypatch) -> None:
    r.register("spk", src(tmp_path, b"one"))
    refs = [v.ref for v in r.list()]
    assert refs == ["grid-s1@builtin", "grid-s1-arkit@builtin", "spk@v1"]
    assert all(v.meta.get("kind") == "weights" for v in r.list())
    monkeypatch.setenv("ANIMEME_MODEL_DIR", str(r.root))
    assert reg.default_model_dir() == r.root
    assert reg.resolve_model("spk@1").read_bytes() == b"one"


def test_corrupt_file_is_listed_with_reason(tmp_path: Path, builtin: Path) -> None:
    def boom(path: Path) -> dict:
        raise ValueError("not an animeme model")

    r = Registry(tmp_path / "models", builtin, describe=boom)
    (v,) = [v for v in r.list() if v.name == "grid-s1"]
    assert "not an animeme model" in v.meta["error"]


def test_models_cli(tmp_path: Path, builtin: Path, monkeypatch, capsys) -> None:
    """`animeme models add/list/default/rm` on a real model file."""
    from animeme_cli.main import main
    from animeme.assemble import build_untuned
    from model_store.format import save_model
    from model_store.synthetic import synthetic_corpus
    from service.settings import get_settings

    model = save_model(build_untuned(synthetic_corpus(10, seed=1, kind="weights"), name="m"),
                       tmp_path / "m.h5")
    monkeypatch.setenv("ANIMEME_MODEL_DIR", str(tmp_path / "models"))
    monkeypatch.setenv("ANIMEME_BUILTIN_MODEL_DIR", str(builtin))
    get_settings.cache_clear()
    try:
        assert main(["models", "add", "spk", str(model), "--default"]) == 0
        assert main(["models", "add", "spk", str(model)]) == 0
        assert main(["models", "list"]) == 0
        out = capsys.readouterr().out
        assert "spk@v1\tweights\t8 channels" in out and "(default)" in out.split("spk@v1")[1].split("\n")[0]
        assert main(["models", "rm", "spk", "v1"]) == 2  # the default: refused
        assert "default" in capsys.readouterr().err
        assert main(["models", "default", "spk@2"]) == 0
        assert main(["models", "rm", "spk", "v1"]) == 0
        assert main(["models", "add", "bad", str(builtin / "grid-s1.h5")]) == 2  # not a model
    finally:
        get_settings.cache_clear()


def test_the_model_cache_is_bounded_and_drops_a_file_that_changed(tmp_path, builtin_dir):
    """At most max_models loaded, the least recently used dropped first; a rewritten file
    replaces its old entry (issue 26: the cache kept every version and rewrite forever)."""
    import shutil

    from model_store.cache import ModelCache

    paths = [tmp_path / f"m{i}.h5" for i in range(3)]
    for p in paths:
        shutil.copy(builtin_dir / "grid-s1.h5", p)
    cache = ModelCache(max_models=2)
    a = cache.get(paths[0])
    cache.get(paths[1])
    assert cache.get(paths[0]) is a           # a hit: m0 is now the most recent
    cache.get(paths[2])                       # m1, the least recent, goes
    assert len(cache) == 2 and (cache.hits, cache.misses) == (1, 3)
    assert cache.get(paths[0]) is a and cache.misses == 3
    cache.get(paths[1])
    assert cache.misses == 4 and len(cache) == 2
    st = paths[1].stat()
    os.utime(paths[1], ns=(st.st_atime_ns, st.st_mtime_ns + 10**9))   # rewritten
    cache.get(paths[1])
    assert cache.misses == 5 and len(cache) == 2
    assert sum(k[0] == str(paths[1]) for k in cache._models) == 1
