from __future__ import annotations

from pathlib import Path

import pytest

from app.des import Automaton, DESError, language_equal
from app.des.io import PLANT, SPEC, load, read_gen, read_json, read_supremica, save, to_dot, write_gen, write_json
from app.des.models import scene


def test_supremica_files_load_with_types(des_data: Path) -> None:
    files = sorted((des_data / "supremica").glob("*.xml"))
    assert len(files) == 27
    for f in files:
        auts = load(f)
        kinds = {k for _, k in auts}
        assert kinds == {PLANT, SPEC}, f
    tl = dict((g.name, (g, k)) for g, k in load(des_data / "supremica" / "TL-1-1.xml"))
    buf, kind = tl["Buffer(1)"]
    assert kind == PLANT and buf.n_states == 3 and buf.n_transitions == 6
    assert buf.uncontrollable_events == {"return.1", "put.1"} and buf.controllable_events == {"get.1"}
    assert buf.state_name(buf.initial) == "Buffer(1)[0]"
    assert tl["Goal"][1] == SPEC


def test_gen_files(des_data: Path) -> None:
    p = load(des_data / "libfaudes" / "wplant1.gen")[0][0]
    assert p.name == "wPlant1" and p.controllable_events == {"a", "b"} and p.uncontrollable_events == {"c", "d"}
    assert p.controllability_given
    k = load(des_data / "libfaudes" / "wspec1.gen")[0][0]
    assert not k.controllability_given  # plain Generator: no +C+ anywhere
    p3 = load(des_data / "libfaudes" / "wplant3.gen")[0][0]
    assert p3.name == "wPlant3" and "f" in p3.events


def test_gen_round_trip_and_json_round_trip(tmp_path: Path) -> None:
    s = scene.object_supervisor(2)
    g = read_gen(write_gen(s))
    assert language_equal(g, s) and g.controllable.tolist() == s.controllable.tolist()
    j = read_json(write_json(s))
    assert j.to_json() == s.to_json()
    for ext in ("json", "gen", "dot"):
        save(s, tmp_path / f"s.{ext}")
    assert load(tmp_path / "s.json")[0][0].to_json() == s.to_json()
    with pytest.raises(DESError, match="unknown output format"):
        save(s, tmp_path / "s.txt")


def test_gen_reads_consecutive_and_index_names() -> None:
    text = """<Generator> "G" <Alphabet> "a" +C+ "u" </Alphabet>
    <States> <Consecutive> 1 3 </Consecutive> </States>
    <TransRel> 1 "a" 2  2 "u" 3 </TransRel>
    <InitStates> 1 </InitStates> <MarkedStates> 3 </MarkedStates> </Generator>"""
    g = read_gen(text)
    assert list(g.states) == ["1", "2", "3"] and g.marked_states == ["3"] and g.n_transitions == 2


def test_dot_output() -> None:
    d = to_dot(scene.synthesis_supervisor())
    assert d.startswith('digraph "S2_synthesis"')
    assert '"merged" [shape=doublecircle]' in d and '"__init" -> "idle"' in d
    d2 = to_dot(scene.retrieval_supervisor(1))
    assert 'label="affirmative", style=dashed' in d2


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("<Automata><Automaton name='A'", "malformed XML at line 1"),
        ("<Foo/>", "not a Supremica Automata file"),
        (
            "<Automata><Automaton name='A' type='Plant'><Events><Event id='0' label='e'/></Events>"
            "<States><State id='0' initial='true'/></States>"
            "<Transitions><Transition source='0' dest='1' event='0'/></Transitions></Automaton></Automata>",
            "transition to unknown state id '1'",
        ),
        (
            "<Automata><Automaton name='A' type='Plant'><Events><Event id='0' label='e'/></Events>"
            "<States><State id='0' initial='true'/><State id='1'/></States><Transitions>"
            "<Transition source='0' dest='1' event='0'/><Transition source='0' dest='0' event='0'/>"
            "</Transitions></Automaton></Automata>",
            "nondeterministic: state '0' has two transitions on event 'e'",
        ),
        (
            "<Automata><Automaton name='A' type='Plant'><Events><Event id='0' label='e'/></Events>"
            "<States><State id='0' initial='true'/></States>"
            "<Transitions><Transition source='0' dest='0' event='9'/></Transitions></Automaton></Automata>",
            "unknown event id '9'",
        ),
        ("<Automata><Automaton name='A' type='Weird'/></Automata>", "unknown type 'Weird'"),
    ],
)
def test_supremica_errors(text: str, message: str) -> None:
    with pytest.raises(DESError, match=message):
        read_supremica(text, source="f.xml")


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("hello", "not a libFAUDES generator"),
        ('<Generator> "G" <States> "a" ', "not closed"),
        (
            '<Generator> "G" <Alphabet> "e" </Alphabet> <States> "a" </States>'
            ' <TransRel> "a" "e" </TransRel> </Generator>',
            "triples",
        ),
        (
            '<Generator> "G" <Alphabet> "e" </Alphabet> <States> "a" "b" </States> <InitStates> "a" "b" </InitStates>'
            "</Generator>",
            "2 initial states",
        ),
        (
            '<Generator> "G" <Alphabet> "e" </Alphabet> <States> "a" </States> <TransRel> "a" "x" "a" </TransRel>'
            '<InitStates> "a" </InitStates> </Generator>',
            "unknown event 'x'",
        ),
    ],
)
def test_gen_errors(text: str, message: str) -> None:
    with pytest.raises(DESError, match=message):
        read_gen(text)


def test_load_errors(tmp_path: Path) -> None:
    with pytest.raises(DESError, match="no such file"):
        load(tmp_path / "nope.json")
    (tmp_path / "m.yaml").write_text("x")
    with pytest.raises(DESError, match="unknown model format"):
        load(tmp_path / "m.yaml")
    (tmp_path / "m.json").write_text("[1, 2]")
    with pytest.raises(DESError, match="top level must be an object"):
        load(tmp_path / "m.json")


def test_write_gen_rejects_quotes() -> None:
    g = Automaton.from_transitions("G", {"a": True}, ['x"y'], 'x"y', [], [])
    with pytest.raises(DESError, match="double quote"):
        write_gen(g)


def test_plain_generator_spec_takes_plant_controllability(des_data: Path) -> None:
    from app.des import parallel, supcon

    plant = load(des_data / "libfaudes" / "wplant1.gen")[0][0]
    spec = load(des_data / "libfaudes" / "wspec1.gen")[0][0]
    both = parallel([spec, spec.renamed("again")])
    assert not spec.renamed("x").controllability_given and not both.controllability_given
    s = supcon(plant, both)
    assert s.controllable_events == {"a", "b"} and s.n_states == supcon(plant, spec).n_states
