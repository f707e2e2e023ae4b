"""A description of a setting alone is laid out as that context with no object; one with neither an object nor a
setting is no layout. Sentences of our own."""

from __future__ import annotations

import pytest

from app.errors import SketchbotInputError
from app.language.model import Description
from app.layout import plan_layout


@pytest.mark.parametrize(("description", "context"), [
    (Description("a lonely road", (), (), context="road"), "road"),
    (Description("a bare wall", (), (), context="indoor", backdrop=("wall",)), "indoor"),
])
def test_a_setting_alone_is_laid_out_with_no_object(description, context):
    lay = plan_layout(description, seed=4)
    assert lay.context == context and lay.objects == [] and lay.relations == []
    record = lay.to_dict()
    assert record["context"] == context and record["objects"] == []


def test_out_of_doors_alone_takes_an_outdoor_context():
    lay = plan_layout(Description("a misty morning outdoors", (), (), outdoors=True, weather="fog"), seed=4)
    assert lay.context != "indoor" and lay.objects == []


def test_neither_an_object_nor_a_setting_is_no_layout():
    with pytest.raises(SketchbotInputError, match="no object and no setting"):
        plan_layout(Description("a thought", (), ()), seed=4)
