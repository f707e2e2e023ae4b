"""Edits of a support at the API: removing the table a mug stands on answers 201 with the mug's "on" reported not
shown, and why; undo gives back the revision before, file for file; an edit of a thing the scene lacks is a 422
problem that leaves the scene as it was."""

from __future__ import annotations

from tests.api.problems import is_problem


def test_removing_a_support_reports_what_it_carried_and_undo_restores_it(real_client):
    scene = real_client.post("/api/scenes", json={"text": "a teapot on a low table", "seed": 2}).json()
    sid = scene["id"]
    table = next(o for o in scene["objects"] if o["label"] == "table")
    edited = real_client.post(f"/api/scenes/{sid}/edits", json={"text": "remove the table"})
    assert edited.status_code == 201, edited.text
    body = edited.json()
    gone = [r for r in body["fidelity"]["relations"] if table["id"] in r["themes"]]
    assert gone and all(not r["shown"] and "removed" in r["why"] for r in gone)
    pot = next(o for o in body["objects"] if o["label"] != "table")
    assert pot["box_px"][1] + pot["box_px"][3] == table["box_px"][1] + table["box_px"][3]  # on the floor
    problem = is_problem(real_client.post(f"/api/scenes/{sid}/edits", json={"text": "move the table left"}), 422)
    assert "there is no table in the scene" in problem["detail"]
    assert real_client.get(f"/api/scenes/{sid}").json()["revision"] == 2  # nothing was applied
    undone = real_client.post(f"/api/scenes/{sid}/undo")
    assert undone.status_code == 201 and undone.json()["edits"] == []
    revision = undone.json()["revision"]
    for name in ("scene.png", "drawing.svg", "program.mod"):
        assert (real_client.get(f"/api/scenes/{sid}/revisions/{revision}/{name}").content
                == real_client.get(f"/api/scenes/{sid}/revisions/1/{name}").content)
