"""Vertex-model energy of one cell and its ground state (paper: section II, appendix C).

Definition (appendix C, rescaled by kappa_A A0^2):

    E = 1/2 (A/A0 - 1)^2 + r/2 (P/sqrt(A0) - s0)^2,   r = kappa_P/(kappa_A A0), s0 = P0/sqrt(A0),

with A and P the area and perimeter of the deformed regular polygon. In the units of
:mod:`derive.geometry` (undeformed area ell**2) this is E = 1/2 (a - 1)^2 + r/2 (p - s0)^2.

The ground state is the regular polygon (eps = theta = 0) whose size minimises E:
dE/d ell = 0 is a depressed cubic, derived below, whose unique positive root is the physical
size in the incompatible regime s0 < s0*(n). In the compatible regime s0 >= s0*(n) a shear of the
unit-area polygon reaches p = s0 (p grows without bound in |theta| from s0* at theta = 0), so
E = 0 at ell = 1, the global minimum.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ..core import symbols
from ..core.forms import PositiveCubicRoot
from ..core.ir import argument
from ..core.registry import Form, Sides, quantity
from ..core.symbols import ell, eps, n, r, s0, theta
from ..paper.citations import eq
from . import geometry

SSTAR = sp.Symbol("sstar", positive=True)  # s0*(n) while the cubic is manipulated


def energy_from(area: sp.Expr, perimeter: sp.Expr) -> sp.Expr:
    return sp.Rational(1, 2) * (area - 1) ** 2 + r / 2 * (perimeter - s0) ** 2


def _quantity_call(name: str, *args: sp.Expr) -> sp.Expr:
    """An undefined function naming another quantity, for compact displays."""
    return sp.Function(name)(*args)


@cache
def energy_expr(sides: int | None = None, orientation: sp.Expr | None = None) -> sp.Expr:
    area = geometry.area_expr()
    return energy_from(area, geometry.perimeter_expr(sides, orientation))


def _regular_perimeter() -> sp.Expr:
    """p at eps = theta = 0 for symbolic n, with the edge sum carried out."""
    p = geometry.perimeter_expr(None, None).subs({theta: 0, eps: 0})
    p = p.replace(lambda e: isinstance(e, sp.Sum),
                  lambda e: sp.Sum(sp.trigsimp(e.function), *e.limits).doit())
    p = sp.simplify(p)
    assert sp.simplify(p - ell * geometry.isoperimetric_quotient_expr()) == 0, p
    return p


@cache
def ground_state_cubic() -> dict[str, sp.Expr]:
    """dE/d ell = 0 at eps = theta = 0, as the monic depressed cubic ell^3 + p ell + q.

    Returns the derivative itself and the coefficients, with s0*(n) kept as the symbol SSTAR,
    and c = 1 + p + q (the cubic at ell = 1) in factored, cancellation-free form.
    """
    e0 = energy_from(geometry.area_expr().subs(eps, 0),
                     _regular_perimeter().subs(geometry.isoperimetric_quotient_expr(), SSTAR))
    assert SSTAR in e0.free_symbols
    d_e = sp.expand(sp.diff(e0, ell))
    poly = sp.Poly(d_e, ell)
    lead = poly.coeff_monomial(ell**3)
    assert poly.degree() == 3 and poly.coeff_monomial(ell**2) == 0, poly
    p = sp.factor(poly.coeff_monomial(ell) / lead)
    q = sp.factor(poly.coeff_monomial(1) / lead)
    c = sp.factor(1 + p + q)  # r*sstar*(sstar - s0)/2: no cancellation near s0 = sstar
    assert sp.expand(c.subs(s0, SSTAR)) == 0
    return {"dE_dell": d_e, "p": p, "q": q, "c": c, "lead": lead}


@cache
def ground_state_expr(sides: int | None, quotient: sp.Expr, deficit: bool = False) -> sp.Expr:
    """ell(s0, r) (or 1 - ell with ``deficit``), for explicit ``sides`` or symbolic n, with
    ``quotient`` the value of isoperimetric_quotient (s0*(n))."""
    cubic = ground_state_cubic()
    sstar = quotient
    if sides is not None:
        sstar = sp.nsimplify(sp.simplify(sstar.subs(n, sides)))
    coeffs = [cubic[k].subs(SSTAR, sstar) for k in ("p", "q", "c")]
    if deficit:
        root = PositiveCubicRoot(*coeffs, sp.Integer(1))
        return sp.Piecewise((sp.Integer(0), s0 >= sstar), (root, True))
    return sp.Piecewise((sp.Integer(1), s0 >= sstar), (PositiveCubicRoot(*coeffs), True))


def ground_state_args() -> tuple:
    return (argument("s0"), argument("r"), argument("n", 6))


GROUND_STATE_VARIANTS = (Sides(geometry.EXPLICIT_SIDES, general=True),)


def _ground_state_notes() -> str:
    cubic = ground_state_cubic()
    return (
        "Incompatible regime s0 < s0*(n): the unique positive root ell_+ of the cubic "
        f"{sp.sstr(cubic['dE_dell'])} = 0 (with sstar = s0*(n)); it lies in "
        "(s0/s0*(n), 1). Compatible regime s0 >= s0*(n): ell = 1. The root is computed "
        "by a cancellation-free Cardano/trigonometric start and Newton polish; near "
        "s0*(n) the deficit 1 - ell comes from the factored value of the cubic at ell = 1, "
        "so it keeps full relative accuracy. The size is well conditioned except for small "
        "ell with r s0*^2 close to 2, where its sensitivity to r is about 1/(3 ell^2)."
    )


@quantity("energy", notation=("E", "vmenergy"),
          topic="energy",
          args=(argument("eps"), argument("theta"), argument("s0"), argument("r"),
                argument("ell"), argument("n", 6),
                argument("phi", geometry.MAIN_TEXT_PHI, "main-text orientation")),
          variants=geometry.PERIMETER_VARIANTS, compiled=True,
          description="Vertex-model energy of the deformed cell", units="energy",
          defined_as="E(eps, theta; s0, r, ell) = (a - 1)^2/2 + r (p - s0)^2/2",
          paper_ref=f"{eq('energy_rescaled', 'energy')}, the energy; appendix C, last energy "
          "(normalisation: see ERRATA.md)",
          depends=("area", "perimeter"), notes=geometry.ORIENTATION_NOTE)
def energy(n, phi, need):
    area = need("area").expr
    expr = energy_from(area, need("perimeter", n=n, phi=phi).expr)
    if n is not None:
        return expr
    display = energy_from(_quantity_call("area", eps, ell),
                          _quantity_call("perimeter", eps, theta, ell))
    return Form(expr, display)


@quantity("ground_state_size", notation=(r"\ell", "vmsize"),
          topic="energy", args=ground_state_args(),
          variants=GROUND_STATE_VARIANTS,
          description="Linear size of the regular n-gon's ground state", units="length",
          defined_as="ell(s0, r; n): the ground state has area ell^2",
          paper_ref="appendix C, dE/d ell = 0 (cubic); section II",
          depends=("isoperimetric_quotient",), notes=_ground_state_notes)
def ground_state_size(n, need):
    cubic = ground_state_cubic()
    sstar_call = _quantity_call("isoperimetric_quotient", symbols.n)
    display = sp.Piecewise(
        (sp.Integer(1), s0 >= sstar_call),
        (PositiveCubicRoot(*(cubic[k].subs(SSTAR, sstar_call) for k in ("p", "q", "c"))),
         True))
    return Form(ground_state_expr(n, need("isoperimetric_quotient").expr), display)


@quantity("ground_state_deficit", notation=(r"1 - \ell", ""),
          topic="energy", args=ground_state_args(),
          variants=GROUND_STATE_VARIANTS,
          description="Deficit of the ground-state size from 1, to full relative accuracy",
          defined_as="1 - ell(s0, r; n), in units of sqrt(A0)",
          paper_ref="appendix C (the same root as ground_state_size)",
          depends=("isoperimetric_quotient",),
          notes=(
              "1 - ell vanishes as s0 -> s0*(n) from below (linearly, about "
              "r s0* (s0* - s0)/(r s0*^2 + 4)); forming 1 - ground_state_size would lose "
              "every digit there. This function keeps full relative accuracy for s0 within "
              "1e-12 of s0*(n) for the closed-form n, whose s0* is carried as a two-term "
              "constant; for other n, s0*(n) is computed at run time and its rounding limits "
              "the relative accuracy to about 1e-16 s0*/(s0* - s0). Zero in the compatible "
              "regime."
          ))
def ground_state_deficit(n, need):
    return ground_state_expr(n, need("isoperimetric_quotient").expr, deficit=True)


@quantity("ground_state_condition", topic="energy",
          args=(argument("s0"), argument("r"), argument("ell"), argument("n")),
          description="Stationarity of the regular polygon's energy in its size",
          defined_as="dE/d ell = 0",
          paper_ref="appendix C, the cubic dE/d ell = 0", python=False,
          lhs=sp.Derivative(sp.Symbol("E"), ell))
def ground_state_condition():
    cubic = ground_state_cubic()
    sstar_call = _quantity_call("isoperimetric_quotient", n)
    return sp.Eq(cubic["dE_dell"].subs(SSTAR, sstar_call), 0)
