"""The simulated drawing: what the pen tip draws, computed from the trajectory's joint angles.

Each waypoint's joint angles go through the URDF forward kinematics to the pen tip; where consecutive tips lie on
the paper plane (within ``contact_mm``) the pen draws the segment between them. The image therefore proves the
trajectory (IK branches, paper pose, tool length), not the SVG it came from.
"""

from __future__ import annotations

import cv2
import numpy as np

from app.motion.robot import Trajectory, base_to_paper, robot_for


def simulate_drawing(traj: Trajectory, *, px_per_mm: float = 4.0, pen_width_mm: float = 0.5,
                     contact_mm: float = 0.05) -> np.ndarray:
    """uint8 greyscale image (white paper, black ink) of the paper as drawn by the simulated arm."""
    c = traj.config
    w = max(1, int(round(c.paper_size_mm[0] * px_per_mm)))
    h = max(1, int(round(c.paper_size_mm[1] * px_per_mm)))
    img = np.full((h, w), 255, np.uint8)
    if len(traj.q) < 2:
        return img
    robot = robot_for(c)
    tip = robot.tcp(traj.q, c.tool_length_mm / 1000.0)
    paper = base_to_paper(tip, c)
    on = np.abs(paper[:, 2]) <= contact_mm
    draw = on[:-1] & on[1:]
    if not draw.any():
        return img
    shift = 4
    pts = np.round(paper[:, :2] * px_per_mm * (1 << shift)).astype(np.int32)
    # runs of consecutive drawing segments become polylines
    idx = np.flatnonzero(draw)
    breaks = np.flatnonzero(np.diff(idx) > 1)
    starts = np.r_[idx[0], idx[breaks + 1]]
    ends = np.r_[idx[breaks], idx[-1]] + 1
    polylines = [pts[a:b + 1].reshape(-1, 1, 2) for a, b in zip(starts, ends, strict=True)]
    thickness = max(1, int(round(pen_width_mm * px_per_mm)))
    cv2.polylines(img, polylines, False, 0, thickness, cv2.LINE_AA, shift)
    return img
