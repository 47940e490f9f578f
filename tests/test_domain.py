"""Bad input: a ValueError naming the argument, the offending value and the allowed range."""

from __future__ import annotations

import numpy as np
import pytest

import vmelastic as vm


@pytest.mark.parametrize("call,arg,value,allowed", [
    (lambda: vm.perimeter(0.1, 0.2, n=2), "n", "2", "integer >= 3"),
    (lambda: vm.perimeter(0.1, 0.2, n=6.0), "n", "6.0", "integer >= 3"),
    (lambda: vm.perimeter(0.1, 0.2, n=True), "n", "True", "integer >= 3"),
    (lambda: vm.perimeter(-1.0, 0.2), "eps", "-1.0", "(-1, inf)"),
    (lambda: vm.energy(-1.5, 0.0, 3.0, 1.0, 1.0), "eps", "-1.5", "(-1, inf)"),
    (lambda: vm.ground_state_size(3.0, -0.1), "r", "-0.1", "[0, inf)"),
    (lambda: vm.energy(0.0, 0.0, 3.0, -1e-9, 1.0), "r", "-1e-09", "[0, inf)"),
    (lambda: vm.ground_state_size(0.0, 1.0), "s0", "0.0", "(0, inf)"),
    (lambda: vm.ground_state_deficit(-2.0, 1.0), "s0", "-2.0", "(0, inf)"),
    (lambda: vm.perimeter(0.0, 1.6), "theta", "1.6", "pi/2"),
    (lambda: vm.perimeter(0.0, 0.1, 0.0), "ell", "0.0", "(0, inf)"),
    (lambda: vm.polygon_area(-1.0, 5), "ell0", "-1.0", "(0, inf)"),
    (lambda: vm.perimeter(np.nan, 0.1), "eps", "nan", "not finite"),
    (lambda: vm.perimeter(0.1, np.inf), "theta", "inf", "not finite"),
    (lambda: vm.ground_state_size(np.array([3.0, np.nan]), 1.0), "s0", "nan at index (1,)",
     "not finite"),
    (lambda: vm.energy(0.0, 0.0, 3.0, 1.0, 1.0, phi=np.inf), "phi", "inf", "not finite"),
    (lambda: vm.perimeter("a", 0.1), "eps", "'a'", "real number"),
])
def test_bad_input_names_argument_value_and_range(call, arg, value, allowed):
    with pytest.raises(ValueError) as info:
        call()
    message = str(info.value)
    assert message.startswith(arg), message
    assert value in message and allowed in message, message


def test_boundary_values_inside_the_domain_are_accepted():
    # fl(pi/2) < pi/2: a valid angle with a finite tangent
    assert np.isfinite(vm.perimeter(0.0, np.pi / 2))
    assert np.isfinite(vm.perimeter(-1 + 1e-15, 0.0))
    assert vm.ground_state_size(3.0, 0.0) == 1.0  # r = 0: no perimeter stiffness
    assert vm.perimeter(0.0, 0.0, n=3) == pytest.approx(vm.isoperimetric_quotient(3), rel=1e-15)


def test_the_offending_element_of_an_array_is_located():
    eps = np.zeros((2, 3))
    eps[1, 2] = -2.0
    with pytest.raises(ValueError, match=r"index \(1, 2\)"):
        vm.area(eps, 1.0)
