"""The SQLite discipline every store of sketchbot shares (scenes, workcell runs): one database file in the data
directory, one connection per store guarded by a lock, WAL, ``BEGIN IMMEDIATE`` transactions, and storage
failures (a full disk, a read-only folder, a damaged file) turned into :class:`StorageUnavailableError` with the
connection dropped, so that the next call starts afresh. The reasons are in :mod:`app.store.scenes`."""

from __future__ import annotations

import contextlib
import errno
import logging
import os
import secrets
import sqlite3
import threading
from collections.abc import Callable, Iterator
from datetime import UTC, datetime
from pathlib import Path
from typing import Any, TypeVar

from app.errors import SketchbotError, StorageUnavailableError

T = TypeVar("T")

#: The one database file of the data directory (scenes and workcell runs: one file, one backup).
DATABASE_NAME = "sketchbot.sqlite3"

#: errno values that mean "the storage cannot take this write now" rather than a bug of ours.
_STORAGE_ERRNOS = {errno.ENOSPC, errno.EDQUOT, errno.EROFS, errno.EIO, errno.EACCES, errno.EPERM, errno.EFBIG}


def _now() -> str:
    return datetime.now(UTC).isoformat(timespec="milliseconds")


def _storage_error(exc: BaseException) -> StorageUnavailableError | None:
    """The storage failure ``exc`` stands for, or None when it is something else (a bug)."""
    if isinstance(exc, StorageUnavailableError):
        return exc
    if isinstance(exc, sqlite3.OperationalError | sqlite3.DatabaseError) and not isinstance(
        exc, sqlite3.IntegrityError | sqlite3.ProgrammingError
    ):
        return StorageUnavailableError(f"the database cannot be used: {exc}")
    if isinstance(exc, OSError) and exc.errno in _STORAGE_ERRNOS:
        return StorageUnavailableError(f"the scene files cannot be written: {exc.strerror or exc}")
    return None


def check_writable(data_dir: Path) -> None:
    """Raise :class:`StorageUnavailableError` unless files can be created in ``data_dir`` and ``scenes/``.

    Run before serving, so a read-only data directory stops the server with one clear line instead
    of a traceback on the first request."""
    data_dir = Path(data_dir)
    try:
        data_dir.mkdir(parents=True, exist_ok=True)
        for folder in (data_dir, data_dir / "scenes"):
            folder.mkdir(exist_ok=True)
            probe = folder / f".write-probe-{secrets.token_hex(4)}"
            probe.write_bytes(b"")
            probe.unlink()
    except OSError as exc:
        raise StorageUnavailableError(
            f"the data directory {data_dir} is not writable ({exc.strerror or exc}); "
            "set SKETCHBOT_DATA_DIR to a folder sketchbot may write to"
        ) from None


def _fsync_dir(path: Path) -> None:
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


class SQLiteStore:
    """A store on the data directory's database: thread-safe, one connection guarded by a lock (SQLite
    serialises writers anyway, also across processes). Subclasses name their artefact folder and create their
    tables in :meth:`_prepare`."""

    #: The folder of the data directory that holds this store's files.
    ARTEFACT_FOLDER = "scenes"
    log = logging.getLogger("sketchbot.store")

    def __init__(self, data_dir: Path, *, durable: bool = True) -> None:
        """``durable``: flush files and folders to disk before a record is committed (tests of the
        store's logic may turn it off for speed; a kill -9 loses nothing either way, a power cut would)."""
        self.data_dir = Path(data_dir)
        self.artefact_root = self.data_dir / self.ARTEFACT_FOLDER
        self.database_path = self.data_dir / DATABASE_NAME
        self.durable = durable
        check_writable(self.data_dir)
        self._lock = threading.Lock()
        self._db: sqlite3.Connection | None = None
        self._closed = False
        with self._lock:
            self._storage(self._connect)

    # --- connection ------------------------------------------------------------------------
    def _prepare(self, db: sqlite3.Connection) -> None:
        """Create this store's tables (and migrate old ones) on a fresh connection."""
        raise NotImplementedError

    def _connect(self) -> sqlite3.Connection:
        db = sqlite3.connect(self.database_path, check_same_thread=False, isolation_level=None, timeout=30)
        try:
            db.execute("PRAGMA journal_mode=WAL")
            db.execute("PRAGMA synchronous=FULL" if self.durable else "PRAGMA synchronous=NORMAL")
            db.execute("PRAGMA foreign_keys=ON")
            self._prepare(db)
        except BaseException:
            db.close()
            raise
        self._db = db
        return db

    def _storage(self, fn: Callable[[], T]) -> T:
        """Run ``fn`` (under ``self._lock``), turning storage failures into StorageUnavailableError.

        After such a failure the connection is dropped, so the next call starts afresh: SQLite may
        have rolled the transaction back on its own, and a connection that hit an I/O error is not
        to be trusted."""
        try:
            return fn()
        except SketchbotError:
            raise
        except Exception as exc:
            problem = _storage_error(exc)
            if problem is None:
                raise
            self.log.error("storage unavailable: %s", exc)
            if self._db is not None:
                with contextlib.suppress(sqlite3.Error):
                    self._db.close()
                self._db = None
            raise problem from exc

    @property
    def db(self) -> sqlite3.Connection:
        if self._closed:  # a worker still running after shutdown must not reopen the database
            raise StorageUnavailableError("the store is closed (the server is stopping)")
        return self._db if self._db is not None else self._connect()

    @contextlib.contextmanager
    def _transaction(self) -> Iterator[sqlite3.Connection]:
        """BEGIN IMMEDIATE … COMMIT; on failure a rollback that never hides the original error."""
        db = self.db
        db.execute("BEGIN IMMEDIATE")
        try:
            yield db
            db.execute("COMMIT")
        except BaseException:
            # SQLite rolls back by itself on some errors (a full disk); rolling back again would
            # raise "cannot rollback - no transaction is active" and mask the real cause.
            if db.in_transaction:
                with contextlib.suppress(sqlite3.Error):
                    db.execute("ROLLBACK")
            raise

    def _write(self, fn: Callable[[sqlite3.Connection], T]) -> T:
        """``fn(db)`` in one transaction, under the lock."""

        def run() -> T:
            with self._transaction() as db:
                return fn(db)

        with self._lock:
            return self._storage(run)

    def _read(self, sql: str, params: tuple[object, ...] = ()) -> list[tuple[Any, ...]]:
        with self._lock:
            return self._storage(lambda: self.db.execute(sql, params).fetchall())

    def close(self) -> None:
        with self._lock:
            self._closed = True
            if self._db is not None:
                with contextlib.suppress(sqlite3.Error):
                    self._db.close()
                self._db = None
