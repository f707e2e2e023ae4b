"""Third pictures (issue 12: "a second and third picture for every label that has one", so that "replace the X" has
more than one picture to switch to): each comes third among its label's pictures, is closed line art over a solid
silhouette, and "replace the X" twice reaches it; with what some of them record (seat lines, facing, windows)."""

from __future__ import annotations

import pytest

from app.scene import EmbeddedLibrary
from tests.scene.picture_checks import THIN_FILLED, assert_closed_line_art, picture_keys, pictures_after_replacing

#: label -> its third picture (drawn for sketchbot unless the comment says otherwise).
THIRDS = {
    # COCO categories of furniture, electronics, kitchen things and food (the bowl's is OpenMoji's steaming bowl)
    "sofa": "sketchbot-chesterfield-sofa", "bed": "sketchbot-bunk-bed", "toilet": "sketchbot-front-toilet",
    "laptop": "sketchbot-angled-laptop", "cell phone": "sketchbot-smartphone-with-apps",
    "keyboard": "sketchbot-black-keyboard", "mouse": "sketchbot-sitting-mouse", "remote": "sketchbot-flat-remote",
    "microwave": "sketchbot-open-microwave", "oven": "sketchbot-open-oven", "toaster": "sketchbot-red-toaster",
    "sink": "sketchbot-vanity-sink", "vase": "sketchbot-porcelain-vase", "scissors": "sketchbot-closed-scissors",
    "hair drier": "sketchbot-pink-hair-drier", "wine glass": "sketchbot-glass-of-white-wine",
    "fork": "sketchbot-wooden-fork", "bowl": "openmoji-1F35C", "banana": "sketchbot-half-peeled-banana",
    "apple": "sketchbot-halved-apple", "sandwich": "sketchbot-sub-sandwich", "orange": "sketchbot-orange-wedge",
    "broccoli": "sketchbot-broccoli-spear", "carrot": "sketchbot-bunch-of-carrots",
    "hot dog": "sketchbot-mustard-hot-dog", "donut": "sketchbot-chocolate-donut",
    # labels outside COCO that had two, group 1: things of the house and the garden, a duck, a church, a boot, a wagon
    "plate": "sketchbot-blue-rimmed-plate", "fence": "sketchbot-iron-railings", "pillow": "sketchbot-two-pillows",
    "basket": "sketchbot-laundry-basket", "mirror": "sketchbot-round-wall-mirror", "bush": "sketchbot-potted-topiary",
    "ice cream": "sketchbot-two-scoop-cone", "rock": "sketchbot-flat-rock", "curtain": "sketchbot-closed-curtain",
    "duck": "sketchbot-resting-duck", "church": "sketchbot-stone-church", "boot": "sketchbot-wellington-boot",
    "wagon": "sketchbot-covered-wagon",
    # labels outside COCO that had two, group 2: buildings, furniture, things of the house and the street, a fawn
    # (the building's is OpenMoji's classical building)
    "building": "openmoji-1F3DB", "shelf": "sketchbot-cube-shelf", "computer": "sketchbot-retro-computer",
    "glasses": "sketchbot-round-glasses", "candle": "sketchbot-pillar-candle", "shower": "sketchbot-rain-shower",
    "pan": "sketchbot-saucepan", "net": "sketchbot-fishing-net", "bridge": "sketchbot-humpback-footbridge",
    "cabinet": "sketchbot-china-cabinet", "flag": "sketchbot-striped-flag",
    "street light": "sketchbot-twin-lamp-post", "deer": "sketchbot-spotted-fawn",
    "cutting board": "sketchbot-round-cutting-board",
    # labels outside COCO that had two, group 3: signs, posts, bathroom and kitchen things, a cage, a clock tower,
    # a cookie
    "sign": "sketchbot-warning-sign", "pole": "sketchbot-striped-pole", "counter": "sketchbot-bar-counter",
    "bathtub": "sketchbot-foam-bathtub", "mushroom": "sketchbot-parasol-mushroom", "cage": "sketchbot-hamster-cage",
    "clock tower": "sketchbot-domed-clock-tower", "bookshelf": "sketchbot-cube-bookshelf",
    "picture": "sketchbot-framed-portrait", "pitcher": "sketchbot-clay-pitcher", "cookie": "sketchbot-sandwich-cookie",
    # labels outside COCO that had two, group 4: windows, doors, houses, food, a black cab (the mountain's is
    # OpenMoji's Mount Fuji)
    "window": "sketchbot-shuttered-window", "box": "sketchbot-open-box", "house": "sketchbot-two-storey-house",
    "door": "sketchbot-open-door", "mountain": "openmoji-1F5FB", "lamp": "sketchbot-desk-lamp",
    "bucket": "sketchbot-wooden-bucket", "tray": "sketchbot-round-tray", "onion": "sketchbot-halved-red-onion",
    "taxi": "sketchbot-black-cab", "toothpaste": "sketchbot-standing-toothpaste-tube",
    "branch": "sketchbot-blossom-branch", "swing": "sketchbot-tyre-swing", "rabbit": "sketchbot-front-rabbit",
    "egg": "sketchbot-halved-boiled-egg", "pancake": "sketchbot-tossed-pancake", "pottery": "sketchbot-earthenware-jug",
    "palm tree": "sketchbot-leaning-palm-tree", "drink": "sketchbot-soda-can",
    # labels outside COCO that had two, round thirds8: a ball, a microphone, a baby, a camera, papers, a fireplace,
    # sunglasses, a helmet, a snowman, a bin, a gift, a traffic cone
    "baseball": "sketchbot-turned-baseball", "microphone": "sketchbot-vintage-microphone",
    "baby": "sketchbot-crawling-baby", "camera": "sketchbot-instant-camera", "paper": "sketchbot-fanned-papers",
    "newspaper": "sketchbot-open-newspaper", "fireplace": "sketchbot-white-mantel-fireplace",
    "sunglasses": "sketchbot-aviator-sunglasses", "helmet": "sketchbot-bicycle-helmet",
    "snowman": "sketchbot-snowman-with-a-scarf", "bin": "sketchbot-wheelie-bin", "gift": "sketchbot-gift-bag",
    "traffic cone": "sketchbot-cone-with-a-lamp",
}
#: Thin things (bars, keys, drops, a mesh, a post, a branch): the 2-unit pen's lines are much of their area (see
#: test_library_gaps.THIN), so they are filled to 1.5 x their ink, not 2 x.
THIN = {
    "sketchbot-black-keyboard", "sketchbot-blossom-branch", "sketchbot-closed-scissors", "sketchbot-fishing-net",
    "sketchbot-humpback-footbridge", "sketchbot-iron-railings", "sketchbot-leaning-palm-tree",
    "sketchbot-rain-shower", "sketchbot-striped-pole", "sketchbot-twin-lamp-post"
}
#: Taken as OpenMoji draws it: Mount Fuji's line art outlines about half of its colour (its snow and slopes).
AS_DRAWN = {"openmoji-1F5FB"}


@pytest.mark.parametrize("label", sorted(THIRDS))
def test_the_label_has_three_pictures_the_new_one_third(library: EmbeddedLibrary, label: str) -> None:
    keys = picture_keys(library, label)
    assert len(keys) >= 3 and len(set(keys)) == len(keys), keys
    assert keys[2] == THIRDS[label]  # after the two it had: the default and "replace"'s first stay as they were


@pytest.mark.parametrize("label", sorted(lab for lab, key in THIRDS.items() if key not in AS_DRAWN))
def test_a_third_picture_is_closed_line_art_over_a_solid_silhouette(library: EmbeddedLibrary, label: str) -> None:
    key = THIRDS[label]
    assert_closed_line_art(library, key, **({"fill_to_ink": THIN_FILLED} if key in THIN else {}))


@pytest.mark.parametrize("label", sorted(THIRDS))
def test_replacing_twice_shows_three_pictures(library: EmbeddedLibrary, label: str) -> None:
    seen = pictures_after_replacing(library, label, 2)
    assert len(set(seen)) == 3 and THIRDS[label] in seen, seen


@pytest.mark.parametrize("label", ["sofa", "bed", "toilet"])
def test_a_third_seat_has_its_seat_line(library: EmbeddedLibrary, label: str) -> None:
    seat = library.assets[THIRDS[label]].seat
    assert seat is not None
    x0, x1, _y = seat
    assert x1 - x0 > 30  # wide enough to sit or lie on (test_library_poses checks it lies on the drawn surface)


@pytest.mark.parametrize("label", ["mouse", "deer"])
def test_a_third_in_profile_faces_the_way_the_label_s_others_do(library: EmbeddedLibrary, label: str) -> None:
    # the scene mirrors a picture whose facing is not the layout's: the sitting mouse's nose and the fawn's head are
    # on the left, as the others'
    assert {library.assets[c.key].facing for c in library.search(label)} == {"left"}


@pytest.mark.parametrize("label", ["duck", "wagon", "baby"])
def test_a_third_profile_picture_records_its_facing(library: EmbeddedLibrary, label: str) -> None:
    # so the scene can mirror it to the layout's: the duck's head, the covered wagon's pole and the crawling baby's
    # head are on the left
    assert library.assets[THIRDS[label]].facing == "left"


@pytest.mark.parametrize("label", ["sign", "pole", "counter", "bathtub", "mushroom", "cage", "clock tower",
                                   "bookshelf", "picture", "pitcher", "cookie"])
def test_a_third_seen_from_the_front_faces_no_way(library: EmbeddedLibrary, label: str) -> None:
    # seen from the front or with no front: the scene never mirrors it (none of the label's others has a facing)
    assert library.assets[THIRDS[label]].facing is None


def test_the_black_cab_faces_the_way_the_other_taxis_do_and_shows_its_passenger(library: EmbeddedLibrary) -> None:
    assert library.assets["sketchbot-black-cab"].facing == library.assets["openmoji-1F695"].facing == "left"
    assert len(library.assets["sketchbot-black-cab"].windows) == 2  # a passenger is seen through its side windows
