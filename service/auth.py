"""API keys with scopes (``synthesize``, ``admin``; admin includes synthesize).

Keys come from ``ANIMEME_API_KEYS``; a request sends ``Authorization: Bearer KEY`` or
``X-API-Key: KEY``. With no keys configured the service is open, and ``animeme serve``
binds to localhost only.
"""

from __future__ import annotations

import hmac
from typing import Annotated

from fastapi import Depends, Request, Security
from fastapi.security import APIKeyHeader, HTTPAuthorizationCredentials, HTTPBearer

from service.errors import AuthError

api_key_header = APIKeyHeader(name="X-API-Key", auto_error=False)
bearer = HTTPBearer(auto_error=False)


def _lookup(keys: dict[str, list[str]], given: str) -> list[str] | None:
    found = None
    for key, scopes in keys.items():  # compare every key in constant time
        if hmac.compare_digest(key.encode(), given.encode()):
            found = scopes
    return found


def require(scope: str):
    """A dependency that admits a request whose key has ``scope`` (or ``admin``)."""

    async def check(
        request: Request,
        key: Annotated[str | None, Security(api_key_header)] = None,
        cred: Annotated[HTTPAuthorizationCredentials | None, Security(bearer)] = None,
    ) -> str:
        settings = request.app.state.runtime.settings
        if settings.open_mode:
            return "open"
        given = key or (cred.credentials if cred is not None else None)
        if not given:
            raise AuthError("missing API key: send `Authorization: Bearer KEY` or "
                            "`X-API-Key: KEY`", 401)
        scopes = _lookup(settings.api_keys, given)
        if scopes is None:
            raise AuthError("unknown API key", 401)
        if scope not in scopes and "admin" not in scopes:
            raise AuthError(f"this API key lacks the `{scope}` scope (it has: "
                            f"{', '.join(scopes) or 'none'})", 403)
        return scope

    return check


SynthesizeScope = Annotated[str, Depends(require("synthesize"))]
AdminScope = Annotated[str, Depends(require("admin"))]
