"""LaTeX printer in the paper's notation.

With ``macros=True`` every symbol and quantity prints as its macro from tex/macros.tex
(``\\vmx``, ``\\vmy``), so a manuscript can restyle the notation in one place;
with ``macros=False`` it prints the notation itself (for docstrings and ERRATA.md).
Quantities referenced in compact displays are undefined functions named after the quantity
(``q(x, y)``), or symbols so named where they stand alone (``q``).
"""

from __future__ import annotations

import sympy as sp
from sympy.printing.latex import LatexPrinter

from ...core import registry
from ...core.forms import PositiveCubicRoot
from ...core.symbols import ARGUMENTS, SYMBOL_NOTATION

#: symbols outside the arguments' notation, as the declarations' side names them
EXTRA_SYMBOLS = SYMBOL_NOTATION


def notation_macros() -> list[tuple[str, str, str]]:
    """(macro, definition, description) of every macro tex/macros.tex defines: each an
    argument's or a declared quantity's (see :func:`derive.core.registry.notation_macros`)."""
    return registry.notation_macros()


def macro_definitions() -> dict[str, str]:
    """Macro name -> definition, as tex/macros.tex defines them."""
    return {macro: tex for macro, tex, _ in notation_macros()}


class NotationPrinter(LatexPrinter):
    printmethod = "_vmelastic_latex"

    def __init__(self, macros: bool = True, settings=None):
        super().__init__(settings or {})
        self.macros = macros
        self.by_name = {x.name: x for x in ARGUMENTS.values()}
        #: every declared quantity's (LaTeX, macro): displays name other quantities
        self.quantities = registry.quantity_notation()
        self._printed: dict[sp.Basic, str] = {}

    def _print(self, expr, **kwargs) -> str:
        """SymPy's dispatch, each distinct subexpression printed once: the line breaker
        prints every level of a long display, and SymPy's printer prints a node's children
        anew each time (a string depends on the expression and the printer's settings only;
        keyword arguments, such as an exponent, are not cached)."""
        if kwargs or not isinstance(expr, sp.Basic):
            return super()._print(expr, **kwargs)
        found = self._printed.get(expr)
        if found is None:
            found = self._printed[expr] = super()._print(expr)
        return found

    def _print_Symbol(self, expr, style="plain"):
        note = self.by_name.get(expr.name)
        if note is not None:
            return "\\" + note.macro if self.macros else note.latex
        if expr.name in self.quantities:  # a quantity standing alone in a display
            latex, macro = self.quantities[expr.name]
            return "\\" + macro if self.macros and macro else latex
        if expr.name in EXTRA_SYMBOLS:
            return EXTRA_SYMBOLS[expr.name]
        return super()._print_Symbol(expr, style=style)

    def _print_Pi(self, expr):
        return r"\pi"

    def _print_atan2(self, expr, exp=None):
        # SymPy prints \operatorname{atan}_{2}, which reads as a subscripted arctangent
        y, x = (self._print(a) for a in expr.args)
        out = rf"\operatorname{{atan2}}\left({y}, {x}\right)"
        return rf"{out}^{{{exp}}}" if exp else out

    def _print_Function(self, expr, exp=None):
        name = type(expr).__name__
        if name in self.quantities:
            latex, macro = self.quantities[name]
            head = "\\" + macro if self.macros else latex
            args = ",".join(self._print(a) for a in expr.args)
            out = rf"{head}\left({args}\right)"
            return rf"{out}^{{{exp}}}" if exp else out
        return super()._print_Function(expr, exp=exp)

    def _print_PositiveCubicRoot(self, expr: PositiveCubicRoot, exp=None):
        p, q = expr.args[:2]
        x = sp.Symbol("x")
        poly = self._print(x**3 + p * x + q)
        out = rf"\operatorname{{root}}_{{+}}\left[{poly}\right]"
        if expr.is_deficit:
            out = rf"\left(1 - {out}\right)"
        return out


def latex(expr: sp.Expr, macros: bool = True) -> str:
    return NotationPrinter(macros).doprint(expr)
