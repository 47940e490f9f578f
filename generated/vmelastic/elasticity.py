"""vmelastic.elasticity: generated NumPy functions.

This file was written by `make derive` (python -m derive); do not edit it by hand.
Template: derive/emit/python/templates/module.py.jinja
Derived in: derive.physics.bulk, derive.physics.landau, derive.physics.minimisation,
  derive.physics.transition
SymPy 1.14.0
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from . import _runtime as _rt

__all__ = [
    "critical_strain",
    "bulk_modulus",
    "bulk_modulus_asymmetry",
    "bulk_modulus_jump",
    "critical_shape_index",
    "minimising_tilt",
    "landau_alpha",
    "landau_beta",
    "landau_bulk_modulus",
    "landau_cubic_term",
    "landau_gamma",
    "landau_quintic_term",
    "landau_tilt",
    "minimised_energy",
]

# the real arguments' intervals, as the functions below check them
_ELL = _rt.Domain("ell", lower=0.0, lower_open=True, allowed="(0, inf)")
_EPS = _rt.Domain("eps", lower=-1.0, lower_open=True, allowed="(-1, inf)")
_EPS_ABS = _rt.Domain(
    "eps_abs", lower=0.0, lower_open=True, upper=1.0, upper_open=True, allowed="(0, 1)"
)
_PHI = _rt.Domain("phi", allowed="(-inf, inf)")
_R = _rt.Domain("r", lower=0.0, lower_open=False, allowed="[0, inf)")
_S0 = _rt.Domain("s0", lower=0.0, lower_open=True, allowed="(0, inf)")


def _positive_cubic_root__general(s0, r, n):
    # the positive root of a cubic shared by the kernels below, and its deficit 1 - root
    x0 = np.tan(3.1415926535897931 / n)
    x1 = np.sqrt(n) * np.sqrt(x0)
    x2 = r * x1
    return _rt.positive_cubic_root(2 * n * r * x0 - 1, -s0 * x2, -x2 * (s0 - 2 * x1), both=True)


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


def _convex_root__n3_phi(target, start, phi):
    # the root t > 0 of f(t) = target shared by the kernels below (Newton's method from start)
    def _f(t):
        y0 = t**2
        y1 = np.sin(phi)
        y2 = np.cos(phi)
        y3 = t * y1
        y4 = _rt.hypot(y2 + y3, y1)
        y5 = y2 * y3
        y6 = y5 + 1
        y7 = (1 / 2) * y1
        y8 = 0.8660254037844386 * y2 + y7
        y9 = 0.8660254037844386 * y1
        y10 = (1 / 2) * y2
        y11 = t * y8
        y12 = _rt.hypot(y8, y10 + y11 - y9)
        y13 = y11 * ((1 / 2) * y2 - y9)
        y14 = y13 + 1
        y15 = -0.8660254037844386 * y2 + y7
        y16 = -y15
        y17 = y10 + y9
        y18 = t * y16
        y19 = y17 * y18
        y20 = _rt.hypot(y15, y17 - y18)
        return (
            np.where(np.greater_equal(y5, -1), y0 * y1**4 / (y4 + y6), y4 - y6)
            + np.where(np.less_equal(y19, 1), y0 * y16**4 / (-y19 + y20 + 1), y19 + y20 - 1)
            + np.where(np.greater_equal(y13, -1), y0 * y8**4 / (y12 + y14), y12 - y14)
        )

    def _df(t):
        y0 = np.cos(phi)
        y1 = np.sin(phi)
        y2 = t * y1
        y3 = y0 * y2
        y4 = y0 + y2
        y5 = _rt.hypot(y4, y1)
        y6 = y3 + y5 + 1
        y7 = y1**4
        y8 = 2 * t
        y9 = t**2
        y10 = y0 * y1
        y11 = y1 * y4 / y5
        y12 = (1 / 2) * y1
        y13 = 0.8660254037844386 * y0 + y12
        y14 = y13**4
        y15 = 0.8660254037844386 * y1
        y16 = (1 / 2) * y0 - y15
        y17 = t * y13
        y18 = y16 * y17
        y19 = (1 / 2) * y0
        y20 = -y15 + y17 + y19
        y21 = _rt.hypot(y13, y20)
        y22 = y18 + y21 + 1
        y23 = y13 * y16
        y24 = y13 * y20 / y21
        y25 = -0.8660254037844386 * y0 + y12
        y26 = -y25
        y27 = y26**4
        y28 = y15 + y19
        y29 = t * y26
        y30 = y28 * y29
        y31 = y28 - y29
        y32 = _rt.hypot(y25, y31)
        y33 = -y30 + y32 + 1
        y34 = y26 * y28
        y35 = y25 * y31 / y32
        return (
            np.where(
                np.greater_equal(y18, -1),
                y14 * y8 / y22 + y14 * y9 * (-y23 - y24) / y22**2,
                -y23 + y24,
            )
            + np.where(
                np.less_equal(y30, 1), y27 * y8 / y33 + y27 * y9 * (y34 - y35) / y33**2, y34 + y35
            )
            + np.where(
                np.greater_equal(y3, -1), y7 * y8 / y6 + y7 * y9 * (-y10 - y11) / y6**2, -y10 + y11
            )
        )

    return _rt.convex_root(_f, _df, target, start)


def _convex_root__n3(target, start):
    # the root t > 0 of f(t) = target shared by the kernels below (Newton's method from start)
    def _f(t):
        y0 = t**2
        y1 = 0.4330127018922193 * t
        y2 = (1 / 2) * t
        # hi + lo = -0.86602540378443864676 (the rounding of hi added back)
        y3 = _rt.hypot(1 / 2, (y2 - 0.8660254037844386) - 5.0175421109034514e-17)
        y4 = (1 / 16) * y0
        y5 = 1.7320508075688772 * t
        # hi + lo = 0.86602540378443864676 (the rounding of hi added back)
        y6 = _rt.hypot(1 / 2, (y2 + 0.8660254037844386) + 5.0175421109034514e-17)
        y7 = y1 + 1
        return (
            y0 / (_rt.hypot(1, t) + 1)
            + np.where(np.greater_equal(y5, -4), y4 / (y6 + y7), y6 - y7)
            + np.where(np.less_equal(y5, 4), y4 / (-y1 + y3 + 1), y1 + y3 - 1)
        )

    def _df(t):
        y0 = _rt.hypot(1, t)
        y1 = y0 + 1
        y2 = 0.4330127018922193 * t
        y3 = (1 / 2) * t
        # hi + lo = -0.86602540378443864676 (the rounding of hi added back)
        y4 = (y3 - 0.8660254037844386) - 5.0175421109034514e-17
        y5 = _rt.hypot(1 / 2, y4)
        y6 = -y2 + y5 + 1
        y7 = (1 / 8) * t
        y8 = (1 / 2) * y4 / y5
        y9 = (1 / 16) * t**2
        y10 = 1.7320508075688772 * t
        # hi + lo = 0.86602540378443864676 (the rounding of hi added back)
        y11 = (y3 + 0.8660254037844386) + 5.0175421109034514e-17
        y12 = _rt.hypot(1 / 2, y11)
        y13 = y12 + y2 + 1
        y14 = (1 / 2) * y11 / y12
        # hi + lo = -0.43301270189221932338 (the rounding of hi added back)
        # hi + lo = 0.43301270189221932338 (the rounding of hi added back)
        return (
            -(t**3) / (y0 * y1**2)
            + 2 * t / y1
            + np.where(
                np.greater_equal(y10, -4),
                y7 / y13 + y9 * ((-y14 - 0.4330127018922193) - 2.5087710554517257e-17) / y13**2,
                (y14 - 0.4330127018922193) - 2.5087710554517257e-17,
            )
            + np.where(
                np.less_equal(y10, 4),
                y7 / y6 + y9 * ((-y8 + 0.4330127018922193) + 2.5087710554517257e-17) / y6**2,
                (y8 + 0.4330127018922193) + 2.5087710554517257e-17,
            )
        )

    return _rt.convex_root(_f, _df, target, start)


def _convex_root__n4_phi(target, start, phi):
    # the root t > 0 of f(t) = target shared by the kernels below (Newton's method from start)
    def _f(t):
        y0 = t**2
        y1 = np.sin(phi)
        y2 = np.cos(phi)
        y3 = t * y1
        y4 = _rt.hypot(y2 + y3, y1)
        y5 = y2 * y3
        y6 = y5 + 1
        y7 = _rt.hypot(t * y2 - y1, y2)
        return 2 * np.where(
            np.greater_equal(y5, -1), y0 * y1**4 / (y4 + y6), y4 - y6
        ) + 2 * np.where(np.less_equal(y5, 1), y0 * y2**4 / (-y5 + y7 + 1), y5 + y7 - 1)

    def _df(t):
        y0 = np.cos(phi)
        y1 = np.sin(phi)
        y2 = t * y1
        y3 = y0 * y2
        y4 = y0 + y2
        y5 = _rt.hypot(y4, y1)
        y6 = y3 + y5 + 1
        y7 = y1**4
        y8 = 2 * t
        y9 = t**2
        y10 = y0 * y1
        y11 = y1 * y4 / y5
        y12 = -y10
        y13 = t * y0 - y1
        y14 = _rt.hypot(y13, y0)
        y15 = y14 - y3 + 1
        y16 = y0**4
        y17 = y0 * y13 / y14
        return 2 * np.where(
            np.less_equal(y3, 1), y16 * y8 / y15 + y16 * y9 * (-y12 - y17) / y15**2, y10 + y17
        ) + 2 * np.where(
            np.greater_equal(y3, -1), y7 * y8 / y6 + y7 * y9 * (-y10 - y11) / y6**2, y11 + y12
        )

    return _rt.convex_root(_f, _df, target, start)


def _convex_root__n4(target, start):
    # the root t > 0 of f(t) = target shared by the kernels below (Newton's method from start)
    def _f(t):
        return 2 * t**2 / (_rt.hypot(1, t) + 1)

    def _df(t):
        y0 = _rt.hypot(1, t)
        y1 = y0 + 1
        return -2 * t**3 / (y0 * y1**2) + 4 * t / y1

    return _rt.convex_root(_f, _df, target, start)


def _convex_root__n5_phi(target, start, phi):
    # the root t > 0 of f(t) = target shared by the kernels below (Newton's method from start)
    def _f(t):
        y0 = t**2
        y1 = np.sin(phi)
        y2 = np.cos(phi)
        y3 = t * y1
        y4 = _rt.hypot(y2 + y3, y1)
        y5 = y2 * y3
        y6 = y5 + 1
        y7 = 0.30901699437494745 * y1
        y8 = 0.95105651629515353 * y2 + y7
        y9 = 0.95105651629515353 * y1
        y10 = 0.30901699437494745 * y2
        y11 = t * y8
        y12 = _rt.hypot(y8, y10 + y11 - y9)
        y13 = y11 * (0.30901699437494745 * y2 - y9)
        y14 = y13 + 1
        y15 = 0.80901699437494745 * y1
        y16 = y15 + 0.58778525229247314 * y2
        y17 = 0.58778525229247314 * y1
        y18 = 0.80901699437494745 * y2
        y19 = t * y16
        y20 = _rt.hypot(y16, -y17 + y18 + y19)
        y21 = y19 * (-y17 + 0.80901699437494745 * y2)
        y22 = y21 + 1
        y23 = y15 - 0.58778525229247314 * y2
        y24 = -y23
        y25 = y17 + y18
        y26 = t * y24
        y27 = y25 * y26
        y28 = _rt.hypot(y23, y25 - y26)
        y29 = -0.95105651629515353 * y2 + y7
        y30 = -y29
        y31 = y10 + y9
        y32 = t * y30
        y33 = y31 * y32
        y34 = _rt.hypot(y29, y31 - y32)
        return (
            np.where(np.greater_equal(y5, -1), y0 * y1**4 / (y4 + y6), y4 - y6)
            + np.where(np.greater_equal(y21, -1), y0 * y16**4 / (y20 + y22), y20 - y22)
            + np.where(np.less_equal(y27, 1), y0 * y24**4 / (-y27 + y28 + 1), y27 + y28 - 1)
            + np.where(np.less_equal(y33, 1), y0 * y30**4 / (-y33 + y34 + 1), y33 + y34 - 1)
            + np.where(np.greater_equal(y13, -1), y0 * y8**4 / (y12 + y14), y12 - y14)
        )

    def _df(t):
        y0 = np.cos(phi)
        y1 = np.sin(phi)
        y2 = t * y1
        y3 = y0 * y2
        y4 = y0 + y2
        y5 = _rt.hypot(y4, y1)
        y6 = y3 + y5 + 1
        y7 = y1**4
        y8 = 2 * t
        y9 = t**2
        y10 = y0 * y1
        y11 = y1 * y4 / y5
        y12 = 0.30901699437494745 * y1
        y13 = 0.95105651629515353 * y0 + y12
        y14 = y13**4
        y15 = 0.95105651629515353 * y1
        y16 = 0.30901699437494745 * y0 - y15
        y17 = t * y13
        y18 = y16 * y17
        y19 = 0.30901699437494745 * y0
        y20 = -y15 + y17 + y19
        y21 = _rt.hypot(y13, y20)
        y22 = y18 + y21 + 1
        y23 = y13 * y16
        y24 = y13 * y20 / y21
        y25 = 0.80901699437494745 * y1
        y26 = 0.58778525229247314 * y0 + y25
        y27 = y26**4
        y28 = 0.58778525229247314 * y1
        y29 = 0.80901699437494745 * y0 - y28
        y30 = t * y26
        y31 = y29 * y30
        y32 = 0.80901699437494745 * y0
        y33 = -y28 + y30 + y32
        y34 = _rt.hypot(y26, y33)
        y35 = y31 + y34 + 1
        y36 = y26 * y29
        y37 = y26 * y33 / y34
        y38 = -0.58778525229247314 * y0 + y25
        y39 = -y38
        y40 = y39**4
        y41 = y28 + y32
        y42 = t * y39
        y43 = y41 * y42
        y44 = y41 - y42
        y45 = _rt.hypot(y38, y44)
        y46 = -y43 + y45 + 1
        y47 = y39 * y41
        y48 = y38 * y44 / y45
        y49 = -0.95105651629515353 * y0 + y12
        y50 = -y49
        y51 = y50**4
        y52 = y15 + y19
        y53 = t * y50
        y54 = y52 * y53
        y55 = y52 - y53
        y56 = _rt.hypot(y49, y55)
        y57 = -y54 + y56 + 1
        y58 = y50 * y52
        y59 = y49 * y55 / y56
        return (
            np.where(
                np.greater_equal(y18, -1),
                y14 * y8 / y22 + y14 * y9 * (-y23 - y24) / y22**2,
                -y23 + y24,
            )
            + np.where(
                np.greater_equal(y31, -1),
                y27 * y8 / y35 + y27 * y9 * (-y36 - y37) / y35**2,
                -y36 + y37,
            )
            + np.where(
                np.less_equal(y43, 1), y40 * y8 / y46 + y40 * y9 * (y47 - y48) / y46**2, y47 + y48
            )
            + np.where(
                np.less_equal(y54, 1), y51 * y8 / y57 + y51 * y9 * (y58 - y59) / y57**2, y58 + y59
            )
            + np.where(
                np.greater_equal(y3, -1), y7 * y8 / y6 + y7 * y9 * (-y10 - y11) / y6**2, -y10 + y11
            )
        )

    return _rt.convex_root(_f, _df, target, start)


def _convex_root__n5(target, start):
    # the root t > 0 of f(t) = target shared by the kernels below (Newton's method from start)
    def _f(t):
        y0 = t**2
        y1 = 0.47552825814757677 * t
        y2 = 0.80901699437494745 * t
        # hi + lo = -0.58778525229247312917 (the rounding of hi added back)
        y3 = _rt.hypot(0.80901699437494745, (y2 - 0.58778525229247314) + 7.9347508381900201e-18)
        y4 = 0.42838137289060529 * y0
        y5 = 0.29389262614623657 * t
        y6 = 0.30901699437494745 * t
        # hi + lo = -0.95105651629515357212 (the rounding of hi added back)
        y7 = _rt.hypot(0.30901699437494745, (y6 - 0.95105651629515353) - 4.0934500900087295e-17)
        y8 = 0.0091186271093947162 * y0
        # hi + lo = 0.95105651629515357212 (the rounding of hi added back)
        y9 = _rt.hypot(0.30901699437494745, (y6 + 0.95105651629515353) + 4.0934500900087295e-17)
        y10 = y5 + 1
        # hi + lo = 0.58778525229247312917 (the rounding of hi added back)
        y11 = _rt.hypot(0.80901699437494745, (y2 + 0.58778525229247314) - 7.9347508381900201e-18)
        y12 = y1 + 1
        return (
            y0 / (_rt.hypot(1, t) + 1)
            + np.where(np.greater_equal(y1, -1), y4 / (y11 + y12), y11 - y12)
            + np.where(np.less_equal(y1, 1), y4 / (-y1 + y3 + 1), y1 + y3 - 1)
            + np.where(np.greater_equal(y5, -1), y8 / (y10 + y9), -y10 + y9)
            + np.where(np.less_equal(y5, 1), y8 / (-y5 + y7 + 1), y5 + y7 - 1)
        )

    def _df(t):
        y0 = _rt.hypot(1, t)
        y1 = y0 + 1
        y2 = 0.29389262614623657 * t
        y3 = 0.30901699437494745 * t
        # hi + lo = -0.95105651629515357212 (the rounding of hi added back)
        y4 = (y3 - 0.95105651629515353) - 4.0934500900087295e-17
        y5 = _rt.hypot(0.30901699437494745, y4)
        y6 = -y2 + y5 + 1
        y7 = 0.018237254218789432 * t
        y8 = y4 / y5
        y9 = t**2
        y10 = 0.0091186271093947162 * y9
        y11 = 0.47552825814757677 * t
        y12 = 0.80901699437494745 * t
        # hi + lo = -0.58778525229247312917 (the rounding of hi added back)
        y13 = (y12 - 0.58778525229247314) + 7.9347508381900201e-18
        y14 = _rt.hypot(0.80901699437494745, y13)
        y15 = -y11 + y14 + 1
        y16 = 0.85676274578121059 * t
        y17 = y13 / y14
        y18 = 0.42838137289060529 * y9
        # hi + lo = 0.95105651629515357212 (the rounding of hi added back)
        y19 = (y3 + 0.95105651629515353) + 4.0934500900087295e-17
        y20 = _rt.hypot(0.30901699437494745, y19)
        y21 = y2 + y20 + 1
        y22 = y19 / y20
        # hi + lo = 0.58778525229247312917 (the rounding of hi added back)
        y23 = (y12 + 0.58778525229247314) - 7.9347508381900201e-18
        y24 = _rt.hypot(0.80901699437494745, y23)
        y25 = y11 + y24 + 1
        y26 = y23 / y24
        # hi + lo = 0.47552825814757678606 (the rounding of hi added back)
        # hi + lo = -0.47552825814757678606 (the rounding of hi added back)
        # hi + lo = -0.29389262614623656458 (the rounding of hi added back)
        # hi + lo = 0.29389262614623656458 (the rounding of hi added back)
        return (
            -(t**3) / (y0 * y1**2)
            + 2 * t / y1
            + np.where(
                np.less_equal(y11, 1),
                y16 / y15
                + y18
                * ((-0.80901699437494745 * y17 + 0.47552825814757677) + 2.0467250450043648e-17)
                / y15**2,
                (0.80901699437494745 * y17 + 0.47552825814757677) + 2.0467250450043648e-17,
            )
            + np.where(
                np.greater_equal(y11, -1),
                y16 / y25
                + y18
                * ((-0.80901699437494745 * y26 - 0.47552825814757677) - 2.0467250450043648e-17)
                / y25**2,
                (0.80901699437494745 * y26 - 0.47552825814757677) - 2.0467250450043648e-17,
            )
            + np.where(
                np.greater_equal(y2, -1),
                y10
                * ((-0.30901699437494745 * y22 - 0.29389262614623657) + 3.9673754190950101e-18)
                / y21**2
                + y7 / y21,
                (0.30901699437494745 * y22 - 0.29389262614623657) + 3.9673754190950101e-18,
            )
            + np.where(
                np.less_equal(y2, 1),
                y10
                * ((-0.30901699437494745 * y8 + 0.29389262614623657) - 3.9673754190950101e-18)
                / y6**2
                + y7 / y6,
                (0.30901699437494745 * y8 + 0.29389262614623657) - 3.9673754190950101e-18,
            )
        )

    return _rt.convex_root(_f, _df, target, start)


def _convex_root__n6_phi(target, start, phi):
    # the root t > 0 of f(t) = target shared by the kernels below (Newton's method from start)
    def _f(t):
        y0 = t**2
        y1 = np.sin(phi)
        y2 = np.cos(phi)
        y3 = t * y1
        y4 = _rt.hypot(y2 + y3, y1)
        y5 = y2 * y3
        y6 = y5 + 1
        y7 = (1 / 2) * y1
        y8 = 0.8660254037844386 * y2 + y7
        y9 = 0.8660254037844386 * y1
        y10 = (1 / 2) * y2
        y11 = t * y8
        y12 = _rt.hypot(y8, y10 + y11 - y9)
        y13 = y11 * ((1 / 2) * y2 - y9)
        y14 = y13 + 1
        y15 = -0.8660254037844386 * y2 + y7
        y16 = -y15
        y17 = y10 + y9
        y18 = t * y16
        y19 = y17 * y18
        y20 = _rt.hypot(y15, y17 - y18)
        return (
            2 * np.where(np.greater_equal(y5, -1), y0 * y1**4 / (y4 + y6), y4 - y6)
            + 2 * np.where(np.less_equal(y19, 1), y0 * y16**4 / (-y19 + y20 + 1), y19 + y20 - 1)
            + 2 * np.where(np.greater_equal(y13, -1), y0 * y8**4 / (y12 + y14), y12 - y14)
        )

    def _df(t):
        y0 = np.cos(phi)
        y1 = np.sin(phi)
        y2 = t * y1
        y3 = y0 * y2
        y4 = y0 + y2
        y5 = _rt.hypot(y4, y1)
        y6 = y3 + y5 + 1
        y7 = y1**4
        y8 = 2 * t
        y9 = t**2
        y10 = y0 * y1
        y11 = y1 * y4 / y5
        y12 = (1 / 2) * y1
        y13 = 0.8660254037844386 * y0 + y12
        y14 = y13**4
        y15 = 0.8660254037844386 * y1
        y16 = (1 / 2) * y0 - y15
        y17 = t * y13
        y18 = y16 * y17
        y19 = (1 / 2) * y0
        y20 = -y15 + y17 + y19
        y21 = _rt.hypot(y13, y20)
        y22 = y18 + y21 + 1
        y23 = y13 * y16
        y24 = y13 * y20 / y21
        y25 = -0.8660254037844386 * y0 + y12
        y26 = -y25
        y27 = y26**4
        y28 = y15 + y19
        y29 = t * y26
        y30 = y28 * y29
        y31 = y28 - y29
        y32 = _rt.hypot(y25, y31)
        y33 = -y30 + y32 + 1
        y34 = y26 * y28
        y35 = y25 * y31 / y32
        return (
            2
            * np.where(
                np.greater_equal(y18, -1),
                y14 * y8 / y22 + y14 * y9 * (-y23 - y24) / y22**2,
                -y23 + y24,
            )
            + 2
            * np.where(
                np.less_equal(y30, 1), y27 * y8 / y33 + y27 * y9 * (y34 - y35) / y33**2, y34 + y35
            )
            + 2
            * np.where(
                np.greater_equal(y3, -1), y7 * y8 / y6 + y7 * y9 * (-y10 - y11) / y6**2, -y10 + y11
            )
        )

    return _rt.convex_root(_f, _df, target, start)


def _convex_root__n6(target, start):
    # the root t > 0 of f(t) = target shared by the kernels below (Newton's method from start)
    def _f(t):
        y0 = t**2
        y1 = 0.4330127018922193 * t
        y2 = (1 / 2) * t
        # hi + lo = -0.86602540378443864676 (the rounding of hi added back)
        y3 = _rt.hypot(1 / 2, (y2 - 0.8660254037844386) - 5.0175421109034514e-17)
        y4 = (1 / 16) * y0
        y5 = 1.7320508075688772 * t
        # hi + lo = 0.86602540378443864676 (the rounding of hi added back)
        y6 = _rt.hypot(1 / 2, (y2 + 0.8660254037844386) + 5.0175421109034514e-17)
        y7 = y1 + 1
        return (
            2 * y0 / (_rt.hypot(1, t) + 1)
            + 2 * np.where(np.greater_equal(y5, -4), y4 / (y6 + y7), y6 - y7)
            + 2 * np.where(np.less_equal(y5, 4), y4 / (-y1 + y3 + 1), y1 + y3 - 1)
        )

    def _df(t):
        y0 = _rt.hypot(1, t)
        y1 = y0 + 1
        y2 = 0.4330127018922193 * t
        y3 = (1 / 2) * t
        # hi + lo = -0.86602540378443864676 (the rounding of hi added back)
        y4 = (y3 - 0.8660254037844386) - 5.0175421109034514e-17
        y5 = _rt.hypot(1 / 2, y4)
        y6 = -y2 + y5 + 1
        y7 = (1 / 8) * t
        y8 = (1 / 2) * y4 / y5
        y9 = (1 / 16) * t**2
        y10 = 1.7320508075688772 * t
        # hi + lo = 0.86602540378443864676 (the rounding of hi added back)
        y11 = (y3 + 0.8660254037844386) + 5.0175421109034514e-17
        y12 = _rt.hypot(1 / 2, y11)
        y13 = y12 + y2 + 1
        y14 = (1 / 2) * y11 / y12
        # hi + lo = -0.43301270189221932338 (the rounding of hi added back)
        # hi + lo = 0.43301270189221932338 (the rounding of hi added back)
        return (
            -2 * t**3 / (y0 * y1**2)
            + 4 * t / y1
            + 2
            * np.where(
                np.greater_equal(y10, -4),
                y7 / y13 + y9 * ((-y14 - 0.4330127018922193) - 2.5087710554517257e-17) / y13**2,
                (y14 - 0.4330127018922193) - 2.5087710554517257e-17,
            )
            + 2
            * np.where(
                np.less_equal(y10, 4),
                y7 / y6 + y9 * ((-y8 + 0.4330127018922193) + 2.5087710554517257e-17) / y6**2,
                (y8 + 0.4330127018922193) + 2.5087710554517257e-17,
            )
        )

    return _rt.convex_root(_f, _df, target, start)


def _convex_root__n7_phi(target, start, phi):
    # the root t > 0 of f(t) = target shared by the kernels below (Newton's method from start)
    def _f(t):
        y0 = t**2
        y1 = np.sin(phi)
        y2 = np.cos(phi)
        y3 = t * y1
        y4 = _rt.hypot(y2 + y3, y1)
        y5 = y2 * y3
        y6 = y5 + 1
        y7 = 0.22252093395631439 * y1
        y8 = 0.97492791218182362 * y2 + y7
        y9 = 0.97492791218182362 * y1
        y10 = 0.22252093395631439 * y2
        y11 = t * y8
        y12 = _rt.hypot(y8, y10 + y11 - y9)
        y13 = y11 * (0.22252093395631439 * y2 - y9)
        y14 = y13 + 1
        y15 = 0.62348980185873348 * y1
        y16 = y15 + 0.7818314824680298 * y2
        y17 = 0.7818314824680298 * y1
        y18 = 0.62348980185873348 * y2
        y19 = t * y16
        y20 = _rt.hypot(y16, -y17 + y18 + y19)
        y21 = y19 * (-y17 + 0.62348980185873348 * y2)
        y22 = y21 + 1
        y23 = 0.90096886790241915 * y1
        y24 = 0.43388373911755812 * y2 + y23
        y25 = 0.43388373911755812 * y1
        y26 = 0.90096886790241915 * y2
        y27 = t * y24
        y28 = _rt.hypot(y24, -y25 + y26 + y27)
        y29 = y27 * (0.90096886790241915 * y2 - y25)
        y30 = y29 + 1
        y31 = -0.43388373911755812 * y2 + y23
        y32 = -y31
        y33 = y25 + y26
        y34 = t * y32
        y35 = y33 * y34
        y36 = _rt.hypot(y31, y33 - y34)
        y37 = y15 - 0.7818314824680298 * y2
        y38 = -y37
        y39 = y17 + y18
        y40 = t * y38
        y41 = y39 * y40
        y42 = _rt.hypot(y37, y39 - y40)
        y43 = -0.97492791218182362 * y2 + y7
        y44 = -y43
        y45 = y10 + y9
        y46 = t * y44
        y47 = y45 * y46
        y48 = _rt.hypot(y43, y45 - y46)
        return (
            np.where(np.greater_equal(y5, -1), y0 * y1**4 / (y4 + y6), y4 - y6)
            + np.where(np.greater_equal(y21, -1), y0 * y16**4 / (y20 + y22), y20 - y22)
            + np.where(np.greater_equal(y29, -1), y0 * y24**4 / (y28 + y30), y28 - y30)
            + np.where(np.less_equal(y35, 1), y0 * y32**4 / (-y35 + y36 + 1), y35 + y36 - 1)
            + np.where(np.less_equal(y41, 1), y0 * y38**4 / (-y41 + y42 + 1), y41 + y42 - 1)
            + np.where(np.less_equal(y47, 1), y0 * y44**4 / (-y47 + y48 + 1), y47 + y48 - 1)
            + np.where(np.greater_equal(y13, -1), y0 * y8**4 / (y12 + y14), y12 - y14)
        )

    def _df(t):
        y0 = np.cos(phi)
        y1 = np.sin(phi)
        y2 = t * y1
        y3 = y0 * y2
        y4 = y0 + y2
        y5 = _rt.hypot(y4, y1)
        y6 = y3 + y5 + 1
        y7 = y1**4
        y8 = 2 * t
        y9 = t**2
        y10 = y0 * y1
        y11 = y1 * y4 / y5
        y12 = 0.22252093395631439 * y1
        y13 = 0.97492791218182362 * y0 + y12
        y14 = y13**4
        y15 = 0.97492791218182362 * y1
        y16 = 0.22252093395631439 * y0 - y15
        y17 = t * y13
        y18 = y16 * y17
        y19 = 0.22252093395631439 * y0
        y20 = -y15 + y17 + y19
        y21 = _rt.hypot(y13, y20)
        y22 = y18 + y21 + 1
        y23 = y13 * y16
        y24 = y13 * y20 / y21
        y25 = 0.62348980185873348 * y1
        y26 = 0.7818314824680298 * y0 + y25
        y27 = y26**4
        y28 = 0.7818314824680298 * y1
        y29 = 0.62348980185873348 * y0 - y28
        y30 = t * y26
        y31 = y29 * y30
        y32 = 0.62348980185873348 * y0
        y33 = -y28 + y30 + y32
        y34 = _rt.hypot(y26, y33)
        y35 = y31 + y34 + 1
        y36 = y26 * y29
        y37 = y26 * y33 / y34
        y38 = 0.90096886790241915 * y1
        y39 = 0.43388373911755812 * y0 + y38
        y40 = y39**4
        y41 = 0.43388373911755812 * y1
        y42 = 0.90096886790241915 * y0 - y41
        y43 = t * y39
        y44 = y42 * y43
        y45 = 0.90096886790241915 * y0
        y46 = -y41 + y43 + y45
        y47 = _rt.hypot(y39, y46)
        y48 = y44 + y47 + 1
        y49 = y39 * y42
        y50 = y39 * y46 / y47
        y51 = -0.43388373911755812 * y0 + y38
        y52 = -y51
        y53 = y52**4
        y54 = y41 + y45
        y55 = t * y52
        y56 = y54 * y55
        y57 = y54 - y55
        y58 = _rt.hypot(y51, y57)
        y59 = -y56 + y58 + 1
        y60 = y52 * y54
        y61 = y51 * y57 / y58
        y62 = -0.7818314824680298 * y0 + y25
        y63 = -y62
        y64 = y63**4
        y65 = y28 + y32
        y66 = t * y63
        y67 = y65 * y66
        y68 = y65 - y66
        y69 = _rt.hypot(y62, y68)
        y70 = -y67 + y69 + 1
        y71 = y63 * y65
        y72 = y62 * y68 / y69
        y73 = -0.97492791218182362 * y0 + y12
        y74 = -y73
        y75 = y74**4
        y76 = y15 + y19
        y77 = t * y74
        y78 = y76 * y77
        y79 = y76 - y77
        y80 = _rt.hypot(y73, y79)
        y81 = -y78 + y80 + 1
        y82 = y74 * y76
        y83 = y73 * y79 / y80
        return (
            np.where(
                np.greater_equal(y18, -1),
                y14 * y8 / y22 + y14 * y9 * (-y23 - y24) / y22**2,
                -y23 + y24,
            )
            + np.where(
                np.greater_equal(y31, -1),
                y27 * y8 / y35 + y27 * y9 * (-y36 - y37) / y35**2,
                -y36 + y37,
            )
            + np.where(
                np.greater_equal(y44, -1),
                y40 * y8 / y48 + y40 * y9 * (-y49 - y50) / y48**2,
                -y49 + y50,
            )
            + np.where(
                np.less_equal(y56, 1), y53 * y8 / y59 + y53 * y9 * (y60 - y61) / y59**2, y60 + y61
            )
            + np.where(
                np.greater_equal(y3, -1), y7 * y8 / y6 + y7 * y9 * (-y10 - y11) / y6**2, -y10 + y11
            )
            + np.where(
                np.less_equal(y67, 1), y64 * y8 / y70 + y64 * y9 * (y71 - y72) / y70**2, y71 + y72
            )
            + np.where(
                np.less_equal(y78, 1), y75 * y8 / y81 + y75 * y9 * (y82 - y83) / y81**2, y82 + y83
            )
        )

    return _rt.convex_root(_f, _df, target, start)


def _convex_root__n7(target, start):
    # the root t > 0 of f(t) = target shared by the kernels below (Newton's method from start)
    def _f(t):
        y0 = t**2
        y1 = 0.48746395609091181 * t
        y2 = 0.62348980185873348 * t
        # hi + lo = -0.78183148246802980871 (the rounding of hi added back)
        y3 = _rt.hypot((y2 - 0.7818314824680298) - 5.0743203625828678e-18, 0.62348980185873348)
        y4 = 0.1511184245340404 * y0
        y5 = 0.3909157412340149 * t
        y6 = 0.90096886790241915 * t
        # hi + lo = -0.43388373911755812048 (the rounding of hi added back)
        y7 = _rt.hypot((y6 - 0.43388373911755812) - 7.4071890789466767e-20, 0.90096886790241915)
        y8 = 0.65892978418482751 * y0
        y9 = 0.21694186955877906 * t
        y10 = 0.22252093395631439 * t
        # hi + lo = -0.97492791218182360702 (the rounding of hi added back)
        y11 = _rt.hypot((y10 - 0.97492791218182362) + 1.2323837650624249e-17, 0.22252093395631439)
        y12 = 0.002451791281132128 * y0
        # hi + lo = 0.97492791218182360702 (the rounding of hi added back)
        y13 = _rt.hypot((y10 + 0.97492791218182362) - 1.2323837650624249e-17, 0.22252093395631439)
        y14 = y9 + 1
        # hi + lo = 0.43388373911755812048 (the rounding of hi added back)
        y15 = _rt.hypot((y6 + 0.43388373911755812) + 7.4071890789466767e-20, 0.90096886790241915)
        y16 = y5 + 1
        # hi + lo = 0.78183148246802980871 (the rounding of hi added back)
        y17 = _rt.hypot((y2 + 0.7818314824680298) + 5.0743203625828678e-18, 0.62348980185873348)
        y18 = y1 + 1
        return (
            y0 / (_rt.hypot(1, t) + 1)
            + np.where(np.greater_equal(y9, -1), y12 / (y13 + y14), y13 - y14)
            + np.where(np.less_equal(y9, 1), y12 / (y11 - y9 + 1), y11 + y9 - 1)
            + np.where(np.greater_equal(y1, -1), y4 / (y17 + y18), y17 - y18)
            + np.where(np.less_equal(y1, 1), y4 / (-y1 + y3 + 1), y1 + y3 - 1)
            + np.where(np.greater_equal(y5, -1), y8 / (y15 + y16), y15 - y16)
            + np.where(np.less_equal(y5, 1), y8 / (-y5 + y7 + 1), y5 + y7 - 1)
        )

    def _df(t):
        y0 = _rt.hypot(1, t)
        y1 = y0 + 1
        y2 = 0.21694186955877906 * t
        y3 = 0.22252093395631439 * t
        # hi + lo = -0.97492791218182360702 (the rounding of hi added back)
        y4 = (y3 - 0.97492791218182362) + 1.2323837650624249e-17
        y5 = _rt.hypot(y4, 0.22252093395631439)
        y6 = -y2 + y5 + 1
        y7 = 0.0049035825622642561 * t
        y8 = y4 / y5
        y9 = t**2
        y10 = 0.002451791281132128 * y9
        y11 = 0.3909157412340149 * t
        y12 = 0.90096886790241915 * t
        # hi + lo = -0.43388373911755812048 (the rounding of hi added back)
        y13 = (y12 - 0.43388373911755812) - 7.4071890789466767e-20
        y14 = _rt.hypot(y13, 0.90096886790241915)
        y15 = -y11 + y14 + 1
        y16 = 1.317859568369655 * t
        y17 = y13 / y14
        y18 = 0.65892978418482751 * y9
        y19 = 0.48746395609091181 * t
        y20 = 0.62348980185873348 * t
        # hi + lo = -0.78183148246802980871 (the rounding of hi added back)
        y21 = (y20 - 0.7818314824680298) - 5.0743203625828678e-18
        y22 = _rt.hypot(y21, 0.62348980185873348)
        y23 = -y19 + y22 + 1
        y24 = 0.30223684906808079 * t
        y25 = y21 / y22
        y26 = 0.1511184245340404 * y9
        # hi + lo = 0.97492791218182360702 (the rounding of hi added back)
        y27 = (y3 + 0.97492791218182362) - 1.2323837650624249e-17
        y28 = _rt.hypot(y27, 0.22252093395631439)
        y29 = y2 + y28 + 1
        y30 = y27 / y28
        # hi + lo = 0.78183148246802980871 (the rounding of hi added back)
        y31 = (y20 + 0.7818314824680298) + 5.0743203625828678e-18
        y32 = _rt.hypot(y31, 0.62348980185873348)
        y33 = y19 + y32 + 1
        y34 = y31 / y32
        # hi + lo = 0.43388373911755812048 (the rounding of hi added back)
        y35 = (y12 + 0.43388373911755812) + 7.4071890789466767e-20
        y36 = _rt.hypot(y35, 0.90096886790241915)
        y37 = y11 + y36 + 1
        y38 = y35 / y36
        # hi + lo = 0.39091574123401490435 (the rounding of hi added back)
        # hi + lo = -0.39091574123401490435 (the rounding of hi added back)
        # hi + lo = 0.48746395609091180351 (the rounding of hi added back)
        # hi + lo = -0.48746395609091180351 (the rounding of hi added back)
        # hi + lo = -0.21694186955877906024 (the rounding of hi added back)
        # hi + lo = 0.21694186955877906024 (the rounding of hi added back)
        return (
            -(t**3) / (y0 * y1**2)
            + 2 * t / y1
            + np.where(
                np.less_equal(y11, 1),
                y16 / y15
                + y18
                * ((-0.90096886790241915 * y17 + 0.3909157412340149) + 2.5371601812914339e-18)
                / y15**2,
                (0.90096886790241915 * y17 + 0.3909157412340149) + 2.5371601812914339e-18,
            )
            + np.where(
                np.greater_equal(y11, -1),
                y16 / y37
                + y18
                * ((-0.90096886790241915 * y38 - 0.3909157412340149) - 2.5371601812914339e-18)
                / y37**2,
                (0.90096886790241915 * y38 - 0.3909157412340149) - 2.5371601812914339e-18,
            )
            + np.where(
                np.less_equal(y19, 1),
                y24 / y23
                + y26
                * ((-0.62348980185873348 * y25 + 0.48746395609091181) - 6.1619188253121246e-18)
                / y23**2,
                (0.62348980185873348 * y25 + 0.48746395609091181) - 6.1619188253121246e-18,
            )
            + np.where(
                np.greater_equal(y19, -1),
                y24 / y33
                + y26
                * ((-0.62348980185873348 * y34 - 0.48746395609091181) + 6.1619188253121246e-18)
                / y33**2,
                (0.62348980185873348 * y34 - 0.48746395609091181) + 6.1619188253121246e-18,
            )
            + np.where(
                np.greater_equal(y2, -1),
                y10
                * ((-0.22252093395631439 * y30 - 0.21694186955877906) - 3.7035945394733383e-20)
                / y29**2
                + y7 / y29,
                (0.22252093395631439 * y30 - 0.21694186955877906) - 3.7035945394733383e-20,
            )
            + np.where(
                np.less_equal(y2, 1),
                y10
                * ((-0.22252093395631439 * y8 + 0.21694186955877906) + 3.7035945394733383e-20)
                / y6**2
                + y7 / y6,
                (0.22252093395631439 * y8 + 0.21694186955877906) + 3.7035945394733383e-20,
            )
        )

    return _rt.convex_root(_f, _df, target, start)


def _convex_root__n8_phi(target, start, phi):
    # the root t > 0 of f(t) = target shared by the kernels below (Newton's method from start)
    def _f(t):
        y0 = t**2
        y1 = np.sin(phi)
        y2 = np.cos(phi)
        y3 = t * y1
        y4 = _rt.hypot(y2 + y3, y1)
        y5 = y2 * y3
        y6 = y5 + 1
        y7 = _rt.hypot(t * y2 - y1, y2)
        y8 = 0.70710678118654757 * y1
        y9 = 0.70710678118654757 * y2
        y10 = y8 + y9
        y11 = t * y10
        y12 = _rt.hypot(y10, y11 - y8 + y9)
        y13 = -0.70710678118654757 * y2 + y8
        y14 = -y13
        y15 = y11 * y14
        y16 = y15 + 1
        y17 = _rt.hypot(y13, t * y14 - y10)
        return (
            2 * np.where(np.greater_equal(y5, -1), y0 * y1**4 / (y4 + y6), y4 - y6)
            + 2 * np.where(np.greater_equal(y15, -1), y0 * y10**4 / (y12 + y16), y12 - y16)
            + 2 * np.where(np.less_equal(y15, 1), y0 * y14**4 / (-y15 + y17 + 1), y15 + y17 - 1)
            + 2 * np.where(np.less_equal(y5, 1), y0 * y2**4 / (-y5 + y7 + 1), y5 + y7 - 1)
        )

    def _df(t):
        y0 = np.cos(phi)
        y1 = np.sin(phi)
        y2 = t * y1
        y3 = y0 * y2
        y4 = y0 + y2
        y5 = _rt.hypot(y4, y1)
        y6 = y3 + y5 + 1
        y7 = y1**4
        y8 = 2 * t
        y9 = t**2
        y10 = y0 * y1
        y11 = y1 * y4 / y5
        y12 = -y10
        y13 = t * y0 - y1
        y14 = _rt.hypot(y13, y0)
        y15 = y14 - y3 + 1
        y16 = y0**4
        y17 = y0 * y13 / y14
        y18 = 0.70710678118654757 * y1
        y19 = 0.70710678118654757 * y0
        y20 = y18 + y19
        y21 = y20**4
        y22 = -0.70710678118654757 * y0 + y18
        y23 = -y22
        y24 = t * y20
        y25 = y23 * y24
        y26 = -y18 + y19 + y24
        y27 = _rt.hypot(y20, y26)
        y28 = y25 + y27 + 1
        y29 = y20 * y23
        y30 = y20 * y26 / y27
        y31 = y23**4
        y32 = -t * y23 + y20
        y33 = _rt.hypot(y22, y32)
        y34 = -y25 + y33 + 1
        y35 = y22 * y32 / y33
        return (
            2
            * np.where(
                np.less_equal(y3, 1), y16 * y8 / y15 + y16 * y9 * (-y12 - y17) / y15**2, y10 + y17
            )
            + 2
            * np.where(
                np.greater_equal(y25, -1),
                y21 * y8 / y28 + y21 * y9 * (-y29 - y30) / y28**2,
                -y29 + y30,
            )
            + 2
            * np.where(
                np.less_equal(y25, 1), y31 * y8 / y34 + y31 * y9 * (y29 - y35) / y34**2, y29 + y35
            )
            + 2
            * np.where(
                np.greater_equal(y3, -1), y7 * y8 / y6 + y7 * y9 * (-y10 - y11) / y6**2, y11 + y12
            )
        )

    return _rt.convex_root(_f, _df, target, start)


def _convex_root__n8(target, start):
    # the root t > 0 of f(t) = target shared by the kernels below (Newton's method from start)
    def _f(t):
        y0 = t**2
        y1 = (1 / 2) * t
        y2 = 0.70710678118654757 * t
        # hi + lo = -0.70710678118654752440 (the rounding of hi added back)
        y3 = _rt.hypot(0.70710678118654757, (y2 - 0.70710678118654757) + 4.8336466567264567e-17)
        y4 = (1 / 4) * y0
        # hi + lo = 0.70710678118654752440 (the rounding of hi added back)
        y5 = _rt.hypot(0.70710678118654757, (y2 + 0.70710678118654757) - 4.8336466567264567e-17)
        y6 = y1 + 1
        return (
            2 * y0 / (_rt.hypot(1, t) + 1)
            + 2 * np.where(np.greater_equal(t, -2), y4 / (y5 + y6), y5 - y6)
            + 2 * np.where(np.less_equal(t, 2), y4 / (-y1 + y3 + 1), y1 + y3 - 1)
        )

    def _df(t):
        y0 = _rt.hypot(1, t)
        y1 = y0 + 1
        y2 = (1 / 2) * t
        y3 = 0.70710678118654757 * t
        # hi + lo = -0.70710678118654752440 (the rounding of hi added back)
        y4 = (y3 - 0.70710678118654757) + 4.8336466567264567e-17
        y5 = _rt.hypot(0.70710678118654757, y4)
        y6 = -y2 + y5 + 1
        y7 = 0.70710678118654757 * y4 / y5
        y8 = (1 / 4) * t**2
        # hi + lo = 0.70710678118654752440 (the rounding of hi added back)
        y9 = (y3 + 0.70710678118654757) - 4.8336466567264567e-17
        y10 = _rt.hypot(0.70710678118654757, y9)
        y11 = y10 + y2 + 1
        y12 = 0.70710678118654757 * y9 / y10
        return (
            -2 * t**3 / (y0 * y1**2)
            + 4 * t / y1
            + 2
            * np.where(
                np.greater_equal(t, -2), y2 / y11 + y8 * (-y12 - 1 / 2) / y11**2, y12 - 1 / 2
            )
            + 2 * np.where(np.less_equal(t, 2), y2 / y6 + y8 * (1 / 2 - y7) / y6**2, y7 + 1 / 2)
        )

    return _rt.convex_root(_f, _df, target, start)


def _convex_root__n10_phi(target, start, phi):
    # the root t > 0 of f(t) = target shared by the kernels below (Newton's method from start)
    def _f(t):
        y0 = t**2
        y1 = np.sin(phi)
        y2 = np.cos(phi)
        y3 = t * y1
        y4 = _rt.hypot(y2 + y3, y1)
        y5 = y2 * y3
        y6 = y5 + 1
        y7 = 0.30901699437494745 * y1
        y8 = 0.95105651629515353 * y2 + y7
        y9 = 0.95105651629515353 * y1
        y10 = 0.30901699437494745 * y2
        y11 = t * y8
        y12 = _rt.hypot(y8, y10 + y11 - y9)
        y13 = y11 * (0.30901699437494745 * y2 - y9)
        y14 = y13 + 1
        y15 = 0.80901699437494745 * y1
        y16 = y15 + 0.58778525229247314 * y2
        y17 = 0.58778525229247314 * y1
        y18 = 0.80901699437494745 * y2
        y19 = t * y16
        y20 = _rt.hypot(y16, -y17 + y18 + y19)
        y21 = y19 * (-y17 + 0.80901699437494745 * y2)
        y22 = y21 + 1
        y23 = y15 - 0.58778525229247314 * y2
        y24 = -y23
        y25 = y17 + y18
        y26 = t * y24
        y27 = y25 * y26
        y28 = _rt.hypot(y23, y25 - y26)
        y29 = -0.95105651629515353 * y2 + y7
        y30 = -y29
        y31 = y10 + y9
        y32 = t * y30
        y33 = y31 * y32
        y34 = _rt.hypot(y29, y31 - y32)
        return (
            2 * np.where(np.greater_equal(y5, -1), y0 * y1**4 / (y4 + y6), y4 - y6)
            + 2 * np.where(np.greater_equal(y21, -1), y0 * y16**4 / (y20 + y22), y20 - y22)
            + 2 * np.where(np.less_equal(y27, 1), y0 * y24**4 / (-y27 + y28 + 1), y27 + y28 - 1)
            + 2 * np.where(np.less_equal(y33, 1), y0 * y30**4 / (-y33 + y34 + 1), y33 + y34 - 1)
            + 2 * np.where(np.greater_equal(y13, -1), y0 * y8**4 / (y12 + y14), y12 - y14)
        )

    def _df(t):
        y0 = np.cos(phi)
        y1 = np.sin(phi)
        y2 = t * y1
        y3 = y0 * y2
        y4 = y0 + y2
        y5 = _rt.hypot(y4, y1)
        y6 = y3 + y5 + 1
        y7 = y1**4
        y8 = 2 * t
        y9 = t**2
        y10 = y0 * y1
        y11 = y1 * y4 / y5
        y12 = 0.30901699437494745 * y1
        y13 = 0.95105651629515353 * y0 + y12
        y14 = y13**4
        y15 = 0.95105651629515353 * y1
        y16 = 0.30901699437494745 * y0 - y15
        y17 = t * y13
        y18 = y16 * y17
        y19 = 0.30901699437494745 * y0
        y20 = -y15 + y17 + y19
        y21 = _rt.hypot(y13, y20)
        y22 = y18 + y21 + 1
        y23 = y13 * y16
        y24 = y13 * y20 / y21
        y25 = 0.80901699437494745 * y1
        y26 = 0.58778525229247314 * y0 + y25
        y27 = y26**4
        y28 = 0.58778525229247314 * y1
        y29 = 0.80901699437494745 * y0 - y28
        y30 = t * y26
        y31 = y29 * y30
        y32 = 0.80901699437494745 * y0
        y33 = -y28 + y30 + y32
        y34 = _rt.hypot(y26, y33)
        y35 = y31 + y34 + 1
        y36 = y26 * y29
        y37 = y26 * y33 / y34
        y38 = -0.58778525229247314 * y0 + y25
        y39 = -y38
        y40 = y39**4
        y41 = y28 + y32
        y42 = t * y39
        y43 = y41 * y42
        y44 = y41 - y42
        y45 = _rt.hypot(y38, y44)
        y46 = -y43 + y45 + 1
        y47 = y39 * y41
        y48 = y38 * y44 / y45
        y49 = -0.95105651629515353 * y0 + y12
        y50 = -y49
        y51 = y50**4
        y52 = y15 + y19
        y53 = t * y50
        y54 = y52 * y53
        y55 = y52 - y53
        y56 = _rt.hypot(y49, y55)
        y57 = -y54 + y56 + 1
        y58 = y50 * y52
        y59 = y49 * y55 / y56
        return (
            2
            * np.where(
                np.greater_equal(y18, -1),
                y14 * y8 / y22 + y14 * y9 * (-y23 - y24) / y22**2,
                -y23 + y24,
            )
            + 2
            * np.where(
                np.greater_equal(y31, -1),
                y27 * y8 / y35 + y27 * y9 * (-y36 - y37) / y35**2,
                -y36 + y37,
            )
            + 2
            * np.where(
                np.less_equal(y43, 1), y40 * y8 / y46 + y40 * y9 * (y47 - y48) / y46**2, y47 + y48
            )
            + 2
            * np.where(
                np.less_equal(y54, 1), y51 * y8 / y57 + y51 * y9 * (y58 - y59) / y57**2, y58 + y59
            )
            + 2
            * np.where(
                np.greater_equal(y3, -1), y7 * y8 / y6 + y7 * y9 * (-y10 - y11) / y6**2, -y10 + y11
            )
        )

    return _rt.convex_root(_f, _df, target, start)


def _convex_root__n10(target, start):
    # the root t > 0 of f(t) = target shared by the kernels below (Newton's method from start)
    def _f(t):
        y0 = t**2
        y1 = 0.47552825814757677 * t
        y2 = 0.80901699437494745 * t
        # hi + lo = -0.58778525229247312917 (the rounding of hi added back)
        y3 = _rt.hypot(0.80901699437494745, (y2 - 0.58778525229247314) + 7.9347508381900201e-18)
        y4 = 0.42838137289060529 * y0
        y5 = 0.29389262614623657 * t
        y6 = 0.30901699437494745 * t
        # hi + lo = -0.95105651629515357212 (the rounding of hi added back)
        y7 = _rt.hypot(0.30901699437494745, (y6 - 0.95105651629515353) - 4.0934500900087295e-17)
        y8 = 0.0091186271093947162 * y0
        # hi + lo = 0.95105651629515357212 (the rounding of hi added back)
        y9 = _rt.hypot(0.30901699437494745, (y6 + 0.95105651629515353) + 4.0934500900087295e-17)
        y10 = y5 + 1
        # hi + lo = 0.58778525229247312917 (the rounding of hi added back)
        y11 = _rt.hypot(0.80901699437494745, (y2 + 0.58778525229247314) - 7.9347508381900201e-18)
        y12 = y1 + 1
        return (
            2 * y0 / (_rt.hypot(1, t) + 1)
            + 2 * np.where(np.greater_equal(y1, -1), y4 / (y11 + y12), y11 - y12)
            + 2 * np.where(np.less_equal(y1, 1), y4 / (-y1 + y3 + 1), y1 + y3 - 1)
            + 2 * np.where(np.greater_equal(y5, -1), y8 / (y10 + y9), -y10 + y9)
            + 2 * np.where(np.less_equal(y5, 1), y8 / (-y5 + y7 + 1), y5 + y7 - 1)
        )

    def _df(t):
        y0 = _rt.hypot(1, t)
        y1 = y0 + 1
        y2 = 0.29389262614623657 * t
        y3 = 0.30901699437494745 * t
        # hi + lo = -0.95105651629515357212 (the rounding of hi added back)
        y4 = (y3 - 0.95105651629515353) - 4.0934500900087295e-17
        y5 = _rt.hypot(0.30901699437494745, y4)
        y6 = -y2 + y5 + 1
        y7 = 0.018237254218789432 * t
        y8 = y4 / y5
        y9 = t**2
        y10 = 0.0091186271093947162 * y9
        y11 = 0.47552825814757677 * t
        y12 = 0.80901699437494745 * t
        # hi + lo = -0.58778525229247312917 (the rounding of hi added back)
        y13 = (y12 - 0.58778525229247314) + 7.9347508381900201e-18
        y14 = _rt.hypot(0.80901699437494745, y13)
        y15 = -y11 + y14 + 1
        y16 = 0.85676274578121059 * t
        y17 = y13 / y14
        y18 = 0.42838137289060529 * y9
        # hi + lo = 0.95105651629515357212 (the rounding of hi added back)
        y19 = (y3 + 0.95105651629515353) + 4.0934500900087295e-17
        y20 = _rt.hypot(0.30901699437494745, y19)
        y21 = y2 + y20 + 1
        y22 = y19 / y20
        # hi + lo = 0.58778525229247312917 (the rounding of hi added back)
        y23 = (y12 + 0.58778525229247314) - 7.9347508381900201e-18
        y24 = _rt.hypot(0.80901699437494745, y23)
        y25 = y11 + y24 + 1
        y26 = y23 / y24
        # hi + lo = 0.47552825814757678606 (the rounding of hi added back)
        # hi + lo = -0.47552825814757678606 (the rounding of hi added back)
        # hi + lo = -0.29389262614623656458 (the rounding of hi added back)
        # hi + lo = 0.29389262614623656458 (the rounding of hi added back)
        return (
            -2 * t**3 / (y0 * y1**2)
            + 4 * t / y1
            + 2
            * np.where(
                np.less_equal(y11, 1),
                y16 / y15
                + y18
                * ((-0.80901699437494745 * y17 + 0.47552825814757677) + 2.0467250450043648e-17)
                / y15**2,
                (0.80901699437494745 * y17 + 0.47552825814757677) + 2.0467250450043648e-17,
            )
            + 2
            * np.where(
                np.greater_equal(y11, -1),
                y16 / y25
                + y18
                * ((-0.80901699437494745 * y26 - 0.47552825814757677) - 2.0467250450043648e-17)
                / y25**2,
                (0.80901699437494745 * y26 - 0.47552825814757677) - 2.0467250450043648e-17,
            )
            + 2
            * np.where(
                np.greater_equal(y2, -1),
                y10
                * ((-0.30901699437494745 * y22 - 0.29389262614623657) + 3.9673754190950101e-18)
                / y21**2
                + y7 / y21,
                (0.30901699437494745 * y22 - 0.29389262614623657) + 3.9673754190950101e-18,
            )
            + 2
            * np.where(
                np.less_equal(y2, 1),
                y10
                * ((-0.30901699437494745 * y8 + 0.29389262614623657) - 3.9673754190950101e-18)
                / y6**2
                + y7 / y6,
                (0.30901699437494745 * y8 + 0.29389262614623657) - 3.9673754190950101e-18,
            )
        )

    return _rt.convex_root(_f, _df, target, start)


def _convex_root__n12_phi(target, start, phi):
    # the root t > 0 of f(t) = target shared by the kernels below (Newton's method from start)
    def _f(t):
        y0 = t**2
        y1 = np.sin(phi)
        y2 = np.cos(phi)
        y3 = t * y1
        y4 = _rt.hypot(y2 + y3, y1)
        y5 = y2 * y3
        y6 = y5 + 1
        y7 = _rt.hypot(t * y2 - y1, y2)
        y8 = 0.8660254037844386 * y2
        y9 = (1 / 2) * y1
        y10 = y8 + y9
        y11 = 0.8660254037844386 * y1
        y12 = (1 / 2) * y2
        y13 = _rt.hypot(y10, t * y10 - y11 + y12)
        y14 = y11 - 1 / 2 * y2
        y15 = -y14
        y16 = t * y15
        y17 = y10 * y16
        y18 = y17 + 1
        y19 = y11 + y12
        y20 = t * y19
        y21 = _rt.hypot(y19, y20 + y8 - y9)
        y22 = -0.8660254037844386 * y2 + y9
        y23 = -y22
        y24 = y20 * y23
        y25 = y24 + 1
        y26 = _rt.hypot(y14, y10 - y16)
        y27 = _rt.hypot(y22, t * y23 - y19)
        return (
            2 * np.where(np.greater_equal(y5, -1), y0 * y1**4 / (y4 + y6), y4 - y6)
            + 2 * np.where(np.greater_equal(y17, -1), y0 * y10**4 / (y13 + y18), y13 - y18)
            + 2 * np.where(np.less_equal(y17, 1), y0 * y15**4 / (-y17 + y26 + 1), y17 + y26 - 1)
            + 2 * np.where(np.greater_equal(y24, -1), y0 * y19**4 / (y21 + y25), y21 - y25)
            + 2 * np.where(np.less_equal(y5, 1), y0 * y2**4 / (-y5 + y7 + 1), y5 + y7 - 1)
            + 2 * np.where(np.less_equal(y24, 1), y0 * y23**4 / (-y24 + y27 + 1), y24 + y27 - 1)
        )

    def _df(t):
        y0 = np.cos(phi)
        y1 = np.sin(phi)
        y2 = t * y1
        y3 = y0 * y2
        y4 = y0 + y2
        y5 = _rt.hypot(y4, y1)
        y6 = y3 + y5 + 1
        y7 = y1**4
        y8 = 2 * t
        y9 = t**2
        y10 = y0 * y1
        y11 = y1 * y4 / y5
        y12 = -y10
        y13 = t * y0 - y1
        y14 = _rt.hypot(y13, y0)
        y15 = y14 - y3 + 1
        y16 = y0**4
        y17 = y0 * y13 / y14
        y18 = 0.8660254037844386 * y0
        y19 = (1 / 2) * y1
        y20 = y18 + y19
        y21 = y20**4
        y22 = 0.8660254037844386 * y1
        y23 = -1 / 2 * y0 + y22
        y24 = -y23
        y25 = t * y24
        y26 = y20 * y25
        y27 = (1 / 2) * y0
        y28 = t * y20 - y22 + y27
        y29 = _rt.hypot(y20, y28)
        y30 = y26 + y29 + 1
        y31 = y20 * y24
        y32 = y20 * y28 / y29
        y33 = y22 + y27
        y34 = y33**4
        y35 = -0.8660254037844386 * y0 + y19
        y36 = -y35
        y37 = t * y33
        y38 = y36 * y37
        y39 = y18 - y19 + y37
        y40 = _rt.hypot(y33, y39)
        y41 = y38 + y40 + 1
        y42 = y33 * y36
        y43 = y33 * y39 / y40
        y44 = y24**4
        y45 = y20 - y25
        y46 = _rt.hypot(y23, y45)
        y47 = -y26 + y46 + 1
        y48 = y23 * y45 / y46
        y49 = y36**4
        y50 = -t * y36 + y33
        y51 = _rt.hypot(y35, y50)
        y52 = -y38 + y51 + 1
        y53 = y35 * y50 / y51
        return (
            2
            * np.where(
                np.less_equal(y3, 1), y16 * y8 / y15 + y16 * y9 * (-y12 - y17) / y15**2, y10 + y17
            )
            + 2
            * np.where(
                np.greater_equal(y26, -1),
                y21 * y8 / y30 + y21 * y9 * (-y31 - y32) / y30**2,
                -y31 + y32,
            )
            + 2
            * np.where(
                np.greater_equal(y38, -1),
                y34 * y8 / y41 + y34 * y9 * (-y42 - y43) / y41**2,
                -y42 + y43,
            )
            + 2
            * np.where(
                np.less_equal(y26, 1), y44 * y8 / y47 + y44 * y9 * (y31 - y48) / y47**2, y31 + y48
            )
            + 2
            * np.where(
                np.less_equal(y38, 1), y49 * y8 / y52 + y49 * y9 * (y42 - y53) / y52**2, y42 + y53
            )
            + 2
            * np.where(
                np.greater_equal(y3, -1), y7 * y8 / y6 + y7 * y9 * (-y10 - y11) / y6**2, y11 + y12
            )
        )

    return _rt.convex_root(_f, _df, target, start)


def _convex_root__n12(target, start):
    # the root t > 0 of f(t) = target shared by the kernels below (Newton's method from start)
    def _f(t):
        y0 = t**2
        y1 = 0.8660254037844386 * t
        y2 = _rt.hypot(0.8660254037844386, y1 - 1 / 2)
        y3 = 0.4330127018922193 * t
        y4 = 1 - y3
        y5 = (9 / 16) * y0
        y6 = 1.7320508075688772 * t
        y7 = np.less_equal(y6, 4)
        y8 = y3 - 1
        y9 = _rt.hypot(0.8660254037844386, y1 + 1 / 2)
        y10 = y3 + 1
        y11 = np.greater_equal(y6, -4)
        y12 = (1 / 2) * t
        # hi + lo = -0.86602540378443864676 (the rounding of hi added back)
        y13 = _rt.hypot(1 / 2, (y12 - 0.8660254037844386) - 5.0175421109034514e-17)
        y14 = (1 / 16) * y0
        # hi + lo = 0.86602540378443864676 (the rounding of hi added back)
        y15 = _rt.hypot(1 / 2, (y12 + 0.8660254037844386) + 5.0175421109034514e-17)
        return (
            2 * y0 / (_rt.hypot(1, t) + 1)
            + 2 * np.where(y11, y14 / (y10 + y15), -y10 + y15)
            + 2 * np.where(y7, y14 / (y13 + y4), y13 + y8)
            + 2 * np.where(y11, y5 / (y10 + y9), -y10 + y9)
            + 2 * np.where(y7, y5 / (y2 + y4), y2 + y8)
        )

    def _df(t):
        y0 = _rt.hypot(1, t)
        y1 = y0 + 1
        y2 = 0.8660254037844386 * t
        y3 = y2 - 1 / 2
        y4 = _rt.hypot(0.8660254037844386, y3)
        y5 = 0.4330127018922193 * t
        y6 = 1 - y5
        y7 = y4 + y6
        y8 = (9 / 8) * t
        y9 = y3 / y4
        y10 = t**2
        y11 = (9 / 16) * y10
        y12 = 1.7320508075688772 * t
        y13 = np.less_equal(y12, 4)
        y14 = y2 + 1 / 2
        y15 = _rt.hypot(0.8660254037844386, y14)
        y16 = y5 + 1
        y17 = y15 + y16
        y18 = y14 / y15
        y19 = np.greater_equal(y12, -4)
        y20 = (1 / 2) * t
        # hi + lo = -0.86602540378443864676 (the rounding of hi added back)
        y21 = (y20 - 0.8660254037844386) - 5.0175421109034514e-17
        y22 = _rt.hypot(1 / 2, y21)
        y23 = y22 + y6
        y24 = (1 / 8) * t
        y25 = (1 / 2) * y21 / y22
        y26 = (1 / 16) * y10
        # hi + lo = 0.86602540378443864676 (the rounding of hi added back)
        y27 = (y20 + 0.8660254037844386) + 5.0175421109034514e-17
        y28 = _rt.hypot(1 / 2, y27)
        y29 = y16 + y28
        y30 = (1 / 2) * y27 / y28
        # hi + lo = 0.43301270189221932338 (the rounding of hi added back)
        # hi + lo = -0.43301270189221932338 (the rounding of hi added back)
        return (
            -2 * t**3 / (y0 * y1**2)
            + 4 * t / y1
            + 2
            * np.where(
                y13,
                y24 / y23 + y26 * ((-y25 + 0.4330127018922193) + 2.5087710554517257e-17) / y23**2,
                (y25 + 0.4330127018922193) + 2.5087710554517257e-17,
            )
            + 2
            * np.where(
                y19,
                y24 / y29 + y26 * ((-y30 - 0.4330127018922193) - 2.5087710554517257e-17) / y29**2,
                (y30 - 0.4330127018922193) - 2.5087710554517257e-17,
            )
            + 2
            * np.where(
                y19,
                y11
                * ((-0.8660254037844386 * y18 - 0.4330127018922193) - 2.5087710554517257e-17)
                / y17**2
                + y8 / y17,
                (0.8660254037844386 * y18 - 0.4330127018922193) - 2.5087710554517257e-17,
            )
            + 2
            * np.where(
                y13,
                y11
                * ((-0.8660254037844386 * y9 + 0.4330127018922193) + 2.5087710554517257e-17)
                / y7**2
                + y8 / y7,
                (0.8660254037844386 * y9 + 0.4330127018922193) + 2.5087710554517257e-17,
            )
        )

    return _rt.convex_root(_f, _df, target, start)


def critical_strain(s0: ArrayLike, r: ArrayLike, *, n: int = 6) -> float | np.ndarray:
    r"""Critical strain at which the Landau coefficient alpha changes sign.

    .. math::

        \epsilon_{*} = -1 + \frac{s_0}{\ell s_0^{*}\left(n\right)}

    Parameters
    ----------
    s0 : float or array_like
        target shape index P0/sqrt(A0).
        Domain: (0, inf).
    r : float or array_like
        rigidity ratio kappa_P/(kappa_A A0).
        Domain: [0, inf).
    n : int, default 6
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8, 10, 12]; other values use the general form.
        A scalar integer (not an array).

    Returns
    -------
    float or ndarray
        Broadcast over the array arguments; a float for scalar arguments.

    Raises
    ------
    ValueError
        If an argument is outside its domain or is not finite (NaN and infinities
        are rejected, not propagated: mask them before calling), is beyond the
        double range (a long double of 1e400), or if the array arguments do not
        broadcast together. The message names the argument.
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    eps*(s0, r; n), the root of alpha.

    eps* = s0/(s0*(n) ell) - 1 with ell the ground-state size: positive (dilation) in the
    compatible regime, where it is s0/s0* - 1 and independent of r; negative (compression)
    in the incompatible regime, where it depends on r through ell and tends to 0 as r grows.
    Evaluated without cancellation: see derive/physics/transition.py. The same for every
    orientation phi. For n without a closed form, s0*(n) is computed at run time and its
    rounding adds an absolute error of about one ulp of 1 + eps*.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:critical_strain``
    - n = 3: ``eq:vm:critical_strain:n3``
    - n = 4: ``eq:vm:critical_strain:n4``
    - n = 5: ``eq:vm:critical_strain:n5``
    - n = 6: ``eq:vm:critical_strain:n6``
    - n = 7: ``eq:vm:critical_strain:n7``
    - n = 8: ``eq:vm:critical_strain:n8``
    - n = 10: ``eq:vm:critical_strain:n10``
    - n = 12: ``eq:vm:critical_strain:n12``

    Paper: eq. (12), eq:criticalstrain (for the hexagon; general n here).
    Derived in: derive.physics.transition.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if n == 3:
        return _rt.evaluate(_critical_strain__n3, (s0, r), (_S0, _R))
    if n == 4:
        return _rt.evaluate(_critical_strain__n4, (s0, r), (_S0, _R))
    if n == 5:
        return _rt.evaluate(_critical_strain__n5, (s0, r), (_S0, _R))
    if n == 6:
        return _rt.evaluate(_critical_strain__n6, (s0, r), (_S0, _R))
    if n == 7:
        return _rt.evaluate(_critical_strain__n7, (s0, r), (_S0, _R))
    if n == 8:
        return _rt.evaluate(_critical_strain__n8, (s0, r), (_S0, _R))
    if n == 10:
        return _rt.evaluate(_critical_strain__n10, (s0, r), (_S0, _R))
    if n == 12:
        return _rt.evaluate(_critical_strain__n12, (s0, r), (_S0, _R))
    return _rt.evaluate(_critical_strain__general, (s0, r), (_S0, _R), extra=(n,))


def _critical_strain__general(s0, r, n):
    # critical_strain, fixed: none (general form); 28 operations, 10 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _critical_strain__general_body(s0, r, n)


def _critical_strain__general_body(s0, r, n):
    root0, deficit0 = _positive_cubic_root__general(s0, r, n)
    x0 = np.sqrt(n)
    x1 = np.tan(3.1415926535897931 / n)
    x2 = np.sqrt(x1)
    x3 = x0 * x2
    x4 = 2 * x3
    x5 = -s0 + x4
    x6 = -x5
    x7 = 1 / (x0 * x2)
    x8 = n * r * x1
    x10 = deficit0
    return np.where(
        np.greater_equal(s0, x4),
        (1 / 2) * x6 * x7,
        x5 * x7 * (x10 - 2) / (2 * x10**2 - 6 * x10 + 4 * x8 + 4),
    )


def _critical_strain__n3(s0, r):
    # critical_strain, fixed: n = 3; 15 operations, 2 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _critical_strain__n3_body(s0, r)


def _critical_strain__n3_body(s0, r):
    root0, deficit0 = _positive_cubic_root__n3(s0, r)
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    x0 = (s0 - 4.559014113909555) - 2.6242282493491248e-16
    x2 = deficit0
    return np.where(
        np.greater(s0, 4.559014113909555),
        0.2193456688254154 * x0,
        -0.43869133765083079 * x0 * (x2 - 2) / (20.784609690826528 * r + 2 * x2**2 - 6 * x2 + 4),
    )


def _critical_strain__n4(s0, r):
    # critical_strain, fixed: n = 4; 15 operations, 2 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _critical_strain__n4_body(s0, r)


def _critical_strain__n4_body(s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = s0 - 4
    x2 = deficit0
    return np.where(
        np.greater_equal(s0, 4),
        (1 / 4) * s0 - 1,
        -1 / 2 * x0 * (x2 - 2) / (16 * r + 2 * x2**2 - 6 * x2 + 4),
    )


def _critical_strain__n5(s0, r):
    # critical_strain, fixed: n = 5; 15 operations, 2 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _critical_strain__n5_body(s0, r)


def _critical_strain__n5_body(s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x0 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x2 = deficit0
    return np.where(
        np.greater(s0, 3.8119352775338693),
        0.26233393990019416 * x0,
        -0.52466787980038831 * x0 * (x2 - 2) / (14.530850560107218 * r + 2 * x2**2 - 6 * x2 + 4),
    )


def _critical_strain__n6(s0, r):
    # critical_strain, fixed: n = 6; 15 operations, 2 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _critical_strain__n6_body(s0, r)


def _critical_strain__n6_body(s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x0 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x2 = deficit0
    return np.where(
        np.greater(s0, 3.7224194364083982),
        0.2686424829558855 * x0,
        -0.537284965911771 * x0 * (x2 - 2) / (13.856406460551018 * r + 2 * x2**2 - 6 * x2 + 4),
    )


def _critical_strain__n7(s0, r):
    # critical_strain, fixed: n = 7; 15 operations, 2 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _critical_strain__n7_body(s0, r)


def _critical_strain__n7_body(s0, r):
    root0, deficit0 = _positive_cubic_root__n7(s0, r)
    # hi + lo = -3.6720688074450350693 (the rounding of hi added back)
    x0 = (s0 - 3.6720688074450352) + 9.6356182788849407e-17
    x2 = deficit0
    return np.where(
        np.greater_equal(s0, 3.6720688074450352),
        0.27232605172662422 * x0,
        -0.54465210345324844 * x0 * (x2 - 2) / (13.484089326610802 * r + 2 * x2**2 - 6 * x2 + 4),
    )


def _critical_strain__n8(s0, r):
    # critical_strain, fixed: n = 8; 15 operations, 2 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _critical_strain__n8_body(s0, r)


def _critical_strain__n8_body(s0, r):
    root0, deficit0 = _positive_cubic_root__n8(s0, r)
    # hi + lo = -3.6407188844978187304 (the rounding of hi added back)
    x0 = (s0 - 3.6407188844978187) - 6.6731278765260039e-17
    x2 = deficit0
    return np.where(
        np.greater(s0, 3.6407188844978187),
        0.27467102836695251 * x0,
        -0.54934205673390502 * x0 * (x2 - 2) / (13.254833995939041 * r + 2 * x2**2 - 6 * x2 + 4),
    )


def _critical_strain__n10(s0, r):
    # critical_strain, fixed: n = 10; 15 operations, 2 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _critical_strain__n10_body(s0, r)


def _critical_strain__n10_body(s0, r):
    root0, deficit0 = _positive_cubic_root__n10(s0, r)
    # hi + lo = -3.6051058027908491671 (the rounding of hi added back)
    x0 = (s0 - 3.6051058027908494) + 1.8930242548484907e-16
    x2 = deficit0
    return np.where(
        np.greater_equal(s0, 3.6051058027908494),
        0.27738436947560929 * x0,
        -0.55476873895121859 * x0 * (x2 - 2) / (12.996787849316252 * r + 2 * x2**2 - 6 * x2 + 4),
    )


def _critical_strain__n12(s0, r):
    # critical_strain, fixed: n = 12; 15 operations, 2 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _critical_strain__n12_body(s0, r)


def _critical_strain__n12_body(s0, r):
    root0, deficit0 = _positive_cubic_root__n12(s0, r)
    # hi + lo = -3.5863018886722140964 (the rounding of hi added back)
    x0 = (s0 - 3.5863018886722142) + 1.2558248272769879e-16
    x2 = deficit0
    return np.where(
        np.greater_equal(s0, 3.5863018886722142),
        0.27883876791260265 * x0,
        -0.55767753582520529 * x0 * (x2 - 2) / (12.861561236693889 * r + 2 * x2**2 - 6 * x2 + 4),
    )


def bulk_modulus(eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6) -> float | np.ndarray:
    r"""The paper's bulk modulus K, tilt minimised, in kappa_A A0 per reference area.

    .. math::

        K = \begin{cases} 3 \ell^{2} \left(\epsilon + 1\right)^{2} + 2 n r
        \tan{\left(\frac{\pi}{n} \right)} - 1 & \text{for}\: \epsilon \geq
        \epsilon_{*}\left(s_0,r\right) \\3 \ell^{2} \left(\epsilon + 1\right)^{2} - 1 &
        \text{otherwise} \end{cases}

    Parameters
    ----------
    eps : float or array_like
        imposed isotropic strain (dilation > 0, compression < 0).
        Domain: (-1, inf).
    s0 : float or array_like
        target shape index P0/sqrt(A0).
        Domain: (0, inf).
    r : float or array_like
        rigidity ratio kappa_P/(kappa_A A0).
        Domain: [0, inf).
    n : int, default 6
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8, 10, 12]; other values use the general form.
        A scalar integer (not an array).

    Returns
    -------
    float or ndarray
        Broadcast over the array arguments; a float for scalar arguments.

    Raises
    ------
    ValueError
        If an argument is outside its domain or is not finite (NaN and infinities
        are rejected, not propagated: mask them before calling), is beyond the
        double range (a long double of 1e400), or if the array arguments do not
        broadcast together. The message names the argument.
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    K(eps) = (1/2 a_cell) d^2/d eps^2 min_theta E, a_cell = ell^2: the tilt minimised before
    the strain derivative, divided by twice the reference area (K = 2 relaxed_bulk_modulus +
    isotropic_stress: the Conventions page).

    Minimisation before differentiation. Rigid branch eps >= eps*: 3*ell**2*(eps + 1)**2 +
    2*n*r*tan(pi/n) - 1 (the value at eps* itself: the untilted cell); floppy branch eps <
    eps*: 3*ell**2*(eps + 1)**2 - 1, with ell the ground-state size. The jump at eps* is r
    s0*(n)^2/2.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:bulk_modulus``
    - n = 3: ``eq:vm:bulk_modulus:n3``
    - n = 4: ``eq:vm:bulk_modulus:n4``
    - n = 5: ``eq:vm:bulk_modulus:n5``
    - n = 6: ``eq:vm:bulk_modulus:n6``
    - n = 7: ``eq:vm:bulk_modulus:n7``
    - n = 8: ``eq:vm:bulk_modulus:n8``
    - n = 10: ``eq:vm:bulk_modulus:n10``
    - n = 12: ``eq:vm:bulk_modulus:n12``

    Paper: eq. (7), eq:Bulkmodulusmeanfield (a_cell: see ERRATA.md).
    Derived in: derive.physics.bulk.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if n == 3:
        return _rt.evaluate(_bulk_modulus__n3, (eps, s0, r), (_EPS, _S0, _R))
    if n == 4:
        return _rt.evaluate(_bulk_modulus__n4, (eps, s0, r), (_EPS, _S0, _R))
    if n == 5:
        return _rt.evaluate(_bulk_modulus__n5, (eps, s0, r), (_EPS, _S0, _R))
    if n == 6:
        return _rt.evaluate(_bulk_modulus__n6, (eps, s0, r), (_EPS, _S0, _R))
    if n == 7:
        return _rt.evaluate(_bulk_modulus__n7, (eps, s0, r), (_EPS, _S0, _R))
    if n == 8:
        return _rt.evaluate(_bulk_modulus__n8, (eps, s0, r), (_EPS, _S0, _R))
    if n == 10:
        return _rt.evaluate(_bulk_modulus__n10, (eps, s0, r), (_EPS, _S0, _R))
    if n == 12:
        return _rt.evaluate(_bulk_modulus__n12, (eps, s0, r), (_EPS, _S0, _R))
    return _rt.evaluate(_bulk_modulus__general, (eps, s0, r), (_EPS, _S0, _R), extra=(n,))


def _bulk_modulus__general(eps, s0, r, n):
    # bulk_modulus, fixed: none (general form); 40 operations, 13 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _bulk_modulus__general_body(eps, s0, r, n)


def _bulk_modulus__general_body(eps, s0, r, n):
    root0, deficit0 = _positive_cubic_root__general(s0, r, n)
    x0 = np.sqrt(n)
    x1 = np.tan(3.1415926535897931 / n)
    x2 = np.sqrt(x1)
    x3 = x0 * x2
    x4 = 2 * x3
    x5 = np.greater_equal(s0, x4)
    x6 = n * r * x1
    x7 = 2 * x6 - 1
    x10 = -s0 + x4
    x11 = -x10
    x13 = 3 * (eps + 1) ** 2 * np.where(x5, 1, root0**2)
    x14 = 1 / (x0 * x2)
    x15 = deficit0
    return np.where(
        np.where(
            x5,
            np.greater_equal(eps, (1 / 2) * x11 * x14),
            np.greater_equal(eps, x10 * x14 * (x15 - 2) / (2 * x15**2 - 6 * x15 + 4 * x6 + 4)),
        ),
        x13 + x7,
        x13 - 1,
    )


def _bulk_modulus__n3(eps, s0, r):
    # bulk_modulus, fixed: n = 3; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _bulk_modulus__n3_body(eps, s0, r)


def _bulk_modulus__n3_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n3(s0, r)
    x0 = np.greater(s0, 4.559014113909555)
    x1 = 10.392304845413264 * r - 1
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    x4 = (s0 - 4.559014113909555) - 2.6242282493491248e-16
    x6 = 3 * (eps + 1) ** 2 * np.where(x0, 1, root0**2)
    x7 = deficit0
    return np.where(
        np.where(
            x0,
            np.greater_equal(eps, 0.2193456688254154 * x4),
            np.greater_equal(
                eps,
                -0.43869133765083079
                * x4
                * (x7 - 2)
                / (20.784609690826528 * r + 2 * x7**2 - 6 * x7 + 4),
            ),
        ),
        x1 + x6,
        x6 - 1,
    )


def _bulk_modulus__n4(eps, s0, r):
    # bulk_modulus, fixed: n = 4; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _bulk_modulus__n4_body(eps, s0, r)


def _bulk_modulus__n4_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = np.greater_equal(s0, 4)
    x1 = 8 * r - 1
    x4 = s0 - 4
    x6 = 3 * (eps + 1) ** 2 * np.where(x0, 1, root0**2)
    x7 = deficit0
    return np.where(
        np.where(
            x0,
            np.greater_equal(eps, (1 / 4) * s0 - 1),
            np.greater_equal(eps, -1 / 2 * x4 * (x7 - 2) / (16 * r + 2 * x7**2 - 6 * x7 + 4)),
        ),
        x1 + x6,
        x6 - 1,
    )


def _bulk_modulus__n5(eps, s0, r):
    # bulk_modulus, fixed: n = 5; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _bulk_modulus__n5_body(eps, s0, r)


def _bulk_modulus__n5_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = np.greater(s0, 3.8119352775338693)
    x1 = 7.2654252800536092 * r - 1
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x4 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x6 = 3 * (eps + 1) ** 2 * np.where(x0, 1, root0**2)
    x7 = deficit0
    return np.where(
        np.where(
            x0,
            np.greater_equal(eps, 0.26233393990019416 * x4),
            np.greater_equal(
                eps,
                -0.52466787980038831
                * x4
                * (x7 - 2)
                / (14.530850560107218 * r + 2 * x7**2 - 6 * x7 + 4),
            ),
        ),
        x1 + x6,
        x6 - 1,
    )


def _bulk_modulus__n6(eps, s0, r):
    # bulk_modulus, fixed: n = 6; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _bulk_modulus__n6_body(eps, s0, r)


def _bulk_modulus__n6_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = np.greater(s0, 3.7224194364083982)
    x1 = 6.9282032302755088 * r - 1
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x4 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x6 = 3 * (eps + 1) ** 2 * np.where(x0, 1, root0**2)
    x7 = deficit0
    return np.where(
        np.where(
            x0,
            np.greater_equal(eps, 0.2686424829558855 * x4),
            np.greater_equal(
                eps,
                -0.537284965911771
                * x4
                * (x7 - 2)
                / (13.856406460551018 * r + 2 * x7**2 - 6 * x7 + 4),
            ),
        ),
        x1 + x6,
        x6 - 1,
    )


def _bulk_modulus__n7(eps, s0, r):
    # bulk_modulus, fixed: n = 7; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _bulk_modulus__n7_body(eps, s0, r)


def _bulk_modulus__n7_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n7(s0, r)
    x0 = np.greater_equal(s0, 3.6720688074450352)
    x1 = 6.7420446633054008 * r - 1
    # hi + lo = -3.6720688074450350693 (the rounding of hi added back)
    x4 = (s0 - 3.6720688074450352) + 9.6356182788849407e-17
    x6 = 3 * (eps + 1) ** 2 * np.where(x0, 1, root0**2)
    x7 = deficit0
    return np.where(
        np.where(
            x0,
            np.greater_equal(eps, 0.27232605172662422 * x4),
            np.greater_equal(
                eps,
                -0.54465210345324844
                * x4
                * (x7 - 2)
                / (13.484089326610802 * r + 2 * x7**2 - 6 * x7 + 4),
            ),
        ),
        x1 + x6,
        x6 - 1,
    )


def _bulk_modulus__n8(eps, s0, r):
    # bulk_modulus, fixed: n = 8; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _bulk_modulus__n8_body(eps, s0, r)


def _bulk_modulus__n8_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n8(s0, r)
    x0 = np.greater(s0, 3.6407188844978187)
    x1 = 6.6274169979695206 * r - 1
    # hi + lo = -3.6407188844978187304 (the rounding of hi added back)
    x4 = (s0 - 3.6407188844978187) - 6.6731278765260039e-17
    x6 = 3 * (eps + 1) ** 2 * np.where(x0, 1, root0**2)
    x7 = deficit0
    return np.where(
        np.where(
            x0,
            np.greater_equal(eps, 0.27467102836695251 * x4),
            np.greater_equal(
                eps,
                -0.54934205673390502
                * x4
                * (x7 - 2)
                / (13.254833995939041 * r + 2 * x7**2 - 6 * x7 + 4),
            ),
        ),
        x1 + x6,
        x6 - 1,
    )


def _bulk_modulus__n10(eps, s0, r):
    # bulk_modulus, fixed: n = 10; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _bulk_modulus__n10_body(eps, s0, r)


def _bulk_modulus__n10_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n10(s0, r)
    x0 = np.greater_equal(s0, 3.6051058027908494)
    x1 = 6.4983939246581262 * r - 1
    # hi + lo = -3.6051058027908491671 (the rounding of hi added back)
    x4 = (s0 - 3.6051058027908494) + 1.8930242548484907e-16
    x6 = 3 * (eps + 1) ** 2 * np.where(x0, 1, root0**2)
    x7 = deficit0
    return np.where(
        np.where(
            x0,
            np.greater_equal(eps, 0.27738436947560929 * x4),
            np.greater_equal(
                eps,
                -0.55476873895121859
                * x4
                * (x7 - 2)
                / (12.996787849316252 * r + 2 * x7**2 - 6 * x7 + 4),
            ),
        ),
        x1 + x6,
        x6 - 1,
    )


def _bulk_modulus__n12(eps, s0, r):
    # bulk_modulus, fixed: n = 12; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _bulk_modulus__n12_body(eps, s0, r)


def _bulk_modulus__n12_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n12(s0, r)
    x0 = np.greater_equal(s0, 3.5863018886722142)
    x1 = 6.4307806183469447 * r - 1
    # hi + lo = -3.5863018886722140964 (the rounding of hi added back)
    x4 = (s0 - 3.5863018886722142) + 1.2558248272769879e-16
    x6 = 3 * (eps + 1) ** 2 * np.where(x0, 1, root0**2)
    x7 = deficit0
    return np.where(
        np.where(
            x0,
            np.greater_equal(eps, 0.27883876791260265 * x4),
            np.greater_equal(
                eps,
                -0.55767753582520529
                * x4
                * (x7 - 2)
                / (12.861561236693889 * r + 2 * x7**2 - 6 * x7 + 4),
            ),
        ),
        x1 + x6,
        x6 - 1,
    )


def bulk_modulus_asymmetry(
    eps_abs: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6
) -> float | np.ndarray:
    r"""Dilation-compression asymmetry of K, in kappa_A A0 per reference area.

    .. math::

        \Delta K = 12 \ell^{2} |\epsilon| + 2 n r \left(\begin{cases} 1 & \text{for}\:
        |\epsilon| \geq \epsilon_{*}\left(s_0,r\right) \\0 & \text{otherwise} \end{cases} -
        \begin{cases} 1 & \text{for}\: |\epsilon| \leq - \epsilon_{*}\left(s_0,r\right) \\0
        & \text{otherwise} \end{cases}\right) \tan{\left(\frac{\pi}{n} \right)}

    Parameters
    ----------
    eps_abs : float or array_like
        magnitude |eps| of the imposed strain: dilation +eps_abs against compression
        -eps_abs.
        Domain: (0, 1).
    s0 : float or array_like
        target shape index P0/sqrt(A0).
        Domain: (0, inf).
    r : float or array_like
        rigidity ratio kappa_P/(kappa_A A0).
        Domain: [0, inf).
    n : int, default 6
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8, 10, 12]; other values use the general form.
        A scalar integer (not an array).

    Returns
    -------
    float or ndarray
        Broadcast over the array arguments; a float for scalar arguments.

    Raises
    ------
    ValueError
        If an argument is outside its domain or is not finite (NaN and infinities
        are rejected, not propagated: mask them before calling), is beyond the
        double range (a long double of 1e400), or if the array arguments do not
        broadcast together. The message names the argument.
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    Delta K = K(+|eps|) - K(-|eps|), K the paper's bulk modulus (bulk_modulus).

    eps_abs is the magnitude |eps| of the strain (not a distance from eps*): the dilation
    +eps_abs against the compression -eps_abs. Sum of the smooth part 12 ell^2 |eps| and the
    jump r s0*^2/2 when eps* lies between -|eps| and +|eps|.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:bulk_modulus_asymmetry``
    - n = 3: ``eq:vm:bulk_modulus_asymmetry:n3``
    - n = 4: ``eq:vm:bulk_modulus_asymmetry:n4``
    - n = 5: ``eq:vm:bulk_modulus_asymmetry:n5``
    - n = 6: ``eq:vm:bulk_modulus_asymmetry:n6``
    - n = 7: ``eq:vm:bulk_modulus_asymmetry:n7``
    - n = 8: ``eq:vm:bulk_modulus_asymmetry:n8``
    - n = 10: ``eq:vm:bulk_modulus_asymmetry:n10``
    - n = 12: ``eq:vm:bulk_modulus_asymmetry:n12``

    Paper: section III, Fig. 2 C.
    Derived in: derive.physics.bulk.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps_abs = _EPS_ABS.convert(eps_abs)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if n == 3:
        return _rt.evaluate(_bulk_modulus_asymmetry__n3, (eps_abs, s0, r), (_EPS_ABS, _S0, _R))
    if n == 4:
        return _rt.evaluate(_bulk_modulus_asymmetry__n4, (eps_abs, s0, r), (_EPS_ABS, _S0, _R))
    if n == 5:
        return _rt.evaluate(_bulk_modulus_asymmetry__n5, (eps_abs, s0, r), (_EPS_ABS, _S0, _R))
    if n == 6:
        return _rt.evaluate(_bulk_modulus_asymmetry__n6, (eps_abs, s0, r), (_EPS_ABS, _S0, _R))
    if n == 7:
        return _rt.evaluate(_bulk_modulus_asymmetry__n7, (eps_abs, s0, r), (_EPS_ABS, _S0, _R))
    if n == 8:
        return _rt.evaluate(_bulk_modulus_asymmetry__n8, (eps_abs, s0, r), (_EPS_ABS, _S0, _R))
    if n == 10:
        return _rt.evaluate(_bulk_modulus_asymmetry__n10, (eps_abs, s0, r), (_EPS_ABS, _S0, _R))
    if n == 12:
        return _rt.evaluate(_bulk_modulus_asymmetry__n12, (eps_abs, s0, r), (_EPS_ABS, _S0, _R))
    return _rt.evaluate(
        _bulk_modulus_asymmetry__general, (eps_abs, s0, r), (_EPS_ABS, _S0, _R), extra=(n,)
    )


def _bulk_modulus_asymmetry__general(eps_abs, s0, r, n):
    # bulk_modulus_asymmetry, fixed: none (general form); 42 operations, 14 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _bulk_modulus_asymmetry__general_body(eps_abs, s0, r, n)


def _bulk_modulus_asymmetry__general_body(eps_abs, s0, r, n):
    root0, deficit0 = _positive_cubic_root__general(s0, r, n)
    x0 = np.sqrt(n)
    x1 = np.tan(3.1415926535897931 / n)
    x2 = np.sqrt(x1)
    x3 = x0 * x2
    x4 = 2 * x3
    x5 = np.greater_equal(s0, x4)
    x6 = n * r * x1
    x7 = 2 * x6
    x11 = -s0 + x4
    x12 = -x11
    x14 = 1 / (x0 * x2)
    x15 = (1 / 2) * x12 * x14
    x16 = deficit0
    x17 = x11 * x14 * (x16 - 2) / (2 * x16**2 - 6 * x16 + 4 * x6 + 4)
    return 12 * eps_abs * np.where(x5, 1, root0**2) + x7 * (
        np.where(np.where(x5, np.greater_equal(eps_abs, x15), np.greater_equal(eps_abs, x17)), 1, 0)
        - np.where(np.where(x5, np.less_equal(eps_abs, -x15), np.less_equal(eps_abs, -x17)), 1, 0)
    )


def _bulk_modulus_asymmetry__n3(eps_abs, s0, r):
    # bulk_modulus_asymmetry, fixed: n = 3; 29 operations, 6 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _bulk_modulus_asymmetry__n3_body(eps_abs, s0, r)


def _bulk_modulus_asymmetry__n3_body(eps_abs, s0, r):
    root0, deficit0 = _positive_cubic_root__n3(s0, r)
    x0 = np.greater(s0, 4.559014113909555)
    x1 = 10.392304845413264 * r
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    x5 = (s0 - 4.559014113909555) - 2.6242282493491248e-16
    x7 = 0.2193456688254154 * x5
    x8 = deficit0
    x9 = -0.43869133765083079 * x5 * (x8 - 2) / (20.784609690826528 * r + 2 * x8**2 - 6 * x8 + 4)
    return 12 * eps_abs * np.where(x0, 1, root0**2) + x1 * (
        np.where(np.where(x0, np.greater_equal(eps_abs, x7), np.greater_equal(eps_abs, x9)), 1, 0)
        - np.where(np.where(x0, np.less_equal(eps_abs, -x7), np.less_equal(eps_abs, -x9)), 1, 0)
    )


def _bulk_modulus_asymmetry__n4(eps_abs, s0, r):
    # bulk_modulus_asymmetry, fixed: n = 4; 29 operations, 6 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _bulk_modulus_asymmetry__n4_body(eps_abs, s0, r)


def _bulk_modulus_asymmetry__n4_body(eps_abs, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = np.greater_equal(s0, 4)
    x1 = 8 * r
    x5 = s0 - 4
    x7 = (1 / 4) * s0 - 1
    x8 = deficit0
    x9 = -1 / 2 * x5 * (x8 - 2) / (16 * r + 2 * x8**2 - 6 * x8 + 4)
    return 12 * eps_abs * np.where(x0, 1, root0**2) + x1 * (
        np.where(np.where(x0, np.greater_equal(eps_abs, x7), np.greater_equal(eps_abs, x9)), 1, 0)
        - np.where(np.where(x0, np.less_equal(eps_abs, -x7), np.less_equal(eps_abs, -x9)), 1, 0)
    )


def _bulk_modulus_asymmetry__n5(eps_abs, s0, r):
    # bulk_modulus_asymmetry, fixed: n = 5; 29 operations, 6 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _bulk_modulus_asymmetry__n5_body(eps_abs, s0, r)


def _bulk_modulus_asymmetry__n5_body(eps_abs, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = np.greater(s0, 3.8119352775338693)
    x1 = 7.2654252800536092 * r
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x5 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x7 = 0.26233393990019416 * x5
    x8 = deficit0
    x9 = -0.52466787980038831 * x5 * (x8 - 2) / (14.530850560107218 * r + 2 * x8**2 - 6 * x8 + 4)
    return 12 * eps_abs * np.where(x0, 1, root0**2) + x1 * (
        np.where(np.where(x0, np.greater_equal(eps_abs, x7), np.greater_equal(eps_abs, x9)), 1, 0)
        - np.where(np.where(x0, np.less_equal(eps_abs, -x7), np.less_equal(eps_abs, -x9)), 1, 0)
    )


def _bulk_modulus_asymmetry__n6(eps_abs, s0, r):
    # bulk_modulus_asymmetry, fixed: n = 6; 29 operations, 6 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _bulk_modulus_asymmetry__n6_body(eps_abs, s0, r)


def _bulk_modulus_asymmetry__n6_body(eps_abs, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = np.greater(s0, 3.7224194364083982)
    x1 = 6.9282032302755088 * r
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x5 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x7 = 0.2686424829558855 * x5
    x8 = deficit0
    x9 = -0.537284965911771 * x5 * (x8 - 2) / (13.856406460551018 * r + 2 * x8**2 - 6 * x8 + 4)
    return 12 * eps_abs * np.where(x0, 1, root0**2) + x1 * (
        np.where(np.where(x0, np.greater_equal(eps_abs, x7), np.greater_equal(eps_abs, x9)), 1, 0)
        - np.where(np.where(x0, np.less_equal(eps_abs, -x7), np.less_equal(eps_abs, -x9)), 1, 0)
    )


def _bulk_modulus_asymmetry__n7(eps_abs, s0, r):
    # bulk_modulus_asymmetry, fixed: n = 7; 29 operations, 6 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _bulk_modulus_asymmetry__n7_body(eps_abs, s0, r)


def _bulk_modulus_asymmetry__n7_body(eps_abs, s0, r):
    root0, deficit0 = _positive_cubic_root__n7(s0, r)
    x0 = np.greater_equal(s0, 3.6720688074450352)
    x1 = 6.7420446633054008 * r
    # hi + lo = -3.6720688074450350693 (the rounding of hi added back)
    x5 = (s0 - 3.6720688074450352) + 9.6356182788849407e-17
    x7 = 0.27232605172662422 * x5
    x8 = deficit0
    x9 = -0.54465210345324844 * x5 * (x8 - 2) / (13.484089326610802 * r + 2 * x8**2 - 6 * x8 + 4)
    return 12 * eps_abs * np.where(x0, 1, root0**2) + x1 * (
        np.where(np.where(x0, np.greater_equal(eps_abs, x7), np.greater_equal(eps_abs, x9)), 1, 0)
        - np.where(np.where(x0, np.less_equal(eps_abs, -x7), np.less_equal(eps_abs, -x9)), 1, 0)
    )


def _bulk_modulus_asymmetry__n8(eps_abs, s0, r):
    # bulk_modulus_asymmetry, fixed: n = 8; 29 operations, 6 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _bulk_modulus_asymmetry__n8_body(eps_abs, s0, r)


def _bulk_modulus_asymmetry__n8_body(eps_abs, s0, r):
    root0, deficit0 = _positive_cubic_root__n8(s0, r)
    x0 = np.greater(s0, 3.6407188844978187)
    x1 = 6.6274169979695206 * r
    # hi + lo = -3.6407188844978187304 (the rounding of hi added back)
    x5 = (s0 - 3.6407188844978187) - 6.6731278765260039e-17
    x7 = 0.27467102836695251 * x5
    x8 = deficit0
    x9 = -0.54934205673390502 * x5 * (x8 - 2) / (13.254833995939041 * r + 2 * x8**2 - 6 * x8 + 4)
    return 12 * eps_abs * np.where(x0, 1, root0**2) + x1 * (
        np.where(np.where(x0, np.greater_equal(eps_abs, x7), np.greater_equal(eps_abs, x9)), 1, 0)
        - np.where(np.where(x0, np.less_equal(eps_abs, -x7), np.less_equal(eps_abs, -x9)), 1, 0)
    )


def _bulk_modulus_asymmetry__n10(eps_abs, s0, r):
    # bulk_modulus_asymmetry, fixed: n = 10; 29 operations, 6 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _bulk_modulus_asymmetry__n10_body(eps_abs, s0, r)


def _bulk_modulus_asymmetry__n10_body(eps_abs, s0, r):
    root0, deficit0 = _positive_cubic_root__n10(s0, r)
    x0 = np.greater_equal(s0, 3.6051058027908494)
    x1 = 6.4983939246581262 * r
    # hi + lo = -3.6051058027908491671 (the rounding of hi added back)
    x5 = (s0 - 3.6051058027908494) + 1.8930242548484907e-16
    x7 = 0.27738436947560929 * x5
    x8 = deficit0
    x9 = -0.55476873895121859 * x5 * (x8 - 2) / (12.996787849316252 * r + 2 * x8**2 - 6 * x8 + 4)
    return 12 * eps_abs * np.where(x0, 1, root0**2) + x1 * (
        np.where(np.where(x0, np.greater_equal(eps_abs, x7), np.greater_equal(eps_abs, x9)), 1, 0)
        - np.where(np.where(x0, np.less_equal(eps_abs, -x7), np.less_equal(eps_abs, -x9)), 1, 0)
    )


def _bulk_modulus_asymmetry__n12(eps_abs, s0, r):
    # bulk_modulus_asymmetry, fixed: n = 12; 29 operations, 6 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _bulk_modulus_asymmetry__n12_body(eps_abs, s0, r)


def _bulk_modulus_asymmetry__n12_body(eps_abs, s0, r):
    root0, deficit0 = _positive_cubic_root__n12(s0, r)
    x0 = np.greater_equal(s0, 3.5863018886722142)
    x1 = 6.4307806183469447 * r
    # hi + lo = -3.5863018886722140964 (the rounding of hi added back)
    x5 = (s0 - 3.5863018886722142) + 1.2558248272769879e-16
    x7 = 0.27883876791260265 * x5
    x8 = deficit0
    x9 = -0.55767753582520529 * x5 * (x8 - 2) / (12.861561236693889 * r + 2 * x8**2 - 6 * x8 + 4)
    return 12 * eps_abs * np.where(x0, 1, root0**2) + x1 * (
        np.where(np.where(x0, np.greater_equal(eps_abs, x7), np.greater_equal(eps_abs, x9)), 1, 0)
        - np.where(np.where(x0, np.less_equal(eps_abs, -x7), np.less_equal(eps_abs, -x9)), 1, 0)
    )


@_rt.independent_of("s0", "ell")
def bulk_modulus_jump(r: ArrayLike, *, n: int = 6) -> float | np.ndarray:
    r"""Jump of K at eps*, in kappa_A A0 per reference area; independent of s0 and ell.

    .. math::

        \Delta K_{*} = 2 n r \tan{\left(\frac{\pi}{n} \right)}

    Parameters
    ----------
    r : float or array_like
        rigidity ratio kappa_P/(kappa_A A0).
        Domain: [0, inf).
    n : int, default 6
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8, 10, 12]; other values use the general form.
        A scalar integer (not an array).

    Returns
    -------
    float or ndarray
        Broadcast over the array arguments; a float for scalar arguments.

    Raises
    ------
    ValueError
        If an argument is outside its domain or is not finite (NaN and infinities
        are rejected, not propagated: mask them before calling), is beyond the
        double range (a long double of 1e400), or if the array arguments do not
        broadcast together. The message names the argument.
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    K(eps*+) - K(eps*-) = r s0*(n)^2/2, K the paper's bulk modulus (bulk_modulus).

    Independent of s0 and of the cell size: the perimeter stiffness r s0*(n)^2/2 switched on
    (dilation, compatible regime) or off (compression, incompatible regime).

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:bulk_modulus_jump``
    - n = 3: ``eq:vm:bulk_modulus_jump:n3``
    - n = 4: ``eq:vm:bulk_modulus_jump:n4``
    - n = 5: ``eq:vm:bulk_modulus_jump:n5``
    - n = 6: ``eq:vm:bulk_modulus_jump:n6``
    - n = 7: ``eq:vm:bulk_modulus_jump:n7``
    - n = 8: ``eq:vm:bulk_modulus_jump:n8``
    - n = 10: ``eq:vm:bulk_modulus_jump:n10``
    - n = 12: ``eq:vm:bulk_modulus_jump:n12``

    Paper: section III (the discontinuity of K).
    Derived in: derive.physics.bulk.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    r = _R.convert(r)
    if n == 3:
        return _rt.evaluate(_bulk_modulus_jump__n3, (r,), (_R,))
    if n == 4:
        return _rt.evaluate(_bulk_modulus_jump__n4, (r,), (_R,))
    if n == 5:
        return _rt.evaluate(_bulk_modulus_jump__n5, (r,), (_R,))
    if n == 6:
        return _rt.evaluate(_bulk_modulus_jump__n6, (r,), (_R,))
    if n == 7:
        return _rt.evaluate(_bulk_modulus_jump__n7, (r,), (_R,))
    if n == 8:
        return _rt.evaluate(_bulk_modulus_jump__n8, (r,), (_R,))
    if n == 10:
        return _rt.evaluate(_bulk_modulus_jump__n10, (r,), (_R,))
    if n == 12:
        return _rt.evaluate(_bulk_modulus_jump__n12, (r,), (_R,))
    return _rt.evaluate(_bulk_modulus_jump__general, (r,), (_R,), extra=(n,))


def _bulk_modulus_jump__general(r, n):
    # bulk_modulus_jump, fixed: none (general form); 5 operations, 0 intermediates
    return 2 * n * r * np.tan(3.1415926535897931 / n)


def _bulk_modulus_jump__n3(r):
    # bulk_modulus_jump, fixed: n = 3; 1 operations, 0 intermediates
    return 10.392304845413264 * r


def _bulk_modulus_jump__n4(r):
    # bulk_modulus_jump, fixed: n = 4; 1 operations, 0 intermediates
    return 8 * r


def _bulk_modulus_jump__n5(r):
    # bulk_modulus_jump, fixed: n = 5; 1 operations, 0 intermediates
    return 7.2654252800536092 * r


def _bulk_modulus_jump__n6(r):
    # bulk_modulus_jump, fixed: n = 6; 1 operations, 0 intermediates
    return 6.9282032302755088 * r


def _bulk_modulus_jump__n7(r):
    # bulk_modulus_jump, fixed: n = 7; 1 operations, 0 intermediates
    return 6.7420446633054008 * r


def _bulk_modulus_jump__n8(r):
    # bulk_modulus_jump, fixed: n = 8; 1 operations, 0 intermediates
    return 6.6274169979695206 * r


def _bulk_modulus_jump__n10(r):
    # bulk_modulus_jump, fixed: n = 10; 1 operations, 0 intermediates
    return 6.4983939246581262 * r


def _bulk_modulus_jump__n12(r):
    # bulk_modulus_jump, fixed: n = 12; 1 operations, 0 intermediates
    return 6.4307806183469447 * r


def critical_shape_index(eps: ArrayLike, ell: ArrayLike = 1.0, *, n: int = 6) -> float | np.ndarray:
    r"""Effective critical shape index of the strained cell.

    .. math::

        s_0^{\mathrm{critical}} = 2 \ell \sqrt{n} \left(\epsilon + 1\right)
        \sqrt{\tan{\left(\frac{\pi}{n} \right)}}

    Parameters
    ----------
    eps : float or array_like
        imposed isotropic strain (dilation > 0, compression < 0).
        Domain: (-1, inf).
    ell : float or array_like, default 1.0
        rescaled cell size: the undeformed cell has area ell**2 (units of A0).
        Domain: (0, inf).
    n : int, default 6
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        A scalar integer (not an array).

    Returns
    -------
    float or ndarray
        Broadcast over the array arguments; a float for scalar arguments.

    Raises
    ------
    ValueError
        If an argument is outside its domain or is not finite (NaN and infinities
        are rejected, not propagated: mask them before calling), is beyond the
        double range (a long double of 1e400), or if the array arguments do not
        broadcast together. The message names the argument.
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    s0crit = s0*(n) ell (1 + eps), where alpha = 0.

    The target shape index at which alpha vanishes for a cell of size ell under strain eps;
    the paper sets ell = 1 (the default) for curved tissues.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:critical_shape_index``

    Paper: eq. (16), eq:curvedcriticalshape.
    Derived in: derive.physics.transition.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    ell = _ELL.convert(ell)
    return _rt.evaluate(_critical_shape_index__general, (eps, ell), (_EPS, _ELL), extra=(n,))


def _critical_shape_index__general(eps, ell, n):
    # critical_shape_index, fixed: none (general form); 11 operations, 0 intermediates
    return 2 * ell * np.sqrt(n) * (eps + 1) * np.sqrt(np.tan(3.1415926535897931 / n))


def minimising_tilt(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Exact tilt minimising the energy, in radians.

    .. math::

        \theta_{\min} = \begin{cases} 0 & \text{for}\: \epsilon \geq
        \epsilon_{*}\left(s_0,r\right) \\\theta_{p = s_0} & \text{otherwise} \end{cases}

    Shown (n = 6); every variant's equation is listed in the notes.

    Parameters
    ----------
    eps : float or array_like
        imposed isotropic strain (dilation > 0, compression < 0).
        Domain: (-1, inf).
    s0 : float or array_like
        target shape index P0/sqrt(A0).
        Domain: (0, inf).
    r : float or array_like
        rigidity ratio kappa_P/(kappa_A A0).
        Domain: [0, inf).
    n : int, default 6
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Emitted for n in [3, 4, 5, 6, 7, 8, 10, 12].
        A scalar integer (not an array).
    phi : float or array_like, default omitted
        orientation of the polygon: edge alpha points along 2 pi alpha/n + phi.
        Domain: (-inf, inf).
        Omitted: pi/2 (main-text orientation), evaluated in closed form.

    Returns
    -------
    float or ndarray
        Broadcast over the array arguments; a float for scalar arguments.

    Raises
    ------
    ValueError
        If an argument is outside its domain or is not finite (NaN and infinities
        are rejected, not propagated: mask them before calling), is beyond the
        double range (a long double of 1e400), or if the array arguments do not
        broadcast together. The message names the argument.
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    The root of p(eps, theta) = s0.

    dE/dtheta = r (p - s0) dp/dtheta vanishes at theta = 0 (the minimum of p, for every n
    and phi) and where p = s0. For eps < eps* the minimiser is the positive root of p(theta)
    = s0 (-theta is the mirror image), found by Newton's method on the sum of the edges'
    excess lengths, a sum of non-negative terms; for eps >= eps* it is 0. Emitted for
    explicit n only.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - n = 3: ``eq:vm:minimising_tilt:n3``
    - n = 3, phi omitted: ``eq:vm:minimising_tilt:n3_phidefault``
    - n = 4: ``eq:vm:minimising_tilt:n4``
    - n = 4, phi omitted: ``eq:vm:minimising_tilt:n4_phidefault``
    - n = 5: ``eq:vm:minimising_tilt:n5``
    - n = 5, phi omitted: ``eq:vm:minimising_tilt:n5_phidefault``
    - n = 6: ``eq:vm:minimising_tilt:n6``
    - n = 6, phi omitted: ``eq:vm:minimising_tilt:n6_phidefault``
    - n = 7: ``eq:vm:minimising_tilt:n7``
    - n = 7, phi omitted: ``eq:vm:minimising_tilt:n7_phidefault``
    - n = 8: ``eq:vm:minimising_tilt:n8``
    - n = 8, phi omitted: ``eq:vm:minimising_tilt:n8_phidefault``
    - n = 10: ``eq:vm:minimising_tilt:n10``
    - n = 10, phi omitted: ``eq:vm:minimising_tilt:n10_phidefault``
    - n = 12: ``eq:vm:minimising_tilt:n12``
    - n = 12, phi omitted: ``eq:vm:minimising_tilt:n12_phidefault``

    Paper: eq. (6), eq:analyticalminimization.
    Derived in: derive.physics.minimisation.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 3 and phi is None:
        return _rt.evaluate(_minimising_tilt__n3_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 4 and phi is None:
        return _rt.evaluate(_minimising_tilt__n4_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 5 and phi is None:
        return _rt.evaluate(_minimising_tilt__n5_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 6 and phi is None:
        return _rt.evaluate(_minimising_tilt__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 7 and phi is None:
        return _rt.evaluate(_minimising_tilt__n7_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 8 and phi is None:
        return _rt.evaluate(_minimising_tilt__n8_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 10 and phi is None:
        return _rt.evaluate(_minimising_tilt__n10_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 12 and phi is None:
        return _rt.evaluate(_minimising_tilt__n12_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if phi is None:
        phi = 1.5707963267948966
    if n == 3:
        return _rt.evaluate(_minimising_tilt__n3, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 4:
        return _rt.evaluate(_minimising_tilt__n4, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 5:
        return _rt.evaluate(_minimising_tilt__n5, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 6:
        return _rt.evaluate(_minimising_tilt__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 7:
        return _rt.evaluate(_minimising_tilt__n7, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 8:
        return _rt.evaluate(_minimising_tilt__n8, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 10:
        return _rt.evaluate(_minimising_tilt__n10, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 12:
        return _rt.evaluate(_minimising_tilt__n12, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    raise ValueError(
        f"minimising_tilt: no closed form emitted for n = {n!r}; emitted: n=10; "
        f"n=12; n=3; n=4; n=5; n=6; n=7; n=8"
    )


def _minimising_tilt__n3(eps, s0, r, phi):
    # minimising_tilt, fixed: n = 3; 42 operations, 6 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimising_tilt__n3_body(eps, s0, r, phi)


def _minimising_tilt__n3_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n3(s0, r)
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    x0 = (s0 - 4.559014113909555) - 2.6242282493491248e-16
    x2 = deficit0
    x3 = (
        3
        * (
            -eps
            + np.where(
                np.greater(s0, 4.559014113909555),
                0.2193456688254154 * x0,
                -0.43869133765083079
                * x0
                * (x2 - 2)
                / (20.784609690826528 * r + 2 * x2**2 - 6 * x2 + 4),
            )
        )
        / (eps + 1)
    )
    x4 = np.sin(phi)
    x5 = np.cos(phi)
    x6 = (1 / 2) * x4
    root1 = _convex_root__n3_phi(
        x3,
        np.sqrt(np.maximum(0, x3))
        / np.sqrt(
            (1 / 2) * x4**4
            + (1 / 2) * (0.8660254037844386 * x5 - x6) ** 4
            + (1 / 2) * (0.8660254037844386 * x5 + x6) ** 4
        ),
        phi,
    )
    return np.arctan(root1)


def _minimising_tilt__n3_phidefault(eps, s0, r):
    # minimising_tilt, fixed: n = 3, phi = default; 26 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimising_tilt__n3_phidefault_body(eps, s0, r)


def _minimising_tilt__n3_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n3(s0, r)
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    x0 = (s0 - 4.559014113909555) - 2.6242282493491248e-16
    x2 = deficit0
    x3 = (
        3
        * (
            -eps
            + np.where(
                np.greater(s0, 4.559014113909555),
                0.2193456688254154 * x0,
                -0.43869133765083079
                * x0
                * (x2 - 2)
                / (20.784609690826528 * r + 2 * x2**2 - 6 * x2 + 4),
            )
        )
        / (eps + 1)
    )
    root1 = _convex_root__n3(x3, (4 / 3) * np.sqrt(np.maximum(0, x3)))
    return np.arctan(root1)


def _minimising_tilt__n4(eps, s0, r, phi):
    # minimising_tilt, fixed: n = 4; 32 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimising_tilt__n4_body(eps, s0, r, phi)


def _minimising_tilt__n4_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = s0 - 4
    x2 = deficit0
    x3 = (
        4
        * (
            -eps
            + np.where(
                np.greater_equal(s0, 4),
                (1 / 4) * s0 - 1,
                -1 / 2 * x0 * (x2 - 2) / (16 * r + 2 * x2**2 - 6 * x2 + 4),
            )
        )
        / (eps + 1)
    )
    root1 = _convex_root__n4_phi(
        x3, np.sqrt(np.maximum(0, x3)) / np.sqrt(np.sin(phi) ** 4 + np.cos(phi) ** 4), phi
    )
    return np.arctan(root1)


def _minimising_tilt__n4_phidefault(eps, s0, r):
    # minimising_tilt, fixed: n = 4, phi = default; 24 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimising_tilt__n4_phidefault_body(eps, s0, r)


def _minimising_tilt__n4_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = s0 - 4
    x2 = deficit0
    x3 = (
        4
        * (
            -eps
            + np.where(
                np.greater_equal(s0, 4),
                (1 / 4) * s0 - 1,
                -1 / 2 * x0 * (x2 - 2) / (16 * r + 2 * x2**2 - 6 * x2 + 4),
            )
        )
        / (eps + 1)
    )
    root1 = _convex_root__n4(x3, np.sqrt(np.maximum(0, x3)))
    return np.arctan(root1)


def _minimising_tilt__n5(eps, s0, r, phi):
    # minimising_tilt, fixed: n = 5; 53 operations, 7 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimising_tilt__n5_body(eps, s0, r, phi)


def _minimising_tilt__n5_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x0 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x2 = deficit0
    x3 = (
        5
        * (
            -eps
            + np.where(
                np.greater(s0, 3.8119352775338693),
                0.26233393990019416 * x0,
                -0.52466787980038831
                * x0
                * (x2 - 2)
                / (14.530850560107218 * r + 2 * x2**2 - 6 * x2 + 4),
            )
        )
        / (eps + 1)
    )
    x4 = np.sin(phi)
    x5 = 0.80901699437494745 * x4
    x6 = np.cos(phi)
    x7 = 0.30901699437494745 * x4
    root1 = _convex_root__n5_phi(
        x3,
        np.sqrt(np.maximum(0, x3))
        / np.sqrt(
            (1 / 2) * x4**4
            + (1 / 2) * (-x5 + 0.58778525229247314 * x6) ** 4
            + (1 / 2) * (x5 + 0.58778525229247314 * x6) ** 4
            + (1 / 2) * (0.95105651629515353 * x6 - x7) ** 4
            + (1 / 2) * (0.95105651629515353 * x6 + x7) ** 4
        ),
        phi,
    )
    return np.arctan(root1)


def _minimising_tilt__n5_phidefault(eps, s0, r):
    # minimising_tilt, fixed: n = 5, phi = default; 25 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimising_tilt__n5_phidefault_body(eps, s0, r)


def _minimising_tilt__n5_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x0 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x2 = deficit0
    x3 = (
        5
        * (
            -eps
            + np.where(
                np.greater(s0, 3.8119352775338693),
                0.26233393990019416 * x0,
                -0.52466787980038831
                * x0
                * (x2 - 2)
                / (14.530850560107218 * r + 2 * x2**2 - 6 * x2 + 4),
            )
        )
        / (eps + 1)
    )
    root1 = _convex_root__n5(x3, 1.0327955589886446 * np.sqrt(np.maximum(0, x3)))
    return np.arctan(root1)


def _minimising_tilt__n6(eps, s0, r, phi):
    # minimising_tilt, fixed: n = 6; 39 operations, 6 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimising_tilt__n6_body(eps, s0, r, phi)


def _minimising_tilt__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x0 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x2 = deficit0
    x3 = (
        6
        * (
            -eps
            + np.where(
                np.greater(s0, 3.7224194364083982),
                0.2686424829558855 * x0,
                -0.537284965911771
                * x0
                * (x2 - 2)
                / (13.856406460551018 * r + 2 * x2**2 - 6 * x2 + 4),
            )
        )
        / (eps + 1)
    )
    x4 = np.sin(phi)
    x5 = np.cos(phi)
    x6 = (1 / 2) * x4
    root1 = _convex_root__n6_phi(
        x3,
        np.sqrt(np.maximum(0, x3))
        / np.sqrt(
            x4**4 + (0.8660254037844386 * x5 - x6) ** 4 + (0.8660254037844386 * x5 + x6) ** 4
        ),
        phi,
    )
    return np.arctan(root1)


def _minimising_tilt__n6_phidefault(eps, s0, r):
    # minimising_tilt, fixed: n = 6, phi = default; 25 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimising_tilt__n6_phidefault_body(eps, s0, r)


def _minimising_tilt__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x0 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x2 = deficit0
    x3 = (
        6
        * (
            -eps
            + np.where(
                np.greater(s0, 3.7224194364083982),
                0.2686424829558855 * x0,
                -0.537284965911771
                * x0
                * (x2 - 2)
                / (13.856406460551018 * r + 2 * x2**2 - 6 * x2 + 4),
            )
        )
        / (eps + 1)
    )
    root1 = _convex_root__n6(x3, 0.94280904158206336 * np.sqrt(np.maximum(0, x3)))
    return np.arctan(root1)


def _minimising_tilt__n7(eps, s0, r, phi):
    # minimising_tilt, fixed: n = 7; 64 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimising_tilt__n7_body(eps, s0, r, phi)


def _minimising_tilt__n7_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n7(s0, r)
    # hi + lo = -3.6720688074450350693 (the rounding of hi added back)
    x0 = (s0 - 3.6720688074450352) + 9.6356182788849407e-17
    x2 = deficit0
    x3 = (
        7
        * (
            -eps
            + np.where(
                np.greater_equal(s0, 3.6720688074450352),
                0.27232605172662422 * x0,
                -0.54465210345324844
                * x0
                * (x2 - 2)
                / (13.484089326610802 * r + 2 * x2**2 - 6 * x2 + 4),
            )
        )
        / (eps + 1)
    )
    x4 = np.sin(phi)
    x5 = 0.90096886790241915 * x4
    x6 = np.cos(phi)
    x7 = 0.62348980185873348 * x4
    x8 = 0.22252093395631439 * x4
    root1 = _convex_root__n7_phi(
        x3,
        np.sqrt(np.maximum(0, x3))
        / np.sqrt(
            (1 / 2) * x4**4
            + (1 / 2) * (-x5 + 0.43388373911755812 * x6) ** 4
            + (1 / 2) * (x5 + 0.43388373911755812 * x6) ** 4
            + (1 / 2) * (0.7818314824680298 * x6 - x7) ** 4
            + (1 / 2) * (0.7818314824680298 * x6 + x7) ** 4
            + (1 / 2) * (0.97492791218182362 * x6 - x8) ** 4
            + (1 / 2) * (0.97492791218182362 * x6 + x8) ** 4
        ),
        phi,
    )
    return np.arctan(root1)


def _minimising_tilt__n7_phidefault(eps, s0, r):
    # minimising_tilt, fixed: n = 7, phi = default; 25 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimising_tilt__n7_phidefault_body(eps, s0, r)


def _minimising_tilt__n7_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n7(s0, r)
    # hi + lo = -3.6720688074450350693 (the rounding of hi added back)
    x0 = (s0 - 3.6720688074450352) + 9.6356182788849407e-17
    x2 = deficit0
    x3 = (
        7
        * (
            -eps
            + np.where(
                np.greater_equal(s0, 3.6720688074450352),
                0.27232605172662422 * x0,
                -0.54465210345324844
                * x0
                * (x2 - 2)
                / (13.484089326610802 * r + 2 * x2**2 - 6 * x2 + 4),
            )
        )
        / (eps + 1)
    )
    root1 = _convex_root__n7(x3, 0.87287156094396956 * np.sqrt(np.maximum(0, x3)))
    return np.arctan(root1)


def _minimising_tilt__n8(eps, s0, r, phi):
    # minimising_tilt, fixed: n = 8; 41 operations, 6 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimising_tilt__n8_body(eps, s0, r, phi)


def _minimising_tilt__n8_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n8(s0, r)
    # hi + lo = -3.6407188844978187304 (the rounding of hi added back)
    x0 = (s0 - 3.6407188844978187) - 6.6731278765260039e-17
    x2 = deficit0
    x3 = (
        8
        * (
            -eps
            + np.where(
                np.greater(s0, 3.6407188844978187),
                0.27467102836695251 * x0,
                -0.54934205673390502
                * x0
                * (x2 - 2)
                / (13.254833995939041 * r + 2 * x2**2 - 6 * x2 + 4),
            )
        )
        / (eps + 1)
    )
    x4 = np.sin(phi)
    x5 = np.cos(phi)
    x6 = 0.70710678118654757 * x4
    root1 = _convex_root__n8_phi(
        x3,
        np.sqrt(np.maximum(0, x3))
        / np.sqrt(
            x4**4
            + x5**4
            + (0.70710678118654757 * x5 - x6) ** 4
            + (0.70710678118654757 * x5 + x6) ** 4
        ),
        phi,
    )
    return np.arctan(root1)


def _minimising_tilt__n8_phidefault(eps, s0, r):
    # minimising_tilt, fixed: n = 8, phi = default; 25 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimising_tilt__n8_phidefault_body(eps, s0, r)


def _minimising_tilt__n8_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n8(s0, r)
    # hi + lo = -3.6407188844978187304 (the rounding of hi added back)
    x0 = (s0 - 3.6407188844978187) - 6.6731278765260039e-17
    x2 = deficit0
    x3 = (
        8
        * (
            -eps
            + np.where(
                np.greater(s0, 3.6407188844978187),
                0.27467102836695251 * x0,
                -0.54934205673390502
                * x0
                * (x2 - 2)
                / (13.254833995939041 * r + 2 * x2**2 - 6 * x2 + 4),
            )
        )
        / (eps + 1)
    )
    root1 = _convex_root__n8(x3, 0.81649658092772603 * np.sqrt(np.maximum(0, x3)))
    return np.arctan(root1)


def _minimising_tilt__n10(eps, s0, r, phi):
    # minimising_tilt, fixed: n = 10; 48 operations, 7 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimising_tilt__n10_body(eps, s0, r, phi)


def _minimising_tilt__n10_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n10(s0, r)
    # hi + lo = -3.6051058027908491671 (the rounding of hi added back)
    x0 = (s0 - 3.6051058027908494) + 1.8930242548484907e-16
    x2 = deficit0
    x3 = (
        10
        * (
            -eps
            + np.where(
                np.greater_equal(s0, 3.6051058027908494),
                0.27738436947560929 * x0,
                -0.55476873895121859
                * x0
                * (x2 - 2)
                / (12.996787849316252 * r + 2 * x2**2 - 6 * x2 + 4),
            )
        )
        / (eps + 1)
    )
    x4 = np.sin(phi)
    x5 = 0.80901699437494745 * x4
    x6 = np.cos(phi)
    x7 = 0.30901699437494745 * x4
    root1 = _convex_root__n10_phi(
        x3,
        np.sqrt(np.maximum(0, x3))
        / np.sqrt(
            x4**4
            + (-x5 + 0.58778525229247314 * x6) ** 4
            + (x5 + 0.58778525229247314 * x6) ** 4
            + (0.95105651629515353 * x6 - x7) ** 4
            + (0.95105651629515353 * x6 + x7) ** 4
        ),
        phi,
    )
    return np.arctan(root1)


def _minimising_tilt__n10_phidefault(eps, s0, r):
    # minimising_tilt, fixed: n = 10, phi = default; 25 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimising_tilt__n10_phidefault_body(eps, s0, r)


def _minimising_tilt__n10_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n10(s0, r)
    # hi + lo = -3.6051058027908491671 (the rounding of hi added back)
    x0 = (s0 - 3.6051058027908494) + 1.8930242548484907e-16
    x2 = deficit0
    x3 = (
        10
        * (
            -eps
            + np.where(
                np.greater_equal(s0, 3.6051058027908494),
                0.27738436947560929 * x0,
                -0.55476873895121859
                * x0
                * (x2 - 2)
                / (12.996787849316252 * r + 2 * x2**2 - 6 * x2 + 4),
            )
        )
        / (eps + 1)
    )
    root1 = _convex_root__n10(x3, 0.73029674334022143 * np.sqrt(np.maximum(0, x3)))
    return np.arctan(root1)


def _minimising_tilt__n12(eps, s0, r, phi):
    # minimising_tilt, fixed: n = 12; 50 operations, 7 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimising_tilt__n12_body(eps, s0, r, phi)


def _minimising_tilt__n12_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n12(s0, r)
    # hi + lo = -3.5863018886722140964 (the rounding of hi added back)
    x0 = (s0 - 3.5863018886722142) + 1.2558248272769879e-16
    x2 = deficit0
    x3 = (
        12
        * (
            -eps
            + np.where(
                np.greater_equal(s0, 3.5863018886722142),
                0.27883876791260265 * x0,
                -0.55767753582520529
                * x0
                * (x2 - 2)
                / (12.861561236693889 * r + 2 * x2**2 - 6 * x2 + 4),
            )
        )
        / (eps + 1)
    )
    x4 = np.sin(phi)
    x5 = np.cos(phi)
    x6 = 0.8660254037844386 * x4
    x7 = (1 / 2) * x4
    root1 = _convex_root__n12_phi(
        x3,
        np.sqrt(np.maximum(0, x3))
        / np.sqrt(
            x4**4
            + x5**4
            + ((1 / 2) * x5 - x6) ** 4
            + ((1 / 2) * x5 + x6) ** 4
            + (0.8660254037844386 * x5 - x7) ** 4
            + (0.8660254037844386 * x5 + x7) ** 4
        ),
        phi,
    )
    return np.arctan(root1)


def _minimising_tilt__n12_phidefault(eps, s0, r):
    # minimising_tilt, fixed: n = 12, phi = default; 26 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimising_tilt__n12_phidefault_body(eps, s0, r)


def _minimising_tilt__n12_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n12(s0, r)
    # hi + lo = -3.5863018886722140964 (the rounding of hi added back)
    x0 = (s0 - 3.5863018886722142) + 1.2558248272769879e-16
    x2 = deficit0
    x3 = (
        12
        * (
            -eps
            + np.where(
                np.greater_equal(s0, 3.5863018886722142),
                0.27883876791260265 * x0,
                -0.55767753582520529
                * x0
                * (x2 - 2)
                / (12.861561236693889 * r + 2 * x2**2 - 6 * x2 + 4),
            )
        )
        / (eps + 1)
    )
    root1 = _convex_root__n12(x3, (2 / 3) * np.sqrt(np.maximum(0, x3)))
    return np.arctan(root1)


def landau_alpha(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Landau coefficient alpha, of the quadratic tilt term, in kappa_A A0^2.

    .. math::

        \alpha = \frac{3 \ell \sqrt{n} r \left(\epsilon + 1\right) \left(2 \ell \sqrt{n}
        \left(\epsilon + 1\right) \sqrt{\tan{\left(\frac{\pi}{n} \right)}} - s_0\right)
        \sqrt{\tan{\left(\frac{\pi}{n} \right)}}}{4}

    Parameters
    ----------
    eps : float or array_like
        imposed isotropic strain (dilation > 0, compression < 0).
        Domain: (-1, inf).
    s0 : float or array_like
        target shape index P0/sqrt(A0).
        Domain: (0, inf).
    r : float or array_like
        rigidity ratio kappa_P/(kappa_A A0).
        Domain: [0, inf).
    n : int, default 6
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8, 10, 12]; other values use the general form.
        A scalar integer (not an array).
    phi : float or array_like, default omitted
        orientation of the polygon: edge alpha points along 2 pi alpha/n + phi.
        Domain: (-inf, inf).
        Omitted: pi/2 (main-text orientation), evaluated in closed form.

    Returns
    -------
    float or ndarray
        Broadcast over the array arguments; a float for scalar arguments.

    Raises
    ------
    ValueError
        If an argument is outside its domain or is not finite (NaN and infinities
        are rejected, not propagated: mask them before calling), is beyond the
        double range (a long double of 1e400), or if the array arguments do not
        broadcast together. The message names the argument.
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    The energy's term alpha/2 theta^2.

    Coefficient of the energy's expansion in theta itself (not tan theta), at the ground-
    state size ell(s0, r; n). Independent of the orientation phi except for n in [4], where
    harmonics cos(k phi) (k a multiple of n) enter; closed forms are emitted for those n
    with phi as an argument. The general form (symbolic n) is used for every n without a
    closed form; it is exact for those n. Near eps* the tension p0 - s0 is evaluated as s0*
    ell (eps - eps*), so the coefficient keeps its relative accuracy.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:landau_alpha``
    - n = 3: ``eq:vm:landau_alpha:n3``
    - n = 3, phi omitted: ``eq:vm:landau_alpha:n3_phidefault``
    - n = 4: ``eq:vm:landau_alpha:n4``
    - n = 4, phi omitted: ``eq:vm:landau_alpha:n4_phidefault``
    - n = 5: ``eq:vm:landau_alpha:n5``
    - n = 5, phi omitted: ``eq:vm:landau_alpha:n5_phidefault``
    - n = 6: ``eq:vm:landau_alpha:n6``
    - n = 6, phi omitted: ``eq:vm:landau_alpha:n6_phidefault``
    - n = 7: ``eq:vm:landau_alpha:n7``
    - n = 7, phi omitted: ``eq:vm:landau_alpha:n7_phidefault``
    - n = 8: ``eq:vm:landau_alpha:n8``
    - n = 8, phi omitted: ``eq:vm:landau_alpha:n8_phidefault``
    - n = 10: ``eq:vm:landau_alpha:n10``
    - n = 10, phi omitted: ``eq:vm:landau_alpha:n10_phidefault``
    - n = 12: ``eq:vm:landau_alpha:n12``
    - n = 12, phi omitted: ``eq:vm:landau_alpha:n12_phidefault``

    Paper: eq. (10), eq:landauparameter.
    Derived in: derive.physics.landau.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 3 and phi is None:
        return _rt.evaluate(_landau_alpha__n3_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 4 and phi is None:
        return _rt.evaluate(_landau_alpha__n4_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 5 and phi is None:
        return _rt.evaluate(_landau_alpha__n5_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 6 and phi is None:
        return _rt.evaluate(_landau_alpha__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 7 and phi is None:
        return _rt.evaluate(_landau_alpha__n7_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 8 and phi is None:
        return _rt.evaluate(_landau_alpha__n8_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 10 and phi is None:
        return _rt.evaluate(_landau_alpha__n10_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 12 and phi is None:
        return _rt.evaluate(_landau_alpha__n12_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if phi is None:
        phi = 1.5707963267948966
    if n == 3:
        return _rt.evaluate(_landau_alpha__n3, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 4:
        return _rt.evaluate(_landau_alpha__n4, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 5:
        return _rt.evaluate(_landau_alpha__n5, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 6:
        return _rt.evaluate(_landau_alpha__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 7:
        return _rt.evaluate(_landau_alpha__n7, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 8:
        return _rt.evaluate(_landau_alpha__n8, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 10:
        return _rt.evaluate(_landau_alpha__n10, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 12:
        return _rt.evaluate(_landau_alpha__n12, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    return _rt.evaluate(
        _landau_alpha__general, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI), extra=(n,)
    )


def _landau_alpha__general(eps, s0, r, phi, n):
    # landau_alpha, fixed: none (general form); 38 operations, 11 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_alpha__general_body(eps, s0, r, phi, n)


def _landau_alpha__general_body(eps, s0, r, phi, n):
    root0, deficit0 = _positive_cubic_root__general(s0, r, n)
    x0 = np.sqrt(n)
    x1 = np.tan(3.1415926535897931 / n)
    x2 = np.sqrt(x1)
    x3 = x0 * x2
    x4 = 2 * x3
    x5 = -s0 + x4
    x6 = -x5
    x7 = 1 / (x0 * x2)
    x8 = np.greater_equal(s0, x4)
    x9 = n * r * x1
    x14 = deficit0
    return (
        (3 / 2)
        * x9
        * (eps + 1)
        * (
            eps
            - np.where(
                x8, (1 / 2) * x6 * x7, x5 * x7 * (x14 - 2) / (2 * x14**2 - 6 * x14 + 4 * x9 + 4)
            )
        )
        * np.where(x8, 1, root0**2)
    )


def _landau_alpha__n3(eps, s0, r, phi):
    # landau_alpha, fixed: n = 3; 24 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_alpha__n3_body(eps, s0, r, phi)


def _landau_alpha__n3_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n3(s0, r)
    x0 = np.greater(s0, 4.559014113909555)
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    x4 = (s0 - 4.559014113909555) - 2.6242282493491248e-16
    x6 = deficit0
    return (
        7.794228634059948
        * r
        * (eps + 1)
        * (
            eps
            - np.where(
                x0,
                0.2193456688254154 * x4,
                -0.43869133765083079
                * x4
                * (x6 - 2)
                / (20.784609690826528 * r + 2 * x6**2 - 6 * x6 + 4),
            )
        )
        * np.where(x0, 1, root0**2)
    )


def _landau_alpha__n3_phidefault(eps, s0, r):
    # landau_alpha, fixed: n = 3, phi = default; 24 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_alpha__n3_phidefault_body(eps, s0, r)


def _landau_alpha__n3_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n3(s0, r)
    x0 = np.greater(s0, 4.559014113909555)
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    x4 = (s0 - 4.559014113909555) - 2.6242282493491248e-16
    x6 = deficit0
    return (
        7.794228634059948
        * r
        * (eps + 1)
        * (
            eps
            - np.where(
                x0,
                0.2193456688254154 * x4,
                -0.43869133765083079
                * x4
                * (x6 - 2)
                / (20.784609690826528 * r + 2 * x6**2 - 6 * x6 + 4),
            )
        )
        * np.where(x0, 1, root0**2)
    )


def _landau_alpha__n4(eps, s0, r, phi):
    # landau_alpha, fixed: n = 4; 28 operations, 4 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_alpha__n4_body(eps, s0, r, phi)


def _landau_alpha__n4_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = np.greater_equal(s0, 4)
    x1 = s0 - 4
    x3 = 2 * r
    x6 = deficit0
    return (
        x3
        * (eps + 1)
        * (
            eps
            - np.where(
                x0, (1 / 4) * s0 - 1, -1 / 2 * x1 * (x6 - 2) / (16 * r + 2 * x6**2 - 6 * x6 + 4)
            )
        )
        * (np.cos(4 * phi) + 3)
        * np.where(x0, 1, root0**2)
    )


def _landau_alpha__n4_phidefault(eps, s0, r):
    # landau_alpha, fixed: n = 4, phi = default; 24 operations, 4 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_alpha__n4_phidefault_body(eps, s0, r)


def _landau_alpha__n4_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = np.greater_equal(s0, 4)
    x1 = s0 - 4
    x2 = 8 * r
    x7 = deficit0
    return (
        x2
        * (eps + 1)
        * (
            eps
            - np.where(
                x0, (1 / 4) * s0 - 1, -1 / 2 * x1 * (x7 - 2) / (16 * r + 2 * x7**2 - 6 * x7 + 4)
            )
        )
        * np.where(x0, 1, root0**2)
    )


def _landau_alpha__n5(eps, s0, r, phi):
    # landau_alpha, fixed: n = 5; 24 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_alpha__n5_body(eps, s0, r, phi)


def _landau_alpha__n5_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x4 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x6 = deficit0
    return (
        5.4490689600402069
        * r
        * (eps + 1)
        * (
            eps
            - np.where(
                x0,
                0.26233393990019416 * x4,
                -0.52466787980038831
                * x4
                * (x6 - 2)
                / (14.530850560107218 * r + 2 * x6**2 - 6 * x6 + 4),
            )
        )
        * np.where(x0, 1, root0**2)
    )


def _landau_alpha__n5_phidefault(eps, s0, r):
    # landau_alpha, fixed: n = 5, phi = default; 24 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_alpha__n5_phidefault_body(eps, s0, r)


def _landau_alpha__n5_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x4 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x6 = deficit0
    return (
        5.4490689600402069
        * r
        * (eps + 1)
        * (
            eps
            - np.where(
                x0,
                0.26233393990019416 * x4,
                -0.52466787980038831
                * x4
                * (x6 - 2)
                / (14.530850560107218 * r + 2 * x6**2 - 6 * x6 + 4),
            )
        )
        * np.where(x0, 1, root0**2)
    )


def _landau_alpha__n6(eps, s0, r, phi):
    # landau_alpha, fixed: n = 6; 24 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_alpha__n6_body(eps, s0, r, phi)


def _landau_alpha__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x4 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x6 = deficit0
    return (
        5.196152422706632
        * r
        * (eps + 1)
        * (
            eps
            - np.where(
                x0,
                0.2686424829558855 * x4,
                -0.537284965911771
                * x4
                * (x6 - 2)
                / (13.856406460551018 * r + 2 * x6**2 - 6 * x6 + 4),
            )
        )
        * np.where(x0, 1, root0**2)
    )


def _landau_alpha__n6_phidefault(eps, s0, r):
    # landau_alpha, fixed: n = 6, phi = default; 24 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_alpha__n6_phidefault_body(eps, s0, r)


def _landau_alpha__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x4 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x6 = deficit0
    return (
        5.196152422706632
        * r
        * (eps + 1)
        * (
            eps
            - np.where(
                x0,
                0.2686424829558855 * x4,
                -0.537284965911771
                * x4
                * (x6 - 2)
                / (13.856406460551018 * r + 2 * x6**2 - 6 * x6 + 4),
            )
        )
        * np.where(x0, 1, root0**2)
    )


def _landau_alpha__n7(eps, s0, r, phi):
    # landau_alpha, fixed: n = 7; 24 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_alpha__n7_body(eps, s0, r, phi)


def _landau_alpha__n7_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n7(s0, r)
    x0 = np.greater_equal(s0, 3.6720688074450352)
    # hi + lo = -3.6720688074450350693 (the rounding of hi added back)
    x4 = (s0 - 3.6720688074450352) + 9.6356182788849407e-17
    x6 = deficit0
    return (
        5.0565334974790508
        * r
        * (eps + 1)
        * (
            eps
            - np.where(
                x0,
                0.27232605172662422 * x4,
                -0.54465210345324844
                * x4
                * (x6 - 2)
                / (13.484089326610802 * r + 2 * x6**2 - 6 * x6 + 4),
            )
        )
        * np.where(x0, 1, root0**2)
    )


def _landau_alpha__n7_phidefault(eps, s0, r):
    # landau_alpha, fixed: n = 7, phi = default; 24 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_alpha__n7_phidefault_body(eps, s0, r)


def _landau_alpha__n7_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n7(s0, r)
    x0 = np.greater_equal(s0, 3.6720688074450352)
    # hi + lo = -3.6720688074450350693 (the rounding of hi added back)
    x4 = (s0 - 3.6720688074450352) + 9.6356182788849407e-17
    x6 = deficit0
    return (
        5.0565334974790508
        * r
        * (eps + 1)
        * (
            eps
            - np.where(
                x0,
                0.27232605172662422 * x4,
                -0.54465210345324844
                * x4
                * (x6 - 2)
                / (13.484089326610802 * r + 2 * x6**2 - 6 * x6 + 4),
            )
        )
        * np.where(x0, 1, root0**2)
    )


def _landau_alpha__n8(eps, s0, r, phi):
    # landau_alpha, fixed: n = 8; 24 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_alpha__n8_body(eps, s0, r, phi)


def _landau_alpha__n8_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n8(s0, r)
    x0 = np.greater(s0, 3.6407188844978187)
    # hi + lo = -3.6407188844978187304 (the rounding of hi added back)
    x4 = (s0 - 3.6407188844978187) - 6.6731278765260039e-17
    x6 = deficit0
    return (
        4.9705627484771409
        * r
        * (eps + 1)
        * (
            eps
            - np.where(
                x0,
                0.27467102836695251 * x4,
                -0.54934205673390502
                * x4
                * (x6 - 2)
                / (13.254833995939041 * r + 2 * x6**2 - 6 * x6 + 4),
            )
        )
        * np.where(x0, 1, root0**2)
    )


def _landau_alpha__n8_phidefault(eps, s0, r):
    # landau_alpha, fixed: n = 8, phi = default; 24 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_alpha__n8_phidefault_body(eps, s0, r)


def _landau_alpha__n8_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n8(s0, r)
    x0 = np.greater(s0, 3.6407188844978187)
    # hi + lo = -3.6407188844978187304 (the rounding of hi added back)
    x4 = (s0 - 3.6407188844978187) - 6.6731278765260039e-17
    x6 = deficit0
    return (
        4.9705627484771409
        * r
        * (eps + 1)
        * (
            eps
            - np.where(
                x0,
                0.27467102836695251 * x4,
                -0.54934205673390502
                * x4
                * (x6 - 2)
                / (13.254833995939041 * r + 2 * x6**2 - 6 * x6 + 4),
            )
        )
        * np.where(x0, 1, root0**2)
    )


def _landau_alpha__n10(eps, s0, r, phi):
    # landau_alpha, fixed: n = 10; 24 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_alpha__n10_body(eps, s0, r, phi)


def _landau_alpha__n10_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n10(s0, r)
    x0 = np.greater_equal(s0, 3.6051058027908494)
    # hi + lo = -3.6051058027908491671 (the rounding of hi added back)
    x4 = (s0 - 3.6051058027908494) + 1.8930242548484907e-16
    x6 = deficit0
    return (
        4.8737954434935951
        * r
        * (eps + 1)
        * (
            eps
            - np.where(
                x0,
                0.27738436947560929 * x4,
                -0.55476873895121859
                * x4
                * (x6 - 2)
                / (12.996787849316252 * r + 2 * x6**2 - 6 * x6 + 4),
            )
        )
        * np.where(x0, 1, root0**2)
    )


def _landau_alpha__n10_phidefault(eps, s0, r):
    # landau_alpha, fixed: n = 10, phi = default; 24 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_alpha__n10_phidefault_body(eps, s0, r)


def _landau_alpha__n10_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n10(s0, r)
    x0 = np.greater_equal(s0, 3.6051058027908494)
    # hi + lo = -3.6051058027908491671 (the rounding of hi added back)
    x4 = (s0 - 3.6051058027908494) + 1.8930242548484907e-16
    x6 = deficit0
    return (
        4.8737954434935951
        * r
        * (eps + 1)
        * (
            eps
            - np.where(
                x0,
                0.27738436947560929 * x4,
                -0.55476873895121859
                * x4
                * (x6 - 2)
                / (12.996787849316252 * r + 2 * x6**2 - 6 * x6 + 4),
            )
        )
        * np.where(x0, 1, root0**2)
    )


def _landau_alpha__n12(eps, s0, r, phi):
    # landau_alpha, fixed: n = 12; 24 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_alpha__n12_body(eps, s0, r, phi)


def _landau_alpha__n12_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n12(s0, r)
    x0 = np.greater_equal(s0, 3.5863018886722142)
    # hi + lo = -3.5863018886722140964 (the rounding of hi added back)
    x4 = (s0 - 3.5863018886722142) + 1.2558248272769879e-16
    x6 = deficit0
    return (
        4.8230854637602087
        * r
        * (eps + 1)
        * (
            eps
            - np.where(
                x0,
                0.27883876791260265 * x4,
                -0.55767753582520529
                * x4
                * (x6 - 2)
                / (12.861561236693889 * r + 2 * x6**2 - 6 * x6 + 4),
            )
        )
        * np.where(x0, 1, root0**2)
    )


def _landau_alpha__n12_phidefault(eps, s0, r):
    # landau_alpha, fixed: n = 12, phi = default; 24 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_alpha__n12_phidefault_body(eps, s0, r)


def _landau_alpha__n12_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n12(s0, r)
    x0 = np.greater_equal(s0, 3.5863018886722142)
    # hi + lo = -3.5863018886722140964 (the rounding of hi added back)
    x4 = (s0 - 3.5863018886722142) + 1.2558248272769879e-16
    x6 = deficit0
    return (
        4.8230854637602087
        * r
        * (eps + 1)
        * (
            eps
            - np.where(
                x0,
                0.27883876791260265 * x4,
                -0.55767753582520529
                * x4
                * (x6 - 2)
                / (12.861561236693889 * r + 2 * x6**2 - 6 * x6 + 4),
            )
        )
        * np.where(x0, 1, root0**2)
    )


def landau_beta(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Landau coefficient beta, of the quartic tilt term, in kappa_A A0^2.

    .. math::

        \beta = \frac{\ell r \left(\epsilon + 1\right) \left(36 \ell n \left(\epsilon +
        1\right) \tan{\left(\frac{\pi}{n} \right)} + 113 \sqrt{n} \left(2 \ell \sqrt{n}
        \left(\epsilon + 1\right) \sqrt{\tan{\left(\frac{\pi}{n} \right)}} - s_0\right)
        \sqrt{\tan{\left(\frac{\pi}{n} \right)}}\right)}{128}

    Parameters
    ----------
    eps : float or array_like
        imposed isotropic strain (dilation > 0, compression < 0).
        Domain: (-1, inf).
    s0 : float or array_like
        target shape index P0/sqrt(A0).
        Domain: (0, inf).
    r : float or array_like
        rigidity ratio kappa_P/(kappa_A A0).
        Domain: [0, inf).
    n : int, default 6
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8, 10, 12]; other values use the general form.
        A scalar integer (not an array).
    phi : float or array_like, default omitted
        orientation of the polygon: edge alpha points along 2 pi alpha/n + phi.
        Domain: (-inf, inf).
        Omitted: pi/2 (main-text orientation), evaluated in closed form.

    Returns
    -------
    float or ndarray
        Broadcast over the array arguments; a float for scalar arguments.

    Raises
    ------
    ValueError
        If an argument is outside its domain or is not finite (NaN and infinities
        are rejected, not propagated: mask them before calling), is beyond the
        double range (a long double of 1e400), or if the array arguments do not
        broadcast together. The message names the argument.
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    The energy's term beta/4 theta^4.

    Coefficient of the energy's expansion in theta itself (not tan theta), at the ground-
    state size ell(s0, r; n). Independent of the orientation phi except for n in [3, 4, 6,
    8], where harmonics cos(k phi) (k a multiple of n) enter; closed forms are emitted for
    those n with phi as an argument. The general form (symbolic n) is used for every n
    without a closed form; it is exact for those n. Near eps* the tension p0 - s0 is
    evaluated as s0* ell (eps - eps*), so the coefficient keeps its relative accuracy.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:landau_beta``
    - n = 3: ``eq:vm:landau_beta:n3``
    - n = 3, phi omitted: ``eq:vm:landau_beta:n3_phidefault``
    - n = 4: ``eq:vm:landau_beta:n4``
    - n = 4, phi omitted: ``eq:vm:landau_beta:n4_phidefault``
    - n = 5: ``eq:vm:landau_beta:n5``
    - n = 5, phi omitted: ``eq:vm:landau_beta:n5_phidefault``
    - n = 6: ``eq:vm:landau_beta:n6``
    - n = 6, phi omitted: ``eq:vm:landau_beta:n6_phidefault``
    - n = 7: ``eq:vm:landau_beta:n7``
    - n = 7, phi omitted: ``eq:vm:landau_beta:n7_phidefault``
    - n = 8: ``eq:vm:landau_beta:n8``
    - n = 8, phi omitted: ``eq:vm:landau_beta:n8_phidefault``
    - n = 10: ``eq:vm:landau_beta:n10``
    - n = 10, phi omitted: ``eq:vm:landau_beta:n10_phidefault``
    - n = 12: ``eq:vm:landau_beta:n12``
    - n = 12, phi omitted: ``eq:vm:landau_beta:n12_phidefault``

    Paper: section IV, beta (see ERRATA.md).
    Derived in: derive.physics.landau.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 3 and phi is None:
        return _rt.evaluate(_landau_beta__n3_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 4 and phi is None:
        return _rt.evaluate(_landau_beta__n4_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 5 and phi is None:
        return _rt.evaluate(_landau_beta__n5_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 6 and phi is None:
        return _rt.evaluate(_landau_beta__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 7 and phi is None:
        return _rt.evaluate(_landau_beta__n7_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 8 and phi is None:
        return _rt.evaluate(_landau_beta__n8_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 10 and phi is None:
        return _rt.evaluate(_landau_beta__n10_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 12 and phi is None:
        return _rt.evaluate(_landau_beta__n12_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if phi is None:
        phi = 1.5707963267948966
    if n == 3:
        return _rt.evaluate(_landau_beta__n3, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 4:
        return _rt.evaluate(_landau_beta__n4, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 5:
        return _rt.evaluate(_landau_beta__n5, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 6:
        return _rt.evaluate(_landau_beta__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 7:
        return _rt.evaluate(_landau_beta__n7, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 8:
        return _rt.evaluate(_landau_beta__n8, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 10:
        return _rt.evaluate(_landau_beta__n10, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 12:
        return _rt.evaluate(_landau_beta__n12, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    return _rt.evaluate(_landau_beta__general, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI), extra=(n,))


def _landau_beta__general(eps, s0, r, phi, n):
    # landau_beta, fixed: none (general form); 42 operations, 15 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_beta__general_body(eps, s0, r, phi, n)


def _landau_beta__general_body(eps, s0, r, phi, n):
    root0, deficit0 = _positive_cubic_root__general(s0, r, n)
    x0 = eps + 1
    x1 = np.sqrt(n)
    x2 = np.tan(3.1415926535897931 / n)
    x3 = np.sqrt(x2)
    x4 = x1 * x3
    x5 = 2 * x4
    x6 = np.greater_equal(s0, x5)
    x7 = n * x2
    x8 = r * x7
    x12 = -s0 + x5
    x13 = -x12
    x15 = np.where(x6, 1, root0)
    x16 = x15 * x7
    x17 = 1 / (x1 * x3)
    x18 = deficit0
    return (
        (1 / 128)
        * r
        * x0
        * x15
        * (
            36 * x0 * x16
            + 226
            * x16
            * (
                eps
                - np.where(
                    x6,
                    (1 / 2) * x13 * x17,
                    x12 * x17 * (x18 - 2) / (2 * x18**2 - 6 * x18 + 4 * x8 + 4),
                )
            )
        )
    )


def _landau_beta__n3(eps, s0, r, phi):
    # landau_beta, fixed: n = 3; 32 operations, 6 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_beta__n3_body(eps, s0, r, phi)


def _landau_beta__n3_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n3(s0, r)
    x0 = np.greater(s0, 4.559014113909555)
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    x4 = (s0 - 4.559014113909555) - 2.6242282493491248e-16
    x6 = np.where(x0, 1, root0)
    x7 = x6 * (eps + 1)
    x8 = deficit0
    x9 = x6 * (
        eps
        - np.where(
            x0,
            0.2193456688254154 * x4,
            -0.43869133765083079
            * x4
            * (x8 - 2)
            / (20.784609690826528 * r + 2 * x8**2 - 6 * x8 + 4),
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
        )
    )


def _landau_beta__n3_phidefault(eps, s0, r):
    # landau_beta, fixed: n = 3, phi = default; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_beta__n3_phidefault_body(eps, s0, r)


def _landau_beta__n3_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n3(s0, r)
    x0 = np.greater(s0, 4.559014113909555)
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    x4 = (s0 - 4.559014113909555) - 2.6242282493491248e-16
    x6 = np.where(x0, 1, root0)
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
                - np.where(
                    x0,
                    0.2193456688254154 * x4,
                    -0.43869133765083079
                    * x4
                    * (x8 - 2)
                    / (20.784609690826528 * r + 2 * x8**2 - 6 * x8 + 4),
                )
            )
            + 187.06148721743875 * x7
        )
    )


def _landau_beta__n4(eps, s0, r, phi):
    # landau_beta, fixed: n = 4; 47 operations, 7 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_beta__n4_body(eps, s0, r, phi)


def _landau_beta__n4_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = np.greater_equal(s0, 4)
    x4 = s0 - 4
    x6 = np.where(x0, 1, root0)
    x7 = x6 * (eps + 1)
    x8 = np.cos(4 * phi)
    x9 = deficit0
    x10 = eps - np.where(
        x0, (1 / 4) * s0 - 1, -1 / 2 * x4 * (x9 - 2) / (16 * r + 2 * x9**2 - 6 * x9 + 4)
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
        )
    )


def _landau_beta__n4_phidefault(eps, s0, r):
    # landau_beta, fixed: n = 4, phi = default; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_beta__n4_phidefault_body(eps, s0, r)


def _landau_beta__n4_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = np.greater_equal(s0, 4)
    x4 = s0 - 4
    x6 = np.where(x0, 1, root0)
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
                - np.where(
                    x0, (1 / 4) * s0 - 1, -1 / 2 * x4 * (x8 - 2) / (16 * r + 2 * x8**2 - 6 * x8 + 4)
                )
            )
            + 6 * x7
        )
    )


def _landau_beta__n5(eps, s0, r, phi):
    # landau_beta, fixed: n = 5; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_beta__n5_body(eps, s0, r, phi)


def _landau_beta__n5_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x4 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x6 = np.where(x0, 1, root0)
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
                - np.where(
                    x0,
                    0.26233393990019416 * x4,
                    -0.52466787980038831
                    * x4
                    * (x8 - 2)
                    / (14.530850560107218 * r + 2 * x8**2 - 6 * x8 + 4),
                )
            )
            + 130.77765504096496 * x7
        )
    )


def _landau_beta__n5_phidefault(eps, s0, r):
    # landau_beta, fixed: n = 5, phi = default; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_beta__n5_phidefault_body(eps, s0, r)


def _landau_beta__n5_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x4 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x6 = np.where(x0, 1, root0)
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
                - np.where(
                    x0,
                    0.26233393990019416 * x4,
                    -0.52466787980038831
                    * x4
                    * (x8 - 2)
                    / (14.530850560107218 * r + 2 * x8**2 - 6 * x8 + 4),
                )
            )
            + 130.77765504096496 * x7
        )
    )


def _landau_beta__n6(eps, s0, r, phi):
    # landau_beta, fixed: n = 6; 32 operations, 6 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_beta__n6_body(eps, s0, r, phi)


def _landau_beta__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x4 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x6 = np.where(x0, 1, root0)
    x7 = x6 * (eps + 1)
    x8 = deficit0
    x9 = x6 * (
        eps
        - np.where(
            x0,
            0.2686424829558855 * x4,
            -0.537284965911771 * x4 * (x8 - 2) / (13.856406460551018 * r + 2 * x8**2 - 6 * x8 + 4),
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
        )
    )


def _landau_beta__n6_phidefault(eps, s0, r):
    # landau_beta, fixed: n = 6, phi = default; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_beta__n6_phidefault_body(eps, s0, r)


def _landau_beta__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x4 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x6 = np.where(x0, 1, root0)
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
                - np.where(
                    x0,
                    0.2686424829558855 * x4,
                    -0.537284965911771
                    * x4
                    * (x8 - 2)
                    / (13.856406460551018 * r + 2 * x8**2 - 6 * x8 + 4),
                )
            )
            + 124.70765814495917 * x7
        )
    )


def _landau_beta__n7(eps, s0, r, phi):
    # landau_beta, fixed: n = 7; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_beta__n7_body(eps, s0, r, phi)


def _landau_beta__n7_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n7(s0, r)
    x0 = np.greater_equal(s0, 3.6720688074450352)
    # hi + lo = -3.6720688074450350693 (the rounding of hi added back)
    x4 = (s0 - 3.6720688074450352) + 9.6356182788849407e-17
    x6 = np.where(x0, 1, root0)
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
                - np.where(
                    x0,
                    0.27232605172662422 * x4,
                    -0.54465210345324844
                    * x4
                    * (x8 - 2)
                    / (13.484089326610802 * r + 2 * x8**2 - 6 * x8 + 4),
                )
            )
            + 121.35680393949721 * x7
        )
    )


def _landau_beta__n7_phidefault(eps, s0, r):
    # landau_beta, fixed: n = 7, phi = default; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_beta__n7_phidefault_body(eps, s0, r)


def _landau_beta__n7_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n7(s0, r)
    x0 = np.greater_equal(s0, 3.6720688074450352)
    # hi + lo = -3.6720688074450350693 (the rounding of hi added back)
    x4 = (s0 - 3.6720688074450352) + 9.6356182788849407e-17
    x6 = np.where(x0, 1, root0)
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
                - np.where(
                    x0,
                    0.27232605172662422 * x4,
                    -0.54465210345324844
                    * x4
                    * (x8 - 2)
                    / (13.484089326610802 * r + 2 * x8**2 - 6 * x8 + 4),
                )
            )
            + 121.35680393949721 * x7
        )
    )


def _landau_beta__n8(eps, s0, r, phi):
    # landau_beta, fixed: n = 8; 34 operations, 6 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_beta__n8_body(eps, s0, r, phi)


def _landau_beta__n8_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n8(s0, r)
    x0 = np.greater(s0, 3.6407188844978187)
    # hi + lo = -3.6407188844978187304 (the rounding of hi added back)
    x4 = (s0 - 3.6407188844978187) - 6.6731278765260039e-17
    x6 = np.where(x0, 1, root0)
    x7 = x6 * (eps + 1)
    x8 = deficit0
    x9 = eps - np.where(
        x0,
        0.27467102836695251 * x4,
        -0.54934205673390502 * x4 * (x8 - 2) / (13.254833995939041 * r + 2 * x8**2 - 6 * x8 + 4),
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
        )
    )


def _landau_beta__n8_phidefault(eps, s0, r):
    # landau_beta, fixed: n = 8, phi = default; 28 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_beta__n8_phidefault_body(eps, s0, r)


def _landau_beta__n8_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n8(s0, r)
    x0 = np.greater(s0, 3.6407188844978187)
    # hi + lo = -3.6407188844978187304 (the rounding of hi added back)
    x4 = (s0 - 3.6407188844978187) - 6.6731278765260039e-17
    x6 = np.where(x0, 1, root0)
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
                - np.where(
                    x0,
                    0.27467102836695251 * x4,
                    -0.54934205673390502
                    * x4
                    * (x8 - 2)
                    / (13.254833995939041 * r + 2 * x8**2 - 6 * x8 + 4),
                )
            )
            + 1.6568542494923801 * x7
        )
    )


def _landau_beta__n10(eps, s0, r, phi):
    # landau_beta, fixed: n = 10; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_beta__n10_body(eps, s0, r, phi)


def _landau_beta__n10_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n10(s0, r)
    x0 = np.greater_equal(s0, 3.6051058027908494)
    # hi + lo = -3.6051058027908491671 (the rounding of hi added back)
    x4 = (s0 - 3.6051058027908494) + 1.8930242548484907e-16
    x6 = np.where(x0, 1, root0)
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
                - np.where(
                    x0,
                    0.27738436947560929 * x4,
                    -0.55476873895121859
                    * x4
                    * (x8 - 2)
                    / (12.996787849316252 * r + 2 * x8**2 - 6 * x8 + 4),
                )
            )
            + 116.97109064384628 * x7
        )
    )


def _landau_beta__n10_phidefault(eps, s0, r):
    # landau_beta, fixed: n = 10, phi = default; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_beta__n10_phidefault_body(eps, s0, r)


def _landau_beta__n10_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n10(s0, r)
    x0 = np.greater_equal(s0, 3.6051058027908494)
    # hi + lo = -3.6051058027908491671 (the rounding of hi added back)
    x4 = (s0 - 3.6051058027908494) + 1.8930242548484907e-16
    x6 = np.where(x0, 1, root0)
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
                - np.where(
                    x0,
                    0.27738436947560929 * x4,
                    -0.55476873895121859
                    * x4
                    * (x8 - 2)
                    / (12.996787849316252 * r + 2 * x8**2 - 6 * x8 + 4),
                )
            )
            + 116.97109064384628 * x7
        )
    )


def _landau_beta__n12(eps, s0, r, phi):
    # landau_beta, fixed: n = 12; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_beta__n12_body(eps, s0, r, phi)


def _landau_beta__n12_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n12(s0, r)
    x0 = np.greater_equal(s0, 3.5863018886722142)
    # hi + lo = -3.5863018886722140964 (the rounding of hi added back)
    x4 = (s0 - 3.5863018886722142) + 1.2558248272769879e-16
    x6 = np.where(x0, 1, root0)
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
                - np.where(
                    x0,
                    0.27883876791260265 * x4,
                    -0.55767753582520529
                    * x4
                    * (x8 - 2)
                    / (12.861561236693889 * r + 2 * x8**2 - 6 * x8 + 4),
                )
            )
            + 57.877025565122501 * x7
        )
    )


def _landau_beta__n12_phidefault(eps, s0, r):
    # landau_beta, fixed: n = 12, phi = default; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_beta__n12_phidefault_body(eps, s0, r)


def _landau_beta__n12_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n12(s0, r)
    x0 = np.greater_equal(s0, 3.5863018886722142)
    # hi + lo = -3.5863018886722140964 (the rounding of hi added back)
    x4 = (s0 - 3.5863018886722142) + 1.2558248272769879e-16
    x6 = np.where(x0, 1, root0)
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
                - np.where(
                    x0,
                    0.27883876791260265 * x4,
                    -0.55767753582520529
                    * x4
                    * (x8 - 2)
                    / (12.861561236693889 * r + 2 * x8**2 - 6 * x8 + 4),
                )
            )
            + 57.877025565122501 * x7
        )
    )


def landau_bulk_modulus(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Quartic Landau approximation to K, in kappa_A A0 per reference area.

    .. math::

        K^{\mathrm{L}} = \begin{cases} \frac{\frac{d^{2}}{d \epsilon^{2}} E_{0}}{2 \ell^{2}}
        & \text{for}\: \epsilon \geq \epsilon_{*}\left(s_0,r\right)
        \\\frac{\frac{\partial^{2}}{\partial \epsilon^{2}} \left(E_{0} - \frac{\alpha^{2}}{4
        \beta}\right)}{2 \ell^{2}} & \text{otherwise} \end{cases}

    Parameters
    ----------
    eps : float or array_like
        imposed isotropic strain (dilation > 0, compression < 0).
        Domain: (-1, inf).
    s0 : float or array_like
        target shape index P0/sqrt(A0).
        Domain: (0, inf).
    r : float or array_like
        rigidity ratio kappa_P/(kappa_A A0).
        Domain: [0, inf).
    n : int, default 6
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8, 10, 12]; other values use the general form.
        A scalar integer (not an array).
    phi : float or array_like, default omitted
        orientation of the polygon: edge alpha points along 2 pi alpha/n + phi.
        Domain: (-inf, inf).
        Omitted: pi/2 (main-text orientation), evaluated in closed form.

    Returns
    -------
    float or ndarray
        Broadcast over the array arguments; a float for scalar arguments.

    Raises
    ------
    ValueError
        If an argument is outside its domain or is not finite (NaN and infinities
        are rejected, not propagated: mask them before calling), is beyond the
        double range (a long double of 1e400), or if the array arguments do not
        broadcast together. The message names the argument.
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    The bulk modulus of the quartic Landau energy, the approximation to bulk_modulus.

    (1/2 a_cell) d^2/d eps^2 of E0 - alpha^2/(4 beta) below eps* and of E0 above; equal to
    the exact K at eps* from below and differing from it by O(eps* - eps) further away
    (tests/physics/test_elasticity.py measures the rate). Meaningless where beta <= 0.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:landau_bulk_modulus``
    - n = 3: ``eq:vm:landau_bulk_modulus:n3``
    - n = 3, phi omitted: ``eq:vm:landau_bulk_modulus:n3_phidefault``
    - n = 4: ``eq:vm:landau_bulk_modulus:n4``
    - n = 4, phi omitted: ``eq:vm:landau_bulk_modulus:n4_phidefault``
    - n = 5: ``eq:vm:landau_bulk_modulus:n5``
    - n = 5, phi omitted: ``eq:vm:landau_bulk_modulus:n5_phidefault``
    - n = 6: ``eq:vm:landau_bulk_modulus:n6``
    - n = 6, phi omitted: ``eq:vm:landau_bulk_modulus:n6_phidefault``
    - n = 7: ``eq:vm:landau_bulk_modulus:n7``
    - n = 7, phi omitted: ``eq:vm:landau_bulk_modulus:n7_phidefault``
    - n = 8: ``eq:vm:landau_bulk_modulus:n8``
    - n = 8, phi omitted: ``eq:vm:landau_bulk_modulus:n8_phidefault``
    - n = 10: ``eq:vm:landau_bulk_modulus:n10``
    - n = 10, phi omitted: ``eq:vm:landau_bulk_modulus:n10_phidefault``
    - n = 12: ``eq:vm:landau_bulk_modulus:n12``
    - n = 12, phi omitted: ``eq:vm:landau_bulk_modulus:n12_phidefault``

    Paper: section IV, the Landau route to K.
    Derived in: derive.physics.landau.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 3 and phi is None:
        return _rt.evaluate(_landau_bulk_modulus__n3_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 4 and phi is None:
        return _rt.evaluate(_landau_bulk_modulus__n4_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 5 and phi is None:
        return _rt.evaluate(_landau_bulk_modulus__n5_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 6 and phi is None:
        return _rt.evaluate(_landau_bulk_modulus__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 7 and phi is None:
        return _rt.evaluate(_landau_bulk_modulus__n7_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 8 and phi is None:
        return _rt.evaluate(_landau_bulk_modulus__n8_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 10 and phi is None:
        return _rt.evaluate(_landau_bulk_modulus__n10_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 12 and phi is None:
        return _rt.evaluate(_landau_bulk_modulus__n12_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if phi is None:
        phi = 1.5707963267948966
    if n == 3:
        return _rt.evaluate(_landau_bulk_modulus__n3, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 4:
        return _rt.evaluate(_landau_bulk_modulus__n4, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 5:
        return _rt.evaluate(_landau_bulk_modulus__n5, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 6:
        return _rt.evaluate(_landau_bulk_modulus__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 7:
        return _rt.evaluate(_landau_bulk_modulus__n7, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 8:
        return _rt.evaluate(_landau_bulk_modulus__n8, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 10:
        return _rt.evaluate(_landau_bulk_modulus__n10, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 12:
        return _rt.evaluate(_landau_bulk_modulus__n12, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    return _rt.evaluate(
        _landau_bulk_modulus__general, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI), extra=(n,)
    )


def _landau_bulk_modulus__general(eps, s0, r, phi, n):
    # landau_bulk_modulus, fixed: none (general form); 100 operations, 29 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_bulk_modulus__general_body(eps, s0, r, phi, n)


def _landau_bulk_modulus__general_body(eps, s0, r, phi, n):
    root0, deficit0 = _positive_cubic_root__general(s0, r, n)
    x0 = eps + 1
    x1 = x0**2
    x2 = np.sqrt(n)
    x3 = np.tan(3.1415926535897931 / n)
    x4 = np.sqrt(x3)
    x5 = x2 * x4
    x6 = 2 * x5
    x7 = np.greater_equal(s0, x6)
    x8 = n * x3
    x9 = r * x8
    x10 = 2 * x9 - 1
    x13 = -s0 + x6
    x14 = -x13
    x16 = root0
    x17 = np.where(x7, 1, x16**2)
    x18 = 1 / (x2 * x4)
    x19 = (1 / 2) * x14 * x18
    x20 = deficit0
    x21 = x13 * x18 * (x20 - 2) / (2 * x20**2 - 6 * x20 + 4 * x9 + 4)
    x22 = np.where(x7, 1, x16)
    x23 = x22 * x8
    x24 = eps - np.where(x7, x19, x21)
    x25 = 36 * x0 * x23 + 226 * x23 * x24
    x26 = n**2 * x22 * x3**2 / x25
    x27 = r * x0
    x28 = n**3
    x29 = x3**3
    x30 = x24**2
    x31 = 1 / x25**2
    return np.where(
        np.where(x7, np.greater_equal(eps, x19), np.greater_equal(eps, x21)),
        3 * x1 * x17 + x10,
        -4942368 * n**4 * x27 * x3**4 * x30 * np.where(x7, 1, x16**3) / x25**3
        + 2 * n * r * x3
        + 37728 * r * x0 * x17 * x24 * x28 * x29 * x31
        + 18864 * r * x17 * x28 * x29 * x30 * x31
        - 144 * r * x24 * x26
        + 3 * x1 * x17
        - 72 * x26 * x27
        - 1,
    )


def _landau_bulk_modulus__n3(eps, s0, r, phi):
    # landau_bulk_modulus, fixed: n = 3; 80 operations, 20 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_bulk_modulus__n3_body(eps, s0, r, phi)


def _landau_bulk_modulus__n3_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n3(s0, r)
    x0 = eps + 1
    x1 = x0**2
    x2 = np.greater(s0, 4.559014113909555)
    x3 = 10.392304845413264 * r - 1
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    x6 = (s0 - 4.559014113909555) - 2.6242282493491248e-16
    x8 = root0
    x9 = np.where(x2, 1, x8**2)
    x10 = 0.2193456688254154 * x6
    x11 = deficit0
    x12 = (
        -0.43869133765083079 * x6 * (x11 - 2) / (20.784609690826528 * r + 2 * x11**2 - 6 * x11 + 4)
    )
    x13 = np.where(x2, 1, x8)
    x14 = x0 * x13
    x15 = eps - np.where(x2, x10, x12)
    x16 = x13 * x15
    x17 = np.cos(6 * phi)
    x18 = 187.06148721743875 * x14 + 249.41531628991834 * x16 * x17 + 1174.3304475316988 * x16
    x19 = r / x18
    x20 = 24 * x17 + 131
    x21 = x15**2
    x22 = 1 / x18**2
    return np.where(
        np.where(x2, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        3 * x1 * x9 + x3,
        40405.281238966767 * r * x0 * x15 * x20 * x22 * x9
        - 209952 * r * x0 * x20**2 * x21 * np.where(x2, 1, x8**3) / x18**3
        + 20202.640619483383 * r * x20 * x21 * x22 * x9
        + 10.392304845413264 * r
        + 3 * x1 * x9
        - 1944 * x14 * x19
        - 3888 * x16 * x19
        - 1,
    )


def _landau_bulk_modulus__n3_phidefault(eps, s0, r):
    # landau_bulk_modulus, fixed: n = 3, phi = default; 69 operations, 18 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_bulk_modulus__n3_phidefault_body(eps, s0, r)


def _landau_bulk_modulus__n3_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n3(s0, r)
    x0 = eps + 1
    x1 = x0**2
    x2 = np.greater(s0, 4.559014113909555)
    x3 = 10.392304845413264 * r - 1
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    x6 = (s0 - 4.559014113909555) - 2.6242282493491248e-16
    x8 = root0
    x9 = np.where(x2, 1, x8**2)
    x10 = 0.2193456688254154 * x6
    x11 = deficit0
    x12 = (
        -0.43869133765083079 * x6 * (x11 - 2) / (20.784609690826528 * r + 2 * x11**2 - 6 * x11 + 4)
    )
    x13 = np.where(x2, 1, x8)
    x14 = x0 * x13
    x15 = eps - np.where(x2, x10, x12)
    x16 = x13 * x15
    x17 = 187.06148721743875 * x14 + 924.9151312417805 * x16
    x18 = r / x17
    x19 = x15**2
    x20 = 1 / x17**2
    return np.where(
        np.where(x2, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        3 * x1 * x9 + x3,
        4323365.0925694443 * r * x0 * x15 * x20 * x9
        - 2403740448 * r * x0 * x19 * np.where(x2, 1, x8**3) / x17**3
        + 2161682.5462847222 * r * x19 * x20 * x9
        + 10.392304845413264 * r
        + 3 * x1 * x9
        - 1944 * x14 * x18
        - 3888 * x16 * x18
        - 1,
    )


def _landau_bulk_modulus__n4(eps, s0, r, phi):
    # landau_bulk_modulus, fixed: n = 4; 101 operations, 24 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_bulk_modulus__n4_body(eps, s0, r, phi)


def _landau_bulk_modulus__n4_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = eps + 1
    x1 = x0**2
    x2 = np.greater_equal(s0, 4)
    x3 = 8 * r - 1
    x6 = s0 - 4
    x8 = root0
    x9 = np.where(x2, 1, x8**2)
    x10 = (1 / 4) * s0 - 1
    x11 = deficit0
    x12 = -1 / 2 * x6 * (x11 - 2) / (16 * r + 2 * x11**2 - 6 * x11 + 4)
    x13 = np.where(x2, 1, x8)
    x14 = x0 * x13
    x15 = np.cos(4 * phi)
    x16 = x15**2
    x17 = eps - np.where(x2, x10, x12)
    x18 = x13 * x17
    x19 = np.cos(8 * phi)
    x20 = (
        144 * x14 * x15 + 24 * x14 * x16 + 216 * x14 - 16 * x15 * x18 - 60 * x18 * x19 + 1356 * x18
    )
    x21 = (x15 + 3) ** 2
    x22 = r * x21
    x23 = x22 / x20
    x24 = 32 * x15 + 6 * x16 - 15 * x19 + 393
    x25 = x17**2
    x26 = 1 / x20**2
    return np.where(
        np.where(x2, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        3 * x1 * x9 + x3,
        1536 * r * x0 * x17 * x21 * x24 * x26 * x9
        + 768 * r * x21 * x24 * x25 * x26 * x9
        + 8 * r
        - 3072 * x0 * x22 * x24**2 * x25 * np.where(x2, 1, x8**3) / x20**3
        + 3 * x1 * x9
        - 192 * x14 * x23
        - 384 * x18 * x23
        - 1,
    )


def _landau_bulk_modulus__n4_phidefault(eps, s0, r):
    # landau_bulk_modulus, fixed: n = 4, phi = default; 69 operations, 18 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_bulk_modulus__n4_phidefault_body(eps, s0, r)


def _landau_bulk_modulus__n4_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = eps + 1
    x1 = x0**2
    x2 = np.greater_equal(s0, 4)
    x3 = 8 * r - 1
    x6 = s0 - 4
    x8 = root0
    x9 = np.where(x2, 1, x8**2)
    x10 = (1 / 4) * s0 - 1
    x11 = deficit0
    x12 = -1 / 2 * x6 * (x11 - 2) / (16 * r + 2 * x11**2 - 6 * x11 + 4)
    x13 = np.where(x2, 1, x8)
    x14 = x0 * x13
    x15 = eps - np.where(x2, x10, x12)
    x16 = x13 * x15
    x17 = 6 * x14 + 20 * x16
    x18 = r / x17
    x19 = x15**2
    x20 = 1 / x17**2
    return np.where(
        np.where(x2, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        3 * x1 * x9 + x3,
        2496 * r * x0 * x15 * x20 * x9
        - 32448 * r * x0 * x19 * np.where(x2, 1, x8**3) / x17**3
        + 1248 * r * x19 * x20 * x9
        + 8 * r
        + 3 * x1 * x9
        - 48 * x14 * x18
        - 96 * x16 * x18
        - 1,
    )


def _landau_bulk_modulus__n5(eps, s0, r, phi):
    # landau_bulk_modulus, fixed: n = 5; 69 operations, 18 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_bulk_modulus__n5_body(eps, s0, r, phi)


def _landau_bulk_modulus__n5_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = eps + 1
    x1 = x0**2
    x2 = np.greater(s0, 3.8119352775338693)
    x3 = 7.2654252800536092 * r - 1
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x6 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x8 = root0
    x9 = np.where(x2, 1, x8**2)
    x10 = 0.26233393990019416 * x6
    x11 = deficit0
    x12 = (
        -0.52466787980038831 * x6 * (x11 - 2) / (14.530850560107218 * r + 2 * x11**2 - 6 * x11 + 4)
    )
    x13 = np.where(x2, 1, x8)
    x14 = x0 * x13
    x15 = eps - np.where(x2, x10, x12)
    x16 = x13 * x15
    x17 = 130.77765504096496 * x14 + 820.99305664605777 * x16
    x18 = r / x17
    x19 = x15**2
    x20 = 1 / x17**2
    return np.where(
        np.where(x2, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        3 * x1 * x9 + x3,
        1808659.9360225473 * r * x0 * x15 * x20 * x9
        - 860714777.25399244 * r * x0 * x19 * np.where(x2, 1, x8**3) / x17**3
        + 904329.96801127365 * r * x19 * x20 * x9
        + 7.2654252800536092 * r
        + 3 * x1 * x9
        - 950.1552810007571 * x14 * x18
        - 1900.3105620015142 * x16 * x18
        - 1,
    )


def _landau_bulk_modulus__n5_phidefault(eps, s0, r):
    # landau_bulk_modulus, fixed: n = 5, phi = default; 69 operations, 18 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_bulk_modulus__n5_phidefault_body(eps, s0, r)


def _landau_bulk_modulus__n5_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = eps + 1
    x1 = x0**2
    x2 = np.greater(s0, 3.8119352775338693)
    x3 = 7.2654252800536092 * r - 1
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x6 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x8 = root0
    x9 = np.where(x2, 1, x8**2)
    x10 = 0.26233393990019416 * x6
    x11 = deficit0
    x12 = (
        -0.52466787980038831 * x6 * (x11 - 2) / (14.530850560107218 * r + 2 * x11**2 - 6 * x11 + 4)
    )
    x13 = np.where(x2, 1, x8)
    x14 = x0 * x13
    x15 = eps - np.where(x2, x10, x12)
    x16 = x13 * x15
    x17 = 130.77765504096496 * x14 + 820.99305664605777 * x16
    x18 = r / x17
    x19 = x15**2
    x20 = 1 / x17**2
    return np.where(
        np.where(x2, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        3 * x1 * x9 + x3,
        1808659.9360225473 * r * x0 * x15 * x20 * x9
        - 860714777.25399244 * r * x0 * x19 * np.where(x2, 1, x8**3) / x17**3
        + 904329.96801127365 * r * x19 * x20 * x9
        + 7.2654252800536092 * r
        + 3 * x1 * x9
        - 950.1552810007571 * x14 * x18
        - 1900.3105620015142 * x16 * x18
        - 1,
    )


def _landau_bulk_modulus__n6(eps, s0, r, phi):
    # landau_bulk_modulus, fixed: n = 6; 80 operations, 20 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_bulk_modulus__n6_body(eps, s0, r, phi)


def _landau_bulk_modulus__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = eps + 1
    x1 = x0**2
    x2 = np.greater(s0, 3.7224194364083982)
    x3 = 6.9282032302755088 * r - 1
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x6 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x8 = root0
    x9 = np.where(x2, 1, x8**2)
    x10 = 0.2686424829558855 * x6
    x11 = deficit0
    x12 = -0.537284965911771 * x6 * (x11 - 2) / (13.856406460551018 * r + 2 * x11**2 - 6 * x11 + 4)
    x13 = np.where(x2, 1, x8)
    x14 = x0 * x13
    x15 = eps - np.where(x2, x10, x12)
    x16 = x13 * x15
    x17 = np.cos(6 * phi)
    x18 = 124.70765814495917 * x14 + 166.27687752661222 * x16 * x17 + 782.88696502113248 * x16
    x19 = r / x18
    x20 = 24 * x17 + 131
    x21 = x15**2
    x22 = 1 / x18**2
    return np.where(
        np.where(x2, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        3 * x1 * x9 + x3,
        11971.93518191608 * r * x0 * x15 * x20 * x22 * x9
        - 41472 * r * x0 * x20**2 * x21 * np.where(x2, 1, x8**3) / x18**3
        + 5985.9675909580401 * r * x20 * x21 * x22 * x9
        + 6.9282032302755088 * r
        + 3 * x1 * x9
        - 864 * x14 * x19
        - 1728 * x16 * x19
        - 1,
    )


def _landau_bulk_modulus__n6_phidefault(eps, s0, r):
    # landau_bulk_modulus, fixed: n = 6, phi = default; 69 operations, 18 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_bulk_modulus__n6_phidefault_body(eps, s0, r)


def _landau_bulk_modulus__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = eps + 1
    x1 = x0**2
    x2 = np.greater(s0, 3.7224194364083982)
    x3 = 6.9282032302755088 * r - 1
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x6 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x8 = root0
    x9 = np.where(x2, 1, x8**2)
    x10 = 0.2686424829558855 * x6
    x11 = deficit0
    x12 = -0.537284965911771 * x6 * (x11 - 2) / (13.856406460551018 * r + 2 * x11**2 - 6 * x11 + 4)
    x13 = np.where(x2, 1, x8)
    x14 = x0 * x13
    x15 = eps - np.where(x2, x10, x12)
    x16 = x13 * x15
    x17 = 124.70765814495917 * x14 + 616.61008749452037 * x16
    x18 = r / x17
    x19 = x15**2
    x20 = 1 / x17**2
    return np.where(
        np.where(x2, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        3 * x1 * x9 + x3,
        1280997.0644650206 * r * x0 * x15 * x20 * x9
        - 474812928 * r * x0 * x19 * np.where(x2, 1, x8**3) / x17**3
        + 640498.53223251028 * r * x19 * x20 * x9
        + 6.9282032302755088 * r
        + 3 * x1 * x9
        - 864 * x14 * x18
        - 1728 * x16 * x18
        - 1,
    )


def _landau_bulk_modulus__n7(eps, s0, r, phi):
    # landau_bulk_modulus, fixed: n = 7; 69 operations, 18 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_bulk_modulus__n7_body(eps, s0, r, phi)


def _landau_bulk_modulus__n7_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n7(s0, r)
    x0 = eps + 1
    x1 = x0**2
    x2 = np.greater_equal(s0, 3.6720688074450352)
    x3 = 6.7420446633054008 * r - 1
    # hi + lo = -3.6720688074450350693 (the rounding of hi added back)
    x6 = (s0 - 3.6720688074450352) + 9.6356182788849407e-17
    x8 = root0
    x9 = np.where(x2, 1, x8**2)
    x10 = 0.27232605172662422 * x6
    x11 = deficit0
    x12 = (
        -0.54465210345324844 * x6 * (x11 - 2) / (13.484089326610802 * r + 2 * x11**2 - 6 * x11 + 4)
    )
    x13 = np.where(x2, 1, x8)
    x14 = x0 * x13
    x15 = eps - np.where(x2, x10, x12)
    x16 = x13 * x15
    x17 = 121.35680393949721 * x14 + 761.85104695351026 * x16
    x18 = r / x17
    x19 = x15**2
    x20 = 1 / x17**2
    return np.where(
        np.where(x2, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        3 * x1 * x9 + x3,
        1445268.9487890773 * r * x0 * x15 * x20 * x9
        - 638236441.11119854 * r * x0 * x19 * np.where(x2, 1, x8**3) / x17**3
        + 722634.47439453867 * r * x19 * x20 * x9
        + 6.7420446633054008 * r
        + 3 * x1 * x9
        - 818.19299235608707 * x14 * x18
        - 1636.3859847121741 * x16 * x18
        - 1,
    )


def _landau_bulk_modulus__n7_phidefault(eps, s0, r):
    # landau_bulk_modulus, fixed: n = 7, phi = default; 69 operations, 18 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_bulk_modulus__n7_phidefault_body(eps, s0, r)


def _landau_bulk_modulus__n7_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n7(s0, r)
    x0 = eps + 1
    x1 = x0**2
    x2 = np.greater_equal(s0, 3.6720688074450352)
    x3 = 6.7420446633054008 * r - 1
    # hi + lo = -3.6720688074450350693 (the rounding of hi added back)
    x6 = (s0 - 3.6720688074450352) + 9.6356182788849407e-17
    x8 = root0
    x9 = np.where(x2, 1, x8**2)
    x10 = 0.27232605172662422 * x6
    x11 = deficit0
    x12 = (
        -0.54465210345324844 * x6 * (x11 - 2) / (13.484089326610802 * r + 2 * x11**2 - 6 * x11 + 4)
    )
    x13 = np.where(x2, 1, x8)
    x14 = x0 * x13
    x15 = eps - np.where(x2, x10, x12)
    x16 = x13 * x15
    x17 = 121.35680393949721 * x14 + 761.85104695351026 * x16
    x18 = r / x17
    x19 = x15**2
    x20 = 1 / x17**2
    return np.where(
        np.where(x2, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        3 * x1 * x9 + x3,
        1445268.9487890773 * r * x0 * x15 * x20 * x9
        - 638236441.11119854 * r * x0 * x19 * np.where(x2, 1, x8**3) / x17**3
        + 722634.47439453867 * r * x19 * x20 * x9
        + 6.7420446633054008 * r
        + 3 * x1 * x9
        - 818.19299235608707 * x14 * x18
        - 1636.3859847121741 * x16 * x18
        - 1,
    )


def _landau_bulk_modulus__n8(eps, s0, r, phi):
    # landau_bulk_modulus, fixed: n = 8; 77 operations, 21 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_bulk_modulus__n8_body(eps, s0, r, phi)


def _landau_bulk_modulus__n8_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n8(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.6407188844978187)
    x2 = 6.6274169979695206 * r - 1
    # hi + lo = -3.6407188844978187304 (the rounding of hi added back)
    x5 = (s0 - 3.6407188844978187) - 6.6731278765260039e-17
    x7 = root0
    x8 = np.where(x1, 1, x7**2)
    x9 = 3 * x0**2 * x8 + x2
    x10 = 0.27467102836695251 * x5
    x11 = deficit0
    x12 = (
        -0.54934205673390502 * x5 * (x11 - 2) / (13.254833995939041 * r + 2 * x11**2 - 6 * x11 + 4)
    )
    x13 = np.cos(8 * phi)
    # hi + lo = -54.261976670875451393 (the rounding of hi added back)
    x14 = (2.0710678118654751 * x13 - 54.261976670875448) - 3.1010127090539067e-15
    x15 = eps - np.where(x1, x10, x12)
    x16 = 13.254833995939041 * x15**2 * x8
    x17 = np.where(x1, 1, x7)
    x18 = x0 * x17
    x19 = x15 * x17
    x20 = 3.6407188844978187 * x19
    x21 = 4.5508986056222733 * x13 * x20 - 59.64675298172569 * x18 - 374.4490603852779 * x19
    x22 = 1 / x21**2
    x23 = 1 / (x21)
    return np.where(
        np.where(x1, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        x9,
        1908.6960954152221 * r * x0 * x14**2 * x16 * x17 / x21**3
        - 1737.2564798363624 * r * x0 * x14 * x17 * x20 * x22
        - 238.58701192690276 * r * x14 * x16 * x22
        + 395.30390458477802 * r * x18 * x23
        + 217.15705997954529 * r * x20 * x23
        + x9,
    )


def _landau_bulk_modulus__n8_phidefault(eps, s0, r):
    # landau_bulk_modulus, fixed: n = 8, phi = default; 66 operations, 19 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_bulk_modulus__n8_phidefault_body(eps, s0, r)


def _landau_bulk_modulus__n8_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n8(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.6407188844978187)
    x2 = 6.6274169979695206 * r - 1
    # hi + lo = -3.6407188844978187304 (the rounding of hi added back)
    x5 = (s0 - 3.6407188844978187) - 6.6731278765260039e-17
    x7 = root0
    x8 = np.where(x1, 1, x7**2)
    x9 = 3 * x0**2 * x8 + x2
    x10 = 0.27467102836695251 * x5
    x11 = deficit0
    x12 = (
        -0.54934205673390502 * x5 * (x11 - 2) / (13.254833995939041 * r + 2 * x11**2 - 6 * x11 + 4)
    )
    x13 = np.where(x1, 1, x7)
    x14 = x0 * x13
    x15 = eps - np.where(x1, x10, x12)
    x16 = x13 * x15
    x17 = 1.6568542494923801 * x14 + 9.9411254969542817 * x16
    x18 = 1 / (x17)
    x19 = 13.254833995939041 * x15**2 * x8
    x20 = 1 / x17**2
    x21 = 3.6407188844978187 * x16
    return np.where(
        np.where(x1, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        x9,
        69.960643984463033 * r * x0 * x13 * x20 * x21
        - 111.43432900506518 * r * x0 * x13 * x19 / x17**3
        - 10.980664016243834 * r * x14 * x18
        - 6.032140554987369 * r * x18 * x21
        + 9.6080810142133544 * r * x19 * x20
        + x9,
    )


def _landau_bulk_modulus__n10(eps, s0, r, phi):
    # landau_bulk_modulus, fixed: n = 10; 66 operations, 19 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_bulk_modulus__n10_body(eps, s0, r, phi)


def _landau_bulk_modulus__n10_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n10(s0, r)
    x0 = eps + 1
    x1 = np.greater_equal(s0, 3.6051058027908494)
    x2 = 6.4983939246581262 * r - 1
    # hi + lo = -3.6051058027908491671 (the rounding of hi added back)
    x5 = (s0 - 3.6051058027908494) + 1.8930242548484907e-16
    x7 = root0
    x8 = np.where(x1, 1, x7**2)
    x9 = 3 * x0**2 * x8 + x2
    x10 = 0.27738436947560929 * x5
    x11 = deficit0
    x12 = (
        -0.55476873895121859 * x5 * (x11 - 2) / (12.996787849316252 * r + 2 * x11**2 - 6 * x11 + 4)
    )
    x13 = eps - np.where(x1, x10, x12)
    x14 = 12.996787849316252 * x13**2 * x8
    x15 = np.where(x1, 1, x7)
    x16 = x0 * x15
    x17 = x13 * x15
    x18 = 116.97109064384628 * x16 + 734.31851348636826 * x17
    x19 = 1 / x18**2
    x20 = 1 / (x18)
    x21 = 3.6051058027908494 * x17
    return np.where(
        np.where(x1, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        x9,
        -42384123.202529244 * r * x0 * x14 * x15 / x18**3
        + 358983.00123084331 * r * x0 * x15 * x19 * x21
        + 49788.136724439675 * r * x14 * x19
        - 760.1242248006057 * r * x16 * x20
        - 421.69315763890461 * r * x20 * x21
        + x9,
    )


def _landau_bulk_modulus__n10_phidefault(eps, s0, r):
    # landau_bulk_modulus, fixed: n = 10, phi = default; 66 operations, 19 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_bulk_modulus__n10_phidefault_body(eps, s0, r)


def _landau_bulk_modulus__n10_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n10(s0, r)
    x0 = eps + 1
    x1 = np.greater_equal(s0, 3.6051058027908494)
    x2 = 6.4983939246581262 * r - 1
    # hi + lo = -3.6051058027908491671 (the rounding of hi added back)
    x5 = (s0 - 3.6051058027908494) + 1.8930242548484907e-16
    x7 = root0
    x8 = np.where(x1, 1, x7**2)
    x9 = 3 * x0**2 * x8 + x2
    x10 = 0.27738436947560929 * x5
    x11 = deficit0
    x12 = (
        -0.55476873895121859 * x5 * (x11 - 2) / (12.996787849316252 * r + 2 * x11**2 - 6 * x11 + 4)
    )
    x13 = eps - np.where(x1, x10, x12)
    x14 = 12.996787849316252 * x13**2 * x8
    x15 = np.where(x1, 1, x7)
    x16 = x0 * x15
    x17 = x13 * x15
    x18 = 116.97109064384628 * x16 + 734.31851348636826 * x17
    x19 = 1 / x18**2
    x20 = 1 / (x18)
    x21 = 3.6051058027908494 * x17
    return np.where(
        np.where(x1, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        x9,
        -42384123.202529244 * r * x0 * x14 * x15 / x18**3
        + 358983.00123084331 * r * x0 * x15 * x19 * x21
        + 49788.136724439675 * r * x14 * x19
        - 760.1242248006057 * r * x16 * x20
        - 421.69315763890461 * r * x20 * x21
        + x9,
    )


def _landau_bulk_modulus__n12(eps, s0, r, phi):
    # landau_bulk_modulus, fixed: n = 12; 66 operations, 19 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_bulk_modulus__n12_body(eps, s0, r, phi)


def _landau_bulk_modulus__n12_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n12(s0, r)
    x0 = eps + 1
    x1 = np.greater_equal(s0, 3.5863018886722142)
    x2 = 6.4307806183469447 * r - 1
    # hi + lo = -3.5863018886722140964 (the rounding of hi added back)
    x5 = (s0 - 3.5863018886722142) + 1.2558248272769879e-16
    x7 = root0
    x8 = np.where(x1, 1, x7**2)
    x9 = 3 * x0**2 * x8 + x2
    x10 = 0.27883876791260265 * x5
    x11 = deficit0
    x12 = (
        -0.55767753582520529 * x5 * (x11 - 2) / (12.861561236693889 * r + 2 * x11**2 - 6 * x11 + 4)
    )
    x13 = eps - np.where(x1, x10, x12)
    x14 = 12.861561236693889 * x13**2 * x8
    x15 = np.where(x1, 1, x7)
    x16 = x0 * x15
    x17 = x13 * x15
    x18 = 57.877025565122501 * x16 + 363.33910493660238 * x17
    x19 = 1 / x18**2
    x20 = 1 / (x18)
    x21 = 3.5863018886722142 * x17
    return np.where(
        np.where(x1, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        x9,
        -5134358.580912686 * r * x0 * x14 * x15 / x18**3
        + 87429.509662485012 * r * x0 * x15 * x19 * x21
        + 12189.368376745155 * r * x14 * x19
        - 372.19445425176042 * r * x16 * x20
        - 207.56448609492887 * r * x20 * x21
        + x9,
    )


def _landau_bulk_modulus__n12_phidefault(eps, s0, r):
    # landau_bulk_modulus, fixed: n = 12, phi = default; 66 operations, 19 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_bulk_modulus__n12_phidefault_body(eps, s0, r)


def _landau_bulk_modulus__n12_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n12(s0, r)
    x0 = eps + 1
    x1 = np.greater_equal(s0, 3.5863018886722142)
    x2 = 6.4307806183469447 * r - 1
    # hi + lo = -3.5863018886722140964 (the rounding of hi added back)
    x5 = (s0 - 3.5863018886722142) + 1.2558248272769879e-16
    x7 = root0
    x8 = np.where(x1, 1, x7**2)
    x9 = 3 * x0**2 * x8 + x2
    x10 = 0.27883876791260265 * x5
    x11 = deficit0
    x12 = (
        -0.55767753582520529 * x5 * (x11 - 2) / (12.861561236693889 * r + 2 * x11**2 - 6 * x11 + 4)
    )
    x13 = eps - np.where(x1, x10, x12)
    x14 = 12.861561236693889 * x13**2 * x8
    x15 = np.where(x1, 1, x7)
    x16 = x0 * x15
    x17 = x13 * x15
    x18 = 57.877025565122501 * x16 + 363.33910493660238 * x17
    x19 = 1 / x18**2
    x20 = 1 / (x18)
    x21 = 3.5863018886722142 * x17
    return np.where(
        np.where(x1, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        x9,
        -5134358.580912686 * r * x0 * x14 * x15 / x18**3
        + 87429.509662485012 * r * x0 * x15 * x19 * x21
        + 12189.368376745155 * r * x14 * x19
        - 372.19445425176042 * r * x16 * x20
        - 207.56448609492887 * r * x20 * x21
        + x9,
    )


def landau_cubic_term(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Coefficient of the energy's cubic tilt term (odd order), in kappa_A A0^2.

    .. math::

        e_{3} = 0

    Parameters
    ----------
    eps : float or array_like
        imposed isotropic strain (dilation > 0, compression < 0).
        Domain: (-1, inf).
    s0 : float or array_like
        target shape index P0/sqrt(A0).
        Domain: (0, inf).
    r : float or array_like
        rigidity ratio kappa_P/(kappa_A A0).
        Domain: [0, inf).
    n : int, default 6
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8, 10, 12]; other values use the general form.
        A scalar integer (not an array).
    phi : float or array_like, default omitted
        orientation of the polygon: edge alpha points along 2 pi alpha/n + phi.
        Domain: (-inf, inf).
        Omitted: pi/2 (main-text orientation), evaluated in closed form.

    Returns
    -------
    float or ndarray
        Broadcast over the array arguments; a float for scalar arguments.

    Raises
    ------
    ValueError
        If an argument is outside its domain or is not finite (NaN and infinities
        are rejected, not propagated: mask them before calling), is beyond the
        double range (a long double of 1e400), or if the array arguments do not
        broadcast together. The message names the argument.
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    The coefficient of theta^3.

    Coefficient of the energy's expansion in theta itself (not tan theta), at the ground-
    state size ell(s0, r; n). Odd order 3: zero for every n except n in [3, 4, 6]; for those
    it is proportional to sin(k phi) harmonics (k the multiples of n up to 6), so it
    vanishes at phi = 0 and at the main-text orientation phi = pi/2, and not for a general
    orientation: there the Landau energy has an odd term. The general form (symbolic n) is
    used for every n without a closed form; it is exact for those n. Near eps* the tension
    p0 - s0 is evaluated as s0* ell (eps - eps*), so the coefficient keeps its relative
    accuracy.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:landau_cubic_term``
    - n = 3: ``eq:vm:landau_cubic_term:n3``
    - n = 3, phi omitted: ``eq:vm:landau_cubic_term:n3_phidefault``
    - n = 4: ``eq:vm:landau_cubic_term:n4``
    - n = 4, phi omitted: ``eq:vm:landau_cubic_term:n4_phidefault``
    - n = 5: ``eq:vm:landau_cubic_term:n5``
    - n = 5, phi omitted: ``eq:vm:landau_cubic_term:n5_phidefault``
    - n = 6: ``eq:vm:landau_cubic_term:n6``
    - n = 6, phi omitted: ``eq:vm:landau_cubic_term:n6_phidefault``
    - n = 7: ``eq:vm:landau_cubic_term:n7``
    - n = 7, phi omitted: ``eq:vm:landau_cubic_term:n7_phidefault``
    - n = 8: ``eq:vm:landau_cubic_term:n8``
    - n = 8, phi omitted: ``eq:vm:landau_cubic_term:n8_phidefault``
    - n = 10: ``eq:vm:landau_cubic_term:n10``
    - n = 10, phi omitted: ``eq:vm:landau_cubic_term:n10_phidefault``
    - n = 12: ``eq:vm:landau_cubic_term:n12``
    - n = 12, phi omitted: ``eq:vm:landau_cubic_term:n12_phidefault``

    Paper: section IV (the paper's expansion has no odd terms).
    Derived in: derive.physics.landau.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 3 and phi is None:
        return _rt.evaluate(_landau_cubic_term__n3_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 4 and phi is None:
        return _rt.evaluate(_landau_cubic_term__n4_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 5 and phi is None:
        return _rt.evaluate(_landau_cubic_term__n5_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 6 and phi is None:
        return _rt.evaluate(_landau_cubic_term__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 7 and phi is None:
        return _rt.evaluate(_landau_cubic_term__n7_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 8 and phi is None:
        return _rt.evaluate(_landau_cubic_term__n8_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 10 and phi is None:
        return _rt.evaluate(_landau_cubic_term__n10_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 12 and phi is None:
        return _rt.evaluate(_landau_cubic_term__n12_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if phi is None:
        phi = 1.5707963267948966
    if n == 3:
        return _rt.evaluate(_landau_cubic_term__n3, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 4:
        return _rt.evaluate(_landau_cubic_term__n4, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 5:
        return _rt.evaluate(_landau_cubic_term__n5, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 6:
        return _rt.evaluate(_landau_cubic_term__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 7:
        return _rt.evaluate(_landau_cubic_term__n7, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 8:
        return _rt.evaluate(_landau_cubic_term__n8, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 10:
        return _rt.evaluate(_landau_cubic_term__n10, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 12:
        return _rt.evaluate(_landau_cubic_term__n12, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    return _rt.evaluate(
        _landau_cubic_term__general, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI), extra=(n,)
    )


def _landau_cubic_term__general(eps, s0, r, phi, n):
    # landau_cubic_term, fixed: none (general form); 0 operations, 0 intermediates
    return 0


def _landau_cubic_term__n3(eps, s0, r, phi):
    # landau_cubic_term, fixed: n = 3; 28 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_cubic_term__n3_body(eps, s0, r, phi)


def _landau_cubic_term__n3_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n3(s0, r)
    x0 = np.greater(s0, 4.559014113909555)
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    x4 = (s0 - 4.559014113909555) - 2.6242282493491248e-16
    x6 = deficit0
    return (
        -0.3247595264191645
        * r
        * (eps + 1)
        * (
            eps
            - np.where(
                x0,
                0.2193456688254154 * x4,
                -0.43869133765083079
                * x4
                * (x6 - 2)
                / (20.784609690826528 * r + 2 * x6**2 - 6 * x6 + 4),
            )
        )
        * np.where(x0, 1, root0**2)
        * np.sin(6 * phi)
    )


def _landau_cubic_term__n3_phidefault(eps, s0, r):
    # landau_cubic_term, fixed: n = 3, phi = default; 0 operations, 0 intermediates
    return 0


def _landau_cubic_term__n4(eps, s0, r, phi):
    # landau_cubic_term, fixed: n = 4; 26 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_cubic_term__n4_body(eps, s0, r, phi)


def _landau_cubic_term__n4_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = np.greater_equal(s0, 4)
    x4 = s0 - 4
    x6 = deficit0
    return (
        r
        * (eps + 1)
        * (
            eps
            - np.where(
                x0, (1 / 4) * s0 - 1, -1 / 2 * x4 * (x6 - 2) / (16 * r + 2 * x6**2 - 6 * x6 + 4)
            )
        )
        * np.where(x0, 1, root0**2)
        * np.sin(4 * phi)
    )


def _landau_cubic_term__n4_phidefault(eps, s0, r):
    # landau_cubic_term, fixed: n = 4, phi = default; 0 operations, 0 intermediates
    return 0


def _landau_cubic_term__n5(eps, s0, r, phi):
    # landau_cubic_term, fixed: n = 5; 0 operations, 0 intermediates
    return 0


def _landau_cubic_term__n5_phidefault(eps, s0, r):
    # landau_cubic_term, fixed: n = 5, phi = default; 0 operations, 0 intermediates
    return 0


def _landau_cubic_term__n6(eps, s0, r, phi):
    # landau_cubic_term, fixed: n = 6; 28 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_cubic_term__n6_body(eps, s0, r, phi)


def _landau_cubic_term__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x4 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x6 = deficit0
    return (
        -0.21650635094610965
        * r
        * (eps + 1)
        * (
            eps
            - np.where(
                x0,
                0.2686424829558855 * x4,
                -0.537284965911771
                * x4
                * (x6 - 2)
                / (13.856406460551018 * r + 2 * x6**2 - 6 * x6 + 4),
            )
        )
        * np.where(x0, 1, root0**2)
        * np.sin(6 * phi)
    )


def _landau_cubic_term__n6_phidefault(eps, s0, r):
    # landau_cubic_term, fixed: n = 6, phi = default; 0 operations, 0 intermediates
    return 0


def _landau_cubic_term__n7(eps, s0, r, phi):
    # landau_cubic_term, fixed: n = 7; 0 operations, 0 intermediates
    return 0


def _landau_cubic_term__n7_phidefault(eps, s0, r):
    # landau_cubic_term, fixed: n = 7, phi = default; 0 operations, 0 intermediates
    return 0


def _landau_cubic_term__n8(eps, s0, r, phi):
    # landau_cubic_term, fixed: n = 8; 0 operations, 0 intermediates
    return 0


def _landau_cubic_term__n8_phidefault(eps, s0, r):
    # landau_cubic_term, fixed: n = 8, phi = default; 0 operations, 0 intermediates
    return 0


def _landau_cubic_term__n10(eps, s0, r, phi):
    # landau_cubic_term, fixed: n = 10; 0 operations, 0 intermediates
    return 0


def _landau_cubic_term__n10_phidefault(eps, s0, r):
    # landau_cubic_term, fixed: n = 10, phi = default; 0 operations, 0 intermediates
    return 0


def _landau_cubic_term__n12(eps, s0, r, phi):
    # landau_cubic_term, fixed: n = 12; 0 operations, 0 intermediates
    return 0


def _landau_cubic_term__n12_phidefault(eps, s0, r):
    # landau_cubic_term, fixed: n = 12, phi = default; 0 operations, 0 intermediates
    return 0


def landau_gamma(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Landau coefficient gamma, of the sextic tilt term, in kappa_A A0^2.

    .. math::

        \gamma = \frac{\ell r \left(\epsilon + 1\right) \left(10170 \ell n \left(\epsilon +
        1\right) \tan{\left(\frac{\pi}{n} \right)} + 13133 \sqrt{n} \left(2 \ell \sqrt{n}
        \left(\epsilon + 1\right) \sqrt{\tan{\left(\frac{\pi}{n} \right)}} - s_0\right)
        \sqrt{\tan{\left(\frac{\pi}{n} \right)}}\right)}{20480}

    Parameters
    ----------
    eps : float or array_like
        imposed isotropic strain (dilation > 0, compression < 0).
        Domain: (-1, inf).
    s0 : float or array_like
        target shape index P0/sqrt(A0).
        Domain: (0, inf).
    r : float or array_like
        rigidity ratio kappa_P/(kappa_A A0).
        Domain: [0, inf).
    n : int, default 6
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8, 10, 12]; other values use the general form.
        A scalar integer (not an array).
    phi : float or array_like, default omitted
        orientation of the polygon: edge alpha points along 2 pi alpha/n + phi.
        Domain: (-inf, inf).
        Omitted: pi/2 (main-text orientation), evaluated in closed form.

    Returns
    -------
    float or ndarray
        Broadcast over the array arguments; a float for scalar arguments.

    Raises
    ------
    ValueError
        If an argument is outside its domain or is not finite (NaN and infinities
        are rejected, not propagated: mask them before calling), is beyond the
        double range (a long double of 1e400), or if the array arguments do not
        broadcast together. The message names the argument.
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    The energy's term gamma/6 theta^6.

    Coefficient of the energy's expansion in theta itself (not tan theta), at the ground-
    state size ell(s0, r; n). Independent of the orientation phi except for n in [3, 4, 5,
    6, 8, 10, 12], where harmonics cos(k phi) (k a multiple of n) enter; closed forms are
    emitted for those n with phi as an argument. The general form (symbolic n) is used for
    every n without a closed form; it is exact for those n. Near eps* the tension p0 - s0 is
    evaluated as s0* ell (eps - eps*), so the coefficient keeps its relative accuracy.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:landau_gamma``
    - n = 3: ``eq:vm:landau_gamma:n3``
    - n = 3, phi omitted: ``eq:vm:landau_gamma:n3_phidefault``
    - n = 4: ``eq:vm:landau_gamma:n4``
    - n = 4, phi omitted: ``eq:vm:landau_gamma:n4_phidefault``
    - n = 5: ``eq:vm:landau_gamma:n5``
    - n = 5, phi omitted: ``eq:vm:landau_gamma:n5_phidefault``
    - n = 6: ``eq:vm:landau_gamma:n6``
    - n = 6, phi omitted: ``eq:vm:landau_gamma:n6_phidefault``
    - n = 7: ``eq:vm:landau_gamma:n7``
    - n = 7, phi omitted: ``eq:vm:landau_gamma:n7_phidefault``
    - n = 8: ``eq:vm:landau_gamma:n8``
    - n = 8, phi omitted: ``eq:vm:landau_gamma:n8_phidefault``
    - n = 10: ``eq:vm:landau_gamma:n10``
    - n = 10, phi omitted: ``eq:vm:landau_gamma:n10_phidefault``
    - n = 12: ``eq:vm:landau_gamma:n12``
    - n = 12, phi omitted: ``eq:vm:landau_gamma:n12_phidefault``

    Paper: section IV, the O(theta^6) remainder.
    Derived in: derive.physics.landau.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 3 and phi is None:
        return _rt.evaluate(_landau_gamma__n3_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 4 and phi is None:
        return _rt.evaluate(_landau_gamma__n4_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 5 and phi is None:
        return _rt.evaluate(_landau_gamma__n5_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 6 and phi is None:
        return _rt.evaluate(_landau_gamma__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 7 and phi is None:
        return _rt.evaluate(_landau_gamma__n7_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 8 and phi is None:
        return _rt.evaluate(_landau_gamma__n8_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 10 and phi is None:
        return _rt.evaluate(_landau_gamma__n10_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 12 and phi is None:
        return _rt.evaluate(_landau_gamma__n12_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if phi is None:
        phi = 1.5707963267948966
    if n == 3:
        return _rt.evaluate(_landau_gamma__n3, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 4:
        return _rt.evaluate(_landau_gamma__n4, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 5:
        return _rt.evaluate(_landau_gamma__n5, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 6:
        return _rt.evaluate(_landau_gamma__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 7:
        return _rt.evaluate(_landau_gamma__n7, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 8:
        return _rt.evaluate(_landau_gamma__n8, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 10:
        return _rt.evaluate(_landau_gamma__n10, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 12:
        return _rt.evaluate(_landau_gamma__n12, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    return _rt.evaluate(
        _landau_gamma__general, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI), extra=(n,)
    )


def _landau_gamma__general(eps, s0, r, phi, n):
    # landau_gamma, fixed: none (general form); 42 operations, 15 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_gamma__general_body(eps, s0, r, phi, n)


def _landau_gamma__general_body(eps, s0, r, phi, n):
    root0, deficit0 = _positive_cubic_root__general(s0, r, n)
    x0 = eps + 1
    x1 = np.sqrt(n)
    x2 = np.tan(3.1415926535897931 / n)
    x3 = np.sqrt(x2)
    x4 = x1 * x3
    x5 = 2 * x4
    x6 = np.greater_equal(s0, x5)
    x7 = n * x2
    x8 = r * x7
    x12 = -s0 + x5
    x13 = -x12
    x15 = np.where(x6, 1, root0)
    x16 = x15 * x7
    x17 = 1 / (x1 * x3)
    x18 = deficit0
    return (
        (1 / 20480)
        * r
        * x0
        * x15
        * (
            10170 * x0 * x16
            + 26266
            * x16
            * (
                eps
                - np.where(
                    x6,
                    (1 / 2) * x13 * x17,
                    x12 * x17 * (x18 - 2) / (2 * x18**2 - 6 * x18 + 4 * x8 + 4),
                )
            )
        )
    )


def _landau_gamma__n3(eps, s0, r, phi):
    # landau_gamma, fixed: n = 3; 45 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_gamma__n3_body(eps, s0, r, phi)


def _landau_gamma__n3_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n3(s0, r)
    x0 = np.greater(s0, 4.559014113909555)
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    x4 = (s0 - 4.559014113909555) - 2.6242282493491248e-16
    x6 = np.where(x0, 1, root0)
    x7 = x6 * (eps + 1)
    x8 = 6 * phi
    x9 = np.cos(x8)
    x10 = deficit0
    x11 = x6 * (
        eps
        - np.where(
            x0,
            0.2193456688254154 * x4,
            -0.43869133765083079
            * x4
            * (x10 - 2)
            / (20.784609690826528 * r + 2 * x10**2 - 6 * x10 + 4),
        )
    )
    return (
        (1 / 40960)
        * r
        * x7
        * (
            65471.520526103559 * x11 * x9
            + 3273.5760263051779 * x11 * np.cos(12 * phi)
            + 272964.27906962478 * x11
            + 22447.37846609265 * x7 * x9
            + 623.53829072479584 * x7 * np.sin(x8) ** 2
            + 105689.74027785289 * x7
        )
    )


def _landau_gamma__n3_phidefault(eps, s0, r):
    # landau_gamma, fixed: n = 3, phi = default; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_gamma__n3_phidefault_body(eps, s0, r)


def _landau_gamma__n3_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n3(s0, r)
    x0 = np.greater(s0, 4.559014113909555)
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    x4 = (s0 - 4.559014113909555) - 2.6242282493491248e-16
    x6 = np.where(x0, 1, root0)
    x7 = x6 * (eps + 1)
    x8 = deficit0
    return (
        (1 / 40960)
        * r
        * x7
        * (
            210766.3345698264
            * x6
            * (
                eps
                - np.where(
                    x0,
                    0.2193456688254154 * x4,
                    -0.43869133765083079
                    * x4
                    * (x8 - 2)
                    / (20.784609690826528 * r + 2 * x8**2 - 6 * x8 + 4),
                )
            )
            + 83242.361811760245 * x7
        )
    )


def _landau_gamma__n4(eps, s0, r, phi):
    # landau_gamma, fixed: n = 4; 60 operations, 10 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_gamma__n4_body(eps, s0, r, phi)


def _landau_gamma__n4_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = np.greater_equal(s0, 4)
    x4 = s0 - 4
    x6 = np.where(x0, 1, root0)
    x7 = x6 * (eps + 1)
    x8 = 4 * phi
    x9 = np.cos(x8)
    x10 = np.cos(8 * phi)
    x11 = x10 * x7
    x12 = deficit0
    x13 = x6 * (
        eps
        - np.where(
            x0, (1 / 4) * s0 - 1, -1 / 2 * x4 * (x12 - 2) / (16 * r + 2 * x12**2 - 6 * x12 + 4)
        )
    )
    return (
        (1 / 61440)
        * r
        * x7
        * (
            32520 * x10 * x13
            - 1800 * x11 * x9
            - 5400 * x11
            - 101636 * x13 * x9
            + 3780 * x13 * np.cos(12 * phi)
            + 315192 * x13
            - 480 * x7 * x9**2
            + 39240 * x7 * x9
            + 11520 * x7 * np.sin(x8) ** 2
            + 122040 * x7
        )
    )


def _landau_gamma__n4_phidefault(eps, s0, r):
    # landau_gamma, fixed: n = 4, phi = default; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_gamma__n4_phidefault_body(eps, s0, r)


def _landau_gamma__n4_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = np.greater_equal(s0, 4)
    x4 = s0 - 4
    x6 = np.where(x0, 1, root0)
    x7 = x6 * (eps + 1)
    x8 = deficit0
    return (
        (1 / 60)
        * r
        * x7
        * (
            244
            * x6
            * (
                eps
                - np.where(
                    x0, (1 / 4) * s0 - 1, -1 / 2 * x4 * (x8 - 2) / (16 * r + 2 * x8**2 - 6 * x8 + 4)
                )
            )
            + 150 * x7
        )
    )


def _landau_gamma__n5(eps, s0, r, phi):
    # landau_gamma, fixed: n = 5; 34 operations, 6 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_gamma__n5_body(eps, s0, r, phi)


def _landau_gamma__n5_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x4 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x6 = np.where(x0, 1, root0)
    x7 = x6 * (eps + 1)
    x8 = deficit0
    x9 = eps - np.where(
        x0,
        0.26233393990019416 * x4,
        -0.52466787980038831 * x4 * (x8 - 2) / (14.530850560107218 * r + 2 * x8**2 - 6 * x8 + 4),
    )
    return (
        -1
        / 20480
        * r
        * x7
        * (
            7628.696544056289 * x6 * x9 * np.cos(10 * phi)
            - 95416.830202944038 * x6 * x9
            - 36944.687549072602 * x7
        )
    )


def _landau_gamma__n5_phidefault(eps, s0, r):
    # landau_gamma, fixed: n = 5, phi = default; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_gamma__n5_phidefault_body(eps, s0, r)


def _landau_gamma__n5_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x4 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x6 = np.where(x0, 1, root0)
    x7 = x6 * (eps + 1)
    x8 = deficit0
    return (
        (1 / 20480)
        * r
        * x7
        * (
            103045.52674700033
            * x6
            * (
                eps
                - np.where(
                    x0,
                    0.26233393990019416 * x4,
                    -0.52466787980038831
                    * x4
                    * (x8 - 2)
                    / (14.530850560107218 * r + 2 * x8**2 - 6 * x8 + 4),
                )
            )
            + 36944.687549072602 * x7
        )
    )


def _landau_gamma__n6(eps, s0, r, phi):
    # landau_gamma, fixed: n = 6; 45 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_gamma__n6_body(eps, s0, r, phi)


def _landau_gamma__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x4 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x6 = np.where(x0, 1, root0)
    x7 = x6 * (eps + 1)
    x8 = 6 * phi
    x9 = np.cos(x8)
    x10 = deficit0
    x11 = x6 * (
        eps
        - np.where(
            x0,
            0.2686424829558855 * x4,
            -0.537284965911771
            * x4
            * (x10 - 2)
            / (13.856406460551018 * r + 2 * x10**2 - 6 * x10 + 4),
        )
    )
    return (
        (1 / 40960)
        * r
        * x7
        * (
            43647.680350735711 * x11 * x9
            + 2182.3840175367854 * x11 * np.cos(12 * phi)
            + 181976.18604641652 * x11
            + 14964.9189773951 * x7 * x9
            + 415.69219381653056 * x7 * np.sin(x8) ** 2
            + 70459.826851901933 * x7
        )
    )


def _landau_gamma__n6_phidefault(eps, s0, r):
    # landau_gamma, fixed: n = 6, phi = default; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_gamma__n6_phidefault_body(eps, s0, r)


def _landau_gamma__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x4 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x6 = np.where(x0, 1, root0)
    x7 = x6 * (eps + 1)
    x8 = deficit0
    return (
        (1 / 40960)
        * r
        * x7
        * (
            140510.88971321759
            * x6
            * (
                eps
                - np.where(
                    x0,
                    0.2686424829558855 * x4,
                    -0.537284965911771
                    * x4
                    * (x8 - 2)
                    / (13.856406460551018 * r + 2 * x8**2 - 6 * x8 + 4),
                )
            )
            + 55494.907874506825 * x7
        )
    )


def _landau_gamma__n7(eps, s0, r, phi):
    # landau_gamma, fixed: n = 7; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_gamma__n7_body(eps, s0, r, phi)


def _landau_gamma__n7_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n7(s0, r)
    x0 = np.greater_equal(s0, 3.6720688074450352)
    # hi + lo = -3.6720688074450350693 (the rounding of hi added back)
    x4 = (s0 - 3.6720688074450352) + 9.6356182788849407e-17
    x6 = np.where(x0, 1, root0)
    x7 = x6 * (eps + 1)
    x8 = deficit0
    return (
        (1 / 20480)
        * r
        * x7
        * (
            88543.272563189836
            * x6
            * (
                eps
                - np.where(
                    x0,
                    0.27232605172662422 * x4,
                    -0.54465210345324844
                    * x4
                    * (x8 - 2)
                    / (13.484089326610802 * r + 2 * x8**2 - 6 * x8 + 4),
                )
            )
            + 34283.297112907967 * x7
        )
    )


def _landau_gamma__n7_phidefault(eps, s0, r):
    # landau_gamma, fixed: n = 7, phi = default; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_gamma__n7_phidefault_body(eps, s0, r)


def _landau_gamma__n7_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n7(s0, r)
    x0 = np.greater_equal(s0, 3.6720688074450352)
    # hi + lo = -3.6720688074450350693 (the rounding of hi added back)
    x4 = (s0 - 3.6720688074450352) + 9.6356182788849407e-17
    x6 = np.where(x0, 1, root0)
    x7 = x6 * (eps + 1)
    x8 = deficit0
    return (
        (1 / 20480)
        * r
        * x7
        * (
            88543.272563189836
            * x6
            * (
                eps
                - np.where(
                    x0,
                    0.27232605172662422 * x4,
                    -0.54465210345324844
                    * x4
                    * (x8 - 2)
                    / (13.484089326610802 * r + 2 * x8**2 - 6 * x8 + 4),
                )
            )
            + 34283.297112907967 * x7
        )
    )


def _landau_gamma__n8(eps, s0, r, phi):
    # landau_gamma, fixed: n = 8; 35 operations, 7 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_gamma__n8_body(eps, s0, r, phi)


def _landau_gamma__n8_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n8(s0, r)
    x0 = np.greater(s0, 3.6407188844978187)
    # hi + lo = -3.6407188844978187304 (the rounding of hi added back)
    x4 = (s0 - 3.6407188844978187) - 6.6731278765260039e-17
    x6 = np.where(x0, 1, root0)
    x7 = x6 * (eps + 1)
    x8 = np.cos(8 * phi)
    x9 = deficit0
    x10 = x6 * (
        eps
        - np.where(
            x0,
            0.27467102836695251 * x4,
            -0.54934205673390502
            * x4
            * (x9 - 2)
            / (13.254833995939041 * r + 2 * x9**2 - 6 * x9 + 4),
        )
    )
    return (
        (1 / 10240)
        * r
        * x7
        * (
            4490.0750161243504 * x10 * x8
            + 43518.933717166859 * x10
            - 745.58441227157107 * x7 * x8
            + 16850.207717337507 * x7
        )
    )


def _landau_gamma__n8_phidefault(eps, s0, r):
    # landau_gamma, fixed: n = 8, phi = default; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_gamma__n8_phidefault_body(eps, s0, r)


def _landau_gamma__n8_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n8(s0, r)
    x0 = np.greater(s0, 3.6407188844978187)
    # hi + lo = -3.6407188844978187304 (the rounding of hi added back)
    x4 = (s0 - 3.6407188844978187) - 6.6731278765260039e-17
    x6 = np.where(x0, 1, root0)
    x7 = x6 * (eps + 1)
    x8 = deficit0
    return (
        (1 / 1280)
        * r
        * x7
        * (
            6001.126091661401
            * x6
            * (
                eps
                - np.where(
                    x0,
                    0.27467102836695251 * x4,
                    -0.54934205673390502
                    * x4
                    * (x8 - 2)
                    / (13.254833995939041 * r + 2 * x8**2 - 6 * x8 + 4),
                )
            )
            + 2013.077913133242 * x7
        )
    )


def _landau_gamma__n10(eps, s0, r, phi):
    # landau_gamma, fixed: n = 10; 34 operations, 6 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_gamma__n10_body(eps, s0, r, phi)


def _landau_gamma__n10_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n10(s0, r)
    x0 = np.greater_equal(s0, 3.6051058027908494)
    # hi + lo = -3.6051058027908491671 (the rounding of hi added back)
    x4 = (s0 - 3.6051058027908494) + 1.8930242548484907e-16
    x6 = np.where(x0, 1, root0)
    x7 = x6 * (eps + 1)
    x8 = deficit0
    x9 = eps - np.where(
        x0,
        0.27738436947560929 * x4,
        -0.55476873895121859 * x4 * (x8 - 2) / (12.996787849316252 * r + 2 * x8**2 - 6 * x8 + 4),
    )
    return (
        -1
        / 20480
        * r
        * x7
        * (
            6823.3136208910328 * x6 * x9 * np.cos(10 * phi)
            - 85343.407412535176 * x6 * x9
            - 33044.333106886574 * x7
        )
    )


def _landau_gamma__n10_phidefault(eps, s0, r):
    # landau_gamma, fixed: n = 10, phi = default; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_gamma__n10_phidefault_body(eps, s0, r)


def _landau_gamma__n10_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n10(s0, r)
    x0 = np.greater_equal(s0, 3.6051058027908494)
    # hi + lo = -3.6051058027908491671 (the rounding of hi added back)
    x4 = (s0 - 3.6051058027908494) + 1.8930242548484907e-16
    x6 = np.where(x0, 1, root0)
    x7 = x6 * (eps + 1)
    x8 = deficit0
    return (
        (1 / 20480)
        * r
        * x7
        * (
            92166.721033426205
            * x6
            * (
                eps
                - np.where(
                    x0,
                    0.27738436947560929 * x4,
                    -0.55476873895121859
                    * x4
                    * (x8 - 2)
                    / (12.996787849316252 * r + 2 * x8**2 - 6 * x8 + 4),
                )
            )
            + 33044.333106886574 * x7
        )
    )


def _landau_gamma__n12(eps, s0, r, phi):
    # landau_gamma, fixed: n = 12; 32 operations, 6 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_gamma__n12_body(eps, s0, r, phi)


def _landau_gamma__n12_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n12(s0, r)
    x0 = np.greater_equal(s0, 3.5863018886722142)
    # hi + lo = -3.5863018886722140964 (the rounding of hi added back)
    x4 = (s0 - 3.5863018886722142) + 1.2558248272769879e-16
    x6 = np.where(x0, 1, root0)
    x7 = x6 * (eps + 1)
    x8 = deficit0
    x9 = x6 * (
        eps
        - np.where(
            x0,
            0.27883876791260265 * x4,
            -0.55767753582520529
            * x4
            * (x8 - 2)
            / (12.861561236693889 * r + 2 * x8**2 - 6 * x8 + 4),
        )
    )
    return (
        (1 / 20480)
        * r
        * x7
        * (
            32700.519444294216 * x7
            + 1012.8479473896439 * x9 * np.cos(12 * phi)
            + 84455.441860750434 * x9
        )
    )


def _landau_gamma__n12_phidefault(eps, s0, r):
    # landau_gamma, fixed: n = 12, phi = default; 27 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_gamma__n12_phidefault_body(eps, s0, r)


def _landau_gamma__n12_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n12(s0, r)
    x0 = np.greater_equal(s0, 3.5863018886722142)
    # hi + lo = -3.5863018886722140964 (the rounding of hi added back)
    x4 = (s0 - 3.5863018886722142) + 1.2558248272769879e-16
    x6 = np.where(x0, 1, root0)
    x7 = x6 * (eps + 1)
    x8 = deficit0
    return (
        (1 / 20480)
        * r
        * x7
        * (
            85468.289808140078
            * x6
            * (
                eps
                - np.where(
                    x0,
                    0.27883876791260265 * x4,
                    -0.55767753582520529
                    * x4
                    * (x8 - 2)
                    / (12.861561236693889 * r + 2 * x8**2 - 6 * x8 + 4),
                )
            )
            + 32700.519444294216 * x7
        )
    )


def landau_quintic_term(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Coefficient of the energy's quintic tilt term (odd order), in kappa_A A0^2.

    .. math::

        e_{5} = 0

    Parameters
    ----------
    eps : float or array_like
        imposed isotropic strain (dilation > 0, compression < 0).
        Domain: (-1, inf).
    s0 : float or array_like
        target shape index P0/sqrt(A0).
        Domain: (0, inf).
    r : float or array_like
        rigidity ratio kappa_P/(kappa_A A0).
        Domain: [0, inf).
    n : int, default 6
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8, 10, 12]; other values use the general form.
        A scalar integer (not an array).
    phi : float or array_like, default omitted
        orientation of the polygon: edge alpha points along 2 pi alpha/n + phi.
        Domain: (-inf, inf).
        Omitted: pi/2 (main-text orientation), evaluated in closed form.

    Returns
    -------
    float or ndarray
        Broadcast over the array arguments; a float for scalar arguments.

    Raises
    ------
    ValueError
        If an argument is outside its domain or is not finite (NaN and infinities
        are rejected, not propagated: mask them before calling), is beyond the
        double range (a long double of 1e400), or if the array arguments do not
        broadcast together. The message names the argument.
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    The coefficient of theta^5.

    Coefficient of the energy's expansion in theta itself (not tan theta), at the ground-
    state size ell(s0, r; n). Odd order 5: zero for every n except n in [3, 4, 5, 6, 8, 10];
    for those it is proportional to sin(k phi) harmonics (k the multiples of n up to 10), so
    it vanishes at phi = 0 and at the main-text orientation phi = pi/2, and not for a
    general orientation: there the Landau energy has an odd term. The general form (symbolic
    n) is used for every n without a closed form; it is exact for those n. Near eps* the
    tension p0 - s0 is evaluated as s0* ell (eps - eps*), so the coefficient keeps its
    relative accuracy.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:landau_quintic_term``
    - n = 3: ``eq:vm:landau_quintic_term:n3``
    - n = 3, phi omitted: ``eq:vm:landau_quintic_term:n3_phidefault``
    - n = 4: ``eq:vm:landau_quintic_term:n4``
    - n = 4, phi omitted: ``eq:vm:landau_quintic_term:n4_phidefault``
    - n = 5: ``eq:vm:landau_quintic_term:n5``
    - n = 5, phi omitted: ``eq:vm:landau_quintic_term:n5_phidefault``
    - n = 6: ``eq:vm:landau_quintic_term:n6``
    - n = 6, phi omitted: ``eq:vm:landau_quintic_term:n6_phidefault``
    - n = 7: ``eq:vm:landau_quintic_term:n7``
    - n = 7, phi omitted: ``eq:vm:landau_quintic_term:n7_phidefault``
    - n = 8: ``eq:vm:landau_quintic_term:n8``
    - n = 8, phi omitted: ``eq:vm:landau_quintic_term:n8_phidefault``
    - n = 10: ``eq:vm:landau_quintic_term:n10``
    - n = 10, phi omitted: ``eq:vm:landau_quintic_term:n10_phidefault``
    - n = 12: ``eq:vm:landau_quintic_term:n12``
    - n = 12, phi omitted: ``eq:vm:landau_quintic_term:n12_phidefault``

    Paper: section IV (the paper's expansion has no odd terms).
    Derived in: derive.physics.landau.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 3 and phi is None:
        return _rt.evaluate(_landau_quintic_term__n3_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 4 and phi is None:
        return _rt.evaluate(_landau_quintic_term__n4_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 5 and phi is None:
        return _rt.evaluate(_landau_quintic_term__n5_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 6 and phi is None:
        return _rt.evaluate(_landau_quintic_term__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 7 and phi is None:
        return _rt.evaluate(_landau_quintic_term__n7_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 8 and phi is None:
        return _rt.evaluate(_landau_quintic_term__n8_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 10 and phi is None:
        return _rt.evaluate(_landau_quintic_term__n10_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 12 and phi is None:
        return _rt.evaluate(_landau_quintic_term__n12_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if phi is None:
        phi = 1.5707963267948966
    if n == 3:
        return _rt.evaluate(_landau_quintic_term__n3, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 4:
        return _rt.evaluate(_landau_quintic_term__n4, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 5:
        return _rt.evaluate(_landau_quintic_term__n5, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 6:
        return _rt.evaluate(_landau_quintic_term__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 7:
        return _rt.evaluate(_landau_quintic_term__n7, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 8:
        return _rt.evaluate(_landau_quintic_term__n8, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 10:
        return _rt.evaluate(_landau_quintic_term__n10, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 12:
        return _rt.evaluate(_landau_quintic_term__n12, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    return _rt.evaluate(
        _landau_quintic_term__general, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI), extra=(n,)
    )


def _landau_quintic_term__general(eps, s0, r, phi, n):
    # landau_quintic_term, fixed: none (general form); 0 operations, 0 intermediates
    return 0


def _landau_quintic_term__n3(eps, s0, r, phi):
    # landau_quintic_term, fixed: n = 3; 30 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_quintic_term__n3_body(eps, s0, r, phi)


def _landau_quintic_term__n3_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n3(s0, r)
    x0 = np.greater(s0, 4.559014113909555)
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    x4 = (s0 - 4.559014113909555) - 2.6242282493491248e-16
    x6 = np.where(x0, 1, root0)
    x7 = x6 * (eps + 1)
    x8 = deficit0
    return (
        (1 / 2048)
        * r
        * x7
        * (
            301.37684051698466
            * x6
            * (
                eps
                - np.where(
                    x0,
                    0.2193456688254154 * x4,
                    -0.43869133765083079
                    * x4
                    * (x8 - 2)
                    / (20.784609690826528 * r + 2 * x8**2 - 6 * x8 + 4),
                )
            )
            - 124.70765814495917 * x7
        )
        * np.sin(6 * phi)
    )


def _landau_quintic_term__n3_phidefault(eps, s0, r):
    # landau_quintic_term, fixed: n = 3, phi = default; 0 operations, 0 intermediates
    return 0


def _landau_quintic_term__n4(eps, s0, r, phi):
    # landau_quintic_term, fixed: n = 4; 40 operations, 9 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_quintic_term__n4_body(eps, s0, r, phi)


def _landau_quintic_term__n4_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = 4 * phi
    x1 = np.sin(x0)
    x2 = np.greater_equal(s0, 4)
    x6 = s0 - 4
    x8 = np.where(x2, 1, root0)
    x9 = x8 * (eps + 1)
    x10 = x1 * x9
    x11 = deficit0
    x12 = x8 * (
        eps
        - np.where(
            x2, (1 / 4) * s0 - 1, -1 / 2 * x6 * (x11 - 2) / (16 * r + 2 * x11**2 - 6 * x11 + 4)
        )
    )
    return (
        (1 / 128)
        * r
        * x9
        * (72 * x1 * x12 + 8 * x10 * np.cos(x0) + 24 * x10 - 20 * x12 * np.sin(8 * phi))
    )


def _landau_quintic_term__n4_phidefault(eps, s0, r):
    # landau_quintic_term, fixed: n = 4, phi = default; 0 operations, 0 intermediates
    return 0


def _landau_quintic_term__n5(eps, s0, r, phi):
    # landau_quintic_term, fixed: n = 5; 27 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_quintic_term__n5_body(eps, s0, r, phi)


def _landau_quintic_term__n5_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x4 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x6 = deficit0
    return (
        0.024832996562683233
        * r
        * (eps + 1)
        * (
            eps
            - np.where(
                x0,
                0.26233393990019416 * x4,
                -0.52466787980038831
                * x4
                * (x6 - 2)
                / (14.530850560107218 * r + 2 * x6**2 - 6 * x6 + 4),
            )
        )
        * np.where(x0, 1, root0**2)
        * np.sin(10 * phi)
    )


def _landau_quintic_term__n5_phidefault(eps, s0, r):
    # landau_quintic_term, fixed: n = 5, phi = default; 0 operations, 0 intermediates
    return 0


def _landau_quintic_term__n6(eps, s0, r, phi):
    # landau_quintic_term, fixed: n = 6; 30 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_quintic_term__n6_body(eps, s0, r, phi)


def _landau_quintic_term__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x4 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x6 = np.where(x0, 1, root0)
    x7 = x6 * (eps + 1)
    x8 = deficit0
    return (
        (1 / 2048)
        * r
        * x7
        * (
            200.91789367798975
            * x6
            * (
                eps
                - np.where(
                    x0,
                    0.2686424829558855 * x4,
                    -0.537284965911771
                    * x4
                    * (x8 - 2)
                    / (13.856406460551018 * r + 2 * x8**2 - 6 * x8 + 4),
                )
            )
            - 83.138438763306112 * x7
        )
        * np.sin(6 * phi)
    )


def _landau_quintic_term__n6_phidefault(eps, s0, r):
    # landau_quintic_term, fixed: n = 6, phi = default; 0 operations, 0 intermediates
    return 0


def _landau_quintic_term__n7(eps, s0, r, phi):
    # landau_quintic_term, fixed: n = 7; 0 operations, 0 intermediates
    return 0


def _landau_quintic_term__n7_phidefault(eps, s0, r):
    # landau_quintic_term, fixed: n = 7, phi = default; 0 operations, 0 intermediates
    return 0


def _landau_quintic_term__n8(eps, s0, r, phi):
    # landau_quintic_term, fixed: n = 8; 28 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_quintic_term__n8_body(eps, s0, r, phi)


def _landau_quintic_term__n8_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n8(s0, r)
    x0 = np.greater(s0, 3.6407188844978187)
    # hi + lo = -3.6407188844978187304 (the rounding of hi added back)
    x4 = (s0 - 3.6407188844978187) - 6.6731278765260039e-17
    x6 = deficit0
    return (
        -0.12944173824159219
        * r
        * (eps + 1)
        * (
            eps
            - np.where(
                x0,
                0.27467102836695251 * x4,
                -0.54934205673390502
                * x4
                * (x6 - 2)
                / (13.254833995939041 * r + 2 * x6**2 - 6 * x6 + 4),
            )
        )
        * np.where(x0, 1, root0**2)
        * np.sin(8 * phi)
    )


def _landau_quintic_term__n8_phidefault(eps, s0, r):
    # landau_quintic_term, fixed: n = 8, phi = default; 0 operations, 0 intermediates
    return 0


def _landau_quintic_term__n10(eps, s0, r, phi):
    # landau_quintic_term, fixed: n = 10; 27 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_quintic_term__n10_body(eps, s0, r, phi)


def _landau_quintic_term__n10_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n10(s0, r)
    x0 = np.greater_equal(s0, 3.6051058027908494)
    # hi + lo = -3.6051058027908491671 (the rounding of hi added back)
    x4 = (s0 - 3.6051058027908494) + 1.8930242548484907e-16
    x6 = deficit0
    return (
        0.02221130735967133
        * r
        * (eps + 1)
        * (
            eps
            - np.where(
                x0,
                0.27738436947560929 * x4,
                -0.55476873895121859
                * x4
                * (x6 - 2)
                / (12.996787849316252 * r + 2 * x6**2 - 6 * x6 + 4),
            )
        )
        * np.where(x0, 1, root0**2)
        * np.sin(10 * phi)
    )


def _landau_quintic_term__n10_phidefault(eps, s0, r):
    # landau_quintic_term, fixed: n = 10, phi = default; 0 operations, 0 intermediates
    return 0


def _landau_quintic_term__n12(eps, s0, r, phi):
    # landau_quintic_term, fixed: n = 12; 0 operations, 0 intermediates
    return 0


def _landau_quintic_term__n12_phidefault(eps, s0, r):
    # landau_quintic_term, fixed: n = 12, phi = default; 0 operations, 0 intermediates
    return 0


def landau_tilt(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Tilt minimising the quartic Landau energy, in radians.

    .. math::

        \theta_{\min}^{\mathrm{L}} = \begin{cases} 0 & \text{for}\: \alpha \geq 0 \\\sqrt{-
        \frac{\alpha}{\beta}} & \text{otherwise} \end{cases}

    Parameters
    ----------
    eps : float or array_like
        imposed isotropic strain (dilation > 0, compression < 0).
        Domain: (-1, inf).
    s0 : float or array_like
        target shape index P0/sqrt(A0).
        Domain: (0, inf).
    r : float or array_like
        rigidity ratio kappa_P/(kappa_A A0).
        Domain: [0, inf).
    n : int, default 6
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8, 10, 12]; other values use the general form.
        A scalar integer (not an array).
    phi : float or array_like, default omitted
        orientation of the polygon: edge alpha points along 2 pi alpha/n + phi.
        Domain: (-inf, inf).
        Omitted: pi/2 (main-text orientation), evaluated in closed form.

    Returns
    -------
    float or ndarray
        Broadcast over the array arguments; a float for scalar arguments.

    Raises
    ------
    ValueError
        If an argument is outside its domain or is not finite (NaN and infinities
        are rejected, not propagated: mask them before calling), is beyond the
        double range (a long double of 1e400), or if the array arguments do not
        broadcast together. The message names the argument.
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    theta = sqrt(-alpha/beta).

    The positive branch (-theta is equivalent). Zero for eps >= eps* (alpha >= 0). NaN where
    alpha < 0 but beta <= 0: the quartic truncation has no minimum there (for the hexagon
    beta changes sign at (1 + eps) s0* ell = (356/428) s0). Both carry r as a factor, which
    cancels from the tilt: at r = 0 it is the limit r -> 0+.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:landau_tilt``
    - n = 3: ``eq:vm:landau_tilt:n3``
    - n = 3, phi omitted: ``eq:vm:landau_tilt:n3_phidefault``
    - n = 4: ``eq:vm:landau_tilt:n4``
    - n = 4, phi omitted: ``eq:vm:landau_tilt:n4_phidefault``
    - n = 5: ``eq:vm:landau_tilt:n5``
    - n = 5, phi omitted: ``eq:vm:landau_tilt:n5_phidefault``
    - n = 6: ``eq:vm:landau_tilt:n6``
    - n = 6, phi omitted: ``eq:vm:landau_tilt:n6_phidefault``
    - n = 7: ``eq:vm:landau_tilt:n7``
    - n = 7, phi omitted: ``eq:vm:landau_tilt:n7_phidefault``
    - n = 8: ``eq:vm:landau_tilt:n8``
    - n = 8, phi omitted: ``eq:vm:landau_tilt:n8_phidefault``
    - n = 10: ``eq:vm:landau_tilt:n10``
    - n = 10, phi omitted: ``eq:vm:landau_tilt:n10_phidefault``
    - n = 12: ``eq:vm:landau_tilt:n12``
    - n = 12, phi omitted: ``eq:vm:landau_tilt:n12_phidefault``

    Paper: section IV, theta_min = +-sqrt(-alpha/beta).
    Derived in: derive.physics.landau.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 3 and phi is None:
        return _rt.evaluate(_landau_tilt__n3_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 4 and phi is None:
        return _rt.evaluate(_landau_tilt__n4_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 5 and phi is None:
        return _rt.evaluate(_landau_tilt__n5_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 6 and phi is None:
        return _rt.evaluate(_landau_tilt__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 7 and phi is None:
        return _rt.evaluate(_landau_tilt__n7_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 8 and phi is None:
        return _rt.evaluate(_landau_tilt__n8_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 10 and phi is None:
        return _rt.evaluate(_landau_tilt__n10_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 12 and phi is None:
        return _rt.evaluate(_landau_tilt__n12_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if phi is None:
        phi = 1.5707963267948966
    if n == 3:
        return _rt.evaluate(_landau_tilt__n3, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 4:
        return _rt.evaluate(_landau_tilt__n4, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 5:
        return _rt.evaluate(_landau_tilt__n5, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 6:
        return _rt.evaluate(_landau_tilt__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 7:
        return _rt.evaluate(_landau_tilt__n7, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 8:
        return _rt.evaluate(_landau_tilt__n8, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 10:
        return _rt.evaluate(_landau_tilt__n10, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 12:
        return _rt.evaluate(_landau_tilt__n12, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    return _rt.evaluate(_landau_tilt__general, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI), extra=(n,))


def _landau_tilt__general(eps, s0, r, phi, n):
    # landau_tilt, fixed: none (general form); 72 operations, 25 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_tilt__general_body(eps, s0, r, phi, n)


def _landau_tilt__general_body(eps, s0, r, phi, n):
    root0, deficit0 = _positive_cubic_root__general(s0, r, n)
    x0 = np.sqrt(n)
    x1 = np.tan(3.1415926535897931 / n)
    x2 = np.sqrt(x1)
    x3 = x0 * x2
    x4 = 2 * x3
    x5 = np.greater_equal(s0, x4)
    x6 = -s0 + x4
    x7 = -x6
    x8 = 1 / (x0 * x2)
    x9 = (1 / 2) * x7 * x8
    x10 = n * x1
    x11 = r * x10
    x16 = deficit0
    x17 = x6 * x8 * (x16 - 2) / (4 * x11 + 2 * x16**2 - 6 * x16 + 4)
    x18 = root0
    x19 = np.where(x5, 1, x18)
    x20 = eps + 1
    x21 = 36 * x10
    x22 = x20 * x21
    x23 = x1 * (eps - np.where(x5, x9, x17))
    x24 = 226 * x10
    x25 = x24 * (eps - x9)
    x26 = x24 * (eps - x17)
    x27 = x18 * x20
    x28 = x21 * x27
    return np.where(
        np.where(x5, np.greater_equal(eps, x9), np.greater_equal(eps, x17)),
        0,
        np.where(
            np.where(
                x5,
                np.greater(x20 * (x22 + x25), 0),
                np.where(
                    x5,
                    np.greater(x27 * (x18 * x25 + x28), 0),
                    np.greater(x27 * (x18 * x26 + x28), 0),
                ),
            ),
            13.856406460551018
            * x0
            * np.sqrt(-x23 / (226 * n * x19 * x23 + x19 * x22))
            * np.where(x5, 1, np.sqrt(x18)),
            np.nan,
        ),
    )


def _landau_tilt__n3(eps, s0, r, phi):
    # landau_tilt, fixed: n = 3; 69 operations, 20 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_tilt__n3_body(eps, s0, r, phi)


def _landau_tilt__n3_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n3(s0, r)
    x0 = np.greater(s0, 4.559014113909555)
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    x1 = (s0 - 4.559014113909555) - 2.6242282493491248e-16
    x2 = 0.2193456688254154 * x1
    x7 = deficit0
    x8 = -0.43869133765083079 * x1 * (x7 - 2) / (20.784609690826528 * r + 2 * x7**2 - 6 * x7 + 4)
    x9 = root0
    x10 = eps - np.where(x0, x2, x8)
    x11 = np.where(x0, 1, x9)
    x12 = eps + 1
    x13 = 187.06148721743875 * x12
    x14 = x10 * x11
    x15 = 249.41531628991834 * np.cos(6 * phi)
    x16 = 187.06148721743875 * x12
    x17 = eps - x2
    x18 = x15 * x17
    x19 = eps - x8
    x20 = x15 * x19
    x21 = x13 * x9
    x22 = 1174.3304475316988 * x9
    x23 = x12 * x9
    return np.where(
        np.where(x0, np.greater_equal(eps, x2), np.greater_equal(eps, x8)),
        0,
        np.where(
            np.where(
                x0,
                np.greater(x12 * (x16 + 1174.3304475316988 * x17 + x18), 0),
                np.where(
                    x0,
                    np.greater(x23 * (x17 * x22 + x18 * x9 + x21), 0),
                    np.greater(x23 * (x19 * x22 + x20 * x9 + x21), 0),
                ),
            ),
            31.585776310859821
            * np.sqrt(-x10 / (x11 * x13 + x14 * x15 + 1174.3304475316988 * x14))
            * np.where(x0, 1, np.sqrt(x9)),
            np.nan,
        ),
    )


def _landau_tilt__n3_phidefault(eps, s0, r):
    # landau_tilt, fixed: n = 3, phi = default; 56 operations, 16 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_tilt__n3_phidefault_body(eps, s0, r)


def _landau_tilt__n3_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n3(s0, r)
    x0 = np.greater(s0, 4.559014113909555)
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    x1 = (s0 - 4.559014113909555) - 2.6242282493491248e-16
    x2 = 0.2193456688254154 * x1
    x7 = deficit0
    x8 = -0.43869133765083079 * x1 * (x7 - 2) / (20.784609690826528 * r + 2 * x7**2 - 6 * x7 + 4)
    x9 = root0
    x10 = eps - np.where(x0, x2, x8)
    x11 = np.where(x0, 1, x9)
    x12 = eps + 1
    x13 = 187.06148721743875 * x12
    x14 = 187.06148721743875 * x12
    x15 = eps - x2
    x16 = eps - x8
    x17 = x13 * x9
    x18 = 924.9151312417805 * x9
    x19 = x12 * x9
    return np.where(
        np.where(x0, np.greater_equal(eps, x2), np.greater_equal(eps, x8)),
        0,
        np.where(
            np.where(
                x0,
                np.greater(x12 * (x14 + 924.9151312417805 * x15), 0),
                np.where(
                    x0,
                    np.greater(x19 * (x15 * x18 + x17), 0),
                    np.greater(x19 * (x16 * x18 + x17), 0),
                ),
            ),
            31.585776310859821
            * np.sqrt(-x10 / (924.9151312417805 * x10 * x11 + x11 * x13))
            * np.where(x0, 1, np.sqrt(x9)),
            np.nan,
        ),
    )


def _landau_tilt__n4(eps, s0, r, phi):
    # landau_tilt, fixed: n = 4; 118 operations, 24 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_tilt__n4_body(eps, s0, r, phi)


def _landau_tilt__n4_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = np.greater_equal(s0, 4)
    x1 = (1 / 4) * s0
    x2 = x1 - 1
    x6 = s0 - 4
    x8 = deficit0
    x9 = 1 / (16 * r + 2 * x8**2 - 6 * x8 + 4)
    x10 = x8 - 2
    x11 = -x6
    x12 = (1 / 2) * x10 * x11 * x9
    x13 = root0
    x14 = np.cos(4 * phi)
    x15 = eps - np.where(x0, x2, x12)
    x16 = np.where(x0, 1, x13)
    x17 = eps + 1
    x18 = 216 * x17
    x19 = 144 * x14 * x17
    x20 = 24 * x14**2 * x17
    x21 = np.cos(8 * phi)
    x22 = -x1 + x17
    x23 = 1572 * eps + x19 + x20
    x24 = eps - x12
    x25 = 1356 * x13
    x26 = x13 * x18 + x13 * x19 + x13 * x20
    x27 = x13 * x17
    return np.where(
        np.where(x0, np.greater_equal(eps, x2), np.greater_equal(eps, x12)),
        0,
        np.where(
            np.where(
                x0,
                np.less(x17 * (339 * s0 + 16 * x14 * x22 + 60 * x21 * x22 - x23 - 1572), 0),
                np.where(
                    x0,
                    np.less(
                        x27 * (16 * x13 * x14 * x22 + 60 * x13 * x21 * x22 - x22 * x25 - x26), 0
                    ),
                    np.less(
                        x27 * (16 * x13 * x14 * x24 + 60 * x13 * x21 * x24 - x24 * x25 - x26), 0
                    ),
                ),
            ),
            19.595917942265423
            * np.sqrt(
                x15
                * (x14 + 3)
                / (
                    16 * x14 * x15 * x16
                    + 60 * x15 * x16 * x21
                    - 1356 * x15 * x16
                    - x16 * x18
                    - x16 * x19
                    - x16 * x20
                )
            )
            * np.where(x0, 1, np.sqrt(x13)),
            np.nan,
        ),
    )


def _landau_tilt__n4_phidefault(eps, s0, r):
    # landau_tilt, fixed: n = 4, phi = default; 59 operations, 16 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_tilt__n4_phidefault_body(eps, s0, r)


def _landau_tilt__n4_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = np.greater_equal(s0, 4)
    x1 = (1 / 4) * s0
    x2 = x1 - 1
    x6 = s0 - 4
    x8 = deficit0
    x9 = -x6 * (x8 - 2) / (16 * r + 2 * x8**2 - 6 * x8 + 4)
    x10 = (1 / 2) * x9
    x11 = root0
    x12 = eps - np.where(x0, x2, x10)
    x13 = np.where(x0, 1, x11)
    x14 = eps + 1
    x15 = 6 * x14
    x16 = 26 * eps
    x17 = x11 * x15
    x18 = 20 * x11
    x19 = x11 * x14
    return np.where(
        np.where(x0, np.greater_equal(eps, x2), np.greater_equal(eps, x10)),
        0,
        np.where(
            np.where(
                x0,
                np.greater(x14 * (-5 * s0 + x16 + 26), 0),
                np.where(
                    x0,
                    np.greater(x19 * (x17 + x18 * (-x1 + x14)), 0),
                    np.greater(x19 * (x17 + x18 * (eps - x10)), 0),
                ),
            ),
            4.8989794855663558
            * np.sqrt(-x12 / (20 * x12 * x13 + x13 * x15))
            * np.where(x0, 1, np.sqrt(x11)),
            np.nan,
        ),
    )


def _landau_tilt__n5(eps, s0, r, phi):
    # landau_tilt, fixed: n = 5; 56 operations, 16 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_tilt__n5_body(eps, s0, r, phi)


def _landau_tilt__n5_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x1 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x2 = 0.26233393990019416 * x1
    x7 = deficit0
    x8 = -0.52466787980038831 * x1 * (x7 - 2) / (14.530850560107218 * r + 2 * x7**2 - 6 * x7 + 4)
    x9 = root0
    x10 = eps - np.where(x0, x2, x8)
    x11 = np.where(x0, 1, x9)
    x12 = eps + 1
    x13 = 130.77765504096496 * x12
    x14 = 130.77765504096496 * x12
    x15 = eps - x2
    x16 = eps - x8
    x17 = x13 * x9
    x18 = 820.99305664605777 * x9
    x19 = x12 * x9
    return np.where(
        np.where(x0, np.greater_equal(eps, x2), np.greater_equal(eps, x8)),
        0,
        np.where(
            np.where(
                x0,
                np.greater(x12 * (x14 + 820.99305664605777 * x15), 0),
                np.where(
                    x0,
                    np.greater(x19 * (x15 * x18 + x17), 0),
                    np.greater(x19 * (x16 * x18 + x17), 0),
                ),
            ),
            26.409862303411323
            * np.sqrt(-x10 / (820.99305664605777 * x10 * x11 + x11 * x13))
            * np.where(x0, 1, np.sqrt(x9)),
            np.nan,
        ),
    )


def _landau_tilt__n5_phidefault(eps, s0, r):
    # landau_tilt, fixed: n = 5, phi = default; 56 operations, 16 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_tilt__n5_phidefault_body(eps, s0, r)


def _landau_tilt__n5_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x1 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x2 = 0.26233393990019416 * x1
    x7 = deficit0
    x8 = -0.52466787980038831 * x1 * (x7 - 2) / (14.530850560107218 * r + 2 * x7**2 - 6 * x7 + 4)
    x9 = root0
    x10 = eps - np.where(x0, x2, x8)
    x11 = np.where(x0, 1, x9)
    x12 = eps + 1
    x13 = 130.77765504096496 * x12
    x14 = 130.77765504096496 * x12
    x15 = eps - x2
    x16 = eps - x8
    x17 = x13 * x9
    x18 = 820.99305664605777 * x9
    x19 = x12 * x9
    return np.where(
        np.where(x0, np.greater_equal(eps, x2), np.greater_equal(eps, x8)),
        0,
        np.where(
            np.where(
                x0,
                np.greater(x12 * (x14 + 820.99305664605777 * x15), 0),
                np.where(
                    x0,
                    np.greater(x19 * (x15 * x18 + x17), 0),
                    np.greater(x19 * (x16 * x18 + x17), 0),
                ),
            ),
            26.409862303411323
            * np.sqrt(-x10 / (820.99305664605777 * x10 * x11 + x11 * x13))
            * np.where(x0, 1, np.sqrt(x9)),
            np.nan,
        ),
    )


def _landau_tilt__n6(eps, s0, r, phi):
    # landau_tilt, fixed: n = 6; 69 operations, 20 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_tilt__n6_body(eps, s0, r, phi)


def _landau_tilt__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x1 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x2 = 0.2686424829558855 * x1
    x7 = deficit0
    x8 = -0.537284965911771 * x1 * (x7 - 2) / (13.856406460551018 * r + 2 * x7**2 - 6 * x7 + 4)
    x9 = root0
    x10 = eps - np.where(x0, x2, x8)
    x11 = np.where(x0, 1, x9)
    x12 = eps + 1
    x13 = 124.70765814495917 * x12
    x14 = x10 * x11
    x15 = 166.27687752661222 * np.cos(6 * phi)
    x16 = 124.70765814495917 * x12
    x17 = eps - x2
    x18 = x15 * x17
    x19 = eps - x8
    x20 = x15 * x19
    x21 = x13 * x9
    x22 = 782.88696502113248 * x9
    x23 = x12 * x9
    return np.where(
        np.where(x0, np.greater_equal(eps, x2), np.greater_equal(eps, x8)),
        0,
        np.where(
            np.where(
                x0,
                np.greater(x12 * (x16 + 782.88696502113248 * x17 + x18), 0),
                np.where(
                    x0,
                    np.greater(x23 * (x17 * x22 + x18 * x9 + x21), 0),
                    np.greater(x23 * (x19 * x22 + x20 * x9 + x21), 0),
                ),
            ),
            25.789678363765006
            * np.sqrt(-x10 / (x11 * x13 + x14 * x15 + 782.88696502113248 * x14))
            * np.where(x0, 1, np.sqrt(x9)),
            np.nan,
        ),
    )


def _landau_tilt__n6_phidefault(eps, s0, r):
    # landau_tilt, fixed: n = 6, phi = default; 56 operations, 16 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_tilt__n6_phidefault_body(eps, s0, r)


def _landau_tilt__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x1 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x2 = 0.2686424829558855 * x1
    x7 = deficit0
    x8 = -0.537284965911771 * x1 * (x7 - 2) / (13.856406460551018 * r + 2 * x7**2 - 6 * x7 + 4)
    x9 = root0
    x10 = eps - np.where(x0, x2, x8)
    x11 = np.where(x0, 1, x9)
    x12 = eps + 1
    x13 = 124.70765814495917 * x12
    x14 = 124.70765814495917 * x12
    x15 = eps - x2
    x16 = eps - x8
    x17 = x13 * x9
    x18 = 616.61008749452037 * x9
    x19 = x12 * x9
    return np.where(
        np.where(x0, np.greater_equal(eps, x2), np.greater_equal(eps, x8)),
        0,
        np.where(
            np.where(
                x0,
                np.greater(x12 * (x14 + 616.61008749452037 * x15), 0),
                np.where(
                    x0,
                    np.greater(x19 * (x15 * x18 + x17), 0),
                    np.greater(x19 * (x16 * x18 + x17), 0),
                ),
            ),
            25.789678363765006
            * np.sqrt(-x10 / (616.61008749452037 * x10 * x11 + x11 * x13))
            * np.where(x0, 1, np.sqrt(x9)),
            np.nan,
        ),
    )


def _landau_tilt__n7(eps, s0, r, phi):
    # landau_tilt, fixed: n = 7; 56 operations, 16 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_tilt__n7_body(eps, s0, r, phi)


def _landau_tilt__n7_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n7(s0, r)
    x0 = np.greater_equal(s0, 3.6720688074450352)
    # hi + lo = -3.6720688074450350693 (the rounding of hi added back)
    x1 = (s0 - 3.6720688074450352) + 9.6356182788849407e-17
    x2 = 0.27232605172662422 * x1
    x7 = deficit0
    x8 = -0.54465210345324844 * x1 * (x7 - 2) / (13.484089326610802 * r + 2 * x7**2 - 6 * x7 + 4)
    x9 = root0
    x10 = eps - np.where(x0, x2, x8)
    x11 = np.where(x0, 1, x9)
    x12 = eps + 1
    x13 = 121.35680393949721 * x12
    x14 = 121.35680393949721 * x12
    x15 = eps - x2
    x16 = eps - x8
    x17 = x13 * x9
    x18 = 761.85104695351026 * x9
    x19 = x12 * x9
    return np.where(
        np.where(x0, np.greater_equal(eps, x2), np.greater_equal(eps, x8)),
        0,
        np.where(
            np.where(
                x0,
                np.greater(x12 * (x14 + 761.85104695351026 * x15), 0),
                np.where(
                    x0,
                    np.greater(x19 * (x15 * x18 + x17), 0),
                    np.greater(x19 * (x16 * x18 + x17), 0),
                ),
            ),
            25.440838973534628
            * np.sqrt(-x10 / (761.85104695351026 * x10 * x11 + x11 * x13))
            * np.where(x0, 1, np.sqrt(x9)),
            np.nan,
        ),
    )


def _landau_tilt__n7_phidefault(eps, s0, r):
    # landau_tilt, fixed: n = 7, phi = default; 56 operations, 16 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_tilt__n7_phidefault_body(eps, s0, r)


def _landau_tilt__n7_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n7(s0, r)
    x0 = np.greater_equal(s0, 3.6720688074450352)
    # hi + lo = -3.6720688074450350693 (the rounding of hi added back)
    x1 = (s0 - 3.6720688074450352) + 9.6356182788849407e-17
    x2 = 0.27232605172662422 * x1
    x7 = deficit0
    x8 = -0.54465210345324844 * x1 * (x7 - 2) / (13.484089326610802 * r + 2 * x7**2 - 6 * x7 + 4)
    x9 = root0
    x10 = eps - np.where(x0, x2, x8)
    x11 = np.where(x0, 1, x9)
    x12 = eps + 1
    x13 = 121.35680393949721 * x12
    x14 = 121.35680393949721 * x12
    x15 = eps - x2
    x16 = eps - x8
    x17 = x13 * x9
    x18 = 761.85104695351026 * x9
    x19 = x12 * x9
    return np.where(
        np.where(x0, np.greater_equal(eps, x2), np.greater_equal(eps, x8)),
        0,
        np.where(
            np.where(
                x0,
                np.greater(x12 * (x14 + 761.85104695351026 * x15), 0),
                np.where(
                    x0,
                    np.greater(x19 * (x15 * x18 + x17), 0),
                    np.greater(x19 * (x16 * x18 + x17), 0),
                ),
            ),
            25.440838973534628
            * np.sqrt(-x10 / (761.85104695351026 * x10 * x11 + x11 * x13))
            * np.where(x0, 1, np.sqrt(x9)),
            np.nan,
        ),
    )


def _landau_tilt__n8(eps, s0, r, phi):
    # landau_tilt, fixed: n = 8; 78 operations, 17 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_tilt__n8_body(eps, s0, r, phi)


def _landau_tilt__n8_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n8(s0, r)
    x0 = np.greater(s0, 3.6407188844978187)
    # hi + lo = -3.6407188844978187304 (the rounding of hi added back)
    x1 = (s0 - 3.6407188844978187) - 6.6731278765260039e-17
    x2 = 0.27467102836695251 * x1
    x7 = deficit0
    x8 = -0.54934205673390502 * x1 * (x7 - 2) / (13.254833995939041 * r + 2 * x7**2 - 6 * x7 + 4)
    x9 = root0
    x10 = eps - np.where(x0, x2, x8)
    x11 = np.where(x0, 1, x9)
    x12 = eps + 1
    x13 = 59.64675298172569 * x12
    x14 = np.cos(8 * phi)
    x15 = eps - x2
    x16 = 144 * eps - 203.64675298172568 * x12 + 144
    x17 = eps - x8
    x18 = x13 * x9
    x19 = 374.4490603852779 * x9
    x20 = x12 * x9
    return np.where(
        np.where(x0, np.greater_equal(eps, x2), np.greater_equal(eps, x8)),
        0,
        np.where(
            np.where(
                x0,
                np.less(x12 * (16.5685424949238 * x14 * x15 - 374.4490603852779 * x15 + x16), 0),
                np.where(
                    x0,
                    np.less(x20 * (16.5685424949238 * x14 * x15 * x9 - x15 * x19 - x18), 0),
                    np.less(x20 * (16.5685424949238 * x14 * x17 * x9 - x17 * x19 - x18), 0),
                ),
            ),
            17.835807127868843
            * np.sqrt(
                x10
                / (16.5685424949238 * x10 * x11 * x14 - 374.4490603852779 * x10 * x11 - x11 * x13)
            )
            * np.where(x0, 1, np.sqrt(x9)),
            np.nan,
        ),
    )


def _landau_tilt__n8_phidefault(eps, s0, r):
    # landau_tilt, fixed: n = 8, phi = default; 59 operations, 16 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_tilt__n8_phidefault_body(eps, s0, r)


def _landau_tilt__n8_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n8(s0, r)
    x0 = np.greater(s0, 3.6407188844978187)
    # hi + lo = -3.6407188844978187304 (the rounding of hi added back)
    x1 = (s0 - 3.6407188844978187) - 6.6731278765260039e-17
    x2 = 0.27467102836695251 * x1
    x7 = deficit0
    x8 = -0.54934205673390502 * x1 * (x7 - 2) / (13.254833995939041 * r + 2 * x7**2 - 6 * x7 + 4)
    x9 = root0
    x10 = eps - np.where(x0, x2, x8)
    x11 = np.where(x0, 1, x9)
    x12 = eps + 1
    x13 = 1.6568542494923801 * x12
    x14 = eps - x2
    x15 = 4 * eps - 5.6568542494923806 * x12 + 4
    x16 = eps - x8
    x17 = x13 * x9
    x18 = 9.9411254969542817 * x9
    x19 = x12 * x9
    return np.where(
        np.where(x0, np.greater_equal(eps, x2), np.greater_equal(eps, x8)),
        0,
        np.where(
            np.where(
                x0,
                np.greater(x12 * (9.9411254969542817 * x14 - x15), 0),
                np.where(
                    x0,
                    np.greater(x19 * (x14 * x18 + x17), 0),
                    np.greater(x19 * (x16 * x18 + x17), 0),
                ),
            ),
            2.9726345213114738
            * np.sqrt(-x10 / (9.9411254969542817 * x10 * x11 + x11 * x13))
            * np.where(x0, 1, np.sqrt(x9)),
            np.nan,
        ),
    )


def _landau_tilt__n10(eps, s0, r, phi):
    # landau_tilt, fixed: n = 10; 56 operations, 16 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_tilt__n10_body(eps, s0, r, phi)


def _landau_tilt__n10_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n10(s0, r)
    x0 = np.greater_equal(s0, 3.6051058027908494)
    # hi + lo = -3.6051058027908491671 (the rounding of hi added back)
    x1 = (s0 - 3.6051058027908494) + 1.8930242548484907e-16
    x2 = 0.27738436947560929 * x1
    x7 = deficit0
    x8 = -0.55476873895121859 * x1 * (x7 - 2) / (12.996787849316252 * r + 2 * x7**2 - 6 * x7 + 4)
    x9 = root0
    x10 = eps - np.where(x0, x2, x8)
    x11 = np.where(x0, 1, x9)
    x12 = eps + 1
    x13 = 116.97109064384628 * x12
    x14 = 116.97109064384628 * x12
    x15 = eps - x2
    x16 = eps - x8
    x17 = x13 * x9
    x18 = 734.31851348636826 * x9
    x19 = x12 * x9
    return np.where(
        np.where(x0, np.greater_equal(eps, x2), np.greater_equal(eps, x8)),
        0,
        np.where(
            np.where(
                x0,
                np.greater(x12 * (x14 + 734.31851348636826 * x15), 0),
                np.where(
                    x0,
                    np.greater(x19 * (x15 * x18 + x17), 0),
                    np.greater(x19 * (x16 * x18 + x17), 0),
                ),
            ),
            24.976905668380542
            * np.sqrt(-x10 / (734.31851348636826 * x10 * x11 + x11 * x13))
            * np.where(x0, 1, np.sqrt(x9)),
            np.nan,
        ),
    )


def _landau_tilt__n10_phidefault(eps, s0, r):
    # landau_tilt, fixed: n = 10, phi = default; 56 operations, 16 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_tilt__n10_phidefault_body(eps, s0, r)


def _landau_tilt__n10_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n10(s0, r)
    x0 = np.greater_equal(s0, 3.6051058027908494)
    # hi + lo = -3.6051058027908491671 (the rounding of hi added back)
    x1 = (s0 - 3.6051058027908494) + 1.8930242548484907e-16
    x2 = 0.27738436947560929 * x1
    x7 = deficit0
    x8 = -0.55476873895121859 * x1 * (x7 - 2) / (12.996787849316252 * r + 2 * x7**2 - 6 * x7 + 4)
    x9 = root0
    x10 = eps - np.where(x0, x2, x8)
    x11 = np.where(x0, 1, x9)
    x12 = eps + 1
    x13 = 116.97109064384628 * x12
    x14 = 116.97109064384628 * x12
    x15 = eps - x2
    x16 = eps - x8
    x17 = x13 * x9
    x18 = 734.31851348636826 * x9
    x19 = x12 * x9
    return np.where(
        np.where(x0, np.greater_equal(eps, x2), np.greater_equal(eps, x8)),
        0,
        np.where(
            np.where(
                x0,
                np.greater(x12 * (x14 + 734.31851348636826 * x15), 0),
                np.where(
                    x0,
                    np.greater(x19 * (x15 * x18 + x17), 0),
                    np.greater(x19 * (x16 * x18 + x17), 0),
                ),
            ),
            24.976905668380542
            * np.sqrt(-x10 / (734.31851348636826 * x10 * x11 + x11 * x13))
            * np.where(x0, 1, np.sqrt(x9)),
            np.nan,
        ),
    )


def _landau_tilt__n12(eps, s0, r, phi):
    # landau_tilt, fixed: n = 12; 59 operations, 16 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_tilt__n12_body(eps, s0, r, phi)


def _landau_tilt__n12_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n12(s0, r)
    x0 = np.greater_equal(s0, 3.5863018886722142)
    # hi + lo = -3.5863018886722140964 (the rounding of hi added back)
    x1 = (s0 - 3.5863018886722142) + 1.2558248272769879e-16
    x2 = 0.27883876791260265 * x1
    x7 = deficit0
    x8 = -0.55767753582520529 * x1 * (x7 - 2) / (12.861561236693889 * r + 2 * x7**2 - 6 * x7 + 4)
    x9 = root0
    x10 = eps - np.where(x0, x2, x8)
    x11 = np.where(x0, 1, x9)
    x12 = eps + 1
    x13 = 57.877025565122501 * x12
    x14 = eps - x2
    x15 = 432 * eps - 374.12297443487751 * x12 + 432
    x16 = eps - x8
    x17 = x13 * x9
    x18 = 363.33910493660238 * x9
    x19 = x12 * x9
    return np.where(
        np.where(x0, np.greater_equal(eps, x2), np.greater_equal(eps, x8)),
        0,
        np.where(
            np.where(
                x0,
                np.greater(x12 * (363.33910493660238 * x14 + x15), 0),
                np.where(
                    x0,
                    np.greater(x19 * (x14 * x18 + x17), 0),
                    np.greater(x19 * (x16 * x18 + x17), 0),
                ),
            ),
            17.569219381653056
            * np.sqrt(-x10 / (363.33910493660238 * x10 * x11 + x11 * x13))
            * np.where(x0, 1, np.sqrt(x9)),
            np.nan,
        ),
    )


def _landau_tilt__n12_phidefault(eps, s0, r):
    # landau_tilt, fixed: n = 12, phi = default; 59 operations, 16 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _landau_tilt__n12_phidefault_body(eps, s0, r)


def _landau_tilt__n12_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n12(s0, r)
    x0 = np.greater_equal(s0, 3.5863018886722142)
    # hi + lo = -3.5863018886722140964 (the rounding of hi added back)
    x1 = (s0 - 3.5863018886722142) + 1.2558248272769879e-16
    x2 = 0.27883876791260265 * x1
    x7 = deficit0
    x8 = -0.55767753582520529 * x1 * (x7 - 2) / (12.861561236693889 * r + 2 * x7**2 - 6 * x7 + 4)
    x9 = root0
    x10 = eps - np.where(x0, x2, x8)
    x11 = np.where(x0, 1, x9)
    x12 = eps + 1
    x13 = 57.877025565122501 * x12
    x14 = eps - x2
    x15 = 432 * eps - 374.12297443487751 * x12 + 432
    x16 = eps - x8
    x17 = x13 * x9
    x18 = 363.33910493660238 * x9
    x19 = x12 * x9
    return np.where(
        np.where(x0, np.greater_equal(eps, x2), np.greater_equal(eps, x8)),
        0,
        np.where(
            np.where(
                x0,
                np.greater(x12 * (363.33910493660238 * x14 + x15), 0),
                np.where(
                    x0,
                    np.greater(x19 * (x14 * x18 + x17), 0),
                    np.greater(x19 * (x16 * x18 + x17), 0),
                ),
            ),
            17.569219381653056
            * np.sqrt(-x10 / (363.33910493660238 * x10 * x11 + x11 * x13))
            * np.where(x0, 1, np.sqrt(x9)),
            np.nan,
        ),
    )


def minimised_energy(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6
) -> float | np.ndarray:
    r"""Energy minimised over the tilt, in kappa_A A0^2.

    .. math::

        E_{\min} = \begin{cases} 2 \ell^{2} n r \left(\epsilon -
        \epsilon_{*}\left(s_0,r\right)\right)^{2} \tan{\left(\frac{\pi}{n} \right)} +
        \frac{\left(\ell^{2} \left(\epsilon + 1\right)^{2} - 1\right)^{2}}{2} & \text{for}\:
        \epsilon \geq \epsilon_{*}\left(s_0,r\right) \\\frac{\left(\ell^{2} \left(\epsilon +
        1\right)^{2} - 1\right)^{2}}{2} & \text{otherwise} \end{cases}

    Parameters
    ----------
    eps : float or array_like
        imposed isotropic strain (dilation > 0, compression < 0).
        Domain: (-1, inf).
    s0 : float or array_like
        target shape index P0/sqrt(A0).
        Domain: (0, inf).
    r : float or array_like
        rigidity ratio kappa_P/(kappa_A A0).
        Domain: [0, inf).
    n : int, default 6
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8, 10, 12]; other values use the general form.
        A scalar integer (not an array).

    Returns
    -------
    float or ndarray
        Broadcast over the array arguments; a float for scalar arguments.

    Raises
    ------
    ValueError
        If an argument is outside its domain or is not finite (NaN and infinities
        are rejected, not propagated: mask them before calling), is beyond the
        double range (a long double of 1e400), or if the array arguments do not
        broadcast together. The message names the argument.
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    E(eps) = min_theta E(eps, theta).

    Exact: 1/2 (a - 1)^2 + r/2 (s0* ell)^2 max(eps - eps*, 0)^2 at the ground-state size,
    for every n and orientation (the tilt removes all perimeter tension below eps* and none
    above).

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:minimised_energy``
    - n = 3: ``eq:vm:minimised_energy:n3``
    - n = 4: ``eq:vm:minimised_energy:n4``
    - n = 5: ``eq:vm:minimised_energy:n5``
    - n = 6: ``eq:vm:minimised_energy:n6``
    - n = 7: ``eq:vm:minimised_energy:n7``
    - n = 8: ``eq:vm:minimised_energy:n8``
    - n = 10: ``eq:vm:minimised_energy:n10``
    - n = 12: ``eq:vm:minimised_energy:n12``

    Paper: eq. (5), the minimised energy.
    Derived in: derive.physics.minimisation.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if n == 3:
        return _rt.evaluate(_minimised_energy__n3, (eps, s0, r), (_EPS, _S0, _R))
    if n == 4:
        return _rt.evaluate(_minimised_energy__n4, (eps, s0, r), (_EPS, _S0, _R))
    if n == 5:
        return _rt.evaluate(_minimised_energy__n5, (eps, s0, r), (_EPS, _S0, _R))
    if n == 6:
        return _rt.evaluate(_minimised_energy__n6, (eps, s0, r), (_EPS, _S0, _R))
    if n == 7:
        return _rt.evaluate(_minimised_energy__n7, (eps, s0, r), (_EPS, _S0, _R))
    if n == 8:
        return _rt.evaluate(_minimised_energy__n8, (eps, s0, r), (_EPS, _S0, _R))
    if n == 10:
        return _rt.evaluate(_minimised_energy__n10, (eps, s0, r), (_EPS, _S0, _R))
    if n == 12:
        return _rt.evaluate(_minimised_energy__n12, (eps, s0, r), (_EPS, _S0, _R))
    return _rt.evaluate(_minimised_energy__general, (eps, s0, r), (_EPS, _S0, _R), extra=(n,))


def _minimised_energy__general(eps, s0, r, n):
    # minimised_energy, fixed: none (general form); 45 operations, 16 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimised_energy__general_body(eps, s0, r, n)


def _minimised_energy__general_body(eps, s0, r, n):
    root0, deficit0 = _positive_cubic_root__general(s0, r, n)
    x0 = np.sqrt(n)
    x1 = np.tan(3.1415926535897931 / n)
    x2 = np.sqrt(x1)
    x3 = x0 * x2
    x4 = 2 * x3
    x5 = np.greater_equal(s0, x4)
    x6 = n * r * x1
    x7 = 2 * x6
    x11 = -s0 + x4
    x12 = -x11
    x14 = np.where(x5, 1, root0**2)
    x15 = (1 / 2) * (x14 * (eps + 1) ** 2 - 1) ** 2
    x16 = 1 / (x0 * x2)
    x17 = (1 / 2) * x12 * x16
    x18 = deficit0
    x19 = x11 * x16 * (x18 - 2) / (2 * x18**2 - 6 * x18 + 4 * x6 + 4)
    return np.where(
        np.where(x5, np.greater_equal(eps, x17), np.greater_equal(eps, x19)),
        x14 * x7 * (eps - np.where(x5, x17, x19)) ** 2 + x15,
        x15,
    )


def _minimised_energy__n3(eps, s0, r):
    # minimised_energy, fixed: n = 3; 32 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimised_energy__n3_body(eps, s0, r)


def _minimised_energy__n3_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n3(s0, r)
    x0 = np.greater(s0, 4.559014113909555)
    x1 = 10.392304845413264 * r
    # hi + lo = -4.5590141139095552840 (the rounding of hi added back)
    x5 = (s0 - 4.559014113909555) - 2.6242282493491248e-16
    x7 = np.where(x0, 1, root0**2)
    x8 = (1 / 2) * (x7 * (eps + 1) ** 2 - 1) ** 2
    x9 = 0.2193456688254154 * x5
    x10 = deficit0
    x11 = (
        -0.43869133765083079 * x5 * (x10 - 2) / (20.784609690826528 * r + 2 * x10**2 - 6 * x10 + 4)
    )
    return np.where(
        np.where(x0, np.greater_equal(eps, x9), np.greater_equal(eps, x11)),
        x1 * x7 * (eps - np.where(x0, x9, x11)) ** 2 + x8,
        x8,
    )


def _minimised_energy__n4(eps, s0, r):
    # minimised_energy, fixed: n = 4; 32 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimised_energy__n4_body(eps, s0, r)


def _minimised_energy__n4_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = np.greater_equal(s0, 4)
    x1 = 8 * r
    x5 = s0 - 4
    x7 = np.where(x0, 1, root0**2)
    x8 = (1 / 2) * (x7 * (eps + 1) ** 2 - 1) ** 2
    x9 = (1 / 4) * s0 - 1
    x10 = deficit0
    x11 = -1 / 2 * x5 * (x10 - 2) / (16 * r + 2 * x10**2 - 6 * x10 + 4)
    return np.where(
        np.where(x0, np.greater_equal(eps, x9), np.greater_equal(eps, x11)),
        x1 * x7 * (eps - np.where(x0, x9, x11)) ** 2 + x8,
        x8,
    )


def _minimised_energy__n5(eps, s0, r):
    # minimised_energy, fixed: n = 5; 32 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimised_energy__n5_body(eps, s0, r)


def _minimised_energy__n5_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = np.greater(s0, 3.8119352775338693)
    x1 = 7.2654252800536092 * r
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x5 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x7 = np.where(x0, 1, root0**2)
    x8 = (1 / 2) * (x7 * (eps + 1) ** 2 - 1) ** 2
    x9 = 0.26233393990019416 * x5
    x10 = deficit0
    x11 = (
        -0.52466787980038831 * x5 * (x10 - 2) / (14.530850560107218 * r + 2 * x10**2 - 6 * x10 + 4)
    )
    return np.where(
        np.where(x0, np.greater_equal(eps, x9), np.greater_equal(eps, x11)),
        x1 * x7 * (eps - np.where(x0, x9, x11)) ** 2 + x8,
        x8,
    )


def _minimised_energy__n6(eps, s0, r):
    # minimised_energy, fixed: n = 6; 32 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimised_energy__n6_body(eps, s0, r)


def _minimised_energy__n6_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = np.greater(s0, 3.7224194364083982)
    x1 = 6.9282032302755088 * r
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x5 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x7 = np.where(x0, 1, root0**2)
    x8 = (1 / 2) * (x7 * (eps + 1) ** 2 - 1) ** 2
    x9 = 0.2686424829558855 * x5
    x10 = deficit0
    x11 = -0.537284965911771 * x5 * (x10 - 2) / (13.856406460551018 * r + 2 * x10**2 - 6 * x10 + 4)
    return np.where(
        np.where(x0, np.greater_equal(eps, x9), np.greater_equal(eps, x11)),
        x1 * x7 * (eps - np.where(x0, x9, x11)) ** 2 + x8,
        x8,
    )


def _minimised_energy__n7(eps, s0, r):
    # minimised_energy, fixed: n = 7; 32 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimised_energy__n7_body(eps, s0, r)


def _minimised_energy__n7_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n7(s0, r)
    x0 = np.greater_equal(s0, 3.6720688074450352)
    x1 = 6.7420446633054008 * r
    # hi + lo = -3.6720688074450350693 (the rounding of hi added back)
    x5 = (s0 - 3.6720688074450352) + 9.6356182788849407e-17
    x7 = np.where(x0, 1, root0**2)
    x8 = (1 / 2) * (x7 * (eps + 1) ** 2 - 1) ** 2
    x9 = 0.27232605172662422 * x5
    x10 = deficit0
    x11 = (
        -0.54465210345324844 * x5 * (x10 - 2) / (13.484089326610802 * r + 2 * x10**2 - 6 * x10 + 4)
    )
    return np.where(
        np.where(x0, np.greater_equal(eps, x9), np.greater_equal(eps, x11)),
        x1 * x7 * (eps - np.where(x0, x9, x11)) ** 2 + x8,
        x8,
    )


def _minimised_energy__n8(eps, s0, r):
    # minimised_energy, fixed: n = 8; 32 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimised_energy__n8_body(eps, s0, r)


def _minimised_energy__n8_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n8(s0, r)
    x0 = np.greater(s0, 3.6407188844978187)
    x1 = 6.6274169979695206 * r
    # hi + lo = -3.6407188844978187304 (the rounding of hi added back)
    x5 = (s0 - 3.6407188844978187) - 6.6731278765260039e-17
    x7 = np.where(x0, 1, root0**2)
    x8 = (1 / 2) * (x7 * (eps + 1) ** 2 - 1) ** 2
    x9 = 0.27467102836695251 * x5
    x10 = deficit0
    x11 = (
        -0.54934205673390502 * x5 * (x10 - 2) / (13.254833995939041 * r + 2 * x10**2 - 6 * x10 + 4)
    )
    return np.where(
        np.where(x0, np.greater_equal(eps, x9), np.greater_equal(eps, x11)),
        x1 * x7 * (eps - np.where(x0, x9, x11)) ** 2 + x8,
        x8,
    )


def _minimised_energy__n10(eps, s0, r):
    # minimised_energy, fixed: n = 10; 32 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimised_energy__n10_body(eps, s0, r)


def _minimised_energy__n10_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n10(s0, r)
    x0 = np.greater_equal(s0, 3.6051058027908494)
    x1 = 6.4983939246581262 * r
    # hi + lo = -3.6051058027908491671 (the rounding of hi added back)
    x5 = (s0 - 3.6051058027908494) + 1.8930242548484907e-16
    x7 = np.where(x0, 1, root0**2)
    x8 = (1 / 2) * (x7 * (eps + 1) ** 2 - 1) ** 2
    x9 = 0.27738436947560929 * x5
    x10 = deficit0
    x11 = (
        -0.55476873895121859 * x5 * (x10 - 2) / (12.996787849316252 * r + 2 * x10**2 - 6 * x10 + 4)
    )
    return np.where(
        np.where(x0, np.greater_equal(eps, x9), np.greater_equal(eps, x11)),
        x1 * x7 * (eps - np.where(x0, x9, x11)) ** 2 + x8,
        x8,
    )


def _minimised_energy__n12(eps, s0, r):
    # minimised_energy, fixed: n = 12; 32 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _minimised_energy__n12_body(eps, s0, r)


def _minimised_energy__n12_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n12(s0, r)
    x0 = np.greater_equal(s0, 3.5863018886722142)
    x1 = 6.4307806183469447 * r
    # hi + lo = -3.5863018886722140964 (the rounding of hi added back)
    x5 = (s0 - 3.5863018886722142) + 1.2558248272769879e-16
    x7 = np.where(x0, 1, root0**2)
    x8 = (1 / 2) * (x7 * (eps + 1) ** 2 - 1) ** 2
    x9 = 0.27883876791260265 * x5
    x10 = deficit0
    x11 = (
        -0.55767753582520529 * x5 * (x10 - 2) / (12.861561236693889 * r + 2 * x10**2 - 6 * x10 + 4)
    )
    return np.where(
        np.where(x0, np.greater_equal(eps, x9), np.greater_equal(eps, x11)),
        x1 * x7 * (eps - np.where(x0, x9, x11)) ** 2 + x8,
        x8,
    )
