"""Edits through the tuning supervisor: only the target changes; same inputs give byte-equal scenes."""

from __future__ import annotations

import numpy as np
import pytest

from app.errors import SketchbotInputError
from app.language.model import EditCommand, EditKind, Entity, Relation
from app.scene import SceneGenerator
from app.scene.boxes import layout_box
from app.scene.editing import ZOOM_IN_FACTOR
from app.scene.seating import LYING


def _same_except(a, b, target: str) -> None:
    for inst in a.instances:
        if inst.id != target:
            assert b.instance(inst.id) == inst  # same picture, same placement, same everything


def test_zoom_in_grows_only_the_target(generator: SceneGenerator, dog_sofa) -> None:
    layout, desc = dog_sofa
    scene = generator.generate(layout, desc, seed=0)
    raster_before = scene.raster.copy()
    edit = EditCommand(EditKind.ZOOM_IN, "make the dog bigger", target="dog")
    new, new_layout = generator.apply_edit(scene, layout, desc, edit, seed=0)
    _same_except(scene, new, "dog_1")
    (x, y, w, h), (nx, ny, nw, nh) = scene.instance("dog_1").box_px, new.instance("dog_1").box_px
    assert nw > w and nh > h
    assert abs((x + w / 2) - (nx + nw / 2)) <= 1 and abs((y + h) - (ny + nh)) <= 1  # about the bottom centre
    assert nw == pytest.approx(ZOOM_IN_FACTOR * w, abs=1) and nh == pytest.approx(ZOOM_IN_FACTOR * h, abs=1)
    assert new.instance("dog_1").asset == scene.instance("dog_1").asset
    assert new_layout.object("dog_1").box[2] == pytest.approx(layout.object("dog_1").box[2] * nw / w)  # as drawn
    assert new_layout.object("sofa_1") == layout.object("sofa_1")
    assert new.trace == ["zoom_in(dog_1)", "merge(dog_1)"]
    assert np.array_equal(scene.raster, raster_before)  # the input revision is untouched
    assert not np.array_equal(new.raster, scene.raster)
    assert {r.agent for r in new_layout.relations} == {"dog_1", "chair_1"}


def test_zoom_is_clamped_to_the_canvas(generator: SceneGenerator, dog_sofa) -> None:
    layout, desc = dog_sofa
    scene = generator.generate(layout, desc, seed=0)
    new, _ = generator.apply_edit(scene, layout, desc, EditCommand(EditKind.ZOOM_IN, "much bigger", "dog", 10.0),
                                  seed=0)
    x, y, w, h = new.instance("dog_1").box_px
    assert x >= 0 and y >= 0 and x + w <= generator.width and y + h <= generator.height


def test_zoom_out_shrinks(generator: SceneGenerator, dog_sofa) -> None:
    layout, desc = dog_sofa
    scene = generator.generate(layout, desc, seed=0)
    new, _ = generator.apply_edit(scene, layout, desc, EditCommand(EditKind.ZOOM_OUT, "smaller", "chair"), seed=0)
    assert new.instance("chair_1").box_px[2] < scene.instance("chair_1").box_px[2]
    _same_except(scene, new, "chair_1")


def test_replace_changes_only_that_picture(generator: SceneGenerator, dog_sofa) -> None:
    layout, desc = dog_sofa
    scene = generator.generate(layout, desc, seed=0)
    new, new_layout = generator.apply_edit(scene, layout, desc, EditCommand(EditKind.CHANGE_IMG, "replace the sofa",
                                                                            "sofa"), seed=0)
    assert new.instance("sofa_1").asset.asset_id != scene.instance("sofa_1").asset.asset_id
    assert new.instance("sofa_1").label == "sofa"
    _same_except(scene, new, "sofa_1")
    # the layout's box is the new picture's, as drawn (its shape, not the old picture's); nothing rests on the sofa
    assert new_layout.object("sofa_1").box == pytest.approx(
        layout_box(new.instance("sofa_1").box_px, generator.width, generator.height), abs=2 / generator.height)
    assert [o for o in new_layout.objects if o.id != "sofa_1"] == [o for o in layout.objects if o.id != "sofa_1"]
    assert new.trace[-3:] == ["change_img(sofa_1)", "resize(sofa_1)", "merge(sofa_1)"]
    # replacing again walks on through the candidates (and wraps)
    again, _ = generator.apply_edit(new, new_layout, desc, EditCommand(EditKind.CHANGE_IMG, "another", "couch"),
                                    seed=0)
    assert again.instance("sofa_1").asset.asset_id != new.instance("sofa_1").asset.asset_id


def test_change_img_without_alternative_is_a_clear_error(tmp_path) -> None:
    from tests.scene.scene_inputs import make_scene_input, one_picture_library

    # a library of its own with one picture of its one label (the embedded library's labels gain second pictures:
    # the rainbow this test used had one until it got its arch)
    library = one_picture_library(tmp_path, "rainbow", (6, 24, 60, 36), [])
    assert len(library.search("rainbow")) == 1
    generator = SceneGenerator([library], library=library)
    layout, desc = make_scene_input([("rainbow_1", "rainbow", (0.3, 0.3, 0.3, 0.3), 0)])
    scene = generator.generate(layout, desc, seed=0)
    with pytest.raises(SketchbotInputError, match="no other picture"):
        generator.apply_edit(scene, layout, desc, EditCommand(EditKind.CHANGE_IMG, "replace the rainbow", "rainbow"),
                             seed=0)


@pytest.mark.parametrize(("label", "word", "second"), [
    ("bicycle", "bike", "sketchbot-bicycle"),  # one picture each until the second round of drawings
    ("toothbrush", "toothbrush", "sketchbot-toothbrush"),
    ("giraffe", "giraffe", "sketchbot-giraffe"),
    ("teddy bear", "teddy", "sketchbot-sitting-teddy-bear"),
    # the lion's three pictures: the standing one, OpenMoji's face, the lying one (thirds9); the lying one fits this
    # wide box best and is tried first, and replace walks on round to the standing lion
    ("lion", "lion", "sketchbot-lion"),
])
def test_replace_switches_to_the_second_picture(generator: SceneGenerator, label: str, word: str,
                                                second: str) -> None:
    from tests.scene.scene_inputs import make_scene_input

    layout, desc = make_scene_input([(f"{label.replace(' ', '_')}_1", label, (0.3, 0.3, 0.3, 0.3), 0)])
    oid = layout.objects[0].id
    scene = generator.generate(layout, desc, seed=0)
    first = scene.instance(oid).asset.asset_id
    new, new_layout = generator.apply_edit(scene, layout, desc,
                                           EditCommand(EditKind.CHANGE_IMG, f"replace the {word}", word), seed=0)
    assert first != second and new.instance(oid).asset.asset_id == second
    assert new.instance(oid).label == label
    seen = [first, second]
    for _ in range(len(generator.library.search(label)) - 1):  # replacing on walks every picture, then wraps
        new, new_layout = generator.apply_edit(new, new_layout, desc,
                                               EditCommand(EditKind.CHANGE_IMG, "another", word), seed=0)
        seen.append(new.instance(oid).asset.asset_id)
    assert seen[-1] == first and set(seen) == {c.key for c in generator.library.search(label)}


def test_undo_friendly_same_inputs_give_byte_equal_scenes(library, dog_sofa) -> None:
    layout, desc = dog_sofa
    g = SceneGenerator([library], library=library)
    before = g.generate(layout, desc, seed=7)
    edited, edited_layout = g.apply_edit(before, layout, desc, EditCommand(EditKind.ZOOM_IN, "bigger", "dog"), seed=7)
    # "undo" = the stored previous revision; regenerating it from the same inputs is byte-equal
    again = SceneGenerator([library], library=library).generate(layout, desc, seed=7)
    assert again.raster.tobytes() == before.raster.tobytes()
    # and an edit applied twice to the same revision gives the same bytes
    edited2, _ = g.apply_edit(before, layout, desc, EditCommand(EditKind.ZOOM_IN, "bigger", "dog"), seed=7)
    assert edited2.raster.tobytes() == edited.raster.tobytes()
    # zooming back out restores the placement of the other objects exactly
    zoom_back = EditCommand(EditKind.ZOOM_OUT, "smaller", "dog", 1 / ZOOM_IN_FACTOR)
    back, _ = g.apply_edit(edited, edited_layout, desc, zoom_back, seed=7)
    _same_except(before, back, "dog_1")


def test_move_by_offset(generator: SceneGenerator, dog_sofa) -> None:
    layout, desc = dog_sofa
    scene = generator.generate(layout, desc, seed=0)
    new, new_layout = generator.apply_edit(
        scene, layout, desc, EditCommand(EditKind.MOVE, "move the chair right", "chair", offset=(0.1, 0.0)), seed=0)
    (x, y, w, h), (nx, ny, nw, nh) = scene.instance("chair_1").box_px, new.instance("chair_1").box_px
    assert abs(nx - (x + 0.1 * generator.width)) <= 1 and (ny, nw, nh) == (y, w, h)
    assert new_layout.object("chair_1").box[0] == pytest.approx(layout.object("chair_1").box[0] + 0.1, abs=1e-3)
    _same_except(scene, new, "chair_1")
    with pytest.raises(SketchbotInputError, match="where to"):
        generator.apply_edit(scene, layout, desc, EditCommand(EditKind.MOVE, "move the chair", "chair"), seed=0)


def test_move_relative_to_another_object(generator: SceneGenerator, dog_sofa) -> None:
    layout, desc = dog_sofa
    scene = generator.generate(layout, desc, seed=0)
    edit = EditCommand(EditKind.MOVE, "put the chair right of the sofa", "chair", relation=Relation.RIGHT_OF,
                       theme="sofa")
    new, new_layout = generator.apply_edit(scene, layout, desc, edit, seed=0)
    assert new.instance("chair_1").box_px[0] > scene.instance("chair_1").box_px[0]
    assert new.instance("chair_1").asset == scene.instance("chair_1").asset
    _same_except(scene, new, "chair_1")


def test_remove(generator: SceneGenerator, dog_sofa) -> None:
    layout, desc = dog_sofa
    scene = generator.generate(layout, desc, seed=0)
    new, new_layout = generator.apply_edit(scene, layout, desc, EditCommand(EditKind.REMOVE, "remove the chair",
                                                                            "chair"), seed=0)
    assert [i.id for i in new.instances] == ["sofa_1", "dog_1"] and "chair_1" not in new.masks
    assert "chair_1" not in {o.id for o in new_layout.objects}
    assert all(r.agent != "chair_1" for r in new_layout.relations)
    assert new.trace == ["remove(chair_1)", "merge(chair_1)"]
    _same_except(scene, new, "chair_1")


def test_add_relative_to_theme(generator: SceneGenerator, dog_sofa) -> None:
    layout, desc = dog_sofa
    scene = generator.generate(layout, desc, seed=0)
    bird = Entity("bird_1", "bird", "bird")
    edit = EditCommand(EditKind.ADD, "add a bird above the dog", "bird", relation=Relation.ABOVE, theme="dog",
                       new_entities=(bird,))
    new, new_layout = generator.apply_edit(scene, layout, desc, edit, seed=0)
    _same_except(scene, new, "bird_1")
    b, d = new.instance("bird_1").box_px, new.instance("dog_1").box_px
    assert b[1] + b[3] <= d[1] + d[3] // 2  # above the dog
    assert new.trace[-4:] == ["add(bird_1)", "retrieve_img(bird_1)", "resize(bird_1)", "merge(bird_1)"]
    rel = [r for r in new_layout.relations if r.agent == "bird_1"]
    assert rel and rel[0].relation == "above"


def test_add_without_relation_and_bad_edits(generator: SceneGenerator, dog_sofa) -> None:
    layout, desc = dog_sofa
    scene = generator.generate(layout, desc, seed=0)
    new, new_layout = generator.apply_edit(scene, layout, desc, EditCommand(EditKind.ADD, "add a cat", "cat"), seed=0)
    assert new.instance("cat_1").label == "cat" and len(new.instances) == 4
    with pytest.raises(SketchbotInputError, match="no unicorn"):
        generator.apply_edit(scene, layout, desc, EditCommand(EditKind.ZOOM_IN, "bigger unicorn", "unicorn"), seed=0)
    with pytest.raises(SketchbotInputError, match="no picture of a unicorn"):
        generator.apply_edit(scene, layout, desc, EditCommand(EditKind.ADD, "add a unicorn", "unicorn"), seed=0)
    with pytest.raises(SketchbotInputError, match="undo"):
        generator.apply_edit(scene, layout, desc, EditCommand(EditKind.UNDO, "undo"), seed=0)
    with pytest.raises(SketchbotInputError, match="positive"):
        generator.apply_edit(scene, layout, desc, EditCommand(EditKind.ZOOM_IN, "x", "dog", factor=-2.0), seed=0)


def test_edit_on_a_scene_from_another_process(library, dog_sofa) -> None:
    """A scene record without the generator's pictures (e.g. loaded from the store) is edited from its assets."""
    from app.scene.model import Scene

    layout, desc = dog_sofa
    scene = SceneGenerator([library], library=library).generate(layout, desc, seed=2)
    bare = Scene(scene.width, scene.height, scene.context, scene.seed, list(scene.instances), scene.raster,
                 scene.preview, dict(scene.masks), list(scene.trace), list(scene.missing), scene.background)
    g = SceneGenerator([library], library=library)
    a, _ = g.apply_edit(bare, layout, desc, EditCommand(EditKind.ZOOM_IN, "bigger", "dog"), seed=2)
    b, _ = SceneGenerator([library], library=library).apply_edit(scene, layout, desc,
                                                                 EditCommand(EditKind.ZOOM_IN, "bigger", "dog"), seed=2)
    assert a.raster.tobytes() == b.raster.tobytes()


# --- replace: every picture in turn, the box of the new picture's shape, what it carries re-placed ---------------

def _labels_with_three_pictures() -> list[str]:
    from app.scene import EmbeddedLibrary

    lib = EmbeddedLibrary.default()
    return [label for label in lib.label_names() if len(lib.search(label, limit=50)) >= 3]


@pytest.mark.parametrize("label", _labels_with_three_pictures())
def test_replace_walks_the_pictures_in_rank_order_wraps_and_comes_back_to_the_first_box(
        generator: SceneGenerator, label: str) -> None:
    from tests.scene.scene_inputs import make_scene_input

    oid = f"{label.replace(' ', '_')}_1"
    layout, desc = make_scene_input([(oid, label, (0.35, 0.45, 0.2, 0.25), 0)])
    scene = generator.generate(layout, desc, seed=0)
    ranked = [c.key for c in generator.library.search(label, limit=50)]
    first, box = scene.instance(oid).asset.asset_id, scene.instance(oid).box_px
    seen = [first]
    for _ in ranked:
        scene, layout = generator.apply_edit(scene, layout, desc, EditCommand(EditKind.CHANGE_IMG, "replace", oid),
                                             seed=0)
        seen.append(scene.instance(oid).asset.asset_id)
        drawn = scene.instance(oid).box_px
        # standing where it stood: the same bottom centre (the picture's foot on the same ground line)
        assert abs(drawn[0] + drawn[2] / 2 - (box[0] + box[2] / 2)) <= 2
        assert abs(drawn[1] + drawn[3] - (box[1] + box[3])) <= 2
        # the layout's box is the picture as drawn: the new picture's shape, not the old one's; a picture of a head
        # alone (a lion's face, scale < 1) is drawn at a head's size inside the whole animal's box (thirds9: the
        # labels with a face among three pictures walk through it here)
        if generator.library.assets[seen[-1]].scale == 1.0:
            assert layout.object(oid).box == pytest.approx(
                layout_box(drawn, generator.width, generator.height), abs=3 / generator.height)
        else:
            lx, ly, lw, lh = layout.object(oid).box
            dx, dy, dw, dh = layout_box(drawn, generator.width, generator.height)
            tol = 3 / generator.height
            assert lx - tol <= dx and dx + dw <= lx + lw + tol and ly - tol <= dy and dy + dh <= ly + lh + tol
            assert dw * dh < 0.6 * lw * lh
    start = ranked.index(first)
    assert seen == [*ranked[start:], *ranked[:start], first]  # the next in rank order each time, then round again
    x, y, w, h = scene.instance(oid).box_px
    assert max(abs(a - b) for a, b in zip((x + w / 2, y + h, w, h), (box[0] + box[2] / 2, box[1] + box[3], box[2],
                                                                        box[3]), strict=True)) <= 3


@pytest.fixture(scope="module")
def pipeline():
    from app.pipeline import Pipeline

    return Pipeline()


def _bottom_on_its_support(pipeline, state, thing: str, support: str) -> int:
    """How far (px) the thing's drawn bottom is below the surface of its support's picture under its middle (less the
    sink of a thing resting on a surface): < 0 floating above it, > 0 sunk into it."""
    from app.scene.generator import RESTING_SINK

    g = pipeline.generator
    drawn = {d.instance.id: d for d in g.drawn_of(state.scene)}
    surface = g._surface_under(drawn[thing], drawn[support])
    assert surface is not None, f"the {support} is not under the {thing}'s middle"
    _, y, _, h = drawn[thing].instance.box_px
    return y + h - (surface[0] + round(RESTING_SINK * h))


@pytest.mark.parametrize(("text", "thing", "support", "edit"), [
    ("a black cat is sitting on a couch", "cat_1", "sofa_1", "replace the couch"),
    # (a puppy that sleeps on it is laid down with its hip on the bed's line: tests/scene/test_animals_lying.py)
    ("a puppy stands on a bed in a bedroom", "dog_1", "bed_1", "swap the bed"),
    ("a teddy bear sits on a park bench", "teddy_bear_1", "bench_1", "change the bench"),
    ("a small bird is standing on a horse", "bird_1", "horse_1", "use another picture of the horse"),
    ("a cup on a wooden table", "cup_1", "table_1", "replace the table"),
    ("a man stands in a boat on a lake", "man_1", "boat_1", "replace the boat"),  # on each deck (a recorded line)
])
def test_what_rests_on_a_replaced_support_rests_on_each_new_picture(pipeline, text, thing, support, edit) -> None:
    state = pipeline.create(text, 0)
    assert _bottom_on_its_support(pipeline, state, thing, support) >= -3  # a fresh scene: not floating
    seen = {state.scene.instance(support).asset.asset_id}
    for _ in range(2):
        state = pipeline.edit(state, edit)
        seen.add(state.scene.instance(support).asset.asset_id)
        # on the new picture's surface (its seat line, the lower bunk, the table top), not where the old one's was,
        # within what the scene counts as resting there (SceneGenerator._rested: 2 % of the thing's height, 2 px at
        # least; a 320 px dog 5 px into a bed's blanket rests on it)
        tolerance = max(3, int(0.02 * state.scene.instance(thing).box_px[3]))
        assert abs(_bottom_on_its_support(pipeline, state, thing, support)) <= tolerance, (
            state.scene.instance(support).asset)
        rec = pipeline.record(state)["fidelity"]
        assert all(r["shown"] for r in rec["relations"]), rec["relations"]
    assert len(seen) == 3


@pytest.mark.parametrize(("text", "person", "seat", "edit"), [
    ("a woman rides a zebra across a field", "woman_1", "zebra_1", "replace the zebra"),
    ("an old man sitting on a sofa", "man_1", "sofa_1", "replace the sofa"),
    ("a boy riding a bike down the street", "boy_1", "bicycle_1", "replace the bike"),
])
def test_a_person_seated_on_a_replaced_seat_is_seated_on_each_new_picture(pipeline, text, person, seat,
                                                                          edit) -> None:
    from app.scene.seating import on_seat, seat_of

    state = pipeline.create(text, 0)
    g = pipeline.generator
    for _ in range(3):
        state = pipeline.edit(state, edit)
        drawn = {d.instance.id: d for d in g.drawn_of(state.scene)}
        p, s = drawn[person], drawn[seat]
        assert g.library_asset(p).pose == "seated"
        assert on_seat(p, g.library_asset(p), seat_of(s, g.library_asset(s)))  # the hip on the new seat line
        assert all(r["shown"] for r in pipeline.record(state)["fidelity"]["relations"])


def test_replace_then_undo_restores_the_revision_exactly(pipeline) -> None:
    text = "a kitten naps on a sofa next to a lamp"
    first = pipeline.edit(pipeline.create(text, 3), "replace the sofa")
    second = pipeline.edit(first, "replace the couch")
    assert second.scene.instance("sofa_1").asset != first.scene.instance("sofa_1").asset
    # undo is the previous revision, rebuilt from its text, seed and edits: byte for byte what it was
    undone = pipeline.replay(text, 3, second.edits[:-1])
    assert pipeline.artefacts(undone)["scene.png"] == pipeline.artefacts(first)["scene.png"]
    assert undone.layout.record() == first.layout.record()


def test_edit_names_resolve_through_the_library_and_the_texts_own_words(pipeline) -> None:
    state = pipeline.create("a girl holds a baseball bat next to a fire hydrant", 0)
    state = pipeline.edit(state, "replace the bat")  # the library's synonym of "baseball bat"
    assert state.edit_commands[-1].target == "baseball_bat_1"
    state = pipeline.edit(state, "make the hydrant smaller")
    assert state.edit_commands[-1].target == "fire_hydrant_1"
    with pytest.raises(SketchbotInputError, match="there is no kite in the scene"):
        pipeline.edit(state, "remove the kite")
    two = pipeline.create("a man and a woman stand next to a car", 0)
    with pytest.raises(SketchbotInputError, match="could be man_1 .*or woman_1"):
        pipeline.edit(two, "move the person to the left")


@pytest.mark.parametrize("text", ["a puppy sits in a car", "two women ride in a taxi", "a man drives a bus"])
def test_an_occupant_of_a_replaced_vehicle_is_seen_in_each_new_picture(pipeline, text) -> None:
    from app.scene.occupants import windows_px

    state = pipeline.create(text, 0)
    vehicle = next(e.id for e in state.description.entities if e.label in ("car", "taxi", "bus"))
    # those a fresh scene put in a window (a taxi has one: the second woman stands beside it)
    riders = [e.id for e in state.description.entities if state.scene.instance(e.id).clip_px is not None]
    assert riders
    g = pipeline.generator
    for _ in range(len(g.library.search(state.scene.instance(vehicle).label))):
        state = pipeline.edit(state, f"replace the {state.scene.instance(vehicle).label}")
        drawn = {d.instance.id: d for d in g.drawn_of(state.scene)}
        windows = windows_px(drawn[vehicle], g.library_asset(drawn[vehicle])) if g.library_asset(
            drawn[vehicle]).windows else []
        for who in riders:
            inst = state.scene.instance(who)
            # seen: through a window of the new picture when it has windows (the clip inside one), else whole
            assert state.scene.masks[who].sum() > 0.5 * state.scene.silhouette_px[who]
            if windows:
                x, y, w, h = inst.clip_px
                assert any(wx <= x and x + w <= wx + ww for wx, _, ww, _ in windows), (inst, windows)
            else:
                assert inst.clip_px in (None, inst.box_px)
        assert all(r["shown"] for r in pipeline.record(state)["fidelity"]["relations"])


@pytest.mark.parametrize(("text", "middle", "base"), [
    ("a bottle on a tray on a desk", "tray_1", "desk_1"),
    ("a cup on a book on a table", "book_1", "table_1"),
])
def test_what_is_stacked_on_a_replaced_support_goes_along(pipeline, text, middle, base) -> None:
    # read as the top thing on both, the middle one is on the base by the layout's predicate: it goes with the base
    state = pipeline.create(text, 0)
    for _ in range(2):
        state = pipeline.edit(state, f"replace the {state.scene.instance(base).label}")
        assert abs(_bottom_on_its_support(pipeline, state, middle, base)) <= 15
        assert all(r["shown"] for r in pipeline.record(state)["fidelity"]["relations"])


# --- move, zoom and remove of a support: what it carries goes with it, rests on it, or comes down with it --------

def _bottom_centre(box) -> tuple[float, int]:
    x, y, w, h = box
    return x + w / 2, y + h


@pytest.mark.parametrize(("text", "thing", "support", "edit"), [
    ("a mug on a wooden table", "cup_1", "table_1", "move the table far to the left"),
    ("a grey cat sleeps on a couch", "cat_1", "sofa_1", "move the couch a lot to the right"),
    ("a vase stands on a small desk", "vase_1", "desk_1", "move the desk far right"),
    ("a crow stands on a brown horse", "bird_1", "horse_1", "push the horse to the left a lot"),
])
def test_what_rests_on_a_moved_support_moves_with_it(pipeline, text, thing, support, edit) -> None:
    before = pipeline.create(text, 0)
    after = pipeline.edit(before, edit)
    (sx0, _), (sx1, _) = (_bottom_centre(s.scene.instance(support).box_px) for s in (before, after))
    (tx0, _), (tx1, _) = (_bottom_centre(s.scene.instance(thing).box_px) for s in (before, after))
    assert abs(sx1 - sx0) > 50  # the support did move
    assert abs((tx1 - tx0) - (sx1 - sx0)) <= 2  # the same way, as far: its place on the support kept
    tolerance = max(3, int(0.02 * after.scene.instance(thing).box_px[3]))
    assert abs(_bottom_on_its_support(pipeline, after, thing, support)) <= tolerance
    assert after.scene.instance(thing).box_px[2:] == before.scene.instance(thing).box_px[2:]  # its size
    assert all(r["shown"] for r in pipeline.record(after)["fidelity"]["relations"])


@pytest.mark.parametrize(("text", "person", "mount", "edit"), [
    ("a cowboy rides a horse on a farm", "man_1", "horse_1", "move the horse far to the left"),
    ("a girl sitting on a wooden bench", "girl_1", "bench_1", "move the bench a lot to the right"),
])
def test_a_rider_or_sitter_goes_with_a_moved_mount_or_seat(pipeline, text, person, mount, edit) -> None:
    from tests.scene.drawn_checks import posed_on

    state = pipeline.edit(pipeline.create(text, 0), edit)
    assert posed_on(pipeline, state, person, mount, "seated")
    assert all(r["shown"] for r in pipeline.record(state)["fidelity"]["relations"])


@pytest.mark.parametrize(("text", "thing", "support", "edit"), [
    ("a mug on a wooden table", "cup_1", "table_1", "make the table much bigger"),
    ("a mug on a wooden table", "cup_1", "table_1", "make the table half as big"),
    ("a grey cat sleeps on a couch", "cat_1", "sofa_1", "make the couch much smaller"),
    ("a small dog on a bed", "dog_1", "bed_1", "shrink the bed a lot"),
    ("a crow stands on a brown horse", "bird_1", "horse_1", "make the horse twice as big"),
])
def test_what_rests_on_a_resized_support_rests_on_its_new_size(pipeline, text, thing, support, edit) -> None:
    before = pipeline.create(text, 0)
    after = pipeline.edit(before, edit)
    tolerance = max(3, int(0.02 * after.scene.instance(thing).box_px[3]))
    assert abs(_bottom_on_its_support(pipeline, after, thing, support)) <= tolerance  # on it, not floating
    (_, _, w0, _), (_, _, w1, _) = before.scene.instance(thing).box_px, after.scene.instance(thing).box_px
    sx, _, sw, _ = after.scene.instance(support).box_px
    tx, _, tw, _ = after.scene.instance(thing).box_px
    assert w1 <= w0  # it never grows with its support
    assert tw <= max(sw, w0) and sx <= tx + tw / 2 <= sx + sw  # it fits on it, its middle over it
    assert all(r["shown"] for r in pipeline.record(after)["fidelity"]["relations"])


@pytest.mark.parametrize(("text", "thing", "support", "edit"), [
    ("a mug on a wooden table", "cup_1", "table_1", "remove the table"),
    # (a cat that sleeps on it is laid down on the seat, and laid on the floor at another size when the couch goes:
    # this test is of what stands on a support)
    ("a grey cat sits on a couch", "cat_1", "sofa_1", "delete the couch"),
    ("a vase stands on a small desk", "vase_1", "desk_1", "get rid of the desk"),
])
def test_what_rested_on_a_removed_support_comes_down_where_it_stood(pipeline, text, thing, support, edit) -> None:
    before = pipeline.create(text, 0)
    after = pipeline.edit(before, edit)
    _, sy, _, sh = before.scene.instance(support).box_px
    _, ty, _, th = after.scene.instance(thing).box_px
    assert ty + th == sy + sh  # its foot on the line the support stood on: on the floor, not in the air
    assert after.scene.instance(thing).box_px[2:] == before.scene.instance(thing).box_px[2:]
    # what the text said of the removed thing is reported, not shown, with why
    gone = [r for r in pipeline.record(after)["fidelity"]["relations"] if support in r["themes"]]
    assert gone and all(not r["shown"] and "removed" in r["why"] for r in gone)
    # and it stays reported over later edits
    later = pipeline.edit(after, f"make the {after.scene.instance(thing).label} bigger")
    assert [r for r in pipeline.record(later)["fidelity"]["relations"] if support in r["themes"]] == gone


def test_a_stack_comes_down_together_and_a_rider_stands_when_the_horse_is_removed(pipeline) -> None:
    state = pipeline.edit(pipeline.create("a bottle on a tray on a wooden desk", 0), "remove the desk")
    _, by, _, bh = state.scene.instance("bottle_1").box_px
    assert abs(_bottom_on_its_support(pipeline, state, "bottle_1", "tray_1")) <= 15  # still on the tray
    base = pipeline.create("a cowboy rides a horse on a farm", 0)
    _, hy, _, hh = base.scene.instance("horse_1").box_px
    state = pipeline.edit(base, "remove the horse")
    man = state.scene.instance("man_1")
    assert man.box_px[1] + man.box_px[3] == pytest.approx(hy + hh, abs=2)  # on the ground where the horse stood
    drawn = {d.instance.id: d for d in pipeline.generator.drawn_of(state.scene)}
    assert pipeline.generator.library_asset(drawn["man_1"]).pose is None  # standing


def _pose(pipeline, state, oid: str) -> str | None:
    drawn = {d.instance.id: d for d in pipeline.generator.drawn_of(state.scene)}
    asset = pipeline.generator.library_asset(drawn[oid])
    return None if asset is None else asset.pose


@pytest.mark.parametrize(("text", "sleeper", "support", "edit"), [
    ("a tabby cat naps on the sofa", "cat_1", "sofa_1", "remove the sofa"),
    ("a dog is asleep on a bench", "dog_1", "bench_1", "take away the bench"),
    ("an old man sleeping on a bed", "man_1", "bed_1", "delete the bed"),
])
def test_a_sleeper_whose_bed_or_seat_is_removed_lies_on_the_floor(pipeline, text, sleeper, support, edit) -> None:
    """The text still lays it down, on a thing no longer drawn: it lies where the removal let it down, at the size
    it lay (app.scene.in_setting.lying_on_undrawn), not stood up at another size."""
    before = pipeline.create(text, 0)
    assert _pose(pipeline, before, sleeper) == LYING  # (the premise: drawn lying on it)
    after = pipeline.edit(before, edit)
    assert _pose(pipeline, after, sleeper) == LYING
    _, sy, _, sh = before.scene.instance(support).box_px
    _, y, w, h = after.scene.instance(sleeper).box_px
    assert y + h == sy + sh  # on the floor the support stood on
    assert (w, h) == before.scene.instance(sleeper).box_px[2:]
    rel = next(r for r in pipeline.record(after)["fidelity"]["relations"] if r["agent"] == sleeper)
    assert not rel["shown"] and "removed" in rel["why"]


@pytest.mark.parametrize(("text", "sleeper", "support", "edit"), [
    ("a puppy sleeping on a bed", "dog_1", "bed_1", "move the puppy a bit to the left"),
    ("a tabby cat naps on the sofa", "cat_1", "sofa_1", "move the cat slightly to the right"),
    ("a man lying on a bench", "man_1", "bench_1", "move the man to the right a little"),
])
def test_a_sleeper_pushed_along_its_bed_or_seat_lies_on_it_where_it_now_is(pipeline, text, sleeper, support,
                                                                          edit) -> None:
    from tests.scene.drawn_checks import posed_on

    before = pipeline.create(text, 0)
    after = pipeline.edit(before, edit)
    (x0, y0, w0, h0), (x1, y1, w1, h1) = before.scene.instance(sleeper).box_px, after.scene.instance(sleeper).box_px
    assert posed_on(pipeline, after, sleeper, support, LYING)  # not stood up, not laid back where it was
    assert x1 != x0 and (y1, w1, h1) == (y0, w0, h0)
    assert all(r["shown"] for r in pipeline.record(after)["fidelity"]["relations"])


def test_a_sleeper_pushed_off_its_bench_lies_beside_it(pipeline) -> None:
    state = pipeline.create("a man lying on a bench", 0)
    for _ in range(3):
        state = pipeline.edit(state, "move the man far to the left")
    sx, sy, sw, sh = state.scene.instance("bench_1").box_px
    x, y, w, h = state.scene.instance("man_1").box_px
    assert _pose(pipeline, state, "man_1") == LYING and not sx <= x + w / 2 <= sx + sw
    assert y + h == sy + sh  # on the ground the bench stands on
    rel = next(r for r in pipeline.record(state)["fidelity"]["relations"] if r["agent"] == "man_1")
    assert not rel["shown"]


@pytest.mark.parametrize(("text", "thing", "support", "edits", "stays_on"), [
    # slid along its support, it rests on it where it now is
    ("a grey cat sleeps on a couch", "cat_1", "sofa_1", ["move the cat a bit to the left"], True),
    ("a mug on a wooden table", "cup_1", "table_1", ["move the mug to the left"], True),
    # slid off it, it lands where the support stands: on the floor, the text's "on" reported unmet
    ("a mug on a wooden table", "cup_1", "table_1", ["move the mug far to the right"] * 3, False),
    ("a vase stands on a small desk", "vase_1", "desk_1", ["move the vase far to the left"] * 2, False),
])
def test_a_carried_thing_moved_sideways_stays_on_its_support_or_lands(pipeline, text, thing, support, edits,
                                                                      stays_on) -> None:
    state = pipeline.create(text, 0)
    for edit in edits:
        state = pipeline.edit(state, edit)
    rel = next(r for r in pipeline.record(state)["fidelity"]["relations"]
               if r["agent"] == thing and r["themes"] == [support])
    sx, sy, sw, sh = state.scene.instance(support).box_px
    tx, ty, tw, th = state.scene.instance(thing).box_px
    if stays_on:
        tolerance = max(3, int(0.02 * th))
        assert abs(_bottom_on_its_support(pipeline, state, thing, support)) <= tolerance
        assert rel["shown"]
    else:
        assert not sx <= tx + tw / 2 <= sx + sw  # (moved off it)
        assert ty + th == sy + sh and not rel["shown"]


def test_a_carried_thing_moved_up_is_where_the_user_put_it(pipeline) -> None:
    before = pipeline.create("a mug on a wooden table", 0)
    after = pipeline.edit(before, "move the mug up")
    (_, y0, _, _), (_, y1, _, _) = before.scene.instance("cup_1").box_px, after.scene.instance("cup_1").box_px
    assert y1 < y0 - 20  # lifted on purpose: not rested back on the table


@pytest.mark.parametrize(("text", "edits"), [
    ("a mug on a wooden table", ["move the table far to the left", "make the table much smaller",
                                  "remove the table"]),
    ("a cowboy rides a horse on a farm", ["make the horse bigger", "move the horse to the right"]),
])
def test_undo_after_carrying_edits_restores_each_revision_exactly(pipeline, text, edits) -> None:
    def files(state) -> dict:
        out = dict(pipeline.artefacts(state))
        record = pipeline.record(state)
        # (the seconds each stage took, and the supervisor's events: a picture verified once is not verified again)
        del out["scene.json"], record["timings"], record["trace"]
        return {**out, "record": record}

    states = [pipeline.create(text, 1)]
    seen = [files(states[0])]
    for e in edits:
        states.append(pipeline.edit(states[-1], e))
        seen.append(files(states[-1]))
    for k in range(len(edits)):
        # the revision an edit started from is untouched by it, and rebuilt from its words it is byte for byte
        assert files(states[k]) == seen[k]
        assert files(pipeline.replay(text, 1, states[k + 1].edits[:-1])) == seen[k]
