"""The compiled (numba) backend computes what the NumPy kernels compute, to rounding."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import vmelastic as vm

numba = pytest.importorskip("numba")
from vmelastic import compiled  # noqa: E402

from tests.support.numerics import vertex_points  # noqa: E402

EPS = 2.0**-53
rng = np.random.default_rng(3)

POINTS = {
    "eps": np.concatenate([rng.uniform(-0.5, 0.5, 200), [-1 + 1e-12, 1e3]]),
    "theta": np.concatenate([rng.uniform(-1.4, 1.4, 200),
                             [np.nextafter(np.pi / 2, 0), -1.5707963]]),
    "ell": np.concatenate([rng.uniform(0.3, 1.5, 200), [1e-8, 1e8]]),
    "s0": np.concatenate([rng.uniform(2.0, 5.0, 200), [3.7224194364083982, 1e-3]]),
    "r": np.concatenate([10 ** rng.uniform(-3, 3, 200), [0.0, 1e8]]),
    "kappa": np.concatenate([rng.uniform(-1.0, 1.0, 200), [1e-12, -1.0]]),
    "phi": np.concatenate([rng.uniform(-3.0, 3.0, 200), [0.0, 1e3]]),
}


# the sphere kernels' vertices about a common direction, at magnitudes from 1e-90 to 1e100
POINTS.update(vertex_points(rng, 202, 0.3,
                            10 ** np.concatenate([rng.uniform(-3, 3, 200), [-90, 100]])))
# the flat edges' ends: a random corner and an edge of random direction and length (the
# last two, and their corners, at 1e-90 and 1e100)
_size = 10 ** np.concatenate([rng.uniform(-3, 1, 200), [-90, 100]])[:, None]
_corner = rng.uniform(-40, 40, (202, 2)) * np.where(_size > 1e-3, np.minimum(_size, 1e99), _size)
_edge = rng.normal(size=(202, 2)) * _size
POINTS.update(xa=_corner[:, 0], ya=_corner[:, 1], xb=_corner[:, 0] + _edge[:, 0],
              yb=_corner[:, 1] + _edge[:, 1])


def _public(name: str):
    family, suffix = name.split("__")
    kwargs = {}
    for part in suffix.split("_"):
        if part.startswith("n") and part[1:].isdigit():
            kwargs["n"] = int(part[1:])
        elif part.startswith("order") and part[5:].isdigit():
            kwargs["order"] = int(part[5:])
    return getattr(vm, family), kwargs


@pytest.mark.parametrize("name", compiled.__all__)
def test_compiled_kernel_equals_numpy_kernel(name):
    fn = getattr(compiled, name)
    public, kwargs = _public(name)
    import inspect

    args = [name for name, p in inspect.signature(fn).parameters.items()
            if p.kind is not p.KEYWORD_ONLY]
    values = [POINTS[a] for a in args]
    got = fn(*values)
    call = dict(zip(args, values, strict=True))
    want = public(**call, **kwargs)
    got = got if isinstance(got, tuple) else (got,)
    want = want if isinstance(want, tuple) else (want,)
    for g, w in zip(got, want, strict=True):
        scale = np.maximum(np.abs(w), 1e-300)
        assert np.all(np.abs(g - w) <= 64 * EPS * scale + 1e-300), name


@pytest.mark.parametrize("name", ["perimeter_with_derivatives__n6_phidefault",
                                  "bulk_modulus__n6"])
def test_the_parallel_loop_gives_the_serial_bits_on_every_thread_count(name):
    import numba

    fn = getattr(compiled, name)
    import inspect

    args = [a for a, p in inspect.signature(fn).parameters.items()
            if p.kind is not p.KEYWORD_ONLY]
    values = [np.resize(POINTS[a], 20_001) for a in args]  # more points than threads
    serial = fn(*values)
    serial = serial if isinstance(serial, tuple) else (serial,)
    before = numba.get_num_threads()
    try:
        for threads in sorted({1, numba.config.NUMBA_NUM_THREADS}):
            numba.set_num_threads(threads)
            par = fn(*values, parallel=True)
            par = par if isinstance(par, tuple) else (par,)
            for a, b in zip(serial, par, strict=True):
                assert a.tobytes() == b.tobytes(), (name, threads)
    finally:
        numba.set_num_threads(before)


@pytest.fixture(scope="module")
def floors():
    """The benchmark's floor kernels (bench/floors.py), built from the compiled kernels."""
    from bench import floors as floor_module

    from tests.conftest import shared_registry

    return floor_module.load(shared_registry(), ("perimeter_with_derivatives", "bulk_modulus"))


def test_floor_kernels_move_the_same_data(floors):
    name = "perimeter_with_derivatives__n6_phidefault"
    e, t, l_ = (POINTS[k] for k in ("eps", "theta", "ell"))
    outs = getattr(floors, name + "_floor")(e, t, l_)
    assert len(outs) == 5 and all(o.shape == e.shape for o in outs)


def test_library_call_floor_makes_the_kernels_library_calls(floors):
    """The second floor evaluates exactly the libm calls of the kernel (one tan for the
    hexagon's perimeter and its derivatives), so its value is their sum."""
    name = "perimeter_with_derivatives__n6_phidefault"
    e, t, l_ = (POINTS[k] for k in ("eps", "theta", "ell"))
    outs = getattr(floors, name + "_calls_floor")(e, t, l_)
    assert len(outs) == 5
    want = np.tan(t)
    assert np.all(np.abs(outs[0] - want) <= 4 * EPS * np.abs(want))


def test_the_floors_of_a_kernel_with_a_shared_root_solve_it_as_the_kernel_does(floors):
    """The bulk modulus's calls floor solves the ground-state cubic before its loop, as the
    compiled kernel does, over more than one block."""
    size = 2 * compiled._rt.BLOCK + 5
    args = [rng.uniform(-0.3, 0.3, size), rng.uniform(3.0, 4.5, size), np.full(size, 1.0)]
    outs = floors.bulk_modulus__n6_calls_floor(*args)
    outs = list(outs) if isinstance(outs, (list, tuple)) else [outs]
    assert all(o.shape == (size,) and np.all(np.isfinite(o)) for o in outs)


def test_floor_kernels_are_not_shipped():
    assert not [name for name in dir(compiled) if name.endswith("floor")]


def test_compiled_kernels_scale_huge_and_tiny_vertices_first():
    # the vertices of 1e155 used to give 0.0: their squares overflowed
    for scale in (1e155, 1e300, 1e-100, 1e-300):
        value = compiled.arc_angle_with_gradient__general(
            np.array([scale]), 0.0, 0.0, 0.0, scale, 0.0)
        assert value[0][0] == np.pi / 2
        assert value[2][0] == pytest.approx(-1 / scale, rel=4 * EPS)
        omega = compiled.triangle_solid_angle_with_gradient__general(
            np.array([scale]), 0.0, 0.0, 0.0, scale, 0.0, 0.0, 0.0, scale)[0][0]
        assert omega == pytest.approx(np.pi / 2, rel=EPS)


def test_compiled_kernels_return_floats_for_scalars_and_accept_one_element_arrays():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        value = compiled.landau_alpha__n6_phidefault(0.01, 3.6, 1.0)
        assert type(value) is float and value == vm.landau_alpha(0.01, 3.6, 1.0)
        one = compiled.landau_alpha__n6_phidefault(np.array([0.01]), 3.6, 1.0)
        assert isinstance(one, np.ndarray) and one.shape == (1,) and one[0] == value
        many = compiled.arc_angle_with_gradient__general(1.0, 0.0, 0.0, 0.0, 1.0, 0.0)
        assert len(many) == 7 and all(type(x) is float for x in many)
        rows = compiled.bulk_modulus__n6(np.array([[0.01], [0.02]]), np.array([3.6]), 1.0)
        assert rows.shape == (2, 1)


@pytest.mark.parametrize("name", ["bulk_modulus__n6", "landau_beta__n5_phidefault"])
def test_a_root_solved_by_blocks_gives_the_roots_of_one_solve(name, monkeypatch):
    """Beyond one block the shared root is solved block by block (the last block partial):
    the values are those of the same helper over the whole arrays at once."""
    runtime = compiled._rt  # the package's runtime, which owns BLOCK
    size = 2 * runtime.BLOCK + 123
    args = [rng.uniform(-0.3, 0.3, size), rng.uniform(3.0, 4.5, size),
            10 ** rng.uniform(-2, 2, size)]
    blocked = getattr(compiled, name)(*args)
    monkeypatch.setattr(runtime, "BLOCK", size)  # one block: the whole arrays
    whole = getattr(compiled, name)(*args)
    assert np.array_equal(blocked, whole)
