"""Scene-test inputs: hand-made layouts and descriptions, so the scene stage is tested on its own."""

from __future__ import annotations

from app.language.model import Description, Entity, RelationFrame
from app.layout.drm import scene_drm
from app.layout.model import Layout, LayoutObject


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
