"""The bulk modulus of the cell minimised over its tilt (paper: section III, the bulk
modulus K and its explicit form, Fig. 2 A-C).

K(eps) = (1/2 a_cell) d^2/d eps^2 min_theta E, a_cell = ell^2 the undeformed area: minimisation
before differentiation. Below eps* the tilt takes up all perimeter tension (the floppy branch,
area term only); above it none (the rigid branch). The jump at eps* is r s0*(n)^2/2.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ..core.ir import argument
from ..core.registry import quantity
from ..core.symbols import STRETCH, ell, eps, eps_abs
from ..paper.citations import eq
from .energy import energy_from
from .transition import (
    FLAT_VARIANTS,
    flat_args,
    ground_state_form,
    on_rigid_branch,
    sstar,
)


def flat_branches(sides: int | None) -> tuple[sp.Expr, sp.Expr]:
    """E on the rigid (theta = 0) and floppy (p = s0) branches, lambda symbolic."""
    area = ell**2 * STRETCH**2
    rigid = energy_from(area, sstar(sides) * ell * STRETCH)
    floppy = sp.Rational(1, 2) * (area - 1) ** 2
    return rigid, floppy


@cache
def bulk_modulus_branches(sides: int | None) -> tuple[sp.Expr, sp.Expr]:
    """(1/2 a_cell) d^2 E/d eps^2 on each branch, a_cell = ell^2 (the undeformed area)."""
    rigid, floppy = flat_branches(sides)
    out = []
    for branch in (rigid, floppy):
        second = sp.diff(branch.subs(STRETCH, 1 + eps), eps, 2)
        out.append(sp.simplify(second / (2 * ell**2)))
    return out[0], out[1]


@cache
def bulk_modulus_expr(sides: int | None, at: sp.Expr = eps) -> sp.Expr:
    rigid, floppy = bulk_modulus_branches(sides)
    return sp.Piecewise((rigid.subs(eps, at), on_rigid_branch(at)),
                        (floppy.subs(eps, at), True))


def _bulk_notes() -> str:
    rigid, floppy = bulk_modulus_branches(None)
    return (f"Minimisation before differentiation. Rigid branch eps >= eps*: "
            f"{sp.sstr(rigid.subs(STRETCH, 1 + eps))} (the value at eps* itself: the untilted "
            f"cell); floppy branch eps < eps*: {sp.sstr(floppy.subs(STRETCH, 1 + eps))}, with "
            "ell the ground-state size. The jump at eps* is r s0*(n)^2/2.")


@quantity("bulk_modulus", notation=("K", "vmbulk"),
          topic="elasticity", args=flat_args(), variants=FLAT_VARIANTS,
          compiled=True,
          description="The paper's bulk modulus K, tilt minimised",
          units="stress per reference area",
          defined_as="K(eps) = (1/2 a_cell) d^2/d eps^2 min_theta E, a_cell = ell^2: the tilt "
                     "minimised before the strain derivative, divided by twice the reference "
                     "area (K = 2 relaxed_bulk_modulus + isotropic_stress: the Conventions "
                     "page)",
          paper_ref=f"{eq('bulk_modulus')}, eq:Bulkmodulusmeanfield (a_cell: see ERRATA.md)",
          depends=("ground_state_size", "critical_strain"), notes=_bulk_notes)
def bulk_modulus(n, need):
    return ground_state_form(bulk_modulus_expr(n), n, need)


@quantity("bulk_modulus_jump", notation=(r"\Delta K_{*}", "vmbulkjump"),
          topic="elasticity",
          args=(argument("r"), argument("n", 6)), variants=FLAT_VARIANTS,
          description="Jump of K at eps*", units="stress per reference area",
          defined_as="K(eps*+) - K(eps*-) = r s0*(n)^2/2, K the paper's bulk modulus "
                     "(bulk_modulus)",
          paper_ref="section III (the discontinuity of K)", independent_of=("s0", "ell"),
          notes="Independent of s0 and of the cell size: the perimeter stiffness r s0*(n)^2/2 "
          "switched on (dilation, compatible regime) or off (compression, incompatible regime).")
def bulk_modulus_jump(n):
    rigid, floppy = bulk_modulus_branches(n)
    return ground_state_form(sp.simplify(rigid - floppy), n)


@quantity("bulk_modulus_asymmetry", notation=(r"\Delta K", "vmbulkasym"),
          topic="elasticity",
          args=(argument("eps_abs"), argument("s0"), argument("r"), argument("n", 6)),
          variants=FLAT_VARIANTS,
          description="Dilation-compression asymmetry of K",
          units="stress per reference area",
          defined_as="Delta K = K(+|eps|) - K(-|eps|), K the paper's bulk modulus (bulk_modulus)",
          paper_ref="section III, Fig. 2 C", depends=("ground_state_size", "critical_strain"),
          notes="eps_abs is the magnitude |eps| of the strain (not a distance from eps*): the "
          "dilation +eps_abs against the compression -eps_abs. Sum of the smooth part "
          "12 ell^2 |eps| and the jump r s0*^2/2 when eps* lies between -|eps| and +|eps|.")
def bulk_modulus_asymmetry(n, need):
    # K = K_floppy + jump [eps >= eps*] with a strain-independent jump, so the smooth
    # part of K(+x) - K(-x) is formed symbolically (12 ell^2 x): no cancellation at small x
    rigid, floppy = bulk_modulus_branches(n)
    jump = sp.simplify(rigid - floppy)
    assert eps not in jump.free_symbols and STRETCH not in jump.free_symbols
    smooth = sp.factor(sp.expand(floppy.subs(eps, eps_abs) - floppy.subs(eps, -eps_abs)))
    step = sp.Piecewise((1, on_rigid_branch(eps_abs)), (0, True)) \
        - sp.Piecewise((1, on_rigid_branch(-eps_abs)), (0, True))
    return ground_state_form(smooth + jump * step, n, need)
