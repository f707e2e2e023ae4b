"""The robot workcell: sessions on a simulated tabletop, commands, disturbances, state, camera, events, runs."""

from __future__ import annotations

import asyncio
import functools
import json
from collections.abc import AsyncIterator
from typing import Annotated, Any

from fastapi import APIRouter, Depends, Header, Path, Query, Request, Response
from fastapi.responses import JSONResponse, StreamingResponse

from app.api.problems import problem_response
from app.api.schemas import Problem
from app.api.workcell_schemas import (
    SESSION_ID_PATTERN,
    CommandAccepted,
    CommandCreate,
    CommandOut,
    DisturbanceCreate,
    DisturbanceDone,
    QuestionProblem,
    ReplyOut,
    RequestOut,
    RunOut,
    SayOut,
    ScenarioList,
    SessionCreate,
    SessionOut,
    SnapshotLink,
)
from app.api.workcell_service import LiveSession, WorkcellService, scenario_list
from app.errors import SketchbotInputError

router = APIRouter(prefix="/api/workcell", tags=["workcell"])


def get_workcell(request: Request) -> WorkcellService:
    return request.app.state.workcell


Workcell = Annotated[WorkcellService, Depends(get_workcell)]
SESSION_ID = Path(pattern=SESSION_ID_PATTERN, description="Session id (the id of its recorded run)")
_PROBLEM = {"model": Problem, "content": {"application/problem+json": {}}}
_ERRORS: dict[int | str, dict[str, Any]] = {404: _PROBLEM, 422: _PROBLEM}
_BUSY = {409: {**_PROBLEM, "description": "A command is running in the session"}}


def _links(session_id: str) -> dict[str, str]:
    base = f"/api/workcell/sessions/{session_id}"
    return {
        "self": base,
        "commands": f"{base}/commands",
        "say": f"{base}/say",
        "disturbances": f"{base}/disturbances",
        "events": f"{base}/events",
        "camera": f"{base}/camera.png",
        "run": f"/api/workcell/runs/{session_id}",
    }


def _session_out(live: LiveSession) -> SessionOut:
    state = live.state
    return SessionOut(
        id=live.id,
        scenario=live.scenario,
        seed=live.seed,
        created_at=live.created_at,
        status="closed" if live.closed else "running" if live.running else "idle",
        running=live.running,
        time=float(state.get("time", 0.0)),
        objects=state.get("objects", []),
        facts=state.get("facts", []),
        requests=live.requests,
        last=live.last_record,
        plan=live.last_plan,
        monitor=live.last_monitor,
        events=live.next_seq,
        links=_links(live.id),
    )


@router.get("/scenarios", response_model=ScenarioList, operation_id="list_workcell_scenarios")
async def list_scenarios() -> ScenarioList:
    """The named tabletops a session can start from, with the command each experiment gives."""
    return ScenarioList(scenarios=await asyncio.to_thread(_scenarios))


@functools.cache
def _scenarios() -> list[dict[str, Any]]:
    return scenario_list()


@router.post(
    "/sessions",
    status_code=201,
    response_model=SessionOut,
    operation_id="create_workcell_session",
    responses={
        422: _PROBLEM,
        429: {**_PROBLEM, "description": "Every session slot is taken; see Retry-After"},
        503: _PROBLEM,
    },
)
async def create_session(workcell: Workcell, body: SessionCreate, response: Response) -> SessionOut:
    """Build the scenario's tabletop in a fresh physics world (a second or so); nothing moves until a command."""
    live = await workcell.open(body.scenario, body.seed)
    response.headers["Location"] = f"/api/workcell/sessions/{live.id}"
    return _session_out(live)


@router.get("/sessions/{session_id}", response_model=SessionOut, operation_id="get_workcell_session", responses=_ERRORS)
async def get_session(workcell: Workcell, session_id: str = SESSION_ID) -> SessionOut:
    """The world as perceived now (objects and Table 2.2 facts), the last plan with its DRMs, V(k), the last
    record. While a command runs: as of the worker's last picture."""
    live = workcell.get(session_id)
    await workcell.refresh_state(live)
    return _session_out(live)


@router.delete(
    "/sessions/{session_id}", status_code=204, operation_id="close_workcell_session", responses={**_ERRORS, **_BUSY}
)
async def close_session(workcell: Workcell, session_id: str = SESSION_ID) -> Response:
    """Close the session (its world is freed; its run stays readable)."""
    await workcell.close(session_id)
    return Response(status_code=204)


@router.post(
    "/sessions/{session_id}/commands",
    status_code=200,
    response_model=CommandOut,
    operation_id="workcell_command",
    responses={
        **_ERRORS,
        **_BUSY,
        202: {
            "model": CommandAccepted,
            "description": "Accepted (wait=false): follow links.events until command_finished",
        },
        422: {
            "model": QuestionProblem,
            "content": {"application/problem+json": {}},
            "description": "Invalid, refused (impossible or contradictory goal, unknown object), or a "
            "question back (an ambiguous or unmatched reference)",
        },
    },
)
async def command(
    workcell: Workcell,
    body: CommandCreate,
    session_id: str = SESSION_ID,
    wait: bool = Query(True, description="false: answer 202 at once; the outcome is the command_finished event"),
):
    live, n, finished = await workcell.submit(session_id, body.text, scripted=body.scripted)
    links = {**_links(session_id), "request": f"/api/workcell/runs/{session_id}"}
    if not wait:
        accepted = CommandAccepted(session=session_id, request=n, status="accepted", links=links)
        return JSONResponse(accepted.model_dump(), status_code=202)

    record = await asyncio.shield(finished)  # a client that leaves does not stop the robot
    status = record.get("status")
    if status == "busy":
        return problem_response(409, "Busy", record.get("message", "another command is running"), request=n)
    if status == "question":
        return problem_response(
            422, "Which one?", record.get("message", ""), question=record.get("question"), request=n
        )
    if status == "refused":
        return problem_response(422, "Command refused", record.get("message", "the command cannot be done"), request=n)
    return CommandOut(session=session_id, request=n, record=record, links=links)


@router.post(
    "/sessions/{session_id}/say",
    status_code=200,
    response_model=SayOut,
    operation_id="workcell_say",
    responses={
        **_ERRORS,
        **_BUSY,
        202: {
            "model": CommandAccepted,
            "description": "Accepted (wait=false): the reply is the command_finished event's 'reply'",
        },
    },
)
async def say(
    workcell: Workcell,
    body: CommandCreate,
    session_id: str = SESSION_ID,
    wait: bool = Query(True, description="false: answer 202 at once; the reply comes with command_finished"),
):
    """Say something to the robot (chapter 3's interaction manager, Table 3.2): a command it knows runs (a taught
    skill first, else the chapter 2 pipeline, else a primitive skill); one it does not know gets "I don't know how
    to ... Show me step by step?"; "yes" starts a lesson whose steps run one by one; "done" learns the skill into
    the knowledge base. Every answer is a reply with the mode, 200 — a question back is part of the conversation,
    not an error; only bad input (an empty utterance) is a 422 problem."""
    live, n, finished = await workcell.submit(session_id, body.text, scripted=body.scripted, conversation=True)
    links = {**_links(session_id), "request": f"/api/workcell/runs/{session_id}", "skills": "/api/workcell/skills"}
    if not wait:
        accepted = CommandAccepted(session=session_id, request=n, status="accepted", links=links)
        return JSONResponse(accepted.model_dump(), status_code=202)
    record = dict(await asyncio.shield(finished))
    if record.get("status") == "busy":
        return problem_response(409, "Busy", record.get("message", "another command is running"), request=n)
    reply = ReplyOut.model_validate(record.pop("reply"))
    return SayOut(session=session_id, request=n, reply=reply, record=record, links=links)


def _disturbance_args(body: DisturbanceCreate) -> tuple[Any, ...]:
    """The world's argument tuple of a disturbance (app.workcell.world.World.apply), checked for completeness."""

    def need(*names: str) -> None:
        missing = [n for n in names if getattr(body, n) is None]
        if missing:
            raise SketchbotInputError(f"a {body.kind} disturbance needs {' and '.join(missing)}", field=missing[0])

    if body.kind == "swap":
        need("object", "other")
        return (body.object, body.other)
    if body.kind == "move":
        need("object")
        if (body.x is None) != (body.y is None):
            raise SketchbotInputError("move needs both x and y, or neither (a free place)", field="x")
        return (body.object,) if body.x is None else (body.object, body.x, body.y)
    if body.kind == "knock_off":
        need("object")
        return (body.object,)
    if body.kind == "push_obstacle":
        if (body.x is None) != (body.y is None):
            raise SketchbotInputError("push_obstacle needs both x and y, or neither (the arm's path)", field="x")
        return () if body.x is None else (body.x, body.y)
    if body.kind == "remove_obstacle":
        return (body.object,) if body.object is not None else ()
    return ()  # open_gripper


@router.post(
    "/sessions/{session_id}/disturbances",
    status_code=200,
    response_model=DisturbanceDone,
    operation_id="workcell_disturbance",
    responses={**_ERRORS, **_BUSY},
)
async def disturbance(workcell: Workcell, body: DisturbanceCreate, session_id: str = SESSION_ID) -> DisturbanceDone:
    """Do something to the table, as a co-worker would: now, or during the running command (at its next step)."""
    args = _disturbance_args(body)
    n, applied, outcome = await workcell.disturb(session_id, body.kind, args)
    return DisturbanceDone(
        session=session_id,
        request=n,
        kind=body.kind,
        args=list(args),
        applied=applied,  # type: ignore[arg-type]
        note=str(outcome.get("note", "")),
        links=_links(session_id),
    )


@router.get(
    "/sessions/{session_id}/camera.png",
    response_class=Response,
    operation_id="workcell_camera",
    responses={**_ERRORS, **_BUSY, 200: {"content": {"image/png": {}}, "description": "The camera picture"}},
)
async def camera(
    workcell: Workcell,
    session_id: str = SESSION_ID,
    view: str = Query("front", pattern=r"^(front|side|top)$", description="front, side or top"),
) -> Response:
    """The workcell through a camera (pybullet's software renderer). While a command runs, the front view as
    the worker last rendered it (at most a second old)."""
    png = await workcell.camera(session_id, view)
    return Response(png, media_type="image/png", headers={"Cache-Control": "no-store"})


@router.get(
    "/sessions/{session_id}/events",
    response_class=StreamingResponse,
    operation_id="workcell_events",
    responses={**_ERRORS, 200: {"content": {"text/event-stream": {}}, "description": "Server-sent events"}},
)
async def events(
    workcell: Workcell,
    session_id: str = SESSION_ID,
    last_event_id: str | None = Header(None, pattern=r"^\d{1,9}$", description="Resume after this event id"),
    after: int | None = Query(None, ge=-1, le=10**9, description="Send the events after this id (as Last-Event-ID)"),
    follow: bool = Query(
        False,
        description="true: stay open for the next commands too, until the session closes or has been quiet "
        "(nothing running, no event) for 10 s; the stream says retry: 1000, so an EventSource reconnects and resumes",
    ),
) -> StreamingResponse:
    """Every event of the session from the start (or after Last-Event-ID / ``after``), then the live ones until the
    running command's command_finished (nothing running: the history only). Kinds: opened, command_started, des (a
    DES event with the supervisor states), plan (DRMs, f, order, operations), v (V(k)), disturbance, camera (a new
    picture), command_finished, closed."""
    since = after if after is not None else int(last_event_id) if last_event_id is not None else None
    source = workcell.events(session_id, since, follow=follow)  # 404 now, before the stream starts

    async def stream() -> AsyncIterator[bytes]:
        yield b"retry: 1000\n\n"
        async for event in source:
            yield f"id: {event['seq']}\nevent: {event['kind']}\ndata: {json.dumps(event)}\n\n".encode()

    return StreamingResponse(
        stream(), media_type="text/event-stream", headers={"Cache-Control": "no-store", "X-Accel-Buffering": "no"}
    )


@router.get("/runs/{session_id}", response_model=RunOut, operation_id="get_workcell_run", responses=_ERRORS)
async def get_run(workcell: Workcell, session_id: str = SESSION_ID) -> RunOut:
    """The recorded run of a session, live or closed (also after a restart): every request with its outcome
    (a command's full run record) and the camera snapshots."""

    store = workcell.store
    row = await asyncio.to_thread(store.get_run, session_id)
    requests = await asyncio.to_thread(store.requests, session_id)
    shots = await asyncio.to_thread(store.snapshots, session_id)
    base = f"/api/workcell/runs/{session_id}"
    return RunOut(
        id=row.id,
        scenario=row.scenario,
        seed=row.seed,
        status=row.status,  # type: ignore[arg-type]
        created_at=row.created_at,
        updated_at=row.updated_at,
        record=row.record,
        requests=[
            RequestOut(n=r.n, created_at=r.created_at, kind=r.kind, body=r.body, outcome=r.outcome)  # type: ignore[arg-type]
            for r in requests
        ],
        snapshots=[
            SnapshotLink(n=s.n, name=s.name, created_at=s.created_at, link=f"{base}/snapshots/{s.n}.png") for s in shots
        ],
        links={"self": base, "session": f"/api/workcell/sessions/{session_id}"},
    )


@router.get(
    "/runs/{session_id}/snapshots/{n}.png",
    response_class=Response,
    operation_id="workcell_snapshot",
    responses={**_ERRORS, 200: {"content": {"image/png": {}}, "description": "The snapshot"}},
)
async def snapshot(workcell: Workcell, session_id: str = SESSION_ID, n: int = Path(ge=1, le=1_000_000)) -> Response:

    path = await asyncio.to_thread(workcell.store.snapshot_path, session_id, n)
    return Response(path.read_bytes(), media_type="image/png")
