from __future__ import annotations

import math

import cv2
import numpy as np
import pytest

from app.errors import SketchbotInputError
from app.motion.binarize import ExtractParams
from app.motion.paths import merge_strokes
from app.motion.strokes import extract_drawing, simplify, stroke_lengths, thin


def test_thinning_gives_one_pixel_centreline():
    mask = np.zeros((40, 100), bool)
    mask[15:22, 10:90] = True
    skel = thin(mask)
    cols = skel[:, 20:80]
    assert (cols.sum(axis=0) == 1).all()
    assert abs(np.nonzero(cols)[0].mean() - 18) <= 1


def test_line_art_becomes_centrelines_in_mm(line_art):
    d = extract_drawing(line_art, page_mm=(297.0, 210.0))
    assert d.width_mm == 297.0 and d.height_mm == 210.0
    total = d.pen_down_length()
    # square 4 x 50 mm, circle 2 pi 30 mm, T 75 + 62.5 mm, zig-zag 4 x 35.36 mm
    expected = 200 + 2 * math.pi * 30 + 75 + 62.5 + 4 * math.hypot(25, 25)
    assert total == pytest.approx(expected, rel=0.04)
    allp = np.concatenate(d.strokes)
    assert allp[:, 0].min() > 20 and allp[:, 0].max() < 280


def test_circle_is_one_closed_loop_near_the_centreline():
    img = np.full((840, 1188), 255, np.uint8)
    cv2.circle(img, (600, 400), 120, 0, 3)
    d = extract_drawing(img)
    assert len(d.strokes) == 1
    s = d.strokes[0]
    assert np.allclose(s[0], s[-1])
    r = np.hypot(s[:, 0] - 150.125, s[:, 1] - 100.125)
    assert np.abs(r - 30.0).max() < 0.4


def test_t_junction_stays_connected(line_art):
    d = extract_drawing(line_art)
    merged = merge_strokes(d.strokes, 0.3)
    # square + circle: closed loops; T: 2 strokes (3 odd ends + ...); zig-zag: 1 -> at most 5 strokes
    assert len(merged) <= 5


def test_regions_get_outlines_and_optional_hatching():
    img = np.full((840, 1188), 255, np.uint8)
    cv2.rectangle(img, (200, 200), (400, 320), 0, -1)  # 50 x 30 mm solid block
    plain = extract_drawing(img)
    assert plain.pen_down_length() == pytest.approx(160, rel=0.03)  # its outline
    hatched = extract_drawing(img, params=ExtractParams(hatch=True, hatch_spacing_mm=2.0, hatch_angle_deg=0.0))
    # 15 horizontal lines of 50 mm inside the block on top of the outline
    assert hatched.pen_down_length() - plain.pen_down_length() == pytest.approx(15 * 50, rel=0.06)


def test_short_strokes_and_specks_are_dropped():
    img = np.full((840, 1188), 255, np.uint8)
    img[100:102, 100:102] = 0  # a 0.5 x 0.5 mm speck
    cv2.line(img, (300, 300), (301, 300), 0, 2)
    d = extract_drawing(img)
    assert d.strokes == []


def test_simplify_and_lengths():
    x = np.linspace(0, 10, 200)
    s = np.stack([x, 0.001 * np.sin(x * 7)], axis=1)
    out = simplify(s, 0.05)
    assert len(out) == 2 and np.array_equal(out[0], s[0]) and np.array_equal(out[-1], s[-1])
    assert stroke_lengths([s, out]).tolist() == pytest.approx([np.hypot(*np.diff(s, axis=0).T).sum(), 10.0])


def test_raster_density_does_not_change_the_drawing(line_art):
    big = cv2.resize(line_art, (2970, 2100), interpolation=cv2.INTER_NEAREST)
    a = extract_drawing(line_art).pen_down_length()
    b = extract_drawing(big).pen_down_length()
    assert b == pytest.approx(a, rel=0.05)


def test_bad_page():
    with pytest.raises(SketchbotInputError):
        extract_drawing(np.full((10, 10), 255, np.uint8), page_mm=(0, 10))


def test_smooth_chain_takes_out_the_pixel_staircase():
    from app.motion.strokes import smooth_chain

    # a 45-degree line as 4-connected pixel centres: a staircase turning 90 degrees at every pixel
    steps = np.array([[(i + 1) // 2, i // 2] for i in range(41)], float)
    smooth = smooth_chain(steps, 3)
    assert np.array_equal(smooth[0], steps[0]) and np.array_equal(smooth[-1], steps[-1])  # ends stay
    d = np.diff(smooth[5:-5], axis=0)
    u = d / np.linalg.norm(d, axis=1)[:, None]
    turn = np.degrees(np.arccos(np.clip((u[:-1] * u[1:]).sum(axis=1), -1, 1)))
    assert turn.max() < 20.0  # was 90 at every pixel
    off = np.abs(smooth[:, 0] - smooth[:, 1]) / np.sqrt(2)  # distance from the true line y = x
    assert off.max() <= 0.5 + 1e-9
    # a closed outline stays closed; a short chain is left alone
    ring = np.array([[0, 0], [1, 0], [2, 0], [2, 1], [2, 2], [1, 2], [0, 2], [0, 1], [0, 0]], float)
    r = smooth_chain(ring, 2)
    assert np.array_equal(r[0], r[-1]) and len(r) == len(ring)
    assert np.array_equal(smooth_chain(steps[:2], 3), steps[:2])
    with pytest.raises(SketchbotInputError):
        ExtractParams(smooth_passes=-1).validate()


def test_lines_meeting_leave_no_small_circles_at_the_junction():
    """Thin lines (1.5 mm, under the region width) meeting in a T, a cross and an L: around the meeting point the
    ink reaches past the region radius over a few pixels; that must not make a region whose outline the pen
    draws as a small circle there. A genuinely thick blob still gets its outline."""
    img = np.full((840, 1188), 255, np.uint8)
    cv2.line(img, (100, 100), (500, 100), 0, 6)  # T
    cv2.line(img, (300, 100), (300, 400), 0, 6)
    cv2.line(img, (600, 300), (1000, 300), 0, 6)  # cross
    cv2.line(img, (800, 100), (800, 500), 0, 6)
    cv2.line(img, (100, 600), (500, 600), 0, 5)  # L of two widths
    cv2.line(img, (100, 600), (100, 800), 0, 7)
    d = extract_drawing(img)
    loops = [s for s in d.strokes if len(s) > 2 and np.allclose(s[0], s[-1])]
    assert not loops, [float(np.hypot(*np.diff(s, axis=0).T).sum()) for s in loops]
    # the lines' lengths at 4 px/mm: T 100 + 75, cross 100 + 100, L 100 + 50 mm
    assert d.pen_down_length() == pytest.approx(100 + 75 + 100 + 100 + 100 + 50, rel=0.03)
    blob = np.full((840, 1188), 255, np.uint8)
    cv2.circle(blob, (600, 400), 16, 0, -1)  # an 8 mm dot
    loops = [s for s in extract_drawing(blob).strokes if np.allclose(s[0], s[-1])]
    assert len(loops) == 1 and float(np.hypot(*np.diff(loops[0], axis=0).T).sum()) == pytest.approx(
        math.pi * 8, rel=0.1)
