"""Property-based checks of every public function, generated from the declared domains.

For each declaration with a Python function: valid inputs give finite floats of the right
kind (a float for scalars, an array of the broadcast shape for arrays, a tuple for a bundle);
an array call equals the scalar calls bit for bit; a value outside an argument's domain, or
NaN or an infinity, is a ValueError naming that argument; a value of the wrong kind is a
TypeError naming it; a bundle equals its single functions bit for bit. The strategies come
from ``derive.core.symbols.ARGUMENTS`` and the declarations' axes (no derivation needed).
"""

from __future__ import annotations

import fractions
import inspect
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import vmelastic as vm
from derive.core.registry import Orders, Orientation, Sides, Values, declarations
from derive.core.symbols import ARGUMENTS

from tests.support import numerics

DECLS = {name: d for name, d in sorted(declarations().items()) if d.python}
SETTINGS = settings(max_examples=30, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
#: magnitude cap of unbounded arguments: large enough to reach the far regime of every
#: function, small enough that no exact result leaves the double range
CAP = 1e6


def _axis(decl, kind):
    return next((a for a in decl.axes if isinstance(a, kind)), None)


def _integer_choices(decl, name):
    """Values of an integer argument the package emits or supports in general form."""
    for axis in decl.axes:
        if getattr(axis, "key", None) != name:
            continue
        if isinstance(axis, Sides):
            return list(axis.defaults) + ([9, 40] if axis.general else [])
        if isinstance(axis, Orders):
            return ([None] if axis.exact else []) + list(axis.defaults)
        if isinstance(axis, Values):
            return list(axis.values)
    domain = ARGUMENTS[name].domain
    return [int(domain.lower), int(domain.lower) + 3]


def _bounds(name, ints):
    domain = ARGUMENTS[name].domain

    def value(b):
        return None if b is None else numerics.float_bound(b, ints)

    return value(domain.lower), value(domain.upper), domain.lower_open, domain.upper_open


def _real(name, ints):
    lo, hi, lo_open, hi_open = _bounds(name, ints)
    return st.floats(min_value=-CAP if lo is None else lo, max_value=CAP if hi is None else hi,
                     exclude_min=lo_open and lo is not None,
                     exclude_max=hi_open and hi is not None,
                     allow_nan=False, allow_infinity=False)


def _real_names(decl):
    return [a.name for a in decl.args if not ARGUMENTS[a.name].domain.integer
            and a.name != "phi"]


def _int_names(decl):
    return [a.name for a in decl.args if ARGUMENTS[a.name].domain.integer]


@st.composite
def calls(draw, decl, size=None):
    """(keyword arguments, integer arguments) of a valid call; arrays of ``size`` if given."""
    ints = {k: draw(st.sampled_from(_integer_choices(decl, k))) for k in _int_names(decl)}
    kwargs = {k: v for k, v in ints.items() if v is not None}
    for name in _real_names(decl):
        strategy = _real(name, ints)
        kwargs[name] = (draw(strategy) if size is None else
                        np.array(draw(st.lists(strategy, min_size=size, max_size=size))))
    if _axis(decl, Orientation) is not None and "phi" in [a.name for a in decl.args]:
        phi = draw(st.one_of(st.none(), st.floats(-10, 10)))
        if phi is not None:
            kwargs["phi"] = phi
    _assume_series_range(decl, kwargs)
    assume(numerics.meets_requirements(decl.requires, kwargs))
    return kwargs


def _assume_series_range(decl, kwargs):
    """Inside the declared range of the truncated series when an order is given."""
    orders = _axis(decl, Orders)
    if orders is None or orders.valid is None:
        return
    order = kwargs.get("order", _default(decl, "order"))
    if order is None:
        return
    assume(numerics.within_series_range(orders.valid, kwargs))


def _default(decl, name):
    return inspect.signature(getattr(vm, decl.name)).parameters[name].default


def _call(decl, kwargs):
    try:
        return getattr(vm, decl.name)(**kwargs)
    except ValueError as err:  # documented refusals of a valid-looking combination
        text = str(err)
        if "no closed form emitted" in text or "depends on the orientation" in text:
            assume(False)
        raise


def _no_quartic_minimum(kwargs):
    """Where landau_tilt's docstring says it is NaN: alpha < 0 and beta <= 0 (at r = 0, where
    both vanish, their signs as r -> 0+)."""
    kwargs = {**kwargs, "r": max(kwargs["r"], 1e-300)}
    return vm.landau_alpha(**kwargs) < 0 and vm.landau_beta(**kwargs) <= 0


def _below_eps_star(kwargs):
    """eps < eps*: the floppy branch."""
    return kwargs["eps"] < vm.critical_strain(kwargs["s0"], kwargs["r"], n=kwargs.get("n", 6))


def _isotropic_in_shear(kwargs):
    """Where stiffest_shear_axis is NaN: the rigid branch of a polygon other than the
    square, where every axis is principal."""
    return kwargs.get("n", 6) != 4 and not _below_eps_star({**kwargs, "n": kwargs.get("n", 6)})


#: NaN results that a docstring documents, with the condition it states
DOCUMENTED_NAN = {"landau_tilt": _no_quartic_minimum, "stiffest_shear_axis": _isotropic_in_shear}


def _vanishing_tilted_cell(kwargs):
    """Where the honeycomb's non-affine Young's modulus and Poisson's ratio, about -1/a on the
    floppy branch, exceed the double range (their docstrings say so): a current cell side
    ell (1 + eps) below 1e-150, so a < 1e-300."""
    side = vm.ground_state_size(kwargs["s0"], kwargs["r"]) * (1 + kwargs["eps"])
    return _below_eps_star(kwargs) and side < 1e-150


#: results beyond the double range that a docstring documents, with the condition it states
DOCUMENTED_OVERFLOW = dict.fromkeys(("nonaffine_youngs_modulus", "nonaffine_poissons_ratio"),
                                    _vanishing_tilted_cell)


def _outputs(result, bundle):
    return list(result) if bundle else [result]


@pytest.mark.parametrize("name", DECLS)
def test_valid_scalars_give_finite_floats(name):
    decl = DECLS[name]

    @SETTINGS
    @given(calls(decl))
    def check(kwargs):
        # no hidden overflow or invalid operation either (gradual underflow is benign)
        with np.errstate(over="raise", divide="raise", invalid="raise", under="ignore"):
            try:
                result = _call(decl, kwargs)
            except FloatingPointError as err:
                if name in DOCUMENTED_OVERFLOW and DOCUMENTED_OVERFLOW[name](kwargs):
                    return
                raise AssertionError(f"{name}({kwargs}): floating-point {err}") from None
        for out in _outputs(result, decl.bundle):
            assert type(out) is float, (kwargs, type(out))
            if math.isnan(out) and name in DOCUMENTED_NAN:
                assert DOCUMENTED_NAN[name](kwargs), (kwargs, "NaN where none is documented")
                continue
            assert math.isfinite(out), (kwargs, out)

    check()


@pytest.mark.parametrize("name", DECLS)
def test_an_array_call_equals_the_scalar_calls_bit_for_bit(name):
    decl = DECLS[name]

    @SETTINGS
    @given(calls(decl, size=3))
    def check(kwargs):
        arrays = _outputs(_call(decl, kwargs), decl.bundle)
        for i in range(3):
            one = {k: (v[i] if isinstance(v, np.ndarray) else v) for k, v in kwargs.items()}
            scalars = _outputs(_call(decl, one), decl.bundle)
            for arr, sca in zip(arrays, scalars, strict=True):
                assert isinstance(arr, np.ndarray) and arr.shape == (3,)
                assert arr[i].tobytes() == np.float64(sca).tobytes(), (one, arr[i], sca)

    if not _real_names(decl):
        pytest.skip(f"{name} takes no array argument")
    check()


def _outside(name, ints):
    lo, hi, lo_open, hi_open = _bounds(name, ints)
    bad = [st.just(math.nan), st.just(math.inf), st.just(-math.inf)]
    if lo is not None:
        bad.append(st.floats(max_value=lo, exclude_max=not lo_open, allow_nan=False,
                             allow_infinity=False, min_value=-1e300))
    if hi is not None:
        bad.append(st.floats(min_value=hi, exclude_min=not hi_open, allow_nan=False,
                             allow_infinity=False, max_value=1e300))
    return st.one_of(*bad)


@pytest.mark.parametrize("name", DECLS)
def test_a_value_outside_the_domain_is_a_value_error_naming_the_argument(name):
    decl = DECLS[name]
    reals = _real_names(decl)

    @SETTINGS
    @given(calls(decl), st.data())
    def check(kwargs, data):
        arg = data.draw(st.sampled_from(reals))
        ints = {k: kwargs.get(k, _default(decl, k)) for k in _int_names(decl)}
        kwargs[arg] = data.draw(_outside(arg, ints))
        with pytest.raises(ValueError) as info:
            getattr(vm, name)(**kwargs)
        assert str(info.value).startswith(f"{arg} = "), str(info.value)

    if not reals:
        pytest.skip(f"{name} takes no real argument")
    check()


#: what is not a real number: text, raw bytes in any container, bools, complex numbers,
#: dates and durations, a matrix (whose * is a matrix product)
WRONG_KINDS = ["0.5", None, 0.5 + 0.5j, True, b"1", bytearray(b"1"), memoryview(b"1"),
               np.array(["x"]), [0.5, "x"], np.matrix([[0.5]]), np.timedelta64(1, "s"),
               np.datetime64("2026-12-17"), np.array([1], dtype="m8[s]")]

#: real numbers that no float64 holds, and arrays numpy.nditer cannot iterate
UNREPRESENTABLE = [np.longdouble("1e400"), np.array([np.longdouble("-1e400")]), 10**400,
                   [0.5, -(10**400)], np.zeros((1,) * 33)]


@pytest.mark.parametrize("name", DECLS)
def test_a_value_beyond_the_double_range_is_a_value_error_naming_the_argument(name):
    decl = DECLS[name]
    reals = _real_names(decl)

    @SETTINGS
    @given(calls(decl), st.data())
    def check(kwargs, data):
        arg = data.draw(st.sampled_from(reals))
        kwargs[arg] = data.draw(st.sampled_from(UNREPRESENTABLE))
        with pytest.raises(ValueError) as info:
            getattr(vm, name)(**kwargs)
        assert str(info.value).startswith(f"{arg} "), str(info.value)
        assert "too large for a float" in str(info.value) or "dimensions" in str(info.value)

    if not reals:
        pytest.skip(f"{name} takes no real argument")
    check()


@pytest.mark.parametrize("name", DECLS)
def test_the_same_values_in_another_kind_or_layout_give_the_same_bits(name):
    decl = DECLS[name]

    @SETTINGS
    @given(calls(decl, size=3), st.sampled_from(["reversed", "fractions", "strided"]))
    def check(kwargs, how):
        want = _outputs(_call(decl, kwargs), decl.bundle)
        if how == "reversed":  # a view with negative strides
            other = {k: v[::-1].copy()[::-1] if isinstance(v, np.ndarray) else v
                     for k, v in kwargs.items()}
        elif how == "fractions":  # exact rationals of the same values (zeros keep their sign)
            other = {k: [fractions.Fraction(float(x)) if x else x for x in v]
                     if isinstance(v, np.ndarray) else v for k, v in kwargs.items()}
        else:  # every other element of a longer array
            other = {k: np.repeat(v, 2)[::2] if isinstance(v, np.ndarray) else v
                     for k, v in kwargs.items()}
        got = _outputs(_call(decl, other), decl.bundle)
        for g, w in zip(got, want, strict=True):
            assert np.asarray(g).tobytes() == np.asarray(w).tobytes(), (how, kwargs)

    if not _real_names(decl):
        pytest.skip(f"{name} takes no array argument")
    check()


@pytest.mark.parametrize("name", DECLS)
def test_a_value_of_the_wrong_kind_is_a_type_error_naming_the_argument(name):
    decl = DECLS[name]
    reals = _real_names(decl)

    @SETTINGS
    @given(calls(decl), st.data())
    def check(kwargs, data):
        arg = data.draw(st.sampled_from(reals))
        kwargs[arg] = data.draw(st.sampled_from(WRONG_KINDS))
        with pytest.raises(TypeError) as info:
            getattr(vm, name)(**kwargs)
        assert str(info.value).startswith(f"{arg} must be a real number"), str(info.value)

    if not reals:
        pytest.skip(f"{name} takes no real argument")
    check()


BUNDLES = [name for name, d in DECLS.items() if d.bundle]


@pytest.mark.parametrize("name", BUNDLES)
def test_a_bundle_equals_its_single_functions_bit_for_bit(name):
    decl = DECLS[name]

    @SETTINGS
    @given(calls(decl, size=5))
    def check(kwargs):
        together = getattr(vm, name)(**kwargs)
        # the members come first (a value-and-gradient bundle has more outputs than members)
        assert len(together) >= len(decl.depends)
        for member, out in zip(decl.depends, together[:len(decl.depends)], strict=True):
            alone = getattr(vm, member)(**kwargs)
            assert out.tobytes() == alone.tobytes(), (member, kwargs)

    check()
