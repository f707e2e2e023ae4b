"""Shared fixtures. ``shared_dir`` is the read-only ../shared folder beside the checkout (CI lays a
copy there); set SKETCHBOT_SHARED_DIR to point elsewhere."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
SHARED_DIR = Path(os.environ.get("SKETCHBOT_SHARED_DIR", ROOT.parent / "shared"))


@pytest.fixture(scope="session")
def shared_dir() -> Path:
    if not (SHARED_DIR / "data").is_dir():
        pytest.fail(f"shared data not found at {SHARED_DIR}; set SKETCHBOT_SHARED_DIR")
    return SHARED_DIR
