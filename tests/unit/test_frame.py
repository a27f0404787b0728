"""The face frame: a corpus moved by a known similarity is put back exactly, another face is
refused with its residual named, and the frame survives the build and the model file."""

from dataclasses import replace

import numpy as np
import pytest

from animeme.corpus import Corpus, Utterance
from animeme.errors import FrameMismatch
from animeme.evaluate import evaluate_model
from animeme.frame import MAX_RESIDUAL_MM, Frame, fit_frame, to_frame
from model_store.format import load_model, save_model

STABLE = (20, 21, 22, 23)          # the virtual speaker's non-lip points stand in for stable ones


def _rotation(axis, deg) -> np.ndarray:
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    th = np.radians(deg)
    return np.eye(3) + np.sin(th) * K + (1 - np.cos(th)) * K @ K


S, R, T = 1.07, _rotation([0.3, 1.0, 0.2], 3.2), np.array([2.0, -1.5, 4.0])   # planted


def _moved(corpus: Corpus, template: np.ndarray, with_frame: bool) -> Corpus:
    """``corpus`` and its frame template moved by the planted similarity (another ingest)."""
    def move(X):
        return (S * X.reshape(len(X), -1, 3) @ R.T + T).reshape(X.shape)
    utts = [replace(u, X=move(u.X)) for u in corpus.utterances]
    meta = dict(corpus.meta)
    if with_frame:
        meta["frame"] = Frame(move(template[None].reshape(1, -1))[0].reshape(-1, 3), STABLE).to_meta()
    return Corpus(corpus.kind, corpus.channels, utts, meta, corpus.channel_set)


@pytest.fixture(scope="module")
def framed(synthetic_model):
    """The virtual speaker's model with a face frame: its rest face as the template."""
    return replace(synthetic_model, frame=Frame(synthetic_model.neutral.reshape(-1, 3).copy(), STABLE))


def test_moved_corpus_is_put_back_exactly(framed, synthetic_test):
    heldout = synthetic_test.subset(synthetic_test.ids[:6])
    moved = _moved(heldout, framed.frame.template, with_frame=True)
    back, fit = to_frame(moved, framed.frame)
    for u, v in zip(heldout.utterances, back.utterances):
        np.testing.assert_allclose(v.X, u.X, atol=1e-9)
    assert fit.scale == pytest.approx(1 / S, rel=1e-12)
    assert fit.rotation_deg == pytest.approx(3.2, abs=1e-9)
    assert fit.residual_mm < 1e-9
    np.testing.assert_allclose(back.meta["frame"]["template"], framed.frame.template)
    # and evaluation does it by itself: the same figures as the corpus in the model's frame
    want = evaluate_model(framed, heldout, ["cstv", "flat"], frame_fit=False)   # already in it
    got = evaluate_model(framed, moved, ["cstv", "flat"])
    assert got["frame"]["rotation_deg"] == pytest.approx(3.2, abs=1e-6)
    for m in ("cstv", "flat"):
        for k in ("gamma", "lve_mm", "lip_disp_error"):
            assert got["methods"][m][k] == pytest.approx(want["methods"][m][k], rel=1e-9), (m, k)
    # scored as it is, the moved corpus is far worse: the frames' difference counts as error
    raw = evaluate_model(framed, moved, ["cstv"], frame_fit=False)
    assert raw["frame"] is None
    assert raw["methods"]["cstv"]["lve_mm"] > 2 * want["methods"]["cstv"]["lve_mm"]


def test_corpus_without_frame_is_fitted_by_its_rest_face(framed, synthetic_test):
    heldout = synthetic_test.subset(synthetic_test.ids[:6])
    got = evaluate_model(framed, _moved(heldout, framed.frame.template, with_frame=False), ["cstv"])
    want = evaluate_model(framed, heldout, ["cstv"], frame_fit=False)
    assert got["frame"]["source"] == "rest face"
    assert got["frame"]["rotation_deg"] == pytest.approx(3.2, abs=0.2)
    assert got["methods"]["cstv"]["lve_mm"] == pytest.approx(want["methods"]["cstv"]["lve_mm"], rel=0.03)


@pytest.fixture(scope="module")
def grid_model():
    """The committed GRID s1 points model: a real face and its frame."""
    from model_store.registry import BUILTIN_DIR
    m = load_model(BUILTIN_DIR / "grid-s1.h5")
    assert m.frame is not None, "the committed grid-s1 model must carry its face frame"
    return m


def test_other_face_is_refused_with_its_residual(grid_model):
    """GRID s1's face made 5 % wider and 5 % shorter (a difference of face proportions
    between two people) is no similarity of it: refused, naming the residual and the limit;
    the same face moved rigidly and rescaled is not."""
    frame = grid_model.frame
    c = frame.template - frame.template.mean(0)
    moved = 0.93 * c @ R.T + T
    assert fit_frame(moved, frame).residual_mm < 1e-9
    other = c * np.array([1.05, 0.95, 1.0]) @ R.T + T
    with pytest.raises(FrameMismatch, match=r"residual 1\.9\d mm .*limit 1\.5 mm") as exc:
        fit_frame(other, frame)
    assert exc.value.residual_mm > MAX_RESIDUAL_MM
    assert exc.value.details() == {"residual_mm": exc.value.residual_mm, "limit_mm": MAX_RESIDUAL_MM}
    assert exc.value.status_code == 422
    # evaluation refuses it before scoring anything
    X = np.tile(other.reshape(1, -1), (12, 1))
    corpus = Corpus("points", list(grid_model.channels),
                    [Utterance("other1", 25.0, X, [("SIL", 0.0, 0.48)])],
                    {"frame": Frame(other, frame.stable).to_meta()}, "landmarks")
    with pytest.raises(FrameMismatch, match="another face"):
        evaluate_model(grid_model, corpus, ["cstv"])


def test_other_layout_is_refused(framed, synthetic_test):
    shuffled = framed.frame.template[np.random.default_rng(0).permutation(24)]
    with pytest.raises(FrameMismatch, match="residual"):
        fit_frame(shuffled, framed.frame)
    with pytest.raises(FrameMismatch, match="another landmark layout"):
        fit_frame(framed.frame.template[:20], framed.frame)


def test_frame_goes_from_corpus_meta_through_the_build_into_the_file(synthetic_train, tmp_path):
    from animeme.assemble import build_untuned

    small = synthetic_train.subset(synthetic_train.ids[:20])
    template = np.round(np.arange(72, dtype=float).reshape(24, 3) / 7, 4)
    framed = replace(small, meta={**small.meta, "frame": Frame(template, STABLE).to_meta()})
    model = build_untuned(framed, name="framed")
    assert "frame" not in model.meta
    np.testing.assert_array_equal(model.frame.template, template)
    got = load_model(save_model(model, tmp_path / "m.h5"))
    np.testing.assert_array_equal(got.frame.template, template)
    assert got.frame.stable == STABLE
    with pytest.raises(ValueError):
        got.frame.template[0, 0] = 1.0
    old = load_model(save_model(build_untuned(small, name="old"), tmp_path / "old.h5"))
    assert old.frame is None                      # a file without /frame still loads
    assert evaluate_model(old, synthetic_train.subset(synthetic_train.ids[30:32]), ["flat"])["frame"] is None


def test_an_upload_under_an_existing_name_takes_its_frame(framed, synthetic_weights_model, tmp_path):
    """Videos uploaded as a new version of a points model are captured in its frame."""
    from model_store.registry import Registry
    from worker.tasks import existing_frame

    reg = Registry(tmp_path / "models", builtin_dir=tmp_path / "none")
    reg.register("spk", save_model(framed, tmp_path / "spk.h5"))
    reg.register("arkit", save_model(synthetic_weights_model, tmp_path / "arkit.h5"))
    ref, frame = existing_frame(reg, "spk")
    assert ref == "spk@v1"
    np.testing.assert_array_equal(frame.template, framed.frame.template)
    assert existing_frame(reg, "arkit") == (None, None)          # weights: no face frame
    assert existing_frame(reg, "newcomer") == (None, None)       # a new name: its own frame


def test_a_corpus_uploaded_as_a_new_version_is_moved_into_its_frame(framed, synthetic_train, tmp_path):
    """A prepared point corpus in another frame (the planted similarity) uploaded under the
    name of a framed model: the new version is built in that model's frame."""
    from model_store.corpus import write_corpus
    from worker.tasks import QueueConfig, WorkerContext, build_job

    ctx = WorkerContext(QueueConfig(redis_url=None, data_dir=tmp_path / "var",
                                    model_dir=tmp_path / "models", builtin_dir=tmp_path / "none"))
    ctx.registry.register("spk", save_model(framed, tmp_path / "spk.h5"))
    take = _moved(synthetic_train.subset(synthetic_train.ids[:24]), framed.frame.template, with_frame=True)
    write_corpus(ctx.uploads_dir() / "up1" / "c", take)
    build_job(ctx, "job1", {"upload": "up1", "name": "spk"}, progress=lambda f, s: None)
    _, v2 = ctx.registry.load("spk@v2")
    from animeme.frame import rest_face

    np.testing.assert_allclose(v2.frame.template, framed.frame.template, atol=1e-9)
    assert np.abs(rest_face(take) - framed.neutral).max() > 3.0      # uploaded in another frame
    assert np.abs(v2.neutral - framed.neutral).max() < 1.0          # built back in the model's
