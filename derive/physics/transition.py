"""The rigidity transition of the flat cell: critical strain and critical shape index
(paper: sections III and IV), and the evaluation of forms at the ground state.

Everything here is evaluated at the ground-state size ell(s0, r; n) of
:mod:`derive.physics.energy`, as in the paper. Derived facts the forms rest on:

* min over theta of p is p(theta = 0) = s0*(n) ell (1 + eps), for every n >= 3 and every
  orientation: p is convex in t = tan theta and dp/dt(0) = sum_alpha sin psi cos psi = 0.
  Hence the tilt takes up all perimeter tension where eps < eps* and none where eps > eps*.
* eps* = s0/(s0* ell) - 1 (alpha = 0); in the incompatible regime it is rewritten, by
  eliminating r with the ground-state cubic, as -2 (2 - u) d / (s0* D), u = 1 - ell,
  d = s0* - s0, D = r s0*^2 + 4 - 6u + 2u^2 > 0: no difference of nearly equal terms.
* the perimeter tension p0 - s0 = s0* ell (eps - eps*), which carries the cancellation near
  the transition into the single, exact subtraction eps - eps*.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ..core import symbols
from ..core.forms import PositiveCubicRoot
from ..core.ir import argument
from ..core.registry import Form, Sides, quantity
from ..core.symbols import STRETCH, U, ell, eps, n, r, s0
from ..paper.citations import eq
from . import geometry, tilt_series
from .energy import SSTAR, ground_state_cubic

#: n with closed forms for the flat elastic quantities: the paper's, plus every n for which a
#: Landau coefficient through theta^6 depends on the orientation (see
#: tilt_series.exceptional_sides).
LANDAU_SIDES = tuple(sorted(set(geometry.EXPLICIT_SIDES) | set(tilt_series.EXCEPTIONAL)))

TENSION = sp.Symbol("Delta", real=True)  # p(theta = 0) - s0 while coefficients are formed
_D = sp.Symbol("d", positive=True)  # s0* - s0 while eps* is rewritten
EPS_STAR = sp.Symbol("eps_star", real=True)  # eps* while a form is built


def on_rigid_branch(at: sp.Expr = eps, star: sp.Expr = EPS_STAR) -> sp.Expr:
    """The condition of the rigid branch, ``at >= star``: the one convention for the value at
    eps* exactly, which every quantity with two branches follows.

    At eps = eps* the perimeter tension s0* ell (eps - eps*) is zero and the minimising tilt
    is 0: the state is the untilted cell, the endpoint of the rigid branch (theta* = 0 for
    every eps >= eps*; theta* > 0 for every eps < eps*). Quantities continuous at eps* (the
    minimised energy, the tilt, the stress) take the same value on both branches there; those
    that jump (the bulk modulus K, by r s0*^2/2, and the moduli with the tilt relaxed) take
    the rigid branch's, the response of that untilted state to a dilation. ``star`` is eps*
    (the symbol while a form is built, or a display's call)."""
    return at >= star


def sstar(sides: int | None) -> sp.Expr:
    """s0*(n): symbolic n, or the explicit number."""
    expr = geometry.isoperimetric_quotient_expr()
    return expr if sides is None else sp.nsimplify(sp.simplify(expr.subs(n, sides)))


def call(name: str, *args) -> sp.Expr:
    """An undefined function naming another quantity, for compact displays."""
    return sp.Function(name)(*args)


@cache
def critical_strain_incompatible() -> sp.Expr:
    """eps* in the incompatible regime, in terms of u = 1 - ell and d = s0* - s0 (SSTAR)."""
    cubic = ground_state_cubic()
    naive = ((s0 - SSTAR * ell) / (SSTAR * ell)).subs({ell: 1 - U, s0: SSTAR - _D})
    big_d = r * SSTAR**2 + 4 - 6 * U + 2 * U**2
    # the cubic, multiplied out: u D(u) = r s0* d; use it to remove r, then to restore d
    step = sp.factor(naive.subs(_D, U * big_d / (r * SSTAR)))
    stable = sp.factor(step * (r * SSTAR * _D) / (U * big_d))
    # check: the two forms agree on the cubic (polynomial remainder in u vanishes)
    h = sp.expand(sp.Poly(cubic["dE_dell"], ell).monic().as_expr().subs(
        {ell: 1 - U, s0: SSTAR - _D}))
    num = sp.numer(sp.together(naive - stable))
    assert sp.rem(sp.Poly(sp.expand(num), U), sp.Poly(h, U)).is_zero
    return stable


@cache
def critical_strain_expr(sides: int | None, deficit: sp.Expr) -> sp.Expr:
    """eps* from ``deficit``, the value of ground_state_deficit: its root u = 1 - ell in the
    incompatible regime."""
    star = sstar(sides)
    u = _incompatible_piece(deficit, star)
    stable = critical_strain_incompatible().subs({SSTAR: star, U: u, _D: star - s0})
    return sp.Piecewise(((s0 - star) / star, s0 >= star), (stable, True))


def _incompatible_piece(deficit: sp.Expr, star: sp.Expr) -> sp.Expr:
    """The root of ground_state_deficit's value (0 for s0 >= s0*, the root below)."""
    (zero, compatible), (root, rest) = deficit.args
    if zero != 0 or compatible != (s0 >= star) or rest is not sp.true \
            or not isinstance(root, PositiveCubicRoot):
        raise ArithmeticError(f"ground_state_deficit is not 0 for s0 >= s0*, else a root: "
                              f"{deficit}")
    return root


def at_ground_state(pre: sp.Expr, sides: int | None, need=None) -> sp.Expr:
    """The emitted form: eps* and ell replaced by the values of critical_strain and
    ground_state_size (read through ``need`` where the form has them), lambda = 1 + eps."""
    out = pre
    if out.has(EPS_STAR):
        out = out.subs(EPS_STAR, _read(need, "critical_strain", sides))
    out = out.subs(STRETCH, 1 + eps)
    return out.subs(ell, _read(need, "ground_state_size", sides)) if out.has(ell) else out


def _read(need, name: str, sides: int | None) -> sp.Expr:
    if need is None:
        raise TypeError(f"the form has the value of {name!r}: its builder must read it "
                        "through need (and declare it in depends)")
    return need(name, n=sides).expr


def shown_at_ground_state(pre: sp.Expr, sides: int | None) -> sp.Expr:
    """The displayed form: ell as a symbol, eps* as a call, lambda = 1 + eps."""
    return pre.subs(EPS_STAR, call("critical_strain", s0, r)).subs(STRETCH, 1 + eps)


def tension_form(expr: sp.Expr, sides: int | None) -> sp.Expr:
    """Tension Delta = p0 - s0 written as s0* ell (eps - eps*): cancellation-free near eps*."""
    return expr.subs(TENSION, sstar(sides) * ell * (eps - EPS_STAR))


def at_ground_state_tension(expr: sp.Expr, sides: int | None, need=None) -> sp.Expr:
    return at_ground_state(tension_form(expr, sides), sides, need)


def display_form(expr: sp.Expr, sides: int | None) -> sp.Expr:
    return expr.subs(TENSION, sstar(sides) * ell * STRETCH - s0).subs(STRETCH, 1 + eps)


def ground_state_form(pre: sp.Expr, sides: int | None, need=None) -> Form:
    """A form built with eps* and ell as symbols: emitted at the ground state (their values
    read through ``need``), shown with ell and eps* as they stand."""
    return Form(at_ground_state(pre, sides, need), shown_at_ground_state(pre, sides))


def flat_args() -> tuple:
    return (argument("eps"), argument("s0"), argument("r"), argument("n", 6))


#: The flat elastic quantities' variants: the general form and one per explicit n.
FLAT_VARIANTS = (Sides(LANDAU_SIDES, general=True),)


@quantity("critical_strain", notation=(r"\epsilon_{*}", "vmcritstrain"),
          topic="elasticity",
          args=(argument("s0"), argument("r"), argument("n", 6)), variants=FLAT_VARIANTS,
          description="Critical strain at which the Landau coefficient alpha changes sign",
          defined_as="eps*(s0, r; n), the root of alpha",
          paper_ref=f"{eq('critical_strain')}, eq:criticalstrain (for the hexagon; general n here)",
          depends=("ground_state_deficit",),
          notes=("eps* = s0/(s0*(n) ell) - 1 with ell the ground-state size: positive "
                 "(dilation) in the compatible regime, where it is s0/s0* - 1 and independent "
                 "of r; negative (compression) in the incompatible regime, where it depends on "
                 "r through ell and tends to 0 as r grows. Evaluated without cancellation: see "
                 "derive/physics/transition.py. The same for every orientation phi. For n "
                 "without a closed form, s0*(n) is computed at run time and its rounding adds "
                 "an absolute error of about one ulp of 1 + eps*."))
def critical_strain(n, need):
    shown = sstar(n) if n is not None else call("isoperimetric_quotient", symbols.n)
    return Form(critical_strain_expr(n, need("ground_state_deficit", n=n).expr),
                s0 / (shown * ell) - 1)


@quantity("critical_shape_index", notation=(r"s_0^{\mathrm{critical}}", "vmcritshape"),
          topic="elasticity",
          args=(argument("eps"), argument("ell", 1, positional=True), argument("n", 6)),
          description="Effective critical shape index of the strained cell",
          defined_as="s0crit = s0*(n) ell (1 + eps), where alpha = 0",
          paper_ref=f"{eq('critical_shape_index')}, eq:curvedcriticalshape",
          depends=("isoperimetric_quotient",),
          notes="The target shape index at which alpha vanishes for a cell of size ell under "
          "strain eps; the paper sets ell = 1 (the default) for curved tissues.")
def critical_shape_index(need):
    return need("isoperimetric_quotient").expr * ell * (1 + eps)
