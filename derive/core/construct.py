"""Building SymPy expressions as evaluation would build them, without its queries.

Evaluating ``num / den`` makes SymPy rebuild ``den**-1`` and ask about its base's sign and
finiteness. For a large sum in one symbol those questions are settled by polynomial root
finding (``_monotonic_sign``), and SymPy asks them in a random order: the same quotient took
0.4-17 s to build depending on the run. :func:`quotient` returns the same tree (the tests
compare it with the evaluated one) without asking.
"""

from __future__ import annotations

import sympy as sp
from sympy.core.mul import _mulsort


def quotient(num: sp.Expr, den: sp.Expr) -> sp.Expr:
    """``num / den``, with ``num`` and ``den`` already evaluated, the tree SymPy's evaluated
    quotient gives when ``den**-1`` evaluates to itself (a sum that is not a number)."""
    if (not den.is_Add or den.is_number or num.is_Number or num == den
            or not (num.is_commutative and den.is_commutative)):
        return num / den
    inverse = sp.Pow(den, -1, evaluate=False)
    factors = list(num.args) if num.is_Mul else [num]
    coefficient = [f for f in factors[:1] if f.is_Number]
    rest = factors[len(coefficient):] + [inverse]
    if (any(f == den or (f.is_Pow and f.base == den) for f in rest[:-1])
            or any(f.is_number and f.is_finite is False for f in factors)):
        return num / den  # den to cancel or combine, or an infinite coefficient: SymPy's
    _mulsort(rest)
    return sp.Mul._from_args(coefficient + rest)
