"""Fig. 4.10 ablation on a "dirty" image source: full supervisor vs. no controllability vs. no nonblocking.

The dirty source serves, for every label, a ranked list of pictures of which a set fraction is bad: the
picture lacks the object (empty), carries the wrong label (a picture of another object), or fails to
download. A fingerprint detector recognises the library pictures the source serves, so detection and
comparison report the truth about each picture, as the dissertation's VOC detector does.

Models of S1 (retrieved-image evaluation) compared, all executed by the same generator:

- Full: :func:`app.des.models.scene.retrieval_supervisor` (bounded attempts; controllable and nonblocking).
- None-Cont: the desired sequence α γ δ η ϑ ρ only (Fig. 4.5a): the uncontrollable negative is not part of
  the supervisor's language, so a rejected picture leaves the generator with no admissible move: failure.
- None-Nonb: the (θκ)* loop of G_p (Fig. 4.5b) without an attempt bound: change_img keeps walking the
  ranking (wrapping around); an object whose pictures are all bad livelocks until the event budget.
- Full + library: the full supervisor with the embedded library as fallback source.

Per description: success = every object merged (no failure, nothing missing). Time = measured wall time
plus modelled network time (each retrieval --latency s, each failed download --timeout s), printed as a
table; ratios against the Full model are printed too.

Usage: .venv/bin/python bench/scene_ablation.py [--n 128] [--bad 0.4] [--seed 0]
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from app.des import Automaton  # noqa: E402
from app.des.models.scene import (  # noqa: E402
    AFFIRMATIVE,
    CHANGE_IMG,
    COMPARE,
    DETECT,
    EVENTS,
    MISSING,
    NEGATIVE,
    RETRIEVE_IMG,
    SAVE,
    SAVED,
    SEGMENT,
    STOP,
    retrieval_supervisor,
)
from app.errors import SketchbotError  # noqa: E402
from app.language import parse_descriptions  # noqa: E402
from app.layout import plan_layout  # noqa: E402
from app.scene import Candidate, EmbeddedLibrary, Fetched, FetchError, SceneGenerator  # noqa: E402
from app.scene.generator import SupervisionError  # noqa: E402
from app.scene.verified import AlphaSegmenter, FingerprintDetector  # noqa: E402

_SHARED = Path(os.environ.get("SKETCHBOT_SHARED_DIR", Path(__file__).resolve().parents[2] / "shared"))
CAPTIONS = _SHARED / "data" / "coco-captions" / "captions_val2014_fakecap_results.json"
EMPTY_SVG = (b'<svg viewBox="0 0 72 72" xmlns="http://www.w3.org/2000/svg">'
             b'<rect width="72" height="72" fill="#eee"/></svg>')


def _alphabet(names: Sequence[str]) -> dict[str, bool]:
    return {n: EVENTS[n] for n in names}


def no_controllability(_: int) -> Automaton:
    """α γ δ η ϑ ρ: the desired behaviour only; θ (uncontrollable) has no transition (Fig. 4.5a)."""
    names = [RETRIEVE_IMG, DETECT, COMPARE, AFFIRMATIVE, NEGATIVE, SEGMENT, SAVE, STOP]
    st = ["idle", "image", "detected", "compared", "accepted", "segmented", SAVED, MISSING]
    tr = [("idle", RETRIEVE_IMG, "image"), ("idle", STOP, MISSING), ("image", DETECT, "detected"),
          ("detected", COMPARE, "compared"), ("compared", AFFIRMATIVE, "accepted"), ("accepted", SEGMENT, "segmented"),
          ("segmented", SAVE, SAVED)]
    return Automaton.from_transitions("S1_none_cont", _alphabet(names), st, "idle", [SAVED, MISSING], tr)


def no_nonblocking(_: int) -> Automaton:
    """α γ δ (θ κ γ δ)* η ϑ ρ: change_img without an attempt bound or a stop (the livelock of Fig. 4.5b)."""
    names = [RETRIEVE_IMG, DETECT, COMPARE, AFFIRMATIVE, NEGATIVE, CHANGE_IMG, SEGMENT, SAVE, STOP]
    st = ["idle", "image", "detected", "compared", "rejected", "accepted", "segmented", SAVED, MISSING]
    tr = [("idle", RETRIEVE_IMG, "image"), ("idle", STOP, MISSING), ("image", DETECT, "detected"),
          ("detected", COMPARE, "compared"), ("compared", AFFIRMATIVE, "accepted"), ("compared", NEGATIVE, "rejected"),
          ("rejected", CHANGE_IMG, "image"), ("accepted", SEGMENT, "segmented"), ("segmented", SAVE, SAVED)]
    return Automaton.from_transitions("S1_none_nonb", _alphabet(names), st, "idle", [SAVED, MISSING], tr)


class DirtySource:
    """A ranked web-like source: ``k`` results per label, each bad with probability ``bad`` (seeded)."""

    name = "dirty"

    def __init__(self, library: EmbeddedLibrary, *, bad: float, hard: float, k: int, seed: int) -> None:
        self.library, self.bad, self.hard, self.k, self.seed = library, bad, hard, k, seed
        self.labels = library.label_names()

    def search(self, label: str, limit: int = 8, properties: Sequence[str] = ()) -> list[Candidate]:
        good = self.library.search(label, limit=8)
        if not good:
            return []
        rng = np.random.default_rng([self.seed, *label.encode()])
        bad = 1.0 if rng.random() < self.hard else self.bad  # a "hard" label: the search finds no good picture
        out = []
        for i in range(min(self.k, limit)):
            c = good[i % len(good)]
            fault = "ok"
            if rng.random() < bad:
                fault = ("empty", "wrong", "fail")[int(rng.integers(3))]
            other = self.labels[int(rng.integers(len(self.labels)))]
            key = f"{fault}|{other if fault == 'wrong' else ''}|{i}|{c.key}"
            out.append(replace(c, key=key, rank=i, curated=False, provenance=replace(c.provenance, source="dirty"),
                               claimed_label=label))
        return out

    def fetch(self, candidate: Candidate) -> Fetched:
        fault, other, _, key = candidate.key.split("|", 3)
        if fault == "fail":
            raise FetchError("download failed (timeout)")
        if fault == "empty":
            return Fetched(data=EMPTY_SVG, media_type="image/svg+xml")
        if fault == "wrong":
            cands = self.library.search(other, limit=1)
            key = cands[0].key if other != candidate.label and cands else key
            if other == candidate.label:
                return Fetched(data=EMPTY_SVG, media_type="image/svg+xml")
        return self.library._fetch(key)


def load_descriptions(n: int, library: EmbeddedLibrary) -> list[tuple[object, object]]:
    caps = [c["caption"] for c in json.loads(CAPTIONS.read_text(encoding="utf-8"))]
    out = []
    for desc in parse_descriptions(caps, pictured=frozenset(library.label_names())):
        if isinstance(desc, Exception) or not desc.entities:
            continue
        if not all(library.has_label(e.label) for e in desc.entities):
            continue
        try:
            layout = plan_layout(desc, seed=0, has_asset=library.has_label)
        except SketchbotError:
            continue
        out.append((desc, layout))
        if len(out) >= n:
            break
    return out


def run(name: str, model, sources_of, items, detector, args) -> dict[str, float]:
    ok, wall, modelled, events = 0, 0.0, 0.0, 0
    for k, (desc, layout) in enumerate(items):
        g = SceneGenerator(sources_of(), detector=detector, segmenter=AlphaSegmenter(), max_attempts=args.attempts,
                           retrieval_model=model,
                           max_events_per_object=args.budget)
        t = time.perf_counter()
        success = False
        try:
            scene = g.generate(layout, desc, seed=args.seed + k)
            success = not scene.missing
            events += len(scene.trace)
        except SupervisionError:
            success = False
        dt = time.perf_counter() - t
        wall += dt
        retrievals = sum(g.stats.attempts.values())
        modelled += dt + retrievals * args.latency + g.stats.fetch_failures * (args.timeout - args.latency)
        ok += success
    n = len(items)
    return {"name": name, "success": ok / n, "wall_ms": 1e3 * wall / n, "modelled_s": modelled / n,
            "events": events / n}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--n", type=int, default=128, help="descriptions (COCO captions whose objects have assets)")
    p.add_argument("--bad", type=float, default=0.4, help="fraction of bad results in the dirty source")
    p.add_argument("--hard", type=float, default=0.1, help="fraction of labels for which every result is bad")
    p.add_argument("--k", type=int, default=6, help="results per label in the dirty source")
    p.add_argument("--attempts", type=int, default=4, help="S1 attempt bound of the full supervisor")
    p.add_argument("--budget", type=int, default=400, help="event budget per object before a livelock is declared")
    p.add_argument("--latency", type=float, default=0.3, help="modelled seconds per retrieval")
    p.add_argument("--timeout", type=float, default=2.0, help="modelled seconds per failed download")
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args(argv)
    lib = EmbeddedLibrary.default()
    items = load_descriptions(args.n, lib)
    known = {FingerprintDetector.fingerprint(lib._fetch(a).data): asset.label for a, asset in lib.assets.items()}
    detector = FingerprintDetector(known)

    def dirty() -> list:
        return [DirtySource(lib, bad=args.bad, hard=args.hard, k=args.k, seed=args.seed)]

    def dirty_then_library() -> list:
        return [DirtySource(lib, bad=args.bad, hard=args.hard, k=args.k, seed=args.seed), lib]

    from app.scene.verified import CuratedDetector

    rows = [
        run("Full", retrieval_supervisor, dirty, items, detector, args),
        run("None-Cont", no_controllability, dirty, items, detector, args),
        run("None-Nonb", no_nonblocking, dirty, items, detector, args),
        run("Full + library", retrieval_supervisor, dirty_then_library, items, CuratedDetector(detector), args),
    ]
    print(f"{len(items)} descriptions (COCO val captions), dirty source: {args.bad:.0%} bad of {args.k} results per "
          f"label, {args.hard:.0%} of labels all bad, S1 bound {args.attempts}, livelock budget {args.budget} "
          "events/object")
    print(f"{'model':<16} {'success':>8} {'time (modelled)':>16} {'wall/scene':>11} {'events':>8} {'time/Full':>10}")
    full = rows[0]["modelled_s"]
    for r in rows:
        print(f"{r['name']:<16} {r['success']:>8.1%} {r['modelled_s']:>14.2f} s {r['wall_ms']:>8.1f} ms "
              f"{r['events']:>8.1f} {r['modelled_s'] / full:>9.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
