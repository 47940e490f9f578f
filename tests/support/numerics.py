"""Shared numerics of the accuracy tests: the 50-digit reference of a variant and the
componentwise condition number of the problem.

The condition number differentiates the 50-digit reference numerically (mpmath.diff, at
raised precision). SymPy's exact derivatives were measured as the alternative: building and
compiling the gradient of the Landau bulk modulus costs more than the few points that need
a condition number, so the numerical derivative stays."""

from __future__ import annotations

import math
from functools import cache

import mpmath
import numpy as np
import sympy as sp

from derive.core.forms import MPMATH_FORMS
from derive.core.ir import DEFAULT
from derive.core.symbols import ARGUMENTS

EPS = 2.0**-53
MODULES = [MPMATH_FORMS, "mpmath"]


def outputs(expr: sp.Expr) -> list[sp.Expr]:
    return list(expr) if isinstance(expr, sp.Tuple) else [expr]


@cache
def reference(expr: sp.Expr, symbols: tuple[sp.Symbol, ...]):
    """The expression (each output of a tuple) as an mpmath function of ``symbols``.

    Derived expressions are DAGs: common subexpressions are computed once, except in a sum
    over edges, whose terms a common-subexpression pass would hoist out of the sum. The pass
    is SymPy's raw tree CSE (:func:`_shared`), not ``lambdify(cse=True)``, whose Add/Mul/Pow
    canonicalisation re-evaluates powers of sums and costs 0.3-17 s on one large expression,
    depending on the hash seed."""
    from derive.numeric.rewrites import dag_atoms

    shared = _shared if not dag_atoms(expr, sp.Sum) else False
    return [sp.lambdify(symbols, out, modules=MODULES, cse=shared) for out in outputs(expr)]


def _shared(expr):
    """``expr``'s common subexpressions as (replacements, reduced expression), the form
    lambdify's ``cse`` argument takes."""
    from sympy.simplify.cse_main import tree_cse

    replacements, reduced = tree_cse([expr], sp.numbered_symbols("_shared"), opt_subs={},
                                     order="none")
    return replacements, reduced[0]


def error_in_eps(got, ref):
    """|got - ref| / |ref| in double epsilons (mpf; a reference below 1e-300 counts as 1e-300)."""
    return abs(mpmath.mpf(got) - ref) / max(abs(ref), mpmath.mpf(1e-300)) / EPS


def condition(expr: sp.Expr, symbols: tuple[sp.Symbol, ...], args: list, k: int = 0,
              value=None, functions=None):
    """sum_i |x_i df/dx_i| / |f| at ``args`` (mpf, at the caller's precision); ``functions``:
    the expression's :func:`reference` if the caller has it (lambdify is the slow part)."""
    f = (reference(expr, symbols) if functions is None else functions)[k]
    value = f(*args) if value is None else value
    if value == 0:
        return mpmath.inf
    total = mpmath.mpf(0)
    for i, x in enumerate(args):
        if x != 0:
            total += abs(x * mpmath.diff(
                lambda y, i=i: f(*(args[:i] + [y] + args[i + 1:])), x))
    return total / abs(value)


def float_bound(bound, integers: dict) -> float:
    """A domain bound as a float, with the integer arguments it depends on (n) substituted."""
    return _float_bound(bound, tuple(sorted((k, v) for k, v in integers.items()
                                            if v is not None)))


@cache
def _float_bound(bound, integers: tuple) -> float:
    sub = {ARGUMENTS[k].symbol: v for k, v in integers}
    return float(sp.sympify(bound).subs(sub))


@cache
def _parameter_function(parameter: sp.Expr, names: tuple[str, ...]):
    return sp.lambdify([ARGUMENTS[k].symbol for k in names], parameter, "numpy")


def _evaluated(expr, values: dict) -> np.ndarray:
    """An expression in the arguments at ``values`` (argument name -> number or array; names
    that are not arguments are ignored), floating-point warnings off."""
    names = tuple(k for k in values if k in ARGUMENTS)
    f = _parameter_function(sp.sympify(expr), names)
    with np.errstate(all="ignore"):
        return np.asarray(f(*(values[k] for k in names)), dtype=float)


def within_series_range(valid, values: dict) -> bool:
    """Whether |parameter| <= bound of a SeriesRange at ``values``."""
    return bool(np.all(np.abs(_evaluated(valid.parameter, values)) <= float(valid.bound)))


@cache
def _exact_parameter_function(parameter: sp.Expr, names: tuple[str, ...]):
    return sp.lambdify([ARGUMENTS[k].symbol for k in names], parameter, "mpmath")


def _precondition(expr, values: dict) -> np.ndarray:
    """A precondition's value at ``values``: in doubles, and at 60 digits wherever the doubles
    over- or underflow (a direction of components near 1e-268 has a norm whose square is 0 in
    doubles: its unit vector is inf, and inf passes every lower bound)."""
    got = np.atleast_1d(_evaluated(expr, values)).astype(float)
    if np.all(np.isfinite(got)):
        return got
    names = tuple(k for k in values if k in ARGUMENTS)
    f = _exact_parameter_function(sp.sympify(expr), names)
    columns = np.broadcast_arrays(*(np.asarray(values[k], dtype=float) for k in names))
    flat = [c.ravel() for c in columns]
    with mpmath.workdps(60):
        for i in np.flatnonzero(~np.isfinite(got.ravel())):
            exact = f(*(mpmath.mpf(float(c[i])) for c in flat))
            got.flat[i] = float(exact) if mpmath.isfinite(exact) else np.nan
    return got


def meets_requirements(requires, values: dict) -> bool:
    """Whether every precondition (ir.Requires: value > bound) holds at ``values``."""
    return all(np.all(_precondition(need.value, values) > float(need.bound))
               for need in requires)


def admissible(fam, var, point: dict, integers: dict) -> dict | None:
    """``point`` as a valid call of ``var``, or None.

    A value on an open bound's float (theta = fl(pi/2), which the functions refuse as the
    documented open interval says) moves to the next double inside. A point outside the
    range where a truncated series holds (variants with an explicit order) is None: the
    functions refuse it, so there is nothing to compare; nor is a point where a declared
    precondition (Requires) fails."""
    out = dict(point)
    for name, value in point.items():
        dom = ARGUMENTS[name].domain
        if dom.upper is not None and dom.upper_open:
            hi = float_bound(dom.upper, integers)
            if value >= hi:
                out[name] = math.nextafter(hi, -math.inf)
        if dom.lower is not None and dom.lower_open:
            lo = float_bound(dom.lower, integers)
            if value <= lo:
                out[name] = math.nextafter(lo, math.inf)
    if not meets_requirements(fam.requires, out):
        return None  # a precondition on several arguments fails: the function refuses it
    valid = fam.series_valid
    order = var.fixed_map.get("order")
    if valid is None or order is None or order == DEFAULT:
        return out
    return out if within_series_range(valid, {**out, **integers}) else None


def vertex_points(rng: np.random.Generator, count: int, spread: float,
                  magnitudes: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """Arguments ax..cz of the sphere kernels: three vertices about a common random direction,
    each off it by ``spread`` times a normal deviate (well inside the solid angle's domain,
    |Omega| < pi, for a spread well below 1), scaled point by point by ``magnitudes``."""
    centre = rng.normal(size=(count, 3))
    centre /= np.linalg.norm(centre, axis=1)[:, None]
    scale = np.ones(count) if magnitudes is None else magnitudes
    out = {}
    for v in "abc":
        point = (centre + spread * rng.normal(size=(count, 3))) * scale[:, None]
        out.update({f"{v}{axis}": point[:, k].copy() for k, axis in enumerate("xyz")})
    return out
