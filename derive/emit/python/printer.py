"""The NumPy code printer: SymPy's NumPy printer with ``_print_X`` overrides.

It prints what the numerical stage (:mod:`derive.numeric`) made of an expression: the
rewritten forms (``Hypot`` as a sum of two squares, 40-digit constants as hi + lo where they
are added to variables, comparisons decided against the exact constant), the primitives of
the generated runtime ``_rt``, and the shared helpers' calls.
"""

from __future__ import annotations

import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.precedence import PRECEDENCE

from ...core.forms import PositiveCubicRoot
from ...numeric.kernel import SharedCall
from ...numeric.rewrites import CONSTANT_DIGITS, exact_relational


def float_literal(value: sp.Expr) -> str:
    text = f"{float(value):.17g}"
    if not any(ch in text for ch in ".en"):
        text += ".0"
    return text


class KernelPrinter(NumPyPrinter):
    """Prints kernels for ``import numpy as np`` and the generated runtime ``_rt``."""

    printmethod = "_vmelastic_numpy"

    def __init__(self, settings=None):
        super().__init__({"fully_qualified_modules": True, **(settings or {})})
        self._notes: list[str] = []

    def take_notes(self) -> list[str]:
        """What the printer noted since the last call (hi + lo constants), for comments."""
        notes, self._notes = self._notes, []
        return notes

    def _module_format(self, fqn, register=True):
        if fqn.startswith("numpy."):
            return "np." + fqn[len("numpy."):]
        return super()._module_format(fqn, register)

    def _print_Float(self, expr):
        return float_literal(expr)

    def _print_Rational(self, expr):
        # SymPy's precedence for a Rational is that of a quotient: it adds parentheses
        # where a context needs them
        return f"{expr.p}/{expr.q}"

    def _print_Integer(self, expr):
        return str(expr.p)

    def _print_Add(self, expr, order=None):
        # hi + lo for a constant added to variables: keep its full value in the sum
        terms = list(expr.args)
        floats = [t for t in terms if t.is_Float]
        if len(floats) == 1 and len(terms) > 1:
            const = floats[0]
            hi = sp.Float(float(const), 17)
            lo = sp.Float(const - sp.Float(float(const), CONSTANT_DIGITS), CONSTANT_DIGITS)
            others = [t for t in terms if t is not const]
            inner = super()._print_Add(sp.Add(*others, evaluate=False)) if len(others) > 1 \
                else self._print(others[0])
            head = f"{inner} + {float_literal(hi)}" if hi >= 0 else \
                f"{inner} - {float_literal(-hi)}"
            if lo == 0 or abs(float(lo)) == 0.0:
                return head
            sign = "+" if lo > 0 else "-"
            note = f"hi + lo = {sp.Float(const, 20)} (the rounding of hi added back)"
            if note not in self._notes:
                self._notes.append(note)
            return f"({head}) {sign} {float_literal(abs(lo))}"
        return super()._print_Add(expr, order=order)

    def _print_Pow(self, expr, rational=False):
        base, exp = expr.base, expr.exp
        if exp == sp.Rational(1, 2):
            return f"{self._module_format('numpy.sqrt')}({self._print(base)})"
        if exp == -sp.Rational(1, 2):
            return f"1/{self._module_format('numpy.sqrt')}({self._print(base)})"
        if exp.is_Integer and exp < 0:
            return f"1/{self.parenthesize(sp.Pow(base, -exp), 0)}" if exp != -1 else \
                f"1/{self.parenthesize(base, 1000)}"
        if exp.is_Rational and exp.q == 2:
            k = exp.p
            root = f"{self._module_format('numpy.sqrt')}({self._print(base)})"
            # parenthesised: the caller may place this after a "/" as if it were one power
            if k > 3:
                return f"({root}*{self.parenthesize(base, 1000)}**{(k - 1) // 2})"
            if k == 3:
                return f"({root}*{self.parenthesize(base, 1000)})"
        if exp.is_Rational and exp.q == 3 and exp.p == 1:
            return f"{self._module_format('numpy.cbrt')}({self._print(base)})"
        return super()._print_Pow(expr, rational=rational)

    def _print_Relational(self, expr):
        return super()._print_Relational(exact_relational(expr))

    def _print_Atan2(self, expr):
        return self._print(sp.atan2(*expr.args, evaluate=False))

    def _print_Reciprocal(self, expr):
        # parenthesised: a power of it applies to the quotient; and a product below it
        return f"(1/{self.parenthesize(expr.args[0], PRECEDENCE['Mul'], strict=False)})"

    def _print_Hypot(self, expr):
        # a sum of two squares, never expanded: no cancellation. A runtime call evaluates
        # each argument once (sqrt(a*a + b*b), several times cheaper than numpy.hypot; the
        # domains keep |a|, |b| below ~1e17, far from overflow)
        a, b = (self._print(x) for x in expr.args)
        return f"_rt.hypot({a}, {b})"

    def _print_PositiveCubicRoot(self, expr: PositiveCubicRoot):
        args = ", ".join(self._print(a) for a in expr.args[:3])
        flag = ", deficit=True" if expr.is_deficit else ""
        return f"_rt.positive_cubic_root({args}{flag})"

    def _print_Max(self, expr):
        out = self._print(expr.args[0])
        for a in expr.args[1:]:
            out = f"{self._module_format('numpy.maximum')}({out}, {self._print(a)})"
        return out

    def _print_Min(self, expr):
        out = self._print(expr.args[0])
        for a in expr.args[1:]:
            out = f"{self._module_format('numpy.minimum')}({out}, {self._print(a)})"
        return out

    def _print_ConvexRoot(self, expr):
        raise ValueError("a ConvexRoot is solved by a shared helper (derive.numeric.roots); "
                         "print the kernel the numerical stage built")

    def _print_SharedCall(self, expr: SharedCall):
        return f"{expr.helper}({', '.join(self._print(a) for a in expr.inputs)})"

    def _print_Piecewise(self, expr):
        pieces = list(expr.args)
        if pieces[-1].cond != sp.true:
            raise ValueError("Piecewise without a default branch cannot be emitted")
        out = self._print(pieces[-1].expr)
        for piece in reversed(pieces[:-1]):
            out = (f"{self._module_format('numpy.where')}({self._print(piece.cond)}, "
                   f"{self._print(piece.expr)}, {out})")
        return out
