"""Motion stage (section 4.4.4): scene raster -> strokes (binarization, centrelines, outlines, hatching) ->
pen paths (merging, ordering, seams) -> IRB 120 trajectories -> exports and a simulated drawing."""

from app.motion.binarize import ExtractParams, binarize
from app.motion.model import A4_LANDSCAPE_MM, Drawing
from app.motion.paths import PathParams, TimeModel, drawing_stats, load_solvers, merge_strokes, plan_paths
from app.motion.robot import IRB120, RobotConfig, Trajectory, fit_drawing, plan_trajectory
from app.motion.strokes import extract_drawing

__all__ = [
    "A4_LANDSCAPE_MM",
    "Drawing",
    "ExtractParams",
    "IRB120",
    "PathParams",
    "RobotConfig",
    "TimeModel",
    "Trajectory",
    "binarize",
    "drawing_stats",
    "extract_drawing",
    "fit_drawing",
    "load_solvers",
    "merge_strokes",
    "plan_paths",
    "plan_trajectory",
]
