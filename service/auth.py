"""API keys with scopes: ``synthesize`` (synthesis, streaming, batches) and ``admin`` (model
uploads and deletes; sees every job and a version's build details). Neither includes the
other: a key that should do both has both (``KEY:synthesize+admin``). Reading jobs, models
and metrics takes either.

Keys come from ``ANIMEME_API_KEYS``; a request sends ``Authorization: Bearer KEY`` or
``X-API-Key: KEY``. With no keys configured the service is open, and ``animeme serve``
binds to localhost only.
"""

from __future__ import annotations

import hashlib
import hmac
from dataclasses import dataclass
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


@dataclass(frozen=True)
class Caller:
    """Who sent a request: ``owner`` identifies the key (a digest, never the key itself;
    ``"open"`` in open mode) and is stored with the jobs it makes; ``admin`` sees all."""

    owner: str
    admin: bool

    def may_see(self, owner: str | None) -> bool:
        return self.admin or (owner is not None and hmac.compare_digest(owner, self.owner))


OPEN = Caller("open", admin=True)


def key_owner(key: str) -> str:
    """The stored identity of an API key: 16 hex digits of its SHA-256."""
    return hashlib.sha256(key.encode()).hexdigest()[:16]


def require(*scopes: str):
    """A dependency that admits a request whose key has one of ``scopes`` and returns its
    ``Caller``."""

    async def check(
        request: Request,
        key: Annotated[str | None, Security(api_key_header)] = None,
        cred: Annotated[HTTPAuthorizationCredentials | None, Security(bearer)] = None,
    ) -> Caller:
        given = key or (cred.credentials if cred is not None else None)
        return admit(request.app.state.runtime.settings, given, *scopes)

    return check


def admit(settings, given: str | None, *scopes: str) -> Caller:
    """The ``Caller`` of key ``given`` if it has one of ``scopes``; AuthError (401/403)
    otherwise. Open mode admits everyone. (HTTP routes: ``require``; ``/v1/stream`` calls it
    with the key of its handshake's headers.)"""
    if settings.open_mode:
        return OPEN
    if not given:
        raise AuthError("missing API key: send `Authorization: Bearer KEY` or "
                        "`X-API-Key: KEY`", 401)
    has = _lookup(settings.api_keys, given)
    if has is None:
        raise AuthError("unknown API key", 401)
    if not set(scopes) & set(has):
        need = " or ".join(f"`{s}`" for s in scopes)
        hint = ("; `admin` does not include `synthesize`: a key for both has "
                "`synthesize+admin`" if "admin" in has else "")
        raise AuthError(f"this API key lacks the {need} scope (it has: "
                        f"{', '.join(has) or 'none'}){hint}", 403)
    return Caller(key_owner(given), admin="admin" in has)


async def optional_caller(
    request: Request,
    key: Annotated[str | None, Security(api_key_header)] = None,
    cred: Annotated[HTTPAuthorizationCredentials | None, Security(bearer)] = None,
) -> Caller | None:
    """The caller of a route anyone may call (``/readyz``): None without a known key."""
    settings = request.app.state.runtime.settings
    if settings.open_mode:
        return OPEN
    given = key or (cred.credentials if cred is not None else None)
    scopes = _lookup(settings.api_keys, given) if given else None
    return None if scopes is None else Caller(key_owner(given), admin="admin" in scopes)


SynthesizeScope = Annotated[Caller, Depends(require("synthesize"))]
ReadScope = Annotated[Caller, Depends(require("synthesize", "admin"))]  # jobs, models, metrics
AdminScope = Annotated[Caller, Depends(require("admin"))]
OptionalCaller = Annotated[Caller | None, Depends(optional_caller)]
