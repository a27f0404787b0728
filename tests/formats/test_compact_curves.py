"""The compact curves form (``frames="basis"``): a points model's frames as basis weights
plus the basis once, decoded by the user as ``x0 + weights @ B``."""

from __future__ import annotations

import json

import numpy as np
import pytest

from animeme.drive import drive
from animeme.errors import InvalidInput
from animeme.synthesis import synthesize
from animeme_formats import text_to_segments
from animeme_formats.outputs import check_frames, render

# the stated precision (docs/formats.md): the full form rounds to 5 decimals, and both are
# decoded from float32 (7 digits of ~100 mm coordinates)
TOL = 1e-4


def _synth(model, intensity=1.0):
    segs = text_to_segments("Don't be afraid of the dark", model, engine="cmudict").segments
    return drive(synthesize(model, segs, fps=30), intensity=intensity)


def _decode(doc: dict) -> np.ndarray:
    """What docs/formats.md tells a user to write."""
    b = doc["basis"]
    return np.asarray(b["x0"]) + np.asarray(b["weights"]) @ np.asarray(b["B"])


@pytest.mark.parametrize("intensity", [1.0, 1.6])
def test_basis_form_decodes_to_the_full_frames(points_model, intensity):
    syn = _synth(points_model, intensity)
    full = json.loads(render(syn, "syn-points", "curves")[0])
    compact = json.loads(render(syn, "syn-points", "curves", frames="basis")[0])
    assert "frames" not in compact and set(compact["basis"]) == {"x0", "B", "weights"}
    F = np.asarray(full["frames"])
    X = _decode(compact)
    assert X.shape == F.shape == (len(syn.times), len(points_model.channels))
    assert np.abs(X - F).max() <= TOL
    assert F.std(axis=0).max() > 0.1                 # the frames move: not a trivial match
    assert {k: v for k, v in compact.items() if k != "basis"} == \
        {k: v for k, v in full.items() if k != "frames"}


def test_basis_form_is_smaller(points_model):
    syn = _synth(points_model)
    n_full = len(render(syn, "syn-points", "curves")[0])
    n_basis = len(render(syn, "syn-points", "curves", frames="basis")[0])
    T, C, N = len(syn.times), len(points_model.channels), points_model.n_basis
    assert N * (T + C) < T * C and n_basis < n_full


def test_basis_form_needs_the_curves_of_a_points_model(points_model, weights_model):
    with pytest.raises(InvalidInput, match=r"`frames` 'basis' needs a points model.*allowed: full"):
        render(_synth(weights_model), "syn-arkit", "curves", frames="basis")
    with pytest.raises(InvalidInput, match=r"`frames` 'basis'.*`output` 'csv' allowed: full"):
        render(_synth(points_model), "syn-points", "csv", frames="basis")
    with pytest.raises(InvalidInput, match=r"`frames` must be one of full, basis; got 'f32'"):
        check_frames(points_model, "f32")

