"""vmelastic.compiled: numba loops for selected kernels (an optional extra: needs numba).

This file was written by `make derive` (python -m derive); do not edit it by hand.
Template: derive/emit/numba/templates/compiled.py.jinja
Derived in: derive.physics.bulk, derive.physics.curvature, derive.physics.energy,
  derive.physics.geometry, derive.physics.landau, derive.physics.sphere,
  derive.physics.tissue
SymPy 1.14.0

Each public function takes float arrays (or scalars) that broadcast together, and returns
what the NumPy function of the same name returns for that variant, to rounding: the same
common subexpressions, evaluated per point with error_model="numpy" and no fastmath. The
roots the kernels share (the helpers below) are solved once per call, before the loop, block
by block, by the package's runtime, as the NumPy functions solve them. No domain checks are made here:
validate with the NumPy functions first.
"""

import math

import numpy as np

from . import _runtime as _rt

try:
    import numba
except ModuleNotFoundError as err:  # the extra is optional; say which one provides it
    raise ModuleNotFoundError(
        "vmelastic.compiled needs numba, which is not installed: install the 'compiled' "
        "extra (pip install 'vmelastic[compiled]', or pip install numba)",
        name="numba",
    ) from err

__all__ = [
    "arc_angle_with_gradient__general",
    "bulk_modulus__n3",
    "bulk_modulus__n4",
    "bulk_modulus__n5",
    "bulk_modulus__n6",
    "bulk_modulus__n7",
    "bulk_modulus__n8",
    "bulk_modulus__n10",
    "bulk_modulus__n12",
    "curved_critical_shape_index__order1_n3",
    "curved_critical_shape_index__order1_n4",
    "curved_critical_shape_index__order1_n5",
    "curved_critical_shape_index__order1_n6",
    "curved_critical_shape_index__order1_n7",
    "curved_critical_shape_index__order1_n8",
    "curved_critical_shape_index__order2_n3",
    "curved_critical_shape_index__order2_n4",
    "curved_critical_shape_index__order2_n5",
    "curved_critical_shape_index__order2_n6",
    "curved_critical_shape_index__order2_n7",
    "curved_critical_shape_index__order2_n8",
    "curved_critical_shape_index__order3_n3",
    "curved_critical_shape_index__order3_n4",
    "curved_critical_shape_index__order3_n5",
    "curved_critical_shape_index__order3_n6",
    "curved_critical_shape_index__order3_n7",
    "curved_critical_shape_index__order3_n8",
    "curved_critical_shape_index__order4_n3",
    "curved_critical_shape_index__order4_n4",
    "curved_critical_shape_index__order4_n5",
    "curved_critical_shape_index__order4_n6",
    "curved_critical_shape_index__order4_n7",
    "curved_critical_shape_index__order4_n8",
    "energy__n3",
    "energy__n3_phidefault",
    "energy__n4",
    "energy__n4_phidefault",
    "energy__n5",
    "energy__n5_phidefault",
    "energy__n6",
    "energy__n6_phidefault",
    "energy__n7",
    "energy__n7_phidefault",
    "energy__n8",
    "energy__n8_phidefault",
    "flat_edge_area_with_gradient__general",
    "flat_edge_length_with_gradient__general",
    "flat_edge_length_with_hessian__general",
    "landau_alpha__n3",
    "landau_alpha__n3_phidefault",
    "landau_alpha__n4",
    "landau_alpha__n4_phidefault",
    "landau_alpha__n5",
    "landau_alpha__n5_phidefault",
    "landau_alpha__n6",
    "landau_alpha__n6_phidefault",
    "landau_alpha__n7",
    "landau_alpha__n7_phidefault",
    "landau_alpha__n8",
    "landau_alpha__n8_phidefault",
    "landau_alpha__n10",
    "landau_alpha__n10_phidefault",
    "landau_alpha__n12",
    "landau_alpha__n12_phidefault",
    "landau_beta__n3",
    "landau_beta__n3_phidefault",
    "landau_beta__n4",
    "landau_beta__n4_phidefault",
    "landau_beta__n5",
    "landau_beta__n5_phidefault",
    "landau_beta__n6",
    "landau_beta__n6_phidefault",
    "landau_beta__n7",
    "landau_beta__n7_phidefault",
    "landau_beta__n8",
    "landau_beta__n8_phidefault",
    "landau_beta__n10",
    "landau_beta__n10_phidefault",
    "landau_beta__n12",
    "landau_beta__n12_phidefault",
    "perimeter_with_derivatives__n3",
    "perimeter_with_derivatives__n3_phidefault",
    "perimeter_with_derivatives__n4",
    "perimeter_with_derivatives__n4_phidefault",
    "perimeter_with_derivatives__n5",
    "perimeter_with_derivatives__n5_phidefault",
    "perimeter_with_derivatives__n6",
    "perimeter_with_derivatives__n6_phidefault",
    "perimeter_with_derivatives__n7",
    "perimeter_with_derivatives__n7_phidefault",
    "perimeter_with_derivatives__n8",
    "perimeter_with_derivatives__n8_phidefault",
    "triangle_solid_angle_with_gradient__general",
]

_JIT = numba.njit(error_model="numpy", fastmath=False, cache=False)
_PARALLEL = numba.njit(error_model="numpy", fastmath=False, cache=False, parallel=True)


def _prepare(*args):
    # each argument as a flat contiguous float64 array of the broadcast shape: the caller's
    # array itself where it has that shape, else a writable copy (numba refuses to read the
    # read-only views numpy.broadcast_arrays returns, with a FutureWarning)
    arrays = [np.asarray(a, dtype=float) for a in args]
    shape = np.broadcast_shapes(*(a.shape for a in arrays))
    return shape, [
        a.reshape(-1)
        if a.shape == shape and a.flags.c_contiguous
        else np.array(np.broadcast_to(a, shape), order="C").reshape(-1)
        for a in arrays
    ]


def _by_blocks(helper, *arrays):
    # a shared root solved block by block of the runtime's BLOCK points, as the NumPy
    # functions solve it: the same values as over the whole arrays, without whole-array
    # temporaries (out of cache they cost more than the compiled loop itself)
    size = arrays[0].shape[0]
    if size <= _rt.BLOCK:
        return helper(*arrays)
    outs = None
    for start in range(0, size, _rt.BLOCK):
        part = helper(*(a[start : start + _rt.BLOCK] for a in arrays))
        part = part if isinstance(part, tuple) else (part,)
        if outs is None:
            outs = [np.empty(size) for _ in part]
        for out, values in zip(outs, part):
            out[start : start + _rt.BLOCK] = values
    return outs[0] if len(outs) == 1 else tuple(outs)


def _results(shape, outs):
    # arrays of the broadcast shape; floats for scalar arguments, as the NumPy functions
    return [float(o[0]) if shape == () else o.reshape(shape) for o in outs]


def _positive_cubic_root__n3(s0, r):
    # the positive root of a cubic shared by the kernels below, and its deficit 1 - root
    x0 = 2.2795070569547775 * r
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    return _rt.positive_cubic_root(
        10.392304845413264 * r - 1,
        -s0 * x0,
        -x0 * ((s0 - 4.559014113909555) - 2.6242282493491248e-16),
        both=True,
    )


def _positive_cubic_root__n4(s0, r):
    # the positive root of a cubic shared by the kernels below, and its deficit 1 - root
    x0 = 2 * r
    return _rt.positive_cubic_root(8 * r - 1, -s0 * x0, -x0 * (s0 - 4), both=True)


def _positive_cubic_root__n5(s0, r):
    # the positive root of a cubic shared by the kernels below, and its deficit 1 - root
    x0 = 1.9059676387669346 * r
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    return _rt.positive_cubic_root(
        7.2654252800536092 * r - 1,
        -s0 * x0,
        -x0 * ((s0 - 3.8119352775338693) - 7.9582328310481897e-17),
        both=True,
    )


def _positive_cubic_root__n6(s0, r):
    # the positive root of a cubic shared by the kernels below, and its deficit 1 - root
    x0 = 1.8612097182041991 * r
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    return _rt.positive_cubic_root(
        6.9282032302755088 * r - 1,
        -s0 * x0,
        -x0 * ((s0 - 3.7224194364083982) - 1.6572202617912562e-16),
        both=True,
    )


def _positive_cubic_root__n7(s0, r):
    # the positive root of a cubic shared by the kernels below, and its deficit 1 - root
    x0 = 1.8360344037225176 * r
    # hi + lo = -3.6720688074450350693 (the rounding of hi added back)
    return _rt.positive_cubic_root(
        6.7420446633054008 * r - 1,
        -s0 * x0,
        -x0 * ((s0 - 3.6720688074450352) + 9.6356182788849407e-17),
        both=True,
    )


def _positive_cubic_root__n8(s0, r):
    # the positive root of a cubic shared by the kernels below, and its deficit 1 - root
    x0 = 1.8203594422489093 * r
    # hi + lo = -3.6407188844978187304 (the rounding of hi added back)
    return _rt.positive_cubic_root(
        6.6274169979695206 * r - 1,
        -s0 * x0,
        -x0 * ((s0 - 3.6407188844978187) - 6.6731278765260039e-17),
        both=True,
    )


def _positive_cubic_root__n10(s0, r):
    # the positive root of a cubic shared by the kernels below, and its deficit 1 - root
    x0 = 1.8025529013954247 * r
    # hi + lo = -3.6051058027908491671 (the rounding of hi added back)
    return _rt.positive_cubic_root(
        6.4983939246581262 * r - 1,
        -s0 * x0,
        -x0 * ((s0 - 3.6051058027908494) + 1.8930242548484907e-16),
        both=True,
    )


def _positive_cubic_root__n12(s0, r):
    # the positive root of a cubic shared by the kernels below, and its deficit 1 - root
    x0 = 1.7931509443361071 * r
    # hi + lo = -3.5863018886722140964 (the rounding of hi added back)
    return _rt.positive_cubic_root(
        6.4307806183469447 * r - 1,
        -s0 * x0,
        -x0 * ((s0 - 3.5863018886722142) + 1.2558248272769879e-16),
        both=True,
    )


@_JIT
def _arc_angle_with_gradient__general_point(ax, ay, az, bx, by, bz):
    _e0 = math.frexp(max(abs(ax), abs(ay), abs(az)))[1]
    ax = math.ldexp(ax, -_e0)
    ay = math.ldexp(ay, -_e0)
    az = math.ldexp(az, -_e0)
    _e1 = math.frexp(max(abs(bx), abs(by), abs(bz)))[1]
    bx = math.ldexp(bx, -_e1)
    by = math.ldexp(by, -_e1)
    bz = math.ldexp(bz, -_e1)
    x0 = ax**2
    x1 = ay**2
    x2 = az**2
    x3 = x1 + x2
    x4 = x0 + x3
    x5 = 1 / np.sqrt(x4)
    x6 = ax * x5
    x7 = bx**2
    x8 = by**2
    x9 = bz**2
    x10 = x8 + x9
    x11 = x10 + x7
    x12 = 1 / np.sqrt(x11)
    x13 = bx * x12
    x14 = ay * x5
    x15 = by * x12
    x16 = az * x5
    x17 = bz * x12
    x18 = np.sqrt((-x13 + x6) ** 2 + (x14 - x15) ** 2 + (x16 - x17) ** 2)
    x19 = np.sqrt((x13 + x6) ** 2 + (x14 + x15) ** 2 + (x16 + x17) ** 2)
    x20 = 2 * x14 - 2 * x15
    x21 = x4 ** (-3 / 2)
    x22 = 1 / (x19)
    x23 = 1 / (x18)
    x24 = x22 * x23
    x25 = x21 * x24
    x26 = x20 * x25
    x27 = ax * ay
    x28 = 2 * x16 - 2 * x17
    x29 = az * x25 * x28
    x30 = -2 * x13 + 2 * x6
    x31 = x25 * x30
    x32 = x24 / (np.sqrt(x11) * (x11))
    x33 = x20 * x32
    x34 = bx * by
    x35 = x28 * x32
    x36 = bz * x35
    x37 = x30 * x32
    return (
        2 * np.arctan2(x18, x19),
        math.ldexp(-ax * x29 + x21 * x22 * x23 * x3 * x30 - x26 * x27, -1 * _e0),
        math.ldexp(-ay * x29 + x20 * x21 * x22 * x23 * (x0 + x2) - x27 * x31, -1 * _e0),
        math.ldexp(-ax * az * x31 - ay * az * x26 + x21 * x22 * x23 * x28 * (x0 + x1), -1 * _e0),
        math.ldexp(bx * x36 - x10 * x37 + x33 * x34, -1 * _e1),
        math.ldexp(by * x36 - x33 * (x7 + x9) + x34 * x37, -1 * _e1),
        math.ldexp(bx * bz * x37 + by * bz * x33 - x35 * (x7 + x8), -1 * _e1),
    )


def _arc_angle_with_gradient__general_loop(loop):
    def run(ax_in, ay_in, az_in, bx_in, by_in, bz_in, out0, out1, out2, out3, out4, out5, out6):
        for i in loop(ax_in.shape[0]):
            res = _arc_angle_with_gradient__general_point(
                ax_in[i], ay_in[i], az_in[i], bx_in[i], by_in[i], bz_in[i]
            )
            out0[i] = res[0]
            out1[i] = res[1]
            out2[i] = res[2]
            out3[i] = res[3]
            out4[i] = res[4]
            out5[i] = res[5]
            out6[i] = res[6]

    return run


_arc_angle_with_gradient__general_serial = _JIT(_arc_angle_with_gradient__general_loop(range))
_arc_angle_with_gradient__general_parallel = _PARALLEL(
    _arc_angle_with_gradient__general_loop(numba.prange)
)


def arc_angle_with_gradient__general(ax, ay, az, bx, by, bz, *, parallel=False):
    """arc_angle_with_gradient, general, compiled: central angle between a and b and its
    gradient, in one call.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.arc_angle_with_gradient first.
    """
    shape, flat = _prepare(ax, ay, az, bx, by, bz)
    outs = [np.empty(flat[0].shape) for _ in range(7)]
    (
        _arc_angle_with_gradient__general_parallel
        if parallel
        else _arc_angle_with_gradient__general_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return tuple(outs)


@_JIT
def _bulk_modulus__n3_point(eps, s0, r, root0, deficit0):
    x0 = s0 > 4.559014113909555
    x1 = 10.392304845413264 * r - 1
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    x4 = (s0 - 4.559014113909555) - 2.6242282493491248e-16
    x6 = 3 * (eps + 1) ** 2 * (1 if x0 else root0**2)
    x7 = deficit0
    return (
        (
            x1 + x6
            if (
                (eps >= 0.2193456688254154 * x4)
                if x0
                else (
                    eps
                    >= -0.43869133765083079
                    * x4
                    * (x7 - 2)
                    / (20.784609690826528 * r + 2 * x7**2 - 6 * x7 + 4)
                )
            )
            else x6 - 1
        ),
    )


def _bulk_modulus__n3_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _bulk_modulus__n3_point(eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i])
            out0[i] = res[0]

    return run


_bulk_modulus__n3_serial = _JIT(_bulk_modulus__n3_loop(range))
_bulk_modulus__n3_parallel = _PARALLEL(_bulk_modulus__n3_loop(numba.prange))


def bulk_modulus__n3(eps, s0, r, *, parallel=False):
    """bulk_modulus, n3, compiled: the paper's bulk modulus K, tilt minimised.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.bulk_modulus first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n3, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_bulk_modulus__n3_parallel if parallel else _bulk_modulus__n3_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _bulk_modulus__n4_point(eps, s0, r, root0, deficit0):
    x0 = s0 >= 4
    x1 = 8 * r - 1
    x4 = s0 - 4
    x6 = 3 * (eps + 1) ** 2 * (1 if x0 else root0**2)
    x7 = deficit0
    return (
        (
            x1 + x6
            if (
                (eps >= (1 / 4) * s0 - 1)
                if x0
                else (eps >= -1 / 2 * x4 * (x7 - 2) / (16 * r + 2 * x7**2 - 6 * x7 + 4))
            )
            else x6 - 1
        ),
    )


def _bulk_modulus__n4_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _bulk_modulus__n4_point(eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i])
            out0[i] = res[0]

    return run


_bulk_modulus__n4_serial = _JIT(_bulk_modulus__n4_loop(range))
_bulk_modulus__n4_parallel = _PARALLEL(_bulk_modulus__n4_loop(numba.prange))


def bulk_modulus__n4(eps, s0, r, *, parallel=False):
    """bulk_modulus, n4, compiled: the paper's bulk modulus K, tilt minimised.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.bulk_modulus first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n4, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_bulk_modulus__n4_parallel if parallel else _bulk_modulus__n4_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _bulk_modulus__n5_point(eps, s0, r, root0, deficit0):
    x0 = s0 > 3.8119352775338693
    x1 = 7.2654252800536092 * r - 1
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x4 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x6 = 3 * (eps + 1) ** 2 * (1 if x0 else root0**2)
    x7 = deficit0
    return (
        (
            x1 + x6
            if (
                (eps >= 0.26233393990019416 * x4)
                if x0
                else (
                    eps
                    >= -0.52466787980038831
                    * x4
                    * (x7 - 2)
                    / (14.530850560107218 * r + 2 * x7**2 - 6 * x7 + 4)
                )
            )
            else x6 - 1
        ),
    )


def _bulk_modulus__n5_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _bulk_modulus__n5_point(eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i])
            out0[i] = res[0]

    return run


_bulk_modulus__n5_serial = _JIT(_bulk_modulus__n5_loop(range))
_bulk_modulus__n5_parallel = _PARALLEL(_bulk_modulus__n5_loop(numba.prange))


def bulk_modulus__n5(eps, s0, r, *, parallel=False):
    """bulk_modulus, n5, compiled: the paper's bulk modulus K, tilt minimised.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.bulk_modulus first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n5, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_bulk_modulus__n5_parallel if parallel else _bulk_modulus__n5_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _bulk_modulus__n6_point(eps, s0, r, root0, deficit0):
    x0 = s0 > 3.7224194364083982
    x1 = 6.9282032302755088 * r - 1
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x4 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x6 = 3 * (eps + 1) ** 2 * (1 if x0 else root0**2)
    x7 = deficit0
    return (
        (
            x1 + x6
            if (
                (eps >= 0.2686424829558855 * x4)
                if x0
                else (
                    eps
                    >= -0.537284965911771
                    * x4
                    * (x7 - 2)
                    / (13.856406460551018 * r + 2 * x7**2 - 6 * x7 + 4)
                )
            )
            else x6 - 1
        ),
    )


def _bulk_modulus__n6_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _bulk_modulus__n6_point(eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i])
            out0[i] = res[0]

    return run


_bulk_modulus__n6_serial = _JIT(_bulk_modulus__n6_loop(range))
_bulk_modulus__n6_parallel = _PARALLEL(_bulk_modulus__n6_loop(numba.prange))


def bulk_modulus__n6(eps, s0, r, *, parallel=False):
    """bulk_modulus, n6, compiled: the paper's bulk modulus K, tilt minimised.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.bulk_modulus first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n6, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_bulk_modulus__n6_parallel if parallel else _bulk_modulus__n6_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _bulk_modulus__n7_point(eps, s0, r, root0, deficit0):
    x0 = s0 >= 3.6720688074450352
    x1 = 6.7420446633054008 * r - 1
    # hi + lo = -3.6720688074450350693 (the rounding of hi added back)
    x4 = (s0 - 3.6720688074450352) + 9.6356182788849407e-17
    x6 = 3 * (eps + 1) ** 2 * (1 if x0 else root0**2)
    x7 = deficit0
    return (
        (
            x1 + x6
            if (
                (eps >= 0.27232605172662422 * x4)
                if x0
                else (
                    eps
                    >= -0.54465210345324844
                    * x4
                    * (x7 - 2)
                    / (13.484089326610802 * r + 2 * x7**2 - 6 * x7 + 4)
                )
            )
            else x6 - 1
        ),
    )


def _bulk_modulus__n7_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _bulk_modulus__n7_point(eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i])
            out0[i] = res[0]

    return run


_bulk_modulus__n7_serial = _JIT(_bulk_modulus__n7_loop(range))
_bulk_modulus__n7_parallel = _PARALLEL(_bulk_modulus__n7_loop(numba.prange))


def bulk_modulus__n7(eps, s0, r, *, parallel=False):
    """bulk_modulus, n7, compiled: the paper's bulk modulus K, tilt minimised.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.bulk_modulus first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n7, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_bulk_modulus__n7_parallel if parallel else _bulk_modulus__n7_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _bulk_modulus__n8_point(eps, s0, r, root0, deficit0):
    x0 = s0 > 3.6407188844978187
    x1 = 6.6274169979695206 * r - 1
    # hi + lo = -3.6407188844978187304 (the rounding of hi added back)
    x4 = (s0 - 3.6407188844978187) - 6.6731278765260039e-17
    x6 = 3 * (eps + 1) ** 2 * (1 if x0 else root0**2)
    x7 = deficit0
    return (
        (
            x1 + x6
            if (
                (eps >= 0.27467102836695251 * x4)
                if x0
                else (
                    eps
                    >= -0.54934205673390502
                    * x4
                    * (x7 - 2)
                    / (13.254833995939041 * r + 2 * x7**2 - 6 * x7 + 4)
                )
            )
            else x6 - 1
        ),
    )


def _bulk_modulus__n8_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _bulk_modulus__n8_point(eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i])
            out0[i] = res[0]

    return run


_bulk_modulus__n8_serial = _JIT(_bulk_modulus__n8_loop(range))
_bulk_modulus__n8_parallel = _PARALLEL(_bulk_modulus__n8_loop(numba.prange))


def bulk_modulus__n8(eps, s0, r, *, parallel=False):
    """bulk_modulus, n8, compiled: the paper's bulk modulus K, tilt minimised.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.bulk_modulus first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n8, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_bulk_modulus__n8_parallel if parallel else _bulk_modulus__n8_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _bulk_modulus__n10_point(eps, s0, r, root0, deficit0):
    x0 = s0 >= 3.6051058027908494
    x1 = 6.4983939246581262 * r - 1
    # hi + lo = -3.6051058027908491671 (the rounding of hi added back)
    x4 = (s0 - 3.6051058027908494) + 1.8930242548484907e-16
    x6 = 3 * (eps + 1) ** 2 * (1 if x0 else root0**2)
    x7 = deficit0
    return (
        (
            x1 + x6
            if (
                (eps >= 0.27738436947560929 * x4)
                if x0
                else (
                    eps
                    >= -0.55476873895121859
                    * x4
                    * (x7 - 2)
                    / (12.996787849316252 * r + 2 * x7**2 - 6 * x7 + 4)
                )
            )
            else x6 - 1
        ),
    )


def _bulk_modulus__n10_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _bulk_modulus__n10_point(
                eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_bulk_modulus__n10_serial = _JIT(_bulk_modulus__n10_loop(range))
_bulk_modulus__n10_parallel = _PARALLEL(_bulk_modulus__n10_loop(numba.prange))


def bulk_modulus__n10(eps, s0, r, *, parallel=False):
    """bulk_modulus, n10, compiled: the paper's bulk modulus K, tilt minimised.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.bulk_modulus first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n10, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_bulk_modulus__n10_parallel if parallel else _bulk_modulus__n10_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _bulk_modulus__n12_point(eps, s0, r, root0, deficit0):
    x0 = s0 >= 3.5863018886722142
    x1 = 6.4307806183469447 * r - 1
    # hi + lo = -3.5863018886722140964 (the rounding of hi added back)
    x4 = (s0 - 3.5863018886722142) + 1.2558248272769879e-16
    x6 = 3 * (eps + 1) ** 2 * (1 if x0 else root0**2)
    x7 = deficit0
    return (
        (
            x1 + x6
            if (
                (eps >= 0.27883876791260265 * x4)
                if x0
                else (
                    eps
                    >= -0.55767753582520529
                    * x4
                    * (x7 - 2)
                    / (12.861561236693889 * r + 2 * x7**2 - 6 * x7 + 4)
                )
            )
            else x6 - 1
        ),
    )


def _bulk_modulus__n12_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _bulk_modulus__n12_point(
                eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_bulk_modulus__n12_serial = _JIT(_bulk_modulus__n12_loop(range))
_bulk_modulus__n12_parallel = _PARALLEL(_bulk_modulus__n12_loop(numba.prange))


def bulk_modulus__n12(eps, s0, r, *, parallel=False):
    """bulk_modulus, n12, compiled: the paper's bulk modulus K, tilt minimised.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.bulk_modulus first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n12, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_bulk_modulus__n12_parallel if parallel else _bulk_modulus__n12_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order1_n3_point(kappa):
    return (4.559014113909555 * np.sqrt(1 - 1 / 24 * kappa),)


def _curved_critical_shape_index__order1_n3_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order1_n3_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order1_n3_serial = _JIT(
    _curved_critical_shape_index__order1_n3_loop(range)
)
_curved_critical_shape_index__order1_n3_parallel = _PARALLEL(
    _curved_critical_shape_index__order1_n3_loop(numba.prange)
)


def curved_critical_shape_index__order1_n3(kappa, *, parallel=False):
    """curved_critical_shape_index, order1_n3, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order1_n3_parallel
        if parallel
        else _curved_critical_shape_index__order1_n3_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order1_n4_point(kappa):
    return (4 * np.sqrt(1 - 1 / 18 * kappa),)


def _curved_critical_shape_index__order1_n4_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order1_n4_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order1_n4_serial = _JIT(
    _curved_critical_shape_index__order1_n4_loop(range)
)
_curved_critical_shape_index__order1_n4_parallel = _PARALLEL(
    _curved_critical_shape_index__order1_n4_loop(numba.prange)
)


def curved_critical_shape_index__order1_n4(kappa, *, parallel=False):
    """curved_critical_shape_index, order1_n4, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order1_n4_parallel
        if parallel
        else _curved_critical_shape_index__order1_n4_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order1_n5_point(kappa):
    return (3.8119352775338693 * np.sqrt(1 - 0.064139360954859656 * kappa),)


def _curved_critical_shape_index__order1_n5_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order1_n5_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order1_n5_serial = _JIT(
    _curved_critical_shape_index__order1_n5_loop(range)
)
_curved_critical_shape_index__order1_n5_parallel = _PARALLEL(
    _curved_critical_shape_index__order1_n5_loop(numba.prange)
)


def curved_critical_shape_index__order1_n5(kappa, *, parallel=False):
    """curved_critical_shape_index, order1_n5, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order1_n5_parallel
        if parallel
        else _curved_critical_shape_index__order1_n5_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order1_n6_point(kappa):
    return (3.7224194364083982 * np.sqrt(1 - 5 / 72 * kappa),)


def _curved_critical_shape_index__order1_n6_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order1_n6_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order1_n6_serial = _JIT(
    _curved_critical_shape_index__order1_n6_loop(range)
)
_curved_critical_shape_index__order1_n6_parallel = _PARALLEL(
    _curved_critical_shape_index__order1_n6_loop(numba.prange)
)


def curved_critical_shape_index__order1_n6(kappa, *, parallel=False):
    """curved_critical_shape_index, order1_n6, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order1_n6_parallel
        if parallel
        else _curved_critical_shape_index__order1_n6_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order1_n7_point(kappa):
    return (3.6720688074450352 * np.sqrt(1 - 0.072874716718298149 * kappa),)


def _curved_critical_shape_index__order1_n7_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order1_n7_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order1_n7_serial = _JIT(
    _curved_critical_shape_index__order1_n7_loop(range)
)
_curved_critical_shape_index__order1_n7_parallel = _PARALLEL(
    _curved_critical_shape_index__order1_n7_loop(numba.prange)
)


def curved_critical_shape_index__order1_n7(kappa, *, parallel=False):
    """curved_critical_shape_index, order1_n7, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order1_n7_parallel
        if parallel
        else _curved_critical_shape_index__order1_n7_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order1_n8_point(kappa):
    return (3.6407188844978187 * np.sqrt(1 - 0.075197410588515215 * kappa),)


def _curved_critical_shape_index__order1_n8_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order1_n8_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order1_n8_serial = _JIT(
    _curved_critical_shape_index__order1_n8_loop(range)
)
_curved_critical_shape_index__order1_n8_parallel = _PARALLEL(
    _curved_critical_shape_index__order1_n8_loop(numba.prange)
)


def curved_critical_shape_index__order1_n8(kappa, *, parallel=False):
    """curved_critical_shape_index, order1_n8, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order1_n8_parallel
        if parallel
        else _curved_critical_shape_index__order1_n8_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order2_n3_point(kappa):
    return (4.559014113909555 * np.sqrt((1 / 1200) * kappa**2 - 1 / 24 * kappa + 1),)


def _curved_critical_shape_index__order2_n3_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order2_n3_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order2_n3_serial = _JIT(
    _curved_critical_shape_index__order2_n3_loop(range)
)
_curved_critical_shape_index__order2_n3_parallel = _PARALLEL(
    _curved_critical_shape_index__order2_n3_loop(numba.prange)
)


def curved_critical_shape_index__order2_n3(kappa, *, parallel=False):
    """curved_critical_shape_index, order2_n3, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order2_n3_parallel
        if parallel
        else _curved_critical_shape_index__order2_n3_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order2_n4_point(kappa):
    return (4 * np.sqrt((7 / 5400) * kappa**2 - 1 / 18 * kappa + 1),)


def _curved_critical_shape_index__order2_n4_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order2_n4_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order2_n4_serial = _JIT(
    _curved_critical_shape_index__order2_n4_loop(range)
)
_curved_critical_shape_index__order2_n4_parallel = _PARALLEL(
    _curved_critical_shape_index__order2_n4_loop(numba.prange)
)


def curved_critical_shape_index__order2_n4(kappa, *, parallel=False):
    """curved_critical_shape_index, order2_n4, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order2_n4_parallel
        if parallel
        else _curved_critical_shape_index__order2_n4_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order2_n5_point(kappa):
    return (
        3.8119352775338693
        * np.sqrt(0.0016750157355323587 * kappa**2 - 0.064139360954859656 * kappa + 1),
    )


def _curved_critical_shape_index__order2_n5_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order2_n5_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order2_n5_serial = _JIT(
    _curved_critical_shape_index__order2_n5_loop(range)
)
_curved_critical_shape_index__order2_n5_parallel = _PARALLEL(
    _curved_critical_shape_index__order2_n5_loop(numba.prange)
)


def curved_critical_shape_index__order2_n5(kappa, *, parallel=False):
    """curved_critical_shape_index, order2_n5, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order2_n5_parallel
        if parallel
        else _curved_critical_shape_index__order2_n5_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order2_n6_point(kappa):
    return (3.7224194364083982 * np.sqrt((7 / 3600) * kappa**2 - 5 / 72 * kappa + 1),)


def _curved_critical_shape_index__order2_n6_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order2_n6_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order2_n6_serial = _JIT(
    _curved_critical_shape_index__order2_n6_loop(range)
)
_curved_critical_shape_index__order2_n6_parallel = _PARALLEL(
    _curved_critical_shape_index__order2_n6_loop(numba.prange)
)


def curved_critical_shape_index__order2_n6(kappa, *, parallel=False):
    """curved_critical_shape_index, order2_n6, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order2_n6_parallel
        if parallel
        else _curved_critical_shape_index__order2_n6_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order2_n7_point(kappa):
    return (
        3.6720688074450352
        * np.sqrt(0.0021330403476289049 * kappa**2 - 0.072874716718298149 * kappa + 1),
    )


def _curved_critical_shape_index__order2_n7_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order2_n7_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order2_n7_serial = _JIT(
    _curved_critical_shape_index__order2_n7_loop(range)
)
_curved_critical_shape_index__order2_n7_parallel = _PARALLEL(
    _curved_critical_shape_index__order2_n7_loop(numba.prange)
)


def curved_critical_shape_index__order2_n7(kappa, *, parallel=False):
    """curved_critical_shape_index, order2_n7, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order2_n7_parallel
        if parallel
        else _curved_critical_shape_index__order2_n7_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order2_n8_point(kappa):
    return (
        3.6407188844978187
        * np.sqrt(0.0022671556827998677 * kappa**2 - 0.075197410588515215 * kappa + 1),
    )


def _curved_critical_shape_index__order2_n8_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order2_n8_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order2_n8_serial = _JIT(
    _curved_critical_shape_index__order2_n8_loop(range)
)
_curved_critical_shape_index__order2_n8_parallel = _PARALLEL(
    _curved_critical_shape_index__order2_n8_loop(numba.prange)
)


def curved_critical_shape_index__order2_n8(kappa, *, parallel=False):
    """curved_critical_shape_index, order2_n8, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order2_n8_parallel
        if parallel
        else _curved_critical_shape_index__order2_n8_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order3_n3_point(kappa):
    return (
        4.559014113909555
        * np.sqrt(-29 / 2822400 * kappa**3 + (1 / 1200) * kappa**2 - 1 / 24 * kappa + 1),
    )


def _curved_critical_shape_index__order3_n3_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order3_n3_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order3_n3_serial = _JIT(
    _curved_critical_shape_index__order3_n3_loop(range)
)
_curved_critical_shape_index__order3_n3_parallel = _PARALLEL(
    _curved_critical_shape_index__order3_n3_loop(numba.prange)
)


def curved_critical_shape_index__order3_n3(kappa, *, parallel=False):
    """curved_critical_shape_index, order3_n3, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order3_n3_parallel
        if parallel
        else _curved_critical_shape_index__order3_n3_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order3_n4_point(kappa):
    return (4 * np.sqrt(-1 / 58800 * kappa**3 + (7 / 5400) * kappa**2 - 1 / 18 * kappa + 1),)


def _curved_critical_shape_index__order3_n4_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order3_n4_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order3_n4_serial = _JIT(
    _curved_critical_shape_index__order3_n4_loop(range)
)
_curved_critical_shape_index__order3_n4_parallel = _PARALLEL(
    _curved_critical_shape_index__order3_n4_loop(numba.prange)
)


def curved_critical_shape_index__order3_n4(kappa, *, parallel=False):
    """curved_critical_shape_index, order3_n4, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order3_n4_parallel
        if parallel
        else _curved_critical_shape_index__order3_n4_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order3_n5_point(kappa):
    return (
        3.8119352775338693
        * np.sqrt(
            -2.3866454001912519e-05 * kappa**3
            + 0.0016750157355323587 * kappa**2
            - 0.064139360954859656 * kappa
            + 1
        ),
    )


def _curved_critical_shape_index__order3_n5_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order3_n5_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order3_n5_serial = _JIT(
    _curved_critical_shape_index__order3_n5_loop(range)
)
_curved_critical_shape_index__order3_n5_parallel = _PARALLEL(
    _curved_critical_shape_index__order3_n5_loop(numba.prange)
)


def curved_critical_shape_index__order3_n5(kappa, *, parallel=False):
    """curved_critical_shape_index, order3_n5, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order3_n5_parallel
        if parallel
        else _curved_critical_shape_index__order3_n5_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order3_n6_point(kappa):
    return (
        3.7224194364083982
        * np.sqrt(-83 / 2822400 * kappa**3 + (7 / 3600) * kappa**2 - 5 / 72 * kappa + 1),
    )


def _curved_critical_shape_index__order3_n6_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order3_n6_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order3_n6_serial = _JIT(
    _curved_critical_shape_index__order3_n6_loop(range)
)
_curved_critical_shape_index__order3_n6_parallel = _PARALLEL(
    _curved_critical_shape_index__order3_n6_loop(numba.prange)
)


def curved_critical_shape_index__order3_n6(kappa, *, parallel=False):
    """curved_critical_shape_index, order3_n6, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order3_n6_parallel
        if parallel
        else _curved_critical_shape_index__order3_n6_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order3_n7_point(kappa):
    return (
        3.6720688074450352
        * np.sqrt(
            -3.3588483499397912e-05 * kappa**3
            + 0.0021330403476289049 * kappa**2
            - 0.072874716718298149 * kappa
            + 1
        ),
    )


def _curved_critical_shape_index__order3_n7_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order3_n7_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order3_n7_serial = _JIT(
    _curved_critical_shape_index__order3_n7_loop(range)
)
_curved_critical_shape_index__order3_n7_parallel = _PARALLEL(
    _curved_critical_shape_index__order3_n7_loop(numba.prange)
)


def curved_critical_shape_index__order3_n7(kappa, *, parallel=False):
    """curved_critical_shape_index, order3_n7, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order3_n7_parallel
        if parallel
        else _curved_critical_shape_index__order3_n7_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order3_n8_point(kappa):
    return (
        3.6407188844978187
        * np.sqrt(
            -3.6705633413565287e-05 * kappa**3
            + 0.0022671556827998677 * kappa**2
            - 0.075197410588515215 * kappa
            + 1
        ),
    )


def _curved_critical_shape_index__order3_n8_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order3_n8_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order3_n8_serial = _JIT(
    _curved_critical_shape_index__order3_n8_loop(range)
)
_curved_critical_shape_index__order3_n8_parallel = _PARALLEL(
    _curved_critical_shape_index__order3_n8_loop(numba.prange)
)


def curved_critical_shape_index__order3_n8(kappa, *, parallel=False):
    """curved_critical_shape_index, order3_n8, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order3_n8_parallel
        if parallel
        else _curved_critical_shape_index__order3_n8_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order4_n3_point(kappa):
    return (
        4.559014113909555
        * np.sqrt(
            (11 / 127008000) * kappa**4
            - 29 / 2822400 * kappa**3
            + (1 / 1200) * kappa**2
            - 1 / 24 * kappa
            + 1
        ),
    )


def _curved_critical_shape_index__order4_n3_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order4_n3_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order4_n3_serial = _JIT(
    _curved_critical_shape_index__order4_n3_loop(range)
)
_curved_critical_shape_index__order4_n3_parallel = _PARALLEL(
    _curved_critical_shape_index__order4_n3_loop(numba.prange)
)


def curved_critical_shape_index__order4_n3(kappa, *, parallel=False):
    """curved_critical_shape_index, order4_n3, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order4_n3_parallel
        if parallel
        else _curved_critical_shape_index__order4_n3_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order4_n4_point(kappa):
    return (
        4
        * np.sqrt(
            (83 / 571536000) * kappa**4
            - 1 / 58800 * kappa**3
            + (7 / 5400) * kappa**2
            - 1 / 18 * kappa
            + 1
        ),
    )


def _curved_critical_shape_index__order4_n4_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order4_n4_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order4_n4_serial = _JIT(
    _curved_critical_shape_index__order4_n4_loop(range)
)
_curved_critical_shape_index__order4_n4_parallel = _PARALLEL(
    _curved_critical_shape_index__order4_n4_loop(numba.prange)
)


def curved_critical_shape_index__order4_n4(kappa, *, parallel=False):
    """curved_critical_shape_index, order4_n4, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order4_n4_parallel
        if parallel
        else _curved_critical_shape_index__order4_n4_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order4_n5_point(kappa):
    return (
        3.8119352775338693
        * np.sqrt(
            2.1551796313464254e-07 * kappa**4
            - 2.3866454001912519e-05 * kappa**3
            + 0.0016750157355323587 * kappa**2
            - 0.064139360954859656 * kappa
            + 1
        ),
    )


def _curved_critical_shape_index__order4_n5_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order4_n5_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order4_n5_serial = _JIT(
    _curved_critical_shape_index__order4_n5_loop(range)
)
_curved_critical_shape_index__order4_n5_parallel = _PARALLEL(
    _curved_critical_shape_index__order4_n5_loop(numba.prange)
)


def curved_critical_shape_index__order4_n5(kappa, *, parallel=False):
    """curved_critical_shape_index, order4_n5, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order4_n5_parallel
        if parallel
        else _curved_critical_shape_index__order4_n5_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order4_n6_point(kappa):
    return (
        3.7224194364083982
        * np.sqrt(
            (319 / 1143072000) * kappa**4
            - 83 / 2822400 * kappa**3
            + (7 / 3600) * kappa**2
            - 5 / 72 * kappa
            + 1
        ),
    )


def _curved_critical_shape_index__order4_n6_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order4_n6_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order4_n6_serial = _JIT(
    _curved_critical_shape_index__order4_n6_loop(range)
)
_curved_critical_shape_index__order4_n6_parallel = _PARALLEL(
    _curved_critical_shape_index__order4_n6_loop(numba.prange)
)


def curved_critical_shape_index__order4_n6(kappa, *, parallel=False):
    """curved_critical_shape_index, order4_n6, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order4_n6_parallel
        if parallel
        else _curved_critical_shape_index__order4_n6_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order4_n7_point(kappa):
    return (
        3.6720688074450352
        * np.sqrt(
            3.3052520529366178e-07 * kappa**4
            - 3.3588483499397912e-05 * kappa**3
            + 0.0021330403476289049 * kappa**2
            - 0.072874716718298149 * kappa
            + 1
        ),
    )


def _curved_critical_shape_index__order4_n7_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order4_n7_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order4_n7_serial = _JIT(
    _curved_critical_shape_index__order4_n7_loop(range)
)
_curved_critical_shape_index__order4_n7_parallel = _PARALLEL(
    _curved_critical_shape_index__order4_n7_loop(numba.prange)
)


def curved_critical_shape_index__order4_n7(kappa, *, parallel=False):
    """curved_critical_shape_index, order4_n7, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order4_n7_parallel
        if parallel
        else _curved_critical_shape_index__order4_n7_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _curved_critical_shape_index__order4_n8_point(kappa):
    return (
        3.6407188844978187
        * np.sqrt(
            3.7067273757451095e-07 * kappa**4
            - 3.6705633413565287e-05 * kappa**3
            + 0.0022671556827998677 * kappa**2
            - 0.075197410588515215 * kappa
            + 1
        ),
    )


def _curved_critical_shape_index__order4_n8_loop(loop):
    def run(kappa_in, out0):
        for i in loop(kappa_in.shape[0]):
            res = _curved_critical_shape_index__order4_n8_point(kappa_in[i])
            out0[i] = res[0]

    return run


_curved_critical_shape_index__order4_n8_serial = _JIT(
    _curved_critical_shape_index__order4_n8_loop(range)
)
_curved_critical_shape_index__order4_n8_parallel = _PARALLEL(
    _curved_critical_shape_index__order4_n8_loop(numba.prange)
)


def curved_critical_shape_index__order4_n8(kappa, *, parallel=False):
    """curved_critical_shape_index, order4_n8, compiled: critical shape index shifted by
    curvature.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.curved_critical_shape_index first.
    """
    shape, flat = _prepare(kappa)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (
        _curved_critical_shape_index__order4_n8_parallel
        if parallel
        else _curved_critical_shape_index__order4_n8_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _energy__n3_point(eps, theta, s0, r, ell, phi):
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = 0.8660254037844386 * x1
    x5 = (1 / 2) * x2
    x6 = x4 + x5
    x7 = 0.8660254037844386 * x2
    x8 = (1 / 2) * x1
    x9 = -x4 + x5
    return (
        (1 / 2)
        * r
        * (
            1.5196713713031851
            * ell
            * x0
            * (
                math.sqrt((x6) * (x6) + (x3 * x6 - x7 + x8) * (x3 * x6 - x7 + x8))
                + math.sqrt((x9) * (x9) + (x3 * x9 + x7 + x8) * (x3 * x9 + x7 + x8))
                + math.sqrt((x1 + x2 * x3) * (x1 + x2 * x3) + (x2) * (x2))
            )
            - s0
        )
        ** 2
        + (1 / 2) * (ell**2 * x0**2 - 1) ** 2,
    )


def _energy__n3_loop(loop):
    def run(eps_in, theta_in, s0_in, r_in, ell_in, phi_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _energy__n3_point(eps_in[i], theta_in[i], s0_in[i], r_in[i], ell_in[i], phi_in[i])
            out0[i] = res[0]

    return run


_energy__n3_serial = _JIT(_energy__n3_loop(range))
_energy__n3_parallel = _PARALLEL(_energy__n3_loop(numba.prange))


def energy__n3(eps, theta, s0, r, ell, phi, *, parallel=False):
    """energy, n3, compiled: vertex-model energy of the deformed cell.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.energy first.
    """
    shape, flat = _prepare(eps, theta, s0, r, ell, phi)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_energy__n3_parallel if parallel else _energy__n3_serial)(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _energy__n3_phidefault_point(eps, theta, s0, r, ell):
    x0 = eps + 1
    x1 = np.tan(theta)
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    return (
        (1 / 2)
        * r
        * (
            1.5196713713031851
            * ell
            * x0
            * (
                math.sqrt((1) * (1) + (x1) * (x1))
                + (1 / 2)
                * math.sqrt(
                    (1) * (1)
                    + ((x1 - 1.7320508075688772) - 1.0035084221806903e-16)
                    * ((x1 - 1.7320508075688772) - 1.0035084221806903e-16)
                )
                + (1 / 2)
                * math.sqrt(
                    (1) * (1)
                    + ((x1 + 1.7320508075688772) + 1.0035084221806903e-16)
                    * ((x1 + 1.7320508075688772) + 1.0035084221806903e-16)
                )
            )
            - s0
        )
        ** 2
        + (1 / 2) * (ell**2 * x0**2 - 1) ** 2,
    )


def _energy__n3_phidefault_loop(loop):
    def run(eps_in, theta_in, s0_in, r_in, ell_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _energy__n3_phidefault_point(eps_in[i], theta_in[i], s0_in[i], r_in[i], ell_in[i])
            out0[i] = res[0]

    return run


_energy__n3_phidefault_serial = _JIT(_energy__n3_phidefault_loop(range))
_energy__n3_phidefault_parallel = _PARALLEL(_energy__n3_phidefault_loop(numba.prange))


def energy__n3_phidefault(eps, theta, s0, r, ell, *, parallel=False):
    """energy, n3_phidefault, compiled: vertex-model energy of the deformed cell.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.energy first.
    """
    shape, flat = _prepare(eps, theta, s0, r, ell)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_energy__n3_phidefault_parallel if parallel else _energy__n3_phidefault_serial)(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _energy__n4_point(eps, theta, s0, r, ell, phi):
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    return (
        (1 / 2)
        * r
        * (
            ell
            * x0
            * (
                2 * math.sqrt((x1 + x2 * x3) * (x1 + x2 * x3) + (x2) * (x2))
                + 2 * math.sqrt((x1 * x3 - x2) * (x1 * x3 - x2) + (x1) * (x1))
            )
            - s0
        )
        ** 2
        + (1 / 2) * (ell**2 * x0**2 - 1) ** 2,
    )


def _energy__n4_loop(loop):
    def run(eps_in, theta_in, s0_in, r_in, ell_in, phi_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _energy__n4_point(eps_in[i], theta_in[i], s0_in[i], r_in[i], ell_in[i], phi_in[i])
            out0[i] = res[0]

    return run


_energy__n4_serial = _JIT(_energy__n4_loop(range))
_energy__n4_parallel = _PARALLEL(_energy__n4_loop(numba.prange))


def energy__n4(eps, theta, s0, r, ell, phi, *, parallel=False):
    """energy, n4, compiled: vertex-model energy of the deformed cell.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.energy first.
    """
    shape, flat = _prepare(eps, theta, s0, r, ell, phi)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_energy__n4_parallel if parallel else _energy__n4_serial)(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _energy__n4_phidefault_point(eps, theta, s0, r, ell):
    x0 = eps + 1
    return (
        (1 / 2)
        * r
        * (ell * x0 * (2 * math.sqrt((1) * (1) + (np.tan(theta)) * (np.tan(theta))) + 2) - s0) ** 2
        + (1 / 2) * (ell**2 * x0**2 - 1) ** 2,
    )


def _energy__n4_phidefault_loop(loop):
    def run(eps_in, theta_in, s0_in, r_in, ell_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _energy__n4_phidefault_point(eps_in[i], theta_in[i], s0_in[i], r_in[i], ell_in[i])
            out0[i] = res[0]

    return run


_energy__n4_phidefault_serial = _JIT(_energy__n4_phidefault_loop(range))
_energy__n4_phidefault_parallel = _PARALLEL(_energy__n4_phidefault_loop(numba.prange))


def energy__n4_phidefault(eps, theta, s0, r, ell, *, parallel=False):
    """energy, n4_phidefault, compiled: vertex-model energy of the deformed cell.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.energy first.
    """
    shape, flat = _prepare(eps, theta, s0, r, ell)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_energy__n4_phidefault_parallel if parallel else _energy__n4_phidefault_serial)(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _energy__n5_point(eps, theta, s0, r, ell, phi):
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = 0.30901699437494745 * x2
    x5 = 0.95105651629515353 * x1
    x6 = x4 + x5
    x7 = 0.95105651629515353 * x2
    x8 = 0.30901699437494745 * x1
    x9 = 0.80901699437494745 * x2
    x10 = 0.58778525229247314 * x1
    x11 = x10 + x9
    x12 = 0.58778525229247314 * x2
    x13 = 0.80901699437494745 * x1
    x14 = x4 - x5
    x15 = -x10 + x9
    return (
        (1 / 2)
        * r
        * (
            0.76238705550677388
            * ell
            * x0
            * (
                math.sqrt((x11) * (x11) + (x11 * x3 - x12 + x13) * (x11 * x3 - x12 + x13))
                + math.sqrt((x14) * (x14) + (x14 * x3 + x7 + x8) * (x14 * x3 + x7 + x8))
                + math.sqrt((x15) * (x15) + (x12 + x13 + x15 * x3) * (x12 + x13 + x15 * x3))
                + math.sqrt((x6) * (x6) + (x3 * x6 - x7 + x8) * (x3 * x6 - x7 + x8))
                + math.sqrt((x1 + x2 * x3) * (x1 + x2 * x3) + (x2) * (x2))
            )
            - s0
        )
        ** 2
        + (1 / 2) * (ell**2 * x0**2 - 1) ** 2,
    )


def _energy__n5_loop(loop):
    def run(eps_in, theta_in, s0_in, r_in, ell_in, phi_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _energy__n5_point(eps_in[i], theta_in[i], s0_in[i], r_in[i], ell_in[i], phi_in[i])
            out0[i] = res[0]

    return run


_energy__n5_serial = _JIT(_energy__n5_loop(range))
_energy__n5_parallel = _PARALLEL(_energy__n5_loop(numba.prange))


def energy__n5(eps, theta, s0, r, ell, phi, *, parallel=False):
    """energy, n5, compiled: vertex-model energy of the deformed cell.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.energy first.
    """
    shape, flat = _prepare(eps, theta, s0, r, ell, phi)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_energy__n5_parallel if parallel else _energy__n5_serial)(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _energy__n5_phidefault_point(eps, theta, s0, r, ell):
    x0 = eps + 1
    x1 = np.tan(theta)
    # hi + lo = -3.0776835371752534026 (the rounding of hi added back)
    # hi + lo = -0.72654252800536088590 (the rounding of hi added back)
    # hi + lo = 0.72654252800536088590 (the rounding of hi added back)
    # hi + lo = 3.0776835371752534026 (the rounding of hi added back)
    return (
        (1 / 2)
        * r
        * (
            0.76238705550677388
            * ell
            * x0
            * (
                math.sqrt((1) * (1) + (x1) * (x1))
                + 0.30901699437494745
                * math.sqrt(
                    (1) * (1)
                    + ((x1 - 3.0776835371752536) + 1.5604510480123677e-16)
                    * ((x1 - 3.0776835371752536) + 1.5604510480123677e-16)
                )
                + 0.80901699437494745
                * math.sqrt(
                    (1) * (1)
                    + ((x1 - 0.7265425280053609) + 1.3283798985961028e-17)
                    * ((x1 - 0.7265425280053609) + 1.3283798985961028e-17)
                )
                + 0.80901699437494745
                * math.sqrt(
                    (1) * (1)
                    + ((x1 + 0.7265425280053609) - 1.3283798985961028e-17)
                    * ((x1 + 0.7265425280053609) - 1.3283798985961028e-17)
                )
                + 0.30901699437494745
                * math.sqrt(
                    (1) * (1)
                    + ((x1 + 3.0776835371752536) - 1.5604510480123677e-16)
                    * ((x1 + 3.0776835371752536) - 1.5604510480123677e-16)
                )
            )
            - s0
        )
        ** 2
        + (1 / 2) * (ell**2 * x0**2 - 1) ** 2,
    )


def _energy__n5_phidefault_loop(loop):
    def run(eps_in, theta_in, s0_in, r_in, ell_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _energy__n5_phidefault_point(eps_in[i], theta_in[i], s0_in[i], r_in[i], ell_in[i])
            out0[i] = res[0]

    return run


_energy__n5_phidefault_serial = _JIT(_energy__n5_phidefault_loop(range))
_energy__n5_phidefault_parallel = _PARALLEL(_energy__n5_phidefault_loop(numba.prange))


def energy__n5_phidefault(eps, theta, s0, r, ell, *, parallel=False):
    """energy, n5_phidefault, compiled: vertex-model energy of the deformed cell.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.energy first.
    """
    shape, flat = _prepare(eps, theta, s0, r, ell)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_energy__n5_phidefault_parallel if parallel else _energy__n5_phidefault_serial)(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _energy__n6_point(eps, theta, s0, r, ell, phi):
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = 0.8660254037844386 * x1
    x5 = (1 / 2) * x2
    x6 = x4 + x5
    x7 = 0.8660254037844386 * x2
    x8 = (1 / 2) * x1
    x9 = -x4 + x5
    return (
        (1 / 2)
        * r
        * (
            0.62040323940139974
            * ell
            * x0
            * (
                2 * math.sqrt((x6) * (x6) + (x3 * x6 - x7 + x8) * (x3 * x6 - x7 + x8))
                + 2 * math.sqrt((x9) * (x9) + (x3 * x9 + x7 + x8) * (x3 * x9 + x7 + x8))
                + 2 * math.sqrt((x1 + x2 * x3) * (x1 + x2 * x3) + (x2) * (x2))
            )
            - s0
        )
        ** 2
        + (1 / 2) * (ell**2 * x0**2 - 1) ** 2,
    )


def _energy__n6_loop(loop):
    def run(eps_in, theta_in, s0_in, r_in, ell_in, phi_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _energy__n6_point(eps_in[i], theta_in[i], s0_in[i], r_in[i], ell_in[i], phi_in[i])
            out0[i] = res[0]

    return run


_energy__n6_serial = _JIT(_energy__n6_loop(range))
_energy__n6_parallel = _PARALLEL(_energy__n6_loop(numba.prange))


def energy__n6(eps, theta, s0, r, ell, phi, *, parallel=False):
    """energy, n6, compiled: vertex-model energy of the deformed cell.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.energy first.
    """
    shape, flat = _prepare(eps, theta, s0, r, ell, phi)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_energy__n6_parallel if parallel else _energy__n6_serial)(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _energy__n6_phidefault_point(eps, theta, s0, r, ell):
    x0 = eps + 1
    x1 = np.tan(theta)
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    return (
        (1 / 2)
        * r
        * (
            0.62040323940139974
            * ell
            * x0
            * (
                2 * math.sqrt((1) * (1) + (x1) * (x1))
                + math.sqrt(
                    (1) * (1)
                    + ((x1 - 1.7320508075688772) - 1.0035084221806903e-16)
                    * ((x1 - 1.7320508075688772) - 1.0035084221806903e-16)
                )
                + math.sqrt(
                    (1) * (1)
                    + ((x1 + 1.7320508075688772) + 1.0035084221806903e-16)
                    * ((x1 + 1.7320508075688772) + 1.0035084221806903e-16)
                )
            )
            - s0
        )
        ** 2
        + (1 / 2) * (ell**2 * x0**2 - 1) ** 2,
    )


def _energy__n6_phidefault_loop(loop):
    def run(eps_in, theta_in, s0_in, r_in, ell_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _energy__n6_phidefault_point(eps_in[i], theta_in[i], s0_in[i], r_in[i], ell_in[i])
            out0[i] = res[0]

    return run


_energy__n6_phidefault_serial = _JIT(_energy__n6_phidefault_loop(range))
_energy__n6_phidefault_parallel = _PARALLEL(_energy__n6_phidefault_loop(numba.prange))


def energy__n6_phidefault(eps, theta, s0, r, ell, *, parallel=False):
    """energy, n6_phidefault, compiled: vertex-model energy of the deformed cell.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.energy first.
    """
    shape, flat = _prepare(eps, theta, s0, r, ell)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_energy__n6_phidefault_parallel if parallel else _energy__n6_phidefault_serial)(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _energy__n7_point(eps, theta, s0, r, ell, phi):
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = 0.22252093395631439 * x2
    x5 = 0.97492791218182362 * x1
    x6 = x4 + x5
    x7 = 0.97492791218182362 * x2
    x8 = 0.22252093395631439 * x1
    x9 = 0.62348980185873348 * x2
    x10 = 0.7818314824680298 * x1
    x11 = x10 + x9
    x12 = 0.7818314824680298 * x2
    x13 = 0.62348980185873348 * x1
    x14 = 0.90096886790241915 * x2
    x15 = 0.43388373911755812 * x1
    x16 = x14 + x15
    x17 = 0.43388373911755812 * x2
    x18 = 0.90096886790241915 * x1
    x19 = x4 - x5
    x20 = -x10 + x9
    x21 = x14 - x15
    return (
        (1 / 2)
        * r
        * (
            0.52458125820643353
            * ell
            * x0
            * (
                math.sqrt((x11) * (x11) + (x11 * x3 - x12 + x13) * (x11 * x3 - x12 + x13))
                + math.sqrt((x16) * (x16) + (x16 * x3 - x17 + x18) * (x16 * x3 - x17 + x18))
                + math.sqrt((x19) * (x19) + (x19 * x3 + x7 + x8) * (x19 * x3 + x7 + x8))
                + math.sqrt((x20) * (x20) + (x12 + x13 + x20 * x3) * (x12 + x13 + x20 * x3))
                + math.sqrt((x21) * (x21) + (x17 + x18 + x21 * x3) * (x17 + x18 + x21 * x3))
                + math.sqrt((x6) * (x6) + (x3 * x6 - x7 + x8) * (x3 * x6 - x7 + x8))
                + math.sqrt((x1 + x2 * x3) * (x1 + x2 * x3) + (x2) * (x2))
            )
            - s0
        )
        ** 2
        + (1 / 2) * (ell**2 * x0**2 - 1) ** 2,
    )


def _energy__n7_loop(loop):
    def run(eps_in, theta_in, s0_in, r_in, ell_in, phi_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _energy__n7_point(eps_in[i], theta_in[i], s0_in[i], r_in[i], ell_in[i], phi_in[i])
            out0[i] = res[0]

    return run


_energy__n7_serial = _JIT(_energy__n7_loop(range))
_energy__n7_parallel = _PARALLEL(_energy__n7_loop(numba.prange))


def energy__n7(eps, theta, s0, r, ell, phi, *, parallel=False):
    """energy, n7, compiled: vertex-model energy of the deformed cell.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.energy first.
    """
    shape, flat = _prepare(eps, theta, s0, r, ell, phi)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_energy__n7_parallel if parallel else _energy__n7_serial)(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _energy__n7_phidefault_point(eps, theta, s0, r, ell):
    x0 = eps + 1
    x1 = np.tan(theta)
    # hi + lo = -4.3812862675348230724 (the rounding of hi added back)
    # hi + lo = -1.2539603376627038376 (the rounding of hi added back)
    # hi + lo = -0.48157461880752864433 (the rounding of hi added back)
    # hi + lo = 0.48157461880752864433 (the rounding of hi added back)
    # hi + lo = 1.2539603376627038376 (the rounding of hi added back)
    # hi + lo = 4.3812862675348230724 (the rounding of hi added back)
    return (
        (1 / 2)
        * r
        * (
            0.52458125820643353
            * ell
            * x0
            * (
                math.sqrt((1) * (1) + (x1) * (x1))
                + 0.22252093395631439
                * math.sqrt(
                    (1) * (1)
                    + ((x1 - 4.381286267534823) - 9.6671411668011828e-17)
                    * ((x1 - 4.381286267534823) - 9.6671411668011828e-17)
                )
                + 0.62348980185873348
                * math.sqrt(
                    (1) * (1)
                    + ((x1 - 1.2539603376627038) - 7.6374130217680354e-17)
                    * ((x1 - 1.2539603376627038) - 7.6374130217680354e-17)
                )
                + 0.90096886790241915
                * math.sqrt(
                    (1) * (1)
                    + ((x1 - 0.48157461880752866) + 2.0566691423264659e-17)
                    * ((x1 - 0.48157461880752866) + 2.0566691423264659e-17)
                )
                + 0.90096886790241915
                * math.sqrt(
                    (1) * (1)
                    + ((x1 + 0.48157461880752866) - 2.0566691423264659e-17)
                    * ((x1 + 0.48157461880752866) - 2.0566691423264659e-17)
                )
                + 0.62348980185873348
                * math.sqrt(
                    (1) * (1)
                    + ((x1 + 1.2539603376627038) + 7.6374130217680354e-17)
                    * ((x1 + 1.2539603376627038) + 7.6374130217680354e-17)
                )
                + 0.22252093395631439
                * math.sqrt(
                    (1) * (1)
                    + ((x1 + 4.381286267534823) + 9.6671411668011828e-17)
                    * ((x1 + 4.381286267534823) + 9.6671411668011828e-17)
                )
            )
            - s0
        )
        ** 2
        + (1 / 2) * (ell**2 * x0**2 - 1) ** 2,
    )


def _energy__n7_phidefault_loop(loop):
    def run(eps_in, theta_in, s0_in, r_in, ell_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _energy__n7_phidefault_point(eps_in[i], theta_in[i], s0_in[i], r_in[i], ell_in[i])
            out0[i] = res[0]

    return run


_energy__n7_phidefault_serial = _JIT(_energy__n7_phidefault_loop(range))
_energy__n7_phidefault_parallel = _PARALLEL(_energy__n7_phidefault_loop(numba.prange))


def energy__n7_phidefault(eps, theta, s0, r, ell, *, parallel=False):
    """energy, n7_phidefault, compiled: vertex-model energy of the deformed cell.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.energy first.
    """
    shape, flat = _prepare(eps, theta, s0, r, ell)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_energy__n7_phidefault_parallel if parallel else _energy__n7_phidefault_serial)(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _energy__n8_point(eps, theta, s0, r, ell, phi):
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = 0.70710678118654757 * x2
    x5 = 0.70710678118654757 * x1
    x6 = x4 + x5
    x7 = x4 - x5
    return (
        (1 / 2)
        * r
        * (
            0.45508986056222733
            * ell
            * x0
            * (
                2 * math.sqrt((x6) * (x6) + (x3 * x6 - x4 + x5) * (x3 * x6 - x4 + x5))
                + 2 * math.sqrt((x7) * (x7) + (x3 * x7 + x6) * (x3 * x7 + x6))
                + 2 * math.sqrt((x1 + x2 * x3) * (x1 + x2 * x3) + (x2) * (x2))
                + 2 * math.sqrt((x1 * x3 - x2) * (x1 * x3 - x2) + (x1) * (x1))
            )
            - s0
        )
        ** 2
        + (1 / 2) * (ell**2 * x0**2 - 1) ** 2,
    )


def _energy__n8_loop(loop):
    def run(eps_in, theta_in, s0_in, r_in, ell_in, phi_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _energy__n8_point(eps_in[i], theta_in[i], s0_in[i], r_in[i], ell_in[i], phi_in[i])
            out0[i] = res[0]

    return run


_energy__n8_serial = _JIT(_energy__n8_loop(range))
_energy__n8_parallel = _PARALLEL(_energy__n8_loop(numba.prange))


def energy__n8(eps, theta, s0, r, ell, phi, *, parallel=False):
    """energy, n8, compiled: vertex-model energy of the deformed cell.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.energy first.
    """
    shape, flat = _prepare(eps, theta, s0, r, ell, phi)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_energy__n8_parallel if parallel else _energy__n8_serial)(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _energy__n8_phidefault_point(eps, theta, s0, r, ell):
    x0 = eps + 1
    x1 = np.tan(theta)
    return (
        (1 / 2)
        * r
        * (
            0.45508986056222733
            * ell
            * x0
            * (
                2 * math.sqrt((1) * (1) + (x1) * (x1))
                + 1.4142135623730951 * math.sqrt((1) * (1) + (x1 - 1) * (x1 - 1))
                + 1.4142135623730951 * math.sqrt((1) * (1) + (x1 + 1) * (x1 + 1))
                + 2
            )
            - s0
        )
        ** 2
        + (1 / 2) * (ell**2 * x0**2 - 1) ** 2,
    )


def _energy__n8_phidefault_loop(loop):
    def run(eps_in, theta_in, s0_in, r_in, ell_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _energy__n8_phidefault_point(eps_in[i], theta_in[i], s0_in[i], r_in[i], ell_in[i])
            out0[i] = res[0]

    return run


_energy__n8_phidefault_serial = _JIT(_energy__n8_phidefault_loop(range))
_energy__n8_phidefault_parallel = _PARALLEL(_energy__n8_phidefault_loop(numba.prange))


def energy__n8_phidefault(eps, theta, s0, r, ell, *, parallel=False):
    """energy, n8_phidefault, compiled: vertex-model energy of the deformed cell.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.energy first.
    """
    shape, flat = _prepare(eps, theta, s0, r, ell)
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_energy__n8_phidefault_parallel if parallel else _energy__n8_phidefault_serial)(*flat, *outs)
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _flat_edge_area_with_gradient__general_point(xa, ya, xb, yb):
    x0 = (1 / 2) * yb
    x1 = (1 / 2) * xb
    return x0 * xa - x1 * ya, x0, -x1, -1 / 2 * ya, (1 / 2) * xa


def _flat_edge_area_with_gradient__general_loop(loop):
    def run(xa_in, ya_in, xb_in, yb_in, out0, out1, out2, out3, out4):
        for i in loop(xa_in.shape[0]):
            res = _flat_edge_area_with_gradient__general_point(
                xa_in[i], ya_in[i], xb_in[i], yb_in[i]
            )
            out0[i] = res[0]
            out1[i] = res[1]
            out2[i] = res[2]
            out3[i] = res[3]
            out4[i] = res[4]

    return run


_flat_edge_area_with_gradient__general_serial = _JIT(
    _flat_edge_area_with_gradient__general_loop(range)
)
_flat_edge_area_with_gradient__general_parallel = _PARALLEL(
    _flat_edge_area_with_gradient__general_loop(numba.prange)
)


def flat_edge_area_with_gradient__general(xa, ya, xb, yb, *, parallel=False):
    """flat_edge_area_with_gradient, general, compiled: the shoelace term of edge ab and its
    gradient, in one call.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.flat_edge_area_with_gradient first.
    """
    shape, flat = _prepare(xa, ya, xb, yb)
    outs = [np.empty(flat[0].shape) for _ in range(5)]
    (
        _flat_edge_area_with_gradient__general_parallel
        if parallel
        else _flat_edge_area_with_gradient__general_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return tuple(outs)


@_JIT
def _flat_edge_length_with_gradient__general_point(xa, ya, xb, yb):
    x0 = xa - xb
    x1 = ya - yb
    x2 = -x0
    x3 = -x1
    x4 = 1 / np.sqrt(x2**2 + x3**2)
    return math.sqrt((x0) * (x0) + (x1) * (x1)), x0 * x4, x1 * x4, x2 * x4, x3 * x4


def _flat_edge_length_with_gradient__general_loop(loop):
    def run(xa_in, ya_in, xb_in, yb_in, out0, out1, out2, out3, out4):
        for i in loop(xa_in.shape[0]):
            res = _flat_edge_length_with_gradient__general_point(
                xa_in[i], ya_in[i], xb_in[i], yb_in[i]
            )
            out0[i] = res[0]
            out1[i] = res[1]
            out2[i] = res[2]
            out3[i] = res[3]
            out4[i] = res[4]

    return run


_flat_edge_length_with_gradient__general_serial = _JIT(
    _flat_edge_length_with_gradient__general_loop(range)
)
_flat_edge_length_with_gradient__general_parallel = _PARALLEL(
    _flat_edge_length_with_gradient__general_loop(numba.prange)
)


def flat_edge_length_with_gradient__general(xa, ya, xb, yb, *, parallel=False):
    """flat_edge_length_with_gradient, general, compiled: length of the edge ab and its
    gradient, in one call.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.flat_edge_length_with_gradient first.
    """
    shape, flat = _prepare(xa, ya, xb, yb)
    outs = [np.empty(flat[0].shape) for _ in range(5)]
    (
        _flat_edge_length_with_gradient__general_parallel
        if parallel
        else _flat_edge_length_with_gradient__general_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return tuple(outs)


@_JIT
def _flat_edge_length_with_hessian__general_point(xa, ya, xb, yb):
    x0 = xa - xb
    x1 = ya - yb
    x2 = -x0
    x3 = -x1
    x4 = x2**2 + x3**2
    x5 = 1 / np.sqrt(x4)
    x6 = x4 ** (-3 / 2)
    x7 = x1**2 * x6
    x8 = x0 * x1 * x6
    x9 = -x8
    x10 = x0**2 * x6
    return (
        math.sqrt((x0) * (x0) + (x1) * (x1)),
        x0 * x5,
        x1 * x5,
        x2 * x5,
        x3 * x5,
        x7,
        x9,
        -x7,
        x8,
        x10,
        x8,
        -x10,
        x7,
        x9,
        x10,
    )


def _flat_edge_length_with_hessian__general_loop(loop):
    def run(
        xa_in,
        ya_in,
        xb_in,
        yb_in,
        out0,
        out1,
        out2,
        out3,
        out4,
        out5,
        out6,
        out7,
        out8,
        out9,
        out10,
        out11,
        out12,
        out13,
        out14,
    ):
        for i in loop(xa_in.shape[0]):
            res = _flat_edge_length_with_hessian__general_point(
                xa_in[i], ya_in[i], xb_in[i], yb_in[i]
            )
            out0[i] = res[0]
            out1[i] = res[1]
            out2[i] = res[2]
            out3[i] = res[3]
            out4[i] = res[4]
            out5[i] = res[5]
            out6[i] = res[6]
            out7[i] = res[7]
            out8[i] = res[8]
            out9[i] = res[9]
            out10[i] = res[10]
            out11[i] = res[11]
            out12[i] = res[12]
            out13[i] = res[13]
            out14[i] = res[14]

    return run


_flat_edge_length_with_hessian__general_serial = _JIT(
    _flat_edge_length_with_hessian__general_loop(range)
)
_flat_edge_length_with_hessian__general_parallel = _PARALLEL(
    _flat_edge_length_with_hessian__general_loop(numba.prange)
)


def flat_edge_length_with_hessian__general(xa, ya, xb, yb, *, parallel=False):
    """flat_edge_length_with_hessian, general, compiled: length of the edge ab, its gradient
    and Hessian, in one call.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.flat_edge_length_with_hessian first.
    """
    shape, flat = _prepare(xa, ya, xb, yb)
    outs = [np.empty(flat[0].shape) for _ in range(15)]
    (
        _flat_edge_length_with_hessian__general_parallel
        if parallel
        else _flat_edge_length_with_hessian__general_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return tuple(outs)


@_JIT
def _landau_alpha__n3_point(eps, s0, r, phi, root0, deficit0):
    x0 = s0 > 4.559014113909555
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    x4 = (s0 - 4.559014113909555) - 2.6242282493491248e-16
    x6 = deficit0
    return (
        7.794228634059948
        * r
        * (eps + 1)
        * (
            eps
            - (
                0.2193456688254154 * x4
                if x0
                else -0.43869133765083079
                * x4
                * (x6 - 2)
                / (20.784609690826528 * r + 2 * x6**2 - 6 * x6 + 4)
            )
        )
        * (1 if x0 else root0**2),
    )


def _landau_alpha__n3_loop(loop):
    def run(eps_in, s0_in, r_in, phi_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_alpha__n3_point(
                eps_in[i], s0_in[i], r_in[i], phi_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_alpha__n3_serial = _JIT(_landau_alpha__n3_loop(range))
_landau_alpha__n3_parallel = _PARALLEL(_landau_alpha__n3_loop(numba.prange))


def landau_alpha__n3(eps, s0, r, phi, *, parallel=False):
    """landau_alpha, n3, compiled: landau coefficient alpha, of the quadratic tilt term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_alpha first.
    """
    shape, flat = _prepare(eps, s0, r, phi)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n3, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_alpha__n3_parallel if parallel else _landau_alpha__n3_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_alpha__n3_phidefault_point(eps, s0, r, root0, deficit0):
    x0 = s0 > 4.559014113909555
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    x4 = (s0 - 4.559014113909555) - 2.6242282493491248e-16
    x6 = deficit0
    return (
        7.794228634059948
        * r
        * (eps + 1)
        * (
            eps
            - (
                0.2193456688254154 * x4
                if x0
                else -0.43869133765083079
                * x4
                * (x6 - 2)
                / (20.784609690826528 * r + 2 * x6**2 - 6 * x6 + 4)
            )
        )
        * (1 if x0 else root0**2),
    )


def _landau_alpha__n3_phidefault_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_alpha__n3_phidefault_point(
                eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_alpha__n3_phidefault_serial = _JIT(_landau_alpha__n3_phidefault_loop(range))
_landau_alpha__n3_phidefault_parallel = _PARALLEL(_landau_alpha__n3_phidefault_loop(numba.prange))


def landau_alpha__n3_phidefault(eps, s0, r, *, parallel=False):
    """landau_alpha, n3_phidefault, compiled: landau coefficient alpha, of the quadratic tilt
    term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_alpha first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n3, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_alpha__n3_phidefault_parallel if parallel else _landau_alpha__n3_phidefault_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_alpha__n4_point(eps, s0, r, phi, root0, deficit0):
    x0 = s0 >= 4
    x1 = s0 - 4
    x3 = 2 * r
    x6 = deficit0
    return (
        x3
        * (eps + 1)
        * (
            eps
            - (
                (1 / 4) * s0 - 1
                if x0
                else -1 / 2 * x1 * (x6 - 2) / (16 * r + 2 * x6**2 - 6 * x6 + 4)
            )
        )
        * (np.cos(4 * phi) + 3)
        * (1 if x0 else root0**2),
    )


def _landau_alpha__n4_loop(loop):
    def run(eps_in, s0_in, r_in, phi_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_alpha__n4_point(
                eps_in[i], s0_in[i], r_in[i], phi_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_alpha__n4_serial = _JIT(_landau_alpha__n4_loop(range))
_landau_alpha__n4_parallel = _PARALLEL(_landau_alpha__n4_loop(numba.prange))


def landau_alpha__n4(eps, s0, r, phi, *, parallel=False):
    """landau_alpha, n4, compiled: landau coefficient alpha, of the quadratic tilt term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_alpha first.
    """
    shape, flat = _prepare(eps, s0, r, phi)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n4, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_alpha__n4_parallel if parallel else _landau_alpha__n4_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_alpha__n4_phidefault_point(eps, s0, r, root0, deficit0):
    x0 = s0 >= 4
    x1 = s0 - 4
    x2 = 8 * r
    x7 = deficit0
    return (
        x2
        * (eps + 1)
        * (
            eps
            - (
                (1 / 4) * s0 - 1
                if x0
                else -1 / 2 * x1 * (x7 - 2) / (16 * r + 2 * x7**2 - 6 * x7 + 4)
            )
        )
        * (1 if x0 else root0**2),
    )


def _landau_alpha__n4_phidefault_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_alpha__n4_phidefault_point(
                eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_alpha__n4_phidefault_serial = _JIT(_landau_alpha__n4_phidefault_loop(range))
_landau_alpha__n4_phidefault_parallel = _PARALLEL(_landau_alpha__n4_phidefault_loop(numba.prange))


def landau_alpha__n4_phidefault(eps, s0, r, *, parallel=False):
    """landau_alpha, n4_phidefault, compiled: landau coefficient alpha, of the quadratic tilt
    term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_alpha first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n4, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_alpha__n4_phidefault_parallel if parallel else _landau_alpha__n4_phidefault_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_alpha__n5_point(eps, s0, r, phi, root0, deficit0):
    x0 = s0 > 3.8119352775338693
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x4 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x6 = deficit0
    return (
        5.4490689600402069
        * r
        * (eps + 1)
        * (
            eps
            - (
                0.26233393990019416 * x4
                if x0
                else -0.52466787980038831
                * x4
                * (x6 - 2)
                / (14.530850560107218 * r + 2 * x6**2 - 6 * x6 + 4)
            )
        )
        * (1 if x0 else root0**2),
    )


def _landau_alpha__n5_loop(loop):
    def run(eps_in, s0_in, r_in, phi_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_alpha__n5_point(
                eps_in[i], s0_in[i], r_in[i], phi_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_alpha__n5_serial = _JIT(_landau_alpha__n5_loop(range))
_landau_alpha__n5_parallel = _PARALLEL(_landau_alpha__n5_loop(numba.prange))


def landau_alpha__n5(eps, s0, r, phi, *, parallel=False):
    """landau_alpha, n5, compiled: landau coefficient alpha, of the quadratic tilt term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_alpha first.
    """
    shape, flat = _prepare(eps, s0, r, phi)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n5, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_alpha__n5_parallel if parallel else _landau_alpha__n5_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_alpha__n5_phidefault_point(eps, s0, r, root0, deficit0):
    x0 = s0 > 3.8119352775338693
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x4 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x6 = deficit0
    return (
        5.4490689600402069
        * r
        * (eps + 1)
        * (
            eps
            - (
                0.26233393990019416 * x4
                if x0
                else -0.52466787980038831
                * x4
                * (x6 - 2)
                / (14.530850560107218 * r + 2 * x6**2 - 6 * x6 + 4)
            )
        )
        * (1 if x0 else root0**2),
    )


def _landau_alpha__n5_phidefault_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_alpha__n5_phidefault_point(
                eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_alpha__n5_phidefault_serial = _JIT(_landau_alpha__n5_phidefault_loop(range))
_landau_alpha__n5_phidefault_parallel = _PARALLEL(_landau_alpha__n5_phidefault_loop(numba.prange))


def landau_alpha__n5_phidefault(eps, s0, r, *, parallel=False):
    """landau_alpha, n5_phidefault, compiled: landau coefficient alpha, of the quadratic tilt
    term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_alpha first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n5, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_alpha__n5_phidefault_parallel if parallel else _landau_alpha__n5_phidefault_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_alpha__n6_point(eps, s0, r, phi, root0, deficit0):
    x0 = s0 > 3.7224194364083982
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x4 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x6 = deficit0
    return (
        5.196152422706632
        * r
        * (eps + 1)
        * (
            eps
            - (
                0.2686424829558855 * x4
                if x0
                else -0.537284965911771
                * x4
                * (x6 - 2)
                / (13.856406460551018 * r + 2 * x6**2 - 6 * x6 + 4)
            )
        )
        * (1 if x0 else root0**2),
    )


def _landau_alpha__n6_loop(loop):
    def run(eps_in, s0_in, r_in, phi_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_alpha__n6_point(
                eps_in[i], s0_in[i], r_in[i], phi_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_alpha__n6_serial = _JIT(_landau_alpha__n6_loop(range))
_landau_alpha__n6_parallel = _PARALLEL(_landau_alpha__n6_loop(numba.prange))


def landau_alpha__n6(eps, s0, r, phi, *, parallel=False):
    """landau_alpha, n6, compiled: landau coefficient alpha, of the quadratic tilt term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_alpha first.
    """
    shape, flat = _prepare(eps, s0, r, phi)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n6, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_alpha__n6_parallel if parallel else _landau_alpha__n6_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_alpha__n6_phidefault_point(eps, s0, r, root0, deficit0):
    x0 = s0 > 3.7224194364083982
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x4 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x6 = deficit0
    return (
        5.196152422706632
        * r
        * (eps + 1)
        * (
            eps
            - (
                0.2686424829558855 * x4
                if x0
                else -0.537284965911771
                * x4
                * (x6 - 2)
                / (13.856406460551018 * r + 2 * x6**2 - 6 * x6 + 4)
            )
        )
        * (1 if x0 else root0**2),
    )


def _landau_alpha__n6_phidefault_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_alpha__n6_phidefault_point(
                eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_alpha__n6_phidefault_serial = _JIT(_landau_alpha__n6_phidefault_loop(range))
_landau_alpha__n6_phidefault_parallel = _PARALLEL(_landau_alpha__n6_phidefault_loop(numba.prange))


def landau_alpha__n6_phidefault(eps, s0, r, *, parallel=False):
    """landau_alpha, n6_phidefault, compiled: landau coefficient alpha, of the quadratic tilt
    term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_alpha first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n6, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_alpha__n6_phidefault_parallel if parallel else _landau_alpha__n6_phidefault_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_alpha__n7_point(eps, s0, r, phi, root0, deficit0):
    x0 = s0 >= 3.6720688074450352
    # hi + lo = -3.6720688074450350693 (the rounding of hi added back)
    x4 = (s0 - 3.6720688074450352) + 9.6356182788849407e-17
    x6 = deficit0
    return (
        5.0565334974790508
        * r
        * (eps + 1)
        * (
            eps
            - (
                0.27232605172662422 * x4
                if x0
                else -0.54465210345324844
                * x4
                * (x6 - 2)
                / (13.484089326610802 * r + 2 * x6**2 - 6 * x6 + 4)
            )
        )
        * (1 if x0 else root0**2),
    )


def _landau_alpha__n7_loop(loop):
    def run(eps_in, s0_in, r_in, phi_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_alpha__n7_point(
                eps_in[i], s0_in[i], r_in[i], phi_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_alpha__n7_serial = _JIT(_landau_alpha__n7_loop(range))
_landau_alpha__n7_parallel = _PARALLEL(_landau_alpha__n7_loop(numba.prange))


def landau_alpha__n7(eps, s0, r, phi, *, parallel=False):
    """landau_alpha, n7, compiled: landau coefficient alpha, of the quadratic tilt term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_alpha first.
    """
    shape, flat = _prepare(eps, s0, r, phi)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n7, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_alpha__n7_parallel if parallel else _landau_alpha__n7_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_alpha__n7_phidefault_point(eps, s0, r, root0, deficit0):
    x0 = s0 >= 3.6720688074450352
    # hi + lo = -3.6720688074450350693 (the rounding of hi added back)
    x4 = (s0 - 3.6720688074450352) + 9.6356182788849407e-17
    x6 = deficit0
    return (
        5.0565334974790508
        * r
        * (eps + 1)
        * (
            eps
            - (
                0.27232605172662422 * x4
                if x0
                else -0.54465210345324844
                * x4
                * (x6 - 2)
                / (13.484089326610802 * r + 2 * x6**2 - 6 * x6 + 4)
            )
        )
        * (1 if x0 else root0**2),
    )


def _landau_alpha__n7_phidefault_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_alpha__n7_phidefault_point(
                eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_alpha__n7_phidefault_serial = _JIT(_landau_alpha__n7_phidefault_loop(range))
_landau_alpha__n7_phidefault_parallel = _PARALLEL(_landau_alpha__n7_phidefault_loop(numba.prange))


def landau_alpha__n7_phidefault(eps, s0, r, *, parallel=False):
    """landau_alpha, n7_phidefault, compiled: landau coefficient alpha, of the quadratic tilt
    term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_alpha first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n7, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_alpha__n7_phidefault_parallel if parallel else _landau_alpha__n7_phidefault_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_alpha__n8_point(eps, s0, r, phi, root0, deficit0):
    x0 = s0 > 3.6407188844978187
    # hi + lo = -3.6407188844978187304 (the rounding of hi added back)
    x4 = (s0 - 3.6407188844978187) - 6.6731278765260039e-17
    x6 = deficit0
    return (
        4.9705627484771409
        * r
        * (eps + 1)
        * (
            eps
            - (
                0.27467102836695251 * x4
                if x0
                else -0.54934205673390502
                * x4
                * (x6 - 2)
                / (13.254833995939041 * r + 2 * x6**2 - 6 * x6 + 4)
            )
        )
        * (1 if x0 else root0**2),
    )


def _landau_alpha__n8_loop(loop):
    def run(eps_in, s0_in, r_in, phi_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_alpha__n8_point(
                eps_in[i], s0_in[i], r_in[i], phi_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_alpha__n8_serial = _JIT(_landau_alpha__n8_loop(range))
_landau_alpha__n8_parallel = _PARALLEL(_landau_alpha__n8_loop(numba.prange))


def landau_alpha__n8(eps, s0, r, phi, *, parallel=False):
    """landau_alpha, n8, compiled: landau coefficient alpha, of the quadratic tilt term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_alpha first.
    """
    shape, flat = _prepare(eps, s0, r, phi)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n8, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_alpha__n8_parallel if parallel else _landau_alpha__n8_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_alpha__n8_phidefault_point(eps, s0, r, root0, deficit0):
    x0 = s0 > 3.6407188844978187
    # hi + lo = -3.6407188844978187304 (the rounding of hi added back)
    x4 = (s0 - 3.6407188844978187) - 6.6731278765260039e-17
    x6 = deficit0
    return (
        4.9705627484771409
        * r
        * (eps + 1)
        * (
            eps
            - (
                0.27467102836695251 * x4
                if x0
                else -0.54934205673390502
                * x4
                * (x6 - 2)
                / (13.254833995939041 * r + 2 * x6**2 - 6 * x6 + 4)
            )
        )
        * (1 if x0 else root0**2),
    )


def _landau_alpha__n8_phidefault_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_alpha__n8_phidefault_point(
                eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_alpha__n8_phidefault_serial = _JIT(_landau_alpha__n8_phidefault_loop(range))
_landau_alpha__n8_phidefault_parallel = _PARALLEL(_landau_alpha__n8_phidefault_loop(numba.prange))


def landau_alpha__n8_phidefault(eps, s0, r, *, parallel=False):
    """landau_alpha, n8_phidefault, compiled: landau coefficient alpha, of the quadratic tilt
    term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_alpha first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n8, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_alpha__n8_phidefault_parallel if parallel else _landau_alpha__n8_phidefault_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_alpha__n10_point(eps, s0, r, phi, root0, deficit0):
    x0 = s0 >= 3.6051058027908494
    # hi + lo = -3.6051058027908491671 (the rounding of hi added back)
    x4 = (s0 - 3.6051058027908494) + 1.8930242548484907e-16
    x6 = deficit0
    return (
        4.8737954434935951
        * r
        * (eps + 1)
        * (
            eps
            - (
                0.27738436947560929 * x4
                if x0
                else -0.55476873895121859
                * x4
                * (x6 - 2)
                / (12.996787849316252 * r + 2 * x6**2 - 6 * x6 + 4)
            )
        )
        * (1 if x0 else root0**2),
    )


def _landau_alpha__n10_loop(loop):
    def run(eps_in, s0_in, r_in, phi_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_alpha__n10_point(
                eps_in[i], s0_in[i], r_in[i], phi_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_alpha__n10_serial = _JIT(_landau_alpha__n10_loop(range))
_landau_alpha__n10_parallel = _PARALLEL(_landau_alpha__n10_loop(numba.prange))


def landau_alpha__n10(eps, s0, r, phi, *, parallel=False):
    """landau_alpha, n10, compiled: landau coefficient alpha, of the quadratic tilt term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_alpha first.
    """
    shape, flat = _prepare(eps, s0, r, phi)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n10, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_alpha__n10_parallel if parallel else _landau_alpha__n10_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_alpha__n10_phidefault_point(eps, s0, r, root0, deficit0):
    x0 = s0 >= 3.6051058027908494
    # hi + lo = -3.6051058027908491671 (the rounding of hi added back)
    x4 = (s0 - 3.6051058027908494) + 1.8930242548484907e-16
    x6 = deficit0
    return (
        4.8737954434935951
        * r
        * (eps + 1)
        * (
            eps
            - (
                0.27738436947560929 * x4
                if x0
                else -0.55476873895121859
                * x4
                * (x6 - 2)
                / (12.996787849316252 * r + 2 * x6**2 - 6 * x6 + 4)
            )
        )
        * (1 if x0 else root0**2),
    )


def _landau_alpha__n10_phidefault_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_alpha__n10_phidefault_point(
                eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_alpha__n10_phidefault_serial = _JIT(_landau_alpha__n10_phidefault_loop(range))
_landau_alpha__n10_phidefault_parallel = _PARALLEL(_landau_alpha__n10_phidefault_loop(numba.prange))


def landau_alpha__n10_phidefault(eps, s0, r, *, parallel=False):
    """landau_alpha, n10_phidefault, compiled: landau coefficient alpha, of the quadratic tilt
    term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_alpha first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n10, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_alpha__n10_phidefault_parallel if parallel else _landau_alpha__n10_phidefault_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_alpha__n12_point(eps, s0, r, phi, root0, deficit0):
    x0 = s0 >= 3.5863018886722142
    # hi + lo = -3.5863018886722140964 (the rounding of hi added back)
    x4 = (s0 - 3.5863018886722142) + 1.2558248272769879e-16
    x6 = deficit0
    return (
        4.8230854637602087
        * r
        * (eps + 1)
        * (
            eps
            - (
                0.27883876791260265 * x4
                if x0
                else -0.55767753582520529
                * x4
                * (x6 - 2)
                / (12.861561236693889 * r + 2 * x6**2 - 6 * x6 + 4)
            )
        )
        * (1 if x0 else root0**2),
    )


def _landau_alpha__n12_loop(loop):
    def run(eps_in, s0_in, r_in, phi_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_alpha__n12_point(
                eps_in[i], s0_in[i], r_in[i], phi_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_alpha__n12_serial = _JIT(_landau_alpha__n12_loop(range))
_landau_alpha__n12_parallel = _PARALLEL(_landau_alpha__n12_loop(numba.prange))


def landau_alpha__n12(eps, s0, r, phi, *, parallel=False):
    """landau_alpha, n12, compiled: landau coefficient alpha, of the quadratic tilt term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_alpha first.
    """
    shape, flat = _prepare(eps, s0, r, phi)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n12, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_alpha__n12_parallel if parallel else _landau_alpha__n12_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_alpha__n12_phidefault_point(eps, s0, r, root0, deficit0):
    x0 = s0 >= 3.5863018886722142
    # hi + lo = -3.5863018886722140964 (the rounding of hi added back)
    x4 = (s0 - 3.5863018886722142) + 1.2558248272769879e-16
    x6 = deficit0
    return (
        4.8230854637602087
        * r
        * (eps + 1)
        * (
            eps
            - (
                0.27883876791260265 * x4
                if x0
                else -0.55767753582520529
                * x4
                * (x6 - 2)
                / (12.861561236693889 * r + 2 * x6**2 - 6 * x6 + 4)
            )
        )
        * (1 if x0 else root0**2),
    )


def _landau_alpha__n12_phidefault_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_alpha__n12_phidefault_point(
                eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_alpha__n12_phidefault_serial = _JIT(_landau_alpha__n12_phidefault_loop(range))
_landau_alpha__n12_phidefault_parallel = _PARALLEL(_landau_alpha__n12_phidefault_loop(numba.prange))


def landau_alpha__n12_phidefault(eps, s0, r, *, parallel=False):
    """landau_alpha, n12_phidefault, compiled: landau coefficient alpha, of the quadratic tilt
    term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_alpha first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n12, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_alpha__n12_phidefault_parallel if parallel else _landau_alpha__n12_phidefault_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_beta__n3_point(eps, s0, r, phi, root0, deficit0):
    x0 = s0 > 4.559014113909555
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    x4 = (s0 - 4.559014113909555) - 2.6242282493491248e-16
    x6 = 1 if x0 else root0
    x7 = x6 * (eps + 1)
    x8 = deficit0
    x9 = x6 * (
        eps
        - (
            0.2193456688254154 * x4
            if x0
            else -0.43869133765083079
            * x4
            * (x8 - 2)
            / (20.784609690826528 * r + 2 * x8**2 - 6 * x8 + 4)
        )
    )
    return (
        (1 / 128)
        * r
        * x7
        * (
            187.06148721743875 * x7
            + 249.41531628991834 * x9 * np.cos(6 * phi)
            + 1174.3304475316988 * x9
        ),
    )


def _landau_beta__n3_loop(loop):
    def run(eps_in, s0_in, r_in, phi_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_beta__n3_point(
                eps_in[i], s0_in[i], r_in[i], phi_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_beta__n3_serial = _JIT(_landau_beta__n3_loop(range))
_landau_beta__n3_parallel = _PARALLEL(_landau_beta__n3_loop(numba.prange))


def landau_beta__n3(eps, s0, r, phi, *, parallel=False):
    """landau_beta, n3, compiled: landau coefficient beta, of the quartic tilt term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_beta first.
    """
    shape, flat = _prepare(eps, s0, r, phi)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n3, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_beta__n3_parallel if parallel else _landau_beta__n3_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_beta__n3_phidefault_point(eps, s0, r, root0, deficit0):
    x0 = s0 > 4.559014113909555
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    x4 = (s0 - 4.559014113909555) - 2.6242282493491248e-16
    x6 = 1 if x0 else root0
    x7 = x6 * (eps + 1)
    x8 = deficit0
    return (
        (1 / 128)
        * r
        * x7
        * (
            924.9151312417805
            * x6
            * (
                eps
                - (
                    0.2193456688254154 * x4
                    if x0
                    else -0.43869133765083079
                    * x4
                    * (x8 - 2)
                    / (20.784609690826528 * r + 2 * x8**2 - 6 * x8 + 4)
                )
            )
            + 187.06148721743875 * x7
        ),
    )


def _landau_beta__n3_phidefault_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_beta__n3_phidefault_point(
                eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_beta__n3_phidefault_serial = _JIT(_landau_beta__n3_phidefault_loop(range))
_landau_beta__n3_phidefault_parallel = _PARALLEL(_landau_beta__n3_phidefault_loop(numba.prange))


def landau_beta__n3_phidefault(eps, s0, r, *, parallel=False):
    """landau_beta, n3_phidefault, compiled: landau coefficient beta, of the quartic tilt term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_beta first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n3, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_beta__n3_phidefault_parallel if parallel else _landau_beta__n3_phidefault_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_beta__n4_point(eps, s0, r, phi, root0, deficit0):
    x0 = s0 >= 4
    x4 = s0 - 4
    x6 = 1 if x0 else root0
    x7 = x6 * (eps + 1)
    x8 = np.cos(4 * phi)
    x9 = deficit0
    x10 = eps - (
        (1 / 4) * s0 - 1 if x0 else -1 / 2 * x4 * (x9 - 2) / (16 * r + 2 * x9**2 - 6 * x9 + 4)
    )
    return (
        -1
        / 192
        * r
        * x7
        * (
            16 * x10 * x6 * x8
            + 60 * x10 * x6 * np.cos(8 * phi)
            - 1356 * x10 * x6
            - 24 * x7 * x8**2
            - 144 * x7 * x8
            - 216 * x7
        ),
    )


def _landau_beta__n4_loop(loop):
    def run(eps_in, s0_in, r_in, phi_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_beta__n4_point(
                eps_in[i], s0_in[i], r_in[i], phi_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_beta__n4_serial = _JIT(_landau_beta__n4_loop(range))
_landau_beta__n4_parallel = _PARALLEL(_landau_beta__n4_loop(numba.prange))


def landau_beta__n4(eps, s0, r, phi, *, parallel=False):
    """landau_beta, n4, compiled: landau coefficient beta, of the quartic tilt term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_beta first.
    """
    shape, flat = _prepare(eps, s0, r, phi)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n4, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_beta__n4_parallel if parallel else _landau_beta__n4_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_beta__n4_phidefault_point(eps, s0, r, root0, deficit0):
    x0 = s0 >= 4
    x4 = s0 - 4
    x6 = 1 if x0 else root0
    x7 = x6 * (eps + 1)
    x8 = deficit0
    return (
        (1 / 3)
        * r
        * x7
        * (
            20
            * x6
            * (
                eps
                - (
                    (1 / 4) * s0 - 1
                    if x0
                    else -1 / 2 * x4 * (x8 - 2) / (16 * r + 2 * x8**2 - 6 * x8 + 4)
                )
            )
            + 6 * x7
        ),
    )


def _landau_beta__n4_phidefault_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_beta__n4_phidefault_point(
                eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_beta__n4_phidefault_serial = _JIT(_landau_beta__n4_phidefault_loop(range))
_landau_beta__n4_phidefault_parallel = _PARALLEL(_landau_beta__n4_phidefault_loop(numba.prange))


def landau_beta__n4_phidefault(eps, s0, r, *, parallel=False):
    """landau_beta, n4_phidefault, compiled: landau coefficient beta, of the quartic tilt term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_beta first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n4, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_beta__n4_phidefault_parallel if parallel else _landau_beta__n4_phidefault_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_beta__n5_point(eps, s0, r, phi, root0, deficit0):
    x0 = s0 > 3.8119352775338693
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x4 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x6 = 1 if x0 else root0
    x7 = x6 * (eps + 1)
    x8 = deficit0
    return (
        (1 / 128)
        * r
        * x7
        * (
            820.99305664605777
            * x6
            * (
                eps
                - (
                    0.26233393990019416 * x4
                    if x0
                    else -0.52466787980038831
                    * x4
                    * (x8 - 2)
                    / (14.530850560107218 * r + 2 * x8**2 - 6 * x8 + 4)
                )
            )
            + 130.77765504096496 * x7
        ),
    )


def _landau_beta__n5_loop(loop):
    def run(eps_in, s0_in, r_in, phi_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_beta__n5_point(
                eps_in[i], s0_in[i], r_in[i], phi_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_beta__n5_serial = _JIT(_landau_beta__n5_loop(range))
_landau_beta__n5_parallel = _PARALLEL(_landau_beta__n5_loop(numba.prange))


def landau_beta__n5(eps, s0, r, phi, *, parallel=False):
    """landau_beta, n5, compiled: landau coefficient beta, of the quartic tilt term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_beta first.
    """
    shape, flat = _prepare(eps, s0, r, phi)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n5, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_beta__n5_parallel if parallel else _landau_beta__n5_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_beta__n5_phidefault_point(eps, s0, r, root0, deficit0):
    x0 = s0 > 3.8119352775338693
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x4 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x6 = 1 if x0 else root0
    x7 = x6 * (eps + 1)
    x8 = deficit0
    return (
        (1 / 128)
        * r
        * x7
        * (
            820.99305664605777
            * x6
            * (
                eps
                - (
                    0.26233393990019416 * x4
                    if x0
                    else -0.52466787980038831
                    * x4
                    * (x8 - 2)
                    / (14.530850560107218 * r + 2 * x8**2 - 6 * x8 + 4)
                )
            )
            + 130.77765504096496 * x7
        ),
    )


def _landau_beta__n5_phidefault_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_beta__n5_phidefault_point(
                eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_beta__n5_phidefault_serial = _JIT(_landau_beta__n5_phidefault_loop(range))
_landau_beta__n5_phidefault_parallel = _PARALLEL(_landau_beta__n5_phidefault_loop(numba.prange))


def landau_beta__n5_phidefault(eps, s0, r, *, parallel=False):
    """landau_beta, n5_phidefault, compiled: landau coefficient beta, of the quartic tilt term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_beta first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n5, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_beta__n5_phidefault_parallel if parallel else _landau_beta__n5_phidefault_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_beta__n6_point(eps, s0, r, phi, root0, deficit0):
    x0 = s0 > 3.7224194364083982
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x4 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x6 = 1 if x0 else root0
    x7 = x6 * (eps + 1)
    x8 = deficit0
    x9 = x6 * (
        eps
        - (
            0.2686424829558855 * x4
            if x0
            else -0.537284965911771
            * x4
            * (x8 - 2)
            / (13.856406460551018 * r + 2 * x8**2 - 6 * x8 + 4)
        )
    )
    return (
        (1 / 128)
        * r
        * x7
        * (
            124.70765814495917 * x7
            + 166.27687752661222 * x9 * np.cos(6 * phi)
            + 782.88696502113248 * x9
        ),
    )


def _landau_beta__n6_loop(loop):
    def run(eps_in, s0_in, r_in, phi_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_beta__n6_point(
                eps_in[i], s0_in[i], r_in[i], phi_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_beta__n6_serial = _JIT(_landau_beta__n6_loop(range))
_landau_beta__n6_parallel = _PARALLEL(_landau_beta__n6_loop(numba.prange))


def landau_beta__n6(eps, s0, r, phi, *, parallel=False):
    """landau_beta, n6, compiled: landau coefficient beta, of the quartic tilt term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_beta first.
    """
    shape, flat = _prepare(eps, s0, r, phi)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n6, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_beta__n6_parallel if parallel else _landau_beta__n6_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_beta__n6_phidefault_point(eps, s0, r, root0, deficit0):
    x0 = s0 > 3.7224194364083982
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x4 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x6 = 1 if x0 else root0
    x7 = x6 * (eps + 1)
    x8 = deficit0
    return (
        (1 / 128)
        * r
        * x7
        * (
            616.61008749452037
            * x6
            * (
                eps
                - (
                    0.2686424829558855 * x4
                    if x0
                    else -0.537284965911771
                    * x4
                    * (x8 - 2)
                    / (13.856406460551018 * r + 2 * x8**2 - 6 * x8 + 4)
                )
            )
            + 124.70765814495917 * x7
        ),
    )


def _landau_beta__n6_phidefault_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_beta__n6_phidefault_point(
                eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_beta__n6_phidefault_serial = _JIT(_landau_beta__n6_phidefault_loop(range))
_landau_beta__n6_phidefault_parallel = _PARALLEL(_landau_beta__n6_phidefault_loop(numba.prange))


def landau_beta__n6_phidefault(eps, s0, r, *, parallel=False):
    """landau_beta, n6_phidefault, compiled: landau coefficient beta, of the quartic tilt term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_beta first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n6, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_beta__n6_phidefault_parallel if parallel else _landau_beta__n6_phidefault_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_beta__n7_point(eps, s0, r, phi, root0, deficit0):
    x0 = s0 >= 3.6720688074450352
    # hi + lo = -3.6720688074450350693 (the rounding of hi added back)
    x4 = (s0 - 3.6720688074450352) + 9.6356182788849407e-17
    x6 = 1 if x0 else root0
    x7 = x6 * (eps + 1)
    x8 = deficit0
    return (
        (1 / 128)
        * r
        * x7
        * (
            761.85104695351026
            * x6
            * (
                eps
                - (
                    0.27232605172662422 * x4
                    if x0
                    else -0.54465210345324844
                    * x4
                    * (x8 - 2)
                    / (13.484089326610802 * r + 2 * x8**2 - 6 * x8 + 4)
                )
            )
            + 121.35680393949721 * x7
        ),
    )


def _landau_beta__n7_loop(loop):
    def run(eps_in, s0_in, r_in, phi_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_beta__n7_point(
                eps_in[i], s0_in[i], r_in[i], phi_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_beta__n7_serial = _JIT(_landau_beta__n7_loop(range))
_landau_beta__n7_parallel = _PARALLEL(_landau_beta__n7_loop(numba.prange))


def landau_beta__n7(eps, s0, r, phi, *, parallel=False):
    """landau_beta, n7, compiled: landau coefficient beta, of the quartic tilt term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_beta first.
    """
    shape, flat = _prepare(eps, s0, r, phi)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n7, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_beta__n7_parallel if parallel else _landau_beta__n7_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_beta__n7_phidefault_point(eps, s0, r, root0, deficit0):
    x0 = s0 >= 3.6720688074450352
    # hi + lo = -3.6720688074450350693 (the rounding of hi added back)
    x4 = (s0 - 3.6720688074450352) + 9.6356182788849407e-17
    x6 = 1 if x0 else root0
    x7 = x6 * (eps + 1)
    x8 = deficit0
    return (
        (1 / 128)
        * r
        * x7
        * (
            761.85104695351026
            * x6
            * (
                eps
                - (
                    0.27232605172662422 * x4
                    if x0
                    else -0.54465210345324844
                    * x4
                    * (x8 - 2)
                    / (13.484089326610802 * r + 2 * x8**2 - 6 * x8 + 4)
                )
            )
            + 121.35680393949721 * x7
        ),
    )


def _landau_beta__n7_phidefault_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_beta__n7_phidefault_point(
                eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_beta__n7_phidefault_serial = _JIT(_landau_beta__n7_phidefault_loop(range))
_landau_beta__n7_phidefault_parallel = _PARALLEL(_landau_beta__n7_phidefault_loop(numba.prange))


def landau_beta__n7_phidefault(eps, s0, r, *, parallel=False):
    """landau_beta, n7_phidefault, compiled: landau coefficient beta, of the quartic tilt term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_beta first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n7, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_beta__n7_phidefault_parallel if parallel else _landau_beta__n7_phidefault_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_beta__n8_point(eps, s0, r, phi, root0, deficit0):
    x0 = s0 > 3.6407188844978187
    # hi + lo = -3.6407188844978187304 (the rounding of hi added back)
    x4 = (s0 - 3.6407188844978187) - 6.6731278765260039e-17
    x6 = 1 if x0 else root0
    x7 = x6 * (eps + 1)
    x8 = deficit0
    x9 = eps - (
        0.27467102836695251 * x4
        if x0
        else -0.54934205673390502
        * x4
        * (x8 - 2)
        / (13.254833995939041 * r + 2 * x8**2 - 6 * x8 + 4)
    )
    return (
        -1
        / 64
        * r
        * x7
        * (
            16.5685424949238 * x6 * x9 * np.cos(8 * phi)
            - 374.4490603852779 * x6 * x9
            - 59.64675298172569 * x7
        ),
    )


def _landau_beta__n8_loop(loop):
    def run(eps_in, s0_in, r_in, phi_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_beta__n8_point(
                eps_in[i], s0_in[i], r_in[i], phi_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_beta__n8_serial = _JIT(_landau_beta__n8_loop(range))
_landau_beta__n8_parallel = _PARALLEL(_landau_beta__n8_loop(numba.prange))


def landau_beta__n8(eps, s0, r, phi, *, parallel=False):
    """landau_beta, n8, compiled: landau coefficient beta, of the quartic tilt term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_beta first.
    """
    shape, flat = _prepare(eps, s0, r, phi)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n8, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_beta__n8_parallel if parallel else _landau_beta__n8_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_beta__n8_phidefault_point(eps, s0, r, root0, deficit0):
    x0 = s0 > 3.6407188844978187
    # hi + lo = -3.6407188844978187304 (the rounding of hi added back)
    x4 = (s0 - 3.6407188844978187) - 6.6731278765260039e-17
    x6 = 1 if x0 else root0
    x7 = x6 * (eps + 1)
    x8 = deficit0
    return (
        (9 / 16)
        * r
        * x7
        * (
            9.9411254969542817
            * x6
            * (
                eps
                - (
                    0.27467102836695251 * x4
                    if x0
                    else -0.54934205673390502
                    * x4
                    * (x8 - 2)
                    / (13.254833995939041 * r + 2 * x8**2 - 6 * x8 + 4)
                )
            )
            + 1.6568542494923801 * x7
        ),
    )


def _landau_beta__n8_phidefault_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_beta__n8_phidefault_point(
                eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_beta__n8_phidefault_serial = _JIT(_landau_beta__n8_phidefault_loop(range))
_landau_beta__n8_phidefault_parallel = _PARALLEL(_landau_beta__n8_phidefault_loop(numba.prange))


def landau_beta__n8_phidefault(eps, s0, r, *, parallel=False):
    """landau_beta, n8_phidefault, compiled: landau coefficient beta, of the quartic tilt term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_beta first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n8, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_beta__n8_phidefault_parallel if parallel else _landau_beta__n8_phidefault_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_beta__n10_point(eps, s0, r, phi, root0, deficit0):
    x0 = s0 >= 3.6051058027908494
    # hi + lo = -3.6051058027908491671 (the rounding of hi added back)
    x4 = (s0 - 3.6051058027908494) + 1.8930242548484907e-16
    x6 = 1 if x0 else root0
    x7 = x6 * (eps + 1)
    x8 = deficit0
    return (
        (1 / 128)
        * r
        * x7
        * (
            734.31851348636826
            * x6
            * (
                eps
                - (
                    0.27738436947560929 * x4
                    if x0
                    else -0.55476873895121859
                    * x4
                    * (x8 - 2)
                    / (12.996787849316252 * r + 2 * x8**2 - 6 * x8 + 4)
                )
            )
            + 116.97109064384628 * x7
        ),
    )


def _landau_beta__n10_loop(loop):
    def run(eps_in, s0_in, r_in, phi_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_beta__n10_point(
                eps_in[i], s0_in[i], r_in[i], phi_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_beta__n10_serial = _JIT(_landau_beta__n10_loop(range))
_landau_beta__n10_parallel = _PARALLEL(_landau_beta__n10_loop(numba.prange))


def landau_beta__n10(eps, s0, r, phi, *, parallel=False):
    """landau_beta, n10, compiled: landau coefficient beta, of the quartic tilt term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_beta first.
    """
    shape, flat = _prepare(eps, s0, r, phi)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n10, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_beta__n10_parallel if parallel else _landau_beta__n10_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_beta__n10_phidefault_point(eps, s0, r, root0, deficit0):
    x0 = s0 >= 3.6051058027908494
    # hi + lo = -3.6051058027908491671 (the rounding of hi added back)
    x4 = (s0 - 3.6051058027908494) + 1.8930242548484907e-16
    x6 = 1 if x0 else root0
    x7 = x6 * (eps + 1)
    x8 = deficit0
    return (
        (1 / 128)
        * r
        * x7
        * (
            734.31851348636826
            * x6
            * (
                eps
                - (
                    0.27738436947560929 * x4
                    if x0
                    else -0.55476873895121859
                    * x4
                    * (x8 - 2)
                    / (12.996787849316252 * r + 2 * x8**2 - 6 * x8 + 4)
                )
            )
            + 116.97109064384628 * x7
        ),
    )


def _landau_beta__n10_phidefault_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_beta__n10_phidefault_point(
                eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_beta__n10_phidefault_serial = _JIT(_landau_beta__n10_phidefault_loop(range))
_landau_beta__n10_phidefault_parallel = _PARALLEL(_landau_beta__n10_phidefault_loop(numba.prange))


def landau_beta__n10_phidefault(eps, s0, r, *, parallel=False):
    """landau_beta, n10_phidefault, compiled: landau coefficient beta, of the quartic tilt
    term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_beta first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n10, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_beta__n10_phidefault_parallel if parallel else _landau_beta__n10_phidefault_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_beta__n12_point(eps, s0, r, phi, root0, deficit0):
    x0 = s0 >= 3.5863018886722142
    # hi + lo = -3.5863018886722140964 (the rounding of hi added back)
    x4 = (s0 - 3.5863018886722142) + 1.2558248272769879e-16
    x6 = 1 if x0 else root0
    x7 = x6 * (eps + 1)
    x8 = deficit0
    return (
        (1 / 64)
        * r
        * x7
        * (
            363.33910493660238
            * x6
            * (
                eps
                - (
                    0.27883876791260265 * x4
                    if x0
                    else -0.55767753582520529
                    * x4
                    * (x8 - 2)
                    / (12.861561236693889 * r + 2 * x8**2 - 6 * x8 + 4)
                )
            )
            + 57.877025565122501 * x7
        ),
    )


def _landau_beta__n12_loop(loop):
    def run(eps_in, s0_in, r_in, phi_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_beta__n12_point(
                eps_in[i], s0_in[i], r_in[i], phi_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_beta__n12_serial = _JIT(_landau_beta__n12_loop(range))
_landau_beta__n12_parallel = _PARALLEL(_landau_beta__n12_loop(numba.prange))


def landau_beta__n12(eps, s0, r, phi, *, parallel=False):
    """landau_beta, n12, compiled: landau coefficient beta, of the quartic tilt term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_beta first.
    """
    shape, flat = _prepare(eps, s0, r, phi)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n12, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_beta__n12_parallel if parallel else _landau_beta__n12_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _landau_beta__n12_phidefault_point(eps, s0, r, root0, deficit0):
    x0 = s0 >= 3.5863018886722142
    # hi + lo = -3.5863018886722140964 (the rounding of hi added back)
    x4 = (s0 - 3.5863018886722142) + 1.2558248272769879e-16
    x6 = 1 if x0 else root0
    x7 = x6 * (eps + 1)
    x8 = deficit0
    return (
        (1 / 64)
        * r
        * x7
        * (
            363.33910493660238
            * x6
            * (
                eps
                - (
                    0.27883876791260265 * x4
                    if x0
                    else -0.55767753582520529
                    * x4
                    * (x8 - 2)
                    / (12.861561236693889 * r + 2 * x8**2 - 6 * x8 + 4)
                )
            )
            + 57.877025565122501 * x7
        ),
    )


def _landau_beta__n12_phidefault_loop(loop):
    def run(eps_in, s0_in, r_in, root0_in, deficit0_in, out0):
        for i in loop(eps_in.shape[0]):
            res = _landau_beta__n12_phidefault_point(
                eps_in[i], s0_in[i], r_in[i], root0_in[i], deficit0_in[i]
            )
            out0[i] = res[0]

    return run


_landau_beta__n12_phidefault_serial = _JIT(_landau_beta__n12_phidefault_loop(range))
_landau_beta__n12_phidefault_parallel = _PARALLEL(_landau_beta__n12_phidefault_loop(numba.prange))


def landau_beta__n12_phidefault(eps, s0, r, *, parallel=False):
    """landau_beta, n12_phidefault, compiled: landau coefficient beta, of the quartic tilt
    term.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.landau_beta first.
    """
    shape, flat = _prepare(eps, s0, r)
    root0, deficit0 = _by_blocks(_positive_cubic_root__n12, flat[1], flat[2])
    outs = [np.empty(flat[0].shape) for _ in range(1)]
    (_landau_beta__n12_phidefault_parallel if parallel else _landau_beta__n12_phidefault_serial)(
        *flat, root0, deficit0, *outs
    )
    outs = _results(shape, outs)
    return outs[0]


@_JIT
def _perimeter_with_derivatives__n3_point(eps, theta, ell, phi):
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = math.sqrt((x5) * (x5) + (x2) * (x2))
    x7 = 0.8660254037844386 * x1
    x8 = (1 / 2) * x2
    x9 = x7 + x8
    x10 = 0.8660254037844386 * x2
    x11 = (1 / 2) * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = math.sqrt((x9) * (x9) + (x13) * (x13))
    x15 = -x7 + x8
    x16 = -x15
    x17 = x16 * x3
    x18 = x10 + x11
    x19 = -x17 + x18
    x20 = math.sqrt((x15) * (x15) + (x19) * (x19))
    x21 = 1.5196713713031851 * ell
    x22 = x21 * (x14 + x20 + x6)
    x23 = x0 * x21
    x24 = x3**2
    x25 = x24 + 1
    x26 = x2**2
    x27 = x26 + x5**2
    x28 = x16**2
    x29 = x20 + 1
    x30 = x19**2 + x28
    x31 = x9**2
    x32 = x13**2 + x31
    x33 = -x10 + x11
    x34 = x25 * (
        x26 * (-2 * x1**2 - x1 * x4 + x6 + 1) / (np.sqrt(x27) * (x6 + 1))
        + x28 * (x17 * x18 - 2 * x18**2 + x29) / (x29 * np.sqrt(x30))
        + x31 * (-x12 * x33 + x14 - 2 * x33**2 + 1) / (np.sqrt(x32) * (x14 + 1))
    )
    x35 = x3 * x34
    return (
        x0 * x22,
        x22,
        x23 * x35,
        x23
        * (
            2 * x24 * x34
            + x25**2
            * (
                x16**4 / (np.sqrt(x30) * (x30))
                + x2**4 / (np.sqrt(x27) * (x27))
                + x9**4 / (np.sqrt(x32) * (x32))
            )
        ),
        x21 * x35,
    )


def _perimeter_with_derivatives__n3_loop(loop):
    def run(eps_in, theta_in, ell_in, phi_in, out0, out1, out2, out3, out4):
        for i in loop(eps_in.shape[0]):
            res = _perimeter_with_derivatives__n3_point(
                eps_in[i], theta_in[i], ell_in[i], phi_in[i]
            )
            out0[i] = res[0]
            out1[i] = res[1]
            out2[i] = res[2]
            out3[i] = res[3]
            out4[i] = res[4]

    return run


_perimeter_with_derivatives__n3_serial = _JIT(_perimeter_with_derivatives__n3_loop(range))
_perimeter_with_derivatives__n3_parallel = _PARALLEL(
    _perimeter_with_derivatives__n3_loop(numba.prange)
)


def perimeter_with_derivatives__n3(eps, theta, ell, phi, *, parallel=False):
    """perimeter_with_derivatives, n3, compiled: perimeter and its derivatives in strain and
    tilt, in one call.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.perimeter_with_derivatives first.
    """
    shape, flat = _prepare(eps, theta, ell, phi)
    outs = [np.empty(flat[0].shape) for _ in range(5)]
    (
        _perimeter_with_derivatives__n3_parallel
        if parallel
        else _perimeter_with_derivatives__n3_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return tuple(outs)


@_JIT
def _perimeter_with_derivatives__n3_phidefault_point(eps, theta, ell):
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = 1.5196713713031851 * ell
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    x3 = x2 * (
        math.sqrt((1) * (1) + (x1) * (x1))
        + (1 / 2)
        * math.sqrt(
            (1) * (1)
            + ((x1 - 1.7320508075688772) - 1.0035084221806903e-16)
            * ((x1 - 1.7320508075688772) - 1.0035084221806903e-16)
        )
        + (1 / 2)
        * math.sqrt(
            (1) * (1)
            + ((x1 + 1.7320508075688772) + 1.0035084221806903e-16)
            * ((x1 + 1.7320508075688772) + 1.0035084221806903e-16)
        )
    )
    x4 = x0 * x2
    x5 = x1**2
    x6 = x5 + 1
    x7 = (1 / 2) * x1
    # hi + lo = -0.86602540378443864676 (the rounding of hi added back)
    x8 = (x7 - 0.8660254037844386) - 5.0175421109034514e-17
    x9 = x8**2 + 1 / 4
    x10 = math.sqrt((1 / 2) * (1 / 2) + (x8) * (x8))
    x11 = 0.10825317547305482 * x1
    # hi + lo = 0.86602540378443864676 (the rounding of hi added back)
    x12 = (x7 + 0.8660254037844386) + 5.0175421109034514e-17
    x13 = x12**2 + 1 / 4
    x14 = math.sqrt((1 / 2) * (1 / 2) + (x12) * (x12))
    x15 = x6 * (
        ((1 / 4) * x10 + x11 - 1 / 8) / (np.sqrt(x9) * (x10 + 1))
        + 1 / np.sqrt(x6)
        + (-x11 + (1 / 4) * x14 - 1 / 8) / (np.sqrt(x13) * (x14 + 1))
    )
    x16 = x1 * x15
    return (
        x0 * x3,
        x3,
        x16 * x4,
        x4
        * (
            2 * x15 * x5
            + x6**2
            * ((1 / 16) / (np.sqrt(x9) * (x9)) + x6 ** (-3 / 2) + (1 / 16) / (np.sqrt(x13) * (x13)))
        ),
        x16 * x2,
    )


def _perimeter_with_derivatives__n3_phidefault_loop(loop):
    def run(eps_in, theta_in, ell_in, out0, out1, out2, out3, out4):
        for i in loop(eps_in.shape[0]):
            res = _perimeter_with_derivatives__n3_phidefault_point(
                eps_in[i], theta_in[i], ell_in[i]
            )
            out0[i] = res[0]
            out1[i] = res[1]
            out2[i] = res[2]
            out3[i] = res[3]
            out4[i] = res[4]

    return run


_perimeter_with_derivatives__n3_phidefault_serial = _JIT(
    _perimeter_with_derivatives__n3_phidefault_loop(range)
)
_perimeter_with_derivatives__n3_phidefault_parallel = _PARALLEL(
    _perimeter_with_derivatives__n3_phidefault_loop(numba.prange)
)


def perimeter_with_derivatives__n3_phidefault(eps, theta, ell, *, parallel=False):
    """perimeter_with_derivatives, n3_phidefault, compiled: perimeter and its derivatives in
    strain and tilt, in one call.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.perimeter_with_derivatives first.
    """
    shape, flat = _prepare(eps, theta, ell)
    outs = [np.empty(flat[0].shape) for _ in range(5)]
    (
        _perimeter_with_derivatives__n3_phidefault_parallel
        if parallel
        else _perimeter_with_derivatives__n3_phidefault_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return tuple(outs)


@_JIT
def _perimeter_with_derivatives__n4_point(eps, theta, ell, phi):
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = math.sqrt((x5) * (x5) + (x2) * (x2))
    x7 = -x1 * x3 + x2
    x8 = math.sqrt((x7) * (x7) + (x1) * (x1))
    x9 = ell * (2 * x6 + 2 * x8)
    x10 = ell * x0
    x11 = x3**2
    x12 = x11 + 1
    x13 = x2**2
    x14 = x13 + x5**2
    x15 = x1**2
    x16 = x1 * x4
    x17 = x13 * (-2 * x15 - x16 + x6 + 1) / (x6 + 1)
    x18 = x15 + x7**2
    x19 = x8 + 1
    x20 = x15 * (-2 * x13 + x16 + x19) / x19
    x21 = x13 + x5**2
    x22 = x15 + x7**2
    x23 = x12 * (x17 / np.sqrt(x21) + x20 / np.sqrt(x22) + x20 / np.sqrt(x18) + x17 / np.sqrt(x14))
    x24 = x23 * x3
    x25 = x2**4
    x26 = x1**4
    return (
        x0 * x9,
        x9,
        x10 * x24,
        x10
        * (
            2 * x11 * x23
            + x12**2
            * (
                x26 / (np.sqrt(x22) * (x22))
                + x25 / (np.sqrt(x21) * (x21))
                + x26 / (np.sqrt(x18) * (x18))
                + x25 / (np.sqrt(x14) * (x14))
            )
        ),
        ell * x24,
    )


def _perimeter_with_derivatives__n4_loop(loop):
    def run(eps_in, theta_in, ell_in, phi_in, out0, out1, out2, out3, out4):
        for i in loop(eps_in.shape[0]):
            res = _perimeter_with_derivatives__n4_point(
                eps_in[i], theta_in[i], ell_in[i], phi_in[i]
            )
            out0[i] = res[0]
            out1[i] = res[1]
            out2[i] = res[2]
            out3[i] = res[3]
            out4[i] = res[4]

    return run


_perimeter_with_derivatives__n4_serial = _JIT(_perimeter_with_derivatives__n4_loop(range))
_perimeter_with_derivatives__n4_parallel = _PARALLEL(
    _perimeter_with_derivatives__n4_loop(numba.prange)
)


def perimeter_with_derivatives__n4(eps, theta, ell, phi, *, parallel=False):
    """perimeter_with_derivatives, n4, compiled: perimeter and its derivatives in strain and
    tilt, in one call.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.perimeter_with_derivatives first.
    """
    shape, flat = _prepare(eps, theta, ell, phi)
    outs = [np.empty(flat[0].shape) for _ in range(5)]
    (
        _perimeter_with_derivatives__n4_parallel
        if parallel
        else _perimeter_with_derivatives__n4_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return tuple(outs)


@_JIT
def _perimeter_with_derivatives__n4_phidefault_point(eps, theta, ell):
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = math.sqrt((1) * (1) + (x1) * (x1))
    x3 = 2 * x2
    x4 = ell * (x3 + 2)
    x5 = ell * x0
    x6 = x1 * x3
    return x0 * x4, x4, x5 * x6, x5 * (4 * x1**2 * x2 + x3), ell * x6


def _perimeter_with_derivatives__n4_phidefault_loop(loop):
    def run(eps_in, theta_in, ell_in, out0, out1, out2, out3, out4):
        for i in loop(eps_in.shape[0]):
            res = _perimeter_with_derivatives__n4_phidefault_point(
                eps_in[i], theta_in[i], ell_in[i]
            )
            out0[i] = res[0]
            out1[i] = res[1]
            out2[i] = res[2]
            out3[i] = res[3]
            out4[i] = res[4]

    return run


_perimeter_with_derivatives__n4_phidefault_serial = _JIT(
    _perimeter_with_derivatives__n4_phidefault_loop(range)
)
_perimeter_with_derivatives__n4_phidefault_parallel = _PARALLEL(
    _perimeter_with_derivatives__n4_phidefault_loop(numba.prange)
)


def perimeter_with_derivatives__n4_phidefault(eps, theta, ell, *, parallel=False):
    """perimeter_with_derivatives, n4_phidefault, compiled: perimeter and its derivatives in
    strain and tilt, in one call.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.perimeter_with_derivatives first.
    """
    shape, flat = _prepare(eps, theta, ell)
    outs = [np.empty(flat[0].shape) for _ in range(5)]
    (
        _perimeter_with_derivatives__n4_phidefault_parallel
        if parallel
        else _perimeter_with_derivatives__n4_phidefault_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return tuple(outs)


@_JIT
def _perimeter_with_derivatives__n5_point(eps, theta, ell, phi):
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = math.sqrt((x5) * (x5) + (x2) * (x2))
    x7 = 0.30901699437494745 * x2
    x8 = 0.95105651629515353 * x1
    x9 = x7 + x8
    x10 = 0.95105651629515353 * x2
    x11 = 0.30901699437494745 * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = math.sqrt((x9) * (x9) + (x13) * (x13))
    x15 = 0.80901699437494745 * x2
    x16 = 0.58778525229247314 * x1
    x17 = x15 + x16
    x18 = 0.58778525229247314 * x2
    x19 = 0.80901699437494745 * x1
    x20 = x17 * x3
    x21 = -x18 + x19 + x20
    x22 = math.sqrt((x17) * (x17) + (x21) * (x21))
    x23 = x7 - x8
    x24 = -x23
    x25 = x24 * x3
    x26 = x10 + x11
    x27 = -x25 + x26
    x28 = math.sqrt((x23) * (x23) + (x27) * (x27))
    x29 = x15 - x16
    x30 = -x29
    x31 = x3 * x30
    x32 = x18 + x19
    x33 = -x31 + x32
    x34 = math.sqrt((x29) * (x29) + (x33) * (x33))
    x35 = 0.76238705550677388 * ell
    x36 = x35 * (x14 + x22 + x28 + x34 + x6)
    x37 = x0 * x35
    x38 = x3**2
    x39 = x38 + 1
    x40 = x2**2
    x41 = x40 + x5**2
    x42 = x9**2
    x43 = x13**2 + x42
    x44 = 0.30901699437494745 * x1 - x10
    x45 = x30**2
    x46 = x34 + 1
    x47 = x33**2 + x45
    x48 = x17**2
    x49 = x21**2 + x48
    x50 = -x18 + x19
    x51 = x24**2
    x52 = x28 + 1
    x53 = x27**2 + x51
    x54 = x39 * (
        x40 * (-2 * x1**2 - x1 * x4 + x6 + 1) / (np.sqrt(x41) * (x6 + 1))
        + x42 * (-x12 * x44 + x14 - 2 * x44**2 + 1) / (np.sqrt(x43) * (x14 + 1))
        + x45 * (x31 * x32 - 2 * x32**2 + x46) / (x46 * np.sqrt(x47))
        + x48 * (-x20 * x50 + x22 - 2 * x50**2 + 1) / (np.sqrt(x49) * (x22 + 1))
        + x51 * (x25 * x26 - 2 * x26**2 + x52) / (x52 * np.sqrt(x53))
    )
    x55 = x3 * x54
    return (
        x0 * x36,
        x36,
        x37 * x55,
        x37
        * (
            2 * x38 * x54
            + x39**2
            * (
                x17**4 / (np.sqrt(x49) * (x49))
                + x2**4 / (np.sqrt(x41) * (x41))
                + x24**4 / (np.sqrt(x53) * (x53))
                + x30**4 / (np.sqrt(x47) * (x47))
                + x9**4 / (np.sqrt(x43) * (x43))
            )
        ),
        x35 * x55,
    )


def _perimeter_with_derivatives__n5_loop(loop):
    def run(eps_in, theta_in, ell_in, phi_in, out0, out1, out2, out3, out4):
        for i in loop(eps_in.shape[0]):
            res = _perimeter_with_derivatives__n5_point(
                eps_in[i], theta_in[i], ell_in[i], phi_in[i]
            )
            out0[i] = res[0]
            out1[i] = res[1]
            out2[i] = res[2]
            out3[i] = res[3]
            out4[i] = res[4]

    return run


_perimeter_with_derivatives__n5_serial = _JIT(_perimeter_with_derivatives__n5_loop(range))
_perimeter_with_derivatives__n5_parallel = _PARALLEL(
    _perimeter_with_derivatives__n5_loop(numba.prange)
)


def perimeter_with_derivatives__n5(eps, theta, ell, phi, *, parallel=False):
    """perimeter_with_derivatives, n5, compiled: perimeter and its derivatives in strain and
    tilt, in one call.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.perimeter_with_derivatives first.
    """
    shape, flat = _prepare(eps, theta, ell, phi)
    outs = [np.empty(flat[0].shape) for _ in range(5)]
    (
        _perimeter_with_derivatives__n5_parallel
        if parallel
        else _perimeter_with_derivatives__n5_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return tuple(outs)


@_JIT
def _perimeter_with_derivatives__n5_phidefault_point(eps, theta, ell):
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = 0.76238705550677388 * ell
    # hi + lo = -3.0776835371752534026 (the rounding of hi added back)
    # hi + lo = -0.72654252800536088590 (the rounding of hi added back)
    # hi + lo = 0.72654252800536088590 (the rounding of hi added back)
    # hi + lo = 3.0776835371752534026 (the rounding of hi added back)
    x3 = x2 * (
        math.sqrt((1) * (1) + (x1) * (x1))
        + 0.30901699437494745
        * math.sqrt(
            (1) * (1)
            + ((x1 - 3.0776835371752536) + 1.5604510480123677e-16)
            * ((x1 - 3.0776835371752536) + 1.5604510480123677e-16)
        )
        + 0.80901699437494745
        * math.sqrt(
            (1) * (1)
            + ((x1 - 0.7265425280053609) + 1.3283798985961028e-17)
            * ((x1 - 0.7265425280053609) + 1.3283798985961028e-17)
        )
        + 0.80901699437494745
        * math.sqrt(
            (1) * (1)
            + ((x1 + 0.7265425280053609) - 1.3283798985961028e-17)
            * ((x1 + 0.7265425280053609) - 1.3283798985961028e-17)
        )
        + 0.30901699437494745
        * math.sqrt(
            (1) * (1)
            + ((x1 + 3.0776835371752536) - 1.5604510480123677e-16)
            * ((x1 + 3.0776835371752536) - 1.5604510480123677e-16)
        )
    )
    x4 = x0 * x2
    x5 = x1**2
    x6 = x5 + 1
    x7 = 0.80901699437494745 * x1
    # hi + lo = -0.58778525229247312917 (the rounding of hi added back)
    x8 = (x7 - 0.58778525229247314) + 7.9347508381900201e-18
    # hi + lo = 0.65450849718747371205 (the rounding of hi added back)
    x9 = (x8**2 + 0.65450849718747373) - 1.3580288009206265e-17
    x10 = math.sqrt((0.80901699437494745) * (0.80901699437494745) + (x8) * (x8))
    x11 = 0.47552825814757677 * x1
    # hi + lo = 0.58778525229247312917 (the rounding of hi added back)
    x12 = (x7 + 0.58778525229247314) - 7.9347508381900201e-18
    # hi + lo = 0.65450849718747371205 (the rounding of hi added back)
    x13 = (x12**2 + 0.65450849718747373) - 1.3580288009206265e-17
    x14 = math.sqrt((0.80901699437494745) * (0.80901699437494745) + (x12) * (x12))
    x15 = 0.30901699437494745 * x1
    # hi + lo = -0.95105651629515357212 (the rounding of hi added back)
    x16 = (x15 - 0.95105651629515353) - 4.0934500900087295e-17
    # hi + lo = 0.095491502812526287949 (the rounding of hi added back)
    x17 = (x16**2 + 0.095491502812526288) - 2.9749979860819206e-19
    x18 = math.sqrt((0.30901699437494745) * (0.30901699437494745) + (x16) * (x16))
    x19 = 0.29389262614623657 * x1
    # hi + lo = 0.95105651629515357212 (the rounding of hi added back)
    x20 = (x15 + 0.95105651629515353) + 4.0934500900087295e-17
    # hi + lo = 0.095491502812526287949 (the rounding of hi added back)
    x21 = (x20**2 + 0.095491502812526288) - 2.9749979860819206e-19
    x22 = math.sqrt((0.30901699437494745) * (0.30901699437494745) + (x20) * (x20))
    # hi + lo = 0.30901699437494742410 (the rounding of hi added back)
    # hi + lo = -0.80901699437494742410 (the rounding of hi added back)
    x23 = x6 * (
        0.65450849718747373
        * ((x10 + x11 + 0.30901699437494745) - 2.7160576018412531e-17)
        / (np.sqrt(x9) * (x10 + 1))
        + 1 / np.sqrt(x6)
        + 0.095491502812526288
        * ((-x19 + x22 - 0.80901699437494745) + 2.7160576018412531e-17)
        / (np.sqrt(x21) * (x22 + 1))
        + 0.095491502812526288
        * ((x18 + x19 - 0.80901699437494745) + 2.7160576018412531e-17)
        / (np.sqrt(x17) * (x18 + 1))
        + 0.65450849718747373
        * ((-x11 + x14 + 0.30901699437494745) - 2.7160576018412531e-17)
        / (np.sqrt(x13) * (x14 + 1))
    )
    x24 = x1 * x23
    return (
        x0 * x3,
        x3,
        x24 * x4,
        x4
        * (
            2 * x23 * x5
            + x6**2
            * (
                0.42838137289060529 / (np.sqrt(x9) * (x9))
                + x6 ** (-3 / 2)
                + 0.0091186271093947162 / (np.sqrt(x21) * (x21))
                + 0.0091186271093947162 / (np.sqrt(x17) * (x17))
                + 0.42838137289060529 / (np.sqrt(x13) * (x13))
            )
        ),
        x2 * x24,
    )


def _perimeter_with_derivatives__n5_phidefault_loop(loop):
    def run(eps_in, theta_in, ell_in, out0, out1, out2, out3, out4):
        for i in loop(eps_in.shape[0]):
            res = _perimeter_with_derivatives__n5_phidefault_point(
                eps_in[i], theta_in[i], ell_in[i]
            )
            out0[i] = res[0]
            out1[i] = res[1]
            out2[i] = res[2]
            out3[i] = res[3]
            out4[i] = res[4]

    return run


_perimeter_with_derivatives__n5_phidefault_serial = _JIT(
    _perimeter_with_derivatives__n5_phidefault_loop(range)
)
_perimeter_with_derivatives__n5_phidefault_parallel = _PARALLEL(
    _perimeter_with_derivatives__n5_phidefault_loop(numba.prange)
)


def perimeter_with_derivatives__n5_phidefault(eps, theta, ell, *, parallel=False):
    """perimeter_with_derivatives, n5_phidefault, compiled: perimeter and its derivatives in
    strain and tilt, in one call.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.perimeter_with_derivatives first.
    """
    shape, flat = _prepare(eps, theta, ell)
    outs = [np.empty(flat[0].shape) for _ in range(5)]
    (
        _perimeter_with_derivatives__n5_phidefault_parallel
        if parallel
        else _perimeter_with_derivatives__n5_phidefault_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return tuple(outs)


@_JIT
def _perimeter_with_derivatives__n6_point(eps, theta, ell, phi):
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = math.sqrt((x5) * (x5) + (x2) * (x2))
    x7 = 0.8660254037844386 * x1
    x8 = (1 / 2) * x2
    x9 = x7 + x8
    x10 = 0.8660254037844386 * x2
    x11 = (1 / 2) * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = math.sqrt((x9) * (x9) + (x13) * (x13))
    x15 = -x7 + x8
    x16 = -x15
    x17 = x16 * x3
    x18 = x10 + x11
    x19 = -x17 + x18
    x20 = math.sqrt((x15) * (x15) + (x19) * (x19))
    x21 = 0.62040323940139974 * ell
    x22 = x21 * (2 * x14 + 2 * x20 + 2 * x6)
    x23 = x0 * x21
    x24 = x3**2
    x25 = x24 + 1
    x26 = x2**2
    x27 = x26 + x5**2
    x28 = x26 * (-2 * x1**2 - x1 * x4 + x6 + 1) / (x6 + 1)
    x29 = x26 + x5**2
    x30 = x9**2
    x31 = x13**2 + x30
    x32 = -x10 + x11
    x33 = x30 * (-x12 * x32 + x14 - 2 * x32**2 + 1) / (x14 + 1)
    x34 = x16**2
    x35 = x19**2 + x34
    x36 = x20 + 1
    x37 = x34 * (x17 * x18 - 2 * x18**2 + x36) / x36
    x38 = x13**2 + x30
    x39 = x19**2 + x34
    x40 = x25 * (
        x28 / np.sqrt(x29)
        + x33 / np.sqrt(x38)
        + x37 / np.sqrt(x39)
        + x37 / np.sqrt(x35)
        + x33 / np.sqrt(x31)
        + x28 / np.sqrt(x27)
    )
    x41 = x3 * x40
    x42 = x2**4
    x43 = x16**4
    x44 = x9**4
    return (
        x0 * x22,
        x22,
        x23 * x41,
        x23
        * (
            2 * x24 * x40
            + x25**2
            * (
                x43 / (np.sqrt(x39) * (x39))
                + x44 / (np.sqrt(x38) * (x38))
                + x43 / (np.sqrt(x35) * (x35))
                + x44 / (np.sqrt(x31) * (x31))
                + x42 / (np.sqrt(x29) * (x29))
                + x42 / (np.sqrt(x27) * (x27))
            )
        ),
        x21 * x41,
    )


def _perimeter_with_derivatives__n6_loop(loop):
    def run(eps_in, theta_in, ell_in, phi_in, out0, out1, out2, out3, out4):
        for i in loop(eps_in.shape[0]):
            res = _perimeter_with_derivatives__n6_point(
                eps_in[i], theta_in[i], ell_in[i], phi_in[i]
            )
            out0[i] = res[0]
            out1[i] = res[1]
            out2[i] = res[2]
            out3[i] = res[3]
            out4[i] = res[4]

    return run


_perimeter_with_derivatives__n6_serial = _JIT(_perimeter_with_derivatives__n6_loop(range))
_perimeter_with_derivatives__n6_parallel = _PARALLEL(
    _perimeter_with_derivatives__n6_loop(numba.prange)
)


def perimeter_with_derivatives__n6(eps, theta, ell, phi, *, parallel=False):
    """perimeter_with_derivatives, n6, compiled: perimeter and its derivatives in strain and
    tilt, in one call.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.perimeter_with_derivatives first.
    """
    shape, flat = _prepare(eps, theta, ell, phi)
    outs = [np.empty(flat[0].shape) for _ in range(5)]
    (
        _perimeter_with_derivatives__n6_parallel
        if parallel
        else _perimeter_with_derivatives__n6_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return tuple(outs)


@_JIT
def _perimeter_with_derivatives__n6_phidefault_point(eps, theta, ell):
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = 0.62040323940139974 * ell
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    x3 = x2 * (
        2 * math.sqrt((1) * (1) + (x1) * (x1))
        + math.sqrt(
            (1) * (1)
            + ((x1 - 1.7320508075688772) - 1.0035084221806903e-16)
            * ((x1 - 1.7320508075688772) - 1.0035084221806903e-16)
        )
        + math.sqrt(
            (1) * (1)
            + ((x1 + 1.7320508075688772) + 1.0035084221806903e-16)
            * ((x1 + 1.7320508075688772) + 1.0035084221806903e-16)
        )
    )
    x4 = x0 * x2
    x5 = x1**2
    x6 = x5 + 1
    x7 = (1 / 2) * x1
    # hi + lo = -0.86602540378443864676 (the rounding of hi added back)
    x8 = (x7 - 0.8660254037844386) - 5.0175421109034514e-17
    x9 = x8**2 + 1 / 4
    x10 = math.sqrt((1 / 2) * (1 / 2) + (x8) * (x8))
    x11 = 0.10825317547305482 * x1
    x12 = ((1 / 4) * x10 + x11 - 1 / 8) / (x10 + 1)
    # hi + lo = 0.86602540378443864676 (the rounding of hi added back)
    x13 = (x7 + 0.8660254037844386) + 5.0175421109034514e-17
    x14 = x13**2 + 1 / 4
    x15 = math.sqrt((1 / 2) * (1 / 2) + (x13) * (x13))
    x16 = (-x11 + (1 / 4) * x15 - 1 / 8) / (x15 + 1)
    x17 = x8**2 + 1 / 4
    x18 = x13**2 + 1 / 4
    x19 = x6 * (
        x12 / np.sqrt(x9)
        + x12 / np.sqrt(x17)
        + x16 / np.sqrt(x18)
        + 2 / np.sqrt(x6)
        + x16 / np.sqrt(x14)
    )
    x20 = x1 * x19
    return (
        x0 * x3,
        x3,
        x20 * x4,
        x4
        * (
            2 * x19 * x5
            + x6**2
            * (
                (1 / 16) / (np.sqrt(x9) * (x9))
                + 2 / (np.sqrt(x6) * (x6))
                + (1 / 16) / (np.sqrt(x18) * (x18))
                + (1 / 16) / (np.sqrt(x17) * (x17))
                + (1 / 16) / (np.sqrt(x14) * (x14))
            )
        ),
        x2 * x20,
    )


def _perimeter_with_derivatives__n6_phidefault_loop(loop):
    def run(eps_in, theta_in, ell_in, out0, out1, out2, out3, out4):
        for i in loop(eps_in.shape[0]):
            res = _perimeter_with_derivatives__n6_phidefault_point(
                eps_in[i], theta_in[i], ell_in[i]
            )
            out0[i] = res[0]
            out1[i] = res[1]
            out2[i] = res[2]
            out3[i] = res[3]
            out4[i] = res[4]

    return run


_perimeter_with_derivatives__n6_phidefault_serial = _JIT(
    _perimeter_with_derivatives__n6_phidefault_loop(range)
)
_perimeter_with_derivatives__n6_phidefault_parallel = _PARALLEL(
    _perimeter_with_derivatives__n6_phidefault_loop(numba.prange)
)


def perimeter_with_derivatives__n6_phidefault(eps, theta, ell, *, parallel=False):
    """perimeter_with_derivatives, n6_phidefault, compiled: perimeter and its derivatives in
    strain and tilt, in one call.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.perimeter_with_derivatives first.
    """
    shape, flat = _prepare(eps, theta, ell)
    outs = [np.empty(flat[0].shape) for _ in range(5)]
    (
        _perimeter_with_derivatives__n6_phidefault_parallel
        if parallel
        else _perimeter_with_derivatives__n6_phidefault_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return tuple(outs)


@_JIT
def _perimeter_with_derivatives__n7_point(eps, theta, ell, phi):
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = math.sqrt((x5) * (x5) + (x2) * (x2))
    x7 = 0.22252093395631439 * x2
    x8 = 0.97492791218182362 * x1
    x9 = x7 + x8
    x10 = 0.97492791218182362 * x2
    x11 = 0.22252093395631439 * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = math.sqrt((x9) * (x9) + (x13) * (x13))
    x15 = 0.62348980185873348 * x2
    x16 = 0.7818314824680298 * x1
    x17 = x15 + x16
    x18 = 0.7818314824680298 * x2
    x19 = 0.62348980185873348 * x1
    x20 = x17 * x3
    x21 = -x18 + x19 + x20
    x22 = math.sqrt((x17) * (x17) + (x21) * (x21))
    x23 = 0.90096886790241915 * x2
    x24 = 0.43388373911755812 * x1
    x25 = x23 + x24
    x26 = 0.43388373911755812 * x2
    x27 = 0.90096886790241915 * x1
    x28 = x25 * x3
    x29 = -x26 + x27 + x28
    x30 = math.sqrt((x25) * (x25) + (x29) * (x29))
    x31 = x7 - x8
    x32 = -x31
    x33 = x3 * x32
    x34 = x10 + x11
    x35 = -x33 + x34
    x36 = math.sqrt((x31) * (x31) + (x35) * (x35))
    x37 = x15 - x16
    x38 = -x37
    x39 = x3 * x38
    x40 = x18 + x19
    x41 = -x39 + x40
    x42 = math.sqrt((x37) * (x37) + (x41) * (x41))
    x43 = x23 - x24
    x44 = -x43
    x45 = x3 * x44
    x46 = x26 + x27
    x47 = -x45 + x46
    x48 = math.sqrt((x43) * (x43) + (x47) * (x47))
    x49 = 0.52458125820643353 * ell
    x50 = x49 * (x14 + x22 + x30 + x36 + x42 + x48 + x6)
    x51 = x0 * x49
    x52 = x3**2
    x53 = x52 + 1
    x54 = x2**2
    x55 = x5**2 + x54
    x56 = x17**2
    x57 = x21**2 + x56
    x58 = 0.62348980185873348 * x1 - x18
    x59 = x44**2
    x60 = x48 + 1
    x61 = x47**2 + x59
    x62 = x32**2
    x63 = x36 + 1
    x64 = x35**2 + x62
    x65 = x9**2
    x66 = x13**2 + x65
    x67 = -x10 + x11
    x68 = x25**2
    x69 = x29**2 + x68
    x70 = -x26 + x27
    x71 = x38**2
    x72 = x42 + 1
    x73 = x41**2 + x71
    x74 = x53 * (
        x54 * (-2 * x1**2 - x1 * x4 + x6 + 1) / (np.sqrt(x55) * (x6 + 1))
        + x56 * (-x20 * x58 + x22 - 2 * x58**2 + 1) / (np.sqrt(x57) * (x22 + 1))
        + x59 * (x45 * x46 - 2 * x46**2 + x60) / (x60 * np.sqrt(x61))
        + x62 * (x33 * x34 - 2 * x34**2 + x63) / (x63 * np.sqrt(x64))
        + x65 * (-x12 * x67 + x14 - 2 * x67**2 + 1) / (np.sqrt(x66) * (x14 + 1))
        + x68 * (-x28 * x70 + x30 - 2 * x70**2 + 1) / (np.sqrt(x69) * (x30 + 1))
        + x71 * (x39 * x40 - 2 * x40**2 + x72) / (x72 * np.sqrt(x73))
    )
    x75 = x3 * x74
    return (
        x0 * x50,
        x50,
        x51 * x75,
        x51
        * (
            2 * x52 * x74
            + x53**2
            * (
                x17**4 / (np.sqrt(x57) * (x57))
                + x2**4 / (np.sqrt(x55) * (x55))
                + x25**4 / (np.sqrt(x69) * (x69))
                + x32**4 / (np.sqrt(x64) * (x64))
                + x38**4 / (np.sqrt(x73) * (x73))
                + x44**4 / (np.sqrt(x61) * (x61))
                + x9**4 / (np.sqrt(x66) * (x66))
            )
        ),
        x49 * x75,
    )


def _perimeter_with_derivatives__n7_loop(loop):
    def run(eps_in, theta_in, ell_in, phi_in, out0, out1, out2, out3, out4):
        for i in loop(eps_in.shape[0]):
            res = _perimeter_with_derivatives__n7_point(
                eps_in[i], theta_in[i], ell_in[i], phi_in[i]
            )
            out0[i] = res[0]
            out1[i] = res[1]
            out2[i] = res[2]
            out3[i] = res[3]
            out4[i] = res[4]

    return run


_perimeter_with_derivatives__n7_serial = _JIT(_perimeter_with_derivatives__n7_loop(range))
_perimeter_with_derivatives__n7_parallel = _PARALLEL(
    _perimeter_with_derivatives__n7_loop(numba.prange)
)


def perimeter_with_derivatives__n7(eps, theta, ell, phi, *, parallel=False):
    """perimeter_with_derivatives, n7, compiled: perimeter and its derivatives in strain and
    tilt, in one call.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.perimeter_with_derivatives first.
    """
    shape, flat = _prepare(eps, theta, ell, phi)
    outs = [np.empty(flat[0].shape) for _ in range(5)]
    (
        _perimeter_with_derivatives__n7_parallel
        if parallel
        else _perimeter_with_derivatives__n7_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return tuple(outs)


@_JIT
def _perimeter_with_derivatives__n7_phidefault_point(eps, theta, ell):
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = 0.52458125820643353 * ell
    # hi + lo = -4.3812862675348230724 (the rounding of hi added back)
    # hi + lo = -1.2539603376627038376 (the rounding of hi added back)
    # hi + lo = -0.48157461880752864433 (the rounding of hi added back)
    # hi + lo = 0.48157461880752864433 (the rounding of hi added back)
    # hi + lo = 1.2539603376627038376 (the rounding of hi added back)
    # hi + lo = 4.3812862675348230724 (the rounding of hi added back)
    x3 = x2 * (
        math.sqrt((1) * (1) + (x1) * (x1))
        + 0.22252093395631439
        * math.sqrt(
            (1) * (1)
            + ((x1 - 4.381286267534823) - 9.6671411668011828e-17)
            * ((x1 - 4.381286267534823) - 9.6671411668011828e-17)
        )
        + 0.62348980185873348
        * math.sqrt(
            (1) * (1)
            + ((x1 - 1.2539603376627038) - 7.6374130217680354e-17)
            * ((x1 - 1.2539603376627038) - 7.6374130217680354e-17)
        )
        + 0.90096886790241915
        * math.sqrt(
            (1) * (1)
            + ((x1 - 0.48157461880752866) + 2.0566691423264659e-17)
            * ((x1 - 0.48157461880752866) + 2.0566691423264659e-17)
        )
        + 0.90096886790241915
        * math.sqrt(
            (1) * (1)
            + ((x1 + 0.48157461880752866) - 2.0566691423264659e-17)
            * ((x1 + 0.48157461880752866) - 2.0566691423264659e-17)
        )
        + 0.62348980185873348
        * math.sqrt(
            (1) * (1)
            + ((x1 + 1.2539603376627038) + 7.6374130217680354e-17)
            * ((x1 + 1.2539603376627038) + 7.6374130217680354e-17)
        )
        + 0.22252093395631439
        * math.sqrt(
            (1) * (1)
            + ((x1 + 4.381286267534823) + 9.6671411668011828e-17)
            * ((x1 + 4.381286267534823) + 9.6671411668011828e-17)
        )
    )
    x4 = x0 * x2
    x5 = x1**2
    x6 = x5 + 1
    x7 = 0.90096886790241915 * x1
    # hi + lo = -0.43388373911755812048 (the rounding of hi added back)
    x8 = (x7 - 0.43388373911755812) - 7.4071890789466767e-20
    # hi + lo = 0.81174490092936676526 (the rounding of hi added back)
    x9 = (x8**2 + 0.8117449009293668) - 3.1930651628553347e-17
    x10 = math.sqrt((x8) * (x8) + (0.90096886790241915) * (0.90096886790241915))
    x11 = 0.3909157412340149 * x1
    x12 = 0.22252093395631439 * x1
    # hi + lo = -0.97492791218182360702 (the rounding of hi added back)
    x13 = (x12 - 0.97492791218182362) + 1.2323837650624249e-17
    # hi + lo = 0.049515566048790436882 (the rounding of hi added back)
    x14 = (x13**2 + 0.049515566048790434) + 2.9424295226275172e-18
    x15 = math.sqrt((x13) * (x13) + (0.22252093395631439) * (0.22252093395631439))
    x16 = 0.21694186955877906 * x1
    # hi + lo = 0.43388373911755812048 (the rounding of hi added back)
    x17 = (x7 + 0.43388373911755812) + 7.4071890789466767e-20
    # hi + lo = 0.81174490092936676526 (the rounding of hi added back)
    x18 = (x17**2 + 0.8117449009293668) - 3.1930651628553347e-17
    x19 = math.sqrt((x17) * (x17) + (0.90096886790241915) * (0.90096886790241915))
    # hi + lo = 0.97492791218182360702 (the rounding of hi added back)
    x20 = (x12 + 0.97492791218182362) - 1.2323837650624249e-17
    # hi + lo = 0.049515566048790436882 (the rounding of hi added back)
    x21 = (x20**2 + 0.049515566048790434) + 2.9424295226275172e-18
    x22 = math.sqrt((x20) * (x20) + (0.22252093395631439) * (0.22252093395631439))
    x23 = 0.62348980185873348 * x1
    # hi + lo = -0.78183148246802980871 (the rounding of hi added back)
    x24 = (x23 - 0.7818314824680298) - 5.0743203625828678e-18
    # hi + lo = 0.38873953302184279786 (the rounding of hi added back)
    x25 = (x24**2 + 0.38873953302184278) + 2.2049328202018601e-17
    x26 = math.sqrt((x24) * (x24) + (0.62348980185873348) * (0.62348980185873348))
    x27 = 0.48746395609091181 * x1
    # hi + lo = 0.78183148246802980871 (the rounding of hi added back)
    x28 = (x23 + 0.7818314824680298) + 5.0743203625828678e-18
    # hi + lo = 0.38873953302184279786 (the rounding of hi added back)
    x29 = (x28**2 + 0.38873953302184278) + 2.2049328202018601e-17
    x30 = math.sqrt((x28) * (x28) + (0.62348980185873348) * (0.62348980185873348))
    # hi + lo = 0.62348980185873353053 (the rounding of hi added back)
    # hi + lo = -0.22252093395631440429 (the rounding of hi added back)
    # hi + lo = -0.90096886790241912624 (the rounding of hi added back)
    x31 = x6 * (
        0.8117449009293668
        * ((x10 + x11 + 0.62348980185873348) + 4.7160999205408961e-17)
        / (np.sqrt(x9) * (x10 + 1))
        + 1 / np.sqrt(x6)
        + 0.38873953302184278
        * ((-x27 + x30 - 0.22252093395631439) - 1.1412494827220627e-17)
        / (np.sqrt(x29) * (x30 + 1))
        + 0.38873953302184278
        * ((x26 + x27 - 0.22252093395631439) - 1.1412494827220627e-17)
        / (np.sqrt(x25) * (x26 + 1))
        + 0.049515566048790434
        * ((-x16 + x22 - 0.90096886790241915) + 1.9762646853069492e-17)
        / (np.sqrt(x21) * (x22 + 1))
        + 0.8117449009293668
        * ((-x11 + x19 + 0.62348980185873348) + 4.7160999205408961e-17)
        / (np.sqrt(x18) * (x19 + 1))
        + 0.049515566048790434
        * ((x15 + x16 - 0.90096886790241915) + 1.9762646853069492e-17)
        / (np.sqrt(x14) * (x15 + 1))
    )
    x32 = x1 * x31
    return (
        x0 * x3,
        x3,
        x32 * x4,
        x4
        * (
            2 * x31 * x5
            + x6**2
            * (
                0.65892978418482751 / (np.sqrt(x9) * (x9))
                + x6 ** (-3 / 2)
                + 0.1511184245340404 / (np.sqrt(x29) * (x29))
                + 0.1511184245340404 / (np.sqrt(x25) * (x25))
                + 0.002451791281132128 / (np.sqrt(x21) * (x21))
                + 0.65892978418482751 / (np.sqrt(x18) * (x18))
                + 0.002451791281132128 / (np.sqrt(x14) * (x14))
            )
        ),
        x2 * x32,
    )


def _perimeter_with_derivatives__n7_phidefault_loop(loop):
    def run(eps_in, theta_in, ell_in, out0, out1, out2, out3, out4):
        for i in loop(eps_in.shape[0]):
            res = _perimeter_with_derivatives__n7_phidefault_point(
                eps_in[i], theta_in[i], ell_in[i]
            )
            out0[i] = res[0]
            out1[i] = res[1]
            out2[i] = res[2]
            out3[i] = res[3]
            out4[i] = res[4]

    return run


_perimeter_with_derivatives__n7_phidefault_serial = _JIT(
    _perimeter_with_derivatives__n7_phidefault_loop(range)
)
_perimeter_with_derivatives__n7_phidefault_parallel = _PARALLEL(
    _perimeter_with_derivatives__n7_phidefault_loop(numba.prange)
)


def perimeter_with_derivatives__n7_phidefault(eps, theta, ell, *, parallel=False):
    """perimeter_with_derivatives, n7_phidefault, compiled: perimeter and its derivatives in
    strain and tilt, in one call.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.perimeter_with_derivatives first.
    """
    shape, flat = _prepare(eps, theta, ell)
    outs = [np.empty(flat[0].shape) for _ in range(5)]
    (
        _perimeter_with_derivatives__n7_phidefault_parallel
        if parallel
        else _perimeter_with_derivatives__n7_phidefault_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return tuple(outs)


@_JIT
def _perimeter_with_derivatives__n8_point(eps, theta, ell, phi):
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = math.sqrt((x5) * (x5) + (x2) * (x2))
    x7 = -x1 * x3 + x2
    x8 = math.sqrt((x7) * (x7) + (x1) * (x1))
    x9 = 0.70710678118654757 * x2
    x10 = 0.70710678118654757 * x1
    x11 = x10 + x9
    x12 = x11 * x3
    x13 = x10 + x12 - x9
    x14 = math.sqrt((x11) * (x11) + (x13) * (x13))
    x15 = -x10 + x9
    x16 = -x15
    x17 = x11 - x16 * x3
    x18 = math.sqrt((x15) * (x15) + (x17) * (x17))
    x19 = 0.45508986056222733 * ell
    x20 = x19 * (2 * x14 + 2 * x18 + 2 * x6 + 2 * x8)
    x21 = x0 * x19
    x22 = x3**2
    x23 = x22 + 1
    x24 = x2**2
    x25 = x24 + x5**2
    x26 = x1**2
    x27 = x1 * x4
    x28 = x24 * (-2 * x26 - x27 + x6 + 1) / (x6 + 1)
    x29 = x26 + x7**2
    x30 = x8 + 1
    x31 = x26 * (-2 * x24 + x27 + x30) / x30
    x32 = x24 + x5**2
    x33 = x26 + x7**2
    x34 = x11**2
    x35 = x13**2 + x34
    x36 = x16**2
    x37 = x12 * x16
    x38 = x34 * (x14 - 2 * x36 - x37 + 1) / (x14 + 1)
    x39 = x17**2 + x36
    x40 = x18 + 1
    x41 = x36 * (-2 * x34 + x37 + x40) / x40
    x42 = x13**2 + x34
    x43 = x17**2 + x36
    x44 = x23 * (
        x28 / np.sqrt(x32)
        + x31 / np.sqrt(x33)
        + x38 / np.sqrt(x42)
        + x41 / np.sqrt(x43)
        + x41 / np.sqrt(x39)
        + x38 / np.sqrt(x35)
        + x31 / np.sqrt(x29)
        + x28 / np.sqrt(x25)
    )
    x45 = x3 * x44
    x46 = x2**4
    x47 = x1**4
    x48 = x16**4
    x49 = x11**4
    return (
        x0 * x20,
        x20,
        x21 * x45,
        x21
        * (
            2 * x22 * x44
            + x23**2
            * (
                x48 / (np.sqrt(x43) * (x43))
                + x49 / (np.sqrt(x42) * (x42))
                + x48 / (np.sqrt(x39) * (x39))
                + x49 / (np.sqrt(x35) * (x35))
                + x47 / (np.sqrt(x33) * (x33))
                + x46 / (np.sqrt(x32) * (x32))
                + x47 / (np.sqrt(x29) * (x29))
                + x46 / (np.sqrt(x25) * (x25))
            )
        ),
        x19 * x45,
    )


def _perimeter_with_derivatives__n8_loop(loop):
    def run(eps_in, theta_in, ell_in, phi_in, out0, out1, out2, out3, out4):
        for i in loop(eps_in.shape[0]):
            res = _perimeter_with_derivatives__n8_point(
                eps_in[i], theta_in[i], ell_in[i], phi_in[i]
            )
            out0[i] = res[0]
            out1[i] = res[1]
            out2[i] = res[2]
            out3[i] = res[3]
            out4[i] = res[4]

    return run


_perimeter_with_derivatives__n8_serial = _JIT(_perimeter_with_derivatives__n8_loop(range))
_perimeter_with_derivatives__n8_parallel = _PARALLEL(
    _perimeter_with_derivatives__n8_loop(numba.prange)
)


def perimeter_with_derivatives__n8(eps, theta, ell, phi, *, parallel=False):
    """perimeter_with_derivatives, n8, compiled: perimeter and its derivatives in strain and
    tilt, in one call.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.perimeter_with_derivatives first.
    """
    shape, flat = _prepare(eps, theta, ell, phi)
    outs = [np.empty(flat[0].shape) for _ in range(5)]
    (
        _perimeter_with_derivatives__n8_parallel
        if parallel
        else _perimeter_with_derivatives__n8_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return tuple(outs)


@_JIT
def _perimeter_with_derivatives__n8_phidefault_point(eps, theta, ell):
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = 0.45508986056222733 * ell
    x3 = x2 * (
        2 * math.sqrt((1) * (1) + (x1) * (x1))
        + 1.4142135623730951 * math.sqrt((1) * (1) + (x1 - 1) * (x1 - 1))
        + 1.4142135623730951 * math.sqrt((1) * (1) + (x1 + 1) * (x1 + 1))
        + 2
    )
    x4 = x0 * x2
    x5 = x1**2
    x6 = x5 + 1
    x7 = 0.70710678118654757 * x1
    # hi + lo = -0.70710678118654752440 (the rounding of hi added back)
    x8 = (x7 - 0.70710678118654757) + 4.8336466567264567e-17
    x9 = x8**2 + 1 / 2
    x10 = math.sqrt((0.70710678118654757) * (0.70710678118654757) + (x8) * (x8))
    x11 = (1 / 4) * x1
    x12 = ((1 / 2) * x10 + x11) / (x10 + 1)
    # hi + lo = 0.70710678118654752440 (the rounding of hi added back)
    x13 = (x7 + 0.70710678118654757) - 4.8336466567264567e-17
    x14 = x13**2 + 1 / 2
    x15 = math.sqrt((0.70710678118654757) * (0.70710678118654757) + (x13) * (x13))
    x16 = (-x11 + (1 / 2) * x15) / (x15 + 1)
    x17 = x8**2 + 1 / 2
    x18 = x13**2 + 1 / 2
    x19 = x6 * (
        x12 / np.sqrt(x9)
        + x12 / np.sqrt(x17)
        + x16 / np.sqrt(x18)
        + 2 / np.sqrt(x6)
        + x16 / np.sqrt(x14)
    )
    x20 = x1 * x19
    return (
        x0 * x3,
        x3,
        x20 * x4,
        x4
        * (
            2 * x19 * x5
            + x6**2
            * (
                (1 / 4) / (np.sqrt(x9) * (x9))
                + 2 / (np.sqrt(x6) * (x6))
                + (1 / 4) / (np.sqrt(x18) * (x18))
                + (1 / 4) / (np.sqrt(x17) * (x17))
                + (1 / 4) / (np.sqrt(x14) * (x14))
            )
        ),
        x2 * x20,
    )


def _perimeter_with_derivatives__n8_phidefault_loop(loop):
    def run(eps_in, theta_in, ell_in, out0, out1, out2, out3, out4):
        for i in loop(eps_in.shape[0]):
            res = _perimeter_with_derivatives__n8_phidefault_point(
                eps_in[i], theta_in[i], ell_in[i]
            )
            out0[i] = res[0]
            out1[i] = res[1]
            out2[i] = res[2]
            out3[i] = res[3]
            out4[i] = res[4]

    return run


_perimeter_with_derivatives__n8_phidefault_serial = _JIT(
    _perimeter_with_derivatives__n8_phidefault_loop(range)
)
_perimeter_with_derivatives__n8_phidefault_parallel = _PARALLEL(
    _perimeter_with_derivatives__n8_phidefault_loop(numba.prange)
)


def perimeter_with_derivatives__n8_phidefault(eps, theta, ell, *, parallel=False):
    """perimeter_with_derivatives, n8_phidefault, compiled: perimeter and its derivatives in
    strain and tilt, in one call.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.perimeter_with_derivatives first.
    """
    shape, flat = _prepare(eps, theta, ell)
    outs = [np.empty(flat[0].shape) for _ in range(5)]
    (
        _perimeter_with_derivatives__n8_phidefault_parallel
        if parallel
        else _perimeter_with_derivatives__n8_phidefault_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return tuple(outs)


@_JIT
def _triangle_solid_angle_with_gradient__general_point(ax, ay, az, bx, by, bz, cx, cy, cz):
    _e0 = math.frexp(max(abs(ax), abs(ay), abs(az)))[1]
    ax = math.ldexp(ax, -_e0)
    ay = math.ldexp(ay, -_e0)
    az = math.ldexp(az, -_e0)
    _e1 = math.frexp(max(abs(bx), abs(by), abs(bz)))[1]
    bx = math.ldexp(bx, -_e1)
    by = math.ldexp(by, -_e1)
    bz = math.ldexp(bz, -_e1)
    _e2 = math.frexp(max(abs(cx), abs(cy), abs(cz)))[1]
    cx = math.ldexp(cx, -_e2)
    cy = math.ldexp(cy, -_e2)
    cz = math.ldexp(cz, -_e2)
    x0 = bx**2
    x1 = by**2
    x2 = bz**2
    x3 = x1 + x2
    x4 = x0 + x3
    x5 = 1 / np.sqrt(x4)
    x6 = by * x5
    x7 = cx**2
    x8 = cy**2
    x9 = cz**2
    x10 = x8 + x9
    x11 = x10 + x7
    x12 = 1 / np.sqrt(x11)
    x13 = cz * x12
    x14 = cy * x12
    x15 = bz * x5
    x16 = x13 * x6 - x14 * x15
    x17 = ax**2
    x18 = ay**2
    x19 = az**2
    x20 = x18 + x19
    x21 = x17 + x20
    x22 = 1 / np.sqrt(x21)
    x23 = ax * x22
    x24 = bx * x5
    x25 = bz * cx * x12 * x5 - x13 * x24
    x26 = ay * x22
    x27 = cx * x12
    x28 = x14 * x24 - x27 * x6
    x29 = az * x22
    x30 = x16 * x23 + x25 * x26 + x28 * x29
    x31 = (
        x13 * x15
        + x13 * x29
        + x14 * x26
        + x14 * x6
        + x15 * x29
        + x23 * x24
        + x23 * x27
        + x24 * x27
        + x26 * x6
        + 1
    )
    x32 = 1 / (x31)
    x33 = 1 / x31**2
    x34 = x30 * x33
    x35 = x25 * x32 + x34 * (-x14 - x6)
    x36 = x21 ** (-3 / 2)
    x37 = 1 / (x30**2 * x33 + 1)
    x38 = 2 * x37
    x39 = x36 * x38
    x40 = x35 * x39
    x41 = ax * ay
    x42 = x28 * x32 + x34 * (-x13 - x15)
    x43 = az * x39 * x42
    x44 = x16 * x32 + x34 * (-x24 - x27)
    x45 = x39 * x44
    x46 = x32 * (x13 * x23 - x27 * x29) + x34 * (-x14 - x26)
    x47 = x4 ** (-3 / 2)
    x48 = x38 * x47
    x49 = x46 * x48
    x50 = bx * by
    x51 = x32 * (ay * cx * x12 * x22 - x14 * x23) + x34 * (-x13 - x29)
    x52 = bz * x48 * x51
    x53 = x32 * (az * cy * x12 * x22 - x13 * x26) + x34 * (-x23 - x27)
    x54 = x48 * x53
    x55 = x32 * (az * bx * x22 * x5 - x15 * x23) + x34 * (-x26 - x6)
    x56 = x11 ** (-3 / 2)
    x57 = x38 * x56
    x58 = x55 * x57
    x59 = cx * cy
    x60 = x32 * (x23 * x6 - x24 * x26) + x34 * (-x15 - x29)
    x61 = cz * x57 * x60
    x62 = x32 * (x15 * x26 - x29 * x6) + x34 * (-x23 - x24)
    x63 = x57 * x62
    return (
        2 * np.arctan(x30 * x32),
        math.ldexp(-ax * x43 + 2 * x20 * x36 * x37 * x44 - x40 * x41, -1 * _e0),
        math.ldexp(-ay * x43 + 2 * x35 * x36 * x37 * (x17 + x19) - x41 * x45, -1 * _e0),
        math.ldexp(-ax * az * x45 - ay * az * x40 + 2 * x36 * x37 * x42 * (x17 + x18), -1 * _e0),
        math.ldexp(-bx * x52 + 2 * x3 * x37 * x47 * x53 - x49 * x50, -1 * _e1),
        math.ldexp(-by * x52 + 2 * x37 * x46 * x47 * (x0 + x2) - x50 * x54, -1 * _e1),
        math.ldexp(-bx * bz * x54 - by * bz * x49 + 2 * x37 * x47 * x51 * (x0 + x1), -1 * _e1),
        math.ldexp(-cx * x61 + 2 * x10 * x37 * x56 * x62 - x58 * x59, -1 * _e2),
        math.ldexp(-cy * x61 + 2 * x37 * x55 * x56 * (x7 + x9) - x59 * x63, -1 * _e2),
        math.ldexp(-cx * cz * x63 - cy * cz * x58 + 2 * x37 * x56 * x60 * (x7 + x8), -1 * _e2),
    )


def _triangle_solid_angle_with_gradient__general_loop(loop):
    def run(
        ax_in,
        ay_in,
        az_in,
        bx_in,
        by_in,
        bz_in,
        cx_in,
        cy_in,
        cz_in,
        out0,
        out1,
        out2,
        out3,
        out4,
        out5,
        out6,
        out7,
        out8,
        out9,
    ):
        for i in loop(ax_in.shape[0]):
            res = _triangle_solid_angle_with_gradient__general_point(
                ax_in[i],
                ay_in[i],
                az_in[i],
                bx_in[i],
                by_in[i],
                bz_in[i],
                cx_in[i],
                cy_in[i],
                cz_in[i],
            )
            out0[i] = res[0]
            out1[i] = res[1]
            out2[i] = res[2]
            out3[i] = res[3]
            out4[i] = res[4]
            out5[i] = res[5]
            out6[i] = res[6]
            out7[i] = res[7]
            out8[i] = res[8]
            out9[i] = res[9]

    return run


_triangle_solid_angle_with_gradient__general_serial = _JIT(
    _triangle_solid_angle_with_gradient__general_loop(range)
)
_triangle_solid_angle_with_gradient__general_parallel = _PARALLEL(
    _triangle_solid_angle_with_gradient__general_loop(numba.prange)
)


def triangle_solid_angle_with_gradient__general(
    ax, ay, az, bx, by, bz, cx, cy, cz, *, parallel=False
):
    """triangle_solid_angle_with_gradient, general, compiled: solid angle of the triangle abc
    and its gradient, in one call.

    ``parallel=True``: the loop over points runs on every core numba is given
    (numba.set_num_threads), with the same per-point arithmetic: the same bits as serial.
    No domain checks: validate with vmelastic.triangle_solid_angle_with_gradient first.
    """
    shape, flat = _prepare(ax, ay, az, bx, by, bz, cx, cy, cz)
    outs = [np.empty(flat[0].shape) for _ in range(10)]
    (
        _triangle_solid_angle_with_gradient__general_parallel
        if parallel
        else _triangle_solid_angle_with_gradient__general_serial
    )(*flat, *outs)
    outs = _results(shape, outs)
    return tuple(outs)
