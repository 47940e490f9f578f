"""The tilt that minimises the energy, and the energy it leaves (paper: section II, the
minimised energy and its stationarity condition).

dE/dtheta = r (p - s0) dp/dtheta vanishes at theta = 0 (the minimum of p, for every n and
phi) and where p = s0. The minimised energy is therefore exact in closed form,
E_min = 1/2 (a - 1)^2 + r/2 max(s0* ell (1 + eps) - s0, 0)^2 at the ground-state size, and
the minimising tilt is the root of p(eps, theta) = s0, found by Newton's method on a sum of
non-negative edge excesses.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ..core.decide import vanishes
from ..core.forms import ConvexRoot
from ..core.registry import Form, Orientation, Sides, quantity
from ..core.symbols import ell, eps, phi, r, s0
from ..paper.citations import eq
from . import geometry
from .energy import energy_from
from .landau import landau_args
from .transition import (
    EPS_STAR,
    FLAT_VARIANTS,
    LANDAU_SIDES,
    call,
    flat_args,
    ground_state_form,
    on_rigid_branch,
    sstar,
)

_T = sp.Symbol("t", real=True)


@cache
def _excess_identity_holds() -> bool:
    psi = sp.Symbol("psi", real=True)
    s, c = sp.sin(psi), sp.cos(psi)
    g2 = (c + _T * s) ** 2 + s**2
    return vanishes(sp.trigsimp(sp.expand(g2 - (1 + _T * s * c) ** 2 - _T**2 * s**4)))


def edge_excess(psi: sp.Expr, t: sp.Expr = _T) -> sp.Expr:
    """g - 1 - t sin psi cos psi for one unit edge, g = |F_theta nu|: non-negative, O(t^2).

    (g - 1 - tsc)(1 + tsc + g) = g^2 - (1 + tsc)^2 = t^2 s^4, so it equals t^2 s^4/(1+tsc+g)
    where 1 + tsc >= 0 and g - (1 + tsc) elsewhere; neither form subtracts nearly equal
    numbers. Summed over the edges the t sin psi cos psi terms add up to zero.
    """
    assert _excess_identity_holds()
    s, c = sp.sin(psi), sp.cos(psi)
    g = sp.sqrt((c + t * s) ** 2 + s**2)
    if s.is_number and s == 0:
        return sp.Integer(0)
    small = t**2 * s**4 / (1 + t * s * c + g)
    return sp.Piecewise((small, 1 + t * s * c >= 0), (g - 1 - t * s * c, True))


@cache
def minimising_tilt_expr(sides: int, orientation: sp.Expr | None,
                         critical_strain: sp.Expr) -> sp.Expr:
    """The root of p = s0 in the tilt, with ``critical_strain`` the value of eps* for n."""
    orient = phi if orientation is None else orientation
    psis = [sp.simplify(geometry.edge_angle(a, sides, orient)) for a in range(sides)]
    assert vanishes(sp.expand(sp.expand_trig(sum(sp.sin(2 * p) for p in psis))))
    excess = sp.Add(*[edge_excess(p) for p in psis])
    # p(theta) = s0 <=> sum_alpha (g_alpha - 1) = n (eps* - eps)/(1 + eps)
    # (written so that SymPy does not distribute n over eps* - eps: that difference must be
    # formed first, exactly, or the target loses its relative accuracy near eps*)
    target = (critical_strain - eps) * (sides / (1 + eps))
    curvature = sp.Add(*[sp.sin(p) ** 4 for p in psis]) / 2
    t_root = ConvexRoot(sp.Lambda(_T, excess), target,
                        sp.sqrt(sp.Max(target, 0) / curvature))
    return sp.atan(t_root)


@quantity("minimising_tilt", notation=(r"\theta_{\min}", "vmtiltmin"),
          topic="elasticity", args=landau_args(),
          variants=(Sides(LANDAU_SIDES), Orientation()),
          description="Exact tilt minimising the energy", units="angle",
          defined_as="The root of p(eps, theta) = s0",
          paper_ref=f"{eq('stationarity')}, eq:analyticalminimization",
          depends=("critical_strain",),
          notes="dE/dtheta = r (p - s0) dp/dtheta vanishes at theta = 0 (the minimum of p, for "
          "every n and phi) and where p = s0. For eps < eps* the minimiser is the positive root "
          "of p(theta) = s0 (-theta is the mirror image), found by Newton's method on the sum "
          "of the edges' excess lengths, a sum of non-negative terms; for eps >= eps* it is 0. "
          "Emitted for explicit n only.")
def minimising_tilt(n, phi, need):
    shown = sp.Piecewise((0, on_rigid_branch(eps, call("critical_strain", s0, r))),
                         (sp.Symbol(r"\theta_{p = s_0}"), True))
    return Form(minimising_tilt_expr(n, phi, need("critical_strain", n=n).expr), shown)


@cache
def minimised_energy_expr(sides: int | None) -> sp.Expr:
    star = sstar(sides)
    floppy = sp.Rational(1, 2) * ((ell * (1 + eps)) ** 2 - 1) ** 2
    eps_star = EPS_STAR
    rigid = floppy + r / 2 * (star * ell * (eps - eps_star)) ** 2
    # the tension form agrees with the definition
    check = energy_from(ell**2 * (1 + eps) ** 2, star * ell * (1 + eps)) - floppy \
        - r / 2 * (star * ell * (eps - (s0 / (star * ell) - 1))) ** 2
    assert sp.simplify(check) == 0
    return sp.Piecewise((rigid, on_rigid_branch(eps, eps_star)), (floppy, True))


@quantity("minimised_energy", notation=(r"E_{\min}", "vmenergymin"),
          topic="elasticity", args=flat_args(), variants=FLAT_VARIANTS,
          description="Energy minimised over the tilt", units="energy",
          defined_as="E(eps) = min_theta E(eps, theta)",
          paper_ref=f"{eq('minimised_energy')}, the minimised energy",
          depends=("ground_state_size", "critical_strain"),
          notes="Exact: 1/2 (a - 1)^2 + r/2 (s0* ell)^2 max(eps - eps*, 0)^2 at the ground-state "
          "size, for every n and orientation (the tilt removes all perimeter tension below "
          "eps* and none above).")
def minimised_energy(n, need):
    return ground_state_form(minimised_energy_expr(n), n, need)
