"""vmelastic.sphere: generated NumPy functions.

This file was written by `make derive` (python -m derive); do not edit it by hand.
Template: derive/emit/python/templates/module.py.jinja
Derived in: derive.physics.sphere
SymPy 1.14.0
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from . import _runtime as _rt

__all__ = [
    "arc_angle",
    "arc_angle_with_gradient",
    "triangle_solid_angle",
    "triangle_solid_angle_with_gradient",
]

# the real arguments' intervals, as the functions below check them
_ARC_ANGLE_WITH_GRADIENT__GENERAL_DIRECTIONS = _rt.Directions(
    ((0, 1, 2), (3, 4, 5)), ((0, 0), (-1, 0), (-1, 0), (-1, 0), (0, -1), (0, -1), (0, -1))
)
_ARC_ANGLE__GENERAL_DIRECTIONS = _rt.Directions(((0, 1, 2), (3, 4, 5)), ((0, 0),))
_AX = _rt.Domain("ax", allowed="(-inf, inf)")
_AY = _rt.Domain("ay", allowed="(-inf, inf)")
_AZ = _rt.Domain("az", allowed="(-inf, inf)")
_BX = _rt.Domain("bx", allowed="(-inf, inf)")
_BY = _rt.Domain("by", allowed="(-inf, inf)")
_BZ = _rt.Domain("bz", allowed="(-inf, inf)")
_CX = _rt.Domain("cx", allowed="(-inf, inf)")
_CY = _rt.Domain("cy", allowed="(-inf, inf)")
_CZ = _rt.Domain("cz", allowed="(-inf, inf)")
_TRIANGLE_SOLID_ANGLE_WITH_GRADIENT__GENERAL_DIRECTIONS = _rt.Directions(
    ((0, 1, 2), (3, 4, 5), (6, 7, 8)),
    (
        (0, 0, 0),
        (-1, 0, 0),
        (-1, 0, 0),
        (-1, 0, 0),
        (0, -1, 0),
        (0, -1, 0),
        (0, -1, 0),
        (0, 0, -1),
        (0, 0, -1),
        (0, 0, -1),
    ),
)
_TRIANGLE_SOLID_ANGLE__GENERAL_DIRECTIONS = _rt.Directions(
    ((0, 1, 2), (3, 4, 5), (6, 7, 8)), ((0, 0, 0),)
)


def arc_angle(
    ax: ArrayLike, ay: ArrayLike, az: ArrayLike, bx: ArrayLike, by: ArrayLike, bz: ArrayLike
) -> float | np.ndarray:
    r"""Central angle between the vertices a and b at the sphere's centre, in radians.

    .. math::

        \psi = 2 \operatorname{atan2}\left(d_{ab}, s_{ab}\right)

    Parameters
    ----------
    ax : float or array_like
        x coordinate of vertex a (only its direction from the centre counts).
        Domain: (-inf, inf).
    ay : float or array_like
        y coordinate of vertex a (only its direction from the centre counts).
        Domain: (-inf, inf).
    az : float or array_like
        z coordinate of vertex a (only its direction from the centre counts).
        Domain: (-inf, inf).
    bx : float or array_like
        x coordinate of vertex b (only its direction from the centre counts).
        Domain: (-inf, inf).
    by : float or array_like
        y coordinate of vertex b (only its direction from the centre counts).
        Domain: (-inf, inf).
    bz : float or array_like
        z coordinate of vertex b (only its direction from the centre counts).
        Domain: (-inf, inf).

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
        Also where max(|ax|, |ay|, |az|) is not > 0 (vertex a at the origin has no
        direction).
        Also where max(|bx|, |by|, |bz|) is not > 0 (vertex b at the origin has no
        direction).
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    psi: the great-circle edge ab has length L psi on the sphere of radius L.

    Only the directions of the vertex vectors count. The half-angle form 2 atan2(d_ab,
    s_ab), d_ab = |a/|a| - b/|b|| and s_ab = |a/|a| + b/|b||: full relative accuracy for
    short edges and for nearly antipodal ones.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:arc_angle``

    Paper: section V (cells on the sphere); the vertex model of Fig. 2 D.
    Derived in: derive.physics.sphere.
    """
    ax = _AX.convert(ax)
    ay = _AY.convert(ay)
    az = _AZ.convert(az)
    bx = _BX.convert(bx)
    by = _BY.convert(by)
    bz = _BZ.convert(bz)
    requires = (
        _rt.Check(
            lambda ax, ay, az: np.maximum(np.maximum(abs(ax), abs(ay)), abs(az)),
            (
                "ax",
                "ay",
                "az",
            ),
            0.0,
            "max(|ax|, |ay|, |az|)",
            "vertex a at the origin has no direction",
        ),
        _rt.Check(
            lambda bx, by, bz: np.maximum(np.maximum(abs(bx), abs(by)), abs(bz)),
            (
                "bx",
                "by",
                "bz",
            ),
            0.0,
            "max(|bx|, |by|, |bz|)",
            "vertex b at the origin has no direction",
        ),
    )
    return _rt.evaluate(
        _arc_angle__general,
        (ax, ay, az, bx, by, bz),
        (_AX, _AY, _AZ, _BX, _BY, _BZ),
        checks=requires,
        directions=_ARC_ANGLE__GENERAL_DIRECTIONS,
    )


def _arc_angle__general(ax, ay, az, bx, by, bz):
    # arc_angle, fixed: none (general form); 44 operations, 20 intermediates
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
    return 2 * np.arctan2(x18, x19)


def arc_angle_with_gradient(
    ax: ArrayLike, ay: ArrayLike, az: ArrayLike, bx: ArrayLike, by: ArrayLike, bz: ArrayLike
) -> tuple[float | np.ndarray, ...]:
    r"""Central angle between a and b and its gradient, in one call.

    Parameters
    ----------
    ax : float or array_like
        x coordinate of vertex a (only its direction from the centre counts).
        Domain: (-inf, inf).
    ay : float or array_like
        y coordinate of vertex a (only its direction from the centre counts).
        Domain: (-inf, inf).
    az : float or array_like
        z coordinate of vertex a (only its direction from the centre counts).
        Domain: (-inf, inf).
    bx : float or array_like
        x coordinate of vertex b (only its direction from the centre counts).
        Domain: (-inf, inf).
    by : float or array_like
        y coordinate of vertex b (only its direction from the centre counts).
        Domain: (-inf, inf).
    bz : float or array_like
        z coordinate of vertex b (only its direction from the centre counts).
        Domain: (-inf, inf).

    Returns
    -------
    tuple of float or ndarray
        The 7 values described above, arc_angle first, from one evaluation.
        Broadcast over the array arguments; a float for scalar arguments.

    Raises
    ------
    ValueError
        If an argument is outside its domain or is not finite (NaN and infinities
        are rejected, not propagated: mask them before calling), is beyond the
        double range (a long double of 1e400), or if the array arguments do not
        broadcast together. The message names the argument.
        Also where max(|ax|, |ay|, |az|) is not > 1e-280 (the gradient, of order 1/|a|,
        would leave the double range).
        Also where max(|bx|, |by|, |bz|) is not > 1e-280 (the gradient, of order 1/|b|,
        would leave the double range).
        Also where |a/|a| - b/|b||**2*|a/|a| + b/|b||**2 is not > 1e-28 (coincident or
        antipodal directions, to rounding: the gradient has no limit).
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    psi (in radians) and its gradient (d psi/d a_x, ..., d psi/d b_z), as a tuple of 7.

    Only the directions of the vertex vectors count. The gradient is orthogonal to a and to
    b; it is formed by the chain rule through the unit vectors, d psi/d a = J(a)^T d psi/d
    u, with J = (|a|^2 I - a a^T)/|a|^3 written without cancellation.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:arc_angle_with_gradient``

    Paper: section V (cells on the sphere); the vertex model of Fig. 2 D.
    Derived in: derive.physics.sphere.
    """
    ax = _AX.convert(ax)
    ay = _AY.convert(ay)
    az = _AZ.convert(az)
    bx = _BX.convert(bx)
    by = _BY.convert(by)
    bz = _BZ.convert(bz)
    requires = (
        _rt.Check(
            lambda ax, ay, az: np.maximum(np.maximum(abs(ax), abs(ay)), abs(az)),
            (
                "ax",
                "ay",
                "az",
            ),
            9.9999999999999996e-281,
            "max(|ax|, |ay|, |az|)",
            "the gradient, of order 1/|a|, would leave the double range",
        ),
        _rt.Check(
            lambda bx, by, bz: np.maximum(np.maximum(abs(bx), abs(by)), abs(bz)),
            (
                "bx",
                "by",
                "bz",
            ),
            9.9999999999999996e-281,
            "max(|bx|, |by|, |bz|)",
            "the gradient, of order 1/|b|, would leave the double range",
        ),
        _rt.Check(
            lambda ax, ay, az, bx, by, bz: (
                (
                    (ax / np.sqrt(ax**2 + ay**2 + az**2) - bx / np.sqrt(bx**2 + by**2 + bz**2)) ** 2
                    + (ay / np.sqrt(ax**2 + ay**2 + az**2) - by / np.sqrt(bx**2 + by**2 + bz**2))
                    ** 2
                    + (az / np.sqrt(ax**2 + ay**2 + az**2) - bz / np.sqrt(bx**2 + by**2 + bz**2))
                    ** 2
                )
                * (
                    (ax / np.sqrt(ax**2 + ay**2 + az**2) + bx / np.sqrt(bx**2 + by**2 + bz**2)) ** 2
                    + (ay / np.sqrt(ax**2 + ay**2 + az**2) + by / np.sqrt(bx**2 + by**2 + bz**2))
                    ** 2
                    + (az / np.sqrt(ax**2 + ay**2 + az**2) + bz / np.sqrt(bx**2 + by**2 + bz**2))
                    ** 2
                )
            ),
            (
                "ax",
                "ay",
                "az",
                "bx",
                "by",
                "bz",
            ),
            9.9999999999999997e-29,
            "|a/|a| - b/|b||**2*|a/|a| + b/|b||**2",
            "coincident or antipodal directions, to rounding: the gradient has no limit",
            scaled=True,
        ),
    )
    return _rt.evaluate(
        _arc_angle_with_gradient__general,
        (ax, ay, az, bx, by, bz),
        (_AX, _AY, _AZ, _BX, _BY, _BZ),
        outputs=7,
        checks=requires,
        directions=_ARC_ANGLE_WITH_GRADIENT__GENERAL_DIRECTIONS,
    )


def _arc_angle_with_gradient__general(ax, ay, az, bx, by, bz):
    # arc_angle_with_gradient, fixed: none (general form); 120 operations, 38 intermediates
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
        -ax * x29 + x21 * x22 * x23 * x3 * x30 - x26 * x27,
        -ay * x29 + x20 * x21 * x22 * x23 * (x0 + x2) - x27 * x31,
        -ax * az * x31 - ay * az * x26 + x21 * x22 * x23 * x28 * (x0 + x1),
        bx * x36 - x10 * x37 + x33 * x34,
        by * x36 - x33 * (x7 + x9) + x34 * x37,
        bx * bz * x37 + by * bz * x33 - x35 * (x7 + x8),
    )


def triangle_solid_angle(
    ax: ArrayLike,
    ay: ArrayLike,
    az: ArrayLike,
    bx: ArrayLike,
    by: ArrayLike,
    bz: ArrayLike,
    cx: ArrayLike,
    cy: ArrayLike,
    cz: ArrayLike,
) -> float | np.ndarray:
    r"""Solid angle of the geodesic triangle abc.

    .. math::

        \Omega = 2 \operatorname{atan}{\left(\frac{\frac{a_x \left(\frac{b_y
        c_z}{\sqrt{b_x^{2} + b_y^{2} + b_z^{2}} \sqrt{c_x^{2} + c_y^{2} + c_z^{2}}} -
        \frac{b_z c_y}{\sqrt{b_x^{2} + b_y^{2} + b_z^{2}} \sqrt{c_x^{2} + c_y^{2} +
        c_z^{2}}}\right)}{\sqrt{a_x^{2} + a_y^{2} + a_z^{2}}} + \frac{a_y \left(- \frac{b_x
        c_z}{\sqrt{b_x^{2} + b_y^{2} + b_z^{2}} \sqrt{c_x^{2} + c_y^{2} + c_z^{2}}} +
        \frac{b_z c_x}{\sqrt{b_x^{2} + b_y^{2} + b_z^{2}} \sqrt{c_x^{2} + c_y^{2} +
        c_z^{2}}}\right)}{\sqrt{a_x^{2} + a_y^{2} + a_z^{2}}} + \frac{a_z \left(\frac{b_x
        c_y}{\sqrt{b_x^{2} + b_y^{2} + b_z^{2}} \sqrt{c_x^{2} + c_y^{2} + c_z^{2}}} -
        \frac{b_y c_x}{\sqrt{b_x^{2} + b_y^{2} + b_z^{2}} \sqrt{c_x^{2} + c_y^{2} +
        c_z^{2}}}\right)}{\sqrt{a_x^{2} + a_y^{2} + a_z^{2}}}}{\frac{a_x b_x}{\sqrt{a_x^{2}
        + a_y^{2} + a_z^{2}} \sqrt{b_x^{2} + b_y^{2} + b_z^{2}}} + \frac{a_x
        c_x}{\sqrt{a_x^{2} + a_y^{2} + a_z^{2}} \sqrt{c_x^{2} + c_y^{2} + c_z^{2}}} +
        \frac{a_y b_y}{\sqrt{a_x^{2} + a_y^{2} + a_z^{2}} \sqrt{b_x^{2} + b_y^{2} +
        b_z^{2}}} + \frac{a_y c_y}{\sqrt{a_x^{2} + a_y^{2} + a_z^{2}} \sqrt{c_x^{2} +
        c_y^{2} + c_z^{2}}} + \frac{a_z b_z}{\sqrt{a_x^{2} + a_y^{2} + a_z^{2}}
        \sqrt{b_x^{2} + b_y^{2} + b_z^{2}}} + \frac{a_z c_z}{\sqrt{a_x^{2} + a_y^{2} +
        a_z^{2}} \sqrt{c_x^{2} + c_y^{2} + c_z^{2}}} + \frac{b_x c_x}{\sqrt{b_x^{2} +
        b_y^{2} + b_z^{2}} \sqrt{c_x^{2} + c_y^{2} + c_z^{2}}} + \frac{b_y
        c_y}{\sqrt{b_x^{2} + b_y^{2} + b_z^{2}} \sqrt{c_x^{2} + c_y^{2} + c_z^{2}}} +
        \frac{b_z c_z}{\sqrt{b_x^{2} + b_y^{2} + b_z^{2}} \sqrt{c_x^{2} + c_y^{2} +
        c_z^{2}}} + 1} \right)}

    Parameters
    ----------
    ax : float or array_like
        x coordinate of vertex a (only its direction from the centre counts).
        Domain: (-inf, inf).
    ay : float or array_like
        y coordinate of vertex a (only its direction from the centre counts).
        Domain: (-inf, inf).
    az : float or array_like
        z coordinate of vertex a (only its direction from the centre counts).
        Domain: (-inf, inf).
    bx : float or array_like
        x coordinate of vertex b (only its direction from the centre counts).
        Domain: (-inf, inf).
    by : float or array_like
        y coordinate of vertex b (only its direction from the centre counts).
        Domain: (-inf, inf).
    bz : float or array_like
        z coordinate of vertex b (only its direction from the centre counts).
        Domain: (-inf, inf).
    cx : float or array_like
        x coordinate of vertex c (only its direction from the centre counts).
        Domain: (-inf, inf).
    cy : float or array_like
        y coordinate of vertex c (only its direction from the centre counts).
        Domain: (-inf, inf).
    cz : float or array_like
        z coordinate of vertex c (only its direction from the centre counts).
        Domain: (-inf, inf).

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
        Also where max(|ax|, |ay|, |az|) is not > 0 (vertex a at the origin has no
        direction).
        Also where max(|bx|, |by|, |bz|) is not > 0 (vertex b at the origin has no
        direction).
        Also where max(|cx|, |cy|, |cz|) is not > 0 (vertex c at the origin has no
        direction).
        Also where 1 + cos(ab) + cos(bc) + cos(ca) is not > 1e-12 (the arctangent form of
        the solid angle holds where it is positive, |Omega| < pi).
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    Omega, positive when abc turns counter-clockwise seen from outside: its area on the
    sphere of radius L is L^2 Omega.

    Only the directions of the vertex vectors count. Van Oosterom and Strackee's arctangent
    on the unit vectors, valid where 1 + cos(ab) + cos(bc) + cos(ca) > 0 (required above
    1e-12: |Omega| < pi), cos(ab) the cosine of the angle between a and b (pairwise angles
    below 2 pi/3 suffice): checked.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:triangle_solid_angle``

    Paper: section V (cells on the sphere); the vertex model of Fig. 2 D.
    Derived in: derive.physics.sphere.
    """
    ax = _AX.convert(ax)
    ay = _AY.convert(ay)
    az = _AZ.convert(az)
    bx = _BX.convert(bx)
    by = _BY.convert(by)
    bz = _BZ.convert(bz)
    cx = _CX.convert(cx)
    cy = _CY.convert(cy)
    cz = _CZ.convert(cz)
    requires = (
        _rt.Check(
            lambda ax, ay, az: np.maximum(np.maximum(abs(ax), abs(ay)), abs(az)),
            (
                "ax",
                "ay",
                "az",
            ),
            0.0,
            "max(|ax|, |ay|, |az|)",
            "vertex a at the origin has no direction",
        ),
        _rt.Check(
            lambda bx, by, bz: np.maximum(np.maximum(abs(bx), abs(by)), abs(bz)),
            (
                "bx",
                "by",
                "bz",
            ),
            0.0,
            "max(|bx|, |by|, |bz|)",
            "vertex b at the origin has no direction",
        ),
        _rt.Check(
            lambda cx, cy, cz: np.maximum(np.maximum(abs(cx), abs(cy)), abs(cz)),
            (
                "cx",
                "cy",
                "cz",
            ),
            0.0,
            "max(|cx|, |cy|, |cz|)",
            "vertex c at the origin has no direction",
        ),
        _rt.Check(
            lambda ax, ay, az, bx, by, bz, cx, cy, cz: (
                ax * bx / (np.sqrt(ax**2 + ay**2 + az**2) * np.sqrt(bx**2 + by**2 + bz**2))
                + ax * cx / (np.sqrt(ax**2 + ay**2 + az**2) * np.sqrt(cx**2 + cy**2 + cz**2))
                + ay * by / (np.sqrt(ax**2 + ay**2 + az**2) * np.sqrt(bx**2 + by**2 + bz**2))
                + ay * cy / (np.sqrt(ax**2 + ay**2 + az**2) * np.sqrt(cx**2 + cy**2 + cz**2))
                + az * bz / (np.sqrt(ax**2 + ay**2 + az**2) * np.sqrt(bx**2 + by**2 + bz**2))
                + az * cz / (np.sqrt(ax**2 + ay**2 + az**2) * np.sqrt(cx**2 + cy**2 + cz**2))
                + bx * cx / (np.sqrt(bx**2 + by**2 + bz**2) * np.sqrt(cx**2 + cy**2 + cz**2))
                + by * cy / (np.sqrt(bx**2 + by**2 + bz**2) * np.sqrt(cx**2 + cy**2 + cz**2))
                + bz * cz / (np.sqrt(bx**2 + by**2 + bz**2) * np.sqrt(cx**2 + cy**2 + cz**2))
                + 1
            ),
            (
                "ax",
                "ay",
                "az",
                "bx",
                "by",
                "bz",
                "cx",
                "cy",
                "cz",
            ),
            9.9999999999999998e-13,
            "1 + cos(ab) + cos(bc) + cos(ca)",
            "the arctangent form of the solid angle holds where it is positive, |Omega| < pi",
            scaled=True,
        ),
    )
    return _rt.evaluate(
        _triangle_solid_angle__general,
        (ax, ay, az, bx, by, bz, cx, cy, cz),
        (_AX, _AY, _AZ, _BX, _BY, _BZ, _CX, _CY, _CZ),
        checks=requires,
        directions=_TRIANGLE_SOLID_ANGLE__GENERAL_DIRECTIONS,
    )


def _triangle_solid_angle__general(ax, ay, az, bx, by, bz, cx, cy, cz):
    # triangle_solid_angle, fixed: none (general form); 71 operations, 33 intermediates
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
    return 2 * np.arctan(x30 * x32)


def triangle_solid_angle_with_gradient(
    ax: ArrayLike,
    ay: ArrayLike,
    az: ArrayLike,
    bx: ArrayLike,
    by: ArrayLike,
    bz: ArrayLike,
    cx: ArrayLike,
    cy: ArrayLike,
    cz: ArrayLike,
) -> tuple[float | np.ndarray, ...]:
    r"""Solid angle of the triangle abc and its gradient, in one call.

    Parameters
    ----------
    ax : float or array_like
        x coordinate of vertex a (only its direction from the centre counts).
        Domain: (-inf, inf).
    ay : float or array_like
        y coordinate of vertex a (only its direction from the centre counts).
        Domain: (-inf, inf).
    az : float or array_like
        z coordinate of vertex a (only its direction from the centre counts).
        Domain: (-inf, inf).
    bx : float or array_like
        x coordinate of vertex b (only its direction from the centre counts).
        Domain: (-inf, inf).
    by : float or array_like
        y coordinate of vertex b (only its direction from the centre counts).
        Domain: (-inf, inf).
    bz : float or array_like
        z coordinate of vertex b (only its direction from the centre counts).
        Domain: (-inf, inf).
    cx : float or array_like
        x coordinate of vertex c (only its direction from the centre counts).
        Domain: (-inf, inf).
    cy : float or array_like
        y coordinate of vertex c (only its direction from the centre counts).
        Domain: (-inf, inf).
    cz : float or array_like
        z coordinate of vertex c (only its direction from the centre counts).
        Domain: (-inf, inf).

    Returns
    -------
    tuple of float or ndarray
        The 10 values described above, triangle_solid_angle first, from one evaluation.
        Broadcast over the array arguments; a float for scalar arguments.

    Raises
    ------
    ValueError
        If an argument is outside its domain or is not finite (NaN and infinities
        are rejected, not propagated: mask them before calling), is beyond the
        double range (a long double of 1e400), or if the array arguments do not
        broadcast together. The message names the argument.
        Also where max(|ax|, |ay|, |az|) is not > 1e-280 (the gradient, of order 1/|a|,
        would leave the double range).
        Also where max(|bx|, |by|, |bz|) is not > 1e-280 (the gradient, of order 1/|b|,
        would leave the double range).
        Also where max(|cx|, |cy|, |cz|) is not > 1e-280 (the gradient, of order 1/|c|,
        would leave the double range).
        Also where 1 + cos(ab) + cos(bc) + cos(ca) is not > 1e-12 (the arctangent form of
        the solid angle holds where it is positive, |Omega| < pi).
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    Omega and (d Omega/d a_x, ..., d Omega/d c_z), as a tuple of 10.

    Only the directions of the vertex vectors count. As triangle_solid_angle; the gradient
    by the chain rule through the unit vectors (see arc_angle_with_gradient), orthogonal to
    each vertex's own vector.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:triangle_solid_angle_with_gradient``

    Paper: section V (cells on the sphere); the vertex model of Fig. 2 D.
    Derived in: derive.physics.sphere.
    """
    ax = _AX.convert(ax)
    ay = _AY.convert(ay)
    az = _AZ.convert(az)
    bx = _BX.convert(bx)
    by = _BY.convert(by)
    bz = _BZ.convert(bz)
    cx = _CX.convert(cx)
    cy = _CY.convert(cy)
    cz = _CZ.convert(cz)
    requires = (
        _rt.Check(
            lambda ax, ay, az: np.maximum(np.maximum(abs(ax), abs(ay)), abs(az)),
            (
                "ax",
                "ay",
                "az",
            ),
            9.9999999999999996e-281,
            "max(|ax|, |ay|, |az|)",
            "the gradient, of order 1/|a|, would leave the double range",
        ),
        _rt.Check(
            lambda bx, by, bz: np.maximum(np.maximum(abs(bx), abs(by)), abs(bz)),
            (
                "bx",
                "by",
                "bz",
            ),
            9.9999999999999996e-281,
            "max(|bx|, |by|, |bz|)",
            "the gradient, of order 1/|b|, would leave the double range",
        ),
        _rt.Check(
            lambda cx, cy, cz: np.maximum(np.maximum(abs(cx), abs(cy)), abs(cz)),
            (
                "cx",
                "cy",
                "cz",
            ),
            9.9999999999999996e-281,
            "max(|cx|, |cy|, |cz|)",
            "the gradient, of order 1/|c|, would leave the double range",
        ),
        _rt.Check(
            lambda ax, ay, az, bx, by, bz, cx, cy, cz: (
                ax * bx / (np.sqrt(ax**2 + ay**2 + az**2) * np.sqrt(bx**2 + by**2 + bz**2))
                + ax * cx / (np.sqrt(ax**2 + ay**2 + az**2) * np.sqrt(cx**2 + cy**2 + cz**2))
                + ay * by / (np.sqrt(ax**2 + ay**2 + az**2) * np.sqrt(bx**2 + by**2 + bz**2))
                + ay * cy / (np.sqrt(ax**2 + ay**2 + az**2) * np.sqrt(cx**2 + cy**2 + cz**2))
                + az * bz / (np.sqrt(ax**2 + ay**2 + az**2) * np.sqrt(bx**2 + by**2 + bz**2))
                + az * cz / (np.sqrt(ax**2 + ay**2 + az**2) * np.sqrt(cx**2 + cy**2 + cz**2))
                + bx * cx / (np.sqrt(bx**2 + by**2 + bz**2) * np.sqrt(cx**2 + cy**2 + cz**2))
                + by * cy / (np.sqrt(bx**2 + by**2 + bz**2) * np.sqrt(cx**2 + cy**2 + cz**2))
                + bz * cz / (np.sqrt(bx**2 + by**2 + bz**2) * np.sqrt(cx**2 + cy**2 + cz**2))
                + 1
            ),
            (
                "ax",
                "ay",
                "az",
                "bx",
                "by",
                "bz",
                "cx",
                "cy",
                "cz",
            ),
            9.9999999999999998e-13,
            "1 + cos(ab) + cos(bc) + cos(ca)",
            "the arctangent form of the solid angle holds where it is positive, |Omega| < pi",
            scaled=True,
        ),
    )
    return _rt.evaluate(
        _triangle_solid_angle_with_gradient__general,
        (ax, ay, az, bx, by, bz, cx, cy, cz),
        (_AX, _AY, _AZ, _BX, _BY, _BZ, _CX, _CY, _CZ),
        outputs=10,
        checks=requires,
        directions=_TRIANGLE_SOLID_ANGLE_WITH_GRADIENT__GENERAL_DIRECTIONS,
    )


def _triangle_solid_angle_with_gradient__general(ax, ay, az, bx, by, bz, cx, cy, cz):
    # triangle_solid_angle_with_gradient, fixed: none (general form); 259 operations, 64 intermediates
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
        -ax * x43 + 2 * x20 * x36 * x37 * x44 - x40 * x41,
        -ay * x43 + 2 * x35 * x36 * x37 * (x17 + x19) - x41 * x45,
        -ax * az * x45 - ay * az * x40 + 2 * x36 * x37 * x42 * (x17 + x18),
        -bx * x52 + 2 * x3 * x37 * x47 * x53 - x49 * x50,
        -by * x52 + 2 * x37 * x46 * x47 * (x0 + x2) - x50 * x54,
        -bx * bz * x54 - by * bz * x49 + 2 * x37 * x47 * x51 * (x0 + x1),
        -cx * x61 + 2 * x10 * x37 * x56 * x62 - x58 * x59,
        -cy * x61 + 2 * x37 * x55 * x56 * (x7 + x9) - x59 * x63,
        -cx * cz * x63 - cy * cz * x58 + 2 * x37 * x56 * x60 * (x7 + x8),
    )
