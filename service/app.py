"""``create_app(settings)``: the FastAPI application, assembled in one place."""

from __future__ import annotations

import contextlib
import gc
import os
from pathlib import Path
from typing import AsyncIterator

from fastapi import FastAPI
from fastapi.staticfiles import StaticFiles
from starlette.middleware.gzip import GZipMiddleware

import animeme
from service import errors
from service.guard import HostOriginMiddleware
from service.lifecycle import SERVE_PID_ENV, die_with_parent
from service.metrics import MetricsMiddleware
from service.methods import MethodsMiddleware
from service.routers import batch, health, jobs, models, speech, stream, synthesize
from service.runtime import Runtime
from service.settings import Settings, get_settings
from service.uploads import BodyLimitMiddleware
from worker import malloc, memtrace

STATIC_DIR = Path(__file__).resolve().parent / "static"
# gzip for a client that sends `Accept-Encoding: gzip` (docs/service.md). Replies at level 1:
# a curves reply is made per request and level 6 costs 4.5x the CPU for 11 % fewer bytes (a
# 22 MB points reply: 0.9 s -> 11.1 MB, against 4.0 s -> 9.8 MB); the demo's files at level 6,
# once per client (app.js 924 kB -> 245 kB in 60 ms). Zip, audio and images stay as they are.
GZIP_REPLY_LEVEL = 1
GZIP_STATIC_LEVEL = 6
GZIP_MIN_BYTES = 1024

DESCRIPTION = """Data-faithful 3D lip-sync (Kim & Ko 2007): timed phonemes in, blendshape or
landmark curves out. Authenticate with `Authorization: Bearer KEY` or `X-API-Key: KEY`
(scopes `synthesize`, `admin`) unless the server runs open on localhost."""


def create_app(settings: Settings | None = None, *, inprocess_workers: int = 0) -> FastAPI:
    """The app for ``settings`` (default: from the environment).

    ``inprocess_workers`` > 0 runs that many job threads inside this process (tests, or a
    single-process deployment); otherwise queued jobs need ``animeme worker`` processes
    (``animeme serve`` starts them on the embedded backend).
    """
    settings = settings or get_settings()
    runtime = Runtime(settings, inprocess_workers=inprocess_workers)

    @contextlib.asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        runtime.start()
        try:
            yield
        finally:
            runtime.stop()

    app = FastAPI(title="animeme", version=animeme.__version__, description=DESCRIPTION,
                  lifespan=lifespan)
    app.state.runtime = runtime
    errors.install(app)
    for r in (synthesize.router, speech.router, batch.router, jobs.router, models.router,
              health.router, stream.router):
        app.include_router(r)
    app.add_middleware(BodyLimitMiddleware, limits={
        "/v1/models": ("max_upload_bytes", settings.max_upload_bytes),
        "/v1/synthesize": ("max_request_bytes", settings.max_request_bytes),
        "/v1/synthesize/batch": ("max_batch_bytes", settings.max_batch_bytes)},
        multipart={"/v1/synthesize": ("max_audio_bytes", settings.max_audio_bytes + 2**20)})
    app.add_middleware(MethodsMiddleware, description=app.openapi)
    app.add_middleware(HostOriginMiddleware, hosts=settings.hosts,
                       origins=settings.allowed_origins)
    app.add_middleware(GZipMiddleware, minimum_size=GZIP_MIN_BYTES,
                       compresslevel=GZIP_REPLY_LEVEL)
    app.add_middleware(MetricsMiddleware, metrics=runtime.metrics)
    if STATIC_DIR.is_dir():  # the demo page, when it is installed (the replies' gzip passes
        # a body that is already encoded through)
        static = StaticFiles(directory=STATIC_DIR, html=True)
        app.mount("/", GZipMiddleware(static, minimum_size=GZIP_MIN_BYTES,
                                      compresslevel=GZIP_STATIC_LEVEL), name="static")
    return app


def app_factory() -> FastAPI:
    """For ``uvicorn --factory service.app:app_factory`` (settings from the environment).

    Also tunes the garbage collector of the serving process: a curves reply allocates tens
    of thousands of floats, and CPython's default generation-0 threshold (700) then runs a
    collection several times per request; the objects are not cyclic, so a higher
    threshold loses nothing and removes most collection pauses from the latency tail.

    In one of several uvicorn worker processes (``animeme serve --api-workers N``) it ends the
    process with ``animeme serve`` (``SERVE_PID_ENV``), even when that is killed with SIGKILL.
    """
    serve_pid = os.environ.get(SERVE_PID_ENV)
    if serve_pid and os.getppid() == int(serve_pid):
        die_with_parent(int(serve_pid))
    malloc.tune()  # before the threads that allocate: few arenas, large blocks mmapped
    memtrace.start("api")  # debug only: ANIMEME_MEMTRACE_DIR
    app = create_app()
    gc.collect()
    gc.freeze()  # what was loaded at start (modules, the app) is never scanned again
    gc.set_threshold(100_000, 50, 50)
    return app
