"""Pictures for the nouns of COCO captions that had none (the "Scene fidelity" issue), and their alternatives."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from app.language.model import EditCommand, EditKind
from app.scene import EmbeddedLibrary, SceneGenerator
from tests.scene.scene_inputs import make_scene_input

ROOT = Path(__file__).resolve().parents[2]

#: Frequent labels of the missing list -> words that must find them (synonyms, plurals).
FREQUENT = {
    "plate": ("plates", "dinner plate"),
    "pole": ("post", "poles"),
    "box": ("boxes", "cardboard box", "package"),
    "net": ("tennis net",),
    "pan": ("frying pan", "skillet"),
    "shelf": ("shelves",),
    "bookshelf": ("bookcase", "bookshelves"),
    "fence": ("fences", "picket fence"),
    "bush": ("bushes", "shrub"),
    "flag": ("flags",),
    "shoe": ("shoes", "sneakers", "tennis shoes"),
    "tower": ("towers",),
    "clock tower": ("clocktower",),
    "tray": ("trays",),
    "onion": ("onions",),
    "wave": ("waves",),
    "carriage": ("horse drawn carriage",),
    "pitcher": ("jug",),
    "counter": ("kitchen counter", "countertop"),
    "paper": ("papers", "piece of paper"),
    "curtain": ("curtains", "shower curtain"),
    "shower": ("showerhead",),
    "bridge": ("bridges",),
    "hay bale": ("hay",),
    "cage": ("cages", "birdcage"),
    "egg": ("eggs",),
    "celery": (),
    "toothpaste": (),
    "cabinet": ("cabinets", "cupboard", "medicine cabinet"),
    "wagon": (),
    "church": (),
    "traffic cone": ("cone", "traffic cones"),
    "sign": ("street sign", "signs"),
    "street light": ("lamp post", "streetlight"),
    "leaf": ("leaves",),
    "feather": ("feathers",),
    "parrot": ("parrots", "macaw"),
    "flamingo": ("flamingos",),
    "peacock": ("peacocks",),
    "goose": ("geese",),
    "lion": ("lions",),
    "frog": (),
    "fox": ("foxes",),
    "wolf": ("wolves",),
    "baby": ("babies", "infant"),
    "bin": ("trashcan", "wastebasket", "trash bin"),
    "pillow": ("cushion",),
}

#: Second round: labels of the still-missing list -> words that must find them.
SECOND_ROUND = {
    "rope": ("ropes",), "salad": ("salads", "pasta salad"), "ramp": ("ramps",), "french fries": ("fries", "fry"),
    "fireplace": ("hearth",), "olive": ("olives",), "doll": ("dolls",), "hedge": ("hedges",),
    "branch": ("branches", "twig", "tree branch"), "dock": ("docks", "pier", "jetty"), "silo": ("silos",),
    "hurdle": ("hurdles",), "tunnel": ("train tunnel",), "ticket": ("tickets",), "coin": ("coins",),
    "gift": ("gifts", "present", "presents"), "pottery": (), "bus stop": (), "cheese": (), "meat": ("steak",),
    "pineapple": ("pineapples",), "printer": (), "ribbon": (), "money": ("cash", "banknote"),
}

#: Pictures that stand in for their label, or show it in a particular form: each says so in its note.
STAND_INS = ("rope", "doll", "pottery", "bus stop", "money")


#: Labels that had one picture (or were new) and now have a second, for "replace the ..." to switch to.
ALTERNATIVES = (
    "plate", "net", "pan", "shelf", "fence", "flag", "shoe", "boot", "tower", "paper", "newspaper", "cabinet", "sign",
    "leaf", "parrot", "microphone", "helmet", "lamp", "camel", "whale", "taxi", "police car", "tram", "traffic light",
    "castle", "building", "ice cream", "star", "moon", "mountain", "snowman", "bread", "camera", "handbag", "deer",
    "wheelchair", "keyboard", "mushroom", "orange", "glasses",
)

#: Faces that stand in for a whole animal (no source has the whole body): each says so in its note.
FACES = ("lion", "frog", "fox", "wolf")


@pytest.mark.parametrize("label", sorted(FREQUENT))
def test_frequent_missing_labels_have_pictures(library: EmbeddedLibrary, label: str) -> None:
    assert library.resolve(label) == label
    for word in FREQUENT[label]:
        assert library.resolve(word) == label, word
    assert library.search(label)


@pytest.mark.parametrize("label", sorted(SECOND_ROUND))
def test_second_round_labels_have_pictures(library: EmbeddedLibrary, label: str) -> None:
    assert library.resolve(label) == label
    for word in SECOND_ROUND[label]:
        assert library.resolve(word) == label, word
    assert library.search(label)


@pytest.mark.parametrize("label", STAND_INS)
def test_second_round_stand_ins_say_so(library: EmbeddedLibrary, label: str) -> None:
    assert library.labels[label]["note"]


def test_second_round_words_draw_nothing_else(library: EmbeddedLibrary) -> None:
    assert library.resolve("sundae") == "ice cream"
    assert library.resolve("soccerball") == "ball"
    assert library.resolve("cheese pizza") == "pizza"  # the head noun, not the cheese
    assert library.resolve("grilled cheese sandwich") == "sandwich"
    assert library.resolve("dragon kite") == "kite"
    for word in ("watering can", "olive oil", "gift shop", "meat sauce", "dish", "wire", "gate", "chest", "dragon"):
        assert library.resolve(word) is None, word


@pytest.mark.parametrize("label", ALTERNATIVES)
def test_second_pictures_exist(library: EmbeddedLibrary, label: str) -> None:
    keys = [c.key for c in library.search(label)]
    assert len(keys) >= 2 and len(set(keys)) == len(keys)
    assert [library.assets[k].rank for k in keys] == sorted(library.assets[k].rank for k in keys)


@pytest.mark.parametrize("label", ["plate", "shelf", "fence", "camel"])
def test_replace_switches_to_the_other_picture(library: EmbeddedLibrary, label: str) -> None:
    generator = SceneGenerator([library], library=library)
    layout, desc = make_scene_input([(f"{label}_1", label, (0.3, 0.3, 0.4, 0.4), 0)])
    scene = generator.generate(layout, desc, seed=0)
    new, _ = generator.apply_edit(scene, layout, desc, EditCommand(EditKind.CHANGE_IMG, f"replace the {label}",
                                                                   label), seed=0)
    keys = {c.key for c in library.search(label)}
    before, after = scene.instance(f"{label}_1").asset.asset_id, new.instance(f"{label}_1").asset.asset_id
    assert before in keys and after in keys and after != before  # the first pick weighs the box's shape too


def test_no_new_word_draws_another_object(library: EmbeddedLibrary) -> None:
    assert library.resolve("stop sign") == "stop sign"  # the stop sign keeps its picture; a sign is a street sign
    assert library.resolve("light") == "lamp"
    assert library.resolve("traffic light") == "traffic light"
    assert library.resolve("ice cream cone") == "ice cream"  # not the traffic cone
    assert library.resolve("pine cone") is None  # no picture, rather than a traffic cone
    assert library.resolve("sea lion") == "seal"  # not the lion
    assert library.resolve("station wagon") == "car"  # not the little wagon
    assert library.resolve("toilet paper") == "toilet paper"
    # a word inside a many-word name finds that label by word search: none of these may become a picture
    for word in ("wheel", "toy", "can", "sheet", "head", "file", "bar", "roll", "wood"):
        assert library.resolve(word) is None, word
    assert library.resolve("board") is None  # surf, snow and cutting board alike: none of them
    assert library.resolve("bookcase") == "bookshelf"
    assert library.resolve("book shelf") == "bookshelf"
    assert library.resolve("microwave oven") == "microwave"
    assert library.resolve("license plate") == "license plate"  # not a dinner plate
    assert library.resolve("baby carriage") == "pram"  # not the horse-drawn carriage
    for vague in ("item", "food", "vegetable", "appliance", "vehicle", "equipment", "structure", "store"):
        assert library.resolve(vague) is None, vague


@pytest.mark.parametrize("label", FACES)
def test_faces_standing_in_for_animals_say_so(library: EmbeddedLibrary, label: str) -> None:
    assert library.resolve(label) == label
    assert "face" in (library.labels[label]["note"] or "")
    readme = (ROOT / "data" / "library" / "README.md").read_text(encoding="utf-8")
    assert f"- {label}: " in readme


def test_every_new_asset_is_attributed() -> None:
    index = json.loads((ROOT / "data" / "library" / "library.json").read_text(encoding="utf-8"))
    attribution = (ROOT / "data" / "library" / "ATTRIBUTION.md").read_text(encoding="utf-8")
    for a in index["assets"]:
        if a["source"] != "sketchbot":  # sketchbot drawings are covered by one line
            assert a["id"] in attribution, a["id"]
