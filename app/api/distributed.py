"""The API node's side of the distributed deployment (SKETCHBOT_BROKER=redis://…, docs/deploy.md).

- :class:`CeleryExecutor`, the third :class:`~app.api.generation.GenerationExecutor` beside the thread and
  process executors: the service's job thread hands it a GenerationTask, it enqueues the task on Celery, forwards
  the run's events as they come over Redis pub/sub, and returns the Generated the worker node made; the job
  thread then commits it through the service's one commit path, exactly as with the other two. So the pipeline
  runs the same code in every mode (:func:`app.api.generation.generate`), and the store is written in one place.
  Why the API node commits and not the worker: app/api/generation.py (the guard deciding "timed out" against
  "landed" sits beside the commit; a worker lost mid-run holds no database transaction).
- :class:`EventMirror`: every event of every job this node runs, copied to Redis (a list per job, so a late
  subscriber sees the whole run, and a pub/sub channel per job), so that the SSE stream of *any* API node shows
  a job that another node accepted, running on any worker node.

Redis away: :meth:`CeleryExecutor.check` (called before a job is recorded) raises UnavailableError, a 503
problem+json; a run waiting when Redis goes fails with the same 503 (the broker may have lost its message); the
mirror drops what it cannot write (the accepting node's own stream still has it) and carries on when Redis is
back. Nothing needs a restart.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import logging
import pickle
import queue
import threading
import time
import uuid
from collections.abc import AsyncIterator, Awaitable, Callable
from typing import TYPE_CHECKING, Any

from app.api.celery_app import (
    HEARTBEAT_TTL_S,
    MAX_ATTEMPTS,
    TASK_NAME,
    RunKeys,
    make_celery,
    redis_client,
    task_message,
)
from app.api.generation import (
    Abandoned,
    Generated,
    GenerationTask,
    Guard,
    Publish,
    WorkerLostError,
    unpack_worker_error,
)
from app.errors import UnavailableError

if TYPE_CHECKING:
    from app.settings import Settings

log = logging.getLogger("sketchbot.distributed")

#: Seconds a healthy broker check is trusted (admission pings at most this often).
CHECK_TTL_S = 1.0
#: Seconds a job's mirrored events stay in Redis after its last event.
EVENTS_TTL_S = 24 * 3600
#: Events whose kind ends a job's stream.
FINAL_KINDS = ("done", "error")


def _broker_down(exc: BaseException) -> UnavailableError:
    return UnavailableError(
        f"the message broker (Redis) cannot be reached: {exc}; try again shortly",
        title="Broker unavailable", retry_after_s=5,
    )


def _broker_errors() -> tuple[type[BaseException], ...]:
    import kombu.exceptions
    import redis

    return (redis.RedisError, kombu.exceptions.OperationalError, OSError)


class CeleryExecutor:
    """Generation on Celery worker nodes (module docstring). ``stages``: the stage names a run reports."""

    def __init__(self, settings: Settings, stages: tuple[str, ...]) -> None:
        assert settings.broker is not None
        self.settings = settings
        self.stages = tuple(stages)
        self.celery = make_celery(settings)
        self._redis = redis_client(settings.broker)
        self._checked_at = 0.0
        self._errors = _broker_errors()

    def start(self) -> None:
        return None  # the pipelines live on the worker nodes, warmed there

    def shutdown(self) -> None:
        with contextlib.suppress(*self._errors):
            self._redis.close()

    def check(self) -> None:
        """UnavailableError (503) when the broker cannot be reached: checked before a job is recorded, so that a
        client hears it now rather than from a job that could never be enqueued."""
        now = time.monotonic()
        if now - self._checked_at < CHECK_TTL_S:
            return
        try:
            self._redis.ping()
        except self._errors as exc:
            raise _broker_down(exc) from None
        self._checked_at = now

    def run(self, task: GenerationTask, publish: Publish, guard: Guard) -> Generated:
        if guard.abandoned:
            raise Abandoned
        keys = RunKeys(self.settings.redis_prefix, uuid.uuid4().hex)
        try:
            pubsub = self._redis.pubsub()
            try:
                # subscribed (confirmed) before the task exists: no message of the run can come before we listen
                pubsub.subscribe(keys.channel)
                deadline = time.monotonic() + 5.0
                while (confirm := pubsub.get_message(timeout=0.5)) is None or confirm.get("type") != "subscribe":
                    if time.monotonic() > deadline:
                        raise UnavailableError("the broker did not confirm a subscription", retry_after_s=5)
                self.celery.send_task(TASK_NAME, args=(keys.run_id, task_message(task)), task_id=keys.run_id)
                guard.when_abandoned(lambda: self._abandon(keys))
                return self._wait(pubsub, keys, task, publish, guard)
            finally:
                with contextlib.suppress(*self._errors):
                    pubsub.close()
        except self._errors as exc:
            self._checked_at = 0.0
            if guard.abandoned:
                raise Abandoned from None
            raise _broker_down(exc) from None

    def _wait(self, pubsub: Any, keys: RunKeys, task: GenerationTask, publish: Publish, guard: Guard) -> Generated:
        checked = time.monotonic()
        seen_alive = False  # a worker took the run (until then it waits in the queue, for as long as it takes)
        missing_since: float | None = None
        sent = 1
        while True:
            if guard.abandoned:
                raise Abandoned
            message = pubsub.get_message(timeout=0.5)
            if time.monotonic() - checked > HEARTBEAT_TTL_S / 5:
                checked = time.monotonic()
                if self._redis.exists(keys.alive):
                    seen_alive, missing_since = True, None
                elif seen_alive and missing_since is None:  # gone, or just ended: its last message may be on its way
                    missing_since = checked
                elif seen_alive and missing_since is not None and checked - missing_since >= 1.0:  # its worker is gone
                    data = self._redis.get(keys.result)
                    if data is not None:
                        return pickle.loads(data)  # noqa: S301
                    if sent >= MAX_ATTEMPTS:
                        raise WorkerLostError(f"the workers running this job were lost {sent} times; given up",
                                              title="Generation worker lost", retry_after_s=1)
                    log.warning("the worker running %s is gone; sending it again", keys.run_id)
                    self.celery.send_task(TASK_NAME, args=(keys.run_id, task_message(task)), task_id=keys.run_id)
                    seen_alive, missing_since, sent = False, None, sent + 1
            if message is None or message.get("type") != "message":
                continue
            kind, *rest = pickle.loads(message["data"])  # noqa: S301 - our workers' messages
            if kind == "event":
                publish(rest[0])
            elif kind == "done":
                data = self._redis.get(keys.result)
                if data is None:  # expired or evicted: the run's answer is gone; it may be run again
                    raise UnavailableError("the generation's result was lost in the broker; try again",
                                           retry_after_s=1)
                made: Generated = pickle.loads(data)  # noqa: S301
                return made
            elif kind == "failed":
                raise unpack_worker_error(rest[0])

    def _abandon(self, keys: RunKeys) -> None:
        """Given up (time-out): the worker stops at its run's next event, and a re-delivery runs nothing."""
        with contextlib.suppress(*self._errors):
            self._redis.set(keys.abandoned, 1, ex=3600)


class EventMirror:
    """Copies this node's job events to Redis and follows other nodes' (module docstring).

    Writes go through one thread, in order, off the event loop: :meth:`append` never blocks, and a Redis
    outage costs the copies made meanwhile, not the service. Each event is stored as its position and the event,
    so a follower that subscribes, then reads the list, drops the live copies of what the list already gave."""

    def __init__(self, url: str, prefix: str) -> None:
        self.url = url
        self.prefix = prefix
        self._redis = redis_client(url)
        self._queue: queue.SimpleQueue[tuple[str, dict[str, Any]] | None] = queue.SimpleQueue()
        self._errors = _broker_errors()
        self._thread = threading.Thread(target=self._write, name="sketchbot-event-mirror", daemon=True)
        self._thread.start()

    def _list(self, job_id: str) -> str:
        return f"{self.prefix}job:{job_id}:events"

    def _channel(self, job_id: str) -> str:
        return f"{self.prefix}job:{job_id}:channel"

    def append(self, job_id: str, event: dict[str, Any]) -> None:
        self._queue.put((job_id, event))

    def close(self) -> None:
        self._queue.put(None)
        self._thread.join(5)
        with contextlib.suppress(*self._errors):
            self._redis.close()

    def flush(self, timeout_s: float = 5.0) -> None:
        """Wait until what was appended is written (tests)."""
        done = threading.Event()
        self._queue.put(("", {"kind": "__flush__", "event": done}))
        done.wait(timeout_s)

    def _write(self) -> None:
        while (item := self._queue.get()) is not None:
            job_id, event = item
            if event.get("kind") == "__flush__":
                event["event"].set()
                continue
            try:
                with self._redis.pipeline(transaction=True) as pipe:
                    pipe.rpush(self._list(job_id), json.dumps(event))
                    pipe.expire(self._list(job_id), EVENTS_TTL_S)
                    position = pipe.execute()[0]
                self._redis.publish(self._channel(job_id), json.dumps([position, event]))
            except self._errors as exc:
                log.warning("could not copy an event of job %s to Redis: %s", job_id, exc)

    async def follow(
        self, job_id: str, final: Callable[[], Awaitable[dict[str, Any] | None]], *, poll_s: float = 2.0
    ) -> AsyncIterator[dict[str, Any]]:
        """The job's events as mirrored by the node running it: the whole run so far, then live until its
        final event. ``final`` reads the job's final event from the store (None while it runs): it ends the
        stream should the running node's final event never reach Redis (that node gone, Redis restarted)."""
        import redis.asyncio as aredis

        client = aredis.Redis.from_url(self.url, socket_connect_timeout=2.0)
        pubsub = client.pubsub(ignore_subscribe_messages=True)
        try:
            try:
                await pubsub.subscribe(self._channel(job_id))
                history = [json.loads(raw) for raw in await client.lrange(self._list(job_id), 0, -1)]
            except self._errors as exc:
                raise _broker_down(exc) from None
            for event in history:
                yield event
                if event.get("kind") in FINAL_KINDS:
                    return
            seen = len(history)
            while True:
                try:
                    message = await pubsub.get_message(timeout=poll_s)
                except self._errors:
                    message = None
                    await asyncio.sleep(poll_s)
                if message is None:
                    ending = await final()
                    if ending is not None:
                        yield ending
                        return
                    continue
                position, event = json.loads(message["data"])
                if position <= seen:
                    continue
                seen = position
                yield event
                if event.get("kind") in FINAL_KINDS:
                    return
        finally:
            with contextlib.suppress(*self._errors):
                await pubsub.aclose()
                await client.aclose()


def stages_of(settings: Settings) -> tuple[str, ...]:
    """The stage names the worker nodes' pipeline reports, without building it on the API node: the real
    pipeline's, or a ``pipeline_factory``'s ``stages`` attribute (a stand-in class)."""
    from app.pipeline import STAGES

    if settings.pipeline_factory is None:
        return STAGES
    import importlib

    module, _, name = settings.pipeline_factory.partition(":")
    stages = getattr(getattr(importlib.import_module(module), name), "stages", None)
    return tuple(stages) if stages is not None else STAGES
