"""The Celery application of the distributed deployment (docs/deploy.md): its configuration, which API nodes and
worker nodes share, and the one task, which worker nodes run.

The task is the worker-node half of :class:`app.api.distributed.CeleryExecutor`: it runs
:func:`app.api.generation.generate` (the same run as the thread and process executors) on the pipeline this
worker process warmed once, and hands back a :class:`~app.api.generation.Generated` with the state pickled, as the
process executor's workers do. The API node's job thread then commits it through the service's one commit path.

A run is addressed by its run id (one per :meth:`CeleryExecutor.run`); its Redis keys (:class:`RunKeys`):

- ``channel``: pub/sub of the run's messages to the API node waiting for it: ("event", dict)*, then ("done",) or
  ("failed", packed error). The API node subscribes before it enqueues, so it misses none.
- ``result``: the pickled Generated, written before ("done",) is published. A re-delivered task (its worker was
  lost after the result landed, before the broker heard the ack) finds it and only reports it again: a run is
  done at most once, and the API node commits its revision at most once (the store refuses a second commit of
  a job, :class:`app.store.JobClosedError`).
- ``attempts``: how many times a worker started the run; past ``MAX_ATTEMPTS`` (a run that kills its workers) it
  fails instead of running again.
- ``abandoned``: set by the API node when it gave the job up (time-out): the run stops at its next event.
- ``worker``: ``hostname:pid`` of the worker process running it now (operators, and the kill -9 test).
- ``alive``: kept fresh by the worker process running it (``HEARTBEAT_TTL_S``).

Delivery: ``acks_late`` (a message is acknowledged when the run ended, not when it was taken), one message
prefetched per worker process, ``task_reject_on_worker_lost`` (a worker process that dies mid-run, e.g. kill -9,
puts its message back at once for another process or node). A whole node that vanishes (kill -9 of the node, a
lost machine) leaves its message unacknowledged, and Redis hands it on only after ``broker_visibility_timeout_s``
(kombu looks for such messages every 100 s): so the API node waiting for the run watches its ``alive`` key, and
when it lapses before a result, sends the run again under the same run id. Whichever delivery comes second finds
the result (or the run going on, by its ``alive`` key) and does nothing but report it.
"""

from __future__ import annotations

import base64
import contextlib
import importlib
import logging
import os
import pickle
import socket
import threading
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from celery import Celery
from celery.signals import worker_process_init

from app.api.generation import Abandoned, Generated, GenerationTask, WorkerLostError, generate
from app.errors import UnavailableError, pack_error

if TYPE_CHECKING:
    import redis

    from app.api.service import ScenePipeline
    from app.pipeline import ProgressEvent
    from app.settings import Settings

log = logging.getLogger("sketchbot.worker")

TASK_NAME = "sketchbot.generate"
QUEUE = "sketchbot.generate"
#: Runs of one task at most: a run that kills every worker it reaches is failed rather than passed on for ever.
MAX_ATTEMPTS = 3
#: Seconds a run's keys stay in Redis (the API node reads its result within moments of ("done",)).
RUN_KEYS_TTL_S = 3600
#: The worker running a run keeps its ``alive`` key this fresh (refreshed three times as often): a key gone
#: before the result means the worker is gone, and the API node sends the run again (module docstring).
HEARTBEAT_TTL_S = 5.0
HEARTBEAT_MS = int(HEARTBEAT_TTL_S * 1000)


@dataclass(frozen=True)
class RunKeys:
    prefix: str
    run_id: str

    def _key(self, name: str) -> str:
        return f"{self.prefix}run:{self.run_id}:{name}"

    @property
    def channel(self) -> str:
        return self._key("channel")

    @property
    def result(self) -> str:
        return self._key("result")

    @property
    def attempts(self) -> str:
        return self._key("attempts")

    @property
    def abandoned(self) -> str:
        return self._key("abandoned")

    @property
    def worker(self) -> str:
        return self._key("worker")

    @property
    def alive(self) -> str:
        return self._key("alive")


def redis_client(url: str, *, timeout_s: float = 5.0) -> redis.Redis:
    """A client whose calls fail within ``timeout_s`` when Redis is away (a 503, not a hung request)."""
    import redis as redis_lib

    return redis_lib.Redis.from_url(
        url, socket_connect_timeout=min(timeout_s, 2.0), socket_timeout=timeout_s, health_check_interval=15
    )


def pipeline_factory(settings: Settings) -> Callable[[], ScenePipeline]:
    """What makes the pipeline a worker process holds: ``settings.pipeline_factory`` (module:function taking
    the settings), else the real one."""
    if settings.pipeline_factory is None:
        from app.api.generation import pipeline_from_settings

        return lambda: pipeline_from_settings(settings)
    module, _, name = settings.pipeline_factory.partition(":")
    function = getattr(importlib.import_module(module), name)
    return lambda: function(settings)


def make_celery(settings: Settings) -> Celery:
    """The Celery application on ``settings.broker``, with the generation task registered (API nodes only send
    it; worker nodes run it)."""
    assert settings.broker is not None, "make_celery needs SKETCHBOT_BROKER"
    app = Celery("sketchbot", broker=settings.broker, set_as_current=False)
    app.conf.update(
        task_acks_late=True,
        task_reject_on_worker_lost=True,
        worker_prefetch_multiplier=1,
        task_ignore_result=True,  # the result travels through the run's own keys (module docstring)
        # JSON messages (task_message): Celery refuses pickle-serialised messages in a worker running as root.
        # The one pickle inside, an edit's base state, is one this deployment's workers made: Redis is trusted
        # like the database (docs/deploy.md: never reachable from outside the deployment).
        task_serializer="json",
        accept_content=["json"],
        task_default_queue=QUEUE,
        task_routes={TASK_NAME: {"queue": QUEUE}},
        broker_transport_options={
            "global_keyprefix": settings.redis_prefix,  # several deployments (or tests) on one Redis
            "visibility_timeout": settings.broker_visibility_timeout_s,
        },
        broker_connection_retry_on_startup=True,
        broker_connection_timeout=2.0,
        # an API node sending while Redis is away fails fast (503) instead of retrying for seconds
        task_publish_retry_policy={"max_retries": 1, "interval_start": 0, "interval_step": 0.2, "interval_max": 0.2},
        worker_hijack_root_logger=False,
        worker_cancel_long_running_tasks_on_connection_loss=False,
    )
    worker = _WorkerSide(settings)
    worker_process_init.connect(worker.on_process_init, weak=False)

    @app.task(name=TASK_NAME, bind=True, acks_late=True, reject_on_worker_lost=True)
    def generate_task(self: Any, run_id: str, message: dict[str, Any]) -> str:
        return worker.run(run_id, task_of_message(message))

    app.sketchbot_worker = worker  # type: ignore[attr-defined]
    return app


def _heartbeat(r: redis.Redis, keys: RunKeys, stop: threading.Event) -> None:
    while not stop.wait(HEARTBEAT_TTL_S / 3):
        with contextlib.suppress(Exception):  # Redis away a moment: the next beat tries again
            r.set(keys.alive, os.getpid(), px=HEARTBEAT_MS)


def task_message(task: GenerationTask) -> dict[str, Any]:
    """A GenerationTask as a JSON message; the base state (a pickle of a worker's) as base64."""
    return {"kind": task.kind, "text": task.text, "seed": task.seed, "edits": list(task.edits),
            "edit_text": task.edit_text, "base": base64.b64encode(task.base).decode() if task.base else None}


def task_of_message(message: dict[str, Any]) -> GenerationTask:
    base = message.get("base")
    return GenerationTask(message["kind"], message["text"], int(message["seed"]), tuple(message["edits"]),
                          message.get("edit_text"), base=base64.b64decode(base) if base else None)


class _WorkerSide:
    """What a worker process holds: the warmed pipeline and a Redis client, made once per process (after the
    fork of Celery's prefork pool, so no connection is shared with the parent)."""

    def __init__(self, settings: Settings) -> None:
        self.settings = settings
        self._pid: int | None = None
        self._pipeline: ScenePipeline | None = None
        self._redis: redis.Redis | None = None

    def on_process_init(self, **_: Any) -> None:
        """Celery's prefork child starting: warm the pipeline now, not in the first run. A failure is logged
        here and reported by each run (as a failed job with the reason), rather than a child that dies at start
        and is started again for ever."""
        try:
            self._ready()
        except Exception:
            log.exception("the pipeline could not be made; each job this process takes will fail with why")

    def _ready(self) -> tuple[ScenePipeline, redis.Redis]:
        if self._pid != os.getpid() or self._pipeline is None or self._redis is None:
            from app.api.generation import _one_core

            _one_core()
            pipeline = pipeline_factory(self.settings)()
            pipeline.warm_up()
            assert self.settings.broker is not None
            self._pipeline, self._redis, self._pid = pipeline, redis_client(self.settings.broker), os.getpid()
            log.info("generation worker process %s ready", self._pid)
        return self._pipeline, self._redis

    def run(self, run_id: str, task: GenerationTask) -> str:
        keys = RunKeys(self.settings.redis_prefix, run_id)
        try:
            pipeline, r = self._ready()
        except Exception as exc:  # the pipeline cannot be made here (a setting, a missing model): say so
            log.exception("the pipeline could not be made")
            assert self.settings.broker is not None
            with contextlib.suppress(Exception):
                error = UnavailableError(f"a generation worker could not make its pipeline: {exc}",
                                         title="Generation unavailable")
                redis_client(self.settings.broker).publish(keys.channel, pickle.dumps(("failed", pack_error(error))))
            raise

        def send(message: tuple[Any, ...]) -> None:
            r.publish(keys.channel, pickle.dumps(message, protocol=pickle.HIGHEST_PROTOCOL))

        if r.exists(keys.result):  # re-delivered after it was done: report it, run nothing
            send(("done",))
            return "already done"
        if r.exists(keys.abandoned):
            return "abandoned"
        # a live worker runs it already (the API node sent it again while the first delivery waited in a queue)
        if not r.set(keys.alive, os.getpid(), px=HEARTBEAT_MS, nx=True):
            return "running elsewhere"
        stop = threading.Event()
        threading.Thread(target=_heartbeat, args=(r, keys, stop), name="sketchbot-heartbeat", daemon=True).start()
        try:
            return self._run(pipeline, r, keys, task, send)
        finally:
            stop.set()
            with contextlib.suppress(Exception):
                r.delete(keys.alive)

    def _run(self, pipeline: ScenePipeline, r: redis.Redis, keys: RunKeys, task: GenerationTask,
             send: Callable[[tuple[Any, ...]], None]) -> str:
        attempt = int(r.incr(keys.attempts))
        r.expire(keys.attempts, RUN_KEYS_TTL_S)
        r.set(keys.worker, f"{socket.gethostname()}:{os.getpid()}", ex=RUN_KEYS_TTL_S)
        if attempt > MAX_ATTEMPTS:
            send(("failed", pack_error(WorkerLostError(
                f"the generation worker running this job was lost {attempt - 1} times; given up",
                title="Generation worker lost", retry_after_s=1,
            ))))
            return "given up"
        if attempt > 1:
            send(("event", {"kind": "retrying", "attempt": attempt,
                            "reason": "the worker running it was lost; another runs it"}))

        def progress(event: ProgressEvent) -> None:
            if r.exists(keys.abandoned):  # the API node gave the job up: stop here
                raise Abandoned
            send(("event", event.to_dict()))

        try:
            # the base state: a pickle this deployment's worker made, which the API node kept and sent back
            base = pickle.loads(task.base) if task.base is not None else None  # noqa: S301
            state, record, files = generate(pipeline, task, base, progress)
            made = Generated(pickle.dumps(state, protocol=pickle.HIGHEST_PROTOCOL), list(state.edits), record, files)
            r.set(keys.result, pickle.dumps(made, protocol=pickle.HIGHEST_PROTOCOL), ex=RUN_KEYS_TTL_S)
        except Abandoned:
            return "abandoned"
        except Exception as exc:  # the words were bad (422), or a bug: the API node reports it
            send(("failed", pack_error(exc)))
            return "failed"
        send(("done",))
        return "done"
