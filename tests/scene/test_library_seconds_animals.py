"""Pictures of animals outside COCO that had one (issue 12: "a second and third picture for every label that has
one", so that "replace the tiger" has something to switch to), and the facing of their pictures in profile, so
that a scene turns each of them to what it relates to. Layouts of our own."""

from __future__ import annotations

from dataclasses import replace

import pytest

from app.scene import EmbeddedLibrary, SceneGenerator
from tests.scene.picture_checks import assert_closed_line_art, pictures_after_replacing
from tests.scene.scene_inputs import make_scene_input

#: The side the first (OpenMoji) picture of each animal faces as drawn: the head of the flamingo, the goose, the
#: cricket that stands for the grasshopper, the leopard, the rhinoceros, the seal and the swan is on the left, as
#: most of OpenMoji's animals' are; the hippopotamus walks to the right.
FIRST_FACING = {"flamingo": "left", "goose": "left", "grasshopper": "left", "leopard": "left", "rhinoceros": "left",
                "seal": "left", "swan": "left", "hippopotamus": "right", "dolphin": "left", "kangaroo": "left",
                "monkey": "left", "tiger": "left", "turtle": "left"}
#: First pictures seen from the front or from above: no side to turn.
FIRST_FRONT = ("crab", "octopus", "peacock")


@pytest.fixture(scope="module")
def generator(library: EmbeddedLibrary) -> SceneGenerator:
    return SceneGenerator([library], library=library)


@pytest.mark.parametrize("label", sorted(FIRST_FACING))
def test_a_first_picture_in_profile_records_its_facing(library: EmbeddedLibrary, label: str) -> None:
    first = library.search(label, limit=50)[0].key
    assert first.startswith("openmoji-")
    assert library.assets[first].facing == FIRST_FACING[label]


@pytest.mark.parametrize("label", FIRST_FRONT)
def test_a_first_picture_from_the_front_records_no_facing(library: EmbeddedLibrary, label: str) -> None:
    assert library.assets[library.search(label, limit=50)[0].key].facing is None


@pytest.mark.parametrize("label", ["leopard", "rhinoceros", "hippopotamus", "swan", "goose"])
def test_an_animal_is_drawn_facing_the_side_the_layout_asks(generator: SceneGenerator, label: str) -> None:
    layout, desc = make_scene_input([(f"{label}_1", label, (0.3, 0.3, 0.4, 0.4), 0)])
    for side in ("left", "right"):
        turned = replace(layout, objects=[replace(o, facing=side) for o in layout.objects])
        for seed in range(3):
            inst = generator.generate(turned, desc, seed=seed).instance(f"{label}_1")
            assert inst.facing == side, (side, seed, inst.asset.asset_id)  # mirrored when drawn the other way


#: label -> its second picture, drawn for sketchbot: another pose, kind or view of the animal.
SECONDS = {
    "crab": "sketchbot-blue-crab", "dolphin": "sketchbot-swimming-dolphin", "flamingo": "sketchbot-feeding-flamingo",
    "goose": "sketchbot-canada-goose", "grasshopper": "sketchbot-brown-locust",
    "hippopotamus": "sketchbot-yawning-hippo", "kangaroo": "sketchbot-hopping-kangaroo",
    "leopard": "sketchbot-lying-leopard", "monkey": "sketchbot-sitting-monkey", "octopus": "sketchbot-swimming-octopus",
    "peacock": "sketchbot-peacock-in-profile", "rhinoceros": "sketchbot-white-rhino", "seal": "sketchbot-sea-lion",
    "swan": "sketchbot-black-swan", "tiger": "sketchbot-sitting-tiger", "turtle": "sketchbot-sea-turtle",
}
#: Second pictures seen from the front (the monkey) or with no front to turn (the crab from above, the octopus
#: swimming with its arms trailing); every other one is in profile with its head on the left.
SECOND_FRONT = {"crab", "monkey", "octopus"}
#: Long legs, claws, arms or a neck of about the pen's width (see test_library_gaps.THIN): filled to 1.5 x their ink.
THIN = {"sketchbot-blue-crab", "sketchbot-feeding-flamingo", "sketchbot-brown-locust", "sketchbot-sitting-monkey"}


@pytest.mark.parametrize("label", sorted(SECONDS))
def test_the_label_has_a_second_picture_after_its_first(library: EmbeddedLibrary, label: str) -> None:
    keys = [c.key for c in library.search(label, limit=50)]
    assert len(keys) >= 2 and len(set(keys)) == len(keys), keys
    assert keys[0].startswith("openmoji-")  # the default stays as it was
    assert keys[1] == SECONDS[label]
    assert library.assets[keys[1]].labels == (label,)


@pytest.mark.parametrize("label", sorted(SECONDS))
def test_a_second_picture_is_closed_line_art_over_a_solid_silhouette(library: EmbeddedLibrary, label: str) -> None:
    assert_closed_line_art(library, SECONDS[label], fill_to_ink=1.5 if SECONDS[label] in THIN else 2.0)


@pytest.mark.parametrize("label", sorted(SECONDS))
def test_a_second_picture_records_the_side_it_faces(library: EmbeddedLibrary, label: str) -> None:
    second = library.assets[SECONDS[label]]
    assert second.facing == (None if label in SECOND_FRONT else "left")
    sides = {library.assets[c.key].facing for c in library.search(label, limit=50)[:2]}
    # an animal whose first two pictures are in profile can be turned with either; one seen from the front never is
    # (a third may be seen otherwise: the grasshopper from above, tests/scene/test_library_thirds.py)
    assert (None in sides) == (label in FIRST_FRONT or label in SECOND_FRONT)


@pytest.mark.parametrize("label", sorted(SECONDS))
def test_replace_switches_to_the_other_picture(generator: SceneGenerator, label: str) -> None:
    before, after = pictures_after_replacing(generator.library, label, 1, generator)
    assert after != before and SECONDS[label] in (before, after)


#: label -> its third picture, drawn for sketchbot (in profile, head on the left).
THIRDS = {"crab": "sketchbot-hermit-crab", "goose": "sketchbot-resting-goose"}


@pytest.mark.parametrize("label", sorted(THIRDS))
def test_a_third_picture_comes_after_the_two_and_is_closed_line_art(library: EmbeddedLibrary, label: str) -> None:
    keys = [c.key for c in library.search(label, limit=50)]
    assert keys[1:3] == [SECONDS[label], THIRDS[label]]
    assert library.assets[THIRDS[label]].facing == "left"
    assert_closed_line_art(library, THIRDS[label])


@pytest.mark.parametrize("label", sorted(THIRDS))
def test_replacing_twice_shows_three_pictures(generator: SceneGenerator, label: str) -> None:
    seen = pictures_after_replacing(generator.library, label, 2, generator)
    assert len(set(seen)) == 3 and THIRDS[label] in seen, seen
