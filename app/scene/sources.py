"""Image sources behind one small protocol (issue 6): search by label and properties, fetch bytes.

Every source (the embedded library, a user folder, later the web sources) returns :class:`Candidate`
records carrying their :class:`~app.scene.model.Provenance`, and :meth:`ImageSource.fetch` returns a
:class:`Fetched` picture. The scene generator treats all sources alike: it walks the candidates in rank
order under the retrieval supervisor S1 (retrieve_img / change_img).
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol, runtime_checkable

from app.scene.model import Provenance


@dataclass(frozen=True)
class Candidate:
    """One picture a source offers for a label, in the source's rank order.

    ``claimed_label`` is what the source says the picture shows (a web title, a library label);
    detection checks it. ``curated`` pictures were verified by hand (the embedded library), so their
    detection is the label match itself. ``key`` locates the picture inside its source.
    """

    label: str
    key: str
    rank: int
    provenance: Provenance
    media_type: str
    claimed_label: str
    curated: bool = False


@dataclass(frozen=True)
class Fetched:
    """The bytes of a picture: ``data`` is the colour image (its alpha is the silhouette when it has one);
    ``line_data`` an optional black line-art version (library assets ship one); ``box`` the content box
    (x, y, w, h) in the image's own units (viewBox units for SVG, pixels for raster images);
    ``stroke_units`` the nominal width of its black strokes in viewBox units (2 for OpenMoji-style art),
    which lets the renderer keep drawn lines near one pen width whatever the object's size."""

    data: bytes
    media_type: str
    line_data: bytes | None = None
    line_media_type: str | None = None
    box: tuple[float, float, float, float] | None = None
    stroke_units: float | None = None


class FetchError(Exception):
    """A picture could not be fetched or decoded (network error, size cap, hostile content...).

    Not a user error: the generator treats it as a negative detection and changes the image."""


@runtime_checkable
class ImageSource(Protocol):
    """Where pictures come from. ``search`` never raises for an unknown label (it returns [])."""

    name: str

    def search(self, label: str, limit: int = 8, properties: Sequence[str] = ()) -> list[Candidate]: ...

    def fetch(self, candidate: Candidate) -> Fetched: ...


IMAGE_SUFFIXES = {".png": "image/png", ".jpg": "image/jpeg", ".jpeg": "image/jpeg", ".webp": "image/webp",
                  ".gif": "image/gif", ".svg": "image/svg+xml"}
#: Largest file a folder source reads (bytes).
MAX_FOLDER_FILE_BYTES = 20_000_000


class FolderSource:
    """A user folder of pictures: ``dog.png``, ``dog-2.jpg``, ``dog_3.webp`` or ``dog/anything.png`` are pictures
    of a dog. ``resolve`` maps a file's name to a library label (so ``puppy.png`` serves "dog"); files are
    ranked by name. The pictures are not curated: S1 detects and segments them like web images."""

    name = "folder"

    def __init__(self, root: Path | str, resolve: Callable[[str], str | None] | None = None) -> None:
        self.root = Path(root)
        if not self.root.is_dir():
            raise FileNotFoundError(f"image folder {self.root} does not exist")
        self.resolve = resolve or (lambda s: s.lower().strip() or None)

    def _label_of(self, path: Path) -> str | None:
        stem = path.parent.name if path.parent != self.root else re.sub(r"[-_ ]*\d+$", "", path.stem)
        return self.resolve(stem.replace("_", " ").replace("-", " "))

    def _files(self) -> list[Path]:
        files = [p for p in self.root.rglob("*") if p.is_file() and p.suffix.lower() in IMAGE_SUFFIXES]
        return sorted(files, key=lambda p: str(p.relative_to(self.root)))

    def search(self, label: str, limit: int = 8, properties: Sequence[str] = ()) -> list[Candidate]:
        want = self.resolve(label)
        if want is None:
            return []
        out = []
        for p in self._files():
            if self._label_of(p) != want:
                continue
            rel = str(p.relative_to(self.root))
            prov = Provenance(source="folder", asset_id=rel, title=p.stem, licence="user-provided",
                              attribution=f"user picture {rel}", url=None, author=None)
            out.append(Candidate(label=want, key=rel, rank=len(out), provenance=prov,
                                 media_type=IMAGE_SUFFIXES[p.suffix.lower()], claimed_label=want))
            if len(out) >= limit:
                break
        return out

    def fetch(self, candidate: Candidate) -> Fetched:
        path = (self.root / candidate.key).resolve()
        if self.root.resolve() not in path.parents:
            raise FetchError(f"refused {candidate.key!r}: outside the image folder")
        try:
            size = path.stat().st_size
            if size > MAX_FOLDER_FILE_BYTES:
                raise FetchError(f"{candidate.key}: {size} bytes exceeds the cap of {MAX_FOLDER_FILE_BYTES}")
            return Fetched(data=path.read_bytes(), media_type=candidate.media_type)
        except OSError as exc:
            raise FetchError(f"cannot read {candidate.key}: {exc}") from exc
