"""Command-line interface: thin typer commands over the pipeline and the stage packages.

Each module of this package registers its commands on :data:`app.cli._app.cli` when imported.
"""

from __future__ import annotations

from app.cli import (  # noqa: F401 - imported for their registrations
    des,
    language,
    main,
    motion,
    tactile,
    tactile_simulate,
    workcell,
    worker,
)
from app.cli._app import cli

__all__ = ["cli", "run"]


def run() -> None:
    cli()
