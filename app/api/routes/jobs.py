"""Jobs: the creates, edits and undos the service accepted, and how each ended."""

from __future__ import annotations

from fastapi import APIRouter, Path

from app.api.deps import Service
from app.api.schemas import JobOut, Problem

router = APIRouter(prefix="/api/jobs", tags=["jobs"])


@router.get(
    "/{job_id}",
    response_model=JobOut,
    operation_id="get_job",
    responses={404: {"model": Problem, "content": {"application/problem+json": {}}},
               422: {"model": Problem, "content": {"application/problem+json": {}}}},
)
def get_job(
    service: Service,
    job_id: str = Path(pattern=r"^[0-9a-f]{16}$", description="Job id"),
) -> JobOut:
    """accepted (waiting), running, done (with the revision it made) or failed (with its problem).
    Jobs are recorded before they are accepted and survive a restart of the server."""
    return JobOut(**service.job(job_id))
