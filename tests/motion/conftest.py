from __future__ import annotations

import importlib
import importlib.util
import os
import shutil
import sys
from pathlib import Path
from types import ModuleType

import cv2
import numpy as np
import pytest


def _runs_with_dash_m(name: str) -> bool:
    """``python -m name`` would run: a module, or a package with a ``__main__.py`` (looked up on disk, so a
    top-level package is found without running its code)."""
    try:
        spec = importlib.util.find_spec(name)
    except ImportError:
        return False
    if spec is None:
        return False
    if spec.submodule_search_locations is None:
        return True
    return any((Path(where) / "__main__.py").is_file() for where in spec.submodule_search_locations)


def require_tool(name: str, *, program: bool = False) -> ModuleType | list[str]:
    """A declared dev tool a test needs: the module ``name``, imported; or with ``program`` the command that runs
    ``name`` as a separate program (on PATH, else ``python -m name``, found without importing it: rapidchecker
    is AGPL and only ever runs as a program). Missing, the test fails under ``CI=true`` (CI installs every
    declared tool, so a missing one is a broken set-up, not a reason to pass) and is skipped elsewhere."""
    if program:
        exe = shutil.which(name)
        if exe:
            return [exe]
        if _runs_with_dash_m(name):
            return [sys.executable, "-m", name]
    else:
        try:
            return importlib.import_module(name)
        except ImportError:
            pass
    reason = f"{name} is not installed" + (" as a program" if program else "")
    if os.environ.get("CI") == "true":
        pytest.fail(f"{reason}, and CI=true: a declared tool must be installed")
    pytest.skip(reason)


@pytest.fixture
def line_art() -> np.ndarray:
    """A 1188 x 840 px (4 px/mm, A4) raster of black lines ~3 px wide: a square, a circle, a T and a zig-zag."""
    img = np.full((840, 1188), 255, np.uint8)
    cv2.rectangle(img, (100, 100), (300, 300), 0, 3)
    cv2.circle(img, (600, 400), 120, 0, 3)
    cv2.line(img, (800, 100), (1100, 100), 0, 3)
    cv2.line(img, (950, 100), (950, 350), 0, 3)
    pts = np.array([[100, 600], [200, 700], [300, 600], [400, 700], [500, 600]], np.int32)
    cv2.polylines(img, [pts], False, 0, 3)
    return img
