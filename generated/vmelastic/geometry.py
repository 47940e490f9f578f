"""vmelastic.geometry: generated NumPy functions.

This file was written by `make derive` (python -m derive); do not edit it by hand.
Template: derive/emit/python/templates/module.py.jinja
Derived in: derive.geometry
SymPy 1.14.0
"""

import numpy as np

from . import _runtime as _rt

__all__ = ["polygon_area", "area", "perimeter", "isoperimetric_quotient", "perimeter_d2_eps_theta", "perimeter_d2_theta", "perimeter_d_eps", "perimeter_d_theta"]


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
    # perimeter, fixed: none (general form); 49 operations, 0 intermediates
    def _term0(alpha):
        y0 = np.sin(phi)
        y1 = 6.2831853071795862*alpha/n
        y2 = np.cos(y1)
        y3 = np.cos(phi)
        y4 = np.sin(y1)
        y5 = y0*y2 + y3*y4
        return np.hypot(y5, -y0*y4 + y2*y3 + y5*np.tan(theta))

    edge_sum0 = _rt.edge_sum(_term0, 0, n - 1)
    return 2*edge_sum0*ell*(eps + 1)*np.sqrt(np.tan(3.1415926535897931/n))/np.sqrt(n)


def _perimeter__n3(eps, theta, ell, phi):
    # perimeter, fixed: n = 3; 26 operations, 9 intermediates
    x0 = np.cos(phi)
    x1 = np.sin(phi)
    x2 = np.tan(theta)
    x3 = 0.8660254037844386*x0
    x4 = ((1/2))*x1
    x5 = x3 + x4
    x6 = 0.8660254037844386*x1
    x7 = ((1/2))*x0
    x8 = -x3 + x4
    return 1.5196713713031851*ell*(eps + 1)*(np.hypot(x5, x2*x5 - x6 + x7) + np.hypot(x8, x2*x8 + x6 + x7) + np.hypot(x0 + x1*x2, x1))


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
    # perimeter, fixed: n = 5; 42 operations, 15 intermediates
    x0 = np.cos(phi)
    x1 = np.sin(phi)
    x2 = np.tan(theta)
    x3 = 0.30901699437494745*x1
    x4 = 0.95105651629515353*x0
    x5 = x3 + x4
    x6 = 0.95105651629515353*x1
    x7 = 0.30901699437494745*x0
    x8 = 0.80901699437494745*x1
    x9 = 0.58778525229247314*x0
    x10 = x8 + x9
    x11 = 0.58778525229247314*x1
    x12 = 0.80901699437494745*x0
    x13 = x3 - x4
    x14 = x8 - x9
    return 0.76238705550677388*ell*(eps + 1)*(np.hypot(x10, x10*x2 - x11 + x12) + np.hypot(x13, x13*x2 + x6 + x7) + np.hypot(x14, x11 + x12 + x14*x2) + np.hypot(x5, x2*x5 - x6 + x7) + np.hypot(x0 + x1*x2, x1))


def _perimeter__n5_phidefault(eps, theta, ell):
    # perimeter, fixed: n = 5, phi = default; 22 operations, 1 intermediates
    x0 = np.tan(theta)
    return 0.76238705550677388*ell*(eps + 1)*(np.hypot(1, x0) + 0.30901699437494745*np.hypot(1, (x0 - 3.0776835371752536) + 1.5604510480123677e-16) + 0.80901699437494745*np.hypot(1, (x0 - 0.7265425280053609) + 1.3283798985961028e-17) + 0.80901699437494745*np.hypot(1, (x0 + 0.7265425280053609) - 1.3283798985961028e-17) + 0.30901699437494745*np.hypot(1, (x0 + 3.0776835371752536) - 1.5604510480123677e-16))


def _perimeter__n6(eps, theta, ell, phi):
    # perimeter, fixed: n = 6; 29 operations, 9 intermediates
    x0 = np.cos(phi)
    x1 = np.sin(phi)
    x2 = np.tan(theta)
    x3 = 0.8660254037844386*x0
    x4 = ((1/2))*x1
    x5 = x3 + x4
    x6 = 0.8660254037844386*x1
    x7 = ((1/2))*x0
    x8 = -x3 + x4
    return 0.62040323940139974*ell*(eps + 1)*(2*np.hypot(x5, x2*x5 - x6 + x7) + 2*np.hypot(x8, x2*x8 + x6 + x7) + 2*np.hypot(x0 + x1*x2, x1))


def _perimeter__n6_phidefault(eps, theta, ell):
    # perimeter, fixed: n = 6, phi = default; 13 operations, 1 intermediates
    x0 = np.tan(theta)
    return 0.62040323940139974*ell*(eps + 1)*(2*np.hypot(1, x0) + np.hypot(1, (x0 - 1.7320508075688772) - 1.0035084221806903e-16) + np.hypot(1, (x0 + 1.7320508075688772) + 1.0035084221806903e-16))


def _perimeter__n7(eps, theta, ell, phi):
    # perimeter, fixed: n = 7; 58 operations, 21 intermediates
    x0 = np.cos(phi)
    x1 = np.sin(phi)
    x2 = np.tan(theta)
    x3 = 0.22252093395631439*x1
    x4 = 0.97492791218182362*x0
    x5 = x3 + x4
    x6 = 0.97492791218182362*x1
    x7 = 0.22252093395631439*x0
    x8 = 0.62348980185873348*x1
    x9 = 0.7818314824680298*x0
    x10 = x8 + x9
    x11 = 0.7818314824680298*x1
    x12 = 0.62348980185873348*x0
    x13 = 0.90096886790241915*x1
    x14 = 0.43388373911755812*x0
    x15 = x13 + x14
    x16 = 0.43388373911755812*x1
    x17 = 0.90096886790241915*x0
    x18 = x3 - x4
    x19 = x8 - x9
    x20 = x13 - x14
    return 0.52458125820643353*ell*(eps + 1)*(np.hypot(x10, x10*x2 - x11 + x12) + np.hypot(x15, x15*x2 - x16 + x17) + np.hypot(x18, x18*x2 + x6 + x7) + np.hypot(x19, x11 + x12 + x19*x2) + np.hypot(x20, x16 + x17 + x2*x20) + np.hypot(x5, x2*x5 - x6 + x7) + np.hypot(x0 + x1*x2, x1))


def _perimeter__n7_phidefault(eps, theta, ell):
    # perimeter, fixed: n = 7, phi = default; 30 operations, 1 intermediates
    x0 = np.tan(theta)
    return 0.52458125820643353*ell*(eps + 1)*(np.hypot(1, x0) + 0.22252093395631439*np.hypot(1, (x0 - 4.381286267534823) - 9.6671411668011828e-17) + 0.62348980185873348*np.hypot(1, (x0 - 1.2539603376627038) - 7.6374130217680354e-17) + 0.90096886790241915*np.hypot(1, (x0 - 0.48157461880752866) + 2.0566691423264659e-17) + 0.90096886790241915*np.hypot(1, (x0 + 0.48157461880752866) - 2.0566691423264659e-17) + 0.62348980185873348*np.hypot(1, (x0 + 1.2539603376627038) + 7.6374130217680354e-17) + 0.22252093395631439*np.hypot(1, (x0 + 4.381286267534823) + 9.6671411668011828e-17))


def _perimeter__n8(eps, theta, ell, phi):
    # perimeter, fixed: n = 8; 31 operations, 7 intermediates
    x0 = np.cos(phi)
    x1 = np.sin(phi)
    x2 = np.tan(theta)
    x3 = 0.70710678118654757*x1
    x4 = 0.70710678118654757*x0
    x5 = x3 + x4
    x6 = x3 - x4
    return 0.45508986056222733*ell*(eps + 1)*(2*np.hypot(x5, x2*x5 - x3 + x4) + 2*np.hypot(x6, x2*x6 + x5) + 2*np.hypot(x0 + x1*x2, x1) + 2*np.hypot(x0*x2 - x1, x0))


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


def perimeter_d2_eps_theta(eps, theta, ell=1.0, *, n=6, phi=None):
    r"""Mixed derivative d^2p/d eps d theta = (dp/d theta)/(1 + eps).
    
    .. math::
    
        perimeter_{d2 eps \theta} = \frac{2 \ell \left(\tan^{2}{\left(\theta \right)} + 1\right) \tan{\left(\theta \right)} \sqrt{\tan{\left(\frac{\pi}{n} \right)}} \sum_{\alpha=0}^{n - 1} \begin{cases} \frac{\left(2 \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} + \frac{\sin^{4}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan^{2}{\left(\theta \right)}}{\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}} + \sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + 1}\right) \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}}{\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}} \left(\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}} + 1\right)} & \text{for}\: \sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} \geq -1 \\\frac{\left(\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}} + 2 \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} - \sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} - 1\right) \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}}{\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}} \left(\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}} + 1\right)} & \text{otherwise} \end{cases}}{\sqrt{n}}
    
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
    Same form as dp/d theta. phi is the polygon's orientation relative to the shear axis:
    edge alpha points along 2 pi alpha/n + phi. The default phi = pi/2 (one edge
    perpendicular to the shear axis) is the main text's hexagon; appendix C's edges have phi
    = 0. For theta != 0 the two differ: the perimeter is invariant under rotating the whole
    configuration, not under rotating the polygon relative to the shear axis.
    Paper: section III (the coupling of strain and tilt).
    Derived in: derive.geometry.
    """
    eps = _rt.real("eps", eps, lower=-1.0, lower_open=True, allowed="(-1, inf)")
    theta = _rt.real("theta", theta, lower=-1.5707963267948966, lower_open=False, upper=1.5707963267948966, upper_open=False, allowed="(-pi/2 = -1.5707963267948966, pi/2 = 1.5707963267948966)")
    ell = _rt.real("ell", ell, lower=0.0, lower_open=True, allowed="(0, inf)")
    n = _rt.integer("n", n, lower=3)
    if phi is not None:
        phi = _rt.real("phi", phi, allowed="(-inf, inf)")
    if n == 3 and phi is None:
        return _rt.finish(_perimeter_d2_eps_theta__n3_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 4 and phi is None:
        return _rt.finish(_perimeter_d2_eps_theta__n4_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 5 and phi is None:
        return _rt.finish(_perimeter_d2_eps_theta__n5_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 6 and phi is None:
        return _rt.finish(_perimeter_d2_eps_theta__n6_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 7 and phi is None:
        return _rt.finish(_perimeter_d2_eps_theta__n7_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 8 and phi is None:
        return _rt.finish(_perimeter_d2_eps_theta__n8_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if phi is None:
        phi = 1.5707963267948966
    if n == 3:
        return _rt.finish(_perimeter_d2_eps_theta__n3(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 4:
        return _rt.finish(_perimeter_d2_eps_theta__n4(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 5:
        return _rt.finish(_perimeter_d2_eps_theta__n5(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 6:
        return _rt.finish(_perimeter_d2_eps_theta__n6(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 7:
        return _rt.finish(_perimeter_d2_eps_theta__n7(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 8:
        return _rt.finish(_perimeter_d2_eps_theta__n8(eps, theta, ell, phi), eps, theta, ell, phi)
    return _rt.finish(_perimeter_d2_eps_theta__general(eps, theta, ell, n, phi), eps, theta, ell, phi)


def _perimeter_d2_eps_theta__general(eps, theta, ell, n, phi):
    # perimeter_d2_eps_theta, fixed: none (general form); 402 operations, 1 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_eps_theta__general_body(eps, theta, ell, n, phi)


def _perimeter_d2_eps_theta__general_body(eps, theta, ell, n, phi):
    def _term0(alpha):
        y0 = np.sin(phi)
        y1 = 6.2831853071795862*alpha/n
        y2 = np.cos(y1)
        y3 = np.cos(phi)
        y4 = np.sin(y1)
        y5 = y0*y2 + y3*y4
        y6 = y5**2
        y7 = np.tan(theta)
        y8 = y0*y4
        y9 = y5*y7
        y10 = y9*(y2*y3 - y8)
        y11 = y2*y3 - y8 + y9
        y12 = np.hypot(y5, y11)
        y13 = y12 + 1
        y14 = y6/(y13*np.sqrt(y11**2 + y6))
        return np.where(np.greater_equal(y10, -1), y14*(y5**4*y7**2/(y10 + y13) + 2*y6), y14*(-y10 + y12 + 2*y6 - 1))

    edge_sum0 = _rt.edge_sum(_term0, 0, n - 1)
    x0 = np.tan(theta)
    return 2*edge_sum0*ell*x0*(x0**2 + 1)*np.sqrt(np.tan(3.1415926535897931/n))/np.sqrt(n)


def _perimeter_d2_eps_theta__n3(eps, theta, ell, phi):
    # perimeter_d2_eps_theta, fixed: n = 3; 89 operations, 30 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_eps_theta__n3_body(eps, theta, ell, phi)


def _perimeter_d2_eps_theta__n3_body(eps, theta, ell, phi):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = np.sin(phi)
    x3 = x2**2
    x4 = np.cos(phi)
    x5 = x0*x2
    x6 = x4 + x5
    x7 = np.hypot(x6, x2)
    x8 = x7 + 1
    x9 = x4*x5
    x10 = 0.8660254037844386*x4
    x11 = ((1/2))*x2
    x12 = x10 + x11
    x13 = x12**2
    x14 = 0.8660254037844386*x2
    x15 = ((1/2))*x4
    x16 = x0*x12
    x17 = -x14 + x15 + x16
    x18 = np.hypot(x12, x17)
    x19 = x18 + 1
    x20 = x16*(-x14 + x15)
    x21 = -x10 + x11
    x22 = -x21
    x23 = x22**2
    x24 = x0*x22
    x25 = x14 + x15
    x26 = -x24 + x25
    x27 = np.hypot(x21, x26)
    x28 = x27 + 1
    x29 = x24*x25
    return 1.5196713713031851*ell*x0*(x1 + 1)*(x13*(2*x13 + np.where(np.greater_equal(x20, -1), x1*x12**4/(x19 + x20), x18 - x20 - 1))/(x19*np.sqrt(x13 + x17**2)) + x23*(2*x23 + np.where(np.less_equal(x29, 1), x1*x22**4/(x28 - x29), x27 + x29 - 1))/(x28*np.sqrt(x23 + x26**2)) + x3*(2*x3 + np.where(np.greater_equal(x9, -1), x1*x2**4/(x8 + x9), x7 - x9 - 1))/(x8*np.sqrt(x3 + x6**2)))


def _perimeter_d2_eps_theta__n3_phidefault(eps, theta, ell):
    # perimeter_d2_eps_theta, fixed: n = 3, phi = default; 61 operations, 14 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_eps_theta__n3_phidefault_body(eps, theta, ell)


def _perimeter_d2_eps_theta__n3_phidefault_body(eps, theta, ell):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = x1 + 1
    x3 = 1/(np.hypot(1, x0) + 1)
    x4 = ((1/2))*x0
    x5 = (x4 - 0.8660254037844386) - 5.0175421109034514e-17
    x6 = np.hypot((1/2), x5)
    x7 = x6 + 1
    x8 = 0.4330127018922193*x0
    x9 = ((1/16))*x1
    x10 = 1.7320508075688772*x0
    x11 = (x4 + 0.8660254037844386) + 5.0175421109034514e-17
    x12 = np.hypot((1/2), x11)
    x13 = x12 + 1
    return 1.5196713713031851*ell*x0*x2*((((1/4))*np.where(np.less_equal(x10, 4), x9/(x7 - x8), x6 + x8 - 1) + (1/8))/(x7*np.sqrt(x5**2 + (1/4))) + x3*(x1*x3 + 2)/np.sqrt(x2) + (((1/4))*np.where(np.greater_equal(x10, -4), x9/(x13 + x8), x12 - x8 - 1) + (1/8))/(x13*np.sqrt(x11**2 + (1/4))))


def _perimeter_d2_eps_theta__n4(eps, theta, ell, phi):
    # perimeter_d2_eps_theta, fixed: n = 4; 55 operations, 16 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_eps_theta__n4_body(eps, theta, ell, phi)


def _perimeter_d2_eps_theta__n4_body(eps, theta, ell, phi):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = np.sin(phi)
    x3 = x2**2
    x4 = np.cos(phi)
    x5 = x0*x2
    x6 = x4 + x5
    x7 = np.hypot(x6, x2)
    x8 = x7 + 1
    x9 = x4*x5
    x10 = x3*(2*x3 + np.where(np.greater_equal(x9, -1), x1*x2**4/(x8 + x9), x7 - x9 - 1))/x8
    x11 = x4**2
    x12 = -x0*x4 + x2
    x13 = np.hypot(x12, x4)
    x14 = x13 + 1
    x15 = x11*(2*x11 + np.where(np.less_equal(x9, 1), x1*x4**4/(x14 - x9), x13 + x9 - 1))/x14
    return ell*x0*(x1 + 1)*(2*x10/np.sqrt(x3 + x6**2) + 2*x15/np.sqrt(x11 + x12**2))


def _perimeter_d2_eps_theta__n4_phidefault(eps, theta, ell):
    # perimeter_d2_eps_theta, fixed: n = 4, phi = default; 12 operations, 3 intermediates
    x0 = np.tan(theta)
    x1 = np.hypot(1, x0)
    x2 = 1/(x1 + 1)
    return 2*ell*x0*x1*x2*(x0**2*x2 + 2)


def _perimeter_d2_eps_theta__n5(eps, theta, ell, phi):
    # perimeter_d2_eps_theta, fixed: n = 5; 155 operations, 52 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_eps_theta__n5_body(eps, theta, ell, phi)


def _perimeter_d2_eps_theta__n5_body(eps, theta, ell, phi):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = np.sin(phi)
    x3 = x2**2
    x4 = np.cos(phi)
    x5 = x0*x2
    x6 = x4 + x5
    x7 = np.hypot(x6, x2)
    x8 = x7 + 1
    x9 = x4*x5
    x10 = 0.30901699437494745*x2
    x11 = 0.95105651629515353*x4
    x12 = x10 + x11
    x13 = x12**2
    x14 = 0.95105651629515353*x2
    x15 = 0.30901699437494745*x4
    x16 = x0*x12
    x17 = -x14 + x15 + x16
    x18 = np.hypot(x12, x17)
    x19 = x18 + 1
    x20 = -x14 + 0.30901699437494745*x4
    x21 = x16*x20
    x22 = 0.80901699437494745*x2
    x23 = 0.58778525229247314*x4
    x24 = x22 + x23
    x25 = x24**2
    x26 = 0.58778525229247314*x2
    x27 = 0.80901699437494745*x4
    x28 = x0*x24
    x29 = -x26 + x27 + x28
    x30 = np.hypot(x24, x29)
    x31 = x30 + 1
    x32 = -x26 + x27
    x33 = x28*x32
    x34 = x22 - x23
    x35 = -x34
    x36 = x35**2
    x37 = x0*x35
    x38 = x26 + x27
    x39 = -x37 + x38
    x40 = np.hypot(x34, x39)
    x41 = x40 + 1
    x42 = x37*x38
    x43 = x10 - x11
    x44 = -x43
    x45 = x44**2
    x46 = x0*x44
    x47 = x14 + x15
    x48 = -x46 + x47
    x49 = np.hypot(x43, x48)
    x50 = x49 + 1
    x51 = x46*x47
    return 0.76238705550677388*ell*x0*(x1 + 1)*(x13*(2*x13 + np.where(np.greater_equal(x21, -1), x1*x12**4/(x19 + x21), -x0*x12*x20 + x18 - 1))/(x19*np.sqrt(x13 + x17**2)) + x25*(2*x25 + np.where(np.greater_equal(x33, -1), x1*x24**4/(x31 + x33), -x0*x24*x32 + x30 - 1))/(x31*np.sqrt(x25 + x29**2)) + x3*(2*x3 + np.where(np.greater_equal(x9, -1), x1*x2**4/(x8 + x9), x7 - x9 - 1))/(x8*np.sqrt(x3 + x6**2)) + x36*(2*x36 + np.where(np.less_equal(x42, 1), x1*x35**4/(-x0*x35*x38 + x41), x40 + x42 - 1))/(x41*np.sqrt(x36 + x39**2)) + x45*(2*x45 + np.where(np.less_equal(x51, 1), x1*x44**4/(-x0*x44*x47 + x50), x49 + x51 - 1))/(x50*np.sqrt(x45 + x48**2)))


def _perimeter_d2_eps_theta__n5_phidefault(eps, theta, ell):
    # perimeter_d2_eps_theta, fixed: n = 5, phi = default; 92 operations, 22 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_eps_theta__n5_phidefault_body(eps, theta, ell)


def _perimeter_d2_eps_theta__n5_phidefault_body(eps, theta, ell):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = x1 + 1
    x3 = 1/(np.hypot(1, x0) + 1)
    x4 = 0.80901699437494745*x0
    x5 = (x4 - 0.58778525229247314) + 7.9347508381900201e-18
    x6 = np.hypot(0.80901699437494745, x5)
    x7 = x6 + 1
    x8 = 0.47552825814757677*x0
    x9 = 0.42838137289060529*x1
    x10 = (x4 + 0.58778525229247314) - 7.9347508381900201e-18
    x11 = np.hypot(0.80901699437494745, x10)
    x12 = x11 + 1
    x13 = 0.30901699437494745*x0
    x14 = (x13 - 0.95105651629515353) - 4.0934500900087295e-17
    x15 = np.hypot(0.30901699437494745, x14)
    x16 = x15 + 1
    x17 = 0.29389262614623657*x0
    x18 = 0.0091186271093947162*x1
    x19 = (x13 + 0.95105651629515353) + 4.0934500900087295e-17
    x20 = np.hypot(0.30901699437494745, x19)
    x21 = x20 + 1
    return 0.76238705550677388*ell*x0*x2*(0.65450849718747373*((np.where(np.less_equal(x8, 1), x9/(x7 - x8), x6 + x8 - 1) + 1.3090169943749475) - 2.7160576018412531e-17)/(x7*np.sqrt((x5**2 + 0.65450849718747373) - 1.3580288009206265e-17)) + 0.095491502812526288*((np.where(np.greater_equal(x17, -1), x18/(x17 + x21), -x17 + x20 - 1) + 0.19098300562505258) - 5.9499959721638411e-19)/(x21*np.sqrt((x19**2 + 0.095491502812526288) - 2.9749979860819206e-19)) + x3*(x1*x3 + 2)/np.sqrt(x2) + 0.095491502812526288*((np.where(np.less_equal(x17, 1), x18/(x16 - x17), x15 + x17 - 1) + 0.19098300562505258) - 5.9499959721638411e-19)/(x16*np.sqrt((x14**2 + 0.095491502812526288) - 2.9749979860819206e-19)) + 0.65450849718747373*((np.where(np.greater_equal(x8, -1), x9/(x12 + x8), x11 - x8 - 1) + 1.3090169943749475) - 2.7160576018412531e-17)/(x12*np.sqrt((x10**2 + 0.65450849718747373) - 1.3580288009206265e-17)))


def _perimeter_d2_eps_theta__n6(eps, theta, ell, phi):
    # perimeter_d2_eps_theta, fixed: n = 6; 92 operations, 33 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_eps_theta__n6_body(eps, theta, ell, phi)


def _perimeter_d2_eps_theta__n6_body(eps, theta, ell, phi):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = np.sin(phi)
    x3 = x2**2
    x4 = np.cos(phi)
    x5 = x0*x2
    x6 = x4 + x5
    x7 = np.hypot(x6, x2)
    x8 = x7 + 1
    x9 = x4*x5
    x10 = x3*(2*x3 + np.where(np.greater_equal(x9, -1), x1*x2**4/(x8 + x9), x7 - x9 - 1))/x8
    x11 = 0.8660254037844386*x4
    x12 = ((1/2))*x2
    x13 = x11 + x12
    x14 = x13**2
    x15 = 0.8660254037844386*x2
    x16 = ((1/2))*x4
    x17 = x0*x13
    x18 = -x15 + x16 + x17
    x19 = np.hypot(x13, x18)
    x20 = x19 + 1
    x21 = x17*(-x15 + x16)
    x22 = x14*(2*x14 + np.where(np.greater_equal(x21, -1), x1*x13**4/(x20 + x21), x19 - x21 - 1))/x20
    x23 = -x11 + x12
    x24 = -x23
    x25 = x24**2
    x26 = x0*x24
    x27 = x15 + x16
    x28 = -x26 + x27
    x29 = np.hypot(x23, x28)
    x30 = x29 + 1
    x31 = x26*x27
    x32 = x25*(2*x25 + np.where(np.less_equal(x31, 1), x1*x24**4/(x30 - x31), x29 + x31 - 1))/x30
    return 0.62040323940139974*ell*x0*(x1 + 1)*(2*x10/np.sqrt(x3 + x6**2) + 2*x22/np.sqrt(x14 + x18**2) + 2*x32/np.sqrt(x25 + x28**2))


def _perimeter_d2_eps_theta__n6_phidefault(eps, theta, ell):
    # perimeter_d2_eps_theta, fixed: n = 6, phi = default; 64 operations, 16 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_eps_theta__n6_phidefault_body(eps, theta, ell)


def _perimeter_d2_eps_theta__n6_phidefault_body(eps, theta, ell):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = x1 + 1
    x3 = 1/(np.hypot(1, x0) + 1)
    x4 = ((1/2))*x0
    x5 = (x4 - 0.8660254037844386) - 5.0175421109034514e-17
    x6 = np.hypot((1/2), x5)
    x7 = x6 + 1
    x8 = 0.4330127018922193*x0
    x9 = ((1/16))*x1
    x10 = 1.7320508075688772*x0
    x11 = (((1/4))*np.where(np.less_equal(x10, 4), x9/(x7 - x8), x6 + x8 - 1) + (1/8))/x7
    x12 = (x4 + 0.8660254037844386) + 5.0175421109034514e-17
    x13 = np.hypot((1/2), x12)
    x14 = x13 + 1
    x15 = (((1/4))*np.where(np.greater_equal(x10, -4), x9/(x14 + x8), x13 - x8 - 1) + (1/8))/x14
    return 0.62040323940139974*ell*x0*x2*(2*x11/np.sqrt(x5**2 + (1/4)) + 2*x15/np.sqrt(x12**2 + (1/4)) + 2*x3*(x1*x3 + 2)/np.sqrt(x2))


def _perimeter_d2_eps_theta__n7(eps, theta, ell, phi):
    # perimeter_d2_eps_theta, fixed: n = 7; 210 operations, 70 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_eps_theta__n7_body(eps, theta, ell, phi)


def _perimeter_d2_eps_theta__n7_body(eps, theta, ell, phi):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = np.sin(phi)
    x3 = x2**2
    x4 = np.cos(phi)
    x5 = x0*x2
    x6 = x4 + x5
    x7 = np.hypot(x6, x2)
    x8 = x7 + 1
    x9 = x4*x5
    x10 = 0.62348980185873348*x2
    x11 = 0.7818314824680298*x4
    x12 = x10 + x11
    x13 = x12**2
    x14 = 0.7818314824680298*x2
    x15 = 0.62348980185873348*x4
    x16 = x0*x12
    x17 = -x14 + x15 + x16
    x18 = np.hypot(x12, x17)
    x19 = x18 + 1
    x20 = x16*(-x14 + 0.62348980185873348*x4)
    x21 = 0.22252093395631439*x2
    x22 = 0.97492791218182362*x4
    x23 = x21 + x22
    x24 = x23**2
    x25 = 0.97492791218182362*x2
    x26 = 0.22252093395631439*x4
    x27 = x0*x23
    x28 = -x25 + x26 + x27
    x29 = np.hypot(x23, x28)
    x30 = x29 + 1
    x31 = x27*(-x25 + x26)
    x32 = 0.90096886790241915*x2
    x33 = 0.43388373911755812*x4
    x34 = x32 + x33
    x35 = x34**2
    x36 = 0.43388373911755812*x2
    x37 = 0.90096886790241915*x4
    x38 = x0*x34
    x39 = -x36 + x37 + x38
    x40 = np.hypot(x34, x39)
    x41 = x40 + 1
    x42 = x38*(-x36 + x37)
    x43 = x32 - x33
    x44 = -x43
    x45 = x44**2
    x46 = x0*x44
    x47 = x36 + x37
    x48 = -x46 + x47
    x49 = np.hypot(x43, x48)
    x50 = x49 + 1
    x51 = x46*x47
    x52 = x21 - x22
    x53 = -x52
    x54 = x53**2
    x55 = x0*x53
    x56 = x25 + x26
    x57 = -x55 + x56
    x58 = np.hypot(x52, x57)
    x59 = x58 + 1
    x60 = x55*x56
    x61 = x10 - x11
    x62 = -x61
    x63 = x62**2
    x64 = x0*x62
    x65 = x14 + x15
    x66 = -x64 + x65
    x67 = np.hypot(x61, x66)
    x68 = x67 + 1
    x69 = x64*x65
    return 0.52458125820643353*ell*x0*(x1 + 1)*(x13*(2*x13 + np.where(np.greater_equal(x20, -1), x1*x12**4/(x19 + x20), x18 - x20 - 1))/(x19*np.sqrt(x13 + x17**2)) + x24*(2*x24 + np.where(np.greater_equal(x31, -1), x1*x23**4/(x30 + x31), x29 - x31 - 1))/(x30*np.sqrt(x24 + x28**2)) + x3*(2*x3 + np.where(np.greater_equal(x9, -1), x1*x2**4/(x8 + x9), x7 - x9 - 1))/(x8*np.sqrt(x3 + x6**2)) + x35*(2*x35 + np.where(np.greater_equal(x42, -1), x1*x34**4/(x41 + x42), x40 - x42 - 1))/(x41*np.sqrt(x35 + x39**2)) + x45*(2*x45 + np.where(np.less_equal(x51, 1), x1*x44**4/(-x0*x44*x47 + x50), x49 + x51 - 1))/(x50*np.sqrt(x45 + x48**2)) + x54*(2*x54 + np.where(np.less_equal(x60, 1), x1*x53**4/(-x0*x53*x56 + x59), x58 + x60 - 1))/(x59*np.sqrt(x54 + x57**2)) + x63*(2*x63 + np.where(np.less_equal(x69, 1), x1*x62**4/(-x0*x62*x65 + x68), x67 + x69 - 1))/(x68*np.sqrt(x63 + x66**2)))


def _perimeter_d2_eps_theta__n7_phidefault(eps, theta, ell):
    # perimeter_d2_eps_theta, fixed: n = 7, phi = default; 130 operations, 31 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_eps_theta__n7_phidefault_body(eps, theta, ell)


def _perimeter_d2_eps_theta__n7_phidefault_body(eps, theta, ell):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = x1 + 1
    x3 = 1/(np.hypot(1, x0) + 1)
    x4 = 0.90096886790241915*x0
    x5 = (x4 - 0.43388373911755812) - 7.4071890789466767e-20
    x6 = np.hypot(x5, 0.90096886790241915)
    x7 = x6 + 1
    x8 = 0.3909157412340149*x0
    x9 = 0.65892978418482751*x1
    x10 = 0.22252093395631439*x0
    x11 = (x10 - 0.97492791218182362) + 1.2323837650624249e-17
    x12 = np.hypot(x11, 0.22252093395631439)
    x13 = x12 + 1
    x14 = 0.21694186955877906*x0
    x15 = 0.002451791281132128*x1
    x16 = (x4 + 0.43388373911755812) + 7.4071890789466767e-20
    x17 = np.hypot(x16, 0.90096886790241915)
    x18 = x17 + 1
    x19 = (x10 + 0.97492791218182362) - 1.2323837650624249e-17
    x20 = np.hypot(x19, 0.22252093395631439)
    x21 = x20 + 1
    x22 = 0.62348980185873348*x0
    x23 = (x22 - 0.7818314824680298) - 5.0743203625828678e-18
    x24 = np.hypot(x23, 0.62348980185873348)
    x25 = x24 + 1
    x26 = 0.48746395609091181*x0
    x27 = 0.1511184245340404*x1
    x28 = (x22 + 0.7818314824680298) + 5.0743203625828678e-18
    x29 = np.hypot(x28, 0.62348980185873348)
    x30 = x29 + 1
    return 0.52458125820643353*ell*x0*x2*(0.8117449009293668*((np.where(np.less_equal(x8, 1), x9/(x7 - x8), x6 + x8 - 1) + 1.6234898018587336) - 6.3861303257106693e-17)/(x7*np.sqrt((x5**2 + 0.8117449009293668) - 3.1930651628553347e-17)) + 0.38873953302184278*((np.where(np.greater_equal(x26, -1), x27/(x26 + x30), -x26 + x29 - 1) + 0.77747906604368555) + 4.4098656404037202e-17)/(x30*np.sqrt((x28**2 + 0.38873953302184278) + 2.2049328202018601e-17)) + 0.38873953302184278*((np.where(np.less_equal(x26, 1), x27/(x25 - x26), x24 + x26 - 1) + 0.77747906604368555) + 4.4098656404037202e-17)/(x25*np.sqrt((x23**2 + 0.38873953302184278) + 2.2049328202018601e-17)) + 0.049515566048790434*((np.where(np.greater_equal(x14, -1), x15/(x14 + x21), -x14 + x20 - 1) + 0.099031132097580868) + 5.8848590452550344e-18)/(x21*np.sqrt((x19**2 + 0.049515566048790434) + 2.9424295226275172e-18)) + x3*(x1*x3 + 2)/np.sqrt(x2) + 0.8117449009293668*((np.where(np.greater_equal(x8, -1), x9/(x18 + x8), x17 - x8 - 1) + 1.6234898018587336) - 6.3861303257106693e-17)/(x18*np.sqrt((x16**2 + 0.8117449009293668) - 3.1930651628553347e-17)) + 0.049515566048790434*((np.where(np.less_equal(x14, 1), x15/(x13 - x14), x12 + x14 - 1) + 0.099031132097580868) + 5.8848590452550344e-18)/(x13*np.sqrt((x11**2 + 0.049515566048790434) + 2.9424295226275172e-18)))


def _perimeter_d2_eps_theta__n8(eps, theta, ell, phi):
    # perimeter_d2_eps_theta, fixed: n = 8; 110 operations, 33 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_eps_theta__n8_body(eps, theta, ell, phi)


def _perimeter_d2_eps_theta__n8_body(eps, theta, ell, phi):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = np.sin(phi)
    x3 = x2**2
    x4 = np.cos(phi)
    x5 = x0*x2
    x6 = x4 + x5
    x7 = np.hypot(x6, x2)
    x8 = x7 + 1
    x9 = x4*x5
    x10 = x3*(2*x3 + np.where(np.greater_equal(x9, -1), x1*x2**4/(x8 + x9), x7 - x9 - 1))/x8
    x11 = x4**2
    x12 = -x0*x4 + x2
    x13 = np.hypot(x12, x4)
    x14 = x13 + 1
    x15 = x11*(2*x11 + np.where(np.less_equal(x9, 1), x1*x4**4/(x14 - x9), x13 + x9 - 1))/x14
    x16 = 0.70710678118654757*x2
    x17 = 0.70710678118654757*x4
    x18 = x16 + x17
    x19 = x18**2
    x20 = x0*x18
    x21 = -x16 + x17 + x20
    x22 = np.hypot(x18, x21)
    x23 = x22 + 1
    x24 = x16 - x17
    x25 = -x24
    x26 = x20*x25
    x27 = x19*(2*x19 + np.where(np.greater_equal(x26, -1), x1*x18**4/(x23 + x26), x22 - x26 - 1))/x23
    x28 = x25**2
    x29 = -x0*x25 + x18
    x30 = np.hypot(x24, x29)
    x31 = x30 + 1
    x32 = x28*(2*x28 + np.where(np.less_equal(x26, 1), x1*x25**4/(-x26 + x31), x26 + x30 - 1))/x31
    return 0.45508986056222733*ell*x0*(x1 + 1)*(2*x10/np.sqrt(x3 + x6**2) + 2*x15/np.sqrt(x11 + x12**2) + 2*x27/np.sqrt(x19 + x21**2) + 2*x32/np.sqrt(x28 + x29**2))


def _perimeter_d2_eps_theta__n8_phidefault(eps, theta, ell):
    # perimeter_d2_eps_theta, fixed: n = 8, phi = default; 61 operations, 15 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_eps_theta__n8_phidefault_body(eps, theta, ell)


def _perimeter_d2_eps_theta__n8_phidefault_body(eps, theta, ell):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = x1 + 1
    x3 = 1/(np.hypot(1, x0) + 1)
    x4 = 0.70710678118654757*x0
    x5 = (x4 - 0.70710678118654757) + 4.8336466567264567e-17
    x6 = np.hypot(0.70710678118654757, x5)
    x7 = x6 + 1
    x8 = ((1/2))*x0
    x9 = ((1/4))*x1
    x10 = (((1/2))*np.where(np.less_equal(x0, 2), x9/(x7 - x8), x6 + x8 - 1) + (1/2))/x7
    x11 = (x4 + 0.70710678118654757) - 4.8336466567264567e-17
    x12 = np.hypot(0.70710678118654757, x11)
    x13 = x12 + 1
    x14 = (((1/2))*np.where(np.greater_equal(x0, -2), x9/(x13 + x8), x12 - x8 - 1) + (1/2))/x13
    return 0.45508986056222733*ell*x0*x2*(2*x10/np.sqrt(x5**2 + (1/2)) + 2*x14/np.sqrt(x11**2 + (1/2)) + 2*x3*(x1*x3 + 2)/np.sqrt(x2))


def perimeter_d2_theta(eps, theta, ell=1.0, *, n=6, phi=None):
    r"""Second tilt derivative of the perimeter, d^2p/d theta^2.
    
    .. math::
    
        perimeter_{d2 \theta} = \frac{2 \ell \left(\epsilon + 1\right) \left(\left(\tan^{2}{\left(\theta \right)} + 1\right)^{2} \sum_{\alpha=0}^{n - 1} \frac{\sin^{4}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}}{\left(\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}\right)^{\frac{3}{2}}} + 2 \left(\tan^{2}{\left(\theta \right)} + 1\right) \tan^{2}{\left(\theta \right)} \sum_{\alpha=0}^{n - 1} \begin{cases} \frac{\left(2 \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} + \frac{\sin^{4}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan^{2}{\left(\theta \right)}}{\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}} + \sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + 1}\right) \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}}{\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}} \left(\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}} + 1\right)} & \text{for}\: \sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} \geq -1 \\\frac{\left(\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}} + 2 \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} - \sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} - 1\right) \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}}{\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}} \left(\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}} + 1\right)} & \text{otherwise} \end{cases}\right) \sqrt{\tan{\left(\frac{\pi}{n} \right)}}}{\sqrt{n}}
    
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
    Edge terms s^4/g^3 (radicands grouped: no difference of u^2/(1+u^2)^(3/2) and
    1/sqrt(1+u^2)) plus 2 tan^2(theta) sec^2 times the first-derivative sum: every term non-
    negative. Ill-conditioned by nature only as |theta| -> pi/2, through tan. phi is the
    polygon's orientation relative to the shear axis: edge alpha points along 2 pi alpha/n +
    phi. The default phi = pi/2 (one edge perpendicular to the shear axis) is the main
    text's hexagon; appendix C's edges have phi = 0. For theta != 0 the two differ: the
    perimeter is invariant under rotating the whole configuration, not under rotating the
    polygon relative to the shear axis.
    Paper: section IV (alpha = r (p - s0) d^2p/d theta^2 at theta = 0).
    Derived in: derive.geometry.
    """
    eps = _rt.real("eps", eps, lower=-1.0, lower_open=True, allowed="(-1, inf)")
    theta = _rt.real("theta", theta, lower=-1.5707963267948966, lower_open=False, upper=1.5707963267948966, upper_open=False, allowed="(-pi/2 = -1.5707963267948966, pi/2 = 1.5707963267948966)")
    ell = _rt.real("ell", ell, lower=0.0, lower_open=True, allowed="(0, inf)")
    n = _rt.integer("n", n, lower=3)
    if phi is not None:
        phi = _rt.real("phi", phi, allowed="(-inf, inf)")
    if n == 3 and phi is None:
        return _rt.finish(_perimeter_d2_theta__n3_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 4 and phi is None:
        return _rt.finish(_perimeter_d2_theta__n4_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 5 and phi is None:
        return _rt.finish(_perimeter_d2_theta__n5_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 6 and phi is None:
        return _rt.finish(_perimeter_d2_theta__n6_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 7 and phi is None:
        return _rt.finish(_perimeter_d2_theta__n7_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 8 and phi is None:
        return _rt.finish(_perimeter_d2_theta__n8_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if phi is None:
        phi = 1.5707963267948966
    if n == 3:
        return _rt.finish(_perimeter_d2_theta__n3(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 4:
        return _rt.finish(_perimeter_d2_theta__n4(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 5:
        return _rt.finish(_perimeter_d2_theta__n5(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 6:
        return _rt.finish(_perimeter_d2_theta__n6(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 7:
        return _rt.finish(_perimeter_d2_theta__n7(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 8:
        return _rt.finish(_perimeter_d2_theta__n8(eps, theta, ell, phi), eps, theta, ell, phi)
    return _rt.finish(_perimeter_d2_theta__general(eps, theta, ell, n, phi), eps, theta, ell, phi)


def _perimeter_d2_theta__general(eps, theta, ell, n, phi):
    # perimeter_d2_theta, fixed: none (general form); 462 operations, 2 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_theta__general_body(eps, theta, ell, n, phi)


def _perimeter_d2_theta__general_body(eps, theta, ell, n, phi):
    def _term0(alpha):
        y0 = np.sin(phi)
        y1 = 6.2831853071795862*alpha/n
        y2 = np.cos(y1)
        y3 = np.cos(phi)
        y4 = np.sin(y1)
        y5 = y0*y2 + y3*y4
        return y5**4/(np.sqrt(y5**2 + (-y0*y4 + y2*y3 + y5*np.tan(theta))**2)*(y5**2 + (-y0*y4 + y2*y3 + y5*np.tan(theta))**2))

    edge_sum0 = _rt.edge_sum(_term0, 0, n - 1)
    def _term1(alpha):
        y0 = np.sin(phi)
        y1 = 6.2831853071795862*alpha/n
        y2 = np.cos(y1)
        y3 = np.cos(phi)
        y4 = np.sin(y1)
        y5 = y0*y2 + y3*y4
        y6 = y5**2
        y7 = np.tan(theta)
        y8 = y0*y4
        y9 = y5*y7
        y10 = y9*(y2*y3 - y8)
        y11 = y2*y3 - y8 + y9
        y12 = np.hypot(y5, y11)
        y13 = y12 + 1
        y14 = y6/(y13*np.sqrt(y11**2 + y6))
        return np.where(np.greater_equal(y10, -1), y14*(y5**4*y7**2/(y10 + y13) + 2*y6), y14*(-y10 + y12 + 2*y6 - 1))

    edge_sum1 = _rt.edge_sum(_term1, 0, n - 1)
    x0 = np.tan(theta)**2
    x1 = x0 + 1
    return 2*ell*(eps + 1)*(edge_sum0*x1**2 + 2*edge_sum1*x0*x1)*np.sqrt(np.tan(3.1415926535897931/n))/np.sqrt(n)


def _perimeter_d2_theta__n3(eps, theta, ell, phi):
    # perimeter_d2_theta, fixed: n = 3; 108 operations, 35 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_theta__n3_body(eps, theta, ell, phi)


def _perimeter_d2_theta__n3_body(eps, theta, ell, phi):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = x1 + 1
    x3 = np.sin(phi)
    x4 = x3**4
    x5 = x3**2
    x6 = np.cos(phi)
    x7 = x0*x3
    x8 = x6 + x7
    x9 = x5 + x8**2
    x10 = ((1/2))*x3
    x11 = x10 - 0.8660254037844386*x6
    x12 = -x11
    x13 = x12**4
    x14 = x12**2
    x15 = 0.8660254037844386*x3
    x16 = ((1/2))*x6
    x17 = x15 + x16
    x18 = -x0*x12 + x17
    x19 = x14 + x18**2
    x20 = x10 + 0.8660254037844386*x6
    x21 = x20**4
    x22 = x20**2
    x23 = x0*x20
    x24 = -x15 + x16 + x23
    x25 = x22 + x24**2
    x26 = np.hypot(x8, x3)
    x27 = x26 + 1
    x28 = x6*x7
    x29 = np.hypot(x20, x24)
    x30 = x29 + 1
    x31 = x23*(-x15 + x16)
    x32 = np.hypot(x11, x18)
    x33 = x32 + 1
    x34 = x0*x12*x17
    return 1.5196713713031851*ell*(eps + 1)*(2*x1*x2*(x14*(2*x14 + np.where(np.less_equal(x34, 1), x1*x13/(x33 - x34), x32 + x34 - 1))/(np.sqrt(x19)*x33) + x22*(2*x22 + np.where(np.greater_equal(x31, -1), x1*x21/(x30 + x31), x29 - x31 - 1))/(np.sqrt(x25)*x30) + x5*(2*x5 + np.where(np.greater_equal(x28, -1), x1*x4/(x27 + x28), x26 - x28 - 1))/(x27*np.sqrt(x9))) + x2**2*(x13/(np.sqrt(x19)*(x19)) + x21/(np.sqrt(x25)*(x25)) + x4/(np.sqrt(x9)*(x9))))


def _perimeter_d2_theta__n3_phidefault(eps, theta, ell):
    # perimeter_d2_theta, fixed: n = 3, phi = default; 80 operations, 16 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_theta__n3_phidefault_body(eps, theta, ell)


def _perimeter_d2_theta__n3_phidefault_body(eps, theta, ell):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = x1 + 1
    x3 = ((1/2))*x0
    x4 = (x3 - 0.8660254037844386) - 5.0175421109034514e-17
    x5 = x4**2 + (1/4)
    x6 = (x3 + 0.8660254037844386) + 5.0175421109034514e-17
    x7 = x6**2 + (1/4)
    x8 = 1/(np.hypot(1, x0) + 1)
    x9 = np.hypot((1/2), x4)
    x10 = x9 + 1
    x11 = 0.4330127018922193*x0
    x12 = ((1/16))*x1
    x13 = 1.7320508075688772*x0
    x14 = np.hypot((1/2), x6)
    x15 = x14 + 1
    return 1.5196713713031851*ell*(eps + 1)*(2*x1*x2*(x8*(x1*x8 + 2)/np.sqrt(x2) + (((1/4))*np.where(np.greater_equal(x13, -4), x12/(x11 + x15), -x11 + x14 - 1) + (1/8))/(x15*np.sqrt(x7)) + (((1/4))*np.where(np.less_equal(x13, 4), x12/(x10 - x11), x11 + x9 - 1) + (1/8))/(x10*np.sqrt(x5))) + x2**2*(((1/16))/(np.sqrt(x7)*(x7)) + ((1/16))/(np.sqrt(x5)*(x5)) + x2**((-3/2))))


def _perimeter_d2_theta__n4(eps, theta, ell, phi):
    # perimeter_d2_theta, fixed: n = 4; 86 operations, 23 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_theta__n4_body(eps, theta, ell, phi)


def _perimeter_d2_theta__n4_body(eps, theta, ell, phi):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = x1 + 1
    x3 = np.sin(phi)
    x4 = x3**4
    x5 = x3**2
    x6 = np.cos(phi)
    x7 = x0*x3
    x8 = x6 + x7
    x9 = x5 + x8**2
    x10 = x6**4
    x11 = x6**2
    x12 = -x0*x6 + x3
    x13 = x11 + x12**2
    x14 = x11 + x12**2
    x15 = x5 + x8**2
    x16 = np.hypot(x8, x3)
    x17 = x16 + 1
    x18 = x6*x7
    x19 = x5*(2*x5 + np.where(np.greater_equal(x18, -1), x1*x4/(x17 + x18), x16 - x18 - 1))/x17
    x20 = np.hypot(x12, x6)
    x21 = x20 + 1
    x22 = x11*(2*x11 + np.where(np.less_equal(x18, 1), x1*x10/(-x18 + x21), x18 + x20 - 1))/x21
    return ell*(eps + 1)*(2*x1*x2*(x19/np.sqrt(x9) + x19/np.sqrt(x15) + x22/np.sqrt(x14) + x22/np.sqrt(x13)) + x2**2*(x10/(np.sqrt(x14)*(x14)) + x10/(np.sqrt(x13)*(x13)) + x4/(np.sqrt(x9)*(x9)) + x4/(np.sqrt(x15)*(x15))))


def _perimeter_d2_theta__n4_phidefault(eps, theta, ell):
    # perimeter_d2_theta, fixed: n = 4, phi = default; 14 operations, 3 intermediates
    x0 = np.tan(theta)
    x1 = np.hypot(1, x0)
    x2 = x0**2/(x1 + 1)
    return ell*(eps + 1)*(4*x1*x2*(x2 + 2) + 2*x1)


def _perimeter_d2_theta__n5(eps, theta, ell, phi):
    # perimeter_d2_theta, fixed: n = 5; 183 operations, 60 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_theta__n5_body(eps, theta, ell, phi)


def _perimeter_d2_theta__n5_body(eps, theta, ell, phi):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = x1 + 1
    x3 = np.sin(phi)
    x4 = x3**4
    x5 = x3**2
    x6 = np.cos(phi)
    x7 = x0*x3
    x8 = x6 + x7
    x9 = x5 + x8**2
    x10 = 0.80901699437494745*x3
    x11 = x10 - 0.58778525229247314*x6
    x12 = -x11
    x13 = x12**4
    x14 = x12**2
    x15 = 0.58778525229247314*x3
    x16 = 0.80901699437494745*x6
    x17 = x15 + x16
    x18 = -x0*x12 + x17
    x19 = x14 + x18**2
    x20 = 0.30901699437494745*x3
    x21 = x20 + 0.95105651629515353*x6
    x22 = x21**4
    x23 = x21**2
    x24 = 0.95105651629515353*x3
    x25 = 0.30901699437494745*x6
    x26 = x0*x21
    x27 = -x24 + x25 + x26
    x28 = x23 + x27**2
    x29 = x20 - 0.95105651629515353*x6
    x30 = -x29
    x31 = x30**4
    x32 = x30**2
    x33 = x0*x30
    x34 = x24 + x25
    x35 = -x33 + x34
    x36 = x32 + x35**2
    x37 = x10 + 0.58778525229247314*x6
    x38 = x37**4
    x39 = x37**2
    x40 = x0*x37
    x41 = -x15 + x16 + x40
    x42 = x39 + x41**2
    x43 = np.hypot(x8, x3)
    x44 = x43 + 1
    x45 = x6*x7
    x46 = np.hypot(x21, x27)
    x47 = x46 + 1
    x48 = -x24 + 0.30901699437494745*x6
    x49 = x26*x48
    x50 = np.hypot(x37, x41)
    x51 = x50 + 1
    x52 = -x15 + x16
    x53 = x40*x52
    x54 = np.hypot(x11, x18)
    x55 = x54 + 1
    x56 = x0*x12*x17
    x57 = np.hypot(x29, x35)
    x58 = x57 + 1
    x59 = x33*x34
    return 0.76238705550677388*ell*(eps + 1)*(2*x1*x2*(x14*(2*x14 + np.where(np.less_equal(x56, 1), x1*x13/(-x0*x12*x17 + x55), x54 + x56 - 1))/(np.sqrt(x19)*x55) + x23*(2*x23 + np.where(np.greater_equal(x49, -1), x1*x22/(x47 + x49), -x0*x21*x48 + x46 - 1))/(np.sqrt(x28)*x47) + x32*(2*x32 + np.where(np.less_equal(x59, 1), x1*x31/(-x0*x30*x34 + x58), x57 + x59 - 1))/(np.sqrt(x36)*x58) + x39*(2*x39 + np.where(np.greater_equal(x53, -1), x1*x38/(x51 + x53), -x0*x37*x52 + x50 - 1))/(np.sqrt(x42)*x51) + x5*(2*x5 + np.where(np.greater_equal(x45, -1), x1*x4/(x44 + x45), x43 - x45 - 1))/(x44*np.sqrt(x9))) + x2**2*(x13/(np.sqrt(x19)*(x19)) + x22/(np.sqrt(x28)*(x28)) + x31/(np.sqrt(x36)*(x36)) + x38/(np.sqrt(x42)*(x42)) + x4/(np.sqrt(x9)*(x9))))


def _perimeter_d2_theta__n5_phidefault(eps, theta, ell):
    # perimeter_d2_theta, fixed: n = 5, phi = default; 117 operations, 26 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_theta__n5_phidefault_body(eps, theta, ell)


def _perimeter_d2_theta__n5_phidefault_body(eps, theta, ell):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = x1 + 1
    x3 = 0.80901699437494745*x0
    x4 = (x3 - 0.58778525229247314) + 7.9347508381900201e-18
    x5 = (x4**2 + 0.65450849718747373) - 1.3580288009206265e-17
    x6 = (x3 + 0.58778525229247314) - 7.9347508381900201e-18
    x7 = (x6**2 + 0.65450849718747373) - 1.3580288009206265e-17
    x8 = 0.30901699437494745*x0
    x9 = (x8 - 0.95105651629515353) - 4.0934500900087295e-17
    x10 = (x9**2 + 0.095491502812526288) - 2.9749979860819206e-19
    x11 = (x8 + 0.95105651629515353) + 4.0934500900087295e-17
    x12 = (x11**2 + 0.095491502812526288) - 2.9749979860819206e-19
    x13 = 1/(np.hypot(1, x0) + 1)
    x14 = np.hypot(0.80901699437494745, x4)
    x15 = x14 + 1
    x16 = 0.47552825814757677*x0
    x17 = 0.42838137289060529*x1
    x18 = np.hypot(0.80901699437494745, x6)
    x19 = x18 + 1
    x20 = np.hypot(0.30901699437494745, x9)
    x21 = x20 + 1
    x22 = 0.29389262614623657*x0
    x23 = 0.0091186271093947162*x1
    x24 = np.hypot(0.30901699437494745, x11)
    x25 = x24 + 1
    return 0.76238705550677388*ell*(eps + 1)*(2*x1*x2*(x13*(x1*x13 + 2)/np.sqrt(x2) + 0.65450849718747373*((np.where(np.greater_equal(x16, -1), x17/(x16 + x19), -x16 + x18 - 1) + 1.3090169943749475) - 2.7160576018412531e-17)/(x19*np.sqrt(x7)) + 0.65450849718747373*((np.where(np.less_equal(x16, 1), x17/(x15 - x16), x14 + x16 - 1) + 1.3090169943749475) - 2.7160576018412531e-17)/(x15*np.sqrt(x5)) + 0.095491502812526288*((np.where(np.greater_equal(x22, -1), x23/(x22 + x25), -x22 + x24 - 1) + 0.19098300562505258) - 5.9499959721638411e-19)/(np.sqrt(x12)*x25) + 0.095491502812526288*((np.where(np.less_equal(x22, 1), x23/(x21 - x22), x20 + x22 - 1) + 0.19098300562505258) - 5.9499959721638411e-19)/(np.sqrt(x10)*x21)) + x2**2*(0.42838137289060529/(np.sqrt(x7)*(x7)) + 0.42838137289060529/(np.sqrt(x5)*(x5)) + x2**((-3/2)) + 0.0091186271093947162/(np.sqrt(x12)*(x12)) + 0.0091186271093947162/(np.sqrt(x10)*(x10))))


def _perimeter_d2_theta__n6(eps, theta, ell, phi):
    # perimeter_d2_theta, fixed: n = 6; 137 operations, 42 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_theta__n6_body(eps, theta, ell, phi)


def _perimeter_d2_theta__n6_body(eps, theta, ell, phi):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = x1 + 1
    x3 = np.sin(phi)
    x4 = x3**4
    x5 = x3**2
    x6 = np.cos(phi)
    x7 = x0*x3
    x8 = x6 + x7
    x9 = x5 + x8**2
    x10 = x5 + x8**2
    x11 = ((1/2))*x3
    x12 = x11 - 0.8660254037844386*x6
    x13 = -x12
    x14 = x13**4
    x15 = x13**2
    x16 = x0*x13
    x17 = 0.8660254037844386*x3
    x18 = ((1/2))*x6
    x19 = x17 + x18
    x20 = -x16 + x19
    x21 = x15 + x20**2
    x22 = x11 + 0.8660254037844386*x6
    x23 = x22**4
    x24 = x22**2
    x25 = x0*x22
    x26 = -x17 + x18 + x25
    x27 = x24 + x26**2
    x28 = x15 + x20**2
    x29 = x24 + x26**2
    x30 = np.hypot(x8, x3)
    x31 = x30 + 1
    x32 = x6*x7
    x33 = x5*(2*x5 + np.where(np.greater_equal(x32, -1), x1*x4/(x31 + x32), x30 - x32 - 1))/x31
    x34 = np.hypot(x22, x26)
    x35 = x34 + 1
    x36 = x25*(-x17 + x18)
    x37 = x24*(2*x24 + np.where(np.greater_equal(x36, -1), x1*x23/(x35 + x36), x34 - x36 - 1))/x35
    x38 = np.hypot(x12, x20)
    x39 = x38 + 1
    x40 = x16*x19
    x41 = x15*(2*x15 + np.where(np.less_equal(x40, 1), x1*x14/(x39 - x40), x38 + x40 - 1))/x39
    return 0.62040323940139974*ell*(eps + 1)*(2*x1*x2*(x33/np.sqrt(x9) + x37/np.sqrt(x29) + x41/np.sqrt(x28) + x37/np.sqrt(x27) + x41/np.sqrt(x21) + x33/np.sqrt(x10)) + x2**2*(x14/(np.sqrt(x28)*(x28)) + x14/(np.sqrt(x21)*(x21)) + x23/(np.sqrt(x29)*(x29)) + x23/(np.sqrt(x27)*(x27)) + x4/(np.sqrt(x9)*(x9)) + x4/(np.sqrt(x10)*(x10))))


def _perimeter_d2_theta__n6_phidefault(eps, theta, ell):
    # perimeter_d2_theta, fixed: n = 6, phi = default; 105 operations, 20 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_theta__n6_phidefault_body(eps, theta, ell)


def _perimeter_d2_theta__n6_phidefault_body(eps, theta, ell):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = x1 + 1
    x3 = ((1/2))*x0
    x4 = (x3 - 0.8660254037844386) - 5.0175421109034514e-17
    x5 = x4**2 + (1/4)
    x6 = (x3 + 0.8660254037844386) + 5.0175421109034514e-17
    x7 = x6**2 + (1/4)
    x8 = x4**2 + (1/4)
    x9 = x6**2 + (1/4)
    x10 = 1/(np.hypot(1, x0) + 1)
    x11 = np.hypot((1/2), x4)
    x12 = x11 + 1
    x13 = 0.4330127018922193*x0
    x14 = ((1/16))*x1
    x15 = 1.7320508075688772*x0
    x16 = (((1/4))*np.where(np.less_equal(x15, 4), x14/(x12 - x13), x11 + x13 - 1) + (1/8))/x12
    x17 = np.hypot((1/2), x6)
    x18 = x17 + 1
    x19 = (((1/4))*np.where(np.greater_equal(x15, -4), x14/(x13 + x18), -x13 + x17 - 1) + (1/8))/x18
    return 0.62040323940139974*ell*(eps + 1)*(2*x1*x2*(2*x10*(x1*x10 + 2)/np.sqrt(x2) + x16/np.sqrt(x8) + x16/np.sqrt(x5) + x19/np.sqrt(x9) + x19/np.sqrt(x7)) + x2**2*(((1/16))/(np.sqrt(x9)*(x9)) + ((1/16))/(np.sqrt(x8)*(x8)) + ((1/16))/(np.sqrt(x7)*(x7)) + ((1/16))/(np.sqrt(x5)*(x5)) + 2/(np.sqrt(x2)*(x2))))


def _perimeter_d2_theta__n7(eps, theta, ell, phi):
    # perimeter_d2_theta, fixed: n = 7; 248 operations, 80 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_theta__n7_body(eps, theta, ell, phi)


def _perimeter_d2_theta__n7_body(eps, theta, ell, phi):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = x1 + 1
    x3 = np.sin(phi)
    x4 = x3**4
    x5 = x3**2
    x6 = np.cos(phi)
    x7 = x0*x3
    x8 = x6 + x7
    x9 = x5 + x8**2
    x10 = 0.90096886790241915*x3
    x11 = x10 - 0.43388373911755812*x6
    x12 = -x11
    x13 = x12**4
    x14 = x12**2
    x15 = 0.43388373911755812*x3
    x16 = 0.90096886790241915*x6
    x17 = x15 + x16
    x18 = -x0*x12 + x17
    x19 = x14 + x18**2
    x20 = 0.22252093395631439*x3
    x21 = x20 - 0.97492791218182362*x6
    x22 = -x21
    x23 = x22**4
    x24 = x22**2
    x25 = 0.97492791218182362*x3
    x26 = 0.22252093395631439*x6
    x27 = x25 + x26
    x28 = -x0*x22 + x27
    x29 = x24 + x28**2
    x30 = 0.62348980185873348*x3
    x31 = x30 + 0.7818314824680298*x6
    x32 = x31**4
    x33 = x31**2
    x34 = 0.7818314824680298*x3
    x35 = 0.62348980185873348*x6
    x36 = x0*x31
    x37 = -x34 + x35 + x36
    x38 = x33 + x37**2
    x39 = x30 - 0.7818314824680298*x6
    x40 = -x39
    x41 = x40**4
    x42 = x40**2
    x43 = x0*x40
    x44 = x34 + x35
    x45 = -x43 + x44
    x46 = x42 + x45**2
    x47 = x20 + 0.97492791218182362*x6
    x48 = x47**4
    x49 = x47**2
    x50 = x0*x47
    x51 = -x25 + x26 + x50
    x52 = x49 + x51**2
    x53 = x10 + 0.43388373911755812*x6
    x54 = x53**4
    x55 = x53**2
    x56 = x0*x53
    x57 = -x15 + x16 + x56
    x58 = x55 + x57**2
    x59 = np.hypot(x8, x3)
    x60 = x59 + 1
    x61 = x6*x7
    x62 = np.hypot(x31, x37)
    x63 = x62 + 1
    x64 = x36*(-x34 + 0.62348980185873348*x6)
    x65 = np.hypot(x47, x51)
    x66 = x65 + 1
    x67 = x50*(-x25 + x26)
    x68 = np.hypot(x53, x57)
    x69 = x68 + 1
    x70 = x56*(-x15 + x16)
    x71 = np.hypot(x11, x18)
    x72 = x71 + 1
    x73 = x0*x12*x17
    x74 = np.hypot(x21, x28)
    x75 = x74 + 1
    x76 = x0*x22*x27
    x77 = np.hypot(x39, x45)
    x78 = x77 + 1
    x79 = x43*x44
    return 0.52458125820643353*ell*(eps + 1)*(2*x1*x2*(x14*(2*x14 + np.where(np.less_equal(x73, 1), x1*x13/(-x0*x12*x17 + x72), x71 + x73 - 1))/(np.sqrt(x19)*x72) + x24*(2*x24 + np.where(np.less_equal(x76, 1), x1*x23/(-x0*x22*x27 + x75), x74 + x76 - 1))/(np.sqrt(x29)*x75) + x33*(2*x33 + np.where(np.greater_equal(x64, -1), x1*x32/(x63 + x64), x62 - x64 - 1))/(np.sqrt(x38)*x63) + x42*(2*x42 + np.where(np.less_equal(x79, 1), x1*x41/(-x0*x40*x44 + x78), x77 + x79 - 1))/(np.sqrt(x46)*x78) + x49*(2*x49 + np.where(np.greater_equal(x67, -1), x1*x48/(x66 + x67), x65 - x67 - 1))/(np.sqrt(x52)*x66) + x5*(2*x5 + np.where(np.greater_equal(x61, -1), x1*x4/(x60 + x61), x59 - x61 - 1))/(x60*np.sqrt(x9)) + x55*(2*x55 + np.where(np.greater_equal(x70, -1), x1*x54/(x69 + x70), x68 - x70 - 1))/(np.sqrt(x58)*x69)) + x2**2*(x13/(np.sqrt(x19)*(x19)) + x23/(np.sqrt(x29)*(x29)) + x32/(np.sqrt(x38)*(x38)) + x4/(np.sqrt(x9)*(x9)) + x41/(np.sqrt(x46)*(x46)) + x48/(np.sqrt(x52)*(x52)) + x54/(np.sqrt(x58)*(x58))))


def _perimeter_d2_theta__n7_phidefault(eps, theta, ell):
    # perimeter_d2_theta, fixed: n = 7, phi = default; 163 operations, 37 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_theta__n7_phidefault_body(eps, theta, ell)


def _perimeter_d2_theta__n7_phidefault_body(eps, theta, ell):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = x1 + 1
    x3 = 0.90096886790241915*x0
    x4 = (x3 - 0.43388373911755812) - 7.4071890789466767e-20
    x5 = (x4**2 + 0.8117449009293668) - 3.1930651628553347e-17
    x6 = 0.22252093395631439*x0
    x7 = (x6 - 0.97492791218182362) + 1.2323837650624249e-17
    x8 = (x7**2 + 0.049515566048790434) + 2.9424295226275172e-18
    x9 = (x3 + 0.43388373911755812) + 7.4071890789466767e-20
    x10 = (x9**2 + 0.8117449009293668) - 3.1930651628553347e-17
    x11 = (x6 + 0.97492791218182362) - 1.2323837650624249e-17
    x12 = (x11**2 + 0.049515566048790434) + 2.9424295226275172e-18
    x13 = 0.62348980185873348*x0
    x14 = (x13 - 0.7818314824680298) - 5.0743203625828678e-18
    x15 = (x14**2 + 0.38873953302184278) + 2.2049328202018601e-17
    x16 = (x13 + 0.7818314824680298) + 5.0743203625828678e-18
    x17 = (x16**2 + 0.38873953302184278) + 2.2049328202018601e-17
    x18 = 1/(np.hypot(1, x0) + 1)
    x19 = np.hypot(x4, 0.90096886790241915)
    x20 = x19 + 1
    x21 = 0.3909157412340149*x0
    x22 = 0.65892978418482751*x1
    x23 = np.hypot(x7, 0.22252093395631439)
    x24 = x23 + 1
    x25 = 0.21694186955877906*x0
    x26 = 0.002451791281132128*x1
    x27 = np.hypot(x9, 0.90096886790241915)
    x28 = x27 + 1
    x29 = np.hypot(x11, 0.22252093395631439)
    x30 = x29 + 1
    x31 = np.hypot(x14, 0.62348980185873348)
    x32 = x31 + 1
    x33 = 0.48746395609091181*x0
    x34 = 0.1511184245340404*x1
    x35 = np.hypot(x16, 0.62348980185873348)
    x36 = x35 + 1
    return 0.52458125820643353*ell*(eps + 1)*(2*x1*x2*(x18*(x1*x18 + 2)/np.sqrt(x2) + 0.049515566048790434*((np.where(np.less_equal(x25, 1), x26/(x24 - x25), x23 + x25 - 1) + 0.099031132097580868) + 5.8848590452550344e-18)/(x24*np.sqrt(x8)) + 0.8117449009293668*((np.where(np.less_equal(x21, 1), x22/(x20 - x21), x19 + x21 - 1) + 1.6234898018587336) - 6.3861303257106693e-17)/(x20*np.sqrt(x5)) + 0.38873953302184278*((np.where(np.greater_equal(x33, -1), x34/(x33 + x36), -x33 + x35 - 1) + 0.77747906604368555) + 4.4098656404037202e-17)/(np.sqrt(x17)*x36) + 0.38873953302184278*((np.where(np.less_equal(x33, 1), x34/(x32 - x33), x31 + x33 - 1) + 0.77747906604368555) + 4.4098656404037202e-17)/(np.sqrt(x15)*x32) + 0.049515566048790434*((np.where(np.greater_equal(x25, -1), x26/(x25 + x30), -x25 + x29 - 1) + 0.099031132097580868) + 5.8848590452550344e-18)/(np.sqrt(x12)*x30) + 0.8117449009293668*((np.where(np.greater_equal(x21, -1), x22/(x21 + x28), -x21 + x27 - 1) + 1.6234898018587336) - 6.3861303257106693e-17)/(np.sqrt(x10)*x28)) + x2**2*(0.002451791281132128/(np.sqrt(x8)*(x8)) + 0.65892978418482751/(np.sqrt(x5)*(x5)) + x2**((-3/2)) + 0.1511184245340404/(np.sqrt(x17)*(x17)) + 0.1511184245340404/(np.sqrt(x15)*(x15)) + 0.002451791281132128/(np.sqrt(x12)*(x12)) + 0.65892978418482751/(np.sqrt(x10)*(x10))))


def _perimeter_d2_theta__n8(eps, theta, ell, phi):
    # perimeter_d2_theta, fixed: n = 8; 167 operations, 46 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_theta__n8_body(eps, theta, ell, phi)


def _perimeter_d2_theta__n8_body(eps, theta, ell, phi):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = x1 + 1
    x3 = np.sin(phi)
    x4 = x3**4
    x5 = x3**2
    x6 = np.cos(phi)
    x7 = x0*x3
    x8 = x6 + x7
    x9 = x5 + x8**2
    x10 = x6**4
    x11 = x6**2
    x12 = -x0*x6 + x3
    x13 = x11 + x12**2
    x14 = x11 + x12**2
    x15 = x5 + x8**2
    x16 = 0.70710678118654757*x3
    x17 = 0.70710678118654757*x6
    x18 = x16 - x17
    x19 = -x18
    x20 = x19**4
    x21 = x19**2
    x22 = x16 + x17
    x23 = -x0*x19 + x22
    x24 = x21 + x23**2
    x25 = x22**4
    x26 = x22**2
    x27 = x0*x22
    x28 = -x16 + x17 + x27
    x29 = x26 + x28**2
    x30 = x21 + x23**2
    x31 = x26 + x28**2
    x32 = np.hypot(x8, x3)
    x33 = x32 + 1
    x34 = x6*x7
    x35 = x5*(2*x5 + np.where(np.greater_equal(x34, -1), x1*x4/(x33 + x34), x32 - x34 - 1))/x33
    x36 = np.hypot(x12, x6)
    x37 = x36 + 1
    x38 = x11*(2*x11 + np.where(np.less_equal(x34, 1), x1*x10/(-x34 + x37), x34 + x36 - 1))/x37
    x39 = np.hypot(x22, x28)
    x40 = x39 + 1
    x41 = x19*x27
    x42 = x26*(2*x26 + np.where(np.greater_equal(x41, -1), x1*x25/(x40 + x41), x39 - x41 - 1))/x40
    x43 = np.hypot(x18, x23)
    x44 = x43 + 1
    x45 = x21*(2*x21 + np.where(np.less_equal(x41, 1), x1*x20/(-x41 + x44), x41 + x43 - 1))/x44
    return 0.45508986056222733*ell*(eps + 1)*(2*x1*x2*(x35/np.sqrt(x9) + x42/np.sqrt(x31) + x45/np.sqrt(x30) + x42/np.sqrt(x29) + x45/np.sqrt(x24) + x35/np.sqrt(x15) + x38/np.sqrt(x14) + x38/np.sqrt(x13)) + x2**2*(x10/(np.sqrt(x14)*(x14)) + x10/(np.sqrt(x13)*(x13)) + x20/(np.sqrt(x30)*(x30)) + x20/(np.sqrt(x24)*(x24)) + x25/(np.sqrt(x31)*(x31)) + x25/(np.sqrt(x29)*(x29)) + x4/(np.sqrt(x9)*(x9)) + x4/(np.sqrt(x15)*(x15))))


def _perimeter_d2_theta__n8_phidefault(eps, theta, ell):
    # perimeter_d2_theta, fixed: n = 8, phi = default; 102 operations, 19 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d2_theta__n8_phidefault_body(eps, theta, ell)


def _perimeter_d2_theta__n8_phidefault_body(eps, theta, ell):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = x1 + 1
    x3 = 0.70710678118654757*x0
    x4 = (x3 - 0.70710678118654757) + 4.8336466567264567e-17
    x5 = x4**2 + (1/2)
    x6 = (x3 + 0.70710678118654757) - 4.8336466567264567e-17
    x7 = x6**2 + (1/2)
    x8 = x4**2 + (1/2)
    x9 = x6**2 + (1/2)
    x10 = 1/(np.hypot(1, x0) + 1)
    x11 = np.hypot(0.70710678118654757, x4)
    x12 = x11 + 1
    x13 = ((1/2))*x0
    x14 = ((1/4))*x1
    x15 = (((1/2))*np.where(np.less_equal(x0, 2), x14/(x12 - x13), x11 + x13 - 1) + (1/2))/x12
    x16 = np.hypot(0.70710678118654757, x6)
    x17 = x16 + 1
    x18 = (((1/2))*np.where(np.greater_equal(x0, -2), x14/(x13 + x17), -x13 + x16 - 1) + (1/2))/x17
    return 0.45508986056222733*ell*(eps + 1)*(2*x1*x2*(2*x10*(x1*x10 + 2)/np.sqrt(x2) + x15/np.sqrt(x8) + x15/np.sqrt(x5) + x18/np.sqrt(x9) + x18/np.sqrt(x7)) + x2**2*(((1/4))/(np.sqrt(x9)*(x9)) + ((1/4))/(np.sqrt(x8)*(x8)) + ((1/4))/(np.sqrt(x7)*(x7)) + ((1/4))/(np.sqrt(x5)*(x5)) + 2/(np.sqrt(x2)*(x2))))


def perimeter_d_eps(eps, theta, ell=1.0, *, n=6, phi=None):
    r"""Strain derivative of the perimeter, dp/d eps = p/(1 + eps).
    
    .. math::
    
        perimeter_{d eps} = \frac{2 \ell \sqrt{\tan{\left(\frac{\pi}{n} \right)}} \sum_{\alpha=0}^{n - 1} \sqrt{\sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan^{2}{\left(\theta \right)} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} + 2 \sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + \cos^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}}}{\sqrt{n}}
    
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
    Exact; d^2p/d eps^2 vanishes identically and is not emitted. phi is the polygon's
    orientation relative to the shear axis: edge alpha points along 2 pi alpha/n + phi. The
    default phi = pi/2 (one edge perpendicular to the shear axis) is the main text's
    hexagon; appendix C's edges have phi = 0. For theta != 0 the two differ: the perimeter
    is invariant under rotating the whole configuration, not under rotating the polygon
    relative to the shear axis.
    Paper: section III, the bulk modulus (p is linear in 1 + eps, so d^2p/d eps^2 = 0).
    Derived in: derive.geometry.
    """
    eps = _rt.real("eps", eps, lower=-1.0, lower_open=True, allowed="(-1, inf)")
    theta = _rt.real("theta", theta, lower=-1.5707963267948966, lower_open=False, upper=1.5707963267948966, upper_open=False, allowed="(-pi/2 = -1.5707963267948966, pi/2 = 1.5707963267948966)")
    ell = _rt.real("ell", ell, lower=0.0, lower_open=True, allowed="(0, inf)")
    n = _rt.integer("n", n, lower=3)
    if phi is not None:
        phi = _rt.real("phi", phi, allowed="(-inf, inf)")
    if n == 3 and phi is None:
        return _rt.finish(_perimeter_d_eps__n3_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 4 and phi is None:
        return _rt.finish(_perimeter_d_eps__n4_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 5 and phi is None:
        return _rt.finish(_perimeter_d_eps__n5_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 6 and phi is None:
        return _rt.finish(_perimeter_d_eps__n6_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 7 and phi is None:
        return _rt.finish(_perimeter_d_eps__n7_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 8 and phi is None:
        return _rt.finish(_perimeter_d_eps__n8_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if phi is None:
        phi = 1.5707963267948966
    if n == 3:
        return _rt.finish(_perimeter_d_eps__n3(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 4:
        return _rt.finish(_perimeter_d_eps__n4(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 5:
        return _rt.finish(_perimeter_d_eps__n5(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 6:
        return _rt.finish(_perimeter_d_eps__n6(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 7:
        return _rt.finish(_perimeter_d_eps__n7(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 8:
        return _rt.finish(_perimeter_d_eps__n8(eps, theta, ell, phi), eps, theta, ell, phi)
    return _rt.finish(_perimeter_d_eps__general(eps, theta, ell, n, phi), eps, theta, ell, phi)


def _perimeter_d_eps__general(eps, theta, ell, n, phi):
    # perimeter_d_eps, fixed: none (general form); 80 operations, 0 intermediates
    def _term0(alpha):
        y0 = np.sin(phi)
        y1 = 6.2831853071795862*alpha/n
        y2 = np.cos(y1)
        y3 = np.cos(phi)
        y4 = np.sin(y1)
        y5 = y0*y2 + y3*y4
        y6 = y5**2
        y7 = -y0*y4 + y2*y3
        y8 = np.tan(theta)
        return np.sqrt(2*y5*y7*y8 + y6*y8**2 + y6 + y7**2)

    edge_sum0 = _rt.edge_sum(_term0, 0, n - 1)
    return 2*edge_sum0*ell*np.sqrt(np.tan(3.1415926535897931/n))/np.sqrt(n)


def _perimeter_d_eps__n3(eps, theta, ell, phi):
    # perimeter_d_eps, fixed: n = 3; 24 operations, 9 intermediates
    x0 = np.cos(phi)
    x1 = np.sin(phi)
    x2 = np.tan(theta)
    x3 = 0.8660254037844386*x0
    x4 = ((1/2))*x1
    x5 = x3 + x4
    x6 = 0.8660254037844386*x1
    x7 = ((1/2))*x0
    x8 = -x3 + x4
    return 1.5196713713031851*ell*(np.hypot(x5, x2*x5 - x6 + x7) + np.hypot(x8, x2*x8 + x6 + x7) + np.hypot(x0 + x1*x2, x1))


def _perimeter_d_eps__n3_phidefault(eps, theta, ell):
    # perimeter_d_eps, fixed: n = 3, phi = default; 12 operations, 1 intermediates
    x0 = np.tan(theta)
    return 0.75983568565159254*ell*(np.hypot(1, (x0 - 1.7320508075688772) - 1.0035084221806903e-16) + np.hypot(1, (x0 + 1.7320508075688772) + 1.0035084221806903e-16) + 2/abs(np.cos(theta)))


def _perimeter_d_eps__n4(eps, theta, ell, phi):
    # perimeter_d_eps, fixed: n = 4; 12 operations, 3 intermediates
    x0 = np.cos(phi)
    x1 = np.sin(phi)
    x2 = np.tan(theta)
    return 2*ell*(np.hypot(x0 + x1*x2, x1) + np.hypot(x0*x2 - x1, x0))


def _perimeter_d_eps__n4_phidefault(eps, theta, ell):
    # perimeter_d_eps, fixed: n = 4, phi = default; 6 operations, 0 intermediates
    return 2*ell*(1 + 1/(abs(np.cos(theta))))


def _perimeter_d_eps__n5(eps, theta, ell, phi):
    # perimeter_d_eps, fixed: n = 5; 40 operations, 15 intermediates
    x0 = np.cos(phi)
    x1 = np.sin(phi)
    x2 = np.tan(theta)
    x3 = 0.30901699437494745*x1
    x4 = 0.95105651629515353*x0
    x5 = x3 + x4
    x6 = 0.95105651629515353*x1
    x7 = 0.30901699437494745*x0
    x8 = 0.80901699437494745*x1
    x9 = 0.58778525229247314*x0
    x10 = x8 + x9
    x11 = 0.58778525229247314*x1
    x12 = 0.80901699437494745*x0
    x13 = x3 - x4
    x14 = x8 - x9
    return 0.76238705550677388*ell*(np.hypot(x10, x10*x2 - x11 + x12) + np.hypot(x13, x13*x2 + x6 + x7) + np.hypot(x14, x11 + x12 + x14*x2) + np.hypot(x5, x2*x5 - x6 + x7) + np.hypot(x0 + x1*x2, x1))


def _perimeter_d_eps__n5_phidefault(eps, theta, ell):
    # perimeter_d_eps, fixed: n = 5, phi = default; 22 operations, 1 intermediates
    x0 = np.tan(theta)
    return 0.19059676387669347*ell*(1.2360679774997898*np.hypot(1, (x0 - 3.0776835371752536) + 1.5604510480123677e-16) + 3.2360679774997898*np.hypot(1, (x0 - 0.7265425280053609) + 1.3283798985961028e-17) + 3.2360679774997898*np.hypot(1, (x0 + 0.7265425280053609) - 1.3283798985961028e-17) + 1.2360679774997898*np.hypot(1, (x0 + 3.0776835371752536) - 1.5604510480123677e-16) + 4/abs(np.cos(theta)))


def _perimeter_d_eps__n6(eps, theta, ell, phi):
    # perimeter_d_eps, fixed: n = 6; 24 operations, 9 intermediates
    x0 = np.cos(phi)
    x1 = np.sin(phi)
    x2 = np.tan(theta)
    x3 = 0.8660254037844386*x0
    x4 = ((1/2))*x1
    x5 = x3 + x4
    x6 = 0.8660254037844386*x1
    x7 = ((1/2))*x0
    x8 = -x3 + x4
    return 1.2408064788027995*ell*(np.hypot(x5, x2*x5 - x6 + x7) + np.hypot(x8, x2*x8 + x6 + x7) + np.hypot(x0 + x1*x2, x1))


def _perimeter_d_eps__n6_phidefault(eps, theta, ell):
    # perimeter_d_eps, fixed: n = 6, phi = default; 12 operations, 1 intermediates
    x0 = np.tan(theta)
    return 0.62040323940139974*ell*(np.hypot(1, (x0 - 1.7320508075688772) - 1.0035084221806903e-16) + np.hypot(1, (x0 + 1.7320508075688772) + 1.0035084221806903e-16) + 2/abs(np.cos(theta)))


def _perimeter_d_eps__n7(eps, theta, ell, phi):
    # perimeter_d_eps, fixed: n = 7; 56 operations, 21 intermediates
    x0 = np.cos(phi)
    x1 = np.sin(phi)
    x2 = np.tan(theta)
    x3 = 0.22252093395631439*x1
    x4 = 0.97492791218182362*x0
    x5 = x3 + x4
    x6 = 0.97492791218182362*x1
    x7 = 0.22252093395631439*x0
    x8 = 0.62348980185873348*x1
    x9 = 0.7818314824680298*x0
    x10 = x8 + x9
    x11 = 0.7818314824680298*x1
    x12 = 0.62348980185873348*x0
    x13 = 0.90096886790241915*x1
    x14 = 0.43388373911755812*x0
    x15 = x13 + x14
    x16 = 0.43388373911755812*x1
    x17 = 0.90096886790241915*x0
    x18 = x3 - x4
    x19 = x8 - x9
    x20 = x13 - x14
    return 0.52458125820643353*ell*(np.hypot(x10, x10*x2 - x11 + x12) + np.hypot(x15, x15*x2 - x16 + x17) + np.hypot(x18, x18*x2 + x6 + x7) + np.hypot(x19, x11 + x12 + x19*x2) + np.hypot(x20, x16 + x17 + x2*x20) + np.hypot(x5, x2*x5 - x6 + x7) + np.hypot(x0 + x1*x2, x1))


def _perimeter_d_eps__n7_phidefault(eps, theta, ell):
    # perimeter_d_eps, fixed: n = 7, phi = default; 31 operations, 1 intermediates
    x0 = np.tan(theta)
    return 0.670964613180417*ell*(0.17397387167523584*np.hypot(1, (x0 - 4.381286267534823) - 9.6671411668011828e-17) + 0.48746395609091181*np.hypot(1, (x0 - 1.2539603376627038) - 7.6374130217680354e-17) + 0.7044058256496909*np.hypot(1, (x0 + 0.48157461880752866) - 2.0566691423264659e-17) + 0.48746395609091181*np.hypot(1, (x0 + 1.2539603376627038) + 7.6374130217680354e-17) + 0.17397387167523584*np.hypot(1, (x0 + 4.381286267534823) + 9.6671411668011828e-17) + 0.90096886790241915*np.hypot((0.7818314824680298*x0 - 0.37651019814126646) - 8.3501520258488634e-18, 0.7818314824680298) + 0.7818314824680298/abs(np.cos(theta)))


def _perimeter_d_eps__n8(eps, theta, ell, phi):
    # perimeter_d_eps, fixed: n = 8; 25 operations, 7 intermediates
    x0 = np.cos(phi)
    x1 = np.sin(phi)
    x2 = np.tan(theta)
    x3 = 0.70710678118654757*x1
    x4 = 0.70710678118654757*x0
    x5 = x3 + x4
    x6 = x3 - x4
    return 0.91017972112445467*ell*(np.hypot(x5, x2*x5 - x3 + x4) + np.hypot(x6, x2*x6 + x5) + np.hypot(x0 + x1*x2, x1) + np.hypot(x0*x2 - x1, x0))


def _perimeter_d_eps__n8_phidefault(eps, theta, ell):
    # perimeter_d_eps, fixed: n = 8, phi = default; 18 operations, 3 intermediates
    x0 = np.tan(theta)
    x1 = 2*x0
    x2 = x0**2 + 2
    return 0.64359425290558259*ell*((np.sqrt(-x1 + x2) + np.sqrt(x1 + x2) + 1.4142135623730951/abs(np.cos(theta)) + 1.4142135623730951) - 9.6672933134529135e-17)


def perimeter_d_theta(eps, theta, ell=1.0, *, n=6, phi=None):
    r"""Tilt derivative of the perimeter, dp/d theta.
    
    .. math::
    
        perimeter_{d \theta} = \frac{2 \ell \left(\epsilon + 1\right) \left(\tan^{2}{\left(\theta \right)} + 1\right) \tan{\left(\theta \right)} \sqrt{\tan{\left(\frac{\pi}{n} \right)}} \sum_{\alpha=0}^{n - 1} \begin{cases} \frac{\left(2 \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} + \frac{\sin^{4}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan^{2}{\left(\theta \right)}}{\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}} + \sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + 1}\right) \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}}{\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}} \left(\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}} + 1\right)} & \text{for}\: \sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} \geq -1 \\\frac{\left(\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}} + 2 \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} - \sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} - 1\right) \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}}{\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}} \left(\sqrt{\left(\sin{\left(\frac{2 \pi \alpha}{n} + \varphi \right)} \tan{\left(\theta \right)} + \cos{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}\right)^{2} + \sin^{2}{\left(\frac{2 \pi \alpha}{n} + \varphi \right)}} + 1\right)} & \text{otherwise} \end{cases}}{\sqrt{n}}
    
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
    A sum of non-negative edge terms times tan(theta): the cancelling cos sin/g parts (which
    add up to zero) are removed, so small theta keeps full relative accuracy. phi is the
    polygon's orientation relative to the shear axis: edge alpha points along 2 pi alpha/n +
    phi. The default phi = pi/2 (one edge perpendicular to the shear axis) is the main
    text's hexagon; appendix C's edges have phi = 0. For theta != 0 the two differ: the
    perimeter is invariant under rotating the whole configuration, not under rotating the
    polygon relative to the shear axis.
    Paper: eq. (6), eq:analyticalminimization.
    Derived in: derive.geometry.
    """
    eps = _rt.real("eps", eps, lower=-1.0, lower_open=True, allowed="(-1, inf)")
    theta = _rt.real("theta", theta, lower=-1.5707963267948966, lower_open=False, upper=1.5707963267948966, upper_open=False, allowed="(-pi/2 = -1.5707963267948966, pi/2 = 1.5707963267948966)")
    ell = _rt.real("ell", ell, lower=0.0, lower_open=True, allowed="(0, inf)")
    n = _rt.integer("n", n, lower=3)
    if phi is not None:
        phi = _rt.real("phi", phi, allowed="(-inf, inf)")
    if n == 3 and phi is None:
        return _rt.finish(_perimeter_d_theta__n3_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 4 and phi is None:
        return _rt.finish(_perimeter_d_theta__n4_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 5 and phi is None:
        return _rt.finish(_perimeter_d_theta__n5_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 6 and phi is None:
        return _rt.finish(_perimeter_d_theta__n6_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 7 and phi is None:
        return _rt.finish(_perimeter_d_theta__n7_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if n == 8 and phi is None:
        return _rt.finish(_perimeter_d_theta__n8_phidefault(eps, theta, ell), eps, theta, ell, phi)
    if phi is None:
        phi = 1.5707963267948966
    if n == 3:
        return _rt.finish(_perimeter_d_theta__n3(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 4:
        return _rt.finish(_perimeter_d_theta__n4(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 5:
        return _rt.finish(_perimeter_d_theta__n5(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 6:
        return _rt.finish(_perimeter_d_theta__n6(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 7:
        return _rt.finish(_perimeter_d_theta__n7(eps, theta, ell, phi), eps, theta, ell, phi)
    if n == 8:
        return _rt.finish(_perimeter_d_theta__n8(eps, theta, ell, phi), eps, theta, ell, phi)
    return _rt.finish(_perimeter_d_theta__general(eps, theta, ell, n, phi), eps, theta, ell, phi)


def _perimeter_d_theta__general(eps, theta, ell, n, phi):
    # perimeter_d_theta, fixed: none (general form); 404 operations, 1 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d_theta__general_body(eps, theta, ell, n, phi)


def _perimeter_d_theta__general_body(eps, theta, ell, n, phi):
    def _term0(alpha):
        y0 = np.sin(phi)
        y1 = 6.2831853071795862*alpha/n
        y2 = np.cos(y1)
        y3 = np.cos(phi)
        y4 = np.sin(y1)
        y5 = y0*y2 + y3*y4
        y6 = y5**2
        y7 = np.tan(theta)
        y8 = y0*y4
        y9 = y5*y7
        y10 = y9*(y2*y3 - y8)
        y11 = y2*y3 - y8 + y9
        y12 = np.hypot(y5, y11)
        y13 = y12 + 1
        y14 = y6/(y13*np.sqrt(y11**2 + y6))
        return np.where(np.greater_equal(y10, -1), y14*(y5**4*y7**2/(y10 + y13) + 2*y6), y14*(-y10 + y12 + 2*y6 - 1))

    edge_sum0 = _rt.edge_sum(_term0, 0, n - 1)
    x0 = np.tan(theta)
    return 2*edge_sum0*ell*x0*(eps + 1)*(x0**2 + 1)*np.sqrt(np.tan(3.1415926535897931/n))/np.sqrt(n)


def _perimeter_d_theta__n3(eps, theta, ell, phi):
    # perimeter_d_theta, fixed: n = 3; 91 operations, 30 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d_theta__n3_body(eps, theta, ell, phi)


def _perimeter_d_theta__n3_body(eps, theta, ell, phi):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = np.sin(phi)
    x3 = x2**2
    x4 = np.cos(phi)
    x5 = x0*x2
    x6 = x4 + x5
    x7 = np.hypot(x6, x2)
    x8 = x7 + 1
    x9 = x4*x5
    x10 = 0.8660254037844386*x4
    x11 = ((1/2))*x2
    x12 = x10 + x11
    x13 = x12**2
    x14 = 0.8660254037844386*x2
    x15 = ((1/2))*x4
    x16 = x0*x12
    x17 = -x14 + x15 + x16
    x18 = np.hypot(x12, x17)
    x19 = x18 + 1
    x20 = x16*(-x14 + x15)
    x21 = -x10 + x11
    x22 = -x21
    x23 = x22**2
    x24 = x0*x22
    x25 = x14 + x15
    x26 = -x24 + x25
    x27 = np.hypot(x21, x26)
    x28 = x27 + 1
    x29 = x24*x25
    return 1.5196713713031851*ell*x0*(eps + 1)*(x1 + 1)*(x13*(2*x13 + np.where(np.greater_equal(x20, -1), x1*x12**4/(x19 + x20), x18 - x20 - 1))/(x19*np.sqrt(x13 + x17**2)) + x23*(2*x23 + np.where(np.less_equal(x29, 1), x1*x22**4/(x28 - x29), x27 + x29 - 1))/(x28*np.sqrt(x23 + x26**2)) + x3*(2*x3 + np.where(np.greater_equal(x9, -1), x1*x2**4/(x8 + x9), x7 - x9 - 1))/(x8*np.sqrt(x3 + x6**2)))


def _perimeter_d_theta__n3_phidefault(eps, theta, ell):
    # perimeter_d_theta, fixed: n = 3, phi = default; 63 operations, 14 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d_theta__n3_phidefault_body(eps, theta, ell)


def _perimeter_d_theta__n3_phidefault_body(eps, theta, ell):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = x1 + 1
    x3 = 1/(np.hypot(1, x0) + 1)
    x4 = ((1/2))*x0
    x5 = (x4 - 0.8660254037844386) - 5.0175421109034514e-17
    x6 = np.hypot((1/2), x5)
    x7 = x6 + 1
    x8 = 0.4330127018922193*x0
    x9 = ((1/16))*x1
    x10 = 1.7320508075688772*x0
    x11 = (x4 + 0.8660254037844386) + 5.0175421109034514e-17
    x12 = np.hypot((1/2), x11)
    x13 = x12 + 1
    return 1.5196713713031851*ell*x0*x2*(eps + 1)*((((1/4))*np.where(np.less_equal(x10, 4), x9/(x7 - x8), x6 + x8 - 1) + (1/8))/(x7*np.sqrt(x5**2 + (1/4))) + x3*(x1*x3 + 2)/np.sqrt(x2) + (((1/4))*np.where(np.greater_equal(x10, -4), x9/(x13 + x8), x12 - x8 - 1) + (1/8))/(x13*np.sqrt(x11**2 + (1/4))))


def _perimeter_d_theta__n4(eps, theta, ell, phi):
    # perimeter_d_theta, fixed: n = 4; 57 operations, 16 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d_theta__n4_body(eps, theta, ell, phi)


def _perimeter_d_theta__n4_body(eps, theta, ell, phi):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = np.sin(phi)
    x3 = x2**2
    x4 = np.cos(phi)
    x5 = x0*x2
    x6 = x4 + x5
    x7 = np.hypot(x6, x2)
    x8 = x7 + 1
    x9 = x4*x5
    x10 = x3*(2*x3 + np.where(np.greater_equal(x9, -1), x1*x2**4/(x8 + x9), x7 - x9 - 1))/x8
    x11 = x4**2
    x12 = -x0*x4 + x2
    x13 = np.hypot(x12, x4)
    x14 = x13 + 1
    x15 = x11*(2*x11 + np.where(np.less_equal(x9, 1), x1*x4**4/(x14 - x9), x13 + x9 - 1))/x14
    return ell*x0*(eps + 1)*(x1 + 1)*(2*x10/np.sqrt(x3 + x6**2) + 2*x15/np.sqrt(x11 + x12**2))


def _perimeter_d_theta__n4_phidefault(eps, theta, ell):
    # perimeter_d_theta, fixed: n = 4, phi = default; 14 operations, 3 intermediates
    x0 = np.tan(theta)
    x1 = np.hypot(1, x0)
    x2 = 1/(x1 + 1)
    return 2*ell*x0*x1*x2*(eps + 1)*(x0**2*x2 + 2)


def _perimeter_d_theta__n5(eps, theta, ell, phi):
    # perimeter_d_theta, fixed: n = 5; 157 operations, 52 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d_theta__n5_body(eps, theta, ell, phi)


def _perimeter_d_theta__n5_body(eps, theta, ell, phi):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = np.sin(phi)
    x3 = x2**2
    x4 = np.cos(phi)
    x5 = x0*x2
    x6 = x4 + x5
    x7 = np.hypot(x6, x2)
    x8 = x7 + 1
    x9 = x4*x5
    x10 = 0.30901699437494745*x2
    x11 = 0.95105651629515353*x4
    x12 = x10 + x11
    x13 = x12**2
    x14 = 0.95105651629515353*x2
    x15 = 0.30901699437494745*x4
    x16 = x0*x12
    x17 = -x14 + x15 + x16
    x18 = np.hypot(x12, x17)
    x19 = x18 + 1
    x20 = -x14 + 0.30901699437494745*x4
    x21 = x16*x20
    x22 = 0.80901699437494745*x2
    x23 = 0.58778525229247314*x4
    x24 = x22 + x23
    x25 = x24**2
    x26 = 0.58778525229247314*x2
    x27 = 0.80901699437494745*x4
    x28 = x0*x24
    x29 = -x26 + x27 + x28
    x30 = np.hypot(x24, x29)
    x31 = x30 + 1
    x32 = -x26 + x27
    x33 = x28*x32
    x34 = x22 - x23
    x35 = -x34
    x36 = x35**2
    x37 = x0*x35
    x38 = x26 + x27
    x39 = -x37 + x38
    x40 = np.hypot(x34, x39)
    x41 = x40 + 1
    x42 = x37*x38
    x43 = x10 - x11
    x44 = -x43
    x45 = x44**2
    x46 = x0*x44
    x47 = x14 + x15
    x48 = -x46 + x47
    x49 = np.hypot(x43, x48)
    x50 = x49 + 1
    x51 = x46*x47
    return 0.76238705550677388*ell*x0*(eps + 1)*(x1 + 1)*(x13*(2*x13 + np.where(np.greater_equal(x21, -1), x1*x12**4/(x19 + x21), -x0*x12*x20 + x18 - 1))/(x19*np.sqrt(x13 + x17**2)) + x25*(2*x25 + np.where(np.greater_equal(x33, -1), x1*x24**4/(x31 + x33), -x0*x24*x32 + x30 - 1))/(x31*np.sqrt(x25 + x29**2)) + x3*(2*x3 + np.where(np.greater_equal(x9, -1), x1*x2**4/(x8 + x9), x7 - x9 - 1))/(x8*np.sqrt(x3 + x6**2)) + x36*(2*x36 + np.where(np.less_equal(x42, 1), x1*x35**4/(-x0*x35*x38 + x41), x40 + x42 - 1))/(x41*np.sqrt(x36 + x39**2)) + x45*(2*x45 + np.where(np.less_equal(x51, 1), x1*x44**4/(-x0*x44*x47 + x50), x49 + x51 - 1))/(x50*np.sqrt(x45 + x48**2)))


def _perimeter_d_theta__n5_phidefault(eps, theta, ell):
    # perimeter_d_theta, fixed: n = 5, phi = default; 94 operations, 22 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d_theta__n5_phidefault_body(eps, theta, ell)


def _perimeter_d_theta__n5_phidefault_body(eps, theta, ell):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = x1 + 1
    x3 = 1/(np.hypot(1, x0) + 1)
    x4 = 0.80901699437494745*x0
    x5 = (x4 - 0.58778525229247314) + 7.9347508381900201e-18
    x6 = np.hypot(0.80901699437494745, x5)
    x7 = x6 + 1
    x8 = 0.47552825814757677*x0
    x9 = 0.42838137289060529*x1
    x10 = (x4 + 0.58778525229247314) - 7.9347508381900201e-18
    x11 = np.hypot(0.80901699437494745, x10)
    x12 = x11 + 1
    x13 = 0.30901699437494745*x0
    x14 = (x13 - 0.95105651629515353) - 4.0934500900087295e-17
    x15 = np.hypot(0.30901699437494745, x14)
    x16 = x15 + 1
    x17 = 0.29389262614623657*x0
    x18 = 0.0091186271093947162*x1
    x19 = (x13 + 0.95105651629515353) + 4.0934500900087295e-17
    x20 = np.hypot(0.30901699437494745, x19)
    x21 = x20 + 1
    return 0.76238705550677388*ell*x0*x2*(eps + 1)*(0.65450849718747373*((np.where(np.less_equal(x8, 1), x9/(x7 - x8), x6 + x8 - 1) + 1.3090169943749475) - 2.7160576018412531e-17)/(x7*np.sqrt((x5**2 + 0.65450849718747373) - 1.3580288009206265e-17)) + 0.095491502812526288*((np.where(np.greater_equal(x17, -1), x18/(x17 + x21), -x17 + x20 - 1) + 0.19098300562505258) - 5.9499959721638411e-19)/(x21*np.sqrt((x19**2 + 0.095491502812526288) - 2.9749979860819206e-19)) + x3*(x1*x3 + 2)/np.sqrt(x2) + 0.095491502812526288*((np.where(np.less_equal(x17, 1), x18/(x16 - x17), x15 + x17 - 1) + 0.19098300562505258) - 5.9499959721638411e-19)/(x16*np.sqrt((x14**2 + 0.095491502812526288) - 2.9749979860819206e-19)) + 0.65450849718747373*((np.where(np.greater_equal(x8, -1), x9/(x12 + x8), x11 - x8 - 1) + 1.3090169943749475) - 2.7160576018412531e-17)/(x12*np.sqrt((x10**2 + 0.65450849718747373) - 1.3580288009206265e-17)))


def _perimeter_d_theta__n6(eps, theta, ell, phi):
    # perimeter_d_theta, fixed: n = 6; 94 operations, 33 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d_theta__n6_body(eps, theta, ell, phi)


def _perimeter_d_theta__n6_body(eps, theta, ell, phi):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = np.sin(phi)
    x3 = x2**2
    x4 = np.cos(phi)
    x5 = x0*x2
    x6 = x4 + x5
    x7 = np.hypot(x6, x2)
    x8 = x7 + 1
    x9 = x4*x5
    x10 = x3*(2*x3 + np.where(np.greater_equal(x9, -1), x1*x2**4/(x8 + x9), x7 - x9 - 1))/x8
    x11 = 0.8660254037844386*x4
    x12 = ((1/2))*x2
    x13 = x11 + x12
    x14 = x13**2
    x15 = 0.8660254037844386*x2
    x16 = ((1/2))*x4
    x17 = x0*x13
    x18 = -x15 + x16 + x17
    x19 = np.hypot(x13, x18)
    x20 = x19 + 1
    x21 = x17*(-x15 + x16)
    x22 = x14*(2*x14 + np.where(np.greater_equal(x21, -1), x1*x13**4/(x20 + x21), x19 - x21 - 1))/x20
    x23 = -x11 + x12
    x24 = -x23
    x25 = x24**2
    x26 = x0*x24
    x27 = x15 + x16
    x28 = -x26 + x27
    x29 = np.hypot(x23, x28)
    x30 = x29 + 1
    x31 = x26*x27
    x32 = x25*(2*x25 + np.where(np.less_equal(x31, 1), x1*x24**4/(x30 - x31), x29 + x31 - 1))/x30
    return 0.62040323940139974*ell*x0*(eps + 1)*(x1 + 1)*(2*x10/np.sqrt(x3 + x6**2) + 2*x22/np.sqrt(x14 + x18**2) + 2*x32/np.sqrt(x25 + x28**2))


def _perimeter_d_theta__n6_phidefault(eps, theta, ell):
    # perimeter_d_theta, fixed: n = 6, phi = default; 66 operations, 16 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d_theta__n6_phidefault_body(eps, theta, ell)


def _perimeter_d_theta__n6_phidefault_body(eps, theta, ell):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = x1 + 1
    x3 = 1/(np.hypot(1, x0) + 1)
    x4 = ((1/2))*x0
    x5 = (x4 - 0.8660254037844386) - 5.0175421109034514e-17
    x6 = np.hypot((1/2), x5)
    x7 = x6 + 1
    x8 = 0.4330127018922193*x0
    x9 = ((1/16))*x1
    x10 = 1.7320508075688772*x0
    x11 = (((1/4))*np.where(np.less_equal(x10, 4), x9/(x7 - x8), x6 + x8 - 1) + (1/8))/x7
    x12 = (x4 + 0.8660254037844386) + 5.0175421109034514e-17
    x13 = np.hypot((1/2), x12)
    x14 = x13 + 1
    x15 = (((1/4))*np.where(np.greater_equal(x10, -4), x9/(x14 + x8), x13 - x8 - 1) + (1/8))/x14
    return 0.62040323940139974*ell*x0*x2*(eps + 1)*(2*x11/np.sqrt(x5**2 + (1/4)) + 2*x15/np.sqrt(x12**2 + (1/4)) + 2*x3*(x1*x3 + 2)/np.sqrt(x2))


def _perimeter_d_theta__n7(eps, theta, ell, phi):
    # perimeter_d_theta, fixed: n = 7; 212 operations, 70 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d_theta__n7_body(eps, theta, ell, phi)


def _perimeter_d_theta__n7_body(eps, theta, ell, phi):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = np.sin(phi)
    x3 = x2**2
    x4 = np.cos(phi)
    x5 = x0*x2
    x6 = x4 + x5
    x7 = np.hypot(x6, x2)
    x8 = x7 + 1
    x9 = x4*x5
    x10 = 0.62348980185873348*x2
    x11 = 0.7818314824680298*x4
    x12 = x10 + x11
    x13 = x12**2
    x14 = 0.7818314824680298*x2
    x15 = 0.62348980185873348*x4
    x16 = x0*x12
    x17 = -x14 + x15 + x16
    x18 = np.hypot(x12, x17)
    x19 = x18 + 1
    x20 = x16*(-x14 + 0.62348980185873348*x4)
    x21 = 0.22252093395631439*x2
    x22 = 0.97492791218182362*x4
    x23 = x21 + x22
    x24 = x23**2
    x25 = 0.97492791218182362*x2
    x26 = 0.22252093395631439*x4
    x27 = x0*x23
    x28 = -x25 + x26 + x27
    x29 = np.hypot(x23, x28)
    x30 = x29 + 1
    x31 = x27*(-x25 + x26)
    x32 = 0.90096886790241915*x2
    x33 = 0.43388373911755812*x4
    x34 = x32 + x33
    x35 = x34**2
    x36 = 0.43388373911755812*x2
    x37 = 0.90096886790241915*x4
    x38 = x0*x34
    x39 = -x36 + x37 + x38
    x40 = np.hypot(x34, x39)
    x41 = x40 + 1
    x42 = x38*(-x36 + x37)
    x43 = x32 - x33
    x44 = -x43
    x45 = x44**2
    x46 = x0*x44
    x47 = x36 + x37
    x48 = -x46 + x47
    x49 = np.hypot(x43, x48)
    x50 = x49 + 1
    x51 = x46*x47
    x52 = x21 - x22
    x53 = -x52
    x54 = x53**2
    x55 = x0*x53
    x56 = x25 + x26
    x57 = -x55 + x56
    x58 = np.hypot(x52, x57)
    x59 = x58 + 1
    x60 = x55*x56
    x61 = x10 - x11
    x62 = -x61
    x63 = x62**2
    x64 = x0*x62
    x65 = x14 + x15
    x66 = -x64 + x65
    x67 = np.hypot(x61, x66)
    x68 = x67 + 1
    x69 = x64*x65
    return 0.52458125820643353*ell*x0*(eps + 1)*(x1 + 1)*(x13*(2*x13 + np.where(np.greater_equal(x20, -1), x1*x12**4/(x19 + x20), x18 - x20 - 1))/(x19*np.sqrt(x13 + x17**2)) + x24*(2*x24 + np.where(np.greater_equal(x31, -1), x1*x23**4/(x30 + x31), x29 - x31 - 1))/(x30*np.sqrt(x24 + x28**2)) + x3*(2*x3 + np.where(np.greater_equal(x9, -1), x1*x2**4/(x8 + x9), x7 - x9 - 1))/(x8*np.sqrt(x3 + x6**2)) + x35*(2*x35 + np.where(np.greater_equal(x42, -1), x1*x34**4/(x41 + x42), x40 - x42 - 1))/(x41*np.sqrt(x35 + x39**2)) + x45*(2*x45 + np.where(np.less_equal(x51, 1), x1*x44**4/(-x0*x44*x47 + x50), x49 + x51 - 1))/(x50*np.sqrt(x45 + x48**2)) + x54*(2*x54 + np.where(np.less_equal(x60, 1), x1*x53**4/(-x0*x53*x56 + x59), x58 + x60 - 1))/(x59*np.sqrt(x54 + x57**2)) + x63*(2*x63 + np.where(np.less_equal(x69, 1), x1*x62**4/(-x0*x62*x65 + x68), x67 + x69 - 1))/(x68*np.sqrt(x63 + x66**2)))


def _perimeter_d_theta__n7_phidefault(eps, theta, ell):
    # perimeter_d_theta, fixed: n = 7, phi = default; 132 operations, 31 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d_theta__n7_phidefault_body(eps, theta, ell)


def _perimeter_d_theta__n7_phidefault_body(eps, theta, ell):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = x1 + 1
    x3 = 1/(np.hypot(1, x0) + 1)
    x4 = 0.90096886790241915*x0
    x5 = (x4 - 0.43388373911755812) - 7.4071890789466767e-20
    x6 = np.hypot(x5, 0.90096886790241915)
    x7 = x6 + 1
    x8 = 0.3909157412340149*x0
    x9 = 0.65892978418482751*x1
    x10 = 0.22252093395631439*x0
    x11 = (x10 - 0.97492791218182362) + 1.2323837650624249e-17
    x12 = np.hypot(x11, 0.22252093395631439)
    x13 = x12 + 1
    x14 = 0.21694186955877906*x0
    x15 = 0.002451791281132128*x1
    x16 = (x4 + 0.43388373911755812) + 7.4071890789466767e-20
    x17 = np.hypot(x16, 0.90096886790241915)
    x18 = x17 + 1
    x19 = (x10 + 0.97492791218182362) - 1.2323837650624249e-17
    x20 = np.hypot(x19, 0.22252093395631439)
    x21 = x20 + 1
    x22 = 0.62348980185873348*x0
    x23 = (x22 - 0.7818314824680298) - 5.0743203625828678e-18
    x24 = np.hypot(x23, 0.62348980185873348)
    x25 = x24 + 1
    x26 = 0.48746395609091181*x0
    x27 = 0.1511184245340404*x1
    x28 = (x22 + 0.7818314824680298) + 5.0743203625828678e-18
    x29 = np.hypot(x28, 0.62348980185873348)
    x30 = x29 + 1
    return 0.52458125820643353*ell*x0*x2*(eps + 1)*(0.8117449009293668*((np.where(np.less_equal(x8, 1), x9/(x7 - x8), x6 + x8 - 1) + 1.6234898018587336) - 6.3861303257106693e-17)/(x7*np.sqrt((x5**2 + 0.8117449009293668) - 3.1930651628553347e-17)) + 0.38873953302184278*((np.where(np.greater_equal(x26, -1), x27/(x26 + x30), -x26 + x29 - 1) + 0.77747906604368555) + 4.4098656404037202e-17)/(x30*np.sqrt((x28**2 + 0.38873953302184278) + 2.2049328202018601e-17)) + 0.38873953302184278*((np.where(np.less_equal(x26, 1), x27/(x25 - x26), x24 + x26 - 1) + 0.77747906604368555) + 4.4098656404037202e-17)/(x25*np.sqrt((x23**2 + 0.38873953302184278) + 2.2049328202018601e-17)) + 0.049515566048790434*((np.where(np.greater_equal(x14, -1), x15/(x14 + x21), -x14 + x20 - 1) + 0.099031132097580868) + 5.8848590452550344e-18)/(x21*np.sqrt((x19**2 + 0.049515566048790434) + 2.9424295226275172e-18)) + x3*(x1*x3 + 2)/np.sqrt(x2) + 0.8117449009293668*((np.where(np.greater_equal(x8, -1), x9/(x18 + x8), x17 - x8 - 1) + 1.6234898018587336) - 6.3861303257106693e-17)/(x18*np.sqrt((x16**2 + 0.8117449009293668) - 3.1930651628553347e-17)) + 0.049515566048790434*((np.where(np.less_equal(x14, 1), x15/(x13 - x14), x12 + x14 - 1) + 0.099031132097580868) + 5.8848590452550344e-18)/(x13*np.sqrt((x11**2 + 0.049515566048790434) + 2.9424295226275172e-18)))


def _perimeter_d_theta__n8(eps, theta, ell, phi):
    # perimeter_d_theta, fixed: n = 8; 112 operations, 33 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d_theta__n8_body(eps, theta, ell, phi)


def _perimeter_d_theta__n8_body(eps, theta, ell, phi):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = np.sin(phi)
    x3 = x2**2
    x4 = np.cos(phi)
    x5 = x0*x2
    x6 = x4 + x5
    x7 = np.hypot(x6, x2)
    x8 = x7 + 1
    x9 = x4*x5
    x10 = x3*(2*x3 + np.where(np.greater_equal(x9, -1), x1*x2**4/(x8 + x9), x7 - x9 - 1))/x8
    x11 = x4**2
    x12 = -x0*x4 + x2
    x13 = np.hypot(x12, x4)
    x14 = x13 + 1
    x15 = x11*(2*x11 + np.where(np.less_equal(x9, 1), x1*x4**4/(x14 - x9), x13 + x9 - 1))/x14
    x16 = 0.70710678118654757*x2
    x17 = 0.70710678118654757*x4
    x18 = x16 + x17
    x19 = x18**2
    x20 = x0*x18
    x21 = -x16 + x17 + x20
    x22 = np.hypot(x18, x21)
    x23 = x22 + 1
    x24 = x16 - x17
    x25 = -x24
    x26 = x20*x25
    x27 = x19*(2*x19 + np.where(np.greater_equal(x26, -1), x1*x18**4/(x23 + x26), x22 - x26 - 1))/x23
    x28 = x25**2
    x29 = -x0*x25 + x18
    x30 = np.hypot(x24, x29)
    x31 = x30 + 1
    x32 = x28*(2*x28 + np.where(np.less_equal(x26, 1), x1*x25**4/(-x26 + x31), x26 + x30 - 1))/x31
    return 0.45508986056222733*ell*x0*(eps + 1)*(x1 + 1)*(2*x10/np.sqrt(x3 + x6**2) + 2*x15/np.sqrt(x11 + x12**2) + 2*x27/np.sqrt(x19 + x21**2) + 2*x32/np.sqrt(x28 + x29**2))


def _perimeter_d_theta__n8_phidefault(eps, theta, ell):
    # perimeter_d_theta, fixed: n = 8, phi = default; 63 operations, 15 intermediates
    with np.errstate(divide="ignore", invalid="ignore"):  # branches np.where discards
        return _perimeter_d_theta__n8_phidefault_body(eps, theta, ell)


def _perimeter_d_theta__n8_phidefault_body(eps, theta, ell):
    x0 = np.tan(theta)
    x1 = x0**2
    x2 = x1 + 1
    x3 = 1/(np.hypot(1, x0) + 1)
    x4 = 0.70710678118654757*x0
    x5 = (x4 - 0.70710678118654757) + 4.8336466567264567e-17
    x6 = np.hypot(0.70710678118654757, x5)
    x7 = x6 + 1
    x8 = ((1/2))*x0
    x9 = ((1/4))*x1
    x10 = (((1/2))*np.where(np.less_equal(x0, 2), x9/(x7 - x8), x6 + x8 - 1) + (1/2))/x7
    x11 = (x4 + 0.70710678118654757) - 4.8336466567264567e-17
    x12 = np.hypot(0.70710678118654757, x11)
    x13 = x12 + 1
    x14 = (((1/2))*np.where(np.greater_equal(x0, -2), x9/(x13 + x8), x12 - x8 - 1) + (1/2))/x13
    return 0.45508986056222733*ell*x0*x2*(eps + 1)*(2*x10/np.sqrt(x5**2 + (1/2)) + 2*x14/np.sqrt(x11**2 + (1/2)) + 2*x3*(x1*x3 + 2)/np.sqrt(x2))
