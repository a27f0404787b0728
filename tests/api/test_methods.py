"""Issue 26 item 8: ``OPTIONS`` and a wrong method on an API path answer with the methods the
API description (the committed openapi/openapi.json) gives that path, not the demo page's
static files' ``GET, HEAD``."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

DOC = json.loads((Path(__file__).resolve().parents[2] / "openapi" / "openapi.json").read_text())
PATHS = {p: sorted(m.upper() for m in ops if m in ("get", "post", "put", "delete", "patch"))
         for p, ops in DOC["paths"].items()}


def _concrete(template: str) -> str:
    return re.sub(r"\{[^}]+\}", "x1", template)


@pytest.mark.parametrize("template", sorted(PATHS))
def test_options_allow_is_the_described_methods(client: TestClient, template: str) -> None:
    r = client.options(_concrete(template))
    assert r.status_code == 204, r.text
    assert [m.strip() for m in r.headers["allow"].split(",")] == PATHS[template]


@pytest.mark.parametrize("template", sorted(PATHS))
def test_a_wrong_method_is_405_naming_the_allowed(client: TestClient, template: str) -> None:
    wrong = next(m for m in ("PUT", "PATCH") if m not in PATHS[template])
    r = client.request(wrong, _concrete(template))
    assert r.status_code == 405, r.text
    assert [m.strip() for m in r.headers["allow"].split(",")] == PATHS[template]
    err = r.json()["error"]
    assert err["type"] == "MethodNotAllowed"
    assert all(m in err["message"] for m in PATHS[template]) and wrong in err["message"]


def test_described_methods_still_reach_their_routes(client: TestClient) -> None:
    assert client.get("/healthz").status_code == 200
    assert client.get("/v1/models").status_code == 200
    assert client.post("/v1/synthesize", json={"phonemes": []}).status_code == 422
    assert client.delete("/v1/models/nothing/v1").status_code == 404
