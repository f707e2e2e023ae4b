"""Load benchmark: N concurrent clients on 127.0.0.1, each creating a scene and editing it, for T seconds.

    .venv/bin/python bench/load.py [--clients 30] [--seconds 60]

Starts `sketchbot serve` on a free port with a fresh data directory, measures a single client first
(the baseline of this run), then the concurrent load. Prints throughput, p50/p95 latency and their
ratio to the single-client baseline, counts 429s (clients honour Retry-After) and 5xx (must be 0),
then restarts the server and checks that every scene that got a 201 is still there.
"""

from __future__ import annotations

import argparse
import asyncio
import statistics
import sys
import tempfile
import time

import httpx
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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--clients", type=int, default=30)
    parser.add_argument("--seconds", type=float, default=60.0)
    args = parser.parse_args()

    with tempfile.TemporaryDirectory(prefix="sketchbot-load-") as data_dir:
        port = free_port()
        base = f"http://127.0.0.1:{port}"
        proc = start_server(data_dir, port)
        try:
            # warm up, then the single-client baseline of this run: the reference sentence, 5 times
            httpx.post(f"{base}/api/scenes", json={"text": TEXTS[0]}, timeout=300)
            single = []
            for seed in range(5):
                t = time.perf_counter()
                r = httpx.post(f"{base}/api/scenes", json={"text": TEXTS[0], "seed": seed}, timeout=300)
                single.append(time.perf_counter() - t)
                assert r.status_code == 201, r.text
            base_p50 = statistics.median(single)
            stats, elapsed = asyncio.run(run_load(base, args.clients, args.seconds))
        finally:
            stop_server(proc)

        proc = start_server(data_dir, port)
        try:
            lost = [
                sid for sid in stats.created if httpx.get(f"{base}/api/scenes/{sid}", timeout=30).status_code != 200
            ]
        finally:
            stop_server(proc)

    p50, p95 = pct(stats.latencies, 50), pct(stats.latencies, 95)
    five_xx = sum(n for s, n in stats.status.items() if s >= 500)
    print(f"reference sentence, warm, single client: p50 {base_p50:.3f} s "
          f"(target < 1.5 s: {base_p50 / 1.5:.2f} x target)")
    print(f"load: {args.clients} clients for {elapsed:.0f} s: {stats.operations} create+edit pairs, "
          f"{len(stats.latencies) / elapsed:.2f} requests/s")
    print(f"latency under load: p50 {p50:.3f} s ({p50 / base_p50:.1f} x single-client), "
          f"p95 {p95:.3f} s ({p95 / base_p50:.1f} x single-client)")
    print(f"status codes: {dict(sorted(stats.status.items()))}; 5xx: {five_xx}")
    print(f"scenes created: {len(stats.created)}; lost after restart: {len(lost)}")
    if five_xx or lost:
        sys.exit(1)


if __name__ == "__main__":
    main()
