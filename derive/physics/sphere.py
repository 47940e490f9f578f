"""Geodesic cells on the sphere: the arcs and triangles a vertex model on the sphere sums.

A cell of a tiling of the sphere has great-circle edges; on the sphere of radius L its
perimeter is L times the sum of its edges' central angles, and its area L^2 times its
spherical excess, which is the sum of the solid angles of a fan of triangles (vertex 0 to
each edge). The simulation (simulation/sphere.py) evaluates these kernels over every edge and
triangle of a tiling and adds up E = sum_cells 1/2 (A - 1)^2 + r/2 (P - s0)^2 and its gradient
by the chain rule, dE = sum (A - 1) dA + r (P - s0) dP.

The vertices are any non-zero vectors from the centre: both kernels depend on directions only
(homogeneous of degree 0 in each vertex), so their gradients are tangent to the sphere and a
minimiser may move the vertices freely in space.

* the central angle between a and b: psi = 2 atan2(|u - v|, |u + v|) on the unit vectors
  u = a/|a|, v = b/|b| (no cancellation for short edges, unlike acos of the dot product, and
  none near antipodal vertices either, where the chord form 2 asin(|u - v|/2) rounded its
  argument above 1: NaN at b = -a/2);
* the solid angle of the triangle abc (Van Oosterom and Strackee's formula) on the unit
  vectors u, v, w: tan(Omega/2) = u.(v x w)/(1 + u.v + v.w + w.u), positive for abc
  counter-clockwise seen from outside; the arctangent form holds while the denominator is
  positive (every pairwise angle below 2 pi/3 suffices: the triangles of a tiling's cells).

Each kernel is checked against an independent formula at 40 digits (the dot-product arccos,
and the excess of the triangle's angles by the spherical law of cosines).
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ..core.ir import Requires, argument
from ..core.registry import Form, quantity
from ..core.symbols import VERTEX

_A, _B, _C = (sp.Matrix([v.symbol for v in VERTEX[3 * i:3 * i + 3]]) for i in range(3))


def _norm(v: sp.Matrix) -> sp.Expr:
    return sp.sqrt(v.dot(v))


@cache
def arc_angle_expr() -> sp.Expr:
    psi = _on_units("arc").xreplace(_units(2))
    rng = [sp.Rational(k, 7) for k in (3, -5, 2, 1, 4, -6)]
    at = dict(zip([v.symbol for v in VERTEX[:6]], rng, strict=True))
    direct = sp.acos(_A.dot(_B) / (_norm(_A) * _norm(_B)))
    assert abs(sp.N((psi - direct).subs(at), 40)) < 1e-35
    return psi


@cache
def triangle_solid_angle_expr() -> sp.Expr:
    omega = _on_units("triangle").xreplace(_units(3))
    # the excess of the angles: cos of a side from the dot products, the angles by the
    # spherical law of cosines
    vals = [sp.Rational(k, 9) for k in (9, 1, 2, 2, 8, 1, 1, 3, 9)]
    at = dict(zip([v.symbol for v in VERTEX], vals, strict=True))
    u = [sp.Matrix([at[s] for s in m]) for m in (_A, _B, _C)]
    u = [w / _norm(w) for w in u]
    side = [sp.acos(u[(i + 1) % 3].dot(u[(i + 2) % 3])) for i in range(3)]  # opposite i
    angles = [sp.acos((sp.cos(side[i]) - sp.cos(side[(i + 1) % 3]) * sp.cos(side[(i + 2) % 3]))
                      / (sp.sin(side[(i + 1) % 3]) * sp.sin(side[(i + 2) % 3])))
              for i in range(3)]
    excess = sp.Add(*angles) - sp.pi
    assert abs(sp.N(omega.subs(at) - excess, 40)) < 1e-35
    return omega


def _args(count: int) -> tuple:
    return tuple(argument(v.name) for v in VERTEX[:3 * count])


_U = [sp.Matrix(sp.symbols(f"{v}_x {v}_y {v}_z", real=True)) for v in "uvw"]  # unit vectors


def _unit_jacobian(vec: sp.Matrix) -> sp.Matrix:
    """d(v/|v|)/dv with the diagonal as the other two squares, (|v|^2 - v_i^2) =
    v_j^2 + v_k^2: no cancellation when v lies along an axis (the naive 1/|v| - v_i^2/|v|^3
    loses every digit there)."""
    sq = [c**2 for c in vec]
    norm3 = vec.dot(vec) ** sp.Rational(3, 2)
    return sp.Matrix(3, 3, lambda i, j: (sq[(i + 1) % 3] + sq[(i + 2) % 3] if i == j
                                         else -vec[i] * vec[j]) / norm3)


def _gradient(on_units: sp.Expr, count: int, outer=None, value: sp.Expr | None = None
              ) -> sp.Tuple:
    """The value and its gradient in the vertex vectors, by the chain rule through the unit
    vectors u = a/|a|, ...: d f/d a = J(a)^T (d f/d u), with d f/d u SymPy's unless
    ``outer(k)`` gives it for the k-th vertex. Checked against SymPy's direct derivative at
    40 digits. ``value``: the kernel itself (the member quantity's value), if not formed
    here from ``on_units``."""
    verts = (_A, _B, _C)[:count]
    units = _units(count)
    if value is None:
        value = on_units.xreplace(units)
    grads = []
    for k, (u, vec) in enumerate(zip(_U, verts, strict=False)):
        d_unit = outer(k) if outer else sp.Matrix([sp.diff(on_units, c) for c in u])
        grads += list(_unit_jacobian(vec).T * d_unit.xreplace(units))
    at = dict(zip([v.symbol for v in VERTEX[:3 * count]],
                  [sp.Rational(k, 11) for k in (7, 2, 3, 5, 6, 1, 2, 3, 9)][:3 * count],
                  strict=True))
    for g, v in zip(grads, VERTEX, strict=False):
        assert abs(sp.N((g - sp.diff(value, v.symbol)).subs(at), 40)) < 1e-35
    return sp.Tuple(value, *grads)


def _units(count: int) -> dict:
    """u = a/|a|, v = b/|b|, w = c/|c| for the first ``count`` vertices."""
    out = {}
    for u, vec in zip(_U, (_A, _B, _C)[:count], strict=False):
        out.update({u[i]: vec[i] / _norm(vec) for i in range(3)})
    return out


def _arc_outer(k: int) -> sp.Matrix:
    """d psi/d u (k = 0) and d psi/d v (k = 1) of psi = 2 atan2(|u - v|, |u + v|), tangential
    parts:
    2 (u - v)/(|u - v| |u + v|). On unit vectors cos(psi/2) = |u + v|/2 exactly, and this form
    keeps its accuracy near antipodal vertices, where sqrt(1 - |u - v|^2/4) cancels. (The
    radial parts differ, and J^T removes them; the 40-digit check below compares the full
    gradients.)"""
    u, v, _ = _U
    g = 2 * (u - v) / (_norm(u - v) * _norm(u + v))
    return g if k == 0 else -g


def _on_units(kind: str) -> sp.Expr:
    """The kernel in terms of unit vectors (the chord and Van Oosterom-Strackee forms)."""
    u, v, w = _U
    if kind == "arc":
        return 2 * sp.atan2(_norm(u - v), _norm(u + v))
    return 2 * sp.atan(u.dot(v.cross(w)) / (1 + u.dot(v) + v.dot(w) + w.dot(u)))


def _not_at_origin(count: int, gradient: bool = False) -> tuple[Requires, ...]:
    """Each vertex away from the origin: its largest component above zero (any non-zero
    vector has a direction: the functions scale each vertex by a power of two before
    evaluating, so that neither 1e155 nor 1e-170 over- or underflows its squares). For a
    gradient, which scales as 1/|a| (times at most about 1e14 where the arc's or the
    triangle's own requirement is nearly met), above 1e-280: below it the gradient would
    leave the double range."""
    out = []
    bound, why = (sp.Float("1e-280"), "the gradient, of order 1/|{0}|, would leave the "
                  "double range") if gradient else (sp.Integer(0), "vertex {0} at the origin "
                                                    "has no direction")
    for name, vec in zip("abc", (_A, _B, _C)[:count], strict=False):
        out.append(Requires(sp.Max(*(sp.Abs(c) for c in vec)), bound,
                            f"max(|{name}x|, |{name}y|, |{name}z|)", why.format(name)))
    return tuple(out)


def _directions(count: int) -> tuple[tuple[str, ...], ...]:
    """The vertices' components, a vector each: only their directions count."""
    return tuple(tuple(v.name for v in VERTEX[3 * i:3 * i + 3]) for i in range(count))


def _apart() -> Requires:
    """For the arc's gradient: a and b neither coincident nor antipodal. As |u - v|^2
    |u + v|^2, each formed from its own difference or sum as the kernel forms them (the
    equal d2 (4 - d2) rounded 4 - 4 to 4e-16 at b = -a exactly, passed, and the kernel
    divided by an exact 0)."""
    u, v, _ = _U
    d2 = (u - v).dot(u - v).xreplace(_units(2))
    s2 = (u + v).dot(u + v).xreplace(_units(2))
    # above 1e-28: |u - v| (or |u + v|) at least 5e-15, fifty times the rounding of the unit
    # vectors, which the check and the kernel round differently (b = 3 a passed at 1e-200
    # with |u - v| = 1e-17 and the kernel's difference was 0)
    return Requires(d2 * s2, sp.Float("1e-28"),
                    "|a/|a| - b/|b||**2*|a/|a| + b/|b||**2",
                    "coincident or antipodal directions, to rounding: the gradient has no "
                    "limit")


def _forward() -> Requires:
    """The triangle's denominator positive, where the arctangent form holds (|Omega| < pi),
    by more than its rounding: the check and the kernel sum the cosines in different orders,
    so a denominator that is zero in exact arithmetic (b antipodal to c, a in their plane)
    can pass a check at 1e-100 as 2e-16 and still divide by an exact 0 in the kernel."""
    u, v, w = _U
    den = (1 + u.dot(v) + v.dot(w) + w.dot(u)).xreplace(_units(3))
    return Requires(den, sp.Float("1e-12"), "1 + cos(ab) + cos(bc) + cos(ca)",
                    "the arctangent form of the solid angle holds where it is positive, "
                    "|Omega| < pi")


_DIRECTIONS = "Only the directions of the vertex vectors count."


@quantity("arc_angle", notation=(r"\psi", "vmarc"),
          topic="sphere", args=_args(2), requires=_not_at_origin(2),
          directions=_directions(2),
          description="Central angle between the vertices a and b at the sphere's centre",
          units="angle",
          defined_as="psi: the great-circle edge ab has length L psi on the sphere of radius L",
          paper_ref="section V (cells on the sphere); the vertex model of Fig. 2 D",
          notes=_DIRECTIONS + " The half-angle form 2 atan2(d_ab, s_ab), d_ab = |a/|a| - b/|b||"
          " and s_ab = |a/|a| + b/|b||: full relative accuracy for short edges and for nearly "
          "antipodal ones.")
def arc_angle():
    # displayed in terms of the unit vectors' difference and sum (written out, the two norms
    # of normalised vectors overfill a manuscript's line)
    chord, sum_ = (sp.Symbol(rf"{name}_{{ab}}", nonnegative=True) for name in ("d", "s"))
    return Form(arc_angle_expr(), 2 * sp.atan2(chord, sum_))


@quantity("arc_angle_with_gradient", topic="sphere", args=_args(2), bundle=True,
          compiled=True,
          depends=("arc_angle",), requires=(*_not_at_origin(2, gradient=True), _apart()),
          directions=_directions(2),
          description="Central angle between a and b and its gradient, in one call",
          defined_as="psi (in radians) and its gradient (d psi/d a_x, ..., d psi/d b_z), as a "
                     "tuple of 7",
          paper_ref="section V (cells on the sphere); the vertex model of Fig. 2 D",
          notes=_DIRECTIONS + " The gradient is orthogonal to a and to b; it is formed by "
          "the chain rule through the unit vectors, d psi/d a = J(a)^T d psi/d u, with "
          "J = (|a|^2 I - a a^T)/|a|^3 written without cancellation.")
def arc_angle_with_gradient(need):
    return _gradient(_on_units("arc"), 2, _arc_outer, need("arc_angle").expr)


@quantity("triangle_solid_angle", notation=(r"\Omega", "vmsolid"),
          topic="sphere", args=_args(3),
          requires=(*_not_at_origin(3), _forward()), directions=_directions(3),
          description="Solid angle of the geodesic triangle abc",
          defined_as="Omega, positive when abc turns counter-clockwise seen from outside: its "
                     "area on the sphere of radius L is L^2 Omega",
          paper_ref="section V (cells on the sphere); the vertex model of Fig. 2 D",
          notes=_DIRECTIONS + " Van Oosterom and Strackee's arctangent on the unit vectors, "
          "valid where 1 + cos(ab) + cos(bc) + cos(ca) > 0 (required above 1e-12: |Omega| < pi), "
          "cos(ab) the cosine of the angle between a and b (pairwise angles below 2 pi/3 "
          "suffice): checked.")
def triangle_solid_angle():
    return triangle_solid_angle_expr()


@quantity("triangle_solid_angle_with_gradient", topic="sphere", args=_args(3), bundle=True,
          compiled=True,
          depends=("triangle_solid_angle",), directions=_directions(3),
          requires=(*_not_at_origin(3, gradient=True), _forward()),
          description="Solid angle of the triangle abc and its gradient, in one call",
          defined_as="Omega and (d Omega/d a_x, ..., d Omega/d c_z), as a tuple of 10",
          paper_ref="section V (cells on the sphere); the vertex model of Fig. 2 D",
          notes=_DIRECTIONS + " As triangle_solid_angle; the gradient by the chain rule "
          "through the unit vectors (see arc_angle_with_gradient), orthogonal to each "
          "vertex's own vector.")
def triangle_solid_angle_with_gradient(need):
    return _gradient(_on_units("triangle"), 3, value=need("triangle_solid_angle").expr)
