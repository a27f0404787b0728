"""Voice lines on ``POST /v1/synthesize``: the multipart form (an ``audio`` file part plus the
usual fields as form fields) and the audio -> timed phones step both request forms share.

The audio is decoded and aligned in a process of its own (pocketsphinx holds the GIL while it
decodes), from memory (PyAV reads the bytes); a multipart file part larger than
Starlette's 1 MiB spool threshold lives in an anonymous temporary file that is closed, and
so removed, when the request ends, whether it succeeded or not.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import threading
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from fastapi import Request
from fastapi.exceptions import RequestValidationError
from fastapi.routing import APIRoute
from pydantic import ValidationError
from starlette.datastructures import UploadFile
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.routing import Match
from starlette.types import Scope

from animeme.errors import InvalidInput
from service.errors import LimitExceeded
from service.lifecycle import die_with_parent
from service.schemas import SynthesisRequest

if TYPE_CHECKING:
    from animeme.model import Model
    from service.runtime import Runtime

_POOL: ProcessPoolExecutor | None = None
_POOL_LOCK = threading.Lock()
_FORM_FIELDS = sorted(set(SynthesisRequest.model_fields) - {"audio", "phonemes", "text"})

MULTIPART_DOC: dict[str, Any] = {"requestBody": {"content": {"multipart/form-data": {"schema": {
    "type": "object", "required": ["audio"],
    "description": "A recorded voice line as the file part `audio`, with the JSON body's other "
                   "fields as form fields (" + ", ".join(f"`{f}`" for f in _FORM_FIELDS) +
                   ", each at most once; another field, a second file or more fields: 422). "
                   "The file part may be up to the server's `max_audio_bytes`; the JSON form "
                   "(base64 `audio`) stays within `max_request_bytes`.",
    "properties": {"audio": {"type": "string", "format": "binary",
                             "description": "WAV, FLAC, MP3, OGG/Opus or a video file"},
                   "transcript": {"type": "string", "maxLength": 5000},
                   "model": {"type": "string"}, "method": {"type": "string"},
                   "fps": {"type": "number"}, "output": {"type": "string",
                                                         "enum": ["curves", "csv", "glb"]},
                   "lam": {"type": "number"}, "inventory": {"type": "string"},
                   "wait_s": {"type": "number"}}}}}}}


class MultipartRoute(APIRoute):
    """Matches its path only for ``multipart/form-data`` requests, so that one URL takes a
    JSON body (the next route) or a multipart form (this one)."""

    def matches(self, scope: Scope) -> tuple[Match, Scope]:
        match, child = super().matches(scope)
        if match is Match.FULL and not is_multipart(scope):
            return Match.NONE, {}
        return match, child


def is_multipart(scope: Scope) -> bool:
    return any(k == b"content-type" and v.lower().startswith(b"multipart/form-data")
               for k, v in scope.get("headers", []))


def _form_parts(form: Any, max_bytes: int) -> tuple[UploadFile, dict[str, Any]]:
    """The ``audio`` file part and the other fields of a parsed form; 422/413 naming them."""
    upload = form.get("audio")
    if not isinstance(upload, UploadFile):
        raise InvalidInput("a multipart synthesis request needs the file part `audio` "
                           "(a WAV, FLAC, MP3, OGG/Opus or video file)")
    unknown = sorted(k for k in form.keys() if k != "audio" and k not in _FORM_FIELDS)
    if unknown:
        raise InvalidInput(f"unknown form field(s) {', '.join(unknown)}; allowed: audio, "
                           f"{', '.join(_FORM_FIELDS)}")
    if upload.size is not None and upload.size > max_bytes:
        raise LimitExceeded("max_audio_bytes", f"`audio` is {upload.size} bytes; the limit "
                            f"`max_audio_bytes` is {max_bytes}", 413)
    return upload, {k: v for k, v in form.items() if k != "audio" and v != ""}  # "": not given


async def read_form(request: Request, max_bytes: int) -> tuple[SynthesisRequest, bytes]:
    """The multipart form -> (validated request, the audio's bytes); 422/413 naming the part."""
    try:
        async with request.form(max_files=1, max_fields=len(_FORM_FIELDS) + 1) as form:
            upload, fields = _form_parts(form, max_bytes)
            data = await upload.read(max_bytes + 1)
    except StarletteHTTPException as exc:  # Starlette's 400 for too many fields or files
        raise InvalidInput(f"the multipart form: {exc.detail} (it takes the file part `audio` "
                           f"and at most {len(_FORM_FIELDS)} fields: "
                           f"{', '.join(_FORM_FIELDS)})") from None
    if len(data) > max_bytes:
        raise LimitExceeded("max_audio_bytes", f"`audio` is larger than {max_bytes} bytes "
                            "(limit `max_audio_bytes`)", 413)
    if not data:
        raise InvalidInput("`audio` is empty")
    try:  # form fields are strings: numbers are read leniently, everything else as in JSON
        req = SynthesisRequest.model_validate(fields | {"audio": "multipart"}, strict=False)
    except ValidationError as exc:
        raise RequestValidationError(exc.errors()) from None
    return req, data


@dataclass(frozen=True)
class _ModelFacts:
    """What the audio step reads of a model (its phones and durations), small enough to send
    to the aligner process with every request."""

    phones: tuple[str, ...]
    durations: dict


def _pool() -> ProcessPoolExecutor:
    """The aligner process (made on first use, one per API process).

    pocketsphinx holds the GIL while it decodes (a 15 s line stalled this process's other
    threads for 1.3 s here), so the alignment runs in a process of its own and the event
    loop keeps answering other requests meanwhile. The process ends with this one, even when
    this one is killed with SIGKILL (``service.lifecycle.die_with_parent``).
    """
    global _POOL
    with _POOL_LOCK:
        if _POOL is None:
            _POOL = ProcessPoolExecutor(max_workers=1, mp_context=mp.get_context("spawn"),
                                        initializer=die_with_parent, initargs=(os.getpid(),))
        return _POOL


def _drop_pool() -> None:
    global _POOL
    with _POOL_LOCK:
        _POOL = None


def _align_in_process(audio: bytes, facts: _ModelFacts, transcript: str | None, max_s: float):
    from animeme_formats.audio import audio_to_segments

    return audio_to_segments(audio, facts, transcript=transcript, max_s=max_s)


async def from_audio(audio: bytes, transcript: str | None, rt: "Runtime",
                     model: "Model") -> tuple[list, dict]:
    """Timed phones for a voice line and what the curves reply carries about them."""
    import asyncio

    from animeme_audio.decode import AudioTooLong

    s = rt.settings
    if len(audio) > s.max_audio_bytes:
        raise LimitExceeded("max_audio_bytes", f"`audio` is {len(audio)} bytes; the limit "
                            f"`max_audio_bytes` is {s.max_audio_bytes}", 413)
    facts = _ModelFacts(tuple(model.phones), dict(model.durations))
    loop = asyncio.get_running_loop()
    try:
        try:
            res = await loop.run_in_executor(_pool(), _align_in_process, audio, facts, transcript,
                                             s.max_audio_s)
        except BrokenProcessPool:
            # the aligner process is gone (killed, or ended with the thread that started it:
            # the parent-death signal follows that thread); a fresh one takes the line
            _drop_pool()
            res = await loop.run_in_executor(_pool(), _align_in_process, audio, facts, transcript,
                                             s.max_audio_s)
    except AudioTooLong as exc:
        raise LimitExceeded("max_audio_s", f"`audio` lasts {exc.seconds:.1f} s or more; the "
                            f"limit `max_audio_s` is {s.max_audio_s:g} s") from None
    except BrokenProcessPool:
        _drop_pool()  # the next request starts a fresh aligner process
        raise
    return list(res.segments), {"audio_input": res.summary()}
