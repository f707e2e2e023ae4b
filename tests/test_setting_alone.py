"""A description that names a setting and nothing the library can draw is drawn as that setting: a scene with no
object on the setting's backdrop, through every stage (layout, scene, line art, paths, robot, exports, the CLI),
and it takes edits; removing a scene's last object leaves its setting the same way. One that names not even a
setting is refused. Sentences of our own."""

from __future__ import annotations

import csv
import io
import json

import numpy as np
import pytest
from typer.testing import CliRunner

from app.cli import cli
from app.errors import SketchbotInputError
from app.pipeline import Pipeline


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


def _backdrop_alone(pipeline: Pipeline, state, context: str) -> dict:
    """The checks every scene of a setting alone passes: its record, its picture and every exported file."""
    record, files = pipeline.export(state)
    assert record["context"] == context and record["objects"] == [] and state.scene.instances == []
    assert record["fidelity"]["setting_alone"] is True
    assert any("backdrop alone" in w for w in record["warnings"])
    assert state.scene.background is not None and state.scene.background.asset_id.endswith(context.replace(" ", "_"))
    # the picture and the line art are the backdrop's: its lines, drawn by the pen
    assert (np.asarray(state.scene.raster) < 128).mean() > 0.001
    assert record["drawing"]["strokes"] > 0 and record["drawing"]["pen_down_mm"] > 100
    assert files["scene.png"].startswith(b"\x89PNG") and b"<path" in files["drawing.svg"]
    trajectory = json.loads(files["trajectory.json"])
    assert trajectory["schema"] == "sketchbot.trajectory/1" and any(w["pen"] for w in trajectory["waypoints"])
    assert len(list(csv.reader(io.StringIO(files["trajectory.csv"].decode())))) > 10
    assert b"MoveL" in files["program.mod"] and b"G1" in files["drawing.gcode"]
    assert json.loads(files["scene.json"]) == record
    return record


@pytest.mark.parametrize(("text", "context"), [
    ("An empty road late at night.", "road"),
    ("Nothing but wet sand and small waves.", "sea shore"),
    ("A bare white wall.", "indoor"),
    ("A wide green meadow in spring.", "rural field"),
    ("A view of a quiet town square.", "city plaza"),
])
def test_a_setting_alone_is_drawn_as_its_backdrop_through_every_stage(pipeline, text, context):
    _backdrop_alone(pipeline, pipeline.create(text, 2), context)


def test_a_setting_with_only_undrawable_things_draws_the_setting_and_says_what_is_left_out(pipeline):
    # the library has no unicorn: the field is drawn, the unicorn reported, not the whole description refused
    assert not pipeline.library.has_label("unicorn")
    record = _backdrop_alone(pipeline, pipeline.create("A unicorn grazing in a meadow.", 2), "rural field")
    assert record["missing"] == ["unicorn"]
    assert {"word": "unicorn", "why": "the library has no picture of it"} in record["fidelity"]["not_drawn"]


def test_out_of_doors_alone_is_drawn_on_an_outdoor_backdrop(pipeline):
    state = pipeline.create("A misty morning outdoors.", 2)
    assert state.layout.context != "indoor"
    _backdrop_alone(pipeline, state, state.layout.context)


def test_a_setting_alone_takes_edits_and_they_replay(pipeline):
    state = pipeline.create("Nothing but wet sand and small waves.", 5)
    state = pipeline.edit(state, "add a sailboat on the water")
    state = pipeline.edit(state, "add a crab on the sand")
    assert [o.label for o in state.scene.instances] == ["boat", "crab"]
    record = pipeline.record(state)
    assert record["fidelity"]["setting_alone"] is False and record["context"] == "sea shore"
    assert not any("backdrop alone" in w for w in record["warnings"])
    replayed = pipeline.replay(state.text, state.seed, state.edits)
    for name in ("scene.png", "drawing.svg", "program.mod"):  # (scene.json holds the stages' times)
        assert pipeline.artefacts(replayed)[name] == pipeline.artefacts(state)[name]


def test_removing_the_last_object_leaves_the_setting_alone(pipeline):
    state = pipeline.edit(pipeline.create("A cat on a bare wooden floor.", 3), "remove the cat")
    _backdrop_alone(pipeline, state, "indoor")
    again = pipeline.edit(state, "add a dog")  # and the empty room takes an object again
    assert [o.label for o in again.scene.instances] == ["dog"]


@pytest.mark.parametrize("text", ["A feeling of deep calm.", "qwerty zxcv", "Pure darkness."])
def test_nothing_to_draw_and_no_setting_is_still_refused(pipeline, text):
    with pytest.raises(SketchbotInputError, match="no drawable object"):
        pipeline.create(text, 0)


runner = CliRunner()


def test_the_cli_draws_a_setting_alone(tmp_path):
    r = runner.invoke(cli, ["draw", "An empty road late at night.", "--out", str(tmp_path / "out")])
    assert r.exit_code == 0, r.output
    assert "(0 objects," in r.stdout and "backdrop alone" in r.stderr
    assert json.loads((tmp_path / "out" / "scene.json").read_text())["fidelity"]["setting_alone"] is True


@pytest.mark.parametrize("text", ["A feeling of deep calm.", "", "Pure darkness."])
def test_the_cli_refuses_nothing_to_draw_with_exit_2(tmp_path, text):
    r = runner.invoke(cli, ["draw", text, "--out", str(tmp_path / "out")])
    assert r.exit_code == 2, r.output
    assert "Traceback" not in r.output and ("no drawable object" in r.output or "empty" in r.output)
