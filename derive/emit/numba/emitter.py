"""Compiled backend: numba loops over points, emitted from the same registry.

For each variant of the families a scene lists under ``compiled`` (closed forms only: no
edge sums, no iterative roots), a ``@numba.njit(error_model="numpy")`` loop evaluates the
same common subexpressions per point in scalar code; fastmath is off, so results match the
NumPy kernels to rounding. The module is ``vmelastic.compiled``; importing it needs numba,
importing ``vmelastic`` does not. A floor kernel with the same inputs and outputs that does
trivial arithmetic is emitted beside each, for the benchmark, and a second one that makes only
the kernel's library calls (tan, cos, the cubic root: no compiled kernel can skip them, and
numba has no vectorised versions of them without an SVML-patched LLVM).
"""

from __future__ import annotations

from pathlib import Path

import sympy as sp
from sympy.functions.elementary.hyperbolic import HyperbolicFunction
from sympy.functions.elementary.trigonometric import (
    InverseTrigonometricFunction,
    TrigonometricFunction,
)

from ...forms import ConvexRoot, PositiveCubicRoot
from ...registry import Registry
from ..python.printer import KernelPrinter, numerical_form
from ..staging import Staging, environment, header_lines

TEMPLATES = Path(__file__).parent / "templates"
LIBRARY = (TrigonometricFunction, InverseTrigonometricFunction, HyperbolicFunction, sp.log,
           sp.exp, PositiveCubicRoot)


class ScalarPrinter(KernelPrinter):
    """The NumPy kernel printer, with scalar control flow for numba."""

    def _print_Piecewise(self, expr):
        pieces = list(expr.args)
        out = self._print(pieces[-1].expr)
        for piece in reversed(pieces[:-1]):
            out = f"({self._print(piece.expr)} if {self._print(piece.cond)} else {out})"
        return out

    def _print_Relational(self, expr):
        return f"({self._print(expr.lhs)} {expr.rel_op} {self._print(expr.rhs)})"

    def _print_PositiveCubicRoot(self, expr):
        args = ", ".join(self._print(a) for a in expr.args[:3])
        return f"_cubic_root({args}, {expr.is_deficit})"


def library_calls(exprs: list[sp.Expr]) -> list[sp.Expr]:
    """The outermost calls of library functions (tan, cos, acos, the cubic root...) in
    ``exprs``: work no evaluation of the kernel can skip. sqrt and abs compile to single
    instructions and are not counted."""
    calls = set()
    for e in exprs:
        calls |= {a for a in e.atoms(sp.Function) if isinstance(a, LIBRARY)}
    inner = {b for a in calls for arg in a.args for b in arg.atoms(sp.Function)
             if isinstance(b, LIBRARY)}
    return sorted(calls - inner, key=sp.default_sort_key)


def eligible(variant) -> bool:
    return not variant.expr.atoms(sp.Sum) and not variant.expr.atoms(ConvexRoot)


def emit(registry: Registry, staging: Staging, names: tuple[str, ...],
         root: str = "generated", package: str = "vmelastic") -> None:
    printer = ScalarPrinter()
    kernels = []
    for name in names:
        fam = registry.families.get(name)
        if fam is None or not fam.python:
            continue
        for var in fam.variants:
            if not eligible(var):
                continue
            integers = frozenset(a.symbol for a in fam.free_args(var)
                                 if a.notation.domain.integer)
            if integers:
                continue  # per-point loops over float arrays only
            expr = numerical_form(var.expr)
            outs = list(expr) if isinstance(expr, sp.Tuple) else [expr]
            reps, reduced = sp.cse(outs, symbols=sp.numbered_symbols("x"), order="canonical")
            args = [a.name for a in fam.free_args(var)]
            calls = [printer.doprint(c) for c in library_calls(outs)]
            kernels.append({
                "calls": calls,
                "name": f"{fam.name}__{var.suffix()}",
                "family": fam.name, "fixed": var.suffix(), "args": args,
                "statements": [(printer.doprint(a), printer.doprint(b)) for a, b in reps],
                "outputs": [printer.doprint(o) for o in reduced],
                "description": fam.description,
            })
    if not kernels:
        return
    env = environment(TEMPLATES)
    staging.add(f"{root}/{package}/compiled.py", env.get_template("compiled.py.jinja").render(
        header=header_lines("derive/emit/numba/templates/compiled.py.jinja",
                            sorted({registry.families[k["family"]].source for k in kernels})),
        kernels=kernels, package=package))
