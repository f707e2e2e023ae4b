"""The knowledge base's store (app/store/skills.py): skills survive a restart, a name is replaced only on purpose,
concurrent writers of one name never both win, and a failed change leaves the store as it was."""

from __future__ import annotations

import threading

import pytest

from app.errors import ConflictError, NotFoundError, SketchbotInputError
from app.store import SkillStore

RECORD = {"name": "sort by colour", "precondition": ["Adjacent(a,b)", "Idle"], "postcondition": ["In(a,b)", "Idle"]}


def test_skills_survive_a_restart_and_names_are_normalised(tmp_path):
    store = SkillStore(tmp_path)
    row = store.put("Sort  by Colour", RECORD)
    assert row.name == "sort by colour" and row.version == 1
    store.close()
    again = SkillStore(tmp_path)
    assert again.get("sort by colour").record == RECORD
    assert [r.name for r in again.all()] == ["sort by colour"]
    with pytest.raises(SketchbotInputError):
        again.put("   ", RECORD)


def test_a_name_that_exists_is_replaced_only_when_asked(tmp_path):
    store = SkillStore(tmp_path)
    store.put("pick up", {"v": 1})
    with pytest.raises(ConflictError, match="exists already"):
        store.put("pick up", {"v": 2})
    assert store.get("pick up").record == {"v": 1}
    assert store.put("pick up", {"v": 2}, replace=True).version == 2
    with pytest.raises(ConflictError, match="changed meanwhile"):
        store.put("pick up", {"v": 3}, replace=True, expected_version=1)
    assert store.get("pick up").record == {"v": 2}


def test_rename_and_delete(tmp_path):
    store = SkillStore(tmp_path)
    store.put("pack", {"name": "pack"})
    store.put("put", {"name": "put"})
    with pytest.raises(ConflictError):
        store.rename("pack", "put")
    moved = store.rename("pack", "Pack the bottles")
    assert moved.name == "pack the bottles" and moved.record["name"] == "Pack the bottles"
    with pytest.raises(NotFoundError):
        store.get("pack")
    store.delete("put")
    with pytest.raises(NotFoundError):
        store.delete("put")
    assert [r.name for r in store.all()] == ["pack the bottles"]


def test_two_writers_of_one_new_name_never_both_win(tmp_path):
    stores = [SkillStore(tmp_path), SkillStore(tmp_path)]  # two connections, as two server processes have
    won, lost = [], []
    barrier = threading.Barrier(2)

    def teach(k: int) -> None:
        barrier.wait()
        try:
            stores[k].put("sort", {"by": k})
            won.append(k)
        except ConflictError:
            lost.append(k)

    threads = [threading.Thread(target=teach, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(won) == 1 and len(lost) == 1
    assert stores[0].get("sort").record == {"by": won[0]}
