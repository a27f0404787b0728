"""The methods of each API path, as the API description gives them.

The demo page is mounted at ``/`` and its static files would answer every request no API
route takes in full, so an ``OPTIONS`` or a wrong method on an API path got the static
files' ``405`` with ``Allow: GET, HEAD`` (also on ``/v1/synthesize``, which takes only
POST). Here, on a path of a route in the API description: ``OPTIONS`` answers ``204`` with
``Allow`` listing the methods the description has for that path, and a method the path does
not take answers ``405`` with the same ``Allow`` and the error body naming them.
"""

from __future__ import annotations

import json
import re
from typing import Callable

from starlette.types import ASGIApp, Receive, Scope, Send

from service.errors import AnimemeError, error_body


HTTP_METHODS = frozenset({"GET", "PUT", "POST", "DELETE", "OPTIONS", "HEAD", "PATCH", "TRACE"})


class MethodNotAllowed(AnimemeError):
    """A method the path does not take (405; ``Allow`` names those it does)."""

    status_code = 405


def described_methods(paths: dict[str, dict]) -> list[tuple[re.Pattern, list[str]]]:
    """(path pattern, its methods sorted) for each path of an OpenAPI ``paths`` object."""
    out = []
    for template, ops in paths.items():
        pattern = re.escape(template)
        pattern = re.sub(r"\\\{[^/]+?\\\}", "[^/]+", pattern)
        out.append((re.compile(f"^{pattern}$"),
                    sorted(m.upper() for m in ops if m.upper() in HTTP_METHODS)))
    return out


class MethodsMiddleware:
    def __init__(self, app: ASGIApp, description: Callable[[], dict]) -> None:
        self.app, self.description = app, description
        self._paths: list[tuple[re.Pattern, list[str]]] | None = None

    def _allowed(self, path: str) -> list[str] | None:
        if self._paths is None:  # the app's description is complete once it serves
            self._paths = described_methods(self.description()["paths"])
        return next((methods for rx, methods in self._paths if rx.match(path)), None)

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        allowed = self._allowed(scope["path"]) if scope["type"] == "http" else None
        if allowed is None or scope["method"] in allowed:
            await self.app(scope, receive, send)
            return
        allow = ("Allow", ", ".join(allowed))
        if scope["method"] == "OPTIONS":
            await _send(send, 204, b"", [allow])
            return
        err = MethodNotAllowed(f"`{scope['method'][:20]}` is not allowed on {scope['path'][:200]}; "
                               f"allowed: {', '.join(allowed)}")
        await _send(send, 405, json.dumps(error_body(err)).encode(),
                    [allow, ("Content-Type", "application/json")])


async def _send(send: Send, status: int, body: bytes, headers: list[tuple[str, str]]) -> None:
    raw = [(k.lower().encode(), v.encode()) for k, v in headers]
    raw.append((b"content-length", str(len(body)).encode()))
    await send({"type": "http.response.start", "status": status, "headers": raw})
    await send({"type": "http.response.body", "body": body})
