"""GET /v1/speech: the speech audio of a text, as its own resource.

The text path (``text`` on ``POST /v1/synthesize``) times its phones by speaking the text with
eSpeak NG, and its timings are deterministic (docs/formats.md), so the audio of a text is a
resource of its own: the same ``text``, ``voice`` and ``engine`` give the same phones on
``/v1/synthesize`` and the same speech here. A player fetches the animation (a GLB, or curves)
and this audio side by side instead of the audio travelling base64 inside a curves reply;
``format=opus`` is an Ogg Opus file a tenth of the WAV's size.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Annotated, Literal

from fastapi import APIRouter, Query, Response
from fastapi.concurrency import run_in_threadpool

from animeme.errors import InvalidInput
from service.auth import SynthesizeScope
from service.errors import LimitExceeded
from service.runtime import Runtime, RuntimeDep
from service.schemas import ErrorResponse

if TYPE_CHECKING:
    from animeme.model import Model
    from animeme_formats.text import TextResult

router = APIRouter(prefix="/v1/speech", tags=["synthesize"])

MEDIA = {"wav": "audio/wav", "opus": "audio/ogg"}


async def speak_text(text: str, engine: str, voice: str, rt: Runtime,
                     model: "Model | None") -> "TextResult":
    """The text path's TTS run for ``text`` (limits checked first: refusing costs nothing)."""
    from animeme_formats import text_to_segments  # eSpeak NG is loaded by Runtime's warm-up
    from animeme_formats.text import MAX_LETTERS_PER_S, min_duration_s

    s = rt.settings
    if len(text) > s.max_text_chars:
        raise LimitExceeded("max_text_chars", f"`text` has {len(text)} characters; "
                            f"the limit `max_text_chars` is {s.max_text_chars}")
    least = min_duration_s(text)
    if least > s.max_duration_s:
        raise LimitExceeded("max_duration_s", f"`text` takes at least {least:.0f} s to speak "
                            f"(its letters at {MAX_LETTERS_PER_S:g} per second); the limit "
                            f"`max_duration_s` is {s.max_duration_s:g} s")
    return await run_in_threadpool(text_to_segments, text, model, engine=engine, voice=voice)


def _encode(wav: bytes, fmt: str) -> bytes:
    if fmt == "wav":
        return wav
    from animeme_audio.encode import to_ogg_opus, wav_samples

    return to_ogg_opus(*wav_samples(wav))


@router.get(
    "",
    summary="The speech audio of a text (the audio of the text path's timings)",
    response_class=Response,
    responses={200: {"description": "The speech", "content": {
                   "audio/wav": {"schema": {"type": "string", "format": "binary"}},
                   "audio/ogg": {"schema": {"type": "string", "format": "binary"}}}},
               401: {"model": ErrorResponse}, 403: {"model": ErrorResponse},
               422: {"model": ErrorResponse, "description": "Invalid `text`, `voice`, "
                     "`engine` or `format`, a limit, or no speech engine on this server"}},
)
async def speech(rt: RuntimeDep, _: SynthesizeScope,
                 text: Annotated[str, Query(min_length=1, max_length=5000,
                                            description="The text, as sent to /v1/synthesize")],
                 voice: Annotated[str, Query(pattern=r"^[A-Za-z0-9_+-]{1,32}$",
                                             description="eSpeak NG voice")] = "en-us",
                 engine: Annotated[Literal["auto", "espeak-ng"], Query(
                     description="`auto` or `espeak-ng` (the dictionary path has no audio)")] = "auto",
                 format: Annotated[Literal["wav", "opus"], Query(
                     description="`wav` (16-bit PCM as spoken) or `opus` (Ogg Opus, 32 kbit/s)")] = "wav",
                 ) -> Response:
    res = await speak_text(text, engine, voice, rt, None)
    if not res.wav_bytes:
        raise InvalidInput(f"`text` was timed by {res.path}, which makes no audio: this server "
                           "has no eSpeak NG (engine `auto` fell back to the dictionary)")
    body = await run_in_threadpool(_encode, res.wav_bytes, format)
    # the same request gives the same bytes: a browser may keep them for its session
    return Response(body, media_type=MEDIA[format], headers={
        "Cache-Control": "private, max-age=3600", "X-Animeme-Text-Path": res.path})
