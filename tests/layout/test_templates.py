"""A two-object template with one explicit relation never fails (issue "Scene fidelity").

Random pairs of COCO's 80 categories in each NSR-1K template ("a X to the left of a Y", "on top of", "under",
"next to"), checked with LayoutGPT's direction rule (the direction from Y's box centre to X's within 45 degrees
of the named one) and with the layout's own predicates."""

from __future__ import annotations

import random

import pytest

from app.language.lexicon import canonical_label
from app.pipeline import Pipeline
from bench.fidelity import direction_ok
from tests.coco import COCO_CATEGORIES

CATEGORIES = list(COCO_CATEGORIES)
#: NSR-1K's relation names (the keys of LayoutGPT's direction rule in bench/fidelity.py) and their templates.
TEMPLATES = {"left": "{a} {x} to the left of {b} {y}", "right": "{a} {x} to the right of {b} {y}",
             "top": "{a} {x} on top of {b} {y}", "bottom": "{a} {x} under {b} {y}",
             "next to": "{a} {x} next to {b} {y}"}


def _article(word: str) -> str:
    return "an" if word[0] in "aeiou" else "a"


@pytest.mark.parametrize("seed", [0, 1])
def test_two_object_templates_never_fail(seed: int) -> None:
    rng = random.Random(seed)
    items = []
    for _ in range(250):
        x, y = rng.sample(CATEGORIES, 2)
        direction = rng.choice(list(TEMPLATES))
        items.append((TEMPLATES[direction].format(a=_article(x), x=x, b=_article(y), y=y), x, y, direction))
    layouts = Pipeline().plan_many([t for t, *_ in items], seed=seed)
    failures = []
    for (text, x, y, direction), lay in zip(items, layouts, strict=True):
        if isinstance(lay, Exception):
            failures.append((text, str(lay)))
            continue
        ox = next((o for o in lay.objects if o.label == canonical_label(x)), None)
        oy = next((o for o in lay.objects if o.label == canonical_label(y) and o is not ox), None)
        held = ox is not None and oy is not None and all(r.satisfied for r in lay.relations)
        if not held or not direction_ok(direction, ox.centre, oy.centre):
            failures.append((text, [(o.label, o.box) for o in lay.objects]))
    assert not failures, failures


ODD = ["a {x} sitting on top of a {adj} {y}", "a {x} riding a {y} next to a {z}", "a {adj} {x} inside a {y}",
       "a {x} lying under a {y}", "a {x} standing next to a {y} on a {z}", "a {x} in front of a {adj} {y}",
       "a {x} behind a {y} and a {z}", "a {x} holding a {y}", "two {x}s on a {y}", "a {x} between a {y} and a {z}",
       "a {adj} {x} on a {y} in front of a {z}", "a {x} is above a {y}"]
ADJECTIVES = ["black leather", "small", "big", "red", "wooden", "white"]


def test_odd_situations_are_drawn_as_said() -> None:
    """Captions of unexpected situations ("a cat sitting on top of a black leather hot dog"): the sentence wins
    over the prior, and the relations the layout extracts hold (the issue's bar is 95 %)."""
    rng = random.Random(11)
    texts = []
    for _ in range(300):
        x, y, z = rng.sample(CATEGORIES, 3)
        texts.append(rng.choice(ODD).format(x=x, y=y, z=z, adj=rng.choice(ADJECTIVES)))
    layouts = Pipeline().plan_many(texts, seed=0)
    assert not [t for t, lay in zip(texts, layouts, strict=True) if isinstance(lay, Exception)]
    checks = [r.satisfied for lay in layouts for r in lay.relations]
    assert len(checks) > 300 and sum(checks) / len(checks) >= 0.95, sum(checks) / len(checks)


def test_depth_of_a_carried_thing_is_its_carrier_s_and_fliers_are_judged_by_overlap() -> None:
    from app.language import parse_description
    from app.layout import plan_layout

    for text in ("A cat on a chair in front of a sofa.", "A bus behind an airplane."):
        for seed in range(3):
            lay = plan_layout(parse_description(text), seed=seed)
            assert lay.relations and all(r.satisfied for r in lay.relations), (text, seed, lay.to_dict())
    lay = plan_layout(parse_description("A cat on a chair in front of a sofa."), seed=0)
    chair, sofa = lay.object("chair_1"), lay.object("sofa_1")
    assert chair.box[1] + chair.box[3] > sofa.box[1] + sofa.box[3]  # the chair stands nearer than the sofa
