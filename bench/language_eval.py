"""Accuracy and throughput of the language stage on NSR-1K spatial prompts (issue 4).

For each prompt the parser's relation frames are mapped to NSR-1K's relation names (left_of -> left,
right_of -> right, above/on -> top, below/under -> bottom, next_to/near -> next to; the rest have no
NSR-1K name) and the prompt counts as correct when one frame gives the gold (obj1, relation, obj2), object
names compared as canonical labels (lemmatised, synonyms mapped: "couch" = "sofa"). "next to" is symmetric, so
(obj2, next to, obj1) also counts. A second, looser figure also accepts the converse reading
("A below B" for gold "B top A").

Throughput is descriptions per second through :func:`parse_descriptions` (one ``nlp.pipe`` batch), printed
with the ratio to spaCy's own ``nlp.pipe`` over the same texts in the same run (the baseline).

Usage: ``.venv/bin/python bench/language_eval.py [PATH] [--failures N]``
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from app.language import Description, load_nlp, parse_descriptions  # noqa: E402
from app.language.lexicon import canonical_label  # noqa: E402
from app.language.model import Relation  # noqa: E402
from app.scene import EmbeddedLibrary  # noqa: E402

DEFAULT_PATH = ROOT.parent / "shared" / "data" / "nsr1k" / "spatial.train.json"

TO_NSR: dict[Relation, str] = {
    Relation.LEFT_OF: "left",
    Relation.RIGHT_OF: "right",
    Relation.ABOVE: "top",
    Relation.ON: "top",
    Relation.BELOW: "bottom",
    Relation.UNDER: "bottom",
    Relation.NEXT_TO: "next to",
    Relation.NEAR: "next to",
}
CONVERSE = {"left": "right", "right": "left", "top": "bottom", "bottom": "top", "next to": "next to"}


def triples(desc: Description) -> set[tuple[str, str, str]]:
    """(agent label, NSR relation, theme label) for every frame with an NSR name."""
    labels = {e.id: e.label for e in desc.entities}
    out = set()
    for f in desc.frames:
        rel = TO_NSR.get(f.relation)
        if rel is None:
            continue
        for t in f.themes[:1]:
            out.add((labels[f.agent], rel, labels[t]))
    return out


def gold_name(name: str) -> str:
    return canonical_label(name)


def judge(desc: Description | Exception, o1: str, rel: str, o2: str) -> tuple[bool, bool]:
    """(strict correct, correct when the converse reading is accepted)."""
    if isinstance(desc, Exception):
        return False, False
    got = triples(desc)
    strict = (o1, rel, o2) in got or (rel == "next to" and (o2, rel, o1) in got)
    loose = strict or (o2, CONVERSE[rel], o1) in got
    return strict, loose


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("path", nargs="?", default=str(DEFAULT_PATH))
    ap.add_argument("--failures", type=int, default=0, help="print up to N failing prompts per type")
    args = ap.parse_args()
    items = json.loads(Path(args.path).read_text())
    texts = [it["prompt"] for it in items]

    t0 = time.perf_counter()
    nlp = load_nlp()
    t_load = time.perf_counter() - t0

    t0 = time.perf_counter()
    for _ in nlp.pipe(texts, batch_size=64):
        pass
    t_spacy = time.perf_counter() - t0

    t0 = time.perf_counter()
    results = parse_descriptions(texts, pictured=frozenset(EmbeddedLibrary.default().label_names()))
    t_ours = time.perf_counter() - t0

    totals: dict[str, list[int]] = defaultdict(lambda: [0, 0, 0])
    failures: dict[str, list[str]] = defaultdict(list)
    for it, desc in zip(items, results, strict=True):
        o1, o2, rel = gold_name(it["obj1"][0]), gold_name(it["obj2"][0]), it["relation"]
        strict, loose = judge(desc, o1, rel, o2)
        row = totals[it["type"]]
        row[0] += 1
        row[1] += strict
        row[2] += loose
        if not strict:
            got = sorted(triples(desc)) if not isinstance(desc, Exception) else f"error: {desc}"
            failures[it["type"]].append(f"  gold ({o1}, {rel}, {o2}) got {got}: {it['prompt']!r}")

    print(f"NSR-1K spatial: {len(items)} prompts from {args.path}")
    for kind in ("template", "natural"):
        n, s, loose = totals[kind]
        if n:
            print(f"  {kind:9s} n={n:4d}  accuracy {s / n:.3f}  (accepting converse readings {loose / n:.3f})")
    n_all = sum(v[0] for v in totals.values())
    s_all = sum(v[1] for v in totals.values())
    print(f"  all       n={n_all:4d}  accuracy {s_all / n_all:.3f}")
    print(f"throughput: {len(texts) / t_ours:.0f} descriptions/s through parse_descriptions "
          f"(spaCy nlp.pipe alone {len(texts) / t_spacy:.0f}/s; ours takes {t_ours / t_spacy:.2f}x the spaCy "
          f"baseline); model load {t_load:.2f} s")
    for kind, lines in failures.items():
        if args.failures:
            print(f"failures ({kind}, {len(lines)}):")
            print("\n".join(lines[: args.failures]))


if __name__ == "__main__":
    main()
