"""Generation in worker processes (app/api/generation.py): the same revisions as in threads, a worker killed
mid-job, the server answering while every worker is busy, time-outs.

The stand-in pipeline runs in real worker processes (started from the fork server, made by a picklable factory);
the first test runs the real pipeline in both executors."""

from __future__ import annotations

import functools
import json
import os
import signal
import time
from collections.abc import Callable
from pathlib import Path

import httpx
import pytest
from fastapi.testclient import TestClient

from app.api import create_app
from app.api.generation import ProcessExecutor
from app.pipeline import ARTEFACTS
from app.settings import Settings
from app.store import SceneStore
from tests.api.fakes import FakePipeline, WorkerFake
from tests.api.problems import is_problem
from tests.api.serve import serve


def wait_for(what: Callable[[], object], timeout_s: float = 60.0) -> object:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if value := what():
            return value
        time.sleep(0.02)
    raise AssertionError(f"timed out waiting for {what}")


def pool(workers: int = 2, **fake: object) -> ProcessExecutor:
    return ProcessExecutor(functools.partial(WorkerFake, **fake), workers, FakePipeline.stages)


def events_of(client, url: str) -> list[dict]:
    with client.stream("GET", url) as stream:
        return [json.loads(line[6:]) for line in stream.iter_lines() if line.startswith("data: ")]


def revisions_of(data_dir: Path, scene_id: str) -> list[tuple[dict, dict[str, bytes]]]:
    """Each revision's record (without its timings, which are the clock's) and files (scene.json parsed the
    same way), from the store."""
    store = SceneStore(data_dir, durable=False)
    try:
        out = []
        for r in store.list_revisions(scene_id):
            record = {k: v for k, v in store.get_revision(scene_id, r.n).record.items() if k != "timings"}
            files = {name: store.artefact_path(scene_id, r.n, name).read_bytes()
                     for name in store.artefact_names(scene_id, r.n)}
            scene_json = json.loads(files.pop("scene.json"))
            scene_json.pop("timings", None)
            out.append((record, {**files, "scene.json": scene_json}))
        return out
    finally:
        store.close()


def create_edit_undo(client: TestClient, text: str, seed: int, edits: list[str]) -> str:
    scene = client.post("/api/scenes", json={"text": text, "seed": seed})
    assert scene.status_code == 201, scene.text
    sid = scene.json()["id"]
    for edit in edits:
        assert client.post(f"/api/scenes/{sid}/edits", json={"text": edit}).status_code == 201
    undone = client.post(f"/api/scenes/{sid}/undo")
    assert undone.status_code == 201 and undone.json()["edits"] == edits[:-1]
    # an edit from the undone revision: its state is the cached one of the revision undone to
    again = client.post(f"/api/scenes/{sid}/edits", json={"text": edits[-1]})
    assert again.status_code == 201 and again.json()["revision"] == len(edits) + 3
    return sid


def test_fake_pipeline_makes_the_same_revisions_in_processes_and_threads(tmp_path):
    made = {}
    for mode in ("thread", "process"):
        data = tmp_path / mode
        generation = pool() if mode == "process" else None
        app = create_app(Settings(data_dir=data), pipeline=FakePipeline() if generation is None else None,
                         generation=generation)
        with TestClient(app) as client:
            sid = create_edit_undo(client, "a dog", 4, ["make the dog bigger", "make the dog bigger"])
            if generation is not None:
                pids = generation.pids()
                assert len(pids) == 2 and os.getpid() not in pids
        made[mode] = revisions_of(data, sid)
    wait_for(lambda: not any(Path(f"/proc/{pid}").exists() for pid in pids), 10)  # shut down with the server
    assert len(made["process"]) == 5
    assert made["process"] == made["thread"]


@pytest.mark.slow
def test_real_pipeline_makes_the_same_revisions_in_processes_and_threads(tmp_path):
    """States cross to the workers and back as pickles: an edit of an unpickled state must make the files an edit
    of the object makes, byte for byte."""
    made = {}
    for mode in ("thread", "process"):
        data = tmp_path / mode
        with TestClient(create_app(Settings(data_dir=data, generation=mode))) as client:
            if mode == "process":
                assert isinstance(client.app.state.service.generation, ProcessExecutor)
            sid = create_edit_undo(client, "A cat is sleeping on a bed next to a lamp.", 3,
                                   ["make the cat bigger", "move the lamp to the left"])
        made[mode] = revisions_of(data, sid)
    assert [sorted(files) for _, files in made["process"]] == [sorted(ARTEFACTS)] * 5
    assert all(files["scene.json"] == record for record, files in made["process"])
    assert made["process"] == made["thread"]


def test_a_worker_killed_mid_job_is_replaced_and_the_job_runs_again(tmp_path):
    hold = tmp_path / "hold"
    hold.touch()
    generation = pool(hold=str(hold))
    with serve(create_app(Settings(data_dir=tmp_path / "data"), generation=generation)) as (_, port), \
            httpx.Client(base_url=f"http://127.0.0.1:{port}", timeout=60) as client:
        wait_for(lambda: len(generation.pids()) == 2)
        job = client.post("/api/scenes?wait=false", json={"text": "a dog", "seed": 1}).json()
        (victim,) = wait_for(generation.busy_pids)
        os.kill(victim, signal.SIGKILL)
        wait_for(lambda: generation.replaced == 1 and len(generation.pids()) == 2)
        assert victim not in generation.pids()
        wait_for(generation.busy_pids)  # the second run, held too
        hold.unlink()
        events = events_of(client, f"/api/scenes/{job['id']}/events?job={job['job']}")
        kinds = [e["kind"] for e in events]
        assert kinds[0] == "accepted" and kinds[-1] == "done" and kinds.count("retrying") == 1
        retry = events[kinds.index("retrying")]
        assert retry["attempt"] == 2 and "ended while running the job" in retry["reason"]
        row = client.get(f"/api/jobs/{job['job']}").json()
        assert (row["status"], row["attempts"], row["revision"]) == ("done", 2, 1)
        listed = client.get(f"/api/scenes/{job['id']}/revisions").json()["revisions"]
        assert [r["revision"] for r in listed] == [1]  # stored once
        # the service keeps serving, on the new worker too
        assert client.get("/api/health").status_code == 200
        for seed in range(4):
            assert client.post("/api/scenes", json={"text": "a cat", "seed": seed}).status_code == 201


def test_a_job_whose_worker_is_lost_on_its_last_run_fails(tmp_path):
    hold = tmp_path / "hold"
    hold.touch()
    generation = pool(workers=1, hold=str(hold))
    with TestClient(create_app(Settings(data_dir=tmp_path / "data", workers=1), generation=generation)) as client:
        client.app.state.service.max_attempts = 1
        job = client.post("/api/scenes?wait=false", json={"text": "a dog"}).json()
        (victim,) = wait_for(generation.busy_pids)
        os.kill(victim, signal.SIGKILL)
        events = events_of(client, f"/api/scenes/{job['id']}/events?job={job['job']}")
        assert events[-1]["kind"] == "error" and events[-1]["status"] == 503
        assert "given up after 1 runs" in events[-1]["detail"]
        problem = is_problem(client.get(f"/api/scenes/{job['id']}"), 503)
        assert problem["title"] == "Generation worker lost"
        assert client.get(f"/api/jobs/{job['job']}").json()["status"] == "failed"
        hold.unlink()
        assert client.post("/api/scenes", json={"text": "a cat"}).status_code == 201  # on the replacement


def test_the_server_answers_while_every_worker_is_busy(tmp_path):
    """Two workers spinning a core each; meanwhile health, a download and a progress stream are answered, each
    within 2 s (generous: milliseconds on an idle machine; 0.2-0.5 s measured with the machine's load average at 7,
    where before the workers ran at a lower priority than the server the slowest took 1.1 s)."""
    hold = tmp_path / "hold"
    generation = pool(hold=str(hold), spin=True)
    with serve(create_app(Settings(data_dir=tmp_path / "data"), generation=generation)) as (_, port), \
            httpx.Client(base_url=f"http://127.0.0.1:{port}", timeout=30) as client:
        done = client.post("/api/scenes", json={"text": "a bird"}).json()
        hold.touch()
        jobs = [client.post("/api/scenes?wait=false", json={"text": f"a dog {i}"}).json() for i in range(2)]
        wait_for(lambda: len(generation.busy_pids()) == 2)
        slowest = 0.0
        for _ in range(20):
            for url in ("/api/health", f"/api/scenes/{done['id']}/revisions/1/drawing.svg"):
                start = time.perf_counter()
                assert client.get(url).status_code == 200
                slowest = max(slowest, time.perf_counter() - start)
        with client.stream("GET", f"/api/scenes/{jobs[0]['id']}/events?job={jobs[0]['job']}") as stream:
            start = time.perf_counter()
            lines = stream.iter_lines()
            first = next(line for line in lines if line.startswith("data: "))
            second = next(line for line in lines if line.startswith("data: "))
            slowest = max(slowest, time.perf_counter() - start)
        assert json.loads(first[6:])["kind"] == "accepted" and json.loads(second[6:])["kind"] == "stage_started"
        assert len(generation.busy_pids()) == 2  # still busy: every answer above came while both were
        assert slowest < 2.0, f"the slowest answer took {slowest:.3f} s"
        hold.unlink()
        for job in jobs:
            assert events_of(client, f"/api/scenes/{job['id']}/events?job={job['job']}")[-1]["kind"] == "done"


def test_a_timed_out_job_is_abandoned_and_lands_no_revision(tmp_path):
    hold = tmp_path / "hold"
    hold.touch()
    generation = pool(hold=str(hold))
    data = tmp_path / "data"
    with TestClient(create_app(Settings(data_dir=data, request_timeout_s=0.5), generation=generation)) as client:
        wait_for(lambda: len(generation.pids()) == 2)
        slow = client.post("/api/scenes", json={"text": "a dog"})
        problem = is_problem(slow, 503)
        assert problem["title"] == "Generation timed out"
        wait_for(lambda: generation.replaced == 1 and len(generation.pids()) == 2)  # its worker was killed
        hold.unlink()
        scene_id = client.get(f"/api/jobs/{problem['job']}").json()["scene_id"]
        assert client.get(f"/api/jobs/{problem['job']}").json()["status"] == "failed"
        assert is_problem(client.get(f"/api/scenes/{scene_id}"), 503)["title"] == "Generation timed out"
        assert client.post("/api/scenes", json={"text": "a cat"}).status_code == 201
    store = SceneStore(data, durable=False)
    try:
        assert store.count_scenes() == 1  # the cat's; the dog's run never landed
    finally:
        store.close()


def test_workers_that_cannot_start_fail_the_jobs_with_the_reason(tmp_path):
    """A setting every worker trips on (a spaCy model not installed): jobs fail with why, not wait for ever."""
    settings = Settings(data_dir=tmp_path / "data", spacy_model="no_such_spacy_model_xyz")
    with TestClient(create_app(settings)) as client:
        assert isinstance(client.app.state.service.generation, ProcessExecutor)
        problem = is_problem(client.post("/api/scenes", json={"text": "a dog"}), 503)
        assert problem["title"] == "Generation unavailable"
        assert "no_such_spacy_model_xyz" in problem["detail"] and "not installed" in problem["detail"]
        assert client.get("/api/health").status_code == 200
