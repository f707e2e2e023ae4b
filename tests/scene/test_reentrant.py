"""One generator serves several calls at once: a call's state is its own, so threads need no lock around it."""

from __future__ import annotations

import threading
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from functools import partial
from typing import TypeVar

import pytest

from app.language.model import Description, EditCommand, EditKind, Relation, RelationFrame
from app.layout.model import Layout
from app.scene import EmbeddedLibrary, SceneGenerator
from tests.scene.scene_inputs import make_scene_input

T = TypeVar("T")
ROUNDS = 3

Case = tuple[Layout, Description, EditCommand]


@pytest.fixture
def cases(dog_sofa: tuple[Layout, Description]) -> list[Case]:
    # no label in common: neither call can find a picture the other verified, so even the traces must agree
    garden = make_scene_input(
        [("tree_1", "tree", (0.55, 0.15, 0.3, 0.6), 0), ("cat_1", "cat", (0.2, 0.5, 0.2, 0.25), 1),
         ("bird_1", "bird", (0.25, 0.1, 0.1, 0.08), 2)],
        (RelationFrame("cat_1", Relation.LEFT_OF, ("tree_1",)), RelationFrame("bird_1", Relation.ABOVE, ("cat_1",))),
        context="rural field",
    )
    return [(*dog_sofa, EditCommand(EditKind.ZOOM_IN, "make the dog bigger", "dog_1")),
            (*garden, EditCommand(EditKind.ADD, "add a ball", "ball"))]


def _generate_and_edit(g: SceneGenerator, case: Case, seed: int) -> tuple:
    layout, desc, command = case
    scene = g.generate(layout, desc, seed=seed)
    edited, edited_layout = g.apply_edit(scene, layout, desc, command, seed=seed)
    return (scene.raster.tobytes(), scene.preview.tobytes(), edited.raster.tobytes(), edited.preview.tobytes(),
            scene.trace + edited.trace, [i.to_dict() for i in edited.instances], edited_layout.to_dict())


def _at_once(calls: list[Callable[[], T]]) -> list[T]:
    """The calls in threads, released together."""
    start = threading.Barrier(len(calls))

    def released(call: Callable[[], T]) -> T:
        start.wait()
        return call()

    with ThreadPoolExecutor(len(calls)) as pool:
        return list(pool.map(released, calls))


def test_two_generations_at_once_give_the_bytes_of_two_in_turn(library: EmbeddedLibrary, cases: list[Case]) -> None:
    in_turn = SceneGenerator([library], library=library)
    expected = [_generate_and_edit(in_turn, case, seed) for seed, case in enumerate(cases)]
    for _ in range(ROUNDS):
        shared = SceneGenerator([library], library=library)
        calls = [partial(_generate_and_edit, shared, case, seed) for seed, case in enumerate(cases)]
        assert _at_once(calls) == expected


def test_the_counters_shown_are_one_whole_calls(library: EmbeddedLibrary, cases: list[Case]) -> None:
    alone = []
    for seed, (layout, desc, _) in enumerate(cases):
        g = SceneGenerator([library], library=library)
        g.generate(layout, desc, seed=seed)
        alone.append(g.stats)
    assert alone[0] != alone[1]
    for _ in range(ROUNDS):
        shared = SceneGenerator([library], library=library)
        _at_once([partial(shared.generate, layout, desc, seed=seed) for seed, (layout, desc, _) in enumerate(cases)])
        assert shared.stats in alone  # the last call to finish, not the sum of both
