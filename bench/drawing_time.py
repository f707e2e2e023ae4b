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
- **vpype**: vpype's best order (``linemerge linesort`` and ``linemerge linesort --two-opt``, the better pen-up
  length, as ``bench/paths_bench.py`` runs them, on the same SVG) timed by the same TOPP-RA code with blending.
Time is split into pen-down / pen-up travel / lifts (vertical pen moves, both ways) and pen-up = travel + lifts.
With lift blending (the default) the waypoints include the clearance points 1 mm above each stroke end.
Inputs besides the OpenMoji scenes: photo contours and short random segments made as ``bench/paths_bench.py``
makes them (``--photo`` / ``--random N``; 0 leaves them out). The summary prints, per input and per part, ours
over vpype's order (a), over the old timing model of our plan (b) and over the bound.

    .venv/bin/python bench/drawing_time.py [--scenes 3] [--count 12] [--photo 1] [--random 300]
        [--svg DRAWING.svg ...] [--accel-scale 2] [--order-bound]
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
sys.path.insert(0, str(Path(__file__).resolve().parent))

import paths_bench  # noqa: E402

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


def joint_run_bound(q: np.ndarray, vmax: np.ndarray, amax: np.ndarray) -> float:
    """A lower bound (s) on any rest-to-rest motion through the joint waypoints ``q`` (m, 6) in order under
    |q'| <= vmax, |q''| <= amax per joint: each joint's waypoint sequence, cut at its strict turning points
    (q[k] above or below both neighbours, moves of zero length dropped), is a chain of monotone runs; between
    the instants where the joint is at its extremes the velocity is zero, and it covers at least the run's
    span, so the runs take at least their rest-to-rest times one after the other. The slowest joint bounds
    the whole."""
    if len(q) < 2:
        return 0.0
    worst = 0.0
    for j in range(q.shape[1]):
        dq = np.diff(q[:, j])
        keep = np.abs(dq) > 1e-12
        if not keep.any():
            continue
        y = np.concatenate([[q[0, j]], q[1:, j][keep]])
        step = np.sign(np.diff(y))
        turn = np.flatnonzero(step[1:] != step[:-1]) + 1
        ext = y[np.r_[0, turn, len(y) - 1]]
        worst = max(worst, float(_rest_to_rest_s(np.abs(np.diff(ext)), vmax[j], amax[j]).sum()))
    return worst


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
    out = {"pen_down": float(length[kinds == SEGMENT_DOWN].sum() / c.draw_speed_mm_s), "pen_up": 0.0,
           "pen_down_joint": 0.0, "pen_up_joint": 0.0}
    height = tcp_mm[:, 2] - c.paper_origin_m[2] * 1000.0
    up = kinds != SEGMENT_DOWN
    change = np.flatnonzero(np.diff(up.astype(int)) != 0) + 1
    for a, b in zip(np.r_[0, change], np.r_[change, len(kinds)], strict=True):
        if not up[a]:
            # a stroke, at rest at both ends: the cap on its length, or its joints' turning points
            cap_s = float(length[a:b].sum() / c.draw_speed_mm_s)
            out["pen_down_joint"] += max(cap_s, joint_run_bound(traj.q[a:b + 1], vmax, amax))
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
        out["pen_up_joint"] += max(tip, joints, joint_run_bound(traj.q[a:b + 1], vmax, amax))
    return out


def _stroke_spans(drawing: Drawing, cfg: RobotConfig) -> tuple[Trajectory, np.ndarray, np.ndarray]:
    """The timed trajectory of ``drawing`` and each stroke's first and last pen-down waypoint index."""
    traj = plan_trajectory(drawing, cfg)
    idx = np.flatnonzero(traj.stroke >= 0)
    k = traj.stroke[idx]
    first, last = np.full(len(drawing.strokes), -1), np.full(len(drawing.strokes), -1)
    ids, at = np.unique(k, return_index=True)
    first[ids] = idx[at]
    ids, at = np.unique(k[::-1], return_index=True)
    last[ids] = idx[len(idx) - 1 - at]
    return traj, first, last


def _inside(p: np.ndarray, size: np.ndarray) -> bool:
    return bool(((p >= 0) & (p <= size)).all())


def _run_s(size: np.ndarray, pairs: list[np.ndarray], cfg: RobotConfig) -> np.ndarray:
    """The pen-up run times (s) of ``pairs`` = [stroke, next stroke, ...]: from each pair's first stroke's end to
    its second's start, all timed in one drawing (each run is from rest to rest on the paper)."""
    traj, first, last = _stroke_spans(Drawing(float(size[0]), float(size[1]), pairs), cfg)
    return traj.t[first[1::2]] - traj.t[last[0::2]]


def order_bound(drawing: Drawing, cfg: RobotConfig, hop_mm: float = 0.1, chunk: int = 600) -> dict[str, float]:
    """A lower bound (s) on the drawing time of ``drawing``'s strokes in any order, direction and seam, under the
    same trajectory code (:func:`plan_trajectory`), which holds the arm at rest on the paper where each stroke
    starts and ends. So a drawing's time is exactly the sum of its strokes' pen-down times, each fixed by the
    stroke, its direction and its seam alone, plus the pen-up runs, each fixed by its two end points (and the
    descent to the first stroke and the last lift). The bound is

    - per stroke: its fastest pen-down time over both directions and (a closed stroke) its seams, each variant
      timed by :func:`plan_trajectory`. A closed stroke with a corner sharper than ``corner_stop_deg`` is timed
      with its seam there: the arm rests at that corner anyway, so the seam adds no rest, and a seam anywhere
      else splits one rest-to-rest stretch in two, which is never faster (TOPP-RA is time-optimal along the
      path). Without such a corner: every vertex as the seam (64 evenly spaced ones on longer strokes);
    - per stroke but the first: its fastest pen-up run in, over every start it can have, from ``hop_mm`` away in
      four directions (a run's time grows with its length: measured, ``docs/motion.md``, so a longer run into
      the same start is not faster; a measured floor, not a proof).

    The sum of the per-stroke minima bounds the minimum of the sum. ``pen_down``, ``pen_up`` and ``total``;
    ``pen_up_spread`` and ``total_spread`` add what the runs' lengths cost at least (:func:`run_length_cost`):
    the strokes of a drawing are some way apart, and a run of length d takes at least ``inc(d)`` more than the
    floor at its end, so the runs cost at least ``inc`` summed over a minimum spanning tree of the strokes by
    their distances (the runs join the strokes up in a path, which is a spanning tree, and ``inc`` grows with d)."""
    pw, ph = drawing.width_mm, drawing.height_mm
    variants, variant_of, starts, start_of = [], [], [], []
    for k, st in enumerate(drawing.strokes):
        if len(st) > 2 and np.array_equal(st[0], st[-1]):
            ring = st[:-1]
            into, out = ring - np.roll(ring, 1, axis=0), np.roll(ring, -1, axis=0) - ring
            cos_turn = (into * out).sum(axis=1) / np.maximum(
                np.linalg.norm(into, axis=1) * np.linalg.norm(out, axis=1), 1e-12)
            stops = np.flatnonzero(cos_turn < math.cos(math.radians(cfg.corner_stop_deg)))
            spread = np.unique(np.linspace(0, len(ring) - 1, min(len(ring), 64)).astype(int))
            seams = stops[:1] if len(stops) else spread
            for i in seams:
                loop = np.concatenate([np.roll(ring, -i, axis=0), ring[i:i + 1]])
                variants += [loop, loop[::-1]]
                variant_of += [k, k]
            starts += list(ring)
            start_of += [k] * len(ring)
        else:
            variants += [st, st[::-1]]
            variant_of += [k, k]
            starts += [st[0], st[-1]]
            start_of += [k, k]
    pen_down = np.empty(len(variants))
    c0 = 0
    while c0 < len(variants):  # chunks of about 20 x chunk waypoints
        c1 = c0 + 1 + int(np.searchsorted(np.cumsum([len(v) for v in variants[c0 + 1:]]), 20 * chunk))
        traj, first, last = _stroke_spans(Drawing(pw, ph, variants[c0:c1]), cfg)
        pen_down[c0:c1] = traj.t[last] - traj.t[first]
        c0 = c1
    size = np.array([pw, ph])
    dirs = np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]])
    runs = [(j, u) for j in range(len(starts)) for u in dirs]
    run_in = np.full(len(starts), np.inf)
    for c0 in range(0, len(runs), chunk):
        part = runs[c0:c0 + chunk]
        pairs = []
        for j, u in part:
            s = starts[j]
            p = s + hop_mm * u if _inside(s + hop_mm * u, size) else s - hop_mm * u
            back = p + 0.3 * u if _inside(p + 0.3 * u, size) else p - 0.3 * u
            side = np.array([u[1], -u[0]]) * 0.3
            on = s + side if _inside(s + side, size) else s - side
            pairs += [np.stack([back, p]), np.stack([s, on])]  # a short stroke ending at p, one starting at s
        for (j, _), t in zip(part, _run_s(size, pairs, cfg), strict=True):
            run_in[j] = min(run_in[j], t)
    variant_of, start_of = np.asarray(variant_of), np.asarray(start_of)
    n = len(drawing.strokes)
    down = np.array([pen_down[variant_of == k].min() for k in range(n)])
    into = np.array([run_in[start_of == k].min() for k in range(n)])
    up = float(into.sum() - into.max()) if n else 0.0
    spread = up + run_length_cost(drawing, cfg)
    return {"pen_down": float(down.sum()), "pen_up": up, "total": float(down.sum()) + up,
            "pen_up_spread": spread, "total_spread": float(down.sum()) + spread}


#: Run lengths (mm) at which :func:`run_length_cost` measures the least extra time of a run over its floor.
RUN_LENGTHS_MM = (0.1, 1.0, 2.0, 5.0, 8.0, 12.0, 16.0, 20.0, 30.0, 40.0, 60.0, 100.0, 150.0, 200.0)


def run_length_cost(drawing: Drawing, cfg: RobotConfig, spacing_mm: float = 0.5) -> float:
    """The least time (s) the pen-up runs of any order of ``drawing``'s strokes spend beyond their floors because
    the strokes lie apart: ``inc(d)`` = the least extra time of a run of length d over a 0.1 mm run ending at the
    same place, over five places on the page (centre, four corners at 20 / 80 %), four directions, and the
    lengths of :data:`RUN_LENGTHS_MM` (``inc`` of the largest listed length <= d: the run's time grows with its
    length, measured), summed over the edges of a minimum spanning tree of the strokes by their distances (the
    strokes sampled every ``spacing_mm`` and each edge shortened by ``spacing_mm``, so no distance is
    overestimated)."""
    pw, ph = drawing.width_mm, drawing.height_mm
    size = np.array([pw, ph])
    lengths = np.asarray(RUN_LENGTHS_MM)
    inc = np.full(len(lengths), np.inf)
    dirs = np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]])
    for cx, cy in ((0.5, 0.5), (0.2, 0.2), (0.8, 0.2), (0.2, 0.8), (0.8, 0.8)):
        end = np.array([cx * pw, cy * ph])
        times = np.full((len(dirs), len(lengths)), np.inf)
        for i, u in enumerate(dirs):
            pairs, fits = [], []
            for j, d in enumerate(lengths):
                p = end - d * u  # the run comes from p, d away, and ends at the place
                if _inside(p, size) and _inside(p - 0.3 * u, size):
                    pairs += [np.stack([p - 0.3 * u, p]), np.stack([end, end + 0.3 * np.array([u[1], -u[0]])])]
                    fits.append(j)
            if fits:
                times[i, fits] = _run_s(size, pairs, cfg)
        floor = times[:, 0].min()
        inc = np.minimum(inc, (times - floor).min(axis=0))
    inc = np.maximum(np.minimum.accumulate(inc[::-1])[::-1], 0.0)  # the least over this and every longer length
    pts, grp = [], []
    for k, st in enumerate(drawing.strokes):
        step = np.linalg.norm(np.diff(st, axis=0), axis=1)
        for a, b, m in zip(st[:-1], st[1:], np.ceil(step / spacing_mm).astype(int), strict=True):
            pts.append(a + np.linspace(0.0, 1.0, max(m, 1), endpoint=False)[:, None] * (b - a))
            grp.append(np.full(max(m, 1), k))
        pts.append(st[-1:])
        grp.append(np.full(1, k))
    tree = paths_bench.stroke_spanning_tree(np.concatenate(pts), np.concatenate(grp))
    if tree is None:
        return 0.0
    d = tree.data[tree.data > 1e-6] - spacing_mm  # the edges between strokes
    step_at = np.searchsorted(lengths, d, side="right") - 1  # the largest listed length <= d
    return float(np.where(step_at >= 0, inc[np.maximum(step_at, 0)], 0.0).sum())


def vpype_best(drawing: Drawing) -> Drawing:
    """vpype's best order of ``drawing`` (the better pen-up length of ``linemerge linesort`` with and without
    ``--two-opt``, as ``bench/paths_bench.py`` runs them), read back as a drawing in mm."""
    import tempfile

    import vpype as vp
    import vpype_cli

    from app.motion.export import drawing_to_svg

    px_mm = 25.4 / 96.0
    best = None
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "in.svg"
        path.write_text(drawing_to_svg(drawing))
        for pipe in ("linemerge linesort", "linemerge linesort --two-opt"):
            doc = vp.read_multilayer_svg(str(path), quantization=0.05 / px_mm)
            out = vpype_cli.execute(pipe, doc)
            strokes = [np.stack([line.real, line.imag], axis=1) * px_mm
                       for layer in out.layers.values() for line in layer]
            d = Drawing(drawing.width_mm, drawing.height_mm,
                        [np.clip(st, 0.0, [drawing.width_mm, drawing.height_mm]) for st in strokes if len(st)])
            if best is None or d.pen_up_length() < best.pen_up_length():
                best = d
    assert best is not None
    return best


def max_accel_ratio(t: np.ndarray, q: np.ndarray, amax: np.ndarray) -> float:
    dt = np.diff(t)
    keep = np.r_[True, dt > 1e-12]  # the old model gives zero-length moves zero time
    t, q = t[keep], q[keep]
    dt = np.diff(t)
    v = np.diff(q, axis=0) / dt[:, None]
    a = 2.0 * np.diff(v, axis=0) / (dt[1:] + dt[:-1])[:, None]
    return float((np.abs(a) / amax).max())


def _inputs(args: argparse.Namespace) -> list[tuple[str, str, object]]:
    """(name, kind, maker) per input: kind "art" (line art), "photo" or "random"."""
    from app.motion.export import svg_to_drawing

    out: list[tuple[str, str, object]] = [(f"om{k}", "art", lambda k=k: openmoji_scene(k, args.count))
                                          for k in range(args.scenes)]
    out += [(f"photo{k}", "photo", lambda k=k: paths_bench.photo_contours(k)[0]) for k in range(args.photo)]
    if args.random:
        out.append((f"rand{args.random}", "random", lambda: paths_bench.random_segments(args.random, 0)))
    out += [(Path(f).parent.name or f, "art", lambda f=f: svg_to_drawing(Path(f).read_bytes())) for f in args.svg]
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenes", type=int, default=3)
    ap.add_argument("--count", type=int, default=12, help="OpenMoji pictures per scene")
    ap.add_argument("--photo", type=int, default=1, help="photo-contour inputs (paths_bench.photo_contours)")
    ap.add_argument("--random", type=int, default=300, help="random short segments (0: none)")
    ap.add_argument("--svg", action="append", default=[], help="also an SVG drawing (e.g. a revision's drawing.svg)")
    ap.add_argument("--accel-scale", type=float, default=1.0,
                    help="joint acceleration limits as this multiple of the assumed ones (a sensitivity check)")
    ap.add_argument("--order-bound", action="store_true",
                    help="also bound any order of our strokes under the same trajectory code (order_bound; slow: "
                         "minutes per input)")
    args = ap.parse_args()
    cfg = RobotConfig(joint_accel_deg_s2=tuple(v * args.accel_scale for v in JOINT_ACCEL_DEG_S2))
    amax = np.radians(np.asarray(cfg.joint_accel_deg_s2, float))
    head = (f"{'input':>8} {'strokes':>7} {'down mm':>8} {'model':>6} {'total s':>8} {'pen-down':>9} "
            f"{'travel':>7} {'lifts':>7} {'pen-up':>7} {'acc/lim':>8} {'timing s':>8}")
    print(head)
    summary = []
    order_rows = []

    def new_parts(tr: Trajectory) -> dict[str, float]:
        return time_parts(tr.t, tr.tcp, tr.pen_down)

    for k, kind, make in _inputs(args):
        raw = make()
        t0 = time.perf_counter()
        drawing = plan_paths(raw, PathParams(deterministic=True, seed=0))
        t_plan = time.perf_counter() - t0
        t0 = time.perf_counter()
        traj = plan_trajectory(drawing, cfg)
        t_new_wall = time.perf_counter() - t0
        # the previous waypoints (no clearance points) for the old model and for TOPP-RA without blending
        plain = plan_trajectory(drawing, replace(cfg, blend_lifts=False))
        t0 = time.perf_counter()
        t_old = old_time_parameterise(plain.tcp, plain.q, plain.pen_down, np.radians(cfg.joint_speed_deg_s))
        t_old_wall = time.perf_counter() - t0
        vp_drawing = vpype_best(raw)
        vp_traj = plan_trajectory(vp_drawing, cfg)
        bound = lower_bound(traj)
        rows = [("old", plain, t_old, t_old_wall), ("toppra", plain, plain.t, float("nan")),
                ("+blend", traj, traj.t, t_new_wall), ("vpype", vp_traj, vp_traj.t, float("nan"))]
        parts_of = {}
        worst = 0.0
        for name, tr, t, wall in rows:
            parts = time_parts(t, tr.tcp, tr.pen_down)
            parts_of[name] = parts
            acc = max_accel_ratio(t, tr.q, amax)
            if name != "old":
                worst = max(worst, acc)
            n_strokes = len(tr.drawing.strokes)
            print(f"{k:>8} {n_strokes:>7} {tr.drawing.pen_down_length():>8.0f} {name:>6} {t[-1]:>8.2f} "
                  f"{parts['pen_down']:>9.2f} {parts['travel']:>7.2f} {parts['lift']:>7.2f} "
                  f"{parts['travel'] + parts['lift']:>7.2f} {acc:>8.2f} {wall:>8.2f}")
        if args.order_bound and kind != "random":
            ob = order_bound(drawing, cfg)
            order_rows.append((k, ob, traj.t[-1], vp_traj.t[-1], new_parts(traj)))
        total_bound = bound["pen_down"] + bound["pen_up"]
        total_joint = bound["pen_down_joint"] + bound["pen_up_joint"]
        print(f"{k:>8} {'':>7} {'':>8} {'bound':>6} {total_bound:>8.2f} {bound['pen_down']:>9.2f} "
              f"{'':>7} {'':>7} {bound['pen_up']:>7.2f}")
        print(f"{k:>8} {'':>7} {'':>8} {'bound2':>6} {total_joint:>8.2f} {bound['pen_down_joint']:>9.2f} "
              f"{'':>7} {'':>7} {bound['pen_up_joint']:>7.2f}")
        new, old, vpp = parts_of["+blend"], parts_of["old"], parts_of["vpype"]
        for parts in (new, old, vpp):
            parts["pen_up"] = parts["travel"] + parts["lift"]
        ours = traj.t[-1]
        summary.append((k, kind, ours / vp_traj.t[-1], ours / t_old[-1], ours / total_bound,
                        new["pen_down"] / vpp["pen_down"], new["pen_up"] / vpp["pen_up"],
                        new["pen_down"] / old["pen_down"], new["pen_up"] / old["pen_up"],
                        new["pen_down"] / bound["pen_down"], new["pen_up"] / bound["pen_up"],
                        worst, drawing.pen_up_length() / vp_drawing.pen_up_length(), len(drawing.strokes),
                        len(vp_drawing.strokes), t_plan, ours / total_joint,
                        new["pen_down"] / bound["pen_down_joint"],
                        new["pen_up"] / bound["pen_up_joint"]))
    print("\n## ours (planned, TOPP-RA, blended) against (a) vpype's best order timed the same way, (b) our plan "
          "under the old timing model, and the lower bound; total (pen-down / pen-up = travel + lifts)")
    print("targets on line art and photo contours: (a) <= 0.97, (b) <= 0.85, bound <= 1.10, every joint within "
          "its limits (acc/lim <= 1)")
    print(f"{'input':>8} {'kind':>6} {'/ (a) vpype':>22} {'/ (b) old model':>22} {'/ bound':>22} "
          f"{'/ bound2':>22} {'acc/lim':>8} {'up mm / vpype':>13} {'strokes ours/vpype':>18} {'plan s':>7}")
    for (k, kind, ra, rb, rl, ad, au, bd, bu, ld, lu, worst, rup, ns, nv, tp, r2, ld2, lu2) in summary:
        ok = kind == "random" or (ra <= 0.97 and rb <= 0.85 and rl <= 1.10 and worst <= 1.0 + 1e-6)
        print(f"{k:>8} {kind:>6} {ra:>7.3f} ({ad:.3f} / {au:.3f}) {rb:>7.3f} ({bd:.3f} / {bu:.3f}) "
              f"{rl:>7.3f} ({ld:.3f} / {lu:.3f}) {r2:>7.3f} ({ld2:.3f} / {lu2:.3f}) {worst:>8.3f} "
              f"{rup:>13.3f} {ns:>8}/{nv:<9} {tp:>7.2f}  {'OK' if ok else 'MISS'}")
    print("bound: pen-down length at the cap + per pen-up run its caps or its joints' net change (module doc); "
          "bound2: the same, each stroke and each pen-up run also at least its slowest joint's turning-point "
          "chain (joint_run_bound)")
    print("acc/lim: worst joint acceleration over its limit (finite differences of the waypoints) of the TOPP-RA "
          "timings; the old model has no joint acceleration limit")
    if order_rows:
        print("\n## any order, direction and seams of our strokes, under the same trajectory code (order_bound)")
        print(f"{'input':>8} {'ours s':>8} {'bound s':>8} {'pen-down':>17} {'pen-up':>15} {'bound / vpype':>13} "
              f"{'+ spread s':>10} {'/ vpype':>8} {'0.97 x vpype':>12}")
        for k, ob, ours, vpp, parts in order_rows:
            up = parts["travel"] + parts["lift"]
            print(f"{k:>8} {ours:>8.2f} {ob['total']:>8.2f} {ob['pen_down']:>8.2f} / {parts['pen_down']:>6.2f} "
                  f"{ob['pen_up']:>6.2f} / {up:>6.2f} {ob['total'] / vpp:>13.5f} {ob['total_spread']:>10.2f} "
                  f"{ob['total_spread'] / vpp:>8.5f} {0.97 * vpp:>12.2f}")
        print("bound s: the strokes' fastest pen-down times plus their fastest pen-up runs in (module doc of "
              "order_bound), against ours (bound / ours per part); + spread: and what the runs' lengths cost at "
              "least (run_length_cost); above 0.97 x vpype: no order of these strokes meets (a)")


if __name__ == "__main__":
    main()
