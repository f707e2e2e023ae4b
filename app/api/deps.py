"""Shared services, injected into routes as named dependencies (``Annotated[..., Depends(...)]``)."""

from __future__ import annotations

from typing import Annotated

from fastapi import Depends, Request

from app.api.service import SceneService
from app.scene import EmbeddedLibrary
from app.settings import Settings


def get_service(request: Request) -> SceneService:
    return request.app.state.service


def get_library(request: Request) -> EmbeddedLibrary:
    return request.app.state.library


def get_settings(request: Request) -> Settings:
    return request.app.state.settings


Service = Annotated[SceneService, Depends(get_service)]
Library = Annotated[EmbeddedLibrary, Depends(get_library)]
