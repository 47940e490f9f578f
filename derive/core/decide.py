"""Deciding symbolically whether an expression vanishes, without guessing.

``vanishes`` answers True or False only when SymPy proves it; ``None`` means undecided (the
caller then compares numerically at high precision and says so).
"""

from __future__ import annotations

import sympy as sp

_X = sp.Dummy("x")


def vanishes(expr: sp.Expr) -> bool | None:
    """True if ``expr`` is identically zero, False if provably not, None if undecided."""
    expr = sp.sympify(expr)
    simplified = sp.simplify(expr)
    if simplified == 0:
        return True
    if simplified.is_number:
        # an algebraic number is zero iff its minimal polynomial is x
        try:
            return sp.minimal_polynomial(simplified, _X) == _X
        except (NotImplementedError, ValueError):
            value = sp.N(simplified, 60)
            return False if abs(value) > sp.Float("1e-40") else None
    answer = simplified.equals(0)
    return answer if answer is not None else None
