"""Perception: the world's poses and contacts -> Table 2.2 states and the vision graph.

:func:`observe` reads one :class:`Observation` off the world (what the seed's MOPED / Kinect gives: each
object's attributes, position, orientation and extent, plus which bodies touch, plus the gripper's TCP and
finger readings). :func:`facts` turns it into :class:`~app.workcell.model.Fact` s by the rules below, a pure
function of the observation; :func:`vision_graph` wraps both as a :class:`~app.workcell.model.VisionGraph`.

Rules (Table 2.2), with the tolerances as named constants:

- ``On(a,b)``: a's bottom is within :data:`SUPPORT_GAP` of b's top and their footprints (bounding boxes in
  x-y) overlap by at least :data:`MIN_OVERLAP` both ways, so one block bridging two (the castle's green
  workpiece on the grey and the yellow) is On both. ``b`` may be the table. ``Under(b,a)`` is stated with
  every ``On(a,b)`` between workpieces (Table 2.2 lists both; they are the two directions of one DRM entry, ±2).
- ``In(a,b)``: b is a tray, a's centre is inside b's walls and a's bottom is below b's rim. ``Around(b,a)`` is
  stated with it (the ±3 DRM entry).
- ``InAir(a)``: a touches nothing but the robot and its bottom is more than :data:`AIR_CLEARANCE` above the
  table (held up by the gripper, or falling).
- ``Adjacent(a,b)``: two workpieces (not the table) with none of the above between them, either way round.
- ``In(a,gripper)``: both fingers touch a and the fingers are not fully closed.
- ``At(a,gripper)``: the TCP is within :data:`AT_XY_TOL` of a's centre in x-y and between a's bottom and top.
- ``Idle``: nothing in the gripper and the gripper at no object.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.workcell.model import GRIPPER, Attributes, Fact, ObjectNode, VisionGraph
from app.workcell.world import TABLE_ID, World

#: 1 cm: a resting block sits within ~2 mm of its support (contact penetration), a block tilted on an edge of
#: the one below by up to ~1 cm; more than that and it is not standing on it.
SUPPORT_GAP = 0.01
#: 5 mm of footprint overlap in x and in y: less and a block resting beside another only grazes its edge.
MIN_OVERLAP = 0.005
#: 1 cm above the table with no support but the robot: lifted (the controller lifts by 10 cm or more).
AIR_CLEARANCE = 0.01
#: 2 cm: the Panda's finger pads are 2 cm wide, so a TCP within 2 cm of the centre has the object between them.
AT_XY_TOL = 0.02
#: 2 mm: closest points this near count as touching (pybullet reports resting contacts within ~1 mm; a
#: teleported object is judged by geometry, not by the solver's manifold of the previous step).
TOUCH_DISTANCE = 0.002
#: Finger joint at most 2 mm from closed: the fingers have met (nothing between them).
FINGER_CLOSED = 0.002
#: Finger joint within 2 mm of its 4 cm stroke: open.
FINGER_OPEN = 0.038


@dataclass(frozen=True)
class ObjectState:
    id: str
    attributes: Attributes
    position: np.ndarray
    yaw: float
    lo: np.ndarray  # axis-aligned bounding box
    hi: np.ndarray

    @property
    def bottom(self) -> float:
        return float(self.lo[2])

    @property
    def top(self) -> float:
        return float(self.hi[2])


@dataclass(frozen=True)
class Observation:
    """One reading of the workcell: objects, touching pairs, gripper."""

    time: float
    objects: dict[str, ObjectState]
    touching: frozenset[frozenset[str]]  # pairs of ids (workpieces, table) in contact
    touching_robot: frozenset[str]  # ids the robot touches
    finger_contacts: tuple[frozenset[str], frozenset[str]]  # ids each finger touches
    fingers: tuple[float, float]  # joint positions, m from closed
    tcp: np.ndarray


def observe(world: World) -> Observation:
    """Read poses and contacts off the world (ground truth of the simulator, as a perfect camera sees it).

    Touching is geometric (closest points within :data:`TOUCH_DISTANCE`) for workpieces, the table and the
    robot's fingers; obstacles are not workpieces and appear in no state.
    """
    objects: dict[str, ObjectState] = {}
    for oid, obj in world.objects.items():
        (pos, orn) = world.pose(oid)
        lo, hi = world.aabb(oid)
        objects[oid] = ObjectState(oid, obj.attributes, np.asarray(pos, dtype=float), world.yaw(oid), lo, hi)
    engine = world.engine
    ids = list(world.objects)
    bodies = {oid: world.body_of(oid) for oid in ids}
    bodies_and_table = [*ids, TABLE_ID]
    touching: set[frozenset[str]] = set()
    for i, a in enumerate(ids):
        for b in bodies_and_table[i + 1 :]:
            if engine.closest_distance(bodies[a], world.body_of(b), TOUCH_DISTANCE) is not None:
                touching.add(frozenset((a, b)))
    arm = world.arm
    robot_touch: set[str] = set()
    per_finger: list[set[str]] = [set(), set()]
    for oid in bodies_and_table:
        body = world.body_of(oid)
        if engine.closest_distance(arm.body, body, TOUCH_DISTANCE) is None:
            continue
        robot_touch.add(oid)
        for k, link in enumerate(arm.FINGER_LINKS):
            if engine.closest_distance(arm.body, body, TOUCH_DISTANCE, link=link) is not None:
                per_finger[k].add(oid)
    f = arm.fingers()
    return Observation(
        time=world.time,
        objects=objects,
        touching=frozenset(touching),
        touching_robot=frozenset(robot_touch),
        finger_contacts=(frozenset(per_finger[0]), frozenset(per_finger[1])),
        fingers=(float(f[0]), float(f[1])),
        tcp=np.asarray(arm.tcp()[0], dtype=float),
    )


def _over(a: ObjectState, b_lo: np.ndarray, b_hi: np.ndarray) -> bool:
    """a's centre is inside the x-y rectangle (a tray's walls)."""
    x, y = a.position[0], a.position[1]
    return bool(b_lo[0] <= x <= b_hi[0] and b_lo[1] <= y <= b_hi[1])


def _overlap(a: ObjectState, b: ObjectState) -> bool:
    """The x-y footprints overlap by at least MIN_OVERLAP in both directions."""
    ox = min(a.hi[0], b.hi[0]) - max(a.lo[0], b.lo[0])
    oy = min(a.hi[1], b.hi[1]) - max(a.lo[1], b.lo[1])
    return bool(ox >= MIN_OVERLAP and oy >= MIN_OVERLAP)


def held(obs: Observation) -> frozenset[str]:
    """Objects In(a,gripper): touched by both fingers while the fingers are not closed."""
    if max(obs.fingers) <= FINGER_CLOSED:
        return frozenset()
    left, right = obs.finger_contacts
    return frozenset((left & right) - {TABLE_ID})


def at_gripper(obs: Observation, obj: ObjectState) -> bool:
    """At(a,gripper): the TCP is at the object's position (between its bottom and top, over its centre)."""
    dxy = float(np.hypot(*(obs.tcp[:2] - obj.position[:2])))
    return dxy <= AT_XY_TOL and obj.bottom - 0.005 <= obs.tcp[2] <= obj.top + 0.005


def facts(obs: Observation) -> frozenset[Fact]:
    """Table 2.2 states holding in the observation (rules in the module docstring)."""
    out: set[Fact] = set()
    objs = obs.objects
    related: set[frozenset[str]] = set()
    supported: set[str] = set()
    for a in objs.values():
        for b in objs.values():
            if a.id == b.id:
                continue
            if b.attributes.shape == "tray":
                inner_lo, inner_hi = b.lo, b.hi
                if _over(a, inner_lo, inner_hi) and a.bottom < b.top and a.bottom >= b.bottom - SUPPORT_GAP:
                    out.add(Fact("In", (a.id, b.id)))
                    out.add(Fact("Around", (b.id, a.id)))
                    related.add(frozenset((a.id, b.id)))
                    supported.add(a.id)
                continue
            if abs(a.bottom - b.top) <= SUPPORT_GAP and _overlap(a, b):
                out.add(Fact("On", (a.id, b.id)))
                out.add(Fact("Under", (b.id, a.id)))
                related.add(frozenset((a.id, b.id)))
                supported.add(a.id)
        # On the table: bottom at the table top (z = 0) within the support gap, and on nothing else (a block in a
        # tray is a floor's thickness above the table, well within the gap).
        if a.id not in supported and abs(a.bottom) <= SUPPORT_GAP:
            out.add(Fact("On", (a.id, TABLE_ID)))
    for a in objs.values():
        touches_non_robot = any(a.id in pair for pair in obs.touching)
        if not touches_non_robot and a.bottom > AIR_CLEARANCE:
            out.add(Fact("InAir", (a.id,)))
    ids = sorted(objs)
    for a in ids:
        for b in ids:
            if a != b and frozenset((a, b)) not in related:
                out.add(Fact("Adjacent", (a, b)))
    in_hand = held(obs)
    for a in in_hand:
        if a in objs:
            out.add(Fact("In", (a, GRIPPER)))
    at_any = False
    for a in objs.values():
        if at_gripper(obs, a):
            out.add(Fact("At", (a.id, GRIPPER)))
            at_any = True
    if not in_hand and not at_any:
        out.add(Fact("Idle"))
    return frozenset(out)


def vision_graph(world: World, obs: Observation | None = None) -> VisionGraph:
    """Objects with attributes and poses (the nodes) and the Table 2.2 states among them (the edges)."""
    obs = obs if obs is not None else observe(world)
    nodes = {
        oid: ObjectNode(
            oid,
            s.attributes,
            (float(s.position[0]), float(s.position[1]), float(s.position[2])),
            tuple(float(v) for v in (s.hi - s.lo) / 2.0),  # type: ignore[arg-type]
        )
        for oid, s in obs.objects.items()
    }
    return VisionGraph(nodes, facts(obs))


def perceive(world: World) -> frozenset[Fact]:
    """Shortcut: the Table 2.2 states of the world now."""
    return facts(observe(world))
