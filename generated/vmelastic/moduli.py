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
    "nonaffine_poissons_ratio",
    "nonaffine_shear_modulus",
    "nonaffine_youngs_modulus",
    "poissons_ratio",
    "relaxed_bulk_modulus",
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


def diagonal_shear_modulus(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Pure-shear modulus along the diagonals, C33 (H = (g/2)(e_x e_y^T + e_y e_x^T): W = mu
    g^2/2).

    .. math::

        \mu_{\mathrm{d}} = C_{33}

    Shown (n = 4); every variant's equation is listed in the notes.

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
    The cell follows the tissue (affine: the tilt stays at the state's theta*); the state is
    the ground-state cell under the isotropic pre-strain at its minimising tilt. Per unit
    current area, pre-stress terms included. See derive/physics/moduli.py for the
    definitions. Equal to shear_modulus where the tensor is isotropic (n != 4 on the rigid
    branch); the square's two shear moduli differ.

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
        return _rt.evaluate(
            _diagonal_shear_modulus__n4_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if n == 5 and phi is None:
        return _rt.evaluate(
            _diagonal_shear_modulus__n5_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if n == 6 and phi is None:
        return _rt.evaluate(
            _diagonal_shear_modulus__n6_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(
            _diagonal_shear_modulus__n4,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    if n == 5:
        return _rt.evaluate(
            _diagonal_shear_modulus__n5,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    if n == 6:
        return _rt.evaluate(
            _diagonal_shear_modulus__n6,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    raise ValueError(
        f"diagonal_shear_modulus: no closed form emitted for n = {n!r}; emitted: n=4; n=5; n=6"
    )


def _diagonal_shear_modulus__n4(eps, s0, r, phi):
    # diagonal_shear_modulus, fixed: n = 4; 98 operations, 28 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _diagonal_shear_modulus__n4_body(eps, s0, r, phi)


def _diagonal_shear_modulus__n4_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = eps + 1
    x1 = np.greater_equal(s0, 4)
    x5 = s0 - 4
    x7 = x0 * np.where(x1, 1, root0)
    x8 = -1 / 2 * (x7 - 1) * (x7 + 1)
    x9 = 1 / (x0)
    x10 = (1 / 4) * s0 - 1
    x11 = deficit0
    x12 = -1 / 2 * x5 * (x11 - 2) / (16 * r + 2 * x11**2 - 6 * x11 + 4)
    x13 = np.where(x1, x10, x12)
    x14 = np.sin(phi)
    x15 = np.cos(phi)
    x16 = x14 - x15
    x17 = x16**2
    x18 = x14 + x15
    x19 = x14**2
    x20 = x15**2
    x21 = (1 / 4) / (np.sqrt(x19 + x20) * (x19 + x20))
    x22 = x18**2 * x21
    x23 = x16**2
    x24 = x18**2 * x21
    x25 = 4 * x9 * (-eps + x13)
    x26 = _rt.convex_root(_f0, _df0, x25, np.sqrt(np.maximum(0, x25)) / np.sqrt(x14**4 + x15**4))
    x27 = x14 * x26 + x15
    x28 = 1 / np.sqrt(x19 + x27**2)
    x29 = x14 - x15 * x26
    x30 = -x29
    x31 = 1 / np.sqrt(x20 + x30**2)
    return np.where(
        np.where(x1, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        r * x9 * (4 * eps - 4 * x13) * (x17 * x22 + x17 * x24 + x22 * x23 + x23 * x24) + x8,
        r * (2 * x14 * x27 * x28 - x15 * x29 * x31 + x15 * x30 * x31) ** 2 + x8,
    )


def _diagonal_shear_modulus__n4_phidefault(eps, s0, r):
    # diagonal_shear_modulus, fixed: n = 4, phi = default; 46 operations, 12 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _diagonal_shear_modulus__n4_phidefault_body(eps, s0, r)


def _diagonal_shear_modulus__n4_phidefault_body(eps, s0, r):
    def _f0(t):
        return 2 * t**2 / (_rt.hypot(1, t) + 1)

    def _df0(t):
        y0 = _rt.hypot(1, t)
        y1 = y0 + 1
        return -2 * t**3 / (y0 * y1**2) + 4 * t / y1

    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = eps + 1
    x1 = np.greater_equal(s0, 4)
    x5 = s0 - 4
    x7 = x0 * np.where(x1, 1, root0)
    x8 = -1 / 2 * (x7 - 1) * (x7 + 1)
    x9 = 1 / (x0)
    x10 = (1 / 4) * s0 - 1
    x11 = deficit0
    x12 = -1 / 2 * x5 * (x11 - 2) / (16 * r + 2 * x11**2 - 6 * x11 + 4)
    x13 = np.where(x1, x10, x12)
    x14 = 4 * x9 * (-eps + x13)
    x15 = _rt.convex_root(_f0, _df0, x14, np.sqrt(np.maximum(0, x14))) ** 2
    return np.where(
        np.where(x1, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        r * x9 * (4 * eps - 4 * x13) + x8,
        4 * r * x15 / (x15 + 1) + x8,
    )


def _diagonal_shear_modulus__n5(eps, s0, r, phi):
    # diagonal_shear_modulus, fixed: n = 5; 247 operations, 46 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _diagonal_shear_modulus__n5_body(eps, s0, r, phi)


def _diagonal_shear_modulus__n5_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x5 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x7 = x0 * np.where(x1, 1, root0)
    x8 = -1 / 2 * (x7 - 1) * (x7 + 1)
    x9 = np.sin(phi)
    x10 = np.cos(phi)
    x11 = 0.76238705550677388 * x10
    x12 = 0.95105651629515353 * x9
    x13 = 0.30901699437494745 * x10
    x14 = -x12 + x13
    x15 = 0.30901699437494745 * x9
    x16 = 0.95105651629515353 * x10 + x15
    x17 = 0.80901699437494745 * x9
    x18 = 0.58778525229247314 * x10 - x17
    x19 = 0.58778525229247314 * x9
    x20 = 0.80901699437494745 * x10
    x21 = x19 + x20
    x22 = -x19 + x20
    x23 = 0.58778525229247314 * x10 + x17
    x24 = 0.95105651629515353 * x10 - x15
    x25 = x12 + x13
    x26 = 1 / (x0)
    x27 = 0.26233393990019416 * x5
    x28 = deficit0
    x29 = (
        -0.52466787980038831 * x5 * (x28 - 2) / (14.530850560107218 * r + 2 * x28**2 - 6 * x28 + 4)
    )
    x30 = eps - np.where(x1, x27, x29)
    x31 = 0.76238705550677388 * x9
    x32 = x9**2
    x33 = 0.76238705550677388 * x14
    x34 = 0.76238705550677388 * x16
    x35 = x16**2
    x36 = 0.76238705550677388 * x18
    x37 = 0.76238705550677388 * x21
    x38 = -x37
    x39 = x18**2
    x40 = 0.76238705550677388 * x22
    x41 = 0.76238705550677388 * x23
    x42 = x23**2
    x43 = 0.76238705550677388 * x24
    x44 = -0.76238705550677388 * x25
    x45 = x24**2
    x46 = -5 * x26 * x30
    x47 = _rt.convex_root(
        _f0,
        _df0,
        x46,
        np.sqrt(np.maximum(0, x46))
        / np.sqrt(
            (1 / 2) * x16**4
            + (1 / 2) * x18**4
            + (1 / 2) * x23**4
            + (1 / 2) * x24**4
            + (1 / 2) * x9**4
        ),
    )
    x48 = x16 * x47
    x49 = x23 * x47
    return np.where(
        np.where(x1, np.greater_equal(eps, x27), np.greater_equal(eps, x29)),
        3.8119352775338693
        * r
        * x26
        * x30
        * (
            (1 / 4)
            * (0.76238705550677388 * x10 - x31) ** 2
            * (x11 + x31) ** 2
            / (
                np.sqrt(0.58123402240428867 * x10**2 + 0.58123402240428867 * x32)
                * (0.58123402240428867 * x10**2 + 0.58123402240428867 * x32)
            )
            + (1 / 4)
            * (0.76238705550677388 * x25 + x43) ** 2
            * (-x43 - x44) ** 2
            / (
                np.sqrt(0.58123402240428867 * x25**2 + 0.58123402240428867 * x45)
                * (0.58123402240428867 * x25**2 + 0.58123402240428867 * x45)
            )
            + (1 / 4)
            * (-x40 - x41) ** 2
            * (-x40 + x41) ** 2
            / (
                np.sqrt(0.58123402240428867 * x22**2 + 0.58123402240428867 * x42)
                * (0.58123402240428867 * x22**2 + 0.58123402240428867 * x42)
            )
            + (1 / 4)
            * (-x36 - x37) ** 2
            * (x36 + x38) ** 2
            / (
                np.sqrt(0.58123402240428867 * x21**2 + 0.58123402240428867 * x39)
                * (0.58123402240428867 * x21**2 + 0.58123402240428867 * x39)
            )
            + (1 / 4)
            * (x33 - x34) ** 2
            * (x33 + x34) ** 2
            / (
                np.sqrt(0.58123402240428867 * x14**2 + 0.58123402240428867 * x35)
                * (0.58123402240428867 * x14**2 + 0.58123402240428867 * x35)
            )
        )
        + r
        * (
            x11 * x9
            + 0.76238705550677388 * x14 * x16
            - 0.76238705550677388 * x18 * x21
            + 0.76238705550677388 * x22 * x23
            - 0.76238705550677388 * x24 * x25
        )
        ** 2
        + x8,
        r
        * (
            x16 * (x33 + 0.76238705550677388 * x48) / np.sqrt(x35 + (-x12 + x13 + x48) ** 2)
            + x18 * (0.76238705550677388 * x18 * x47 + x38) / np.sqrt(x39 + (x18 * x47 - x21) ** 2)
            - x23 * (-x40 - 0.76238705550677388 * x49) / np.sqrt(x42 + (-x19 + x20 + x49) ** 2)
            - x24 * (-0.76238705550677388 * x24 * x47 - x44) / np.sqrt(x45 + (x24 * x47 - x25) ** 2)
            + x9 * (x11 + x31 * x47) / np.sqrt(x32 + (x10 + x47 * x9) ** 2)
        )
        ** 2
        + x8,
    )


def _diagonal_shear_modulus__n5_phidefault(eps, s0, r):
    # diagonal_shear_modulus, fixed: n = 5, phi = default; 86 operations, 14 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _diagonal_shear_modulus__n5_phidefault_body(eps, s0, r)


def _diagonal_shear_modulus__n5_phidefault_body(eps, s0, r):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x5 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x7 = x0 * np.where(x1, 1, root0)
    x8 = -1 / 2 * (x7 - 1) * (x7 + 1)
    x9 = 1 / (x0)
    x10 = 0.26233393990019416 * x5
    x11 = deficit0
    x12 = (
        -0.52466787980038831 * x5 * (x11 - 2) / (14.530850560107218 * r + 2 * x11**2 - 6 * x11 + 4)
    )
    x13 = eps - np.where(x1, x10, x12)
    x14 = -5 * x13 * x9
    x15 = _rt.convex_root(_f0, _df0, x14, 1.0327955589886446 * np.sqrt(np.maximum(0, x14)))
    x16 = 0.23559055644306948 * x15
    x17 = 0.61678408419645636 * x15
    # hi + lo = 0.44811986776556479729 (the rounding of hi added back)
    # hi + lo = -0.72654252800536088590 (the rounding of hi added back)
    # hi + lo = -0.72507317707879223825 (the rounding of hi added back)
    # hi + lo = -3.0776835371752534026 (the rounding of hi added back)
    # hi + lo = 0.72507317707879223825 (the rounding of hi added back)
    # hi + lo = 3.0776835371752534026 (the rounding of hi added back)
    # hi + lo = -0.44811986776556479729 (the rounding of hi added back)
    # hi + lo = 0.72654252800536088590 (the rounding of hi added back)
    return np.where(
        np.where(x1, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        1.8163563200134023 * r * x13 * x9 + x8,
        r
        * (
            0.76238705550677388 * x15 / np.sqrt(x15**2 + 1)
            - 1.0
            * ((-x17 + 0.44811986776556478) + 1.4000142741478882e-17)
            / np.sqrt(((x15 - 0.7265425280053609) + 1.3283798985961028e-17) ** 2 + 1)
            + ((x16 - 0.72507317707879226) + 2.5401656102459546e-17)
            / np.sqrt(((x15 - 3.0776835371752536) + 1.5604510480123677e-16) ** 2 + 1)
            + ((x16 + 0.72507317707879226) - 2.5401656102459546e-17)
            / np.sqrt(((x15 + 3.0776835371752536) - 1.5604510480123677e-16) ** 2 + 1)
            - 1.0
            * ((-x17 - 0.44811986776556478) - 1.4000142741478882e-17)
            / np.sqrt(((x15 + 0.7265425280053609) - 1.3283798985961028e-17) ** 2 + 1)
        )
        ** 2
        + x8,
    )


def _diagonal_shear_modulus__n6(eps, s0, r, phi):
    # diagonal_shear_modulus, fixed: n = 6; 170 operations, 47 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _diagonal_shear_modulus__n6_body(eps, s0, r, phi)


def _diagonal_shear_modulus__n6_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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
    x9 = eps + 1
    x10 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x14 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x16 = x9 * np.where(x10, 1, root0)
    x17 = -1 / 2 * (x16 - 1) * (x16 + 1)
    x18 = 1 / (x9)
    x19 = 0.2686424829558855 * x14
    x20 = deficit0
    x21 = -0.537284965911771 * x14 * (x20 - 2) / (13.856406460551018 * r + 2 * x20**2 - 6 * x20 + 4)
    x22 = eps - np.where(x10, x19, x21)
    x23 = 0.62040323940139974 * x0
    x24 = 0.62040323940139974 * x1
    x25 = x23 - x24
    x26 = x23 + x24
    x27 = x0**2
    x28 = (1 / 4) / (
        np.sqrt(0.38490017945975052 * x1**2 + 0.38490017945975052 * x27)
        * (0.38490017945975052 * x1**2 + 0.38490017945975052 * x27)
    )
    x29 = 0.62040323940139974 * x4
    x30 = 0.62040323940139974 * x6
    x31 = x29 - x30
    x32 = x29 + x30
    x33 = x6**2
    x34 = (1 / 4) / (
        np.sqrt(0.38490017945975052 * x33 + 0.38490017945975052 * x4**2)
        * (0.38490017945975052 * x33 + 0.38490017945975052 * x4**2)
    )
    x35 = 0.62040323940139974 * x7
    x36 = 0.62040323940139974 * x8
    x37 = -x36
    x38 = x35 + x37
    x39 = x35 + x36
    x40 = x7**2
    x41 = (1 / 4) / (
        np.sqrt(0.38490017945975052 * x40 + 0.38490017945975052 * x8**2)
        * (0.38490017945975052 * x40 + 0.38490017945975052 * x8**2)
    )
    x42 = -6 * x18 * x22
    x43 = _rt.convex_root(
        _f0, _df0, x42, np.sqrt(np.maximum(0, x42)) / np.sqrt(x0**4 + x6**4 + x7**4)
    )
    x44 = x23 * x43 + x24
    x45 = 1 / np.sqrt(x27 + (x0 * x43 + x1) ** 2)
    x46 = x37 + 0.62040323940139974 * x43 * x7
    x47 = 1 / np.sqrt(x40 + (x43 * x7 - x8) ** 2)
    x48 = x43 * x6
    x49 = x29 + 0.62040323940139974 * x48
    x50 = 1 / np.sqrt(x33 + (-x2 + x3 + x48) ** 2)
    return np.where(
        np.where(x10, np.greater_equal(eps, x19), np.greater_equal(eps, x21)),
        3.7224194364083982
        * r
        * x18
        * x22
        * (2 * x25**2 * x26**2 * x28 + 2 * x31**2 * x32**2 * x34 + 2 * x38**2 * x39**2 * x41)
        + r
        * (
            1.2408064788027995 * x0 * x1
            + 1.2408064788027995 * x4 * x6
            - 1.2408064788027995 * x7 * x8
        )
        ** 2
        + x17,
        r * (2 * x0 * x44 * x45 + 2 * x46 * x47 * x7 + 2 * x49 * x50 * x6) ** 2 + x17,
    )


def _diagonal_shear_modulus__n6_phidefault(eps, s0, r):
    # diagonal_shear_modulus, fixed: n = 6, phi = default; 70 operations, 17 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _diagonal_shear_modulus__n6_phidefault_body(eps, s0, r)


def _diagonal_shear_modulus__n6_phidefault_body(eps, s0, r):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x5 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x7 = x0 * np.where(x1, 1, root0)
    x8 = -1 / 2 * (x7 - 1) * (x7 + 1)
    x9 = 1 / (x0)
    x10 = 0.2686424829558855 * x5
    x11 = deficit0
    x12 = -0.537284965911771 * x5 * (x11 - 2) / (13.856406460551018 * r + 2 * x11**2 - 6 * x11 + 4)
    x13 = eps - np.where(x1, x10, x12)
    x14 = -6 * x13 * x9
    x15 = _rt.convex_root(_f0, _df0, x14, 0.94280904158206336 * np.sqrt(np.maximum(0, x14)))
    x16 = 0.31020161970069987 * x15
    # hi + lo = -0.53728496591177095978 (the rounding of hi added back)
    x17 = (x16 - 0.537284965911771) + 3.5507133598214609e-17
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    x18 = 1 / np.sqrt(((x15 - 1.7320508075688772) - 1.0035084221806903e-16) ** 2 + 1)
    # hi + lo = 0.53728496591177095978 (the rounding of hi added back)
    x19 = (x16 + 0.537284965911771) - 3.5507133598214609e-17
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    x20 = 1 / np.sqrt(((x15 + 1.7320508075688772) + 1.0035084221806903e-16) ** 2 + 1)
    return np.where(
        np.where(x1, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        1.7320508075688772 * r * x13 * x9 + x8,
        r * (1.2408064788027995 * x15 / np.sqrt(x15**2 + 1) + 2 * x17 * x18 + 2 * x19 * x20) ** 2
        + x8,
    )


def nonaffine_poissons_ratio(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Poisson's ratio of the honeycomb with the sublattice shift relaxed, (B - mu)/(B + mu) of
    the isotropic non-affine tensor.

    .. math::

        \nu^{\mathrm{na}} = \frac{B - \mu^{\mathrm{na}}}{B + \mu^{\mathrm{na}}}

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
    The honeycomb tiling of the hexagon with its sublattice shift relaxed (the Schur
    complement of the internal mode), about the mean-field state: the regular cell on the
    rigid branch, the tilted one below eps*, where no tension is left and only the area
    terms remain (B = (3a - 1)/2, mu = (1 - a)/2). See derive/physics/moduli.py for the
    definitions. Below eps* it is about -1/a for a tiny cell (B + mu = a there): beyond the
    double range, an overflow, once the current cell side ell (1 + eps) is below about
    1e-150.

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
        return _rt.evaluate(
            _nonaffine_poissons_ratio__n6_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 6:
        return _rt.evaluate(
            _nonaffine_poissons_ratio__n6,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    raise ValueError(
        f"nonaffine_poissons_ratio: no closed form emitted for n = {n!r}; emitted: n=6"
    )


def _nonaffine_poissons_ratio__n6(eps, s0, r, phi):
    # nonaffine_poissons_ratio, fixed: n = 6; 36 operations, 10 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _nonaffine_poissons_ratio__n6_body(eps, s0, r, phi)


def _nonaffine_poissons_ratio__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = eps + 1
    x1 = x0**2
    x2 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x6 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x8 = root0**2
    x9 = x1 * np.where(x2, 1, x8)
    x10 = 3.4641016151377544 * r + x9
    x11 = deficit0
    x12 = eps - x0 * np.where(x2, 0, x11)
    x13 = x12 * (x12 + 2)
    return np.where(
        np.where(
            x2,
            np.greater_equal(eps, 0.2686424829558855 * x6),
            np.greater_equal(
                eps,
                -0.537284965911771
                * x6
                * (x11 - 2)
                / (13.856406460551018 * r + 2 * x11**2 - 6 * x11 + 4),
            ),
        ),
        (x10 + x13) / x10,
        (x13 + x9) * np.where(x2, 1, 1 / (x8)) / x1,
    )


def _nonaffine_poissons_ratio__n6_phidefault(eps, s0, r):
    # nonaffine_poissons_ratio, fixed: n = 6, phi = default; 36 operations, 10 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _nonaffine_poissons_ratio__n6_phidefault_body(eps, s0, r)


def _nonaffine_poissons_ratio__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = eps + 1
    x1 = x0**2
    x2 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x6 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x8 = root0**2
    x9 = x1 * np.where(x2, 1, x8)
    x10 = 3.4641016151377544 * r + x9
    x11 = deficit0
    x12 = eps - x0 * np.where(x2, 0, x11)
    x13 = x12 * (x12 + 2)
    return np.where(
        np.where(
            x2,
            np.greater_equal(eps, 0.2686424829558855 * x6),
            np.greater_equal(
                eps,
                -0.537284965911771
                * x6
                * (x11 - 2)
                / (13.856406460551018 * r + 2 * x11**2 - 6 * x11 + 4),
            ),
        ),
        (x10 + x13) / x10,
        (x13 + x9) * np.where(x2, 1, 1 / (x8)) / x1,
    )


def nonaffine_shear_modulus(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Shear modulus of the honeycomb with the sublattice shift relaxed, (C11 + C22 - 2 C12)/4
    of C - r D M, or of the area terms below eps* (isotropic: equal to C33).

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
    The honeycomb tiling of the hexagon with its sublattice shift relaxed (the Schur
    complement of the internal mode), about the mean-field state: the regular cell on the
    rigid branch, the tilted one below eps*, where no tension is left and only the area
    terms remain (B = (3a - 1)/2, mu = (1 - a)/2). See derive/physics/moduli.py for the
    definitions. On both branches the relaxed shift leaves the shear modulus (1 - a)/2, a
    the cell's current area (above eps* it cancels the tension's shear stiffness exactly,
    d^2P - M = 0): at rest in the incompatible regime 2/3 of the affine shear_modulus;
    negative once a > 1.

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
        return _rt.evaluate(
            _nonaffine_shear_modulus__n6_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 6:
        return _rt.evaluate(
            _nonaffine_shear_modulus__n6,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    raise ValueError(f"nonaffine_shear_modulus: no closed form emitted for n = {n!r}; emitted: n=6")


def _nonaffine_shear_modulus__n6(eps, s0, r, phi):
    # nonaffine_shear_modulus, fixed: n = 6; 8 operations, 1 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _nonaffine_shear_modulus__n6_body(eps, s0, r, phi)


def _nonaffine_shear_modulus__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x1 = eps - (eps + 1) * np.where(np.greater(s0, 3.7224194364083982), 0, deficit0)
    return -1 / 2 * x1 * (x1 + 2)


def _nonaffine_shear_modulus__n6_phidefault(eps, s0, r):
    # nonaffine_shear_modulus, fixed: n = 6, phi = default; 8 operations, 1 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _nonaffine_shear_modulus__n6_phidefault_body(eps, s0, r)


def _nonaffine_shear_modulus__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x1 = eps - (eps + 1) * np.where(np.greater(s0, 3.7224194364083982), 0, deficit0)
    return -1 / 2 * x1 * (x1 + 2)


def nonaffine_youngs_modulus(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Young's modulus of the honeycomb with the sublattice shift relaxed, 4 B mu/(B + mu) of
    the isotropic non-affine tensor (B: tensor_bulk_modulus above eps*, (3a - 1)/2 below).

    .. math::

        E_{\mathrm{Y}}^{\mathrm{na}} = \frac{4 B \mu^{\mathrm{na}}}{B + \mu^{\mathrm{na}}}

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
    The honeycomb tiling of the hexagon with its sublattice shift relaxed (the Schur
    complement of the internal mode), about the mean-field state: the regular cell on the
    rigid branch, the tilted one below eps*, where no tension is left and only the area
    terms remain (B = (3a - 1)/2, mu = (1 - a)/2). See derive/physics/moduli.py for the
    definitions. Below eps* it is about -1/a for a tiny cell (B + mu = a there): beyond the
    double range, an overflow, once the current cell side ell (1 + eps) is below about
    1e-150.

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
        return _rt.evaluate(
            _nonaffine_youngs_modulus__n6_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 6:
        return _rt.evaluate(
            _nonaffine_youngs_modulus__n6,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    raise ValueError(
        f"nonaffine_youngs_modulus: no closed form emitted for n = {n!r}; emitted: n=6"
    )


def _nonaffine_youngs_modulus__n6(eps, s0, r, phi):
    # nonaffine_youngs_modulus, fixed: n = 6; 43 operations, 12 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _nonaffine_youngs_modulus__n6_body(eps, s0, r, phi)


def _nonaffine_youngs_modulus__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = eps + 1
    x1 = x0**2
    x2 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x6 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x8 = root0**2
    x9 = x1 * np.where(x2, 1, x8)
    x10 = 13.856406460551018 * r
    x11 = deficit0
    x12 = eps - x0 * np.where(x2, 0, x11)
    x13 = x12 * (x12 + 2)
    x14 = 2 * x13 + 4 * x9
    x15 = (1 / 2) * x13
    return np.where(
        np.where(
            x2,
            np.greater_equal(eps, 0.2686424829558855 * x6),
            np.greater_equal(
                eps, -0.537284965911771 * x6 * (x11 - 2) / (x10 + 2 * x11**2 - 6 * x11 + 4)
            ),
        ),
        -x15 * (x10 + x14) / (3.4641016151377544 * r + x9),
        -x14 * x15 * np.where(x2, 1, 1 / (x8)) / x1,
    )


def _nonaffine_youngs_modulus__n6_phidefault(eps, s0, r):
    # nonaffine_youngs_modulus, fixed: n = 6, phi = default; 43 operations, 12 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _nonaffine_youngs_modulus__n6_phidefault_body(eps, s0, r)


def _nonaffine_youngs_modulus__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = eps + 1
    x1 = x0**2
    x2 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x6 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x8 = root0**2
    x9 = x1 * np.where(x2, 1, x8)
    x10 = 13.856406460551018 * r
    x11 = deficit0
    x12 = eps - x0 * np.where(x2, 0, x11)
    x13 = x12 * (x12 + 2)
    x14 = 2 * x13 + 4 * x9
    x15 = (1 / 2) * x13
    return np.where(
        np.where(
            x2,
            np.greater_equal(eps, 0.2686424829558855 * x6),
            np.greater_equal(
                eps, -0.537284965911771 * x6 * (x11 - 2) / (x10 + 2 * x11**2 - 6 * x11 + 4)
            ),
        ),
        -x15 * (x10 + x14) / (3.4641016151377544 * r + x9),
        -x14 * x15 * np.where(x2, 1, 1 / (x8)) / x1,
    )


def poissons_ratio(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Poisson's ratio of uniaxial stress along x, -S12/S11 with S = C^-1.

    .. math::

        \nu = \frac{C_{12} C_{33} - C_{13} C_{23}}{C_{22} C_{33} - C_{23}^{2}}

    Shown (n = 4); every variant's equation is listed in the notes.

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
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    The cell follows the tissue (affine: the tilt stays at the state's theta*); the state is
    the ground-state cell under the isotropic pre-strain at its minimising tilt. Per unit
    current area, pre-stress terms included. See derive/physics/moduli.py for the
    definitions. For an isotropic tensor (B - mu)/(B + mu): negative where the shear modulus
    exceeds the isotropic stiffness.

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
    )
    if n == 4 and phi is None:
        return _rt.evaluate(
            _poissons_ratio__n4_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
            checks=requires,
        )
    if n == 5 and phi is None:
        return _rt.evaluate(
            _poissons_ratio__n5_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
            checks=requires,
        )
    if n == 6 and phi is None:
        return _rt.evaluate(
            _poissons_ratio__n6_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
            checks=requires,
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(
            _poissons_ratio__n4,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
            checks=requires,
        )
    if n == 5:
        return _rt.evaluate(
            _poissons_ratio__n5,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
            checks=requires,
        )
    if n == 6:
        return _rt.evaluate(
            _poissons_ratio__n6,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
            checks=requires,
        )
    raise ValueError(
        f"poissons_ratio: no closed form emitted for n = {n!r}; emitted: n=4; n=5; n=6"
    )


def _poissons_ratio__n4(eps, s0, r, phi):
    # poissons_ratio, fixed: n = 4; 180 operations, 53 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _poissons_ratio__n4_body(eps, s0, r, phi)


def _poissons_ratio__n4_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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
    x11 = -x10
    x12 = eps + 1
    x13 = x12**2
    x14 = (1 / 4) * s0 - 1
    x15 = np.greater_equal(s0, 4)
    x16 = s0 - 4
    x21 = deficit0
    x22 = -1 / 2 * x16 * (x21 - 2) / (16 * r + 2 * x21**2 - 6 * x21 + 4)
    x23 = np.where(x15, x14, x22)
    x24 = 4 * eps - 4 * x23
    x25 = r**2 * x24**2 / x13
    x26 = 2 * x5
    x27 = 2 * x6
    x28 = root0
    x29 = x12 * np.where(x15, 1, x28)
    x30 = (x29 - 1) * (x29 + 1)
    x31 = (1 / 2) * x30
    x32 = 1 / (x12)
    x33 = x4**2
    x34 = (1 / 4) * x7
    x35 = x2**2 * x34
    x36 = x3**2
    x37 = x34 * x9**2
    x38 = r * x24
    x39 = -x31 + x32 * x38 * (x33 * x35 + x33 * x37 + x35 * x36 + x36 * x37)
    x40 = r * x39 * (x26 + x27) ** 2
    x41 = x13 * np.where(x15, 1, x28**2)
    x42 = 4 * x32
    x43 = x38 * x42 * x5 * x6 * x7
    x44 = x30 + x41
    x45 = x42 * (-eps + x23)
    x46 = _rt.convex_root(_f0, _df0, x45, np.sqrt(np.maximum(0, x45)) / np.sqrt(x0**4 + x1**4))
    x47 = x0 * x46 + x1
    x48 = x47**2
    x49 = 1 / np.sqrt(x48 + x5)
    x50 = x0 - x1 * x46
    x51 = -x50
    x52 = x51**2
    x53 = 1 / np.sqrt(x52 + x6)
    x54 = x26 * x49 + x27 * x53
    x55 = -x47
    x56 = (x0 * x47 * x49 - x0 * x49 * x55 - x1 * x50 * x53 + x1 * x51 * x53) ** 2
    return np.where(
        np.where(x15, np.greater_equal(eps, x14), np.greater_equal(eps, x22)),
        (-x10 * x11 * x25 + x39 * (-x43 + x44) + x40) / (-(x11**2) * x25 + x39 * (x41 + x43) + x40),
        (
            r * (-x31 * x54 * (x48 * x49 + x49 * x55**2 + x50**2 * x53 + x52 * x53) + x44 * x56)
            - x31 * x44
        )
        / (r * (-x31 * x54**2 + x41 * x56) - x31 * x41),
    )


def _poissons_ratio__n4_phidefault(eps, s0, r):
    # poissons_ratio, fixed: n = 4, phi = default; 80 operations, 23 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _poissons_ratio__n4_phidefault_body(eps, s0, r)


def _poissons_ratio__n4_phidefault_body(eps, s0, r):
    def _f0(t):
        return 2 * t**2 / (_rt.hypot(1, t) + 1)

    def _df0(t):
        y0 = _rt.hypot(1, t)
        y1 = y0 + 1
        return -2 * t**3 / (y0 * y1**2) + 4 * t / y1

    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = eps + 1
    x1 = np.greater_equal(s0, 4)
    x5 = s0 - 4
    x7 = root0
    x8 = x0 * np.where(x1, 1, x7)
    x9 = (x8 - 1) * (x8 + 1)
    x10 = 2 * x9
    x11 = 1 / (x0)
    x12 = (1 / 4) * s0 - 1
    x13 = deficit0
    x14 = -1 / 2 * x5 * (x13 - 2) / (16 * r + 2 * x13**2 - 6 * x13 + 4)
    x15 = np.where(x1, x12, x14)
    x16 = r * x11 * (4 * eps - 4 * x15)
    x17 = r * (-x10 + 4 * x16)
    x18 = (1 / 2) * x9
    x19 = x16 - x18
    x20 = x0**2 * np.where(x1, 1, x7**2)
    x21 = x20 + x9
    x22 = 4 * x11 * (-eps + x15)
    x23 = _rt.convex_root(_f0, _df0, x22, np.sqrt(np.maximum(0, x22))) ** 2
    x24 = x23 + 1
    x25 = 1 / (x24)
    x26 = 1 / np.sqrt(x24)
    return np.where(
        np.where(x1, np.greater_equal(eps, x12), np.greater_equal(eps, x14)),
        (x17 + x19 * x21) / (x17 + x19 * x20),
        (r * (4 * x21 * x23 * x25 - x26 * x9 * (2 * x23 * x26 + 2)) - x18 * x21)
        / (r * (-x10 * x25 + 4 * x20 * x23 * x25) - x18 * x20),
    )


def _poissons_ratio__n5(eps, s0, r, phi):
    # poissons_ratio, fixed: n = 5; 409 operations, 102 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _poissons_ratio__n5_body(eps, s0, r, phi)


def _poissons_ratio__n5_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = np.sin(phi)
    x1 = np.cos(phi)
    x2 = 0.76238705550677388 * x0
    x3 = 0.76238705550677388 * x1 - x2
    x4 = 0.76238705550677388 * x1
    x5 = x2 + x4
    x6 = x0**2
    x7 = x1**2
    x8 = (0.58123402240428867 * x6 + 0.58123402240428867 * x7) ** (-3 / 2)
    x9 = 0.95105651629515353 * x0
    x10 = 0.30901699437494745 * x1
    x11 = x10 - x9
    x12 = 0.30901699437494745 * x0
    x13 = 0.95105651629515353 * x1 + x12
    x14 = 0.76238705550677388 * x11
    x15 = 0.76238705550677388 * x13
    x16 = x14 - x15
    x17 = x14 + x15
    x18 = x11**2
    x19 = x13**2
    x20 = (0.58123402240428867 * x18 + 0.58123402240428867 * x19) ** (-3 / 2)
    x21 = 0.80901699437494745 * x0
    x22 = 0.58778525229247314 * x1 - x21
    x23 = 0.58778525229247314 * x0
    x24 = 0.80901699437494745 * x1
    x25 = x23 + x24
    x26 = 0.76238705550677388 * x22
    x27 = 0.76238705550677388 * x25
    x28 = -x26 - x27
    x29 = -x27
    x30 = x26 + x29
    x31 = x22**2
    x32 = x25**2
    x33 = (0.58123402240428867 * x31 + 0.58123402240428867 * x32) ** (-3 / 2)
    x34 = -x23 + x24
    x35 = 0.58778525229247314 * x1 + x21
    x36 = 0.76238705550677388 * x34
    x37 = 0.76238705550677388 * x35
    x38 = -x36 - x37
    x39 = -x36 + x37
    x40 = x34**2
    x41 = x35**2
    x42 = (0.58123402240428867 * x40 + 0.58123402240428867 * x41) ** (-3 / 2)
    x43 = 0.95105651629515353 * x1 - x12
    x44 = x10 + x9
    x45 = 0.76238705550677388 * x43
    x46 = -0.76238705550677388 * x44
    x47 = -x45 - x46
    x48 = 0.76238705550677388 * x44 + x45
    x49 = x43**2
    x50 = x44**2
    x51 = (0.58123402240428867 * x49 + 0.58123402240428867 * x50) ** (-3 / 2)
    x52 = (
        0.29061701120214434 * x0 * x1 * x3 * x5 * x8
        + 0.29061701120214434 * x11 * x13 * x16 * x17 * x20
        - 0.29061701120214434 * x22 * x25 * x28 * x30 * x33
        + 0.29061701120214434 * x34 * x35 * x38 * x39 * x42
        - 0.29061701120214434 * x43 * x44 * x47 * x48 * x51
    )
    x53 = eps + 1
    x54 = x53**2
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x55 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x56 = 0.26233393990019416 * x55
    x57 = np.greater(s0, 3.8119352775338693)
    x62 = deficit0
    x63 = (
        -0.52466787980038831 * x55 * (x62 - 2) / (14.530850560107218 * r + 2 * x62**2 - 6 * x62 + 4)
    )
    x64 = eps - np.where(x57, x56, x63)
    x65 = 14.530850560107218 * r**2 * x64**2 / x54
    x66 = root0
    x67 = x54 * np.where(x57, 1, x66**2)
    x68 = (
        0.33783298880026918 * x18 * x19 * x20
        + 0.33783298880026918 * x31 * x32 * x33
        + 0.33783298880026918 * x40 * x41 * x42
        + 0.33783298880026918 * x49 * x50 * x51
        + 0.33783298880026918 * x6 * x7 * x8
    )
    x69 = 1 / (x53)
    x70 = r * x64 * x69
    x71 = 3.8119352775338693 * x70
    x72 = x67 + x68 * x71
    x73 = x53 * np.where(x57, 1, x66)
    x74 = (x73 - 1) * (x73 + 1)
    x75 = (1 / 2) * x74
    x76 = (
        x71
        * (
            (1 / 4) * x16**2 * x17**2 * x20
            + (1 / 4) * x28**2 * x30**2 * x33
            + (1 / 4) * x3**2 * x5**2 * x8
            + (1 / 4) * x38**2 * x39**2 * x42
            + (1 / 4) * x47**2 * x48**2 * x51
        )
        - x75
    )
    x77 = (
        x0 * x4
        + 0.76238705550677388 * x11 * x13
        - 0.76238705550677388 * x22 * x25
        + 0.76238705550677388 * x34 * x35
        - 0.76238705550677388 * x43 * x44
    )
    x78 = x77**2
    x79 = 0.76238705550677388 * x6
    x80 = 0.76238705550677388 * x31
    x81 = 0.76238705550677388 * x49
    x82 = 0.76238705550677388 * x19
    x83 = 0.76238705550677388 * x41
    x84 = x79 + x80 + x81 + x82 + x83
    x85 = x52 * x77
    x86 = -x52
    x87 = x67 + x74
    x88 = -x68 * x71 + x87
    x89 = (
        0.76238705550677388 * x18
        + 0.76238705550677388 * x32
        + 0.76238705550677388 * x40
        + 0.76238705550677388 * x50
        + 0.76238705550677388 * x7
    )
    x90 = -5 * x64 * x69
    x91 = _rt.convex_root(
        _f0,
        _df0,
        x90,
        np.sqrt(np.maximum(0, x90))
        / np.sqrt(
            (1 / 2) * x0**4
            + (1 / 2) * x13**4
            + (1 / 2) * x22**4
            + (1 / 2) * x35**4
            + (1 / 2) * x43**4
        ),
    )
    x92 = 1 / np.sqrt(x6 + (x0 * x91 + x1) ** 2)
    x93 = 1 / np.sqrt(x31 + (x22 * x91 - x25) ** 2)
    x94 = 1 / np.sqrt(x49 + (x43 * x91 - x44) ** 2)
    x95 = x13 * x91
    x96 = 1 / np.sqrt(x19 + (x10 - x9 + x95) ** 2)
    x97 = x35 * x91
    x98 = 1 / np.sqrt(x41 + (-x23 + x24 + x97) ** 2)
    x99 = x79 * x92 + x80 * x93 + x81 * x94 + x82 * x96 + x83 * x98
    x100 = x2 * x91 + x4
    x101 = 0.76238705550677388 * x22 * x91 + x29
    x102 = x14 + 0.76238705550677388 * x95
    x103 = -0.76238705550677388 * x43 * x91 - x46
    x104 = -x36 - 0.76238705550677388 * x97
    x105 = (
        x0 * x100 * x92 + x101 * x22 * x93 + x102 * x13 * x96 - x103 * x43 * x94 - x104 * x35 * x98
    ) ** 2
    return np.where(
        np.where(x57, np.greater_equal(eps, x56), np.greater_equal(eps, x63)),
        (
            r * (-x71 * x77 * x84 * x86 - x71 * x85 * x89 + x76 * x84 * x89 + x78 * x88)
            - x52 * x65 * x86
            + x76 * x88
        )
        / (
            r * (-7.6238705550677386 * x70 * x84 * x85 + x72 * x78 + x76 * x84**2)
            - x52**2 * x65
            + x72 * x76
        ),
        (
            r
            * (
                x105 * x87
                - x75
                * x99
                * (
                    1.3116696995009707 * x100**2 * x92
                    + 1.3116696995009707 * x101**2 * x93
                    + 1.3116696995009707 * x102**2 * x96
                    + 1.3116696995009707 * x103**2 * x94
                    + 1.3116696995009707 * x104**2 * x98
                )
            )
            - x75 * x87
        )
        / (r * (x105 * x67 - x75 * x99**2) - x67 * x75),
    )


def _poissons_ratio__n5_phidefault(eps, s0, r):
    # poissons_ratio, fixed: n = 5, phi = default; 141 operations, 33 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _poissons_ratio__n5_phidefault_body(eps, s0, r)


def _poissons_ratio__n5_phidefault_body(eps, s0, r):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x5 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x7 = root0
    x8 = x0 * np.where(x1, 1, x7)
    x9 = (x8 - 1) * (x8 + 1)
    x10 = (1 / 2) * x9
    x11 = 1 / (x0)
    x12 = 0.26233393990019416 * x5
    x13 = deficit0
    x14 = (
        -0.52466787980038831 * x5 * (x13 - 2) / (14.530850560107218 * r + 2 * x13**2 - 6 * x13 + 4)
    )
    x15 = eps - np.where(x1, x12, x14)
    x16 = 1.8163563200134023 * r * x11 * x15
    x17 = -x10 + x16
    x18 = 3.6327126400268046 * r * x17
    x19 = x0**2 * np.where(x1, 1, x7**2)
    x20 = x19 + x9
    x21 = -5 * x11 * x15
    x22 = _rt.convex_root(_f0, _df0, x21, 1.0327955589886446 * np.sqrt(np.maximum(0, x21)))
    x23 = x22**2
    x24 = 0.76238705550677388 / np.sqrt(x23 + 1)
    # hi + lo = -3.0776835371752534026 (the rounding of hi added back)
    x25 = 1 / np.sqrt(((x22 - 3.0776835371752536) + 1.5604510480123677e-16) ** 2 + 1)
    # hi + lo = -0.72654252800536088590 (the rounding of hi added back)
    x26 = 1 / np.sqrt(((x22 - 0.7265425280053609) + 1.3283798985961028e-17) ** 2 + 1)
    # hi + lo = 0.72654252800536088590 (the rounding of hi added back)
    x27 = 1 / np.sqrt(((x22 + 0.7265425280053609) - 1.3283798985961028e-17) ** 2 + 1)
    # hi + lo = 3.0776835371752534026 (the rounding of hi added back)
    x28 = 1 / np.sqrt(((x22 + 3.0776835371752536) - 1.5604510480123677e-16) ** 2 + 1)
    x29 = (
        x24
        + 0.23559055644306948 * x25
        + 0.61678408419645636 * x26
        + 0.61678408419645636 * x27
        + 0.23559055644306948 * x28
    )
    x30 = 0.23559055644306948 * x22
    # hi + lo = -0.72507317707879223825 (the rounding of hi added back)
    x31 = (x30 - 0.72507317707879226) + 2.5401656102459546e-17
    # hi + lo = 0.72507317707879223825 (the rounding of hi added back)
    x32 = (x30 + 0.72507317707879226) - 2.5401656102459546e-17
    x33 = 0.61678408419645636 * x22
    # hi + lo = 0.44811986776556479729 (the rounding of hi added back)
    x34 = (-x33 + 0.44811986776556478) + 1.4000142741478882e-17
    # hi + lo = -0.44811986776556479729 (the rounding of hi added back)
    x35 = (-x33 - 0.44811986776556478) - 1.4000142741478882e-17
    x36 = (x22 * x24 + x25 * x31 - 1.0 * x26 * x34 - 1.0 * x27 * x35 + x28 * x32) ** 2
    return np.where(
        np.where(x1, np.greater_equal(eps, x12), np.greater_equal(eps, x14)),
        (x17 * (-x16 + x20) + x18) / (x17 * (x16 + x19) + x18),
        (
            r
            * (
                -x10
                * x29
                * (
                    x23 * x24
                    + 4.2446523116118637 * x25 * x31**2
                    + 1.6213129126099219 * x26 * x34**2
                    + 1.6213129126099219 * x27 * x35**2
                    + 4.2446523116118637 * x28 * x32**2
                )
                + x20 * x36
            )
            - x10 * x20
        )
        / (r * (-x10 * x29**2 + x19 * x36) - x10 * x19),
    )


def _poissons_ratio__n6(eps, s0, r, phi):
    # poissons_ratio, fixed: n = 6; 343 operations, 91 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _poissons_ratio__n6_body(eps, s0, r, phi)


def _poissons_ratio__n6_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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
    x12 = (1 / 2) * x1
    x13 = -x11 + x12
    x14 = (1 / 2) * x0
    x15 = 0.8660254037844386 * x1 + x14
    x16 = 0.62040323940139974 * x13
    x17 = 0.62040323940139974 * x15
    x18 = x16 + x17
    x19 = -x18
    x20 = x16 - x17
    x21 = -x20
    x22 = x13**2
    x23 = x15**2
    x24 = (0.38490017945975052 * x22 + 0.38490017945975052 * x23) ** (-3 / 2)
    x25 = 0.8660254037844386 * x1 - x14
    x26 = x11 + x12
    x27 = 0.62040323940139974 * x25
    x28 = 0.62040323940139974 * x26
    x29 = x27 + x28
    x30 = -x29
    x31 = -x28
    x32 = x27 + x31
    x33 = x25**2
    x34 = x26**2
    x35 = (0.38490017945975052 * x33 + 0.38490017945975052 * x34) ** (-3 / 2)
    x36 = -x32
    x37 = (
        0.19245008972987526 * x0 * x1 * x10 * x4 * x9
        + 0.19245008972987526 * x0 * x1 * x5 * x6 * x9
        + 0.19245008972987526 * x13 * x15 * x18 * x20 * x24
        + 0.19245008972987526 * x13 * x15 * x19 * x21 * x24
        - 0.19245008972987526 * x25 * x26 * x29 * x35 * x36
        - 0.19245008972987526 * x25 * x26 * x30 * x32 * x35
    )
    x38 = r**2
    x39 = eps + 1
    x40 = x39**2
    x41 = 1 / (x40)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x42 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x43 = 0.2686424829558855 * x42
    x44 = np.greater(s0, 3.7224194364083982)
    x49 = deficit0
    x50 = -0.537284965911771 * x42 * (x49 - 2) / (13.856406460551018 * r + 2 * x49**2 - 6 * x49 + 4)
    x51 = eps - np.where(x44, x43, x50)
    x52 = x51**2
    x53 = root0
    x54 = x40 * np.where(x44, 1, x53**2)
    x55 = (8 / 27) * x22 * x23 * x24 + (8 / 27) * x33 * x34 * x35 + (8 / 27) * x7 * x8 * x9
    x56 = 1 / (x39)
    x57 = r * x51 * x56
    x58 = 3.7224194364083982 * x57
    x59 = x54 + x55 * x58
    x60 = x39 * np.where(x44, 1, x53)
    x61 = (x60 - 1) * (x60 + 1)
    x62 = (1 / 2) * x61
    x63 = (1 / 4) * x9
    x64 = (1 / 4) * x24
    x65 = (1 / 4) * x35
    x66 = (
        x58
        * (
            x10**2 * x4**2 * x63
            + x18**2 * x20**2 * x64
            + x19**2 * x21**2 * x64
            + x29**2 * x36**2 * x65
            + x30**2 * x32**2 * x65
            + x5**2 * x6**2 * x63
        )
        - x62
    )
    x67 = (
        1.2408064788027995 * x0 * x1
        + 1.2408064788027995 * x13 * x15
        - 1.2408064788027995 * x25 * x26
    )
    x68 = x67**2
    x69 = 1.2408064788027995 * x7
    x70 = 1.2408064788027995 * x33
    x71 = 1.2408064788027995 * x23
    x72 = x69 + x70 + x71
    x73 = x37 * x67
    x74 = x54 + x61
    x75 = -x55 * x58 + x74
    x76 = -x37
    x77 = 1.2408064788027995 * x22 + 1.2408064788027995 * x34 + 1.2408064788027995 * x8
    x78 = -6 * x51 * x56
    x79 = _rt.convex_root(
        _f0, _df0, x78, np.sqrt(np.maximum(0, x78)) / np.sqrt(x0**4 + x15**4 + x25**4)
    )
    x80 = 1 / np.sqrt(x7 + (x0 * x79 + x1) ** 2)
    x81 = 1 / np.sqrt(x33 + (x25 * x79 - x26) ** 2)
    x82 = x15 * x79
    x83 = 1 / np.sqrt(x23 + (-x11 + x12 + x82) ** 2)
    x84 = x69 * x80 + x70 * x81 + x71 * x83
    x85 = x2 * x79 + x3
    x86 = -x85
    x87 = 0.62040323940139974 * x25 * x79 + x31
    x88 = -x87
    x89 = x16 + 0.62040323940139974 * x82
    x90 = -x89
    x91 = (
        x0 * x80 * x85
        - x0 * x80 * x86
        + x15 * x83 * x89
        - x15 * x83 * x90
        + x25 * x81 * x87
        - x25 * x81 * x88
    ) ** 2
    x92 = 1.6118548977353129 * x80
    x93 = 1.6118548977353129 * x81
    x94 = 1.6118548977353129 * x83
    return np.where(
        np.where(x44, np.greater_equal(eps, x43), np.greater_equal(eps, x50)),
        (
            r * (-x58 * x67 * x72 * x76 - x58 * x73 * x77 + x66 * x72 * x77 + x68 * x75)
            - 13.856406460551018 * x37 * x38 * x41 * x52 * x76
            + x66 * x75
        )
        / (
            r * (-7.4448388728167965 * x57 * x72 * x73 + x59 * x68 + x66 * x72**2)
            - 13.856406460551018 * x37**2 * x38 * x41 * x52
            + x59 * x66
        ),
        (
            r
            * (
                -x62
                * x84
                * (
                    x85**2 * x92
                    + x86**2 * x92
                    + x87**2 * x93
                    + x88**2 * x93
                    + x89**2 * x94
                    + x90**2 * x94
                )
                + x74 * x91
            )
            - x62 * x74
        )
        / (r * (x54 * x91 - x62 * x84**2) - x54 * x62),
    )


def _poissons_ratio__n6_phidefault(eps, s0, r):
    # poissons_ratio, fixed: n = 6, phi = default; 119 operations, 32 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _poissons_ratio__n6_phidefault_body(eps, s0, r)


def _poissons_ratio__n6_phidefault_body(eps, s0, r):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x5 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x7 = root0
    x8 = x0 * np.where(x1, 1, x7)
    x9 = (x8 - 1) * (x8 + 1)
    x10 = (1 / 2) * x9
    x11 = 1 / (x0)
    x12 = 0.2686424829558855 * x5
    x13 = deficit0
    x14 = -0.537284965911771 * x5 * (x13 - 2) / (13.856406460551018 * r + 2 * x13**2 - 6 * x13 + 4)
    x15 = eps - np.where(x1, x12, x14)
    x16 = 1.7320508075688772 * r * x11 * x15
    x17 = -x10 + x16
    x18 = 3.4641016151377544 * r * x17
    x19 = x0**2 * np.where(x1, 1, x7**2)
    x20 = x19 + x9
    x21 = -6 * x11 * x15
    x22 = _rt.convex_root(_f0, _df0, x21, 0.94280904158206336 * np.sqrt(np.maximum(0, x21)))
    x23 = x22**2
    x24 = 1.2408064788027995 / np.sqrt(x23 + 1)
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    x25 = 1 / np.sqrt(((x22 - 1.7320508075688772) - 1.0035084221806903e-16) ** 2 + 1)
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    x26 = 1 / np.sqrt(((x22 + 1.7320508075688772) + 1.0035084221806903e-16) ** 2 + 1)
    x27 = x24 + 0.62040323940139974 * x25 + 0.62040323940139974 * x26
    x28 = 0.31020161970069987 * x22
    # hi + lo = -0.53728496591177095978 (the rounding of hi added back)
    x29 = (x28 - 0.537284965911771) + 3.5507133598214609e-17
    # hi + lo = 0.53728496591177095978 (the rounding of hi added back)
    x30 = (x28 + 0.537284965911771) - 3.5507133598214609e-17
    x31 = -x29
    x32 = -x30
    x33 = (x22 * x24 + x25 * x29 - x25 * x31 + x26 * x30 - x26 * x32) ** 2
    x34 = 3.2237097954706257 * x25
    x35 = 3.2237097954706257 * x26
    return np.where(
        np.where(x1, np.greater_equal(eps, x12), np.greater_equal(eps, x14)),
        (x17 * (-x16 + x20) + x18) / (x17 * (x16 + x19) + x18),
        (
            r
            * (
                -x10 * x27 * (x23 * x24 + x29**2 * x34 + x30**2 * x35 + x31**2 * x34 + x32**2 * x35)
                + x20 * x33
            )
            - x10 * x20
        )
        / (r * (-x10 * x27**2 + x19 * x33) - x10 * x19),
    )


def relaxed_bulk_modulus(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Isotropic stiffness with the tilt relaxed, (E_dd - E_dt^2/E_tt)/(4 a): half the paper's
    bulk modulus.

    .. math::

        B_{\mathrm{rel}} = \frac{E_{\delta\delta} -
        \frac{E_{\delta\theta}^{2}}{E_{\theta\theta}}}{4 a}

    Shown (n = 4); every variant's equation is listed in the notes.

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
    The Schur complement of the tilt: on the rigid branch the tilt does not couple to
    dilation (B of the affine tensor); on the floppy branch only the area term is left.
    tests/test_moduli.py checks 2 B = bulk_modulus on both branches.

    Equations in tex/ (labels):

    - n = 4: ``eq:vm:relaxed_bulk_modulus:n4``
    - n = 4, phi omitted: ``eq:vm:relaxed_bulk_modulus:n4_phidefault``
    - n = 5: ``eq:vm:relaxed_bulk_modulus:n5``
    - n = 5, phi omitted: ``eq:vm:relaxed_bulk_modulus:n5_phidefault``
    - n = 6: ``eq:vm:relaxed_bulk_modulus:n6``
    - n = 6, phi omitted: ``eq:vm:relaxed_bulk_modulus:n6_phidefault``

    Paper: eq. (8) (K = 2 B: the conversion to the tensor's convention).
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
            _relaxed_bulk_modulus__n4_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if n == 5 and phi is None:
        return _rt.evaluate(
            _relaxed_bulk_modulus__n5_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if n == 6 and phi is None:
        return _rt.evaluate(
            _relaxed_bulk_modulus__n6_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(
            _relaxed_bulk_modulus__n4,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    if n == 5:
        return _rt.evaluate(
            _relaxed_bulk_modulus__n5,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    if n == 6:
        return _rt.evaluate(
            _relaxed_bulk_modulus__n6,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    raise ValueError(
        f"relaxed_bulk_modulus: no closed form emitted for n = {n!r}; emitted: n=4; n=5; n=6"
    )


def _relaxed_bulk_modulus__n4(eps, s0, r, phi):
    # relaxed_bulk_modulus, fixed: n = 4; 28 operations, 4 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _relaxed_bulk_modulus__n4_body(eps, s0, r, phi)


def _relaxed_bulk_modulus__n4_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = np.greater_equal(s0, 4)
    x4 = s0 - 4
    x6 = (3 / 2) * (eps + 1) ** 2 * np.where(x0, 1, root0**2) - 1 / 2
    x7 = deficit0
    return np.where(
        np.where(
            x0,
            np.greater_equal(eps, (1 / 4) * s0 - 1),
            np.greater_equal(eps, -1 / 2 * x4 * (x7 - 2) / (16 * r + 2 * x7**2 - 6 * x7 + 4)),
        ),
        4 * r + x6,
        x6,
    )


def _relaxed_bulk_modulus__n4_phidefault(eps, s0, r):
    # relaxed_bulk_modulus, fixed: n = 4, phi = default; 28 operations, 4 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _relaxed_bulk_modulus__n4_phidefault_body(eps, s0, r)


def _relaxed_bulk_modulus__n4_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = np.greater_equal(s0, 4)
    x4 = s0 - 4
    x6 = (3 / 2) * (eps + 1) ** 2 * np.where(x0, 1, root0**2) - 1 / 2
    x7 = deficit0
    return np.where(
        np.where(
            x0,
            np.greater_equal(eps, (1 / 4) * s0 - 1),
            np.greater_equal(eps, -1 / 2 * x4 * (x7 - 2) / (16 * r + 2 * x7**2 - 6 * x7 + 4)),
        ),
        4 * r + x6,
        x6,
    )


def _relaxed_bulk_modulus__n5(eps, s0, r, phi):
    # relaxed_bulk_modulus, fixed: n = 5; 28 operations, 4 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _relaxed_bulk_modulus__n5_body(eps, s0, r, phi)


def _relaxed_bulk_modulus__n5_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x4 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x6 = (3 / 2) * (eps + 1) ** 2 * np.where(x0, 1, root0**2) - 1 / 2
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
        3.6327126400268046 * r + x6,
        x6,
    )


def _relaxed_bulk_modulus__n5_phidefault(eps, s0, r):
    # relaxed_bulk_modulus, fixed: n = 5, phi = default; 28 operations, 4 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _relaxed_bulk_modulus__n5_phidefault_body(eps, s0, r)


def _relaxed_bulk_modulus__n5_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x4 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x6 = (3 / 2) * (eps + 1) ** 2 * np.where(x0, 1, root0**2) - 1 / 2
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
        3.6327126400268046 * r + x6,
        x6,
    )


def _relaxed_bulk_modulus__n6(eps, s0, r, phi):
    # relaxed_bulk_modulus, fixed: n = 6; 28 operations, 4 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _relaxed_bulk_modulus__n6_body(eps, s0, r, phi)


def _relaxed_bulk_modulus__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x4 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x6 = (3 / 2) * (eps + 1) ** 2 * np.where(x0, 1, root0**2) - 1 / 2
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
        3.4641016151377544 * r + x6,
        x6,
    )


def _relaxed_bulk_modulus__n6_phidefault(eps, s0, r):
    # relaxed_bulk_modulus, fixed: n = 6, phi = default; 28 operations, 4 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _relaxed_bulk_modulus__n6_phidefault_body(eps, s0, r)


def _relaxed_bulk_modulus__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x4 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x6 = (3 / 2) * (eps + 1) ** 2 * np.where(x0, 1, root0**2) - 1 / 2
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
        3.4641016151377544 * r + x6,
        x6,
    )


def shear_modulus(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Pure-shear modulus along the axes, (C11 + C22 - 2 C12)/4 (H = g diag(1, -1): W = 2 mu
    g^2).

    .. math::

        \mu = \frac{C_{11}}{4} - \frac{C_{12}}{2} + \frac{C_{22}}{4}

    Shown (n = 4); every variant's equation is listed in the notes.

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
    The cell follows the tissue (affine: the tilt stays at the state's theta*); the state is
    the ground-state cell under the isotropic pre-strain at its minimising tilt. Per unit
    current area, pre-stress terms included. See derive/physics/moduli.py for the
    definitions.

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
        return _rt.evaluate(
            _shear_modulus__n4_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if n == 5 and phi is None:
        return _rt.evaluate(
            _shear_modulus__n5_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if n == 6 and phi is None:
        return _rt.evaluate(
            _shear_modulus__n6_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(
            _shear_modulus__n4,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    if n == 5:
        return _rt.evaluate(
            _shear_modulus__n5,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    if n == 6:
        return _rt.evaluate(
            _shear_modulus__n6,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    raise ValueError(f"shear_modulus: no closed form emitted for n = {n!r}; emitted: n=4; n=5; n=6")


def _shear_modulus__n4(eps, s0, r, phi):
    # shear_modulus, fixed: n = 4; 94 operations, 25 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _shear_modulus__n4_body(eps, s0, r, phi)


def _shear_modulus__n4_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = eps + 1
    x1 = np.greater_equal(s0, 4)
    x5 = s0 - 4
    x7 = x0 * np.where(x1, 1, root0)
    x8 = -1 / 2 * (x7 - 1) * (x7 + 1)
    x9 = np.cos(phi)
    x10 = x9**2
    x11 = np.sin(phi)
    x12 = x11**2
    x13 = (1 / 4) * s0 - 1
    x14 = deficit0
    x15 = -1 / 2 * x5 * (x14 - 2) / (16 * r + 2 * x14**2 - 6 * x14 + 4)
    x16 = np.where(x1, x13, x15)
    x17 = 4 / x0
    x18 = x17 * (-eps + x16)
    x19 = _rt.convex_root(_f0, _df0, x18, np.sqrt(np.maximum(0, x18)) / np.sqrt(x11**4 + x9**4))
    x20 = x11 * x19 + x9
    x21 = x20**2
    x22 = 1 / np.sqrt(x12 + x21)
    x23 = x11 - x19 * x9
    x24 = x23**2
    x25 = 1 / np.sqrt(x10 + x24)
    x26 = 2 * x10 * x25 + 2 * x12 * x22
    x27 = (1 / 4) * r
    x28 = x20**2 * x22 + x21 * x22 + x23**2 * x25 + x24 * x25
    return np.where(
        np.where(x1, np.greater_equal(eps, x13), np.greater_equal(eps, x15)),
        r * x10 * x12 * x17 * (4 * eps - 4 * x16) / (np.sqrt(x10 + x12) * (x10 + x12)) + x8,
        -1 / 2 * r * x26 * x28 + x26**2 * x27 + x27 * x28**2 + x8,
    )


def _shear_modulus__n4_phidefault(eps, s0, r):
    # shear_modulus, fixed: n = 4, phi = default; 51 operations, 13 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _shear_modulus__n4_phidefault_body(eps, s0, r)


def _shear_modulus__n4_phidefault_body(eps, s0, r):
    def _f0(t):
        return 2 * t**2 / (_rt.hypot(1, t) + 1)

    def _df0(t):
        y0 = _rt.hypot(1, t)
        y1 = y0 + 1
        return -2 * t**3 / (y0 * y1**2) + 4 * t / y1

    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = eps + 1
    x1 = np.greater_equal(s0, 4)
    x5 = s0 - 4
    x7 = x0 * np.where(x1, 1, root0)
    x8 = -1 / 2 * (x7 - 1) * (x7 + 1)
    x9 = (1 / 4) * s0 - 1
    x10 = deficit0
    x11 = -1 / 2 * x5 * (x10 - 2) / (16 * r + 2 * x10**2 - 6 * x10 + 4)
    x12 = 4 * (-eps + np.where(x1, x9, x11)) / x0
    x13 = _rt.convex_root(_f0, _df0, x12, np.sqrt(np.maximum(0, x12))) ** 2
    x14 = x13 + 1
    x15 = 1 / np.sqrt(x14)
    x16 = 2 * x13 * x15 + 2
    return np.where(
        np.where(x1, np.greater_equal(eps, x9), np.greater_equal(eps, x11)),
        x8,
        -r * x15 * x16 + (1 / 4) * r * x16**2 + r / x14 + x8,
    )


def _shear_modulus__n5(eps, s0, r, phi):
    # shear_modulus, fixed: n = 5; 253 operations, 60 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _shear_modulus__n5_body(eps, s0, r, phi)


def _shear_modulus__n5_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.8119352775338693)
    x3 = 1.9059676387669346 * r
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x5 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x7 = x0 * np.where(x1, 1, root0)
    x8 = -1 / 2 * (x7 - 1) * (x7 + 1)
    x9 = np.cos(phi)
    x10 = x9**2
    x11 = np.sin(phi)
    x12 = 0.95105651629515353 * x11
    x13 = 0.30901699437494745 * x9
    x14 = -x12 + x13
    x15 = x14**2
    x16 = 0.58778525229247314 * x11
    x17 = 0.80901699437494745 * x9
    x18 = -x16 + x17
    x19 = x18**2
    x20 = x16 + x17
    x21 = x20**2
    x22 = x12 + x13
    x23 = x22**2
    x24 = (
        0.76238705550677388 * x10
        + 0.76238705550677388 * x15
        + 0.76238705550677388 * x19
        + 0.76238705550677388 * x21
        + 0.76238705550677388 * x23
    )
    x25 = (1 / 4) * r
    x26 = x11**2
    x27 = 0.76238705550677388 * x26
    x28 = 0.80901699437494745 * x11
    x29 = -x28 + 0.58778525229247314 * x9
    x30 = x29**2
    x31 = 0.76238705550677388 * x30
    x32 = 0.30901699437494745 * x11
    x33 = -x32 + 0.95105651629515353 * x9
    x34 = x33**2
    x35 = 0.76238705550677388 * x34
    x36 = x32 + 0.95105651629515353 * x9
    x37 = x36**2
    x38 = 0.76238705550677388 * x37
    x39 = x28 + 0.58778525229247314 * x9
    x40 = x39**2
    x41 = 0.76238705550677388 * x40
    x42 = x27 + x31 + x35 + x38 + x41
    x43 = (1 / 2) * r
    x44 = (
        0.33783298880026918
        * x10
        * x26
        / (
            np.sqrt(0.58123402240428867 * x10 + 0.58123402240428867 * x26)
            * (0.58123402240428867 * x10 + 0.58123402240428867 * x26)
        )
        + 0.33783298880026918
        * x15
        * x37
        / (
            np.sqrt(0.58123402240428867 * x15 + 0.58123402240428867 * x37)
            * (0.58123402240428867 * x15 + 0.58123402240428867 * x37)
        )
        + 0.33783298880026918
        * x19
        * x40
        / (
            np.sqrt(0.58123402240428867 * x19 + 0.58123402240428867 * x40)
            * (0.58123402240428867 * x19 + 0.58123402240428867 * x40)
        )
        + 0.33783298880026918
        * x21
        * x30
        / (
            np.sqrt(0.58123402240428867 * x21 + 0.58123402240428867 * x30)
            * (0.58123402240428867 * x21 + 0.58123402240428867 * x30)
        )
        + 0.33783298880026918
        * x23
        * x34
        / (
            np.sqrt(0.58123402240428867 * x23 + 0.58123402240428867 * x34)
            * (0.58123402240428867 * x23 + 0.58123402240428867 * x34)
        )
    )
    x45 = 1 / (x0)
    x46 = 0.26233393990019416 * x5
    x47 = deficit0
    x48 = (
        -0.52466787980038831 * x5 * (x47 - 2) / (14.530850560107218 * r + 2 * x47**2 - 6 * x47 + 4)
    )
    x49 = eps - np.where(x1, x46, x48)
    x50 = x3 * x45 * x49
    x51 = -5 * x45 * x49
    x52 = _rt.convex_root(
        _f0,
        _df0,
        x51,
        np.sqrt(np.maximum(0, x51))
        / np.sqrt(
            (1 / 2) * x11**4
            + (1 / 2) * x29**4
            + (1 / 2) * x33**4
            + (1 / 2) * x36**4
            + (1 / 2) * x39**4
        ),
    )
    x53 = x11 * x52
    x54 = 1 / np.sqrt(x26 + (x53 + x9) ** 2)
    x55 = 1 / np.sqrt(x30 + (-x20 + x29 * x52) ** 2)
    x56 = 1 / np.sqrt(x34 + (-x22 + x33 * x52) ** 2)
    x57 = x36 * x52
    x58 = 1 / np.sqrt(x37 + (-x12 + x13 + x57) ** 2)
    x59 = x39 * x52
    x60 = 1 / np.sqrt(x40 + (-x16 + x17 + x59) ** 2)
    x61 = x27 * x54 + x31 * x55 + x35 * x56 + x38 * x58 + x41 * x60
    x62 = (
        1.3116696995009707 * x54 * (0.76238705550677388 * x53 + 0.76238705550677388 * x9) ** 2
        + 1.3116696995009707
        * x55
        * (-0.76238705550677388 * x20 + 0.76238705550677388 * x29 * x52) ** 2
        + 1.3116696995009707
        * x56
        * (0.76238705550677388 * x22 - 0.76238705550677388 * x33 * x52) ** 2
        + 1.3116696995009707 * x58 * (0.76238705550677388 * x14 + 0.76238705550677388 * x57) ** 2
        + 1.3116696995009707 * x60 * (-0.76238705550677388 * x18 - 0.76238705550677388 * x59) ** 2
    )
    return np.where(
        np.where(x1, np.greater_equal(eps, x46), np.greater_equal(eps, x48)),
        x24**2 * x25 - x24 * x42 * x43 + x25 * x42**2 + 2 * x44 * x50 + x8,
        x25 * x61**2 + x25 * x62**2 - x43 * x61 * x62 + x8,
    )


def _shear_modulus__n5_phidefault(eps, s0, r):
    # shear_modulus, fixed: n = 5, phi = default; 112 operations, 23 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _shear_modulus__n5_phidefault_body(eps, s0, r)


def _shear_modulus__n5_phidefault_body(eps, s0, r):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x5 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x7 = x0 * np.where(x1, 1, root0)
    x8 = -1 / 2 * (x7 - 1) * (x7 + 1)
    x9 = 1 / (x0)
    x10 = 0.26233393990019416 * x5
    x11 = deficit0
    x12 = (
        -0.52466787980038831 * x5 * (x11 - 2) / (14.530850560107218 * r + 2 * x11**2 - 6 * x11 + 4)
    )
    x13 = eps - np.where(x1, x10, x12)
    x14 = -5 * x13 * x9
    x15 = _rt.convex_root(_f0, _df0, x14, 1.0327955589886446 * np.sqrt(np.maximum(0, x14)))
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
        np.where(x1, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        1.8163563200134023 * r * x13 * x9 + x8,
        -1 / 2 * r * x22 * x26 + x22**2 * x23 + x23 * x26**2 + x8,
    )


def _shear_modulus__n6(eps, s0, r, phi):
    # shear_modulus, fixed: n = 6; 176 operations, 50 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _shear_modulus__n6_body(eps, s0, r, phi)


def _shear_modulus__n6_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = np.cos(phi)
    x1 = x0**2
    x2 = np.sin(phi)
    x3 = 0.8660254037844386 * x2
    x4 = (1 / 2) * x0
    x5 = -x3 + x4
    x6 = x5**2
    x7 = x3 + x4
    x8 = x7**2
    x9 = 1.2408064788027995 * x1 + 1.2408064788027995 * x6 + 1.2408064788027995 * x8
    x10 = (1 / 4) * r
    x11 = x2**2
    x12 = 1.2408064788027995 * x11
    x13 = (1 / 2) * x2
    x14 = 0.8660254037844386 * x0 - x13
    x15 = x14**2
    x16 = 1.2408064788027995 * x15
    x17 = 0.8660254037844386 * x0 + x13
    x18 = x17**2
    x19 = 1.2408064788027995 * x18
    x20 = x12 + x16 + x19
    x21 = eps + 1
    x22 = np.greater(s0, 3.7224194364083982)
    x24 = 1.8612097182041991 * r
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x26 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x28 = x21 * np.where(x22, 1, root0)
    x29 = -1 / 2 * (x28 - 1) * (x28 + 1)
    x30 = (1 / 2) * r
    x31 = (
        (8 / 27)
        * x1
        * x11
        / (
            np.sqrt(0.38490017945975052 * x1 + 0.38490017945975052 * x11)
            * (0.38490017945975052 * x1 + 0.38490017945975052 * x11)
        )
        + (8 / 27)
        * x15
        * x8
        / (
            np.sqrt(0.38490017945975052 * x15 + 0.38490017945975052 * x8)
            * (0.38490017945975052 * x15 + 0.38490017945975052 * x8)
        )
        + (8 / 27)
        * x18
        * x6
        / (
            np.sqrt(0.38490017945975052 * x18 + 0.38490017945975052 * x6)
            * (0.38490017945975052 * x18 + 0.38490017945975052 * x6)
        )
    )
    x32 = 1 / (x21)
    x33 = 0.2686424829558855 * x26
    x34 = deficit0
    x35 = -0.537284965911771 * x26 * (x34 - 2) / (13.856406460551018 * r + 2 * x34**2 - 6 * x34 + 4)
    x36 = eps - np.where(x22, x33, x35)
    x37 = x24 * x32 * x36
    x38 = -6 * x32 * x36
    x39 = _rt.convex_root(
        _f0, _df0, x38, np.sqrt(np.maximum(0, x38)) / np.sqrt(x14**4 + x17**4 + x2**4)
    )
    x40 = x2 * x39
    x41 = 1 / np.sqrt(x11 + (x0 + x40) ** 2)
    x42 = 1 / np.sqrt(x15 + (x14 * x39 - x7) ** 2)
    x43 = x17 * x39
    x44 = 1 / np.sqrt(x18 + (-x3 + x4 + x43) ** 2)
    x45 = x12 * x41 + x16 * x42 + x19 * x44
    x46 = 0.62040323940139974 * x0 + 0.62040323940139974 * x40
    x47 = 1.6118548977353129 * x41
    x48 = 0.62040323940139974 * x14 * x39 - 0.62040323940139974 * x7
    x49 = 1.6118548977353129 * x42
    x50 = 0.62040323940139974 * x43 + 0.62040323940139974 * x5
    x51 = 1.6118548977353129 * x44
    x52 = 2 * x46**2 * x47 + 2 * x48**2 * x49 + 2 * x50**2 * x51
    return np.where(
        np.where(x22, np.greater_equal(eps, x33), np.greater_equal(eps, x35)),
        x10 * x20**2 + x10 * x9**2 - x20 * x30 * x9 + x29 + 2 * x31 * x37,
        x10 * x45**2 + x10 * x52**2 + x29 - x30 * x45 * x52,
    )


def _shear_modulus__n6_phidefault(eps, s0, r):
    # shear_modulus, fixed: n = 6, phi = default; 86 operations, 24 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _shear_modulus__n6_phidefault_body(eps, s0, r)


def _shear_modulus__n6_phidefault_body(eps, s0, r):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x5 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x7 = x0 * np.where(x1, 1, root0)
    x8 = -1 / 2 * (x7 - 1) * (x7 + 1)
    x9 = 1 / (x0)
    x10 = 0.2686424829558855 * x5
    x11 = deficit0
    x12 = -0.537284965911771 * x5 * (x11 - 2) / (13.856406460551018 * r + 2 * x11**2 - 6 * x11 + 4)
    x13 = eps - np.where(x1, x10, x12)
    x14 = -6 * x13 * x9
    x15 = _rt.convex_root(_f0, _df0, x14, 0.94280904158206336 * np.sqrt(np.maximum(0, x14)))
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
        np.where(x1, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        1.7320508075688772 * r * x13 * x9 + x8,
        -1 / 2 * r * x20 * x27 + x20**2 * x21 + x21 * x27**2 + x8,
    )


def simple_shear_modulus(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Simple-shear modulus d^2 W/dg^2 for H = g e_x e_y^T (displacement along the shear axis
    x).

    .. math::

        \mu_{xy} = \partial_{\gamma}^{2} W_{xy}

    Shown (n = 4); every variant's equation is listed in the notes.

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
    The cell follows the tissue (affine: the tilt stays at the state's theta*); the state is
    the ground-state cell under the isotropic pre-strain at its minimising tilt. Per unit
    current area, pre-stress terms included. See derive/physics/moduli.py for the
    definitions. A simple shear is the diagonal pure shear plus a rotation; the rotation
    costs nothing, but the pre-stress makes it count: the moduli along x and along y differ
    by the normal stress difference.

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
        return _rt.evaluate(
            _simple_shear_modulus__n4_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if n == 5 and phi is None:
        return _rt.evaluate(
            _simple_shear_modulus__n5_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if n == 6 and phi is None:
        return _rt.evaluate(
            _simple_shear_modulus__n6_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(
            _simple_shear_modulus__n4,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    if n == 5:
        return _rt.evaluate(
            _simple_shear_modulus__n5,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    if n == 6:
        return _rt.evaluate(
            _simple_shear_modulus__n6,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    raise ValueError(
        f"simple_shear_modulus: no closed form emitted for n = {n!r}; emitted: n=4; n=5; n=6"
    )


def _simple_shear_modulus__n4(eps, s0, r, phi):
    # simple_shear_modulus, fixed: n = 4; 81 operations, 22 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _simple_shear_modulus__n4_body(eps, s0, r, phi)


def _simple_shear_modulus__n4_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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
    x17 = _rt.convex_root(_f0, _df0, x16, np.sqrt(np.maximum(0, x16)) / np.sqrt(x1**4 + x4**4))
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
    # simple_shear_modulus, fixed: n = 4, phi = default; 38 operations, 10 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _simple_shear_modulus__n4_phidefault_body(eps, s0, r)


def _simple_shear_modulus__n4_phidefault_body(eps, s0, r):
    def _f0(t):
        return 2 * t**2 / (_rt.hypot(1, t) + 1)

    def _df0(t):
        y0 = _rt.hypot(1, t)
        y1 = y0 + 1
        return -2 * t**3 / (y0 * y1**2) + 4 * t / y1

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
    x9 = _rt.convex_root(_f0, _df0, x8, np.sqrt(np.maximum(0, x8))) ** 2
    return np.where(
        np.where(x2, np.greater_equal(eps, x1), np.greater_equal(eps, x6)),
        x0 * x4 * (4 * eps - 4 * x7),
        4 * r * x9 / (x9 + 1),
    )


def _simple_shear_modulus__n5(eps, s0, r, phi):
    # simple_shear_modulus, fixed: n = 5; 189 operations, 38 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _simple_shear_modulus__n5_body(eps, s0, r, phi)


def _simple_shear_modulus__n5_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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
    x35 = _rt.convex_root(
        _f0,
        _df0,
        x34,
        np.sqrt(np.maximum(0, x34))
        / np.sqrt(
            (1 / 2) * x0**4
            + (1 / 2) * x14**4
            + (1 / 2) * x15**4
            + (1 / 2) * x7**4
            + (1 / 2) * x9**4
        ),
    )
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
    # simple_shear_modulus, fixed: n = 5, phi = default; 77 operations, 11 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _simple_shear_modulus__n5_phidefault_body(eps, s0, r)


def _simple_shear_modulus__n5_phidefault_body(eps, s0, r):
    def _f0(t):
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

    def _df0(t):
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
    x9 = _rt.convex_root(_f0, _df0, x8, 1.0327955589886446 * np.sqrt(np.maximum(0, x8)))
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
    # simple_shear_modulus, fixed: n = 6; 128 operations, 38 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _simple_shear_modulus__n6_body(eps, s0, r, phi)


def _simple_shear_modulus__n6_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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
    x30 = _rt.convex_root(
        _f0, _df0, x29, np.sqrt(np.maximum(0, x29)) / np.sqrt(x0**4 + x6**4 + x7**4)
    )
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
    # simple_shear_modulus, fixed: n = 6, phi = default; 61 operations, 14 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _simple_shear_modulus__n6_phidefault_body(eps, s0, r)


def _simple_shear_modulus__n6_phidefault_body(eps, s0, r):
    def _f0(t):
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

    def _df0(t):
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
    x9 = _rt.convex_root(_f0, _df0, x8, 0.94280904158206336 * np.sqrt(np.maximum(0, x8)))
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
    r"""Smallest pure-shear modulus over the orientation of the shear axis (the smaller
    eigenvalue of the tensor's pure-shear block), 45 degrees from the stiffest.

    .. math::

        \mu_{\min} = \frac{C_{11}}{8} - \frac{C_{12}}{4} + \frac{C_{22}}{8} +
        \frac{C_{33}}{2} - \sqrt{\left(\frac{C_{13}}{2} - \frac{C_{23}}{2}\right)^{2} +
        \left(\frac{C_{11}}{8} - \frac{C_{12}}{4} + \frac{C_{22}}{8} -
        \frac{C_{33}}{2}\right)^{2}}

    Shown (n = 4); every variant's equation is listed in the notes.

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
    The cell follows the tissue (affine: the tilt stays at the state's theta*); the state is
    the ground-state cell under the isotropic pre-strain at its minimising tilt. Per unit
    current area, pre-stress terms included. See derive/physics/moduli.py for the
    definitions. The pure-shear modulus along the stretch axis alpha is mu(alpha) = mean +
    half-gap cos(4 (alpha - alpha_mu)): the extremes are 45 degrees apart. On the floppy
    branch the smallest is (1 - a)/2 exactly, a the current cell area: the strain that keeps
    both the area and the perimeter to first order.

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
        return _rt.evaluate(
            _softest_shear_modulus__n4_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if n == 5 and phi is None:
        return _rt.evaluate(
            _softest_shear_modulus__n5_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if n == 6 and phi is None:
        return _rt.evaluate(
            _softest_shear_modulus__n6_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(
            _softest_shear_modulus__n4,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    if n == 5:
        return _rt.evaluate(
            _softest_shear_modulus__n5,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    if n == 6:
        return _rt.evaluate(
            _softest_shear_modulus__n6,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    raise ValueError(
        f"softest_shear_modulus: no closed form emitted for n = {n!r}; emitted: n=4; n=5; n=6"
    )


def _softest_shear_modulus__n4(eps, s0, r, phi):
    # softest_shear_modulus, fixed: n = 4; 8 operations, 1 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _softest_shear_modulus__n4_body(eps, s0, r, phi)


def _softest_shear_modulus__n4_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x1 = eps - (eps + 1) * np.where(np.greater_equal(s0, 4), 0, deficit0)
    return -1 / 2 * x1 * (x1 + 2)


def _softest_shear_modulus__n4_phidefault(eps, s0, r):
    # softest_shear_modulus, fixed: n = 4, phi = default; 8 operations, 1 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _softest_shear_modulus__n4_phidefault_body(eps, s0, r)


def _softest_shear_modulus__n4_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x1 = eps - (eps + 1) * np.where(np.greater_equal(s0, 4), 0, deficit0)
    return -1 / 2 * x1 * (x1 + 2)


def _softest_shear_modulus__n5(eps, s0, r, phi):
    # softest_shear_modulus, fixed: n = 5; 31 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _softest_shear_modulus__n5_body(eps, s0, r, phi)


def _softest_shear_modulus__n5_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x3 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x4 = deficit0
    x5 = eps - x0 * np.where(x1, 0, x4)
    x6 = -1 / 2 * x5 * (x5 + 2)
    x7 = 0.26233393990019416 * x3
    x8 = -0.52466787980038831 * x3 * (x4 - 2) / (14.530850560107218 * r + 2 * x4**2 - 6 * x4 + 4)
    return np.where(
        np.where(x1, np.greater_equal(eps, x7), np.greater_equal(eps, x8)),
        1.8163563200134023 * r * (eps - np.where(x1, x7, x8)) / x0 + x6,
        x6,
    )


def _softest_shear_modulus__n5_phidefault(eps, s0, r):
    # softest_shear_modulus, fixed: n = 5, phi = default; 31 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _softest_shear_modulus__n5_phidefault_body(eps, s0, r)


def _softest_shear_modulus__n5_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x3 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x4 = deficit0
    x5 = eps - x0 * np.where(x1, 0, x4)
    x6 = -1 / 2 * x5 * (x5 + 2)
    x7 = 0.26233393990019416 * x3
    x8 = -0.52466787980038831 * x3 * (x4 - 2) / (14.530850560107218 * r + 2 * x4**2 - 6 * x4 + 4)
    return np.where(
        np.where(x1, np.greater_equal(eps, x7), np.greater_equal(eps, x8)),
        1.8163563200134023 * r * (eps - np.where(x1, x7, x8)) / x0 + x6,
        x6,
    )


def _softest_shear_modulus__n6(eps, s0, r, phi):
    # softest_shear_modulus, fixed: n = 6; 31 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _softest_shear_modulus__n6_body(eps, s0, r, phi)


def _softest_shear_modulus__n6_body(eps, s0, r, phi):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x3 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x4 = deficit0
    x5 = eps - x0 * np.where(x1, 0, x4)
    x6 = -1 / 2 * x5 * (x5 + 2)
    x7 = 0.2686424829558855 * x3
    x8 = -0.537284965911771 * x3 * (x4 - 2) / (13.856406460551018 * r + 2 * x4**2 - 6 * x4 + 4)
    return np.where(
        np.where(x1, np.greater_equal(eps, x7), np.greater_equal(eps, x8)),
        1.7320508075688772 * r * (eps - np.where(x1, x7, x8)) / x0 + x6,
        x6,
    )


def _softest_shear_modulus__n6_phidefault(eps, s0, r):
    # softest_shear_modulus, fixed: n = 6, phi = default; 31 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _softest_shear_modulus__n6_phidefault_body(eps, s0, r)


def _softest_shear_modulus__n6_phidefault_body(eps, s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x3 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x4 = deficit0
    x5 = eps - x0 * np.where(x1, 0, x4)
    x6 = -1 / 2 * x5 * (x5 + 2)
    x7 = 0.2686424829558855 * x3
    x8 = -0.537284965911771 * x3 * (x4 - 2) / (13.856406460551018 * r + 2 * x4**2 - 6 * x4 + 4)
    return np.where(
        np.where(x1, np.greater_equal(eps, x7), np.greater_equal(eps, x8)),
        1.7320508075688772 * r * (eps - np.where(x1, x7, x8)) / x0 + x6,
        x6,
    )


def stiffest_shear_axis(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Angle alpha_mu in (-pi/4, pi/4] from x (the tilt's shear axis) of the stretch axis of
    the stiffest pure shear; NaN where every axis is principal.

    .. math::

        \alpha_{\mu} = \frac{\operatorname{atan2}\left(C_{13} - C_{23}, \frac{C_{11}}{4} -
        \frac{C_{12}}{2} + \frac{C_{22}}{4} - C_{33}\right)}{4}

    Shown (n = 4); every variant's equation is listed in the notes.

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
        Also where r is not > 0 (at r = 0 the shear response is isotropic ((1 - a)/2 along
        every axis): no axis is principal).
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    The cell follows the tissue (affine: the tilt stays at the state's theta*); the state is
    the ground-state cell under the isotropic pre-strain at its minimising tilt. Per unit
    current area, pre-stress terms included. See derive/physics/moduli.py for the
    definitions. The pure-shear modulus along the stretch axis alpha is mu(alpha) = mean +
    half-gap cos(4 (alpha - alpha_mu)): the extremes are 45 degrees apart. On the floppy
    branch the smallest is (1 - a)/2 exactly, a the current cell area: the strain that keeps
    both the area and the perimeter to first order. NaN on the rigid branch for n != 4,
    where the tensor is isotropic; for the square there it is the axis of its cubic symmetry
    that is stiffer in shear.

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
            "at r = 0 the shear response is isotropic ((1 - a)/2 along every axis): no axis is principal",
        ),
    )
    if n == 4 and phi is None:
        return _rt.evaluate(
            _stiffest_shear_axis__n4_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
            checks=requires,
        )
    if n == 5 and phi is None:
        return _rt.evaluate(
            _stiffest_shear_axis__n5_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
            checks=requires,
        )
    if n == 6 and phi is None:
        return _rt.evaluate(
            _stiffest_shear_axis__n6_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
            checks=requires,
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(
            _stiffest_shear_axis__n4,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
            checks=requires,
        )
    if n == 5:
        return _rt.evaluate(
            _stiffest_shear_axis__n5,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
            checks=requires,
        )
    if n == 6:
        return _rt.evaluate(
            _stiffest_shear_axis__n6,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
            checks=requires,
        )
    raise ValueError(
        f"stiffest_shear_axis: no closed form emitted for n = {n!r}; emitted: n=4; n=5; n=6"
    )


def _stiffest_shear_axis__n4(eps, s0, r, phi):
    # stiffest_shear_axis, fixed: n = 4; 120 operations, 35 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_axis__n4_body(eps, s0, r, phi)


def _stiffest_shear_axis__n4_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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
    x11 = _rt.convex_root(_f0, _df0, x10, np.sqrt(np.maximum(0, x10)) / np.sqrt(x7**4 + x9**4))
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
    # stiffest_shear_axis, fixed: n = 4, phi = default; 47 operations, 11 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_axis__n4_phidefault_body(eps, s0, r)


def _stiffest_shear_axis__n4_phidefault_body(eps, s0, r):
    def _f0(t):
        return 2 * t**2 / (_rt.hypot(1, t) + 1)

    def _df0(t):
        y0 = _rt.hypot(1, t)
        y1 = y0 + 1
        return -2 * t**3 / (y0 * y1**2) + 4 * t / y1

    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = np.greater_equal(s0, 4)
    x1 = (1 / 4) * s0 - 1
    x2 = s0 - 4
    x4 = deficit0
    x5 = -1 / 2 * x2 * (x4 - 2) / (16 * r + 2 * x4**2 - 6 * x4 + 4)
    x6 = 4 * (-eps + np.where(x0, x1, x5)) / (eps + 1)
    x7 = _rt.convex_root(_f0, _df0, x6, np.sqrt(np.maximum(0, x6)))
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
    # stiffest_shear_axis, fixed: n = 5; 258 operations, 80 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_axis__n5_body(eps, s0, r, phi)


def _stiffest_shear_axis__n5_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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
    x18 = _rt.convex_root(
        _f0,
        _df0,
        x9,
        np.sqrt(np.maximum(0, x9))
        / np.sqrt(
            (1 / 2) * x12**4
            + (1 / 2) * x15**4
            + (1 / 2) * x16**4
            + (1 / 2) * x17**4
            + (1 / 2) * x6**4
        ),
    )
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
    # stiffest_shear_axis, fixed: n = 5, phi = default; 169 operations, 45 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_axis__n5_phidefault_body(eps, s0, r)


def _stiffest_shear_axis__n5_phidefault_body(eps, s0, r):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x1 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x2 = 0.26233393990019416 * x1
    x4 = deficit0
    x5 = -0.52466787980038831 * x1 * (x4 - 2) / (14.530850560107218 * r + 2 * x4**2 - 6 * x4 + 4)
    x6 = 5 * (-eps + np.where(x0, x2, x5)) / (eps + 1)
    x7 = _rt.convex_root(_f0, _df0, x6, 1.0327955589886446 * np.sqrt(np.maximum(0, x6)))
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
    # stiffest_shear_axis, fixed: n = 6; 191 operations, 64 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_axis__n6_body(eps, s0, r, phi)


def _stiffest_shear_axis__n6_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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
    x14 = _rt.convex_root(
        _f0, _df0, x9, np.sqrt(np.maximum(0, x9)) / np.sqrt(x12**4 + x13**4 + x6**4)
    )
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
    # stiffest_shear_axis, fixed: n = 6, phi = default; 133 operations, 36 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_axis__n6_phidefault_body(eps, s0, r)


def _stiffest_shear_axis__n6_phidefault_body(eps, s0, r):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x1 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x2 = 0.2686424829558855 * x1
    x4 = deficit0
    x5 = -0.537284965911771 * x1 * (x4 - 2) / (13.856406460551018 * r + 2 * x4**2 - 6 * x4 + 4)
    x6 = 6 * (-eps + np.where(x0, x2, x5)) / (eps + 1)
    x7 = _rt.convex_root(_f0, _df0, x6, 0.94280904158206336 * np.sqrt(np.maximum(0, x6)))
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
    r"""Largest pure-shear modulus over the orientation of the shear axis (the larger eigenvalue
    of the tensor's pure-shear block).

    .. math::

        \mu_{\max} = \frac{C_{11}}{8} - \frac{C_{12}}{4} + \frac{C_{22}}{8} +
        \frac{C_{33}}{2} + \sqrt{\left(\frac{C_{13}}{2} - \frac{C_{23}}{2}\right)^{2} +
        \left(\frac{C_{11}}{8} - \frac{C_{12}}{4} + \frac{C_{22}}{8} -
        \frac{C_{33}}{2}\right)^{2}}

    Shown (n = 4); every variant's equation is listed in the notes.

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
    The cell follows the tissue (affine: the tilt stays at the state's theta*); the state is
    the ground-state cell under the isotropic pre-strain at its minimising tilt. Per unit
    current area, pre-stress terms included. See derive/physics/moduli.py for the
    definitions. The pure-shear modulus along the stretch axis alpha is mu(alpha) = mean +
    half-gap cos(4 (alpha - alpha_mu)): the extremes are 45 degrees apart. On the floppy
    branch the smallest is (1 - a)/2 exactly, a the current cell area: the strain that keeps
    both the area and the perimeter to first order. Its axis: stiffest_shear_axis.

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
        return _rt.evaluate(
            _stiffest_shear_modulus__n4_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if n == 5 and phi is None:
        return _rt.evaluate(
            _stiffest_shear_modulus__n5_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if n == 6 and phi is None:
        return _rt.evaluate(
            _stiffest_shear_modulus__n6_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(
            _stiffest_shear_modulus__n4,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    if n == 5:
        return _rt.evaluate(
            _stiffest_shear_modulus__n5,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    if n == 6:
        return _rt.evaluate(
            _stiffest_shear_modulus__n6,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    raise ValueError(
        f"stiffest_shear_modulus: no closed form emitted for n = {n!r}; emitted: n=4; n=5; n=6"
    )


def _stiffest_shear_modulus__n4(eps, s0, r, phi):
    # stiffest_shear_modulus, fixed: n = 4; 116 operations, 31 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_modulus__n4_body(eps, s0, r, phi)


def _stiffest_shear_modulus__n4_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = eps + 1
    x1 = np.greater_equal(s0, 4)
    x3 = s0 - 4
    x4 = deficit0
    x5 = eps - x0 * np.where(x1, 0, x4)
    x6 = -1 / 2 * x5 * (x5 + 2)
    x7 = (1 / 4) * s0 - 1
    x8 = -1 / 2 * x3 * (x4 - 2) / (16 * r + 2 * x4**2 - 6 * x4 + 4)
    x9 = eps - np.where(x1, x7, x8)
    x10 = 4 / x0
    x11 = -x10 * x9
    x12 = np.sin(phi)
    x13 = np.cos(phi)
    x14 = _rt.convex_root(_f0, _df0, x11, np.sqrt(np.maximum(0, x11)) / np.sqrt(x12**4 + x13**4))
    x15 = x12**2
    x16 = x12 * x14 + x13
    x17 = x16**2
    x18 = 1 / np.sqrt(x15 + x17)
    x19 = x13**2
    x20 = x12 - x13 * x14
    x21 = x20**2
    x22 = 1 / np.sqrt(x19 + x21)
    x23 = 2 * x12 * x13
    x24 = x14 * x15 + x23
    x25 = x18 / (_rt.hypot(x16, x12) + 1)
    x26 = x14 * x19 - x23
    x27 = x22 / (_rt.hypot(x20, x13) + 1)
    x28 = -x15
    x29 = (1 / 2) * x24
    x30 = -x19
    x31 = (1 / 2) * x26
    return np.where(
        np.where(x1, np.greater_equal(eps, x7), np.greater_equal(eps, x8)),
        r * x10 * x9 + x6,
        r
        * x14**2
        * (
            (2 * x15 * x18 + 2 * x19 * x22 - x23 * x24 * x25 + x23 * x26 * x27) ** 2
            + (
                x29 * (-x25 * (x16**2 + x28) + 1)
                + x29 * (-x25 * (x17 + x28) + 1)
                + x31 * (-x27 * (x20**2 + x30) + 1)
                + x31 * (-x27 * (x21 + x30) + 1)
            )
            ** 2
        )
        + x6,
    )


def _stiffest_shear_modulus__n4_phidefault(eps, s0, r):
    # stiffest_shear_modulus, fixed: n = 4, phi = default; 54 operations, 14 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_modulus__n4_phidefault_body(eps, s0, r)


def _stiffest_shear_modulus__n4_phidefault_body(eps, s0, r):
    def _f0(t):
        return 2 * t**2 / (_rt.hypot(1, t) + 1)

    def _df0(t):
        y0 = _rt.hypot(1, t)
        y1 = y0 + 1
        return -2 * t**3 / (y0 * y1**2) + 4 * t / y1

    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = eps + 1
    x1 = np.greater_equal(s0, 4)
    x3 = s0 - 4
    x4 = deficit0
    x5 = eps - x0 * np.where(x1, 0, x4)
    x6 = -1 / 2 * x5 * (x5 + 2)
    x7 = (1 / 4) * s0 - 1
    x8 = -1 / 2 * x3 * (x4 - 2) / (16 * r + 2 * x4**2 - 6 * x4 + 4)
    x9 = eps - np.where(x1, x7, x8)
    x10 = 4 / x0
    x11 = -x10 * x9
    x12 = _rt.convex_root(_f0, _df0, x11, np.sqrt(np.maximum(0, x11)))
    x13 = x12**2
    x14 = x13 + 1
    return np.where(
        np.where(x1, np.greater_equal(eps, x7), np.greater_equal(eps, x8)),
        r * x10 * x9 + x6,
        r * x13 * (x13 * (1 - (x13 - 1) / (np.sqrt(x14) * (_rt.hypot(1, x12) + 1))) ** 2 + 4 / x14)
        + x6,
    )


def _stiffest_shear_modulus__n5(eps, s0, r, phi):
    # stiffest_shear_modulus, fixed: n = 5; 258 operations, 68 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_modulus__n5_body(eps, s0, r, phi)


def _stiffest_shear_modulus__n5_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x3 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x4 = deficit0
    x5 = eps - x0 * np.where(x1, 0, x4)
    x6 = -1 / 2 * x5 * (x5 + 2)
    x7 = 1 / (x0)
    x8 = 0.26233393990019416 * x3
    x9 = -0.52466787980038831 * x3 * (x4 - 2) / (14.530850560107218 * r + 2 * x4**2 - 6 * x4 + 4)
    x10 = eps - np.where(x1, x8, x9)
    x11 = -5 * x10 * x7
    x12 = np.sin(phi)
    x13 = 0.80901699437494745 * x12
    x14 = np.cos(phi)
    x15 = x13 - 0.58778525229247314 * x14
    x16 = -x15
    x17 = 0.30901699437494745 * x12
    x18 = -0.95105651629515353 * x14 + x17
    x19 = -x18
    x20 = 0.95105651629515353 * x14 + x17
    x21 = x13 + 0.58778525229247314 * x14
    x22 = _rt.convex_root(
        _f0,
        _df0,
        x11,
        np.sqrt(np.maximum(0, x11))
        / np.sqrt(
            (1 / 2) * x12**4
            + (1 / 2) * x16**4
            + (1 / 2) * x19**4
            + (1 / 2) * x20**4
            + (1 / 2) * x21**4
        ),
    )
    x23 = x12 * x14
    x24 = x12**2
    x25 = 0.58123402240428867 * x24
    x26 = x22 * x25 + 1.1624680448085773 * x23
    x27 = x12 * x22
    x28 = x14 + x27
    x29 = 1 / np.sqrt(x24 + x28**2)
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x30 = x29 / (
        (0.76238705550677388 * _rt.hypot(x28, x12) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    x31 = 0.95105651629515353 * x12
    x32 = 0.30901699437494745 * x14
    x33 = -x31 + x32
    x34 = x20 * x33
    x35 = x20**2
    x36 = 0.58123402240428867 * x35
    x37 = x22 * x36 + 1.1624680448085773 * x34
    x38 = x20 * x22
    x39 = -x31 + x32 + x38
    x40 = 1 / np.sqrt(x35 + x39**2)
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x41 = x40 / (
        (0.76238705550677388 * _rt.hypot(x20, x39) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    x42 = 0.58778525229247314 * x12
    x43 = 0.80901699437494745 * x14
    x44 = -x42 + x43
    x45 = x21**2
    x46 = 0.58123402240428867 * x45
    x47 = 1.1624680448085773 * x21 * x44 + x22 * x46
    x48 = x21 * x22
    x49 = -x42 + x43 + x48
    x50 = 1 / np.sqrt(x45 + x49**2)
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x51 = x50 / (
        (0.76238705550677388 * _rt.hypot(x21, x49) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    x52 = x42 + x43
    x53 = x16**2
    x54 = 0.58123402240428867 * x53
    x55 = -1.1624680448085773 * x16 * x52 + x22 * x54
    x56 = x16 * x22
    x57 = x52 - x56
    x58 = 1 / np.sqrt(x53 + x57**2)
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x59 = x58 / (
        (0.76238705550677388 * _rt.hypot(x15, x57) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    x60 = x31 + x32
    x61 = x19 * x60
    x62 = x19**2
    x63 = 0.58123402240428867 * x62
    x64 = x22 * x63 - 1.1624680448085773 * x61
    x65 = x19 * x22
    x66 = x60 - x65
    x67 = 1 / np.sqrt(x62 + x66**2)
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x68 = x67 / (
        (0.76238705550677388 * _rt.hypot(x18, x66) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    # hi + lo = 1.3116696995009707560 (the rounding of hi added back)
    return np.where(
        np.where(x1, np.greater_equal(eps, x8), np.greater_equal(eps, x9)),
        1.8163563200134023 * r * x10 * x7 + x6,
        r
        * x22**2
        * (
            (
                (1 / 2)
                * x26
                * (
                    (
                        -1.7204774005889669
                        * x30
                        * (-x25 + (0.76238705550677388 * x14 + 0.76238705550677388 * x27) ** 2)
                        + 1.3116696995009707
                    )
                    + 7.991988967956578e-17
                )
                + (1 / 2)
                * x37
                * (
                    (
                        -1.7204774005889669
                        * x41
                        * (-x36 + (0.76238705550677388 * x33 + 0.76238705550677388 * x38) ** 2)
                        + 1.3116696995009707
                    )
                    + 7.991988967956578e-17
                )
                + (1 / 2)
                * x47
                * (
                    (
                        -1.7204774005889669
                        * x51
                        * (-x46 + (-0.76238705550677388 * x44 - 0.76238705550677388 * x48) ** 2)
                        + 1.3116696995009707
                    )
                    + 7.991988967956578e-17
                )
                + (1 / 2)
                * x55
                * (
                    (
                        -1.7204774005889669
                        * x59
                        * (-x54 + (-0.76238705550677388 * x52 + 0.76238705550677388 * x56) ** 2)
                        + 1.3116696995009707
                    )
                    + 7.991988967956578e-17
                )
                + (1 / 2)
                * x64
                * (
                    (
                        -1.7204774005889669
                        * x68
                        * (-x63 + (0.76238705550677388 * x60 - 0.76238705550677388 * x65) ** 2)
                        + 1.3116696995009707
                    )
                    + 7.991988967956578e-17
                )
            )
            ** 2
            + (
                x16 * x52 * x55 * x59
                - x21 * x44 * x47 * x51
                - x23 * x26 * x30
                + 0.76238705550677388 * x24 * x29
                - x34 * x37 * x41
                + 0.76238705550677388 * x35 * x40
                + 0.76238705550677388 * x45 * x50
                + 0.76238705550677388 * x53 * x58
                + x61 * x64 * x68
                + 0.76238705550677388 * x62 * x67
            )
            ** 2
        )
        + x6,
    )


def _stiffest_shear_modulus__n5_phidefault(eps, s0, r):
    # stiffest_shear_modulus, fixed: n = 5, phi = default; 168 operations, 34 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_modulus__n5_phidefault_body(eps, s0, r)


def _stiffest_shear_modulus__n5_phidefault_body(eps, s0, r):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x3 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x4 = deficit0
    x5 = eps - x0 * np.where(x1, 0, x4)
    x6 = -1 / 2 * x5 * (x5 + 2)
    x7 = 1 / (x0)
    x8 = 0.26233393990019416 * x3
    x9 = -0.52466787980038831 * x3 * (x4 - 2) / (14.530850560107218 * r + 2 * x4**2 - 6 * x4 + 4)
    x10 = eps - np.where(x1, x8, x9)
    x11 = -5 * x10 * x7
    x12 = _rt.convex_root(_f0, _df0, x11, 1.0327955589886446 * np.sqrt(np.maximum(0, x11)))
    x13 = x12**2
    x14 = 1 / np.sqrt(x13 + 1)
    # hi + lo = -3.0776835371752534026 (the rounding of hi added back)
    x15 = (x12 - 3.0776835371752536) + 1.5604510480123677e-16
    x16 = 1 / np.sqrt(x15**2 + 1)
    # hi + lo = -0.72654252800536088590 (the rounding of hi added back)
    x17 = (x12 - 0.7265425280053609) + 1.3283798985961028e-17
    x18 = 1 / np.sqrt(x17**2 + 1)
    # hi + lo = 0.72654252800536088590 (the rounding of hi added back)
    x19 = (x12 + 0.7265425280053609) - 1.3283798985961028e-17
    x20 = 1 / np.sqrt(x19**2 + 1)
    # hi + lo = 3.0776835371752534026 (the rounding of hi added back)
    x21 = (x12 + 3.0776835371752536) - 1.5604510480123677e-16
    x22 = 1 / np.sqrt(x21**2 + 1)
    x23 = 0.055502910285155103 * x12
    # hi + lo = -0.34164078649987381785 (the rounding of hi added back)
    x24 = (x23 - 0.34164078649987384) + 2.077646145918381e-17
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x25 = x16 / (
        (0.23559055644306948 * _rt.hypot(1, x15) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    x26 = 0.38042260651806142 * x12
    # hi + lo = -0.55278640450004206072 (the rounding of hi added back)
    x27 = (x26 - 0.55278640450004202) - 4.3932921307233157e-17
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x28 = x18 / (
        (0.61678408419645636 * _rt.hypot(1, x17) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    # hi + lo = 0.55278640450004206072 (the rounding of hi added back)
    x29 = (x26 + 0.55278640450004202) + 4.3932921307233157e-17
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x30 = x20 / (
        (0.61678408419645636 * _rt.hypot(1, x19) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    # hi + lo = 0.34164078649987381785 (the rounding of hi added back)
    x31 = (x23 + 0.34164078649987384) - 2.077646145918381e-17
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    x32 = x22 / (
        (0.23559055644306948 * _rt.hypot(1, x21) + 0.76238705550677388) - 6.2879948304067507e-18
    )
    x33 = 0.61678408419645636 * x12
    x34 = 0.23559055644306948 * x12
    # hi + lo = -0.58123402240428870872 (the rounding of hi added back)
    # hi + lo = 0.76238705550677387450 (the rounding of hi added back)
    # hi + lo = 1.3116696995009707560 (the rounding of hi added back)
    # hi + lo = -0.72507317707879223825 (the rounding of hi added back)
    # hi + lo = -0.055502910285155102691 (the rounding of hi added back)
    # hi + lo = 0.44811986776556479729 (the rounding of hi added back)
    # hi + lo = -0.38042260651806142885 (the rounding of hi added back)
    # hi + lo = -0.44811986776556479729 (the rounding of hi added back)
    # hi + lo = 0.72507317707879223825 (the rounding of hi added back)
    return np.where(
        np.where(x1, np.greater_equal(eps, x8), np.greater_equal(eps, x9)),
        1.8163563200134023 * r * x10 * x7 + x6,
        r
        * x13
        * (
            (
                0.29061701120214434
                * x12
                * (
                    (
                        -1.7204774005889669
                        * x14
                        * (
                            (0.58123402240428867 * x13 - 0.58123402240428867)
                            - 3.3781881796237438e-17
                        )
                        / (
                            (0.76238705550677388 * _rt.hypot(1, x12) + 0.76238705550677388)
                            - 6.2879948304067507e-18
                        )
                        + 1.3116696995009707
                    )
                    + 7.991988967956578e-17
                )
                + (1 / 2)
                * x24
                * (
                    (
                        -5.5675818220580338
                        * x25
                        * (
                            (
                                ((x34 - 0.72507317707879226) + 2.5401656102459546e-17) ** 2
                                - 0.055502910285155103
                            )
                            + 7.5184047832695768e-19
                        )
                        + 1.3116696995009707
                    )
                    + 7.991988967956578e-17
                )
                + (1 / 2)
                * x27
                * (
                    (
                        -2.1266270208800999
                        * x28
                        * (
                            (
                                ((-x33 + 0.44811986776556478) + 1.4000142741478882e-17) ** 2
                                - 0.38042260651806142
                            )
                            - 5.2715701137833515e-18
                        )
                        + 1.3116696995009707
                    )
                    + 7.991988967956578e-17
                )
                + (1 / 2)
                * x29
                * (
                    (
                        -2.1266270208800999
                        * x30
                        * (
                            (
                                ((-x33 - 0.44811986776556478) - 1.4000142741478882e-17) ** 2
                                - 0.38042260651806142
                            )
                            - 5.2715701137833515e-18
                        )
                        + 1.3116696995009707
                    )
                    + 7.991988967956578e-17
                )
                + (1 / 2)
                * x31
                * (
                    (
                        -5.5675818220580338
                        * x32
                        * (
                            (
                                ((x34 + 0.72507317707879226) - 2.5401656102459546e-17) ** 2
                                - 0.055502910285155103
                            )
                            + 7.5184047832695768e-19
                        )
                        + 1.3116696995009707
                    )
                    + 7.991988967956578e-17
                )
            )
            ** 2
            + (
                0.76238705550677388 * x14
                + 0.23559055644306948 * x16
                + 0.61678408419645636 * x18
                + 0.61678408419645636 * x20
                + 0.23559055644306948 * x22
                + 0.95105651629515353 * x24 * x25
                + 0.58778525229247314 * x27 * x28
                - 0.58778525229247314 * x29 * x30
                - 0.95105651629515353 * x31 * x32
            )
            ** 2
        )
        + x6,
    )


def _stiffest_shear_modulus__n6(eps, s0, r, phi):
    # stiffest_shear_modulus, fixed: n = 6; 176 operations, 58 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_modulus__n6_body(eps, s0, r, phi)


def _stiffest_shear_modulus__n6_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x3 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x4 = deficit0
    x5 = eps - x0 * np.where(x1, 0, x4)
    x6 = -1 / 2 * x5 * (x5 + 2)
    x7 = 1 / (x0)
    x8 = 0.2686424829558855 * x3
    x9 = -0.537284965911771 * x3 * (x4 - 2) / (13.856406460551018 * r + 2 * x4**2 - 6 * x4 + 4)
    x10 = eps - np.where(x1, x8, x9)
    x11 = -6 * x10 * x7
    x12 = np.sin(phi)
    x13 = np.cos(phi)
    x14 = (1 / 2) * x12
    x15 = -0.8660254037844386 * x13 + x14
    x16 = -x15
    x17 = 0.8660254037844386 * x13 + x14
    x18 = _rt.convex_root(
        _f0, _df0, x11, np.sqrt(np.maximum(0, x11)) / np.sqrt(x12**4 + x16**4 + x17**4)
    )
    x19 = x12**2
    x20 = x12 * x18
    x21 = x13 + x20
    x22 = 1 / np.sqrt(x19 + x21**2)
    x23 = x16**2
    x24 = x16 * x18
    x25 = 0.8660254037844386 * x12
    x26 = (1 / 2) * x13
    x27 = x25 + x26
    x28 = -x24 + x27
    x29 = 1 / np.sqrt(x23 + x28**2)
    x30 = x17**2
    x31 = x17 * x18
    x32 = -x25 + x26 + x31
    x33 = 1 / np.sqrt(x30 + x32**2)
    x34 = x12 * x13
    x35 = 0.38490017945975052 * x19
    x36 = x18 * x35 + 0.76980035891950105 * x34
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    x37 = x22 / (
        (0.62040323940139974 * _rt.hypot(x21, x12) + 0.62040323940139974) - 9.3870964576509492e-18
    )
    x38 = -x25 + x26
    x39 = x17 * x38
    x40 = 0.38490017945975052 * x30
    x41 = x18 * x40 + 0.76980035891950105 * x39
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    x42 = x33 / (
        (0.62040323940139974 * _rt.hypot(x17, x32) + 0.62040323940139974) - 9.3870964576509492e-18
    )
    x43 = x16 * x27
    x44 = 0.38490017945975052 * x23
    x45 = x18 * x44 - 0.76980035891950105 * x43
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    x46 = x29 / (
        (0.62040323940139974 * _rt.hypot(x15, x28) + 0.62040323940139974) - 9.3870964576509492e-18
    )
    x47 = -x35
    x48 = 0.62040323940139974 * x13 + 0.62040323940139974 * x20
    x49 = 2.598076211353316 * x37
    x50 = (1 / 2) * x36
    x51 = -x40
    x52 = 0.62040323940139974 * x31 + 0.62040323940139974 * x38
    x53 = 2.598076211353316 * x42
    x54 = (1 / 2) * x41
    x55 = -x44
    x56 = 0.62040323940139974 * x24 - 0.62040323940139974 * x27
    x57 = 2.598076211353316 * x46
    x58 = (1 / 2) * x45
    # hi + lo = 1.6118548977353128793 (the rounding of hi added back)
    return np.where(
        np.where(x1, np.greater_equal(eps, x8), np.greater_equal(eps, x9)),
        1.7320508075688772 * r * x10 * x7 + x6,
        r
        * x18**2
        * (
            (
                2 * x50 * ((-x49 * (x47 + x48**2) + 1.6118548977353129) + 4.5009016678718252e-18)
                + 2 * x54 * ((-x53 * (x51 + x52**2) + 1.6118548977353129) + 4.5009016678718252e-18)
                + 2 * x58 * ((-x57 * (x55 + x56**2) + 1.6118548977353129) + 4.5009016678718252e-18)
            )
            ** 2
            + (
                1.2408064788027995 * x19 * x22
                + 1.2408064788027995 * x23 * x29
                + 1.2408064788027995 * x30 * x33
                - 2 * x34 * x36 * x37
                - 2 * x39 * x41 * x42
                + 2 * x43 * x45 * x46
            )
            ** 2
        )
        + x6,
    )


def _stiffest_shear_modulus__n6_phidefault(eps, s0, r):
    # stiffest_shear_modulus, fixed: n = 6, phi = default; 124 operations, 29 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _stiffest_shear_modulus__n6_phidefault_body(eps, s0, r)


def _stiffest_shear_modulus__n6_phidefault_body(eps, s0, r):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x3 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x4 = deficit0
    x5 = eps - x0 * np.where(x1, 0, x4)
    x6 = -1 / 2 * x5 * (x5 + 2)
    x7 = 1 / (x0)
    x8 = 0.2686424829558855 * x3
    x9 = -0.537284965911771 * x3 * (x4 - 2) / (13.856406460551018 * r + 2 * x4**2 - 6 * x4 + 4)
    x10 = eps - np.where(x1, x8, x9)
    x11 = -6 * x10 * x7
    x12 = _rt.convex_root(_f0, _df0, x11, 0.94280904158206336 * np.sqrt(np.maximum(0, x11)))
    x13 = x12**2
    x14 = 1 / np.sqrt(x13 + 1)
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    x15 = (x12 - 1.7320508075688772) - 1.0035084221806903e-16
    x16 = 1 / np.sqrt(x15**2 + 1)
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    x17 = (x12 + 1.7320508075688772) + 1.0035084221806903e-16
    x18 = 1 / np.sqrt(x17**2 + 1)
    x19 = 0.016037507477489603 * x12
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    x20 = x16 / (
        (0.31020161970069987 * _rt.hypot(1, x15) + 0.62040323940139974) - 9.3870964576509492e-18
    )
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    x21 = x18 / (
        (0.31020161970069987 * _rt.hypot(1, x17) + 0.62040323940139974) - 9.3870964576509492e-18
    )
    x22 = 0.31020161970069987 * x12
    # hi + lo = -0.53728496591177095978 (the rounding of hi added back)
    x23 = (x22 - 0.537284965911771) + 3.5507133598214609e-17
    x24 = 5.196152422706632 * x20
    x25 = 0.096225044864937631 * x12
    x26 = (1 / 2) * x25 - 1 / 6
    # hi + lo = 0.53728496591177095978 (the rounding of hi added back)
    x27 = (x22 + 0.537284965911771) - 3.5507133598214609e-17
    x28 = 5.196152422706632 * x21
    x29 = (1 / 2) * x25 + 1 / 6
    # hi + lo = -0.38490017945975050967 (the rounding of hi added back)
    # hi + lo = 0.62040323940139973263 (the rounding of hi added back)
    # hi + lo = 1.6118548977353128793 (the rounding of hi added back)
    # hi + lo = -0.096225044864937627418 (the rounding of hi added back)
    return np.where(
        np.where(x1, np.greater_equal(eps, x8), np.greater_equal(eps, x9)),
        1.7320508075688772 * r * x10 * x7 + x6,
        r
        * x13
        * (
            (
                0.38490017945975052
                * x12
                * (
                    (
                        -2.598076211353316
                        * x14
                        * (
                            (0.38490017945975052 * x13 - 0.38490017945975052)
                            + 1.4707246994600991e-17
                        )
                        / (
                            (0.62040323940139974 * _rt.hypot(1, x12) + 0.62040323940139974)
                            - 9.3870964576509492e-18
                        )
                        + 1.6118548977353129
                    )
                    + 4.5009016678718252e-18
                )
                + 2
                * x26
                * (
                    (
                        -x24 * ((x23**2 - 0.096225044864937631) + 3.6768117486502478e-18)
                        + 1.6118548977353129
                    )
                    + 4.5009016678718252e-18
                )
                + 2
                * x29
                * (
                    (
                        -x28 * ((x27**2 - 0.096225044864937631) + 3.6768117486502478e-18)
                        + 1.6118548977353129
                    )
                    + 4.5009016678718252e-18
                )
            )
            ** 2
            + (
                1.2408064788027995 * x14
                + 0.62040323940139974 * x16
                + 0.62040323940139974 * x18
                - 10.392304845413264 * x20 * (1 / 18 - x19)
                - 10.392304845413264 * x21 * (x19 + 1 / 18)
            )
            ** 2
        )
        + x6,
    )


def tensor_bulk_modulus(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Isotropic stiffness B = (C11 + C22 + 2 C12)/4 of the incremental elastic tensor (W = 2 B
    delta^2 under H = delta I).

    .. math::

        B = \frac{C_{11}}{4} + \frac{C_{12}}{2} + \frac{C_{22}}{4}

    Shown (n = 4); every variant's equation is listed in the notes.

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
    The cell follows the tissue (affine: the tilt stays at the state's theta*); the state is
    the ground-state cell under the isotropic pre-strain at its minimising tilt. Per unit
    current area, pre-stress terms included. See derive/physics/moduli.py for the
    definitions. With the tilt held, B differs from the paper's K/2 on the floppy branch
    (there the tilt follows the strain); see relaxed_bulk_modulus.

    Equations in tex/ (labels):

    - n = 4: ``eq:vm:tensor_bulk_modulus:n4``
    - n = 4, phi omitted: ``eq:vm:tensor_bulk_modulus:n4_phidefault``
    - n = 5: ``eq:vm:tensor_bulk_modulus:n5``
    - n = 5, phi omitted: ``eq:vm:tensor_bulk_modulus:n5_phidefault``
    - n = 6: ``eq:vm:tensor_bulk_modulus:n6``
    - n = 6, phi omitted: ``eq:vm:tensor_bulk_modulus:n6_phidefault``

    Paper: abstract, section II (finite elasticity); K of eq. (8) is 2 B of the relaxed tensor.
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
            _tensor_bulk_modulus__n4_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if n == 5 and phi is None:
        return _rt.evaluate(
            _tensor_bulk_modulus__n5_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if n == 6 and phi is None:
        return _rt.evaluate(
            _tensor_bulk_modulus__n6_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(
            _tensor_bulk_modulus__n4,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    if n == 5:
        return _rt.evaluate(
            _tensor_bulk_modulus__n5,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    if n == 6:
        return _rt.evaluate(
            _tensor_bulk_modulus__n6,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    raise ValueError(
        f"tensor_bulk_modulus: no closed form emitted for n = {n!r}; emitted: n=4; n=5; n=6"
    )


def _tensor_bulk_modulus__n4(eps, s0, r, phi):
    # tensor_bulk_modulus, fixed: n = 4; 91 operations, 26 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _tensor_bulk_modulus__n4_body(eps, s0, r, phi)


def _tensor_bulk_modulus__n4_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = np.sin(phi)
    x1 = x0**2
    x2 = 2 * x1
    x3 = np.cos(phi)
    x4 = x3**2
    x5 = 2 * x4
    x6 = eps + 1
    x7 = np.greater_equal(s0, 4)
    x11 = s0 - 4
    x13 = root0
    x14 = x6 * np.where(x7, 1, x13)
    x15 = x6**2 * np.where(x7, 1, x13**2) + (1 / 2) * (x14 - 1) * (x14 + 1)
    x16 = (1 / 4) * s0 - 1
    x17 = deficit0
    x18 = -1 / 2 * x11 * (x17 - 2) / (16 * r + 2 * x17**2 - 6 * x17 + 4)
    x19 = 4 * (-eps + np.where(x7, x16, x18)) / x6
    x20 = _rt.convex_root(_f0, _df0, x19, np.sqrt(np.maximum(0, x19)) / np.sqrt(x0**4 + x3**4))
    x21 = x0 * x20 + x3
    x22 = x21**2
    x23 = 1 / np.sqrt(x1 + x22)
    x24 = x0 - x20 * x3
    x25 = x24**2
    x26 = 1 / np.sqrt(x25 + x4)
    x27 = x2 * x23 + x26 * x5
    x28 = (1 / 4) * r
    x29 = x21**2 * x23 + x22 * x23 + x24**2 * x26 + x25 * x26
    return np.where(
        np.where(x7, np.greater_equal(eps, x16), np.greater_equal(eps, x18)),
        r * (x2 + x5) ** 2 + x15,
        (1 / 2) * r * x27 * x29 + x15 + x27**2 * x28 + x28 * x29**2,
    )


def _tensor_bulk_modulus__n4_phidefault(eps, s0, r):
    # tensor_bulk_modulus, fixed: n = 4, phi = default; 57 operations, 14 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _tensor_bulk_modulus__n4_phidefault_body(eps, s0, r)


def _tensor_bulk_modulus__n4_phidefault_body(eps, s0, r):
    def _f0(t):
        return 2 * t**2 / (_rt.hypot(1, t) + 1)

    def _df0(t):
        y0 = _rt.hypot(1, t)
        y1 = y0 + 1
        return -2 * t**3 / (y0 * y1**2) + 4 * t / y1

    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = eps + 1
    x1 = np.greater_equal(s0, 4)
    x5 = s0 - 4
    x7 = root0
    x8 = x0 * np.where(x1, 1, x7)
    x9 = x0**2 * np.where(x1, 1, x7**2) + (1 / 2) * (x8 - 1) * (x8 + 1)
    x10 = (1 / 4) * s0 - 1
    x11 = deficit0
    x12 = -1 / 2 * x5 * (x11 - 2) / (16 * r + 2 * x11**2 - 6 * x11 + 4)
    x13 = 4 * (-eps + np.where(x1, x10, x12)) / x0
    x14 = _rt.convex_root(_f0, _df0, x13, np.sqrt(np.maximum(0, x13))) ** 2
    x15 = x14 + 1
    x16 = 1 / np.sqrt(x15)
    x17 = 2 * x14 * x16 + 2
    return np.where(
        np.where(x1, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        4 * r + x9,
        r * x16 * x17 + (1 / 4) * r * x17**2 + r / x15 + x9,
    )


def _tensor_bulk_modulus__n5(eps, s0, r, phi):
    # tensor_bulk_modulus, fixed: n = 5; 207 operations, 58 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _tensor_bulk_modulus__n5_body(eps, s0, r, phi)


def _tensor_bulk_modulus__n5_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = np.cos(phi)
    x1 = x0**2
    x2 = np.sin(phi)
    x3 = 0.95105651629515353 * x2
    x4 = 0.30901699437494745 * x0
    x5 = -x3 + x4
    x6 = x5**2
    x7 = 0.58778525229247314 * x2
    x8 = 0.80901699437494745 * x0
    x9 = -x7 + x8
    x10 = x9**2
    x11 = x7 + x8
    x12 = x11**2
    x13 = x3 + x4
    x14 = x13**2
    x15 = (
        0.76238705550677388 * x1
        + 0.76238705550677388 * x10
        + 0.76238705550677388 * x12
        + 0.76238705550677388 * x14
        + 0.76238705550677388 * x6
    )
    x16 = (1 / 4) * r
    x17 = x2**2
    x18 = 0.76238705550677388 * x17
    x19 = 0.80901699437494745 * x2
    x20 = 0.58778525229247314 * x0 - x19
    x21 = x20**2
    x22 = 0.76238705550677388 * x21
    x23 = 0.30901699437494745 * x2
    x24 = 0.95105651629515353 * x0 - x23
    x25 = x24**2
    x26 = 0.76238705550677388 * x25
    x27 = 0.95105651629515353 * x0 + x23
    x28 = x27**2
    x29 = 0.76238705550677388 * x28
    x30 = 0.58778525229247314 * x0 + x19
    x31 = x30**2
    x32 = 0.76238705550677388 * x31
    x33 = x18 + x22 + x26 + x29 + x32
    x34 = (1 / 2) * r
    x36 = eps + 1
    x37 = 1 / (x36)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x38 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x39 = 0.26233393990019416 * x38
    x40 = np.greater(s0, 3.8119352775338693)
    x45 = deficit0
    x46 = (
        -0.52466787980038831 * x38 * (x45 - 2) / (14.530850560107218 * r + 2 * x45**2 - 6 * x45 + 4)
    )
    x47 = eps - np.where(x40, x39, x46)
    x49 = root0
    x50 = x36 * np.where(x40, 1, x49)
    x51 = x36**2 * np.where(x40, 1, x49**2) + (1 / 2) * (x50 - 1) * (x50 + 1)
    x52 = -5 * x37 * x47
    x53 = _rt.convex_root(
        _f0,
        _df0,
        x52,
        np.sqrt(np.maximum(0, x52))
        / np.sqrt(
            (1 / 2) * x2**4
            + (1 / 2) * x20**4
            + (1 / 2) * x24**4
            + (1 / 2) * x27**4
            + (1 / 2) * x30**4
        ),
    )
    x54 = x2 * x53
    x55 = 1 / np.sqrt(x17 + (x0 + x54) ** 2)
    x56 = 1 / np.sqrt(x21 + (-x11 + x20 * x53) ** 2)
    x57 = 1 / np.sqrt(x25 + (-x13 + x24 * x53) ** 2)
    x58 = x27 * x53
    x59 = 1 / np.sqrt(x28 + (-x3 + x4 + x58) ** 2)
    x60 = x30 * x53
    x61 = 1 / np.sqrt(x31 + (x60 - x7 + x8) ** 2)
    x62 = x18 * x55 + x22 * x56 + x26 * x57 + x29 * x59 + x32 * x61
    x63 = (
        1.3116696995009707 * x55 * (0.76238705550677388 * x0 + 0.76238705550677388 * x54) ** 2
        + 1.3116696995009707
        * x56
        * (-0.76238705550677388 * x11 + 0.76238705550677388 * x20 * x53) ** 2
        + 1.3116696995009707
        * x57
        * (0.76238705550677388 * x13 - 0.76238705550677388 * x24 * x53) ** 2
        + 1.3116696995009707 * x59 * (0.76238705550677388 * x5 + 0.76238705550677388 * x58) ** 2
        + 1.3116696995009707 * x61 * (-0.76238705550677388 * x60 - 0.76238705550677388 * x9) ** 2
    )
    return np.where(
        np.where(x40, np.greater_equal(eps, x39), np.greater_equal(eps, x46)),
        x15**2 * x16 + x15 * x33 * x34 + x16 * x33**2 + x51,
        x16 * x62**2 + x16 * x63**2 + x34 * x62 * x63 + x51,
    )


def _tensor_bulk_modulus__n5_phidefault(eps, s0, r):
    # tensor_bulk_modulus, fixed: n = 5, phi = default; 113 operations, 22 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _tensor_bulk_modulus__n5_phidefault_body(eps, s0, r)


def _tensor_bulk_modulus__n5_phidefault_body(eps, s0, r):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x5 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x7 = root0
    x8 = x0 * np.where(x1, 1, x7)
    x9 = x0**2 * np.where(x1, 1, x7**2) + (1 / 2) * (x8 - 1) * (x8 + 1)
    x10 = 0.26233393990019416 * x5
    x11 = deficit0
    x12 = (
        -0.52466787980038831 * x5 * (x11 - 2) / (14.530850560107218 * r + 2 * x11**2 - 6 * x11 + 4)
    )
    x13 = 5 * (-eps + np.where(x1, x10, x12)) / x0
    x14 = _rt.convex_root(_f0, _df0, x13, 1.0327955589886446 * np.sqrt(np.maximum(0, x13)))
    x15 = x14**2
    x16 = 0.76238705550677388 / np.sqrt(x15 + 1)
    # hi + lo = -3.0776835371752534026 (the rounding of hi added back)
    x17 = 1 / np.sqrt(((x14 - 3.0776835371752536) + 1.5604510480123677e-16) ** 2 + 1)
    # hi + lo = -0.72654252800536088590 (the rounding of hi added back)
    x18 = 1 / np.sqrt(((x14 - 0.7265425280053609) + 1.3283798985961028e-17) ** 2 + 1)
    # hi + lo = 0.72654252800536088590 (the rounding of hi added back)
    x19 = 1 / np.sqrt(((x14 + 0.7265425280053609) - 1.3283798985961028e-17) ** 2 + 1)
    # hi + lo = 3.0776835371752534026 (the rounding of hi added back)
    x20 = 1 / np.sqrt(((x14 + 3.0776835371752536) - 1.5604510480123677e-16) ** 2 + 1)
    x21 = (
        x16
        + 0.23559055644306948 * x17
        + 0.61678408419645636 * x18
        + 0.61678408419645636 * x19
        + 0.23559055644306948 * x20
    )
    x22 = (1 / 4) * r
    x23 = 0.61678408419645636 * x14
    x24 = 0.23559055644306948 * x14
    # hi + lo = -0.72507317707879223825 (the rounding of hi added back)
    # hi + lo = 0.44811986776556479729 (the rounding of hi added back)
    # hi + lo = -0.44811986776556479729 (the rounding of hi added back)
    # hi + lo = 0.72507317707879223825 (the rounding of hi added back)
    x25 = (
        x15 * x16
        + 4.2446523116118637 * x17 * ((x24 - 0.72507317707879226) + 2.5401656102459546e-17) ** 2
        + 1.6213129126099219 * x18 * ((-x23 + 0.44811986776556478) + 1.4000142741478882e-17) ** 2
        + 1.6213129126099219 * x19 * ((-x23 - 0.44811986776556478) - 1.4000142741478882e-17) ** 2
        + 4.2446523116118637 * x20 * ((x24 + 0.72507317707879226) - 2.5401656102459546e-17) ** 2
    )
    return np.where(
        np.where(x1, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        3.6327126400268046 * r + x9,
        (1 / 2) * r * x21 * x25 + x21**2 * x22 + x22 * x25**2 + x9,
    )


def _tensor_bulk_modulus__n6(eps, s0, r, phi):
    # tensor_bulk_modulus, fixed: n = 6; 145 operations, 48 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _tensor_bulk_modulus__n6_body(eps, s0, r, phi)


def _tensor_bulk_modulus__n6_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = np.cos(phi)
    x1 = x0**2
    x2 = np.sin(phi)
    x3 = 0.8660254037844386 * x2
    x4 = (1 / 2) * x0
    x5 = -x3 + x4
    x6 = x5**2
    x7 = x3 + x4
    x8 = x7**2
    x9 = 1.2408064788027995 * x1 + 1.2408064788027995 * x6 + 1.2408064788027995 * x8
    x10 = (1 / 4) * r
    x11 = x2**2
    x12 = 1.2408064788027995 * x11
    x13 = (1 / 2) * x2
    x14 = 0.8660254037844386 * x0 - x13
    x15 = x14**2
    x16 = 1.2408064788027995 * x15
    x17 = 0.8660254037844386 * x0 + x13
    x18 = x17**2
    x19 = 1.2408064788027995 * x18
    x20 = x12 + x16 + x19
    x21 = (1 / 2) * r
    x23 = eps + 1
    x24 = 1 / (x23)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x25 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x26 = 0.2686424829558855 * x25
    x27 = np.greater(s0, 3.7224194364083982)
    x32 = deficit0
    x33 = -0.537284965911771 * x25 * (x32 - 2) / (13.856406460551018 * r + 2 * x32**2 - 6 * x32 + 4)
    x34 = eps - np.where(x27, x26, x33)
    x36 = root0
    x37 = x23 * np.where(x27, 1, x36)
    x38 = x23**2 * np.where(x27, 1, x36**2) + (1 / 2) * (x37 - 1) * (x37 + 1)
    x39 = -6 * x24 * x34
    x40 = _rt.convex_root(
        _f0, _df0, x39, np.sqrt(np.maximum(0, x39)) / np.sqrt(x14**4 + x17**4 + x2**4)
    )
    x41 = x2 * x40
    x42 = 1 / np.sqrt(x11 + (x0 + x41) ** 2)
    x43 = 1 / np.sqrt(x15 + (x14 * x40 - x7) ** 2)
    x44 = x17 * x40
    x45 = 1 / np.sqrt(x18 + (-x3 + x4 + x44) ** 2)
    x46 = x12 * x42 + x16 * x43 + x19 * x45
    x47 = 0.62040323940139974 * x0 + 0.62040323940139974 * x41
    x48 = 1.6118548977353129 * x42
    x49 = 0.62040323940139974 * x14 * x40 - 0.62040323940139974 * x7
    x50 = 1.6118548977353129 * x43
    x51 = 0.62040323940139974 * x44 + 0.62040323940139974 * x5
    x52 = 1.6118548977353129 * x45
    x53 = 2 * x47**2 * x48 + 2 * x49**2 * x50 + 2 * x51**2 * x52
    return np.where(
        np.where(x27, np.greater_equal(eps, x26), np.greater_equal(eps, x33)),
        x10 * x20**2 + x10 * x9**2 + x20 * x21 * x9 + x38,
        x10 * x46**2 + x10 * x53**2 + x21 * x46 * x53 + x38,
    )


def _tensor_bulk_modulus__n6_phidefault(eps, s0, r):
    # tensor_bulk_modulus, fixed: n = 6, phi = default; 87 operations, 23 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _tensor_bulk_modulus__n6_phidefault_body(eps, s0, r)


def _tensor_bulk_modulus__n6_phidefault_body(eps, s0, r):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x5 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x7 = root0
    x8 = x0 * np.where(x1, 1, x7)
    x9 = x0**2 * np.where(x1, 1, x7**2) + (1 / 2) * (x8 - 1) * (x8 + 1)
    x10 = 0.2686424829558855 * x5
    x11 = deficit0
    x12 = -0.537284965911771 * x5 * (x11 - 2) / (13.856406460551018 * r + 2 * x11**2 - 6 * x11 + 4)
    x13 = 6 * (-eps + np.where(x1, x10, x12)) / x0
    x14 = _rt.convex_root(_f0, _df0, x13, 0.94280904158206336 * np.sqrt(np.maximum(0, x13)))
    x15 = x14**2
    x16 = 1.2408064788027995 / np.sqrt(x15 + 1)
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    x17 = 1 / np.sqrt(((x14 - 1.7320508075688772) - 1.0035084221806903e-16) ** 2 + 1)
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    x18 = 1 / np.sqrt(((x14 + 1.7320508075688772) + 1.0035084221806903e-16) ** 2 + 1)
    x19 = x16 + 0.62040323940139974 * x17 + 0.62040323940139974 * x18
    x20 = (1 / 4) * r
    x21 = 0.31020161970069987 * x14
    # hi + lo = -0.53728496591177095978 (the rounding of hi added back)
    x22 = (x21 - 0.537284965911771) + 3.5507133598214609e-17
    x23 = 3.2237097954706257 * x17
    # hi + lo = 0.53728496591177095978 (the rounding of hi added back)
    x24 = (x21 + 0.537284965911771) - 3.5507133598214609e-17
    x25 = 3.2237097954706257 * x18
    x26 = x15 * x16 + 2 * x22**2 * x23 + 2 * x24**2 * x25
    return np.where(
        np.where(x1, np.greater_equal(eps, x10), np.greater_equal(eps, x12)),
        3.4641016151377544 * r + x9,
        (1 / 2) * r * x19 * x26 + x19**2 * x20 + x20 * x26**2 + x9,
    )


def transverse_simple_shear_modulus(
    eps: ArrayLike, s0: ArrayLike, r: ArrayLike, *, n: int = 6, phi: ArrayLike | None = None
) -> float | np.ndarray:
    r"""Simple-shear modulus d^2 W/dg^2 for H = g e_y e_x^T (displacement along y, across the
    shear axis).

    .. math::

        \mu_{yx} = \partial_{\gamma}^{2} W_{yx}

    Shown (n = 4); every variant's equation is listed in the notes.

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
    The cell follows the tissue (affine: the tilt stays at the state's theta*); the state is
    the ground-state cell under the isotropic pre-strain at its minimising tilt. Per unit
    current area, pre-stress terms included. See derive/physics/moduli.py for the
    definitions.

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
            _transverse_simple_shear_modulus__n4_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if n == 5 and phi is None:
        return _rt.evaluate(
            _transverse_simple_shear_modulus__n5_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if n == 6 and phi is None:
        return _rt.evaluate(
            _transverse_simple_shear_modulus__n6_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(
            _transverse_simple_shear_modulus__n4,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    if n == 5:
        return _rt.evaluate(
            _transverse_simple_shear_modulus__n5,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    if n == 6:
        return _rt.evaluate(
            _transverse_simple_shear_modulus__n6,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
        )
    raise ValueError(
        f"transverse_simple_shear_modulus: no closed form emitted for n = {n!r}; "
        f"emitted: n=4; n=5; n=6"
    )


def _transverse_simple_shear_modulus__n4(eps, s0, r, phi):
    # transverse_simple_shear_modulus, fixed: n = 4; 81 operations, 22 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _transverse_simple_shear_modulus__n4_body(eps, s0, r, phi)


def _transverse_simple_shear_modulus__n4_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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
    x17 = _rt.convex_root(_f0, _df0, x16, np.sqrt(np.maximum(0, x16)) / np.sqrt(x1**4 + x4**4))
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
    # transverse_simple_shear_modulus, fixed: n = 4, phi = default; 38 operations, 10 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _transverse_simple_shear_modulus__n4_phidefault_body(eps, s0, r)


def _transverse_simple_shear_modulus__n4_phidefault_body(eps, s0, r):
    def _f0(t):
        return 2 * t**2 / (_rt.hypot(1, t) + 1)

    def _df0(t):
        y0 = _rt.hypot(1, t)
        y1 = y0 + 1
        return -2 * t**3 / (y0 * y1**2) + 4 * t / y1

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
    x9 = _rt.convex_root(_f0, _df0, x8, np.sqrt(np.maximum(0, x8))) ** 2
    return np.where(
        np.where(x2, np.greater_equal(eps, x1), np.greater_equal(eps, x6)),
        x0 * x4 * (4 * eps - 4 * x7),
        4 * r * x9 / (x9 + 1),
    )


def _transverse_simple_shear_modulus__n5(eps, s0, r, phi):
    # transverse_simple_shear_modulus, fixed: n = 5; 198 operations, 32 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _transverse_simple_shear_modulus__n5_body(eps, s0, r, phi)


def _transverse_simple_shear_modulus__n5_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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
    x30 = _rt.convex_root(
        _f0,
        _df0,
        x29,
        np.sqrt(np.maximum(0, x29))
        / np.sqrt(
            (1 / 2) * x1**4
            + (1 / 2) * x14**4
            + (1 / 2) * x15**4
            + (1 / 2) * x7**4
            + (1 / 2) * x9**4
        ),
    )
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
    # transverse_simple_shear_modulus, fixed: n = 5, phi = default; 77 operations, 11 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _transverse_simple_shear_modulus__n5_phidefault_body(eps, s0, r)


def _transverse_simple_shear_modulus__n5_phidefault_body(eps, s0, r):
    def _f0(t):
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

    def _df0(t):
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
    x9 = _rt.convex_root(_f0, _df0, x8, 1.0327955589886446 * np.sqrt(np.maximum(0, x8)))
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
    # transverse_simple_shear_modulus, fixed: n = 6; 134 operations, 37 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _transverse_simple_shear_modulus__n6_body(eps, s0, r, phi)


def _transverse_simple_shear_modulus__n6_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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
    x30 = _rt.convex_root(
        _f0, _df0, x29, np.sqrt(np.maximum(0, x29)) / np.sqrt(x0**4 + x6**4 + x7**4)
    )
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
    # transverse_simple_shear_modulus, fixed: n = 6, phi = default; 61 operations, 14 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _transverse_simple_shear_modulus__n6_phidefault_body(eps, s0, r)


def _transverse_simple_shear_modulus__n6_phidefault_body(eps, s0, r):
    def _f0(t):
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

    def _df0(t):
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
    x9 = _rt.convex_root(_f0, _df0, x8, 0.94280904158206336 * np.sqrt(np.maximum(0, x8)))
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
    r"""Young's modulus of uniaxial stress along x, 1/S11 with S = C^-1.

    .. math::

        E_{\mathrm{Y}} = \frac{C_{11} \left(C_{22} C_{33} - C_{23}^{2}\right) - C_{12}
        \left(C_{12} C_{33} - C_{13} C_{23}\right) + C_{13} \left(C_{12} C_{23} - C_{13}
        C_{22}\right)}{C_{22} C_{33} - C_{23}^{2}}

    Shown (n = 4); every variant's equation is listed in the notes.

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
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    The cell follows the tissue (affine: the tilt stays at the state's theta*); the state is
    the ground-state cell under the isotropic pre-strain at its minimising tilt. Per unit
    current area, pre-stress terms included. See derive/physics/moduli.py for the
    definitions. For an isotropic tensor 4 B mu/(B + mu).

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
    )
    if n == 4 and phi is None:
        return _rt.evaluate(
            _youngs_modulus__n4_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
            checks=requires,
        )
    if n == 5 and phi is None:
        return _rt.evaluate(
            _youngs_modulus__n5_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
            checks=requires,
        )
    if n == 6 and phi is None:
        return _rt.evaluate(
            _youngs_modulus__n6_phidefault,
            (
                eps,
                s0,
                r,
            ),
            (
                _EPS,
                _S0,
                _R,
            ),
            checks=requires,
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 4:
        return _rt.evaluate(
            _youngs_modulus__n4,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
            checks=requires,
        )
    if n == 5:
        return _rt.evaluate(
            _youngs_modulus__n5,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
            checks=requires,
        )
    if n == 6:
        return _rt.evaluate(
            _youngs_modulus__n6,
            (
                eps,
                s0,
                r,
                phi,
            ),
            (
                _EPS,
                _S0,
                _R,
                _PHI,
            ),
            checks=requires,
        )
    raise ValueError(
        f"youngs_modulus: no closed form emitted for n = {n!r}; emitted: n=4; n=5; n=6"
    )


def _youngs_modulus__n4(eps, s0, r, phi):
    # youngs_modulus, fixed: n = 4; 230 operations, 68 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _youngs_modulus__n4_body(eps, s0, r, phi)


def _youngs_modulus__n4_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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
    x11 = -x10
    x12 = eps + 1
    x13 = x12**2
    x14 = (1 / 4) * s0 - 1
    x15 = np.greater_equal(s0, 4)
    x16 = s0 - 4
    x21 = deficit0
    x22 = -1 / 2 * x16 * (x21 - 2) / (16 * r + 2 * x21**2 - 6 * x21 + 4)
    x23 = np.where(x15, x14, x22)
    x24 = 4 * eps - 4 * x23
    x25 = r**2 * x24**2 / x13
    x26 = x11**2 * x25
    x27 = 2 * x5
    x28 = 2 * x6
    x29 = x27 + x28
    x30 = root0
    x31 = x12 * np.where(x15, 1, x30)
    x32 = x31 - 1
    x33 = x31 + 1
    x34 = x32 * x33
    x35 = (1 / 2) * x34
    x36 = x4**2
    x37 = (1 / 4) * x7
    x38 = x2**2 * x37
    x39 = x3**2
    x40 = x37 * x9**2
    x41 = 1 / (x12)
    x42 = r * x24
    x43 = x41 * x42
    x44 = -x35 + x43 * (x36 * x38 + x36 * x40 + x38 * x39 + x39 * x40)
    x45 = x13 * np.where(x15, 1, x30**2)
    x46 = 4 * x41
    x47 = x42 * x46 * x5 * x6 * x7
    x48 = x45 + x47
    x49 = -x44 * x48
    x50 = -x26 - x49
    x51 = x10 * x43
    x52 = x34 + x45
    x53 = -x47 + x52
    x54 = x10 * x11 * x25 - x44 * x53
    x55 = x29 * x54
    x56 = x35 * x45
    x57 = x46 * (-eps + x23)
    x58 = _rt.convex_root(_f0, _df0, x57, np.sqrt(np.maximum(0, x57)) / np.sqrt(x0**4 + x1**4))
    x59 = x0 * x58 + x1
    x60 = x59**2
    x61 = 1 / np.sqrt(x5 + x60)
    x62 = x0 - x1 * x58
    x63 = -x62
    x64 = x63**2
    x65 = 1 / np.sqrt(x6 + x64)
    x66 = x27 * x61 + x28 * x65
    x67 = -x59
    x68 = (x0 * x59 * x61 - x0 * x61 * x67 - x1 * x62 * x65 + x1 * x63 * x65) ** 2
    x69 = x12**4 * np.where(x15, 1, x30**4)
    x70 = x52**2
    x71 = x60 * x61 + x61 * x67**2 + x62**2 * x65 + x64 * x65
    return np.where(
        np.where(x15, np.greater_equal(eps, x14), np.greater_equal(eps, x22)),
        (
            r * (x29 * (x29 * x50 + x55) + x29 * (x29 * (-(x10**2) * x25 - x49) + x55))
            + x48 * x50
            + x51 * (r * x11 * x24 * x41 * x53 - x48 * x51)
            + x53 * x54
        )
        / (r * x29**2 * x44 - x26 + x44 * x48),
        (
            r
            * (
                x66 * ((1 / 2) * x32 * x33 * x52 * x71 - x56 * x66)
                + x68 * (x69 - x70)
                + x71 * ((1 / 2) * x32 * x33 * x52 * x66 - x56 * x71)
            )
            - x35 * x69
            + x35 * x70
        )
        / (r * (-x35 * x66**2 + x45 * x68) - x56),
    )


def _youngs_modulus__n4_phidefault(eps, s0, r):
    # youngs_modulus, fixed: n = 4, phi = default; 104 operations, 31 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _youngs_modulus__n4_phidefault_body(eps, s0, r)


def _youngs_modulus__n4_phidefault_body(eps, s0, r):
    def _f0(t):
        return 2 * t**2 / (_rt.hypot(1, t) + 1)

    def _df0(t):
        y0 = _rt.hypot(1, t)
        y1 = y0 + 1
        return -2 * t**3 / (y0 * y1**2) + 4 * t / y1

    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    x0 = eps + 1
    x1 = np.greater_equal(s0, 4)
    x5 = s0 - 4
    x7 = root0
    x8 = x0 * np.where(x1, 1, x7)
    x9 = x8 - 1
    x10 = x8 + 1
    x11 = x10 * x9
    x12 = 2 * x11
    x13 = 1 / (x0)
    x14 = (1 / 4) * s0 - 1
    x15 = deficit0
    x16 = -1 / 2 * x5 * (x15 - 2) / (16 * r + 2 * x15**2 - 6 * x15 + 4)
    x17 = np.where(x1, x14, x16)
    x18 = r * x13 * (4 * eps - 4 * x17)
    x19 = (1 / 2) * x11
    x20 = x18 - x19
    x21 = x0**2 * np.where(x1, 1, x7**2)
    x22 = x20 * x21
    x23 = x0**4 * np.where(x1, 1, x7**4)
    x24 = x11 + x21
    x25 = x24**2
    x26 = x19 * x21
    x27 = 4 * x13 * (-eps + x17)
    x28 = _rt.convex_root(_f0, _df0, x27, np.sqrt(np.maximum(0, x27))) ** 2
    x29 = x28 + 1
    x30 = 1 / (x29)
    x31 = 4 * x28 * x30
    x32 = 1 / np.sqrt(x29)
    x33 = 2 * x32
    x34 = x28 * x33 + 2
    return np.where(
        np.where(x1, np.greater_equal(eps, x14), np.greater_equal(eps, x16)),
        (r * (-8 * x20 * x24 + 8 * x22) + x20 * x23 - x20 * x25) / (r * (-x12 + 4 * x18) + x22),
        (
            r
            * (
                x31 * (x23 - x25)
                + x33 * (-x11 * x21 * x32 + x19 * x24 * x34)
                + x34 * (x10 * x24 * x32 * x9 - x26 * x34)
            )
            - x19 * x23
            + x19 * x25
        )
        / (r * (-x12 * x30 + x21 * x31) - x26),
    )


def _youngs_modulus__n5(eps, s0, r, phi):
    # youngs_modulus, fixed: n = 5; 471 operations, 113 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _youngs_modulus__n5_body(eps, s0, r, phi)


def _youngs_modulus__n5_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = np.sin(phi)
    x1 = np.cos(phi)
    x2 = 0.76238705550677388 * x0
    x3 = 0.76238705550677388 * x1 - x2
    x4 = 0.76238705550677388 * x1
    x5 = x2 + x4
    x6 = x0**2
    x7 = x1**2
    x8 = (0.58123402240428867 * x6 + 0.58123402240428867 * x7) ** (-3 / 2)
    x9 = 0.95105651629515353 * x0
    x10 = 0.30901699437494745 * x1
    x11 = x10 - x9
    x12 = 0.30901699437494745 * x0
    x13 = 0.95105651629515353 * x1 + x12
    x14 = 0.76238705550677388 * x11
    x15 = 0.76238705550677388 * x13
    x16 = x14 - x15
    x17 = x14 + x15
    x18 = x11**2
    x19 = x13**2
    x20 = (0.58123402240428867 * x18 + 0.58123402240428867 * x19) ** (-3 / 2)
    x21 = 0.80901699437494745 * x0
    x22 = 0.58778525229247314 * x1 - x21
    x23 = 0.58778525229247314 * x0
    x24 = 0.80901699437494745 * x1
    x25 = x23 + x24
    x26 = 0.76238705550677388 * x22
    x27 = 0.76238705550677388 * x25
    x28 = -x26 - x27
    x29 = -x27
    x30 = x26 + x29
    x31 = x22**2
    x32 = x25**2
    x33 = (0.58123402240428867 * x31 + 0.58123402240428867 * x32) ** (-3 / 2)
    x34 = -x23 + x24
    x35 = 0.58778525229247314 * x1 + x21
    x36 = 0.76238705550677388 * x34
    x37 = 0.76238705550677388 * x35
    x38 = -x36 - x37
    x39 = -x36 + x37
    x40 = x34**2
    x41 = x35**2
    x42 = (0.58123402240428867 * x40 + 0.58123402240428867 * x41) ** (-3 / 2)
    x43 = 0.95105651629515353 * x1 - x12
    x44 = x10 + x9
    x45 = 0.76238705550677388 * x43
    x46 = -0.76238705550677388 * x44
    x47 = -x45 - x46
    x48 = 0.76238705550677388 * x44 + x45
    x49 = x43**2
    x50 = x44**2
    x51 = (0.58123402240428867 * x49 + 0.58123402240428867 * x50) ** (-3 / 2)
    x52 = (
        0.29061701120214434 * x0 * x1 * x3 * x5 * x8
        + 0.29061701120214434 * x11 * x13 * x16 * x17 * x20
        - 0.29061701120214434 * x22 * x25 * x28 * x30 * x33
        + 0.29061701120214434 * x34 * x35 * x38 * x39 * x42
        - 0.29061701120214434 * x43 * x44 * x47 * x48 * x51
    )
    x53 = eps + 1
    x54 = x53**2
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x55 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x56 = 0.26233393990019416 * x55
    x57 = np.greater(s0, 3.8119352775338693)
    x62 = deficit0
    x63 = (
        -0.52466787980038831 * x55 * (x62 - 2) / (14.530850560107218 * r + 2 * x62**2 - 6 * x62 + 4)
    )
    x64 = eps - np.where(x57, x56, x63)
    x65 = 14.530850560107218 * r**2 * x64**2 / x54
    x66 = x52**2 * x65
    x67 = root0
    x68 = x54 * np.where(x57, 1, x67**2)
    x69 = (
        0.33783298880026918 * x18 * x19 * x20
        + 0.33783298880026918 * x31 * x32 * x33
        + 0.33783298880026918 * x40 * x41 * x42
        + 0.33783298880026918 * x49 * x50 * x51
        + 0.33783298880026918 * x6 * x7 * x8
    )
    x70 = 1 / (x53)
    x71 = r * x64 * x70
    x72 = 3.8119352775338693 * x71
    x73 = x68 + x69 * x72
    x74 = x53 * np.where(x57, 1, x67)
    x75 = x74 - 1
    x76 = x74 + 1
    x77 = x75 * x76
    x78 = (1 / 2) * x77
    x79 = (
        x72
        * (
            (1 / 4) * x16**2 * x17**2 * x20
            + (1 / 4) * x28**2 * x30**2 * x33
            + (1 / 4) * x3**2 * x5**2 * x8
            + (1 / 4) * x38**2 * x39**2 * x42
            + (1 / 4) * x47**2 * x48**2 * x51
        )
        - x78
    )
    x80 = (
        x0 * x4
        + 0.76238705550677388 * x11 * x13
        - 0.76238705550677388 * x22 * x25
        + 0.76238705550677388 * x34 * x35
        - 0.76238705550677388 * x43 * x44
    )
    x81 = 0.76238705550677388 * x6
    x82 = 0.76238705550677388 * x31
    x83 = 0.76238705550677388 * x49
    x84 = 0.76238705550677388 * x19
    x85 = 0.76238705550677388 * x41
    x86 = x81 + x82 + x83 + x84 + x85
    x87 = -x73 * x79
    x88 = -x66 - x87
    x89 = x68 + x77
    x90 = -x69 * x72 + x89
    x91 = -x52
    x92 = x52 * x65 * x91 - x79 * x90
    x93 = x72 * x73
    x94 = 3.8119352775338693 * r * x52 * x64 * x70 * x90 - x91 * x93
    x95 = (
        0.76238705550677388 * x18
        + 0.76238705550677388 * x32
        + 0.76238705550677388 * x40
        + 0.76238705550677388 * x50
        + 0.76238705550677388 * x7
    )
    x96 = 3.8119352775338693 * r * x64 * x70 * x90 * x91 - x52 * x93
    x97 = x68 * x78
    x98 = -5 * x64 * x70
    x99 = _rt.convex_root(
        _f0,
        _df0,
        x98,
        np.sqrt(np.maximum(0, x98))
        / np.sqrt(
            (1 / 2) * x0**4
            + (1 / 2) * x13**4
            + (1 / 2) * x22**4
            + (1 / 2) * x35**4
            + (1 / 2) * x43**4
        ),
    )
    x100 = 1 / np.sqrt(x6 + (x0 * x99 + x1) ** 2)
    x101 = 1 / np.sqrt(x31 + (x22 * x99 - x25) ** 2)
    x102 = 1 / np.sqrt(x49 + (x43 * x99 - x44) ** 2)
    x103 = x13 * x99
    x104 = 1 / np.sqrt(x19 + (x10 + x103 - x9) ** 2)
    x105 = x35 * x99
    x106 = 1 / np.sqrt(x41 + (x105 - x23 + x24) ** 2)
    x107 = x100 * x81 + x101 * x82 + x102 * x83 + x104 * x84 + x106 * x85
    x108 = x2 * x99 + x4
    x109 = 0.76238705550677388 * x22 * x99 + x29
    x110 = 0.76238705550677388 * x103 + x14
    x111 = -0.76238705550677388 * x43 * x99 - x46
    x112 = -0.76238705550677388 * x105 - x36
    x113 = (
        x0 * x100 * x108
        + x101 * x109 * x22
        - x102 * x111 * x43
        + x104 * x110 * x13
        - x106 * x112 * x35
    ) ** 2
    x114 = x53**4 * np.where(x57, 1, x67**4)
    x115 = x89**2
    x116 = (
        1.3116696995009707 * x100 * x108**2
        + 1.3116696995009707 * x101 * x109**2
        + 1.3116696995009707 * x102 * x111**2
        + 1.3116696995009707 * x104 * x110**2
        + 1.3116696995009707 * x106 * x112**2
    )
    return np.where(
        np.where(x57, np.greater_equal(eps, x56), np.greater_equal(eps, x63)),
        (
            r
            * (
                x80 * (x80 * (x73**2 - x90**2) + x86 * x96 + x94 * x95)
                + x86 * (x80 * x96 + x86 * (-x65 * x91**2 - x87) + x92 * x95)
                + x95 * (x80 * x94 + x86 * x92 + x88 * x95)
            )
            + x72 * x91 * x94
            + x73 * x88
            + x90 * x92
        )
        / (
            r * (-7.6238705550677386 * x52 * x71 * x80 * x86 + x73 * x80**2 + x79 * x86**2)
            - x66
            + x73 * x79
        ),
        (
            r
            * (
                x107 * (-x107 * x97 + (1 / 2) * x116 * x75 * x76 * x89)
                + x113 * (x114 - x115)
                + x116 * ((1 / 2) * x107 * x75 * x76 * x89 - x116 * x97)
            )
            - x114 * x78
            + x115 * x78
        )
        / (r * (-(x107**2) * x78 + x113 * x68) - x97),
    )


def _youngs_modulus__n5_phidefault(eps, s0, r):
    # youngs_modulus, fixed: n = 5, phi = default; 172 operations, 41 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _youngs_modulus__n5_phidefault_body(eps, s0, r)


def _youngs_modulus__n5_phidefault_body(eps, s0, r):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.8119352775338693)
    # hi + lo = -3.8119352775338693725 (the rounding of hi added back)
    x5 = (s0 - 3.8119352775338693) - 7.9582328310481897e-17
    x7 = root0
    x8 = x0 * np.where(x1, 1, x7)
    x9 = x8 - 1
    x10 = x8 + 1
    x11 = x10 * x9
    x12 = (1 / 2) * x11
    x13 = 1 / (x0)
    x14 = 0.26233393990019416 * x5
    x15 = deficit0
    x16 = (
        -0.52466787980038831 * x5 * (x15 - 2) / (14.530850560107218 * r + 2 * x15**2 - 6 * x15 + 4)
    )
    x17 = eps - np.where(x1, x14, x16)
    x18 = 1.8163563200134023 * r * x13 * x17
    x19 = -x12 + x18
    x20 = x0**2 * np.where(x1, 1, x7**2)
    x21 = x18 + x20
    x22 = x19 * x21
    x23 = x11 + x20
    x24 = -x18 + x23
    x25 = x12 * x20
    x26 = -5 * x13 * x17
    x27 = _rt.convex_root(_f0, _df0, x26, 1.0327955589886446 * np.sqrt(np.maximum(0, x26)))
    x28 = x27**2
    x29 = 0.76238705550677388 / np.sqrt(x28 + 1)
    # hi + lo = -3.0776835371752534026 (the rounding of hi added back)
    x30 = 1 / np.sqrt(((x27 - 3.0776835371752536) + 1.5604510480123677e-16) ** 2 + 1)
    # hi + lo = -0.72654252800536088590 (the rounding of hi added back)
    x31 = 1 / np.sqrt(((x27 - 0.7265425280053609) + 1.3283798985961028e-17) ** 2 + 1)
    # hi + lo = 0.72654252800536088590 (the rounding of hi added back)
    x32 = 1 / np.sqrt(((x27 + 0.7265425280053609) - 1.3283798985961028e-17) ** 2 + 1)
    # hi + lo = 3.0776835371752534026 (the rounding of hi added back)
    x33 = 1 / np.sqrt(((x27 + 3.0776835371752536) - 1.5604510480123677e-16) ** 2 + 1)
    x34 = (
        x29
        + 0.23559055644306948 * x30
        + 0.61678408419645636 * x31
        + 0.61678408419645636 * x32
        + 0.23559055644306948 * x33
    )
    x35 = 0.23559055644306948 * x27
    # hi + lo = -0.72507317707879223825 (the rounding of hi added back)
    x36 = (x35 - 0.72507317707879226) + 2.5401656102459546e-17
    # hi + lo = 0.72507317707879223825 (the rounding of hi added back)
    x37 = (x35 + 0.72507317707879226) - 2.5401656102459546e-17
    x38 = 0.61678408419645636 * x27
    # hi + lo = 0.44811986776556479729 (the rounding of hi added back)
    x39 = (-x38 + 0.44811986776556478) + 1.4000142741478882e-17
    # hi + lo = -0.44811986776556479729 (the rounding of hi added back)
    x40 = (-x38 - 0.44811986776556478) - 1.4000142741478882e-17
    x41 = (x27 * x29 + x30 * x36 - 1.0 * x31 * x39 - 1.0 * x32 * x40 + x33 * x37) ** 2
    x42 = x0**4 * np.where(x1, 1, x7**4)
    x43 = x23**2
    x44 = (
        x28 * x29
        + 4.2446523116118637 * x30 * x36**2
        + 1.6213129126099219 * x31 * x39**2
        + 1.6213129126099219 * x32 * x40**2
        + 4.2446523116118637 * x33 * x37**2
    )
    return np.where(
        np.where(x1, np.greater_equal(eps, x14), np.greater_equal(eps, x16)),
        (
            3.8119352775338693 * r * (-1.9059676387669346 * x19 * x24 + 1.9059676387669346 * x22)
            + x19 * x21**2
            - x19 * x24**2
        )
        / (3.6327126400268046 * r * x19 + x22),
        (
            r
            * (
                x34 * ((1 / 2) * x10 * x23 * x44 * x9 - x25 * x34)
                + x41 * (x42 - x43)
                + x44 * ((1 / 2) * x10 * x23 * x34 * x9 - x25 * x44)
            )
            - x12 * x42
            + x12 * x43
        )
        / (r * (-x12 * x34**2 + x20 * x41) - x25),
    )


def _youngs_modulus__n6(eps, s0, r, phi):
    # youngs_modulus, fixed: n = 6; 405 operations, 103 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _youngs_modulus__n6_body(eps, s0, r, phi)


def _youngs_modulus__n6_body(eps, s0, r, phi):
    def _f0(t):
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

    def _df0(t):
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
    x12 = (1 / 2) * x1
    x13 = -x11 + x12
    x14 = (1 / 2) * x0
    x15 = 0.8660254037844386 * x1 + x14
    x16 = 0.62040323940139974 * x13
    x17 = 0.62040323940139974 * x15
    x18 = x16 + x17
    x19 = -x18
    x20 = x16 - x17
    x21 = -x20
    x22 = x13**2
    x23 = x15**2
    x24 = (0.38490017945975052 * x22 + 0.38490017945975052 * x23) ** (-3 / 2)
    x25 = 0.8660254037844386 * x1 - x14
    x26 = x11 + x12
    x27 = 0.62040323940139974 * x25
    x28 = 0.62040323940139974 * x26
    x29 = x27 + x28
    x30 = -x29
    x31 = -x28
    x32 = x27 + x31
    x33 = x25**2
    x34 = x26**2
    x35 = (0.38490017945975052 * x33 + 0.38490017945975052 * x34) ** (-3 / 2)
    x36 = -x32
    x37 = (
        0.19245008972987526 * x0 * x1 * x10 * x4 * x9
        + 0.19245008972987526 * x0 * x1 * x5 * x6 * x9
        + 0.19245008972987526 * x13 * x15 * x18 * x20 * x24
        + 0.19245008972987526 * x13 * x15 * x19 * x21 * x24
        - 0.19245008972987526 * x25 * x26 * x29 * x35 * x36
        - 0.19245008972987526 * x25 * x26 * x30 * x32 * x35
    )
    x38 = r**2
    x39 = eps + 1
    x40 = x39**2
    x41 = 1 / (x40)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x42 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x43 = 0.2686424829558855 * x42
    x44 = np.greater(s0, 3.7224194364083982)
    x49 = deficit0
    x50 = -0.537284965911771 * x42 * (x49 - 2) / (13.856406460551018 * r + 2 * x49**2 - 6 * x49 + 4)
    x51 = eps - np.where(x44, x43, x50)
    x52 = x51**2
    x53 = 13.856406460551018 * x38 * x41 * x52
    x54 = x37**2 * x53
    x55 = root0
    x56 = x40 * np.where(x44, 1, x55**2)
    x57 = (8 / 27) * x22 * x23 * x24 + (8 / 27) * x33 * x34 * x35 + (8 / 27) * x7 * x8 * x9
    x58 = 1 / (x39)
    x59 = r * x51 * x58
    x60 = 3.7224194364083982 * x59
    x61 = x56 + x57 * x60
    x62 = x39 * np.where(x44, 1, x55)
    x63 = x62 - 1
    x64 = x62 + 1
    x65 = x63 * x64
    x66 = (1 / 2) * x65
    x67 = (1 / 4) * x9
    x68 = (1 / 4) * x24
    x69 = (1 / 4) * x35
    x70 = (
        x60
        * (
            x10**2 * x4**2 * x67
            + x18**2 * x20**2 * x68
            + x19**2 * x21**2 * x68
            + x29**2 * x36**2 * x69
            + x30**2 * x32**2 * x69
            + x5**2 * x6**2 * x67
        )
        - x66
    )
    x71 = (
        1.2408064788027995 * x0 * x1
        + 1.2408064788027995 * x13 * x15
        - 1.2408064788027995 * x25 * x26
    )
    x72 = 1.2408064788027995 * x7
    x73 = 1.2408064788027995 * x33
    x74 = 1.2408064788027995 * x23
    x75 = x72 + x73 + x74
    x76 = -x61 * x70
    x77 = -x54 - x76
    x78 = x56 + x65
    x79 = -x57 * x60 + x78
    x80 = -x37
    x81 = 13.856406460551018 * x37 * x38 * x41 * x52 * x80 - x70 * x79
    x82 = x60 * x61
    x83 = 3.7224194364083982 * r * x37 * x51 * x58 * x79 - x80 * x82
    x84 = 1.2408064788027995 * x22 + 1.2408064788027995 * x34 + 1.2408064788027995 * x8
    x85 = 3.7224194364083982 * r * x51 * x58 * x79 * x80 - x37 * x82
    x86 = x56 * x66
    x87 = -6 * x51 * x58
    x88 = _rt.convex_root(
        _f0, _df0, x87, np.sqrt(np.maximum(0, x87)) / np.sqrt(x0**4 + x15**4 + x25**4)
    )
    x89 = 1 / np.sqrt(x7 + (x0 * x88 + x1) ** 2)
    x90 = 1 / np.sqrt(x33 + (x25 * x88 - x26) ** 2)
    x91 = x15 * x88
    x92 = 1 / np.sqrt(x23 + (-x11 + x12 + x91) ** 2)
    x93 = x72 * x89 + x73 * x90 + x74 * x92
    x94 = x2 * x88 + x3
    x95 = -x94
    x96 = 0.62040323940139974 * x25 * x88 + x31
    x97 = -x96
    x98 = x16 + 0.62040323940139974 * x91
    x99 = -x98
    x100 = (
        x0 * x89 * x94
        - x0 * x89 * x95
        + x15 * x92 * x98
        - x15 * x92 * x99
        + x25 * x90 * x96
        - x25 * x90 * x97
    ) ** 2
    x101 = x39**4 * np.where(x44, 1, x55**4)
    x102 = x78**2
    x103 = 1.6118548977353129 * x89
    x104 = 1.6118548977353129 * x90
    x105 = 1.6118548977353129 * x92
    x106 = (
        x103 * x94**2
        + x103 * x95**2
        + x104 * x96**2
        + x104 * x97**2
        + x105 * x98**2
        + x105 * x99**2
    )
    return np.where(
        np.where(x44, np.greater_equal(eps, x43), np.greater_equal(eps, x50)),
        (
            r
            * (
                x71 * (x71 * (x61**2 - x79**2) + x75 * x85 + x83 * x84)
                + x75 * (x71 * x85 + x75 * (-x53 * x80**2 - x76) + x81 * x84)
                + x84 * (x71 * x83 + x75 * x81 + x77 * x84)
            )
            + x60 * x80 * x83
            + x61 * x77
            + x79 * x81
        )
        / (
            r * (-7.4448388728167965 * x37 * x59 * x71 * x75 + x61 * x71**2 + x70 * x75**2)
            - x54
            + x61 * x70
        ),
        (
            r
            * (
                x100 * (x101 - x102)
                + x106 * (-x106 * x86 + (1 / 2) * x63 * x64 * x78 * x93)
                + x93 * ((1 / 2) * x106 * x63 * x64 * x78 - x86 * x93)
            )
            - x101 * x66
            + x102 * x66
        )
        / (r * (x100 * x56 - x66 * x93**2) - x86),
    )


def _youngs_modulus__n6_phidefault(eps, s0, r):
    # youngs_modulus, fixed: n = 6, phi = default; 150 operations, 40 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _youngs_modulus__n6_phidefault_body(eps, s0, r)


def _youngs_modulus__n6_phidefault_body(eps, s0, r):
    def _f0(t):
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

    def _df0(t):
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

    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    x0 = eps + 1
    x1 = np.greater(s0, 3.7224194364083982)
    # hi + lo = -3.7224194364083983958 (the rounding of hi added back)
    x5 = (s0 - 3.7224194364083982) - 1.6572202617912562e-16
    x7 = root0
    x8 = x0 * np.where(x1, 1, x7)
    x9 = x8 - 1
    x10 = x8 + 1
    x11 = x10 * x9
    x12 = (1 / 2) * x11
    x13 = 1 / (x0)
    x14 = 0.2686424829558855 * x5
    x15 = deficit0
    x16 = -0.537284965911771 * x5 * (x15 - 2) / (13.856406460551018 * r + 2 * x15**2 - 6 * x15 + 4)
    x17 = eps - np.where(x1, x14, x16)
    x18 = 1.7320508075688772 * r * x13 * x17
    x19 = -x12 + x18
    x20 = x0**2 * np.where(x1, 1, x7**2)
    x21 = x18 + x20
    x22 = x19 * x21
    x23 = x11 + x20
    x24 = -x18 + x23
    x25 = x12 * x20
    x26 = -6 * x13 * x17
    x27 = _rt.convex_root(_f0, _df0, x26, 0.94280904158206336 * np.sqrt(np.maximum(0, x26)))
    x28 = x27**2
    x29 = 1.2408064788027995 / np.sqrt(x28 + 1)
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    x30 = 1 / np.sqrt(((x27 - 1.7320508075688772) - 1.0035084221806903e-16) ** 2 + 1)
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    x31 = 1 / np.sqrt(((x27 + 1.7320508075688772) + 1.0035084221806903e-16) ** 2 + 1)
    x32 = x29 + 0.62040323940139974 * x30 + 0.62040323940139974 * x31
    x33 = 0.31020161970069987 * x27
    # hi + lo = -0.53728496591177095978 (the rounding of hi added back)
    x34 = (x33 - 0.537284965911771) + 3.5507133598214609e-17
    # hi + lo = 0.53728496591177095978 (the rounding of hi added back)
    x35 = (x33 + 0.537284965911771) - 3.5507133598214609e-17
    x36 = -x34
    x37 = -x35
    x38 = (x27 * x29 + x30 * x34 - x30 * x36 + x31 * x35 - x31 * x37) ** 2
    x39 = x0**4 * np.where(x1, 1, x7**4)
    x40 = x23**2
    x41 = 3.2237097954706257 * x30
    x42 = 3.2237097954706257 * x31
    x43 = x28 * x29 + x34**2 * x41 + x35**2 * x42 + x36**2 * x41 + x37**2 * x42
    return np.where(
        np.where(x1, np.greater_equal(eps, x14), np.greater_equal(eps, x16)),
        (
            3.7224194364083982 * r * (-1.8612097182041991 * x19 * x24 + 1.8612097182041991 * x22)
            + x19 * x21**2
            - x19 * x24**2
        )
        / (3.4641016151377544 * r * x19 + x22),
        (
            r
            * (
                x32 * ((1 / 2) * x10 * x23 * x43 * x9 - x25 * x32)
                + x38 * (x39 - x40)
                + x43 * ((1 / 2) * x10 * x23 * x32 * x9 - x25 * x43)
            )
            - x12 * x39
            + x12 * x40
        )
        / (r * (-x12 * x32**2 + x20 * x38) - x25),
    )
