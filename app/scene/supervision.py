"""The book-keeping of one supervised run (one ``generate`` or ``apply_edit`` call): the events executed, the
counters, the object being worked on, and stepping a supervisor only by events it enables.

Everything a call changes lives in its :class:`SupervisedRun`, never on the generator, so one generator can
serve several calls at once.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from app.des import SupervisorRuntime
from app.scene.model import ObjectInstance
from app.scene.verified import VerifiedImage

EventCallback = Callable[[str, dict], None]


class SupervisionError(RuntimeError):
    """The supervisor cannot follow what happened (an uncontrollable event it does not admit) or the
    generation livelocked past the event budget. Never raised under the chapter-4 supervisors, which are
    controllable and nonblocking; the ablation bench provokes it with weaker models."""


@dataclass
class GenerationStats:
    """Counters of one generation (used by the ablation bench)."""

    attempts: dict[str, int] = field(default_factory=dict)
    fetch_failures: int = 0
    rejections: int = 0


class SupervisedRun:
    """One call's trace, callback, counters and current object (``obj``: the id events are recorded for)."""

    def __init__(self, on_event: EventCallback | None) -> None:
        self.trace: list[str] = []
        self.on_event = on_event
        self.obj = ""
        self.stats = GenerationStats()

    def callback(self, event: str, info: dict) -> None:
        entry = f"{event}({self.obj})"
        self.trace.append(entry)
        if self.on_event is not None:
            self.on_event(entry, {**info, "event": event, "object": self.obj})


def step(rt: SupervisorRuntime, event: str) -> None:
    """Fire an event the supervisor enables (the generator checks ψ(x) before acting)."""
    if event not in rt.enabled():
        en = ", ".join(sorted(rt.enabled())) or "none"
        raise SupervisionError(f"{rt.automaton.name}: {event} is not enabled in state {rt.state} (enabled: {en})")
    rt.fire(event)


@dataclass
class Drawn:
    """An object in the scene: its instance record and the picture it was drawn from."""

    instance: ObjectInstance
    image: VerifiedImage
