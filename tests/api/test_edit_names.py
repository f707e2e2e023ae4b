"""Edit target names at the API: a synonym of the library or a word of the description names the object; a name
that fits nothing, or objects of two kinds, is a 422 problem that says so and leaves the scene as it was."""

from __future__ import annotations

from tests.api.problems import is_problem


def _picture(scene: dict, oid: str) -> str:
    return next(o["asset"]["asset_id"] for o in scene["objects"] if o["id"] == oid)


def test_replace_the_bat_replaces_the_baseball_bat(real_client):
    scene = real_client.post("/api/scenes", json={"text": "a boy holds a baseball bat next to a bench"}).json()
    edited = real_client.post(f"/api/scenes/{scene['id']}/edits", json={"text": "replace the bat"})
    assert edited.status_code == 201, edited.text
    assert _picture(edited.json(), "baseball_bat_1") != _picture(scene, "baseball_bat_1")


def test_a_name_of_nothing_or_of_two_kinds_is_a_422_problem(real_client):
    sid = real_client.post("/api/scenes", json={"text": "a man and a woman sit on a couch"}).json()["id"]
    problem = is_problem(real_client.post(f"/api/scenes/{sid}/edits", json={"text": "remove the kite"}), 422)
    assert "there is no kite in the scene" in problem["detail"]
    problem = is_problem(real_client.post(f"/api/scenes/{sid}/edits", json={"text": "move the person left"}), 422)
    assert "man_1 (a man) or woman_1 (a woman)" in problem["detail"]
    assert real_client.get(f"/api/scenes/{sid}").json()["revision"] == 1  # nothing was applied
    assert real_client.post(f"/api/scenes/{sid}/edits", json={"text": "replace the settee"}).status_code == 201
