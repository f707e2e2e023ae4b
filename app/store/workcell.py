"""Workcell runs in the same SQLite database as the scenes (WAL); camera snapshots as files beside it.

A *run* is one workcell session: the scenario it started from, its seed, every request it was given (commands
and disturbances, numbered in the order the store received them) and its run record (JSON, the session's own
account: DES events, plans, V(k), outcome), which the session rewrites as it goes. Camera snapshots of key
moments are artefacts: PNG files under ``<data dir>/workcell/<run id>/``.

The discipline is the scene store's (:mod:`app.store.scenes`), for the same reasons:

- **Nothing is lost to a concurrent writer.** Request numbers are claimed inside one ``BEGIN IMMEDIATE``
  transaction (``MAX(n) + 1``), so two writers appending to one run get two numbers, never one each. The run
  record has a version: :meth:`WorkcellStore.save_record` with ``expected_version`` moves it from that version
  to the next or raises :class:`ConflictError` (a stale writer re-reads and tries again); without it, the
  write is last-writer-wins but still one whole record, never a mix of two.
- **A file a row points at is complete and never rewritten.** A snapshot is written under a name no other
  write uses (``<n>-<random>-<name>``), flushed to disk, and only then is its row inserted; a failed insert
  deletes the file. :meth:`WorkcellStore.sweep` removes files no row points at (a crash between the two).
- **Storage failures are reported, not masked:** a full disk, an I/O error or a read-only folder raises
  :class:`StorageUnavailableError` (HTTP 503), and the next call starts on a fresh connection.

The scene store has no PostgreSQL back end, so neither has this one.
"""

from __future__ import annotations

import contextlib
import json
import logging
import os
import re
import secrets
import sqlite3
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

from app.errors import ConflictError, NotFoundError, StorageUnavailableError
from app.store.sqlite import SQLiteStore, _fsync_dir, _now, _storage_error

log = logging.getLogger("sketchbot.store.workcell")
T = TypeVar("T")

ARTEFACT_FOLDER = "workcell"

_SCHEMA = """
CREATE TABLE IF NOT EXISTS workcell_runs (
    id TEXT PRIMARY KEY,
    created_at TEXT NOT NULL,
    updated_at TEXT NOT NULL,
    scenario TEXT NOT NULL,
    seed INTEGER NOT NULL,
    status TEXT NOT NULL,              -- live | closed
    record TEXT NOT NULL,              -- JSON run record, as the session last wrote it
    version INTEGER NOT NULL DEFAULT 1 -- bumped by every record write
);
CREATE TABLE IF NOT EXISTS workcell_requests (
    run_id TEXT NOT NULL REFERENCES workcell_runs(id),
    n INTEGER NOT NULL,
    created_at TEXT NOT NULL,
    kind TEXT NOT NULL,                -- command | disturbance
    body TEXT NOT NULL,                -- JSON: the request as accepted
    outcome TEXT,                      -- JSON: how it ended, once it has
    PRIMARY KEY (run_id, n)
);
CREATE TABLE IF NOT EXISTS workcell_snapshots (
    run_id TEXT NOT NULL REFERENCES workcell_runs(id),
    n INTEGER NOT NULL,
    created_at TEXT NOT NULL,
    name TEXT NOT NULL,                -- what the picture shows, e.g. "start", "after-1"
    file TEXT NOT NULL,                -- file name in the run's folder
    PRIMARY KEY (run_id, n)
);
"""

RUN_STATUSES = ("live", "closed")
REQUEST_KINDS = ("command", "disturbance")
_SNAPSHOT_NAME = re.compile(r"^[A-Za-z0-9_-]{1,64}$")


@dataclass(frozen=True)
class RunRow:
    id: str
    created_at: str
    updated_at: str
    scenario: str
    seed: int
    status: str
    record: dict[str, Any]
    version: int


@dataclass(frozen=True)
class RequestRow:
    run_id: str
    n: int
    created_at: str
    kind: str
    body: dict[str, Any]
    outcome: dict[str, Any] | None


@dataclass(frozen=True)
class SnapshotRow:
    run_id: str
    n: int
    created_at: str
    name: str
    file: str


class WorkcellStore(SQLiteStore):
    """Thread-safe store of workcell runs (the connection discipline of :class:`SQLiteStore`, on the scenes'
    database file)."""

    ARTEFACT_FOLDER = ARTEFACT_FOLDER
    log = log

    def _prepare(self, db: sqlite3.Connection) -> None:
        db.executescript(_SCHEMA)

    # --- runs -------------------------------------------------------------------------------
    @staticmethod
    def new_id() -> str:
        return secrets.token_hex(8)

    def create_run(self, scenario: str, seed: int, record: dict[str, Any], run_id: str | None = None) -> RunRow:
        run_id = run_id or self.new_id()
        now = _now()

        def insert(db: sqlite3.Connection) -> None:
            db.execute(
                "INSERT INTO workcell_runs (id, created_at, updated_at, scenario, seed, status, record, version)"
                " VALUES (?, ?, ?, ?, ?, 'live', ?, 1)",
                (run_id, now, now, scenario, seed, json.dumps(record)),
            )

        try:
            self._write(insert)
        except sqlite3.IntegrityError:
            raise ConflictError(f"workcell run {run_id} exists already") from None
        return RunRow(run_id, now, now, scenario, seed, "live", record, 1)

    def get_run(self, run_id: str) -> RunRow:
        rows = self._read(
            "SELECT id, created_at, updated_at, scenario, seed, status, record, version FROM workcell_runs"
            " WHERE id = ?",
            (run_id,),
        )
        if not rows:
            raise NotFoundError(f"no workcell run {run_id!r}")
        r = rows[0]
        return RunRow(r[0], r[1], r[2], r[3], r[4], r[5], json.loads(r[6]), r[7])

    def save_record(
        self, run_id: str, record: dict[str, Any], *, expected_version: int | None = None, status: str | None = None
    ) -> int:
        """Replace the run record (and the status, if given); returns the new version.

        With ``expected_version``, ConflictError unless the stored version is that one (a stale writer)."""
        if status is not None and status not in RUN_STATUSES:
            raise ValueError(f"unknown run status {status!r}")
        data = json.dumps(record)

        def update(db: sqlite3.Connection) -> int:
            row = db.execute("SELECT version FROM workcell_runs WHERE id = ?", (run_id,)).fetchone()
            if row is None:
                raise NotFoundError(f"no workcell run {run_id!r}")
            if expected_version is not None and row[0] != expected_version:
                raise ConflictError(
                    f"workcell run {run_id} changed (version {row[0]}, expected {expected_version}); read it again"
                )
            db.execute(
                "UPDATE workcell_runs SET record = ?, version = version + 1, updated_at = ?,"
                " status = COALESCE(?, status) WHERE id = ?",
                (data, _now(), status, run_id),
            )
            return int(row[0]) + 1

        return self._write(update)

    def close_run(self, run_id: str) -> None:
        def update(db: sqlite3.Connection) -> None:
            db.execute("UPDATE workcell_runs SET status = 'closed', updated_at = ? WHERE id = ?", (_now(), run_id))

        self._write(update)

    def close_live_runs(self) -> int:
        """Mark closed every run still live: at start-up, the sessions of a process that stopped are gone."""
        return self._write(
            lambda db: (
                db.execute(
                    "UPDATE workcell_runs SET status = 'closed', updated_at = ? WHERE status = 'live'", (_now(),)
                ).rowcount
            )
        )

    def run_ids(self, limit: int = 100) -> list[str]:
        return [r[0] for r in self._read("SELECT id FROM workcell_runs ORDER BY created_at DESC LIMIT ?", (limit,))]

    def count_runs(self) -> int:
        return int(self._read("SELECT COUNT(*) FROM workcell_runs")[0][0])

    # --- requests (commands and disturbances) -----------------------------------------------
    def add_request(self, run_id: str, kind: str, body: dict[str, Any]) -> int:
        """Record a request before it runs; its number, claimed in the database (gapless per run)."""
        if kind not in REQUEST_KINDS:
            raise ValueError(f"unknown request kind {kind!r}")

        def insert(db: sqlite3.Connection) -> int:
            if db.execute("SELECT 1 FROM workcell_runs WHERE id = ?", (run_id,)).fetchone() is None:
                raise NotFoundError(f"no workcell run {run_id!r}")
            n = int(
                db.execute(
                    "SELECT COALESCE(MAX(n), 0) + 1 FROM workcell_requests WHERE run_id = ?", (run_id,)
                ).fetchone()[0]
            )
            db.execute(
                "INSERT INTO workcell_requests (run_id, n, created_at, kind, body) VALUES (?, ?, ?, ?, ?)",
                (run_id, n, _now(), kind, json.dumps(body)),
            )
            return n

        return self._write(insert)

    def finish_request(self, run_id: str, n: int, outcome: dict[str, Any]) -> None:
        def update(db: sqlite3.Connection) -> None:
            cur = db.execute(
                "UPDATE workcell_requests SET outcome = ? WHERE run_id = ? AND n = ?", (json.dumps(outcome), run_id, n)
            )
            if cur.rowcount != 1:
                raise NotFoundError(f"workcell run {run_id} has no request {n}")

        self._write(update)

    def requests(self, run_id: str) -> list[RequestRow]:
        self.get_run(run_id)  # 404 for an unknown run
        return [
            RequestRow(r[0], r[1], r[2], r[3], json.loads(r[4]), json.loads(r[5]) if r[5] else None)
            for r in self._read(
                "SELECT run_id, n, created_at, kind, body, outcome FROM workcell_requests WHERE run_id = ? ORDER BY n",
                (run_id,),
            )
        ]

    # --- snapshots --------------------------------------------------------------------------
    def add_snapshot(self, run_id: str, name: str, png: bytes) -> SnapshotRow:
        """Keep a camera picture of the run: the file first (flushed), then the row that points at it."""
        if not _SNAPSHOT_NAME.match(name):
            raise ValueError(f"snapshot name {name!r}: letters, digits, - and _ only, at most 64")
        self.get_run(run_id)
        folder = self.artefact_root / run_id
        token = secrets.token_hex(6)
        file_name = f"{token}-{name}.png"
        try:
            folder.mkdir(parents=True, exist_ok=True)
            tmp = folder / f".{file_name}.tmp"
            with open(tmp, "wb") as fh:
                fh.write(png)
                if self.durable:
                    fh.flush()
                    os.fsync(fh.fileno())
            os.replace(tmp, folder / file_name)
            if self.durable:
                _fsync_dir(folder)
        except OSError as exc:
            with contextlib.suppress(OSError):
                (folder / f".{file_name}.tmp").unlink()
            problem = _storage_error(exc)
            if problem is None:
                raise
            raise problem from exc
        now = _now()

        def insert(db: sqlite3.Connection) -> int:
            n = int(
                db.execute(
                    "SELECT COALESCE(MAX(n), 0) + 1 FROM workcell_snapshots WHERE run_id = ?", (run_id,)
                ).fetchone()[0]
            )
            db.execute(
                "INSERT INTO workcell_snapshots (run_id, n, created_at, name, file) VALUES (?, ?, ?, ?, ?)",
                (run_id, n, now, name, file_name),
            )
            return n

        try:
            n = self._write(insert)
        except BaseException:
            (folder / file_name).unlink(missing_ok=True)  # no row points at it
            raise
        return SnapshotRow(run_id, n, now, name, file_name)

    def snapshots(self, run_id: str) -> list[SnapshotRow]:
        self.get_run(run_id)
        return [
            SnapshotRow(*r)
            for r in self._read(
                "SELECT run_id, n, created_at, name, file FROM workcell_snapshots WHERE run_id = ? ORDER BY n",
                (run_id,),
            )
        ]

    def snapshot_path(self, run_id: str, n: int) -> Path:
        rows = self._read("SELECT file FROM workcell_snapshots WHERE run_id = ? AND n = ?", (run_id, n))
        if not rows:
            self.get_run(run_id)
            raise NotFoundError(f"workcell run {run_id} has no snapshot {n}")
        path = self.artefact_root / run_id / rows[0][0]
        if not path.is_file():
            raise StorageUnavailableError(f"the file of snapshot {n} of workcell run {run_id} is missing")
        return path

    # --- start-up ---------------------------------------------------------------------------
    def sweep(self) -> list[Path]:
        """Remove snapshot files no row points at (a crash between file and row) and ``.tmp`` leftovers."""
        referenced = {(r[0], r[1]) for r in self._read("SELECT run_id, file FROM workcell_snapshots")}
        removed: list[Path] = []
        if not self.artefact_root.is_dir():
            return removed
        for run_dir in sorted(self.artefact_root.iterdir()):
            if not run_dir.is_dir():
                continue
            for entry in sorted(run_dir.iterdir()):
                if (run_dir.name, entry.name) not in referenced and entry.is_file():
                    entry.unlink(missing_ok=True)
                    removed.append(entry)
            with contextlib.suppress(OSError):
                run_dir.rmdir()  # only when empty
        for leftover in removed:
            log.warning("removed %s, left over from an interrupted write", leftover)
        return removed
