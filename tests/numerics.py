"""Shared numerics of the accuracy tests: the 50-digit reference of a variant and the
componentwise condition number of the problem.

The condition number differentiates the 50-digit reference numerically (mpmath.diff, at
raised precision). SymPy's exact derivatives were measured as the alternative: building and
compiling the gradient of the Landau bulk modulus costs more than the few points that need
a condition number, so the numerical derivative stays."""

from __future__ import annotations

from functools import cache

import mpmath
import sympy as sp

from derive.core.forms import MPMATH_FORMS

EPS = 2.0**-53
MODULES = [MPMATH_FORMS, "mpmath"]


def outputs(expr: sp.Expr) -> list[sp.Expr]:
    return list(expr) if isinstance(expr, sp.Tuple) else [expr]


@cache
def reference(expr: sp.Expr, symbols: tuple[sp.Symbol, ...]):
    """The expression (each output of a tuple) as an mpmath function of ``symbols``."""
    return [sp.lambdify(symbols, out, modules=MODULES) for out in outputs(expr)]


def condition(expr: sp.Expr, symbols: tuple[sp.Symbol, ...], args: list, k: int = 0,
              value=None):
    """sum_i |x_i df/dx_i| / |f| at ``args`` (mpf, at the caller's precision)."""
    f = reference(expr, symbols)[k]
    value = f(*args) if value is None else value
    if value == 0:
        return mpmath.inf
    total = mpmath.mpf(0)
    for i, x in enumerate(args):
        if x != 0:
            total += abs(x * mpmath.diff(
                lambda y, i=i: f(*(args[:i] + [y] + args[i + 1:])), x))
    return total / abs(value)
