"""Each workcell session's physics in a process of its own (app/api/workcell_process.py): the runner answers as the
in-process one does, errors keep their class across the pipe, and a physics process that dies ends its session's
command with a clear 503, never a hang or a dead server."""

from __future__ import annotations

import os
import signal
import threading
import time

import pytest

from app.api.workcell_process import ProcessRunner
from app.api.workcell_runner import Stopped
from app.errors import SketchbotInputError, UnavailableError
from tests.api.problems import is_problem
from tests.api.test_workcell_api import PICK, create, read_events


def test_the_world_lives_in_another_process_and_answers_like_the_in_process_one():
    from app.api.workcell_runner import SessionRunner

    a, b = ProcessRunner("pick_big_brown", 0), ProcessRunner("pick_big_brown", 1)
    try:
        assert len({os.getpid(), a.pid, b.pid}) == 3
        here = SessionRunner("pick_big_brown", 0)
        try:
            assert a.state() == here.state()  # the same seeded world, perceived the same
        finally:
            here.close()
        assert a.png("side").startswith(b"\x89PNG")
        heard: list[str] = []
        pictures: list[str] = []
        record = a.run(
            PICK, scripted=False, listener=lambda k, p: heard.append(k), on_picture=lambda m, _: pictures.append(m)
        )
        assert record["status"] == "succeeded", record["message"]
        assert heard.count("des") == len(record["events"]) > 5
        assert pictures[0] == "start" and pictures[-1] == "end"
        assert "In(brown_big,gripper)" in a.state()["facts"]
    finally:
        a.close()
        b.close()
    assert a._process.exitcode == 0 and b._process.exitcode == 0


def test_errors_keep_their_class_across_the_pipe():
    with pytest.raises(SketchbotInputError, match="unknown workcell scenario"):
        ProcessRunner("no such scenario", 0)
    runner = ProcessRunner("pick_big_brown", 0)
    try:
        with pytest.raises(SketchbotInputError, match="no object 'B9'") as err:
            runner.inject("knock_off", ("B9",))
        assert err.value.extra == {"field": "object"} and err.value.status == 422
        with pytest.raises(SketchbotInputError, match="unknown camera view"):
            runner.png("underneath")
    finally:
        runner.close()


def test_reads_during_a_command_are_answered_at_its_next_event_and_stop_ends_it():
    runner = ProcessRunner("castle", 0)
    seen: list[tuple[float, int]] = []
    outcome: list[BaseException] = []

    heard: list[str] = []

    def listen(kind: str, payload: dict) -> None:
        if kind == "des":
            heard.append(kind)
        if kind == "des" and len(seen) < 2:  # the service asks for a picture and the state from inside the stream
            seen.append((runner.state()["time"], len(runner.png("front"))))

    def work() -> None:
        try:
            runner.run(runner_command(), scripted=False, listener=listen, on_picture=lambda m, p: None)
        except BaseException as exc:
            outcome.append(exc)

    worker = threading.Thread(target=work)
    worker.start()
    deadline = time.monotonic() + 60
    while len(seen) < 2 and time.monotonic() < deadline:
        time.sleep(0.02)
    assert len(seen) == 2 and seen[1][0] >= seen[0][0] and seen[0][1] > 1000
    runner.stop()
    worker.join(timeout=30)
    assert not worker.is_alive()
    # ended early: the castle has 88 events; those the child sent before the stop reached it are still heard
    assert len(heard) < 40, len(heard)
    assert len(outcome) == 1 and isinstance(outcome[0], Stopped)
    runner.close()


def runner_command() -> str:
    from app.workcell.scenarios import task

    return task("castle", 0).command


def test_a_killed_physics_process_ends_the_command_with_503_and_every_later_call_too():
    runner = ProcessRunner("castle", 0)
    outcome: list[BaseException] = []
    events: list[str] = []

    def work() -> None:
        try:
            runner.run(runner_command(), scripted=False, listener=lambda k, p: events.append(k),
                       on_picture=lambda m, p: None)
        except BaseException as exc:
            outcome.append(exc)

    worker = threading.Thread(target=work)
    worker.start()
    deadline = time.monotonic() + 60
    while events.count("des") < 3 and time.monotonic() < deadline:
        time.sleep(0.02)
    os.kill(runner.pid, signal.SIGKILL)
    worker.join(timeout=10)
    assert not worker.is_alive()
    assert len(outcome) == 1 and isinstance(outcome[0], UnavailableError), outcome
    assert "exit code -9" in outcome[0].detail and outcome[0].status == 503
    for call in (runner.state, lambda: runner.png("front"), lambda: runner.inject("knock_off", ("W1",))):
        with pytest.raises(UnavailableError, match="close this session"):
            call()
    runner.close()  # nothing to close: returns at once


def test_the_api_reports_a_lost_physics_process_and_keeps_serving(client):
    s = create(client, "castle")
    live = client.app.state.workcell._sessions[s["id"]]
    assert live.runner.pid != os.getpid()
    assert client.post(s["links"]["commands"] + "?wait=false", json={"text": runner_command()}).status_code == 202
    read_events(client, s["id"], until="des")  # the castle is being built
    os.kill(live.runner.pid, signal.SIGKILL)
    # the server notices the death on its own time (under load, after this read had ended at a DES event): read the
    # recorded events again until the command's end is among them (at most 60 s)
    for _ in range(600):
        finished = read_events(client, s["id"], until="command_finished", follow=False)[-1]
        if finished["kind"] == "command_finished":
            break
        time.sleep(0.1)
    assert finished["status"] == "failed" and "ended (exit code -9)" in finished["message"]
    is_problem(client.get(s["links"]["camera"], params={"view": "side"}), 503)
    assert client.get("/api/health").status_code == 200
    assert client.delete(s["links"]["self"]).status_code == 204
    assert client.get(f"/api/workcell/runs/{s['id']}").json()["requests"][0]["outcome"]["status"] == "failed"
    other = create(client)  # a new session gets a new process
    assert client.app.state.workcell._sessions[other["id"]].runner.pid not in (None, live.runner.pid)


def test_the_physics_can_run_in_the_servers_process(make_client):
    client = make_client(workcell_isolation="thread")
    s = create(client)
    live = client.app.state.workcell._sessions[s["id"]]
    assert not hasattr(live.runner, "pid")  # the in-process runner
    r = client.post(s["links"]["commands"], json={"text": PICK})
    assert r.status_code == 200 and r.json()["record"]["status"] == "succeeded", r.text
