"""WS /v1/stream against a real ``animeme serve``: a client that does not read (back-pressure,
the send timeout) and the docs' Python client example, run as written."""

from __future__ import annotations

import json
import re
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from tests.e2e.conftest import Stack
from tests.e2e.test_stream_e2e import metric, ws_url

websockets = pytest.importorskip("websockets")
from websockets.sync.client import connect  # noqa: E402

pytestmark = pytest.mark.e2e

ROOT = Path(__file__).resolve().parents[2]
KEY = "stream-key"
SEND_TIMEOUT_S = 2.0


@pytest.fixture(scope="module")
def server(tmp_path_factory, builtin_dir):
    d = tmp_path_factory.mktemp("stream-client") / "var"
    d.mkdir()
    stack = Stack(d, builtin_dir, None, ANIMEME_API_KEYS=f"{KEY}:synthesize",
                  ANIMEME_STREAM_SEND_TIMEOUT_S=str(SEND_TIMEOUT_S),
                  ANIMEME_MAX_DURATION_S="7200", ANIMEME_MAX_PHONEMES="100000")
    stack.start_server("--workers", "0")
    yield stack
    stack.stop()


def rss_mb(pid: int) -> float:
    """Resident memory of ``pid`` and its children (MB, Linux /proc)."""
    kids = Path(f"/proc/{pid}/task/{pid}/children").read_text().split()
    total = 0.0
    for p in [pid, *map(int, kids)]:
        for line in Path(f"/proc/{p}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                total += int(line.split()[1]) / 1024
    return total


def chunk(i: int, seconds: float = 2.0) -> str:
    """``seconds`` of speech (0.1 s phones) starting at ``i * seconds``."""
    units = ["B", "AA", "M", "IY", "S", "T", "OW", "N"]
    t0 = i * seconds
    return json.dumps({"type": "phonemes", "phonemes": [
        {"phoneme": units[j % len(units)], "start": t0 + 0.1 * j, "end": t0 + 0.1 * (j + 1)}
        for j in range(int(seconds * 10))]})


class Unread:
    """A WebSocket client that never reads after the handshake: websockets' sans-I/O protocol
    on a plain socket with a small receive window (a real client library reads on its own)."""

    def __init__(self, stack: Stack, headers: dict) -> None:
        from websockets.client import ClientProtocol
        from websockets.uri import parse_uri

        self.sock = socket.socket()
        self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 8192)
        self.sock.connect(("127.0.0.1", stack.port))
        self.proto = ClientProtocol(parse_uri(ws_url(stack)))
        req = self.proto.connect()
        for k, v in headers.items():
            req.headers[k] = v
        self.proto.send_request(req)
        self.sock.sendall(b"".join(self.proto.data_to_send()))
        head = b""
        while b"\r\n\r\n" not in head:       # the handshake's answer, and nothing after it
            head += self.sock.recv(1)
        self.proto.receive_data(head)
        assert self.proto.handshake_exc is None, self.proto.handshake_exc

    def send(self, text: str) -> None:
        self.proto.send_text(text.encode())
        self.sock.sendall(b"".join(self.proto.data_to_send()))


def frames_sent(stack: Stack) -> float:
    return metric(stack, "animeme_stream_frames_total", KEY).get("animeme_stream_frames_total", 0)


def test_a_client_that_does_not_read_is_bounded_then_dropped(server):
    with connect(ws_url(server), additional_headers={"X-API-Key": KEY}) as ws:   # warm: the
        ws.send(json.dumps({"type": "start", "model": "grid-s1-arkit"}))        # model loads
        ws.send(chunk(0))
        ws.send(json.dumps({"type": "end"}))
        assert json.loads(list(ws)[-1])["type"] == "done"
    before, frames0 = metric(server, "animeme_streams", KEY), frames_sent(server)
    pid = server.server.pid
    rss0 = rss_mb(pid)
    n_chunks = 1800                            # an hour of speech: 216000 frames, ~64 MB
    client = Unread(server, {"X-API-Key": KEY})

    def pump() -> None:
        try:
            client.send(json.dumps({"type": "start", "model": "grid-s1-arkit", "fps": 60}))
            for i in range(n_chunks):
                client.send(chunk(i))
        except OSError:                        # the server dropped the stream
            pass

    th = threading.Thread(target=pump, daemon=True)
    th.start()
    samples, t0 = [], time.monotonic()         # (s, frames handed to the socket, RSS MB)
    outcome = 'animeme_streams_total{outcome="slow_reader"}'
    while time.monotonic() - t0 < 60:
        m = metric(server, "animeme_streams", KEY)
        if m.get(outcome, 0) > before.get(outcome, 0) and m["animeme_streams_open"] == 0:
            break
        samples.append((time.monotonic() - t0, frames_sent(server) - frames0, rss_mb(pid)))
        time.sleep(0.2)
    dropped_after = time.monotonic() - t0
    client.sock.close()
    th.join(10)
    frames, peak = samples[-1][1], max(r for _, _, r in samples)
    print(f"dropped after {dropped_after:.1f} s, {frames:g} frames handed to the socket, "
          f"server memory {rss0:.0f} -> {peak:.0f} MB at most")
    # dropped (close 1008 "slow reader") once no frame was read for stream_send_timeout_s
    assert m.get(outcome, 0) == before.get(outcome, 0) + 1 and m["animeme_streams_open"] == 0
    assert dropped_after < SEND_TIMEOUT_S + 15, dropped_after
    # before that the server paused: no frame left for a second while the stream was open,
    # with the input waiting (the hour is in the sockets' buffers: ~2.3 MB)
    assert any(s1[1] == s0[1] > 0 and s1[0] - s0[0] >= 1.0
               for s0 in samples for s1 in samples), samples
    # nothing piled up: what was handed to the socket is what the buffers hold, not the hour
    assert 0 < frames < 216000 / 2, frames
    assert peak - rss0 < 30, (rss0, peak)


def docs_example() -> str:
    """The Python client of docs/service.md ("Streaming"), as written there."""
    text = (ROOT / "docs" / "service.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text[text.index("## Streaming"):], re.S)
    assert blocks, "docs/service.md lost its streaming client example"
    return blocks[0]


def test_the_docs_python_client_runs(server, tmp_path):
    code = docs_example()
    assert "ws://127.0.0.1:8000/v1/stream" in code and '"KEY"' in code
    script = tmp_path / "client.py"
    script.write_text(code.replace("ws://127.0.0.1:8000", ws_url(server).rsplit("/v1", 1)[0])
                      .replace('"KEY"', repr(KEY)))
    run = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                         timeout=60)
    assert run.returncode == 0, run.stderr[-2000:]
    lines = run.stdout.splitlines()
    n = int(lines[-1].split(":")[1])
    assert lines[-1].startswith("done:") and n == 36        # ceil(0.6 s * 60)
    counts = [int(x.split()[1]) for x in lines[:-1]]        # "START N frames" per message
    assert sum(counts) == n and len(counts) >= 2            # more than one frames message
