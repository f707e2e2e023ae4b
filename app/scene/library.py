"""The embedded asset library (``data/library``): curated OpenMoji / Abstract Scenes / sketchbot pictures.

An :class:`EmbeddedLibrary` is the offline, default :class:`~app.scene.sources.ImageSource`. Labels are
resolved through an SQLite FTS5 index (in memory) over names (label + synonyms) and tags, so "couch",
"sofa" and "settee" find the same asset and "puppy" finds a dog. Resolution order, so that a query never
drifts to an unrelated object ("hot dog" is not a dog):

1. exact label or synonym (also after undoing a plural: "puppies" -> "puppy");
2. FTS5 over names with every query word required, where the query's last word heads the label's name, that
   name is the shortest such and no other label's name is as short ("hydrant" -> fire hydrant, "cone" ->
   traffic cone; "board" is none of the boards, "ice" no ice cream);
3. the head noun (last word) exactly ("polar bear" -> bear, "sports car" -> car).

Nothing else is substituted: a label that does not resolve has no asset and is reported missing.
"""

from __future__ import annotations

import json
import re
import sqlite3
import threading
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache, lru_cache
from pathlib import Path

from app.scene.model import Provenance
from app.scene.render import SHARED_CUTOUTS, Cutout, rasterise
from app.scene.sources import Candidate, Fetched

DEFAULT_ROOT = Path(__file__).resolve().parents[2] / "data" / "library"

_WORD = re.compile(r"[a-z0-9]+")

# Bounds of the caches: a server lives long and sees every query users type, so nothing grows without end.
#: Resolved queries kept per library (a label or None each: a few hundred bytes).
RESOLVE_CACHE_SIZE = 4096
#: Assets' file bytes kept per library (a few KiB to a few hundred KiB each); a scene uses a handful.
FETCH_CACHE_SIZE = 128
#: Backgrounds' file bytes kept per process (one per context and library folder).
BACKGROUND_CACHE_SIZE = 16


def _norm(text: str) -> str:
    return " ".join(_WORD.findall(text.lower().replace("_", " ")))


def _singulars(word: str) -> list[str]:
    """Candidate singular forms of an English plural (tried in order; the word itself first)."""
    out = [word]
    if word.endswith("ies") and len(word) > 4:
        out.append(word[:-3] + "y")
    if word.endswith(("ches", "shes", "xes", "ses", "zes", "oes")):
        out.append(word[:-2])
    if word.endswith("ves") and len(word) > 4:
        out += [word[:-3] + "f", word[:-3] + "fe"]
    if word.endswith("s") and not word.endswith("ss"):
        out.append(word[:-1])
    irregular = {"mice": "mouse", "geese": "goose", "people": "person", "men": "man", "women": "woman",
                 "children": "child", "feet": "foot", "teeth": "tooth", "oxen": "ox"}
    if word in irregular:
        out.append(irregular[word])
    return out


@dataclass(frozen=True)
class Asset:
    """One curated picture of the library (an entry of library.json)."""

    id: str
    labels: tuple[str, ...]
    rank: int
    title: str
    source: str
    licence: str
    author: str
    attribution: str
    url: str | None
    tags: tuple[str, ...]
    line_file: str
    colour_file: str
    format: str  # "svg" or "png"
    box: tuple[float, float, float, float]
    facing: str | None = None  # "left" / "right": the way the subject looks or travels as drawn; None: no side
    scale: float = 1.0  # the share of the layout box the picture is drawn at (a picture of a head alone: 0.5)
    # A picture of a person in a pose ("seated", "lying"), offered by ``posed`` and never by ``search``; None: ordinary.
    pose: str | None = None
    # Seated pictures: the point (x, y), in the units of ``box``, where the figure rests on its seat (the
    # underside of the buttocks at the seat bone), and the height the same figure has standing, so the picture
    # is drawn at the size of the person's standing layout box (scale = standing box height / stature).
    hip: tuple[float, float] | None = None
    stature: float | None = None
    # Seats and mounts: the top of the surface one sits on as drawn, (x0, x1, y) in the units of ``box``.
    seat: tuple[float, float, float] | None = None
    # Vehicles one rides inside: the inside of each pane a passenger is seen through, (x, y, w, h) in the units
    # of ``box``, left to right (a vehicle seen from the front: its windscreen); None: no windows recorded.
    windows: tuple[tuple[float, float, float, float], ...] | None = None

    @property
    def label(self) -> str:
        return self.labels[0]

    @property
    def aspect(self) -> float:
        return self.box[2] / self.box[3]

    def provenance(self) -> Provenance:
        return Provenance(source=self.source, asset_id=self.id, title=self.title, licence=self.licence,
                          attribution=self.attribution, url=self.url, author=self.author)


class EmbeddedLibrary:
    """The bundled library: an :class:`~app.scene.sources.ImageSource` that needs no network.

    >>> lib = EmbeddedLibrary.default()
    >>> lib.resolve("settee"), lib.resolve("puppies")
    ('sofa', 'dog')
    """

    name = "library"

    def __init__(
        self,
        root: Path | str = DEFAULT_ROOT,
        *,
        resolve_cache_size: int = RESOLVE_CACHE_SIZE,
        fetch_cache_size: int = FETCH_CACHE_SIZE,
    ) -> None:
        self.root = Path(root)
        index_path = self.root / "library.json"
        if not index_path.is_file():
            raise FileNotFoundError(f"no library index at {index_path} (run scripts/import_library.py)")
        index = json.loads(index_path.read_text(encoding="utf-8"))
        self.labels: dict[str, dict] = index["labels"]
        self.assets: dict[str, Asset] = {}
        self._by_label: dict[str, list[Asset]] = {}
        self._posed: dict[tuple[str, str], list[Asset]] = {}  # (label, pose) -> its posed pictures
        for a in index["assets"]:
            asset = Asset(
                id=a["id"], labels=tuple(a["labels"]), rank=int(a["rank"]), title=a["title"], source=a["source"],
                licence=a["licence"], author=a.get("author") or "", attribution=a["attribution"], url=a.get("url"),
                tags=tuple(a.get("tags", ())), line_file=a["files"]["line"], colour_file=a["files"]["colour"],
                format=a["format"], box=_floats(a["box"]),  # type: ignore[arg-type]
                facing=a.get("facing"), scale=float(a.get("scale", 1.0)), pose=a.get("pose"),
                hip=_floats(a.get("hip")), stature=float(a["stature"]) if a.get("stature") is not None else None,
                seat=_floats(a.get("seat")),
                windows=_rects(a.get("windows")),
            )
            self.assets[asset.id] = asset
            for lab in asset.labels:
                # posed pictures stay out of the ordinary lists: a standing or unspecified person is never
                # drawn seated, and change_img walks the standing pictures only
                if asset.pose is None:
                    self._by_label.setdefault(lab, []).append(asset)
                else:
                    self._posed.setdefault((lab, asset.pose), []).append(asset)
        for lst in (*self._by_label.values(), *self._posed.values()):
            lst.sort(key=lambda a: (a.rank, a.id))
        self.backgrounds: dict[str, dict] = index.get("backgrounds", {})
        self._names: dict[str, str] = {}
        self._names_of: dict[str, list[str]] = {}
        for lab, info in self.labels.items():
            if lab not in self._by_label:
                continue
            for n in [lab, *info.get("synonyms", ())]:
                self._names.setdefault(_norm(n), lab)
                self._names_of.setdefault(lab, []).append(_norm(n))
        self._lock = threading.Lock()
        self._db = self._build_index()
        self._cutouts = SHARED_CUTOUTS  # the process's one cut-out cache (content-addressed, bounded by bytes)
        # per instance, so a library's caches go with it (a @cache on a method keeps every instance alive)
        self._resolve_cached = lru_cache(maxsize=resolve_cache_size)(self._resolve)
        self._fetch = lru_cache(maxsize=fetch_cache_size)(self._read_asset)

    @classmethod
    @cache
    def default(cls) -> EmbeddedLibrary:
        """The repository's ``data/library``, loaded once per process."""
        return cls(DEFAULT_ROOT)

    # ------------------------------------------------------------------ index
    def _build_index(self) -> sqlite3.Connection:
        db = sqlite3.connect(":memory:", check_same_thread=False)
        db.execute("CREATE VIRTUAL TABLE labels USING fts5(label UNINDEXED, names, tags, tokenize='porter')")
        rows = []
        for lab, info in self.labels.items():
            if lab not in self._by_label:
                continue
            names = " ; ".join([lab, *info.get("synonyms", ())])
            tags = set(info.get("tags", ()))
            for a in self._by_label[lab]:
                tags.update(a.tags)
            rows.append((lab, names, " ".join(sorted(tags))))
        db.executemany("INSERT INTO labels(label, names, tags) VALUES (?, ?, ?)", rows)
        return db

    def _fts(self, column: str, words: Sequence[str], limit: int) -> list[str]:
        if not words:
            return []
        query = " AND ".join(f'{column}:"{w}"' for w in words)
        with self._lock:
            rows = self._db.execute(
                "SELECT label FROM labels WHERE labels MATCH ? ORDER BY bm25(labels, 0.0, 10.0, 1.0), label LIMIT ?",
                (query, limit),
            ).fetchall()
        return [r[0] for r in rows]

    def _fts_named(self, modifiers: Sequence[str], head: str) -> str | None:
        """The label whose name, found by FTS5 over names, has ``head`` as its own head noun (or is one word that
        stems like it: "benching") with every modifier word, the fewest words of such names, and no other label's
        name ties with it; None when there is no such label.

        The word must head the name: a query word that only modifies a name names something else ("cop" is no
        cop car, "ice" no ice cream, "pot" no potted plant). Of the names it heads, the shortest is the closest
        ("cone": the traffic cone, not the ice cream cone), and a head that several labels' names share as
        closely is no one of them ("board": surf board, snow board, cutting board; reported missing rather
        than drawn as the first board found)."""
        closest: dict[str, int] = {}
        for label in self._fts("names", [*modifiers, head], 10):
            for name in self._names_of.get(label, ()):
                parts = name.split()
                # a one-word name may differ from the query by the stemmer's ending only ("benching")
                one_stem = len(parts) == 1 and min(len(name), len(head)) >= 4 and (
                    head.startswith(name) or name.startswith(head))
                if (parts[-1] == head or one_stem) and all(m in parts[:-1] for m in modifiers):
                    closest[label] = min(closest.get(label, len(parts)), len(parts))
        fewest = min(closest.values(), default=0)
        labels = [label for label, n in closest.items() if n == fewest]
        return labels[0] if len(labels) == 1 else None

    def resolve(self, query: str) -> str | None:
        """The library label a word or phrase names, or None (see the module docstring for the order)."""
        return self._resolve_cached(_norm(query))

    def _resolve(self, q: str) -> str | None:
        if not q:
            return None
        words = q.split()
        for last in _singulars(words[-1]):
            hit = self._names.get(" ".join([*words[:-1], last]))
            if hit:
                return hit
        for last in _singulars(words[-1]):
            hit = self._fts_named(words[:-1], last)
            if hit:
                return hit
        if len(words) > 1:
            for last in _singulars(words[-1]):
                hit = self._names.get(last)
                if hit:
                    return hit
        return None

    def has_label(self, label: str) -> bool:
        return self.resolve(label) is not None

    def label_names(self) -> list[str]:
        """Every label that has at least one asset."""
        return sorted(self._by_label)

    def related(self, tag: str, limit: int = 20) -> list[str]:
        """Labels carrying a tag ("furniture", "animal", ...), via the FTS index."""
        return self._fts("tags", [_norm(tag)], limit) if _norm(tag) else []

    # ------------------------------------------------------------------ ImageSource
    def search(self, label: str, limit: int = 8, properties: Sequence[str] = ()) -> list[Candidate]:
        """Candidates for a label in rank order (the curated default first); [] for an unknown label.

        ``properties`` do not filter (colour is applied by tinting); they are accepted for the protocol.
        """
        lab = self.resolve(label)
        if lab is None:
            return []
        return [self.candidate(a, lab) for a in self._by_label[lab][:limit]]

    def posed(self, label: str, pose: str) -> list[Asset]:
        """The pictures in pose ``pose`` ("seated", "lying") of the label ``label`` resolves to, in rank order.

        [] for an unknown label or one without such pictures; ``candidate(asset, label)`` makes them candidates.
        """
        lab = self.resolve(label)
        return list(self._posed.get((lab, pose), ())) if lab is not None else []

    def candidate(self, asset: Asset, label: str | None = None) -> Candidate:
        media = "image/svg+xml" if asset.format == "svg" else "image/png"
        return Candidate(label=label or asset.label, key=asset.id, rank=asset.rank, provenance=asset.provenance(),
                         media_type=media, claimed_label=asset.label, curated=True)

    def fetch(self, candidate: Candidate) -> Fetched:
        return self._fetch(candidate.key)

    def _read_asset(self, asset_id: str) -> Fetched:
        """An asset's files, read; called through the bounded ``self._fetch`` cache."""
        a = self.assets[asset_id]
        media = "image/svg+xml" if a.format == "svg" else "image/png"
        return Fetched(
            data=(self.root / a.colour_file).read_bytes(), media_type=media,
            line_data=(self.root / a.line_file).read_bytes(), line_media_type=media,
            box=a.box if a.format == "svg" else None, stroke_units=2.0 if a.format == "svg" else None,
        )

    def cache_sizes(self) -> dict[str, int]:
        """Entries held by this library's caches, by cache (the cut-outs' cache bounds itself)."""
        return {"resolve": self._resolve_cached.cache_info().currsize, "fetch": self._fetch.cache_info().currsize}

    def cutout(self, asset_id: str, width: int, height: int) -> Cutout:
        """The asset rendered at width x height px (cached)."""
        return self._cutouts.get(asset_id, self._fetch(asset_id), width, height)

    # ------------------------------------------------------------------ backgrounds
    def background(self, context: str, width: int, height: int) -> tuple[Provenance, Cutout] | None:
        """The context's sparse line-art background at the canvas size, or None for an unknown context."""
        info = self.backgrounds.get(context)
        if info is None:
            return None
        key = info["id"]
        fetched = _background_fetched(self.root, info["files"]["colour"], info["files"]["line"])
        cut = self._cutouts.get(key, fetched, width, height)
        prov = Provenance(source=info["source"], asset_id=key, title=info["title"], licence=info["licence"],
                          attribution=info["attribution"], author=info.get("author"))
        return prov, cut


def _floats(values: Sequence[float] | None) -> tuple[float, ...] | None:
    return tuple(float(v) for v in values) if values is not None else None  # type: ignore[return-value]


def _rects(values: Sequence[Sequence[float]] | None) -> tuple[tuple[float, float, float, float], ...] | None:
    return tuple(_floats(r) for r in values) if values is not None else None  # type: ignore[misc]


@lru_cache(maxsize=BACKGROUND_CACHE_SIZE)
def _background_fetched(root: Path, colour: str, line: str) -> Fetched:
    return Fetched(data=(root / colour).read_bytes(), media_type="image/svg+xml",
                   line_data=(root / line).read_bytes(), line_media_type="image/svg+xml", box=None)


__all__ = ["Asset", "EmbeddedLibrary", "rasterise"]
