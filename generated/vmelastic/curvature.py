"""vmelastic.curvature: generated NumPy functions.

This file was written by `make derive` (python -m derive); do not edit it by hand.
Template: derive/emit/python/templates/module.py.jinja
Derived in: derive.physics.curvature
SymPy 1.14.0
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from . import _runtime as _rt

__all__ = [
    "area_element",
    "curvature_shape_factor",
    "curved_area_ratio",
    "curved_critical_shape_index",
    "geodesic_area_ratio",
    "geodesic_shape_index",
    "induced_strain",
    "metric_determinant",
    "polygon_moment",
    "sphere_critical_shape_index",
    "sphere_critical_shift",
    "sphere_geodesic_shape_index",
]

# the real arguments' intervals, as the functions below check them
_CELLS = _rt.Domain("cells", lower=3.0, lower_open=False, allowed="[3, inf)")
_CURVATURE = _rt.Domain("curvature", allowed="(-inf, inf)")
_CURVATURE_AREA = _rt.Domain(
    "curvature_area",
    lower_open=True,
    upper=6.2831853071795862,
    upper_open=True,
    allowed="(pi*(2 - n), 2*pi = 6.2831853071795862)",
)
_CURVED_AREA_RATIO_SERIES = _rt.Domain(
    "kappa",
    lower=-1.0,
    upper=1.0,
    allowed="[-1, 1], where the truncated series holds (K_G R^2 at most 1: the cell no larger than the radius of curvature)",
)
_CURVED_CRITICAL_SHAPE_INDEX_SERIES = _rt.Domain(
    "kappa",
    lower=-1.0,
    upper=1.0,
    allowed="[-1, 1], where the truncated series holds (K_G R^2 at most 1: the cell no larger than the radius of curvature)",
)
_GEODESIC_AREA_RATIO_SERIES = _rt.Domain(
    "kappa",
    lower=-1.0,
    upper=1.0,
    allowed="[-1, 1], where the truncated series holds (K_G R^2 at most 1: the cell no larger than the radius of curvature; omit order for the exact form)",
)
_GEODESIC_SHAPE_INDEX_SERIES = _rt.Domain(
    "curvature_area",
    lower=-2.0,
    upper=2.0,
    allowed="[-2, 2], where the truncated series holds (K_G A at most 2 in magnitude: the cell small against the radius of curvature; omit order for the exact form)",
)
_INDUCED_STRAIN_SERIES = _rt.Domain(
    "kappa",
    lower=-1.0,
    upper=1.0,
    allowed="[-1, 1], where the truncated series holds (K_G R^2 at most 1: the cell no larger than the radius of curvature)",
)
_KAPPA = _rt.Domain(
    "kappa",
    upper=2.4674011002723395,
    upper_open=True,
    allowed="(-inf, pi**2/4 = 2.4674011002723395)",
)
_RADIUS = _rt.Domain("radius", lower=0.0, lower_open=True, allowed="(0, inf)")
_X = _rt.Domain("x", allowed="(-inf, inf)")
_Y = _rt.Domain("y", allowed="(-inf, inf)")


def area_element(
    x: ArrayLike, y: ArrayLike, curvature: ArrayLike, *, order: int = 1
) -> float | np.ndarray:
    r"""Area element of the metric in Riemann normal coordinates.

    .. math::

        \sqrt{\det g} = - \frac{K_G \left(x^{2} + y^{2}\right)}{6} + 1

    Shown (order = 1); every variant's equation is listed in the notes.

    Parameters
    ----------
    x : float or array_like
        first normal coordinate.
        Domain: (-inf, inf).
    y : float or array_like
        second normal coordinate.
        Domain: (-inf, inf).
    curvature : float or array_like
        Gaussian curvature K_G (1/length^2).
        Domain: (-inf, inf).
    order : int, default 1
        order of the series in the curvature (number of correction terms).
        Domain: integers >= 1.
        Emitted for order in [1, 2, 3, 4].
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
    sqrt(det g), a series in K_G |x|^2.

    J(r)/r = 1 - K r^2/6 + K^2 r^4/120 - ...: sin(sqrt(K) r)/(sqrt(K) r) on the sphere, sinh
    on the hyperbolic plane.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - order = 1: ``eq:vm:area_element:order1``
    - order = 2: ``eq:vm:area_element:order2``
    - order = 3: ``eq:vm:area_element:order3``
    - order = 4: ``eq:vm:area_element:order4``

    Paper: section V, A = int sqrt(det g) d^2x.
    Derived in: derive.physics.curvature.
    """
    order = _rt.integer("order", order, lower=1)
    x = _X.convert(x)
    y = _Y.convert(y)
    curvature = _CURVATURE.convert(curvature)
    series = (
        _rt.Check(
            lambda x, y, curvature: curvature * (x**2 + y**2),
            (
                "x",
                "y",
                "curvature",
            ),
            1.0,
            "curvature*(x**2 + y**2)",
            "K_G |x|^2 at most 1: the point within a radius of curvature",
            series=True,
        ),
    )
    if order == 1:
        return _rt.evaluate(
            _area_element__order1, (x, y, curvature), (_X, _Y, _CURVATURE), checks=series
        )
    if order == 2:
        return _rt.evaluate(
            _area_element__order2, (x, y, curvature), (_X, _Y, _CURVATURE), checks=series
        )
    if order == 3:
        return _rt.evaluate(
            _area_element__order3, (x, y, curvature), (_X, _Y, _CURVATURE), checks=series
        )
    if order == 4:
        return _rt.evaluate(
            _area_element__order4, (x, y, curvature), (_X, _Y, _CURVATURE), checks=series
        )
    raise ValueError(
        f"area_element: no closed form emitted for order = {order!r}; emitted: "
        f"order=1; order=2; order=3; order=4"
    )


def _area_element__order1(x, y, curvature):
    # area_element, fixed: order = 1; 6 operations, 0 intermediates
    return -1 / 6 * curvature * (x**2 + y**2) + 1


def _area_element__order2(x, y, curvature):
    # area_element, fixed: order = 2; 11 operations, 1 intermediates
    x0 = x**2 + y**2
    return (1 / 120) * curvature**2 * x0**2 - 1 / 6 * curvature * x0 + 1


def _area_element__order3(x, y, curvature):
    # area_element, fixed: order = 3; 16 operations, 1 intermediates
    x0 = x**2 + y**2
    return (
        -1 / 5040 * curvature**3 * x0**3
        + (1 / 120) * curvature**2 * x0**2
        - 1 / 6 * curvature * x0
        + 1
    )


def _area_element__order4(x, y, curvature):
    # area_element, fixed: order = 4; 21 operations, 1 intermediates
    x0 = x**2 + y**2
    return (
        (1 / 362880) * curvature**4 * x0**4
        - 1 / 5040 * curvature**3 * x0**3
        + (1 / 120) * curvature**2 * x0**2
        - 1 / 6 * curvature * x0
        + 1
    )


def curvature_shape_factor(n: int) -> float | np.ndarray:
    r"""Second moment of the regular n-gon relative to the disc's.

    .. math::

        f = \frac{\cos{\left(\frac{2 \pi}{n} \right)}}{3} + \frac{2}{3}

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
    f(n) = 2 M_1/(R^2 M_0).

    f(n) = cos^2(pi/n) (2/3 + sec^2(pi/n)/3), tending to 1 (the disc).

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:curvature_shape_factor``

    Paper: eq. (21), eq:curvedarea, f(n).
    Derived in: derive.physics.curvature.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    return _rt.evaluate(_curvature_shape_factor__general, (), (), extra=(n,))


def _curvature_shape_factor__general(n):
    # curvature_shape_factor, fixed: none (general form); 5 operations, 0 intermediates
    return (1 / 3) * np.cos(6.2831853071795862 / n) + 2 / 3


def curved_area_ratio(kappa: ArrayLike, *, n: int = 5, order: int = 1) -> float | np.ndarray:
    r"""Area of the straight-edged n-gon in normal coordinates over its flat area.

    .. math::

        A/\bar{A} = - \frac{\kappa \left(\frac{\cos{\left(\frac{2 \pi}{n} \right)}}{6} +
        \frac{1}{3}\right)}{6} + 1

    Shown (order = 1); every variant's equation is listed in the notes.

    Parameters
    ----------
    kappa : float or array_like
        dimensionless curvature K_G R_cell^2 (R_cell the circumradius); > 0 sphere, < 0
        hyperbolic plane; below (pi/2)^2, where a regular geodesic polygon fits.
        Domain: (-inf, pi**2/4 = 2.4674011002723395).
    n : int, default 5
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8]; other values use the general form.
        A scalar integer (not an array).
    order : int, default 1
        order of the series in the curvature (number of correction terms).
        Domain: integers >= 1.
        Emitted for order in [1, 2, 3, 4].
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
    A series in kappa = K_G R^2.

    Model: the flat regular polygon drawn with straight edges in Riemann normal coordinates
    about its centre (the paper's appendix B); its area is the integral of sqrt(det g).
    First order: 1 - kappa f(n)/12.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - order = 1: ``eq:vm:curved_area_ratio:order1``
    - order = 1, n = 3: ``eq:vm:curved_area_ratio:order1_n3``
    - order = 1, n = 4: ``eq:vm:curved_area_ratio:order1_n4``
    - order = 1, n = 5: ``eq:vm:curved_area_ratio:order1_n5``
    - order = 1, n = 6: ``eq:vm:curved_area_ratio:order1_n6``
    - order = 1, n = 7: ``eq:vm:curved_area_ratio:order1_n7``
    - order = 1, n = 8: ``eq:vm:curved_area_ratio:order1_n8``
    - order = 2: ``eq:vm:curved_area_ratio:order2``
    - order = 2, n = 3: ``eq:vm:curved_area_ratio:order2_n3``
    - order = 2, n = 4: ``eq:vm:curved_area_ratio:order2_n4``
    - order = 2, n = 5: ``eq:vm:curved_area_ratio:order2_n5``
    - order = 2, n = 6: ``eq:vm:curved_area_ratio:order2_n6``
    - order = 2, n = 7: ``eq:vm:curved_area_ratio:order2_n7``
    - order = 2, n = 8: ``eq:vm:curved_area_ratio:order2_n8``
    - order = 3: ``eq:vm:curved_area_ratio:order3``
    - order = 3, n = 3: ``eq:vm:curved_area_ratio:order3_n3``
    - order = 3, n = 4: ``eq:vm:curved_area_ratio:order3_n4``
    - order = 3, n = 5: ``eq:vm:curved_area_ratio:order3_n5``
    - order = 3, n = 6: ``eq:vm:curved_area_ratio:order3_n6``
    - order = 3, n = 7: ``eq:vm:curved_area_ratio:order3_n7``
    - order = 3, n = 8: ``eq:vm:curved_area_ratio:order3_n8``
    - order = 4: ``eq:vm:curved_area_ratio:order4``
    - order = 4, n = 3: ``eq:vm:curved_area_ratio:order4_n3``
    - order = 4, n = 4: ``eq:vm:curved_area_ratio:order4_n4``
    - order = 4, n = 5: ``eq:vm:curved_area_ratio:order4_n5``
    - order = 4, n = 6: ``eq:vm:curved_area_ratio:order4_n6``
    - order = 4, n = 7: ``eq:vm:curved_area_ratio:order4_n7``
    - order = 4, n = 8: ``eq:vm:curved_area_ratio:order4_n8``

    Paper: eq. (21), eq:curvedarea (see ERRATA.md).
    Derived in: derive.physics.curvature.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    order = _rt.integer("order", order, lower=1)
    kappa = _KAPPA.convert(kappa)
    if order == 1 and n == 3:
        return _rt.evaluate(_curved_area_ratio__order1_n3, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 1 and n == 4:
        return _rt.evaluate(_curved_area_ratio__order1_n4, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 1 and n == 5:
        return _rt.evaluate(_curved_area_ratio__order1_n5, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 1 and n == 6:
        return _rt.evaluate(_curved_area_ratio__order1_n6, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 1 and n == 7:
        return _rt.evaluate(_curved_area_ratio__order1_n7, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 1 and n == 8:
        return _rt.evaluate(_curved_area_ratio__order1_n8, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 2 and n == 3:
        return _rt.evaluate(_curved_area_ratio__order2_n3, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 2 and n == 4:
        return _rt.evaluate(_curved_area_ratio__order2_n4, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 2 and n == 5:
        return _rt.evaluate(_curved_area_ratio__order2_n5, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 2 and n == 6:
        return _rt.evaluate(_curved_area_ratio__order2_n6, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 2 and n == 7:
        return _rt.evaluate(_curved_area_ratio__order2_n7, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 2 and n == 8:
        return _rt.evaluate(_curved_area_ratio__order2_n8, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 3 and n == 3:
        return _rt.evaluate(_curved_area_ratio__order3_n3, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 3 and n == 4:
        return _rt.evaluate(_curved_area_ratio__order3_n4, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 3 and n == 5:
        return _rt.evaluate(_curved_area_ratio__order3_n5, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 3 and n == 6:
        return _rt.evaluate(_curved_area_ratio__order3_n6, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 3 and n == 7:
        return _rt.evaluate(_curved_area_ratio__order3_n7, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 3 and n == 8:
        return _rt.evaluate(_curved_area_ratio__order3_n8, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 4 and n == 3:
        return _rt.evaluate(_curved_area_ratio__order4_n3, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 4 and n == 4:
        return _rt.evaluate(_curved_area_ratio__order4_n4, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 4 and n == 5:
        return _rt.evaluate(_curved_area_ratio__order4_n5, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 4 and n == 6:
        return _rt.evaluate(_curved_area_ratio__order4_n6, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 4 and n == 7:
        return _rt.evaluate(_curved_area_ratio__order4_n7, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 4 and n == 8:
        return _rt.evaluate(_curved_area_ratio__order4_n8, (kappa,), (_CURVED_AREA_RATIO_SERIES,))
    if order == 1:
        return _rt.evaluate(
            _curved_area_ratio__order1, (kappa,), (_CURVED_AREA_RATIO_SERIES,), extra=(n,)
        )
    if order == 2:
        return _rt.evaluate(
            _curved_area_ratio__order2, (kappa,), (_CURVED_AREA_RATIO_SERIES,), extra=(n,)
        )
    if order == 3:
        return _rt.evaluate(
            _curved_area_ratio__order3, (kappa,), (_CURVED_AREA_RATIO_SERIES,), extra=(n,)
        )
    if order == 4:
        return _rt.evaluate(
            _curved_area_ratio__order4, (kappa,), (_CURVED_AREA_RATIO_SERIES,), extra=(n,)
        )
    raise ValueError(
        f"curved_area_ratio: no closed form emitted for n = {n!r}, order = "
        f"{order!r}; emitted: order=1; order=1, n=3; order=1, n=4; order=1, n=5; "
        f"order=1, n=6; order=1, n=7; order=1, n=8; order=2; order=2, n=3; "
        f"order=2, n=4; order=2, n=5; order=2, n=6; order=2, n=7; order=2, n=8; "
        f"order=3; order=3, n=3; order=3, n=4; order=3, n=5; order=3, n=6; "
        f"order=3, n=7; order=3, n=8; order=4; order=4, n=3; order=4, n=4; "
        f"order=4, n=5; order=4, n=6; order=4, n=7; order=4, n=8"
    )


def _curved_area_ratio__order1(kappa, n):
    # curved_area_ratio, fixed: order = 1; 8 operations, 0 intermediates
    return -1 / 6 * kappa * ((1 / 6) * np.cos(6.2831853071795862 / n) + 1 / 3) + 1


def _curved_area_ratio__order1_n3(kappa):
    # curved_area_ratio, fixed: order = 1, n = 3; 2 operations, 0 intermediates
    return 1 - 1 / 24 * kappa


def _curved_area_ratio__order1_n4(kappa):
    # curved_area_ratio, fixed: order = 1, n = 4; 2 operations, 0 intermediates
    return 1 - 1 / 18 * kappa


def _curved_area_ratio__order1_n5(kappa):
    # curved_area_ratio, fixed: order = 1, n = 5; 2 operations, 0 intermediates
    return 1 - 0.064139360954859656 * kappa


def _curved_area_ratio__order1_n6(kappa):
    # curved_area_ratio, fixed: order = 1, n = 6; 3 operations, 0 intermediates
    return 1 - 5 / 72 * kappa


def _curved_area_ratio__order1_n7(kappa):
    # curved_area_ratio, fixed: order = 1, n = 7; 2 operations, 0 intermediates
    return 1 - 0.072874716718298149 * kappa


def _curved_area_ratio__order1_n8(kappa):
    # curved_area_ratio, fixed: order = 1, n = 8; 2 operations, 0 intermediates
    return 1 - 0.075197410588515215 * kappa


def _curved_area_ratio__order2(kappa, n):
    # curved_area_ratio, fixed: order = 2; 24 operations, 2 intermediates
    x0 = 1 / (n)
    x1 = np.sin(3.1415926535897931 * x0)
    return (
        (1 / 120) * kappa**2 * ((8 / 45) * x1**4 - 4 / 9 * x1**2 + 1 / 3)
        - 1 / 6 * kappa * ((1 / 6) * np.cos(6.2831853071795862 * x0) + 1 / 3)
        + 1
    )


def _curved_area_ratio__order2_n3(kappa):
    # curved_area_ratio, fixed: order = 2, n = 3; 5 operations, 0 intermediates
    return (1 / 1200) * kappa**2 - 1 / 24 * kappa + 1


def _curved_area_ratio__order2_n4(kappa):
    # curved_area_ratio, fixed: order = 2, n = 4; 6 operations, 0 intermediates
    return (7 / 5400) * kappa**2 - 1 / 18 * kappa + 1


def _curved_area_ratio__order2_n5(kappa):
    # curved_area_ratio, fixed: order = 2, n = 5; 5 operations, 0 intermediates
    return 0.0016750157355323587 * kappa**2 - 0.064139360954859656 * kappa + 1


def _curved_area_ratio__order2_n6(kappa):
    # curved_area_ratio, fixed: order = 2, n = 6; 7 operations, 0 intermediates
    return (7 / 3600) * kappa**2 - 5 / 72 * kappa + 1


def _curved_area_ratio__order2_n7(kappa):
    # curved_area_ratio, fixed: order = 2, n = 7; 5 operations, 0 intermediates
    return 0.0021330403476289049 * kappa**2 - 0.072874716718298149 * kappa + 1


def _curved_area_ratio__order2_n8(kappa):
    # curved_area_ratio, fixed: order = 2, n = 8; 5 operations, 0 intermediates
    return 0.0022671556827998677 * kappa**2 - 0.075197410588515215 * kappa + 1


def _curved_area_ratio__order3(kappa, n):
    # curved_area_ratio, fixed: order = 3; 42 operations, 4 intermediates
    x0 = 1 / (n)
    x1 = 3.1415926535897931 * x0
    x2 = np.sin(x1)
    x3 = np.cos(x1)
    return (
        -1
        / 5040
        * kappa**3
        * ((1 / 28) * x2**6 + (3 / 20) * x3**6 - 1 / 20 * x3**4 + (3 / 20) * x3**2)
        + (1 / 120) * kappa**2 * ((8 / 45) * x2**4 - 4 / 9 * x2**2 + 1 / 3)
        - 1 / 6 * kappa * ((1 / 6) * np.cos(6.2831853071795862 * x0) + 1 / 3)
        + 1
    )


def _curved_area_ratio__order3_n3(kappa):
    # curved_area_ratio, fixed: order = 3, n = 3; 9 operations, 0 intermediates
    return -29 / 2822400 * kappa**3 + (1 / 1200) * kappa**2 - 1 / 24 * kappa + 1


def _curved_area_ratio__order3_n4(kappa):
    # curved_area_ratio, fixed: order = 3, n = 4; 9 operations, 0 intermediates
    return -1 / 58800 * kappa**3 + (7 / 5400) * kappa**2 - 1 / 18 * kappa + 1


def _curved_area_ratio__order3_n5(kappa):
    # curved_area_ratio, fixed: order = 3, n = 5; 8 operations, 0 intermediates
    return (
        -2.3866454001912519e-05 * kappa**3
        + 0.0016750157355323587 * kappa**2
        - 0.064139360954859656 * kappa
        + 1
    )


def _curved_area_ratio__order3_n6(kappa):
    # curved_area_ratio, fixed: order = 3, n = 6; 11 operations, 0 intermediates
    return -83 / 2822400 * kappa**3 + (7 / 3600) * kappa**2 - 5 / 72 * kappa + 1


def _curved_area_ratio__order3_n7(kappa):
    # curved_area_ratio, fixed: order = 3, n = 7; 8 operations, 0 intermediates
    return (
        -3.3588483499397912e-05 * kappa**3
        + 0.0021330403476289049 * kappa**2
        - 0.072874716718298149 * kappa
        + 1
    )


def _curved_area_ratio__order3_n8(kappa):
    # curved_area_ratio, fixed: order = 3, n = 8; 8 operations, 0 intermediates
    return (
        -3.6705633413565287e-05 * kappa**3
        + 0.0022671556827998677 * kappa**2
        - 0.075197410588515215 * kappa
        + 1
    )


def _curved_area_ratio__order4(kappa, n):
    # curved_area_ratio, fixed: order = 4; 64 operations, 6 intermediates
    x0 = 1 / (n)
    x1 = 6.2831853071795862 * x0
    x2 = 3.1415926535897931 * x0
    x3 = np.sin(x2)
    x4 = np.cos(x2)
    x5 = np.tan(x2)
    return (
        (1 / 285768000)
        * kappa**4
        * x4**10
        * x5
        * (35 * x5**8 + 180 * x5**6 + 378 * x5**4 + 420 * x5**2 + 315)
        / np.sin(x1)
        - 1
        / 5040
        * kappa**3
        * ((1 / 28) * x3**6 + (3 / 20) * x4**6 - 1 / 20 * x4**4 + (3 / 20) * x4**2)
        + (1 / 120) * kappa**2 * ((8 / 45) * x3**4 - 4 / 9 * x3**2 + 1 / 3)
        - 1 / 6 * kappa * ((1 / 6) * np.cos(x1) + 1 / 3)
        + 1
    )


def _curved_area_ratio__order4_n3(kappa):
    # curved_area_ratio, fixed: order = 4, n = 3; 13 operations, 0 intermediates
    return (
        (11 / 127008000) * kappa**4
        - 29 / 2822400 * kappa**3
        + (1 / 1200) * kappa**2
        - 1 / 24 * kappa
        + 1
    )


def _curved_area_ratio__order4_n4(kappa):
    # curved_area_ratio, fixed: order = 4, n = 4; 13 operations, 0 intermediates
    return (
        (83 / 571536000) * kappa**4
        - 1 / 58800 * kappa**3
        + (7 / 5400) * kappa**2
        - 1 / 18 * kappa
        + 1
    )


def _curved_area_ratio__order4_n5(kappa):
    # curved_area_ratio, fixed: order = 4, n = 5; 11 operations, 0 intermediates
    return (
        2.1551796313464254e-07 * kappa**4
        - 2.3866454001912519e-05 * kappa**3
        + 0.0016750157355323587 * kappa**2
        - 0.064139360954859656 * kappa
        + 1
    )


def _curved_area_ratio__order4_n6(kappa):
    # curved_area_ratio, fixed: order = 4, n = 6; 15 operations, 0 intermediates
    return (
        (319 / 1143072000) * kappa**4
        - 83 / 2822400 * kappa**3
        + (7 / 3600) * kappa**2
        - 5 / 72 * kappa
        + 1
    )


def _curved_area_ratio__order4_n7(kappa):
    # curved_area_ratio, fixed: order = 4, n = 7; 11 operations, 0 intermediates
    return (
        3.3052520529366178e-07 * kappa**4
        - 3.3588483499397912e-05 * kappa**3
        + 0.0021330403476289049 * kappa**2
        - 0.072874716718298149 * kappa
        + 1
    )


def _curved_area_ratio__order4_n8(kappa):
    # curved_area_ratio, fixed: order = 4, n = 8; 11 operations, 0 intermediates
    return (
        3.7067273757451095e-07 * kappa**4
        - 3.6705633413565287e-05 * kappa**3
        + 0.0022671556827998677 * kappa**2
        - 0.075197410588515215 * kappa
        + 1
    )


def curved_critical_shape_index(
    kappa: ArrayLike, *, n: int = 5, order: int = 1
) -> float | np.ndarray:
    r"""Critical shape index shifted by curvature.

    .. math::

        s_0^{\mathrm{critical}} = 2 \sqrt{n} \sqrt{- \frac{\kappa
        \left(\frac{\cos{\left(\frac{2 \pi}{n} \right)}}{6} + \frac{1}{3}\right)}{6} + 1}
        \sqrt{\tan{\left(\frac{\pi}{n} \right)}}

    Shown (order = 1); every variant's equation is listed in the notes.

    Parameters
    ----------
    kappa : float or array_like
        dimensionless curvature K_G R_cell^2 (R_cell the circumradius); > 0 sphere, < 0
        hyperbolic plane; below (pi/2)^2, where a regular geodesic polygon fits.
        Domain: (-inf, pi**2/4 = 2.4674011002723395).
    n : int, default 5
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8]; other values use the general form.
        A scalar integer (not an array).
    order : int, default 1
        order of the series in the curvature (number of correction terms).
        Domain: integers >= 1.
        Emitted for order in [1, 2, 3, 4].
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
    s0*(n) (1 + eps_R), ell = 1.

    Model: the flat regular polygon drawn with straight edges in Riemann normal coordinates
    about its centre (the paper's appendix B); its area is the integral of sqrt(det g).

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - order = 1: ``eq:vm:curved_critical_shape_index:order1``
    - order = 1, n = 3: ``eq:vm:curved_critical_shape_index:order1_n3``
    - order = 1, n = 4: ``eq:vm:curved_critical_shape_index:order1_n4``
    - order = 1, n = 5: ``eq:vm:curved_critical_shape_index:order1_n5``
    - order = 1, n = 6: ``eq:vm:curved_critical_shape_index:order1_n6``
    - order = 1, n = 7: ``eq:vm:curved_critical_shape_index:order1_n7``
    - order = 1, n = 8: ``eq:vm:curved_critical_shape_index:order1_n8``
    - order = 2: ``eq:vm:curved_critical_shape_index:order2``
    - order = 2, n = 3: ``eq:vm:curved_critical_shape_index:order2_n3``
    - order = 2, n = 4: ``eq:vm:curved_critical_shape_index:order2_n4``
    - order = 2, n = 5: ``eq:vm:curved_critical_shape_index:order2_n5``
    - order = 2, n = 6: ``eq:vm:curved_critical_shape_index:order2_n6``
    - order = 2, n = 7: ``eq:vm:curved_critical_shape_index:order2_n7``
    - order = 2, n = 8: ``eq:vm:curved_critical_shape_index:order2_n8``
    - order = 3: ``eq:vm:curved_critical_shape_index:order3``
    - order = 3, n = 3: ``eq:vm:curved_critical_shape_index:order3_n3``
    - order = 3, n = 4: ``eq:vm:curved_critical_shape_index:order3_n4``
    - order = 3, n = 5: ``eq:vm:curved_critical_shape_index:order3_n5``
    - order = 3, n = 6: ``eq:vm:curved_critical_shape_index:order3_n6``
    - order = 3, n = 7: ``eq:vm:curved_critical_shape_index:order3_n7``
    - order = 3, n = 8: ``eq:vm:curved_critical_shape_index:order3_n8``
    - order = 4: ``eq:vm:curved_critical_shape_index:order4``
    - order = 4, n = 3: ``eq:vm:curved_critical_shape_index:order4_n3``
    - order = 4, n = 4: ``eq:vm:curved_critical_shape_index:order4_n4``
    - order = 4, n = 5: ``eq:vm:curved_critical_shape_index:order4_n5``
    - order = 4, n = 6: ``eq:vm:curved_critical_shape_index:order4_n6``
    - order = 4, n = 7: ``eq:vm:curved_critical_shape_index:order4_n7``
    - order = 4, n = 8: ``eq:vm:curved_critical_shape_index:order4_n8``

    Paper: eq. (23), the shifted critical shape index.
    Derived in: derive.physics.curvature.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    order = _rt.integer("order", order, lower=1)
    kappa = _KAPPA.convert(kappa)
    if order == 1 and n == 3:
        return _rt.evaluate(
            _curved_critical_shape_index__order1_n3,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 1 and n == 4:
        return _rt.evaluate(
            _curved_critical_shape_index__order1_n4,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 1 and n == 5:
        return _rt.evaluate(
            _curved_critical_shape_index__order1_n5,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 1 and n == 6:
        return _rt.evaluate(
            _curved_critical_shape_index__order1_n6,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 1 and n == 7:
        return _rt.evaluate(
            _curved_critical_shape_index__order1_n7,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 1 and n == 8:
        return _rt.evaluate(
            _curved_critical_shape_index__order1_n8,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 2 and n == 3:
        return _rt.evaluate(
            _curved_critical_shape_index__order2_n3,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 2 and n == 4:
        return _rt.evaluate(
            _curved_critical_shape_index__order2_n4,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 2 and n == 5:
        return _rt.evaluate(
            _curved_critical_shape_index__order2_n5,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 2 and n == 6:
        return _rt.evaluate(
            _curved_critical_shape_index__order2_n6,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 2 and n == 7:
        return _rt.evaluate(
            _curved_critical_shape_index__order2_n7,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 2 and n == 8:
        return _rt.evaluate(
            _curved_critical_shape_index__order2_n8,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 3 and n == 3:
        return _rt.evaluate(
            _curved_critical_shape_index__order3_n3,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 3 and n == 4:
        return _rt.evaluate(
            _curved_critical_shape_index__order3_n4,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 3 and n == 5:
        return _rt.evaluate(
            _curved_critical_shape_index__order3_n5,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 3 and n == 6:
        return _rt.evaluate(
            _curved_critical_shape_index__order3_n6,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 3 and n == 7:
        return _rt.evaluate(
            _curved_critical_shape_index__order3_n7,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 3 and n == 8:
        return _rt.evaluate(
            _curved_critical_shape_index__order3_n8,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 4 and n == 3:
        return _rt.evaluate(
            _curved_critical_shape_index__order4_n3,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 4 and n == 4:
        return _rt.evaluate(
            _curved_critical_shape_index__order4_n4,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 4 and n == 5:
        return _rt.evaluate(
            _curved_critical_shape_index__order4_n5,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 4 and n == 6:
        return _rt.evaluate(
            _curved_critical_shape_index__order4_n6,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 4 and n == 7:
        return _rt.evaluate(
            _curved_critical_shape_index__order4_n7,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 4 and n == 8:
        return _rt.evaluate(
            _curved_critical_shape_index__order4_n8,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
        )
    if order == 1:
        return _rt.evaluate(
            _curved_critical_shape_index__order1,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
            extra=(n,),
        )
    if order == 2:
        return _rt.evaluate(
            _curved_critical_shape_index__order2,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
            extra=(n,),
        )
    if order == 3:
        return _rt.evaluate(
            _curved_critical_shape_index__order3,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
            extra=(n,),
        )
    if order == 4:
        return _rt.evaluate(
            _curved_critical_shape_index__order4,
            (kappa,),
            (_CURVED_CRITICAL_SHAPE_INDEX_SERIES,),
            extra=(n,),
        )
    raise ValueError(
        f"curved_critical_shape_index: no closed form emitted for n = {n!r}, order"
        f" = {order!r}; emitted: order=1; order=1, n=3; order=1, n=4; order=1, "
        f"n=5; order=1, n=6; order=1, n=7; order=1, n=8; order=2; order=2, n=3; "
        f"order=2, n=4; order=2, n=5; order=2, n=6; order=2, n=7; order=2, n=8; "
        f"order=3; order=3, n=3; order=3, n=4; order=3, n=5; order=3, n=6; "
        f"order=3, n=7; order=3, n=8; order=4; order=4, n=3; order=4, n=4; "
        f"order=4, n=5; order=4, n=6; order=4, n=7; order=4, n=8"
    )


def _curved_critical_shape_index__order1(kappa, n):
    # curved_critical_shape_index, fixed: order = 1; 20 operations, 1 intermediates
    x0 = 1 / (n)
    return (
        2
        * np.sqrt(n)
        * np.sqrt(-1 / 6 * kappa * ((1 / 6) * np.cos(6.2831853071795862 * x0) + 1 / 3) + 1)
        * np.sqrt(np.tan(3.1415926535897931 * x0))
    )


def _curved_critical_shape_index__order1_n3(kappa):
    # curved_critical_shape_index, fixed: order = 1, n = 3; 5 operations, 0 intermediates
    return 4.559014113909555 * np.sqrt(1 - 1 / 24 * kappa)


def _curved_critical_shape_index__order1_n4(kappa):
    # curved_critical_shape_index, fixed: order = 1, n = 4; 5 operations, 0 intermediates
    return 4 * np.sqrt(1 - 1 / 18 * kappa)


def _curved_critical_shape_index__order1_n5(kappa):
    # curved_critical_shape_index, fixed: order = 1, n = 5; 5 operations, 0 intermediates
    return 3.8119352775338693 * np.sqrt(1 - 0.064139360954859656 * kappa)


def _curved_critical_shape_index__order1_n6(kappa):
    # curved_critical_shape_index, fixed: order = 1, n = 6; 6 operations, 0 intermediates
    return 3.7224194364083982 * np.sqrt(1 - 5 / 72 * kappa)


def _curved_critical_shape_index__order1_n7(kappa):
    # curved_critical_shape_index, fixed: order = 1, n = 7; 5 operations, 0 intermediates
    return 3.6720688074450352 * np.sqrt(1 - 0.072874716718298149 * kappa)


def _curved_critical_shape_index__order1_n8(kappa):
    # curved_critical_shape_index, fixed: order = 1, n = 8; 5 operations, 0 intermediates
    return 3.6407188844978187 * np.sqrt(1 - 0.075197410588515215 * kappa)


def _curved_critical_shape_index__order2(kappa, n):
    # curved_critical_shape_index, fixed: order = 2; 34 operations, 3 intermediates
    x0 = 1 / (n)
    x1 = 3.1415926535897931 * x0
    x2 = np.sin(x1)
    return (
        2
        * np.sqrt(n)
        * np.sqrt(
            (1 / 120) * kappa**2 * ((8 / 45) * x2**4 - 4 / 9 * x2**2 + 1 / 3)
            - 1 / 6 * kappa * ((1 / 6) * np.cos(6.2831853071795862 * x0) + 1 / 3)
            + 1
        )
        * np.sqrt(np.tan(x1))
    )


def _curved_critical_shape_index__order2_n3(kappa):
    # curved_critical_shape_index, fixed: order = 2, n = 3; 8 operations, 0 intermediates
    return 4.559014113909555 * np.sqrt((1 / 1200) * kappa**2 - 1 / 24 * kappa + 1)


def _curved_critical_shape_index__order2_n4(kappa):
    # curved_critical_shape_index, fixed: order = 2, n = 4; 9 operations, 0 intermediates
    return 4 * np.sqrt((7 / 5400) * kappa**2 - 1 / 18 * kappa + 1)


def _curved_critical_shape_index__order2_n5(kappa):
    # curved_critical_shape_index, fixed: order = 2, n = 5; 8 operations, 0 intermediates
    return 3.8119352775338693 * np.sqrt(
        0.0016750157355323587 * kappa**2 - 0.064139360954859656 * kappa + 1
    )


def _curved_critical_shape_index__order2_n6(kappa):
    # curved_critical_shape_index, fixed: order = 2, n = 6; 10 operations, 0 intermediates
    return 3.7224194364083982 * np.sqrt((7 / 3600) * kappa**2 - 5 / 72 * kappa + 1)


def _curved_critical_shape_index__order2_n7(kappa):
    # curved_critical_shape_index, fixed: order = 2, n = 7; 8 operations, 0 intermediates
    return 3.6720688074450352 * np.sqrt(
        0.0021330403476289049 * kappa**2 - 0.072874716718298149 * kappa + 1
    )


def _curved_critical_shape_index__order2_n8(kappa):
    # curved_critical_shape_index, fixed: order = 2, n = 8; 8 operations, 0 intermediates
    return 3.6407188844978187 * np.sqrt(
        0.0022671556827998677 * kappa**2 - 0.075197410588515215 * kappa + 1
    )


def _curved_critical_shape_index__order3(kappa, n):
    # curved_critical_shape_index, fixed: order = 3; 52 operations, 4 intermediates
    x0 = 1 / (n)
    x1 = 3.1415926535897931 * x0
    x2 = np.sin(x1)
    x3 = np.cos(x1)
    return (
        2
        * np.sqrt(n)
        * np.sqrt(
            -1
            / 5040
            * kappa**3
            * ((1 / 28) * x2**6 + (3 / 20) * x3**6 - 1 / 20 * x3**4 + (3 / 20) * x3**2)
            + (1 / 120) * kappa**2 * ((8 / 45) * x2**4 - 4 / 9 * x2**2 + 1 / 3)
            - 1 / 6 * kappa * ((1 / 6) * np.cos(6.2831853071795862 * x0) + 1 / 3)
            + 1
        )
        * np.sqrt(np.tan(x1))
    )


def _curved_critical_shape_index__order3_n3(kappa):
    # curved_critical_shape_index, fixed: order = 3, n = 3; 12 operations, 0 intermediates
    return 4.559014113909555 * np.sqrt(
        -29 / 2822400 * kappa**3 + (1 / 1200) * kappa**2 - 1 / 24 * kappa + 1
    )


def _curved_critical_shape_index__order3_n4(kappa):
    # curved_critical_shape_index, fixed: order = 3, n = 4; 12 operations, 0 intermediates
    return 4 * np.sqrt(-1 / 58800 * kappa**3 + (7 / 5400) * kappa**2 - 1 / 18 * kappa + 1)


def _curved_critical_shape_index__order3_n5(kappa):
    # curved_critical_shape_index, fixed: order = 3, n = 5; 11 operations, 0 intermediates
    return 3.8119352775338693 * np.sqrt(
        -2.3866454001912519e-05 * kappa**3
        + 0.0016750157355323587 * kappa**2
        - 0.064139360954859656 * kappa
        + 1
    )


def _curved_critical_shape_index__order3_n6(kappa):
    # curved_critical_shape_index, fixed: order = 3, n = 6; 14 operations, 0 intermediates
    return 3.7224194364083982 * np.sqrt(
        -83 / 2822400 * kappa**3 + (7 / 3600) * kappa**2 - 5 / 72 * kappa + 1
    )


def _curved_critical_shape_index__order3_n7(kappa):
    # curved_critical_shape_index, fixed: order = 3, n = 7; 11 operations, 0 intermediates
    return 3.6720688074450352 * np.sqrt(
        -3.3588483499397912e-05 * kappa**3
        + 0.0021330403476289049 * kappa**2
        - 0.072874716718298149 * kappa
        + 1
    )


def _curved_critical_shape_index__order3_n8(kappa):
    # curved_critical_shape_index, fixed: order = 3, n = 8; 11 operations, 0 intermediates
    return 3.6407188844978187 * np.sqrt(
        -3.6705633413565287e-05 * kappa**3
        + 0.0022671556827998677 * kappa**2
        - 0.075197410588515215 * kappa
        + 1
    )


def _curved_critical_shape_index__order4(kappa, n):
    # curved_critical_shape_index, fixed: order = 4; 73 operations, 6 intermediates
    x0 = 1 / (n)
    x1 = 3.1415926535897931 * x0
    x2 = np.tan(x1)
    x3 = 6.2831853071795862 * x0
    x4 = np.sin(x1)
    x5 = np.cos(x1)
    return (
        2
        * np.sqrt(n)
        * np.sqrt(x2)
        * np.sqrt(
            (1 / 285768000)
            * kappa**4
            * x2
            * x5**10
            * (35 * x2**8 + 180 * x2**6 + 378 * x2**4 + 420 * x2**2 + 315)
            / np.sin(x3)
            - 1
            / 5040
            * kappa**3
            * ((1 / 28) * x4**6 + (3 / 20) * x5**6 - 1 / 20 * x5**4 + (3 / 20) * x5**2)
            + (1 / 120) * kappa**2 * ((8 / 45) * x4**4 - 4 / 9 * x4**2 + 1 / 3)
            - 1 / 6 * kappa * ((1 / 6) * np.cos(x3) + 1 / 3)
            + 1
        )
    )


def _curved_critical_shape_index__order4_n3(kappa):
    # curved_critical_shape_index, fixed: order = 4, n = 3; 16 operations, 0 intermediates
    return 4.559014113909555 * np.sqrt(
        (11 / 127008000) * kappa**4
        - 29 / 2822400 * kappa**3
        + (1 / 1200) * kappa**2
        - 1 / 24 * kappa
        + 1
    )


def _curved_critical_shape_index__order4_n4(kappa):
    # curved_critical_shape_index, fixed: order = 4, n = 4; 16 operations, 0 intermediates
    return 4 * np.sqrt(
        (83 / 571536000) * kappa**4
        - 1 / 58800 * kappa**3
        + (7 / 5400) * kappa**2
        - 1 / 18 * kappa
        + 1
    )


def _curved_critical_shape_index__order4_n5(kappa):
    # curved_critical_shape_index, fixed: order = 4, n = 5; 14 operations, 0 intermediates
    return 3.8119352775338693 * np.sqrt(
        2.1551796313464254e-07 * kappa**4
        - 2.3866454001912519e-05 * kappa**3
        + 0.0016750157355323587 * kappa**2
        - 0.064139360954859656 * kappa
        + 1
    )


def _curved_critical_shape_index__order4_n6(kappa):
    # curved_critical_shape_index, fixed: order = 4, n = 6; 18 operations, 0 intermediates
    return 3.7224194364083982 * np.sqrt(
        (319 / 1143072000) * kappa**4
        - 83 / 2822400 * kappa**3
        + (7 / 3600) * kappa**2
        - 5 / 72 * kappa
        + 1
    )


def _curved_critical_shape_index__order4_n7(kappa):
    # curved_critical_shape_index, fixed: order = 4, n = 7; 14 operations, 0 intermediates
    return 3.6720688074450352 * np.sqrt(
        3.3052520529366178e-07 * kappa**4
        - 3.3588483499397912e-05 * kappa**3
        + 0.0021330403476289049 * kappa**2
        - 0.072874716718298149 * kappa
        + 1
    )


def _curved_critical_shape_index__order4_n8(kappa):
    # curved_critical_shape_index, fixed: order = 4, n = 8; 14 operations, 0 intermediates
    return 3.6407188844978187 * np.sqrt(
        3.7067273757451095e-07 * kappa**4
        - 3.6705633413565287e-05 * kappa**3
        + 0.0022671556827998677 * kappa**2
        - 0.075197410588515215 * kappa
        + 1
    )


def geodesic_area_ratio(
    kappa: ArrayLike, *, n: int = 5, order: int | None = None
) -> float | np.ndarray:
    r"""Area of the regular geodesic n-gon over the flat one, equal circumradius.

    .. math::

        A_{\mathrm{geo}}/\bar{A} = \begin{cases} 1 & \text{for}\: \kappa = 0 \\\frac{4
        \operatorname{atan}{\left(\frac{2 \sin^{2}{\left(\frac{\sqrt{\kappa}}{2} \right)}
        \tan{\left(\frac{\pi}{n} \right)}}{\cos{\left(\sqrt{\kappa} \right)}
        \tan^{2}{\left(\frac{\pi}{n} \right)} + 1} \right)}}{\kappa \sin{\left(\frac{2
        \pi}{n} \right)}} & \text{for}\: \kappa > 0 \\- \frac{4
        \operatorname{atan}{\left(\frac{\left(1 - e^{- \sqrt{- \kappa}}\right)^{2}
        \tan{\left(\frac{\pi}{n} \right)}}{\tan^{2}{\left(\frac{\pi}{n} \right)} + 2 e^{-
        \sqrt{- \kappa}} + e^{- 2 \sqrt{- \kappa}} \tan^{2}{\left(\frac{\pi}{n} \right)}}
        \right)}}{\kappa \sin{\left(\frac{2 \pi}{n} \right)}} & \text{otherwise} \end{cases}

    Shown (order omitted); every variant's equation is listed in the notes.

    Parameters
    ----------
    kappa : float or array_like
        dimensionless curvature K_G R_cell^2 (R_cell the circumradius); > 0 sphere, < 0
        hyperbolic plane; below (pi/2)^2, where a regular geodesic polygon fits.
        Domain: (-inf, pi**2/4 = 2.4674011002723395).
    n : int, default 5
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8]; other values use the general form.
        A scalar integer (not an array).
    order : int, default omitted
        order of the series in the curvature (number of correction terms).
        Domain: integers >= 1.
        Omitted: 0 (exact (closed form)), evaluated in closed form.
        Emitted for order in [1, 2, 3, 4].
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
    A function of kappa = K_G R^2: exact, or its series.

    Model: the regular geodesic polygon (edges are geodesics), exact by spherical or
    hyperbolic trigonometry; it differs from the straight-edged model at first order in
    kappa, because its edges bow outward (sphere) or inward (hyperbolic plane) in normal
    coordinates. Omit order for the exact closed form (angle excess, written without
    cancellation: B - B0 = arctan(2 T sin^2(c/2)/(1 + T^2 cos c)); below |kappa| = 1e-8 its
    first-order series, exact to rounding there: 1/kappa and sin^2 would leave the double
    range for subnormal kappa); order = m gives the series through kappa^m.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - order omitted: ``eq:vm:geodesic_area_ratio:orderdefault``
    - order omitted, n = 3: ``eq:vm:geodesic_area_ratio:orderdefault_n3``
    - order omitted, n = 4: ``eq:vm:geodesic_area_ratio:orderdefault_n4``
    - order omitted, n = 5: ``eq:vm:geodesic_area_ratio:orderdefault_n5``
    - order omitted, n = 6: ``eq:vm:geodesic_area_ratio:orderdefault_n6``
    - order omitted, n = 7: ``eq:vm:geodesic_area_ratio:orderdefault_n7``
    - order omitted, n = 8: ``eq:vm:geodesic_area_ratio:orderdefault_n8``
    - order = 1: ``eq:vm:geodesic_area_ratio:order1``
    - order = 1, n = 3: ``eq:vm:geodesic_area_ratio:order1_n3``
    - order = 1, n = 4: ``eq:vm:geodesic_area_ratio:order1_n4``
    - order = 1, n = 5: ``eq:vm:geodesic_area_ratio:order1_n5``
    - order = 1, n = 6: ``eq:vm:geodesic_area_ratio:order1_n6``
    - order = 1, n = 7: ``eq:vm:geodesic_area_ratio:order1_n7``
    - order = 1, n = 8: ``eq:vm:geodesic_area_ratio:order1_n8``
    - order = 2: ``eq:vm:geodesic_area_ratio:order2``
    - order = 2, n = 3: ``eq:vm:geodesic_area_ratio:order2_n3``
    - order = 2, n = 4: ``eq:vm:geodesic_area_ratio:order2_n4``
    - order = 2, n = 5: ``eq:vm:geodesic_area_ratio:order2_n5``
    - order = 2, n = 6: ``eq:vm:geodesic_area_ratio:order2_n6``
    - order = 2, n = 7: ``eq:vm:geodesic_area_ratio:order2_n7``
    - order = 2, n = 8: ``eq:vm:geodesic_area_ratio:order2_n8``
    - order = 3: ``eq:vm:geodesic_area_ratio:order3``
    - order = 3, n = 3: ``eq:vm:geodesic_area_ratio:order3_n3``
    - order = 3, n = 4: ``eq:vm:geodesic_area_ratio:order3_n4``
    - order = 3, n = 5: ``eq:vm:geodesic_area_ratio:order3_n5``
    - order = 3, n = 6: ``eq:vm:geodesic_area_ratio:order3_n6``
    - order = 3, n = 7: ``eq:vm:geodesic_area_ratio:order3_n7``
    - order = 3, n = 8: ``eq:vm:geodesic_area_ratio:order3_n8``
    - order = 4: ``eq:vm:geodesic_area_ratio:order4``
    - order = 4, n = 3: ``eq:vm:geodesic_area_ratio:order4_n3``
    - order = 4, n = 4: ``eq:vm:geodesic_area_ratio:order4_n4``
    - order = 4, n = 5: ``eq:vm:geodesic_area_ratio:order4_n5``
    - order = 4, n = 6: ``eq:vm:geodesic_area_ratio:order4_n6``
    - order = 4, n = 7: ``eq:vm:geodesic_area_ratio:order4_n7``
    - order = 4, n = 8: ``eq:vm:geodesic_area_ratio:order4_n8``

    Paper: section V (the exact geometry the expansion approximates).
    Derived in: derive.physics.curvature.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    if order is not None:
        order = _rt.integer("order", order, lower=1)
    kappa = _KAPPA.convert(kappa)
    if order is None and n == 3:
        return _rt.evaluate(_geodesic_area_ratio__orderdefault_n3, (kappa,), (_KAPPA,))
    if order is None and n == 4:
        return _rt.evaluate(_geodesic_area_ratio__orderdefault_n4, (kappa,), (_KAPPA,))
    if order is None and n == 5:
        return _rt.evaluate(_geodesic_area_ratio__orderdefault_n5, (kappa,), (_KAPPA,))
    if order is None and n == 6:
        return _rt.evaluate(_geodesic_area_ratio__orderdefault_n6, (kappa,), (_KAPPA,))
    if order is None and n == 7:
        return _rt.evaluate(_geodesic_area_ratio__orderdefault_n7, (kappa,), (_KAPPA,))
    if order is None and n == 8:
        return _rt.evaluate(_geodesic_area_ratio__orderdefault_n8, (kappa,), (_KAPPA,))
    if order is None:
        return _rt.evaluate(_geodesic_area_ratio__orderdefault, (kappa,), (_KAPPA,), extra=(n,))
    if order is None:
        order = 0.0
    if order == 1 and n == 3:
        return _rt.evaluate(
            _geodesic_area_ratio__order1_n3, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 1 and n == 4:
        return _rt.evaluate(
            _geodesic_area_ratio__order1_n4, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 1 and n == 5:
        return _rt.evaluate(
            _geodesic_area_ratio__order1_n5, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 1 and n == 6:
        return _rt.evaluate(
            _geodesic_area_ratio__order1_n6, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 1 and n == 7:
        return _rt.evaluate(
            _geodesic_area_ratio__order1_n7, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 1 and n == 8:
        return _rt.evaluate(
            _geodesic_area_ratio__order1_n8, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 2 and n == 3:
        return _rt.evaluate(
            _geodesic_area_ratio__order2_n3, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 2 and n == 4:
        return _rt.evaluate(
            _geodesic_area_ratio__order2_n4, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 2 and n == 5:
        return _rt.evaluate(
            _geodesic_area_ratio__order2_n5, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 2 and n == 6:
        return _rt.evaluate(
            _geodesic_area_ratio__order2_n6, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 2 and n == 7:
        return _rt.evaluate(
            _geodesic_area_ratio__order2_n7, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 2 and n == 8:
        return _rt.evaluate(
            _geodesic_area_ratio__order2_n8, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 3 and n == 3:
        return _rt.evaluate(
            _geodesic_area_ratio__order3_n3, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 3 and n == 4:
        return _rt.evaluate(
            _geodesic_area_ratio__order3_n4, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 3 and n == 5:
        return _rt.evaluate(
            _geodesic_area_ratio__order3_n5, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 3 and n == 6:
        return _rt.evaluate(
            _geodesic_area_ratio__order3_n6, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 3 and n == 7:
        return _rt.evaluate(
            _geodesic_area_ratio__order3_n7, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 3 and n == 8:
        return _rt.evaluate(
            _geodesic_area_ratio__order3_n8, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 4 and n == 3:
        return _rt.evaluate(
            _geodesic_area_ratio__order4_n3, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 4 and n == 4:
        return _rt.evaluate(
            _geodesic_area_ratio__order4_n4, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 4 and n == 5:
        return _rt.evaluate(
            _geodesic_area_ratio__order4_n5, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 4 and n == 6:
        return _rt.evaluate(
            _geodesic_area_ratio__order4_n6, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 4 and n == 7:
        return _rt.evaluate(
            _geodesic_area_ratio__order4_n7, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 4 and n == 8:
        return _rt.evaluate(
            _geodesic_area_ratio__order4_n8, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,)
        )
    if order == 1:
        return _rt.evaluate(
            _geodesic_area_ratio__order1, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,), extra=(n,)
        )
    if order == 2:
        return _rt.evaluate(
            _geodesic_area_ratio__order2, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,), extra=(n,)
        )
    if order == 3:
        return _rt.evaluate(
            _geodesic_area_ratio__order3, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,), extra=(n,)
        )
    if order == 4:
        return _rt.evaluate(
            _geodesic_area_ratio__order4, (kappa,), (_GEODESIC_AREA_RATIO_SERIES,), extra=(n,)
        )
    raise ValueError(
        f"geodesic_area_ratio: no closed form emitted for n = {n!r}, order = "
        f"{order!r}; emitted: order omitted; n=3 (with order omitted); n=4 (with "
        f"order omitted); n=5 (with order omitted); n=6 (with order omitted); n=7 "
        f"(with order omitted); n=8 (with order omitted); order=1; order=1, n=3; "
        f"order=1, n=4; order=1, n=5; order=1, n=6; order=1, n=7; order=1, n=8; "
        f"order=2; order=2, n=3; order=2, n=4; order=2, n=5; order=2, n=6; "
        f"order=2, n=7; order=2, n=8; order=3; order=3, n=3; order=3, n=4; "
        f"order=3, n=5; order=3, n=6; order=3, n=7; order=3, n=8; order=4; "
        f"order=4, n=3; order=4, n=4; order=4, n=5; order=4, n=6; order=4, n=7; "
        f"order=4, n=8"
    )


def _geodesic_area_ratio__orderdefault(kappa, n):
    # geodesic_area_ratio, fixed: order = default; 52 operations, 8 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _geodesic_area_ratio__orderdefault_body(kappa, n)


def _geodesic_area_ratio__orderdefault_body(kappa, n):
    x0 = 1 / (n)
    x1 = 3.1415926535897931 * x0
    x2 = np.tan(x1)
    x3 = np.sqrt(kappa)
    x4 = x2**2
    x5 = 4 / (kappa * np.sin(6.2831853071795862 * x0))
    x6 = np.sqrt(-kappa)
    x7 = -x6
    return np.where(
        np.less(abs(kappa), 1e-08),
        kappa * ((5 / 12) * np.sin(x1) ** 2 - 1 / 12 * np.cos(x1) ** 2) + 1,
        np.where(
            np.equal(kappa, 0),
            1,
            np.where(
                np.greater(kappa, 0),
                x5 * np.arctan(2 * x2 * np.sin((1 / 2) * x3) ** 2 / (x4 * np.cos(x3) + 1)),
                -x5
                * np.arctan(x2 * np.expm1(x7) ** 2 / (x4 + x4 * np.exp(-2 * x6) + 2 * np.exp(x7))),
            ),
        ),
    )


def _geodesic_area_ratio__orderdefault_n3(kappa):
    # geodesic_area_ratio, fixed: order = default, n = 3; 37 operations, 4 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _geodesic_area_ratio__orderdefault_n3_body(kappa)


def _geodesic_area_ratio__orderdefault_n3_body(kappa):
    x0 = np.sqrt(kappa)
    x1 = 4.6188021535170058 / kappa
    x2 = np.sqrt(-kappa)
    x3 = -x2
    return np.where(
        np.less(abs(kappa), 1e-08),
        (7 / 24) * kappa + 1,
        np.where(
            np.equal(kappa, 0),
            1,
            np.where(
                np.greater(kappa, 0),
                x1
                * np.arctan(3.4641016151377544 * np.sin((1 / 2) * x0) ** 2 / (3 * np.cos(x0) + 1)),
                -x1
                * np.arctan(
                    1.7320508075688772
                    * np.expm1(x3) ** 2
                    / (2 * np.exp(x3) + 3 + 3 * np.exp(-2 * x2))
                ),
            ),
        ),
    )


def _geodesic_area_ratio__orderdefault_n4(kappa):
    # geodesic_area_ratio, fixed: order = default, n = 4; 34 operations, 4 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _geodesic_area_ratio__orderdefault_n4_body(kappa)


def _geodesic_area_ratio__orderdefault_n4_body(kappa):
    x0 = np.sqrt(kappa)
    x1 = 4 / kappa
    x2 = np.sqrt(-kappa)
    x3 = -x2
    return np.where(
        np.less(abs(kappa), 1e-08),
        (1 / 6) * kappa + 1,
        np.where(
            np.equal(kappa, 0),
            1,
            np.where(
                np.greater(kappa, 0),
                x1 * np.arctan(2 * np.sin((1 / 2) * x0) ** 2 / (np.cos(x0) + 1)),
                -x1 * np.arctan(np.expm1(x3) ** 2 / (2 * np.exp(x3) + 1 + np.exp(-2 * x2))),
            ),
        ),
    )


def _geodesic_area_ratio__orderdefault_n5(kappa):
    # geodesic_area_ratio, fixed: order = default, n = 5; 36 operations, 4 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _geodesic_area_ratio__orderdefault_n5_body(kappa)


def _geodesic_area_ratio__orderdefault_n5_body(kappa):
    x0 = np.sqrt(kappa)
    x1 = 4.2058488969530687 / kappa
    x2 = np.sqrt(-kappa)
    x3 = -x2
    # hi + lo = 0.52786404500042060718 (the rounding of hi added back)
    return np.where(
        np.less(abs(kappa), 1e-08),
        0.089412418072929808 * kappa + 1,
        np.where(
            np.equal(kappa, 0),
            1,
            np.where(
                np.greater(kappa, 0),
                x1
                * np.arctan(
                    1.4530850560107218
                    * np.sin((1 / 2) * x0) ** 2
                    / (0.52786404500042061 * np.cos(x0) + 1)
                ),
                -x1
                * np.arctan(
                    0.7265425280053609
                    * np.expm1(x3) ** 2
                    / (
                        (
                            2 * np.exp(x3)
                            + 0.52786404500042061 * np.exp(-2 * x2)
                            + 0.52786404500042061
                        )
                        - 4.7599967777310729e-18
                    )
                ),
            ),
        ),
    )


def _geodesic_area_ratio__orderdefault_n6(kappa):
    # geodesic_area_ratio, fixed: order = default, n = 6; 38 operations, 4 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _geodesic_area_ratio__orderdefault_n6_body(kappa)


def _geodesic_area_ratio__orderdefault_n6_body(kappa):
    x0 = np.sqrt(kappa)
    x1 = 4.6188021535170058 / kappa
    x2 = np.sqrt(-kappa)
    x3 = -x2
    return np.where(
        np.less(abs(kappa), 1e-08),
        (1 / 24) * kappa + 1,
        np.where(
            np.equal(kappa, 0),
            1,
            np.where(
                np.greater(kappa, 0),
                x1
                * np.arctan(
                    1.1547005383792515 * np.sin((1 / 2) * x0) ** 2 / ((1 / 3) * np.cos(x0) + 1)
                ),
                -x1
                * np.arctan(
                    0.57735026918962573
                    * np.expm1(x3) ** 2
                    / (2 * np.exp(x3) + 1 / 3 + (1 / 3) * np.exp(-2 * x2))
                ),
            ),
        ),
    )


def _geodesic_area_ratio__orderdefault_n7(kappa):
    # geodesic_area_ratio, fixed: order = default, n = 7; 36 operations, 4 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _geodesic_area_ratio__orderdefault_n7_body(kappa)


def _geodesic_area_ratio__orderdefault_n7_body(kappa):
    x0 = np.sqrt(kappa)
    x1 = 5.1161920307597306 / kappa
    x2 = np.sqrt(-kappa)
    x3 = -x2
    # hi + lo = 0.23191411347961652149 (the rounding of hi added back)
    return np.where(
        np.less(abs(kappa), 1e-08),
        0.010794216201983285 * kappa + 1,
        np.where(
            np.equal(kappa, 0),
            1,
            np.where(
                np.greater(kappa, 0),
                x1
                * np.arctan(
                    0.96314923761505733
                    * np.sin((1 / 2) * x0) ** 2
                    / (0.23191411347961652 * np.cos(x0) + 1)
                ),
                -x1
                * np.arctan(
                    0.48157461880752866
                    * np.expm1(x3) ** 2
                    / (
                        (
                            2 * np.exp(x3)
                            + 0.23191411347961652 * np.exp(-2 * x2)
                            + 0.23191411347961652
                        )
                        + 3.2568332046548063e-18
                    )
                ),
            ),
        ),
    )


def _geodesic_area_ratio__orderdefault_n8(kappa):
    # geodesic_area_ratio, fixed: order = default, n = 8; 36 operations, 4 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _geodesic_area_ratio__orderdefault_n8_body(kappa)


def _geodesic_area_ratio__orderdefault_n8_body(kappa):
    x0 = np.sqrt(kappa)
    x1 = 5.6568542494923806 / kappa
    x2 = np.sqrt(-kappa)
    x3 = -x2
    # hi + lo = 0.17157287525380990240 (the rounding of hi added back)
    return np.where(
        np.less(abs(kappa), 1e-08),
        1 - 0.010110028629970215 * kappa,
        np.where(
            np.equal(kappa, 0),
            1,
            np.where(
                np.greater(kappa, 0),
                x1
                * np.arctan(
                    0.82842712474619007
                    * np.sin((1 / 2) * x0) ** 2
                    / (0.1715728752538099 * np.cos(x0) + 1)
                ),
                -x1
                * np.arctan(
                    0.41421356237309503
                    * np.expm1(x3) ** 2
                    / (
                        (2 * np.exp(x3) + 0.1715728752538099 * np.exp(-2 * x2) + 0.1715728752538099)
                        - 9.4316304034413383e-19
                    )
                ),
            ),
        ),
    )


def _geodesic_area_ratio__order1(kappa, n):
    # geodesic_area_ratio, fixed: order = 1; 11 operations, 1 intermediates
    x0 = 3.1415926535897931 / n
    return kappa * ((5 / 12) * np.sin(x0) ** 2 - 1 / 12 * np.cos(x0) ** 2) + 1


def _geodesic_area_ratio__order1_n3(kappa):
    # geodesic_area_ratio, fixed: order = 1, n = 3; 3 operations, 0 intermediates
    return (7 / 24) * kappa + 1


def _geodesic_area_ratio__order1_n4(kappa):
    # geodesic_area_ratio, fixed: order = 1, n = 4; 2 operations, 0 intermediates
    return (1 / 6) * kappa + 1


def _geodesic_area_ratio__order1_n5(kappa):
    # geodesic_area_ratio, fixed: order = 1, n = 5; 2 operations, 0 intermediates
    return 0.089412418072929808 * kappa + 1


def _geodesic_area_ratio__order1_n6(kappa):
    # geodesic_area_ratio, fixed: order = 1, n = 6; 2 operations, 0 intermediates
    return (1 / 24) * kappa + 1


def _geodesic_area_ratio__order1_n7(kappa):
    # geodesic_area_ratio, fixed: order = 1, n = 7; 2 operations, 0 intermediates
    return 0.010794216201983285 * kappa + 1


def _geodesic_area_ratio__order1_n8(kappa):
    # geodesic_area_ratio, fixed: order = 1, n = 8; 2 operations, 0 intermediates
    return 1 - 0.010110028629970215 * kappa


def _geodesic_area_ratio__order2(kappa, n):
    # geodesic_area_ratio, fixed: order = 2; 24 operations, 5 intermediates
    x0 = 3.1415926535897931 / n
    x1 = np.sin(x0)
    x2 = x1**2
    x3 = np.cos(x0)
    x4 = x3**2
    return (
        kappa**2 * ((61 / 360) * x1**4 - 29 / 180 * x2 * x4 + (1 / 360) * x3**4)
        + kappa * ((5 / 12) * x2 - 1 / 12 * x4)
        + 1
    )


def _geodesic_area_ratio__order2_n3(kappa):
    # geodesic_area_ratio, fixed: order = 2, n = 3; 7 operations, 0 intermediates
    return (47 / 720) * kappa**2 + (7 / 24) * kappa + 1


def _geodesic_area_ratio__order2_n4(kappa):
    # geodesic_area_ratio, fixed: order = 2, n = 4; 5 operations, 0 intermediates
    return (1 / 360) * kappa**2 + (1 / 6) * kappa + 1


def _geodesic_area_ratio__order2_n5(kappa):
    # geodesic_area_ratio, fixed: order = 2, n = 5; 5 operations, 0 intermediates
    return -0.015016013185757317 * kappa**2 + 0.089412418072929808 * kappa + 1


def _geodesic_area_ratio__order2_n6(kappa):
    # geodesic_area_ratio, fixed: order = 2, n = 6; 6 operations, 0 intermediates
    return -13 / 720 * kappa**2 + (1 / 24) * kappa + 1


def _geodesic_area_ratio__order2_n7(kappa):
    # geodesic_area_ratio, fixed: order = 2, n = 7; 5 operations, 0 intermediates
    return -0.016784744625296451 * kappa**2 + 0.010794216201983285 * kappa + 1


def _geodesic_area_ratio__order2_n8(kappa):
    # geodesic_area_ratio, fixed: order = 2, n = 8; 5 operations, 0 intermediates
    return -0.014481120654434515 * kappa**2 - 0.010110028629970215 * kappa + 1


def _geodesic_area_ratio__order3(kappa, n):
    # geodesic_area_ratio, fixed: order = 3; 45 operations, 7 intermediates
    x0 = 1 / (n)
    x1 = 3.1415926535897931 * x0
    x2 = np.sin(x1)
    x3 = x2**2
    x4 = np.cos(x1)
    x5 = x4**2
    x6 = np.tan(x1)
    return (
        (1 / 10080)
        * kappa**3
        * x4**8
        * x6
        * (1385 * x6**6 - 3111 * x6**4 + 543 * x6**2 - 1)
        / np.sin(6.2831853071795862 * x0)
        + kappa**2 * ((61 / 360) * x2**4 - 29 / 180 * x3 * x5 + (1 / 360) * x4**4)
        + kappa * ((5 / 12) * x3 - 1 / 12 * x5)
        + 1
    )


def _geodesic_area_ratio__order3_n3(kappa):
    # geodesic_area_ratio, fixed: order = 3, n = 3; 11 operations, 0 intermediates
    return (689 / 80640) * kappa**3 + (47 / 720) * kappa**2 + (7 / 24) * kappa + 1


def _geodesic_area_ratio__order3_n4(kappa):
    # geodesic_area_ratio, fixed: order = 3, n = 4; 9 operations, 0 intermediates
    return -37 / 5040 * kappa**3 + (1 / 360) * kappa**2 + (1 / 6) * kappa + 1


def _geodesic_area_ratio__order3_n5(kappa):
    # geodesic_area_ratio, fixed: order = 3, n = 5; 8 operations, 0 intermediates
    return (
        -0.0052502758686115104 * kappa**3
        - 0.015016013185757317 * kappa**2
        + 0.089412418072929808 * kappa
        + 1
    )


def _geodesic_area_ratio__order3_n6(kappa):
    # geodesic_area_ratio, fixed: order = 3, n = 6; 10 operations, 0 intermediates
    return -193 / 80640 * kappa**3 - 13 / 720 * kappa**2 + (1 / 24) * kappa + 1


def _geodesic_area_ratio__order3_n7(kappa):
    # geodesic_area_ratio, fixed: order = 3, n = 7; 8 operations, 0 intermediates
    return (
        -0.00066641788007801804 * kappa**3
        - 0.016784744625296451 * kappa**2
        + 0.010794216201983285 * kappa
        + 1
    )


def _geodesic_area_ratio__order3_n8(kappa):
    # geodesic_area_ratio, fixed: order = 3, n = 8; 8 operations, 0 intermediates
    return (
        0.00023381134481572597 * kappa**3
        - 0.014481120654434515 * kappa**2
        - 0.010110028629970215 * kappa
        + 1
    )


def _geodesic_area_ratio__order4(kappa, n):
    # geodesic_area_ratio, fixed: order = 4; 61 operations, 11 intermediates
    x0 = 1 / (n)
    x1 = 3.1415926535897931 * x0
    x2 = np.sin(x1)
    x3 = x2**2
    x4 = np.cos(x1)
    x5 = x4**2
    x6 = np.tan(x1)
    x7 = x6**2
    x8 = x6**4
    x9 = x6**6
    x10 = x6 / np.sin(6.2831853071795862 * x0)
    return (
        (1 / 907200)
        * kappa**4
        * x10
        * x4**10
        * (50521 * x6**8 - 4916 * x7 + 101166 * x8 - 206276 * x9 + 1)
        + (1 / 10080) * kappa**3 * x10 * x4**8 * (543 * x7 - 3111 * x8 + 1385 * x9 - 1)
        + kappa**2 * ((61 / 360) * x2**4 - 29 / 180 * x3 * x5 + (1 / 360) * x4**4)
        + kappa * ((5 / 12) * x3 - 1 / 12 * x5)
        + 1
    )


def _geodesic_area_ratio__order4_n3(kappa):
    # geodesic_area_ratio, fixed: order = 4, n = 3; 15 operations, 0 intermediates
    return (
        -649 / 518400 * kappa**4
        + (689 / 80640) * kappa**3
        + (47 / 720) * kappa**2
        + (7 / 24) * kappa
        + 1
    )


def _geodesic_area_ratio__order4_n4(kappa):
    # geodesic_area_ratio, fixed: order = 4, n = 4; 13 operations, 0 intermediates
    return (
        -3719 / 1814400 * kappa**4
        - 37 / 5040 * kappa**3
        + (1 / 360) * kappa**2
        + (1 / 6) * kappa
        + 1
    )


def _geodesic_area_ratio__order4_n5(kappa):
    # geodesic_area_ratio, fixed: order = 4, n = 5; 11 operations, 0 intermediates
    return (
        -8.3190671111484698e-05 * kappa**4
        - 0.0052502758686115104 * kappa**3
        - 0.015016013185757317 * kappa**2
        + 0.089412418072929808 * kappa
        + 1
    )


def _geodesic_area_ratio__order4_n6(kappa):
    # geodesic_area_ratio, fixed: order = 4, n = 6; 14 operations, 0 intermediates
    return (
        (1637 / 3628800) * kappa**4
        - 193 / 80640 * kappa**3
        - 13 / 720 * kappa**2
        + (1 / 24) * kappa
        + 1
    )


def _geodesic_area_ratio__order4_n7(kappa):
    # geodesic_area_ratio, fixed: order = 4, n = 7; 11 operations, 0 intermediates
    return (
        0.00044874722264160588 * kappa**4
        - 0.00066641788007801804 * kappa**3
        - 0.016784744625296451 * kappa**2
        + 0.010794216201983285 * kappa
        + 1
    )


def _geodesic_area_ratio__order4_n8(kappa):
    # geodesic_area_ratio, fixed: order = 4, n = 8; 11 operations, 0 intermediates
    return (
        0.00033278266735756049 * kappa**4
        + 0.00023381134481572597 * kappa**3
        - 0.014481120654434515 * kappa**2
        - 0.010110028629970215 * kappa
        + 1
    )


def geodesic_shape_index(
    curvature_area: ArrayLike, *, n: int = 5, order: int | None = None
) -> float | np.ndarray:
    r"""Shape index of the regular geodesic n-gon at a given curvature.

    .. math::

        s_{\mathrm{geo}} = \begin{cases} 2 \sqrt{n} \sqrt{\tan{\left(\frac{\pi}{n} \right)}}
        & \text{for}\: K_G A = 0 \\\frac{2 n \operatorname{asin}{\left(\sqrt{2}
        \sqrt{\frac{\left(1 - \frac{\left(\tan^{2}{\left(\frac{\pi}{n} \right)} + 1\right)
        \tan{\left(\frac{K_G A}{2 n} \right)}}{2 \left(\tan{\left(\frac{\pi}{n} \right)}
        \tan{\left(\frac{K_G A}{2 n} \right)} + 1\right) \tan{\left(\frac{\pi}{n}
        \right)}}\right) \tan{\left(\frac{K_G A}{2 n}
        \right)}}{\left(\tan{\left(\frac{\pi}{n} \right)} \tan{\left(\frac{K_G A}{2 n}
        \right)} + 1\right) \tan{\left(\frac{\pi}{n} \right)}}}
        \sqrt{\tan^{2}{\left(\frac{\pi}{n} \right)} + 1} \sin{\left(\frac{\pi}{n} \right)}
        \right)}}{\sqrt{K_G A}} & \text{for}\: K_G A > 0 \\\frac{2 n
        \operatorname{asinh}{\left(\sqrt{2} \sqrt{- \frac{\left(1 -
        \frac{\left(\tan^{2}{\left(\frac{\pi}{n} \right)} + 1\right) \tan{\left(\frac{K_G
        A}{2 n} \right)}}{2 \left(\tan{\left(\frac{\pi}{n} \right)} \tan{\left(\frac{K_G
        A}{2 n} \right)} + 1\right) \tan{\left(\frac{\pi}{n} \right)}}\right)
        \tan{\left(\frac{K_G A}{2 n} \right)}}{\left(\tan{\left(\frac{\pi}{n} \right)}
        \tan{\left(\frac{K_G A}{2 n} \right)} + 1\right) \tan{\left(\frac{\pi}{n} \right)}}}
        \sqrt{\tan^{2}{\left(\frac{\pi}{n} \right)} + 1} \sin{\left(\frac{\pi}{n} \right)}
        \right)}}{\sqrt{- K_G A}} & \text{otherwise} \end{cases}

    Shown (order omitted); every variant's equation is listed in the notes.

    Parameters
    ----------
    curvature_area : float or array_like
        Gaussian curvature times the cell area; a regular geodesic polygon of that area
        exists for -(n-2) pi < K_G A < 2 pi.
        Domain: (pi*(2 - n), 2*pi = 6.2831853071795862).
    n : int, default 5
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8]; other values use the general form.
        A scalar integer (not an array).
    order : int, default omitted
        order of the series in the curvature (number of correction terms).
        Domain: integers >= 1.
        Omitted: 0 (exact (closed form)), evaluated in closed form.
        Emitted for order in [1, 2, 3, 4].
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
    P/sqrt(A) with K_G A given.

    Model: the regular geodesic polygon (edges are geodesics), exact by spherical or
    hyperbolic trigonometry; it differs from the straight-edged model at first order in
    kappa, because its edges bow outward (sphere) or inward (hyperbolic plane) in normal
    coordinates. s0*(n) at K_G A = 0; below it on the sphere, above it on the hyperbolic
    plane. Closed form without cancellation for tiny K_G A (omit order; below |K_G A| = 1e-8
    its first-order series, exact to rounding there); order = m gives its series through
    (K_G A)^m.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - order omitted: ``eq:vm:geodesic_shape_index:orderdefault``
    - order omitted, n = 3: ``eq:vm:geodesic_shape_index:orderdefault_n3``
    - order omitted, n = 4: ``eq:vm:geodesic_shape_index:orderdefault_n4``
    - order omitted, n = 5: ``eq:vm:geodesic_shape_index:orderdefault_n5``
    - order omitted, n = 6: ``eq:vm:geodesic_shape_index:orderdefault_n6``
    - order omitted, n = 7: ``eq:vm:geodesic_shape_index:orderdefault_n7``
    - order omitted, n = 8: ``eq:vm:geodesic_shape_index:orderdefault_n8``
    - order = 1: ``eq:vm:geodesic_shape_index:order1``
    - order = 1, n = 3: ``eq:vm:geodesic_shape_index:order1_n3``
    - order = 1, n = 4: ``eq:vm:geodesic_shape_index:order1_n4``
    - order = 1, n = 5: ``eq:vm:geodesic_shape_index:order1_n5``
    - order = 1, n = 6: ``eq:vm:geodesic_shape_index:order1_n6``
    - order = 1, n = 7: ``eq:vm:geodesic_shape_index:order1_n7``
    - order = 1, n = 8: ``eq:vm:geodesic_shape_index:order1_n8``
    - order = 2: ``eq:vm:geodesic_shape_index:order2``
    - order = 2, n = 3: ``eq:vm:geodesic_shape_index:order2_n3``
    - order = 2, n = 4: ``eq:vm:geodesic_shape_index:order2_n4``
    - order = 2, n = 5: ``eq:vm:geodesic_shape_index:order2_n5``
    - order = 2, n = 6: ``eq:vm:geodesic_shape_index:order2_n6``
    - order = 2, n = 7: ``eq:vm:geodesic_shape_index:order2_n7``
    - order = 2, n = 8: ``eq:vm:geodesic_shape_index:order2_n8``
    - order = 3: ``eq:vm:geodesic_shape_index:order3``
    - order = 3, n = 3: ``eq:vm:geodesic_shape_index:order3_n3``
    - order = 3, n = 4: ``eq:vm:geodesic_shape_index:order3_n4``
    - order = 3, n = 5: ``eq:vm:geodesic_shape_index:order3_n5``
    - order = 3, n = 6: ``eq:vm:geodesic_shape_index:order3_n6``
    - order = 3, n = 7: ``eq:vm:geodesic_shape_index:order3_n7``
    - order = 3, n = 8: ``eq:vm:geodesic_shape_index:order3_n8``
    - order = 4: ``eq:vm:geodesic_shape_index:order4``
    - order = 4, n = 3: ``eq:vm:geodesic_shape_index:order4_n3``
    - order = 4, n = 4: ``eq:vm:geodesic_shape_index:order4_n4``
    - order = 4, n = 5: ``eq:vm:geodesic_shape_index:order4_n5``
    - order = 4, n = 6: ``eq:vm:geodesic_shape_index:order4_n6``
    - order = 4, n = 7: ``eq:vm:geodesic_shape_index:order4_n7``
    - order = 4, n = 8: ``eq:vm:geodesic_shape_index:order4_n8``

    Paper: section V (the geodesic polygon's own isoperimetric quotient).
    Derived in: derive.physics.curvature.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    if order is not None:
        order = _rt.integer("order", order, lower=1)
    curvature_area = _CURVATURE_AREA.convert(curvature_area)
    _curvature_area_lower = np.pi * (2 - n)
    _curvature_area = _CURVATURE_AREA.at(
        lower=_curvature_area_lower,
        allowed=f"(pi*(2 - n) = {_curvature_area_lower!r}, 2*pi = 6.2831853071795862)",
    )
    if order is None and n == 3:
        return _rt.evaluate(
            _geodesic_shape_index__orderdefault_n3, (curvature_area,), (_curvature_area,)
        )
    if order is None and n == 4:
        return _rt.evaluate(
            _geodesic_shape_index__orderdefault_n4, (curvature_area,), (_curvature_area,)
        )
    if order is None and n == 5:
        return _rt.evaluate(
            _geodesic_shape_index__orderdefault_n5, (curvature_area,), (_curvature_area,)
        )
    if order is None and n == 6:
        return _rt.evaluate(
            _geodesic_shape_index__orderdefault_n6, (curvature_area,), (_curvature_area,)
        )
    if order is None and n == 7:
        return _rt.evaluate(
            _geodesic_shape_index__orderdefault_n7, (curvature_area,), (_curvature_area,)
        )
    if order is None and n == 8:
        return _rt.evaluate(
            _geodesic_shape_index__orderdefault_n8, (curvature_area,), (_curvature_area,)
        )
    if order is None:
        return _rt.evaluate(
            _geodesic_shape_index__orderdefault, (curvature_area,), (_curvature_area,), extra=(n,)
        )
    if order is None:
        order = 0.0
    if order == 1 and n == 3:
        return _rt.evaluate(
            _geodesic_shape_index__order1_n3, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 1 and n == 4:
        return _rt.evaluate(
            _geodesic_shape_index__order1_n4, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 1 and n == 5:
        return _rt.evaluate(
            _geodesic_shape_index__order1_n5, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 1 and n == 6:
        return _rt.evaluate(
            _geodesic_shape_index__order1_n6, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 1 and n == 7:
        return _rt.evaluate(
            _geodesic_shape_index__order1_n7, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 1 and n == 8:
        return _rt.evaluate(
            _geodesic_shape_index__order1_n8, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 2 and n == 3:
        return _rt.evaluate(
            _geodesic_shape_index__order2_n3, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 2 and n == 4:
        return _rt.evaluate(
            _geodesic_shape_index__order2_n4, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 2 and n == 5:
        return _rt.evaluate(
            _geodesic_shape_index__order2_n5, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 2 and n == 6:
        return _rt.evaluate(
            _geodesic_shape_index__order2_n6, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 2 and n == 7:
        return _rt.evaluate(
            _geodesic_shape_index__order2_n7, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 2 and n == 8:
        return _rt.evaluate(
            _geodesic_shape_index__order2_n8, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 3 and n == 3:
        return _rt.evaluate(
            _geodesic_shape_index__order3_n3, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 3 and n == 4:
        return _rt.evaluate(
            _geodesic_shape_index__order3_n4, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 3 and n == 5:
        return _rt.evaluate(
            _geodesic_shape_index__order3_n5, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 3 and n == 6:
        return _rt.evaluate(
            _geodesic_shape_index__order3_n6, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 3 and n == 7:
        return _rt.evaluate(
            _geodesic_shape_index__order3_n7, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 3 and n == 8:
        return _rt.evaluate(
            _geodesic_shape_index__order3_n8, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 4 and n == 3:
        return _rt.evaluate(
            _geodesic_shape_index__order4_n3, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 4 and n == 4:
        return _rt.evaluate(
            _geodesic_shape_index__order4_n4, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 4 and n == 5:
        return _rt.evaluate(
            _geodesic_shape_index__order4_n5, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 4 and n == 6:
        return _rt.evaluate(
            _geodesic_shape_index__order4_n6, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 4 and n == 7:
        return _rt.evaluate(
            _geodesic_shape_index__order4_n7, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 4 and n == 8:
        return _rt.evaluate(
            _geodesic_shape_index__order4_n8, (curvature_area,), (_GEODESIC_SHAPE_INDEX_SERIES,)
        )
    if order == 1:
        return _rt.evaluate(
            _geodesic_shape_index__order1,
            (curvature_area,),
            (_GEODESIC_SHAPE_INDEX_SERIES,),
            extra=(n,),
        )
    if order == 2:
        return _rt.evaluate(
            _geodesic_shape_index__order2,
            (curvature_area,),
            (_GEODESIC_SHAPE_INDEX_SERIES,),
            extra=(n,),
        )
    if order == 3:
        return _rt.evaluate(
            _geodesic_shape_index__order3,
            (curvature_area,),
            (_GEODESIC_SHAPE_INDEX_SERIES,),
            extra=(n,),
        )
    if order == 4:
        return _rt.evaluate(
            _geodesic_shape_index__order4,
            (curvature_area,),
            (_GEODESIC_SHAPE_INDEX_SERIES,),
            extra=(n,),
        )
    raise ValueError(
        f"geodesic_shape_index: no closed form emitted for n = {n!r}, order = "
        f"{order!r}; emitted: order omitted; n=3 (with order omitted); n=4 (with "
        f"order omitted); n=5 (with order omitted); n=6 (with order omitted); n=7 "
        f"(with order omitted); n=8 (with order omitted); order=1; order=1, n=3; "
        f"order=1, n=4; order=1, n=5; order=1, n=6; order=1, n=7; order=1, n=8; "
        f"order=2; order=2, n=3; order=2, n=4; order=2, n=5; order=2, n=6; "
        f"order=2, n=7; order=2, n=8; order=3; order=3, n=3; order=3, n=4; "
        f"order=3, n=5; order=3, n=6; order=3, n=7; order=3, n=8; order=4; "
        f"order=4, n=3; order=4, n=4; order=4, n=5; order=4, n=6; order=4, n=7; "
        f"order=4, n=8"
    )


def _geodesic_shape_index__orderdefault(curvature_area, n):
    # geodesic_shape_index, fixed: order = default; 57 operations, 11 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _geodesic_shape_index__orderdefault_body(curvature_area, n)


def _geodesic_shape_index__orderdefault_body(curvature_area, n):
    x0 = np.sqrt(n)
    x1 = 1 / (n)
    x2 = 3.1415926535897931 * x1
    x3 = np.tan(x2)
    x4 = np.sqrt(x3)
    x5 = x3**2
    x6 = np.tan((1 / 2) * curvature_area * x1)
    x7 = x6 / (x3 * (x3 * x6 + 1))
    x8 = x7 * (-1 / 2 * x7 * (x5 + 1) + 1)
    x9 = 1.4142135623730951 * np.sin(x2) * _rt.hypot(1, x3)
    x10 = 2 * n
    return np.where(
        np.less(abs(curvature_area), 1e-08),
        -1 / 12 * curvature_area * (5 * x5 + 3) / (x0 * x4) + 2 * x0 * x4,
        np.where(
            np.equal(curvature_area, 0),
            2 * x0 * x4,
            np.where(
                np.greater(curvature_area, 0),
                x10 * np.arcsin(np.sqrt(x8) * x9) / np.sqrt(curvature_area),
                x10 * np.arcsinh(x9 * np.sqrt(-x8)) / np.sqrt(-curvature_area),
            ),
        ),
    )


def _geodesic_shape_index__orderdefault_n3(curvature_area):
    # geodesic_shape_index, fixed: order = default, n = 3; 31 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _geodesic_shape_index__orderdefault_n3_body(curvature_area)


def _geodesic_shape_index__orderdefault_n3_body(curvature_area):
    x0 = np.tan((1 / 6) * curvature_area)
    x1 = x0 / (1.7320508075688772 * x0 + 1)
    x2 = x1 * (1 - 1.1547005383792515 * x1)
    # hi + lo = 4.5590141139095552840 (the rounding of hi added back)
    return np.where(
        np.less(abs(curvature_area), 1e-08),
        (-0.65803700647624619 * curvature_area + 4.559014113909555) + 2.6242282493491248e-16,
        np.where(
            np.equal(curvature_area, 0),
            4.559014113909555,
            np.where(
                np.greater(curvature_area, 0),
                6 * np.arcsin(1.8612097182041991 * np.sqrt(x2)) / np.sqrt(curvature_area),
                6 * np.arcsinh(1.8612097182041991 * np.sqrt(-x2)) / np.sqrt(-curvature_area),
            ),
        ),
    )


def _geodesic_shape_index__orderdefault_n4(curvature_area):
    # geodesic_shape_index, fixed: order = default, n = 4; 32 operations, 4 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _geodesic_shape_index__orderdefault_n4_body(curvature_area)


def _geodesic_shape_index__orderdefault_n4_body(curvature_area):
    x0 = np.tan((1 / 8) * curvature_area)
    x1 = 2 * x0
    x2 = 1 / (x1 + 2)
    x3 = x0 * x2 * (-x1 * x2 + 1)
    return np.where(
        np.less(abs(curvature_area), 1e-08),
        4 - 1 / 3 * curvature_area,
        np.where(
            np.equal(curvature_area, 0),
            4,
            np.where(
                np.greater(curvature_area, 0),
                8 * np.arcsin(2 * np.sqrt(x3)) / np.sqrt(curvature_area),
                8 * np.arcsinh(2 * np.sqrt(-x3)) / np.sqrt(-curvature_area),
            ),
        ),
    )


def _geodesic_shape_index__orderdefault_n5(curvature_area):
    # geodesic_shape_index, fixed: order = default, n = 5; 31 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _geodesic_shape_index__orderdefault_n5_body(curvature_area)


def _geodesic_shape_index__orderdefault_n5_body(curvature_area):
    x0 = np.tan((1 / 10) * curvature_area)
    x1 = x0 / (0.7265425280053609 * x0 + 1)
    x2 = x1 * (1 - 1.0514622242382672 * x1)
    # hi + lo = 3.8119352775338693725 (the rounding of hi added back)
    return np.where(
        np.less(abs(curvature_area), 1e-08),
        (-0.24656418216394185 * curvature_area + 3.8119352775338693) + 7.9582328310481897e-17,
        np.where(
            np.equal(curvature_area, 0),
            3.8119352775338693,
            np.where(
                np.greater(curvature_area, 0),
                10 * np.arcsin(1.2054397770153107 * np.sqrt(x2)) / np.sqrt(curvature_area),
                10 * np.arcsinh(1.2054397770153107 * np.sqrt(-x2)) / np.sqrt(-curvature_area),
            ),
        ),
    )


def _geodesic_shape_index__orderdefault_n6(curvature_area):
    # geodesic_shape_index, fixed: order = default, n = 6; 31 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _geodesic_shape_index__orderdefault_n6_body(curvature_area)


def _geodesic_shape_index__orderdefault_n6_body(curvature_area):
    x0 = np.tan((1 / 12) * curvature_area)
    x1 = x0 / (0.57735026918962573 * x0 + 1)
    x2 = x1 * (1 - 1.1547005383792515 * x1)
    # hi + lo = 3.7224194364083983958 (the rounding of hi added back)
    return np.where(
        np.less(abs(curvature_area), 1e-08),
        (-0.20894415341013314 * curvature_area + 3.7224194364083982) + 1.6572202617912562e-16,
        np.where(
            np.equal(curvature_area, 0),
            3.7224194364083982,
            np.where(
                np.greater(curvature_area, 0),
                12 * np.arcsin(1.074569931823542 * np.sqrt(x2)) / np.sqrt(curvature_area),
                12 * np.arcsinh(1.074569931823542 * np.sqrt(-x2)) / np.sqrt(-curvature_area),
            ),
        ),
    )


def _geodesic_shape_index__orderdefault_n7(curvature_area):
    # geodesic_shape_index, fixed: order = default, n = 7; 31 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _geodesic_shape_index__orderdefault_n7_body(curvature_area)


def _geodesic_shape_index__orderdefault_n7_body(curvature_area):
    x0 = np.tan((1 / 14) * curvature_area)
    x1 = x0 / (0.48157461880752866 * x0 + 1)
    x2 = x1 * (1 - 1.2790480076899327 * x1)
    # hi + lo = 3.6720688074450350693 (the rounding of hi added back)
    return np.where(
        np.less(abs(curvature_area), 1e-08),
        (-0.18879323824963232 * curvature_area + 3.6720688074450352) - 9.6356182788849407e-17,
        np.where(
            np.equal(curvature_area, 0),
            3.6720688074450352,
            np.where(
                np.greater(curvature_area, 0),
                14 * np.arcsin(0.98140166986563526 * np.sqrt(x2)) / np.sqrt(curvature_area),
                14 * np.arcsinh(0.98140166986563526 * np.sqrt(-x2)) / np.sqrt(-curvature_area),
            ),
        ),
    )


def _geodesic_shape_index__orderdefault_n8(curvature_area):
    # geodesic_shape_index, fixed: order = default, n = 8; 31 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _geodesic_shape_index__orderdefault_n8_body(curvature_area)


def _geodesic_shape_index__orderdefault_n8_body(curvature_area):
    x0 = np.tan((1 / 16) * curvature_area)
    x1 = x0 / (0.41421356237309503 * x0 + 1)
    x2 = x1 * (1 - 1.4142135623730951 * x1)
    # hi + lo = 3.6407188844978187304 (the rounding of hi added back)
    return np.where(
        np.less(abs(curvature_area), 1e-08),
        (-0.17660726258834192 * curvature_area + 3.6407188844978187) + 6.6731278765260039e-17,
        np.where(
            np.equal(curvature_area, 0),
            3.6407188844978187,
            np.where(
                np.greater(curvature_area, 0),
                16 * np.arcsin(0.91017972112445467 * np.sqrt(x2)) / np.sqrt(curvature_area),
                16 * np.arcsinh(0.91017972112445467 * np.sqrt(-x2)) / np.sqrt(-curvature_area),
            ),
        ),
    )


def _geodesic_shape_index__order1(curvature_area, n):
    # geodesic_shape_index, fixed: order = 1; 16 operations, 3 intermediates
    x0 = np.sqrt(n)
    x1 = np.tan(3.1415926535897931 / n)
    x2 = np.sqrt(x1)
    return -1 / 12 * curvature_area * (5 * x1**2 + 3) / (x0 * x2) + 2 * x0 * x2


def _geodesic_shape_index__order1_n3(curvature_area):
    # geodesic_shape_index, fixed: order = 1, n = 3; 2 operations, 0 intermediates
    # hi + lo = 4.5590141139095552840 (the rounding of hi added back)
    return (-0.65803700647624619 * curvature_area + 4.559014113909555) + 2.6242282493491248e-16


def _geodesic_shape_index__order1_n4(curvature_area):
    # geodesic_shape_index, fixed: order = 1, n = 4; 2 operations, 0 intermediates
    return 4 - 1 / 3 * curvature_area


def _geodesic_shape_index__order1_n5(curvature_area):
    # geodesic_shape_index, fixed: order = 1, n = 5; 2 operations, 0 intermediates
    # hi + lo = 3.8119352775338693725 (the rounding of hi added back)
    return (-0.24656418216394185 * curvature_area + 3.8119352775338693) + 7.9582328310481897e-17


def _geodesic_shape_index__order1_n6(curvature_area):
    # geodesic_shape_index, fixed: order = 1, n = 6; 2 operations, 0 intermediates
    # hi + lo = 3.7224194364083983958 (the rounding of hi added back)
    return (-0.20894415341013314 * curvature_area + 3.7224194364083982) + 1.6572202617912562e-16


def _geodesic_shape_index__order1_n7(curvature_area):
    # geodesic_shape_index, fixed: order = 1, n = 7; 2 operations, 0 intermediates
    # hi + lo = 3.6720688074450350693 (the rounding of hi added back)
    return (-0.18879323824963232 * curvature_area + 3.6720688074450352) - 9.6356182788849407e-17


def _geodesic_shape_index__order1_n8(curvature_area):
    # geodesic_shape_index, fixed: order = 1, n = 8; 2 operations, 0 intermediates
    # hi + lo = 3.6407188844978187304 (the rounding of hi added back)
    return (-0.17660726258834192 * curvature_area + 3.6407188844978187) + 6.6731278765260039e-17


def _geodesic_shape_index__order2(curvature_area, n):
    # geodesic_shape_index, fixed: order = 2; 31 operations, 4 intermediates
    x0 = np.sqrt(n)
    x1 = np.tan(3.1415926535897931 / n)
    x2 = np.sqrt(x1)
    x3 = x1**2
    return (
        (1 / 960)
        * curvature_area**2
        * (129 * x1**4 + 110 * x3 - 15)
        / ((np.sqrt(n) * (n)) * (np.sqrt(x1) * (x1)))
        - 1 / 12 * curvature_area * (5 * x3 + 3) / (x0 * x2)
        + 2 * x0 * x2
    )


def _geodesic_shape_index__order2_n3(curvature_area):
    # geodesic_shape_index, fixed: order = 2, n = 3; 5 operations, 0 intermediates
    # hi + lo = 4.5590141139095552840 (the rounding of hi added back)
    return (
        0.12980526296548039 * curvature_area**2
        - 0.65803700647624619 * curvature_area
        + 4.559014113909555
    ) + 2.6242282493491248e-16


def _geodesic_shape_index__order2_n4(curvature_area):
    # geodesic_shape_index, fixed: order = 2, n = 4; 6 operations, 0 intermediates
    return (7 / 240) * curvature_area**2 - 1 / 3 * curvature_area + 4


def _geodesic_shape_index__order2_n5(curvature_area):
    # geodesic_shape_index, fixed: order = 2, n = 5; 5 operations, 0 intermediates
    # hi + lo = 3.8119352775338693725 (the rounding of hi added back)
    return (
        0.01188673029347323 * curvature_area**2
        - 0.24656418216394185 * curvature_area
        + 3.8119352775338693
    ) + 7.9582328310481897e-17


def _geodesic_shape_index__order2_n6(curvature_area):
    # geodesic_shape_index, fixed: order = 2, n = 6; 5 operations, 0 intermediates
    # hi + lo = 3.7224194364083983958 (the rounding of hi added back)
    return (
        0.0058162803693881226 * curvature_area**2
        - 0.20894415341013314 * curvature_area
        + 3.7224194364083982
    ) + 1.6572202617912562e-16


def _geodesic_shape_index__order2_n7(curvature_area):
    # geodesic_shape_index, fixed: order = 2, n = 7; 5 operations, 0 intermediates
    # hi + lo = 3.6720688074450350693 (the rounding of hi added back)
    return (
        0.0029366325801967567 * curvature_area**2
        - 0.18879323824963232 * curvature_area
        + 3.6720688074450352
    ) - 9.6356182788849407e-17


def _geodesic_shape_index__order2_n8(curvature_area):
    # geodesic_shape_index, fixed: order = 2, n = 8; 5 operations, 0 intermediates
    # hi + lo = 3.6407188844978187304 (the rounding of hi added back)
    return (
        0.0013245750089400366 * curvature_area**2
        - 0.17660726258834192 * curvature_area
        + 3.6407188844978187
    ) + 6.6731278765260039e-17


def _geodesic_shape_index__order3(curvature_area, n):
    # geodesic_shape_index, fixed: order = 3; 48 operations, 5 intermediates
    x0 = np.sqrt(n)
    x1 = np.tan(3.1415926535897931 / n)
    x2 = np.sqrt(x1)
    x3 = x1**2
    x4 = x1**4
    return (
        -1
        / 10752
        * curvature_area**3
        * (531 * x1**6 + 105 * x3 + 623 * x4 + 21)
        / ((np.sqrt(n) * (n) ** 2) * (np.sqrt(x1) * (x1) ** 2))
        + (1 / 960)
        * curvature_area**2
        * (110 * x3 + 129 * x4 - 15)
        / ((np.sqrt(n) * (n)) * (np.sqrt(x1) * (x1)))
        - 1 / 12 * curvature_area * (5 * x3 + 3) / (x0 * x2)
        + 2 * x0 * x2
    )


def _geodesic_shape_index__order3_n3(curvature_area):
    # geodesic_shape_index, fixed: order = 3, n = 3; 8 operations, 0 intermediates
    # hi + lo = 4.5590141139095552840 (the rounding of hi added back)
    return (
        -0.030646013584238761 * curvature_area**3
        + 0.12980526296548039 * curvature_area**2
        - 0.65803700647624619 * curvature_area
        + 4.559014113909555
    ) + 2.6242282493491248e-16


def _geodesic_shape_index__order3_n4(curvature_area):
    # geodesic_shape_index, fixed: order = 3, n = 4; 10 operations, 0 intermediates
    return (
        -5 / 1344 * curvature_area**3 + (7 / 240) * curvature_area**2 - 1 / 3 * curvature_area + 4
    )


def _geodesic_shape_index__order3_n5(curvature_area):
    # geodesic_shape_index, fixed: order = 3, n = 5; 8 operations, 0 intermediates
    # hi + lo = 3.8119352775338693725 (the rounding of hi added back)
    return (
        -0.0012132951551967596 * curvature_area**3
        + 0.01188673029347323 * curvature_area**2
        - 0.24656418216394185 * curvature_area
        + 3.8119352775338693
    ) + 7.9582328310481897e-17


def _geodesic_shape_index__order3_n6(curvature_area):
    # geodesic_shape_index, fixed: order = 3, n = 6; 8 operations, 0 intermediates
    # hi + lo = 3.7224194364083983958 (the rounding of hi added back)
    return (
        -0.00060334993278507128 * curvature_area**3
        + 0.0058162803693881226 * curvature_area**2
        - 0.20894415341013314 * curvature_area
        + 3.7224194364083982
    ) + 1.6572202617912562e-16


def _geodesic_shape_index__order3_n7(curvature_area):
    # geodesic_shape_index, fixed: order = 3, n = 7; 8 operations, 0 intermediates
    # hi + lo = 3.6720688074450350693 (the rounding of hi added back)
    return (
        -0.0003810487242166228 * curvature_area**3
        + 0.0029366325801967567 * curvature_area**2
        - 0.18879323824963232 * curvature_area
        + 3.6720688074450352
    ) - 9.6356182788849407e-17


def _geodesic_shape_index__order3_n8(curvature_area):
    # geodesic_shape_index, fixed: order = 3, n = 8; 8 operations, 0 intermediates
    # hi + lo = 3.6407188844978187304 (the rounding of hi added back)
    return (
        -0.00027934439824879007 * curvature_area**3
        + 0.0013245750089400366 * curvature_area**2
        - 0.17660726258834192 * curvature_area
        + 3.6407188844978187
    ) + 6.6731278765260039e-17


def _geodesic_shape_index__order4(curvature_area, n):
    # geodesic_shape_index, fixed: order = 4; 67 operations, 6 intermediates
    x0 = np.sqrt(n)
    x1 = np.tan(3.1415926535897931 / n)
    x2 = np.sqrt(x1)
    x3 = x1**2
    x4 = x1**4
    x5 = x1**6
    return (
        (1 / 737280)
        * curvature_area**4
        * (14335 * x1**8 - 540 * x3 + 6874 * x4 + 21540 * x5 - 225)
        / ((np.sqrt(n) * (n) ** 3) * (np.sqrt(x1) * (x1) ** 3))
        - 1
        / 10752
        * curvature_area**3
        * (105 * x3 + 623 * x4 + 531 * x5 + 21)
        / ((np.sqrt(n) * (n) ** 2) * (np.sqrt(x1) * (x1) ** 2))
        + (1 / 960)
        * curvature_area**2
        * (110 * x3 + 129 * x4 - 15)
        / ((np.sqrt(n) * (n)) * (np.sqrt(x1) * (x1)))
        - 1 / 12 * curvature_area * (5 * x3 + 3) / (x0 * x2)
        + 2 * x0 * x2
    )


def _geodesic_shape_index__order4_n3(curvature_area):
    # geodesic_shape_index, fixed: order = 4, n = 3; 11 operations, 0 intermediates
    # hi + lo = 4.5590141139095552840 (the rounding of hi added back)
    return (
        0.0076456267270064038 * curvature_area**4
        - 0.030646013584238761 * curvature_area**3
        + 0.12980526296548039 * curvature_area**2
        - 0.65803700647624619 * curvature_area
        + 4.559014113909555
    ) + 2.6242282493491248e-16


def _geodesic_shape_index__order4_n4(curvature_area):
    # geodesic_shape_index, fixed: order = 4, n = 4; 14 operations, 0 intermediates
    return (
        (41 / 92160) * curvature_area**4
        - 5 / 1344 * curvature_area**3
        + (7 / 240) * curvature_area**2
        - 1 / 3 * curvature_area
        + 4
    )


def _geodesic_shape_index__order4_n5(curvature_area):
    # geodesic_shape_index, fixed: order = 4, n = 5; 11 operations, 0 intermediates
    # hi + lo = 3.8119352775338693725 (the rounding of hi added back)
    return (
        8.4411945885520681e-05 * curvature_area**4
        - 0.0012132951551967596 * curvature_area**3
        + 0.01188673029347323 * curvature_area**2
        - 0.24656418216394185 * curvature_area
        + 3.8119352775338693
    ) + 7.9582328310481897e-17


def _geodesic_shape_index__order4_n6(curvature_area):
    # geodesic_shape_index, fixed: order = 4, n = 6; 11 operations, 0 intermediates
    # hi + lo = 3.7224194364083983958 (the rounding of hi added back)
    return (
        2.3377789193327056e-05 * curvature_area**4
        - 0.00060334993278507128 * curvature_area**3
        + 0.0058162803693881226 * curvature_area**2
        - 0.20894415341013314 * curvature_area
        + 3.7224194364083982
    ) + 1.6572202617912562e-16


def _geodesic_shape_index__order4_n7(curvature_area):
    # geodesic_shape_index, fixed: order = 4, n = 7; 11 operations, 0 intermediates
    # hi + lo = 3.6720688074450350693 (the rounding of hi added back)
    return (
        6.3564807772689593e-06 * curvature_area**4
        - 0.0003810487242166228 * curvature_area**3
        + 0.0029366325801967567 * curvature_area**2
        - 0.18879323824963232 * curvature_area
        + 3.6720688074450352
    ) - 9.6356182788849407e-17


def _geodesic_shape_index__order4_n8(curvature_area):
    # geodesic_shape_index, fixed: order = 4, n = 8; 11 operations, 0 intermediates
    # hi + lo = 3.6407188844978187304 (the rounding of hi added back)
    return (
        1.2112153107937269e-07 * curvature_area**4
        - 0.00027934439824879007 * curvature_area**3
        + 0.0013245750089400366 * curvature_area**2
        - 0.17660726258834192 * curvature_area
        + 3.6407188844978187
    ) + 6.6731278765260039e-17


def induced_strain(kappa: ArrayLike, *, n: int = 5, order: int = 1) -> float | np.ndarray:
    r"""Strain induced by curvature at equal circumradius.

    .. math::

        \epsilon_{\mathcal{R}} = \sqrt{- \frac{\kappa \left(\frac{\cos{\left(\frac{2 \pi}{n}
        \right)}}{6} + \frac{1}{3}\right)}{6} + 1} - 1

    Shown (order = 1); every variant's equation is listed in the notes.

    Parameters
    ----------
    kappa : float or array_like
        dimensionless curvature K_G R_cell^2 (R_cell the circumradius); > 0 sphere, < 0
        hyperbolic plane; below (pi/2)^2, where a regular geodesic polygon fits.
        Domain: (-inf, pi**2/4 = 2.4674011002723395).
    n : int, default 5
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8]; other values use the general form.
        A scalar integer (not an array).
    order : int, default 1
        order of the series in the curvature (number of correction terms).
        Domain: integers >= 1.
        Emitted for order in [1, 2, 3, 4].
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
    eps_R = sqrt(A/A_flat) - 1 at equal R.

    Model: the flat regular polygon drawn with straight edges in Riemann normal coordinates
    about its centre (the paper's appendix B); its area is the integral of sqrt(det g).
    Evaluated as y/(1 + sqrt(1 + y)), y = A/A_flat - 1, so it keeps full relative accuracy
    for tiny kappa.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - order = 1: ``eq:vm:induced_strain:order1``
    - order = 1, n = 3: ``eq:vm:induced_strain:order1_n3``
    - order = 1, n = 4: ``eq:vm:induced_strain:order1_n4``
    - order = 1, n = 5: ``eq:vm:induced_strain:order1_n5``
    - order = 1, n = 6: ``eq:vm:induced_strain:order1_n6``
    - order = 1, n = 7: ``eq:vm:induced_strain:order1_n7``
    - order = 1, n = 8: ``eq:vm:induced_strain:order1_n8``
    - order = 2: ``eq:vm:induced_strain:order2``
    - order = 2, n = 3: ``eq:vm:induced_strain:order2_n3``
    - order = 2, n = 4: ``eq:vm:induced_strain:order2_n4``
    - order = 2, n = 5: ``eq:vm:induced_strain:order2_n5``
    - order = 2, n = 6: ``eq:vm:induced_strain:order2_n6``
    - order = 2, n = 7: ``eq:vm:induced_strain:order2_n7``
    - order = 2, n = 8: ``eq:vm:induced_strain:order2_n8``
    - order = 3: ``eq:vm:induced_strain:order3``
    - order = 3, n = 3: ``eq:vm:induced_strain:order3_n3``
    - order = 3, n = 4: ``eq:vm:induced_strain:order3_n4``
    - order = 3, n = 5: ``eq:vm:induced_strain:order3_n5``
    - order = 3, n = 6: ``eq:vm:induced_strain:order3_n6``
    - order = 3, n = 7: ``eq:vm:induced_strain:order3_n7``
    - order = 3, n = 8: ``eq:vm:induced_strain:order3_n8``
    - order = 4: ``eq:vm:induced_strain:order4``
    - order = 4, n = 3: ``eq:vm:induced_strain:order4_n3``
    - order = 4, n = 4: ``eq:vm:induced_strain:order4_n4``
    - order = 4, n = 5: ``eq:vm:induced_strain:order4_n5``
    - order = 4, n = 6: ``eq:vm:induced_strain:order4_n6``
    - order = 4, n = 7: ``eq:vm:induced_strain:order4_n7``
    - order = 4, n = 8: ``eq:vm:induced_strain:order4_n8``

    Paper: eq. (22), the induced strain.
    Derived in: derive.physics.curvature.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    order = _rt.integer("order", order, lower=1)
    kappa = _KAPPA.convert(kappa)
    if order == 1 and n == 3:
        return _rt.evaluate(_induced_strain__order1_n3, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 1 and n == 4:
        return _rt.evaluate(_induced_strain__order1_n4, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 1 and n == 5:
        return _rt.evaluate(_induced_strain__order1_n5, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 1 and n == 6:
        return _rt.evaluate(_induced_strain__order1_n6, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 1 and n == 7:
        return _rt.evaluate(_induced_strain__order1_n7, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 1 and n == 8:
        return _rt.evaluate(_induced_strain__order1_n8, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 2 and n == 3:
        return _rt.evaluate(_induced_strain__order2_n3, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 2 and n == 4:
        return _rt.evaluate(_induced_strain__order2_n4, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 2 and n == 5:
        return _rt.evaluate(_induced_strain__order2_n5, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 2 and n == 6:
        return _rt.evaluate(_induced_strain__order2_n6, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 2 and n == 7:
        return _rt.evaluate(_induced_strain__order2_n7, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 2 and n == 8:
        return _rt.evaluate(_induced_strain__order2_n8, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 3 and n == 3:
        return _rt.evaluate(_induced_strain__order3_n3, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 3 and n == 4:
        return _rt.evaluate(_induced_strain__order3_n4, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 3 and n == 5:
        return _rt.evaluate(_induced_strain__order3_n5, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 3 and n == 6:
        return _rt.evaluate(_induced_strain__order3_n6, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 3 and n == 7:
        return _rt.evaluate(_induced_strain__order3_n7, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 3 and n == 8:
        return _rt.evaluate(_induced_strain__order3_n8, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 4 and n == 3:
        return _rt.evaluate(_induced_strain__order4_n3, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 4 and n == 4:
        return _rt.evaluate(_induced_strain__order4_n4, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 4 and n == 5:
        return _rt.evaluate(_induced_strain__order4_n5, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 4 and n == 6:
        return _rt.evaluate(_induced_strain__order4_n6, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 4 and n == 7:
        return _rt.evaluate(_induced_strain__order4_n7, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 4 and n == 8:
        return _rt.evaluate(_induced_strain__order4_n8, (kappa,), (_INDUCED_STRAIN_SERIES,))
    if order == 1:
        return _rt.evaluate(
            _induced_strain__order1, (kappa,), (_INDUCED_STRAIN_SERIES,), extra=(n,)
        )
    if order == 2:
        return _rt.evaluate(
            _induced_strain__order2, (kappa,), (_INDUCED_STRAIN_SERIES,), extra=(n,)
        )
    if order == 3:
        return _rt.evaluate(
            _induced_strain__order3, (kappa,), (_INDUCED_STRAIN_SERIES,), extra=(n,)
        )
    if order == 4:
        return _rt.evaluate(
            _induced_strain__order4, (kappa,), (_INDUCED_STRAIN_SERIES,), extra=(n,)
        )
    raise ValueError(
        f"induced_strain: no closed form emitted for n = {n!r}, order = {order!r};"
        f" emitted: order=1; order=1, n=3; order=1, n=4; order=1, n=5; order=1, "
        f"n=6; order=1, n=7; order=1, n=8; order=2; order=2, n=3; order=2, n=4; "
        f"order=2, n=5; order=2, n=6; order=2, n=7; order=2, n=8; order=3; "
        f"order=3, n=3; order=3, n=4; order=3, n=5; order=3, n=6; order=3, n=7; "
        f"order=3, n=8; order=4; order=4, n=3; order=4, n=4; order=4, n=5; "
        f"order=4, n=6; order=4, n=7; order=4, n=8"
    )


def _induced_strain__order1(kappa, n):
    # induced_strain, fixed: order = 1; 13 operations, 1 intermediates
    x0 = (1 / 6) * kappa * ((1 / 6) * np.cos(6.2831853071795862 / n) + 1 / 3)
    return -x0 / (np.sqrt(1 - x0) + 1)


def _induced_strain__order1_n3(kappa):
    # induced_strain, fixed: order = 1, n = 3; 7 operations, 1 intermediates
    x0 = (1 / 24) * kappa
    return -x0 / (np.sqrt(1 - x0) + 1)


def _induced_strain__order1_n4(kappa):
    # induced_strain, fixed: order = 1, n = 4; 7 operations, 1 intermediates
    x0 = (1 / 18) * kappa
    return -x0 / (np.sqrt(1 - x0) + 1)


def _induced_strain__order1_n5(kappa):
    # induced_strain, fixed: order = 1, n = 5; 7 operations, 1 intermediates
    x0 = 0.064139360954859656 * kappa
    return -x0 / (np.sqrt(1 - x0) + 1)


def _induced_strain__order1_n6(kappa):
    # induced_strain, fixed: order = 1, n = 6; 8 operations, 1 intermediates
    x0 = (5 / 72) * kappa
    return -x0 / (np.sqrt(1 - x0) + 1)


def _induced_strain__order1_n7(kappa):
    # induced_strain, fixed: order = 1, n = 7; 7 operations, 1 intermediates
    x0 = 0.072874716718298149 * kappa
    return -x0 / (np.sqrt(1 - x0) + 1)


def _induced_strain__order1_n8(kappa):
    # induced_strain, fixed: order = 1, n = 8; 7 operations, 1 intermediates
    x0 = 0.075197410588515215 * kappa
    return -x0 / (np.sqrt(1 - x0) + 1)


def _induced_strain__order2(kappa, n):
    # induced_strain, fixed: order = 2; 28 operations, 3 intermediates
    x0 = 1 / (n)
    x1 = np.sin(3.1415926535897931 * x0)
    x2 = (1 / 120) * kappa**2 * ((8 / 45) * x1**4 - 4 / 9 * x1**2 + 1 / 3) - 1 / 6 * kappa * (
        (1 / 6) * np.cos(6.2831853071795862 * x0) + 1 / 3
    )
    return x2 / (np.sqrt(x2 + 1) + 1)


def _induced_strain__order2_n3(kappa):
    # induced_strain, fixed: order = 2, n = 3; 9 operations, 1 intermediates
    x0 = (1 / 1200) * kappa**2 - 1 / 24 * kappa
    return x0 / (np.sqrt(x0 + 1) + 1)


def _induced_strain__order2_n4(kappa):
    # induced_strain, fixed: order = 2, n = 4; 10 operations, 1 intermediates
    x0 = (7 / 5400) * kappa**2 - 1 / 18 * kappa
    return x0 / (np.sqrt(x0 + 1) + 1)


def _induced_strain__order2_n5(kappa):
    # induced_strain, fixed: order = 2, n = 5; 9 operations, 1 intermediates
    x0 = 0.0016750157355323587 * kappa**2 - 0.064139360954859656 * kappa
    return x0 / (np.sqrt(x0 + 1) + 1)


def _induced_strain__order2_n6(kappa):
    # induced_strain, fixed: order = 2, n = 6; 11 operations, 1 intermediates
    x0 = (7 / 3600) * kappa**2 - 5 / 72 * kappa
    return x0 / (np.sqrt(x0 + 1) + 1)


def _induced_strain__order2_n7(kappa):
    # induced_strain, fixed: order = 2, n = 7; 9 operations, 1 intermediates
    x0 = 0.0021330403476289049 * kappa**2 - 0.072874716718298149 * kappa
    return x0 / (np.sqrt(x0 + 1) + 1)


def _induced_strain__order2_n8(kappa):
    # induced_strain, fixed: order = 2, n = 8; 9 operations, 1 intermediates
    x0 = 0.0022671556827998677 * kappa**2 - 0.075197410588515215 * kappa
    return x0 / (np.sqrt(x0 + 1) + 1)


def _induced_strain__order3(kappa, n):
    # induced_strain, fixed: order = 3; 47 operations, 5 intermediates
    x0 = 1 / (n)
    x1 = 3.1415926535897931 * x0
    x2 = np.sin(x1)
    x3 = np.cos(x1)
    x4 = (
        (1 / 5040)
        * kappa**3
        * ((1 / 28) * x2**6 + (3 / 20) * x3**6 - 1 / 20 * x3**4 + (3 / 20) * x3**2)
        - 1 / 120 * kappa**2 * ((8 / 45) * x2**4 - 4 / 9 * x2**2 + 1 / 3)
        + (1 / 6) * kappa * ((1 / 6) * np.cos(6.2831853071795862 * x0) + 1 / 3)
    )
    return -x4 / (np.sqrt(1 - x4) + 1)


def _induced_strain__order3_n3(kappa):
    # induced_strain, fixed: order = 3, n = 3; 14 operations, 1 intermediates
    x0 = (29 / 2822400) * kappa**3 - 1 / 1200 * kappa**2 + (1 / 24) * kappa
    return -x0 / (np.sqrt(1 - x0) + 1)


def _induced_strain__order3_n4(kappa):
    # induced_strain, fixed: order = 3, n = 4; 14 operations, 1 intermediates
    x0 = (1 / 58800) * kappa**3 - 7 / 5400 * kappa**2 + (1 / 18) * kappa
    return -x0 / (np.sqrt(1 - x0) + 1)


def _induced_strain__order3_n5(kappa):
    # induced_strain, fixed: order = 3, n = 5; 13 operations, 1 intermediates
    x0 = (
        2.3866454001912519e-05 * kappa**3
        - 0.0016750157355323587 * kappa**2
        + 0.064139360954859656 * kappa
    )
    return -x0 / (np.sqrt(1 - x0) + 1)


def _induced_strain__order3_n6(kappa):
    # induced_strain, fixed: order = 3, n = 6; 16 operations, 1 intermediates
    x0 = (83 / 2822400) * kappa**3 - 7 / 3600 * kappa**2 + (5 / 72) * kappa
    return -x0 / (np.sqrt(1 - x0) + 1)


def _induced_strain__order3_n7(kappa):
    # induced_strain, fixed: order = 3, n = 7; 13 operations, 1 intermediates
    x0 = (
        3.3588483499397912e-05 * kappa**3
        - 0.0021330403476289049 * kappa**2
        + 0.072874716718298149 * kappa
    )
    return -x0 / (np.sqrt(1 - x0) + 1)


def _induced_strain__order3_n8(kappa):
    # induced_strain, fixed: order = 3, n = 8; 13 operations, 1 intermediates
    x0 = (
        3.6705633413565287e-05 * kappa**3
        - 0.0022671556827998677 * kappa**2
        + 0.075197410588515215 * kappa
    )
    return -x0 / (np.sqrt(1 - x0) + 1)


def _induced_strain__order4(kappa, n):
    # induced_strain, fixed: order = 4; 68 operations, 7 intermediates
    x0 = 1 / (n)
    x1 = 6.2831853071795862 * x0
    x2 = 3.1415926535897931 * x0
    x3 = np.sin(x2)
    x4 = np.cos(x2)
    x5 = np.tan(x2)
    x6 = (
        (1 / 285768000)
        * kappa**4
        * x4**10
        * x5
        * (35 * x5**8 + 180 * x5**6 + 378 * x5**4 + 420 * x5**2 + 315)
        / np.sin(x1)
        - 1
        / 5040
        * kappa**3
        * ((1 / 28) * x3**6 + (3 / 20) * x4**6 - 1 / 20 * x4**4 + (3 / 20) * x4**2)
        + (1 / 120) * kappa**2 * ((8 / 45) * x3**4 - 4 / 9 * x3**2 + 1 / 3)
        - 1 / 6 * kappa * ((1 / 6) * np.cos(x1) + 1 / 3)
    )
    return x6 / (np.sqrt(x6 + 1) + 1)


def _induced_strain__order4_n3(kappa):
    # induced_strain, fixed: order = 4, n = 3; 17 operations, 1 intermediates
    x0 = (
        (11 / 127008000) * kappa**4
        - 29 / 2822400 * kappa**3
        + (1 / 1200) * kappa**2
        - 1 / 24 * kappa
    )
    return x0 / (np.sqrt(x0 + 1) + 1)


def _induced_strain__order4_n4(kappa):
    # induced_strain, fixed: order = 4, n = 4; 17 operations, 1 intermediates
    x0 = (83 / 571536000) * kappa**4 - 1 / 58800 * kappa**3 + (7 / 5400) * kappa**2 - 1 / 18 * kappa
    return x0 / (np.sqrt(x0 + 1) + 1)


def _induced_strain__order4_n5(kappa):
    # induced_strain, fixed: order = 4, n = 5; 15 operations, 1 intermediates
    x0 = (
        2.1551796313464254e-07 * kappa**4
        - 2.3866454001912519e-05 * kappa**3
        + 0.0016750157355323587 * kappa**2
        - 0.064139360954859656 * kappa
    )
    return x0 / (np.sqrt(x0 + 1) + 1)


def _induced_strain__order4_n6(kappa):
    # induced_strain, fixed: order = 4, n = 6; 19 operations, 1 intermediates
    x0 = (
        (319 / 1143072000) * kappa**4
        - 83 / 2822400 * kappa**3
        + (7 / 3600) * kappa**2
        - 5 / 72 * kappa
    )
    return x0 / (np.sqrt(x0 + 1) + 1)


def _induced_strain__order4_n7(kappa):
    # induced_strain, fixed: order = 4, n = 7; 15 operations, 1 intermediates
    x0 = (
        3.3052520529366178e-07 * kappa**4
        - 3.3588483499397912e-05 * kappa**3
        + 0.0021330403476289049 * kappa**2
        - 0.072874716718298149 * kappa
    )
    return x0 / (np.sqrt(x0 + 1) + 1)


def _induced_strain__order4_n8(kappa):
    # induced_strain, fixed: order = 4, n = 8; 15 operations, 1 intermediates
    x0 = (
        3.7067273757451095e-07 * kappa**4
        - 3.6705633413565287e-05 * kappa**3
        + 0.0022671556827998677 * kappa**2
        - 0.075197410588515215 * kappa
    )
    return x0 / (np.sqrt(x0 + 1) + 1)


def metric_determinant(
    x: ArrayLike, y: ArrayLike, curvature: ArrayLike, *, order: int = 1
) -> float | np.ndarray:
    r"""Determinant of the metric in Riemann normal coordinates.

    .. math::

        \det g = - \frac{K_G \left(x^{2} + y^{2}\right)}{3} + 1

    Shown (order = 1); every variant's equation is listed in the notes.

    Parameters
    ----------
    x : float or array_like
        first normal coordinate.
        Domain: (-inf, inf).
    y : float or array_like
        second normal coordinate.
        Domain: (-inf, inf).
    curvature : float or array_like
        Gaussian curvature K_G (1/length^2).
        Domain: (-inf, inf).
    order : int, default 1
        order of the series in the curvature (number of correction terms).
        Domain: integers >= 1.
        Emitted for order in [1, 2, 3, 4].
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
    det g for constant curvature, a series in K_G |x|^2.

    Derived from the Jacobi equation J'' + K_G J = 0 (geodesic deviation with the 2D
    curvature tensor); det g = (J/r)^2 exactly, sin^2(sqrt(K) r)/(K r^2) on the sphere.
    order = number of curvature corrections. Normal coordinates cover K_G |x|^2 < pi^2 on
    the sphere; the polynomial is defined everywhere.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - order = 1: ``eq:vm:metric_determinant:order1``
    - order = 2: ``eq:vm:metric_determinant:order2``
    - order = 3: ``eq:vm:metric_determinant:order3``
    - order = 4: ``eq:vm:metric_determinant:order4``

    Paper: appendix A, det(g) = 1 - R|x|^2/3 (see ERRATA.md); section V.
    Derived in: derive.physics.curvature.
    """
    order = _rt.integer("order", order, lower=1)
    x = _X.convert(x)
    y = _Y.convert(y)
    curvature = _CURVATURE.convert(curvature)
    series = (
        _rt.Check(
            lambda x, y, curvature: curvature * (x**2 + y**2),
            (
                "x",
                "y",
                "curvature",
            ),
            1.0,
            "curvature*(x**2 + y**2)",
            "K_G |x|^2 at most 1: the point within a radius of curvature",
            series=True,
        ),
    )
    if order == 1:
        return _rt.evaluate(
            _metric_determinant__order1, (x, y, curvature), (_X, _Y, _CURVATURE), checks=series
        )
    if order == 2:
        return _rt.evaluate(
            _metric_determinant__order2, (x, y, curvature), (_X, _Y, _CURVATURE), checks=series
        )
    if order == 3:
        return _rt.evaluate(
            _metric_determinant__order3, (x, y, curvature), (_X, _Y, _CURVATURE), checks=series
        )
    if order == 4:
        return _rt.evaluate(
            _metric_determinant__order4, (x, y, curvature), (_X, _Y, _CURVATURE), checks=series
        )
    raise ValueError(
        f"metric_determinant: no closed form emitted for order = {order!r}; "
        f"emitted: order=1; order=2; order=3; order=4"
    )


def _metric_determinant__order1(x, y, curvature):
    # metric_determinant, fixed: order = 1; 6 operations, 0 intermediates
    return -1 / 3 * curvature * (x**2 + y**2) + 1


def _metric_determinant__order2(x, y, curvature):
    # metric_determinant, fixed: order = 2; 12 operations, 1 intermediates
    x0 = x**2 + y**2
    return (2 / 45) * curvature**2 * x0**2 - 1 / 3 * curvature * x0 + 1


def _metric_determinant__order3(x, y, curvature):
    # metric_determinant, fixed: order = 3; 17 operations, 1 intermediates
    x0 = x**2 + y**2
    return (
        -1 / 315 * curvature**3 * x0**3
        + (2 / 45) * curvature**2 * x0**2
        - 1 / 3 * curvature * x0
        + 1
    )


def _metric_determinant__order4(x, y, curvature):
    # metric_determinant, fixed: order = 4; 23 operations, 1 intermediates
    x0 = x**2 + y**2
    return (
        (2 / 14175) * curvature**4 * x0**4
        - 1 / 315 * curvature**3 * x0**3
        + (2 / 45) * curvature**2 * x0**2
        - 1 / 3 * curvature * x0
        + 1
    )


def polygon_moment(radius: ArrayLike, n: int, *, m: int = 1) -> float | np.ndarray:
    r"""Moment of the radius's power 2m over the regular n-gon.

    .. math::

        M_m = \frac{n R_{\mathrm{cell}}^{4} \left(\sin{\left(\frac{2 \pi}{n} \right)} +
        \frac{\sin{\left(\frac{4 \pi}{n} \right)}}{4}\right)}{6}

    Shown (m = 1); every variant's equation is listed in the notes.

    Parameters
    ----------
    radius : float or array_like
        circumradius of the cell.
        Domain: (0, inf).
    n : int
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        A scalar integer (not an array).
    m : int, default 1
        order of the polygon moment: the integral of |x|^(2m).
        Domain: integers >= 0.
        Emitted for m in [0, 1, 2, 3, 4].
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
    int_D |x|^(2m) d^2x over the regular n-gon of circumradius R.

    Over 2n right triangles about the centre, in symbolic n. As n -> infinity it tends to
    the disc's pi R^(2m+2)/(m+1).

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - m = 0: ``eq:vm:polygon_moment:m0``
    - m = 1: ``eq:vm:polygon_moment:m1``
    - m = 2: ``eq:vm:polygon_moment:m2``
    - m = 3: ``eq:vm:polygon_moment:m3``
    - m = 4: ``eq:vm:polygon_moment:m4``

    Paper: appendix B (m = 0, 1).
    Derived in: derive.physics.curvature.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    m = _rt.integer("m", m, lower=0)
    radius = _RADIUS.convert(radius)
    if m == 0:
        return _rt.evaluate(_polygon_moment__m0, (radius,), (_RADIUS,), extra=(n,))
    if m == 1:
        return _rt.evaluate(_polygon_moment__m1, (radius,), (_RADIUS,), extra=(n,))
    if m == 2:
        return _rt.evaluate(_polygon_moment__m2, (radius,), (_RADIUS,), extra=(n,))
    if m == 3:
        return _rt.evaluate(_polygon_moment__m3, (radius,), (_RADIUS,), extra=(n,))
    if m == 4:
        return _rt.evaluate(_polygon_moment__m4, (radius,), (_RADIUS,), extra=(n,))
    raise ValueError(
        f"polygon_moment: no closed form emitted for m = {m!r}; emitted: m=0; m=1; m=2; m=3; m=4"
    )


def _polygon_moment__m0(radius, n):
    # polygon_moment, fixed: m = 0; 6 operations, 0 intermediates
    return (1 / 2) * n * radius**2 * np.sin(6.2831853071795862 / n)


def _polygon_moment__m1(radius, n):
    # polygon_moment, fixed: m = 1; 11 operations, 1 intermediates
    x0 = 1 / (n)
    return (
        (1 / 6)
        * n
        * radius**4
        * (np.sin(6.2831853071795862 * x0) + (1 / 4) * np.sin(12.566370614359172 * x0))
    )


def _polygon_moment__m2(radius, n):
    # polygon_moment, fixed: m = 2; 15 operations, 2 intermediates
    x0 = 3.1415926535897931 / n
    x1 = np.sin(x0)
    return (1 / 45) * n * radius**6 * x1 * (8 * x1**4 - 20 * x1**2 + 15) * np.cos(x0)


def _polygon_moment__m3(radius, n):
    # polygon_moment, fixed: m = 3; 19 operations, 2 intermediates
    x0 = 3.1415926535897931 / n
    x1 = np.tan(x0)
    return (
        (1 / 140)
        * n
        * radius**8
        * x1
        * (5 * x1**6 + 21 * x1**4 + 35 * x1**2 + 35)
        * np.cos(x0) ** 8
    )


def _polygon_moment__m4(radius, n):
    # polygon_moment, fixed: m = 4; 22 operations, 2 intermediates
    x0 = 3.1415926535897931 / n
    x1 = np.tan(x0)
    return (
        (1 / 1575)
        * n
        * radius**10
        * x1
        * (35 * x1**8 + 180 * x1**6 + 378 * x1**4 + 420 * x1**2 + 315)
        * np.cos(x0) ** 10
    )


def sphere_critical_shape_index(
    cells: ArrayLike, *, n: int = 5, order: int = 1
) -> float | np.ndarray:
    r"""Critical shape index on a sphere of N unit cells, a series.

    .. math::

        s_0^{\mathrm{critical}} = 2 \sqrt{n} \sqrt{1 - \frac{4 \pi
        \left(\frac{\cos{\left(\frac{2 \pi}{n} \right)}}{6} + \frac{1}{3}\right)}{3 N n
        \sin{\left(\frac{2 \pi}{n} \right)}}} \sqrt{\tan{\left(\frac{\pi}{n} \right)}}

    Shown (order = 1); every variant's equation is listed in the notes.

    Parameters
    ----------
    cells : float or array_like
        number of cells of unit mean area on the sphere of radius sqrt(N/(4 pi)).
        Domain: [3, inf).
    n : int, default 5
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8]; other values use the general form.
        A scalar integer (not an array).
    order : int, default 1
        order of the series in the curvature (number of correction terms).
        Domain: integers >= 1.
        Emitted for order in [1, 2, 3, 4].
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
    Cells of unit mean area on a sphere of radius sqrt(N/(4 pi)), straight-edged model (the
    paper's), a series in the curvature.

    Model: the flat regular polygon drawn with straight edges in Riemann normal coordinates
    about its centre (the paper's appendix B); its area is the integral of sqrt(det g). K_G
    = 4 pi/N and R_cell is the circumradius of the flat unit-area n-gon (R^2 = 1/2.3776 for
    the pentagon). Which to use: sphere_geodesic_shape_index for the rigidity threshold of a
    vertex model on the sphere (cells with great-circle edges): it is the exact lower bound
    of the threshold, which the Goldberg tilings (12 pentagons) attain.
    sphere_critical_shape_index (and sphere_critical_shift) is the paper's own model of its
    eq. (25), carried out correctly: a flat cell drawn with straight edges in normal
    coordinates, a series in the curvature (order = 1, 2, ...; there is no exact form to
    omit order for). Its downward shift from s0*(n) is about five times smaller than the
    geodesic polygon's at large N, because straight edges in normal coordinates are not
    geodesics: the geodesic cell's edges bow outward, which changes its area at first order
    in the curvature.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - order = 1: ``eq:vm:sphere_critical_shape_index:order1``
    - order = 1, n = 3: ``eq:vm:sphere_critical_shape_index:order1_n3``
    - order = 1, n = 4: ``eq:vm:sphere_critical_shape_index:order1_n4``
    - order = 1, n = 5: ``eq:vm:sphere_critical_shape_index:order1_n5``
    - order = 1, n = 6: ``eq:vm:sphere_critical_shape_index:order1_n6``
    - order = 1, n = 7: ``eq:vm:sphere_critical_shape_index:order1_n7``
    - order = 1, n = 8: ``eq:vm:sphere_critical_shape_index:order1_n8``
    - order = 2: ``eq:vm:sphere_critical_shape_index:order2``
    - order = 2, n = 3: ``eq:vm:sphere_critical_shape_index:order2_n3``
    - order = 2, n = 4: ``eq:vm:sphere_critical_shape_index:order2_n4``
    - order = 2, n = 5: ``eq:vm:sphere_critical_shape_index:order2_n5``
    - order = 2, n = 6: ``eq:vm:sphere_critical_shape_index:order2_n6``
    - order = 2, n = 7: ``eq:vm:sphere_critical_shape_index:order2_n7``
    - order = 2, n = 8: ``eq:vm:sphere_critical_shape_index:order2_n8``
    - order = 3: ``eq:vm:sphere_critical_shape_index:order3``
    - order = 3, n = 3: ``eq:vm:sphere_critical_shape_index:order3_n3``
    - order = 3, n = 4: ``eq:vm:sphere_critical_shape_index:order3_n4``
    - order = 3, n = 5: ``eq:vm:sphere_critical_shape_index:order3_n5``
    - order = 3, n = 6: ``eq:vm:sphere_critical_shape_index:order3_n6``
    - order = 3, n = 7: ``eq:vm:sphere_critical_shape_index:order3_n7``
    - order = 3, n = 8: ``eq:vm:sphere_critical_shape_index:order3_n8``
    - order = 4: ``eq:vm:sphere_critical_shape_index:order4``
    - order = 4, n = 3: ``eq:vm:sphere_critical_shape_index:order4_n3``
    - order = 4, n = 4: ``eq:vm:sphere_critical_shape_index:order4_n4``
    - order = 4, n = 5: ``eq:vm:sphere_critical_shape_index:order4_n5``
    - order = 4, n = 6: ``eq:vm:sphere_critical_shape_index:order4_n6``
    - order = 4, n = 7: ``eq:vm:sphere_critical_shape_index:order4_n7``
    - order = 4, n = 8: ``eq:vm:sphere_critical_shape_index:order4_n8``

    Paper: eq. (25), eq:pentagonshift (see ERRATA.md).
    Derived in: derive.physics.curvature.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    order = _rt.integer("order", order, lower=1)
    cells = _CELLS.convert(cells)
    series = (
        _rt.Check(
            lambda cells: 25.132741228718345 / (cells * n * np.sin(6.2831853071795862 / n)),
            ("cells",),
            1.0,
            "kappa = 4*pi*R_cell**2/cells",
            "K_G R^2 at most 1: the cell no larger than the radius of curvature",
            series=True,
        ),
    )
    if order == 1 and n == 3:
        return _rt.evaluate(
            _sphere_critical_shape_index__order1_n3, (cells,), (_CELLS,), checks=series
        )
    if order == 1 and n == 4:
        return _rt.evaluate(
            _sphere_critical_shape_index__order1_n4, (cells,), (_CELLS,), checks=series
        )
    if order == 1 and n == 5:
        return _rt.evaluate(
            _sphere_critical_shape_index__order1_n5, (cells,), (_CELLS,), checks=series
        )
    if order == 1 and n == 6:
        return _rt.evaluate(
            _sphere_critical_shape_index__order1_n6, (cells,), (_CELLS,), checks=series
        )
    if order == 1 and n == 7:
        return _rt.evaluate(
            _sphere_critical_shape_index__order1_n7, (cells,), (_CELLS,), checks=series
        )
    if order == 1 and n == 8:
        return _rt.evaluate(
            _sphere_critical_shape_index__order1_n8, (cells,), (_CELLS,), checks=series
        )
    if order == 2 and n == 3:
        return _rt.evaluate(
            _sphere_critical_shape_index__order2_n3, (cells,), (_CELLS,), checks=series
        )
    if order == 2 and n == 4:
        return _rt.evaluate(
            _sphere_critical_shape_index__order2_n4, (cells,), (_CELLS,), checks=series
        )
    if order == 2 and n == 5:
        return _rt.evaluate(
            _sphere_critical_shape_index__order2_n5, (cells,), (_CELLS,), checks=series
        )
    if order == 2 and n == 6:
        return _rt.evaluate(
            _sphere_critical_shape_index__order2_n6, (cells,), (_CELLS,), checks=series
        )
    if order == 2 and n == 7:
        return _rt.evaluate(
            _sphere_critical_shape_index__order2_n7, (cells,), (_CELLS,), checks=series
        )
    if order == 2 and n == 8:
        return _rt.evaluate(
            _sphere_critical_shape_index__order2_n8, (cells,), (_CELLS,), checks=series
        )
    if order == 3 and n == 3:
        return _rt.evaluate(
            _sphere_critical_shape_index__order3_n3, (cells,), (_CELLS,), checks=series
        )
    if order == 3 and n == 4:
        return _rt.evaluate(
            _sphere_critical_shape_index__order3_n4, (cells,), (_CELLS,), checks=series
        )
    if order == 3 and n == 5:
        return _rt.evaluate(
            _sphere_critical_shape_index__order3_n5, (cells,), (_CELLS,), checks=series
        )
    if order == 3 and n == 6:
        return _rt.evaluate(
            _sphere_critical_shape_index__order3_n6, (cells,), (_CELLS,), checks=series
        )
    if order == 3 and n == 7:
        return _rt.evaluate(
            _sphere_critical_shape_index__order3_n7, (cells,), (_CELLS,), checks=series
        )
    if order == 3 and n == 8:
        return _rt.evaluate(
            _sphere_critical_shape_index__order3_n8, (cells,), (_CELLS,), checks=series
        )
    if order == 4 and n == 3:
        return _rt.evaluate(
            _sphere_critical_shape_index__order4_n3, (cells,), (_CELLS,), checks=series
        )
    if order == 4 and n == 4:
        return _rt.evaluate(
            _sphere_critical_shape_index__order4_n4, (cells,), (_CELLS,), checks=series
        )
    if order == 4 and n == 5:
        return _rt.evaluate(
            _sphere_critical_shape_index__order4_n5, (cells,), (_CELLS,), checks=series
        )
    if order == 4 and n == 6:
        return _rt.evaluate(
            _sphere_critical_shape_index__order4_n6, (cells,), (_CELLS,), checks=series
        )
    if order == 4 and n == 7:
        return _rt.evaluate(
            _sphere_critical_shape_index__order4_n7, (cells,), (_CELLS,), checks=series
        )
    if order == 4 and n == 8:
        return _rt.evaluate(
            _sphere_critical_shape_index__order4_n8, (cells,), (_CELLS,), checks=series
        )
    if order == 1:
        return _rt.evaluate(
            _sphere_critical_shape_index__order1, (cells,), (_CELLS,), extra=(n,), checks=series
        )
    if order == 2:
        return _rt.evaluate(
            _sphere_critical_shape_index__order2, (cells,), (_CELLS,), extra=(n,), checks=series
        )
    if order == 3:
        return _rt.evaluate(
            _sphere_critical_shape_index__order3, (cells,), (_CELLS,), extra=(n,), checks=series
        )
    if order == 4:
        return _rt.evaluate(
            _sphere_critical_shape_index__order4, (cells,), (_CELLS,), extra=(n,), checks=series
        )
    raise ValueError(
        f"sphere_critical_shape_index: no closed form emitted for n = {n!r}, order"
        f" = {order!r}; emitted: order=1; order=1, n=3; order=1, n=4; order=1, "
        f"n=5; order=1, n=6; order=1, n=7; order=1, n=8; order=2; order=2, n=3; "
        f"order=2, n=4; order=2, n=5; order=2, n=6; order=2, n=7; order=2, n=8; "
        f"order=3; order=3, n=3; order=3, n=4; order=3, n=5; order=3, n=6; "
        f"order=3, n=7; order=3, n=8; order=4; order=4, n=3; order=4, n=4; "
        f"order=4, n=5; order=4, n=6; order=4, n=7; order=4, n=8"
    )


def _sphere_critical_shape_index__order1(cells, n):
    # sphere_critical_shape_index, fixed: order = 1; 23 operations, 2 intermediates
    x0 = 1 / (n)
    x1 = 6.2831853071795862 * x0
    return (
        2
        * np.sqrt(n)
        * np.sqrt(
            1 - 4.1887902047863914 * x0 * ((1 / 6) * np.cos(x1) + 1 / 3) / (cells * np.sin(x1))
        )
        * np.sqrt(np.tan(3.1415926535897931 * x0))
    )


def _sphere_critical_shape_index__order1_n3(cells):
    # sphere_critical_shape_index, fixed: order = 1, n = 3; 5 operations, 0 intermediates
    return 4.559014113909555 * np.sqrt(1 - 0.40306652538538174 / cells)


def _sphere_critical_shape_index__order1_n4(cells):
    # sphere_critical_shape_index, fixed: order = 1, n = 4; 5 operations, 0 intermediates
    return 4 * np.sqrt(1 - 0.3490658503988659 / cells)


def _sphere_critical_shape_index__order1_n5(cells):
    # sphere_critical_shape_index, fixed: order = 1, n = 5; 5 operations, 0 intermediates
    return 3.8119352775338693 * np.sqrt(1 - 0.33899099240356328 / cells)


def _sphere_critical_shape_index__order1_n6(cells):
    # sphere_critical_shape_index, fixed: order = 1, n = 6; 5 operations, 0 intermediates
    return 3.7224194364083982 * np.sqrt(1 - 0.33588877115448479 / cells)


def _sphere_critical_shape_index__order1_n7(cells):
    # sphere_critical_shape_index, fixed: order = 1, n = 7; 5 operations, 0 intermediates
    return 3.6720688074450352 * np.sqrt(1 - 0.33466133933463565 / cells)


def _sphere_critical_shape_index__order1_n8(cells):
    # sphere_critical_shape_index, fixed: order = 1, n = 8; 5 operations, 0 intermediates
    return 3.6407188844978187 * np.sqrt(1 - 0.33409329249740349 / cells)


def _sphere_critical_shape_index__order2(cells, n):
    # sphere_critical_shape_index, fixed: order = 2; 42 operations, 5 intermediates
    x0 = 1 / (n)
    x1 = 3.1415926535897931 * x0
    x2 = 6.2831853071795862 * x0
    x3 = np.sin(x2)
    x4 = np.sin(x1)
    return (
        2
        * np.sqrt(n)
        * np.sqrt(
            1
            + 5.2637890139143249
            * ((8 / 45) * x4**4 - 4 / 9 * x4**2 + 1 / 3)
            * (1 / cells) ** 2
            / (n**2 * x3**2)
            - 4.1887902047863914 * x0 * ((1 / 6) * np.cos(x2) + 1 / 3) / (cells * x3)
        )
        * np.sqrt(np.tan(x1))
    )


def _sphere_critical_shape_index__order2_n3(cells):
    # sphere_critical_shape_index, fixed: order = 2, n = 3; 9 operations, 0 intermediates
    return 4.559014113909555 * np.sqrt(
        0.077982059465397408 * (1 / cells) ** 2 + 1 - 0.40306652538538174 / cells
    )


def _sphere_critical_shape_index__order2_n4(cells):
    # sphere_critical_shape_index, fixed: order = 2, n = 4; 9 operations, 0 intermediates
    return 4 * np.sqrt(0.051175726524167048 * (1 / cells) ** 2 + 1 - 0.3490658503988659 / cells)


def _sphere_critical_shape_index__order2_n5(cells):
    # sphere_critical_shape_index, fixed: order = 2, n = 5; 9 operations, 0 intermediates
    return 3.8119352775338693 * np.sqrt(
        0.046789235679238442 * (1 / cells) ** 2 + 1 - 0.33899099240356328 / cells
    )


def _sphere_critical_shape_index__order2_n6(cells):
    # sphere_critical_shape_index, fixed: order = 2, n = 6; 9 operations, 0 intermediates
    return 3.7224194364083982 * np.sqrt(
        0.045489534688148481 * (1 / cells) ** 2 + 1 - 0.33588877115448479 / cells
    )


def _sphere_critical_shape_index__order2_n7(cells):
    # sphere_critical_shape_index, fixed: order = 2, n = 7; 9 operations, 0 intermediates
    return 3.6720688074450352 * np.sqrt(
        0.044983827064919567 * (1 / cells) ** 2 + 1 - 0.33466133933463565 / cells
    )


def _sphere_critical_shape_index__order2_n8(cells):
    # sphere_critical_shape_index, fixed: order = 2, n = 8; 9 operations, 0 intermediates
    return 3.6407188844978187 * np.sqrt(
        0.044751859409832645 * (1 / cells) ** 2 + 1 - 0.33409329249740349 / cells
    )


def _sphere_critical_shape_index__order3(cells, n):
    # sphere_critical_shape_index, fixed: order = 3; 64 operations, 7 intermediates
    x0 = 1 / (n)
    x1 = 3.1415926535897931 * x0
    x2 = 6.2831853071795862 * x0
    x3 = np.sin(x2)
    x4 = 1 / cells
    x5 = np.sin(x1)
    x6 = np.cos(x1)
    return (
        2
        * np.sqrt(n)
        * np.sqrt(
            1
            + 5.2637890139143249
            * x4**2
            * ((8 / 45) * x5**4 - 4 / 9 * x5**2 + 1 / 3)
            / (n**2 * x3**2)
            - 3.1498439802209339
            * x4**3
            * ((1 / 28) * x5**6 + (3 / 20) * x6**6 - 1 / 20 * x6**4 + (3 / 20) * x6**2)
            / (n**3 * x3**3)
            - 4.1887902047863914 * x0 * ((1 / 6) * np.cos(x2) + 1 / 3) / (cells * x3)
        )
        * np.sqrt(np.tan(x1))
    )


def _sphere_critical_shape_index__order3_n3(cells):
    # sphere_critical_shape_index, fixed: order = 3, n = 3; 12 operations, 1 intermediates
    x0 = 1 / cells
    return 4.559014113909555 * np.sqrt(
        -0.0093012936202275971 * x0**3
        + 0.077982059465397408 * x0**2
        + 1
        - 0.40306652538538174 / cells
    )


def _sphere_critical_shape_index__order3_n4(cells):
    # sphere_critical_shape_index, fixed: order = 3, n = 4; 12 operations, 1 intermediates
    x0 = 1 / cells
    return 4 * np.sqrt(
        -0.0042185410449387508 * x0**3
        + 0.051175726524167048 * x0**2
        + 1
        - 0.3490658503988659 / cells
    )


def _sphere_critical_shape_index__order3_n5(cells):
    # sphere_critical_shape_index, fixed: order = 3, n = 5; 12 operations, 1 intermediates
    x0 = 1 / cells
    return 3.8119352775338693 * np.sqrt(
        -0.0035235341675718874 * x0**3
        + 0.046789235679238442 * x0**2
        + 1
        - 0.33899099240356328 / cells
    )


def _sphere_critical_shape_index__order3_n6(cells):
    # sphere_critical_shape_index, fixed: order = 3, n = 6; 12 operations, 1 intermediates
    x0 = 1 / cells
    return 3.7224194364083982 * np.sqrt(
        -0.0033276179762021145 * x0**3
        + 0.045489534688148481 * x0**2
        + 1
        - 0.33588877115448479 / cells
    )


def _sphere_critical_shape_index__order3_n7(cells):
    # sphere_critical_shape_index, fixed: order = 3, n = 7; 12 operations, 1 intermediates
    x0 = 1 / cells
    return 3.6720688074450352 * np.sqrt(
        -0.0032529425390072698 * x0**3
        + 0.044983827064919567 * x0**2
        + 1
        - 0.33466133933463565 / cells
    )


def _sphere_critical_shape_index__order3_n8(cells):
    # sphere_critical_shape_index, fixed: order = 3, n = 8; 12 operations, 1 intermediates
    x0 = 1 / cells
    return 3.6407188844978187 * np.sqrt(
        -0.0032190471245004525 * x0**3
        + 0.044751859409832645 * x0**2
        + 1
        - 0.33409329249740349 / cells
    )


def _sphere_critical_shape_index__order4(cells, n):
    # sphere_critical_shape_index, fixed: order = 4; 87 operations, 8 intermediates
    x0 = 1 / (n)
    x1 = 3.1415926535897931 * x0
    x2 = np.tan(x1)
    x3 = 6.2831853071795862 * x0
    x4 = np.sin(x3)
    x5 = 1 / cells
    x6 = np.sin(x1)
    x7 = np.cos(x1)
    return (
        2
        * np.sqrt(n)
        * np.sqrt(x2)
        * np.sqrt(
            1
            + 5.2637890139143249
            * x5**2
            * ((8 / 45) * x6**4 - 4 / 9 * x6**2 + 1 / 3)
            / (n**2 * x4**2)
            - 3.1498439802209339
            * x5**3
            * ((1 / 28) * x6**6 + (3 / 20) * x7**6 - 1 / 20 * x7**4 + (3 / 20) * x7**2)
            / (n**3 * x4**3)
            + 0.0013961942445454845
            * x2
            * x5**4
            * x7**10
            * (35 * x2**8 + 180 * x2**6 + 378 * x2**4 + 420 * x2**2 + 315)
            / (n**4 * x4**5)
            - 4.1887902047863914 * x0 * ((1 / 6) * np.cos(x3) + 1 / 3) / (cells * x4)
        )
    )


def _sphere_critical_shape_index__order4_n3(cells):
    # sphere_critical_shape_index, fixed: order = 4, n = 3; 15 operations, 1 intermediates
    x0 = 1 / cells
    return 4.559014113909555 * np.sqrt(
        0.00075842650320989279 * x0**4
        - 0.0093012936202275971 * x0**3
        + 0.077982059465397408 * x0**2
        + 1
        - 0.40306652538538174 / cells
    )


def _sphere_critical_shape_index__order4_n4(cells):
    # sphere_critical_shape_index, fixed: order = 4, n = 4; 15 operations, 1 intermediates
    x0 = 1 / cells
    return 4 * np.sqrt(
        0.00022633617636186565 * x0**4
        - 0.0042185410449387508 * x0**3
        + 0.051175726524167048 * x0**2
        + 1
        - 0.3490658503988659 / cells
    )


def _sphere_critical_shape_index__order4_n5(cells):
    # sphere_critical_shape_index, fixed: order = 4, n = 5; 15 operations, 1 intermediates
    x0 = 1 / cells
    return 3.8119352775338693 * np.sqrt(
        0.00016816576725360761 * x0**4
        - 0.0035235341675718874 * x0**3
        + 0.046789235679238442 * x0**2
        + 1
        - 0.33899099240356328 / cells
    )


def _sphere_critical_shape_index__order4_n6(cells):
    # sphere_critical_shape_index, fixed: order = 4, n = 6; 15 operations, 1 intermediates
    x0 = 1 / cells
    return 3.7224194364083982 * np.sqrt(
        0.00015273867078532561 * x0**4
        - 0.0033276179762021145 * x0**3
        + 0.045489534688148481 * x0**2
        + 1
        - 0.33588877115448479 / cells
    )


def _sphere_critical_shape_index__order4_n7(cells):
    # sphere_critical_shape_index, fixed: order = 4, n = 7; 15 operations, 1 intermediates
    x0 = 1 / cells
    return 3.6720688074450352 * np.sqrt(
        0.00014700064644019805 * x0**4
        - 0.0032529425390072698 * x0**3
        + 0.044983827064919567 * x0**2
        + 1
        - 0.33466133933463565 / cells
    )


def _sphere_critical_shape_index__order4_n8(cells):
    # sphere_critical_shape_index, fixed: order = 4, n = 8; 15 operations, 1 intermediates
    x0 = 1 / cells
    return 3.6407188844978187 * np.sqrt(
        0.00014442757775287373 * x0**4
        - 0.0032190471245004525 * x0**3
        + 0.044751859409832645 * x0**2
        + 1
        - 0.33409329249740349 / cells
    )


def sphere_critical_shift(cells: ArrayLike, *, n: int = 5, order: int = 1) -> float | np.ndarray:
    r"""Shift of the critical shape index on a sphere of N unit cells.

    .. math::

        \Delta s_0^{\mathrm{critical}} = 2 \sqrt{n} \left(\sqrt{1 - \frac{4 \pi
        \left(\frac{\cos{\left(\frac{2 \pi}{n} \right)}}{6} + \frac{1}{3}\right)}{3 N n
        \sin{\left(\frac{2 \pi}{n} \right)}}} - 1\right) \sqrt{\tan{\left(\frac{\pi}{n}
        \right)}}

    Shown (order = 1); every variant's equation is listed in the notes.

    Parameters
    ----------
    cells : float or array_like
        number of cells of unit mean area on the sphere of radius sqrt(N/(4 pi)).
        Domain: [3, inf).
    n : int, default 5
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8]; other values use the general form.
        A scalar integer (not an array).
    order : int, default 1
        order of the series in the curvature (number of correction terms).
        Domain: integers >= 1.
        Emitted for order in [1, 2, 3, 4].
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
    s0^critical(N) - s0*(n) (negative: downward), straight-edged model (the paper's), a
    series in the curvature.

    Model: the flat regular polygon drawn with straight edges in Riemann normal coordinates
    about its centre (the paper's appendix B); its area is the integral of sqrt(det g).
    s0*(n) (sqrt(A/A_flat) - 1) at kappa = 4 pi R_cell^2/N: sphere_critical_shape_index
    minus s0*(n), evaluated as s0*(n) y/(1 + sqrt(1 + y)), y = A/A_flat - 1, without the
    cancellation of that difference at large N. Which to use: sphere_geodesic_shape_index
    for the rigidity threshold of a vertex model on the sphere (cells with great-circle
    edges): it is the exact lower bound of the threshold, which the Goldberg tilings (12
    pentagons) attain. sphere_critical_shape_index (and sphere_critical_shift) is the
    paper's own model of its eq. (25), carried out correctly: a flat cell drawn with
    straight edges in normal coordinates, a series in the curvature (order = 1, 2, ...;
    there is no exact form to omit order for). Its downward shift from s0*(n) is about five
    times smaller than the geodesic polygon's at large N, because straight edges in normal
    coordinates are not geodesics: the geodesic cell's edges bow outward, which changes its
    area at first order in the curvature.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - order = 1: ``eq:vm:sphere_critical_shift:order1``
    - order = 1, n = 3: ``eq:vm:sphere_critical_shift:order1_n3``
    - order = 1, n = 4: ``eq:vm:sphere_critical_shift:order1_n4``
    - order = 1, n = 5: ``eq:vm:sphere_critical_shift:order1_n5``
    - order = 1, n = 6: ``eq:vm:sphere_critical_shift:order1_n6``
    - order = 1, n = 7: ``eq:vm:sphere_critical_shift:order1_n7``
    - order = 1, n = 8: ``eq:vm:sphere_critical_shift:order1_n8``
    - order = 2: ``eq:vm:sphere_critical_shift:order2``
    - order = 2, n = 3: ``eq:vm:sphere_critical_shift:order2_n3``
    - order = 2, n = 4: ``eq:vm:sphere_critical_shift:order2_n4``
    - order = 2, n = 5: ``eq:vm:sphere_critical_shift:order2_n5``
    - order = 2, n = 6: ``eq:vm:sphere_critical_shift:order2_n6``
    - order = 2, n = 7: ``eq:vm:sphere_critical_shift:order2_n7``
    - order = 2, n = 8: ``eq:vm:sphere_critical_shift:order2_n8``
    - order = 3: ``eq:vm:sphere_critical_shift:order3``
    - order = 3, n = 3: ``eq:vm:sphere_critical_shift:order3_n3``
    - order = 3, n = 4: ``eq:vm:sphere_critical_shift:order3_n4``
    - order = 3, n = 5: ``eq:vm:sphere_critical_shift:order3_n5``
    - order = 3, n = 6: ``eq:vm:sphere_critical_shift:order3_n6``
    - order = 3, n = 7: ``eq:vm:sphere_critical_shift:order3_n7``
    - order = 3, n = 8: ``eq:vm:sphere_critical_shift:order3_n8``
    - order = 4: ``eq:vm:sphere_critical_shift:order4``
    - order = 4, n = 3: ``eq:vm:sphere_critical_shift:order4_n3``
    - order = 4, n = 4: ``eq:vm:sphere_critical_shift:order4_n4``
    - order = 4, n = 5: ``eq:vm:sphere_critical_shift:order4_n5``
    - order = 4, n = 6: ``eq:vm:sphere_critical_shift:order4_n6``
    - order = 4, n = 7: ``eq:vm:sphere_critical_shift:order4_n7``
    - order = 4, n = 8: ``eq:vm:sphere_critical_shift:order4_n8``

    Paper: eq. (25), eq:pentagonshift, the shift (see ERRATA.md).
    Derived in: derive.physics.curvature.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    order = _rt.integer("order", order, lower=1)
    cells = _CELLS.convert(cells)
    series = (
        _rt.Check(
            lambda cells: 25.132741228718345 / (cells * n * np.sin(6.2831853071795862 / n)),
            ("cells",),
            1.0,
            "kappa = 4*pi*R_cell**2/cells",
            "K_G R^2 at most 1: the cell no larger than the radius of curvature",
            series=True,
        ),
    )
    if order == 1 and n == 3:
        return _rt.evaluate(_sphere_critical_shift__order1_n3, (cells,), (_CELLS,), checks=series)
    if order == 1 and n == 4:
        return _rt.evaluate(_sphere_critical_shift__order1_n4, (cells,), (_CELLS,), checks=series)
    if order == 1 and n == 5:
        return _rt.evaluate(_sphere_critical_shift__order1_n5, (cells,), (_CELLS,), checks=series)
    if order == 1 and n == 6:
        return _rt.evaluate(_sphere_critical_shift__order1_n6, (cells,), (_CELLS,), checks=series)
    if order == 1 and n == 7:
        return _rt.evaluate(_sphere_critical_shift__order1_n7, (cells,), (_CELLS,), checks=series)
    if order == 1 and n == 8:
        return _rt.evaluate(_sphere_critical_shift__order1_n8, (cells,), (_CELLS,), checks=series)
    if order == 2 and n == 3:
        return _rt.evaluate(_sphere_critical_shift__order2_n3, (cells,), (_CELLS,), checks=series)
    if order == 2 and n == 4:
        return _rt.evaluate(_sphere_critical_shift__order2_n4, (cells,), (_CELLS,), checks=series)
    if order == 2 and n == 5:
        return _rt.evaluate(_sphere_critical_shift__order2_n5, (cells,), (_CELLS,), checks=series)
    if order == 2 and n == 6:
        return _rt.evaluate(_sphere_critical_shift__order2_n6, (cells,), (_CELLS,), checks=series)
    if order == 2 and n == 7:
        return _rt.evaluate(_sphere_critical_shift__order2_n7, (cells,), (_CELLS,), checks=series)
    if order == 2 and n == 8:
        return _rt.evaluate(_sphere_critical_shift__order2_n8, (cells,), (_CELLS,), checks=series)
    if order == 3 and n == 3:
        return _rt.evaluate(_sphere_critical_shift__order3_n3, (cells,), (_CELLS,), checks=series)
    if order == 3 and n == 4:
        return _rt.evaluate(_sphere_critical_shift__order3_n4, (cells,), (_CELLS,), checks=series)
    if order == 3 and n == 5:
        return _rt.evaluate(_sphere_critical_shift__order3_n5, (cells,), (_CELLS,), checks=series)
    if order == 3 and n == 6:
        return _rt.evaluate(_sphere_critical_shift__order3_n6, (cells,), (_CELLS,), checks=series)
    if order == 3 and n == 7:
        return _rt.evaluate(_sphere_critical_shift__order3_n7, (cells,), (_CELLS,), checks=series)
    if order == 3 and n == 8:
        return _rt.evaluate(_sphere_critical_shift__order3_n8, (cells,), (_CELLS,), checks=series)
    if order == 4 and n == 3:
        return _rt.evaluate(_sphere_critical_shift__order4_n3, (cells,), (_CELLS,), checks=series)
    if order == 4 and n == 4:
        return _rt.evaluate(_sphere_critical_shift__order4_n4, (cells,), (_CELLS,), checks=series)
    if order == 4 and n == 5:
        return _rt.evaluate(_sphere_critical_shift__order4_n5, (cells,), (_CELLS,), checks=series)
    if order == 4 and n == 6:
        return _rt.evaluate(_sphere_critical_shift__order4_n6, (cells,), (_CELLS,), checks=series)
    if order == 4 and n == 7:
        return _rt.evaluate(_sphere_critical_shift__order4_n7, (cells,), (_CELLS,), checks=series)
    if order == 4 and n == 8:
        return _rt.evaluate(_sphere_critical_shift__order4_n8, (cells,), (_CELLS,), checks=series)
    if order == 1:
        return _rt.evaluate(
            _sphere_critical_shift__order1, (cells,), (_CELLS,), extra=(n,), checks=series
        )
    if order == 2:
        return _rt.evaluate(
            _sphere_critical_shift__order2, (cells,), (_CELLS,), extra=(n,), checks=series
        )
    if order == 3:
        return _rt.evaluate(
            _sphere_critical_shift__order3, (cells,), (_CELLS,), extra=(n,), checks=series
        )
    if order == 4:
        return _rt.evaluate(
            _sphere_critical_shift__order4, (cells,), (_CELLS,), extra=(n,), checks=series
        )
    raise ValueError(
        f"sphere_critical_shift: no closed form emitted for n = {n!r}, order = "
        f"{order!r}; emitted: order=1; order=1, n=3; order=1, n=4; order=1, n=5; "
        f"order=1, n=6; order=1, n=7; order=1, n=8; order=2; order=2, n=3; "
        f"order=2, n=4; order=2, n=5; order=2, n=6; order=2, n=7; order=2, n=8; "
        f"order=3; order=3, n=3; order=3, n=4; order=3, n=5; order=3, n=6; "
        f"order=3, n=7; order=3, n=8; order=4; order=4, n=3; order=4, n=4; "
        f"order=4, n=5; order=4, n=6; order=4, n=7; order=4, n=8"
    )


def _sphere_critical_shift__order1(cells, n):
    # sphere_critical_shift, fixed: order = 1; 25 operations, 4 intermediates
    x0 = 1 / (n)
    x1 = 6.2831853071795862 * x0
    x2 = x0 / (cells * np.sin(x1))
    x3 = 0.69813170079773179 * x2 * np.cos(x1) + 1.3962634015954636 * x2
    return -2 * np.sqrt(n) * x3 * np.sqrt(np.tan(3.1415926535897931 * x0)) / (np.sqrt(1 - x3) + 1)


def _sphere_critical_shift__order1_n3(cells):
    # sphere_critical_shift, fixed: order = 1, n = 3; 9 operations, 1 intermediates
    x0 = 1 / (cells)
    return -1.8375859780764394 * x0 / (np.sqrt(1 - 0.40306652538538174 * x0) + 1)


def _sphere_critical_shift__order1_n4(cells):
    # sphere_critical_shift, fixed: order = 1, n = 4; 9 operations, 1 intermediates
    x0 = 1 / (cells)
    return -1.3962634015954636 * x0 / (np.sqrt(1 - 0.3490658503988659 * x0) + 1)


def _sphere_critical_shift__order1_n5(cells):
    # sphere_critical_shift, fixed: order = 1, n = 5; 8 operations, 1 intermediates
    x0 = -0.33899099240356328 / cells
    return 3.8119352775338693 * x0 / (np.sqrt(x0 + 1) + 1)


def _sphere_critical_shift__order1_n6(cells):
    # sphere_critical_shift, fixed: order = 1, n = 6; 9 operations, 1 intermediates
    x0 = 1 / (cells)
    return -1.2503188902167868 * x0 / (np.sqrt(1 - 0.33588877115448479 * x0) + 1)


def _sphere_critical_shift__order1_n7(cells):
    # sphere_critical_shift, fixed: order = 1, n = 7; 8 operations, 1 intermediates
    x0 = -0.33466133933463565 / cells
    return 3.6720688074450352 * x0 / (np.sqrt(x0 + 1) + 1)


def _sphere_critical_shift__order1_n8(cells):
    # sphere_critical_shift, fixed: order = 1, n = 8; 8 operations, 1 intermediates
    x0 = -0.33409329249740349 / cells
    return 3.6407188844978187 * x0 / (np.sqrt(x0 + 1) + 1)


def _sphere_critical_shift__order2(cells, n):
    # sphere_critical_shift, fixed: order = 2; 54 operations, 14 intermediates
    x0 = 1 / (n)
    x1 = 3.1415926535897931 * x0
    x2 = 6.2831853071795862 * x0
    x3 = np.sin(x2)
    x4 = x0 / (cells * x3)
    x5 = 1.3962634015954636 * x4
    x6 = 1 / n**2
    x7 = (1 / cells) ** 2
    x8 = 1 / x3**2
    x9 = 0.69813170079773179 * x4 * np.cos(x2)
    x10 = np.sin(x1)
    x11 = x6 * x7 * x8
    x12 = 2.3394617839619221 * x10**2 * x11
    x13 = x10**4
    return (
        2
        * np.sqrt(n)
        * (
            -x12
            + 0.93578471358476878 * x13 * x6 * x7 * x8
            - x5
            + 1.7545963379714415 * x6 * x7 * x8
            - x9
        )
        * np.sqrt(np.tan(x1))
        / (
            np.sqrt(0.93578471358476878 * x11 * x13 + 1.7545963379714415 * x11 - x12 - x5 - x9 + 1)
            + 1
        )
    )


def _sphere_critical_shift__order2_n3(cells):
    # sphere_critical_shift, fixed: order = 2, n = 3; 11 operations, 1 intermediates
    x0 = 0.077982059465397408 * (1 / cells) ** 2 - 0.40306652538538174 / cells
    return 4.559014113909555 * x0 / (np.sqrt(x0 + 1) + 1)


def _sphere_critical_shift__order2_n4(cells):
    # sphere_critical_shift, fixed: order = 2, n = 4; 14 operations, 2 intermediates
    x0 = 1 / (cells)
    x1 = (1 / cells) ** 2
    return (-1.3962634015954636 * x0 + 0.20470290609666819 * x1) / (
        np.sqrt(-0.3490658503988659 * x0 + 0.051175726524167048 * x1 + 1) + 1
    )


def _sphere_critical_shift__order2_n5(cells):
    # sphere_critical_shift, fixed: order = 2, n = 5; 11 operations, 1 intermediates
    x0 = 0.046789235679238442 * (1 / cells) ** 2 - 0.33899099240356328 / cells
    return 3.8119352775338693 * x0 / (np.sqrt(x0 + 1) + 1)


def _sphere_critical_shift__order2_n6(cells):
    # sphere_critical_shift, fixed: order = 2, n = 6; 11 operations, 1 intermediates
    x0 = 0.045489534688148481 * (1 / cells) ** 2 - 0.33588877115448479 / cells
    return 3.7224194364083982 * x0 / (np.sqrt(x0 + 1) + 1)


def _sphere_critical_shift__order2_n7(cells):
    # sphere_critical_shift, fixed: order = 2, n = 7; 11 operations, 1 intermediates
    x0 = 0.044983827064919567 * (1 / cells) ** 2 - 0.33466133933463565 / cells
    return 3.6720688074450352 * x0 / (np.sqrt(x0 + 1) + 1)


def _sphere_critical_shift__order2_n8(cells):
    # sphere_critical_shift, fixed: order = 2, n = 8; 11 operations, 1 intermediates
    x0 = 0.044751859409832645 * (1 / cells) ** 2 - 0.33409329249740349 / cells
    return 3.6407188844978187 * x0 / (np.sqrt(x0 + 1) + 1)


def _sphere_critical_shift__order3(cells, n):
    # sphere_critical_shift, fixed: order = 3; 73 operations, 17 intermediates
    x0 = 1 / (n)
    x1 = 3.1415926535897931 * x0
    x2 = 6.2831853071795862 * x0
    x3 = np.sin(x2)
    x4 = x0 / (cells * x3)
    x5 = 1 / n**2
    x6 = 1 / cells
    x7 = x6**2
    x8 = 1 / x3**2
    x9 = np.sin(x1)
    x10 = 1 / n**3
    x11 = x6**3
    x12 = 1 / x3**3
    x13 = x10 * x11 * x12
    x14 = np.cos(x1)
    x15 = 0.4724765970331401 * x13
    x16 = (
        -0.15749219901104672 * x10 * x11 * x12 * x14**4
        + 0.11249442786503336 * x13 * x9**6
        + x14**6 * x15
        + x14**2 * x15
        + 0.69813170079773179 * x4 * np.cos(x2)
        + 1.3962634015954636 * x4
        - 0.93578471358476878 * x5 * x7 * x8 * x9**4
        + 2.3394617839619221 * x5 * x7 * x8 * x9**2
        - 1.7545963379714415 * x5 * x7 * x8
    )
    return -2 * np.sqrt(n) * x16 * np.sqrt(np.tan(x1)) / (np.sqrt(1 - x16) + 1)


def _sphere_critical_shift__order3_n3(cells):
    # sphere_critical_shift, fixed: order = 3, n = 3; 15 operations, 2 intermediates
    x0 = 1 / cells
    x1 = 0.0093012936202275971 * x0**3 - 0.077982059465397408 * x0**2 + 0.40306652538538174 / cells
    return -4.559014113909555 * x1 / (np.sqrt(1 - x1) + 1)


def _sphere_critical_shift__order3_n4(cells):
    # sphere_critical_shift, fixed: order = 3, n = 4; 19 operations, 4 intermediates
    x0 = 1 / (cells)
    x1 = 1 / cells
    x2 = x1**2
    x3 = x1**3
    return (-1.3962634015954636 * x0 + 0.20470290609666819 * x2 - 0.016874164179755003 * x3) / (
        np.sqrt(
            -0.3490658503988659 * x0 + 0.051175726524167048 * x2 - 0.0042185410449387508 * x3 + 1
        )
        + 1
    )


def _sphere_critical_shift__order3_n5(cells):
    # sphere_critical_shift, fixed: order = 3, n = 5; 15 operations, 2 intermediates
    x0 = 1 / cells
    x1 = 0.0035235341675718874 * x0**3 - 0.046789235679238442 * x0**2 + 0.33899099240356328 / cells
    return -3.8119352775338693 * x1 / (np.sqrt(1 - x1) + 1)


def _sphere_critical_shift__order3_n6(cells):
    # sphere_critical_shift, fixed: order = 3, n = 6; 15 operations, 2 intermediates
    x0 = 1 / cells
    x1 = 0.0033276179762021145 * x0**3 - 0.045489534688148481 * x0**2 + 0.33588877115448479 / cells
    return -3.7224194364083982 * x1 / (np.sqrt(1 - x1) + 1)


def _sphere_critical_shift__order3_n7(cells):
    # sphere_critical_shift, fixed: order = 3, n = 7; 15 operations, 2 intermediates
    x0 = 1 / cells
    x1 = 0.0032529425390072698 * x0**3 - 0.044983827064919567 * x0**2 + 0.33466133933463565 / cells
    return -3.6720688074450352 * x1 / (np.sqrt(1 - x1) + 1)


def _sphere_critical_shift__order3_n8(cells):
    # sphere_critical_shift, fixed: order = 3, n = 8; 15 operations, 2 intermediates
    x0 = 1 / cells
    x1 = 0.0032190471245004525 * x0**3 - 0.044751859409832645 * x0**2 + 0.33409329249740349 / cells
    return -3.6407188844978187 * x1 / (np.sqrt(1 - x1) + 1)


def _sphere_critical_shift__order4(cells, n):
    # sphere_critical_shift, fixed: order = 4; 88 operations, 14 intermediates
    x0 = 1 / (n)
    x1 = 3.1415926535897931 * x0
    x2 = np.tan(x1)
    x3 = 6.2831853071795862 * x0
    x4 = np.sin(x3)
    x5 = x0 / (cells * x4)
    x6 = 1 / cells
    x7 = x6**2 / (n**2 * x4**2)
    x8 = np.sin(x1)
    x9 = x6**3 / (n**3 * x4**3)
    x10 = np.cos(x1)
    x11 = 0.4724765970331401 * x9
    x12 = x10**10 * x6**4 / (n**4 * x4**5)
    x13 = (
        -(x10**6) * x11
        + 0.15749219901104672 * x10**4 * x9
        - x10**2 * x11
        + 0.048866798559091956 * x12 * x2**9
        + 0.2513149640181872 * x12 * x2**7
        + 0.52776142443819307 * x12 * x2**5
        + 0.58640158270910347 * x12 * x2**3
        + 0.43980118703182758 * x12 * x2
        - 0.69813170079773179 * x5 * np.cos(x3)
        - 1.3962634015954636 * x5
        + 0.93578471358476878 * x7 * x8**4
        - 2.3394617839619221 * x7 * x8**2
        + 1.7545963379714415 * x7
        - 0.11249442786503336 * x8**6 * x9
    )
    return 2 * np.sqrt(n) * x13 * np.sqrt(x2) / (np.sqrt(x13 + 1) + 1)


def _sphere_critical_shift__order4_n3(cells):
    # sphere_critical_shift, fixed: order = 4, n = 3; 17 operations, 2 intermediates
    x0 = 1 / cells
    x1 = (
        0.00075842650320989279 * x0**4
        - 0.0093012936202275971 * x0**3
        + 0.077982059465397408 * x0**2
        - 0.40306652538538174 / cells
    )
    return 4.559014113909555 * x1 / (np.sqrt(x1 + 1) + 1)


def _sphere_critical_shift__order4_n4(cells):
    # sphere_critical_shift, fixed: order = 4, n = 4; 24 operations, 5 intermediates
    x0 = 1 / (cells)
    x1 = 1 / cells
    x2 = x1**2
    x3 = x1**3
    x4 = x1**4
    return (
        -1.3962634015954636 * x0
        + 0.20470290609666819 * x2
        - 0.016874164179755003 * x3
        + 0.00090534470544746258 * x4
    ) / (
        np.sqrt(
            -0.3490658503988659 * x0
            + 0.051175726524167048 * x2
            - 0.0042185410449387508 * x3
            + 0.00022633617636186565 * x4
            + 1
        )
        + 1
    )


def _sphere_critical_shift__order4_n5(cells):
    # sphere_critical_shift, fixed: order = 4, n = 5; 17 operations, 2 intermediates
    x0 = 1 / cells
    x1 = (
        0.00016816576725360761 * x0**4
        - 0.0035235341675718874 * x0**3
        + 0.046789235679238442 * x0**2
        - 0.33899099240356328 / cells
    )
    return 3.8119352775338693 * x1 / (np.sqrt(x1 + 1) + 1)


def _sphere_critical_shift__order4_n6(cells):
    # sphere_critical_shift, fixed: order = 4, n = 6; 17 operations, 2 intermediates
    x0 = 1 / cells
    x1 = (
        0.00015273867078532561 * x0**4
        - 0.0033276179762021145 * x0**3
        + 0.045489534688148481 * x0**2
        - 0.33588877115448479 / cells
    )
    return 3.7224194364083982 * x1 / (np.sqrt(x1 + 1) + 1)


def _sphere_critical_shift__order4_n7(cells):
    # sphere_critical_shift, fixed: order = 4, n = 7; 17 operations, 2 intermediates
    x0 = 1 / cells
    x1 = (
        0.00014700064644019805 * x0**4
        - 0.0032529425390072698 * x0**3
        + 0.044983827064919567 * x0**2
        - 0.33466133933463565 / cells
    )
    return 3.6720688074450352 * x1 / (np.sqrt(x1 + 1) + 1)


def _sphere_critical_shift__order4_n8(cells):
    # sphere_critical_shift, fixed: order = 4, n = 8; 17 operations, 2 intermediates
    x0 = 1 / cells
    x1 = (
        0.00014442757775287373 * x0**4
        - 0.0032190471245004525 * x0**3
        + 0.044751859409832645 * x0**2
        - 0.33409329249740349 / cells
    )
    return 3.6407188844978187 * x1 / (np.sqrt(x1 + 1) + 1)


def sphere_geodesic_shape_index(cells: ArrayLike, *, n: int = 5) -> float | np.ndarray:
    r"""Exact shape index of the unit geodesic n-gon on a sphere of N cells.

    .. math::

        s_{\mathrm{geo}} = \frac{\sqrt{N} n \operatorname{asin}{\left(\sqrt{2}
        \sqrt{\frac{\left(1 - \frac{\left(\tan^{2}{\left(\frac{\pi}{n} \right)} + 1\right)
        \tan{\left(\frac{2 \pi}{N n} \right)}}{2 \left(\tan{\left(\frac{\pi}{n} \right)}
        \tan{\left(\frac{2 \pi}{N n} \right)} + 1\right) \tan{\left(\frac{\pi}{n}
        \right)}}\right) \tan{\left(\frac{2 \pi}{N n}
        \right)}}{\left(\tan{\left(\frac{\pi}{n} \right)} \tan{\left(\frac{2 \pi}{N n}
        \right)} + 1\right) \tan{\left(\frac{\pi}{n} \right)}}}
        \sqrt{\tan^{2}{\left(\frac{\pi}{n} \right)} + 1} \sin{\left(\frac{\pi}{n} \right)}
        \right)}}{\sqrt{\pi}}

    Parameters
    ----------
    cells : float or array_like
        number of cells of unit mean area on the sphere of radius sqrt(N/(4 pi)).
        Domain: [3, inf).
    n : int, default 5
        number of sides of the regular polygon.
        Domain: integers from 3 to 1000000.
        Closed forms for n in [3, 4, 5, 6, 7, 8]; other values use the general form.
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
    The regular geodesic n-gon of unit area on the sphere of N unit cells: the lower bound
    of the vertex model's rigidity threshold there.

    Model: the regular geodesic polygon (edges are geodesics), exact by spherical or
    hyperbolic trigonometry; it differs from the straight-edged model at first order in
    kappa, because its edges bow outward (sphere) or inward (hyperbolic plane) in normal
    coordinates. K_G A = 4 pi/N: exact (closed form), no order to choose. Which to use:
    sphere_geodesic_shape_index for the rigidity threshold of a vertex model on the sphere
    (cells with great-circle edges): it is the exact lower bound of the threshold, which the
    Goldberg tilings (12 pentagons) attain. sphere_critical_shape_index (and
    sphere_critical_shift) is the paper's own model of its eq. (25), carried out correctly:
    a flat cell drawn with straight edges in normal coordinates, a series in the curvature
    (order = 1, 2, ...; there is no exact form to omit order for). Its downward shift from
    s0*(n) is about five times smaller than the geodesic polygon's at large N, because
    straight edges in normal coordinates are not geodesics: the geodesic cell's edges bow
    outward, which changes its area at first order in the curvature.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:sphere_geodesic_shape_index``
    - n = 3: ``eq:vm:sphere_geodesic_shape_index:n3``
    - n = 4: ``eq:vm:sphere_geodesic_shape_index:n4``
    - n = 5: ``eq:vm:sphere_geodesic_shape_index:n5``
    - n = 6: ``eq:vm:sphere_geodesic_shape_index:n6``
    - n = 7: ``eq:vm:sphere_geodesic_shape_index:n7``
    - n = 8: ``eq:vm:sphere_geodesic_shape_index:n8``

    Paper: section V, comparison with simulation (exact geodesic counterpart).
    Derived in: derive.physics.curvature.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    cells = _CELLS.convert(cells)
    if n == 3:
        return _rt.evaluate(_sphere_geodesic_shape_index__n3, (cells,), (_CELLS,))
    if n == 4:
        return _rt.evaluate(_sphere_geodesic_shape_index__n4, (cells,), (_CELLS,))
    if n == 5:
        return _rt.evaluate(_sphere_geodesic_shape_index__n5, (cells,), (_CELLS,))
    if n == 6:
        return _rt.evaluate(_sphere_geodesic_shape_index__n6, (cells,), (_CELLS,))
    if n == 7:
        return _rt.evaluate(_sphere_geodesic_shape_index__n7, (cells,), (_CELLS,))
    if n == 8:
        return _rt.evaluate(_sphere_geodesic_shape_index__n8, (cells,), (_CELLS,))
    return _rt.evaluate(_sphere_geodesic_shape_index__general, (cells,), (_CELLS,), extra=(n,))


def _sphere_geodesic_shape_index__general(cells, n):
    # sphere_geodesic_shape_index, fixed: none (general form); 45 operations, 9 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _sphere_geodesic_shape_index__general_body(cells, n)


def _sphere_geodesic_shape_index__general_body(cells, n):
    x0 = np.sqrt(n)
    x1 = 1 / (n)
    x2 = 3.1415926535897931 * x1
    x3 = np.tan(x2)
    x4 = np.sqrt(x3)
    x5 = 1 / (cells)
    x6 = x3**2
    x7 = np.tan(6.2831853071795862 * x1 * x5)
    x8 = x7 / (x3 * (x3 * x7 + 1))
    return np.where(
        np.less(3.1415926535897931 * x5, 2.5000000000000001e-09),
        2 * x0 * x4 - 1.0471975511965979 * x5 * (5 * x6 + 3) / (x0 * x4),
        0.56418958354775628
        * np.sqrt(cells)
        * n
        * np.arcsin(
            1.4142135623730951
            * np.sqrt(x8 * (-1 / 2 * x8 * (x6 + 1) + 1))
            * np.sin(x2)
            * _rt.hypot(1, x3)
        ),
    )


def _sphere_geodesic_shape_index__n3(cells):
    # sphere_geodesic_shape_index, fixed: n = 3; 21 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _sphere_geodesic_shape_index__n3_body(cells)


def _sphere_geodesic_shape_index__n3_body(cells):
    x0 = 1 / (cells)
    x1 = np.tan(2.0943951023931957 * x0)
    x2 = x1 / (1.7320508075688772 * x1 + 1)
    # hi + lo = 4.5590141139095552840 (the rounding of hi added back)
    return np.where(
        np.less(3.1415926535897931 * x0, 2.5000000000000001e-09),
        (-8.2691369013439768 * x0 + 4.559014113909555) + 2.6242282493491248e-16,
        1.6925687506432689
        * np.sqrt(cells)
        * np.arcsin(1.8612097182041991 * np.sqrt(x2 * (1 - 1.1547005383792515 * x2))),
    )


def _sphere_geodesic_shape_index__n4(cells):
    # sphere_geodesic_shape_index, fixed: n = 4; 22 operations, 4 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _sphere_geodesic_shape_index__n4_body(cells)


def _sphere_geodesic_shape_index__n4_body(cells):
    x0 = 1 / (cells)
    x1 = np.tan(1.5707963267948966 * x0)
    x2 = 2 * x1
    x3 = 1 / (x2 + 2)
    return np.where(
        np.less(3.1415926535897931 * x0, 2.5000000000000001e-09),
        4 - 4.1887902047863914 * x0,
        2.2567583341910251 * np.sqrt(cells) * np.arcsin(2 * np.sqrt(x1 * x3 * (-x2 * x3 + 1))),
    )


def _sphere_geodesic_shape_index__n5(cells):
    # sphere_geodesic_shape_index, fixed: n = 5; 21 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _sphere_geodesic_shape_index__n5_body(cells)


def _sphere_geodesic_shape_index__n5_body(cells):
    x0 = 1 / (cells)
    x1 = np.tan(1.2566370614359172 * x0)
    x2 = x1 / (0.7265425280053609 * x1 + 1)
    # hi + lo = 3.8119352775338693725 (the rounding of hi added back)
    return np.where(
        np.less(3.1415926535897931 * x0, 2.5000000000000001e-09),
        (-3.0984168932984608 * x0 + 3.8119352775338693) + 7.9582328310481897e-17,
        2.8209479177387813
        * np.sqrt(cells)
        * np.arcsin(1.2054397770153107 * np.sqrt(x2 * (1 - 1.0514622242382672 * x2))),
    )


def _sphere_geodesic_shape_index__n6(cells):
    # sphere_geodesic_shape_index, fixed: n = 6; 21 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _sphere_geodesic_shape_index__n6_body(cells)


def _sphere_geodesic_shape_index__n6_body(cells):
    x0 = 1 / (cells)
    x1 = np.tan(1.0471975511965979 * x0)
    x2 = x1 / (0.57735026918962573 * x1 + 1)
    # hi + lo = 3.7224194364083983958 (the rounding of hi added back)
    return np.where(
        np.less(3.1415926535897931 * x0, 2.5000000000000001e-09),
        (-2.6256696694552524 * x0 + 3.7224194364083982) + 1.6572202617912562e-16,
        3.3851375012865379
        * np.sqrt(cells)
        * np.arcsin(1.074569931823542 * np.sqrt(x2 * (1 - 1.1547005383792515 * x2))),
    )


def _sphere_geodesic_shape_index__n7(cells):
    # sphere_geodesic_shape_index, fixed: n = 7; 21 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _sphere_geodesic_shape_index__n7_body(cells)


def _sphere_geodesic_shape_index__n7_body(cells):
    x0 = 1 / (cells)
    x1 = np.tan(0.89759790102565518 * x0)
    x2 = x1 / (0.48157461880752866 * x1 + 1)
    # hi + lo = 3.6720688074450350693 (the rounding of hi added back)
    return np.where(
        np.less(3.1415926535897931 * x0, 2.5000000000000001e-09),
        (-2.3724458013298899 * x0 + 3.6720688074450352) - 9.6356182788849407e-17,
        3.9493270848342941
        * np.sqrt(cells)
        * np.arcsin(0.98140166986563526 * np.sqrt(x2 * (1 - 1.2790480076899327 * x2))),
    )


def _sphere_geodesic_shape_index__n8(cells):
    # sphere_geodesic_shape_index, fixed: n = 8; 21 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _sphere_geodesic_shape_index__n8_body(cells)


def _sphere_geodesic_shape_index__n8_body(cells):
    x0 = 1 / (cells)
    x1 = np.tan(0.78539816339744828 * x0)
    x2 = x1 / (0.41421356237309503 * x1 + 1)
    # hi + lo = 3.6407188844978187304 (the rounding of hi added back)
    return np.where(
        np.less(3.1415926535897931 * x0, 2.5000000000000001e-09),
        (-2.2193123148725542 * x0 + 3.6407188844978187) + 6.6731278765260039e-17,
        4.5135166683820502
        * np.sqrt(cells)
        * np.arcsin(0.91017972112445467 * np.sqrt(x2 * (1 - 1.4142135623730951 * x2))),
    )
