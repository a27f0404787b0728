"""``animeme ingest-video`` and ``split-corpus`` end to end on a few real GRID clips."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest

from animeme_cli.main import main

pytestmark = pytest.mark.capture

from animeme.arkit import ARKIT_NAMES as ARKIT

METHOD_LIPS = [0, 13, 14, 17, 37, 39, 40, 61, 78, 80, 81, 82, 84, 87, 88, 91, 95, 146, 178, 181,
               185, 191, 267, 269, 270, 291, 308, 310, 311, 312, 314, 317, 318, 321, 324, 375, 402,
               405, 409, 415]


@pytest.fixture(scope="module")
def ingested(mini_grid, capture_cache, tmp_path_factory, monkeypatch_module):
    """mini_grid plus two bad clips (an unknown word, a file that is not a video), ingested."""
    src = tmp_path_factory.mktemp("grid-plus-bad")
    shutil.copytree(mini_grid, src, symlinks=True, dirs_exist_ok=True)
    (src / "video" / "xxbad1.mp4").write_bytes(b"not a video at all" * 100)
    (src / "video" / "zzoov1.mp4").symlink_to((mini_grid / "video" / "bbaf2n.mp4").resolve())
    with open(src / "manifest.csv", "a") as f:
        f.write("xxbad1,bin blue at f two now,75,3.000,\n")
        f.write("zzoov1,bin blue qxzvrk f two now,75,3.000,\n")
    out = tmp_path_factory.mktemp("corpora") / "grid"
    monkeypatch_module.setenv("ANIMEME_CACHE_DIR", str(capture_cache))
    rc = main(["ingest-video", str(src), "-o", str(out), "--jobs", "2"])
    assert rc == 0
    return out


@pytest.fixture(scope="module")
def monkeypatch_module():
    mp = pytest.MonkeyPatch()
    yield mp
    mp.undo()


def test_report_counts_and_skip_reasons(ingested, capsys):
    r = json.loads((ingested / "ingest_report.json").read_text())
    assert r["clips"] == 5 and r["ingested"] == 3 and r["skipped"] == 2
    assert "cannot open" in r["skipped_clips"]["xxbad1"]
    assert "pronouncing dictionary: qxzvrk" in r["skipped_clips"]["zzoov1"]
    assert r["frames"] == 75 + 75 + 74
    assert r["word_boundary_disagreement_ms"]["n_utterances"] == 3
    assert 5 < r["word_boundary_disagreement_ms"]["mean"] < 60
    assert r["time_per_clip_s"]["alignment"] > 0
    assert not (ingested.parent / "grid_train").exists()   # no held-out id among them: no split


def test_landmark_set_is_metric_head_aligned_and_described(ingested):
    from model_store.corpus import load_corpus

    c = load_corpus(ingested, channel_set="landmarks")
    assert c.kind == "points" and len(c.channels) == 3 * 478 and c.channels[:4] == ["p0.x", "p0.y", "p0.z", "p1.x"]
    assert sorted(c.ids) == ["bbaf2n", "bgaa6n", "lrae3s"]
    assert c.meta["lip_points"] == METHOD_LIPS and c.meta["closure_pair"] == [13, 14]
    assert c.meta["units"] == "mm" and "90 mm" in c.meta["scale_reference"]
    faces = np.array(c.meta["mesh_faces"])
    assert faces.shape == (852, 3) and set(faces.ravel()) == set(range(468))  # irises unmeshed
    edges = [(a, b) for f in faces.tolist() for a, b in zip(f, f[1:] + f[:1])]
    assert len(set(edges)) == len(edges)                        # one consistent winding
    allX = np.concatenate([u.X for u in c.utterances]).reshape(-1, 478, 3)
    eyes = np.linalg.norm(allX[:, 33] - allX[:, 263], axis=1)
    assert abs(eyes.mean() - 90.0) < 1.0                       # the scale reference
    iris = np.linalg.norm(allX[:, 468] - allX[:, 473], axis=1)
    assert 60 < iris.mean() < 68                               # ~64 mm comes out of it
    assert np.abs(allX.reshape(-1, 3).mean(0)).max() < 3.0     # origin at the face's centroid
    # y up, z towards the camera: forehead above chin, nose tip in front of the cheeks
    assert (allX[:, 10, 1] > allX[:, 152, 1]).all() and (allX[:, 1, 2] > allX[:, 234, 2]).all()
    # rigid motion removed: the nose bridge barely moves while the lips do
    assert allX[:, 168].std(0).max() < 0.6
    a, b, c = (allX.mean(0)[faces[:, k]] for k in range(3))
    assert (np.cross(b - a, c - a)[:, 2] > 0).mean() > 0.99     # front faces towards the camera
    gap = np.linalg.norm(allX[:, 13] - allX[:, 14], axis=1)
    assert gap.max() > 8.0 and gap.min() < 1.5


def test_arkit_set_and_alignment(ingested):
    from animeme.phones import SIL
    from animeme.arkit import ARKIT_NAMES
    from model_store.corpus import load_corpus

    a = load_corpus(ingested, channel_set="arkit")
    assert a.kind == "weights" and a.channels == list(ARKIT_NAMES)
    W = np.concatenate([u.X for u in a.utterances])
    assert W.min() >= 0.0 and W.max() <= 1.0
    assert (W[:, a.channels.index("tongueOut")] == 0).all()
    assert W[:, a.channels.index("jawOpen")].max() > 0.2
    for u in a.utterances:
        assert u.phones[0][0] == SIL == u.phones[-1][0]
        assert u.phones[-1][2] == pytest.approx(u.n_frames / u.fps)
    bgaa = next(u for u in a.utterances if u.id == "bgaa6n")
    assert "EY" in [p for p, _, _ in bgaa.phones]     # letter "a" as its name


def test_split_corpus_writes_disjoint_parts(ingested, tmp_path):
    from model_store.corpus import load_corpus

    split = tmp_path / "split.json"
    split.write_text(json.dumps({"heldout": ["lrae3s", "notingested"], "train": ["bbaf2n", "bgaa6n"]}))
    assert main(["split-corpus", str(ingested), "--split", str(split), "-o", str(tmp_path / "g")]) == 0
    tr = load_corpus(tmp_path / "g_train", channel_set="landmarks")
    he = load_corpus(tmp_path / "g_heldout", channel_set="arkit")
    assert tr.ids == ["bbaf2n", "bgaa6n"] and he.ids == ["lrae3s"]
    split.write_text(json.dumps({"heldout": ["lrae3s"], "train": ["lrae3s"]}))
    assert main(["split-corpus", str(ingested), "--split", str(split), "-o", str(tmp_path / "h")]) == 2


def test_committed_grid_split_is_fixed_and_about_ten_percent(repo, manifest):
    doc = json.loads((repo / "model_store" / "models" / "grid-s1-split.json").read_text())
    held, train = set(doc["heldout"]), set(doc["train"])
    assert not held & train and held | train == set(manifest)
    assert len(held) == 90


def test_plain_directory_of_videos_with_txt_transcripts(grid, capture_cache, tmp_path, monkeypatch):
    """No manifest, no word alignments: ID.mp4 + ID.txt side by side, one job."""
    from model_store.corpus import load_corpus

    src = tmp_path / "takes"
    src.mkdir()
    (src / "take1.mp4").symlink_to(grid / "video" / "bbaf2n.mp4")
    (src / "take1.txt").write_text("Bin blue at F, two now.\n")
    (src / "take2.mp4").symlink_to(grid / "video" / "bgaa6n.mp4")   # no transcript
    monkeypatch.setenv("ANIMEME_CACHE_DIR", str(capture_cache))
    assert main(["ingest-video", str(src), "-o", str(tmp_path / "c"), "--no-filter"]) == 0
    c = load_corpus(tmp_path / "c")
    assert c.ids == ["take1"] and c.utterances[0].transcript == "Bin blue at F, two now."
    assert c.meta["filter"] == "none"
    r = json.loads((tmp_path / "c" / "ingest_report.json").read_text())
    assert r["word_boundary_disagreement_ms"] is None
    assert "no transcript" in r["skipped_clips"]["take2"]


def test_snap_option_puts_phones_on_the_given_word_boundaries(mini_grid, capture_cache, tmp_path, monkeypatch):
    from model_store.capture.align import read_grid_align
    from model_store.corpus import load_corpus

    monkeypatch.setenv("ANIMEME_CACHE_DIR", str(capture_cache))
    assert main(["ingest-video", str(mini_grid), "-o", str(tmp_path / "c"), "--limit", "1",
                 "--snap-to-given-words"]) == 0
    u = load_corpus(tmp_path / "c").utterances[0]
    words = [w for w in read_grid_align(mini_grid / "align" / f"{u.id}.align") if w[0] != "sil"]
    starts = {round(s, 4) for _, s, _ in u.phones}
    assert all(round(s, 4) in starts for _, s, _ in words)
    assert u.phones[1][1] == pytest.approx(words[0][1]) and u.phones[-1][1] == pytest.approx(words[-1][2])


def _write_vfr_copy(src, dst, audio_delay_s=0.2):
    """Re-encode ``src`` as a variable-frame-rate mp4 (every 7th frame dropped, frames 2-3 ms
    off their slot) whose audio stream starts ``audio_delay_s`` after the video (in sync: the audio's
    first sample is the sound at that moment), as phone cameras produce."""
    import fractions

    import av

    from model_store.capture.align import read_audio
    from model_store.capture.extract import decode_frames

    _, frames = decode_frames(src)
    frames = [f for _, f in frames]
    audio = read_audio(src)
    ms = fractions.Fraction(1, 1000)
    with av.open(str(dst), "w") as out:
        vs = out.add_stream("libx264", rate=25)
        vs.width, vs.height, vs.pix_fmt = frames[0].shape[1], frames[0].shape[0], "yuv420p"
        vs.codec_context.time_base = ms
        aus = out.add_stream("aac", rate=16000)
        aus.layout = "mono"
        for k, f in enumerate(frames):
            if k % 7 == 3:
                continue
            vf = av.VideoFrame.from_ndarray(f, format="rgb24")
            vf.pts, vf.time_base = k * 40 + (3 if k % 2 else -2 if k else 0), ms
            for p in vs.encode(vf):
                out.mux(p)
        for p in vs.encode(None):
            out.mux(p)
        delay = int(audio_delay_s * 16000)
        # the audio recording started later: its first sample is the sound at `delay`
        _encode_audio(out, aus, audio[delay:], delay)


def _encode_audio(out, stream, audio, start_sample=0):
    import fractions

    import av

    for i in range(0, len(audio), 1024):
        af = av.AudioFrame.from_ndarray(audio[None, i:i + 1024], format="s16", layout="mono")
        af.sample_rate, af.pts, af.time_base = 16000, start_sample + i, fractions.Fraction(1, 16000)
        for p in stream.encode(af):
            out.mux(p)
    for p in stream.encode(None):
        out.mux(p)


def test_variable_frame_rate_video_with_late_audio(ingested, mini_grid, capture_cache, tmp_path, monkeypatch):
    """Frames land on the uniform k / fps grid and phones on the video's clock."""
    from model_store.corpus import load_corpus

    src = tmp_path / "vfr"
    (src / "video").mkdir(parents=True)
    (src / "align").mkdir()
    _write_vfr_copy(mini_grid / "video" / "bbaf2n.mp4", src / "video" / "bbaf2n.mp4")
    (src / "align" / "bbaf2n.align").symlink_to((mini_grid / "align" / "bbaf2n.align").resolve())
    (src / "manifest.csv").write_text("id,transcript\nbbaf2n,bin blue at f two now\n")
    monkeypatch.setenv("ANIMEME_CACHE_DIR", str(capture_cache))
    assert main(["ingest-video", str(src), "-o", str(tmp_path / "c")]) == 0
    r = json.loads((tmp_path / "c" / "ingest_report.json").read_text())
    assert r["ingested"] == 1, r["skipped_clips"]
    assert r["word_boundary_disagreement_ms"]["mean"] < 60        # audio delay undone
    got = load_corpus(tmp_path / "c", channel_set="arkit").utterances[0]
    assert got.fps == 25.0
    ref = next(u for u in load_corpus(ingested, channel_set="arkit").utterances if u.id == "bbaf2n")
    assert got.n_frames == ref.n_frames == 75                       # 64 frames -> 75 on the 25 fps grid
    j = ref.X[:, list(ARKIT).index("jawOpen")], got.X[:, list(ARKIT).index("jawOpen")]
    assert np.corrcoef(*j)[0, 1] > 0.9


def test_portrait_video_stored_rotated_is_tracked_upright(ingested, mini_grid, capture_cache, tmp_path, monkeypatch):
    """Phones store portrait video as rotated frames plus a display matrix; we apply it."""
    import av

    from model_store.capture.align import read_audio
    from model_store.capture.extract import decode_frames
    from model_store.corpus import load_corpus

    src = tmp_path / "rot"
    src.mkdir()
    _, frames = decode_frames(mini_grid / "video" / "bbaf2n.mp4")
    with av.open(str(src / "bbaf2n.mp4"), "w") as out:
        vs = out.add_stream("libx264", rate=25)
        vs.height, vs.width, vs.pix_fmt = 240, 256, "yuv420p"     # stored turned 90 degrees
        vs.set_display_rotation(-90)                              # shown turned back
        aus = out.add_stream("aac", rate=16000)
        aus.layout = "mono"
        for _, f in frames:
            for p in vs.encode(av.VideoFrame.from_ndarray(np.ascontiguousarray(np.rot90(f, 1)), format="rgb24")):
                out.mux(p)
        for p in vs.encode(None):
            out.mux(p)
        _encode_audio(out, aus, read_audio(mini_grid / "video" / "bbaf2n.mp4"))
    _, back = decode_frames(src / "bbaf2n.mp4")
    assert next(back)[1].shape == (256, 240, 3)
    (src / "bbaf2n.txt").write_text("bin blue at f two now")
    monkeypatch.setenv("ANIMEME_CACHE_DIR", str(capture_cache))
    assert main(["ingest-video", str(src), "-o", str(tmp_path / "c")]) == 0
    got = load_corpus(tmp_path / "c", channel_set="arkit").utterances[0]
    ref = next(u for u in load_corpus(ingested, channel_set="arkit").utterances if u.id == "bbaf2n")
    j = list(ARKIT).index("jawOpen")
    assert np.corrcoef(ref.X[:, j], got.X[:, j])[0, 1] > 0.9


def test_grid_clips_get_the_committed_split_without_asking(grid, manifest, capture_cache, tmp_path, monkeypatch):
    """`ingest-video DIR -o C` on GRID s1 clips writes C_train / C_heldout by the committed split;
    `--split none` does not, and non-GRID ids (the other tests' corpora) never get one."""
    from model_store.corpus import load_corpus

    src = tmp_path / "g"
    (src / "video").mkdir(parents=True)
    lines = ["id,transcript,frames,duration_s,sha256"]
    for cid in ("bbaf2n", "bbaf4p"):                       # a training and a held-out id
        (src / "video" / f"{cid}.mp4").symlink_to(grid / "video" / f"{cid}.mp4")
        r = manifest[cid]
        lines.append(f"{cid},{r['transcript']},{r['frames']},{r['duration_s']},{r['sha256']}")
    (src / "manifest.csv").write_text("\n".join(lines) + "\n")
    monkeypatch.setenv("ANIMEME_CACHE_DIR", str(capture_cache))
    assert main(["ingest-video", str(src), "-o", str(tmp_path / "C")]) == 0
    assert load_corpus(tmp_path / "C_train").ids == ["bbaf2n"]
    assert load_corpus(tmp_path / "C_heldout").ids == ["bbaf4p"]
    assert main(["ingest-video", str(src), "-o", str(tmp_path / "D"), "--split", "none"]) == 0
    assert not (tmp_path / "D_train").exists() and not (tmp_path / "D_heldout").exists()


def test_a_video_covering_a_sliver_of_its_sound_is_refused(ingested, mini_grid, capture_cache,
                                                           tmp_path, monkeypatch):
    """One frame (0.04 s) of video over 3 s of sound: skipped with the reason, not ingested
    as a 1-frame utterance (the good clip beside it still is)."""
    import av

    from model_store.capture.align import read_audio
    from model_store.capture.extract import decode_frames

    src = tmp_path / "short"
    src.mkdir()
    _, frames = decode_frames(mini_grid / "video" / "bbaf2n.mp4")
    first = next(frames)[1]
    with av.open(str(src / "cut001.mp4"), "w") as out:
        vs = out.add_stream("libx264", rate=25)
        vs.width, vs.height, vs.pix_fmt = first.shape[1], first.shape[0], "yuv420p"
        aus = out.add_stream("aac", rate=16000)
        aus.layout = "mono"
        for p in vs.encode(av.VideoFrame.from_ndarray(first, format="rgb24")):
            out.mux(p)
        for p in vs.encode(None):
            out.mux(p)
        _encode_audio(out, aus, read_audio(mini_grid / "video" / "bbaf2n.mp4"))
    (src / "cut001.txt").write_text("bin blue at f two now")
    (src / "bgaa6n.mp4").symlink_to((mini_grid / "video" / "bgaa6n.mp4").resolve())
    (src / "bgaa6n.txt").write_text("bin green at a six now")
    monkeypatch.setenv("ANIMEME_CACHE_DIR", str(capture_cache))
    assert main(["ingest-video", str(src), "-o", str(tmp_path / "c")]) == 0
    r = json.loads((tmp_path / "c" / "ingest_report.json").read_text())
    assert r["ingested"] == 1
    reason = json.dumps(r["skipped_clips"])
    assert "cut001" in reason and "video too short" in reason and "0.04 s" in reason, reason


def test_video_cover_rule():
    from animeme.errors import CaptureError
    from model_store.capture.video import check_video_cover

    check_video_cover(74, 25.0, 3.0, 0.9)        # GRID's 74-frame originals: 2.96 of 3 s
    with pytest.raises(CaptureError, match=r"1 frame\(s\) cover 0.04 s of the clip's 3.00 s"):
        check_video_cover(1, 25.0, 3.0, 0.9)
