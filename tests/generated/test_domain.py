"""Bad input: a ValueError naming the argument, the offending value and the allowed range."""

from __future__ import annotations

import numpy as np
import pytest

import vmelastic as vm


@pytest.mark.parametrize("call,arg,value,allowed", [
    (lambda: vm.perimeter(0.1, 0.2, n=2), "n", "2", "integer from 3 to 1000000"),
    (lambda: vm.perimeter(0.1, 0.2, n=6.0), "n", "6.0", "integer from 3 to 1000000"),
    (lambda: vm.perimeter(0.1, 0.2, n=True), "n", "True", "integer from 3 to 1000000"),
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
    (lambda: vm.perimeter(10**400, 0.1), "eps", "too large for a float", "(-1, inf)"),
])
def test_bad_input_names_argument_value_and_range(call, arg, value, allowed):
    with pytest.raises(ValueError) as info:
        call()
    message = str(info.value)
    assert message.startswith(arg), message
    assert value in message and allowed in message, message


def test_open_bounds_are_open_at_their_float_as_documented():
    # fl(pi/2) < pi/2, but theta in (-pi/2, pi/2) is checked at the float: refused, as the
    # docstring says; the next double inside is accepted and finite
    for bound in (np.pi / 2, -np.pi / 2):
        with pytest.raises(ValueError, match=r"^theta = .* is out of range"):
            vm.perimeter(0.0, bound)
        assert np.isfinite(vm.perimeter(0.0, np.nextafter(bound, 0.0)))


def test_boundary_values_inside_the_domain_are_accepted():
    assert np.isfinite(vm.perimeter(-1 + 1e-15, 0.0))
    assert vm.ground_state_size(3.0, 0.0) == 1.0  # r = 0: no perimeter stiffness
    assert vm.perimeter(0.0, 0.0, n=3) == pytest.approx(vm.isoperimetric_quotient(3), rel=1e-15)


def test_the_offending_element_of_an_array_is_located():
    eps = np.zeros((2, 3))
    eps[1, 2] = -2.0
    with pytest.raises(ValueError, match=r"index \(1, 2\)"):
        vm.area(eps, 1.0)


@pytest.mark.parametrize("value,piece", [
    ("0.1", "a str '0.1'"), (b"0.1", "a bytes"), (True, "a bool"), (np.bool_(False), "a bool"),
    (1 + 1j, "a complex"), (np.complex128(0.1), "a complex128"), (None, "None"),
    (np.ma.array([0.1, 0.2], mask=[0, 1]), "a masked array"),
    (np.array(["0.1"]), "an array of strings"), (np.array([True]), "an array of bools"),
    (np.array([0.1 + 0j]), "an array of complex numbers"), ([0.1, "x"], "an array of strings"),
    (np.array([0.1, None], dtype=object), "an array holding None"),
])
def test_what_is_not_a_real_number_is_a_type_error_naming_the_argument(value, piece):
    # an ArgumentTypeError: a TypeError (the wrong kind), and a ValueError for old callers
    with pytest.raises(TypeError) as info:
        vm.perimeter(value, 0.1)
    assert isinstance(info.value, ValueError)
    message = str(info.value)
    assert message.startswith("eps must be a real number") and piece in message, message


@pytest.mark.parametrize("value", [True, None, 6.0, "6", np.array([6])])
def test_an_integer_argument_of_the_wrong_kind_is_a_type_error(value):
    with pytest.raises(TypeError, match=r"^n must be"):
        vm.perimeter(0.1, 0.1, n=value)


def test_a_long_bad_argument_gives_a_short_message():
    values = [0.1] * 10**6 + ["x"]
    with pytest.raises(TypeError) as info:
        vm.perimeter(values, 0.1)
    assert len(str(info.value)) < 400


def test_the_domain_check_accepts_what_it_must():
    # integers and integer arrays are real numbers; empty arrays are empty results
    assert vm.perimeter(0, 0) == vm.perimeter(0.0, 0.0)
    assert vm.perimeter(np.arange(3), 0.0).shape == (3,)
    assert vm.perimeter(np.array([], dtype=float), 0.0).shape == (0,)
    assert vm.perimeter(np.array([0.1, 0.2], dtype=object), 0.0).shape == (2,)


@pytest.mark.parametrize("n", [1_000_001, 10**7, 10**100])
def test_the_cost_of_a_call_is_bounded_by_refusing_huge_n(n):
    # the general form sums over n edges: above the documented limit n is refused at once
    with pytest.raises(ValueError, match=r"^n = .* must be an integer from 3 to 1000000"):
        vm.perimeter(0.1, 0.1, n=n)
    assert np.isfinite(vm.perimeter(0.1, 0.1, n=10_000))


def test_an_unemitted_closed_form_names_what_chooses_it_not_a_filled_in_default():
    """The mean-field moduli are emitted for n = 4, 5, 6: another n is refused naming n and
    what exists; the omitted orientation (filled in with its default by then) is not shown
    as if the caller had passed it."""
    with pytest.raises(ValueError) as err:
        vm.stiffest_shear_axis(0.1, 3.7, 1.0, n=3)
    message = str(err.value)
    assert "for n = 3;" in message and message.endswith("emitted: n=4; n=5; n=6")
    assert "phi" not in message and "1.57" not in message
    with pytest.raises(ValueError, match=r"order omitted; n=3 \(with order omitted\)"):
        vm.geodesic_area_ratio(0.1, n=5, order=7)
