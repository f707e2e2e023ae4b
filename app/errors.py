"""Errors every stage may raise, shared by the API (problem+json) and the CLI (exit codes).

A :class:`SketchbotInputError` is the user's fault (HTTP 422 / exit code 2); anything else that
escapes a stage is ours (HTTP 500 / exit code 1) and is a bug to fix.
"""

from __future__ import annotations

import importlib
import traceback
from typing import Any


class SketchbotError(Exception):
    """Base of all errors sketchbot raises on purpose."""

    title = "Sketchbot error"
    status = 500
    exit_code = 1

    def __init__(self, detail: str, *, title: str | None = None, **extra: object) -> None:
        super().__init__(detail)
        self.detail = detail
        if title is not None:
            self.title = title
        # Extra members of the problem+json body (RFC 9457 allows extension members).
        self.extra = extra


class SketchbotInputError(SketchbotError):
    """Bad input from the user: a description, an edit, a file. HTTP 422, CLI exit code 2."""

    title = "Invalid input"
    status = 422
    exit_code = 2


class TooLargeError(SketchbotInputError):
    """An input file over its size limit (a tactile recording). HTTP 413, CLI exit code 2."""

    title = "Payload too large"
    status = 413
    exit_code = 2


class NotFoundError(SketchbotError):
    """A scene, revision or asset that does not exist. HTTP 404, CLI exit code 2."""

    title = "Not found"
    status = 404
    exit_code = 2


class ConflictError(SketchbotError):
    """The resource changed under the request (two edits of one scene raced). HTTP 409."""

    title = "Conflict"
    status = 409
    exit_code = 1


class BusyError(SketchbotError):
    """Every generation worker is taken and the queue is full. HTTP 429 with Retry-After."""

    title = "Too many requests"
    status = 429
    exit_code = 1

    def __init__(self, detail: str, retry_after_s: int = 5) -> None:
        super().__init__(detail)
        self.retry_after_s = retry_after_s


class UnavailableError(SketchbotError):
    """The service cannot do this now, through no fault of the request. HTTP 503 with Retry-After."""

    title = "Service unavailable"
    status = 503
    exit_code = 1

    def __init__(self, detail: str, *, title: str | None = None, retry_after_s: int = 30, **extra: object) -> None:
        super().__init__(detail, title=title, **extra)
        self.retry_after_s = retry_after_s


class StorageUnavailableError(UnavailableError):
    """The database or the scene files cannot be written or read (disk full, I/O error, read-only)."""

    title = "Storage unavailable"


# --- errors across a process boundary ------------------------------------------------------------------
def pack_error(exc: BaseException) -> tuple[Any, ...]:
    """An error as picklable plain data, to cross a pipe or a broker from a worker process: a
    :class:`SketchbotError` as (class, detail, attributes), so the other side raises the same class again (a
    question stays a 422 question); anything else as its traceback text (a bug, to be logged there)."""
    if isinstance(exc, SketchbotError):
        return ("sketchbot", type(exc).__module__, type(exc).__qualname__, exc.detail, dict(vars(exc)))
    return ("internal", type(exc).__name__, "".join(traceback.format_exception(exc)))


def unpack_error(packed: tuple[Any, ...]) -> SketchbotError | None:
    """The :class:`SketchbotError` :func:`pack_error` packed, as its own class; None for an ``"internal"`` one
    (the caller says what a bug in its worker becomes: ``packed[1]`` is its class name, ``packed[2]`` the
    traceback)."""
    if packed[0] != "sketchbot":
        return None
    _, module, name, detail, attributes = packed
    cls = getattr(importlib.import_module(module), name, None)
    if isinstance(cls, type) and issubclass(cls, SketchbotError):
        err = cls.__new__(cls)
        Exception.__init__(err, detail)
        vars(err).update(attributes)
        return err
    return SketchbotError(detail)

