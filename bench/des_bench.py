"""Benchmark: monolithic synthesis (compose plants, compose specs, SupCon) — app.des vs libFAUDES, same run.

For each Supremica instance {TL,DP,CM}-n-k (n, k <= 3) both engines start from the same loaded automata
(file parsing and conversion excluded) and compute plant = ∥ plants, spec = ∥ specs, SupCon(plant, spec).
Printed per instance: plant and supervisor states/transitions (ours; a mismatch with libFAUDES is
flagged), best-of-N wall time of each engine, the ratio ours/libFAUDES (< 1 means we are faster), and
the peak memory our numpy arrays used (tracemalloc, in a separate untimed run). The process's peak
RSS is printed at the end.

    .venv/bin/python bench/des_bench.py                 # all 27 instances
    .venv/bin/python bench/des_bench.py TL-3-3 CM-3-3    # some
    .venv/bin/python bench/des_bench.py --repeat 3 --verify
"""

from __future__ import annotations

import argparse
import os
import resource
import sys
import time
import tracemalloc
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from app.des import language_equal, parallel, supcon  # noqa: E402
from app.des.io import PLANT, SPEC, load  # noqa: E402

SHARED = Path(os.environ.get("SKETCHBOT_SHARED_DIR", Path(__file__).resolve().parents[2] / "shared"))
DATA = SHARED / "data" / "des" / "supremica"
INSTANCES = [f"{f}-{n}-{k}" for f in ("TL", "DP", "CM") for n in (1, 2, 3) for k in (1, 2, 3)]


def ours(plants, specs):  # noqa: ANN001, ANN201
    p = parallel(plants)
    k = parallel(specs)
    return p, k, supcon(p, k)


def best(fn, repeat: int):  # noqa: ANN001, ANN201
    t_best, out = float("inf"), None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        t_best = min(t_best, time.perf_counter() - t0)
    return t_best, out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("instances", nargs="*", default=INSTANCES)
    ap.add_argument("--repeat", type=int, default=1, help="best of N runs per engine")
    ap.add_argument("--verify", action="store_true", help="also check language equality of the supervisors")
    args = ap.parse_args()

    from app.des.reference import faudes_supcon_systems, from_faudes, to_faudes  # noqa: PLC0415

    hdr = (
        f"{'instance':9} {'plant Q':>8} {'plant T':>9} {'sup Q':>7} {'sup T':>8} {'ours s':>8} "
        f"{'faudes s':>9} {'ratio':>6} {'ours MB':>8}  check"
    )
    print(hdr)
    print("-" * len(hdr))
    for inst in args.instances:
        auts = load(DATA / f"{inst}.xml")
        plants = [g for g, k in auts if k == PLANT]
        specs = [g for g, k in auts if k == SPEC]
        t_ours, (p, _, s) = best(lambda: ours(plants, specs), args.repeat)  # noqa: B023
        tracemalloc.start()  # a separate, untimed run: tracing slows numpy allocation down
        ours(plants, specs)
        peak = tracemalloc.get_traced_memory()[1] / 2**20
        tracemalloc.stop()
        fplants = [to_faudes(g) for g in plants]
        fspecs = [to_faudes(g) for g in specs]
        t_ref, (fp, _, fs) = best(lambda: faudes_supcon_systems(fplants, fspecs), args.repeat)  # noqa: B023
        same = (p.n_states, p.n_transitions, s.n_states, s.n_transitions) == (
            fp.Size(),
            fp.TransRelSize(),
            fs.Size(),
            fs.TransRelSize(),
        )
        check = "sizes equal" if same else f"MISMATCH faudes plant {fp.Size()} sup {fs.Size()}/{fs.TransRelSize()}"
        if args.verify:
            check += ", languages equal" if language_equal(s, from_faudes(fs)) else ", LANGUAGES DIFFER"
        print(
            f"{inst:9} {p.n_states:8d} {p.n_transitions:9d} {s.n_states:7d} {s.n_transitions:8d} "
            f"{t_ours:8.3f} {t_ref:9.3f} {t_ours / t_ref:6.2f} {peak:8.1f}  {check}",
            flush=True,
        )
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"peak RSS of this process (both engines): {rss:.0f} MB")


if __name__ == "__main__":
    main()
