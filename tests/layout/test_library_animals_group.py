"""Every animal the embedded library has a picture of counts as an animal in the layout (the flamingo, the
rhinoceros, the seal... had been "small" objects, the back-off of an unknown label): it turns to what it
relates to, as the other animals do, and its picture is drawn facing that way. Sentences of our own."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from app.layout.kinds import label_group
from app.pipeline import Pipeline

ROOT = Path(__file__).resolve().parents[2]
#: The library's labels tagged "animal" that are not ground animals: fliers drawn in the sky, and the cage.
NOT_GROUND = {"bird", "butterfly", "bee", "cage"}
NEWLY = ["parrot", "flamingo", "peacock", "goose", "swan", "rhinoceros", "hippopotamus", "leopard", "seal",
         "grasshopper"]
#: Those whose every picture records the side it faces (the parrot's do not: OpenMoji's parrot E010 is in profile
#: but has no FACING entry; the peacock's first faces the viewer).
PROFILE = [label for label in NEWLY if label not in ("parrot", "peacock")]


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


def test_every_library_animal_is_in_the_animal_group() -> None:
    labels = json.loads((ROOT / "data" / "library" / "library.json").read_text(encoding="utf-8"))["labels"]
    animals = {label for label, entry in labels.items() if "animal" in entry.get("tags", [])} - NOT_GROUND
    assert {label: label_group(label) for label in animals if label_group(label) != "animal"} == {}


@pytest.mark.parametrize("label", NEWLY)
@pytest.mark.parametrize(("where", "toward"), [("to the left of", "right"), ("to the right of", "left")])
def test_an_animal_turns_to_what_it_stands_beside(pipeline: Pipeline, label: str, where: str, toward: str) -> None:
    text = f"A {label} is {where} a wooden bench."
    _, lay = pipeline.plan(text, 0)
    animal = next(o for o in lay.objects if o.label == label)
    assert animal.facing == toward, text
    if label in PROFILE:
        state = pipeline.create(text, seed=0)
        assert state.scene.instance(animal.id).facing == toward  # its picture is mirrored when drawn the other way
