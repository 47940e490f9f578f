"""The catalogue of stiff and extreme cases: each named, each a set of argument overrides
applied to a typical point; evaluated for every generated function that takes those
arguments, against the 50-digit evaluation of its own SymPy expression, beside the
problem's componentwise condition number. Used by tests/generated/test_stability.py (which asserts
the bounds) and by bench/run.py (which reports them)."""

from __future__ import annotations

import math

import mpmath

SSTAR6 = 2 * math.sqrt(6 * math.tan(math.pi / 6))
BASE = {"eps": -0.02, "theta": 0.4, "ell": 0.97, "s0": 3.6, "r": 10.0, "phi": 0.3,
        "eps_abs": 0.01, "kappa": 0.05, "curvature_area": 0.1, "cells": 100.0,
        "x": 0.3, "y": -0.2, "curvature": 0.5, "radius": 1.0, "ell0": 1.0}


def _near_critical(sign):
    def make(vm):
        estar = vm.critical_strain(3.6, 10.0)
        return {"eps": estar + sign * 1e-14}
    return make


CASES = {
    "r = 1e-8": {"r": 1e-8},
    "r = 1e8": {"r": 1e8},
    "s0 = s0*(1 - 1e-12)": {"s0": SSTAR6 * (1 - 1e-12)},
    "s0 = s0*(1 + 1e-12)": {"s0": SSTAR6 * (1 + 1e-12)},
    "eps = eps* - 1e-14": _near_critical(-1),
    "eps = eps* + 1e-14": _near_critical(+1),
    "eps = -1 + 1e-12": {"eps": -1 + 1e-12},
    "theta = pi/2 - 1e-9": {"theta": math.pi / 2 - 1e-9},
    "theta = pi/2 - 1 ulp": {"theta": math.nextafter(math.pi / 2, 0.0)},
    "n = 10^6": {"n": 10**6},
    "kappa = 1e-12": {"kappa": 1e-12, "curvature_area": 1e-12, "curvature": 1e-12},
    "kappa = -1e-12": {"kappa": -1e-12, "curvature_area": -1e-12, "curvature": -1e-12},
    "kappa near breakdown": {"kappa": 2.4, "curvature_area": 6.2},
    "hyperbolic, large": {"kappa": -30.0, "curvature_area": -3.1},
    # cosh and sinh of sqrt(-kappa) overflow beyond kappa = -5e5; the forms used do not
    "kappa = -1e300 (overflow edge)": {"kappa": -1e300},
    "kappa = 1e-300 (underflow edge)": {"kappa": 1e-300, "curvature_area": 1e-300,
                                        "curvature": 1e-300},
    "cells = 1e300": {"cells": 1e300},
    # the double nearest the critical shape index of each closed form, and of the general
    # form (n = 9): the ground state's cubic is at its double root there
    **{f"s0 = fl(s0*({k}))": {"s0": 2 * math.sqrt(k * math.tan(math.pi / k)), "n": k}
       for k in (3, 4, 5, 6, 7, 8, 9)},
}

#: functions whose 50-digit reference is too slow at n = 10^6 (a sum over the edges)
EDGE_LOOPS = {"perimeter", "energy", "perimeter_d_eps", "perimeter_d_theta",
              "perimeter_d2_theta", "perimeter_d2_eps_theta", "perimeter_with_derivatives"}


def applicable(fam, case_name):
    case = CASES[case_name]
    keys = set(case) if isinstance(case, dict) else {"eps"}
    names = {a.name for a in fam.args}
    if not keys & names:
        return False
    if "n" in keys and "n" not in names:
        return False
    if "n" in keys and case["n"] > 1000 and (fam.name in EDGE_LOOPS
                                             or fam.name.startswith("landau")):
        return False  # the 50-digit reference sums 10^6 edges in mpmath
    if "kappa" in keys and not ({"kappa", "curvature_area", "curvature"} & names):
        return False
    return True


def evaluate(vm, fam, case_name):
    """(worst error in double epsilons, its condition number) over the family's variants."""
    from derive.core.ir import DEFAULT
    from tests.support import numerics

    case = CASES[case_name]
    overrides = case(vm) if callable(case) else dict(case)
    sides = overrides.get("n", 6 if "n" in {a.name for a in fam.args} else None)
    worst = (0.0, 0.0)
    for var in fam.variants:
        fixed = var.fixed_map
        if "n" in fixed and fixed["n"] != sides:
            continue
        if "n" not in fixed and sides is not None and any(
                v.fixed_map.get("n") == sides for v in fam.variants):
            continue  # the general form is not what a call with this n dispatches to
        if "order" in fixed and fixed["order"] not in (1, DEFAULT):
            continue
        free = [a for a in fam.free_args(var) if not a.notation.domain.integer]
        point = {a.name: overrides.get(a.name, BASE[a.name]) for a in free}
        integers = {}
        for a in fam.args:
            if a.notation.domain.integer and a.name in fixed and fixed[a.name] != DEFAULT:
                integers[a.name] = fixed[a.name]
            elif a.name == "n" and sides is not None:
                integers["n"] = sides
        point = numerics.admissible(fam, var, point, integers)
        if point is None:
            continue  # outside the range of this truncated series: refused, by design
        kwargs = {**point, **integers}
        for k, v in fixed.items():
            if v == DEFAULT:
                kwargs.pop(k, None)
        got = getattr(vm, fam.name)(**kwargs)
        expr = var.expr
        for a in fam.args:
            if a.notation.domain.integer and a.name in kwargs and a.name not in fixed:
                expr = expr.subs(a.symbol, kwargs[a.name])
        symbols = tuple(a.symbol for a in free)
        with mpmath.workdps(50):
            args = [mpmath.mpf(point[a.name]) for a in free]
            functions = numerics.reference(expr, symbols)
            refs = [f(*args) for f in functions]
            many = isinstance(got, tuple)
            for k, (g, ref) in enumerate(zip(got if many else (got,), refs, strict=True)):
                if mpmath.isnan(ref):
                    continue
                err = float(numerics.error_in_eps(g, ref))
                kappa = 0.0
                if err > 16:
                    kappa = float(numerics.condition(expr, symbols, args, k, ref, functions))
                worst = max(worst, (err, kappa))
    return worst
