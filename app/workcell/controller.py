"""The discrete controller of section 2.4.2 driving the simulated Panda: Table 2.1's events under the supervisor.

The supervisor S = SupCon(G'_robot, spec1 ∥ spec2) (:func:`app.des.models.manipulation.supervisor`) runs in a
:class:`~app.des.runtime.SupervisorRuntime`. The controller

- executes a controllable event (``move(pose)``, ``open``, ``close``) only when the runtime enables it in its
  current state, then actuates the robot (IK motion to the pose; finger motors);
- produces the uncontrollable events from the simulator, never from a script:

  ``reach``          the TCP is within :data:`REACH_TOL` of the commanded pose and the arm has stopped;
  ``touched``        a finger is in contact with something;
  ``object_in``      both fingers touch the same object and it moves with the gripper (its pose in the hand
                     frame stays within :data:`HOLD_DRIFT` over :data:`OBJECT_IN_WINDOW` while the fingers
                     squeeze it);
  ``fully_closed``   the finger joints are closed (:data:`~app.workcell.perception.FINGER_CLOSED`);
  ``fully_open``     the finger joints are open (:data:`~app.workcell.perception.FINGER_OPEN`);
  ``exception``      the perceived state differs from the expected one: the target moved more than
                     :data:`TARGET_MOVED_TOL` during the approach, the arm touched something it should not
                     (an obstacle), the held object left the fingers, or a motion did not arrive in time.
                     The arm stops, and ``exception:stationary/<gripper>`` (the state the robot is now in,
                     with the gripper as perceived) is fired.

After an exception the operation replans from wherever it left the system: the DES part by the runtime's
:meth:`~app.des.runtime.SupervisorRuntime.plan` (shortest event path by backward search), the geometric part
by perceiving the world again. The task planner calls :meth:`Controller.pick` and :meth:`Controller.place_on`;
each returns an :class:`Outcome` with the DES events it executed.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Protocol

import numpy as np

from app.des.automaton import Automaton
from app.des.models.manipulation import exception_event, supervisor
from app.des.runtime import SupervisorRuntime
from app.errors import SketchbotInputError
from app.workcell.engine import quaternion_matrix
from app.workcell.model import GRIPPER, Fact
from app.workcell.perception import FINGER_CLOSED, FINGER_OPEN, facts, observe
from app.workcell.world import TABLE_ID, PandaArm, World

#: 5 mm: the Panda's fingers leave 1.5 cm of play around a 5 cm block, so 5 mm of TCP error still grasps it
#: centred enough for the lift; tighter costs settling time for nothing.
REACH_TOL = 0.005
#: rad/s: below this every arm joint is "stopped" (a moving arm turns its joints at ≥ 0.2 rad/s).
REACH_JOINT_SPEED = 0.05
#: m/s of the commanded TCP waypoint: about a third of the Panda's rated Cartesian speed, slow enough that
#: the position-controlled joints track the straight line within a few mm.
TCP_SPEED = 0.35
#: A motion that has not arrived this long after its waypoint did is stuck (pressed against something).
MOVE_GRACE = 1.5
#: 1.5 cm: the fingers nudge a block by a few mm when closing; a person moving it shifts it by centimetres.
TARGET_MOVED_TOL = 0.015
#: object_in: the object's position in the hand frame drifts at most 1.5 mm over 0.1 s while squeezed.
HOLD_DRIFT = 0.0015
OBJECT_IN_WINDOW = 0.1
#: The gripper takes ~0.3 s for its 4 cm stroke; more than this without a gripper event means it is jammed.
GRIPPER_TIMEOUT = 2.0
#: Transit height: this far above the tallest thing on the table (and below the held object), so that moves
#: between pre-grasp poses pass over every stack.
TRANSIT_CLEARANCE = 0.08
MIN_TRANSIT_Z = 0.20
#: The TCP stops this far above a placing height and the object drops the rest (no pressing a stack).
PLACE_DROP = 0.004
#: Grip a tall object (a bottle) this far below its top; short ones at their centre.
GRASP_DEPTH = 0.03
#: How far a finger reaches beyond the held object's side (pad thickness plus play).
FINGER_PAD = 0.012
#: The Panda's hand, seen from above: 10.5 cm either side of the TCP along the finger axis; the fingers are
#: 5 cm long below it.
HAND_HALF_LENGTH = 0.105
FINGER_LENGTH = 0.05
#: The hand's box (link 8) measured in pybullet: 3.5 cm either side of the TCP across the finger axis, its
#: bottom 3.5 cm above the TCP; a finger pad is 2.9 cm wide. A grasp keeps the hand 5 mm above a neighbour's top.
HAND_HALF_DEPTH = 0.035
HAND_BOTTOM = 0.035
FINGER_HALF_WIDTH = 0.0145
HAND_MARGIN = 0.005
#: A grasp raised to clear a neighbour still holds this much of the object between the pads.
MIN_GRIP = 0.012
#: Lowest TCP height: the finger tips reach ~7 mm below the TCP and must not scrape the table.
MIN_TCP_Z = 0.012
#: An obstacle counts as gone when its bounding box is this far from the straight TCP path it blocked
#: (half the width of the Panda's hand and forearm plus margin).
OBSTACLE_CLEARANCE = 0.15
#: How long the arm waits, stationary, for a blocking co-worker to leave before giving up.
BLOCKED_PATIENCE = 30.0
#: 5 cm: an arm forced to the stationary state by a touch backs off this far, up and away from what it touched.
BACK_OFF = 0.05
#: An object supports another when its top is within this of the other's bottom (and their footprints overlap).
SUPPORT_TOL = 0.01
#: Attempts per operation (each exception or missed grasp starts a new one from fresh perception).
MAX_ATTEMPTS = 5
#: 1 cm/s: slower than this an object is at rest (a settled block creeps at < 1 mm/s).
STILL_SPEED = 0.01
STILL_PATIENCE = 2.0
#: ... for 50 ms on end: an object just let go of is slow for a step or two before it falls.
STILL_WINDOW = 0.05
#: Seconds the world runs after a release before the result is perceived (a dropped block settles in ~0.1 s).
SETTLE_AFTER_RELEASE = 0.25

Vec3 = tuple[float, float, float]


@lru_cache(maxsize=1)
def robot_supervisor() -> Automaton:
    """The synthesised supervisor, built once per process (SupCon takes about a second)."""
    return supervisor()


@dataclass(frozen=True)
class TraceEvent:
    """One executed DES event: the supervisor state before and after, the simulated time, what it did."""

    event: str
    source: str
    target: str
    time: float
    detail: str = ""

    def __str__(self) -> str:
        d = f" {self.detail}" if self.detail else ""
        return f"{self.time:7.3f}s {self.source} --{self.event}{d}--> {self.target}"


@dataclass
class Outcome:
    """What an operation did: success or the reason it stopped, the DES events it executed, its exceptions."""

    operation: str
    success: bool
    reason: str
    events: list[TraceEvent] = field(default_factory=list)
    exceptions: list[str] = field(default_factory=list)
    sim_seconds: float = 0.0
    facts: frozenset[Fact] = frozenset()

    @property
    def event_names(self) -> list[str]:
        return [e.event for e in self.events]


class _Interrupted(Exception):  # noqa: N818 - control flow inside an operation, never escapes the controller
    def __init__(self, kind: str, detail: str, blocker: str | None = None, link: int | None = None) -> None:
        super().__init__(detail)
        self.kind = kind
        self.detail = detail
        self.blocker = blocker
        self.link = link  # the robot link that touched the blocker


@dataclass
class _Motion:
    start: np.ndarray
    goal: np.ndarray
    yaw: float
    t0: float
    duration: float
    #: A motion that is no straight TCP line (:meth:`Controller.follow`): drives the joints for s in [0, 1].
    drive: Callable[[float], None] | None = None


class SlipSensing(Protocol):
    """What the controller asks of a tactile slip monitor (:class:`app.workcell.tactile.SlipMonitor`)."""

    def after_step(self) -> None:
        """The world made a step: sample the pads if due, run the detector."""
        ...

    def slipping(self) -> bool:
        """The detector flags a slip not answered yet."""
        ...

    def regrasp(self) -> float:
        """Squeeze harder (the answer to a slip); returns the new grip force per finger, N."""
        ...


class Controller:
    """Executes pick / place operations on a :class:`World` through the supervisor's runtime."""

    def __init__(
        self,
        world: World,
        *,
        automaton: Automaton | None = None,
        on_event: Callable[[TraceEvent], None] | None = None,
        slip: SlipSensing | None = None,
        on_step: Callable[[], None] | None = None,
    ) -> None:
        """``slip``: the tactile pads' slip monitor; with it (and an automaton that has the ``slip`` event, e.g.
        :func:`app.des.models.manipulation.slip_supervisor`) a slip of the held object fires the uncontrollable
        ``slip`` and the controller answers with ``regrasp`` (a higher grip force) while the task goes on.
        ``on_step``: called after every physics step the controller makes (a disturbance acting over time)."""
        self.world = world
        self.slip = slip
        self._on_step = on_step
        self.arm: PandaArm = world.arm
        self.runtime = SupervisorRuntime(automaton if automaton is not None else robot_supervisor())
        self.trace: list[TraceEvent] = []
        self.holding: str | None = None
        self._on_event = on_event
        self._motion: _Motion | None = None
        self._home = np.asarray(self.arm.tcp()[0], dtype=float)
        self._last_reached = self._home.copy()

    # ================================================================== DES bookkeeping
    @property
    def arm_state(self) -> str:
        return self.runtime.state.split("|")[0]

    @property
    def gripper_state(self) -> str:
        return self.runtime.state.split("|")[1]

    def _fire(self, event: str, detail: str = "") -> None:
        source = self.runtime.state
        self.runtime.fire(event)  # raises EventRefused when ψ(x) does not contain it
        ev = TraceEvent(event, source, self.runtime.state, round(self.world.time, 6), detail)
        self.trace.append(ev)
        if self._on_event is not None:
            self._on_event(ev)

    def _require_enabled(self, event: str) -> None:
        if event not in self.runtime.enabled_controllable():
            en = ", ".join(sorted(self.runtime.enabled_controllable())) or "none"
            raise SketchbotInputError(
                f"the supervisor does not enable {event!r} in state {self.runtime.state!r} (enabled: {en})"
            )

    # ================================================================== sensing
    def _gripper_perceived(self) -> str:
        """The gripper's rest state as the sensors read it (for the state an exception throws the robot into)."""
        f = float(np.min(self.arm.fingers()))
        if self.holding is not None and self._holds(self.holding):
            return "grasped"
        if f >= FINGER_OPEN:
            return "open"
        if f <= FINGER_CLOSED:
            return "closed"
        return "opening" if self.arm.finger_target >= PandaArm.FINGER_OPEN else "closing"

    def _finger_touch(self) -> tuple[set[str], set[str]]:
        per: tuple[set[str], set[str]] = (set(), set())
        for c in self.world.engine.contacts(self.arm.body):
            if c.link_a in self.arm.FINGER_LINKS and c.b != self.arm.body:
                per[self.arm.FINGER_LINKS.index(c.link_a)].add(self.world.id_of(c.b) or f"body{c.b}")
        return per

    def _holds(self, object_id: str) -> bool:
        left, right = self._finger_touch()
        return object_id in left and object_id in right and float(np.min(self.arm.fingers())) > FINGER_CLOSED

    def _in_hand(self, object_id: str) -> np.ndarray:
        """The object's position in the TCP frame."""
        tcp, orn = self.arm.tcp()
        rot = np.asarray(quaternion_matrix(orn))
        return rot.T @ (self.world.position(object_id) - np.asarray(tcp))

    # ================================================================== the step loop
    def _advance(self) -> None:
        """One fixed step: the commanded waypoint moves along the straight TCP path, then physics steps."""
        m = self._motion
        if m is not None:
            s = min(1.0, (self.world.time - m.t0) / m.duration) if m.duration > 0 else 1.0
            s = s * s * (3.0 - 2.0 * s)  # smoothstep: zero speed at both ends, no jerk into the contact solver
            if m.drive is not None:
                m.drive(s)
            else:
                self.arm.command_tcp(tuple(m.start + s * (m.goal - m.start)), m.yaw)  # type: ignore[arg-type]
        self.world.step()
        if self.slip is not None:
            self.slip.after_step()
        if self._on_step is not None:
            self._on_step()

    def _answer_slip(self) -> None:
        """The pads say the held object slips: fire ``slip``, squeeze harder, fire ``regrasp`` (the supervisor
        enables nothing else in ``slipping``: specification 3)."""
        self._fire("slip", f"{self.holding} slips in the pads")
        force = self.slip.regrasp()  # type: ignore[union-attr]
        self._fire("regrasp", f"grip {force:.0f} N per finger")

    def _await(
        self,
        *,
        watch: dict[str, np.ndarray] | None = None,
        allowed: Iterable[str] = (),
        finger_allowed: Iterable[str] = (),
        timeout: float | None = None,
    ) -> str:
        """Step the world until the sensors produce an uncontrollable event enabled in the current state.

        ``watch``: object ids with the positions the current plan assumes (moved -> exception).
        ``allowed``: ids the robot may touch now (the target while grasping, the held object).
        ``finger_allowed``: ids only the fingers may touch now (like the table: the block the target stands on,
        which the open fingers graze when they reach down to the target's sides; the blocks a held object is
        put down on).
        Raises :class:`_Interrupted` on an exception (after stopping the arm and firing the exception event).
        """
        allowed_set = set(allowed) | ({self.holding} if self.holding else set())
        finger_ok = set(finger_allowed) | {TABLE_ID}
        dt = self.world.engine.time_step
        t_start = self.world.time
        grip_window: list[np.ndarray] = []
        grip_target: str | None = None
        while True:
            self._advance()
            arm_s, grip_s = self.arm_state, self.gripper_state
            # ---- exceptions first: a changed world invalidates whatever else the step says
            if watch:
                for oid, where in watch.items():
                    moved = float(np.linalg.norm(self.world.position(oid)[:2] - where[:2]))
                    if moved > TARGET_MOVED_TOL:
                        self._exception("moved", f"{oid} moved {moved * 100:.1f} cm from where the plan expects it")
            if arm_s == "moving":
                for link, other in self.world.robot_links_touching():
                    if other in allowed_set or (other in finger_ok and link in self.arm.FINGER_LINKS):
                        continue
                    self._exception("blocked", f"arm link {link} touched {other}", blocker=other, link=link)
            if self.holding is not None and grip_s == "grasped" and not self._holds(self.holding):
                self._exception("lost", f"{self.holding} left the fingers")
            if self.slip is not None and grip_s == "grasped" and self.slip.slipping() and self.runtime.can_fire("slip"):
                self._answer_slip()
            # ---- nominal events, only those the plant can take in this state
            if arm_s == "moving" and self._motion is not None:
                m = self._motion
                arrived_at = m.t0 + m.duration
                tcp = np.asarray(self.arm.tcp()[0])
                if (
                    self.world.time >= arrived_at
                    and (m.drive is not None or np.linalg.norm(tcp - m.goal) <= REACH_TOL)
                    and float(np.max(np.abs(self.arm.joint_speeds()))) < REACH_JOINT_SPEED
                ):
                    return "reach"
                if self.world.time > arrived_at + MOVE_GRACE:
                    self._exception("stuck", f"the TCP stopped {np.linalg.norm(tcp - m.goal) * 100:.1f} cm short")
            fingers = self.arm.fingers()
            if grip_s in ("closing", "touched"):
                if float(np.max(fingers)) <= FINGER_CLOSED:
                    return "fully_closed"
                left, right = self._finger_touch()
                if grip_s == "closing" and (left or right):
                    return "touched"
                if grip_s == "touched":
                    both = sorted((left & right) - {TABLE_ID})
                    if both:
                        if both[0] != grip_target:
                            grip_target, grip_window = both[0], []
                        grip_window.append(self._in_hand(both[0]))
                        n = max(2, round(OBJECT_IN_WINDOW / dt))
                        if len(grip_window) >= n:
                            recent = np.asarray(grip_window[-n:])
                            if float(np.max(np.linalg.norm(recent - recent[-1], axis=1))) <= HOLD_DRIFT:
                                self.holding = both[0]
                                return "object_in"
                    else:
                        grip_window = []
            if grip_s == "opening" and float(np.min(fingers)) >= FINGER_OPEN:
                return "fully_open"
            if grip_s in ("closing", "touched", "opening") and self.world.time - t_start > GRIPPER_TIMEOUT:
                self._exception("jammed", "the gripper did not finish its stroke")
            if timeout is not None and self.world.time - t_start > timeout:
                self._exception("timeout", "no event within the time allowed")

    def _exception(self, kind: str, detail: str, blocker: str | None = None, link: int | None = None) -> None:
        """Stop the arm, fire ``exception:stationary/<perceived gripper>`` and interrupt the operation."""
        self._motion = None
        self.arm.hold()
        if kind == "lost":
            self.holding = None
        grip = self._gripper_perceived()
        if grip != "grasped" and self.holding is not None and not self._holds(self.holding):
            self.holding = None
        event = exception_event("stationary", grip)
        if self.runtime.can_fire(event):
            self._fire(event, f"[{kind}] {detail}")
        raise _Interrupted(kind, detail, blocker, link)

    def _sync(self) -> None:
        """At the start of an attempt: if the supervisor believes the gripper holds something the sensors say
        it does not (taken out of the hand while the arm waited), the perceived state differs from the expected
        one: fire the exception into the state the robot is really in."""
        if self.gripper_state == "grasped" and (self.holding is None or not self._holds(self.holding)):
            self.holding = None
            grip = self._gripper_perceived()
            event = exception_event("stationary", grip)
            if self.runtime.can_fire(event):
                self._fire(event, "[lost] the gripper holds nothing")
            self._settle_gripper()

    # ================================================================== primitive events
    def _move(
        self,
        goal: Iterable[float],
        yaw: float,
        *,
        watch: dict[str, np.ndarray] | None = None,
        allowed: Iterable[str] = (),
        finger_allowed: Iterable[str] = (),
        label: str = "",
    ) -> None:
        """``move(pose)`` then wait for ``reach``."""
        self._require_enabled("move")
        start = np.asarray(self.arm.tcp()[0], dtype=float)
        goal_a = np.asarray(list(goal), dtype=float)
        goal_a[2] = max(goal_a[2], MIN_TCP_Z)
        duration = float(np.linalg.norm(goal_a - start)) / TCP_SPEED
        self._motion = _Motion(start, goal_a, yaw, self.world.time, duration)
        pose = f"({goal_a[0]:.3f}, {goal_a[1]:.3f}, {goal_a[2]:.3f}, yaw {np.degrees(yaw):.0f}°)"
        self._fire("move", f"{pose} {label}".strip())
        event = self._await(watch=watch, allowed=allowed, finger_allowed=finger_allowed)
        self._motion = None
        self._fire(event)
        self._last_reached = np.asarray(self.arm.tcp()[0], dtype=float)

    def follow(self, drive: Callable[[float], None], duration: float, label: str = "") -> None:
        """``move`` along any path, then ``reach``: ``drive(s)`` commands the joints for s from 0 to 1 (smoothstep
        over ``duration`` seconds); reach when the time is up and the joints have stopped. For motions the straight
        TCP line of :meth:`_move` cannot make (Fig. 5.11: turning the wrist, the arm about its base, the gripper
        to horizontal). Exceptions as for any motion (the held object may touch only the fingers)."""
        self._require_enabled("move")
        tcp = np.asarray(self.arm.tcp()[0], dtype=float)
        self._motion = _Motion(tcp, tcp, 0.0, self.world.time, float(duration), drive)
        self._fire("move", label)
        event = self._await()
        self._motion = None
        self._fire(event)
        self._last_reached = np.asarray(self.arm.tcp()[0], dtype=float)

    def _gripper(
        self, command: str, *, to: str, allowed: Iterable[str] = (), finger_allowed: Iterable[str] = ()
    ) -> None:
        """``open`` / ``close`` then the uncontrollable gripper events, following the runtime's plan to ``to``.

        The plan is the shortest event path (backward search) from the current state to ``reached|<to>`` or
        ``stationary|<to>``; an observed event other than the planned one is fired as it happened and the
        remaining path replanned (e.g. ``fully_closed`` instead of ``touched``: nothing was between the fingers).
        """
        self._require_enabled(command)
        self.arm.command_fingers(PandaArm.FINGER_OPEN if command == "open" else 0.0)
        if command == "open":
            self.holding = None
        self._fire(command)
        targets = {f"{self.arm_state}|{to}"}
        while self.runtime.state not in targets:
            plan = self.runtime.plan(to=targets)
            if self.runtime.automaton.controllable[self.runtime.automaton.event_id(plan[0])]:
                return  # the gripper came to rest elsewhere (closed on nothing): the caller decides
            self._fire(self._await(allowed=allowed, finger_allowed=finger_allowed))

    # ================================================================== helpers over the world
    def _transit_z(self, exclude: Iterable[str] = ()) -> float:
        skip = set(exclude) | ({self.holding} if self.holding else set())
        tops = [self.world.top_z(o) for o in self.world.objects if o not in skip]
        hang = 0.0
        if self.holding is not None:
            hang = float(self.arm.tcp()[0][2] - self.world.bottom_z(self.holding))
        return max(MIN_TRANSIT_Z, max(tops, default=0.0) + TRANSIT_CLEARANCE + hang)

    def _grasp_yaw(self, object_id: str) -> float:
        """Blocks: the object's yaw folded into ±45° (a cube's faces repeat every 90°). Upright cylinders: 0 (any
        yaw grips them). A cylinder lying on its side: the fingers close across its axis."""
        kind = self.world.objects[object_id].geometry.kind
        if kind == "cylinder":
            axis = quaternion_matrix(self.world.pose(object_id)[1])[:, 2]
            if abs(axis[2]) > 0.7:  # within 45° of upright
                return 0.0
            yaw = float(np.arctan2(axis[1], axis[0]))
            return float((yaw + np.pi / 2) % np.pi - np.pi / 2)
        if kind != "box":
            return 0.0
        # A block that tumbled has another face up: take the yaw of a horizontal edge, not of the body's z axis.
        rot = quaternion_matrix(self.world.pose(object_id)[1])
        up = int(np.argmax(np.abs(rot[2, :])))
        edge = rot[:, (up + 1) % 3]
        y = float(np.arctan2(edge[1], edge[0]))
        return float((y + np.pi / 4) % (np.pi / 2) - np.pi / 4)

    def _wait_still(self, object_ids: Iterable[str]) -> None:
        """Perceive only a world at rest: wait (up to :data:`STILL_PATIENCE`) until the objects stop moving
        (a dropped block bouncing, a knocked cylinder rolling)."""
        bodies = [self.world.body_of(o) for o in object_ids]
        t0 = self.world.time
        still_steps = 0
        need = max(2, round(STILL_WINDOW / self.world.engine.time_step))
        while self.world.time - t0 < STILL_PATIENCE:
            speeds = [float(np.linalg.norm(self.world.engine.velocity(b)[0])) for b in bodies]
            still_steps = still_steps + 1 if max(speeds, default=0.0) < STILL_SPEED else 0
            if still_steps >= need:
                return
            self._advance()

    def _place_yaw(self, held: str, target_id: str, point: np.ndarray) -> float:
        """The wrist yaw for placing at ``point``: the target's faces, or a quarter turn from them (see
        :meth:`_clear_yaw`). The held block turns with the wrist; a cube is the same after a quarter turn, and
        a cylinder after any."""
        base = self._grasp_yaw(target_id) if self.world.objects[target_id].geometry.kind == "box" else 0.0
        reach = self.world.objects[held].geometry.half_extents[0] + FINGER_PAD
        held_height = self.world.top_z(held) - self.world.bottom_z(held)
        return self._clear_yaw(base, point, (held, target_id), reach, self.world.top_z(target_id) + held_height)

    def _pick_yaw(self, object_id: str, *, turn: bool = False) -> float:
        """The wrist yaw for grasping: the object's faces (a lying cylinder: across its axis, no alternative), or
        a quarter turn when the open fingers would come down on a neighbour. ``turn``: the other of the two (the
        fingers at the chosen one touched a neighbour: the boxes seen from above misjudged the clearance)."""
        base = self._grasp_yaw(object_id)
        obj = self.world.objects[object_id]
        if obj.geometry.kind == "cylinder" and base != 0.0:
            return base
        point = self.world.position(object_id)[:2]
        low = self.world.top_z(object_id)
        best = self._clear_yaw(base, point, (object_id,), PandaArm.FINGER_OPEN + 0.01, low)
        if not turn:
            return best
        other = base + np.pi / 2 if base <= 0 else base - np.pi / 2
        return other if abs(best - base) < 1e-9 else base

    def _clear_yaw(self, base: float, point: np.ndarray, exclude: Iterable[str], reach: float, low: float) -> float:
        """``base`` or ``base ± 90°``, whichever keeps the hand farther from the objects within 15 cm of ``point``.

        Seen from above, the fingers are a segment of half-length ``reach`` through the point along the closing
        direction; the Panda's hand above them is a longer one (:data:`HAND_HALF_LENGTH`), which only neighbours
        standing taller than ``low`` (the height the hand's fingers come down to) plus the fingers' length can
        hit. The clearance of a yaw is the smallest distance from those segments to a neighbour's side.
        """
        skip = set(exclude)
        neighbours = []
        for o in self.world.objects:
            c = self.world.position(o)[:2]
            if o in skip or np.linalg.norm(c - point) > 0.15:
                continue
            lo, hi = self.world.aabb(o)
            radius = float(max(hi[0] - lo[0], hi[1] - lo[1]) / 2.0)
            tall = hi[2] > low + FINGER_LENGTH
            neighbours.append((c, radius, HAND_HALF_LENGTH if tall else reach))
        if not neighbours:
            return base
        best, best_gap = base, -np.inf
        for yaw in (base, base + np.pi / 2 if base <= 0 else base - np.pi / 2):
            axis = np.array([-np.sin(yaw), np.cos(yaw)])  # the direction the fingers close along
            gap = np.inf
            for c, radius, half in neighbours:
                along = float(np.clip(np.dot(c - point, axis), -half, half))
                gap = min(gap, float(np.linalg.norm(c - (point + along * axis))) - radius)
            if gap > best_gap + 1e-9:
                best, best_gap = float(yaw), gap
        return best

    def _occupant(self, held: str, target_id: str, point: np.ndarray) -> str | None:
        """An object already standing on the target's top where the held one would go (their footprints overlap)."""
        g = self.world.objects[held].geometry.half_extents
        lo = point - np.array(g[:2])
        hi = point + np.array(g[:2])
        top = self.world.top_z(target_id)
        for oid in self.world.objects:
            if oid in (held, target_id):
                continue
            olo, ohi = self.world.aabb(oid)
            if ohi[2] <= top + 0.005 or olo[2] > top + 0.05:
                continue  # below the target's top, or well above it (not standing on it)
            if min(hi[0], ohi[0]) - max(lo[0], olo[0]) > 0.003 and min(hi[1], ohi[1]) - max(lo[1], olo[1]) > 0.003:
                return oid
        return None

    def _supports(self, lo: np.ndarray, hi: np.ndarray, bottom: float, exclude: Iterable[str]) -> set[str]:
        """The objects whose top is within :data:`SUPPORT_TOL` of ``bottom`` and whose footprint overlaps the
        footprint ``lo``-``hi`` (x-y): what a thing there stands (or will stand) on."""
        skip = set(exclude)
        out: set[str] = set()
        for oid in self.world.objects:
            if oid in skip:
                continue
            olo, ohi = self.world.aabb(oid)
            if abs(float(ohi[2]) - bottom) > SUPPORT_TOL:
                continue
            if min(hi[0], ohi[0]) - max(lo[0], olo[0]) > 0.003 and min(hi[1], ohi[1]) - max(lo[1], olo[1]) > 0.003:
                out.add(oid)
        return out

    def _support_of(self, object_id: str) -> set[str]:
        """What ``object_id`` stands on now (perceived from the boxes)."""
        lo, hi = self.world.aabb(object_id)
        return self._supports(np.asarray(lo), np.asarray(hi), float(lo[2]), (object_id,))

    def _back_off_goal(self, it: _Interrupted) -> np.ndarray:
        """Where to back off to after a touch: :data:`BACK_OFF` away from the touched body, never down.

        Away is from the nearest point of the body's box to the touching link. A workpiece or the table lies
        below the hand, so the way off it is up (plus a little away); an obstacle can stand anywhere, so the
        hand moves straight away from it, but not down (towards the stacks)."""
        tcp = np.asarray(self.arm.tcp()[0], dtype=float)
        up = np.array([0.0, 0.0, 1.0])
        body = None
        if it.blocker is not None:
            if it.blocker in self.world.obstacles:
                body = self.world.obstacles[it.blocker]
            elif it.blocker in self.world.objects:
                body = self.world.body_of(it.blocker)
        if body is None or it.link is None:
            return tcp + BACK_OFF * up
        lo, hi = (np.asarray(v, dtype=float) for v in self.world.engine.aabb(body))
        link = np.asarray(self.world.engine.link_pose(self.arm.body, it.link)[0], dtype=float)
        away = link - np.clip(link, lo, hi)
        if float(np.linalg.norm(away)) < 1e-6:
            away = link - (lo + hi) / 2.0
        away = away / max(float(np.linalg.norm(away)), 1e-9)
        if it.blocker in self.world.obstacles:
            away[2] = max(away[2], 0.0)
            if float(np.linalg.norm(away)) < 1e-6:
                away = up
        else:
            away = 0.5 * np.array([away[0], away[1], 0.0]) + up
        away = away / float(np.linalg.norm(away))
        goal = tcp + BACK_OFF * away
        goal[2] = max(goal[2], tcp[2])
        return goal

    def _grasp_point(self, object_id: str, yaw: float) -> np.ndarray:
        """The TCP's grasp pose: the object's centre (a tall one: :data:`GRASP_DEPTH` below its top), moved
        clear of the neighbours the hand above the fingers would come down on.

        A neighbour standing taller than the hand's bottom, inside the hand's footprint (seen from above, a
        rectangle :data:`HAND_HALF_LENGTH` along the finger axis by :data:`HAND_HALF_DEPTH` across it), is met
        first by a shift across the finger axis, away from it (the pads stay on the object's faces), then by a
        higher grasp (at least :data:`MIN_GRIP` of the object still between the pads)."""
        p = self.world.position(object_id)
        top = self.world.top_z(object_id)
        grasp = np.array([p[0], p[1], max(p[2], top - GRASP_DEPTH)])
        obj = self.world.objects[object_id]
        if obj.geometry.kind != "box":
            return grasp
        axis = np.array([-np.sin(yaw), np.cos(yaw)])
        across = np.array([np.cos(yaw), np.sin(yaw)])
        skip = {object_id} | self._support_of(object_id)
        near: list[tuple[float, float, float]] = []  # (across offset, radius, top) of neighbours under the hand
        for o in self.world.objects:
            if o in skip:
                continue
            lo, hi = self.world.aabb(o)
            c = (np.asarray(lo[:2]) + np.asarray(hi[:2])) / 2.0 - grasp[:2]
            radius = float(max(hi[0] - lo[0], hi[1] - lo[1]) / 2.0)
            if abs(float(np.dot(c, axis))) > HAND_HALF_LENGTH + radius or float(hi[2]) <= grasp[2] + HAND_BOTTOM:
                continue
            if abs(float(np.dot(c, across))) - radius < HAND_HALF_DEPTH + HAND_MARGIN:
                near.append((float(np.dot(c, across)), radius, float(hi[2])))
        if not near:
            return grasp
        room = max(0.0, float(obj.geometry.half_extents[0]) - FINGER_HALF_WIDTH - 0.002)
        closest = min(near, key=lambda n: abs(n[0]) - n[1])
        need = HAND_HALF_DEPTH + HAND_MARGIN - (abs(closest[0]) - closest[1])
        shift = -np.sign(closest[0] if closest[0] != 0 else 1.0) * min(room, need)
        grasp[:2] += shift * across
        still = [t for d, r, t in near if abs(d - shift) - r < HAND_HALF_DEPTH + HAND_MARGIN]
        if still:
            grasp[2] = min(max(grasp[2], max(still) + HAND_MARGIN - HAND_BOTTOM), max(grasp[2], top - MIN_GRIP))
        return grasp

    def _begin(self) -> tuple[int, float]:
        return len(self.trace), self.world.time

    def _outcome(self, op: str, start: tuple[int, float], ok: bool, reason: str, exc: list[str]) -> Outcome:
        i, t0 = start
        return Outcome(op, ok, reason, self.trace[i:], exc, self.world.time - t0, facts(observe(self.world)))

    def _recover(self, interruption: _Interrupted, goal: np.ndarray | None) -> str | None:
        """After an exception: let the gripper finish (the runtime's plan), back off and wait out an obstacle.

        Returns a reason to give up, or None to replan.
        """
        self._settle_gripper()
        if interruption.kind != "blocked":
            return None
        # Forced back to the stationary state: back off up and away from what was touched, then wait. Whatever
        # the arm touches when it starts backing off is what the back-off moves away from: touching it on the
        # way is not a new obstacle; a body the arm has not touched yet is.
        retreat = self._back_off_goal(interruption)
        for _ in range(3):
            allowed = self._touching() | ({interruption.blocker} if interruption.blocker else set())
            try:
                self._move(retreat, self.arm.tcp_yaw(), allowed=allowed, label="(back off)")
                break
            except _Interrupted as again:  # something else happened on the way back (a drop, a push)
                self._settle_gripper()
                if again.kind != "blocked":
                    return None
                interruption = again
                retreat = self._back_off_goal(again)
        else:
            return "could not back off"
        if goal is None:
            return None
        t0 = self.world.time
        while not self._path_clear(interruption.blocker, retreat, goal):
            if self.world.time - t0 > BLOCKED_PATIENCE:
                return f"blocked by {interruption.blocker} for {BLOCKED_PATIENCE:.0f} s"
            self.world.step()
        return None

    def _settle_gripper(self) -> None:
        """Follow the runtime's plan while it consists of uncontrollable events (a gripper still in transit)."""
        for _ in range(4):  # each try ends in a gripper event or, after GRIPPER_TIMEOUT, a jam
            if self.gripper_state not in ("closing", "touched", "opening"):
                return
            plan = self.runtime.plan()
            g = self.runtime.automaton
            if not plan or g.controllable[g.event_id(plan[0])]:
                return
            try:
                self._fire(self._await())
            except _Interrupted:
                continue

    def _ready(self) -> str | None:
        """Start of an attempt: the supervisor's state agrees with the sensors and the gripper is at rest."""
        self._sync()
        self._settle_gripper()
        if self.gripper_state in ("closing", "touched", "opening"):
            return f"the gripper is stuck {self.gripper_state}"
        return None

    def _path_clear(self, blocker: str | None, a: np.ndarray, b: np.ndarray) -> bool:
        """The blocking obstacle is gone or away from the straight TCP path a -> b (a workpiece or the table
        that the arm touched is not waited for: the next attempt plans around its new position)."""
        if blocker is None or blocker not in self.world.obstacles:
            return True
        lo, hi = self.world.engine.aabb(self.world.obstacles[blocker])
        lo_a, hi_a = np.asarray(lo), np.asarray(hi)
        for s in np.linspace(0.0, 1.0, 21):
            p = a + s * (b - a)
            if float(np.linalg.norm(p - np.clip(p, lo_a, hi_a))) < OBSTACLE_CLEARANCE:
                return False
        return True

    # ================================================================== operations
    def pick(self, object_id: str) -> Outcome:
        """Grasp ``object_id`` and lift it: success is In(object,gripper) ∧ At(object,gripper) perceived.

        Pre-grasp above the object at transit height, descend to the grasp point, close, lift. An exception (the
        object moved, the arm blocked, the grasp lost) stops the arm; the attempt restarts from fresh perception.
        """
        op = f"pick({object_id})"
        self.world.body_of(object_id)
        if object_id == TABLE_ID or self.world.objects[object_id].attributes.shape == "tray":
            raise SketchbotInputError(f"the gripper cannot pick up {object_id}")
        if self.holding is not None and self.holding != object_id:
            raise SketchbotInputError(f"cannot pick {object_id}: the gripper holds {self.holding}")
        start = self._begin()
        exceptions: list[str] = []
        stuck_at: list[np.ndarray] = []
        turn = False  # the other of the two grasp yaws, after the fingers came down on a neighbour
        for _ in range(MAX_ATTEMPTS):
            goal = None
            descending = False
            try:
                stuck = self._ready()
                if stuck is not None:
                    return self._outcome(op, start, False, stuck, exceptions)
                if self.holding == object_id and self._holds(object_id):
                    return self._finish_pick(op, start, exceptions)
                if self.gripper_state != "open":
                    self._gripper("open", to="open")
                self._wait_still([object_id])
                where = self.world.position(object_id)
                yaw = self._pick_yaw(object_id, turn=turn)
                grasp = self._grasp_point(object_id, yaw)
                support = self._support_of(object_id)  # the open fingers may graze it, reaching down the sides
                above = np.array([grasp[0], grasp[1], self._transit_z()])
                goal = above
                watch = {object_id: where}
                self._move(above, yaw, watch=watch, label=f"above {object_id}")
                goal = grasp
                descending = True
                self._move(
                    grasp, yaw, watch=watch, allowed={object_id}, finger_allowed=support, label=f"grasp {object_id}"
                )
                descending = False
                self._gripper("close", to="grasped", allowed={object_id}, finger_allowed=support)
                if self.gripper_state != "grasped":
                    exceptions.append(f"missed the grasp of {object_id} ({self.gripper_state})")
                    self._gripper("open", to="open")
                    continue
                lift = np.array([grasp[0], grasp[1], self._transit_z()])
                goal = lift
                self._move(lift, yaw, finger_allowed=support, label=f"lift {object_id}")
                return self._finish_pick(op, start, exceptions)
            except _Interrupted as it:
                exceptions.append(f"[{it.kind}] {it.detail}")
                if descending and it.kind == "blocked" and it.link in self.arm.FINGER_LINKS:
                    turn = not turn  # the fingers at this yaw meet a neighbour: come down at the other one
                why = self._recover(it, goal) or self._unreachable(it, goal, stuck_at)
                if why is not None:
                    return self._outcome(op, start, False, why, exceptions)
        return self._outcome(op, start, False, f"gave up after {MAX_ATTEMPTS} attempts", exceptions)

    def _unreachable(self, it: _Interrupted, goal: np.ndarray | None, stuck_at: list[np.ndarray]) -> str | None:
        """A motion stuck twice short of the same goal (within 1 cm) meets no obstacle: the pose is out of reach."""
        if it.kind != "stuck" or goal is None:
            return None
        if any(np.linalg.norm(goal - g) < 0.01 for g in stuck_at):
            return f"out of reach: the TCP cannot get to ({goal[0]:.3f}, {goal[1]:.3f}, {goal[2]:.3f})"
        stuck_at.append(goal.copy())
        return None

    def _finish_pick(self, op: str, start: tuple[int, float], exceptions: list[str]) -> Outcome:
        out = self._outcome(op, start, True, "", exceptions)
        oid = op[5:-1]
        want = {Fact("In", (oid, GRIPPER)), Fact("At", (oid, GRIPPER))}
        if not want <= out.facts:
            out.success = False
            out.reason = f"perception does not confirm {' ∧ '.join(sorted(map(str, want - out.facts)))}"
        return out

    def place_on(self, target: str | tuple[float, float], offset: tuple[float, float] = (0.0, 0.0)) -> Outcome:
        """Put the held object on ``target`` (an object id, or a table position (x, y)); success is On(held, target).

        ``offset`` (metres, world x-y) shifts the placing point from the target's centre: two small blocks side
        by side on one big one (the castle's grey and yellow on the red) go at offsets (0, ∓0.02).

        Above the target at transit height, descend until the held object is :data:`PLACE_DROP` above the
        target's top, open, retreat up. The target moving during the approach raises an exception and a new
        approach; the held object leaving the fingers ends the operation (the caller picks it up again).
        """
        if self.holding is None:
            raise SketchbotInputError("place_on: the gripper holds nothing")
        held = self.holding
        on_table = not isinstance(target, str) or target == TABLE_ID
        if isinstance(target, str):
            self.world.body_of(target)
            if target == held:
                raise SketchbotInputError(f"cannot place {held} on itself")
        target_id = TABLE_ID if on_table else str(target)
        op = f"place_on({held},{target if isinstance(target, str) else f'table@{target[0]:.3f},{target[1]:.3f}'})"
        start = self._begin()
        exceptions: list[str] = []
        stuck_at: list[np.ndarray] = []
        for _ in range(MAX_ATTEMPTS):
            goal = None
            try:
                stuck = self._ready()
                if stuck is not None:
                    return self._outcome(op, start, False, stuck, exceptions)
                if self.holding is None:
                    return self._outcome(op, start, False, f"{held} is no longer in the gripper", exceptions)
                if not on_table:
                    self._wait_still([target_id])
                if on_table:
                    xy = np.asarray(target if not isinstance(target, str) else self.world.free_spot(exclude=(held,)))
                    top, yaw, watch = 0.0, self.arm.tcp_yaw(), None
                else:
                    where = self.world.position(target_id)
                    xy, top = where[:2], self.world.top_z(target_id)
                    watch = {target_id: where}
                    yaw = self._place_yaw(held, target_id, xy + np.asarray(offset, dtype=float))
                if not on_table:
                    blocker = self._occupant(held, target_id, xy + np.asarray(offset, dtype=float))
                    if blocker is not None:
                        return self._outcome(
                            op, start, False, f"{target_id} is occupied by {blocker} where {held} should go", exceptions
                        )
                tcp = np.asarray(self.arm.tcp()[0])
                held_offset = self.world.position(held) - tcp  # held object relative to the TCP (world frame)
                hang = float(tcp[2] - self.world.bottom_z(held))
                place_xy = xy + np.asarray(offset, dtype=float) - held_offset[:2]
                # What the held object will stand on (the target, and a second block level with it under a
                # bridge): the fingers around the held object may graze those, as they graze the table.
                support: set[str] = set()
                if not on_table:
                    g = np.asarray(self.world.objects[held].geometry.half_extents[:2], dtype=float)
                    point = xy + np.asarray(offset, dtype=float)
                    support = self._supports(point - g, point + g, top, (held,)) | {target_id}
                above = np.array([place_xy[0], place_xy[1], self._transit_z()])
                goal = above
                self._move(above, yaw, watch=watch, label=f"above {target_id}")
                down = np.array([place_xy[0], place_xy[1], top + hang + PLACE_DROP])
                goal = down
                self._move(
                    down, yaw, watch=watch, allowed={target_id}, finger_allowed=support, label=f"place on {target_id}"
                )
                self._gripper("open", to="open", allowed={held, target_id}, finger_allowed=support)
                for _ in range(round(SETTLE_AFTER_RELEASE / self.world.engine.time_step)):
                    self._advance()
                retreat = np.array([down[0], down[1], self._transit_z()])
                goal = retreat
                self._move(retreat, yaw, allowed={held, target_id}, finger_allowed=support, label="retreat")
                out = self._outcome(op, start, True, "", exceptions)
                # put down on a tray is put in it: perception states In(x,tray) (Table 2.2), not On
                into = target_id in self.world.objects and self.world.objects[target_id].attributes.shape == "tray"
                want = Fact("In" if into else "On", (held, target_id))
                if want not in out.facts:
                    out.success = False
                    out.reason = f"perception does not confirm {want}"
                return out
            except _Interrupted as it:
                exceptions.append(f"[{it.kind}] {it.detail}")
                why = self._recover(it, goal) or self._unreachable(it, goal, stuck_at)
                if why is not None:
                    return self._outcome(op, start, False, why, exceptions)
                if self.holding == held and self._holds(held):
                    continue  # slipped but still squeezed (object_in again): a new approach from where it hangs now
                if self.holding is None and self.gripper_state != "open":
                    try:  # let go of whatever dangles: the caller picks it up again
                        self._gripper("open", to="open")
                    except _Interrupted as again:
                        exceptions.append(f"[{again.kind}] {again.detail}")
                if self.holding is None:
                    return self._outcome(op, start, False, f"{held} is no longer in the gripper", exceptions)
        return self._outcome(op, start, False, f"gave up after {MAX_ATTEMPTS} attempts", exceptions)

    def home(self) -> Outcome:
        """Move back to the start pose (TCP above the workspace) with whatever the gripper holds."""
        start = self._begin()
        try:
            self._move(self._home, 0.0, label="home")
        except _Interrupted as it:
            self._recover(it, self._home)
            return self._outcome("home", start, False, it.detail, [f"[{it.kind}] {it.detail}"])
        return self._outcome("home", start, True, "", [])

    # ================================================================== primitive skills (chapter 3)
    # The knowledge base's pre-programmed skills (Fig. 3.3, left): one motion or one gripper stroke each, under
    # the supervisor like every operation, for a person who teaches step by step. Unlike pick and place_on they
    # do not retry after an exception: the arm stops and backs off, and the person says what to do next.
    def _primitive(self, op: str, body: Callable[[], str | None]) -> Outcome:
        start = self._begin()
        stuck = self._ready()
        if stuck is not None:
            return self._outcome(op, start, False, stuck, [])
        try:
            why = body()
        except _Interrupted as it:
            self._recover(it, None)
            return self._outcome(op, start, False, f"[{it.kind}] {it.detail}", [f"[{it.kind}] {it.detail}"])
        return self._outcome(op, start, why is None, why or "", [])

    def _touching(self) -> set[str]:
        """What the robot touches now: leaving it (the fingers around an object, a held object on its support)
        is no exception."""
        return {other for _, other in self.world.robot_links_touching()}

    def _rise(self) -> None:
        """Up to transit height where the TCP is, when below it (before any sideways motion)."""
        tcp = np.asarray(self.arm.tcp()[0], dtype=float)
        z = self._transit_z()
        if tcp[2] < z - REACH_TOL:
            near = self._touching()
            self._move([tcp[0], tcp[1], z], self.arm.tcp_yaw(), allowed=near, finger_allowed=near, label="up")

    def move_to(self, object_id: str) -> Outcome:
        """``move to <object>``: with the gripper empty, the grasp pose at it, fingers open around it
        (At(x,gripper)); holding something, above it at transit height (where the held object would go down)."""
        self.world.body_of(object_id)
        if object_id == TABLE_ID:
            raise SketchbotInputError("move to where on the table? Name an object, or a point such as (0.45, 0.10)")
        if object_id == self.holding:
            raise SketchbotInputError(f"the gripper holds {object_id}: it is there already")

        def body() -> str | None:
            self._rise()
            if self.holding is not None:
                tcp = np.asarray(self.arm.tcp()[0], dtype=float)
                hang = self.world.position(self.holding)[:2] - tcp[:2]
                xy = self.world.position(object_id)[:2] - hang
                self._move([xy[0], xy[1], self._transit_z()], self.arm.tcp_yaw(), label=f"above {object_id}")
                return None
            if self.gripper_state != "open":
                self._gripper("open", to="open")
            self._wait_still([object_id])
            watch = {object_id: self.world.position(object_id)}
            yaw = self._pick_yaw(object_id)
            grasp = self._grasp_point(object_id, yaw)
            support = self._support_of(object_id)
            self._move([grasp[0], grasp[1], self._transit_z()], yaw, watch=watch, label=f"above {object_id}")
            self._move(grasp, yaw, watch=watch, allowed={object_id}, finger_allowed=support, label=f"at {object_id}")
            return None

        return self._primitive(f"move_to({object_id})", body)

    def move_to_point(self, x: float, y: float) -> Outcome:
        """``move to (x, y)``: above that point of the table at transit height, with whatever the gripper holds."""

        def body() -> str | None:
            self._rise()
            self._move([x, y, self._transit_z()], self.arm.tcp_yaw(), label=f"above ({x:.3f}, {y:.3f})")
            return None

        return self._primitive(f"move_to({x:.3f},{y:.3f})", body)

    def retract(self) -> Outcome:
        """``retract`` / ``go home``: up, then back to the start pose, with whatever the gripper holds."""

        def body() -> str | None:
            self._rise()
            self._move(self._home, self.arm.tcp_yaw(), label="home")
            return None

        return self._primitive("retract", body)

    def close_gripper(self) -> Outcome:
        """``close the gripper``: until an object between the fingers is grasped (In(x,gripper)), or until they
        meet when there is none."""

        def body() -> str | None:
            between = sorted(f.args[0] for f in facts(observe(self.world)) if f.predicate == "At")
            support = set().union(*(self._support_of(o) for o in between)) if between else set()
            self._gripper("close", to="grasped", allowed=set(between), finger_allowed=support)
            if self.gripper_state == "grasped" or not between:
                return None
            return f"the fingers closed without grasping {between[0]} ({self.gripper_state})"

        return self._primitive("close", body)

    def open_gripper(self) -> Outcome:
        """``open the gripper``: let go of what it holds (it falls onto what is below it) and wait for it to
        settle."""

        def body() -> str | None:
            held = self.holding
            near = self._touching() | ({held} if held else set())
            self._gripper("open", to="open", allowed=near, finger_allowed=near)
            if held is not None:
                for _ in range(round(SETTLE_AFTER_RELEASE / self.world.engine.time_step)):
                    self._advance()
            return None

        return self._primitive("open", body)

    def lift(self) -> Outcome:
        """``lift``: straight up to transit height, with the held object (InAir(x)) or empty."""

        def body() -> str | None:
            tcp = np.asarray(self.arm.tcp()[0], dtype=float)
            z = max(self._transit_z(), tcp[2] + TRANSIT_CLEARANCE / 2)
            near = self._touching()
            self._move([tcp[0], tcp[1], z], self.arm.tcp_yaw(), allowed=near, finger_allowed=near, label="lift")
            return None

        return self._primitive("lift", body)

    def lower(self) -> Outcome:
        """``lower``: straight down until the held object rests :data:`PLACE_DROP` above what is below it (the
        table, a block, a tray's floor), or with the gripper empty to the grasp height of what is below it."""

        def body() -> str | None:
            tcp = np.asarray(self.arm.tcp()[0], dtype=float)
            if self.holding is not None:
                held = self.holding
                hang = float(tcp[2] - self.world.bottom_z(held))
                x, y = self.world.position(held)[:2]
                below = self.world.support_top(float(x), float(y), exclude=(held,))
                z = below + hang + PLACE_DROP
                under = set(self.world.objects_at(float(x), float(y), (held,)))
                self._move([tcp[0], tcp[1], z], self.arm.tcp_yaw(), allowed=under, finger_allowed=under, label="lower")
                return None
            below = self.world.support_top(float(tcp[0]), float(tcp[1]))
            under = set(self.world.objects_at(float(tcp[0]), float(tcp[1])))
            z = max(below - GRASP_DEPTH, MIN_TCP_Z) if below > 0.0 else MIN_TCP_Z + 0.01
            self._move([tcp[0], tcp[1], z], self.arm.tcp_yaw(), allowed=under, finger_allowed=under, label="lower")
            return None

        return self._primitive("lower", body)
