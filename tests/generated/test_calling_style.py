"""The calling style a user meets: what a function does not depend on is said where the call
fails and in the first line of its help; names say what is returned; the sphere functions
say which to use."""

from __future__ import annotations

import inspect

import mpmath
import numpy as np
import pytest

import vmelastic as vm
from reference import polygon as ref


def test_the_jump_of_k_says_it_does_not_depend_on_s0_where_the_call_fails():
    s0, r = 3.6, 10.0
    with pytest.raises(TypeError, match=r"takes 1 positional argument \(r\) but 2 were given: "
                       r"bulk_modulus_jump does not depend on s0 or ell; call "
                       r"bulk_modulus_jump\(r, \*, n=6\)"):
        vm.bulk_modulus_jump(s0, r, n=5)
    with pytest.raises(TypeError, match="unexpected keyword argument 's0'.*does not depend "
                       "on s0 or ell"):
        vm.bulk_modulus_jump(r, s0=s0)
    # the right call is untouched, and help() shows the real signature
    assert vm.bulk_modulus_jump(r, n=5) == vm.bulk_modulus_jump(r=r, n=5)
    assert str(inspect.signature(vm.bulk_modulus_jump)).startswith("(r: 'ArrayLike', *, n")
    first = vm.bulk_modulus_jump.__doc__.strip().splitlines()[0]
    assert "independent of s0 and ell" in first
    # and it is what it says: the jump of K at eps*, whatever s0
    for s in (3.0, 3.6, 3.9):
        star = vm.critical_strain(s, r, n=5)
        above = vm.bulk_modulus(star, s, r, n=5)
        below = vm.bulk_modulus(star - 1e-9 * max(1.0, abs(star)), s, r, n=5)
        assert above - below == pytest.approx(vm.bulk_modulus_jump(r, n=5), rel=1e-6)


def test_other_argument_errors_are_the_usual_ones():
    with pytest.raises(ValueError, match="^r"):
        vm.bulk_modulus_jump(-1.0)
    with pytest.raises(TypeError, match="takes 3 positional"):
        vm.bulk_modulus(0.1, 3.6, 10.0, 6)


def test_the_asymmetry_takes_the_strains_magnitude_as_eps_abs():
    assert list(inspect.signature(vm.bulk_modulus_asymmetry).parameters)[:3] == [
        "eps_abs", "s0", "r"]
    x, s0, r = 0.05, 3.6, 10.0
    direct = vm.bulk_modulus(x, s0, r) - vm.bulk_modulus(-x, s0, r)
    assert vm.bulk_modulus_asymmetry(eps_abs=x, s0=s0, r=r) == pytest.approx(direct, rel=1e-12)
    with pytest.raises(ValueError, match="^eps_abs"):
        vm.bulk_modulus_asymmetry(-0.05, s0, r)


def test_the_printed_pentagon_function_returns_a_shape_index_and_the_shift_is_its_own():
    cells = np.array([20.0, 100.0, 1000.0, 1e6])
    printed = vm.printed.printed_pentagon_shape_index(cells)
    # a shape index: it tends to the printed 3.812 (s0*(5) to three decimals) as N grows
    assert np.all((printed > 3.6) & (printed < 3.812)) and np.all(np.diff(printed) > 0)
    assert vm.printed.printed_pentagon_shape_index(1e12) == pytest.approx(3.812, rel=1e-11)
    assert not hasattr(vm.printed, "printed_pentagon_shift")
    shift = vm.sphere_critical_shift(cells)
    # the difference of two shape indices near 3.8 is good to their ulps (4.4e-16) only
    np.testing.assert_allclose(shift, vm.sphere_critical_shape_index(cells)
                               - vm.isoperimetric_quotient(5), rtol=1e-12, atol=2e-15)
    assert np.all(shift < 0)


@pytest.mark.parametrize("cells", [12.0, 1e3, 1e9, 1e15, 1e150])
@pytest.mark.parametrize("order", [1, 2])
def test_the_shift_keeps_its_digits_where_the_difference_of_shape_indices_loses_them(cells,
                                                                                     order):
    with mpmath.workdps(50):
        sstar = ref.isoperimetric_quotient(5)
        r2 = 1 / (5 * mpmath.cos(mpmath.pi / 5) ** 2 * mpmath.tan(mpmath.pi / 5))
        kappa = 4 * mpmath.pi * r2 / mpmath.mpf(cells)
        f = (7 + mpmath.sqrt(5)) / 12  # f(5): the first-order area ratio 1 - kappa f/12
        c2 = {1: 0, 2: 1}[order]
        ratio = 1 - kappa * f / 12 + c2 * _second_order_coefficient() * kappa**2
        exact = sstar * (mpmath.sqrt(ratio) - 1)
    got = vm.sphere_critical_shift(cells, order=order)
    assert got == pytest.approx(float(exact), rel=4e-15)


def _second_order_coefficient():
    """The kappa^2 coefficient of the straight pentagon's area ratio, from the 50-digit
    reference (a fit through two tiny kappa)."""
    k1, k2 = mpmath.mpf("1e-12"), mpmath.mpf("2e-12")
    f = (7 + mpmath.sqrt(5)) / 12
    a1 = (ref.straight_polygon_area_ratio(k1, 5) - 1 + k1 * f / 12) / k1**2
    a2 = (ref.straight_polygon_area_ratio(k2, 5) - 1 + k2 * f / 12) / k2**2
    return 2 * a1 - a2  # removes the kappa^3 term


@pytest.mark.parametrize("name", ["sphere_critical_shape_index", "sphere_critical_shift",
                                  "sphere_geodesic_shape_index"])
def test_each_sphere_function_says_which_to_use_and_why_the_models_differ(name):
    doc = " ".join(getattr(vm, name).__doc__.split())
    assert "Which to use: sphere_geodesic_shape_index for the rigidity threshold" in doc
    assert "about five times smaller" in doc and "not geodesics" in doc
    # and the factor is what the functions give at large N
    cells = 1e6
    straight = vm.sphere_critical_shift(cells)
    geodesic = vm.sphere_geodesic_shape_index(cells) - vm.isoperimetric_quotient(5)
    assert 4.0 < geodesic / straight < 6.0


def test_the_straight_edged_sphere_model_is_a_series_only_the_geodesic_one_exact():
    with pytest.raises((TypeError, ValueError), match="order"):
        vm.sphere_critical_shape_index(100.0, order=None)
    assert "order" not in inspect.signature(vm.sphere_geodesic_shape_index).parameters


def _public():
    return sorted(n for n in dir(vm) if not n.startswith("_") and callable(getattr(vm, n))
                  and getattr(getattr(vm, n), "__module__", "").startswith("vmelastic"))


@pytest.mark.parametrize("name", _public())
def test_each_docstring_opens_with_one_line_that_says_what_the_number_is(name):
    from derive.core.ir import SUMMARY_WIDTH, UNITS

    doc = getattr(vm, name).__doc__
    first, second = doc.splitlines()[:2]
    assert first.endswith(".") and len(first) <= SUMMARY_WIDTH and second.strip() == ""
    # the units, when it has some, in the words of the Conventions page
    phrases = [p for p in UNITS.values() if p in first]
    assert len(phrases) <= 1 and (not phrases or first.endswith(f"{phrases[0]}.")
                                  or "; independent of" in first), first
