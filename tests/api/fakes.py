"""A stand-in pipeline for testing the service and the routes without the stages.

It follows the real Pipeline's contract: deterministic in (text, seed, edits), progress events,
SketchbotInputError for bad words. The end-to-end tests use the real one.
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

from app.errors import SketchbotInputError
from app.language.text import MAX_TEXT_CHARS, text_problem
from app.pipeline import ProgressEvent


@dataclass
class FakeState:
    text: str
    seed: int
    edits: list[str] = field(default_factory=list)


class FakePipeline:
    stages = ("language", "scene")  # what _work reports
    def __init__(self, delay_s: float = 0.0) -> None:
        self.delay_s = delay_s
        self.replays = 0
        self.gate = threading.Event()
        self.gate.set()

    def warm_up(self):
        pass

    def create(self, text, seed=0, progress=None):
        found = text_problem(text, "description", max_chars=MAX_TEXT_CHARS)  # the real stage's check
        if found is not None:
            raise SketchbotInputError(found[1])
        if "nothing" in text:
            raise SketchbotInputError(f"no drawable object found in {text!r}")
        self._work(progress)
        return FakeState(text, seed)

    def edit(self, state, edit_text, progress=None):
        found = text_problem(edit_text, "edit", max_chars=MAX_TEXT_CHARS)
        if found is not None:
            raise SketchbotInputError(found[1])
        if "gibberish" in edit_text:
            raise SketchbotInputError("could not understand the edit; try 'make the dog bigger'")
        self._work(progress)
        return FakeState(state.text, state.seed, [*state.edits, edit_text])

    def replay(self, text, seed, edits, progress=None):
        self.replays += 1
        return FakeState(text, seed, list(edits))

    def _work(self, progress):
        for stage in ("language", "scene"):
            if progress:
                progress(ProgressEvent("stage_started", stage))
            self.gate.wait(10)
            time.sleep(self.delay_s)
            if progress:
                if stage == "scene":
                    progress(ProgressEvent("supervisor_event", "scene", {"event": "retrieve_img(dog_1)"}))
                progress(ProgressEvent("stage_finished", stage, {"seconds": self.delay_s}))

    def record(self, state):
        size = 0.2 + 0.05 * sum("bigger" in e for e in state.edits)
        return {
            "text": state.text, "seed": state.seed, "edits": list(state.edits), "context": "indoor",
            "entities": [{"id": "dog_1", "label": "dog", "text": "a dog", "properties": [], "sentence": 0}],
            "frames": [],
            "drm": {"ids": ["dog_1"], "matrix": [[0]], "order": ["dog_1"]},
            "layout": {"text": state.text, "context": "indoor",
                       "objects": [{"id": "dog_1", "label": "dog", "box": [0.1, 0.1, size, size], "z": 0}],
                       "relations": []},
            "objects": [], "missing": [], "warnings": [], "trace": ["retrieve_img(dog_1)"],
            "timings": {"language": 0.0}, "drawing": {"strokes": 1},
            "fidelity": {"objects": [], "relations": [], "not_drawn": []},
        }

    def export(self, state, progress=None):
        return self.record(state), self.artefacts(state, progress)

    def artefacts(self, state, progress=None):
        body = f"{state.text}|{state.seed}|{'/'.join(state.edits)}".encode()
        return {"scene.png": b"PNG" + body, "drawing.svg": b"<svg>" + body + b"</svg>", "scene.json": b"{}",
                "preview.png": b"P", "trajectory.json": b"{}", "trajectory.csv": b"t", "program.mod": b"MODULE",
                "drawing.gcode": b"G0"}


class WorkerFake(FakePipeline):
    """The stand-in for a generation worker process (made there by a picklable factory, e.g.
    ``functools.partial(WorkerFake, hold=path)``): while the file ``hold`` exists each stage waits, and with
    ``spin`` it waits busy, in pure Python, as the real stages hold a core (a thread of the server doing that
    would hold the server's GIL)."""

    def __init__(self, delay_s: float = 0.0, hold: str | None = None, spin: bool = False) -> None:
        super().__init__(delay_s)
        self.hold = Path(hold) if hold is not None else None
        self.spin = spin

    def _work(self, progress):
        for stage in ("language", "scene"):
            if progress:
                progress(ProgressEvent("stage_started", stage))
            while self.hold is not None and self.hold.exists():
                if self.spin:
                    sum(i * i for i in range(20_000))
                else:
                    time.sleep(0.01)
            time.sleep(self.delay_s)
            if progress:
                progress(ProgressEvent("stage_finished", stage, {"seconds": self.delay_s}))
