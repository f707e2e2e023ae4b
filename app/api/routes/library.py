"""The embedded asset library: search by name, synonym or tag, and each asset with its licence."""

from __future__ import annotations

from fastapi import APIRouter, Path, Query
from fastapi.responses import FileResponse

from app.api.deps import Library
from app.api.schemas import AssetOut, LibrarySearch, Problem
from app.errors import NotFoundError
from app.scene.library import Asset, EmbeddedLibrary

router = APIRouter(prefix="/api/library", tags=["library"])
_ERRORS = {404: {"model": Problem, "content": {"application/problem+json": {}}},
           422: {"model": Problem, "content": {"application/problem+json": {}}}}
ASSET_ID = Path(pattern=r"^[A-Za-z0-9_.-]{1,100}$", description="Asset id")


def _out(asset: Asset) -> AssetOut:
    base = f"/api/library/{asset.id}"
    return AssetOut(
        id=asset.id, label=asset.label, labels=list(asset.labels), title=asset.title, source=asset.source,
        licence=asset.licence, author=asset.author or None, attribution=asset.attribution, url=asset.url,
        tags=list(asset.tags), links={"self": base, "line": f"{base}/line", "colour": f"{base}/colour"},
    )


def _asset(library: EmbeddedLibrary, asset_id: str) -> Asset:
    asset = library.assets.get(asset_id)
    if asset is None:
        raise NotFoundError(f"the library has no asset {asset_id!r}; search with /api/library/search?q=")
    return asset


@router.get("/search", response_model=LibrarySearch, responses=_ERRORS)
def search(
    library: Library,
    q: str = Query(min_length=1, max_length=200, description="Object name, synonym or tag"),
    limit: int = Query(20, ge=1, le=100),
) -> LibrarySearch:
    label = library.resolve(q)
    found = [library.assets[c.key] for c in library.search(q, limit)]
    return LibrarySearch(query=q, label=label, results=[_out(a) for a in found])


@router.get("/{asset_id}", response_model=AssetOut, responses=_ERRORS)
def asset(library: Library, asset_id: str = ASSET_ID) -> AssetOut:
    return _out(_asset(library, asset_id))


@router.get(
    "/{asset_id}/{kind}",
    response_class=FileResponse,
    responses={**_ERRORS, 200: {"content": {"image/svg+xml": {}, "image/png": {}}, "description": "The picture"}},
)
def asset_file(
    library: Library,
    kind: str = Path(pattern="^(line|colour)$", description="line: the black line art; colour: the preview"),
    asset_id: str = ASSET_ID,
) -> FileResponse:
    a = _asset(library, asset_id)
    path = library.root / (a.line_file if kind == "line" else a.colour_file)
    media = "image/svg+xml" if path.suffix == ".svg" else "image/png"
    return FileResponse(path, media_type=media)
