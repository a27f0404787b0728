"""The basis projection test (``animeme.projection``, ``evaluate``): the same speaker's second
capture is accepted, another real face is refused naming both figures."""

from __future__ import annotations

import json
from dataclasses import replace
from types import MappingProxyType

import pytest

from animeme_cli.main import main

pytestmark = pytest.mark.capture


@pytest.fixture(scope="module")
def floored(tmp_path_factory):
    """The shipped points model with a held-out floor stored, as ``build --heldout`` writes it."""
    from model_store.format import save_model
    from model_store.registry import Registry

    _, m = Registry().load("grid-s1")
    path = tmp_path_factory.mktemp("m") / "grid-s1.h5"
    save_model(replace(m, meta=MappingProxyType({**m.meta, "evaluation": {"basis": {"lve_mm": 0.331}}})), path)
    return path


def _ingest(src_files, out, cache, monkeypatch):
    src = out.with_name(out.name + "-src")
    src.mkdir()
    for f, text in src_files:
        (src / f.name).symlink_to(f)
        (src / f"{f.stem}.txt").write_text(text)
    monkeypatch.setenv("ANIMEME_CACHE_DIR", str(cache))
    assert main(["ingest-video", str(src), "-o", str(out), "--split", "none"]) == 0
    return out


def test_same_speaker_second_capture_accepted(floored, grid, manifest, capture_cache, tmp_path, monkeypatch, capsys):
    ids = ("bbaf4p", "bbas1s", "bgin3a")                        # held out: not in the model
    c = _ingest([(grid / "video" / f"{i}.mp4", manifest[i]["transcript"]) for i in ids],
                tmp_path / "s1", capture_cache, monkeypatch)
    capsys.readouterr()
    assert main(["evaluate", "--model", str(floored), "--corpus", str(c), "--methods", "cstv", "--json"]) == 0
    out = capsys.readouterr()
    p = json.loads(out.out)["projection"]
    assert p["floor_mm"] == 0.331 and p["projection_error_mm"] < 0.5 and not p["other_face"]
    assert "the model's speaker" in out.err


def test_another_face_refused_by_the_projection_test(floored, grid, capture_cache, tmp_path, monkeypatch):
    from animeme.frame import to_frame
    from animeme.projection import OtherFace, check_projection
    from model_store.corpus import load_corpus
    from model_store.format import load_model

    crema = grid.parent / "crema-d-1001"
    if not crema.is_dir():
        pytest.skip(f"{crema} is not beside the checkout")
    c = _ingest([(f, f.with_suffix(".txt").read_text()) for f in sorted(crema.glob("1001_DFA_[NS]*.flv"))],
                tmp_path / "crema", capture_cache, monkeypatch)
    model = load_model(floored)
    # CREMA-D's actor already fails the frame check (2.4 mm); with it lifted the basis says it too
    in_frame, _ = to_frame(load_corpus(c, kind="points"), model.frame, limit_mm=float("inf"))
    with pytest.raises(OtherFace, match=r"projection error [2-9]\.\d+ mm against the model's "
                                        r"held-out floor 0\.33 mm \(limit 3x = 0\.99 mm\)"):
        check_projection(model, in_frame)
    p = check_projection(model, in_frame, allow=True)
    assert p.other_face and p.error_mm > 3 * p.floor_mm
