"""``sketchbot paths`` and ``sketchbot robot``: thin wrappers over app.motion for any SVG line art."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from app.cli._app import cli, guarded
from app.errors import SketchbotInputError
from app.motion.export import MAX_SVG_BYTES, svg_too_large


def _read_svg(path: Path):  # type: ignore[no-untyped-def]
    from app.motion.export import svg_to_drawing

    if not path.is_file():
        raise SketchbotInputError(f"no such file: {path}")
    if path.stat().st_size > MAX_SVG_BYTES:
        raise svg_too_large(path.stat().st_size, str(path))
    return svg_to_drawing(path.read_bytes())


@cli.command("paths")
@guarded
def paths(
    svg_in: Path = typer.Argument(..., help="SVG line art to optimise."),
    out: Path = typer.Option(..., "-o", "--out", help="Optimised SVG (mm)."),
    report: Path | None = typer.Option(None, "--report", help="Write a JSON report (before/after) here."),
    budget: float | None = typer.Option(None, "--budget", help="Search time budget in s (default scales)."),
    tolerance: float = typer.Option(0.1, "--join-tolerance", help="Join stroke ends closer than this (mm)."),
) -> None:
    """Reorder, reverse, merge and re-seam the strokes of an SVG to cut pen-up travel and pen lifts."""
    from app.motion.export import drawing_to_svg
    from app.motion.paths import PathParams, drawing_stats, plan_paths

    drawing = _read_svg(svg_in)
    planned = plan_paths(drawing, PathParams(time_budget_s=budget, join_tolerance_mm=tolerance))
    out.write_text(drawing_to_svg(planned), encoding="utf-8")
    before, after = drawing_stats(drawing), drawing_stats(planned)
    typer.echo(f"strokes {before['strokes']} -> {after['strokes']}, pen-up {before['pen_up_mm']:.1f} -> "
               f"{after['pen_up_mm']:.1f} mm, pen-down {after['pen_down_mm']:.1f} mm, "
               f"time {before['time_s']:.1f} -> {after['time_s']:.1f} s")
    if report is not None:
        report.write_text(json.dumps({"input": before, "output": after}, indent=2), encoding="utf-8")


@cli.command("robot")
@guarded
def robot(
    svg_in: Path = typer.Argument(..., help="SVG line art to draw (mm, A4 landscape by default)."),
    out: Path = typer.Option(..., "--out", help="Output folder."),
    optimise: bool = typer.Option(True, "--optimise/--keep-order", help="Plan pen paths first."),
    tool_length: float = typer.Option(150.0, "--tool-length", help="Pen tip from the flange (mm)."),
    pen_up: float = typer.Option(10.0, "--pen-up", help="Pen-up height (mm)."),
    fit: bool = typer.Option(False, "--fit", help="Scale the SVG to fit the paper (else 1:1)."),
) -> None:
    """Write trajectory.json, trajectory.csv, program.mod (ABB RAPID), drawing.gcode, drawing.svg and preview.png
    (the drawing as the simulated arm draws it) for an SVG: the files the pipeline exports for a scene."""
    from app.motion.export import export_bundle
    from app.motion.paths import plan_paths
    from app.motion.robot import RobotConfig, fit_drawing, plan_trajectory

    drawing = _read_svg(svg_in)
    config = RobotConfig(tool_length_mm=tool_length, pen_up_mm=pen_up)
    if fit:
        drawing = fit_drawing(drawing, config.paper_size_mm)
    if optimise:
        drawing = plan_paths(drawing)
    traj = plan_trajectory(drawing, config)
    out.mkdir(parents=True, exist_ok=True)
    for name, data in export_bundle(traj).items():
        (out / name).write_bytes(data)
    s = traj.summary()
    typer.echo(f"{s['waypoints']} waypoints, {s['strokes']} strokes, {s['duration_s']:.1f} s "
               f"(pen down {s['pen_down_s']:.1f} s, lifts {s['lift_s']:.1f} s, travel {s['travel_s']:.1f} s) -> {out}")
