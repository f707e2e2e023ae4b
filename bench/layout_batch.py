"""`sketchbot layout --batch` speed: 1,000 COCO captions through the language and layout stages.

    .venv/bin/python bench/layout_batch.py [--data ../shared/data] [--runs 3]

Target (issue "Scene fidelity"): the 1,000 captions in under 30 s on this machine. Printed with the baseline of
the same run: parsing the same captions alone (``parse_descriptions``, one spaCy batch), which any layout of
them must do first, so that a loaded machine's figures stay comparable (the ratio says what placement, with its
retries when a stated relation fails, costs on top). The load average is printed alongside.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from app.errors import SketchbotInputError  # noqa: E402
from app.language import parse_descriptions  # noqa: E402
from app.pipeline import Pipeline  # noqa: E402

TARGET_S = 30.0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, default=ROOT.parent / "shared" / "data")
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args()
    captions = [c["caption"].strip() for c in
                json.loads((args.data / "coco-captions" / "captions_val2014_fakecap_results.json").read_text())]
    pipeline = Pipeline()
    pipeline.plan_many(captions[:20], seed=0)  # warm: the spaCy model and the priors are loaded once
    full, parse = [], []
    for _ in range(args.runs):
        t0 = time.perf_counter()
        parse_descriptions(captions, pictured=pipeline._words["pictured"])  # as the pipeline parses them
        parse.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        layouts = pipeline.plan_many(captions, seed=0)
        full.append(time.perf_counter() - t0)
    failed = sum(isinstance(x, SketchbotInputError) for x in layouts)
    t, b = statistics.median(full), statistics.median(parse)
    print(f"{len(captions)} captions ({failed} refused), median of {args.runs} runs, load {os.getloadavg()[0]:.2f}:")
    print(f"  layout --batch   {t:6.2f} s  = {t / b:.2f} x the parse-only baseline ({b:.2f} s)"
          f"   target < {TARGET_S:.0f} s: {t / TARGET_S:.2f} x target")
    return 0 if t < TARGET_S else 1


if __name__ == "__main__":
    sys.exit(main())
