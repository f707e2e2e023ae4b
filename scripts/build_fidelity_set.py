"""Build bench/data/fidelity_sentences.jsonl: our own annotated sentences for bench/fidelity.py.

    .venv/bin/python scripts/build_fidelity_set.py

Each line is ``{"text", "class", "objects": {label: count}, "relations": [[agent_label, relation, theme_label]],
"not_drawn": [words]}``: the objects a person would draw for the sentence (COCO labels as the library names
them), how many of each, the relations the sentence states between them, and the words that name no thing to
draw (photo, picture, view…). Sentences come from templates over COCO categories (seeded, so the file is
the same on every build) plus hand-written ones, covering every failure class of the "Scene fidelity" issue:
two- and three-object relations (also physically odd ones), counts in words and digits, quantity words,
comparisons, compounds and noun-noun heads, "X of Y", mass and invariant nouns, people pronouns,
non-depictable nouns, word senses, typo'd plurals, size adjectives and settings.

A count given as a range (``"a few"``) is written ``[low, high]``.
"""

from __future__ import annotations

import json
import random
from pathlib import Path

OUT = Path(__file__).resolve().parent.parent / "bench" / "data" / "fidelity_sentences.jsonl"

#: COCO categories with their plural, as a person writes them.
THINGS = {
    "dog": "dogs", "cat": "cats", "horse": "horses", "cow": "cows", "bird": "birds", "elephant": "elephants",
    "bear": "bears", "zebra": "zebras", "giraffe": "giraffes", "person": "people", "car": "cars", "bus": "buses",
    "truck": "trucks", "bicycle": "bicycles", "motorcycle": "motorcycles", "boat": "boats", "airplane": "airplanes",
    "train": "trains", "chair": "chairs", "couch": "couches", "bed": "beds", "dining table": "dining tables",
    "toilet": "toilets", "tv": "tvs", "laptop": "laptops", "cup": "cups", "bottle": "bottles", "bowl": "bowls",
    "book": "books", "clock": "clocks", "vase": "vases", "umbrella": "umbrellas", "bench": "benches",
    "apple": "apples", "banana": "bananas", "orange": "oranges", "cake": "cakes", "pizza": "pizzas",
    "teddy bear": "teddy bears", "kite": "kites", "suitcase": "suitcases", "backpack": "backpacks",
    "fire hydrant": "fire hydrants", "stop sign": "stop signs", "potted plant": "potted plants",
    "remote": "remotes", "keyboard": "keyboards", "cell phone": "cell phones", "microwave": "microwaves",
    "refrigerator": "refrigerators", "sink": "sinks", "skateboard": "skateboards", "surfboard": "surfboards",
    "toothbrush": "toothbrushes", "scissors": "scissors", "sheep": "sheep", "broccoli": "broccoli",
}
#: How a sentence may say a relation, with the relation it states (agent first).
RELATION_PHRASES = {
    "left_of": ["to the left of", "on the left side of", "left of"],
    "right_of": ["to the right of", "on the right side of", "right of"],
    "above": ["above", "over"],
    "below": ["below", "beneath"],
    "on": ["on", "on top of", "sitting on"],
    "under": ["under", "underneath"],
    "in_front_of": ["in front of"],
    "behind": ["behind"],
    "next_to": ["next to", "beside"],
}
NUMBER_WORDS = {2: "two", 3: "three", 4: "four", 5: "five", 6: "six"}
SMALL = ["cup", "bottle", "apple", "banana", "orange", "book", "remote", "cell phone", "clock", "vase", "toothbrush",
         "scissors", "cake", "bowl"]
SUPPORTS = ["dining table", "bed", "couch", "bench", "chair", "suitcase"]
ANIMALS = ["dog", "cat", "horse", "cow", "bird", "elephant", "bear", "zebra", "giraffe", "sheep"]


def entry(text: str, cls: str, objects: dict[str, object], relations: list[list[str]] | None = None,
          not_drawn: list[str] | None = None) -> dict[str, object]:
    return {"text": text, "class": cls, "objects": objects, "relations": relations or [], "not_drawn": not_drawn or []}


def article(word: str) -> str:
    return "an" if word[0] in "aeiou" else "a"


def templated(rng: random.Random) -> list[dict[str, object]]:
    out = []
    labels = sorted(THINGS)
    # two objects, one explicit relation: must never fail
    for rel, phrases in RELATION_PHRASES.items():
        for k in range(8):
            a, b = rng.sample(SMALL if rel in ("on", "under") and k % 2 == 0 else labels, 2)
            if rel in ("on",):
                b = rng.choice(SUPPORTS) if k % 3 else rng.choice(labels)  # k % 3 == 0: physically odd
            if a == b:
                continue
            phrase = phrases[k % len(phrases)]
            verb = "is" if k % 2 else "sits" if a in ANIMALS else "is"
            text = f"{article(a).capitalize()} {a} {verb} {phrase} {article(b)} {b}."
            out.append(entry(text, "relation-two", {a: 1, b: 1}, [[a, rel, b]]))
    # three objects, two relations
    for _ in range(24):
        a, b, c = rng.sample(labels, 3)
        r1, r2 = rng.sample(["left_of", "right_of", "above", "next_to", "in_front_of", "behind"], 2)
        p1, p2 = RELATION_PHRASES[r1][0], RELATION_PHRASES[r2][0]
        text = f"{article(a).capitalize()} {a} is {p1} {article(b)} {b}, and {article(c)} {c} is {p2} the {b}."
        out.append(entry(text, "relation-three", {a: 1, b: 1, c: 1}, [[a, r1, b], [c, r2, b]]))
    # counts in words and digits
    for k in range(24):
        a, b = rng.sample(labels, 2)
        n, m = rng.choice([2, 3, 4, 5]), rng.choice([1, 2, 3])
        count_a = NUMBER_WORDS[n] if k % 2 else str(n)
        tail = f"{article(b)} {b}" if m == 1 else f"{NUMBER_WORDS[m]} {THINGS[b]}"
        out.append(entry(f"{count_a.capitalize()} {THINGS[a]} and {tail}.", "count", {a: n, b: m}))
    # quantity words
    for word, span in (("a few", [2, 4]), ("several", [3, 6]), ("some", [2, 5]), ("a couple of", [2, 2])):
        for _ in range(4):
            a, b = rng.sample([x for x in labels if THINGS[x] != x], 2)
            out.append(entry(f"There are {word} {THINGS[a]} near {article(b)} {b}.", "quantity",
                             {a: span, b: 1}, [[a, "near", b]]))
    # comparisons
    for k in range(12):
        a, b = rng.sample([x for x in labels if THINGS[x] != x], 2)
        n = rng.choice([1, 2])
        if k % 2:
            text = f"There are {NUMBER_WORDS.get(n, 'one') if n > 1 else 'one'} {THINGS[b] if n > 1 else b} " \
                   f"and twice as many {THINGS[a]}."
            out.append(entry(text, "comparison", {a: 2 * n, b: n}))
        else:
            text = f"The number of {THINGS[a]} is more than that of {THINGS[b]}; there are two {THINGS[b]}."
            out.append(entry(text, "comparison", {a: [3, 6], b: 2}))
    # non-depictable nouns
    for noun, frame in ([("photo", "There are {n} {p} in the photo."),
                                       ("picture", "A picture of {a} {x}."),
                                       ("image", "This image shows {a} {x} next to {a2} {y}."),
                                       ("view", "A view of {a} {x} from the window."),
                                       ("display", "{A} {x} on display."),
                                       ("photo", "A photo of {n} {p}.")] * 3):  # noqa: E501
        x, y = rng.sample(labels, 2)
        n = rng.choice([2, 3])
        text = frame.format(n=NUMBER_WORDS[n], p=THINGS[x], a=article(x), A=article(x).capitalize(), x=x,
                            a2=article(y), y=y)
        objects: dict[str, object] = {x: n if "{n}" in frame else 1}
        relations = []
        if "{y}" in frame:
            objects[y] = 1
            relations = [[x, "next_to", y]]
        out.append(entry(text, "non-thing", objects, relations, [noun]))
    # size adjectives
    for k in range(12):
        a, b = rng.sample([x for x in labels if x not in SMALL], 2)
        size = ["big", "large", "huge", "tiny", "small", "little"][k % 6]
        out.append(entry(f"{article(size).capitalize()} {size} {a} is next to {article(b)} {b}.", "size",
                         {a: 1, b: 1}, [[a, "next_to", b]]))
    return out


HAND_WRITTEN = [
    entry("A cup of coffee sits on a desk.", "x-of-y", {"cup": 1, "dining table": 1}, [["cup", "on", "dining table"]]),
    entry("A bowl of fruit salad is on the table.", "x-of-y", {"bowl": 1, "dining table": 1},
          [["bowl", "on", "dining table"]]),
    entry("Two glasses of wine are on a table.", "sense", {"wine glass": 2, "dining table": 1},
          [["wine glass", "on", "dining table"]]),
    entry("A man waits at the bus stop.", "sense", {"person": 1}, [], []),
    entry("A pair of flip flops lies next to a surfboard.", "sense", {"flip flops": 1, "surfboard": 1},
          [["flip flops", "next_to", "surfboard"]]),
    entry("A skateboard stand holds three skateboards.", "compound", {"skateboard": 3}),
    entry("A sink mirror hangs above the sink.", "compound", {"sink": 1}),
    entry("A hot dog is on a plate next to a cup.", "compound", {"hot dog": 1, "cup": 1},
          [["hot dog", "next_to", "cup"]]),
    entry("A teddy bear sits on a bed.", "compound", {"teddy bear": 1, "bed": 1}, [["teddy bear", "on", "bed"]]),
    entry("A fire hydrant stands next to a stop sign.", "compound", {"fire hydrant": 1, "stop sign": 1},
          [["fire hydrant", "next_to", "stop sign"]]),
    entry("A cat sitting on top of a hot dog.", "odd", {"cat": 1, "hot dog": 1}, [["cat", "on", "hot dog"]]),
    entry("An elephant stands on a bench.", "odd", {"elephant": 1, "bench": 1}, [["elephant", "on", "bench"]]),
    entry("A giraffe is sitting in a chair.", "odd", {"giraffe": 1, "chair": 1}),
    entry("A remote on top of a book.", "relation-two", {"remote": 1, "book": 1}, [["remote", "on", "book"]]),
    entry("A cup to the left of a remote.", "relation-two", {"cup": 1, "remote": 1}, [["cup", "left_of", "remote"]]),
    entry("Two cats sit on a bed.", "count", {"cat": 2, "bed": 1}, [["cat", "on", "bed"]]),
    entry("A tree is behind the house.", "occlusion", {"tree": 1, "house": 1}, [["tree", "behind", "house"]]),
    entry("A dog is behind a car.", "occlusion", {"dog": 1, "car": 1}, [["dog", "behind", "car"]]),
    entry("A cat is behind a couch.", "occlusion", {"cat": 1, "couch": 1}, [["cat", "behind", "couch"]]),
    entry("Someone is sitting on a bench.", "people", {"person": 1, "bench": 1}, [["person", "on", "bench"]]),
    entry("Somebody rides a bicycle.", "people", {"person": 1, "bicycle": 1}),
    entry("People are standing next to a bus.", "people", {"person": [2, 5], "bus": 1}, [["person", "next_to", "bus"]]),
    entry("Some broccoli is next to a fork.", "mass", {"broccoli": 1, "fork": 1}, [["broccoli", "next_to", "fork"]]),
    entry("A pair of scissors is next to a book.", "mass", {"scissors": 1, "book": 1},
          [["scissors", "next_to", "book"]]),
    entry("A large white sheep stands in a field.", "mass", {"sheep": 1}),
    entry("Three sheep graze near a cow.", "mass", {"sheep": 3, "cow": 1}, [["sheep", "near", "cow"]]),
    entry("Fish swim under a boat.", "mass", {"boat": 1}),
    entry("There are two buss on the road.", "typo", {"bus": 2}),
    entry("Three dogz run after a cat.", "typo", {"dog": 3, "cat": 1}),
    entry("A toothbrush is in a cup.", "coco", {"toothbrush": 1, "cup": 1}, [["toothbrush", "in", "cup"]]),
    entry("A bathroom with a remote and a bidet.", "partly", {"remote": 1}, [], ["bidet"]),
    entry("A woman holds an umbrella in the rain.", "holding", {"person": 1, "umbrella": 1}),
    entry("A laptop is on a desk.", "support", {"laptop": 1, "dining table": 1}, [["laptop", "on", "dining table"]]),
    entry("A big tree stands next to a small car.", "size", {"tree": 1, "car": 1}, [["tree", "next_to", "car"]]),
    entry("A man on a dining table.", "support", {"person": 1, "dining table": 1}, [["person", "on", "dining table"]]),
    entry("A giraffe next to a man.", "size", {"giraffe": 1, "person": 1}, [["giraffe", "next_to", "person"]]),
    entry("A cat and a couch.", "size", {"cat": 1, "couch": 1}),
    entry("The equal number of cups and bottles: three of each.", "comparison", {"cup": 3, "bottle": 3}),
    entry("A dog, a cat and a bird are in a room.", "count", {"dog": 1, "cat": 1, "bird": 1}),
    entry("Two horses are next to a tree and a cow is behind them.", "count", {"horse": 2, "tree": 1, "cow": 1}),
]


#: Reading classes of the language stage (words read but not drawn, verbs read as nouns, people, phrase structure,
#: spelling): its own block, appended after the others.
LANGUAGE_READING = [
    entry("A dog sniffs some food next to a bowl.", "general-word", {"dog": 1, "bowl": 1}, [["dog", "next_to", "bowl"]],
          ["food"]),
    entry("A bus and several other vehicles wait near a tree.", "general-word", {"bus": 1, "tree": 1}, [],
          ["vehicle"]),
    entry("A cat sits on a table. The animal is asleep.", "general-word", {"cat": 1, "dining table": 1},
          [["cat", "on", "dining table"]], ["animal"]),
    entry("A hot dog treat lies next to a cup.", "general-word", {"hot dog": 1, "cup": 1},
          [["hot dog", "next_to", "cup"]]),
    entry("Some furniture and a lamp.", "general-word", {"lamp": 1}, [], ["furniture"]),
    entry("A cat takes a nap on a sofa.", "abstract", {"cat": 1, "couch": 1}, [["cat", "on", "couch"]], ["nap"]),
    entry("A laptop shows a chart about technology.", "abstract", {"laptop": 1, "chart": 1}, [], ["technology"]),
    entry("A road sign in two languages stands next to a car.", "abstract", {"sign": 1, "car": 1},
          [["sign", "next_to", "car"]], ["language"]),
    entry("A bicycle leans against a shop.", "place", {"bicycle": 1}, [], ["shop"]),
    entry("A giraffe walks around in the zoo.", "place", {"giraffe": 1}, [], ["zoo"]),
    entry("A giraffe with a long neck stands by a tree.", "part-pattern", {"giraffe": 1, "tree": 1},
          [["giraffe", "next_to", "tree"]], ["neck"]),
    entry("A vase with blue stripes is on a table.", "part-pattern", {"vase": 1, "dining table": 1},
          [["vase", "on", "dining table"]], ["stripe"]),
    entry('A book titled "Cats and Dogs" lies on a bed.', "quoted", {"book": 1, "bed": 1}, [["book", "on", "bed"]],
          ["cat", "dog"]),
    entry("A sign that reads Main Street Bakery stands next to a bus.", "quoted", {"sign": 1, "bus": 1},
          [["sign", "next_to", "bus"]]),
    entry("Two deer leap across a road.", "verb-as-noun", {"deer": 2}),
    entry("Two geese swim near a boat.", "verb-as-noun", {"bird": 2, "boat": 1}, [["bird", "near", "boat"]]),
    entry("Numerous cows graze and rest in a field.", "verb-as-noun", {"cow": [3, 6]}),
    entry("The couple strolls next to a bench.", "verb-as-noun", {"person": 2, "bench": 1},
          [["person", "next_to", "bench"]]),
    entry("A smiling couple sits on a bench.", "people-group", {"person": 2, "bench": 1}, [["person", "on", "bench"]]),
    entry("A crowd watches a kite.", "people-group", {"person": [3, 6], "kite": 1}),
    entry("A jockey rides a horse.", "people-group", {"person": 1, "horse": 1}, [["person", "on", "horse"]]),
    entry("Two employees stand next to a truck.", "people-group", {"person": 2, "truck": 1},
          [["person", "next_to", "truck"]]),
    entry("A cat sleeps on the woman's bed.", "phrase", {"cat": 1, "person": 1, "bed": 1}, [["cat", "on", "bed"]]),
    entry("A beat up car is parked next to a run down bus.", "phrase", {"car": 1, "bus": 1},
          [["car", "next_to", "bus"]]),
    entry("A bottle of cola stands next to a cup.", "phrase", {"bottle": 1, "cup": 1},
          [["bottle", "next_to", "cup"]]),
    entry("A dog sleeps next to a bed with a cat on it.", "phrase", {"dog": 1, "bed": 1, "cat": 1},
          [["dog", "next_to", "bed"], ["cat", "on", "bed"]]),
    entry("A cat naps beside a plastic drinking cup.", "phrase", {"cat": 1, "cup": 1}, [["cat", "next_to", "cup"]],
          ["plastic"]),
    entry("An elephnat stands next to a tree.", "typo", {"elephant": 1, "tree": 1}, [["elephant", "next_to", "tree"]]),
    entry("A plan is parked near a terminal.", "typo", {"airplane": 1}, [], ["terminal"]),
    entry("The kitchen was tidied and is ready.", "setting-only", {"refrigerator": 1, "oven": 1, "sink": 1}),
    entry("A quiet office on a sunny day.", "setting-only", {"dining table": 1, "chair": 1, "laptop": 1}),
]


def main() -> None:
    rng = random.Random(20261217)
    items = templated(rng) + HAND_WRITTEN + LANGUAGE_READING
    OUT.parent.mkdir(parents=True, exist_ok=True)
    with OUT.open("w") as fh:
        for item in items:
            fh.write(json.dumps(item) + "\n")
    classes: dict[str, int] = {}
    for item in items:
        classes[str(item["class"])] = classes.get(str(item["class"]), 0) + 1
    print(f"wrote {len(items)} sentences to {OUT}: {classes}")


if __name__ == "__main__":
    main()
