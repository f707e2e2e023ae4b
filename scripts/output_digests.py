"""Digests of every file the drawing pipeline exports, for the reference sentence and the gallery.

    .venv/bin/python scripts/output_digests.py > digests.json          # now
    .venv/bin/python scripts/output_digests.py --compare digests.json   # later: exit 1 on any change

Refactors must leave these byte-identical. Each sentence runs on a fresh in-memory pipeline with
seed 0, and with one edit applied (so the edit path is covered too). ``scene.json`` is digested
without its ``timings`` (seconds measured in the run, the one thing in it that is not determined
by text, seed and edits).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from app.pipeline import Pipeline  # noqa: E402 - after the path set-up, so the checkout's app is used

REFERENCE = "A lovely dog sits in front of a sofa in a room. A chair is at the left side of the dog."
GALLERY = [
    "The dog is in front of the sofa. The chair is to the left of the dog.",
    "A bus is driving on the street and a person is standing next to the bus.",
    "A girl is playing with a ball on the beach. A boat is on the sea.",
    "Two sheep and a cow are standing in a field next to a tree.",
    "Two cups are on the table. A chair is next to the table.",
    "Two birds are flying in the sky above an airplane.",
    "two dogs and three birds",
    "A cat is between a car and a bus.",
    "A man riding a horse next to a tree.",
    "A car is racing with a boat. The boat is on the road.",
]
EDITS = {REFERENCE: "make the dog bigger", GALLERY[0]: "move the chair to the left",
         GALLERY[4]: "add a bird above the table", GALLERY[6]: "remove the dog", GALLERY[8]: "make the horse smaller"}


def digests(files: dict[str, bytes]) -> dict[str, str]:
    out = {}
    for name, data in sorted(files.items()):
        if name == "scene.json":
            doc = json.loads(data)
            doc.pop("timings", None)
            data = json.dumps(doc, sort_keys=True).encode()
        out[name] = hashlib.sha256(data).hexdigest()
    return out


def collect() -> dict[str, dict[str, str]]:
    result: dict[str, dict[str, str]] = {}
    for text in [REFERENCE, *GALLERY]:
        pipeline = Pipeline()
        state = pipeline.create(text, 0)
        result[text] = digests(pipeline.artefacts(state))
        if text in EDITS:
            result[f"{text} + {EDITS[text]}"] = digests(pipeline.artefacts(pipeline.edit(state, EDITS[text])))
    return result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--compare", type=Path, help="digests written earlier: report every difference")
    args = parser.parse_args()
    now = collect()
    if args.compare is None:
        json.dump(now, sys.stdout, indent=1)
        print()
        return
    before = json.loads(args.compare.read_text())
    changed = [f"{key}: {name}" for key in before for name in before[key]
               if now.get(key, {}).get(name) != before[key][name]]
    print(f"{len(before)} runs, {sum(len(v) for v in before.values())} files compared; {len(changed)} differ")
    for line in changed:
        print(f"  differs: {line}")
    sys.exit(1 if changed else 0)


if __name__ == "__main__":
    main()
