"""Exports of drawings and trajectories: SVG (mm), SVG import, trajectory.json / CSV, ABB RAPID, GRBL G-code.

- SVG: width/height in mm with a matching viewBox (1 user unit = 1 mm), one ``<path>`` per stroke; vpype and
  Inkscape read it at 1:1.
- ``svg_to_drawing``: any SVG's paths, polylines, polygons, lines, rects, circles and ellipses with their
  transforms (svgelements), curves flattened to ``curve_tolerance_mm``; sizes in mm, cm, in, pt, pc, px (96/in).
- ``trajectory.json``: schema ``sketchbot.trajectory/1`` (DESIGN.md), units mm / deg / s.
- RAPID: one module with tooldata (positive mass), wobjdata for the paper, speeddata, zonedata, ``ConfL \\Off``,
  ``SingArea \\Wrist``, ``MoveAbsJ`` home, one ``MoveL`` per waypoint; :func:`trajectory_to_rapid_modules`
  splits long programs into several modules.
- :func:`export_bundle`: the files of a drawn trajectory under the names the pipeline serves them by
  (``preview.png``, ``drawing.svg``, ``trajectory.json``, ``trajectory.csv``, ``program.mod``, ``drawing.gcode``);
  the pipeline and ``sketchbot robot`` both write this bundle.
"""

from __future__ import annotations

import io
import json
import math
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass

import numpy as np
from PIL import Image

from app.errors import SketchbotInputError
from app.motion.model import Drawing
from app.motion.robot import PEN_DOWN_ROTATION, ROBOT_NAME, Trajectory
from app.motion.simulate import simulate_drawing

MAX_SVG_BYTES = 100 * 1024 * 1024


def svg_too_large(size: int, name: str = "SVG") -> SketchbotInputError:
    """The one message for an SVG over :data:`MAX_SVG_BYTES` (exact sizes: a rounded "100 MB" reads as a tie)."""
    return SketchbotInputError(
        f"{name} is {size:,} bytes ({size / 2**20:.1f} MiB); the limit is {MAX_SVG_BYTES:,} bytes "
        f"({MAX_SVG_BYTES / 2**20:.0f} MiB)"
    )
TRAJECTORY_SCHEMA = "sketchbot.trajectory/1"
_UNIT_MM = {"mm": 1.0, "cm": 10.0, "in": 25.4, "pt": 25.4 / 72.0, "pc": 25.4 / 6.0, "px": 25.4 / 96.0, "": 25.4 / 96.0,
            "q": 0.25}
_LENGTH_RE = re.compile(r"^\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)\s*([a-zA-Z%]*)\s*$")


# --------------------------------------------------------------------------------------------- SVG out


def _fmt(v: float) -> str:
    s = f"{v:.3f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def drawing_to_svg(drawing: Drawing, *, stroke_width_mm: float = 0.5, colour: str = "black") -> str:
    """The drawing as an SVG document in millimetres: one path per stroke, in drawing order."""
    w, h = _fmt(drawing.width_mm), _fmt(drawing.height_mm)
    out = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}mm" height="{h}mm" viewBox="0 0 {w} {h}">',
        f'<g fill="none" stroke="{colour}" stroke-width="{_fmt(stroke_width_mm)}" stroke-linecap="round" '
        'stroke-linejoin="round">',
    ]
    for s in drawing.strokes:
        if len(s) == 1:
            s = np.concatenate([s, s])
        coords = " ".join(f"{_fmt(x)},{_fmt(y)}" for x, y in s.tolist())
        first, _, rest = coords.partition(" ")
        out.append(f'<path d="M{first} L{rest}"/>')
    out.append("</g>")
    out.append("</svg>")
    return "\n".join(out) + "\n"


# --------------------------------------------------------------------------------------------- SVG in


def _length_mm(value: str | None, what: str) -> float | None:
    if value is None:
        return None
    m = _LENGTH_RE.match(value)
    if not m:
        raise SketchbotInputError(f"SVG {what} {value!r} is not a length")
    unit = m.group(2).lower()
    if unit == "%":
        return None  # relative to the viewport: fall back to the viewBox
    if unit not in _UNIT_MM:
        raise SketchbotInputError(f"SVG {what} {value!r} has an unknown unit {m.group(2)!r} "
                                  "(use mm, cm, in, pt, pc or px)")
    return float(m.group(1)) * _UNIT_MM[unit]


def svg_to_drawing(text: str | bytes, *, curve_tolerance_mm: float = 0.05) -> Drawing:
    """Parse an SVG into a Drawing in millimetres (origin top-left, y down).

    Raises SketchbotInputError for input over 100 MB, text that is not XML, a root that is not ``<svg>``, a size
    with an unknown unit, or no drawable geometry.
    """
    import svgelements as se

    if isinstance(text, bytes):
        if len(text) > MAX_SVG_BYTES:
            raise svg_too_large(len(text))
        try:
            text = text.decode("utf-8")
        except UnicodeDecodeError:
            raise SketchbotInputError("SVG is not UTF-8 text") from None
    if len(text) > MAX_SVG_BYTES:
        raise svg_too_large(len(text))
    if not text.strip():
        raise SketchbotInputError("SVG is empty")
    try:
        root = ET.fromstring(text)
    except ET.ParseError as exc:
        raise SketchbotInputError(f"SVG is not well-formed XML: {exc}") from None
    if root.tag.rsplit("}", 1)[-1] != "svg":
        raise SketchbotInputError(f"not an SVG document: the root element is <{root.tag.rsplit('}', 1)[-1]}>")
    w_mm = _length_mm(root.get("width"), "width")
    h_mm = _length_mm(root.get("height"), "height")
    try:
        svg = se.SVG.parse(io.StringIO(text), ppi=96.0)
    except Exception as exc:  # svgelements raises many kinds on malformed attributes
        raise SketchbotInputError(f"cannot read the SVG: {type(exc).__name__}: {exc}") from None
    px_mm = 25.4 / 96.0
    if w_mm is None:
        w_mm = float(svg.width) * px_mm if svg.width else None
    if h_mm is None:
        h_mm = float(svg.height) * px_mm if svg.height else None
    tol_px = max(curve_tolerance_mm, 1e-3) / px_mm
    strokes: list[np.ndarray] = []
    for el in svg.elements():
        if not isinstance(el, se.Shape):
            continue
        if el.values.get("visibility") in ("hidden", "collapse") or el.values.get("display") == "none":
            continue
        try:
            path = el if isinstance(el, se.Path) else se.Path(el)
            segments = list(path.segments())
        except Exception:  # a degenerate shape (zero radius...): nothing to draw
            continue
        cur: list[np.ndarray] = []
        for seg in segments:
            if isinstance(seg, se.Move):
                if len(cur) > 1:
                    strokes.append(np.concatenate(cur))
                cur = [np.array([[seg.end.x, seg.end.y]])]
            elif isinstance(seg, (se.Line, se.Close)):
                if seg.end is None:
                    continue
                if not cur and seg.start is not None:
                    cur = [np.array([[seg.start.x, seg.start.y]])]
                cur.append(np.array([[seg.end.x, seg.end.y]]))
            else:  # curves: flatten to the tolerance
                if not cur and seg.start is not None:
                    cur = [np.array([[seg.start.x, seg.start.y]])]
                try:
                    length = float(seg.length(error=1e-3))
                except Exception:
                    length = 0.0
                m = max(2, min(4096, int(math.ceil(math.sqrt(max(length, 0.0) / tol_px) * 2)) + 1))
                pts = np.asarray(seg.npoint(np.linspace(0.0, 1.0, m)), float)
                cur.append(pts[1:])
        if len(cur) > 1:
            strokes.append(np.concatenate(cur))
    strokes = [s * px_mm for s in strokes if np.isfinite(s).all()]
    if not strokes:
        raise SketchbotInputError("SVG has no paths, lines or shapes to draw")
    if w_mm is None or h_mm is None or w_mm <= 0 or h_mm <= 0:
        allp = np.concatenate(strokes)
        w_mm = float(allp[:, 0].max()) if w_mm is None or w_mm <= 0 else w_mm
        h_mm = float(allp[:, 1].max()) if h_mm is None or h_mm <= 0 else h_mm
    return Drawing(float(w_mm), float(h_mm), strokes)


# --------------------------------------------------------------------------------------------- trajectory


def _pen_labels(traj: Trajectory) -> list[str]:
    return ["down" if d else "up" for d in traj.pen_down.tolist()]


def trajectory_to_json(traj: Trajectory) -> dict:
    """The ``sketchbot.trajectory/1`` document: waypoints with t (s), q (deg, controller), tcp (mm, base), pen."""
    c = traj.config
    q = np.round(np.degrees(traj.q), 6).tolist()
    tcp = np.round(traj.tcp * 1000.0, 4).tolist()
    t = np.round(traj.t, 6).tolist()  # microseconds: finite differences of the samples stay meaningful
    pens = _pen_labels(traj)
    return {
        "schema": TRAJECTORY_SCHEMA,
        "robot": ROBOT_NAME,
        "units": {"length": "mm", "angle": "deg", "time": "s"},
        "tool": {"length_mm": c.tool_length_mm, "mass_kg": c.tool_mass_kg, "cog_mm": list(c.tool_cog_mm),
                 "pen_up_mm": c.pen_up_mm},
        "paper": {"origin": [round(v * 1000.0, 4) for v in c.paper_origin_m], "size": list(c.paper_size_mm),
                  "x_axis": [1.0, 0.0, 0.0], "y_axis": [0.0, -1.0, 0.0]},
        "speeds": {"draw_mm_s": c.draw_speed_mm_s, "travel_mm_s": c.travel_speed_mm_s,
                   "pen_mm_s": c.pen_speed_mm_s, "joint_deg_s": list(c.joint_speed_deg_s),
                   "joint_accel_deg_s2": list(c.joint_accel_deg_s2)},
        "duration_s": round(traj.duration_s, 4),
        "waypoints": [{"t": t[i], "q": q[i], "tcp": tcp[i], "pen": pens[i]} for i in range(len(t))],
    }


def trajectory_to_csv(traj: Trajectory) -> str:
    """One line per waypoint: t, q1..q6 (deg), x, y, z (mm, base frame), pen."""
    lines = ["t_s,q1_deg,q2_deg,q3_deg,q4_deg,q5_deg,q6_deg,x_mm,y_mm,z_mm,pen"]
    q = np.degrees(traj.q)
    tcp = traj.tcp * 1000.0
    for i, pen in enumerate(_pen_labels(traj)):
        lines.append(f"{traj.t[i]:.6f}," + ",".join(f"{v:.4f}" for v in [*q[i], *tcp[i]]) + f",{pen}")
    return "\n".join(lines) + "\n"


def _quaternion(r: np.ndarray) -> list[float]:
    """Unit quaternion [q1 (w), q2, q3, q4] (ABB order) of a rotation matrix, q1 >= 0."""
    m = r
    tr = m[0, 0] + m[1, 1] + m[2, 2]
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        q = [0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s]
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2]) * 2
        q = [(m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s]
    elif m[1, 1] > m[2, 2]:
        s = math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2]) * 2
        q = [(m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s]
    else:
        s = math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1]) * 2
        q = [(m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s]
    if q[0] < 0:
        q = [-v for v in q]
    return [0.0 if abs(v) < 1e-12 else v for v in q]


# paper work object: x along base x, y along base -y, z into the paper (base -z)
_WOBJ_ROTATION = np.diag([1.0, -1.0, -1.0])


def _num(v: float, digits: int = 3) -> str:
    s = f"{v:.{digits}f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def _rapid_header(traj: Trajectory, name: str) -> list[str]:
    c = traj.config
    o = [v * 1000.0 for v in c.paper_origin_m]
    wq = _quaternion(_WOBJ_ROTATION)
    cog = c.tool_cog_mm
    return [
        f"MODULE {name}",
        "  ! sketchbot drawing for the ABB IRB 120-3/0.58: pen tool, paper work object, a linear move per waypoint",
        f"  PERS tooldata tPen := [TRUE, [[0, 0, {_num(c.tool_length_mm)}], [1, 0, 0, 0]], "
        f"[{_num(c.tool_mass_kg)}, [{_num(cog[0])}, {_num(cog[1])}, {_num(cog[2])}], [1, 0, 0, 0], 0, 0, 0]];",
        f"  PERS wobjdata wPaper := [FALSE, TRUE, \"\", [[{_num(o[0])}, {_num(o[1])}, {_num(o[2])}], "
        f"[{', '.join(_num(v, 6) for v in wq)}]], [[0, 0, 0], [1, 0, 0, 0]]];",
        f"  CONST speeddata vDraw := [{_num(c.draw_speed_mm_s)}, 500, 5000, 1000];",
        f"  CONST speeddata vTravel := [{_num(c.travel_speed_mm_s)}, 500, 5000, 1000];",
        f"  CONST speeddata vPen := [{_num(c.pen_speed_mm_s)}, 500, 5000, 1000];",
        "  CONST zonedata zDraw := [FALSE, 0.3, 0.3, 0.3, 0.03, 0.3, 0.03];",
        "  CONST zonedata zTravel := [FALSE, 2, 3, 3, 0.3, 3, 0.3];",
        "  CONST jointtarget jHome := [[" + ", ".join(_num(v) for v in c.home_deg)
        + "], [9E9, 9E9, 9E9, 9E9, 9E9, 9E9]];",
    ]


def rapid_move_speeds(traj: Trajectory) -> np.ndarray:
    """The pen-tip speed (mm/s) of the move into each waypoint that reproduces the trajectory's timing: its length
    over its duration (the first waypoint's, the approach from home, is not timed: 0). Zero-length moves give
    0; their time is a ``WaitTime``."""
    seg = np.linalg.norm(np.diff(traj.tcp, axis=0), axis=1) * 1000.0
    dt = np.diff(traj.t)
    v = np.where(seg > 1e-9, seg / np.maximum(dt, 1e-12), 0.0)
    return np.concatenate([[0.0], v])


def _rapid_moves(traj: Trajectory, lo: int, hi: int) -> list[str]:
    c = traj.config
    paper = (traj.tcp[lo:hi] - np.asarray(c.paper_origin_m)) @ _WOBJ_ROTATION * 1000.0  # rows: R^T p
    rot = _quaternion(_WOBJ_ROTATION.T @ PEN_DOWN_ROTATION)
    rq = ", ".join(_num(v, 6) for v in rot)
    qd = np.degrees(traj.q[lo:hi])
    cf = np.floor(qd[:, [0, 3, 5]] / 90.0).astype(int)
    branch = traj.branch[lo:hi] if len(traj.branch) == len(traj.t) else np.zeros(hi - lo, int)
    down = traj.pen_down
    speeds = rapid_move_speeds(traj)
    lines = []
    for k in range(hi - lo):
        i = lo + k
        x, y, z = paper[k]
        both_down = down[i] and (i == 0 or down[i - 1])
        moving_pen = down[i] != (down[i - 1] if i > 0 else False)
        speed, zone = ("vDraw", "zDraw") if both_down else (("vPen", "fine") if moving_pen or (
            i + 1 < len(down) and down[i + 1]) else ("vTravel", "zTravel"))
        # \V: the move's speed in the timed trajectory (its length over its duration), so the program's
        # speeddata reproduce trajectory.json's time stamps; the named speeddata are the caps
        v = f"\\V:={_num(max(float(speeds[i]), 0.01), 2)}" if i > 0 and speeds[i] > 0 else ""
        lines.append(f"    MoveL [[{_num(x)}, {_num(y)}, {_num(z)}], [{rq}], "
                     f"[{cf[k, 0]}, {cf[k, 1]}, {cf[k, 2]}, {int(branch[k])}], "
                     f"[9E9, 9E9, 9E9, 9E9, 9E9, 9E9]], {speed}{v}, {zone}, tPen \\WObj:=wPaper;")
        if i > 0 and speeds[i] == 0 and traj.t[i] > traj.t[i - 1]:  # a dot: the pen rests on the paper
            lines.append(f"    WaitTime {_num(float(traj.t[i] - traj.t[i - 1]), 4)};")
    return lines


def trajectory_to_rapid(traj: Trajectory, module_name: str = "SketchbotDraw") -> str:
    """One RAPID module drawing the whole trajectory (see :func:`trajectory_to_rapid_modules` to split)."""
    lines = _rapid_header(traj, module_name)
    lines += ["", "  PROC main()", "    ConfL \\Off;", "    SingArea \\Wrist;",
              "    MoveAbsJ jHome, vTravel, fine, tool0;"]
    lines += _rapid_moves(traj, 0, len(traj.t))
    lines += ["    MoveAbsJ jHome, vTravel, fine, tool0;", "  ENDPROC", "ENDMODULE"]
    return "\n".join(lines) + "\n"


def trajectory_to_rapid_modules(traj: Trajectory, max_moves: int = 5000,
                                module_name: str = "SketchbotDraw") -> dict[str, str]:
    """Split a long program: a main module (data + ``main``) calling ``Draw1..DrawN`` in part modules.

    Returns ``{filename: text}``; each part module holds at most ``max_moves`` MoveL instructions.
    """
    if max_moves < 1:
        raise SketchbotInputError("max_moves must be at least 1")
    n = len(traj.t)
    parts = max(1, math.ceil(n / max_moves))
    files: dict[str, str] = {}
    main = _rapid_header(traj, module_name)
    main += ["", "  PROC main()", "    ConfL \\Off;", "    SingArea \\Wrist;",
             "    MoveAbsJ jHome, vTravel, fine, tool0;"]
    main += [f"    Draw{p + 1};" for p in range(parts)]
    main += ["    MoveAbsJ jHome, vTravel, fine, tool0;", "  ENDPROC", "ENDMODULE"]
    files[f"{module_name}.mod"] = "\n".join(main) + "\n"
    for p in range(parts):
        lo, hi = p * max_moves, min(n, (p + 1) * max_moves)
        body = [f"MODULE {module_name}Part{p + 1}", f"  PROC Draw{p + 1}()"]
        body += _rapid_moves(traj, lo, hi)
        body += ["  ENDPROC", "ENDMODULE"]
        files[f"{module_name}Part{p + 1}.mod"] = "\n".join(body) + "\n"
    return files


# --------------------------------------------------------------------------------------------- G-code


@dataclass(frozen=True)
class GcodeParams:
    """GRBL pen plotter: pen commands, feeds (mm/min), dwell after pen moves (s), y flipped to y-up machines."""

    pen_up: str = "M5"
    pen_down: str = "M3 S1000"
    draw_feed_mm_min: float = 3000.0
    travel_feed_mm_min: float = 6000.0
    dwell_s: float = 0.15
    flip_y: bool = True


def drawing_to_gcode(drawing: Drawing, params: GcodeParams | None = None) -> str:
    """G-code for GRBL: G21/G90, pen up, then per stroke G0 to its start, pen down, G1 along it, pen up."""
    p = params or GcodeParams()
    h = drawing.height_mm

    def xy(pt: np.ndarray) -> str:
        y = h - pt[1] if p.flip_y else pt[1]
        return f"X{_num(float(pt[0]))} Y{_num(float(y))}"

    dwell = [f"G4 P{_num(p.dwell_s)}"] if p.dwell_s > 0 else []
    out = [f"; sketchbot drawing {_num(drawing.width_mm)} x {_num(drawing.height_mm)} mm, "
           f"{len(drawing.strokes)} strokes", "G21", "G90", p.pen_up, *dwell]
    for s in drawing.strokes:
        out.append(f"G0 {xy(s[0])}")
        out += [p.pen_down, *dwell]
        first = True
        for pt in s[1:] if len(s) > 1 else s:
            out.append(f"G1 {xy(pt)}" + (f" F{_num(p.draw_feed_mm_min)}" if first else ""))
            first = False
        out += [p.pen_up, *dwell]
    out += ["G0 X0 Y0", "M2"]
    return "\n".join(out) + "\n"


# --------------------------------------------------------------------------------------------- the bundle

#: The files of :func:`export_bundle`, in its order.
BUNDLE_FILES: tuple[str, ...] = (
    "preview.png", "drawing.svg", "trajectory.json", "trajectory.csv", "program.mod", "drawing.gcode",
)


def png_bytes(image: np.ndarray) -> bytes:
    """A uint8 image as PNG bytes: Pillow's encoder with ``optimize=False`` (the bytes every revision was
    stored with: other settings compress the same pixels to other bytes)."""
    buf = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(image)).save(buf, format="PNG", optimize=False)
    return buf.getvalue()


def export_bundle(trajectory: Trajectory, *, preview_px_per_mm: float = 4.0) -> dict[str, bytes]:
    """The files of a drawn trajectory, ``{name: bytes}`` in :data:`BUNDLE_FILES` order: the simulated drawing
    (``preview.png``, :func:`~app.motion.simulate.simulate_drawing`), the drawing it was planned from as SVG and
    G-code, and the trajectory as JSON, CSV and one RAPID module (``program.mod``)."""
    drawing = trajectory.drawing
    return {
        "preview.png": png_bytes(simulate_drawing(trajectory, px_per_mm=preview_px_per_mm)),
        "drawing.svg": drawing_to_svg(drawing).encode(),
        "trajectory.json": json.dumps(trajectory_to_json(trajectory)).encode(),
        "trajectory.csv": trajectory_to_csv(trajectory).encode(),
        "program.mod": trajectory_to_rapid(trajectory).encode(),
        "drawing.gcode": drawing_to_gcode(drawing).encode(),
    }
