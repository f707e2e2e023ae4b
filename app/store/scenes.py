"""Scenes and their revisions in SQLite (WAL), artefacts as files beside the database.

A revision is immutable: its artefact files are written to a fresh folder first and the row is
inserted after, so a row always has its files. ``edits`` is the list of edit texts in effect in
that revision (after undo), which with the scene's text and seed replays the revision exactly.
"""

from __future__ import annotations

import json
import os
import secrets
import shutil
import sqlite3
import threading
from collections.abc import Mapping
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path

from app.errors import ConflictError, NotFoundError

_SCHEMA = """
CREATE TABLE IF NOT EXISTS scenes (
    id TEXT PRIMARY KEY,
    created_at TEXT NOT NULL,
    text TEXT NOT NULL,
    seed INTEGER NOT NULL,
    latest INTEGER NOT NULL
);
CREATE TABLE IF NOT EXISTS revisions (
    scene_id TEXT NOT NULL REFERENCES scenes(id),
    n INTEGER NOT NULL,
    created_at TEXT NOT NULL,
    action TEXT NOT NULL,          -- create | edit | undo
    edit_text TEXT,                -- the words of this edit, if any
    edits TEXT NOT NULL,           -- JSON list of edit texts in effect
    record TEXT NOT NULL,          -- JSON scene record served by the API
    PRIMARY KEY (scene_id, n)
);
"""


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


def _now() -> str:
    return datetime.now(UTC).isoformat(timespec="milliseconds")


class SceneStore:
    """Thread-safe store; one connection guarded by a lock (SQLite serialises writers anyway)."""

    def __init__(self, data_dir: Path) -> None:
        self.data_dir = Path(data_dir)
        self.artefact_root = self.data_dir / "scenes"
        self.artefact_root.mkdir(parents=True, exist_ok=True)
        self._lock = threading.Lock()
        self._db = sqlite3.connect(self.data_dir / "sketchbot.sqlite3", check_same_thread=False, isolation_level=None)
        self._db.execute("PRAGMA journal_mode=WAL")
        self._db.execute("PRAGMA synchronous=NORMAL")
        self._db.execute("PRAGMA foreign_keys=ON")
        self._db.executescript(_SCHEMA)

    def close(self) -> None:
        with self._lock:
            self._db.close()

    # --- artefacts -------------------------------------------------------------------------
    def revision_dir(self, scene_id: str, n: int) -> Path:
        return self.artefact_root / scene_id / str(n)

    def artefact_path(self, scene_id: str, n: int, name: str) -> Path:
        path = self.revision_dir(scene_id, n) / name
        if not path.is_file():
            raise NotFoundError(f"scene {scene_id} revision {n} has no file {name!r}")
        return path

    def _write_artefacts(self, scene_id: str, n: int, artefacts: Mapping[str, bytes]) -> None:
        final = self.revision_dir(scene_id, n)
        tmp = final.with_name(f".{n}.{secrets.token_hex(4)}.tmp")
        tmp.mkdir(parents=True)
        for name, data in artefacts.items():
            (tmp / name).write_bytes(data)
        if final.exists():  # left over from a crash before its row was inserted
            shutil.rmtree(final)
        os.replace(tmp, final)

    # --- scenes and revisions --------------------------------------------------------------
    @staticmethod
    def new_id() -> str:
        return secrets.token_hex(8)

    def create_scene(
        self,
        text: str,
        seed: int,
        record: dict[str, object],
        artefacts: Mapping[str, bytes],
        scene_id: str | None = None,
    ) -> tuple[str, int]:
        scene_id = scene_id or self.new_id()
        self._write_artefacts(scene_id, 1, artefacts)
        now = _now()
        with self._lock:
            self._db.execute("BEGIN IMMEDIATE")
            try:
                self._db.execute(
                    "INSERT INTO scenes (id, created_at, text, seed, latest) VALUES (?, ?, ?, ?, 1)",
                    (scene_id, now, text, seed),
                )
                self._db.execute(
                    "INSERT INTO revisions VALUES (?, 1, ?, 'create', NULL, '[]', ?)",
                    (scene_id, now, json.dumps(record)),
                )
                self._db.execute("COMMIT")
            except BaseException:
                self._db.execute("ROLLBACK")
                raise
        return scene_id, 1

    def add_revision(
        self,
        scene_id: str,
        *,
        action: str,
        edit_text: str | None,
        edits: list[str],
        record: dict[str, object],
        artefacts: Mapping[str, bytes],
        expected_latest: int,
    ) -> int:
        """Append revision ``expected_latest + 1``; refuses if another edit got there first."""
        n = expected_latest + 1
        self._write_artefacts(scene_id, n, artefacts)
        with self._lock:
            self._db.execute("BEGIN IMMEDIATE")
            try:
                cur = self._db.execute(
                    "UPDATE scenes SET latest = ? WHERE id = ? AND latest = ?", (n, scene_id, expected_latest)
                )
                if cur.rowcount != 1:
                    raise ConflictError(f"scene {scene_id} changed while this edit was being made; try again")
                self._db.execute(
                    "INSERT INTO revisions VALUES (?, ?, ?, ?, ?, ?, ?)",
                    (scene_id, n, _now(), action, edit_text, json.dumps(edits), json.dumps(record)),
                )
                self._db.execute("COMMIT")
            except BaseException:
                self._db.execute("ROLLBACK")
                raise
        return n

    def get_scene(self, scene_id: str) -> SceneRow:
        with self._lock:
            row = self._db.execute(
                "SELECT id, created_at, text, seed, latest FROM scenes WHERE id = ?", (scene_id,)
            ).fetchone()
        if row is None:
            raise NotFoundError(f"no scene {scene_id!r}")
        return SceneRow(*row)

    def get_revision(self, scene_id: str, n: int | None = None) -> RevisionRow:
        scene = self.get_scene(scene_id)
        n = scene.latest if n is None else n
        with self._lock:
            row = self._db.execute(
                "SELECT scene_id, n, created_at, action, edit_text, edits, record FROM revisions"
                " WHERE scene_id = ? AND n = ?",
                (scene_id, n),
            ).fetchone()
        if row is None:
            raise NotFoundError(f"scene {scene_id} has no revision {n} (latest is {scene.latest})")
        return RevisionRow(row[0], row[1], row[2], row[3], row[4], json.loads(row[5]), json.loads(row[6]))

    def list_revisions(self, scene_id: str) -> list[RevisionRow]:
        self.get_scene(scene_id)
        with self._lock:
            rows = self._db.execute(
                "SELECT scene_id, n, created_at, action, edit_text, edits, '{}' FROM revisions"
                " WHERE scene_id = ? ORDER BY n",
                (scene_id,),
            ).fetchall()
        return [RevisionRow(r[0], r[1], r[2], r[3], r[4], json.loads(r[5]), {}) for r in rows]

    def count_scenes(self) -> int:
        with self._lock:
            return int(self._db.execute("SELECT COUNT(*) FROM scenes").fetchone()[0])

