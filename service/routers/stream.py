"""WS /v1/stream: timed phones, words or text in, final frames out while the speech arrives.

The contract (docs/service.md, "Streaming"): the client sends JSON text messages ``start``, then
any number of ``phonemes`` / ``words`` / ``text`` continuing the timeline, then ``end``; the
server answers ``frames`` messages as frames become final under ``lookahead_ms``
(``animeme.stream.Stream``) and ``done``. A bad message gets ``error`` and close code 1008, a
server fault 1011. Auth, scopes and the limits are ``/v1/synthesize``'s (the key in the
handshake's ``X-API-Key`` or ``Authorization: Bearer`` header, or, for a browser page that
cannot set headers, ``api_key`` in ``start``; ``max_duration_s``, ``max_phonemes``, ``max_fps``,
``max_text_chars``), plus ``max_streams``, ``max_stream_message_bytes``,
``stream_idle_timeout_s`` and ``stream_send_timeout_s``.

One loop per socket reads a message, works it out and sends. The work of a small message (up to
``INLINE_BYTES``: ~50 phones, a few ms of parsing, solve, avatar layer and JSON) runs on the
event loop, where a worker thread's hand-off costs more CPU (7.9 against 6.9 ms per
stream-second at 50 streams); a larger one, and every ``text`` (eSpeak NG), runs in a worker
thread, one stream's message at a time per process (``STEP_THREADS``), so the loop keeps reading
and writing the other sockets meanwhile.

Back-pressure: a send waits while the socket's write buffer is full (the websockets protocol's
64 KiB high-water mark above the kernel's buffers), and meanwhile the loop reads no input: a
slow reader slows its own stream and nothing piles up in the server. A client that reads
nothing for ``stream_send_timeout_s`` is dropped: its stream is freed, the socket closed 1008
(reason "slow reader"; a client that reads nothing never sees it: the websockets protocol's
keepalive ping then aborts the connection), and ``/metrics`` counts the outcome ``slow_reader``.
"""

from __future__ import annotations

import asyncio
import logging
from typing import Any

import anyio
import orjson
from fastapi import APIRouter, WebSocket, WebSocketDisconnect

from animeme.errors import AnimemeError, InvalidInput, ModelNotFound
from animeme.segments import parse_phonemes, segments_from_triples
from animeme_formats.limits import size_limits
from service.auth import admit
from service.errors import AuthError, LimitExceeded
from service.settings import STREAM_CONTEXT_PHONES_MAX

router = APIRouter(tags=["stream"])
log = logging.getLogger(__name__)

START_FIELDS = {"type", "model", "fps", "lookahead_ms", "method", "channels", "intensity",
                "blinks", "seed", "api_key", "context_phones", "final_ahead"}
INPUT_TYPES = ("phonemes", "words", "text", "end")
STEP_THREADS = 1          # per process: the GIL runs one stream's work at a time anyway
INLINE_BYTES = 4096       # smaller messages (~50 phones, a few ms of work) run on the loop
CLOSE_TIMEOUT_S = 2.0     # a close frame the client does not read: give up, abort


def _sending_rule(msg: dict, s) -> tuple[int | None, float]:
    """``start``'s ``context_phones`` and ``final_ahead`` (when a frame is sent; the server's
    ``stream_context_phones`` and ``stream_final_ahead`` where absent) as ``Stream`` takes them."""
    ctx = msg.get("context_phones", s.stream_context_phones)
    if ctx != "all" and (isinstance(ctx, bool) or not isinstance(ctx, int)
                         or not 0 <= ctx <= STREAM_CONTEXT_PHONES_MAX):
        raise InvalidInput(f"`context_phones` must be \"all\" or an integer from 0 to "
                           f"{STREAM_CONTEXT_PHONES_MAX}, got {ctx!r}")
    ahead = msg.get("final_ahead", s.stream_final_ahead)
    if isinstance(ahead, bool) or not isinstance(ahead, (int, float)) or not 0 <= ahead <= 1:
        raise InvalidInput(f"`final_ahead` must be a number from 0 to 1, got {ahead!r}")
    return (None if ctx == "all" else ctx), float(ahead)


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
        ctx, ahead = _sending_rule(msg, s)
        self.stream = Stream(self.model, fps=fps, method=self.opts.method,
                             lookahead_s=look / 1000.0, context_phones=ctx, final_ahead=ahead)
        self.settings, self.sent_channels, self.n_frames, self.n_phones = s, False, 0, 0

    def step(self, msg: dict) -> tuple[bytes | None, int]:
        """One input message's work: its segments, the solve, the ``frames`` message of the
        frames now final (None when there are none) and how many frames it holds."""
        if msg["type"] == "end":
            frames = self.stream.finish()
        else:
            frames = self.stream.push(self.segments(msg))
        out = self.message(frames)
        return out, 0 if out is None else len(frames.times)

    # ---- inputs -> segments ----------------------------------------------------------------
    def segments(self, msg: dict) -> list:
        kind = msg["type"]
        if kind == "phonemes":
            segs = parse_phonemes(msg.get("phonemes"))
        elif kind == "words":
            segs = words_to_segments(msg.get("words"))
        else:
            segs = self._text(msg.get("text"))
        self._check_limits(segs)
        return segs

    def _text(self, text: Any) -> list:
        """``text`` timed by eSpeak NG, placed after the last input."""
        from animeme_formats import text_to_segments
        from animeme.segments import Segment

        if not isinstance(text, str) or not text.strip():
            raise InvalidInput("`text` must be a non-empty string")
        if len(text) > self.settings.max_text_chars:
            raise LimitExceeded("max_text_chars", f"`text` has {len(text)} characters; the limit "
                                f"`max_text_chars` is {self.settings.max_text_chars}")
        res = text_to_segments(text, self.model)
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


class SlowReader(AnimemeError):
    """The client read none of its frames for ``stream_send_timeout_s``."""


async def _error(ws: WebSocket, exc: Exception, code: int) -> None:
    body = {"type": "error", "error": {"type": type(exc).__name__, "message": str(exc)}}
    if isinstance(exc, LimitExceeded):
        body["error"]["limit"] = exc.limit
    try:
        with anyio.fail_after(CLOSE_TIMEOUT_S):       # a client that does not read: give up
            await ws.send_text(orjson.dumps(body).decode())
            await ws.close(code, reason=str(exc)[:120])
    except (WebSocketDisconnect, RuntimeError, TimeoutError):
        pass                            # the client is gone already, or does not read


async def _receive(ws: WebSocket, rt) -> tuple[dict, int]:
    """The next message and its size in bytes."""
    s = rt.settings
    try:
        m = await asyncio.wait_for(ws.receive(), s.stream_idle_timeout_s)
    except asyncio.TimeoutError:
        raise LimitExceeded("stream_idle_timeout_s", f"no message for "
                            f"{s.stream_idle_timeout_s:g} s (`stream_idle_timeout_s`)") from None
    if m["type"] == "websocket.disconnect":
        raise WebSocketDisconnect(m.get("code", 1000))
    text = m.get("text")
    return _read(text, s.max_stream_message_bytes), len(text or "")


async def _send(ws: WebSocket, rt, text: str) -> None:
    """Send, waiting while the socket's buffers are full, at most ``stream_send_timeout_s``."""
    limit = rt.settings.stream_send_timeout_s
    try:
        with anyio.fail_after(limit):
            await ws.send_text(text)
    except TimeoutError:
        raise SlowReader(f"slow reader: no frames read for {limit:g} s "
                         f"(`stream_send_timeout_s`)") from None


def handshake_key(ws: WebSocket) -> str | None:
    """The API key of the handshake's ``X-API-Key`` or ``Authorization: Bearer`` header."""
    bearer = ws.headers.get("authorization", "")
    return ws.headers.get("x-api-key") or (bearer[7:] if bearer.lower().startswith("bearer ")
                                           else None)


def admit_start(settings, given: str | None, msg: dict) -> None:
    """Admit a stream by its handshake's key, else by ``start``'s ``api_key``."""
    key = msg.pop("api_key", None)
    if given is not None or settings.open_mode:
        return
    if not isinstance(key, str) or not key:
        raise AuthError("missing API key: send it in the handshake's `X-API-Key` or "
                        "`Authorization: Bearer` header, or as `api_key` in `start` (a "
                        "browser page cannot set headers)", 401)
    admit(settings, key, "synthesize")


@router.websocket("/v1/stream")
async def stream(ws: WebSocket) -> None:
    rt = ws.app.state.runtime
    m = rt.metrics
    given = handshake_key(ws)
    try:
        if given is not None:              # a header key is checked before anything is read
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
        outcome = await _serve(ws, rt, given)
    except WebSocketDisconnect:
        outcome = "disconnected"
    except SlowReader as e:               # an error message would wait behind the unread frames
        outcome = "slow_reader"
        with anyio.move_on_after(CLOSE_TIMEOUT_S):     # then the socket is the protocol's to
            try:                                       # abort (its keepalive ping times out)
                await ws.close(1008, reason=str(e)[:120])
            except (WebSocketDisconnect, RuntimeError):
                pass
    except AnimemeError as e:
        await _error(ws, e, 1011 if e.status_code >= 500 else 1008)
        outcome = "refused"
    except Exception as e:  # a server fault: say so, close 1011
        log.exception("stream failed")
        await _error(ws, e, 1011)
    finally:
        m.streams_open.dec()
        m.streams.labels(outcome).inc()


def _step_limiter(state) -> anyio.CapacityLimiter:
    """The app's limiter of stream work in threads (per app, not per module: tests build many)."""
    if not hasattr(state, "stream_steps"):
        state.stream_steps = anyio.CapacityLimiter(STEP_THREADS)
    return state.stream_steps


async def _serve(ws: WebSocket, rt, given: str | None) -> str:
    """The message loop of one socket; returns the outcome for ``/metrics``."""
    state = ws.app.state
    if not hasattr(state, "streams"):
        state.streams = set()
    if len(state.streams) >= rt.settings.max_streams:
        raise LimitExceeded("max_streams", f"{len(state.streams)} streams are open; the limit "
                            f"`max_streams` is {rt.settings.max_streams}")
    state.streams.add(ws)
    limiter = _step_limiter(state)
    try:
        msg, _ = await _receive(ws, rt)
        if msg["type"] != "start":
            raise InvalidInput(f"the first message must be `start`, got {msg['type']!r}")
        admit_start(rt.settings, given, msg)
        session = await anyio.to_thread.run_sync(Session, rt, msg)     # may load the model
        while True:
            msg, size = await _receive(ws, rt)
            kind = msg["type"]
            if kind not in INPUT_TYPES:
                raise InvalidInput(f"`type` {kind!r} is unknown here; allowed: "
                                   f"{', '.join(INPUT_TYPES)}")
            if kind == "text" or size > INLINE_BYTES:
                out, n = await anyio.to_thread.run_sync(session.step, msg, limiter=limiter)
            else:                  # a few ms at most; a thread's hand-off costs ~15 % more
                out, n = session.step(msg)
            if out is not None:
                await _send(ws, rt, out.decode())
                rt.metrics.stream_frames.inc(n)
            if kind == "end":
                await _send(ws, rt, orjson.dumps({"type": "done",
                                                  "n_frames": session.n_frames}).decode())
                await ws.close(1000)
                return "succeeded"
    finally:
        state.streams.discard(ws)
