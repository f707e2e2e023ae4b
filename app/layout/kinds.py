"""Object kinds the priors know: the 58 Abstract Scenes clipart kinds, their groups, and typical sizes.

- :data:`CLIPART_KINDS`: png prefix of the Abstract Scenes clipart (``a_2`` = ``a_2s.png``) -> the name we
  read it as (looked up by eye in ``abstract-scenes/Pngs``; ``hb0`` / ``hb1`` are the boy and the girl in
  all their poses).
- :data:`LABEL_KIND`: a language-stage label -> the clipart kind whose learned priors it uses.
- :data:`LABEL_GROUP`: label -> group (person, animal, large, sky, small, clothing) for the back-off.
- :data:`REAL_SIZES_M`: typical (width, height) in metres of the COCO / VOC kinds the clipart lacks, as
  seen from the side. Hand-compiled approximate everyday values (average adult height about 1.7 m,
  standard furniture heights: seat 0.45 m, table top 0.75 m, three-seat sofa about 2.0 x 0.85 m; vehicle
  lengths from common passenger car / bus / truck classes). They only need to get the order and rough
  ratio right ("a sofa is larger than a dog, a cup smaller than a table").
- :data:`SKY_SIZES`: sizes in canvas heights for sky objects the clipart lacks; sky objects are drawn at
  picture scale, not at the ground scene's metre scale.
"""

from __future__ import annotations

#: Abstract Scenes png prefix -> kind name (58 kinds).
CLIPART_KINDS: dict[str, str] = {
    "a_0": "bear", "a_1": "cat", "a_2": "dog", "a_3": "duck", "a_4": "owl", "a_5": "snake",
    "c_0": "cap", "c_1": "crown", "c_2": "chef hat", "c_3": "pirate hat", "c_4": "beanie",
    "c_5": "propeller hat", "c_6": "wizard hat", "c_7": "viking helmet", "c_8": "glasses", "c_9": "sunglasses",
    "e_0": "pie", "e_1": "pizza", "e_2": "hot dog", "e_3": "ketchup", "e_4": "mustard", "e_5": "hamburger",
    "e_6": "soda",
    "hb0": "boy", "hb1": "girl",
    "p_0": "spring rider", "p_1": "slide", "p_2": "sandbox", "p_3": "grill", "p_4": "swing", "p_5": "tent",
    "p_6": "table", "p_7": "pine tree", "p_8": "tree", "p_9": "apple tree",
    "s_0": "helicopter", "s_1": "balloon", "s_2": "cloud", "s_3": "sun", "s_4": "lightning cloud",
    "s_5": "rain cloud", "s_6": "rocket", "s_7": "airplane",
    "t_0": "baseball", "t_1": "bucket", "t_2": "beach ball", "t_3": "basketball", "t_4": "ball",
    "t_5": "tennis ball", "t_6": "football", "t_7": "frisbee", "t_8": "baseball bat", "t_9": "balloons",
    "t_10": "baseball glove", "t_11": "shovel", "t_12": "tennis racket", "t_13": "kite", "t_14": "campfire",
}  # fmt: skip

#: Group of each clipart png-name prefix (the README's object groups).
PREFIX_GROUP: dict[str, str] = {
    "s": "sky", "p": "large", "hb0": "person", "hb1": "person", "a": "animal", "c": "clothing",
    "e": "small", "t": "small",
}  # fmt: skip

GROUPS: tuple[str, ...] = ("person", "animal", "large", "sky", "small", "clothing")


def clipart_group(prefix: str) -> str:
    """Group of a clipart prefix such as ``a_2`` or ``hb0``."""
    return PREFIX_GROUP.get(prefix, PREFIX_GROUP.get(prefix.split("_")[0], "small"))


#: Language label -> clipart kind name (labels that are also kind names map to themselves).
LABEL_KIND: dict[str, str] = {
    **{name: name for name in CLIPART_KINDS.values()},
    "child": "boy", "kid": "boy", "hat": "cap", "sports ball": "ball", "soccer ball": "ball",
    "burger": "hamburger", "cake": "pie", "drink": "soda", "can": "soda", "pail": "bucket",
    "fire": "campfire", "picnic table": "table", "dining table": "table", "bench": "table",
    "plane": "airplane", "hot air balloon": "balloon", "sunglass": "sunglasses", "spade": "shovel",
}  # fmt: skip

_GROUP_WORDS: dict[str, str] = {
    "person": "person man woman child boy girl baby people player skier surfer skateboarder lady guy",
    "animal": (
        "dog cat horse sheep cow elephant bear zebra giraffe duck snake rabbit mouse pig goat chicken deer lion "
        "tiger monkey fox wolf squirrel turtle frog teddy-bear fish camel kangaroo penguin whale dolphin shark crab "
        "octopus snail donkey parrot flamingo peacock goose swan rhinoceros hippopotamus leopard seal grasshopper"
    ),
    "sky": "bird airplane kite cloud sun moon star helicopter rocket balloon rainbow butterfly bee",
    "large": (
        "sofa chair bed dining-table table desk tv potted-plant tree car bus truck train boat bicycle motorcycle "
        "bench tent house refrigerator toilet sink oven fire-hydrant stop-sign traffic-light parking-meter "
        "building fence swing slide sandbox grill night-stand bookshelf shelf lamp piano door window "
        "workpiece umbrella suitcase bin ship taxi police-car tractor ambulance fire-engine tram scooter palm-tree "
        "bathtub washing-machine fountain cactus castle school hospital mountain snowman wheelbarrow lawn-mower "
        "shopping-cart wheelchair ladder"
    ),
    "clothing": "cap crown hat glasses sunglasses tie helmet",
}

#: Language label -> group.
LABEL_GROUP: dict[str, str] = {
    w.replace("-", " "): g for g, words in _GROUP_WORDS.items() for w in words.split()
}

#: Sky objects: stay in the upper part of the canvas, no ground line.
SKY_LABELS: frozenset[str] = frozenset(k for k, g in LABEL_GROUP.items() if g == "sky")

#: Largest side (metres) of a portion of food on a dish or a tray: what a member drawn for a class word of food
#: ("seafood": fish, crab, octopus) is drawn at, however large the animal (app.layout.sizing.entity_size_m).
PORTION_MAX_M = 0.3

#: Typical (width, height) in metres, side view, for kinds the clipart lacks (see module docstring).
REAL_SIZES_M: dict[str, tuple[float, float]] = {
    "person": (0.5, 1.7), "man": (0.5, 1.78), "woman": (0.45, 1.65), "baby": (0.35, 0.7),
    "horse": (2.2, 1.7), "sheep": (1.2, 0.9), "cow": (2.3, 1.5), "elephant": (5.0, 3.0), "zebra": (2.3, 1.4),
    "giraffe": (2.5, 4.8), "rabbit": (0.4, 0.3), "mouse": (0.1, 0.05), "pig": (1.4, 0.8), "goat": (1.2, 0.8),
    "chicken": (0.45, 0.4), "deer": (1.8, 1.5), "lion": (2.2, 1.2), "tiger": (2.4, 1.1), "monkey": (0.6, 0.7),
    "fox": (0.9, 0.5), "wolf": (1.4, 0.8), "squirrel": (0.4, 0.25), "turtle": (0.3, 0.15), "frog": (0.1, 0.08),
    "teddy bear": (0.3, 0.4), "fish": (0.3, 0.12),
    "sofa": (2.0, 0.85), "chair": (0.5, 0.9), "bed": (2.0, 0.6), "desk": (1.4, 0.75), "tv": (1.0, 0.6),
    "potted plant": (0.4, 0.6), "car": (4.5, 1.5), "bus": (12.0, 3.2), "truck": (8.0, 3.5), "train": (25.0, 4.0),
    "boat": (6.0, 2.5), "bicycle": (1.75, 1.1), "motorcycle": (2.1, 1.2), "bench": (1.6, 0.85),
    "house": (10.0, 7.0), "refrigerator": (0.8, 1.8), "toilet": (0.4, 0.8), "sink": (0.6, 0.9),
    "oven": (0.6, 0.9), "fire hydrant": (0.4, 0.75), "stop sign": (0.75, 2.2), "traffic light": (0.4, 3.0),
    "parking meter": (0.3, 1.4), "building": (20.0, 15.0), "fence": (3.0, 1.2), "night stand": (0.5, 0.6),
    "bookshelf": (0.9, 1.8), "shelf": (0.9, 1.8), "lamp": (0.4, 1.5), "piano": (1.5, 1.2), "door": (0.9, 2.0),
    "window": (1.2, 1.2), "umbrella": (1.0, 1.0), "suitcase": (0.45, 0.65), "bin": (0.5, 0.9),
    "workpiece": (0.1, 0.1), "dining table": (1.6, 0.75),
    "cup": (0.08, 0.1), "bottle": (0.08, 0.3), "wine glass": (0.08, 0.2), "bowl": (0.2, 0.1),
    "fork": (0.2, 0.03), "knife": (0.22, 0.03), "spoon": (0.18, 0.03), "banana": (0.2, 0.05),
    "apple": (0.08, 0.08), "orange": (0.08, 0.08), "sandwich": (0.15, 0.08), "broccoli": (0.15, 0.2),
    "carrot": (0.2, 0.04), "donut": (0.1, 0.04), "cake": (0.25, 0.15), "book": (0.2, 0.28),
    "laptop": (0.35, 0.25), "cell phone": (0.07, 0.15), "remote": (0.05, 0.2), "keyboard": (0.45, 0.04),
    "clock": (0.3, 0.3), "vase": (0.15, 0.3), "scissors": (0.2, 0.08), "toothbrush": (0.19, 0.02),
    "hair drier": (0.25, 0.25), "microwave": (0.5, 0.3), "toaster": (0.3, 0.2), "backpack": (0.3, 0.45),
    "handbag": (0.35, 0.25), "tie": (0.1, 0.5), "skis": (1.7, 0.1), "snowboard": (1.5, 0.3),
    "skateboard": (0.8, 0.12), "surfboard": (2.0, 0.5), "tennis racket": (0.27, 0.68), "baseball bat": (0.08, 0.85),
    "baseball glove": (0.3, 0.3), "frisbee": (0.27, 0.05), "box": (0.5, 0.4), "basket": (0.4, 0.3),
    "flower": (0.1, 0.3), "candle": (0.05, 0.2), "pillow": (0.5, 0.3), "rock": (0.5, 0.4),
    # the rest of the embedded library's labels (data/library), so that none falls back to DEFAULT_SIZE_M
    "ship": (40.0, 12.0), "taxi": (4.5, 1.5), "police car": (4.8, 1.5), "tractor": (4.0, 2.7),
    "ambulance": (6.0, 2.6), "fire engine": (9.0, 3.2), "tram": (20.0, 3.4), "scooter": (1.2, 1.0),
    "palm tree": (3.0, 6.0), "bathtub": (1.7, 0.6), "washing machine": (0.6, 0.85), "fountain": (3.0, 2.5),
    "cactus": (0.8, 1.6), "castle": (30.0, 24.0), "school": (25.0, 12.0), "hospital": (30.0, 18.0),
    "mountain": (800.0, 400.0), "snowman": (0.8, 1.6), "wheelbarrow": (1.4, 0.7), "lawn mower": (1.0, 0.9),
    "shopping cart": (0.9, 1.0), "wheelchair": (1.0, 0.95), "ladder": (0.5, 2.5), "mirror": (0.6, 0.9),
    "picture": (0.6, 0.45), "computer": (0.5, 0.45), "camel": (2.8, 2.1), "kangaroo": (1.2, 1.5),
    "penguin": (0.4, 0.7), "whale": (15.0, 4.0), "dolphin": (2.5, 0.8), "shark": (4.0, 1.2), "crab": (0.2, 0.1),
    "octopus": (0.6, 0.4), "snail": (0.06, 0.04), "donkey": (1.6, 1.3), "mushroom": (0.1, 0.1),
    "pear": (0.07, 0.1), "grapes": (0.12, 0.15), "strawberry": (0.03, 0.04), "watermelon": (0.3, 0.22),
    "bread": (0.3, 0.12), "ice cream": (0.07, 0.18), "teapot": (0.25, 0.18), "camera": (0.12, 0.08),
    "radio": (0.3, 0.18), "guitar": (0.38, 1.0), "broom": (0.3, 1.4),
    # clipart kinds whose learned size is the clipart world's (see SpatialPriors.size_m): used beside the above
    "tree": (5.0, 7.0), "pine tree": (3.5, 8.0), "apple tree": (4.0, 5.0), "dog": (0.8, 0.6), "cat": (0.45, 0.3),
    "bear": (1.8, 1.2), "hot dog": (0.2, 0.06), "pizza": (0.3, 0.2), "hamburger": (0.12, 0.08), "tent": (2.5, 1.3),
    "table": (1.6, 0.75), "ball": (0.22, 0.22), "duck": (0.4, 0.35), "owl": (0.25, 0.35),
    # labels added for the "Scene fidelity" issue (nouns of COCO captions that had no picture)
    "plate": (0.27, 0.11), "pole": (0.15, 3.0), "net": (3.0, 1.0), "pan": (0.45, 0.16), "bush": (1.5, 1.0),
    "flag": (0.6, 1.0), "shoe": (0.28, 0.12), "boot": (0.28, 0.3), "tower": (8.0, 20.0),
    "clock tower": (10.0, 40.0), "tray": (0.45, 0.14), "onion": (0.08, 0.08), "wave": (3.0, 2.0),
    "carriage": (3.5, 2.2), "pitcher": (0.15, 0.25), "counter": (2.0, 0.9), "paper": (0.21, 0.3),
    "newspaper": (0.3, 0.4), "curtain": (1.5, 2.2), "shower": (0.3, 0.4), "bridge": (30.0, 8.0),
    "hay bale": (1.5, 1.2), "cage": (0.5, 0.6), "egg": (0.045, 0.06), "celery": (0.1, 0.35),
    "toothpaste": (0.19, 0.08), "cabinet": (0.8, 1.2), "wagon": (1.0, 0.6), "church": (15.0, 20.0),
    "traffic cone": (0.35, 0.7), "sign": (0.8, 2.5), "street light": (1.5, 6.0), "leaf": (0.1, 0.1),
    "feather": (0.12, 0.2), "parrot": (0.35, 0.45), "flamingo": (0.6, 1.3), "peacock": (1.2, 1.2),
    "goose": (0.7, 0.8), "swan": (1.2, 1.0), "tennis ball": (0.067, 0.067), "rhinoceros": (3.5, 1.7),
    "hippopotamus": (4.0, 1.5), "leopard": (1.8, 0.7), "fire extinguisher": (0.3, 0.55), "bouquet": (0.3, 0.5),
    "cookie": (0.08, 0.08), "beer": (0.12, 0.16), "pancake": (0.18, 0.1), "mango": (0.1, 0.12),
    "chocolate": (0.08, 0.15), "spaghetti": (0.25, 0.2), "microphone": (0.2, 0.2), "toilet paper": (0.12, 0.11),
    "seal": (1.6, 1.0), "log": (0.35, 0.45), "helmet": (0.3, 0.25),
    "grasshopper": (0.06, 0.03), "tablet": (0.18, 0.25), "briefcase": (0.45, 0.35), "hotel": (20.0, 25.0),
    "pram": (1.0, 1.05), "license plate": (0.3, 0.15), "cutting board": (0.4, 0.17), "urinal": (0.4, 0.7),
    "rope": (0.4, 0.35), "salad": (0.25, 0.15), "ramp": (2.5, 1.5), "french fries": (0.1, 0.14),
    "fireplace": (1.5, 1.2), "olive": (0.025, 0.02), "doll": (0.15, 0.3), "hedge": (3.0, 1.5), "branch": (1.5, 0.6),
    "dock": (10.0, 2.5), "silo": (5.0, 15.0), "hurdle": (1.2, 1.0), "tunnel": (8.0, 7.0), "ticket": (0.15, 0.07),
    "coin": (0.025, 0.025), "gift": (0.3, 0.3), "pottery": (0.3, 0.4), "bus stop": (0.5, 2.5),
    "cheese": (0.12, 0.08), "meat": (0.2, 0.1), "pineapple": (0.15, 0.3),
    "printer": (0.45, 0.3), "ribbon": (0.15, 0.1), "money": (0.156, 0.066),
}  # fmt: skip

#: (width, height) in canvas heights for sky objects without clipart.
#: (Small fliers are drawn larger than life, as a picture shows them: a bird beside a boat stays a bird.)
SKY_SIZES: dict[str, tuple[float, float]] = {
    "bird": (0.13, 0.1), "moon": (0.15, 0.15), "star": (0.07, 0.07), "rainbow": (0.8, 0.4),
    "butterfly": (0.09, 0.075), "kite": (0.18, 0.22), "bee": (0.08, 0.065),
}  # fmt: skip

#: Size adjectives -> scale factor on both sides.
#: The share of the adult's size a young animal drawn with the adult's picture is drawn at
#: (:data:`app.language.lexicon.YOUNG_ANIMAL_WORDS`: a mare's foal, a duck's ducklings are smaller than she is).
YOUNG_SIZE = 0.55

SIZE_WORDS: dict[str, float] = {
    "tiny": 0.55, "little": 0.75, "small": 0.75, "miniature": 0.6, "mini": 0.6, "short": 0.85,
    "big": 1.3, "large": 1.3, "tall": 1.2, "huge": 1.6, "giant": 1.7, "enormous": 1.7, "massive": 1.6,
}  # fmt: skip


def label_kind(label: str) -> str | None:
    """The clipart kind a label uses, or None when the clipart has no such kind."""
    return LABEL_KIND.get(label.lower())


def label_group(label: str) -> str:
    """Group of a label for the prior back-off; unknown labels count as small objects."""
    lab = label.lower()
    if lab in LABEL_GROUP:
        return LABEL_GROUP[lab]
    kind = LABEL_KIND.get(lab)
    if kind is not None:
        for prefix, name in CLIPART_KINDS.items():
            if name == kind:
                return clipart_group(prefix)
    return "small"

#: Ground band per context, in canvas heights from the top: (top of the ground, ground line, bottom). Matches
#: the horizon of each context background of the embedded library (``data/library/backgrounds``: indoor and
#: road 150 / 210, city plaza 140 / 210, rural field about 138 / 210, sea shore: the sand below 178 / 210).
#: A ground object's foot stays inside the band; with no depth relation it stands near the ground line, which
#: sits in the upper part of the band: objects drawn as large as a photo shows them (:mod:`app.layout.sizing`)
#: then stand about as high as a photo's subjects do (NSR-1K's COCO boxes are centred 0.53 down the picture).
GROUND_BANDS: dict[str | None, tuple[float, float, float]] = {
    "indoor": (0.76, 0.84, 0.98), "road": (0.76, 0.84, 0.98), "city plaza": (0.72, 0.83, 0.98),
    "rural field": (0.72, 0.83, 0.98), "sea shore": (0.93, 0.96, 0.99), None: (0.74, 0.84, 0.98),
}  # fmt: skip
# (The sea shore's sea ends 0.845 down its background: a tree, a bench, a bus with its foot at the band's top 0.88 (the
# learned photo boxes pull a foot up to the top) stood on the strip of sand just under the water and read as in the
# sea; from 0.93 down, a band of sand shows between the waterline and the foot, and the thing stands on the beach.)
#: Objects that float on water: on the sea shore they stand in the sea band, not on the sand.
WATER_LABELS: frozenset[str] = frozenset(
    {"boat", "ship", "sailboat", "canoe", "kayak", "surfboard", "whale", "dolphin", "shark", "fish", "octopus"})
WATER_BAND: tuple[float, float, float] = (0.68, 0.78, 0.86)

#: Where things rest on a theme, as a fraction of its box height from the top: a table top, a seat half-way
#: down a sofa, a horse's back, a bicycle's saddle. Unlisted themes carry things on their top edge.
SUPPORT_DEPTH: dict[str, float] = {
    "table": 0.05, "dining table": 0.05, "desk": 0.05, "picnic table": 0.08, "bed": 0.4, "sofa": 0.45,
    "couch": 0.45, "chair": 0.45, "bench": 0.4, "horse": 0.2, "zebra": 0.2, "donkey": 0.2, "camel": 0.15,
    "elephant": 0.12, "cow": 0.18, "bicycle": 0.15, "motorcycle": 0.3, "scooter": 0.35, "car": 0.02,
    "boat": 0.3, "tractor": 0.2, "sandbox": 0.3, "swing": 0.6, "spring rider": 0.3,
    "tray": 0.4,  # the library's tray is drawn from above the front: its floor is the middle of the picture
}  # fmt: skip
#: Boards one stands on, drawn lying flat under the feet when something is on them ("a man on a surfboard"); their
#: first pictures stand upright, as a board is carried ("a surfer holding his board"), so the box would be tall.
FLAT_WHEN_STOOD_ON: frozenset[str] = frozenset({"surfboard", "snowboard", "skateboard", "skis"})
#: Themes a person rides astride ("a man riding a bicycle", "a man on a horse"): the rider's hips are at the
#: support line and the legs hang down over the theme.
RIDEABLE: frozenset[str] = frozenset(
    {"horse", "zebra", "donkey", "camel", "elephant", "bicycle", "motorcycle", "scooter", "spring rider"})
#: Seats a person sits on ("a man sitting on a bench"): the pictures show people standing, so a seated person
#: is drawn with the feet on the floor in front of the seat, overlapping it, rather than standing on the seat.
SEATS: frozenset[str] = frozenset({"chair", "sofa", "couch", "bench", "armchair", "stool"})
#: Things with room beneath them, as a share of their height: "a dog under the table" goes between the legs
#: (sized to fit there), it does not lift the table into the air. At most 0.75: "under" keeps the agent's top
#: below the theme's top quarter (app.layout.predicates).
ROOM_BENEATH: dict[str, float] = {
    "table": 0.7, "dining table": 0.7, "desk": 0.7, "picnic table": 0.7, "chair": 0.5, "bench": 0.5,
    "bed": 0.35, "tree": 0.6, "apple tree": 0.6, "pine tree": 0.5,
    "palm tree": 0.7, "bridge": 0.8, "counter": 0.6, "shelf": 0.3,
}  # fmt: skip
#: hanging_from: the highest a hanging thing's top may touch its support, as a share of the support's height from
#: its top (app.layout.predicates): the lower part of it, never its top (a lamp hangs from a beam's underside).
HANG_TOP_MIN = 0.3


#: Where the underside a thing hangs from is, as a share of the support's height from its top, where it is not the
#: top of the room beneath. A tree's: a branch inside the lower crown (the library's trees end their crowns at
#: about 0.6 of their height; a palm's fronds at the top). At the crown's rim (0.6) a monkey the size of a
#: monkey reached down to the horizon of the field and looked as if it walked there; from inside the crown it
#: hangs off the ground, drawn over the leaves.
HANG_LINE: dict[str, float] = {"tree": 0.45, "apple tree": 0.45, "pine tree": 0.75, "palm tree": 0.35}
#: What hangs from a person (a bag from the shoulder, keys from a belt) has its top at the chest: the highest the
#: predicate's lower part allows, drawn over the body.
PERSON_HANG_LINE = 0.4


#: hanging_from a tree: how far below its hang line a hanging thing's top may be (a share of the tree's height).
#: Below it the top would be at the crown's rim and the thing would reach down to the horizon, where a viewer
#: sees it standing in the field, not hanging.
HANG_SLACK = 0.05


def hang_lowest(label: str) -> float:
    """The lowest a thing hanging from ``label`` may have its top, as a share of the support's height from its top:
    a tree's hang line in its crown plus :data:`HANG_SLACK`; else the bottom (1: what hangs from a branch, a beam,
    a table may touch any of its lower part)."""
    key = label.lower()
    return HANG_LINE[key] + HANG_SLACK if key in HANG_LINE else 1.0


def hang_line(label: str) -> float:
    """Where a thing hanging from ``label`` touches it, as a share of its height from its top: a tree's crown
    (:data:`HANG_LINE`), the underside of what has room beneath (a table's top: 1 - ROOM_BENEATH), else the bottom
    edge (a branch, a beam, a shelf's underside)."""
    key = label.lower()
    if label_group(key) == "person":  # a bag hanging from a man's shoulder hangs at his side, not under his feet
        return PERSON_HANG_LINE
    return max(HANG_LINE.get(key, 1.0 - ROOM_BENEATH.get(key, 0.0)), HANG_TOP_MIN + 0.05)


#: How much of a thing held up over its holder rises over the holder's head, as a share of its height (the rest
#: reaches down towards the hand): an umbrella's canopy, its top third or so, clears the head
#: (:data:`OVERHEAD_CLEAR`); a balloon or a kite is all ball or sail with a short string, and floats wholly over it
#: ("two girls holding balloons" drew each balloon over its girl's face).
OVERHEAD_CLEAR = 0.4
OVERHEAD_RISE: dict[str, float] = {"balloon": 0.95, "balloons": 0.95, "kite": 0.95}


def overhead_rise(label: str) -> float:
    """The share of a held-up thing's height over its holder's head (:data:`OVERHEAD_RISE`, else
    :data:`OVERHEAD_CLEAR`)."""
    return OVERHEAD_RISE.get(label.lower(), OVERHEAD_CLEAR)


#: Things that hang on a wall: what is "under" one stands on the floor below it, and it hangs clear above that
#: thing (a dog under a clock, a bench under a window), not over its lower part as a table's top stands over what
#: is under it (visual audit, round 3: "a toaster under a mirror" was drawn over the mirror's lower half). Not a tv,
#: which stands on furniture as often as it hangs.
WALL_HUNG: frozenset[str] = frozenset(
    {"clock", "mirror", "painting", "picture", "poster", "window", "shelf", "calendar", "whiteboard", "blackboard",
     "dartboard", "picture frame"})


def hangs_on_wall(label: str) -> bool:
    """Does a thing of ``label`` hang on a wall (:data:`WALL_HUNG`)?"""
    return label.lower() in WALL_HUNG
