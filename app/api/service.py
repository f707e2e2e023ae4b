"""Scene service: the pipeline behind a bounded worker pool, the store, and progress channels.

Generation is CPU work, so it runs in worker threads off the event loop; at most ``queue_size``
generations wait or run at once, beyond that a request gets 429 with Retry-After. Each scene has a
progress channel while it is being made or edited: the events are kept, so a subscriber that
connects late still sees the whole run, and it ends with ``done`` or ``error``.
"""

from __future__ import annotations

import asyncio
import contextlib
import threading
from collections import OrderedDict, deque
from collections.abc import AsyncIterator, Callable, Coroutine, Iterator
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import Any, TypeVar

from app.errors import BusyError, ConflictError, NotFoundError, SketchbotError, SketchbotInputError
from app.pipeline import ARTEFACTS, Pipeline, ProgressEvent, SceneState
from app.store import RevisionRow, SceneStore

T = TypeVar("T")


@dataclass
class Channel:
    """Progress of one running generation or edit of a scene."""

    events: list[dict[str, Any]] = field(default_factory=list)
    finished: bool = False
    subscribers: list[asyncio.Queue[dict[str, Any] | None]] = field(default_factory=list)


class SceneService:
    def __init__(
        self,
        pipeline: Pipeline,
        store: SceneStore,
        *,
        workers: int = 2,
        queue_size: int = 16,
        timeout_s: float = 120.0,
        cache_size: int = 32,
    ) -> None:
        self.pipeline = pipeline
        self.store = store
        self.timeout_s = timeout_s
        self.queue_size = queue_size
        self._executor = ThreadPoolExecutor(max_workers=workers, thread_name_prefix="sketchbot-gen")
        self._in_flight = 0
        self._in_flight_lock = threading.Lock()
        self._cache: OrderedDict[tuple[str, int], SceneState] = OrderedDict()
        self._cache_size = cache_size
        self._cache_lock = threading.Lock()
        self._channels: dict[str, Channel] = {}
        self._scene_locks: dict[str, asyncio.Lock] = {}
        self._failed: dict[str, dict[str, Any]] = {}  # scene id -> problem, for asynchronous creations
        # Finished channels stay a while, so that a late subscriber still sees the run; the oldest go.
        self._finished: deque[str] = deque()
        self._keep_finished = 256
        self._tasks: set[asyncio.Task[None]] = set()  # background runs, referenced until they end

    def shutdown(self) -> None:
        self._executor.shutdown(wait=False, cancel_futures=True)

    # --- public operations -----------------------------------------------------------------------
    async def create(self, text: str, seed: int) -> dict[str, Any]:
        scene_id = self.store.new_id()
        return await self._create(scene_id, text, seed)

    def start_create(self, text: str, seed: int) -> str:
        """Begin a creation and return its id at once; progress goes to the scene's channel."""
        self._reserve()  # refuse now, with 429, rather than after the 202
        scene_id = self.store.new_id()
        self._channels[scene_id] = Channel()

        async def run() -> None:
            try:
                await self._create(scene_id, text, seed, reserved=True)
            except SketchbotError as exc:
                self._failed[scene_id] = {"title": exc.title, "status": exc.status, "detail": exc.detail}

        self._background(run())
        return scene_id

    def start_edit(self, scene_id: str, edit_text: str) -> None:
        """Begin an edit and return at once; progress and the outcome go to the scene's channel."""
        self.store.get_scene(scene_id)  # 404 now, not on the stream
        channel = self._channels.get(scene_id)
        if channel is not None and not channel.finished:
            raise ConflictError(f"scene {scene_id} is being changed already; wait for that to finish")
        self._reserve()
        self._channels[scene_id] = Channel()

        async def run() -> None:
            with contextlib.suppress(SketchbotError):  # reported on the channel as an error event
                await self.edit(scene_id, edit_text, reserved=True)

        self._background(run())

    async def edit(self, scene_id: str, edit_text: str, reserved: bool = False) -> dict[str, Any]:
        async with self._scene_lock(scene_id):
            try:
                with self._failing(scene_id):
                    row = self.store.get_scene(scene_id)
                    current = self.store.get_revision(scene_id, row.latest)
            except BaseException:
                if reserved:  # _run, which releases the slot, will not run
                    self._release()
                raise

            def work(progress: Callable[[ProgressEvent], None]) -> tuple[SceneState, dict[str, bytes]]:
                state = self._state(scene_id, row.latest, row.text, row.seed, current.edits)
                new_state = self.pipeline.edit(state, edit_text, progress)
                return new_state, self.pipeline.artefacts(new_state, progress)

            new_state, files = await self._run(scene_id, work, reserved=reserved)
            with self._failing(scene_id):
                n = self.store.add_revision(
                    scene_id, action="edit", edit_text=edit_text, edits=new_state.edits,
                    record=self.pipeline.record(new_state), artefacts=files, expected_latest=row.latest,
                )
            self._remember(scene_id, n, new_state)
            self._finish(scene_id, {"kind": "done", "revision": n})
            return self.get(scene_id, n)

    async def undo(self, scene_id: str) -> dict[str, Any]:
        """A new revision equal to the one before the latest: same edits, same files, byte for byte."""
        async with self._scene_lock(scene_id):
            row = self.store.get_scene(scene_id)
            latest = self.store.get_revision(scene_id, row.latest)
            if not latest.edits:
                raise SketchbotInputError("nothing to undo: no edit is in effect in the latest revision")
            previous = self._previous_of(scene_id, row.latest)
            files = {
                name: self.store.artefact_path(scene_id, previous.n, name).read_bytes()
                for name in self._artefact_names(scene_id, previous.n)
            }
            n = self.store.add_revision(
                scene_id, action="undo", edit_text=None, edits=previous.edits, record=previous.record,
                artefacts=files, expected_latest=row.latest,
            )
            with self._cache_lock:
                state = self._cache.get((scene_id, previous.n))
            if state is not None:
                self._remember(scene_id, n, state)
            return self.get(scene_id, n)

    def get(self, scene_id: str, n: int | None = None) -> dict[str, Any]:
        if scene_id in self._failed:  # an asynchronous creation that failed: its problem, as it was
            failure = self._failed[scene_id]
            error = SketchbotError(failure["detail"], title=failure["title"])
            error.status = failure["status"]
            raise error
        try:
            rev = self.store.get_revision(scene_id, n)
        except NotFoundError:
            if scene_id in self._channels and not self._channels[scene_id].finished and n is None:
                raise PendingError(scene_id) from None
            raise
        created = self.store.get_scene(scene_id)
        return {
            **rev.record,
            "id": scene_id,
            "revision": rev.n,
            "created_at": rev.created_at,
            "text": created.text,
            "seed": created.seed,
            "links": links(scene_id, rev.n),
        }

    def has_channel(self, scene_id: str) -> bool:
        """Whether the scene has a progress channel (a run under way, or one that finished lately)."""
        return scene_id in self._channels

    async def events(self, scene_id: str) -> AsyncIterator[dict[str, Any]]:
        """Progress events of the scene's current run; one ``idle`` event when nothing runs."""
        channel = self._channels.get(scene_id)
        if channel is None:
            row = self.store.get_scene(scene_id)
            yield {"kind": "idle", "revision": row.latest}
            return
        queue: asyncio.Queue[dict[str, Any] | None] = asyncio.Queue()
        history = list(channel.events)
        if not channel.finished:
            channel.subscribers.append(queue)
        for event in history:
            yield event
        if channel.finished:
            return
        try:
            while (event := await queue.get()) is not None:
                yield event
        finally:
            if queue in channel.subscribers:
                channel.subscribers.remove(queue)

    # --- internals -------------------------------------------------------------------------------
    async def _create(self, scene_id: str, text: str, seed: int, reserved: bool = False) -> dict[str, Any]:
        self._channels.setdefault(scene_id, Channel())

        def work(progress: Callable[[ProgressEvent], None]) -> tuple[SceneState, dict[str, bytes]]:
            state = self.pipeline.create(text, seed, progress)
            return state, self.pipeline.artefacts(state, progress)

        state, files = await self._run(scene_id, work, reserved=reserved)
        with self._failing(scene_id):
            self.store.create_scene(text, seed, self.pipeline.record(state), files, scene_id=scene_id)
        self._remember(scene_id, 1, state)
        self._finish(scene_id, {"kind": "done", "revision": 1})
        return self.get(scene_id, 1)

    def _reserve(self) -> None:
        with self._in_flight_lock:
            if self._in_flight >= self.queue_size:
                raise BusyError(f"all {self.queue_size} generation slots are taken; try again shortly")
            self._in_flight += 1

    def _release(self) -> None:
        with self._in_flight_lock:
            self._in_flight -= 1

    async def _run(
        self,
        scene_id: str,
        work: Callable[[Callable[[ProgressEvent], None]], T],
        reserved: bool = False,
    ) -> T:
        if not reserved:
            self._reserve()
        loop = asyncio.get_running_loop()
        channel = self._channels.setdefault(scene_id, Channel())
        if channel.finished:  # a new run of this scene (an edit after an earlier one)
            channel = self._channels[scene_id] = Channel()

        def publish(event: ProgressEvent) -> None:
            loop.call_soon_threadsafe(self._publish, scene_id, event.to_dict())

        try:
            with self._failing(scene_id, "the generation failed"):
                future = loop.run_in_executor(self._executor, work, publish)
                try:
                    return await asyncio.wait_for(future, self.timeout_s)
                except TimeoutError:
                    raise SketchbotError(f"generation took longer than {self.timeout_s:g} s and was abandoned",
                                         title="Timeout") from None
        finally:
            self._release()

    @contextlib.contextmanager
    def _failing(self, scene_id: str, what: str = "saving the scene failed") -> Iterator[None]:
        """Report an error raised inside the block on the scene's channel as its final event, then re-raise it."""
        try:
            yield
        except SketchbotError as exc:
            self._finish(scene_id, {"kind": "error", "status": exc.status, "title": exc.title, "detail": exc.detail})
            raise
        except Exception:
            self._finish(scene_id, {"kind": "error", "status": 500, "title": "Internal error",
                                    "detail": f"{what}; it has been logged"})
            raise

    def _publish(self, scene_id: str, event: dict[str, Any]) -> None:
        channel = self._channels.get(scene_id)
        if channel is None or channel.finished:
            return
        channel.events.append(event)
        for queue in channel.subscribers:
            queue.put_nowait(event)

    def _finish(self, scene_id: str, event: dict[str, Any]) -> None:
        channel = self._channels.get(scene_id)
        if channel is None or channel.finished:
            return
        channel.events.append(event)
        channel.finished = True
        for queue in channel.subscribers:
            queue.put_nowait(event)
            queue.put_nowait(None)
        channel.subscribers.clear()
        self._finished.append(scene_id)
        self._forget_old_channels()

    def _background(self, run: Coroutine[Any, Any, None]) -> None:
        task = asyncio.get_running_loop().create_task(run)
        self._tasks.add(task)
        task.add_done_callback(self._tasks.discard)

    def _forget_old_channels(self) -> None:
        while len(self._finished) > self._keep_finished:
            old = self._finished.popleft()
            channel = self._channels.get(old)
            if channel is not None and channel.finished:
                del self._channels[old]
                self._failed.pop(old, None)
                lock = self._scene_locks.get(old)
                if lock is not None and not lock.locked():
                    del self._scene_locks[old]

    def _scene_lock(self, scene_id: str) -> asyncio.Lock:
        return self._scene_locks.setdefault(scene_id, asyncio.Lock())

    def _state(self, scene_id: str, n: int, text: str, seed: int, edits: list[str]) -> SceneState:
        with self._cache_lock:
            state = self._cache.get((scene_id, n))
            if state is not None:
                self._cache.move_to_end((scene_id, n))
                return state
        state = self.pipeline.replay(text, seed, edits)  # after a restart: rebuild, deterministically
        self._remember(scene_id, n, state)
        return state

    def _remember(self, scene_id: str, n: int, state: SceneState) -> None:
        with self._cache_lock:
            self._cache[(scene_id, n)] = state
            self._cache.move_to_end((scene_id, n))
            while len(self._cache) > self._cache_size:
                self._cache.popitem(last=False)

    def _previous_of(self, scene_id: str, n: int) -> RevisionRow:
        """The revision an undo of revision ``n`` returns to, following earlier undos back."""
        revisions = {r.n: r for r in self.store.list_revisions(scene_id)}
        # Walk the undo chain: each undo revision points back to the edits list it restored; the
        # revision to go back to is the newest earlier one whose edits are the latest's minus one.
        target_edits = revisions[n].edits[:-1]
        for k in range(n - 1, 0, -1):
            if revisions[k].edits == target_edits:
                return self.store.get_revision(scene_id, k)
        raise ConflictError(f"scene {scene_id}: cannot find the revision before {n}")

    def _artefact_names(self, scene_id: str, n: int) -> list[str]:
        return sorted(p.name for p in self.store.revision_dir(scene_id, n).iterdir() if p.is_file())


class PendingError(SketchbotError):
    """The scene is still being made (asynchronous creation). HTTP 202."""

    title = "Pending"
    status = 202
    exit_code = 1

    def __init__(self, scene_id: str) -> None:
        super().__init__(f"scene {scene_id} is still being made; follow its events", scene_id=scene_id)


def links(scene_id: str, n: int) -> dict[str, str]:
    base = f"/api/scenes/{scene_id}"
    rev = f"{base}/revisions/{n}"
    out = {"self": rev, "scene": base, "revisions": f"{base}/revisions", "events": f"{base}/events",
           "edits": f"{base}/edits", "undo": f"{base}/undo"}
    for name in ARTEFACTS:
        out[name] = f"{rev}/{name}"
    return out
