"""Critical strain, Landau coefficients, exact tilt and bulk modulus against independent
references: the polygon built vertex by vertex, differentiated and minimised at 50 digits."""

from __future__ import annotations

import random

import mpmath
import numpy as np
import pytest

import vmelastic as vm
from derive.physics.transition import LANDAU_SIDES
from reference import polygon as exact

EPS = 2.0**-53
HALF_PI = mpmath.pi / 2


def _ground(s0, r, sides):
    return exact.ground_state_size(mpmath.mpf(s0), mpmath.mpf(r), sides)


@pytest.mark.parametrize("sides", [3, 4, 5, 6, 8, 11])
def test_critical_strain_is_where_the_regular_perimeter_meets_s0(sides):
    sstar = vm.isoperimetric_quotient(sides)
    with mpmath.workdps(50):
        exact_sstar = exact.isoperimetric_quotient(sides)
        for s0 in (0.8 * sstar, 0.99 * sstar, 1.05 * sstar):
            for r in (1e-4, 1.0, 1e4):
                ref = mpmath.mpf(s0) / (exact_sstar * _ground(s0, r, sides)) - 1
                got = vm.critical_strain(s0, r, n=sides)
                # eps* is well conditioned in s0 and r away from s0*: a few ulps. For an n
                # without a closed form s0*(n) is computed at run time, and its rounding
                # (about one ulp of 1 + eps*) is inherited, as the docstring says.
                bound = abs(ref) if sides in LANDAU_SIDES else abs(ref) + abs(1 + ref)
                assert abs(got - ref) <= 8 * EPS * bound, (s0, r, got, float(ref))


def test_critical_strain_keeps_relative_accuracy_next_to_s0_star():
    sstar = vm.isoperimetric_quotient(6)
    for gap in (1e-12, 1e-9, 1e-6):
        for r in (1e-6, 1.0, 1e8):
            s0 = sstar * (1 - gap)
            with mpmath.workdps(60):
                sm, rm = mpmath.mpf(s0), mpmath.mpf(r)
                st = 2 * mpmath.sqrt(6 * mpmath.tan(mpmath.pi / 6))
                p, q = (rm * st**2 - 2) / 2, -rm * st * sm / 2
                roots = mpmath.polyroots([1, 0, p, q], maxsteps=200, extraprec=400)
                ell = max(mpmath.re(z) for z in roots if abs(mpmath.im(z)) < 1e-40)
                ref = sm / (st * ell) - 1
            got = vm.critical_strain(s0, r)
            assert abs(got - ref) <= 16 * EPS * abs(ref), (gap, r)


@pytest.mark.parametrize("sides,phi", [(6, None), (6, 0.4), (4, None), (4, 0.3), (3, 0.7),
                                       (5, None), (8, 0.2), (7, 1.1), (12, 0.25)])
def test_landau_coefficients_are_tilt_derivatives_of_vertex_geometry(sides, phi):
    rng = random.Random(sides)
    orient = HALF_PI if phi is None else mpmath.mpf(phi)
    kw = {"n": sides} if phi is None else {"n": sides, "phi": phi}
    with mpmath.workdps(50):
        for _ in range(2):
            eps, s0, r = rng.uniform(-0.2, 0.2), rng.uniform(3.0, 4.5), rng.uniform(0.5, 20)
            ell = _ground(s0, r, sides)
            d = {k: exact.tilt_derivative(eps, s0, r, ell, sides, orient, k) for k in range(2, 7)}
            refs = {"landau_alpha": d[2], "landau_beta": d[4] / 6, "landau_gamma": d[6] / 120,
                    "landau_cubic_term": d[3] / 6, "landau_quintic_term": d[5] / 120}
            scale = max(abs(v) for v in refs.values())
            for name, ref in refs.items():
                got = getattr(vm, name)(eps, s0, r, **kw)
                assert abs(got - ref) <= 1e-12 * scale, (name, got, float(ref))


def test_odd_orders_vanish_except_for_triangles_squares_and_hexagons_off_axis():
    for sides in (3, 4, 5, 6, 7, 8, 9, 10, 12):
        for phi in (0.0, 0.37, 1.1):
            e3 = vm.landau_cubic_term(-0.05, 3.5, 2.0, n=sides, phi=phi)
            if sides in (3, 4, 6) and phi != 0.0:
                assert abs(e3) > 1e-6
            else:
                assert e3 == 0.0 or abs(e3) < 1e-15
        assert vm.landau_cubic_term(-0.05, 3.5, 2.0, n=sides) == 0.0  # main-text orientation


def test_square_alpha_depends_on_orientation_other_polygons_do_not():
    a = [vm.landau_alpha(0.01, 3.9, 2.0, n=4, phi=p) for p in (0.0, 0.3, np.pi / 4)]
    assert max(a) - min(a) > 0.1 * abs(a[0])
    for sides in (3, 5, 6, 7, 8):
        b = [vm.landau_alpha(0.01, 3.9, 2.0, n=sides, phi=p) for p in (0.0, 0.3, 1.0)]
        assert max(b) - min(b) <= 1e-14 * abs(b[0])


@pytest.mark.parametrize("sides,phi", [(6, None), (6, 0.3), (4, 0.2), (5, None), (3, 1.0)])
def test_exact_tilt_solves_p_equals_s0_on_vertex_geometry(sides, phi):
    orient = HALF_PI if phi is None else mpmath.mpf(phi)
    kw = {"n": sides} if phi is None else {"n": sides, "phi": phi}
    s0, r = 0.97 * vm.isoperimetric_quotient(sides), 10.0
    estar = vm.critical_strain(s0, r, n=sides)
    with mpmath.workdps(50):
        ell = _ground(s0, r, sides)
        exact_estar = mpmath.mpf(s0) / (exact.isoperimetric_quotient(sides) * ell) - 1
        for below in (1e-10, 1e-6, 1e-3, 0.1, 0.4):
            eps = estar - below
            got = vm.minimising_tilt(eps, s0, r, **kw)
            t_got = mpmath.tan(mpmath.mpf(got))  # bracket in t = tan(theta), t > 0
            ref = mpmath.atan(mpmath.findroot(
                lambda t, eps=eps: exact.perimeter(eps, mpmath.atan(t), ell, sides, orient) - s0,
                (t_got / 2, 2 * t_got), solver="anderson", tol=mpmath.mpf(10) ** -45))
            # theta ~ sqrt(eps* - eps): the rounding of eps* (half an ulp, measured here)
            # reaches theta halved relative to the gap; the solver may add a few ulps more
            gap = mpmath.mpf(exact_estar) - mpmath.mpf(eps)
            inherited = abs(mpmath.mpf(estar) - exact_estar) / (2 * gap)
            assert abs(got - ref) <= (32 * EPS + inherited) * abs(ref), (below, got, float(ref))
        assert vm.minimising_tilt(estar + 1e-9, s0, r, **kw) == 0.0


def test_landau_tilt_approaches_exact_tilt_linearly_in_distance_to_eps_star():
    s0, r = 3.6, 10.0
    estar = vm.critical_strain(s0, r)
    errors = []
    for below in (1e-2, 1e-3, 1e-4, 1e-5):
        exact_tilt = vm.minimising_tilt(estar - below, s0, r)
        landau = vm.landau_tilt(estar - below, s0, r)
        errors.append(abs(landau - exact_tilt) / exact_tilt)
    ratios = [errors[k] / errors[k + 1] for k in range(3)]
    assert all(8 < q < 12 for q in ratios), (errors, ratios)


@pytest.mark.parametrize("s0,r", [(3.6, 10.0), (3.6, 1.0), (3.9, 2.0)])
def test_bulk_modulus_matches_finite_differences_of_brute_force_minimisation(s0, r):
    estar = vm.critical_strain(s0, r)
    with mpmath.workdps(50):
        for offset in (-0.05, -1e-4, 1e-4, 0.05):
            eps = estar + offset
            ref = exact.bulk_modulus(mpmath.mpf(eps), mpmath.mpf(s0), mpmath.mpf(r), 6, HALF_PI)
            got = vm.bulk_modulus(eps, s0, r)
            assert abs(got - ref) <= 1e-14 * abs(ref), (offset, got, float(ref))
    jump = vm.bulk_modulus(estar + 1e-9, s0, r) - vm.bulk_modulus(estar - 1e-9, s0, r)
    assert jump == pytest.approx(vm.bulk_modulus_jump(r), rel=1e-7)


def test_minimised_energy_equals_brute_force_minimum():
    s0, r = 3.6, 10.0
    estar = vm.critical_strain(s0, r)
    with mpmath.workdps(50):
        for eps in (estar - 0.1, estar - 1e-5, estar + 1e-5, estar + 0.1):
            ref = exact.minimised_energy(mpmath.mpf(eps), mpmath.mpf(s0), mpmath.mpf(r), 6,
                                         HALF_PI)
            assert abs(vm.minimised_energy(eps, s0, r) - ref) <= 1e-14 * ref


def test_asymmetry_is_dilation_minus_compression():
    for s0 in (3.5, 3.72, 3.8):
        for x in (0.002, 0.05):
            k = vm.bulk_modulus(x, s0, 10.0) - vm.bulk_modulus(-x, s0, 10.0)
            assert vm.bulk_modulus_asymmetry(x, s0, 10.0) == pytest.approx(k, rel=1e-13)


def test_landau_bulk_modulus_is_exact_at_eps_star_and_errs_linearly_below():
    s0, r = 3.6, 10.0
    estar = vm.critical_strain(s0, r)
    errors = []
    for below in (1e-4, 1e-5, 1e-6, 1e-7):
        exact_k = vm.bulk_modulus(estar - below, s0, r)
        errors.append(abs(vm.landau_bulk_modulus(estar - below, s0, r) - exact_k) / exact_k)
    ratios = [errors[k] / errors[k + 1] for k in range(3)]
    assert all(9 < q < 11 for q in ratios), (errors, ratios)
    above = estar + 0.01
    assert vm.landau_bulk_modulus(above, s0, r) == vm.bulk_modulus(above, s0, r)
