"""The learned box prior (data/priors/boxes.json, scripts/train_priors.py::train_boxes): learned from a small
fixture, backs off from pair to role, category, group and global, deterministic, and only breaks ties."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from app.language.model import Description, Entity, Relation, RelationFrame
from app.layout.drm import Constraint
from app.layout.placement import plan_layout
from app.layout.priors import PRIORS_DIR, BoxPrior, SpatialPriors, box_roles
from scripts.train_priors import train_boxes


def _item(relation: str, a: tuple[str, list[float]], b: tuple[str, list[float]]) -> dict:
    return {"obj1": [a[0], a[1]], "obj2": [b[0], b[1]], "relation": relation}


#: Four prompts: cats on beds (twice), a cat left of a dog, a cup next to a laptop; boxes (x, y, w, h).
FIXTURE = [
    _item("top", ("cat", [0.3, 0.1, 0.4, 0.4]), ("bed", [0.0, 0.3, 1.0, 0.6])),
    _item("top", ("cat", [0.4, 0.2, 0.4, 0.4]), ("bed", [0.1, 0.4, 0.8, 0.6])),
    _item("left", ("cat", [0.0, 0.5, 0.2, 0.2]), ("dog", [0.6, 0.4, 0.3, 0.4])),
    _item("next to", ("cup", [0.1, 0.5, 0.1, 0.2]), ("laptop", [0.3, 0.3, 0.5, 0.5])),
]


def test_learned_means_per_level() -> None:
    data = train_boxes(FIXTURE)
    assert data["prompts"] == 4 and data["global"]["n"] == 8
    cat = data["categories"]["cat"]
    assert cat["n"] == 3
    # cx of the three cats: 0.5, 0.6, 0.1
    assert cat["mean"][0] == pytest.approx(0.4, abs=1e-4)
    assert data["roles"]["cat|upper"]["n"] == 2 and data["roles"]["cat|left"]["n"] == 1
    assert data["roles"]["dog|right"]["n"] == 1 and data["roles"]["laptop|beside"]["n"] == 1
    # pairs need two boxes: the cats on beds are kept, the cat left of a dog is not
    assert set(data["pairs"]) == {"cat|upper|bed", "bed|lower|cat"}


def test_back_off_and_smoothing() -> None:
    prior = BoxPrior(train_boxes(FIXTURE))
    pair = prior.target("cat", "upper", "bed")
    role = prior.target("cat", "upper")
    cat = prior.target("cat")
    assert (pair.level, role.level, cat.level) == ("pair", "role", "category")
    assert pair.n == role.n == cat.n == 3
    # the two cats on beds are centred at 0.5 and 0.6 (0.55): each level is pulled towards the one above it
    assert cat.cx < role.cx < 0.55 and cat.cx < pair.cx < 0.55
    assert prior.target("cat", "upper", "sofa").level == "role"  # no such pair
    assert prior.target("cat", "lower").level == "category"  # no such role
    # an animal never seen backs off to the animals' box (cat and dog), an unknown group to the global box
    lion = prior.target("lion")
    assert lion.level == "group" and lion.n == 0
    assert prior.target("spaceship").level in ("group", "global")
    # synonyms of the language stage share the category ("couch" is "sofa"; "desk" is filed as a dining table)
    assert BoxPrior.category("couch") == "sofa" and BoxPrior.category("desk") == "dining table"


def test_training_is_deterministic() -> None:
    assert json.dumps(train_boxes(FIXTURE), sort_keys=True) == json.dumps(train_boxes(list(FIXTURE)), sort_keys=True)


def test_roles_from_constraints() -> None:
    cons = [Constraint("cup", Relation.ON, ("table",), 0), Constraint("cat", Relation.LEFT_OF, ("table",), 1)]
    assert box_roles("cup", cons) == ("upper", "table")
    assert box_roles("table", cons) == ("lower", "cup")  # its first relation as a theme
    assert box_roles("cat", cons) == ("left", "table")
    assert box_roles("lamp", cons) == (None, None)


def test_shipped_box_prior_is_loaded() -> None:
    assert (PRIORS_DIR / "boxes.json").exists()
    boxes = SpatialPriors.default().boxes
    assert boxes is not None and boxes.target("cat").n > 50
    # a bed under a cat is wider than the cat on it, and lower in the picture
    cat, bed = boxes.target("cat", "upper", "bed"), boxes.target("bed", "lower", "cat")
    assert bed.w > cat.w and bed.cy > cat.cy


def test_a_contrary_prior_only_breaks_ties() -> None:
    """A box prior that wants the dog on the right of the car cannot move it there: "left of" holds."""
    shipped = SpatialPriors.default()
    contrary = train_boxes([_item("right", ("dog", [0.75, 0.5, 0.2, 0.3]), ("car", [0.05, 0.4, 0.5, 0.4]))] * 3)
    priors = SpatialPriors(shipped.data, {"aspects": shipped.drawn_aspects}, contrary)
    d = Description(
        text="a dog to the left of a car",
        entities=(Entity("dog", "dog", "dog", (), 0), Entity("car", "car", "car", (), 0)),
        frames=(RelationFrame("dog", Relation.LEFT_OF, ("car",), "is", sentence=0),),
        sentences=("a dog to the left of a car",),
    )
    for seed in range(3):
        lay = plan_layout(d, seed=seed, priors=priors)
        assert all(r.satisfied for r in lay.relations)
        assert lay.object("dog").centre[0] < lay.object("car").centre[0]
    # deterministic for a seed
    assert plan_layout(d, seed=1, priors=priors).objects == plan_layout(d, seed=1, priors=priors).objects


def test_the_bench_folds_split_by_a_stable_hash(tmp_path: Path) -> None:
    from bench.box_folds import fold_of

    folds = [fold_of({"id": i}) for i in range(200)]
    assert folds == [fold_of({"id": i}) for i in range(200)] and 70 < sum(folds) < 130
