"""Soak: concurrent edits, undos, failing requests, creates and event streams against one server, then
a check of every revision the store holds.

    .venv/bin/python bench/soak.py [--seconds 60] [--runs 5] [--editors 8] [--failing 6] [--creators 6] [--streams 30]

Each run starts `sketchbot serve` on a free loopback port with a fresh data directory. For
``--seconds`` it has ``--editors`` clients edit and undo one scene (the reference sentence: make the
dog bigger / smaller, move the sofa left / right, undo), ``--failing`` clients send requests that
must fail with 4xx (no drawable object, bad JSON, unknown ids, bad edits; synchronous and with
wait=false), ``--creators`` clients create scenes, and ``--streams`` clients hold the edited scene's
server-sent event stream open (reconnecting when it ends). Every request loop stops by itself.

Then the server stops and the store is checked, revision by revision, for every scene:
- the revision numbers are gapless, 1 … latest;
- the files equal the revision's record (``scene.json`` is the stored record, byte for byte);
- the files equal ``Pipeline.replay(text, seed, edits)`` byte for byte (``scene.json`` without its
  ``timings`` and ``trace``: measurements of the run, and the trace depends on what the verified
  library had already seen);
- an undo revision's files equal those of the revision it returned to.
The baseline of the run is one client editing alone; the figures are printed as ratios to it.
Exits 1 on any mismatch, 5xx or lost request.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
import tempfile
import threading
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import httpx
from _server import free_port, start_server, stop_server

REFERENCE = "A lovely dog sits in front of a sofa in a room. A chair is at the left side of the dog."
EDITS = ["make the dog bigger", "make the dog smaller", "move the sofa to the left", "move the sofa to the right"]
CREATES = ["A cat is sleeping on a bed next to a lamp.", "Two birds fly above a tree in a field.",
           "A girl is standing to the right of a horse.", "A cup is on a table."]


@dataclass
class Tally:
    status: Counter[str] = field(default_factory=Counter)
    lost: list[str] = field(default_factory=list)  # accepted work that never showed up
    edits_done: int = 0
    lock: threading.Lock = field(default_factory=threading.Lock)

    def expect(self, client: httpx.Client, accepted: httpx.Response, final: str) -> None:
        """Follow an accepted job (202) to its end; one that ends otherwise than ``final`` counts as lost."""
        job = accepted.json()["links"]["job"]
        while (state := client.get(job).json()["status"]) in ("accepted", "running"):
            time.sleep(0.2)
        if state != final:
            with self.lock:
                self.lost.append(f"{job} ended {state}, not {final}")

    def count(self, role: str, resp: httpx.Response) -> None:
        with self.lock:
            self.status[f"{role} {resp.status_code}"] += 1


def editor(base: str, scene_id: str, index: int, until: float, tally: Tally) -> None:
    with httpx.Client(base_url=base, timeout=300) as client:
        k = index
        while time.monotonic() < until:
            k += 1
            if k % 5 == 0:
                resp = client.post(f"/api/scenes/{scene_id}/undo")
            elif k % 3 == 0:  # accepted with 202: the job must end done or failed, never vanish
                resp = client.post(f"/api/scenes/{scene_id}/edits?wait=false", json={"text": EDITS[k % len(EDITS)]})
                if resp.status_code == 202:
                    tally.expect(client, resp, "done")
            else:
                resp = client.post(f"/api/scenes/{scene_id}/edits", json={"text": EDITS[k % len(EDITS)]})
            tally.count("edit", resp)
            if resp.status_code == 429:
                time.sleep(float(resp.headers.get("Retry-After", "1")))
            elif resp.status_code in (201, 202):
                with tally.lock:
                    tally.edits_done += 1


def failing(base: str, scene_id: str, index: int, until: float, tally: Tally) -> None:
    bad = [
        ("POST", "/api/scenes", {"json": {"text": "there is nothing here at all"}}),
        ("POST", "/api/scenes?wait=false", {"json": {"text": "qwerty uiop asdf"}}),
        ("POST", "/api/scenes", {"content": b"{not json", "headers": {"content-type": "application/json"}}),
        ("POST", f"/api/scenes/{scene_id}/edits", {"json": {"text": "gibberish flurble"}}),
        ("GET", "/api/scenes/0123456789abcdef", {}),
        ("GET", f"/api/scenes/{scene_id}/revisions/999999", {}),
        ("POST", "/api/scenes", {"json": {"text": ""}}),
    ]
    with httpx.Client(base_url=base, timeout=300) as client:
        k = index
        while time.monotonic() < until:
            k += 1
            method, url, kw = bad[k % len(bad)]
            resp = client.request(method, url, **kw)
            tally.count("failing", resp)
            if resp.status_code == 202:  # an accepted create that must fail: its job says so
                tally.expect(client, resp, "failed")
            if resp.status_code == 429:
                time.sleep(float(resp.headers.get("Retry-After", "1")))


def creator(base: str, index: int, until: float, tally: Tally) -> None:
    with httpx.Client(base_url=base, timeout=300) as client:
        k = index
        while time.monotonic() < until:
            k += 1
            resp = client.post("/api/scenes", json={"text": CREATES[k % len(CREATES)], "seed": k})
            tally.count("create", resp)
            if resp.status_code == 429:
                time.sleep(float(resp.headers.get("Retry-After", "1")))


def stream(base: str, scene_id: str, until: float, tally: Tally) -> None:
    with httpx.Client(base_url=base, timeout=httpx.Timeout(300, connect=30)) as client:
        while time.monotonic() < until:
            with client.stream("GET", f"/api/scenes/{scene_id}/events") as resp:
                tally.count("stream", resp)
                for _ in resp.iter_lines():
                    if time.monotonic() > until:
                        break
            time.sleep(0.25)


def load(base: str, scene_id: str, args: argparse.Namespace) -> Tally:
    tally = Tally()
    until = time.monotonic() + args.seconds
    threads = [threading.Thread(target=editor, args=(base, scene_id, i, until, tally)) for i in range(args.editors)]
    threads += [threading.Thread(target=failing, args=(base, scene_id, i, until, tally)) for i in range(args.failing)]
    threads += [threading.Thread(target=creator, args=(base, i, until, tally)) for i in range(args.creators)]
    threads += [threading.Thread(target=stream, args=(base, scene_id, until, tally), daemon=True)
                for _ in range(args.streams)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(args.seconds + 600)
    return tally


def _digest(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()[:12]


def check_store(data_dir: Path) -> tuple[int, list[str]]:
    """Every revision of every scene against its record and its replay; (revisions checked, mismatches)."""
    from app.pipeline import Pipeline
    from app.store import SceneStore

    pipeline = Pipeline()  # a fresh one, with its own verified library: the replay starts from nothing
    store = SceneStore(data_dir, durable=False)
    mismatches: list[str] = []
    checked = 0
    for scene_id in store.scene_ids():
        scene = store.get_scene(scene_id)
        revisions = store.list_revisions(scene_id)
        if [r.n for r in revisions] != list(range(1, scene.latest + 1)):
            mismatches.append(f"{scene_id}: revisions {[r.n for r in revisions]} are not 1..{scene.latest}")
        states: dict[tuple[str, ...], object] = {}
        expected: dict[tuple[str, ...], dict[str, bytes]] = {}
        for rev in revisions:
            checked += 1
            key = tuple(rev.edits)
            if key not in expected:
                base = max((k for k in states if key[: len(k)] == k), key=len, default=None)
                state = pipeline.create(scene.text, scene.seed) if base is None else states[base]
                for edit_text in key[len(base or ()):]:
                    state = pipeline.edit(state, edit_text)
                states[key] = state
                expected[key] = pipeline.artefacts(state)
            record = store.get_revision(scene_id, rev.n).record
            files = {name: store.artefact_path(scene_id, rev.n, name).read_bytes()
                     for name in store.artefact_names(scene_id, rev.n)}
            where = f"{scene_id} r{rev.n} ({rev.action} {list(rev.edits)})"
            if set(files) != set(expected[key]):
                mismatches.append(f"{where}: files {sorted(files)}")
                continue
            if files["scene.json"] != json.dumps(record, indent=2).encode():
                mismatches.append(f"{where}: scene.json is not the revision's record")
            for name, data in files.items():
                want = expected[key][name]
                if name == "scene.json":
                    got_doc, want_doc = json.loads(data), json.loads(want)
                    for volatile in ("timings", "trace"):
                        got_doc.pop(volatile, None)
                        want_doc.pop(volatile, None)
                    if got_doc != want_doc:
                        mismatches.append(f"{where}: scene.json differs from the replay")
                elif data != want:
                    mismatches.append(f"{where}: {name} {_digest(data)} differs from the replay {_digest(want)}")
    store.close()
    return checked, mismatches


def baseline(base: str, scene_id: str, count: int) -> float:
    """Seconds per edit with one client alone."""
    with httpx.Client(base_url=base, timeout=300) as client:
        start = time.perf_counter()
        for k in range(count):
            resp = client.post(f"/api/scenes/{scene_id}/edits", json={"text": EDITS[k % 2]})
            assert resp.status_code == 201, resp.text
        return (time.perf_counter() - start) / count


def one_run(args: argparse.Namespace, run: int) -> bool:
    with tempfile.TemporaryDirectory(prefix="sketchbot-soak-") as tmp:
        data_dir = Path(tmp) / "data"
        port = free_port()
        base = f"http://127.0.0.1:{port}"
        proc = start_server(data_dir, port, env={"SKETCHBOT_QUEUE_SIZE": str(args.queue_size)},
                            log=Path(tmp) / "server.log")
        try:
            scene_id = httpx.post(f"{base}/api/scenes", json={"text": REFERENCE}, timeout=300).json()["id"]
            alone = baseline(base, scene_id, 3)
            start = time.monotonic()
            tally = load(base, scene_id, args)
            elapsed = time.monotonic() - start
        finally:
            stop_server(proc)
        log_text = (Path(tmp) / "server.log").read_text(errors="replace")
        checked, mismatches = check_store(data_dir)
    five_xx = {k: v for k, v in tally.status.items() if int(k.split()[-1]) >= 500}
    unexpected_failing = {k: v for k, v in tally.status.items()  # must fail with 4xx, or be accepted (202)
                          if k.startswith("failing") and not (400 <= int(k.split()[-1]) < 500 or k.endswith(" 202"))}
    rate = tally.edits_done / elapsed
    print(f"run {run}: {elapsed:.0f} s, {checked} revisions checked, {len(mismatches)} mismatches, "
          f"{len(five_xx)} kinds of 5xx, {len(tally.lost)} accepted jobs lost")
    print(f"  edits accepted {tally.edits_done} ({rate:.2f}/s = {rate * alone:.2f} x one client alone, "
          f"{1 / alone:.2f}/s)")
    print(f"  status: {dict(sorted(tally.status.items()))}")
    for line in mismatches[:20]:
        print(f"  MISMATCH {line}")
    tracebacks = log_text.count("Traceback")
    if tracebacks:
        print(f"  server log has {tracebacks} tracebacks")
    return not (mismatches or five_xx or tally.lost or unexpected_failing or tracebacks)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=60.0)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--editors", type=int, default=8)
    parser.add_argument("--failing", type=int, default=6)
    parser.add_argument("--creators", type=int, default=6)
    parser.add_argument("--streams", type=int, default=30)
    parser.add_argument("--queue-size", type=int, default=16, help="SKETCHBOT_QUEUE_SIZE of the server")
    args = parser.parse_args()
    ok = [one_run(args, run) for run in range(1, args.runs + 1)]
    print(f"soak: {sum(ok)} of {len(ok)} runs clean")
    sys.exit(0 if all(ok) else 1)


if __name__ == "__main__":
    main()
