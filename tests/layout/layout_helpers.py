"""Hand-built descriptions for the layout tests (the language stage is not needed)."""

from __future__ import annotations

from app.language.model import Description, Entity, Relation, RelationFrame


def describe(objects: list[tuple[str, str] | tuple[str, str, tuple[str, ...]]],
             frames: list[tuple[str, Relation, tuple[str, ...], int]], *, context: str | None = None,
             sentences: tuple[str, ...] = (), text: str = "test") -> Description:
    """Description from (id, label[, properties]) and (agent, relation, themes, sentence)."""
    ents = tuple(Entity(o[0], o[1], o[1], tuple(o[2]) if len(o) > 2 else ()) for o in objects)  # type: ignore[misc]
    frs = tuple(RelationFrame(a, r, t, sentence=s) for a, r, t, s in frames)
    return Description(text=text, entities=ents, frames=frs, context=context, sentences=sentences)
