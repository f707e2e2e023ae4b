"""Persistence at the edge: SQLite (scenes, revisions, jobs) and artefact files in the data directory."""

from app.store.scenes import JobClosedError, JobRow, RevisionRow, SceneRow, SceneStore, check_writable

__all__ = ["JobClosedError", "JobRow", "RevisionRow", "SceneRow", "SceneStore", "check_writable"]
