from __future__ import annotations

import dataclasses

import cv2
import numpy as np

from app.motion.model import Drawing
from app.motion.robot import plan_trajectory
from app.motion.simulate import simulate_drawing


def _render(drawing: Drawing, px_per_mm: float) -> np.ndarray:
    img = np.full((int(210 * px_per_mm), int(297 * px_per_mm)), 255, np.uint8)
    for s in drawing.strokes:
        cv2.polylines(img, [np.round(s * px_per_mm).astype(np.int32).reshape(-1, 1, 2)], False, 0, 2)
    return img


def _overlap(a: np.ndarray, b: np.ndarray) -> float:
    ink_a, ink_b = a < 128, b < 128
    grown = cv2.dilate(ink_b.astype(np.uint8), np.ones((5, 5), np.uint8)).astype(bool)
    return float((ink_a & grown).sum() / max(1, ink_a.sum()))


def test_simulated_drawing_matches_the_drawing():
    t = np.linspace(0, 2 * np.pi, 60)
    d = Drawing(297, 210, [
        np.stack([100 + 40 * np.cos(t), 100 + 40 * np.sin(t)], axis=1),
        np.array([[200.0, 30.0], [280.0, 180.0], [200.0, 180.0]]),
    ])
    traj = plan_trajectory(d)
    sim = simulate_drawing(traj, px_per_mm=4.0)
    ref = _render(d, 4.0)
    assert sim.shape == ref.shape and sim.dtype == np.uint8
    assert _overlap(sim, ref) > 0.97 and _overlap(ref, sim) > 0.97
    # no ink where the pen travels up: the straight pen-up move from the circle to the polyline is blank
    assert sim[int(100 * 4), int(170 * 4)] == 255


def test_simulation_follows_the_joint_angles_not_the_tcp():
    d = Drawing(297, 210, [np.array([[50.0, 100.0], [250.0, 100.0]])])
    traj = plan_trajectory(d)
    q = traj.q.copy()
    q[:, 0] += np.radians(3.0)  # swing axis 1: the line moves sideways on the paper
    moved = simulate_drawing(dataclasses.replace(traj, q=q), px_per_mm=4.0)
    base = simulate_drawing(traj, px_per_mm=4.0)
    assert _overlap(moved, base) < 0.5
