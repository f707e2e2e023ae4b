"""The pad model: the seed's geometry, forces conserved by the kernel, smooth sub-taxel motion, noise and range."""

from __future__ import annotations

import numpy as np
import pytest

from app.errors import SketchbotInputError
from app.tactile.pad import KPA_PER_N_MM2, PadGeometry, add_noise, centroid_mm, pressure_image


def test_default_geometry_is_the_seeds_14_by_6_pad_at_3_4_mm() -> None:
    g = PadGeometry()
    assert g.shape == (14, 6)
    assert g.sensing_mm == pytest.approx((47.6, 20.4))
    # the 24.4 × 51.4 mm outline leaves a frame of about 2 mm around the cells on every side
    assert (g.length_mm - g.sensing_mm[0]) / 2 == pytest.approx(1.9)
    assert (g.width_mm - g.sensing_mm[1]) / 2 == pytest.approx(2.0)
    assert g.row_centres()[0] == pytest.approx(-22.1) and g.col_centres()[-1] == pytest.approx(8.5)


def test_a_central_force_is_read_in_full_and_symmetrically() -> None:
    g = PadGeometry()
    img = pressure_image(np.array([[0.0, 0.0]]), np.array([10.0]), g, kernel_sigma_mm=2.0)
    newtons = img.sum() * g.pitch_mm**2 / KPA_PER_N_MM2
    assert newtons == pytest.approx(10.0, rel=1e-6)  # nothing leaks off a pad from its centre
    assert np.allclose(img, img[::-1, :]) and np.allclose(img, img[:, ::-1])
    assert centroid_mm(img, g) == pytest.approx((0.0, 0.0), abs=1e-9)


def test_force_near_the_edge_is_partly_lost_as_on_the_real_pad() -> None:
    g = PadGeometry()
    img = pressure_image(np.array([[23.8, 0.0]]), np.array([10.0]), g)  # on the sensing area's edge
    newtons = img.sum() * g.pitch_mm**2 / KPA_PER_N_MM2
    assert 4.0 < newtons < 6.0


def test_a_line_contact_moved_by_a_fraction_of_a_pitch_moves_the_centroid_by_that_fraction() -> None:
    g = PadGeometry()
    v = np.linspace(-9.0, 9.0, 7)
    for shift in (0.0, 0.85, 1.7, 2.9):
        pts = np.column_stack([np.full_like(v, -5.0 + shift), v])
        img = pressure_image(pts, np.full(v.size, 2.0), g)
        assert centroid_mm(img, g)[0] == pytest.approx(-5.0 + shift, abs=0.02)


def test_forces_add_linearly() -> None:
    a = pressure_image(np.array([[1.0, 2.0]]), np.array([3.0]))
    b = pressure_image(np.array([[-4.0, -1.0]]), np.array([5.0]))
    both = pressure_image(np.array([[1.0, 2.0], [-4.0, -1.0]]), np.array([3.0, 5.0]))
    assert np.allclose(both, a + b)


def test_noise_is_seeded_clipped_and_quantised() -> None:
    img = pressure_image(np.array([[0.0, 0.0]]), np.array([5.0]))
    r1 = add_noise(img, np.random.default_rng(3))
    r2 = add_noise(img, np.random.default_rng(3))
    assert np.array_equal(r1, r2)
    assert r1.min() >= 0.0
    lsb = 250.0 / 4095
    assert np.allclose(r1 / lsb, np.round(r1 / lsb))
    assert 0.2 < float(np.std(r1 - img)) < 0.8  # ~0.5 kPa of noise where loaded, none below zero
    huge = add_noise(img * 1e3, np.random.default_rng(0), noise_kpa=0.0)
    assert huge.max() == pytest.approx(250.0)


def test_no_contact_reads_zero() -> None:
    assert not pressure_image(np.zeros((0, 2)), np.zeros(0)).any()


@pytest.mark.parametrize(
    "kwargs",
    [{"rows": 0}, {"pitch_mm": 0.0}, {"rows": 16}, {"cols": 8}],
)
def test_bad_geometry_is_refused(kwargs: dict) -> None:
    with pytest.raises(SketchbotInputError):
        PadGeometry(**kwargs)


def test_bad_forces_are_refused() -> None:
    with pytest.raises(SketchbotInputError, match="≥ 0"):
        pressure_image(np.array([[0.0, 0.0]]), np.array([-1.0]))
    with pytest.raises(SketchbotInputError, match="finite"):
        pressure_image(np.array([[np.nan, 0.0]]), np.array([1.0]))
    with pytest.raises(SketchbotInputError, match="2 contact points"):
        pressure_image(np.zeros((2, 2)), np.ones(3))
