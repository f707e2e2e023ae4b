"""``sketchbot tactile``: slip detection on tactile arrays (chapter 5).

The tactile-core branch owns this module (the ``detect`` command); this minimal registration lets the cell's
``simulate`` (app/cli/tactile_simulate.py) stand until the two are merged.
"""

from __future__ import annotations

import typer

from app.cli._app import cli

tactile = typer.Typer(help="Slip detection and slip velocity from tactile arrays (chapter 5).", no_args_is_help=True)
cli.add_typer(tactile, name="tactile")
