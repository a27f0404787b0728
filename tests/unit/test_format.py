"""The HDF5 model: round trip, immutability, and clear errors for foreign or broken files."""

import h5py
import numpy as np
import pytest

from animeme.errors import ModelFormatError
from model_store.format import load_model, save_model


def test_round_trip(synthetic_model, synthetic_model_path):
    m = load_model(synthetic_model_path)
    assert m.name == "synthetic" and m.kind == "points"
    assert m.channels == synthetic_model.channels
    np.testing.assert_allclose(m.B, synthetic_model.B)
    np.testing.assert_allclose(m.neutral, synthetic_model.neutral)
    assert dict(m.lam) == dict(synthetic_model.lam)
    for name, inv in synthetic_model.inventories.items():
        got = m.inventories[name]
        assert got.triphone.keys == inv.triphone.keys
        np.testing.assert_allclose(got.triphone.coef, inv.triphone.coef, rtol=1e-5, atol=1e-6)   # float32
        np.testing.assert_array_equal(got.biphone.count, inv.biphone.count)
    assert m.train_ids == synthetic_model.train_ids
    assert any(k.count("-") == 1 and "+" in k for k in m.inventories["phones"].triphone.keys)   # AH-B+IY


def test_loaded_model_is_immutable(synthetic_model_path):
    m = load_model(synthetic_model_path)
    with pytest.raises(ValueError):
        m.B[0, 0] = 1.0
    with pytest.raises(ValueError):
        m.inventories["phones"].triphone.coef[0, 0, 0] = 1.0
    with pytest.raises(TypeError):
        m.inventories["x"] = None
    with pytest.raises(AttributeError):
        m.name = "other"


def test_not_hdf5(tmp_path):
    p = tmp_path / "x.h5"
    p.write_bytes(b"this is not a model")
    with pytest.raises(ModelFormatError, match="not an HDF5 file"):
        load_model(p)


def test_foreign_hdf5(tmp_path):
    p = tmp_path / "x.h5"
    with h5py.File(p, "w") as f:
        f["data"] = np.zeros(3)
    with pytest.raises(ModelFormatError, match="not an animeme model"):
        load_model(p)


def test_truncated_file(synthetic_model_path, tmp_path):
    data = synthetic_model_path.read_bytes()
    p = tmp_path / "t.h5"
    p.write_bytes(data[: len(data) // 2])
    with pytest.raises(ModelFormatError):
        load_model(p)


def test_missing_dataset_and_wrong_version(synthetic_model, tmp_path):
    p = save_model(synthetic_model, tmp_path / "m.h5")
    with h5py.File(p, "a") as f:
        del f["inventories/phones/tri/coef"]
    with pytest.raises(ModelFormatError, match="corrupt or incomplete"):
        load_model(p)
    q = save_model(synthetic_model, tmp_path / "n.h5")
    with h5py.File(q, "a") as f:
        f.attrs["format_version"] = 7
    with pytest.raises(ModelFormatError, match="unsupported model format_version 7"):
        load_model(q)


def test_save_is_atomic_and_leaves_no_temp(synthetic_model, tmp_path):
    save_model(synthetic_model, tmp_path / "m.h5")
    assert [p.name for p in tmp_path.iterdir()] == ["m.h5"]


def test_avatar_layer_round_trips_and_is_optional(synthetic_face_model, tmp_path):
    path = save_model(synthetic_face_model, tmp_path / "face.h5")
    m = load_model(path)
    a, b = synthetic_face_model.avatar, m.avatar
    assert np.array_equal(a.speech, b.speech) and a.speech.dtype == b.speech.dtype == bool
    np.testing.assert_array_equal(a.explained, b.explained)      # NaN where constant
    assert b.blinks == a.blinks and b.threshold == a.threshold
    assert not b.speech.flags.writeable
    with h5py.File(path, "a") as f:                           # a file from before the layer
        del f["avatar"]
    assert load_model(path).avatar is None
    path = save_model(synthetic_face_model, tmp_path / "bad.h5")
    with h5py.File(path, "a") as f:
        del f["avatar/speech"]
        f["avatar/speech"] = np.ones(3, dtype=np.int8)
    with pytest.raises(ModelFormatError, match="avatar shapes"):
        load_model(path)
