"""Rebuild ``data/priors/*.json`` from the shared data (dissertation section 4.4.2).

    .venv/bin/python scripts/train_priors.py [--data ../shared/data] [--out data/priors]

- ``spatial.json`` from ``abstract-scenes/layouts_train.jsonl`` (the val split is kept for the bench):
  per clipart kind its size, vertical position, depth and flip statistics; for every ordered pair of objects
  in a scene the position of one relative to the other, normalised by their sizes, as a 2-D histogram per
  kind pair (when there are enough samples), per group pair and globally; depth (ground line) statistics
  of pairs in front of / behind each other; facing statistics (flip vs. side of the nearest other object).
- ``context.json`` from ``coco-captions``: count(object in context) and count(context) (eq. 4.6) from the
  context words and object mentions of real captions.
- ``boxes.json`` from ``nsr1k/spatial.train.json`` (738 prompts, two COCO objects each with their boxes and
  the relation between them): the typical box (centre, size, spread) of an object in a picture, per category,
  per (category, role in the relation) and per (category, role, other category), with group and global
  levels for the back-off of :class:`app.layout.priors.BoxPrior`.
- ``drawn.json`` from the embedded library's index (``data/library/library.json``, committed): per label the
  width / height of the content box of its first-ranked picture, so that layout boxes have the shape the
  picture is drawn in (a picture is fitted inside its box keeping its aspect; a box of another shape would
  draw it smaller than planned).

Deterministic: no randomness, sorted keys.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import re
import sys
from collections import Counter, defaultdict
from pathlib import Path

import numpy as np
from PIL import Image

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from app.language.model import CONTEXTS  # noqa: E402
from app.layout.kinds import CLIPART_KINDS, REAL_SIZES_M, SKY_SIZES, clipart_group, label_group  # noqa: E402
from app.layout.priors import (  # noqa: E402
    ABS_CANVAS,
    ABS_DEPTH_SCALE,
    GRID_BINS,
    GRID_HI,
    GRID_LO,
    MIN_PAIR_SAMPLES,
    BoxPrior,
    parse_abs_scene,
)

CANVAS_W, CANVAS_H = ABS_CANVAS
DEPTH_SCALE = ABS_DEPTH_SCALE
#: Height of the Abstract Scenes children in metres, to turn clipart sizes into metres (a school child).
CHILD_HEIGHT_M = 1.25


def clipart_png_sizes(pngs: Path) -> dict[str, tuple[int, int]]:
    """Pixel size of each clipart kind's png (the boy / girl: one standing pose each, all poses are alike)."""
    out = {}
    for prefix in CLIPART_KINDS:
        f = pngs / (("hb0_10" if prefix == "hb0" else "hb1_19" if prefix == "hb1" else prefix) + "s.png")
        out[prefix] = Image.open(f).size
    return out


def hist_index(dx: np.ndarray, dy: np.ndarray) -> np.ndarray:
    """Flat bin index of normalised offsets, or GRID_BINS**2 for the overflow bin."""
    w = (GRID_HI - GRID_LO) / GRID_BINS
    ix = np.floor((dx - GRID_LO) / w).astype(int)
    iy = np.floor((dy - GRID_LO) / w).astype(int)
    inside = (ix >= 0) & (ix < GRID_BINS) & (iy >= 0) & (iy < GRID_BINS)
    return np.where(inside, iy * GRID_BINS + ix, GRID_BINS * GRID_BINS)


def train_spatial(path: Path, pngs: Path) -> dict:
    png_size = clipart_png_sizes(pngs)
    per_kind: dict[str, list[tuple[float, float, int, int]]] = defaultdict(list)
    rows = []  # (kindA, kindB, dx, dy, zA, zB, footA, footB, overlap)
    facing: dict[str, Counter] = defaultdict(Counter)
    scenes = 0
    for line in path.read_text().splitlines():
        if not line.strip():
            continue
        objs = [(o.prefix, o.x, o.y, o.z, o.flip) for o in parse_abs_scene(json.loads(line)["abs_t"], CLIPART_KINDS)]
        scenes += 1
        if not objs:
            continue
        kinds = [o[0] for o in objs]
        x = np.array([o[1] for o in objs])
        y = np.array([o[2] for o in objs])
        z = np.array([o[3] for o in objs])
        s = np.array([DEPTH_SCALE[v] for v in z])
        w = np.array([png_size[k][0] for k in kinds]) * s
        h = np.array([png_size[k][1] for k in kinds]) * s
        for k, o in enumerate(objs):
            per_kind[o[0]].append((o[2], o[2] + h[k] / 2, o[3], o[4]))
        n = len(objs)
        for a in range(n):
            for b in range(n):
                if a == b:
                    continue
                rows.append((kinds[a], kinds[b],
                             (x[a] - x[b]) / ((w[a] + w[b]) / 2), (y[a] - y[b]) / ((h[a] + h[b]) / 2),
                             z[a], z[b], (y[a] + h[a] / 2) / CANVAS_H, (y[b] + h[b] / 2) / CANVAS_H,
                             abs(x[a] - x[b]) < (w[a] + w[b]) / 2))
        # facing: animate objects vs. the side of their nearest other object
        for a in range(n):
            if clipart_group(kinds[a]) not in ("person", "animal") or n < 2:
                continue
            d = np.hypot(x - x[a], y - y[a])
            d[a] = np.inf
            b = int(np.argmin(d))
            side = "other_left" if x[b] < x[a] else "other_right"
            facing[kinds[a]][side] += 1
            facing[kinds[a]][side + "_flip"] += int(objs[a][4])

    kinds_out = {}
    child_px = np.mean([np.mean([DEPTH_SCALE[r[2]] for r in per_kind[p]]) * png_size[p][1] for p in ("hb0", "hb1")])
    m_per_px = CHILD_HEIGHT_M / child_px
    for prefix, name in CLIPART_KINDS.items():
        recs = per_kind.get(prefix, [])
        arr = np.array(recs, dtype=float) if recs else np.zeros((0, 4))
        zc = np.bincount(arr[:, 2].astype(int), minlength=3) if len(arr) else np.zeros(3)
        scale = float(np.dot(zc, DEPTH_SCALE) / max(zc.sum(), 1)) if len(arr) else 1.0
        pw, ph = png_size[prefix]
        kinds_out[name] = {
            "prefix": prefix,
            "group": clipart_group(prefix),
            "count": len(recs),
            "size_px": [pw, ph],
            "typical_canvas": [round(pw * scale / CANVAS_H, 4), round(ph * scale / CANVAS_H, 4)],
            "size_m": [round(pw * scale * m_per_px, 3), round(ph * scale * m_per_px, 3)],
            "cy": [round(float(arr[:, 0].mean() / CANVAS_H), 4), round(float(arr[:, 0].std() / CANVAS_H), 4)]
            if len(arr) else [0.6, 0.2],
            "foot": [round(float(arr[:, 1].mean() / CANVAS_H), 4), round(float(arr[:, 1].std() / CANVAS_H), 4)]
            if len(arr) else [0.8, 0.1],
            "z": [round(float(v / max(zc.sum(), 1)), 4) for v in zc],
            "flip": round(float(arr[:, 3].mean()), 4) if len(arr) else 0.5,
        }
    name_of = CLIPART_KINDS
    ka = np.array([name_of[r[0]] for r in rows])
    kb = np.array([name_of[r[1]] for r in rows])
    ga = np.array([clipart_group(r[0]) for r in rows])
    gb = np.array([clipart_group(r[1]) for r in rows])
    dx = np.array([r[2] for r in rows])
    dy = np.array([r[3] for r in rows])
    za = np.array([r[4] for r in rows])
    zb = np.array([r[5] for r in rows])
    fa = np.array([r[6] for r in rows])
    fb = np.array([r[7] for r in rows])
    ov = np.array([r[8] for r in rows])
    idx = hist_index(dx, dy)
    nb = GRID_BINS * GRID_BINS + 1

    def hist(mask: np.ndarray) -> dict:
        c = np.bincount(idx[mask], minlength=nb)
        return {"n": int(mask.sum()), "counts": [int(v) for v in c]}

    pairs = {}
    for (a, b), cnt in Counter(zip(ka.tolist(), kb.tolist(), strict=True)).items():
        if cnt >= MIN_PAIR_SAMPLES:
            pairs[f"{a}|{b}"] = hist((ka == a) & (kb == b))
    groups = {}
    for (a, b), cnt in Counter(zip(ga.tolist(), gb.tolist(), strict=True)).items():
        if cnt >= MIN_PAIR_SAMPLES:
            groups[f"{a}|{b}"] = hist((ga == a) & (gb == b))
    ground = np.isin(ga, ["person", "animal", "large", "small"]) & np.isin(gb, ["person", "animal", "large", "small"])
    front = ground & ov & (za < zb)
    depth = {
        "in_front": {  # A nearer than B (CoDraw z smaller), overlapping horizontally
            "n": int(front.sum()),
            "dfoot_mean": round(float((fa - fb)[front].mean()), 4),
            "dfoot_std": round(float((fa - fb)[front].std()), 4),
            "p_lower": round(float(((fa - fb)[front] > 0).mean()), 4),
        },
        "foot_by_z": {
            g: [round(float(np.mean([r[1] for p in CLIPART_KINDS if clipart_group(p) == g for r in per_kind[p]
                                     if r[2] == zz] or [0.0]) / CANVAS_H), 4) for zz in range(3)]
            for g in ("person", "animal", "large", "small")
        },
    }
    facing_out = {}
    for prefix, c in facing.items():
        facing_out[CLIPART_KINDS[prefix]] = {
            "flip_when_other_left": round(c["other_left_flip"] / max(c["other_left"], 1), 4),
            "flip_when_other_right": round(c["other_right_flip"] / max(c["other_right"], 1), 4),
            "n": c["other_left"] + c["other_right"],
        }
    return {
        "version": 1,
        "source": "Abstract Scenes layouts (CoDraw), train split, CC BY-NC 4.0",
        "scenes": scenes,
        "canvas_px": [CANVAS_W, CANVAS_H],
        "depth_scale": list(DEPTH_SCALE),
        "metres_per_px": round(m_per_px, 6),
        "grid": {"lo": GRID_LO, "hi": GRID_HI, "bins": GRID_BINS},
        "kinds": kinds_out,
        "pairs": pairs,
        "groups": groups,
        "global": hist(np.ones(len(rows), dtype=bool)),
        "depth": depth,
        "facing": facing_out,
        "real_sizes_m": {k: list(v) for k, v in sorted(REAL_SIZES_M.items())},
        "sky_sizes": {k: list(v) for k, v in sorted(SKY_SIZES.items())},
    }


#: Caption words that reveal the setting (the language stage's context nouns plus common cues in captions).
def _cues(words: str, context: str) -> dict[str, str]:
    return dict.fromkeys(words.split(), context)


CONTEXT_WORDS: dict[str, str] = {
    # not "house": a house drawn as an object stands outdoors, and it would count as its own indoor evidence
    **_cues("room bedroom kitchen bathroom office home hallway classroom restaurant indoors apartment lounge "
            "counter desk shower bathtub living", "indoor"),
    **_cues("beach shore seashore seaside coast ocean sea waves wave surf surfing sand", "sea shore"),
    **_cues("road street highway avenue roadway intersection crosswalk traffic lane", "road"),
    **_cues("field farm meadow pasture countryside farmland prairie grassland grass grassy hill hillside forest",
            "rural field"),
    **_cues("square plaza piazza downtown city sidewalk building buildings market town", "city plaza"),
}


def caption_labels(words: list[str]) -> set[str]:
    """Object labels mentioned in a caption (multiword labels first, then single words, via the lexicon)."""
    from app.language.lexicon import MULTIWORD_LABELS, PLURALS, SYNONYMS

    known = set(REAL_SIZES_M) | set(CLIPART_KINDS.values()) | set(SYNONYMS.values()) | set(SKY_SIZES)
    found: set[str] = set()
    text = " ".join(words)
    for mw in MULTIWORD_LABELS:
        if re.search(rf"\b{re.escape(mw)}s?\b", text):
            found.add(SYNONYMS.get(mw, mw))
    for w in words:
        w1 = PLURALS.get(w, w)
        cands = [w1, w1[:-1] if w1.endswith("s") else w1, w1[:-2] if w1.endswith("es") else w1]
        for c in cands:
            lab = SYNONYMS.get(c, c)
            if lab in known:
                found.add(lab)
                break
    return found


def train_context(path: Path) -> dict:
    caps = json.loads(path.read_text())
    ctx_count: Counter = Counter()
    obj_ctx: dict[str, Counter] = defaultdict(Counter)
    used = 0
    for item in caps:
        words = re.findall(r"[a-z]+", item["caption"].lower())
        ctxs = Counter(CONTEXT_WORDS[w] for w in words if w in CONTEXT_WORDS)
        if not ctxs:
            continue
        ctx = sorted(ctxs.items(), key=lambda kv: (-kv[1], CONTEXTS.index(kv[0])))[0][0]
        used += 1
        ctx_count[ctx] += 1
        for lab in caption_labels(words):
            obj_ctx[lab][ctx] += 1
    return {
        "version": 1,
        "source": "MS-COCO val2014 captions (COCO API example results file), CC BY 4.0",
        "captions": len(caps),
        "captions_with_context": used,
        "contexts": list(CONTEXTS),
        "context_counts": {c: ctx_count[c] for c in CONTEXTS},
        "object_counts": {o: {c: cnt[c] for c in CONTEXTS if cnt[c]} for o, cnt in sorted(obj_ctx.items())},
        "alpha": 1.0,
    }


#: NSR-1K's relation of obj1 to obj2 -> the box roles (app.layout.priors.BOX_ROLES) of obj1 and obj2.
NSR_ROLES: dict[str, tuple[str, str]] = {"left": ("left", "right"), "right": ("right", "left"),
                                         "top": ("upper", "lower"), "bottom": ("lower", "upper"),
                                         "next to": ("beside", "beside")}


def train_boxes(items: list[dict]) -> dict:
    """Typical boxes from NSR-1K prompts (``{obj1: [name, [x, y, w, h]], obj2: ..., relation}``, boxes normalised
    to the picture): per level the count, mean and standard deviation of (cx, cy, w, h); levels keyed by the
    canonical label of the COCO name (:meth:`BoxPrior.category`), its group, its role and the other object's
    category. Any items may be given (a fold of them, for a held-out measurement)."""
    levels: dict[str, dict[str, list[list[float]]]] = {name: defaultdict(list) for name in
                                                         ("global", "groups", "categories", "roles", "pairs")}
    for it in items:
        cats = [BoxPrior.category(it[k][0]) for k in ("obj1", "obj2")]
        for k, key in enumerate(("obj1", "obj2")):
            x, y, w, h = (float(v) for v in it[key][1])
            box = [x + w / 2, y + h / 2, w, h]
            role = NSR_ROLES[it["relation"]][k]
            cat, other = cats[k], cats[1 - k]
            levels["global"]["all"].append(box)
            levels["groups"][label_group(cat)].append(box)
            levels["categories"][cat].append(box)
            levels["roles"][f"{cat}|{role}"].append(box)
            levels["pairs"][f"{cat}|{role}|{other}"].append(box)

    def summary(boxes: list[list[float]]) -> dict:
        a = np.asarray(boxes, dtype=float)
        return {"n": len(a), "mean": [round(float(v), 4) for v in a.mean(axis=0)],
                "sd": [round(float(v), 4) for v in a.std(axis=0)]}

    out: dict = {"version": 1, "source": "NSR-1K spatial prompts (LayoutGPT), train split, COCO boxes; MIT",
                 "prompts": len(items), "fields": ["cx", "cy", "w", "h"]}
    for name, groups in levels.items():
        # a pair seen once says nothing beyond its role: pairs need two boxes
        kept = {k: summary(v) for k, v in sorted(groups.items()) if name != "pairs" or len(v) >= 2}
        out[name] = kept["all"] if name == "global" else kept
    return out


#: Layout seeds the fill is calibrated on (one seed's IoU share moves by about 0.01).
FILL_SEEDS: tuple[int, ...] = (0, 1)


def fold_of(item: dict) -> int:
    """The fold (0 or 1) of an NSR-1K item: a stable hash of its id (of its prompt where it has none)."""
    return int(hashlib.sha1(str(item.get("id", item.get("prompt", ""))).encode()).hexdigest(), 16) % 2


def calibrate_fill(items: list[dict], seeds: tuple[int, ...] = FILL_SEEDS) -> float:
    """The fill of :data:`app.layout.priors.FILL_GRID` whose layouts of the ``items``' prompts (the layout stage as
    ``sketchbot layout --batch`` runs it) have the most boxes with IoU > 0.5 against their COCO boxes, among the
    fills whose layouts get the vertical order of the two objects right (against the COCO boxes, where they are
    more than 0.05 apart) at least as often as fill 1 does: a larger scene must not buy overlap with a worse
    picture. Ties go to the smaller fill. A calibration of the layout engine against the pictures, so it runs the
    pipeline.

    Each prompt is laid out with a box prior trained on the other fold (:func:`fold_of`), never on itself. With a
    prior that has seen the prompt, its typical boxes already sit on that prompt's COCO boxes, and a larger fill
    looks better than it is: in-sample the count chose fill 1.3 by one hit in 1,476 (471 against 470), while
    across folds 1.3 had fewer hits than 1.2 and the worst vertical order of the grid (``bench/box_folds.py
    --fill F --seeds 0 1 2``: IoU 0.135 / 0.142 at 1.3 against 0.138 / 0.148 at 1.2, templates / natural). A
    fold with nothing in the other one (a handful of items) is laid out with the prior of all of them."""
    from app.errors import SketchbotInputError
    from app.layout.priors import FILL_GRID, SpatialPriors
    from app.pipeline import Pipeline
    from bench.fidelity import centre, iou, pick

    pipeline = Pipeline()
    priors = SpatialPriors.default()  # the instance placement uses; its box prior is swapped per candidate
    shipped = priors.boxes
    folds = [[it for it in items if fold_of(it) == k] for k in (0, 1)]
    trained = [train_boxes([it for it in items if fold_of(it) != k] or items) for k in (0, 1)]
    hits: dict[float, int] = {}
    vertical: dict[float, int] = {}  # pairs in the COCO boxes' vertical order
    try:
        for fill in FILL_GRID:
            hits[fill] = vertical[fill] = 0
            for fold, boxes in zip(folds, trained, strict=True):
                if not fold:
                    continue
                priors.boxes = BoxPrior({**boxes, "fill": fill})
                for seed in seeds:
                    layouts = pipeline.plan_many([it["prompt"] for it in fold], seed=seed)
                    for it, lay in zip(fold, layouts, strict=True):
                        if isinstance(lay, SketchbotInputError):
                            continue
                        o1 = pick(lay.objects, it["obj1"][0])
                        o2 = pick(lay.objects, it["obj2"][0], o1.id if o1 else None)
                        hits[fill] += sum(o is not None and iou(o.box, tuple(it[k][1])) > 0.5
                                          for o, k in ((o1, "obj1"), (o2, "obj2")))
                        g1, g2 = centre(tuple(it["obj1"][1])), centre(tuple(it["obj2"][1]))
                        if o1 is not None and o2 is not None and abs(g1[1] - g2[1]) > 0.05:
                            vertical[fill] += (o1.centre[1] - o2.centre[1]) * (g1[1] - g2[1]) > 0
    finally:
        priors.boxes = shipped
    print("fill calibration (hits / vertical pairs):",
          ", ".join(f"{f}: {hits[f]} / {vertical[f]}" for f in FILL_GRID), file=sys.stderr)
    return choose_fill(hits, vertical)


def choose_fill(hits: dict[float, int], vertical: dict[float, int]) -> float:
    """The fill with the most IoU hits among those with at least the vertical-order agreement of the smallest
    fill (1: the typical boxes as they are), ties to the smaller (see :func:`calibrate_fill`)."""
    base = min(hits)
    keep = [f for f in sorted(hits) if vertical[f] >= vertical[base]]
    return max(keep, key=lambda f: (hits[f], -f))


def train_drawn(library_index: Path) -> dict:
    """Per library label: width / height of the content box of its rank-0 picture (see module docstring)."""
    index = json.loads(library_index.read_text())
    best: dict[str, tuple[int, float]] = {}
    for a in index["assets"]:
        x, y, w, h = (float(v) for v in a["box"])
        if w <= 0 or h <= 0:
            continue
        for lab in a["labels"]:
            if lab not in best or a["rank"] < best[lab][0]:
                best[lab] = (int(a["rank"]), w / h)
    return {
        "version": 1,
        "source": "data/library/library.json (content boxes of the embedded pictures)",
        "aspects": {lab: round(asp, 4) for lab, (_, asp) in sorted(best.items())},
        "synonyms": {syn: lab for lab, info in sorted(index["labels"].items())
                     for syn in sorted(info.get("synonyms", [])) if syn != lab},
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", type=Path, default=ROOT.parent / "shared" / "data")
    ap.add_argument("--out", type=Path, default=ROOT / "data" / "priors")
    ap.add_argument("--library", type=Path, default=ROOT / "data" / "library" / "library.json")
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    scenes = args.data / "abstract-scenes"
    spatial = train_spatial(scenes / "layouts_train.jsonl", scenes / "Pngs")
    (args.out / "spatial.json").write_text(json.dumps(spatial, sort_keys=True, separators=(",", ":")))
    context = train_context(args.data / "coco-captions" / "captions_val2014_fakecap_results.json")
    (args.out / "context.json").write_text(json.dumps(context, sort_keys=True, indent=1))
    nsr = json.loads((args.data / "nsr1k" / "spatial.train.json").read_text())
    boxes = train_boxes(nsr)
    boxes["fill"] = calibrate_fill(nsr)
    (args.out / "boxes.json").write_text(json.dumps(boxes, sort_keys=True, indent=1))
    drawn = train_drawn(args.library)
    (args.out / "drawn.json").write_text(json.dumps(drawn, sort_keys=True, indent=1))
    for f in sorted(args.out.glob("*.json")):
        print(f"{f.name}: {f.stat().st_size / 1024:.0f} KiB")
    print(f"spatial: {spatial['scenes']} scenes, {len(spatial['pairs'])} kind pairs, "
          f"{len(spatial['groups'])} group pairs")
    print(f"boxes: {boxes['prompts']} prompts, {len(boxes['categories'])} categories, {len(boxes['roles'])} "
          f"(category, role), {len(boxes['pairs'])} pairs, fill {boxes['fill']}")
    print(f"context: {context['captions_with_context']} of {context['captions']} captions name a context; "
          f"{len(context['object_counts'])} object labels")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
