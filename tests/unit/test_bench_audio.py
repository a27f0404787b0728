"""``bench/audio.py table`` scores a held-out corpus in the model's face frame, as
``animeme evaluate`` does: a corpus from another ingest (moved by a similarity) scores as the
same corpus in the model's frame."""

from __future__ import annotations

import importlib.util
from dataclasses import replace
from pathlib import Path

import pytest

from animeme.frame import Frame
from model_store.corpus import write_corpus
from test_frame import STABLE, _moved

BENCH = Path(__file__).resolve().parents[2] / "bench" / "audio.py"
FIGURES = ("gamma", "lve_mm", "lip_disp_error")


@pytest.fixture(scope="module")
def bench_audio():
    spec = importlib.util.spec_from_file_location("bench_audio", BENCH)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _figures(bench_audio, model, corpus, meta) -> list[dict]:
    return [bench_audio._score(model, u, u.phones, meta)[0] for u in corpus.utterances]


def test_heldout_is_scored_in_the_model_frame(bench_audio, synthetic_model, synthetic_test,
                                              tmp_path):
    framed = replace(synthetic_model, frame=Frame(synthetic_model.neutral.reshape(-1, 3).copy(),
                                                  STABLE))
    heldout = synthetic_test.subset(synthetic_test.ids[:4])
    moved = _moved(heldout, framed.frame.template, with_frame=True)
    write_corpus(tmp_path / "moved", moved)
    corpus, frame, meta = bench_audio.heldout_in_frame(framed, str(tmp_path / "moved"))
    assert frame["rotation_deg"] == pytest.approx(3.2, abs=1e-3)
    want = _figures(bench_audio, framed, heldout, {**dict(framed.meta), **heldout.meta})
    got = _figures(bench_audio, framed, corpus, meta)
    raw = _figures(bench_audio, framed, moved, meta)     # what the bench scored before
    for w, g, r in zip(want, got, raw):
        for k in FIGURES:
            assert g[k] == pytest.approx(w[k], rel=1e-3, abs=1e-6), k   # float32 on disk
        assert r["lve_mm"] > 2 * w["lve_mm"]


def test_a_training_corpus_is_refused(bench_audio, synthetic_model, synthetic_train, tmp_path):
    write_corpus(tmp_path / "train", synthetic_train.subset(synthetic_train.ids[:2]))
    with pytest.raises(SystemExit, match="trained the model"):
        bench_audio.heldout_in_frame(synthetic_model, str(tmp_path / "train"))
