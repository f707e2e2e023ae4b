"""The windows of the vehicles one rides inside (issue 12): the panes the scene shows an occupant through."""

from __future__ import annotations

import io
import math
from pathlib import Path

import numpy as np
import resvg_py
from PIL import Image

from app.scene import EmbeddedLibrary
from app.scene.library import Asset
from tests.scene.scene_inputs import one_picture_library

PX = 10  # rendered pixels per file unit: a quarter-unit edge is 2-3 pixels

#: Words for the vehicles a person rides inside; the labels they resolve to are the ones with windows.
RIDDEN_INSIDE = ("car", "taxi", "police car", "bus", "truck", "van", "train", "tram", "ambulance", "fire truck",
                 "tractor", "jeep", "suv")

#: Pictures of those labels that show no pane one could see a person through.
WITHOUT_WINDOWS = {
    "openmoji-1F3CE",  # the racing car: an open cockpit, the driver's helmet drawn in it, no glass
}

#: The fills OpenMoji gives glass: light blue and its darker shade (the tram's windscreen has both), dark grey
#: (tinted glass), white (the tractor's cab) and black (the steam locomotive's cab window).
GLASS = {(0x92, 0xD3, 0xF5), (0x61, 0xB2, 0xE4), (0x3F, 0x3F, 0x3F), (0xFF, 0xFF, 0xFF), (0, 0, 0)}


def _labels(library: EmbeddedLibrary) -> list[str]:
    return sorted({lab for w in RIDDEN_INSIDE if (lab := library.resolve(w)) is not None})


def _pictures(library: EmbeddedLibrary, label: str) -> list[Asset]:
    return [library.assets[c.key] for c in library.search(label, limit=50)]


def _vehicles(library: EmbeddedLibrary) -> list[Asset]:
    return [a for lab in _labels(library) for a in _pictures(library, lab)]


def _render(library: EmbeddedLibrary, path: str) -> np.ndarray:
    png = resvg_py.svg_to_bytes(svg_path=str(library.root / path), width=72 * PX, height=72 * PX)
    return np.asarray(Image.open(io.BytesIO(bytes(png))).convert("RGBA")).astype(int)


def test_the_vehicle_labels_are_the_expected_ones(library: EmbeddedLibrary) -> None:
    # the library has no jeep or suv label (the sport utility vehicle is a car's picture), and a van is a truck
    assert set(_labels(library)) == {"ambulance", "bus", "car", "fire engine", "police car", "tractor", "train",
                                     "tram", "truck", "taxi"}


def test_every_vehicle_picture_has_windows_inside_its_box(library: EmbeddedLibrary) -> None:
    vehicles = _vehicles(library)
    assert len(vehicles) >= 20
    for a in vehicles:
        if a.id in WITHOUT_WINDOWS:
            assert a.windows is None, a.id
            continue
        assert a.windows, a.id
        assert len(a.windows) <= 8, a.id
        bx, by, bw, bh = a.box
        for x, y, w, h in a.windows:
            assert w > 0 and h > 0, (a.id, (x, y, w, h))
            assert bx <= x and x + w <= bx + bw and by <= y and y + h <= by + bh, (a.id, (x, y, w, h), a.box)
        xs = [r[0] for r in a.windows]
        assert xs == sorted(xs), a.id  # left to right
        for (x0, _, w0, _), (x1, _, _, _) in zip(a.windows, a.windows[1:], strict=False):
            assert x0 + w0 <= x1, a.id  # side by side, not overlapping


def test_a_window_lies_on_glass(library: EmbeddedLibrary) -> None:
    # Rendered, most of a window's rectangle is one glass fill inside the silhouette, not the frame's line ink
    # nor the body's paint around the pane.
    for a in _vehicles(library):
        if a.windows is None:
            continue
        assert a.format == "svg"
        colour = _render(library, a.colour_file)
        ink = _render(library, a.line_file)[:, :, 3] > 100
        for rect in a.windows:
            # the pixels wholly inside the rectangle (an edge on a quarter unit falls mid-pixel)
            x0, y0 = math.ceil(rect[0] * PX), math.ceil(rect[1] * PX)
            x1, y1 = math.floor((rect[0] + rect[2]) * PX), math.floor((rect[1] + rect[3]) * PX)
            region = colour[y0:y1, x0:x1]
            rgb = [tuple(int(c) for c in p) for p in region[:, :, :3].reshape(-1, 3)]
            fill = max(set(rgb), key=rgb.count)
            assert fill in GLASS, (a.id, rect, fill)
            # a pane drawn in two shades of glass (a reflection across the tram's windscreen) is glass in both
            glass = np.zeros(region.shape[:2], bool)
            for shade in GLASS:
                glass |= np.abs(region[:, :, :3] - np.array(shade)).max(axis=2) <= 6
            pane = glass & (region[:, :, 3] > 250) & ~ink[y0:y1, x0:x1]
            assert pane.mean() >= 0.8, (a.id, rect, float(pane.mean()))
            # and no edge runs over the frame: the quarter unit along each edge is glass too
            q = PX // 4
            for side, strip in (("left", pane[:, :q]), ("right", pane[:, -q:]), ("top", pane[:q]),
                                ("bottom", pane[-q:])):
                assert strip.mean() >= 0.6, (a.id, rect, side, float(strip.mean()))


def test_no_other_picture_has_windows(library: EmbeddedLibrary) -> None:
    expected = {a.id for a in _vehicles(library)} - WITHOUT_WINDOWS
    assert {a.id for a in library.assets.values() if a.windows is not None} == expected


def test_an_index_without_windows_loads_as_none(tmp_path: Path) -> None:
    lib = one_picture_library(tmp_path, "van", (9, 19, 52, 32),
                              [{"id": "y", "rank": 1, "windows": [[12, 22, 10, 6], [30, 22, 10, 6.5]]}])
    assert lib.assets["x"].windows is None
    assert lib.assets["y"].windows == ((12.0, 22.0, 10.0, 6.0), (30.0, 22.0, 10.0, 6.5))
    assert [c.key for c in lib.search("van")] == ["x", "y"]
