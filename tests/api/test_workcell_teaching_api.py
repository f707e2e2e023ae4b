"""Chapter 3 over HTTP: a conversation with a workcell session (POST .../say) teaches "pick up" from primitives,
the knowledge base lists, renames, exports, imports and deletes skills, and a taught skill survives a restart of
the server and is used by the next session."""

from __future__ import annotations

from tests.api.problems import is_problem
from tests.api.test_workcell_api import create, read_events


def say(client, session, text, **params):
    r = client.post(session["links"]["say"], json={"text": text}, params=params)
    assert r.status_code == 200, r.text
    return r.json()


def test_pick_up_is_taught_in_a_conversation_and_used_after_a_restart(make_client, tmp_path):
    data = tmp_path / "data"
    client = make_client(data_dir=data)
    s = create(client, "sort_lesson")
    moved = say(client, s, "move to the red bottle")
    assert moved["reply"]["status"] == "done" and moved["record"]["command_kind"] == "primitive"
    assert moved["record"]["events"] and all(e["enabled"] for e in moved["record"]["events"])
    asked = say(client, s, "pick up")
    assert asked["reply"]["mode"] == "query" and asked["reply"]["text"].endswith("Show me step by step?")
    assert say(client, s, "yes")["reply"]["mode"] == "teaching and learning"
    assert say(client, s, "close the gripper")["reply"]["status"] == "done"
    assert say(client, s, "lift")["reply"]["status"] == "done"
    learned = say(client, s, "done")["reply"]
    assert learned["status"] == "learned" and learned["mode"] == "action execution"
    assert learned["skill"]["precondition"] == ["On(a,table)", "At(a,gripper)"]
    assert learned["skill"]["postcondition"] == ["InAir(a)", "In(a,gripper)"]

    listing = client.get("/api/workcell/skills").json()
    assert {p["name"] for p in listing["primitives"]} >= {"move to <object>", "close the gripper", "lift"}
    [taught] = listing["taught"]
    assert taught["key"] == "pick up" and taught["describe"] == "On(a,table) ∧ At(a,gripper) → InAir(a) ∧ In(a,gripper)"
    assert taught["record"]["steps"] == ["close the gripper", "lift"]

    # the session's event stream carried the replies
    finished = [e for e in read_events(client, s["id"], None, follow=False) if e["kind"] == "command_finished"]
    assert [e["reply"]["status"] for e in finished][-2:] == ["done", "learned"]

    client.__exit__(None, None, None)  # the server stops; the knowledge base is on disk
    again = make_client(data_dir=data)
    t = create(again, "sort_lesson", seed=3)
    used = say(again, t, "pick up the green bottle")
    assert used["reply"]["status"] == "done", used["reply"]["text"]
    assert used["record"]["command_kind"] == "skill"
    assert "In(bottle_green,gripper)" in used["record"]["final_facts"]


def test_the_knowledge_base_renames_exports_imports_and_deletes(make_client, tmp_path):
    client = make_client()
    record = {
        "name": "Sort the beer bottles by colour",
        "precondition": ["Adjacent(a,b)", "Idle"],
        "postcondition": ["In(a,b)", "Idle"],
        "pairing": {"variables": {"a": "bottle", "b": "tray"}, "attributes": ["colour"], "repeated": True},
    }
    r = client.post("/api/workcell/skills", json=[record])
    assert r.status_code == 201, r.text
    assert r.json()[0]["key"] == "sort by color" and r.json()[0]["source"] == "imported"
    again = client.post("/api/workcell/skills", json=[record])
    is_problem(again, 409)
    assert client.post("/api/workcell/skills", params={"replace": "true"}, json=[record]).status_code == 201

    renamed = client.patch("/api/workcell/skills/sort by color", json={"name": "Pack the bottles by colour"})
    assert renamed.status_code == 200, renamed.text
    assert renamed.json()["key"] == "pack by color" and renamed.json()["name"] == "Pack the bottles by colour"
    assert client.get("/api/workcell/skills/sort by color").status_code == 404

    exported = client.get("/api/workcell/skills/export")
    assert exported.status_code == 200 and "attachment" in exported.headers["content-disposition"]
    other = make_client(data_dir=tmp_path / "other")
    assert other.post("/api/workcell/skills", json=exported.json()).status_code == 201
    assert [s["key"] for s in other.get("/api/workcell/skills").json()["taught"]] == ["pack by color"]

    assert client.delete("/api/workcell/skills/pack by color").status_code == 204
    gone = client.delete("/api/workcell/skills/pack by color")
    is_problem(gone, 404)


def test_bad_skills_and_utterances_are_clear_problems(client):
    bad_state = client.post(
        "/api/workcell/skills",
        json=[{"name": "x", "precondition": ["Near(a,b)"], "postcondition": ["In(a,b)"],
               "pairing": {"variables": {"a": None, "b": None}}}],
    )  # fmt: skip
    assert "Near" in is_problem(bad_state, 422)["detail"]
    not_a_record = client.post("/api/workcell/skills", json=[{"name": "x"}])
    is_problem(not_a_record, 422)
    is_problem(client.post("/api/workcell/skills", json={"not": "a list"}), 422)
    blank = client.patch("/api/workcell/skills/anything", json={"name": "   "})
    is_problem(blank, 422)
    missing = client.patch("/api/workcell/skills/juggle", json={"name": "juggle balls"})
    is_problem(missing, 404)

    s = create(client, "sort_lesson")
    empty = client.post(s["links"]["say"], json={"text": " "})
    is_problem(empty, 422)
    nothing = say(client, s, "done")["reply"]
    assert nothing["status"] == "refused" and "nothing to answer" in nothing["text"]
