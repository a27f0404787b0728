"""POST /v1/synthesize: phone timings -> curves (OUT.json), CSV or GLB.

Short requests (``duration <= inline_max_duration_s``, and ``wait_s > 0``) are solved in
the API process: a queue round trip costs more than the solve itself (docs/service.md).
Longer ones, or ``wait_s: 0``, become jobs; the request then waits up to ``wait_s`` for
the result and answers 202 with ``Location: /v1/jobs/{id}`` if it is not ready.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import base64
import math
import time

from fastapi import APIRouter, Request, Response
from fastapi.concurrency import run_in_threadpool
from fastapi.responses import JSONResponse

from animeme.errors import InvalidInput, ModelNotFound, error_class
from animeme.segments import parse_phonemes
from service.auth import SynthesizeScope
from service.backpressure import check_backlog
from service.errors import LimitExceeded
from service.routers import audio_input
from service.routers.jobs import job_response, stored_result
from service.routers.speech import speak_text
from service.runtime import Runtime, RuntimeDep
from service.schemas import ErrorResponse, JobStatusResponse, SynthesisRequest
from worker.jobs import JobKind

if TYPE_CHECKING:  # the model (numpy) loads with the first model, not at import
    from animeme.model import Model

router = APIRouter(prefix="/v1/synthesize", tags=["synthesize"])

RESULT_TYPES = {"application/json": {"schema": {"type": "object", "description":
                "the CLI's OUT.json: model, method, fps, duration, channels, frames, phonemes"}},
                "text/csv": {"schema": {"type": "string"}},
                "model/gltf-binary": {"schema": {"type": "string", "format": "binary"}}}


def check_limits(req: SynthesisRequest, rt: Runtime, segments: list,
                 n_channels: int = 0) -> tuple[float, float]:
    """Raise LimitExceeded naming the setting; return (duration, wait)."""
    s = rt.settings
    n = len(segments)
    what = ("`phonemes` has" if req.phonemes is not None else "`text` gives"
            if req.text is not None else "`audio` gives")
    duration = max(seg.end for seg in segments)
    size_limits(s, n, f"{what} {n} phonemes", duration, f"the utterance lasts {duration:g} s")
    if req.fps > s.max_fps:
        raise LimitExceeded("max_fps", f"`fps` {req.fps:g} is above the limit `max_fps` "
                            f"({s.max_fps:g})")
    frames = max(1, math.ceil(duration * req.fps - 1e-9))  # what the synthesis will make
    if frames * n_channels > s.max_output_values:
        raise LimitExceeded("max_output_values", f"the result would hold {frames} frames x "
                            f"{n_channels} channels = {frames * n_channels} values; the limit "
                            f"`max_output_values` is {s.max_output_values} (lower `fps`, split "
                            "the utterance, or use a model with fewer channels)")
    wait = s.default_wait_s if req.wait_s is None else req.wait_s
    if wait > s.max_wait_s:
        raise LimitExceeded("max_wait_s", f"`wait_s` {wait:g} is above the limit `max_wait_s` "
                            f"({s.max_wait_s:g} s)")
    return duration, wait


def size_limits(s, n: int, count: str, duration: float, lasts: str) -> None:
    """``max_phonemes`` and ``max_duration_s`` (a request's, or a stream's so far): raise
    LimitExceeded naming the setting; ``count``/``lasts`` say what was sent."""
    if n > s.max_phonemes:
        raise LimitExceeded("max_phonemes", f"{count}; the limit `max_phonemes` is "
                            f"{s.max_phonemes}")
    if duration > s.max_duration_s:
        raise LimitExceeded("max_duration_s", f"{lasts}; the limit `max_duration_s` is "
                            f"{s.max_duration_s:g} s")


async def synthesize_multipart(request: Request, rt: RuntimeDep,
                               caller: SynthesizeScope) -> Response:
    """The multipart form of ``POST /v1/synthesize`` (documented on the JSON route)."""
    req, audio = await audio_input.read_form(request, rt.settings.max_audio_bytes)
    return await _synthesize(req, rt, caller, audio, request)


router.add_api_route("", synthesize_multipart, methods=["POST"], include_in_schema=False,
                     response_class=Response, route_class_override=audio_input.MultipartRoute)


@router.post(
    "",
    summary="Synthesise curves for timed phonemes, text or a recorded voice line",
    description="Send exactly one of `phonemes` (timed phones), `text` or `audio` (a recorded "
    "voice line: base64 in JSON, or the file part `audio` of a multipart form, with an optional "
    "`transcript`). Short utterances are answered at once; longer ones (or `wait_s: 0`) become "
    "jobs.",
    openapi_extra=audio_input.MULTIPART_DOC,
    responses={200: {"description": "The result", "content": RESULT_TYPES},
               202: {"model": JobStatusResponse, "description": "Not ready within `wait_s`: "
                     "poll the job at `Location`"},
               401: {"model": ErrorResponse}, 403: {"model": ErrorResponse},
               413: {"model": ErrorResponse, "description": "Body above `max_request_bytes`"},
               422: {"model": ErrorResponse, "description": "Invalid content, naming the "
                     "field: also a body that is not JSON, both or neither of `phonemes` and "
                     "`text`, or a limit (`limit` names the setting)"},
               429: {"model": ErrorResponse, "description": "The queue is full "
                     "(`max_queue_depth`): retry after `Retry-After` seconds"}},
    response_class=Response,
)
async def synthesize(req: SynthesisRequest, rt: RuntimeDep, caller: SynthesizeScope,
                     request: Request) -> Response:
    audio = None
    if req.audio is not None:
        try:
            audio = base64.b64decode(req.audio, validate=True)
        except ValueError:
            raise InvalidInput("`audio` is not valid base64 (send the file's bytes base64-"
                               "encoded, or use a multipart request with an `audio` file part)") from None
    return await _synthesize(req, rt, caller, audio, request)


async def _synthesize(req: SynthesisRequest, rt: Runtime, caller, audio: bytes | None,
                      request: Request) -> Response:
    try:
        ref, model = rt.registry.load(req.model)  # resolved once; the ref pins the version
    except ModelNotFound as e:
        raise InvalidInput(str(e)) from None  # bad content of the request: 422
    from animeme_formats import pipeline  # the model (numpy) is loaded by now

    opts = pipeline.check(model, pipeline.Options.from_params(req.model_dump()))  # 422 now,
    # before any job is queued
    params = req.model_dump(exclude={"wait_s", "text", "engine", "voice", "audio", "transcript"})
    params["model"] = ref
    if req.text is not None or audio is not None:
        if audio is not None:
            segments, params["attach"] = await audio_input.from_audio(audio, req.transcript, rt, model)
        else:
            segments, params["attach"] = await _from_text(req, rt, model)
        params["phonemes"] = [{"phoneme": g.phoneme, "start": g.start, "end": g.end}
                              for g in segments]
    else:
        segments = parse_phonemes(params["phonemes"], normalize=req.inventory == "phones")
    duration, wait = check_limits(req, rt, segments, len(model.channels))
    headers = {"X-Animeme-Model": ref}
    if wait > 0 and duration <= rt.settings.inline_max_duration_s:
        t0 = time.perf_counter()
        outcome = "failed"
        try:
            out = pipeline.run(model, ref, segments, opts, params.get("attach"))
            outcome = "succeeded"
        finally:
            rt.metrics.jobs.labels(JobKind.synthesize.value, "inline", outcome).observe(
                time.perf_counter() - t0)
        return Response(out.body, media_type=out.media_type, headers=headers)
    await run_in_threadpool(check_backlog, rt, JobKind.synthesize.value)
    job = await run_in_threadpool(rt.create_job, JobKind.synthesize.value,
                                  params | {"owner": caller.owner})
    if wait > 0:
        job = await rt.wait(job.id, wait)
    headers["X-Animeme-Job"] = job.id
    if job.status == "succeeded":
        return await stored_result(rt.jobs, job.id, request, headers)
    if job.status == "failed":
        cls = error_class(job.error_type)     # stored as data by the worker
        code = cls.status_code if cls is not None else 500
        return JSONResponse({"error": {"type": "JobFailed", "message": job.error,
                                       "job": job.id}}, status_code=code, headers=headers)
    headers["Location"] = f"/v1/jobs/{job.id}"
    return JSONResponse(job_response(job).model_dump(), status_code=202, headers=headers)


async def _from_text(req: SynthesisRequest, rt: Runtime, model: Model) -> tuple[list, dict]:
    """Timed phones for ``req.text`` and what the curves reply carries about them."""
    res = await speak_text(req.text or "", req.engine, req.voice, rt, model)
    attach: dict = {"text": res.summary(), "text_path": res.path}
    if res.wav_bytes:
        attach["audio"] = {"media_type": "audio/wav",
                           "base64": base64.b64encode(res.wav_bytes).decode()}
    return list(res.segments), attach
