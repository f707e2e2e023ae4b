"""Shared services, injected into routes with ``Depends``."""

from __future__ import annotations

from fastapi import Request

from app.api.service import SceneService
from app.settings import Settings


def get_service(request: Request) -> SceneService:
    return request.app.state.service


def get_settings(request: Request) -> Settings:
    return request.app.state.settings
