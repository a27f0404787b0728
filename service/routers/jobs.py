"""GET /v1/jobs/{job_id} (status, progress, stage, error) and its result."""

from __future__ import annotations

from fastapi import APIRouter, Response

from animeme.errors import JobNotFound
from service.auth import Caller, SynthesizeScope
from service.errors import JobNotReady
from service.runtime import JobStoreDep
from service.schemas import ErrorResponse, JobStatusResponse
from worker.jobs import Job, JobStore

router = APIRouter(prefix="/v1/jobs", tags=["jobs"])


def job_response(job: Job) -> JobStatusResponse:
    return JobStatusResponse(
        id=job.id, kind=job.kind, status=job.status, progress=job.progress, stage=job.stage,
        error=job.error, error_type=job.error_type, attempts=job.attempts, created_at=job.created_at,
        started_at=job.started_at, finished_at=job.finished_at,
        result_url=f"/v1/jobs/{job.id}/result" if job.status == "succeeded" else None,
        summary=job.summary)


def owned_job(jobs: JobStore, job_id: str, caller: Caller) -> Job:
    """The job, if ``caller`` made it (or is admin); another key's job is a 404, as an
    unknown id is (its existence is not revealed)."""
    job = jobs.get(job_id)
    if not caller.may_see(job.params.get("owner")):
        raise JobNotFound(f"no job with id {job_id!r}")
    return job


@router.get("/{job_id}", response_model=JobStatusResponse,
            responses={404: {"model": ErrorResponse}})
async def get_job(job_id: str, jobs: JobStoreDep, caller: SynthesizeScope) -> JobStatusResponse:
    return job_response(owned_job(jobs, job_id, caller))


@router.get("/{job_id}/result", response_class=Response,
            responses={200: {"description": "The job's result (curves JSON, CSV, GLB, or the "
                             "new model version of a build)"},
                       404: {"model": ErrorResponse},
                       409: {"model": ErrorResponse, "description": "Not finished, or failed"}})
async def get_result(job_id: str, jobs: JobStoreDep, caller: SynthesizeScope) -> Response:
    job = owned_job(jobs, job_id, caller)
    if job.status != "succeeded":
        why = f": {job.error}" if job.error else ""
        raise JobNotReady(f"job {job_id} is {job.status}{why}", job_response(job).model_dump())
    media, body = jobs.result(job_id)
    return Response(body, media_type=media)
