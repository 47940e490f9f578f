"""Cells on surfaces of constant Gaussian curvature (paper: section V, appendices A and B).

Metric. In Riemann normal coordinates about a point, radial lines are unit-speed geodesics
(Gamma(x0) = 0) and, by the Gauss lemma, orthogonal to the geodesic circles, so
ds^2 = dr^2 + J(r)^2 dphi^2. J is the transverse Jacobi field along a radial geodesic: the
geodesic deviation equation with the 2D curvature tensor R_1212 = K_G det g gives
J'' + K_G J = 0, with J(0) = 0 and J'(0) = 1 (normal coordinates are isometric at x0). The
power series of J is derived below from that equation; it gives det g = (J/r)^2 and the area
element sqrt(det g) = J/r to any order, and is checked against sin(sqrt(K) r)/sqrt(K) (sphere)
and sinh (hyperbolic plane) and against the classic g_ij = delta_ij - R_ikjl x^k x^l / 3.

Cells. Two models of a regular n-gon of circumradius R on the curved surface:

* *straight edges in normal coordinates* (the paper's model, appendix B): the flat polygon
  drawn in normal coordinates, its area the integral of sqrt(det g) over it. Its moments
  M_m = int |x|^(2m) d^2x over 2n triangles about the centre give the area series in
  kappa = K_G R^2, to any order, in symbolic n;
* *geodesic edges*: the regular geodesic polygon, exact by spherical (hyperbolic)
  trigonometry: the right triangle centre-vertex-edge midpoint has hypotenuse R, angle pi/n
  at the centre and half the interior angle B at the vertex, cot B = cos(sqrt(K) R) tan(pi/n)
  (cosh on the hyperbolic plane); the area is the angle excess over K_G, and the edge is
  2 arcsin(sin(sqrt(K) R) sin(pi/n))/sqrt(K).

The induced strain is eps_R = sqrt(A/A_flat) - 1 at equal R, and the shifted critical
shape index s0*(n) (1 + eps_R), with ell = 1 as in the paper.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ..core.construct import quotient
from ..core.decide import vanishes
from ..core.ir import SeriesRange, argument
from ..core.registry import Form, Orders, Sides, Values, quantity
from ..core.symbols import cells, curvature, curvature_area, kappa, n, radius, x, y
from ..core.symbols import n as symbols_n
from ..paper.citations import eq
from . import geometry

#: series orders emitted (number of curvature corrections), and the moments
SERIES_ORDERS = (1, 2, 3, 4)
MOMENTS = (0, 1, 2, 3, 4)
#: polygons the curvature quantities are emitted for in closed form (pentagon: the paper's)
CURVED_SIDES = (3, 4, 5, 6, 7, 8)

_r = sp.Symbol("r", nonnegative=True)
#: the constant Gaussian curvature while the metric is derived
K = sp.Symbol("K", real=True)
_u = sp.Symbol("u", real=True)
_th = sp.Symbol("theta", real=True)
_P = sp.Symbol("P", positive=True)  # pi/n kept symbolic while series are taken


@cache
def jacobi_coefficients(order: int) -> tuple[sp.Expr, ...]:
    """a_k of J(r) = sum a_k r^k from J'' + K J = 0, J(0) = 0, J'(0) = 1, through r^(2 order+1)."""
    top = 2 * order + 1
    a = sp.symbols(f"a0:{top + 3}")
    series = sum(a[k] * _r**k for k in range(top + 3))
    residual = sp.expand(sp.diff(series, _r, 2) + K * series)
    equations = [residual.coeff(_r, k) for k in range(top + 1)]
    equations += [a[0], a[1] - 1]
    solution = sp.solve(equations, a, dict=True)[0]
    return tuple(sp.factor(solution[a[k]]) for k in range(top + 1))


def area_element_series(order: int, rho2: sp.Expr) -> sp.Expr:
    """sqrt(det g) = J(r)/r through (K r^2)^order, with rho2 = K r^2."""
    coeffs = jacobi_coefficients(order)
    # J/r = sum_m a_(2m+1) r^(2m); a_(2m+1) is proportional to K^m
    terms = [sp.simplify(coeffs[2 * m + 1] / K**m) for m in range(order + 1)]
    return sum(t * rho2**m for m, t in enumerate(terms))


def metric_determinant_series(order: int, rho2: sp.Expr) -> sp.Expr:
    squared = sp.expand(area_element_series(order, _u) ** 2)
    return sum(squared.coeff(_u, m) * rho2**m for m in range(order + 1))


@cache
def normal_metric(order: int) -> sp.Matrix:
    """g_ij in Cartesian normal coordinates through (K |x|^2)^order."""
    r2 = x**2 + y**2
    det = metric_determinant_series(order, K * r2)
    radial = sp.Matrix([[x * x, x * y], [x * y, y * y]]) / r2
    return sp.simplify(radial + det * (sp.eye(2) - radial))


def riemann(curv: sp.Expr, a: int, b: int, c: int, d: int) -> sp.Expr:
    """R_abcd = K (delta_ac delta_bd - delta_ad delta_bc): the Riemann tensor of a surface of
    constant Gaussian curvature K in orthonormal coordinates at a point."""
    delta = sp.eye(2)
    return curv * (delta[a, c] * delta[b, d] - delta[a, d] * delta[b, c])


def _check_metric() -> None:
    """The series agrees with the exact sphere and hyperbolic metrics, and with the classic
    second-order form g_ij = delta_ij - (1/3) R_ikjl x^k x^l, R_ikjl = K(d_ij d_kl - d_il d_kj)."""
    order = 4
    rho = sp.Symbol("rho", positive=True)
    for sign, exact in ((1, sp.sin(rho) / rho), (-1, sp.sinh(rho) / rho)):
        want = sp.series(exact, rho, 0, 2 * order + 2).removeO()
        got = area_element_series(order, sign * rho**2)
        assert sp.expand(want - got) == 0
    g = normal_metric(1)
    X = (x, y)
    delta = sp.eye(2)
    for i in range(2):
        for j in range(2):
            classic = delta[i, j] - sp.Rational(1, 3) * sum(
                riemann(K, i, k, j, l) * X[k] * X[l] for k in range(2) for l in range(2))  # noqa: E741
            assert sp.simplify(g[i, j] - classic) == 0


@cache
def polygon_moment_expr(m: int, sides: int | None = None) -> sp.Expr:
    """int_D |x|^(2m) d^2x over the regular n-gon of circumradius R, as 2n triangles.

    In polar coordinates each of the 2n right triangles is 0 < theta < pi/n,
    0 < r < a sec(theta) with the apothem a = R cos(pi/n); the radial integral gives
    (a sec theta)^(2m+2)/(2m+2), and u = tan(theta) turns the angular one into
    int_0^tan(pi/n) (1 + u^2)^m du.
    """
    nn = n if sides is None else sp.Integer(sides)
    apothem = radius * sp.cos(sp.pi / nn)
    radial = sp.integrate(_r ** (2 * m + 1), (_r, 0, apothem / sp.cos(_th)))
    # sec(theta)^(2m+2) d theta = (1 + u^2)^m du
    assert sp.simplify(radial * sp.cos(_th) ** (2 * m + 2) - apothem ** (2 * m + 2)
                       / (2 * m + 2)) == 0
    angular = sp.integrate((1 + _u**2) ** m, (_u, 0, sp.tan(sp.pi / nn)))
    return sp.simplify(2 * nn * apothem ** (2 * m + 2) / (2 * m + 2) * angular)


@cache
def moment_ratio(m: int, sides: int | None) -> sp.Expr:
    """M_m / (M_0 R^(2m)): depends on n only."""
    return sp.simplify(polygon_moment_expr(m, sides) / (polygon_moment_expr(0, sides)
                                                         * radius ** (2 * m)))


@cache
def shape_factor_expr() -> sp.Expr:
    """f(n) defined by int |x|^2 = (R^2/2) f(n) A_flat, i.e. f = 2 M_1/(R^2 M_0)."""
    return sp.simplify(2 * moment_ratio(1, None))


@cache
def straight_area_ratio(order: int, sides: int | None) -> sp.Expr:
    """A/A_flat of the straight-edged polygon in normal coordinates through kappa^order."""
    coeffs = sp.Poly(area_element_series(order, _u), _u)
    return 1 + sum(coeffs.coeff_monomial(_u**m) * kappa**m * moment_ratio(m, sides)
                   for m in range(1, order + 1))


# --- geodesic polygons --------------------------------------------------------------------


@cache
def geodesic_excess_half_angle() -> dict[str, sp.Expr]:
    """B - B0 (B half the interior angle, B0 = pi/2 - pi/n its flat value) without cancellation.

    cot B = cos(c) T with c = sqrt(kappa) (sphere), T = tan(pi/n); cot B0 = T. With
    arccot x - arccot y = arctan((y - x)/(1 + x y)) this is arctan(2 T sin^2(c/2)/(1 + T^2 cos c)).
    """
    c, T = sp.symbols("c T", positive=True)
    sphere = sp.atan(2 * T * sp.sin(c / 2) ** 2 / (1 + T**2 * sp.cos(c)))
    # On the hyperbolic plane sinh and cosh overflow for c > 710 (kappa < -5e5) although the
    # ratio tends to 1/T. In q = exp(-c), m = 1 - q (sinh(c/2) = m/(2 sqrt q), cosh c =
    # (1 + q^2)/(2 q)) it is T m^2/(2 q + T^2 (1 + q^2)): bounded, a sum of positive terms
    # below, and m evaluated as -expm1(-c) by the printer (no cancellation for small c).
    q, m = sp.symbols("q m", positive=True)
    ratio = sp.cancel((2 * T * sp.sinh(c / 2) ** 2 / (1 + T**2 * sp.cosh(c))).subs(
        {sp.sinh(c / 2): m / (2 * sp.sqrt(q)), sp.cosh(c): (1 + q**2) / (2 * q)}))
    hyperbolic = -sp.atan(ratio.subs({m: 1 - sp.exp(-c), q: sp.exp(-c)}))
    for value in ("0.3", "1.1"):
        for tv in ("0.4", "1.7"):
            pt = {c: sp.Float(value, 40), T: sp.Float(tv, 40)}
            direct = sp.acot(sp.cos(c) * T) - sp.acot(T)
            assert abs(sp.N((direct - sphere).subs(pt), 40)) < 1e-35
            direct_h = sp.acot(sp.cosh(c) * T) - sp.acot(T)
            assert abs(sp.N((direct_h - hyperbolic).subs(pt), 40)) < 1e-35
    return {"sphere": sphere, "hyperbolic": hyperbolic, "c": c, "T": T}


def _flat_area_over_r2(sides: sp.Expr) -> sp.Expr:
    return sp.simplify(polygon_moment_expr(0, None).subs(n, sides) / radius**2)


@cache
def geodesic_area_ratio_expr(sides: int | None) -> sp.Expr:
    """A_geodesic / A_flat at equal circumradius, exact, as a function of kappa = K R^2."""
    nn = n if sides is None else sp.Integer(sides)
    forms = geodesic_excess_half_angle()
    c, T = forms["c"], forms["T"]
    flat = _flat_area_over_r2(nn)
    sub = {T: sp.tan(sp.pi / nn)}
    sphere = 2 * nn * forms["sphere"].subs(sub).subs(c, sp.sqrt(kappa)) / (kappa * flat)
    hyper = 2 * nn * forms["hyperbolic"].subs(sub).subs(c, sp.sqrt(-kappa)) / (kappa * flat)
    return sp.Piecewise((1, sp.Eq(kappa, 0)), (sphere, kappa > 0), (hyper, True))


@cache
def _geodesic_series_coefficients(top: int) -> tuple[sp.Expr, ...]:
    """Coefficients of the sphere formula's series in kappa, through kappa^max(SERIES_ORDERS),
    in terms of P = pi/n (kept a symbol while expanding), nn = n and F = A_flat/R^2. The same
    series holds on the hyperbolic plane (kappa < 0): the closed form is analytic in kappa."""
    forms = geodesic_excess_half_angle()
    c, T = forms["c"], forms["T"]
    k = sp.Symbol("k", positive=True)
    flat, nn = sp.Symbol("F", positive=True), sp.Symbol("nn", positive=True)
    expr = 2 * nn * forms["sphere"].subs(T, sp.tan(_P)).subs(c, sp.sqrt(k)) / (k * flat)
    ser = sp.expand(sp.series(expr, k, 0, top + 1).removeO())
    return tuple(sp.factor(ser.coeff(k, j)) for j in range(top + 1)), flat, nn


@cache
def _geodesic_area_series_term(j: int, sides: int | None, top: int) -> sp.Expr:
    """The coefficient of kappa^j, simplified once for every order that includes it; the
    constant term is checked to be 1 (the flat limit), proved where SymPy can, else at 50
    digits."""
    coeffs, flat, nn = _geodesic_series_coefficients(top)
    nval = n if sides is None else sp.Integer(sides)
    cj = sp.simplify(coeffs[j].subs({flat: _flat_area_over_r2(nval), nn: nval})
                     .subs(_P, sp.pi / nval))
    if j == 0:
        assert vanishes(cj - 1) is not False and abs(sp.N(cj - 1, 50)) < 1e-45
    return cj


@cache
def geodesic_area_ratio_series(order: int, sides: int | None) -> sp.Expr:
    """The series of the geodesic area ratio in kappa through kappa^order."""
    top = max(4, order)
    _geodesic_area_series_term(0, sides, top)  # the flat limit, checked
    terms = [_geodesic_area_series_term(j, sides, top) * kappa**j
             for j in range(1, order + 1)]
    return sp.Add(sp.Integer(1), *terms)


@cache
def geodesic_shape_index_expr(sides: int | None, quotient: sp.Expr) -> sp.Expr:
    """P/sqrt(A) of the regular geodesic n-gon with K A = curvature_area, exact.

    The angle excess fixes B = B0 + delta, delta = K A/(2n). Then
    sin^2(c/2) = (1 - cos c)/2 = (1 - cot(B) cot(pi/n))/2
               = (1 + T^2) tan(delta)/(2T (1 + T tan delta))
    (checked below), w for short; sphere: sin c = 2 sqrt(w (1 - w)); hyperbolic: the same with
    sinh, -w in place of w. The half edge h obeys sin h = sin c sin(pi/n). ``quotient`` is the
    value of isoperimetric_quotient (the flat polygon's).
    """
    nn = n if sides is None else sp.Integer(sides)
    T = sp.tan(sp.pi / nn)
    delta = curvature_area / (2 * nn)
    w = (1 + T**2) * sp.tan(delta) / (2 * T * (1 + T * sp.tan(delta)))
    # check the closed form of w against its definition, at explicit numbers
    b0 = sp.pi / 2 - sp.pi / nn
    for value in ("0.2", "-0.3"):
        at = {curvature_area: sp.Float(value, 40)}
        if sides is not None:
            direct = (1 - sp.cot(b0 + delta) * sp.cot(sp.pi / nn)) / 2
            assert abs(sp.N((direct - w).subs(at), 40)) < 1e-35
    v = w * (1 - w)
    s_n = sp.sin(sp.pi / nn)
    sphere = 2 * nn * sp.asin(2 * sp.sqrt(v) * s_n) / sp.sqrt(curvature_area)
    hyper = 2 * nn * sp.asinh(2 * sp.sqrt(-v) * s_n) / sp.sqrt(-curvature_area)
    flat = quotient.subs(n, nn)
    return sp.Piecewise((flat, sp.Eq(curvature_area, 0)), (sphere, curvature_area > 0),
                        (hyper, True))


_TAN = sp.Symbol("T", positive=True)  # tan(pi/n) while the geodesic series is built
_DELTA = sp.Symbol("delta", positive=True)


class _Truncated:
    """Power series in one variable through a fixed order, coefficients rational functions
    (each kept in lowest terms): the few operations the geodesic series needs, without
    SymPy's general series machinery (which takes minutes on the nested radicals)."""

    def __init__(self, coeffs, top: int):
        self.top = top
        self.c = [sp.cancel(x) for x in list(coeffs)[: top + 1]]
        self.c += [sp.Integer(0)] * (top + 1 - len(self.c))

    def __add__(self, other):
        return _Truncated([a + b for a, b in zip(self.c, other.c, strict=True)], self.top)

    def scale(self, factor):
        return _Truncated([factor * a for a in self.c], self.top)

    def __mul__(self, other):
        out = [sp.Integer(0)] * (self.top + 1)
        for i, a in enumerate(self.c):
            for j, b in enumerate(other.c[: self.top + 1 - i]):
                out[i + j] += a * b
        return _Truncated(out, self.top)

    def power(self, exponent):
        """self**exponent for a series with a non-zero constant term (the binomial series)."""
        lead = self.c[0]
        rest = _Truncated([sp.Integer(0)] + [a / lead for a in self.c[1:]], self.top)
        out, term = _Truncated([1], self.top), _Truncated([1], self.top)
        for k in range(1, self.top + 1):
            term = (term * rest).scale((exponent - k + 1) / sp.Integer(k))
            out = out + term
        return out.scale(lead**exponent)

    def compose(self, coeffs):
        """sum_k coeffs[k] self**k, for a series without constant term."""
        assert self.c[0] == 0
        out, term = _Truncated([coeffs[0]], self.top), _Truncated([1], self.top)
        for k in range(1, self.top + 1):
            term = term * self
            out = out + term.scale(coeffs[k])
        return out


@cache
def _geodesic_shape_series_coefficients(top: int) -> tuple[sp.Expr, ...]:
    """r_j(T) with P/sqrt(A) = 2 sqrt(n T) sum_j r_j(T) delta^j of the regular geodesic
    n-gon, delta = K A/(2n), T = tan(pi/n): rational functions of T, r_0 = 1.

    In the closed form (geodesic_shape_index_expr) P/sqrt(A) = 2n h/sqrt(K A) with sin h = u,
    u^2 = 4 sin^2(pi/n) w (1 - w) = 2 T tan(delta) (1 - w)/(1 + T tan(delta)) (sin^2(pi/n)
    (1 + T^2) = T^2); so P/sqrt(A) = 2 sqrt(n T) sqrt(u^2/(2 T delta)) g(u^2) with g(z) =
    asin(sqrt z)/sqrt z = sum_k (2k)!/(4^k k!^2 (2k + 1)) z^k. Every factor is a power series
    in delta whose coefficients are rational in T. Checked against the closed form at 40
    digits (n = 5, K A = 0.01: the remainder is O(delta^(top + 1)))."""
    t = _TAN
    taylor = sp.series(sp.tan(_DELTA), _DELTA, 0, top + 2).removeO()
    quotient = _Truncated([taylor.coeff(_DELTA, k + 1) for k in range(top + 1)], top)
    tan_delta = _Truncated([sp.Integer(0)] + quotient.c[:-1], top)  # tan(delta)
    inverse = (_Truncated([1], top) + tan_delta.scale(t)).power(-1)
    w = (tan_delta * inverse).scale((1 + t**2) / (2 * t))
    ratio = quotient * inverse * (_Truncated([1], top) + w.scale(-1))  # u^2/(2 T delta)
    u2 = _Truncated([sp.Integer(0)] + ratio.c[:-1], top).scale(2 * t)
    g = [sp.factorial(2 * k) / (4**k * sp.factorial(k) ** 2 * (2 * k + 1))
         for k in range(top + 1)]
    coeffs = tuple(sp.factor(c) for c in (ratio.power(sp.Rational(1, 2)) * u2.compose(g)).c)
    # the check: the closed form at n = 5, K A = 1/100, against the truncated sum
    area, sides = sp.Rational(1, 100), sp.Integer(5)
    delta, tan_n = area / (2 * sides), sp.tan(sp.pi / sides)
    exact = geodesic_shape_index_expr(5, geometry.isoperimetric_quotient_expr()).subs(
        curvature_area, area)
    summed = 2 * sp.sqrt(sides * tan_n) * sp.Add(*[c.subs(t, tan_n) * delta**j
                                                   for j, c in enumerate(coeffs)])
    assert abs(sp.N(exact - summed, 40)) < 10 * delta ** (top + 1)
    assert coeffs[0] == 1
    return coeffs


@cache
def _geodesic_shape_series_term(j: int, sides: int | None, top: int) -> sp.Expr:
    """The coefficient of (K A)^j: 2 sqrt(n T) r_j(T)/(2n)^j at T = tan(pi/n)."""
    nval = n if sides is None else sp.Integer(sides)
    tan_n = sp.tan(sp.pi / nval)
    r_j = _geodesic_shape_series_coefficients(top)[j].subs(_TAN, tan_n)
    return 2 * sp.sqrt(nval * tan_n) * r_j / (2 * nval) ** j


@cache
def geodesic_shape_index_series(order: int, sides: int | None,
                                quotient: sp.Expr | None = None) -> sp.Expr:
    """The series of geodesic_shape_index in K A through (K A)^order (its constant term from
    ``quotient``, the value of isoperimetric_quotient; derived here by default)."""
    nval = n if sides is None else sp.Integer(sides)
    terms = [_geodesic_shape_series_term(j, sides, max(4, order)) * curvature_area**j
             for j in range(1, order + 1)]
    flat = geometry.isoperimetric_quotient_expr() if quotient is None else quotient
    return flat.subs(n, nval) + sp.Add(*terms)


def _unit_area_radius2(sides: sp.Expr) -> sp.Expr:
    """R^2 of the flat regular n-gon of unit area."""
    return sp.simplify(1 / _flat_area_over_r2(sides))


def _sphere_kappa(sides: sp.Expr) -> sp.Expr:
    """kappa = K R^2 with K = 1/L^2 = 4 pi/N and R that of the unit-area flat polygon."""
    return 4 * sp.pi / cells * _unit_area_radius2(sides)


# --- declarations ------------------------------------------------------------------------

#: Where the truncated series are valid. The expansions are in K_G R^2 (K_G |x|^2, K_G A):
#: small against 1 means the cell is small against the radius of curvature. At |kappa| = 1
#: every emitted order is within 8 % of the exact geodesic polygon (n = 3; 2 % for n >= 4)
#: and within 0.3 % of the exact straight-edged area; at |K_G A| = 2 within 15 % (n = 3;
#: 3.5 % for n >= 4). Beyond, a truncated series can turn negative (an area ratio at
#: kappa = -10). tests/physics/test_curvature.py measures these claims.
KAPPA_SERIES = SeriesRange(kappa, sp.Integer(1), "kappa",
                           "K_G R^2 at most 1: the cell no larger than the radius of curvature")
AREA_SERIES = SeriesRange(curvature_area, sp.Integer(2), "curvature_area",
                          "K_G A at most 2 in magnitude: the cell small against the radius of "
                          "curvature")
POINT_SERIES = SeriesRange(curvature * (x**2 + y**2), sp.Integer(1), "curvature*(x**2 + y**2)",
                           "K_G |x|^2 at most 1: the point within a radius of curvature")

#: the series variants: per order, the general (symbolic-n) form and one per explicit n
SERIES_VARIANTS = (Orders(SERIES_ORDERS, valid=KAPPA_SERIES), Sides(CURVED_SIDES, general=True))
#: the exact closed form (order omitted) and the series
EXACT_AND_SERIES = (Orders(SERIES_ORDERS, exact=True, valid=KAPPA_SERIES),
                    Sides(CURVED_SIDES, general=True))


def curved_cell_args() -> tuple:
    return (argument("kappa"), argument("n", 5), argument("order", 1))


MODEL_NOTE_STRAIGHT = (
    "Model: the flat regular polygon drawn with straight edges in Riemann normal coordinates "
    "about its centre (the paper's appendix B); its area is the integral of sqrt(det g)."
)
MODEL_NOTE_GEODESIC = (
    "Model: the regular geodesic polygon (edges are geodesics), exact by spherical or "
    "hyperbolic trigonometry; it differs from the straight-edged model at first order in "
    "kappa, because its edges bow outward (sphere) or inward (hyperbolic plane) in normal "
    "coordinates."
)


@quantity("metric_determinant", notation=(r"\det g", "vmdetg"),
          topic="curvature",
          args=(argument("x"), argument("y"), argument("curvature"), argument("order", 1)),
          variants=(Orders(SERIES_ORDERS, valid=POINT_SERIES),),
          description="Determinant of the metric in Riemann normal coordinates",
          defined_as="det g for constant curvature, a series in K_G |x|^2",
          paper_ref="appendix A, det(g) = 1 - R|x|^2/3 (see ERRATA.md); section V",
          notes="Derived from the Jacobi equation J'' + K_G J = 0 (geodesic deviation with the 2D "
          "curvature tensor); det g = (J/r)^2 exactly, sin^2(sqrt(K) r)/(K r^2) on the sphere. "
          "order = number of curvature corrections. Normal coordinates cover K_G |x|^2 < pi^2 "
          "on the sphere; the polynomial is defined everywhere.")
def metric_determinant(order):
    _check_metric()
    return metric_determinant_series(order, curvature * (x**2 + y**2))


@quantity("area_element", notation=(r"\sqrt{\det g}", "vmareaelement"),
          topic="curvature",
          args=(argument("x"), argument("y"), argument("curvature"), argument("order", 1)),
          variants=(Orders(SERIES_ORDERS, valid=POINT_SERIES),),
          description="Area element of the metric in Riemann normal coordinates",
          defined_as="sqrt(det g), a series in K_G |x|^2",
          paper_ref="section V, A = int sqrt(det g) d^2x",
          notes="J(r)/r = 1 - K r^2/6 + K^2 r^4/120 - ...: sin(sqrt(K) r)/(sqrt(K) r) on the "
          "sphere, sinh on the hyperbolic plane.")
def area_element(order):
    return area_element_series(order, curvature * (x**2 + y**2))


@quantity("polygon_moment", notation=("M_m", "vmpolymoment"),
          topic="curvature",
          args=(argument("radius"), argument("n"), argument("m", 1)),
          variants=(Values("m", MOMENTS),),
          description="Moment of the radius's power 2m over the regular n-gon",
          defined_as="int_D |x|^(2m) d^2x over the regular n-gon of circumradius R",
          paper_ref="appendix B (m = 0, 1)",
          notes="Over 2n right triangles about the centre, in symbolic n. As n -> infinity it "
          "tends to the disc's pi R^(2m+2)/(m+1).")
def polygon_moment(m):
    return polygon_moment_expr(m)


@quantity("curvature_shape_factor", notation=("f", "vmshapefactor"),
          topic="curvature", args=(argument("n"),),
          description="Second moment of the regular n-gon relative to the disc's",
          defined_as="f(n) = 2 M_1/(R^2 M_0)",
          paper_ref=f"{eq('curved_area')}, eq:curvedarea, f(n)",
          notes="f(n) = cos^2(pi/n) (2/3 + sec^2(pi/n)/3), tending to 1 (the disc).")
def curvature_shape_factor():
    return shape_factor_expr()


@quantity("curved_area_ratio", notation=(r"A/\bar{A}", "vmarearatio"),
          topic="curvature", args=curved_cell_args(),
          variants=SERIES_VARIANTS,
          description="Area of the straight-edged n-gon in normal coordinates over its flat area",
          defined_as="A series in kappa = K_G R^2",
          paper_ref=f"{eq('curved_area')}, eq:curvedarea (see ERRATA.md)",
          notes=MODEL_NOTE_STRAIGHT + " First order: 1 - kappa f(n)/12.")
def curved_area_ratio(order, n):
    return straight_area_ratio(order, n)


@quantity("induced_strain", notation=(r"\epsilon_{\mathcal{R}}", "vminducedstrain"),
          topic="curvature", args=curved_cell_args(),
          variants=SERIES_VARIANTS,
          description="Strain induced by curvature at equal circumradius",
          defined_as="eps_R = sqrt(A/A_flat) - 1 at equal R",
          paper_ref=f"{eq('induced_strain')}, the induced strain", depends=("curved_area_ratio",),
          notes=MODEL_NOTE_STRAIGHT + " Evaluated as y/(1 + sqrt(1 + y)), y = A/A_flat - 1, "
          "so it keeps full relative accuracy for tiny kappa.")
def induced_strain(order, n, need):
    return sp.sqrt(need("curved_area_ratio", order=order, n=n).expr) - 1


def _sstar_of(sides: int | None, need) -> sp.Expr:
    """s0*(n) from the value of isoperimetric_quotient."""
    return need("isoperimetric_quotient").expr.subs(n, n if sides is None else sides)


@quantity("curved_critical_shape_index", notation=(r"s_0^{\mathrm{critical}}", "vmcurvedcrit"),
          topic="curvature", args=curved_cell_args(),
          variants=SERIES_VARIANTS, compiled=True,
          description="Critical shape index shifted by curvature",
          defined_as="s0*(n) (1 + eps_R), ell = 1",
          paper_ref=f"{eq('shifted_critical_shape_index')}, the shifted critical shape index",
          depends=("curved_area_ratio", "isoperimetric_quotient"),
          notes=MODEL_NOTE_STRAIGHT)
def curved_critical_shape_index(order, n, need):
    return _sstar_of(n, need) * sp.sqrt(need("curved_area_ratio", order=order, n=n).expr)


#: below this |K_G R^2| (or |K_G A|) the first-order series replaces the closed form: the
#: latter's 1/kappa and sin^2(sqrt(kappa)/2) leave the double range for subnormal kappa
#: (1e-320 gave inf, and a shape index 1e-3 off) and cost an ulp or two well before; the
#: series' next term is below 1e-17 relative here (|c2| < 0.07 for n = 3..8)
TINY_CURVATURE = sp.Float("1e-8")


def _tiny_curvature_guard(exact: sp.Expr, x: sp.Symbol, series: sp.Expr) -> Form:
    """The exact closed form, evaluated as its first-order series below |x| = TINY_CURVATURE
    (equal there to rounding); the equation shows the closed form."""
    return Form(sp.Piecewise((series, sp.Abs(x) < TINY_CURVATURE), (exact, True)), exact)


@quantity("geodesic_area_ratio", notation=(r"A_{\mathrm{geo}}/\bar{A}", "vmgeoarearatio"),
          topic="curvature",
          args=(argument("kappa"), argument("n", 5),
                argument("order", sp.Integer(0), "exact (closed form)")),
          variants=EXACT_AND_SERIES,
          description="Area of the regular geodesic n-gon over the flat one, equal circumradius",
          defined_as="A function of kappa = K_G R^2: exact, or its series",
          paper_ref="section V (the exact geometry the expansion approximates)",
          notes=MODEL_NOTE_GEODESIC + " Omit order for the exact closed form (angle excess, "
          "written without cancellation: B - B0 = arctan(2 T sin^2(c/2)/(1 + T^2 cos c)); "
          "below |kappa| = 1e-8 its first-order series, exact to rounding there: 1/kappa and "
          "sin^2 would leave the double range for subnormal kappa); order = m gives the series "
          "through kappa^m.")
def geodesic_area_ratio(order, n):
    if order is not None:
        return geodesic_area_ratio_series(order, n)
    return _tiny_curvature_guard(geodesic_area_ratio_expr(n), kappa,
                                 geodesic_area_ratio_series(1, n))


@quantity("geodesic_shape_index", notation=(r"s_{\mathrm{geo}}", "vmgeoshape"),
          topic="curvature",
          args=(argument("curvature_area"), argument("n", 5),
                argument("order", sp.Integer(0), "exact (closed form)")),
          variants=(Orders(SERIES_ORDERS, exact=True, valid=AREA_SERIES),
                    Sides(CURVED_SIDES, general=True)),
          description="Shape index of the regular geodesic n-gon at a given curvature",
          defined_as="P/sqrt(A) with K_G A given",
          paper_ref="section V (the geodesic polygon's own isoperimetric quotient)",
          depends=("isoperimetric_quotient",),
          notes=MODEL_NOTE_GEODESIC + " s0*(n) at K_G A = 0; below it on the sphere, above it "
          "on the hyperbolic plane. Closed form without cancellation for tiny K_G A (omit "
          "order; below |K_G A| = 1e-8 its first-order series, exact to rounding there); "
          "order = m gives its series through (K_G A)^m.")
def geodesic_shape_index(order, n, need):
    quotient = need("isoperimetric_quotient").expr
    if order is not None:
        return geodesic_shape_index_series(order, n, quotient)
    return _tiny_curvature_guard(geodesic_shape_index_expr(n, quotient), curvature_area,
                                 geodesic_shape_index_series(1, n, quotient))


#: which of the two sphere models to use, in both functions' docstrings
SPHERE_GUIDANCE = (
    "Which to use: sphere_geodesic_shape_index for the rigidity threshold of a vertex model on "
    "the sphere (cells with great-circle edges): it is the exact lower bound of the threshold, "
    "which the Goldberg tilings (12 pentagons) attain. sphere_critical_shape_index (and "
    f"sphere_critical_shift) is the paper's own model of its {eq('pentagon_shift')}, carried "
    "out correctly: a flat cell drawn with straight edges in normal coordinates, a series in the "
    "curvature (order = 1, 2, ...; there is no exact form to omit order for). Its downward "
    "shift from s0*(n) is about five times smaller than the geodesic polygon's at large N, "
    "because straight edges in normal coordinates are not geodesics: the geodesic cell's edges "
    "bow outward, which changes its area at first order in the curvature."
)

#: the series variants of the sphere of N unit cells (kappa = 4 pi R_cell^2/N)
SPHERE_SERIES_VARIANTS = (
    Orders(SERIES_ORDERS, valid=SeriesRange(
        _sphere_kappa(symbols_n), sp.Integer(1), "kappa = 4*pi*R_cell**2/cells",
        KAPPA_SERIES.why)),
    Sides(CURVED_SIDES, general=True))


@quantity("sphere_critical_shape_index", notation=(r"s_0^{\mathrm{critical}}", "vmspherecrit"),
          topic="curvature",
          args=(argument("cells"), argument("n", 5), argument("order", 1)),
          variants=SPHERE_SERIES_VARIANTS,
          description="Critical shape index on a sphere of N unit cells, a series",
          defined_as="Cells of unit mean area on a sphere of radius sqrt(N/(4 pi)), straight-"
                     "edged model (the paper's), a series in the curvature",
          paper_ref=f"{eq('pentagon_shift')}, eq:pentagonshift (see ERRATA.md)",
          depends=("curved_area_ratio", "isoperimetric_quotient"),
          notes=MODEL_NOTE_STRAIGHT + " K_G = 4 pi/N and R_cell is the circumradius of the "
          "flat unit-area n-gon (R^2 = 1/2.3776 for the pentagon). " + SPHERE_GUIDANCE)
def sphere_critical_shape_index(order, n, need):
    sides = symbols_n if n is None else sp.Integer(n)
    ratio = need("curved_area_ratio", order=order, n=n).expr
    return _sstar_of(n, need) * sp.sqrt(ratio.subs(kappa, _sphere_kappa(sides)))


@quantity("sphere_critical_shift", notation=(r"\Delta s_0^{\mathrm{critical}}",
                                             "vmspherecritshift"),
          topic="curvature",
          args=(argument("cells"), argument("n", 5), argument("order", 1)),
          variants=SPHERE_SERIES_VARIANTS,
          description="Shift of the critical shape index on a sphere of N unit cells",
          defined_as="s0^critical(N) - s0*(n) (negative: downward), straight-edged model (the "
                     "paper's), a series in the curvature",
          paper_ref=f"{eq('pentagon_shift')}, eq:pentagonshift, the shift (see ERRATA.md)",
          depends=("curved_area_ratio", "isoperimetric_quotient"),
          notes=MODEL_NOTE_STRAIGHT + " s0*(n) (sqrt(A/A_flat) - 1) at kappa = 4 pi "
          "R_cell^2/N: sphere_critical_shape_index minus s0*(n), evaluated as s0*(n) y/(1 + "
          "sqrt(1 + y)), y = A/A_flat - 1, without the cancellation of that difference at "
          "large N. " + SPHERE_GUIDANCE)
def sphere_critical_shift(order, n, need):
    sides = symbols_n if n is None else sp.Integer(n)
    ratio = need("curved_area_ratio", order=order, n=n).expr.subs(kappa, _sphere_kappa(sides))
    sstar = _sstar_of(n, need)
    # y = A/A_flat - 1 as a polynomial in 1/N without its constant term: s0* (sqrt(1 + y) - 1)
    # would cancel at large N (and SymPy distributes an integer s0*, 4 for the square, over
    # the difference, where the numerical stage no longer sees it)
    excess = sp.expand(ratio - 1)
    # (built as the evaluated quotient is, without its sign queries: 0.4-17 s a variant)
    return Form(quotient(sstar * excess, sp.sqrt(1 + excess) + 1),
                sstar * (sp.sqrt(ratio) - 1))


@quantity("sphere_geodesic_shape_index", notation=(r"s_{\mathrm{geo}}", "vmspheregeoshape"),
          topic="curvature",
          args=(argument("cells"), argument("n", 5)),
          variants=(Sides(CURVED_SIDES, general=True),),
          description="Exact shape index of the unit geodesic n-gon on a sphere of N cells",
          defined_as="The regular geodesic n-gon of unit area on the sphere of N unit cells: "
                     "the lower bound of the vertex model's rigidity threshold there",
          paper_ref="section V, comparison with simulation (exact geodesic counterpart)",
          depends=("geodesic_shape_index",),
          notes=MODEL_NOTE_GEODESIC + " K_G A = 4 pi/N: exact (closed form), no order to "
          "choose. " + SPHERE_GUIDANCE)
def sphere_geodesic_shape_index(n, need):
    sides = symbols_n if n is None else sp.Integer(n)
    variant = need("geodesic_shape_index", order=None, n=n)

    def on_sphere(expr):
        return expr.subs(curvature_area, 4 * sp.pi / cells).subs(symbols_n, sides)

    # evaluated with the tiny-area series branch (huge N), shown as the closed form
    return Form(on_sphere(variant.expr), on_sphere(variant.shown))


def first_order_coefficients() -> dict[str, sp.Expr]:
    """First-order kappa coefficients of both models (for the docs and the tests)."""
    straight = sp.simplify(straight_area_ratio(1, None).coeff(kappa, 1))
    geodesic = sp.simplify(geodesic_area_ratio_series(1, None).coeff(kappa, 1))
    assert vanishes(straight + shape_factor_expr() / 12)
    return {"straight": straight, "geodesic": geodesic}
