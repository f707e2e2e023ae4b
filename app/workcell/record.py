"""The run record of a workcell session: what one command did, as the API, the store and the page see it.

A boundary type (pydantic, STYLE.md): :mod:`app.workcell.session` fills it from its dataclasses when a command
ends, and the REST API / the SQLite store / ``sketchbot workcell run --json`` serialise it as it is. Its shape is
versioned by :data:`RUN_RECORD_VERSION`; fields are only ever added (with defaults), never renamed.

What it holds (issue 13):

- ``events``: every DES event the controller executed, with the supervisor state before and after and whether the
  event was defined in the synthesised supervisor S at the state it was fired from (``enabled``, found by
  replaying the trace on S, not by trusting the controller);
- ``plans``: each task plan (the first and every replan) with its DRM_goal / DRM_temp / DRM_error, f, the subtask
  order and the ``operation(object, state)`` events, and why it was made;
- ``operations``: each executed operation with its controller steps (pick, place_on), exceptions and V(k) after it;
- ``monitor``: V(k) = ||DRM_goal - DRM_temp||^2 (eq. 2.9) before the first subtask and after every subtask;
- ``disturbances``: what people did to the table and when (scheduled by time or event, or seeded random);
- ``snapshots``: camera pictures written at key moments (only when asked for);
- ``status`` / ``message`` / ``question``: the outcome, a clear answer for a bad command (never a traceback).
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field

#: Version of the record's shape (bumped only if a field ever has to change meaning).
RUN_RECORD_VERSION = 1

#: ``succeeded``: every goal state perceived at the end. ``failed``: the robot tried and could not (``message``
#: says why). ``question``: a reference was ambiguous or matched nothing; ``question`` asks back. ``refused``: the
#: command cannot be a goal (unknown object word, impossible or contradictory goal). ``busy``: another command was
#: running in the session; nothing was done.
RunStatus = Literal["succeeded", "failed", "question", "refused", "busy"]
#: ``supervised``: the controller under the supervisor with task-level replanning. ``open_loop``: the baseline
#: that executes the first plan's motions from the first perception, without supervision or replanning.
RunMode = Literal["supervised", "open_loop"]


class EventRecord(BaseModel):
    """One executed DES event (Table 2.1): ``source --event--> target`` in the supervisor."""

    index: int = Field(description="position in the run's trace, from 0")
    time: float = Field(description="simulated seconds since the world was built")
    event: str = Field(description="a Table 2.1 event: move, reach, ..., exception:*")
    source: str = Field(description="supervisor state before the event, 'arm|gripper'")
    target: str = Field(description="supervisor state after the event")
    detail: str = Field("", description="pose of a move, cause of an exception")
    enabled: bool = Field(description="the event is defined in S at source and leads to target (replayed on S)")
    operation: int | None = Field(None, description="index into operations, None outside any operation")


class VRecord(BaseModel):
    """V(k) of eq. 2.9 after subtask k of a plan (k = 0: before its first)."""

    plan: int
    k: int
    time: float
    v: float
    delta_v: float | None = Field(None, description="V(k) - V(k-1); None at k = 0")
    replan: bool = Field(description="Delta V > 0 in phase II, or V off the plan's prediction in phase I")


class OperationPlanned(BaseModel):
    """A planner output event ``operation(object, state)``."""

    name: Literal["pick", "place"]
    object: str
    state: list[str] = Field(description="Table 2.2 states that must hold after it, e.g. ['On(W1,W2)', 'On(W1,W3)']")
    phase: int = Field(description="1: unstacking (phase I), 2: building (phase II)")
    text: str = Field(description="as the seed writes it: place(W1, On(W1,W2) ∧ On(W1,W3))")


class PlanRecord(BaseModel):
    """One task plan (section 2.4.3) from one perceived state."""

    index: int
    time: float
    reason: str = Field(description="'initial' or why the previous plan was abandoned")
    binding: dict[str, str] = Field(description="reference id of the command -> object id in the world")
    goal: list[str] = Field(description="grounded goal states")
    objects: list[str] = Field(description="the DRM's rows and columns, in the vision system's object order")
    drm_goal: list[list[int]]
    drm_temp: list[list[int]]
    drm_error: list[list[int]]
    f: list[int] = Field(description="f(DRM_error), eq. 2.8, one value per object")
    order: list[str] = Field(description="subtasks by f ascending")
    operations: list[OperationPlanned]
    expected_v: list[float] = Field(description="V before the first operation and after each, as predicted")


class StepRecord(BaseModel):
    """One controller operation (``pick(x)`` / ``place_on(x, target)``) inside a planner operation."""

    call: str
    success: bool
    reason: str = ""
    exceptions: list[str] = Field(default_factory=list)
    events: int = Field(description="DES events it executed")
    sim_seconds: float


class OperationRecord(BaseModel):
    """A planner operation as executed, with V(k) after it."""

    index: int
    plan: int
    operation: OperationPlanned | None = Field(description="None for a primitive skill (no planner operation)")
    start_time: float
    end_time: float
    steps: list[StepRecord]
    success: bool
    reason: str = ""
    exceptions: list[str] = Field(default_factory=list)
    facts_after: list[str] = Field(description="Table 2.2 states perceived after it")
    v: float | None = Field(None, description="V(k) after it (None when the monitor did not observe)")


class DisturbanceOut(BaseModel):
    """Something a person did to the workcell."""

    time: float = Field(description="simulated seconds when it happened")
    kind: str = Field(description="swap, move, push_obstacle, remove_obstacle, knock_off, open_gripper")
    args: list[str | float] = Field(default_factory=list)
    trigger: str = Field(description="'now', 'time T', 'event K' (after the K-th DES event) or 'random'")
    note: str = Field(description="what happened, or 'refused: ...' when the moment made it impossible")


class QuestionOut(BaseModel):
    """A question back to the user instead of a guess (grounding.Question)."""

    kind: Literal["ambiguous", "unmatched"]
    reference: str
    text: str
    candidates: list[str]


class SnapshotOut(BaseModel):
    """A camera picture written at a key moment."""

    moment: str = Field(description="start, exception, after op K, end ...")
    time: float
    event_index: int | None = Field(None, description="index of the last event before the picture")
    path: str
    view: str = "front"


class RunRecord(BaseModel):
    """Everything one command in a workcell session did (module docstring)."""

    version: int = RUN_RECORD_VERSION
    scenario: str
    command: str
    seed: int
    mode: RunMode = "supervised"
    status: RunStatus
    message: str = Field("", description="the clear answer: why it failed, was refused, or what was done")
    question: QuestionOut | None = None
    command_kind: Literal["action", "description", "skill", "primitive"] | None = None
    goal: list[str] = Field(default_factory=list, description="grounded goal states (empty before grounding)")
    goal_holds: dict[str, bool] = Field(default_factory=dict, description="each goal state, perceived at the end")
    plans: list[PlanRecord] = Field(default_factory=list)
    operations: list[OperationRecord] = Field(default_factory=list)
    monitor: list[VRecord] = Field(default_factory=list)
    events: list[EventRecord] = Field(default_factory=list)
    disturbances: list[DisturbanceOut] = Field(default_factory=list)
    snapshots: list[SnapshotOut] = Field(default_factory=list)
    initial_facts: list[str] = Field(default_factory=list)
    final_facts: list[str] = Field(default_factory=list)
    supervised_ok: bool = Field(True, description="every executed event was enabled by S where it was fired")
    replans: int = 0
    exceptions: int = Field(0, description="exception events in the trace")
    sim_start: float = Field(0.0, description="simulated clock when the command started")
    sim_seconds: float = Field(0.0, description="simulated seconds the command took")
    wall_seconds: float = Field(0.0, description="wall-clock seconds the command took")


__all__ = [
    "RUN_RECORD_VERSION",
    "DisturbanceOut",
    "EventRecord",
    "OperationPlanned",
    "OperationRecord",
    "PlanRecord",
    "QuestionOut",
    "RunMode",
    "RunRecord",
    "RunStatus",
    "SnapshotOut",
    "StepRecord",
    "VRecord",
]
