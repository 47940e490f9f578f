"""The generated runtime's promises: evaluation in blocks (same bits, bounded memory), errors
that name the arguments, the general-n edge sum, dask arrays kept lazy, and the message of
the optional compiled backend when numba is missing."""

from __future__ import annotations

import subprocess
import sys
import tracemalloc

import numpy as np
import pytest

import vmelastic as vm
from vmelastic import _runtime

from tests.conftest import REPO

rng = np.random.default_rng(2026)
BIG = 3 * _runtime.BLOCK + 17  # several blocks and a ragged last one


def _typical(size):
    return (rng.uniform(-0.4, 0.6, size), rng.uniform(-1.2, 1.2, size),
            rng.uniform(3.0, 4.5, size), rng.uniform(0.1, 10.0, size))


@pytest.mark.parametrize("call", [
    lambda e, t, s, r: vm.energy(e, t, s, r, 0.9, n=5),
    lambda e, t, s, r: vm.bulk_modulus(e, s, r),
    lambda e, t, s, r: vm.perimeter_with_derivatives(e, t, n=9),
    lambda e, t, s, r: vm.minimising_tilt(e, s, r),
    lambda e, t, s, r: vm.geodesic_area_ratio(-np.abs(e) * 100, n=7),
])
def test_an_array_of_many_blocks_gives_the_bits_of_its_pieces(call):
    args = _typical(BIG)
    whole = call(*args)
    whole = whole if isinstance(whole, tuple) else (whole,)
    for lo, hi in ((0, 5), (_runtime.BLOCK - 3, _runtime.BLOCK + 4), (BIG - 9, BIG)):
        part = call(*(a[lo:hi] for a in args))
        part = part if isinstance(part, tuple) else (part,)
        for w, p in zip(whole, part, strict=True):
            assert w[lo:hi].tobytes() == p.tobytes()


def test_broadcast_arguments_are_evaluated_without_copies_and_keep_their_shape():
    eps = rng.uniform(-0.3, 0.3, (BIG, 1))
    s0 = np.array([3.5, 3.9, 4.2])
    got = vm.bulk_modulus(eps, s0, 2.0)
    assert got.shape == (BIG, 3)
    assert got[100, 2] == vm.bulk_modulus(float(eps[100, 0]), 4.2, 2.0)


def test_a_bad_value_in_a_late_block_is_reported_with_its_index_in_the_whole_array():
    eps = np.zeros((4, BIG // 4 + 1))
    eps[3, 7] = -1.5
    with pytest.raises(ValueError, match=r"^eps = -1\.5 at index \(3, 7\) is out of range"):
        vm.area(eps, 1.0)


def test_the_peak_memory_of_a_long_kernel_is_a_few_blocks_beyond_its_output():
    # every NumPy temporary used to be as large as the input (ground_state_size: 24x)
    size = 40 * _runtime.BLOCK
    args = _typical(size)
    vm.ground_state_size(args[2][:10], args[3][:10])
    for call, outputs in ((lambda: vm.ground_state_size(args[2], args[3]), 1),
                          (lambda: vm.perimeter_with_derivatives(args[0], args[1]), 5)):
        tracemalloc.start()
        call()
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        inputs = 2 * size * 8
        assert peak + inputs <= 3 * (inputs + outputs * size * 8), peak


def test_arguments_that_do_not_broadcast_are_named_with_their_shapes():
    with pytest.raises(ValueError, match=r"^eps \(shape \(3,\)\) and theta \(shape \(4,\)\) "
                                         r"do not broadcast together"):
        vm.perimeter(np.ones(3), np.ones(4))
    with pytest.raises(ValueError, match=r"^s0 \(shape \(2,\)\) and r \(shape \(5,\)\)"):
        vm.bulk_modulus(0.1, np.full(2, 3.6), np.ones(5))


def test_the_general_edge_sum_is_vectorised_and_tends_to_the_circle():
    # n = 10**6 used to be a Python loop over the edges (seconds per scalar call)
    p = vm.perimeter(0.0, 0.0, n=10**6)
    assert p == pytest.approx(vm.isoperimetric_quotient(10**6), rel=1e-13)
    assert p == pytest.approx(2 * np.sqrt(np.pi), rel=1e-11)


def test_import_of_the_compiled_backend_without_numba_says_which_extra_to_install():
    code = ("import sys; sys.modules['numba'] = None\n"
            "try:\n    import vmelastic.compiled\n"
            "except ModuleNotFoundError as err:\n    print(err)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         cwd=REPO, env={"PYTHONPATH": str(REPO / "generated")}, check=True)
    assert "needs numba" in out.stdout and "vmelastic[compiled]" in out.stdout, out


da = pytest.importorskip("dask.array")


def test_dask_arrays_stay_lazy_and_give_the_numpy_bits():
    eps, _, s0, r = _typical(50_000)
    lazy = vm.bulk_modulus(da.from_array(eps, chunks=7_000), da.from_array(s0, chunks=7_000),
                           r)
    assert isinstance(lazy, da.Array) and lazy.npartitions == 8
    assert lazy.compute().tobytes() == vm.bulk_modulus(eps, s0, r).tobytes()
    together = vm.perimeter_with_derivatives(da.from_array(eps, chunks=9_000), 0.3)
    assert len(together) == 5 and all(isinstance(x, da.Array) for x in together)
    want = vm.perimeter_with_derivatives(eps, 0.3)
    for got, w in zip(together, want, strict=True):
        assert got.compute().tobytes() == w.tobytes()


def test_a_bad_value_in_a_dask_array_raises_the_domain_error_when_computed():
    eps = np.linspace(-0.5, 0.5, 1000)
    eps[900] = -3.0
    lazy = vm.area(da.from_array(eps, chunks=100), 1.0)  # building the graph checks nothing
    with pytest.raises(ValueError, match=r"^eps = -3\.0 at index \(0,\) is out of range.*, in "
                                         r"the dask block that starts at index \(900,\)$"):
        lazy.compute()
