"""Shared fixtures of the scene tests: hand-made layouts, so the scene stage is tested on its own."""

from __future__ import annotations

import pytest

from app.language.model import Description, Relation, RelationFrame
from app.layout.model import Layout
from app.scene import EmbeddedLibrary, SceneGenerator
from tests.scene.scene_inputs import make_scene_input

DOG_SOFA_TEXT = "A lovely dog sits in front of a sofa in a room. A chair is at the left side of the dog."


@pytest.fixture(scope="session")
def library() -> EmbeddedLibrary:
    return EmbeddedLibrary.default()


@pytest.fixture
def dog_sofa() -> tuple[Layout, Description]:
    frames = (
        RelationFrame("dog_1", Relation.IN_FRONT_OF, ("sofa_1",)),
        RelationFrame("chair_1", Relation.LEFT_OF, ("dog_1",)),
    )
    return make_scene_input(
        [("sofa_1", "sofa", (0.35, 0.35, 0.45, 0.4), 0), ("dog_1", "dog", (0.45, 0.5, 0.25, 0.35), 1),
         ("chair_1", "chair", (0.08, 0.4, 0.2, 0.45), 0)],
        frames, text=DOG_SOFA_TEXT, properties={"dog_1": ("lovely",)},
    )


@pytest.fixture
def generator(library: EmbeddedLibrary) -> SceneGenerator:
    return SceneGenerator([library], library=library)
