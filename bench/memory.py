"""Memory: the server's resident size while it makes many crowded scenes.

    .venv/bin/python bench/memory.py [--scenes 200] [--objects 30] [--bound-mb 600]

Starts `sketchbot serve` on a free loopback port with a fresh data directory, makes one scene of
``--objects`` objects to warm it up (the baseline: RSS after that scene), then ``--scenes`` more, each
with other objects and seed, and samples the server's RSS after every tenth. Prints the RSS figures
as ratios to the warm baseline and to ``--bound-mb``; exits 1 when the peak passes the bound.
The revision-state cache is bounded in bytes (SKETCHBOT_STATE_CACHE_MB), so the curve must flatten.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time

import httpx
from _server import free_port, rss_mb, start_server, stop_server

LABELS = ["dog", "cat", "chair", "sofa", "table", "lamp", "tree", "car", "bus", "bicycle", "bird", "horse", "cow",
          "sheep", "clock", "cup", "bottle", "book", "vase", "umbrella", "bench", "boat", "train", "truck", "apple",
          "banana", "cake", "pizza", "laptop", "elephant", "giraffe", "bear", "zebra", "bed", "toilet", "tv",
          "kite", "backpack", "suitcase", "motorcycle"]


def description(k: int, objects: int) -> str:
    picked = [LABELS[(k * 7 + i) % len(LABELS)] for i in range(objects)]
    return "There is " + ", ".join(f"a {label}" for label in picked[:-1]) + f" and a {picked[-1]}."


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenes", type=int, default=200)
    parser.add_argument("--objects", type=int, default=30)
    parser.add_argument("--bound-mb", type=float, default=600.0)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="sketchbot-memory-") as data_dir:
        port = free_port()
        proc = start_server(data_dir, port)
        try:
            with httpx.Client(base_url=f"http://127.0.0.1:{port}", timeout=600) as client:
                first = client.post("/api/scenes", json={"text": description(0, args.objects)})
                assert first.status_code == 201, first.text
                print(f"warm scene: {len(first.json()['objects'])} objects drawn")
                baseline = rss_mb(proc.pid)
                peak, samples, start = baseline, [], time.monotonic()
                for k in range(1, args.scenes + 1):
                    resp = client.post("/api/scenes", json={"text": description(k, args.objects), "seed": k})
                    assert resp.status_code == 201, resp.text
                    rss = rss_mb(proc.pid)
                    peak = max(peak, rss)
                    if k % 10 == 0:
                        samples.append((k, rss))
                        print(f"after {k:4d} scenes: RSS {rss:7.1f} MB = {rss / baseline:.2f} x warm, "
                              f"{rss / args.bound_mb:.2f} x bound ({time.monotonic() - start:.0f} s)", flush=True)
        finally:
            stop_server(proc)
    growth = (samples[-1][1] - samples[len(samples) // 2][1]) / max(1, samples[-1][0] - samples[len(samples) // 2][0])
    print(f"warm baseline {baseline:.1f} MB; peak {peak:.1f} MB = {peak / baseline:.2f} x warm, "
          f"{peak / args.bound_mb:.2f} x the bound of {args.bound_mb:.0f} MB; "
          f"second-half growth {growth * 1024:.0f} kB per scene")
    sys.exit(0 if peak <= args.bound_mb else 1)


if __name__ == "__main__":
    main()
