"""Stiff and extreme cases, named (tests/support/stability_cases.py): every generated function that
takes the arguments a case perturbs stays within 16 (1 + kappa) double-epsilons of its
50-digit reference, kappa the problem's condition number there."""

from __future__ import annotations

import pytest

import vmelastic as vm

from tests.conftest import shared_registry
from tests.support.stability_cases import CASES, applicable, evaluate


def _pairs():
    reg = shared_registry()
    for case in CASES:
        for fam in reg.families.values():
            if fam.python and applicable(fam, case):
                yield pytest.param(fam, case, id=f"{case}::{fam.name}")


@pytest.mark.parametrize("fam,case", list(_pairs()))
def test_extreme_case_error_is_bounded_by_the_condition_number(fam, case):
    from derive.core.forms import ConvexRoot
    from derive.numeric.rewrites import dag_atoms

    if any(dag_atoms(v.expr, ConvexRoot) for v in fam.variants):
        pytest.skip("iterative root: its extreme cases are in test_elasticity.py")
    err, kappa = evaluate(vm, fam, case)
    assert err <= 16 * (1 + kappa), f"{case}: {fam.name} error {err:.3g} eps, kappa {kappa:.3g}"
