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
    # labels outside COCO that had two, round thirds7: vehicles, a wave, the sun
    "wave": "sketchbot-barrel-wave", "carriage": "sketchbot-golden-coach", "sun": "sketchbot-summer-sun",
    "fire engine": "sketchbot-vintage-fire-engine", "tram": "sketchbot-heritage-tram",
    "hospital": "sketchbot-glass-hospital", "fire": "sketchbot-fire-pit", "tent": "sketchbot-dome-tent",
    "tractor": "sketchbot-blue-tractor", "dock": "sketchbot-floating-jetty", "silo": "sketchbot-twin-silos",
    "shopping cart": "sketchbot-full-shopping-cart", "school": "sketchbot-brick-school",
    "castle": "sketchbot-fairy-tale-castle", "rocket": "sketchbot-space-rocket",
    "ambulance": "sketchbot-battenburg-ambulance", "star": "sketchbot-twinkling-star",
    "fountain": "sketchbot-jet-fountain", "helicopter": "sketchbot-rescue-helicopter",
    # labels outside COCO that had two, round thirds6: food, drink, a log, a leaf, a hedge, a feather
    "chocolate": "sketchbot-heart-box-of-chocolates", "spaghetti": "sketchbot-nest-of-spaghetti",
    "salad": "sketchbot-salad-in-a-wooden-bowl", "pie": "sketchbot-slice-of-cherry-pie",
    "olive": "sketchbot-bowl-of-olives", "beer": "sketchbot-bottle-of-beer", "meat": "sketchbot-salami",
    "log": "sketchbot-fallen-log", "leaf": "sketchbot-green-oak-leaf", "hedge": "sketchbot-flowering-hedge",
    "french fries": "sketchbot-basket-of-fries", "feather": "sketchbot-peacock-feather",
    "grapes": "sketchbot-green-grapes", "hamburger": "sketchbot-double-cheeseburger", "pear": "sketchbot-halved-pear",
    # animals outside COCO that had two (round thirds5), another pose or kind of each (the monkey's is OpenMoji's
    # orangutan, an ape; the whale's OpenMoji's orca)
    "chicken": "sketchbot-pecking-hen", "tiger": "sketchbot-lying-tiger", "flamingo": "sketchbot-resting-flamingo",
    "monkey": "openmoji-1F9A7", "whale": "openmoji-1FACD", "rhinoceros": "sketchbot-trotting-rhino",
    "peacock": "sketchbot-peacock-with-fan", "parrot": "sketchbot-cockatoo", "goat": "sketchbot-lying-goat",
    "grasshopper": "sketchbot-grasshopper-from-above", "donkey": "sketchbot-braying-donkey",
    "camel": "sketchbot-kneeling-camel", "pig": "sketchbot-pig-from-the-front",
    # labels outside COCO that had two, round thirds8: a ball, a microphone, a baby, a camera, papers, a fireplace,
    # sunglasses, a helmet, a snowman, a bin, a gift, a traffic cone
    "baseball": "sketchbot-turned-baseball", "microphone": "sketchbot-vintage-microphone",
    "baby": "sketchbot-crawling-baby", "camera": "sketchbot-instant-camera", "paper": "sketchbot-fanned-papers",
    "newspaper": "sketchbot-open-newspaper", "fireplace": "sketchbot-white-mantel-fireplace",
    "sunglasses": "sketchbot-aviator-sunglasses", "helmet": "sketchbot-bicycle-helmet",
    "snowman": "sketchbot-snowman-with-a-scarf", "bin": "sketchbot-wheelie-bin", "gift": "sketchbot-gift-bag",
    "traffic cone": "sketchbot-cone-with-a-lamp",
    # labels outside COCO that had two, round thirds12: toys, balls, music, kitchen and household things (the
    # football's is OpenMoji's rugby ball)
    "guitar": "sketchbot-upright-classical-guitar", "teapot": "sketchbot-brass-moroccan-teapot",
    "basketball": "sketchbot-turned-basketball", "football": "openmoji-1F3C9", "balloon": "sketchbot-heart-balloon",
    "briefcase": "sketchbot-leather-satchel-briefcase", "tablet": "sketchbot-landscape-tablet",
    "washing machine": "sketchbot-top-loading-washer", "printer": "sketchbot-dot-matrix-printer",
    "radio": "sketchbot-cathedral-radio", "grill": "sketchbot-gas-grill", "broom": "sketchbot-angle-broom",
    "shovel": "sketchbot-snow-shovel", "doll": "sketchbot-kokeshi-doll",
    "fire extinguisher": "sketchbot-wheeled-fire-extinguisher", "license plate": "sketchbot-square-motorcycle-plate",
    "toilet paper": "sketchbot-roll-on-a-holder", "tennis ball": "sketchbot-tennis-ball-turned",
    "urinal": "sketchbot-angled-urinal",
    # animals that had two, round thirds9: another pose or kind of each
    "lion": "sketchbot-lying-lion",
    "wolf": "sketchbot-howling-wolf",
    "fox": "sketchbot-sitting-fox",
    "frog": "sketchbot-frog-on-a-lily-pad",
    "penguin": "sketchbot-emperor-penguin",
    "owl": "sketchbot-barn-owl",
    "turtle": "sketchbot-turtle-from-above",
    "snake": "sketchbot-coiled-cobra",
    "dolphin": "sketchbot-upright-dolphin",
    "shark": "sketchbot-hammerhead-shark",
    "seal": "sketchbot-seal-pup",
    "kangaroo": "sketchbot-kangaroo-with-a-joey",
    "hippopotamus": "sketchbot-hippo-from-the-front",
    "leopard": "sketchbot-sitting-leopard",
    "octopus": "sketchbot-jetting-octopus",
    "swan": "sketchbot-swan-with-raised-wings",
    "butterfly": "sketchbot-butterfly-with-folded-wings",
    "bee": "sketchbot-bee-from-above",
    "snail": "sketchbot-pond-snail",
    # labels outside COCO that had two, round thirds11: vehicles, places and things of the park
    "ship": "sketchbot-container-ship", "police car": "sketchbot-patrol-car", "scooter": "sketchbot-vespa-scooter",
    "pram": "sketchbot-jogging-stroller", "hot air balloon": "sketchbot-banded-balloon",
    "hotel": "sketchbot-seaside-hotel", "tunnel": "sketchbot-road-tunnel", "bus stop": "sketchbot-wooden-bus-shelter",
    "wheelbarrow": "sketchbot-wooden-wheelbarrow", "slide": "sketchbot-wavy-slide", "sandbox": "sketchbot-tyre-sandbox",
    "ramp": "sketchbot-half-pipe", "ladder": "sketchbot-extension-ladder", "hurdle": "sketchbot-cone-hurdle",
    "lawn mower": "sketchbot-reel-mower", "wheelchair": "sketchbot-wheelchair-from-the-front",
    # labels outside COCO that had two, round thirds10: fruit and vegetables, plants, the sky, money, a crown, a
    # ribbon, a ticket, cheese (the moon's is OpenMoji's first quarter moon with a face)
    "apple tree": "sketchbot-apple-harvest-tree", "cactus": "sketchbot-prickly-pear-cactus",
    "strawberry": "sketchbot-halved-strawberry", "watermelon": "sketchbot-half-watermelon",
    "pineapple": "sketchbot-halved-pineapple", "moon": "openmoji-1F31B", "celery": "sketchbot-celery-in-a-glass",
    "bouquet": "sketchbot-bouquet-of-sunflowers", "rainbow": "sketchbot-rainbow-between-clouds",
    "coin": "sketchbot-stack-of-coins", "crown": "sketchbot-imperial-crown", "ribbon": "sketchbot-prize-rosette",
    "ticket": "sketchbot-boarding-pass", "cheese": "sketchbot-block-of-swiss-cheese",
    # people outside COCO that had two, round thirds13: the boy, the girl and the child standing, from the front
    "boy": "sketchbot-boy-in-a-hoodie", "girl": "sketchbot-girl-in-a-purple-dress",
    "child": "sketchbot-child-in-a-raincoat",
    "mango": "sketchbot-halved-mango", "rope": "sketchbot-skipping-rope",
}
#: Thin things (bars, keys, drops, a mesh, a post, a branch, an insect's legs): the 2-unit pen's lines are much of
#: their area (see test_library_gaps.THIN), so they are filled to 1.5 x their ink, not 2 x.
THIN = {
    "sketchbot-black-keyboard", "sketchbot-blossom-branch", "sketchbot-closed-scissors", "sketchbot-fishing-net",
    "sketchbot-humpback-footbridge", "sketchbot-iron-railings", "sketchbot-leaning-palm-tree",
    "sketchbot-rain-shower", "sketchbot-striped-pole", "sketchbot-twin-lamp-post",
    "sketchbot-grasshopper-from-above",  # six thin legs and two feelers, as the brown locust's
    "sketchbot-extension-ladder",  # rails and rungs, as the step ladder's (round thirds11)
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


@pytest.mark.parametrize("label", ["donkey", "camel"])
def test_a_third_mount_has_its_saddle_line(library: EmbeddedLibrary, label: str) -> None:
    # one rides a donkey or a camel (app.layout.kinds.RIDEABLE): a rider sits on the braying donkey's back and the
    # kneeling camel's hump, not on its head (test_library_poses checks the line lies on the drawn back)
    seat = library.assets[THIRDS[label]].seat
    assert seat is not None
    x0, x1, _y = seat
    bx, _by, bw, _bh = library.assets[THIRDS[label]].box
    assert x1 - x0 >= 8 and x0 > bx + bw / 2  # a saddle's width, behind the raised head on the left


@pytest.mark.parametrize("label", ["mouse", "deer", "chicken", "tiger", "flamingo", "rhinoceros", "goat", "donkey",
                                   "camel"])
def test_a_third_in_profile_faces_the_way_the_label_s_others_do(library: EmbeddedLibrary, label: str) -> None:
    # the scene mirrors a picture whose facing is not the layout's: the sitting mouse's nose and the heads of the
    # fawn, the pecking hen, the lying tiger, the resting flamingo, the trotting rhino, the lying goat, the braying
    # donkey and the kneeling camel are on the left, as the others'
    assert {library.assets[c.key].facing for c in library.search(label)} == {"left"}


@pytest.mark.parametrize("label", ["duck", "wagon", "carriage", "fire engine", "tractor", "ambulance", "peacock",
                                   "parrot", "baby"])
def test_a_third_profile_picture_records_its_facing(library: EmbeddedLibrary, label: str) -> None:
    # so the scene can mirror it to the layout's: the heads of the duck, the peacock with its fan, the cockatoo and
    # the crawling baby, the covered wagon's pole, the golden coach's shafts and the bonnets of the old fire engine,
    # the blue tractor and the van ambulance are on the left
    assert library.assets[THIRDS[label]].facing == "left"


@pytest.mark.parametrize("label", ["sign", "pole", "counter", "bathtub", "mushroom", "cage", "clock tower",
                                   "bookshelf", "picture", "pitcher", "cookie", "wave", "sun", "tram",
                                   "hospital", "fire", "tent", "dock", "silo", "shopping cart", "school",
                                   "castle", "star", "fountain"])
def test_a_third_seen_from_the_front_faces_no_way(library: EmbeddedLibrary, label: str) -> None:
    # seen from the front or with no front: the scene never mirrors it (none of the label's others has a facing)
    assert library.assets[THIRDS[label]].facing is None


def test_the_rescue_helicopter_faces_the_way_the_other_helicopters_do(library: EmbeddedLibrary) -> None:
    # its nose on the right, as OpenMoji's and the Abstract Scenes' helicopters have it
    assert {library.assets[c.key].facing for c in library.search("helicopter")} == {"right"}


def test_the_black_cab_faces_the_way_the_other_taxis_do_and_shows_its_passenger(library: EmbeddedLibrary) -> None:
    assert library.assets["sketchbot-black-cab"].facing == library.assets["openmoji-1F695"].facing == "left"
    assert len(library.assets["sketchbot-black-cab"].windows) == 2  # a passenger is seen through its side windows


def test_the_orca_records_that_it_faces_the_other_way_from_the_whale_s_others(library: EmbeddedLibrary) -> None:
    # OpenMoji's orca leaps to the right, its two whales face left: the scene mirrors whichever the layout needs
    facings = [library.assets[key].facing for key in picture_keys(library, "whale")]
    assert facings[:3] == ["left", "left", "right"]




#: round thirds9's animals whose third picture is seen in profile, head on the left as the label's first picture
THIRDS9_IN_PROFILE = ["lion", "wolf", "fox", "penguin", "dolphin", "seal", "swan"]


@pytest.mark.parametrize("label", THIRDS9_IN_PROFILE)
def test_a_thirds9_animal_in_profile_faces_the_way_the_label_s_first_does(library: EmbeddedLibrary, label: str) -> None:
    # the lying lion, the howling wolf, the sitting fox, the emperor penguin, the upright dolphin, the seal pup and
    # the swan with raised wings have the head on the left, as the first picture offered: the scene mirrors both
    # alike (the OpenMoji faces of the lion, the wolf and the fox, seen from the front, face no way)
    first = picture_keys(library, label)[0]
    assert library.assets[THIRDS[label]].facing == library.assets[first].facing == "left"


@pytest.mark.parametrize(("label", "first_two"), [("frog", [None, None]), ("butterfly", [None, None]),
                                                  ("snail", ["right", "left"])])
def test_a_thirds9_third_in_profile_records_its_facing(library: EmbeddedLibrary, label: str,
                                                        first_two: list[str | None]) -> None:
    # the frog on its lily pad, the butterfly with folded wings and the pond snail have the head on the left (the
    # first frog is seen from above, OpenMoji's is a face; both butterflies spread their wings facing us; OpenMoji's
    # snail crawls right, the garden snail left): the scene mirrors the third to the side the layout asks for
    assert library.assets[THIRDS[label]].facing == "left"
    assert [library.assets[k].facing for k in picture_keys(library, label)[:2]] == first_two


@pytest.mark.parametrize("label", ["owl", "turtle", "snake", "shark", "kangaroo", "hippopotamus", "leopard",
                                   "octopus", "bee"])
def test_a_thirds9_animal_from_the_front_or_above_faces_no_way(library: EmbeddedLibrary, label: str) -> None:
    # the barn owl, the coiled cobra, the kangaroo with her joey, the hippo and the sitting leopard look out of the
    # picture, the turtle, the hammerhead and the bee are seen from above, the octopus jets upwards: the scene never
    # mirrors them
    assert library.assets[THIRDS[label]].facing is None
