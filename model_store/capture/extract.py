"""Per-clip face tracking: decode a video with PyAV, run MediaPipe Face Landmarker on it.

The raw tracker output of one clip is cached as an ``.npz`` keyed by the clip's sha256 (and
the extractor version and model bundle), so a repeated ingest does not re-track:

=================  =================  ==================================================
key                shape / dtype      meaning
=================  =================  ==================================================
``landmarks``      (T, 478, 3) f32    image coordinates in pixels: x*width, y*height, z*width (MediaPipe's
                                      z is on the scale of x); NaN where not detected
``blendshapes``    (T, 52) f32        MediaPipe blendshape scores, names in ``blendshape_names``
``matrices``       (T, 4, 4) f32      facial transformation matrix (canonical face -> camera, cm)
``detected``       (T,) bool          a face was found in the frame
``times``          (T,) f64           frame times in seconds (from the stream's pts)
``fps``, ``width``, ``height``        scalars
=================  =================  ==================================================

Run as ``python -m model_store.capture.extract DIR --jobs 2`` to warm the cache for every clip
in a directory (the full GRID s1 extraction runs this way in the background).
"""

from __future__ import annotations

import argparse
import hashlib
import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from animeme.errors import CaptureError

EXTRACTOR_VERSION = 1
N_LANDMARKS = 478
BUNDLE_ENV = "ANIMEME_FACE_LANDMARKER"
CACHE_ENV = "ANIMEME_CACHE_DIR"
REPO_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_BUNDLE = REPO_ROOT.parent / "shared" / "models" / "face_landmarker.task"


def find_bundle(path: str | os.PathLike | None = None) -> Path:
    """Return the Face Landmarker bundle: ``path``, else ``$ANIMEME_FACE_LANDMARKER``, else
    ``../shared/models/face_landmarker.task`` beside the repository.

    Raises CaptureError naming the file that is needed and how to point at it.
    """
    if path is None:
        path = os.environ.get(BUNDLE_ENV) or DEFAULT_BUNDLE
    path = Path(path).expanduser()
    if not path.is_file():
        raise CaptureError(
            f"MediaPipe Face Landmarker model bundle not found at {path}. Video capture needs "
            f"`face_landmarker.task` (Google's MediaPipe Face Landmarker bundle, published with "
            f"the MediaPipe Face Landmarker documentation; the project does not ship it). "
            f"Point at your copy with the environment variable {BUNDLE_ENV}=/path/to/"
            f"face_landmarker.task (or the --face-landmarker option)."
        )
    return path


def cache_dir(path: str | os.PathLike | None = None) -> Path:
    """The raw-capture cache: ``path``, else ``$ANIMEME_CACHE_DIR``, else ``~/.cache/animeme``."""
    if path is None:
        path = os.environ.get(CACHE_ENV) or Path.home() / ".cache" / "animeme"
    return Path(path).expanduser()


def sha256_file(path: str | os.PathLike, chunk: int = 1 << 20) -> str:
    """Hex sha256 of a file's bytes."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        while block := f.read(chunk):
            h.update(block)
    return h.hexdigest()


@dataclass(frozen=True)
class RawTrack:
    """The tracker output of one clip (see the module docstring for shapes)."""

    landmarks: np.ndarray
    blendshapes: np.ndarray
    blendshape_names: list[str]
    matrices: np.ndarray
    detected: np.ndarray
    times: np.ndarray
    fps: float
    width: int
    height: int

    @property
    def n_frames(self) -> int:
        return int(self.detected.shape[0])


def decode_frames(video: str | os.PathLike):
    """Yield ``(time_s, rgb (height, width, 3) uint8)`` for every video frame, upright (the display
    rotation applied); also return fps.

    Returns ``(fps, iterator)``. Raises CaptureError if the file has no video stream.
    """
    import av

    try:
        container = av.open(str(video))
    except (av.error.FFmpegError, OSError) as exc:
        raise CaptureError(f"cannot open video {video}: {exc}") from exc
    if not container.streams.video:
        container.close()
        raise CaptureError(f"{video} has no video stream")
    stream = container.streams.video[0]
    fps = float(stream.average_rate or stream.guessed_rate or 25)

    def frames():
        with container:
            for i, frame in enumerate(container.decode(stream)):
                t = float(frame.pts * stream.time_base) if frame.pts is not None else i / fps
                yield t, upright(frame.to_ndarray(format="rgb24"), getattr(frame, "rotation", 0))

    return fps, frames()


def upright(rgb: np.ndarray, rotation: float) -> np.ndarray:
    """Apply the display matrix's rotation (degrees counter-clockwise, PyAV's
    ``VideoFrame.rotation``): phones store portrait video as rotated landscape frames."""
    k = int(round((rotation or 0) / 90.0)) % 4
    return np.ascontiguousarray(np.rot90(rgb, k)) if k else rgb


class FaceTracker:
    """One MediaPipe FaceLandmarker in VIDEO mode (num_faces=1, blendshapes, matrices).

    VIDEO mode needs strictly increasing timestamps, so a tracker tracks one clip: call
    ``track`` once per instance, or make a new one per clip (cheap next to tracking).
    """

    def __init__(self, bundle: str | os.PathLike | None = None):
        self.bundle = find_bundle(bundle)

    def _landmarker(self):
        from mediapipe.tasks.python.core.base_options import BaseOptions
        from mediapipe.tasks.python import vision

        options = vision.FaceLandmarkerOptions(
            base_options=BaseOptions(model_asset_path=str(self.bundle)),
            running_mode=vision.RunningMode.VIDEO,
            output_face_blendshapes=True,
            output_facial_transformation_matrixes=True,
            num_faces=1,
        )
        return vision.FaceLandmarker.create_from_options(options)

    def track(self, video: str | os.PathLike) -> RawTrack:
        """Track every frame of ``video``; frames without a face are NaN and ``detected=False``."""
        import mediapipe as mp

        fps, frames = decode_frames(video)
        lms, bss, mats, det, times = [], [], [], [], []
        names: list[str] = []
        width = height = 0
        last_ms = -1
        with self._landmarker() as landmarker:
            for t, rgb in frames:
                height, width = rgb.shape[:2]
                ms = max(int(round(t * 1000)), last_ms + 1)
                last_ms = ms
                image = mp.Image(image_format=mp.ImageFormat.SRGB, data=np.ascontiguousarray(rgb))
                res = landmarker.detect_for_video(image, ms)
                times.append(t)
                if res.face_landmarks:
                    lm = res.face_landmarks[0]
                    lms.append([(p.x * width, p.y * height, p.z * width) for p in lm])
                    cats = res.face_blendshapes[0]
                    names = names or [c.category_name for c in cats]
                    bss.append([c.score for c in cats])
                    mats.append(np.asarray(res.facial_transformation_matrixes[0], dtype=np.float64))
                    det.append(True)
                else:
                    lms.append(None)
                    bss.append(None)
                    mats.append(None)
                    det.append(False)
        if not times:
            raise CaptureError(f"{video} decoded to no frames")
        return _stack(lms, bss, mats, det, times, names, fps, width, height)


def _stack(lms, bss, mats, det, times, names, fps, width, height) -> RawTrack:
    T = len(times)
    n_bs = len(names) if names else 52
    L = np.full((T, N_LANDMARKS, 3), np.nan, np.float32)
    Bs = np.full((T, n_bs), np.nan, np.float32)
    M = np.full((T, 4, 4), np.nan, np.float32)
    for i in range(T):
        if det[i]:
            L[i] = np.asarray(lms[i], np.float32)[:N_LANDMARKS]
            Bs[i] = bss[i]
            M[i] = mats[i]
    return RawTrack(L, Bs, list(names), M, np.asarray(det, bool), np.asarray(times, np.float64),
                    float(fps), int(width), int(height))


def _cache_path(root: Path, digest: str) -> Path:
    return root / "facelandmarker" / f"{digest}.v{EXTRACTOR_VERSION}.npz"


def save_track(path: Path, track: RawTrack, *, sha256: str, bundle_sha256: str) -> None:
    """Write ``track`` atomically (tmp file + rename) so a killed run leaves no partial file."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + f".{os.getpid()}.tmp.npz")
    np.savez_compressed(
        tmp, landmarks=track.landmarks, blendshapes=track.blendshapes,
        blendshape_names=np.asarray(track.blendshape_names), matrices=track.matrices,
        detected=track.detected, times=track.times, fps=track.fps, width=track.width,
        height=track.height, sha256=sha256, bundle_sha256=bundle_sha256,
        extractor_version=EXTRACTOR_VERSION,
    )
    os.replace(tmp, path)


def load_track(path: str | os.PathLike) -> RawTrack:
    """Read a cached ``.npz`` written by ``save_track``."""
    with np.load(path, allow_pickle=False) as z:
        return RawTrack(z["landmarks"], z["blendshapes"], [str(s) for s in z["blendshape_names"]],
                        z["matrices"], z["detected"], z["times"], float(z["fps"]),
                        int(z["width"]), int(z["height"]))


_BUNDLE_SHA: dict[Path, str] = {}


def extract_clip(video: str | os.PathLike, *, bundle: str | os.PathLike | None = None,
                 cache: str | os.PathLike | None = None, sha256: str | None = None,
                 refresh: bool = False) -> tuple[RawTrack, bool]:
    """Track ``video`` through the cache. Returns ``(track, from_cache)``.

    ``sha256`` may be given (e.g. from a manifest) to skip hashing; it must be the file's.
    """
    bundle_path = find_bundle(bundle)
    digest = sha256 or sha256_file(video)
    path = _cache_path(cache_dir(cache), digest)
    if path.is_file() and not refresh:
        try:
            return load_track(path), True
        except (OSError, ValueError, KeyError):
            pass  # a corrupt cache entry is re-tracked below
    if bundle_path not in _BUNDLE_SHA:
        _BUNDLE_SHA[bundle_path] = sha256_file(bundle_path)
    track = FaceTracker(bundle_path).track(video)
    save_track(path, track, sha256=digest, bundle_sha256=_BUNDLE_SHA[bundle_path])
    return track, False


def _warm_one(args: tuple[str, str | None, str | None]) -> tuple[str, float, str | None]:
    video, bundle, cache = args
    t0 = time.perf_counter()
    try:
        extract_clip(video, bundle=bundle, cache=cache)
        return video, time.perf_counter() - t0, None
    except Exception as exc:  # noqa: BLE001 -- a warm-up run reports and carries on
        return video, time.perf_counter() - t0, f"{type(exc).__name__}: {exc}"


def main(argv: list[str] | None = None) -> int:
    """Warm the cache for every ``*.mp4`` under DIR (or DIR/video)."""
    from concurrent.futures import ProcessPoolExecutor

    ap = argparse.ArgumentParser(prog="python -m model_store.capture.extract")
    ap.add_argument("dir")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--limit", type=int)
    ap.add_argument("--face-landmarker")
    ap.add_argument("--cache-dir")
    a = ap.parse_args(argv)
    root = Path(a.dir)
    videos = sorted((root / "video" if (root / "video").is_dir() else root).glob("*.mp4"))
    if a.limit:
        videos = videos[: a.limit]
    find_bundle(a.face_landmarker)
    jobs = [(str(v), a.face_landmarker, a.cache_dir) for v in videos]
    t0 = time.perf_counter()
    n_err = 0
    with ProcessPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        for i, (video, dt, err) in enumerate(pool.map(_warm_one, jobs, chunksize=1), 1):
            n_err += err is not None
            print(f"{i}/{len(jobs)} {Path(video).stem} {dt:.2f}s {err or 'ok'}", flush=True)
    wall = time.perf_counter() - t0
    print(f"done: {len(jobs)} clips, {n_err} errors, {wall:.1f}s wall, "
          f"{wall / max(1, len(jobs)):.2f}s per clip (wall, {a.jobs} jobs)", flush=True)
    return 0 if n_err == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
