"""Corpus format: round trip, and every malformed input named."""

import json

import numpy as np
import pytest

from animeme.errors import CorpusError
from model_store.corpus import Corpus, Utterance, load_corpus, write_corpus


def _corpus(phones=None, X=None, fps=25.0):
    phones = phones or [("SIL", 0.0, 0.2), ("B", 0.2, 0.28), ("AA1", 0.28, 0.4), ("SIL", 0.4, 0.6)]
    X = np.zeros((15, 2)) if X is None else X
    return Corpus("weights", ["jawOpen", "mouthClose"], [Utterance("u1", fps, X, phones, "ba")])


def test_round_trip_with_two_channel_sets(tmp_path):
    w = _corpus()
    pts = Corpus("points", ["p0.x", "p0.y", "p0.z"],
                 [Utterance("u1", 25.0, np.ones((15, 3)), w.utterances[0].phones)],
                 {"lip_points": [0]}, "landmarks")
    write_corpus(tmp_path / "c", {"arkit": w, "landmarks": pts}, default="landmarks")
    c = load_corpus(tmp_path / "c")
    assert c.kind == "points" and c.channel_set == "landmarks" and c.meta == {"lip_points": [0]}
    a = load_corpus(tmp_path / "c", kind="weights")
    assert a.channels == ["jawOpen", "mouthClose"]
    assert a.utterances[0].phones[2] == ("AA", 0.28, 0.4)          # stress dropped
    assert a.utterances[0].transcript == "ba"


def _write_and_load(tmp_path, corpus):
    # write without validation, then load validates
    write_corpus(tmp_path / "c", corpus)
    return load_corpus(tmp_path / "c")


@pytest.mark.parametrize("phones, match", [
    ([("SIL", 0, .2), ("B", .15, .3)], "overlap"),
    ([("SIL", 0, .2), ("B", .25, .3)], "gap between phones 0 and 1"),
    ([("SIL", 0, .2), ("QQ", .2, .3)], "'QQ' is not a known phone"),
    ([("SIL", 0, .2), ("B", .3, .25)], "end 0.25 before start"),
])
def test_bad_alignments_are_named(tmp_path, phones, match):
    with pytest.raises(CorpusError, match=match):
        _write_and_load(tmp_path, _corpus(phones))


def test_nan_frames_named(tmp_path):
    X = np.zeros((15, 2))
    X[7, 1] = np.nan
    with pytest.raises(CorpusError, match="NaN or inf .* frame 7"):
        _write_and_load(tmp_path, _corpus(X=X))


def test_frames_shorter_than_alignment(tmp_path):
    with pytest.raises(CorpusError, match="shorter than the alignment"):
        _write_and_load(tmp_path, _corpus(X=np.zeros((5, 2))))


def test_fps_must_be_positive(tmp_path):
    with pytest.raises(CorpusError, match="`fps` must be a positive number"):
        _write_and_load(tmp_path, _corpus(fps=0.0))


def test_foreign_and_damaged_directories(tmp_path):
    with pytest.raises(CorpusError, match="no corpus.json"):
        load_corpus(tmp_path)
    write_corpus(tmp_path / "c", _corpus())
    m = json.loads((tmp_path / "c/corpus.json").read_text())
    m["version"] = 99
    (tmp_path / "c/corpus.json").write_text(json.dumps(m))
    with pytest.raises(CorpusError, match="unsupported corpus `version` 99"):
        load_corpus(tmp_path / "c")
    write_corpus(tmp_path / "d", _corpus())
    (tmp_path / "d/u1.align.json").unlink()
    with pytest.raises(CorpusError, match="missing file u1.align.json"):
        load_corpus(tmp_path / "d")
    with pytest.raises(CorpusError, match="no channel set 'nope'"):
        load_corpus(write_corpus(tmp_path / "e", _corpus()), channel_set="nope")
