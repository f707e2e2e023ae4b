"""The embedded asset library: search, and each asset with its licence."""

from __future__ import annotations

from fastapi import APIRouter, Depends, Query

from app.api.deps import get_service
from app.api.schemas import AssetOut, LibrarySearch, Problem
from app.api.service import SceneService

router = APIRouter(prefix="/api/library", tags=["library"])
_ERRORS = {404: {"model": Problem, "content": {"application/problem+json": {}}},
           422: {"model": Problem, "content": {"application/problem+json": {}}}}


@router.get("/search", response_model=LibrarySearch, responses=_ERRORS)
def search(
    q: str = Query(min_length=1, max_length=200, description="Object name, synonym or tag"),
    limit: int = Query(20, ge=1, le=100),
    service: SceneService = Depends(get_service),
) -> LibrarySearch:
    results = service.pipeline.library.search(q, limit)
    return LibrarySearch(query=q, results=[AssetOut(**_asset_dict(a)) for a in results])


@router.get("/{asset_id}", response_model=AssetOut, responses=_ERRORS)
def asset(asset_id: str, service: SceneService = Depends(get_service)) -> AssetOut:
    return AssetOut(**_asset_dict(service.pipeline.library.asset(asset_id)))


def _asset_dict(asset: object) -> dict[str, object]:
    to_dict = getattr(asset, "to_dict", None)
    return to_dict() if callable(to_dict) else dict(asset)  # type: ignore[call-overload]
