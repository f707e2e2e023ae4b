from __future__ import annotations

from fastapi import APIRouter

from app import __version__
from app.api.deps import Service
from app.api.schemas import Health

router = APIRouter(tags=["health"])


@router.get("/api/health", response_model=Health)
def health(service: Service) -> Health:
    return Health(status="ok", version=__version__, scenes=service.count_scenes())
