"""What one eats or works with at a table lies on the table (app.language.in_hand.used_at_table): the frames put the
eater beside the table and beside the food, and the food was drawn on the floor or in the air beside them (visual
audit round 6). Sentences of our own."""

from __future__ import annotations

import numpy as np
import pytest

from app.language import parse_description
from app.pipeline import Pipeline
from app.scene.compose import silhouette
from app.scene.generator import RESTING_SINK
from tests.scene.drawn_checks import surface_under

SENTENCES = [
    ("a family eating dinner at a table", "pizza_1", "table_1"),
    ("two children eating cake at a table", "cake_1", "table_1"),
    ("a woman working on a laptop at a desk", "laptop_1", "desk_1"),
    ("a woman using a computer at a desk", "computer_1", "desk_1"),
    ("a boy eating a pizza at the table", "pizza_1", "table_1"),
    ("a girl eating a bowl of soup at the counter", "bowl_1", "counter_1"),
    ("a man eating a pie at the counter", "pie_1", "counter_1"),
]


def drawn_bottom(pipeline: Pipeline, scene, thing: str) -> int:
    """The lowest row of the thing's drawn silhouette (px), not of its box (a picture has a margin)."""
    x, y, w, h = scene.instance(thing).box_px
    image = scene.pictures[thing]
    cut = pipeline.generator._cutouts.get(f"{image.candidate.provenance.source}:{image.key}", image.fetched, w, h)
    rows = silhouette(cut.colour, cut.line).any(axis=1)
    return y + int(np.nonzero(rows)[0].max())


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


@pytest.mark.parametrize(("text", "thing", "table"), SENTENCES)
def test_what_is_used_at_a_table_is_on_it(pipeline: Pipeline, text: str, thing: str, table: str) -> None:
    d = parse_description(text, pictured=pipeline.library.label_names())
    assert any(f.agent == thing and f.relation.value == "on" and f.themes == (table,) for f in d.frames), d.frames
    # and the one using it is still beside the table, not the thing
    assert not any(f.agent == thing and f.relation.value == "next_to" and f.themes == (table,) for f in d.frames)


@pytest.mark.parametrize(("text", "thing", "table"), SENTENCES)
@pytest.mark.parametrize("seed", range(2))
def test_what_is_used_at_a_table_is_drawn_on_its_top(pipeline: Pipeline, text: str, thing: str, table: str,
                                                     seed: int) -> None:
    state = pipeline.create(text, seed)
    scene = state.scene
    x, y, w, h = scene.instance(thing).box_px
    tx, ty, tw, th = scene.instance(table).box_px
    assert tx <= x + w / 2 <= tx + tw, (scene.instance(thing).box_px, scene.instance(table).box_px)
    gap = surface_under(pipeline, scene, thing, table) - drawn_bottom(pipeline, scene, thing)
    # resting on its top: neither floating above it nor standing on the floor in front of it
    assert -max(3, int((RESTING_SINK + 0.02) * h)) <= gap <= max(2, int(0.02 * h)), gap
    assert all(r.satisfied for r in state.layout.relations), state.layout.relations


@pytest.mark.parametrize(("text", "thing", "table"), [
    ("a man eating a sandwich at a table", "sandwich_1", "table_1"),  # in his hand
    ("a girl playing with a dog at a table", "dog_1", "table_1"),  # animate: beside
    ("a man eating a pizza next to a table", "pizza_1", "table_1"),  # not "at"
    ("a boy eating from a bowl on the floor at a table", "bowl_1", "table_1"),  # placed already
])
def test_what_is_held_animate_or_placed_is_not_put_on_the_table(pipeline: Pipeline, text: str, thing: str,
                                                               table: str) -> None:
    d = parse_description(text, pictured=pipeline.library.label_names())
    assert not any(f.agent == thing and f.relation.value == "on" and f.themes == (table,) for f in d.frames), d.frames
