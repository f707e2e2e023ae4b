"""The one module that composes the stages: text -> frames -> layout -> scene -> drawing -> robot.

It runs the steps of a create or an edit (one loop over named steps), reports progress (stage started /
finished, each supervisor event), and defines the scene record (``scene.json``) with its fidelity report; the
API and the CLI are thin wrappers over :class:`Pipeline`. A revision of a scene is fully
determined by (text, seed, edits in effect); :meth:`Pipeline.replay` rebuilds it from those.
"""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pydantic import BaseModel, Field

from app import canvas, language, layout, motion
from app.errors import SketchbotInputError
from app.language import lexicon as lx
from app.language.model import CountChoice, Description, EditCommand, EditKind, Entity, Relation, RelationFrame
from app.layout.contract import DRMRecord, LayoutRecord
from app.layout.model import Layout
from app.motion import export as motion_export
from app.motion.model import Drawing
from app.motion.paths import PathParams
from app.scene import EmbeddedLibrary, SceneGenerator, SqliteVerifiedLibrary, VerifiedLibrary, image_sources
from app.scene.model import ObjectInstance, Scene
from app.scene.web import WebSettings
from app.settings import Settings

#: The files every revision has, with their media types.
ARTEFACTS: dict[str, str] = {
    "scene.png": "image/png",
    "preview.png": "image/png",
    "drawing.svg": "image/svg+xml",
    "trajectory.json": "application/json",
    "trajectory.csv": "text/csv",
    "program.mod": "text/plain",
    "drawing.gcode": "text/plain",
    "scene.json": "application/json",
}


@dataclass(frozen=True)
class ProgressEvent:
    """``kind`` is stage_started, stage_finished, stage_skipped or supervisor_event."""

    kind: str
    stage: str
    data: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return {"kind": self.kind, "stage": self.stage, **self.data}


Progress = Callable[[ProgressEvent], None]


def _no_progress(_: ProgressEvent) -> None:
    return None


class ObjectSeen(BaseModel):
    id: str
    label: str
    visible_share: float = Field(description="Share of the object's silhouette a viewer sees (after occlusion).")


class RelationShown(BaseModel):
    agent: str
    relation: Relation
    themes: list[str]
    satisfied: bool = Field(description="The layout's check, by the placement's own predicate.")
    shown: bool = Field(description="A viewer sees it: satisfied, every object drawn and mostly visible.")
    why: str | None = Field(description="Why it is not shown, when it is not.")


class FacingShown(BaseModel):
    agent: str
    toward: str | None = Field(description="The object it is turned towards (or away from, when away).")
    away: bool
    side: str | None = Field(description="The side the text or the layout asks it to face: left or right.")
    drawn: str | None = Field(description="The side it faces as drawn; null: its picture faces the viewer.")
    shown: bool = Field(description="A viewer sees it turned the way the text says.")
    why: str | None = Field(description="Why it is not shown, when it is not.")


class WordNotDrawn(BaseModel):
    word: str
    why: str


class FidelityReport(BaseModel):
    """Does the drawing show what the sentence says: each stated relation, how much of each object is seen,
    and each word that names something not drawn, with the reason."""

    objects: list[ObjectSeen]
    relations: list[RelationShown]
    not_drawn: list[WordNotDrawn]
    facings: list[FacingShown] = Field(default_factory=list, description="Each way the text turns an object.")
    setting_alone: bool = Field(default=False, description="No object is drawn: the drawing is the setting's "
                                "backdrop alone (the text names a setting and nothing the library can draw, or an "
                                "edit removed the last object).")


#: An object less visible than this is "mostly hidden": a viewer may not recognise it.
MOSTLY_HIDDEN = 0.5


def fidelity_report(description: Description, lay: Layout, scene: Scene) -> FidelityReport:
    drawn = {o.id for o in scene.instances}
    labels = {e.id: e.label for e in description.entities}
    seen = {o.id: round(scene.visible_share(o.id), 3) for o in scene.instances}
    relations = []
    for check in lay.relations:
        ids = (check.agent, *check.themes)
        absent = [labels.get(i, i) for i in ids if i not in drawn]
        hidden = [f"{labels.get(i, i)} ({seen[i]:.0%} visible)" for i in ids if i in seen and seen[i] < MOSTLY_HIDDEN]
        if absent:
            why: str | None = "not drawn: no picture of " + ", ".join(repr(a) for a in absent)
        elif not check.satisfied:
            why = check.why or "the layout could not place it together with the other relations"
        elif hidden:
            why = "holds in the layout, but mostly hidden: " + ", ".join(hidden)
        else:
            why = None
        relations.append(RelationShown(agent=check.agent, relation=Relation(check.relation),
                                       themes=list(check.themes), satisfied=check.satisfied, shown=why is None,
                                       why=why))
    # what the text said of an object an edit removed: not shown, with why (a cup on a removed table)
    relations += [RelationShown(agent=check.agent, relation=Relation(check.relation), themes=list(check.themes),
                                satisfied=False, shown=False, why=check.why or "an edit removed one of its objects")
                  for check in lay.removed]
    return FidelityReport(
        facings=_facings_shown(description, lay, scene, labels),
        setting_alone=not scene.instances,
        objects=[ObjectSeen(id=o.id, label=o.label, visible_share=seen[o.id]) for o in scene.instances],
        relations=relations,
        # words the language stage read but left out (with its reason), then labels without a picture
        not_drawn=[*(WordNotDrawn(word=n.word, why=n.why) for n in description.not_drawn),
                   *_backdrop_not_drawn(description, lay.context),
                   *(WordNotDrawn(word=label, why="the library has no picture of it") for label in scene.missing)],
    )


def _backdrop_not_drawn(description: Description, context: str) -> list[WordNotDrawn]:
    """The backdrop words the chosen context's backdrop does not draw ("a zebra near a stone wall" on the field:
    only a room's backdrop has a wall), each reported, not lost."""
    return [WordNotDrawn(word=w, why=f"the {context} backdrop has no {w} and the library no picture of it")
            for w in description.backdrop
            if (where := lx.BACKDROP_DRAWN_IN.get(w)) is not None and context not in where]


def _facings_shown(description: Description, lay: Layout, scene: Scene, labels: dict[str, str]) -> list[FacingShown]:
    drawn = {o.id: o for o in scene.instances}
    wanted = {o.id: o.facing for o in lay.objects}
    out = []
    for f in description.facings:
        inst = drawn.get(f.agent)
        side = wanted.get(f.agent)
        if inst is None:
            why: str | None = f"not drawn: no picture of {labels.get(f.agent, f.agent)!r}"
        elif f.toward is not None and f.toward not in drawn:
            why = f"not drawn: no picture of {labels.get(f.toward, f.toward)!r}"
        elif side is None:
            why = f"the {labels.get(f.toward or '', 'other object')} is straight in front of it or behind it"
        elif inst.facing is None:
            why = f"the picture of the {inst.label} faces the viewer: it cannot be turned to a side"
        elif inst.facing != side:
            why = f"drawn facing {inst.facing}"
        else:
            why = None
        out.append(FacingShown(agent=f.agent, toward=f.toward, away=f.away, side=side,
                               drawn=inst.facing if inst is not None else None, shown=why is None, why=why))
    return out


class SceneRecord(BaseModel):
    """The scene record: ``scene.json`` of every revision, and the body of the API's scene (which adds the
    scene's id, revision, creation time and links). Its one definition; the parts are the stages' records."""

    text: str
    seed: int
    edits: list[str] = Field(description="The edits in effect in this revision, in order.")
    context: str
    entities: list[Entity] = Field(description="The objects to draw, in order of first mention.")
    frames: list[RelationFrame] = Field(description="Relation frames (agent, verb, relation, themes), Fig. 4.3.")
    counts: list[CountChoice] = Field(
        default_factory=list, description="How many of each object the text asks for and how each count was chosen "
        "(as written, a default, comparisons solved together, capped at the most of one object drawn).")
    drm: DRMRecord
    layout: LayoutRecord
    objects: list[ObjectInstance] = Field(description="The drawn objects, with the picture's provenance and licence.")
    missing: list[str] = Field(description="Labels for which the library has no picture (not drawn).")
    warnings: list[str]
    trace: list[str] = Field(description="Supervisor events executed while generating, in order.")
    timings: dict[str, float] = Field(description="Seconds per stage.")
    drawing: dict[str, Any] = Field(description="Strokes, pen-down and pen-up length (mm), pen lifts, time (s).")
    fidelity: FidelityReport


@dataclass
class _Run:
    """The working record of one create or edit, which the steps fill in, one field each."""

    text: str
    seed: int
    edits: list[str]
    commands: list[EditCommand]
    report: Progress
    base: SceneState | None = None  # the revision an edit starts from
    edit_text: str | None = None
    command: EditCommand | None = None
    description: Description | None = None
    layout: Layout | None = None
    scene: Scene | None = None
    drawing: Drawing | None = None
    trajectory: Any = None


@dataclass(frozen=True)
class Step:
    """One named step of a run (as spaCy's components): ``run(pipeline, record)``, or skipped, saying why."""

    name: str
    run: Callable[[Pipeline, _Run], None] | None
    skipped_because: str = ""


def _parse_description(p: Pipeline, r: _Run) -> None:
    with p._language_lock:
        r.description = language.parse_description(r.text, **p._words)
    p._check_drawable(r.description)


def _plan(p: Pipeline, r: _Run) -> None:
    assert r.description is not None
    r.layout = layout.plan_layout(r.description, seed=r.seed, has_asset=p.library.has_label)


def _generate(p: Pipeline, r: _Run) -> None:
    assert r.description is not None and r.layout is not None
    # the layout as drawn: a held thing slid onto its holder's hand moves its box (app.scene.holding)
    r.scene, r.layout = p.generator.generate_with_layout(r.layout, r.description, seed=r.seed,
                                                         on_event=_supervisor_events(r.report))


def _parse_edit(p: Pipeline, r: _Run) -> None:
    assert r.base is not None and r.edit_text is not None
    with p._language_lock:
        # the edit's words resolve through the library's labels and synonyms too ("the bat": the baseball bat)
        r.command = language.parse_edit(r.edit_text, r.base.description.entities, _previous_target(r.base),
                                        names=p.library.resolve, **p._words)
    if r.command.kind is EditKind.UNDO:
        raise SketchbotInputError("'undo' goes back to the previous revision: use the undo action")
    r.description = layout.edited_description(r.base.description, r.command)
    p._check_object_count(r.description, "the edit would make it")


def _apply_edit(p: Pipeline, r: _Run) -> None:
    assert r.base is not None and r.command is not None
    r.scene, r.layout = p.generator.apply_edit(
        r.base.scene, r.base.layout, r.base.description, r.command, seed=r.seed, on_event=_supervisor_events(r.report)
    )


def _strokes(p: Pipeline, r: _Run) -> None:
    assert r.scene is not None
    r.drawing = motion.extract_drawing(r.scene.raster)


def _paths(p: Pipeline, r: _Run) -> None:
    assert r.drawing is not None
    # deterministic mode: an iteration budget, not the clock, so a revision replays byte for byte
    r.drawing = motion.plan_paths(r.drawing, PathParams(deterministic=True, seed=r.seed))


def _robot(p: Pipeline, r: _Run) -> None:
    assert r.drawing is not None
    r.trajectory = motion.plan_trajectory(r.drawing)


_DRAWING_STEPS = (Step("strokes", _strokes), Step("paths", _paths), Step("robot", _robot))
#: A new scene: the description parsed, laid out, composed under the supervisors, drawn.
CREATE_STEPS: tuple[Step, ...] = (
    Step("language", _parse_description), Step("layout", _plan), Step("scene", _generate), *_DRAWING_STEPS
)
#: An edit changes the layout inside the tuning supervisor's run (scene stage), not by replanning.
EDIT_STEPS: tuple[Step, ...] = (
    Step("language", _parse_edit), Step("layout", None, "the edit moves objects within the scene stage"),
    Step("scene", _apply_edit), *_DRAWING_STEPS,
)
#: Stage names, in order, as the progress stream reports them (the export is Pipeline.export).
STAGES: tuple[str, ...] = (*(step.name for step in CREATE_STEPS), "export")


@dataclass
class SceneState:
    """Everything one revision is, in memory."""

    text: str
    seed: int
    edits: list[str]
    description: Description
    layout: Layout
    scene: Scene
    drawing: Drawing
    trajectory: Any  # app.motion.Trajectory
    timings: dict[str, float] = field(default_factory=dict)
    edit_commands: list[EditCommand] = field(default_factory=list)

    @property
    def warnings(self) -> list[str]:
        return [
            *(f"no picture of {label!r} in the library; it is left out of the drawing" for label in self.scene.missing),
            *(f"more of {c.label!r} than a scene draws: {c.count} drawn ({c.how})"
              for c in self.description.counts if c.capped),
            *([f"no object is drawn: the scene is the {self.layout.context} backdrop alone"]
              if not self.scene.instances else []),
        ]


class Pipeline:
    """Composes the stages. Safe to share between threads: the spaCy pipeline runs under a lock here, the
    library and the verified library lock themselves, and the scene generator keeps each call's state apart."""

    def __init__(
        self,
        *,
        library_dir: Path | None = None,
        data_dir: Path | None = None,
        width_px: int = canvas.WIDTH_PX,
        height_px: int = canvas.HEIGHT_PX,
        max_objects: int = 30,
        max_text_chars: int = language.MAX_TEXT_CHARS,
        spacy_model: str = language.DEFAULT_MODEL,
        web: WebSettings | None = None,
        image_dir: Path | None = None,
        verified_library: VerifiedLibrary | None = None,
    ) -> None:
        """``data_dir``: where the verified local library (section 4.4.3) persists; in memory without it, unless
        ``verified_library`` is given (the scaled deployment's, in PostgreSQL).
        Image sources: the web when ``web.enabled``, then ``image_dir``, the embedded library always last."""
        self.library = EmbeddedLibrary(library_dir) if library_dir is not None else EmbeddedLibrary.default()
        verified = verified_library
        if verified is None and data_dir is not None:
            verified = SqliteVerifiedLibrary(data_dir / "verified")
        self.generator = SceneGenerator(
            image_sources(self.library, web, image_dir), verified_library=verified, width_px=width_px,
            height_px=height_px, library=self.library,
        )
        self.max_objects = max_objects
        # for every parse of the language stage: its limits, its model, and the labels this scene stage can draw
        # (passed in, as has_asset is to the layout stage: the language stage reads no library)
        self._words: dict[str, Any] = {"max_chars": max_text_chars, "model": spacy_model,
                                       "pictured": frozenset(self.library.label_names())}
        self._language_lock = threading.Lock()

    @classmethod
    def from_settings(cls, settings: Settings) -> Pipeline:
        """The pipeline the settings describe; the API and the CLI both build theirs here. With a PostgreSQL
        scene store (``SKETCHBOT_STORE``) the verified library is in that database too, shared by every node."""
        verified: VerifiedLibrary | None = None
        if settings.store_is_postgresql:
            from app.store.postgres_verified import PostgresVerifiedLibrary  # the embedded default never loads it

            verified = PostgresVerifiedLibrary(settings.store)
        return cls(
            verified_library=verified,
            library_dir=settings.library_dir,
            data_dir=settings.data_dir,
            width_px=settings.scene_width_px,
            height_px=settings.scene_height_px,
            max_objects=settings.max_objects,
            max_text_chars=settings.max_text_chars,
            spacy_model=settings.spacy_model,
            web=WebSettings(
                enabled=settings.web_search, allow_loopback=settings.web_allow_loopback, timeout_s=settings.web_timeout,
                max_bytes=settings.web_max_bytes, cache_dir=settings.data_dir / "cache" / "web",
                openverse_url=settings.openverse_url, commons_url=settings.commons_url,
            ),
            image_dir=settings.image_dir,
        )

    def warm_up(self) -> None:
        """Load what the first request would otherwise wait for (the spaCy pipeline, ~1 s; the matching
        solver of the pen-up plan, ~0.5 s)."""
        with self._language_lock:
            language.load_nlp(self._words["model"])
        motion.load_solvers()

    #: The stage names a run reports, in order (the page lists them from the job's first event).
    stages = STAGES

    # --- the first steps alone, for the CLI commands that stop early ---------------------------
    def describe(self, text: str) -> Description:
        run = self._run(CREATE_STEPS, _Run(text, 0, [], [], _no_progress), {}, until="language")
        assert run.description is not None
        return run.description

    def plan(self, text: str, seed: int) -> tuple[Description, Layout]:
        run = self._run(CREATE_STEPS, _Run(text, seed, [], [], _no_progress), {}, until="layout")
        assert run.description is not None and run.layout is not None
        return run.description, run.layout

    def plan_many(self, texts: Sequence[str], seed: int) -> list[Layout | SketchbotInputError]:
        """Layouts of many descriptions, parsed in one batch; a failing one gives its error."""
        with self._language_lock:
            parsed = language.parse_descriptions(list(texts), **self._words)
        out: list[Layout | SketchbotInputError] = []
        for item in parsed:
            if isinstance(item, SketchbotInputError):
                out.append(item)
                continue
            try:
                self._check_drawable(item)
                run = _Run(item.text, seed, [], [], _no_progress, description=item)
                _plan(self, run)
                assert run.layout is not None
                out.append(run.layout)
            except SketchbotInputError as exc:
                out.append(exc)
        return out

    # --- whole scenes ----------------------------------------------------------------------------
    def create(self, text: str, seed: int = 0, progress: Progress | None = None) -> SceneState:
        timings: dict[str, float] = {}
        return self._state(self._run(CREATE_STEPS, _Run(text, seed, [], [], progress or _no_progress), timings),
                           timings)

    def edit(self, state: SceneState, edit_text: str, progress: Progress | None = None) -> SceneState:
        """Apply one edit in words; returns the next revision's state. Undo is the caller's (revisions)."""
        timings: dict[str, float] = {}
        run = _Run(state.text, state.seed, [*state.edits, edit_text], list(state.edit_commands),
                   progress or _no_progress, base=state, edit_text=edit_text)
        run = self._run(EDIT_STEPS, run, timings)
        assert run.command is not None
        run.commands.append(run.command)
        return self._state(run, timings)

    def replay(self, text: str, seed: int, edits: Sequence[str], progress: Progress | None = None) -> SceneState:
        """Rebuild a revision from its text, seed and the edits in effect (deterministic)."""
        state = self.create(text, seed, progress)
        for edit_text in edits:
            state = self.edit(state, edit_text, progress)
        return state

    # --- outputs ---------------------------------------------------------------------------------
    def record(self, state: SceneState) -> dict[str, Any]:
        """The JSON scene record (``scene.json``; the API adds id, revision and links)."""
        return SceneRecord(
            text=state.text, seed=state.seed, edits=list(state.edits), context=state.layout.context,
            entities=list(state.description.entities), frames=list(state.description.frames),
            counts=list(state.description.counts), drm=state.layout.drm_record(), layout=state.layout.record(),
            objects=list(state.scene.instances),
            missing=list(state.scene.missing), warnings=state.warnings, trace=list(state.scene.trace),
            timings={k: round(v, 4) for k, v in state.timings.items()}, drawing=motion.drawing_stats(state.drawing),
            fidelity=fidelity_report(state.description, state.layout, state.scene),
        ).model_dump(mode="json")

    def artefacts(self, state: SceneState, progress: Progress | None = None) -> dict[str, bytes]:
        return self.export(state, progress)[1]

    def export(self, state: SceneState, progress: Progress | None = None) -> tuple[dict[str, Any], dict[str, bytes]]:
        """The record and the files of a revision; ``scene.json`` is that record, byte for byte (so it
        cannot hold the export stage's own time, which is measured after it was written)."""
        with self._stage("export", progress or _no_progress, state.timings):
            record = self.record(state)
            # the motion stage's one export bundle (the CLI's robot command writes the same files)
            files = {"scene.png": motion_export.png_bytes(state.scene.preview),
                     **motion_export.export_bundle(state.trajectory),
                     "scene.json": json.dumps(record, indent=2).encode()}
            return record, files

    # --- internals -------------------------------------------------------------------------------
    def _run(self, steps: Sequence[Step], run: _Run, timings: dict[str, float], until: str | None = None) -> _Run:
        """The one loop that runs steps: each reports started / finished (with its time) or skipped."""
        for step in steps:
            if step.run is None:
                run.report(ProgressEvent("stage_skipped", step.name, {"reason": step.skipped_because}))
            else:
                with self._stage(step.name, run.report, timings):
                    step.run(self, run)
            if step.name == until:
                break
        return run

    @staticmethod
    def _state(run: _Run, timings: dict[str, float]) -> SceneState:
        assert run.description is not None and run.layout is not None and run.scene is not None
        assert run.drawing is not None and run.trajectory is not None
        return SceneState(run.text, run.seed, run.edits, run.description, run.layout, run.scene, run.drawing,
                          run.trajectory, timings, run.commands)

    def _check_object_count(self, description: Description, what: str) -> None:
        if len(description.entities) > self.max_objects:
            raise SketchbotInputError(
                f"{what} {len(description.entities)} objects; a scene holds at most {self.max_objects}"
            )

    def _check_drawable(self, description: Description) -> None:
        self._check_object_count(description, "the description names")
        # a named setting is drawn alone, its backdrop with no object ("an empty road at night", "a unicorn in a
        # field" with no picture of one): refused only when there is not even that to draw
        if not any(self.library.has_label(e.label) for e in description.entities) and not description.names_setting:
            labels = ", ".join(sorted({repr(e.label) for e in description.entities}))
            # and the words the language stage left out, with why, so the user sees every word accounted for
            left_out = "".join(f"; {n.word!r}: {n.why}" for n in description.not_drawn)
            raise SketchbotInputError(f"no drawable object: the library has no picture of {labels}{left_out}")

    @staticmethod
    @contextmanager
    def _stage(name: str, report: Progress, timings: dict[str, float]) -> Iterator[None]:
        report(ProgressEvent("stage_started", name))
        start = time.perf_counter()
        yield
        timings[name] = time.perf_counter() - start
        report(ProgressEvent("stage_finished", name, {"seconds": round(timings[name], 4)}))


def _supervisor_events(report: Progress) -> Callable[[str, dict[str, Any]], None]:
    """The scene stage's supervisor events, reported as progress."""

    def on_event(name: str, info: dict[str, Any]) -> None:
        report(ProgressEvent("supervisor_event", "scene", {"event": name, **info}))

    return on_event


def _previous_target(state: SceneState) -> str | None:
    """The object the last edit changed or added ("it" in the next edit); a removed object is no referent."""
    for command in reversed(state.edit_commands):
        if command.kind is EditKind.REMOVE:
            return None
        if command.target is not None:
            return command.target
    return None
