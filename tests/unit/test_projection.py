"""The basis projection test's figures and verdict (animeme.projection) on planted arrays."""

from __future__ import annotations

import numpy as np
import pytest

from animeme.errors import OtherFace
from animeme.projection import Projection, lip_residual, model_floor


def test_lip_residual_is_the_mean_of_the_largest_lip_error_per_frame():
    X = np.zeros((2, 9))                      # 2 frames, 3 points
    Y = X.copy()
    Y[0, 0:3] = [3.0, 4.0, 0.0]               # point 0 off by 5 mm in frame 0
    Y[1, 3:6] = [0.0, 0.0, 2.0]               # point 1 off by 2 mm in frame 1
    Y[1, 6:9] = [0.0, 9.0, 0.0]               # point 2 (not a lip point) off by 9 mm
    assert lip_residual(X, Y, [0, 1]) == pytest.approx((5.0 + 2.0) / 2)


def test_floor_read_from_the_models_held_out_figures():
    assert model_floor({"evaluation": {"basis": {"lve_mm": 0.33}}}) == 0.33
    assert model_floor({"evaluation": {"projection_floor_mm": 0.4, "basis": {"lve_mm": 0.33}}}) == 0.4
    assert model_floor({"evaluation": {"cstv": {"lve_mm": 2.0}}}) is None
    assert model_floor({}) is None


def test_verdict_is_the_error_against_factor_times_the_floor():
    same = Projection(0.9, (0.8, 1.0), floor_mm=0.33)
    other = Projection(1.1, (1.1,), floor_mm=0.33)
    assert same.limit_mm == pytest.approx(0.99) and not same.other_face
    assert other.other_face and "another face" in other.message() and "0.33 mm" in other.message()
    unjudged = Projection(5.0, (5.0,), floor_mm=None)
    assert not unjudged.other_face and "stores no held-out floor" in unjudged.message()
    assert other.summary()["worst_utterance_mm"] == 1.1


def test_other_face_is_a_422_naming_its_figures():
    e = OtherFace("x", 1.7, 0.33, 0.99)
    assert e.status_code == 422 and e.details() == {"projection_error_mm": 1.7, "floor_mm": 0.33,
                                                     "limit_mm": 0.99}


def test_build_stores_the_floor_and_evaluate_refuses_another_face(tmp_path, capsys):
    """``build --heldout`` keeps the basis floor; ``evaluate`` accepts the speaker's held-out
    takes and refuses the same takes on a face of other proportions (a fixed shape change
    that the basis does not span), unless ``--allow-other-face``."""
    import json
    from dataclasses import replace

    from animeme_cli.main import main
    from model_store.corpus import load_corpus, write_corpus
    from model_store.format import load_model

    train, held, other = tmp_path / "train", tmp_path / "held", tmp_path / "other"
    assert main(["synthetic-corpus", "-o", str(train), "--utterances", "40", "--seed", "1"]) == 0
    assert main(["synthetic-corpus", "-o", str(held), "--utterances", "6", "--seed", "2"]) == 0
    model = tmp_path / "m.h5"
    assert main(["build", str(train), "-o", str(model), "--heldout", str(held)]) == 0
    floor = load_model(model).meta["evaluation"]["basis"]["lve_mm"]
    assert 0 < floor < 1.0
    c = load_corpus(held)
    shape = np.random.default_rng(0).normal(scale=2.0, size=c.utterances[0].X.shape[1])
    write_corpus(other, replace(c, utterances=[replace(u, X=u.X + shape) for u in c.utterances]))
    capsys.readouterr()
    assert main(["evaluate", "--model", str(model), "--corpus", str(held), "--json"]) == 0
    p = json.loads(capsys.readouterr().out)["projection"]
    assert p["floor_mm"] == pytest.approx(floor, abs=1e-4) and not p["other_face"]
    assert main(["evaluate", "--model", str(model), "--corpus", str(other)]) == 2
    err = capsys.readouterr().err
    assert "corpus refused: basis projection error" in err and f"floor {floor:.2f} mm" in err
    assert main(["evaluate", "--model", str(model), "--corpus", str(other), "--allow-other-face", "--json"]) == 0
    out = capsys.readouterr()
    assert json.loads(out.out)["projection"]["other_face"] and "warning: basis projection error" in out.err
