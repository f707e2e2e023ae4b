"""Time-optimal timing of the planned joint path: TOPP-RA (``toppra``, MIT) per motion segment.

The waypoints (joint angles from the IK, pen-tip positions; the corners of a stroke already cut by
:func:`app.motion.robot._cut_corners`, whose two waypoints carry the tangents of their moves) are cut into
segments the arm starts and ends at rest: each pen-down stroke, each lift and each lowering of the pen
(vertical moves), each pen-up travel, and within a stroke at corners sharper than ``corner_stop_deg`` and
wherever the interpolated path (below) would take the pen more than ``path_tolerance_mm`` off the straight move
between two waypoints (an interpolant swings wide through a sharp corner; stopping there keeps the pen on the
polyline). A pen at rest where it meets or leaves the paper is what a controller's ``fine`` point does.

Each segment is a path in joint space through its waypoints, parametrised by the pen tip's arc length s (m):
a modified Akima interpolant (C1, local, no overshoot on straight runs) of the six joint angles plus s itself as
a seventh coordinate. The velocity constraint is given to TOPP-RA as its bound on s'^2 at each grid point: the
joints' velocity limits (URDF) and the pen-tip cap of the move there (pen down; contact moves and unblended
lifts; travel and blended lifts), since |ds/ds| = 1. The acceleration constraint is per joint
(:data:`app.motion.robot.JOINT_ACCEL_DEG_S2`). Both are enforced at the waypoints and ``GRID_PER_INTERVAL - 1`` points
between each pair (TOPP-RA's interpolation scheme also checks the constant-acceleration step between grid
points). Times at the waypoints follow from the path velocities at the grid points: over a grid step of length
ds the path acceleration is constant, so dt = 2 ds / (sd_k + sd_k+1).
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from app.errors import SketchbotInputError

#: grid points per waypoint interval (TOPP-RA enforces its constraints at grid points)
GRID_PER_INTERVAL = 4
#: a zero-length move (a dot: one point drawn) keeps the pen on the paper for this long
DOT_DWELL_S = 0.05

SEGMENT_DOWN, SEGMENT_VERTICAL, SEGMENT_TRAVEL = 0, 1, 2
SEGMENT_NAMES = ("pen_down", "lift", "travel")

# toppra logs a warning per retried numerical step; the result is checked here instead
logging.getLogger("toppra").setLevel(logging.ERROR)


@dataclass(frozen=True)
class TimingLimits:
    """Per-joint limits (rad/s, rad/s^2) and pen-tip speed caps (mm/s) by kind of move."""

    joint_speed_rad_s: np.ndarray
    joint_accel_rad_s2: np.ndarray
    draw_speed_mm_s: float
    pen_speed_mm_s: float
    travel_speed_mm_s: float
    corner_stop_deg: float
    path_tolerance_mm: float = 0.05
    blend_lifts: bool = False
    clearance_mm: float = 1.0


def _makima_slopes(s: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Derivatives at the knots of the modified Akima interpolant (as scipy's ``method="makima"``), (n, d)."""
    m = np.diff(y, axis=0) / np.diff(s)[:, None]
    if len(m) == 1:
        return np.repeat(m, 2, axis=0)
    m = np.concatenate([3 * m[:1] - 2 * m[1:2], 2 * m[:1] - m[1:2], m, 2 * m[-1:] - m[-2:-1],
                        3 * m[-1:] - 2 * m[-2:-1]])
    dm = np.abs(np.diff(m, axis=0))
    pm = np.abs(m[1:] + m[:-1])
    f1 = dm[2:] + 0.5 * pm[2:]
    f2 = dm[:-2] + 0.5 * pm[:-2]
    m1, m2 = m[1:-2], m[2:-1]
    den = f1 + f2
    return np.where(den > 1e-300, (f1 * m1 + f2 * m2) / np.where(den > 1e-300, den, 1.0), 0.5 * (m1 + m2))


#: a waypoint's tangent: from the modified-Akima slopes (0), or the slope of the move before it (-1) / after it
#: (+1): the two ends of a cut corner (app.motion.robot), so the moves either side stay straight and the turn
#: is one Hermite arc between them
TANGENT_AKIMA, TANGENT_BEFORE, TANGENT_AFTER = 0, -1, 1


class _JointPath:
    """A C1 path through waypoints: cubic Hermite pieces with modified-Akima slopes (local, no overshoot on
    straight runs; linear for two waypoints), in toppra's geometric-path interface. ``tangent`` (per waypoint,
    :data:`TANGENT_AKIMA` ...) fixes a waypoint's slope to that of its move before or after it instead."""

    def __init__(self, s: np.ndarray, values: np.ndarray, tangent: np.ndarray | None = None):
        self._s = s
        self._y = values
        self._t = _makima_slopes(s, values)
        if tangent is not None and len(s) > 2:
            m = np.diff(values, axis=0) / np.diff(s)[:, None]
            before = np.flatnonzero(tangent[1:] == TANGENT_BEFORE) + 1
            after = np.flatnonzero(tangent[:-1] == TANGENT_AFTER)
            self._t[before] = m[before - 1]
            self._t[after] = m[after]
        self._dof = values.shape[1]

    def __call__(self, path_positions, order: int = 0) -> np.ndarray:
        x = np.atleast_1d(np.asarray(path_positions, float))
        i = np.clip(np.searchsorted(self._s, x, side="right") - 1, 0, len(self._s) - 2)
        h = (self._s[i + 1] - self._s[i])[:, None]
        u = (x - self._s[i])[:, None] / h
        y0, y1, t0, t1 = self._y[i], self._y[i + 1], self._t[i] * h, self._t[i + 1] * h
        if order == 0:
            out = ((2 * u**3 - 3 * u**2 + 1) * y0 + (u**3 - 2 * u**2 + u) * t0 + (-2 * u**3 + 3 * u**2) * y1
                   + (u**3 - u**2) * t1)
        elif order == 1:
            out = ((6 * u**2 - 6 * u) * y0 + (3 * u**2 - 4 * u + 1) * t0 + (-6 * u**2 + 6 * u) * y1
                   + (3 * u**2 - 2 * u) * t1) / h
        else:
            out = ((12 * u - 6) * y0 + (6 * u - 4) * t0 + (-12 * u + 6) * y1 + (6 * u - 2) * t1) / h**2
        return out if np.ndim(path_positions) else out[0]

    def eval(self, s):
        return self(s, 0)

    def evald(self, s):
        return self(s, 1)

    def evaldd(self, s):
        return self(s, 2)

    @property
    def dof(self) -> int:
        return self._dof

    @property
    def path_interval(self) -> np.ndarray:
        return np.array([self._s[0], self._s[-1]])

    @property
    def waypoints(self):
        return None


def segment_kinds(tcp_mm: np.ndarray, pen_down: np.ndarray) -> np.ndarray:
    """Kind of each move between consecutive waypoints: pen-down, vertical (lift / lowering) or travel."""
    both_down = pen_down[:-1] & pen_down[1:]
    changes = pen_down[:-1] != pen_down[1:]
    d = np.diff(tcp_mm, axis=0)
    vertical = changes | ((np.abs(d[:, 2]) > 1e-6) & ~both_down)
    return np.where(both_down, SEGMENT_DOWN, np.where(vertical, SEGMENT_VERTICAL, SEGMENT_TRAVEL))


def stop_points(tcp_mm: np.ndarray, kinds: np.ndarray, corner_stop_deg: float) -> np.ndarray:
    """Waypoints where the arm is at rest: the ends, every change of kind, around zero-length moves, and
    corners sharper than ``corner_stop_deg``."""
    n = len(tcp_mm)
    stop = np.zeros(n, bool)
    stop[0] = stop[-1] = True
    d = np.diff(tcp_mm, axis=0)
    length = np.linalg.norm(d, axis=1)
    stop[1:-1] |= kinds[:-1] != kinds[1:]
    zero = length < 1e-9
    stop[:-1] |= zero
    stop[1:] |= zero
    u = d / np.maximum(length, 1e-12)[:, None]
    cos_turn = (u[:-1] * u[1:]).sum(axis=1)
    stop[1:-1] |= cos_turn < np.cos(np.radians(corner_stop_deg))
    return stop


def _acceleration_constraint(limits: TimingLimits):
    """TOPP-RA's joint acceleration constraint over the 7 coordinates (the joints, then s)."""
    import toppra.constraint as constraint

    # the arc-length coordinate's acceleration is left to the joints (a bound far above what they allow)
    alim = np.append(limits.joint_accel_rad_s2, 1e4)
    return constraint.JointAccelerationConstraint(np.stack([-alim, alim], axis=1),
                                                  discretization_scheme=constraint.DiscretizationType.Interpolation)


def _velocity_bound(xmax: np.ndarray):
    """A TOPP-RA velocity constraint given directly as the bound on x = s'^2 at each grid point (a joint
    velocity limit with a pen-tip cap that changes along the path)."""
    import toppra.constraint as constraint

    class _Bound(constraint.JointVelocityConstraintVarying):
        def compute_constraint_params(self, path, gridpoints):
            return None, None, None, None, None, None, np.stack([np.zeros(len(xmax)), xmax], axis=1)

    return _Bound(lambda _s: np.zeros((7, 2)))


def _time_segment(s: np.ndarray, q: np.ndarray, cap_mm_s: np.ndarray, acc, limits: TimingLimits,
                  tangent: np.ndarray | None = None) -> np.ndarray:
    """Waypoint times (from 0) of one rest-to-rest segment with arc lengths ``s`` (mm), joint angles ``q``,
    the pen-tip cap of each move (mm/s) and the waypoints' tangents (:class:`_JointPath`)."""
    import toppra.algorithm as algo

    # the path runs in metres: in mm, path velocities squared reach 1e6 and TOPP-RA's controllable sets fail
    s = s / 1000.0
    path = _JointPath(s, np.concatenate([q, s[:, None]], axis=1), tangent)
    for per in (GRID_PER_INTERVAL, 2 * GRID_PER_INTERVAL):  # a finer grid when the solver's sets fail numerically
        sub = np.linspace(0.0, 1.0, per, endpoint=False)
        grid = np.append((s[:-1, None] + np.diff(s)[:, None] * sub).ravel(), s[-1])
        cap = np.append(np.repeat(cap_mm_s, per), cap_mm_s[-1]) / 1000.0
        cap[per:-1:per] = np.minimum(cap_mm_s[:-1], cap_mm_s[1:]) / 1000.0  # a knot: the lower of its moves' caps
        qs = np.abs(path(grid, 1)[:, :6])
        ratio = np.where(qs > 1e-12, limits.joint_speed_rad_s / np.maximum(qs, 1e-12), np.inf).min(axis=1)
        xmax = np.minimum(ratio, cap) ** 2
        instance = algo.TOPPRA([_velocity_bound(xmax), acc], path, gridpoints=grid, solver_wrapper="seidel",
                               parametrizer="ParametrizeConstAccel")
        _, sd, _ = instance.compute_parameterization(0.0, 0.0)
        if sd is not None and np.isfinite(sd).all():
            sd = np.maximum(sd, 0.0)
            dt = 2.0 * np.diff(grid) / np.maximum(sd[:-1] + sd[1:], 1e-12)
            return np.concatenate([[0.0], np.cumsum(dt)])[::per]
    raise SketchbotInputError(f"TOPP-RA found no timing for a {(s[-1] - s[0]) * 1000:.1f} mm move "
                              f"(the joint path is not controllable)")


def straight_move_s(length_mm: float, dq: np.ndarray, cap_mm_s: float, limits: TimingLimits) -> float:
    """Time-optimal rest-to-rest duration of a move linear in joint space (what TOPP-RA gives on such a path,
    in closed form: the path's derivatives are constant, so every limit is a bound on s' or s'')."""
    slope = np.abs(dq) / length_mm  # rad per mm of the path
    with np.errstate(divide="ignore"):
        v = min(cap_mm_s, float(np.min(limits.joint_speed_rad_s / slope)))
        a = float(np.min(limits.joint_accel_rad_s2 / slope))
    if v * v / a >= length_mm:  # triangle: never reaches v
        return 2.0 * float(np.sqrt(length_mm / a))
    return length_mm / v + v / a


def _off_chord_stops(tcp_mm: np.ndarray, q: np.ndarray, runs: list[tuple[int, int]],
                     tip_mm: Callable[[np.ndarray], np.ndarray], tol_mm: float, checked: np.ndarray,
                     tangent: np.ndarray | None = None) -> np.ndarray:
    """Waypoints to stop at because the interpolated joint path of their run takes the pen farther than
    ``tol_mm`` off the straight move between two waypoints (checked at the quarter points of each move)."""
    extra = np.zeros(len(tcp_mm), bool)
    fr = np.array([0.25, 0.5, 0.75])
    qs, first = [], []
    for a, b in runs:
        if b - a < 2:
            continue
        length = np.linalg.norm(np.diff(tcp_mm[a:b + 1], axis=0), axis=1)
        s = np.concatenate([[0.0], np.cumsum(length)])
        tan = None if tangent is None else tangent[a:b + 1]
        qs.append(_JointPath(s, q[a:b + 1], tan)((s[:-1, None] + length[:, None] * fr).ravel()))
        first.append(np.arange(a, b))
    if not qs:
        return extra
    i = np.concatenate(first)  # the move from waypoint i to i + 1
    p = tip_mm(np.concatenate(qs)).reshape(len(i), len(fr), 3)
    p0, p1 = tcp_mm[i][:, None], tcp_mm[i + 1][:, None]
    d = p1 - p0
    u = np.clip(((p - p0) * d).sum(-1) / np.maximum((d * d).sum(-1), 1e-12), 0.0, 1.0)
    off = np.linalg.norm(p - (p0 + u[..., None] * d), axis=2).max(axis=1)
    bad = i[(off > tol_mm) & checked[i]]
    extra[bad] = True
    extra[bad + 1] = True
    return extra


def _low_air_stops(tcp_mm: np.ndarray, q: np.ndarray, stop: np.ndarray, kinds: np.ndarray, contact: np.ndarray,
                   tip_mm: Callable[[np.ndarray], np.ndarray], clearance_mm: float, paper_z_mm: float,
                   tangent: np.ndarray | None = None) -> np.ndarray:
    """Stops that undo a blend wherever the interpolated path of a blended lift / travel / lowering dips below
    half the clearance height (checked at the quarter points of each move)."""
    extra = np.zeros(len(tcp_mm), bool)
    idx = np.flatnonzero(stop)
    fr = np.array([0.25, 0.5, 0.75])
    for a, b in zip(idx[:-1], idx[1:], strict=True):
        air = ~contact[a:b] & (kinds[a:b] != SEGMENT_DOWN)  # the contact moves are held to the straight line
        if b - a < 2 or not air.any():
            continue
        length = np.linalg.norm(np.diff(tcp_mm[a:b + 1], axis=0), axis=1)
        s = np.concatenate([[0.0], np.cumsum(length)])
        tan = None if tangent is None else tangent[a:b + 1]
        z = tip_mm(_JointPath(s, q[a:b + 1], tan)((s[:-1, None] + length[:, None] * fr).ravel()))[:, 2]
        if (z.reshape(len(length), len(fr))[air] - paper_z_mm).min() < 0.5 * clearance_mm:
            extra[a:b + 1] = True  # this hop as before: at rest at every waypoint of it
    return extra


def time_optimal(tcp_m: np.ndarray, q: np.ndarray, pen_down: np.ndarray, limits: TimingLimits,
                 tip_m: Callable[[np.ndarray], np.ndarray] | None = None,
                 tangent: np.ndarray | None = None) -> np.ndarray:
    """Waypoint times (s) along the planned joint path: time-optimal per rest-to-rest segment (TOPP-RA).

    ``tip_m`` (joint angles (N, 6) -> pen tip (N, 3) m) lets pen-down runs keep the interpolated path within
    ``limits.path_tolerance_mm`` of the straight moves: where it strays farther, the arm stops at the waypoints.
    """
    return timed_path(tcp_m, q, pen_down, limits, tip_m, tangent)[0]


def timed_path(tcp_m: np.ndarray, q: np.ndarray, pen_down: np.ndarray, limits: TimingLimits,
               tip_m: Callable[[np.ndarray], np.ndarray] | None = None,
               tangent: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """:func:`time_optimal`'s waypoint times and where the arm is at rest (bool per waypoint): the segment ends,
    which a controller program reproduces as stop points (RAPID ``fine``) and passes everything else flying by.
    ``tangent``: per waypoint, how the joint path's slope there is chosen (:class:`_JointPath`; None: Akima)."""
    n = len(tcp_m)
    if n < 2:
        return np.zeros(n), np.ones(n, bool)
    tcp_mm = np.asarray(tcp_m, float) * 1000.0
    kinds = segment_kinds(tcp_mm, pen_down)
    contact = pen_down[:-1] != pen_down[1:]  # the moves where the pen meets or leaves the paper
    stop = stop_points(tcp_mm, kinds, limits.corner_stop_deg)
    if limits.blend_lifts:
        # at rest only around the contact moves (and where stop_points says so inside strokes): the lifts above
        # the clearance height and the travel are one move
        air = stop.copy()
        air[1:-1] = False
        on_paper = np.flatnonzero(contact) + np.where(pen_down[:-1][contact], 0, 1)
        air[on_paper] = True
        idx = np.arange(1, n - 1)
        inner = (kinds[:-1] == SEGMENT_DOWN) & (kinds[1:] == SEGMENT_DOWN)
        air[idx[inner]] |= stop[idx[inner]]
        zero = np.linalg.norm(np.diff(tcp_mm, axis=0), axis=1) < 1e-9
        air[:-1] |= zero
        air[1:] |= zero
        stop = air
        if tip_m is not None:
            stop |= _low_air_stops(tcp_mm, q, stop, kinds, contact, lambda qq: tip_m(qq) * 1000.0,
                                   limits.clearance_mm, tcp_mm[pen_down, 2].mean() if pen_down.any() else 0.0,
                                   tangent)
    if tip_m is not None:
        def tip_mm(qq: np.ndarray) -> np.ndarray:
            return tip_m(qq) * 1000.0

        for _ in range(4):  # the interpolant is local: a new stop changes its neighbours' moves only
            idx = np.flatnonzero(stop)
            runs = [(int(a), int(b)) for a, b in zip(idx[:-1], idx[1:], strict=True)
                    if kinds[a] == SEGMENT_DOWN or contact[a:b].any()]
            # on the paper and on the way to / from it: the pen stays on the straight move
            checked = (kinds == SEGMENT_DOWN) | contact
            extra = _off_chord_stops(tcp_mm, q, runs, tip_mm, limits.path_tolerance_mm, checked, tangent) & ~stop
            if not extra.any():
                break
            stop |= extra
    stops = np.flatnonzero(stop)
    length = np.linalg.norm(np.diff(tcp_mm, axis=0), axis=1)
    caps = (limits.draw_speed_mm_s, limits.pen_speed_mm_s, limits.travel_speed_mm_s)
    acc = _acceleration_constraint(limits)
    # each move's cap: pen down, contact (where the pen meets or leaves the paper, and unblended lifts), travel
    move_cap = np.array(caps)[kinds]
    if limits.blend_lifts:
        move_cap[(kinds == SEGMENT_VERTICAL) & ~contact] = limits.travel_speed_mm_s
    t = np.zeros(n)
    for a, b in zip(stops[:-1], stops[1:], strict=True):
        if length[a:b].sum() < 1e-9:  # a dot: the pen dwells (every move in between has zero length)
            t[a + 1:b + 1] = t[a] + DOT_DWELL_S * np.arange(1, b - a + 1)
            continue
        if b == a + 1:  # one move: linear joint interpolation, timed in closed form
            t[b] = t[a] + straight_move_s(float(length[a]), q[b] - q[a], float(move_cap[a]), limits)
            continue
        s = np.concatenate([[0.0], np.cumsum(length[a:b])])
        tan = None if tangent is None else tangent[a:b + 1]
        t[a:b + 1] = t[a] + _time_segment(s, q[a:b + 1], move_cap[a:b], acc, limits, tan)
    return _hold_sampled_limits(t, q, stops, limits), stop


def _hold_sampled_limits(t: np.ndarray, q: np.ndarray, stops: np.ndarray, limits: TimingLimits,
                         rounds: int = 6) -> np.ndarray:
    """Slow down the rest-to-rest segments whose waypoints break a joint limit by finite differences.

    TOPP-RA holds the limits at its grid points; between them the path's curvature can push a joint's
    acceleration a few per cent over (on short, curved moves). The waypoints' finite differences are what an
    independent check of the exported trajectory sees (the second divided difference of a trajectory is its
    acceleration somewhere in between), so a segment over a limit there is stretched in time: by the ratio for
    velocities, by its square root for accelerations (times x k: velocities / k, accelerations / k^2). Rest at
    its ends stays rest; a neighbour's check may move, hence a few rounds."""
    n = len(t)
    if n < 3:
        return t
    seg = np.searchsorted(stops, np.arange(n - 1), side="right") - 1  # segment of each move
    vmax, amax = limits.joint_speed_rad_s, limits.joint_accel_rad_s2
    for _ in range(rounds):
        dt = np.diff(t)
        moving = dt > 1e-12
        if not moving.all():
            return t  # dots (zero-length dwell moves) make the differences meaningless; TOPP-RA holds there
        v = np.diff(q, axis=0) / dt[:, None]
        rv = (np.abs(v) / vmax).max(axis=1)
        ra = (2.0 * np.abs(np.diff(v, axis=0)) / (dt[1:] + dt[:-1])[:, None] / amax).max(axis=1)
        # the stretch each move's segment needs: its velocities, and the accelerations at its two ends
        need = np.maximum(rv, 1.0)
        acc_need = np.sqrt(np.maximum(ra, 1.0))
        need[:-1] = np.maximum(need[:-1], acc_need)
        need[1:] = np.maximum(need[1:], acc_need)
        if need.max() <= 1.0 + 1e-9:
            break
        k = np.ones(len(stops))
        np.maximum.at(k, seg, need * (1.0 + 1e-6))
        t = np.concatenate([[0.0], np.cumsum(dt * k[seg])])
    return t


def time_parts(t: np.ndarray, tcp_m: np.ndarray, pen_down: np.ndarray) -> dict[str, float]:
    """Time (s) spent in pen-down moves, lifts / lowerings and pen-up travel."""
    kinds = segment_kinds(np.asarray(tcp_m, float) * 1000.0, pen_down)
    dt = np.diff(t)
    return {name: float(dt[kinds == k].sum()) for k, name in enumerate(SEGMENT_NAMES)}
