"""WS /v1/stream: timed phones, words or text in, final frames out while the speech arrives.

The contract (docs/service.md, "Streaming"): the client sends JSON text messages ``start``, then
any number of ``phonemes`` / ``words`` / ``text`` continuing the timeline, then ``end``; the
server answers ``frames`` messages as frames become final under ``lookahead_ms``
(``animeme.stream.Stream``) and ``done``. A bad message gets ``error`` and close code 1008, a
server fault 1011. Auth, scopes and the limits are ``/v1/synthesize``'s (the key in the
handshake's ``X-API-Key`` or ``Authorization: Bearer`` header; ``max_duration_s``,
``max_phonemes``, ``max_fps``, ``max_text_chars``), plus ``max_streams``,
``max_stream_message_bytes`` and ``stream_idle_timeout_s``.

Back-pressure: one loop per socket reads a message, solves and sends; a send waits while the
client's socket buffer is full, so a slow reader stops the loop reading and nothing piles up.
"""

from __future__ import annotations

import asyncio
import logging
from typing import Any

import orjson
from fastapi import APIRouter, WebSocket, WebSocketDisconnect
from fastapi.concurrency import run_in_threadpool

from animeme.errors import AnimemeError, InvalidInput, ModelNotFound
from animeme.segments import parse_phonemes, segments_from_triples
from animeme_formats.limits import size_limits
from service.auth import admit
from service.errors import LimitExceeded

router = APIRouter(tags=["stream"])
log = logging.getLogger(__name__)

START_FIELDS = {"type", "model", "fps", "lookahead_ms", "method", "channels", "intensity",
                "blinks", "seed"}
INPUT_TYPES = ("phonemes", "words", "text", "end")


class Session:
    """One socket's stream: the model, the options, the solver and the limits' counters."""

    def __init__(self, rt, msg: dict) -> None:
        from animeme_formats import pipeline
        from animeme.stream import Stream

        extra = set(msg) - START_FIELDS
        if extra:
            raise InvalidInput(f"`start` has unknown fields {sorted(extra)}; allowed: "
                               f"{', '.join(sorted(START_FIELDS - {'type'}))}")
        s = rt.settings
        try:
            self.ref, self.model = rt.registry.load(msg.get("model", "default"))
        except ModelNotFound as e:
            raise InvalidInput(str(e)) from None
        fps = msg.get("fps", 60)
        if isinstance(fps, (int, float)) and not isinstance(fps, bool) and fps > s.max_fps:
            raise LimitExceeded("max_fps", f"`fps` {fps:g} is above the limit `max_fps` "
                                f"({s.max_fps:g})")
        if msg.get("blinks"):
            raise InvalidInput("`blinks`: blinks are placed over a whole utterance and are not "
                               "streamed; allowed: false or null")
        look = msg.get("lookahead_ms", 150)
        if isinstance(look, bool) or not isinstance(look, (int, float)):
            raise InvalidInput(f"`lookahead_ms` must be a number of milliseconds, got {look!r}")
        self.opts = pipeline.check(self.model, pipeline.Options(
            method=msg.get("method", "cstv"), fps=fps, blinks=False, seed=msg.get("seed", 0),
            intensity=msg.get("intensity", 1.0), channels=msg.get("channels", "model")))
        self.stream = Stream(self.model, fps=fps, method=self.opts.method,
                             lookahead_s=look / 1000.0,
                             context_phones=None if s.stream_context_phones == "all"
                             else s.stream_context_phones)
        self.settings, self.sent_channels, self.n_frames, self.n_phones = s, False, 0, 0

    # ---- inputs -> segments ----------------------------------------------------------------
    async def segments(self, msg: dict) -> list:
        kind = msg["type"]
        if kind == "phonemes":
            segs = parse_phonemes(msg.get("phonemes"))
        elif kind == "words":
            segs = words_to_segments(msg.get("words"))
        else:
            segs = await self._text(msg.get("text"))
        self._check_limits(segs)
        return segs

    async def _text(self, text: Any) -> list:
        """``text`` timed by eSpeak NG, placed after the last input."""
        from animeme_formats import text_to_segments
        from animeme.segments import Segment

        if not isinstance(text, str) or not text.strip():
            raise InvalidInput("`text` must be a non-empty string")
        if len(text) > self.settings.max_text_chars:
            raise LimitExceeded("max_text_chars", f"`text` has {len(text)} characters; the limit "
                                f"`max_text_chars` is {self.settings.max_text_chars}")
        res = await run_in_threadpool(text_to_segments, text, self.model)
        t0 = self.stream.end
        return [Segment(g.phoneme, g.start + t0, g.end + t0) for g in res.segments]

    def _check_limits(self, segs: list) -> None:
        self.n_phones += len(segs)
        end = max(g.end for g in segs)
        size_limits(self.settings, self.n_phones, f"the stream has {self.n_phones} phonemes",
                    end, f"the stream reaches {end:g} s")

    # ---- frames -> message ---------------------------------------------------------------
    def message(self, frames) -> bytes | None:
        """The ``frames`` message of newly final frames (None when there are none)."""
        if frames is None or len(frames.times) == 0:
            return None
        from animeme_formats.pipeline import drive_frames

        syn = drive_frames(self.model, frames, self.opts.method, self.opts.fps, self.opts)
        out: dict[str, Any] = {"type": "frames", "start": frames.start, "fps": self.opts.fps}
        if not self.sent_channels:
            out["channels"] = list(syn.channels)
            self.sent_channels = True
        out["frames"] = syn.values.round(6)
        self.n_frames += len(frames.times)
        return orjson.dumps(out, option=orjson.OPT_SERIALIZE_NUMPY)


def words_to_segments(words: Any) -> list:
    """Word timings -> phones: each word's lexicon phones spread over its [start, end] in
    proportion to their generic durations (``animeme_formats.text.DEFAULT_DURATIONS``)."""
    from animeme_formats.lexicon import pronounce
    from animeme_formats.normalize import PAUSE_LONG, PAUSE_SHORT, normalize_text
    from animeme_formats.text import DEFAULT_DURATIONS

    if not isinstance(words, list) or not words:
        raise InvalidInput("`words` must be a non-empty list of {\"word\", \"start\", \"end\"}")
    checked = parse_phonemes([{"phoneme": w.get("word") if isinstance(w, dict) else None,
                               "start": w.get("start"), "end": w.get("end")}
                              if isinstance(w, dict) else w for w in words],
                             normalize=False, field="words")
    triples = []
    for w in checked:
        phones = [p for tok in normalize_text(w.phoneme) if tok not in (PAUSE_SHORT, PAUSE_LONG)
                  for p in pronounce(tok)[0]]
        natural = sum(DEFAULT_DURATIONS[p] for p in phones)
        t, scale = w.start, (w.end - w.start) / natural if natural > 0 else 0.0
        for p in phones:
            triples.append((p, t, t + DEFAULT_DURATIONS[p] * scale))
            t += DEFAULT_DURATIONS[p] * scale
    if not triples:
        raise InvalidInput("`words` has no pronounceable word")
    return segments_from_triples(triples, source="words")


def _read(raw: str | bytes | None, limit: int) -> dict:
    """A client message as a dict with a known ``type``; InvalidInput naming what is wrong."""
    if raw is None:
        raise InvalidInput("messages must be JSON text, not binary")
    if len(raw) > limit:
        raise LimitExceeded("max_stream_message_bytes", f"a message of {len(raw)} bytes; the "
                            f"limit `max_stream_message_bytes` is {limit}")
    try:
        msg = orjson.loads(raw)
    except orjson.JSONDecodeError:
        raise InvalidInput("a message is not valid JSON") from None
    if not isinstance(msg, dict) or not isinstance(msg.get("type"), str):
        raise InvalidInput("a message must be a JSON object with a string `type`")
    return msg


async def _error(ws: WebSocket, exc: Exception, code: int) -> None:
    body = {"type": "error", "error": {"type": type(exc).__name__, "message": str(exc)}}
    if isinstance(exc, LimitExceeded):
        body["error"]["limit"] = exc.limit
    try:
        await ws.send_text(orjson.dumps(body).decode())
        await ws.close(code)
    except (WebSocketDisconnect, RuntimeError):
        pass                            # the client is gone already


async def _receive(ws: WebSocket, rt) -> dict:
    s = rt.settings
    try:
        m = await asyncio.wait_for(ws.receive(), s.stream_idle_timeout_s)
    except asyncio.TimeoutError:
        raise LimitExceeded("stream_idle_timeout_s", f"no message for "
                            f"{s.stream_idle_timeout_s:g} s (`stream_idle_timeout_s`)") from None
    if m["type"] == "websocket.disconnect":
        raise WebSocketDisconnect(m.get("code", 1000))
    return _read(m.get("text"), s.max_stream_message_bytes)


@router.websocket("/v1/stream")
async def stream(ws: WebSocket) -> None:
    rt = ws.app.state.runtime
    m = rt.metrics
    h = ws.headers
    bearer = h.get("authorization", "")
    given = h.get("x-api-key") or (bearer[7:] if bearer.lower().startswith("bearer ") else None)
    try:
        admit(rt.settings, given, "synthesize")
    except AnimemeError as e:
        await ws.accept()
        await _error(ws, e, 1008)
        m.streams.labels("refused").inc()
        return
    await ws.accept()
    m.streams_open.inc()
    outcome = "failed"
    try:
        outcome = await _serve(ws, rt)
    except WebSocketDisconnect:
        outcome = "disconnected"
    except AnimemeError as e:
        await _error(ws, e, 1011 if e.status_code >= 500 else 1008)
        outcome = "refused"
    except Exception as e:  # a server fault: say so, close 1011
        log.exception("stream failed")
        await _error(ws, e, 1011)
    finally:
        m.streams_open.dec()
        m.streams.labels(outcome).inc()


async def _serve(ws: WebSocket, rt) -> str:
    """The message loop of one socket; returns the outcome for ``/metrics``."""
    state = ws.app.state                     # per app, not per module: tests build many
    if not hasattr(state, "streams"):
        state.streams = set()
    if len(state.streams) >= rt.settings.max_streams:
        raise LimitExceeded("max_streams", f"{len(state.streams)} streams are open; the limit "
                            f"`max_streams` is {rt.settings.max_streams}")
    state.streams.add(ws)
    try:
        msg = await _receive(ws, rt)
        if msg["type"] != "start":
            raise InvalidInput(f"the first message must be `start`, got {msg['type']!r}")
        session = await run_in_threadpool(Session, rt, msg)   # may load the model
        while True:
            msg = await _receive(ws, rt)
            kind = msg["type"]
            if kind not in INPUT_TYPES:
                raise InvalidInput(f"`type` {kind!r} is unknown here; allowed: "
                                   f"{', '.join(INPUT_TYPES)}")
            if kind == "end":
                frames = session.stream.finish()
            else:
                frames = session.stream.push(await session.segments(msg))
            out = session.message(frames)
            if out is not None:
                await ws.send_text(out.decode())
                rt.metrics.stream_frames.inc(len(frames.times))
            if kind == "end":
                await ws.send_text(orjson.dumps({"type": "done",
                                                 "n_frames": session.n_frames}).decode())
                await ws.close(1000)
                return "succeeded"
    finally:
        state.streams.discard(ws)
