"""The composing module on its own: determinism, replay, edits that change the object set, missing assets."""

from __future__ import annotations

import pytest

from app.errors import SketchbotInputError
from app.language.lexicon import MAX_COUNT
from app.pipeline import STAGES, Pipeline, ProgressEvent

REFERENCE = "A lovely dog sits in front of a sofa in a room. A chair is at the left side of the dog."


@pytest.fixture(scope="module")
def pipeline() -> Pipeline:
    return Pipeline()


def test_progress_reports_every_stage_in_order(pipeline):
    events: list[ProgressEvent] = []
    state = pipeline.create(REFERENCE, 0, events.append)
    pipeline.artefacts(state, events.append)
    started = [e.stage for e in events if e.kind == "stage_started"]
    finished = [e.stage for e in events if e.kind == "stage_finished"]
    assert started == finished == list(STAGES)
    assert any(e.kind == "supervisor_event" for e in events)
    assert set(state.timings) == set(STAGES)


def test_same_seed_same_files_other_seed_other_layout(pipeline):
    a = pipeline.artefacts(pipeline.create(REFERENCE, 5))
    b = pipeline.artefacts(pipeline.create(REFERENCE, 5))
    assert a["scene.png"] == b["scene.png"] and a["drawing.svg"] == b["drawing.svg"]
    c = pipeline.create(REFERENCE, 6)
    assert [o.box for o in c.layout.objects] != [o.box for o in pipeline.create(REFERENCE, 5).layout.objects]


def test_replay_rebuilds_a_revision_exactly(pipeline):
    state = pipeline.edit(pipeline.create(REFERENCE, 2), "make the dog bigger")
    state = pipeline.edit(state, "move the chair to the left")
    again = pipeline.replay(REFERENCE, 2, state.edits)
    assert pipeline.artefacts(again)["scene.png"] == pipeline.artefacts(state)["scene.png"]
    assert again.edits == ["make the dog bigger", "move the chair to the left"]


def test_add_and_remove_keep_the_drm_consistent(pipeline):
    state = pipeline.edit(pipeline.create(REFERENCE, 0), "add a bird above the dog")
    record = pipeline.record(state)
    ids = record["drm"]["ids"]
    assert "bird_1" in ids and len(record["drm"]["matrix"]) == len(ids)
    assert any(r["agent"] == "bird_1" and r["relation"] == "above" for r in record["layout"]["relations"])
    state = pipeline.edit(state, "remove the chair")
    record = pipeline.record(state)
    assert "chair_1" not in record["drm"]["ids"]
    assert len(record["drm"]["matrix"]) == len(record["drm"]["ids"]) == len(record["layout"]["objects"])
    assert all(o["label"] != "chair" for o in record["objects"])


def test_add_two_objects_adds_two(pipeline):
    state = pipeline.edit(pipeline.create(REFERENCE, 0), "add two birds above the dog")
    record = pipeline.record(state)
    birds = [o for o in record["layout"]["objects"] if o["label"] == "bird"]
    assert [b["id"] for b in birds] == ["bird_1", "bird_2"] and birds[0]["box"] != birds[1]["box"]
    assert {"bird_1", "bird_2"} <= set(record["drm"]["ids"])
    assert sum(r["agent"].startswith("bird") and r["relation"] == "above" for r in record["layout"]["relations"]) == 2
    assert [i.id for i in state.scene.instances][-2:] == ["bird_1", "bird_2"]


def test_it_in_an_edit_is_the_object_of_the_previous_edit(pipeline):
    state = pipeline.edit(pipeline.create(REFERENCE, 0), "make the dog bigger")
    before = {o.id: o.box for o in state.layout.objects}
    state = pipeline.edit(state, "make it smaller")
    after = {o.id: o.box for o in state.layout.objects}
    assert after["dog_1"][2] < before["dog_1"][2]
    assert all(after[k] == before[k] for k in before if k != "dog_1")
    state = pipeline.edit(state, "remove the chair")
    with pytest.raises(SketchbotInputError, match="could be any of the objects"):
        pipeline.edit(state, "make it bigger")


def test_label_without_picture_is_reported_not_substituted(pipeline):
    state = pipeline.create("A unicorn stands next to a dog.", 0)  # OpenMoji's unicorn is a face only
    assert "unicorn" in state.scene.missing
    assert any("unicorn" in w for w in state.warnings)
    assert [o.label for o in state.scene.instances] == ["dog"]


def test_only_unknown_objects_is_an_input_error(pipeline):
    with pytest.raises(SketchbotInputError, match="no drawable object"):
        pipeline.create("A unicorn stands next to a dragon.", 0)


def test_undo_is_not_an_edit(pipeline):
    with pytest.raises(SketchbotInputError, match="undo"):
        pipeline.edit(pipeline.create(REFERENCE, 0), "undo")


def test_more_objects_than_a_scene_holds_is_an_input_error():
    small = Pipeline(max_objects=3)
    with pytest.raises(SketchbotInputError, match="names 4 objects; a scene holds at most 3"):
        small.create("A dog, a cat, a bird and a horse.", 0)
    state = small.create(REFERENCE, 0)
    with pytest.raises(SketchbotInputError, match="would make it 4 objects; a scene holds at most 3"):
        small.edit(state, "add a bird above the dog")


def test_the_settings_reach_the_language_stage(tmp_path):
    """SKETCHBOT_MAX_TEXT_CHARS and SKETCHBOT_SPACY_MODEL do what they say, through Pipeline.from_settings."""
    from app.errors import SketchbotError, SketchbotInputError
    from app.settings import Settings

    short = Pipeline.from_settings(Settings(data_dir=tmp_path, max_text_chars=12))
    with pytest.raises(SketchbotInputError, match="the limit is 12"):
        short.describe("a dog sits on a sofa")
    assert short.describe("a dog").entities[0].label == "dog"
    other = Pipeline.from_settings(Settings(data_dir=tmp_path, spacy_model="no_such_spacy_model_xyz"))
    with pytest.raises(SketchbotError, match="no_such_spacy_model_xyz"):
        other.describe("a dog")


def test_the_fidelity_report_gives_the_reason_for_each_word_the_language_stage_left_out(pipeline):
    report = pipeline.record(pipeline.create("A dog sniffs at some stuff next to a unicorn.", 0))["fidelity"]
    assert report["not_drawn"] == [{"word": "stuff", "why": "too general to draw: name the stuff"},
                                   {"word": "unicorn", "why": "the library has no picture of it"}]
    # a class word with no member named is drawn as members, and the report says which
    report = pipeline.record(pipeline.create("A dog sniffs at some food.", 0))["fidelity"]
    [food] = report["not_drawn"]
    assert food["word"] == "food" and food["why"].startswith("a class of things, none named: drawn as ")


def test_a_description_with_nothing_to_draw_accounts_for_every_word(pipeline):
    [err] = pipeline.plan_many(["A zorblax next to some stuff."], seed=0)
    assert isinstance(err, SketchbotInputError)
    assert str(err) == ("no drawable object: the library has no picture of 'zorblax'; "
                        "'stuff': too general to draw: name the stuff")


def test_the_fidelity_report_says_what_a_viewer_sees(pipeline):
    """Each relation shown or not and why, each object's visible share, each word not drawn and why."""
    record = pipeline.record(pipeline.create("A dog sits on a unicorn.", 0))
    report = record["fidelity"]
    assert report["not_drawn"] == [{"word": "unicorn", "why": "the library has no picture of it"}]
    assert report["relations"][0]["shown"] is False and "no picture of 'unicorn'" in report["relations"][0]["why"]
    assert [o["label"] for o in report["objects"]] == ["dog"] and report["objects"][0]["visible_share"] > 0.9
    state = pipeline.create(REFERENCE, 0)
    shares = {o["id"]: o["visible_share"] for o in pipeline.record(state)["fidelity"]["objects"]}
    for object_id, share in shares.items():  # the masks after occlusion over the whole silhouettes
        whole = state.scene.silhouette_px[object_id]
        assert share == pytest.approx(state.scene.masks[object_id].sum() / whole, abs=1e-3)
    assert 0 < min(shares.values()) <= max(shares.values()) <= 1


def test_a_count_past_the_cap_is_capped_warned_and_recorded(pipeline):
    state = pipeline.create("1000 lions stand next to a dog.", 0)
    assert sum(e.label == "lion" for e in state.description.entities) == MAX_COUNT
    assert any("'lion'" in w and f"at most {MAX_COUNT}" in w for w in state.warnings)
    lions = pipeline.record(state)["counts"][0]
    assert lions["label"] == "lion" and lions["count"] == MAX_COUNT and lions["capped"] and "1000" in lions["how"]
