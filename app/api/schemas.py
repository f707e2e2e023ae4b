"""Request and response bodies of the HTTP API, as the OpenAPI document shows them."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator
from pydantic_core import PydanticCustomError

from app.language.text import control_character_problem
from app.pipeline import SceneRecord


def _no_control_characters(text: str, what: str) -> str:
    problem = control_character_problem(text, what)
    if problem is not None:
        # a custom error: its message is shown as is, without pydantic's "Value error, " prefix
        raise PydanticCustomError("control_character", problem)
    return text


class SceneOptions(BaseModel):
    """Reserved for per-scene drawing options; no option is defined yet, so only {} is accepted."""

    model_config = ConfigDict(extra="forbid", strict=True)


class SceneCreate(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True, json_schema_extra={"examples": [{
        "text": "A lovely dog sits in front of a sofa in a room. A chair is at the left side of the dog.", "seed": 0,
    }]})

    text: str = Field(min_length=1, description="The scene, described in plain English: at most "
                      "SKETCHBOT_MAX_TEXT_CHARS characters (2000 by default), no control characters but tab and "
                      "line breaks.")
    seed: int = Field(default=0, ge=0, le=2**32 - 1, description="Every random choice flows from this seed.")
    options: SceneOptions | None = None

    @field_validator("text")
    @classmethod
    def _text(cls, text: str) -> str:
        return _no_control_characters(text, "description")


class EditCreate(BaseModel):
    model_config = ConfigDict(
        extra="forbid", strict=True, json_schema_extra={"examples": [{"text": "make the dog bigger"}]}
    )

    text: str = Field(min_length=1, description='An edit in words, e.g. "make the dog bigger": at most '
                      "SKETCHBOT_MAX_TEXT_CHARS characters, no control characters but tab and line breaks.")

    @field_validator("text")
    @classmethod
    def _text(cls, text: str) -> str:
        return _no_control_characters(text, "edit")


class Health(BaseModel):
    status: str
    version: str
    scenes: int


class Problem(BaseModel):
    """RFC 9457 problem details."""

    model_config = ConfigDict(extra="allow")

    type: str = "about:blank"
    title: str
    status: int
    detail: str


class SceneOut(SceneRecord):
    """A revision of a scene: its record (``scene.json``) and where it sits."""

    id: str
    revision: int
    created_at: str
    links: dict[str, str]


class RevisionOut(BaseModel):
    revision: int
    created_at: str
    action: str
    edit_text: str | None
    edits: list[str]
    links: dict[str, str]


class RevisionList(BaseModel):
    id: str
    latest: int
    revisions: list[RevisionOut]


class AssetOut(BaseModel):
    id: str
    label: str
    labels: list[str] = Field(description="Every label this picture serves.")
    title: str
    source: str
    licence: str
    author: str | None = None
    attribution: str
    url: str | None = None
    tags: list[str]
    links: dict[str, str]


class LibrarySearch(BaseModel):
    query: str
    label: str | None = Field(description="The library label the query resolves to (synonyms, plurals), if any.")
    results: list[AssetOut]


class JobAccepted(BaseModel):
    """The answer to work accepted with ``wait=false`` (202): only links to what exists already."""

    id: str = Field(description="The scene")
    job: str = Field(description="The job that will make the revision")
    status: Literal["accepted"]
    links: dict[str, str]


class JobOut(BaseModel):
    id: str
    scene_id: str
    kind: Literal["create", "edit", "undo"]
    status: Literal["accepted", "running", "done", "failed"]
    revision: int | None = Field(description="The revision the job made, once done.")
    problem: dict[str, Any] | None = Field(description="Why it failed (problem details), once failed.")
    attempts: int = Field(description="Runs started; more than one when a restart cut a run short.")
    created_at: str
    updated_at: str
    links: dict[str, str]
