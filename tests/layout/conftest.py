"""Fixtures of the layout tests (hand-built descriptions: the language stage is not needed)."""

from __future__ import annotations

import pytest

from app.language.model import Description, Entity, Relation, RelationFrame

DOG_SOFA_CHAIR = "A lovely dog sits in front of a sofa in a room. A chair is at the left side of the dog."


@pytest.fixture
def dog_sofa_chair() -> Description:
    """The dissertation's example of section 4.4.2, as the language stage reads it."""
    return Description(
        text=DOG_SOFA_CHAIR,
        entities=(Entity("dog_1", "dog", "dog", ("lovely",), 0), Entity("sofa_1", "sofa", "sofa", (), 0),
                  Entity("chair_1", "chair", "chair", (), 1)),
        frames=(RelationFrame("dog_1", Relation.IN_FRONT_OF, ("sofa_1",), "sits", sentence=0),
                RelationFrame("chair_1", Relation.LEFT_OF, ("dog_1",), "is", sentence=1)),
        context="indoor",
        sentences=("A lovely dog sits in front of a sofa in a room.", "A chair is at the left side of the dog."),
    )
