"""The distributed deployment on the real services (PostgreSQL, Redis, Celery worker processes): the same answers
as the embedded service, faults of workers, API nodes and Redis, and the revisions still equal their replays."""

from __future__ import annotations

import json
import time

import httpx

from app.pipeline import ARTEFACTS
from tests.api.fakes import FakePipeline, FakeState
from tests.distributed.conftest import Cluster
from tests.distributed.fakes import HOLD


def assert_replays(client: httpx.Client, sid: str) -> None:
    """Every stored revision downloads, and its files are those its replay makes."""
    scene = client.get(f"/api/scenes/{sid}").json()
    for rev in client.get(f"/api/scenes/{sid}/revisions").json()["revisions"]:
        expected = FakePipeline().artefacts(FakeState(scene["text"], scene["seed"], rev["edits"]))
        for name in ARTEFACTS:
            got = client.get(f"/api/scenes/{sid}/revisions/{rev['revision']}/{name}")
            assert got.status_code == 200, (rev, name, got.text)
            assert got.content == expected[name], (rev, name)


def test_create_edit_undo_through_one_api_node_and_two_workers(cluster: Cluster):
    cluster.worker("w1")
    cluster.worker("w2")
    api = cluster.api("api")
    created = api.post("/api/scenes", json={"text": "a dog", "seed": 7})
    assert created.status_code == 201, created.text
    sid = created.json()["id"]
    edited = api.post(f"/api/scenes/{sid}/edits", json={"text": "make the dog bigger"})
    assert edited.status_code == 201 and edited.json()["revision"] == 2, edited.text
    undone = api.post(f"/api/scenes/{sid}/undo")
    assert undone.status_code == 201 and undone.json()["revision"] == 3, undone.text
    revs = api.get(f"/api/scenes/{sid}/revisions").json()["revisions"]
    assert [(r["action"], r["edits"]) for r in revs] == [
        ("create", []), ("edit", ["make the dog bigger"]), ("undo", [])]
    assert_replays(api, sid)
    # bad words are the worker's 422, as in the embedded service
    bad = api.post("/api/scenes", json={"text": "   "})
    assert bad.status_code == 422 and bad.headers["content-type"].startswith("application/problem+json"), bad.text
