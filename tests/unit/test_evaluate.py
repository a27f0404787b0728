"""Evaluation figures on known cases, and the held-out rule."""

import numpy as np
import pytest

from animeme.errors import InvalidInput
from model_store.corpus import Corpus, Utterance
from animeme.evaluate import evaluate_model, utterance_figures


def test_figures_on_known_displacements(synthetic_model):
    m = synthetic_model
    neutral = m.neutral
    T = 10
    truth = np.tile(neutral, (T, 1))
    truth[:, 1] += 3.0                                   # point 0 moves 3 mm in y
    u = Utterance("x", 50.0, truth, [("SIL", 0, 0.2)])
    f, _ = utterance_figures(m, u, truth.copy(), dict(m.meta))
    assert f["gamma"] == 0 and f["disp_error"] == 0 and f["lve_mm"] == 0
    f, _ = utterance_figures(m, u, np.tile(neutral, (T, 1)), dict(m.meta))
    assert f["disp_error"] == pytest.approx(100.0)
    assert f["lve_mm"] == pytest.approx(3.0)             # point 0 is a lip point
    assert f["lip_disp_error"] == pytest.approx(100.0)


def test_closure_counts_only_captured_closures(synthetic_model):
    m = synthetic_model
    i, j = m.meta["closure_pair"]
    X = np.tile(m.neutral, (20, 1))
    X[:, 3 * j + 1] = X[:, 3 * i + 1]                    # lips together throughout
    u = Utterance("x", 50.0, X, [("SIL", 0, .1), ("B", .1, .2), ("M", .2, .3), ("SIL", .3, .4)])
    open_ = X.copy()
    open_[:, 3 * j + 1] -= 5
    _, c = utterance_figures(m, u, open_, dict(m.meta))
    assert c == [False, False]
    _, c = utterance_figures(m, u, X, dict(m.meta))
    assert c == [True, True]


def test_refuses_training_utterances(synthetic_model, synthetic_train):
    with pytest.raises(InvalidInput, match="used to build model"):
        evaluate_model(synthetic_model, synthetic_train.subset(synthetic_train.ids[:3]))
    r = evaluate_model(synthetic_model, synthetic_train.subset(synthetic_train.ids[:3]),
                       methods=["cstv"], allow_train=True)
    assert r["n_utterances"] == 3


def test_refuses_other_kind(synthetic_model):
    c = Corpus("weights", ["jawOpen"], [Utterance("w", 50.0, np.zeros((5, 1)), [("SIL", 0, .1)])])
    with pytest.raises(InvalidInput, match="same kind"):
        evaluate_model(synthetic_model, c)


def test_heldout_report_ordering(synthetic_tuned_model, synthetic_test):
    r = evaluate_model(synthetic_tuned_model, synthetic_test)
    f = r["methods"]
    for k in ("gamma", "disp_error", "lip_disp_error", "lve_mm"):
        assert f["cstv"][k] < f["citv"][k] < f["flat"][k], k
        assert f["cstv"][k] < f["dominance"][k], k
    assert r["references"]["basis"]["disp_error"] < f["cstv"]["disp_error"]
    assert r["references"]["neutral"]["disp_error"] == pytest.approx(100.0)
    assert f["cstv"]["rmse"] is None
