"""The committed openapi/openapi.json is the app's schema (regenerate with
``python -m service.openapi > openapi/openapi.json``)."""

from __future__ import annotations

import json
from pathlib import Path

from service.openapi import dumps, schema

COMMITTED = Path(__file__).resolve().parents[2] / "openapi" / "openapi.json"


def test_committed_openapi_matches_the_app() -> None:
    committed = json.loads(COMMITTED.read_text())
    current = json.loads(dumps(schema()))
    assert committed == current, (
        "openapi/openapi.json differs from the app's schema; regenerate it with "
        "`python -m service.openapi > openapi/openapi.json` and review the diff")


def test_schema_names_every_route() -> None:
    paths = schema()["paths"]
    assert {"/v1/synthesize", "/v1/jobs/{job_id}", "/v1/jobs/{job_id}/result", "/v1/models",
            "/v1/models/{ref}", "/v1/models/{name}/{version}", "/healthz", "/readyz",
            "/metrics"} <= set(paths)
    assert set(paths["/v1/models"]) == {"get", "post"}


def test_output_formats_are_the_renderers() -> None:
    from typing import get_args

    from animeme_formats.outputs import OUTPUT_FORMATS
    from service.schemas import Output

    assert get_args(Output) == OUTPUT_FORMATS


def test_frame_forms_are_the_renderers(client) -> None:
    from typing import get_args

    from animeme_formats.outputs import FRAME_FORMS
    from service.schemas import Frames

    assert get_args(Frames) == FRAME_FORMS
    r = client.post("/v1/synthesize", json={"phonemes": [{"phoneme": "AA", "start": 0.0,
                                                          "end": 0.2}], "frames": "f32"})
    assert r.status_code == 422 and "frames" in r.text and "basis" in r.text


def test_schema_states_the_rules_clients_hit() -> None:
    """The phonemes-text-or-audio rule, a non-empty `name`, the 400 for an unparseable upload
    body, and the backpressure answers are in the document, not only in the code."""
    doc = schema()
    req = doc["components"]["schemas"]["SynthesisRequest"]
    assert req["oneOf"] == [{"required": ["phonemes"]}, {"required": ["text"]},
                            {"required": ["audio"]}]
    assert "exactly one of `phonemes`, `text` or `audio`" in req["description"]
    upload = doc["paths"]["/v1/models"]["post"]
    ref = upload["requestBody"]["content"]["multipart/form-data"]["schema"]["$ref"]
    body = doc["components"]["schemas"][ref.rsplit("/", 1)[1]]
    assert "name" in body["required"] and body["properties"]["name"]["minLength"] == 1
    assert body["properties"]["name"]["pattern"].startswith("^[A-Za-z0-9]")
    assert {"400", "413", "415", "422", "503"} <= set(upload["responses"])
    assert "parsed" in upload["responses"]["400"]["description"]
    synth = doc["paths"]["/v1/synthesize"]["post"]["responses"]
    assert "not JSON" in synth["422"]["description"] and "429" in synth


def test_an_unparseable_upload_body_is_400_as_documented(client) -> None:
    r = client.post("/v1/models", content=b"garbage",
                    headers={"content-type": "multipart/form-data"})
    assert r.status_code == 400 and r.json()["error"]["message"]
    r = client.post("/v1/models", data={"name": ""}, files={"file": ("a.zip", b"PK")})
    assert r.status_code == 422 and "`name`" in r.json()["error"]["message"]
