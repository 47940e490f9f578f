"""At eps = eps* exactly every quantity with two branches takes the rigid one (eps >= eps*):
one helper, transition.on_rigid_branch, owns the convention, and each emitted form follows it
(docs/conventions.md, "At eps* exactly")."""

from __future__ import annotations

import pytest
import sympy as sp

from derive.core import registry
from derive.core.symbols import eps, eps_abs, r, s0
from derive.physics import transition
from derive.pipeline import cache

#: the quantities with a branch at eps*: the discontinuous ones (K, its Landau form, the
#: moduli) and continuous ones (the minimised energy, the Landau tilt)
BRANCHED = {"bulk_modulus", "bulk_modulus_asymmetry", "minimised_energy", "landau_tilt",
            "landau_bulk_modulus", "isotropic_stress", "tensor_bulk_modulus",
            "relaxed_bulk_modulus", "shear_modulus", "relaxed_shear_modulus",
            "stiffest_shear_modulus", "nonaffine_bulk_modulus", "nonaffine_shear_modulus"}


@pytest.fixture(scope="module")
def builder():
    return registry.Builder(cache.Store(cache.DEFAULT_DIR))


def _pieces(star: sp.Expr) -> list[sp.Expr]:
    """eps* as the forms hold it: SymPy folds a piecewise eps* into the conditions that
    compare with it, so each of its pieces is compared separately."""
    return [p.expr for p in star.args] if isinstance(star, sp.Piecewise) else [star]


def _branch_conditions(expr: sp.Expr, star: sp.Expr) -> list[tuple[sp.Rel, sp.Expr]]:
    """The relations of ``expr`` that compare the strain (eps, or +-eps_abs) with eps*."""
    out = []
    pieces = _pieces(star)
    for node in sp.preorder_traversal(expr):
        if isinstance(node, sp.Rel) and node.has(eps, eps_abs):
            for piece in pieces:
                if {piece, -piece} & {node.lhs, node.rhs}:
                    out.append((node, piece))
    return out


def _takes_the_rigid_side(rel: sp.Rel, star: sp.Expr) -> bool:
    """x >= eps* (or eps* <= x, -x <= -eps*), with x the strain: equality on the rigid side."""
    for x in (eps, eps_abs, -eps_abs):
        if rel in (sp.Ge(x, star, evaluate=False), sp.Le(-x, -star, evaluate=False),
                   sp.Le(star, x, evaluate=False), sp.Ge(-star, -x, evaluate=False)):
            return True
    return False


def test_the_helper_puts_eps_star_itself_on_the_rigid_branch():
    at = transition.on_rigid_branch()
    assert at == sp.Ge(eps, transition.EPS_STAR)
    assert at.subs(eps, transition.EPS_STAR) is sp.true
    assert transition.on_rigid_branch(eps_abs).subs(eps_abs, transition.EPS_STAR) is sp.true


def test_every_quantity_evaluated_at_eps_star_takes_the_rigid_branch(builder):
    branched = set()
    for decl, kwargs, _ in registry.variant_specs(None, registry.Selection()):
        if "n" not in kwargs or "critical_strain" not in decl.depends:
            continue
        star = builder.variant("critical_strain", {"n": kwargs["n"]}).expr
        expr = builder.variant(decl.name, kwargs).expr
        found = _branch_conditions(expr, star)
        for rel, piece in found:
            assert _takes_the_rigid_side(rel, piece), (decl.name, kwargs, str(rel)[:80])
        if found:
            branched.add(decl.name)
    assert BRANCHED <= branched, BRANCHED - branched


def test_the_bulk_modulus_at_eps_star_is_its_rigid_limit(builder):
    """The value at eps* itself is K(eps*+) = K(eps*-) + the jump r s0*^2/2, exactly (in the
    compatible regime, where eps* > 0 and ell = 1)."""
    k = builder.variant("bulk_modulus", {"n": 6}).expr
    star = builder.variant("critical_strain", {"n": 6}).expr
    jump = builder.variant("bulk_modulus_jump", {"n": 6}).expr
    at = {s0: sp.Integer(4), r: sp.Integer(3)}
    value = k.subs(eps, star).subs(at)
    (_, _), (floppy, _) = k.args
    below = floppy.subs(eps, star).subs(at)
    assert sp.simplify(value - below - jump.subs(at)) == 0
    assert jump.subs(at) > 0
