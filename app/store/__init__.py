"""Persistence at the edge: SQLite (scenes, revisions, jobs, workcell runs, taught skills) and artefact files in the
data directory."""

from app.store.scenes import JobClosedError, JobRow, RevisionRow, SceneRow, SceneStore
from app.store.skills import SkillRow, SkillStore
from app.store.sqlite import check_writable
from app.store.workcell import RequestRow, RunRow, SnapshotRow, WorkcellStore

__all__ = [
    "JobClosedError",
    "JobRow",
    "RequestRow",
    "RevisionRow",
    "RunRow",
    "SceneRow",
    "SceneStore",
    "SkillRow",
    "SkillStore",
    "SnapshotRow",
    "WorkcellStore",
    "check_writable",
]
