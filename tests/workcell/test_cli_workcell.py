"""``sketchbot workcell run | list``: the trace printed, snapshots written, bad input exit 2, a failed run exit 1."""

from __future__ import annotations

from pathlib import Path

from typer.testing import CliRunner

from app.cli import cli
from app.workcell.record import RunRecord

runner = CliRunner()


def test_run_prints_the_supervised_trace_and_writes_snapshots(tmp_path: Path) -> None:
    res = runner.invoke(cli, ["workcell", "run", "pick_big_brown", "--snapshots", str(tmp_path)])
    assert res.exit_code == 0, res.output
    out = res.output
    assert "PLAN 0 (initial): brown_big -> pick(brown_big, In(brown_big,gripper) ∧ At(brown_big,gripper))" in out
    assert "DISTURBANCE (time +0.3) swap: swapped brown_big" in out
    assert "moving|open --exception:stationary/open [moved] brown_big moved" in out
    assert "reached|touched --object_in--> reached|grasped" in out
    assert "NOT ENABLED" not in out
    assert out.strip().splitlines()[-1].startswith("succeeded: done: In(brown_big,gripper) ∧ At(brown_big,gripper)")
    lines = out.splitlines()
    assert lines.index(next(ln for ln in lines if "DISTURBANCE" in ln)) < lines.index(
        next(ln for ln in lines if "exception:" in ln)
    )  # printed in the order it happened
    pngs = sorted(p.name for p in tmp_path.glob("*.png"))
    assert pngs[0] == "00_start.png" and any("exception" in p for p in pngs) and pngs[-1].endswith("_end.png")


def test_json_is_the_run_record_and_disturb_replaces_the_scenarios_own() -> None:
    res = runner.invoke(cli, ["workcell", "run", "pick_big_brown", "--json", "-d", "move(blue)@0.2"])
    assert res.exit_code == 0, res.output
    rec = RunRecord.model_validate_json(res.stdout)
    assert rec.status == "succeeded" and [d.kind for d in rec.disturbances] == ["move"]
    assert rec.exceptions == 0 and rec.supervised_ok  # the blue block is no target: nothing to replan


def test_calm_runs_without_disturbances_and_command_overrides() -> None:
    res = runner.invoke(cli, ["workcell", "run", "grasp_orange", "--calm", "-c", "grasp the small blue block"])
    assert res.exit_code == 0, res.output
    assert "DISTURBANCE" not in res.output and "In(blue,gripper)" in res.output


def test_bad_input_exits_2_with_a_clear_message() -> None:
    res = runner.invoke(cli, ["workcell", "run", "nowhere"])
    assert res.exit_code == 2 and "unknown workcell scenario 'nowhere'; known: pick_big_brown" in res.output
    res = runner.invoke(cli, ["workcell", "run", "castle", "-d", "explode(W1)@1"])
    assert res.exit_code == 2 and "bad disturbance 'explode(W1)@1'" in res.output
    res = runner.invoke(cli, ["workcell", "run", "castle", "-d", "swap(W1,W9)@0.5"])  # before anything moves
    assert res.exit_code == 2 and "swap: no object 'W9' on the castle tabletop (objects: W1, W2" in res.output
    assert "PLAN" not in res.output
    res = runner.invoke(cli, ["workcell", "run", "pick_big_brown", "-c", "pick up the brown block"])
    assert res.exit_code == 2 and "which block: the big brown block or the small brown block?" in res.output
    res = runner.invoke(cli, ["workcell", "run", "pick_big_brown", "-c", "put the table on the block"])
    assert res.exit_code == 2 and "the table is fixed" in res.output
    assert "Traceback" not in res.output


def test_a_failed_run_exits_1_with_the_reason() -> None:
    res = runner.invoke(cli, ["workcell", "run", "pick_big_brown", "--open-loop"])  # the baseline misses the swap
    assert res.exit_code == 1 and "goal not perceived: In(brown_big,gripper)" in res.output


def test_list_names_every_scenario() -> None:
    res = runner.invoke(cli, ["workcell", "list"])
    assert res.exit_code == 0
    for name in ("pick_big_brown", "grasp_orange", "castle", "castle_stacked", "random_pick", "random_stack"):
        assert name in res.output


def test_teach_a_scripted_lesson_then_list_export_import_and_delete_skills(tmp_path: Path) -> None:
    import json

    from app.workcell.scenarios import SORT_COMMAND, SORT_LESSON

    env = {"SKETCHBOT_DATA_DIR": str(tmp_path / "data")}
    lesson = tmp_path / "lesson.txt"
    lesson.write_text("\n".join(["# sort by colour, as in Fig. 3.5", SORT_COMMAND, "yes", *SORT_LESSON, "done"]))
    res = runner.invoke(cli, ["workcell", "teach", str(lesson)], env=env)
    assert res.exit_code == 0, res.output
    assert "< [query] I don't know how to sort the beer bottles by colour" in res.output
    assert "< [action execution] I learned to sort the beer bottles by colour:" in res.output

    listed = runner.invoke(cli, ["workcell", "skills", "--export", str(tmp_path / "kb.json")], env=env)
    assert listed.exit_code == 0, listed.output
    assert (
        "sort the beer bottles by colour (asked for as 'sort by color'): "
        "∧ᵢ (Adjacent(a,b) ∧ On(a,table)) ∧ Idle → ∧ᵢ (In(a,b)) ∧ Idle  [taught, 2 step(s)]"
    ) in listed.output
    assert "close the gripper: At(a,gripper) → In(a,gripper)  [primitive]" in listed.output
    exported = json.loads((tmp_path / "kb.json").read_text())
    assert [r["steps"] for r in exported] == [list(SORT_LESSON)]

    other = {"SKETCHBOT_DATA_DIR": str(tmp_path / "other")}
    imported = runner.invoke(cli, ["workcell", "skills", "--import", str(tmp_path / "kb.json")], env=other)
    assert imported.exit_code == 0 and "imported 1 skill(s)" in imported.output and "[imported," in imported.output
    again = runner.invoke(cli, ["workcell", "skills", "--import", str(tmp_path / "kb.json")], env=other)
    assert again.exit_code != 0 and "exists already" in again.output  # replace only with --replace
    gone = runner.invoke(cli, ["workcell", "skills", "--delete", SORT_COMMAND], env=other)
    assert gone.exit_code == 0 and "sort the beer bottles" not in gone.output.split("\n", 1)[1]


def test_teach_and_skills_refuse_bad_files(tmp_path: Path) -> None:
    env = {"SKETCHBOT_DATA_DIR": str(tmp_path / "data")}
    empty = tmp_path / "empty.txt"
    empty.write_text("# nothing\n\n")
    res = runner.invoke(cli, ["workcell", "teach", str(empty)], env=env)
    assert res.exit_code == 2 and "no utterance" in res.output
    bad = tmp_path / "bad.json"
    bad.write_text('[{"name": "x", "precondition": ["Near(a,b)"], "postcondition": ["In(a,b)"], '
                   '"pairing": {"variables": {"a": null, "b": null}}}]')
    res = runner.invoke(cli, ["workcell", "skills", "--import", str(bad)], env=env)
    assert res.exit_code == 2 and "unknown state 'Near'" in res.output
    bad.write_text("{not json")
    res = runner.invoke(cli, ["workcell", "skills", "--import", str(bad)], env=env)
    assert res.exit_code == 2 and "not a list of skill records" in res.output
    res = runner.invoke(cli, ["workcell", "skills", "--delete", "juggle"], env=env)
    assert res.exit_code == 2 and "no skill named" in res.output


def test_a_bad_setting_is_bad_input_for_every_command(tmp_path: Path) -> None:
    env = {"SKETCHBOT_DATA_DIR": str(tmp_path), "SKETCHBOT_WORKERS": "0"}
    res = runner.invoke(cli, ["workcell", "skills"], env=env)
    assert res.exit_code == 2 and "SKETCHBOT_WORKERS" in res.output
