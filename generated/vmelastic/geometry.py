"""vmelastic.geometry: generated NumPy functions.

This file was written by `make derive` (python -m derive); do not edit it by hand.
Template: derive/emit/python/templates/module.py.jinja
Derived in: derive.geometry
SymPy 1.14.0
"""

import numpy as np

from . import _runtime as _rt

__all__ = ["polygon_area", "area", "perimeter", "isoperimetric_quotient"]


def polygon_area(ell0, n):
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
        Domain: integers >= 3.
        A scalar integer (not an array).
    
    Returns
    -------
    float or ndarray
        Broadcast over the array arguments; a float for scalar arguments.
    
    Raises
    ------
    ValueError
        If an argument is outside its domain or is not finite. NaN and infinities
        are rejected, not propagated: mask them before calling.
    
    Notes
    -----
    Derived from n triangles about the centre; equal to the shoelace area of the vertices
    built from the edges nu_alpha for every explicit n the pipeline derives.
    Paper: appendix C, A = (n/4) ell0^2 cot(pi/n).
    Derived in: derive.geometry.
    """
    ell0 = _rt.real("ell0", ell0, lower=0.0, lower_open=True, allowed="(0, inf)")
    n = _rt.integer("n", n, lower=3)
    return _rt.finish(_polygon_area__general(ell0, n), ell0)


def _polygon_area__general(ell0, n):
    # polygon_area, fixed: none (general form); 6 operations, 0 intermediates
    return ((1/4))*ell0**2*n*(1/(np.tan(3.1415926535897931/n)))


def area(eps, ell):
    r"""Rescaled area a of the deformed cell (units of A0).
    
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
        If an argument is outside its domain or is not finite. NaN and infinities
        are rejected, not propagated: mask them before calling.
    
    Notes
    -----
    Independent of theta (det F_theta = 1) and of n.
    Paper: section II, a = ell^2 (1 + eps)^2; appendix C, A = det(F) A_regular.
    Derived in: derive.geometry.
    """
    eps = _rt.real("eps", eps, lower=-1.0, lower_open=True, allowed="(-1, inf)")
    ell = _rt.real("ell", ell, lower=0.0, lower_open=True, allowed="(0, inf)")
    return _rt.finish(_area__general(eps, ell), eps, ell)


def _area__general(eps, ell):
    # area, fixed: none (general form); 4 operations, 0 intermediates
    return ell**2*(eps + 1)**2


def perimeter(eps, theta, ell=1.0, *, n=6, phi=None):
    r"""Rescaled perimeter p of the regular n-gon under dilation eps and self-shear theta.
    
    .. math::
    
        p = \frac{2 \ell \left(\epsilon + 1\right) \sqrt{\tan{\left(\frac{\pi}{n} \right)}} \sum_{\alpha=0}^{n - 1} \sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}}}{\sqrt{n}}
    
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
        Domain: integers >= 3.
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
        If an argument is outside its domain or is not finite. NaN and infinities
        are rejected, not propagated: mask them before calling.
    
    Notes
    -----
    phi is the polygon's orientation relative to the shear axis: edge alpha points along 2
    pi alpha/n + phi. The default phi = pi/2 (one edge perpendicular to the shear axis) is
    the main text's hexagon; appendix C's edges have phi = 0. For theta != 0 the two differ:
    the perimeter is invariant under rotating the whole configuration, not under rotating
    the polygon relative to the shear axis.
    Paper: eq. (3) (hexagon, main text; see ERRATA.md), appendix C (general n).
    Derived in: derive.geometry.
    """
    eps = _rt.real("eps", eps, lower=-1.0, lower_open=True, allowed="(-1, inf)")
    theta = _rt.real("theta", theta, lower=-1.5707963267948966, lower_open=False, upper=1.5707963267948966, upper_open=False, allowed="(-pi/2 = -1.5707963267948966, pi/2 = 1.5707963267948966)")
    ell = _rt.real("ell", ell, lower=0.0, lower_open=True, allowed="(0, inf)")
    n = _rt.integer("n", n, lower=3)
    if phi is not None:
        phi = _rt.real("phi", phi, allowed="(-inf, inf)")
    if n == 3 and phi is None:
        return _rt.finish(_perimeter__n3_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 4 and phi is None:
        return _rt.finish(_perimeter__n4_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 5 and phi is None:
        return _rt.finish(_perimeter__n5_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 6 and phi is None:
        return _rt.finish(_perimeter__n6_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 7 and phi is None:
        return _rt.finish(_perimeter__n7_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 8 and phi is None:
        return _rt.finish(_perimeter__n8_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if phi is None:
        phi = 1.5707963267948966
    if n == 3:
        return _rt.finish(_perimeter__n3(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 4:
        return _rt.finish(_perimeter__n4(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 5:
        return _rt.finish(_perimeter__n5(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 6:
        return _rt.finish(_perimeter__n6(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 7:
        return _rt.finish(_perimeter__n7(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 8:
        return _rt.finish(_perimeter__n8(eps, theta, ell, phi), eps, theta, ell, phi)
    return _rt.finish(_perimeter__general(eps, theta, ell, n, phi), eps, theta, ell, phi)


def _perimeter__general(eps, theta, ell, n, phi):
    # perimeter, fixed: none (general form); 28 operations, 0 intermediates
    def _term0(alpha):
        y0 = 6.2831853071795862*alpha/n + phi
        y1 = np.sin(y0)
        return np.hypot(y1*np.tan(theta) + np.cos(y0), y1)

    edge_sum0 = _rt.edge_sum(_term0, 0, n - 1)
    return 2*edge_sum0*ell*(eps + 1)*np.sqrt(np.tan(3.1415926535897931/n))/np.sqrt(n)


def _perimeter__n3(eps, theta, ell, phi):
    # perimeter, fixed: n = 3; 24 operations, 6 intermediates
    x0 = np.sin(phi)
    x1 = np.tan(theta)
    x2 = (phi + 1.0471975511965979) - 1.072081766451091e-16
    x3 = np.sin(x2)
    x4 = (phi + 0.52359877559829893) - 5.3604088322554549e-17
    x5 = np.cos(x4)
    return 1.5196713713031851*ell*(eps + 1)*(np.hypot(x0*x1 + np.cos(phi), x0) + np.hypot(x1*x3 + np.cos(x2), x3) + np.hypot(x1*x5 - np.sin(x4), x5))


def _perimeter__n3_phidefault(eps, theta, ell):
    # perimeter, fixed: n = 3, phi = default; 14 operations, 1 intermediates
    x0 = np.tan(theta)
    return 1.5196713713031851*ell*(eps + 1)*(np.hypot(1, x0) + ((1/2))*np.hypot(1, (x0 - 1.7320508075688772) - 1.0035084221806903e-16) + ((1/2))*np.hypot(1, (x0 + 1.7320508075688772) + 1.0035084221806903e-16))


def _perimeter__n4(eps, theta, ell, phi):
    # perimeter, fixed: n = 4; 15 operations, 3 intermediates
    x0 = np.cos(phi)
    x1 = np.sin(phi)
    x2 = np.tan(theta)
    return ell*(eps + 1)*(2*np.hypot(x0 + x1*x2, x1) + 2*np.hypot(x0*x2 - x1, x0))


def _perimeter__n4_phidefault(eps, theta, ell):
    # perimeter, fixed: n = 4, phi = default; 7 operations, 0 intermediates
    return ell*(eps + 1)*(2*np.hypot(1, np.tan(theta)) + 2)


def _perimeter__n5(eps, theta, ell, phi):
    # perimeter, fixed: n = 5; 38 operations, 10 intermediates
    x0 = np.sin(phi)
    x1 = np.tan(theta)
    x2 = (phi + 0.62831853071795862) + 2.4492935982947062e-17
    x3 = np.sin(x2)
    x4 = (phi + 1.2566370614359172) + 4.8985871965894125e-17
    x5 = np.sin(x4)
    x6 = (phi + 0.31415926535897931) + 1.2246467991473531e-17
    x7 = np.cos(x6)
    x8 = (phi + 0.94247779607693793) + 3.6739403974420595e-17
    x9 = np.cos(x8)
    return 0.76238705550677388*ell*(eps + 1)*(np.hypot(x0*x1 + np.cos(phi), x0) + np.hypot(x1*x3 + np.cos(x2), x3) + np.hypot(x1*x5 + np.cos(x4), x5) + np.hypot(x1*x7 - np.sin(x6), x7) + np.hypot(x1*x9 - np.sin(x8), x9))


def _perimeter__n5_phidefault(eps, theta, ell):
    # perimeter, fixed: n = 5, phi = default; 22 operations, 1 intermediates
    x0 = np.tan(theta)
    return 0.76238705550677388*ell*(eps + 1)*(np.hypot(1, x0) + 0.30901699437494745*np.hypot(1, (x0 - 3.0776835371752536) + 1.5604510480123677e-16) + 0.80901699437494745*np.hypot(1, (x0 - 0.7265425280053609) + 1.3283798985961028e-17) + 0.80901699437494745*np.hypot(1, (x0 + 0.7265425280053609) - 1.3283798985961028e-17) + 0.30901699437494745*np.hypot(1, (x0 + 3.0776835371752536) - 1.5604510480123677e-16))


def _perimeter__n6(eps, theta, ell, phi):
    # perimeter, fixed: n = 6; 27 operations, 6 intermediates
    x0 = np.sin(phi)
    x1 = np.tan(theta)
    x2 = (phi + 1.0471975511965979) - 1.072081766451091e-16
    x3 = np.sin(x2)
    x4 = (phi + 0.52359877559829893) - 5.3604088322554549e-17
    x5 = np.cos(x4)
    return 0.62040323940139974*ell*(eps + 1)*(2*np.hypot(x0*x1 + np.cos(phi), x0) + 2*np.hypot(x1*x3 + np.cos(x2), x3) + 2*np.hypot(x1*x5 - np.sin(x4), x5))


def _perimeter__n6_phidefault(eps, theta, ell):
    # perimeter, fixed: n = 6, phi = default; 13 operations, 1 intermediates
    x0 = np.tan(theta)
    return 0.62040323940139974*ell*(eps + 1)*(2*np.hypot(1, x0) + np.hypot(1, (x0 - 1.7320508075688772) - 1.0035084221806903e-16) + np.hypot(1, (x0 + 1.7320508075688772) + 1.0035084221806903e-16))


def _perimeter__n7(eps, theta, ell, phi):
    # perimeter, fixed: n = 7; 52 operations, 14 intermediates
    x0 = np.sin(phi)
    x1 = np.tan(theta)
    x2 = (phi + 0.44879895051282759) + 1.7494954273533617e-17
    x3 = np.sin(x2)
    x4 = (phi + 0.89759790102565518) + 3.4989908547067234e-17
    x5 = np.sin(x4)
    x6 = (phi + 1.3463968515384828) + 5.2484862820600853e-17
    x7 = np.sin(x6)
    x8 = (phi + 0.22439947525641379) + 8.7474771367668084e-18
    x9 = np.cos(x8)
    x10 = (phi + 0.67319842576924138) + 2.6242431410300427e-17
    x11 = np.cos(x10)
    x12 = (phi + 1.121997376282069) + 4.373738568383404e-17
    x13 = np.cos(x12)
    return 0.52458125820643353*ell*(eps + 1)*(np.hypot(x0*x1 + np.cos(phi), x0) + np.hypot(x1*x11 - np.sin(x10), x11) + np.hypot(x1*x13 - np.sin(x12), x13) + np.hypot(x1*x3 + np.cos(x2), x3) + np.hypot(x1*x5 + np.cos(x4), x5) + np.hypot(x1*x7 + np.cos(x6), x7) + np.hypot(x1*x9 - np.sin(x8), x9))


def _perimeter__n7_phidefault(eps, theta, ell):
    # perimeter, fixed: n = 7, phi = default; 30 operations, 1 intermediates
    x0 = np.tan(theta)
    return 0.52458125820643353*ell*(eps + 1)*(np.hypot(1, x0) + 0.22252093395631439*np.hypot(1, (x0 - 4.381286267534823) - 9.6671411668011828e-17) + 0.62348980185873348*np.hypot(1, (x0 - 1.2539603376627038) - 7.6374130217680354e-17) + 0.90096886790241915*np.hypot(1, (x0 - 0.48157461880752866) + 2.0566691423264659e-17) + 0.90096886790241915*np.hypot(1, (x0 + 0.48157461880752866) - 2.0566691423264659e-17) + 0.62348980185873348*np.hypot(1, (x0 + 1.2539603376627038) + 7.6374130217680354e-17) + 0.22252093395631439*np.hypot(1, (x0 + 4.381286267534823) + 9.6671411668011828e-17))


def _perimeter__n8(eps, theta, ell, phi):
    # perimeter, fixed: n = 8; 29 operations, 6 intermediates
    x0 = np.cos(phi)
    x1 = np.sin(phi)
    x2 = np.tan(theta)
    x3 = (phi + 0.78539816339744828) + 3.061616997868383e-17
    x4 = np.cos(x3)
    x5 = np.sin(x3)
    return 0.45508986056222733*ell*(eps + 1)*(2*np.hypot(x0 + x1*x2, x1) + 2*np.hypot(x0*x2 - x1, x0) + 2*np.hypot(x2*x4 - x5, x4) + 2*np.hypot(x2*x5 + x4, x5))


def _perimeter__n8_phidefault(eps, theta, ell):
    # perimeter, fixed: n = 8, phi = default; 16 operations, 1 intermediates
    x0 = np.tan(theta)
    return 0.45508986056222733*ell*(eps + 1)*(2*np.hypot(1, x0) + 1.4142135623730951*np.hypot(1, x0 - 1) + 1.4142135623730951*np.hypot(1, x0 + 1) + 2)


def isoperimetric_quotient(n):
    r"""Isoperimetric quotient s0*(n) = P/sqrt(A) of the regular n-gon.
    
    .. math::
    
        s_0^{*} = 2 \sqrt{n} \sqrt{\tan{\left(\frac{\pi}{n} \right)}}
    
    Parameters
    ----------
    n : int
        number of sides of the regular polygon.
        Domain: integers >= 3.
        A scalar integer (not an array).
    
    Returns
    -------
    float or ndarray
        Broadcast over the array arguments; a float for scalar arguments.
    
    Raises
    ------
    ValueError
        If an argument is outside its domain or is not finite. NaN and infinities
        are rejected, not propagated: mask them before calling.
    
    Notes
    -----
    Tends to 2 sqrt(pi) as n -> infinity (the disc).
    Paper: eq. (1), eq:isoperimetric.
    Derived in: derive.geometry.
    """
    n = _rt.integer("n", n, lower=3)
    return _rt.finish(_isoperimetric_quotient__general(n), )


def _isoperimetric_quotient__general(n):
    # isoperimetric_quotient, fixed: none (general form); 8 operations, 0 intermediates
    return 2*np.sqrt(n)*np.sqrt(np.tan(3.1415926535897931/n))
