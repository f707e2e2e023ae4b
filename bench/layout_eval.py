"""Layout stage bench: NSR-1K spatial accuracy, priors log-likelihood, and layout speed.

    .venv/bin/python bench/layout_eval.py [--data ../shared/data] [--limit N] [--runs 30]

1. NSR-1K (``nsr1k/spatial.train.json``): prompt -> frames (``app.language.parse_descriptions``) -> layout
   (``plan_layout``, seed = prompt id). A prompt is satisfied when the direction from obj2's box centre to
   obj1's (normalised layout coordinates, as the NSR boxes) lies within 45 degrees of the gold direction
   ("next to": left or right). A prompt whose obj1 or obj2 is not among the layout's objects counts as
   missing (and unsatisfied). Accuracy is printed for template and natural prompts (targets 0.98 / 0.85).
2. Priors: mean log-likelihood per ordered object pair of the val split's relative positions
   (``abstract-scenes/layouts_val.jsonl``) under the learned priors, in log density per px^2 of the agent's
   centre given the theme, next to a uniform baseline over the 500 x 400 canvas.
3. Speed: a 30-object / 40-relation layout (median wall time of ``--runs`` and mean CPU time, which a
   loaded shared machine disturbs less; target < 50 ms), and as a ratio to a baseline measured in the same
   run: the same objects placed uniformly at random and checked (a layout that ignores the DRM and the
   priors). The load average is printed alongside.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import sys
import time
from collections import Counter
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from app.errors import SketchbotInputError  # noqa: E402
from app.language.model import Description, Entity, Relation, RelationFrame  # noqa: E402
from app.layout import check_relations, plan_layout  # noqa: E402
from app.layout.kinds import CLIPART_KINDS  # noqa: E402
from app.layout.model import LayoutObject  # noqa: E402
from app.layout.priors import ABS_CANVAS, SpatialPriors, pair_offsets, parse_abs_scene  # noqa: E402

GOLD = {"left": (-1.0, 0.0), "right": (1.0, 0.0), "top": (0.0, -1.0), "bottom": (0.0, 1.0)}


def direction_ok(relation: str, c1: tuple[float, float], c2: tuple[float, float]) -> bool:
    """Direction obj2 -> obj1 within 45 degrees of the gold one (y down)."""
    dx, dy = c1[0] - c2[0], c1[1] - c2[1]
    if dx == 0 and dy == 0:
        return False
    golds = [GOLD["left"], GOLD["right"]] if relation == "next to" else [GOLD[relation]]
    norm = math.hypot(dx, dy)
    return any((dx * gx + dy * gy) / norm >= math.cos(math.radians(45)) - 1e-12 for gx, gy in golds)


def _find(layout_objects: list[LayoutObject], desc: Description, name: str, other: str | None) -> LayoutObject | None:
    from app.language.lexicon import canonical_label

    lab = canonical_label(name)
    hits = [o for o in layout_objects if o.label == lab or desc.entity(o.id).text.lower().endswith(name.lower())]
    hits = [o for o in hits if o.id != other]
    return hits[0] if hits else None


def nsr_eval(path: Path, limit: int | None) -> dict[str, object]:
    from app.language import parse_descriptions
    from app.scene import EmbeddedLibrary

    items = json.loads(path.read_text())[:limit]
    t0 = time.perf_counter()
    descs = parse_descriptions([it["prompt"] for it in items],
                               pictured=frozenset(EmbeddedLibrary.default().label_names()))
    t_parse = time.perf_counter() - t0
    stats: dict[str, Counter] = {"template": Counter(), "natural": Counter()}
    t0 = time.perf_counter()
    for it, d in zip(items, descs, strict=True):
        st = stats[it["type"]]
        st["n"] += 1
        if isinstance(d, SketchbotInputError):
            st["missing"] += 1
            st["parse_error"] += 1
            continue
        try:
            layout = plan_layout(d, seed=int(it["id"]))
        except SketchbotInputError:
            st["layout_error"] += 1
            continue
        # prefer the frame that relates the two named objects
        o1 = _find(layout.objects, d, it["obj1"][0], None)
        o2 = _find(layout.objects, d, it["obj2"][0], o1.id if o1 else None)
        if o1 is None or o2 is None:
            st["missing"] += 1
            continue
        if direction_ok(it["relation"], o1.centre, o2.centre):
            st["ok"] += 1
    t_layout = time.perf_counter() - t0
    return {"stats": stats, "t_parse": t_parse, "t_layout": t_layout, "n": len(items)}


def priors_eval(data: Path) -> dict[str, float]:
    from PIL import Image

    pngs = data / "abstract-scenes" / "Pngs"
    png_size = {}
    for prefix in CLIPART_KINDS:
        f = pngs / (("hb0_10" if prefix == "hb0" else "hb1_19" if prefix == "hb1" else prefix) + "s.png")
        png_size[prefix] = Image.open(f).size
    priors = SpatialPriors.default()
    total, count, levels = 0.0, 0, Counter()
    for line in (data / "abstract-scenes" / "layouts_val.jsonl").read_text().splitlines():
        if not line.strip():
            continue
        objs = parse_abs_scene(json.loads(line)["abs_t"], CLIPART_KINDS)
        if len(objs) < 2:
            continue
        a, b, dx, dy, sx, sy = pair_offsets(objs, png_size)
        names = [CLIPART_KINDS[o.prefix] for o in objs]
        for k in range(len(a)):
            op = priors.offset_prior(names[a[k]], names[b[k]])
            levels[op.level] += 1
            # log p(agent centre | theme) per px^2, restricted to the canvas as the uniform baseline is
            total += priors.log_density_px(op, dx[k], dy[k], sx[k], sy[k], objs[b[k]].x, objs[b[k]].y)
            count += 1
    uniform = -math.log(ABS_CANVAS[0] * ABS_CANVAS[1])
    return {"pairs": count, "mean_ll": total / count, "uniform_ll": uniform,
            **{f"level_{k}": v for k, v in levels.items()}}


LABELS = ["dog", "cat", "boy", "girl", "tree", "chair", "table", "sofa", "ball", "car", "bicycle", "bench", "cup",
          "bottle", "horse", "cow", "sheep", "bird", "cloud", "sun", "kite", "airplane", "tent", "slide", "swing",
          "bear", "duck", "lamp", "bed", "tv"]


def synthetic_description(n_objects: int = 30, n_relations: int = 40, seed: int = 0) -> Description:
    """A consistent description: relations read off a hidden random arrangement (no contradictions)."""
    rng = np.random.default_rng(seed)
    pos = rng.random((n_objects, 2)) * [1.4, 1.0]
    depth = rng.permutation(n_objects)
    pairs = [(k, int(rng.integers(0, k))) for k in range(1, n_objects)]
    seen = set(pairs)
    while len(pairs) < n_relations:
        k = int(rng.integers(1, n_objects))
        j = int(rng.integers(0, k))
        if (k, j) not in seen:
            seen.add((k, j))
            pairs.append((k, j))
    frames = []
    for s, (k, j) in enumerate(pairs):
        d = pos[k] - pos[j]
        r = rng.random()
        if r < 0.15:
            rel = Relation.IN_FRONT_OF if depth[k] < depth[j] else Relation.BEHIND
        elif r < 0.25:
            rel = Relation.NEAR
        elif abs(d[0]) > abs(d[1]):
            rel = Relation.LEFT_OF if d[0] < 0 else Relation.RIGHT_OF
        else:
            rel = Relation.ABOVE if d[1] < 0 else Relation.BELOW
        frames.append(RelationFrame(f"e{k}", rel, (f"e{j}",), sentence=s))
    ents = tuple(Entity(f"e{i}", LABELS[i % len(LABELS)], LABELS[i % len(LABELS)]) for i in range(n_objects))
    return Description(text="synthetic", entities=ents, frames=tuple(frames),
                       sentences=tuple(f"s{i}" for i in range(len(frames))))


def uniform_layout(desc: Description, seed: int) -> list:
    """Baseline: every object a fixed-size box at a uniformly random place, then the same check."""
    rng = np.random.default_rng(seed)
    objs = [LayoutObject(e.id, e.label, (float(x), float(y), 0.1, 0.1), k + 1)
            for k, (e, (x, y)) in enumerate(zip(desc.entities, rng.random((len(desc.entities), 2)) * 0.9,
                                                strict=True))]
    return check_relations(objs, desc.frames)


def speed_eval(runs: int) -> dict[str, float]:
    desc = synthetic_description()
    plan_layout(desc, seed=0)  # warm caches (priors file, histograms)
    t_layout, t_base, sat, cpu = [], [], [], []
    for s in range(runs):
        t0, c0 = time.perf_counter(), time.process_time()
        layout = plan_layout(desc, seed=s)
        t_layout.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
        sat.append(np.mean([r.satisfied for r in layout.relations]))
        t0 = time.perf_counter()
        uniform_layout(desc, s)
        t_base.append(time.perf_counter() - t0)
    base_sat = np.mean([np.mean([r.satisfied for r in uniform_layout(desc, s)]) for s in range(runs)])
    ml, mb = statistics.median(t_layout), statistics.median(t_base)
    return {"layout_ms": ml * 1e3, "cpu_ms": statistics.mean(cpu) * 1e3, "baseline_ms": mb * 1e3, "ratio": ml / mb,
            "satisfied": float(np.mean(sat)),
            "baseline_satisfied": float(base_sat)}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="layout stage bench")
    ap.add_argument("--data", type=Path, default=ROOT.parent / "shared" / "data")
    ap.add_argument("--limit", type=int, default=None, help="first N NSR prompts only")
    ap.add_argument("--runs", type=int, default=30)
    ap.add_argument("--skip-nsr", action="store_true")
    args = ap.parse_args(argv)

    sp = speed_eval(args.runs)
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"speed: 30 objects / 40 relations: {sp['layout_ms']:.1f} ms median wall, {sp['cpu_ms']:.1f} ms CPU "
          f"(target < 50 ms); uniform baseline {sp['baseline_ms']:.2f} ms; ratio {sp['ratio']:.1f}x; "
          f"load average {load:.2f}")
    print(f"       relations satisfied: layout {sp['satisfied']:.3f} vs uniform baseline "
          f"{sp['baseline_satisfied']:.3f}")

    pr = priors_eval(args.data)
    print(f"priors: val pairs {pr['pairs']}: mean log-likelihood {pr['mean_ll']:.3f} per pair (log px^-2) "
          f"vs uniform {pr['uniform_ll']:.3f}; gain {pr['mean_ll'] - pr['uniform_ll']:.3f} nats "
          f"(levels: pair {pr.get('level_pair', 0)}, group {pr.get('level_group', 0)}, "
          f"global {pr.get('level_global', 0)})")

    if not args.skip_nsr:
        r = nsr_eval(args.data / "nsr1k" / "spatial.train.json", args.limit)
        for kind, st in r["stats"].items():
            n = max(st["n"], 1)
            target = 0.98 if kind == "template" else 0.85
            print(f"nsr1k {kind}: n={st['n']} accuracy {st['ok'] / n:.3f} (target >= {target}); "
                  f"missing object {st['missing'] / n:.3f}; parse errors {st['parse_error']}, "
                  f"layout errors {st['layout_error']}")
        print(f"nsr1k time: parse {r['t_parse']:.1f} s, layout {r['t_layout']:.1f} s for {r['n']} prompts")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
