"""Drawing-time benchmark: the same planned path timed by the previous tool-tip model and by TOPP-RA, one run.

Inputs: OpenMoji line art from the embedded library (``data/library``, ``source == "openmoji"``) composed into
A4 scenes (resvg raster -> sketchbot stroke extraction -> ``plan_paths``, deterministic), like
``bench/paths_bench.py``'s OpenMoji scene; scene k uses seed k.

For each scene, on the waypoints and joint angles of ``plan_trajectory``:
- **old**: the hand-rolled tool-tip model sketchbot used before TOPP-RA (re-implemented here as the baseline,
  :func:`old_time_parameterise`, with its defaults: draw 100, travel 250, vertical 50 mm/s, 2 m/s^2 tip
  acceleration, 0.05 mm junction deviation; no joint acceleration limit, so it may also break limits the new
  timing keeps: the bench prints the old timing's worst joint acceleration over the limit);
- **toppra**: ``plan_trajectory``'s TOPP-RA timing under joint velocity and acceleration limits and tip caps,
  without lift blending (the same waypoints as old);
- **+blend**: the same with lift blending (the default: clearance points 1 mm above each stroke end, the arm at
  rest only on the paper), the "new" of the ratios;
- **bound**: a lower bound on any timing through the same waypoints under the same limits that is at rest where
  the pen meets and leaves the paper: pen-down length at the pen-down cap, plus per pen-up run (stroke end to
  next stroke start: the lift, the travel and the lowering, one move when lifts are blended) the larger of its
  waypoint polyline at the tip caps (contact moves at the vertical cap) and its slowest joint's minimal
  rest-to-rest time for its joint change (bang-coast-bang at that joint's velocity and acceleration limits;
  no path between those two configurations is faster). It ignores curvature, so on pen-down it is loose.
Time is split into pen-down / pen-up travel / lifts (vertical pen moves, both ways) and pen-up = travel + lifts.
With lift blending (the default) the waypoints include the clearance points 1 mm above each stroke end.

    .venv/bin/python bench/drawing_time.py [--scenes 3] [--count 12] [--svg DRAWING.svg ...] [--accel-scale 2]
"""

from __future__ import annotations

import argparse
import io
import math
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from app.motion.model import Drawing  # noqa: E402
from app.motion.paths import PathParams, plan_paths  # noqa: E402
from app.motion.robot import JOINT_ACCEL_DEG_S2, RobotConfig, Trajectory, plan_trajectory  # noqa: E402
from app.motion.strokes import extract_drawing  # noqa: E402
from app.motion.timing import SEGMENT_DOWN, SEGMENT_VERTICAL, segment_kinds, time_parts  # noqa: E402

# the previous model's defaults (RobotConfig before TOPP-RA)
OLD = {"draw_speed_mm_s": 100.0, "travel_speed_mm_s": 250.0, "pen_speed_mm_s": 50.0, "accel_mm_s2": 2000.0,
       "junction_deviation_mm": 0.05}


def openmoji_scene(seed: int, count: int) -> Drawing:
    import resvg_py
    from PIL import Image

    from app.scene.library import EmbeddedLibrary

    lib = EmbeddedLibrary.default()
    assets = sorted((a for a in lib.assets.values() if a.source == "openmoji" and a.format == "svg"),
                    key=lambda a: a.id)
    rng = np.random.default_rng(seed)
    canvas = Image.new("L", (1188, 840), 255)
    for i in rng.choice(len(assets), size=count, replace=False):
        size = int(rng.integers(160, 300))
        svg = (lib.root / assets[i].line_file).read_text(encoding="utf-8")
        png = resvg_py.svg_to_bytes(svg_string=svg, width=size, height=size)
        im = Image.open(io.BytesIO(bytes(png))).convert("RGBA")
        x, y = int(rng.integers(0, 1188 - size)), int(rng.integers(0, 840 - size))
        canvas.paste(im.convert("L"), (x, y), im)
    return extract_drawing(np.array(canvas))


def old_time_parameterise(tcp: np.ndarray, q: np.ndarray, pen_down: np.ndarray,
                          joint_speed_rad_s: np.ndarray) -> np.ndarray:
    """The previous timing (app/motion/robot.py before TOPP-RA), verbatim in substance: per-segment speed caps,
    GRBL junction limits, a forward-backward tip-acceleration pass, trapezoids per segment."""
    n = len(tcp)
    if n < 2:
        return np.zeros(n)
    d = np.diff(tcp * 1000.0, axis=0)
    length = np.linalg.norm(d, axis=1)
    vertical = np.abs(d[:, 2]) > 1e-9
    both_down = pen_down[:-1] & pen_down[1:]
    nominal = np.where(both_down, OLD["draw_speed_mm_s"],
                       np.where(vertical, OLD["pen_speed_mm_s"], OLD["travel_speed_mm_s"]))
    t_joint = (np.abs(np.diff(q, axis=0)) / joint_speed_rad_s).max(axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        v_joint = np.where(t_joint > 0, length / np.maximum(t_joint, 1e-300), np.inf)
    cap = np.minimum(nominal, v_joint)
    acc = OLD["accel_mm_s2"]
    vj = np.zeros(n)
    u = d / np.maximum(length, 1e-12)[:, None]
    cos_t = np.clip(-(u[:-1] * u[1:]).sum(axis=1), -1.0, 1.0)
    sin_half = np.sqrt(np.maximum(0.0, (1.0 - cos_t) / 2.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        v_corner = np.sqrt(acc * OLD["junction_deviation_mm"] * sin_half / np.maximum(1.0 - sin_half, 1e-12))
    vj[1:-1] = np.minimum(np.minimum(cap[:-1], cap[1:]), v_corner)
    stop = vertical[:-1] | vertical[1:] | (length[:-1] < 1e-9) | (length[1:] < 1e-9)
    vj[1:-1][stop] = 0.0
    v = vj.tolist()
    lens = length.tolist()
    for k in range(n - 1):
        v[k + 1] = min(v[k + 1], math.sqrt(v[k] * v[k] + 2 * acc * lens[k]))
    for k in range(n - 2, -1, -1):
        v[k] = min(v[k], math.sqrt(v[k + 1] * v[k + 1] + 2 * acc * lens[k]))
    v0, v1 = np.array(v[:-1]), np.array(v[1:])
    vmax = np.maximum(cap, np.maximum(v0, v1))
    vp = np.minimum(vmax, np.sqrt(np.maximum(0.0, (2 * acc * length + v0**2 + v1**2) / 2.0)))
    cruise = np.maximum(0.0, length - (vp**2 - v0**2) / (2 * acc) - (vp**2 - v1**2) / (2 * acc))
    with np.errstate(divide="ignore", invalid="ignore"):
        dt = (vp - v0) / acc + (vp - v1) / acc + np.where(vp > 0, cruise / np.maximum(vp, 1e-12), 0.0)
    dt = np.maximum(dt, t_joint)
    dt = np.where(length > 0, dt, np.maximum(t_joint, 0.0))
    return np.concatenate([[0.0], np.cumsum(dt)])


def _rest_to_rest_s(dist: np.ndarray, vmax: np.ndarray, amax: np.ndarray) -> np.ndarray:
    """Minimal rest-to-rest time to cover ``dist`` under |v| <= vmax, |a| <= amax (elementwise)."""
    tri = dist <= vmax**2 / amax
    return np.where(tri, 2.0 * np.sqrt(dist / amax), dist / vmax + vmax / amax)


def _from_rest_s(dist: np.ndarray, vmax: np.ndarray, amax: np.ndarray) -> np.ndarray:
    """Minimal time to cover ``dist`` starting at rest (any end speed) under |v| <= vmax, |a| <= amax."""
    return np.where(dist <= vmax**2 / (2 * amax), np.sqrt(2 * dist / amax), dist / vmax + vmax / (2 * amax))


def lower_bound(traj: Trajectory) -> dict[str, float]:
    """Lower bounds (s) on any timing of the drawing through the planned waypoints under the same limits that
    starts and ends each pen-up run at rest on the paper (see the module doc): ``pen_down`` and ``pen_up``
    (lifts + travel; with lift blending the two are one move, so the bound is for both)."""
    c: RobotConfig = traj.config
    tcp_mm = traj.tcp * 1000.0
    down = traj.pen_down
    kinds = segment_kinds(tcp_mm, down)
    length = np.linalg.norm(np.diff(tcp_mm, axis=0), axis=1)
    contact = down[:-1] != down[1:]
    vmax = np.radians(np.asarray(c.joint_speed_deg_s, float))
    amax = np.radians(np.asarray(c.joint_accel_deg_s2, float))
    out = {"pen_down": float(length[kinds == SEGMENT_DOWN].sum() / c.draw_speed_mm_s), "pen_up": 0.0}
    height = tcp_mm[:, 2] - c.paper_origin_m[2] * 1000.0
    up = kinds != SEGMENT_DOWN
    change = np.flatnonzero(np.diff(up.astype(int)) != 0) + 1
    for a, b in zip(np.r_[0, change], np.r_[change, len(kinds)], strict=True):
        if not up[a]:
            continue
        # moves a..b-1: one pen-up run from waypoint a to b; the arm is at rest at its ends on the paper
        vertical_cap = c.pen_speed_mm_s if not c.blend_lifts else c.travel_speed_mm_s
        cap = np.where(contact[a:b], c.pen_speed_mm_s,
                       np.where(kinds[a:b] == SEGMENT_VERTICAL, vertical_cap, c.travel_speed_mm_s))
        tip = float((length[a:b] / cap).sum())
        joints = float(_rest_to_rest_s(np.abs(traj.q[b] - traj.q[a]), vmax, amax).max())
        # and: from rest on the paper up to the first pen-up waypoint, along the pen-up polyline at the cap, and
        # from the last pen-up waypoint down to rest (three disjoint stretches of the run, in this order)
        high = a + np.flatnonzero(np.abs(height[a:b + 1] - c.pen_up_mm) < 1e-6)
        if len(high):
            u1, u2 = int(high[0]), int(high[-1])
            rise = _from_rest_s(np.abs(traj.q[u1] - traj.q[a]), vmax, amax).max() if up[a] and down[a] else 0.0
            fall = _from_rest_s(np.abs(traj.q[b] - traj.q[u2]), vmax, amax).max() if down[b] else 0.0
            joints = max(joints, float(rise + length[u1:u2].sum() / c.travel_speed_mm_s + fall))
        out["pen_up"] += max(tip, joints)
    return out


def max_accel_ratio(t: np.ndarray, q: np.ndarray, amax: np.ndarray) -> float:
    dt = np.diff(t)
    keep = np.r_[True, dt > 1e-12]  # the old model gives zero-length moves zero time
    t, q = t[keep], q[keep]
    dt = np.diff(t)
    v = np.diff(q, axis=0) / dt[:, None]
    a = 2.0 * np.diff(v, axis=0) / (dt[1:] + dt[:-1])[:, None]
    return float((np.abs(a) / amax).max())


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenes", type=int, default=3)
    ap.add_argument("--count", type=int, default=12, help="OpenMoji pictures per scene")
    ap.add_argument("--svg", action="append", default=[], help="also an SVG drawing (e.g. a revision's drawing.svg)")
    ap.add_argument("--accel-scale", type=float, default=1.0,
                    help="joint acceleration limits as this multiple of the assumed ones (a sensitivity check)")
    args = ap.parse_args()
    cfg = RobotConfig(joint_accel_deg_s2=tuple(v * args.accel_scale for v in JOINT_ACCEL_DEG_S2))
    amax = np.radians(np.asarray(cfg.joint_accel_deg_s2, float))
    head = (f"{'scene':>6} {'strokes':>7} {'down mm':>8} {'model':>6} {'total s':>8} {'pen-down':>9} "
            f"{'travel':>7} {'lifts':>7} {'pen-up':>7} {'acc/lim':>8} {'timing s':>8}")
    print(head)
    ratios_old, ratios_bound = [], []
    from app.motion.export import svg_to_drawing

    inputs = [(str(k), lambda k=k: openmoji_scene(k, args.count)) for k in range(args.scenes)]
    inputs += [(Path(f).parent.name or f, lambda f=f: svg_to_drawing(Path(f).read_bytes())) for f in args.svg]
    for k, make in inputs:
        drawing = plan_paths(make(), PathParams(deterministic=True, seed=0))
        t0 = time.perf_counter()
        traj = plan_trajectory(drawing, cfg)
        t_new_wall = time.perf_counter() - t0
        # the previous waypoints (no clearance points) for the old model and for TOPP-RA without blending
        plain = plan_trajectory(drawing, replace(cfg, blend_lifts=False))
        t0 = time.perf_counter()
        t_old = old_time_parameterise(plain.tcp, plain.q, plain.pen_down, np.radians(cfg.joint_speed_deg_s))
        t_old_wall = time.perf_counter() - t0
        s = traj.summary()
        bound = lower_bound(traj)
        rows = [("old", plain, t_old, t_old_wall), ("toppra", plain, plain.t, float("nan")),
                ("+blend", traj, traj.t, t_new_wall)]
        for name, tr, t, wall in rows:
            parts = time_parts(t, tr.tcp, tr.pen_down)
            acc = max_accel_ratio(t, tr.q, amax)
            print(f"{k:>6} {s['strokes']:>7} {s['pen_down_mm']:>8.0f} {name:>6} {t[-1]:>8.2f} "
                  f"{parts['pen_down']:>9.2f} {parts['travel']:>7.2f} {parts['lift']:>7.2f} "
                  f"{parts['travel'] + parts['lift']:>7.2f} {acc:>8.2f} {wall:>8.2f}")
        total_bound = sum(bound.values())
        print(f"{k:>6} {'':>7} {'':>8} {'bound':>6} {total_bound:>8.2f} {bound['pen_down']:>9.2f} "
              f"{'':>7} {'':>7} {bound['pen_up']:>7.2f}")
        ro, rb = traj.t[-1] / t_old[-1], traj.t[-1] / total_bound
        ratios_old.append(ro)
        ratios_bound.append(rb)
        print(f"{k:>6}   new / old = {ro:.3f}   new / bound = {rb:.3f}   "
              f"pen-up runs: {s['strokes']}, new {s['pen_up_s'] / s['strokes']:.3f} s each")
    print(f"\nnew / old: {', '.join(f'{r:.3f}' for r in ratios_old)} (mean {np.mean(ratios_old):.3f});"
          f" new / lower bound: {', '.join(f'{r:.3f}' for r in ratios_bound)} (mean {np.mean(ratios_bound):.3f})")
    print("acc/lim: worst joint acceleration over its limit (finite differences of the waypoints); the old model "
          "has no joint acceleration limit")


if __name__ == "__main__":
    main()
