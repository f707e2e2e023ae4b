"""Data model of the scene stage: placed object instances with provenance, and the rasters.

Pixel boxes are (x, y, w, h) in scene pixels, origin top-left, y down.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from app.records import record_of


@dataclass(frozen=True)
class Provenance:
    """Where an image came from and under which licence it may be used."""

    source: str  # "openmoji", "abstract-scenes", "sketchbot", "openverse", "wikimedia", "folder"
    asset_id: str
    title: str
    licence: str
    attribution: str
    url: str | None = None
    author: str | None = None

    def to_dict(self) -> dict[str, object]:
        return record_of(self)


@dataclass(frozen=True)
class ObjectInstance:
    """One object of the layout, bound to an image and placed in pixels."""

    id: str
    label: str
    box_px: tuple[int, int, int, int]
    z: int
    flip: bool
    asset: Provenance
    verified: bool  # passed S1 (detect + compare affirmative) or is a curated library asset
    colour: str | None = None
    facing: str | None = None  # the side the object faces as drawn (its picture's, mirrored by flip); None: no side
    # the canvas rectangle (x, y, w, h px) the picture is seen in, None: all of it (an occupant seen through a
    # vehicle's window, app.scene.occupants)
    clip_px: tuple[int, int, int, int] | None = None

    def to_dict(self) -> dict[str, object]:
        return record_of(self)


@dataclass
class Scene:
    """A composed scene.

    ``raster`` is the greyscale line-art scene (uint8, H x W, white paper = 255) the motion stage
    binarises; ``preview`` the colour picture (uint8, H x W x 3); ``masks`` each object's visible
    silhouette after occlusion (bool, H x W); ``trace`` the supervisor events executed, in order;
    ``missing`` the labels for which no image was found (reported, never substituted).
    """

    width: int
    height: int
    context: str
    seed: int
    instances: list[ObjectInstance]
    raster: np.ndarray
    preview: np.ndarray
    masks: dict[str, np.ndarray] = field(default_factory=dict)
    trace: list[str] = field(default_factory=list)
    missing: list[str] = field(default_factory=list)
    background: Provenance | None = None
    #: instance id -> the picture it was drawn from (app.scene.verified.VerifiedImage), so that edits re-use the
    #: exact image; not part of to_dict(). A scene rebuilt without it is edited from its assets' ids.
    pictures: dict[str, object] = field(default_factory=dict, repr=False)
    #: pixels of each object's whole silhouette, before occlusion and the canvas edge (masks / this = the share
    #: of the object a viewer sees)
    silhouette_px: dict[str, int] = field(default_factory=dict)

    def instance(self, object_id: str) -> ObjectInstance:
        for o in self.instances:
            if o.id == object_id:
                return o
        raise KeyError(object_id)

    def visible_share(self, object_id: str) -> float:
        """The share of the object's silhouette a viewer sees (0 when hidden or off the canvas)."""
        whole = self.silhouette_px.get(object_id, 0)
        mask = self.masks.get(object_id)
        return float(mask.sum()) / whole if whole and mask is not None else 0.0

    def to_dict(self) -> dict[str, object]:
        return {
            "width": self.width,
            "height": self.height,
            "context": self.context,
            "seed": self.seed,
            "objects": [o.to_dict() for o in self.instances],
            "trace": list(self.trace),
            "missing": list(self.missing),
            "background": self.background.to_dict() if self.background else None,
        }
