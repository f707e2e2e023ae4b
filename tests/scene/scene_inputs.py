"""Scene-test inputs: hand-made layouts and descriptions, so the scene stage is tested on its own."""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path

from app.language.model import Description, Entity, RelationFrame
from app.layout.drm import scene_drm
from app.layout.model import Layout, LayoutObject
from app.scene.library import EmbeddedLibrary


def make_scene_input(
    objects: list[tuple[str, str, tuple[float, float, float, float], int]],
    frames: tuple[RelationFrame, ...] = (),
    context: str = "indoor",
    text: str = "test scene",
    properties: dict[str, tuple[str, ...]] | None = None,
) -> tuple[Layout, Description]:
    """A layout and description from (id, label, box, z) tuples: the DRM is the description's, the placement
    order the given order."""
    properties = properties or {}
    ents = tuple(Entity(i, lab, lab, properties.get(i, ())) for i, lab, _, _ in objects)
    desc = Description(text, ents, frames, context)
    sd = scene_drm(desc)
    lay = Layout(text, context, [LayoutObject(i, lab, box, z, properties=properties.get(i, ())) for i, lab, box, z in
                                 objects], [], order=[o[0] for o in objects], drm=sd.drm[1:, 1:].copy(),
                 drm_nodes=list(sd.nodes[1:]), context_drm=sd.drm)
    return lay, desc


def one_picture_library(folder: Path, label: str, box: tuple[float, float, float, float],
                        variants: Sequence[dict]) -> EmbeddedLibrary:
    """A library written to ``folder`` and loaded: one svg (a rectangle filling ``box`` inside its outline), drawn
    as an ordinary entry "x" of ``label`` and as each of ``variants`` (keys that override the entry's: another id,
    rank, pose, windows...)."""
    x, y, w, h = box
    svg = ('<svg viewBox="0 0 72 72" xmlns="http://www.w3.org/2000/svg">'
           f'<rect x="{x + 1:g}" y="{y + 1:g}" width="{w - 2:g}" height="{h - 2:g}"/></svg>')
    (folder / "assets").mkdir()
    (folder / "assets" / "x.svg").write_text(svg, encoding="utf-8")
    entry = {"id": "x", "labels": [label], "rank": 0, "title": "x", "source": "sketchbot", "licence": "MIT",
             "attribution": "a", "url": None, "files": {"line": "assets/x.svg", "colour": "assets/x.svg"},
             "format": "svg", "box": list(box)}
    index = {"labels": {label: {"synonyms": [], "tags": []}}, "assets": [entry, *({**entry, **v} for v in variants)]}
    (folder / "library.json").write_text(json.dumps(index), encoding="utf-8")
    return EmbeddedLibrary(folder)
