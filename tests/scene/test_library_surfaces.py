"""The surfaces of dishes, trays, cutting boards and bridges (issue 12, "Support relations put the object's base on
the support's top surface"): each picture records the face or the deck it shows, as a seat records its seat, below
the back rim or the railing that is the top of the picture, so that what is on it rests there."""

from __future__ import annotations

import io

import numpy as np
import pytest
import resvg_py
from PIL import Image

from app.scene import EmbeddedLibrary
from app.scene.library import Asset
from tests.scene.test_library_poses import SURFACE_LABELS

PX = 10  # rendered pixels per file unit


def _pictures(library: EmbeddedLibrary, label: str) -> list[Asset]:
    return [library.assets[c.key] for c in library.search(label, limit=50)]


def _silhouette(library: EmbeddedLibrary, asset: Asset) -> np.ndarray:
    """The picture's colour and line art together as a boolean mask, PX pixels per file unit (72-unit svgs)."""
    assert asset.format == "svg"
    mask = np.zeros((72 * PX, 72 * PX), dtype=bool)
    for f in (asset.line_file, asset.colour_file):
        png = resvg_py.svg_to_bytes(svg_path=str(library.root / f), width=72 * PX, height=72 * PX)
        mask |= np.asarray(Image.open(io.BytesIO(bytes(png))).convert("RGBA"))[:, :, 3] > 100
    return mask


@pytest.mark.parametrize("label", SURFACE_LABELS)
def test_every_picture_of_a_dish_board_or_bridge_records_its_surface(library: EmbeddedLibrary, label: str) -> None:
    pictures = _pictures(library, label)
    assert len(pictures) == 3  # the third pictures too
    for a in pictures:
        assert a.seat is not None, a.id
        x0, x1, y = a.seat
        bx, by, bw, bh = a.box
        assert bx <= x0 < x1 <= bx + bw and by <= y <= by + bh, (a.id, a.seat, a.box)


@pytest.mark.parametrize("label", SURFACE_LABELS)
def test_a_surface_lies_on_the_drawn_face_below_the_top_of_the_picture(library: EmbeddedLibrary,
                                                                       label: str) -> None:
    # Across the span the line is on the drawing (not in the air beside a dish, nor in a bridge's arch), 15 % of
    # the picture's height or more below its top there (the back rim, the railing), and the picture goes on below
    # it (the front rim, the dish's side, the deck's face): a thing's foot on it is on the face, not on an edge.
    for a in _pictures(library, label):
        sil = _silhouette(library, a)
        x0, x1, y = a.seat  # type: ignore[misc]
        row = int(y * PX)
        for x in np.linspace(x0, x1, 9)[1:-1]:
            col = sil[:, int(x * PX)]
            assert col[row], (a.id, x)
            top, bottom = np.flatnonzero(col)[[0, -1]] / PX
            assert y - top >= 0.15 * a.box[3], (a.id, x, top)
            assert bottom - y >= 0.05 * a.box[3], (a.id, x, bottom)
