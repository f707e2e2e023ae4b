"""A workcell session: one physical tabletop, commands run on it end to end (chapter 2, Fig. 2.2's three loops).

For each command :meth:`Session.run`:

1. **perceives** the table (:func:`vision`: perception's vision graph plus the table as an object of shape
   ``table``, objects in the vision system's index order), **reads** the command
   (:func:`~app.workcell.commands.read_command`) and **grounds** it (:func:`~app.workcell.grounding.ground_command`).
   A reference that is ambiguous or matches nothing ends the run with the question back (status ``question``); a
   command that cannot be a goal ends it with the reason (``refused``). Neither is an exception to the caller.
2. **plans** (:func:`~app.workcell.planner.plan_task`) and executes each ``operation(object, state)`` through the
   supervised :class:`~app.workcell.controller.Controller`: ``pick(x)``, then ``place_on(support, offset)``.
   Where several goal objects stand side by side on one support (the castle's grey and yellow on the red), each
   gets its slot across the support's top (:func:`slot_offsets`); an object bridging several supports goes to
   their midpoint (the controller rests it on all of them).
3. **monitors**: after every operation it perceives again and computes V(k) with the plan's
   :class:`~app.workcell.planner.TaskMonitor` (eq. 2.9). An exception in the controller (the target swapped, the arm
   blocked, the grasp lost), a failed operation or ``Delta V > 0`` stops the plan: the references are **re-grounded
   by their attributes** in the perceived state (the relations the command used to pick them out, "on the table",
   described the start and may no longer hold: the big brown block is in the hand now) and the planner plans again
   from there (:data:`MAX_PLANS` plans at most). An exception that changes the configuration (an object moved or
   left the hand, :data:`TASK_LEVEL_EXCEPTIONS`) ends the operation at once, so the planner decides what to do
   with the new configuration; one the controller can wait out (the arm blocked by a co-worker) it handles itself,
   backing off and resuming, and the task level replans when the operation returns.

Disturbances come from the task (scheduled at a simulated time after the command starts, or after the K-th DES
event), from the caller (:meth:`Session.disturb`, :func:`parse_disturbance`) or seeded at random
(:func:`app.workcell.world.random_disturbances`).

Everything goes into a :class:`~app.workcell.record.RunRecord`: each DES event with the supervisor state before and
after, checked against the supervisor S by replaying it (``enabled``); the plans; V(k); the disturbances; pictures
at key moments when asked (:attr:`Session.snapshot_dir`).

A command while another runs is **refused** (status ``busy``), not queued: the queued command would be grounded
against a table the running one is still changing ("the block on the table" may be in the hand by then), so its
meaning is only clear once the first has finished and the user has seen the result; a refusal says so at once.

``mode="open_loop"`` is the bench's baseline: the first plan's motions, computed from the first perception, executed
without the supervisor, without sensing and without replanning (:class:`OpenLoopExecutor`).
"""

from __future__ import annotations

import re
import threading
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from app.errors import SketchbotError, SketchbotInputError
from app.workcell.camera import write_png
from app.workcell.commands import Command, DialogueGraph, read_command
from app.workcell.controller import TCP_SPEED, Controller, Outcome, TraceEvent, robot_supervisor
from app.workcell.grounding import Grounding, Question, canonical, ground_command, node_similarity
from app.workcell.model import Attributes, Fact, ObjectNode, VisionGraph
from app.workcell.perception import vision_graph
from app.workcell.planner import Operation, PlanningError, TaskMonitor, TaskPlan, plan_task
from app.workcell.primitives import PrimitiveCommand, read_primitive
from app.workcell.record import (
    DisturbanceOut,
    EventRecord,
    OperationPlanned,
    OperationRecord,
    PlanRecord,
    QuestionOut,
    RunMode,
    RunRecord,
    SnapshotOut,
    StepRecord,
    VRecord,
)
from app.workcell.scenarios import ScheduledDisturbance, Task
from app.workcell.skills import Instantiation, Skill, instantiate
from app.workcell.world import (
    DISTURBANCES,
    REACH,
    TABLE_HALF,
    TABLE_ID,
    WORKSPACE_X,
    WORKSPACE_Y,
    Disturbance,
    PandaArm,
    World,
    on_the_workcell,
    random_disturbances,
)

#: Plans per command (the first and the replans): each replan follows an exception or Delta V > 0, and the
#: disturbances of an experiment are finite (Lyapunov stability under finitely many exceptions, section 2.4.2).
MAX_PLANS = 8
#: The same operation failing this often for the same reason, with no disturbance during it, is not the
#: environment but something the robot cannot do (an object out of reach): the run ends with that reason.
MAX_SAME_FAILURE = 2
#: Simulated seconds a command may take at most (a stuck session is a failed run with a reason, never a hang).
MAX_COMMAND_SECONDS = 240.0
#: Gap between objects set side by side on one support (the castle's grey and yellow on the red: 5 mm).
SLOT_GAP = 0.005
#: A slot's centre must lie this far inside the support's top edge, or the object would tip off.
SLOT_MARGIN = 0.004


_OCCUPIED = re.compile(r"is occupied by (\S+) where")
_IT = re.compile(r"\bit\b", re.IGNORECASE)

#: Exceptions that change the configuration (an object moved, one left the hand): the task level replans from
#: perception at once (what the object now stands on or carries decides the next operation), instead of the
#: controller re-approaching the same object. Exceptions the controller can wait out or retry where it is (the
#: arm blocked by a co-worker: back off, wait, resume; a stuck motion; a jammed gripper) stay with the controller.
TASK_LEVEL_EXCEPTIONS = ("[moved]", "[lost]")


class _ConfigurationChanged(Exception):  # noqa: N818 - control flow from the controller's event hook to the session
    """Raised from the controller's event hook on a :data:`TASK_LEVEL_EXCEPTIONS` exception. The controller has
    already stopped the arm and fired the exception (the supervisor is in the state the robot is in), so leaving
    the operation here leaves controller and supervisor consistent."""

    def __init__(self, detail: str) -> None:
        super().__init__(detail)
        self.detail = detail


# ------------------------------------------------------------------------------------------------ perception


def _index_key(object_id: str) -> tuple:
    """The vision system's object index: ids by their text with numbers compared as numbers (W2 before W10)."""
    return tuple(int(p) if p.isdigit() else p for p in re.split(r"(\d+)", object_id))


def vision(world: World) -> VisionGraph:
    """The vision graph as the task level reads it: perception's objects in index order plus the table itself (an
    object of shape ``table``, so "the block on the table" can match ``On(x, table)``)."""
    g = vision_graph(world)
    objects = {oid: g.objects[oid] for oid in sorted(g.objects, key=_index_key)}
    objects[TABLE_ID] = ObjectNode(
        TABLE_ID, Attributes("table", "white"), (TABLE_HALF[0], 0.0, -TABLE_HALF[2]), TABLE_HALF
    )
    return VisionGraph(objects, g.facts)


def goal_holds(goal: Iterable[Fact], facts: Iterable[Fact]) -> dict[str, bool]:
    have = {canonical(f) for f in facts}
    return {str(g): canonical(g) in have for g in goal}


# ------------------------------------------------------------------------------------------------ disturbances

_SPEC = re.compile(r"^\s*(?P<kind>[a-z_]+)\s*(?:\((?P<args>[^)]*)\))?\s*(?:@\s*(?P<when>[^\s]+))?\s*$")
RANDOM_SPEC = re.compile(r"^\s*random\s*:\s*(?P<n>\d+)\s*$")


def parse_disturbance(spec: str) -> ScheduledDisturbance:
    """``KIND[(ARG,...)][@WHEN]``: ``swap(brown_big,orange)@0.3`` (0.3 simulated s after the command starts),
    ``remove_obstacle@e12`` (after the 12th DES event), ``open_gripper`` (now). Numbers become floats."""
    m = _SPEC.match(spec)
    if not m or m["kind"] not in DISTURBANCES:
        raise SketchbotInputError(
            f"bad disturbance {spec!r}: write KIND(ARGS)@WHEN, KIND one of {', '.join(DISTURBANCES)}, WHEN seconds "
            "after the command starts (0.3) or eK after the K-th event (e5), e.g. 'swap(brown_big,orange)@0.3'"
        )
    args: list[str | float] = []
    for a in (m["args"] or "").split(","):
        a = a.strip()
        if not a:
            continue
        try:
            args.append(float(a))
        except ValueError:
            args.append(a)
    when = m["when"]
    d = Disturbance(m["kind"], tuple(args))
    if when is None:
        return ScheduledDisturbance(d, trigger="now")
    if when.lower().startswith("e"):
        k = when[1:]
        if not k.isdigit() or int(k) < 1:
            raise SketchbotInputError(f"bad disturbance time {when!r} in {spec!r}: eK needs K >= 1 (e.g. e5)")
        return ScheduledDisturbance(d, at_event=int(k), trigger=f"event {int(k)}")
    try:
        after = float(when)
    except ValueError:
        raise SketchbotInputError(f"bad disturbance time {when!r} in {spec!r}: seconds (0.3) or eK (e5)") from None
    if not (0.0 <= after <= MAX_COMMAND_SECONDS):
        raise SketchbotInputError(f"disturbance time {after:g} s is outside 0 … {MAX_COMMAND_SECONDS:g} s")
    return ScheduledDisturbance(d, after=after, trigger=f"time +{after:g}")


# ------------------------------------------------------------------------------------------------ placing


def slot_offsets(goal: Sequence[Fact], world: World) -> dict[str, tuple[float, float]]:
    """Where each object the goal puts *alone* on a support goes on that support's top (x-y offset from its centre).

    Several objects on one support stand side by side along the world y axis (across the arm's reach, so each
    is as easy to reach as the support), in the vision system's order, :data:`SLOT_GAP` apart, the row centred on
    the support. One object alone goes on the centre. An object on several supports (a bridge) has no slot: it goes
    to their midpoint. Raises SketchbotInputError when the row does not fit on the support's top.
    """
    supports: dict[str, list[str]] = {}
    for obj in sorted({f.args[0] for f in goal}, key=_index_key):
        below = [canonical(f).args[1] for f in goal if canonical(f).args[0] == obj and canonical(f).predicate == "On"]
        if len(below) == 1 and below[0] != TABLE_ID and below[0] in world.objects:
            supports.setdefault(below[0], []).append(obj)
    out: dict[str, tuple[float, float]] = {}
    for s, row in supports.items():
        widths = [2 * world.objects[o].geometry.half_extents[1] for o in row if o in world.objects]
        if len(widths) != len(row):
            continue
        total = sum(widths) + SLOT_GAP * (len(row) - 1)
        y = -total / 2
        half = world.objects[s].geometry.half_extents[1]
        centres: list[float] = []
        for w in widths:
            centre = y + w / 2
            if len(row) > 1 and abs(centre) > half - SLOT_MARGIN + 1e-9:
                raise SketchbotInputError(
                    f"{', '.join(row)} do not fit side by side on {s} ({total * 100:.1f} cm for a "
                    f"{2 * half * 100:.1f} cm top)"
                )
            centres.append(centre if len(row) > 1 else 0.0)
            y += w + SLOT_GAP
        # an object of the row already standing on the support keeps the slot nearest to where it stands (someone
        # may have put it in another's slot); the others take the free slots in order
        free = list(range(len(row)))
        sp = world.position(s)
        standing = [o for o in row if _stands_on(world, o, s)]
        for o in standing:
            dy = float(world.position(o)[1] - sp[1])
            k = min(free, key=lambda i: abs(centres[i] - dy))
            free.remove(k)
            out[o] = (0.0, centres[k])
        for o in row:
            if o not in out:
                out[o] = (0.0, centres[free.pop(0)])
    return out


def _stands_on(world: World, obj: str, support: str) -> bool:
    """``obj`` rests on ``support``'s top (bottom at its top within 1 cm, centre over its footprint)."""
    lo, hi = world.aabb(support)
    p = world.position(obj)
    return abs(world.bottom_z(obj) - hi[2]) < 0.01 and bool(lo[0] <= p[0] <= hi[0] and lo[1] <= p[1] <= hi[1])


def _supports(op: Operation) -> list[str]:
    return [canonical(f).args[1] for f in op.state if canonical(f).predicate in ("On", "In")]


def _adjacent_spot(world: World, obj: str, beside: str) -> tuple[float, float]:
    """A free table place 9 cm from ``beside`` (for ``Adjacent``: next to it, touching nothing)."""
    c = world.position(beside)[:2]
    others = [world.position(o)[:2] for o in world.objects if o not in (obj, beside)]
    for ang in np.linspace(0.0, 2 * np.pi, 16, endpoint=False):
        p = c + 0.09 * np.array([np.cos(ang), np.sin(ang)])
        inside = WORKSPACE_X[0] <= p[0] <= WORKSPACE_X[1] and WORKSPACE_Y[0] <= p[1] <= WORKSPACE_Y[1]
        if inside and all(np.linalg.norm(p - q) >= 0.08 for q in others):
            return float(p[0]), float(p[1])
    raise SketchbotInputError(f"no free place next to {beside} for {obj}")


# ------------------------------------------------------------------------------------------------ the session


@dataclass
class _Run:
    """Book-keeping of the command being run."""

    command: str
    start_time: float
    trace_start: int
    events_seen: int = 0
    by_event: list[ScheduledDisturbance] = field(default_factory=list)
    triggers: list[tuple[Disturbance, str]] = field(default_factory=list)
    snapshots: list[SnapshotOut] = field(default_factory=list)
    operation: int | None = None
    op_of_event: dict[int, int | None] = field(default_factory=dict)


def _ask(rec: RunRecord, question: Question) -> None:
    """End the run with the question back (an ambiguous or unmatched reference), never a guess."""
    rec.status, rec.message = "question", question.text
    rec.question = QuestionOut(
        kind=question.kind,
        reference=question.reference,  # type: ignore[arg-type]
        text=question.text,
        candidates=list(question.candidates),
    )


class Session:
    """One tabletop (a :class:`~app.workcell.scenarios.Task`'s scenario) and the robot, for one command after
    another. ``snapshot_dir``: where to write camera pictures of key moments (None: no pictures)."""

    def __init__(
        self,
        task: Task,
        *,
        seed: int = 0,
        snapshot_dir: str | Path | None = None,
        mode: RunMode = "supervised",
    ) -> None:
        self.task = task
        self.seed = seed
        self.mode: RunMode = mode
        self.snapshot_dir = Path(snapshot_dir) if snapshot_dir is not None else None
        self.world = World(task.scenario, seed=seed)
        self.controller = Controller(self.world, on_event=self._on_event)
        self._lock = threading.Lock()
        self._run: _Run | None = None
        self._disturbances_seen = 0
        self.last_object: str | None = None  # what the last command acted on: what "it" names in the next one

    def close(self) -> None:
        self.world.close()

    # -------------------------------------------------------------------------------- disturbances
    def disturb(self, spec: ScheduledDisturbance | str) -> None:
        """Apply a disturbance now, or schedule it (relative to the running command, or to now when idle)."""
        sd = parse_disturbance(spec) if isinstance(spec, str) else spec
        base = self._run.start_time if self._run is not None else self.world.time
        trigger = sd.trigger or sd.describe()
        if self._run is not None:
            self._run.triggers.append((sd.disturbance, trigger))
        if sd.at_event is not None:
            if self._run is None:
                raise SketchbotInputError("a disturbance after the K-th event needs a running command")
            self._run.by_event.append(sd)
        elif sd.after is not None:
            self.world.schedule(base + sd.after, sd.disturbance)
        elif self._run is not None:
            # during a command (the API's button, from another thread): at the next physics step, in the thread that
            # steps the world, never in the middle of one
            self.world.schedule(self.world.time, sd.disturbance)
        else:
            self.world.apply(sd.disturbance)

    def _on_event(self, ev: TraceEvent) -> None:
        run = self._run
        if run is None:
            return
        run.events_seen += 1
        run.op_of_event[len(self.controller.trace) - 1] = run.operation
        for sd in [s for s in run.by_event if s.at_event == run.events_seen]:
            run.by_event.remove(sd)
            self.world.schedule(self.world.time, sd.disturbance)  # applies at the next physics step
        if ev.event.startswith("exception"):
            self._snapshot(f"exception_{run.events_seen}")
            if run.operation is not None and ev.detail.startswith(TASK_LEVEL_EXCEPTIONS):
                raise _ConfigurationChanged(ev.detail)

    def _snapshot(self, moment: str) -> None:
        run = self._run
        if self.snapshot_dir is None or run is None:
            return
        k = len(run.snapshots)
        path = write_png(self.world, self.snapshot_dir / f"{k:02d}_{moment}.png")
        last = len(self.controller.trace) - 1 - run.trace_start
        run.snapshots.append(
            SnapshotOut(moment=moment, time=self.world.time, event_index=last if last >= 0 else None, path=str(path))
        )

    # -------------------------------------------------------------------------------- running a command
    def run(
        self,
        command: str | None = None,
        disturbances: Iterable[ScheduledDisturbance | str] | None = None,
        *,
        random_count: int = 0,
    ) -> RunRecord:
        """Run ``command`` (default: the task's) with ``disturbances`` (default: the task's) plus ``random_count``
        seeded random ones; returns the run record (never raises for a bad command: the record says why)."""
        text = self.task.command if command is None else command
        if not self._lock.acquire(blocking=False):
            return self._busy(text)
        try:
            return self._run_locked(
                text, self.task.disturbances if disturbances is None else disturbances, random_count
            )
        finally:
            self._run = None
            self._lock.release()

    def achieve(
        self,
        skill: Skill,
        bound: Mapping[str, str] | None = None,
        disturbances: Iterable[ScheduledDisturbance | str] = (),
    ) -> RunRecord:
        """Run a taught skill (chapter 3): instantiated in the world as the camera sees it, executed like a
        command's goal under the supervisor, and instantiated again after every subtask, so its n follows the
        table (bottles that arrive join the goal, a pair that can no longer be made leaves it)."""
        if not self._lock.acquire(blocking=False):
            return self._busy(skill.name)
        try:
            return self._run_locked(skill.name, disturbances, 0, skill=(skill, dict(bound or {})))
        finally:
            self._run = None
            self._lock.release()

    def _busy(self, text: str) -> RunRecord:
        running = self._run.command if self._run is not None else "another command"
        return RunRecord(
            scenario=self.task.name, command=text, seed=self.seed, mode=self.mode, status="busy",
            message=f"refused: the robot is still running {running!r}; give the command again when it is done "
            "(it would be grounded against a table the running command is still changing)",
            sim_start=self.world.time,
        )  # fmt: skip

    def _run_locked(
        self,
        text: str,
        disturbances: Iterable[ScheduledDisturbance | str],
        random_count: int,
        skill: tuple[Skill, dict[str, str]] | None = None,
    ) -> RunRecord:
        wall0 = time.perf_counter()
        w = self.world
        run = _Run(text, w.time, len(self.controller.trace))
        self._run = run
        rec = RunRecord(
            scenario=self.task.name, command=text, seed=self.seed, mode=self.mode, status="failed", sim_start=w.time
        )
        first_disturbance = len(w.disturbances)
        try:
            for sd in disturbances:
                self.disturb(sd)
            if random_count:
                rng = np.random.default_rng([self.seed, 0xD157])
                window = (w.time, w.time + max(self.task.nominal_seconds, 1.0))
                for t, d in random_disturbances(w, rng, random_count, window):
                    run.triggers.append((d, "random"))
                    w.schedule(t, d)
            self._snapshot("start")
            seen = vision(w)
            rec.initial_facts = sorted(map(str, seen.facts))
            if skill is not None:
                self._achieve(*skill, seen, rec)
                return rec
            if not text.strip():
                rec.status, rec.message = (
                    "refused",
                    "the command is empty: say what to do, e.g. 'pick up the red block'",
                )
                return rec
            primitive = read_primitive(text)
            if primitive is not None:
                self._primitive(primitive, seen, rec)
                return rec
            try:
                cmd = read_command(self.resolve_it(text))
            except SketchbotInputError as err:
                rec.status, rec.message = "refused", err.detail
                return rec
            rec.command_kind = cmd.kind  # type: ignore[assignment]
            grounded = ground_command(cmd, seen)
            if isinstance(grounded, Question):
                _ask(rec, grounded)
                return rec
            rec.goal = [str(g) for g in grounded.goal]
            if self.mode == "open_loop":
                OpenLoopExecutor(self, rec).execute(grounded, seen)
            else:
                self._supervised(cmd, grounded, seen, rec)
        except SketchbotInputError as err:
            rec.status, rec.message = "refused", err.detail
        finally:
            self._finish(rec, run, first_disturbance, wall0)
        return rec

    def resolve_it(self, text: str) -> str:
        """The word "it" in a command given after another ("move to the red bottle", "pick it up", "put it in the red
        tray") names the object in the gripper, else the one the last command acted on; it is read as that
        object's description ("the red bottle"), which grounding then finds, or asks about when two fit."""
        held = self.controller.holding
        referent = held if held is not None else self.last_object
        if referent is None or referent not in self.world.objects or not _IT.search(text):
            return text
        return _IT.sub(f"the {self.world.objects[referent].attributes.describe()}", text)

    def _primitive(self, primitive: PrimitiveCommand, seen: VisionGraph, rec: RunRecord) -> None:
        """A pre-programmed skill (:mod:`app.workcell.primitives`) on the controller, under the supervisor: one
        motion or gripper stroke, no planning and no retry; the record shows its events and the states after it."""
        rec.command_kind = "primitive"
        if self.mode == "open_loop":
            raise SketchbotInputError("the primitive skills run under the supervisor only")
        c = self.controller
        call: Callable[[], Outcome]
        if primitive.kind == "move_to":
            target = ground_phrase(primitive.target or "", seen)
            if isinstance(target, Question):
                _ask(rec, target)
                return
            self.last_object = target
            if c.holding is None:  # holding something, the gripper goes above the object: no Table 2.2 state
                rec.goal = [f"At({target},gripper)"]
            call = lambda: c.move_to(target)  # noqa: E731
        elif primitive.kind == "move_to_point":
            x, y = primitive.point or (0.0, 0.0)
            if not on_the_workcell(x, y):
                raise SketchbotInputError(
                    f"({x:.3f}, {y:.3f}) is off the workspace: x {WORKSPACE_X}, y {WORKSPACE_Y}, or within "
                    f"{REACH[1]:.2f} m of the robot's base"
                )
            call = lambda: c.move_to_point(x, y)  # noqa: E731
        else:
            call = {
                "retract": c.retract, "open": c.open_gripper, "close": c.close_gripper, "lift": c.lift,
                "lower": c.lower,
            }[primitive.kind]  # fmt: skip
        t0 = self.world.time
        try:
            out = call()
            step = StepRecord(
                call=out.operation, success=out.success, reason=out.reason, exceptions=list(out.exceptions),
                events=len(out.events), sim_seconds=out.sim_seconds,
            )  # fmt: skip
        except _ConfigurationChanged as changed:  # someone changed the table during the motion
            step = StepRecord(
                call=primitive.kind, success=False, reason=f"interrupted: {changed.detail}",
                exceptions=[changed.detail], events=0, sim_seconds=self.world.time - t0,
            )  # fmt: skip
        after = vision(self.world)
        rec.operations.append(
            OperationRecord(
                index=0,
                plan=0,
                operation=None,
                start_time=t0,
                end_time=self.world.time,
                steps=[step],
                success=step.success,
                reason=step.reason,
                exceptions=step.exceptions,
                facts_after=sorted(map(str, after.facts)),
            )  # fmt: skip
        )
        self._snapshot("op0_primitive")
        if step.success:
            rec.status, rec.message = "succeeded", f"{primitive.describe()}: done"
        else:
            rec.status, rec.message = "failed", f"{primitive.describe()}: {step.reason}"

    def _supervised(self, cmd: Command, grounded: Grounding, seen: VisionGraph, rec: RunRecord) -> None:
        """A command's goal, replanned from its references found again by what they look like."""

        def again(seen: VisionGraph, binding: dict[str, str]) -> tuple[dict[str, str], tuple[Fact, ...]] | Question:
            regrounded = reground(cmd, binding, seen)
            if isinstance(regrounded, Question):
                return regrounded
            return regrounded, tuple(Fact(f.predicate, tuple(regrounded.get(a, a) for a in f.args)) for f in cmd.goal)

        self._supervise(dict(grounded.binding), grounded.goal, seen, rec, again)

    def _achieve(self, skill: Skill, bound: dict[str, str], seen: VisionGraph, rec: RunRecord) -> None:
        rec.command_kind = "skill"
        if self.mode == "open_loop":
            raise SketchbotInputError("a taught skill runs under the supervisor only")

        def again(seen: VisionGraph, binding: dict[str, str]) -> tuple[dict[str, str], tuple[Fact, ...]] | Question:
            try:
                got = instantiate(skill, seen, bound)
            except SketchbotInputError as err:  # nothing left to do it with: the table changed under the task
                return Question("unmatched", skill.name, err.detail, ())
            return _binding_of(got), _planned_goal(got)

        first = instantiate(skill, seen, bound)  # SketchbotInputError: refused, with the reason
        goal = _planned_goal(first)
        rec.goal = [str(g) for g in goal]
        self._supervise(_binding_of(first), goal, seen, rec, again, follow_the_table=skill.repeated)

    def _supervise(
        self,
        binding: dict[str, str],
        goal: tuple[Fact, ...],
        seen: VisionGraph,
        rec: RunRecord,
        again: Callable[[VisionGraph, dict[str, str]], tuple[dict[str, str], tuple[Fact, ...]] | Question],
        *,
        follow_the_table: bool = False,
    ) -> None:
        """Plan, execute under the supervisor, monitor V(k), replan (section 2.4): ``again(seen, binding)`` gives
        the goal anew from what the camera sees. ``follow_the_table``: asked after every subtask too, and a goal
        that changed (objects arrived or left: a taught skill's n) is a reason to replan."""
        w = self.world
        reason = "initial"
        failures: dict[tuple[str, str], int] = {}
        for p in range(MAX_PLANS):
            try:
                plan = plan_task(goal, seen)
            except PlanningError as err:
                rec.status, rec.message = "failed", f"cannot plan from what the camera sees: {err.detail}"
                return
            rec.plans.append(_plan_record(p, w.time, reason, binding, goal, plan))
            rec.replans = p
            monitor = TaskMonitor(plan)
            step = monitor.observe(seen.facts)
            rec.monitor.append(VRecord(plan=p, k=0, time=w.time, v=step.v, delta_v=None, replan=False))
            reason = ""
            for op in plan.operations:
                if w.time - rec.sim_start > MAX_COMMAND_SECONDS:
                    rec.status = "failed"
                    rec.message = f"gave up after {MAX_COMMAND_SECONDS:.0f} simulated seconds"
                    return
                op_rec = self._execute(op, p, len(rec.operations), goal)
                rec.operations.append(op_rec)
                seen = vision(w)
                step = monitor.observe(seen.facts)
                op_rec.v = step.v
                rec.monitor.append(
                    VRecord(plan=p, k=step.k, time=w.time, v=step.v, delta_v=step.delta_v, replan=step.replan)
                )
                self._snapshot(f"op{op_rec.index}_{op.object}")
                if not op_rec.success and op_rec.reason.startswith("interrupted: "):
                    reason = f"exception during {op}: {op_rec.reason.removeprefix('interrupted: ')}"
                elif not op_rec.success:
                    key = (str(op), op_rec.reason)
                    # a failure a disturbance explains (the block dropped when someone opened the gripper) is the
                    # environment's and is retried; the same one unexplained again is the robot's limit
                    disturbed = any(op_rec.start_time <= d.time <= op_rec.end_time for d in w.disturbances)
                    failures[key] = failures.get(key, 0) + (0 if disturbed else 1)
                    if failures[key] >= MAX_SAME_FAILURE:
                        rec.status, rec.message = "failed", f"{op} failed twice: {op_rec.reason}"
                        return
                    reason = f"{op} failed: {op_rec.reason}"
                elif op_rec.exceptions:
                    reason = f"exception during {op}: {op_rec.exceptions[-1]}"
                elif step.replan:
                    reason = (
                        f"Delta V = {step.delta_v:+g} > 0 after {op}"
                        if op.phase == 2
                        else (f"V = {step.v:g} after {op}, the plan expected {plan.expected_v[step.k]:g}")
                    )
                elif follow_the_table:
                    now = again(seen, binding)
                    if not isinstance(now, Question) and set(now[1]) != set(goal):
                        reason = f"the goal changed with the table: {' ∧ '.join(map(str, now[1]))}"
                if reason:
                    break
            if not reason:
                holds = goal_holds(goal, seen.facts)
                if all(holds.values()):
                    rec.status = "succeeded"
                    rec.message = f"done: {' ∧ '.join(holds)}" if holds else "done"
                    return
                reason = "goal not perceived: " + ", ".join(g for g, ok in holds.items() if not ok)
            # replan from the perceived state, with the goal found again in it
            found = again(seen, binding)
            if isinstance(found, Question):
                _ask(rec, found)
                return
            binding, goal = found
            rec.goal = [str(g) for g in goal]
        rec.status, rec.message = "failed", f"no success after {MAX_PLANS} plans; last: {reason}"

    def _execute(self, op: Operation, plan: int, index: int, goal: Sequence[Fact]) -> OperationRecord:
        """One planner operation on the controller: pick, and for a place the place_on its state says."""
        w, c = self.world, self.controller
        run = self._run
        assert run is not None
        run.operation = index
        self.last_object = op.object
        t0 = w.time
        steps: list[StepRecord] = []
        reason = ""
        interrupted: list[str] = []

        def call(name: str, fn: Callable[[], Outcome]) -> bool:
            first, t = len(c.trace), w.time
            try:
                o = fn()
            except _ConfigurationChanged as changed:
                interrupted.append(changed.detail)
                steps.append(
                    StepRecord(
                        call=name,
                        success=False,
                        reason=f"interrupted: {changed.detail}",
                        exceptions=[changed.detail],
                        events=len(c.trace) - first,
                        sim_seconds=w.time - t,
                    )
                )
                return False
            steps.append(
                StepRecord(
                    call=o.operation,
                    success=o.success,
                    reason=o.reason,
                    exceptions=list(o.exceptions),
                    events=len(o.events),
                    sim_seconds=o.sim_seconds,
                )
            )
            return o.success

        try:
            ok = True
            if c.holding is not None and c.holding != op.object:
                ok = call(f"place_on({c.holding},table)", lambda: c.place_on(TABLE_ID))  # another in the hand first
            if ok and c.holding != op.object:
                ok = call(f"pick({op.object})", lambda: c.pick(op.object))
            if ok and op.name == "place":
                target, offset = self._placement(op, goal)
                ok = call(f"place_on({op.object},{target})", lambda: c.place_on(target, offset))
                occupant = _OCCUPIED.search(steps[-1].reason) if not ok else None
                if occupant is not None and occupant[1] in w.objects and occupant[1] != op.object:
                    # something the plan did not expect stands where the object goes (it leans there, tilted, so
                    # perception gives it no support to unstack it from): put the object down, clear the place,
                    # and let the replan build from there
                    reason = steps[-1].reason
                    z = occupant[1]
                    if call(f"place_on({op.object},table)", lambda: c.place_on(TABLE_ID)) and call(
                        f"pick({z})", lambda: c.pick(z)
                    ):
                        call(f"place_on({z},table)", lambda: c.place_on(TABLE_ID))
            if not ok and not reason:
                reason = steps[-1].reason
        except SketchbotError as err:
            reason = err.detail
        finally:
            run.operation = None
        seen = vision(w)
        return OperationRecord(
            index=index, plan=plan, operation=_planned(op), start_time=t0, end_time=w.time, steps=steps,
            success=not reason and all(o.success for o in steps),
            reason=reason,
            exceptions=[e for o in steps for e in o.exceptions],
            facts_after=sorted(map(str, seen.facts)),
        )  # fmt: skip

    def _placement(self, op: Operation, goal: Sequence[Fact]) -> tuple[str | tuple[float, float], tuple[float, float]]:
        """The controller's place_on arguments for ``op``: the support and the offset of the object's slot; the
        first support and the offset to the supports' midpoint for a bridge; a free table place for the table."""
        w = self.world
        supports = _supports(op)
        if not supports:
            near = [f.args[1] for f in op.state if f.predicate == "Adjacent"]
            if near:
                return _adjacent_spot(w, op.object, near[0]), (0.0, 0.0)
            raise SketchbotInputError(f"the workcell cannot do {op}: it places on and in things, and next to them")
        if supports == [TABLE_ID]:
            return TABLE_ID, (0.0, 0.0)
        if len(supports) == 1:
            return supports[0], slot_offsets(goal, w).get(op.object, (0.0, 0.0))
        points = np.array([w.position(s)[:2] for s in supports if s != TABLE_ID])
        mid = points.mean(axis=0) - w.position(supports[0])[:2]
        return supports[0], (float(mid[0]), float(mid[1]))

    def _finish(self, rec: RunRecord, run: _Run, first_disturbance: int, wall0: float) -> None:
        w, c = self.world, self.controller
        trace = c.trace[run.trace_start :]
        rec.events = (
            replay_on_supervisor(trace, run.op_of_event, run.trace_start) if self.mode == "supervised" else (rec.events)
        )
        rec.supervised_ok = all(e.enabled for e in rec.events) if self.mode == "supervised" else False
        rec.exceptions = sum(e.event.startswith("exception") for e in rec.events)
        pending = list(run.triggers)
        for d in w.disturbances[first_disturbance:]:
            trigger = "now"
            for k, (pd, tr) in enumerate(pending):
                if pd == d.disturbance:
                    trigger = tr
                    del pending[k]
                    break
            rec.disturbances.append(
                DisturbanceOut(
                    time=d.time, kind=d.disturbance.kind, args=list(d.disturbance.args), trigger=trigger, note=d.note
                )
            )
        final = vision(w).facts
        rec.final_facts = sorted(map(str, final))
        if rec.goal:
            rec.goal_holds = goal_holds([Fact.parse(g) for g in rec.goal], final)
        self._snapshot("end")
        rec.snapshots = list(run.snapshots)
        rec.sim_seconds = w.time - rec.sim_start
        rec.wall_seconds = time.perf_counter() - wall0


def _planned_goal(got: Instantiation) -> tuple[Fact, ...]:
    """The goal states the task planner works towards: ``Idle`` is not one of them, the controller ends every
    operation with the gripper open and away (the robot state a lesson ends in)."""
    return tuple(f for f in got.goal if f.predicate != "Idle")


def _binding_of(got: Instantiation) -> dict[str, str]:
    """A skill's bindings for the run record: ``a1 -> b1, b1 -> x_red, a2 -> ...`` (variable and subtask)."""
    return {f"{var}{i + 1}": obj for i, b in enumerate(got.bindings) for var, obj in b.items()}


def ground_phrase(phrase: str, seen: VisionGraph) -> str | Question:
    """The object a noun phrase names ("the red bottle", "the bottle next to the green tray"), grounded as the
    theme of a command is: the language stage reads a referring expression best inside the imperative it was
    trained on, so the phrase is read as the object of "pick up"."""
    if phrase.split()[-1:] in (["table"], ["desk"]):
        raise SketchbotInputError("move to where on the table? Name an object, or a point such as (0.45, 0.10)")
    try:
        cmd = read_command(f"pick up {phrase}")
    except SketchbotInputError as err:
        raise SketchbotInputError(f"which object is {phrase!r}? {err.detail}") from None
    if len(cmd.frames) != 1:
        raise SketchbotInputError(f"move to one object at a time, not {phrase!r}")
    grounded = ground_command(cmd, seen)
    if isinstance(grounded, Question):
        return grounded
    return grounded.binding[cmd.frames[0].theme]


def reground(cmd: Command, binding: dict[str, str], seen: VisionGraph) -> dict[str, str] | Question:
    """Find each reference again in ``seen`` by its attributes alone (shape, colour, size): the relations that
    picked it out described the table when the command was given. An object that still has them keeps its
    reference (the vision system tracks it); otherwise the one object that has them; otherwise a question."""
    attrs_only = replace(cmd, graph=DialogueGraph(cmd.graph.nodes, ()))
    out: dict[str, str] = {}
    for ref in attrs_only.graph.nodes:
        fits = [o.id for o in seen.objects.values() if node_similarity(ref, o) >= 1.0 - 1e-9]
        if binding.get(ref.id) in fits:
            out[ref.id] = binding[ref.id]
        elif len(fits) == 1:
            out[ref.id] = fits[0]
        else:
            g = ground_command(replace(attrs_only, graph=DialogueGraph((ref,), ())), seen)
            if isinstance(g, Question):
                return g
            out[ref.id] = g.binding[ref.id]
    return out


def replay_on_supervisor(
    trace: Sequence[TraceEvent], op_of_event: dict[int, int | None] | None = None, offset: int = 0
) -> list[EventRecord]:
    """The executed events as records, each checked on the supervisor S itself: ``enabled`` is True when the event
    is defined at the recorded source state and leads to the recorded target."""
    s = robot_supervisor()
    out: list[EventRecord] = []
    for k, ev in enumerate(trace):
        try:
            nxt = s.delta(s.state_id(ev.source), ev.event) if s.has_event(ev.event) else None
        except SketchbotError:
            nxt = None
        ok = nxt is not None and s.state_name(nxt) == ev.target
        op = (op_of_event or {}).get(offset + k)
        out.append(
            EventRecord(
                index=k,
                time=ev.time,
                event=ev.event,
                source=ev.source,
                target=ev.target,
                detail=ev.detail,
                enabled=ok,
                operation=op,
            )
        )
    return out


def _planned(op: Operation) -> OperationPlanned:
    return OperationPlanned(
        name=op.name,
        object=op.object,
        state=[str(f) for f in op.state],
        phase=op.phase,  # type: ignore[arg-type]
        text=str(op),
    )


def _ints(a: np.ndarray) -> list[list[int]]:
    return [[int(round(float(v))) for v in row] for row in np.asarray(a)]


def _plan_record(
    index: int, t: float, reason: str, binding: dict[str, str], goal: Sequence[Fact], plan: TaskPlan
) -> PlanRecord:
    return PlanRecord(
        index=index, time=t, reason=reason, binding=dict(binding), goal=[str(g) for g in goal],
        objects=list(plan.objects), drm_goal=_ints(plan.drm_goal), drm_temp=_ints(plan.drm_temp),
        drm_error=_ints(plan.drm_error), f=[int(round(float(v))) for v in np.ravel(plan.f)], order=list(plan.order),
        operations=[_planned(o) for o in plan.operations], expected_v=[float(v) for v in plan.expected_v],
    )  # fmt: skip


# ------------------------------------------------------------------------------------------------ the baseline

#: Open loop: seconds the fingers are given to close on / open from an object, and to settle after a motion.
OPEN_LOOP_GRIP_SECONDS = 0.6
OPEN_LOOP_SETTLE_SECONDS = 0.2
OPEN_LOOP_TRANSIT_Z = 0.30
OPEN_LOOP_DROP = 0.004


class OpenLoopExecutor:
    """The bench's baseline: the first plan, executed as fixed motions computed from the first perception.

    No supervisor, no sensing during execution, no replanning: where each object is picked and put follows from
    where the camera saw everything at the start and where the plan itself put things since. Its commands (move,
    close, open) are recorded as events with ``enabled`` False (nothing checked them).
    """

    def __init__(self, session: Session, rec: RunRecord) -> None:
        self.s = session
        self.w = session.world
        self.rec = rec

    def execute(self, grounded: Grounding, seen: VisionGraph) -> None:
        w = self.w
        try:
            plan = plan_task(grounded.goal, seen)
        except PlanningError as err:
            self.rec.status, self.rec.message = "failed", f"cannot plan: {err.detail}"
            return
        self.rec.plans.append(_plan_record(0, w.time, "initial", grounded.binding, grounded.goal, plan))
        # where everything is, as the first picture showed it: x, y, bottom, top
        where = {o: [*w.position(o)[:2], w.bottom_z(o), w.top_z(o)] for o in w.objects}
        # the faces' yaw folded into ±45°, turned a quarter: the fingers close along x, across a row of slots
        yaw = {o: float((w.yaw(o) + np.pi / 4) % (np.pi / 2) - np.pi / 4) + np.pi / 2 for o in w.objects}
        slots = slot_offsets(grounded.goal, w)
        holding: str | None = None
        for k, op in enumerate(plan.operations):
            t0 = w.time
            x = op.object
            if holding != x:
                self._move(where[x][0], where[x][1], OPEN_LOOP_TRANSIT_Z, yaw[x])
                grasp_z = max((where[x][2] + where[x][3]) / 2, where[x][3] - 0.03)
                self._move(where[x][0], where[x][1], grasp_z, yaw[x])
                self._fingers(0.0, "close")
                self._move(where[x][0], where[x][1], OPEN_LOOP_TRANSIT_Z, yaw[x])
                holding = x
            if op.name == "place":
                supports = _supports(op)
                height = where[x][3] - where[x][2]
                if supports == [TABLE_ID] or not supports:
                    px, py = self._free_spot(where, x)
                    top = 0.0
                elif len(supports) == 1:
                    s = supports[0]
                    off = slots.get(x, (0.0, 0.0))
                    px, py, top = where[s][0] + off[0], where[s][1] + off[1], where[s][3]
                else:
                    pts = np.array([where[s][:2] for s in supports])
                    px, py = (float(v) for v in pts.mean(axis=0))
                    top = max(where[s][3] for s in supports)
                self._move(px, py, OPEN_LOOP_TRANSIT_Z, yaw[x])
                self._move(px, py, top + height / 2 + OPEN_LOOP_DROP, yaw[x])
                self._fingers(PandaArm.FINGER_OPEN, "open")
                self._move(px, py, OPEN_LOOP_TRANSIT_Z, yaw[x])
                where[x] = [px, py, top, top + height]
                holding = None
            self.rec.operations.append(OperationRecord(
                index=k, plan=0, operation=_planned(op), start_time=t0, end_time=w.time, steps=[], success=True,
                facts_after=[],
            ))  # fmt: skip
        self.w.settle()
        holds = goal_holds(grounded.goal, vision(w).facts)
        ok = all(holds.values())
        self.rec.status = "succeeded" if ok else "failed"
        self.rec.message = "done" if ok else "goal not perceived: " + ", ".join(g for g, v in holds.items() if not v)

    def _event(self, name: str, detail: str = "") -> None:
        self.rec.events.append(
            EventRecord(
                index=len(self.rec.events),
                time=self.w.time,
                event=name,
                source="open_loop",
                target="open_loop",
                detail=detail,
                enabled=False,
            )
        )

    def _move(self, x: float, y: float, z: float, yaw: float) -> None:
        arm = self.w.arm
        start = np.asarray(arm.tcp()[0], dtype=float)
        goal = np.array([x, y, max(z, 0.012)])
        self._event("move", f"({x:.3f}, {y:.3f}, {goal[2]:.3f})")
        n = max(1, round(float(np.linalg.norm(goal - start)) / TCP_SPEED / self.w.engine.time_step))
        for i in range(1, n + 1):
            s = i / n
            s = s * s * (3.0 - 2.0 * s)
            arm.command_tcp(tuple(start + s * (goal - start)), yaw)  # type: ignore[arg-type]
            self.w.step()
        self.w.settle(OPEN_LOOP_SETTLE_SECONDS)

    def _fingers(self, per_finger: float, name: str) -> None:
        self._event(name)
        self.w.arm.command_fingers(per_finger)
        self.w.settle(OPEN_LOOP_GRIP_SECONDS)

    def _free_spot(self, where: dict[str, list[float]], obj: str) -> tuple[float, float]:
        xs = np.arange(WORKSPACE_X[0], WORKSPACE_X[1] + 1e-9, 0.02)
        ys = np.arange(WORKSPACE_Y[0], WORKSPACE_Y[1] + 1e-9, 0.02)
        others = [np.array(v[:2]) for o, v in where.items() if o != obj]
        for x in xs:
            for y in ys:
                if all(np.hypot(x - q[0], y - q[1]) >= 0.09 for q in others):
                    return float(x), float(y)
        raise SketchbotInputError("the table has no free spot left")


__all__ = [
    "MAX_PLANS",
    "ground_phrase",
    "OpenLoopExecutor",
    "Session",
    "goal_holds",
    "parse_disturbance",
    "reground",
    "replay_on_supervisor",
    "slot_offsets",
    "vision",
]
