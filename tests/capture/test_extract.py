"""Face tracking on a real GRID clip through the sha256-keyed cache."""

from __future__ import annotations

import numpy as np
import pytest

from animeme.errors import CaptureError
from model_store.capture.extract import BUNDLE_ENV, extract_clip, find_bundle


def test_missing_bundle_names_the_file_and_how_to_point_at_it(tmp_path, monkeypatch):
    missing = tmp_path / "nowhere" / "face_landmarker.task"
    monkeypatch.setenv(BUNDLE_ENV, str(missing))
    with pytest.raises(CaptureError) as exc:
        find_bundle()
    msg = str(exc.value)
    assert str(missing) in msg and "face_landmarker.task" in msg and BUNDLE_ENV in msg


def test_ingest_without_bundle_stops_before_any_work(tmp_path, monkeypatch):
    from model_store.capture.video import ingest_video

    monkeypatch.setenv(BUNDLE_ENV, str(tmp_path / "missing.task"))
    with pytest.raises(CaptureError, match=BUNDLE_ENV):
        ingest_video(tmp_path, tmp_path / "out")
    assert not (tmp_path / "out").exists()


@pytest.mark.capture
def test_track_one_clip_then_hit_the_cache(grid, manifest, capture_cache):
    video = grid / "video" / "bbaf2n.mp4"
    entries = capture_cache / "facelandmarker"
    before = set(entries.glob("*.npz"))          # other tests' clips share the session cache
    track, cached = extract_clip(video, cache=capture_cache)
    assert not cached
    assert track.landmarks.shape == (75, 478, 3) and track.blendshapes.shape == (75, 52)
    assert track.matrices.shape == (75, 4, 4) and track.detected.all()
    assert track.fps == 25.0 and (track.width, track.height) == (240, 256)
    np.testing.assert_allclose(track.times, np.arange(75) / 25.0, atol=1e-6)
    # image coordinates: the face is inside the 240x256 crop
    assert 0 < np.nanmin(track.landmarks[..., 0]) and np.nanmax(track.landmarks[..., 0]) < 240
    assert 0 < np.nanmin(track.landmarks[..., 1]) and np.nanmax(track.landmarks[..., 1]) < 256
    # jawOpen follows the syllables: open during speech, near closed in the silences
    jaw = track.blendshapes[:, track.blendshape_names.index("jawOpen")]
    assert jaw[20:55].max() > 0.2 > 0.06 > jaw[:8].max()
    # the cache is keyed by content: same file -> same entry, read back equal
    files = set(entries.glob("*.npz")) - before
    assert [f.name.split(".")[0] for f in files] == [manifest["bbaf2n"]["sha256"]]
    again, cached = extract_clip(video, cache=capture_cache)
    assert cached
    np.testing.assert_array_equal(again.landmarks, track.landmarks)
    assert again.blendshape_names == track.blendshape_names
