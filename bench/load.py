"""Load benchmark: N concurrent clients on 127.0.0.1, each creating a scene and editing it, for T seconds,
against the server in each of several deployment modes, in one run.

    .venv/bin/python bench/load.py [--clients 30] [--seconds 60] [--modes threads,process,celery-1,celery-2]

Modes (``MODES``): ``threads`` runs generation in the server's threads (``SKETCHBOT_GENERATION=thread``, the
mode before worker processes), ``process`` in its pool of worker processes (the default). A mode is a name, the
settings it runs the server with and what it brings up around it (a context manager), so a distributed mode with
its own services fits beside them.

For each mode: starts `sketchbot serve` on a free port with a fresh data directory, warms it up (each sentence,
one creation per worker at once), measures a single client (the baseline of this run), then the concurrent load. Prints
throughput (answered requests/s), p50/p95 latency and their ratio to the single-client baseline, the share of
429s (clients honour Retry-After) and 5xx (must be 0), the CPU time the server's processes used during the load
(in cores: on a machine others share, whether the mode could use more than one), then restarts the server and
checks that every scene that got a 201 is still there. Last, the throughput and latency of each mode against the
first.
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import os
import statistics
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import httpx
from _distributed import celery_around
from _server import free_port, start_server, stop_server

TEXTS = [
    "A lovely dog sits in front of a sofa in a room. A chair is at the left side of the dog.",
    "A cat is sleeping on a bed next to a lamp.",
    "A bus is parked next to an old man on a road.",
    "Two birds fly above a tree in a field.",
    "A boat is on the sea near a beach umbrella.",
    "A girl is standing to the right of a horse.",
]
EDITS = ["make the dog bigger", "make the cat smaller", "move the bus to the left", "make the tree bigger",
         "move the boat up a bit", "make the horse bigger"]


class Stats:
    def __init__(self) -> None:
        self.latencies: list[float] = []
        self.created: list[str] = []
        self.status: dict[int, int] = {}
        self.operations = 0

    def count(self, status: int) -> None:
        self.status[status] = self.status.get(status, 0) + 1


async def request(client: httpx.AsyncClient, stats: Stats, method: str, url: str, **kw) -> httpx.Response:
    while True:
        start = time.perf_counter()
        resp = await client.request(method, url, **kw)
        stats.count(resp.status_code)
        if resp.status_code == 429:
            await asyncio.sleep(float(resp.headers.get("Retry-After", "1")))
            continue
        stats.latencies.append(time.perf_counter() - start)
        return resp


async def one_client(base: str, index: int, until: float, stats: Stats) -> None:
    async with httpx.AsyncClient(base_url=base, timeout=300) as client:
        k = index
        while time.monotonic() < until:
            text, edit = TEXTS[k % len(TEXTS)], EDITS[k % len(EDITS)]
            resp = await request(client, stats, "POST", "/api/scenes", json={"text": text, "seed": k})
            if resp.status_code == 201:
                scene_id = resp.json()["id"]
                stats.created.append(scene_id)
                await request(client, stats, "POST", f"/api/scenes/{scene_id}/edits", json={"text": edit})
            stats.operations += 1
            k += 7


async def run_load(base: str, clients: int, seconds: float) -> tuple[Stats, float]:
    stats = Stats()
    start = time.monotonic()
    await asyncio.gather(*(one_client(base, i, start + seconds, stats) for i in range(clients)))
    return stats, time.monotonic() - start


def pct(values: list[float], q: float) -> float:
    return statistics.quantiles(values, n=100)[int(q) - 1] if len(values) > 1 else (values[0] if values else 0.0)


@dataclass(frozen=True)
class Mode:
    """One way to deploy the service: the settings of its server, and what runs around it while measured."""

    name: str
    env: dict[str, str]
    around: Callable[[], contextlib.AbstractContextManager[dict[str, str]]] = field(
        default=lambda: contextlib.nullcontext({})
    )  # brings up what the mode needs (services, workers) and yields more settings for the server


MODES: dict[str, Mode] = {
    "threads": Mode("threads", {"SKETCHBOT_GENERATION": "thread"}),
    "process": Mode("process", {"SKETCHBOT_GENERATION": "process"}),
    # 1 API node + 1 or 2 Celery worker nodes (one process each) on PostgreSQL + Redis (bench/_distributed.py)
    "celery-1": Mode("celery-1", {}, celery_around(1)),
    "celery-2": Mode("celery-2", {}, celery_around(2)),
}


def tree_cpu_s(pid: int) -> float:
    """CPU seconds (user + system) used so far by a process and its descendants alive now (Linux /proc): the
    server, and its fork server's worker processes. On a machine others share, the cores the server got is the
    figure beside the throughput that says whether it could use more than one."""
    total, todo, tick = 0.0, [pid], os.sysconf("SC_CLK_TCK")
    while todo:
        p = todo.pop()
        with contextlib.suppress(OSError):
            fields = Path(f"/proc/{p}/stat").read_text().rsplit(")", 1)[1].split()
            total += (int(fields[11]) + int(fields[12])) / tick
            for task in Path(f"/proc/{p}/task").iterdir():
                children = Path(f"/proc/{p}/task/{task.name}/children").read_text().split()
                todo.extend(int(c) for c in children)
    return total


@dataclass
class Result:
    mode: str
    base_p50: float
    elapsed: float
    stats: Stats
    lost: list[str]
    cpu_s: float  # the server's processes during the load

    @property
    def answered(self) -> int:
        return len(self.stats.latencies)

    @property
    def rate(self) -> float:
        return self.answered / self.elapsed

    @property
    def share_429(self) -> float:
        total = sum(self.stats.status.values())
        return self.stats.status.get(429, 0) / total if total else 0.0

    @property
    def five_xx(self) -> int:
        return sum(n for s, n in self.stats.status.items() if s >= 500)


async def warm_up(base: str, workers: int) -> None:
    """Each sentence of the load, ``workers`` creations at once, so that every worker process (or thread) has
    drawn each once: the load measures the steady state, not each worker process filling its own caches
    (pictures read from the library, backgrounds), which one process fills once for all its threads."""
    async with httpx.AsyncClient(base_url=base, timeout=300) as client:
        for k, text in enumerate(TEXTS):
            await asyncio.gather(*(client.post("/api/scenes", json={"text": text, "seed": 100 + k * workers + i})
                                   for i in range(workers)))


def measure(mode: Mode, clients: int, seconds: float, workers: int) -> Result:
    with tempfile.TemporaryDirectory(prefix=f"sketchbot-load-{mode.name}-") as data_dir, mode.around() as extra:
        env = {**mode.env, **extra, "SKETCHBOT_WORKERS": str(workers)}
        port = free_port()
        base = f"http://127.0.0.1:{port}"
        proc = start_server(data_dir, port, env=env)
        try:
            asyncio.run(warm_up(base, workers))
            single = []  # the single-client baseline of this run: the reference sentence, 5 times
            for seed in range(5):
                t = time.perf_counter()
                r = httpx.post(f"{base}/api/scenes", json={"text": TEXTS[0], "seed": seed}, timeout=300)
                single.append(time.perf_counter() - t)
                assert r.status_code == 201, r.text
            base_p50 = statistics.median(single)
            cpu_before = tree_cpu_s(proc.pid)
            stats, elapsed = asyncio.run(run_load(base, clients, seconds))
            cpu_s = tree_cpu_s(proc.pid) - cpu_before
        finally:
            stop_server(proc)

        proc = start_server(data_dir, port, env=env)
        try:
            lost = [
                sid for sid in stats.created if httpx.get(f"{base}/api/scenes/{sid}", timeout=30).status_code != 200
            ]
        finally:
            stop_server(proc)
    return Result(mode.name, base_p50, elapsed, stats, lost, cpu_s)


def report(r: Result, clients: int) -> None:
    p50, p95 = pct(r.stats.latencies, 50), pct(r.stats.latencies, 95)
    print(f"[{r.mode}] reference sentence, warm, single client: p50 {r.base_p50:.3f} s "
          f"(target < 1.5 s: {r.base_p50 / 1.5:.2f} x target)")
    print(f"[{r.mode}] load: {clients} clients for {r.elapsed:.0f} s: {r.stats.operations} create+edit pairs, "
          f"{r.rate:.2f} requests/s")
    print(f"[{r.mode}] latency under load: p50 {p50:.3f} s ({p50 / r.base_p50:.1f} x single-client), "
          f"p95 {p95:.3f} s ({p95 / r.base_p50:.1f} x single-client)")
    print(f"[{r.mode}] status codes: {dict(sorted(r.stats.status.items()))}; 429 share {r.share_429:.1%}; "
          f"5xx: {r.five_xx}")
    print(f"[{r.mode}] server CPU during the load: {r.cpu_s:.1f} s = {r.cpu_s / r.elapsed:.2f} cores, "
          f"{r.cpu_s / max(r.answered, 1):.2f} CPU-s per answered request")
    print(f"[{r.mode}] scenes created: {len(r.stats.created)}; lost after restart: {len(r.lost)}", flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--clients", type=int, default=30)
    parser.add_argument("--seconds", type=float, default=60.0)
    parser.add_argument("--workers", type=int, default=2, help="SKETCHBOT_WORKERS of every mode")
    parser.add_argument("--modes", default="threads,process", help=f"comma-separated, of {', '.join(MODES)}")
    args = parser.parse_args()
    names = [m.strip() for m in args.modes.split(",") if m.strip()]
    unknown = [m for m in names if m not in MODES]
    if unknown or not names:
        parser.error(f"unknown modes {unknown}; the modes are {', '.join(MODES)}")

    print(f"machine: {os.cpu_count()} CPUs; load average before: {', '.join(f'{x:.2f}' for x in os.getloadavg())}")
    results = []
    for name in names:
        result = measure(MODES[name], args.clients, args.seconds, args.workers)
        report(result, args.clients)
        print(f"load average after {name}: {', '.join(f'{x:.2f}' for x in os.getloadavg())}", flush=True)
        results.append(result)

    first = results[0]
    for r in results[1:]:
        print(f"{r.mode} / {first.mode}: throughput {r.rate / first.rate:.2f} x, "
              f"cores used {r.cpu_s / r.elapsed / (first.cpu_s / first.elapsed):.2f} x, "
              f"p50 {pct(r.stats.latencies, 50) / pct(first.stats.latencies, 50):.2f} x, "
              f"p95 {pct(r.stats.latencies, 95) / pct(first.stats.latencies, 95):.2f} x")
    if any(r.five_xx or r.lost for r in results):
        sys.exit(1)


if __name__ == "__main__":
    main()
