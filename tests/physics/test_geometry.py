"""Generated geometry against polygons built vertex by vertex at 50 digits (derive.exact)."""

from __future__ import annotations

import random

import mpmath
import numpy as np
import pytest

import vmelastic as vm
from reference import polygon as exact

EPS = 2.0**-53


@pytest.mark.parametrize("sides", [3, 4, 5, 6, 7, 8, 9, 12, 31])
def test_perimeter_matches_exact_vertex_geometry(sides):
    rng = random.Random(sides)
    with mpmath.workdps(50):
        for _ in range(12):
            eps, theta, ell = rng.uniform(-0.8, 2), rng.uniform(-1.4, 1.4), rng.uniform(0.1, 3)
            phi = rng.uniform(-np.pi, np.pi)
            ref = exact.perimeter(eps, theta, ell, sides, mpmath.mpf(phi))
            got = vm.perimeter(eps, theta, ell, n=sides, phi=phi)
            # kappa(theta) ~ |theta tan| ~ 10 at |theta| = 1.4; phi enters via cos(phi + c)
            assert abs(got - ref) / ref < 64 * EPS
            ref_main = exact.perimeter(eps, theta, ell, sides, mpmath.pi / 2)
            assert abs(vm.perimeter(eps, theta, ell, n=sides) - ref_main) / ref_main < 16 * EPS


def test_hexagon_perimeter_matches_paper_after_erratum():
    t = np.tan(np.linspace(-1.4, 1.4, 41))
    corrected = np.sqrt(2) / 3**0.75 * (2 * np.sqrt(1 + t**2) + np.sqrt(1 + (t - np.sqrt(3))**2)
                                        + np.sqrt(1 + (t + np.sqrt(3))**2))
    got = vm.perimeter(0.0, np.arctan(t))
    np.testing.assert_allclose(got, corrected, rtol=1e-14)
    printed = np.sqrt(2) / 3**0.75 * (2 * (1 + t) + np.sqrt(1 + (t - np.sqrt(3))**2)
                                      + np.sqrt(1 + (t + np.sqrt(3))**2))
    assert np.max(np.abs(got - printed)) > 0.5  # the printed 2(1+t) is wrong


def test_perimeter_is_even_in_theta_and_stationary_at_zero():
    theta = np.linspace(0.01, 1.4, 30)
    for sides in (3, 5, 6, 8, 11):
        np.testing.assert_allclose(vm.perimeter(0.1, theta, n=sides),
                                   vm.perimeter(0.1, -theta, n=sides), rtol=4 * EPS)
        h = 1e-5
        slope = (vm.perimeter(0, h, n=sides) - vm.perimeter(0, -h, n=sides)) / (2 * h)
        assert abs(slope) < 1e-9


@pytest.mark.parametrize("sides", [3, 4, 5, 6, 7, 8, 10, 12, 10**6])
def test_isoperimetric_quotient_is_perimeter_over_root_area(sides):
    if sides > 100:
        ref = mpmath.mpf(2 * sides) * mpmath.sqrt(mpmath.tan(mpmath.pi / sides) / sides)
        ref_disc = 2 * mpmath.sqrt(mpmath.pi)
        assert abs(vm.isoperimetric_quotient(sides) - ref_disc) < 1e-11
    else:
        with mpmath.workdps(50):
            ref = exact.isoperimetric_quotient(sides)
    assert abs(vm.isoperimetric_quotient(sides) - ref) / ref < 4 * EPS


@pytest.mark.parametrize("sides", [3, 4, 5, 6, 7, 8, 13])
def test_polygon_area_matches_shoelace_of_the_vertices(sides):
    with mpmath.workdps(50):
        for edge in (0.01, 1.0, 7.5):
            ref = exact.area_of(exact.vertices(sides, 0, mpmath.mpf(edge)))
            assert abs(vm.polygon_area(edge, sides) - ref) / ref < 8 * EPS


def test_deformed_area_is_ell_squared_stretch_squared_and_ignores_shear():
    with mpmath.workdps(50):
        for eps, theta, ell in [(0.3, 1.2, 0.7), (-0.5, -0.4, 1.3)]:
            ref = exact.area(eps, theta, ell, 5, mpmath.mpf("0.3"))
            assert abs(vm.area(eps, ell) - ref) / ref < 8 * EPS


@pytest.mark.parametrize("sides", [3, 4, 5, 6, 9, 40])
def test_edge_length_is_that_of_the_polygon_of_area_ell_squared(sides):
    # reference: the unit-area polygon built vertex by vertex and measured at 50 digits
    ell = np.array([1e-3, 0.7, 1.0, 2.5])
    got = vm.edge_length(ell, sides)
    with mpmath.workdps(50):
        want = [exact.unit_area_edge(sides) * mpmath.mpf(float(x)) for x in ell]
    assert all(abs(g - w) <= 4 * EPS * w for g, w in zip(got, want, strict=True))
