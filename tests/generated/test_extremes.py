"""Valid inputs at the edges of the double range, and inputs of unusual kinds and layouts:
the right number or a named error, never a wrong number; dask arrays stay lazy; memory stays
a few blocks beyond the output."""

from __future__ import annotations

import decimal
import fractions
import math
import tracemalloc

import mpmath
import numpy as np
import pytest

import vmelastic as vm
from vmelastic import _runtime

from tests.physics.test_ground_state import _reference_deficit

EPS = 2.0**-53
#: a long double wider than float64 (x86-64 Linux), in which a point whose intermediates leave
#: the double range is evaluated again
EXTENDED = np.finfo(np.longdouble).maxexp > np.finfo(float).maxexp
rng = np.random.default_rng(27)


def _vertices(count, size=None):
    """Vertices in the positive octant: every pairwise angle below pi/2, where the
    triangle's arctangent form holds."""
    shape = (3 * count,) if size is None else (3 * count, size)
    return rng.uniform(0.1, 1.0, shape)


SPHERE = [(vm.sphere.arc_angle, 2), (vm.sphere.arc_angle_with_gradient, 2),
          (vm.sphere.triangle_solid_angle, 3), (vm.sphere.triangle_solid_angle_with_gradient, 3)]


def _as_tuple(x):
    return x if isinstance(x, tuple) else (x,)


@pytest.mark.parametrize("function,count", SPHERE)
@pytest.mark.parametrize("exponent", [-1000, -700, -340, 500, 1000])
def test_only_directions_count_at_any_scale_of_the_vertices(function, count, exponent):
    # a vertex scaled by 2**k: the same angle bit for bit, the gradient in that vertex
    # scaled by 2**-k exactly (vertices of 1e155 used to give 0.0, of 1e-100 an error)
    verts = _vertices(count, 64)
    verts[:, 0] = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0][:3 * count]
    want = _as_tuple(function(*verts))
    scaled = verts.copy()
    scaled[:3] = np.ldexp(verts[:3], exponent)
    if exponent < -900 and len(want) > 1:  # the gradient would be beyond the double range
        with pytest.raises(ValueError, match=r"^max\(\|ax\|, \|ay\|, \|az\|\) = .* must be "
                                             r"> 1e-280 \(the gradient"):
            function(*scaled)
        return
    got = _as_tuple(function(*scaled))
    assert got[0].tobytes() == want[0].tobytes()
    for j in range(1, len(want)):
        back = np.ldexp(want[j], -exponent) if j <= 3 else want[j]
        assert got[j].tobytes() == back.tobytes(), j


def test_huge_and_tiny_vertices_give_the_right_angle():
    for scale in (1e155, 1e300, 1e-100, 1e-170, 1e-300):
        assert vm.sphere.arc_angle(scale, 0, 0, 0, scale, 0) == math.pi / 2
        assert vm.sphere.triangle_solid_angle(scale, 0, 0, 0, scale, 0, 0, 0,
                                              scale) == pytest.approx(math.pi / 2, rel=EPS)
    with pytest.raises(ValueError, match=r"^max\(\|bx\|, \|by\|, \|bz\|\) = 0\.0 must be > "
                                         r"0\.0 \(vertex b at the origin"):
        vm.sphere.arc_angle(1.0, 0, 0, 0, 0, 0)


@pytest.mark.parametrize("function", [vm.area_element, vm.metric_determinant])
@pytest.mark.parametrize("order", [1, 2, 4])
@pytest.mark.filterwarnings("ignore:overflow:RuntimeWarning", "ignore:invalid:RuntimeWarning")
def test_the_series_range_holds_where_its_parameter_overflows(function, order):
    with pytest.raises(ValueError, match=r"^curvature\*\(x\*\*2 \+ y\*\*2\) = 5e\+319 at index "
                                         r"\(1,\) is outside the range of the truncated"):
        function(np.array([0.5, 1e160]), 0.0, 0.5, order=order)
    if EXTENDED:  # the parameter is zero, or within the range, although x**2 overflows
        assert function(1e160, 1e160, 0.0, order=order) == 1.0
        assert math.isfinite(function(1e160, 0.0, 1e-320, order=order))


@pytest.mark.skipif(not EXTENDED, reason="needs a long double wider than float64")
@pytest.mark.filterwarnings("ignore:overflow:RuntimeWarning", "ignore:invalid:RuntimeWarning")
def test_valid_inputs_whose_intermediates_leave_the_double_range_give_finite_values():
    # r = 3.2e307: the cubic's coefficient 6.9 r overflows; the size tends to its limit
    far = vm.ground_state_size(3.0, 3.2e307)
    assert far == pytest.approx(vm.ground_state_size(3.0, 1e300), rel=4 * EPS)
    # s0 = 1e-200: s0**2 underflows; the modulus is continuous in s0 there
    k = vm.landau_bulk_modulus(-0.5, 1e-200, 1.0)
    assert k == pytest.approx(vm.landau_bulk_modulus(-0.5, 1e-150, 1.0), rel=1e-12)
    # phi = 1e308: 6 phi overflows; the coefficient is 2 pi periodic in phi
    with mpmath.workdps(400):
        reduced = float(mpmath.fmod(mpmath.mpf(1e308), 2 * mpmath.pi))
    beta = vm.landau_beta(0.1, 3.0, 0.5, phi=1e308)
    assert beta == pytest.approx(vm.landau_beta(0.1, 3.0, 0.5, phi=reduced), rel=1e-13)


@pytest.mark.parametrize("sides", [3, 5, 6, 8])
def test_the_deficit_at_the_float_just_below_the_critical_shape_index(sides):
    # fl(s0*) lies below s0* for these n (or above): the branch is chosen by s0* itself
    sstar = vm.isoperimetric_quotient(sides)
    for s0 in (sstar, np.nextafter(sstar, 0), np.nextafter(sstar, 9)):
        with mpmath.workdps(60):
            exact = 2 * mpmath.sqrt(sides * mpmath.tan(mpmath.pi / sides))
            below = mpmath.mpf(s0) < exact
        got = vm.ground_state_deficit(s0, 1.0, n=sides)
        if below:
            ref = _reference_deficit(s0, 1.0, sides)
            assert abs(got - ref) <= 16 * EPS * ref, (s0, got, ref)
        else:
            assert got == 0.0


@pytest.mark.parametrize("size", [900, 3 * _runtime.BLOCK + 5])
def test_every_block_reaches_the_kernel_as_contiguous_float64(size):
    # whatever the layout it came in: NumPy's SIMD loops (AVX-512 sin, cos, tan) differ from
    # its strided and scalar loops in the last bit
    seen = []

    def probe(x, y):
        seen.append(all(b.flags.c_contiguous and b.dtype == np.float64 for b in (x, y)))
        return x + y

    domains = (_runtime.Domain("x"), _runtime.Domain("y"))
    x = rng.uniform(-1.0, 1.0, size)
    for args in ((x[::-1], x), (np.repeat(x, 2)[::2], 0.5), (x.astype(np.float32), x),
                 (np.asfortranarray(np.stack([x, x])).T[:, 0], x[:, None][:1]),
                 (np.broadcast_to(x[:1], (size,)), x.astype(np.int64))):
        seen.clear()
        _runtime.evaluate(probe, args, domains)
        assert seen and all(seen), args


def test_a_value_does_not_depend_on_the_layout_of_the_array_it_came_in():
    # NumPy's SIMD and scalar loops for tan, sin and cos differ in the last bit
    eps, theta = rng.uniform(-0.4, 0.6, 40_000), rng.uniform(-1.2, 1.2, 40_000)
    for call in (lambda e, t: vm.perimeter(e, t), lambda e, t: vm.energy(e, t, 3.7, 2.0, 1.0,
                                                                          n=5, phi=0.3)):
        want = call(eps, theta)
        assert call(eps[::-1], theta[::-1])[::-1].tobytes() == want.tobytes()
        assert call(eps[::2], theta[::2]).tobytes() == want[::2].tobytes()
        grid = np.asfortranarray(np.stack([eps, theta])).T  # strided columns
        assert call(grid[:, 0], grid[:, 1]).tobytes() == want.tobytes()
        small = slice(0, 900)
        assert call(eps[small][::-1], theta[small][::-1])[::-1].tobytes() == \
            want[small].tobytes()
        assert call(eps[:1000].astype(np.float32), theta[:1000]).tobytes() == call(
            eps[:1000].astype(np.float32).astype(float), theta[:1000]).tobytes()


@pytest.mark.parametrize("value,error,piece", [
    (bytearray(b"abc"), TypeError, "got a bytearray"),
    (memoryview(b"abc"), TypeError, "got a memoryview"),
    (np.asmatrix(np.array([[0.1, 0.2]])), TypeError, "got a numpy.matrix of shape (1, 2)"),
    (np.zeros((1,) * 33), ValueError, "has 33 dimensions: at most 32"),
    (np.longdouble("1e400"), ValueError, "is too large for a float"),
    (np.array([0.1, np.longdouble("1e400")]), ValueError, "at index (1,) is too large"),
    ([0.1, 10**400], ValueError, "at index (1,) is too large"),
    (np.timedelta64(1, "s"), TypeError, "got a timedelta64"),
    (np.array([1, 2], dtype="m8[s]"), TypeError, "an array of durations"),
    (np.datetime64("2026-12-17"), TypeError, "got a datetime64"),
    (decimal.Decimal("0.1"), TypeError, "got a Decimal Decimal('0.1')"),
])
def test_an_unusual_kind_of_input_is_a_named_error(value, error, piece):
    with pytest.raises(error) as info:
        vm.perimeter(value, 0.3)
    assert str(info.value).startswith("eps "), str(info.value)
    assert piece in str(info.value), str(info.value)


def test_a_duration_is_not_a_number_of_sides():
    with pytest.raises(TypeError, match=r"^n must be an integer from 3 to"):
        vm.perimeter(0.1, 0.3, n=np.timedelta64(6, "s"))


def test_a_fraction_is_a_real_number():
    assert vm.perimeter(fractions.Fraction(1, 10), 0.3) == vm.perimeter(0.1, 0.3)
    assert vm.perimeter([fractions.Fraction(1, 10)], 0.3)[0] == vm.perimeter(0.1, 0.3)


da = pytest.importorskip("dask.array")


def _preconditioned_calls(lazy):
    """The functions with preconditions on several arguments or series ranges, each called
    on dask arrays (``lazy``) or on the same values as NumPy arrays."""
    def arr(x):
        return da.from_array(x, chunks=10) if lazy else x

    eps, pos = arr(np.linspace(-0.05, 0.05, 40)), arr(np.linspace(0.5, 2.0, 40))
    v = [arr(x) for x in np.random.default_rng(5).uniform(0.1, 1.0, (9, 40))]
    return [
        lambda: vm.area_element(eps, eps, pos, order=2),
        lambda: vm.metric_determinant(eps, eps, pos, order=2),
        lambda: vm.sphere_critical_shape_index(pos * 100, n=6, order=2),
        lambda: vm.poissons_ratio(eps, 3.6, pos),
        lambda: vm.stiffest_shear_axis(eps, 3.6, pos),
        lambda: vm.youngs_modulus(eps, 3.6, pos),
        lambda: vm.sphere.arc_angle(*v[:6]),
        lambda: vm.sphere.arc_angle_with_gradient(*v[:6]),
        lambda: vm.sphere.triangle_solid_angle(*v),
        lambda: vm.sphere.triangle_solid_angle_with_gradient(*v),
    ]


@pytest.mark.parametrize("k", range(10))
def test_the_functions_with_preconditions_stay_lazy_on_dask_arrays(k):
    from dask.callbacks import Callback

    started = []
    with Callback(start=lambda dsk: started.append(1)):
        lazy = _as_tuple(_preconditioned_calls(lazy=True)[k]())
    assert not started, "computed at call time"
    assert all(isinstance(x, da.Array) for x in lazy)
    want = _as_tuple(_preconditioned_calls(lazy=False)[k]())
    for got, w in zip(lazy, want, strict=True):
        assert got.compute().tobytes() == w.tobytes()


def test_dask_arrays_of_unknown_chunk_sizes_are_evaluated():
    eps = da.linspace(-0.3, 0.3, 100, chunks=10)
    chosen = eps[eps > -0.2]  # unknown chunk sizes
    got = vm.bulk_modulus(chosen, 3.6, 2.0)
    assert got.compute().tobytes() == vm.bulk_modulus(chosen.compute(), 3.6, 2.0).tobytes()
    with pytest.raises(ValueError, match=r"^s0 \(shape \(3,\)\) cannot be broadcast against a "
                                         r"dask array of unknown chunk sizes"):
        vm.bulk_modulus(chosen, np.full(3, 3.6), 2.0)


def _peak(call):
    call()  # warm
    tracemalloc.start()
    call()
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return peak


@pytest.mark.parametrize("name", ["triangle_solid_angle", "area_element", "metric_determinant",
                                  "sphere_critical_shape_index",
                                  "perimeter"])
def test_the_peak_memory_of_a_broadcast_is_the_output_and_a_few_blocks(name):
    # the checks of several arguments used to form whole-array temporaries (5x the output
    # for triangle_solid_angle), and a float32 argument was copied whole to float64
    side = 1000
    col, row = rng.uniform(-0.3, 0.3, (side, 1)), rng.uniform(0.2, 0.6, (1, side))
    cells = 100 + 1000 * np.abs(col) + row
    half = np.broadcast_to(col.astype(np.float32), (side, side)).copy()
    calls = {
        "triangle_solid_angle": lambda: vm.sphere.triangle_solid_angle(
            1.0, col, row, row, 1.0, col, col, row, 1.0),
        "area_element": lambda: vm.area_element(col, row, 0.5, order=2),
        "metric_determinant": lambda: vm.metric_determinant(col, row, 0.5, order=2),
        "sphere_critical_shape_index": lambda: vm.sphere_critical_shape_index(
            cells, n=6, order=2),
        "perimeter": lambda: vm.perimeter(half, row.astype(np.float32)),
    }
    output = side * side * 8
    peak = _peak(calls[name])
    assert peak <= output + 64 * _runtime.BLOCK * 8, peak / output
