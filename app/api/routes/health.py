from __future__ import annotations

from fastapi import APIRouter, Depends

from app import __version__
from app.api.deps import get_service
from app.api.schemas import Health
from app.api.service import SceneService

router = APIRouter(tags=["health"])


@router.get("/api/health", response_model=Health)
def health(service: SceneService = Depends(get_service)) -> Health:
    return Health(status="ok", version=__version__, scenes=service.count_scenes())
