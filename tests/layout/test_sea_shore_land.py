"""On the sea shore, things on land stand on the sand, clear of the waterline, and boats float in the sea (visual
audit, round 3: a tree, a bench, a bus at the beach stood with their foot on the strip of sand just under the water
and read as in it)."""

from __future__ import annotations

import pytest

from app.layout.kinds import WATER_BAND
from app.pipeline import Pipeline

#: The sand shows at least this much (canvas heights) between the waterline and a land thing's foot.
SAND_SHOWN = 0.06

ON_THE_SAND = [
    ("a tree on the beach", ["tree_1"]),
    ("a bench by the sea", ["bench_1"]),
    ("a car parked on the sand by the sea", ["car_1"]),
    ("a dog runs on the beach", ["dog_1"]),
    ("a chair on the beach near the ocean", ["chair_1"]),
    ("a boat on the sea next to a palm tree", ["palm_tree_1"]),
]


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


@pytest.mark.parametrize(("text", "land"), ON_THE_SAND)
@pytest.mark.parametrize("seed", range(3))
def test_land_things_stand_on_the_sand(pipeline: Pipeline, text: str, land: list[str], seed: int) -> None:
    _, lay = pipeline.plan(text, seed)
    assert lay.context == "sea shore"
    waterline = WATER_BAND[2]
    for i in land:
        x, y, w, h = lay.object(i).box
        assert y + h >= waterline + SAND_SHOWN, (text, seed, i, y + h)
    for o in lay.objects:
        if o.label == "boat":  # in the sea
            assert WATER_BAND[0] - 1e-6 <= o.box[1] + o.box[3] <= WATER_BAND[2] + 1e-6, (text, seed, o.box)
