"""Routes and service logic over a stand-in pipeline: errors, revisions, undo, events, limits."""

from __future__ import annotations

import json

import pytest
from fastapi.testclient import TestClient

from app.api import create_app
from app.settings import Settings
from tests.api.fakes import FakePipeline
from tests.api.problems import is_problem


def test_health_and_page(make_client):
    client = make_client()
    assert client.get("/api/health").json()["status"] == "ok"
    page = client.get("/")
    assert page.status_code == 200 and "Draw" in page.text
    assert client.get("/static/app.js").status_code == 200
    assert "/api/scenes" in client.get("/openapi.json").json()["paths"]


@pytest.mark.parametrize(
    ("body", "fragment"),
    [
        ({"text": ""}, "text"),
        ({"text": "x" * 2001}, "2000"),
        ({"seed": 1}, "text"),
        ({"text": "a dog", "seed": -1}, "seed"),
        ({"text": "a dog", "colour": "red"}, "colour"),
        ({"text": "there is nothing here"}, "no drawable object"),
    ],
)
def test_bad_descriptions_are_422_problems(make_client, body, fragment):
    problem = is_problem(make_client().post("/api/scenes", json=body), 422)
    assert fragment in problem["detail"]


def test_not_json_and_too_large(make_client):
    client = make_client()
    problem = is_problem(client.post("/api/scenes", content=b"{not json", headers={"content-type": "application/json"}),
                         422)
    assert "JSON" in problem["detail"]
    is_problem(client.post("/api/scenes", content=b"x" * 70_000, headers={"content-type": "application/json"}), 413)


def test_unknown_scene_and_file_are_404(make_client):
    client = make_client()
    is_problem(client.get("/api/scenes/0123456789abcdef"), 404)
    is_problem(client.get("/api/scenes/not-an-id"), 422)
    created = client.post("/api/scenes", json={"text": "a dog"}).json()
    is_problem(client.get(f"/api/scenes/{created['id']}/revisions/1/secrets.txt"), 404)
    is_problem(client.get(f"/api/scenes/{created['id']}/revisions/9"), 404)


def test_create_edit_undo_revisions(make_client):
    client = make_client()
    resp = client.post("/api/scenes", json={"text": "a dog", "seed": 7})
    assert resp.status_code == 201 and resp.headers["location"].endswith(resp.json()["id"])
    scene = resp.json()
    sid = scene["id"]
    assert scene["revision"] == 1 and scene["seed"] == 7 and scene["edits"] == []
    r1_png = client.get(scene["links"]["scene.png"]).content

    edited = client.post(f"/api/scenes/{sid}/edits", json={"text": "make the dog bigger"})
    assert edited.status_code == 201, edited.text
    assert edited.json()["revision"] == 2 and edited.json()["edits"] == ["make the dog bigger"]
    edited = client.post(f"/api/scenes/{sid}/edits", json={"text": "make the dog bigger"}).json()
    assert edited["revision"] == 3

    undone = client.post(f"/api/scenes/{sid}/undo").json()
    assert undone["revision"] == 4 and undone["edits"] == ["make the dog bigger"]
    assert undone["layout"] == client.get(f"/api/scenes/{sid}/revisions/2").json()["layout"]
    again = client.post(f"/api/scenes/{sid}/undo").json()
    assert again["revision"] == 5 and again["edits"] == []
    assert client.get(again["links"]["scene.png"]).content == r1_png  # byte-equal to revision 1
    assert "nothing to undo" in is_problem(client.post(f"/api/scenes/{sid}/undo"), 409)["detail"]  # as documented

    revs = client.get(f"/api/scenes/{sid}/revisions").json()
    assert revs["latest"] == 5
    assert [r["action"] for r in revs["revisions"]] == ["create", "edit", "edit", "undo", "undo"]
    assert client.get(f"/api/scenes/{sid}").json()["revision"] == 5


def test_bad_edit_keeps_the_scene(make_client):
    client = make_client()
    sid = client.post("/api/scenes", json={"text": "a dog"}).json()["id"]
    problem = is_problem(client.post(f"/api/scenes/{sid}/edits", json={"text": "gibberish words"}), 422)
    assert "make the dog bigger" in problem["detail"]
    assert client.get(f"/api/scenes/{sid}").json()["revision"] == 1


def test_downloads_have_file_names(make_client):
    client = make_client()
    scene = client.post("/api/scenes", json={"text": "a dog"}).json()
    resp = client.get(scene["links"]["program.mod"])
    assert resp.status_code == 200
    assert "attachment" in resp.headers["content-disposition"]
    assert f"sketchbot-{scene['id']}-r1-program.mod" in resp.headers["content-disposition"]
    svg = client.get(f"/api/scenes/{scene['id']}/drawing.svg")
    assert svg.headers["content-type"].startswith("image/svg+xml") and svg.content.startswith(b"<svg>")


def test_async_create_streams_events(make_client):
    client = make_client()
    resp = client.post("/api/scenes?wait=false", json={"text": "a dog"})
    assert resp.status_code == 202
    sid = resp.json()["id"]
    with client.stream("GET", f"/api/scenes/{sid}/events") as stream:
        events = [json.loads(line[6:]) for line in stream.iter_lines() if line.startswith("data: ")]
    kinds = [e["kind"] for e in events]
    assert kinds[:2] == ["accepted", "stage_started"] and kinds[-1] == "done"
    assert events[0]["stages"] == ["language", "scene"]  # the page lists the stages from this event
    assert {"event": "retrieve_img(dog_1)", "kind": "supervisor_event", "stage": "scene"} in events
    assert client.get(f"/api/scenes/{sid}").json()["revision"] == 1


def test_async_create_failure_is_reported(make_client):
    client = make_client()
    sid = client.post("/api/scenes?wait=false", json={"text": "nothing to see"}).json()["id"]
    with client.stream("GET", f"/api/scenes/{sid}/events") as stream:
        events = [json.loads(line[6:]) for line in stream.iter_lines() if line.startswith("data: ")]
    assert events[-1]["kind"] == "error" and events[-1]["status"] == 422
    is_problem(client.get(f"/api/scenes/{sid}"), 422)


def test_full_queue_gives_429_with_retry_after(make_client):
    pipeline = FakePipeline()
    pipeline.gate.clear()  # hold the first generation
    client = make_client(pipeline, queue_size=1, workers=1)
    first = client.post("/api/scenes?wait=false", json={"text": "a dog"})
    assert first.status_code == 202
    busy = client.post("/api/scenes", json={"text": "a cat"})
    problem = is_problem(busy, 429)
    assert busy.headers["retry-after"].isdigit() and "slots" in problem["detail"]
    pipeline.gate.set()
    with client.stream("GET", f"/api/scenes/{first.json()['id']}/events") as stream:
        list(stream.iter_lines())
    assert client.post("/api/scenes", json={"text": "a cat"}).status_code == 201


def test_scenes_survive_restart_and_edits_replay(tmp_path):
    settings = Settings(data_dir=tmp_path / "data")
    with TestClient(create_app(settings, pipeline=FakePipeline())) as client:
        sid = client.post("/api/scenes", json={"text": "a dog", "seed": 2}).json()["id"]
        assert client.post(f"/api/scenes/{sid}/edits", json={"text": "make the dog bigger"}).status_code == 201
    pipeline = FakePipeline()
    with TestClient(create_app(settings, pipeline=pipeline)) as client:
        assert client.get(f"/api/scenes/{sid}").json()["revision"] == 2
        third = client.post(f"/api/scenes/{sid}/edits", json={"text": "make the dog bigger"}).json()
        assert third["edits"] == ["make the dog bigger", "make the dog bigger"]
        assert pipeline.replays == 1  # the state of revision 2 was rebuilt from its text, seed and edits


def test_docs_are_served_without_a_cdn(make_client):
    client = make_client()
    page = client.get("/docs")
    assert page.status_code == 200
    assert "cdn" not in page.text.lower() and "/docs-assets/swagger-ui-bundle.js" in page.text
    assert client.get("/docs-assets/swagger-ui-bundle.js").status_code == 200
    assert client.get("/docs-assets/swagger-ui.css").status_code == 200


def test_finished_progress_channels_are_forgotten(make_client):
    client = make_client()
    service = client.app.state.service
    service._keep_finished = 2
    ids = [client.post("/api/scenes", json={"text": f"a dog {i}"}).json()["id"] for i in range(5)]
    kept = {channel.job.scene_id for channel in service._channels.values()}
    assert kept == set(ids[-2:])  # only the newest finished runs are kept
    events = client.get(f"/api/scenes/{ids[0]}/events").text  # an old scene: how its last job ended, from the store
    assert events.startswith("event: done") and '"revision": 1' in events
    assert client.get(f"/api/scenes/{ids[0]}").status_code == 200
