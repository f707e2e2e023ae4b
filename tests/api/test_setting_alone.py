"""Over the API with the real pipeline: a setting alone is a scene of its backdrop with no object; nothing to draw
at all is a 422 problem, never a 500. Sentences of our own."""

from __future__ import annotations

import pytest

from tests.api.problems import is_problem


def test_a_setting_alone_is_a_scene_with_no_object_that_takes_edits_and_undo(real_client):
    resp = real_client.post("/api/scenes", json={"text": "A calm grey ocean.", "seed": 1})
    assert resp.status_code == 201, resp.text
    scene = resp.json()
    assert scene["context"] == "sea shore" and scene["objects"] == [] and scene["fidelity"]["setting_alone"]
    png = real_client.get(f"/api/scenes/{scene['id']}/files/scene.png")
    assert png.status_code == 200 and png.content.startswith(b"\x89PNG")
    edited = real_client.post(f"/api/scenes/{scene['id']}/edits", json={"text": "add a sailboat on the water"})
    assert edited.status_code == 201, edited.text
    assert [o["label"] for o in edited.json()["objects"]] == ["boat"]
    undone = real_client.post(f"/api/scenes/{scene['id']}/undo")
    assert undone.status_code == 201, undone.text
    assert undone.json()["objects"] == [] and undone.json()["fidelity"]["setting_alone"]


@pytest.mark.parametrize("text", ["A feeling of deep calm.", "Pure darkness.", "qwerty zxcv"])
def test_nothing_to_draw_is_a_422_problem(real_client, text):
    problem = is_problem(real_client.post("/api/scenes", json={"text": text}), 422)
    assert "no drawable object" in problem["detail"]
