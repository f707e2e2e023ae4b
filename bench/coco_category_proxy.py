"""An automatic proxy for the held-out object label F1 on captions of unexpected situations: the COCO categories a
swapped caption names against the COCO categories of the objects the language stage extracts.

    .venv/bin/python bench/coco_category_proxy.py --seeds 5151,6262,7373 --n 300 [--raw]

For each seed, ``--n`` COCO captions (``../shared/data/coco-captions``) get one or two of their category words
swapped for other categories (:func:`language_audit.swap_categories`, as the audit's ``--swap-seed`` does: "a cat on
a couch" -> "a cat on a hot dog"). The *gold* categories of a caption are those its words name (the category words
and the library's synonyms of each, :func:`language_audit._category_words`, and the lexicon's words for people by
what they do: "a batter", "two students" are COCO persons); the *extracted* ones are the COCO categories of the
entities' labels as the library resolves them for the scene stage ("coffee table" is drawn as a table), by
:func:`coco_category`: every library label that draws one of the 80 ("tennis ball" a sports ball, "taxi" a car).
Prints each caption whose two sets differ (MISS: named, not extracted; EXTRA: extracted, not named), a tally of the
categories missed and extra, and precision, recall and F1 over the captions' category sets.

It is a proxy, not the held-out measure: a category word used as a modifier ("a sandwich bus", "a train ledge")
counts as named though a reader draws no such thing, "orange" the colour counts as the fruit, and a class word drawn
as members ("furniture": a sofa, a chair, a table) counts as extra. Read the lines; fix what a reader would call
wrong. ``--raw`` scores with the caption words and labels alone (no people by role, no label mapping beyond
``bench/fidelity.py``'s), as the first version of this proxy did, so figures can be compared with it.
"""

from __future__ import annotations

import argparse
import json
import random
import sys
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from fidelity import COCO_OF  # noqa: E402
from language_audit import _TOKEN, COCO_CATEGORIES, PERSON_LABELS, _category_words, swap_categories  # noqa: E402

from app import language  # noqa: E402
from app.errors import SketchbotInputError  # noqa: E402
from app.language import lexicon as lx  # noqa: E402
from app.pipeline import Pipeline  # noqa: E402

#: Library labels that draw a COCO category under another name, beyond ``COCO_CATEGORIES`` and ``COCO_OF``.
LABEL_CATEGORIES: dict[str, str] = {
    **dict.fromkeys(("tennis ball", "baseball", "basketball", "football", "soccer ball", "beach ball"), "sports ball"),
    "fire engine": "truck",
}  # fmt: skip
#: Caption words that name a sports ball by its game ("a tennis ball", "kicks the football").
BALL_WORDS: dict[str, tuple[str, bool]] = {
    w: ("sports ball", w.endswith("s")) for w in ("tennis ball", "soccer ball", "beach ball", "football", "basketball",
                                                  "tennis balls", "soccer balls", "footballs", "basketballs")
}


def coco_category(label: str, raw: bool = False) -> str | None:
    """The COCO category an entity of ``label`` draws, or None when it draws none."""
    of = {lab: cat for cat, (lab, _, _) in COCO_CATEGORIES.items()} | {lab: "person" for lab in PERSON_LABELS}
    of |= {lab: cat for lab, cat in COCO_OF.items() if lab not in of}
    if raw:
        return of.get(label)
    cat = of.get(label) or LABEL_CATEGORIES.get(label)
    if cat is None and lx.canonical_label(label) in PERSON_LABELS | lx.PERSON_LABELS:
        cat = "person"
    return cat if cat in COCO_CATEGORIES else None


def role_words() -> dict[str, tuple[str, bool]]:
    """The lexicon's words for a person by role or age ("batter", "students", "onlookers"), singular and plural."""
    people = {w for w, label in lx.SYNONYMS.items() if label in lx.PERSON_LABELS and " " not in w}
    out: dict[str, tuple[str, bool]] = {}
    for w in people:
        out[w] = ("person", False)
        out[w + "s"] = ("person", True)
    return out


def categories_named(text: str, words: dict[str, tuple[str, bool]]) -> set[str]:
    """The COCO categories the words of ``text`` name (two-word names first)."""
    toks = _TOKEN.findall(text)
    out: set[str] = set()
    i = 0
    while i < len(toks):
        if toks[i][:1].isalpha():
            two = f"{toks[i]} {toks[i + 2]}".lower() if i + 2 < len(toks) and toks[i + 1] == " " else ""
            if two in words:
                out.add(words[two][0])
                i += 3
                continue
            if toks[i].lower() in words:
                out.add(words[toks[i].lower()][0])
        i += 1
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", type=Path, default=ROOT.parent / "shared" / "data")
    ap.add_argument("--seeds", default="5151,6262,7373")
    ap.add_argument("--n", type=int, default=300)
    ap.add_argument("--raw", action="store_true", help="the first proxy's scoring: caption words and labels alone")
    args = ap.parse_args()
    pipe = Pipeline()
    swap_words = _category_words(pipe.library)
    gold_words = dict(swap_words) if args.raw else {**role_words(), **BALL_WORDS, **swap_words}
    path = args.data / "coco-captions" / "captions_val2014_fakecap_results.json"
    captions = [c["caption"].strip() for c in json.loads(path.read_text())]
    texts: list[str] = []
    for seed in (int(s) for s in args.seeds.split(",")):
        rng, got = random.Random(seed), 0
        for caption in random.Random(seed).sample(captions, len(captions)):
            swapped = swap_categories(caption, swap_words, rng)
            if swapped is not None:
                texts.append(swapped)
                got += 1
            if got == args.n:
                break
    parsed = language.parse_descriptions(texts, pictured=frozenset(pipe.library.label_names()))
    tp = fp = fn = fails = 0
    missed: Counter[str] = Counter()
    extra: Counter[str] = Counter()
    for text, d in zip(texts, parsed, strict=True):
        gold = categories_named(text, gold_words)
        if isinstance(d, SketchbotInputError):
            fails += 1
            fn += len(gold)
            missed.update(gold)
            print(f"FAIL {text} :: {d}")
            continue
        # the label as the scene stage draws it: the library resolves its synonyms ("coffee table" -> table)
        drawn = [e.label if args.raw else (pipe.library.resolve(e.label) or e.label) for e in d.entities]
        mine = {c for label in drawn if (c := coco_category(label, args.raw)) is not None}
        tp, fp, fn = tp + len(gold & mine), fp + len(mine - gold), fn + len(gold - mine)
        missed.update(gold - mine)
        extra.update(mine - gold)
        if gold != mine:
            miss = f"MISS {','.join(sorted(gold - mine))} " if gold - mine else ""
            more = f"EXTRA {','.join(sorted(mine - gold))} " if mine - gold else ""
            print(f"{miss}{more}:: {text} -> {sorted(e.label for e in d.entities)}")
    print("missed:", ", ".join(f"{c} {n}" for c, n in missed.most_common(12)))
    print("extra:", ", ".join(f"{c} {n}" for c, n in extra.most_common(12)))
    p, r = tp / max(tp + fp, 1), tp / max(tp + fn, 1)
    print(f"n={len(texts)} fails={fails} P={p:.3f} R={r:.3f} F1={2 * p * r / max(p + r, 1e-9):.3f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
