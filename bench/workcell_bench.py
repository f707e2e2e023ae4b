"""Benchmark: the workcell (issue 13) on seeded episodes, supervised with replanning vs an open-loop baseline.

Tasks: ``pick`` (a random 3-5 block table, "pick up the <colour> block", app.workcell.scenarios.random_pick),
``castle`` (section 2.5.2.2's sentence on the seed's five workpieces), ``stack`` (4-6 blocks, a random goal of
towers said in mixed order, a flat or partly stacked start: random_stack). Each episode k of a task draws 0-3
random disturbances (swap, move, knock off, open the gripper, an obstacle that leaves 1-4 s later) from its seed, at
times inside the task's nominal duration, and runs twice on identical fresh worlds: the supervised session
(supervisor, exceptions, V(k), replanning) and the open-loop baseline (the first plan's motions from the first
perception, nothing sensed or replanned). Same episodes, same run.

Printed per task and mode: success rate, mean events and simulated seconds of the successful episodes, mean / max
wall seconds; the failure causes of the supervised runs by class. Targets (issue 13): supervised >= 98 %, the castle
<= 60 s wall, a pick <= 15 s wall.

    .venv/bin/python bench/workcell_bench.py                       # 100 episodes per task
    .venv/bin/python bench/workcell_bench.py --episodes 5 --tasks pick castle
    .venv/bin/python bench/workcell_bench.py --out bench-workcell.json   # every episode's figures as JSON
    .venv/bin/python bench/workcell_bench.py --tasks castle --first-seed 50 --episodes 50 --out b.json  # a share
    .venv/bin/python bench/workcell_bench.py --merge a.json b.json       # the shares' table together
"""

from __future__ import annotations

import argparse
import json
import re
import statistics
import sys
import time
import traceback
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402

from app.language.nlp import load_nlp  # noqa: E402
from app.workcell.controller import robot_supervisor  # noqa: E402
from app.workcell.scenarios import Task, castle, random_pick, random_stack  # noqa: E402
from app.workcell.session import Session  # noqa: E402

TASKS = {"pick": random_pick, "castle": lambda seed: castle(), "stack": random_stack}
MODES = ("supervised", "open_loop")
TARGET_SUCCESS = 0.98
TARGET_WALL = {"castle": 60.0, "pick": 15.0}


def disturbance_count(task: str, seed: int) -> int:
    """0-3, from the episode's own seed (the same for both modes)."""
    return int(np.random.default_rng([seed, len(task), 0xBE7C]).integers(0, 4))


def failure_class(message: str) -> str:
    """A failure's cause without the ids and figures that differ per episode."""
    m = re.sub(r"\b[A-Z]\d+\b|\b[a-z]+_(?:big|small)\b", "X", message)
    m = re.sub(r"-?\d+(\.\d+)?", "N", m)
    for key in (
        "blocked by",
        "out of reach",
        "perception does not confirm",
        "occupied by",
        "no longer in the gripper",
        "gave up after",
        "goal not perceived",
        "do not fit",
        "no free spot",
        "cannot plan",
        "crash",
    ):
        if key in m:
            return key
    return m[:80]


def episode(task_name: str, seed: int, mode: str) -> dict:
    task: Task = TASKS[task_name](seed)
    n = disturbance_count(task_name, seed)
    t0 = time.perf_counter()
    try:
        s = Session(task, seed=seed, mode=mode)  # type: ignore[arg-type]
        try:
            rec = s.run(disturbances=(), random_count=n)
        finally:
            s.close()
    except Exception as exc:  # noqa: BLE001 - a bug must show up in the figures, not end the bench
        return {
            "task": task_name, "seed": seed, "mode": mode, "disturbances": n, "status": "crash",
            "message": f"crash: {type(exc).__name__}: {exc}", "trace": traceback.format_exc(limit=4),
            "events": 0, "sim_seconds": 0.0, "wall_seconds": time.perf_counter() - t0, "replans": 0,
        }  # fmt: skip
    return {
        "task": task_name,
        "seed": seed,
        "mode": mode,
        "disturbances": n,
        "happened": [f"{d.kind}{tuple(d.args)}: {d.note}" for d in rec.disturbances],
        "status": rec.status,
        "message": rec.message,
        "events": len(rec.events),
        "exceptions": rec.exceptions,
        "replans": rec.replans,
        "sim_seconds": rec.sim_seconds,
        "wall_seconds": rec.wall_seconds,
        "supervised_ok": rec.supervised_ok,
    }


def summarise(rows: list[dict], task: str, mode: str) -> dict:
    mine = [r for r in rows if r["task"] == task and r["mode"] == mode]
    ok = [r for r in mine if r["status"] == "succeeded"]
    walls = [r["wall_seconds"] for r in mine]
    return {
        "episodes": len(mine),
        "success": len(ok) / len(mine) if mine else 0.0,
        "events": statistics.mean(r["events"] for r in ok) if ok else None,
        "sim_seconds": statistics.mean(r["sim_seconds"] for r in ok) if ok else None,
        "wall_mean": statistics.mean(walls) if walls else None,
        "wall_max": max(walls) if walls else None,
        "failures": Counter(failure_class(r["message"]) for r in mine if r["status"] != "succeeded"),
        "unsupervised_events": sum(not r.get("supervised_ok", True) for r in mine) if mode == "supervised" else 0,
    }


def read_json(path: Path) -> list[dict]:
    return json.loads(path.read_text())["episodes"]


_LINE = re.compile(
    r"^(?P<task>\w+)\s+seed\s+(?P<seed>\d+) (?P<mode>\w+)\s+d=(?P<d>\d) (?P<status>\w+)\s+events\s+(?P<events>\d+)"
    r" sim\s+(?P<sim>[\d.]+) s wall\s+(?P<wall>[\d.]+) s replans (?P<replans>\d+)\s*(?P<message>.*)$"
)


def read_log(path: Path) -> list[dict]:
    """The episodes of a bench log (a run stopped before it wrote --out: its per-episode lines)."""
    rows = []
    for line in path.read_text().splitlines():
        m = _LINE.match(line)
        if m:
            rows.append({
                "task": m["task"], "seed": int(m["seed"]), "mode": m["mode"], "disturbances": int(m["d"]),
                "status": m["status"], "events": int(m["events"]), "sim_seconds": float(m["sim"]),
                "wall_seconds": float(m["wall"]), "replans": int(m["replans"]), "message": m["message"].strip(),
            })  # fmt: skip
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=100, help="episodes per task (default 100)")
    ap.add_argument("--tasks", nargs="+", choices=list(TASKS), default=list(TASKS))
    ap.add_argument("--first-seed", type=int, default=0)
    ap.add_argument("--modes", nargs="+", choices=MODES, default=list(MODES))
    ap.add_argument("--out", type=Path, help="write every episode's figures here (JSON)")
    ap.add_argument(
        "--merge", nargs="+", type=Path, help="only summarise these --out files (or logs) of earlier runs together"
    )
    args = ap.parse_args()
    if args.merge:
        merged = [r for f in args.merge for r in (read_log(f) if f.suffix == ".log" else read_json(f))]
        report(merged, [t for t in TASKS if any(r["task"] == t for r in merged)], list(MODES))
        return
    rows: list[dict] = []
    # once per process, not per episode: the spaCy pipeline and the supervisor's synthesis (SupCon)
    t_setup = time.perf_counter()
    load_nlp()
    robot_supervisor()
    print(f"setup (language model, supervisor synthesis): {time.perf_counter() - t_setup:.1f} s wall", flush=True)  # noqa: T201
    t_start = time.perf_counter()
    for task in args.tasks:
        for seed in range(args.first_seed, args.first_seed + args.episodes):
            for mode in args.modes:
                r = episode(task, seed, mode)
                rows.append(r)
                print(  # noqa: T201 - the bench's log, one line per episode
                    f"{task:6} seed {seed:4} {mode:10} d={r['disturbances']} {r['status']:9} "
                    f"events {r['events']:4} sim {r['sim_seconds']:6.1f} s wall {r['wall_seconds']:5.1f} s "
                    f"replans {r['replans']}  {r['message'][:110] if r['status'] != 'succeeded' else ''}",
                    flush=True,
                )
    print(f"\n{len(rows)} runs in {time.perf_counter() - t_start:.0f} s wall\n")  # noqa: T201
    summary = report(rows, args.tasks, args.modes)
    if args.out is not None:
        args.out.write_text(json.dumps({"summary": summary, "episodes": rows}, indent=1, default=str))
        print(f"wrote {args.out}")  # noqa: T201


def report(rows: list[dict], tasks: list[str], modes: list[str]) -> dict[str, dict]:
    """Print the table and the verdicts; returns the summary per task/mode."""
    print(f"{'task':7}{'mode':12}{'success':>9}{'events':>8}{'sim s':>8}{'wall mean':>11}{'wall max':>10}")  # noqa: T201
    summary: dict[str, dict] = {}
    for task in tasks:
        for mode in modes:
            s = summarise(rows, task, mode)
            if not s["episodes"]:
                continue
            summary[f"{task}/{mode}"] = {**s, "failures": dict(s["failures"])}
            ev = "-" if s["events"] is None else f"{s['events']:.1f}"
            sim = "-" if s["sim_seconds"] is None else f"{s['sim_seconds']:.1f}"
            print(  # noqa: T201
                f"{task:7}{mode:12}{s['success'] * 100:8.1f}%{ev:>8}{sim:>8}{s['wall_mean']:11.2f}{s['wall_max']:10.2f}"
                f"   ({s['episodes']} episodes)"
            )
    print()  # noqa: T201
    for task in tasks:
        s = summary.get(f"{task}/supervised")
        if s is None:
            continue
        verdict = "meets" if s["success"] >= TARGET_SUCCESS else "MISSES"
        print(f"{task}: supervised {s['success'] * 100:.1f}% {verdict} the {TARGET_SUCCESS:.0%} target")  # noqa: T201
        if task in TARGET_WALL:
            ok = "meets" if s["wall_max"] <= TARGET_WALL[task] else "MISSES"
            print(f"{task}: max wall {s['wall_max']:.1f} s {ok} the {TARGET_WALL[task]:.0f} s target")  # noqa: T201
        if s["unsupervised_events"]:
            print(f"{task}: {s['unsupervised_events']} runs had an event S did not enable")  # noqa: T201
        for cause, count in sorted(s["failures"].items(), key=lambda kv: -kv[1]):
            print(f"    supervised failure x{count}: {cause}")  # noqa: T201
    return summary


if __name__ == "__main__":
    main()
