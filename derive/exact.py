"""Independent references at high precision: the polygon built vertex by vertex in mpmath.

Nothing here uses a derived formula. The regular polygon is built by adding its edges
(appendix C's nu_alpha, rotated by phi), deformed by the matrix F, and measured: perimeter as
the sum of the distances between consecutive vertices, area by the shoelace formula, the
isoperimetric quotient as P/sqrt(A), the energy from its definition, and the ground-state size
by minimising that energy over the polygon's size with mpmath's root finder applied to a
high-precision numerical derivative. The erratum evidence and the tests decide disagreements
with these.
"""

from __future__ import annotations

import mpmath

DPS = 50


def vertices(sides: int, phi, edge=1):
    verts = [(mpmath.mpf(0), mpmath.mpf(0))]
    for a in range(sides - 1):
        psi = 2 * mpmath.pi * a / sides + phi
        x, y = verts[-1]
        verts.append((x + edge * mpmath.cos(psi), y + edge * mpmath.sin(psi)))
    return verts


def deform(verts, theta, eps):
    t = mpmath.tan(theta)
    s = 1 + eps
    return [(s * (x + t * y), s * y) for x, y in verts]


def perimeter_of(verts):
    m = len(verts)
    return mpmath.fsum(mpmath.hypot(verts[(k + 1) % m][0] - verts[k][0],
                                    verts[(k + 1) % m][1] - verts[k][1]) for k in range(m))


def area_of(verts):
    m = len(verts)
    return abs(mpmath.fsum(verts[k][0] * verts[(k + 1) % m][1]
                           - verts[(k + 1) % m][0] * verts[k][1] for k in range(m))) / 2


def unit_area_edge(sides: int):
    """Edge length of the regular polygon of area 1, measured (not from a formula)."""
    return 1 / mpmath.sqrt(area_of(vertices(sides, 0)))


def isoperimetric_quotient(sides: int):
    v = vertices(sides, 0)
    return perimeter_of(v) / mpmath.sqrt(area_of(v))


def cell(eps, theta, ell, sides: int, phi):
    """The deformed cell in the paper's units: undeformed area ell**2."""
    return deform(vertices(sides, phi, ell * unit_area_edge(sides)), theta, eps)


def perimeter(eps, theta, ell, sides: int, phi):
    return perimeter_of(cell(eps, theta, ell, sides, phi))


def area(eps, theta, ell, sides: int, phi):
    return area_of(cell(eps, theta, ell, sides, phi))


def energy(eps, theta, s0, r, ell, sides: int, phi):
    c = cell(eps, theta, ell, sides, phi)
    return (area_of(c) - 1) ** 2 / 2 + r * (perimeter_of(c) - s0) ** 2 / 2


def ground_state_size(s0, r, sides: int):
    """argmin over ell of the regular polygon's energy; 1 in the compatible regime."""
    s0, r = mpmath.mpf(s0), mpmath.mpf(r)
    sstar = isoperimetric_quotient(sides)
    if s0 >= sstar:
        return mpmath.mpf(1)

    def slope(x):
        return mpmath.diff(lambda y: energy(0, 0, s0, r, y, sides, 0), x)

    lo, hi = s0 / sstar, mpmath.mpf(1)
    # the minimiser lies in (s0/s0*, 1): the slope is negative at lo, positive at hi
    return mpmath.findroot(slope, (lo, hi), solver="anderson", tol=mpmath.mpf(10) ** (-DPS + 5))


def energy_appendix_geometry(eps, theta, s0, r, ell_app, sides: int):
    """The appendix's energy from its definitions with its own ell = ell0/sqrt(A0), A0 = 1."""
    c = deform(vertices(sides, 0, ell_app), theta, eps)
    return (area_of(c) - 1) ** 2 / 2 + r * (perimeter_of(c) - s0) ** 2 / 2
