"""vmelastic.moduli: generated NumPy functions.

This file was written by `make derive` (python -m derive); do not edit it by hand.
Template: derive/emit/python/templates/module.py.jinja
Derived in: derive.physics.moduli
SymPy 1.14.0
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from . import _runtime as _rt

__all__ = [
    "diagonal_shear_modulus",
    "isotropic_stress",
    "nonaffine_bulk_modulus",
    "nonaffine_poissons_ratio",
    "nonaffine_shear_modulus",
    "nonaffine_youngs_modulus",
    "poissons_ratio",
    "relaxed_bulk_modulus",
    "relaxed_shear_modulus",
    "shear_modulus",
    "simple_shear_modulus",
    "softest_shear_modulus",
    "stiffest_shear_axis",
    "stiffest_shear_modulus",
    "tensor_bulk_modulus",
    "transverse_simple_shear_modulus",
    "youngs_modulus",
]

# the real arguments' intervals, as the functions below check them
_EPS = _rt.Domain("eps", lower=-1.0, lower_open=True, allowed="(-1, inf)")
_PHI = _rt.Domain("phi", allowed="(-inf, inf)")
_R = _rt.Domain("r", lower=0.0, lower_open=False, allowed="[0, inf)")
_S0 = _rt.Domain("s0", lower=0.0, lower_open=True, allowed="(0, inf)")


def _positive_cubic_root__n4(s0, r):
    # the positive root of a cubic shared by the kernels below, and its deficit 1 - root
    x0 = 2 * r
    return _rt.positive_cubic_root(8 * r - 1, -s0 * x0, -x0 * (s0 - 4), both=True)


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


def diagonal_shear_modulus(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Pure-shear modulus along the diagonals, in kappa_A A0 per current area.

    .. math::

        \mu_{\mathrm{d}} = C_{33}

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
        Emitted for n in [4, 5, 6].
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
    C33 of the stress-response tensor (d sigma_xy/d g_xy).

    A stress-response modulus (the Cauchy stress's response to an incremental strain of the
    pre-stressed state, as a mechanical test measures it), per unit current area. The cell
    follows the tissue (affine: the tilt stays at the state's theta*); the state is the
    ground-state cell under the isotropic pre-strain at its minimising tilt. See
    derive/physics/moduli.py for the definitions. Equal to shear_modulus where the tensor is
    isotropic (n != 4 on the rigid branch); the square's two shear moduli differ.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - n = 4: ``eq:vm:diagonal_shear_modulus:n4``
    - n = 4, phi omitted: ``eq:vm:diagonal_shear_modulus:n4_phidefault``
    - n = 5: ``eq:vm:diagonal_shear_modulus:n5``
    - n = 5, phi omitted: ``eq:vm:diagonal_shear_modulus:n5_phidefault``
    - n = 6: ``eq:vm:diagonal_shear_modulus:n6``
    - n = 6, phi omitted: ``eq:vm:diagonal_shear_modulus:n6_phidefault``

    Paper: abstract (shear modulus under finite strain).
    Derived in: derive.physics.moduli.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 4 and phi is None:
        return _rt.evaluate(_diagonal_shear_modulus__n4_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 5 and phi is None:
        return _rt.evaluate(_diagonal_shear_modulus__n5_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 6 and phi is None:
        return _rt.evaluate(_diagonal_shear_modulus__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(_diagonal_shear_modulus__n4, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 5:
        return _rt.evaluate(_diagonal_shear_modulus__n5, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 6:
        return _rt.evaluate(_diagonal_shear_modulus__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    raise ValueError(
        f"diagonal_shear_modulus: no closed form emitted for n = {n!r}; emitted: n=4; n=5; n=6"
    )


def _diagonal_shear_modulus__n4(eps, s0, r, phi):
    # diagonal_shear_modulus, fixed: n = 4; 89 operations, 26 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _diagonal_shear_modulus__n4_body(eps, s0, r, phi)


def _diagonal_shear_modulus__n4_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = 1 / (eps + 1)
    x1 = (1 / 4) * s0 - 1
    x2 = np.greater_equal(s0, 4)
    x3 = s0 - 4
    x5 = deficit0
    x6 = -1 / 2 * x3 * (x5 - 2) / (16 * r + 2 * x5**2 - 6 * x5 + 4)
    x7 = np.where(x2, x1, x6)
    x8 = r * x0 * (4 * eps - 4 * x7)
    x9 = np.sin(phi)
    x10 = np.cos(phi)
    x11 = -x10 + x9
    x12 = x11**2
    x13 = x10 + x9
    x14 = x9**2
    x15 = x10**2
    x16 = (1 / 4) / (np.sqrt(x14 + x15) * (x14 + x15))
    x17 = x13**2 * x16
    x18 = x11**2
    x19 = x13**2 * x16
    x20 = 4 * x0 * (-eps + x7)
    root1 = _convex_root__n4_phi(x20, np.sqrt(np.maximum(0, x20)) / np.sqrt(x10**4 + x9**4), phi)
    x21 = root1
    x22 = x10 + x21 * x9
    x23 = 1 / np.sqrt(x14 + x22**2)
    x24 = -x10 * x21 + x9
    x25 = -x24
    x26 = 1 / np.sqrt(x15 + x25**2)
    return np.where(
        np.where(x2, np.greater_equal(eps, x1), np.greater_equal(eps, x6)),
        x8 * (x12 * x17 + x12 * x19 + x17 * x18 + x18 * x19) + x8,
        r * (-x10 * x24 * x26 + x10 * x25 * x26 + 2 * x22 * x23 * x9) ** 2,
    )


def _diagonal_shear_modulus__n4_phidefault(eps, s0, r):
    # diagonal_shear_modulus, fixed: n = 4, phi = default; 37 operations, 10 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _diagonal_shear_modulus__n4_phidefault_body(eps, s0, r)


def _diagonal_shear_modulus__n4_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = 1 / (eps + 1)
    x1 = (1 / 4) * s0 - 1
    x2 = np.greater_equal(s0, 4)
    x3 = s0 - 4
    x4 = 2 * r
    x5 = deficit0
    x6 = -1 / 2 * x3 * (x5 - 2) / (16 * r + 2 * x5**2 - 6 * x5 + 4)
    x7 = np.where(x2, x1, x6)
    x8 = 4 * x0 * (-eps + x7)
    root1 = _convex_root__n4(x8, np.sqrt(np.maximum(0, x8)))
    x9 = root1**2
    return np.where(
        np.where(x2, np.greater_equal(eps, x1), np.greater_equal(eps, x6)),
        x0 * x4 * (4 * eps - 4 * x7),
        4 * r * x9 / (x9 + 1),
    )


def _diagonal_shear_modulus__n5(eps, s0, r, phi):
    # diagonal_shear_modulus, fixed: n = 5; 223 operations, 44 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _diagonal_shear_modulus__n5_body(eps, s0, r, phi)


def _diagonal_shear_modulus__n5_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = 1 / (eps + 1)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x1 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x2 = 0.26233393990019416 * x1
    x3 = np.greater(s0, 3.8119352775338693)
    x5 = deficit0
    x6 = -0.52466787980038831 * x1 * (x5 - 2) / (14.530850560107218 * r + 2 * x5**2 - 6 * x5 + 4)
    x7 = eps - np.where(x3, x2, x6)
    x8 = r * x0 * x7
    x9 = np.sin(phi)
    x10 = 0.76238705550677388 * x9
    x11 = np.cos(phi)
    x12 = 0.76238705550677388 * x11
    x13 = x9**2
    x14 = 0.95105651629515353 * x9
    x15 = 0.30901699437494745 * x11
    x16 = -x14 + x15
    x17 = 0.76238705550677388 * x16
    x18 = 0.30901699437494745 * x9
    x19 = 0.95105651629515353 * x11 + x18
    x20 = 0.76238705550677388 * x19
    x21 = x19**2
    x22 = 0.80901699437494745 * x9
    x23 = 0.58778525229247314 * x11 - x22
    x24 = 0.76238705550677388 * x23
    x25 = 0.58778525229247314 * x9
    x26 = 0.80901699437494745 * x11
    x27 = x25 + x26
    x28 = 0.76238705550677388 * x27
    x29 = -x28
    x30 = x23**2
    x31 = -x25 + x26
    x32 = 0.76238705550677388 * x31
    x33 = 0.58778525229247314 * x11 + x22
    x34 = 0.76238705550677388 * x33
    x35 = x33**2
    x36 = 0.95105651629515353 * x11 - x18
    x37 = 0.76238705550677388 * x36
    x38 = x14 + x15
    x39 = -0.76238705550677388 * x38
    x40 = x36**2
    x41 = -5 * x0 * x7
    root1 = _convex_root__n5_phi(
        x41,
        np.sqrt(np.maximum(0, x41))
        / np.sqrt(
            (1 / 2) * x19**4
            + (1 / 2) * x23**4
            + (1 / 2) * x33**4
            + (1 / 2) * x36**4
            + (1 / 2) * x9**4
        ),
        phi,
    )
    x42 = root1
    x43 = x19 * x42
    x44 = x33 * x42
    return np.where(
        np.where(x3, np.greater_equal(eps, x2), np.greater_equal(eps, x6)),
        3.8119352775338693
        * x8
        * (
            (1 / 4)
            * (-x10 + 0.76238705550677388 * x11) ** 2
            * (x10 + x12) ** 2
            / (
                np.sqrt(0.58123402240428867 * x11**2 + 0.58123402240428867 * x13)
                * (0.58123402240428867 * x11**2 + 0.58123402240428867 * x13)
            )
            + (1 / 4)
            * (-x24 - x28) ** 2
            * (x24 + x29) ** 2
            / (
                np.sqrt(0.58123402240428867 * x27**2 + 0.58123402240428867 * x30)
                * (0.58123402240428867 * x27**2 + 0.58123402240428867 * x30)
            )
            + (1 / 4)
            * (-x37 - x39) ** 2
            * (x37 + 0.76238705550677388 * x38) ** 2
            / (
                np.sqrt(0.58123402240428867 * x38**2 + 0.58123402240428867 * x40)
                * (0.58123402240428867 * x38**2 + 0.58123402240428867 * x40)
            )
            + (1 / 4)
            * (-x32 - x34) ** 2
            * (-x32 + x34) ** 2
            / (
                np.sqrt(0.58123402240428867 * x31**2 + 0.58123402240428867 * x35)
                * (0.58123402240428867 * x31**2 + 0.58123402240428867 * x35)
            )
            + (1 / 4)
            * (x17 - x20) ** 2
            * (x17 + x20) ** 2
            / (
                np.sqrt(0.58123402240428867 * x16**2 + 0.58123402240428867 * x21)
                * (0.58123402240428867 * x16**2 + 0.58123402240428867 * x21)
            )
        )
        + 3.6327126400268046 * x8,
        r
        * (
            x19 * (x17 + 0.76238705550677388 * x43) / np.sqrt(x21 + (-x14 + x15 + x43) ** 2)
            + x23 * (0.76238705550677388 * x23 * x42 + x29) / np.sqrt(x30 + (x23 * x42 - x27) ** 2)
            - x33 * (-x32 - 0.76238705550677388 * x44) / np.sqrt(x35 + (-x25 + x26 + x44) ** 2)
            - x36 * (-0.76238705550677388 * x36 * x42 - x39) / np.sqrt(x40 + (x36 * x42 - x38) ** 2)
            + x9 * (x10 * x42 + x12) / np.sqrt(x13 + (x11 + x42 * x9) ** 2)
        )
        ** 2,
    )


def _diagonal_shear_modulus__n5_phidefault(eps, s0, r):
    # diagonal_shear_modulus, fixed: n = 5, phi = default; 76 operations, 11 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _diagonal_shear_modulus__n5_phidefault_body(eps, s0, r)


def _diagonal_shear_modulus__n5_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = 1 / (eps + 1)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x1 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x2 = 0.26233393990019416 * x1
    x3 = np.greater(s0, 3.8119352775338693)
    x5 = deficit0
    x6 = -0.52466787980038831 * x1 * (x5 - 2) / (14.530850560107218 * r + 2 * x5**2 - 6 * x5 + 4)
    x7 = eps - np.where(x3, x2, x6)
    x8 = -5 * x0 * x7
    root1 = _convex_root__n5(x8, 1.0327955589886446 * np.sqrt(np.maximum(0, x8)))
    x9 = root1
    x10 = 0.23559055644306948 * x9
    x11 = 0.61678408419645636 * x9
    # hi + lo = 0.44811986776556479729 (the rounding of hi added back)
    # hi + lo = -0.72654252800536088590 (the rounding of hi added back)
    # hi + lo = -0.72507317707879223825 (the rounding of hi added back)
    # hi + lo = -3.0776835371752534026 (the rounding of hi added back)
    # hi + lo = 0.72507317707879223825 (the rounding of hi added back)
    # hi + lo = 3.0776835371752534026 (the rounding of hi added back)
    # hi + lo = -0.44811986776556479729 (the rounding of hi added back)
    # hi + lo = 0.72654252800536088590 (the rounding of hi added back)
    return np.where(
        np.where(x3, np.greater_equal(eps, x2), np.greater_equal(eps, x6)),
        5.4490689600402069 * r * x0 * x7,
        r
        * (
            0.76238705550677388 * x9 / np.sqrt(x9**2 + 1)
            - 1.0
            * ((-x11 + 0.44811986776556478) + 1.4000142741478882e-17)
            / np.sqrt(((x9 - 0.7265425280053609) + 1.3283798985961028e-17) ** 2 + 1)
            + ((x10 - 0.72507317707879226) + 2.5401656102459546e-17)
            / np.sqrt(((x9 - 3.0776835371752536) + 1.5604510480123677e-16) ** 2 + 1)
            + ((x10 + 0.72507317707879226) - 2.5401656102459546e-17)
            / np.sqrt(((x9 + 3.0776835371752536) - 1.5604510480123677e-16) ** 2 + 1)
            - 1.0
            * ((-x11 - 0.44811986776556478) - 1.4000142741478882e-17)
            / np.sqrt(((x9 + 0.7265425280053609) - 1.3283798985961028e-17) ** 2 + 1)
        )
        ** 2,
    )


def _diagonal_shear_modulus__n6(eps, s0, r, phi):
    # diagonal_shear_modulus, fixed: n = 6; 151 operations, 45 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _diagonal_shear_modulus__n6_body(eps, s0, r, phi)


def _diagonal_shear_modulus__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = 1 / (eps + 1)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x1 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x2 = 0.2686424829558855 * x1
    x3 = np.greater(s0, 3.7224194364083982)
    x5 = deficit0
    x6 = -0.537284965911771 * x1 * (x5 - 2) / (13.856406460551018 * r + 2 * x5**2 - 6 * x5 + 4)
    x7 = eps - np.where(x3, x2, x6)
    x8 = r * x0 * x7
    x9 = np.sin(phi)
    x10 = 0.62040323940139974 * x9
    x11 = np.cos(phi)
    x12 = 0.62040323940139974 * x11
    x13 = x10 - x12
    x14 = x10 + x12
    x15 = x9**2
    x16 = (1 / 4) / (
        np.sqrt(0.38490017945975052 * x11**2 + 0.38490017945975052 * x15)
        * (0.38490017945975052 * x11**2 + 0.38490017945975052 * x15)
    )
    x17 = 0.8660254037844386 * x9
    x18 = (1 / 2) * x11
    x19 = -x17 + x18
    x20 = 0.62040323940139974 * x19
    x21 = (1 / 2) * x9
    x22 = 0.8660254037844386 * x11 + x21
    x23 = 0.62040323940139974 * x22
    x24 = x20 - x23
    x25 = x20 + x23
    x26 = x22**2
    x27 = (1 / 4) / (
        np.sqrt(0.38490017945975052 * x19**2 + 0.38490017945975052 * x26)
        * (0.38490017945975052 * x19**2 + 0.38490017945975052 * x26)
    )
    x28 = 0.8660254037844386 * x11 - x21
    x29 = 0.62040323940139974 * x28
    x30 = x17 + x18
    x31 = 0.62040323940139974 * x30
    x32 = -x31
    x33 = x29 + x32
    x34 = x29 + x31
    x35 = x28**2
    x36 = (1 / 4) / (
        np.sqrt(0.38490017945975052 * x30**2 + 0.38490017945975052 * x35)
        * (0.38490017945975052 * x30**2 + 0.38490017945975052 * x35)
    )
    x37 = -6 * x0 * x7
    root1 = _convex_root__n6_phi(
        x37, np.sqrt(np.maximum(0, x37)) / np.sqrt(x22**4 + x28**4 + x9**4), phi
    )
    x38 = root1
    x39 = x10 * x38 + x12
    x40 = 1 / np.sqrt(x15 + (x11 + x38 * x9) ** 2)
    x41 = 0.62040323940139974 * x28 * x38 + x32
    x42 = 1 / np.sqrt(x35 + (x28 * x38 - x30) ** 2)
    x43 = x22 * x38
    x44 = x20 + 0.62040323940139974 * x43
    x45 = 1 / np.sqrt(x26 + (-x17 + x18 + x43) ** 2)
    return np.where(
        np.where(x3, np.greater_equal(eps, x2), np.greater_equal(eps, x6)),
        3.7224194364083982
        * x8
        * (2 * x13**2 * x14**2 * x16 + 2 * x24**2 * x25**2 * x27 + 2 * x33**2 * x34**2 * x36)
        + 3.4641016151377544 * x8,
        r * (2 * x22 * x44 * x45 + 2 * x28 * x41 * x42 + 2 * x39 * x40 * x9) ** 2,
    )


def _diagonal_shear_modulus__n6_phidefault(eps, s0, r):
    # diagonal_shear_modulus, fixed: n = 6, phi = default; 60 operations, 14 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _diagonal_shear_modulus__n6_phidefault_body(eps, s0, r)


def _diagonal_shear_modulus__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = 1 / (eps + 1)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x1 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x2 = 0.2686424829558855 * x1
    x3 = np.greater(s0, 3.7224194364083982)
    x5 = deficit0
    x6 = -0.537284965911771 * x1 * (x5 - 2) / (13.856406460551018 * r + 2 * x5**2 - 6 * x5 + 4)
    x7 = eps - np.where(x3, x2, x6)
    x8 = -6 * x0 * x7
    root1 = _convex_root__n6(x8, 0.94280904158206336 * np.sqrt(np.maximum(0, x8)))
    x9 = root1
    x10 = 0.31020161970069987 * x9
    # hi + lo = -0.53728496591177095978 (the rounding of hi added back)
    x11 = (x10 - 0.537284965911771) + 3.5507133598214609e-17
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    x12 = 1 / np.sqrt(((x9 - 1.7320508075688772) - 1.0035084221806903e-16) ** 2 + 1)
    # hi + lo = 0.53728496591177095978 (the rounding of hi added back)
    x13 = (x10 + 0.537284965911771) - 3.5507133598214609e-17
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    x14 = 1 / np.sqrt(((x9 + 1.7320508075688772) + 1.0035084221806903e-16) ** 2 + 1)
    return np.where(
        np.where(x3, np.greater_equal(eps, x2), np.greater_equal(eps, x6)),
        5.196152422706632 * r * x0 * x7,
        r * (2 * x11 * x12 + 2 * x13 * x14 + 1.2408064788027995 * x9 / np.sqrt(x9**2 + 1)) ** 2,
    )


def isotropic_stress(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Cauchy stress of the state, hydrostatic, in kappa_A A0 per current area.

    .. math::

        \sigma = a - 1 + \frac{p r \left(p - s_0\right)}{2 a}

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
        Emitted for n in [4, 5, 6].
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
    sigma = (a - 1) + r D s0*/2 on the rigid branch, a - 1 below eps* (positive: tension;
    the 2D pressure is -sigma).

    sigma = (1/A) dE/dF F^T of the state, per unit current area: the first derivative of the
    energy in the strain. The pre-stress the measured moduli differ from the energy Hessian
    by.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - n = 4: ``eq:vm:isotropic_stress:n4``
    - n = 4, phi omitted: ``eq:vm:isotropic_stress:n4_phidefault``
    - n = 5: ``eq:vm:isotropic_stress:n5``
    - n = 5, phi omitted: ``eq:vm:isotropic_stress:n5_phidefault``
    - n = 6: ``eq:vm:isotropic_stress:n6``
    - n = 6, phi omitted: ``eq:vm:isotropic_stress:n6_phidefault``

    Paper: section III (perimeter tension r (p - s0)).
    Derived in: derive.physics.moduli.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 4 and phi is None:
        return _rt.evaluate(_isotropic_stress__n4_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 5 and phi is None:
        return _rt.evaluate(_isotropic_stress__n5_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 6 and phi is None:
        return _rt.evaluate(_isotropic_stress__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(_isotropic_stress__n4, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 5:
        return _rt.evaluate(_isotropic_stress__n5, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 6:
        return _rt.evaluate(_isotropic_stress__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    raise ValueError(
        f"isotropic_stress: no closed form emitted for n = {n!r}; emitted: n=4; n=5; n=6"
    )


def _isotropic_stress__n4(eps, s0, r, phi):
    # isotropic_stress, fixed: n = 4; 31 operations, 9 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _isotropic_stress__n4_body(eps, s0, r, phi)


def _isotropic_stress__n4_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = eps + 1
    x1 = np.greater_equal(s0, 4)
    x3 = 2 * r
    x5 = s0 - 4
    x7 = x0 * np.where(x1, 1, root0)
    x8 = (x7 - 1) * (x7 + 1)
    x9 = (1 / 4) * s0 - 1
    x10 = deficit0
    x11 = -1 / 2 * x5 * (x10 - 2) / (16 * r + 2 * x10**2 - 6 * x10 + 4)
    return np.where(
        np.where(x1, np.greater_equal(eps, x9), np.greater_equal(eps, x11)),
        x8 + x3 * (4 * eps - 4 * np.where(x1, x9, x11)) / x0,
        x8,
    )


def _isotropic_stress__n4_phidefault(eps, s0, r):
    # isotropic_stress, fixed: n = 4, phi = default; 31 operations, 9 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _isotropic_stress__n4_phidefault_body(eps, s0, r)


def _isotropic_stress__n4_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = eps + 1
    x1 = np.greater_equal(s0, 4)
    x3 = 2 * r
    x5 = s0 - 4
    x7 = x0 * np.where(x1, 1, root0)
    x8 = (x7 - 1) * (x7 + 1)
    x9 = (1 / 4) * s0 - 1
    x10 = deficit0
    x11 = -1 / 2 * x5 * (x10 - 2) / (16 * r + 2 * x10**2 - 6 * x10 + 4)
    return np.where(
        np.where(x1, np.greater_equal(eps, x9), np.greater_equal(eps, x11)),
        x8 + x3 * (4 * eps - 4 * np.where(x1, x9, x11)) / x0,
        x8,
    )


def _isotropic_stress__n5(eps, s0, r, phi):
    # isotropic_stress, fixed: n = 5; 29 operations, 9 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _isotropic_stress__n5_body(eps, s0, r, phi)


def _isotropic_stress__n5_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.8119352775338693)
    x2 = 7.2654252800536092 * r
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x6 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x8 = x0 * np.where(x1, 1, root0)
    x9 = (x8 - 1) * (x8 + 1)
    x10 = 0.26233393990019416 * x6
    x11 = deficit0
    x12 = (
        -0.52466787980038831 * x6 * (x11 - 2) / (14.530850560107218 * r + 2 * x11**2 - 6 * x11 + 4)
    )
    return np.where(
        np.where(x1, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        x9 + x2 * (eps - np.where(x1, x10, x12)) / x0,
        x9,
    )


def _isotropic_stress__n5_phidefault(eps, s0, r):
    # isotropic_stress, fixed: n = 5, phi = default; 29 operations, 9 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _isotropic_stress__n5_phidefault_body(eps, s0, r)


def _isotropic_stress__n5_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.8119352775338693)
    x2 = 7.2654252800536092 * r
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x6 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x8 = x0 * np.where(x1, 1, root0)
    x9 = (x8 - 1) * (x8 + 1)
    x10 = 0.26233393990019416 * x6
    x11 = deficit0
    x12 = (
        -0.52466787980038831 * x6 * (x11 - 2) / (14.530850560107218 * r + 2 * x11**2 - 6 * x11 + 4)
    )
    return np.where(
        np.where(x1, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        x9 + x2 * (eps - np.where(x1, x10, x12)) / x0,
        x9,
    )


def _isotropic_stress__n6(eps, s0, r, phi):
    # isotropic_stress, fixed: n = 6; 29 operations, 9 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _isotropic_stress__n6_body(eps, s0, r, phi)


def _isotropic_stress__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.7224194364083982)
    x2 = 6.9282032302755088 * r
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x6 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x8 = x0 * np.where(x1, 1, root0)
    x9 = (x8 - 1) * (x8 + 1)
    x10 = 0.2686424829558855 * x6
    x11 = deficit0
    x12 = -0.537284965911771 * x6 * (x11 - 2) / (13.856406460551018 * r + 2 * x11**2 - 6 * x11 + 4)
    return np.where(
        np.where(x1, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        x9 + x2 * (eps - np.where(x1, x10, x12)) / x0,
        x9,
    )


def _isotropic_stress__n6_phidefault(eps, s0, r):
    # isotropic_stress, fixed: n = 6, phi = default; 29 operations, 9 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _isotropic_stress__n6_phidefault_body(eps, s0, r)


def _isotropic_stress__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.7224194364083982)
    x2 = 6.9282032302755088 * r
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x6 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x8 = x0 * np.where(x1, 1, root0)
    x9 = (x8 - 1) * (x8 + 1)
    x10 = 0.2686424829558855 * x6
    x11 = deficit0
    x12 = -0.537284965911771 * x6 * (x11 - 2) / (13.856406460551018 * r + 2 * x11**2 - 6 * x11 + 4)
    return np.where(
        np.where(x1, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        x9 + x2 * (eps - np.where(x1, x10, x12)) / x0,
        x9,
    )


def nonaffine_bulk_modulus(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Non-affine bulk modulus of the honeycomb, in kappa_A A0 per current area.

    .. math::

        B^{\mathrm{na}} = \frac{C^{\mathrm{na}}_{11}}{4} + \frac{C^{\mathrm{na}}_{12}}{2} +
        \frac{C^{\mathrm{na}}_{22}}{4}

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
        Emitted for n in [6].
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
    (C11 + C22 + 2 C12)/4 of its stress-response tensor with the sublattice shift relaxed.

    A stress-response modulus of the honeycomb tiling of the hexagon with its sublattice
    shift relaxed (the Schur complement of the internal mode), about the mean-field state:
    the regular cell on the rigid branch, the tilted one below eps*, where no tension is
    left and only the area terms remain (K = a, mu = 0). See derive/physics/moduli.py for
    the definitions. Above eps* dilation moves no vertex off its affine place: the affine
    bulk modulus (tensor_bulk_modulus); below, the area term's a.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - n = 6: ``eq:vm:nonaffine_bulk_modulus:n6``
    - n = 6, phi omitted: ``eq:vm:nonaffine_bulk_modulus:n6_phidefault``

    Paper: section II (non-affine responses, StaddonHernandez).
    Derived in: derive.physics.moduli.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 6 and phi is None:
        return _rt.evaluate(_nonaffine_bulk_modulus__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if phi is None:
        phi = 1.5707963267948966
    if n == 6:
        return _rt.evaluate(_nonaffine_bulk_modulus__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    raise ValueError(f"nonaffine_bulk_modulus: no closed form emitted for n = {n!r}; emitted: n=6")


def _nonaffine_bulk_modulus__n6(eps, s0, r, phi):
    # nonaffine_bulk_modulus, fixed: n = 6; 29 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _nonaffine_bulk_modulus__n6_body(eps, s0, r, phi)


def _nonaffine_bulk_modulus__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = 3.4641016151377544 * r
    x1 = eps + 1
    x2 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x6 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x8 = x1**2 * np.where(x2, 1, root0**2)
    x9 = 0.2686424829558855 * x6
    x10 = deficit0
    x11 = -0.537284965911771 * x6 * (x10 - 2) / (13.856406460551018 * r + 2 * x10**2 - 6 * x10 + 4)
    return np.where(
        np.where(x2, np.greater_equal(eps, x9), np.greater_equal(eps, x11)),
        x0 - x0 * (eps - np.where(x2, x9, x11)) / x1 + x8,
        x8,
    )


def _nonaffine_bulk_modulus__n6_phidefault(eps, s0, r):
    # nonaffine_bulk_modulus, fixed: n = 6, phi = default; 29 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _nonaffine_bulk_modulus__n6_phidefault_body(eps, s0, r)


def _nonaffine_bulk_modulus__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = 3.4641016151377544 * r
    x1 = eps + 1
    x2 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x6 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x8 = x1**2 * np.where(x2, 1, root0**2)
    x9 = 0.2686424829558855 * x6
    x10 = deficit0
    x11 = -0.537284965911771 * x6 * (x10 - 2) / (13.856406460551018 * r + 2 * x10**2 - 6 * x10 + 4)
    return np.where(
        np.where(x2, np.greater_equal(eps, x9), np.greater_equal(eps, x11)),
        x0 - x0 * (eps - np.where(x2, x9, x11)) / x1 + x8,
        x8,
    )


def nonaffine_poissons_ratio(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Non-affine Poisson's ratio of the honeycomb.

    .. math::

        \nu^{\mathrm{na}} = \frac{K^{\mathrm{na}} - \mu^{\mathrm{na}}}{K^{\mathrm{na}} +
        \mu^{\mathrm{na}}}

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
        Emitted for n in [6].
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
    (K - mu)/(K + mu) of the isotropic non-affine tensor, the sublattice shift relaxed.

    A stress-response modulus of the honeycomb tiling of the hexagon with its sublattice
    shift relaxed (the Schur complement of the internal mode), about the mean-field state:
    the regular cell on the rigid branch, the tilted one below eps*, where no tension is
    left and only the area terms remain (K = a, mu = 0). See derive/physics/moduli.py for
    the definitions. Below eps* the shear modulus is 0 and the bulk modulus a: Young's
    modulus is 0 and Poisson's ratio 1 there.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - n = 6: ``eq:vm:nonaffine_poissons_ratio:n6``
    - n = 6, phi omitted: ``eq:vm:nonaffine_poissons_ratio:n6_phidefault``

    Paper: section II (finite elasticity, non-affine).
    Derived in: derive.physics.moduli.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 6 and phi is None:
        return _rt.evaluate(_nonaffine_poissons_ratio__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if phi is None:
        phi = 1.5707963267948966
    if n == 6:
        return _rt.evaluate(_nonaffine_poissons_ratio__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    raise ValueError(
        f"nonaffine_poissons_ratio: no closed form emitted for n = {n!r}; emitted: n=6"
    )


def _nonaffine_poissons_ratio__n6(eps, s0, r, phi):
    # nonaffine_poissons_ratio, fixed: n = 6; 31 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _nonaffine_poissons_ratio__n6_body(eps, s0, r, phi)


def _nonaffine_poissons_ratio__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.7224194364083982)
    x2 = 6.9282032302755088 * r
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x6 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x8 = 3.4641016151377544 * r + x0**2 * np.where(x1, 1, root0**2)
    x9 = 0.2686424829558855 * x6
    x10 = deficit0
    x11 = -0.537284965911771 * x6 * (x10 - 2) / (13.856406460551018 * r + 2 * x10**2 - 6 * x10 + 4)
    return np.where(
        np.where(x1, np.greater_equal(eps, x9), np.greater_equal(eps, x11)),
        (x8 - x2 * (eps - np.where(x1, x9, x11)) / x0) / x8,
        1,
    )


def _nonaffine_poissons_ratio__n6_phidefault(eps, s0, r):
    # nonaffine_poissons_ratio, fixed: n = 6, phi = default; 31 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _nonaffine_poissons_ratio__n6_phidefault_body(eps, s0, r)


def _nonaffine_poissons_ratio__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.7224194364083982)
    x2 = 6.9282032302755088 * r
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x6 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x8 = 3.4641016151377544 * r + x0**2 * np.where(x1, 1, root0**2)
    x9 = 0.2686424829558855 * x6
    x10 = deficit0
    x11 = -0.537284965911771 * x6 * (x10 - 2) / (13.856406460551018 * r + 2 * x10**2 - 6 * x10 + 4)
    return np.where(
        np.where(x1, np.greater_equal(eps, x9), np.greater_equal(eps, x11)),
        (x8 - x2 * (eps - np.where(x1, x9, x11)) / x0) / x8,
        1,
    )


def nonaffine_shear_modulus(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Non-affine shear modulus of the honeycomb, in kappa_A A0 per current area.

    .. math::

        \mu^{\mathrm{na}} = \frac{C^{\mathrm{na}}_{11}}{4} - \frac{C^{\mathrm{na}}_{12}}{2}
        + \frac{C^{\mathrm{na}}_{22}}{4}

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
        Emitted for n in [6].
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
    (C11 + C22 - 2 C12)/4 of the stress-response tensor with the Hessian C - r D M, or of
    the area terms below eps* (isotropic: equal to C33); the sublattice shift relaxed.

    A stress-response modulus of the honeycomb tiling of the hexagon with its sublattice
    shift relaxed (the Schur complement of the internal mode), about the mean-field state:
    the regular cell on the rigid branch, the tilted one below eps*, where no tension is
    left and only the area terms remain (K = a, mu = 0). See derive/physics/moduli.py for
    the definitions. Above eps* the relaxed shift cancels the tension's second-order
    stiffness exactly (d^2P - M = 0) and the shear modulus is r D s0*/4, the tension's alone
    (D = s0* (eps - eps*)/(1 + eps)): positive under tension, 2/3 of the affine
    shear_modulus at rest in the incompatible regime, and 0 at and below eps*.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - n = 6: ``eq:vm:nonaffine_shear_modulus:n6``
    - n = 6, phi omitted: ``eq:vm:nonaffine_shear_modulus:n6_phidefault``

    Paper: section II (non-affine responses, StaddonHernandez).
    Derived in: derive.physics.moduli.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 6 and phi is None:
        return _rt.evaluate(_nonaffine_shear_modulus__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if phi is None:
        phi = 1.5707963267948966
    if n == 6:
        return _rt.evaluate(_nonaffine_shear_modulus__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    raise ValueError(f"nonaffine_shear_modulus: no closed form emitted for n = {n!r}; emitted: n=6")


def _nonaffine_shear_modulus__n6(eps, s0, r, phi):
    # nonaffine_shear_modulus, fixed: n = 6; 23 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _nonaffine_shear_modulus__n6_body(eps, s0, r, phi)


def _nonaffine_shear_modulus__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x0 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x1 = 0.2686424829558855 * x0
    x2 = np.greater(s0, 3.7224194364083982)
    x4 = deficit0
    x5 = -0.537284965911771 * x0 * (x4 - 2) / (13.856406460551018 * r + 2 * x4**2 - 6 * x4 + 4)
    return np.where(
        np.where(x2, np.greater_equal(eps, x1), np.greater_equal(eps, x5)),
        3.4641016151377544 * r * (eps - np.where(x2, x1, x5)) / (eps + 1),
        0,
    )


def _nonaffine_shear_modulus__n6_phidefault(eps, s0, r):
    # nonaffine_shear_modulus, fixed: n = 6, phi = default; 23 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _nonaffine_shear_modulus__n6_phidefault_body(eps, s0, r)


def _nonaffine_shear_modulus__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x0 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x1 = 0.2686424829558855 * x0
    x2 = np.greater(s0, 3.7224194364083982)
    x4 = deficit0
    x5 = -0.537284965911771 * x0 * (x4 - 2) / (13.856406460551018 * r + 2 * x4**2 - 6 * x4 + 4)
    return np.where(
        np.where(x2, np.greater_equal(eps, x1), np.greater_equal(eps, x5)),
        3.4641016151377544 * r * (eps - np.where(x2, x1, x5)) / (eps + 1),
        0,
    )


def nonaffine_youngs_modulus(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Non-affine Young's modulus of the honeycomb, in kappa_A A0 per current area.

    .. math::

        E_{\mathrm{Y}}^{\mathrm{na}} = \frac{4 K^{\mathrm{na}}
        \mu^{\mathrm{na}}}{K^{\mathrm{na}} + \mu^{\mathrm{na}}}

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
        Emitted for n in [6].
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
    4 K mu/(K + mu) of the isotropic non-affine tensor (K: nonaffine_bulk_modulus), the
    sublattice shift relaxed.

    A stress-response modulus of the honeycomb tiling of the hexagon with its sublattice
    shift relaxed (the Schur complement of the internal mode), about the mean-field state:
    the regular cell on the rigid branch, the tilted one below eps*, where no tension is
    left and only the area terms remain (K = a, mu = 0). See derive/physics/moduli.py for
    the definitions. Below eps* the shear modulus is 0 and the bulk modulus a: Young's
    modulus is 0 and Poisson's ratio 1 there.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - n = 6: ``eq:vm:nonaffine_youngs_modulus:n6``
    - n = 6, phi omitted: ``eq:vm:nonaffine_youngs_modulus:n6_phidefault``

    Paper: section II (non-affine responses yield softer Young's moduli).
    Derived in: derive.physics.moduli.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 6 and phi is None:
        return _rt.evaluate(_nonaffine_youngs_modulus__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if phi is None:
        phi = 1.5707963267948966
    if n == 6:
        return _rt.evaluate(_nonaffine_youngs_modulus__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    raise ValueError(
        f"nonaffine_youngs_modulus: no closed form emitted for n = {n!r}; emitted: n=6"
    )


def _nonaffine_youngs_modulus__n6(eps, s0, r, phi):
    # nonaffine_youngs_modulus, fixed: n = 6; 35 operations, 9 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _nonaffine_youngs_modulus__n6_body(eps, s0, r, phi)


def _nonaffine_youngs_modulus__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = 3.4641016151377544 * r
    x1 = eps + 1
    x2 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x6 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x8 = 0.2686424829558855 * x6
    x9 = deficit0
    x10 = 13.856406460551018 * r
    x11 = -0.537284965911771 * x6 * (x9 - 2) / (x10 + 2 * x9**2 - 6 * x9 + 4)
    x12 = (eps - np.where(x2, x8, x11)) / x1
    return np.where(
        np.where(x2, np.greater_equal(eps, x8), np.greater_equal(eps, x11)),
        x10
        * x12
        / (3.4641016151377544 * r * x12 / (-x0 * x12 + x0 + x1**2 * np.where(x2, 1, root0**2)) + 1),
        0,
    )


def _nonaffine_youngs_modulus__n6_phidefault(eps, s0, r):
    # nonaffine_youngs_modulus, fixed: n = 6, phi = default; 35 operations, 9 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _nonaffine_youngs_modulus__n6_phidefault_body(eps, s0, r)


def _nonaffine_youngs_modulus__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = 3.4641016151377544 * r
    x1 = eps + 1
    x2 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x6 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x8 = 0.2686424829558855 * x6
    x9 = deficit0
    x10 = 13.856406460551018 * r
    x11 = -0.537284965911771 * x6 * (x9 - 2) / (x10 + 2 * x9**2 - 6 * x9 + 4)
    x12 = (eps - np.where(x2, x8, x11)) / x1
    return np.where(
        np.where(x2, np.greater_equal(eps, x8), np.greater_equal(eps, x11)),
        x10
        * x12
        / (3.4641016151377544 * r * x12 / (-x0 * x12 + x0 + x1**2 * np.where(x2, 1, root0**2)) + 1),
        0,
    )


def poissons_ratio(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Poisson's ratio of uniaxial stress along x.

    .. math::

        \nu = \frac{C_{12} C_{33} - C_{13} C_{23}}{C_{22} C_{33} - C_{23}^{2}}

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
        Emitted for n in [4, 5, 6].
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
        Also where r is not > 0 (at r = 0 the cell has no shear stiffness: Young's modulus
        vanishes and Poisson's ratio has no value).
        Also where 1e100 - r is not > 0 (r must be at most 1e100: the compliance's minors,
        of order r^3, overflow beyond).
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    -S12/S11 with S = C^-1 the compliance of the stress-response tensor.

    A stress-response modulus (the Cauchy stress's response to an incremental strain of the
    pre-stressed state, as a mechanical test measures it), per unit current area. The cell
    follows the tissue (affine: the tilt stays at the state's theta*); the state is the
    ground-state cell under the isotropic pre-strain at its minimising tilt. See
    derive/physics/moduli.py for the definitions. For an isotropic tensor (K - mu)/(K + mu):
    negative where the shear modulus exceeds the bulk modulus (strongly dilated cells with a
    stiff perimeter). Below eps* the tilted cell's zero-cost shear makes it 1.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - n = 4: ``eq:vm:poissons_ratio:n4``
    - n = 4, phi omitted: ``eq:vm:poissons_ratio:n4_phidefault``
    - n = 5: ``eq:vm:poissons_ratio:n5``
    - n = 5, phi omitted: ``eq:vm:poissons_ratio:n5_phidefault``
    - n = 6: ``eq:vm:poissons_ratio:n6``
    - n = 6, phi omitted: ``eq:vm:poissons_ratio:n6_phidefault``

    Paper: section II (finite elasticity).
    Derived in: derive.physics.moduli.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    requires = (
        _rt.Check(
            lambda r: r,
            ("r",),
            0.0,
            "r",
            "at r = 0 the cell has no shear stiffness: Young's modulus vanishes and Poisson's ratio has no value",
        ),
        _rt.Check(
            lambda r: (
                10000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000
                - r
            ),
            ("r",),
            0.0,
            "1e100 - r",
            "r must be at most 1e100: the compliance's minors, of order r^3, overflow beyond",
        ),
    )
    if n == 4 and phi is None:
        return _rt.evaluate(
            _poissons_ratio__n4_phidefault, (eps, s0, r), (_EPS, _S0, _R), checks=requires
        )
    if n == 5 and phi is None:
        return _rt.evaluate(
            _poissons_ratio__n5_phidefault, (eps, s0, r), (_EPS, _S0, _R), checks=requires
        )
    if n == 6 and phi is None:
        return _rt.evaluate(
            _poissons_ratio__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R), checks=requires
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(
            _poissons_ratio__n4, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI), checks=requires
        )
    if n == 5:
        return _rt.evaluate(
            _poissons_ratio__n5, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI), checks=requires
        )
    if n == 6:
        return _rt.evaluate(
            _poissons_ratio__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI), checks=requires
        )
    raise ValueError(
        f"poissons_ratio: no closed form emitted for n = {n!r}; emitted: n=4; n=5; n=6"
    )


def _poissons_ratio__n4(eps, s0, r, phi):
    # poissons_ratio, fixed: n = 4; 111 operations, 37 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _poissons_ratio__n4_body(eps, s0, r, phi)


def _poissons_ratio__n4_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = np.sin(phi)
    x1 = np.cos(phi)
    x2 = x0 + x1
    x3 = x0 - x1
    x4 = -x3
    x5 = x0**2
    x6 = x1**2
    x7 = (x5 + x6) ** (-3 / 2)
    x8 = (1 / 2) * x0 * x1 * x7
    x9 = -x2
    x10 = (
        -1 / 2 * x0 * x1 * x2 * x4 * x7
        - 1 / 2 * x0 * x1 * x3 * x7 * x9
        + x2 * x3 * x8
        + x4 * x8 * x9
    )
    x11 = eps + 1
    x12 = 1 / (x11)
    x13 = (1 / 4) * s0 - 1
    x14 = np.greater_equal(s0, 4)
    x15 = s0 - 4
    x20 = deficit0
    x21 = 16 * r
    x22 = -1 / 2 * x15 * (x20 - 2) / (2 * x20**2 - 6 * x20 + x21 + 4)
    x23 = 4 * eps - 4 * np.where(x14, x13, x22)
    x24 = x12 * x23
    x25 = r * x24
    x26 = -x10 * x25
    x27 = r * x10 * x12 * x23 - x26
    x28 = x27**2
    x29 = 4 * x25
    x30 = x21 * x24
    x31 = x4**2
    x32 = (1 / 4) * x7
    x33 = x2**2 * x32
    x34 = x3**2
    x35 = x32 * x9**2
    x36 = x31 * x33 + x31 * x35 + x33 * x34 + x34 * x35
    x37 = x25 * x36 + x25
    x38 = x37 * (x29 + x30 * x5 * x6 * x7)
    x39 = x10 * x25 + x26
    x40 = r * (x30 * x36 + x30) + x37 * (4 * x11**2 * np.where(x14, 1, root0**2) - x29) - x39**2
    return np.where(
        np.where(x14, np.greater_equal(eps, x13), np.greater_equal(eps, x22)),
        (x28 - x38 + x40) / (2 * x27 * x39 - x28 + x38 + x40),
        1,
    )


def _poissons_ratio__n4_phidefault(eps, s0, r):
    # poissons_ratio, fixed: n = 4, phi = default; 45 operations, 13 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _poissons_ratio__n4_phidefault_body(eps, s0, r)


def _poissons_ratio__n4_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = r**2
    x1 = eps + 1
    x2 = x1**2
    x3 = (1 / 4) * s0 - 1
    x4 = np.greater_equal(s0, 4)
    x5 = s0 - 4
    x7 = 2 * r
    x10 = deficit0
    x11 = -1 / 2 * x5 * (x10 - 2) / (16 * r + 2 * x10**2 - 6 * x10 + 4)
    x12 = 4 * eps - 4 * np.where(x4, x3, x11)
    x13 = 8 * x0 * x12**2 / x2
    x14 = x12 / x1
    x15 = 32 * x0 * x14 + x14 * x7 * (-4 * r * x14 + 4 * x2 * np.where(x4, 1, root0**2))
    return np.where(
        np.where(x4, np.greater_equal(eps, x3), np.greater_equal(eps, x11)),
        (-x13 + x15) / (x13 + x15),
        1,
    )


def _poissons_ratio__n5(eps, s0, r, phi):
    # poissons_ratio, fixed: n = 5; 224 operations, 71 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _poissons_ratio__n5_body(eps, s0, r, phi)


def _poissons_ratio__n5_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = np.sin(phi)
    x1 = np.cos(phi)
    x2 = 0.76238705550677388 * x0
    x3 = 0.76238705550677388 * x1 - x2
    x4 = 0.76238705550677388 * x1 + x2
    x5 = x0**2
    x6 = x1**2
    x7 = (0.58123402240428867 * x5 + 0.58123402240428867 * x6) ** (-3 / 2)
    x8 = 0.95105651629515353 * x0
    x9 = 0.30901699437494745 * x1 - x8
    x10 = 0.30901699437494745 * x0
    x11 = 0.95105651629515353 * x1 + x10
    x12 = 0.76238705550677388 * x9
    x13 = 0.76238705550677388 * x11
    x14 = x12 - x13
    x15 = x12 + x13
    x16 = x9**2
    x17 = x11**2
    x18 = (0.58123402240428867 * x16 + 0.58123402240428867 * x17) ** (-3 / 2)
    x19 = 0.80901699437494745 * x0
    x20 = 0.58778525229247314 * x1 - x19
    x21 = 0.58778525229247314 * x0
    x22 = 0.80901699437494745 * x1 + x21
    x23 = 0.76238705550677388 * x20
    x24 = 0.76238705550677388 * x22
    x25 = -x23 - x24
    x26 = x23 - x24
    x27 = x20**2
    x28 = x22**2
    x29 = (0.58123402240428867 * x27 + 0.58123402240428867 * x28) ** (-3 / 2)
    x30 = 0.80901699437494745 * x1 - x21
    x31 = 0.58778525229247314 * x1 + x19
    x32 = 0.76238705550677388 * x30
    x33 = 0.76238705550677388 * x31
    x34 = -x32 - x33
    x35 = -x32 + x33
    x36 = x30**2
    x37 = x31**2
    x38 = (0.58123402240428867 * x36 + 0.58123402240428867 * x37) ** (-3 / 2)
    x39 = 0.95105651629515353 * x1 - x10
    x40 = 0.30901699437494745 * x1 + x8
    x41 = 0.76238705550677388 * x39
    x42 = 0.76238705550677388 * x40 - x41
    x43 = 0.76238705550677388 * x40 + x41
    x44 = x39**2
    x45 = x40**2
    x46 = (0.58123402240428867 * x44 + 0.58123402240428867 * x45) ** (-3 / 2)
    x47 = (
        0.29061701120214434 * x0 * x1 * x3 * x4 * x7
        + 0.29061701120214434 * x11 * x14 * x15 * x18 * x9
        - 0.29061701120214434 * x20 * x22 * x25 * x26 * x29
        + 0.29061701120214434 * x30 * x31 * x34 * x35 * x38
        - 0.29061701120214434 * x39 * x40 * x42 * x43 * x46
    )
    x48 = eps + 1
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x49 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x50 = 0.26233393990019416 * x49
    x51 = np.greater(s0, 3.8119352775338693)
    x56 = deficit0
    x57 = 14.530850560107218 * r
    x58 = -0.52466787980038831 * x49 * (x56 - 2) / (2 * x56**2 - 6 * x56 + x57 + 4)
    x59 = (eps - np.where(x51, x50, x58)) / x48
    x60 = r * x59
    x61 = 3.8119352775338693 * x60
    x62 = -x47 * x61
    x63 = x47 * x61
    x64 = x62 - x63
    x65 = x64**2
    x66 = 3.6327126400268046 * x60 + x61 * (
        (1 / 4) * x14**2 * x15**2 * x18
        + (1 / 4) * x25**2 * x26**2 * x29
        + (1 / 4) * x3**2 * x4**2 * x7
        + (1 / 4) * x34**2 * x35**2 * x38
        + (1 / 4) * x42**2 * x43**2 * x46
    )
    x67 = x57 * x59
    x68 = (
        0.33783298880026918 * x16 * x17 * x18
        + 0.33783298880026918 * x27 * x28 * x29
        + 0.33783298880026918 * x36 * x37 * x38
        + 0.33783298880026918 * x44 * x45 * x46
        + 0.33783298880026918 * x5 * x6 * x7
    )
    x69 = 7.6238705550677386 * x60
    x70 = -x68 * x69
    x71 = x68 * x69
    x72 = x66 * (x67 - x70 + x71)
    x73 = x62 + x63
    x74 = x57 * x66 + x66 * (4 * x48**2 * np.where(x51, 1, root0**2) - x67 + x70 + x71) - x73**2
    return np.where(
        np.where(x51, np.greater_equal(eps, x50), np.greater_equal(eps, x58)),
        (x65 - x72 + x74) / (2 * x64 * x73 - x65 + x72 + x74),
        1,
    )


def _poissons_ratio__n5_phidefault(eps, s0, r):
    # poissons_ratio, fixed: n = 5, phi = default; 42 operations, 13 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _poissons_ratio__n5_phidefault_body(eps, s0, r)


def _poissons_ratio__n5_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = eps + 1
    x1 = x0**2
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x2 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x3 = 0.26233393990019416 * x2
    x4 = np.greater(s0, 3.8119352775338693)
    x9 = deficit0
    x10 = 14.530850560107218 * r
    x11 = -0.52466787980038831 * x2 * (x9 - 2) / (x10 + 2 * x9**2 - 6 * x9 + 4)
    x12 = eps - np.where(x4, x3, x11)
    x13 = 118.76941012509464 * r**2 * x12**2 / x1
    x14 = x12 / x0
    x15 = r * x14
    x16 = 79.179606750063087 * r * x15 + 5.4490689600402069 * x15 * (
        4 * x1 * np.where(x4, 1, root0**2) - x10 * x14
    )
    return np.where(
        np.where(x4, np.greater_equal(eps, x3), np.greater_equal(eps, x11)),
        (-x13 + x16) / (x13 + x16),
        1,
    )


def _poissons_ratio__n6(eps, s0, r, phi):
    # poissons_ratio, fixed: n = 6; 196 operations, 62 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _poissons_ratio__n6_body(eps, s0, r, phi)


def _poissons_ratio__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = np.sin(phi)
    x1 = np.cos(phi)
    x2 = 0.62040323940139974 * x0
    x3 = 0.62040323940139974 * x1
    x4 = x2 + x3
    x5 = -x4
    x6 = x2 - x3
    x7 = x0**2
    x8 = x1**2
    x9 = (0.38490017945975052 * x7 + 0.38490017945975052 * x8) ** (-3 / 2)
    x10 = -x6
    x11 = 0.8660254037844386 * x0
    x12 = (1 / 2) * x1 - x11
    x13 = (1 / 2) * x0
    x14 = 0.8660254037844386 * x1 + x13
    x15 = 0.62040323940139974 * x12
    x16 = 0.62040323940139974 * x14
    x17 = x15 + x16
    x18 = -x17
    x19 = x15 - x16
    x20 = -x19
    x21 = x12**2
    x22 = x14**2
    x23 = (0.38490017945975052 * x21 + 0.38490017945975052 * x22) ** (-3 / 2)
    x24 = 0.8660254037844386 * x1 - x13
    x25 = (1 / 2) * x1 + x11
    x26 = 0.62040323940139974 * x24
    x27 = 0.62040323940139974 * x25
    x28 = x26 + x27
    x29 = -x28
    x30 = x26 - x27
    x31 = x24**2
    x32 = x25**2
    x33 = (0.38490017945975052 * x31 + 0.38490017945975052 * x32) ** (-3 / 2)
    x34 = -x30
    x35 = (
        0.19245008972987526 * x0 * x1 * x10 * x4 * x9
        + 0.19245008972987526 * x0 * x1 * x5 * x6 * x9
        + 0.19245008972987526 * x12 * x14 * x17 * x19 * x23
        + 0.19245008972987526 * x12 * x14 * x18 * x20 * x23
        - 0.19245008972987526 * x24 * x25 * x28 * x33 * x34
        - 0.19245008972987526 * x24 * x25 * x29 * x30 * x33
    )
    x36 = eps + 1
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x37 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x38 = 0.2686424829558855 * x37
    x39 = np.greater(s0, 3.7224194364083982)
    x44 = deficit0
    x45 = 13.856406460551018 * r
    x46 = -0.537284965911771 * x37 * (x44 - 2) / (2 * x44**2 - 6 * x44 + x45 + 4)
    x47 = (eps - np.where(x39, x38, x46)) / x36
    x48 = r * x47
    x49 = 3.7224194364083982 * x48
    x50 = -x35 * x49
    x51 = x35 * x49
    x52 = x50 - x51
    x53 = x52**2
    x54 = x45 * x47
    x55 = (8 / 27) * x21 * x22 * x23 + (8 / 27) * x31 * x32 * x33 + (8 / 27) * x7 * x8 * x9
    x56 = 7.4448388728167965 * x48
    x57 = -x55 * x56
    x58 = x55 * x56
    x59 = (1 / 4) * x9
    x60 = (1 / 4) * x23
    x61 = (1 / 4) * x33
    x62 = 3.4641016151377544 * x48 + x49 * (
        x10**2 * x4**2 * x59
        + x17**2 * x19**2 * x60
        + x18**2 * x20**2 * x60
        + x28**2 * x34**2 * x61
        + x29**2 * x30**2 * x61
        + x5**2 * x59 * x6**2
    )
    x63 = x62 * (x54 - x57 + x58)
    x64 = x50 + x51
    x65 = x45 * x62 + x62 * (4 * x36**2 * np.where(x39, 1, root0**2) - x54 + x57 + x58) - x64**2
    return np.where(
        np.where(x39, np.greater_equal(eps, x38), np.greater_equal(eps, x46)),
        (x53 - x63 + x65) / (2 * x52 * x64 - x53 + x63 + x65),
        1,
    )


def _poissons_ratio__n6_phidefault(eps, s0, r):
    # poissons_ratio, fixed: n = 6, phi = default; 43 operations, 14 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _poissons_ratio__n6_phidefault_body(eps, s0, r)


def _poissons_ratio__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = eps + 1
    x1 = 1 / (x0)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x2 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x3 = 0.2686424829558855 * x2
    x4 = np.greater(s0, 3.7224194364083982)
    x9 = deficit0
    x10 = 13.856406460551018 * r
    x11 = -0.537284965911771 * x2 * (x9 - 2) / (x10 + 2 * x9**2 - 6 * x9 + 4)
    x12 = eps - np.where(x4, x3, x11)
    x13 = x1 * x12
    x14 = r * x13
    x15 = 5.196152422706632 * x14
    x16 = 20.784609690826528 * r * x1 * x12 * x15
    x17 = 13.856406460551018 * r * x15 + 5.196152422706632 * x14 * (
        4 * x0**2 * np.where(x4, 1, root0**2) - x10 * x13
    )
    return np.where(
        np.where(x4, np.greater_equal(eps, x3), np.greater_equal(eps, x11)),
        (-x16 + x17) / (x16 + x17),
        1,
    )


def relaxed_bulk_modulus(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Bulk modulus with the tilt relaxed, in kappa_A A0 per current area.

    .. math::

        B_{\mathrm{rel}} = - \frac{\sigma}{2} + \frac{E_{\delta\delta} -
        \frac{E_{\delta\theta}^{2}}{E_{\theta\theta}}}{4 a}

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
        Emitted for n in [4, 5, 6].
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
    (E_dd - E_dt^2/E_tt)/(4 a) - sigma/2: the stress response to dilation as the tilt
    follows it.

    The Schur complement of the tilt in the energy Hessian, then the stress response: on the
    rigid branch the tilt does not couple to dilation (the affine bulk modulus); on the
    floppy branch only the area term is left, K = a. tests/physics/test_moduli.py checks 2 K
    + sigma = bulk_modulus on both branches.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - n = 4: ``eq:vm:relaxed_bulk_modulus:n4``
    - n = 4, phi omitted: ``eq:vm:relaxed_bulk_modulus:n4_phidefault``
    - n = 5: ``eq:vm:relaxed_bulk_modulus:n5``
    - n = 5, phi omitted: ``eq:vm:relaxed_bulk_modulus:n5_phidefault``
    - n = 6: ``eq:vm:relaxed_bulk_modulus:n6``
    - n = 6, phi omitted: ``eq:vm:relaxed_bulk_modulus:n6_phidefault``

    Paper: eq. (7) (the paper's K = 2 K + sigma; at rest K_paper = 2 K).
    Derived in: derive.physics.moduli.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 4 and phi is None:
        return _rt.evaluate(_relaxed_bulk_modulus__n4_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 5 and phi is None:
        return _rt.evaluate(_relaxed_bulk_modulus__n5_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 6 and phi is None:
        return _rt.evaluate(_relaxed_bulk_modulus__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(_relaxed_bulk_modulus__n4, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 5:
        return _rt.evaluate(_relaxed_bulk_modulus__n5, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 6:
        return _rt.evaluate(_relaxed_bulk_modulus__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    raise ValueError(
        f"relaxed_bulk_modulus: no closed form emitted for n = {n!r}; emitted: n=4; n=5; n=6"
    )


def _relaxed_bulk_modulus__n4(eps, s0, r, phi):
    # relaxed_bulk_modulus, fixed: n = 4; 33 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _relaxed_bulk_modulus__n4_body(eps, s0, r, phi)


def _relaxed_bulk_modulus__n4_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = eps + 1
    x1 = 4 * r
    x2 = np.greater_equal(s0, 4)
    x6 = s0 - 4
    x8 = np.where(x2, 1, root0**2)
    x9 = (1 / 4) * s0 - 1
    x10 = deficit0
    x11 = -1 / 2 * x6 * (x10 - 2) / (16 * r + 2 * x10**2 - 6 * x10 + 4)
    return np.where(
        np.where(x2, np.greater_equal(eps, x9), np.greater_equal(eps, x11)),
        (-eps * x1 + x0**3 * x8 + x0 * x1 + x1 * np.where(x2, x9, x11)) / x0,
        x0**2 * x8,
    )


def _relaxed_bulk_modulus__n4_phidefault(eps, s0, r):
    # relaxed_bulk_modulus, fixed: n = 4, phi = default; 33 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _relaxed_bulk_modulus__n4_phidefault_body(eps, s0, r)


def _relaxed_bulk_modulus__n4_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = eps + 1
    x1 = 4 * r
    x2 = np.greater_equal(s0, 4)
    x6 = s0 - 4
    x8 = np.where(x2, 1, root0**2)
    x9 = (1 / 4) * s0 - 1
    x10 = deficit0
    x11 = -1 / 2 * x6 * (x10 - 2) / (16 * r + 2 * x10**2 - 6 * x10 + 4)
    return np.where(
        np.where(x2, np.greater_equal(eps, x9), np.greater_equal(eps, x11)),
        (-eps * x1 + x0**3 * x8 + x0 * x1 + x1 * np.where(x2, x9, x11)) / x0,
        x0**2 * x8,
    )


def _relaxed_bulk_modulus__n5(eps, s0, r, phi):
    # relaxed_bulk_modulus, fixed: n = 5; 33 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _relaxed_bulk_modulus__n5_body(eps, s0, r, phi)


def _relaxed_bulk_modulus__n5_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = eps + 1
    x1 = 3.6327126400268046 * r
    x2 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x6 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x8 = np.where(x2, 1, root0**2)
    x9 = 0.26233393990019416 * x6
    x10 = deficit0
    x11 = (
        -0.52466787980038831 * x6 * (x10 - 2) / (14.530850560107218 * r + 2 * x10**2 - 6 * x10 + 4)
    )
    return np.where(
        np.where(x2, np.greater_equal(eps, x9), np.greater_equal(eps, x11)),
        (-eps * x1 + x0**3 * x8 + x0 * x1 + x1 * np.where(x2, x9, x11)) / x0,
        x0**2 * x8,
    )


def _relaxed_bulk_modulus__n5_phidefault(eps, s0, r):
    # relaxed_bulk_modulus, fixed: n = 5, phi = default; 38 operations, 7 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _relaxed_bulk_modulus__n5_phidefault_body(eps, s0, r)


def _relaxed_bulk_modulus__n5_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x5 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x7 = x0**2 * np.where(x1, 1, root0**2)
    x8 = 0.26233393990019416 * x5
    x9 = deficit0
    x10 = -0.52466787980038831 * x5 * (x9 - 2) / (14.530850560107218 * r + 2 * x9**2 - 6 * x9 + 4)
    return np.where(
        np.where(x1, np.greater_equal(eps, x8), np.greater_equal(eps, x10)),
        (
            -3.6327126400268046 * r * (eps - np.where(x1, x8, x10))
            + (1 / 2) * x0 * (1 - x7)
            + (1 / 20) * x0 * (72.654252800536085 * r + 30 * x7 - 10)
        )
        / x0,
        x7,
    )


def _relaxed_bulk_modulus__n6(eps, s0, r, phi):
    # relaxed_bulk_modulus, fixed: n = 6; 33 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _relaxed_bulk_modulus__n6_body(eps, s0, r, phi)


def _relaxed_bulk_modulus__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = eps + 1
    x1 = 3.4641016151377544 * r
    x2 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x6 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x8 = np.where(x2, 1, root0**2)
    x9 = 0.2686424829558855 * x6
    x10 = deficit0
    x11 = -0.537284965911771 * x6 * (x10 - 2) / (13.856406460551018 * r + 2 * x10**2 - 6 * x10 + 4)
    return np.where(
        np.where(x2, np.greater_equal(eps, x9), np.greater_equal(eps, x11)),
        (-eps * x1 + x0**3 * x8 + x0 * x1 + x1 * np.where(x2, x9, x11)) / x0,
        x0**2 * x8,
    )


def _relaxed_bulk_modulus__n6_phidefault(eps, s0, r):
    # relaxed_bulk_modulus, fixed: n = 6, phi = default; 33 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _relaxed_bulk_modulus__n6_phidefault_body(eps, s0, r)


def _relaxed_bulk_modulus__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = eps + 1
    x1 = 3.4641016151377544 * r
    x2 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x6 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x8 = np.where(x2, 1, root0**2)
    x9 = 0.2686424829558855 * x6
    x10 = deficit0
    x11 = -0.537284965911771 * x6 * (x10 - 2) / (13.856406460551018 * r + 2 * x10**2 - 6 * x10 + 4)
    return np.where(
        np.where(x2, np.greater_equal(eps, x9), np.greater_equal(eps, x11)),
        (-eps * x1 + x0**3 * x8 + x0 * x1 + x1 * np.where(x2, x9, x11)) / x0,
        x0**2 * x8,
    )


def relaxed_shear_modulus(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Tilt-relaxed pure-shear modulus along the axes, in kappa_A A0 per current area.

    .. math::

        \mu_{\mathrm{rel}} = \frac{C^{\mathrm{rel}}_{11}}{4} -
        \frac{C^{\mathrm{rel}}_{12}}{2} + \frac{C^{\mathrm{rel}}_{22}}{4}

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
        Emitted for n in [4, 5, 6].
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
    (C11 + C22 - 2 C12)/4 of the stress-response tensor with the tilt's Schur complement
    taken.

    The tilt re-minimises at each increment, as it does in the paper's bulk modulus. Below
    eps* it keeps p = s0 under every increment and no shear costs anything (0); above, it
    couples only to the shear along its own axis, so the pure shear along the axes keeps its
    affine modulus for n != 4. The shear along the tilt's axis (the diagonal pure shear, and
    the simple shear, which is a change of the tilt itself) relaxes to 0 on both branches.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - n = 4: ``eq:vm:relaxed_shear_modulus:n4``
    - n = 4, phi omitted: ``eq:vm:relaxed_shear_modulus:n4_phidefault``
    - n = 5: ``eq:vm:relaxed_shear_modulus:n5``
    - n = 5, phi omitted: ``eq:vm:relaxed_shear_modulus:n5_phidefault``
    - n = 6: ``eq:vm:relaxed_shear_modulus:n6``
    - n = 6, phi omitted: ``eq:vm:relaxed_shear_modulus:n6_phidefault``

    Paper: abstract (shear modulus under finite strain).
    Derived in: derive.physics.moduli.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 4 and phi is None:
        return _rt.evaluate(_relaxed_shear_modulus__n4_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 5 and phi is None:
        return _rt.evaluate(_relaxed_shear_modulus__n5_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 6 and phi is None:
        return _rt.evaluate(_relaxed_shear_modulus__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(_relaxed_shear_modulus__n4, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 5:
        return _rt.evaluate(_relaxed_shear_modulus__n5, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 6:
        return _rt.evaluate(_relaxed_shear_modulus__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    raise ValueError(
        f"relaxed_shear_modulus: no closed form emitted for n = {n!r}; emitted: n=4; n=5; n=6"
    )


def _relaxed_shear_modulus__n4(eps, s0, r, phi):
    # relaxed_shear_modulus, fixed: n = 4; 48 operations, 11 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _relaxed_shear_modulus__n4_body(eps, s0, r, phi)


def _relaxed_shear_modulus__n4_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = (1 / 4) * s0 - 1
    x1 = np.greater_equal(s0, 4)
    x2 = s0 - 4
    x4 = deficit0
    x5 = -1 / 2 * x2 * (x4 - 2) / (16 * r + 2 * x4**2 - 6 * x4 + 4)
    x6 = np.where(x1, x0, x5)
    x7 = r / (eps + 1)
    x8 = x7 * (4 * eps - 4 * x6)
    x9 = 4 * phi
    x10 = np.sin(phi) ** 2
    x11 = np.cos(phi) ** 2
    return np.where(
        np.where(x1, np.greater_equal(eps, x0), np.greater_equal(eps, x5)),
        4 * x10 * x11 * x8 / (np.sqrt(x10 + x11) * (x10 + x11))
        - x7 * (eps - x6) * np.sin(x9) ** 2 / ((1 / 2) * np.cos(x9) + 3 / 2)
        + x8,
        0,
    )


def _relaxed_shear_modulus__n4_phidefault(eps, s0, r):
    # relaxed_shear_modulus, fixed: n = 4, phi = default; 24 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _relaxed_shear_modulus__n4_phidefault_body(eps, s0, r)


def _relaxed_shear_modulus__n4_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = (1 / 4) * s0 - 1
    x1 = np.greater_equal(s0, 4)
    x2 = s0 - 4
    x4 = deficit0
    x5 = -1 / 2 * x2 * (x4 - 2) / (16 * r + 2 * x4**2 - 6 * x4 + 4)
    return np.where(
        np.where(x1, np.greater_equal(eps, x0), np.greater_equal(eps, x5)),
        r * (4 * eps - 4 * np.where(x1, x0, x5)) / (eps + 1),
        0,
    )


def _relaxed_shear_modulus__n5(eps, s0, r, phi):
    # relaxed_shear_modulus, fixed: n = 5; 104 operations, 25 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _relaxed_shear_modulus__n5_body(eps, s0, r, phi)


def _relaxed_shear_modulus__n5_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x0 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x1 = 0.26233393990019416 * x0
    x2 = np.greater(s0, 3.8119352775338693)
    x3 = 1.9059676387669346 * r
    x4 = deficit0
    x5 = -0.52466787980038831 * x0 * (x4 - 2) / (14.530850560107218 * r + 2 * x4**2 - 6 * x4 + 4)
    x6 = (eps - np.where(x2, x1, x5)) / (eps + 1)
    x7 = np.sin(phi)
    x8 = x7**2
    x9 = np.cos(phi)
    x10 = x9**2
    x11 = 0.95105651629515353 * x7
    x12 = (-x11 + 0.30901699437494745 * x9) ** 2
    x13 = 0.30901699437494745 * x7
    x14 = (x13 + 0.95105651629515353 * x9) ** 2
    x15 = 0.80901699437494745 * x7
    x16 = (-x15 + 0.58778525229247314 * x9) ** 2
    x17 = 0.58778525229247314 * x7
    x18 = (x17 + 0.80901699437494745 * x9) ** 2
    x19 = (-x17 + 0.80901699437494745 * x9) ** 2
    x20 = (x15 + 0.58778525229247314 * x9) ** 2
    x21 = (-x13 + 0.95105651629515353 * x9) ** 2
    x22 = (x11 + 0.30901699437494745 * x9) ** 2
    x23 = (
        0.33783298880026918
        * x10
        * x8
        / (
            np.sqrt(0.58123402240428867 * x10 + 0.58123402240428867 * x8)
            * (0.58123402240428867 * x10 + 0.58123402240428867 * x8)
        )
        + 0.33783298880026918
        * x12
        * x14
        / (
            np.sqrt(0.58123402240428867 * x12 + 0.58123402240428867 * x14)
            * (0.58123402240428867 * x12 + 0.58123402240428867 * x14)
        )
        + 0.33783298880026918
        * x16
        * x18
        / (
            np.sqrt(0.58123402240428867 * x16 + 0.58123402240428867 * x18)
            * (0.58123402240428867 * x16 + 0.58123402240428867 * x18)
        )
        + 0.33783298880026918
        * x19
        * x20
        / (
            np.sqrt(0.58123402240428867 * x19 + 0.58123402240428867 * x20)
            * (0.58123402240428867 * x19 + 0.58123402240428867 * x20)
        )
        + 0.33783298880026918
        * x21
        * x22
        / (
            np.sqrt(0.58123402240428867 * x21 + 0.58123402240428867 * x22)
            * (0.58123402240428867 * x21 + 0.58123402240428867 * x22)
        )
    )
    x24 = x3 * x6
    return np.where(
        np.where(x2, np.greater_equal(eps, x1), np.greater_equal(eps, x5)),
        3.6327126400268046 * r * x6 + 2 * x23 * x24,
        0,
    )


def _relaxed_shear_modulus__n5_phidefault(eps, s0, r):
    # relaxed_shear_modulus, fixed: n = 5, phi = default; 23 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _relaxed_shear_modulus__n5_phidefault_body(eps, s0, r)


def _relaxed_shear_modulus__n5_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x0 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x1 = 0.26233393990019416 * x0
    x2 = np.greater(s0, 3.8119352775338693)
    x4 = deficit0
    x5 = -0.52466787980038831 * x0 * (x4 - 2) / (14.530850560107218 * r + 2 * x4**2 - 6 * x4 + 4)
    return np.where(
        np.where(x2, np.greater_equal(eps, x1), np.greater_equal(eps, x5)),
        5.4490689600402069 * r * (eps - np.where(x2, x1, x5)) / (eps + 1),
        0,
    )


def _relaxed_shear_modulus__n6(eps, s0, r, phi):
    # relaxed_shear_modulus, fixed: n = 6; 75 operations, 19 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _relaxed_shear_modulus__n6_body(eps, s0, r, phi)


def _relaxed_shear_modulus__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x0 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x1 = 0.2686424829558855 * x0
    x2 = np.greater(s0, 3.7224194364083982)
    x3 = 1.8612097182041991 * r
    x4 = deficit0
    x5 = -0.537284965911771 * x0 * (x4 - 2) / (13.856406460551018 * r + 2 * x4**2 - 6 * x4 + 4)
    x6 = (eps - np.where(x2, x1, x5)) / (eps + 1)
    x7 = np.sin(phi)
    x8 = x7**2
    x9 = np.cos(phi)
    x10 = x9**2
    x11 = 0.8660254037844386 * x7
    x12 = (-x11 + (1 / 2) * x9) ** 2
    x13 = (1 / 2) * x7
    x14 = (x13 + 0.8660254037844386 * x9) ** 2
    x15 = (-x13 + 0.8660254037844386 * x9) ** 2
    x16 = (x11 + (1 / 2) * x9) ** 2
    x17 = (
        (8 / 27)
        * x10
        * x8
        / (
            np.sqrt(0.38490017945975052 * x10 + 0.38490017945975052 * x8)
            * (0.38490017945975052 * x10 + 0.38490017945975052 * x8)
        )
        + (8 / 27)
        * x12
        * x14
        / (
            np.sqrt(0.38490017945975052 * x12 + 0.38490017945975052 * x14)
            * (0.38490017945975052 * x12 + 0.38490017945975052 * x14)
        )
        + (8 / 27)
        * x15
        * x16
        / (
            np.sqrt(0.38490017945975052 * x15 + 0.38490017945975052 * x16)
            * (0.38490017945975052 * x15 + 0.38490017945975052 * x16)
        )
    )
    x18 = x3 * x6
    return np.where(
        np.where(x2, np.greater_equal(eps, x1), np.greater_equal(eps, x5)),
        3.4641016151377544 * r * x6 + 2 * x17 * x18,
        0,
    )


def _relaxed_shear_modulus__n6_phidefault(eps, s0, r):
    # relaxed_shear_modulus, fixed: n = 6, phi = default; 23 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _relaxed_shear_modulus__n6_phidefault_body(eps, s0, r)


def _relaxed_shear_modulus__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x0 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x1 = 0.2686424829558855 * x0
    x2 = np.greater(s0, 3.7224194364083982)
    x4 = deficit0
    x5 = -0.537284965911771 * x0 * (x4 - 2) / (13.856406460551018 * r + 2 * x4**2 - 6 * x4 + 4)
    return np.where(
        np.where(x2, np.greater_equal(eps, x1), np.greater_equal(eps, x5)),
        5.196152422706632 * r * (eps - np.where(x2, x1, x5)) / (eps + 1),
        0,
    )


def shear_modulus(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Pure-shear modulus along the axes, tilt held, in kappa_A A0 per current area.

    .. math::

        \mu = \frac{C_{11}}{4} - \frac{C_{12}}{2} + \frac{C_{22}}{4}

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
        Emitted for n in [4, 5, 6].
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
    (C11 + C22 - 2 C12)/4 of the stress-response tensor (= d^2E/dg^2/(4A) of F = diag(e^g,
    e^-g)).

    A stress-response modulus (the Cauchy stress's response to an incremental strain of the
    pre-stressed state, as a mechanical test measures it), per unit current area. The cell
    follows the tissue (affine: the tilt stays at the state's theta*); the state is the
    ground-state cell under the isotropic pre-strain at its minimising tilt. See
    derive/physics/moduli.py for the definitions.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - n = 4: ``eq:vm:shear_modulus:n4``
    - n = 4, phi omitted: ``eq:vm:shear_modulus:n4_phidefault``
    - n = 5: ``eq:vm:shear_modulus:n5``
    - n = 5, phi omitted: ``eq:vm:shear_modulus:n5_phidefault``
    - n = 6: ``eq:vm:shear_modulus:n6``
    - n = 6, phi omitted: ``eq:vm:shear_modulus:n6_phidefault``

    Paper: abstract (shear modulus under finite strain).
    Derived in: derive.physics.moduli.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 4 and phi is None:
        return _rt.evaluate(_shear_modulus__n4_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 5 and phi is None:
        return _rt.evaluate(_shear_modulus__n5_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 6 and phi is None:
        return _rt.evaluate(_shear_modulus__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(_shear_modulus__n4, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 5:
        return _rt.evaluate(_shear_modulus__n5, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 6:
        return _rt.evaluate(_shear_modulus__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    raise ValueError(f"shear_modulus: no closed form emitted for n = {n!r}; emitted: n=4; n=5; n=6")


def _shear_modulus__n4(eps, s0, r, phi):
    # shear_modulus, fixed: n = 4; 87 operations, 23 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _shear_modulus__n4_body(eps, s0, r, phi)


def _shear_modulus__n4_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = 1 / (eps + 1)
    x1 = (1 / 4) * s0 - 1
    x2 = np.greater_equal(s0, 4)
    x3 = s0 - 4
    x5 = deficit0
    x6 = -1 / 2 * x3 * (x5 - 2) / (16 * r + 2 * x5**2 - 6 * x5 + 4)
    x7 = np.where(x2, x1, x6)
    x8 = r * x0 * (4 * eps - 4 * x7)
    x9 = np.cos(phi)
    x10 = x9**2
    x11 = np.sin(phi)
    x12 = x11**2
    x13 = 4 * x0 * (-eps + x7)
    root1 = _convex_root__n4_phi(x13, np.sqrt(np.maximum(0, x13)) / np.sqrt(x11**4 + x9**4), phi)
    x14 = root1
    x15 = x11 * x14 + x9
    x16 = x15**2
    x17 = 1 / np.sqrt(x12 + x16)
    x18 = x11 - x14 * x9
    x19 = x18**2
    x20 = 1 / np.sqrt(x10 + x19)
    x21 = 2 * x10 * x20 + 2 * x12 * x17
    x22 = (1 / 4) * r
    x23 = x15**2 * x17 + x16 * x17 + x18**2 * x20 + x19 * x20
    return np.where(
        np.where(x2, np.greater_equal(eps, x1), np.greater_equal(eps, x6)),
        4 * x10 * x12 * x8 / (np.sqrt(x10 + x12) * (x10 + x12)) + x8,
        -1 / 2 * r * x21 * x23 + x21**2 * x22 + x22 * x23**2,
    )


def _shear_modulus__n4_phidefault(eps, s0, r):
    # shear_modulus, fixed: n = 4, phi = default; 47 operations, 12 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _shear_modulus__n4_phidefault_body(eps, s0, r)


def _shear_modulus__n4_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = 1 / (eps + 1)
    x1 = (1 / 4) * s0 - 1
    x2 = np.greater_equal(s0, 4)
    x3 = s0 - 4
    x5 = deficit0
    x6 = -1 / 2 * x3 * (x5 - 2) / (16 * r + 2 * x5**2 - 6 * x5 + 4)
    x7 = np.where(x2, x1, x6)
    x8 = 4 * x0 * (-eps + x7)
    root1 = _convex_root__n4(x8, np.sqrt(np.maximum(0, x8)))
    x9 = root1**2
    x10 = x9 + 1
    x11 = 1 / np.sqrt(x10)
    x12 = 2 * x11 * x9 + 2
    return np.where(
        np.where(x2, np.greater_equal(eps, x1), np.greater_equal(eps, x6)),
        r * x0 * (4 * eps - 4 * x7),
        -r * x11 * x12 + (1 / 4) * r * x12**2 + r / x10,
    )


def _shear_modulus__n5(eps, s0, r, phi):
    # shear_modulus, fixed: n = 5; 224 operations, 50 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _shear_modulus__n5_body(eps, s0, r, phi)


def _shear_modulus__n5_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = 1 / (eps + 1)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x1 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x2 = 0.26233393990019416 * x1
    x3 = np.greater(s0, 3.8119352775338693)
    x4 = 1.9059676387669346 * r
    x5 = deficit0
    x6 = -0.52466787980038831 * x1 * (x5 - 2) / (14.530850560107218 * r + 2 * x5**2 - 6 * x5 + 4)
    x7 = eps - np.where(x3, x2, x6)
    x8 = x0 * x7
    x9 = np.sin(phi)
    x10 = x9**2
    x11 = np.cos(phi)
    x12 = x11**2
    x13 = 0.95105651629515353 * x9
    x14 = 0.30901699437494745 * x11
    x15 = -x13 + x14
    x16 = x15**2
    x17 = 0.30901699437494745 * x9
    x18 = 0.95105651629515353 * x11 + x17
    x19 = x18**2
    x20 = 0.80901699437494745 * x9
    x21 = 0.58778525229247314 * x11 - x20
    x22 = x21**2
    x23 = 0.58778525229247314 * x9
    x24 = 0.80901699437494745 * x11
    x25 = x23 + x24
    x26 = x25**2
    x27 = -x23 + x24
    x28 = x27**2
    x29 = 0.58778525229247314 * x11 + x20
    x30 = x29**2
    x31 = 0.95105651629515353 * x11 - x17
    x32 = x31**2
    x33 = x13 + x14
    x34 = x33**2
    x35 = (
        0.33783298880026918
        * x10
        * x12
        / (
            np.sqrt(0.58123402240428867 * x10 + 0.58123402240428867 * x12)
            * (0.58123402240428867 * x10 + 0.58123402240428867 * x12)
        )
        + 0.33783298880026918
        * x16
        * x19
        / (
            np.sqrt(0.58123402240428867 * x16 + 0.58123402240428867 * x19)
            * (0.58123402240428867 * x16 + 0.58123402240428867 * x19)
        )
        + 0.33783298880026918
        * x22
        * x26
        / (
            np.sqrt(0.58123402240428867 * x22 + 0.58123402240428867 * x26)
            * (0.58123402240428867 * x22 + 0.58123402240428867 * x26)
        )
        + 0.33783298880026918
        * x28
        * x30
        / (
            np.sqrt(0.58123402240428867 * x28 + 0.58123402240428867 * x30)
            * (0.58123402240428867 * x28 + 0.58123402240428867 * x30)
        )
        + 0.33783298880026918
        * x32
        * x34
        / (
            np.sqrt(0.58123402240428867 * x32 + 0.58123402240428867 * x34)
            * (0.58123402240428867 * x32 + 0.58123402240428867 * x34)
        )
    )
    x36 = x4 * x8
    x37 = -5 * x0 * x7
    root1 = _convex_root__n5_phi(
        x37,
        np.sqrt(np.maximum(0, x37))
        / np.sqrt(
            (1 / 2) * x18**4
            + (1 / 2) * x21**4
            + (1 / 2) * x29**4
            + (1 / 2) * x31**4
            + (1 / 2) * x9**4
        ),
        phi,
    )
    x38 = root1
    x39 = x38 * x9
    x40 = 1 / np.sqrt(x10 + (x11 + x39) ** 2)
    x41 = 1 / np.sqrt(x22 + (x21 * x38 - x25) ** 2)
    x42 = 1 / np.sqrt(x32 + (x31 * x38 - x33) ** 2)
    x43 = x18 * x38
    x44 = 1 / np.sqrt(x19 + (-x13 + x14 + x43) ** 2)
    x45 = x29 * x38
    x46 = 1 / np.sqrt(x30 + (-x23 + x24 + x45) ** 2)
    x47 = (
        0.76238705550677388 * x10 * x40
        + 0.76238705550677388 * x19 * x44
        + 0.76238705550677388 * x22 * x41
        + 0.76238705550677388 * x30 * x46
        + 0.76238705550677388 * x32 * x42
    )
    x48 = (1 / 4) * r
    x49 = (
        1.3116696995009707 * x40 * (0.76238705550677388 * x11 + 0.76238705550677388 * x39) ** 2
        + 1.3116696995009707
        * x41
        * (0.76238705550677388 * x21 * x38 - 0.76238705550677388 * x25) ** 2
        + 1.3116696995009707
        * x42
        * (-0.76238705550677388 * x31 * x38 + 0.76238705550677388 * x33) ** 2
        + 1.3116696995009707 * x44 * (0.76238705550677388 * x15 + 0.76238705550677388 * x43) ** 2
        + 1.3116696995009707 * x46 * (-0.76238705550677388 * x27 - 0.76238705550677388 * x45) ** 2
    )
    return np.where(
        np.where(x3, np.greater_equal(eps, x2), np.greater_equal(eps, x6)),
        3.6327126400268046 * r * x8 + 2 * x35 * x36,
        -1 / 2 * r * x47 * x49 + x47**2 * x48 + x48 * x49**2,
    )


def _shear_modulus__n5_phidefault(eps, s0, r):
    # shear_modulus, fixed: n = 5, phi = default; 102 operations, 20 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _shear_modulus__n5_phidefault_body(eps, s0, r)


def _shear_modulus__n5_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = 1 / (eps + 1)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x1 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x2 = 0.26233393990019416 * x1
    x3 = np.greater(s0, 3.8119352775338693)
    x5 = deficit0
    x6 = -0.52466787980038831 * x1 * (x5 - 2) / (14.530850560107218 * r + 2 * x5**2 - 6 * x5 + 4)
    x7 = eps - np.where(x3, x2, x6)
    x8 = -5 * x0 * x7
    root1 = _convex_root__n5(x8, 1.0327955589886446 * np.sqrt(np.maximum(0, x8)))
    x9 = root1
    x10 = x9**2
    x11 = 0.76238705550677388 / np.sqrt(x10 + 1)
    # hi + lo = -3.0776835371752534026 (the rounding of hi added back)
    x12 = 1 / np.sqrt(((x9 - 3.0776835371752536) + 1.5604510480123677e-16) ** 2 + 1)
    # hi + lo = -0.72654252800536088590 (the rounding of hi added back)
    x13 = 1 / np.sqrt(((x9 - 0.7265425280053609) + 1.3283798985961028e-17) ** 2 + 1)
    # hi + lo = 0.72654252800536088590 (the rounding of hi added back)
    x14 = 1 / np.sqrt(((x9 + 0.7265425280053609) - 1.3283798985961028e-17) ** 2 + 1)
    # hi + lo = 3.0776835371752534026 (the rounding of hi added back)
    x15 = 1 / np.sqrt(((x9 + 3.0776835371752536) - 1.5604510480123677e-16) ** 2 + 1)
    x16 = (
        x11
        + 0.23559055644306948 * x12
        + 0.61678408419645636 * x13
        + 0.61678408419645636 * x14
        + 0.23559055644306948 * x15
    )
    x17 = (1 / 4) * r
    x18 = 0.61678408419645636 * x9
    x19 = 0.23559055644306948 * x9
    # hi + lo = -0.72507317707879223825 (the rounding of hi added back)
    # hi + lo = 0.44811986776556479729 (the rounding of hi added back)
    # hi + lo = -0.44811986776556479729 (the rounding of hi added back)
    # hi + lo = 0.72507317707879223825 (the rounding of hi added back)
    x20 = (
        x10 * x11
        + 4.2446523116118637 * x12 * ((x19 - 0.72507317707879226) + 2.5401656102459546e-17) ** 2
        + 1.6213129126099219 * x13 * ((-x18 + 0.44811986776556478) + 1.4000142741478882e-17) ** 2
        + 1.6213129126099219 * x14 * ((-x18 - 0.44811986776556478) - 1.4000142741478882e-17) ** 2
        + 4.2446523116118637 * x15 * ((x19 + 0.72507317707879226) - 2.5401656102459546e-17) ** 2
    )
    return np.where(
        np.where(x3, np.greater_equal(eps, x2), np.greater_equal(eps, x6)),
        5.4490689600402069 * r * x0 * x7,
        -1 / 2 * r * x16 * x20 + x16**2 * x17 + x17 * x20**2,
    )


def _shear_modulus__n6(eps, s0, r, phi):
    # shear_modulus, fixed: n = 6; 153 operations, 42 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _shear_modulus__n6_body(eps, s0, r, phi)


def _shear_modulus__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = 1 / (eps + 1)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x1 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x2 = 0.2686424829558855 * x1
    x3 = np.greater(s0, 3.7224194364083982)
    x4 = 1.8612097182041991 * r
    x5 = deficit0
    x6 = -0.537284965911771 * x1 * (x5 - 2) / (13.856406460551018 * r + 2 * x5**2 - 6 * x5 + 4)
    x7 = eps - np.where(x3, x2, x6)
    x8 = x0 * x7
    x9 = np.sin(phi)
    x10 = x9**2
    x11 = np.cos(phi)
    x12 = x11**2
    x13 = 0.8660254037844386 * x9
    x14 = (1 / 2) * x11
    x15 = -x13 + x14
    x16 = x15**2
    x17 = (1 / 2) * x9
    x18 = 0.8660254037844386 * x11 + x17
    x19 = x18**2
    x20 = 0.8660254037844386 * x11 - x17
    x21 = x20**2
    x22 = x13 + x14
    x23 = x22**2
    x24 = (
        (8 / 27)
        * x10
        * x12
        / (
            np.sqrt(0.38490017945975052 * x10 + 0.38490017945975052 * x12)
            * (0.38490017945975052 * x10 + 0.38490017945975052 * x12)
        )
        + (8 / 27)
        * x16
        * x19
        / (
            np.sqrt(0.38490017945975052 * x16 + 0.38490017945975052 * x19)
            * (0.38490017945975052 * x16 + 0.38490017945975052 * x19)
        )
        + (8 / 27)
        * x21
        * x23
        / (
            np.sqrt(0.38490017945975052 * x21 + 0.38490017945975052 * x23)
            * (0.38490017945975052 * x21 + 0.38490017945975052 * x23)
        )
    )
    x25 = x4 * x8
    x26 = -6 * x0 * x7
    root1 = _convex_root__n6_phi(
        x26, np.sqrt(np.maximum(0, x26)) / np.sqrt(x18**4 + x20**4 + x9**4), phi
    )
    x27 = root1
    x28 = x27 * x9
    x29 = 1 / np.sqrt(x10 + (x11 + x28) ** 2)
    x30 = 1 / np.sqrt(x21 + (x20 * x27 - x22) ** 2)
    x31 = x18 * x27
    x32 = 1 / np.sqrt(x19 + (-x13 + x14 + x31) ** 2)
    x33 = (
        1.2408064788027995 * x10 * x29
        + 1.2408064788027995 * x19 * x32
        + 1.2408064788027995 * x21 * x30
    )
    x34 = (1 / 4) * r
    x35 = 0.62040323940139974 * x11 + 0.62040323940139974 * x28
    x36 = 1.6118548977353129 * x29
    x37 = 0.62040323940139974 * x20 * x27 - 0.62040323940139974 * x22
    x38 = 1.6118548977353129 * x30
    x39 = 0.62040323940139974 * x15 + 0.62040323940139974 * x31
    x40 = 1.6118548977353129 * x32
    x41 = 2 * x35**2 * x36 + 2 * x37**2 * x38 + 2 * x39**2 * x40
    return np.where(
        np.where(x3, np.greater_equal(eps, x2), np.greater_equal(eps, x6)),
        3.4641016151377544 * r * x8 + 2 * x24 * x25,
        -1 / 2 * r * x33 * x41 + x33**2 * x34 + x34 * x41**2,
    )


def _shear_modulus__n6_phidefault(eps, s0, r):
    # shear_modulus, fixed: n = 6, phi = default; 76 operations, 21 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _shear_modulus__n6_phidefault_body(eps, s0, r)


def _shear_modulus__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = 1 / (eps + 1)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x1 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x2 = 0.2686424829558855 * x1
    x3 = np.greater(s0, 3.7224194364083982)
    x5 = deficit0
    x6 = -0.537284965911771 * x1 * (x5 - 2) / (13.856406460551018 * r + 2 * x5**2 - 6 * x5 + 4)
    x7 = eps - np.where(x3, x2, x6)
    x8 = -6 * x0 * x7
    root1 = _convex_root__n6(x8, 0.94280904158206336 * np.sqrt(np.maximum(0, x8)))
    x9 = root1
    x10 = x9**2
    x11 = 1.2408064788027995 / np.sqrt(x10 + 1)
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    x12 = 1 / np.sqrt(((x9 - 1.7320508075688772) - 1.0035084221806903e-16) ** 2 + 1)
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    x13 = 1 / np.sqrt(((x9 + 1.7320508075688772) + 1.0035084221806903e-16) ** 2 + 1)
    x14 = x11 + 0.62040323940139974 * x12 + 0.62040323940139974 * x13
    x15 = (1 / 4) * r
    x16 = 0.31020161970069987 * x9
    # hi + lo = -0.53728496591177095978 (the rounding of hi added back)
    x17 = (x16 - 0.537284965911771) + 3.5507133598214609e-17
    x18 = 3.2237097954706257 * x12
    # hi + lo = 0.53728496591177095978 (the rounding of hi added back)
    x19 = (x16 + 0.537284965911771) - 3.5507133598214609e-17
    x20 = 3.2237097954706257 * x13
    x21 = x10 * x11 + 2 * x17**2 * x18 + 2 * x19**2 * x20
    return np.where(
        np.where(x3, np.greater_equal(eps, x2), np.greater_equal(eps, x6)),
        5.196152422706632 * r * x0 * x7,
        -1 / 2 * r * x14 * x21 + x14**2 * x15 + x15 * x21**2,
    )


def simple_shear_modulus(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Simple-shear modulus along the shear axis x, in kappa_A A0 per current area.

    .. math::

        \mu_{xy} = \partial_{\gamma}^{2} W_{xy}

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
        Emitted for n in [4, 5, 6].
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
    d^2 W/dg^2 for H = g e_x e_y^T (displacement along the shear axis x).

    A stress-response modulus (the Cauchy stress's response to an incremental strain of the
    pre-stressed state, as a mechanical test measures it), per unit current area. The cell
    follows the tissue (affine: the tilt stays at the state's theta*); the state is the
    ground-state cell under the isotropic pre-strain at its minimising tilt. See
    derive/physics/moduli.py for the definitions. An exact simple shear (area-preserving):
    d^2E/dgamma^2/A = d sigma_xy/d gamma. It is the diagonal pure shear plus a rotation,
    which costs nothing under the state's hydrostatic stress: equal to
    diagonal_shear_modulus.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - n = 4: ``eq:vm:simple_shear_modulus:n4``
    - n = 4, phi omitted: ``eq:vm:simple_shear_modulus:n4_phidefault``
    - n = 5: ``eq:vm:simple_shear_modulus:n5``
    - n = 5, phi omitted: ``eq:vm:simple_shear_modulus:n5_phidefault``
    - n = 6: ``eq:vm:simple_shear_modulus:n6``
    - n = 6, phi omitted: ``eq:vm:simple_shear_modulus:n6_phidefault``

    Paper: abstract (shear modulus under finite strain).
    Derived in: derive.physics.moduli.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 4 and phi is None:
        return _rt.evaluate(_simple_shear_modulus__n4_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 5 and phi is None:
        return _rt.evaluate(_simple_shear_modulus__n5_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 6 and phi is None:
        return _rt.evaluate(_simple_shear_modulus__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(_simple_shear_modulus__n4, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 5:
        return _rt.evaluate(_simple_shear_modulus__n5, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 6:
        return _rt.evaluate(_simple_shear_modulus__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    raise ValueError(
        f"simple_shear_modulus: no closed form emitted for n = {n!r}; emitted: n=4; n=5; n=6"
    )


def _simple_shear_modulus__n4(eps, s0, r, phi):
    # simple_shear_modulus, fixed: n = 4; 80 operations, 22 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _simple_shear_modulus__n4_body(eps, s0, r, phi)


def _simple_shear_modulus__n4_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = 1 / (eps + 1)
    x1 = np.sin(phi)
    x2 = x1 - 1
    x3 = x1 + 1
    x4 = np.cos(phi)
    x5 = x4**2
    x6 = x4 - 1
    x7 = x4 + 1
    x8 = x1**2
    x9 = (1 / 4) * s0 - 1
    x10 = np.greater_equal(s0, 4)
    x11 = s0 - 4
    x13 = deficit0
    x14 = -1 / 2 * x11 * (x13 - 2) / (16 * r + 2 * x13**2 - 6 * x13 + 4)
    x15 = np.where(x10, x9, x14)
    x16 = 4 * x0 * (-eps + x15)
    root1 = _convex_root__n4_phi(x16, np.sqrt(np.maximum(0, x16)) / np.sqrt(x1**4 + x4**4), phi)
    x17 = root1
    x18 = x1 * x17 + x4
    x19 = 1 / np.sqrt(x18**2 + x8)
    x20 = x1 - x17 * x4
    x21 = -x20
    x22 = 1 / np.sqrt(x21**2 + x5)
    return np.where(
        np.where(x10, np.greater_equal(eps, x9), np.greater_equal(eps, x14)),
        r * x0 * (4 * eps - 4 * x15) * (-2 * x2 * x3 * x5 - 2 * x6 * x7 * x8),
        r * (2 * x1 * x18 * x19 - x20 * x22 * x4 + x21 * x22 * x4) ** 2,
    )


def _simple_shear_modulus__n4_phidefault(eps, s0, r):
    # simple_shear_modulus, fixed: n = 4, phi = default; 37 operations, 10 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _simple_shear_modulus__n4_phidefault_body(eps, s0, r)


def _simple_shear_modulus__n4_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = 1 / (eps + 1)
    x1 = (1 / 4) * s0 - 1
    x2 = np.greater_equal(s0, 4)
    x3 = s0 - 4
    x4 = 2 * r
    x5 = deficit0
    x6 = -1 / 2 * x3 * (x5 - 2) / (16 * r + 2 * x5**2 - 6 * x5 + 4)
    x7 = np.where(x2, x1, x6)
    x8 = 4 * x0 * (-eps + x7)
    root1 = _convex_root__n4(x8, np.sqrt(np.maximum(0, x8)))
    x9 = root1**2
    return np.where(
        np.where(x2, np.greater_equal(eps, x1), np.greater_equal(eps, x6)),
        x0 * x4 * (4 * eps - 4 * x7),
        4 * r * x9 / (x9 + 1),
    )


def _simple_shear_modulus__n5(eps, s0, r, phi):
    # simple_shear_modulus, fixed: n = 5; 188 operations, 38 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _simple_shear_modulus__n5_body(eps, s0, r, phi)


def _simple_shear_modulus__n5_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = np.sin(phi)
    x1 = np.cos(phi)
    x2 = 0.76238705550677388 * x1
    x3 = 0.95105651629515353 * x0
    x4 = 0.30901699437494745 * x1
    x5 = -x3 + x4
    x6 = 0.30901699437494745 * x0
    x7 = 0.95105651629515353 * x1 + x6
    x8 = 0.80901699437494745 * x0
    x9 = 0.58778525229247314 * x1 - x8
    x10 = 0.58778525229247314 * x0
    x11 = 0.80901699437494745 * x1
    x12 = x10 + x11
    x13 = -x10 + x11
    x14 = 0.58778525229247314 * x1 + x8
    x15 = 0.95105651629515353 * x1 - x6
    x16 = x3 + x4
    x17 = 1 / (eps + 1)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x18 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x19 = 0.26233393990019416 * x18
    x20 = np.greater(s0, 3.8119352775338693)
    x22 = deficit0
    x23 = (
        -0.52466787980038831 * x18 * (x22 - 2) / (14.530850560107218 * r + 2 * x22**2 - 6 * x22 + 4)
    )
    x24 = eps - np.where(x20, x19, x23)
    x25 = x0**2
    x26 = x14**2
    x27 = 0.76238705550677388 * x13
    x28 = x9**2
    x29 = 0.76238705550677388 * x12
    x30 = x7**2
    x31 = 0.76238705550677388 * x5
    x32 = x15**2
    x33 = 0.76238705550677388 * x16
    x34 = -5 * x17 * x24
    root1 = _convex_root__n5_phi(
        x34,
        np.sqrt(np.maximum(0, x34))
        / np.sqrt(
            (1 / 2) * x0**4
            + (1 / 2) * x14**4
            + (1 / 2) * x15**4
            + (1 / 2) * x7**4
            + (1 / 2) * x9**4
        ),
        phi,
    )
    x35 = root1
    x36 = x0 * x35
    x37 = x35 * x7
    x38 = x14 * x35
    # hi + lo = -0.76238705550677387450 (the rounding of hi added back)
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    return np.where(
        np.where(x20, np.greater_equal(eps, x19), np.greater_equal(eps, x23)),
        3.8119352775338693
        * r
        * x17
        * x24
        * (
            -1.3116696995009707
            * x25
            * ((x2 - 0.76238705550677388) + 6.2879948304067507e-18)
            * ((x2 + 0.76238705550677388) - 6.2879948304067507e-18)
            - 1.3116696995009707
            * x26
            * ((-x27 + 0.76238705550677388) - 6.2879948304067507e-18)
            * ((-x27 - 0.76238705550677388) + 6.2879948304067507e-18)
            - 1.3116696995009707
            * x28
            * ((-x29 + 0.76238705550677388) - 6.2879948304067507e-18)
            * ((-x29 - 0.76238705550677388) + 6.2879948304067507e-18)
            - 1.3116696995009707
            * x30
            * ((x31 - 0.76238705550677388) + 6.2879948304067507e-18)
            * ((x31 + 0.76238705550677388) - 6.2879948304067507e-18)
            - 1.3116696995009707
            * x32
            * ((x33 - 0.76238705550677388) + 6.2879948304067507e-18)
            * ((x33 + 0.76238705550677388) - 6.2879948304067507e-18)
        )
        + r
        * (
            x0 * x2
            - 0.76238705550677388 * x12 * x9
            + 0.76238705550677388 * x13 * x14
            - 0.76238705550677388 * x15 * x16
            + 0.76238705550677388 * x5 * x7
        )
        ** 2,
        r
        * (
            x0 * (x2 + 0.76238705550677388 * x36) / np.sqrt(x25 + (x1 + x36) ** 2)
            - x14 * (-x27 - 0.76238705550677388 * x38) / np.sqrt(x26 + (-x10 + x11 + x38) ** 2)
            - x15
            * (-0.76238705550677388 * x15 * x35 + 0.76238705550677388 * x16)
            / np.sqrt(x32 + (x15 * x35 - x16) ** 2)
            + x7 * (x31 + 0.76238705550677388 * x37) / np.sqrt(x30 + (-x3 + x37 + x4) ** 2)
            + x9 * (-x29 + 0.76238705550677388 * x35 * x9) / np.sqrt(x28 + (-x12 + x35 * x9) ** 2)
        )
        ** 2,
    )


def _simple_shear_modulus__n5_phidefault(eps, s0, r):
    # simple_shear_modulus, fixed: n = 5, phi = default; 76 operations, 11 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _simple_shear_modulus__n5_phidefault_body(eps, s0, r)


def _simple_shear_modulus__n5_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = 1 / (eps + 1)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x1 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x2 = 0.26233393990019416 * x1
    x3 = np.greater(s0, 3.8119352775338693)
    x5 = deficit0
    x6 = -0.52466787980038831 * x1 * (x5 - 2) / (14.530850560107218 * r + 2 * x5**2 - 6 * x5 + 4)
    x7 = eps - np.where(x3, x2, x6)
    x8 = -5 * x0 * x7
    root1 = _convex_root__n5(x8, 1.0327955589886446 * np.sqrt(np.maximum(0, x8)))
    x9 = root1
    x10 = 0.23559055644306948 * x9
    x11 = 0.61678408419645636 * x9
    # hi + lo = 0.44811986776556479729 (the rounding of hi added back)
    # hi + lo = -0.72654252800536088590 (the rounding of hi added back)
    # hi + lo = -0.72507317707879223825 (the rounding of hi added back)
    # hi + lo = -3.0776835371752534026 (the rounding of hi added back)
    # hi + lo = 0.72507317707879223825 (the rounding of hi added back)
    # hi + lo = 3.0776835371752534026 (the rounding of hi added back)
    # hi + lo = -0.44811986776556479729 (the rounding of hi added back)
    # hi + lo = 0.72654252800536088590 (the rounding of hi added back)
    return np.where(
        np.where(x3, np.greater_equal(eps, x2), np.greater_equal(eps, x6)),
        5.4490689600402069 * r * x0 * x7,
        r
        * (
            0.76238705550677388 * x9 / np.sqrt(x9**2 + 1)
            - 1.0
            * ((-x11 + 0.44811986776556478) + 1.4000142741478882e-17)
            / np.sqrt(((x9 - 0.7265425280053609) + 1.3283798985961028e-17) ** 2 + 1)
            + ((x10 - 0.72507317707879226) + 2.5401656102459546e-17)
            / np.sqrt(((x9 - 3.0776835371752536) + 1.5604510480123677e-16) ** 2 + 1)
            + ((x10 + 0.72507317707879226) - 2.5401656102459546e-17)
            / np.sqrt(((x9 + 3.0776835371752536) - 1.5604510480123677e-16) ** 2 + 1)
            - 1.0
            * ((-x11 - 0.44811986776556478) - 1.4000142741478882e-17)
            / np.sqrt(((x9 + 0.7265425280053609) - 1.3283798985961028e-17) ** 2 + 1)
        )
        ** 2,
    )


def _simple_shear_modulus__n6(eps, s0, r, phi):
    # simple_shear_modulus, fixed: n = 6; 127 operations, 38 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _simple_shear_modulus__n6_body(eps, s0, r, phi)


def _simple_shear_modulus__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = np.sin(phi)
    x1 = np.cos(phi)
    x2 = 0.8660254037844386 * x0
    x3 = (1 / 2) * x1
    x4 = -x2 + x3
    x5 = (1 / 2) * x0
    x6 = 0.8660254037844386 * x1 + x5
    x7 = 0.8660254037844386 * x1 - x5
    x8 = x2 + x3
    x9 = 1 / (eps + 1)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x10 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x11 = 0.2686424829558855 * x10
    x12 = np.greater(s0, 3.7224194364083982)
    x14 = deficit0
    x15 = -0.537284965911771 * x10 * (x14 - 2) / (13.856406460551018 * r + 2 * x14**2 - 6 * x14 + 4)
    x16 = eps - np.where(x12, x11, x15)
    x17 = x0**2
    x18 = 0.62040323940139974 * x1
    # hi + lo = -0.62040323940139973263 (the rounding of hi added back)
    x19 = (x18 - 0.62040323940139974) + 9.3870964576509492e-18
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    x20 = (x18 + 0.62040323940139974) - 9.3870964576509492e-18
    x21 = x6**2
    x22 = 0.62040323940139974 * x4
    # hi + lo = -0.62040323940139973263 (the rounding of hi added back)
    x23 = (x22 - 0.62040323940139974) + 9.3870964576509492e-18
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    x24 = (x22 + 0.62040323940139974) - 9.3870964576509492e-18
    x25 = x7**2
    x26 = 0.62040323940139974 * x8
    # hi + lo = -0.62040323940139973263 (the rounding of hi added back)
    x27 = (x26 - 0.62040323940139974) + 9.3870964576509492e-18
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    x28 = (x26 + 0.62040323940139974) - 9.3870964576509492e-18
    x29 = -6 * x16 * x9
    root1 = _convex_root__n6_phi(
        x29, np.sqrt(np.maximum(0, x29)) / np.sqrt(x0**4 + x6**4 + x7**4), phi
    )
    x30 = root1
    x31 = x0 * x30
    x32 = x18 + 0.62040323940139974 * x31
    x33 = 1 / np.sqrt(x17 + (x1 + x31) ** 2)
    x34 = -x26 + 0.62040323940139974 * x30 * x7
    x35 = 1 / np.sqrt(x25 + (x30 * x7 - x8) ** 2)
    x36 = x30 * x6
    x37 = x22 + 0.62040323940139974 * x36
    x38 = 1 / np.sqrt(x21 + (-x2 + x3 + x36) ** 2)
    return np.where(
        np.where(x12, np.greater_equal(eps, x11), np.greater_equal(eps, x15)),
        3.7224194364083982
        * r
        * x16
        * x9
        * (
            -3.2237097954706257 * x17 * x19 * x20
            - 3.2237097954706257 * x21 * x23 * x24
            - 3.2237097954706257 * x25 * x27 * x28
        )
        + r
        * (
            1.2408064788027995 * x0 * x1
            + 1.2408064788027995 * x4 * x6
            - 1.2408064788027995 * x7 * x8
        )
        ** 2,
        r * (2 * x0 * x32 * x33 + 2 * x34 * x35 * x7 + 2 * x37 * x38 * x6) ** 2,
    )


def _simple_shear_modulus__n6_phidefault(eps, s0, r):
    # simple_shear_modulus, fixed: n = 6, phi = default; 60 operations, 14 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _simple_shear_modulus__n6_phidefault_body(eps, s0, r)


def _simple_shear_modulus__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = 1 / (eps + 1)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x1 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x2 = 0.2686424829558855 * x1
    x3 = np.greater(s0, 3.7224194364083982)
    x5 = deficit0
    x6 = -0.537284965911771 * x1 * (x5 - 2) / (13.856406460551018 * r + 2 * x5**2 - 6 * x5 + 4)
    x7 = eps - np.where(x3, x2, x6)
    x8 = -6 * x0 * x7
    root1 = _convex_root__n6(x8, 0.94280904158206336 * np.sqrt(np.maximum(0, x8)))
    x9 = root1
    x10 = 0.31020161970069987 * x9
    # hi + lo = -0.53728496591177095978 (the rounding of hi added back)
    x11 = (x10 - 0.537284965911771) + 3.5507133598214609e-17
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    x12 = 1 / np.sqrt(((x9 - 1.7320508075688772) - 1.0035084221806903e-16) ** 2 + 1)
    # hi + lo = 0.53728496591177095978 (the rounding of hi added back)
    x13 = (x10 + 0.537284965911771) - 3.5507133598214609e-17
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    x14 = 1 / np.sqrt(((x9 + 1.7320508075688772) + 1.0035084221806903e-16) ** 2 + 1)
    return np.where(
        np.where(x3, np.greater_equal(eps, x2), np.greater_equal(eps, x6)),
        5.196152422706632 * r * x0 * x7,
        r * (2 * x11 * x12 + 2 * x13 * x14 + 1.2408064788027995 * x9 / np.sqrt(x9**2 + 1)) ** 2,
    )


def softest_shear_modulus(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Softest pure-shear modulus over the axes, in kappa_A A0 per current area.

    .. math::

        \mu_{\min} = \frac{C_{11}}{8} - \frac{C_{12}}{4} + \frac{C_{22}}{8} +
        \frac{C_{33}}{2} - \sqrt{\left(\frac{C_{13}}{2} - \frac{C_{23}}{2}\right)^{2} +
        \left(\frac{C_{11}}{8} - \frac{C_{12}}{4} + \frac{C_{22}}{8} -
        \frac{C_{33}}{2}\right)^{2}}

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
        Emitted for n in [4, 5, 6].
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
    The smaller eigenvalue of the tensor's pure-shear block, 45 degrees from the stiffest.

    A stress-response modulus (the Cauchy stress's response to an incremental strain of the
    pre-stressed state, as a mechanical test measures it), per unit current area. The cell
    follows the tissue (affine: the tilt stays at the state's theta*); the state is the
    ground-state cell under the isotropic pre-strain at its minimising tilt. See
    derive/physics/moduli.py for the definitions. The pure-shear modulus along the stretch
    axis alpha is mu(alpha) = mean + half-gap cos(4 (alpha - alpha_mu)): the extremes are 45
    degrees apart. On the floppy branch the smallest is 0 exactly: the pure shear that keeps
    both the area and the perimeter to first order is a zero mode of the tilted cell.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - n = 4: ``eq:vm:softest_shear_modulus:n4``
    - n = 4, phi omitted: ``eq:vm:softest_shear_modulus:n4_phidefault``
    - n = 5: ``eq:vm:softest_shear_modulus:n5``
    - n = 5, phi omitted: ``eq:vm:softest_shear_modulus:n5_phidefault``
    - n = 6: ``eq:vm:softest_shear_modulus:n6``
    - n = 6, phi omitted: ``eq:vm:softest_shear_modulus:n6_phidefault``

    Paper: abstract (shear modulus under finite strain).
    Derived in: derive.physics.moduli.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 4 and phi is None:
        return _rt.evaluate(_softest_shear_modulus__n4_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 5 and phi is None:
        return _rt.evaluate(_softest_shear_modulus__n5_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 6 and phi is None:
        return _rt.evaluate(_softest_shear_modulus__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(_softest_shear_modulus__n4, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 5:
        return _rt.evaluate(_softest_shear_modulus__n5, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 6:
        return _rt.evaluate(_softest_shear_modulus__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    raise ValueError(
        f"softest_shear_modulus: no closed form emitted for n = {n!r}; emitted: n=4; n=5; n=6"
    )


def _softest_shear_modulus__n4(eps, s0, r, phi):
    # softest_shear_modulus, fixed: n = 4; 23 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _softest_shear_modulus__n4_body(eps, s0, r, phi)


def _softest_shear_modulus__n4_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = (1 / 4) * s0 - 1
    x1 = np.greater_equal(s0, 4)
    x2 = s0 - 4
    x4 = deficit0
    x5 = -1 / 2 * x2 * (x4 - 2) / (16 * r + 2 * x4**2 - 6 * x4 + 4)
    return np.where(
        np.where(x1, np.greater_equal(eps, x0), np.greater_equal(eps, x5)),
        4 * r * (eps - np.where(x1, x0, x5)) / (eps + 1),
        0,
    )


def _softest_shear_modulus__n4_phidefault(eps, s0, r):
    # softest_shear_modulus, fixed: n = 4, phi = default; 23 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _softest_shear_modulus__n4_phidefault_body(eps, s0, r)


def _softest_shear_modulus__n4_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = (1 / 4) * s0 - 1
    x1 = np.greater_equal(s0, 4)
    x2 = s0 - 4
    x4 = deficit0
    x5 = -1 / 2 * x2 * (x4 - 2) / (16 * r + 2 * x4**2 - 6 * x4 + 4)
    return np.where(
        np.where(x1, np.greater_equal(eps, x0), np.greater_equal(eps, x5)),
        4 * r * (eps - np.where(x1, x0, x5)) / (eps + 1),
        0,
    )


def _softest_shear_modulus__n5(eps, s0, r, phi):
    # softest_shear_modulus, fixed: n = 5; 23 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _softest_shear_modulus__n5_body(eps, s0, r, phi)


def _softest_shear_modulus__n5_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x0 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x1 = 0.26233393990019416 * x0
    x2 = np.greater(s0, 3.8119352775338693)
    x4 = deficit0
    x5 = -0.52466787980038831 * x0 * (x4 - 2) / (14.530850560107218 * r + 2 * x4**2 - 6 * x4 + 4)
    return np.where(
        np.where(x2, np.greater_equal(eps, x1), np.greater_equal(eps, x5)),
        5.4490689600402069 * r * (eps - np.where(x2, x1, x5)) / (eps + 1),
        0,
    )


def _softest_shear_modulus__n5_phidefault(eps, s0, r):
    # softest_shear_modulus, fixed: n = 5, phi = default; 23 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _softest_shear_modulus__n5_phidefault_body(eps, s0, r)


def _softest_shear_modulus__n5_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x0 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x1 = 0.26233393990019416 * x0
    x2 = np.greater(s0, 3.8119352775338693)
    x4 = deficit0
    x5 = -0.52466787980038831 * x0 * (x4 - 2) / (14.530850560107218 * r + 2 * x4**2 - 6 * x4 + 4)
    return np.where(
        np.where(x2, np.greater_equal(eps, x1), np.greater_equal(eps, x5)),
        5.4490689600402069 * r * (eps - np.where(x2, x1, x5)) / (eps + 1),
        0,
    )


def _softest_shear_modulus__n6(eps, s0, r, phi):
    # softest_shear_modulus, fixed: n = 6; 23 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _softest_shear_modulus__n6_body(eps, s0, r, phi)


def _softest_shear_modulus__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x0 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x1 = 0.2686424829558855 * x0
    x2 = np.greater(s0, 3.7224194364083982)
    x4 = deficit0
    x5 = -0.537284965911771 * x0 * (x4 - 2) / (13.856406460551018 * r + 2 * x4**2 - 6 * x4 + 4)
    return np.where(
        np.where(x2, np.greater_equal(eps, x1), np.greater_equal(eps, x5)),
        5.196152422706632 * r * (eps - np.where(x2, x1, x5)) / (eps + 1),
        0,
    )


def _softest_shear_modulus__n6_phidefault(eps, s0, r):
    # softest_shear_modulus, fixed: n = 6, phi = default; 23 operations, 5 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _softest_shear_modulus__n6_phidefault_body(eps, s0, r)


def _softest_shear_modulus__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x0 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x1 = 0.2686424829558855 * x0
    x2 = np.greater(s0, 3.7224194364083982)
    x4 = deficit0
    x5 = -0.537284965911771 * x0 * (x4 - 2) / (13.856406460551018 * r + 2 * x4**2 - 6 * x4 + 4)
    return np.where(
        np.where(x2, np.greater_equal(eps, x1), np.greater_equal(eps, x5)),
        5.196152422706632 * r * (eps - np.where(x2, x1, x5)) / (eps + 1),
        0,
    )


def stiffest_shear_axis(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Angle of the stretch axis of the stiffest pure shear, in radians.

    .. math::

        \alpha_{\mu} = \frac{\operatorname{atan2}\left(C_{13} - C_{23}, \frac{C_{11}}{4} -
        \frac{C_{12}}{2} + \frac{C_{22}}{4} - C_{33}\right)}{4}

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
        Emitted for n in [4, 5, 6].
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
        Also where r is not > 0 (at r = 0 the shear response is isotropic (0 along every
        axis): no axis is principal).
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    alpha_mu in (-pi/4, pi/4] from x (the tilt's shear axis); NaN where every axis is
    principal.

    A stress-response modulus (the Cauchy stress's response to an incremental strain of the
    pre-stressed state, as a mechanical test measures it), per unit current area. The cell
    follows the tissue (affine: the tilt stays at the state's theta*); the state is the
    ground-state cell under the isotropic pre-strain at its minimising tilt. See
    derive/physics/moduli.py for the definitions. The pure-shear modulus along the stretch
    axis alpha is mu(alpha) = mean + half-gap cos(4 (alpha - alpha_mu)): the extremes are 45
    degrees apart. On the floppy branch the smallest is 0 exactly: the pure shear that keeps
    both the area and the perimeter to first order is a zero mode of the tilted cell. NaN on
    the rigid branch for n != 4, where the tensor is isotropic; for the square there it is
    the axis of its cubic symmetry that is stiffer in shear.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - n = 4: ``eq:vm:stiffest_shear_axis:n4``
    - n = 4, phi omitted: ``eq:vm:stiffest_shear_axis:n4_phidefault``
    - n = 5: ``eq:vm:stiffest_shear_axis:n5``
    - n = 5, phi omitted: ``eq:vm:stiffest_shear_axis:n5_phidefault``
    - n = 6: ``eq:vm:stiffest_shear_axis:n6``
    - n = 6, phi omitted: ``eq:vm:stiffest_shear_axis:n6_phidefault``

    Paper: abstract (shear modulus under finite strain).
    Derived in: derive.physics.moduli.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    requires = (
        _rt.Check(
            lambda r: r,
            ("r",),
            0.0,
            "r",
            "at r = 0 the shear response is isotropic (0 along every axis): no axis is principal",
        ),
    )
    if n == 4 and phi is None:
        return _rt.evaluate(
            _stiffest_shear_axis__n4_phidefault, (eps, s0, r), (_EPS, _S0, _R), checks=requires
        )
    if n == 5 and phi is None:
        return _rt.evaluate(
            _stiffest_shear_axis__n5_phidefault, (eps, s0, r), (_EPS, _S0, _R), checks=requires
        )
    if n == 6 and phi is None:
        return _rt.evaluate(
            _stiffest_shear_axis__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R), checks=requires
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(
            _stiffest_shear_axis__n4, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI), checks=requires
        )
    if n == 5:
        return _rt.evaluate(
            _stiffest_shear_axis__n5, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI), checks=requires
        )
    if n == 6:
        return _rt.evaluate(
            _stiffest_shear_axis__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI), checks=requires
        )
    raise ValueError(
        f"stiffest_shear_axis: no closed form emitted for n = {n!r}; emitted: n=4; n=5; n=6"
    )


def _stiffest_shear_axis__n4(eps, s0, r, phi):
    # stiffest_shear_axis, fixed: n = 4; 119 operations, 35 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_axis__n4_body(eps, s0, r, phi)


def _stiffest_shear_axis__n4_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = 4 * phi
    x1 = np.greater_equal(s0, 4)
    x2 = (1 / 4) * s0 - 1
    x3 = s0 - 4
    x5 = deficit0
    x6 = -1 / 2 * x3 * (x5 - 2) / (16 * r + 2 * x5**2 - 6 * x5 + 4)
    x7 = np.sin(phi)
    x8 = x7**2
    x9 = np.cos(phi)
    x10 = 4 * (-eps + np.where(x1, x2, x6)) / (eps + 1)
    root1 = _convex_root__n4_phi(x10, np.sqrt(np.maximum(0, x10)) / np.sqrt(x7**4 + x9**4), phi)
    x11 = root1
    x12 = x11 * x7 + x9
    x13 = x12**2
    x14 = 1 / np.sqrt(x13 + x8)
    x15 = 2 * x14 * x8
    x16 = x9**2
    x17 = -x11 * x9 + x7
    x18 = x17**2
    x19 = 1 / np.sqrt(x16 + x18)
    x20 = 2 * x16 * x19
    x21 = 2 * x7 * x9
    x22 = x11 * x8 + x21
    x23 = x14 / (_rt.hypot(x12, x7) + 1)
    x24 = x21 * x22 * x23
    x25 = x11 * x16 - x21
    x26 = x19 / (_rt.hypot(x17, x9) + 1)
    x27 = x21 * x25 * x26
    x28 = x15 + x20 - x24 + x27
    x29 = -x8
    x30 = x22 * (-x23 * (x13 + x29) + 1)
    x31 = x22 * (-x23 * (x12**2 + x29) + 1)
    x32 = -x16
    x33 = x25 * (-x26 * (x17**2 + x32) + 1)
    x34 = x25 * (-x26 * (x18 + x32) + 1)
    x35 = (1 / 2) * x30 + (1 / 2) * x31 + (1 / 2) * x33 + (1 / 2) * x34
    return np.where(
        np.where(x1, np.greater_equal(eps, x2), np.greater_equal(eps, x6)),
        (1 / 4) * np.arctan2(-np.sin(x0), -np.cos(x0)),
        (1 / 4)
        * np.arctan2(x28 * (x30 + x31 + x33 + x34), (x28 + x35) * (-x15 - x20 + x24 - x27 + x35)),
    )


def _stiffest_shear_axis__n4_phidefault(eps, s0, r):
    # stiffest_shear_axis, fixed: n = 4, phi = default; 46 operations, 11 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_axis__n4_phidefault_body(eps, s0, r)


def _stiffest_shear_axis__n4_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = np.greater_equal(s0, 4)
    x1 = (1 / 4) * s0 - 1
    x2 = s0 - 4
    x4 = deficit0
    x5 = -1 / 2 * x2 * (x4 - 2) / (16 * r + 2 * x4**2 - 6 * x4 + 4)
    x6 = 4 * (-eps + np.where(x0, x1, x5)) / (eps + 1)
    root1 = _convex_root__n4(x6, np.sqrt(np.maximum(0, x6)))
    x7 = root1
    x8 = x7**2
    x9 = 1 / np.sqrt(x8 + 1)
    x10 = x7 * (-x9 * (x8 - 1) / (_rt.hypot(1, x7) + 1) + 1)
    x11 = 2 * x9
    return np.where(
        np.where(x0, np.greater_equal(eps, x1), np.greater_equal(eps, x5)),
        0.78539816339744828,
        (1 / 4) * np.arctan2(4 * x10 * x9, (x10 - x11) * (x10 + x11)),
    )


def _stiffest_shear_axis__n5(eps, s0, r, phi):
    # stiffest_shear_axis, fixed: n = 5; 257 operations, 80 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_axis__n5_body(eps, s0, r, phi)


def _stiffest_shear_axis__n5_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x1 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x2 = 0.26233393990019416 * x1
    x4 = deficit0
    x5 = -0.52466787980038831 * x1 * (x4 - 2) / (14.530850560107218 * r + 2 * x4**2 - 6 * x4 + 4)
    x6 = np.sin(phi)
    x7 = np.cos(phi)
    x8 = x6 * x7
    x9 = 5 * (-eps + np.where(x0, x2, x5)) / (eps + 1)
    x10 = 0.80901699437494745 * x6
    x11 = x10 - 0.58778525229247314 * x7
    x12 = -x11
    x13 = 0.30901699437494745 * x6
    x14 = x13 - 0.95105651629515353 * x7
    x15 = -x14
    x16 = x13 + 0.95105651629515353 * x7
    x17 = x10 + 0.58778525229247314 * x7
    root1 = _convex_root__n5_phi(
        x9,
        np.sqrt(np.maximum(0, x9))
        / np.sqrt(
            (1 / 2) * x12**4
            + (1 / 2) * x15**4
            + (1 / 2) * x16**4
            + (1 / 2) * x17**4
            + (1 / 2) * x6**4
        ),
        phi,
    )
    x18 = root1
    x19 = x6**2
    x20 = 0.58123402240428867 * x19
    x21 = x18 * x20 + 1.1624680448085773 * x8
    x22 = x18 * x6
    x23 = x22 + x7
    x24 = 1 / np.sqrt(x19 + x23**2)
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x25 = x24 / (
        (0.76238705550677388 * _rt.hypot(x23, x6) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    # hi + lo = 1.3116696995009707560 (the rounding of hi added back)
    x26 = x21 * (
        (
            -1.7204774005889669
            * x25
            * (-x20 + (0.76238705550677388 * x22 + 0.76238705550677388 * x7) ** 2)
            + 1.3116696995009707
        )
        + 7.991988967956578e-17
    )
    x27 = 0.95105651629515353 * x6
    x28 = 0.30901699437494745 * x7
    x29 = -x27 + x28
    x30 = x16 * x29
    x31 = x16**2
    x32 = 0.58123402240428867 * x31
    x33 = x18 * x32 + 1.1624680448085773 * x30
    x34 = x16 * x18
    x35 = -x27 + x28 + x34
    x36 = 1 / np.sqrt(x31 + x35**2)
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x37 = x36 / (
        (0.76238705550677388 * _rt.hypot(x16, x35) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    # hi + lo = 1.3116696995009707560 (the rounding of hi added back)
    x38 = x33 * (
        (
            -1.7204774005889669
            * x37
            * (-x32 + (0.76238705550677388 * x29 + 0.76238705550677388 * x34) ** 2)
            + 1.3116696995009707
        )
        + 7.991988967956578e-17
    )
    x39 = 0.58778525229247314 * x6
    x40 = 0.80901699437494745 * x7
    x41 = -x39 + x40
    x42 = x17**2
    x43 = 0.58123402240428867 * x42
    x44 = 1.1624680448085773 * x17 * x41 + x18 * x43
    x45 = x17 * x18
    x46 = -x39 + x40 + x45
    x47 = 1 / np.sqrt(x42 + x46**2)
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x48 = x47 / (
        (0.76238705550677388 * _rt.hypot(x17, x46) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    # hi + lo = 1.3116696995009707560 (the rounding of hi added back)
    x49 = x44 * (
        (
            -1.7204774005889669
            * x48
            * (-x43 + (-0.76238705550677388 * x41 - 0.76238705550677388 * x45) ** 2)
            + 1.3116696995009707
        )
        + 7.991988967956578e-17
    )
    x50 = x39 + x40
    x51 = x12**2
    x52 = 0.58123402240428867 * x51
    x53 = -1.1624680448085773 * x12 * x50 + x18 * x52
    x54 = x12 * x18
    x55 = x50 - x54
    x56 = 1 / np.sqrt(x51 + x55**2)
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x57 = x56 / (
        (0.76238705550677388 * _rt.hypot(x11, x55) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    # hi + lo = 1.3116696995009707560 (the rounding of hi added back)
    x58 = x53 * (
        (
            -1.7204774005889669
            * x57
            * (-x52 + (-0.76238705550677388 * x50 + 0.76238705550677388 * x54) ** 2)
            + 1.3116696995009707
        )
        + 7.991988967956578e-17
    )
    x59 = x27 + x28
    x60 = x15 * x59
    x61 = x15**2
    x62 = 0.58123402240428867 * x61
    x63 = x18 * x62 - 1.1624680448085773 * x60
    x64 = x15 * x18
    x65 = x59 - x64
    x66 = 1 / np.sqrt(x61 + x65**2)
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x67 = x66 / (
        (0.76238705550677388 * _rt.hypot(x14, x65) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    # hi + lo = 1.3116696995009707560 (the rounding of hi added back)
    x68 = x63 * (
        (
            -1.7204774005889669
            * x67
            * (-x62 + (0.76238705550677388 * x59 - 0.76238705550677388 * x64) ** 2)
            + 1.3116696995009707
        )
        + 7.991988967956578e-17
    )
    x69 = 0.76238705550677388 * x19 * x24
    x70 = 0.76238705550677388 * x51 * x56
    x71 = 0.76238705550677388 * x61 * x66
    x72 = 0.76238705550677388 * x31 * x36
    x73 = 0.76238705550677388 * x42 * x47
    x74 = x21 * x25 * x8
    x75 = x30 * x33 * x37
    x76 = x12 * x50 * x53 * x57
    x77 = x17 * x41 * x44 * x48
    x78 = x60 * x63 * x67
    x79 = x69 + x70 + x71 + x72 + x73 - x74 - x75 + x76 - x77 + x78
    x80 = (1 / 2) * x26 + (1 / 2) * x38 + (1 / 2) * x49 + (1 / 2) * x58 + (1 / 2) * x68
    return np.where(
        np.where(x0, np.greater_equal(eps, x2), np.greater_equal(eps, x5)),
        np.nan,
        (1 / 4)
        * np.arctan2(
            x79 * (x26 + x38 + x49 + x58 + x68),
            (x79 + x80) * (-x69 - x70 - x71 - x72 - x73 + x74 + x75 - x76 + x77 - x78 + x80),
        ),
    )


def _stiffest_shear_axis__n5_phidefault(eps, s0, r):
    # stiffest_shear_axis, fixed: n = 5, phi = default; 168 operations, 45 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_axis__n5_phidefault_body(eps, s0, r)


def _stiffest_shear_axis__n5_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x1 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x2 = 0.26233393990019416 * x1
    x4 = deficit0
    x5 = -0.52466787980038831 * x1 * (x4 - 2) / (14.530850560107218 * r + 2 * x4**2 - 6 * x4 + 4)
    x6 = 5 * (-eps + np.where(x0, x2, x5)) / (eps + 1)
    root1 = _convex_root__n5(x6, 1.0327955589886446 * np.sqrt(np.maximum(0, x6)))
    x7 = root1
    x8 = x7**2
    x9 = 1 / np.sqrt(x8 + 1)
    x10 = 0.76238705550677388 * x9
    # hi + lo = -3.0776835371752534026 (the rounding of hi added back)
    x11 = (x7 - 3.0776835371752536) + 1.5604510480123677e-16
    x12 = 1 / np.sqrt(x11**2 + 1)
    x13 = 0.23559055644306948 * x12
    # hi + lo = -0.72654252800536088590 (the rounding of hi added back)
    x14 = (x7 - 0.7265425280053609) + 1.3283798985961028e-17
    x15 = 1 / np.sqrt(x14**2 + 1)
    x16 = 0.61678408419645636 * x15
    # hi + lo = 0.72654252800536088590 (the rounding of hi added back)
    x17 = (x7 + 0.7265425280053609) - 1.3283798985961028e-17
    x18 = 1 / np.sqrt(x17**2 + 1)
    x19 = 0.61678408419645636 * x18
    # hi + lo = 3.0776835371752534026 (the rounding of hi added back)
    x20 = (x7 + 3.0776835371752536) - 1.5604510480123677e-16
    x21 = 1 / np.sqrt(x20**2 + 1)
    x22 = 0.23559055644306948 * x21
    x23 = 0.055502910285155103 * x7
    # hi + lo = -0.34164078649987381785 (the rounding of hi added back)
    x24 = (x23 - 0.34164078649987384) + 2.077646145918381e-17
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x25 = x12 / (
        (0.23559055644306948 * _rt.hypot(1, x11) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    x26 = 0.95105651629515353 * x24 * x25
    x27 = 0.38042260651806142 * x7
    # hi + lo = -0.55278640450004206072 (the rounding of hi added back)
    x28 = (x27 - 0.55278640450004202) - 4.3932921307233157e-17
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x29 = x15 / (
        (0.61678408419645636 * _rt.hypot(1, x14) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    x30 = 0.58778525229247314 * x28 * x29
    # hi + lo = 0.55278640450004206072 (the rounding of hi added back)
    x31 = (x27 + 0.55278640450004202) + 4.3932921307233157e-17
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x32 = x18 / (
        (0.61678408419645636 * _rt.hypot(1, x17) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    x33 = 0.58778525229247314 * x31 * x32
    # hi + lo = 0.34164078649987381785 (the rounding of hi added back)
    x34 = (x23 + 0.34164078649987384) - 2.077646145918381e-17
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x35 = x21 / (
        (0.23559055644306948 * _rt.hypot(1, x20) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    x36 = 0.95105651629515353 * x34 * x35
    x37 = x10 + x13 + x16 + x19 + x22 + x26 + x30 - x33 - x36
    # hi + lo = -0.58123402240428870872 (the rounding of hi added back)
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    # hi + lo = 1.3116696995009707560 (the rounding of hi added back)
    x38 = x7 * (
        (
            -1.7204774005889669
            * x9
            * ((0.58123402240428867 * x8 - 0.58123402240428867) - 3.3781881796237438e-17)
            / (
                (0.76238705550677388 * _rt.hypot(1, x7) + 0.76238705550677388)
                - 6.2879948304067507e-18
            )
            + 1.3116696995009707
        )
        + 7.991988967956578e-17
    )
    x39 = 0.61678408419645636 * x7
    # hi + lo = 0.44811986776556479729 (the rounding of hi added back)
    # hi + lo = -0.38042260651806142885 (the rounding of hi added back)
    # hi + lo = 1.3116696995009707560 (the rounding of hi added back)
    x40 = x28 * (
        (
            -2.1266270208800999
            * x29
            * (
                (((-x39 + 0.44811986776556478) + 1.4000142741478882e-17) ** 2 - 0.38042260651806142)
                - 5.2715701137833515e-18
            )
            + 1.3116696995009707
        )
        + 7.991988967956578e-17
    )
    # hi + lo = -0.44811986776556479729 (the rounding of hi added back)
    # hi + lo = -0.38042260651806142885 (the rounding of hi added back)
    # hi + lo = 1.3116696995009707560 (the rounding of hi added back)
    x41 = x31 * (
        (
            -2.1266270208800999
            * x32
            * (
                (((-x39 - 0.44811986776556478) - 1.4000142741478882e-17) ** 2 - 0.38042260651806142)
                - 5.2715701137833515e-18
            )
            + 1.3116696995009707
        )
        + 7.991988967956578e-17
    )
    x42 = 0.23559055644306948 * x7
    # hi + lo = -0.72507317707879223825 (the rounding of hi added back)
    # hi + lo = -0.055502910285155102691 (the rounding of hi added back)
    # hi + lo = 1.3116696995009707560 (the rounding of hi added back)
    x43 = x24 * (
        (
            -5.5675818220580338
            * x25
            * (
                (((x42 - 0.72507317707879226) + 2.5401656102459546e-17) ** 2 - 0.055502910285155103)
                + 7.5184047832695768e-19
            )
            + 1.3116696995009707
        )
        + 7.991988967956578e-17
    )
    # hi + lo = 0.72507317707879223825 (the rounding of hi added back)
    # hi + lo = -0.055502910285155102691 (the rounding of hi added back)
    # hi + lo = 1.3116696995009707560 (the rounding of hi added back)
    x44 = x34 * (
        (
            -5.5675818220580338
            * x35
            * (
                (((x42 + 0.72507317707879226) - 2.5401656102459546e-17) ** 2 - 0.055502910285155103)
                + 7.5184047832695768e-19
            )
            + 1.3116696995009707
        )
        + 7.991988967956578e-17
    )
    x45 = 0.29061701120214434 * x38 + (1 / 2) * x40 + (1 / 2) * x41 + (1 / 2) * x43 + (1 / 2) * x44
    return np.where(
        np.where(x0, np.greater_equal(eps, x2), np.greater_equal(eps, x5)),
        np.nan,
        (1 / 4)
        * np.arctan2(
            x37 * (0.58123402240428867 * x38 + x40 + x41 + x43 + x44),
            (x37 + x45) * (-x10 - x13 - x16 - x19 - x22 - x26 - x30 + x33 + x36 + x45),
        ),
    )


def _stiffest_shear_axis__n6(eps, s0, r, phi):
    # stiffest_shear_axis, fixed: n = 6; 190 operations, 64 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_axis__n6_body(eps, s0, r, phi)


def _stiffest_shear_axis__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x1 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x2 = 0.2686424829558855 * x1
    x4 = deficit0
    x5 = -0.537284965911771 * x1 * (x4 - 2) / (13.856406460551018 * r + 2 * x4**2 - 6 * x4 + 4)
    x6 = np.sin(phi)
    x7 = x6**2
    x8 = np.cos(phi)
    x9 = 6 * (-eps + np.where(x0, x2, x5)) / (eps + 1)
    x10 = (1 / 2) * x6
    x11 = x10 - 0.8660254037844386 * x8
    x12 = -x11
    x13 = x10 + 0.8660254037844386 * x8
    root1 = _convex_root__n6_phi(
        x9, np.sqrt(np.maximum(0, x9)) / np.sqrt(x12**4 + x13**4 + x6**4), phi
    )
    x14 = root1
    x15 = x14 * x6
    x16 = x15 + x8
    x17 = 1 / np.sqrt(x16**2 + x7)
    x18 = 1.2408064788027995 * x17 * x7
    x19 = x12**2
    x20 = x12 * x14
    x21 = 0.8660254037844386 * x6
    x22 = (1 / 2) * x8
    x23 = x21 + x22
    x24 = -x20 + x23
    x25 = 1 / np.sqrt(x19 + x24**2)
    x26 = 1.2408064788027995 * x19 * x25
    x27 = x13**2
    x28 = x13 * x14
    x29 = -x21 + x22 + x28
    x30 = 1 / np.sqrt(x27 + x29**2)
    x31 = 1.2408064788027995 * x27 * x30
    x32 = x6 * x8
    x33 = 0.38490017945975052 * x7
    x34 = x14 * x33 + 0.76980035891950105 * x32
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    x35 = x17 / (
        (0.62040323940139974 * _rt.hypot(x16, x6) + 0.62040323940139974) - 9.3870964576509492e-18
    )
    x36 = 2 * x32 * x34 * x35
    x37 = -x21 + x22
    x38 = x13 * x37
    x39 = 0.38490017945975052 * x27
    x40 = x14 * x39 + 0.76980035891950105 * x38
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    x41 = x30 / (
        (0.62040323940139974 * _rt.hypot(x13, x29) + 0.62040323940139974) - 9.3870964576509492e-18
    )
    x42 = 2 * x38 * x40 * x41
    x43 = x12 * x23
    x44 = 0.38490017945975052 * x19
    x45 = x14 * x44 - 0.76980035891950105 * x43
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    x46 = x25 / (
        (0.62040323940139974 * _rt.hypot(x11, x24) + 0.62040323940139974) - 9.3870964576509492e-18
    )
    x47 = 2 * x43 * x45 * x46
    x48 = x18 + x26 + x31 - x36 - x42 + x47
    x49 = -x33
    x50 = 0.62040323940139974 * x15 + 0.62040323940139974 * x8
    x51 = 2.598076211353316 * x35
    # hi + lo = 1.6118548977353128793 (the rounding of hi added back)
    x52 = x34 * ((-x51 * (x49 + x50**2) + 1.6118548977353129) + 4.5009016678718252e-18)
    # hi + lo = 1.6118548977353128793 (the rounding of hi added back)
    x53 = x34 * ((-x51 * (x49 + x50**2) + 1.6118548977353129) + 4.5009016678718252e-18)
    x54 = -x39
    x55 = 0.62040323940139974 * x28 + 0.62040323940139974 * x37
    x56 = 2.598076211353316 * x41
    # hi + lo = 1.6118548977353128793 (the rounding of hi added back)
    x57 = x40 * ((-x56 * (x54 + x55**2) + 1.6118548977353129) + 4.5009016678718252e-18)
    # hi + lo = 1.6118548977353128793 (the rounding of hi added back)
    x58 = x40 * ((-x56 * (x54 + x55**2) + 1.6118548977353129) + 4.5009016678718252e-18)
    x59 = -x44
    x60 = 0.62040323940139974 * x20 - 0.62040323940139974 * x23
    x61 = 2.598076211353316 * x46
    # hi + lo = 1.6118548977353128793 (the rounding of hi added back)
    x62 = x45 * ((-x61 * (x59 + x60**2) + 1.6118548977353129) + 4.5009016678718252e-18)
    # hi + lo = 1.6118548977353128793 (the rounding of hi added back)
    x63 = x45 * ((-x61 * (x59 + x60**2) + 1.6118548977353129) + 4.5009016678718252e-18)
    x64 = (
        (1 / 2) * x52
        + (1 / 2) * x53
        + (1 / 2) * x57
        + (1 / 2) * x58
        + (1 / 2) * x62
        + (1 / 2) * x63
    )
    return np.where(
        np.where(x0, np.greater_equal(eps, x2), np.greater_equal(eps, x5)),
        np.nan,
        (1 / 4)
        * np.arctan2(
            x48 * (x52 + x53 + x57 + x58 + x62 + x63),
            (x48 + x64) * (-x18 - x26 - x31 + x36 + x42 - x47 + x64),
        ),
    )


def _stiffest_shear_axis__n6_phidefault(eps, s0, r):
    # stiffest_shear_axis, fixed: n = 6, phi = default; 132 operations, 36 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_axis__n6_phidefault_body(eps, s0, r)


def _stiffest_shear_axis__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x1 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x2 = 0.2686424829558855 * x1
    x4 = deficit0
    x5 = -0.537284965911771 * x1 * (x4 - 2) / (13.856406460551018 * r + 2 * x4**2 - 6 * x4 + 4)
    x6 = 6 * (-eps + np.where(x0, x2, x5)) / (eps + 1)
    root1 = _convex_root__n6(x6, 0.94280904158206336 * np.sqrt(np.maximum(0, x6)))
    x7 = root1
    x8 = x7**2
    x9 = 1 / np.sqrt(x8 + 1)
    x10 = 1.2408064788027995 * x9
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    x11 = (x7 - 1.7320508075688772) - 1.0035084221806903e-16
    x12 = 1 / np.sqrt(x11**2 + 1)
    x13 = 0.62040323940139974 * x12
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    x14 = (x7 + 1.7320508075688772) + 1.0035084221806903e-16
    x15 = 1 / np.sqrt(x14**2 + 1)
    x16 = 0.62040323940139974 * x15
    x17 = 0.016037507477489603 * x7
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    x18 = x12 / (
        (0.31020161970069987 * _rt.hypot(1, x11) + 0.62040323940139974) - 9.3870964576509492e-18
    )
    x19 = 10.392304845413264 * x18 * (1 / 18 - x17)
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    x20 = x15 / (
        (0.31020161970069987 * _rt.hypot(1, x14) + 0.62040323940139974) - 9.3870964576509492e-18
    )
    x21 = 10.392304845413264 * x20 * (x17 + 1 / 18)
    x22 = x10 + x13 + x16 - x19 - x21
    # hi + lo = -0.38490017945975050967 (the rounding of hi added back)
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    # hi + lo = 1.6118548977353128793 (the rounding of hi added back)
    x23 = x7 * (
        (
            -2.598076211353316
            * x9
            * ((0.38490017945975052 * x8 - 0.38490017945975052) + 1.4707246994600991e-17)
            / (
                (0.62040323940139974 * _rt.hypot(1, x7) + 0.62040323940139974)
                - 9.3870964576509492e-18
            )
            + 1.6118548977353129
        )
        + 4.5009016678718252e-18
    )
    x24 = 0.096225044864937631 * x7
    x25 = x24 - 1 / 3
    x26 = 0.31020161970069987 * x7
    # hi + lo = -0.53728496591177095978 (the rounding of hi added back)
    x27 = (x26 - 0.537284965911771) + 3.5507133598214609e-17
    x28 = 5.196152422706632 * x18
    # hi + lo = -0.096225044864937627418 (the rounding of hi added back)
    # hi + lo = 1.6118548977353128793 (the rounding of hi added back)
    x29 = x25 * (
        (-x28 * ((x27**2 - 0.096225044864937631) + 3.6768117486502478e-18) + 1.6118548977353129)
        + 4.5009016678718252e-18
    )
    x30 = x24 + 1 / 3
    # hi + lo = 0.53728496591177095978 (the rounding of hi added back)
    x31 = (x26 + 0.537284965911771) - 3.5507133598214609e-17
    x32 = 5.196152422706632 * x20
    # hi + lo = -0.096225044864937627418 (the rounding of hi added back)
    # hi + lo = 1.6118548977353128793 (the rounding of hi added back)
    x33 = x30 * (
        (-x32 * ((x31**2 - 0.096225044864937631) + 3.6768117486502478e-18) + 1.6118548977353129)
        + 4.5009016678718252e-18
    )
    # hi + lo = -0.096225044864937627418 (the rounding of hi added back)
    # hi + lo = 1.6118548977353128793 (the rounding of hi added back)
    x34 = x25 * (
        (-x28 * ((x27**2 - 0.096225044864937631) + 3.6768117486502478e-18) + 1.6118548977353129)
        + 4.5009016678718252e-18
    )
    # hi + lo = -0.096225044864937627418 (the rounding of hi added back)
    # hi + lo = 1.6118548977353128793 (the rounding of hi added back)
    x35 = x30 * (
        (-x32 * ((x31**2 - 0.096225044864937631) + 3.6768117486502478e-18) + 1.6118548977353129)
        + 4.5009016678718252e-18
    )
    x36 = 0.38490017945975052 * x23 + (1 / 2) * x29 + (1 / 2) * x33 + (1 / 2) * x34 + (1 / 2) * x35
    return np.where(
        np.where(x0, np.greater_equal(eps, x2), np.greater_equal(eps, x5)),
        np.nan,
        (1 / 4)
        * np.arctan2(
            x22 * (0.76980035891950105 * x23 + x29 + x33 + x34 + x35),
            (x22 + x36) * (-x10 - x13 - x16 + x19 + x21 + x36),
        ),
    )


def stiffest_shear_modulus(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Stiffest pure-shear modulus over the axes, in kappa_A A0 per current area.

    .. math::

        \mu_{\max} = \frac{C_{11}}{8} - \frac{C_{12}}{4} + \frac{C_{22}}{8} +
        \frac{C_{33}}{2} + \sqrt{\left(\frac{C_{13}}{2} - \frac{C_{23}}{2}\right)^{2} +
        \left(\frac{C_{11}}{8} - \frac{C_{12}}{4} + \frac{C_{22}}{8} -
        \frac{C_{33}}{2}\right)^{2}}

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
        Emitted for n in [4, 5, 6].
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
    The larger eigenvalue of the tensor's pure-shear block.

    A stress-response modulus (the Cauchy stress's response to an incremental strain of the
    pre-stressed state, as a mechanical test measures it), per unit current area. The cell
    follows the tissue (affine: the tilt stays at the state's theta*); the state is the
    ground-state cell under the isotropic pre-strain at its minimising tilt. See
    derive/physics/moduli.py for the definitions. The pure-shear modulus along the stretch
    axis alpha is mu(alpha) = mean + half-gap cos(4 (alpha - alpha_mu)): the extremes are 45
    degrees apart. On the floppy branch the smallest is 0 exactly: the pure shear that keeps
    both the area and the perimeter to first order is a zero mode of the tilted cell. Its
    axis: stiffest_shear_axis.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - n = 4: ``eq:vm:stiffest_shear_modulus:n4``
    - n = 4, phi omitted: ``eq:vm:stiffest_shear_modulus:n4_phidefault``
    - n = 5: ``eq:vm:stiffest_shear_modulus:n5``
    - n = 5, phi omitted: ``eq:vm:stiffest_shear_modulus:n5_phidefault``
    - n = 6: ``eq:vm:stiffest_shear_modulus:n6``
    - n = 6, phi omitted: ``eq:vm:stiffest_shear_modulus:n6_phidefault``

    Paper: abstract (shear modulus under finite strain).
    Derived in: derive.physics.moduli.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 4 and phi is None:
        return _rt.evaluate(_stiffest_shear_modulus__n4_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 5 and phi is None:
        return _rt.evaluate(_stiffest_shear_modulus__n5_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 6 and phi is None:
        return _rt.evaluate(_stiffest_shear_modulus__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(_stiffest_shear_modulus__n4, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 5:
        return _rt.evaluate(_stiffest_shear_modulus__n5, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 6:
        return _rt.evaluate(_stiffest_shear_modulus__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    raise ValueError(
        f"stiffest_shear_modulus: no closed form emitted for n = {n!r}; emitted: n=4; n=5; n=6"
    )


def _stiffest_shear_modulus__n4(eps, s0, r, phi):
    # stiffest_shear_modulus, fixed: n = 4; 108 operations, 29 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_modulus__n4_body(eps, s0, r, phi)


def _stiffest_shear_modulus__n4_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = 1 / (eps + 1)
    x1 = (1 / 4) * s0 - 1
    x2 = np.greater_equal(s0, 4)
    x3 = s0 - 4
    x4 = 8 * r
    x6 = deficit0
    x7 = -1 / 2 * x3 * (x6 - 2) / (16 * r + 2 * x6**2 - 6 * x6 + 4)
    x8 = eps - np.where(x2, x1, x7)
    x9 = -4 * x0 * x8
    x10 = np.sin(phi)
    x11 = np.cos(phi)
    root1 = _convex_root__n4_phi(x9, np.sqrt(np.maximum(0, x9)) / np.sqrt(x10**4 + x11**4), phi)
    x12 = root1
    x13 = x10**2
    x14 = x10 * x12 + x11
    x15 = x14**2
    x16 = 1 / np.sqrt(x13 + x15)
    x17 = x11**2
    x18 = x10 - x11 * x12
    x19 = x18**2
    x20 = 1 / np.sqrt(x17 + x19)
    x21 = 2 * x10 * x11
    x22 = x12 * x13 + x21
    x23 = x16 / (_rt.hypot(x14, x10) + 1)
    x24 = x12 * x17 - x21
    x25 = x20 / (_rt.hypot(x18, x11) + 1)
    x26 = -x13
    x27 = (1 / 2) * x22
    x28 = -x17
    x29 = (1 / 2) * x24
    return np.where(
        np.where(x2, np.greater_equal(eps, x1), np.greater_equal(eps, x7)),
        x0 * x4 * x8,
        r
        * x12**2
        * (
            (2 * x13 * x16 + 2 * x17 * x20 - x21 * x22 * x23 + x21 * x24 * x25) ** 2
            + (
                x27 * (-x23 * (x14**2 + x26) + 1)
                + x27 * (-x23 * (x15 + x26) + 1)
                + x29 * (-x25 * (x18**2 + x28) + 1)
                + x29 * (-x25 * (x19 + x28) + 1)
            )
            ** 2
        ),
    )


def _stiffest_shear_modulus__n4_phidefault(eps, s0, r):
    # stiffest_shear_modulus, fixed: n = 4, phi = default; 46 operations, 12 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_modulus__n4_phidefault_body(eps, s0, r)


def _stiffest_shear_modulus__n4_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = 1 / (eps + 1)
    x1 = (1 / 4) * s0 - 1
    x2 = np.greater_equal(s0, 4)
    x3 = s0 - 4
    x4 = 8 * r
    x6 = deficit0
    x7 = -1 / 2 * x3 * (x6 - 2) / (16 * r + 2 * x6**2 - 6 * x6 + 4)
    x8 = eps - np.where(x2, x1, x7)
    x9 = -4 * x0 * x8
    root1 = _convex_root__n4(x9, np.sqrt(np.maximum(0, x9)))
    x10 = root1
    x11 = x10**2
    x12 = x11 + 1
    return np.where(
        np.where(x2, np.greater_equal(eps, x1), np.greater_equal(eps, x7)),
        x0 * x4 * x8,
        r * x11 * (x11 * (1 - (x11 - 1) / (np.sqrt(x12) * (_rt.hypot(1, x10) + 1))) ** 2 + 4 / x12),
    )


def _stiffest_shear_modulus__n5(eps, s0, r, phi):
    # stiffest_shear_modulus, fixed: n = 5; 248 operations, 65 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_modulus__n5_body(eps, s0, r, phi)


def _stiffest_shear_modulus__n5_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = 1 / (eps + 1)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x1 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x2 = 0.26233393990019416 * x1
    x3 = np.greater(s0, 3.8119352775338693)
    x5 = deficit0
    x6 = -0.52466787980038831 * x1 * (x5 - 2) / (14.530850560107218 * r + 2 * x5**2 - 6 * x5 + 4)
    x7 = eps - np.where(x3, x2, x6)
    x8 = -5 * x0 * x7
    x9 = np.sin(phi)
    x10 = 0.80901699437494745 * x9
    x11 = np.cos(phi)
    x12 = x10 - 0.58778525229247314 * x11
    x13 = -x12
    x14 = 0.30901699437494745 * x9
    x15 = -0.95105651629515353 * x11 + x14
    x16 = -x15
    x17 = 0.95105651629515353 * x11 + x14
    x18 = x10 + 0.58778525229247314 * x11
    root1 = _convex_root__n5_phi(
        x8,
        np.sqrt(np.maximum(0, x8))
        / np.sqrt(
            (1 / 2) * x13**4
            + (1 / 2) * x16**4
            + (1 / 2) * x17**4
            + (1 / 2) * x18**4
            + (1 / 2) * x9**4
        ),
        phi,
    )
    x19 = root1
    x20 = x11 * x9
    x21 = x9**2
    x22 = 0.58123402240428867 * x21
    x23 = x19 * x22 + 1.1624680448085773 * x20
    x24 = x19 * x9
    x25 = x11 + x24
    x26 = 1 / np.sqrt(x21 + x25**2)
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x27 = x26 / (
        (0.76238705550677388 * _rt.hypot(x25, x9) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    x28 = 0.95105651629515353 * x9
    x29 = 0.30901699437494745 * x11
    x30 = -x28 + x29
    x31 = x17 * x30
    x32 = x17**2
    x33 = 0.58123402240428867 * x32
    x34 = x19 * x33 + 1.1624680448085773 * x31
    x35 = x17 * x19
    x36 = -x28 + x29 + x35
    x37 = 1 / np.sqrt(x32 + x36**2)
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x38 = x37 / (
        (0.76238705550677388 * _rt.hypot(x17, x36) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    x39 = 0.58778525229247314 * x9
    x40 = 0.80901699437494745 * x11
    x41 = -x39 + x40
    x42 = x18**2
    x43 = 0.58123402240428867 * x42
    x44 = 1.1624680448085773 * x18 * x41 + x19 * x43
    x45 = x18 * x19
    x46 = -x39 + x40 + x45
    x47 = 1 / np.sqrt(x42 + x46**2)
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x48 = x47 / (
        (0.76238705550677388 * _rt.hypot(x18, x46) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    x49 = x39 + x40
    x50 = x13**2
    x51 = 0.58123402240428867 * x50
    x52 = -1.1624680448085773 * x13 * x49 + x19 * x51
    x53 = x13 * x19
    x54 = x49 - x53
    x55 = 1 / np.sqrt(x50 + x54**2)
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x56 = x55 / (
        (0.76238705550677388 * _rt.hypot(x12, x54) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    x57 = x28 + x29
    x58 = x16 * x57
    x59 = x16**2
    x60 = 0.58123402240428867 * x59
    x61 = x19 * x60 - 1.1624680448085773 * x58
    x62 = x16 * x19
    x63 = x57 - x62
    x64 = 1 / np.sqrt(x59 + x63**2)
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x65 = x64 / (
        (0.76238705550677388 * _rt.hypot(x15, x63) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    # hi + lo = 1.3116696995009707560 (the rounding of hi added back)
    return np.where(
        np.where(x3, np.greater_equal(eps, x2), np.greater_equal(eps, x6)),
        5.4490689600402069 * r * x0 * x7,
        r
        * x19**2
        * (
            (
                (1 / 2)
                * x23
                * (
                    (
                        -1.7204774005889669
                        * x27
                        * (-x22 + (0.76238705550677388 * x11 + 0.76238705550677388 * x24) ** 2)
                        + 1.3116696995009707
                    )
                    + 7.991988967956578e-17
                )
                + (1 / 2)
                * x34
                * (
                    (
                        -1.7204774005889669
                        * x38
                        * (-x33 + (0.76238705550677388 * x30 + 0.76238705550677388 * x35) ** 2)
                        + 1.3116696995009707
                    )
                    + 7.991988967956578e-17
                )
                + (1 / 2)
                * x44
                * (
                    (
                        -1.7204774005889669
                        * x48
                        * (-x43 + (-0.76238705550677388 * x41 - 0.76238705550677388 * x45) ** 2)
                        + 1.3116696995009707
                    )
                    + 7.991988967956578e-17
                )
                + (1 / 2)
                * x52
                * (
                    (
                        -1.7204774005889669
                        * x56
                        * (-x51 + (-0.76238705550677388 * x49 + 0.76238705550677388 * x53) ** 2)
                        + 1.3116696995009707
                    )
                    + 7.991988967956578e-17
                )
                + (1 / 2)
                * x61
                * (
                    (
                        -1.7204774005889669
                        * x65
                        * (-x60 + (0.76238705550677388 * x57 - 0.76238705550677388 * x62) ** 2)
                        + 1.3116696995009707
                    )
                    + 7.991988967956578e-17
                )
            )
            ** 2
            + (
                x13 * x49 * x52 * x56
                - x18 * x41 * x44 * x48
                - x20 * x23 * x27
                + 0.76238705550677388 * x21 * x26
                - x31 * x34 * x38
                + 0.76238705550677388 * x32 * x37
                + 0.76238705550677388 * x42 * x47
                + 0.76238705550677388 * x50 * x55
                + x58 * x61 * x65
                + 0.76238705550677388 * x59 * x64
            )
            ** 2
        ),
    )


def _stiffest_shear_modulus__n5_phidefault(eps, s0, r):
    # stiffest_shear_modulus, fixed: n = 5, phi = default; 158 operations, 31 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_modulus__n5_phidefault_body(eps, s0, r)


def _stiffest_shear_modulus__n5_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = 1 / (eps + 1)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x1 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x2 = 0.26233393990019416 * x1
    x3 = np.greater(s0, 3.8119352775338693)
    x5 = deficit0
    x6 = -0.52466787980038831 * x1 * (x5 - 2) / (14.530850560107218 * r + 2 * x5**2 - 6 * x5 + 4)
    x7 = eps - np.where(x3, x2, x6)
    x8 = -5 * x0 * x7
    root1 = _convex_root__n5(x8, 1.0327955589886446 * np.sqrt(np.maximum(0, x8)))
    x9 = root1
    x10 = x9**2
    x11 = 1 / np.sqrt(x10 + 1)
    # hi + lo = -3.0776835371752534026 (the rounding of hi added back)
    x12 = (x9 - 3.0776835371752536) + 1.5604510480123677e-16
    x13 = 1 / np.sqrt(x12**2 + 1)
    # hi + lo = -0.72654252800536088590 (the rounding of hi added back)
    x14 = (x9 - 0.7265425280053609) + 1.3283798985961028e-17
    x15 = 1 / np.sqrt(x14**2 + 1)
    # hi + lo = 0.72654252800536088590 (the rounding of hi added back)
    x16 = (x9 + 0.7265425280053609) - 1.3283798985961028e-17
    x17 = 1 / np.sqrt(x16**2 + 1)
    # hi + lo = 3.0776835371752534026 (the rounding of hi added back)
    x18 = (x9 + 3.0776835371752536) - 1.5604510480123677e-16
    x19 = 1 / np.sqrt(x18**2 + 1)
    x20 = 0.055502910285155103 * x9
    # hi + lo = -0.34164078649987381785 (the rounding of hi added back)
    x21 = (x20 - 0.34164078649987384) + 2.077646145918381e-17
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x22 = x13 / (
        (0.23559055644306948 * _rt.hypot(1, x12) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    x23 = 0.38042260651806142 * x9
    # hi + lo = -0.55278640450004206072 (the rounding of hi added back)
    x24 = (x23 - 0.55278640450004202) - 4.3932921307233157e-17
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x25 = x15 / (
        (0.61678408419645636 * _rt.hypot(1, x14) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    # hi + lo = 0.55278640450004206072 (the rounding of hi added back)
    x26 = (x23 + 0.55278640450004202) + 4.3932921307233157e-17
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x27 = x17 / (
        (0.61678408419645636 * _rt.hypot(1, x16) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    # hi + lo = 0.34164078649987381785 (the rounding of hi added back)
    x28 = (x20 + 0.34164078649987384) - 2.077646145918381e-17
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x29 = x19 / (
        (0.23559055644306948 * _rt.hypot(1, x18) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    x30 = 0.61678408419645636 * x9
    x31 = 0.23559055644306948 * x9
    # hi + lo = -0.72507317707879223825 (the rounding of hi added back)
    # hi + lo = -0.055502910285155102691 (the rounding of hi added back)
    # hi + lo = 1.3116696995009707560 (the rounding of hi added back)
    # hi + lo = 0.44811986776556479729 (the rounding of hi added back)
    # hi + lo = -0.38042260651806142885 (the rounding of hi added back)
    # hi + lo = -0.44811986776556479729 (the rounding of hi added back)
    # hi + lo = 0.72507317707879223825 (the rounding of hi added back)
    # hi + lo = -0.58123402240428870872 (the rounding of hi added back)
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    return np.where(
        np.where(x3, np.greater_equal(eps, x2), np.greater_equal(eps, x6)),
        5.4490689600402069 * r * x0 * x7,
        r
        * x10
        * (
            (
                (1 / 2)
                * x21
                * (
                    (
                        -5.5675818220580338
                        * x22
                        * (
                            (
                                ((x31 - 0.72507317707879226) + 2.5401656102459546e-17) ** 2
                                - 0.055502910285155103
                            )
                            + 7.5184047832695768e-19
                        )
                        + 1.3116696995009707
                    )
                    + 7.991988967956578e-17
                )
                + (1 / 2)
                * x24
                * (
                    (
                        -2.1266270208800999
                        * x25
                        * (
                            (
                                ((-x30 + 0.44811986776556478) + 1.4000142741478882e-17) ** 2
                                - 0.38042260651806142
                            )
                            - 5.2715701137833515e-18
                        )
                        + 1.3116696995009707
                    )
                    + 7.991988967956578e-17
                )
                + (1 / 2)
                * x26
                * (
                    (
                        -2.1266270208800999
                        * x27
                        * (
                            (
                                ((-x30 - 0.44811986776556478) - 1.4000142741478882e-17) ** 2
                                - 0.38042260651806142
                            )
                            - 5.2715701137833515e-18
                        )
                        + 1.3116696995009707
                    )
                    + 7.991988967956578e-17
                )
                + (1 / 2)
                * x28
                * (
                    (
                        -5.5675818220580338
                        * x29
                        * (
                            (
                                ((x31 + 0.72507317707879226) - 2.5401656102459546e-17) ** 2
                                - 0.055502910285155103
                            )
                            + 7.5184047832695768e-19
                        )
                        + 1.3116696995009707
                    )
                    + 7.991988967956578e-17
                )
                + 0.29061701120214434
                * x9
                * (
                    (
                        -1.7204774005889669
                        * x11
                        * (
                            (0.58123402240428867 * x10 - 0.58123402240428867)
                            - 3.3781881796237438e-17
                        )
                        / (
                            (0.76238705550677388 * _rt.hypot(1, x9) + 0.76238705550677388)
                            - 6.2879948304067507e-18
                        )
                        + 1.3116696995009707
                    )
                    + 7.991988967956578e-17
                )
            )
            ** 2
            + (
                0.76238705550677388 * x11
                + 0.23559055644306948 * x13
                + 0.61678408419645636 * x15
                + 0.61678408419645636 * x17
                + 0.23559055644306948 * x19
                + 0.95105651629515353 * x21 * x22
                + 0.58778525229247314 * x24 * x25
                - 0.58778525229247314 * x26 * x27
                - 0.95105651629515353 * x28 * x29
            )
            ** 2
        ),
    )


def _stiffest_shear_modulus__n6(eps, s0, r, phi):
    # stiffest_shear_modulus, fixed: n = 6; 166 operations, 55 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_modulus__n6_body(eps, s0, r, phi)


def _stiffest_shear_modulus__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = 1 / (eps + 1)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x1 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x2 = 0.2686424829558855 * x1
    x3 = np.greater(s0, 3.7224194364083982)
    x5 = deficit0
    x6 = -0.537284965911771 * x1 * (x5 - 2) / (13.856406460551018 * r + 2 * x5**2 - 6 * x5 + 4)
    x7 = eps - np.where(x3, x2, x6)
    x8 = -6 * x0 * x7
    x9 = np.sin(phi)
    x10 = np.cos(phi)
    x11 = (1 / 2) * x9
    x12 = -0.8660254037844386 * x10 + x11
    x13 = -x12
    x14 = 0.8660254037844386 * x10 + x11
    root1 = _convex_root__n6_phi(
        x8, np.sqrt(np.maximum(0, x8)) / np.sqrt(x13**4 + x14**4 + x9**4), phi
    )
    x15 = root1
    x16 = x9**2
    x17 = x15 * x9
    x18 = x10 + x17
    x19 = 1 / np.sqrt(x16 + x18**2)
    x20 = x13**2
    x21 = x13 * x15
    x22 = 0.8660254037844386 * x9
    x23 = (1 / 2) * x10
    x24 = x22 + x23
    x25 = -x21 + x24
    x26 = 1 / np.sqrt(x20 + x25**2)
    x27 = x14**2
    x28 = x14 * x15
    x29 = -x22 + x23 + x28
    x30 = 1 / np.sqrt(x27 + x29**2)
    x31 = x10 * x9
    x32 = 0.38490017945975052 * x16
    x33 = x15 * x32 + 0.76980035891950105 * x31
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    x34 = x19 / (
        (0.62040323940139974 * _rt.hypot(x18, x9) + 0.62040323940139974) - 9.3870964576509492e-18
    )
    x35 = -x22 + x23
    x36 = x14 * x35
    x37 = 0.38490017945975052 * x27
    x38 = x15 * x37 + 0.76980035891950105 * x36
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    x39 = x30 / (
        (0.62040323940139974 * _rt.hypot(x14, x29) + 0.62040323940139974) - 9.3870964576509492e-18
    )
    x40 = x13 * x24
    x41 = 0.38490017945975052 * x20
    x42 = x15 * x41 - 0.76980035891950105 * x40
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    x43 = x26 / (
        (0.62040323940139974 * _rt.hypot(x12, x25) + 0.62040323940139974) - 9.3870964576509492e-18
    )
    x44 = -x32
    x45 = 0.62040323940139974 * x10 + 0.62040323940139974 * x17
    x46 = 2.598076211353316 * x34
    x47 = (1 / 2) * x33
    x48 = -x37
    x49 = 0.62040323940139974 * x28 + 0.62040323940139974 * x35
    x50 = 2.598076211353316 * x39
    x51 = (1 / 2) * x38
    x52 = -x41
    x53 = 0.62040323940139974 * x21 - 0.62040323940139974 * x24
    x54 = 2.598076211353316 * x43
    x55 = (1 / 2) * x42
    # hi + lo = 1.6118548977353128793 (the rounding of hi added back)
    return np.where(
        np.where(x3, np.greater_equal(eps, x2), np.greater_equal(eps, x6)),
        5.196152422706632 * r * x0 * x7,
        r
        * x15**2
        * (
            (
                2 * x47 * ((-x46 * (x44 + x45**2) + 1.6118548977353129) + 4.5009016678718252e-18)
                + 2 * x51 * ((-x50 * (x48 + x49**2) + 1.6118548977353129) + 4.5009016678718252e-18)
                + 2 * x55 * ((-x54 * (x52 + x53**2) + 1.6118548977353129) + 4.5009016678718252e-18)
            )
            ** 2
            + (
                1.2408064788027995 * x16 * x19
                + 1.2408064788027995 * x20 * x26
                + 1.2408064788027995 * x27 * x30
                - 2 * x31 * x33 * x34
                - 2 * x36 * x38 * x39
                + 2 * x40 * x42 * x43
            )
            ** 2
        ),
    )


def _stiffest_shear_modulus__n6_phidefault(eps, s0, r):
    # stiffest_shear_modulus, fixed: n = 6, phi = default; 114 operations, 26 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_modulus__n6_phidefault_body(eps, s0, r)


def _stiffest_shear_modulus__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = 1 / (eps + 1)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x1 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x2 = 0.2686424829558855 * x1
    x3 = np.greater(s0, 3.7224194364083982)
    x5 = deficit0
    x6 = -0.537284965911771 * x1 * (x5 - 2) / (13.856406460551018 * r + 2 * x5**2 - 6 * x5 + 4)
    x7 = eps - np.where(x3, x2, x6)
    x8 = -6 * x0 * x7
    root1 = _convex_root__n6(x8, 0.94280904158206336 * np.sqrt(np.maximum(0, x8)))
    x9 = root1
    x10 = x9**2
    x11 = 1 / np.sqrt(x10 + 1)
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    x12 = (x9 - 1.7320508075688772) - 1.0035084221806903e-16
    x13 = 1 / np.sqrt(x12**2 + 1)
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    x14 = (x9 + 1.7320508075688772) + 1.0035084221806903e-16
    x15 = 1 / np.sqrt(x14**2 + 1)
    x16 = 0.016037507477489603 * x9
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    x17 = x13 / (
        (0.31020161970069987 * _rt.hypot(1, x12) + 0.62040323940139974) - 9.3870964576509492e-18
    )
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    x18 = x15 / (
        (0.31020161970069987 * _rt.hypot(1, x14) + 0.62040323940139974) - 9.3870964576509492e-18
    )
    x19 = 0.31020161970069987 * x9
    # hi + lo = -0.53728496591177095978 (the rounding of hi added back)
    x20 = (x19 - 0.537284965911771) + 3.5507133598214609e-17
    x21 = 5.196152422706632 * x17
    x22 = 0.096225044864937631 * x9
    x23 = (1 / 2) * x22 - 1 / 6
    # hi + lo = 0.53728496591177095978 (the rounding of hi added back)
    x24 = (x19 + 0.537284965911771) - 3.5507133598214609e-17
    x25 = 5.196152422706632 * x18
    x26 = (1 / 2) * x22 + 1 / 6
    # hi + lo = -0.096225044864937627418 (the rounding of hi added back)
    # hi + lo = 1.6118548977353128793 (the rounding of hi added back)
    # hi + lo = -0.38490017945975050967 (the rounding of hi added back)
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    return np.where(
        np.where(x3, np.greater_equal(eps, x2), np.greater_equal(eps, x6)),
        5.196152422706632 * r * x0 * x7,
        r
        * x10
        * (
            (
                2
                * x23
                * (
                    (
                        -x21 * ((x20**2 - 0.096225044864937631) + 3.6768117486502478e-18)
                        + 1.6118548977353129
                    )
                    + 4.5009016678718252e-18
                )
                + 2
                * x26
                * (
                    (
                        -x25 * ((x24**2 - 0.096225044864937631) + 3.6768117486502478e-18)
                        + 1.6118548977353129
                    )
                    + 4.5009016678718252e-18
                )
                + 0.38490017945975052
                * x9
                * (
                    (
                        -2.598076211353316
                        * x11
                        * (
                            (0.38490017945975052 * x10 - 0.38490017945975052)
                            + 1.4707246994600991e-17
                        )
                        / (
                            (0.62040323940139974 * _rt.hypot(1, x9) + 0.62040323940139974)
                            - 9.3870964576509492e-18
                        )
                        + 1.6118548977353129
                    )
                    + 4.5009016678718252e-18
                )
            )
            ** 2
            + (
                1.2408064788027995 * x11
                + 0.62040323940139974 * x13
                + 0.62040323940139974 * x15
                - 10.392304845413264 * x17 * (1 / 18 - x16)
                - 10.392304845413264 * x18 * (x16 + 1 / 18)
            )
            ** 2
        ),
    )


def tensor_bulk_modulus(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Bulk modulus with the tilt held, in kappa_A A0 per current area.

    .. math::

        B = \frac{C_{11}}{4} + \frac{C_{12}}{2} + \frac{C_{22}}{4}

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
        Emitted for n in [4, 5, 6].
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
    K = (C11 + C22 + 2 C12)/4 of the stress-response tensor (= A d^2E/dA^2 at fixed tilt).

    A stress-response modulus (the Cauchy stress's response to an incremental strain of the
    pre-stressed state, as a mechanical test measures it), per unit current area. The cell
    follows the tissue (affine: the tilt stays at the state's theta*); the state is the
    ground-state cell under the isotropic pre-strain at its minimising tilt. See
    derive/physics/moduli.py for the definitions. With the tilt held, it differs from the
    tilt-relaxed bulk modulus on the floppy branch (there the tilt follows the strain); see
    relaxed_bulk_modulus.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - n = 4: ``eq:vm:tensor_bulk_modulus:n4``
    - n = 4, phi omitted: ``eq:vm:tensor_bulk_modulus:n4_phidefault``
    - n = 5: ``eq:vm:tensor_bulk_modulus:n5``
    - n = 5, phi omitted: ``eq:vm:tensor_bulk_modulus:n5_phidefault``
    - n = 6: ``eq:vm:tensor_bulk_modulus:n6``
    - n = 6, phi omitted: ``eq:vm:tensor_bulk_modulus:n6_phidefault``

    Paper: abstract, section III (finite elasticity); the paper's K is 2 K + sigma of the tilt-relaxed K.
    Derived in: derive.physics.moduli.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 4 and phi is None:
        return _rt.evaluate(_tensor_bulk_modulus__n4_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 5 and phi is None:
        return _rt.evaluate(_tensor_bulk_modulus__n5_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if n == 6 and phi is None:
        return _rt.evaluate(_tensor_bulk_modulus__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R))
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(_tensor_bulk_modulus__n4, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 5:
        return _rt.evaluate(_tensor_bulk_modulus__n5, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    if n == 6:
        return _rt.evaluate(_tensor_bulk_modulus__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI))
    raise ValueError(
        f"tensor_bulk_modulus: no closed form emitted for n = {n!r}; emitted: n=4; n=5; n=6"
    )


def _tensor_bulk_modulus__n4(eps, s0, r, phi):
    # tensor_bulk_modulus, fixed: n = 4; 87 operations, 24 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _tensor_bulk_modulus__n4_body(eps, s0, r, phi)


def _tensor_bulk_modulus__n4_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = eps + 1
    x1 = np.greater_equal(s0, 4)
    x5 = s0 - 4
    x7 = x0**2 * np.where(x1, 1, root0**2)
    x8 = 1 / (x0)
    x9 = (1 / 4) * s0 - 1
    x10 = deficit0
    x11 = -1 / 2 * x5 * (x10 - 2) / (16 * r + 2 * x10**2 - 6 * x10 + 4)
    x12 = np.where(x1, x9, x11)
    x13 = np.sin(phi)
    x14 = x13**2
    x15 = np.cos(phi)
    x16 = 4 * x8 * (-eps + x12)
    root1 = _convex_root__n4_phi(x16, np.sqrt(np.maximum(0, x16)) / np.sqrt(x13**4 + x15**4), phi)
    x17 = root1
    x18 = x13 * x17 + x15
    x19 = x18**2
    x20 = 1 / np.sqrt(x14 + x19)
    x21 = x15**2
    x22 = x13 - x15 * x17
    x23 = x22**2
    x24 = 1 / np.sqrt(x21 + x23)
    x25 = 2 * x14 * x20 + 2 * x21 * x24
    x26 = (1 / 4) * r
    x27 = x18**2 * x20 + x19 * x20 + x22**2 * x24 + x23 * x24
    return np.where(
        np.where(x1, np.greater_equal(eps, x9), np.greater_equal(eps, x11)),
        -r * x8 * (4 * eps - 4 * x12) + 4 * r + x7,
        (1 / 2) * r * x25 * x27 + x25**2 * x26 + x26 * x27**2 + x7,
    )


def _tensor_bulk_modulus__n4_phidefault(eps, s0, r):
    # tensor_bulk_modulus, fixed: n = 4, phi = default; 55 operations, 14 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _tensor_bulk_modulus__n4_phidefault_body(eps, s0, r)


def _tensor_bulk_modulus__n4_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = eps + 1
    x1 = np.greater_equal(s0, 4)
    x5 = s0 - 4
    x7 = x0**2 * np.where(x1, 1, root0**2)
    x8 = 1 / (x0)
    x9 = (1 / 4) * s0 - 1
    x10 = deficit0
    x11 = -1 / 2 * x5 * (x10 - 2) / (16 * r + 2 * x10**2 - 6 * x10 + 4)
    x12 = np.where(x1, x9, x11)
    x13 = 4 * x8 * (-eps + x12)
    root1 = _convex_root__n4(x13, np.sqrt(np.maximum(0, x13)))
    x14 = root1**2
    x15 = x14 + 1
    x16 = 1 / np.sqrt(x15)
    x17 = 2 * x14 * x16 + 2
    return np.where(
        np.where(x1, np.greater_equal(eps, x9), np.greater_equal(eps, x11)),
        -r * x8 * (4 * eps - 4 * x12) + 4 * r + x7,
        r * x16 * x17 + (1 / 4) * r * x17**2 + r / x15 + x7,
    )


def _tensor_bulk_modulus__n5(eps, s0, r, phi):
    # tensor_bulk_modulus, fixed: n = 5; 177 operations, 45 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _tensor_bulk_modulus__n5_body(eps, s0, r, phi)


def _tensor_bulk_modulus__n5_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = 3.6327126400268046 * r
    x1 = eps + 1
    x2 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x6 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x8 = x1**2 * np.where(x2, 1, root0**2)
    x9 = 1 / (x1)
    x10 = 0.26233393990019416 * x6
    x11 = deficit0
    x12 = (
        -0.52466787980038831 * x6 * (x11 - 2) / (14.530850560107218 * r + 2 * x11**2 - 6 * x11 + 4)
    )
    x13 = eps - np.where(x2, x10, x12)
    x14 = x13 * x9
    x15 = np.sin(phi)
    x16 = x15**2
    x17 = np.cos(phi)
    x19 = 0.95105651629515353 * x15
    x20 = 0.30901699437494745 * x17
    x21 = -x19 + x20
    x23 = 0.30901699437494745 * x15
    x24 = 0.95105651629515353 * x17 + x23
    x25 = x24**2
    x26 = 0.80901699437494745 * x15
    x27 = 0.58778525229247314 * x17 - x26
    x28 = x27**2
    x29 = 0.58778525229247314 * x15
    x30 = 0.80901699437494745 * x17
    x31 = x29 + x30
    x33 = -x29 + x30
    x35 = 0.58778525229247314 * x17 + x26
    x36 = x35**2
    x37 = 0.95105651629515353 * x17 - x23
    x38 = x37**2
    x39 = x19 + x20
    x43 = -5 * x13 * x9
    root1 = _convex_root__n5_phi(
        x43,
        np.sqrt(np.maximum(0, x43))
        / np.sqrt(
            (1 / 2) * x15**4
            + (1 / 2) * x24**4
            + (1 / 2) * x27**4
            + (1 / 2) * x35**4
            + (1 / 2) * x37**4
        ),
        phi,
    )
    x44 = root1
    x45 = x15 * x44
    x46 = 1 / np.sqrt(x16 + (x17 + x45) ** 2)
    x47 = 1 / np.sqrt(x28 + (x27 * x44 - x31) ** 2)
    x48 = 1 / np.sqrt(x38 + (x37 * x44 - x39) ** 2)
    x49 = x24 * x44
    x50 = 1 / np.sqrt(x25 + (-x19 + x20 + x49) ** 2)
    x51 = x35 * x44
    x52 = 1 / np.sqrt(x36 + (-x29 + x30 + x51) ** 2)
    x53 = (
        0.76238705550677388 * x16 * x46
        + 0.76238705550677388 * x25 * x50
        + 0.76238705550677388 * x28 * x47
        + 0.76238705550677388 * x36 * x52
        + 0.76238705550677388 * x38 * x48
    )
    x54 = (1 / 4) * r
    x55 = (
        1.3116696995009707 * x46 * (0.76238705550677388 * x17 + 0.76238705550677388 * x45) ** 2
        + 1.3116696995009707
        * x47
        * (0.76238705550677388 * x27 * x44 - 0.76238705550677388 * x31) ** 2
        + 1.3116696995009707
        * x48
        * (-0.76238705550677388 * x37 * x44 + 0.76238705550677388 * x39) ** 2
        + 1.3116696995009707 * x50 * (0.76238705550677388 * x21 + 0.76238705550677388 * x49) ** 2
        + 1.3116696995009707 * x52 * (-0.76238705550677388 * x33 - 0.76238705550677388 * x51) ** 2
    )
    return np.where(
        np.where(x2, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        -x0 * x14 + x0 + x8,
        (1 / 2) * r * x53 * x55 + x53**2 * x54 + x54 * x55**2 + x8,
    )


def _tensor_bulk_modulus__n5_phidefault(eps, s0, r):
    # tensor_bulk_modulus, fixed: n = 5, phi = default; 109 operations, 23 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _tensor_bulk_modulus__n5_phidefault_body(eps, s0, r)


def _tensor_bulk_modulus__n5_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = 3.6327126400268046 * r
    x1 = eps + 1
    x2 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x6 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x8 = x1**2 * np.where(x2, 1, root0**2)
    x9 = 1 / (x1)
    x10 = 0.26233393990019416 * x6
    x11 = deficit0
    x12 = (
        -0.52466787980038831 * x6 * (x11 - 2) / (14.530850560107218 * r + 2 * x11**2 - 6 * x11 + 4)
    )
    x13 = eps - np.where(x2, x10, x12)
    x14 = -5 * x13 * x9
    root1 = _convex_root__n5(x14, 1.0327955589886446 * np.sqrt(np.maximum(0, x14)))
    x15 = root1
    x16 = x15**2
    x17 = 0.76238705550677388 / np.sqrt(x16 + 1)
    # hi + lo = -3.0776835371752534026 (the rounding of hi added back)
    x18 = 1 / np.sqrt(((x15 - 3.0776835371752536) + 1.5604510480123677e-16) ** 2 + 1)
    # hi + lo = -0.72654252800536088590 (the rounding of hi added back)
    x19 = 1 / np.sqrt(((x15 - 0.7265425280053609) + 1.3283798985961028e-17) ** 2 + 1)
    # hi + lo = 0.72654252800536088590 (the rounding of hi added back)
    x20 = 1 / np.sqrt(((x15 + 0.7265425280053609) - 1.3283798985961028e-17) ** 2 + 1)
    # hi + lo = 3.0776835371752534026 (the rounding of hi added back)
    x21 = 1 / np.sqrt(((x15 + 3.0776835371752536) - 1.5604510480123677e-16) ** 2 + 1)
    x22 = (
        x17
        + 0.23559055644306948 * x18
        + 0.61678408419645636 * x19
        + 0.61678408419645636 * x20
        + 0.23559055644306948 * x21
    )
    x23 = (1 / 4) * r
    x24 = 0.61678408419645636 * x15
    x25 = 0.23559055644306948 * x15
    # hi + lo = -0.72507317707879223825 (the rounding of hi added back)
    # hi + lo = 0.44811986776556479729 (the rounding of hi added back)
    # hi + lo = -0.44811986776556479729 (the rounding of hi added back)
    # hi + lo = 0.72507317707879223825 (the rounding of hi added back)
    x26 = (
        x16 * x17
        + 4.2446523116118637 * x18 * ((x25 - 0.72507317707879226) + 2.5401656102459546e-17) ** 2
        + 1.6213129126099219 * x19 * ((-x24 + 0.44811986776556478) + 1.4000142741478882e-17) ** 2
        + 1.6213129126099219 * x20 * ((-x24 - 0.44811986776556478) - 1.4000142741478882e-17) ** 2
        + 4.2446523116118637 * x21 * ((x25 + 0.72507317707879226) - 2.5401656102459546e-17) ** 2
    )
    return np.where(
        np.where(x2, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        -x0 * x13 * x9 + x0 + x8,
        (1 / 2) * r * x22 * x26 + x22**2 * x23 + x23 * x26**2 + x8,
    )


def _tensor_bulk_modulus__n6(eps, s0, r, phi):
    # tensor_bulk_modulus, fixed: n = 6; 123 operations, 39 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _tensor_bulk_modulus__n6_body(eps, s0, r, phi)


def _tensor_bulk_modulus__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = 3.4641016151377544 * r
    x1 = eps + 1
    x2 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x6 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x8 = x1**2 * np.where(x2, 1, root0**2)
    x9 = 1 / (x1)
    x10 = 0.2686424829558855 * x6
    x11 = deficit0
    x12 = -0.537284965911771 * x6 * (x11 - 2) / (13.856406460551018 * r + 2 * x11**2 - 6 * x11 + 4)
    x13 = eps - np.where(x2, x10, x12)
    x14 = x13 * x9
    x15 = np.sin(phi)
    x16 = x15**2
    x17 = np.cos(phi)
    x19 = 0.8660254037844386 * x15
    x20 = (1 / 2) * x17
    x21 = -x19 + x20
    x23 = (1 / 2) * x15
    x24 = 0.8660254037844386 * x17 + x23
    x25 = x24**2
    x26 = 0.8660254037844386 * x17 - x23
    x27 = x26**2
    x28 = x19 + x20
    x32 = -6 * x13 * x9
    root1 = _convex_root__n6_phi(
        x32, np.sqrt(np.maximum(0, x32)) / np.sqrt(x15**4 + x24**4 + x26**4), phi
    )
    x33 = root1
    x34 = x15 * x33
    x35 = 1 / np.sqrt(x16 + (x17 + x34) ** 2)
    x36 = 1 / np.sqrt(x27 + (x26 * x33 - x28) ** 2)
    x37 = x24 * x33
    x38 = 1 / np.sqrt(x25 + (-x19 + x20 + x37) ** 2)
    x39 = (
        1.2408064788027995 * x16 * x35
        + 1.2408064788027995 * x25 * x38
        + 1.2408064788027995 * x27 * x36
    )
    x40 = (1 / 4) * r
    x41 = 0.62040323940139974 * x17 + 0.62040323940139974 * x34
    x42 = 1.6118548977353129 * x35
    x43 = 0.62040323940139974 * x26 * x33 - 0.62040323940139974 * x28
    x44 = 1.6118548977353129 * x36
    x45 = 0.62040323940139974 * x21 + 0.62040323940139974 * x37
    x46 = 1.6118548977353129 * x38
    x47 = 2 * x41**2 * x42 + 2 * x43**2 * x44 + 2 * x45**2 * x46
    return np.where(
        np.where(x2, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        -x0 * x14 + x0 + x8,
        (1 / 2) * r * x39 * x47 + x39**2 * x40 + x40 * x47**2 + x8,
    )


def _tensor_bulk_modulus__n6_phidefault(eps, s0, r):
    # tensor_bulk_modulus, fixed: n = 6, phi = default; 83 operations, 24 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _tensor_bulk_modulus__n6_phidefault_body(eps, s0, r)


def _tensor_bulk_modulus__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = 3.4641016151377544 * r
    x1 = eps + 1
    x2 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x6 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x8 = x1**2 * np.where(x2, 1, root0**2)
    x9 = 1 / (x1)
    x10 = 0.2686424829558855 * x6
    x11 = deficit0
    x12 = -0.537284965911771 * x6 * (x11 - 2) / (13.856406460551018 * r + 2 * x11**2 - 6 * x11 + 4)
    x13 = eps - np.where(x2, x10, x12)
    x14 = -6 * x13 * x9
    root1 = _convex_root__n6(x14, 0.94280904158206336 * np.sqrt(np.maximum(0, x14)))
    x15 = root1
    x16 = x15**2
    x17 = 1.2408064788027995 / np.sqrt(x16 + 1)
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    x18 = 1 / np.sqrt(((x15 - 1.7320508075688772) - 1.0035084221806903e-16) ** 2 + 1)
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    x19 = 1 / np.sqrt(((x15 + 1.7320508075688772) + 1.0035084221806903e-16) ** 2 + 1)
    x20 = x17 + 0.62040323940139974 * x18 + 0.62040323940139974 * x19
    x21 = (1 / 4) * r
    x22 = 0.31020161970069987 * x15
    # hi + lo = -0.53728496591177095978 (the rounding of hi added back)
    x23 = (x22 - 0.537284965911771) + 3.5507133598214609e-17
    x24 = 3.2237097954706257 * x18
    # hi + lo = 0.53728496591177095978 (the rounding of hi added back)
    x25 = (x22 + 0.537284965911771) - 3.5507133598214609e-17
    x26 = 3.2237097954706257 * x19
    x27 = x16 * x17 + 2 * x23**2 * x24 + 2 * x25**2 * x26
    return np.where(
        np.where(x2, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        -x0 * x13 * x9 + x0 + x8,
        (1 / 2) * r * x20 * x27 + x20**2 * x21 + x21 * x27**2 + x8,
    )


def transverse_simple_shear_modulus(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Simple-shear modulus across the shear axis, in kappa_A A0 per current area.

    .. math::

        \mu_{yx} = \partial_{\gamma}^{2} W_{yx}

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
        Emitted for n in [4, 5, 6].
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
    d^2 W/dg^2 for H = g e_y e_x^T (displacement along y, across the shear axis).

    A stress-response modulus (the Cauchy stress's response to an incremental strain of the
    pre-stressed state, as a mechanical test measures it), per unit current area. The cell
    follows the tissue (affine: the tilt stays at the state's theta*); the state is the
    ground-state cell under the isotropic pre-strain at its minimising tilt. See
    derive/physics/moduli.py for the definitions.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - n = 4: ``eq:vm:transverse_simple_shear_modulus:n4``
    - n = 4, phi omitted: ``eq:vm:transverse_simple_shear_modulus:n4_phidefault``
    - n = 5: ``eq:vm:transverse_simple_shear_modulus:n5``
    - n = 5, phi omitted: ``eq:vm:transverse_simple_shear_modulus:n5_phidefault``
    - n = 6: ``eq:vm:transverse_simple_shear_modulus:n6``
    - n = 6, phi omitted: ``eq:vm:transverse_simple_shear_modulus:n6_phidefault``

    Paper: abstract (shear modulus under finite strain).
    Derived in: derive.physics.moduli.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 4 and phi is None:
        return _rt.evaluate(
            _transverse_simple_shear_modulus__n4_phidefault, (eps, s0, r), (_EPS, _S0, _R)
        )
    if n == 5 and phi is None:
        return _rt.evaluate(
            _transverse_simple_shear_modulus__n5_phidefault, (eps, s0, r), (_EPS, _S0, _R)
        )
    if n == 6 and phi is None:
        return _rt.evaluate(
            _transverse_simple_shear_modulus__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R)
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(
            _transverse_simple_shear_modulus__n4, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI)
        )
    if n == 5:
        return _rt.evaluate(
            _transverse_simple_shear_modulus__n5, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI)
        )
    if n == 6:
        return _rt.evaluate(
            _transverse_simple_shear_modulus__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI)
        )
    raise ValueError(
        f"transverse_simple_shear_modulus: no closed form emitted for n = {n!r}; "
        f"emitted: n=4; n=5; n=6"
    )


def _transverse_simple_shear_modulus__n4(eps, s0, r, phi):
    # transverse_simple_shear_modulus, fixed: n = 4; 80 operations, 22 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _transverse_simple_shear_modulus__n4_body(eps, s0, r, phi)


def _transverse_simple_shear_modulus__n4_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = 1 / (eps + 1)
    x1 = np.sin(phi)
    x2 = x1 - 1
    x3 = x1 + 1
    x4 = np.cos(phi)
    x5 = x4**2
    x6 = x4 - 1
    x7 = x4 + 1
    x8 = x1**2
    x9 = (1 / 4) * s0 - 1
    x10 = np.greater_equal(s0, 4)
    x11 = s0 - 4
    x13 = deficit0
    x14 = -1 / 2 * x11 * (x13 - 2) / (16 * r + 2 * x13**2 - 6 * x13 + 4)
    x15 = np.where(x10, x9, x14)
    x16 = 4 * x0 * (-eps + x15)
    root1 = _convex_root__n4_phi(x16, np.sqrt(np.maximum(0, x16)) / np.sqrt(x1**4 + x4**4), phi)
    x17 = root1
    x18 = x1 * x17 + x4
    x19 = 1 / np.sqrt(x18**2 + x8)
    x20 = x1 - x17 * x4
    x21 = -x20
    x22 = 1 / np.sqrt(x21**2 + x5)
    return np.where(
        np.where(x10, np.greater_equal(eps, x9), np.greater_equal(eps, x14)),
        r * x0 * (4 * eps - 4 * x15) * (-2 * x2 * x3 * x5 - 2 * x6 * x7 * x8),
        r * (2 * x1 * x18 * x19 - x20 * x22 * x4 + x21 * x22 * x4) ** 2,
    )


def _transverse_simple_shear_modulus__n4_phidefault(eps, s0, r):
    # transverse_simple_shear_modulus, fixed: n = 4, phi = default; 37 operations, 10 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _transverse_simple_shear_modulus__n4_phidefault_body(eps, s0, r)


def _transverse_simple_shear_modulus__n4_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = 1 / (eps + 1)
    x1 = (1 / 4) * s0 - 1
    x2 = np.greater_equal(s0, 4)
    x3 = s0 - 4
    x4 = 2 * r
    x5 = deficit0
    x6 = -1 / 2 * x3 * (x5 - 2) / (16 * r + 2 * x5**2 - 6 * x5 + 4)
    x7 = np.where(x2, x1, x6)
    x8 = 4 * x0 * (-eps + x7)
    root1 = _convex_root__n4(x8, np.sqrt(np.maximum(0, x8)))
    x9 = root1**2
    return np.where(
        np.where(x2, np.greater_equal(eps, x1), np.greater_equal(eps, x6)),
        x0 * x4 * (4 * eps - 4 * x7),
        4 * r * x9 / (x9 + 1),
    )


def _transverse_simple_shear_modulus__n5(eps, s0, r, phi):
    # transverse_simple_shear_modulus, fixed: n = 5; 197 operations, 32 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _transverse_simple_shear_modulus__n5_body(eps, s0, r, phi)


def _transverse_simple_shear_modulus__n5_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = np.cos(phi)
    x1 = np.sin(phi)
    x2 = 0.76238705550677388 * x1
    x3 = 0.95105651629515353 * x1
    x4 = 0.30901699437494745 * x0
    x5 = -x3 + x4
    x6 = 0.30901699437494745 * x1
    x7 = 0.95105651629515353 * x0 + x6
    x8 = 0.80901699437494745 * x1
    x9 = 0.58778525229247314 * x0 - x8
    x10 = 0.58778525229247314 * x1
    x11 = 0.80901699437494745 * x0
    x12 = x10 + x11
    x13 = -x10 + x11
    x14 = 0.58778525229247314 * x0 + x8
    x15 = 0.95105651629515353 * x0 - x6
    x16 = x3 + x4
    x17 = 1 / (eps + 1)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x18 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x19 = 0.26233393990019416 * x18
    x20 = np.greater(s0, 3.8119352775338693)
    x22 = deficit0
    x23 = (
        -0.52466787980038831 * x18 * (x22 - 2) / (14.530850560107218 * r + 2 * x22**2 - 6 * x22 + 4)
    )
    x24 = eps - np.where(x20, x19, x23)
    x25 = 0.76238705550677388 * x15
    x26 = 0.76238705550677388 * x14
    x27 = 0.76238705550677388 * x9
    x28 = 0.76238705550677388 * x7
    x29 = -5 * x17 * x24
    root1 = _convex_root__n5_phi(
        x29,
        np.sqrt(np.maximum(0, x29))
        / np.sqrt(
            (1 / 2) * x1**4
            + (1 / 2) * x14**4
            + (1 / 2) * x15**4
            + (1 / 2) * x7**4
            + (1 / 2) * x9**4
        ),
        phi,
    )
    x30 = root1
    x31 = x30 * x7
    x32 = x14 * x30
    # hi + lo = -0.76238705550677387450 (the rounding of hi added back)
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    return np.where(
        np.where(x20, np.greater_equal(eps, x19), np.greater_equal(eps, x23)),
        3.8119352775338693
        * r
        * x17
        * x24
        * (
            -1.3116696995009707
            * x0**2
            * ((x2 - 0.76238705550677388) + 6.2879948304067507e-18)
            * ((x2 + 0.76238705550677388) - 6.2879948304067507e-18)
            - 1.3116696995009707
            * x12**2
            * ((x27 - 0.76238705550677388) + 6.2879948304067507e-18)
            * ((x27 + 0.76238705550677388) - 6.2879948304067507e-18)
            - 1.3116696995009707
            * x13**2
            * ((-x26 + 0.76238705550677388) - 6.2879948304067507e-18)
            * ((-x26 - 0.76238705550677388) + 6.2879948304067507e-18)
            - 1.3116696995009707
            * x16**2
            * ((-x25 + 0.76238705550677388) - 6.2879948304067507e-18)
            * ((-x25 - 0.76238705550677388) + 6.2879948304067507e-18)
            - 1.3116696995009707
            * x5**2
            * ((x28 - 0.76238705550677388) + 6.2879948304067507e-18)
            * ((x28 + 0.76238705550677388) - 6.2879948304067507e-18)
        )
        + r
        * (
            x0 * x2
            - 0.76238705550677388 * x12 * x9
            + 0.76238705550677388 * x13 * x14
            - 0.76238705550677388 * x15 * x16
            + 0.76238705550677388 * x5 * x7
        )
        ** 2,
        r
        * (
            x1 * (0.76238705550677388 * x0 + x2 * x30) / np.sqrt(x1**2 + (x0 + x1 * x30) ** 2)
            - x14
            * (-0.76238705550677388 * x13 - 0.76238705550677388 * x32)
            / np.sqrt(x14**2 + (-x10 + x11 + x32) ** 2)
            - x15
            * (-0.76238705550677388 * x15 * x30 + 0.76238705550677388 * x16)
            / np.sqrt(x15**2 + (x15 * x30 - x16) ** 2)
            + x7
            * (0.76238705550677388 * x31 + 0.76238705550677388 * x5)
            / np.sqrt(x7**2 + (-x3 + x31 + x4) ** 2)
            + x9
            * (-0.76238705550677388 * x12 + 0.76238705550677388 * x30 * x9)
            / np.sqrt(x9**2 + (-x12 + x30 * x9) ** 2)
        )
        ** 2,
    )


def _transverse_simple_shear_modulus__n5_phidefault(eps, s0, r):
    # transverse_simple_shear_modulus, fixed: n = 5, phi = default; 76 operations, 11 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _transverse_simple_shear_modulus__n5_phidefault_body(eps, s0, r)


def _transverse_simple_shear_modulus__n5_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = 1 / (eps + 1)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x1 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x2 = 0.26233393990019416 * x1
    x3 = np.greater(s0, 3.8119352775338693)
    x5 = deficit0
    x6 = -0.52466787980038831 * x1 * (x5 - 2) / (14.530850560107218 * r + 2 * x5**2 - 6 * x5 + 4)
    x7 = eps - np.where(x3, x2, x6)
    x8 = -5 * x0 * x7
    root1 = _convex_root__n5(x8, 1.0327955589886446 * np.sqrt(np.maximum(0, x8)))
    x9 = root1
    x10 = 0.23559055644306948 * x9
    x11 = 0.61678408419645636 * x9
    # hi + lo = 0.44811986776556479729 (the rounding of hi added back)
    # hi + lo = -0.72654252800536088590 (the rounding of hi added back)
    # hi + lo = -0.72507317707879223825 (the rounding of hi added back)
    # hi + lo = -3.0776835371752534026 (the rounding of hi added back)
    # hi + lo = 0.72507317707879223825 (the rounding of hi added back)
    # hi + lo = 3.0776835371752534026 (the rounding of hi added back)
    # hi + lo = -0.44811986776556479729 (the rounding of hi added back)
    # hi + lo = 0.72654252800536088590 (the rounding of hi added back)
    return np.where(
        np.where(x3, np.greater_equal(eps, x2), np.greater_equal(eps, x6)),
        5.4490689600402069 * r * x0 * x7,
        r
        * (
            0.76238705550677388 * x9 / np.sqrt(x9**2 + 1)
            - 1.0
            * ((-x11 + 0.44811986776556478) + 1.4000142741478882e-17)
            / np.sqrt(((x9 - 0.7265425280053609) + 1.3283798985961028e-17) ** 2 + 1)
            + ((x10 - 0.72507317707879226) + 2.5401656102459546e-17)
            / np.sqrt(((x9 - 3.0776835371752536) + 1.5604510480123677e-16) ** 2 + 1)
            + ((x10 + 0.72507317707879226) - 2.5401656102459546e-17)
            / np.sqrt(((x9 + 3.0776835371752536) - 1.5604510480123677e-16) ** 2 + 1)
            - 1.0
            * ((-x11 - 0.44811986776556478) - 1.4000142741478882e-17)
            / np.sqrt(((x9 + 0.7265425280053609) - 1.3283798985961028e-17) ** 2 + 1)
        )
        ** 2,
    )


def _transverse_simple_shear_modulus__n6(eps, s0, r, phi):
    # transverse_simple_shear_modulus, fixed: n = 6; 133 operations, 37 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _transverse_simple_shear_modulus__n6_body(eps, s0, r, phi)


def _transverse_simple_shear_modulus__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = np.sin(phi)
    x1 = np.cos(phi)
    x2 = 0.8660254037844386 * x0
    x3 = (1 / 2) * x1
    x4 = -x2 + x3
    x5 = (1 / 2) * x0
    x6 = 0.8660254037844386 * x1 + x5
    x7 = 0.8660254037844386 * x1 - x5
    x8 = x2 + x3
    x9 = 1 / (eps + 1)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x10 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x11 = 0.2686424829558855 * x10
    x12 = np.greater(s0, 3.7224194364083982)
    x14 = deficit0
    x15 = -0.537284965911771 * x10 * (x14 - 2) / (13.856406460551018 * r + 2 * x14**2 - 6 * x14 + 4)
    x16 = eps - np.where(x12, x11, x15)
    x17 = x1**2
    x18 = 0.62040323940139974 * x0
    # hi + lo = -0.62040323940139973263 (the rounding of hi added back)
    x19 = (x18 - 0.62040323940139974) + 9.3870964576509492e-18
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    x20 = (x18 + 0.62040323940139974) - 9.3870964576509492e-18
    x21 = x8**2
    x22 = 0.62040323940139974 * x7
    # hi + lo = -0.62040323940139973263 (the rounding of hi added back)
    x23 = (x22 - 0.62040323940139974) + 9.3870964576509492e-18
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    x24 = (x22 + 0.62040323940139974) - 9.3870964576509492e-18
    x25 = x4**2
    x26 = 0.62040323940139974 * x6
    # hi + lo = -0.62040323940139973263 (the rounding of hi added back)
    x27 = (x26 - 0.62040323940139974) + 9.3870964576509492e-18
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    x28 = (x26 + 0.62040323940139974) - 9.3870964576509492e-18
    x29 = -6 * x16 * x9
    root1 = _convex_root__n6_phi(
        x29, np.sqrt(np.maximum(0, x29)) / np.sqrt(x0**4 + x6**4 + x7**4), phi
    )
    x30 = root1
    x31 = 0.62040323940139974 * x1 + x18 * x30
    x32 = 1 / np.sqrt(x0**2 + (x0 * x30 + x1) ** 2)
    x33 = 0.62040323940139974 * x30 * x7 - 0.62040323940139974 * x8
    x34 = 1 / np.sqrt(x7**2 + (x30 * x7 - x8) ** 2)
    x35 = x30 * x6
    x36 = 0.62040323940139974 * x35 + 0.62040323940139974 * x4
    x37 = 1 / np.sqrt(x6**2 + (-x2 + x3 + x35) ** 2)
    return np.where(
        np.where(x12, np.greater_equal(eps, x11), np.greater_equal(eps, x15)),
        3.7224194364083982
        * r
        * x16
        * x9
        * (
            -3.2237097954706257 * x17 * x19 * x20
            - 3.2237097954706257 * x21 * x23 * x24
            - 3.2237097954706257 * x25 * x27 * x28
        )
        + r
        * (
            1.2408064788027995 * x0 * x1
            + 1.2408064788027995 * x4 * x6
            - 1.2408064788027995 * x7 * x8
        )
        ** 2,
        r * (2 * x0 * x31 * x32 + 2 * x33 * x34 * x7 + 2 * x36 * x37 * x6) ** 2,
    )


def _transverse_simple_shear_modulus__n6_phidefault(eps, s0, r):
    # transverse_simple_shear_modulus, fixed: n = 6, phi = default; 60 operations, 14 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _transverse_simple_shear_modulus__n6_phidefault_body(eps, s0, r)


def _transverse_simple_shear_modulus__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = 1 / (eps + 1)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x1 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x2 = 0.2686424829558855 * x1
    x3 = np.greater(s0, 3.7224194364083982)
    x5 = deficit0
    x6 = -0.537284965911771 * x1 * (x5 - 2) / (13.856406460551018 * r + 2 * x5**2 - 6 * x5 + 4)
    x7 = eps - np.where(x3, x2, x6)
    x8 = -6 * x0 * x7
    root1 = _convex_root__n6(x8, 0.94280904158206336 * np.sqrt(np.maximum(0, x8)))
    x9 = root1
    x10 = 0.31020161970069987 * x9
    # hi + lo = -0.53728496591177095978 (the rounding of hi added back)
    x11 = (x10 - 0.537284965911771) + 3.5507133598214609e-17
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    x12 = 1 / np.sqrt(((x9 - 1.7320508075688772) - 1.0035084221806903e-16) ** 2 + 1)
    # hi + lo = 0.53728496591177095978 (the rounding of hi added back)
    x13 = (x10 + 0.537284965911771) - 3.5507133598214609e-17
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    x14 = 1 / np.sqrt(((x9 + 1.7320508075688772) + 1.0035084221806903e-16) ** 2 + 1)
    return np.where(
        np.where(x3, np.greater_equal(eps, x2), np.greater_equal(eps, x6)),
        5.196152422706632 * r * x0 * x7,
        r * (2 * x11 * x12 + 2 * x13 * x14 + 1.2408064788027995 * x9 / np.sqrt(x9**2 + 1)) ** 2,
    )


def youngs_modulus(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Young's modulus of uniaxial stress along x, in kappa_A A0 per current area.

    .. math::

        E_{\mathrm{Y}} = \frac{C_{11} \left(C_{22} C_{33} - C_{23}^{2}\right) - C_{12}
        \left(C_{12} C_{33} - C_{13} C_{23}\right) + C_{13} \left(C_{12} C_{23} - C_{13}
        C_{22}\right)}{C_{22} C_{33} - C_{23}^{2}}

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
        Emitted for n in [4, 5, 6].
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
        Also where r is not > 0 (at r = 0 the cell has no shear stiffness: Young's modulus
        vanishes and Poisson's ratio has no value).
        Also where 1e100 - r is not > 0 (r must be at most 1e100: the compliance's minors,
        of order r^3, overflow beyond).
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    1/S11 with S = C^-1 the compliance of the stress-response tensor.

    A stress-response modulus (the Cauchy stress's response to an incremental strain of the
    pre-stressed state, as a mechanical test measures it), per unit current area. The cell
    follows the tissue (affine: the tilt stays at the state's theta*); the state is the
    ground-state cell under the isotropic pre-strain at its minimising tilt. See
    derive/physics/moduli.py for the definitions. For an isotropic tensor 4 K mu/(K + mu).
    Below eps* the tilted cell has a pure shear of zero cost, which uniaxial stress along x
    excites: 0.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - n = 4: ``eq:vm:youngs_modulus:n4``
    - n = 4, phi omitted: ``eq:vm:youngs_modulus:n4_phidefault``
    - n = 5: ``eq:vm:youngs_modulus:n5``
    - n = 5, phi omitted: ``eq:vm:youngs_modulus:n5_phidefault``
    - n = 6: ``eq:vm:youngs_modulus:n6``
    - n = 6, phi omitted: ``eq:vm:youngs_modulus:n6_phidefault``

    Paper: section II (Young's modulus, StaddonHernandez).
    Derived in: derive.physics.moduli.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if phi is not None:
        phi = _PHI.convert(phi)
    requires = (
        _rt.Check(
            lambda r: r,
            ("r",),
            0.0,
            "r",
            "at r = 0 the cell has no shear stiffness: Young's modulus vanishes and Poisson's ratio has no value",
        ),
        _rt.Check(
            lambda r: (
                10000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000
                - r
            ),
            ("r",),
            0.0,
            "1e100 - r",
            "r must be at most 1e100: the compliance's minors, of order r^3, overflow beyond",
        ),
    )
    if n == 4 and phi is None:
        return _rt.evaluate(
            _youngs_modulus__n4_phidefault, (eps, s0, r), (_EPS, _S0, _R), checks=requires
        )
    if n == 5 and phi is None:
        return _rt.evaluate(
            _youngs_modulus__n5_phidefault, (eps, s0, r), (_EPS, _S0, _R), checks=requires
        )
    if n == 6 and phi is None:
        return _rt.evaluate(
            _youngs_modulus__n6_phidefault, (eps, s0, r), (_EPS, _S0, _R), checks=requires
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(
            _youngs_modulus__n4, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI), checks=requires
        )
    if n == 5:
        return _rt.evaluate(
            _youngs_modulus__n5, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI), checks=requires
        )
    if n == 6:
        return _rt.evaluate(
            _youngs_modulus__n6, (eps, s0, r, phi), (_EPS, _S0, _R, _PHI), checks=requires
        )
    raise ValueError(
        f"youngs_modulus: no closed form emitted for n = {n!r}; emitted: n=4; n=5; n=6"
    )


def _youngs_modulus__n4(eps, s0, r, phi):
    # youngs_modulus, fixed: n = 4; 117 operations, 40 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _youngs_modulus__n4_body(eps, s0, r, phi)


def _youngs_modulus__n4_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = eps + 1
    x1 = 1 / (x0)
    x2 = (1 / 4) * s0 - 1
    x3 = np.greater_equal(s0, 4)
    x4 = s0 - 4
    x9 = deficit0
    x10 = 16 * r
    x11 = -1 / 2 * x4 * (x9 - 2) / (x10 + 2 * x9**2 - 6 * x9 + 4)
    x12 = 4 * eps - 4 * np.where(x3, x2, x11)
    x13 = x1 * x12
    x14 = r * x13
    x15 = 4 * x14
    x16 = np.sin(phi)
    x17 = x16**2
    x18 = np.cos(phi)
    x19 = x18**2
    x20 = (x17 + x19) ** (-3 / 2)
    x21 = x10 * x13
    x22 = x15 + x17 * x19 * x20 * x21
    x23 = x16 + x18
    x24 = x16 - x18
    x25 = -x24
    x26 = (1 / 2) * x16 * x18 * x20
    x27 = -x23
    x28 = (
        -1 / 2 * x16 * x18 * x20 * x23 * x25
        - 1 / 2 * x16 * x18 * x20 * x24 * x27
        + x23 * x24 * x26
        + x25 * x26 * x27
    )
    x29 = -x14 * x28
    x30 = x14 * x28 + x29
    x31 = x30**2
    x32 = r * x1 * x12 * x28 - x29
    x33 = x32**2
    x34 = x25**2
    x35 = (1 / 4) * x20
    x36 = x23**2 * x35
    x37 = x24**2
    x38 = x27**2 * x35
    x39 = x34 * x36 + x34 * x38 + x36 * x37 + x37 * x38
    x40 = x14 * x39 + x14
    x41 = x22 * x40
    x42 = 4 * x0**2 * np.where(x3, 1, root0**2) - x15
    x43 = -x33 + x41
    return np.where(
        np.where(x3, np.greater_equal(eps, x2), np.greater_equal(eps, x11)),
        (r * (-16 * x33 + 16 * x41) - x22 * x31 + x42 * x43)
        / (r * (x21 * x39 + x21) + 2 * x30 * x32 - x31 + x40 * x42 + x43),
        0,
    )


def _youngs_modulus__n4_phidefault(eps, s0, r):
    # youngs_modulus, fixed: n = 4, phi = default; 49 operations, 14 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _youngs_modulus__n4_phidefault_body(eps, s0, r)


def _youngs_modulus__n4_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = eps + 1
    x1 = x0**2
    x2 = (1 / 4) * s0 - 1
    x3 = np.greater_equal(s0, 4)
    x4 = s0 - 4
    x6 = 2 * r
    x9 = deficit0
    x10 = -1 / 2 * x4 * (x9 - 2) / (16 * r + 2 * x9**2 - 6 * x9 + 4)
    x11 = 4 * eps - 4 * np.where(x3, x2, x10)
    x12 = x11**2 / x1
    x13 = x11 / x0
    x14 = -4 * r * x13 + 4 * x1 * np.where(x3, 1, root0**2)
    x15 = r**2
    x16 = 8 * x12 * x15
    return np.where(
        np.where(x3, np.greater_equal(eps, x2), np.greater_equal(eps, x10)),
        (128 * r**3 * x12 + x14 * x16) / (x13 * x14 * x6 + 32 * x13 * x15 + x16),
        0,
    )


def _youngs_modulus__n5(eps, s0, r, phi):
    # youngs_modulus, fixed: n = 5; 227 operations, 72 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _youngs_modulus__n5_body(eps, s0, r, phi)


def _youngs_modulus__n5_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = 14.530850560107218 * r
    x1 = eps + 1
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x2 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x3 = 0.26233393990019416 * x2
    x4 = np.greater(s0, 3.8119352775338693)
    x9 = deficit0
    x10 = -0.52466787980038831 * x2 * (x9 - 2) / (x0 + 2 * x9**2 - 6 * x9 + 4)
    x11 = (eps - np.where(x4, x3, x10)) / x1
    x12 = x0 * x11
    x13 = np.sin(phi)
    x14 = x13**2
    x15 = np.cos(phi)
    x16 = x15**2
    x17 = (0.58123402240428867 * x14 + 0.58123402240428867 * x16) ** (-3 / 2)
    x18 = 0.95105651629515353 * x13
    x19 = 0.30901699437494745 * x15 - x18
    x20 = x19**2
    x21 = 0.30901699437494745 * x13
    x22 = 0.95105651629515353 * x15 + x21
    x23 = x22**2
    x24 = (0.58123402240428867 * x20 + 0.58123402240428867 * x23) ** (-3 / 2)
    x25 = 0.80901699437494745 * x13
    x26 = 0.58778525229247314 * x15 - x25
    x27 = x26**2
    x28 = 0.58778525229247314 * x13
    x29 = 0.80901699437494745 * x15 + x28
    x30 = x29**2
    x31 = (0.58123402240428867 * x27 + 0.58123402240428867 * x30) ** (-3 / 2)
    x32 = 0.80901699437494745 * x15 - x28
    x33 = x32**2
    x34 = 0.58778525229247314 * x15 + x25
    x35 = x34**2
    x36 = (0.58123402240428867 * x33 + 0.58123402240428867 * x35) ** (-3 / 2)
    x37 = 0.95105651629515353 * x15 - x21
    x38 = x37**2
    x39 = 0.30901699437494745 * x15 + x18
    x40 = x39**2
    x41 = (0.58123402240428867 * x38 + 0.58123402240428867 * x40) ** (-3 / 2)
    x42 = (
        0.33783298880026918 * x14 * x16 * x17
        + 0.33783298880026918 * x20 * x23 * x24
        + 0.33783298880026918 * x27 * x30 * x31
        + 0.33783298880026918 * x33 * x35 * x36
        + 0.33783298880026918 * x38 * x40 * x41
    )
    x43 = r * x11
    x44 = 7.6238705550677386 * x43
    x45 = -x42 * x44
    x46 = x42 * x44
    x47 = x12 - x45 + x46
    x48 = 0.76238705550677388 * x13
    x49 = 0.76238705550677388 * x15 - x48
    x50 = 0.76238705550677388 * x15 + x48
    x51 = 0.76238705550677388 * x19
    x52 = 0.76238705550677388 * x22
    x53 = x51 - x52
    x54 = x51 + x52
    x55 = 0.76238705550677388 * x26
    x56 = 0.76238705550677388 * x29
    x57 = -x55 - x56
    x58 = x55 - x56
    x59 = 0.76238705550677388 * x32
    x60 = 0.76238705550677388 * x34
    x61 = -x59 - x60
    x62 = -x59 + x60
    x63 = 0.76238705550677388 * x37
    x64 = 0.76238705550677388 * x39 - x63
    x65 = 0.76238705550677388 * x39 + x63
    x66 = (
        0.29061701120214434 * x13 * x15 * x17 * x49 * x50
        + 0.29061701120214434 * x19 * x22 * x24 * x53 * x54
        - 0.29061701120214434 * x26 * x29 * x31 * x57 * x58
        + 0.29061701120214434 * x32 * x34 * x36 * x61 * x62
        - 0.29061701120214434 * x37 * x39 * x41 * x64 * x65
    )
    x67 = 3.8119352775338693 * x43
    x68 = -x66 * x67
    x69 = x66 * x67
    x70 = x68 + x69
    x71 = x70**2
    x72 = x68 - x69
    x73 = 3.6327126400268046 * x43 + x67 * (
        (1 / 4) * x17 * x49**2 * x50**2
        + (1 / 4) * x24 * x53**2 * x54**2
        + (1 / 4) * x31 * x57**2 * x58**2
        + (1 / 4) * x36 * x61**2 * x62**2
        + (1 / 4) * x41 * x64**2 * x65**2
    )
    x74 = x47 * x73 - x72**2
    x75 = 4 * x1**2 * np.where(x4, 1, root0**2) - x12 + x45 + x46
    return np.where(
        np.where(x4, np.greater_equal(eps, x3), np.greater_equal(eps, x10)),
        (x0 * x74 - x47 * x71 + x74 * x75) / (x0 * x73 + 2 * x70 * x72 - x71 + x73 * x75 + x74),
        0,
    )


def _youngs_modulus__n5_phidefault(eps, s0, r):
    # youngs_modulus, fixed: n = 5, phi = default; 45 operations, 14 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _youngs_modulus__n5_phidefault_body(eps, s0, r)


def _youngs_modulus__n5_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = eps + 1
    x1 = x0**2
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x2 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x3 = 0.26233393990019416 * x2
    x4 = np.greater(s0, 3.8119352775338693)
    x9 = deficit0
    x10 = 14.530850560107218 * r
    x11 = -0.52466787980038831 * x2 * (x9 - 2) / (x10 + 2 * x9**2 - 6 * x9 + 4)
    x12 = eps - np.where(x4, x3, x11)
    x13 = r**2 * x12**2 / x1
    x14 = x12 / x0
    x15 = 4 * x1 * np.where(x4, 1, root0**2) - x10 * x14
    x16 = 118.76941012509464 * x13
    x17 = r * x14
    return np.where(
        np.where(x4, np.greater_equal(eps, x3), np.greater_equal(eps, x11)),
        (1725.8205496398352 * r * x13 + x15 * x16)
        / (79.179606750063087 * r * x17 + 5.4490689600402069 * x15 * x17 + x16),
        0,
    )


def _youngs_modulus__n6(eps, s0, r, phi):
    # youngs_modulus, fixed: n = 6; 199 operations, 63 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _youngs_modulus__n6_body(eps, s0, r, phi)


def _youngs_modulus__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = 13.856406460551018 * r
    x1 = eps + 1
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x2 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x3 = 0.2686424829558855 * x2
    x4 = np.greater(s0, 3.7224194364083982)
    x9 = deficit0
    x10 = -0.537284965911771 * x2 * (x9 - 2) / (x0 + 2 * x9**2 - 6 * x9 + 4)
    x11 = (eps - np.where(x4, x3, x10)) / x1
    x12 = x0 * x11
    x13 = np.sin(phi)
    x14 = x13**2
    x15 = np.cos(phi)
    x16 = x15**2
    x17 = (0.38490017945975052 * x14 + 0.38490017945975052 * x16) ** (-3 / 2)
    x18 = 0.8660254037844386 * x13
    x19 = (1 / 2) * x15 - x18
    x20 = x19**2
    x21 = (1 / 2) * x13
    x22 = 0.8660254037844386 * x15 + x21
    x23 = x22**2
    x24 = (0.38490017945975052 * x20 + 0.38490017945975052 * x23) ** (-3 / 2)
    x25 = 0.8660254037844386 * x15 - x21
    x26 = x25**2
    x27 = (1 / 2) * x15 + x18
    x28 = x27**2
    x29 = (0.38490017945975052 * x26 + 0.38490017945975052 * x28) ** (-3 / 2)
    x30 = (8 / 27) * x14 * x16 * x17 + (8 / 27) * x20 * x23 * x24 + (8 / 27) * x26 * x28 * x29
    x31 = r * x11
    x32 = 7.4448388728167965 * x31
    x33 = -x30 * x32
    x34 = x30 * x32
    x35 = x12 - x33 + x34
    x36 = 0.62040323940139974 * x13
    x37 = 0.62040323940139974 * x15
    x38 = x36 + x37
    x39 = -x38
    x40 = x36 - x37
    x41 = -x40
    x42 = 0.62040323940139974 * x19
    x43 = 0.62040323940139974 * x22
    x44 = x42 + x43
    x45 = -x44
    x46 = x42 - x43
    x47 = -x46
    x48 = 0.62040323940139974 * x25
    x49 = 0.62040323940139974 * x27
    x50 = x48 + x49
    x51 = -x50
    x52 = x48 - x49
    x53 = -x52
    x54 = (
        0.19245008972987526 * x13 * x15 * x17 * x38 * x41
        + 0.19245008972987526 * x13 * x15 * x17 * x39 * x40
        + 0.19245008972987526 * x19 * x22 * x24 * x44 * x46
        + 0.19245008972987526 * x19 * x22 * x24 * x45 * x47
        - 0.19245008972987526 * x25 * x27 * x29 * x50 * x53
        - 0.19245008972987526 * x25 * x27 * x29 * x51 * x52
    )
    x55 = 3.7224194364083982 * x31
    x56 = -x54 * x55
    x57 = x54 * x55
    x58 = x56 + x57
    x59 = x58**2
    x60 = x56 - x57
    x61 = (1 / 4) * x17
    x62 = (1 / 4) * x24
    x63 = (1 / 4) * x29
    x64 = 3.4641016151377544 * x31 + x55 * (
        x38**2 * x41**2 * x61
        + x39**2 * x40**2 * x61
        + x44**2 * x46**2 * x62
        + x45**2 * x47**2 * x62
        + x50**2 * x53**2 * x63
        + x51**2 * x52**2 * x63
    )
    x65 = x35 * x64 - x60**2
    x66 = 4 * x1**2 * np.where(x4, 1, root0**2) - x12 + x33 + x34
    return np.where(
        np.where(x4, np.greater_equal(eps, x3), np.greater_equal(eps, x10)),
        (x0 * x65 - x35 * x59 + x65 * x66) / (x0 * x64 + 2 * x58 * x60 - x59 + x64 * x66 + x65),
        0,
    )


def _youngs_modulus__n6_phidefault(eps, s0, r):
    # youngs_modulus, fixed: n = 6, phi = default; 53 operations, 14 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _youngs_modulus__n6_phidefault_body(eps, s0, r)


def _youngs_modulus__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = eps + 1
    x1 = x0**2
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x2 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x3 = 0.2686424829558855 * x2
    x4 = np.greater(s0, 3.7224194364083982)
    x9 = deficit0
    x10 = 13.856406460551018 * r
    x11 = -0.537284965911771 * x2 * (x9 - 2) / (x10 + 2 * x9**2 - 6 * x9 + 4)
    x12 = eps - np.where(x4, x3, x11)
    x13 = 1 / (x0)
    x14 = x12 * x13
    x15 = r * x14
    x16 = 5.196152422706632 * x15
    x17 = 4 * x1 * np.where(x4, 1, root0**2) - x10 * x14
    return np.where(
        np.where(x4, np.greater_equal(eps, x3), np.greater_equal(eps, x11)),
        (1496.49189773951 * r**3 * x12**2 / x1 + 20.784609690826528 * r * x12 * x13 * x16 * x17)
        / (
            20.784609690826528 * r * x12 * x13 * x16
            + 13.856406460551018 * r * x16
            + 5.196152422706632 * x15 * x17
        ),
        0,
    )
