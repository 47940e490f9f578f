"""Comparisons of derived and printed expressions: the record, the numeric and symbolic
decision, and the declaration of a comparison under a stable key.

Each comparison decides symbolically where SymPy can (:func:`derive.decide.vanishes`), and
otherwise numerically at 50 digits on a fixed, seeded set of points. A disagreement is then
settled by an independent reference (:mod:`reference.polygon`, the polygon built vertex by
vertex):
the evidence table shows printed, derived and independent values side by side, and the
erratum states which side the independent check supports. Nothing is bent toward the print.
"""

from __future__ import annotations

import random
from collections.abc import Callable
from dataclasses import dataclass, field

import mpmath
import sympy as sp

from ..core.decide import vanishes
from ..core.forms import MPMATH_FORMS
from . import printed as paper

DPS = 50
AGREE = mpmath.mpf(10) ** (-40)


@dataclass
class Comparison:
    name: str
    where: str
    printed_latex: str
    printed: sp.Expr
    derived: sp.Expr
    agrees: bool
    method: str
    max_rel_diff: float | None = None
    evidence: list[dict] = field(default_factory=list)  # rows of printed/derived/independent
    columns: tuple[str, ...] = ()
    verdict: str = ""
    corrected: sp.Expr | None = None
    notes: str = ""
    #: "expression", "statement" (of the text), or "finding" (what the paper does not state)
    kind: str = "expression"
    key: str = ""  # the stable key it is declared under (filled in by compare_all)


def _mp(expr: sp.Expr, variables: list[sp.Symbol]) -> Callable:
    return sp.lambdify(variables, expr, modules=[MPMATH_FORMS, "mpmath"])


def _points(ranges: dict[sp.Symbol, tuple[float, float]], count: int, seed: int):
    rng = random.Random(seed)
    keys = list(ranges)
    for _ in range(count):
        yield {k: (mpmath.mpf(rng.randint(*ranges[k])) if k.is_integer
                   else mpmath.mpf(rng.uniform(*ranges[k]))) for k in keys}


def _rel(a, b):
    scale = max(abs(a), abs(b), mpmath.mpf(10) ** (-DPS))
    return abs(a - b) / scale


def compare(name: str, item: paper.Printed, derived: sp.Expr,
            ranges: dict[sp.Symbol, tuple[float, float]],
            independent: Callable[[dict], mpmath.mpf] | None = None,
            printed: sp.Expr | None = None, count: int = 24, seed: int = 1,
            notes: str = "") -> Comparison:
    printed = item.expr if printed is None else printed
    decided = vanishes(printed - derived)
    variables = list(ranges)
    rows: list[dict] = []
    worst = mpmath.mpf(0)
    with mpmath.workdps(DPS):
        f_p, f_d = _mp(printed, variables), _mp(derived, variables)
        for k, pt in enumerate(_points(ranges, count, seed)):
            args = [pt[v] for v in variables]
            vp, vd = f_p(*args), f_d(*args)
            worst = max(worst, _rel(vp, vd))
            if k < 4:
                row = {str(v): mpmath.nstr(pt[v], 6) for v in variables}
                row.update(printed=vp, derived=vd)
                if independent is not None:
                    row["independent"] = independent(pt)
                rows.append(row)
    numeric_agree = worst < AGREE
    if decided is None:
        agrees, method = numeric_agree, f"numeric, {count} points at {DPS} digits"
    else:
        agrees, method = decided, "symbolic (SymPy proves the difference "
        method += "vanishes)" if decided else "is non-zero)"
    verdict = ""
    if not agrees and independent is not None:
        dev_p = max(_rel(row["printed"], row["independent"]) for row in rows)
        dev_d = max(_rel(row["derived"], row["independent"]) for row in rows)
        side = "derived" if dev_d < AGREE <= dev_p else (
            "printed" if dev_p < AGREE <= dev_d else "neither")
        verdict = (f"The independent check supports the {side} form: max relative deviation "
                   f"from it {mpmath.nstr(dev_d, 3)} (derived), {mpmath.nstr(dev_p, 3)} "
                   "(printed).")
    cols = tuple(str(v) for v in variables) + ("printed", "derived") + (
        ("independent",) if independent is not None else ())
    return Comparison(name, item.where, item.latex, printed, derived, agrees, method,
                      float(worst), rows, cols, verdict, None if agrees else derived, notes)



#: Comparisons by stable key, in the order they are declared within their module.
COMPARISONS: dict[str, Callable[[], Comparison]] = {}

#: The modules that declare comparisons, in the order the errata list them.
MODULES = ("derive.paper.flat", "derive.paper.moduli", "derive.paper.curved",
           "derive.paper.sphere", "derive.paper.claims", "derive.paper.findings",
           "derive.paper.tissue")


def comparison(key: str):
    """Declare a comparison under a stable ``key`` (tests and the errata refer to it so)."""

    def wrap(make: Callable[[], Comparison]) -> Callable[[], Comparison]:
        if key in COMPARISONS:
            raise ValueError(f"comparison {key!r} declared twice")
        COMPARISONS[key] = make
        return make

    return wrap
