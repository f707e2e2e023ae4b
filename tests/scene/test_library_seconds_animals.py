"""Pictures of animals outside COCO that had one (issue 12: "a second and third picture for every label that has
one", so that "replace the tiger" has something to switch to), and the facing of their pictures in profile, so
that a scene turns each of them to what it relates to. Layouts of our own."""

from __future__ import annotations

from dataclasses import replace

import pytest

from app.scene import EmbeddedLibrary, SceneGenerator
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
