"""/healthz (process up), /readyz (default model loaded, queue reachable), /metrics.

With API keys set, ``/readyz`` shows an anonymous (or non-admin) caller only ``ok`` or
``failed`` per check (the reasons may name internal addresses), and ``/metrics`` needs a key.
"""

from __future__ import annotations

from fastapi import APIRouter, Response
from fastapi.concurrency import run_in_threadpool
from fastapi.responses import JSONResponse
from prometheus_client import CONTENT_TYPE_LATEST

from service.auth import OptionalCaller, ReadScope
from service.runtime import RuntimeDep
from service.schemas import HealthResponse, ReadyResponse

router = APIRouter(tags=["health"])


@router.get("/healthz", response_model=HealthResponse)
async def healthz() -> HealthResponse:
    return HealthResponse(status="ok")


@router.get("/readyz", response_model=ReadyResponse, responses={503: {"model": ReadyResponse}})
async def readyz(rt: RuntimeDep, caller: OptionalCaller) -> JSONResponse:
    checks = await run_in_threadpool(rt.ready)
    ok = all(v.startswith("ok") for v in checks.values())
    if caller is None or not caller.admin:
        checks = {k: "ok" if v.startswith("ok") else "failed" for k, v in checks.items()}
    body = ReadyResponse(status="ready" if ok else "not ready", checks=checks)
    return JSONResponse(body.model_dump(), status_code=200 if ok else 503)


@router.get("/metrics", response_class=Response,
            responses={200: {"content": {"text/plain": {}}, "description": "Prometheus text"}})
async def metrics(rt: RuntimeDep, _: ReadScope) -> Response:
    body = await run_in_threadpool(rt.metrics.render)
    return Response(body, media_type=CONTENT_TYPE_LATEST)
