"""The word lists the parser reads descriptions with: labels, synonyms, property kinds, contexts.

Everything here is data, kept in one documented place so that a wrong reading is fixed by editing a
table, not the parser.

- :data:`MULTIWORD_LABELS`: object names of two or three words kept whole ("teddy bear").
- :data:`SYNONYMS`: surface lemma -> canonical label, one label per object kind ("couch" -> "sofa").
- :data:`PROPERTY_KINDS`: adjective -> kind (colour, size, age, mood); any other adjective is "other".
- :data:`CONTEXT_NOUNS`: nouns that name the setting of eq. 4.5 (section 4.4.2) rather than an object.
  A context noun is never an entity: "a dog in a room" draws a dog in the ``indoor`` context and makes no
  frame, while "the chair is in the box" is a relation because "box" is an object.
- :data:`BACKDROP_NOUNS`: the rest of the backdrop (sky, grass, water, floor ...): not drawn as an object and
  not a context; a relation to them is dropped ("a bird in the sky").
- :data:`NON_ENTITY_NOUNS`: abstract and part nouns (side, front, top, time, day ...) that never become
  entities; a relation skips over them to their "of" object ("under the back of a car" -> under car).
- :data:`GROUP_NOUNS`: quantity nouns ("a couple of", "a herd of") whose "of" object is the entity, with the
  number of entities they stand for.
"""

from __future__ import annotations

from collections.abc import Iterable


def _words(text: str) -> list[str]:
    return text.split()


#: Canonical multiword labels (COCO names and a few more). Matched on lower-case lemmas of the words,
#: the last word lemmatised ("teddy bears" -> "teddy bear").
MULTIWORD_LABELS: frozenset[str] = frozenset(
    {
        "teddy bear",
        "potted plant",
        # things whose last word names something else: a bus stop is no stop sign, flip flops are one pair
        "bus stop",
        "flip flops",
        "flip flop",
        "dining table",
        "fire hydrant",
        "traffic light",
        "stop sign",
        "cell phone",
        "mobile phone",
        "hot dog",
        "tennis racket",
        "baseball bat",
        "baseball glove",
        "parking meter",
        "sports ball",
        "wine glass",
        "hair drier",
        "hair dryer",
        "motor bike",
        "motor cycle",
        "coffee table",
        "christmas tree",
        "palm tree",
        "soccer ball",
        "beach ball",
        "tennis ball",
        "hot air balloon",
        "air plane",
        "work piece",
        "stuffed animal",
        "computer mouse",
        "computer keyboard",
        "laptop computer",
        "police car",
        "fire truck",
        "school bus",
        "ice cream",
        "sail boat",
        "picnic table",
        "arm chair",
        "rocking chair",
        "office chair",
        "night stand",
        "tv set",
        "television set",
        "trash can",
        "garbage can",
        "toilet paper",
        "toy car",
        "pizza slice",
        "water bottle",
        "wine bottle",
        "cutting board",
        "remote control",
        "sand box",
        "bath tub",
        "microwave oven",
        "stove top",
        "toilet bowl",
        "toilet seat",
        "alarm clock",
        "wall clock",
        "park bench",
        "cup cake",
    }
)

#: Surface form (lower-case lemma, or a multiword label) -> canonical label. One label per object kind.
SYNONYMS: dict[str, str] = {
    # furniture
    "couch": "sofa",
    "settee": "sofa",
    "loveseat": "sofa",
    "love seat": "sofa",
    "armchair": "chair",
    "arm chair": "chair",
    "rocking chair": "chair",
    "office chair": "chair",
    "stool": "chair",
    "nightstand": "night stand",
    "dinner table": "dining table",
    "kitchen table": "dining table",
    "picnic table": "table",
    "desk": "desk",
    # animals and people
    "puppy": "dog",
    "doggy": "dog",
    "doggie": "dog",
    "pup": "dog",
    "hound": "dog",
    "kitten": "cat",
    "kitty": "cat",
    "kitties": "cat",
    "cow": "cow",
    "calf": "cow",
    "cattle": "cow",
    "lamb": "sheep",
    "pony": "horse",
    "foal": "horse",
    "birdie": "bird",
    "lady": "woman",
    "women": "woman",
    "guy": "man",
    "gentleman": "man",
    "men": "man",
    "kid": "child",
    "children": "child",
    "toddler": "child",
    "people": "person",
    # people named by what they do: drawn as a person (the library draws people, not each role)
    **dict.fromkeys(_words(
        "player batter catcher rider cyclist bicyclist biker motorist driver pedestrian student teacher worker "
        "officer soldier tourist spectator customer passenger athlete runner jogger hiker skier snowboarder surfer "
        "skateboarder kiteboarder swimmer dancer chef cook vendor individual human adult teenager teen youngster "
        "traveler traveller shopper visitor umpire referee coach farmer"
    ), "person"),
    "tennis player": "person",
    "baseball player": "person",
    "police officer": "person",
    **dict.fromkeys(_words("policeman fireman businessman fisherman cowboy"), "man"),
    **dict.fromkeys(_words("policewoman businesswoman waitress"), "woman"),
    "flip flop": "flip flops",
    "flip-flops": "flip flops",
    "someone": "person",
    "somebody": "person",
    "anyone": "person",
    "anybody": "person",
    "everyone": "person",
    "everybody": "person",
    "stuffed animal": "teddy bear",
    "teddy": "teddy bear",
    # vehicles
    "aeroplane": "airplane",
    "plane": "airplane",
    "jet": "airplane",
    "airliner": "airplane",
    "air plane": "airplane",
    "motorbike": "motorcycle",
    "motor bike": "motorcycle",
    "motor cycle": "motorcycle",
    # (taxi, police car, scooter and ship have pictures of their own: drawn as themselves, not as a car or boat)
    "bike": "bicycle",
    "cycle": "bicycle",
    "automobile": "car",
    "cab": "taxi",
    "taxicab": "taxi",
    "toy car": "car",
    "sail boat": "boat",
    "sailboat": "boat",
    "fire truck": "truck",
    "lorry": "truck",
    "school bus": "bus",
    # electronics
    "television": "tv",
    "television set": "tv",
    "tv set": "tv",
    "monitor": "tv",
    "computer mouse": "mouse",
    "computer keyboard": "keyboard",
    "laptop computer": "laptop",
    "notebook computer": "laptop",
    "mobile phone": "cell phone",
    "cellphone": "cell phone",
    "phone": "cell phone",
    "smartphone": "cell phone",
    "remote control": "remote",
    "hair dryer": "hair drier",
    "microwave oven": "microwave",
    "alarm clock": "clock",
    "wall clock": "clock",
    # kitchen and food
    "fridge": "refrigerator",
    "freezer": "refrigerator",
    "stove": "oven",
    "stove top": "oven",
    "stovetop": "oven",
    "toilet bowl": "toilet",
    "toilet seat": "toilet",
    "teaspoon": "spoon",
    "tablespoon": "spoon",
    "booklet": "book",
    "cookbook": "book",
    "notebook": "book",
    "novel": "book",
    "scissor": "scissors",
    "park bench": "bench",
    "bulldog": "dog",
    "poodle": "dog",
    "terrier": "dog",
    "labrador": "dog",
    "retriever": "dog",
    "sheepdog": "dog",
    "dalmatian": "dog",
    "pitbull": "dog",
    "chihuahua": "dog",
    "tomcat": "cat",
    "kitty cat": "cat",
    "cupcake": "cake",
    "cup cake": "cake",
    "pastry": "cake",
    "mug": "cup",
    "glass": "wine glass",
    "doughnut": "donut",
    "hotdog": "hot dog",
    "pizza slice": "pizza",
    "water bottle": "bottle",
    "wine bottle": "bottle",
    "trash can": "bin",
    "garbage can": "bin",
    # plants and toys
    "houseplant": "potted plant",
    "plant": "potted plant",
    "flower pot": "potted plant",
    "palm tree": "tree",
    "christmas tree": "tree",
    "soccer ball": "ball",
    "beach ball": "ball",
    "tennis ball": "ball",
    "sports ball": "ball",
    "football": "ball",
    "balloon": "balloon",
    "hot air balloon": "balloon",
    "sand box": "sandbox",
    "bath tub": "bathtub",
    "tub": "bathtub",
    # the castle of section 2.5.2.2: parts, pieces and blocks are workpieces
    "work piece": "workpiece",
    "part": "workpiece",
    "block": "workpiece",
}

#: Irregular or mis-lemmatised plurals (the small spaCy model keeps some plurals as they are).
PLURALS: dict[str, str] = {
    "people": "person",
    "men": "man",
    "women": "woman",
    "children": "child",
    "mice": "mouse",
    "geese": "goose",
    "teeth": "tooth",
    "feet": "foot",
    "sheep": "sheep",
    "fish": "fish",
    "deer": "deer",
    "knives": "knife",
    "leaves": "leaf",
    "shelves": "shelf",
    "buses": "bus",
    "boxes": "box",
    "benches": "bench",
    "sandwiches": "sandwich",
    "couches": "couch",
    "dishes": "dish",
    "glasses": "glasses",
    "scissors": "scissors",
    "kitties": "kitty",
    "puppies": "puppy",
    "skis": "skis",
    "broccoli": "broccoli",
    "flip flops": "flip flops",
    # plural-only nouns: one thing
    "clothes": "clothes",
    "shorts": "shorts",
    "pants": "pants",
    "jeans": "jeans",
    "trousers": "trousers",
    "electronics": "electronics",
    "sprinkles": "sprinkles",
}

_COLOURS = (
    "red white black blue green yellow orange purple pink brown grey gray silver gold golden beige tan "
    "violet maroon navy turquoise teal cyan magenta crimson scarlet ivory cream khaki olive lime "
    "colorful colourful multicolored multicoloured striped spotted dark light pale bright"
)
_SIZES = (
    "big large small little tiny huge giant enormous massive long short tall high low wide narrow thin fat "
    "thick miniature mini medium"
)
_AGES = "old young new baby elderly ancient aged antique modern vintage adult"
_MOODS = (
    "lovely cute happy sad angry beautiful pretty ugly friendly scary funny lonely sleepy smiling "
    "playful grumpy adorable cheerful nice fluffy furry shaggy scared excited curious lazy calm"
)

#: Adjective -> property kind. Any other adjective the user gives an object is of kind "other".
PROPERTY_KINDS: dict[str, str] = {
    **{w: "colour" for w in _COLOURS.split()},
    **{w: "size" for w in _SIZES.split()},
    **{w: "age" for w in _AGES.split()},
    **{w: "mood" for w in _MOODS.split()},
}

#: Context noun (lemma or multiword) -> one of :data:`app.language.model.CONTEXTS`.
CONTEXT_NOUNS: dict[str, str] = {
    **dict.fromkeys(
        _words("room bedroom kitchen bathroom office hallway hall classroom restaurant indoors apartment lounge"),
        "indoor",
    ),
    "living room": "indoor",
    "dining room": "indoor",
    **dict.fromkeys(_words("beach shore seashore seaside coast ocean sea"), "sea shore"),
    "sea shore": "sea shore",
    **dict.fromkeys(_words("road street highway avenue roadway intersection crosswalk sidewalk"), "road"),
    **dict.fromkeys(_words("field farm meadow pasture countryside farmland prairie grassland garden backyard orchard "
                           "park lawn yard"), "rural field"),
    **dict.fromkeys(_words("square plaza piazza downtown"), "city plaza"),
    "city square": "city plaza",
    "town square": "city plaza",
    "city plaza": "city plaza",
}

#: Backdrop nouns: not drawn as objects, not a context. A relation to them is dropped.
BACKDROP_NOUNS: frozenset[str] = frozenset(
    _words(
        "sky air water snow grass ground floor sand dirt mud distance background foreground wall ceiling "
        "scene weather outdoors outside world sunlight sunshine shadow rain fog mist surface lawn yard "
        "city town park lake river pond stream slope court track curb"
    )
)

#: Abstract and part nouns that never become entities.
NON_ENTITY_NOUNS: frozenset[str] = frozenset(
    _words(
        "side front back rear top bottom left right middle center centre edge corner end tip half time day "
        "night morning evening afternoon moment year week winter summer spring autumn fall way lot kind type "
        "sort number thing something anything nothing everything view "
        "shot closeup close-up look sight color colour size shape direction area place spot "
        "position location one ones other others each all both life fun work job game trip rest while "
        "bit inside outside interior exterior hand attention angle line row set pile stack piece "
        "slice close shade minute hour second upside inch foot feet meter metre mile yard "
        # the picture itself, or a state, not a thing in it: "two buses in the photo", "a cup on display"
        "photo photograph picture image pic snapshot display custom annoyance trick"
    )
)

#: Containers: in "a cup of coffee", "a bowl of fruit salad", "a basket of apples" the container is the thing drawn.
CONTAINER_NOUNS: frozenset[str] = frozenset(
    _words("cup mug glass glasses bowl plate bottle jar basket box bag tray pot vase bucket carton can pitcher "
           "kettle teapot dish pan crate")
)
#: What a container holds that is drawn with it, not as an object of its own ("a cup of coffee": one cup).
CONTENT_NOUNS: frozenset[str] = frozenset(
    _words("coffee tea water wine beer milk juice soda lemonade soup salad cereal rice pasta noodle fruit food "
           "cream sugar flour popcorn candy sauce oil ice liquid drink broth stew oatmeal yogurt sand dirt flower "
           "flowers")
)
#: Drinks: "two glasses of wine" are wine glasses, not spectacles.
DRINK_NOUNS: frozenset[str] = frozenset(_words("wine water beer milk juice soda lemonade champagne drink liquid"))

#: Clothes a person wears are drawn with the person, not as objects of their own ("a man wearing a red shirt",
#: "a woman in a blue dress"); worn things drawn on their own stay (COCO's tie, backpack, handbag; hat, glasses).
WORN_NOUNS: frozenset[str] = frozenset(
    _words("shirt t-shirt tshirt blouse sweater jumper hoodie jacket coat suit uniform dress skirt gown shorts pants "
           "trousers jeans shoe sneaker boot sock glove scarf cap helmet outfit costume clothes clothing apron vest "
           "jersey wetsuit bikini swimsuit")
)
WEAR_VERBS: frozenset[str] = frozenset(_words("wear dress clothe sport don"))

#: Verbs whose location phrase says where their object goes ("she put the cup on the table").
PLACEMENT_VERBS: frozenset[str] = frozenset(
    _words("put place set lay hang leave position stand rest park stack pile prop lean mount")
)

#: Indefinite pronouns that name a person to draw: "someone is sitting on a bench".
PERSON_PRONOUNS: frozenset[str] = frozenset({"someone", "somebody", "anyone", "anybody", "everyone", "everybody"})

#: Part nouns: "the hood of a car" and "a toilet seat" name the whole object (the car, the toilet).
PART_NOUNS: frozenset[str] = frozenset(
    _words(
        "seat hood roof mirror cushion tail tire tyre wheel bumper pipe frame lid handle screen door arm leg "
        "head paw face nose ear eye back edge trunk keyboard bowl top window windshield shelf drawer counter "
        "rim base surface branch leaf"
    )
)

#: Parts of a body: never objects of their own ("a bird with red eyes"), but "a monkey head" is a monkey.
BODY_PARTS: frozenset[str] = frozenset(
    _words("head face eye ear nose mouth tooth teeth hair beard hand finger foot feet leg arm paw tail wing beak")
)

#: Nouns ending in -ing that name objects (other -ing words after an adjective or noun are participles).
ING_NOUNS: frozenset[str] = frozenset(
    _words(
        "building painting ceiling clothing wedding railing awning earring duckling sapling seedling topping "
        "pudding dumpling stuffing icing frosting bedding bunting ring swing string king wing sling"
    )
)

#: Quantity nouns before "of" -> how many entities the "of" object stands for.
GROUP_NOUNS: dict[str, int] = {
    "couple": 2,
    "pair": 2,
    "few": 3,
    "group": 3,
    "bunch": 3,
    "herd": 3,
    "flock": 3,
    "team": 3,
    "family": 3,
    "crowd": 4,
    "lot": 3,
    "lots": 3,
    "number": 3,
    "quantity": 3,
    "row": 3,
    "line": 3,
    "pile": 3,
    "stack": 3,
    "set": 2,
    "variety": 3,
    "assortment": 3,
    "selection": 3,
    "collection": 3,
    "array": 3,
    "handful": 3,
    # "dozens / hundreds of birds": that many, capped where the description's counts are solved (counts.py)
    "dozen": 12,
    "score": 20,
    "hundred": 100,
    "thousand": 1000,
    "million": 1_000_000,
    "plenty": 3,
    "mixture": 1,
    "portion": 1,
    "amount": 1,
    "piece": 1,
    "slice": 1,
    "kind": 1,
    "type": 1,
    "sort": 1,
    "picture": 1,
    "photo": 1,
    "photograph": 1,
    "image": 1,
    "view": 1,
    "close-up": 1,
    "closeup": 1,
}

NUMBER_WORDS: dict[str, int] = {
    "one": 1,
    "two": 2,
    "three": 3,
    "four": 4,
    "five": 5,
    "six": 6,
    "seven": 7,
    "eight": 8,
    "nine": 9,
    "ten": 10,
    "eleven": 11,
    "twelve": 12,
    # larger numbers are read so that "twenty birds" is refused as too many, not drawn as a plural's two
    "thirteen": 13,
    "fourteen": 14,
    "fifteen": 15,
    "sixteen": 16,
    "seventeen": 17,
    "eighteen": 18,
    "nineteen": 19,
    "twenty": 20,
    "thirty": 30,
    "forty": 40,
    "fifty": 50,
    "sixty": 60,
    "seventy": 70,
    "eighty": 80,
    "ninety": 90,
    "hundred": 100,
    "thousand": 1000,
    "both": 2,
    "several": 3,
    "some": 2,
    "many": 4,
    "multiple": 3,
    "various": 3,
}

#: Entities one description may hold for a single mention ("twelve dogs" is the most).
MAX_COUNT = 12

#: Labels for people: what "he" / "she" / "they" (persons) may refer to.
MALE_LABELS: frozenset[str] = frozenset({"man", "boy", "father", "king", "prince", "grandfather", "son"})
FEMALE_LABELS: frozenset[str] = frozenset({"woman", "girl", "mother", "queen", "princess", "grandmother", "daughter"})
PERSON_LABELS: frozenset[str] = (
    MALE_LABELS
    | FEMALE_LABELS
    | frozenset(
        {"person", "child", "baby", "player", "skier", "surfer", "skateboarder", "people", "kid", "chef", "rider"}
    )
)

#: Words the tagger may call something else but which name an object when they head a phrase.
KNOWN_LABELS: frozenset[str] = frozenset(
    _words(
        "person bicycle car motorcycle airplane bus train truck boat bench bird cat dog horse sheep cow "
        "elephant bear zebra giraffe backpack umbrella handbag tie suitcase frisbee skis snowboard kite "
        "skateboard surfboard bottle cup fork knife spoon bowl banana apple sandwich orange broccoli carrot "
        "pizza donut cake chair sofa bed toilet tv laptop mouse remote keyboard microwave oven toaster sink "
        "refrigerator book clock vase scissors toothbrush workpiece table desk box lamp ball tree sun moon "
        "cloud house man woman boy girl child owl duck rocket snake hat glasses sandbox swing slide"
    )
)


def canonical_label(surface: str) -> str:
    """The canonical label for a lemmatised surface form ("couch" -> "sofa", "teddy" -> "teddy bear")."""
    s = " ".join(surface.lower().split())
    s = PLURALS.get(s, s)
    return SYNONYMS.get(s, s)


def property_kind(adjective: str) -> str:
    """The property kind of an adjective: colour, size, age, mood or other."""
    return PROPERTY_KINDS.get(adjective.lower(), "other")


def properties_by_kind(properties: Iterable[str]) -> dict[str, tuple[str, ...]]:
    """Adjectives grouped by :func:`property_kind`, in their order (an :class:`Entity`'s ``property_kinds``)."""
    kinds: dict[str, list[str]] = {}
    for p in properties:
        kinds.setdefault(property_kind(p), []).append(p)
    return {kind: tuple(words) for kind, words in kinds.items()}
