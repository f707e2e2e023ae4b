"""Scenes: create, read, revisions, edits, undo, progress events, downloads."""

from __future__ import annotations

import json
from collections.abc import AsyncIterator

from fastapi import APIRouter, Depends, Path, Query, Response
from fastapi.responses import FileResponse, JSONResponse, StreamingResponse

from app.api.deps import get_service
from app.api.schemas import EditCreate, Problem, RevisionList, RevisionOut, SceneCreate, SceneOut
from app.api.service import PendingError, SceneService, links
from app.errors import NotFoundError
from app.pipeline import ARTEFACTS

router = APIRouter(prefix="/api/scenes", tags=["scenes"])

SCENE_ID = Path(pattern=r"^[0-9a-f]{16}$", description="Scene id")
REVISION = Path(ge=1, le=1_000_000, description="Revision number, from 1")
_ERRORS = {
    404: {"model": Problem, "content": {"application/problem+json": {}}},
    422: {"model": Problem, "content": {"application/problem+json": {}}},
    429: {"model": Problem, "content": {"application/problem+json": {}}},
}


def _links(*names: str) -> dict[str, dict[str, object]]:
    """OpenAPI links from a response carrying a scene id to the operations that take it."""
    return {name: {"operationId": name, "parameters": {"scene_id": "$response.body#/id"}} for name in names}


_SCENE_LINKS = _links("get_scene", "list_revisions", "edit_scene", "undo", "latest_drawing")


@router.post(
    "",
    status_code=201,
    response_model=SceneOut,
    operation_id="create_scene",
    responses={**_ERRORS, 201: {"links": _SCENE_LINKS}, 202: {"description": "Accepted", "links": _SCENE_LINKS}},
)
async def create_scene(
    body: SceneCreate,
    response: Response,
    wait: bool = Query(True, description="false: answer 202 at once and report progress on the events stream"),
    service: SceneService = Depends(get_service),
):
    if not wait:
        scene_id = service.start_create(body.text, body.seed)
        return JSONResponse(
            {"id": scene_id, "status": "pending", "links": links(scene_id, 1)},
            status_code=202,
            headers={"Location": f"/api/scenes/{scene_id}"},
        )
    scene = await service.create(body.text, body.seed)
    response.headers["Location"] = f"/api/scenes/{scene['id']}"
    return scene


@router.get("/{scene_id}", response_model=SceneOut, operation_id="get_scene",
            responses={**_ERRORS, 202: {"description": "Still being made"}})
def get_scene(scene_id: str = SCENE_ID, service: SceneService = Depends(get_service)):
    try:
        return service.get(scene_id)
    except PendingError:
        return JSONResponse({"id": scene_id, "status": "pending", "links": links(scene_id, 1)}, status_code=202)


@router.get("/{scene_id}/revisions", response_model=RevisionList, operation_id="list_revisions", responses=_ERRORS)
def list_revisions(scene_id: str = SCENE_ID, service: SceneService = Depends(get_service)) -> RevisionList:
    rows = service.store.list_revisions(scene_id)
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
def get_revision(scene_id: str = SCENE_ID, n: int = REVISION, service: SceneService = Depends(get_service)):
    return service.get(scene_id, n)


@router.post(
    "/{scene_id}/edits",
    status_code=201,
    response_model=SceneOut,
    operation_id="edit_scene",
    responses={**_ERRORS, 409: _ERRORS[404], 202: {"description": "Accepted"}},
)
async def edit_scene(
    body: EditCreate,
    scene_id: str = SCENE_ID,
    wait: bool = Query(True, description="false: answer 202 at once and report progress on the events stream"),
    service: SceneService = Depends(get_service),
):
    if not wait:
        service.start_edit(scene_id, body.text)
        return JSONResponse({"id": scene_id, "status": "pending", "links": links(scene_id, 1)}, status_code=202)
    return await service.edit(scene_id, body.text)


@router.post("/{scene_id}/undo", status_code=201, response_model=SceneOut, operation_id="undo",
             responses={**_ERRORS, 409: _ERRORS[404]})
async def undo(scene_id: str = SCENE_ID, service: SceneService = Depends(get_service)):
    return await service.undo(scene_id)


@router.get(
    "/{scene_id}/events",
    responses={**_ERRORS, 200: {"content": {"text/event-stream": {}}, "description": "Server-sent events"}},
    response_class=StreamingResponse,
)
async def events(scene_id: str = SCENE_ID, service: SceneService = Depends(get_service)) -> StreamingResponse:
    if not service.has_channel(scene_id):  # a scene still being made has no row yet; others: 404 now
        service.store.get_scene(scene_id)

    async def stream() -> AsyncIterator[bytes]:
        async for event in service.events(scene_id):
            yield f"event: {event['kind']}\ndata: {json.dumps(event)}\n\n".encode()

    return StreamingResponse(stream(), media_type="text/event-stream", headers={"Cache-Control": "no-store"})


def _download(service: SceneService, scene_id: str, n: int | None, name: str) -> FileResponse:
    if name not in ARTEFACTS:
        raise NotFoundError(f"no file {name!r}; files are: {', '.join(ARTEFACTS)}")
    n = service.store.get_scene(scene_id).latest if n is None else n
    path = service.store.artefact_path(scene_id, n, name)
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
def latest_drawing(scene_id: str = SCENE_ID, service: SceneService = Depends(get_service)) -> FileResponse:
    return _download(service, scene_id, None, "drawing.svg")


@router.get("/{scene_id}/files/{name}", response_class=FileResponse, responses=_FILE_RESPONSES)
def latest_file(
    name: str = Path(description="One of " + ", ".join(ARTEFACTS)),
    scene_id: str = SCENE_ID,
    service: SceneService = Depends(get_service),
) -> FileResponse:
    return _download(service, scene_id, None, name)


@router.get("/{scene_id}/revisions/{n}/{name}", response_class=FileResponse, responses=_FILE_RESPONSES)
def revision_file(
    name: str = Path(description="One of " + ", ".join(ARTEFACTS)),
    scene_id: str = SCENE_ID,
    n: int = REVISION,
    service: SceneService = Depends(get_service),
) -> FileResponse:
    return _download(service, scene_id, n, name)
