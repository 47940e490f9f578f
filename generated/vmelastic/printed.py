"""vmelastic.printed: generated NumPy functions.

This file was written by `make derive` (python -m derive); do not edit it by hand.
Template: derive/emit/python/templates/module.py.jinja
Derived in: derive.physics.printed
SymPy 1.14.0
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from . import _runtime as _rt

__all__ = ["printed_pentagon_shape_index"]

# the real arguments' intervals, as the functions below check them
_CELLS = _rt.Domain("cells", lower=3.0, lower_open=False, allowed="[3, inf)")


def printed_pentagon_shape_index(cells: ArrayLike) -> float | np.ndarray:
    r"""Pentagons' critical shape index on a sphere of N cells, AS PRINTED.

    .. math::

        s_0^{\mathrm{printed}} = 3.812 \sqrt{1 - \frac{0.420698359276399 \pi
        \left(\frac{\sqrt{5}}{9} + \frac{7}{9}\right)}{N}}

    Parameters
    ----------
    cells : float or array_like
        number of cells of unit mean area on the sphere of radius sqrt(N/(4 pi)).
        Domain: [3, inf).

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
    By the paper's eq. (25), as printed: its shift is four times the first-order result (see
    ERRATA.md).

    For comparison only: a shape index (about 3.8), not the shift itself. The derived
    values: sphere_critical_shape_index (the paper's straight-edged model, corrected),
    sphere_critical_shift (its shift from s0*(5)) and sphere_geodesic_shape_index (the
    regular geodesic pentagon, which the vertex model on the sphere attains).

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:printed_pentagon_shape_index``

    Paper: section V, eq. (25) (eq:pentagonshift).
    Derived in: derive.physics.printed.
    """
    cells = _CELLS.convert(cells)
    return _rt.evaluate(_printed_pentagon_shape_index__general, (cells,), (_CELLS,))


def _printed_pentagon_shape_index__general(cells):
    # printed_pentagon_shape_index, fixed: none (general form); 5 operations, 0 intermediates
    return 3.8119999999999998 * np.sqrt(1 - 1.3563297950810678 / cells)
