"""Held-out figure of the learned box prior: NSR-1K train split in two folds, each laid out with a box prior
trained on the other fold only (the shipped ``data/priors/boxes.json`` has seen every prompt, so
``bench/fidelity.py`` is optimistic about it).

    .venv/bin/python bench/box_folds.py [--data ../shared/data] [--without] [--seeds 0 1 2] [--fill F]

Folds by a stable hash of the prompt id (sha1, even / odd). Prints, per prompt type, boxes with IoU > 0.5
against the COCO boxes, layout direction and vertical order, for sketchbot and for category-mean boxes of
the other fold (the fair baseline here); ``--without`` lays out without any box prior; ``--seeds``: the layout
seeds to pool (one seed's figure moves by about 0.01 from seed to seed). The box prior's fill is calibrated on
the training fold, as the shipped one is on the whole split (``scripts/train_priors.py::calibrate_fill``: the
layouts of the training prompts); ``--fill 1`` lays out without it.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter, defaultdict
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from app.errors import SketchbotInputError  # noqa: E402
from app.layout.priors import BoxPrior, SpatialPriors  # noqa: E402
from app.pipeline import Pipeline  # noqa: E402
from bench.fidelity import category, centre, direction_ok, iou, pick  # noqa: E402
from scripts.train_priors import calibrate_fill, fold_of, train_boxes  # noqa: E402


def score(st: Counter[str], relation: str, boxes: list, gold: list) -> None:
    c1, c2 = centre(boxes[0]), centre(boxes[1])
    st["n"] += 1
    st["direction"] += direction_ok(relation, c1, c2)
    g1, g2 = centre(gold[0]), centre(gold[1])
    if abs(g1[1] - g2[1]) > 0.05:
        st["vertical_pairs"] += 1
        st["vertical_agree"] += (c1[1] - c2[1]) * (g1[1] - g2[1]) > 0
    st["iou_objects"] += 2
    st["iou_hits"] += sum(iou(b, g) > 0.5 for b, g in zip(boxes, gold, strict=True))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, default=ROOT.parent / "shared" / "data")
    parser.add_argument("--without", action="store_true", help="lay out without a box prior")
    parser.add_argument("--seeds", type=int, nargs="+", default=[0], help="layout seeds to pool")
    parser.add_argument("--fill", type=float, default=None,
                        help="the box prior's fill, instead of calibrating it on the training fold (1: none)")
    args = parser.parse_args()
    items = json.loads((args.data / "nsr1k" / "spatial.train.json").read_text())
    pipeline = Pipeline()
    priors = SpatialPriors.default()  # the instance placement uses; its box prior is swapped per fold
    shipped = priors.boxes
    stats: dict[str, dict[str, Counter[str]]] = {t: defaultdict(Counter) for t in ("template", "natural")}
    start = time.perf_counter()
    fills: list[float] = []
    try:
        for fold in (0, 1):
            train = [it for it in items if fold_of(it) != fold]
            test = [it for it in items if fold_of(it) == fold]
            if args.without:
                priors.boxes = None
            else:
                data = train_boxes(train)
                # the fill is calibrated on the training fold too (it runs the layouts of the training prompts)
                data["fill"] = calibrate_fill(train) if args.fill is None else args.fill
                fills.append(data["fill"])
                priors.boxes = BoxPrior(data)
            means: dict[str, list] = defaultdict(list)
            for it in train:
                for name, box in (it["obj1"], it["obj2"]):
                    means[category(name)].append(box)
            overall = np.mean([b for v in means.values() for b in v], axis=0)
            runs = [(seed, pipeline.plan_many([it["prompt"] for it in test], seed=seed)) for seed in args.seeds]
            for seed, it, lay in ((s, it, lay) for s, layouts in runs for it, lay in zip(test, layouts, strict=True)):
                st = stats[it["type"]]
                names = [it["obj1"][0], it["obj2"][0]]
                gold = [tuple(it["obj1"][1]), tuple(it["obj2"][1])]
                mean_boxes = [
                    tuple(np.mean(means[category(n)], axis=0)) if means.get(category(n)) else tuple(overall)
                    for n in names
                ]
                if seed == args.seeds[0]:
                    score(st["category means (other fold)"], it["relation"], mean_boxes, gold)
                o1 = o2 = None
                if not isinstance(lay, SketchbotInputError):
                    o1 = pick(lay.objects, names[0])
                    o2 = pick(lay.objects, names[1], o1.id if o1 else None)
                if o1 is None or o2 is None:
                    st["sketchbot"]["n"] += 1
                    st["sketchbot"]["iou_objects"] += 2
                    continue
                score(st["sketchbot"], it["relation"], [o1.box, o2.box], gold)
    finally:
        priors.boxes = shipped
    print(f"NSR-1K train, two folds by sha1(id), box prior {'off' if args.without else 'of the other fold'}"
          + (f", fill {' / '.join(str(f) for f in fills)}" if fills else "") + ":")
    for kind, st in stats.items():
        print(f" {kind}:")
        for who, c in st.items():
            print(
                f"  {who:<28} IoU>0.5 {c['iou_hits'] / c['iou_objects']:.3f}   direction {c['direction'] / c['n']:.3f}"
                f"   vertical {c['vertical_agree'] / max(c['vertical_pairs'], 1):.3f}   ({c['n']} layouts)"
            )
    print(f"({time.perf_counter() - start:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
