"""The API's view of one :class:`app.workcell.session.Session`: live events, pictures at key moments, injection.

The session runs a command to its end and returns its run record; the API also needs, while it runs, every DES
event, each plan and each V(k) as they happen (the event stream), and a way to hand it a disturbance from another
thread. :class:`ObservedSession` is the session with those seams, overriding three of its hooks:

- ``_on_event`` (the controller's callback for every executed DES event): publishes the event, the plans and V(k)
  the run appended since, and makes disturbances handed over by :meth:`SessionRunner.inject` happen at the next
  physics step (scheduled at the current simulated time, exactly as the session schedules its own "after the K-th
  event" disturbances);
- ``_snapshot`` (the session's key moments: start, exceptions, after each operation, end): the picture goes to
  the API (stored as the run's artefacts), the plans and V(k) since are published;
- ``_supervise`` (a command's and a taught skill's): to see the run record the session fills while it runs.

Everything here runs on the session's worker thread except :meth:`SessionRunner.inject` (a lock-free deque).
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from app.errors import SketchbotInputError
from app.store.skills import SkillStore
from app.workcell.camera import png_bytes
from app.workcell.record import EventRecord, RunRecord
from app.workcell.scenarios import ScheduledDisturbance, Task, task
from app.workcell.session import Session, replay_on_supervisor, vision
from app.workcell.skills import SkillRecord
from app.workcell.teaching import InteractionManager, SessionWorkcell
from app.workcell.world import OBSTACLE_Z, TABLE_ID, WORKSPACE_X, WORKSPACE_Y, Disturbance, DisturbanceRecord

Listener = Callable[[str, dict[str, Any]], None]
#: A picture saved to the store: (moment, PNG bytes).
Picture = Callable[[str, bytes], None]


class Stopped(Exception):  # noqa: N818 - not an error: the server is stopping
    """Raised at the next DES event of a command whose session is being shut down (the server stops)."""


class ObservedSession(Session):
    """A :class:`Session` that tells a listener what happens while a command runs (module docstring)."""

    def __init__(self, task: Task, *, seed: int = 0) -> None:
        super().__init__(task, seed=seed)  # no snapshot_dir: pictures go to the API, not to files
        self.listener: Listener | None = None
        self.on_picture: Picture | None = None
        self.handed_over: deque[Disturbance] = deque()
        self.stopping = False  # set from another thread: the running command ends at its next event
        self._rec: RunRecord | None = None
        self._published_plans = 0
        self._published_v = 0
        self._published_events = 0

    # --- hooks of Session -------------------------------------------------------------------
    def _supervise(self, binding: Any, goal: Any, seen: Any, rec: RunRecord, again: Any, **kw: Any) -> None:  # type: ignore[override]
        self._rec = rec
        try:
            super()._supervise(binding, goal, seen, rec, again, **kw)
        finally:
            self._flush()
            self._rec = None

    def _on_event(self, ev: Any) -> None:  # type: ignore[override]
        try:
            # may raise to hand the operation back to the task level (an exception that changed the table)
            super()._on_event(ev)
        finally:  # the event is published either way, and handed-over disturbances are scheduled
            self._after_event(ev)

    def _after_event(self, ev: Any) -> None:
        if self.stopping:
            raise Stopped("the server is stopping")
        run = self._run
        while self.handed_over:
            d = self.handed_over.popleft()
            if d.kind == "push_obstacle" and not d.args:  # "in the arm's path": where the arm is now
                try:
                    d = self.push_obstacle_in_path()
                except SketchbotInputError as err:  # recorded like a scheduled disturbance the moment refused
                    self.world.disturbances.append(DisturbanceRecord(self.world.time, d, f"refused: {err.detail}"))
                    continue
                if run is not None:
                    run.triggers.append((d, "request"))
                continue
            if run is not None:
                run.triggers.append((d, "request"))
            self.world.schedule(self.world.time, d)  # the next physics step; refusals are recorded, not raised
        self._flush()
        if self.listener is not None and run is not None:
            k = len(self.controller.trace) - 1 - run.trace_start
            [record] = replay_on_supervisor([ev], run.op_of_event, run.trace_start + k)
            record = EventRecord(**{**record.model_dump(), "index": k})
            self.listener("des", record.model_dump())

    def push_obstacle_in_path(self) -> Disturbance:
        """Push a forearm across the arm's way, now: between the hand and the nearest object (the workspace centre
        when the hand holds something), at transit height, across that line, as the seed's Fig. 2.9 experiment
        (``grasp_orange``) places it; the first of a few places along the line that does not touch the arm."""
        w = self.world
        tcp = np.asarray(w.arm.tcp()[0][:2], dtype=float)
        goal = np.array([(WORKSPACE_X[0] + WORKSPACE_X[1]) / 2, 0.0])
        if self.controller.holding is None and w.objects:
            goal = min((np.asarray(w.position(o)[:2]) for o in w.objects), key=lambda p: float(np.linalg.norm(p - tcp)))
        last: SketchbotInputError | None = None
        for fraction, z in ((0.4, 0.24), (0.6, 0.24), (0.8, 0.24), (0.6, 0.32), (0.9, 0.16)):
            p = tcp + fraction * (goal - tcp)
            d = Disturbance("push_obstacle", (float(p[0]), float(p[1]), z, float(goal[0]), float(goal[1])))
            try:
                w.apply(d)
                return d
            except SketchbotInputError as err:
                last = err
        assert last is not None
        raise last

    def _snapshot(self, moment: str) -> None:  # type: ignore[override]
        self._flush()
        if self.on_picture is not None and self._run is not None:
            self.on_picture(moment, png_bytes(self.world))

    def _flush(self) -> None:
        """Publish the plans and V(k) values the run appended since the last flush."""
        rec, listen = self._rec, self.listener
        if rec is None or listen is None:
            return
        for plan in rec.plans[self._published_plans :]:
            listen("plan", plan.model_dump())
        self._published_plans = len(rec.plans)
        for v in rec.monitor[self._published_v :]:
            listen("v", v.model_dump())
        self._published_v = len(rec.monitor)
        seen = len(self.world.disturbances)
        for d in self.world.disturbances[self._published_events :]:
            listen(
                "disturbance",
                {"time": d.time, "disturbance": d.disturbance.kind, "args": list(d.disturbance.args), "note": d.note},
            )
        self._published_events = seen


class SessionRunner:
    """:class:`app.api.workcell_service.WorkcellRunner` over an :class:`ObservedSession`."""

    def __init__(self, scenario: str, seed: int, skills_dir: Path | None = None) -> None:
        """``skills_dir``: the data directory whose knowledge base (:class:`~app.store.SkillStore`) the session's
        conversation learns into and uses; None: the conversation is not offered."""
        self.task = task(scenario, seed)  # SketchbotInputError (422) for an unknown name
        self.scenario = scenario
        self.seed = seed
        self.session = ObservedSession(self.task, seed=seed)
        self.skills_dir = skills_dir
        self._cell: SessionWorkcell | None = None
        self._manager: InteractionManager | None = None
        self._skills: SkillStore | None = None

    def run(
        self, text: str, *, scripted: bool, listener: Listener, on_picture: Picture, conversation: bool = False
    ) -> dict[str, Any]:
        """A command (the chapter 2 pipeline), or with ``conversation`` an utterance to the interaction manager
        (chapter 3): its record is that of the command or skill the utterance ran (a bare one when it ran none:
        "yes", "done"), with the manager's ``reply`` (mode, status, text, the skill learned or used)."""
        s = self.session
        s.listener, s.on_picture = listener, on_picture
        s._published_plans = s._published_v = 0
        s._published_events = len(s.world.disturbances)
        try:
            if conversation:
                result = self._converse(text, scripted)
            else:
                result = s.run(text, None if scripted else ()).model_dump()
            while s.handed_over:  # handed over as the command ended, after its last event: done now
                d = s.handed_over.popleft()
                try:
                    done = self.disturb(d.kind, d.args)
                    note = f"after the command: {done['note']}"
                except SketchbotInputError as err:  # the moment made it impossible (the object is in the hand)
                    done, note = {"time": s.world.time, "disturbance": d.kind, "args": list(d.args)}, err.detail
                listener("disturbance", {**done, "note": note})
        finally:
            s.listener = s.on_picture = None
        return result

    def _converse(self, text: str, scripted: bool) -> dict[str, Any]:
        if self.skills_dir is None:
            raise SketchbotInputError("this session has no knowledge base to talk to: give commands instead")
        if self._manager is None:
            self._skills = SkillStore(self.skills_dir)
            self._cell = SessionWorkcell(self.session)
            self._manager = InteractionManager(self._cell, self._skills)
        cell = self._cell
        assert cell is not None
        cell.disturbances = None if scripted else ()
        ran = len(cell.records)
        reply = self._manager.say(text)  # SketchbotInputError (empty): refused, as a command would be
        if len(cell.records) > ran:
            record = cell.records[-1].model_dump()
        else:
            status = {"question": "question", "refused": "refused", "failed": "failed"}.get(reply.status, "succeeded")
            record = RunRecord(
                scenario=self.scenario, command=text, seed=self.seed, status=status,  # type: ignore[arg-type]
                message=reply.text, sim_start=self.session.world.time,
            ).model_dump()  # fmt: skip
        record["reply"] = {
            "mode": reply.mode,
            "status": reply.status,
            "text": reply.text,
            "skill": SkillRecord.of(reply.skill).model_dump() if reply.skill is not None else None,
        }
        return record

    def inject(self, kind: str, args: tuple[Any, ...]) -> None:
        """Thread-safe (no engine call): checked now, done by the worker at the running command's next event."""
        self.session.handed_over.append(self._disturbance(kind, args))

    def disturb(self, kind: str, args: tuple[Any, ...]) -> dict[str, Any]:
        s, w = self.session, self.session.world
        d = self._disturbance(kind, args)
        before = len(w.disturbances)
        if d.kind == "push_obstacle" and not d.args:
            d = s.push_obstacle_in_path()
        else:
            s.disturb(ScheduledDisturbance(d, trigger="request"))
        w.settle()
        r = w.disturbances[before] if len(w.disturbances) > before else None
        return {"time": w.time, "disturbance": kind, "args": list(d.args), "note": r.note if r is not None else "done"}

    def _disturbance(self, kind: str, args: tuple[Any, ...]) -> Disturbance:
        """The world's disturbance, its object ids checked now (a wrong id during a command would only be
        "refused" later, in the record). Reads only plain attributes of the world: safe off the worker thread."""
        w = self.session.world
        ids = [a for a in args if isinstance(a, str)]
        if kind == "remove_obstacle":
            if ids and ids[0] not in w.obstacles:
                known = ", ".join(w.obstacles) or "none is in"
                raise SketchbotInputError(f"no obstacle {ids[0]!r} (obstacles: {known})", field="object")
        else:
            for oid in ids:
                if oid not in w.objects:
                    raise SketchbotInputError(
                        f"no object {oid!r} in this workcell; objects: {', '.join(w.objects)}", field="object"
                    )
        if kind == "push_obstacle" and args:
            x, y = args
            if not (WORKSPACE_X[0] <= x <= WORKSPACE_X[1] and WORKSPACE_Y[0] <= y <= WORKSPACE_Y[1]):
                raise SketchbotInputError(
                    f"({x:.2f}, {y:.2f}) is outside the workspace x {WORKSPACE_X}, y {WORKSPACE_Y}", field="x"
                )
            return Disturbance(kind, (float(x), float(y), OBSTACLE_Z))
        return Disturbance(kind, tuple(args))

    def state(self) -> dict[str, Any]:
        w = self.session.world
        seen = vision(w)
        objects = [
            {
                "id": o.id,
                "shape": o.attributes.shape,
                "colour": o.attributes.colour,
                "size": o.attributes.size,
                "words": o.attributes.describe(),
                "position": [round(float(v), 4) for v in o.position],
            }
            for o in seen.objects.values()
            if o.id != TABLE_ID
        ]
        return {
            "time": w.time,
            "objects": objects,
            "facts": sorted(map(str, seen.facts)),
            "obstacles": list(w.obstacles),
        }

    def png(self, view: str) -> bytes:
        return png_bytes(self.session.world, view)

    def stop(self) -> None:
        """Thread-safe: end the running command at its next DES event (the server is stopping)."""
        self.session.stopping = True

    def close(self) -> None:
        self.session.close()
        if self._skills is not None:
            self._skills.close()
