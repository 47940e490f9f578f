"""vmelastic.tissue: generated NumPy functions.

This file was written by `make derive` (python -m derive); do not edit it by hand.
Template: derive/emit/python/templates/module.py.jinja
Derived in: derive.physics.tissue
SymPy 1.14.0
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from . import _runtime as _rt

__all__ = [
    "flat_edge_area",
    "flat_edge_area_with_gradient",
    "flat_edge_length",
    "flat_edge_length_with_gradient",
    "flat_edge_length_with_hessian",
]

# the real arguments' intervals, as the functions below check them
_XA = _rt.Domain("xa", allowed="(-inf, inf)")
_XB = _rt.Domain("xb", allowed="(-inf, inf)")
_YA = _rt.Domain("ya", allowed="(-inf, inf)")
_YB = _rt.Domain("yb", allowed="(-inf, inf)")


def flat_edge_area(
    xa: ArrayLike, ya: ArrayLike, xb: ArrayLike, yb: ArrayLike
) -> float | np.ndarray:
    r"""Signed area of the triangle (origin, a, b), the shoelace term of edge ab.

    .. math::

        a_{ab} = \frac{x_a y_b}{2} - \frac{x_b y_a}{2}

    Parameters
    ----------
    xa : float or array_like
        x coordinate of end a of a flat edge.
        Domain: (-inf, inf).
    ya : float or array_like
        y coordinate of end a of a flat edge.
        Domain: (-inf, inf).
    xb : float or array_like
        x coordinate of end b of a flat edge.
        Domain: (-inf, inf).
    yb : float or array_like
        y coordinate of end b of a flat edge.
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
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    Positive when the triangle turns counter-clockwise.

    A cell's area is the sum of its edges' terms (corners counter-clockwise), whatever the
    origin; taken from a corner of the cell, the terms stay of the size of the cell.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:flat_edge_area``

    Paper: beyond the paper: the disordered periodic vertex model (its cells' areas and perimeters).
    Derived in: derive.physics.tissue.
    """
    xa = _XA.convert(xa)
    ya = _YA.convert(ya)
    xb = _XB.convert(xb)
    yb = _YB.convert(yb)
    return _rt.evaluate(_flat_edge_area__general, (xa, ya, xb, yb), (_XA, _YA, _XB, _YB))


def _flat_edge_area__general(xa, ya, xb, yb):
    # flat_edge_area, fixed: none (general form); 5 operations, 2 intermediates
    x0 = (1 / 2) * yb
    x1 = (1 / 2) * xb
    return x0 * xa - x1 * ya


def flat_edge_area_with_gradient(
    xa: ArrayLike, ya: ArrayLike, xb: ArrayLike, yb: ArrayLike
) -> tuple[float | np.ndarray, ...]:
    r"""The shoelace term of edge ab and its gradient, in one call.

    Parameters
    ----------
    xa : float or array_like
        x coordinate of end a of a flat edge.
        Domain: (-inf, inf).
    ya : float or array_like
        y coordinate of end a of a flat edge.
        Domain: (-inf, inf).
    xb : float or array_like
        x coordinate of end b of a flat edge.
        Domain: (-inf, inf).
    yb : float or array_like
        y coordinate of end b of a flat edge.
        Domain: (-inf, inf).

    Returns
    -------
    tuple of float or ndarray
        The 5 values described above, flat_edge_area first, from one evaluation.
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
    The term and (d/dxa, d/dya, d/dxb, d/dyb), as a tuple of 5.

    Bilinear: its gradient is linear in the coordinates and its Hessian constant (the
    gradient at the unit vectors).

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:flat_edge_area_with_gradient``

    Paper: beyond the paper: the disordered periodic vertex model (its cells' areas and perimeters).
    Derived in: derive.physics.tissue.
    """
    xa = _XA.convert(xa)
    ya = _YA.convert(ya)
    xb = _XB.convert(xb)
    yb = _YB.convert(yb)
    return _rt.evaluate(
        _flat_edge_area_with_gradient__general, (xa, ya, xb, yb), (_XA, _YA, _XB, _YB), outputs=5
    )


def _flat_edge_area_with_gradient__general(xa, ya, xb, yb):
    # flat_edge_area_with_gradient, fixed: none (general form); 9 operations, 2 intermediates
    x0 = (1 / 2) * yb
    x1 = (1 / 2) * xb
    return x0 * xa - x1 * ya, x0, -x1, -1 / 2 * ya, (1 / 2) * xa


def flat_edge_length(
    xa: ArrayLike, ya: ArrayLike, xb: ArrayLike, yb: ArrayLike
) -> float | np.ndarray:
    r"""Length of the straight edge from a to b.

    .. math::

        l_{ab} = \sqrt{\left(- x_a + x_b\right)^{2} + \left(- y_a + y_b\right)^{2}}

    Parameters
    ----------
    xa : float or array_like
        x coordinate of end a of a flat edge.
        Domain: (-inf, inf).
    ya : float or array_like
        y coordinate of end a of a flat edge.
        Domain: (-inf, inf).
    xb : float or array_like
        x coordinate of end b of a flat edge.
        Domain: (-inf, inf).
    yb : float or array_like
        y coordinate of end b of a flat edge.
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
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    A cell's perimeter is the sum of its edges' lengths.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:flat_edge_length``

    Paper: beyond the paper: the disordered periodic vertex model (its cells' areas and perimeters).
    Derived in: derive.physics.tissue.
    """
    xa = _XA.convert(xa)
    ya = _YA.convert(ya)
    xb = _XB.convert(xb)
    yb = _YB.convert(yb)
    return _rt.evaluate(_flat_edge_length__general, (xa, ya, xb, yb), (_XA, _YA, _XB, _YB))


def _flat_edge_length__general(xa, ya, xb, yb):
    # flat_edge_length, fixed: none (general form); 3 operations, 2 intermediates
    x0 = xa - xb
    x1 = ya - yb
    return _rt.hypot(x0, x1)


def flat_edge_length_with_gradient(
    xa: ArrayLike, ya: ArrayLike, xb: ArrayLike, yb: ArrayLike
) -> tuple[float | np.ndarray, ...]:
    r"""Length of the edge ab and its gradient, in one call.

    Parameters
    ----------
    xa : float or array_like
        x coordinate of end a of a flat edge.
        Domain: (-inf, inf).
    ya : float or array_like
        y coordinate of end a of a flat edge.
        Domain: (-inf, inf).
    xb : float or array_like
        x coordinate of end b of a flat edge.
        Domain: (-inf, inf).
    yb : float or array_like
        y coordinate of end b of a flat edge.
        Domain: (-inf, inf).

    Returns
    -------
    tuple of float or ndarray
        The 5 values described above, flat_edge_length first, from one evaluation.
        Broadcast over the array arguments; a float for scalar arguments.

    Raises
    ------
    ValueError
        If an argument is outside its domain or is not finite (NaN and infinities
        are rejected, not propagated: mask them before calling), is beyond the
        double range (a long double of 1e400), or if the array arguments do not
        broadcast together. The message names the argument.
        Also where (xb - xa)**2 + (yb - ya)**2 is not > 1e-200 (an edge of zero length has
        no direction: the gradient has no limit).
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    l and (dl/dxa, dl/dya, dl/dxb, dl/dyb), as a tuple of 5.

    The gradient is the unit vector along the edge, (a - b)/l at a and (b - a)/l at b.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:flat_edge_length_with_gradient``

    Paper: beyond the paper: the disordered periodic vertex model (its cells' areas and perimeters).
    Derived in: derive.physics.tissue.
    """
    xa = _XA.convert(xa)
    ya = _YA.convert(ya)
    xb = _XB.convert(xb)
    yb = _YB.convert(yb)
    requires = (
        _rt.Check(
            lambda xa, ya, xb, yb: (-xa + xb) ** 2 + (-ya + yb) ** 2,
            (
                "xa",
                "ya",
                "xb",
                "yb",
            ),
            9.9999999999999998e-201,
            "(xb - xa)**2 + (yb - ya)**2",
            "an edge of zero length has no direction: the gradient has no limit",
        ),
    )
    return _rt.evaluate(
        _flat_edge_length_with_gradient__general,
        (xa, ya, xb, yb),
        (_XA, _YA, _XB, _YB),
        outputs=5,
        checks=requires,
    )


def _flat_edge_length_with_gradient__general(xa, ya, xb, yb):
    # flat_edge_length_with_gradient, fixed: none (general form); 15 operations, 5 intermediates
    x0 = xa - xb
    x1 = ya - yb
    x2 = -x0
    x3 = -x1
    x4 = 1 / np.sqrt(x2**2 + x3**2)
    return _rt.hypot(x0, x1), x0 * x4, x1 * x4, x2 * x4, x3 * x4


def flat_edge_length_with_hessian(
    xa: ArrayLike, ya: ArrayLike, xb: ArrayLike, yb: ArrayLike
) -> tuple[float | np.ndarray, ...]:
    r"""Length of the edge ab, its gradient and Hessian, in one call.

    Parameters
    ----------
    xa : float or array_like
        x coordinate of end a of a flat edge.
        Domain: (-inf, inf).
    ya : float or array_like
        y coordinate of end a of a flat edge.
        Domain: (-inf, inf).
    xb : float or array_like
        x coordinate of end b of a flat edge.
        Domain: (-inf, inf).
    yb : float or array_like
        y coordinate of end b of a flat edge.
        Domain: (-inf, inf).

    Returns
    -------
    tuple of float or ndarray
        The 15 values described above, flat_edge_length first, from one evaluation.
        Broadcast over the array arguments; a float for scalar arguments.

    Raises
    ------
    ValueError
        If an argument is outside its domain or is not finite (NaN and infinities
        are rejected, not propagated: mask them before calling), is beyond the
        double range (a long double of 1e400), or if the array arguments do not
        broadcast together. The message names the argument.
        Also where (xb - xa)**2 + (yb - ya)**2 is not > 1e-200 (an edge of zero length has
        no direction: the gradient has no limit).
    TypeError
        If an argument is not a real number or an array of them (a string, bytes,
        a bool, None, a complex number, a date or a duration, a numpy.matrix). The
        exception is also a ValueError.

    Notes
    -----
    l, its gradient (as flat_edge_length_with_gradient) and its second derivatives in (xa,
    ya, xb, yb), upper triangle row by row (xa xa, xa ya, xa xb, xa yb, ya ya, ya xb, ya yb,
    xb xb, xb yb, yb yb), as a tuple of 15.

    Each second derivative is a product of edge-vector components over l^3 (the projector
    orthogonal to the edge, over l), with no cancellation for an edge along an axis.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:flat_edge_length_with_hessian``

    Paper: beyond the paper: the disordered periodic vertex model (its cells' areas and perimeters).
    Derived in: derive.physics.tissue.
    """
    xa = _XA.convert(xa)
    ya = _YA.convert(ya)
    xb = _XB.convert(xb)
    yb = _YB.convert(yb)
    requires = (
        _rt.Check(
            lambda xa, ya, xb, yb: (-xa + xb) ** 2 + (-ya + yb) ** 2,
            (
                "xa",
                "ya",
                "xb",
                "yb",
            ),
            9.9999999999999998e-201,
            "(xb - xa)**2 + (yb - ya)**2",
            "an edge of zero length has no direction: the gradient has no limit",
        ),
    )
    return _rt.evaluate(
        _flat_edge_length_with_hessian__general,
        (xa, ya, xb, yb),
        (_XA, _YA, _XB, _YB),
        outputs=15,
        checks=requires,
    )


def _flat_edge_length_with_hessian__general(xa, ya, xb, yb):
    # flat_edge_length_with_hessian, fixed: none (general form); 27 operations, 11 intermediates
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
        _rt.hypot(x0, x1),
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
