"""Ground-state size: independent minimisation, regime structure and stability."""

from __future__ import annotations

import mpmath
import numpy as np
import pytest

import vmelastic as vm
from derive.core.forms import PositiveCubicRoot
from reference import polygon as exact

EPS = 2.0**-53


@pytest.mark.parametrize("sides", [4, 5, 6, 9])
@pytest.mark.parametrize("s0,r", [(3.0, 1.0), (2.0, 0.05), (3.5, 30.0), (1.0, 1e-3)])
def test_ground_state_minimises_the_energy_of_vertex_geometry(sides, s0, r):
    with mpmath.workdps(50):
        ref = exact.ground_state_size(s0, r, sides)
    got = vm.ground_state_size(s0, r, n=sides)
    assert abs(got - ref) / ref < 8 * EPS
    sstar = vm.isoperimetric_quotient(sides)
    assert s0 / sstar < got < 1


def test_compatible_regime_reaches_zero_energy_at_unit_size():
    s0 = 4.1
    assert vm.ground_state_size(s0, 3.0) == 1.0
    lo, hi = 0.0, 1.5  # p(0, theta, 1) rises from s0*(6) to beyond s0: bisect for p = s0
    for _ in range(80):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if vm.perimeter(0.0, mid) < s0 else (lo, mid)
    assert vm.energy(0.0, lo, s0, 3.0, 1.0) < 1e-28


def _reference_deficit(s0, r, sides):
    """1 - ell at 60 digits from the cubic's roots (mpmath polyroots), exact inputs."""
    with mpmath.workdps(60):
        s0, r = mpmath.mpf(s0), mpmath.mpf(r)
        sstar = 2 * mpmath.sqrt(sides * mpmath.tan(mpmath.pi / sides))
        p, q = (r * sstar**2 - 2) / 2, -r * sstar * s0 / 2
        c = r * sstar * (sstar - s0) / 2
        return PositiveCubicRoot.mpmath_value(p, q, c, deficit=1)


@pytest.mark.parametrize("sides", [3, 5, 6, 8])
def test_deficit_keeps_full_relative_accuracy_near_the_critical_shape_index(sides):
    sstar = vm.isoperimetric_quotient(sides)
    worst = 0.0
    for r in np.logspace(-6, 8, 15):
        for gap in (1e-12, 1e-10, 1e-6, 1e-2, 0.5):
            s0 = sstar * (1 - gap)
            ref = _reference_deficit(s0, r, sides)
            got = vm.ground_state_deficit(s0, r, n=sides)
            err = float(abs(got - ref) / ref) / EPS
            worst = max(worst, err)
            # the naive 1 - ell would have error ~ eps/deficit: up to 1e12 eps here
            assert err < 16, (r, gap, err)
            size = vm.ground_state_size(s0, r, n=sides)
            assert abs(size - (1 - ref)) <= 2 * EPS
    print(f"n = {sides}: worst deficit error {worst:.2f} eps over r in [1e-6, 1e8]")


def test_size_is_accurate_over_sixteen_decades_of_r():
    for sides in (4, 6):
        for r in np.logspace(-6, 8, 29):
            for s0 in (0.3, 2.5, 3.6):
                ref = 1 - _reference_deficit(s0, r, sides)
                got = vm.ground_state_size(s0, r, n=sides)
                assert abs(got - ref) / ref < 8 * EPS, (sides, r, s0)


def test_size_is_continuous_across_the_transition():
    sstar = vm.isoperimetric_quotient(6)
    below = vm.ground_state_size(np.nextafter(sstar, 0), 10.0)
    assert 0 < 1 - below < 1e-14
    assert vm.ground_state_size(sstar, 10.0) == 1.0
    assert vm.ground_state_deficit(sstar * 1.01, 10.0) == 0.0


def test_cubic_root_differentiates_implicitly():
    # d/dp and d/dq of the root and of its deficit, against numerical differentiation
    import sympy as sp

    from derive.core.forms import MPMATH_FORMS

    p, q = sp.symbols("p q")
    for deficit in (False, True):
        node = PositiveCubicRoot(p, q, 1 + p + q, *([1] if deficit else []))
        f = sp.lambdify([p, q], node, modules=[MPMATH_FORMS, "mpmath"])
        grad = [sp.lambdify([p, q], sp.diff(node, v), modules=[MPMATH_FORMS, "mpmath"])
                for v in (p, q)]
        with mpmath.workdps(40):
            for pv, qv in (("0.7", "-1.3"), ("-2.5", "-0.4"), ("3.0", "-1e-3")):
                P, Q = mpmath.mpf(pv), mpmath.mpf(qv)
                d_p = mpmath.diff(lambda t, f=f, Q=Q: f(t, Q), P)
                d_q = mpmath.diff(lambda t, f=f, P=P: f(P, t), Q)
                assert abs(grad[0](P, Q) - d_p) < 1e-30 and abs(grad[1](P, Q) - d_q) < 1e-30
