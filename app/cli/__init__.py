"""Command-line interface: thin typer commands over the pipeline and the stage packages.

Each module of this package registers its commands on :data:`app.cli._app.cli` when imported.
"""

from __future__ import annotations

from app.cli import des, language, main, motion, tactile, workcell  # noqa: F401 - imported for their registrations
from app.cli._app import cli

__all__ = ["cli", "run"]


def run() -> None:
    cli()
