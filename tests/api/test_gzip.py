"""gzip: JSON replies and the demo's files are compressed for a client that asks for it, and
only then; the compressed bytes are the plain body."""

from __future__ import annotations

import gzip

from fastapi.testclient import TestClient

from service.app import STATIC_DIR
from tests.api.conftest import phonemes

GZIP = {"accept-encoding": "gzip"}
PLAIN = {"accept-encoding": "identity"}


def _raw(client: TestClient, method: str, url: str, headers: dict, **kw) -> tuple[dict, bytes]:
    """(headers, body bytes as sent on the wire: not decoded by the client)."""
    with client.stream(method, url, headers=headers, **kw) as r:
        assert r.status_code == 200, r.read()
        return dict(r.headers), b"".join(r.iter_raw())


def test_json_reply_is_gzipped_when_asked(client: TestClient) -> None:
    req = {"json": {"phonemes": phonemes(0.9)}}
    h_plain, plain = _raw(client, "POST", "/v1/synthesize", PLAIN, **req)
    h_gz, packed = _raw(client, "POST", "/v1/synthesize", GZIP, **req)
    assert "content-encoding" not in h_plain and plain.startswith(b'{"model"')
    assert h_gz["content-encoding"] == "gzip" and "accept-encoding" in h_gz["vary"].lower()
    assert int(h_gz["content-length"]) == len(packed) < 0.6 * len(plain)
    assert gzip.decompress(packed) == plain


def test_no_accept_encoding_gets_plain_bytes(client: TestClient) -> None:
    """A client that sends no ``Accept-Encoding`` at all (httpx adds one unless removed)."""
    req = client.build_request("POST", "/v1/synthesize", json={"phonemes": phonemes(0.9)})
    del req.headers["accept-encoding"]
    r = client.send(req)
    assert r.status_code == 200 and "content-encoding" not in r.headers
    assert r.json()["model"] == "grid-s1-arkit@builtin"


def test_static_file_is_gzipped_when_asked(client: TestClient) -> None:
    h_gz, packed = _raw(client, "GET", "/app.js", GZIP)
    h_plain, plain = _raw(client, "GET", "/app.js", PLAIN)
    assert plain == (STATIC_DIR / "app.js").read_bytes()
    assert "content-encoding" not in h_plain
    assert h_gz["content-encoding"] == "gzip" and len(packed) < len(plain) / 2
    assert gzip.decompress(packed) == plain
