"""``sketchbot frames [TEXT] [--batch FILE]``: entities, relation frames and context of descriptions.

One TEXT prints one JSON document (bad input: a message and exit code 2). ``--batch FILE`` (``-`` for standard
input) reads one description per line and prints JSON Lines, one output line per input line in order; a line
that fails gives ``{"text": ..., "error": ...}`` and the batch goes on.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Annotated

import typer

from app.cli._app import cli, fail, guarded, load_settings
from app.errors import SketchbotInputError


@cli.command("frames")
@guarded
def frames(
    text: Annotated[str | None, typer.Argument(help="A scene description in English.")] = None,
    batch: Annotated[
        Path | None, typer.Option("--batch", help="A file with one description per line ('-' = stdin).")
    ] = None,
) -> None:
    """Print the entities, relation frames and context the language stage reads from descriptions."""
    from app.language import parse_description, parse_descriptions
    from app.scene import EmbeddedLibrary

    settings = load_settings()
    # the labels the embedded library draws, as the pipeline passes them: the language stage reads no library
    pictured = frozenset(EmbeddedLibrary(settings.library_dir).label_names())
    words = {"max_chars": settings.max_text_chars, "model": settings.spacy_model, "pictured": pictured}
    if (text is None) == (batch is None):
        raise fail("give either a TEXT or --batch FILE")
    if text is not None:
        typer.echo(json.dumps(parse_description(text, **words).to_dict(), indent=2, ensure_ascii=False))
        return
    assert batch is not None
    if str(batch) == "-":
        raw = sys.stdin.read()
    else:
        try:
            raw = batch.read_text(encoding="utf-8")
        except UnicodeDecodeError as exc:
            raise SketchbotInputError(f"{batch} is not UTF-8 text: {exc.reason}") from None
    lines = raw.splitlines()
    for line, result in zip(lines, parse_descriptions(lines, **words), strict=True):
        if isinstance(result, SketchbotInputError):
            record: dict[str, object] = {"text": line, "error": result.detail}
        else:
            record = result.to_dict()
        typer.echo(json.dumps(record, ensure_ascii=False))
