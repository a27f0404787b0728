"""Voice lines of held-out clips against their captured truth: the audio path with the script
reproduces the corpus's own aligned phones' figures; without it, it is scored too."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest

from animeme_cli.main import main

pytestmark = pytest.mark.capture
REPO = Path(__file__).resolve().parents[2]
HELDOUT = json.loads((REPO / "model_store/models/grid-s1-split.json").read_text())["heldout"][:6]


@pytest.fixture(scope="module")
def heldout_corpus(grid, manifest, capture_cache, tmp_path_factory):
    """Six held-out clips ingested (tracking cached for the session)."""
    src = tmp_path_factory.mktemp("heldout-src")
    (src / "video").mkdir()
    with open(src / "manifest.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["id", "transcript", "frames", "duration_s", "sha256"])
        for cid in HELDOUT:
            (src / "video" / f"{cid}.mp4").symlink_to(grid / "video" / f"{cid}.mp4")
            r = manifest[cid]
            w.writerow([cid, r["transcript"], r["frames"], r["duration_s"], r["sha256"]])
    out = tmp_path_factory.mktemp("heldout") / "c"
    mp = pytest.MonkeyPatch()
    mp.setenv("ANIMEME_CACHE_DIR", str(capture_cache))
    try:
        assert main(["ingest-video", str(src), "-o", str(out), "--split", "none"]) == 0
    finally:
        mp.undo()
    return out


def test_audio_with_transcript_equals_corpus_phones_on_held_out_clips(heldout_corpus, grid, tmp_path):
    from animeme.evaluate import utterance_figures
    from animeme.synthesis import synthesize
    from animeme_formats.audio import audio_to_segments
    from model_store.corpus import load_corpus
    from model_store.format import load_model

    model = load_model(REPO / "model_store/models/grid-s1.h5")
    corpus = load_corpus(heldout_corpus, kind="points")
    assert not set(corpus.ids) & set(model.train_ids)
    meta = {**dict(model.meta), **corpus.meta}
    lve = {"corpus": [], "aligned": [], "recognized": []}
    for u in corpus.utterances:
        from tests.audio.conftest import wav
        from animeme_audio.decode import decode_audio

        line = wav(decode_audio(grid / "video" / f"{u.id}.mp4"))     # the clip as a WAV line
        for key, segs in (("corpus", u.phones),
                          ("aligned", audio_to_segments(line, model, transcript=u.transcript).segments),
                          ("recognized", audio_to_segments(line, model).segments)):
            Y = synthesize(model, segs, fps=u.fps, n_frames=u.n_frames).values
            lve[key].append(utterance_figures(model, u, Y, meta)[0]["lve_mm"])
    assert abs(np.mean(lve["aligned"]) - np.mean(lve["corpus"])) < 0.1, lve
    # Rhubarb 1.14 through the same model on these clips' family: 3.14 mm (the issue's figure)
    print("LVE mm", {k: round(float(np.mean(v)), 3) for k, v in lve.items()})
    assert np.mean(lve["recognized"]) < 3.14, lve
