"""/api/workcell against the real app: sessions on the pybullet tabletop, commands, disturbances, camera, events.

The scene pipeline is the stand-in (this file is about the workcell); the workcell is real: each session builds
its physics world, commands run the supervised controller, and every answer is checked for what it says.
"""

from __future__ import annotations

import io
import json
import threading
import time
from collections.abc import Iterator

import pytest
from fastapi.testclient import TestClient
from PIL import Image

from app.store import WorkcellStore
from tests.api.problems import is_problem

PICK = "pick up the big brown block on the table"


def create(client: TestClient, scenario: str = "pick_big_brown", seed: int = 0) -> dict:
    r = client.post("/api/workcell/sessions", json={"scenario": scenario, "seed": seed})
    assert r.status_code == 201, r.text
    assert r.headers["location"] == f"/api/workcell/sessions/{r.json()['id']}"
    return r.json()


def read_events(
    client: TestClient, session_id: str, until: str | None, after: int | None = None, follow: bool = True
) -> list[dict]:
    """The session's server-sent events from the start (or after ``after``) up to the first of kind ``until``
    (None: to the end of the stream)."""
    events: list[dict] = []
    params = {"follow": str(follow).lower(), **({"after": after} if after is not None else {})}
    with client.stream("GET", f"/api/workcell/sessions/{session_id}/events", params=params) as r:
        assert r.status_code == 200
        assert r.headers["content-type"].startswith("text/event-stream")
        for event in parse_sse(r.iter_lines()):
            events.append(event)
            if event["kind"] == until:
                break
    return events


def parse_sse(lines: Iterator[str]) -> Iterator[dict]:
    fields: dict[str, str] = {}
    for line in lines:
        if line == "":
            if "data" in fields:
                event = json.loads(fields["data"])
                assert event["kind"] == fields["event"] and str(event["seq"]) == fields["id"]
                yield event
            fields = {}
            continue
        name, _, value = line.partition(": ")
        fields[name] = value


def png_size(data: bytes) -> tuple[int, int]:
    image = Image.open(io.BytesIO(data))
    image.load()  # decodes the whole picture
    assert image.format == "PNG"
    return image.size


def test_scenarios_are_listed(client):
    r = client.get("/api/workcell/scenarios")
    assert r.status_code == 200
    names = {s["name"]: s for s in r.json()["scenarios"]}
    assert {"pick_big_brown", "grasp_orange", "castle", "castle_stacked", "random_pick"} <= set(names)
    assert names["pick_big_brown"]["command"] == PICK
    assert names["random_stack"]["seeded"] and not names["castle"]["seeded"]


def test_a_session_shows_its_world_and_camera(client):
    s = create(client)
    assert s["status"] == "idle" and s["running"] is None and s["scenario"] == "pick_big_brown"
    assert "On(brown_big,table)" in s["facts"] and "Idle" in s["facts"]
    words = {o["id"]: o["words"] for o in s["objects"]}
    assert words["brown_big"] == "big brown block" and words["brown_small"] == "small brown block"
    again = client.get(s["links"]["self"]).json()
    assert again["facts"] == s["facts"]
    for view in ("front", "top"):
        r = client.get(s["links"]["camera"], params={"view": view})
        assert r.status_code == 200 and r.headers["content-type"] == "image/png"
        assert png_size(r.content) == (320, 240)
    is_problem(client.get(s["links"]["camera"], params={"view": "inside"}), 422)


def test_a_pick_with_the_scripted_swap_streams_every_event_and_is_recorded(client, tmp_path):
    s = create(client)
    r = client.post(s["links"]["commands"] + "?wait=false", json={"text": PICK, "scripted": True})
    assert r.status_code == 202, r.text
    request = r.json()["request"]
    busy = client.post(s["links"]["commands"], json={"text": "grasp the orange block"})
    is_problem(busy, 409)
    assert PICK in busy.json()["detail"]

    events = read_events(client, s["id"], until="command_finished")
    kinds = [e["kind"] for e in events]
    assert kinds[0] == "opened" and kinds[1] == "command_started"
    assert [e["seq"] for e in events] == list(range(len(events)))
    des = [e for e in events if e["kind"] == "des"]
    assert des and all(e["enabled"] for e in des)  # every executed event enabled by S where it fired
    assert [e["index"] for e in des] == list(range(len(des)))
    assert any(e["event"].startswith("exception") for e in des)  # the swap during the approach
    plans = [e for e in events if e["kind"] == "plan"]
    assert len(plans) == 2 and plans[1]["reason"].startswith("exception")  # replanned after the exception
    assert any(e["kind"] == "v" for e in events)
    assert any(e["kind"] == "disturbance" and "swapped" in e["note"] for e in events)
    assert any(e["kind"] == "camera" for e in events)
    finished = events[-1]
    assert finished["request"] == request and finished["status"] == "succeeded", finished
    assert finished["goal_holds"] == {"In(brown_big,gripper)": True, "At(brown_big,gripper)": True}

    state = client.get(s["links"]["self"]).json()
    assert state["status"] == "idle" and "In(brown_big,gripper)" in state["facts"]
    assert state["last"]["status"] == "succeeded" and state["plan"]["index"] == 1
    assert [e["event"] for e in state["last"]["events"]] == [e["event"] for e in des]

    run = client.get(s["links"]["run"]).json()
    assert (run["scenario"], run["seed"], run["status"]) == ("pick_big_brown", 0, "live")
    [req] = run["requests"]
    assert req["kind"] == "command" and req["body"]["text"] == PICK and req["outcome"]["status"] == "succeeded"
    assert run["record"]["commands"][0]["status"] == "succeeded"
    names = [shot["name"] for shot in run["snapshots"]]
    assert names[0] == "start" and f"c{request}-end" in names and any("exception" in n for n in names)
    assert png_size(client.get(run["snapshots"][-1]["link"]).content) == (320, 240)

    # resuming after an event id gives only what came after it; nothing running, a plain read ends after it
    later = read_events(client, s["id"], until=None, after=finished["seq"] - 1, follow=False)
    assert [e["kind"] for e in later][0] == "command_finished" and later[0]["seq"] == finished["seq"]
    whole = read_events(client, s["id"], until=None, follow=False)
    assert [e["seq"] for e in whole] == list(range(len(whole))) and len(whole) >= len(events)


def test_a_followed_stream_ends_when_quiet_and_resumes_by_event_id(client, monkeypatch):
    from app.api import workcell_service

    monkeypatch.setattr(workcell_service, "QUIET_S", 0.3)
    s = create(client)
    t0 = time.monotonic()
    first = read_events(client, s["id"], until=None, follow=True)  # ends by itself, 0.3 s after the last event
    assert [e["kind"] for e in first] == ["opened"] and time.monotonic() - t0 < 5
    client.post(s["links"]["disturbances"], json={"kind": "open_gripper"})
    with client.stream(
        "GET", s["links"]["events"], params={"follow": "true"}, headers={"Last-Event-ID": str(first[-1]["seq"])}
    ) as r:
        lines = r.iter_lines()
        assert next(lines) == "retry: 1000"
        resumed = list(parse_sse(lines))
    assert resumed and resumed[0]["seq"] == first[-1]["seq"] + 1
    assert {e["kind"] for e in resumed} <= {"camera", "disturbance"} and "disturbance" in {e["kind"] for e in resumed}


def test_bad_commands_get_clear_answers_and_the_session_goes_on(client):
    s = create(client)
    url = s["links"]["commands"]
    ambiguous = client.post(url, json={"text": "pick up the brown block"})
    is_problem(ambiguous, 422)
    question = ambiguous.json()["question"]
    assert question["kind"] == "ambiguous" and set(question["candidates"]) == {"brown_big", "brown_small"}
    assert "which block" in ambiguous.json()["detail"]
    unmatched = client.post(url, json={"text": "pick up the purple block"})
    is_problem(unmatched, 422)
    impossible = client.post(url, json={"text": "put the table on the block"})
    is_problem(impossible, 422)
    assert "table" in impossible.json()["detail"]
    for body in ({"text": ""}, {"text": "grasp\x00 it"}, {"words": "grasp"}, {"text": 3}):
        is_problem(client.post(url, json=body), 422)
    done = client.post(url, json={"text": "grasp the orange block"})
    assert done.status_code == 200, done.text
    assert done.json()["record"]["status"] == "succeeded"
    run = client.get(s["links"]["run"]).json()
    assert [r["outcome"]["status"] for r in run["requests"]] == ["question", "question", "refused", "succeeded"]


def test_disturbances_now_and_during_a_command(client):
    s = create(client)
    url = s["links"]["disturbances"]
    moved = client.post(url, json={"kind": "move", "object": "blue", "x": 0.35, "y": 0.2})
    assert moved.status_code == 200, moved.text
    assert moved.json()["applied"] == "now" and "moved blue" in moved.json()["note"]
    state = client.get(s["links"]["self"]).json()
    blue = next(o for o in state["objects"] if o["id"] == "blue")
    assert blue["position"][:2] == pytest.approx([0.35, 0.2], abs=0.01)
    obstacle = client.post(url, json={"kind": "push_obstacle"})
    assert obstacle.status_code == 200 and "pushed in" in obstacle.json()["note"]
    assert client.post(url, json={"kind": "remove_obstacle"}).json()["note"].endswith("removed")

    is_problem(client.post(url, json={"kind": "swap", "object": "blue"}), 422)  # needs two
    is_problem(client.post(url, json={"kind": "swap", "object": "blue", "other": "unicorn"}), 422)
    is_problem(client.post(url, json={"kind": "teleport"}), 422)
    is_problem(client.post(url, json={"kind": "move", "object": "blue", "x": 0.4}), 422)
    is_problem(client.post(url, json={"kind": "move", "object": "blue", "x": 0.9, "y": 0.9}), 422)

    r = client.post(s["links"]["commands"] + "?wait=false", json={"text": PICK})
    assert r.status_code == 202
    during = client.post(url, json={"kind": "swap", "object": "brown_big", "other": "orange"})
    assert during.status_code == 200 and during.json()["applied"] == "during the running command"
    events = read_events(client, s["id"], until="command_finished")
    assert events[-1]["status"] == "succeeded"
    last = client.get(s["links"]["self"]).json()["last"]
    swaps = [d for d in last["disturbances"] if d["kind"] == "swap"]
    assert swaps and swaps[0]["trigger"] == "request" and "swapped" in swaps[0]["note"]
    # the big brown block was found where the swap put it: it is in the hand
    assert last["goal_holds"] == {"In(brown_big,gripper)": True, "At(brown_big,gripper)": True}


def test_unknown_and_closed_sessions(make_client, tmp_path):
    client = make_client(workcell_max_sessions=1)
    missing = "0123456789abcdef"
    is_problem(client.get(f"/api/workcell/sessions/{missing}"), 404)
    is_problem(client.post(f"/api/workcell/sessions/{missing}/commands", json={"text": PICK}), 404)
    is_problem(client.get(f"/api/workcell/sessions/{missing}/events"), 404)
    is_problem(client.get(f"/api/workcell/runs/{missing}"), 404)
    is_problem(client.get("/api/workcell/sessions/not-an-id"), 422)
    is_problem(client.post("/api/workcell/sessions", json={"scenario": "moon_base"}), 422)
    is_problem(client.post("/api/workcell/sessions", json={"scenario": "castle", "seed": -1}), 422)

    s = create(client, "castle")
    full = client.post("/api/workcell/sessions", json={"scenario": "castle"})
    is_problem(full, 429)
    assert int(full.headers["retry-after"]) > 0
    assert client.delete(s["links"]["self"]).status_code == 204
    gone = client.get(s["links"]["self"])
    is_problem(gone, 404)
    assert gone.json()["run"] == s["links"]["run"]
    run = client.get(s["links"]["run"]).json()
    assert run["status"] == "closed" and run["snapshots"][0]["name"] == "start"
    is_problem(client.get(f"/api/workcell/sessions/{s['id']}/events"), 404)
    create(client, "castle")  # the slot is free again


def test_idle_sessions_are_closed_and_their_runs_survive_a_restart(make_client, tmp_path):
    data = tmp_path / "cell-data"
    client = make_client(data_dir=data, workcell_idle_timeout_s=0.6)
    s = create(client)
    events = read_events(client, s["id"], until="closed")  # the stream ends when the session is closed
    assert events[-1]["kind"] == "closed" and "idle" in events[-1]["reason"]
    is_problem(client.get(s["links"]["self"]), 404)
    client.__exit__(None, None, None)

    store = WorkcellStore(data)
    assert store.get_run(s["id"]).status == "closed"
    store.close()
    after = make_client(data_dir=data)
    deadline = time.monotonic() + 5
    while after.get(s["links"]["run"]).status_code != 200 and time.monotonic() < deadline:
        time.sleep(0.1)
    assert after.get(s["links"]["run"]).json()["scenario"] == "pick_big_brown"


def test_a_stopped_runner_ends_its_command_at_the_next_event():
    """At shutdown the service stops each runner: the castle (about 7 s of wall time) ends at its next DES event
    (counted, not timed: on a loaded machine an event can take a second)."""
    from app.api.workcell_runner import SessionRunner, Stopped

    runner = SessionRunner("castle", 0)
    events: list[str] = []
    outcome: list[BaseException] = []

    def run() -> None:
        try:
            runner.run(
                runner.task.command,
                scripted=False,
                listener=lambda k, p: events.append(k),
                on_picture=lambda m, b: None,
            )
        except BaseException as exc:  # the thread's end, looked at below
            outcome.append(exc)

    worker = threading.Thread(target=run)
    worker.start()
    deadline = time.monotonic() + 30
    while events.count("des") < 3 and time.monotonic() < deadline:
        time.sleep(0.02)
    published = events.count("des")
    runner.stop()
    worker.join(timeout=30)
    assert not worker.is_alive()
    assert events.count("des") - published <= 1  # the one in flight at most
    assert len(outcome) == 1 and isinstance(outcome[0], Stopped)
    runner.close()


def test_physics_runs_off_the_event_loop(client):
    """While the castle is being built (seconds of physics on the session's worker), the server keeps answering:
    health, the session's state and its camera picture (the last one the worker took) each within a fraction."""
    s = create(client, "castle")
    text = next(
        c["command"] for c in client.get("/api/workcell/scenarios").json()["scenarios"] if c["name"] == "castle"
    )
    assert client.post(s["links"]["commands"] + "?wait=false", json={"text": text}).status_code == 202
    # 10 rounds while the castle is being built, fewer when it is done sooner (on a quiet machine it takes about
    # 4 s), but at least 5 while it runs
    slowest, rounds_running = 0.0, 0
    for _ in range(10):
        for url in ("/api/health", s["links"]["self"], s["links"]["camera"]):
            t0 = time.monotonic()
            r = client.get(url)
            slowest = max(slowest, time.monotonic() - t0)
            assert r.status_code == 200, (url, r.text)
        if client.get(s["links"]["self"]).json()["status"] != "running":
            break
        rounds_running += 1
        if rounds_running == 1:  # the side view is refused only while the worker is busy (early: far from its end)
            is_problem(client.get(s["links"]["camera"], params={"view": "side"}), 409)  # only the front view is kept
        time.sleep(0.2)
    assert rounds_running >= 5, rounds_running
    assert slowest < 0.5, slowest
    # the castle may still be building after the 10 rounds (on a loaded machine): read the recorded events again
    # until the command's end is among them (at most 120 s)
    for _ in range(1200):
        events = read_events(client, s["id"], until="command_finished", follow=False)
        if events[-1]["kind"] == "command_finished":
            break
        time.sleep(0.1)
    assert events[-1]["status"] == "succeeded"
