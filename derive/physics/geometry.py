"""Geometry of the regular n-gon under dilation and self-shear (paper: appendix C, section II).

Definitions, nothing else assumed:

* edge alpha of the regular n-gon points along psi_alpha = 2 pi alpha / n + phi and has length
  ell0 (appendix C uses phi = 0; the main text's hexagon has an edge perpendicular to the shear
  axis, phi = pi/2);
* the deformation gradient is F = F_theta . F_eps with F_theta = [[1, tan theta], [0, 1]] and
  F_eps = (1 + eps) I;
* a deformed edge has length |F nu_alpha| and the perimeter is their sum; the area of the
  deformed polygon is det F times the area of the regular one;
* lengths are in the paper's units: the undeformed cell has area ell**2 (in units of A0).

From these the module derives the area of the regular polygon (by triangles about the centre for
symbolic n, by the shoelace formula on the vertices for explicit n, and checks they agree), the
edge length that gives area ell**2, the isoperimetric quotient s0*(n) = P/sqrt(A), and the
deformed perimeter p(eps, theta, ell; n, phi).
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ..core.decide import vanishes
from ..core.ir import argument
from ..core.registry import Orientation, Sides, quantity
from ..core.symbols import ALPHA, STRETCH, T, ell, ell0, eps, n, phi, theta
from ..paper.citations import eq

#: Polygons derived in closed form for the paper (triangle to octagon; the hexagon is the main
#: text's cell, the pentagon the curved-tissue comparison's).
EXPLICIT_SIDES = (3, 4, 5, 6, 7, 8)

#: The main text's orientation: one edge perpendicular to the shear axis.
MAIN_TEXT_PHI = sp.pi / 2


def edge_direction(psi: sp.Expr) -> sp.Matrix:
    return sp.Matrix([sp.cos(psi), sp.sin(psi)])


def edge_angle(alpha: sp.Expr, sides: sp.Expr, orientation: sp.Expr) -> sp.Expr:
    return 2 * sp.pi * alpha / sides + orientation


def shear(t: sp.Expr) -> sp.Matrix:
    """F_theta of appendix C with t = tan(theta)."""
    return sp.Matrix([[1, t], [0, 1]])


def deformation(t: sp.Expr, stretch: sp.Expr = STRETCH) -> sp.Matrix:
    """F = F_theta . F_eps, with stretch = 1 + eps."""
    return shear(t) * (stretch * sp.eye(2))


def sheared_edge_length(psi: sp.Expr, t: sp.Expr = T) -> sp.Expr:
    """|F_theta nu| for a unit edge along psi.

    |F nu|^2 = (cos psi + t sin psi)^2 + sin^2 psi. Where sin psi is a known non-zero number this
    is rewritten exactly as |sin psi| sqrt((t + cot psi)^2 + 1), the main text's form; where
    sin psi = 0 the edge lies on the shear axis and keeps its length.
    """
    image = shear(t) * edge_direction(psi)
    radicand = image.dot(image)
    s, c = sp.sin(psi), sp.cos(psi)
    assert sp.expand(radicand - ((c + t * s) ** 2 + s**2)) == 0
    if s.is_number:
        if s == 0:
            return sp.Abs(c)
        return sp.Abs(s) * sp.sqrt((t + sp.cot(psi)) ** 2 + 1)
    # opposite edges (psi and psi + pi) have the same length: write both with one sign
    x, y = c + t * s, s
    x, y = (-x if x.could_extract_minus_sign() else x), (-y if y.could_extract_minus_sign() else y)
    return sp.sqrt(x**2 + y**2)


@cache
def regular_polygon_area_by_triangles() -> sp.Expr:
    """Area of the regular n-gon of edge ell0, symbolic n: n triangles about the centre."""
    R = sp.Symbol("R", positive=True)  # circumradius
    v0 = R * edge_direction(0)
    v1 = R * edge_direction(2 * sp.pi / n)
    chord = sp.sqrt(sp.trigsimp((v1 - v0).dot(v1 - v0)))
    (radius,) = sp.solve(sp.Eq(chord, ell0), R)
    triangle = sp.Rational(1, 2) * (v0[0] * v1[1] - v0[1] * v1[0])
    area = sp.simplify(sp.trigsimp((n * triangle).subs(R, radius)))
    return sp.simplify(area.rewrite(sp.cot))


def regular_polygon_vertices(sides: int, orientation: sp.Expr = 0) -> list[sp.Matrix]:
    """Vertices of the regular polygon with edges ell0 * nu_alpha, by summing the edges."""
    verts = [sp.zeros(2, 1)]
    for alpha in range(sides - 1):
        verts.append(verts[-1] + ell0 * edge_direction(edge_angle(alpha, sides, orientation)))
    return verts


@cache
def regular_polygon_area_by_shoelace(sides: int) -> sp.Expr:
    verts = regular_polygon_vertices(sides)
    twice = sum(verts[k][0] * verts[(k + 1) % sides][1] - verts[(k + 1) % sides][0] * verts[k][1]
                for k in range(sides))
    return sp.nsimplify(sp.simplify(twice / 2))


@cache
def edge_length_for_unit_scale() -> sp.Expr:
    """The edge length ell0 of the regular n-gon whose area is ell**2 (symbolic n)."""
    return edge_length_of_area(regular_polygon_area_by_triangles())


@cache
def edge_length_of_area(polygon: sp.Expr) -> sp.Expr:
    """ell0 solved from ``polygon`` (the area of the regular n-gon of edge ell0) = ell**2."""
    (sol,) = sp.solve(sp.Eq(polygon, ell**2), ell0)
    return sp.simplify(sol)


def _edge_scale(sides: sp.Expr, polygon: sp.Expr | None = None) -> sp.Expr:
    """ell0/ell of the regular polygon of area ell**2, from ``polygon`` (the value of
    polygon_area; by default derived here)."""
    edge = edge_length_for_unit_scale() if polygon is None else edge_length_of_area(polygon)
    return sp.simplify(edge.subs(n, sides) / ell)


def _to_paper_variables(expr: sp.Expr) -> sp.Expr:
    return expr.subs({T: sp.tan(theta), STRETCH: 1 + eps})


@cache
def perimeter_expr(sides: int | None = None, orientation: sp.Expr | None = None,
                   polygon: sp.Expr | None = None) -> sp.Expr:
    """p(eps, theta, ell) for explicit ``sides`` (else symbolic n, as a sum over edges) and an
    explicit orientation (else the symbol phi); ``polygon`` as for :func:`_edge_scale`."""
    orient = phi if orientation is None else orientation
    if sides is None:
        edge_sum = sp.Sum(sheared_edge_length(edge_angle(ALPHA, n, orient)), (ALPHA, 0, n - 1))
        scale = _edge_scale(n, polygon)
    else:
        edge_sum = sp.Add(*[sheared_edge_length(sp.simplify(edge_angle(a, sides, orient)))
                            for a in range(sides)])
        scale = _edge_scale(sp.Integer(sides), polygon)
    # |F nu| = (1 + eps) |F_theta nu| since F_eps is a positive multiple of the identity
    return _to_paper_variables(ell * STRETCH * scale * edge_sum)


@cache
def isoperimetric_quotient_expr() -> sp.Expr:
    perimeter = n * ell0
    quotient = sp.simplify(perimeter / sp.sqrt(regular_polygon_area_by_triangles()))
    # the paper's form sqrt(4 n tan(pi/n)): same function, checked, not assumed
    tidy = 2 * sp.sqrt(n * sp.tan(sp.pi / n))
    assert sp.simplify((quotient**2 - tidy**2).rewrite(sp.tan)) == 0
    return tidy


ORIENTATION_NOTE = (
    "phi is the polygon's orientation relative to the shear axis: edge alpha points along "
    "2 pi alpha/n + phi. The default phi = pi/2 (one edge perpendicular to the shear axis) is "
    "the main text's hexagon; appendix C's edges have phi = 0. For theta != 0 the two differ: "
    "the perimeter is invariant under rotating the whole configuration, not under rotating the "
    "polygon relative to the shear axis."
)


def perimeter_args() -> tuple:
    """eps, theta, ell (default 1), n (default 6: the main text's hexagon), phi."""
    return (argument("eps"), argument("theta"), argument("ell", 1, positional=True),
            argument("n", 6), argument("phi", MAIN_TEXT_PHI, "main-text orientation"))


#: The perimeter's variants: the general form, and per explicit n phi free and phi = pi/2.
PERIMETER_VARIANTS = (Sides(EXPLICIT_SIDES, general=True), Orientation())


@quantity("isoperimetric_quotient", notation=("s_0^{*}", "vmsstar"),
          topic="geometry", args=(argument("n"),),
          description="Isoperimetric quotient of the regular n-gon",
          defined_as="s0*(n) = P/sqrt(A)",
          paper_ref=f"{eq('isoperimetric')}, eq:isoperimetric",
          notes="Tends to 2 sqrt(pi) as n -> infinity (the disc).")
def isoperimetric_quotient():
    return isoperimetric_quotient_expr()


@quantity("polygon_area", notation=("A", "vmpolygonarea"),
          topic="geometry", args=(argument("ell0"), argument("n")),
          description="Area of the regular n-gon of edge length ell0",
          paper_ref="appendix C, A = (n/4) ell0^2 cot(pi/n)",
          notes="Derived from n triangles about the centre; equal to the shoelace area of the "
          "vertices built from the edges nu_alpha for every explicit n the pipeline derives.")
def polygon_area():
    general = regular_polygon_area_by_triangles()
    for k in EXPLICIT_SIDES:
        by_shoelace = regular_polygon_area_by_shoelace(k)
        assert vanishes((by_shoelace - general.subs(n, k)) / ell0**2), k
    return general


@quantity("area", notation=("a", "vmarea"),
          topic="geometry", args=(argument("eps"), argument("ell")),
          description="Area of the deformed cell", units="area",
          defined_as="a = A/A0 of the cell of size ell under the strain eps",
          paper_ref="section II, a = ell^2 (1 + eps)^2; appendix C, A = det(F) A_regular",
          notes="Independent of theta (det F_theta = 1) and of n.")
def area():
    return area_expr()


@cache
def area_expr() -> sp.Expr:
    """The undeformed polygon has area ell**2 by the choice of units; F multiplies areas by
    det F."""
    return sp.factor(deformation(sp.tan(theta), 1 + eps).det()) * ell**2


@quantity("edge_length", notation=(r"\ell_0", "vmedge"),
          topic="geometry", args=(argument("ell"), argument("n")),
          description="Edge length of the regular n-gon of linear size ell", units="length",
          defined_as="ell0 of the regular n-gon of area ell^2",
          paper_ref=f"section II, the prefactor of {eq('perimeter')}; appendix C, "
          "ell = ell0/sqrt(A0)",
          depends=("polygon_area",),
          notes="ell0 = ell sqrt(4 tan(pi/n)/n): solved from (n/4) ell0^2 cot(pi/n) = ell^2.")
def edge_length(need):
    return edge_length_of_area(need("polygon_area").expr)


@quantity("perimeter", notation=("p", "vmperimeter"),
          topic="geometry", args=perimeter_args(), variants=PERIMETER_VARIANTS,
          description="Perimeter of the n-gon under dilation and self-shear", units="length",
          defined_as="p(eps, theta, ell; n, phi), the sum of the deformed edges |F nu_alpha|",
          paper_ref=f"{eq('perimeter')}, the perimeter (hexagon, main text; see ERRATA.md), "
          "appendix C (general n)",
          depends=("polygon_area",), notes=ORIENTATION_NOTE)
def perimeter(n, phi, need):
    return perimeter_expr(n, phi, need("polygon_area").expr)


# --- derivatives of the perimeter, in forms free of cancellation -------------------------


def _edge_terms(sides: int | None, orientation: sp.Expr | None):
    """(s, c, g) per edge, or one symbolic summand with the edge index, for the edge sums."""
    orient = phi if orientation is None else orientation
    if sides is None:
        psi = edge_angle(ALPHA, n, orient)
        return [(sp.sin(psi), sp.cos(psi))], True
    psis = [sp.simplify(edge_angle(a, sides, orient)) for a in range(sides)]
    return [(sp.sin(p), sp.cos(p)) for p in psis], False


@cache
def perimeter_tilt_derivatives(sides: int | None, orientation: sp.Expr | None,
                               polygon: sp.Expr):
    """(dp/dtheta, d^2p/dtheta^2), each a sum of non-negative edge terms times t or 1.

    With g the sheared edge length, dg/dt = (c + ts) s/g and d^2g/dt^2 = s^4/g^3. Near t = 0
    the edge sum of dg/dt is a sum of O(1) terms adding up to O(t); subtracting the zero sum
    sum cs (n >= 3) edge by edge, dg/dt - cs = t s^2 (R + 2 s^2)/(g (g + 1)) with
    R = g - 1 - tsc >= 0 (checked below): non-negative terms times t. R + 2s^2 is formed
    directly as g + 1 - 2c^2 - tsc, which is O(1) where the terms matter.
    Then d/dtheta = (1 + t^2) d/dt.
    """
    terms, symbolic_n = _edge_terms(sides, orientation)
    first, second = [], []
    for s, c in terms:
        g = sp.sqrt((c + T * s) ** 2 + s**2)
        if s.is_number and s == 0:
            continue
        # R + 2 s^2 = g + 1 - 2c^2 - tsc: O(1) near t = 0 (2 s^2), so forming it directly
        # costs an absolute error of a few ulps only, and each edge term stays >= 0
        first.append(s**2 * (g + 1 - 2 * c**2 - T * s * c) / (g * (g + 1)))
        second.append(s**4 / g**3)
    # check the identities on a generic edge at 40 digits
    psi_v, t_v = sp.Float("0.7", 40), sp.Float("-1.3", 40)
    sv, cv = sp.sin(psi_v), sp.cos(psi_v)
    gv = sp.sqrt((cv + t_v * sv) ** 2 + sv**2)
    gt = sp.sqrt((cv + T * sv) ** 2 + sv**2)
    d1 = sp.diff(gt, T).subs(T, t_v)
    d2 = sp.diff(gt, T, 2).subs(T, t_v)
    assert abs(sp.N(d2 - sv**4 / gv**3, 40)) < 1e-35
    r_v = gv - 1 - t_v * sv * cv
    # the summand of the first derivative equals dg/dt minus the zero-sum part cs
    assert abs(sp.N(d1 - sv * cv - t_v * sv**2 * (r_v + 2 * sv**2) / (gv * (gv + 1)), 40)
               ) < 1e-35
    if symbolic_n:
        sum1 = sp.Sum(first[0], (ALPHA, 0, n - 1))
        sum2 = sp.Sum(second[0], (ALPHA, 0, n - 1))
        scale = _edge_scale(n, polygon)
    else:
        sum1, sum2 = sp.Add(*first), sp.Add(*second)
        scale = _edge_scale(sp.Integer(sides), polygon)
    sec2 = 1 + T**2
    pref = ell * STRETCH * scale
    d_theta = pref * sec2 * T * sum1
    d2_theta = pref * (sec2**2 * sum2 + 2 * T * sec2 * T * sum1)
    return _to_paper_variables(d_theta), _to_paper_variables(d2_theta)


@quantity("perimeter_d_eps", notation=(r"\partial_{\epsilon} p", "vmperimeterdeps"),
          topic="geometry", args=perimeter_args(),
          variants=PERIMETER_VARIANTS,
          description="Strain derivative of the perimeter", units="length",
          defined_as="dp/d eps = p/(1 + eps)",
          paper_ref="section III, the bulk modulus (p is linear in 1 + eps, so d^2p/d eps^2 = 0)",
          depends=("perimeter",),
          notes="Exact; d^2p/d eps^2 vanishes identically and is not emitted. " + ORIENTATION_NOTE)
def perimeter_d_eps(n, phi, need):
    # p = (1 + eps) q with q free of eps: dp/d eps = q, the perimeter's own edge terms (which
    # the bundle then shares with p)
    factors = sp.Mul.make_args(need("perimeter", n=n, phi=phi).expr)
    q = sp.Mul(*[f for f in factors if f != 1 + eps])
    assert factors.count(1 + eps) == 1 and not q.has(eps)
    return q


@quantity("perimeter_d_theta", notation=(r"\partial_{\theta} p", "vmperimeterdtheta"),
          topic="geometry", args=perimeter_args(),
          variants=PERIMETER_VARIANTS,
          description="Tilt derivative of the perimeter", units="length",
          defined_as="dp/d theta",
          paper_ref=f"{eq('stationarity')}, eq:analyticalminimization",
          depends=("polygon_area",),
          notes="A sum of non-negative edge terms times tan(theta): the cancelling cos sin/g parts "
          "(which add up to zero) are removed, so small theta keeps full relative accuracy. "
          + ORIENTATION_NOTE)
def perimeter_d_theta(n, phi, need):
    return perimeter_tilt_derivatives(n, phi, need("polygon_area").expr)[0]


@quantity("perimeter_d2_theta", notation=(r"\partial_{\theta}^{2} p", "vmperimeterdthetatheta"),
          topic="geometry", args=perimeter_args(),
          variants=PERIMETER_VARIANTS,
          description="Second tilt derivative of the perimeter", units="length",
          defined_as="d^2p/d theta^2",
          paper_ref="section IV (alpha = r (p - s0) d^2p/d theta^2 at theta = 0)",
          depends=("polygon_area",),
          notes="Edge terms s^4/g^3 (radicands grouped: no difference of u^2/(1+u^2)^(3/2) and "
          "1/sqrt(1+u^2)) plus 2 tan^2(theta) sec^2 times the first-derivative sum: every term "
          "non-negative. Ill-conditioned by nature only as |theta| -> pi/2, through tan. "
          + ORIENTATION_NOTE)
def perimeter_d2_theta(n, phi, need):
    return perimeter_tilt_derivatives(n, phi, need("polygon_area").expr)[1]


@quantity("perimeter_d2_eps_theta",
          notation=(r"\partial_{\epsilon}\partial_{\theta} p", "vmperimeterdepstheta"),
          topic="geometry", args=perimeter_args(),
          variants=PERIMETER_VARIANTS,
          description="Mixed strain-tilt derivative of the perimeter", units="length",
          defined_as="d^2p/d eps d theta = (dp/d theta)/(1 + eps)",
          paper_ref="section III (the coupling of strain and tilt)",
          depends=("perimeter_d_theta",),
          notes="Same form as dp/d theta. " + ORIENTATION_NOTE)
def perimeter_d2_eps_theta(n, phi, need):
    return need("perimeter_d_theta", n=n, phi=phi).expr / (1 + eps)


@quantity("perimeter_with_derivatives", topic="geometry", args=perimeter_args(),
          variants=PERIMETER_VARIANTS, bundle=True, compiled=True,
          description="Perimeter and its derivatives in strain and tilt, in one call",
          units="length",
          defined_as="p, dp/d eps, dp/d theta, d^2p/d theta^2 and d^2p/d eps d theta (shared "
                     "subexpressions), as a tuple",
          paper_ref="sections III-IV",
          depends=("perimeter", "perimeter_d_eps", "perimeter_d_theta", "perimeter_d2_theta",
                   "perimeter_d2_eps_theta"),
          notes="The same forms as perimeter, perimeter_d_eps, perimeter_d_theta, "
          "perimeter_d2_theta and perimeter_d2_eps_theta, evaluated together. "
          + ORIENTATION_NOTE)
def perimeter_with_derivatives(n, phi, need):
    members = ("perimeter", "perimeter_d_eps", "perimeter_d_theta", "perimeter_d2_theta",
               "perimeter_d2_eps_theta")
    return sp.Tuple(*(need(m, n=n, phi=phi).expr for m in members))
