"""Voice lines of held-out clips against their captured truth: the audio path with the script
reproduces the corpus's own aligned phones' figures (within 0.1 mm LVE) and loses less than
Rhubarb Lip Sync's cues made with the same script do; without it, it loses less than
Rhubarb's cues made from the audio alone."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest

from animeme_cli.main import main

pytestmark = pytest.mark.capture
REPO = Path(__file__).resolve().parents[2]
RHUBARB = REPO.parent / "shared" / "peers" / "rhubarb-1.14" / "grid-s1"
# The first held-out clips by name: test_frame_ingest ingests the first four of them again,
# from the session's tracking cache.
HELDOUT = sorted(json.loads((REPO / "model_store/models/grid-s1-split.json").read_text())["heldout"])[:6]


@pytest.fixture(scope="module")
def heldout_corpus(grid, manifest, tmp_path_factory, capture_cache):
    """Six held-out clips ingested (tracked into the session's cache)."""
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
    from animeme_audio.decode import decode_audio
    from animeme_formats.timings import read_timings
    from tests.audio.conftest import wav

    lve = {"corpus": [], "aligned": [], "recognized": [], "rhubarb": [], "rhubarb-nodialog": []}
    for u in corpus.utterances:
        line = wav(decode_audio(grid / "video" / f"{u.id}.mp4"))     # the clip as a WAV line
        cues, inventory = read_timings(RHUBARB / "dialog" / f"{u.id}.json", "rhubarb")
        blind, _ = read_timings(RHUBARB / "nodialog" / f"{u.id}.json", "rhubarb")
        for key, segs, inv in (
                ("corpus", u.phones, "phones"),
                ("aligned", audio_to_segments(line, model, transcript=u.transcript).segments, "phones"),
                ("recognized", audio_to_segments(line, model).segments, "phones"),
                ("rhubarb", cues, inventory), ("rhubarb-nodialog", blind, inventory)):
            Y = synthesize(model, segs, fps=u.fps, n_frames=u.n_frames, inventory=inv).values
            lve[key].append(utterance_figures(model, u, Y, meta)[0]["lve_mm"])
    mean = {k: float(np.mean(v)) for k, v in lve.items()}
    print("LVE mm", mean)
    assert abs(mean["aligned"] - mean["corpus"]) < 0.1, lve
    # a small corpus's face frame is not the model's (its neutral template is made from these
    # clips only), so the figures are compared with each other, not with a fixed number:
    # Rhubarb 1.14's cues for the same clips through the same model (whose Rhubarb inventory
    # is learned from Rhubarb's rules): with the script against its dialog-file run, without
    # against its audio-only run
    assert mean["aligned"] < mean["rhubarb"], lve
    assert mean["recognized"] < mean["rhubarb-nodialog"], lve
