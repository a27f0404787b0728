"""The model cache (``model_store.snapshot``): a model file read once loads again from the
cache without HDF5, the same model; a changed file or a broken entry is read afresh."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

from model_store import snapshot
from model_store.format import load_model, save_model

REPO = Path(__file__).resolve().parents[2]


def _same(a, b) -> None:
    assert a.params == b.params and a.channels == b.channels and a.train_ids == b.train_ids
    assert dict(a.meta) == dict(b.meta) and a.name == b.name and a.kind == b.kind
    for f in ("x0", "B", "neutral", "weight_var", "lower", "upper", "explained"):
        np.testing.assert_array_equal(getattr(a, f), getattr(b, f))
    for n, inv in a.inventories.items():
        other = b.inventories[n]
        for lv, t in inv.levels.items():
            assert t.keys == other.levels[lv].keys
            np.testing.assert_array_equal(t.coef, other.levels[lv].coef)
            np.testing.assert_array_equal(t.var, other.levels[lv].var)
        np.testing.assert_array_equal(inv.flat.mean, other.flat.mean)
        assert (inv.keyposes or {}).keys() == (other.keyposes or {}).keys()


def test_a_cached_load_is_the_same_model(synthetic_model, tmp_path, monkeypatch) -> None:
    monkeypatch.setenv(snapshot.CACHE_ENV, str(tmp_path / "cache"))
    path = save_model(synthetic_model, tmp_path / "m.h5")
    first = load_model(path)
    entry = snapshot.cache_path(path)
    assert entry.is_file()
    _same(first, load_model(path))


def test_a_changed_file_or_a_broken_entry_is_read_afresh(synthetic_model, tmp_path, monkeypatch) -> None:
    monkeypatch.setenv(snapshot.CACHE_ENV, str(tmp_path / "cache"))
    path = save_model(synthetic_model, tmp_path / "m.h5")
    load_model(path)
    import dataclasses

    save_model(dataclasses.replace(synthetic_model, name="other"), path)      # replaced in place
    os.utime(path, ns=(os.stat(path).st_atime_ns, os.stat(path).st_mtime_ns + 10**9))
    assert load_model(path).name == "other"
    entry = snapshot.cache_path(path)
    entry.write_bytes(b"\x10\x00\x00\x00\x00\x00\x00\x00{not json")          # a broken entry
    assert load_model(path).name == "other" and json.loads(entry.read_bytes()[8:8 + int.from_bytes(entry.read_bytes()[:8], "little")])


def test_a_cached_load_needs_no_hdf5(synthetic_model, tmp_path) -> None:
    path = save_model(synthetic_model, tmp_path / "m.h5")
    env = {**os.environ, snapshot.CACHE_ENV: str(tmp_path / "cache")}
    code = f"import sys; from model_store.format import load_model; load_model({str(path)!r}); print('h5py' in sys.modules)"
    runs = [subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO, env=env,
                           check=True).stdout.strip() for _ in range(2)]
    assert runs == ["True", "False"]                # the first reads the file, the second the cache


def test_the_cache_keeps_a_bounded_number_of_entries(synthetic_model, tmp_path, monkeypatch) -> None:
    monkeypatch.setenv(snapshot.CACHE_ENV, str(tmp_path / "cache"))
    monkeypatch.setattr(snapshot, "KEEP", 2)
    for i in range(4):
        load_model(save_model(synthetic_model, tmp_path / f"m{i}.h5"))
    assert len(list((tmp_path / "cache").glob("*.bin"))) == 2
