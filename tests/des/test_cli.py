from __future__ import annotations

import json
from pathlib import Path

from typer.testing import CliRunner

from app.cli import cli
from app.des.models import scene

runner = CliRunner()


def test_synth_from_supremica(des_data: Path, tmp_path: Path) -> None:
    out = tmp_path / "sup.json"
    r = runner.invoke(cli, ["des", "synth", str(des_data / "supremica" / "TL-2-2.xml"), "--out", str(out)])
    assert r.exit_code == 0, r.output
    assert "plant: 429 states, 1430 transitions" in r.output
    assert "supervisor: 89 states, 210 transitions" in r.output
    data = json.loads(out.read_text())
    assert len(data["states"]) == 89 and len(data["transitions"]) == 210


def test_synth_gen_and_check(des_data: Path, tmp_path: Path) -> None:
    lf = des_data / "libfaudes"
    out = tmp_path / "sup.gen"
    r = runner.invoke(
        cli, ["des", "synth", "--plant", str(lf / "wplant1.gen"), "--spec", str(lf / "wspec1.gen"), "--out", str(out)]
    )
    assert r.exit_code == 0, r.output
    assert "supervisor: 7 states, 10 transitions" in r.output
    r = runner.invoke(cli, ["des", "check", "--plant", str(lf / "wplant1.gen"), "--sup", str(out)])
    assert r.exit_code == 0, r.output
    assert "controllable: yes" in r.output and "nonblocking: yes" in r.output


def test_check_reports_failures(tmp_path: Path) -> None:
    plant = tmp_path / "p.json"
    plant.write_text(json.dumps(scene.partial_plant().to_json()))
    sup = tmp_path / "s.json"
    sup.write_text(json.dumps(scene.partial_plant().to_json()))
    r = runner.invoke(cli, ["des", "check", "--plant", str(plant), "--sup", str(sup)])
    assert r.exit_code == 0, r.output
    assert "controllable: yes" in r.output and "stable: no" in r.output and "cycle outside Qm" in r.output


def test_dot(tmp_path: Path) -> None:
    f = tmp_path / "s.json"
    f.write_text(json.dumps(scene.synthesis_supervisor().to_json()))
    r = runner.invoke(cli, ["des", "dot", str(f)])
    assert r.exit_code == 0 and r.output.startswith('digraph "S2_synthesis"')


def test_errors_exit_2_with_one_line(tmp_path: Path) -> None:
    bad = tmp_path / "bad.json"
    bad.write_text('{"name": "x", "events": [], "states": ["a"], "initial": "b", "marked": [], "transitions": []}')
    nondet = tmp_path / "nd.gen"
    nondet.write_text(
        '<Generator> "N" <Alphabet> "e" +C+ </Alphabet> <States> "a" "b" </States>'
        '<TransRel> "a" "e" "a" "a" "e" "b" </TransRel> <InitStates> "a" </InitStates> </Generator>'
    )
    mismatch = tmp_path / "k.json"
    mismatch.write_text(
        json.dumps(
            {
                "name": "K",
                "events": [{"name": "zz", "controllable": True}],
                "states": ["s"],
                "initial": "s",
                "marked": ["s"],
                "transitions": [],
            }
        )
    )
    plant = tmp_path / "p.json"
    plant.write_text(json.dumps(scene.synthesis_supervisor().to_json()))
    cases = [
        (["des", "dot", str(bad)], "unknown state 'b'"),
        (["des", "dot", str(tmp_path / "missing.json")], "no such file"),
        (["des", "dot", str(nondet)], "nondeterministic"),
        (
            ["des", "synth", "--plant", str(plant), "--spec", str(mismatch), "--out", str(tmp_path / "o.json")],
            "event 'zz' of specification 'K' is not in the alphabet",
        ),
        (["des", "synth", "--plant", str(plant), "--out", str(tmp_path / "o.json")], "no specification given"),
        (
            ["des", "synth", "--plant", str(plant), "--spec", str(plant), "--out", str(tmp_path / "o.txt")],
            "--out must end",
        ),
    ]
    for args, msg in cases:
        r = runner.invoke(cli, args)
        assert r.exit_code == 2, (args, r.output)
        err = r.stderr if hasattr(r, "stderr") else r.output
        assert msg in err, (args, err)
        assert len(err.strip().splitlines()) == 1
