"""Context inference, eq. 4.5-4.6 (dissertation section 4.4.2).

``P(context | object_1:m) = prod_i P(context | object_i)`` over :data:`app.language.model.CONTEXTS`; the
context that maximises it is chosen, unless the description names one (an explicit context wins).

``P(context | object)`` comes from the counts of eq. 4.6 (``count(object in context)``, ``count(context)``)
that ``scripts/train_priors.py`` reads from real COCO captions into ``data/priors/context.json``. With
only a few captions per object the estimate is smoothed towards the context prior
``P(c) = count(c) / sum count``:

    P(c | o) = (count(o in c) + alpha * P(c)) / (count(o) + alpha)

so an object never seen in a context does not veto it, and an unknown object contributes P(c). Ties go to
the earlier context in CONTEXTS.
"""

from __future__ import annotations

import functools
import json
import math
from collections.abc import Iterable
from dataclasses import dataclass

from app.errors import SketchbotError
from app.language.lexicon import OFF_THE_SHORE_WEATHERS
from app.language.model import CONTEXTS
from app.layout.kinds import WATER_LABELS
from app.layout.priors import PRIORS_DIR

#: Objects that do not fit indoors whatever the captions say (a handful of captions cannot tell that a bus is
#: never in a room): eq. 4.5's product gets a factor OUTDOOR_INDOOR_FACTOR on indoor per such object.
OUTDOOR_ONLY: frozenset[str] = frozenset({
    "bus", "truck", "train", "car", "taxi", "police car", "ambulance", "fire engine", "tram", "tractor", "boat",
    "ship", "airplane", "helicopter", "house", "building", "castle", "school", "hospital", "tree", "palm tree",
    "pine tree", "apple tree", "mountain", "elephant", "giraffe", "cow", "horse", "sheep", "zebra", "camel",
    "kangaroo", "whale", "dolphin", "shark", "deer", "lion", "tiger", "bear", "goat", "pig", "donkey",
    "traffic light", "stop sign", "fire hydrant", "parking meter", "fountain", "tent", "cloud", "sun", "moon",
    "rainbow", "kite", "bridge", "bus stop", "snowman", "barn", "tower", "lighthouse", "rocket", "frog", "crocodile",
    "penguin", "polar bear", "swing", "slide", "sandbox",
})
OUTDOOR_INDOOR_FACTOR = 0.05
#: Furniture and appliances of a room, whatever a few captions say (a bed has 4 captions, one of them at a beach:
#: "two men lying on a bed" was drawn on the sand, the men's many beach captions outweighing it): eq. 4.5's
#: product gets INDOOR_OUTDOOR_FACTOR on every outdoor context per such object. It is milder than
#: OUTDOOR_INDOOR_FACTOR: a bed may be carried out, a bus is never in a room, so in "a refrigerator behind a stop
#: sign" the street wins. A context the text names still wins ("a bed in a field").
INDOOR_ONLY: frozenset[str] = frozenset({
    "bed", "sofa", "toilet", "bathtub", "refrigerator", "oven", "microwave", "toaster", "fireplace", "bookshelf",
    "washing machine", "urinal",
})
INDOOR_OUTDOOR_FACTOR = 0.2
#: Things that are only ever on or in water: of the contexts only the sea shore draws water, so eq. 4.5's product
#: gets WATER_FACTOR on every other context per such thing (COCO's few captions of boats put them in cities and
#: fields as often as at sea: "a boat" was drawn on a meadow; a tree's prior still outweighs it). A fish may
#: be in a bowl or an aquarium, a surfboard carried down a street: the floating things of the sea band but those.
#: A context the text names still wins.
WATER_ONLY: frozenset[str] = WATER_LABELS - {"surfboard", "fish", "octopus"}
WATER_CONTEXT = "sea shore"
WATER_FACTOR = 0.01


@dataclass(frozen=True)
class ContextPrior:
    context_counts: dict[str, int]
    object_counts: dict[str, dict[str, int]]
    alpha: float = 1.0

    @classmethod
    @functools.cache
    def default(cls) -> ContextPrior:
        path = PRIORS_DIR / "context.json"
        if not path.exists():
            raise SketchbotError(f"context priors missing: {path}; run scripts/train_priors.py")
        d = json.loads(path.read_text())
        return cls(d["context_counts"], d["object_counts"], float(d.get("alpha", 1.0)))

    def prior(self) -> dict[str, float]:
        total = sum(self.context_counts.get(c, 0) for c in CONTEXTS) + len(CONTEXTS)
        return {c: (self.context_counts.get(c, 0) + 1) / total for c in CONTEXTS}

    def p_context_given_object(self, label: str) -> dict[str, float]:
        """Smoothed P(context | object) of the module docstring."""
        pc = self.prior()
        counts = self.object_counts.get(label.lower(), {})
        n = sum(counts.values())
        return {c: (counts.get(c, 0) + self.alpha * pc[c]) / (n + self.alpha) for c in CONTEXTS}

    def scores(self, labels: Iterable[str], outdoors: bool = False, weather: str | None = None) -> dict[str, float]:
        """Normalised log P(context | objects) (eq. 4.5) for every context. ``outdoors``: the text says the scene
        is outside (the weather): indoor gets the factor an outdoor object gives it (a sofa still outweighs the
        rain: "a cat sleeps on a sofa while it rains" is in a room). ``weather``: rain or snow
        (:data:`~app.language.lexicon.OFF_THE_SHORE_WEATHERS`) give the sea shore the same factor: the text says
        nothing of the sea, and an umbrella in the rain is no beach parasol (a boat still takes the scene there)."""
        logp = dict.fromkeys(CONTEXTS, 0.0)
        if outdoors:
            logp["indoor"] += math.log(OUTDOOR_INDOOR_FACTOR)
        if weather in OFF_THE_SHORE_WEATHERS:
            logp[WATER_CONTEXT] += math.log(OUTDOOR_INDOOR_FACTOR)
        for lab in labels:
            p = self.p_context_given_object(lab)
            for c in CONTEXTS:
                logp[c] += math.log(p[c])
            if lab.lower() in OUTDOOR_ONLY:  # a bus, a cow, a castle do not fit in a room
                logp["indoor"] += math.log(OUTDOOR_INDOOR_FACTOR)
            if lab.lower() in INDOOR_ONLY:  # a bed, a sofa, an oven are in a room
                for c in CONTEXTS:
                    if c != "indoor":
                        logp[c] += math.log(INDOOR_OUTDOOR_FACTOR)
            if lab.lower() in WATER_ONLY:  # a boat, a whale need water
                for c in CONTEXTS:
                    if c != WATER_CONTEXT:
                        logp[c] += math.log(WATER_FACTOR)
        m = max(logp.values())
        z = m + math.log(sum(math.exp(v - m) for v in logp.values()))
        return {c: logp[c] - z for c in CONTEXTS}


def infer_context(labels: Iterable[str], explicit: str | None = None,
                  prior: ContextPrior | None = None, outdoors: bool = False,
                  weather: str | None = None) -> tuple[str, dict[str, float]]:
    """The context of a scene and log P(context | objects) per context (eq. 4.5).

    ``explicit`` (the description's own context) wins when given; the scores are reported either way.
    ``outdoors``: the text says the scene is outside (the weather, "outdoors"), so it is not a room; ``weather``:
    the weather it names, rain and snow keep it off the beach.
    """
    scores = (prior or ContextPrior.default()).scores(labels, outdoors, weather)
    if explicit is not None:
        return explicit, scores
    best = max(CONTEXTS, key=lambda c: (scores[c], -CONTEXTS.index(c)))
    return best, scores
