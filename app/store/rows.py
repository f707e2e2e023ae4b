"""The rows a scene store hands out, the same for every back-end (:mod:`app.store.protocol`)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from app.errors import ConflictError

JOB_KINDS = ("create", "edit", "undo")
JOB_STATUSES = ("accepted", "done", "failed")


@dataclass(frozen=True)
class SceneRow:
    id: str
    created_at: str
    text: str
    seed: int
    latest: int


@dataclass(frozen=True)
class RevisionRow:
    scene_id: str
    n: int
    created_at: str
    action: str
    edit_text: str | None
    edits: list[str]
    record: dict[str, object]
    dir: str


@dataclass(frozen=True)
class JobRow:
    id: str
    scene_id: str
    kind: str
    text: str | None
    seed: int | None
    status: str
    attempts: int
    revision: int | None
    problem: dict[str, Any] | None
    created_at: str
    updated_at: str

    @property
    def finished(self) -> bool:
        return self.status != "accepted"


class JobClosedError(ConflictError):
    """The job is no longer accepted (it was failed meanwhile); what it made must not be committed."""
