"""Curvature: series against exact geometry at 50 digits (derive.exact), both signs of the
curvature, errors falling with the expected power; symbolic n against explicit n."""

from __future__ import annotations

import mpmath
import numpy as np
import pytest

import vmelastic as vm
from reference import polygon as exact

EPS = 2.0**-53


@pytest.mark.parametrize("order", [1, 2, 3, 4])
@pytest.mark.parametrize("sign", [1, -1])
def test_metric_series_error_falls_as_the_next_power_of_curvature(order, sign):
    errors = []
    for kr2 in (0.2, 0.1):
        r = 0.7
        k = sign * kr2 / r**2
        with mpmath.workdps(50):
            rho = mpmath.sqrt(abs(mpmath.mpf(k))) * r
            exact_det = (mpmath.sin(rho) / rho) ** 2 if sign > 0 else (mpmath.sinh(rho) / rho) ** 2
        got = vm.metric_determinant(r * 0.6, r * 0.8, k, order=order)
        errors.append(abs(got - exact_det))
        elem = vm.area_element(r * 0.6, r * 0.8, k, order=order)
        assert abs(elem**2 - got) < 10 * kr2 ** (order + 1)
    assert errors[0] / errors[1] == pytest.approx(2 ** (order + 1), rel=0.15)


@pytest.mark.parametrize("sides", [3, 4, 5, 6, 7, 8, 9, 12])
@pytest.mark.parametrize("m", [0, 1, 2, 3, 4])
def test_polygon_moments_match_quadrature_over_the_polygon(sides, m):
    with mpmath.workdps(30):
        a = mpmath.cos(mpmath.pi / sides)
        ref = 2 * sides * mpmath.quad(
            lambda th: (a / mpmath.cos(th)) ** (2 * m + 2) / (2 * m + 2), [0, mpmath.pi / sides])
    assert abs(vm.polygon_moment(1.0, sides, m=m) - ref) <= 8 * EPS * ref
    assert vm.polygon_moment(2.0, sides, m=m) == pytest.approx(2 ** (2 * m + 2) * float(ref),
                                                                rel=1e-14)


def test_polygon_moments_tend_to_the_disc():
    for m in range(5):
        disc = np.pi / (m + 1)
        assert vm.polygon_moment(1.0, 10**6, m=m) == pytest.approx(disc, rel=1e-10)
    assert vm.curvature_shape_factor(10**6) == pytest.approx(1.0, rel=1e-11)


@pytest.mark.parametrize("sides", [3, 4, 5, 6, 9])
@pytest.mark.parametrize("sign", [1, -1])
def test_straight_polygon_area_series_converges_to_exact_normal_coordinate_area(sides, sign):
    with mpmath.workdps(50):
        for order in (1, 2, 3, 4):
            errs = []
            for kappa in (0.2, 0.1):
                ref = exact.straight_polygon_area_ratio(sign * kappa, sides)
                errs.append(abs(vm.curved_area_ratio(sign * kappa, n=sides, order=order) - ref))
            assert errs[0] / errs[1] == pytest.approx(2 ** (order + 1), rel=0.2), (order, errs)


@pytest.mark.parametrize("sides", [3, 5, 6, 8, 11])
def test_geodesic_polygon_area_matches_the_polygon_built_on_the_sphere(sides):
    with mpmath.workdps(50):
        for kappa in (1e-6, 0.05, 0.6, 2.4, -0.05, -0.6, -30.0):
            ref = exact.geodesic_area_ratio(kappa, sides)
            got = vm.geodesic_area_ratio(kappa, n=sides)
            assert abs(got - ref) <= 16 * EPS * ref, (kappa, got, float(ref))
        for order in (1, 2, 3):
            # (small kappa: for the pentagon the kappa^4 coefficient is small, so the
            # asymptotic rate sets in late)
            errs = [abs(vm.geodesic_area_ratio(k, n=sides, order=order)
                        - exact.geodesic_area_ratio(k, sides)) for k in (0.04, 0.02)]
            assert errs[0] / errs[1] == pytest.approx(2 ** (order + 1), rel=0.2)


@pytest.mark.parametrize("sides", [3, 5, 6, 9])
def test_geodesic_shape_index_matches_construction_and_is_stable_for_tiny_area(sides):
    with mpmath.workdps(50):
        for ka in (0.5, 3.0, -0.5, -2.0, 1e-3):
            ref = exact.geodesic_shape_index(ka, sides)
            assert abs(vm.geodesic_shape_index(ka, n=sides) - ref) <= 16 * EPS * ref
    flat = vm.isoperimetric_quotient(sides)
    assert vm.geodesic_shape_index(0.0, n=sides) == pytest.approx(flat, rel=2 * EPS)
    for ka in (1e-12, -1e-12, 1e-300):
        # no cancellation: the shift from s0* is proportional to K A, even at 1e-12
        assert abs(vm.geodesic_shape_index(ka, n=sides) - flat) <= 4 * EPS * flat + abs(ka)


def test_induced_strain_keeps_relative_accuracy_for_tiny_curvature():
    f5 = (7 + np.sqrt(5)) / 12
    for kappa in (1e-15, 1e-10, 1e-5):
        expected = -kappa * f5 / 24  # sqrt(1 - kappa f/12) - 1, to O(kappa^2)
        got = vm.induced_strain(kappa, n=5)
        assert got == pytest.approx(expected, rel=1e-5 * kappa + 4 * EPS)


def test_symbolic_n_forms_agree_with_the_closed_forms_and_the_disc():
    from vmelastic import curvature as cv

    for order in (1, 2, 3):
        general = getattr(cv, f"_curved_area_ratio__order{order}")
        for kappa in (0.3, -0.4):
            for sides in (3, 5, 8):
                closed = vm.curved_area_ratio(kappa, n=sides, order=order)
                assert general(kappa, sides) == pytest.approx(closed, rel=1e-14)
            big = vm.curved_area_ratio(kappa, n=10**6, order=order)
            disc = {1: 1 - kappa / 12, 2: 1 - kappa / 12 + kappa**2 / 360,
                    3: 1 - kappa / 12 + kappa**2 / 360 - kappa**3 / 20160}[order]
            assert big == pytest.approx(disc, rel=1e-10)


def test_first_order_pentagon_formula_on_the_sphere():
    n_cells = np.array([20.0, 100.0, 1000.0])
    r2 = 1 / (5 * np.cos(np.pi / 5) ** 2 * np.tan(np.pi / 5))
    expected = vm.isoperimetric_quotient(5) * np.sqrt(1 - (7 + np.sqrt(5)) / 144 * 4 * np.pi
                                                      * r2 / n_cells)
    np.testing.assert_allclose(vm.sphere_critical_shape_index(n_cells, order=1), expected,
                               rtol=1e-14)
    printed = vm.printed.printed_pentagon_shift(n_cells)
    assert np.all(vm.isoperimetric_quotient(5) - printed
                  > 3.5 * (vm.isoperimetric_quotient(5) - expected))


@pytest.mark.parametrize("call,arg", [
    (lambda: vm.curved_area_ratio(2.5), "kappa"),
    (lambda: vm.geodesic_area_ratio(2.5), "kappa"),
    (lambda: vm.geodesic_shape_index(6.3), "curvature_area"),
    (lambda: vm.sphere_critical_shape_index(2.0), "cells"),
    (lambda: vm.curved_area_ratio(0.1, order=0), "order"),
])
def test_outside_the_domain_of_the_geometry_is_a_clear_error(call, arg):
    with pytest.raises(ValueError, match=f"^{arg}"):
        call()


@pytest.mark.parametrize("sides", [3, 5, 6, 9])
def test_geodesic_shape_index_series_converges_with_the_next_power(sides):
    for order in (1, 2, 3):
        for sign in (1, -1):
            errs = [abs(vm.geodesic_shape_index(sign * ka, n=sides, order=order)
                        - vm.geodesic_shape_index(sign * ka, n=sides)) for ka in (0.08, 0.04)]
            assert errs[0] / errs[1] == pytest.approx(2 ** (order + 1), rel=0.2), (order, errs)
