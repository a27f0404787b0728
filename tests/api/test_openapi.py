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
