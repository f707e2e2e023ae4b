"""Where a scene's generation runs: a :class:`GenerationExecutor`, behind which the service does not care.

- :class:`ThreadExecutor` runs the pipeline in the calling thread, in the server's process (debugging,
  profiling, and the tests that hand the service a stand-in pipeline object).
- :class:`ProcessExecutor` (the default) keeps ``workers`` long-lived worker processes, each with one warmed
  pipeline (spaCy model, library, solvers loaded once at process start), so N workers use N cores. In one
  process, CPU-bound generation threads share one core through the GIL, and every request the event loop answers
  meanwhile waits its turn for it (app/api/workcell_process.py measured the same for the workcell's physics).

Who writes the revision: **the worker computes, the server commits.** A worker gets a
:class:`GenerationTask` (text, seed, the edits in effect, the base revision's state by value) and returns a
:class:`Generated` (the new state, the scene record, the files); the service's job thread then commits it
through the one commit path (:func:`app.api.service.commit`), under the job's :class:`Guard`. Why:

- "the job timed out and was reported failed" and "its revision landed" must exclude each other. The guard that
  decides it lives beside the commit in one process; a worker writing would need that decision across processes.
  (The store also refuses a revision for a job no longer accepted, :class:`app.store.JobClosedError`.)
- The scene store stays written by the server's process alone, and a worker killed mid-job holds no database
  handle or half-written revision folder. (The workers do write the verified library, which is made for that.)
- A distributed executor (Celery) can reuse the same two halves: its task body is :func:`generate` on a worker
  node, which then calls the same ``commit`` against the shared store (the job row's status standing in for the
  in-memory guard, as ``JobClosedError`` already does).

States cross the process boundary by value, as pickles: the worker pickles the state it made, the server keeps
those bytes in its state cache as they are (it never unpickles them: no CPU spent in the server's process) and
hands them back for the next edit. A base that is not cached goes as None: the worker replays it from
(text, seed, edits), deterministically.

Processes start from the fork server of :mod:`app.api.forkserver` (modules and the language model preloaded), not
by forking the threaded server. A worker that dies (a crash, ``kill -9``, the OOM killer) fails its running job
with :class:`WorkerLostError` (the service runs the job again, up to ``max_attempts`` runs) and is replaced; a job
given up (time-out) has its worker killed, since a run that stopped sending events can only be stopped that way.
"""

from __future__ import annotations

import contextlib
import functools
import logging
import os
import pickle
import queue
import signal
import threading
from collections.abc import Callable, Iterator
from concurrent.futures import Future
from dataclasses import dataclass, field
from multiprocessing.connection import Connection
from typing import TYPE_CHECKING, Any, Literal, Protocol

from app.errors import SketchbotError, UnavailableError, pack_error, unpack_error
from app.pipeline import ProgressEvent

if TYPE_CHECKING:
    import multiprocessing.context

    from app.api.service import ScenePipeline
    from app.settings import Settings

log = logging.getLogger("sketchbot.generation")

#: An event of a run, as the progress channel keeps it (ProgressEvent.to_dict()).
Publish = Callable[[dict[str, Any]], None]
#: Makes the pipeline a worker process holds: picklable (a module-level function, or a partial of one).
PipelineFactory = Callable[[], "ScenePipeline"]

#: How long a closing worker may take before it is killed.
CLOSE_TIMEOUT_S = 2.0


class Abandoned(Exception):
    """Raised inside a job whose run was given up (time-out): the run stops, nothing is committed."""


class WorkerLostError(UnavailableError):
    """The worker process running the job ended before answering (a crash, a kill): the job may be run again."""


def _lost(detail: str) -> WorkerLostError:
    return WorkerLostError(detail, title="Generation worker lost", retry_after_s=1)


class Guard:
    """Makes "commit the revision" and "give the job up" exclude each other, so a job that timed out never lands
    a revision after it was reported failed, and one that landed is never reported failed. An executor registers
    what stops its run when the job is given up (:meth:`when_abandoned`)."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self.abandoned = False
        self.committed = False
        self._stops: list[Callable[[], None]] = []

    def abandon(self) -> bool:
        with self._lock:
            if self.committed:
                return False
            self.abandoned = True
            stops, self._stops = self._stops, []
        for stop in stops:
            stop()
        return True

    def when_abandoned(self, stop: Callable[[], None]) -> None:
        """Call ``stop`` when the job is given up (now, if it was already)."""
        with self._lock:
            if not self.abandoned:
                self._stops.append(stop)
                return
        stop()

    @contextlib.contextmanager
    def committing(self) -> Iterator[None]:
        with self._lock:
            if self.abandoned:
                raise Abandoned
            yield
            self.committed = True


# --- the work, wherever it runs -------------------------------------------------------------------
@dataclass(frozen=True)
class GenerationTask:
    """What one run needs, by value (it crosses to a worker process): a new scene, or an edit of a revision."""

    kind: Literal["create", "edit"]
    text: str  # the scene's description
    seed: int
    edits: tuple[str, ...] = ()  # edit: the edits in effect in the base revision
    edit_text: str | None = None  # edit: the words of this edit
    base: Any = None  # edit: the base revision's state as the executor keeps it; None: replay it


@dataclass
class Generated:
    """What a run made: the state as the executor keeps it (handed back as a later task's ``base``), the edits
    in effect, the scene record and the files."""

    state: Any
    edits: list[str]
    record: dict[str, Any]
    files: dict[str, bytes] = field(repr=False)


def generate(pipeline: ScenePipeline, task: GenerationTask, base: Any, progress: Callable[[ProgressEvent], None]
             ) -> tuple[Any, dict[str, Any], dict[str, bytes]]:
    """The run itself, the same in every executor: (state, record, files). ``base``: the edit's base state as an
    object, or None to replay it."""
    if task.kind == "create":
        state = pipeline.create(task.text, task.seed, progress)
    else:
        assert task.edit_text is not None
        if base is None:  # after a restart or an eviction from the state cache: rebuild, deterministically
            base = pipeline.replay(task.text, task.seed, list(task.edits))
        state = pipeline.edit(base, task.edit_text, progress)
    record, files = pipeline.export(state, progress)
    return state, record, files


class GenerationExecutor(Protocol):
    """Runs generation tasks; :meth:`run` is called from the service's job threads, one task per thread."""

    #: the stage names a run reports, in order
    stages: tuple[str, ...]

    def start(self) -> None:
        """Get ready (load the models, start the workers). Blocking: the server calls it off the event loop. A run
        asked for meanwhile waits for a worker (process) or loads what it needs itself (thread)."""

    def run(self, task: GenerationTask, publish: Publish, guard: Guard) -> Generated:
        """Run ``task``, reporting its events to ``publish``; Abandoned once ``guard`` is given up."""
        ...

    def shutdown(self) -> None: ...


class ThreadExecutor:
    """The pipeline in the calling thread (of the server's process). States are kept as objects."""

    def __init__(self, pipeline: ScenePipeline) -> None:
        self.pipeline = pipeline
        self.stages = tuple(pipeline.stages)

    def start(self) -> None:
        self.pipeline.warm_up()

    def run(self, task: GenerationTask, publish: Publish, guard: Guard) -> Generated:
        def progress(event: ProgressEvent) -> None:
            if guard.abandoned:  # given up: stop at this event
                raise Abandoned
            publish(event.to_dict())

        state, record, files = generate(self.pipeline, task, task.base, progress)
        return Generated(state, list(state.edits), record, files)

    def shutdown(self) -> None:
        return None


# --- the worker process -----------------------------------------------------------------------------
def pipeline_from_settings(settings: Settings) -> ScenePipeline:
    """The real pipeline in a worker process (a module-level function, so that it pickles)."""
    from app.pipeline import Pipeline

    return Pipeline.from_settings(settings)


def settings_factory(settings: Settings) -> PipelineFactory:
    return functools.partial(pipeline_from_settings, settings)


def unpack_worker_error(packed: tuple[Any, ...]) -> Exception:
    """The worker's error as the same SketchbotError class (a 422 stays a 422); a bug as RuntimeError with the
    worker's traceback, which the service logs and reports as an internal error."""
    err = unpack_error(packed)
    if err is not None:
        return err
    _, name, text = packed
    return RuntimeError(f"{name} in a generation worker process:\n{text}")


#: How much lower the workers' CPU priority is than the server's (nice). A worker is busy for seconds; the
#: server's process answers in milliseconds when it gets a core: on a machine with fewer free cores than busy
#: workers, the scheduler then gives it one first, so health, downloads and progress streams stay quick (the
#: workers' throughput is the same: they get every cycle the server leaves).
WORKER_NICENESS = 10


def _one_core() -> None:
    """One thread for OpenBLAS and OpenCV in a worker. Each worker is one core's worth of work; their own pools
    start a thread per core in every worker, and on a busy machine those threads wait for cores the other
    workers hold (measured here, 2 workers on 2 shared cores: a creation's stages took 1.4 times as long)."""
    import cv2
    from threadpoolctl import threadpool_limits

    threadpool_limits(1)
    cv2.setNumThreads(1)


def _serve(conn: Connection, factory: PipelineFactory) -> None:
    """A worker process: one warmed pipeline, one task at a time. Messages are tuples over the pipe:
    in ("run", task) / ("close",); out ("ready", pid) or ("start_failed", error), then per task
    ("event", dict)* and ("done", Generated) or ("failed", error)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the server's to handle: it closes us
    try:
        _serve_tasks(conn, factory)
    except (_ServerGone, OSError, EOFError, ValueError):  # the pipe broke: the server is gone (killed)
        return


class _ServerGone(BaseException):
    """An event could not be sent: the server is gone. A BaseException, so that no stage's handler takes it."""


def _serve_tasks(conn: Connection, factory: PipelineFactory) -> None:
    try:
        os.nice(WORKER_NICENESS)
        _one_core()
        pipeline = factory()
        pipeline.warm_up()
    except Exception as exc:
        conn.send(("start_failed", pack_error(exc)))
        return
    conn.send(("ready", os.getpid()))

    def progress(event: ProgressEvent) -> None:
        try:
            conn.send(("event", event.to_dict()))
        except (OSError, ValueError) as exc:
            raise _ServerGone from exc

    while True:
        message = conn.recv()
        if message[0] == "close":
            return
        task: GenerationTask = message[1]
        try:
            base = pickle.loads(task.base) if task.base is not None else None
            state, record, files = generate(pipeline, task, base, progress)
            made = Generated(pickle.dumps(state, protocol=pickle.HIGHEST_PROTOCOL), list(state.edits), record, files)
            reply: tuple[Any, ...] = ("done", made)
        except Exception as exc:
            reply = ("failed", pack_error(exc))
        conn.send(reply)


# --- the server's side ------------------------------------------------------------------------------
class _Worker:
    """One worker process and the thread of the server's process that reads its pipe."""

    def __init__(self, pool: ProcessExecutor, number: int) -> None:
        self._pool = pool
        self._conn, child = pool.context.Pipe()
        self._process = pool.context.Process(
            target=_serve, args=(child, pool.factory), name=f"sketchbot-gen-{number}", daemon=True
        )
        self._process.start()
        child.close()
        self._lock = threading.Lock()
        self._join_lock = threading.Lock()
        self.dead = False
        self._job: tuple[Publish, Future[Generated]] | None = None
        threading.Thread(target=self._read, name=f"sketchbot-gen-{number}-pipe", daemon=True).start()

    @property
    def pid(self) -> int | None:
        return self._process.pid

    @property
    def busy(self) -> bool:
        return self._job is not None and not self.dead

    def run(self, task: GenerationTask, publish: Publish, guard: Guard) -> Generated:
        answer: Future[Generated] = Future()
        with self._lock:
            if self.dead:
                raise _lost("the generation worker process ended before the job reached it")
            self._job = (publish, answer)
        try:
            try:
                self._conn.send(("run", task))
            except (OSError, ValueError):
                self.dead = True  # unusable; its reader thread sees the pipe close and has it replaced
                raise _lost("the generation worker process ended as the job was sent to it") from None
            # a run that stopped sending events can only be stopped this way
            guard.when_abandoned(functools.partial(self._stop, answer))
            try:
                return answer.result()
            except WorkerLostError:
                if guard.abandoned:
                    raise Abandoned from None
                raise
        finally:
            with self._lock:
                self._job = None

    def _stop(self, answer: Future[Generated]) -> None:
        """Kill the process if it still runs the job ``answer`` is for (not the next job it was given)."""
        with self._lock:
            if self._job is not None and self._job[1] is answer:
                self.kill()

    def kill(self) -> None:
        with contextlib.suppress(OSError):
            self._process.kill()

    def _read(self) -> None:
        """The only reader of the pipe: events to the running job's channel, its answer to its job thread."""
        try:
            first = self._conn.recv()
        except (EOFError, OSError):
            first = ("start_failed", None)
        if first[0] != "ready":
            self._died()
            self._pool._start_failed(self, unpack_worker_error(first[1]) if first[1] is not None else None)
            return
        self._pool._ready(self)
        while True:
            try:
                message = self._conn.recv()
            except (EOFError, OSError):
                break
            job = self._job
            if job is None:
                continue
            kind = message[0]
            if kind == "event":
                with contextlib.suppress(RuntimeError):  # the server's event loop closed: it is stopping
                    job[0](message[1])
            elif kind == "done":
                job[1].set_result(message[1])
            elif kind == "failed":
                job[1].set_exception(unpack_worker_error(message[1]))
        self._died()
        self._pool._lost(self)

    def _died(self) -> None:
        self.join(1.0)
        with self._lock:
            self.dead = True
            job = self._job
        if job is not None and not job[1].done():
            job[1].set_exception(
                _lost(f"the generation worker process ended while running the job (exit code {self._process.exitcode})")
            )

    def join(self, timeout: float) -> None:
        """One thread at a time: a fork server's child reports its exit code once (see workcell_process)."""
        with self._join_lock:
            self._process.join(timeout=timeout)

    def close(self) -> None:
        with contextlib.suppress(OSError, ValueError):
            self._conn.send(("close",))

    def end(self) -> None:
        self.join(CLOSE_TIMEOUT_S)
        if self._process.is_alive():
            self.kill()
            self.join(CLOSE_TIMEOUT_S)
        with contextlib.suppress(OSError):
            self._conn.close()


class ProcessExecutor:
    """``workers`` worker processes, each with a warmed pipeline made by ``factory`` (module docstring)."""

    def __init__(
        self, factory: PipelineFactory, workers: int, stages: tuple[str, ...],
        *, context: multiprocessing.context.BaseContext | None = None,
    ) -> None:
        from app.api.forkserver import process_context

        self.factory = factory
        self.workers = workers
        self.stages = tuple(stages)
        self.context = context or process_context()
        self._lock = threading.Lock()
        self._idle: queue.Queue[_Worker | None] = queue.Queue()  # None: wake up and look at the pool's state
        self._all: list[_Worker] = []
        self._numbers = iter(range(1, 1 << 30))
        self._started = False
        self._closed = False
        self._broken: SketchbotError | None = None
        self.replaced = 0  # workers started in place of lost ones (reported by the tests)

    # --- life cycle -------------------------------------------------------------------------------
    def start(self) -> None:
        with self._lock:
            if self._started or self._closed:
                return
            self._started = True
        for _ in range(self.workers):
            self._spawn()

    def shutdown(self) -> None:
        with self._lock:
            self._closed = True
            workers = list(self._all)
        self._idle.put(None)
        for worker in workers:
            worker.close()
        for worker in workers:
            worker.end()

    def pids(self) -> list[int]:
        """The live workers' process ids (tests, benches)."""
        with self._lock:
            return [w.pid for w in self._all if not w.dead and w.pid is not None]

    def busy_pids(self) -> list[int]:
        """The process ids of the workers running a job now."""
        with self._lock:
            return [w.pid for w in self._all if w.busy and w.pid is not None]

    # --- running ----------------------------------------------------------------------------------
    def run(self, task: GenerationTask, publish: Publish, guard: Guard) -> Generated:
        if guard.abandoned:
            raise Abandoned
        worker = self._take()
        try:
            return worker.run(task, publish, guard)
        finally:
            if not worker.dead:
                self._idle.put(worker)

    def _take(self) -> _Worker:
        """An idle live worker, waiting for one (the service runs at most ``workers`` jobs at once, so the wait is
        for a worker still starting, or one replacing a lost one)."""
        while True:
            worker = self._idle.get()
            if worker is None:
                self._idle.put(None)  # for the other waiters
                if self._closed:
                    raise UnavailableError("the server is stopping", title="Shutting down", retry_after_s=5)
                assert self._broken is not None
                raise self._broken
            if not worker.dead:
                return worker

    # --- the workers' reader threads report here --------------------------------------------------------
    def _spawn(self) -> None:
        with self._lock:
            if self._closed:
                return
            number = next(self._numbers)
        try:
            worker = _Worker(self, number)
        except OSError as exc:  # no fork server, no processes left
            self._start_failed(None, UnavailableError(f"could not start a generation worker: {exc}"))
            return
        with self._lock:
            stray = self._closed  # the pool was shut down while this one started: it must not outlive it
            if not stray:
                self._all.append(worker)
        if stray:
            worker.kill()

    def _ready(self, worker: _Worker) -> None:
        log.info("generation worker %s ready", worker.pid)
        self._idle.put(worker)

    def _lost(self, worker: _Worker) -> None:
        with self._lock:
            if worker in self._all:
                self._all.remove(worker)
            closed = self._closed
        if closed:
            return
        log.warning("generation worker %s ended; starting another", worker.pid)
        self.replaced += 1
        self._spawn()

    def _start_failed(self, worker: _Worker | None, error: Exception | None) -> None:
        """A worker could not make its pipeline: a setting is wrong (a spaCy model not installed...), and every
        other worker would fail the same way, so runs fail with the reason instead of waiting for ever."""
        with self._lock:
            if worker is not None and worker in self._all:
                self._all.remove(worker)
            if self._closed:  # killed while starting, by the shutdown
                return
        detail = f"{error}" if error is not None else "the worker process ended while starting"
        log.error("a generation worker could not start: %s", detail)
        self._broken = UnavailableError(f"the generation workers could not start: {detail}",
                                        title="Generation unavailable")
        self._idle.put(None)
