"""The job functions: a queued synthesis, a batch of voice lines, a model build.

Each takes its context (a ``JobContext``: the registry and the uploads folder; the runner's
``worker.runner.WorkerContext`` is one) and the job's JSON parameters, and returns
``(media type, body, summary)``; ``worker.runner.run_job`` claims the job, runs one of these
and records the outcome. A synthesis goes through the one request pipeline
(``animeme_formats.pipeline``) as the CLI and the API's inline path do.
"""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Protocol

from animeme.errors import AnimemeError, CorpusError, InvalidInput, ModelNotFound
from animeme.segments import parse_phonemes
from animeme_formats.pipeline import Options, run
from model_store.registry import Registry, describe_model

# The method (scipy), the render and the HDF5 writer are imported by the job functions that
# use them: an API process or a worker starts in half the time, and ``Runtime`` warms them.
if TYPE_CHECKING:
    from animeme.frame import Frame


class JobContext(Protocol):
    """What a job function needs of its context."""

    registry: Registry

    def uploads_dir(self) -> Path:
        """The folder holding unpacked uploads (one staging folder per job)."""
        ...


# ---- synthesis ---------------------------------------------------------------------------
def synthesize_job(ctx: JobContext, params: dict[str, Any]) -> tuple[str, bytes, dict[str, Any]]:
    """Run one queued synthesis request; returns (media type, body, summary).

    ``params``: ``phonemes`` (list of dicts) or ``text`` (a long text, timed here:
    ``timed_text``), ``model`` (a pinned ``name@version``), ``attach``, and the ``animeme_formats.pipeline.Options`` fields the API validated before
    queueing (``method``, ``fps``, ``output``, ``lam``, ``inventory``, ``blinks``, ``seed``,
    ``intensity``, ``channels``; defaults if absent: a job queued before they existed).
    """
    ref, model = ctx.registry.load(params["model"])
    opts = Options.from_params(params)
    if params.get("text") is not None:  # a long text: timed here, not in the API
        segments, attach = timed_text(params, model, opts)
    else:
        segments = parse_phonemes(params["phonemes"], normalize=params["inventory"] == "phones")
        attach = params.get("attach")
    out = run(model, ref, segments, opts, attach)
    return out.media_type, out.body, out.summary


def timed_text(params: dict[str, Any], model: Any, opts: Options) -> tuple[list, dict]:
    """The phones of a queued text (``params["text"]``: ``text``, ``engine``, ``voice``) and
    what its reply carries (the speech as a WAV): the API queued the text untimed, so that
    neither eSpeak NG's seconds nor the WAV sit in the API process or the job record. The
    request's size limits (``params["limits"]``) are checked here, once the phones are known."""
    from animeme_formats.limits import as_limits, segment_limits
    from animeme_formats.text import text_to_segments

    t = params["text"]
    res = text_to_segments(t["text"], model, engine=t.get("engine", "auto"),
                           voice=t.get("voice", "en-us"))
    segments = list(res.segments)
    if params.get("limits"):
        segment_limits(as_limits(params["limits"]), segments, "`text` gives", opts.fps,
                       len(model.channels))
    return segments, res.attach()

# ---- voice-line batches ------------------------------------------------------------------
def batch_job(ctx: JobContext, params: dict[str, Any],
              progress: Callable[[float, str], None]) -> tuple[str, bytes, dict[str, Any]]:
    """Animate an uploaded folder of voice lines (``animeme_formats.batch``): the result is a
    zip of one output per line plus ``report.json``; a failed line is an entry of the report,
    never the job's failure. ``run_job`` removes the staging folder once the job's result
    (or failure) is stored by the worker that holds it: a re-queued run still finds it."""
    import io
    import zipfile

    from animeme_formats.batch import discover_lines, run_batch

    staging = ctx.uploads_dir() / params["upload"]
    if not staging.is_dir():
        raise InvalidInput(f"upload {params['upload']!r} is gone (already run or cleaned)")
    ref, model = ctx.registry.load(params["model"])
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as zf:
        report = run_batch(discover_lines(staging), model, ref, write=zf.writestr,
                           options=Options.from_params(params), max_s=params.get("max_s"),
                           progress=progress)
    summary = {k: v for k, v in report.items() if k != "items"}
    summary["failed_lines"] = [i["line"] for i in report["items"] if not i["ok"]][:50]
    return "application/zip", buf.getvalue(), summary


# ---- builds ------------------------------------------------------------------------------
def find_corpus_root(folder: Path) -> Path | None:
    """The directory holding ``corpus.json`` (the upload's root or a single sub-folder)."""
    hits = sorted(folder.rglob("corpus.json"), key=lambda p: len(p.parts))
    return hits[0].parent if hits else None


class JobLost(AnimemeError):
    """This worker no longer holds the job (it was re-queued after missed heartbeats)."""


def build_job(ctx: JobContext, job_id: str, params: dict[str, Any],
              progress: Callable[[float, str], None],
              still_mine: Callable[[], bool] = lambda: True
              ) -> tuple[str, bytes, dict[str, Any]]:
    """Build a model from an uploaded corpus folder (``animeme.build.build``: the same tuned
    build as ``animeme build``) and register it as a new version, exactly once.

    ``still_mine()`` is asked right before registering: a worker whose job was taken over
    (it stalled past ``stale_s``) must not register a second version of the same build.
    The registration is idempotent on the job id (the version's metadata names its job):
    a retry of a job whose worker died after registering finds that version and only
    writes the job's final state (and the reaper settles a dead worker's job that way:
    ``worker.reaper.settle_registered``)."""
    done = ctx.registry.version_of_job(params["name"], job_id)
    if done is None:  # a retry after the version was registered goes straight to the end
        staging = ctx.uploads_dir() / params["upload"]
        if not staging.is_dir():
            raise CorpusError(f"upload {params['upload']!r} is gone (already built or cleaned)")
        done = _build_and_register(ctx, job_id, staging, params, progress, still_mine)
    cleanup_upload(params, ctx)
    return build_result(done, params)


def build_result(done: Any, params: dict[str, Any]) -> tuple[str, bytes, dict[str, Any]]:
    """(media type, body, summary) of a build job whose version ``done`` is registered."""
    import orjson

    summary = {"model": done.ref, "name": done.name, "version": done.version,
               "default": bool(params.get("make_default"))}
    return "application/json", orjson.dumps(summary | {"meta": done.meta}), summary


def _build_and_register(ctx: JobContext, job_id: str, staging: Path, params: dict[str, Any],
                        progress: Callable[[float, str], None],
                        still_mine: Callable[[], bool]) -> Any:
    from animeme.build import build
    from model_store.corpus import load_corpus
    from model_store.format import save_model

    progress(0.02, "reading corpus")
    frame_ref, frame = existing_frame(ctx.registry, params["name"])
    root = find_corpus_root(staging)
    if root is None:
        root = _capture(staging, progress, frame_ref, frame)
    corpus = load_corpus(root, channel_set=params.get("channel_set"))
    if frame is not None and corpus.kind == "points" and corpus.n_channels == 3 * frame.n_points:
        from animeme.frame import to_frame
        corpus = to_frame(corpus, frame)[0]     # a new version of a model shares its frame
    progress(0.1, f"building from {len(corpus.utterances)} utterances")

    def on_build(stage: str, frac: float) -> None:  # build's progress(stage, frac)
        progress(0.1 + 0.8 * float(frac), str(stage))

    model = build(corpus, n_basis=params.get("n_basis"), name=params["name"], progress=on_build)
    progress(0.92, "saving")
    path = staging / ".model.h5"  # inside the staging folder: removed with it, never left over
    save_model(model, path)
    meta = describe_model(model) | {"source": params.get("filename"), "job": job_id,
                                    "n_utterances": len(corpus.utterances),
                                    "channel_set": corpus.channel_set}
    if not still_mine():
        raise JobLost(f"job {job_id} was taken over by another worker; not registering")
    return ctx.registry.register(params["name"], path, meta=meta, job=job_id,
                                 make_default=bool(params.get("make_default")))


def existing_frame(registry: Registry, name: str) -> tuple[str | None, "Frame | None"]:
    """``(name@version, face frame)`` of the latest version of ``name`` if it is a points
    model with a frame, else ``(None, None)``. An upload that becomes a new version of a
    model uses that frame (videos are captured in it, a prepared point corpus of the same
    layout is moved into it; FrameMismatch for another face), so every version shares one."""
    try:
        ref, model = registry.load(name)
    except ModelNotFound:
        return None, None
    return (ref, model.frame) if model.kind == "points" and model.frame is not None else (None, None)


def _capture(folder: Path, progress: Callable[[float, str], None], frame_ref: str | None = None,
             frame: "Frame | None" = None) -> Path:
    """Turn raw videos + transcripts into a corpus with ``model_store.capture`` (face
    landmarks, ARKit scores, forced alignment), in ``frame`` if given (the face frame of
    model ``frame_ref``); CaptureError when capture cannot run here."""
    try:
        from model_store.capture.video import ingest_video
    except ImportError:
        raise CorpusError(
            "the upload holds no corpus.json (a prepared corpus) and video capture is not "
            "installed here (pip install 'animeme[capture]')"
        ) from None
    progress(0.03, "capturing video (face tracking, alignment)")
    out = folder / "_corpus"
    ingest_video(_video_root(folder), out, jobs=1, progress=False, frame=frame,
                 frame_of=f"the face frame of model {frame_ref}")
    return out


def _video_root(folder: Path) -> Path:
    """The upload's folder that holds ``video/`` (GRID layout) or the videos themselves."""
    def holds(d: Path) -> bool:
        from model_store.capture.discovery import VIDEO_SUFFIXES

        return (d / "video").is_dir() or any(p.suffix.lower() in VIDEO_SUFFIXES for p in d.iterdir())

    for d in [folder, *sorted(p for p in folder.rglob("*") if p.is_dir())]:
        if holds(d):
            return d
    return folder


def cleanup_upload(params: dict[str, Any], ctx: JobContext) -> None:
    """Remove the job's staging folder, if it has one."""
    if params.get("upload"):
        shutil.rmtree(ctx.uploads_dir() / params["upload"], ignore_errors=True)
