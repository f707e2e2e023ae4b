from __future__ import annotations

import json

import numpy as np
from typer.testing import CliRunner

import app.cli.motion  # noqa: F401  (registers the commands)
from app.cli._app import cli
from app.motion.export import BUNDLE_FILES, drawing_to_svg, export_bundle, svg_to_drawing
from app.motion.model import Drawing
from app.motion.robot import plan_trajectory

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
    assert sorted(p.name for p in out.iterdir()) == sorted(BUNDLE_FILES)
    doc = json.loads((out / "trajectory.json").read_text())
    assert doc["schema"] == "sketchbot.trajectory/1"


def test_robot_command_writes_the_pipelines_bundle(tmp_path):
    # --keep-order: no clock-bound planning, so the files can be compared byte for byte
    src, _ = _svg(tmp_path, n=10, seed=3)
    out = tmp_path / "robot"
    res = runner.invoke(cli, ["robot", str(src), "--out", str(out), "--keep-order"])
    assert res.exit_code == 0, res.output
    expected = export_bundle(plan_trajectory(svg_to_drawing(src.read_bytes())))
    assert {p.name: p.read_bytes() for p in out.iterdir()} == expected


def test_robot_help_names_the_files():
    res = runner.invoke(cli, ["robot", "--help"])
    assert res.exit_code == 0
    assert all(name in res.output for name in BUNDLE_FILES)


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
