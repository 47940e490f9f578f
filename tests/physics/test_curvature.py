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
    printed = vm.printed.printed_pentagon_shape_index(n_cells)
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


SERIES = [("curved_area_ratio", "kappa"), ("induced_strain", "kappa"),
          ("curved_critical_shape_index", "kappa"), ("geodesic_area_ratio", "kappa"),
          ("geodesic_shape_index", "curvature_area")]


@pytest.mark.parametrize("name,arg", SERIES)
@pytest.mark.parametrize("value", [-10.0, 6.0, -1.0000001])
def test_a_truncated_series_is_refused_beyond_its_declared_range(name, arg, value):
    # geodesic_area_ratio(-10, n=4, order=2) was -0.389 and geodesic_shape_index(6, n=3,
    # order=3) -1.336: a negative area and shape index from series used far outside
    bound = 2.0 if arg == "curvature_area" else 1.0
    value = value * bound if abs(value) < 2 else value
    if value >= 2 * np.pi or (arg == "kappa" and value >= np.pi**2 / 4):
        value = -10.0
    for order in (1, 2, 3, 4):
        with pytest.raises(ValueError, match=rf"^{arg} = .*truncated series holds"):
            getattr(vm, name)(value, n=4, order=order)


def test_the_series_range_holds_what_it_declares():
    """Within |kappa| <= 1 (|K_G A| <= 2) every emitted order stays positive and within the
    stated error of the exact form it truncates: 8 % (15 %) for n = 3, 2 % (3.5 %) for
    n >= 4, 0.3 % for the straight-edged area (derive/physics/curvature.py)."""
    kappas = np.linspace(-1.0, 1.0, 41)
    areas = np.linspace(-2.0, 2.0, 41)
    for sides in (3, 4, 5, 6, 7, 8, 9):
        exact_area = vm.geodesic_area_ratio(kappas, n=sides)
        exact_shape = vm.geodesic_shape_index(areas, n=sides)
        for order in (1, 2, 3, 4):
            area = vm.geodesic_area_ratio(kappas, n=sides, order=order)
            shape = vm.geodesic_shape_index(areas, n=sides, order=order)
            assert np.all(area > 0) and np.all(shape > 0)
            assert np.max(np.abs(area / exact_area - 1)) <= (0.08 if sides == 3 else 0.02)
            assert np.max(np.abs(shape / exact_shape - 1)) <= (0.15 if sides == 3 else 0.035)
            with mpmath.workdps(30):
                for kappa in (-1.0, 1.0):
                    ref = exact.straight_polygon_area_ratio(kappa, sides)
                    got = vm.curved_area_ratio(kappa, n=sides, order=order)
                    assert abs(got / ref - 1) <= 3e-3


def test_a_series_range_of_several_arguments_is_checked_after_their_domains():
    with pytest.raises(ValueError, match=r"^curvature\*\(x\*\*2 \+ y\*\*2\) = 2\.0 .* <= 1"):
        vm.metric_determinant(1.0, 1.0, 1.0)
    with pytest.raises(ValueError, match=r"^cells = 1\.0 is out of range"):
        vm.sphere_critical_shape_index(1.0)  # the domain's error, not the series'
    with pytest.raises(ValueError, match=r"^kappa = 4\*pi\*R_cell\*\*2/cells"):
        vm.sphere_critical_shape_index(4.0)  # in the domain, outside the series' range
    assert vm.sphere_critical_shape_index(12.0) > 0


@pytest.mark.parametrize("sides", [4, 5, 6, 8, 9])
def test_the_hyperbolic_geodesic_polygon_exists_down_to_minus_n_minus_2_pi(sides):
    # the docstring's range -(n - 2) pi < K_G A: -4 at n = 5 was refused (bound -pi for all n)
    low = -(sides - 2) * np.pi
    with mpmath.workdps(40):
        for ka in (-4.0, 0.999 * low):
            ref = exact.geodesic_shape_index(ka, sides)
            # near the ideal polygon the shape index is ill-conditioned in K_G A
            cond = abs(ka * mpmath.diff(lambda x: exact.geodesic_shape_index(x, sides),
                                        mpmath.mpf(ka)) / ref)
            got = vm.geodesic_shape_index(ka, n=sides)
            assert abs(got - ref) <= 16 * EPS * (1 + cond) * ref, (ka, float(cond))
    with pytest.raises(ValueError, match=r"^curvature_area = .* must lie in \(pi\*\(2 - n\) = "):
        vm.geodesic_shape_index(low * 1.0001, n=sides)


def test_the_hyperbolic_area_ratio_does_not_overflow_for_large_negative_kappa():
    # cosh and sinh of sqrt(-kappa) overflowed beyond kappa = -5e5 (NaN at -6e5)
    with mpmath.workdps(50):
        for kappa in (-6e5, -4e6):
            ref = exact.geodesic_area_ratio(kappa, 5)
            got = vm.geodesic_area_ratio(kappa, n=5)
            assert abs(got - ref) <= 16 * EPS * ref, (kappa, got, float(ref))
    # far beyond: the ideal polygon, area (n - 2) pi, up to a relative e^-sqrt(-kappa)
    for kappa in (-1e12, -1e300):
        ideal = 2 * 3 * np.pi / (5 * -kappa * np.sin(2 * np.pi / 5))
        assert vm.geodesic_area_ratio(kappa, n=5) == pytest.approx(ideal, rel=8 * EPS)


@pytest.mark.parametrize("sides", [3, 5, 8, 40])
def test_subnormal_and_tiny_curvature_keep_the_flat_limit(sides):
    """The closed forms' 1/kappa and sin^2(sqrt(kappa)/2) leave the double range for a
    subnormal kappa (inf, and a shape index 1e-3 off, before the series branch): against the
    geodesic polygon (at 60 digits more than kappa has decades), on both sides of the branch's
    threshold and of zero."""
    for value in (5e-324, 1e-320, 2.2250738585072014e-308, 1e-200, 1e-9, 1.1e-8, 1e-7):
        for k in (value, -value):
            # the vertex-built polygon loses as many digits as kappa has decades
            with mpmath.workdps(60 + int(-np.log10(value))):
                ratio = exact.geodesic_area_ratio(mpmath.mpf(k), sides)
                index = exact.geodesic_shape_index(mpmath.mpf(k), sides)
            assert vm.geodesic_area_ratio(k, n=sides) == pytest.approx(float(ratio), rel=4e-16)
            assert vm.geodesic_shape_index(k, n=sides) == pytest.approx(float(index), rel=4e-16)
