"""``sketchbot frames``: JSON for one text, JSON Lines for a batch."""

from __future__ import annotations

import json

from typer.testing import CliRunner

from app.cli import cli

runner = CliRunner()


def test_frames_one_text():
    r = runner.invoke(cli, ["frames", "A chair is at the left side of a dog."])
    assert r.exit_code == 0, r.output
    data = json.loads(r.stdout)
    assert data["frames"][0]["relation"] == "left_of"
    assert [e["id"] for e in data["entities"]] == ["chair_1", "dog_1"]


def test_frames_bad_text_exit_2():
    r = runner.invoke(cli, ["frames", "the background"])
    assert r.exit_code == 2
    assert "no drawable object" in r.output


def test_frames_needs_one_input():
    assert runner.invoke(cli, ["frames"]).exit_code == 2


def test_frames_batch(tmp_path):
    f = tmp_path / "in.txt"
    f.write_text("a dog next to a cat\n\nthe background\na cup on a table\n", encoding="utf-8")
    r = runner.invoke(cli, ["frames", "--batch", str(f)])
    assert r.exit_code == 0, r.output
    lines = [json.loads(x) for x in r.stdout.splitlines()]
    assert len(lines) == 4
    assert lines[0]["entities"][0]["label"] == "dog"
    assert set(lines[1]) == {"text", "error"} and lines[1]["text"] == "" and "empty" in lines[1]["error"]
    assert "error" in lines[2] and lines[2]["text"] == "the background"
    assert lines[3]["frames"][0]["relation"] == "on"


def test_frames_batch_missing_file(tmp_path):
    r = runner.invoke(cli, ["frames", "--batch", str(tmp_path / "nope.txt")])
    assert r.exit_code == 2
