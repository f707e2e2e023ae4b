"""Persistence at the edge: SQLite (scenes, revisions, jobs, workcell runs, taught skills) and artefact files in the
data directory; or, for the scenes, PostgreSQL (:mod:`app.store.postgres`), behind the one
:class:`~app.store.protocol.SceneStorage` interface."""

from __future__ import annotations

from pathlib import Path

from app.store.protocol import SceneStorage
from app.store.rows import JobClosedError, JobRow, RevisionRow, SceneRow
from app.store.scenes import SceneStore
from app.store.skills import SkillRow, SkillStore
from app.store.sqlite import check_writable
from app.store.workcell import RequestRow, RunRow, SnapshotRow, WorkcellStore

#: The folder of the data directory where a PostgreSQL store copies the artefacts it serves.
POSTGRES_CACHE_FOLDER = "postgres-cache"


def open_scene_store(store: str, data_dir: Path, *, pool_size: int = 8) -> SceneStorage:
    """The scene store ``store`` names (``Settings.store``): ``sqlite`` for the embedded database in ``data_dir``,
    or a ``postgresql://`` URL. StorageUnavailableError when it cannot be opened."""
    if store == "sqlite":
        return SceneStore(data_dir)
    check_writable(data_dir)  # the download cache lives there; one clear line now instead of a 503 per download
    # imported here: the embedded default never loads the PostgreSQL driver
    from app.store.postgres import PostgresSceneStore

    return PostgresSceneStore(store, Path(data_dir) / POSTGRES_CACHE_FOLDER, pool_size=pool_size)


__all__ = [
    "POSTGRES_CACHE_FOLDER",
    "JobClosedError",
    "JobRow",
    "RequestRow",
    "RevisionRow",
    "RunRow",
    "SceneRow",
    "SceneStorage",
    "SceneStore",
    "SkillRow",
    "SkillStore",
    "SnapshotRow",
    "WorkcellStore",
    "check_writable",
    "open_scene_store",
]
