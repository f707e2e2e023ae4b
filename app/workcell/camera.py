"""Pictures of the workcell: RGB images from the engine's software renderer (pybullet's TinyRenderer, CPU only).

Named viewpoints look at the workspace (x ≈ 0.3 – 0.7 m in front of the robot) from where a person would stand:
``front`` from across the table, ``side`` from the robot's right, ``top`` from above. :func:`snapshot` returns
the picture as an array; :func:`write_png` writes it (the page's live picture, the tests' key moments).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image

from app.errors import SketchbotInputError
from app.workcell.engine import Vec3
from app.workcell.world import World

#: viewpoint -> (eye, look-at target, field of view in degrees)
VIEWS: dict[str, tuple[Vec3, Vec3, float]] = {
    "front": ((1.15, 0.55, 0.68), (0.45, 0.0, 0.22), 52.0),
    "side": ((0.5, -1.0, 0.55), (0.5, 0.0, 0.12), 50.0),
    "top": ((0.5, 0.0, 1.3), (0.5, 0.0, 0.0), 45.0),
    # close to the hand held at ~(0.5, 0, 0.35): the tactile scenarios' cylinder between the pads
    "gripper": ((0.78, -0.42, 0.46), (0.48, 0.0, 0.32), 34.0),
}
DEFAULT_SIZE = (320, 240)


def snapshot(world: World, view: str = "front", size: tuple[int, int] = DEFAULT_SIZE) -> np.ndarray:
    """An RGB picture (height × width × 3, uint8) of the workcell from a named viewpoint."""
    if view not in VIEWS:
        raise SketchbotInputError(f"unknown camera view {view!r}; known: {', '.join(VIEWS)}")
    width, height = size
    if not (16 <= width <= 1280 and 16 <= height <= 960):
        raise SketchbotInputError(f"camera size {width}×{height} is outside 16×16 … 1280×960")
    eye, target, fov = VIEWS[view]
    if view == "top":  # looking straight down: "up" in the picture is away from the robot (+x)
        return world.engine.render(width, height, eye, target, fov_deg=fov, up=(1.0, 0.0, 0.0))
    return world.engine.render(width, height, eye, target, fov_deg=fov)


def png_bytes(world: World, view: str = "front", size: tuple[int, int] = DEFAULT_SIZE) -> bytes:
    import io

    buf = io.BytesIO()
    Image.fromarray(snapshot(world, view, size)).save(buf, format="PNG")
    return buf.getvalue()


def write_png(world: World, path: str | Path, view: str = "front", size: tuple[int, int] = DEFAULT_SIZE) -> Path:
    """Write the picture as PNG (parent folders created); returns the path."""
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_bytes(png_bytes(world, view, size))
    return out
