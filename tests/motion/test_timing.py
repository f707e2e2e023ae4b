"""An independent check of the timed trajectory: finite differences of the exported ``trajectory.json``.

Nothing here reuses the timing code. For a trajectory with a Lipschitz velocity, the first divided difference of
the samples is the mean of q' over the interval, and twice the second divided difference is a weighted mean of
q'' over the two intervals, so samples that break a limit mean the trajectory breaks it. The tolerance covers
TOPP-RA's discretisation (limits enforced on a grid of 4 points per waypoint interval) and the file's rounding
(t to 1 us, q to 1e-6 deg).
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from app.motion.export import trajectory_to_json
from app.motion.model import Drawing
from app.motion.robot import JOINT_ACCEL_DEG_S2, RobotConfig, base_to_paper, load_urdf_chain, plan_trajectory, robot_for

VEL_TOL = 0.005  # relative
ACC_TOL = 0.03  # relative (measured: at most 0.5 % over on these drawings)
STROKE_TOL_MM = 0.05
# velocity limits straight from the URDF file (not the config the planner used)
URDF_SPEED_DEG_S = np.degrees([j.velocity for j in load_urdf_chain() if j.type == "revolute"])


def _drawings() -> dict[str, Drawing]:
    rng = np.random.default_rng(3)
    t = np.linspace(0, 2 * np.pi, 60)
    circles = [np.stack([c[0] + r * np.cos(t), c[1] + r * np.sin(t)], axis=1)
               for c, r in zip(rng.uniform([30, 30], [267, 180], size=(6, 2)), rng.uniform(3, 25, 6), strict=True)]
    frame = np.array([[0.0, 0.0], [297.0, 0.0], [297.0, 210.0], [0.0, 210.0], [0.0, 0.0]])
    # random walks: gentle turns (no stop) and sharp ones (stops), short and long steps
    walks = []
    for _ in range(6):
        p = rng.uniform([60, 60], [237, 150])
        pts = [p]
        heading = rng.uniform(0, 2 * np.pi)
        for _ in range(40):
            heading += rng.choice([rng.normal(0, 0.2), rng.uniform(-2.5, 2.5)], p=[0.8, 0.2])
            p = np.clip(p + rng.uniform(0.2, 8.0) * np.array([np.cos(heading), np.sin(heading)]), 5, [292, 205])
            pts.append(p)
        walks.append(np.array(pts))
    dots = [np.array([[100.0, 100.0]]), np.array([[150.0, 60.0]])]
    return {"frame+circles+dots": Drawing(297, 210, [frame, *circles, *dots]),
            "walks": Drawing(297, 210, walks)}


DRAWINGS = _drawings()


@pytest.fixture(scope="module", params=sorted(DRAWINGS))
def planned(request):
    traj = plan_trajectory(DRAWINGS[request.param])
    doc = json.loads(json.dumps(trajectory_to_json(traj)))
    return traj, doc


def _samples(doc: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    wp = doc["waypoints"]
    t = np.array([w["t"] for w in wp])
    q = np.array([w["q"] for w in wp])
    tcp = np.array([w["tcp"] for w in wp])
    down = np.array([w["pen"] == "down" for w in wp])
    return t, q, tcp, down


def limit_violations(t: np.ndarray, q_deg: np.ndarray, vel_deg_s: np.ndarray, acc_deg_s2: np.ndarray
                     ) -> tuple[float, float]:
    """Worst |velocity| / limit and |acceleration| / limit over all joints and samples, by finite differences."""
    dt = np.diff(t)
    assert (dt > 0).all(), "time stamps must increase"
    v = np.diff(q_deg, axis=0) / dt[:, None]
    a = 2.0 * np.diff(v, axis=0) / (dt[1:] + dt[:-1])[:, None]
    return float((np.abs(v) / vel_deg_s).max()), float((np.abs(a) / acc_deg_s2).max())


def test_joints_within_velocity_and_acceleration_limits(planned):
    _, doc = planned
    t, q, _, _ = _samples(doc)
    vel, acc = limit_violations(t, q, URDF_SPEED_DEG_S, np.array(JOINT_ACCEL_DEG_S2))
    assert vel <= 1 + VEL_TOL
    assert acc <= 1 + ACC_TOL
    # time-optimal: some joint uses (nearly) all of its acceleration somewhere
    assert acc > 0.9


def test_the_check_can_fail(planned):
    """The same samples played 10 % faster break the acceleration limit (and would break a velocity one)."""
    _, doc = planned
    t, q, _, _ = _samples(doc)
    _, acc = limit_violations(t / 1.1, q, URDF_SPEED_DEG_S, np.array(JOINT_ACCEL_DEG_S2))
    assert acc > 1 + ACC_TOL


def test_pen_down_speed_within_the_cap(planned):
    _, doc = planned
    t, _, tcp, down = _samples(doc)
    cap = doc["speeds"]["draw_mm_s"]
    both = down[:-1] & down[1:]
    speed = np.linalg.norm(np.diff(tcp, axis=0), axis=1) / np.diff(t)
    assert speed[both].max() <= cap * (1 + VEL_TOL)
    # the cap is what binds on long straight strokes
    assert speed[both].max() > 0.95 * cap


def test_every_waypoint_lies_on_its_planned_stroke(planned):
    """FK of the exported joint angles (not the exported tcp) against the drawing's stroke polylines."""
    traj, doc = planned
    _, q, _, down = _samples(doc)
    c: RobotConfig = traj.config
    tip = robot_for(c).tcp(np.radians(q), c.tool_length_mm / 1000.0)
    paper = base_to_paper(tip, c)
    assert np.abs(paper[down, 2]).max() < STROKE_TOL_MM  # on the paper
    lifted = np.minimum(np.abs(paper[~down, 2] - c.pen_up_mm), np.abs(paper[~down, 2] - c.clearance_mm))
    assert lifted.max() < STROKE_TOL_MM  # at the pen-up height or (blended lifts) the clearance height
    worst = 0.0
    for k, stroke in enumerate(traj.drawing.strokes):
        pts = paper[down & (traj.stroke == k), :2]
        assert len(pts) >= 1
        worst = max(worst, float(_distance_to_polyline(pts, stroke).max()))
    assert worst < STROKE_TOL_MM


def _distance_to_polyline(pts: np.ndarray, line: np.ndarray) -> np.ndarray:
    if len(line) == 1:
        return np.linalg.norm(pts - line[0], axis=1)
    a, b = line[:-1], line[1:]
    ab = b - a
    u = np.clip(((pts[:, None] - a) * ab).sum(-1) / np.maximum((ab * ab).sum(-1), 1e-12), 0, 1)
    return np.linalg.norm(pts[:, None] - (a + u[..., None] * ab), axis=2).min(axis=1)


def _inside_strokes(down: np.ndarray) -> np.ndarray:
    """Pen-down waypoints with pen-down neighbours on both sides (not where the pen meets or leaves the paper)."""
    inner = np.zeros(len(down), bool)
    inner[1:-1] = down[1:-1] & down[:-2] & down[2:]
    return inner


def test_the_moves_between_waypoints_follow_the_stroke_both_ways(planned):
    """What a controller draws between the exported waypoints (the straight moves, FK of the exported joint
    angles at both ends) stays within the tolerance of the stroke, and the stroke within it of what is drawn:
    a corner may be cut (as a zone cuts it), by no more than the tolerance."""
    traj, doc = planned
    _, q, _, down = _samples(doc)
    c: RobotConfig = traj.config
    paper = base_to_paper(robot_for(c).tcp(np.radians(q), c.tool_length_mm / 1000.0), c)[:, :2]
    for k, stroke in enumerate(traj.drawing.strokes):
        drawn = paper[down & (traj.stroke == k)]
        if len(stroke) == 1:
            continue
        along = np.concatenate([drawn[:-1] + f * (drawn[1:] - drawn[:-1]) for f in (0.25, 0.5, 0.75)])
        assert _distance_to_polyline(along, stroke).max() < STROKE_TOL_MM
        assert _distance_to_polyline(stroke, drawn).max() < STROKE_TOL_MM


def test_a_polygon_is_drawn_flying_by_its_corners():
    """A 24-gon (15 degree turns, 10.5 mm sides): the interpolated path through an uncut vertex strays
    ~0.3 mm off the sides, so the arm stopped at every vertex (57 stops, 3.6 s against 2.51 s at the cap);
    with the corners cut it draws the ring without stopping, at the cap."""
    t = np.linspace(0, 2 * np.pi, 25)
    ring = np.stack([148 + 40 * np.cos(t), 105 + 40 * np.sin(t)], axis=1)
    traj = plan_trajectory(Drawing(297, 210, [ring]))
    assert not (traj.at_rest & _inside_strokes(traj.pen_down)).any()
    on_paper = np.flatnonzero(traj.pen_down)
    length = float(np.linalg.norm(np.diff(ring, axis=0), axis=1).sum())
    pen_down_s = traj.t[on_paper[-1]] - traj.t[on_paper[0]]
    assert pen_down_s < 1.02 * length / traj.config.draw_speed_mm_s
    # and a corner sharper than corner_stop_deg is still a stop
    square = np.array([[100.0, 50.0], [160.0, 50.0], [160.0, 110.0], [100.0, 110.0], [100.0, 50.0]])
    traj = plan_trajectory(Drawing(297, 210, [square]))
    on_a_corner = np.linalg.norm(base_to_paper(traj.tcp, traj.config)[:, None, :2] - square[1:4], axis=2).min(axis=1)
    corners = _inside_strokes(traj.pen_down) & (on_a_corner < 1e-6)
    assert corners.sum() == 3 and traj.at_rest[corners].all()


def test_time_parts_add_up_and_lifts_are_timed(planned):
    traj, doc = planned
    s = traj.summary()
    assert s["lift_s"] + s["travel_s"] == pytest.approx(s["pen_up_s"], abs=2e-3)
    assert s["pen_down_s"] + s["pen_up_s"] == pytest.approx(doc["waypoints"][-1]["t"], abs=2e-3)
    c = traj.config
    lifts = 2 * len(traj.drawing.strokes)
    # each lift and lowering: at least the clearance at the vertical cap, the rest at the travel cap
    rise = c.clearance_mm / c.pen_speed_mm_s + (c.pen_up_mm - c.clearance_mm) / c.travel_speed_mm_s
    assert s["lift_s"] / lifts > rise


def test_blended_lifts_are_faster_and_leave_the_paper_straight(planned):
    traj, doc = planned
    unblended = plan_trajectory(traj.drawing, RobotConfig(blend_lifts=False))
    assert unblended.summary()["pen_up_s"] > 1.05 * traj.summary()["pen_up_s"]  # 1.09 and 1.14 here
    assert unblended.summary()["pen_down_s"] == pytest.approx(traj.summary()["pen_down_s"], rel=1e-6)
    # the moves between the paper and the clearance height are vertical (the pen does not smear)
    t, _, tcp, down = _samples(doc)
    contact = down[:-1] != down[1:]
    d = np.diff(tcp, axis=0)[contact]
    assert np.abs(d[:, :2]).max() < 1e-3 and np.allclose(np.abs(d[:, 2]), traj.config.clearance_mm, atol=1e-3)
    # at rest on the paper at each contact: the move in and the move out take their closed-form minimum or more
    assert (np.diff(t)[contact] >= traj.config.clearance_mm / traj.config.pen_speed_mm_s).all()


def test_segments_over_a_limit_by_finite_differences_are_stretched():
    from app.motion.robot import RobotConfig
    from app.motion.timing import _hold_sampled_limits

    limits = RobotConfig().timing_limits()
    amax, vmax = limits.joint_accel_rad_s2, limits.joint_speed_rad_s
    # two rest-to-rest segments of 0.1 s (stops at 0, 10, 20): joint 1 bang-bang at 1.3x its acceleration limit
    # in the first (distance a T^2 / 4), well within the limits in the second
    u = np.linspace(0.0, 1.0, 11)
    x = np.where(u < 0.5, 2 * u**2, 1 - 2 * (1 - u) ** 2)  # a bang-bang move over unit time
    q = np.zeros((21, 6))
    q[:11, 0] = 1.3 * amax[0] * 0.01 / 4 * x
    q[10:, 0] = q[10, 0] + 0.2 * amax[0] * 0.01 / 4 * x
    t = 0.1 * np.concatenate([u, 1.0 + u[1:]])
    fixed = _hold_sampled_limits(t, q, np.array([0, 10, 20]), limits)

    def worst(tt: np.ndarray) -> tuple[float, float]:
        dt = np.diff(tt)
        v = np.diff(q, axis=0) / dt[:, None]
        a = 2 * np.diff(v, axis=0) / (dt[1:] + dt[:-1])[:, None]
        return float((np.abs(a) / amax).max()), float((np.abs(v) / vmax).max())

    assert worst(t)[0] > 1.05
    assert worst(fixed)[0] <= 1.0 + 1e-6 and worst(fixed)[1] <= 1.0 + 1e-6
    # the first segment is slower by about sqrt(1.3); the second keeps its durations
    assert fixed[10] == pytest.approx(0.1 * np.sqrt(1.3), rel=0.1)
    assert np.diff(fixed)[10:] == pytest.approx(np.diff(t)[10:])


def _hop_s_and_rests(d_mm: float, along: np.ndarray) -> tuple[float, int]:
    """Time (s) of the pen-up run between two short strokes ``d_mm`` apart at the page centre, and how many of
    its waypoints above the paper the arm is at rest at."""
    p = np.array([148.5, 105.0])
    a, b = np.stack([p - 3 * along, p]), np.stack([p + d_mm * along, p + (d_mm + 3) * along])
    traj = plan_trajectory(Drawing(297, 210, [a, b]))
    end1, start2 = np.flatnonzero(traj.stroke == 0)[-1], np.flatnonzero(traj.stroke == 1)[0]
    return float(traj.t[start2] - traj.t[end1]), int(traj.at_rest[end1 + 1:start2].sum())


@pytest.mark.parametrize("along", [(1.0, 0.0), (0.0, 1.0)])
def test_a_hop_flies_through_its_clearance_points(along):
    """The arm is at rest only on the paper: it passes the clearance points above each stroke end flying by,
    on hops of every length (with Akima slopes there, the contact move bowed sideways past the path tolerance on
    hops over ~10 mm and the arm stopped at both clearance points: a 12 mm hop took 0.23 s against 0.18 s for
    2 mm). The contact moves stay vertical: test_blended_lifts_are_faster_and_leave_the_paper_straight."""
    u = np.array(along)
    short_s, _ = _hop_s_and_rests(2.0, u)
    for d in (12.0, 16.0, 30.0, 60.0):
        hop_s, rests = _hop_s_and_rests(d, u)
        assert rests == 0, d
    assert _hop_s_and_rests(12.0, u)[0] - short_s < 0.03
