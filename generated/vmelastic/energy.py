"""vmelastic.energy: generated NumPy functions.

This file was written by `make derive` (python -m derive); do not edit it by hand.
Template: derive/emit/python/templates/module.py.jinja
Derived in: derive.physics.energy
SymPy 1.14.0
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from . import _runtime as _rt

__all__ = ["ground_state_size", "ground_state_deficit", "energy"]

# the real arguments' intervals, as the functions below check them
_ELL = _rt.Domain("ell", lower=0.0, lower_open=True, allowed="(0, inf)")
_EPS = _rt.Domain("eps", lower=-1.0, lower_open=True, allowed="(-1, inf)")
_PHI = _rt.Domain("phi", allowed="(-inf, inf)")
_R = _rt.Domain("r", lower=0.0, lower_open=False, allowed="[0, inf)")
_S0 = _rt.Domain("s0", lower=0.0, lower_open=True, allowed="(0, inf)")
_THETA = _rt.Domain(
    "theta",
    lower=-1.5707963267948966,
    lower_open=True,
    upper=1.5707963267948966,
    upper_open=True,
    allowed="(-pi/2 = -1.5707963267948966, pi/2 = 1.5707963267948966)",
)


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


def ground_state_size(s0: ArrayLike, r: ArrayLike, *, n: int = 6) -> float | np.ndarray:
    r"""Linear size of the regular n-gon's ground state, in sqrt(A0).

    .. math::

        \ell = \begin{cases} 1 & \text{for}\: s_0 \geq s_0^{*}\left(n\right)
        \\\operatorname{root}_{+}\left[- \frac{r s_0 s_0^{*}\left(n\right)}{2} + x^{3} + x
        \left(\frac{r s_0^{*}\left(n\right)^{2}}{2} - 1\right)\right] & \text{otherwise}
        \end{cases}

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
    ell(s0, r; n): the ground state has area ell^2.

    Incompatible regime s0 < s0*(n): the unique positive root ell_+ of the cubic 2*ell**3 +
    ell*r*sstar**2 - 2*ell - r*s0*sstar = 0 (with sstar = s0*(n)); it lies in (s0/s0*(n),
    1). Compatible regime s0 >= s0*(n): ell = 1. The root is computed by a cancellation-free
    Cardano/trigonometric start and Newton polish; near s0*(n) the deficit 1 - ell comes
    from the factored value of the cubic at ell = 1, so it keeps full relative accuracy. The
    size is well conditioned except for small ell with r s0*^2 close to 2, where its
    sensitivity to r is about 1/(3 ell^2).

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:ground_state_size``
    - n = 3: ``eq:vm:ground_state_size:n3``
    - n = 4: ``eq:vm:ground_state_size:n4``
    - n = 5: ``eq:vm:ground_state_size:n5``
    - n = 6: ``eq:vm:ground_state_size:n6``
    - n = 7: ``eq:vm:ground_state_size:n7``
    - n = 8: ``eq:vm:ground_state_size:n8``

    Paper: appendix C, dE/d ell = 0 (cubic); section II.
    Derived in: derive.physics.energy.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if n == 3:
        return _rt.evaluate(_ground_state_size__n3, (s0, r), (_S0, _R))
    if n == 4:
        return _rt.evaluate(_ground_state_size__n4, (s0, r), (_S0, _R))
    if n == 5:
        return _rt.evaluate(_ground_state_size__n5, (s0, r), (_S0, _R))
    if n == 6:
        return _rt.evaluate(_ground_state_size__n6, (s0, r), (_S0, _R))
    if n == 7:
        return _rt.evaluate(_ground_state_size__n7, (s0, r), (_S0, _R))
    if n == 8:
        return _rt.evaluate(_ground_state_size__n8, (s0, r), (_S0, _R))
    return _rt.evaluate(_ground_state_size__general, (s0, r), (_S0, _R), extra=(n,))


def _ground_state_size__general(s0, r, n):
    # ground_state_size, fixed: none (general form); 9 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _ground_state_size__general_body(s0, r, n)


def _ground_state_size__general_body(s0, r, n):
    root0, deficit0 = _positive_cubic_root__general(s0, r, n)
    x0 = np.tan(3.1415926535897931 / n)
    x1 = np.sqrt(n) * np.sqrt(x0)
    x2 = 2 * x1
    return np.where(np.greater_equal(s0, x2), 1, root0)


def _ground_state_size__n3(s0, r):
    # ground_state_size, fixed: n = 3; 1 operations, 0 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _ground_state_size__n3_body(s0, r)


def _ground_state_size__n3_body(s0, r):
    root0, deficit0 = _positive_cubic_root__n3(s0, r)
    return np.where(np.greater(s0, 4.559014113909555), 1, root0)


def _ground_state_size__n4(s0, r):
    # ground_state_size, fixed: n = 4; 1 operations, 0 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _ground_state_size__n4_body(s0, r)


def _ground_state_size__n4_body(s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    return np.where(np.greater_equal(s0, 4), 1, root0)


def _ground_state_size__n5(s0, r):
    # ground_state_size, fixed: n = 5; 1 operations, 0 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _ground_state_size__n5_body(s0, r)


def _ground_state_size__n5_body(s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    return np.where(np.greater(s0, 3.8119352775338693), 1, root0)


def _ground_state_size__n6(s0, r):
    # ground_state_size, fixed: n = 6; 1 operations, 0 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _ground_state_size__n6_body(s0, r)


def _ground_state_size__n6_body(s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    return np.where(np.greater(s0, 3.7224194364083982), 1, root0)


def _ground_state_size__n7(s0, r):
    # ground_state_size, fixed: n = 7; 1 operations, 0 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _ground_state_size__n7_body(s0, r)


def _ground_state_size__n7_body(s0, r):
    root0, deficit0 = _positive_cubic_root__n7(s0, r)
    return np.where(np.greater_equal(s0, 3.6720688074450352), 1, root0)


def _ground_state_size__n8(s0, r):
    # ground_state_size, fixed: n = 8; 1 operations, 0 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _ground_state_size__n8_body(s0, r)


def _ground_state_size__n8_body(s0, r):
    root0, deficit0 = _positive_cubic_root__n8(s0, r)
    return np.where(np.greater(s0, 3.6407188844978187), 1, root0)


def ground_state_deficit(s0: ArrayLike, r: ArrayLike, *, n: int = 6) -> float | np.ndarray:
    r"""Deficit of the ground-state size from 1, to full relative accuracy.

    .. math::

        1 - \ell = \begin{cases} 0 & \text{for}\: s_0 \geq 2 \sqrt{n}
        \sqrt{\tan{\left(\frac{\pi}{n} \right)}} \\\left(1 - \operatorname{root}_{+}\left[-
        \sqrt{n} r s_0 \sqrt{\tan{\left(\frac{\pi}{n} \right)}} + x^{3} + x \left(2 n r
        \tan{\left(\frac{\pi}{n} \right)} - 1\right)\right]\right) & \text{otherwise}
        \end{cases}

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
    1 - ell(s0, r; n), in units of sqrt(A0).

    1 - ell vanishes as s0 -> s0*(n) from below (linearly, about r s0* (s0* - s0)/(r s0*^2 +
    4)); forming 1 - ground_state_size would lose every digit there. This function keeps
    full relative accuracy for s0 within 1e-12 of s0*(n) for the closed-form n, whose s0* is
    carried as a two-term constant; for other n, s0*(n) is computed at run time and its
    rounding limits the relative accuracy to about 1e-16 s0*/(s0* - s0). Zero in the
    compatible regime.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:ground_state_deficit``
    - n = 3: ``eq:vm:ground_state_deficit:n3``
    - n = 4: ``eq:vm:ground_state_deficit:n4``
    - n = 5: ``eq:vm:ground_state_deficit:n5``
    - n = 6: ``eq:vm:ground_state_deficit:n6``
    - n = 7: ``eq:vm:ground_state_deficit:n7``
    - n = 8: ``eq:vm:ground_state_deficit:n8``

    Paper: appendix C (the same root as ground_state_size).
    Derived in: derive.physics.energy.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    if n == 3:
        return _rt.evaluate(_ground_state_deficit__n3, (s0, r), (_S0, _R))
    if n == 4:
        return _rt.evaluate(_ground_state_deficit__n4, (s0, r), (_S0, _R))
    if n == 5:
        return _rt.evaluate(_ground_state_deficit__n5, (s0, r), (_S0, _R))
    if n == 6:
        return _rt.evaluate(_ground_state_deficit__n6, (s0, r), (_S0, _R))
    if n == 7:
        return _rt.evaluate(_ground_state_deficit__n7, (s0, r), (_S0, _R))
    if n == 8:
        return _rt.evaluate(_ground_state_deficit__n8, (s0, r), (_S0, _R))
    return _rt.evaluate(_ground_state_deficit__general, (s0, r), (_S0, _R), extra=(n,))


def _ground_state_deficit__general(s0, r, n):
    # ground_state_deficit, fixed: none (general form); 9 operations, 3 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _ground_state_deficit__general_body(s0, r, n)


def _ground_state_deficit__general_body(s0, r, n):
    root0, deficit0 = _positive_cubic_root__general(s0, r, n)
    x0 = np.tan(3.1415926535897931 / n)
    x1 = np.sqrt(n) * np.sqrt(x0)
    x2 = 2 * x1
    return np.where(np.greater_equal(s0, x2), 0, deficit0)


def _ground_state_deficit__n3(s0, r):
    # ground_state_deficit, fixed: n = 3; 1 operations, 0 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _ground_state_deficit__n3_body(s0, r)


def _ground_state_deficit__n3_body(s0, r):
    root0, deficit0 = _positive_cubic_root__n3(s0, r)
    return np.where(np.greater(s0, 4.559014113909555), 0, deficit0)


def _ground_state_deficit__n4(s0, r):
    # ground_state_deficit, fixed: n = 4; 1 operations, 0 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _ground_state_deficit__n4_body(s0, r)


def _ground_state_deficit__n4_body(s0, r):
    root0, deficit0 = _positive_cubic_root__n4(s0, r)
    return np.where(np.greater_equal(s0, 4), 0, deficit0)


def _ground_state_deficit__n5(s0, r):
    # ground_state_deficit, fixed: n = 5; 1 operations, 0 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _ground_state_deficit__n5_body(s0, r)


def _ground_state_deficit__n5_body(s0, r):
    root0, deficit0 = _positive_cubic_root__n5(s0, r)
    return np.where(np.greater(s0, 3.8119352775338693), 0, deficit0)


def _ground_state_deficit__n6(s0, r):
    # ground_state_deficit, fixed: n = 6; 1 operations, 0 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _ground_state_deficit__n6_body(s0, r)


def _ground_state_deficit__n6_body(s0, r):
    root0, deficit0 = _positive_cubic_root__n6(s0, r)
    return np.where(np.greater(s0, 3.7224194364083982), 0, deficit0)


def _ground_state_deficit__n7(s0, r):
    # ground_state_deficit, fixed: n = 7; 1 operations, 0 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _ground_state_deficit__n7_body(s0, r)


def _ground_state_deficit__n7_body(s0, r):
    root0, deficit0 = _positive_cubic_root__n7(s0, r)
    return np.where(np.greater_equal(s0, 3.6720688074450352), 0, deficit0)


def _ground_state_deficit__n8(s0, r):
    # ground_state_deficit, fixed: n = 8; 1 operations, 0 intermediates
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # discarded branches
        return _ground_state_deficit__n8_body(s0, r)


def _ground_state_deficit__n8_body(s0, r):
    root0, deficit0 = _positive_cubic_root__n8(s0, r)
    return np.where(np.greater(s0, 3.6407188844978187), 0, deficit0)


def energy(
    eps: ArrayLike,
    theta: ArrayLike,
    s0: ArrayLike,
    r: ArrayLike,
    ell: ArrayLike,
    *,
    n: int = 6,
    phi: ArrayLike | None = None,
) -> float | np.ndarray:
    r"""Vertex-model energy of the deformed cell, in kappa_A A0^2.

    .. math::

        E = \frac{r \left(- s_0 + p\left(\epsilon,\theta,\ell\right)\right)^{2}}{2} +
        \frac{\left(a\left(\epsilon,\ell\right) - 1\right)^{2}}{2}

    Parameters
    ----------
    eps : float or array_like
        imposed isotropic strain (dilation > 0, compression < 0).
        Domain: (-1, inf).
    theta : float or array_like
        self-shear (tilt) angle of the cell, t = tan(theta).
        Domain: (-pi/2 = -1.5707963267948966, pi/2 = 1.5707963267948966).
    s0 : float or array_like
        target shape index P0/sqrt(A0).
        Domain: (0, inf).
    r : float or array_like
        rigidity ratio kappa_P/(kappa_A A0).
        Domain: [0, inf).
    ell : float or array_like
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
    E(eps, theta; s0, r, ell) = (a - 1)^2/2 + r (p - s0)^2/2.

    phi is the polygon's orientation relative to the shear axis: edge alpha points along 2
    pi alpha/n + phi. The default phi = pi/2 (one edge perpendicular to the shear axis) is
    the main text's hexagon; appendix C's edges have phi = 0. For theta != 0 the two differ:
    the perimeter is invariant under rotating the whole configuration, not under rotating
    the polygon relative to the shear axis.

    Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), per
    reference or current area, which size ell, how the moduli convert): the Conventions
    page, docs/conventions.md.

    Equations in tex/ (labels):

    - general form: ``eq:vm:energy``
    - n = 3: ``eq:vm:energy:n3``
    - n = 3, phi omitted: ``eq:vm:energy:n3_phidefault``
    - n = 4: ``eq:vm:energy:n4``
    - n = 4, phi omitted: ``eq:vm:energy:n4_phidefault``
    - n = 5: ``eq:vm:energy:n5``
    - n = 5, phi omitted: ``eq:vm:energy:n5_phidefault``
    - n = 6: ``eq:vm:energy:n6``
    - n = 6, phi omitted: ``eq:vm:energy:n6_phidefault``
    - n = 7: ``eq:vm:energy:n7``
    - n = 7, phi omitted: ``eq:vm:energy:n7_phidefault``
    - n = 8: ``eq:vm:energy:n8``
    - n = 8, phi omitted: ``eq:vm:energy:n8_phidefault``

    Paper: eqs. (2)-(3), the energy; appendix C, last energy (normalisation: see ERRATA.md).
    Derived in: derive.physics.energy.
    """
    n = _rt.integer("n", n, lower=3, upper=1000000)
    eps = _EPS.convert(eps)
    theta = _THETA.convert(theta)
    s0 = _S0.convert(s0)
    r = _R.convert(r)
    ell = _ELL.convert(ell)
    if phi is not None:
        phi = _PHI.convert(phi)
    if n == 3 and phi is None:
        return _rt.evaluate(
            _energy__n3_phidefault, (eps, theta, s0, r, ell), (_EPS, _THETA, _S0, _R, _ELL)
        )
    if n == 4 and phi is None:
        return _rt.evaluate(
            _energy__n4_phidefault, (eps, theta, s0, r, ell), (_EPS, _THETA, _S0, _R, _ELL)
        )
    if n == 5 and phi is None:
        return _rt.evaluate(
            _energy__n5_phidefault, (eps, theta, s0, r, ell), (_EPS, _THETA, _S0, _R, _ELL)
        )
    if n == 6 and phi is None:
        return _rt.evaluate(
            _energy__n6_phidefault, (eps, theta, s0, r, ell), (_EPS, _THETA, _S0, _R, _ELL)
        )
    if n == 7 and phi is None:
        return _rt.evaluate(
            _energy__n7_phidefault, (eps, theta, s0, r, ell), (_EPS, _THETA, _S0, _R, _ELL)
        )
    if n == 8 and phi is None:
        return _rt.evaluate(
            _energy__n8_phidefault, (eps, theta, s0, r, ell), (_EPS, _THETA, _S0, _R, _ELL)
        )
    if phi is None:
        phi = 1.5707963267948966
    if n == 3:
        return _rt.evaluate(
            _energy__n3, (eps, theta, s0, r, ell, phi), (_EPS, _THETA, _S0, _R, _ELL, _PHI)
        )
    if n == 4:
        return _rt.evaluate(
            _energy__n4, (eps, theta, s0, r, ell, phi), (_EPS, _THETA, _S0, _R, _ELL, _PHI)
        )
    if n == 5:
        return _rt.evaluate(
            _energy__n5, (eps, theta, s0, r, ell, phi), (_EPS, _THETA, _S0, _R, _ELL, _PHI)
        )
    if n == 6:
        return _rt.evaluate(
            _energy__n6, (eps, theta, s0, r, ell, phi), (_EPS, _THETA, _S0, _R, _ELL, _PHI)
        )
    if n == 7:
        return _rt.evaluate(
            _energy__n7, (eps, theta, s0, r, ell, phi), (_EPS, _THETA, _S0, _R, _ELL, _PHI)
        )
    if n == 8:
        return _rt.evaluate(
            _energy__n8, (eps, theta, s0, r, ell, phi), (_EPS, _THETA, _S0, _R, _ELL, _PHI)
        )
    return _rt.evaluate(
        _energy__general,
        (eps, theta, s0, r, ell, phi),
        (_EPS, _THETA, _S0, _R, _ELL, _PHI),
        extra=(n,),
    )


def _energy__general(eps, theta, s0, r, ell, phi, n):
    # energy, fixed: none (general form); 60 operations, 1 intermediates
    def _term0(alpha):
        y0 = np.sin(phi)
        y1 = 6.2831853071795862 * alpha / n
        y2 = np.cos(y1)
        y3 = np.cos(phi)
        y4 = np.sin(y1)
        y5 = y0 * y2 + y3 * y4
        return _rt.hypot(y5, -y0 * y4 + y2 * y3 + y5 * np.tan(theta))

    edge_sum0 = _rt.edge_sum(_term0, 0, n - 1)
    x0 = eps + 1
    return (1 / 2) * r * (
        2 * edge_sum0 * ell * x0 * np.sqrt(np.tan(3.1415926535897931 / n)) / np.sqrt(n) - s0
    ) ** 2 + (1 / 2) * (ell**2 * x0**2 - 1) ** 2


def _energy__n3(eps, theta, s0, r, ell, phi):
    # energy, fixed: n = 3; 37 operations, 10 intermediates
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
    return (1 / 2) * r * (
        1.5196713713031851
        * ell
        * x0
        * (
            _rt.hypot(x6, x3 * x6 - x7 + x8)
            + _rt.hypot(x9, x3 * x9 + x7 + x8)
            + _rt.hypot(x1 + x2 * x3, x2)
        )
        - s0
    ) ** 2 + (1 / 2) * (ell**2 * x0**2 - 1) ** 2


def _energy__n3_phidefault(eps, theta, s0, r, ell):
    # energy, fixed: n = 3, phi = default; 25 operations, 2 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    return (1 / 2) * r * (
        1.5196713713031851
        * ell
        * x0
        * (
            _rt.hypot(1, x1)
            + (1 / 2) * _rt.hypot(1, (x1 - 1.7320508075688772) - 1.0035084221806903e-16)
            + (1 / 2) * _rt.hypot(1, (x1 + 1.7320508075688772) + 1.0035084221806903e-16)
        )
        - s0
    ) ** 2 + (1 / 2) * (ell**2 * x0**2 - 1) ** 2


def _energy__n4(eps, theta, s0, r, ell, phi):
    # energy, fixed: n = 4; 26 operations, 4 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    return (1 / 2) * r * (
        ell * x0 * (2 * _rt.hypot(x1 + x2 * x3, x2) + 2 * _rt.hypot(x1 * x3 - x2, x1)) - s0
    ) ** 2 + (1 / 2) * (ell**2 * x0**2 - 1) ** 2


def _energy__n4_phidefault(eps, theta, s0, r, ell):
    # energy, fixed: n = 4, phi = default; 18 operations, 1 intermediates
    x0 = eps + 1
    return (1 / 2) * r * (ell * x0 * (2 * _rt.hypot(1, np.tan(theta)) + 2) - s0) ** 2 + (1 / 2) * (
        ell**2 * x0**2 - 1
    ) ** 2


def _energy__n5(eps, theta, s0, r, ell, phi):
    # energy, fixed: n = 5; 53 operations, 16 intermediates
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
    return (1 / 2) * r * (
        0.76238705550677388
        * ell
        * x0
        * (
            _rt.hypot(x11, x11 * x3 - x12 + x13)
            + _rt.hypot(x14, x14 * x3 + x7 + x8)
            + _rt.hypot(x15, x12 + x13 + x15 * x3)
            + _rt.hypot(x6, x3 * x6 - x7 + x8)
            + _rt.hypot(x1 + x2 * x3, x2)
        )
        - s0
    ) ** 2 + (1 / 2) * (ell**2 * x0**2 - 1) ** 2


def _energy__n5_phidefault(eps, theta, s0, r, ell):
    # energy, fixed: n = 5, phi = default; 33 operations, 2 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    # hi + lo = -3.0776835371752534026 (the rounding of hi added back)
    # hi + lo = -0.72654252800536088590 (the rounding of hi added back)
    # hi + lo = 0.72654252800536088590 (the rounding of hi added back)
    # hi + lo = 3.0776835371752534026 (the rounding of hi added back)
    return (1 / 2) * r * (
        0.76238705550677388
        * ell
        * x0
        * (
            _rt.hypot(1, x1)
            + 0.30901699437494745 * _rt.hypot(1, (x1 - 3.0776835371752536) + 1.5604510480123677e-16)
            + 0.80901699437494745 * _rt.hypot(1, (x1 - 0.7265425280053609) + 1.3283798985961028e-17)
            + 0.80901699437494745 * _rt.hypot(1, (x1 + 0.7265425280053609) - 1.3283798985961028e-17)
            + 0.30901699437494745 * _rt.hypot(1, (x1 + 3.0776835371752536) - 1.5604510480123677e-16)
        )
        - s0
    ) ** 2 + (1 / 2) * (ell**2 * x0**2 - 1) ** 2


def _energy__n6(eps, theta, s0, r, ell, phi):
    # energy, fixed: n = 6; 40 operations, 10 intermediates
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
    return (1 / 2) * r * (
        0.62040323940139974
        * ell
        * x0
        * (
            2 * _rt.hypot(x6, x3 * x6 - x7 + x8)
            + 2 * _rt.hypot(x9, x3 * x9 + x7 + x8)
            + 2 * _rt.hypot(x1 + x2 * x3, x2)
        )
        - s0
    ) ** 2 + (1 / 2) * (ell**2 * x0**2 - 1) ** 2


def _energy__n6_phidefault(eps, theta, s0, r, ell):
    # energy, fixed: n = 6, phi = default; 24 operations, 2 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    # hi + lo = -1.7320508075688772935 (the rounding of hi added back)
    # hi + lo = 1.7320508075688772935 (the rounding of hi added back)
    return (1 / 2) * r * (
        0.62040323940139974
        * ell
        * x0
        * (
            2 * _rt.hypot(1, x1)
            + _rt.hypot(1, (x1 - 1.7320508075688772) - 1.0035084221806903e-16)
            + _rt.hypot(1, (x1 + 1.7320508075688772) + 1.0035084221806903e-16)
        )
        - s0
    ) ** 2 + (1 / 2) * (ell**2 * x0**2 - 1) ** 2


def _energy__n7(eps, theta, s0, r, ell, phi):
    # energy, fixed: n = 7; 69 operations, 22 intermediates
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
    return (1 / 2) * r * (
        0.52458125820643353
        * ell
        * x0
        * (
            _rt.hypot(x11, x11 * x3 - x12 + x13)
            + _rt.hypot(x16, x16 * x3 - x17 + x18)
            + _rt.hypot(x19, x19 * x3 + x7 + x8)
            + _rt.hypot(x20, x12 + x13 + x20 * x3)
            + _rt.hypot(x21, x17 + x18 + x21 * x3)
            + _rt.hypot(x6, x3 * x6 - x7 + x8)
            + _rt.hypot(x1 + x2 * x3, x2)
        )
        - s0
    ) ** 2 + (1 / 2) * (ell**2 * x0**2 - 1) ** 2


def _energy__n7_phidefault(eps, theta, s0, r, ell):
    # energy, fixed: n = 7, phi = default; 41 operations, 2 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    # hi + lo = -4.3812862675348230724 (the rounding of hi added back)
    # hi + lo = -1.2539603376627038376 (the rounding of hi added back)
    # hi + lo = -0.48157461880752864433 (the rounding of hi added back)
    # hi + lo = 0.48157461880752864433 (the rounding of hi added back)
    # hi + lo = 1.2539603376627038376 (the rounding of hi added back)
    # hi + lo = 4.3812862675348230724 (the rounding of hi added back)
    return (1 / 2) * r * (
        0.52458125820643353
        * ell
        * x0
        * (
            _rt.hypot(1, x1)
            + 0.22252093395631439 * _rt.hypot(1, (x1 - 4.381286267534823) - 9.6671411668011828e-17)
            + 0.62348980185873348 * _rt.hypot(1, (x1 - 1.2539603376627038) - 7.6374130217680354e-17)
            + 0.90096886790241915
            * _rt.hypot(1, (x1 - 0.48157461880752866) + 2.0566691423264659e-17)
            + 0.90096886790241915
            * _rt.hypot(1, (x1 + 0.48157461880752866) - 2.0566691423264659e-17)
            + 0.62348980185873348 * _rt.hypot(1, (x1 + 1.2539603376627038) + 7.6374130217680354e-17)
            + 0.22252093395631439 * _rt.hypot(1, (x1 + 4.381286267534823) + 9.6671411668011828e-17)
        )
        - s0
    ) ** 2 + (1 / 2) * (ell**2 * x0**2 - 1) ** 2


def _energy__n8(eps, theta, s0, r, ell, phi):
    # energy, fixed: n = 8; 42 operations, 8 intermediates
    x0 = eps + 1
    x1 = np.cos(phi)
    x2 = np.sin(phi)
    x3 = np.tan(theta)
    x4 = 0.70710678118654757 * x2
    x5 = 0.70710678118654757 * x1
    x6 = x4 + x5
    x7 = x4 - x5
    return (1 / 2) * r * (
        0.45508986056222733
        * ell
        * x0
        * (
            2 * _rt.hypot(x6, x3 * x6 - x4 + x5)
            + 2 * _rt.hypot(x7, x3 * x7 + x6)
            + 2 * _rt.hypot(x1 + x2 * x3, x2)
            + 2 * _rt.hypot(x1 * x3 - x2, x1)
        )
        - s0
    ) ** 2 + (1 / 2) * (ell**2 * x0**2 - 1) ** 2


def _energy__n8_phidefault(eps, theta, s0, r, ell):
    # energy, fixed: n = 8, phi = default; 27 operations, 2 intermediates
    x0 = eps + 1
    x1 = np.tan(theta)
    return (1 / 2) * r * (
        0.45508986056222733
        * ell
        * x0
        * (
            2 * _rt.hypot(1, x1)
            + 1.4142135623730951 * _rt.hypot(1, x1 - 1)
            + 1.4142135623730951 * _rt.hypot(1, x1 + 1)
            + 2
        )
        - s0
    ) ** 2 + (1 / 2) * (ell**2 * x0**2 - 1) ** 2
