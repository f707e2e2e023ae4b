"""Seated and lying people and the seat lines of seats, mounts, beds and boats' decks (issue 12): the data the
seating stage and the resting of things on their supports put together."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest
import resvg_py
from PIL import Image

from app.layout.kinds import RIDEABLE, SEATS, label_group
from app.scene import EmbeddedLibrary
from app.scene.library import Asset
from tests.scene.scene_inputs import one_picture_library

PX = 10  # rendered pixels per file unit: fine enough to find an outline's edge to a tenth of a unit


def _seat_labels(library: EmbeddedLibrary) -> list[str]:
    """The library labels of everything one sits on, rides or lies on (a toilet is sat on too, a bed lain on), and
    the boats and ships whose decks one stands on."""
    return sorted({lab for w in SEATS | RIDEABLE | {"toilet", "bed", "boat", "ship"}
                   if (lab := library.resolve(w)) is not None})


def _pictures(library: EmbeddedLibrary, label: str) -> list[Asset]:
    return [library.assets[c.key] for c in library.search(label, limit=50)]


def _ink(library: EmbeddedLibrary, asset: Asset) -> np.ndarray:
    """The asset's line art as a boolean ink mask, PX pixels per file unit (the sketchbot and OpenMoji
    pictures the seat and pose data are read off are all 72-unit svgs)."""
    assert asset.format == "svg"
    png = resvg_py.svg_to_bytes(svg_path=str(library.root / asset.line_file), width=72 * PX, height=72 * PX)
    return np.asarray(Image.open(io.BytesIO(bytes(png))).convert("RGBA"))[:, :, 3] > 100


def _inside(asset: Asset, x: float, y: float) -> bool:
    bx, by, bw, bh = asset.box
    return bx <= x <= bx + bw and by <= y <= by + bh


def test_the_seats_and_mounts_the_library_has_are_the_expected_ones(library: EmbeddedLibrary) -> None:
    labels = _seat_labels(library)
    for lab in ("bench", "chair", "sofa", "toilet", "horse", "zebra", "camel", "elephant", "bicycle", "motorcycle",
                "bed"):
        assert lab in labels


def test_every_picture_of_a_seat_or_mount_has_a_seat_line_inside_its_box(library: EmbeddedLibrary) -> None:
    for label in _seat_labels(library):
        for a in _pictures(library, label):
            assert a.seat is not None, a.id
            x0, x1, y = a.seat
            assert x0 < x1, a.id
            assert _inside(a, x0, y) and _inside(a, x1, y), (a.id, a.seat, a.box)


def _run(col: np.ndarray, y: float) -> tuple[float, float] | None:
    """The top and bottom (file units) of the run of ink in a pixel column that holds the row at y; None: no ink."""
    i = int(y * PX)
    if not col[i]:
        return None
    top, bottom = i, i
    while top > 0 and col[top - 1]:
        top -= 1
    while bottom < len(col) - 1 and col[bottom + 1]:
        bottom += 1
    return top / PX, (bottom + 1) / PX


def test_a_seat_line_lies_on_the_top_of_a_drawn_surface(library: EmbeddedLibrary) -> None:
    # Over the middle of the span, the seat line is the top of the surface's outline (2 units of pen): the ink
    # just under the line starts at it, or, where a bench's back rests on its seat, the pen's stroke that starts
    # at it ends 2 units lower. Not in the air above the picture, nor inside the body below its outline.
    for label in _seat_labels(library):
        for a in _pictures(library, label):
            ink = _ink(library, a)
            x0, x1, y = a.seat  # type: ignore[misc]
            columns = np.linspace(x0, x1, 9)[1:-1]
            on = 0
            for x in columns:
                run = _run(ink[:, int(x * PX)], y + 0.5)
                on += run is not None and (abs(run[0] - y) <= 0.5 or abs(run[1] - (y + 2)) <= 0.6)
            assert on >= len(columns) - 2, (a.id, a.seat, on)


#: Dishes, trays, boards and bridges: their line is the face or the deck they show, under a back rim or a railing
#: (tests/scene/test_library_surfaces.py), not the outline's top edge.
SURFACE_LABELS = ("plate", "tray", "cutting board", "bridge")


def test_pictures_without_a_seat_have_no_seat_line(library: EmbeddedLibrary) -> None:
    seats = {a.id for lab in (*_seat_labels(library), *SURFACE_LABELS) for a in _pictures(library, lab)}
    assert {a.id for a in library.assets.values() if a.seat is not None} == seats


SEATED_LABELS = ("person", "man", "woman", "boy", "girl", "child")


@pytest.mark.parametrize("label", SEATED_LABELS)
def test_every_person_label_has_a_seated_picture(library: EmbeddedLibrary, label: str) -> None:
    posed = library.posed(label, "seated")
    assert posed
    ordinary = max(library.assets[c.key].rank for c in library.search(label, limit=50))
    assert [a.rank for a in posed] == sorted(a.rank for a in posed)
    assert min(a.rank for a in posed) > ordinary  # ranked after the label's ordinary pictures


def _seated(library: EmbeddedLibrary) -> list[Asset]:
    return [a for a in library.assets.values() if a.pose == "seated"]


def _lying(library: EmbeddedLibrary) -> list[Asset]:
    return [a for a in library.assets.values() if a.pose == "lying"]


def _lying_people(library: EmbeddedLibrary) -> list[Asset]:
    """The lying people (the lying cat and dog are tests/scene/test_animals_lying.py's)."""
    return [a for a in _lying(library) if label_group(a.labels[0]) == "person"]


def test_a_seated_picture_carries_its_hip_stature_and_facing(library: EmbeddedLibrary) -> None:
    seated = _seated(library)
    assert len(seated) >= 5
    for a in seated:
        assert a.pose == "seated", a.id
        assert a.hip is not None and _inside(a, *a.hip), (a.id, a.hip, a.box)
        assert a.stature is not None and a.stature >= a.box[3], a.id
        assert a.facing in ("left", "right"), a.id
        assert a.seat is None


def test_the_hip_is_where_the_seated_drawing_rests(library: EmbeddedLibrary) -> None:
    # the lowest ink in the hip's column is the underside of the buttocks: the hip is on it, not above
    for a in _seated(library):
        ink = _ink(library, a)
        hx, hy = a.hip  # type: ignore[misc]
        lowest = np.nonzero(ink[:, int(hx * PX)])[0].max() / PX
        assert abs(lowest - hy) <= 0.5, (a.id, lowest, hy)


def test_seated_proportions_are_a_seated_persons(library: EmbeddedLibrary) -> None:
    # a seated adult is about half its stature from seat to crown and a quarter from seat to sole; a child's head
    # is a bigger share. The box has a unit of margin at each side.
    for a in _seated(library):
        _, top, _, h = a.box
        crown, sole = top + 1, top + h - 1
        hy = a.hip[1]  # type: ignore[index]
        assert 0.45 <= (hy - crown) / a.stature <= 0.6, a.id  # type: ignore[operator]
        assert 0.2 <= (sole - hy) / a.stature <= 0.32, a.id  # type: ignore[operator]


def test_an_adults_stature_is_its_standing_pictures_height(library: EmbeddedLibrary) -> None:
    # drawn at the scale of the standing OpenMoji figure, so a seated and a standing person in the same layout
    # box are one size
    for label in ("person", "man", "woman"):
        standing = library.assets[library.search(label)[0].key]
        assert [a.stature for a in library.posed(label, "seated")] == [standing.box[3]]


@pytest.mark.parametrize("label", ["person", "man", "woman", "boy", "girl", "child", "horse", "chair", "kid", "lady"])
def test_search_never_offers_a_posed_picture(library: EmbeddedLibrary, label: str) -> None:
    keys = [c.key for c in library.search(label, limit=50)]
    assert keys and all(library.assets[k].pose is None for k in keys)


def test_no_label_searches_to_a_posed_picture(library: EmbeddedLibrary) -> None:
    for label in library.label_names():
        assert all(library.assets[c.key].pose is None for c in library.search(label, limit=50)), label


def test_posed_resolves_the_label_and_knows_no_other_poses(library: EmbeddedLibrary) -> None:
    man = library.posed("man", "seated")
    assert [a.id for a in man] == [a.id for a in library.posed("gentleman", "seated")]
    assert all("man" in a.labels for a in man)
    assert len(library.posed("kids", "seated")) == 2  # the child's are the boy's and the girl's
    assert library.posed("man", "kneeling") == []
    assert library.posed("horse", "seated") == []  # a label without posed pictures
    assert library.posed("dragon", "seated") == []  # an unknown label
    assert library.posed("", "seated") == []


def test_a_posed_picture_is_a_candidate_of_its_label(library: EmbeddedLibrary) -> None:
    a = library.posed("woman", "seated")[0]
    c = library.candidate(a, "woman")
    assert (c.key, c.label, c.rank, c.curated) == (a.id, "woman", a.rank, True)
    fetched = library.fetch(c)
    assert fetched.media_type == "image/svg+xml" and fetched.box == a.box


def test_entries_without_the_new_keys_load_as_none(tmp_path: Path) -> None:
    # an index written before issue 12 (or any ordinary entry) has no pose, hip, stature or seat
    lib = one_picture_library(tmp_path, "box", (9, 9, 52, 7),
                              [{"id": "y", "pose": "seated", "hip": [30, 40], "stature": 60, "facing": "left"}])
    a = lib.assets["x"]
    assert (a.pose, a.hip, a.stature, a.seat) == (None, None, None, None)
    assert lib.assets["y"].hip == (30.0, 40.0) and lib.assets["y"].stature == 60.0
    assert [c.key for c in lib.search("box")] == ["x"]
    assert [p.id for p in lib.posed("box", "seated")] == ["y"]


@pytest.mark.parametrize("label", SEATED_LABELS)
def test_every_person_label_has_a_lying_picture_after_its_seated_ones(library: EmbeddedLibrary, label: str) -> None:
    lying = library.posed(label, "lying")
    assert lying and all(a.pose == "lying" for a in lying)
    assert min(a.rank for a in lying) > max(a.rank for a in library.posed(label, "seated"))


def test_the_library_knows_only_the_seated_and_lying_poses(library: EmbeddedLibrary) -> None:
    assert {a.pose for a in library.assets.values()} == {None, "seated", "lying"}
    assert len(_lying_people(library)) == 5 and len(_lying(library)) == 7  # and a cat and a dog


def test_a_lying_picture_carries_its_hip_stature_and_facing(library: EmbeddedLibrary) -> None:
    for a in _lying(library):
        assert a.hip is not None and _inside(a, *a.hip), (a.id, a.hip, a.box)
        assert a.stature is not None and a.facing == "left" and a.seat is None, a.id


def test_a_lying_figures_hip_is_its_underside_and_the_body_lies_along_it(library: EmbeddedLibrary) -> None:
    # the lowest ink in the hip's column is the back's underside; from the shoulders to the heels (the box from
    # 30 % to 80 % of its length: a child's head is big) the underside is on that row: the body rests flat on the
    # line, none of it below
    for a in _lying(library):
        ink = _ink(library, a)
        hx, hy = a.hip  # type: ignore[misc]
        assert abs(np.nonzero(ink[:, int(hx * PX)])[0].max() / PX - hy) <= 0.5, a.id
        x0, _, w, _ = a.box
        bottoms = [np.nonzero(ink[:, int(x * PX)])[0].max() / PX for x in np.linspace(x0 + 0.3 * w, x0 + 0.8 * w, 11)]
        assert all(abs(b - hy) <= 0.5 for b in bottoms), (a.id, bottoms)
        assert ink[: int((a.box[1] + 0.5) * PX)].sum() == 0  # nothing drawn above the box


def test_lying_proportions_are_a_lying_persons(library: EmbeddedLibrary) -> None:
    # crown to heel is the stature (the box has a unit of margin at each end); the figure is low, a third of its
    # length at most (the turned-up feet, a child's head, a woman's ponytail)
    for a in _lying_people(library):
        _, _, w, h = a.box
        assert 0.92 <= (w - 2) / a.stature <= 1.02, (a.id, w, a.stature)  # type: ignore[operator]
        assert h <= 0.36 * a.stature, a.id  # type: ignore[operator]


def test_an_adults_lying_stature_is_its_standing_pictures_height(library: EmbeddedLibrary) -> None:
    for label in ("person", "man", "woman"):
        standing = library.assets[library.search(label)[0].key]
        assert [a.stature for a in library.posed(label, "lying")] == [standing.box[3]]
