"""HTTP answers for the animeme error hierarchy: one handler, the status read from the class.

Every ``AnimemeError`` carries its ``status_code`` (a subclass inherits its parent's; a
``LimitExceeded`` or ``AuthError`` instance may set its own). Every error body is
``{"error": {"type": ..., "message": ...}}`` plus the error's ``details()`` (``limit`` for a
limit violation, ``job`` for a job without a result).
"""

from __future__ import annotations

import re
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

# LimitExceeded is defined beside the method's errors (a queued text job raises it in the
# worker) and re-exported here, where the routes import it from
from animeme.errors import AnimemeError, InvalidInput, LimitExceeded, redact_paths  # noqa: F401


class UnsupportedMedia(InvalidInput):
    """An upload is not one of the accepted archive types."""

    status_code = 415


class JobNotReady(AnimemeError):
    """The job has no result (yet, or ever: it failed); ``job`` is its status document."""

    status_code = 409

    def __init__(self, message: str, job: dict[str, Any] | None = None) -> None:
        super().__init__(message)
        self.job = job

    def details(self) -> dict:
        return {} if self.job is None else {"job": self.job}


class AuthError(AnimemeError):
    """No or unknown API key (401), or a key without the needed scope (403)."""

    def __init__(self, message: str, status_code: int = 401) -> None:
        super().__init__(message)
        self.status_code = status_code


ECHO_CHARS = 200      # longest run of a client's value an error message repeats
MESSAGE_CHARS = 2000  # longest error message


def cut(text: str, limit: int = ECHO_CHARS) -> str:
    """``text`` up to ``limit`` characters, saying how long it was when cut."""
    return text if len(text) <= limit else f"{text[:limit]}... ({len(text)} characters)"


def cut_echoes(message: str) -> str:
    """A message with every quoted run or unbroken word over ``ECHO_CHARS`` cut (they echo
    what a client sent: a 3.9 MB `model` made a 7.8 MB reply), at most ``MESSAGE_CHARS``."""
    if len(message) <= ECHO_CHARS:
        return message
    message = _LONG_RUN.sub(lambda m: cut(m.group(0)), message)
    return cut(message, MESSAGE_CHARS)


_LONG_RUN = re.compile("'[^']{%d,}'|\"[^\"]{%d,}\"|\\S{%d,}" % ((ECHO_CHARS + 1,) * 3))


def error_body(exc: Exception, **extra: Any) -> dict[str, Any]:
    return {"error": {"type": type(exc).__name__, "message": cut_echoes(str(exc)), **extra}}


async def _animeme(request: Request, exc: AnimemeError) -> JSONResponse:
    """Every AnimemeError: the status its class (or instance) carries, one body shape."""
    code = exc.status_code
    headers = {"WWW-Authenticate": "Bearer"} if code == 401 else {}
    if getattr(exc, "retry_after", None) is not None:  # backpressure, StoreUnavailable (503)
        headers["Retry-After"] = str(exc.retry_after)
    body = error_body(exc, **exc.details())
    body["error"]["message"] = redact_paths(body["error"]["message"],
                                            _server_dirs(request.app.state.runtime.settings))
    return JSONResponse(body, status_code=code, headers=headers)


def _server_dirs(settings: Any) -> dict[str, str]:
    """The directories no error message shows (a backstop: messages are written without)."""
    dirs = {str(settings.models_path / ".uploads"): "<upload>",
            str(settings.models_path): "<models>", str(settings.data_dir): "<data>"}
    if settings.builtin_model_dir is not None:
        dirs[str(settings.builtin_model_dir)] = "<builtin>"
    return dirs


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
        shown = "" if isinstance(value, (dict, list)) or value is None else \
            f" (got {cut(repr(value))})"
        msgs.append(f"`{where}`: {cut(str(e.get('msg')))}{shown}")
    body = {"error": {"type": "InvalidInput", "message": cut("; ".join(msgs), MESSAGE_CHARS),
                      "fields": [{"field": _loc(tuple(e.get("loc", ()))), "message": e.get("msg"),
                                  "value": _echo(e.get("input"))} for e in errors[:10]]}}
    try:
        return JSONResponse(body, status_code=422)
    except (TypeError, ValueError):  # a non-JSON input value: drop the echoes
        for f in body["error"]["fields"]:
            f["value"] = None
        return JSONResponse(body, status_code=422)


def _echo(value: Any) -> Any:
    """A field's value as an error repeats it: short scalars as sent, a long string cut,
    bytes and containers (which can be any size) not at all."""
    if isinstance(value, str):
        return cut(value)
    return value if isinstance(value, (int, float, bool)) or value is None else None


async def _http(request: Request, exc: StarletteHTTPException) -> JSONResponse:
    return JSONResponse({"error": {"type": "HTTPError", "message": str(exc.detail)}},
                        status_code=exc.status_code, headers=getattr(exc, "headers", None))


def install(app: FastAPI) -> None:
    """Register the handlers on ``app``."""
    app.add_exception_handler(AnimemeError, _animeme)  # type: ignore[arg-type]
    app.add_exception_handler(RequestValidationError, _validation)  # type: ignore[arg-type]
    app.add_exception_handler(StarletteHTTPException, _http)  # type: ignore[arg-type]
