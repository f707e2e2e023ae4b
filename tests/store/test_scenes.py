from __future__ import annotations

import threading

import pytest

from app.errors import ConflictError, NotFoundError
from app.store import SceneStore


@pytest.fixture()
def store(tmp_path):
    s = SceneStore(tmp_path)
    yield s
    s.close()


def test_create_and_read_back(store):
    scene_id, n = store.create_scene("a dog", 3, {"k": 1}, {"scene.png": b"png", "drawing.svg": b"<svg/>"})
    assert n == 1
    row = store.get_scene(scene_id)
    assert (row.text, row.seed, row.latest) == ("a dog", 3, 1)
    rev = store.get_revision(scene_id)
    assert rev.record == {"k": 1} and rev.edits == [] and rev.action == "create"
    assert store.artefact_path(scene_id, 1, "scene.png").read_bytes() == b"png"


def test_revisions_append_and_survive_reopen(tmp_path):
    store = SceneStore(tmp_path)
    scene_id, _ = store.create_scene("a dog", 0, {"r": 1}, {"a.txt": b"1"})
    n = store.add_revision(scene_id, action="edit", edit_text="make the dog bigger", edits=["make the dog bigger"],
                           record={"r": 2}, artefacts={"a.txt": b"2"}, expected_latest=1)
    assert n == 2
    store.close()
    reopened = SceneStore(tmp_path)
    assert reopened.get_scene(scene_id).latest == 2
    assert [r.n for r in reopened.list_revisions(scene_id)] == [1, 2]
    assert reopened.get_revision(scene_id, 1).record == {"r": 1}
    assert reopened.artefact_path(scene_id, 2, "a.txt").read_bytes() == b"2"
    reopened.close()


def test_stale_edit_is_refused(store):
    scene_id, _ = store.create_scene("a dog", 0, {}, {"a": b""})
    store.add_revision(scene_id, action="edit", edit_text="x", edits=["x"], record={}, artefacts={"a": b""},
                       expected_latest=1)
    with pytest.raises(ConflictError):
        store.add_revision(scene_id, action="edit", edit_text="y", edits=["y"], record={}, artefacts={"a": b""},
                           expected_latest=1)
    assert store.get_scene(scene_id).latest == 2


def test_missing_things_are_not_found(store):
    with pytest.raises(NotFoundError):
        store.get_scene("0" * 16)
    scene_id, _ = store.create_scene("a dog", 0, {}, {"a": b""})
    with pytest.raises(NotFoundError, match="no revision 5"):
        store.get_revision(scene_id, 5)
    with pytest.raises(NotFoundError, match="no file"):
        store.artefact_path(scene_id, 1, "nope.png")


def test_concurrent_creations_all_land(store):
    ids: list[str] = []
    lock = threading.Lock()

    def create(i: int) -> None:
        scene_id, _ = store.create_scene(f"scene {i}", i, {"i": i}, {"f": str(i).encode()})
        with lock:
            ids.append(scene_id)

    threads = [threading.Thread(target=create, args=(i,)) for i in range(20)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(set(ids)) == 20 and store.count_scenes() == 20
    for scene_id in ids:
        rev = store.get_revision(scene_id)
        assert store.artefact_path(scene_id, 1, "f").read_bytes() == str(rev.record["i"]).encode()
