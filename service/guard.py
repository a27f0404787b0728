"""Host allow-list and Origin check: what keeps web pages from driving the service.

A browser sends a form POST or a DELETE from any page without asking (no CORS preflight
for a form), and DNS rebinding lets a foreign page reach a server on localhost under the
attacker's own host name. So, in open mode as with keys:

- every request's ``Host`` (port left out) must be one of ``Settings.hosts`` (400 otherwise:
  a rebound name never matches the loopback names);
- a state-changing request (POST, PUT, PATCH, DELETE) that carries ``Origin`` must come
  from the service's own origin (the Origin's host:port is the request's Host, its scheme
  the request's: uvicorn's ``--proxy-headers`` behind a TLS proxy) or from one
  of ``allowed_origins`` (403 otherwise; ``Origin: null`` too). Without ``Origin``, a
  ``Sec-Fetch-Site: cross-site`` is refused as well. curl and backends send neither header
  and are not affected; the demo page is same-origin.
"""

from __future__ import annotations

import json
from urllib.parse import urlsplit

from starlette.types import ASGIApp, Receive, Scope, Send

from service.errors import AuthError, error_body

UNSAFE_METHODS = frozenset({"POST", "PUT", "PATCH", "DELETE"})


def host_name(host: str) -> str:
    """``Host`` header -> lower-case name without the port (``[::1]:8000`` -> ``::1``)."""
    host = host.strip().lower()
    if host.startswith("["):
        return host[1:].split("]", 1)[0]
    return host.rsplit(":", 1)[0] if host.count(":") == 1 else host


# the scheme of the page that opens a connection of this scheme (a WebSocket's page is http(s))
_PAGE_SCHEME = {"http": "http", "https": "https", "ws": "http", "wss": "https"}


class HostOriginMiddleware:
    """Refuses foreign ``Host`` names (400) and cross-origin state changes (403)."""

    def __init__(self, app: ASGIApp, hosts: frozenset[str], origins: list[str]) -> None:
        self.app = app
        self.hosts = hosts
        self.origins = frozenset(o.rstrip("/").lower() for o in origins)

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] not in ("http", "websocket"):
            await self.app(scope, receive, send)
            return
        headers = {k.decode("latin-1"): v.decode("latin-1") for k, v in scope["headers"]}
        host = headers.get("host", "")
        ws = scope["type"] == "websocket"   # a browser opens one from any page: check Origin
        why = self._host_problem(host) or (
            self._origin_problem(headers, host, _PAGE_SCHEME.get(scope.get("scheme", "http"), "http"))
            if ws or scope["method"] in UNSAFE_METHODS else None)
        if why is None:
            await self.app(scope, receive, send)
            return
        if ws:                               # refuse the handshake (HTTP 403 to the client)
            await send({"type": "websocket.close", "code": 1008})
            return
        status, exc = why
        body = json.dumps(error_body(exc)).encode()
        await send({"type": "http.response.start", "status": status,
                    "headers": [(b"content-type", b"application/json"),
                                (b"content-length", str(len(body)).encode())]})
        await send({"type": "http.response.body", "body": body})

    def _host_problem(self, host: str) -> tuple[int, Exception] | None:
        if "*" in self.hosts or host_name(host) in self.hosts:
            return None
        return 400, HostNotAllowed(f"the Host header {host[:100]!r} is not served here "
                                   "(setting `allowed_hosts`)", 400)

    def _origin_problem(self, headers: dict[str, str], host: str,
                        scheme: str) -> tuple[int, Exception] | None:
        origin = headers.get("origin")
        if origin is None:
            if headers.get("sec-fetch-site", "").lower() == "cross-site":
                return 403, OriginNotAllowed("a cross-site browser request may not change "
                                             "state here (setting `allowed_origins`)", 403)
            return None
        o = origin.strip().rstrip("/").lower()
        parts = urlsplit(o)   # same origin: scheme, host and port (an http page is not https)
        if o in self.origins or (o != "null" and parts.netloc == host.strip().lower()
                                 and parts.scheme == scheme.lower()):
            return None
        return 403, OriginNotAllowed(f"requests from the origin {origin[:100]!r} may not change "
                                     "state here (setting `allowed_origins`)", 403)


class HostNotAllowed(AuthError):
    """The request's Host is not in the allow-list (400)."""


class OriginNotAllowed(AuthError):
    """A browser page of another origin tried a state-changing request (403)."""
