"""POST /v1/synthesize: phone timings -> curves (OUT.json), CSV or GLB.

Short requests (``duration <= inline_max_duration_s``, and ``wait_s > 0``) are solved in
the API process: a queue round trip costs more than the solve itself (docs/service.md).
Longer ones, or ``wait_s: 0``, become jobs; the request then waits up to ``wait_s`` for
the result and answers 202 with ``Location: /v1/jobs/{id}`` if it is not ready. A text that
will be a job is queued untimed and timed by the worker (``_times_here``): eSpeak NG's
seconds and the WAV stay out of the API process and the job record.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import asyncio
import base64
import time
from concurrent.futures import ThreadPoolExecutor

from fastapi import APIRouter, Request, Response
from fastapi.concurrency import run_in_threadpool
from fastapi.responses import JSONResponse

from animeme.errors import InvalidInput, ModelNotFound, error_class
from animeme.segments import parse_phonemes
from animeme_formats.limits import job_limits, segment_limits
from service.auth import SynthesizeScope
from service.backpressure import check_backlog
from service.errors import LimitExceeded
from service.routers import audio_input
from service.routers.jobs import job_response, stored_result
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


def request_limits(req: SynthesisRequest, rt: Runtime) -> float:
    """``max_fps`` and ``max_wait_s`` (what needs no phones); return the wait."""
    s = rt.settings
    if req.fps > s.max_fps:
        raise LimitExceeded("max_fps", f"`fps` {req.fps:g} is above the limit `max_fps` "
                            f"({s.max_fps:g})")
    wait = s.default_wait_s if req.wait_s is None else req.wait_s
    if wait > s.max_wait_s:
        raise LimitExceeded("max_wait_s", f"`wait_s` {wait:g} is above the limit `max_wait_s` "
                            f"({s.max_wait_s:g} s)")
    return wait


def check_limits(req: SynthesisRequest, rt: Runtime, segments: list,
                 n_channels: int = 0) -> tuple[float, float]:
    """Raise LimitExceeded naming the setting; return (duration, wait)."""
    what = ("`phonemes` has" if req.phonemes is not None else "`text` gives"
            if req.text is not None else "`audio` gives")
    wait = request_limits(req, rt)
    return segment_limits(rt.settings, segments, what, req.fps, n_channels), wait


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


# eSpeak NG for texts the API times itself (short ones: ``_times_here``) runs in a pool of
# its own, so a burst of texts never takes the threads every other request's store reads use;
# eSpeak NG is serialised by its lock anyway (docs/service.md, Text)
_TEXT_POOL = ThreadPoolExecutor(max_workers=2, thread_name_prefix="animeme-text")
# a reply of more values than this (frames x channels) is solved and encoded off the event
# loop: a 3 s ARKit reply (9,360 values, ~2.5 ms) stays on it, the points model's 258,120
# (20 ms, 2.4 MB of JSON) would stall every other request for that long
INLINE_ON_LOOP_VALUES = 20_000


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
    headers = {"X-Animeme-Model": ref}
    wait = request_limits(req, rt)
    if req.text is not None:
        if not _times_here(req, rt, wait):  # a job: the worker times it (no WAV in the record)
            return await _queued(rt, caller, _text_job(req, rt, params), wait, request, headers)
        segments, attach = await _from_text(req, model)
        if max(g.end for g in segments) > rt.settings.inline_max_duration_s:
            check_limits(req, rt, segments, len(model.channels))  # 422 now if it can be
            return await _queued(rt, caller, _text_job(req, rt, params), wait, request, headers)
        params["attach"] = attach
    elif audio is not None:
        segments, params["attach"] = await audio_input.from_audio(audio, req.transcript, rt, model)
    else:
        segments = parse_phonemes(params["phonemes"], normalize=req.inventory == "phones")
    duration, wait = check_limits(req, rt, segments, len(model.channels))
    if wait > 0 and duration <= rt.settings.inline_max_duration_s:
        return await _inline(rt, model, ref, segments, opts, params.get("attach"), headers)
    if audio is not None:
        params["phonemes"] = [{"phoneme": g.phoneme, "start": g.start, "end": g.end}
                              for g in segments]
    return await _queued(rt, caller, params, wait, request, headers)


async def _inline(rt: Runtime, model: Model, ref: str, segments: list, opts, attach,
                  headers: dict[str, str]) -> Response:
    """Solve and render in the API process: on the event loop when the reply is small, in
    a thread when it is large (many frames x channels, or it carries speech audio)."""
    from animeme_formats import pipeline

    t0 = time.perf_counter()
    outcome = "failed"
    frames = max(g.end for g in segments) * opts.fps
    try:
        if attach or frames * len(model.channels) > INLINE_ON_LOOP_VALUES:
            out = await run_in_threadpool(pipeline.run, model, ref, segments, opts, attach)
        else:
            out = pipeline.run(model, ref, segments, opts, attach)
        outcome = "succeeded"
    finally:
        rt.metrics.jobs.labels(JobKind.synthesize.value, "inline", outcome).observe(
            time.perf_counter() - t0)
    return Response(out.body, media_type=out.media_type, headers=headers)


async def _queued(rt: Runtime, caller, params: dict, wait: float, request: Request,
                  headers: dict[str, str]) -> Response:
    """Record the job, wait up to ``wait`` s for it, answer its result or 202."""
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


def _times_here(req: SynthesisRequest, rt: Runtime, wait: float) -> bool:
    """Whether the API times ``req.text`` itself: only a text that may be answered inline
    (``wait_s > 0`` and not certainly longer than ``inline_max_duration_s``). Raises
    LimitExceeded for a text over ``max_text_chars`` or certainly over ``max_duration_s``,
    before any TTS: refusing must cost nothing."""
    from animeme_formats.text import MAX_LETTERS_PER_S, min_duration_s

    s = rt.settings
    if len(req.text or "") > s.max_text_chars:
        raise LimitExceeded("max_text_chars", f"`text` has {len(req.text or '')} characters; "
                            f"the limit `max_text_chars` is {s.max_text_chars}")
    least = min_duration_s(req.text or "")
    if least > s.max_duration_s:
        raise LimitExceeded("max_duration_s", f"`text` takes at least {least:.0f} s to speak "
                            f"(its letters at {MAX_LETTERS_PER_S:g} per second); the limit "
                            f"`max_duration_s` is {s.max_duration_s:g} s")
    return wait > 0 and least <= s.inline_max_duration_s


def _text_job(req: SynthesisRequest, rt: Runtime, params: dict) -> dict:
    """A text's job parameters: the text itself, timed by the worker
    (``worker.job_functions.timed_text``), with the size limits it checks there."""
    return params | {"text": {"text": req.text, "engine": req.engine, "voice": req.voice},
                     "limits": job_limits(rt.settings)}


async def _from_text(req: SynthesisRequest, model: Model) -> tuple[list, dict]:
    """Timed phones for ``req.text`` and what the curves reply carries about them, in the
    text pool (``_TEXT_POOL``)."""
    from animeme_formats import text_to_segments  # eSpeak NG is loaded by Runtime's warm-up

    res = await asyncio.get_running_loop().run_in_executor(
        _TEXT_POOL, lambda: text_to_segments(req.text, model, engine=req.engine, voice=req.voice))
    return list(res.segments), res.attach()
