"""What the language stage reads from a deterministic sample of descriptions, for a careful human reader to judge.

    .venv/bin/python bench/language_audit.py [--data ../shared/data] [--n 200] [--seed 1212] [--own FILE]
    .venv/bin/python bench/language_audit.py --own bench/data/language_audit_own.txt   # the issue-12 audit

Prints, for each of ``--n`` COCO captions sampled with ``--seed`` (and each line of ``--own``, a text file of
one's own sentences), the objects the stage extracts with their counts (``(no picture)`` when the library has
none), the relation frames, the words not drawn with their reasons, and the refusal when nothing can be drawn. No
score: the reader labels what a person would draw (missed, spurious, wrong count, wrong relation, wrong reason)
and tallies the errors by class. The issue-12 audit used the defaults (seed 1212, 200 captions); its third
round a sample the earlier rounds never saw (``--seed 5656``), its fourth another one (``--seed 7878``).
"""

from __future__ import annotations

import argparse
import json
import random
import sys
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from app import language  # noqa: E402
from app.errors import SketchbotInputError  # noqa: E402
from app.pipeline import Pipeline  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", type=Path, default=ROOT.parent / "shared" / "data")
    ap.add_argument("--n", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1212)
    ap.add_argument("--own", type=Path, default=None, help="a text file of own sentences, one a line")
    args = ap.parse_args()
    path = args.data / "coco-captions" / "captions_val2014_fakecap_results.json"
    captions = [c["caption"].strip() for c in json.loads(path.read_text())]
    texts = random.Random(args.seed).sample(captions, min(args.n, len(captions)))
    n_coco = len(texts)
    if args.own is not None:
        texts += [line.strip() for line in args.own.read_text().splitlines() if line.strip()]
    pipeline = Pipeline()
    parsed = language.parse_descriptions(texts, pictured=frozenset(pipeline.library.label_names()))
    planned = pipeline.plan_many(texts, seed=0)  # for the refusals: a description nothing of which can be drawn
    for i, (text, d, lay) in enumerate(zip(texts, parsed, planned, strict=True)):
        print(f"[{'C' if i < n_coco else 'O'}{i if i < n_coco else i - n_coco:03d}] {text}")
        if isinstance(d, SketchbotInputError):
            print(f"   FAIL: {d}")
            continue
        names = {e.id: e.label for e in d.entities}
        counts = Counter(e.label for e in d.entities)
        print("   objects: " + ", ".join(f"{k} x{v}" + ("" if pipeline.library.has_label(k) else " (no picture)")
                                       for k, v in counts.items()))
        if d.frames:
            print("   relations: " + "; ".join(f"{names[f.agent]} {f.relation.value} "
                                              f"{', '.join(names[t] for t in f.themes)}" for f in d.frames))
        if d.not_drawn:
            print("   not drawn: " + "; ".join(f"{n.word}: {n.why}" for n in d.not_drawn))
        if isinstance(lay, SketchbotInputError):
            print(f"   refused: {lay}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
