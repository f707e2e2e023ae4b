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
  number of entities they stand for; :data:`PEOPLE_GROUPS`: the ones that, with no "of", are people ("a couple").
- Words read but not drawn, each kind with the reason the fidelity report gives (:data:`NOT_DRAWN_WHY`):
  :data:`PICTURE_NOUNS` (the picture itself), :data:`ABSTRACT_NOUNS` (no thing at all), :data:`GENERIC_NOUNS`
  (a class of things, not one: "food", "vehicle"; the kinds each covers, so "the vehicle" can name a car said
  before), :data:`PLACE_NOUNS` (a place, not an object in it), :data:`BUILDING_PARTS`, :data:`PATTERN_NOUNS`
  (marks on a thing), :data:`MATERIAL_NOUNS` (what a thing is made of: a property where it modifies a noun,
  "a plastic cup"), body parts and worn clothes.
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
        # a dirt bike is a motorcycle for rough ground, not the bicycle its last word names
        "dirt bike",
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
        # the library's own two-word labels, so their last word is not read alone ("machine", "mower")
        "washing machine",
        "lawn mower",
        "fire engine",
        "shopping cart",
        "apple tree",
    }
)

#: Surface form (lower-case lemma, or a multiword label) -> canonical label. One label per object kind.
#: Words for an animal's sex or role, drawn as the animal. They also end longer words ("kitchen", "program",
#: "nightmare"), so a closed compound is never read by one of them (:func:`app.language.mentions.split_compound`).
_SEX_WORDS: dict[str, tuple[str, ...]] = {
    "horse": ("mare", "stallion"), "sheep": ("ewe", "ram"), "cow": ("bull", "ox"), "chicken": ("hen", "rooster"),
    "deer": ("doe", "stag"),
}
ANIMAL_SEX_WORDS: frozenset[str] = frozenset(w for ws in _SEX_WORDS.values() for w in ws) | {
    "colt", "chick", "fawn", "joey", "piglet", "duckling"}

SYNONYMS: dict[str, str] = {
    # the cars of a train are the train (the library's "car" is a motor car); a street car is a tram
    **dict.fromkeys(("boxcar", "railcar", "flatcar", "train car", "railroad car", "railway car", "rail car",
                     "freight car", "passenger car", "tank car", "box car"), "train"),
    **dict.fromkeys(("streetcar", "street car", "trolley car", "cable car"), "tram"),
    "lamppost": "street light",
    **dict.fromkeys(("traffic signal", "stop light", "stoplight", "traffic signal light"), "traffic light"),
    "signage": "sign",  # signs, as a mass noun
    # ice cream served in its dish or on its cone is the library's ice cream ("an ice cream sundae": one thing)
    **dict.fromkeys(("sundae", "icecream", "ice cream cone"), "ice cream"),
    "aircraft": "airplane",
    "lamp post": "street light",
    "street lamp": "street light",
    # furniture
    "couch": "sofa",
    "settee": "sofa",
    "loveseat": "sofa",
    "love seat": "sofa",
    "armchair": "chair",
    "recliner": "chair",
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
    "colt": "horse",
    # an animal's sex or role is the animal, sized as it (the library draws them so too)
    **{w: a for a, ws in _SEX_WORDS.items() for w in ws},
    # the young of animals drawn with the adult's picture (the layout draws them smaller: app.layout.kinds)
    "duckling": "duck",
    "chick": "chicken",
    "piglet": "pig",
    "fawn": "deer",
    "joey": "kangaroo",
    "birdie": "bird",
    # kinds of bird drawn as a bird, as breeds are drawn as a dog
    **dict.fromkeys(_words("goose pigeon dove seagull gull parrot flamingo peacock swan crow raven sparrow pelican "
                           "heron stork finch robin hawk eagle falcon parakeet"), "bird"),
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
        # more roles: what a person is or does, never a picture of its own
        " jockey knight dweller employee staffer onlooker bystander friend goalie goalkeeper trainer performer"
        " musician guitarist artist photographer clown pilot sailor captain doctor nurse surgeon baker butcher"
        " mechanic guard lifeguard resident guest owner member folk contestant competitor participant"
        # (a cop is a police officer: the library's text search would find the "cop car")
        " cop"
        " rancher herder shepherd cowhand zookeeper handler groomer batsman"
        " astronaut firefighter scientist gardener painter carpenter plumber janitor librarian cashier mayor tailor"
        " parent grandparent cousin sibling neighbour neighbor stranger pirate ninja robber thief hunter boxer"
        " wrestler golfer gymnast magician juggler acrobat explorer detective judge lawyer professor singer drummer"
        " pianist violinist camper climber diver sculptor writer commuter passerby villager prisoner patient"
    ), "person"),
    "tennis player": "person",
    "baseball player": "person",
    "police officer": "person",
    **dict.fromkeys(_words("policeman fireman businessman fisherman cowboy gunman groom bridegroom repairman "
                           "mailman postman salesman"
                           # kin and titles: a man of a relation to someone, drawn as a man
                           " grandfather grandpa granddad grandad uncle brother nephew king prince monk priest waiter"
                           " actor wizard lumberjack"), "man"),
    **dict.fromkeys(_words("policewoman businesswoman waitress bride cowgirl saleswoman"
                           " grandmother grandma granny nana aunt auntie sister niece queen princess nun actress"
                           " witch ballerina"),
                    "woman"),
    "flip flop": "flip flops",
    "flip-flops": "flip flops",
    "someone": "person",
    "somebody": "person",
    "male": "man",
    "female": "woman",
    "anyone": "person",
    "anybody": "person",
    "everyone": "person",
    "everybody": "person",
    "stuffed animal": "teddy bear",
    # a soft toy is drawn as the soft toy the library has ("toy" alone is any toy)
    **dict.fromkeys(("soft toy", "stuffed toy", "plush toy", "cuddly toy", "plushie"), "teddy bear"),
    # what COCO files a thing under: "a flying disc" is a frisbee, luggage is suitcases, a potty a (small) toilet;
    # "on horseback" is on a horse
    "flying disc": "frisbee",
    "racquet": "tennis racket",
    "racket": "tennis racket",
    "tennis racquet": "tennis racket",
    "pizza pie": "pizza",
    "flying disk": "frisbee",
    "luggage": "suitcase",
    "baggage": "suitcase",
    "potty": "toilet",
    "horseback": "horse",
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
    "dirt bike": "motorcycle",
    "dirtbike": "motorcycle",
    # (taxi, police car, scooter and ship have pictures of their own: drawn as themselves, not as a car or boat)
    "bike": "bicycle",
    "cycle": "bicycle",
    "automobile": "car",
    "cab": "taxi",
    "taxicab": "taxi",
    "toy car": "car",
    "sail boat": "boat",
    "sailboat": "boat",
    **dict.fromkeys(_words("kayak canoe yacht raft rowboat"), "boat"),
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
    "iphone": "cell phone",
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
    "gallon": "bottle",  # "a gallon of milk": the jug it comes in
    "wine bottle": "bottle",
    "trash can": "bin",
    "garbage can": "bin",
    # plants and toys
    "houseplant": "potted plant",
    "plant": "potted plant",
    "flower pot": "potted plant",
    "bouquet": "flower",
    "floral arrangement": "flower",
    "flower arrangement": "flower",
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
    "woods": "woods",  # a forest, a place ("walking through the woods"), not the material wood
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
    "sunglasses": "sunglasses",
    "goggles": "goggles",
    "scissors": "scissors",
    "kitties": "kitty",
    "puppies": "puppy",
    "skis": "skis",
    "broccoli": "broccoli",
    "spaghetti": "spaghetti",  # a mass, though tagged a plural: "a plate of spaghetti" is one helping
    "flip flops": "flip flops",
    # singulars ending in -s that the small model cuts ("lens" -> "len")
    "lens": "lens",
    "lenses": "lens",
    "canvas": "canvas",
    "gas": "gas",
    "bus": "bus",
    "cactus": "cactus",
    "cacti": "cactus",
    "octopus": "octopus",
    "walrus": "walrus",
    "series": "series",
    "species": "species",
    "news": "news",
    "goods": "goods",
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
    "colorful colourful multicolored multicoloured striped spotted plaid checkered tartan floral dark light pale bright"
)
#: The colours that are hues, not lightness: "a green house" is a house painted green, "a light house" a lighthouse.
HUE_WORDS: frozenset[str] = frozenset(_COLOURS.split()) - {"light", "dark", "pale", "bright"}
_SIZES = (
    "big large small little tiny huge giant enormous massive long short tall high low wide narrow thin fat "
    "thick miniature mini medium"
)
_AGES = "old young new baby elderly ancient aged antique modern vintage adult"
_MOODS = (
    "lovely cute happy sad angry beautiful pretty ugly friendly scary funny lonely sleepy smiling "
    "playful grumpy adorable cheerful nice fluffy furry shaggy scared excited curious lazy calm"
)

#: How a thing or a place looks by what covers or surrounds it (the tagger takes some for nouns: "a grassy area").
_LOOKS = (
    "grassy sandy rocky snowy muddy dusty leafy sunny cloudy rainy foggy windy wintery wintry stormy icy blurry "
    "shady hazy misty wooded fenced"
)

#: Adjective -> property kind. Any other adjective the user gives an object is of kind "other".
PROPERTY_KINDS: dict[str, str] = {
    **{w: "colour" for w in _COLOURS.split()},
    **{w: "size" for w in _SIZES.split()},
    **{w: "age" for w in _AGES.split()},
    **{w: "mood" for w in _MOODS.split()},
    **{w: "look" for w in _LOOKS.split()},
}

#: Context noun (lemma or multiword) -> one of :data:`app.language.model.CONTEXTS`.
CONTEXT_NOUNS: dict[str, str] = {
    **dict.fromkeys(
        _words("room bedroom kitchen bathroom restroom washroom lavatory office hallway hall classroom restaurant "
               "indoors apartment lounge mall"),
        "indoor",
    ),
    "living room": "indoor",
    "living space": "indoor",
    "living area": "indoor",
    "dining room": "indoor",
    **dict.fromkeys(_words("beach shore seashore seaside coast ocean sea"), "sea shore"),
    "sea shore": "sea shore",
    **dict.fromkeys(_words("road street highway avenue roadway intersection crosswalk sidewalk freeway motorway lane "
                           "driveway runway tarmac pavement"), "road"),
    **dict.fromkeys(_words("field farm meadow pasture countryside farmland prairie grassland garden backyard orchard "
                           "park lawn yard playground schoolyard"), "rural field"),
    # open ground with no backdrop of its own is drawn on the field's grass, water on the shore's: "a dog in the
    # woods" or "geese in a pond" had been set indoors by the objects' prior (not "hill", "mountain", "pier" or
    # "dock": the library draws them, and "birds above a mountain" shows one)
    **dict.fromkeys(_words("forest woods woodland jungle hillside valley zoo savanna savannah ranch "
                           "vineyard campsite campground wilderness wild"), "rural field"),  # ("in the wild")
    **dict.fromkeys(("tennis court", "baseball field", "ball field", "soccer field", "football field", "golf course",
                     "ski slope", "grass"), "rural field"),
    **dict.fromkeys(_words("lake river pond lagoon bay harbor harbour marina waterfront"), "sea shore"),
    **dict.fromkeys(("skate park", "basketball court"), "city plaza"),
    # "a man on a bench in the city", "walking in town": the town's streets and squares (its buildings are drawn
    # where the text names them)
    **dict.fromkeys(_words("square plaza piazza downtown city town marketplace"), "city plaza"),
    "city square": "city plaza",
    "parking lot": "road",
    "parking space": "road",
    "parking spot": "road",
    "parking": "road",  # "a van in the parking": the parking lot
    "parking area": "road",
    "parking garage": "road",
    "car park": "road",
    "town square": "city plaza",
    "city plaza": "city plaza",
}

#: Setting words that name the setting only as a place a thing is at ("a girl lying in the grass", "a dog on the
#: grass"); as what is eaten or done with ("zebras eating grass") they are the backdrop's.
SETTING_ONLY_AS_PLACE: frozenset[str] = frozenset({"grass"})

#: Rooms by the objects that make them recognisable, drawn when a description names the room and nothing in it
#: ("The bathroom has been cleaned and is ready to use": a toilet and a sink, as an illustrator would draw it).
SETTING_OBJECTS: dict[str, tuple[str, ...]] = {
    "bathroom": ("toilet", "sink"),
    "restroom": ("toilet", "sink"),
    "washroom": ("toilet", "sink"),
    "lavatory": ("toilet", "sink"),
    "kitchen": ("refrigerator", "oven", "sink"),
    "bedroom": ("bed", "lamp"),
    "living room": ("sofa", "tv"),
    "living space": ("sofa", "tv"),
    "living area": ("sofa", "tv"),
    "lounge": ("sofa", "tv"),
    "dining room": ("dining table", "chair"),
    "office": ("desk", "chair", "laptop"),
    "classroom": ("desk", "chair"),
    "restaurant": ("dining table", "chair"),
}

#: Backdrop nouns: not drawn as objects, not a context. A relation to them is dropped.
BACKDROP_NOUNS: frozenset[str] = frozenset(
    _words(
        "sky air water snow grass ground floor sand dirt mud distance background foreground wall ceiling "
        "scene weather outdoors outside world sunlight sunshine shadow rain fog mist surface lawn yard "
        "city town park lake river pond stream slope court track curb wild wilderness nature dark darkness "
        "cement concrete asphalt gravel path walkway trail wave surf cliff peak mound incline ledge shoreline puddle "
        "land dust hillside valley canyon dune pool carpet carpeting flooring median"
    )
) | {"home plate"}  # a mark of a ball field: where a batter stands, not a plate to draw

#: Backdrop nouns only some contexts' backdrops draw (``data/library/backgrounds``): a wall or a floor only the
#: room's, sand and waves only the shore's, a curb only the road's. Named in a scene of another context ("a
#: zebra near a stone wall" on the field) the word is reported not drawn, not lost.
BACKDROP_DRAWN_IN: dict[str, frozenset[str]] = {
    **dict.fromkeys(_words("wall walls floor floors flooring ceiling carpet carpeting"), frozenset({"indoor"})),
    **dict.fromkeys(_words("sand dune dunes wave waves surf shoreline"), frozenset({"sea shore"})),
    **dict.fromkeys(_words("curb median"), frozenset({"road"})),
}

#: The setting a backdrop noun shows when the description names no object that can be drawn ("there is nothing
#: but sand": the shore's backdrop, "a bare stone wall": the room's; see :data:`BACKDROP_DRAWN_IN`); None: out of
#: doors, whichever outdoor setting ("the sky", "a dusty trail"). A backdrop noun not here names no setting a
#: backdrop draws ("the background", "nothing but darkness", "the weather"): with no object, nothing is drawn.
SETTING_OF_BACKDROP: dict[str, str | None] = {
    **{word: next(iter(where)) for word, where in BACKDROP_DRAWN_IN.items() if len(where) == 1},
    # only the shore's backdrop draws water, only the field's grass
    **dict.fromkeys(_words("water stream lake river pond puddle"), "sea shore"),
    **dict.fromkeys(_words("grass lawn yard park dirt mud land hillside valley"), "rural field"),
    "asphalt": "road",
    **dict.fromkeys(_words("city town"), "city plaza"),
    **dict.fromkeys(_words("sky air ground sunlight sunshine rain fog mist snow cement concrete gravel path walkway "
                           "trail slope track cliff peak mound incline ledge canyon dust outdoors outside"), None),
}

#: The picture itself, not a thing in it: "two buses in the photo", "a snapshot of a boat".
PICTURE_NOUNS: frozenset[str] = frozenset(_words("photo photograph picture image pic snapshot"))

#: Abstract and part nouns that never become entities.
NON_ENTITY_NOUNS: frozenset[str] = frozenset(
    _words(
        "side front back rear top bottom left right middle center centre edge corner end tip half time day "
        "night morning evening afternoon moment year week winter summer spring autumn fall way lot kind type "
        # a time of day, like the night: "a beach at sunset" is the beach
        "sunset sunrise twilight daybreak nightfall daytime nighttime "
        "sort number quantity amount same thing something anything nothing everything view "
        "shot closeup close-up look sight color colour size shape form guise likeness direction area place spot "
        "position location one ones other others each all both life fun work job game trip rest while "
        "bit inside outside interior exterior hand attention angle line row set pile stack piece body north south "
        "east west "
        "slice close shade minute hour second upside inch foot feet meter metre mile yard "
        # a state, not a thing: "a cup on display"
        "display custom annoyance trick"
    )
) | PICTURE_NOUNS

#: Nouns that name no thing at all (a quality, an event, an activity, a measure, a piece of language): never
#: drawn, never the theme of a relation ("a hill in different languages"). Nouns made from verbs and adjectives
#: ("the softening of", "brightness") are caught by their form (:func:`abstract_by_form`), not listed.
ABSTRACT_NOUNS: frozenset[str] = frozenset(
    _words(
        "language technology palette neutral design intent intention construction section space ascent "
        "descent motion "
        "point series action sale price contrast event date dusk dawn video font errand travel process style theme "
        "idea concept information message activity sport match race meeting celebration ceremony parade festival "
        "performance competition tournament lesson practice exercise training attempt effort purpose reason "
        "condition situation state mood atmosphere setting scenery combination detail level distance speed height "
        "width length weight temperature darkness lighting noise music smell taste fashion culture history "
        "business service help care use trouble glimpse holiday christmas halloween easter thanksgiving strain bend "
        # what is competed for, kept or lost ("competing for control of the ball", "keeps his balance")
        "control possession balance victory chance access permission"
    )
)

#: Containers: in "a cup of coffee", "a bowl of fruit salad", "a basket of apples" the container is the thing drawn.
CONTAINER_NOUNS: frozenset[str] = frozenset(
    _words("cup mug glass glasses bowl plate bottle jar basket box bag tray pot vase bucket carton can pitcher gallon "
           "kettle teapot dish pan crate cart wagon wheelbarrow trolley")
)
#: What a container holds that is drawn with it, not as an object of its own ("a cup of coffee": one cup).
CONTENT_NOUNS: frozenset[str] = frozenset(
    _words("coffee tea water wine beer milk juice soda lemonade soup salad cereal rice pasta noodle fruit food "
           "cream sugar flour popcorn candy sauce oil ice liquid drink broth stew oatmeal yogurt sand dirt flower "
           "flowers")
)
#: Words between a container and its contents that say it holds them, as "of" does: "a bowl filled with soup",
#: "a cup full of coffee", "a mug holding hot tea" are one bowl, one cup, one mug.
FILLED_WORDS: frozenset[str] = frozenset(_words("of with full filled holding holds hold containing contains"))
#: Holders whose held thing lies on them, not in them: "a plate holding a donut", "a tray carrying cups".
SURFACE_HOLDERS: frozenset[str] = frozenset(_words("plate tray dish platter board table desk shelf counter stand"))

#: Words for a thing packed in a container, before what it holds: "a bottled drink" is a bottle, "a canned soda" a
#: can, as "a bottle of soda" is.
PACKED_IN: dict[str, str] = {"bottled": "bottle", "canned": "can", "boxed": "box", "jarred": "jar", "bagged": "bag"}

#: Drinks: "two glasses of wine" are wine glasses, not spectacles.
DRINK_NOUNS: frozenset[str] = frozenset(_words("wine water beer milk juice soda lemonade champagne drink liquid"))

#: Clothes a person wears are drawn with the person, not as objects of their own ("a man wearing a red shirt",
#: "a woman in a blue dress"); worn things drawn on their own stay (COCO's tie, backpack, handbag; hat, glasses).
WORN_NOUNS: frozenset[str] = frozenset(
    _words("shirt t-shirt tshirt blouse sweater jumper hoodie jacket coat suit uniform dress skirt gown shorts pants "
           "trousers jeans shoe sneaker boot sandal slipper sock glove scarf outfit costume clothes clothing apron "
           "vest jersey wetsuit bikini swimsuit attire pajama pyjama robe tuxedo sweatshirt piercing raincoat overcoat "
           "parka windbreaker tracksuit nightgown cardigan goggles mask headphones necklace earring bracelet "
           "beanie bandana headband")
)
WEAR_VERBS: frozenset[str] = frozenset(_words("wear dress clothe sport don"))
#: The one rule of what is worn (issue 12): a worn thing is drawn, on its wearer at the body place named here,
#: when the library has a picture of it that still reads at thumbnail size on a head or a chest; every other worn
#: thing (:data:`WORN_NOUNS`: clothes the person picture already shows, and small things no picture of which
#: would read there: a scarf, goggles, a watch) is only reported, "worn by the man, not drawn on its own". Places:
#: ``head`` (on top of it), ``eyes`` (across the face), ``neck`` (down the chest from the neck), ``back`` (behind
#: the body, peeking out). Labels as the library names them ("cap" is the library's hat, "necktie" its tie).
WORN_PLACES: dict[str, str] = {
    "hat": "head", "cap": "head", "helmet": "head", "crown": "head",
    "glasses": "eyes", "sunglasses": "eyes",
    "tie": "neck",
    "backpack": "back",
}
#: Things drawn on their own that are worn: "a man in a hat" wears it (no relation "in"), as "a boy in glasses".
WEARABLE_LABELS: frozenset[str] = frozenset(WORN_PLACES)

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
        "rim base surface branch leaf lens strap pedal spoke button pocket knob faucet spout drain "
        "handlebar headlight taillight hubcap headboard footboard armrest backrest sill limb bough mattress"
    )
)

#: Parts a thing is built with, so that "X with a <part>" describes X and draws nothing more: "a car with a dirty
#: roof", "a bed with a wooden headboard", "a mug with a broken handle". Parts that are also things of their own when
#: held or carried (a cushion, a branch, a strap) are not here: "a dog with a branch" draws the branch.
ATTACHED_PARTS: frozenset[str] = frozenset(
    _words("roof hood wheel tire tyre bumper windshield headboard footboard seat lid handle drawer rim base trunk "
           "screen knob pedal spoke frame armrest backrest awning spout faucet handlebar headlight taillight hubcap "
           "mattress")
)

#: Parts said with their owner ("a car's side mirror", "the house's door"): drawn with the owner, though some are
#: pictures of their own ("a mirror", "a window" alone are things).
OWNED_PARTS: frozenset[str] = ATTACHED_PARTS | frozenset(_words("mirror window door windshield windscreen"))

#: What the person, animal or thing looking at, posing or smiling for names when it is the picture's own camera:
#: "a cat looking at the camera" shows no camera.
VIEWER_NOUNS: frozenset[str] = frozenset(_words("camera photographer viewer"))
#: Nouns naming a view: "a view of a harbour from the pier" is seen from the pier, which is not in it.
VIEW_NOUNS: frozenset[str] = PICTURE_NOUNS | frozenset(_words("view shot scene close-up closeup"))
#: Verbs (as participles) of a picture taken or seen: "a boat seen from a bridge", "a street photographed from a bus".
SEEN_FROM_VERBS: frozenset[str] = frozenset(_words("see view take shoot photograph film capture observe"))
#: Verbs of looking and posing whose "at" / "for" / "into" object may be the viewer.
LOOK_VERBS: frozenset[str] = frozenset(_words("look stare gaze glance peer smile pose grin face watch point wave"))

#: Words after "a <plural>" that show the plural is no owner typed without its apostrophe ("a cats tail" is one
#: cat's tail, but "a ... s on", "of", "is" is a slip of the article).
NOT_OWNED_WORDS: frozenset[str] = frozenset(
    _words("and or of on in at with by near to from for over under behind beside next is are was were that which "
           "who while as than the a an")
)

#: Verbs that say what a thing looks like, with "like" / "as" after them: "a cake shaped like a fire hydrant", "a
#: kite that looks like a dragon" draw the cake and the kite; the likeness is no second thing. A role one poses or
#: acts as is one too ("a donut poses as a baseball player", "a box serving as a table").
LIKENESS_VERBS: frozenset[str] = frozenset(_words(
    "shape look resemble design style carve mould mold dress disguise pose masquerade act serve costume"))
#: Adjectives whose "to" names what a thing looks like ("similar to a banana plant"), and nouns whose "of" does after
#: "in" ("in the shape of a vase"): a likeness, not a second thing.
LIKENESS_ADJECTIVES: frozenset[str] = frozenset(_words("similar identical alike comparable"))
SHAPE_NOUNS: frozenset[str] = frozenset(_words("shape form likeness guise"))

#: Second halves of words typed as two ("under neath"): read with the first, never an object of their own.
WORD_FRAGMENTS: frozenset[str] = frozenset(_words("neath"))

#: Parts of a body: never objects of their own ("a bird with red eyes"), but "a monkey head" is a monkey.
BODY_PARTS: frozenset[str] = frozenset(
    _words("head face eye ear nose mouth tooth teeth hair beard hand finger foot feet leg arm paw tail wing beak "
           "neck mane horn claw tongue shoulder feather fur whisker hoof hooves antler lip knee toe chin cheek belly "
           "skin tusk hump fin lap")
)

#: Parts of a body only a person has, and which a caption names alone when the rest of the person is out of the
#: picture ("a hand holding a cup", "a pair of feet under a blanket"): with no owner named, a person is drawn.
HUMAN_BODY_PARTS: frozenset[str] = frozenset(_words("hand foot finger arm leg"))
#: Parts a thing is held in as "holding" holds it ("in his hands", "in her arms", "in its paws"), unlike a mouth.
HAND_WORDS: frozenset[str] = frozenset(_words("hand arm palm fist paw claw finger"))
#: Units of measure: a number before one counts the units, not the thing measured ("a six foot tall man", "a two
#: gallon bucket", "a 12 ounce cup" are one man, one bucket, one cup).
MEASURE_UNITS: frozenset[str] = frozenset(_words(
    "foot feet ft inch inches meter meters metre metres cm centimeter centimeters centimetre centimetres mile miles "
    "yard yards pound pounds lb lbs ounce ounces oz gallon gallons liter liters litre litres kilo kilos kilogram "
    "kilograms gram grams ton tons tonne tonnes"))
#: Adjectives of size after a unit that make it a measure: "a foot long hot dog", "ten feet tall".
MEASURED_DIMENSIONS: frozenset[str] = frozenset(_words("tall long high deep wide thick heavy"))
#: How many of a body part one person has: "two hands" are one person's, "four feet" two people's.
BODY_PARTS_PER_PERSON: dict[str, int] = {**dict.fromkeys(_words("hand foot arm leg"), 2), "finger": 10}

#: Nouns ending in -ing that name objects (other -ing words after an adjective or noun are participles).
ING_NOUNS: frozenset[str] = frozenset(
    _words(
        "building painting ceiling clothing wedding railing awning earring duckling sapling seedling topping "
        "pudding dumpling stuffing icing frosting bedding bunting ring swing string king wing sling "
        # a floor's covering, a backdrop (not a participle: "tile flooring" is no tile)
        "flooring carpeting"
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
    # a setting word as a great many: "a sea of people", "a mountain of books" (with no "of" it is the setting)
    "sea": 4,
    "ocean": 4,
    "mountain": 4,
    "forest": 4,
    "cloud": 4,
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
    "cluster": 3,
    # what a group of things is gathered, carried or born as: "a heap of apples", "a fleet of buses", "a litter of
    # puppies", "a truck with a load of melons" (the things, not a heap or a load to draw)
    **dict.fromkeys(_words("heap batch bundle load truckload shipment fleet swarm litter"), 3),
    # the usual measure of a food: "a loaf of bread" is bread, "a roll of paper towels" the towels
    **dict.fromkeys(_words("loaf roll sheet"), 1),
    # a representation of a thing is drawn as the thing: "a statue of a bird", "horse figurines"
    **dict.fromkeys(_words("statue figurine sculpture carving replica"), 1),
}

#: Layers things lie on, before "of" and a bare noun: "a hot dog on a bed of lettuce", "a bed of flowers", "a layer
#: of snow" are the lettuce, the flowers, the snow (several for a plural); "the bed of a truck" stays a bed.
LAYER_NOUNS: frozenset[str] = frozenset(_words("bed layer"))

#: Representations: "a statue of a bird", "three horse figurines" are drawn as what they show.
REPRESENTATION_NOUNS: frozenset[str] = frozenset(_words("statue figurine sculpture carving replica"))

#: Group nouns that, with no "of" after them, are people, and how many: "a smiling couple", "the crowd cheers".
PEOPLE_GROUPS: dict[str, int] = {"couple": 2, "family": 3, "crowd": 4, "team": 3, "audience": 4, "group": 3,
                                 # "everyone sits around a table": the people of the scene, a few of them
                                 "everyone": 3, "everybody": 3}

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
    "numerous": 4,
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

#: Words that put a scene outside whatever its objects: the weather, the open air ("a girl in the rain").
OUTDOOR_WORDS: frozenset[str] = frozenset(_words(
    "rain raining rainy rainfall drizzle snow snowing snowy snowfall snowflake fog foggy mist misty storm stormy "
    "thunderstorm wind windy sunny sunset sunrise outdoors outdoor hail blizzard snowbank snowdrift downpour"
    # (not "outside", "sunlight": a cat looks outside, sunlight falls through a window, in a room)
))
#: Weather words -> the weather they name (:data:`app.language.model.WEATHERS`), where they say where a scene is
#: ("two dogs playing in the snow", "a skier on a snowy slope", "walking in the rain"; not "a snow globe").
WEATHER_WORDS: dict[str, str] = {
    **dict.fromkeys(_words("rain raining rainy rainfall drizzle storm stormy thunderstorm hail downpour"), "rain"),
    **dict.fromkeys(_words("snow snowing snowy snowfall snowflake snowflakes blizzard snowbank snowdrift"), "snow"),
    **dict.fromkeys(_words("fog foggy mist misty"), "fog"),
}
#: Weathers that keep a scene off the beach as well as out of a room: the text says nothing of the sea, and an
#: umbrella in the rain is no beach parasol ("a woman holds an umbrella in the rain" had been drawn on the sand).
OFF_THE_SHORE_WEATHERS: frozenset[str] = frozenset({"rain", "snow"})
#: Weathers the backdrops cannot draw: the scene is drawn on its bare ground and the word is reported.
UNDRAWN_WEATHERS: frozenset[str] = frozenset({"snow"})
#: Adjectives of the weather of a day ("on a clear day", "on a cloudy afternoon"): the scene is outside.
DAY_WEATHER_ADJECTIVES: frozenset[str] = frozenset(_words("clear cloudy overcast sunny rainy snowy windy foggy"))
#: Times of day such an adjective says the weather of.
DAY_WORDS: frozenset[str] = frozenset(_words("day afternoon morning evening"))
#: Adverbs of being out of doors, said of where a verb is done ("two dogs playing outside"); not of where a look
#: goes ("a cat looking outside"), nor "outside a store" (a place named, which says where).
OUTSIDE_ADVERBS: frozenset[str] = frozenset({"outside", "outdoors", "outdoor"})
#: Buildings one can be outside of, out of doors ("a dog outside a house").
BUILDING_WORDS: frozenset[str] = frozenset(_words("building house home school hospital church shop restaurant cafe"))
#: The open air a thing is in or under ("kites flying in the sky", "a tower under a cloudy sky"): outside, as the
#: weather is, but not where it is only shown ("a painting of the sky").
OPEN_AIR_WORDS: frozenset[str] = frozenset({"sky", "skies"})
#: Land forms no room holds ("sinks flying above a snow covered mountain", "a cow on a hill"): drawn or not, the
#: scene is outside, as under the sky (not where one is only shown: "a painting of a mountain").
LANDSCAPE_WORDS: frozenset[str] = frozenset(_words("mountain hill volcano cliff waterfall rainbow canyon glacier"))
#: Parts of a land form one is at, before its "of" ("on top of a hill", "at the foot of a mountain"); any other
#: "of" shows or names it without the scene being there ("a painting of a mountain", "a sign warning of a hill").
LANDSCAPE_PARTS: frozenset[str] = frozenset(
    _words("top side foot base bottom edge middle summit peak slope crest face"))
#: Words that put a scene in a room when no setting is named: the inside said ("an indoor grocery store", "indoor
#: tennis") and what covers a room's floor or closes it above ("benches on a carpet floor", "staring at the
#: ceiling"); the room's backdrop, not a field's or a road's.
INDOOR_WORDS: frozenset[str] = frozenset({"indoor", "carpet", "carpets", "carpeted", "carpeting", "ceiling"})


#: Words the tagger may call something else but which name an object when they head a phrase.
KNOWN_LABELS: frozenset[str] = frozenset(
    _words(
        "person bicycle car motorcycle airplane bus train truck boat bench bird cat dog horse sheep cow "
        "elephant bear zebra giraffe backpack umbrella handbag tie suitcase frisbee skis snowboard kite "
        "skateboard surfboard bottle cup fork knife spoon bowl banana apple sandwich orange broccoli carrot "
        "pizza donut cake chair sofa bed toilet tv laptop mouse remote keyboard microwave oven toaster sink "
        "refrigerator book clock vase scissors toothbrush workpiece table desk box lamp ball tree sun moon "
        "cloud house man woman boy girl child owl duck rocket snake hat glasses sandbox swing slide "
        # more of the library's pictures, so that a compound naming one is read as that thing ("a camera lens")
        "camera computer door window flower mountain building candle guitar radio ladder mirror rock fountain "
        "tent bucket basket bread cactus castle crown fish goat pig rabbit tiger monkey deer camel penguin baby"
    )
)


def canonical_label(surface: str) -> str:
    """The canonical label for a lemmatised surface form ("couch" -> "sofa", "teddy" -> "teddy bear")."""
    s = " ".join(surface.lower().split())
    s = PLURALS.get(s, s)
    return SYNONYMS.get(s, s)


def property_kind(adjective: str) -> str:
    """The property kind of an adjective: colour, size, age, mood, look or other."""
    return PROPERTY_KINDS.get(adjective.lower(), "other")


def properties_by_kind(properties: Iterable[str]) -> dict[str, tuple[str, ...]]:
    """Adjectives grouped by :func:`property_kind`, in their order (an :class:`Entity`'s ``property_kinds``)."""
    kinds: dict[str, list[str]] = {}
    for p in properties:
        kinds.setdefault(property_kind(p), []).append(p)
    return {kind: tuple(words) for kind, words in kinds.items()}


#: Kinds of object, by the class a general word names (labels as :func:`canonical_label` gives them).
_FOOD = frozenset(_words("banana apple sandwich orange broccoli carrot pizza donut cake bread hamburger pie pear "
                         "strawberry grapes watermelon mushroom onion olive cheese meat egg salad spaghetti cookie "
                         "chocolate pancake mango pineapple celery")) | {"hot dog", "ice cream", "french fries"}
_SWEET = frozenset(_words("cake donut cookie chocolate pie pancake")) | {"ice cream"}
#: Labels of food: a piece or a slice of one is a part of it, not one of many.
FOOD_LABELS: frozenset[str] = _FOOD
_FRUIT = frozenset(_words("apple banana orange pear strawberry grapes watermelon mango pineapple"))
_VEGETABLE = frozenset(_words("broccoli carrot mushroom onion celery olive"))
_VEHICLE = frozenset(_words("car bus truck motorcycle bicycle train boat airplane tractor ambulance taxi tram "
                            "helicopter scooter ship")) | {"police car", "fire engine"}
#: What "traffic" is: vehicles on a road (no boat, no airplane, no train).
_TRAFFIC = frozenset(_words("car bus truck taxi motorcycle scooter bicycle")) | {"police car"}
#: Vehicles that carry what they carry inside them ("a truck carrying cows", "a boat carrying people"), and those
#: a carried person sits on ("a motorcycle carrying two people").
CARRYING_VEHICLES: frozenset[str] = _VEHICLE - {"motorcycle", "bicycle", "scooter"} | {"van", "wagon", "cart"}
#: What a person rides, sat astride or stood on: "on" one of them right after a person is that person's ("a dog
#: next to a woman on a horse": the woman rides it), though the person is another phrase's theme.
RIDDEN_CARRIERS: frozenset[str] = frozenset(_words(
    "motorcycle bicycle scooter horse elephant camel donkey zebra skateboard surfboard snowboard"))
_ANIMAL = frozenset(_words("dog cat horse sheep cow elephant bear zebra giraffe bird owl duck snake monkey tiger "
                           "rabbit pig goat deer camel kangaroo penguin fish shark whale dolphin turtle crab octopus "
                           "snail bee butterfly chicken lion fox wolf frog donkey leopard rhinoceros hippopotamus "
                           "goose swan parrot flamingo peacock seal"))
#: Animals kept at home: what "pets" are drawn as.
_PET = frozenset(_words("dog cat rabbit bird parrot fish turtle"))
#: Animals of the sea eaten as food: what "seafood" is drawn as.
_SEAFOOD = frozenset(_words("fish crab octopus"))
#: Words for an animal's young that name the animal itself after its possessive: "a giraffe and its baby" are two
#: giraffes ("a woman and her baby" is a baby).
YOUNG_WORDS: frozenset[str] = frozenset(_words("baby young offspring"))
#: Words for the young of an animal, drawn with the adult's picture ("a puppy" is a dog; the layout draws it smaller).
#: "its foal" is a second animal, not the one "its" names.
YOUNG_ANIMAL_WORDS: frozenset[str] = frozenset(_words(
    "puppy puppies pup pups kitten kittens kitty kitties calf calves lamb lambs foal foals colt colts duckling "
    "ducklings chick chicks cub cubs piglet piglets fawn fawns joey joeys"
))
#: Animals and people: what can be "with" one another as companions ("a man with a dog", "a mare with a foal").
ANIMATE_LABELS: frozenset[str] = _ANIMAL | PERSON_LABELS
_FURNITURE = frozenset(_words("chair sofa bed table desk bench lamp")) | {"dining table", "night stand"}
_APPLIANCE = frozenset(_words("microwave oven toaster refrigerator tv")) | {"washing machine", "hair drier"}
_DEVICE = frozenset(_words("tv laptop remote keyboard mouse computer camera radio")) | {"cell phone"}
#: Things one talks "on" (the call, not a seat): "talking on a cell phone", "chatting on a laptop"; "talking on a
#: bench" sits on it.
CALL_DEVICES: frozenset[str] = _DEVICE | frozenset(_words("phone telephone microphone"))
_UTENSIL = frozenset(_words("fork knife spoon"))
_TOOL = frozenset(_words("scissors shovel broom ladder wheelbarrow")) | {"lawn mower"}
_CONTAINER = frozenset(_words("cup bowl bottle vase basket bucket box suitcase handbag backpack teapot"))
#: Labels of things something can be inside and which stand on something themselves: in "a cat in a handbag on a
#: table" the handbag is on the table (the cat is in it).
HOLDING_LABELS: frozenset[str] = _CONTAINER | frozenset(
    _words("bag jar crate pot pan tray cage cart pitcher kettle can carton")) | {"wine glass"}
_TOY = frozenset(_words("ball kite frisbee balloon")) | {"teddy bear"}
_BUILDING = frozenset(_words("building house castle school hospital"))
#: Things that have shelves or counters as parts ("a refrigerator shelf" is the refrigerator's): before any other
#: word a shelf is the thing that holds it ("a book shelf", "a wine shelf", "a shoe shelf" are shelves).
HOLDER_PART_OWNERS: frozenset[str] = _FURNITURE | _APPLIANCE | _BUILDING | _VEHICLE | frozenset(
    _words("closet cabinet cupboard bookcase wardrobe wall kitchen bar store shop"))

#: Words for a class of things, not one thing, with the kinds of object each covers (``None``: any kind). "Food"
#: on its own is too general to draw; "the vehicle" after "a bus" is the bus; "a hot dog confection" is a hot
#: dog (the compound names the kind).
GENERIC_NOUNS: dict[str, frozenset[str] | None] = {
    **dict.fromkeys(_words("food meal snack produce grocery cuisine fare breakfast lunch dinner supper"),
                    _FOOD | _SEAFOOD),
    # sweet food: "a plate of chocolate desserts" is cakes and cookies, not a pizza and a hot dog
    **dict.fromkeys(_words("dessert confection sweet treat"), _SWEET),
    "seafood": _SEAFOOD,
    "pet": _PET,
    "fruit": _FRUIT,
    **dict.fromkeys(_words("vegetable veggie veg"), _VEGETABLE),
    **dict.fromkeys(_words("vehicle transport transportation"), _VEHICLE),
    "traffic": _TRAFFIC,
    **dict.fromkeys(_words("animal creature critter beast wildlife livestock mammal"), _ANIMAL),
    **dict.fromkeys(_words("furniture furnishing"), _FURNITURE),
    "appliance": _APPLIANCE,
    **dict.fromkeys(_words("electronics electronic device gadget"), _DEVICE),
    **dict.fromkeys(_words("utensil cutlery silverware tableware flatware"), _UTENSIL),
    **dict.fromkeys(_words("tool equipment gear"), _TOOL),
    **dict.fromkeys(_words("container receptacle"), _CONTAINER),
    **dict.fromkeys(_words("toy plaything"), _TOY),
    "structure": _BUILDING,
    **dict.fromkeys(_words("item object stuff goods merchandise supplies belongings accessory product decoration "
                           "decor"), None),
}

#: The members an illustrator draws first for a class word, before the setting's and the captions' frequencies
#: (which put the kite first for "a toy": kites are seen in captions of kite flying, not of toys): "a dog with a
#: toy", "a child playing with toys" start with a ball and a teddy bear.
#: A vehicle is a car before it is a bicycle or a boat (the captions see more bicycles in a street's scenes than cars
#: are named in them), and traffic is cars with a bus and a truck among them; appliances are a kitchen's.
CLASS_PROTOTYPES: dict[str, tuple[str, ...]] = {
    **dict.fromkeys(("toy", "plaything"), ("ball", "teddy bear")),
    **dict.fromkeys(_words("vehicle transport transportation traffic"), ("car", "bus", "truck")),
    # appliances are the kitchen's before they are a tv (which the captions see most often)
    "appliance": ("refrigerator", "oven", "microwave", "toaster"),
}

#: Class words whose members are food ("seafood", "a meal", "fruit"): a member drawn for one is a portion of food,
#: not the live animal (an octopus drawn for "a tray of seafood" is dish-sized, not 0.6 m across).
FOOD_CLASS_WORDS: frozenset[str] = frozenset(
    word for word, kinds in GENERIC_NOUNS.items()
    if kinds is not None and kinds <= _FOOD | _SEAFOOD | _FRUIT | _VEGETABLE
)

#: Class words that are mass nouns: bare, with no article, they stand for several things ("with furniture", "a meal
#: of seafood"); with "a" they are one.
MASS_CLASS_WORDS: frozenset[str] = frozenset(_words(
    "furniture furnishing seafood produce wildlife livestock electronics equipment gear cutlery silverware "
    "tableware flatware food cuisine fare transportation traffic fruit"
))

#: Class words too vague for any member to stand for them ("safety gear", "office equipment", "storage containers"):
#: never drawn as members (:mod:`app.language.members`), only referring back to a member said before.
VAGUE_CLASS_WORDS: frozenset[str] = frozenset(_words(
    "gear equipment tool container receptacle item object stuff goods merchandise supplies belongings accessory "
    "product decoration decor"
))

#: Places an object is in, not objects: not drawn, and never the theme of a relation ("a giraffe in the zoo").
PLACE_NOUNS: frozenset[str] = frozenset(
    _words(
        "zoo store shop market supermarket mall bank airport station terminal depot stadium arena museum gallery "
        "resort carnival fair circus harbor harbour marina port village neighborhood neighbourhood country desert "
        "agency forest woods jungle island hotel motel library stable courtyard rink enclosure"
    )
)

#: Places that are buildings, drawn as a building where one is seen from outside ("a bicycle against a shop")
#: rather than the place a thing is in ("two people in a shop": the place, reported).
BUILDING_PLACES: frozenset[str] = frozenset(
    _words("store shop supermarket station terminal depot stadium arena museum gallery hotel motel library")
)  # (not "bank", a river's as often; nor "stable", a word of manner as well)
#: The compounds that make a station a building ("a bus station"; "a computer station", "a docking station" are
#: none).
STATION_KINDS: frozenset[str] = frozenset(
    _words("bus train railway railroad rail subway metro gas petrol fire police service tram coach ranger"))

#: Buildings whose inside is a room: a thing in one is indoors ("two people in a shop", "a cat in a hotel").
INDOOR_PLACES: frozenset[str] = frozenset(
    _words("store shop supermarket museum gallery hotel motel library"))

#: What holds a thing up or keeps it: "a clock post", "a clockpost", "a skateboard stand" show the thing they hold
#: (when the library has no picture of the support itself).
SUPPORT_NOUNS: frozenset[str] = frozenset(_words("post stand pedestal rack holder mount"))

#: Closed compounds whose last part names a different thing ("a seahorse" is no horse, "an eggplant" no plant):
#: never read by their last part (:func:`app.language.mentions.split_compound`).
NOT_SPLIT: frozenset[str] = frozenset(_words(
    "seahorse sawhorse eggplant horseshoe starfish jellyfish shellfish crayfish cuttlefish silverfish catwalk "
    "carpet cupboard bookcase firework fireworks footprint pawprint password dragonfly butterfly housefly firefly "
    "doghouse birdhouse dollhouse henhouse lighthouse greenhouse warehouse aircraft spacecraft hovercraft snowball"
))

#: Adjectives that follow their noun and say how many there are ("gifts galore"): never a noun of their own.
POSTPOSITIVE_QUANTITY: frozenset[str] = frozenset(_words("galore aplenty"))

#: Parts of a building: not drawn on their own.
BUILDING_PARTS: frozenset[str] = frozenset(
    _words("entrance entryway archway porch balcony lobby stair stairs staircase stairway facade steeple "
           "spire chimney")
)

#: Marks and patterns on a thing, drawn with it or not at all: "a shirt with stripes", "crosses on the neck".
PATTERN_NOUNS: frozenset[str] = frozenset(
    _words("stripe dot spot pattern print logo marking lettering writing text word letter symbol emblem decal "
           "graffiti cross")
)

#: What is spread or scattered on a food, drawn with it: "a pizza with lots of toppings", "donuts with sprinkles".
TOPPING_NOUNS: frozenset[str] = frozenset(_words("topping sprinkle sprinkles glaze dressing"))

#: What things are made of. Before a noun a property ("a plastic cup", "a brick oven", "a metal-frame bed");
#: alone no object ("covered in plastic").
MATERIAL_NOUNS: frozenset[str] = frozenset(
    _words("wood plastic metal steel iron stone brick brass bronze copper chrome paper cardboard cloth fabric "
           "leather wool "
           "cotton rubber marble granite wicker ceramic porcelain clay bamboo aluminum aluminium tin enamel")
)

#: Verbs whose "of", "out of" or "from" names what a thing is made of, no place and no second thing ("a hat made
#: out of bananas", "a crown made of flowers", "a house built from bricks").
MAKING_VERBS: frozenset[str] = frozenset(_words("make build carve construct craft form sculpt shape fashion"))

#: Words after a noun that make it the kind of the next one: "couch type toys", "a dog style bed" (no couch, no dog).
KIND_WORDS: frozenset[str] = frozenset(_words("type style kind sort"))

#: Flavours: joined by "and" to another word before a food, what the food tastes of, not a thing of its own ("the
#: chocolate and glazed donuts", "strawberry and vanilla cakes").
FLAVOUR_WORDS: frozenset[str] = frozenset(
    _words("chocolate vanilla strawberry caramel cinnamon lemon blueberry raspberry cherry coconut mint maple honey"))

#: Things that are also what things are made of: before another noun, the material ("a glass tank", "glass items").
MATERIAL_MODIFIERS: frozenset[str] = frozenset(_words("glass"))
#: Words before "glass" that say it is a drinking glass ("a wine glass", "a beer glass", "a shot glass").
GLASS_KINDS: frozenset[str] = frozenset(_words("wine beer drinking shot champagne cocktail water juice pint"))

#: Two-word adjectives before a noun ("a run down bus", "a walk in shower"): properties, not a noun and a verb.
PHRASAL_MODIFIERS: frozenset[tuple[str, str]] = frozenset(
    tuple(p.split()) for p in (
        "run down", "broken down", "rusted out", "worn out", "burnt out", "burned out", "beat up", "beaten up",
        "walk in", "built in", "pop up", "pull out", "fold out", "dried up", "blown up", "stand up", "upside down",
        "inside out"
    )
)

#: Verbs after which names are the words written on a thing: "a sign that reads Main St".
WRITING_VERBS: frozenset[str] = frozenset(_words("read say spell show display state"))

#: Longest quotation read as words written or said (longer ones may well describe things).
MAX_QUOTED_WORDS = 8

#: Nouns that name an act ("takes a bite", "does a kickflip", "a break in the game"): nothing to draw.
ACT_NOUNS: frozenset[str] = frozenset(
    _words("bite jump ride fight kickflip serve pitch throw catch hit kick dive splash leap nap walk stroll run "
           "swim hug kiss laugh smile talk chat turn stunt move break selfie"
           # games: "playing soccer" (a soccer ball is a ball)
           " soccer golf hockey rugby lacrosse")
)
#: Verbs whose object names the act they stand for ("take a nap", "do a trick", "perform a stunt", "give a hug").
LIGHT_VERBS: frozenset[str] = frozenset(_words("take do perform give"))
#: Nouns of stopping and the verbs that come "to a" one: "a car coming to a stop" is the act, no bus stop.
HALT_NOUNS: frozenset[str] = frozenset(_words("stop halt standstill"))
HALT_VERBS: frozenset[str] = frozenset(_words("come bring grind screech roll slow draw"))

#: Collective nouns that, with no "of" after them, name a group of things they do not name ("with the herd").
COLLECTIVE_NOUNS: frozenset[str] = frozenset(_words("herd flock swarm pack bunch cluster pile stack"))

#: Words that name an object only in a sentence that says so, and the object: "a plan parked near a terminal" is
#: a plane (a repair the entity's text keeps: text "A plan", label "airplane"). Each with the words of its sentence
#: (lemmas) that make the reading clear.
REPAIRS_IN_CONTEXT: dict[str, tuple[str, frozenset[str]]] = {
    **dict.fromkeys(("plan", "plain"), ("plane", frozenset(_words(
        "park land fly taxi runway airport tarmac terminal hangar pilot wing jet airline model takeoff take")))),
    # a word of two senses read by its sentence: in a game of baseball a bat and a glove are the game's
    "bat": ("baseball bat", frozenset(_words(
        "baseball player batter swing pitch pitcher catcher umpire ball game hit base inning"))),
    "glove": ("baseball glove", frozenset(_words(
        "baseball player batter pitch pitcher catcher umpire ball game catch base inning"))),
    # a meter by a car, a street or a curb, or one that takes coins, is a parking meter, not a measure
    "meter": ("parking meter", frozenset(_words(
        "car truck van taxi bus street road curb kerb sidewalk pavement coin coins money pay parked park parking "
        "expire expired quarter"))),
    # chicken cooked or served with other food is its meat, not the live bird ("a plate of chicken and broccoli";
    # a chicken walking by a bowl or eating corn is the bird: a dish or "eat" alone does not say it)
    "chicken": ("meat", frozenset(_words(
        "soup salad sandwich rice meal dinner lunch fry fried grill grilled roast roasted bake baked cook cooked "
        "serve served broccoli carrot onion potato pasta noodle vegetable sauce skewer nugget breast"))),
    # ... and the pitcher is a player, not a jug (one "of" water or beer is the jug)
    "pitcher": ("person", frozenset(_words(
        "baseball batter bat mound throw throws threw pitch pitches catcher umpire inning glove game"))),
}

#: Suffixes of nouns made from adjectives and verbs, which name a quality or an act ("brightness", "humidity").
_ABSTRACT_SUFFIXES = ("ness", "ity", "ism", "ship", "hood")
#: Words with those endings that name things or places.
_NOT_ABSTRACT = frozenset(_words("city ship township worship"))


def abstract_by_form(word: str) -> bool:
    """Is ``word`` (a lemma no table knows) a noun that by its form names a quality or an act? Only suffixes that
    make such nouns and nothing else are read ("-ness", "-ity", "-ism", "-ship", "-hood"), on words long enough
    not to be a root ("city", "ship")."""
    return len(word) > 6 and word.endswith(_ABSTRACT_SUFFIXES) and word not in _NOT_ABSTRACT


class NotDrawnKind:
    """Why a word read in a description is left out of the scene: the reasons the fidelity report gives."""

    PICTURE = "the picture itself, not a thing in it"
    ABSTRACT = "names no thing to draw"
    GENERIC = "too general to draw: name the {word}"
    PLACE = "names a place, not an object: name what is in it"
    BUILDING_PART = "a part of a building, not drawn on its own"
    PATTERN = "a mark or pattern on a thing, not drawn on its own"
    TOPPING = "on a food, drawn with it, not on its own"
    MATERIAL = "names what a thing is made of, not an object"
    BODY_PART = "a part of a body, drawn with the whole"
    BODY_PART_OWNER = "a part of a body with no owner named: drawn as the person it belongs to"
    PART = "a part of a thing, drawn with the whole"
    WORN = "worn by {wearer}, not drawn on its own"
    WRITTEN = "words written or quoted, not a thing to draw"
    ACT = "names an act, not a thing to draw"
    GAME = "names a game, not a thing to draw"
    WEATHER = "the weather: the library has no backdrop of {weather}, the scene is drawn without it"
    MANNER = "says how a thing was made, not a thing of its own"
    COLLECTIVE = "names a group, not the things in it"
    NAME = "a name, not a kind of thing to draw"
    VIEWER = "the camera taking the picture, not a thing in it"
    VANTAGE = "where the picture is seen from, not a thing in it"
    LIKENESS = "what a thing looks like, not a second thing"
    OWNER = "says whose a thing is, not someone in the picture"
    SETTING_ONLY = "names the room and nothing in it: drawn as its usual objects ({objects})"
    DRAWN_AS_MEMBERS = "a class of things, none named: drawn as {members}"
    MEMBER_NAMED = "a class of things, drawn as the {members} named"
    NARROWER_NAMED = "a class of things, drawn as the kinds named with it"


#: Nouns that name a thing but, right before a participle of making, say where or how a thing was made ("a home
#: made pizza", "oven baked bread", "farm raised eggs"): no house, oven or farm to draw. (Not "house": "a house
#: painted white" is one.)
MANNER_NOUNS: frozenset[str] = frozenset(_words("home oven pan farm factory machine"))
#: Participles of making that do not end in -ed ("home made", "home grown", "hand sewn").
MAKING_PARTICIPLES: frozenset[str] = frozenset(_words("made grown built sewn woven spun knit"))


#: Names of ball games, some also the name of the ball ("a baseball"): the game where the word is what is played
#: or watched ("playing tennis", "a baseball game"), not a thing (see ``mentions._names_a_game``).
GAME_NAMES: frozenset[str] = frozenset(_words(
    "baseball football basketball tennis soccer volleyball softball golf hockey rugby cricket polo lacrosse "
    "badminton handball"))
#: Nouns a game's name before them makes an event of the game, not a thing: "a baseball game", "a tennis match".
GAME_EVENT_NOUNS: frozenset[str] = frozenset(_words(
    "game match tournament practice season league championship lesson training session serve"))
#: The ground a game is played on, where a scene is at the game ("fans at a baseball game", "a man at a soccer
#: match"): the settings of :data:`CONTEXT_NOUNS` the game's field or court is.
GAME_SETTINGS: dict[str, str] = {
    **dict.fromkeys(_words("baseball football soccer softball tennis golf rugby cricket polo lacrosse"),
                    "rural field"),
    "basketball": "city plaza",
    "volleyball": "sea shore",
}
#: Words that name a setting only as the place a thing is in or at, with no "of" after them ("cars parked in a
#: lot", not "a lot of cars").
SETTING_AS_PLACE_IN: dict[str, str] = {"lot": "road"}
#: Verbs whose bare object is a game when it is one: "playing baseball", "watching tennis".
GAME_VERBS: frozenset[str] = frozenset(_words("play watch practice practise coach referee"))


def not_drawn_why(word: str) -> str | None:
    """The reason a lemma is never drawn as an object of its own, or None if it may be one."""
    if word in PICTURE_NOUNS:
        return NotDrawnKind.PICTURE
    if word in GENERIC_NOUNS:
        return NotDrawnKind.GENERIC.format(word=word)
    if word in PLACE_NOUNS:
        return NotDrawnKind.PLACE
    if word in BUILDING_PARTS:
        return NotDrawnKind.BUILDING_PART
    if word in PATTERN_NOUNS:
        return NotDrawnKind.PATTERN
    if word in TOPPING_NOUNS:
        return NotDrawnKind.TOPPING
    if word in MATERIAL_NOUNS:
        return NotDrawnKind.MATERIAL
    if word in ACT_NOUNS:
        return NotDrawnKind.ACT
    if word in ABSTRACT_NOUNS or abstract_by_form(word):
        return NotDrawnKind.ABSTRACT
    return None
