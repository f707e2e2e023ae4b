"""Workcell runs in the SQLite store: records, requests, snapshots, concurrent writers, crash leftovers."""

from __future__ import annotations

import threading

import pytest

from app.errors import ConflictError, NotFoundError
from app.store import SceneStore, WorkcellStore


@pytest.fixture()
def store(tmp_path):
    s = WorkcellStore(tmp_path / "data", durable=False)
    yield s
    s.close()


def test_a_run_and_its_record_read_back_after_reopening(tmp_path):
    store = WorkcellStore(tmp_path / "data")
    run = store.create_run("pick_swap", 3, {"events": []})
    version = store.save_record(run.id, {"events": ["move(pregrasp)"]}, expected_version=run.version)
    n = store.add_request(run.id, "command", {"text": "grasp the orange block"})
    store.finish_request(run.id, n, {"status": "done"})
    store.close()

    again = WorkcellStore(tmp_path / "data")
    row = again.get_run(run.id)
    assert (row.scenario, row.seed, row.status, row.version) == ("pick_swap", 3, "live", version)
    assert row.record == {"events": ["move(pregrasp)"]}
    [request] = again.requests(run.id)
    assert (request.n, request.kind, request.body["text"], request.outcome) == (
        1,
        "command",
        "grasp the orange block",
        {"status": "done"},
    )
    again.close()


def test_the_scene_store_and_the_workcell_store_share_one_database(tmp_path):
    scenes = SceneStore(tmp_path / "data", durable=False)
    runs = WorkcellStore(tmp_path / "data", durable=False)
    scenes.create_scene("a dog", 0, {"r": 1}, {"scene.png": b"x"})
    runs.create_run("castle", 0, {})
    assert scenes.database_path == runs.database_path
    assert (scenes.count_scenes(), runs.count_runs()) == (1, 1)
    assert scenes.integrity_check() == "ok"
    scenes.close()
    runs.close()


def test_a_stale_record_write_is_refused(store):
    run = store.create_run("castle", 0, {"k": 0})
    store.save_record(run.id, {"k": 1}, expected_version=1)
    with pytest.raises(ConflictError, match="version 2, expected 1"):
        store.save_record(run.id, {"k": "stale"}, expected_version=1)
    assert store.get_run(run.id).record == {"k": 1}


def test_missing_runs_are_not_found(store):
    with pytest.raises(NotFoundError):
        store.get_run("0" * 16)
    with pytest.raises(NotFoundError):
        store.add_request("0" * 16, "command", {})
    with pytest.raises(NotFoundError):
        store.save_record("0" * 16, {})
    run = store.create_run("castle", 0, {})
    with pytest.raises(NotFoundError):
        store.snapshot_path(run.id, 1)


def test_concurrent_writers_on_two_connections_lose_nothing(tmp_path):
    """Two stores (two connections, as two processes would have) append to one run from 8 threads at once:
    every request gets its own number, gapless, and every compare-and-swap increment of the record lands once."""
    a = WorkcellStore(tmp_path / "data", durable=False)
    b = WorkcellStore(tmp_path / "data", durable=False)
    run = a.create_run("castle", 0, {"count": 0})
    errors: list[BaseException] = []

    def work(store: WorkcellStore, worker: int) -> None:
        try:
            for i in range(10):
                store.add_request(run.id, "command", {"worker": worker, "i": i})
                while True:  # read-modify-write of the record, retried on a stale version
                    row = store.get_run(run.id)
                    try:
                        store.save_record(run.id, {"count": row.record["count"] + 1}, expected_version=row.version)
                        break
                    except ConflictError:
                        continue
        except BaseException as exc:  # reported below: a thread's failure must fail the test
            errors.append(exc)

    threads = [threading.Thread(target=work, args=(a if k % 2 else b, k)) for k in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert errors == []
    numbers = [r.n for r in a.requests(run.id)]
    assert numbers == list(range(1, 81))
    assert a.get_run(run.id).record == {"count": 80}
    a.close()
    b.close()


def test_snapshots_are_kept_as_files_and_a_crash_leftover_is_swept(tmp_path):
    store = WorkcellStore(tmp_path / "data", durable=False)
    run = store.create_run("pick_swap", 0, {})
    png = b"\x89PNG\r\n\x1a\n" + b"x" * 100
    shot = store.add_snapshot(run.id, "start", png)
    assert store.snapshot_path(run.id, shot.n).read_bytes() == png
    leftover = store.artefact_root / run.id / "abc-after-2.png"  # a file whose row never landed
    leftover.write_bytes(b"half")
    (store.artefact_root / run.id / ".x.png.tmp").write_bytes(b"")
    removed = store.sweep()
    assert {p.name for p in removed} == {"abc-after-2.png", ".x.png.tmp"}
    assert store.snapshot_path(run.id, shot.n).read_bytes() == png
    with pytest.raises(ValueError):
        store.add_snapshot(run.id, "../escape", png)
    store.close()


def test_live_runs_of_a_stopped_process_are_closed_at_start_up(store):
    live = store.create_run("castle", 0, {})
    assert store.close_live_runs() == 1
    assert store.get_run(live.id).status == "closed"
