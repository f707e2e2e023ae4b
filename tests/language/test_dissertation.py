"""The dissertation's own examples (section 4.4.1, Fig. 4.3; section 2.5.2.2), read exactly."""

from __future__ import annotations

from app.language import Relation, parse_description


def _frames(desc):
    label = {e.id: e for e in desc.entities}
    return [(f.agent, f.agent_properties, f.verb, f.relation, f.themes, f.theme_properties, label) for f in desc.frames]


def test_lovely_dog_sofa_chair_in_a_room():
    d = parse_description("A lovely dog sits in front of a sofa in a room. A chair is at the left side of the dog.")
    assert [e.id for e in d.entities] == ["dog_1", "sofa_1", "chair_1"]
    assert d.entity("dog_1").properties == ("lovely",)
    assert d.entity("dog_1").property_kinds == {"mood": ("lovely",)}
    assert d.context == "indoor"
    got = [(f.agent, f.agent_properties, f.verb, f.relation, f.themes) for f in d.frames]
    assert got == [
        ("dog_1", ("lovely",), "sits", Relation.IN_FRONT_OF, ("sofa_1",)),
        ("chair_1", (), "is", Relation.LEFT_OF, ("dog_1",)),
    ]
    assert [f.sentence for f in d.frames] == [0, 1]
    assert len(d.sentences) == 2


def test_large_long_blue_bus_next_to_old_man():
    d = parse_description("a large and long blue bus parked next to an old man")
    assert [(e.id, e.label) for e in d.entities] == [("bus_1", "bus"), ("man_1", "man")]
    (f,) = d.frames
    assert (f.agent, f.agent_properties, f.verb, f.relation, f.themes, f.theme_properties) == (
        "bus_1", ("large", "long", "blue"), "parked", Relation.NEXT_TO, ("man_1",), (("old",),)
    )
    assert d.entity("bus_1").property_kinds == {"size": ("large", "long"), "colour": ("blue",)}
    assert d.entity("man_1").property_kinds == {"age": ("old",)}


def test_castle_five_workpieces_five_frames():
    d = parse_description(
        "A blue workpiece is on top of the green one. The grey and yellow parts are on the red workpiece. "
        "The green workpiece is above the grey and yellow parts."
    )
    colour = {e.id: e.properties for e in d.entities}
    assert len(d.entities) == 5
    assert all(e.label == "workpiece" for e in d.entities)
    assert sorted(c for (c,) in colour.values()) == ["blue", "green", "grey", "red", "yellow"]
    by_colour = {c[0]: eid for eid, c in colour.items()}
    got = {(colour[f.agent][0], f.relation, colour[f.theme][0]) for f in d.frames}
    assert got == {
        ("blue", Relation.ON, "green"),
        ("grey", Relation.ON, "red"),
        ("yellow", Relation.ON, "red"),
        ("green", Relation.ABOVE, "grey"),
        ("green", Relation.ABOVE, "yellow"),
    }
    assert len(d.frames) == 5
    assert by_colour["blue"] == "workpiece_1" and by_colour["green"] == "workpiece_2"
