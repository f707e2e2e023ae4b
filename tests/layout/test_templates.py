"""A two-object template with one explicit relation never fails (issue "Scene fidelity").

Random pairs of COCO's 80 categories in each NSR-1K template ("a X to the left of a Y", "on top of", "under",
"next to"), checked with LayoutGPT's direction rule (the direction from Y's box centre to X's within 45 degrees
of the named one) and with the layout's own predicates."""

from __future__ import annotations

import random

import pytest

from app.language.lexicon import canonical_label
from app.pipeline import Pipeline

COCO = ("person bicycle car motorcycle airplane bus train truck boat traffic_light fire_hydrant stop_sign "
        "parking_meter bench bird cat dog horse sheep cow elephant bear zebra giraffe backpack umbrella handbag "
        "tie suitcase frisbee skis snowboard kite baseball_bat baseball_glove skateboard surfboard tennis_racket "
        "bottle wine_glass cup fork knife spoon bowl banana apple sandwich orange broccoli carrot hot_dog pizza "
        "donut cake chair couch potted_plant bed dining_table toilet tv laptop mouse remote keyboard cell_phone "
        "microwave oven toaster sink refrigerator book clock vase scissors teddy_bear hair_drier toothbrush")
CATEGORIES = [c.replace("_", " ") for c in COCO.split()]
TEMPLATES = {(-1.0, 0.0): "{a} {x} to the left of {b} {y}", (1.0, 0.0): "{a} {x} to the right of {b} {y}",
             (0.0, -1.0): "{a} {x} on top of {b} {y}", (0.0, 1.0): "{a} {x} under {b} {y}",
             None: "{a} {x} next to {b} {y}"}


def _article(word: str) -> str:
    return "an" if word[0] in "aeiou" else "a"


def _direction_ok(direction: tuple[float, float] | None, c1: tuple[float, float], c2: tuple[float, float]) -> bool:
    dx, dy = c1[0] - c2[0], c1[1] - c2[1]
    norm = (dx * dx + dy * dy) ** 0.5
    dirs = [(-1.0, 0.0), (1.0, 0.0)] if direction is None else [direction]
    return norm > 0 and any((dx * gx + dy * gy) / norm >= 0.7071 - 1e-9 for gx, gy in dirs)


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
        if ox is None or oy is None or not all(r.satisfied for r in lay.relations) or not _direction_ok(
                direction, ox.centre, oy.centre):
            failures.append((text, [(o.label, o.box) for o in lay.objects]))
    assert not failures, failures
