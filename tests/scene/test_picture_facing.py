"""The facing of pictures: each library picture records the side its subject faces as drawn, the layout says
which side each object is to face, and the scene mirrors a picture drawn facing the other way; the fidelity
report says whether each facing the text states is seen. Sentences of our own."""

from __future__ import annotations

import importlib.util
import json
from dataclasses import replace
from pathlib import Path

import pytest

from app.language.model import Description, Entity, Facing, Relation, RelationFrame
from app.layout import plan_layout
from app.layout.model import LayoutObject
from app.pipeline import Pipeline, fidelity_report
from app.scene import EmbeddedLibrary

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


def scene_of(pipeline: Pipeline, text: str, seed: int = 0):
    d, lay = pipeline.plan(text, seed)
    scene = pipeline.generator.generate(lay, d, seed=seed)
    return d, lay, scene


def centre_x(inst) -> float:
    return inst.box_px[0] + inst.box_px[2] / 2


def test_the_library_records_a_facing_per_picture(library: EmbeddedLibrary) -> None:
    sides = {a.id: a.facing for a in library.assets.values()}
    assert set(sides.values()) <= {None, "left", "right"}
    # OpenMoji's animals face left, the Abstract Scenes clipart right: no one default fits both
    assert sides["openmoji-1F40E"] == "left"  # horse
    assert sides["abstract-scenes-a_2s"] == "right"  # dog
    assert sides["openmoji-1F9CD"] is None  # a person standing, seen from the front
    assert sum(s is not None for s in sides.values()) >= 60


def test_library_json_holds_the_import_scripts_facings() -> None:
    spec = importlib.util.spec_from_file_location("import_library", ROOT / "scripts" / "import_library.py")
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    prefix = {"om": "openmoji-", "as": "abstract-scenes-", "sb": "sketchbot-"}
    want = {prefix[c.split(":")[0]] + c.split(":", 1)[1].replace(" ", "-"): side for c, side in mod.FACING.items()}
    index = json.loads((ROOT / "data" / "library" / "library.json").read_text())
    got = {a["id"]: a["facing"] for a in index["assets"] if a["facing"] is not None}
    assert got == want


@pytest.mark.parametrize("seed", range(4))
def test_an_animal_faces_what_it_stands_beside(pipeline: Pipeline, seed: int) -> None:
    _, _, scene = scene_of(pipeline, "A goat stands next to a wooden cart.", seed)
    goat, cart = scene.instance("goat_1"), scene.instance("cart_1")
    toward = "left" if centre_x(cart) < centre_x(goat) else "right"
    assert goat.facing == toward


def test_a_stated_facing_is_drawn_and_reported(pipeline: Pipeline) -> None:
    d, lay, scene = scene_of(pipeline, "A pony faces a girl who stands to its right.")
    pony, girl = scene.instance("horse_1"), scene.instance("girl_1")
    assert centre_x(girl) > centre_x(pony)
    assert pony.facing == "right"
    assert pony.flip  # OpenMoji's horse is drawn facing left: mirrored
    report = fidelity_report(d, lay, scene)
    assert [(f.agent, f.shown) for f in report.facings] == [("horse_1", True)]


def test_facing_away(pipeline: Pipeline) -> None:
    _, _, scene = scene_of(pipeline, "A cat sits to the left of a dog, turned away from it.")
    cat, dog = scene.instance("cat_1"), scene.instance("dog_1")
    assert centre_x(cat) < centre_x(dog)
    assert cat.facing == "left"


def test_a_side_is_drawn_with_a_picture_in_profile(pipeline: Pipeline) -> None:
    d, lay, scene = scene_of(pipeline, "A woman looks to the right.")
    woman = scene.instance("woman_1")
    assert woman.facing == "right"  # the standing woman faces the viewer: a picture in profile is taken
    assert fidelity_report(d, lay, scene).facings[0].shown


def test_a_picture_that_faces_the_viewer_is_reported(pipeline: Pipeline) -> None:
    d, lay, scene = scene_of(pipeline, "An owl stares at a mouse.")
    report = fidelity_report(d, lay, scene)
    (owl,) = report.facings
    assert not owl.shown and "faces the viewer" in (owl.why or "")


def test_a_new_picture_keeps_the_facing(pipeline: Pipeline) -> None:
    state = pipeline.create("A cat sits to the right of a bowl.", seed=0)
    before = state.scene.instance("cat_1")
    assert before.facing == "left"
    after = pipeline.edit(state, "replace the cat").scene.instance("cat_1")
    assert after.asset.asset_id != before.asset.asset_id
    assert after.facing == "left"  # mirrored or not, as the new picture is drawn


def test_layout_sides() -> None:
    ents = (Entity("boy", "boy", "boy"), Entity("owl", "owl", "owl"), Entity("kite", "kite", "kite"))
    frames = (RelationFrame("owl", Relation.RIGHT_OF, ("boy",)), RelationFrame("kite", Relation.LEFT_OF, ("boy",)))
    d = Description(text="t", entities=ents, frames=frames)
    for seed in range(3):
        lay = plan_layout(d, seed=seed)
        assert lay.object("boy").facing == "right"  # his first side partner is the owl, on his right
        assert lay.object("owl").facing is None  # the clipart owl is drawn from the front: it turns to nothing
        assert lay.object("kite").facing is None
        away = plan_layout(replace(d, facings=(Facing("boy", toward="owl", away=True),)), seed=seed)
        assert away.object("boy").facing == "left"
        side = plan_layout(replace(d, facings=(Facing("kite", side="right"),)), seed=seed)
        assert side.object("kite").facing == "right"


def test_the_layout_record_carries_the_side() -> None:
    rec = LayoutObject("a", "dog", (0.1, 0.1, 0.2, 0.2), 1, facing="left").to_dict()
    assert rec["facing"] == "left"


def test_a_picture_of_a_head_alone_is_drawn_at_a_heads_size(pipeline: Pipeline) -> None:
    state = pipeline.create("A wolf stands beside a sheep.", seed=0)
    body, box = state.scene.instance("wolf_1"), state.layout.object("wolf_1").box
    assert body.asset.asset_id == "sketchbot-wolf"  # the whole wolf is the first picture, drawn at the box's size
    assert body.box_px[3] > 0.55 * box[3] * pipeline.generator.height
    after = pipeline.edit(state, "replace the wolf")
    face, box = after.scene.instance("wolf_1"), after.layout.object("wolf_1").box
    assert face.asset.asset_id == "openmoji-1F43A"
    assert face.box_px[3] <= 0.55 * box[3] * pipeline.generator.height  # the face, not a wolf-sized face
    spec = importlib.util.spec_from_file_location("import_library", ROOT / "scripts" / "import_library.py")
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    index = json.loads((ROOT / "data" / "library" / "library.json").read_text())
    scaled = {a["id"]: a["scale"] for a in index["assets"] if "scale" in a}
    assert scaled == {"openmoji-" + c.split(":", 1)[1]: v for c, v in mod.DRAWN_SCALE.items()}


@pytest.mark.parametrize("seed", range(3))
@pytest.mark.parametrize("text", ["A woman stands next to a horse.", "A man walks beside a dog."])
def test_a_facing_the_layout_gives_is_drawn_with_a_picture_in_profile(pipeline: Pipeline, text: str,
                                                                     seed: int) -> None:
    """No facing is said, but the layout turns the person to the animal it relates to: a picture facing the viewer
    would not show it, so one in profile is taken (the library has both for people)."""
    d, lay, scene = scene_of(pipeline, text, seed)
    assert not d.facings
    person = next(o for o in lay.objects if o.label in ("woman", "man"))
    assert person.facing is not None
    assert scene.instance(person.id).facing == person.facing


@pytest.mark.parametrize("text", ["A cyclist waits at a traffic light.", "A girl riding a horse looks at a dog.",
                                  "A boy on a motorcycle next to a tree."])
def test_a_rider_faces_the_way_its_mount_goes(pipeline: Pipeline, text: str) -> None:
    _, lay, scene = scene_of(pipeline, text)
    rides = [r for r in lay.relations if r.relation == "on"]
    assert rides
    for r in rides:
        rider, mount = lay.object(r.agent), lay.object(r.themes[0])
        assert rider.facing == mount.facing
        drawn = scene.instance(mount.id).facing
        assert drawn is None or drawn == mount.facing  # the mount's picture mirrored to go that way
