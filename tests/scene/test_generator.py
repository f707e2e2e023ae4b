"""Supervisor-driven generation: traces, determinism, dirty sources, missing objects."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

import numpy as np
import pytest

from app.des import SupervisorRuntime, is_controllable, is_nonblocking
from app.des.models.scene import retrieval_supervisor, scene_plant, synthesis_supervisor, tuning_supervisor
from app.scene import Candidate, EmbeddedLibrary, Fetched, FetchError, SceneGenerator
from app.scene.verified import CuratedDetector, FingerprintDetector, MemoryVerifiedLibrary
from tests.scene.scene_inputs import make_scene_input

S1_OK = ["retrieve_img", "detect", "compare", "affirmative", "segment", "save"]
S2 = ["retrieve_img", "resize", "merge"]


def events_of(trace: Sequence[str], obj: str) -> list[str]:
    return [t.split("(")[0] for t in trace if t.endswith(f"({obj})")]


def test_trace_follows_s1_then_s2_in_drm_order(generator: SceneGenerator, dog_sofa) -> None:
    layout, desc = dog_sofa
    seen: list[tuple[str, dict]] = []
    scene = generator.generate(layout, desc, seed=3, on_event=lambda name, info: seen.append((name, info)))
    for oid in ("sofa_1", "dog_1", "chair_1"):
        assert events_of(scene.trace, oid) == S1_OK + S2
    # objects are handled one after another in the layout's DRM order
    firsts = [next(i for i, t in enumerate(scene.trace) if t.endswith(f"({o})")) for o in layout.order]
    assert firsts == sorted(firsts)
    assert [name for name, _ in seen] == scene.trace
    assert all(info["object"] and "supervisor" in info for _, info in seen)
    assert {i.id for i in scene.instances} == {"sofa_1", "dog_1", "chair_1"} and scene.missing == []
    assert all(i.verified for i in scene.instances)


def test_verified_library_is_reused(library: EmbeddedLibrary, dog_sofa) -> None:
    layout, desc = dog_sofa
    verified = MemoryVerifiedLibrary()
    g = SceneGenerator([library], verified, library=library)
    first = g.generate(layout, desc, seed=5)
    assert len(verified) == 3
    second = SceneGenerator([library], verified, library=library).generate(layout, desc, seed=5)
    for oid in ("sofa_1", "dog_1", "chair_1"):
        assert events_of(second.trace, oid) == S2  # S2 alone: the image is in the verified library
    assert np.array_equal(first.raster, second.raster)


def test_generation_is_deterministic_given_the_seed(library: EmbeddedLibrary, dog_sofa) -> None:
    layout, desc = dog_sofa
    a = SceneGenerator([library], library=library).generate(layout, desc, seed=11)
    b = SceneGenerator([library], library=library).generate(layout, desc, seed=11)
    assert np.array_equal(a.raster, b.raster) and np.array_equal(a.preview, b.preview)
    assert a.trace == b.trace and [i.to_dict() for i in a.instances] == [i.to_dict() for i in b.instances]
    pictures = {tuple(i.asset.asset_id for i in SceneGenerator([library], library=library)
                      .generate(layout, desc, seed=s).instances) for s in range(12)}
    assert len(pictures) > 1  # the seed chooses among the candidate pictures


def test_scene_contents(generator: SceneGenerator, dog_sofa) -> None:
    layout, desc = dog_sofa
    scene = generator.generate(layout, desc, seed=0)
    assert scene.raster.shape == (840, 1188) and scene.raster.dtype == np.uint8
    assert scene.preview.shape == (840, 1188, 3)
    assert scene.background is not None and scene.context == "indoor"
    for inst in scene.instances:
        x, y, w, h = inst.box_px
        obj = layout.object(inst.id)
        bx, by, bw, bh = obj.box
        # fitted inside the layout box, bottom-aligned (sizes adjectives: none here)
        assert x >= bx * scene.width - 1 and x + w <= (bx + bw) * scene.width + 1
        assert abs((y + h) - (by + bh) * scene.height) <= 1
        assert scene.masks[inst.id].any()
        assert inst.asset.licence
    d = scene.to_dict()
    assert d["objects"][0]["asset"]["attribution"] and d["trace"] == scene.trace


def test_front_object_hides_part_of_the_back_one(generator: SceneGenerator, dog_sofa) -> None:
    layout, desc = dog_sofa
    scene = generator.generate(layout, desc, seed=0)
    sofa_vis, dog_vis = scene.masks["sofa_1"], scene.masks["dog_1"]
    x, y, w, h = scene.instance("dog_1").box_px
    sx, sy, sw, sh = scene.instance("sofa_1").box_px
    overlap = np.zeros_like(sofa_vis)
    overlap[max(y, sy): min(y + h, sy + sh), max(x, sx): min(x + w, sx + sw)] = True
    assert (dog_vis & overlap).sum() > 500  # the dog covers part of the sofa's box ...
    assert not (dog_vis & sofa_vis).any()  # ... and those pixels are the dog's, not the sofa's


def test_size_and_colour_adjectives(library: EmbeddedLibrary) -> None:
    layout, desc = make_scene_input([("car_1", "car", (0.3, 0.3, 0.3, 0.3), 0)])
    plain = SceneGenerator([library], library=library).generate(layout, desc, seed=0)
    layout2, desc2 = make_scene_input([("car_1", "car", (0.3, 0.3, 0.3, 0.3), 0)],
                                      properties={"car_1": ("big", "blue")})
    same = SceneGenerator([library], library=library).generate(layout2, desc2, seed=0)
    assert same.instance("car_1").box_px == plain.instance("car_1").box_px  # the layout scales for "big"
    assert same.instance("car_1").colour == "blue" and plain.instance("car_1").colour is None
    big = SceneGenerator([library], library=library, apply_size_adjectives=True).generate(layout2, desc2, seed=0)
    assert big.instance("car_1").box_px[2] > plain.instance("car_1").box_px[2]


def test_unknown_object_is_reported_missing_not_substituted(generator: SceneGenerator) -> None:
    layout, desc = make_scene_input([("unicorn_1", "unicorn", (0.1, 0.1, 0.3, 0.5), 0),
                                     ("dog_1", "dog", (0.5, 0.4, 0.3, 0.4), 0)])
    scene = generator.generate(layout, desc, seed=0)
    assert scene.missing == ["unicorn"]
    assert events_of(scene.trace, "unicorn_1") == ["stop"]
    assert [i.id for i in scene.instances] == ["dog_1"]
    assert "unicorn_1" not in scene.masks


class DirtySource:
    """Serves library pictures under a label, with the first ``bad`` results wrong or failing."""

    name = "dirty"

    def __init__(self, library: EmbeddedLibrary, faults: Sequence[str]) -> None:
        self.library, self.faults = library, list(faults)

    def search(self, label: str, limit: int = 8, properties: Sequence[str] = ()) -> list[Candidate]:
        good = self.library.search(label, limit=1)
        if not good:
            return []
        out = []
        for i, fault in enumerate([*self.faults, "ok"]):
            c = good[0]
            out.append(replace(c, key=f"{fault}:{i}:{c.key}", rank=i, curated=False,
                               provenance=replace(c.provenance, source="dirty")))
        return out[:limit]

    def fetch(self, candidate: Candidate) -> Fetched:
        fault, _, key = candidate.key.split(":", 2)
        if fault == "fail":
            raise FetchError("connection refused")
        if fault == "wrong":  # a picture of something else under this label
            key = self.library.search("banana")[0].key
        if fault == "empty":
            return Fetched(data=b'<svg viewBox="0 0 72 72" xmlns="http://www.w3.org/2000/svg"></svg>',
                           media_type="image/svg+xml")
        return self.library._fetch(key)


def fingerprints(library: EmbeddedLibrary) -> FingerprintDetector:
    return FingerprintDetector({FingerprintDetector.fingerprint(library._fetch(a).data): asset.label
                                for a, asset in library.assets.items()})


def test_dirty_source_changes_image_until_affirmative(library: EmbeddedLibrary) -> None:
    layout, desc = make_scene_input([("dog_1", "dog", (0.3, 0.3, 0.3, 0.4), 0)])
    g = SceneGenerator([DirtySource(library, ["fail", "wrong"])], detector=fingerprints(library), library=library,
                       max_attempts=3)
    g._first_pick = lambda n, rng: 0  # type: ignore[method-assign]  # walk in rank order
    scene = g.generate(layout, desc, seed=0)
    assert events_of(scene.trace, "dog_1") == [
        "retrieve_img", "detect", "compare", "negative", "change_img", "detect", "compare", "negative",
        "change_img", "detect", "compare", "affirmative", "segment", "save", *S2]
    assert scene.missing == [] and scene.instance("dog_1").asset.source == "dirty"
    assert g.stats.fetch_failures == 1 and g.stats.rejections == 2


def test_attempt_bound_gives_up_and_reports_missing(library: EmbeddedLibrary) -> None:
    layout, desc = make_scene_input([("dog_1", "dog", (0.3, 0.3, 0.3, 0.4), 0)])
    g = SceneGenerator([DirtySource(library, ["wrong", "empty", "fail", "wrong"])], detector=fingerprints(library),
                       library=library, max_attempts=3)
    g._first_pick = lambda n, rng: 0  # type: ignore[method-assign]
    scene = g.generate(layout, desc, seed=0)
    ev = events_of(scene.trace, "dog_1")
    assert ev.count("negative") == 3 and ev[-1] == "stop" and "merge" not in ev
    assert scene.missing == ["dog"] and scene.instances == []


def test_library_fallback_after_dirty_source(library: EmbeddedLibrary) -> None:
    layout, desc = make_scene_input([("dog_1", "dog", (0.3, 0.3, 0.3, 0.4), 0)])
    # a detector that cannot verify the dirty pictures: S1 on the dirty source ends missing, then the library
    g = SceneGenerator([DirtySource(library, ["fail"]), library], detector=CuratedDetector(), library=library,
                       max_attempts=4)
    g._first_pick = lambda n, rng: 0  # type: ignore[method-assign]
    scene = g.generate(layout, desc, seed=0)
    assert scene.instance("dog_1").asset.source == "openmoji" and scene.instance("dog_1").verified
    ev = events_of(scene.trace, "dog_1")
    assert ev.count("retrieve_img") == 3 and ev.count("stop") == 1  # two S1 runs, then S2
    # the default detector takes the title of a non-curated picture: accepted, but marked unverified
    g2 = SceneGenerator([DirtySource(library, ["fail"]), library], library=library)
    g2._first_pick = lambda n, rng: 0  # type: ignore[method-assign]
    inst = g2.generate(layout, desc, seed=0).instance("dog_1")
    assert inst.asset.source == "dirty" and not inst.verified


@pytest.mark.parametrize("n", [1, 3, 5])
def test_executed_supervisors_are_controllable_and_nonblocking(n: int) -> None:
    plant = scene_plant()
    for sup in (retrieval_supervisor(n), synthesis_supervisor(), tuning_supervisor()):
        assert is_controllable(plant, sup).controllable, sup.name
        assert is_nonblocking(sup), sup.name
    rt = SupervisorRuntime(retrieval_supervisor(n))
    assert rt.plan()  # a marker state is reachable from the initial state


def test_weaker_s1_models_fail_as_the_dissertation_says(library: EmbeddedLibrary) -> None:
    """Without controllability a negative verdict has no admissible move; without the attempt bound an
    object whose pictures are all bad livelocks (the generator's event budget stops it)."""
    from app.des import Automaton
    from app.des.models.scene import EVENTS
    from app.scene.generator import SupervisionError

    def no_cont(_: int) -> Automaton:
        names = ["retrieve_img", "detect", "compare", "affirmative", "negative", "segment", "save", "stop"]
        tr = [("idle", "retrieve_img", "i"), ("idle", "stop", "missing"), ("i", "detect", "d"), ("d", "compare", "c"),
              ("c", "affirmative", "a"), ("a", "segment", "s"), ("s", "save", "saved")]
        return Automaton.from_transitions("no_cont", {e: EVENTS[e] for e in names},
                                          ["idle", "i", "d", "c", "a", "s", "saved", "missing"], "idle",
                                          ["saved", "missing"], tr)

    plant = scene_plant()
    assert not is_controllable(plant, no_cont(0)).controllable
    layout, desc = make_scene_input([("dog_1", "dog", (0.3, 0.3, 0.3, 0.4), 0)])
    g = SceneGenerator([DirtySource(library, ["wrong"])], detector=fingerprints(library), library=library,
                       retrieval_model=no_cont)
    g._first_pick = lambda n, rng: 0  # type: ignore[method-assign]
    with pytest.raises(SupervisionError, match="negative is not enabled"):
        g.generate(layout, desc, seed=0)
