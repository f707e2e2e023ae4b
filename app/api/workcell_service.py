"""Live workcell sessions behind ``/api/workcell``: one physics world per session, driven from a worker thread of
its own (the world itself lives in a process of its own: :mod:`app.api.workcell_process`).

A session is built from a named scenario (:mod:`app.workcell.scenarios`) and lives until it is closed, or has been
idle for ``idle_timeout_s``. Physics is CPU-bound for seconds, and pybullet is not to be driven from two threads,
so everything that touches a session's world — building it, a command, a disturbance, perception, a camera
picture — runs on that session's one worker thread, never on the event loop. Consequences:

- **One command at a time per session.** A command while another runs is refused with 409 and the running
  command named (the session runner answers the same way, ``status = "busy"``); the client waits for the
  ``command_finished`` event. Commands are not queued: a queued "pick up the red block" would be grounded in a
  world that the running command is still changing.
- **Disturbances during a command** are handed to the running simulation (thread-safe) and happen at its next
  step; with no command running they happen at once and the world settles.
- **Reads during a command** (state, camera) are answered from what the worker last published: the facts and
  the picture of the last key moment (start, exception, after each operation), and, while someone follows the
  event stream, one taken at a DES event at most every :data:`PICTURE_EVERY_S` of wall time (a render costs
  about 0.2 s), so a read never waits for a command.
- **Bounded:** at most ``max_sessions`` live sessions (beyond: 429 with Retry-After).

Every session is a run in :class:`~app.store.WorkcellStore`: the scenario, the seed, every request with its
outcome (a command's :class:`~app.workcell.record.RunRecord`), a summary record, and camera snapshots (the start
and the end of every command).

Events: each session has one stream, numbered from 0 (SSE ``id``); a subscriber gets every event from the one
after ``Last-Event-ID`` (the whole history kept, up to ``events_kept``), then the live ones, until the session
closes (``closed``). Kinds: ``opened``, ``command_started``, ``des`` (a DES event the controller executed), ``plan``,
``v`` (V(k) after a subtask), ``disturbance``, ``camera`` (a new picture), ``command_finished``, ``closed``.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import time
from collections import deque
from collections.abc import AsyncIterator, Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

from app.errors import BusyError, ConflictError, NotFoundError, SketchbotError, SketchbotInputError
from app.store import WorkcellStore

log = logging.getLogger("sketchbot.workcell")

#: Least wall time between two pictures the worker takes during a command (a 320×240 render is about 0.2 s).
PICTURE_EVERY_S = 1.0
VIEWS = ("front", "side", "top")
#: A followed event stream with nothing running ends after this many quiet seconds (the client reconnects), so
#: no connection is held for ever and a stream is never silent for long behind a proxy.
QUIET_S = 10.0


class WorkcellRunner(Protocol):
    """What the service needs of one session's world (:class:`app.api.workcell_runner.SessionRunner`).
    Every method but :meth:`inject` runs on the session's worker thread."""

    scenario: str
    seed: int

    def run(
        self,
        text: str,
        *,
        scripted: bool,
        listener: Callable[[str, dict[str, Any]], None],
        on_picture: Callable[[str, bytes], None],
        conversation: bool = False,
    ) -> dict[str, Any]:
        """Run one command to its end; the run record as JSON. ``listener(kind, payload)`` hears each
        ``des`` / ``plan`` / ``v`` / ``disturbance`` as it happens, ``on_picture(moment, png)`` gets the pictures
        of its key moments (start, exceptions, after each operation, end); both on the worker thread.
        ``conversation``: the text goes to the interaction manager (chapter 3); the record has its ``reply``."""
        ...

    def inject(self, kind: str, args: tuple[Any, ...]) -> None:
        """Thread-safe: make the disturbance happen at the running command's next simulation step."""
        ...

    def disturb(self, kind: str, args: tuple[Any, ...]) -> dict[str, Any]:
        """With no command running: do it now and let the world settle; what happened (DisturbanceOut JSON)."""
        ...

    def state(self) -> dict[str, Any]:
        """time, objects and facts perceived now."""
        ...

    def png(self, view: str) -> bytes: ...

    def stop(self) -> None:
        """Thread-safe: end the running command soon (the server is stopping)."""
        ...

    def close(self) -> None: ...


@dataclass
class LiveSession:
    id: str
    scenario: str
    seed: int
    created_at: str
    runner: WorkcellRunner
    executor: ThreadPoolExecutor
    events: deque[dict[str, Any]]
    next_seq: int = 0
    subscribers: list[asyncio.Queue[dict[str, Any] | None]] = field(default_factory=list)
    running: str | None = None  # the command running now
    running_request: int | None = None
    last_used: float = field(default_factory=time.monotonic)
    closed: bool = False
    requests: int = 0
    last_record: dict[str, Any] | None = None
    last_plan: dict[str, Any] | None = None
    last_monitor: list[dict[str, Any]] = field(default_factory=list)
    # published by the worker, read by the event loop (replaced whole, never mutated)
    state: dict[str, Any] = field(default_factory=dict)
    pictures: dict[str, bytes] = field(default_factory=dict)
    picture_at: float = 0.0


class WorkcellService:
    def __init__(
        self,
        store: WorkcellStore,
        open_runner: Callable[[str, int], WorkcellRunner],
        *,
        max_sessions: int = 4,
        idle_timeout_s: float = 600.0,
        events_kept: int = 5000,
        scenario_names: tuple[str, ...] = (),
    ) -> None:
        self.store = store
        self.open_runner = open_runner
        self.max_sessions = max_sessions
        self.idle_timeout_s = idle_timeout_s
        self.events_kept = events_kept
        self.scenario_names = scenario_names
        self._sessions: dict[str, LiveSession] = {}
        self._opening = 0  # sessions being built: they hold a slot too
        self._reaper: asyncio.Task[None] | None = None

    # --- life cycle -------------------------------------------------------------------------
    async def start(self) -> None:
        """Runs left live by a process that stopped are closed (their worlds are gone); leftovers swept."""
        await asyncio.to_thread(self.store.close_live_runs)
        await asyncio.to_thread(self.store.sweep)
        self._reaper = asyncio.get_running_loop().create_task(self._reap())

    def shutdown(self) -> None:
        if self._reaper is not None:
            self._reaper.cancel()
        for live in list(self._sessions.values()):
            self._end_stream(live, "the server is stopping")
            live.runner.stop()  # a running command ends at its next event, so the thread ends soon
            live.executor.submit(_quietly, live.runner.close)
            live.executor.shutdown(wait=False)
        self._sessions.clear()

    async def _reap(self) -> None:
        period = max(0.5, min(30.0, self.idle_timeout_s / 4))
        while True:
            await asyncio.sleep(period)
            now = time.monotonic()
            for live in list(self._sessions.values()):
                if live.running is None and now - live.last_used > self.idle_timeout_s:
                    log.info("closing workcell session %s: idle for %.0f s", live.id, now - live.last_used)
                    with contextlib.suppress(SketchbotError):
                        await self.close(live.id, reason=f"idle for more than {self.idle_timeout_s:g} s")

    @property
    def live_count(self) -> int:
        return len(self._sessions)

    # --- sessions ---------------------------------------------------------------------------
    async def open(self, scenario: str, seed: int) -> LiveSession:
        if self.scenario_names and scenario not in self.scenario_names:
            raise SketchbotInputError(
                f"unknown workcell scenario {scenario!r}; known: {', '.join(self.scenario_names)}",
                field="scenario",
            )
        if len(self._sessions) + self._opening >= self.max_sessions:
            raise BusyError(
                f"all {self.max_sessions} workcell sessions are in use; close one (DELETE) or try again later",
                retry_after_s=30,
            )
        self._opening += 1
        try:
            session_id = self.store.new_id()
            executor = ThreadPoolExecutor(max_workers=1, thread_name_prefix=f"workcell-{session_id[:6]}")
            loop = asyncio.get_running_loop()
            runner: WorkcellRunner | None = None
            try:
                runner = await loop.run_in_executor(executor, self.open_runner, scenario, seed)
                built = runner
                state, picture = await loop.run_in_executor(executor, lambda: (built.state(), built.png("front")))
                row = await asyncio.to_thread(
                    self.store.create_run,
                    scenario,
                    seed,
                    {"scenario": scenario, "seed": seed, "commands": []},
                    session_id,
                )
                await asyncio.to_thread(self.store.add_snapshot, session_id, "start", picture)
            except BaseException:
                if runner is not None:
                    executor.submit(_quietly, runner.close)
                executor.shutdown(wait=False)
                raise
        finally:
            self._opening -= 1
        live = LiveSession(
            session_id,
            scenario,
            seed,
            row.created_at,
            runner,
            executor,
            deque(maxlen=self.events_kept),
            state=state,
            pictures={"front": picture},
        )
        self._sessions[session_id] = live
        self._publish(live, "opened", {"scenario": scenario, "seed": seed, **state})
        return live

    def get(self, session_id: str) -> LiveSession:
        live = self._sessions.get(session_id)
        if live is None:
            try:
                self.store.get_run(session_id)
            except NotFoundError:
                raise NotFoundError(f"no workcell session {session_id!r}") from None
            raise NotFoundError(
                f"workcell session {session_id} is closed; its run is at /api/workcell/runs/{session_id}",
                run=f"/api/workcell/runs/{session_id}",
            )
        live.last_used = time.monotonic()
        return live

    async def close(self, session_id: str, reason: str = "closed by request") -> None:
        live = self.get(session_id)
        if live.running is not None:
            raise ConflictError(f"workcell session {session_id} is running {live.running!r}; close it when it ends")
        self._sessions.pop(session_id, None)
        live.closed = True
        loop = asyncio.get_running_loop()
        await loop.run_in_executor(live.executor, _quietly, live.runner.close)
        live.executor.shutdown(wait=False)
        await asyncio.to_thread(self.store.close_run, session_id)
        self._end_stream(live, reason)

    # --- commands ---------------------------------------------------------------------------
    async def submit(
        self, session_id: str, text: str, *, scripted: bool, conversation: bool = False
    ) -> tuple[LiveSession, int, asyncio.Future]:
        """Start a command (409 if one runs); its request number and a future of its run record. ``conversation``:
        the text is said to the session's interaction manager (chapter 3), the record carries its ``reply``."""
        live = self.get(session_id)
        if live.running is not None:
            raise ConflictError(
                f"a command is running in workcell session {session_id}: {live.running!r}; send the next one after "
                "its command_finished event (disturbances are accepted meanwhile)",
                running=live.running,
            )
        live.running = text  # claimed before the first await: a second command now gets 409
        try:
            body = {"text": text, "scripted": scripted, **({"conversation": True} if conversation else {})}
            n = await asyncio.to_thread(self.store.add_request, session_id, "command", body)
        except BaseException:
            live.running = None
            raise
        live.running_request = n
        live.requests = n
        loop = asyncio.get_running_loop()
        self._publish(live, "command_started", {"request": n, "text": text, "scripted": scripted})
        future = loop.run_in_executor(live.executor, self._run_command, live, n, text, scripted, conversation, loop)
        task = loop.create_task(self._finish_command(live, n, text, future))
        task.add_done_callback(_retrieve)  # with wait=false nobody awaits it: its error is in the record
        return live, n, task

    def _run_command(
        self, live: LiveSession, n: int, text: str, scripted: bool, conversation: bool, loop: asyncio.AbstractEventLoop
    ) -> dict[str, Any]:
        """On the worker thread: the command, with every event published as it happens."""

        def listener(kind: str, payload: dict[str, Any]) -> None:
            loop.call_soon_threadsafe(self._publish, live, kind, payload)
            # a live picture between key moments only for someone watching the stream (a render is ~0.2 s)
            if kind == "des" and live.subscribers and time.monotonic() - live.picture_at >= PICTURE_EVERY_S:
                self._take_picture(live, loop)

        def on_picture(moment: str, png: bytes) -> None:
            self._take_picture(live, loop, png, moment)
            try:  # a key moment of the run: kept as its artefact
                self.store.add_snapshot(live.id, f"c{n}-{moment}"[:64], png)
            except SketchbotError as exc:
                log.error("could not keep a snapshot of workcell session %s: %s", live.id, exc.detail)

        record = live.runner.run(
            text, scripted=scripted, listener=listener, on_picture=on_picture, conversation=conversation
        )
        live.state = live.runner.state()
        return record

    def _take_picture(
        self, live: LiveSession, loop: asyncio.AbstractEventLoop, png: bytes | None = None, moment: str = ""
    ) -> None:
        """On the worker thread: the live picture and state for reads during a command; a ``camera`` event."""
        live.pictures = {"front": png if png is not None else live.runner.png("front")}
        live.picture_at = time.monotonic()
        live.state = live.runner.state()
        event = {"time": live.state.get("time", 0.0), "moment": moment, "facts": live.state.get("facts", [])}
        loop.call_soon_threadsafe(self._publish, live, "camera", event)

    async def _finish_command(self, live: LiveSession, n: int, text: str, future: asyncio.Future) -> dict[str, Any]:
        """Record and publish how the command ended; its run record (or its error raised again, once recorded)."""
        error: SketchbotError | None = None
        try:
            record = await future
        except SketchbotError as exc:  # refused on the worker (the session answers bad commands in the record),
            # or the session's physics process was lost (5xx): the command failed
            status = "failed" if exc.status >= 500 else "refused"
            error, record = exc, self._bare_record(live, text, status, exc.detail)
        except Exception:
            if not live.closed:  # else: stopped at shutdown, on purpose
                log.exception("workcell command %d of session %s failed", n, live.id)
            message = "the command failed inside the server; it has been logged"
            error = SketchbotError(message, title="Internal error")
            record = self._bare_record(live, text, "failed", message)
        live.last_record = record
        if record.get("plans"):
            live.last_plan = record["plans"][-1]
        live.last_monitor = list(record.get("monitor") or [])
        try:
            await asyncio.to_thread(self._record_command, live, n, record)
        except SketchbotError as exc:  # the store is unavailable: the session goes on, the client is told
            log.error("could not record command %d of workcell session %s: %s", n, live.id, exc.detail)
        finally:
            # not running any more and command_finished published in one step (no await between): a stream
            # that starts now either has command_finished in its history or sees the command still running
            live.running = None
            live.running_request = None
            live.last_used = time.monotonic()
        self._publish(
            live,
            "command_finished",
            {
                "request": n,
                "status": record.get("status"),
                "message": record.get("message", ""),
                "question": record.get("question"),
                "goal_holds": record.get("goal_holds", {}),
                "sim_seconds": record.get("sim_seconds"),
                "wall_seconds": record.get("wall_seconds"),
                "replans": record.get("replans", 0),
                "exceptions": record.get("exceptions", 0),
                "record": f"/api/workcell/runs/{live.id}",
                **({"reply": record["reply"]} if "reply" in record else {}),
            },
        )
        if error is not None:
            raise error
        return record

    @staticmethod
    def _bare_record(live: LiveSession, text: str, status: str, message: str) -> dict[str, Any]:
        """A run record for a command that ended before the session could write its own."""
        from app.workcell.record import RunRecord

        return RunRecord(
            scenario=live.scenario,
            command=text,
            seed=live.seed,
            status=status,  # type: ignore[arg-type]
            message=message,
        ).model_dump()

    def _record_command(self, live: LiveSession, n: int, record: dict[str, Any]) -> None:
        self.store.finish_request(live.id, n, record)
        self._save_summary(live)

    def _save_summary(self, live: LiveSession) -> None:
        """The run's record: scenario, seed and one line per request (the full outcomes are the requests')."""
        for _ in range(5):  # another writer (a second process on the same run) bumped it: read and merge again
            row = self.store.get_run(live.id)
            summary = {
                "scenario": live.scenario,
                "seed": live.seed,
                "commands": [
                    {
                        "n": r.n,
                        "kind": r.kind,
                        **r.body,
                        "status": (r.outcome or {}).get("status") if r.kind == "command" else "done",
                    }
                    for r in self.store.requests(live.id)
                ],
                "facts": live.state.get("facts", []),
                "time": live.state.get("time", 0.0),
            }
            try:
                self.store.save_record(live.id, summary, expected_version=row.version)
                return
            except ConflictError:
                continue

    # --- disturbances -----------------------------------------------------------------------
    async def disturb(self, session_id: str, kind: str, args: tuple[Any, ...]) -> tuple[int, str, dict[str, Any]]:
        """(request number, "now" | "during the running command", what happened)."""
        live = self.get(session_id)
        loop = asyncio.get_running_loop()
        body = {"kind": kind, "args": list(args)}
        if live.running is not None:
            n = await asyncio.to_thread(self.store.add_request, session_id, "disturbance", body)
            live.runner.inject(kind, args)  # validated by the world when it happens; the record says how it went
            outcome = {"note": f"handed to the running command ({live.running!r}); it happens at its next step"}
            await asyncio.to_thread(self.store.finish_request, session_id, n, outcome)
            return n, "during the running command", outcome

        def now() -> dict[str, Any]:
            done = live.runner.disturb(kind, args)  # SketchbotInputError for an unknown object etc.
            self._take_picture(live, loop)
            return done

        # the worker does one thing at a time: a command given meanwhile starts after it, in the same world
        outcome = await loop.run_in_executor(live.executor, now)
        n = await asyncio.to_thread(self.store.add_request, session_id, "disturbance", body)
        await asyncio.to_thread(self.store.finish_request, session_id, n, outcome)
        live.requests = n
        self._publish(live, "disturbance", outcome)
        return n, "now", outcome

    # --- reading ----------------------------------------------------------------------------
    async def camera(self, session_id: str, view: str) -> bytes:
        live = self.get(session_id)
        if view not in VIEWS:
            raise SketchbotInputError(f"unknown camera view {view!r}; known: {', '.join(VIEWS)}")
        if live.running is not None:  # the worker is busy: the last picture it took
            picture = live.pictures.get(view)
            if picture is not None:
                return picture
            raise ConflictError(
                f"the {view} camera is not rendered while a command runs; the front view is (retry after it ends)"
            )
        loop = asyncio.get_running_loop()
        picture = await loop.run_in_executor(live.executor, live.runner.png, view)
        if view == "front":
            live.pictures = {"front": picture}
        return picture

    async def refresh_state(self, live: LiveSession) -> dict[str, Any]:
        if live.running is None:
            live.state = await asyncio.get_running_loop().run_in_executor(live.executor, live.runner.state)
        return live.state

    def events(self, session_id: str, after: int | None, *, follow: bool) -> AsyncIterator[dict[str, Any]]:
        live = self.get(session_id)
        return self._follow(live, after, follow)

    async def _follow(self, live: LiveSession, after: int | None, follow: bool) -> AsyncIterator[dict[str, Any]]:
        """The events after ``after``, then the live ones: until the running command's ``command_finished``
        (none running: the stream ends after the history), or with ``follow`` until the session closes or has been
        quiet (no command, no event) for :data:`QUIET_S` — an EventSource reconnects and resumes by its event id."""
        q: asyncio.Queue[dict[str, Any] | None] = asyncio.Queue()
        history = [e for e in live.events if after is None or e["seq"] > after]
        closed = live.closed
        if not closed:
            live.subscribers.append(q)
        try:
            for event in history:
                yield event
            if closed or (not follow and live.running is None):
                return
            while True:
                try:
                    wait = None if live.running is not None or not follow else QUIET_S
                    event = await asyncio.wait_for(q.get(), timeout=wait)
                except TimeoutError:
                    if live.running is None:
                        return  # quiet: the client reconnects (retry) and resumes after its last event id
                    continue
                if event is None:
                    return
                yield event
                if not follow and event["kind"] == "command_finished":
                    return
        finally:
            if q in live.subscribers:
                live.subscribers.remove(q)

    def _publish(self, live: LiveSession, kind: str, payload: dict[str, Any]) -> None:
        """On the event loop only. A plan and V(k) are also kept for GET state."""
        if live.closed and kind != "closed":
            return
        if kind == "plan":
            live.last_plan = payload
        elif kind == "v":
            live.last_monitor = [*live.last_monitor, payload] if live.running else [payload]
        elif kind == "command_started":
            live.last_monitor = []
        event = {**payload, "seq": live.next_seq, "kind": kind}
        live.next_seq += 1
        live.events.append(event)
        for q in live.subscribers:
            q.put_nowait(event)

    def _end_stream(self, live: LiveSession, reason: str) -> None:
        live.closed = True
        self._publish(live, "closed", {"reason": reason, "record": f"/api/workcell/runs/{live.id}"})
        for q in live.subscribers:
            q.put_nowait(None)
        live.subscribers.clear()


def open_session_runner(scenario: str, seed: int, skills_dir: Path | None = None) -> WorkcellRunner:
    """The real runner; imported here so that the app starts without loading the physics engine."""
    from app.api.workcell_runner import SessionRunner

    return SessionRunner(scenario, seed, skills_dir)


def scenario_list() -> list[dict[str, Any]]:
    """The named scenarios (:mod:`app.workcell.scenarios`) for the page's picker; seeded ones shown at seed 0."""
    from app.workcell.scenarios import GENERATORS, TASKS, task

    out = []
    for name in [*TASKS, *GENERATORS]:
        t = task(name, 0)
        out.append(
            {
                "name": name,
                "summary": t.summary,
                "command": t.command,
                "seeded": name in GENERATORS,
                "objects": [o.id for o in t.scenario.objects],
            }
        )
    return out


def _retrieve(task: asyncio.Future[Any]) -> None:
    if not task.cancelled():
        task.exception()


def _quietly(fn: Callable[[], object]) -> None:
    try:
        fn()
    except Exception:  # closing a world that failed half-way: nothing more to do
        log.exception("closing a workcell world failed")


__all__ = ["LiveSession", "WorkcellRunner", "WorkcellService", "open_session_runner", "scenario_list"]
