"""Command-line interface: thin typer commands over the pipeline and the stage packages.

Each module of this package registers its commands on :data:`app.cli._app.cli`.
"""

from __future__ import annotations

import importlib

from app.cli._app import cli

# Command modules, imported for their registrations. A missing module (a stage still being
# built) must not take the whole CLI down, so each is imported by name.
_COMMAND_MODULES = ("main", "language", "des", "motion")

for _name in _COMMAND_MODULES:
    try:
        importlib.import_module(f"app.cli.{_name}")
    except ModuleNotFoundError as exc:
        if exc.name != f"app.cli.{_name}":
            raise


def main() -> None:
    cli()
