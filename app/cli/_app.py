"""The one typer application every command module registers on, and its error handling.

Exit codes (DESIGN.md): 0 success, 2 bad input (SketchbotInputError, NotFoundError, usage),
1 internal failure. A user never sees a traceback.
"""

from __future__ import annotations

import functools
import sys
from collections.abc import Callable
from typing import TYPE_CHECKING, ParamSpec, TypeVar

import typer

from app.errors import SketchbotError

if TYPE_CHECKING:
    from app.settings import Settings

cli = typer.Typer(
    name="sketchbot",
    help="Describe a scene in plain English; get the scene, a line drawing and robot pen trajectories.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

P = ParamSpec("P")
R = TypeVar("R")


def fail(message: str, code: int = 2) -> typer.Exit:
    """Print ``message`` to stderr and return the Exit to raise."""
    typer.echo(f"error: {message}", err=True)
    return typer.Exit(code)


def load_settings() -> Settings:
    """The one validated :class:`~app.settings.Settings` of a command; a bad ``SKETCHBOT_*`` value is bad input:
    one line naming it, exit 2 (not an internal error from whichever command read it first)."""
    from pydantic import ValidationError

    from app.settings import Settings

    try:
        return Settings()
    except ValidationError as exc:
        first = exc.errors()[0]
        name = "SKETCHBOT_" + "_".join(str(part) for part in first["loc"]).upper()
        raise fail(f"{name}: {first['msg']}", 2) from None


def guarded(fn: Callable[P, R]) -> Callable[P, R]:
    """Turn sketchbot errors into a one-line message and the documented exit code."""

    @functools.wraps(fn)
    def wrapper(*args: P.args, **kwargs: P.kwargs) -> R:
        try:
            return fn(*args, **kwargs)
        except SketchbotError as exc:
            raise fail(exc.detail, exc.exit_code) from None
        except (typer.Exit, typer.Abort, KeyboardInterrupt):
            raise
        except OSError as exc:  # unreadable input file, full disk: say which
            raise fail(f"{exc.strerror or exc}: {exc.filename or ''}".strip(": "), 2) from None
        except Exception as exc:  # a bug: still no traceback for the user, but exit 1
            print(f"internal error: {type(exc).__name__}: {exc}", file=sys.stderr)
            raise typer.Exit(1) from None

    return wrapper
