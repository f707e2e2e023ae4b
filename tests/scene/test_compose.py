"""The compositor: fitting, z-order occlusion, flips, tints, masks (synthetic cut-outs)."""

from __future__ import annotations

import numpy as np
import pytest

from app.layout.sizing import size_factor
from app.scene import Cutout, Placement, compose, fit_box
from app.scene.compose import SIZE_FACTORS, tint


def square_outline(n: int, colour: tuple[int, int, int] = (200, 40, 40), middle: bool = True) -> Cutout:
    rgba = np.zeros((n, n, 4), np.uint8)
    rgba[:, :, :3] = colour
    rgba[:, :, 3] = 255
    line = np.zeros((n, n), np.uint8)
    line[:3, :] = line[-3:, :] = line[:, :3] = line[:, -3:] = 255
    if middle:
        line[n // 2 - 1: n // 2 + 2, :] = 255  # a stroke across the middle, to be hidden by what is in front
    return Cutout(colour=rgba, line=line)


def test_fit_box_keeps_aspect_and_bottom_aligns() -> None:
    x, y, w, h = fit_box(2.0, (100, 50, 400, 400))
    assert (w, h) == (400, 200) and y + h == 450 and x == 100
    x, y, w, h = fit_box(0.5, (100, 50, 400, 400))
    assert (w, h) == (200, 400) and x + w / 2 == 300 and y == 50
    x, y, w, h = fit_box(1.0, (0, 0, 100, 100), scale=1.5)
    assert (w, h) == (150, 150) and y + h == 100 and x + w / 2 == 50
    with pytest.raises(ValueError):
        fit_box(1.0, (0, 0, 0, 10))


def test_front_object_hides_the_lines_behind() -> None:
    back, front = square_outline(60), square_outline(40, (40, 40, 200), middle=False)
    raster, preview, masks = compose(
        200, 120,
        [Placement("front", (40, 30, 40, 40), 2, False, front), Placement("back", (20, 20, 60, 60), 1, False, back)],
    )
    # back's middle stroke at row 50 runs x = 20..79; the front square covers x = 40..79 at rows 30..69
    assert (raster[50, 23:37] == 0).all()  # visible part of the back stroke
    assert (raster[50, 45:75] == 255).all()  # hidden behind the front object
    assert (raster[30:33, 40:80] == 0).all()  # the front object's own outline is drawn
    # without the front object the same pixels carry the back stroke
    alone, _, _ = compose(200, 120, [Placement("back", (20, 20, 60, 60), 1, False, back)])
    assert (alone[50, 45:75] == 0).all()
    # masks: visible silhouettes after occlusion, disjoint
    assert masks["front"][35, 60] and not masks["back"][35, 60]
    assert masks["back"][25, 25] and not masks["front"][25, 25]
    assert not (masks["front"] & masks["back"]).any()
    assert preview[35, 60].tolist() != preview[25, 25].tolist()


def test_occlusion_by_z_not_by_list_order() -> None:
    a, b = square_outline(50), square_outline(50, (0, 200, 0))
    r1, _, m1 = compose(120, 80, [Placement("a", (10, 10, 50, 50), 0, False, a), Placement("b", (40, 20, 50, 50), 1,
                                                                                              False, b)])
    r2, _, m2 = compose(120, 80, [Placement("b", (40, 20, 50, 50), 1, False, b), Placement("a", (10, 10, 50, 50), 0,
                                                                                              False, a)])
    assert np.array_equal(r1, r2)
    assert np.array_equal(m1["a"], m2["a"]) and m1["b"][30, 45]


def test_flip_mirrors_the_cutout() -> None:
    rgba = np.zeros((20, 30, 4), np.uint8)
    rgba[:, :10] = (255, 0, 0, 255)
    cut = Cutout(colour=rgba, line=np.zeros((20, 30), np.uint8))
    _, _, m = compose(30, 20, [Placement("x", (0, 0, 30, 20), 0, False, cut)])
    _, _, mf = compose(30, 20, [Placement("x", (0, 0, 30, 20), 0, True, cut)])
    assert m["x"][:, :10].all() and not m["x"][:, 20:].any()
    assert mf["x"][:, 20:].all() and not mf["x"][:, :10].any()


def test_objects_partly_outside_the_canvas_are_clipped() -> None:
    cut = square_outline(40)
    raster, _, masks = compose(50, 50, [Placement("x", (30, -10, 40, 40), 0, False, cut)])
    assert raster.shape == (50, 50) and masks["x"][0, 49] and not masks["x"][40, 10]
    raster, _, masks = compose(50, 50, [Placement("x", (100, 100, 40, 40), 0, False, cut)])
    assert (raster == 255).all() and not masks["x"].any()


def test_tint_changes_the_preview_only() -> None:
    cut = square_outline(30, (200, 40, 40))
    r_plain, p_plain, _ = compose(40, 40, [Placement("x", (5, 5, 30, 30), 0, False, cut)])
    r_blue, p_blue, _ = compose(40, 40, [Placement("x", (5, 5, 30, 30), 0, False, cut, colour="blue")])
    assert np.array_equal(r_plain, r_blue)
    c = p_blue[12, 12].astype(int)
    assert c[2] > c[0] and not np.array_equal(p_plain, p_blue)
    grey = tint(np.full((2, 2, 4), (128, 128, 128, 255), np.uint8), "red")
    assert (grey[:, :, :3] == 128).all()  # achromatic parts (outlines, wheels) keep their colour


def test_size_adjectives() -> None:
    assert size_factor(("big",), SIZE_FACTORS) > 1.0 > size_factor(("small",), SIZE_FACTORS)
    assert size_factor(("lovely", "brown"), SIZE_FACTORS) == 1.0
    assert size_factor(("big", "tall"), SIZE_FACTORS) == pytest.approx(SIZE_FACTORS["big"] * SIZE_FACTORS["tall"])
