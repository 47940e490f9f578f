"""Straight edges of flat cells: the sums a periodic vertex model of a disordered tissue adds up.

A flat cell with corners z_0, ..., z_{k-1} (counter-clockwise) has perimeter sum_i |z_{i+1} -
z_i| and area sum_i a(z_i, z_{i+1}), a(a, b) = (x_a y_b - x_b y_a)/2 the signed area of the
triangle (o, a, b) with the origin o (the shoelace formula, one term an edge). The simulation
(simulation/periodic.py) evaluates these kernels over every edge of a periodic tiling, with the
corners taken relative to a corner of their own cell (the terms then stay of the size of the
cell, whatever the box), and adds up E = sum_cells 1/2 (A - 1)^2 + r/2 (P - s0)^2, its
gradient by the chain rule dE = sum (A - 1) dA + r (P - s0) dP, and its Hessian, which needs
the second derivatives of the edge length (those of the area term are constants: it is
bilinear).

Each kernel's derivatives are SymPy's, checked at 40 digits against a direct derivative; the
length's second derivatives are written without cancellation: d^2 l/dx_a^2 = (y_b - y_a)^2/l^3,
not 1/l - (x_b - x_a)^2/l^3, which loses every digit for an edge along x.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ..core.ir import Requires, argument
from ..core.registry import quantity
from ..core.symbols import FLAT_VERTEX

_XA, _YA, _XB, _YB = (v.symbol for v in FLAT_VERTEX)
_COORDS = (_XA, _YA, _XB, _YB)
_ARGS = tuple(argument(v.name) for v in FLAT_VERTEX)
#: a point with no special alignment, for the 40-digit checks
_AT = dict(zip(_COORDS, [sp.Rational(k, 7) for k in (3, -5, 11, 2)], strict=True))

_REF = "beyond the paper: the disordered periodic vertex model (its cells' areas and perimeters)"


@cache
def flat_edge_length_expr() -> sp.Expr:
    length = sp.sqrt((_XB - _XA) ** 2 + (_YB - _YA) ** 2)
    # the distance, independently: the dot product of the edge vector with itself
    d = sp.Matrix([_XB - _XA, _YB - _YA])
    assert abs(sp.N((length - sp.sqrt(d.dot(d))).subs(_AT), 40)) < 1e-35
    return length


@cache
def flat_edge_area_expr() -> sp.Expr:
    area = sp.Matrix([[_XA, _XB], [_YA, _YB]]).det() / 2
    # the triangle (o, a, b) by Heron's formula, independently (positive orientation at _AT)
    sides = [sp.sqrt(_XA**2 + _YA**2), sp.sqrt(_XB**2 + _YB**2), flat_edge_length_expr()]
    half = sum(sides) / 2
    heron = sp.sqrt(half * (half - sides[0]) * (half - sides[1]) * (half - sides[2]))
    assert abs(sp.N((area - heron).subs(_AT), 40)) < 1e-35
    return area


def _gradient(value: sp.Expr) -> sp.Tuple:
    return sp.Tuple(value, *(sp.diff(value, c) for c in _COORDS))


def _upper_pairs() -> list[tuple[int, int]]:
    return [(i, j) for i in range(4) for j in range(i, 4)]


@cache
def flat_edge_length_hessian_expr() -> sp.Tuple:
    """The ten second derivatives (upper triangle, rows xa, ya, xb, yb), each a factored
    rational function of the edge vector over l^3: the cancellation of 1/l - dx^2/l^3 is
    removed by factoring the numerator over the common denominator."""
    length = flat_edge_length_expr()
    out = []
    for i, j in _upper_pairs():
        direct = sp.diff(length, _COORDS[i], _COORDS[j])
        num, _ = sp.fraction(sp.together(direct))
        num = sp.factor(sp.expand(num))
        form = num / length ** 3 if num != 0 else sp.Integer(0)
        assert abs(sp.N((form - direct).subs(_AT), 40)) < 1e-35
        # the numerator is a product of edge-vector components: no difference of near-equals
        assert num.is_Mul or num.is_Pow, num
        out.append(form)
    return sp.Tuple(*out)


def _not_degenerate() -> Requires:
    return Requires((_XB - _XA) ** 2 + (_YB - _YA) ** 2, sp.Float("1e-200"),
                    "(xb - xa)**2 + (yb - ya)**2",
                    "an edge of zero length has no direction: the gradient has no limit")


@quantity("flat_edge_length", notation=("l_{ab}", "vmflatlength"),
          topic="tissue", args=_ARGS,
          description="Length of the straight edge from a to b",
          paper_ref=_REF,
          notes="A cell's perimeter is the sum of its edges' lengths.")
def flat_edge_length():
    return flat_edge_length_expr()


@quantity("flat_edge_length_with_gradient", topic="tissue", args=_ARGS, bundle=True,
          compiled=True, depends=("flat_edge_length",), requires=(_not_degenerate(),),
          description="Length of the edge ab and its gradient, in one call",
          defined_as="l and (dl/dxa, dl/dya, dl/dxb, dl/dyb), as a tuple of 5",
          paper_ref=_REF,
          notes="The gradient is the unit vector along the edge, (a - b)/l at a and (b - a)/l "
          "at b.")
def flat_edge_length_with_gradient(need):
    return _gradient(need("flat_edge_length").expr)


@quantity("flat_edge_length_with_hessian", topic="tissue", args=_ARGS, bundle=True,
          compiled=True, depends=("flat_edge_length",), requires=(_not_degenerate(),),
          description="Length of the edge ab, its gradient and Hessian, in one call",
          defined_as="l, its gradient (as flat_edge_length_with_gradient) and its second "
                     "derivatives in (xa, ya, xb, yb), upper triangle row by row (xa xa, xa ya,"
                     " xa xb, xa yb, ya ya, ya xb, ya yb, xb xb, xb yb, yb yb), as a tuple of "
                     "15",
          paper_ref=_REF,
          notes="Each second derivative is a product of edge-vector components over l^3 (the "
          "projector orthogonal to the edge, over l), with no cancellation for an edge along "
          "an axis.")
def flat_edge_length_with_hessian(need):
    return sp.Tuple(*_gradient(need("flat_edge_length").expr), *flat_edge_length_hessian_expr())


@quantity("flat_edge_area", notation=("a_{ab}", "vmflatarea"),
          topic="tissue", args=_ARGS,
          description="Signed area of the triangle (origin, a, b), the shoelace term of edge ab",
          defined_as="Positive when the triangle turns counter-clockwise",
          paper_ref=_REF,
          notes="A cell's area is the sum of its edges' terms (corners counter-clockwise), "
          "whatever the origin; taken from a corner of the cell, the terms stay of the size of "
          "the cell.")
def flat_edge_area():
    return flat_edge_area_expr()


@quantity("flat_edge_area_with_gradient", topic="tissue", args=_ARGS, bundle=True,
          compiled=True, depends=("flat_edge_area",),
          description="The shoelace term of edge ab and its gradient, in one call",
          defined_as="The term and (d/dxa, d/dya, d/dxb, d/dyb), as a tuple of 5",
          paper_ref=_REF,
          notes="Bilinear: its gradient is linear in the coordinates and its Hessian constant "
          "(the gradient at the unit vectors).")
def flat_edge_area_with_gradient(need):
    return _gradient(need("flat_edge_area").expr)
