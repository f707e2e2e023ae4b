"""Layout stage: DRM ordering, context inference, learned spatial priors and placement (section 4.4.2).

Entry points: :func:`plan_layout`, :func:`apply_edit` (edits), :func:`check_relations`; the task-planner side
of the DRM (eq. 2.3-2.9) is in :mod:`app.des.drm` (re-exported by :mod:`app.layout.drm`).
"""

from app.layout.context import ContextPrior, infer_context
from app.layout.drm import (
    CONTEXT_NODE,
    DRMConflict,
    DRMMonitor,
    MonitorStep,
    SceneDRM,
    close_drm,
    drm_error,
    drm_order,
    f_drm,
    initial_drm,
    lyapunov,
    scene_drm,
    subtask_order,
    task_drm,
)
from app.layout.incremental import apply_edit, edited_description
from app.layout.model import A4_LANDSCAPE_ASPECT, Layout, LayoutObject, RelationCheck
from app.layout.placement import plan_layout
from app.layout.predicates import check_relations, violation
from app.layout.priors import SpatialPriors
from app.layout.sampler import PlacementParams

__all__ = [
    "A4_LANDSCAPE_ASPECT",
    "CONTEXT_NODE",
    "ContextPrior",
    "DRMConflict",
    "DRMMonitor",
    "Layout",
    "LayoutObject",
    "MonitorStep",
    "PlacementParams",
    "RelationCheck",
    "SceneDRM",
    "SpatialPriors",
    "apply_edit",
    "check_relations",
    "close_drm",
    "drm_error",
    "drm_order",
    "edited_description",
    "f_drm",
    "infer_context",
    "initial_drm",
    "lyapunov",
    "plan_layout",
    "scene_drm",
    "subtask_order",
    "task_drm",
    "violation",
]
