"""Benchmark: slip detection on the workcell's simulated tactile pads (issue 15), four methods in the same run.

Every seeded run of every slip scenario (app.workcell.slip_scenarios: the 2 kg cylinder held still, translational,
rotational, combined and horizontal slip, Fig. 5.11's four arm motions with and without slip) is simulated once at
20 Hz (the seed's detection rate) and its left pad's frames go through, side by side:

- ``ours``     app.tactile.slip.detect with its defaults: sub-taxel peak fit, key frames, eq. 5.1 re-referenced after
               each slip, frames of noise alone not contact, a flag confirmed by half a taxel of motion;
- ``unconfirmed`` the same, with eq. 5.2's flag alone (``confirm_taxels=0``: no motion needed to confirm a slip);
- ``seed``     the seed's exact method: detect with SlipParams(subtaxel=False), the integer peak;
- ``force``    the force-change baseline (detect_force_change, its defaults);
- ``flow``     the optical-flow baseline (detect_optical_flow, OpenCV Farnebäck, its defaults).

The translational scenario also runs at 47 Hz (``translational@47Hz``: the seed's velocity experiment, Fig. 5.17) for
the displacement at the end of the 36.9 mm slide and the velocity error.

Ground truth is the simulator's (the cylinder's pose relative to the pad). Per method:

- delay: frames from the true onset to the first slip flag at or after it (median, p95), over runs that slip
  (the truth's slide reaches :data:`SLIP_EVENT_MM`); ``missed``: no flag from the onset to :data:`MISS_WINDOW_S`
  after the slip ended;
- false alarms per minute: flag episodes (rising edges) that start in frames where the truth is not slipping
  (outside [onset, end + K frames], the FFT's window), per minute of such frames; pooled over the static-arm
  scenarios and over the moving-arm scenarios (Fig. 5.11's);
- displacement error at the end of the slide: |detected − true| of the vertical displacement on the last frame
  of the 47 Hz translational runs (median, p95, max);
- velocity RMSE (mm/s, vertical) over the frames where the truth slips, 47 Hz translational runs.

    .venv/bin/python bench/tactile_bench.py                         # 50 runs per scenario
    .venv/bin/python bench/tactile_bench.py --runs 5 --scenarios static translational
    .venv/bin/python bench/tactile_bench.py --out bench-tactile.json  # every run's figures as JSON
    .venv/bin/python bench/tactile_bench.py --loop 50 --loop-open 20 --scenarios   # the closed loop only

The closed loop (``--loop N``): app.workcell.tactile_loop.carry, the cylinder through Fig. 5.11's four motions under
the slip supervisor with a grip that relaxes at a random moment, N seeded runs with slip feedback (regrasp) and
``--loop-open`` runs without (the same detector, nobody listening): the share carried without a drop, the slips
and regrasps per run. Target: >= 98 % with feedback.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402

from app.tactile.slip import SlipParams, detect, detect_force_change, detect_optical_flow  # noqa: E402
from app.workcell.slip_scenarios import SCENARIOS, SlipRun, Truth, simulate  # noqa: E402

METHODS = ("ours", "unconfirmed", "seed", "force", "flow")
#: A run slips when its truth slides at least this far (a third of a taxel); below it is creep, not a slip event.
SLIP_EVENT_MM = 1.0
MISS_WINDOW_S = 0.5
K = SlipParams().k
VELOCITY_ROW = "translational@47Hz"


def run_methods(frames: np.ndarray, rate: float, time_s: np.ndarray) -> dict:
    return {
        "ours": detect(frames, rate, time_s=time_s),
        # eq. 5.2's flag without the motion that confirms it (what the workcell's SlipMonitor acts on)
        "unconfirmed": detect(frames, rate, SlipParams(confirm_taxels=0.0), time_s=time_s),
        "seed": detect(frames, rate, SlipParams(subtaxel=False), time_s=time_s),
        "force": detect_force_change(frames, rate, time_s=time_s),
        "flow": detect_optical_flow(frames, rate, time_s=time_s),
    }


def score(run: SlipRun, tracks: dict) -> dict:
    """One run's figures per method."""
    tr, t = run.truth, run.time_s
    dt = 1.0 / run.rate_hz
    slips = tr.onset_s is not None and float(tr.slip_mm.max()) >= SLIP_EVENT_MM
    onset = int(np.searchsorted(t, tr.onset_s - 1e-9)) if tr.onset_s is not None else None
    end = int(np.searchsorted(t, tr.end_s + 1e-9)) if tr.end_s is not None else None
    quiet = ~tr.slipping.copy()
    if onset is not None and end is not None:
        quiet[onset : min(len(t), end + K)] = False  # the FFT window still holds slip frames after the end
    out: dict = {
        "scenario": run.scenario.name,
        "seed": run.seed,
        "rate_hz": run.rate_hz,
        "moving": run.scenario.moving,
        "slips": slips,
        "quiet_s": float(quiet.sum() * dt),
        "truth_end_mm": tr.displacement_mm[-1].tolist(),
        "truth_max_slip_mm": float(tr.slip_mm.max()),
        "dropped": tr.dropped,
        "methods": {},
    }
    for name, tk in tracks.items():
        flag = np.asarray(tk.slip, dtype=bool)
        rising = flag & ~np.concatenate([[False], flag[:-1]])
        m = {"false_alarms": int((rising & quiet).sum())}
        if slips and onset is not None and end is not None:
            last = min(len(t), end + 1 + round(MISS_WINDOW_S / dt))
            hit = np.flatnonzero(flag[onset:last])
            m["delay_frames"] = int(hit[0]) if hit.size else None
        if run.rate_hz != 20.0 or run.scenario.name == "translational":
            m["end_error_mm"] = float(abs(tk.displacement_mm[-1, 0] - tr.displacement_mm[-1, 0]))
            sl = tr.slipping
            if sl.any() and name != "force":
                m["velocity_rmse"] = float(np.sqrt(np.mean((tk.velocity_mm_s[sl, 0] - tr.velocity_mm_s[sl, 0]) ** 2)))
        out["methods"][name] = m
    return out


def _cached_run(name: str, seed: int, rate: float, cache: Path | None) -> SlipRun:
    """The simulated run, from ``cache`` (a directory of .npz, one per run) when it holds it: the physics is
    deterministic per seed, so a re-measure of the detectors need not simulate again."""
    if cache is None:
        return simulate(name, seed=seed, rate_hz=rate)
    path = cache / f"{name}_{seed}_{rate:g}.npz"
    if path.exists():
        z = np.load(path)
        truth = Truth(
            displacement_mm=z["displacement_mm"], velocity_mm_s=z["velocity_mm_s"], rotation_deg=z["rotation_deg"],
            slip_mm=z["slip_mm"], slipping=z["slipping"], onset_s=float(z["onset_s"][0]) if z["onset_s"].size else None,
            end_s=float(z["end_s"][0]) if z["end_s"].size else None, dropped=bool(z["dropped"]),
        )  # fmt: skip
        return SlipRun(
            scenario=SCENARIOS[name], seed=seed, rate_hz=rate, time_s=z["time_s"], frames={"left": z["left"]},
            grip_force_n=z["grip_force_n"], pad_force_n=z["pad_force_n"], truth=truth,
        )  # fmt: skip
    run = simulate(name, seed=seed, rate_hz=rate)
    cache.mkdir(parents=True, exist_ok=True)
    tr = run.truth
    np.savez_compressed(
        path, left=run.frames["left"], time_s=run.time_s, grip_force_n=run.grip_force_n, pad_force_n=run.pad_force_n,
        displacement_mm=tr.displacement_mm, velocity_mm_s=tr.velocity_mm_s, rotation_deg=tr.rotation_deg,
        slip_mm=tr.slip_mm, slipping=tr.slipping, dropped=tr.dropped,
        onset_s=np.array([] if tr.onset_s is None else [tr.onset_s]),
        end_s=np.array([] if tr.end_s is None else [tr.end_s]),
    )  # fmt: skip
    return run


def one(name: str, seed: int, rate: float, cache: Path | None = None) -> dict:
    t0 = time.perf_counter()
    run = _cached_run(name, seed, rate, cache)
    sim_s = time.perf_counter() - t0
    rec = score(run, run_methods(run.frames["left"], rate, run.time_s))
    rec["row"] = name if rate == 20.0 else f"{name}@{rate:g}Hz"
    rec["wall_s"] = round(sim_s, 3)
    return rec


def pct(values: list[float], q: float) -> float:
    return float(np.percentile(values, q)) if values else float("nan")


def table(records: list[dict]) -> list[str]:
    rows = sorted({r["row"] for r in records}, key=lambda x: (list(SCENARIOS) + [VELOCITY_ROW]).index(x))
    lines = [f"{'scenario':24s} {'runs':>4s} {'slip':>4s} " + " ".join(f"{m:>34s}" for m in METHODS)]
    lines.append(f"{'':24s} {'':4s} {'':4s} " + " ".join(f"{'delay med/p95 | missed | FA':>34s}" for _ in METHODS))
    for row in rows:
        rs = [r for r in records if r["row"] == row]
        slipping = [r for r in rs if r["slips"]]
        cells = []
        for m in METHODS:
            delays = [r["methods"][m].get("delay_frames") for r in slipping]
            got = [d for d in delays if d is not None]
            missed = sum(d is None for d in delays)
            fa = sum(r["methods"][m]["false_alarms"] for r in rs)
            dl = f"{pct(got, 50):.0f}/{pct(got, 95):.1f}" if got else "-"
            cells.append(f"{dl:>13s} | {missed:>3d}/{len(slipping):<3d} | {fa:>4d}")
        lines.append(f"{row:24s} {len(rs):4d} {len(slipping):4d} " + " ".join(f"{c:>34s}" for c in cells))
    lines.append("")
    lines.append("false alarms per minute of non-slipping frames (episodes starting outside the truth's slip):")
    for label, pick in (("static arm", lambda r: not r["moving"]), ("moving arm", lambda r: r["moving"])):
        rs = [r for r in records if pick(r) and r["rate_hz"] == 20.0]
        minutes = sum(r["quiet_s"] for r in rs) / 60.0
        figs = []
        for m in METHODS:
            fa = sum(r["methods"][m]["false_alarms"] for r in rs)
            figs.append(f"{m} {fa / minutes if minutes else float('nan'):.2f} ({fa} in {minutes:.1f} min)")
        lines.append(f"  {label:10s}: " + "; ".join(figs))
    slips = [r for r in records if r["slips"]]
    lines.append("")
    lines.append("missed slips (all slipping runs at 20 Hz): " + "; ".join(
        f"{m} {sum(r['methods'][m].get('delay_frames') is None for r in slips if r['rate_hz'] == 20.0)}"
        f"/{sum(r['rate_hz'] == 20.0 for r in slips)}" for m in METHODS
    ))  # fmt: skip
    vel = [r for r in records if r["row"] == VELOCITY_ROW]
    if vel:
        ends = [r["truth_end_mm"][0] for r in vel]
        lines.append("")
        lines.append(
            f"end of the slide ({len(vel)} runs at 47 Hz; true vertical slide {np.mean(ends):.2f} mm mean, "
            f"{min(ends):.2f}-{max(ends):.2f}):"
        )
        for m in METHODS:
            err = [r["methods"][m]["end_error_mm"] for r in vel]
            rm = [r["methods"][m]["velocity_rmse"] for r in vel if "velocity_rmse" in r["methods"][m]]
            v = f"velocity RMSE {np.sqrt(np.mean(np.square(rm))):.1f} mm/s" if rm else "no velocity"
            lines.append(
                f"  {m:6s} displacement error median {pct(err, 50):.3f} mm, p95 {pct(err, 95):.3f}, "
                f"max {max(err):.3f}; {v}"
            )
    return lines


def run_loop(args: argparse.Namespace) -> None:
    from app.workcell.tactile_loop import carry

    carries: list[dict] = []
    t0 = time.perf_counter()
    n_open = args.loop if args.loop_open is None else args.loop_open
    for feedback, n in ((True, args.loop), (False, n_open)):
        for seed in range(args.first_seed, args.first_seed + n):
            t = time.perf_counter()
            r = carry(seed, feedback=feedback)
            carries.append({
                "seed": seed, "feedback": feedback, "dropped": r.dropped, "reason": r.reason, "slips": r.slips,
                "regrasps": r.regrasps, "detections": r.detections, "relax_at_s": round(r.relax_at_s, 3),
                "final_grip_n": round(r.final_grip_n, 2), "sim_s": round(r.sim_s, 3),
                "wall_s": round(time.perf_counter() - t, 2), "events": r.events,
            })  # fmt: skip
            if args.out:
                args.out.write_text(json.dumps({"carries": carries}))
    print(f"# {len(carries)} carries in {time.perf_counter() - t0:.0f} s wall", file=sys.stderr)
    print("\n".join(loop_table(carries)))


def loop_table(carries: list[dict]) -> list[str]:
    lines = ["closed loop: the cylinder through rotation I, II, the translation and rotation III, a relaxing grip"]
    for feedback in (True, False):
        cs = [c for c in carries if c["feedback"] == feedback]
        if not cs:
            continue
        kept = sum(not c["dropped"] for c in cs)
        label = "with slip feedback" if feedback else "without feedback  "
        lines.append(
            f"  {label}: carried without a drop {kept}/{len(cs)} = {100 * kept / len(cs):.1f} %, dropped "
            f"{100 * (len(cs) - kept) / len(cs):.1f} %; slip events per run {np.mean([c['slips'] for c in cs]):.2f}, "
            f"detector verdicts per run {np.mean([c['detections'] for c in cs]):.2f}, "
            f"mean final grip {np.mean([c['final_grip_n'] for c in cs]):.1f} N"
        )
        for c in cs:
            if c["dropped"] and feedback:
                lines.append(f"    seed {c['seed']} dropped: {c['reason'] or 'not on both pads at the end'}")
    return lines


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=50, help="seeded runs per scenario")
    ap.add_argument("--first-seed", type=int, default=0)
    ap.add_argument("--scenarios", nargs="*", default=list(SCENARIOS) + [VELOCITY_ROW])
    ap.add_argument("--out", type=Path, help="every run's figures as JSON")
    ap.add_argument("--cache", type=Path, help="keep (and reuse) the simulated runs here, one .npz per run")
    ap.add_argument("--merge", nargs="*", type=Path, help="print the table of earlier --out files together")
    ap.add_argument("--loop", type=int, default=0, help="closed-loop carries with slip feedback")
    ap.add_argument("--loop-open", type=int, default=None, help="closed-loop carries without (default: --loop)")
    args = ap.parse_args()
    if args.merge:
        data = [json.loads(p.read_text()) for p in args.merge]
        records = [r for d in data for r in d.get("records", [])]
        carries = [c for d in data for c in d.get("carries", [])]
        if records:
            print("\n".join(table(records)))
        if carries:
            print("\n".join(loop_table(carries)))
        return
    if args.loop:
        run_loop(args)
        return
    records: list[dict] = []
    t0 = time.perf_counter()
    for row in args.scenarios:
        name, rate = (row.split("@")[0], float(row.split("@")[1][:-2])) if "@" in row else (row, 20.0)
        for seed in range(args.first_seed, args.first_seed + args.runs):
            records.append(one(name, seed, rate, args.cache))
        done = [r for r in records if r["row"] == row]
        print(f"# {row}: {len(done)} runs, {sum(r['wall_s'] for r in done):.0f} s simulated wall", file=sys.stderr)
        if args.out:
            args.out.write_text(json.dumps({"records": records}))
    print(f"# {len(records)} runs in {time.perf_counter() - t0:.0f} s wall", file=sys.stderr)
    print("\n".join(table(records)))


if __name__ == "__main__":
    main()
