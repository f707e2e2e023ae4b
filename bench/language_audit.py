"""What the language stage reads from a deterministic sample of descriptions, for a careful human reader to judge.

    .venv/bin/python bench/language_audit.py [--data ../shared/data] [--n 200] [--seed 1212] [--own FILE]
    .venv/bin/python bench/language_audit.py --own bench/data/language_audit_own.txt   # the issue-12 audit

Prints, for each of ``--n`` COCO captions sampled with ``--seed`` (and each line of ``--own``, a text file of
one's own sentences), the objects the stage extracts with their counts (``(no picture)`` when the library has
none), the relation frames, the words not drawn with their reasons, and the refusal when nothing can be drawn. No
score: the reader labels what a person would draw (missed, spurious, wrong count, wrong relation, wrong reason)
and tallies the errors by class. The issue-12 audit used the defaults (seed 1212, 200 captions); its third
round a sample the earlier rounds never saw (``--seed 5656``), its fourth another one (``--seed 7878``).

``--swap-seed S`` makes the captions *unexpected* (the fifth round, ``--seed 9191 --swap-seed 9191 --own
bench/data/language_audit_own5.txt``, its own sentences of the unexpected; a second sample ``--seed 4242 --swap-seed
4242 --n 150`` checked the fixes; the sixth, ``--seed 3131 --swap-seed 3131 --own
bench/data/language_audit_own6.txt``, checked with ``--seed 6464 --swap-seed 6464 --n 150``; the seventh, ``--seed
2727 --swap-seed 2727``, its tally in ``bench/data/language_audit_round7.md``, checked with ``--seed 8383
--swap-seed 8383 --n 150``; the eighth, ``--seed 4646 --swap-seed 4646``, its tally in
``bench/data/language_audit_round8.md``, checked with ``--seed 9797 --swap-seed 9797 --n 150``; the ninth, ``--seed
5151 --swap-seed 5151``, its tally in ``bench/data/language_audit_round9.md``, checked with ``--seed 6161
--swap-seed 6161 --n 150``; the tenth, ``--seed 6868 --swap-seed 6868``, its tally in
``bench/data/language_audit_round10.md``, checked with ``--seed 7979 --swap-seed 7979 --n 150``; the eleventh,
``--seed 8181 --n 150`` plain and ``--seed 8282 --swap-seed 8282 --n 100`` swapped, with ``--n 0 --own
bench/data/language_audit_nsr11.txt`` (60 NSR-1K natural prompts) and ``--own bench/data/language_audit_own11.txt``,
its tally in ``bench/data/language_audit_round11.md``): in each, one or two
of the words that name one of COCO's 80 categories (:data:`COCO_CATEGORIES`, with the library's synonyms of each:
"couch", "bike", "guy") are swapped for another category drawn with ``random.Random(S)``, in the same number, with
"a" / "an" made to fit ("a cat on a couch" -> "a cat on a hot dog"). Captions naming no category are left out of the
sample, so ``--n`` swapped captions are drawn from the shuffled whole.
"""

from __future__ import annotations

import argparse
import json
import random
import re
import sys
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from app import language  # noqa: E402
from app.errors import SketchbotInputError  # noqa: E402
from app.pipeline import Pipeline  # noqa: E402
from app.scene.library import EmbeddedLibrary  # noqa: E402

#: COCO's 80 categories, each as the library label that draws it and the words a caption writes for it, singular
#: and plural ("sports ball" is written "ball", "dining table" "table"). The words are what a swap puts in.
COCO_CATEGORIES: dict[str, tuple[str, str, str]] = {
    "person": ("person", "person", "people"), "bicycle": ("bicycle", "bicycle", "bicycles"),
    "car": ("car", "car", "cars"), "motorcycle": ("motorcycle", "motorcycle", "motorcycles"),
    "airplane": ("airplane", "airplane", "airplanes"), "bus": ("bus", "bus", "buses"),
    "train": ("train", "train", "trains"), "truck": ("truck", "truck", "trucks"), "boat": ("boat", "boat", "boats"),
    "traffic light": ("traffic light", "traffic light", "traffic lights"),
    "fire hydrant": ("fire hydrant", "fire hydrant", "fire hydrants"),
    "stop sign": ("stop sign", "stop sign", "stop signs"),
    "parking meter": ("parking meter", "parking meter", "parking meters"), "bench": ("bench", "bench", "benches"),
    "bird": ("bird", "bird", "birds"), "cat": ("cat", "cat", "cats"), "dog": ("dog", "dog", "dogs"),
    "horse": ("horse", "horse", "horses"), "sheep": ("sheep", "sheep", "sheep"), "cow": ("cow", "cow", "cows"),
    "elephant": ("elephant", "elephant", "elephants"), "bear": ("bear", "bear", "bears"),
    "zebra": ("zebra", "zebra", "zebras"), "giraffe": ("giraffe", "giraffe", "giraffes"),
    "backpack": ("backpack", "backpack", "backpacks"), "umbrella": ("umbrella", "umbrella", "umbrellas"),
    "handbag": ("handbag", "handbag", "handbags"), "tie": ("tie", "tie", "ties"),
    "suitcase": ("suitcase", "suitcase", "suitcases"), "frisbee": ("frisbee", "frisbee", "frisbees"),
    "skis": ("skis", "pair of skis", "pairs of skis"), "snowboard": ("snowboard", "snowboard", "snowboards"),
    "sports ball": ("ball", "ball", "balls"), "kite": ("kite", "kite", "kites"),
    "baseball bat": ("baseball bat", "baseball bat", "baseball bats"),
    "baseball glove": ("baseball glove", "baseball glove", "baseball gloves"),
    "skateboard": ("skateboard", "skateboard", "skateboards"),
    "surfboard": ("surfboard", "surfboard", "surfboards"),
    "tennis racket": ("tennis racket", "tennis racket", "tennis rackets"),
    "bottle": ("bottle", "bottle", "bottles"), "wine glass": ("wine glass", "wine glass", "wine glasses"),
    "cup": ("cup", "cup", "cups"), "fork": ("fork", "fork", "forks"), "knife": ("knife", "knife", "knives"),
    "spoon": ("spoon", "spoon", "spoons"), "bowl": ("bowl", "bowl", "bowls"),
    "banana": ("banana", "banana", "bananas"), "apple": ("apple", "apple", "apples"),
    "sandwich": ("sandwich", "sandwich", "sandwiches"), "orange": ("orange", "orange", "oranges"),
    "broccoli": ("broccoli", "broccoli", "broccoli"), "carrot": ("carrot", "carrot", "carrots"),
    "hot dog": ("hot dog", "hot dog", "hot dogs"), "pizza": ("pizza", "pizza", "pizzas"),
    "donut": ("donut", "donut", "donuts"), "cake": ("cake", "cake", "cakes"), "chair": ("chair", "chair", "chairs"),
    "couch": ("sofa", "couch", "couches"), "potted plant": ("potted plant", "potted plant", "potted plants"),
    "bed": ("bed", "bed", "beds"), "dining table": ("table", "table", "tables"),
    "toilet": ("toilet", "toilet", "toilets"), "tv": ("tv", "tv", "tvs"), "laptop": ("laptop", "laptop", "laptops"),
    "mouse": ("mouse", "mouse", "mice"), "remote": ("remote", "remote", "remotes"),
    "keyboard": ("keyboard", "keyboard", "keyboards"), "cell phone": ("cell phone", "cell phone", "cell phones"),
    "microwave": ("microwave", "microwave", "microwaves"), "oven": ("oven", "oven", "ovens"),
    "toaster": ("toaster", "toaster", "toasters"), "sink": ("sink", "sink", "sinks"),
    "refrigerator": ("refrigerator", "refrigerator", "refrigerators"), "book": ("book", "book", "books"),
    "clock": ("clock", "clock", "clocks"), "vase": ("vase", "vase", "vases"),
    "scissors": ("scissors", "pair of scissors", "pairs of scissors"),
    "teddy bear": ("teddy bear", "teddy bear", "teddy bears"),
    "hair drier": ("hair drier", "hair dryer", "hair dryers"),
    "toothbrush": ("toothbrush", "toothbrush", "toothbrushes"),
}  # fmt: skip
#: Library labels a caption's person word resolves to: all of them are COCO's person.
PERSON_LABELS = frozenset({"person", "man", "woman", "boy", "girl", "child", "baby"})
#: Library synonyms that are no countable name of the thing in a caption ("a cup of coffee" keeps its coffee).
NOT_SWAPPED = frozenset({"coffee", "cutlery", "luggage", "cattle", "mobile", "engine"})
_TOKEN = re.compile(r"[A-Za-z]+|[^A-Za-z]+")
#: Word starts read with a vowel sound though spelt otherwise, and the reverse ("an hour", "a unicorn").
_AN_EXCEPTIONS = ("hour", "honest", "heir")
_A_EXCEPTIONS = ("uni", "use", "one", "eu")


def _article(word: str) -> str:
    w = word.lower()
    if w.startswith(_AN_EXCEPTIONS):
        return "an"
    if w.startswith(_A_EXCEPTIONS):
        return "a"
    return "an" if w[:1] in "aeiou" else "a"


def _category_words(library: EmbeddedLibrary) -> dict[str, tuple[str, bool]]:
    """Lower-case word or two-word phrase -> (COCO category it names, whether plural): each category's own
    words and the names and synonyms ``data/library/library.json`` gives its label (and the people labels, for
    "person"), with the plurals the library resolves back to the same label."""
    label_of = {label: cat for cat, (label, _, _) in COCO_CATEGORIES.items()}
    label_of |= {label: "person" for label in PERSON_LABELS}
    entries = json.loads((ROOT / "data" / "library" / "library.json").read_text())["labels"]
    out: dict[str, tuple[str, bool]] = {}
    for label, entry in entries.items():
        cat = label_of.get(label)
        if cat is None:
            continue
        for word in (label, *entry["synonyms"]):
            if len(word.split()) > 2 or word in out or word in NOT_SWAPPED:
                continue
            out[word] = (cat, False)
            for plural in (word + "s", word + "es", word[:-1] + "ies"):
                if plural not in out and library.resolve(plural) == label:
                    out[plural] = (cat, True)
    for cat, (_, one, many) in COCO_CATEGORIES.items():
        out[one] = (cat, False)
        out[many] = (cat, many != one)
    out |= {w: ("person", True) for w in ("people", "men", "women", "children", "kids", "guys", "ladies")}
    return out


def swap_categories(caption: str, words: dict[str, tuple[str, bool]], rng: random.Random) -> str | None:
    """``caption`` with one or two of its words naming a COCO category swapped for other categories (the number
    kept, the article before fitted), or None if it names none."""
    tokens = _TOKEN.findall(caption)
    spots: list[tuple[int, int, str, bool]] = []  # (first token, last token, category, plural)
    i = 0
    while i < len(tokens):
        if tokens[i][:1].isalpha():
            two = i + 2 < len(tokens) and tokens[i + 1] == " " and f"{tokens[i]} {tokens[i + 2]}".lower() in words
            if two:
                cat, plural = words[f"{tokens[i]} {tokens[i + 2]}".lower()]
                spots.append((i, i + 2, cat, plural))
                i += 3
                continue
            if tokens[i].lower() in words:
                cat, plural = words[tokens[i].lower()]
                spots.append((i, i, cat, plural))
        i += 1
    if not spots:
        return None
    chosen = sorted(rng.sample(spots, min(len(spots), rng.choice((1, 2)))), reverse=True)
    for first, last, cat, plural in chosen:
        new = rng.choice([c for c in COCO_CATEGORIES if c != cat])
        word = COCO_CATEGORIES[new][2 if plural else 1]
        tokens[first:last + 1] = [word]
        # the article two tokens back ("a" + " "), fitted to the new word
        if first >= 2 and tokens[first - 1] == " " and tokens[first - 2].lower() in ("a", "an"):
            art = _article(word)
            tokens[first - 2] = art.capitalize() if tokens[first - 2][0].isupper() else art
    return "".join(tokens)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", type=Path, default=ROOT.parent / "shared" / "data")
    ap.add_argument("--n", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1212)
    ap.add_argument("--own", type=Path, default=None, help="a text file of own sentences, one a line")
    ap.add_argument("--swap-seed", type=int, default=None,
                    help="swap one or two COCO category words of each caption for others drawn with this seed")
    args = ap.parse_args()
    path = args.data / "coco-captions" / "captions_val2014_fakecap_results.json"
    captions = [c["caption"].strip() for c in json.loads(path.read_text())]
    pipeline = Pipeline()
    if args.swap_seed is None:
        texts = random.Random(args.seed).sample(captions, min(args.n, len(captions)))
    else:
        words = _category_words(pipeline.library)
        rng = random.Random(args.swap_seed)
        texts = []
        for caption in random.Random(args.seed).sample(captions, len(captions)):
            swapped = swap_categories(caption, words, rng)
            if swapped is not None:
                texts.append(swapped)
            if len(texts) == args.n:
                break
    n_coco = len(texts)
    if args.own is not None:
        texts += [line.strip() for line in args.own.read_text().splitlines() if line.strip()]
    parsed = language.parse_descriptions(texts, pictured=frozenset(pipeline.library.label_names()))
    planned = pipeline.plan_many(texts, seed=0)  # for the refusals: a description nothing of which can be drawn
    for i, (text, d, lay) in enumerate(zip(texts, parsed, planned, strict=True)):
        print(f"[{'C' if i < n_coco else 'O'}{i if i < n_coco else i - n_coco:03d}] {text}")
        if isinstance(d, SketchbotInputError):
            print(f"   FAIL: {d}")
            continue
        names = {e.id: e.label for e in d.entities}
        counts = Counter(e.label for e in d.entities)
        print("   objects: " + ", ".join(f"{k} x{v}" + ("" if pipeline.library.has_label(k) else " (no picture)")
                                       for k, v in counts.items()))
        if d.frames:
            print("   relations: " + "; ".join(f"{names[f.agent]} {f.relation.value} "
                                              f"{', '.join(names[t] for t in f.themes)}" for f in d.frames))
        if d.not_drawn:
            print("   not drawn: " + "; ".join(f"{n.word}: {n.why}" for n in d.not_drawn))
        if isinstance(lay, SketchbotInputError):
            print(f"   refused: {lay}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
