"""The closed loop of chapter 5 in the workcell: the 2 kg cylinder carried through Fig. 5.11's four arm motions.

The cylinder is in the tactile Panda's hand (:mod:`app.workcell.slip_scenarios`' grasp) with a modest grip, 1.25 times
the force that holds its weight by friction. The supervised :class:`~app.workcell.controller.Controller` runs
the slip supervisor (:func:`app.des.models.manipulation.slip_supervisor`): ``close`` / ``touched`` /
``object_in`` from the sensors, then one ``move`` ... ``reach`` per motion (:meth:`Controller.follow`): rotation
type I (the wrist turns 90° with the gripper vertical), type II (the arm turns 45° about its base), the
translation (up and across), and type III (the gripper turned horizontal, then its wrist 60°).

The disturbance: at a random moment of the carry the grip relaxes (the seed's "gripper slowly releases its
fingers", at 30 N/s) towards 0.85 of the holding force, which cannot hold the cylinder. With feedback the
:class:`~app.workcell.tactile.SlipMonitor` flags the slip, the supervisor takes the uncontrollable ``slip``, the
controller answers ``regrasp`` (1.5 times the grip force: the grasp-force loop; a re-squeeze ends the
relaxation) and the motions go on. Without feedback the same detector runs but nobody listens: the cylinder
slides off the pads, the controller perceives it leaving the fingers (``exception``), and the carry ends dropped.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from app.des.models.manipulation import slip_supervisor
from app.workcell.controller import Controller, _Interrupted
from app.workcell.engine import BulletEngine
from app.workcell.model import Attributes
from app.workcell.slip_scenarios import (
    CYLINDER_LENGTH,
    CYLINDER_MASS,
    CYLINDER_RADIUS,
    RELEASE_RATE,
    SlipScenario,
    _Experiment,
    place_arm,
    posture_pose,
)
from app.workcell.tactile import SlipMonitor, TactilePanda, pad_contacts
from app.workcell.world import Geometry, Scenario, World, WorldObject

CARRY_GRIP = 1.25  # × the force that holds the weight by friction
RELAX_TO = 0.85
MOTION_S = 2.0
CYLINDER_ID = "cylinder"


@lru_cache(maxsize=1)
def _supervisor():  # noqa: ANN202 - an Automaton, built once per process
    return slip_supervisor()


@lru_cache(maxsize=1)
def _horizontal_joints() -> tuple[float, ...]:
    """The arm's joints with the gripper horizontal (slip_scenarios' posture), solved once in a scratch world."""
    e = BulletEngine(0)
    w = World(Scenario("scratch", ()), engine=e, arm_type=TactilePanda)
    try:
        return tuple(float(x) for x in place_arm(w, *posture_pose("horizontal")))
    finally:
        w.close()


@dataclass
class CarryResult:
    seed: int
    feedback: bool
    dropped: bool
    reason: str
    events: list[str] = field(default_factory=list)
    detections: int = 0
    regrasps: int = 0
    relax_at_s: float = 0.0
    final_grip_n: float = 0.0
    sim_s: float = 0.0

    @property
    def slips(self) -> int:
        return self.events.count("slip")


class _Path:
    """Joint targets for s in [0, 1] of one motion, from the joints the arm has when the motion starts."""

    def __init__(self, world: World, target: Callable[[np.ndarray, float], np.ndarray]) -> None:
        self.world = world
        self.target = target
        self.q0: np.ndarray | None = None

    def __call__(self, s: float) -> None:
        arm = self.world.arm
        if self.q0 is None:
            self.q0 = arm.joints()
        self.world.engine.drive_joints(arm.body, arm.ARM_JOINTS, self.target(self.q0, s), arm.ARM_FORCES)


def _turn(joint: int, angle: float) -> Callable[[np.ndarray, float], np.ndarray]:
    def target(q0: np.ndarray, s: float) -> np.ndarray:
        q = q0.copy()
        q[joint] += s * angle * (1.0 if q0[joint] < 0.5 else -1.0)  # towards the middle of the joint's range
        return q

    return target


def _translate(world: World, delta: np.ndarray) -> Callable[[np.ndarray, float], np.ndarray]:
    arm, e = world.arm, world.engine
    start: list = []

    def target(q0: np.ndarray, s: float) -> np.ndarray:
        if not start:
            start.extend(arm.tcp())
        pos = np.asarray(start[0]) + s * delta
        q = e.inverse_kinematics(arm.body, arm.TCP_LINK, tuple(pos), start[1], lower=arm.LOWER, upper=arm.UPPER,
                                 rest=arm.REST)  # fmt: skip
        return np.asarray(q[: len(arm.ARM_JOINTS)])

    return target


def _to(joints: tuple[float, ...]) -> Callable[[np.ndarray, float], np.ndarray]:
    goal = np.asarray(joints)
    return lambda q0, s: q0 + s * (goal - q0)


def carry(seed: int, *, feedback: bool = True, rate_hz: float = 20.0, noise_kpa: float = 0.5) -> CarryResult:
    """Carry the cylinder through the four motions under the slip supervisor; ``feedback``: answer slips."""
    ex = _Experiment(SlipScenario("carry", "the closed loop"), seed, rate_hz, noise_kpa)
    w, e, arm = ex.world, ex.engine, ex.arm
    w.objects[CYLINDER_ID] = WorldObject(
        CYLINDER_ID,
        Attributes("cylinder_box", "grey", "big"),  # the vocabulary's cylinder
        Geometry("cylinder", (CYLINDER_RADIUS, CYLINDER_RADIUS, CYLINDER_LENGTH / 2), CYLINDER_MASS),
        ex.body,
    )
    try:
        arm.set_grip_force(CARRY_GRIP * ex.critical_force())
        w.step(round(0.3 / e.time_step))
        monitor = SlipMonitor(ex.sensor, feedback=feedback)
        rng = np.random.default_rng([seed, 0xCA7])
        relax_at = float(rng.uniform(0.5, 10.0))
        low = RELAX_TO * ex.critical_force()
        t0 = w.time
        state = {"relaxing": True}

        def relax() -> None:  # the disturbance: the grip set point drifts down until a regrasp re-squeezes
            if not state["relaxing"] or w.time - t0 < relax_at:
                return
            if monitor.regrasps > 0 or arm.finger_force <= low:
                state["relaxing"] = False
                return
            arm.set_grip_force(max(low, arm.finger_force - RELEASE_RATE * e.time_step))

        ctl = Controller(w, automaton=_supervisor(), slip=monitor, on_step=relax)
        ex.sensor.start()
        reason = ""
        try:
            ctl._gripper("close", to="grasped")
            if ctl.gripper_state != "grasped":
                raise RuntimeError(f"the carry's grasp ended {ctl.gripper_state}")
            motions = [
                ("rotation type I", _turn(6, np.pi / 2), MOTION_S),
                ("rotation type II", _turn(0, np.pi / 4), MOTION_S),
                ("translation", _translate(w, np.array([0.05, -0.2, 0.1])), MOTION_S),
                ("gripper horizontal", _to(_horizontal_joints()), 1.25 * MOTION_S),
                ("rotation type III", _turn(6, np.pi / 3), MOTION_S),
            ]
            for label, target, duration in motions:
                ctl.follow(_Path(w, target), duration, label)
        except _Interrupted as it:
            reason = f"[{it.kind}] {it.detail}"
        held = all(pad_contacts(w, p, ex.body).total_n > 0 for p in ("left", "right"))
        return CarryResult(
            seed=seed,
            feedback=feedback,
            dropped=not held or bool(reason),
            reason=reason,
            events=[ev.event for ev in ctl.trace],
            detections=monitor.detections,
            regrasps=monitor.regrasps,
            relax_at_s=relax_at,
            final_grip_n=arm.finger_force,
            sim_s=w.time - t0,
        )
    finally:
        w.close()
