"""Persistence at the edge: SQLite (scenes, revisions) and artefact files in the data directory."""

from app.store.scenes import RevisionRow, SceneRow, SceneStore

__all__ = ["RevisionRow", "SceneRow", "SceneStore"]
