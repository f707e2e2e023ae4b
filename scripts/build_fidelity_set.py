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
          not_drawn: list[str] | None = None, facings: list[list[str]] | None = None) -> dict[str, object]:
    out = {"text": text, "class": cls, "objects": objects, "relations": relations or [], "not_drawn": not_drawn or []}
    if facings:
        out["facings"] = facings  # [agent label, "toward" | "away", theme label] or [agent label, "left" | "right"]
    return out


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
    entry("A hot dog is on a plate next to a cup.", "compound", {"hot dog": 1, "plate": 1, "cup": 1},
          [["hot dog", "on", "plate"], ["hot dog", "next_to", "cup"]]),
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
    entry("Fish swim under a boat.", "mass", {"fish": [1, 5], "boat": 1}, [["fish", "under", "boat"]]),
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


# --- counts and comparisons --------------------------------------------------------------------------------
#: Counts said with numbers, bounds, quantity words, zero and distribution, and counts said by comparison, with
#: an anchor number (the counts follow from the words) or without one. Without an anchor the gold ranges are
#: disjoint ("more cats than dogs": dogs 1-2, cats 3-5), so any counts in range satisfy the comparison.
COUNT_SENTENCES = [
    # comparison with an anchor: ratio, difference, equality, greater / less, in one sentence or across two
    entry("There are three dogs and twice as many cats.", "comparison", {"dog": 3, "cat": 6}),
    entry("Two bowls and three times as many apples are on the table.", "comparison",
          {"bowl": 2, "apple": 6, "dining table": 1}),
    entry("There are four birds and half as many kites.", "comparison", {"bird": 4, "kite": 2}),
    entry("There are as many cups as bottles; there are three bottles.", "comparison", {"cup": 3, "bottle": 3}),
    entry("The number of cats is less than that of dogs; there are four dogs.", "comparison",
          {"cat": [1, 3], "dog": 4}),
    entry("The number of horses is equal to that of cows; there are two cows.", "comparison",
          {"horse": 2, "cow": 2}),
    entry("There are two more bananas than oranges; there are three oranges.", "comparison",
          {"banana": 5, "orange": 3}),
    entry("There is one more chair than tables; there are two tables.", "comparison",
          {"chair": 3, "dining table": 2}),
    entry("There are fewer umbrellas than people; there are five people.", "comparison",
          {"umbrella": [1, 4], "person": 5}),
    entry("Cats outnumber dogs; there are two dogs.", "comparison", {"cat": [3, 6], "dog": 2}),
    entry("Three elephants and as many giraffes.", "comparison", {"elephant": 3, "giraffe": 3}),
    entry("There are twice as many books as vases, and there are two vases.", "comparison", {"book": 4, "vase": 2}),
    entry("The number of cups is twice that of bowls; there are two bowls.", "comparison", {"cup": 4, "bowl": 2}),
    entry("The number of zebras is three times that of giraffes. There is one giraffe.", "comparison",
          {"zebra": 3, "giraffe": 1}),
    entry("There are the same number of chairs and couches: two of each.", "comparison", {"chair": 2, "couch": 2}),
    entry("Apples and oranges, four of each.", "comparison", {"apple": 4, "orange": 4}),
    entry("There are more cars than buses. There are two buses.", "comparison", {"car": [3, 6], "bus": 2}),
    entry("Five sheep and two fewer cows.", "comparison", {"sheep": 5, "cow": 3}),
    entry("There are six cups and half as many bowls.", "comparison", {"cup": 6, "bowl": 3}),
    entry("There are more birds than trees and more trees than houses; there is one house and there are two trees.",
          "comparison", {"bird": [3, 6], "tree": 2, "house": 1}),
    entry("The number of bicycles is greater than the number of motorcycles; there are three motorcycles.",
          "comparison", {"bicycle": [4, 8], "motorcycle": 3}),
    entry("There are exactly as many spoons as forks; there are four forks.", "comparison", {"spoon": 4, "fork": 4}),
    entry("There are two cats and more dogs than cats.", "comparison", {"cat": 2, "dog": [3, 6]}),
    entry("There are three boats and fewer surfboards than boats.", "comparison", {"boat": 3, "surfboard": [1, 2]}),
    entry("The horses are twice as many as the cows; there are three cows.", "comparison", {"horse": 6, "cow": 3}),
    entry("There are three times as many oranges as apples. There are two apples.", "comparison",
          {"orange": 6, "apple": 2}),
    entry("There are half as many bears as zebras; there are six zebras.", "comparison", {"bear": 3, "zebra": 6}),
    entry("The number of trucks is the same as that of cars; there are three cars.", "comparison",
          {"truck": 3, "car": 3}),
    entry("There are at least as many chairs as tables; there are two tables.", "comparison",
          {"chair": [2, 4], "dining table": 2}),
    entry("Twice as many kites as birds are in the sky, and there are three birds.", "comparison",
          {"kite": 6, "bird": 3}),
    entry("There are two teddy bears and three times as many books.", "comparison", {"teddy bear": 2, "book": 6}),
    entry("The number of vases is smaller than that of books; there are three books.", "comparison",
          {"vase": [1, 2], "book": 3}),
    entry("There are four more birds than dogs; there are two dogs.", "comparison", {"bird": 6, "dog": 2}),
    entry("There are as many benches as trees, and there are four trees.", "comparison", {"bench": 4, "tree": 4}),
    entry("The number of clocks is one less than that of vases; there are three vases.", "comparison",
          {"clock": 2, "vase": 3}),
    entry("Bottles outnumber cups; there are three cups.", "comparison", {"bottle": [4, 8], "cup": 3}),
    entry("There are two dogs. The number of cats is twice that of dogs.", "comparison", {"dog": 2, "cat": 4}),
    entry("The number of apples is more than that of bananas. There are four bananas.", "comparison",
          {"apple": [5, 10], "banana": 4}),
    entry("There are three cats, and the number of dogs is equal to that of cats.", "comparison",
          {"cat": 3, "dog": 3}),
    entry("The same number of apples and oranges are in a bowl: three of each.", "comparison",
          {"apple": 3, "orange": 3, "bowl": 1}),
    entry("There are fewer dogs than cats, and there are three cats.", "comparison", {"dog": [1, 2], "cat": 3}),
    entry("There are more apples than oranges and more oranges than bananas; there is one banana and there are "
          "two oranges.", "comparison", {"apple": [3, 6], "orange": 2, "banana": 1}),
    entry("Cats are more numerous than dogs; there are two dogs.", "comparison", {"cat": [3, 6], "dog": 2}),
    entry("The dogs are outnumbered by the cats; there are two dogs.", "comparison", {"cat": [3, 6], "dog": 2}),
    entry("There are three cups and the same number of bowls.", "comparison", {"cup": 3, "bowl": 3}),
    entry("There are four cows and an equal number of horses.", "comparison", {"cow": 4, "horse": 4}),
    entry("Two trains and half as many buses.", "comparison", {"train": 2, "bus": 1}),
    entry("There are three times as many birds as people; there is one person.", "comparison",
          {"bird": 3, "person": 1}),
    entry("Four dogs sit on a couch, and there are twice as many cats on the floor.", "comparison",
          {"dog": 4, "couch": 1, "cat": 8}),
    entry("There are two more cups than bowls and one more bowl than plates; there are two plates.", "comparison",
          {"cup": 5, "bowl": 3, "plate": 2}),
    # comparison without an anchor: small counts that satisfy it
    entry("There are more laptops than keyboards.", "comparison", {"laptop": [3, 5], "keyboard": [1, 2]}),
    entry("Fewer cows than horses are in the field.", "comparison", {"cow": [1, 2], "horse": [3, 5]}),
    entry("More horses than cows stand in a field.", "comparison", {"horse": [3, 5], "cow": [1, 2]}),
    entry("Giraffes outnumber elephants.", "comparison", {"giraffe": [3, 5], "elephant": [1, 2]}),
    # counts: numbers in words and digits, bounds, quantity words, zero, distribution, caps
    entry("There are no more than three cups on the table.", "quantity", {"cup": [1, 3], "dining table": 1}),
    entry("There are at least three dogs in the park.", "quantity", {"dog": [3, 6]}),
    entry("At most two cats sit on the couch.", "quantity", {"cat": [1, 2], "couch": 1}),
    entry("Exactly four birds are on the bench.", "count", {"bird": 4, "bench": 1}),
    entry("A dozen apples are in a bowl.", "count", {"apple": 12, "bowl": 1}),
    entry("Half a dozen oranges lie next to a cake.", "count", {"orange": 6, "cake": 1}),
    entry("A pair of cats sleeps on a bed.", "count", {"cat": 2, "bed": 1}),
    entry("Both dogs are sitting on the sofa.", "count", {"dog": 2, "couch": 1}),
    entry("There are no dogs, only two cats.", "count", {"dog": 0, "cat": 2}),
    entry("A bed and a clock but no chairs.", "count", {"bed": 1, "clock": 1, "chair": 0}),
    entry("A kitchen table with no cups on it.", "count", {"dining table": 1, "cup": 0}),
    entry("A table without chairs.", "count", {"dining table": 1, "chair": 0}),
    entry("Twelve birds fly over a boat.", "count", {"bird": 12, "boat": 1}),
    entry("There are 7 bottles on a table.", "count", {"bottle": 7, "dining table": 1}),
    entry("Cups and bowls, two of each.", "count", {"cup": 2, "bowl": 2}),
    entry("There are a few apples and several oranges.", "quantity", {"apple": [2, 4], "orange": [3, 6]}),
    entry("Many birds sit on a tree.", "quantity", {"bird": [4, 12], "tree": 1}),
    entry("Some cows and a few horses are in a field.", "quantity", {"cow": [2, 5], "horse": [2, 4]}),
    entry("There are more than two dogs.", "quantity", {"dog": [3, 6]}),
    entry("Fewer than four cats are on the bed.", "quantity", {"cat": [1, 3], "bed": 1}),
    entry("There are 1000 birds in the sky.", "count", {"bird": 12}),  # at most 12 of one object are drawn
    entry("There are two or three dogs.", "quantity", {"dog": [2, 3]}),
    entry("Between three and five horses graze.", "quantity", {"horse": [3, 5]}),
    entry("Each of the three boys holds a kite.", "count", {"person": 3, "kite": 3}),
    entry("There are three bowls, each with an orange.", "count", {"bowl": 3, "orange": 3}),
    entry("Two tables with a vase on each.", "count", {"dining table": 2, "vase": 2}),
    entry("A hundred sheep are on a hill.", "count", {"sheep": 12}),
    entry("There are two dogs and two cats; both cats are black.", "count", {"dog": 2, "cat": 2}),
    entry("A couple of horses and a dozen sheep.", "count", {"horse": 2, "sheep": 12}),
    entry("Up to five bicycles are parked near a bench.", "quantity", {"bicycle": [1, 5], "bench": 1}),
    entry("Three dogs and no cats are on the grass.", "count", {"dog": 3, "cat": 0}),
    entry("A living room with exactly two couches and one tv.", "count", {"couch": 2, "tv": 1}),
    entry("There are 4 dogs and eleven birds.", "count", {"dog": 4, "bird": 11}),
    entry("Two hundred cars are in a parking lot.", "count", {"car": 12}),
    entry("There are three pizzas. Two cats sit next to the pizzas.", "count", {"pizza": 3, "cat": 2}),
    entry("Four people stand near two buses, and two people sit on a bench.", "count",
          {"person": 6, "bus": 2, "bench": 1}),
]
HAND_WRITTEN += COUNT_SENTENCES


#: Reading classes of the language stage (words read but not drawn, verbs read as nouns, people, phrase structure,
#: spelling): its own block, appended after the others.
LANGUAGE_READING = [
    # a class word is not drawn when a member of its class is named (with none named it is drawn as members,
    # which tests/language/test_class_words.py checks: the set's gold names labels, not classes)
    entry("A dog sniffs a sandwich and some other food next to a bowl.", "general-word",
          {"dog": 1, "sandwich": 1, "bowl": 1}, [["dog", "next_to", "bowl"]], ["food"]),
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
    # a building place seen from outside is drawn as the building ("in a shop" is the place, reported)
    entry("A bicycle leans against a shop.", "place", {"bicycle": 1, "building": 1},
          [["bicycle", "next_to", "building"]]),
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
    entry("A plan is parked near a terminal.", "typo", {"airplane": 1, "building": 1},
          [["airplane", "near", "building"]]),
    # owners and parts: a possessive typed without its apostrophe, a part said with its owner, someone's thing
    entry("A horses tail hangs over a fence.", "owner", {"horse": 1, "fence": 1}, [["horse", "above", "fence"]],
          ["tail"]),
    entry("A bird perches on a buses side mirror.", "owner", {"bird": 1, "bus": 1}, [["bird", "on", "bus"]]),
    entry("A book sits on someone's bed.", "owner", {"book": 1, "bed": 1}, [["book", "on", "bed"]], ["someone"]),
    entry("A dog naps on a sofa with a sagging armrest.", "part-with-owner", {"dog": 1, "couch": 1},
          [["dog", "on", "couch"]], ["armrest"]),
    entry("A pickup truck with a dented hood is parked near a bench.", "part-with-owner", {"truck": 1, "bench": 1},
          [["truck", "near", "bench"]], ["hood"]),
    entry("A cat sits on a kitchen counter next to a toaster.", "part-with-owner",
          {"cat": 1, "counter": 1, "toaster": 1}, [["cat", "on", "counter"], ["cat", "next_to", "toaster"]],
          ["kitchen"]),
    entry("A puppy sits on a chair looking at the camera.", "viewer", {"dog": 1, "chair": 1}, [["dog", "on", "chair"]],
          ["camera"]),
    # a container or surface holding things holds them in / on itself; a container filled with contents is one
    entry("A basket holding four apples sits on a table.", "holding-container",
          {"basket": 1, "apple": 4, "dining table": 1}, [["apple", "in", "basket"], ["basket", "on", "dining table"]]),
    entry("A plate holding a slice of cake is next to a cup.", "holding-container", {"plate": 1, "cake": 1, "cup": 1},
          [["cake", "on", "plate"], ["plate", "next_to", "cup"]]),
    entry("A bowl filled with soup is next to a spoon.", "x-of-y", {"bowl": 1, "spoon": 1},
          [["bowl", "next_to", "spoon"]]),
    # phrasings the table lacked, and two-word names a verb only looks like
    entry("A lamp on the left-hand side of a bed.", "phrasing", {"lamp": 1, "bed": 1}, [["lamp", "left_of", "bed"]]),
    entry("A bicycle is left to a bench.", "phrasing", {"bicycle": 1, "bench": 1}, [["bicycle", "left_of", "bench"]]),
    entry("A dog and a cat sit on either side of a bench.", "phrasing", {"dog": 1, "cat": 1, "bench": 1},
          [["dog", "next_to", "bench"], ["cat", "next_to", "bench"]]),
    entry("A refrigerator full of bottles.", "phrasing", {"refrigerator": 1, "bottle": [2, 5]},
          [["bottle", "in", "refrigerator"]]),
    entry("A car parked next to a fire hydrant.", "verb-as-noun", {"car": 1, "fire hydrant": 1},
          [["car", "next_to", "fire hydrant"]]),
    # a likeness is no second thing; a companion is beside; a packed drink is its container
    entry("A pillow shaped like a banana lies on a couch.", "likeness", {"pillow": 1, "couch": 1},
          [["pillow", "on", "couch"]], ["banana"]),
    entry("A woman with a dog stands next to a bus.", "companion", {"person": 1, "dog": 1, "bus": 1},
          [["person", "next_to", "bus"], ["dog", "next_to", "person"]]),
    entry("A bottled drink next to a laptop.", "x-of-y", {"bottle": 1, "laptop": 1}, [["bottle", "next_to", "laptop"]]),
    # "at" as a place, a container placed by the phrase after it, things of a container, apostrophe slips, young
    entry("A girl eats a sandwich at a table.", "phrasing", {"person": 1, "sandwich": 1, "dining table": 1},
          [["person", "next_to", "dining table"]]),
    entry("A kitten in a basket on a sofa.", "holding-container", {"cat": 1, "basket": 1, "couch": 1},
          [["cat", "in", "basket"], ["basket", "on", "couch"]]),
    entry("A basket of apples sits on a bench.", "holding-container", {"basket": 1, "apple": [2, 5], "bench": 1},
          [["apple", "in", "basket"], ["basket", "on", "bench"]]),
    entry("The dog's are playing next to a tree.", "typo", {"dog": [2, 5], "tree": 1}, [["dog", "next_to", "tree"]]),
    entry("A zebra and its baby stand near a tree.", "owner", {"zebra": 2, "tree": 1}, [["zebra", "near", "tree"]],
          ["baby"]),
    entry("A sheep and other animals stand by a fence.", "general-word", {"sheep": 1, "fence": 1},
          [["sheep", "next_to", "fence"]], ["animal"]),
    # compounds with no picture read by the part that names their kind, a railway car as the train
    entry("A teacup sits next to a laptop.", "compound", {"cup": 1, "laptop": 1}, [["cup", "next_to", "laptop"]]),
    entry("A boy holds a skate board near a bench.", "compound", {"person": 1, "skateboard": 1, "bench": 1},
          [["person", "near", "bench"]]),
    entry("A clock post stands next to a bench.", "compound", {"clock": 1, "bench": 1},
          [["clock", "next_to", "bench"]]),
    entry("An old railcar sits behind a truck.", "compound", {"train": 1, "truck": 1}, [["train", "behind", "truck"]]),
    entry("A firetruck is parked next to a fire hydrant.", "compound", {"truck": 1, "fire hydrant": 1},
          [["truck", "next_to", "fire hydrant"]]),
    entry("The kitchen was tidied and is ready.", "setting-only", {"refrigerator": 1, "oven": 1, "sink": 1}),
    entry("A quiet office on a sunny day.", "setting-only", {"dining table": 1, "chair": 1, "laptop": 1}),
]


#: Which way the text turns things (the layout's side for each), body parts counted as their owners, and owned
#: parts reported as drawn with the owner.
FACING_AND_PARTS = [
    entry("A dog looks at a cat.", "facing", {"dog": 1, "cat": 1}, facings=[["dog", "toward", "cat"]]),
    entry("A horse stares at a bicycle.", "facing", {"horse": 1, "bicycle": 1},
          facings=[["horse", "toward", "bicycle"]]),
    entry("A cow faces a red truck.", "facing", {"cow": 1, "truck": 1}, facings=[["cow", "toward", "truck"]]),
    entry("A girl waves at a bus.", "facing", {"person": 1, "bus": 1}, facings=[["person", "toward", "bus"]]),
    entry("A sheep walks towards a bench.", "facing", {"sheep": 1, "bench": 1},
          facings=[["sheep", "toward", "bench"]]),
    entry("A bear watches a bird on a rock.", "facing", {"bear": 1, "bird": 1, "rock": 1},
          [["bird", "on", "rock"]], facings=[["bear", "toward", "bird"]]),
    entry("An elephant sprays water at a zebra.", "facing", {"elephant": 1, "zebra": 1},
          facings=[["elephant", "toward", "zebra"]]),
    entry("A cat sits next to a dog, turned away from it.", "facing", {"cat": 1, "dog": 1},
          [["cat", "next_to", "dog"]], facings=[["cat", "away", "dog"]]),
    entry("A giraffe and a zebra look at each other.", "facing", {"giraffe": 1, "zebra": 1},
          facings=[["giraffe", "toward", "zebra"], ["zebra", "toward", "giraffe"]]),
    entry("A man on a bench looks to the left.", "facing", {"person": 1, "bench": 1}, [["person", "on", "bench"]],
          facings=[["person", "left"]]),
    entry("The car faces right.", "facing", {"car": 1}, facings=[["car", "right"]]),
    entry("A boy and his dog run toward a kite.", "facing", {"person": 1, "dog": 1, "kite": 1},
          facings=[["person", "toward", "kite"], ["dog", "toward", "kite"]]),
    entry("Two hands hold a cup of coffee.", "body-count", {"person": 1, "cup": 1}, not_drawn=["hands"]),
    entry("Four hands reach for a pizza.", "body-count", {"person": 2, "pizza": 1}, not_drawn=["hands"]),
    entry("Two hands are holding a baby bird.", "body-count", {"person": 1, "bird": 1}, not_drawn=["hands"]),
    entry("A pair of feet stick out from under a bed.", "body-count", {"person": 1, "bed": 1}, not_drawn=["feet"]),
    entry("A man holds a phone in his left hand.", "owned-part", {"person": 1, "cell phone": 1}, not_drawn=["hand"]),
    entry("The dog's tail hangs over a couch.", "owned-part", {"dog": 1, "couch": 1}, not_drawn=["tail"]),
    entry("A cat licks its paw beside a bowl.", "owned-part", {"cat": 1, "bowl": 1}, [["cat", "next_to", "bowl"]],
          ["paw"]),
    entry("She rests her feet on a chair.", "owned-part", {"person": 1, "chair": 1}, not_drawn=["feet"]),
]


#: Hanging from the lower part of a support; role words that imply what the person rides, stands on or carries.
HANGING_AND_ROLES = [
    entry("A swing hangs from a thick branch.", "hanging", {"swing": 1, "branch": 1},
          [["swing", "hanging_from", "branch"]]),
    entry("A monkey is hanging from a tree.", "hanging", {"monkey": 1, "tree": 1},
          [["monkey", "hanging_from", "tree"]]),
    entry("Two bats hang under a stone bridge.", "hanging", {"bat": 2, "bridge": 1},
          [["bat", "hanging_from", "bridge"]]),
    entry("A sloth dangles from a tree next to a zebra.", "hanging", {"sloth": 1, "tree": 1, "zebra": 1},
          [["sloth", "hanging_from", "tree"]]),
    entry("A cyclist stands next to a bench.", "role-instrument", {"person": 1, "bicycle": 1, "bench": 1},
          [["person", "on", "bicycle"], ["person", "next_to", "bench"]]),
    entry("A young skateboarder in the park.", "role-instrument", {"person": 1, "skateboard": 1},
          [["person", "on", "skateboard"]]),
    entry("A surfer walks along the beach.", "role-instrument", {"person": 1, "surfboard": 1},
          [["surfboard", "next_to", "person"]]),
    entry("A jockey waits next to a fence.", "role-instrument", {"person": 1, "horse": 1, "fence": 1},
          [["person", "on", "horse"]]),
    entry("A biker rides his bike past a bus.", "role-instrument", {"person": 1, "bicycle": 1, "bus": 1},
          [["person", "on", "bicycle"]]),
]


#: The language audit of issue 12 (a careful reader's labels for odd situations, counts and comparisons, quantity
#: words, compounds, containers "of" contents, mass nouns, words that name no thing, word senses, people pronouns and
#: misspelt plurals): own sentences, written beside a deterministic sample of the COCO captions. Some were read
#: wrongly before the audit ("a herd of sheep grazes" drew three 'graze', "three bananass lie" three 'lie', "a cat in
#: the shape of a vase" a vase, "everyone" one person, "a bowl of banana and ice cream" no bowl); the rest check
#: that the readings already right stay right.
AUDIT_SENTENCES = [
    entry("A horse stands on top of a small car.", "odd", {"horse": 1, "car": 1}, [["horse", "on", "car"]]),
    entry("A bear sits at a dining table next to a laptop.", "odd", {"bear": 1, "dining table": 1, "laptop": 1},
          [["bear", "next_to", "dining table"], ["bear", "next_to", "laptop"]]),
    entry("An elephant is lying in a bathtub.", "odd", {"elephant": 1, "bathtub": 1}, [["elephant", "in", "bathtub"]]),
    entry("A giraffe peeks over a refrigerator.", "odd", {"giraffe": 1, "refrigerator": 1},
          [["giraffe", "above", "refrigerator"]]),
    entry("A dog drives a truck past a fire hydrant.", "odd", {"dog": 1, "truck": 1, "fire hydrant": 1},
          [["dog", "in", "truck"], ["truck", "next_to", "fire hydrant"]]),
    entry("A zebra is standing inside a kitchen next to a sink.", "odd", {"zebra": 1, "sink": 1},
          [["zebra", "next_to", "sink"]], ["kitchen"]),
    entry("A cow is sleeping on a couch under a clock.", "odd", {"cow": 1, "couch": 1, "clock": 1},
          [["cow", "on", "couch"], ["cow", "under", "clock"]]),
    entry("A penguin sits on a motorcycle.", "odd", {"penguin": 1, "motorcycle": 1}, [["penguin", "on", "motorcycle"]]),
    entry("The number of apples is twice that of bananas; there are three bananas.", "comparison",
          {"apple": 6, "banana": 3}),
    entry("There are two plates and the number of forks is three times that of plates.", "comparison",
          {"plate": 2, "fork": 6}),
    entry("The number of dogs equals the number of cats, and there are two cats.", "comparison", {"dog": 2, "cat": 2}),
    entry("There are fewer horses than cows; there are four cows.", "comparison", {"horse": [1, 3], "cow": 4}),
    entry("There are a few birds on a bench.", "quantity", {"bird": [2, 4], "bench": 1}, [["bird", "on", "bench"]]),
    entry("A couple of cats are sleeping on a bed.", "quantity", {"cat": 2, "bed": 1}, [["cat", "on", "bed"]]),
    entry("Several umbrellas stand next to a bench.", "quantity", {"umbrella": [3, 6], "bench": 1},
          [["umbrella", "next_to", "bench"]]),
    entry("Some kites fly over a boat.", "quantity", {"kite": [2, 5], "boat": 1}, [["kite", "above", "boat"]]),
    entry("There are a number of bottles on the table.", "quantity", {"bottle": [2, 6], "dining table": 1},
          [["bottle", "on", "dining table"]]),
    entry("A handful of oranges lie next to a bowl.", "quantity", {"orange": [2, 5], "bowl": 1},
          [["orange", "next_to", "bowl"]]),
    entry("Two pieces of luggage stand by a door.", "quantity", {"suitcase": 2, "door": 1},
          [["suitcase", "next_to", "door"]]),
    entry("Three teddy bears sit on a couch.", "count", {"teddy bear": 3, "couch": 1}, [["teddy bear", "on", "couch"]]),
    entry("Four cups and two bowls are on the table, and a spoon is in each bowl.", "count",
          {"cup": 4, "bowl": 2, "dining table": 1, "spoon": 2},
          [["cup", "on", "dining table"], ["spoon", "in", "bowl"]]),
    # (no gold relation: which of the two is on the other, the sentence does not say)
    entry("Two suitcases are stacked on top of each other.", "count", {"suitcase": 2}),
    entry("A cell phone lies next to a wine glass.", "compound", {"cell phone": 1, "wine glass": 1},
          [["cell phone", "next_to", "wine glass"]]),
    entry("A tennis racket leans against a chair.", "compound", {"tennis racket": 1, "chair": 1},
          [["tennis racket", "next_to", "chair"]]),
    entry("A baseball bat is next to a baseball glove.", "compound", {"baseball bat": 1, "baseball glove": 1},
          [["baseball bat", "next_to", "baseball glove"]]),
    entry("A parking meter stands beside a car.", "compound", {"parking meter": 1, "car": 1},
          [["parking meter", "next_to", "car"]]),
    entry("A traffic light hangs above a bus.", "compound", {"traffic light": 1, "bus": 1},
          [["traffic light", "above", "bus"]]),
    entry("A toilet next to a sink and a hair drier.", "compound", {"toilet": 1, "sink": 1, "hair drier": 1},
          [["toilet", "next_to", "sink"]]),
    entry("A sandwich and a carrot are on a cutting board.", "compound",
          {"sandwich": 1, "carrot": 1, "cutting board": 1},
          [["sandwich", "on", "cutting board"], ["carrot", "on", "cutting board"]]),
    entry("A shoe shelf next to a bed.", "compound", {"shelf": 1, "bed": 1}, [["shelf", "next_to", "bed"]]),
    entry("A microwave sits above an oven.", "compound", {"microwave": 1, "oven": 1}, [["microwave", "above", "oven"]]),
    entry("A bottle of water is next to a laptop.", "x-of-y", {"bottle": 1, "laptop": 1},
          [["bottle", "next_to", "laptop"]]),
    entry("A plate of donuts sits on a counter.", "x-of-y", {"plate": 1, "donut": [2, 6], "counter": 1},
          [["plate", "on", "counter"], ["donut", "on", "plate"]]),
    entry("A vase of flowers is on a table.", "x-of-y",
          {"vase": 1, "dining table": 1}, [["vase", "on", "dining table"]]),
    entry("A bag of apples is next to a refrigerator.", "x-of-y", {"bag": 1, "apple": [2, 6], "refrigerator": 1},
          [["bag", "next_to", "refrigerator"]]),
    entry("A basket of oranges sits on a chair.", "x-of-y", {"basket": 1, "orange": [2, 6], "chair": 1},
          [["basket", "on", "chair"]]),
    entry("A slice of pizza is on a plate.", "x-of-y", {"pizza": 1, "plate": 1}, [["pizza", "on", "plate"]]),
    entry("A bowl of banana and ice cream sits on a bench.", "x-of-y",
          {"bowl": 1, "banana": 1, "ice cream": 1, "bench": 1}, [["bowl", "on", "bench"]]),
    entry("A desk with a box full of pens.", "x-of-y", {"dining table": 1, "box": 1, "pen": [2, 5]},
          [["pen", "in", "box"]]),
    entry("A sink and a shelf full of stuff.", "x-of-y", {"sink": 1, "shelf": 1}, [], ["stuff"]),
    entry("Some rice and broccoli on a plate.", "mass", {"rice": 1, "broccoli": 1, "plate": 1},
          [["broccoli", "on", "plate"]]),
    entry("A pile of luggage sits next to a bus.", "mass", {"suitcase": [2, 5], "bus": 1},
          [["suitcase", "next_to", "bus"]]),
    entry("A herd of sheep grazes near a fence.", "mass", {"sheep": [2, 6], "fence": 1}, [["sheep", "near", "fence"]]),
    entry("A flock of sheep grazes on a hill.", "mass", {"sheep": [2, 6], "hill": 1}),
    entry("A flock of birds flies over a tree.", "mass", {"bird": [2, 6], "tree": 1}, [["bird", "above", "tree"]]),
    entry("A bunch of bananas hangs above a table.", "mass", {"banana": [2, 6], "dining table": 1},
          [["banana", "above", "dining table"]]),
    entry("Spaghetti and a fork lie on a table.", "mass", {"spaghetti": 1, "fork": 1, "dining table": 1},
          [["fork", "on", "dining table"]]),
    entry("A dog in the middle of the scene.", "non-thing", {"dog": 1}, [], ["scene"]),
    entry("A snapshot of a cat on a chair.", "non-thing", {"cat": 1, "chair": 1}, [["cat", "on", "chair"]],
          ["snapshot"]),
    entry("This scene shows a bus next to a car.", "non-thing", {"bus": 1, "car": 1}, [["bus", "next_to", "car"]],
          ["scene"]),
    entry("A man looks at the scenery next to a bicycle.", "non-thing", {"person": 1, "bicycle": 1},
          [["person", "next_to", "bicycle"]], ["scenery"]),
    entry("A bus is seen in this shot.", "non-thing", {"bus": 1}, [], ["shot"]),
    entry("A man sits on a bench by the bus station.", "non-thing", {"person": 1, "bench": 1, "building": 1},
          [["person", "on", "bench"], ["person", "next_to", "building"]]),
    entry("A cat in the shape of a vase.", "likeness", {"cat": 1}, [], ["vase"]),
    entry("A lamp similar to a giraffe stands next to a bed.", "likeness", {"lamp": 1, "bed": 1},
          [["lamp", "next_to", "bed"]], ["giraffe"]),
    entry("A bat flies over a cow.", "sense", {"bat": 1, "cow": 1}, [["bat", "above", "cow"]]),
    entry("The pitcher throws a ball at a batter holding a bat.", "sense",
          {"person": 2, "ball": 1, "baseball bat": 1}),
    entry("A mouse sits next to a keyboard.", "sense", {"mouse": 1, "keyboard": 1}, [["mouse", "next_to", "keyboard"]]),
    entry("Somebody holds a kite next to a tree.", "people", {"person": 1, "kite": 1, "tree": 1},
          [["person", "next_to", "tree"]]),
    entry("Everyone sits around a dining table.", "people", {"person": [2, 6], "dining table": 1},
          [["person", "near", "dining table"]]),
    entry("A person and his dog stand by a truck.", "people", {"person": 1, "dog": 1, "truck": 1},
          [["person", "next_to", "truck"], ["dog", "next_to", "truck"]]),
    entry("A kid with a frisbee stands next to a dog.", "people", {"person": 1, "frisbee": 1, "dog": 1},
          [["person", "next_to", "dog"]]),
    entry("Someone in a hat rides a horse.", "people",
          {"person": 1, "hat": 1, "horse": 1}, [["person", "on", "horse"]]),
    entry("Two catss sit on a bench.", "typo", {"cat": 2, "bench": 1}, [["cat", "on", "bench"]]),
    entry("Three bananass lie next to an apple.", "typo", {"banana": 3, "apple": 1}, [["banana", "next_to", "apple"]]),
    entry("A few horsess graze near a barn.", "typo", {"horse": [2, 4], "barn": 1}, [["horse", "near", "barn"]]),
    entry("A pair of skis lies next to a snowboard.", "phrase", {"skis": 1, "snowboard": 1},
          [["skis", "next_to", "snowboard"]]),
    entry("A goat munching on a carrot.", "phrase", {"goat": 1, "carrot": 1}, [["goat", "next_to", "carrot"]]),
    entry("A boy holding on to a pole.", "phrase", {"person": 1, "pole": 1}, [["person", "next_to", "pole"]]),
    entry("A horse stands in the snow and some bushes.", "phrase", {"horse": 1, "bush": [2, 5]},
          [["horse", "near", "bush"]]),
    entry("Four chairs stand around a table.", "phrase", {"chair": 4, "dining table": 1},
          [["chair", "near", "dining table"]]),
]


#: Round 3 of the language audit of issue 12 (the classes it fixed: "into" of verbs that do not go inside, what the
#: hands work on resting on the work surface, a bare noun joined to its kind, a picture that hangs in the scene,
#: a compound after colours joined by "and", what is held by the one in a vehicle, an activity's thing, a capitalised
#: thing after "a", group nouns, what a vehicle carries, a verb's -ing form in a compound): own sentences, labelled
#: as a careful reader would draw them.
AUDIT3_SENTENCES = [
    entry("A boy bites into a cookie.", "into", {"boy": 1, "cookie": 1}, [["boy", "next_to", "cookie"]]),
    entry("A man speaks into a microphone next to a chair.", "into", {"man": 1, "microphone": 1, "chair": 1},
          [["man", "next_to", "microphone"]]),
    entry("A bus crashed into a pole.", "into", {"bus": 1, "pole": 1}, [["bus", "next_to", "pole"]]),
    entry("A cat bumps into a vase.", "into", {"cat": 1, "vase": 1}, [["cat", "next_to", "vase"]]),
    entry("A woman cutting a watermelon on a table.", "work-surface",
          {"woman": 1, "watermelon": 1, "dining table": 1}, [["watermelon", "on", "dining table"]]),
    entry("A man is slicing a pizza on the counter.", "work-surface", {"man": 1, "pizza": 1, "counter": 1},
          [["pizza", "on", "counter"]]),
    entry("A girl frosting a cake on a desk.", "work-surface", {"girl": 1, "cake": 1, "desk": 1},
          [["cake", "on", "desk"]]),
    entry("A boy peeling an orange on a plate.", "work-surface", {"boy": 1, "orange": 1, "plate": 1},
          [["orange", "on", "plate"]]),
    entry("A big cat and small cat sleep on a sofa.", "coordinated-kind", {"cat": 2, "sofa": 1},
          [["cat", "on", "sofa"]]),
    entry("An adult giraffe and baby giraffe near a tree.", "coordinated-kind", {"giraffe": 2, "tree": 1},
          [["giraffe", "near", "tree"]]),
    entry("A mother sheep and baby sheep in a field.", "coordinated-kind", {"sheep": 2}),
    entry("A cow and calf stand by a fence.", "coordinated-kind", {"cow": 2, "fence": 1},
          [["cow", "next_to", "fence"]]),
    entry("A sofa under a large picture.", "picture-hung", {"sofa": 1, "picture": 1}, [["sofa", "under", "picture"]]),
    entry("A framed picture above a desk.", "picture-hung", {"picture": 1, "desk": 1}, [["picture", "above", "desk"]]),
    entry("Two photos hang on the wall next to a clock.", "picture-hung", {"picture": 2, "clock": 1},
          [["picture", "next_to", "clock"]]),
    entry("A cat sits on a chair in this photo.", "picture-hung", {"cat": 1, "chair": 1}, [["cat", "on", "chair"]],
          ["photo"]),
    entry("A red and white shower curtain next to a toilet.", "compound", {"curtain": 1, "toilet": 1},
          [["curtain", "next_to", "toilet"]]),
    entry("A black and white dog bed by a sofa.", "compound", {"bed": 1, "sofa": 1}, [["bed", "next_to", "sofa"]]),
    entry("A bathroom with a striped shower curtain hanging.", "compound", {"curtain": 1}),
    entry("A blue and yellow beach umbrella on the sand.", "compound", {"umbrella": 1}),
    entry("A man sitting in a truck holding a puppy.", "held-in-vehicle", {"man": 1, "truck": 1, "dog": 1},
          [["man", "in", "truck"], ["dog", "next_to", "man"]]),
    entry("A woman in a taxi holding a bag.", "held-in-vehicle", {"woman": 1, "taxi": 1, "bag": 1},
          [["woman", "in", "taxi"], ["bag", "next_to", "woman"]]),
    entry("A girl skiing down a snowy hill.", "activity-instrument", {"girl": 1, "skis": 1, "hill": 1},
          [["girl", "on", "skis"]]),
    entry("Two men snowboarding next to a tree.", "activity-instrument", {"man": 2, "snowboard": 2, "tree": 1},
          [["man", "on", "snowboard"], ["man", "next_to", "tree"]]),
    entry("A boy is skateboarding past a bench.", "activity-instrument", {"boy": 1, "skateboard": 1, "bench": 1},
          [["boy", "on", "skateboard"]]),
    entry("A man cycling along a river.", "activity-instrument", {"man": 1, "bicycle": 1}, [["man", "on", "bicycle"]]),
    entry("A Ladder next to a house.", "capitalised", {"ladder": 1, "house": 1}, [["ladder", "next_to", "house"]]),
    entry("A Pole beside a car.", "capitalised", {"pole": 1, "car": 1}, [["pole", "next_to", "car"]]),
    entry("A Broom leans against a wall.", "capitalised", {"broom": 1}),
    entry("A heap of apples next to a basket.", "quantity", {"apple": [2, 6], "basket": 1},
          [["apple", "next_to", "basket"]]),
    entry("A fleet of buses next to a building.", "quantity", {"bus": [2, 6], "building": 1},
          [["bus", "next_to", "building"]]),
    entry("A litter of puppies sleeps in a basket.", "quantity", {"dog": [2, 6], "basket": 1},
          [["dog", "in", "basket"]]),
    entry("A batch of donuts on a plate.", "quantity", {"donut": [2, 6], "plate": 1}, [["donut", "on", "plate"]]),
    entry("A bus carrying children down a street.", "carried", {"bus": 1, "child": [2, 6]},
          [["child", "in", "bus"]]),
    entry("A boat carrying three dogs.", "carried", {"boat": 1, "dog": 3}, [["dog", "in", "boat"]]),
    entry("A truck carrying boxes.", "carried", {"truck": 1, "box": [2, 6]}, [["box", "on", "truck"]]),
    entry("An elephant carrying a boy through a river.", "carried", {"elephant": 1, "boy": 1},
          [["boy", "on", "elephant"]]),
    entry("A car in a parking spot next to a tree.", "ing-compound", {"car": 1, "tree": 1},
          [["car", "next_to", "tree"]]),
    entry("A van waits in the parking near a fence.", "ing-compound", {"van": 1, "fence": 1},
          [["van", "near", "fence"]]),
    entry("A motorcycle in a parking area.", "ing-compound", {"motorcycle": 1}),
    # (the classes fixed later in the round: labels of two words the library pictures, a thing seen in a mirror, a
    # relative clause on the nearest noun, what fills a surface, a count before joined colours, talking on a
    # phone, a "no parking" sign)
    entry("A fire extinguisher hangs next to a sink.", "pictured-compound", {"fire extinguisher": 1, "sink": 1},
          [["fire extinguisher", "next_to", "sink"]]),
    entry("Two traffic cones stand in front of a bus.", "pictured-compound", {"traffic cone": 2, "bus": 1},
          [["traffic cone", "in_front_of", "bus"]]),
    entry("A clock tower behind a tree.", "pictured-compound", {"clock tower": 1, "tree": 1},
          [["clock tower", "behind", "tree"]]),
    entry("A man shaving in a mirror.", "mirror", {"man": 1, "mirror": 1}, [["man", "in_front_of", "mirror"]]),
    entry("A boy petting his cat that is sleeping on a pillow.", "relative-clause",
          {"boy": 1, "cat": 1, "pillow": 1}, [["cat", "on", "pillow"]]),
    entry("A plate full of strawberries next to a cup.", "fills-surface", {"plate": 1, "strawberry": [2, 6], "cup": 1},
          [["strawberry", "on", "plate"], ["plate", "next_to", "cup"]]),
    entry("A tray filled with cookies on a table.", "fills-surface",
          {"tray": 1, "cookie": [2, 6], "dining table": 1}, [["cookie", "on", "tray"], ["tray", "on", "dining table"]]),
    entry("Five black and white cows stand near a barn.", "colours-count", {"cow": 5, "barn": 1},
          [["cow", "near", "barn"]]),
    entry("Several brown and white dogs play on a lawn.", "colours-count", {"dog": [3, 6]}),
    entry("A woman talking on a phone next to a car.", "phone", {"woman": 1, "cell phone": 1, "car": 1},
          [["woman", "next_to", "car"]]),
    entry("A no parking sign next to a bicycle.", "no-sign", {"sign": 1, "bicycle": 1},
          [["sign", "next_to", "bicycle"]]),
    entry("A no smoking sign above a bench.", "no-sign", {"sign": 1, "bench": 1}, [["sign", "above", "bench"]]),
]


#: Round 4 of the language audit of issue 12 (the classes it fixed: a subject the tagger calls an adjective before
#: its verb's -ing form, a sentence in capitals, clothing "with ... on", "the woods" a place, a relation phrase put
#: first after "and", "a bed of", a food's display, "side by side" with nothing after it, a parking meter called a
#: meter, a noun between a person and an activity, hair with an animal's or an unknown word before it): own
#: sentences, labelled as a careful reader would draw them.
AUDIT4_SENTENCES = [
    entry("A puppy playing with a frisbee.", "adjective-subject", {"dog": 1, "frisbee": 1}),
    entry("A kitten playing with a ball under a chair.", "adjective-subject", {"cat": 1, "ball": 1, "chair": 1}),
    entry("A puppy chasing a ball near a fence.", "adjective-subject", {"dog": 1, "ball": 1, "fence": 1}),
    entry("A kitten sleeping on a pillow.", "adjective-subject", {"cat": 1, "pillow": 1}, [["cat", "on", "pillow"]]),
    entry("A lamb standing next to a sheep.", "adjective-subject", {"sheep": 2}),
    entry("A MAN IS STANDING NEXT TO A HORSE", "capitals", {"person": 1, "horse": 1},
          [["person", "next_to", "horse"]]),
    entry("A GIRL LOOKING AT SOMETHING ON A DESK", "capitals", {"person": 1, "desk": 1}),
    entry("THREE BIRDS SITTING ON A FENCE", "capitals", {"bird": 3, "fence": 1}, [["bird", "on", "fence"]]),
    entry("A DOG LYING UNDER A TABLE", "capitals", {"dog": 1, "dining table": 1},
          [["dog", "under", "dining table"]]),
    entry("TWO CATS AMONG THE TREES", "capitals", {"cat": 2, "tree": 2}),
    # a worn thing with a picture is drawn on its wearer (app.scene.worn); clothes are only reported
    entry("A boy on a skateboard with a helmet on.", "worn-on", {"person": 1, "skateboard": 1, "helmet": 1},
          [["person", "on", "skateboard"], ["helmet", "on", "person"]]),
    entry("A girl on a bicycle with her sneakers on.", "worn-on", {"person": 1, "bicycle": 1},
          [["person", "on", "bicycle"]], ["sneakers"]),
    entry("A woman on a horse with a scarf on.", "worn-on", {"person": 1, "horse": 1}, [["person", "on", "horse"]],
          ["scarf"]),
    entry("A deer walking through the woods.", "woods-place", {"deer": 1}, [], ["woods"]),
    entry("A man with a dog in the woods.", "woods-place", {"person": 1, "dog": 1}, [], ["woods"]),
    entry("A bench stands by a tree and next to it is a bicycle.", "fronted-and",
          {"bench": 1, "tree": 1, "bicycle": 1}, [["bicycle", "next_to", "bench"]]),
    entry("A cup is on the table and near it are three apples.", "fronted-and",
          {"cup": 1, "dining table": 1, "apple": 3}, [["cup", "on", "dining table"], ["apple", "near", "cup"]]),
    entry("A girl sits on a chair and beside her is a dog.", "fronted-and", {"person": 1, "chair": 1, "dog": 1},
          [["person", "on", "chair"], ["dog", "next_to", "person"]]),
    entry("A car is parked on the road and behind it is a truck.", "fronted-and", {"car": 1, "truck": 1},
          [["truck", "behind", "car"]]),
    entry("A clock hangs on the wall and under it is a sofa.", "fronted-and", {"clock": 1, "couch": 1},
          [["couch", "under", "clock"]]),
    entry("A fish on a bed of rice.", "layer", {"fish": 1, "rice": 1}, [["fish", "on", "rice"]], ["bed"]),
    entry("A sandwich on a bed of lettuce on a plate.", "layer", {"sandwich": 1, "lettuce": 1, "plate": 1},
          [["sandwich", "on", "plate"]], ["bed"]),
    entry("A bed of tulips next to a fence.", "layer", {"tulip": [2, 6], "fence": 1}, [], ["bed"]),
    entry("A cat asleep on the bed of a child.", "layer", {"cat": 1, "bed": 1, "person": 1}, [["cat", "on", "bed"]]),
    entry("A donut display in a shop window.", "display", {"donut": [2, 6], "window": 1}, [["donut", "in", "window"]]),
    entry("An orange display at a market.", "display", {"orange": [2, 6]}),
    entry("A cake display next to a chair.", "display", {"cake": [2, 6], "chair": 1}, [["cake", "next_to", "chair"]]),
    entry("A tv display on a desk.", "display", {"tv": 1, "desk": 1}, [["tv", "on", "desk"]]),
    entry("A shelf with books standing side by side.", "reciprocal", {"shelf": 1, "book": [2, 6]},
          [["book", "on", "shelf"]]),
    entry("A plate topped with pancakes lying side by side.", "reciprocal", {"plate": 1, "pancake": [2, 6]},
          [["pancake", "on", "plate"]]),
    entry("A girl with a pony tail next to a horse.", "hair-look", {"person": 1, "horse": 1},
          [["person", "next_to", "horse"]]),
    entry("A dog side by side with a cat.", "reciprocal", {"dog": 1, "cat": 1}, [["dog", "next_to", "cat"]]),
    entry("A dog sitting near a coin meter.", "meter", {"dog": 1, "parking meter": 1},
          [["dog", "near", "parking meter"]]),
    entry("A bus parked next to a meter.", "meter", {"bus": 1, "parking meter": 1},
          [["bus", "next_to", "parking meter"]]),
    entry("A dog with mohawk hair on a sofa.", "hair-look", {"dog": 1, "couch": 1}, [["dog", "on", "couch"]]),
    entry("A bicycle locked to a meter near a car.", "meter", {"bicycle": 1, "parking meter": 1, "car": 1}),
    entry("A snake two meters long next to a rock.", "meter", {"snake": 1, "rock": 1}, [["snake", "next_to", "rock"]]),
    entry("A boy horse riding near a barn.", "activity-compound", {"person": 1, "horse": 1, "barn": 1}),
    entry("A puppy sleeping on a rug and next to it is a shoe.", "fronted-and", {"dog": 1, "rug": 1, "shoe": 1},
          [["dog", "on", "rug"], ["shoe", "next_to", "dog"]]),
    entry("A woman wind surfing near a boat.", "activity-compound", {"person": 1, "surfboard": 1, "boat": 1}, [],
          ["wind"]),
]


#: Round 5 of the language audit of issue 12, on descriptions of the unexpected (ordinary caption syntax with an
#: object word swapped for another COCO category: "a cat on a hot dog"; the classes it fixed: a compound's plural
#: read as one pair of glasses, a counted plural the tagger calls a verb, a verb after a multiword name, clothes
#: worn by an animal or a thing, an -ing form hung on a worn thing, a possessive of a thing acting, counted pairs,
#: "out of", what is cut on an odd thing, what is ridden on a surface, a look word first, a thing before an activity,
#: a pronoun of an acting thing, a bare mass word and its verb) and physically odd supports the sentence still wins
#: over: own sentences, labelled as a careful reader would draw them.
AUDIT5_SENTENCES = [
    entry("Four wine glasses next to a teddy bear.", "compound-plural", {"wine glass": 4, "teddy bear": 1},
          [["wine glass", "next_to", "teddy bear"]]),
    entry("A dog sleeping beside two wine glasses.", "compound-plural", {"dog": 1, "wine glass": 2},
          [["dog", "next_to", "wine glass"]]),
    entry("Wine glasses on top of a toaster.", "compound-plural", {"wine glass": [2, 6], "toaster": 1},
          [["wine glass", "on", "toaster"]]),
    entry("Three race microwaves near a bench.", "verb-tagged-plural", {"microwave": 3, "bench": 1},
          [["microwave", "near", "bench"]]),
    entry("Two race microwaves on a street.", "verb-tagged-plural", {"microwave": 2}),
    entry("A baseball glove lies displayed in a store.", "verb-after-name", {"baseball glove": 1}),
    entry("A hair dryer stands displayed in a window.", "verb-after-name", {"hair drier": 1, "window": 1}),
    entry("A cat in a yellow coat sitting on a bench.", "worn-by-thing", {"cat": 1, "bench": 1},
          [["cat", "on", "bench"]], ["coat"]),
    entry("A toaster in a tiny suit on a counter.", "worn-by-thing", {"toaster": 1, "counter": 1},
          [["toaster", "on", "counter"]], ["suit"]),
    entry("A horse in a striped sweater next to a car.", "worn-by-thing", {"horse": 1, "car": 1},
          [["horse", "next_to", "car"]], ["sweater"]),
    entry("A cat in a pink jacket skateboarding near a bench.", "worn-by-thing",
          {"cat": 1, "skateboard": 1, "bench": 1}, [["cat", "on", "skateboard"]], ["jacket"]),
    entry("A cat wearing a hat typing on a keyboard.", "worn-then-ing", {"cat": 1, "hat": 1, "keyboard": 1},
          [["cat", "next_to", "keyboard"]]),
    entry("A bear wearing a tie sitting on a suitcase.", "worn-then-ing", {"bear": 1, "tie": 1, "suitcase": 1},
          [["bear", "on", "suitcase"]]),
    entry("A dog with a crown skateboarding down a road.", "worn-then-ing", {"dog": 1, "crown": 1, "skateboard": 1},
          [["dog", "on", "skateboard"]]),
    entry("A giraffe wearing glasses sitting on a couch.", "worn-then-ing", {"giraffe": 1, "glasses": 1, "couch": 1},
          [["giraffe", "on", "couch"]]),
    entry("A toaster brushing her teeth at a sink.", "thing-possessive", {"toaster": 1, "sink": 1}, [], ["teeth"]),
    entry("A vase combing his hair next to a clock.", "thing-possessive", {"vase": 1, "clock": 1},
          [["vase", "next_to", "clock"]], ["hair"]),
    entry("The umbrella is washing her face.", "thing-possessive", {"umbrella": 1}, [], ["face"]),
    entry("Three pairs of skis leaning on a fence.", "counted-pairs", {"skis": 3, "fence": 1}),
    entry("Five pairs of scissors in a box.", "counted-pairs", {"scissors": 5, "box": 1}, [["scissors", "in", "box"]]),
    entry("A pair of skis on a car.", "counted-pairs", {"skis": 1, "car": 1}, [["skis", "on", "car"]]),
    entry("A giraffe peeking out of a refrigerator.", "out-of", {"giraffe": 1, "refrigerator": 1},
          [["giraffe", "in", "refrigerator"]]),
    entry("A banana sticking out of a boot.", "out-of", {"banana": 1, "boot": 1}, [["banana", "in", "boot"]]),
    entry("A flower growing out of a teapot.", "out-of", {"flower": 1, "teapot": 1}, [["flower", "in", "teapot"]]),
    entry("A horse drinking out of a bucket.", "out-of", {"horse": 1, "bucket": 1}, [["horse", "next_to", "bucket"]]),
    entry("A woman slicing a banana on a skateboard.", "cut-on", {"person": 1, "banana": 1, "skateboard": 1},
          [["banana", "on", "skateboard"]]),
    entry("A boy cutting a sandwich on a laptop.", "cut-on", {"person": 1, "sandwich": 1, "laptop": 1},
          [["sandwich", "on", "laptop"]]),
    entry("An elephant standing on a donut.", "odd-support", {"elephant": 1, "donut": 1},
          [["elephant", "on", "donut"]]),
    entry("A bus parked on a slice of cake.", "odd-support", {"bus": 1, "cake": 1}, [["bus", "on", "cake"]]),
    entry("A giraffe lying on a cell phone.", "odd-support", {"giraffe": 1, "cell phone": 1},
          [["giraffe", "on", "cell phone"]]),
    entry("Two cows sitting on a banana.", "odd-support", {"cow": 2, "banana": 1}, [["cow", "on", "banana"]]),
    entry("A truck on top of a wine glass.", "odd-support", {"truck": 1, "wine glass": 1},
          [["truck", "on", "wine glass"]]),
    entry("A refrigerator balanced on a spoon.", "odd-support", {"refrigerator": 1, "spoon": 1},
          [["refrigerator", "on", "spoon"]]),
    entry("A horse inside a microwave.", "odd-support", {"horse": 1, "microwave": 1}, [["horse", "in", "microwave"]]),
    entry("An airplane parked in a bowl.", "odd-support", {"airplane": 1, "bowl": 1}, [["airplane", "in", "bowl"]]),
    entry("A sheep riding a skateboard past a fire hydrant.", "animal-acting",
          {"sheep": 1, "skateboard": 1, "fire hydrant": 1}, [["sheep", "on", "skateboard"]]),
    entry("A zebra holding an umbrella next to a bus.", "animal-acting", {"zebra": 1, "umbrella": 1, "bus": 1},
          [["zebra", "next_to", "bus"]]),
    entry("A dog reading a book on a bed.", "animal-acting", {"dog": 1, "book": 1, "bed": 1},
          [["dog", "on", "bed"]]),
    entry("Six oranges lying on a skateboard.", "odd-count", {"orange": 6, "skateboard": 1},
          [["orange", "on", "skateboard"]]),
    entry("Three toothbrushes standing in a pizza.", "odd-count", {"toothbrush": 3, "pizza": 1},
          [["toothbrush", "in", "pizza"]]),
    entry("A giraffe riding a suitcase on a bridge.", "ridden-on", {"giraffe": 1, "suitcase": 1, "bridge": 1},
          [["giraffe", "on", "suitcase"], ["suitcase", "on", "bridge"]]),
    entry("Blurry picture of a toaster on a chair.", "look-first", {"toaster": 1, "chair": 1},
          [["toaster", "on", "chair"]], ["picture"]),
    entry("A spoon skiing and a fork snowboarding.", "activity-thing", {"spoon": 1, "fork": 1, "skis": 1,
                                                                          "snowboard": 1},
          [["spoon", "on", "skis"], ["fork", "on", "snowboard"]]),
    entry("A vase kicking a ball toward him.", "thing-pronoun", {"vase": 1, "ball": 1}),
    entry("Soup cooks in a pot next to a clock.", "mass-subject", {"soup": 1, "pot": 1, "clock": 1},
          [["soup", "in", "pot"]]),
]


#: Round 6 of the language audit of issue 12, on a fresh sample of the unexpected and errors known before it: counted
#: pairs of things two to a pair, bare plural drinking glasses of a drink, a bare state after "out of", a possessive
#: in a phrase on the verb's object or a phrase of it, a pronoun after a thing dressed as a person, a game with an
#: adjective or after its -ing verb, a verb after a multiword name tagged an adjective: own sentences, labelled as a
#: careful reader would draw them.
AUDIT6_SENTENCES = [
    entry("Two pairs of shoes beside a cat.", "counted-pairs", {"shoe": 4, "cat": 1}, [["shoe", "next_to", "cat"]]),
    entry("Three pairs of socks on a suitcase.", "counted-pairs", {"sock": 6, "suitcase": 1},
          [["sock", "on", "suitcase"]]),
    entry("A pair of boots under a bench.", "counted-pairs", {"boot": 2, "bench": 1}, [["boot", "under", "bench"]]),
    entry("Two pairs of skis against a truck.", "counted-pairs", {"skis": 2, "truck": 1}),
    entry("Glasses of wine next to a skateboard.", "drink-glasses", {"wine glass": [2, 6], "skateboard": 1},
          [["wine glass", "next_to", "skateboard"]]),
    entry("Three glasses of water on a toilet.", "drink-glasses", {"wine glass": 3, "toilet": 1},
          [["wine glass", "on", "toilet"]]),
    entry("Some glasses of beer in front of a horse.", "drink-glasses", {"wine glass": [2, 6], "horse": 1},
          [["wine glass", "in_front_of", "horse"]]),
    entry("A blurry shot of a bus, out of focus.", "out-of-state", {"bus": 1}, [], ["shot", "focus"]),
    entry("A toaster out of order on a bed.", "out-of-state", {"toaster": 1, "bed": 1}, [["toaster", "on", "bed"]],
          ["order"]),
    entry("A donut just out of reach of a cat.", "out-of-state", {"donut": 1, "cat": 1}, [], ["reach"]),
    entry("A bird flying out of sight above a boat.", "out-of-state", {"bird": 1, "boat": 1},
          [["bird", "above", "boat"]], ["sight"]),
    entry("A kite peeking out of a handbag.", "out-of-state", {"kite": 1, "handbag": 1}, [["kite", "in", "handbag"]]),
    entry("A chair holds an umbrella over her head.", "thing-possessive", {"chair": 1, "umbrella": 1},
          [["umbrella", "above", "chair"]], ["head"]),
    entry("A cow carries a backpack over his shoulder.", "thing-possessive", {"cow": 1, "backpack": 1},
          [["backpack", "above", "cow"]], ["shoulder"]),
    entry("A sink walking with a cup in her hand.", "thing-possessive", {"sink": 1, "cup": 1}, [], ["hand"]),
    entry("A broccoli in a red hat with a clock behind her.", "dressed-pronoun", {"broccoli": 1, "hat": 1,
                                                                                  "clock": 1},
          [["clock", "behind", "broccoli"]]),
    entry("A suitcase in a yellow raincoat and a chair behind him.", "dressed-pronoun", {"suitcase": 1, "chair": 1},
          [["chair", "behind", "suitcase"]], ["raincoat"]),
    entry("A bottle with glasses with a bench behind her.", "dressed-pronoun", {"bottle": 1, "glasses": 1,
                                                                               "bench": 1},
          [["bench", "behind", "bottle"]]),
    entry("A car in a tiny hat with a bird above him.", "dressed-pronoun", {"car": 1, "hat": 1, "bird": 1},
          [["bird", "above", "car"]]),
    entry("A sheep playing indoor tennis.", "game-adjective", {"sheep": 1}, [], ["tennis"]),
    entry("Two bears watching professional baseball on a tv.", "game-adjective", {"bear": 2, "tv": 1}, [],
          ["baseball"]),
    entry("A toilet playing outdoor volleyball near a tree.", "game-adjective", {"toilet": 1, "tree": 1},
          [["toilet", "near", "tree"]], ["volleyball"]),
    entry("A dog playing with a red football.", "game-adjective", {"dog": 1, "ball": 1}),
    entry("A lonely fire hydrant begs for a donut.", "verb-after-name", {"fire hydrant": 1, "donut": 1}),
    entry("A fire hydrant dances beside an elephant.", "verb-after-name", {"fire hydrant": 1, "elephant": 1},
          [["fire hydrant", "next_to", "elephant"]]),
    entry("A horse wearing a cardigan next to a car.", "worn-by-thing", {"horse": 1, "car": 1},
          [["horse", "next_to", "car"]], ["cardigan"]),
    entry("A laptop in a parka on a bench.", "worn-by-thing", {"laptop": 1, "bench": 1}, [["laptop", "on", "bench"]],
          ["parka"]),
    entry("A pizza in a tracksuit rides a bicycle.", "worn-by-thing", {"pizza": 1, "bicycle": 1},
          [["pizza", "on", "bicycle"]], ["tracksuit"]),
    entry("Four glasses of milk beside a keyboard.", "drink-glasses", {"wine glass": 4, "keyboard": 1},
          [["wine glass", "next_to", "keyboard"]]),
    entry("A zebra lifts a frisbee over her head.", "thing-possessive", {"zebra": 1, "frisbee": 1},
          [["frisbee", "above", "zebra"]], ["head"]),
]


#: Own sentences of the unexpected for the classes round 7 of the issue-12 audit fixed: a grip said "holding
#: onto", a region named by its use and a playground, a noun before "colored", things counted one by one without
#: commas, plurals listed without commas, a floor's covering in -ing, clothes "with ... on", a rider on an animal,
#: home plate, a shouted caption with a word in lower case.
AUDIT7_SENTENCES: list[dict[str, object]] = [
    entry("A giraffe holding onto a kite.", "holding-onto", {"giraffe": 1, "kite": 1},
          [["giraffe", "next_to", "kite"]]),
    entry("Two bears clinging onto a bench.", "holding-onto", {"bear": 2, "bench": 1}, [["bear", "next_to", "bench"]]),
    entry("A vase holds onto an umbrella near a bus.", "holding-onto", {"vase": 1, "umbrella": 1, "bus": 1},
          [["vase", "near", "bus"]]),
    entry("A cow in a picnic area next to a bench.", "region-by-use", {"cow": 1, "bench": 1},
          [["cow", "next_to", "bench"]], ["picnic"]),
    entry("A laptop in a seating area.", "region-by-use", {"laptop": 1}, [], ["seating"]),
    entry("Three suitcases near a boarding area.", "region-by-use", {"suitcase": 3}, [], ["boarding"]),
    entry("A horse on a slide in a playground.", "region-by-use", {"horse": 1, "slide": 1},
          [["horse", "on", "slide"]], ["playground"]),
    entry("A toilet in the playground.", "region-by-use", {"toilet": 1}, [], ["playground"]),
    entry("A dog on a banana colored sofa.", "colour-noun", {"dog": 1, "couch": 1}, [["dog", "on", "couch"]],
          ["banana"]),
    entry("A cup that is pizza colored next to a spoon.", "colour-noun", {"cup": 1, "spoon": 1},
          [["cup", "next_to", "spoon"]], ["pizza"]),
    entry("An orange-colored cat under a table.", "colour-noun", {"cat": 1, "dining table": 1},
          [["cat", "under", "dining table"]], ["orange"]),
    entry("Three kites one is red one is green and one is blue.", "one-by-one", {"kite": 3}),
    entry("Two umbrellas one is black one is yellow.", "one-by-one", {"umbrella": 2}),
    entry("A kitchen with bowls cups and a toaster.", "list-no-commas", {"bowl": [2, 6], "cup": [2, 6], "toaster": 1}),
    entry("A table with forks spoons and knives.", "list-no-commas",
          {"dining table": 1, "fork": [2, 6], "spoon": [2, 6], "knife": [2, 6]}),
    entry("A bus full of chairs benches and a bed.", "list-no-commas",
          {"bus": 1, "chair": [2, 6], "bench": [2, 6], "bed": 1},
          [["chair", "in", "bus"], ["bench", "in", "bus"], ["bed", "in", "bus"]]),
    entry("A toilet on tile flooring next to a sink.", "floor-covering", {"toilet": 1, "sink": 1},
          [["toilet", "next_to", "sink"]], ["tile"]),
    entry("A cat on wood flooring.", "floor-covering", {"cat": 1}, [], ["wood"]),
    entry("A cow with a scarf on near a bus.", "worn-with-on", {"cow": 1, "bus": 1}, [["cow", "near", "bus"]],
          ["scarf"]),
    entry("A toaster with a jacket, a scarf and boots on.", "worn-with-on", {"toaster": 1}, [],
          ["jacket", "scarf", "boots"]),
    entry("A rider on a zebra near a tree.", "rider-on-animal", {"person": 1, "zebra": 1, "tree": 1},
          [["person", "on", "zebra"]]),
    entry("A cyclist riding a cow.", "rider-on-animal", {"person": 1, "cow": 1}, [["person", "on", "cow"]]),
    entry("A dog standing at home plate.", "home-plate", {"dog": 1}, [], ["plate"]),
    entry("A batter and a catcher at home plate with a pizza.", "home-plate", {"person": 2, "pizza": 1}, [],
          ["plate"]),
    entry("A refrigerator IS SITTING NEXT TO A DOG", "shouted-lower", {"refrigerator": 1, "dog": 1},
          [["refrigerator", "next_to", "dog"]]),
    entry("THREE motorcycles PARKED IN FRONT OF A TRAIN", "shouted-lower", {"motorcycle": 3, "train": 1},
          [["motorcycle", "in_front_of", "train"]]),
    entry("A skateboard IS LOOKING AT SOMETHING", "shouted-lower", {"skateboard": 1}),
]

#: Own sentences of the eighth audit round's fixed classes (bench/data/language_audit_round8.md), each read wrongly
#: before: a multiword name that says how a worn thing looks, the setting said by the sky, a carpet, "indoor" or a
#: grass covered place, a verb in -ing tagged a noun, "his" of a thing in a person's place, a colour after
#: "colored", a plural part word after a thing's name, ice cream in its dish, being on the phone, a fruit stand.
AUDIT8_SENTENCES: list[dict[str, object]] = [
    entry("A boy in a traffic light soccer jersey next to a bench.", "worn-multiword-pattern",
          {"person": 1, "bench": 1}, [["person", "next_to", "bench"]], ["jersey"]),
    entry("A giraffe in a teddy bear costume.", "worn-multiword-pattern", {"giraffe": 1}, [], ["costume"]),
    entry("A cat wearing a hot dog sweater on a sofa.", "worn-multiword-pattern", {"cat": 1, "couch": 1},
          [["cat", "on", "couch"]], ["sweater"]),
    entry("Three umbrellas flying in the sky.", "sky-outdoors", {"umbrella": 3}),
    entry("A bed under a cloudy sky.", "sky-outdoors", {"bed": 1}),
    entry("Two suitcases sit on a carpet floor.", "room-covering", {"suitcase": 2}),
    entry("A horse standing on the carpet next to a chair.", "room-covering", {"horse": 1, "chair": 1},
          [["horse", "next_to", "chair"]]),
    entry("An indoor market with oranges.", "room-covering", {"orange": [2, 6]}),
    entry("Two laptops standing on a grass covered hill.", "grass-covered", {"laptop": 2, "hill": 1},
          [["laptop", "on", "hill"]], ["grass"]),
    entry("A remote riding a toaster down a hill.", "ing-verb-as-noun", {"remote": 1, "toaster": 1, "hill": 1},
          [["remote", "on", "toaster"]]),
    entry("A remote riding a bear.", "ing-verb-as-noun", {"remote": 1, "bear": 1}, [["remote", "on", "bear"]]),
    entry("A banana with his hand on a bench.", "thing-possessive", {"banana": 1, "bench": 1},
          [["banana", "on", "bench"]], ["hand"]),
    entry("A vase standing up posing for a picture with his cup.", "thing-possessive", {"vase": 1, "cup": 1}, [],
          ["picture"]),
    entry("A kite colored red on a table.", "colour-after-colored", {"kite": 1, "dining table": 1},
          [["kite", "on", "dining table"]], ["red"]),
    entry("A dog colored orange next to a bench.", "colour-after-colored", {"dog": 1, "bench": 1},
          [["dog", "next_to", "bench"]], ["orange"]),
    entry("A bird looking at the clock hands.", "part-plural", {"bird": 1, "clock": 1}, [], ["hands"]),
    entry("A cat on the bus sides.", "part-plural", {"cat": 1, "bus": 1}, [["cat", "on", "bus"]]),
    entry("An ice cream sundae on a table.", "ice-cream-dish", {"ice cream": 1, "dining table": 1},
          [["ice cream", "on", "dining table"]]),
    entry("Two ice cream sundaes next to a cup.", "ice-cream-dish", {"ice cream": 2, "cup": 1},
          [["ice cream", "next_to", "cup"]]),
    entry("A bear licking an ice cream cone.", "ice-cream-dish", {"bear": 1, "ice cream": 1}),
    entry("A man walking on his cell phone.", "on-the-phone", {"person": 1, "cell phone": 1},
          [["cell phone", "next_to", "person"]]),
    entry("A woman on the phone in a park.", "on-the-phone", {"person": 1, "cell phone": 1},
          [["cell phone", "next_to", "person"]]),
    entry("A toaster talking on a cell phone.", "on-the-phone", {"toaster": 1, "cell phone": 1},
          [["cell phone", "next_to", "toaster"]]),
    entry("A man next to a fruit stand.", "fruit-stand", {"person": 1, "apple": [0, 3], "banana": [0, 3],
                                                         "orange": [0, 3]}, [], ["stand"]),
]

#: Own sentences of the ninth audit round's fixed classes (bench/data/language_audit_round9.md), each read wrongly
#: before: a number before a unit of measure, "a foot long", what is competed for, a flying thing "with" a support,
#: talking on a seat, a picture spelt as two words, a pronoun in a person's place, a participle after a seat, "his"
#: after what a thing has "with" it, a thing in one's hands, a flavour before a food, a role posed as, a land form
#: or "the wild" as the setting, a noun before "type".
AUDIT9_SENTENCES: list[dict[str, object]] = [
    entry("A seven foot tall giraffe next to a bus.", "measure-unit", {"giraffe": 1, "bus": 1},
          [["giraffe", "next_to", "bus"]]),
    entry("A woman holding a two liter bottle.", "measure-unit", {"person": 1, "bottle": 1},
          [["bottle", "next_to", "person"]]),
    entry("A foot long hot dog on a bench.", "measure-unit", {"hot dog": 1, "bench": 1},
          [["hot dog", "on", "bench"]]),
    entry("Three zebras fighting for control of a frisbee.", "abstract-noun", {"zebra": 3, "frisbee": 1}, [],
          ["control"]),
    entry("A sofa on a lawn with a flying kite.", "flying-with", {"couch": 1, "kite": 1}),
    entry("Two men talking on a bench in a park.", "talk-on-seat", {"person": 2, "bench": 1},
          [["person", "on", "bench"]]),
    entry("A dog lying next to a book shelf.", "two-word-picture", {"dog": 1, "bookshelf": 1},
          [["dog", "next_to", "bookshelf"]]),
    entry("A suitcase stands on a street while a woman waits behind her.", "pronoun-stand-in",
          {"suitcase": 1, "person": 1}, [["person", "behind", "suitcase"]]),
    entry("Children sitting at tables eating cake.", "participle-after-seat",
          {"person": [2, 6], "dining table": [2, 6], "cake": [1, 6]}),
    entry("A vase with a remote up to his ear.", "thing-possessive", {"vase": 1, "remote": 1}, [], ["ear"]),
    entry("A girl with a kitten in her arms.", "in-ones-hands", {"person": 1, "cat": 1}, [["cat", "next_to", "person"]],
          ["arms"]),
    entry("Chocolate and glazed donuts in a box.", "flavour-before-food", {"donut": 2, "box": 1},
          [["donut", "in", "box"]]),
    entry("A cat posing as a chef on a chair.", "role-posed-as", {"cat": 1, "chair": 1}, [["cat", "on", "chair"]],
          ["chef"]),
    entry("Two toasters flying above a snowy mountain.", "landform-setting", {"toaster": 2, "mountain": 1},
          [["toaster", "above", "mountain"]]),
    entry("A bear type chair in a room.", "kind-before-type", {"chair": 1}),
]


def main() -> None:
    rng = random.Random(20261217)
    items = (templated(rng) + HAND_WRITTEN + LANGUAGE_READING + FACING_AND_PARTS + HANGING_AND_ROLES
             + AUDIT_SENTENCES + AUDIT3_SENTENCES + AUDIT4_SENTENCES + AUDIT5_SENTENCES
             + AUDIT6_SENTENCES + AUDIT7_SENTENCES + AUDIT8_SENTENCES + AUDIT9_SENTENCES)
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
