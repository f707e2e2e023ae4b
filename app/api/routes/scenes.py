"""Scenes: create, read, revisions, edits, undo, progress events, downloads."""

from __future__ import annotations

import json
from collections.abc import AsyncIterator

from fastapi import APIRouter, Path, Query, Response
from fastapi.responses import FileResponse, JSONResponse, StreamingResponse

from app.api.deps import Service
from app.api.schemas import EditCreate, JobAccepted, Problem, RevisionList, RevisionOut, SceneCreate, SceneOut
from app.api.service import SceneService, job_links, links
from app.pipeline import ARTEFACTS
from app.store import JobRow

router = APIRouter(prefix="/api/scenes", tags=["scenes"])

SCENE_ID = Path(pattern=r"^[0-9a-f]{16}$", description="Scene id")
REVISION = Path(ge=1, le=1_000_000, description="Revision number, from 1")
_ERRORS = {
    404: {"model": Problem, "content": {"application/problem+json": {}}},
    422: {"model": Problem, "content": {"application/problem+json": {}}},
    429: {"model": Problem, "content": {"application/problem+json": {}}},
    503: {"model": Problem, "content": {"application/problem+json": {}},
          "description": "Storage unavailable, or the generation timed out; see Retry-After"},
}


def _links(
    *names: str, operation_id_key: str = "scene_id", pointer: str = "$response.body#/id"
) -> dict[str, dict[str, object]]:
    """OpenAPI links from a response carrying an id to the operations that take it."""
    return {name: {"operationId": name, "parameters": {operation_id_key: pointer}} for name in names}


_SCENE_LINKS = _links("get_scene", "list_revisions", "edit_scene", "undo", "latest_drawing")


_ACCEPTED = {
    "description": "Accepted: the job is recorded and will run; follow links.events or poll links.job",
    "model": JobAccepted,
    "headers": {"Location": {"description": "The job", "schema": {"type": "string"}}},
    "links": _links("get_job", operation_id_key="job_id", pointer="$response.body#/job"),
}


def _accepted(job: JobRow) -> JSONResponse:
    body = JobAccepted(id=job.scene_id, job=job.id, status="accepted", links=job_links(job))
    return JSONResponse(body.model_dump(), status_code=202, headers={"Location": f"/api/jobs/{job.id}"})


@router.post(
    "",
    status_code=201,
    response_model=SceneOut,
    operation_id="create_scene",
    responses={**_ERRORS, 201: {"links": _SCENE_LINKS}, 202: _ACCEPTED},
)
async def create_scene(
    service: Service,
    body: SceneCreate,
    response: Response,
    wait: bool = Query(True, description="false: answer 202 at once and report progress on the events stream"),
):
    job = service.submit_create(body.text, body.seed)
    if not wait:
        return _accepted(job)
    scene = await service.result(job)
    response.headers["Location"] = f"/api/scenes/{scene['id']}"
    return scene


@router.get("/{scene_id}", response_model=SceneOut, operation_id="get_scene",
            responses={**_ERRORS, 202: {"description": "Still being made: come back after Retry-After seconds",
                                        "model": JobAccepted}})
def get_scene(service: Service, scene_id: str = SCENE_ID):
    job = service.pending_creation(scene_id)
    if job is not None:  # not ready: say so, and when to ask again
        response = _accepted(job)
        response.headers["Retry-After"] = "1"
        return response
    return service.get(scene_id)


@router.get("/{scene_id}/revisions", response_model=RevisionList, operation_id="list_revisions", responses=_ERRORS)
def list_revisions(service: Service, scene_id: str = SCENE_ID) -> RevisionList:
    rows = service.revisions(scene_id)
    return RevisionList(
        id=scene_id,
        latest=rows[-1].n,
        revisions=[
            RevisionOut(revision=r.n, created_at=r.created_at, action=r.action, edit_text=r.edit_text,
                        edits=r.edits, links=links(scene_id, r.n))
            for r in rows
        ],
    )


@router.get("/{scene_id}/revisions/{n}", response_model=SceneOut, responses=_ERRORS)
def get_revision(service: Service, scene_id: str = SCENE_ID, n: int = REVISION):
    return service.get(scene_id, n)


@router.post(
    "/{scene_id}/edits",
    status_code=201,
    response_model=SceneOut,
    operation_id="edit_scene",
    responses={**_ERRORS, 409: _ERRORS[404], 202: _ACCEPTED},
)
async def edit_scene(
    service: Service,
    body: EditCreate,
    scene_id: str = SCENE_ID,
    wait: bool = Query(True, description="false: answer 202 at once and report progress on the events stream"),
):
    """Edits of one scene run one after another, in the order they arrive, each on the revision
    the one before it made."""
    job = service.submit_edit(scene_id, body.text)
    if not wait:
        return _accepted(job)
    return await service.result(job)


@router.post("/{scene_id}/undo", status_code=201, response_model=SceneOut, operation_id="undo",
             responses={**_ERRORS, 409: _ERRORS[404]})
async def undo(service: Service, scene_id: str = SCENE_ID):
    """A new revision with the last edit in effect taken back (409 when there is none)."""
    return await service.result(service.submit_undo(scene_id))


@router.get(
    "/{scene_id}/events",
    responses={**_ERRORS, 200: {"content": {"text/event-stream": {}}, "description": "Server-sent events"}},
    response_class=StreamingResponse,
)
async def events(
    service: Service,
    scene_id: str = SCENE_ID,
    job: str | None = Query(None, pattern=r"^[0-9a-f]{16}$", description="A job of the scene (default: its newest)"),
) -> StreamingResponse:
    source = service.open_events(scene_id, job)  # 404 now, before the stream starts

    async def stream() -> AsyncIterator[bytes]:
        async for event in source:
            yield f"event: {event['kind']}\ndata: {json.dumps(event)}\n\n".encode()

    return StreamingResponse(stream(), media_type="text/event-stream", headers={"Cache-Control": "no-store"})


def _download(service: SceneService, scene_id: str, n: int | None, name: str) -> FileResponse:
    n, path = service.artefact(scene_id, n, name)
    stem, _, ext = name.partition(".")
    return FileResponse(
        path,
        media_type=ARTEFACTS[name],
        filename=f"sketchbot-{scene_id}-r{n}-{stem}.{ext}",
        content_disposition_type="inline" if ext in ("png", "svg") else "attachment",
    )


_FILE_RESPONSES = {**_ERRORS, 200: {"content": {t: {} for t in set(ARTEFACTS.values())}, "description": "The file"}}


@router.get("/{scene_id}/drawing.svg", response_class=FileResponse, operation_id="latest_drawing",
            responses=_FILE_RESPONSES)
def latest_drawing(service: Service, scene_id: str = SCENE_ID) -> FileResponse:
    return _download(service, scene_id, None, "drawing.svg")


@router.get("/{scene_id}/files/{name}", response_class=FileResponse, responses=_FILE_RESPONSES)
def latest_file(
    service: Service,
    name: str = Path(description="One of " + ", ".join(ARTEFACTS)),
    scene_id: str = SCENE_ID,
) -> FileResponse:
    return _download(service, scene_id, None, name)


@router.get("/{scene_id}/revisions/{n}/{name}", response_class=FileResponse, responses=_FILE_RESPONSES)
def revision_file(
    service: Service,
    name: str = Path(description="One of " + ", ".join(ARTEFACTS)),
    scene_id: str = SCENE_ID,
    n: int = REVISION,
) -> FileResponse:
    return _download(service, scene_id, n, name)
