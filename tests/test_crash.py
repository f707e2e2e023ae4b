"""kill -9 the real server at random moments during creates and edits; nothing committed changes and
no accepted job is forgotten.

Each round: start `sketchbot serve` on the round's data directory, check what the last crash left
(the database passes integrity_check, no committed file changed, no ``.tmp`` left after the start-up
sweep, every job accepted before the crash ends done or failed), then send creates and edits
(synchronous and with wait=false) and kill the server with SIGKILL after a random delay.
"""

from __future__ import annotations

import hashlib
import random
import signal
import sqlite3
import threading
import time
from pathlib import Path

import httpx
import pytest

from bench._server import free_port, start_server

pytestmark = pytest.mark.slow

TEXTS = ["A lovely dog sits in front of a sofa in a room.", "A cat is sleeping on a bed next to a lamp.",
         "Two birds fly above a tree in a field.", "there is nothing to draw here"]
EDITS = ["make the dog bigger", "move the sofa to the left", "make the cat smaller", "add a bird above the tree"]


def committed_files(data_dir: Path) -> dict[str, str]:
    """sha256 of every file of every committed revision, keyed by scene/revision/name."""
    db = sqlite3.connect(f"file:{data_dir / 'sketchbot.sqlite3'}?mode=ro", uri=True)
    try:
        rows = db.execute("SELECT scene_id, n, dir FROM revisions").fetchall()
    finally:
        db.close()
    out = {}
    for scene_id, n, folder in rows:
        for path in sorted((data_dir / "scenes" / scene_id / (folder or str(n))).iterdir()):
            out[f"{scene_id}/{n}/{path.name}"] = hashlib.sha256(path.read_bytes()).hexdigest()
    return out


def unfinished_jobs(data_dir: Path) -> list[str]:
    """The jobs the store holds as accepted (not done, not failed)."""
    db = sqlite3.connect(f"file:{data_dir / 'sketchbot.sqlite3'}?mode=ro", uri=True)
    try:
        return [row[0] for row in db.execute("SELECT id FROM jobs WHERE status = 'accepted'")]
    finally:
        db.close()


def integrity(data_dir: Path) -> str:
    db = sqlite3.connect(data_dir / "sketchbot.sqlite3")
    try:
        return db.execute("PRAGMA integrity_check").fetchone()[0]
    finally:
        db.close()


def traffic(
    base: str, scenes: list[str], accepted: list[str], errors: list[str], rng: random.Random, until: float
) -> None:
    with httpx.Client(base_url=base, timeout=30) as client:
        while time.monotonic() < until:
            try:
                if scenes and rng.random() < 0.5:
                    sid = rng.choice(scenes)
                    wait = "false" if rng.random() < 0.6 else "true"
                    resp = client.post(f"/api/scenes/{sid}/edits?wait={wait}", json={"text": rng.choice(EDITS)})
                else:
                    wait = "false" if rng.random() < 0.6 else "true"
                    resp = client.post(f"/api/scenes?wait={wait}",
                                       json={"text": rng.choice(TEXTS), "seed": rng.randrange(100)})
            except httpx.HTTPError:  # the server was killed under us
                return
            if resp.status_code == 202:
                accepted.append(resp.json()["job"])
            elif resp.status_code == 201 and "revision" in resp.json() and resp.json()["revision"] == 1:
                scenes.append(resp.json()["id"])
            if resp.status_code >= 500:
                errors.append(resp.text)


def wait_finished(base: str, jobs: list[str], deadline_s: float = 240.0) -> dict[str, str]:
    """Poll every job until it is done or failed; their final states."""
    states: dict[str, str] = {}
    deadline = time.monotonic() + deadline_s
    with httpx.Client(base_url=base, timeout=30) as client:
        for job in jobs:
            while True:
                resp = client.get(f"/api/jobs/{job}")
                assert resp.status_code == 200, f"accepted job {job} is gone after the restart: {resp.text}"
                status = resp.json()["status"]
                if status in ("done", "failed"):
                    states[job] = status
                    break
                assert time.monotonic() < deadline, f"job {job} still {status}"
                time.sleep(0.2)
    return states


def test_kill_9_during_creates_and_edits_loses_nothing(tmp_path):
    rng = random.Random(20261217)
    data_dir = tmp_path / "data"
    port = free_port()
    base = f"http://127.0.0.1:{port}"
    scenes: list[str] = []
    accepted: list[str] = []
    before: dict[str, str] = {}
    outcomes: dict[str, str] = {}
    errors: list[str] = []
    leftovers = 0  # .tmp folders found right after a kill (the sweep's work)
    for _round in range(10):
        proc = start_server(data_dir, port, log=tmp_path / "server.log")
        try:
            if before:  # what the previous crash left
                # every job the store holds as accepted runs again now, also a synchronous one whose client was
                # killed before its answer: its .tmp folder is work in progress until it ends, not a leftover
                outcomes.update(wait_finished(base, sorted({*accepted, *unfinished_jobs(data_dir)})))
                after = committed_files(data_dir)
                changed = [k for k, digest in before.items() if after.get(k) != digest]
                assert changed == [], f"committed files changed or vanished: {changed[:5]}"
                assert not list((data_dir / "scenes").glob("*/.*.tmp")), "a .tmp folder survived the start-up"
                for scene_id in scenes:
                    assert httpx.get(f"{base}/api/scenes/{scene_id}", timeout=30).status_code == 200
            accepted.clear()
            until = time.monotonic() + 4
            threads = [threading.Thread(target=traffic, args=(base, scenes, accepted, errors,
                                                               random.Random(rng.random()), until)) for _ in range(3)]
            for t in threads:
                t.start()
            time.sleep(rng.uniform(0.3, 3.5))
        finally:
            proc.send_signal(signal.SIGKILL)
            proc.wait()
        for t in threads:
            t.join(60)
        assert integrity(data_dir) == "ok"
        leftovers += len(list((data_dir / "scenes").glob("*/.*.tmp")))
        before = committed_files(data_dir)
    proc = start_server(data_dir, port, log=tmp_path / "server.log")
    try:
        outcomes.update(wait_finished(base, accepted))
        assert all(before[k] == v for k, v in committed_files(data_dir).items() if k in before)
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    assert errors == []
    log = (tmp_path / "server.log").read_text(errors="replace")
    assert "Traceback" not in log, log[-3000:]
    assert "done" in outcomes.values()  # the rounds did resume real work
    print(f"crash test: {len(before)} committed files, {len(outcomes)} accepted jobs across kills "
          f"({sorted(outcomes.values()).count('done')} done), {leftovers} .tmp folders swept")
