"""vmelastic.geometry: generated NumPy functions.

This file was written by `make derive` (python -m derive); do not edit it by hand.
Template: derive/emit/python/templates/module.py.jinja
Derived in: derive.physics.geometry
SymPy 1.14.0
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from . import _runtime as _rt

__all__ = [
    "area",
    "isoperimetric_quotient",
    "polygon_area",
    "edge_length",
    "perimeter",
    "perimeter_d_theta",
    "perimeter_d2_eps_theta",
    "perimeter_d2_theta",
    "perimeter_d_eps",
    "perimeter_with_derivatives",
]

# the real arguments' intervals, as the functions below check them
_ELL = _rt.Domain("ell", lower=0.0, lower_open=True, allowed="(0, inf)")
_ELL0 = _rt.Domain("ell0", lower=0.0, lower_open=True, allowed="(0, inf)")
_EPS = _rt.Domain("eps", lower=-1.0, lower_open=True, allowed="(-1, inf)")
_PHI = _rt.Domain("phi", allowed="(-inf, inf)")
_THETA = _rt.Domain(
    "theta",
    lower=-1.5707963267948966,
    lower_open=True,
    upper=1.5707963267948966,
    upper_open=True,
    allowed="(-pi/2 = -1.5707963267948966, pi/2 = 1.5707963267948966)",
)


def area(eps: ArrayLike, ell: ArrayLike) -> float | np.ndarray:
    r"""Area of the deformed cell, in A0.

    .. math::

        a = \ell^{2} \left(\epsilon + 1\right)^{2}

    Parameters
    ----------
    eps : float or array_like
        imposed isotropic strain (dilation > 0, compression < 0).
        Domain: (-1, inf).
    ell : float or array_like
        rescaled cell size: the undeformed cell has area ell**2 (units of A0).
        Domain: (0, inf).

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
    a = A/A0 of the cell of size ell under the strain eps.

    Independent of theta (det F_theta = 1) and of n.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:area``

    Paper: section II, a = ell^2 (1 + eps)^2; appendix C, A = det(F) A_regular.
    Derived in: derive.physics.geometry.
    """
    eps = _EPS.convert(eps)
    ell = _ELL.convert(ell)
    return _rt.evaluate(_area__general, (eps, ell), (_EPS, _ELL))


def _area__general(eps, ell):
    # area, fixed: none (general form); 4 operations, 0 intermediates
    return ell**2 * (eps + 1) ** 2


def isoperimetric_quotient(n: int) -> float | np.ndarray:
    r"""Isoperimetric quotient of the regular n-gon.

    .. math::

        s_0^{*} = 2 \sqrt{n} \sqrt{\tan{\left(\frac{\pi}{n} \right)}}

    Parameters
    ----------
    n : int
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        A scalar integer (not an array).

    Returns
    -------
    float or ndarray
        A float.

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
    s0*(n) = P/sqrt(A).

    Tends to 2 sqrt(pi) as n -> infinity (the disc).

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:isoperimetric_quotient``

    Paper: eq. (1), eq:isoperimetric.
    Derived in: derive.physics.geometry.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    return _rt.evaluate(_isoperimetric_quotient__general, (), (), extra=(n,))


def _isoperimetric_quotient__general(n):
    # isoperimetric_quotient, fixed: none (general form); 8 operations, 0 intermediates
    return 2 * np.sqrt(n) * np.sqrt(np.tan(3.1415926535897931 / n))


def polygon_area(ell0: ArrayLike, n: int) -> float | np.ndarray:
    r"""Area of the regular n-gon of edge length ell0.

    .. math::

        A = \frac{\ell_0^{2} n \cot{\left(\frac{\pi}{n} \right)}}{4}

    Parameters
    ----------
    ell0 : float or array_like
        edge length of the regular polygon.
        Domain: (0, inf).
    n : int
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
    Derived from n triangles about the centre; equal to the shoelace area of the vertices
    built from the edges nu_alpha for every explicit n the pipeline derives.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:polygon_area``

    Paper: appendix C, A = (n/4) ell0^2 cot(pi/n).
    Derived in: derive.physics.geometry.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    ell0 = _ELL0.convert(ell0)
    return _rt.evaluate(_polygon_area__general, (ell0,), (_ELL0,), extra=(n,))


def _polygon_area__general(ell0, n):
    # polygon_area, fixed: none (general form); 6 operations, 0 intermediates
    return (1 / 4) * ell0**2 * n * (1 / (np.tan(3.1415926535897931 / n)))


def edge_length(ell: ArrayLike, n: int) -> float | np.ndarray:
    r"""Edge length of the regular n-gon of linear size ell, in sqrt(A0).

    .. math::

        \ell_0 = \frac{2 \ell \sqrt{\tan{\left(\frac{\pi}{n} \right)}}}{\sqrt{n}}

    Parameters
    ----------
    ell : float or array_like
        rescaled cell size: the undeformed cell has area ell**2 (units of A0).
        Domain: (0, inf).
    n : int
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
    ell0 of the regular n-gon of area ell^2.

    ell0 = ell sqrt(4 tan(pi/n)/n): solved from (n/4) ell0^2 cot(pi/n) = ell^2.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:edge_length``

    Paper: section II, the prefactor of eq. (4); appendix C, ell = ell0/sqrt(A0).
    Derived in: derive.physics.geometry.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    ell = _ELL.convert(ell)
    return _rt.evaluate(_edge_length__general, (ell,), (_ELL,), extra=(n,))


def _edge_length__general(ell, n):
    # edge_length, fixed: none (general form); 9 operations, 0 intermediates
    return 2 * ell * np.sqrt(np.tan(3.1415926535897931 / n)) / np.sqrt(n)


def perimeter(
    eps: ArrayLike,
    theta: ArrayLike,
    ell: ArrayLike = 1.0,
    *,
    n: int = 6,
    phi: ArrayLike | None = None,
) -> float | np.ndarray:
    r"""Perimeter of the n-gon under dilation and self-shear, in sqrt(A0).

    .. math::

        p = \frac{2 \ell \left(\epsilon + 1\right) \sqrt{\tan{\left(\frac{\pi}{n} \right)}}
        \sum_{\alpha=0}^{n - 1} \sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi
        \right)} \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi
        \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi
        \right)}}}{\sqrt{n}}

    Parameters
    ----------
    eps : float or array_like
        imposed isotropic strain (dilation > 0, compression < 0).
        Domain: (-1, inf).
    theta : float or array_like
        self-shear (tilt) angle of the cell, t = tan(theta).
        Domain: (-pi/2 = -1.5707963267948966, pi/2 = 1.5707963267948966).
    ell : float or array_like, default 1.0
        rescaled cell size: the undeformed cell has area ell**2 (units of A0).
        Domain: (0, inf).
    n : int, default 6
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8]; other values use the general form.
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
    p(eps, theta, ell; n, phi), the sum of the deformed edges |F nu_alpha|.

    phi is the polygon's orientation relative to the shear axis: edge alpha points along 2
    pi alpha/n + phi. The default phi = pi/2 (one edge perpendicular to the shear axis) is
    the main text's hexagon; appendix C's edges have phi = 0. For theta != 0 the two differ:
    the perimeter is invariant under rotating the whole configuration, not under rotating
    the polygon relative to the shear axis.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:perimeter``
    - n = 3: ``eq:vm:perimeter:n3``
    - n = 3, phi omitted: ``eq:vm:perimeter:n3_phidefault``
    - n = 4: ``eq:vm:perimeter:n4``
    - n = 4, phi omitted: ``eq:vm:perimeter:n4_phidefault``
    - n = 5: ``eq:vm:perimeter:n5``
    - n = 5, phi omitted: ``eq:vm:perimeter:n5_phidefault``
    - n = 6: ``eq:vm:perimeter:n6``
    - n = 6, phi omitted: ``eq:vm:perimeter:n6_phidefault``
    - n = 7: ``eq:vm:perimeter:n7``
    - n = 7, phi omitted: ``eq:vm:perimeter:n7_phidefault``
    - n = 8: ``eq:vm:perimeter:n8``
    - n = 8, phi omitted: ``eq:vm:perimeter:n8_phidefault``

    Paper: eq. (4), the perimeter (hexagon, main text; see ERRATA.md), appendix C (general n).
    Derived in: derive.physics.geometry.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    theta = _THETA.convert(theta)
    ell = _ELL.convert(ell)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 3 and phi is None:
        return _rt.evaluate(_perimeter__n3_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL))
    if n == 4 and phi is None:
        return _rt.evaluate(_perimeter__n4_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL))
    if n == 5 and phi is None:
        return _rt.evaluate(_perimeter__n5_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL))
    if n == 6 and phi is None:
        return _rt.evaluate(_perimeter__n6_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL))
    if n == 7 and phi is None:
        return _rt.evaluate(_perimeter__n7_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL))
    if n == 8 and phi is None:
        return _rt.evaluate(_perimeter__n8_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL))
    if phi is None:
        phi = 1.5707963267948966
    if n == 3:
        return _rt.evaluate(_perimeter__n3, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI))
    if n == 4:
        return _rt.evaluate(_perimeter__n4, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI))
    if n == 5:
        return _rt.evaluate(_perimeter__n5, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI))
    if n == 6:
        return _rt.evaluate(_perimeter__n6, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI))
    if n == 7:
        return _rt.evaluate(_perimeter__n7, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI))
    if n == 8:
        return _rt.evaluate(_perimeter__n8, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI))
    return _rt.evaluate(
        _perimeter__general, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI), extra=(n,)
    )


def _perimeter__general(eps, theta, ell, phi, n):
    # perimeter, fixed: none (general form); 275 operations, 4 intermediates
    def _term2(alpha):
        y0 = np.sin(phi)
        y1 = 6.2831853071795862 * alpha / n
        y2 = np.cos(y1)
        y3 = np.cos(phi)
        y4 = np.sin(y1)
        y5 = y0 * y2 + y3 * y4
        return _rt.hypot(y5, -y0 * y4 + y2 * y3 + y5 * np.tan(theta))

    edge_sum2 = _rt.edge_sum(_term2, 0, n - 1)
    x0 = eps + 1
    x1 = ell * np.sqrt(np.tan(3.1415926535897931 / n)) / np.sqrt(n)
    x2 = 2 * x1
    x3 = edge_sum2 * x2
    return x0 * x3


def _perimeter__n3(eps, theta, ell, phi):
    # perimeter, fixed: n = 3; 27 operations, 23 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.8660254037844386 * x1
    x8 = (1 / 2) * x2
    x9 = x7 + x8
    x10 = 0.8660254037844386 * x2
    x11 = (1 / 2) * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = -x7 + x8
    x16 = -x15
    x17 = x16 * x3
    x18 = x10 + x11
    x19 = -x17 + x18
    x20 = _rt.hypot(x15, x19)
    x21 = 1.5196713713031851 * ell
    x22 = x21 * (x14 + x20 + x6)
    return x0 * x22


def _perimeter__n3_phidefault(eps, theta, ell):
    # perimeter, fixed: n = 3, phi = default; 14 operations, 4 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = 1.5196713713031851 * ell
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    x3 = x2 * (
        _rt.hypot(1, x1)
        + (1 / 2) * _rt.hypot(1, (x1 - 1.7320508075688772) - 1.0035084221806903e-16)
        + (1 / 2) * _rt.hypot(1, (x1 + 1.7320508075688772) + 1.0035084221806903e-16)
    )
    return x0 * x3


def _perimeter__n4(eps, theta, ell, phi):
    # perimeter, fixed: n = 4; 15 operations, 10 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = -x1 * x3 + x2
    x8 = _rt.hypot(x7, x1)
    x9 = ell * (2 * x6 + 2 * x8)
    return x0 * x9


def _perimeter__n4_phidefault(eps, theta, ell):
    # perimeter, fixed: n = 4, phi = default; 7 operations, 5 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = _rt.hypot(1, x1)
    x3 = 2 * x2
    x4 = ell * (x3 + 2)
    return x0 * x4


def _perimeter__n5(eps, theta, ell, phi):
    # perimeter, fixed: n = 5; 44 operations, 37 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.30901699437494745 * x2
    x8 = 0.95105651629515353 * x1
    x9 = x7 + x8
    x10 = 0.95105651629515353 * x2
    x11 = 0.30901699437494745 * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = 0.80901699437494745 * x2
    x16 = 0.58778525229247314 * x1
    x17 = x15 + x16
    x18 = 0.58778525229247314 * x2
    x19 = 0.80901699437494745 * x1
    x20 = x17 * x3
    x21 = -x18 + x19 + x20
    x22 = _rt.hypot(x17, x21)
    x23 = x7 - x8
    x24 = -x23
    x25 = x24 * x3
    x26 = x10 + x11
    x27 = -x25 + x26
    x28 = _rt.hypot(x23, x27)
    x29 = x15 - x16
    x30 = -x29
    x31 = x3 * x30
    x32 = x18 + x19
    x33 = -x31 + x32
    x34 = _rt.hypot(x29, x33)
    x35 = 0.76238705550677388 * ell
    x36 = x35 * (x14 + x22 + x28 + x34 + x6)
    return x0 * x36


def _perimeter__n5_phidefault(eps, theta, ell):
    # perimeter, fixed: n = 5, phi = default; 22 operations, 4 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = 0.76238705550677388 * ell
    # hi + lo = -3.0776835371752534026 (the rounding of hi added back)
    # hi + lo = -0.72654252800536088590 (the rounding of hi added back)
    # hi + lo = 0.72654252800536088590 (the rounding of hi added back)
    # hi + lo = 3.0776835371752534026 (the rounding of hi added back)
    x3 = x2 * (
        _rt.hypot(1, x1)
        + 0.30901699437494745 * _rt.hypot(1, (x1 - 3.0776835371752536) + 1.5604510480123677e-16)
        + 0.80901699437494745 * _rt.hypot(1, (x1 - 0.7265425280053609) + 1.3283798985961028e-17)
        + 0.80901699437494745 * _rt.hypot(1, (x1 + 0.7265425280053609) - 1.3283798985961028e-17)
        + 0.30901699437494745 * _rt.hypot(1, (x1 + 3.0776835371752536) - 1.5604510480123677e-16)
    )
    return x0 * x3


def _perimeter__n6(eps, theta, ell, phi):
    # perimeter, fixed: n = 6; 30 operations, 23 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.8660254037844386 * x1
    x8 = (1 / 2) * x2
    x9 = x7 + x8
    x10 = 0.8660254037844386 * x2
    x11 = (1 / 2) * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = -x7 + x8
    x16 = -x15
    x17 = x16 * x3
    x18 = x10 + x11
    x19 = -x17 + x18
    x20 = _rt.hypot(x15, x19)
    x21 = 0.62040323940139974 * ell
    x22 = x21 * (2 * x14 + 2 * x20 + 2 * x6)
    return x0 * x22


def _perimeter__n6_phidefault(eps, theta, ell):
    # perimeter, fixed: n = 6, phi = default; 13 operations, 4 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = 0.62040323940139974 * ell
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    x3 = x2 * (
        2 * _rt.hypot(1, x1)
        + _rt.hypot(1, (x1 - 1.7320508075688772) - 1.0035084221806903e-16)
        + _rt.hypot(1, (x1 + 1.7320508075688772) + 1.0035084221806903e-16)
    )
    return x0 * x3


def _perimeter__n7(eps, theta, ell, phi):
    # perimeter, fixed: n = 7; 61 operations, 51 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.22252093395631439 * x2
    x8 = 0.97492791218182362 * x1
    x9 = x7 + x8
    x10 = 0.97492791218182362 * x2
    x11 = 0.22252093395631439 * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = 0.62348980185873348 * x2
    x16 = 0.7818314824680298 * x1
    x17 = x15 + x16
    x18 = 0.7818314824680298 * x2
    x19 = 0.62348980185873348 * x1
    x20 = x17 * x3
    x21 = -x18 + x19 + x20
    x22 = _rt.hypot(x17, x21)
    x23 = 0.90096886790241915 * x2
    x24 = 0.43388373911755812 * x1
    x25 = x23 + x24
    x26 = 0.43388373911755812 * x2
    x27 = 0.90096886790241915 * x1
    x28 = x25 * x3
    x29 = -x26 + x27 + x28
    x30 = _rt.hypot(x25, x29)
    x31 = x7 - x8
    x32 = -x31
    x33 = x3 * x32
    x34 = x10 + x11
    x35 = -x33 + x34
    x36 = _rt.hypot(x31, x35)
    x37 = x15 - x16
    x38 = -x37
    x39 = x3 * x38
    x40 = x18 + x19
    x41 = -x39 + x40
    x42 = _rt.hypot(x37, x41)
    x43 = x23 - x24
    x44 = -x43
    x45 = x3 * x44
    x46 = x26 + x27
    x47 = -x45 + x46
    x48 = _rt.hypot(x43, x47)
    x49 = 0.52458125820643353 * ell
    x50 = x49 * (x14 + x22 + x30 + x36 + x42 + x48 + x6)
    return x0 * x50


def _perimeter__n7_phidefault(eps, theta, ell):
    # perimeter, fixed: n = 7, phi = default; 30 operations, 4 intermediates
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
        _rt.hypot(1, x1)
        + 0.22252093395631439 * _rt.hypot(1, (x1 - 4.381286267534823) - 9.6671411668011828e-17)
        + 0.62348980185873348 * _rt.hypot(1, (x1 - 1.2539603376627038) - 7.6374130217680354e-17)
        + 0.90096886790241915 * _rt.hypot(1, (x1 - 0.48157461880752866) + 2.0566691423264659e-17)
        + 0.90096886790241915 * _rt.hypot(1, (x1 + 0.48157461880752866) - 2.0566691423264659e-17)
        + 0.62348980185873348 * _rt.hypot(1, (x1 + 1.2539603376627038) + 7.6374130217680354e-17)
        + 0.22252093395631439 * _rt.hypot(1, (x1 + 4.381286267534823) + 9.6671411668011828e-17)
    )
    return x0 * x3


def _perimeter__n8(eps, theta, ell, phi):
    # perimeter, fixed: n = 8; 32 operations, 21 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = -x1 * x3 + x2
    x8 = _rt.hypot(x7, x1)
    x9 = 0.70710678118654757 * x2
    x10 = 0.70710678118654757 * x1
    x11 = x10 + x9
    x12 = x11 * x3
    x13 = x10 + x12 - x9
    x14 = _rt.hypot(x11, x13)
    x15 = -x10 + x9
    x16 = -x15
    x17 = x11 - x16 * x3
    x18 = _rt.hypot(x15, x17)
    x19 = 0.45508986056222733 * ell
    x20 = x19 * (2 * x14 + 2 * x18 + 2 * x6 + 2 * x8)
    return x0 * x20


def _perimeter__n8_phidefault(eps, theta, ell):
    # perimeter, fixed: n = 8, phi = default; 16 operations, 4 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = 0.45508986056222733 * ell
    x3 = x2 * (
        2 * _rt.hypot(1, x1)
        + 1.4142135623730951 * _rt.hypot(1, x1 - 1)
        + 1.4142135623730951 * _rt.hypot(1, x1 + 1)
        + 2
    )
    return x0 * x3


def perimeter_d_theta(
    eps: ArrayLike,
    theta: ArrayLike,
    ell: ArrayLike = 1.0,
    *,
    n: int = 6,
    phi: ArrayLike | None = None,
) -> float | np.ndarray:
    r"""Tilt derivative of the perimeter, in sqrt(A0).

    .. math::

        \partial_{\theta} p = \frac{2 \ell \left(\epsilon + 1\right)
        \left(\tan^{2}{\left(\theta \right)} + 1\right) \tan{\left(\theta \right)}
        \sqrt{\tan{\left(\frac{\pi}{n} \right)}} \sum_{\alpha=0}^{n - 1}
        \frac{\left(\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}
        \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi
        \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}} -
        \sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \cos{\left(\frac{2 \pi
        \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} - 2 \cos^{2}{\left(\frac{2
        \pi \alpha}{n} + \varphi \right)} + 1\right) \sin^{2}{\left(\frac{2 \pi \alpha}{n} +
        \varphi \right)}}{\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}
        \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi
        \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}}
        \left(\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}
        \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi
        \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}} +
        1\right)}}{\sqrt{n}}

    Parameters
    ----------
    eps : float or array_like
        imposed isotropic strain (dilation > 0, compression < 0).
        Domain: (-1, inf).
    theta : float or array_like
        self-shear (tilt) angle of the cell, t = tan(theta).
        Domain: (-pi/2 = -1.5707963267948966, pi/2 = 1.5707963267948966).
    ell : float or array_like, default 1.0
        rescaled cell size: the undeformed cell has area ell**2 (units of A0).
        Domain: (0, inf).
    n : int, default 6
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8]; other values use the general form.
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
    dp/d theta.

    A sum of non-negative edge terms times tan(theta): the cancelling cos sin/g parts (which
    add up to zero) are removed, so small theta keeps full relative accuracy. phi is the
    polygon's orientation relative to the shear axis: edge alpha points along 2 pi alpha/n +
    phi. The default phi = pi/2 (one edge perpendicular to the shear axis) is the main
    text's hexagon; appendix C's edges have phi = 0. For theta != 0 the two differ: the
    perimeter is invariant under rotating the whole configuration, not under rotating the
    polygon relative to the shear axis.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:perimeter_d_theta``
    - n = 3: ``eq:vm:perimeter_d_theta:n3``
    - n = 3, phi omitted: ``eq:vm:perimeter_d_theta:n3_phidefault``
    - n = 4: ``eq:vm:perimeter_d_theta:n4``
    - n = 4, phi omitted: ``eq:vm:perimeter_d_theta:n4_phidefault``
    - n = 5: ``eq:vm:perimeter_d_theta:n5``
    - n = 5, phi omitted: ``eq:vm:perimeter_d_theta:n5_phidefault``
    - n = 6: ``eq:vm:perimeter_d_theta:n6``
    - n = 6, phi omitted: ``eq:vm:perimeter_d_theta:n6_phidefault``
    - n = 7: ``eq:vm:perimeter_d_theta:n7``
    - n = 7, phi omitted: ``eq:vm:perimeter_d_theta:n7_phidefault``
    - n = 8: ``eq:vm:perimeter_d_theta:n8``
    - n = 8, phi omitted: ``eq:vm:perimeter_d_theta:n8_phidefault``

    Paper: eq. (6), eq:analyticalminimization.
    Derived in: derive.physics.geometry.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    theta = _THETA.convert(theta)
    ell = _ELL.convert(ell)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 3 and phi is None:
        return _rt.evaluate(
            _perimeter_d_theta__n3_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if n == 4 and phi is None:
        return _rt.evaluate(
            _perimeter_d_theta__n4_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if n == 5 and phi is None:
        return _rt.evaluate(
            _perimeter_d_theta__n5_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if n == 6 and phi is None:
        return _rt.evaluate(
            _perimeter_d_theta__n6_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if n == 7 and phi is None:
        return _rt.evaluate(
            _perimeter_d_theta__n7_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if n == 8 and phi is None:
        return _rt.evaluate(
            _perimeter_d_theta__n8_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 3:
        return _rt.evaluate(
            _perimeter_d_theta__n3, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    if n == 4:
        return _rt.evaluate(
            _perimeter_d_theta__n4, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    if n == 5:
        return _rt.evaluate(
            _perimeter_d_theta__n5, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    if n == 6:
        return _rt.evaluate(
            _perimeter_d_theta__n6, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    if n == 7:
        return _rt.evaluate(
            _perimeter_d_theta__n7, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    if n == 8:
        return _rt.evaluate(
            _perimeter_d_theta__n8, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    return _rt.evaluate(
        _perimeter_d_theta__general, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI), extra=(n,)
    )


def _perimeter_d_theta__general(eps, theta, ell, phi, n):
    # perimeter_d_theta, fixed: none (general form); 280 operations, 7 intermediates
    def _term1(alpha):
        y0 = np.sin(phi)
        y1 = 6.2831853071795862 * alpha / n
        y2 = np.cos(y1)
        y3 = np.cos(phi)
        y4 = np.sin(y1)
        y5 = y0 * y2 + y3 * y4
        y6 = y5**2
        y7 = y0 * y4
        y8 = y5 * np.tan(theta)
        y9 = y2 * y3 - y7 + y8
        y10 = _rt.hypot(y5, y9)
        y11 = y2 * y3 - y7
        return y6 * (y10 - 2 * y11**2 - y11 * y8 + 1) / ((y10 + 1) * np.sqrt(y6 + y9**2))

    edge_sum1 = _rt.edge_sum(_term1, 0, n - 1)
    x0 = eps + 1
    x1 = ell * np.sqrt(np.tan(3.1415926535897931 / n)) / np.sqrt(n)
    x4 = np.tan(theta)
    x5 = x4**2
    x6 = x5 + 1
    x7 = 2 * edge_sum1 * x6
    x8 = x1 * x4 * x7
    return x0 * x8


def _perimeter_d_theta__n3(eps, theta, ell, phi):
    # perimeter_d_theta, fixed: n = 3; 76 operations, 35 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.8660254037844386 * x1
    x8 = (1 / 2) * x2
    x9 = x7 + x8
    x10 = 0.8660254037844386 * x2
    x11 = (1 / 2) * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = -x7 + x8
    x16 = -x15
    x17 = x16 * x3
    x18 = x10 + x11
    x19 = -x17 + x18
    x20 = _rt.hypot(x15, x19)
    x21 = 1.5196713713031851 * ell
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
    return x23 * x35


def _perimeter_d_theta__n3_phidefault(eps, theta, ell):
    # perimeter_d_theta, fixed: n = 3, phi = default; 46 operations, 16 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = 1.5196713713031851 * ell
    x4 = x0 * x2
    x5 = x1**2
    x6 = x5 + 1
    x7 = (1 / 2) * x1
    # hi + lo = -0.86602540378443864676 (the rounding of hi added back)
    x8 = (x7 - 0.8660254037844386) - 5.0175421109034514e-17
    x9 = x8**2 + 1 / 4
    x10 = _rt.hypot(1 / 2, x8)
    x11 = 0.10825317547305482 * x1
    # hi + lo = 0.86602540378443864676 (the rounding of hi added back)
    x12 = (x7 + 0.8660254037844386) + 5.0175421109034514e-17
    x13 = x12**2 + 1 / 4
    x14 = _rt.hypot(1 / 2, x12)
    x15 = x6 * (
        ((1 / 4) * x10 + x11 - 1 / 8) / (np.sqrt(x9) * (x10 + 1))
        + 1 / np.sqrt(x6)
        + (-x11 + (1 / 4) * x14 - 1 / 8) / (np.sqrt(x13) * (x14 + 1))
    )
    x16 = x1 * x15
    return x16 * x4


def _perimeter_d_theta__n4(eps, theta, ell, phi):
    # perimeter_d_theta, fixed: n = 4; 55 operations, 24 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = -x1 * x3 + x2
    x8 = _rt.hypot(x7, x1)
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
    return x10 * x24


def _perimeter_d_theta__n4_phidefault(eps, theta, ell):
    # perimeter_d_theta, fixed: n = 4, phi = default; 7 operations, 6 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = _rt.hypot(1, x1)
    x3 = 2 * x2
    x5 = ell * x0
    x6 = x1 * x3
    return x5 * x6


def _perimeter_d_theta__n5(eps, theta, ell, phi):
    # perimeter_d_theta, fixed: n = 5; 124 operations, 55 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.30901699437494745 * x2
    x8 = 0.95105651629515353 * x1
    x9 = x7 + x8
    x10 = 0.95105651629515353 * x2
    x11 = 0.30901699437494745 * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = 0.80901699437494745 * x2
    x16 = 0.58778525229247314 * x1
    x17 = x15 + x16
    x18 = 0.58778525229247314 * x2
    x19 = 0.80901699437494745 * x1
    x20 = x17 * x3
    x21 = -x18 + x19 + x20
    x22 = _rt.hypot(x17, x21)
    x23 = x7 - x8
    x24 = -x23
    x25 = x24 * x3
    x26 = x10 + x11
    x27 = -x25 + x26
    x28 = _rt.hypot(x23, x27)
    x29 = x15 - x16
    x30 = -x29
    x31 = x3 * x30
    x32 = x18 + x19
    x33 = -x31 + x32
    x34 = _rt.hypot(x29, x33)
    x35 = 0.76238705550677388 * ell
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
    return x37 * x55


def _perimeter_d_theta__n5_phidefault(eps, theta, ell):
    # perimeter_d_theta, fixed: n = 5, phi = default; 72 operations, 24 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = 0.76238705550677388 * ell
    x4 = x0 * x2
    x5 = x1**2
    x6 = x5 + 1
    x7 = 0.80901699437494745 * x1
    # hi + lo = -0.58778525229247312917 (the rounding of hi added back)
    x8 = (x7 - 0.58778525229247314) + 7.9347508381900201e-18
    # hi + lo = 0.65450849718747371205 (the rounding of hi added back)
    x9 = (x8**2 + 0.65450849718747373) - 1.3580288009206265e-17
    x10 = _rt.hypot(0.80901699437494745, x8)
    x11 = 0.47552825814757677 * x1
    # hi + lo = 0.58778525229247312917 (the rounding of hi added back)
    x12 = (x7 + 0.58778525229247314) - 7.9347508381900201e-18
    # hi + lo = 0.65450849718747371205 (the rounding of hi added back)
    x13 = (x12**2 + 0.65450849718747373) - 1.3580288009206265e-17
    x14 = _rt.hypot(0.80901699437494745, x12)
    x15 = 0.30901699437494745 * x1
    # hi + lo = -0.95105651629515357212 (the rounding of hi added back)
    x16 = (x15 - 0.95105651629515353) - 4.0934500900087295e-17
    # hi + lo = 0.095491502812526287949 (the rounding of hi added back)
    x17 = (x16**2 + 0.095491502812526288) - 2.9749979860819206e-19
    x18 = _rt.hypot(0.30901699437494745, x16)
    x19 = 0.29389262614623657 * x1
    # hi + lo = 0.95105651629515357212 (the rounding of hi added back)
    x20 = (x15 + 0.95105651629515353) + 4.0934500900087295e-17
    # hi + lo = 0.095491502812526287949 (the rounding of hi added back)
    x21 = (x20**2 + 0.095491502812526288) - 2.9749979860819206e-19
    x22 = _rt.hypot(0.30901699437494745, x20)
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
    return x24 * x4


def _perimeter_d_theta__n6(eps, theta, ell, phi):
    # perimeter_d_theta, fixed: n = 6; 94 operations, 41 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.8660254037844386 * x1
    x8 = (1 / 2) * x2
    x9 = x7 + x8
    x10 = 0.8660254037844386 * x2
    x11 = (1 / 2) * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = -x7 + x8
    x16 = -x15
    x17 = x16 * x3
    x18 = x10 + x11
    x19 = -x17 + x18
    x20 = _rt.hypot(x15, x19)
    x21 = 0.62040323940139974 * ell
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
    return x23 * x41


def _perimeter_d_theta__n6_phidefault(eps, theta, ell):
    # perimeter_d_theta, fixed: n = 6, phi = default; 60 operations, 20 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = 0.62040323940139974 * ell
    x4 = x0 * x2
    x5 = x1**2
    x6 = x5 + 1
    x7 = (1 / 2) * x1
    # hi + lo = -0.86602540378443864676 (the rounding of hi added back)
    x8 = (x7 - 0.8660254037844386) - 5.0175421109034514e-17
    x9 = x8**2 + 1 / 4
    x10 = _rt.hypot(1 / 2, x8)
    x11 = 0.10825317547305482 * x1
    x12 = ((1 / 4) * x10 + x11 - 1 / 8) / (x10 + 1)
    # hi + lo = 0.86602540378443864676 (the rounding of hi added back)
    x13 = (x7 + 0.8660254037844386) + 5.0175421109034514e-17
    x14 = x13**2 + 1 / 4
    x15 = _rt.hypot(1 / 2, x13)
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
    return x20 * x4


def _perimeter_d_theta__n7(eps, theta, ell, phi):
    # perimeter_d_theta, fixed: n = 7; 171 operations, 75 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.22252093395631439 * x2
    x8 = 0.97492791218182362 * x1
    x9 = x7 + x8
    x10 = 0.97492791218182362 * x2
    x11 = 0.22252093395631439 * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = 0.62348980185873348 * x2
    x16 = 0.7818314824680298 * x1
    x17 = x15 + x16
    x18 = 0.7818314824680298 * x2
    x19 = 0.62348980185873348 * x1
    x20 = x17 * x3
    x21 = -x18 + x19 + x20
    x22 = _rt.hypot(x17, x21)
    x23 = 0.90096886790241915 * x2
    x24 = 0.43388373911755812 * x1
    x25 = x23 + x24
    x26 = 0.43388373911755812 * x2
    x27 = 0.90096886790241915 * x1
    x28 = x25 * x3
    x29 = -x26 + x27 + x28
    x30 = _rt.hypot(x25, x29)
    x31 = x7 - x8
    x32 = -x31
    x33 = x3 * x32
    x34 = x10 + x11
    x35 = -x33 + x34
    x36 = _rt.hypot(x31, x35)
    x37 = x15 - x16
    x38 = -x37
    x39 = x3 * x38
    x40 = x18 + x19
    x41 = -x39 + x40
    x42 = _rt.hypot(x37, x41)
    x43 = x23 - x24
    x44 = -x43
    x45 = x3 * x44
    x46 = x26 + x27
    x47 = -x45 + x46
    x48 = _rt.hypot(x43, x47)
    x49 = 0.52458125820643353 * ell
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
    return x51 * x75


def _perimeter_d_theta__n7_phidefault(eps, theta, ell):
    # perimeter_d_theta, fixed: n = 7, phi = default; 102 operations, 32 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = 0.52458125820643353 * ell
    x4 = x0 * x2
    x5 = x1**2
    x6 = x5 + 1
    x7 = 0.90096886790241915 * x1
    # hi + lo = -0.43388373911755812048 (the rounding of hi added back)
    x8 = (x7 - 0.43388373911755812) - 7.4071890789466767e-20
    # hi + lo = 0.81174490092936676526 (the rounding of hi added back)
    x9 = (x8**2 + 0.8117449009293668) - 3.1930651628553347e-17
    x10 = _rt.hypot(x8, 0.90096886790241915)
    x11 = 0.3909157412340149 * x1
    x12 = 0.22252093395631439 * x1
    # hi + lo = -0.97492791218182360702 (the rounding of hi added back)
    x13 = (x12 - 0.97492791218182362) + 1.2323837650624249e-17
    # hi + lo = 0.049515566048790436882 (the rounding of hi added back)
    x14 = (x13**2 + 0.049515566048790434) + 2.9424295226275172e-18
    x15 = _rt.hypot(x13, 0.22252093395631439)
    x16 = 0.21694186955877906 * x1
    # hi + lo = 0.43388373911755812048 (the rounding of hi added back)
    x17 = (x7 + 0.43388373911755812) + 7.4071890789466767e-20
    # hi + lo = 0.81174490092936676526 (the rounding of hi added back)
    x18 = (x17**2 + 0.8117449009293668) - 3.1930651628553347e-17
    x19 = _rt.hypot(x17, 0.90096886790241915)
    # hi + lo = 0.97492791218182360702 (the rounding of hi added back)
    x20 = (x12 + 0.97492791218182362) - 1.2323837650624249e-17
    # hi + lo = 0.049515566048790436882 (the rounding of hi added back)
    x21 = (x20**2 + 0.049515566048790434) + 2.9424295226275172e-18
    x22 = _rt.hypot(x20, 0.22252093395631439)
    x23 = 0.62348980185873348 * x1
    # hi + lo = -0.78183148246802980871 (the rounding of hi added back)
    x24 = (x23 - 0.7818314824680298) - 5.0743203625828678e-18
    # hi + lo = 0.38873953302184279786 (the rounding of hi added back)
    x25 = (x24**2 + 0.38873953302184278) + 2.2049328202018601e-17
    x26 = _rt.hypot(x24, 0.62348980185873348)
    x27 = 0.48746395609091181 * x1
    # hi + lo = 0.78183148246802980871 (the rounding of hi added back)
    x28 = (x23 + 0.7818314824680298) + 5.0743203625828678e-18
    # hi + lo = 0.38873953302184279786 (the rounding of hi added back)
    x29 = (x28**2 + 0.38873953302184278) + 2.2049328202018601e-17
    x30 = _rt.hypot(x28, 0.62348980185873348)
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
    return x32 * x4


def _perimeter_d_theta__n8(eps, theta, ell, phi):
    # perimeter_d_theta, fixed: n = 8; 108 operations, 45 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = -x1 * x3 + x2
    x8 = _rt.hypot(x7, x1)
    x9 = 0.70710678118654757 * x2
    x10 = 0.70710678118654757 * x1
    x11 = x10 + x9
    x12 = x11 * x3
    x13 = x10 + x12 - x9
    x14 = _rt.hypot(x11, x13)
    x15 = -x10 + x9
    x16 = -x15
    x17 = x11 - x16 * x3
    x18 = _rt.hypot(x15, x17)
    x19 = 0.45508986056222733 * ell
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
    return x21 * x45


def _perimeter_d_theta__n8_phidefault(eps, theta, ell):
    # perimeter_d_theta, fixed: n = 8, phi = default; 54 operations, 20 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = 0.45508986056222733 * ell
    x4 = x0 * x2
    x5 = x1**2
    x6 = x5 + 1
    x7 = 0.70710678118654757 * x1
    # hi + lo = -0.70710678118654752440 (the rounding of hi added back)
    x8 = (x7 - 0.70710678118654757) + 4.8336466567264567e-17
    x9 = x8**2 + 1 / 2
    x10 = _rt.hypot(0.70710678118654757, x8)
    x11 = (1 / 4) * x1
    x12 = ((1 / 2) * x10 + x11) / (x10 + 1)
    # hi + lo = 0.70710678118654752440 (the rounding of hi added back)
    x13 = (x7 + 0.70710678118654757) - 4.8336466567264567e-17
    x14 = x13**2 + 1 / 2
    x15 = _rt.hypot(0.70710678118654757, x13)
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
    return x20 * x4


def perimeter_d2_eps_theta(
    eps: ArrayLike,
    theta: ArrayLike,
    ell: ArrayLike = 1.0,
    *,
    n: int = 6,
    phi: ArrayLike | None = None,
) -> float | np.ndarray:
    r"""Mixed strain-tilt derivative of the perimeter, in sqrt(A0).

    .. math::

        \partial_{\epsilon}\partial_{\theta} p = \frac{2 \ell \left(\tan^{2}{\left(\theta
        \right)} + 1\right) \tan{\left(\theta \right)} \sqrt{\tan{\left(\frac{\pi}{n}
        \right)}} \sum_{\alpha=0}^{n - 1} \frac{\left(\sqrt{\left(\sin{\left(\frac{2 \pi
        \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi
        \alpha}{n} + \varphi \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} +
        \varphi \right)}} - \sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}
        \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} - 2
        \cos^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} + 1\right)
        \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi
        \right)}}{\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}
        \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi
        \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}}
        \left(\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}
        \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi
        \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}} +
        1\right)}}{\sqrt{n}}

    Parameters
    ----------
    eps : float or array_like
        imposed isotropic strain (dilation > 0, compression < 0).
        Domain: (-1, inf).
    theta : float or array_like
        self-shear (tilt) angle of the cell, t = tan(theta).
        Domain: (-pi/2 = -1.5707963267948966, pi/2 = 1.5707963267948966).
    ell : float or array_like, default 1.0
        rescaled cell size: the undeformed cell has area ell**2 (units of A0).
        Domain: (0, inf).
    n : int, default 6
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8]; other values use the general form.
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
    d^2p/d eps d theta = (dp/d theta)/(1 + eps).

    Same form as dp/d theta. phi is the polygon's orientation relative to the shear axis:
    edge alpha points along 2 pi alpha/n + phi. The default phi = pi/2 (one edge
    perpendicular to the shear axis) is the main text's hexagon; appendix C's edges have phi
    = 0. For theta != 0 the two differ: the perimeter is invariant under rotating the whole
    configuration, not under rotating the polygon relative to the shear axis.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:perimeter_d2_eps_theta``
    - n = 3: ``eq:vm:perimeter_d2_eps_theta:n3``
    - n = 3, phi omitted: ``eq:vm:perimeter_d2_eps_theta:n3_phidefault``
    - n = 4: ``eq:vm:perimeter_d2_eps_theta:n4``
    - n = 4, phi omitted: ``eq:vm:perimeter_d2_eps_theta:n4_phidefault``
    - n = 5: ``eq:vm:perimeter_d2_eps_theta:n5``
    - n = 5, phi omitted: ``eq:vm:perimeter_d2_eps_theta:n5_phidefault``
    - n = 6: ``eq:vm:perimeter_d2_eps_theta:n6``
    - n = 6, phi omitted: ``eq:vm:perimeter_d2_eps_theta:n6_phidefault``
    - n = 7: ``eq:vm:perimeter_d2_eps_theta:n7``
    - n = 7, phi omitted: ``eq:vm:perimeter_d2_eps_theta:n7_phidefault``
    - n = 8: ``eq:vm:perimeter_d2_eps_theta:n8``
    - n = 8, phi omitted: ``eq:vm:perimeter_d2_eps_theta:n8_phidefault``

    Paper: section III (the coupling of strain and tilt).
    Derived in: derive.physics.geometry.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    theta = _THETA.convert(theta)
    ell = _ELL.convert(ell)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 3 and phi is None:
        return _rt.evaluate(
            _perimeter_d2_eps_theta__n3_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if n == 4 and phi is None:
        return _rt.evaluate(
            _perimeter_d2_eps_theta__n4_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if n == 5 and phi is None:
        return _rt.evaluate(
            _perimeter_d2_eps_theta__n5_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if n == 6 and phi is None:
        return _rt.evaluate(
            _perimeter_d2_eps_theta__n6_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if n == 7 and phi is None:
        return _rt.evaluate(
            _perimeter_d2_eps_theta__n7_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if n == 8 and phi is None:
        return _rt.evaluate(
            _perimeter_d2_eps_theta__n8_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 3:
        return _rt.evaluate(
            _perimeter_d2_eps_theta__n3, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    if n == 4:
        return _rt.evaluate(
            _perimeter_d2_eps_theta__n4, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    if n == 5:
        return _rt.evaluate(
            _perimeter_d2_eps_theta__n5, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    if n == 6:
        return _rt.evaluate(
            _perimeter_d2_eps_theta__n6, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    if n == 7:
        return _rt.evaluate(
            _perimeter_d2_eps_theta__n7, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    if n == 8:
        return _rt.evaluate(
            _perimeter_d2_eps_theta__n8, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    return _rt.evaluate(
        _perimeter_d2_eps_theta__general,
        (eps, theta, ell, phi),
        (_EPS, _THETA, _ELL, _PHI),
        extra=(n,),
    )


def _perimeter_d2_eps_theta__general(eps, theta, ell, phi, n):
    # perimeter_d2_eps_theta, fixed: none (general form); 278 operations, 6 intermediates
    def _term1(alpha):
        y0 = np.sin(phi)
        y1 = 6.2831853071795862 * alpha / n
        y2 = np.cos(y1)
        y3 = np.cos(phi)
        y4 = np.sin(y1)
        y5 = y0 * y2 + y3 * y4
        y6 = y5**2
        y7 = y0 * y4
        y8 = y5 * np.tan(theta)
        y9 = y2 * y3 - y7 + y8
        y10 = _rt.hypot(y5, y9)
        y11 = y2 * y3 - y7
        return y6 * (y10 - 2 * y11**2 - y11 * y8 + 1) / ((y10 + 1) * np.sqrt(y6 + y9**2))

    edge_sum1 = _rt.edge_sum(_term1, 0, n - 1)
    x1 = ell * np.sqrt(np.tan(3.1415926535897931 / n)) / np.sqrt(n)
    x4 = np.tan(theta)
    x5 = x4**2
    x6 = x5 + 1
    x7 = 2 * edge_sum1 * x6
    x8 = x1 * x4 * x7
    return x8


def _perimeter_d2_eps_theta__n3(eps, theta, ell, phi):
    # perimeter_d2_eps_theta, fixed: n = 3; 74 operations, 33 intermediates
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.8660254037844386 * x1
    x8 = (1 / 2) * x2
    x9 = x7 + x8
    x10 = 0.8660254037844386 * x2
    x11 = (1 / 2) * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = -x7 + x8
    x16 = -x15
    x17 = x16 * x3
    x18 = x10 + x11
    x19 = -x17 + x18
    x20 = _rt.hypot(x15, x19)
    x21 = 1.5196713713031851 * ell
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
    return x21 * x35


def _perimeter_d2_eps_theta__n3_phidefault(eps, theta, ell):
    # perimeter_d2_eps_theta, fixed: n = 3, phi = default; 44 operations, 14 intermediates
    x1 = np.tan(theta)
    x2 = 1.5196713713031851 * ell
    x5 = x1**2
    x6 = x5 + 1
    x7 = (1 / 2) * x1
    # hi + lo = -0.86602540378443864676 (the rounding of hi added back)
    x8 = (x7 - 0.8660254037844386) - 5.0175421109034514e-17
    x9 = x8**2 + 1 / 4
    x10 = _rt.hypot(1 / 2, x8)
    x11 = 0.10825317547305482 * x1
    # hi + lo = 0.86602540378443864676 (the rounding of hi added back)
    x12 = (x7 + 0.8660254037844386) + 5.0175421109034514e-17
    x13 = x12**2 + 1 / 4
    x14 = _rt.hypot(1 / 2, x12)
    x15 = x6 * (
        ((1 / 4) * x10 + x11 - 1 / 8) / (np.sqrt(x9) * (x10 + 1))
        + 1 / np.sqrt(x6)
        + (-x11 + (1 / 4) * x14 - 1 / 8) / (np.sqrt(x13) * (x14 + 1))
    )
    x16 = x1 * x15
    return x16 * x2


def _perimeter_d2_eps_theta__n4(eps, theta, ell, phi):
    # perimeter_d2_eps_theta, fixed: n = 4; 53 operations, 22 intermediates
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = -x1 * x3 + x2
    x8 = _rt.hypot(x7, x1)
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
    return ell * x24


def _perimeter_d2_eps_theta__n4_phidefault(eps, theta, ell):
    # perimeter_d2_eps_theta, fixed: n = 4, phi = default; 5 operations, 4 intermediates
    x1 = np.tan(theta)
    x2 = _rt.hypot(1, x1)
    x3 = 2 * x2
    x6 = x1 * x3
    return ell * x6


def _perimeter_d2_eps_theta__n5(eps, theta, ell, phi):
    # perimeter_d2_eps_theta, fixed: n = 5; 122 operations, 53 intermediates
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.30901699437494745 * x2
    x8 = 0.95105651629515353 * x1
    x9 = x7 + x8
    x10 = 0.95105651629515353 * x2
    x11 = 0.30901699437494745 * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = 0.80901699437494745 * x2
    x16 = 0.58778525229247314 * x1
    x17 = x15 + x16
    x18 = 0.58778525229247314 * x2
    x19 = 0.80901699437494745 * x1
    x20 = x17 * x3
    x21 = -x18 + x19 + x20
    x22 = _rt.hypot(x17, x21)
    x23 = x7 - x8
    x24 = -x23
    x25 = x24 * x3
    x26 = x10 + x11
    x27 = -x25 + x26
    x28 = _rt.hypot(x23, x27)
    x29 = x15 - x16
    x30 = -x29
    x31 = x3 * x30
    x32 = x18 + x19
    x33 = -x31 + x32
    x34 = _rt.hypot(x29, x33)
    x35 = 0.76238705550677388 * ell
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
    return x35 * x55


def _perimeter_d2_eps_theta__n5_phidefault(eps, theta, ell):
    # perimeter_d2_eps_theta, fixed: n = 5, phi = default; 70 operations, 22 intermediates
    x1 = np.tan(theta)
    x2 = 0.76238705550677388 * ell
    x5 = x1**2
    x6 = x5 + 1
    x7 = 0.80901699437494745 * x1
    # hi + lo = -0.58778525229247312917 (the rounding of hi added back)
    x8 = (x7 - 0.58778525229247314) + 7.9347508381900201e-18
    # hi + lo = 0.65450849718747371205 (the rounding of hi added back)
    x9 = (x8**2 + 0.65450849718747373) - 1.3580288009206265e-17
    x10 = _rt.hypot(0.80901699437494745, x8)
    x11 = 0.47552825814757677 * x1
    # hi + lo = 0.58778525229247312917 (the rounding of hi added back)
    x12 = (x7 + 0.58778525229247314) - 7.9347508381900201e-18
    # hi + lo = 0.65450849718747371205 (the rounding of hi added back)
    x13 = (x12**2 + 0.65450849718747373) - 1.3580288009206265e-17
    x14 = _rt.hypot(0.80901699437494745, x12)
    x15 = 0.30901699437494745 * x1
    # hi + lo = -0.95105651629515357212 (the rounding of hi added back)
    x16 = (x15 - 0.95105651629515353) - 4.0934500900087295e-17
    # hi + lo = 0.095491502812526287949 (the rounding of hi added back)
    x17 = (x16**2 + 0.095491502812526288) - 2.9749979860819206e-19
    x18 = _rt.hypot(0.30901699437494745, x16)
    x19 = 0.29389262614623657 * x1
    # hi + lo = 0.95105651629515357212 (the rounding of hi added back)
    x20 = (x15 + 0.95105651629515353) + 4.0934500900087295e-17
    # hi + lo = 0.095491502812526287949 (the rounding of hi added back)
    x21 = (x20**2 + 0.095491502812526288) - 2.9749979860819206e-19
    x22 = _rt.hypot(0.30901699437494745, x20)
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
    return x2 * x24


def _perimeter_d2_eps_theta__n6(eps, theta, ell, phi):
    # perimeter_d2_eps_theta, fixed: n = 6; 92 operations, 39 intermediates
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.8660254037844386 * x1
    x8 = (1 / 2) * x2
    x9 = x7 + x8
    x10 = 0.8660254037844386 * x2
    x11 = (1 / 2) * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = -x7 + x8
    x16 = -x15
    x17 = x16 * x3
    x18 = x10 + x11
    x19 = -x17 + x18
    x20 = _rt.hypot(x15, x19)
    x21 = 0.62040323940139974 * ell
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
    return x21 * x41


def _perimeter_d2_eps_theta__n6_phidefault(eps, theta, ell):
    # perimeter_d2_eps_theta, fixed: n = 6, phi = default; 58 operations, 18 intermediates
    x1 = np.tan(theta)
    x2 = 0.62040323940139974 * ell
    x5 = x1**2
    x6 = x5 + 1
    x7 = (1 / 2) * x1
    # hi + lo = -0.86602540378443864676 (the rounding of hi added back)
    x8 = (x7 - 0.8660254037844386) - 5.0175421109034514e-17
    x9 = x8**2 + 1 / 4
    x10 = _rt.hypot(1 / 2, x8)
    x11 = 0.10825317547305482 * x1
    x12 = ((1 / 4) * x10 + x11 - 1 / 8) / (x10 + 1)
    # hi + lo = 0.86602540378443864676 (the rounding of hi added back)
    x13 = (x7 + 0.8660254037844386) + 5.0175421109034514e-17
    x14 = x13**2 + 1 / 4
    x15 = _rt.hypot(1 / 2, x13)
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
    return x2 * x20


def _perimeter_d2_eps_theta__n7(eps, theta, ell, phi):
    # perimeter_d2_eps_theta, fixed: n = 7; 169 operations, 73 intermediates
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.22252093395631439 * x2
    x8 = 0.97492791218182362 * x1
    x9 = x7 + x8
    x10 = 0.97492791218182362 * x2
    x11 = 0.22252093395631439 * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = 0.62348980185873348 * x2
    x16 = 0.7818314824680298 * x1
    x17 = x15 + x16
    x18 = 0.7818314824680298 * x2
    x19 = 0.62348980185873348 * x1
    x20 = x17 * x3
    x21 = -x18 + x19 + x20
    x22 = _rt.hypot(x17, x21)
    x23 = 0.90096886790241915 * x2
    x24 = 0.43388373911755812 * x1
    x25 = x23 + x24
    x26 = 0.43388373911755812 * x2
    x27 = 0.90096886790241915 * x1
    x28 = x25 * x3
    x29 = -x26 + x27 + x28
    x30 = _rt.hypot(x25, x29)
    x31 = x7 - x8
    x32 = -x31
    x33 = x3 * x32
    x34 = x10 + x11
    x35 = -x33 + x34
    x36 = _rt.hypot(x31, x35)
    x37 = x15 - x16
    x38 = -x37
    x39 = x3 * x38
    x40 = x18 + x19
    x41 = -x39 + x40
    x42 = _rt.hypot(x37, x41)
    x43 = x23 - x24
    x44 = -x43
    x45 = x3 * x44
    x46 = x26 + x27
    x47 = -x45 + x46
    x48 = _rt.hypot(x43, x47)
    x49 = 0.52458125820643353 * ell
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
    return x49 * x75


def _perimeter_d2_eps_theta__n7_phidefault(eps, theta, ell):
    # perimeter_d2_eps_theta, fixed: n = 7, phi = default; 100 operations, 30 intermediates
    x1 = np.tan(theta)
    x2 = 0.52458125820643353 * ell
    x5 = x1**2
    x6 = x5 + 1
    x7 = 0.90096886790241915 * x1
    # hi + lo = -0.43388373911755812048 (the rounding of hi added back)
    x8 = (x7 - 0.43388373911755812) - 7.4071890789466767e-20
    # hi + lo = 0.81174490092936676526 (the rounding of hi added back)
    x9 = (x8**2 + 0.8117449009293668) - 3.1930651628553347e-17
    x10 = _rt.hypot(x8, 0.90096886790241915)
    x11 = 0.3909157412340149 * x1
    x12 = 0.22252093395631439 * x1
    # hi + lo = -0.97492791218182360702 (the rounding of hi added back)
    x13 = (x12 - 0.97492791218182362) + 1.2323837650624249e-17
    # hi + lo = 0.049515566048790436882 (the rounding of hi added back)
    x14 = (x13**2 + 0.049515566048790434) + 2.9424295226275172e-18
    x15 = _rt.hypot(x13, 0.22252093395631439)
    x16 = 0.21694186955877906 * x1
    # hi + lo = 0.43388373911755812048 (the rounding of hi added back)
    x17 = (x7 + 0.43388373911755812) + 7.4071890789466767e-20
    # hi + lo = 0.81174490092936676526 (the rounding of hi added back)
    x18 = (x17**2 + 0.8117449009293668) - 3.1930651628553347e-17
    x19 = _rt.hypot(x17, 0.90096886790241915)
    # hi + lo = 0.97492791218182360702 (the rounding of hi added back)
    x20 = (x12 + 0.97492791218182362) - 1.2323837650624249e-17
    # hi + lo = 0.049515566048790436882 (the rounding of hi added back)
    x21 = (x20**2 + 0.049515566048790434) + 2.9424295226275172e-18
    x22 = _rt.hypot(x20, 0.22252093395631439)
    x23 = 0.62348980185873348 * x1
    # hi + lo = -0.78183148246802980871 (the rounding of hi added back)
    x24 = (x23 - 0.7818314824680298) - 5.0743203625828678e-18
    # hi + lo = 0.38873953302184279786 (the rounding of hi added back)
    x25 = (x24**2 + 0.38873953302184278) + 2.2049328202018601e-17
    x26 = _rt.hypot(x24, 0.62348980185873348)
    x27 = 0.48746395609091181 * x1
    # hi + lo = 0.78183148246802980871 (the rounding of hi added back)
    x28 = (x23 + 0.7818314824680298) + 5.0743203625828678e-18
    # hi + lo = 0.38873953302184279786 (the rounding of hi added back)
    x29 = (x28**2 + 0.38873953302184278) + 2.2049328202018601e-17
    x30 = _rt.hypot(x28, 0.62348980185873348)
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
    return x2 * x32


def _perimeter_d2_eps_theta__n8(eps, theta, ell, phi):
    # perimeter_d2_eps_theta, fixed: n = 8; 106 operations, 43 intermediates
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = -x1 * x3 + x2
    x8 = _rt.hypot(x7, x1)
    x9 = 0.70710678118654757 * x2
    x10 = 0.70710678118654757 * x1
    x11 = x10 + x9
    x12 = x11 * x3
    x13 = x10 + x12 - x9
    x14 = _rt.hypot(x11, x13)
    x15 = -x10 + x9
    x16 = -x15
    x17 = x11 - x16 * x3
    x18 = _rt.hypot(x15, x17)
    x19 = 0.45508986056222733 * ell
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
    return x19 * x45


def _perimeter_d2_eps_theta__n8_phidefault(eps, theta, ell):
    # perimeter_d2_eps_theta, fixed: n = 8, phi = default; 52 operations, 18 intermediates
    x1 = np.tan(theta)
    x2 = 0.45508986056222733 * ell
    x5 = x1**2
    x6 = x5 + 1
    x7 = 0.70710678118654757 * x1
    # hi + lo = -0.70710678118654752440 (the rounding of hi added back)
    x8 = (x7 - 0.70710678118654757) + 4.8336466567264567e-17
    x9 = x8**2 + 1 / 2
    x10 = _rt.hypot(0.70710678118654757, x8)
    x11 = (1 / 4) * x1
    x12 = ((1 / 2) * x10 + x11) / (x10 + 1)
    # hi + lo = 0.70710678118654752440 (the rounding of hi added back)
    x13 = (x7 + 0.70710678118654757) - 4.8336466567264567e-17
    x14 = x13**2 + 1 / 2
    x15 = _rt.hypot(0.70710678118654757, x13)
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
    return x2 * x20


def perimeter_d2_theta(
    eps: ArrayLike,
    theta: ArrayLike,
    ell: ArrayLike = 1.0,
    *,
    n: int = 6,
    phi: ArrayLike | None = None,
) -> float | np.ndarray:
    r"""Second tilt derivative of the perimeter, in sqrt(A0).

    .. math::

        \partial_{\theta}^{2} p = \frac{2 \ell \left(\epsilon + 1\right)
        \left(\left(\tan^{2}{\left(\theta \right)} + 1\right)^{2} \sum_{\alpha=0}^{n - 1}
        \frac{\sin^{4}{\left(\frac{2 \pi \alpha}{n} + \varphi
        \right)}}{\left(\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}
        \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi
        \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi
        \right)}\right)^{\frac{3}{2}}} + 2 \left(\tan^{2}{\left(\theta \right)} + 1\right)
        \tan^{2}{\left(\theta \right)} \sum_{\alpha=0}^{n - 1}
        \frac{\left(\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}
        \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi
        \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}} -
        \sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \cos{\left(\frac{2 \pi
        \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} - 2 \cos^{2}{\left(\frac{2
        \pi \alpha}{n} + \varphi \right)} + 1\right) \sin^{2}{\left(\frac{2 \pi \alpha}{n} +
        \varphi \right)}}{\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}
        \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi
        \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}}
        \left(\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}
        \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi
        \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}} +
        1\right)}\right) \sqrt{\tan{\left(\frac{\pi}{n} \right)}}}{\sqrt{n}}

    Parameters
    ----------
    eps : float or array_like
        imposed isotropic strain (dilation > 0, compression < 0).
        Domain: (-1, inf).
    theta : float or array_like
        self-shear (tilt) angle of the cell, t = tan(theta).
        Domain: (-pi/2 = -1.5707963267948966, pi/2 = 1.5707963267948966).
    ell : float or array_like, default 1.0
        rescaled cell size: the undeformed cell has area ell**2 (units of A0).
        Domain: (0, inf).
    n : int, default 6
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8]; other values use the general form.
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
    d^2p/d theta^2.

    Edge terms s^4/g^3 (radicands grouped: no difference of u^2/(1+u^2)^(3/2) and
    1/sqrt(1+u^2)) plus 2 tan^2(theta) sec^2 times the first-derivative sum: every term non-
    negative. Ill-conditioned by nature only as |theta| -> pi/2, through tan. phi is the
    polygon's orientation relative to the shear axis: edge alpha points along 2 pi alpha/n +
    phi. The default phi = pi/2 (one edge perpendicular to the shear axis) is the main
    text's hexagon; appendix C's edges have phi = 0. For theta != 0 the two differ: the
    perimeter is invariant under rotating the whole configuration, not under rotating the
    polygon relative to the shear axis.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:perimeter_d2_theta``
    - n = 3: ``eq:vm:perimeter_d2_theta:n3``
    - n = 3, phi omitted: ``eq:vm:perimeter_d2_theta:n3_phidefault``
    - n = 4: ``eq:vm:perimeter_d2_theta:n4``
    - n = 4, phi omitted: ``eq:vm:perimeter_d2_theta:n4_phidefault``
    - n = 5: ``eq:vm:perimeter_d2_theta:n5``
    - n = 5, phi omitted: ``eq:vm:perimeter_d2_theta:n5_phidefault``
    - n = 6: ``eq:vm:perimeter_d2_theta:n6``
    - n = 6, phi omitted: ``eq:vm:perimeter_d2_theta:n6_phidefault``
    - n = 7: ``eq:vm:perimeter_d2_theta:n7``
    - n = 7, phi omitted: ``eq:vm:perimeter_d2_theta:n7_phidefault``
    - n = 8: ``eq:vm:perimeter_d2_theta:n8``
    - n = 8, phi omitted: ``eq:vm:perimeter_d2_theta:n8_phidefault``

    Paper: section IV (alpha = r (p - s0) d^2p/d theta^2 at theta = 0).
    Derived in: derive.physics.geometry.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    theta = _THETA.convert(theta)
    ell = _ELL.convert(ell)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 3 and phi is None:
        return _rt.evaluate(
            _perimeter_d2_theta__n3_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if n == 4 and phi is None:
        return _rt.evaluate(
            _perimeter_d2_theta__n4_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if n == 5 and phi is None:
        return _rt.evaluate(
            _perimeter_d2_theta__n5_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if n == 6 and phi is None:
        return _rt.evaluate(
            _perimeter_d2_theta__n6_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if n == 7 and phi is None:
        return _rt.evaluate(
            _perimeter_d2_theta__n7_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if n == 8 and phi is None:
        return _rt.evaluate(
            _perimeter_d2_theta__n8_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 3:
        return _rt.evaluate(
            _perimeter_d2_theta__n3, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    if n == 4:
        return _rt.evaluate(
            _perimeter_d2_theta__n4, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    if n == 5:
        return _rt.evaluate(
            _perimeter_d2_theta__n5, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    if n == 6:
        return _rt.evaluate(
            _perimeter_d2_theta__n6, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    if n == 7:
        return _rt.evaluate(
            _perimeter_d2_theta__n7, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    if n == 8:
        return _rt.evaluate(
            _perimeter_d2_theta__n8, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    return _rt.evaluate(
        _perimeter_d2_theta__general, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI), extra=(n,)
    )


def _perimeter_d2_theta__general(eps, theta, ell, phi, n):
    # perimeter_d2_theta, fixed: none (general form); 284 operations, 7 intermediates
    def _term0(alpha):
        y0 = np.sin(phi)
        y1 = 6.2831853071795862 * alpha / n
        y2 = np.cos(y1)
        y3 = np.cos(phi)
        y4 = np.sin(y1)
        y5 = y0 * y2 + y3 * y4
        return y5**4 / (
            np.sqrt(y5**2 + (-y0 * y4 + y2 * y3 + y5 * np.tan(theta)) ** 2)
            * (y5**2 + (-y0 * y4 + y2 * y3 + y5 * np.tan(theta)) ** 2)
        )

    edge_sum0 = _rt.edge_sum(_term0, 0, n - 1)

    def _term1(alpha):
        y0 = np.sin(phi)
        y1 = 6.2831853071795862 * alpha / n
        y2 = np.cos(y1)
        y3 = np.cos(phi)
        y4 = np.sin(y1)
        y5 = y0 * y2 + y3 * y4
        y6 = y5**2
        y7 = y0 * y4
        y8 = y5 * np.tan(theta)
        y9 = y2 * y3 - y7 + y8
        y10 = _rt.hypot(y5, y9)
        y11 = y2 * y3 - y7
        return y6 * (y10 - 2 * y11**2 - y11 * y8 + 1) / ((y10 + 1) * np.sqrt(y6 + y9**2))

    edge_sum1 = _rt.edge_sum(_term1, 0, n - 1)
    x0 = eps + 1
    x1 = ell * np.sqrt(np.tan(3.1415926535897931 / n)) / np.sqrt(n)
    x2 = 2 * x1
    x4 = np.tan(theta)
    x5 = x4**2
    x6 = x5 + 1
    x7 = 2 * edge_sum1 * x6
    return x0 * x2 * (edge_sum0 * x6**2 + x5 * x7)


def _perimeter_d2_theta__n3(eps, theta, ell, phi):
    # perimeter_d2_theta, fixed: n = 3; 94 operations, 34 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.8660254037844386 * x1
    x8 = (1 / 2) * x2
    x9 = x7 + x8
    x10 = 0.8660254037844386 * x2
    x11 = (1 / 2) * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = -x7 + x8
    x16 = -x15
    x17 = x16 * x3
    x18 = x10 + x11
    x19 = -x17 + x18
    x20 = _rt.hypot(x15, x19)
    x21 = 1.5196713713031851 * ell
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
    return x23 * (
        2 * x24 * x34
        + x25**2
        * (
            x16**4 / (np.sqrt(x30) * (x30))
            + x2**4 / (np.sqrt(x27) * (x27))
            + x9**4 / (np.sqrt(x32) * (x32))
        )
    )


def _perimeter_d2_theta__n3_phidefault(eps, theta, ell):
    # perimeter_d2_theta, fixed: n = 3, phi = default; 63 operations, 15 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = 1.5196713713031851 * ell
    x4 = x0 * x2
    x5 = x1**2
    x6 = x5 + 1
    x7 = (1 / 2) * x1
    # hi + lo = -0.86602540378443864676 (the rounding of hi added back)
    x8 = (x7 - 0.8660254037844386) - 5.0175421109034514e-17
    x9 = x8**2 + 1 / 4
    x10 = _rt.hypot(1 / 2, x8)
    x11 = 0.10825317547305482 * x1
    # hi + lo = 0.86602540378443864676 (the rounding of hi added back)
    x12 = (x7 + 0.8660254037844386) + 5.0175421109034514e-17
    x13 = x12**2 + 1 / 4
    x14 = _rt.hypot(1 / 2, x12)
    x15 = x6 * (
        ((1 / 4) * x10 + x11 - 1 / 8) / (np.sqrt(x9) * (x10 + 1))
        + 1 / np.sqrt(x6)
        + (-x11 + (1 / 4) * x14 - 1 / 8) / (np.sqrt(x13) * (x14 + 1))
    )
    return x4 * (
        2 * x15 * x5
        + x6**2
        * ((1 / 16) / (np.sqrt(x9) * (x9)) + x6 ** (-3 / 2) + (1 / 16) / (np.sqrt(x13) * (x13)))
    )


def _perimeter_d2_theta__n4(eps, theta, ell, phi):
    # perimeter_d2_theta, fixed: n = 4; 76 operations, 25 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = -x1 * x3 + x2
    x8 = _rt.hypot(x7, x1)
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
    x25 = x2**4
    x26 = x1**4
    return x10 * (
        2 * x11 * x23
        + x12**2
        * (
            x26 / (np.sqrt(x22) * (x22))
            + x25 / (np.sqrt(x21) * (x21))
            + x26 / (np.sqrt(x18) * (x18))
            + x25 / (np.sqrt(x14) * (x14))
        )
    )


def _perimeter_d2_theta__n4_phidefault(eps, theta, ell):
    # perimeter_d2_theta, fixed: n = 4, phi = default; 10 operations, 5 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = _rt.hypot(1, x1)
    x3 = 2 * x2
    x5 = ell * x0
    return x5 * (4 * x1**2 * x2 + x3)


def _perimeter_d2_theta__n5(eps, theta, ell, phi):
    # perimeter_d2_theta, fixed: n = 5; 152 operations, 54 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.30901699437494745 * x2
    x8 = 0.95105651629515353 * x1
    x9 = x7 + x8
    x10 = 0.95105651629515353 * x2
    x11 = 0.30901699437494745 * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = 0.80901699437494745 * x2
    x16 = 0.58778525229247314 * x1
    x17 = x15 + x16
    x18 = 0.58778525229247314 * x2
    x19 = 0.80901699437494745 * x1
    x20 = x17 * x3
    x21 = -x18 + x19 + x20
    x22 = _rt.hypot(x17, x21)
    x23 = x7 - x8
    x24 = -x23
    x25 = x24 * x3
    x26 = x10 + x11
    x27 = -x25 + x26
    x28 = _rt.hypot(x23, x27)
    x29 = x15 - x16
    x30 = -x29
    x31 = x3 * x30
    x32 = x18 + x19
    x33 = -x31 + x32
    x34 = _rt.hypot(x29, x33)
    x35 = 0.76238705550677388 * ell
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
    return x37 * (
        2 * x38 * x54
        + x39**2
        * (
            x17**4 / (np.sqrt(x49) * (x49))
            + x2**4 / (np.sqrt(x41) * (x41))
            + x24**4 / (np.sqrt(x53) * (x53))
            + x30**4 / (np.sqrt(x47) * (x47))
            + x9**4 / (np.sqrt(x43) * (x43))
        )
    )


def _perimeter_d2_theta__n5_phidefault(eps, theta, ell):
    # perimeter_d2_theta, fixed: n = 5, phi = default; 95 operations, 23 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = 0.76238705550677388 * ell
    x4 = x0 * x2
    x5 = x1**2
    x6 = x5 + 1
    x7 = 0.80901699437494745 * x1
    # hi + lo = -0.58778525229247312917 (the rounding of hi added back)
    x8 = (x7 - 0.58778525229247314) + 7.9347508381900201e-18
    # hi + lo = 0.65450849718747371205 (the rounding of hi added back)
    x9 = (x8**2 + 0.65450849718747373) - 1.3580288009206265e-17
    x10 = _rt.hypot(0.80901699437494745, x8)
    x11 = 0.47552825814757677 * x1
    # hi + lo = 0.58778525229247312917 (the rounding of hi added back)
    x12 = (x7 + 0.58778525229247314) - 7.9347508381900201e-18
    # hi + lo = 0.65450849718747371205 (the rounding of hi added back)
    x13 = (x12**2 + 0.65450849718747373) - 1.3580288009206265e-17
    x14 = _rt.hypot(0.80901699437494745, x12)
    x15 = 0.30901699437494745 * x1
    # hi + lo = -0.95105651629515357212 (the rounding of hi added back)
    x16 = (x15 - 0.95105651629515353) - 4.0934500900087295e-17
    # hi + lo = 0.095491502812526287949 (the rounding of hi added back)
    x17 = (x16**2 + 0.095491502812526288) - 2.9749979860819206e-19
    x18 = _rt.hypot(0.30901699437494745, x16)
    x19 = 0.29389262614623657 * x1
    # hi + lo = 0.95105651629515357212 (the rounding of hi added back)
    x20 = (x15 + 0.95105651629515353) + 4.0934500900087295e-17
    # hi + lo = 0.095491502812526287949 (the rounding of hi added back)
    x21 = (x20**2 + 0.095491502812526288) - 2.9749979860819206e-19
    x22 = _rt.hypot(0.30901699437494745, x20)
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
    return x4 * (
        2 * x23 * x5
        + x6**2
        * (
            0.42838137289060529 / (np.sqrt(x9) * (x9))
            + x6 ** (-3 / 2)
            + 0.0091186271093947162 / (np.sqrt(x21) * (x21))
            + 0.0091186271093947162 / (np.sqrt(x17) * (x17))
            + 0.42838137289060529 / (np.sqrt(x13) * (x13))
        )
    )


def _perimeter_d2_theta__n6(eps, theta, ell, phi):
    # perimeter_d2_theta, fixed: n = 6; 124 operations, 43 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.8660254037844386 * x1
    x8 = (1 / 2) * x2
    x9 = x7 + x8
    x10 = 0.8660254037844386 * x2
    x11 = (1 / 2) * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = -x7 + x8
    x16 = -x15
    x17 = x16 * x3
    x18 = x10 + x11
    x19 = -x17 + x18
    x20 = _rt.hypot(x15, x19)
    x21 = 0.62040323940139974 * ell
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
    x42 = x2**4
    x43 = x16**4
    x44 = x9**4
    return x23 * (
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
    )


def _perimeter_d2_theta__n6_phidefault(eps, theta, ell):
    # perimeter_d2_theta, fixed: n = 6, phi = default; 87 operations, 19 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = 0.62040323940139974 * ell
    x4 = x0 * x2
    x5 = x1**2
    x6 = x5 + 1
    x7 = (1 / 2) * x1
    # hi + lo = -0.86602540378443864676 (the rounding of hi added back)
    x8 = (x7 - 0.8660254037844386) - 5.0175421109034514e-17
    x9 = x8**2 + 1 / 4
    x10 = _rt.hypot(1 / 2, x8)
    x11 = 0.10825317547305482 * x1
    x12 = ((1 / 4) * x10 + x11 - 1 / 8) / (x10 + 1)
    # hi + lo = 0.86602540378443864676 (the rounding of hi added back)
    x13 = (x7 + 0.8660254037844386) + 5.0175421109034514e-17
    x14 = x13**2 + 1 / 4
    x15 = _rt.hypot(1 / 2, x13)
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
    return x4 * (
        2 * x19 * x5
        + x6**2
        * (
            (1 / 16) / (np.sqrt(x9) * (x9))
            + 2 / (np.sqrt(x6) * (x6))
            + (1 / 16) / (np.sqrt(x18) * (x18))
            + (1 / 16) / (np.sqrt(x17) * (x17))
            + (1 / 16) / (np.sqrt(x14) * (x14))
        )
    )


def _perimeter_d2_theta__n7(eps, theta, ell, phi):
    # perimeter_d2_theta, fixed: n = 7; 209 operations, 74 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.22252093395631439 * x2
    x8 = 0.97492791218182362 * x1
    x9 = x7 + x8
    x10 = 0.97492791218182362 * x2
    x11 = 0.22252093395631439 * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = 0.62348980185873348 * x2
    x16 = 0.7818314824680298 * x1
    x17 = x15 + x16
    x18 = 0.7818314824680298 * x2
    x19 = 0.62348980185873348 * x1
    x20 = x17 * x3
    x21 = -x18 + x19 + x20
    x22 = _rt.hypot(x17, x21)
    x23 = 0.90096886790241915 * x2
    x24 = 0.43388373911755812 * x1
    x25 = x23 + x24
    x26 = 0.43388373911755812 * x2
    x27 = 0.90096886790241915 * x1
    x28 = x25 * x3
    x29 = -x26 + x27 + x28
    x30 = _rt.hypot(x25, x29)
    x31 = x7 - x8
    x32 = -x31
    x33 = x3 * x32
    x34 = x10 + x11
    x35 = -x33 + x34
    x36 = _rt.hypot(x31, x35)
    x37 = x15 - x16
    x38 = -x37
    x39 = x3 * x38
    x40 = x18 + x19
    x41 = -x39 + x40
    x42 = _rt.hypot(x37, x41)
    x43 = x23 - x24
    x44 = -x43
    x45 = x3 * x44
    x46 = x26 + x27
    x47 = -x45 + x46
    x48 = _rt.hypot(x43, x47)
    x49 = 0.52458125820643353 * ell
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
    return x51 * (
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
    )


def _perimeter_d2_theta__n7_phidefault(eps, theta, ell):
    # perimeter_d2_theta, fixed: n = 7, phi = default; 133 operations, 31 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = 0.52458125820643353 * ell
    x4 = x0 * x2
    x5 = x1**2
    x6 = x5 + 1
    x7 = 0.90096886790241915 * x1
    # hi + lo = -0.43388373911755812048 (the rounding of hi added back)
    x8 = (x7 - 0.43388373911755812) - 7.4071890789466767e-20
    # hi + lo = 0.81174490092936676526 (the rounding of hi added back)
    x9 = (x8**2 + 0.8117449009293668) - 3.1930651628553347e-17
    x10 = _rt.hypot(x8, 0.90096886790241915)
    x11 = 0.3909157412340149 * x1
    x12 = 0.22252093395631439 * x1
    # hi + lo = -0.97492791218182360702 (the rounding of hi added back)
    x13 = (x12 - 0.97492791218182362) + 1.2323837650624249e-17
    # hi + lo = 0.049515566048790436882 (the rounding of hi added back)
    x14 = (x13**2 + 0.049515566048790434) + 2.9424295226275172e-18
    x15 = _rt.hypot(x13, 0.22252093395631439)
    x16 = 0.21694186955877906 * x1
    # hi + lo = 0.43388373911755812048 (the rounding of hi added back)
    x17 = (x7 + 0.43388373911755812) + 7.4071890789466767e-20
    # hi + lo = 0.81174490092936676526 (the rounding of hi added back)
    x18 = (x17**2 + 0.8117449009293668) - 3.1930651628553347e-17
    x19 = _rt.hypot(x17, 0.90096886790241915)
    # hi + lo = 0.97492791218182360702 (the rounding of hi added back)
    x20 = (x12 + 0.97492791218182362) - 1.2323837650624249e-17
    # hi + lo = 0.049515566048790436882 (the rounding of hi added back)
    x21 = (x20**2 + 0.049515566048790434) + 2.9424295226275172e-18
    x22 = _rt.hypot(x20, 0.22252093395631439)
    x23 = 0.62348980185873348 * x1
    # hi + lo = -0.78183148246802980871 (the rounding of hi added back)
    x24 = (x23 - 0.7818314824680298) - 5.0743203625828678e-18
    # hi + lo = 0.38873953302184279786 (the rounding of hi added back)
    x25 = (x24**2 + 0.38873953302184278) + 2.2049328202018601e-17
    x26 = _rt.hypot(x24, 0.62348980185873348)
    x27 = 0.48746395609091181 * x1
    # hi + lo = 0.78183148246802980871 (the rounding of hi added back)
    x28 = (x23 + 0.7818314824680298) + 5.0743203625828678e-18
    # hi + lo = 0.38873953302184279786 (the rounding of hi added back)
    x29 = (x28**2 + 0.38873953302184278) + 2.2049328202018601e-17
    x30 = _rt.hypot(x28, 0.62348980185873348)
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
    return x4 * (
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
    )


def _perimeter_d2_theta__n8(eps, theta, ell, phi):
    # perimeter_d2_theta, fixed: n = 8; 147 operations, 48 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = -x1 * x3 + x2
    x8 = _rt.hypot(x7, x1)
    x9 = 0.70710678118654757 * x2
    x10 = 0.70710678118654757 * x1
    x11 = x10 + x9
    x12 = x11 * x3
    x13 = x10 + x12 - x9
    x14 = _rt.hypot(x11, x13)
    x15 = -x10 + x9
    x16 = -x15
    x17 = x11 - x16 * x3
    x18 = _rt.hypot(x15, x17)
    x19 = 0.45508986056222733 * ell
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
    x46 = x2**4
    x47 = x1**4
    x48 = x16**4
    x49 = x11**4
    return x21 * (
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
    )


def _perimeter_d2_theta__n8_phidefault(eps, theta, ell):
    # perimeter_d2_theta, fixed: n = 8, phi = default; 81 operations, 19 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = 0.45508986056222733 * ell
    x4 = x0 * x2
    x5 = x1**2
    x6 = x5 + 1
    x7 = 0.70710678118654757 * x1
    # hi + lo = -0.70710678118654752440 (the rounding of hi added back)
    x8 = (x7 - 0.70710678118654757) + 4.8336466567264567e-17
    x9 = x8**2 + 1 / 2
    x10 = _rt.hypot(0.70710678118654757, x8)
    x11 = (1 / 4) * x1
    x12 = ((1 / 2) * x10 + x11) / (x10 + 1)
    # hi + lo = 0.70710678118654752440 (the rounding of hi added back)
    x13 = (x7 + 0.70710678118654757) - 4.8336466567264567e-17
    x14 = x13**2 + 1 / 2
    x15 = _rt.hypot(0.70710678118654757, x13)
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
    return x4 * (
        2 * x19 * x5
        + x6**2
        * (
            (1 / 4) / (np.sqrt(x9) * (x9))
            + 2 / (np.sqrt(x6) * (x6))
            + (1 / 4) / (np.sqrt(x18) * (x18))
            + (1 / 4) / (np.sqrt(x17) * (x17))
            + (1 / 4) / (np.sqrt(x14) * (x14))
        )
    )


def perimeter_d_eps(
    eps: ArrayLike,
    theta: ArrayLike,
    ell: ArrayLike = 1.0,
    *,
    n: int = 6,
    phi: ArrayLike | None = None,
) -> float | np.ndarray:
    r"""Strain derivative of the perimeter, in sqrt(A0).

    .. math::

        \partial_{\epsilon} p = \frac{2 \ell \sqrt{\tan{\left(\frac{\pi}{n} \right)}}
        \sum_{\alpha=0}^{n - 1} \sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi
        \right)} \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi
        \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi
        \right)}}}{\sqrt{n}}

    Parameters
    ----------
    eps : float or array_like
        imposed isotropic strain (dilation > 0, compression < 0).
        Domain: (-1, inf).
    theta : float or array_like
        self-shear (tilt) angle of the cell, t = tan(theta).
        Domain: (-pi/2 = -1.5707963267948966, pi/2 = 1.5707963267948966).
    ell : float or array_like, default 1.0
        rescaled cell size: the undeformed cell has area ell**2 (units of A0).
        Domain: (0, inf).
    n : int, default 6
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8]; other values use the general form.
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
    dp/d eps = p/(1 + eps).

    Exact; d^2p/d eps^2 vanishes identically and is not emitted. phi is the polygon's
    orientation relative to the shear axis: edge alpha points along 2 pi alpha/n + phi. The
    default phi = pi/2 (one edge perpendicular to the shear axis) is the main text's
    hexagon; appendix C's edges have phi = 0. For theta != 0 the two differ: the perimeter
    is invariant under rotating the whole configuration, not under rotating the polygon
    relative to the shear axis.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:perimeter_d_eps``
    - n = 3: ``eq:vm:perimeter_d_eps:n3``
    - n = 3, phi omitted: ``eq:vm:perimeter_d_eps:n3_phidefault``
    - n = 4: ``eq:vm:perimeter_d_eps:n4``
    - n = 4, phi omitted: ``eq:vm:perimeter_d_eps:n4_phidefault``
    - n = 5: ``eq:vm:perimeter_d_eps:n5``
    - n = 5, phi omitted: ``eq:vm:perimeter_d_eps:n5_phidefault``
    - n = 6: ``eq:vm:perimeter_d_eps:n6``
    - n = 6, phi omitted: ``eq:vm:perimeter_d_eps:n6_phidefault``
    - n = 7: ``eq:vm:perimeter_d_eps:n7``
    - n = 7, phi omitted: ``eq:vm:perimeter_d_eps:n7_phidefault``
    - n = 8: ``eq:vm:perimeter_d_eps:n8``
    - n = 8, phi omitted: ``eq:vm:perimeter_d_eps:n8_phidefault``

    Paper: section III, the bulk modulus (p is linear in 1 + eps, so d^2p/d eps^2 = 0).
    Derived in: derive.physics.geometry.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    theta = _THETA.convert(theta)
    ell = _ELL.convert(ell)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 3 and phi is None:
        return _rt.evaluate(
            _perimeter_d_eps__n3_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if n == 4 and phi is None:
        return _rt.evaluate(
            _perimeter_d_eps__n4_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if n == 5 and phi is None:
        return _rt.evaluate(
            _perimeter_d_eps__n5_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if n == 6 and phi is None:
        return _rt.evaluate(
            _perimeter_d_eps__n6_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if n == 7 and phi is None:
        return _rt.evaluate(
            _perimeter_d_eps__n7_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if n == 8 and phi is None:
        return _rt.evaluate(
            _perimeter_d_eps__n8_phidefault, (eps, theta, ell), (_EPS, _THETA, _ELL)
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 3:
        return _rt.evaluate(
            _perimeter_d_eps__n3, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    if n == 4:
        return _rt.evaluate(
            _perimeter_d_eps__n4, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    if n == 5:
        return _rt.evaluate(
            _perimeter_d_eps__n5, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    if n == 6:
        return _rt.evaluate(
            _perimeter_d_eps__n6, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    if n == 7:
        return _rt.evaluate(
            _perimeter_d_eps__n7, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    if n == 8:
        return _rt.evaluate(
            _perimeter_d_eps__n8, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI)
        )
    return _rt.evaluate(
        _perimeter_d_eps__general, (eps, theta, ell, phi), (_EPS, _THETA, _ELL, _PHI), extra=(n,)
    )


def _perimeter_d_eps__general(eps, theta, ell, phi, n):
    # perimeter_d_eps, fixed: none (general form); 273 operations, 3 intermediates
    def _term2(alpha):
        y0 = np.sin(phi)
        y1 = 6.2831853071795862 * alpha / n
        y2 = np.cos(y1)
        y3 = np.cos(phi)
        y4 = np.sin(y1)
        y5 = y0 * y2 + y3 * y4
        return _rt.hypot(y5, -y0 * y4 + y2 * y3 + y5 * np.tan(theta))

    edge_sum2 = _rt.edge_sum(_term2, 0, n - 1)
    x1 = ell * np.sqrt(np.tan(3.1415926535897931 / n)) / np.sqrt(n)
    x2 = 2 * x1
    x3 = edge_sum2 * x2
    return x3


def _perimeter_d_eps__n3(eps, theta, ell, phi):
    # perimeter_d_eps, fixed: n = 3; 25 operations, 22 intermediates
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.8660254037844386 * x1
    x8 = (1 / 2) * x2
    x9 = x7 + x8
    x10 = 0.8660254037844386 * x2
    x11 = (1 / 2) * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = -x7 + x8
    x16 = -x15
    x17 = x16 * x3
    x18 = x10 + x11
    x19 = -x17 + x18
    x20 = _rt.hypot(x15, x19)
    x21 = 1.5196713713031851 * ell
    x22 = x21 * (x14 + x20 + x6)
    return x22


def _perimeter_d_eps__n3_phidefault(eps, theta, ell):
    # perimeter_d_eps, fixed: n = 3, phi = default; 12 operations, 3 intermediates
    x1 = np.tan(theta)
    x2 = 1.5196713713031851 * ell
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    x3 = x2 * (
        _rt.hypot(1, x1)
        + (1 / 2) * _rt.hypot(1, (x1 - 1.7320508075688772) - 1.0035084221806903e-16)
        + (1 / 2) * _rt.hypot(1, (x1 + 1.7320508075688772) + 1.0035084221806903e-16)
    )
    return x3


def _perimeter_d_eps__n4(eps, theta, ell, phi):
    # perimeter_d_eps, fixed: n = 4; 13 operations, 9 intermediates
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = -x1 * x3 + x2
    x8 = _rt.hypot(x7, x1)
    x9 = ell * (2 * x6 + 2 * x8)
    return x9


def _perimeter_d_eps__n4_phidefault(eps, theta, ell):
    # perimeter_d_eps, fixed: n = 4, phi = default; 5 operations, 4 intermediates
    x1 = np.tan(theta)
    x2 = _rt.hypot(1, x1)
    x3 = 2 * x2
    x4 = ell * (x3 + 2)
    return x4


def _perimeter_d_eps__n5(eps, theta, ell, phi):
    # perimeter_d_eps, fixed: n = 5; 42 operations, 36 intermediates
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.30901699437494745 * x2
    x8 = 0.95105651629515353 * x1
    x9 = x7 + x8
    x10 = 0.95105651629515353 * x2
    x11 = 0.30901699437494745 * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = 0.80901699437494745 * x2
    x16 = 0.58778525229247314 * x1
    x17 = x15 + x16
    x18 = 0.58778525229247314 * x2
    x19 = 0.80901699437494745 * x1
    x20 = x17 * x3
    x21 = -x18 + x19 + x20
    x22 = _rt.hypot(x17, x21)
    x23 = x7 - x8
    x24 = -x23
    x25 = x24 * x3
    x26 = x10 + x11
    x27 = -x25 + x26
    x28 = _rt.hypot(x23, x27)
    x29 = x15 - x16
    x30 = -x29
    x31 = x3 * x30
    x32 = x18 + x19
    x33 = -x31 + x32
    x34 = _rt.hypot(x29, x33)
    x35 = 0.76238705550677388 * ell
    x36 = x35 * (x14 + x22 + x28 + x34 + x6)
    return x36


def _perimeter_d_eps__n5_phidefault(eps, theta, ell):
    # perimeter_d_eps, fixed: n = 5, phi = default; 20 operations, 3 intermediates
    x1 = np.tan(theta)
    x2 = 0.76238705550677388 * ell
    # hi + lo = -3.0776835371752534026 (the rounding of hi added back)
    # hi + lo = -0.72654252800536088590 (the rounding of hi added back)
    # hi + lo = 0.72654252800536088590 (the rounding of hi added back)
    # hi + lo = 3.0776835371752534026 (the rounding of hi added back)
    x3 = x2 * (
        _rt.hypot(1, x1)
        + 0.30901699437494745 * _rt.hypot(1, (x1 - 3.0776835371752536) + 1.5604510480123677e-16)
        + 0.80901699437494745 * _rt.hypot(1, (x1 - 0.7265425280053609) + 1.3283798985961028e-17)
        + 0.80901699437494745 * _rt.hypot(1, (x1 + 0.7265425280053609) - 1.3283798985961028e-17)
        + 0.30901699437494745 * _rt.hypot(1, (x1 + 3.0776835371752536) - 1.5604510480123677e-16)
    )
    return x3


def _perimeter_d_eps__n6(eps, theta, ell, phi):
    # perimeter_d_eps, fixed: n = 6; 28 operations, 22 intermediates
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.8660254037844386 * x1
    x8 = (1 / 2) * x2
    x9 = x7 + x8
    x10 = 0.8660254037844386 * x2
    x11 = (1 / 2) * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = -x7 + x8
    x16 = -x15
    x17 = x16 * x3
    x18 = x10 + x11
    x19 = -x17 + x18
    x20 = _rt.hypot(x15, x19)
    x21 = 0.62040323940139974 * ell
    x22 = x21 * (2 * x14 + 2 * x20 + 2 * x6)
    return x22


def _perimeter_d_eps__n6_phidefault(eps, theta, ell):
    # perimeter_d_eps, fixed: n = 6, phi = default; 11 operations, 3 intermediates
    x1 = np.tan(theta)
    x2 = 0.62040323940139974 * ell
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    x3 = x2 * (
        2 * _rt.hypot(1, x1)
        + _rt.hypot(1, (x1 - 1.7320508075688772) - 1.0035084221806903e-16)
        + _rt.hypot(1, (x1 + 1.7320508075688772) + 1.0035084221806903e-16)
    )
    return x3


def _perimeter_d_eps__n7(eps, theta, ell, phi):
    # perimeter_d_eps, fixed: n = 7; 59 operations, 50 intermediates
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.22252093395631439 * x2
    x8 = 0.97492791218182362 * x1
    x9 = x7 + x8
    x10 = 0.97492791218182362 * x2
    x11 = 0.22252093395631439 * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = 0.62348980185873348 * x2
    x16 = 0.7818314824680298 * x1
    x17 = x15 + x16
    x18 = 0.7818314824680298 * x2
    x19 = 0.62348980185873348 * x1
    x20 = x17 * x3
    x21 = -x18 + x19 + x20
    x22 = _rt.hypot(x17, x21)
    x23 = 0.90096886790241915 * x2
    x24 = 0.43388373911755812 * x1
    x25 = x23 + x24
    x26 = 0.43388373911755812 * x2
    x27 = 0.90096886790241915 * x1
    x28 = x25 * x3
    x29 = -x26 + x27 + x28
    x30 = _rt.hypot(x25, x29)
    x31 = x7 - x8
    x32 = -x31
    x33 = x3 * x32
    x34 = x10 + x11
    x35 = -x33 + x34
    x36 = _rt.hypot(x31, x35)
    x37 = x15 - x16
    x38 = -x37
    x39 = x3 * x38
    x40 = x18 + x19
    x41 = -x39 + x40
    x42 = _rt.hypot(x37, x41)
    x43 = x23 - x24
    x44 = -x43
    x45 = x3 * x44
    x46 = x26 + x27
    x47 = -x45 + x46
    x48 = _rt.hypot(x43, x47)
    x49 = 0.52458125820643353 * ell
    x50 = x49 * (x14 + x22 + x30 + x36 + x42 + x48 + x6)
    return x50


def _perimeter_d_eps__n7_phidefault(eps, theta, ell):
    # perimeter_d_eps, fixed: n = 7, phi = default; 28 operations, 3 intermediates
    x1 = np.tan(theta)
    x2 = 0.52458125820643353 * ell
    # hi + lo = -4.3812862675348230724 (the rounding of hi added back)
    # hi + lo = -1.2539603376627038376 (the rounding of hi added back)
    # hi + lo = -0.48157461880752864433 (the rounding of hi added back)
    # hi + lo = 0.48157461880752864433 (the rounding of hi added back)
    # hi + lo = 1.2539603376627038376 (the rounding of hi added back)
    # hi + lo = 4.3812862675348230724 (the rounding of hi added back)
    x3 = x2 * (
        _rt.hypot(1, x1)
        + 0.22252093395631439 * _rt.hypot(1, (x1 - 4.381286267534823) - 9.6671411668011828e-17)
        + 0.62348980185873348 * _rt.hypot(1, (x1 - 1.2539603376627038) - 7.6374130217680354e-17)
        + 0.90096886790241915 * _rt.hypot(1, (x1 - 0.48157461880752866) + 2.0566691423264659e-17)
        + 0.90096886790241915 * _rt.hypot(1, (x1 + 0.48157461880752866) - 2.0566691423264659e-17)
        + 0.62348980185873348 * _rt.hypot(1, (x1 + 1.2539603376627038) + 7.6374130217680354e-17)
        + 0.22252093395631439 * _rt.hypot(1, (x1 + 4.381286267534823) + 9.6671411668011828e-17)
    )
    return x3


def _perimeter_d_eps__n8(eps, theta, ell, phi):
    # perimeter_d_eps, fixed: n = 8; 30 operations, 20 intermediates
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = -x1 * x3 + x2
    x8 = _rt.hypot(x7, x1)
    x9 = 0.70710678118654757 * x2
    x10 = 0.70710678118654757 * x1
    x11 = x10 + x9
    x12 = x11 * x3
    x13 = x10 + x12 - x9
    x14 = _rt.hypot(x11, x13)
    x15 = -x10 + x9
    x16 = -x15
    x17 = x11 - x16 * x3
    x18 = _rt.hypot(x15, x17)
    x19 = 0.45508986056222733 * ell
    x20 = x19 * (2 * x14 + 2 * x18 + 2 * x6 + 2 * x8)
    return x20


def _perimeter_d_eps__n8_phidefault(eps, theta, ell):
    # perimeter_d_eps, fixed: n = 8, phi = default; 14 operations, 3 intermediates
    x1 = np.tan(theta)
    x2 = 0.45508986056222733 * ell
    x3 = x2 * (
        2 * _rt.hypot(1, x1)
        + 1.4142135623730951 * _rt.hypot(1, x1 - 1)
        + 1.4142135623730951 * _rt.hypot(1, x1 + 1)
        + 2
    )
    return x3


def perimeter_with_derivatives(
    eps: ArrayLike,
    theta: ArrayLike,
    ell: ArrayLike = 1.0,
    *,
    n: int = 6,
    phi: ArrayLike | None = None,
) -> tuple[float | np.ndarray, ...]:
    r"""Perimeter and its derivatives in strain and tilt, in one call, in sqrt(A0).

    Parameters
    ----------
    eps : float or array_like
        imposed isotropic strain (dilation > 0, compression < 0).
        Domain: (-1, inf).
    theta : float or array_like
        self-shear (tilt) angle of the cell, t = tan(theta).
        Domain: (-pi/2 = -1.5707963267948966, pi/2 = 1.5707963267948966).
    ell : float or array_like, default 1.0
        rescaled cell size: the undeformed cell has area ell**2 (units of A0).
        Domain: (0, inf).
    n : int, default 6
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8]; other values use the general form.
        A scalar integer (not an array).
    phi : float or array_like, default omitted
        orientation of the polygon: edge alpha points along 2 pi alpha/n + phi.
        Domain: (-inf, inf).
        Omitted: pi/2 (main-text orientation), evaluated in closed form.

    Returns
    -------
    tuple of float or ndarray
        The values of perimeter, perimeter_d_eps, perimeter_d_theta, perimeter_d2_theta,
        perimeter_d2_eps_theta, in that order, from one evaluation.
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
    p, dp/d eps, dp/d theta, d^2p/d theta^2 and d^2p/d eps d theta (shared subexpressions),
    as a tuple.

    The same forms as perimeter, perimeter_d_eps, perimeter_d_theta, perimeter_d2_theta and
    perimeter_d2_eps_theta, evaluated together. phi is the polygon's orientation relative to
    the shear axis: edge alpha points along 2 pi alpha/n + phi. The default phi = pi/2 (one
    edge perpendicular to the shear axis) is the main text's hexagon; appendix C's edges
    have phi = 0. For theta != 0 the two differ: the perimeter is invariant under rotating
    the whole configuration, not under rotating the polygon relative to the shear axis.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:perimeter_with_derivatives``
    - n = 3: ``eq:vm:perimeter_with_derivatives:n3``
    - n = 3, phi omitted: ``eq:vm:perimeter_with_derivatives:n3_phidefault``
    - n = 4: ``eq:vm:perimeter_with_derivatives:n4``
    - n = 4, phi omitted: ``eq:vm:perimeter_with_derivatives:n4_phidefault``
    - n = 5: ``eq:vm:perimeter_with_derivatives:n5``
    - n = 5, phi omitted: ``eq:vm:perimeter_with_derivatives:n5_phidefault``
    - n = 6: ``eq:vm:perimeter_with_derivatives:n6``
    - n = 6, phi omitted: ``eq:vm:perimeter_with_derivatives:n6_phidefault``
    - n = 7: ``eq:vm:perimeter_with_derivatives:n7``
    - n = 7, phi omitted: ``eq:vm:perimeter_with_derivatives:n7_phidefault``
    - n = 8: ``eq:vm:perimeter_with_derivatives:n8``
    - n = 8, phi omitted: ``eq:vm:perimeter_with_derivatives:n8_phidefault``

    Paper: sections III-IV.
    Derived in: derive.physics.geometry.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    theta = _THETA.convert(theta)
    ell = _ELL.convert(ell)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 3 and phi is None:
        return _rt.evaluate(
            _perimeter_with_derivatives__n3_phidefault,
            (eps, theta, ell),
            (_EPS, _THETA, _ELL),
            outputs=5,
        )
    if n == 4 and phi is None:
        return _rt.evaluate(
            _perimeter_with_derivatives__n4_phidefault,
            (eps, theta, ell),
            (_EPS, _THETA, _ELL),
            outputs=5,
        )
    if n == 5 and phi is None:
        return _rt.evaluate(
            _perimeter_with_derivatives__n5_phidefault,
            (eps, theta, ell),
            (_EPS, _THETA, _ELL),
            outputs=5,
        )
    if n == 6 and phi is None:
        return _rt.evaluate(
            _perimeter_with_derivatives__n6_phidefault,
            (eps, theta, ell),
            (_EPS, _THETA, _ELL),
            outputs=5,
        )
    if n == 7 and phi is None:
        return _rt.evaluate(
            _perimeter_with_derivatives__n7_phidefault,
            (eps, theta, ell),
            (_EPS, _THETA, _ELL),
            outputs=5,
        )
    if n == 8 and phi is None:
        return _rt.evaluate(
            _perimeter_with_derivatives__n8_phidefault,
            (eps, theta, ell),
            (_EPS, _THETA, _ELL),
            outputs=5,
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 3:
        return _rt.evaluate(
            _perimeter_with_derivatives__n3,
            (eps, theta, ell, phi),
            (_EPS, _THETA, _ELL, _PHI),
            outputs=5,
        )
    if n == 4:
        return _rt.evaluate(
            _perimeter_with_derivatives__n4,
            (eps, theta, ell, phi),
            (_EPS, _THETA, _ELL, _PHI),
            outputs=5,
        )
    if n == 5:
        return _rt.evaluate(
            _perimeter_with_derivatives__n5,
            (eps, theta, ell, phi),
            (_EPS, _THETA, _ELL, _PHI),
            outputs=5,
        )
    if n == 6:
        return _rt.evaluate(
            _perimeter_with_derivatives__n6,
            (eps, theta, ell, phi),
            (_EPS, _THETA, _ELL, _PHI),
            outputs=5,
        )
    if n == 7:
        return _rt.evaluate(
            _perimeter_with_derivatives__n7,
            (eps, theta, ell, phi),
            (_EPS, _THETA, _ELL, _PHI),
            outputs=5,
        )
    if n == 8:
        return _rt.evaluate(
            _perimeter_with_derivatives__n8,
            (eps, theta, ell, phi),
            (_EPS, _THETA, _ELL, _PHI),
            outputs=5,
        )
    return _rt.evaluate(
        _perimeter_with_derivatives__general,
        (eps, theta, ell, phi),
        (_EPS, _THETA, _ELL, _PHI),
        extra=(n,),
        outputs=5,
    )


def _perimeter_with_derivatives__general(eps, theta, ell, phi, n):
    # perimeter_with_derivatives, fixed: none (general form); 289 operations, 9 intermediates
    def _term0(alpha):
        y0 = np.sin(phi)
        y1 = 6.2831853071795862 * alpha / n
        y2 = np.cos(y1)
        y3 = np.cos(phi)
        y4 = np.sin(y1)
        y5 = y0 * y2 + y3 * y4
        return y5**4 / (
            np.sqrt(y5**2 + (-y0 * y4 + y2 * y3 + y5 * np.tan(theta)) ** 2)
            * (y5**2 + (-y0 * y4 + y2 * y3 + y5 * np.tan(theta)) ** 2)
        )

    edge_sum0 = _rt.edge_sum(_term0, 0, n - 1)

    def _term1(alpha):
        y0 = np.sin(phi)
        y1 = 6.2831853071795862 * alpha / n
        y2 = np.cos(y1)
        y3 = np.cos(phi)
        y4 = np.sin(y1)
        y5 = y0 * y2 + y3 * y4
        y6 = y5**2
        y7 = y0 * y4
        y8 = y5 * np.tan(theta)
        y9 = y2 * y3 - y7 + y8
        y10 = _rt.hypot(y5, y9)
        y11 = y2 * y3 - y7
        return y6 * (y10 - 2 * y11**2 - y11 * y8 + 1) / ((y10 + 1) * np.sqrt(y6 + y9**2))

    edge_sum1 = _rt.edge_sum(_term1, 0, n - 1)

    def _term2(alpha):
        y0 = np.sin(phi)
        y1 = 6.2831853071795862 * alpha / n
        y2 = np.cos(y1)
        y3 = np.cos(phi)
        y4 = np.sin(y1)
        y5 = y0 * y2 + y3 * y4
        return _rt.hypot(y5, -y0 * y4 + y2 * y3 + y5 * np.tan(theta))

    edge_sum2 = _rt.edge_sum(_term2, 0, n - 1)
    x0 = eps + 1
    x1 = ell * np.sqrt(np.tan(3.1415926535897931 / n)) / np.sqrt(n)
    x2 = 2 * x1
    x3 = edge_sum2 * x2
    x4 = np.tan(theta)
    x5 = x4**2
    x6 = x5 + 1
    x7 = 2 * edge_sum1 * x6
    x8 = x1 * x4 * x7
    return x0 * x3, x3, x0 * x8, x0 * x2 * (edge_sum0 * x6**2 + x5 * x7), x8


def _perimeter_with_derivatives__n3(eps, theta, ell, phi):
    # perimeter_with_derivatives, fixed: n = 3; 101 operations, 36 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.8660254037844386 * x1
    x8 = (1 / 2) * x2
    x9 = x7 + x8
    x10 = 0.8660254037844386 * x2
    x11 = (1 / 2) * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = -x7 + x8
    x16 = -x15
    x17 = x16 * x3
    x18 = x10 + x11
    x19 = -x17 + x18
    x20 = _rt.hypot(x15, x19)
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


def _perimeter_with_derivatives__n3_phidefault(eps, theta, ell):
    # perimeter_with_derivatives, fixed: n = 3, phi = default; 77 operations, 17 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = 1.5196713713031851 * ell
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    x3 = x2 * (
        _rt.hypot(1, x1)
        + (1 / 2) * _rt.hypot(1, (x1 - 1.7320508075688772) - 1.0035084221806903e-16)
        + (1 / 2) * _rt.hypot(1, (x1 + 1.7320508075688772) + 1.0035084221806903e-16)
    )
    x4 = x0 * x2
    x5 = x1**2
    x6 = x5 + 1
    x7 = (1 / 2) * x1
    # hi + lo = -0.86602540378443864676 (the rounding of hi added back)
    x8 = (x7 - 0.8660254037844386) - 5.0175421109034514e-17
    x9 = x8**2 + 1 / 4
    x10 = _rt.hypot(1 / 2, x8)
    x11 = 0.10825317547305482 * x1
    # hi + lo = 0.86602540378443864676 (the rounding of hi added back)
    x12 = (x7 + 0.8660254037844386) + 5.0175421109034514e-17
    x13 = x12**2 + 1 / 4
    x14 = _rt.hypot(1 / 2, x12)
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


def _perimeter_with_derivatives__n4(eps, theta, ell, phi):
    # perimeter_with_derivatives, fixed: n = 4; 84 operations, 27 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = -x1 * x3 + x2
    x8 = _rt.hypot(x7, x1)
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


def _perimeter_with_derivatives__n4_phidefault(eps, theta, ell):
    # perimeter_with_derivatives, fixed: n = 4, phi = default; 16 operations, 7 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = _rt.hypot(1, x1)
    x3 = 2 * x2
    x4 = ell * (x3 + 2)
    x5 = ell * x0
    x6 = x1 * x3
    return x0 * x4, x4, x5 * x6, x5 * (4 * x1**2 * x2 + x3), ell * x6


def _perimeter_with_derivatives__n5(eps, theta, ell, phi):
    # perimeter_with_derivatives, fixed: n = 5; 161 operations, 56 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.30901699437494745 * x2
    x8 = 0.95105651629515353 * x1
    x9 = x7 + x8
    x10 = 0.95105651629515353 * x2
    x11 = 0.30901699437494745 * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = 0.80901699437494745 * x2
    x16 = 0.58778525229247314 * x1
    x17 = x15 + x16
    x18 = 0.58778525229247314 * x2
    x19 = 0.80901699437494745 * x1
    x20 = x17 * x3
    x21 = -x18 + x19 + x20
    x22 = _rt.hypot(x17, x21)
    x23 = x7 - x8
    x24 = -x23
    x25 = x24 * x3
    x26 = x10 + x11
    x27 = -x25 + x26
    x28 = _rt.hypot(x23, x27)
    x29 = x15 - x16
    x30 = -x29
    x31 = x3 * x30
    x32 = x18 + x19
    x33 = -x31 + x32
    x34 = _rt.hypot(x29, x33)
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


def _perimeter_with_derivatives__n5_phidefault(eps, theta, ell):
    # perimeter_with_derivatives, fixed: n = 5, phi = default; 117 operations, 25 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = 0.76238705550677388 * ell
    # hi + lo = -3.0776835371752534026 (the rounding of hi added back)
    # hi + lo = -0.72654252800536088590 (the rounding of hi added back)
    # hi + lo = 0.72654252800536088590 (the rounding of hi added back)
    # hi + lo = 3.0776835371752534026 (the rounding of hi added back)
    x3 = x2 * (
        _rt.hypot(1, x1)
        + 0.30901699437494745 * _rt.hypot(1, (x1 - 3.0776835371752536) + 1.5604510480123677e-16)
        + 0.80901699437494745 * _rt.hypot(1, (x1 - 0.7265425280053609) + 1.3283798985961028e-17)
        + 0.80901699437494745 * _rt.hypot(1, (x1 + 0.7265425280053609) - 1.3283798985961028e-17)
        + 0.30901699437494745 * _rt.hypot(1, (x1 + 3.0776835371752536) - 1.5604510480123677e-16)
    )
    x4 = x0 * x2
    x5 = x1**2
    x6 = x5 + 1
    x7 = 0.80901699437494745 * x1
    # hi + lo = -0.58778525229247312917 (the rounding of hi added back)
    x8 = (x7 - 0.58778525229247314) + 7.9347508381900201e-18
    # hi + lo = 0.65450849718747371205 (the rounding of hi added back)
    x9 = (x8**2 + 0.65450849718747373) - 1.3580288009206265e-17
    x10 = _rt.hypot(0.80901699437494745, x8)
    x11 = 0.47552825814757677 * x1
    # hi + lo = 0.58778525229247312917 (the rounding of hi added back)
    x12 = (x7 + 0.58778525229247314) - 7.9347508381900201e-18
    # hi + lo = 0.65450849718747371205 (the rounding of hi added back)
    x13 = (x12**2 + 0.65450849718747373) - 1.3580288009206265e-17
    x14 = _rt.hypot(0.80901699437494745, x12)
    x15 = 0.30901699437494745 * x1
    # hi + lo = -0.95105651629515357212 (the rounding of hi added back)
    x16 = (x15 - 0.95105651629515353) - 4.0934500900087295e-17
    # hi + lo = 0.095491502812526287949 (the rounding of hi added back)
    x17 = (x16**2 + 0.095491502812526288) - 2.9749979860819206e-19
    x18 = _rt.hypot(0.30901699437494745, x16)
    x19 = 0.29389262614623657 * x1
    # hi + lo = 0.95105651629515357212 (the rounding of hi added back)
    x20 = (x15 + 0.95105651629515353) + 4.0934500900087295e-17
    # hi + lo = 0.095491502812526287949 (the rounding of hi added back)
    x21 = (x20**2 + 0.095491502812526288) - 2.9749979860819206e-19
    x22 = _rt.hypot(0.30901699437494745, x20)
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


def _perimeter_with_derivatives__n6(eps, theta, ell, phi):
    # perimeter_with_derivatives, fixed: n = 6; 134 operations, 45 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.8660254037844386 * x1
    x8 = (1 / 2) * x2
    x9 = x7 + x8
    x10 = 0.8660254037844386 * x2
    x11 = (1 / 2) * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = -x7 + x8
    x16 = -x15
    x17 = x16 * x3
    x18 = x10 + x11
    x19 = -x17 + x18
    x20 = _rt.hypot(x15, x19)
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


def _perimeter_with_derivatives__n6_phidefault(eps, theta, ell):
    # perimeter_with_derivatives, fixed: n = 6, phi = default; 100 operations, 21 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = 0.62040323940139974 * ell
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    x3 = x2 * (
        2 * _rt.hypot(1, x1)
        + _rt.hypot(1, (x1 - 1.7320508075688772) - 1.0035084221806903e-16)
        + _rt.hypot(1, (x1 + 1.7320508075688772) + 1.0035084221806903e-16)
    )
    x4 = x0 * x2
    x5 = x1**2
    x6 = x5 + 1
    x7 = (1 / 2) * x1
    # hi + lo = -0.86602540378443864676 (the rounding of hi added back)
    x8 = (x7 - 0.8660254037844386) - 5.0175421109034514e-17
    x9 = x8**2 + 1 / 4
    x10 = _rt.hypot(1 / 2, x8)
    x11 = 0.10825317547305482 * x1
    x12 = ((1 / 4) * x10 + x11 - 1 / 8) / (x10 + 1)
    # hi + lo = 0.86602540378443864676 (the rounding of hi added back)
    x13 = (x7 + 0.8660254037844386) + 5.0175421109034514e-17
    x14 = x13**2 + 1 / 4
    x15 = _rt.hypot(1 / 2, x13)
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


def _perimeter_with_derivatives__n7(eps, theta, ell, phi):
    # perimeter_with_derivatives, fixed: n = 7; 220 operations, 76 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = 0.22252093395631439 * x2
    x8 = 0.97492791218182362 * x1
    x9 = x7 + x8
    x10 = 0.97492791218182362 * x2
    x11 = 0.22252093395631439 * x1
    x12 = x3 * x9
    x13 = -x10 + x11 + x12
    x14 = _rt.hypot(x9, x13)
    x15 = 0.62348980185873348 * x2
    x16 = 0.7818314824680298 * x1
    x17 = x15 + x16
    x18 = 0.7818314824680298 * x2
    x19 = 0.62348980185873348 * x1
    x20 = x17 * x3
    x21 = -x18 + x19 + x20
    x22 = _rt.hypot(x17, x21)
    x23 = 0.90096886790241915 * x2
    x24 = 0.43388373911755812 * x1
    x25 = x23 + x24
    x26 = 0.43388373911755812 * x2
    x27 = 0.90096886790241915 * x1
    x28 = x25 * x3
    x29 = -x26 + x27 + x28
    x30 = _rt.hypot(x25, x29)
    x31 = x7 - x8
    x32 = -x31
    x33 = x3 * x32
    x34 = x10 + x11
    x35 = -x33 + x34
    x36 = _rt.hypot(x31, x35)
    x37 = x15 - x16
    x38 = -x37
    x39 = x3 * x38
    x40 = x18 + x19
    x41 = -x39 + x40
    x42 = _rt.hypot(x37, x41)
    x43 = x23 - x24
    x44 = -x43
    x45 = x3 * x44
    x46 = x26 + x27
    x47 = -x45 + x46
    x48 = _rt.hypot(x43, x47)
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


def _perimeter_with_derivatives__n7_phidefault(eps, theta, ell):
    # perimeter_with_derivatives, fixed: n = 7, phi = default; 163 operations, 33 intermediates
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
        _rt.hypot(1, x1)
        + 0.22252093395631439 * _rt.hypot(1, (x1 - 4.381286267534823) - 9.6671411668011828e-17)
        + 0.62348980185873348 * _rt.hypot(1, (x1 - 1.2539603376627038) - 7.6374130217680354e-17)
        + 0.90096886790241915 * _rt.hypot(1, (x1 - 0.48157461880752866) + 2.0566691423264659e-17)
        + 0.90096886790241915 * _rt.hypot(1, (x1 + 0.48157461880752866) - 2.0566691423264659e-17)
        + 0.62348980185873348 * _rt.hypot(1, (x1 + 1.2539603376627038) + 7.6374130217680354e-17)
        + 0.22252093395631439 * _rt.hypot(1, (x1 + 4.381286267534823) + 9.6671411668011828e-17)
    )
    x4 = x0 * x2
    x5 = x1**2
    x6 = x5 + 1
    x7 = 0.90096886790241915 * x1
    # hi + lo = -0.43388373911755812048 (the rounding of hi added back)
    x8 = (x7 - 0.43388373911755812) - 7.4071890789466767e-20
    # hi + lo = 0.81174490092936676526 (the rounding of hi added back)
    x9 = (x8**2 + 0.8117449009293668) - 3.1930651628553347e-17
    x10 = _rt.hypot(x8, 0.90096886790241915)
    x11 = 0.3909157412340149 * x1
    x12 = 0.22252093395631439 * x1
    # hi + lo = -0.97492791218182360702 (the rounding of hi added back)
    x13 = (x12 - 0.97492791218182362) + 1.2323837650624249e-17
    # hi + lo = 0.049515566048790436882 (the rounding of hi added back)
    x14 = (x13**2 + 0.049515566048790434) + 2.9424295226275172e-18
    x15 = _rt.hypot(x13, 0.22252093395631439)
    x16 = 0.21694186955877906 * x1
    # hi + lo = 0.43388373911755812048 (the rounding of hi added back)
    x17 = (x7 + 0.43388373911755812) + 7.4071890789466767e-20
    # hi + lo = 0.81174490092936676526 (the rounding of hi added back)
    x18 = (x17**2 + 0.8117449009293668) - 3.1930651628553347e-17
    x19 = _rt.hypot(x17, 0.90096886790241915)
    # hi + lo = 0.97492791218182360702 (the rounding of hi added back)
    x20 = (x12 + 0.97492791218182362) - 1.2323837650624249e-17
    # hi + lo = 0.049515566048790436882 (the rounding of hi added back)
    x21 = (x20**2 + 0.049515566048790434) + 2.9424295226275172e-18
    x22 = _rt.hypot(x20, 0.22252093395631439)
    x23 = 0.62348980185873348 * x1
    # hi + lo = -0.78183148246802980871 (the rounding of hi added back)
    x24 = (x23 - 0.7818314824680298) - 5.0743203625828678e-18
    # hi + lo = 0.38873953302184279786 (the rounding of hi added back)
    x25 = (x24**2 + 0.38873953302184278) + 2.2049328202018601e-17
    x26 = _rt.hypot(x24, 0.62348980185873348)
    x27 = 0.48746395609091181 * x1
    # hi + lo = 0.78183148246802980871 (the rounding of hi added back)
    x28 = (x23 + 0.7818314824680298) + 5.0743203625828678e-18
    # hi + lo = 0.38873953302184279786 (the rounding of hi added back)
    x29 = (x28**2 + 0.38873953302184278) + 2.2049328202018601e-17
    x30 = _rt.hypot(x28, 0.62348980185873348)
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


def _perimeter_with_derivatives__n8(eps, theta, ell, phi):
    # perimeter_with_derivatives, fixed: n = 8; 159 operations, 50 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = x2 * x3
    x5 = x1 + x4
    x6 = _rt.hypot(x5, x2)
    x7 = -x1 * x3 + x2
    x8 = _rt.hypot(x7, x1)
    x9 = 0.70710678118654757 * x2
    x10 = 0.70710678118654757 * x1
    x11 = x10 + x9
    x12 = x11 * x3
    x13 = x10 + x12 - x9
    x14 = _rt.hypot(x11, x13)
    x15 = -x10 + x9
    x16 = -x15
    x17 = x11 - x16 * x3
    x18 = _rt.hypot(x15, x17)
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


def _perimeter_with_derivatives__n8_phidefault(eps, theta, ell):
    # perimeter_with_derivatives, fixed: n = 8, phi = default; 97 operations, 21 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    x2 = 0.45508986056222733 * ell
    x3 = x2 * (
        2 * _rt.hypot(1, x1)
        + 1.4142135623730951 * _rt.hypot(1, x1 - 1)
        + 1.4142135623730951 * _rt.hypot(1, x1 + 1)
        + 2
    )
    x4 = x0 * x2
    x5 = x1**2
    x6 = x5 + 1
    x7 = 0.70710678118654757 * x1
    # hi + lo = -0.70710678118654752440 (the rounding of hi added back)
    x8 = (x7 - 0.70710678118654757) + 4.8336466567264567e-17
    x9 = x8**2 + 1 / 2
    x10 = _rt.hypot(0.70710678118654757, x8)
    x11 = (1 / 4) * x1
    x12 = ((1 / 2) * x10 + x11) / (x10 + 1)
    # hi + lo = 0.70710678118654752440 (the rounding of hi added back)
    x13 = (x7 + 0.70710678118654757) - 4.8336466567264567e-17
    x14 = x13**2 + 1 / 2
    x15 = _rt.hypot(0.70710678118654757, x13)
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
