"""The physical tabletop: scenarios build as declared, disturbances do what they say, replays are exact."""

from __future__ import annotations

import numpy as np
import pytest

from app.errors import SketchbotInputError
from app.workcell.engine import BulletEngine
from app.workcell.model import Attributes
from app.workcell.world import (
    Disturbance,
    ObjectSpec,
    PandaArm,
    Scenario,
    ScenarioBuilder,
    World,
    geometry,
    random_disturbances,
)


def tabletop() -> Scenario:
    return (
        ScenarioBuilder("tabletop")
        .block("brown_big", "brown", "big", at=(0.50, 0.15))
        .block("orange", "orange", "big", at=(0.55, -0.15))
        .block("brown_small", "brown", "small", at=(0.62, 0.0))
        .block("blue", "blue", "small", on="brown_big")
        .add("bottle", "bottle", "green", "big", at=(0.40, -0.05))
        .add("can", "cylinder_box", "red", "small", at=(0.65, 0.22))
        .build()
    )


def test_scenario_builds_every_object_at_its_start_and_stacked_starts_rest_on_their_support() -> None:
    w = World(tabletop())
    assert list(w.objects) == ["brown_big", "orange", "brown_small", "blue", "bottle", "can"]
    for oid, spec in zip(w.objects, tabletop().objects, strict=True):
        p = w.position(oid)
        half = geometry(spec.attributes).half_extents
        if spec.at is not None:
            assert np.allclose(p[:2], spec.at, atol=0.003), oid
            assert abs(w.bottom_z(oid)) < 0.003, oid  # standing on the table top (z = 0)
        assert w.top_z(oid) - w.bottom_z(oid) == pytest.approx(2 * half[2], abs=0.001)
    # the small blue block stands on the big brown one: its bottom at the other's top, centred on it
    assert w.bottom_z("blue") == pytest.approx(w.top_z("brown_big"), abs=0.003)
    assert np.allclose(w.position("blue")[:2], w.position("brown_big")[:2], atol=0.003)
    # big and small differ as a person would say: the big block is 40 % wider
    assert (
        geometry(Attributes("block", size="big")).half_extents[0]
        > 1.4 * geometry(Attributes("block", size="small")).half_extents[0] - 1e-9
    )


@pytest.mark.parametrize(
    ("objects", "fragment"),
    [
        ((ObjectSpec("a", Attributes("block", "red")),), "exactly one of"),
        ((ObjectSpec("a", Attributes("block", "red"), at=(0.5, 0.0), on="b"),), "exactly one of"),
        ((ObjectSpec("a", Attributes("block", "red"), on="b"),), "not listed before"),
        ((ObjectSpec("a", Attributes("block", "red"), at=(0.95, 0.0)),), "outside the workspace"),
        ((ObjectSpec("table", Attributes("block", "red"), at=(0.5, 0.0)),), "reserved"),
        (
            (
                ObjectSpec("a", Attributes("block", "red"), at=(0.5, 0.0)),
                ObjectSpec("a", Attributes("block", "blue"), at=(0.6, 0.0)),
            ),
            "repeated",
        ),
    ],
)
def test_bad_scenarios_are_refused_with_a_reason(objects: tuple[ObjectSpec, ...], fragment: str) -> None:
    with pytest.raises(SketchbotInputError, match=fragment):
        Scenario("bad", objects)


def test_overlapping_starts_and_unbuildable_objects_are_refused() -> None:
    overlapping = ScenarioBuilder("o").block("a", "red", at=(0.5, 0.0)).block("b", "blue", at=(0.52, 0.01)).build()
    with pytest.raises(SketchbotInputError, match="overlaps a"):
        World(overlapping)
    with pytest.raises(ValueError, match="unknown colour"):
        Attributes("block", "purple")


def test_swap_exchanges_positions_and_heights() -> None:
    w = World(tabletop())
    a0, b0 = w.position("brown_big"), w.position("orange")
    note = w.swap("brown_big", "orange")
    w.settle()
    assert "swapped brown_big" in note
    # the blue block was on brown_big: it stays where it was, now resting on the orange block that came there
    assert np.allclose(w.position("brown_big")[:2], b0[:2], atol=0.003)
    assert np.allclose(w.position("orange")[:2], a0[:2], atol=0.003)
    assert w.bottom_z("blue") == pytest.approx(w.top_z("orange"), abs=0.004)
    assert [r.disturbance.kind for r in w.disturbances] == ["swap"]


def test_move_knock_off_and_scheduled_disturbances() -> None:
    w = World(tabletop(), seed=3)
    w.move("orange", 0.35, 0.25)
    w.settle()
    assert np.allclose(w.position("orange")[:2], (0.35, 0.25), atol=0.003)
    with pytest.raises(SketchbotInputError, match="outside the workspace"):
        w.move("orange", 2.0, 0.0)
    with pytest.raises(SketchbotInputError, match="no object 'purple'"):
        w.move("purple", 0.5, 0.0)
    # knocking the blue block off the stack puts it on the table, clear of every other object
    w.knock_off("blue")
    w.settle()
    assert abs(w.bottom_z("blue")) < 0.004
    others = [w.position(o)[:2] for o in w.objects if o != "blue"]
    assert min(np.linalg.norm(w.position("blue")[:2] - o) for o in others) >= 0.08
    # a scheduled disturbance applies when the clock reaches its time, not before
    t = w.time
    w.schedule(t + 0.1, Disturbance("move", ("can", 0.60, -0.25)))
    w.step(10)
    assert np.allclose(w.position("can")[:2], (0.65, 0.22), atol=0.003)
    w.step(20)
    assert np.allclose(w.position("can")[:2], (0.60, -0.25), atol=0.003)
    assert w.disturbances[-1].time == pytest.approx(t + 0.1, abs=w.engine.time_step)
    with pytest.raises(SketchbotInputError, match="unknown disturbance"):
        w.schedule(0.0, Disturbance("earthquake"))


def test_obstacles_come_and_go_and_are_refused_inside_the_arm() -> None:
    w = World(tabletop())
    note = w.push_obstacle(0.55, 0.0, 0.25)
    assert note.startswith("obstacle_1 pushed in") and list(w.obstacles) == ["obstacle_1"]
    body = w.obstacles["obstacle_1"]
    assert w.id_of(body) == "obstacle_1"
    w.remove_obstacle()
    assert not w.obstacles and not w.engine.exists(body)
    tcp = w.arm.tcp()[0]
    with pytest.raises(SketchbotInputError, match="inside the arm"):
        w.push_obstacle(tcp[0], tcp[1], tcp[2])
    assert not w.obstacles
    # scheduled at a moment it is impossible, it is recorded as refused rather than raised into the step
    w.schedule(w.time, Disturbance("push_obstacle", (tcp[0], tcp[1], tcp[2])))
    w.step()
    assert w.disturbances[-1].note.startswith("refused")


def test_open_gripper_disturbance_opens_the_fingers() -> None:
    w = World(tabletop())
    w.arm.command_fingers(0.0)
    w.settle(0.5)
    assert float(np.max(w.arm.fingers())) < 0.002
    w.open_gripper()
    w.settle(0.5)
    assert float(np.min(w.arm.fingers())) > PandaArm.FINGER_OPEN - 0.002


def test_same_seed_same_poses_bit_for_bit() -> None:
    def run(seed: int) -> np.ndarray:
        w = World(tabletop(), seed=seed)
        w.knock_off("blue")
        w.swap("orange", "brown_small")
        w.arm.command_tcp((0.5, 0.0, 0.2), 0.3)
        w.settle(1.0)
        poses = [np.concatenate(w.pose(o)) for o in w.objects] + [w.arm.joints()]
        w.close()
        return np.concatenate(poses)

    a, b = run(7), run(7)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, run(8))  # the seed drives where the knocked block lands


def test_engine_is_headless_and_independent_per_world() -> None:
    e1, e2 = BulletEngine(0), BulletEngine(0)
    b1 = e1.add_box((0.02, 0.02, 0.02), (0.0, 0.0, 1.0), mass=0.1, rgba=(1, 0, 0, 1), friction=1.0, yaw=0.0)
    e2.add_box((0.02, 0.02, 0.02), (0.0, 0.0, 2.0), mass=0.1, rgba=(1, 0, 0, 1), friction=1.0, yaw=0.0)
    e1.step(24)
    # free fall for 0.1 s in world 1 only; world 2 did not step
    assert e1.pose(b1)[0][2] == pytest.approx(1.0 - 0.5 * 9.81 * 0.1**2, abs=0.01)
    assert e2.pose(b1)[0][2] == pytest.approx(2.0)
    assert e1.time == pytest.approx(0.1) and e2.time == 0.0
    e1.close()
    e2.close()


def test_objects_in_the_robots_hand_are_not_swapped_moved_or_knocked_off() -> None:
    w = World(tabletop())
    p = w.position("orange")
    for _ in range(360):
        w.arm.command_tcp(tuple(p), 0.0)
        w.step()
    w.arm.command_fingers(0.0)
    w.settle(0.5)
    assert w.held_by_robot("orange") and not w.held_by_robot("brown_small")
    for d in (Disturbance("swap", ("orange", "brown_small")), Disturbance("move", ("orange",))):
        with pytest.raises(SketchbotInputError, match="in the robot's hand"):
            w.apply(d)
    with pytest.raises(SketchbotInputError, match="in the robot's hand"):
        w.knock_off("orange")


def test_random_disturbances_are_seeded_sorted_and_obstacles_leave_again() -> None:
    w = World(tabletop())
    a = random_disturbances(w, np.random.default_rng(5), 12, (0.5, 6.0))
    b = random_disturbances(w, np.random.default_rng(5), 12, (0.5, 6.0))
    assert a == b and [t for t, _ in a] == sorted(t for t, _ in a)
    kinds = [d.kind for _, d in a]
    assert kinds.count("push_obstacle") == kinds.count("remove_obstacle")
    assert len(a) == 12 + kinds.count("remove_obstacle")
    assert all(t >= 0.5 for t, _ in a)
    for t, d in a:
        w.schedule(t, d)
    w.step(round(11.0 / w.engine.time_step))  # every one applies (or is recorded as refused), none raises
    assert len(w.disturbances) == len(a) and not w.obstacles
