"""Language stage: descriptions -> entities, relation frames and scene context; edits -> edit commands.

Entry points: :func:`parse_description`, :func:`parse_descriptions` (batched), :func:`parse_edit` and
:func:`load_nlp` (the one function that loads the spaCy model). The stage reads no settings and no environment:
the text limit (``max_chars``, by default :data:`MAX_TEXT_CHARS`) and the spaCy model (``model``, by default
:data:`DEFAULT_MODEL`) are parameters of the entry points.
"""

from __future__ import annotations

from app.language.edits import parse_edit
from app.language.model import (
    CONTEXTS,
    Description,
    EditCommand,
    EditKind,
    Entity,
    Facing,
    Relation,
    RelationFrame,
)
from app.language.nlp import DEFAULT_MODEL, load_nlp
from app.language.parser import parse_description, parse_descriptions
from app.language.text import MAX_TEXT_CHARS

__all__ = [
    "CONTEXTS",
    "DEFAULT_MODEL",
    "MAX_TEXT_CHARS",
    "Description",
    "EditCommand",
    "EditKind",
    "Entity",
    "Facing",
    "Relation",
    "RelationFrame",
    "load_nlp",
    "parse_description",
    "parse_descriptions",
    "parse_edit",
]
