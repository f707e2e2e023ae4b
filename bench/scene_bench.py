"""Scene-stage speed: warm composition of a five-object scene and library search (issue 6 targets).

Targets: a five-object scene from the embedded library composes in < 150 ms warm; a library search answers
in < 5 ms. Each figure is also printed as a ratio to a baseline measured in the same run (filling and
copying one canvas, i.e. the least any composition must do), so runs on busy machines stay comparable.

Usage: .venv/bin/python bench/scene_bench.py [--repeat 30]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from app.language.model import Description, Entity  # noqa: E402
from app.layout.model import Layout, LayoutObject  # noqa: E402
from app.scene import EmbeddedLibrary, SceneGenerator  # noqa: E402

FIVE = [("sofa_1", "sofa", (0.30, 0.35, 0.45, 0.40), 0), ("dog_1", "dog", (0.42, 0.52, 0.22, 0.33), 2),
        ("chair_1", "chair", (0.05, 0.40, 0.20, 0.45), 1), ("lamp_1", "lamp", (0.78, 0.20, 0.14, 0.62), 1),
        ("cat_1", "cat", (0.34, 0.28, 0.14, 0.16), 3)]
QUERIES = ["dog", "puppies", "settee", "sports car", "polar bear", "tv monitor", "unicorn", "dining table"]


def timed(fn, repeat: int) -> list[float]:
    out = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t)
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeat", type=int, default=30)
    args = p.parse_args(argv)
    lib = EmbeddedLibrary.default()
    ents = tuple(Entity(i, lab, lab) for i, lab, _, _ in FIVE)
    desc = Description("bench", ents, (), "indoor")
    layout = Layout("bench", "indoor", [LayoutObject(i, lab, b, z) for i, lab, b, z in FIVE], [],
                    order=[o[0] for o in FIVE])
    g = SceneGenerator([lib], library=lib)
    t0 = time.perf_counter()
    g.generate(layout, desc, seed=0)
    cold = time.perf_counter() - t0

    def baseline() -> None:
        r = np.full((840, 1188), 255, np.uint8)
        c = np.full((840, 1188, 3), 255, np.uint8)
        r.copy(), c.copy()

    base = statistics.median(timed(baseline, args.repeat))
    warm = statistics.median(timed(lambda: g.generate(layout, desc, seed=0), args.repeat))

    def search_all() -> None:
        for q in QUERIES:
            lib._resolved.pop(" ".join(q.split()), None)  # measure the FTS path, not the memo
            lib.search(q)

    search = statistics.median(timed(search_all, args.repeat)) / len(QUERIES)
    print(f"baseline (fill + copy one 1188x840 canvas): {base * 1e3:8.3f} ms")
    print(f"five-object scene, cold (first render):     {cold * 1e3:8.1f} ms")
    print(f"five-object scene, warm (median of {args.repeat}):     {warm * 1e3:8.1f} ms  "
          f"= {warm / base:6.1f} x baseline   target < 150 ms: {'ok' if warm < 0.150 else 'MISSED'}")
    print(f"library search (median per query):          {search * 1e3:8.3f} ms  "
          f"= {search / base:6.2f} x baseline   target < 5 ms: {'ok' if search < 0.005 else 'MISSED'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
