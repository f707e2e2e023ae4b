"""Scene generation under the chapter-4 supervisors (section 4.4.3, Fig. 4.6; Table 4.1).

The generator never decides the order of operations itself: for every object (in the DRM order of the
layout) it steps a :class:`~app.des.SupervisorRuntime` and executes only events the current supervisor
state enables. The uncontrollable verdicts (affirmative / negative) are fed from what detection and
comparison report.

- S1, retrieved-image evaluation (:func:`~app.des.models.scene.retrieval_supervisor`): retrieve_img ->
  detect -> compare -> affirmative: segment, save into the verified library | negative: change_img while
  the attempt bound allows, else stop (the object is reported missing, never substituted).
- S2, scene synthesis (:func:`~app.des.models.scene.synthesis_supervisor`): retrieve_img (from the verified
  library) -> resize (fit the layout box) -> merge (into the scene, drawn in z order).
- Tuning (:func:`~app.des.models.scene.tuning_supervisor`) for the edits (:mod:`app.scene.editing`): zoom_in /
  zoom_out / move + merge, change_img + resize + merge, add + retrieve_img + resize + merge, remove + merge.

Every executed event is recorded as ``"event(object_id)"`` in ``Scene.trace`` and reported to
``on_event(trace_entry, info)``. Generation is deterministic given the seed: the seed picks which of the
candidate pictures S1 tries first (weighted towards the source's top ranks). A generator keeps no state of
a call (that is the call's :class:`~app.scene.supervision.SupervisedRun`): threads may share one.
"""

from __future__ import annotations

import threading
import zlib
from collections.abc import Callable, Collection, Sequence
from dataclasses import replace
from pathlib import Path

import numpy as np

from app import canvas
from app.des import Automaton, SupervisorRuntime
from app.des.models.scene import (
    AFFIRMATIVE,
    CHANGE_IMG,
    COMPARE,
    DETECT,
    MERGE,
    MERGED,
    NEGATIVE,
    RESIZE,
    RETRIEVE_IMG,
    SAVE,
    SAVED,
    SEGMENT,
    STOP,
    retrieval_supervisor,
    synthesis_supervisor,
)
from app.errors import SketchbotInputError
from app.language.lexicon import NUMBER_WORDS
from app.language.model import LYING, Description, EditCommand
from app.language.relations import is_holding
from app.layout.ground import ground_band
from app.layout.kinds import SUPPORT_DEPTH, label_group
from app.layout.model import Layout, LayoutObject
from app.layout.sizing import size_factor
from app.scene.boxes import layout_box
from app.scene.compose import SIZE_FACTORS, Paper, Placement, clipped, colour_of, compose, fit_box, silhouette
from app.scene.containers import in_containers, spread_middles
from app.scene.editing import edit_scene
from app.scene.holding import hold_in_hands
from app.scene.in_setting import in_setting, lying_on_undrawn
from app.scene.library import Asset, EmbeddedLibrary
from app.scene.model import ObjectInstance, Scene
from app.scene.occupants import seat_occupants
from app.scene.render import SHARED_CUTOUTS, Cutout, content_aspect
from app.scene.seating import LYING_ON, SEATED, SEATED_ON, posed_pairs, seat_of, seat_people, standing_box
from app.scene.segment import DeepLabSegmenter, PhotoSegmenter, TitleDetector
from app.scene.sources import Candidate, Fetched, FetchError, FolderSource, ImageSource
from app.scene.supervision import Drawn, EventCallback, GenerationStats, SupervisedRun, SupervisionError, step
from app.scene.verified import (
    CuratedDetector,
    Detector,
    MemoryVerifiedLibrary,
    Segmenter,
    VerifiedImage,
    VerifiedLibrary,
    compare_labels,
)
from app.scene.web import WebSettings, web_sources
from app.scene.worn import wear

#: How strongly the first picture tried prefers the layout box's shape (per unit of |log aspect ratio|).
SHAPE_FIT = 3.0


#: The library tag of a picture of a thing standing on the ground ("umbrella on ground"): not offered first for a
#: thing in someone's hand.
GROUND_TAG = "ground"

#: How far a thing resting on a support's picture sinks into it, as a share of its own height (a cat sits in a
#: cushion a little; a plate's rim is not a knife edge).
RESTING_SINK = 0.04


#: Relations that already say where a thing is vertically: a thing in one is never rested on an implicit support.
_PLACED_VERTICALLY = frozenset({"on", "in", "under", "above", "below", "hanging_from", "around", "between"})
#: How near a thing's foot must be to a support's support line (canvas heights) for the layout to have set it there.
IMPLICIT_REACH = 0.06


def implicit_supports(layout: Layout) -> dict[str, str]:
    """Things the layout stood on a support without an "on" in the text: thing id -> support id.

    The layout gives what is beside or near a thing on a support that support too ("a cat on a desk near a
    laptop": the laptop on the desk, :func:`app.layout.arrangement.sibling_constraints`), so its foot is at the
    support's support line (:data:`app.layout.kinds.SUPPORT_DEPTH`), above the ground band. The support's picture
    is often lower than its box (a table drawn in perspective, fitted to the box's width), and such a thing left
    at its box floats over the table top. A thing counts when no relation places it vertically, its foot is
    above the top of its ground band (:func:`app.layout.ground.ground_band`), its middle is over the support's box,
    it is narrower than the support, and its foot is within :data:`IMPLICIT_REACH` of the support line; the support
    is a known support or carries something said to be on it. The highest such support is taken.
    """
    placed_vertically = {r.agent for r in layout.relations if r.relation in _PLACED_VERTICALLY}
    carriers = {r.themes[0] for r in layout.relations if r.relation == "on" and len(r.themes) == 1}
    out: dict[str, str] = {}
    for o in layout.objects:
        if o.id in placed_vertically:
            continue
        x, y, w, h = o.box
        foot, mid = y + h, x + w / 2
        top, _, _ = ground_band(layout.context, o.label)
        if foot >= top - 0.02:
            continue  # on the ground (or near it): not lifted onto anything
        best: tuple[float, str] | None = None
        for s in layout.objects:
            if s.id == o.id or (s.id not in carriers and s.label.lower() not in SUPPORT_DEPTH):
                continue
            sx, sy, sw, sh = s.box
            line = sy + SUPPORT_DEPTH.get(s.label.lower(), 0.0) * sh
            if (sx <= mid <= sx + sw and w <= sw and abs(foot - line) <= IMPLICIT_REACH
                    and (best is None or line < best[0])):  # (narrower than the support: it fits on it)
                best = (line, s.id)
        if best is not None:
            out[o.id] = best[1]
    return out


#: Words before a noun that are no part of the kind it names ("the", "two").
_DETERMINERS = frozenset({"a", "an", "the", "this", "that", "these", "those", "some", "his", "her", "their", "its",
                          "my", "our", "your", "another", "other", "one"})


class SceneGenerator:
    """Composes a :class:`~app.scene.model.Scene` from a layout, driven by the S1 / S2 / tuning supervisors.

    ``sources`` are tried in order for candidates (the embedded library is the default and the fallback);
    ``verified_library`` keeps the images that passed S1 and is reused across scenes. Size adjectives are
    the layout's (its boxes are already scaled); ``apply_size_adjectives=True`` scales pictures here instead,
    for layouts that do not. Colour adjectives always tint the preview.
    """

    def __init__(
        self,
        sources: Sequence[ImageSource] | None = None,
        verified_library: VerifiedLibrary | None = None,
        width_px: int = canvas.WIDTH_PX,
        height_px: int = canvas.HEIGHT_PX,
        *,
        max_attempts: int = 3,
        detector: Detector | None = None,
        segmenter: Segmenter | None = None,
        library: EmbeddedLibrary | None = None,
        candidates_per_source: int = 8,
        apply_size_adjectives: bool = False,
        retrieval_model: Callable[[int], Automaton] = retrieval_supervisor,
        max_events_per_object: int = 1000,
    ) -> None:
        if width_px < 16 or height_px < 16:
            raise SketchbotInputError(f"scene size {width_px} x {height_px} px is too small (minimum 16 x 16)")
        if width_px * height_px > 64_000_000:
            raise SketchbotInputError(f"scene size {width_px} x {height_px} px is too large")
        self.library = library or EmbeddedLibrary.default()
        self.sources: list[ImageSource] = list(sources) if sources else [self.library]
        self.verified: VerifiedLibrary = verified_library if verified_library is not None else MemoryVerifiedLibrary()
        self.width, self.height = int(width_px), int(height_px)
        self.max_attempts = max_attempts
        if detector is None:
            # curated library pictures: the hand-verified label; photos: DeepLab when its weights are cached,
            # else the source's title (an unverified verdict)
            photo: Detector = (DeepLabSegmenter() if DeepLabSegmenter.available()
                               else TitleDetector(self.library.resolve))
            detector = CuratedDetector(fallback=photo)
        self.detector = detector
        self.segmenter = segmenter or PhotoSegmenter()
        self.candidates_per_source = candidates_per_source
        self.apply_size_adjectives = apply_size_adjectives
        self.retrieval_model = retrieval_model
        self.max_events_per_object = max_events_per_object
        self._cutouts = SHARED_CUTOUTS
        # the papers of the backgrounds drawn so far; the lock keeps two calls from building one twice
        self._papers: dict[str, Paper] = {}
        self._papers_lock = threading.Lock()
        self.stats = GenerationStats()  # the counters of the last generate / apply_edit call to finish

    # ------------------------------------------------------------------ labels
    def canonical(self, label: str) -> str:
        return self.library.resolve(label) or label.lower().strip()

    def same_object(self, a: str, b: str) -> bool:
        return self.canonical(a) == self.canonical(b)

    def candidates_by_source(self, label: str, properties: Sequence[str] = ()) -> list[list[Candidate]]:
        """Per source (in order), its candidates for a label in its rank order (empty sources dropped)."""
        out: list[list[Candidate]] = []
        for src in self.sources:
            found = src.search(label, limit=self.candidates_per_source, properties=properties)
            if found:
                out.append(list(found))
        return out

    def candidates(self, label: str, properties: Sequence[str] = ()) -> list[Candidate]:
        """All candidates of every source for a label, sources in order, each in its rank order."""
        out: list[Candidate] = []
        seen: set[tuple[str, str]] = set()
        for group in self.candidates_by_source(label, properties):
            for c in group:
                k = (c.provenance.source, c.key)
                if k not in seen:
                    seen.add(k)
                    out.append(c)
        return out

    def _source_of(self, candidate: Candidate) -> ImageSource:
        for src in self.sources:
            if getattr(src, "name", None) == candidate.provenance.source or (
                src is self.library and candidate.key in self.library.assets
            ):
                return src
        if candidate.key in self.library.assets:
            return self.library
        raise FetchError(f"no source for candidate {candidate.key!r}")

    def _fetch(self, candidate: Candidate) -> Fetched:
        src = self._source_of(candidate)
        return src.fetch(candidate)

    # ------------------------------------------------------------------ S1
    def _first_pick(self, n: int, rng: np.random.Generator) -> int:
        """Seeded choice of the candidate S1 tries first: P(rank r) ∝ 1 / (r + 1)^2."""
        if n <= 1:
            return 0
        w = 1.0 / (np.arange(n, dtype=np.float64) + 1.0) ** 2
        return int(rng.choice(n, p=w / w.sum()))

    def _first_pick_shaped(self, n: int, rng: np.random.Generator, fit: np.ndarray) -> int:
        """As :meth:`_first_pick`, times ``fit`` (how well each candidate's shape fits the layout box)."""
        if n <= 1:
            return 0
        w = fit[:n] / (np.arange(n, dtype=np.float64) + 1.0) ** 2
        return int(rng.choice(n, p=w / w.sum()))

    def _shape_fit(self, candidates: Sequence[Candidate], box_aspect: float | None) -> np.ndarray | None:
        """exp(-SHAPE_FIT * |log(aspect / box aspect)|) per candidate whose content aspect is known (library
        assets; others 1): a picture is fitted inside its layout box keeping its aspect, so a picture of
        another shape than the box would be drawn smaller than the layout planned."""
        if box_aspect is None or box_aspect <= 0:
            return None
        fit = np.ones(len(candidates))
        for i, c in enumerate(candidates):
            a = self.library.assets.get(c.key)
            if a is not None and a.box[2] > 0 and a.box[3] > 0:
                fit[i] = np.exp(-SHAPE_FIT * abs(np.log((a.box[2] / a.box[3]) / box_aspect)))
        return fit

    def _evaluate(self, run: SupervisedRun, label: str, order: list[Candidate]) -> VerifiedImage | None:
        """Run S1 over candidates in the given order; the verified image, or None (object missing)."""
        rt = SupervisorRuntime(self.retrieval_model(self.max_attempts), on_event=run.callback)
        idx = 0
        fetched: Fetched | None = None
        found = detected_verified = False
        if not order:
            step(rt, STOP)
            return None
        steps = 0
        while not rt.is_marked():
            steps += 1
            if steps > self.max_events_per_object:
                raise SupervisionError(f"{rt.automaton.name}: livelock, {run.obj} still in state {rt.state} after "
                                       f"{self.max_events_per_object} steps")
            enabled = rt.enabled()
            if RETRIEVE_IMG in enabled or CHANGE_IMG in enabled:
                ev = RETRIEVE_IMG if RETRIEVE_IMG in enabled else CHANGE_IMG
                if ev == CHANGE_IMG:
                    if idx + 1 >= len(order) and STOP in enabled:
                        step(rt, STOP)  # no other picture to change to
                        break
                    idx = (idx + 1) % len(order)  # a model without a stop walks the ranking again
                try:
                    fetched = self._fetch(order[idx])
                except FetchError:
                    fetched = None
                    run.stats.fetch_failures += 1
                step(rt, ev)
                run.stats.attempts[run.obj] = run.stats.attempts.get(run.obj, 0) + 1
            elif DETECT in enabled:
                detection = None
                if fetched is not None:
                    try:
                        detection = self.detector.detect(label, order[idx], fetched)
                    except FetchError:
                        detection = None
                step(rt, DETECT)
                found = detection is not None and compare_labels(label, detection, self.same_object)
                detected_verified = bool(detection is not None and detection.verified)
                step(rt, COMPARE)
                if not found:
                    run.stats.rejections += 1
                step(rt, AFFIRMATIVE if found else NEGATIVE)  # uncontrollable: the verdict observed
            elif SEGMENT in enabled:
                assert fetched is not None
                try:
                    cut, ok = self.segmenter.segment(label, order[idx], fetched)
                except FetchError:
                    cut, ok = fetched, False
                step(rt, SEGMENT)
                image = VerifiedImage(label=self.canonical(label), candidate=order[idx], fetched=cut,
                                      verified=ok and detected_verified)
                self.verified.save(image)
                step(rt, SAVE)
            elif STOP in enabled:
                step(rt, STOP)
            else:  # pragma: no cover - the supervisor is nonblocking; this would be a model bug
                raise RuntimeError(f"{rt.automaton.name}: stuck in state {rt.state}")
        if rt.state == SAVED:
            return self.verified.find(self.canonical(label), order[idx].key)
        return None  # MISSING: attempts exhausted or nothing to try

    def obtain(self, run: SupervisedRun, label: str, properties: Sequence[str], rng: np.random.Generator,
                box_aspect: float | None = None, turned: bool = False, named: Sequence[str] = (),
                held: bool = False) -> VerifiedImage | None:
        """The picture for an object. Per source in order, one bounded S1 run over its candidates (the seed
        picks which of the first source's pictures is tried first); the next source (e.g. the embedded
        library after a web source) only when S1 ends in ``missing``. A seeded pick already in the verified
        library is taken from there directly (S2 alone). ``turned``: the object is to face a side (the text says
        which, or the layout turns it to what it relates to), so the first pick is a picture drawn in profile when
        the source has one (one facing the viewer cannot show it). ``named``: the names the text gives the object
        where they are narrower than the label it is drawn as ("a canoe", drawn with a boat's picture; see
        :meth:`named_kind`): the first pick is a picture of that kind when the source has one (the library's
        canoe, not its sailboat). ``held``: the object is in someone's hand, so the first pick is not a picture of it
        standing on the ground (the library's "umbrella on ground", a beach umbrella with its shadow)."""
        groups = self.candidates_by_source(label, properties)
        if groups:
            fit = self._shape_fit(groups[0], box_aspect)
            kind = np.array([bool(named) and self._pictures_kind(c, named) for c in groups[0]], np.float64)
            if kind.any():
                fit = (fit if fit is not None else np.ones(len(groups[0]))) * kind
            if held:
                in_hand = np.array([not self._on_ground(c) for c in groups[0]], dtype=np.float64)
                if in_hand.any():
                    fit = (fit if fit is not None else np.ones(len(groups[0]))) * in_hand
            if turned:
                profile = np.array([self.picture_facing(c) is not None for c in groups[0]], dtype=np.float64)
                if profile.any():
                    fit = (fit if fit is not None else np.ones(len(groups[0]))) * profile
            first = (self._first_pick(len(groups[0]), rng) if fit is None or bool(np.all(fit == 1.0))
                     else self._first_pick_shaped(len(groups[0]), rng, fit))
            g0 = groups[0]
            groups[0] = [g0[first], *g0[:first], *g0[first + 1:]]
            hit = self.verified.find(self.canonical(label), groups[0][0].key)
            if hit is not None:
                return hit
        else:
            groups = [[]]  # S1 still runs: with nothing to retrieve it stops at once (object missing)
        for group in groups:
            image = self._evaluate(run, label, group)
            if image is not None:
                return image
        return None

    def _on_ground(self, candidate: Candidate) -> bool:
        """Whether a candidate is a library picture of the thing standing on the ground (tagged so)."""
        asset = self.candidate_asset(candidate)
        return asset is not None and GROUND_TAG in asset.tags

    def named_kind(self, description: Description, obj: LayoutObject) -> tuple[str, ...]:
        """The names the text gives an object that may be narrower than the library label it is drawn as: its label
        ("speedboat", drawn as a boat), the last two words and the last word of its text ("a guide dog", "a red
        canoe"); () when they are all the library label."""
        try:
            words = [w for w in description.entity(obj.id).text.lower().split()
                     if w not in _DETERMINERS and w not in NUMBER_WORDS]
        except KeyError:
            words = []
        drawn_as = (self.library.resolve(obj.label) or obj.label).lower()
        names = [obj.label.lower(), " ".join(words[-2:]), words[-1] if words else ""]
        return tuple(dict.fromkeys(n for n in names if n and n not in (drawn_as, drawn_as + "s")))

    def _pictures_kind(self, candidate: Candidate, names: Sequence[str]) -> bool:
        """Whether a candidate is a library picture of a kind one of ``names`` names (or its plural): its title, or
        the title's words run together ("motorboat" of "motor boat")."""
        asset = self.candidate_asset(candidate)
        if asset is None:
            return False
        title = asset.title.lower()
        forms = {f for w in names for f in (w, w[:-1] if w.endswith("s") else w, w[:-2] if w.endswith("es") else w)}
        return bool(forms & {title, title.replace(" ", "")})

    def box_aspect(self, box: tuple[float, float, float, float]) -> float | None:
        """Width / height in pixels of a normalised layout box."""
        w, h = box[2] * self.width, box[3] * self.height
        return w / h if w > 0 and h > 0 else None

    # ------------------------------------------------------------------ S2 / tuning helpers
    def fit(self, image: VerifiedImage, box: tuple[float, float, float, float], properties: Sequence[str],
             ) -> tuple[int, int, int, int]:
        x, y, w, h = box
        px = (x * self.width, y * self.height, w * self.width, h * self.height)
        scale = size_factor(properties, SIZE_FACTORS) if self.apply_size_adjectives else 1.0
        asset = self.candidate_asset(image.candidate)
        if asset is not None:
            scale *= asset.scale  # a picture of a head alone is drawn at a head's size
        return fit_box(content_aspect(image.fetched), px, scale)

    def picture_facing(self, candidate: Candidate) -> str | None:
        """The side a picture's subject faces as drawn: the library's own record of it; None for a picture from
        elsewhere (a web photo: not known) or one that faces the viewer."""
        asset = self.candidate_asset(candidate)
        return asset.facing if asset is not None else None

    def candidate_asset(self, candidate: Candidate) -> Asset | None:
        """The library asset a candidate picture is, or None for a picture from elsewhere (a folder's file or a web
        photo may share a library asset's key, not its provenance)."""
        asset = self.library.assets.get(candidate.key)
        return asset if asset is not None and asset.id == candidate.provenance.asset_id else None

    def mirrored(self, obj: LayoutObject, image: VerifiedImage) -> bool:
        """Whether the picture is drawn mirrored: when the layout asks the object to face one side and the picture
        faces the other (a picture facing the viewer, or of unknown facing, is drawn as it is)."""
        drawn = self.picture_facing(image.candidate)
        return obj.facing is not None and drawn is not None and drawn != obj.facing

    def drawn_facing(self, image: VerifiedImage, flip: bool) -> str | None:
        """The side the object faces as drawn: its picture's, the other one when mirrored."""
        side = self.picture_facing(image.candidate)
        return None if side is None else ({"left": "right", "right": "left"}[side] if flip else side)

    def instance(self, obj: LayoutObject, image: VerifiedImage, box_px: tuple[int, int, int, int],
                  properties: Sequence[str]) -> ObjectInstance:
        flip = self.mirrored(obj, image)
        return ObjectInstance(id=obj.id, label=obj.label, box_px=box_px, z=obj.z, flip=flip,
                              facing=self.drawn_facing(image, flip),
                              asset=image.candidate.provenance, verified=image.verified, colour=colour_of(properties))

    def _synthesise(self, run: SupervisedRun, obj: LayoutObject, image: VerifiedImage, properties: Sequence[str],
                    ) -> Drawn:
        """S2: retrieve_img (verified library) -> resize -> merge."""
        rt = SupervisorRuntime(synthesis_supervisor(), on_event=run.callback)
        step(rt, RETRIEVE_IMG)
        box_px = self.fit(image, obj.box, properties)
        step(rt, RESIZE)
        drawn = Drawn(self.instance(obj, image, box_px, properties), image)
        step(rt, MERGE)
        assert rt.state == MERGED
        return drawn

    def properties(self, description: Description, obj: LayoutObject) -> tuple[str, ...]:
        try:
            return tuple(description.entity(obj.id).properties)
        except KeyError:
            return tuple(obj.properties)

    @staticmethod
    def object_rng(seed: int, object_id: str, salt: str = "") -> np.random.Generator:
        return np.random.default_rng([int(seed) & 0xFFFFFFFF, zlib.crc32(f"{salt}:{object_id}".encode())])

    # ------------------------------------------------------------------ composition
    def render(self, drawn: Sequence[Drawn], context: str, seed: int, trace: list[str],
                missing: list[str]) -> Scene:
        placements = []
        for d in drawn:
            inst = d.instance
            placements.append(Placement(id=inst.id, box_px=inst.box_px, z=inst.z, flip=inst.flip,
                                        cutout=self._cutout(d), colour=inst.colour))
        bg = self.library.background(context, self.width, self.height)
        paper = None
        if bg is not None:
            with self._papers_lock:
                paper = self._papers.get(bg[0].asset_id)
                if paper is None:
                    paper = self._papers[bg[0].asset_id] = Paper.from_background(bg[1])
        raster, preview, masks = compose(self.width, self.height, placements, paper)
        whole = {p.id: int(silhouette(p.cutout.colour, p.cutout.line).sum()) for p in placements}
        return Scene(width=self.width, height=self.height, context=context, seed=seed,
                     instances=[d.instance for d in drawn], raster=raster, preview=preview, masks=masks,
                     silhouette_px=whole,
                     trace=trace, missing=missing, background=bg[0] if bg else None,
                     pictures={d.instance.id: d.image for d in drawn})

    # ------------------------------------------------------------------ public API
    def generate(self, layout: Layout, description: Description, *, seed: int,
                 on_event: EventCallback | None = None) -> Scene:
        """Generate the scene of a layout: S1 then S2 per object in DRM order, then compose in z order."""
        return self.generate_with_layout(layout, description, seed=seed, on_event=on_event)[0]

    def generate_with_layout(self, layout: Layout, description: Description, *, seed: int,
                             on_event: EventCallback | None = None) -> tuple[Scene, Layout]:
        """:meth:`generate`, and the layout as drawn: a held thing slid onto the hand that holds it moves its
        layout box too, and its holding relation is judged on the drawing (:mod:`app.scene.holding`)."""
        run = SupervisedRun(on_event)
        by_id = {o.id: o for o in layout.objects}
        order = [i for i in layout.order if i in by_id] + [o.id for o in layout.objects if o.id not in layout.order]
        drawn: list[Drawn] = []
        missing: list[str] = []
        held = {fr.agent for fr in description.frames if is_holding(fr.verb)}
        for oid in order:
            obj = by_id[oid]
            run.obj = oid
            props = self.properties(description, obj)
            # a side to face, said by the text or given by the layout (a woman beside the horse she relates to,
            # two dogs facing each other): a picture in profile shows it, one facing the viewer cannot
            turned = obj.facing is not None
            image = self.obtain(run, obj.label, props, self.object_rng(seed, oid), self.box_aspect(obj.box), turned,
                                named=self.named_kind(description, obj), held=oid in held)
            if image is None:
                missing.append(obj.label)
                continue
            drawn.append(self._synthesise(run, obj, image, props))
        self.stats = run.stats
        drawn, layout = self.in_windows(self.rest_on_supports(drawn, layout), layout, description)
        drawn, layout = self.in_containers(drawn, layout, description)
        drawn, layout = self.in_setting(drawn, layout, description, seed)
        drawn, layout = self.seated(drawn, layout, description, seed)
        drawn, layout = self.held_in_hands(drawn, layout, description)
        drawn, layout = self.worn_on_wearers(drawn, layout, description)
        return self.render(drawn, layout.context, seed, run.trace, missing), layout

    def worn_on_wearers(self, drawn: list[Drawn], layout: Layout, description: Description,
                        fixed: Collection[str] = ()) -> tuple[list[Drawn], Layout]:
        """Worn things drawn on their wearers' heads, eyes, necks and backs (but those of ``fixed``: an edit put
        them where they are), and the worn relations judged on the drawing (:func:`app.scene.worn.wear`)."""
        aspects = {d.instance.id: content_aspect(d.image.fetched) for d in drawn}
        poses = {d.instance.id: (a.pose if (a := self.library_asset(d)) is not None else None) for d in drawn}
        return wear(drawn, layout, description, self.silhouette, aspects, poses, (self.width, self.height), fixed)

    def seated(self, drawn: list[Drawn], layout: Layout, description: Description, seed: int,
               movable: Collection[str] | None = None) -> tuple[list[Drawn], Layout]:
        """People sitting on a seat or riding a mount drawn seated, hips on the seat, people lying on a bed, a sofa
        or a bench drawn lying on it, and those relations judged on the drawing
        (:func:`app.scene.seating.seat_people`). ``movable`` (after an edit): only those of it drawn seated or
        lying, and those drawn so on a seat, mount or bed of it, are posed again; all when None."""
        return seat_people(drawn, layout, description, asset_of=self.library_asset,
                           posed_picture=lambda d, pose: self.posed_picture(d, seed, pose), sil=self.silhouette,
                           size=(self.width, self.height), movable=movable, reseat_only=movable is not None)

    def in_setting(self, drawn: list[Drawn], layout: Layout, description: Description, seed: int,
                   movable: Collection[str] | None = None) -> tuple[list[Drawn], Layout]:
        """Swimmers drawn partly under water and people lying on the ground drawn lying
        (:func:`app.scene.in_setting.in_setting`); ``movable`` as for :meth:`seated`."""
        return in_setting(drawn, layout, description, posed_picture=lambda d, pose: self.posed_picture(d, seed, pose),
                          asset_of=self.library_asset, size=(self.width, self.height), movable=movable)

    def in_containers(self, drawn: list[Drawn], layout: Layout, description: Description,
                      movable: Collection[str] | None = None) -> tuple[list[Drawn], Layout]:
        """Things in a bowl, a basket or a vase drawn in it, over its rim (:func:`app.scene.containers.
        in_containers`); ``movable`` as for :meth:`seated`."""
        return in_containers(drawn, layout, description, asset_of=self.library_asset, sil=self.silhouette,
                             size=(self.width, self.height), movable=movable)

    def in_windows(self, drawn: list[Drawn], layout: Layout, description: Description,
                   movable: Collection[str] | None = None) -> tuple[list[Drawn], Layout]:
        """People and animals in a vehicle drawn seen through its windows (:func:`app.scene.occupants.
        seat_occupants`); ``movable`` as for :meth:`seated`."""
        return seat_occupants(drawn, layout, description, asset_of=self.library_asset, size=(self.width, self.height),
                              movable=movable)

    def library_asset(self, d: Drawn) -> Asset | None:
        """The library asset a drawn object's picture is, or None for a picture from elsewhere."""
        return self.candidate_asset(d.image.candidate)

    def posed_picture(self, d: Drawn, seed: int, pose: str = SEATED) -> tuple[Asset, VerifiedImage] | None:
        """The library's picture in pose ``pose`` (seated, lying) for a drawn person: the one it has when already
        drawn so, else one of its label's, picked by the object's seeded rng. None for a person drawn from another
        source (a user's own picture is kept) or a label the library has no picture in that pose of."""
        current = self.library_asset(d)
        if current is None:
            return None
        posed = self.library.posed(d.instance.label, pose)
        if not posed:
            return None
        asset = current if current in posed else posed[int(self.object_rng(seed, d.instance.id, pose).integers(
            len(posed)))]
        return asset, self.library_image(asset, d.instance.label)

    def library_image(self, asset: Asset, label: str) -> VerifiedImage:
        """A library asset as the verified picture of ``label`` (curated: verified by hand)."""
        cand = self.library.candidate(asset, self.canonical(label))
        return VerifiedImage(self.canonical(label), cand, self.library.fetch(cand))

    def stand_up(self, run: SupervisedRun, drawn: list[Drawn], layout: Layout, description: Description,
                 seed: int, moved: Collection[str] = ()) -> tuple[list[Drawn], Layout]:
        """People drawn seated or lying whom the text (after an edit) no longer sits or lays on anything, or whom
        the edit moved (``moved``: off the seat or the bed, where the user put them), get a standing picture again,
        as generation would pick it, standing where they sat or lay."""
        sitting = {p for p, _, _ in posed_pairs(layout, description,
                                                {d.instance.id: d.instance.label for d in drawn})}
        sitting |= {e.id for e in description.entities if e.state == LYING}  # on the ground (app.scene.in_setting)
        # laid on a thing not drawn, or no longer drawn ("remove the bed" under a sleeping dog): still lying, on the
        # ground where the removal let them down (app.scene.in_setting.lying_on_undrawn)
        sitting |= set(lying_on_undrawn(description, {d.instance.id for d in drawn}))
        out, boxes = list(drawn), {}
        for k, d in enumerate(drawn):
            asset = self.library_asset(d)
            if asset is None or asset.pose is None or (d.instance.id in sitting and d.instance.id not in moved):
                continue
            try:
                obj = layout.object(d.instance.id)
            except KeyError:
                continue
            props = self.properties(description, obj)
            image = self.obtain(run, obj.label, props, self.object_rng(seed, obj.id), None, obj.facing is not None)
            if image is None:
                continue
            box = fit_box(content_aspect(image.fetched), standing_box(d, asset))
            flip = self.mirrored(obj, image)
            out[k] = Drawn(replace(d.instance, box_px=box, asset=image.candidate.provenance, verified=image.verified,
                                   flip=flip, facing=self.drawn_facing(image, flip)), image)
            boxes[obj.id] = layout_box(box, self.width, self.height)
        if not boxes:
            return drawn, layout
        return out, replace(layout, objects=[replace(o, box=boxes[o.id]) if o.id in boxes else o
                                             for o in layout.objects])

    def held_in_hands(self, drawn: list[Drawn], layout: Layout, description: Description,
                      movable: Collection[str] | None = None) -> tuple[list[Drawn], Layout]:
        """Held things slid onto the pictures of the hands that hold them (those of ``movable``, all when None),
        and the holding relations judged on the drawing (:func:`app.scene.holding.hold_in_hands`)."""
        return hold_in_hands(drawn, layout, description, self.silhouette, (self.width, self.height), movable)

    def _cutout(self, d: Drawn) -> Cutout:
        """The drawn object's picture cut out at its drawn size (cached), clipped to what is seen of it."""
        _, _, w, h = d.instance.box_px
        cut = self._cutouts.get(f"{d.image.candidate.provenance.source}:{d.image.key}", d.image.fetched, w, h)
        clip = d.instance.clip_px
        return cut if clip is None else clipped(cut, d.instance.box_px, d.instance.flip, clip)

    def silhouette(self, d: Drawn) -> np.ndarray:
        """The silhouette of a drawn object's picture at its drawn size, as drawn (mirrored when flipped)."""
        cut = self._cutout(d)
        sil = silhouette(cut.colour, cut.line)
        return sil[:, ::-1] if d.instance.flip else sil

    def rest_on_supports(self, drawn: list[Drawn], layout: Layout, movable: Collection[str] | None = None,
                         settle: bool = False) -> list[Drawn]:
        """What is "on" something is drawn resting on the support's picture, not on its box: the top of a
        mountain's, a bed's or a rock's picture is lower than its box's top away from its highest point (a goat
        "on a hill" beside the peak, a cat on a bed's mattress beside its headboard would float). An object
        drawn above the highest point of its support's silhouette under the middle of it is lowered onto it
        (sunk by :data:`RESTING_SINK` of its height, as a thing sits on a surface); one already touching or
        sunk in is left where it is. A support whose picture records the surface things stand on (a seat, a
        saddle, a boat's or a bridge's deck, the face of a plate, a tray or a cutting board: ``Asset.seat``)
        carries them there when it is under the thing's middle: a dog "on a boat" stands on the deck, not on the
        top of the sail, which is the silhouette's highest point above it; a sandwich on a plate on the plate's
        well, not on its back rim. Supports are settled before what is on them. ``movable`` (after an edit): only
        those of it are rested (a new picture of a sofa: the cat on it); all when None. ``settle``: raised onto the
        surface too when sunk in (an edit re-placed it on a new picture by its place in the old one's box, which
        says nothing of where the new one's back or top is: a bird on a grazing horse, whose back is lower in its
        box than a standing one's)."""
        at = {d.instance.id: k for k, d in enumerate(drawn)}
        supports: dict[str, list[str]] = {}
        for r in layout.relations:
            if len(r.themes) != 1 or r.agent not in at or r.themes[0] not in at:
                continue
            # "in" too where the picture records the surface: "a man in a boat" stands on its deck, "a cat in an
            # armchair" on its seat (a container, a vehicle seen through its windows, a room records none)
            if movable is not None and r.agent not in movable:
                continue
            if r.relation == "on" or (r.relation == "in" and self._recorded_surface(drawn[at[r.themes[0]]])):
                supports.setdefault(r.agent, []).append(r.themes[0])
        for agent, support in implicit_supports(layout).items():
            if agent in at and support in at:
                supports.setdefault(agent, [support])
        out = self._spread_on_surfaces(list(drawn), supports, at, movable)
        pending = list(supports)
        while pending:
            ready = [a for a in pending if not any(t in pending for t in supports[a])] or pending[:1]  # (a cycle)
            for agent in ready:
                pending.remove(agent)
                thing = out[at[agent]]
                # a person on a seat, a mount or a bed is seated or laid down after this (app.scene.seating), or
                # left as the layout put it (the feet on the floor in front of a bench): never stood up on the
                # seat, the horse's back or the blanket
                sits = label_group(thing.instance.label) == "person"
                out[at[agent]] = self._rested(thing, [out[at[t]] for t in supports[agent]], settle=settle,
                                              recorded=lambda s, sits=sits: not (
                                                  sits and s.instance.label.lower() in SEATED_ON | LYING_ON))
                self._carry_contents(out, at, layout, agent, thing, supports, movable)
        return out

    def _carry_contents(self, out: list[Drawn], at: dict[str, int], layout: Layout, holder: str, before: Drawn,
                        supports: dict[str, list[str]], movable: Collection[str] | None) -> None:
        """What is in ``holder`` moves with it when it is rested (``before``: as it was): "a bucket of fish on a
        boat" lowered the bucket from the top of the sail onto the deck and left the fish at the top of the sail.
        Not what rests on something itself (it is rested in its turn), nor, after an edit, what may not move; what
        is in the carried things goes with them."""
        bx, by, _, _ = before.instance.box_px
        nx, ny, _, _ = out[at[holder]].instance.box_px
        dx, dy = nx - bx, ny - by
        if not dx and not dy:
            return
        stack, seen = [holder], {holder}
        while stack:
            h = stack.pop()
            for r in layout.relations:
                k = r.agent
                if (r.relation != "in" or r.themes != (h,) or k not in at or k in seen or k in supports
                        or (movable is not None and k not in movable)):
                    continue
                seen.add(k)
                stack.append(k)
                inst = out[at[k]].instance
                x, y, w, h_ = inst.box_px
                box = (max(0, min(x + dx, self.width - w)), max(0, min(y + dy, self.height - h_)), w, h_)
                out[at[k]] = Drawn(replace(inst, box_px=box), out[at[k]].image)

    def _spread_on_surfaces(self, drawn: list[Drawn], supports: dict[str, list[str]], at: dict[str, int],
                            movable: Collection[str] | None) -> list[Drawn]:
        """Several things on one support whose picture records its surface (the face of a plate, a tray's, a
        table's top), when one of them is beside that surface, spread along it in their left-to-right order:
        "five apples on a plate" had the two outer ones on the plate's back rim, floating over its edge. The
        layout places them on the support's box, which knows nothing of where the picture's surface ends. A
        person laid down or seated there after this (app.scene.seating) is left alone; after an edit, only when
        all of them may move."""
        loads: dict[str, list[str]] = {}
        for agent, under in supports.items():
            if len(under) == 1 and label_group(drawn[at[agent]].instance.label) != "person":
                loads.setdefault(under[0], []).append(agent)
        for support, things in loads.items():
            asset = self.library_asset(drawn[at[support]])
            if len(things) < 2 or asset is None or asset.seat is None or (
                    movable is not None and not set(things) <= set(movable)):
                continue
            surface = seat_of(drawn[at[support]], asset)
            boxes = {k: drawn[at[k]].instance.box_px for k in things}
            middles = {k: b[0] + b[2] / 2 for k, b in boxes.items()}
            if surface.x1 <= surface.x0 or all(surface.x0 <= m <= surface.x1 for m in middles.values()):
                continue
            ordered = sorted(things, key=lambda k: (middles[k], k))
            for k, m in zip(ordered, spread_middles(surface.x0, surface.x1, [boxes[k][2] for k in ordered]),
                            strict=True):
                ax, ay, aw, ah = boxes[k]
                x = int(round(m - aw / 2))
                thing = drawn[at[k]]
                drawn[at[k]] = Drawn(replace(thing.instance, box_px=(max(0, min(x, self.width - aw)), ay, aw, ah)),
                                     thing.image)
        return drawn

    def _rested(self, thing: Drawn, supports: Sequence[Drawn],
                recorded: Callable[[Drawn], bool] = lambda s: True, settle: bool = False) -> Drawn:
        """``thing`` lowered onto the highest of its supports' pictures under it (said on two: "a cup on a book
        on a table" read both ways, it rests on the book, the higher); onto a recorded surface (a deck, a seat)
        raised too, when the layout sank it below: "a man in a boat" stands on the deck, not inside the hull."""
        if settle:
            thing = self._onto_recorded_span(thing, [s for s in supports if recorded(s)])
        ax, ay, aw, ah = thing.instance.box_px
        surfaces = [got for got in (self._surface_under(thing, s, recorded(s)) for s in supports) if got is not None]
        if not surfaces:
            return thing
        top, recorded = min(surfaces)
        shift = top + int(round(RESTING_SINK * ah)) - (ay + ah)
        if shift <= max(2, int(0.02 * ah)) and not ((recorded or settle) and -shift > max(2, int(0.02 * ah))):
            return thing  # touching or sunk in already (as a thing sinks into a cushion: not into a deck)
        y = max(0, min(ay + shift, self.height - ah))
        return Drawn(replace(thing.instance, box_px=(ax, y, aw, ah)), thing.image)

    def _onto_recorded_span(self, thing: Drawn, supports: Sequence[Drawn]) -> Drawn:
        """``thing`` slid sideways onto the recorded surface of the first support that records one, when its middle
        is beside it (re-placed on a new picture by its place in the old one's box: a man in a speedboat, whose deck
        is behind the windscreen, would stand on the windscreen)."""
        for support in supports:
            asset = self.library_asset(support)
            if asset is None or asset.seat is None:
                continue
            surface = seat_of(support, asset)
            ax, ay, aw, ah = thing.instance.box_px
            middle = ax + aw / 2
            if surface.x0 <= middle <= surface.x1:
                return thing
            # its whole width on the surface where it fits (not teetering at the end of the deck), else centred on it
            inset = min(aw / 2, (surface.x1 - surface.x0) / 2)
            x = int(round(min(max(middle, surface.x0 + inset), surface.x1 - inset) - aw / 2))
            return Drawn(replace(thing.instance, box_px=(max(0, min(x, self.width - aw)), ay, aw, ah)), thing.image)
        return thing

    def _recorded_surface(self, support: Drawn) -> bool:
        asset = self.library_asset(support)
        return asset is not None and asset.seat is not None

    def _surface_under(self, thing: Drawn, support: Drawn, recorded: bool = True) -> tuple[int, bool] | None:
        """(row px, recorded): the support's recorded surface under the thing's middle (True; when ``recorded``),
        else the highest row of the support's silhouette under the middle half of the thing (False), or None."""
        ax, _, aw, _ = thing.instance.box_px
        sx, sy, sw, sh = support.instance.box_px
        asset = self.library_asset(support) if recorded else None
        if asset is not None and asset.seat is not None:
            surface = seat_of(support, asset)
            if surface.x0 <= ax + aw / 2 <= surface.x1:
                return int(round(surface.y)), True
        lo, hi = max(ax + aw // 4, sx), min(ax + aw - aw // 4, sx + sw)
        if hi <= lo or sw <= 0 or sh <= 0:
            return None
        cols = self.silhouette(support)[:, lo - sx : hi - sx]
        filled = cols.any(axis=0)
        return (sy + int(np.argmax(cols, axis=0)[filled].min()), False) if filled.any() else None

    def apply_edit(self, scene: Scene, layout: Layout, description: Description, edit: EditCommand, *, seed: int,
                   on_event: EventCallback | None = None) -> tuple[Scene, Layout]:
        """One edit through the tuning supervisor (:mod:`app.scene.editing`); a new scene and layout (the inputs
        are not modified). Objects the edit does not touch keep their picture and placement exactly."""
        run = SupervisedRun(on_event)
        edited = edit_scene(self, scene, layout, description, edit, seed=seed, run=run)
        self.stats = run.stats
        return edited

    # ------------------------------------------------------------------ edit helpers
    def drawn_of(self, scene: Scene) -> list[Drawn]:
        """The pictures of a scene's instances (kept on scenes this generator made; library assets re-fetched)."""
        out = []
        for inst in scene.instances:
            kept = scene.pictures.get(inst.id)
            if isinstance(kept, VerifiedImage):
                out.append(Drawn(inst, kept))
                continue
            a = self.library.assets.get(inst.asset.asset_id)
            if a is None:
                hit = self.verified.find(self.canonical(inst.label), inst.asset.asset_id)
                if hit is None:
                    raise SketchbotInputError(
                        f"the picture of {inst.id} ({inst.asset.asset_id}) is no longer available")
                out.append(Drawn(inst, hit))
                continue
            cand = self.library.candidate(a, self.canonical(inst.label))
            out.append(Drawn(inst, VerifiedImage(self.canonical(inst.label), cand, self.library.fetch(cand))))
        return out

    def target_index(self, drawn: Sequence[Drawn], target: str | None, text: str) -> int:
        if not target:
            raise SketchbotInputError(f"which object? the edit {text!r} names none")
        for i, d in enumerate(drawn):
            if d.instance.id == target:
                return i
        for i, d in enumerate(drawn):
            if self.same_object(d.instance.label, target):
                return i
        present = ", ".join(d.instance.label for d in drawn) or "nothing"
        raise SketchbotInputError(f"there is no {target} in the scene (it has: {present})")

    def next_image(self, run: SupervisedRun, obj: LayoutObject, props: Sequence[str], current: VerifiedImage,
                    ) -> VerifiedImage | None:
        """The next candidate picture after the current one (rank order, wrapping), verified through S1; for a
        person drawn seated, the next seated picture of its label."""
        asset = self.candidate_asset(current.candidate)
        if asset is not None and asset.pose is not None:
            posed = [a for a in self.library.posed(obj.label, asset.pose) if a.id != asset.id]
            nxt = [a for a in posed if a.rank > asset.rank] + [a for a in posed if a.rank <= asset.rank]
            return self.library_image(nxt[0], obj.label) if nxt else None
        cands = self.candidates(obj.label, props)
        keys = [c.key for c in cands]
        start = keys.index(current.key) + 1 if current.key in keys else 0
        order = [c for c in cands[start:] + cands[:start] if c.key != current.key]
        if not order:
            return None
        hit = self.verified.find(self.canonical(obj.label), order[0].key)
        return hit if hit is not None else self._evaluate(run, obj.label, order)


def image_sources(
    library: EmbeddedLibrary, web: WebSettings | None = None, image_dir: Path | None = None
) -> list[ImageSource]:
    """The image sources, in order: the web (when ``web.enabled``), a user's folder of pictures
    (``image_dir``), then the embedded library (always last: the offline fallback)."""
    out: list[ImageSource] = list(web_sources(web or WebSettings()))
    if image_dir is not None:
        out.append(FolderSource(image_dir, resolve=library.resolve))
    out.append(library)
    return out


__all__ = ["GenerationStats", "SceneGenerator", "SupervisionError", "image_sources"]
