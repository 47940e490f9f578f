"""Domain.at_least: what the numerical stage reads of an argument's lower bound."""

from __future__ import annotations

import sympy as sp

from derive.core.symbols import ARGUMENTS, Domain, n


def test_at_least_holds_only_for_a_numeric_lower_bound_at_or_above_the_value():
    assert ARGUMENTS["cells"].domain.at_least(1)  # N >= 3
    assert Domain(sp.Integer(1)).at_least(1) and not Domain(sp.Integer(1)).at_least(2)
    assert not ARGUMENTS["eps"].domain.at_least(1)  # eps > -1
    assert not Domain().at_least(1)  # unbounded below
    assert not Domain(sp.pi * (2 - n)).at_least(1)  # a bound in n: not decided here
