"""Tactile pads in the workcell and the slip scenarios: the images follow the simulated cylinder, the truth is the
simulator's, the sampling is exact, and an arm in motion does not move the image by itself."""

from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from app.cli import cli
from app.errors import SketchbotInputError
from app.tactile.pad import PadGeometry, centroid_mm
from app.workcell.slip_scenarios import SCENARIOS, SLIDE_MM, simulate
from app.workcell.tactile import TactileSensor, physics_step_for
from app.workcell.world import Scenario, World


def _row_centroid(frames: np.ndarray) -> np.ndarray:
    g = PadGeometry()
    return np.array([centroid_mm(f, g)[0] for f in frames])


def test_physics_step_divides_the_sample_period() -> None:
    assert physics_step_for(20.0) == pytest.approx(1 / 120)
    assert physics_step_for(47.0) == pytest.approx(1 / 141)
    assert physics_step_for(1000.0) == pytest.approx(1 / 1000)
    with pytest.raises(SketchbotInputError):
        physics_step_for(0.0)


def test_the_plain_panda_has_no_pads() -> None:
    w = World(Scenario("plain", ()))
    try:
        with pytest.raises(SketchbotInputError, match="no tactile pads"):
            TactileSensor(w)
    finally:
        w.close()


def test_static_grasp_is_a_line_across_the_pad_on_both_pads_and_does_not_slip() -> None:
    run = simulate("static", seed=1, rate_hz=20.0)
    sc = SCENARIOS["static"]
    assert len(run.time_s) == round(sc.duration_s * 20) + 1
    assert np.allclose(np.diff(run.time_s), 0.05)  # every sample at its exact instant
    left, right = run.frames["left"], run.frames["right"]
    assert left.shape[1:] == (14, 6)
    # the cylinder lies across the pad: the load is on two or three rows near the start row and spans all columns
    rows = left[-1].sum(axis=1)
    assert rows.argmax() in (0, 1, 2) and rows[rows.argmax() + 3 :].sum() < 0.05 * rows.sum()
    assert (left[-1].sum(axis=0) > 0).all()
    # both pads see the same line (the fingers face each other, squeezing the same cylinder)
    assert abs(_row_centroid(left[-1:])[0] - _row_centroid(right[-1:])[0]) < 1.0
    assert run.pad_force_n.min() == pytest.approx(40.0, abs=3.0)  # the grip force, on the pad
    assert run.truth.onset_s is None and not run.truth.slipping.any()
    assert float(np.abs(run.truth.displacement_mm).max()) < 0.2


def test_translational_slip_truth_is_what_the_pad_sees() -> None:
    run = simulate("translational", seed=2, rate_hz=47.0)
    tr = run.truth
    assert tr.onset_s is not None and tr.onset_s > run.parameters["release_at_s"]
    assert not tr.dropped
    assert SLIDE_MM <= tr.displacement_mm[-1, 0] <= SLIDE_MM + 4.0  # caught once it slid 36.9 mm
    assert abs(tr.displacement_mm[-1, 1]) < 1.5  # straight down the pad's long side
    # the image's centre moves with the simulated cylinder: truth and sensor agree within a third of a taxel
    seen = _row_centroid(run.frames["left"])
    assert np.abs((seen - seen[0]) - tr.displacement_mm[:, 0]).max() < 1.2
    # velocity is the derivative of the displacement; the slide is fast only while slipping
    assert tr.velocity_mm_s[tr.slipping, 0].max() > 20.0
    assert np.abs(tr.velocity_mm_s[~tr.slipping, 0]).max() < 5.0


def test_a_moving_arm_does_not_move_the_image_when_the_cylinder_holds() -> None:
    # regression: the contacts of a step are found in the pads' poses before it; read in the poses after it the
    # image shifted by the arm's own motion (5 mm a step turning about the base) and even lost the pad
    run = simulate("rotation_II_static", seed=0, rate_hz=20.0)
    assert run.truth.onset_s is None
    assert run.pad_force_n.min() > 30.0
    seen = _row_centroid(run.frames["left"])
    assert np.abs(seen - seen[0]).max() < 0.5


def test_unknown_scenarios_and_rates_are_refused() -> None:
    with pytest.raises(SketchbotInputError, match="unknown slip scenario"):
        simulate("wobble")
    with pytest.raises(SketchbotInputError, match="rate"):
        simulate("static", rate_hz=0.0)


def test_cli_simulate_writes_frames_csv_and_truth(tmp_path) -> None:  # noqa: ANN001 - pytest fixture
    res = CliRunner().invoke(cli, ["tactile", "simulate", "rotational", "--out", str(tmp_path), "--seed", "3"])
    assert res.exit_code == 0, res.output
    frames = np.load(tmp_path / "frames.npy")
    truth = json.loads((tmp_path / "truth.json").read_text())
    rows = np.loadtxt(tmp_path / "frames.csv", delimiter=",", skiprows=1)
    assert frames.shape == (len(truth["time_s"]), 14, 6)
    assert rows.shape == (frames.shape[0], 1 + 84)
    assert np.allclose(rows[:, 0], truth["time_s"], atol=1e-6)
    assert np.allclose(rows[:, 1:].reshape(frames.shape), frames, rtol=1e-5, atol=1e-3)
    assert truth["scenario"] == "rotational" and truth["onset_s"] is not None
    assert abs(truth["rotation_deg"][-1]) > 10.0  # turned by the hand
    # the simulated recording is what `tactile detect` reads: it finds the hand's twist
    args = ["tactile", "detect", str(tmp_path / "frames.csv"), "--json", str(tmp_path / "d.json")]
    det = CliRunner().invoke(cli, args)
    assert det.exit_code == 0, det.output
    assert json.loads((tmp_path / "d.json").read_text())["onset_s"] is not None
    bad = CliRunner().invoke(cli, ["tactile", "simulate", "wobble", "--out", str(tmp_path)])
    assert bad.exit_code == 2 and "unknown slip scenario" in bad.output


def test_closed_loop_a_slip_is_answered_with_a_regrasp_and_the_carry_goes_on() -> None:
    from app.workcell.controller import robot_supervisor
    from app.workcell.tactile_loop import _supervisor, carry

    with_feedback = carry(1, feedback=True)
    assert not with_feedback.dropped, with_feedback.reason
    ev = with_feedback.events
    assert ev.count("move") == 5 and ev.count("reach") == 5  # the four motions (type III after turning horizontal)
    assert "slip" in ev and ev.count("regrasp") == ev.count("slip") == with_feedback.regrasps
    for i, name in enumerate(ev):
        if name == "slip":
            assert ev[i + 1] == "regrasp"  # answered at once: the supervisor enables nothing else in slipping
    assert with_feedback.final_grip_n > 20.0  # the grasp-force loop squeezed harder than the relaxed grip
    # every event of the trace was enabled by the slip supervisor, replayed from its initial state
    g = _supervisor()
    q = g.initial
    for name in ev:
        q = g.delta(q, name)
        assert q is not None, name
    assert "slip" not in robot_supervisor().events  # the pick/place supervisor is the original one

    without = carry(1, feedback=False)
    assert without.dropped and "left the fingers" in without.reason
    assert without.detections >= 1 and without.regrasps == 0 and "slip" not in without.events


def test_the_arms_rocking_is_no_slip_and_a_bounce_off_the_pad_does_not_break_the_track() -> None:
    # Issue 15's unmet targets, on the runs that showed them. Rotation type I, seed 0: the cylinder rocks by
    # ~0.1 mm as the wrist turns and eq. 5.2 alone crosses eps (the seed's method flags it); ours needs motion.
    from app.tactile.slip import SlipParams, StreamingDetector, detect

    run = simulate("rotation_I_static", seed=0, rate_hz=20.0)
    assert run.truth.onset_s is None and run.truth.slip_mm.max() < 0.3
    frames = run.frames["left"]
    assert detect(frames, 20.0, SlipParams(subtaxel=False)).slip.any()
    ours = detect(frames, 20.0)
    assert np.asarray(ours.extra["decorrelated"]).any() and not ours.slip.any()
    # Translational at 47 Hz, seed 43: the cylinder leaves the pad for one frame mid-slide (a frame of noise
    # alone); the track once followed that noise and ended 6.5 mm off.
    run = simulate("translational", seed=43, rate_hz=47.0)
    track = detect(run.frames["left"], 47.0)
    end = track.displacement_mm[-1] - run.truth.displacement_mm[-1]
    assert abs(end[0]) < 0.3 and abs(end[1]) < 1.5
    assert track.onset_s is not None and not track.slip[run.time_s > run.truth.end_s + 0.2].any()
    # The controller's streaming detector gives the batch's numbers through the gap, the re-references and the
    # confirmation (given the sensor's noise: the batch would estimate it over the whole recording).
    p = SlipParams(noise=0.5)
    batch = detect(run.frames["left"], 47.0, p)
    assert len(batch.extra["reference_frames"]) >= 2
    sd = StreamingDetector((14, 6), 47.0, p)
    for i, f in enumerate(run.frames["left"]):
        slip, d, _ = sd.push(f)
        assert slip == batch.slip[i]
        np.testing.assert_allclose(d, batch.displacement_mm[i], atol=1e-3)
