"""GET /v1/speech (issue 24): the speech of a text as its own resource, equal to the audio the
text path times its phones with; and the GLB reply carries the phones, so a player needs no
curves reply for its labels."""

from __future__ import annotations

import base64
import json
import struct

import pytest
from fastapi.testclient import TestClient

from animeme_audio.decode import decode_audio
from animeme_formats import espeak

TEXT = "Don't be afraid, the bear is friendly."
pytestmark = pytest.mark.skipif(not espeak.available(), reason="eSpeak NG is not installed")


def _glb_json(body: bytes) -> dict:
    assert body[:4] == b"glTF"
    length, kind = struct.unpack_from("<I4s", body, 12)
    assert kind == b"JSON"
    return json.loads(body[20:20 + length])


def test_speech_is_the_audio_the_text_path_timed(client: TestClient) -> None:
    curves = client.post("/v1/synthesize", json={"text": TEXT}).json()
    r = client.get("/v1/speech", params={"text": TEXT})
    assert r.status_code == 200 and r.headers["content-type"] == "audio/wav"
    assert r.headers["x-animeme-text-path"] == "espeak-ng"
    assert r.content == base64.b64decode(curves["audio"]["base64"])
    speech_s = len(decode_audio(r.content)) / 16000
    assert speech_s == pytest.approx(curves["duration"], abs=0.03)


def test_opus_is_small_and_as_long(client: TestClient) -> None:
    wav = client.get("/v1/speech", params={"text": TEXT}).content
    r = client.get("/v1/speech", params={"text": TEXT, "format": "opus"})
    assert r.status_code == 200 and r.headers["content-type"] == "audio/ogg"
    assert r.content[:4] == b"OggS" and b"OpusHead" in r.content[:64]
    assert len(r.content) < 0.15 * len(wav)
    assert len(decode_audio(r.content)) == pytest.approx(len(decode_audio(wav)), abs=16 * 25)


@pytest.mark.parametrize("params,field", [({"text": TEXT, "format": "mp4"}, "format"),
                                          ({"text": TEXT, "engine": "cmudict"}, "engine"),
                                          ({"text": TEXT, "voice": "../x"}, "voice"),
                                          ({}, "text")])
def test_bad_query_is_a_422_naming_the_field(client: TestClient, params: dict, field: str) -> None:
    r = client.get("/v1/speech", params=params)
    assert r.status_code == 422 and field in r.text, r.text


def test_glb_reply_carries_the_phones_and_the_text_path(client: TestClient) -> None:
    curves = client.post("/v1/synthesize", json={"text": TEXT}).json()
    glb = client.post("/v1/synthesize", json={"text": TEXT, "output": "glb"})
    extras = _glb_json(glb.content)["asset"]["extras"]
    assert extras["phonemes"] == curves["phonemes"]
    assert extras["text_path"] == "espeak-ng" and "audio" not in extras


def test_five_thousand_digits_are_refused_before_any_tts(client: TestClient) -> None:
    """The API fuzz test's find: 4,999 zeros were a 500 (int() of 4,300+ digits); now they
    are read digit by digit, and refused by the duration bound first."""
    for r in (client.get("/v1/speech", params={"text": "0" * 4999}),
              client.post("/v1/synthesize", json={"text": "0" * 4999})):
        assert r.status_code == 422 and "max_duration_s" in r.text, r.text
