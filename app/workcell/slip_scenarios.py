"""Chapter 5's slip experiments in the physics workcell, with ground truth from the simulator (section 5.4).

The seed's object: a 2 kg metal cylinder (here steel, 25 mm radius, 130 mm long, lying across the pads: its
contact is a line across the pad's short side, as the seed's Fig. 5.1 images show), grasped by the tactile Panda
(:class:`~app.workcell.tactile.TactilePanda`) with 40 N per finger, friction 0.6 (steel on silicone; the finger's
URDF friction is 1.0 and pybullet multiplies the two), so the grip holds while
2 · 0.6 · F ≥ m · g, i.e. F ≥ 16.4 N per finger.

How the slips happen — physics, not a script's intent:

- ``translational`` (Fig. 5.7): the grip relaxes like the seed's gripper releasing at 1 mm/s (through the fingers'
  30 N/mm contact stiffness that is 30 N/s) to a force a few per cent below the holding force; gravity then makes
  the cylinder slide down the pads. When the simulated cylinder has slid 36.9 mm (the seed's Fig. 5.17 slide) the
  fingers squeeze again (the experimenter's catch), so the slide stays on the pad.
- ``rotational`` (Fig. 5.8): the grip stays; a twisting torque about the pad's normal ramps up (a hand turning the
  cylinder) until the cylinder has turned 15-30°.
- ``combined`` (Fig. 5.9): the gripper is tilted 30° and the cylinder held 15 mm off its centre of mass, then
  released as above: it slides and turns at once.
- ``horizontal`` (Fig. 5.10): the gripper horizontal, the cylinder upright, released: it slides along its own
  axis, so the line it presses on the pad hardly changes (the seed's remark).
- the four arm motions of Fig. 5.11 (rotation type I: the wrist turns with the gripper vertical; type II: the arm
  turns about its base; type III: the wrist turns with the gripper horizontal; a translation from lower left to
  upper right), each without slip (the cylinder must stay put relative to the pad while the arm moves) and with
  slip (the grip relaxes during the motion, as in Figs. 5.13-5.16).

Ground truth: at every physics step the simulated cylinder's pose is carried into the left pad's frame; the
point of the cylinder's axis under the pad's contact centre at the start is followed (its displacement [u, v] in
mm: u "vertical", along the pad's long side, v "horizontal"; like the seed's camera, which followed markers on the
cylinder), and the turn of the cylinder's axis in the pad's plane. The slip's magnitude is the largest
displacement of the cylinder's surface under the sensing area (|d| + 10 mm · |θ|); the onset is the first instant
it exceeds :data:`ONSET_MM` while the surface moves faster than :data:`SLIP_SPEED_MM_S` (a settled grasp creeps by
tenths of a millimetre at well under 1 mm/s, which is no slip), the end the last instant it moves that fast.
Nothing here reads a script's plan.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from app.errors import SketchbotInputError
from app.workcell.engine import BulletEngine, Quat, quaternion_matrix
from app.workcell.tactile import (
    PAD_GEOMETRY,
    PADS,
    TactilePanda,
    TactileSensor,
    pad_contacts,
    pad_frame,
    physics_step_for,
)
from app.workcell.world import PandaArm, Scenario, World

CYLINDER_RADIUS = 0.025  # m
CYLINDER_LENGTH = 0.13  # m: longer than the pad is wide, as the seed's (Fig. 5.10)
CYLINDER_MASS = 2.0  # kg: steel, π · 0.025² · 0.13 · 7850 = 2.0
CYLINDER_FRICTION = 0.6
GRIP_HOLD = 40.0  # N per finger
#: The seed's gripper released at 1 mm/s; through the fingers' 30 N/mm contact stiffness that is 30 N/s.
RELEASE_RATE = 30.0
SLIDE_MM = 36.9  # the seed's measured slide (Fig. 5.17)
#: Where the contact line starts on the pad (mm along u): row 1 of 14, so a 36.9 mm slide ends on row 12.
START_U_MM = -18.7
ONSET_MM = 0.2
SLIP_SPEED_MM_S = 2.0
HALF_LINE_MM = PAD_GEOMETRY.width_mm / 2.0 - 2.2  # 10 mm: half the contact line on the sensing area
#: The arm stands still this long after the sensor starts before anything happens (the first frames are the
#: reference of the 1-D correlation).
QUIET_S = 1.0
MOTION_S = 2.0
#: N·m/s: how fast the hand of the rotational scenario twists harder.
TWIST_RATE = 5.0

POSTURES = ("vertical", "horizontal", "tilted")
SLIPS = (None, "translational", "rotational", "combined")
MOTIONS = (None, "rotation_I", "rotation_II", "rotation_III", "translation")


@dataclass(frozen=True)
class SlipScenario:
    """One experiment: the gripper's posture, what slips (None: nothing), the arm's motion (None: still)."""

    name: str
    description: str
    posture: str = "vertical"
    slip: str | None = None
    motion: str | None = None
    duration_s: float = 5.0
    #: The grip relaxes to ``relax · relax_scale`` of the force that holds the full weight by friction: type III
    #: turns the pads towards horizontal, where the lower pad carries part of the weight and a grip that would let
    #: the vertical cylinder slide still holds it.
    relax_scale: float = 1.0

    @property
    def moving(self) -> bool:
        return self.motion is not None


def _scenarios() -> dict[str, SlipScenario]:
    s = [
        SlipScenario("static", "Fig. 5.6: the 2 kg cylinder held still, gripper vertical", duration_s=8.0),
        SlipScenario("translational", "Fig. 5.7: the grip relaxes, the cylinder slides down", slip="translational"),
        SlipScenario("rotational", "Fig. 5.8: the cylinder turned in the gripper by hand", slip="rotational"),
        SlipScenario(
            "combined", "Fig. 5.9: gripper tilted 30°, released: slides and turns", posture="tilted", slip="combined"
        ),
        SlipScenario(
            "horizontal",
            "Fig. 5.10: gripper horizontal, released: the cylinder slides along its axis",
            posture="horizontal",
            slip="translational",
        ),
    ]
    for motion, posture, what in (
        ("rotation_I", "vertical", "the wrist turns 90° with the gripper vertical"),
        ("rotation_II", "vertical", "the arm turns 45° about its base"),
        ("rotation_III", "horizontal", "the wrist turns 60° with the gripper horizontal"),
        ("translation", "vertical", "the arm moves from lower left to upper right"),
    ):
        s.append(SlipScenario(f"{motion}_static", f"Fig. 5.11/5.12: {what}, the cylinder held", posture, None, motion))
        s.append(
            SlipScenario(
                f"{motion}_slip",
                f"Figs. 5.13-5.16: {what} while the grip relaxes",
                posture,
                "translational",
                motion,
                relax_scale=0.4 if motion == "rotation_III" else 1.0,
            )
        )
    return {x.name: x for x in s}


SCENARIOS: dict[str, SlipScenario] = _scenarios()


def scenario(name: str) -> SlipScenario:
    if name not in SCENARIOS:
        raise SketchbotInputError(f"unknown slip scenario {name!r}; known: {', '.join(SCENARIOS)}")
    return SCENARIOS[name]


# ---------------------------------------------------------------------------------------------- geometry helpers
def _qmul(a: Quat, b: Quat) -> Quat:
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    )


def _about(axis: tuple[float, float, float], angle: float) -> Quat:
    s = np.sin(angle / 2.0)
    return (axis[0] * s, axis[1] * s, axis[2] * s, float(np.cos(angle / 2.0)))


def _z_to(direction: np.ndarray) -> Quat:
    """The rotation taking the z axis to ``direction`` (a cylinder's axis)."""
    d = direction / np.linalg.norm(direction)
    z = np.array([0.0, 0.0, 1.0])
    c = float(z @ d)
    v = np.cross(z, d)
    s = float(np.linalg.norm(v))
    if s < 1e-9:
        return (0.0, 0.0, 0.0, 1.0) if c > 0 else (1.0, 0.0, 0.0, 0.0)
    ang = float(np.arctan2(s, c))
    return _about(tuple(v / s), ang)  # type: ignore[arg-type]


def posture_pose(posture: str) -> tuple[tuple[float, float, float], Quat]:
    """TCP position and orientation: vertical (pointing down, fingers closing along y), horizontal (pointing
    along +x), tilted (30° from vertical towards +x)."""
    down = PandaArm.down(0.0)
    if posture == "vertical":
        return (0.5, 0.0, 0.35), down
    if posture == "horizontal":
        return (0.45, 0.0, 0.35), _qmul(_about((0.0, 1.0, 0.0), np.pi / 2), down)
    if posture == "tilted":
        return (0.5, 0.0, 0.35), _qmul(_about((0.0, 1.0, 0.0), -np.pi / 6), down)
    raise SketchbotInputError(f"unknown posture {posture!r}; known: {', '.join(POSTURES)}")


def place_arm(world: World, position: tuple[float, float, float], orientation: Quat) -> np.ndarray:
    """Put the arm at the IK solution for the TCP pose (a start posture, set before the experiment) and hold it."""
    arm = world.arm
    q = arm.joints()
    for _ in range(8):  # IK from the current joints: reset and solve again until it settles
        q = world.engine.inverse_kinematics(
            arm.body, arm.TCP_LINK, position, orientation, lower=arm.LOWER, upper=arm.UPPER, rest=arm.REST
        )[: len(arm.ARM_JOINTS)]
        world.engine.reset_joints(arm.body, arm.ARM_JOINTS, q)
    arm.hold()
    return np.asarray(q, dtype=float)


# ---------------------------------------------------------------------------------------------- the run
@dataclass
class Truth:
    """Ground truth per tactile frame (left pad), from the simulated cylinder's pose relative to the pad."""

    displacement_mm: np.ndarray  # (T, 2) [u "vertical", v "horizontal"], cumulative since the first frame
    velocity_mm_s: np.ndarray  # (T, 2)
    rotation_deg: np.ndarray  # (T,) the cylinder's axis turned in the pad's plane
    slip_mm: np.ndarray  # (T,) the largest displacement of the surface under the sensing area
    slipping: np.ndarray  # (T,) bool: between onset and end
    onset_s: float | None
    end_s: float | None
    dropped: bool

    def to_json(self, time_s: np.ndarray) -> dict:
        return {
            "time_s": [round(float(t), 6) for t in time_s],
            "displacement_mm": np.round(self.displacement_mm, 4).tolist(),
            "velocity_mm_s": np.round(self.velocity_mm_s, 4).tolist(),
            "rotation_deg": np.round(self.rotation_deg, 4).tolist(),
            "slip_mm": np.round(self.slip_mm, 4).tolist(),
            "slipping": self.slipping.astype(bool).tolist(),
            "onset_s": None if self.onset_s is None else round(self.onset_s, 6),
            "end_s": None if self.end_s is None else round(self.end_s, 6),
            "final_displacement_mm": np.round(self.displacement_mm[-1], 4).tolist() if len(self.slip_mm) else None,
            "dropped": self.dropped,
        }


@dataclass
class SlipRun:
    scenario: SlipScenario
    seed: int
    rate_hz: float
    time_s: np.ndarray  # (T,) s since the sensor started
    frames: dict[str, np.ndarray]  # pad -> (T, 14, 6) kPa
    grip_force_n: np.ndarray  # (T,) commanded per finger
    pad_force_n: np.ndarray  # (T,) total normal force on the left pad
    truth: Truth
    parameters: dict = field(default_factory=dict)
    world: World | None = None  # kept open when asked, else closed
    pictures: dict[str, np.ndarray] = field(default_factory=dict)  # moment -> RGB camera picture

    def truth_json(self) -> dict:
        return {
            "schema": "sketchbot.tactile_truth/1",
            "scenario": self.scenario.name,
            "description": self.scenario.description,
            "seed": self.seed,
            "rate_hz": self.rate_hz,
            "taxel_mm": PAD_GEOMETRY.pitch_mm,
            "shape": list(PAD_GEOMETRY.shape),
            "pad": "left",
            "parameters": self.parameters,
            "grip_force_n": np.round(self.grip_force_n, 4).tolist(),
            "pad_force_n": np.round(self.pad_force_n, 4).tolist(),
            **self.truth.to_json(self.time_s),
        }


class _Experiment:
    """The cylinder in the tactile gripper, stepped with a grip-force program, a torque and an arm motion."""

    def __init__(
        self, sc: SlipScenario, seed: int, rate_hz: float, noise_kpa: float, picture_view: str | None = None
    ) -> None:
        self.sc = sc
        self.picture_view = picture_view
        self.pictures: dict[str, np.ndarray] = {}
        rng = np.random.default_rng(seed)
        self.rng = rng
        self.engine = BulletEngine(seed, time_step=physics_step_for(rate_hz))
        self.world = World(Scenario(f"slip_{sc.name}", ()), seed=seed, engine=self.engine, arm_type=TactilePanda)
        self.arm: TactilePanda = self.world.arm  # type: ignore[assignment]
        # per-run variation: friction ±1 %, where the line starts ±1 mm, when the release starts, how far below
        # the holding force the grip relaxes to
        self.friction = CYLINDER_FRICTION * float(rng.uniform(0.99, 1.01))
        self.start_u = START_U_MM + float(rng.uniform(-1.0, 1.0))
        self.release_at = QUIET_S + float(rng.uniform(0.0, 1.0))
        self.relax = float(rng.uniform(0.85, 0.90))
        self.turn_target = float(np.radians(rng.uniform(15.0, 30.0)))
        self.parameters = {
            "friction": round(self.friction, 5),
            "start_u_mm": round(self.start_u, 3),
            "release_at_s": round(self.release_at, 3),
            "relax": round(self.relax, 4),
            "grip_hold_n": GRIP_HOLD,
            "mass_kg": CYLINDER_MASS,
        }
        self.sensor = TactileSensor(self.world, rate_hz=rate_hz, noise_kpa=noise_kpa, rng=np.random.default_rng(seed))
        self._setup()

    # ---------------------------------------------------------------- setup
    def _setup(self) -> None:
        w, e, arm = self.world, self.engine, self.arm
        pos, orn = posture_pose(self.sc.posture)
        self.q_start = place_arm(w, pos, orn)
        self.tcp_orn = orn
        self.tcp_start = np.asarray(pos, dtype=float)
        e.reset_joints(arm.body, arm.FINGER_JOINTS, (arm.FINGER_OPEN, arm.FINGER_OPEN))
        w.step(5)
        o_l, r = pad_frame(w, "left")
        o_r, _ = pad_frame(w, "right")
        gap = float(np.linalg.norm(o_l - o_r))
        u = self.start_u if self.sc.posture == "vertical" or self.sc.posture == "tilted" else 0.0
        v = 15.0 if self.sc.slip == "combined" else 0.0  # combined: held off its centre of mass
        centre = (o_l + o_r) / 2.0 + r[:, 0] * u / 1000.0 - r[:, 1] * v / 1000.0
        orient = _z_to(r[:, 1])
        self.body = e.add_cylinder(
            CYLINDER_RADIUS, CYLINDER_LENGTH, tuple(centre), mass=CYLINDER_MASS, rgba=(0.62, 0.64, 0.68, 1.0),
            friction=self.friction,
        )  # fmt: skip
        q_touch = float(arm.fingers()[0]) - (gap / 2.0 - CYLINDER_RADIUS) + 0.0002
        e.reset_joints(arm.body, arm.FINGER_JOINTS, (q_touch, q_touch))
        arm.set_grip_force(GRIP_HOLD)
        arm.command_fingers(0.0)
        for _ in range(round(0.2 / e.time_step)):  # held in place while the fingers squeeze
            e.set_pose(self.body, tuple(centre), orient)
            w.step()
        w.step(round(1.0 / e.time_step))  # settle on its own in the grip
        self.t0 = w.time

    # ---------------------------------------------------------------- programs
    def critical_force(self) -> float:
        """The grip force per finger that just holds the cylinder's weight (nominal friction: what the
        experimenter knows of the setup, not the run's jittered one)."""
        return CYLINDER_MASS * 9.81 / (2.0 * CYLINDER_FRICTION)

    def grip(self, t: float, caught: bool) -> float:
        if self.sc.slip not in ("translational", "combined") or caught or t < self.release_at:
            return GRIP_HOLD
        low = self.relax * self.sc.relax_scale * self.critical_force()
        return max(low, GRIP_HOLD - RELEASE_RATE * (t - self.release_at))

    def motion_targets(self, t: float) -> Callable[[], None] | None:
        m = self.sc.motion
        if m is None:
            return None
        s = float(np.clip((t - QUIET_S) / MOTION_S, 0.0, 1.0))
        s = s * s * (3.0 - 2.0 * s)
        arm, e = self.arm, self.engine
        q = self.q_start.copy()
        if m == "rotation_I":
            q[6] += s * np.pi / 2 * (1 if q[6] < 0.5 else -1)
        elif m == "rotation_II":
            q[0] += s * np.pi / 4
        elif m == "rotation_III":
            q[6] += s * np.pi / 3 * (1 if q[6] < 0.5 else -1)
        else:  # translation: lower left to upper right, orientation kept
            goal = self.tcp_start + s * np.array([0.0, 0.2, 0.12])
            q = e.inverse_kinematics(
                arm.body, arm.TCP_LINK, tuple(goal), self.tcp_orn, lower=arm.LOWER, upper=arm.UPPER, rest=arm.REST
            )[: len(arm.ARM_JOINTS)]
        e.drive_joints(arm.body, arm.ARM_JOINTS, q, arm.ARM_FORCES)
        return None

    # ---------------------------------------------------------------- truth
    def _pad_state(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        o, r = pad_frame(self.world, "left")
        p, q = self.engine.pose(self.body)
        return o, r, np.asarray(p), quaternion_matrix(q)

    def run(self) -> SlipRun:
        sc, w, e = self.sc, self.world, self.engine
        o, r, p, ro = self._pad_state()
        c = pad_contacts(w, "left", self.body)
        if c.total_n <= 0:
            raise RuntimeError(f"slip scenario {sc.name}: the cylinder is not on the left pad after the grasp")
        cu, cv = (c.points_mm * c.forces_n[:, None]).sum(axis=0) / c.total_n
        anchor_world = o + r[:, 0] * cu / 1000.0 + r[:, 1] * cv / 1000.0
        # the point of the cylinder's axis under the contact centre (object frame): the line the cylinder presses on
        # the pad lies over its axis, and a point on the axis does not move when the cylinder turns about it
        anchor = ro.T @ (anchor_world - p)
        anchor[:2] = 0.0
        ref = ((p + ro @ anchor) - o) @ r[:, :2] * 1000.0
        axis0 = ro[:, 2]
        ang0 = float(np.arctan2(axis0 @ r[:, 0], axis0 @ r[:, 1]))
        fine_t: list[float] = []
        fine_d: list[np.ndarray] = []
        fine_a: list[float] = []
        sample_idx: list[int] = []
        grips: list[float] = []
        caught = False
        turning = sc.slip == "rotational"
        torque = 0.0
        self.sensor.start()
        steps = round(sc.duration_s / e.time_step)
        # state j is the world after j steps; the sample taken after step k shows state k + 1
        sample_idx.append(0)
        grips.append(self.arm.finger_force)
        for k in range(steps + 1):
            o, r, p, ro = self._pad_state()
            d = ((p + ro @ anchor) - o) @ r[:, :2] * 1000.0 - ref
            ax = ro[:, 2]
            ang = float(np.arctan2(ax @ r[:, 0], ax @ r[:, 1])) - ang0
            ang = float((ang + np.pi / 2) % np.pi - np.pi / 2)  # a cylinder's axis has no sign
            fine_t.append(w.time - self.t0)
            fine_d.append(d)
            fine_a.append(ang)
            if float(np.linalg.norm(d)) >= SLIDE_MM and not caught and sc.slip in ("translational", "combined"):
                caught = True
            if turning and abs(ang) >= self.turn_target:
                turning = False
            if self.picture_view is not None:
                self._picture(k, steps, float(np.linalg.norm(d)))
            if k == steps:
                break
            t = w.time - self.t0
            g = self.grip(t, caught)
            if abs(g - self.arm.finger_force) > 1e-9:
                self.arm.set_grip_force(g)
            self.motion_targets(t)
            if turning and t >= self.release_at:
                torque += TWIST_RATE * e.time_step  # a hand twisting the cylinder harder and harder
                e.push(self.body, torque=tuple(float(x) for x in -r[:, 2] * torque))
            if self.sensor.step():
                sample_idx.append(k + 1)
                grips.append(self.arm.finger_force)
        return self._finish(np.asarray(fine_t), np.asarray(fine_d), np.asarray(fine_a), sample_idx, grips)

    def _picture(self, k: int, steps: int, slid_mm: float) -> None:
        from app.workcell.camera import snapshot  # PIL and the renderer only when pictures are asked for

        moments = {"start": k == 0, "end": k == steps, "mid_slide": slid_mm >= SLIDE_MM / 2}
        moments["mid_motion"] = self.sc.moving and abs(k * self.engine.time_step - QUIET_S - MOTION_S / 2) < 1e-6
        for moment, now in moments.items():
            if now and moment not in self.pictures:
                self.pictures[moment] = snapshot(self.world, self.picture_view, (480, 360))

    def _finish(self, ft: np.ndarray, fd: np.ndarray, fa: np.ndarray, idx: list[int], grips: list[float]) -> SlipRun:
        sensor = self.sensor
        n = len(sensor.times)
        idx = idx[:n]
        slip = np.linalg.norm(fd, axis=1) + HALF_LINE_MM * np.abs(fa)
        speed = np.abs(np.gradient(slip, ft)) if len(ft) > 1 else np.zeros_like(slip)
        vel = np.gradient(fd, ft, axis=0) if len(ft) > 1 else np.zeros_like(fd)
        over = np.flatnonzero((slip > ONSET_MM) & (speed > SLIP_SPEED_MM_S))
        onset = float(ft[over[0]]) if over.size else None
        end = None
        if onset is not None:
            fast = np.flatnonzero((speed > SLIP_SPEED_MM_S) & (ft >= onset))
            end = float(ft[fast[-1]]) if fast.size else onset
        times = np.asarray(sensor.times) - self.t0
        slipping = np.zeros(n, dtype=bool)
        if onset is not None and end is not None:
            slipping = (times >= onset - 1e-9) & (times <= end + 1e-9)
        left = pad_contacts(self.world, "left", self.body).total_n
        truth = Truth(
            displacement_mm=fd[idx],
            velocity_mm_s=vel[idx],
            rotation_deg=np.degrees(fa[idx]),
            slip_mm=slip[idx],
            slipping=slipping,
            onset_s=onset,
            end_s=end,
            dropped=left <= 0.0 or bool(slip[-1] > PAD_GEOMETRY.length_mm),
        )
        return SlipRun(
            scenario=self.sc,
            seed=self.engine.seed,
            rate_hz=sensor.rate_hz,
            time_s=times,
            frames={p: sensor.array(p) for p in PADS},
            grip_force_n=np.asarray(grips[:n]),
            pad_force_n=np.asarray(sensor.forces["left"]),
            truth=truth,
            parameters=self.parameters,
            world=self.world,
            pictures=self.pictures,
        )


def simulate(
    name: str,
    *,
    seed: int = 0,
    rate_hz: float = 20.0,
    noise_kpa: float = 0.5,
    keep_world: bool = False,
    picture_view: str | None = None,
) -> SlipRun:
    """Run the slip scenario ``name`` with ``seed``; frames at ``rate_hz`` and their ground truth.

    ``keep_world``: leave the engine open in :attr:`SlipRun.world` (close it after). ``picture_view``: take camera
    pictures (:mod:`app.workcell.camera` view) at the start, mid-slide, mid-motion and the end."""
    sc = scenario(name)
    if not 1.0 <= rate_hz <= 1000.0:
        raise SketchbotInputError(f"the sample rate must be within 1 … 1000 Hz, not {rate_hz}")
    if noise_kpa < 0:
        raise SketchbotInputError("the sensor noise must be ≥ 0 kPa")
    run = _Experiment(sc, seed, rate_hz, noise_kpa, picture_view).run()
    if not keep_world and run.world is not None:
        run.world.close()
        run.world = None
    return run
