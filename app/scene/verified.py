"""The verified local library (section 4.4.3) and the detection / segmentation protocols behind S1.

Images that pass S1 (retrieve_img -> detect -> compare -> affirmative -> segment -> save) are saved here
with their cut-out and provenance, and S2 takes them from here. :class:`MemoryVerifiedLibrary` keeps them
for the life of a generator; :class:`SqliteVerifiedLibrary` keeps them on disk (SQLite + files) across
scenes and processes, and :class:`app.store.postgres_verified.PostgresVerifiedLibrary` in PostgreSQL across
nodes (selected with the scene store, ``SKETCHBOT_STORE``), behind the same :class:`VerifiedLibrary` protocol.

Detection for curated library assets is the label match itself (they were verified by hand when the
library was curated); :class:`FingerprintDetector` recognises pictures of the embedded library by content
(used for library-derived "dirty" sources); other detectors plug in through :class:`Detector`.
"""

from __future__ import annotations

import hashlib
import json
import os
import sqlite3
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

from app.scene.model import Provenance
from app.scene.sources import Candidate, Fetched


@dataclass(frozen=True)
class Detection:
    """What a detector saw in a picture: the object labels found (library vocabulary)."""

    labels: tuple[str, ...]
    verified: bool = True  # False when the verdict comes from a weak method (e.g. title only)


@dataclass(frozen=True)
class VerifiedImage:
    """An image that passed S1 for ``label``: the cut-out picture (alpha = object mask) and its origin."""

    label: str
    candidate: Candidate
    fetched: Fetched
    verified: bool = True

    @property
    def key(self) -> str:
        return self.candidate.key


class Detector(Protocol):
    def detect(self, label: str, candidate: Candidate, fetched: Fetched) -> Detection: ...


class Segmenter(Protocol):
    """Cuts the object out of a picture: returns the picture with alpha = the object's mask."""

    def segment(self, label: str, candidate: Candidate, fetched: Fetched) -> tuple[Fetched, bool]: ...


class VerifiedLibrary(Protocol):
    def find(self, label: str, key: str) -> VerifiedImage | None: ...

    def images(self, label: str) -> list[VerifiedImage]: ...

    def save(self, image: VerifiedImage) -> None: ...


class MemoryVerifiedLibrary:
    """In-process verified library: label -> images in the order they were saved."""

    def __init__(self) -> None:
        self._by_label: dict[str, dict[str, VerifiedImage]] = {}

    def find(self, label: str, key: str) -> VerifiedImage | None:
        return self._by_label.get(label, {}).get(key)

    def images(self, label: str) -> list[VerifiedImage]:
        return list(self._by_label.get(label, {}).values())

    def save(self, image: VerifiedImage) -> None:
        self._by_label.setdefault(image.label, {})[image.key] = image

    def __len__(self) -> int:
        return sum(len(v) for v in self._by_label.values())


class CuratedDetector:
    """Detection for curated pictures: the hand-verified label. Non-curated pictures fall to ``fallback``
    (or are reported as showing nothing when there is none)."""

    def __init__(self, fallback: Detector | None = None) -> None:
        self.fallback = fallback

    def detect(self, label: str, candidate: Candidate, fetched: Fetched) -> Detection:
        if candidate.curated:
            return Detection(labels=(candidate.claimed_label,))
        if self.fallback is not None:
            return self.fallback.detect(label, candidate, fetched)
        return Detection(labels=())


class FingerprintDetector:
    """Recognises pictures of a known set (e.g. the embedded library) by a hash of their bytes.

    ``known`` maps sha256(picture bytes) -> label. Anything else shows no known object.
    """

    def __init__(self, known: dict[str, str]) -> None:
        self.known = known

    @staticmethod
    def fingerprint(data: bytes) -> str:
        return hashlib.sha256(data).hexdigest()

    def detect(self, label: str, candidate: Candidate, fetched: Fetched) -> Detection:
        hit = self.known.get(self.fingerprint(fetched.data))
        return Detection(labels=(hit,) if hit else ())


class AlphaSegmenter:
    """Segmentation by the picture's own alpha (library assets are cut out already): identity."""

    def segment(self, label: str, candidate: Candidate, fetched: Fetched) -> tuple[Fetched, bool]:
        return fetched, True


def compare_labels(wanted: str, detection: Detection, same: Callable[[str, str], bool]) -> bool:
    """δ compare(obj1, obj2): does the detection contain the wanted object's category?"""
    return any(same(wanted, d) for d in detection.labels)


def candidate_to_dict(c: Candidate) -> dict[str, object]:
    """A candidate as stored by a persistent verified library (JSON)."""
    return {"label": c.label, "key": c.key, "rank": c.rank, "provenance": c.provenance.to_dict(),
            "media_type": c.media_type, "claimed_label": c.claimed_label, "curated": c.curated}


def image_from_parts(
    label: str, candidate: dict[str, Any], data: bytes, media_type: str, line_data: bytes | None,
    line_media_type: str | None, box: list[float] | None, stroke_units: float | None, verified: bool,
) -> VerifiedImage:
    """The image a persistent verified library's row stands for (the inverse of :func:`candidate_to_dict` and
    the picture's columns)."""
    c = dict(candidate)
    prov = Provenance(**c.pop("provenance"))
    fetched = Fetched(data=data, media_type=media_type, line_data=line_data, line_media_type=line_media_type,
                      box=tuple(box) if box else None, stroke_units=stroke_units)  # type: ignore[arg-type]
    return VerifiedImage(label=label, candidate=Candidate(provenance=prov, **c), fetched=fetched, verified=verified)


class SqliteVerifiedLibrary:
    """The verified local library on disk: an SQLite index plus content-addressed picture files.

    ``root/verified.sqlite`` holds one row per (label, picture key) with the provenance and the verdict;
    ``root/images/<sha256>`` the cut-out bytes (alpha = the object's mask) and line art. Reused across
    scenes and processes; safe to share between threads of one process.
    """

    def __init__(self, root: Path | str) -> None:
        self.root = Path(root)
        (self.root / "images").mkdir(parents=True, exist_ok=True)
        self._lock = threading.Lock()
        self._db = sqlite3.connect(self.root / "verified.sqlite", check_same_thread=False)
        with self._lock, self._db:
            self._db.execute(
                "CREATE TABLE IF NOT EXISTS images (label TEXT NOT NULL, key TEXT NOT NULL, candidate TEXT NOT NULL, "
                "media_type TEXT NOT NULL, data_sha TEXT NOT NULL, line_media_type TEXT, line_sha TEXT, box TEXT, "
                "stroke_units REAL, verified INTEGER NOT NULL, saved REAL NOT NULL, PRIMARY KEY (label, key))"
            )

    def _put(self, data: bytes) -> str:
        sha = hashlib.sha256(data).hexdigest()
        path = self.root / "images" / sha
        if not path.exists():
            # a temporary file of this writer's own: two generations saving one picture at once each rename theirs
            tmp = path.with_name(f"{sha}.{os.getpid()}.{threading.get_ident()}.tmp")
            tmp.write_bytes(data)
            tmp.replace(path)
        return sha

    def _get(self, sha: str) -> bytes:
        return (self.root / "images" / sha).read_bytes()

    def save(self, image: VerifiedImage) -> None:
        f = image.fetched
        data_sha = self._put(f.data)
        line_sha = self._put(f.line_data) if f.line_data is not None else None
        cand = candidate_to_dict(image.candidate)
        with self._lock, self._db:
            self._db.execute(
                "INSERT OR REPLACE INTO images VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                (image.label, image.key, json.dumps(cand), f.media_type, data_sha, f.line_media_type, line_sha,
                 json.dumps(list(f.box)) if f.box is not None else None, f.stroke_units, int(image.verified),
                 time.time()),
            )

    def _row(self, row: tuple) -> VerifiedImage:
        label, _key, cand, media, data_sha, line_media, line_sha, box, stroke, verified = row
        return image_from_parts(label, json.loads(cand), self._get(data_sha), media,
                                self._get(line_sha) if line_sha else None, line_media,
                                json.loads(box) if box else None, stroke, bool(verified))

    _COLS = "label, key, candidate, media_type, data_sha, line_media_type, line_sha, box, stroke_units, verified"

    def find(self, label: str, key: str) -> VerifiedImage | None:
        with self._lock:
            row = self._db.execute(f"SELECT {self._COLS} FROM images WHERE label = ? AND key = ?",
                                   (label, key)).fetchone()
        return self._row(row) if row else None

    def images(self, label: str) -> list[VerifiedImage]:
        with self._lock:
            rows = self._db.execute(f"SELECT {self._COLS} FROM images WHERE label = ? ORDER BY saved, key",
                                    (label,)).fetchall()
        return [self._row(r) for r in rows]

    def __len__(self) -> int:
        with self._lock:
            return int(self._db.execute("SELECT COUNT(*) FROM images").fetchone()[0])

    def close(self) -> None:
        self._db.close()
