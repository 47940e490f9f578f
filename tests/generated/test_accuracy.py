"""Each generated kernel against a 50-digit mpmath evaluation of the same SymPy expression.

Points are random in a typical domain plus extreme values (eps -> -1, |theta| -> pi/2, ell and
r over 16 decades, s0 within 1e-12 of s0*(n)). The error is measured in units of the double
epsilon and bounded by C (1 + kappa), kappa the componentwise condition number of the function
at the point, computed at 50 digits: the generated code may lose no more than the problem
itself does. The table of worst errors is printed (run pytest with -s to see it).
"""

from __future__ import annotations

import random

import mpmath
import numpy as np
import pytest

import vmelastic as vm
from derive.core.forms import ConvexRoot
from derive.core.ir import DEFAULT
from derive.numeric.rewrites import dag_atoms
from tests.conftest import shared_registry
from tests.support import numerics

ULP_BOUND = 16  # error <= ULP_BOUND * (1 + kappa) double-epsilons
GENERAL_N = 9  # an n without closed forms: exercises the general (edge-sum) kernels

TYPICAL = {"eps": (-0.5, 0.5), "theta": (-1.2, 1.2), "ell": (0.3, 1.5), "ell0": (0.1, 10.0),
           "s0": (2.0, 5.0), "r": (0.01, 100.0), "phi": (-3.0, 3.0), "eps_abs": (1e-3, 0.5),
           "x": (-1.0, 1.0), "y": (-1.0, 1.0), "curvature": (-2.0, 2.0), "kappa": (-1.0, 1.0),
           "curvature_area": (-1.0, 1.0), "radius": (0.1, 3.0), "cells": (10.0, 1000.0)}
EXTREME = {"eps": [-1 + 1e-12, -0.999999, 1e6], "theta": [1.5707963267948966, -1.5707963,
                                                         1.5, 1e-9],
           "ell": [1e-8, 1e8], "ell0": [1e-8, 1e8], "s0": [1e-6, 1e3],
           "r": [0.0, 1e-8, 1e-6, 1e8], "phi": [0.0, 1e3, -1e-9], "eps_abs": [1e-12, 0.999999],
           "x": [0.0, 1e-8], "y": [0.0, -1e-8], "curvature": [0.0, 1e-12, -1e-12],
           "kappa": [1e-12, -1e-12, 2.4, -30.0], "curvature_area": [1e-12, -1e-12, 6.2, -3.1],
           "radius": [1e-6, 1e3], "cells": [3.0, 1e8]}

# vertex coordinates of the sphere kernels: directions anywhere, one coordinate extreme
for _v in ("a", "b", "c"):
    for _k in "xyz":
        TYPICAL[_v + _k] = (-1.0, 1.0)
        EXTREME[_v + _k] = [0.0, 1e-9, -1e5]

# the flat edges' ends: anywhere in a box of a large tiling, one coordinate extreme
for _name in ("xa", "ya", "xb", "yb"):
    TYPICAL[_name] = (-40.0, 40.0)
    EXTREME[_name] = [0.0, 1e-9, -1e5]

ROWS: list[tuple] = []


def _variants():
    reg = shared_registry()
    for fam in reg.families.values():
        if fam.python:
            for var in fam.variants:
                yield pytest.param(fam, var, id=f"{fam.name}-{var.suffix()}")


def _integer_args(fam, var) -> dict:
    """Values for the integer arguments: the fixed ones, or an n with no closed form."""
    out = {}
    for a in fam.args:
        if not a.notation.domain.integer:
            continue
        value = var.fixed_map.get(a.name)
        if value == DEFAULT:
            continue
        if value is None:
            if a.name != "n":
                continue
            value = GENERAL_N
        out[a.name] = value
    return out


def _points(fam, var, sides):
    rng = random.Random(12345)
    names = [a.name for a in fam.free_args(var) if not a.notation.domain.integer]
    pts = [{k: rng.uniform(*TYPICAL[k]) for k in names} for _ in range(24)]
    for k in names:
        for value in EXTREME[k]:
            base = {j: rng.uniform(*TYPICAL[j]) for j in names}
            base[k] = value
            pts.append(base)
    if "s0" in names and sides is not None:
        sstar = float(mpmath.sqrt(4 * sides * mpmath.tan(mpmath.pi / sides)))
        for rel in (-1e-12, -1e-9, 1e-12):
            base = {j: rng.uniform(*TYPICAL[j]) for j in names}
            base["s0"] = sstar * (1 + rel)
            pts.append(base)
    return names, pts


def _call(fam, var, point, integers):
    kwargs = dict(point)
    kwargs.update(integers)
    for k, v in var.fixed:
        if v == DEFAULT:
            kwargs.pop(k, None)
    return getattr(vm, fam.name)(**kwargs)


@pytest.mark.parametrize("fam,var", list(_variants()))
def test_generated_kernel_matches_50_digit_reference(fam, var):
    if dag_atoms(var.expr, ConvexRoot):
        pytest.skip("an iterative root: checked against vertex geometry in test_elasticity.py")
    integers = _integer_args(fam, var)
    sides = integers.get("n")
    names, points = _points(fam, var, sides)
    points = [q for q in (numerics.admissible(fam, var, p, integers) for p in points)
              if q is not None]
    assert len(points) >= 12, f"{fam.name}[{var.suffix()}]: too few valid points"
    symbols = [a.symbol for a in fam.free_args(var) if not a.notation.domain.integer]
    expr = var.expr
    for a in fam.free_args(var):
        if a.notation.domain.integer and a.name in integers:
            expr = expr.subs(a.symbol, integers[a.name])
    symbols = tuple(symbols)
    refs_of = numerics.reference(expr, symbols)
    worst = (0.0, 0.0)
    with mpmath.workdps(50):
        for pt in points:
            got = _call(fam, var, pt, integers)
            args = [mpmath.mpf(pt[k]) for k in names]
            refs = [f(*args) for f in refs_of]
            many = isinstance(got, tuple)
            for k, (g, ref) in enumerate(zip(got if many else (got,), refs, strict=True)):
                if mpmath.isnan(ref):  # documented NaN (e.g. the quartic has no minimum)
                    assert np.isnan(g), (fam.name, pt)
                    continue
                err = numerics.error_in_eps(g, ref)
                if err > ULP_BOUND:
                    kappa = numerics.condition(expr, symbols, args, k, ref, refs_of)
                else:
                    kappa = mpmath.mpf(0)
                assert err <= ULP_BOUND * (1 + kappa), (
                    f"{fam.name}[{var.suffix()}] output {k} at {pt}: error {float(err):.3g} "
                    f"eps, condition {float(kappa):.3g}")
                worst = max(worst, (float(err), float(kappa)))
    ROWS.append((fam.name, var.suffix(), worst[0], worst[1]))


def _bounded_below_by_one(fam, var):
    """The variant's real arguments whose domain is bounded below by 1 (and not above)."""
    return [a for a in fam.free_args(var) if not a.notation.domain.integer
            and a.notation.domain.upper is None and a.notation.domain.at_least(1)]


HUGE = [1e154, 1e200, 1e300, 1.7e308]


@pytest.mark.parametrize("fam,var", [p for p in _variants()
                                     if _bounded_below_by_one(*p.values)
                                     and not dag_atoms(p.values[1].expr, ConvexRoot)])
def test_an_argument_bounded_below_by_one_may_be_huge_without_overflow(fam, var):
    # 1/N**k evaluated as (1/N)**k: no intermediate overflows (N**2 did above 1e154), and
    # the result is the 50-digit one (the tiny terms underflow gracefully)
    integers = _integer_args(fam, var)
    names = [a.name for a in fam.free_args(var) if not a.notation.domain.integer]
    huge = {a.name for a in _bounded_below_by_one(fam, var)}
    symbols = tuple(a.symbol for a in fam.free_args(var) if not a.notation.domain.integer)
    expr = var.expr.subs({a.symbol: integers[a.name] for a in fam.free_args(var)
                          if a.notation.domain.integer and a.name in integers})
    functions = numerics.reference(expr, symbols)
    rng = random.Random(7)
    checked = 0
    for value in HUGE:
        point = {k: (value if k in huge else rng.uniform(*TYPICAL[k])) for k in names}
        point = numerics.admissible(fam, var, point, integers)
        if point is None:
            continue
        with np.errstate(over="raise", invalid="raise", divide="raise"):
            got = _call(fam, var, point, integers)
        with mpmath.workdps(50):
            args = [mpmath.mpf(point[k]) for k in names]
            for k, g in enumerate(got if isinstance(got, tuple) else (got,)):
                ref = functions[k](*args)
                err = numerics.error_in_eps(g, ref)
                assert err <= ULP_BOUND, (fam.name, var.suffix(), point, g, ref)
        checked += 1
    assert checked, f"{fam.name}[{var.suffix()}]: no huge value is admissible"


def test_vectorised_call_equals_scalar_calls():
    eps = np.linspace(-0.4, 0.4, 7)[:, None]
    theta = np.linspace(-1.0, 1.0, 5)[None, :]
    grid = vm.perimeter(eps, theta, 0.9, n=5)
    assert grid.shape == (7, 5)
    for i in range(7):
        for j in range(5):
            assert grid[i, j] == vm.perimeter(float(eps[i, 0]), float(theta[0, j]), 0.9, n=5)
    assert isinstance(vm.perimeter(0.1, 0.2), float)
    assert vm.ground_state_size(np.array([[3.0], [4.0]]), np.array([1.0, 2.0])).shape == (2, 2)


def teardown_module(module):
    if ROWS:
        print("\nworst error per kernel (double epsilons; condition number where it was needed)")
        for name, suffix, err, kappa in sorted(ROWS):
            print(f"  {name:<24} {suffix:<16} {err:9.2f}   kappa {kappa:.3g}")
