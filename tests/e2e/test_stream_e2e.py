"""WS /v1/stream against a real ``animeme serve`` (uvicorn) with a real WebSocket client."""

from __future__ import annotations

import json
import socket
import time

import numpy as np
import pytest

from tests.e2e.conftest import Stack

websockets = pytest.importorskip("websockets")
from websockets.sync.client import connect  # noqa: E402

pytestmark = pytest.mark.e2e

PHONES = [("SIL", 0.0, 0.2), ("B", 0.2, 0.28), ("AA", 0.28, 0.45), ("M", 0.45, 0.55),
          ("IY", 0.55, 0.7), ("S", 0.7, 0.82), ("T", 0.82, 0.9), ("OW", 0.9, 1.1),
          ("N", 1.1, 1.2), ("SIL", 1.2, 1.5)]


@pytest.fixture(scope="module")
def server(tmp_path_factory, builtin_dir):
    d = tmp_path_factory.mktemp("stream") / "var"
    d.mkdir()
    stack = Stack(d, builtin_dir, None, ANIMEME_STREAM_IDLE_TIMEOUT_S="1.5",
                  ANIMEME_MAX_STREAM_MESSAGE_BYTES="4096", ANIMEME_MAX_DURATION_S="20")
    stack.start_server("--workers", "0")
    yield stack
    stack.stop()


def ws_url(stack: Stack) -> str:
    return stack.url.replace("http://", "ws://") + "/v1/stream"


def run_stream(stack: Stack, inputs: list[dict], **start) -> tuple[list[dict], int]:
    """Send start, the inputs and end; return the server's messages and how many frames had
    arrived before ``end`` was sent."""
    got: list[dict] = []
    with connect(ws_url(stack)) as ws:
        ws.send(json.dumps({"type": "start", "model": "grid-s1-arkit", "fps": 60,
                            "lookahead_ms": 150} | start))
        for msg in inputs:
            ws.send(json.dumps(msg))
            while True:                      # read what is ready without blocking for long
                try:
                    got.append(json.loads(ws.recv(timeout=0.3)))
                except TimeoutError:
                    break
        if not any(m["type"] == "frames" for m in got):   # a loaded box: wait for the first
            got.append(json.loads(ws.recv(timeout=30)))
        before = sum(len(m["frames"]) for m in got if m["type"] == "frames")
        ws.send(json.dumps({"type": "end"}))
        for raw in ws:
            got.append(json.loads(raw))
    return got, before


def frames_of(msgs: list[dict]) -> np.ndarray:
    parts = [m for m in msgs if m["type"] == "frames"]
    k = 0
    for m in parts:                          # contiguous, in order
        assert m["start"] == k
        k += len(m["frames"])
    return np.concatenate([np.asarray(m["frames"]) for m in parts])


def offline(stack: Stack, phones, **opts) -> dict:
    with stack.client() as c:
        r = c.post("/v1/synthesize", json={"model": "grid-s1-arkit", "fps": 60, "blinks": False,
                                           "phonemes": [{"phoneme": p, "start": s, "end": e}
                                                        for p, s, e in phones]} | opts)
    assert r.status_code == 200, r.text
    return r.json()


def chunks(phones, n: int) -> list[dict]:
    return [{"type": "phonemes", "phonemes": [{"phoneme": p, "start": s, "end": e}
                                              for p, s, e in phones[i:i + n]]}
            for i in range(0, len(phones), n)]


def test_chunked_phonemes_equal_offline_within_bound(server):
    # 1 % of each channel's range at 300 ms (docs/service.md has the error per look-ahead;
    # tests/unit/test_stream.py holds the 150 ms figure)
    msgs, before = run_stream(server, chunks(PHONES, 2), lookahead_ms=300)
    ref = offline(server, PHONES)
    got = frames_of(msgs)
    want = np.asarray(ref["frames"])
    assert got.shape == want.shape
    assert msgs[0]["channels"] == ref["channels"]
    span = np.maximum(np.ptp(want, axis=0), 1e-3)
    assert np.max(np.abs(got - want) / span) <= 0.01
    assert 0 < before < len(want)              # frames came before `end`
    assert msgs[-1] == {"type": "done", "n_frames": len(want)}


def frames_held_back(stack: Stack, inputs: list[dict], **start) -> tuple[int, int]:
    """Send start and the inputs, read until the server has been quiet for 0.8 s (the
    fixture's idle timeout is 1.5 s), then end:
    how many frames were still held back before ``end``, and how many there were in all."""
    with connect(ws_url(stack)) as ws:
        ws.send(json.dumps({"type": "start", "model": "grid-s1-arkit", "fps": 60,
                            "lookahead_ms": 150} | start))
        got = []
        for msg in inputs:
            ws.send(json.dumps(msg))
        while True:
            try:
                got.append(json.loads(ws.recv(timeout=0.8)))
            except TimeoutError:
                break
        before = sum(len(m["frames"]) for m in got if m["type"] == "frames")
        ws.send(json.dumps({"type": "end"}))
        done = [json.loads(raw) for raw in ws][-1]
    assert done["type"] == "done"
    return done["n_frames"] - before, done["n_frames"]


def test_a_stream_may_choose_to_wait_for_less_context(server):
    """``context_phones`` / ``final_ahead`` in ``start`` (docs/service.md, "When a frame is
    sent"): waiting for one phone after a frame's own and none of the look-ahead's data holds
    back fewer frames before ``end`` than the default rule, and the stream still ends whole."""
    inputs = chunks(PHONES, 2)
    held_default, n = frames_held_back(server, inputs)
    held_low, n_low = frames_held_back(server, inputs, context_phones=1, final_ahead=0)
    assert n_low == n == len(offline(server, PHONES)["frames"])
    assert 0 < held_low < held_default


def test_visemes_channels_stream(server):
    msgs, _ = run_stream(server, chunks(PHONES, 3), channels="both", intensity=0.5)
    ref = offline(server, PHONES, channels="both", intensity=0.5)
    assert msgs[0]["channels"] == ref["channels"]
    assert frames_of(msgs).shape == np.asarray(ref["frames"]).shape


def test_words_and_text_inputs(server):
    words = [{"word": "hello", "start": 0.2, "end": 0.6}, {"word": "there", "start": 0.65,
                                                          "end": 1.0}]
    msgs, before = run_stream(server, [{"type": "words", "words": words},
                                       {"type": "text", "text": "how are you"}])
    n = len(frames_of(msgs))
    assert msgs[-1]["type"] == "done" and msgs[-1]["n_frames"] == n
    assert before > 0 and n > 60                  # the text continued after the words (1.0 s)


@pytest.mark.parametrize("bad, field", [
    ({"type": "phonemes", "phonemes": [{"phoneme": "QQ", "start": 0, "end": 0.1}]}, "QQ"),
    ({"type": "phonemes", "phonemes": [{"phoneme": "AA", "start": 0.3, "end": 0.1}]}, "reversed"),
    ({"type": "nonsense"}, "type"),
    ({"type": "words", "words": "hello"}, "words"),
])
def test_bad_message_gets_error_and_1008(server, bad, field):
    with connect(ws_url(server)) as ws:
        ws.send(json.dumps({"type": "start", "model": "grid-s1-arkit"}))
        ws.send(json.dumps(bad))
        err = json.loads(ws.recv(timeout=10))
        with pytest.raises(websockets.ConnectionClosed) as closed:
            ws.recv(timeout=10)
    assert err["type"] == "error" and field in err["error"]["message"]
    assert closed.value.rcvd.code == 1008


def test_bad_start_and_limits(server):
    for start, field in (({"model": "nope"}, "nope"), ({"method": "dominance"}, "method"),
                         ({"lookahead_ms": -5}, "lookahead_ms"), ({"blinks": True}, "blinks"),
                         ({"context_phones": "some"}, "context_phones"),
                         ({"context_phones": 9}, "context_phones"),
                         ({"final_ahead": 2}, "final_ahead")):
        with connect(ws_url(server)) as ws:
            ws.send(json.dumps({"type": "start"} | start))
            err = json.loads(ws.recv(timeout=10))
            assert err["type"] == "error" and field in err["error"]["message"], err
    with connect(ws_url(server)) as ws:                # message size limit
        ws.send(json.dumps({"type": "start", "model": "grid-s1-arkit"}))
        ws.send(json.dumps({"type": "text", "text": "a" * 5000}))
        err = json.loads(ws.recv(timeout=10))
    assert err["error"]["limit"] == "max_stream_message_bytes"
    with connect(ws_url(server)) as ws:                # over 4x the limit: never read whole
        ws.send(json.dumps({"type": "start", "model": "grid-s1-arkit"}))
        ws.send(json.dumps({"type": "text", "text": "a" * 5 * 4096}))
        with pytest.raises(websockets.ConnectionClosed) as closed:
            ws.recv(timeout=10)
    assert closed.value.rcvd.code == 1009              # the protocol's "message too big"
    with connect(ws_url(server)) as ws:                # the stream's duration (20 s here)
        ws.send(json.dumps({"type": "start", "model": "grid-s1-arkit"}))
        ws.send(json.dumps(chunks([("AA", 0.0, 12.0)], 1)[0]))
        ws.send(json.dumps(chunks([("M", 12.0, 21.0)], 1)[0]))
        msgs = until_closed(ws)
    assert msgs[-1]["error"]["limit"] == "max_duration_s"
    with connect(ws_url(server)) as ws:                # idle timeout (1.5 s here)
        ws.send(json.dumps({"type": "start", "model": "grid-s1-arkit"}))
        err = json.loads(ws.recv(timeout=10))
    assert err["error"]["limit"] == "stream_idle_timeout_s"


def until_closed(ws) -> list[dict]:
    out = []
    try:
        while True:
            out.append(json.loads(ws.recv(timeout=10)))
    except websockets.ConnectionClosed:
        return out


def metric(stack: Stack, name: str, key: str | None = None) -> dict[str, float]:
    with stack.client() as c:
        r = c.get("/metrics", headers={"X-API-Key": key} if key else {})
    assert r.status_code == 200, r.text
    text = r.text
    out = {}
    for line in text.splitlines():
        if line.startswith(name):
            key, value = line.rsplit(" ", 1)
            out[key] = float(value)
    return out


def test_disconnect_mid_stream_frees_the_stream(server):
    before = metric(server, "animeme_streams_total").get(
        'animeme_streams_total{outcome="disconnected"}', 0.0)
    with connect(ws_url(server)) as ws:
        ws.send(json.dumps({"type": "start", "model": "grid-s1-arkit"}))
        ws.send(json.dumps(chunks(PHONES, 4)[0]))
        assert json.loads(ws.recv(timeout=10))["type"] == "frames"   # frames are flowing
        ws.socket.shutdown(socket.SHUT_RDWR)         # gone without a closing handshake
    for _ in range(50):
        m = metric(server, "animeme_streams")
        if m.get('animeme_streams_total{outcome="disconnected"}', 0.0) > before:
            break
        time.sleep(0.1)
    assert m['animeme_streams_total{outcome="disconnected"}'] == before + 1
    assert m["animeme_streams_open"] == 0


def test_same_auth_as_synthesize(tmp_path, builtin_dir):
    d = tmp_path / "var"
    d.mkdir()
    stack = Stack(d, builtin_dir, None, ANIMEME_API_KEYS="k1:synthesize")
    stack.start_server("--workers", "0")
    try:
        cases = (({}, {}, "missing API key"),                            # no key anywhere
                 ({"X-API-Key": "nope"}, None, "unknown"),               # refused at once
                 ({}, {"api_key": "nope"}, "unknown"))                   # refused at `start`
        for headers, start, status in cases:
            with connect(ws_url(stack), additional_headers=headers) as ws:
                if start is not None:
                    ws.send(json.dumps({"type": "start", "model": "grid-s1-arkit"} | start))
                err = json.loads(ws.recv(timeout=10))
                with pytest.raises(websockets.ConnectionClosed) as closed:
                    ws.recv(timeout=10)
            assert err["error"]["type"] == "AuthError" and status in err["error"]["message"]
            assert closed.value.rcvd.code == 1008
        msgs, _ = run_stream_with(stack, {"Authorization": "Bearer k1"})
        assert msgs[-1]["type"] == "done"
        msgs, _ = run_stream_with(stack, {}, api_key="k1")      # a browser's way: in `start`
        assert msgs[-1]["type"] == "done" and msgs[0]["type"] == "frames"
    finally:
        stack.stop()


def run_stream_with(stack: Stack, headers: dict, **start) -> tuple[list[dict], int]:
    with connect(ws_url(stack), additional_headers=headers) as ws:
        ws.send(json.dumps({"type": "start", "model": "grid-s1-arkit"} | start))
        ws.send(json.dumps(chunks(PHONES, 10)[0]))
        ws.send(json.dumps({"type": "end"}))
        return [json.loads(m) for m in ws], 0
