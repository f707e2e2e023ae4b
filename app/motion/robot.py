"""The ABB IRB 120-3/0.58 drawing with a pen: URDF chain, forward and closed-form inverse kinematics, paper pose,
waypoints and their time parameterisation.

Kinematics come from the URDF (``data/irb120_3_58.urdf``, ROS-Industrial, Apache-2.0) parsed at run time; the
inverse kinematics reads the link lengths from the same chain: a spherical wrist (axes 4-6 meet at the wrist
centre), so the wrist centre fixes axes 1-3 (two shoulder x two elbow solutions) and the orientation fixes axes
4-6 (two wrist solutions): eight branches. The branch of each waypoint is the valid one closest (in time at the
joint speed limits) to the previous waypoint's.

Frames and units: the base frame of the URDF (metres, radians inside; the exports use mm and degrees). The paper
lies on the plane z = ``paper_origin_m[2]``; drawing x (mm, right) runs along base +x, drawing y (mm, down the
page) along base -y, so a drawing seen from above reads the right way round with base x to the right. The pen
points straight down (tool0 z = -base z); tool0 x = -base x.

Timing: time-optimal along the planned joint path (TOPP-RA, :mod:`app.motion.timing`) under the per-joint
velocity limits of the URDF, the per-joint acceleration limits :data:`JOINT_ACCEL_DEG_S2` and pen-tip speed caps
(pen down, vertical pen moves, pen-up travel); the arm is at rest where the pen meets or leaves the paper.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np

from app.errors import SketchbotInputError
from app.motion.model import Drawing
from app.motion.paths.params import TimeModel
from app.motion.timing import TANGENT_AFTER, TANGENT_AKIMA, TANGENT_BEFORE, TimingLimits, time_parts, timed_path

URDF_PATH = Path(__file__).with_name("data") / "irb120_3_58.urdf"
ROBOT_NAME = "ABB IRB 120-3/0.58"
JOINT_SPEED_DEG_S = (250.0, 250.0, 250.0, 320.0, 320.0, 420.0)
AXIS5_LIMIT_DEG = 115.0  # ABB's product specification (the URDF says 120)
# Joint acceleration limits (deg/s^2), the one place they are set. ABB's product data for the IRB 120 gives the
# axis speeds (the URDF's velocities above) but no joint accelerations, and the URDF has none, so these are
# assumed: each axis reaches its rated speed from rest in 0.25 s (rated speed / 0.25 s). They are meant to be
# conservative (the controller's own dynamic model allows more with a 0.3 kg pen); replace them with measured
# values for a real cell.
JOINT_ACCEL_DEG_S2 = tuple(v / 0.25 for v in JOINT_SPEED_DEG_S)


@dataclass(frozen=True)
class Joint:
    name: str
    type: str
    xyz: np.ndarray
    rpy: np.ndarray
    axis: np.ndarray
    lower: float
    upper: float
    velocity: float


def _rpy_matrix(rpy: np.ndarray) -> np.ndarray:
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def _origin(j: Joint) -> np.ndarray:
    t = np.eye(4)
    t[:3, :3] = _rpy_matrix(j.rpy)
    t[:3, 3] = j.xyz
    return t


@lru_cache(maxsize=4)
def load_urdf_chain(path: str = str(URDF_PATH), tip: str = "tool0") -> tuple[Joint, ...]:
    """The joints from the root link to ``tip`` (revolute and fixed), parsed from a URDF file."""
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as exc:
        raise SketchbotInputError(f"cannot read the robot description {path}: {exc}") from None
    by_child: dict[str, Joint] = {}
    parent_of: dict[str, str] = {}
    for el in root.iter("joint"):
        o = el.find("origin")
        xyz = np.array([float(v) for v in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()])
        rpy = np.array([float(v) for v in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()])
        ax = el.find("axis")
        axis = np.array([float(v) for v in (ax.get("xyz", "1 0 0") if ax is not None else "1 0 0").split()])
        lim = el.find("limit")
        lower = float(lim.get("lower", "-inf")) if lim is not None else -math.inf
        upper = float(lim.get("upper", "inf")) if lim is not None else math.inf
        vel = float(lim.get("velocity", "inf")) if lim is not None else math.inf
        child = el.find("child").get("link")  # type: ignore[union-attr]
        parent = el.find("parent").get("link")  # type: ignore[union-attr]
        by_child[child] = Joint(el.get("name", ""), el.get("type", "fixed"), xyz, rpy, axis, lower, upper, vel)
        parent_of[child] = parent
    chain = []
    link = tip
    while link in by_child:
        chain.append(by_child[link])
        link = parent_of[link]
    if not chain:
        raise SketchbotInputError(f"the robot description has no joint chain to {tip!r}")
    return tuple(reversed(chain))


@dataclass(frozen=True)
class RobotConfig:
    """Pen, paper and speeds. Lengths in mm unless named ``_m``; the paper origin is the drawing's top-left corner.

    Default paper: A4 landscape centred on x 0.20-0.50 m, y +-0.105 m of the base plane (z = 0).
    """

    paper_origin_m: tuple[float, float, float] = (0.2015, 0.105, 0.0)
    paper_size_mm: tuple[float, float] = (297.0, 210.0)
    tool_length_mm: float = 150.0  # pen tip from the flange along tool0 z
    tool_mass_kg: float = 0.3
    tool_cog_mm: tuple[float, float, float] = (0.0, 0.0, 60.0)
    pen_up_mm: float = 10.0  # pen-up height above the paper
    draw_speed_mm_s: float = 100.0  # pen-down pen-tip speed cap, for the ink (a felt pen lays a line at ~100 mm/s)
    travel_speed_mm_s: float = 1000.0  # pen-up travel cap; short hops are bound by the joints long before it
    pen_speed_mm_s: float = 100.0  # vertical pen up / down moves (the pen is at rest where it touches the paper)
    corner_stop_deg: float = 90.0  # the arm stops at sharper corners of a stroke
    path_tolerance_mm: float = 0.05  # ... and wherever the timed joint path would take the pen farther off a move
    # lift blending: the pen leaves (meets) the paper straight up (down) to clearance_mm and at rest on the paper;
    # from there the arm travels while the pen rises / falls, without stopping at the pen-up height
    blend_lifts: bool = True
    clearance_mm: float = 1.0
    # ... and moves this far towards the next stroke while it climbs from the clearance to the pen-up height
    # (the lowering likewise): no right-angle corner at the pen-up height (0: straight up and down)
    lift_run_mm: float = 9.0
    max_segment_mm: float = 5.0  # longer moves are subdivided (joint interpolation stays near the line)
    home_deg: tuple[float, ...] = (0.0, 0.0, 0.0, 0.0, 90.0, 0.0)
    axis5_limit_deg: float = AXIS5_LIMIT_DEG
    joint_speed_deg_s: tuple[float, ...] = JOINT_SPEED_DEG_S
    joint_accel_deg_s2: tuple[float, ...] = JOINT_ACCEL_DEG_S2
    urdf_path: str = str(URDF_PATH)

    def validate(self) -> None:
        for name in ("tool_length_mm", "pen_up_mm", "draw_speed_mm_s", "travel_speed_mm_s", "pen_speed_mm_s",
                     "corner_stop_deg", "path_tolerance_mm", "clearance_mm", "max_segment_mm", "tool_mass_kg"):
            v = getattr(self, name)
            if not (isinstance(v, int | float) and v > 0 and math.isfinite(v)):
                raise SketchbotInputError(f"robot setting {name} must be a positive number, got {v!r}")
        run = self.lift_run_mm
        if not (isinstance(run, int | float) and run >= 0 and math.isfinite(run)):
            raise SketchbotInputError(f"robot setting lift_run_mm must be a number >= 0, got {run!r}")
        if self.clearance_mm >= self.pen_up_mm:
            raise SketchbotInputError(f"clearance_mm ({self.clearance_mm}) must be below pen_up_mm ({self.pen_up_mm})")
        if len(self.home_deg) != 6 or len(self.joint_speed_deg_s) != 6 or len(self.joint_accel_deg_s2) != 6:
            raise SketchbotInputError("home_deg, joint_speed_deg_s and joint_accel_deg_s2 need 6 values")
        for name in ("joint_speed_deg_s", "joint_accel_deg_s2"):
            if not all(isinstance(v, int | float) and v > 0 and math.isfinite(v) for v in getattr(self, name)):
                raise SketchbotInputError(f"robot setting {name} must be 6 positive numbers")

    def timing_limits(self) -> TimingLimits:
        return TimingLimits(joint_speed_rad_s=np.radians(np.asarray(self.joint_speed_deg_s, float)),
                            joint_accel_rad_s2=np.radians(np.asarray(self.joint_accel_deg_s2, float)),
                            draw_speed_mm_s=self.draw_speed_mm_s, pen_speed_mm_s=self.pen_speed_mm_s,
                            travel_speed_mm_s=self.travel_speed_mm_s, corner_stop_deg=self.corner_stop_deg,
                            path_tolerance_mm=self.path_tolerance_mm, blend_lifts=self.blend_lifts,
                            clearance_mm=self.clearance_mm)


@dataclass
class Trajectory:
    """Waypoints of the pen tip with joint angles and times (SI inside: s, rad, m).

    ``pen_down[i]`` says the tip is on the paper at waypoint i; ``stroke[i]`` the drawing stroke it belongs to
    (-1 for travel); ``tcp`` is the pen tip in the base frame; ``q`` the controller's joint angles; ``at_rest[i]``
    that the timing has the arm stand still at waypoint i (the exports' stop points).
    """

    t: np.ndarray
    q: np.ndarray
    tcp: np.ndarray
    pen_down: np.ndarray
    stroke: np.ndarray
    config: RobotConfig
    drawing: Drawing
    branch: np.ndarray = field(default_factory=lambda: np.zeros(0, int))
    #: where the timed arm is at rest (the timing's segment ends); empty: not known (every waypoint a stop)
    at_rest: np.ndarray = field(default_factory=lambda: np.zeros(0, bool))

    @property
    def duration_s(self) -> float:
        return float(self.t[-1]) if len(self.t) else 0.0

    def summary(self) -> dict:
        down = self.pen_down[:-1] & self.pen_down[1:]
        seg = np.linalg.norm(np.diff(self.tcp, axis=0), axis=1) * 1000.0
        dt = np.diff(self.t)
        return {
            "waypoints": int(len(self.t)),
            "duration_s": round(self.duration_s, 3),
            "pen_down_s": round(float(dt[down].sum()), 3),
            "pen_up_s": round(float(dt[~down].sum()), 3),
            **{f"{k}_s": round(v, 3) for k, v in time_parts(self.t, self.tcp, self.pen_down).items()
               if k != "pen_down"},  # lift_s + travel_s = pen_up_s
            "pen_down_mm": round(float(seg[down].sum()), 3),
            "pen_up_mm": round(float(seg[~down].sum()), 3),
            "strokes": int(len(self.drawing.strokes)),
        }


class IRB120:
    """Forward and closed-form inverse kinematics of the chain in a URDF (the IRB 120 by default)."""

    def __init__(self, urdf_path: str = str(URDF_PATH), axis5_limit_deg: float = AXIS5_LIMIT_DEG):
        chain = load_urdf_chain(urdf_path)
        self.chain = chain
        self.revolute = [j for j in chain if j.type in ("revolute", "continuous")]
        if len(self.revolute) != 6:
            raise SketchbotInputError(f"expected a 6-axis arm, the URDF chain has {len(self.revolute)} joints")
        axes = [tuple(np.round(j.axis).astype(int)) for j in self.revolute]
        if axes != [(0, 0, 1), (0, 1, 0), (0, 1, 0), (1, 0, 0), (0, 1, 0), (1, 0, 0)]:
            raise SketchbotInputError(f"joint axes {axes} are not those of an IRB 120-like arm")
        j = self.revolute
        self.d1 = float(j[1].xyz[2] + j[0].xyz[2])
        self.a2 = float(j[2].xyz[2])
        self.a3 = float(j[3].xyz[2])
        self.d4 = float(j[4].xyz[0] + j[3].xyz[0])
        self.d6 = float(j[5].xyz[0])
        lower = np.array([x.lower for x in j])
        upper = np.array([x.upper for x in j])
        lim5 = math.radians(axis5_limit_deg)
        lower[4], upper[4] = max(lower[4], -lim5), min(upper[4], lim5)
        self.lower, self.upper = lower, upper
        self.velocity = np.array([x.velocity for x in j])
        # fixed transform from link_6 to the tip frame (flange, tool0)
        after = chain[chain.index(j[5]) + 1:]
        t = np.eye(4)
        for f in after:
            t = t @ _origin(f)
        self.t6_tool0 = t

    # ------------------------------------------------------------------ forward kinematics
    def fk(self, q: np.ndarray) -> np.ndarray:
        """tool0 poses (N, 4, 4) in the base frame for joint angles q (N, 6) rad (or (6,) -> (4, 4))."""
        q = np.asarray(q, float)
        single = q.ndim == 1
        qa = np.atleast_2d(q)
        n = len(qa)
        t = np.broadcast_to(np.eye(4), (n, 4, 4)).copy()
        k = 0
        for jnt in self.chain:
            t = t @ _origin(jnt)
            if jnt.type in ("revolute", "continuous"):
                t = t @ _axis_rotation(jnt.axis, qa[:, k])
                k += 1
        return t[0] if single else t

    def tcp(self, q: np.ndarray, tool_length_m: float) -> np.ndarray:
        """Pen tip (N, 3) m: tool0 origin + tool length along tool0 z."""
        t = self.fk(np.atleast_2d(q))
        return t[:, :3, 3] + tool_length_m * t[:, :3, 2]

    # ------------------------------------------------------------------ inverse kinematics
    def ik(self, tool0: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """All eight solutions for tool0 poses (N, 4, 4): joint angles (N, 8, 6) rad and validity (N, 8).

        Branch b = 4 * shoulder + 2 * elbow + wrist. Invalid = unreachable or outside the joint limits
        (q4 and q6 are first moved by multiples of 2 pi into their ranges where possible).
        """
        tool0 = np.asarray(tool0, float)
        n = len(tool0)
        r6 = tool0[:, :3, :3] @ self.t6_tool0[:3, :3].T
        p6 = tool0[:, :3, 3] - np.einsum("nij,j->ni", r6, self.t6_tool0[:3, 3])
        wc = p6 - self.d6 * r6[:, :, 0]
        out = np.full((n, 8, 6), np.nan)
        radial = np.hypot(wc[:, 0], wc[:, 1])
        base_angle = np.arctan2(wc[:, 1], wc[:, 0])
        dd = math.hypot(self.d4, self.a3)
        phi = math.atan2(self.a3, self.d4)
        for shoulder in (0, 1):
            q1 = base_angle if shoulder == 0 else base_angle + math.pi
            q1 = (q1 + math.pi) % (2 * math.pi) - math.pi
            r = radial if shoulder == 0 else -radial
            wx, wy = r, -(wc[:, 2] - self.d1)  # planar problem, y' = -height
            dist2 = wx**2 + wy**2
            cb = (dist2 - self.a2**2 - dd**2) / (2 * self.a2 * dd)
            reach = np.abs(cb) <= 1.0 + 1e-12
            cb = np.clip(cb, -1.0, 1.0)
            for elbow in (0, 1):
                beta = np.arccos(cb) * (1 if elbow == 0 else -1)
                alpha = np.arctan2(wy, wx) - np.arctan2(dd * np.sin(beta), self.a2 + dd * np.cos(beta))
                q2 = alpha + math.pi / 2
                q3 = beta + phi - math.pi / 2
                q2 = (q2 + math.pi) % (2 * math.pi) - math.pi
                q3 = (q3 + math.pi) % (2 * math.pi) - math.pi
                r03 = _rz(q1) @ _ry(q2 + q3)
                m = np.einsum("nji,njk->nik", r03, r6)  # R3_6 = R0_3^T R0_6 = Rx(q4) Ry(q5) Rx(q6)
                s5 = np.hypot(m[:, 0, 1], m[:, 0, 2])
                for wrist in (0, 1):
                    sgn = 1.0 if wrist == 0 else -1.0
                    q5 = np.arctan2(sgn * s5, m[:, 0, 0])
                    q4 = np.arctan2(sgn * m[:, 1, 0], -sgn * m[:, 2, 0])
                    q6 = np.arctan2(sgn * m[:, 0, 1], sgn * m[:, 0, 2])
                    b = 4 * shoulder + 2 * elbow + wrist
                    sol = np.stack([q1, q2, q3, q4, q5, q6], axis=1)
                    sol[~reach] = np.nan
                    out[:, b] = sol
        out = self._into_limits(out)
        valid = np.all((out >= self.lower - 1e-9) & (out <= self.upper + 1e-9), axis=2) & ~np.isnan(out).any(axis=2)
        return out, valid

    def _into_limits(self, q: np.ndarray, reference: np.ndarray | None = None) -> np.ndarray:
        """Move q4 and q6 by multiples of 2 pi into their limits, nearest to ``reference`` (or to 0)."""
        q = q.copy()
        shifts = 2 * math.pi * np.arange(-2, 3)
        for k in (3, 5):
            val = q[..., k]
            ref = np.zeros_like(val) if reference is None else np.broadcast_to(reference[..., k], val.shape)
            cand = val[..., None] + shifts
            inside = (cand >= self.lower[k] - 1e-9) & (cand <= self.upper[k] + 1e-9)
            dist = np.where(inside, np.abs(cand - ref[..., None]), np.inf)
            best = np.take_along_axis(cand, np.argmin(dist, axis=-1)[..., None], axis=-1)[..., 0]
            q[..., k] = np.where(np.isfinite(dist.min(axis=-1)), best, val)
        return q

    def solve_path(self, tool0: np.ndarray, start_q: np.ndarray, speeds: np.ndarray,
                   describe: Callable[[int], str] | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Joint angles along a path of tool0 poses, each the valid branch nearest in time to the previous one.

        Raises :class:`SketchbotInputError` naming the first waypoint with no valid solution.
        """
        sols, valid = self.ik(tool0)
        n = len(tool0)
        if n == 0:
            return np.zeros((0, 6)), np.zeros(0, int)
        bad = ~valid.any(axis=1)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise SketchbotInputError(self._why(tool0[i], sols[i], i, describe))
        q = np.empty((n, 6))
        branch = np.empty(n, int)
        lo, hi = self.lower.tolist(), self.upper.tolist()
        inv = (1.0 / speeds).tolist()
        two_pi = 2 * math.pi
        sols_l = sols.tolist()
        valid_l = valid.tolist()
        prev = [float(v) for v in start_q]
        rows = []
        brs = []
        for i in range(n):
            best_cost, best_q, best_b = math.inf, None, -1
            for b in range(8):
                if not valid_l[i][b]:
                    continue
                c = list(sols_l[i][b])
                for k in (3, 5):  # nearest 2 pi representation within the limits
                    v = c[k] + two_pi * round((prev[k] - c[k]) / two_pi)
                    if v > hi[k]:
                        v -= two_pi
                    if v < lo[k]:
                        v += two_pi
                    if lo[k] <= v <= hi[k]:
                        c[k] = v
                cost = max(abs(c[k] - prev[k]) * inv[k] for k in range(6))
                if cost < best_cost:
                    best_cost, best_q, best_b = cost, c, b
            rows.append(best_q)
            brs.append(best_b)
            prev = best_q  # type: ignore[assignment]
        q[:] = rows
        branch[:] = brs
        return q, branch

    def _why(self, pose: np.ndarray, sols: np.ndarray, index: int, describe: Callable[[int], str] | None) -> str:
        where = describe(index) if describe else f"waypoint {index}"
        p = pose[:3, 3] * 1000.0
        if np.isnan(sols).all():
            reason = "out of reach"
        else:
            finite = sols[~np.isnan(sols).any(axis=1)]
            over = (finite < self.lower) | (finite > self.upper)
            k = int(np.argmax(over.sum(axis=0)))
            deg = np.degrees(finite[:, k])
            reason = (f"joint {k + 1} limit ({math.degrees(self.lower[k]):.0f}..{math.degrees(self.upper[k]):.0f} deg;"
                      f" solutions need {', '.join(f'{d:.1f}' for d in deg[:4])} deg)")
        return f"{where} at base ({p[0]:.1f}, {p[1]:.1f}, {p[2]:.1f}) mm is not reachable: {reason}"


def _rz(a: np.ndarray) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    z, o = np.zeros_like(a), np.ones_like(a)
    return np.stack([np.stack([c, -s, z], -1), np.stack([s, c, z], -1), np.stack([z, z, o], -1)], -2)


def _ry(a: np.ndarray) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    z, o = np.zeros_like(a), np.ones_like(a)
    return np.stack([np.stack([c, z, s], -1), np.stack([z, o, z], -1), np.stack([-s, z, c], -1)], -2)


def _axis_rotation(axis: np.ndarray, q: np.ndarray) -> np.ndarray:
    """(N, 4, 4) rotations about a unit axis by angles q (Rodrigues)."""
    k = axis / np.linalg.norm(axis)
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    c, s = np.cos(q)[:, None, None], np.sin(q)[:, None, None]
    r = np.eye(3) + s * kx + (1 - c) * (kx @ kx)
    t = np.broadcast_to(np.eye(4), (len(q), 4, 4)).copy()
    t[:, :3, :3] = r
    return t


# pen straight down: tool0 z = -base z, tool0 x = -base x (a rotation of pi about base y)
PEN_DOWN_ROTATION = np.array([[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]])


def paper_to_base(points_mm: np.ndarray, config: RobotConfig, height_mm: float | np.ndarray = 0.0) -> np.ndarray:
    """Drawing points (N, 2) mm (x right, y down) to pen-tip positions (N, 3) m in the base frame."""
    o = np.asarray(config.paper_origin_m, float)
    p = np.asarray(points_mm, float) / 1000.0
    out = np.empty((len(p), 3))
    out[:, 0] = o[0] + p[:, 0]
    out[:, 1] = o[1] - p[:, 1]
    out[:, 2] = o[2] + np.asarray(height_mm, float) / 1000.0
    return out


def base_to_paper(tcp_m: np.ndarray, config: RobotConfig) -> np.ndarray:
    """Inverse of :func:`paper_to_base`: (N, 3) m -> (N, 3) mm as (x, y, height above the paper)."""
    o = np.asarray(config.paper_origin_m, float)
    t = np.asarray(tcp_m, float)
    return np.stack([(t[:, 0] - o[0]), (o[1] - t[:, 1]), (t[:, 2] - o[2])], axis=1) * 1000.0


def fit_drawing(drawing: Drawing, paper_mm: tuple[float, float], margin_mm: float = 5.0) -> Drawing:
    """The drawing scaled uniformly (about its page, aspect kept) and centred to fit the paper inside a margin."""
    pw, ph = paper_mm
    w, h = drawing.width_mm, drawing.height_mm
    scale = min((pw - 2 * margin_mm) / w, (ph - 2 * margin_mm) / h)
    if scale <= 0:
        raise SketchbotInputError(f"a {margin_mm} mm margin leaves no room on a {pw} x {ph} mm paper")
    off = np.array([(pw - w * scale) / 2, (ph - h * scale) / 2])
    return Drawing(pw, ph, [st * scale + off for st in drawing.strokes])


def _waypoints(drawing: Drawing, config: RobotConfig
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Paper points (N, 2) mm, heights (N,) mm, pen-down flags, stroke ids and tangents (:func:`_cut_corners`)
    for a drawing, corners cut and densified."""
    pts, hts, down, sid, tan = [], [], [], [], []
    up = config.pen_up_mm
    strokes = [np.concatenate([s, s]) if len(s) == 1 else s for s in drawing.strokes]

    def akima(m: int) -> np.ndarray:
        return np.zeros(m, np.int8)

    for k, s in enumerate(strokes):
        cut, cut_tan = _cut_corners(s, config.path_tolerance_mm, config.corner_stop_deg)
        s, s_tan = _densify(cut, config.max_segment_mm, cut_tan)
        if config.blend_lifts:  # straight up to the clearance height, then the arm travels while rising
            c = config.clearance_mm
            if k == 0:
                pts.append(s[:1])
                hts.append(np.array([up]))
                down.append(np.array([False]))
                sid.append(np.full(1, -1))
                tan.append(akima(1))
            air = _air_points(s[-1], strokes[k + 1][0], config) if k + 1 < len(strokes) else s[-1:]
            pts += [s[:1], s, s[-1:], air]
            hts += [np.array([c]), np.zeros(len(s)), np.array([c]), np.full(len(air), up)]
            down += [np.array([False]), np.ones(len(s), bool), np.full(1 + len(air), False)]
            sid += [np.full(1, -1), np.full(len(s), k), np.full(1 + len(air), -1)]
            # the clearance points take their contact moves' slopes (straight up / down): the joint path
            # stays on the vertical contact move and bends towards the hop above the clearance, so the arm flies
            # through them (with Akima slopes the contact move bowed sideways past the path tolerance on hops
            # over about 10 mm, and the arm stopped there)
            # and so do the stroke's ends for the hop's run that ends (starts) there: a run's end point takes
            # the slope of its move inside the run only (the stroke's own run reads these flags as Akima)
            s_tan = s_tan.copy()
            s_tan[0], s_tan[-1] = TANGENT_BEFORE, TANGENT_AFTER
            tan += [np.array([TANGENT_AFTER], np.int8), s_tan,
                    np.concatenate([[TANGENT_BEFORE], akima(len(air))]).astype(np.int8)]
        else:
            pts += [s[:1], s, s[-1:]]
            hts += [np.array([up]), np.zeros(len(s)), np.array([up])]
            down += [np.array([False]), np.ones(len(s), bool), np.array([False])]
            sid += [np.full(1, -1), np.full(len(s), k), np.full(1, -1)]
            tan += [akima(1), s_tan, akima(1)]
    if not pts:
        raise SketchbotInputError("the drawing has no strokes to draw")
    p = np.concatenate(pts)
    h = np.concatenate(hts)
    d = np.concatenate(down)
    st = np.concatenate(sid)
    tg = np.concatenate(tan)
    # densify pen-up travel between strokes too (joint interpolation must stay near the straight line)
    travel = ((~d[:-1]) & (~d[1:]) & (h[:-1] == up) & (h[1:] == up)
              & (np.linalg.norm(np.diff(p, axis=0), axis=1) > config.max_segment_mm))
    if not travel.any():
        return p, h, d, st, tg
    out_p, out_h, out_d, out_s, out_t = [p[:1]], [h[:1]], [d[:1]], [st[:1]], [tg[:1]]
    prev = 0
    for i in np.flatnonzero(travel):
        for out, a in ((out_p, p), (out_h, h), (out_d, d), (out_s, st), (out_t, tg)):
            out.append(a[prev + 1:i + 1])
        seg = _densify(np.stack([p[i], p[i + 1]]), config.max_segment_mm)[1:-1]
        out_p.append(seg)
        out_h.append(np.full(len(seg), up))
        out_d.append(np.zeros(len(seg), bool))
        out_s.append(np.full(len(seg), -1))
        out_t.append(akima(len(seg)))
        prev = i
    for out, a in ((out_p, p), (out_h, h), (out_d, d), (out_s, st), (out_t, tg)):
        out.append(a[prev + 1:])
    return tuple(np.concatenate(out) for out in (out_p, out_h, out_d, out_s, out_t))


def _air_points(end: np.ndarray, start: np.ndarray, config: RobotConfig) -> np.ndarray:
    """The pen-up-height points of a blended hop from one stroke's ``end`` to the next one's ``start`` (paper mm):
    the pen climbs from the clearance point above ``end`` to the pen-up height while it moves ``lift_run_mm``
    towards ``start`` (and falls likewise), so the rise, the travel and the lowering are one move with no
    right-angle corner at the pen-up height; a hop shorter than two runs climbs to the pen-up height at its
    middle. The waypoints are at or above the clearance height; the timing keeps the interpolated path at least
    half the clearance up (else the arm stops at every waypoint of the hop), as the RAPID zones do."""
    d = np.asarray(start, float) - np.asarray(end, float)
    dist = float(np.linalg.norm(d))
    run = config.lift_run_mm
    if dist < 1e-9:
        return end[None].astype(float)
    if dist <= 2.0 * run:
        return (0.5 * (end + start))[None].astype(float)
    u = d / dist
    return np.stack([end + run * u, start - run * u]).astype(float)


def _cut_corners(s: np.ndarray, tol_mm: float, stop_deg: float, share: float = 0.8) -> tuple[np.ndarray, np.ndarray]:
    """The stroke ``s`` with each corner the arm passes without stopping (a turn below ``stop_deg``) cut, as a
    controller's zone cuts it, and the waypoints' tangents (:data:`app.motion.timing.TANGENT_AKIMA` ...).

    The vertex gives way to two points on its two moves, ``e`` before and after it, with the cut's middle
    ``share * tol_mm`` off the vertex (``e sin(turn / 2)``) and ``e`` at most 0.4 of either move. The joint path
    is straight along the moves up to the two points (their tangents are the moves') and turns in one Hermite
    arc between them, inside the triangle of the two points and the vertex: within ``share * tol_mm`` of the
    stroke. Why: through a vertex, the interpolated path strays off the two straight moves (by about a move's
    length x turn / 8), so the timing stopped the arm at almost every vertex of a curve drawn as a polyline
    (3,796 stops in 5,005 pen-down waypoints of the photo-contour bench input); through a cut it flies by at the
    speed the arc's curvature allows under the joint limits."""
    tangent = np.zeros(len(s), np.int8)
    if len(s) < 3:
        return s, tangent
    d = np.diff(s, axis=0)
    length = np.linalg.norm(d, axis=1)
    u = d / np.maximum(length, 1e-12)[:, None]
    half = 0.5 * np.arccos(np.clip((u[:-1] * u[1:]).sum(axis=1), -1.0, 1.0))
    with np.errstate(divide="ignore"):
        e = share * tol_mm / np.sin(half)
    e = np.minimum(e, 0.4 * np.minimum(length[:-1], length[1:]))
    # nearly straight (the interpolant stays on the moves anyway) or sharp (the arm stops there) corners stay
    cut = (half > np.radians(0.25)) & (2 * half < np.radians(stop_deg)) & (e > 1e-3)
    if not cut.any():
        return s, tangent
    v = s[1:-1]
    pair = np.stack([v - e[:, None] * u[:-1], v + e[:, None] * u[1:]], axis=1)
    pair[~cut] = v[~cut, None]
    keep = np.ones((len(v), 2), bool)
    keep[~cut, 1] = False
    side = np.zeros((len(v), 2), np.int8)
    side[cut] = (TANGENT_BEFORE, TANGENT_AFTER)
    return (np.concatenate([s[:1], pair[keep], s[-1:]]),
            np.concatenate([tangent[:1], side[keep], tangent[-1:]]))


def _densify(s: np.ndarray, max_len: float, tangent: np.ndarray | None = None) -> np.ndarray | tuple:
    """Insert points so no segment of the polyline is longer than ``max_len``; with ``tangent`` (per point),
    also the tangents of the result (the inserted points: Akima, they lie on a straight move)."""
    seg = np.linalg.norm(np.diff(s, axis=0), axis=1)
    parts = np.maximum(1, np.ceil(seg / max_len).astype(int))
    if (parts == 1).all():
        return s if tangent is None else (s, tangent)
    t = np.concatenate([np.arange(m) / m for m in parts])
    i = np.repeat(np.arange(len(seg)), parts)
    out = np.concatenate([s[i] + (s[i + 1] - s[i]) * t[:, None], s[-1:]])
    if tangent is None:
        return out
    return out, np.concatenate([np.where(t == 0, tangent[i], TANGENT_AKIMA), tangent[-1:]]).astype(np.int8)


def plan_trajectory(drawing: Drawing, config: RobotConfig | None = None) -> Trajectory:
    """Waypoints, joint angles (closed-form IK, continuous branch) and times for drawing ``drawing`` 1:1 on paper.

    Errors (SketchbotInputError) name the first offending point: outside the paper, out of reach, or joint limits.
    """
    config = config or RobotConfig()
    config.validate()
    pw, ph = config.paper_size_mm
    for k, s in enumerate(drawing.strokes):
        outside = (s[:, 0] < -1e-6) | (s[:, 1] < -1e-6) | (s[:, 0] > pw + 1e-6) | (s[:, 1] > ph + 1e-6)
        if outside.any():
            i = int(np.flatnonzero(outside)[0])
            raise SketchbotInputError(f"point {i} of stroke {k} at ({s[i, 0]:.1f}, {s[i, 1]:.1f}) mm lies outside "
                                      f"the {pw:g} x {ph:g} mm paper")
    robot = _robot(config.urdf_path, config.axis5_limit_deg)
    pts, hts, down, sid, tangent = _waypoints(drawing, config)
    tcp = paper_to_base(pts, config, hts)
    tool0 = np.broadcast_to(np.eye(4), (len(tcp), 4, 4)).copy()
    tool0[:, :3, :3] = PEN_DOWN_ROTATION
    tool_len_m = config.tool_length_mm / 1000.0
    tool0[:, :3, 3] = tcp - tool_len_m * PEN_DOWN_ROTATION[:, 2]
    speeds = np.radians(np.asarray(config.joint_speed_deg_s, float))

    def describe(i: int) -> str:
        k = int(sid[i])
        lab = f"stroke {k}" if k >= 0 else "pen-up travel"
        return f"waypoint {i} ({lab}, paper ({pts[i, 0]:.1f}, {pts[i, 1]:.1f}) mm, {hts[i]:.0f} mm up)"

    q, branch = robot.solve_path(tool0, np.radians(config.home_deg), speeds, describe)
    t, at_rest = timed_path(tcp, q, down, config.timing_limits(), lambda qq: robot.tcp(qq, tool_len_m), tangent)
    return Trajectory(t=t, q=q, tcp=tcp, pen_down=down, stroke=sid, config=config, drawing=drawing, branch=branch,
                      at_rest=at_rest)


@lru_cache(maxsize=4)
def _robot(urdf_path: str, axis5_limit_deg: float) -> IRB120:
    return IRB120(urdf_path, axis5_limit_deg)


def robot_for(config: RobotConfig | None = None) -> IRB120:
    config = config or RobotConfig()
    return _robot(config.urdf_path, config.axis5_limit_deg)


def fit_time_model(config: RobotConfig | None = None) -> TimeModel:
    """The planner's pen-up cost (:class:`app.motion.paths.TimeModel`) fitted to this robot's timed trajectory.

    Pen-up runs between two 0.5 mm strokes, 0.5-200 mm apart (pen-tip distance), along x, y and the diagonal,
    at the page centre and near its four corners, are timed by :func:`plan_trajectory` (TOPP-RA under the same
    joint limits and caps as the drawing, lifts as configured): the time from the first stroke's last pen-down
    waypoint to the second's first. ``lift_s``, the acceleration and the speed of the model are a least-squares
    fit (in log space for the two limits, so both stay positive) to those times; the length term at the
    fitted cruise pace. About 1 s: call once per
    robot configuration, not per drawing (the defaults of ``TimeModel`` are this fit for ``RobotConfig()``).
    """
    from scipy.optimize import least_squares

    config = config or RobotConfig()
    pw, ph = config.paper_size_mm
    dists = np.array([0.5, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0])
    samples: list[tuple[float, float]] = []
    for cx, cy in ((0.5, 0.5), (0.2, 0.2), (0.8, 0.2), (0.2, 0.8), (0.8, 0.8)):
        p = np.array([cx * pw, cy * ph])
        for ang in (0.0, 45.0, 90.0):
            u = np.array([math.cos(math.radians(ang)), math.sin(math.radians(ang))])
            for d in dists:
                for sign in (1.0, -1.0):  # the way that stays on the paper (a 200 mm run may fit neither way)
                    a = np.stack([p, p + sign * 0.5 * u])
                    b = a[-1:] + sign * (d + np.array([0.0, 0.5]))[:, None] * u
                    if ((b >= 0) & (b <= np.array([pw, ph]))).all():
                        traj = plan_trajectory(Drawing(pw, ph, [a, b]), config)
                        end1 = np.flatnonzero(traj.stroke == 0)[-1]
                        start2 = np.flatnonzero(traj.stroke == 1)[0]
                        samples.append((float(d), float(traj.t[start2] - traj.t[end1])))
                        break
    d, t = np.array(samples).T

    def model(x: np.ndarray) -> np.ndarray:
        return TimeModel(draw_speed_mm_s=config.draw_speed_mm_s, lift_s=float(x[0]),
                         travel_accel_mm_s2=float(np.exp(x[1])), travel_speed_mm_s=float(np.exp(x[2]))
                         ).travel_s_array(d) + x[0]

    fit = least_squares(lambda x: model(x) - t, x0=np.array([0.2, math.log(5000.0), math.log(500.0)]))
    v = float(np.exp(fit.x[2]))
    return TimeModel(draw_speed_mm_s=config.draw_speed_mm_s, lift_s=float(fit.x[0]),
                     travel_accel_mm_s2=float(np.exp(fit.x[1])), travel_speed_mm_s=v, length_s_per_mm=1.0 / v)
