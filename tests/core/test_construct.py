"""quotient() builds the tree SymPy's evaluated quotient builds, without its queries."""

from __future__ import annotations

import sys

import pytest
import sympy as sp

from derive.core.construct import quotient

x, y = sp.symbols("x y", positive=True)
cells = sp.Symbol("cells", positive=True)
SERIES = sum(sp.Rational(k + 1, k + 3) * sp.sqrt(k + 2) / cells ** (k + 1) for k in range(2))

CASES = [
    (sp.sqrt(7) * x * (x + 1), sp.sqrt(1 + x**2) + 1),  # a coefficient, then factors
    (4 * (x + y), sp.sqrt(x) + 1),  # an integer SymPy distributed: the numerator is a sum
    (-3 * x, x + y),
    (sp.Rational(2, 5) * sp.sqrt(5) * SERIES, sp.sqrt(1 + SERIES) + 1),  # the sphere's shape
    (x, x + 1),
    ((x + 1) ** 2, x + 1),  # powers of the denominator to combine: SymPy's own quotient
    (x * (x + 1) ** -2, x + 1),
    (sp.Integer(3), x + 1),  # a number over a sum
    (x + y, sp.Integer(2)),  # not a sum below
    (x, sp.sqrt(2) + 1),  # a number below: SymPy rationalises
    (y * (x + 1), x + 1),  # the denominator itself a factor: it cancels
    (x + 1, x + 1),
    (x * (x + 1) * sp.exp(x + 1), x + 1),
    (sp.oo * x, x + 1),  # an infinite coefficient: SymPy's sign decides
    (sp.zoo * x, x + 1),
    (sp.sin(x), sp.Symbol("A", commutative=False) + sp.Symbol("B", commutative=False)),
]


@pytest.mark.parametrize("num,den", CASES, ids=[str(i) for i in range(len(CASES))])
def test_quotient_is_the_evaluated_quotient(num, den):
    got, want = quotient(num, den), num / den
    assert sp.srepr(got) == sp.srepr(want)
    assert got.args == want.args and got == want


def test_a_sum_in_one_symbol_is_divided_without_asking_anything_about_it(monkeypatch):
    assumptions = sys.modules["sympy.core.assumptions"]  # (sympy.core.assumptions: a function)

    fresh = sp.Dummy("fresh", positive=True)  # no fact about the sum is known yet
    series = SERIES.xreplace({cells: fresh})
    den = sp.sqrt(1 + series) + 1
    asked = []
    ask = assumptions._ask
    monkeypatch.setattr(assumptions, "_ask",
                        lambda fact, obj: asked.append((fact, obj)) or ask(fact, obj))
    quotient(sp.sqrt(5) * series, den)
    # nothing about the sum or anything built on it (a number's finiteness is cheap to know)
    assert [f for f, obj in asked if fresh in obj.free_symbols and f != "commutative"] == []
    (sp.sqrt(5) * series) / den
    assert [f for f, obj in asked if fresh in obj.free_symbols]  # SymPy's own asks
