"""Landau theory of the self-shear transition: the energy's coefficients in the tilt, the
quartic's minimiser and its bulk modulus (paper: section IV).

The perimeter's series in theta (:mod:`derive.physics.tilt_series`) gives
E - E0 = sum_m e_m theta^m in terms of the tension Delta = p0 - s0; alpha = 2 e_2,
beta = 4 e_4, gamma = 6 e_6, and the odd e_3, e_5 that the paper's expansion omits. Everything
is evaluated at the ground-state size, with the tension written as s0* ell (eps - eps*)
(:mod:`derive.physics.transition`), so each coefficient keeps its relative accuracy at eps*.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ..core.ir import argument
from ..core.registry import Form, Orientation, Sides, quantity
from ..core.symbols import STRETCH, ell, eps, r, s0, theta
from ..paper.citations import eq
from . import geometry, tilt_series
from .bulk import bulk_modulus_branches, flat_branches
from .transition import (
    LANDAU_SIDES,
    TENSION,
    at_ground_state,
    at_ground_state_tension,
    call,
    display_form,
    on_rigid_branch,
    sstar,
    tension_form,
)


@cache
def energy_coefficients(sides: int | None, orientation: sp.Expr | None) -> dict[int, sp.Expr]:
    """e_m in E - E0 = sum_m e_m theta^m, in terms of the tension Delta = p0 - s0."""
    P = tilt_series.perimeter_series(sides, orientation)
    assert sp.simplify(P[0] - sstar(sides) * ell * STRETCH) == 0
    dp = sum(P[m] * theta**m for m in range(1, tilt_series.ORDER + 1))
    e = sp.expand(r * TENSION * dp + r / 2 * dp**2)
    return {m: sp.factor(e.coeff(theta, m)) for m in range(1, tilt_series.ORDER + 1)}


#: alpha/2 theta^2, beta/4 theta^4, gamma/6 theta^6; the odd orders as they stand
LANDAU_SCALE = {2: 2, 4: 4, 6: 6, 3: 1, 5: 1}


def landau_args() -> tuple:
    return (argument("eps"), argument("s0"), argument("r"), argument("n", 6),
            argument("phi", geometry.MAIN_TEXT_PHI, "main-text orientation"))


LANDAU_VARIANTS = (Sides(LANDAU_SIDES, general=True), Orientation())


#: what a Landau coefficient does at an n its symbolic-n form does not hold for
ORIENTATION_DEPENDENT = "depends on the orientation for this n"


def invalid_through(max_order: int):
    """The n for which the symbolic-n form is wrong through max_order (orientation
    harmonics): the general kernel must refuse them where no closed form is emitted."""

    def sides() -> tuple[int, ...]:
        found = tilt_series.exceptional_sides()
        return tuple(sorted({k for m, ks in found.items() if m <= max_order for k in ks}))

    return sides


def _orientation_report(order: int) -> str:
    """Which n make the coefficient depend on phi, and where odd orders vanish (derived)."""
    sides = tilt_series.exceptional_sides()[order]
    if order % 2:
        return (f"Odd order {order}: zero for every n except n in {sides}; for those it is "
                f"proportional to sin(k phi) harmonics (k the multiples of n up to {2 * order}),"
                " so it vanishes at phi = 0 and at the main-text orientation phi = pi/2, and "
                "not for a general orientation: there the Landau energy has an odd term.")
    if not sides:
        return f"Independent of the orientation phi for every n >= 3 at order {order}."
    return (f"Independent of the orientation phi except for n in {sides}, where harmonics "
            "cos(k phi) (k a multiple of n) enter; closed forms are emitted for those n with "
            "phi as an argument.")


def _notes(order: int):
    def notes() -> str:
        return ("Coefficient of the energy's expansion in theta itself (not tan theta), at "
                "the ground-state size ell(s0, r; n). " + _orientation_report(order)
                + " The general form (symbolic n) is used for every n without a closed form; "
                "it is exact for those n. Near eps* the tension p0 - s0 is evaluated as "
                "s0* ell (eps - eps*), so the coefficient keeps its relative accuracy.")

    return notes


def coefficient(order: int, n: int | None, phi: sp.Expr | None, need) -> Form:
    """LANDAU_SCALE[order] e_order at the ground state, with its display."""
    coeff = LANDAU_SCALE[order] * energy_coefficients(n, phi)[order]
    return Form(at_ground_state_tension(coeff, n, need), display_form(coeff, n))


def coefficient_shown(order: int, n: int | None, phi: sp.Expr | None) -> sp.Expr:
    """The display of :func:`coefficient` (ell and the tension as they stand)."""
    return display_form(LANDAU_SCALE[order] * energy_coefficients(n, phi)[order], n)


_COEFFICIENT = dict(
    topic="elasticity", args=landau_args(), variants=LANDAU_VARIANTS,
    depends=("ground_state_size", "critical_strain"))


@quantity("landau_alpha", notation=(r"\alpha", "vmalpha"),
          **_COEFFICIENT, compiled=True,
          description="Landau coefficient alpha, of the quadratic tilt term", units="energy",
          defined_as="The energy's term alpha/2 theta^2",
          paper_ref=f"{eq('landau_alpha')}, eq:landauparameter", notes=_notes(2),
          general_invalid=invalid_through(2),
          general_invalid_why=ORIENTATION_DEPENDENT)
def landau_alpha(n, phi, need):
    return coefficient(2, n, phi, need)


@quantity("landau_beta", notation=(r"\beta", "vmbeta"),
          **_COEFFICIENT, compiled=True,
          description="Landau coefficient beta, of the quartic tilt term", units="energy",
          defined_as="The energy's term beta/4 theta^4",
          paper_ref="section IV, beta (see ERRATA.md)", notes=_notes(4),
          general_invalid=invalid_through(4),
          general_invalid_why=ORIENTATION_DEPENDENT)
def landau_beta(n, phi, need):
    return coefficient(4, n, phi, need)


@quantity("landau_gamma", notation=(r"\gamma", "vmgamma"),
          **_COEFFICIENT,
          description="Landau coefficient gamma, of the sextic tilt term", units="energy",
          defined_as="The energy's term gamma/6 theta^6",
          paper_ref="section IV, the O(theta^6) remainder", notes=_notes(6),
          general_invalid=invalid_through(6),
          general_invalid_why=ORIENTATION_DEPENDENT)
def landau_gamma(n, phi, need):
    return coefficient(6, n, phi, need)


@quantity("landau_cubic_term", notation=("e_{3}", "vmethree"),
          **_COEFFICIENT,
          description="Coefficient of the energy's cubic tilt term (odd order)", units="energy",
          defined_as="The coefficient of theta^3",
          paper_ref="section IV (the paper's expansion has no odd terms)", notes=_notes(3),
          general_invalid=invalid_through(3),
          general_invalid_why=ORIENTATION_DEPENDENT)
def landau_cubic_term(n, phi, need):
    return coefficient(3, n, phi, need)


@quantity("landau_quintic_term", notation=("e_{5}", "vmefive"),
          **_COEFFICIENT,
          description="Coefficient of the energy's quintic tilt term (odd order)", units="energy",
          defined_as="The coefficient of theta^5",
          paper_ref="section IV (the paper's expansion has no odd terms)", notes=_notes(5),
          general_invalid=invalid_through(5),
          general_invalid_why=ORIENTATION_DEPENDENT)
def landau_quintic_term(n, phi, need):
    return coefficient(5, n, phi, need)


#: The Landau coefficients as they appear in compact displays (printed with their notation).
ALPHA, BETA = sp.Symbol("landau_alpha"), sp.Symbol("landau_beta")


def _without_factor(expr: sp.Expr, factor: sp.Symbol) -> sp.Expr:
    """expr/factor for a product that has ``factor`` as a factor (no other change of form)."""
    if not (expr.is_Mul and factor in expr.args):
        raise ValueError(f"{factor} is not a factor of {expr}")
    rest = sp.Mul(*[f for f in expr.args if f != factor])
    assert not rest.has(factor)
    return rest


@quantity("landau_tilt", notation=(r"\theta_{\min}^{\mathrm{L}}", "vmtiltlandau"),
          topic="elasticity", args=landau_args(), variants=LANDAU_VARIANTS,
          description="Tilt minimising the quartic Landau energy", units="angle",
          defined_as="theta = sqrt(-alpha/beta)",
          paper_ref="section IV, theta_min = +-sqrt(-alpha/beta)",
          depends=("ground_state_size", "critical_strain"), general_invalid=invalid_through(4),
          general_invalid_why=ORIENTATION_DEPENDENT,
          notes="The positive branch (-theta is equivalent). Zero for eps >= eps* (alpha >= 0). "
          "NaN where alpha < 0 but beta <= 0: the quartic truncation has no minimum there (for "
          "the hexagon beta changes sign at (1 + eps) s0* ell = (356/428) s0). Both carry r "
          "as a factor, which cancels from the tilt: at r = 0 it is the limit r -> 0+.")
def landau_tilt(n, phi, need):
    coeffs = energy_coefficients(n, phi)
    # alpha and beta carry the perimeter stiffness r as a factor (shear keeps the area): r
    # cancels from their ratio, which then holds at r = 0 too (its limit r -> 0+)
    a, b = (_without_factor(tension_form(k * coeffs[m], n), r) for k, m in ((2, 2), (4, 4)))
    pre = sp.Piecewise((0, on_rigid_branch()), (sp.sqrt(-a / b), b > 0), (sp.nan, True))
    display = sp.Piecewise((0, ALPHA >= 0), (sp.sqrt(-ALPHA / BETA), True))
    return Form(at_ground_state(pre, n, need), display)


def landau_bulk_modulus_expr(sides: int | None, orientation: sp.Expr | None, need) -> sp.Expr:
    """K from the quartic Landau energy: min_theta (E0 + alpha/2 theta^2 + beta/4 theta^4)
    = E0 - alpha^2/(4 beta) below eps*, E0 above; differentiated twice in eps."""
    coeffs = energy_coefficients(sides, orientation)
    star = sstar(sides)
    rigid, _ = flat_branches(sides)
    alpha, beta = 2 * coeffs[2], 4 * coeffs[4]
    landau_e = rigid - alpha**2 / (4 * beta)
    # as a function of lambda with the tension written out, then differentiated
    explicit = landau_e.subs(TENSION, star * ell * STRETCH - s0)
    second = sp.diff(explicit, STRETCH, 2) / (2 * ell**2)  # d/d eps = d/d lambda
    # back to the tension form (s0 = s0* ell lambda - Delta) for a stable evaluation
    second = second.subs(s0, star * ell * STRETCH - TENSION)
    k_rigid, _ = bulk_modulus_branches(sides)
    pre = sp.Piecewise((k_rigid, on_rigid_branch()), (tension_form(second, sides), True))
    return at_ground_state(pre, sides, need)


@quantity("landau_bulk_modulus", notation=(r"K^{\mathrm{L}}", "vmbulklandau"),
          topic="elasticity", args=landau_args(),
          variants=LANDAU_VARIANTS,
          description="Quartic Landau approximation to K",
          units="stress per reference area",
          defined_as="The bulk modulus of the quartic Landau energy, the approximation to "
                     "bulk_modulus",
          paper_ref="section IV, the Landau route to K",
          depends=("ground_state_size", "critical_strain"), general_invalid=invalid_through(4),
          general_invalid_why=ORIENTATION_DEPENDENT,
          notes="(1/2 a_cell) d^2/d eps^2 of E0 - alpha^2/(4 beta) below eps* and of E0 above; "
          "equal to the exact K at eps* from below and differing from it by O(eps* - eps) "
          "further away (tests/physics/test_elasticity.py measures the rate). Meaningless where "
          "beta <= 0.")
def landau_bulk_modulus(n, phi, need):
    e0 = sp.Symbol("E_0")
    display = sp.Piecewise(
        (sp.Derivative(e0, eps, 2) / (2 * ell**2),
         on_rigid_branch(eps, call("critical_strain", s0, r))),
        (sp.Derivative(e0 - ALPHA**2 / (4 * BETA), eps, 2) / (2 * ell**2), True))
    return Form(landau_bulk_modulus_expr(n, phi, need), display)
