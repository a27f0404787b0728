"""POST /v1/synthesize/batch: a zip/tar of voice lines (``LINE.wav`` + optional ``LINE.txt``)
-> one job whose result is a zip of one output per line plus ``report.json``.

The archive is unpacked (``service.uploads.extract``: the corpus upload's checks) into a
staging folder that the job removes when it ends; a request that fails before the job is
queued removes it at once. Poll ``/v1/jobs/{id}`` for progress (``line k of n``).
"""

from __future__ import annotations

import shutil
import uuid
from pathlib import Path
from typing import Annotated

from fastapi import APIRouter, File, Form, UploadFile
from fastapi.concurrency import run_in_threadpool
from fastapi.responses import JSONResponse

from animeme.errors import InvalidInput, ModelNotFound
from service.auth import SynthesizeScope
from service.errors import LimitExceeded
from service.routers.jobs import job_response
from service.runtime import Runtime, RuntimeDep
from animeme.params import FPS_MAX, LAM_MAX
from service.schemas import (FPS_MIN, MODEL_REF, ChannelSet, ErrorResponse, Frames, JobStatusResponse, Method,
                             Output)
from service.uploads import ArchiveLimits, extract
from worker.jobs import JobKind

router = APIRouter(prefix="/v1/synthesize/batch", tags=["synthesize"])


def _stage(rt: Runtime, upload: UploadFile) -> tuple[str, int]:
    """Unpack the archive into a fresh staging folder; (its key, number of voice lines)."""
    from animeme_formats.batch import discover_lines

    s = rt.settings
    uploads = s.models_path / ".uploads"
    uploads.mkdir(parents=True, exist_ok=True)
    key = "batch-" + uuid.uuid4().hex
    archive, dest = uploads / f"{key}.archive", uploads / key
    try:
        size = 0
        with open(archive, "xb") as out:
            while chunk := upload.file.read(1 << 20):
                size += len(chunk)
                if size > s.max_batch_bytes:
                    raise LimitExceeded("max_batch_bytes", f"the batch is larger than "
                                        f"{s.max_batch_bytes} bytes (limit `max_batch_bytes`)", 413)
                out.write(chunk)
        extract(archive, dest, ArchiveLimits(s.max_unpacked_bytes, s.max_archive_members,
                                             s.max_compression_ratio))
        try:
            n = len(discover_lines(dest))
        except InvalidInput as exc:
            raise InvalidInput(f"`file`: {exc}") from None
        if n > s.max_batch_lines:
            raise LimitExceeded("max_batch_lines", f"`file` holds {n} voice lines; the limit "
                                f"`max_batch_lines` is {s.max_batch_lines}", 413)
    except BaseException:
        shutil.rmtree(dest, ignore_errors=True)
        raise
    finally:
        archive.unlink(missing_ok=True)
    return key, n


@router.post("", status_code=202, response_model=JobStatusResponse,
             responses={413: {"model": ErrorResponse}, 415: {"model": ErrorResponse},
                        422: {"model": ErrorResponse}})
async def synthesize_batch(
    rt: RuntimeDep,
    caller: SynthesizeScope,
    file: Annotated[UploadFile, File(description="zip/tar(.gz/.bz2/.xz) of voice lines: "
                                                 "LINE.wav (or .flac, .mp3, .ogg, .opus, a "
                                                 "video) and optionally LINE.txt, its "
                                                 "transcript; folders allowed")],
    model: Annotated[str, Form(pattern=MODEL_REF)] = "default",
    method: Annotated[Method, Form()] = "cstv",
    fps: Annotated[float, Form(ge=FPS_MIN, le=FPS_MAX)] = 60.0,
    output: Annotated[Output, Form(description="each line's result")] = "curves",
    lam: Annotated[float | None, Form(ge=0, le=LAM_MAX)] = None,
    blinks: Annotated[bool | None, Form(description="as in `POST /v1/synthesize`")] = None,
    seed: Annotated[int, Form(ge=0, le=2**31 - 1)] = 0,
    intensity: Annotated[float, Form(ge=0, le=2)] = 1.0,
    channels: Annotated[ChannelSet, Form()] = "model",
    frames: Annotated[Frames, Form()] = "full",
) -> JSONResponse:
    """Queue a batch of voice lines: 202 with the job; its result is a zip of one output
    per line (``LINE.json``/``.csv``/``.glb``: the bytes the line alone gives on
    ``POST /v1/synthesize``) and ``report.json`` (per-line errors)."""
    from animeme_formats import pipeline

    s = rt.settings
    if fps > s.max_fps:
        raise LimitExceeded("max_fps", f"`fps` {fps:g} is above the limit `max_fps` ({s.max_fps:g})")
    try:
        ref, loaded = rt.registry.load(model)  # the version is pinned in the job
    except ModelNotFound as e:
        raise InvalidInput(str(e)) from None
    opts = pipeline.check(loaded, pipeline.Options(method=method, fps=fps, lam=lam, output=output,
                                                   frames=frames, blinks=blinks, seed=seed,
                                                   intensity=intensity, channels=channels))  # 422 before staging
    key, n = await run_in_threadpool(_stage, rt, file)
    params = opts.to_params() | {"upload": key, "model": ref, "max_s": s.max_audio_s,
                                 "lines": n, "filename": file.filename, "owner": caller.owner}
    try:
        job = await run_in_threadpool(rt.create_job, JobKind.batch.value, params)
    except BaseException:
        shutil.rmtree(Path(s.models_path / ".uploads" / key), ignore_errors=True)
        raise
    return JSONResponse(job_response(job).model_dump(), status_code=202,
                        headers={"Location": f"/v1/jobs/{job.id}"})
