"""Gaps of the embedded library filled by sketchbot drawings, and boats without their patch of water."""

from __future__ import annotations

import importlib.util
from pathlib import Path
from types import ModuleType

import cv2
import numpy as np
import pytest

from app.scene import EmbeddedLibrary
from app.scene.render import Cutout
from tests.coco import COCO_CATEGORIES

ROOT = Path(__file__).resolve().parents[2]
OM_WATER = (146, 211, 245)  # OpenMoji's light blue #92d3f5, the water fill
BOATS = ("openmoji-26F5", "openmoji-1F6A4", "openmoji-1F6E5")

DRAWN = {
    "fire hydrant": ("hydrant", "fire plug", "fire hydrants"),
    "vase": ("flower vase", "vases"),
    "microwave": ("microwave oven", "microwaves"),
    "oven": ("stove", "cooker", "kitchen stove"),
    "refrigerator": ("fridge", "freezer", "fridges"),
    "sink": ("washbasin", "wash basin", "kitchen sink"),
    "surfboard": ("surf board", "surfboards"),
    "parking meter": ("parking metre", "parking meters"),
    "snowboard": ("snow board", "snowboards"),
    "remote": ("remote control", "tv remote", "remotes"),
    "toaster": ("bread toaster", "toasters"),
    "hair drier": ("hair dryer", "hairdryer", "blow dryer"),
    # drawn for the "Scene fidelity" issue (nouns of COCO captions that had no picture)
    "plate": ("dinner plate", "plates", "saucer"),
    "pole": ("post", "poles", "flagpole"),
    "pan": ("frying pan", "skillet", "pans"),
    "shelf": ("shelves", "shelving"),
    "bookshelf": ("bookcase", "book shelf", "bookshelves"),
    "fence": ("picket fence", "fences", "fencing"),
    "bush": ("shrub", "bushes", "shrubs"),
    "tower": ("towers", "stone tower"),
    "clock tower": ("clocktower", "big ben", "clock towers"),
    "tray": ("serving tray", "trays"),
    "carriage": ("horse drawn carriage", "horse-drawn carriage", "carriages"),
    "counter": ("kitchen counter", "countertop", "counters"),
    "cabinet": ("cupboard", "cabinets", "kitchen cabinet"),
    "curtain": ("curtains", "drapes", "shower curtain"),
    "bridge": ("bridges", "footbridge"),
    "hay bale": ("hay", "bale", "hay bales"),
    "cage": ("birdcage", "bird cage", "cages"),
    "celery": (),
    "toothpaste": ("tube of toothpaste",),
    "wagon": ("toy wagon", "red wagon", "wagons"),
    "traffic cone": ("cone", "traffic cones", "safety cone"),
    "sign": ("street sign", "road sign", "signs"),
    "street light": ("streetlight", "lamp post", "lamppost", "street lamp"),
    "pillow": ("cushion", "pillows", "cushions"),
    "net": ("tennis net", "nets"),
    "pram": ("baby carriage", "stroller", "pushchair"),
    "license plate": ("licence plate", "number plate"),
    "cutting board": ("cutting boards",),
    "urinal": ("urinals",),
}
#: Second pictures drawn for sketchbot (asset id -> label).
DRAWN_ALTERNATIVES = {"sketchbot-wall-shelf": "shelf", "sketchbot-rail-fence": "fence",
                      "sketchbot-table-lamp": "lamp",
                      # second pictures of the COCO categories that had one
                      **{f"sketchbot-{name}": label for name, label in (
                          ("bicycle", "bicycle"), ("motorcycle", "motorcycle"), ("yellow-hydrant", "fire hydrant"),
                          ("stop-sign", "stop sign"), ("double-parking-meter", "parking meter"),
                          ("garden-bench", "bench"), ("horse", "horse"), ("elephant", "elephant"), ("zebra", "zebra"),
                          ("giraffe", "giraffe"), ("backpack", "backpack"), ("striped-tie", "tie"),
                          ("trolley-suitcase", "suitcase"), ("skis", "skis"), ("upright-snowboard", "snowboard"),
                          ("baseball-bat", "baseball bat"), ("baseball-mitt", "baseball glove"),
                          ("red-skateboard", "skateboard"), ("longboard", "surfboard"),
                          ("tennis-racket", "tennis racket"), ("wine-glass", "wine glass"), ("fork", "fork"),
                          ("table-knife", "knife"), ("teaspoon", "spoon"), ("bowl", "bowl"), ("bananas", "banana"),
                          ("club-sandwich", "sandwich"), ("broccoli", "broccoli"), ("carrot", "carrot"),
                          ("iced-donut", "donut"), ("potted-plant", "potted plant"), ("bed", "bed"),
                          ("toilet", "toilet"), ("old-tv", "tv"), ("laptop", "laptop"), ("mouse", "mouse"),
                          ("slim-remote", "remote"), ("flip-phone", "cell phone"), ("white-microwave", "microwave"),
                          ("gas-stove", "oven"), ("chrome-toaster", "toaster"), ("kitchen-sink", "sink"),
                          ("side-by-side-fridge", "refrigerator"), ("vase-of-flowers", "vase"),
                          ("scissors", "scissors"), ("sitting-teddy-bear", "teddy bear"),
                          ("blue-hair-drier", "hair drier"), ("toothbrush", "toothbrush"),
                          # and of frequent nouns of COCO captions that had one
                          ("desktop-pc", "computer"), ("wooden-pole", "pole"), ("panelled-door", "door"),
                          ("shower-cubicle", "shower"), ("sash-window", "window"), ("clawfoot-bathtub", "bathtub"),
                          ("boulders", "rock"), ("swing-set", "swing"), ("cheval-mirror", "mirror"),
                          ("candlestick", "candle"), ("cardboard-box", "box"), ("water-jug", "pitcher"),
                          ("lantern-street-light", "street light"), ("picnic-basket", "basket"),
                          ("berry-bush", "bush"), ("arch-bridge", "bridge"), ("hen", "chicken"), ("goat", "goat"),
                          ("rabbit", "rabbit"), ("palm-tree", "palm tree"), ("tennis-ball-seam", "tennis ball"),
                          ("egg-in-an-egg-cup", "egg"), ("brown-onion", "onion"), ("chocolate-bar", "chocolate"),
                          ("cushion", "pillow"), ("wooden-tray", "tray"), ("pet-cage", "cage"),
                          ("leafy-branch", "branch"), ("tied-curtains", "curtain"), ("toothpaste-tube", "toothpaste"),
                          ("bookcase", "bookshelf"), ("spire-clock-tower", "clock tower"),
                          ("breaking-wave", "wave"),
                          # third pictures of COCO categories
                          ("paper-coffee-cup", "cup"), ("wooden-spoon", "spoon"), ("kitchen-knife", "knife"),
                          ("kitchen-chair", "chair"), ("round-table", "table"), ("flat-tv", "tv"),
                          ("retro-fridge", "refrigerator"), ("electric-toothbrush", "toothbrush"),
                          ("diamond-kite", "kite"), ("pizza-slice", "pizza"), ("flower-pot", "potted plant"),
                          ("woolly-sheep", "sheep"), ("holstein-cow", "cow"),
                          ("grazing-horse", "horse"), ("trumpeting-elephant", "elephant"),
                          ("walking-giraffe", "giraffe"), ("grazing-zebra", "zebra"), ("walking-bear", "bear"),
                          ("bmx-bike", "bicycle"), ("dirt-bike", "motorcycle"), ("green-park-bench", "bench"),
                          ("traffic-light-with-visors", "traffic light"), ("silver-hydrant", "fire hydrant"),
                          ("slanted-stop-sign", "stop sign"), ("pay-station", "parking meter"),
                          ("hiking-rucksack", "backpack"), ("blue-suitcase", "suitcase"), ("bow-tie", "tie"),
                          ("flying-frisbee", "frisbee"), ("skis-lying-flat", "skis"),
                          ("tilted-snowboard", "snowboard"), ("longboard-from-above", "skateboard"),
                          ("finned-surfboard", "surfboard"), ("aluminium-bat", "baseball bat"),
                          ("catcher-mitt", "baseball glove"), ("blue-tennis-racket", "tennis racket"),
                          ("standing-teddy-bear", "teddy bear"),
                          # and of less frequent labels
                          ("framed-landscape", "picture"), ("bunch-of-grapes", "grapes"),
                          ("strawberry", "strawberry"), ("pear", "pear"), ("whole-watermelon", "watermelon"),
                          ("chocolate-chip-cookie", "cookie"), ("wrapped-gift", "gift"), ("step-ladder", "ladder"),
                          ("push-broom", "broom"), ("pig", "pig"), ("penguin", "penguin"), ("garden-snail", "snail"),
                          ("blue-teapot", "teapot"), ("pedal-bin", "bin"), ("potted-cactus", "cactus"),
                          ("spread-butterfly", "butterfly"), ("pint-of-beer", "beer"),
                          ("leather-briefcase", "briefcase"), ("gold-coin", "coin"), ("log-pile", "log"),
                          ("striped-balloon", "hot air balloon"), ("upright-tablet", "tablet"),
                          ("retro-radio", "radio"), ("front-loading-washer", "washing machine"),
                          ("office-printer", "printer"), ("toilet-roll", "toilet paper"),
                          ("extinguisher-with-hose", "fire extinguisher"), ("pineapple", "pineapple"),
                          ("pancake-stack", "pancake"), ("carton-of-fries", "french fries"), ("bee", "bee"),
                          ("acoustic-guitar", "guitar"), ("donkey", "donkey"), ("shark", "shark"),
                          ("shopping-trolley", "shopping cart"), ("blue-wheelbarrow", "wheelbarrow"),
                          ("blue-feather", "feather"), ("ribbon-bow", "ribbon"))}}
#: Pictures of thin things (a fork, skis, a bicycle's frame) or of a patterned coat (a zebra's stripes, a giraffe's
#: patches): the 2-unit pen's outlines are much of their area, so they are filled to 1.5 x their ink, not 2 x.
THIN = {"sketchbot-bicycle", "sketchbot-fork", "sketchbot-teaspoon", "sketchbot-skis", "sketchbot-tennis-racket",
        "sketchbot-scissors", "sketchbot-red-skateboard", "sketchbot-zebra", "sketchbot-giraffe",
        "sketchbot-wooden-pole", "sketchbot-swing-set", "sketchbot-lantern-street-light", "sketchbot-palm-tree",
        "sketchbot-leafy-branch", "sketchbot-kitchen-chair", "sketchbot-step-ladder", "sketchbot-blue-tennis-racket",
        "sketchbot-bmx-bike", "sketchbot-grazing-zebra", "sketchbot-green-park-bench", "sketchbot-skis-lying-flat",
        "sketchbot-walking-giraffe"}
#: Whole-body animals drawn for sketchbot where OpenMoji has a face only (the face is their second picture).
WHOLE_BODIES = {"lion": "openmoji-1F981", "fox": "openmoji-1F98A", "wolf": "openmoji-1F43A", "frog": "openmoji-1F438"}

def test_every_coco_category_has_a_picture() -> None:
    library = EmbeddedLibrary.default()
    names = list(COCO_CATEGORIES)
    assert len(set(names)) == 80
    missing = [name for name in names if library.resolve(name) is None]
    assert missing == []


def test_every_coco_category_has_a_second_picture_to_change_to(library: EmbeddedLibrary) -> None:
    """"replace the X" needs another picture of X: every COCO category has at least two."""
    counts = {name: len(library.search(name, limit=50)) for name in COCO_CATEGORIES}
    assert {name: n for name, n in counts.items() if n < 2} == {}


#: COCO's animals, vehicles, street furniture, bags and sports things: "replace the X" has a third picture to walk
#: on to (issue 12), each a different view or kind of the thing (a grazing horse, a BMX, a bow tie).
THIRD_PICTURES = ("horse", "elephant", "giraffe", "zebra", "bear", "bicycle", "motorcycle", "bench", "traffic light",
                  "fire hydrant", "stop sign", "parking meter", "backpack", "suitcase", "tie", "frisbee", "skis",
                  "snowboard", "skateboard", "surfboard", "baseball bat", "baseball glove", "tennis racket",
                  "teddy bear")


def test_coco_animals_vehicles_street_and_sports_things_have_a_third_picture(library: EmbeddedLibrary) -> None:
    assert set(THIRD_PICTURES) <= set(COCO_CATEGORIES)
    counts = {name: len(library.search(name, limit=50)) for name in THIRD_PICTURES}
    assert {name: n for name, n in counts.items() if n < 3} == {}
    for name in THIRD_PICTURES:  # three different pictures, none shared with another label
        keys = [c.key for c in library.search(name, limit=50)]
        assert len(set(keys)) == len(keys) and all(library.assets[k].labels == (name,) for k in keys), name


@pytest.mark.parametrize("label", sorted(WHOLE_BODIES))
def test_whole_animals_come_before_their_faces(library: EmbeddedLibrary, label: str) -> None:
    keys = [c.key for c in library.search(label)][:2]  # a third picture (round thirds9) comes after these two
    assert keys == [f"sketchbot-{label}", WHOLE_BODIES[label]]
    assert library.assets[keys[0]].scale == 1.0  # drawn at the box's size, the face at a head's
    assert library.assets[keys[1]].scale < 1.0
    cut = _cutout(library, keys[0])
    sil, ink = cut.colour[:, :, 3] > 128, cut.line > 128
    assert sil.sum() > 2.0 * ink.sum()
    assert _outlined_fraction(cut) > 0.97


def test_a_whole_baby_comes_before_the_swaddled_head_and_shoulders(library: EmbeddedLibrary) -> None:
    # the whole baby first, the swaddled one second (the crawling baby, a third picture, comes after them)
    assert [c.key for c in library.search("baby")][:2] == ["sketchbot-sitting-baby", "openmoji-1F476"]
    assert library.resolve("infant") == "baby"
    cut = _cutout(library, "sketchbot-sitting-baby")
    sil, ink = cut.colour[:, :, 3] > 128, cut.line > 128
    assert sil.sum() > 2.0 * ink.sum()
    assert _outlined_fraction(cut) > 0.97


@pytest.fixture(scope="module")
def importer() -> ModuleType:
    spec = importlib.util.spec_from_file_location("import_library", ROOT / "scripts" / "import_library.py")
    mod = importlib.util.module_from_spec(spec)  # type: ignore[arg-type]
    spec.loader.exec_module(mod)  # type: ignore[union-attr]
    return mod


def _cutout(library: EmbeddedLibrary, aid: str, size: int = 160) -> Cutout:
    aspect = library.assets[aid].aspect
    w, h = (size, round(size / aspect)) if aspect >= 1 else (round(size * aspect), size)
    return library.cutout(aid, w, h)


def _enclosed(line: np.ndarray) -> np.ndarray:
    """Pixels the line art encloses (ink included): everything a flood fill from outside cannot reach."""
    free = np.pad((line <= 128).astype(np.uint8), 1, constant_values=1)
    mask = np.zeros((free.shape[0] + 2, free.shape[1] + 2), np.uint8)
    cv2.floodFill(free, mask, (0, 0), 2)
    return free[1:-1, 1:-1] != 2


def _outlined_fraction(cut: Cutout) -> float:
    """Share of the colour silhouette that lies inside the line art's closed outlines."""
    sil = cut.colour[:, :, 3] > 128
    return float((_enclosed(cut.line) & sil).sum() / sil.sum())


def _water_fraction(cut: Cutout) -> float:
    sil = cut.colour[:, :, 3] > 128
    water = np.all(np.abs(cut.colour[:, :, :3].astype(int) - OM_WATER) < 12, axis=2) & sil
    return float(water.sum() / sil.sum())


@pytest.mark.parametrize("label", sorted(DRAWN))
def test_drawn_labels_resolve_through_their_synonyms(library: EmbeddedLibrary, label: str) -> None:
    assert library.resolve(label) == label
    for name in DRAWN[label]:
        assert library.resolve(name) == label, name
    first = library.search(label)[0]
    assert first.key.startswith("sketchbot-") and " " not in first.key
    assert first.provenance.licence == "MIT" and first.provenance.source == "sketchbot"


def test_no_new_synonym_steals_another_object(library: EmbeddedLibrary) -> None:
    assert library.resolve("microwave oven") == "microwave"  # not the oven
    assert library.resolve("washing machine") == "washing machine"
    assert library.resolve("skateboard") == "skateboard"
    assert library.resolve("fire engine") == "fire engine"
    assert library.resolve("fire") == "fire"


@pytest.mark.parametrize("label", sorted(DRAWN))
def test_drawn_pictures_are_closed_line_art_over_a_solid_silhouette(library: EmbeddedLibrary, label: str) -> None:
    cut = _cutout(library, library.search(label)[0].key)
    sil = cut.colour[:, :, 3] > 128
    ink = cut.line > 128
    assert (ink & ~sil).sum() < 0.02 * ink.sum()  # the lines lie on the picture, not beside it
    assert sil.sum() > 2.0 * ink.sum()  # filled, so an object in front hides what is behind it
    assert _outlined_fraction(cut) > 0.97  # every coloured part is outlined (the pen draws it)


@pytest.mark.parametrize("aid", sorted(DRAWN_ALTERNATIVES))
def test_drawn_second_pictures_are_closed_line_art_and_reached_by_replace(library: EmbeddedLibrary, aid: str) -> None:
    label = DRAWN_ALTERNATIVES[aid]
    keys = [c.key for c in library.search(label)]
    assert aid in keys[1:]  # not the default: "replace the ..." walks to it
    cut = _cutout(library, aid)
    sil, ink = cut.colour[:, :, 3] > 128, cut.line > 128
    assert (ink & ~sil).sum() < 0.02 * ink.sum()
    assert sil.sum() > (1.5 if aid in THIN else 2.0) * ink.sum()
    assert _outlined_fraction(cut) > 0.97


@pytest.mark.parametrize("aid", BOATS)
def test_boats_carry_no_water(library: EmbeddedLibrary, aid: str) -> None:
    cut = _cutout(library, aid)
    assert _water_fraction(cut) < 0.05  # 1F6A4 keeps its small light-blue windscreen; the water was > 50 %
    assert _outlined_fraction(cut) > 0.97  # the hull is closed where the waterline used to be its bottom
    x, y, w, h = library.assets[aid].box
    assert y + h < 56  # the content box ends at the hull, not at the bottom of the water (63-68)


def test_the_canoe_keeps_its_picture(library: EmbeddedLibrary, importer: ModuleType) -> None:
    assert "1F6F6" not in importer.BOAT_WATER
    assert "openmoji-1F6F6" in [c.key for c in library.search("canoe", limit=10)]
    colour = (library.root / library.assets["openmoji-1F6F6"].colour_file).read_text(encoding="utf-8")
    assert 'fill="#61b2e4"' in colour


def test_strip_water_drops_the_marked_elements_and_closes_the_hull(importer: ModuleType) -> None:
    markers, closing = importer.BOAT_WATER["26F5"]
    water = '<path fill="#92d3f5" d="m64.4414,44.7846v18.7598H7z"/>'
    wave = '<path fill="none" stroke="#000" stroke-width="2" d="m8.1621,44.7846c2.68,0,8,2.68,13,2.68"/>'
    frame = '<polyline fill="none" points="64.4414 63.5444 7.2688 63.5444"/>'
    sail = '<polygon fill="#d0cfce" points="38 8 38 35 55 35"/>'
    colour = f'<svg><g id="color">{sail}{frame}{water}</g><g id="line">{wave}</g></svg>'
    line = f'<svg><g id="line">{wave}</g></svg>'
    new_line, new_colour = importer.strip_water("26F5", line, colour)
    for gone in (water, wave, frame):
        assert gone not in new_colour and gone not in new_line
    assert sail in new_colour
    assert closing in new_line and closing in new_colour
    with pytest.raises(ValueError, match="no element matches"):
        importer.strip_water("26F5", line, f'<svg><g id="color">{sail}</g><g id="line"></g></svg>')


def test_readme_no_longer_calls_the_drawn_labels_missing() -> None:
    readme = (ROOT / "data" / "library" / "README.md").read_text(encoding="utf-8")
    missing = readme.split("not imported (no picture that shows the whole object)")[1]
    for label in DRAWN:
        assert label not in missing, label
