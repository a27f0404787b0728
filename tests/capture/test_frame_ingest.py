"""Two ingests of GRID s1, one face frame: clips ingested by themselves (their own GPA frame)
score against the committed ``grid-s1`` model (built from the first ingest, 800 clips) as the
same clips ingested in the model's frame do; ``--frame`` writes them in that frame."""

from __future__ import annotations

import json

import numpy as np
import pytest

from animeme.evaluate import evaluate_model
from animeme_cli.main import main
from model_store.corpus import load_corpus
from model_store.format import load_model
from model_store.registry import BUILTIN_DIR

pytestmark = pytest.mark.capture
MODEL = BUILTIN_DIR / "grid-s1.h5"
METHODS = ["cstv", "flat"]


@pytest.fixture(scope="module")
def model():
    m = load_model(MODEL)
    assert m.frame is not None, "the committed grid-s1 model must carry its face frame"
    return m


@pytest.fixture(scope="module")
def heldout_grid(grid_subset, tmp_path_factory, model):
    """A GRID-layout folder of symlinks to 4 held-out clips (none trained the model)."""
    split = json.loads((BUILTIN_DIR / "grid-s1-split.json").read_text())
    ids = sorted(split["heldout"])[:4]
    assert not set(ids) & set(model.train_ids)
    return grid_subset(tmp_path_factory.mktemp("heldout-grid"), ids, ("transcript", "sha256"))


@pytest.fixture(scope="module")
def ingests(heldout_grid, capture_cache, tmp_path_factory):
    """The clips ingested by themselves, and again with ``--frame`` the committed model."""
    mp = pytest.MonkeyPatch()
    mp.setenv("ANIMEME_CACHE_DIR", str(capture_cache))
    out = tmp_path_factory.mktemp("frame-corpora")
    try:
        assert main(["ingest-video", str(heldout_grid), "-o", str(out / "alone"), "--jobs", "2",
                     "--split", "none"]) == 0
        assert main(["ingest-video", str(heldout_grid), "-o", str(out / "framed"),
                     "--frame", str(MODEL), "--split", "none"]) == 0
    finally:
        mp.undo()
    return out / "alone", out / "framed"


def test_frame_option_writes_the_corpus_in_the_models_frame(ingests, model):
    alone, framed = (load_corpus(p, kind="points") for p in ingests)
    np.testing.assert_array_equal(np.array(framed.meta["frame"]["template"]), model.frame.template)
    assert tuple(framed.meta["frame"]["stable_points"]) == model.frame.stable
    report = json.loads((ingests[1] / "ingest_report.json").read_text())["frame"]
    assert "grid-s1" in report["source"] and report["residual_mm"] < report["limit_mm"]
    own = np.array(alone.meta["frame"]["template"])
    assert not np.allclose(own, model.frame.template, atol=0.5)     # its own frame is another one


def test_clips_ingested_alone_score_as_in_the_models_frame(ingests, model):
    alone, framed = (load_corpus(p, kind="points") for p in ingests)
    a = evaluate_model(model, alone, METHODS)
    f = evaluate_model(model, framed, METHODS)
    raw = evaluate_model(model, alone, METHODS, frame_fit=False)
    assert a["frame"]["source"] == "frame template" and a["frame"]["rotation_deg"] > 0.2
    assert f["frame"]["residual_mm"] == 0.0                          # already in the frame
    for m in METHODS:
        for k in ("gamma", "lip_disp_error", "lve_mm"):
            assert a["methods"][m][k] == pytest.approx(f["methods"][m][k], rel=0.02), (m, k)
    floor = a["references"]["basis"]["lve_mm"]
    assert floor == pytest.approx(f["references"]["basis"]["lve_mm"], rel=0.02)
    # in its own frame the basis floor alone is several times worse: the frames' difference
    assert raw["references"]["basis"]["lve_mm"] > 2 * floor
    # and the figures sit where the model's own held-out report (88 utterances) puts them
    stored = model.meta["evaluation"]
    for m in METHODS:
        assert a["methods"][m]["lve_mm"] == pytest.approx(stored[m]["lve_mm"], rel=0.15), m
