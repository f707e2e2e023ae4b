"""The distributed deployment on the real services (PostgreSQL, Redis, Celery worker processes): the same answers
as the embedded service, faults of workers, API nodes and Redis, and the revisions still equal their replays."""

from __future__ import annotations

import contextlib
import json
import os
import signal
import threading
import time
from pathlib import Path

import httpx
import pytest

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


def follow(client: httpx.Client, path: str, into: list[dict], timeout_s: float = 90.0) -> None:
    """Read the SSE stream at ``path`` into ``into`` until it ends."""
    with client.stream("GET", path, timeout=timeout_s) as stream:
        for line in stream.iter_lines():
            if line.startswith("data: "):
                into.append(json.loads(line[len("data: "):]))


def running_worker(cluster: Cluster, redis_client, timeout_s: float = 30.0) -> tuple[int, int]:
    """(pid of the worker process running the one run in flight, pid of its node)."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        for key in redis_client.scan_iter(match=f"{cluster.prefix}run:*:worker"):
            pid = int(redis_client.get(key).decode().rsplit(":", 1)[1])
            for node in cluster.nodes:
                if node.process.poll() is None and os.getpgid(pid) == node.process.pid:
                    return pid, node.process.pid
        time.sleep(0.05)
    raise AssertionError("no worker took the run")


def background(target, *args) -> threading.Thread:
    thread = threading.Thread(target=target, args=args, daemon=True)
    thread.start()
    return thread


@pytest.mark.parametrize("what", ["node", "process"])
def test_kill_9_of_a_worker_mid_generation_the_other_finishes_it(cluster: Cluster, redis_url, what):
    """kill -9 of the node running a job (the API node sees its heartbeat lapse and sends the run again) or of
    the worker process running it (its node puts the message back at once): the job is done by another worker
    process, the client's stream reports it, and the revision is stored once."""
    import redis

    cluster.worker("w1")
    cluster.worker("w2")
    api = cluster.api("api")
    hold = cluster.worker_dir / HOLD
    hold.touch()
    accepted = api.post("/api/scenes", params={"wait": "false"}, json={"text": "a cat", "seed": 3})
    assert accepted.status_code == 202, accepted.text
    job = accepted.json()
    events: list[dict] = []
    started = time.monotonic()
    reader = background(follow, api, job["links"]["events"], events)
    r = redis.Redis.from_url(redis_url)
    pid, node_pid = running_worker(cluster, r)
    if what == "node":
        os.killpg(node_pid, signal.SIGKILL)
    else:
        os.kill(pid, signal.SIGKILL)
    r.delete(*r.scan_iter(match=f"{cluster.prefix}run:*:worker"))
    hold.unlink()
    reader.join(90)
    assert not reader.is_alive(), events
    print(f"{what} killed: done {time.monotonic() - started:.1f} s after the job was accepted")
    kinds = [e["kind"] for e in events]
    assert kinds[0] == "accepted" and kinds[-1] == "done", kinds
    assert "retrying" in kinds, kinds  # the second run says so
    assert events[-1]["revision"] == 1
    second, _ = running_worker(cluster, r, timeout_s=1)  # the run that finished it recorded its worker
    assert second != pid
    sid = job["id"]
    revs = api.get(f"/api/scenes/{sid}/revisions").json()["revisions"]
    assert [rev["revision"] for rev in revs] == [1], revs  # stored once
    assert api.get(f"/api/jobs/{job['job']}").json()["status"] == "done"
    assert_replays(api, sid)
    r.close()


def test_two_api_nodes_share_scenes_and_streams(cluster: Cluster):
    cluster.worker("w1")
    cluster.worker("w2")
    one, two = cluster.api("api1"), cluster.api("api2")
    created = one.post("/api/scenes", json={"text": "a house and a tree", "seed": 1})
    assert created.status_code == 201, created.text
    sid = created.json()["id"]
    edited = two.post(f"/api/scenes/{sid}/edits", json={"text": "make the tree bigger"})
    assert edited.status_code == 201 and edited.json()["revision"] == 2, edited.text
    undone = one.post(f"/api/scenes/{sid}/undo")
    assert undone.status_code == 201 and undone.json()["revision"] == 3, undone.text
    for client in (one, two):
        revs = client.get(f"/api/scenes/{sid}/revisions").json()["revisions"]
        assert [(r["action"], r["edits"]) for r in revs] == [
            ("create", []), ("edit", ["make the tree bigger"]), ("undo", [])]
        assert client.get(f"/api/scenes/{sid}").json()["revision"] == 3
        assert_replays(client, sid)
    # a job accepted by one node, followed on the other from its start and after its end (late subscriber)
    hold = cluster.worker_dir / HOLD
    hold.touch()
    accepted = one.post(f"/api/scenes/{sid}/edits", params={"wait": "false"}, json={"text": "add a dog"})
    assert accepted.status_code == 202, accepted.text
    job = accepted.json()
    live: list[dict] = []
    reader = background(follow, two, job["links"]["events"], live)
    time.sleep(1.0)
    hold.unlink()
    reader.join(60)
    assert not reader.is_alive()
    kinds = [e["kind"] for e in live]
    assert kinds[0] == "accepted" and "stage_started" in kinds and kinds[-1] == "done", kinds
    assert live[-1]["revision"] == 4
    late: list[dict] = []
    follow(two, job["links"]["events"], late)
    assert late[-1] == {"kind": "done", "revision": 4, "job": job["job"]}
    assert two.get(f"/api/scenes/{sid}").json()["revision"] == 4


def test_a_redis_restart_is_a_503_and_then_passes(pg_dsn, tmp_path):
    """Redis stops: a new job is a 503 problem+json while stored scenes still download; Redis back on the same
    port: jobs run again, with no restart of the API node or the worker."""
    from tests.conftest import require_tool
    from tests.services import LocalRedis

    program = require_tool("redis")
    server = LocalRedis(Path(program))
    server.start()
    with contextlib.ExitStack() as stack:
        cluster = Cluster(pg_dsn, server.url, "sketchbot-restart:", tmp_path, stack)
        try:
            cluster.worker("w1")
            api = cluster.api("api")
            first = api.post("/api/scenes", json={"text": "a boat", "seed": 2})
            assert first.status_code == 201, first.text
            sid = first.json()["id"]
            server.stop()
            down = api.post("/api/scenes", json={"text": "a car", "seed": 2})
            assert down.status_code == 503, down.text
            assert down.headers["content-type"].startswith("application/problem+json")
            assert "Retry-After" in down.headers
            assert api.get(f"/api/scenes/{sid}/files/scene.png").status_code == 200  # the store still serves
            server = LocalRedis(Path(program), port=server.port)
            server.start()
            deadline = time.monotonic() + 90
            while True:
                again = api.post("/api/scenes", json={"text": "a car", "seed": 2})
                if again.status_code == 201 or time.monotonic() > deadline:
                    break
                assert again.status_code == 503, again.text
                time.sleep(1)
            assert again.status_code == 201, again.text
            edited = api.post(f"/api/scenes/{sid}/edits", json={"text": "make the boat bigger"})
            assert edited.status_code == 201, edited.text
            for scene in (sid, again.json()["id"]):
                assert_replays(api, scene)
        finally:
            stack.close()
            cluster.close()
            server.stop()


def test_an_api_node_restarted_mid_stream_the_client_reconnects_and_sees_the_result(cluster: Cluster):
    """kill -9 of the API node that accepted a job while it runs: the client's stream breaks; it reconnects to
    the other node, and once the first node is started again (it runs the job again) the stream ends with the
    revision, stored once."""
    from tests.services import free_port

    cluster.worker("w1")
    other = cluster.api("api2")
    port = free_port()
    node = cluster.api_process("api1", port)
    first = httpx.Client(base_url=f"http://127.0.0.1:{port}", timeout=60)
    created = first.post("/api/scenes", json={"text": "a dog", "seed": 5})
    assert created.status_code == 201, created.text
    sid = created.json()["id"]
    hold = cluster.worker_dir / HOLD
    hold.touch()
    accepted = first.post(f"/api/scenes/{sid}/edits", params={"wait": "false"}, json={"text": "add a cat"})
    assert accepted.status_code == 202, accepted.text
    job = accepted.json()
    broken: list[dict] = []
    reader = background(_quiet, follow, first, job["links"]["events"], broken)
    deadline = time.monotonic() + 30
    while not any(e["kind"] == "stage_started" for e in broken) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert any(e["kind"] == "stage_started" for e in broken), broken
    node.kill()
    reader.join(30)
    assert not reader.is_alive() and broken[-1]["kind"] not in ("done", "error"), broken
    resumed: list[dict] = []
    reader = background(follow, other, job["links"]["events"], resumed)  # the client reconnects, elsewhere
    hold.unlink()
    cluster.api_process("api1", port)  # back: it runs the job again
    reader.join(60)
    assert not reader.is_alive(), resumed
    assert resumed[0]["kind"] == "accepted" and resumed[-1]["kind"] == "done", resumed
    assert resumed[-1]["revision"] == 2
    revs = other.get(f"/api/scenes/{sid}/revisions").json()["revisions"]
    assert [r["revision"] for r in revs] == [1, 2] and revs[1]["edits"] == ["add a cat"], revs  # stored once
    assert_replays(other, sid)
    first.close()


def _quiet(function, *args) -> None:
    """``function(*args)``, a broken connection ending it quietly (the node was killed under it)."""
    with contextlib.suppress(httpx.HTTPError):
        function(*args)


def test_a_worker_that_cannot_make_its_pipeline_fails_jobs_with_why(cluster: Cluster):
    cluster.factory = "tests.distributed.fakes:broken"
    cluster.worker("w1")
    api = cluster.api("api")
    answer = api.post("/api/scenes", json={"text": "a dog"})
    assert answer.status_code == 503, answer.text
    assert answer.headers["content-type"].startswith("application/problem+json")
    assert "could not make its pipeline" in answer.json()["detail"] and "no such model" in answer.json()["detail"]
