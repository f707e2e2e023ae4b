"""The knowledge base's taught skills, in the same SQLite database as the scenes and the workcell runs.

One row per skill name: its record (:class:`app.workcell.skills.SkillRecord` as JSON) and a version bumped by
every write. The discipline is the other stores' (:mod:`app.store.sqlite`): one ``BEGIN IMMEDIATE`` transaction per
change, so a lesson that fails half-way leaves the knowledge base as it was; a name that exists is replaced only
when the caller says so (the interaction manager asks first), else :class:`ConflictError`; a write against a
stale version is refused the same way. Skills survive a restart: the next session reads them from here.

The store keeps JSON and names; what a skill means is :mod:`app.workcell.skills`' (the store imports no stage).
"""

from __future__ import annotations

import json
import re
import sqlite3
from dataclasses import dataclass
from typing import Any

from app.errors import ConflictError, NotFoundError, SketchbotInputError
from app.store.sqlite import SQLiteStore, _now

_SCHEMA = """
CREATE TABLE IF NOT EXISTS skills (
    name TEXT PRIMARY KEY,             -- normalised: lower case, single spaces
    created_at TEXT NOT NULL,
    updated_at TEXT NOT NULL,
    record TEXT NOT NULL,              -- JSON skill record
    version INTEGER NOT NULL DEFAULT 1
);
"""


def skill_key(name: str) -> str:
    """The name a skill is stored under: "Sort  by Colour" and "sort by colour" are one skill."""
    key = re.sub(r"\s+", " ", name).strip().lower()
    if not key:
        raise SketchbotInputError("a skill needs a name", field="name")
    return key


@dataclass(frozen=True)
class SkillRow:
    name: str
    created_at: str
    updated_at: str
    record: dict[str, Any]
    version: int


class SkillStore(SQLiteStore):
    """Taught skills by name (module docstring)."""

    ARTEFACT_FOLDER = "skills"  # no files: the records are the rows

    def _prepare(self, db: sqlite3.Connection) -> None:
        db.executescript(_SCHEMA)

    def put(
        self, name: str, record: dict[str, Any], *, replace: bool = False, expected_version: int | None = None
    ) -> SkillRow:
        """Store ``record`` under ``name``. A name that exists: :class:`ConflictError` unless ``replace`` (and, with
        ``expected_version``, unless the stored version is that one)."""
        key, now = skill_key(name), _now()
        return self._write(
            lambda db: _put_row(db, key, record, now, replace=replace, expected_version=expected_version,
                                advice="replace it or choose another name")
        )  # fmt: skip

    def put_many(self, records: list[tuple[str, dict[str, Any]]], *, replace: bool = False) -> list[SkillRow]:
        """Store every ``(name, record)`` in one transaction: all, or (a name that exists and no ``replace``, two
        of one name) none, with :class:`ConflictError`."""
        keys = [skill_key(n) for n, _ in records]
        twice = sorted({k for k in keys if keys.count(k) > 1})
        if twice:
            raise ConflictError(f"two skills are named {twice[0]!r} in one import")
        now = _now()
        return self._write(
            lambda db: [
                _put_row(db, key, record, now, replace=replace, advice="import with replace")
                for key, (_, record) in zip(keys, records, strict=True)
            ]
        )

    def get(self, name: str) -> SkillRow:
        key = skill_key(name)
        rows = self._read("SELECT name, created_at, updated_at, record, version FROM skills WHERE name = ?", (key,))
        if not rows:
            raise NotFoundError(f"no skill named {key!r}")
        r = rows[0]
        return SkillRow(r[0], r[1], r[2], json.loads(r[3]), r[4])

    def all(self) -> list[SkillRow]:
        rows = self._read("SELECT name, created_at, updated_at, record, version FROM skills ORDER BY name")
        return [SkillRow(r[0], r[1], r[2], json.loads(r[3]), r[4]) for r in rows]

    def delete(self, name: str) -> None:
        key = skill_key(name)

        def remove(db: sqlite3.Connection) -> None:
            if db.execute("DELETE FROM skills WHERE name = ?", (key,)).rowcount == 0:
                raise NotFoundError(f"no skill named {key!r}")

        self._write(remove)

    def rename(self, name: str, new_name: str, *, new_key: str | None = None) -> SkillRow:
        """Move a skill to a free name (its record's ``name`` follows); ConflictError if the new name is taken.
        ``new_key``: the name it is stored under from now on, when that is not ``new_name`` itself (a command's
        key: "sort by color" for "Sort the bottles by colour")."""
        key, new_key = skill_key(name), skill_key(new_key if new_key is not None else new_name)
        now = _now()

        def move(db: sqlite3.Connection) -> SkillRow:
            row = db.execute("SELECT created_at, record, version FROM skills WHERE name = ?", (key,)).fetchone()
            if row is None:
                raise NotFoundError(f"no skill named {key!r}")
            if new_key != key and db.execute("SELECT 1 FROM skills WHERE name = ?", (new_key,)).fetchone():
                raise ConflictError(f"a skill named {new_key!r} exists already", name=new_key)
            record = {**json.loads(row[1]), "name": new_name.strip()}
            db.execute("DELETE FROM skills WHERE name = ?", (key,))
            db.execute(
                "INSERT INTO skills (name, created_at, updated_at, record, version) VALUES (?, ?, ?, ?, ?)",
                (new_key, row[0], now, json.dumps(record, sort_keys=True), row[2] + 1),
            )
            return SkillRow(new_key, row[0], now, record, row[2] + 1)

        return self._write(move)


def _put_row(
    db: sqlite3.Connection,
    key: str,
    record: dict[str, Any],
    now: str,
    *,
    replace: bool,
    expected_version: int | None = None,
    advice: str,
) -> SkillRow:
    """Insert or (``replace``, at ``expected_version`` when given) update one skill inside a transaction."""
    body = json.dumps(record, sort_keys=True)
    row = db.execute("SELECT created_at, version FROM skills WHERE name = ?", (key,)).fetchone()
    if row is None:
        db.execute(
            "INSERT INTO skills (name, created_at, updated_at, record, version) VALUES (?, ?, ?, ?, 1)",
            (key, now, now, body),
        )
        return SkillRow(key, now, now, record, 1)
    if not replace:
        raise ConflictError(f"a skill named {key!r} exists already; {advice}", name=key)
    if expected_version is not None and row[1] != expected_version:
        raise ConflictError(f"skill {key!r} changed meanwhile (version {row[1]}, not {expected_version})")
    db.execute("UPDATE skills SET updated_at = ?, record = ?, version = version + 1 WHERE name = ?", (now, body, key))
    return SkillRow(key, row[0], now, record, row[1] + 1)

