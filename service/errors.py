"""HTTP mapping of the animeme error hierarchy (the only place that knows status codes).

Handlers are registered per class and Starlette looks them up along the class hierarchy,
so a subclass without its own entry gets its parent's status. Every error body is
``{"error": {"type": ..., "message": ...}}`` plus ``limit`` for a limit violation.
"""

from __future__ import annotations

from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from animeme.errors import (
    AnimemeError,
    InvalidInput,
    JobNotFound,
    ModelFormatError,
    ModelNotFound,
    SolverError,
)
from model_store.registry import ModelInUse


class LimitExceeded(InvalidInput):
    """A request goes past a configured limit; ``limit`` names the setting."""

    status_code = 422

    def __init__(self, limit: str, message: str, status_code: int | None = None) -> None:
        super().__init__(message)
        self.limit = limit
        if status_code is not None:
            self.status_code = status_code


class UnsupportedMedia(InvalidInput):
    """An upload is not one of the accepted archive types."""


class JobNotReady(AnimemeError):
    """The job has no result (yet, or ever: it failed)."""


class AuthError(AnimemeError):
    """No or unknown API key (401), or a key without the needed scope (403)."""

    def __init__(self, message: str, status_code: int = 401) -> None:
        super().__init__(message)
        self.status_code = status_code


STATUS: dict[type[Exception], int] = {
    AnimemeError: 500,
    InvalidInput: 422,
    UnsupportedMedia: 415,
    ModelNotFound: 404,
    JobNotFound: 404,
    JobNotReady: 409,
    ModelInUse: 409,
    ModelFormatError: 500,
    SolverError: 500,
}


def error_body(exc: Exception, **extra: Any) -> dict[str, Any]:
    return {"error": {"type": type(exc).__name__, "message": str(exc), **extra}}


def _handler(status: int):
    async def handle(request: Request, exc: Exception) -> JSONResponse:
        extra: dict[str, Any] = {}
        code = status
        if isinstance(exc, LimitExceeded):
            extra["limit"] = exc.limit
            code = exc.status_code
        if isinstance(exc, AuthError):
            code = exc.status_code
        if isinstance(exc, JobNotReady) and getattr(exc, "job", None) is not None:
            extra["job"] = exc.job  # type: ignore[attr-defined]
        headers = {"WWW-Authenticate": "Bearer"} if code == 401 else None
        return JSONResponse(error_body(exc, **extra), status_code=code, headers=headers)

    return handle


def _loc(loc: tuple) -> str:
    parts = [str(p) for p in loc if p not in ("body", "query", "path", "form")]
    out = ""
    for p in parts:
        out += f"[{p}]" if p.isdigit() else (f".{p}" if out else p)
    return out or "body"


async def _validation(request: Request, exc: RequestValidationError) -> JSONResponse:
    errors = exc.errors()
    msgs = []
    for e in errors[:10]:
        where = _loc(tuple(e.get("loc", ())))
        value = e.get("input")
        shown = "" if isinstance(value, (dict, list)) or value is None else f" (got {value!r})"
        msgs.append(f"`{where}`: {e.get('msg')}{shown}")
    body = {"error": {"type": "InvalidInput", "message": "; ".join(msgs),
                      "fields": [{"field": _loc(tuple(e.get("loc", ()))), "message": e.get("msg"),
                                  "value": e.get("input") if not isinstance(e.get("input"), bytes)
                                  else None} for e in errors[:10]]}}
    try:
        return JSONResponse(body, status_code=422)
    except (TypeError, ValueError):  # a non-JSON input value: drop the echoes
        for f in body["error"]["fields"]:
            f["value"] = None
        return JSONResponse(body, status_code=422)


async def _http(request: Request, exc: StarletteHTTPException) -> JSONResponse:
    return JSONResponse({"error": {"type": "HTTPError", "message": str(exc.detail)}},
                        status_code=exc.status_code, headers=getattr(exc, "headers", None))


def install(app: FastAPI) -> None:
    """Register the handlers on ``app``."""
    for cls, status in STATUS.items():
        app.add_exception_handler(cls, _handler(status))
    app.add_exception_handler(AuthError, _handler(401))
    app.add_exception_handler(LimitExceeded, _handler(422))
    app.add_exception_handler(RequestValidationError, _validation)  # type: ignore[arg-type]
    app.add_exception_handler(StarletteHTTPException, _http)  # type: ignore[arg-type]
