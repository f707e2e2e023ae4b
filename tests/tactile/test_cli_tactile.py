"""`sketchbot tactile detect`: typer's CliRunner over files on disk."""

from __future__ import annotations

import json

import numpy as np
from typer.testing import CliRunner

from app.cli import cli
from app.tactile.recording import Recording, save_csv
from app.tactile.slip import SlipParams, detect
from app.tactile.synthetic import slide

runner = CliRunner()


def _frames(rate: float = 47.0, n: int = 150) -> np.ndarray:
    t = np.arange(n) / rate
    prog = np.clip((t - 1.0) / 1.5, 0, 1)
    return slide((14, 6), (3.0, 2.5), np.stack([prog * 5.0, prog * 0.3], 1), noise=0.005, seed=8)


def test_detect_writes_the_json_and_the_plot(tmp_path) -> None:
    frames = _frames()
    np.save(tmp_path / "f.npy", frames)
    out, png = tmp_path / "out.json", tmp_path / "out.png"
    res = runner.invoke(cli, ["tactile", "detect", str(tmp_path / "f.npy"), "--rate", "47", "--k", "5",
                              "--eps", "4e-3", "--taxel-mm", "3.0", "--json", str(out), "--plot", str(png)])
    assert res.exit_code == 0, res.output
    assert "slip onset at" in res.output
    doc = json.loads(out.read_text())
    want = detect(frames, 47.0, SlipParams(k=5, eps=4e-3, taxel_mm=3.0))
    assert doc["onset_s"] == want.onset_s and doc["frames"] == 150 and doc["rate_hz"] == 47.0
    np.testing.assert_allclose(doc["displacement_mm"], want.displacement_mm)
    assert len(doc["coefficient"]) == len(doc["f1"]) == len(doc["slip"]) == len(doc["velocity_mm_s"]) == 150
    assert png.read_bytes()[:4] == b"\x89PNG"


def test_detect_reads_a_csv_and_other_methods(tmp_path) -> None:
    frames = _frames(20.0, 60)
    save_csv(tmp_path / "f.csv", Recording(frames, 20.0, np.arange(60) / 20.0))
    for method in ("correlation", "integer", "force", "flow"):
        res = runner.invoke(cli, ["tactile", "detect", str(tmp_path / "f.csv"), "--method", method, "--json", "-"])
        assert res.exit_code == 0, res.output
        assert json.loads(res.output)["frames"] == 60


def test_bad_input_exits_2_with_a_message(tmp_path) -> None:
    np.save(tmp_path / "z.npy", np.zeros((5, 14, 6)))
    np.save(tmp_path / "g.npy", _frames(n=10))
    (tmp_path / "bad.csv").write_text("0,1,2\n")
    cases = [
        ([str(tmp_path / "z.npy"), "--rate", "20"], "zero"),
        ([str(tmp_path / "g.npy")], "rate"),
        ([str(tmp_path / "g.npy"), "--rate", "0"], "rate"),
        ([str(tmp_path / "g.npy"), "--rate", "20", "--k", "1"], "K"),
        ([str(tmp_path / "bad.csv")], "columns"),
        ([str(tmp_path / "missing.npy"), "--rate", "20"], "cannot read"),
        ([str(tmp_path / "g.npy"), "--rate", "20", "--max-mb", "0.0001"], "limit"),
    ]
    for args, word in cases:
        res = runner.invoke(cli, ["tactile", "detect", *args])
        assert res.exit_code == 2, (args, res.output)
        assert word in res.output, (args, res.output)
