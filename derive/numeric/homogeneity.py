"""The degree of an expression in each of a family's direction vectors (arguments of which
only the direction counts): what lets a kernel scale its vectors first."""

from __future__ import annotations

from functools import cache

import sympy as sp

from ..core.ir import Family


def direction_degrees(family: Family, expr: sp.Expr) -> tuple[int, ...]:
    """The degree d of ``expr`` in each of the family's direction vectors: expr(2 a) =
    2**d expr(a), derived at 40 digits at two points (an angle has degree 0, its gradient in
    one vector degree -1); a ValueError if ``expr`` is not homogeneous in one of them."""
    return _degrees(sp.sympify(expr), family.directions)


@cache
def _degrees(expr: sp.Expr, groups: tuple[tuple[str, ...], ...]) -> tuple[int, ...]:
    import mpmath

    symbols = sorted(expr.free_symbols, key=lambda s: s.name)
    f = sp.lambdify(symbols, expr, "mpmath")
    out = []
    with mpmath.workdps(40):
        for group in groups:
            found = set()
            for seed in range(6):
                point = {s: mpmath.mpf(((7 * k + 3 * seed) % 11) - 5) / 7 + mpmath.mpf(seed) / 13
                         for k, s in enumerate(symbols)}
                base = f(*(point[s] for s in symbols))
                scaled = f(*(2 * point[s] if s.name in group else point[s] for s in symbols))
                if base == 0 or not mpmath.isfinite(base):
                    continue
                d = mpmath.log(abs(scaled / base), 2)
                if abs(d - mpmath.nint(d)) > mpmath.mpf(10) ** -30 or scaled / base < 0:
                    raise ValueError(f"{expr} is not homogeneous in {group}")
                found.add(int(mpmath.nint(d)))
                if len(found) == 1 and seed >= 1:
                    break
            if len(found) != 1:
                raise ValueError(f"no degree of {expr} in {group} found")
            out.append(found.pop())
    return tuple(out)
