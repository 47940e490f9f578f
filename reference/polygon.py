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

import functools

import mpmath

DPS = 50


def vertices(sides: int, phi, edge=1):
    verts = [(mpmath.mpf(0), mpmath.mpf(0))]
    for c, s in _directions(sides, phi, mpmath.mp.prec):
        x, y = verts[-1]
        verts.append((x + edge * c, y + edge * s))
    return verts


@functools.lru_cache(maxsize=4096)
def _directions(sides: int, phi, prec: int) -> tuple:
    """(cos psi, sin psi) of the first sides - 1 edges, psi = 2 pi a/n + phi, at the working
    precision ``prec`` (the same numbers vertices computed on each call: the minimisations
    build the same polygon thousands of times)."""
    out = []
    for a in range(sides - 1):
        psi = 2 * mpmath.pi * a / sides + phi
        out.append((mpmath.cos(psi), mpmath.sin(psi)))
    return tuple(out)


def deform(verts, theta, eps):
    t = mpmath.tan(mpmath.mpf(theta))
    s = 1 + mpmath.mpf(eps)  # never 1 + float: that would round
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
    return _unit_area_edge(sides, mpmath.mp.prec)


@functools.lru_cache(maxsize=256)
def _unit_area_edge(sides: int, prec: int):
    return 1 / mpmath.sqrt(area_of(vertices(sides, 0)))


def isoperimetric_quotient(sides: int):
    v = vertices(sides, 0)
    return perimeter_of(v) / mpmath.sqrt(area_of(v))


def cell(eps, theta, ell, sides: int, phi):
    """The deformed cell in the paper's units: undeformed area ell**2."""
    return deform(vertices(sides, mpmath.mpf(phi), mpmath.mpf(ell) * unit_area_edge(sides)),
                  theta, eps)


def perimeter(eps, theta, ell, sides: int, phi):
    return perimeter_of(cell(eps, theta, ell, sides, phi))


def area(eps, theta, ell, sides: int, phi):
    return area_of(cell(eps, theta, ell, sides, phi))


def energy(eps, theta, s0, r, ell, sides: int, phi):
    s0, r = mpmath.mpf(s0), mpmath.mpf(r)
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


def critical_strain(s0, ell, sides: int):
    """eps* = s0/(s0*(n) ell) - 1: where the dilated ground-state cell's perimeter is s0."""
    return s0 / (isoperimetric_quotient(sides) * ell) - 1


def energy_appendix_geometry(eps, theta, s0, r, ell_app, sides: int):
    """The appendix's energy from its definitions with its own ell = ell0/sqrt(A0), A0 = 1."""
    c = deform(vertices(sides, 0, ell_app), theta, eps)
    return (area_of(c) - 1) ** 2 / 2 + r * (perimeter_of(c) - s0) ** 2 / 2


def minimise_over_tilt(eps, s0, r, ell, sides: int, phi, tol=None):
    """Golden-section search of E over theta in [0, pi/2): E is unimodal there, since p is
    smallest at theta = 0 and grows with |theta| without bound. (A strongly compressed cell
    needs theta near pi/2: eps = -0.9, s0 = 3.6 gives 1.518 for the square.) Returns
    (theta, E)."""
    tol = mpmath.mpf(10) ** (-(mpmath.mp.dps // 2 + 2)) if tol is None else tol
    golden = (mpmath.sqrt(5) - 1) / 2

    def f(th):
        return energy(eps, th, s0, r, ell, sides, phi)

    a, b = mpmath.mpf(0), mpmath.pi / 2 - mpmath.mpf(10) ** (-(mpmath.mp.dps // 3))
    c, d = b - golden * (b - a), a + golden * (b - a)
    fc, fd = f(c), f(d)
    while b - a > tol:
        if fc < fd:
            b, d, fd = d, c, fc
            c = b - golden * (b - a)
            fc = f(c)
        else:
            a, c, fc = c, d, fd
            d = a + golden * (b - a)
            fd = f(d)
    theta = (a + b) / 2
    at_zero = f(mpmath.mpf(0))
    value = f(theta)
    return (theta, value) if value < at_zero else (mpmath.mpf(0), at_zero)


def minimised_energy(eps, s0, r, sides: int, phi):
    ell = ground_state_size(s0, r, sides)
    return minimise_over_tilt(eps, s0, r, ell, sides, phi)[1]


def bulk_modulus(eps, s0, r, sides: int, phi, h=None):
    """(1/2 a_cell) d^2/d eps^2 of the brute-force minimised energy, a_cell = ell^2, by a
    central difference at 50 digits (h = 1e-9: truncation ~1e-18 relative)."""
    h = mpmath.mpf("1e-9") if h is None else h
    ell = ground_state_size(s0, r, sides)
    e = [minimise_over_tilt(eps + k * h, s0, r, ell, sides, phi)[1] for k in (-1, 0, 1)]
    return (e[0] - 2 * e[1] + e[2]) / h**2 / (2 * ell**2)


def tilt_derivative(eps, s0, r, ell, sides: int, phi, order: int):
    """d^order E/d theta^order at theta = 0 (numerical differentiation at high precision)."""
    with mpmath.extradps(2 * DPS):
        return mpmath.diff(lambda th: energy(eps, th, s0, r, ell, sides, phi), 0, order)


# --- curved surfaces: references built from the geometry, not from the series ------------


def straight_polygon_area_ratio(kappa, sides: int):
    """Area of the straight-edged regular n-gon (circumradius 1) in Riemann normal
    coordinates of a surface of curvature kappa, over its flat area: the integral of the
    exact area element sin(sqrt(K) r)/(sqrt(K) r) (sinh for K < 0) over the polygon."""
    kappa = mpmath.mpf(kappa)
    apothem = mpmath.cos(mpmath.pi / sides)

    def radial(th):  # int_0^(a sec th) sqrt(det g) r dr
        rmax = apothem / mpmath.cos(th)
        if kappa > 0:
            k = mpmath.sqrt(kappa)
            return (1 - mpmath.cos(k * rmax)) / kappa
        if kappa < 0:
            k = mpmath.sqrt(-kappa)
            return (mpmath.cosh(k * rmax) - 1) / (-kappa)
        return rmax**2 / 2

    area = 2 * sides * mpmath.quad(radial, [0, mpmath.pi / sides])
    flat = sides * apothem**2 * mpmath.tan(mpmath.pi / sides)
    return area / flat


def _geodesic_polygon(c, sides: int, sign: int):
    """Vertices of the regular geodesic n-gon of circumradius c on the unit sphere (sign 1,
    in R^3) or the unit hyperboloid (sign -1, Minkowski R^{2,1}), centred on the pole."""
    out = []
    for k in range(sides):
        az = 2 * mpmath.pi * k / sides
        if sign > 0:
            out.append((mpmath.cos(c), mpmath.sin(c) * mpmath.cos(az),
                        mpmath.sin(c) * mpmath.sin(az)))
        else:
            out.append((mpmath.cosh(c), mpmath.sinh(c) * mpmath.cos(az),
                        mpmath.sinh(c) * mpmath.sin(az)))
    return out


def _inner(u, v, sign):
    first = u[0] * v[0]
    return (first if sign > 0 else -first) + u[1] * v[1] + u[2] * v[2]


def geodesic_polygon_measures(c, sides: int, sign: int):
    """(area, perimeter) of the regular geodesic polygon of circumradius c (unit |K|):
    edges from the inner products of the vertices, interior angles from the tangent vectors
    of the edges at each vertex, area from the angle excess (Gauss-Bonnet)."""
    c = mpmath.mpf(c)
    if sign < 0:  # coordinates grow as e^c, inner products cancel, angles are ~e^-c: carry
        # 4c/ln 10 more digits (the caller's precision is what the result keeps)
        with mpmath.workdps(mpmath.mp.dps + int(4 * c / mpmath.log(10)) + 10):
            area, perimeter = _measures(c, sides, sign)
        return +area, +perimeter
    return _measures(c, sides, sign)


def _measures(c, sides: int, sign: int):
    verts = _geodesic_polygon(c, sides, sign)
    perimeter = mpmath.mpf(0)
    angles = mpmath.mpf(0)
    for k in range(sides):
        p, q, o = verts[k], verts[(k + 1) % sides], verts[(k - 1) % sides]
        ip = _inner(p, q, sign)
        perimeter += mpmath.acos(ip) if sign > 0 else mpmath.acosh(-ip)

        def tangent(to, p=p):
            # project onto the tangent plane at p: <p, p> = 1 (sphere) or -1 (hyperboloid)
            s = _inner(p, to, sign) / sign
            return [to[i] - s * p[i] for i in range(3)]

        t1, t2 = tangent(q), tangent(o)
        cosang = _inner(t1, t2, sign) / mpmath.sqrt(_inner(t1, t1, sign) * _inner(t2, t2, sign))
        angles += mpmath.acos(cosang)
    excess = angles - (sides - 2) * mpmath.pi
    return (excess if sign > 0 else -excess), perimeter


def geodesic_area_ratio(kappa, sides: int):
    kappa = mpmath.mpf(kappa)
    sign = 1 if kappa > 0 else -1
    c = mpmath.sqrt(abs(kappa))
    area, _ = geodesic_polygon_measures(c, sides, sign)  # in units |K| = 1
    flat = sides * c**2 * mpmath.sin(2 * mpmath.pi / sides) / 2
    return area / flat


def geodesic_shape_index(curvature_area, sides: int):
    """P/sqrt(A) of the regular geodesic n-gon with K A given: the circumradius is found by
    a root search on the measured area."""
    ka = mpmath.mpf(curvature_area)
    sign = 1 if ka > 0 else -1
    target = abs(ka)
    guess = mpmath.sqrt(2 * target / (sides * mpmath.sin(2 * mpmath.pi / sides)))
    c = mpmath.findroot(lambda cc: geodesic_polygon_measures(cc, sides, sign)[0] - target,
                        guess)
    area, perimeter = geodesic_polygon_measures(c, sides, sign)
    return perimeter / mpmath.sqrt(area)


# --- the incremental elastic tensor of the mean-field cell -------------------------------

# --- the moduli a mechanical test measures: the stress response of the pre-stressed cell ---

def vertex_gradients(verts, s0, r):
    """dE/dx_v of E = (A - 1)^2/2 + r (P - s0)^2/2 at each vertex of the polygon (any
    orientation), written from the geometry: dA/dx_v = (y_{v+1} - y_{v-1}, x_{v-1} -
    x_{v+1})/2 for a counter-clockwise polygon (the negative for a clockwise one), dP/dx_v
    the unit vector of the edge into v minus that of the edge out of it. Returns (the
    gradients, A, P)."""
    m = len(verts)
    signed = mpmath.fsum(verts[k][0] * verts[(k + 1) % m][1]
                         - verts[(k + 1) % m][0] * verts[k][1] for k in range(m)) / 2
    orient = 1 if signed > 0 else -1
    a = abs(signed)
    units = []
    for k in range(m):
        dx = verts[(k + 1) % m][0] - verts[k][0]
        dy = verts[(k + 1) % m][1] - verts[k][1]
        length = mpmath.hypot(dx, dy)
        units.append((dx / length, dy / length, length))
    p = mpmath.fsum(u[2] for u in units)
    grads = []
    for k in range(m):
        nxt, prv = verts[(k + 1) % m], verts[(k - 1) % m]
        da = (orient * (nxt[1] - prv[1]) / 2, orient * (prv[0] - nxt[0]) / 2)
        into, out = units[(k - 1) % m], units[k]
        dp = (into[0] - out[0], into[1] - out[1])
        grads.append(((a - 1) * da[0] + r * (p - s0) * dp[0],
                      (a - 1) * da[1] + r * (p - s0) * dp[1]))
    return grads, a, p


def cauchy_stress(verts, s0, r):
    """The Cauchy stress of the cell, virial form: sigma_ij = (1/A) sum_v (dE/dx_v)_i x_v,j
    (= (1/A) dE/dF F^T at F = I; independent of the origin since the gradients sum to zero).
    Returns the 2 x 2 nested list."""
    grads, a, _ = vertex_gradients(verts, s0, r)
    pairs = list(zip(grads, verts, strict=True))
    return [[mpmath.fsum(g[i] * x[j] for g, x in pairs) / a for j in range(2)] for i in range(2)]


def _mapped(verts, f):
    return [(f[0][0] * x + f[0][1] * y, f[1][0] * x + f[1][1] * y) for x, y in verts]


def _energy_of(verts, s0, r):
    return (area_of(verts) - 1) ** 2 / 2 + r * (perimeter_of(verts) - s0) ** 2 / 2


def measured_state(eps, s0, r, sides: int, phi):
    """The mean-field state the moduli are measured about: the cell of ground-state size
    under (1 + eps) I at its minimising tilt, the golden-section tilt refined by a root of
    dE/dtheta (the search alone leaves theta good to half the digits). Returns (theta,
    vertices)."""
    s0, r, phi = mpmath.mpf(s0), mpmath.mpf(r), mpmath.mpf(phi)
    ell = ground_state_size(s0, r, sides)
    theta, _ = minimise_over_tilt(eps, s0, r, ell, sides, phi)
    if theta != 0:
        def slope(th):
            with mpmath.extradps(mpmath.mp.dps):
                return mpmath.diff(lambda t: energy(eps, t, s0, r, ell, sides, phi), th)
        theta = mpmath.findroot(slope, theta, tol=mpmath.mpf(10) ** (-2 * mpmath.mp.dps + 4))
        # near eps* the search can stop at a tilt that the root sends to ~0: the regular
        # cell, unless the tilt lowers the energy at the working precision
        if not (energy(eps, theta, s0, r, ell, sides, phi)
                < energy(eps, 0, s0, r, ell, sides, phi)):
            theta = mpmath.mpf(0)
    return theta, cell(eps, theta, ell, sides, phi)


def stress_moduli(eps, s0, r, sides: int, phi, alphas=None) -> dict:
    """The moduli a mechanical test measures about the mean-field state (measured_state: tilt
    held), at the working precision.

    From the Cauchy stress sigma (cauchy_stress, from the vertex gradients): the stress-
    response tensor B_ab = d sigma_a/d e_b of the state deformed by I + H, H = [[e_xx,
    g/2], [g/2, e_yy]] (Voigt: sigma = (s_xx, s_yy, s_xy), e = (e_xx, e_yy, g_xy)), by
    numerical first derivatives of sigma; from it the bulk modulus (B11 + B22 + 2 B12)/4,
    the pure-shear modulus along the axes (B11 + B22 - B12 - B21)/4 and along the diagonals
    B33, the principal pair (min, max over the axis alpha of the pure shear R(alpha) diag(1,
    -1) R(alpha)^T: the eigenvalues of the 2 x 2 form in (cos 2 alpha, sin 2 alpha)), Young's
    modulus and Poisson's ratio of uniaxial stress along x (1/S11 and -S21/S11, S = B^-1,
    written as minors of B so that a singular B gives E = 0).

    Independently of B, from the energy under exact finite deformations of the state:
    d^2E/dg^2/A for the simple shears [[1, g], [0, 1]] and [[1, 0], [g, 1]], d^2E/dg^2/(4A)
    for the pure shears R(alpha) diag(e^g, e^-g) R(alpha)^T (alphas: default 0, pi/12, pi/8,
    pi/4, pi/3), and A d^2E/dA^2 under the isotropic dilation sqrt(A'/A) I."""
    s0, r = mpmath.mpf(s0), mpmath.mpf(r)
    theta, base = measured_state(eps, s0, r, sides, phi)
    a = area_of(base)
    sigma = cauchy_stress(base, s0, r)

    def sigma_voigt(e):
        exx, eyy, g = e
        s = cauchy_stress(_mapped(base, [[1 + exx, g / 2], [g / 2, 1 + eyy]]), s0, r)
        return (s[0][0], s[1][1], s[0][1])

    b = [[None] * 3 for _ in range(3)]
    for col in range(3):
        for row in range(3):
            def comp(h, row=row, col=col):
                e = [mpmath.mpf(0)] * 3
                e[col] = h
                return sigma_voigt(e)[row]
            b[row][col] = mpmath.diff(comp, 0)

    def det2(m, rows, cols):
        return m[rows[0]][cols[0]] * m[rows[1]][cols[1]] - m[rows[0]][cols[1]] * m[rows[1]][cols[0]]

    det = mpmath.det(mpmath.matrix(b))
    minor11 = det2(b, (1, 2), (1, 2))
    minor12 = det2(b, (1, 2), (0, 2))  # row 1 and column 2 struck out (the cofactor of S21)
    mu_axes = (b[0][0] + b[1][1] - b[0][1] - b[1][0]) / 4
    off = (b[0][2] - b[1][2] + b[2][0] - b[2][1]) / 4
    centre, half = (mu_axes + b[2][2]) / 2, mpmath.sqrt(((mu_axes - b[2][2]) / 2) ** 2 + off**2)

    def simple(f_of):
        return mpmath.diff(lambda g: _energy_of(_mapped(base, f_of(g)), s0, r), 0, 2) / a

    def pure(alpha):
        c, s = mpmath.cos(alpha), mpmath.sin(alpha)

        def f_of(g):
            p, q = mpmath.exp(g), mpmath.exp(-g)
            return [[p * c * c + q * s * s, (p - q) * c * s],
                    [(p - q) * c * s, p * s * s + q * c * c]]
        return mpmath.diff(lambda g: _energy_of(_mapped(base, f_of(g)), s0, r), 0, 2) / (4 * a)

    def dilated(area_new):
        k = mpmath.sqrt(area_new / a)
        return _energy_of([(k * x, k * y) for x, y in base], s0, r)

    alphas = ([0, mpmath.pi / 12, mpmath.pi / 8, mpmath.pi / 4, mpmath.pi / 3]
              if alphas is None else alphas)
    return {"theta": theta, "area": a, "stress": sigma,
            "isotropic_stress": (sigma[0][0] + sigma[1][1]) / 2, "B": b,
            "bulk": (b[0][0] + b[1][1] + b[0][1] + b[1][0]) / 4,
            "shear_axes": mu_axes, "shear_diagonal": b[2][2],
            "shear_principal": (centre - half, centre + half),
            "youngs": det / minor11, "poisson": minor12 / minor11,
            "simple_shear": simple(lambda g: [[1, g], [0, 1]]),
            "simple_shear_transverse": simple(lambda g: [[1, 0], [g, 1]]),
            "pure_shear": {alpha: pure(mpmath.mpf(alpha)) for alpha in alphas},
            "bulk_energy": a * mpmath.diff(dilated, a, 2)}
