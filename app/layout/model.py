"""Data model of the layout stage: where each object goes on the canvas.

Boxes are normalised to the canvas: (x, y, w, h) in [0, 1], origin top-left, y down.
``z`` is the drawing order: higher z is nearer the viewer and drawn over lower z.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from app.language.model import Relation
from app.layout.contract import DRMRecord, LayoutObjectRecord, LayoutRecord, RelationRecord
from app.layout.drm import DEPENDENT, initial_drm

#: A4 landscape, width / height.
A4_LANDSCAPE_ASPECT = 297.0 / 210.0


@dataclass(frozen=True)
class LayoutObject:
    id: str  # the entity id of the language stage
    label: str
    box: tuple[float, float, float, float]
    z: int
    facing: str | None = None  # "left" / "right": the side the object is drawn facing; None: as its picture is
    properties: tuple[str, ...] = ()

    @property
    def centre(self) -> tuple[float, float]:
        x, y, w, h = self.box
        return (x + w / 2.0, y + h / 2.0)

    def record(self) -> LayoutObjectRecord:
        return LayoutObjectRecord(id=self.id, label=self.label, box=[round(float(v), 6) for v in self.box],
                                  z=int(self.z), facing=self.facing)

    def to_dict(self) -> dict[str, object]:
        return self.record().model_dump(mode="json")


@dataclass(frozen=True)
class RelationCheck:
    """One relation of the description and whether the layout satisfies it.

    ``theme`` is one object id, or ``themes`` holds two for ``between``.
    """

    agent: str
    relation: str
    themes: tuple[str, ...]
    satisfied: bool
    why: str | None = None  # for an unsatisfied relation: why it could not hold (app.layout.predicates.why_unmet)

    def record(self) -> RelationRecord:
        both = list(self.themes) if len(self.themes) > 1 else None  # 'between' names two themes
        return RelationRecord(agent=self.agent, relation=Relation(self.relation), theme=self.themes[0],
                              satisfied=bool(self.satisfied), themes=both, why=self.why)

    def to_dict(self) -> dict[str, object]:
        return self.record().model_dump(mode="json")


@dataclass
class Layout:
    """The layout object of DESIGN.md, plus the DRM and the placement order it came from."""

    text: str
    context: str
    objects: list[LayoutObject]
    relations: list[RelationCheck]
    aspect: float = A4_LANDSCAPE_ASPECT
    drm: np.ndarray = field(default_factory=lambda: np.zeros((0, 0), dtype=np.int8))
    order: list[str] = field(default_factory=list)  # object ids in placement order, f(DRM) ascending
    context_scores: dict[str, float] = field(default_factory=dict)  # log P(context | objects)
    seed: int = 0
    drm_nodes: list[str] = field(default_factory=list)  # row / column ids of ``drm``: the object ids
    # the scene DRM of eq. 4.1-4.4 with the context as object 0 (row / column ids "@context", then drm_nodes);
    # ``drm`` is this matrix without the context row and column (same order: every object depends on it)
    context_drm: np.ndarray = field(default_factory=lambda: np.zeros((0, 0), dtype=np.int8))
    missing_assets: list[str] = field(default_factory=list)  # object ids whose label ``has_asset`` refused
    # the text's relations that named an object an edit removed, each unmet with why (kept over later edits:
    # the fidelity report says each is not shown, rather than dropping it; app.layout.incremental)
    removed: list[RelationCheck] = field(default_factory=list)

    def __post_init__(self) -> None:
        """Check that the DRM is the objects' (a stale DRM after an edit is a bug, not a layout).

        A layout made by hand with none of ``drm``, ``drm_nodes`` and ``context_drm`` gets the DRM of mutually
        independent objects (DRM_init, section 2.5.2.2), each depending on the context only.
        """
        ids = [o.id for o in self.objects]
        n = len(ids)
        if n and not self.drm_nodes and self.drm.size == 0 and self.context_drm.size == 0:
            self.drm = initial_drm(n)
            self.drm_nodes = list(ids)
            self.context_drm = initial_drm(n + 1)
            self.context_drm[1:, 0] = DEPENDENT
            self.context_drm[0, 1:] = -DEPENDENT
        if list(self.drm_nodes) != ids:
            raise ValueError(f"the layout's DRM is of {list(self.drm_nodes)}, its objects are {ids}")
        if self.drm.shape != (n, n):
            raise ValueError(f"the layout's DRM has shape {self.drm.shape}, not {(n, n)} for {n} objects")
        if self.context_drm.shape != (n + 1, n + 1):
            raise ValueError(f"the layout's context DRM has shape {self.context_drm.shape}, not {(n + 1, n + 1)} "
                             f"for {n} objects and the context")
        if len(set(self.order)) != len(self.order) or not set(self.order) <= set(ids):
            raise ValueError(f"the layout's placement order {self.order} is not an order of its objects {ids}")

    def object(self, object_id: str) -> LayoutObject:
        for o in self.objects:
            if o.id == object_id:
                return o
        raise KeyError(object_id)

    def record(self) -> LayoutRecord:
        """The stable layout contract: {text, context, objects, relations}."""
        return LayoutRecord(text=self.text, context=self.context, objects=[o.record() for o in self.objects],
                            relations=[r.record() for r in self.relations])

    def to_dict(self) -> dict[str, object]:
        return self.record().model_dump(mode="json")

    def drm_record(self) -> DRMRecord:
        return DRMRecord(ids=list(self.drm_nodes), matrix=np.asarray(self.drm).astype(int).tolist(),
                         order=list(self.order))
