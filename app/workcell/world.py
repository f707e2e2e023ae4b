"""The physical tabletop: a table, a Franka Panda, coloured workpieces from a declarative scenario, disturbances.

A :class:`Scenario` lists objects by what a person would say about them (:class:`~app.workcell.model.Attributes`)
and where they start: on the table at ``(x, y)`` or on another object (a stacked start). :class:`World` builds
it in a :class:`~app.workcell.engine.PhysicsEngine`, lets it settle, and keeps the objects under their stable
string ids (``"W1"``, ``"brown_big"``); engine handles never leave this module's objects.

Disturbances are world operations, the things people do to a shared table (section 2.5.2.1): swap two
objects, move one, push an obstacle into the arm's path and take it away, knock an object off a stack, open
the gripper so the held object drops. They apply now (:meth:`World.apply`) or at a simulated time
(:meth:`World.schedule`), and every one that happened is in :attr:`World.disturbances`.

Frame: metres, z up, the table top at z = 0, the robot's base at the origin on the table's near edge, the
workspace in front of it (x ≈ 0.3 – 0.7 m, |y| ≤ 0.3 m).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from app.errors import SketchbotInputError
from app.workcell.engine import BulletEngine, PhysicsEngine, Quat, Vec3, quaternion_yaw, yaw_quaternion
from app.workcell.model import Attributes

TABLE_ID = "table"
#: Table top half extents (x, y) and thickness: 0.9 m × 1.2 m, in front of and beside the robot.
TABLE_HALF = (0.45, 0.6, 0.02)
#: Where a workpiece may stand: in reach of the Panda with the gripper pointing down (its reach is 0.855 m
#: from the shoulder at z = 0.333 m; beyond ~0.72 m on the table the wrist cannot point straight down).
WORKSPACE_X = (0.30, 0.70)
WORKSPACE_Y = (-0.30, 0.30)
#: Where an object's centre may stand beyond the workspace (the sorting setups use the whole table the arm
#: reaches): at least REACH[0] in front of the base and at most REACH[1] from it. Measured with the controller's
#: move_to_point at transit height, the TCP gets to 0.79 m from the base and stops short beyond; 0.70 keeps a
#: 15 cm tray's far corner within 0.76 m.
REACH = (0.25, 0.70)


def within_reach(x: float, y: float) -> bool:
    return x >= REACH[0] and float(np.hypot(x, y)) <= REACH[1]


def on_the_workcell(x: float, y: float) -> bool:
    """Where an object may stand and the gripper may be sent: the workspace, or anywhere else within reach."""
    return (WORKSPACE_X[0] <= x <= WORKSPACE_X[1] and WORKSPACE_Y[0] <= y <= WORKSPACE_Y[1]) or within_reach(x, y)

RGBA: dict[str, tuple[float, float, float, float]] = {
    "brown": (0.45, 0.27, 0.12, 1.0),
    "orange": (1.0, 0.5, 0.05, 1.0),
    "blue": (0.12, 0.30, 0.90, 1.0),
    "green": (0.10, 0.65, 0.20, 1.0),
    "grey": (0.50, 0.50, 0.50, 1.0),
    "yellow": (0.95, 0.85, 0.10, 1.0),
    "red": (0.85, 0.10, 0.10, 1.0),
    "white": (0.92, 0.92, 0.90, 1.0),
}
OBSTACLE_RGBA = (0.85, 0.65, 0.55, 1.0)  # skin-ish: the co-worker's arm of Fig. 2.9
#: The co-worker's forearm: 8 cm along the blocked line, 40 cm across it, 8 cm high, held at 25 cm (the height
#: the arm passes between pre-grasp poses).
OBSTACLE_HALF = (0.04, 0.20, 0.04)
OBSTACLE_Z = 0.25


@dataclass(frozen=True)
class Geometry:
    """A workpiece's collision shape: ``box`` (half extents), ``cylinder`` (radius, height) or ``tray``."""

    kind: str
    half_extents: Vec3  # axis-aligned half extents at yaw 0 (for a cylinder: r, r, h/2)
    mass: float  # kg


# Sizes: the Panda's fingers open to 8 cm, so everything it grasps is at most ~6.5 cm across its grip.
# Big and small differ by 40 % so "the big block" is unambiguous to a camera as well as to a person.
_GEOMETRY: dict[tuple[str, str], Geometry] = {
    ("block", "big"): Geometry("box", (0.025, 0.025, 0.025), 0.10),
    ("block", "small"): Geometry("box", (0.0175, 0.0175, 0.0175), 0.05),
    ("bottle", "big"): Geometry("cylinder", (0.03, 0.03, 0.08), 0.20),
    ("bottle", "small"): Geometry("cylinder", (0.025, 0.025, 0.06), 0.12),
    ("cylinder_box", "big"): Geometry("cylinder", (0.032, 0.032, 0.03), 0.10),
    ("cylinder_box", "small"): Geometry("cylinder", (0.025, 0.025, 0.0225), 0.06),
    ("tray", "big"): Geometry("tray", (0.10, 0.10, 0.025), 0.5),
    ("tray", "small"): Geometry("tray", (0.075, 0.075, 0.02), 0.4),
}
TRAY_WALL = 0.008  # m, wall and floor thickness of a tray
#: Friction of workpieces, table and fingers: wood/plastic on rubber pads, high enough that a 100 g block held
#: by the Panda's 2 × 20 N does not slip (μ·F ≫ m·g), low enough that a pushed block slides rather than tips.
FRICTION = 1.0
SETTLE_SECONDS = 0.3  # after building or teleporting: stacked starts come to rest in well under this


def geometry(attributes: Attributes) -> Geometry:
    """The shape of a workpiece from its attributes; a missing size means big."""
    key = (attributes.shape, attributes.size or "big")
    if key not in _GEOMETRY:
        raise SketchbotInputError(f"the workcell cannot build a {attributes.describe()}")
    return _GEOMETRY[key]


@dataclass(frozen=True)
class ObjectSpec:
    """One workpiece of a scenario: its id, attributes and start (``at`` on the table or ``on`` another)."""

    id: str
    attributes: Attributes
    at: tuple[float, float] | None = None
    on: str | None = None
    yaw: float = 0.0


@dataclass(frozen=True)
class Scenario:
    """A declarative tabletop: objects in build order (an object named by ``on`` must come earlier)."""

    name: str
    objects: tuple[ObjectSpec, ...]
    description: str = ""

    def __post_init__(self) -> None:
        seen: set[str] = set()
        for o in self.objects:
            if not o.id or o.id in seen or o.id in (TABLE_ID, "gripper"):
                raise SketchbotInputError(f"scenario {self.name!r}: object id {o.id!r} is empty, reserved or repeated")
            if (o.at is None) == (o.on is None):
                raise SketchbotInputError(f"scenario {self.name!r}: {o.id} needs exactly one of at=(x, y) or on=id")
            if o.on is not None and o.on not in seen:
                raise SketchbotInputError(
                    f"scenario {self.name!r}: {o.id} is on {o.on!r}, which is not listed before it"
                )
            if o.at is not None:
                x, y = o.at
                if not on_the_workcell(x, y):
                    raise SketchbotInputError(
                        f"scenario {self.name!r}: {o.id} at ({x:.2f}, {y:.2f}) is outside the workspace "
                        f"x {WORKSPACE_X}, y {WORKSPACE_Y} and out of the arm's reach ({REACH[1]:.2f} m)"
                    )
            seen.add(o.id)


@dataclass
class WorldObject:
    """A workpiece in the engine: its id, attributes, shape and engine body."""

    id: str
    attributes: Attributes
    geometry: Geometry
    body: int


@dataclass(frozen=True)
class Disturbance:
    """One thing a person does: ``kind`` in :data:`DISTURBANCES` with its arguments."""

    kind: str
    args: tuple = ()

    def __str__(self) -> str:
        return f"{self.kind}({', '.join(map(str, self.args))})"


DISTURBANCES = ("swap", "move", "push_obstacle", "remove_obstacle", "knock_off", "open_gripper", "arrive")


@dataclass(frozen=True)
class DisturbanceRecord:
    time: float
    disturbance: Disturbance
    note: str


class PandaArm:
    """The Franka Panda of ``pybullet_data/franka_panda/panda.urdf`` as the workcell drives it.

    Why the Panda rather than the seed's 7-DOF KUKA iiwa with the WSG-50 (``kuka_with_gripper2.sdf``): both are
    7-DOF arms, but the Panda's hand is two prismatic fingers on one axis (0–4 cm each) with rubber-like
    contact parameters in the URDF, which pybullet grasps with reliably once the fingers are gear-coupled;
    the WSG-50 model is a chain of revolute and prismatic joints whose fingertips must be driven separately
    and which slips in pybullet's examples. Table 2.1's events need a gripper whose touched / fully_closed /
    fully_open are clean joint and contact readings, which the Panda's fingers give.
    """

    URDF = "franka_panda/panda.urdf"
    ARM_JOINTS = (0, 1, 2, 3, 4, 5, 6)
    FINGER_JOINTS = (9, 10)
    FINGER_LINKS = (9, 10)
    HAND_LINK = 8
    TCP_LINK = 11  # panda_grasptarget: between the finger pads, 0.105 m below the hand flange
    LOWER = (-2.9, -1.76, -2.9, -3.07, -2.9, -0.017, -2.9)
    UPPER = (2.9, 1.76, 2.9, -0.07, 2.9, 3.75, 2.9)
    #: Elbow up, wrist down: the null-space target of IK, and the start pose (TCP ≈ (0.42, 0, 0.36)).
    REST = (0.0, -0.4, 0.0, -2.4, 0.0, 2.0, 0.785)
    ARM_FORCES = (87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0)  # N·m, the URDF's effort limits
    FINGER_OPEN = 0.04  # m per finger: the URDF's upper limit
    FINGER_FORCE = 20.0  # N per finger: the URDF's effort limit
    #: Extra collision boxes per link name (a subclass's finger pads); None: the URDF as it is.
    LINK_BOXES: dict[str, tuple[tuple[Vec3, Vec3], ...]] | None = None
    LINK_VISUALS: dict[str, tuple[tuple[Vec3, Vec3], ...]] | None = None

    def __init__(self, engine: PhysicsEngine, base: Vec3 = (0.0, 0.0, 0.0)) -> None:
        self.engine = engine
        self.finger_force = self.FINGER_FORCE  # the grip force the finger motors squeeze with, N per finger
        if self.LINK_BOXES or self.LINK_VISUALS:
            self.body = engine.load_robot(self.URDF, base, link_boxes=self.LINK_BOXES, link_visuals=self.LINK_VISUALS)
        else:
            self.body = engine.load_robot(self.URDF, base)
        engine.reset_joints(self.body, self.ARM_JOINTS, self.REST)
        engine.reset_joints(self.body, self.FINGER_JOINTS, (self.FINGER_OPEN, self.FINGER_OPEN))
        engine.couple_joints(self.body, self.FINGER_JOINTS[0], self.FINGER_JOINTS[1], ratio=1.0, max_force=50.0)
        self._arm_target = np.array(self.REST, dtype=float)
        self.finger_target = self.FINGER_OPEN
        self.hold()
        self.command_fingers(self.FINGER_OPEN)

    @staticmethod
    def down(yaw: float) -> Quat:
        """TCP orientation pointing straight down, fingers closing along the direction ``yaw + 90°``.

        Rz(yaw)·Rx(π) as a quaternion (x, y, z, w) = (cos(yaw/2), sin(yaw/2), 0, 0).
        """
        return (float(np.cos(yaw / 2.0)), float(np.sin(yaw / 2.0)), 0.0, 0.0)

    def tcp(self) -> tuple[Vec3, Quat]:
        return self.engine.link_pose(self.body, self.TCP_LINK)

    def tcp_yaw(self) -> float:
        """The yaw ``down(yaw)`` would have for the current TCP orientation."""
        x, y, _, _ = self.tcp()[1]
        return float(2.0 * np.arctan2(y, x))

    def joints(self) -> np.ndarray:
        return self.engine.joint_positions(self.body, self.ARM_JOINTS)

    def joint_speeds(self) -> np.ndarray:
        return self.engine.joint_velocities(self.body, self.ARM_JOINTS)

    def fingers(self) -> np.ndarray:
        """Both finger joint positions (m from closed)."""
        return self.engine.joint_positions(self.body, self.FINGER_JOINTS)

    def command_tcp(self, position: Vec3, yaw: float) -> None:
        """Drive the arm joints to the IK solution for the TCP at ``position`` pointing down with ``yaw``."""
        q = self.engine.inverse_kinematics(
            self.body, self.TCP_LINK, position, self.down(yaw), lower=self.LOWER, upper=self.UPPER, rest=self.REST
        )
        self._arm_target = np.asarray(q[: len(self.ARM_JOINTS)], dtype=float)
        self.engine.drive_joints(self.body, self.ARM_JOINTS, self._arm_target, self.ARM_FORCES)

    def hold(self) -> None:
        """Stop: drive the joints to where they are now (the stationary state)."""
        self._arm_target = self.joints()
        self.engine.drive_joints(self.body, self.ARM_JOINTS, self._arm_target, self.ARM_FORCES)

    def command_fingers(self, per_finger: float) -> None:
        self.finger_target = float(per_finger)
        f = self.finger_force
        self.engine.drive_joints(self.body, self.FINGER_JOINTS, (per_finger, per_finger), (f, f))

    def set_grip_force(self, newtons: float) -> None:
        """Squeeze with ``newtons`` per finger from now on (the finger motors' force limit: a closing finger
        blocked by the object pushes it with this force)."""
        self.finger_force = float(newtons)
        self.command_fingers(self.finger_target)


@dataclass
class _Scheduled:
    time: float
    order: int
    disturbance: Disturbance


class World:
    """A scenario built in a physics engine, with stable object ids and disturbances as operations."""

    def __init__(
        self,
        scenario: Scenario,
        *,
        seed: int = 0,
        engine: PhysicsEngine | None = None,
        arm_type: type[PandaArm] | None = None,
    ) -> None:
        self.scenario = scenario
        self.seed = seed
        self.engine: PhysicsEngine = engine if engine is not None else BulletEngine(seed)
        e = self.engine
        self.table_body = e.add_box(
            TABLE_HALF, (TABLE_HALF[0], 0.0, -TABLE_HALF[2]), mass=0.0, rgba=RGBA["white"], friction=FRICTION
        )
        self.arm = (arm_type or PandaArm)(e)
        self.objects: dict[str, WorldObject] = {}
        self.obstacles: dict[str, int] = {}
        self.disturbances: list[DisturbanceRecord] = []
        self._schedule: list[_Scheduled] = []
        self._order = 0
        for spec in scenario.objects:
            self._build(spec)
        self.settle()

    # ------------------------------------------------------------------ building
    def _build(self, spec: ObjectSpec) -> None:
        g = geometry(spec.attributes)
        hx, hy, hz = g.half_extents
        if spec.at is not None:
            x, y = spec.at
            z = hz
        else:
            below = self.objects[spec.on]  # type: ignore[index]
            (x, y, _), _ = self.engine.pose(below.body)
            z = self.top_z(below.id) + hz
        if spec.at is not None:
            self._check_free(spec.id, x, y, hx, hy)
        rgba = RGBA[spec.attributes.colour or "white"]
        pos = (float(x), float(y), float(z) + 0.001)  # 1 mm above its support: no initial interpenetration
        if g.kind == "box":
            body = self.engine.add_box(g.half_extents, pos, mass=g.mass, rgba=rgba, friction=FRICTION, yaw=spec.yaw)
        elif g.kind == "cylinder":
            body = self.engine.add_cylinder(hx, 2 * hz, pos, mass=g.mass, rgba=rgba, friction=FRICTION)
        else:
            t = TRAY_WALL
            parts = [
                ((hx, hy, t / 2), (0.0, 0.0, -hz + t / 2)),
                ((t / 2, hy, hz), (hx - t / 2, 0.0, 0.0)),
                ((t / 2, hy, hz), (-hx + t / 2, 0.0, 0.0)),
                ((hx, t / 2, hz), (0.0, hy - t / 2, 0.0)),
                ((hx, t / 2, hz), (0.0, -hy + t / 2, 0.0)),
            ]
            body = self.engine.add_compound_boxes(parts, pos, mass=g.mass, rgba=rgba, friction=FRICTION)
        self.objects[spec.id] = WorldObject(spec.id, spec.attributes, g, body)

    def _check_free(self, object_id: str, x: float, y: float, hx: float, hy: float) -> None:
        """A table start must not overlap another object's footprint (the engine would push them apart)."""
        for other in self.objects.values():
            lo, hi = self.aabb(other.id)
            if x - hx < hi[0] and lo[0] < x + hx and y - hy < hi[1] and lo[1] < y + hy and lo[2] < 0.01:
                raise SketchbotInputError(
                    f"scenario {self.scenario.name!r}: {object_id} at ({x:.3f}, {y:.3f}) overlaps {other.id}"
                )

    def settle(self, seconds: float = SETTLE_SECONDS) -> None:
        """Let the world come to rest (the arm holds, objects drop the last millimetre onto their supports)."""
        self.step(max(1, round(seconds / self.engine.time_step)))

    # ------------------------------------------------------------------ reading the world
    @property
    def time(self) -> float:
        return self.engine.time

    def _obj(self, object_id: str) -> WorldObject:
        if object_id not in self.objects:
            known = ", ".join(self.objects) or "none"
            raise SketchbotInputError(f"no object {object_id!r} in the workcell (objects: {known})")
        return self.objects[object_id]

    def body_of(self, object_id: str) -> int:
        if object_id == TABLE_ID:
            return self.table_body
        return self._obj(object_id).body

    def id_of(self, body: int) -> str | None:
        """The workpiece id of an engine body, ``"table"``, an obstacle id, or None (the robot)."""
        if body == self.table_body:
            return TABLE_ID
        for o in self.objects.values():
            if o.body == body:
                return o.id
        for name, b in self.obstacles.items():
            if b == body:
                return name
        return None

    def pose(self, object_id: str) -> tuple[Vec3, Quat]:
        return self.engine.pose(self.body_of(object_id))

    def position(self, object_id: str) -> np.ndarray:
        return np.asarray(self.pose(object_id)[0], dtype=float)

    def yaw(self, object_id: str) -> float:
        return quaternion_yaw(self.pose(object_id)[1])

    def aabb(self, object_id: str) -> tuple[np.ndarray, np.ndarray]:
        lo, hi = self.engine.aabb(self.body_of(object_id))
        return np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)

    def top_z(self, object_id: str) -> float:
        """Height of the object's highest point (its bounding box: right for a block, a bottle that fell over,
        a tilted piece); the table's top is 0."""
        if object_id == TABLE_ID:
            return 0.0
        return float(self.aabb(object_id)[1][2])

    def bottom_z(self, object_id: str) -> float:
        return float(self.aabb(object_id)[0][2])

    # ------------------------------------------------------------------ time
    def step(self, n: int = 1) -> None:
        """Advance n fixed steps; a scheduled disturbance applies at the first step at or after its time."""
        for _ in range(n):
            while self._schedule and self._schedule[0].time <= self.time + 1e-9:
                d = self._schedule.pop(0).disturbance
                try:
                    self.apply(d)
                except SketchbotInputError as refused:  # the moment made it impossible: recorded, not raised
                    self.disturbances.append(DisturbanceRecord(self.time, d, f"refused: {refused.detail}"))
            self.engine.step()

    def schedule(self, at_time: float, disturbance: Disturbance) -> None:
        """Apply ``disturbance`` when the simulated clock reaches ``at_time`` (seconds)."""
        self._check(disturbance)
        self._order += 1
        self._schedule.append(_Scheduled(float(at_time), self._order, disturbance))
        self._schedule.sort(key=lambda s: (s.time, s.order))

    @property
    def pending(self) -> list[tuple[float, Disturbance]]:
        return [(s.time, s.disturbance) for s in self._schedule]

    # ------------------------------------------------------------------ disturbances
    def _check(self, d: Disturbance) -> None:
        if d.kind not in DISTURBANCES:
            raise SketchbotInputError(f"unknown disturbance {d.kind!r}; known: {', '.join(DISTURBANCES)}")

    def apply(self, d: Disturbance) -> str:
        """Do the disturbance now; returns what happened, also recorded in :attr:`disturbances`."""
        self._check(d)
        note = getattr(self, f"_do_{d.kind}")(*d.args)
        self.disturbances.append(DisturbanceRecord(self.time, d, note))
        return note

    def swap(self, a: str, b: str) -> str:
        return self.apply(Disturbance("swap", (a, b)))

    def move(self, object_id: str, x: float | None = None, y: float | None = None) -> str:
        return self.apply(Disturbance("move", (object_id,) if x is None or y is None else (object_id, x, y)))

    def push_obstacle(
        self, x: float, y: float, z: float = OBSTACLE_Z, toward: tuple[float, float] | None = None
    ) -> str:
        return self.apply(Disturbance("push_obstacle", (x, y, z) if toward is None else (x, y, z, *toward)))

    def remove_obstacle(self, obstacle_id: str | None = None) -> str:
        return self.apply(Disturbance("remove_obstacle", () if obstacle_id is None else (obstacle_id,)))

    def knock_off(self, object_id: str) -> str:
        return self.apply(Disturbance("knock_off", (object_id,)))

    def open_gripper(self) -> str:
        return self.apply(Disturbance("open_gripper"))

    def _place_on_support(self, object_id: str, x: float, y: float, support_bottom: float, yaw: float) -> None:
        obj = self._obj(object_id)
        z = support_bottom + obj.geometry.half_extents[2] + 0.001
        self.engine.set_pose(obj.body, (float(x), float(y), float(z)), yaw_quaternion(yaw))

    def held_by_robot(self, object_id: str) -> bool:
        """Both fingers touch the object: it is in the robot's hand (people take it out only by opening it)."""
        body = self.body_of(object_id)
        return all(
            self.engine.closest_distance(self.arm.body, body, 0.002, link=link) is not None
            for link in self.arm.FINGER_LINKS
        )

    def _check_not_held(self, *object_ids: str) -> None:
        for oid in object_ids:
            if self.held_by_robot(oid):
                raise SketchbotInputError(f"{oid} is in the robot's hand (open the gripper to take it)")

    def _do_swap(self, a: str, b: str) -> str:
        """A person exchanges two objects: each goes where the other stood, at the height the other stood on."""
        if a == b:
            raise SketchbotInputError(f"cannot swap {a} with itself")
        self._check_not_held(a, b)
        pa, pb = self.position(a), self.position(b)
        ba, bb = self.bottom_z(a), self.bottom_z(b)
        ya, yb = self.yaw(a), self.yaw(b)
        self._place_on_support(a, pb[0], pb[1], bb, yb)
        self._place_on_support(b, pa[0], pa[1], ba, ya)
        return f"swapped {a} ({pa[0]:.3f}, {pa[1]:.3f}) and {b} ({pb[0]:.3f}, {pb[1]:.3f})"

    def objects_at(self, x: float, y: float, exclude: Sequence[str] = ()) -> list[str]:
        """The objects whose footprint (bounding box seen from above) holds the point (x, y)."""
        out = []
        for oid in self.objects:
            lo, hi = self.aabb(oid)
            if oid not in exclude and lo[0] <= x <= hi[0] and lo[1] <= y <= hi[1]:
                out.append(oid)
        return out

    def support_top(self, x: float, y: float, exclude: Sequence[str] = ()) -> float:
        """Height something put down at (x, y) comes to rest on: the highest top there (a tray's floor), or 0."""
        best = 0.0
        for oid in self.objects_at(x, y, exclude):
            tray = self.objects[oid].geometry.kind == "tray"
            best = max(best, self.bottom_z(oid) + TRAY_WALL if tray else self.top_z(oid))
        return float(best)

    def _do_move(self, object_id: str, x: float | None = None, y: float | None = None) -> str:
        """A person puts the object down at (x, y) (a free table spot if not given): on the table, or on whatever
        stands there (into a tray)."""
        self._check_not_held(object_id)
        if x is None or y is None:
            x, y = self.free_spot(exclude=(object_id,))
        self._check_on_table(x, y)
        old = self.position(object_id)
        below = self.support_top(x, y, exclude=(object_id,))
        self._place_on_support(object_id, x, y, below, self.yaw(object_id))
        return f"moved {object_id} from ({old[0]:.3f}, {old[1]:.3f}) to ({x:.3f}, {y:.3f})"

    def _do_arrive(self, object_id: str, shape: str, colour: str | None = None, size: str = "big") -> str:
        """Someone puts a new workpiece on a free spot of the table (section 3.4.3: bottles arrive while the robot
        sorts; on a conveyor, n keeps changing)."""
        if object_id in self.objects or object_id == TABLE_ID:
            raise SketchbotInputError(f"there is an object {object_id!r} already", field="object")
        if shape in ("table", "tray"):
            raise SketchbotInputError(f"a {shape} does not arrive during a task; workpieces do", field="shape")
        try:
            attributes = Attributes(shape, colour, size)
        except ValueError as err:
            raise SketchbotInputError(str(err), field="shape") from None
        hx, hy, _ = geometry(attributes).half_extents
        # clear of a small tray's rim (7.5 cm half width) plus the newcomer's own half width
        x, y = self.free_spot(clearance=0.08 + max(hx, hy) + 0.01)
        self._build(ObjectSpec(object_id, attributes, at=(x, y)))
        return f"{attributes.describe()} {object_id} put on the table at ({x:.3f}, {y:.3f})"

    def _do_knock_off(self, object_id: str) -> str:
        """Someone knocks the object off whatever it stands on: it lands on a free spot of the table."""
        self._check_not_held(object_id)
        x, y = self.free_spot(exclude=(object_id,))
        yaw = float(self.engine.rng.uniform(-np.pi / 4, np.pi / 4))
        self._place_on_support(object_id, x, y, 0.0, yaw)
        return f"knocked {object_id} off to ({x:.3f}, {y:.3f})"

    def _do_push_obstacle(
        self, x: float, y: float, z: float = OBSTACLE_Z, tx: float | None = None, ty: float | None = None
    ) -> str:
        """A co-worker's forearm reaches over the table: a fixed bar at (x, y, z), 40 cm long, 8 cm thick.

        With (tx, ty) the bar lies across the line from (x, y) toward that point (so it blocks a motion along
        it); otherwise along the y axis. A bar that would intersect the robot is refused: a static body inside
        the arm is no push, and the contact solver could not separate them.
        """
        angle = 0.0 if tx is None or ty is None else float(np.arctan2(ty - y, tx - x))
        name = f"obstacle_{len(self.disturbances) + 1}"
        body = self.engine.add_box(OBSTACLE_HALF, (x, y, z), mass=0.0, rgba=OBSTACLE_RGBA, yaw=angle)
        gap = self.engine.closest_distance(body, self.arm.body, 0.01)
        if gap is not None and gap < 0.0:
            self.engine.remove(body)
            raise SketchbotInputError(f"an obstacle at ({x:.2f}, {y:.2f}, {z:.2f}) would be inside the arm")
        self.obstacles[name] = body
        return f"{name} pushed in at ({x:.3f}, {y:.3f}, {z:.3f})"

    def _do_remove_obstacle(self, obstacle_id: str | None = None) -> str:
        if not self.obstacles:
            return "no obstacle to remove"
        name = obstacle_id or next(iter(self.obstacles))
        if name not in self.obstacles:
            raise SketchbotInputError(f"no obstacle {name!r} (obstacles: {', '.join(self.obstacles)})")
        self.engine.remove(self.obstacles.pop(name))
        return f"{name} removed"

    def _do_open_gripper(self) -> str:
        """Someone opens the gripper (the hand-guiding button): whatever it holds drops."""
        self.arm.command_fingers(PandaArm.FINGER_OPEN)
        return "gripper opened"

    def _check_on_table(self, x: float, y: float) -> None:
        if not (WORKSPACE_X[0] <= x <= WORKSPACE_X[1] and WORKSPACE_Y[0] <= y <= WORKSPACE_Y[1]):
            raise SketchbotInputError(f"({x:.2f}, {y:.2f}) is outside the workspace x {WORKSPACE_X}, y {WORKSPACE_Y}")

    def free_spot(self, *, exclude: Sequence[str] = (), clearance: float = 0.09) -> tuple[float, float]:
        """A table position at least ``clearance`` (centre to centre) from every other object, drawn with the
        engine's seeded generator among the free cells of a 2 cm grid (deterministic for a seed)."""
        xs = np.arange(WORKSPACE_X[0], WORKSPACE_X[1] + 1e-9, 0.02)
        ys = np.arange(WORKSPACE_Y[0], WORKSPACE_Y[1] + 1e-9, 0.02)
        grid = np.array([(x, y) for x in xs for y in ys])
        others = [self.position(o)[:2] for o in self.objects if o not in exclude]
        if others:
            d = np.min(np.linalg.norm(grid[:, None, :] - np.asarray(others)[None, :, :], axis=2), axis=1)
            free = grid[d >= clearance]
        else:
            free = grid
        if not len(free):
            raise SketchbotInputError("the table has no free spot left")
        x, y = free[int(self.engine.rng.integers(len(free)))]
        return float(x), float(y)

    # ------------------------------------------------------------------ misc
    def robot_links_touching(self, exclude: Sequence[int] = ()) -> list[tuple[int, str]]:
        """(robot link, body id) pairs in contact, other bodies than those in ``exclude`` (engine handles)."""
        out: list[tuple[int, str]] = []
        for c in self.engine.contacts(self.arm.body):
            if c.b in exclude or c.b == self.arm.body:
                continue
            out.append((c.link_a, self.id_of(c.b) or f"body{c.b}"))
        return out

    def close(self) -> None:
        self.engine.close()


def random_disturbances(
    world: World, rng: np.random.Generator, count: int, window: tuple[float, float]
) -> list[tuple[float, Disturbance]]:
    """``count`` disturbances at uniform times in ``window`` (simulated seconds), drawn from ``rng``.

    Kinds are equally likely: swap two workpieces, move one to a free spot, knock one off what it stands on,
    open the gripper, push an obstacle in over the workspace (taken away again 1–4 s later). Where things land
    is decided when they happen (free spots from the world's seeded generator), so a seed replays exactly.
    """
    ids = sorted(o for o, obj in world.objects.items() if obj.attributes.shape != "tray")
    if not ids:
        return []
    out: list[tuple[float, Disturbance]] = []
    kinds = ("swap", "move", "knock_off", "open_gripper", "push_obstacle")
    for _ in range(count):
        t = float(rng.uniform(*window))
        kind = kinds[int(rng.integers(len(kinds)))]
        if kind == "swap" and len(ids) >= 2:
            a, b = rng.choice(len(ids), size=2, replace=False)
            out.append((t, Disturbance("swap", (ids[int(a)], ids[int(b)]))))
        elif kind in ("move", "knock_off", "swap"):
            out.append((t, Disturbance("move" if kind == "swap" else kind, (ids[int(rng.integers(len(ids)))],))))
        elif kind == "open_gripper":
            out.append((t, Disturbance("open_gripper")))
        else:
            x = float(rng.uniform(*WORKSPACE_X))
            y = float(rng.uniform(*WORKSPACE_Y))
            out.append((t, Disturbance("push_obstacle", (x, y, OBSTACLE_Z))))
            out.append((t + float(rng.uniform(1.0, 4.0)), Disturbance("remove_obstacle")))
    return sorted(out, key=lambda td: td[0])


@dataclass
class ScenarioBuilder:
    """Small helper for tests and scenarios: ``ScenarioBuilder("pick").block("W1", "brown", "big", at=(.5, 0))``."""

    name: str
    objects: list[ObjectSpec] = field(default_factory=list)

    def add(
        self,
        object_id: str,
        shape: str,
        colour: str | None = None,
        size: str | None = "big",
        *,
        at: tuple[float, float] | None = None,
        on: str | None = None,
        yaw: float = 0.0,
    ) -> ScenarioBuilder:
        self.objects.append(ObjectSpec(object_id, Attributes(shape, colour, size), at=at, on=on, yaw=yaw))
        return self

    def block(self, object_id: str, colour: str, size: str = "big", **kw) -> ScenarioBuilder:  # noqa: ANN003
        return self.add(object_id, "block", colour, size, **kw)

    def build(self, description: str = "") -> Scenario:
        return Scenario(self.name, tuple(self.objects), description)
