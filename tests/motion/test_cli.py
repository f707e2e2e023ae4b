from __future__ import annotations

import json

import numpy as np
from typer.testing import CliRunner

import app.cli.motion  # noqa: F401  (registers the commands)
from app.cli._app import cli
from app.motion.export import drawing_to_svg, svg_to_drawing
from app.motion.model import Drawing

runner = CliRunner()


def _svg(tmp_path, n=60, seed=0):
    rng = np.random.default_rng(seed)
    a = rng.uniform([20, 20], [270, 190], size=(n, 2))
    strokes = [np.stack([p, p + rng.normal(size=2) * 5]) for p in a]
    path = tmp_path / "in.svg"
    path.write_text(drawing_to_svg(Drawing(297, 210, strokes)))
    return path, Drawing(297, 210, strokes)


def test_paths_command(tmp_path):
    src, drawing = _svg(tmp_path)
    out, report = tmp_path / "out.svg", tmp_path / "r.json"
    res = runner.invoke(cli, ["paths", str(src), "-o", str(out), "--report", str(report)])
    assert res.exit_code == 0, res.output
    rep = json.loads(report.read_text())
    assert set(rep["output"]) >= {"strokes", "pen_down_mm", "pen_up_mm", "pen_lifts", "time_s"}
    assert rep["output"]["pen_up_mm"] < rep["input"]["pen_up_mm"]
    back = svg_to_drawing(out.read_text())
    assert abs(back.pen_down_length() / drawing.pen_down_length() - 1) < 0.005


def test_robot_command(tmp_path):
    src, _ = _svg(tmp_path, n=10)
    out = tmp_path / "robot"
    res = runner.invoke(cli, ["robot", str(src), "--out", str(out)])
    assert res.exit_code == 0, res.output
    names = {p.name for p in out.iterdir()}
    assert {"trajectory.json", "trajectory.csv", "SketchbotDraw.mod", "drawing.gcode", "simulated.png"} <= names
    doc = json.loads((out / "trajectory.json").read_text())
    assert doc["schema"] == "sketchbot.trajectory/1"


def test_bad_input_exit_code_2(tmp_path):
    bad = tmp_path / "bad.svg"
    bad.write_text("<svg")
    res = runner.invoke(cli, ["paths", str(bad), "-o", str(tmp_path / "x.svg")])
    assert res.exit_code == 2
    assert "not well-formed XML" in res.output
    res = runner.invoke(cli, ["robot", str(tmp_path / "missing.svg"), "--out", str(tmp_path / "o")])
    assert res.exit_code == 2
    big = tmp_path / "big.svg"
    big.write_text('<svg xmlns="http://www.w3.org/2000/svg" width="900mm" height="900mm">'
                   '<path d="M10 10 L 3000 3000"/></svg>')
    res = runner.invoke(cli, ["robot", str(big), "--out", str(tmp_path / "o2")])
    assert res.exit_code == 2 and "outside" in res.output
    res = runner.invoke(cli, ["robot", str(big), "--out", str(tmp_path / "o3"), "--fit"])
    assert res.exit_code == 0, res.output
