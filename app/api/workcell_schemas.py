"""Request and response bodies of ``/api/workcell`` (the run record itself is :mod:`app.workcell.record`)."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator

from app.api.schemas import Problem, _no_control_characters
from app.workcell.record import PlanRecord, QuestionOut, RunRecord, VRecord
from app.workcell.skills import SkillRecord

#: What a disturbance button or request may ask for (app.workcell.world.DISTURBANCES).
DisturbanceKind = Literal["swap", "move", "push_obstacle", "remove_obstacle", "knock_off", "open_gripper"]
SESSION_ID_PATTERN = r"^[0-9a-f]{16}$"
OBJECT_ID_PATTERN = r"^[A-Za-z][A-Za-z0-9_]{0,39}$"


class SessionCreate(BaseModel):
    model_config = ConfigDict(
        extra="forbid", strict=True, json_schema_extra={"examples": [{"scenario": "pick_big_brown", "seed": 0}]}
    )

    scenario: str = Field(
        pattern=r"^[a-z][a-z0-9_]{0,39}$",
        description="A named scenario (GET /api/workcell/scenarios): its tabletop is built, nothing runs yet.",
    )
    seed: int = Field(default=0, ge=0, le=2**32 - 1, description="Seeds the random scenarios and disturbances.")


class CommandCreate(BaseModel):
    model_config = ConfigDict(
        extra="forbid", strict=True, json_schema_extra={"examples": [{"text": "grasp the orange block"}]}
    )

    text: str = Field(
        min_length=1,
        max_length=2000,
        description='A command ("pick up the big brown block on the table") or a goal description (the castle).',
    )
    scripted: bool = Field(
        default=False,
        description="Also make the scenario's own disturbances happen during this command (the seed's experiments).",
    )

    @field_validator("text")
    @classmethod
    def _text(cls, text: str) -> str:
        return _no_control_characters(text, "command")


class DisturbanceCreate(BaseModel):
    """One thing a person does to the table. Which fields a kind needs: swap: object, other; move: object (x, y
    optional: a free place when left out); push_obstacle: x, y optional (default: in the arm's path);
    remove_obstacle, open_gripper: nothing; knock_off: object."""

    model_config = ConfigDict(
        extra="forbid",
        strict=True,
        json_schema_extra={"examples": [{"kind": "swap", "object": "brown_big", "other": "orange"}]},
    )

    kind: DisturbanceKind
    object: str | None = Field(default=None, pattern=OBJECT_ID_PATTERN)
    other: str | None = Field(default=None, pattern=OBJECT_ID_PATTERN)
    x: float | None = Field(default=None, ge=-1.0, le=1.5, allow_inf_nan=False, description="metres, world frame")
    y: float | None = Field(default=None, ge=-1.0, le=1.0, allow_inf_nan=False, description="metres, world frame")


class ScenarioOut(BaseModel):
    name: str
    summary: str
    command: str = Field(description="The command the experiment gives (the page's default)")
    seeded: bool = Field(description="The tabletop and the command are drawn from the seed")
    objects: list[str] = Field(description="Object ids of the tabletop (of seed 0 for a seeded scenario)")


class ScenarioList(BaseModel):
    scenarios: list[ScenarioOut]


class ObjectOut(BaseModel):
    id: str
    shape: str
    colour: str | None
    size: str | None
    words: str = Field(description="What a person would call it: 'big brown block'")
    position: list[float] = Field(description="x, y, z in metres")


class SessionOut(BaseModel):
    """A live session: the world as perceived now (the vision graph), the last plan and V(k)."""

    id: str
    scenario: str
    seed: int
    created_at: str
    status: Literal["idle", "running", "closed"]
    running: str | None = Field(description="The command running now, if any")
    time: float = Field(description="Simulated seconds since the world was built")
    objects: list[ObjectOut]
    facts: list[str] = Field(description="Table 2.2 states perceived now (vision graph edges)")
    requests: int = Field(description="Requests (commands and disturbances) the session was given")
    last: RunRecord | None = Field(description="The run record of the last finished command")
    plan: PlanRecord | None = Field(description="The last task plan (with its DRMs, f and order)")
    monitor: list[VRecord] = Field(description="V(k) of the last command")
    events: int = Field(description="Events published on the stream so far (the next event's id)")
    links: dict[str, str]


class CommandAccepted(BaseModel):
    session: str
    request: int = Field(description="The request number in the session's run")
    status: Literal["accepted"]
    links: dict[str, str]


class CommandOut(BaseModel):
    """A finished command: its run record (``record.status``: succeeded or failed; a question, a refusal or a
    busy session are problem+json answers instead)."""

    session: str
    request: int
    record: RunRecord
    links: dict[str, str]


class ReplyOut(BaseModel):
    """What the interaction manager (chapter 3, Table 3.2) answered an utterance."""

    mode: Literal["action execution", "teaching and learning", "query"] = Field(
        description="The mode the conversation is in after the utterance"
    )
    status: Literal["done", "failed", "question", "learned", "refused", "cancelled"]
    text: str = Field(description="The robot's answer, e.g. \"I don't know how to sort ... Show me step by step?\"")
    skill: SkillRecord | None = Field(description="The skill learned, or the taught skill the utterance ran")


class SayOut(BaseModel):
    """An utterance's outcome: the reply, and the run record of the command or skill it ran (a bare record, with
    no events, when it ran none: "yes", "done")."""

    session: str
    request: int
    reply: ReplyOut
    record: RunRecord
    links: dict[str, str]


class SkillOut(BaseModel):
    """One skill of the knowledge base: its record, and the key a command finds it by."""

    key: str = Field(description="What a command asks for: its action frame without the objects ('sort by color')")
    name: str
    source: Literal["primitive", "taught", "imported"]
    describe: str = Field(description="precondition → postcondition, as the dissertation writes a skill")
    record: SkillRecord
    created_at: str | None = None
    updated_at: str | None = None
    version: int | None = Field(None, description="Bumped by every change (taught skills only)")
    links: dict[str, str] = Field(default_factory=dict)


class SkillList(BaseModel):
    primitives: list[SkillOut] = Field(description="Pre-programmed: what the robot can do untaught")
    taught: list[SkillOut] = Field(description="Taught in lessons or imported, by key")


class SkillRename(BaseModel):
    model_config = ConfigDict(extra="forbid")

    name: str = Field(min_length=1, max_length=200, description="The new name, as a command would say it")

    @field_validator("name")
    @classmethod
    def _name(cls, name: str) -> str:
        if not name.strip():
            raise ValueError("a skill needs a name")
        return _no_control_characters(name, "name")


class DisturbanceDone(BaseModel):
    session: str
    request: int
    kind: DisturbanceKind
    args: list[str | float]
    applied: Literal["now", "during the running command"]
    note: str = Field(description="What happened (or, during a command, when it will take effect)")
    links: dict[str, str]


class RequestOut(BaseModel):
    n: int
    created_at: str
    kind: Literal["command", "disturbance"]
    body: dict[str, Any]
    outcome: dict[str, Any] | None = Field(description="The run record of a command; what a disturbance did")


class SnapshotLink(BaseModel):
    n: int
    name: str
    created_at: str
    link: str


class RunOut(BaseModel):
    """A recorded run (live or closed): the scenario, the seed, every request and its outcome, the pictures."""

    id: str
    scenario: str
    seed: int
    status: Literal["live", "closed"]
    created_at: str
    updated_at: str
    record: dict[str, Any]
    requests: list[RequestOut]
    snapshots: list[SnapshotLink]
    links: dict[str, str]


class QuestionProblem(Problem):
    """The 422 answer to an ambiguous or unmatched reference: the question to ask back."""

    question: QuestionOut | None = None
