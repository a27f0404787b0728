"""``ingest-video``: a directory of clips with transcripts -> a corpus with two channel sets.

Per clip (in parallel worker processes): face tracking through the cache (``extract``),
short tracking losses interpolated, phone alignment of the audio (``align``) cross-checked
against given word alignments. Then, in the main process, the corpus's neutral-face template
is made from every clip's leading silence, each clip is head-aligned onto it in millimetres
(``headalign``), lightly filtered, and the corpus is written:

- ``landmarks`` (kind ``points``): 478 MediaPipe points, channels ``p{i}.x/y/z``, mm, face frame;
- ``arkit`` (kind ``weights``): the 52 ARKit blendshape scores, clipped to [0, 1].

A clip that cannot be used is skipped with its reason; the run never stops for one clip.
"""


from __future__ import annotations

import json
import os
import time
from collections import Counter
from pathlib import Path

import numpy as np

from animeme.arkit import ARKIT_NAMES
from animeme.errors import CaptureError
from animeme.frame import Frame, fit_frame
from model_store.capture import headalign
from model_store.capture.assembly import (
    CLOSURE_PAIR,
    LIP_POINTS,
    SCALE_REFERENCE,
    drop_bad_frames,
    filter_text,
    finish_clip,
    make_template,
    mesh_faces,
    pose_free_residual,
    ingest_report,
    rest_frames,
)
from model_store.capture.discovery import Clip, discover_clips
from model_store.capture.speakers import keep_main_speaker
from model_store.capture.extract import N_LANDMARKS, find_bundle
from model_store.capture.tracking import (
    COMMON_RATES,
    ClipResult,
    Options,
    arkit_from_mediapipe,
    check_video_cover,
    fill_gaps,
    nominal_fps,
    process_clip,
    run_stage1,
    to_uniform_grid,
)

__all__ = ["CLOSURE_PAIR", "COMMON_RATES", "Clip", "ClipResult", "LIP_POINTS", "Options",
           "SCALE_REFERENCE", "arkit_from_mediapipe", "check_video_cover", "drop_bad_frames",
           "discover_clips", "fill_gaps", "finish_clip", "ingest_video", "make_template",
           "mesh_faces", "nominal_fps", "pose_free_residual", "process_clip", "rest_frames", "run_stage1",
           "to_uniform_grid"]


def ingest_video(root: str | os.PathLike, out: str | os.PathLike, *, jobs: int = 1,
                 limit: int | None = None, ids: list[str] | None = None,
                 opts: Options = Options(), progress: bool = True,
                 frame: Frame | None = None, frame_of: str = "the model") -> dict:
    """Ingest the clips of ``root`` into the corpus directory ``out``; returns the report
    (also written to ``out/ingest_report.json``). Raises CaptureError if no clip survives.

    ``frame`` (a model's face frame, named ``frame_of`` in the report): head-align onto its
    template instead of this ingest's own, so the corpus is written in the model's frame;
    FrameMismatch if this ingest's own template does not fit it (another face)."""
    from animeme.corpus import Corpus, Utterance, point_channels
    from model_store.corpus import write_corpus

    find_bundle(opts.bundle)  # fail before any work if the bundle is missing
    t0 = time.perf_counter()
    clips = discover_clips(root)
    if ids is not None:
        keep = set(ids)
        clips = [c for c in clips if c.id in keep]
    if limit is not None:
        clips = clips[:limit]
    results = run_stage1(clips, opts, jobs, progress)
    good = [r for r in results if r.ok]
    if not good:
        reasons = Counter(r.reason for r in results)
        raise CaptureError(f"no clip could be ingested; reasons: {dict(reasons)}")
    speakers = keep_main_speaker(good, opts.same_speaker_mm)
    good = [r for r in good if r.ok]
    template, mm_per_px = make_template(good)
    stable, frame_report = headalign.STABLE_POINTS, {"source": "this ingest's own template"}
    if frame is not None:
        fit = fit_frame(template, frame, what="the ingested clips' neutral face")
        template, stable = frame.template, frame.stable
        frame_report = {**fit.summary(), "source": frame_of}
    L, A = [], []
    jit_raw, jit_out = [], []
    finished = []
    for r in good:
        try:
            finished.append((r, *finish_clip(r, template, opts, stable)))
        except CaptureError as exc:
            r.ok, r.reason = False, str(exc)
    good = [r for r in good if r.ok]
    if not good:
        raise CaptureError("no clip passed the tracking plausibility check")
    for r, X, W, jitter in finished:
        meta = dict(fps=r.fps, phones=r.phones, transcript=_transcript(clips, r.id),
                    audio=_video(clips, r.id), words=r.words)
        L.append(Utterance(r.id, X=X, **meta))
        A.append(Utterance(r.id, X=W, **meta))
        jit_raw.append(jitter)
        jit_out.append(headalign.stable_jitter(X.reshape(len(X), N_LANDMARKS, 3)))
    lm_meta = {
        "lip_points": list(LIP_POINTS), "closure_pair": list(CLOSURE_PAIR), "units": "mm",
        "scale_reference": SCALE_REFERENCE, "n_points": N_LANDMARKS, "source": "mediapipe face landmarker",
        "head_alignment": "similarity Procrustes on stable points " + " ".join(map(str, stable)),
        "filter": filter_text(opts),
        "frame": Frame(template, tuple(stable)).to_meta(),
    }
    faces = mesh_faces(template)
    if faces is not None:
        lm_meta["mesh_faces"] = faces
    ar_meta = {"source": "mediapipe face landmarker blendshapes", "constant_zero": ["tongueOut"],
               "range": [0.0, 1.0], "filter": filter_text(opts)}
    sets = {
        "landmarks": Corpus("points", point_channels(N_LANDMARKS), L, lm_meta, "landmarks"),
        "arkit": Corpus("weights", list(ARKIT_NAMES), A, ar_meta, "arkit"),
    }
    write_corpus(out, sets, default="landmarks")
    np.save(Path(out) / "landmarks.neutral_template.npy", template.astype(np.float32))
    report = ingest_report(results, good, clips, jit_raw, jit_out, mm_per_px, time.perf_counter() - t0, jobs)
    report["frame"] = frame_report
    report["speakers"] = speakers
    _write_json(Path(out) / "ingest_report.json", report)
    return report


def _transcript(clips: list[Clip], cid: str) -> str | None:
    return next(c.transcript for c in clips if c.id == cid)


def _video(clips: list[Clip], cid: str) -> str:
    return next(c.video for c in clips if c.id == cid)


def _write_json(path: Path, obj) -> None:
    path.write_text(json.dumps(obj, indent=1))
