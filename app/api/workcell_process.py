"""Each live workcell session's physics in a process of its own: :class:`ProcessRunner`.

Why a process and not the worker thread alone: pybullet and the controller are CPU-bound Python for seconds, and
a CPU-bound thread in the server's process makes every other thread pay for the GIL. Each time a request's
thread gives the GIL up (a socket read, a hand-over between the event loop and a thread) it waits up to the
interpreter's switch interval (5 ms) to get it back, and a request takes dozens of such turns: measured on this
machine with one castle running in the server's process, ``/api/health`` took 0.1–0.3 s (0.57 s once in CI),
against 0.02–0.03 s with the switch interval cut to 0.5 ms. In a process of its own the session's physics shares
nothing with the server but a pipe, sessions run on separate cores, and a crash inside the physics engine ends
that one session (its command is recorded as failed), not the server.

:class:`ProcessRunner` is a :class:`~app.api.workcell_service.WorkcellRunner`: the service still drives it from the
session's worker thread, which now only waits on the pipe. The child process holds an
:class:`~app.api.workcell_runner.SessionRunner`:

- its main thread runs what the service asks for, one thing at a time (a command, a disturbance, state, a picture);
- its reader thread takes what must not wait for a running command: a disturbance handed to it (``inject``,
  checked at once and answered), ``stop``, and ``state`` / ``png`` asked for during a command, which the command
  answers at its next DES event (pybullet is driven from the main thread only).

Messages are tuples over a :func:`multiprocessing.Pipe`. Errors cross as (class, detail, attributes) and are raised
again in the server as the same :class:`~app.errors.SketchbotError` class (a question stays a question); any other
error crosses as its traceback text and is raised as :class:`PhysicsProcessError`.

Processes start from a fork server that has imported the workcell and loaded the language model once
(:mod:`app.api.workcell_preload`; the one fork server of :mod:`app.api.forkserver`, shared with the generation
workers), so a session starts in a fraction of a second; where there is no fork server (Windows) they are spawned.
"""

from __future__ import annotations

import contextlib
import itertools
import logging
import multiprocessing
import queue
import signal
import threading
from collections import deque
from collections.abc import Callable
from concurrent.futures import Future
from concurrent.futures import TimeoutError as FutureTimeout
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any

from app.api.forkserver import ensure_running, process_context
from app.errors import SketchbotError, UnavailableError, pack_error, unpack_error

log = logging.getLogger("sketchbot.workcell")

#: The longest wait for an answer of the physics process (a picture asked for during a command is answered at
#: the command's next DES event, well under a second; building a world takes about a second).
ANSWER_TIMEOUT_S = 120.0
#: How long a closing process may take before it is killed.
CLOSE_TIMEOUT_S = 5.0

Listener = Callable[[str, dict[str, Any]], None]
Picture = Callable[[str, bytes], None]


class PhysicsProcessError(SketchbotError):
    """An error inside a session's physics process that is not one sketchbot raises on purpose (a bug): its
    traceback is logged by the server; the client is told the command failed."""


def _context() -> multiprocessing.context.BaseContext:
    return process_context()  # the fork server shared with the generation workers, with both preloads


# --- errors across the pipe -----------------------------------------------------------------------
def _pack_error(exc: BaseException) -> tuple[Any, ...]:
    from app.api.workcell_runner import Stopped

    if isinstance(exc, Stopped):  # the server is stopping: not an error to log
        return ("stopped", str(exc))
    return pack_error(exc)


def _unpack_error(packed: tuple[Any, ...]) -> Exception:
    if packed[0] == "stopped":
        from app.api.workcell_runner import Stopped

        return Stopped(packed[1])
    err = unpack_error(packed)
    if err is not None:
        return err
    _, name, text = packed
    log.error("the physics process of a workcell session failed:\n%s", text)
    return PhysicsProcessError(f"{name} inside the physics process", title="Internal error")


# --- the child --------------------------------------------------------------------------------------
def _serve(conn: Connection, scenario: str, seed: int, skills_dir: Path | None = None) -> None:
    """The physics process: one :class:`SessionRunner`, driven by the messages of the server (module docstring)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the server's to handle: it stops and closes us
    from app.api.workcell_runner import SessionRunner

    send_lock = threading.Lock()

    def send(message: tuple[Any, ...]) -> None:
        with send_lock:
            conn.send(message)

    try:
        runner = SessionRunner(scenario, seed, skills_dir)
    except BaseException as exc:  # an unknown scenario (422), or a world that cannot be built
        send(("failed", 0, _pack_error(exc)))
        return
    send(("ready",))

    work: queue.Queue[tuple[Any, ...]] = queue.Queue()
    during_command: deque[tuple[Any, ...]] = deque()  # state / png asked for while a command runs
    running_lock = threading.Lock()
    running = False

    def answer(message: tuple[Any, ...]) -> None:
        _, call_id, method, args = message
        try:
            send(("reply", call_id, getattr(runner, method)(*args)))
        except BaseException as exc:
            send(("failed", call_id, _pack_error(exc)))

    def answer_waiting() -> None:
        while during_command:
            answer(during_command.popleft())

    def read() -> None:
        while True:
            try:
                message = conn.recv()
            except (EOFError, OSError):  # the server is gone: end the command and close
                runner.stop()
                work.put(("close",))
                return
            kind = message[0]
            if kind == "stop":
                runner.stop()
            elif kind == "call" and message[2] == "inject":  # thread-safe by design: checked and queued now
                answer(message)
            elif kind == "call" and message[2] in ("state", "png"):
                with running_lock:
                    if running:
                        during_command.append(message)
                        continue
                work.put(message)
            else:
                work.put(message)
                if kind == "close":
                    return

    threading.Thread(target=read, name="workcell-pipe", daemon=True).start()

    while True:
        message = work.get()
        kind = message[0]
        if kind == "close":
            with contextlib.suppress(Exception):
                runner.close()
            with contextlib.suppress(OSError):
                send(("closed",))
            return
        if kind == "call":
            answer(message)
            continue
        _, call_id, text, scripted, conversation = message  # "run"

        def listener(event_kind: str, payload: dict[str, Any]) -> None:
            send(("event", event_kind, payload))
            if event_kind == "des":
                answer_waiting()

        def on_picture(moment: str, png: bytes) -> None:
            send(("picture", moment, png))

        with running_lock:
            running = True
        try:
            result = runner.run(
                text, scripted=scripted, listener=listener, on_picture=on_picture, conversation=conversation
            )
            done: tuple[Any, ...] = ("reply", call_id, result)
        except BaseException as exc:
            done = ("failed", call_id, _pack_error(exc))
        finally:
            with running_lock:
                running = False
        answer_waiting()
        send(done)


# --- the server's side ------------------------------------------------------------------------------
class ProcessRunner:
    """A :class:`~app.api.workcell_service.WorkcellRunner` whose world lives in a process of its own."""

    def __init__(
        self,
        scenario: str,
        seed: int,
        *,
        skills_dir: Path | None = None,
        context: multiprocessing.context.BaseContext | None = None,
    ):
        self.scenario = scenario
        self.seed = seed
        ctx = context or _context()
        self._conn, child_end = ctx.Pipe()
        self._process = ctx.Process(
            target=_serve, args=(child_end, scenario, seed, skills_dir), name=f"workcell-{scenario}", daemon=True
        )
        self._process.start()
        child_end.close()
        self._ids = itertools.count(1)
        self._waiting: dict[int, Future[Any]] = {}
        self._lock = threading.Lock()
        self._send_lock = threading.Lock()
        self._join_lock = threading.Lock()
        self._command: queue.Queue[tuple[Any, ...]] | None = None  # the running command's events
        self._dead: str | None = None
        try:
            first = self._conn.recv() if self._conn.poll(ANSWER_TIMEOUT_S) else ("failed", 0, None)
        except (EOFError, OSError):
            first = ("failed", 0, None)
        if first[0] != "ready":
            self._end_process()
            if first[2] is not None:
                raise _unpack_error(first[2])
            raise UnavailableError(f"the physics process for workcell scenario {scenario!r} did not start")
        self._reader = threading.Thread(target=self._read, name="workcell-pipe", daemon=True)
        self._reader.start()

    @property
    def pid(self) -> int | None:
        return self._process.pid

    # --- the pipe -----------------------------------------------------------------------------
    def _read(self) -> None:
        """The only reader of the pipe: answers go to their callers, a command's events to :meth:`run`."""
        while True:
            try:
                message = self._conn.recv()
            except (EOFError, OSError):
                self._died()
                return
            kind = message[0]
            if kind in ("event", "picture"):
                if self._command is not None:
                    self._command.put(message)
            elif kind in ("reply", "failed"):
                with self._lock:
                    waiter = self._waiting.pop(message[1], None)
                if waiter is not None:
                    if kind == "reply":
                        waiter.set_result(message[2])
                    else:
                        waiter.set_exception(_unpack_error(message[2]))
            elif kind == "closed":
                self._died("closed")
                return

    def _join(self, timeout: float) -> None:
        """Wait for the process to end. One thread at a time: a fork server's child reports its exit code once,
        over a pipe, and a second thread waiting meanwhile reads nothing and records 255 (the reader thread seeing
        the pipe close and :meth:`close` both wait)."""
        with self._join_lock:
            self._process.join(timeout=timeout)

    def _died(self, why: str | None = None) -> None:
        if why is None:  # the pipe broke: the process ended, or is ending; its exit code says how
            self._join(1.0)
        code = self._process.exitcode
        self._dead = why or f"the physics process of this workcell session ended (exit code {code})"
        with self._lock:
            waiting, self._waiting = list(self._waiting.values()), {}
        for waiter in waiting:  # a running command's too: its run() ends with this error
            waiter.set_exception(self._gone())

    def _gone(self) -> SketchbotError:
        return UnavailableError(
            f"{self._dead}; close this session and open a new one", title="Workcell session lost", retry_after_s=1
        )

    def _send(self, message: tuple[Any, ...]) -> None:
        if self._dead is not None:
            raise self._gone()
        try:
            with self._send_lock:
                self._conn.send(message)
        except (OSError, ValueError):
            raise self._gone() from None

    def _ask(self, kind: str, *body: Any) -> Future[Any]:
        """Send ``(kind, call id, *body)``; the future of its answer ("call": a method's, "run": a command's)."""
        call_id = next(self._ids)
        waiter: Future[Any] = Future()
        with self._lock:
            self._waiting[call_id] = waiter
        try:
            self._send((kind, call_id, *body))
        except SketchbotError:
            with self._lock:
                self._waiting.pop(call_id, None)
            raise
        return waiter

    def _call(self, method: str, *args: Any) -> Any:
        try:
            return self._ask("call", method, args).result(timeout=ANSWER_TIMEOUT_S)
        except FutureTimeout:
            raise UnavailableError(f"the physics process did not answer {method} in {ANSWER_TIMEOUT_S:g} s") from None

    # --- WorkcellRunner -----------------------------------------------------------------------
    def run(
        self, text: str, *, scripted: bool, listener: Listener, on_picture: Picture, conversation: bool = False
    ) -> dict[str, Any]:
        events: queue.Queue[tuple[Any, ...]] = queue.Queue()
        self._command = events
        try:
            done = self._ask("run", text, scripted, conversation)
            # the reader thread queues the command's events and then resolves its answer (or, the process lost,
            # its error), in the pipe's order: "done" comes after the last event
            done.add_done_callback(lambda _: events.put(("done",)))
            while True:
                kind, *body = events.get()
                if kind == "event":
                    listener(*body)
                elif kind == "picture":
                    on_picture(*body)
                else:
                    return done.result()
        finally:
            self._command = None

    def inject(self, kind: str, args: tuple[Any, ...]) -> None:
        self._call("inject", kind, args)

    def disturb(self, kind: str, args: tuple[Any, ...]) -> dict[str, Any]:
        return self._call("disturb", kind, args)

    def state(self) -> dict[str, Any]:
        return self._call("state")

    def png(self, view: str) -> bytes:
        return self._call("png", view)

    def stop(self) -> None:
        with contextlib.suppress(SketchbotError):
            self._send(("stop",))

    def close(self) -> None:
        with contextlib.suppress(SketchbotError):
            self._send(("close",))
        self._end_process()

    def _end_process(self) -> None:
        self._join(CLOSE_TIMEOUT_S)
        if self._process.is_alive():
            log.warning("workcell process %s did not close in %g s: killed", self._process.pid, CLOSE_TIMEOUT_S)
            self._process.kill()
            self._join(CLOSE_TIMEOUT_S)
        with contextlib.suppress(OSError):
            self._conn.close()


def open_process_runner(scenario: str, seed: int, skills_dir: Path | None = None) -> ProcessRunner:
    return ProcessRunner(scenario, seed, skills_dir=skills_dir)


def warm_up() -> None:
    """Start the fork server now (it imports the workcell and loads the language model, about 6 s), so that the
    first session opened does not wait for it. Blocking: call it off the event loop."""
    ensure_running()


__all__ = ["PhysicsProcessError", "ProcessRunner", "open_process_runner", "warm_up"]
