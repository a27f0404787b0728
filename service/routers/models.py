"""/v1/models: list versions, show one model, upload a corpus (-> build job), delete."""

from __future__ import annotations

import re
import shutil
import uuid
from pathlib import Path
from typing import Annotated

from fastapi import APIRouter, File, Form, UploadFile
from fastapi.concurrency import run_in_threadpool
from fastapi.responses import JSONResponse

from animeme.errors import InvalidInput
from model_store.registry import NAME_RE, ModelVersion, Registry, check_name
from service.auth import AdminScope, Caller, ReadScope
from service.backpressure import check_backlog
from service.errors import LimitExceeded
from service.routers.jobs import job_response
from service.runtime import RegistryDep, Runtime, RuntimeDep
from service.schemas import (
    MODEL_REF,
    DeletedResponse,
    ErrorResponse,
    JobStatusResponse,
    ModelListResponse,
    ModelResponse,
    ModelVersionResponse,
)
from model_store.capture.discovery import VIDEO_SUFFIXES
from service.uploads import ArchiveLimits, extract
from worker.jobs import JobKind
from worker.tasks import find_corpus_root

router = APIRouter(prefix="/v1/models", tags=["models"])
_META_FIELDS = {"created", "kind", "channels", "n_basis", "coverage", "evaluation"}
_ADMIN_META = {"job", "source"}  # the build job's id and the uploaded file's name


def version_response(v: ModelVersion, default: ModelVersion | None,
                     caller: Caller) -> ModelVersionResponse:
    meta = dict(v.meta)
    if not caller.admin:
        meta = {k: x for k, x in meta.items() if k not in _ADMIN_META}
    return ModelVersionResponse(
        name=v.name, version=v.version, ref=v.ref,
        default=default is not None and default.path == v.path, builtin=v.builtin,
        **{k: meta[k] for k in _META_FIELDS if meta.get(k) is not None},
        meta={k: x for k, x in meta.items() if k not in _META_FIELDS})


def _default(registry: Registry) -> ModelVersion | None:
    try:
        return registry.get("default")
    except Exception:
        return None


@router.get("", response_model=ModelListResponse)
async def list_models(registry: RegistryDep, caller: ReadScope) -> ModelListResponse:
    default = _default(registry)
    versions = await run_in_threadpool(registry.list)
    return ModelListResponse(default=default.ref if default else registry.default_ref(),
                             models=[version_response(v, default, caller) for v in versions])


@router.get("/{ref}", response_model=ModelResponse, responses={404: {"model": ErrorResponse}})
async def get_model(ref: str, registry: RegistryDep, caller: ReadScope) -> ModelResponse:
    """``name`` lists its versions; ``name@version`` (or ``default``) shows that one."""
    if not re.match(MODEL_REF, ref):
        raise InvalidInput(f"`model` {ref!r} is not a model reference (`name`, "
                           "`name@version` or `default`)")
    default = _default(registry)
    v = registry.get(ref, field="model", allow_paths=False)  # 404 listing what exists
    versions = registry.versions(v.name)
    if "@" in ref or ref == "default":
        versions = [x for x in versions if x.path == v.path]
    return ModelResponse(name=v.name, default=default.ref if default else "",
                         versions=[version_response(x, default, caller) for x in versions])


@router.delete("/{name}/{version}", response_model=DeletedResponse,
               responses={404: {"model": ErrorResponse}, 409: {"model": ErrorResponse}})
async def delete_model(name: str, version: str, registry: RegistryDep,
                       _: AdminScope) -> DeletedResponse:
    """Delete one version; refused (409) for a built-in model and for the default."""
    v = await run_in_threadpool(registry.delete, name, version)
    return DeletedResponse(deleted=v.ref)


def _stage(rt: Runtime, upload: UploadFile) -> tuple[str, Path]:
    s = rt.settings
    uploads = s.models_path / ".uploads"
    uploads.mkdir(parents=True, exist_ok=True)
    key = uuid.uuid4().hex
    archive = uploads / f"{key}.archive"
    size = 0
    with open(archive, "xb") as out:
        while chunk := upload.file.read(1 << 20):
            size += len(chunk)
            if size > s.max_upload_bytes:
                out.close()
                archive.unlink()
                raise LimitExceeded("max_upload_bytes", f"the upload is larger than "
                                    f"{s.max_upload_bytes} bytes (limit `max_upload_bytes`)", 413)
            out.write(chunk)
    dest = uploads / key
    try:
        extract(archive, dest, ArchiveLimits(s.max_unpacked_bytes, s.max_archive_members,
                                             s.max_compression_ratio))
    finally:
        archive.unlink(missing_ok=True)
    has_corpus = find_corpus_root(dest) is not None
    has_video = any(p.suffix.lower() in VIDEO_SUFFIXES for p in dest.rglob("*"))
    if not has_corpus and not has_video:
        shutil.rmtree(dest, ignore_errors=True)
        raise InvalidInput("`file` holds neither a prepared corpus (corpus.json) nor videos "
                           f"({', '.join(sorted(VIDEO_SUFFIXES))}) with transcripts")
    return key, dest


@router.post("", status_code=202, response_model=JobStatusResponse,
             responses={400: {"model": ErrorResponse, "description": "The multipart body "
                              "cannot be parsed (e.g. no boundary)"},
                        413: {"model": ErrorResponse}, 415: {"model": ErrorResponse},
                        422: {"model": ErrorResponse, "description": "Invalid content: a "
                              "missing or empty `name` or `file`, a bad archive or corpus"},
                        503: {"model": ErrorResponse, "description": "The queue is full "
                              "(`max_queue_depth`): retry after `Retry-After` seconds"}})
async def upload_model(
    rt: RuntimeDep,
    caller: AdminScope,
    file: Annotated[UploadFile, File(description="zip/tar(.gz/.bz2/.xz) of a prepared corpus "
                                                 "(corpus.json + frames) or videos + transcripts")],
    name: Annotated[str, Form(min_length=1, max_length=64, pattern=NAME_RE.pattern,
                              description="model name, required and not empty (not "
                              "`default`); the build becomes its next version")],
    make_default: Annotated[bool, Form(description="move `default` to the new version once "
                                                   "the build succeeds")] = False,
    n_basis: Annotated[int | None, Form(ge=1, le=256)] = None,
    channel_set: Annotated[str | None, Form(max_length=64)] = None,
) -> JSONResponse:
    """Upload a corpus archive: 202 with a build job; the new version appears when it ends."""
    check_name(name)
    await run_in_threadpool(check_backlog, rt, JobKind.build.value)  # before the upload is staged
    key, _dest = await run_in_threadpool(_stage, rt, file)
    params = {"upload": key, "name": name, "make_default": make_default, "n_basis": n_basis,
              "channel_set": channel_set, "filename": file.filename, "owner": caller.owner}
    try:
        job = await run_in_threadpool(rt.create_job, JobKind.build.value, params)
    except BaseException:  # no job recorded: nothing will ever build or remove the upload
        await run_in_threadpool(shutil.rmtree, _dest, True)
        raise
    return JSONResponse(job_response(job).model_dump(), status_code=202,
                        headers={"Location": f"/v1/jobs/{job.id}"})
