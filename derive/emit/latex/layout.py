"""Line breaking: equations laid out to fit a column of a two-column revtex page.

An expression that fits prints on one line, as the NotationPrinter prints it. One that does not
is turned into a stream of pieces: atoms (sub-expressions printed whole), binary operators
(where a line may break, before the operator, as in the paper), and opening and closing
brackets of the factors that had to be opened up. A greedy fill packs the stream into lines of
the column's width; a line that breaks inside brackets closes them with ``\\right.`` and the next
line reopens them with ``\\left.``, so every line is a complete TeX formula (amsmath's ``split``
sets each line in its own group).

Only the layout changes: the pieces are the printer's own output for each sub-expression, in
the printer's order of terms and factors, so the broken equation reads back (tests/emit/test_tex.py
parses it with SymPy's LaTeX parser) to the same expression as the one-line form. Where a factor
is opened up, a square root prints as the power 1/2 and a denominator as a power -1 of its
bracket; nothing else is rewritten.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import sympy as sp
from sympy.core.function import _coeff_isneg
from sympy.printing.precedence import PRECEDENCE

from ...core.forms import PositiveCubicRoot
from .measure import BINARY, NULL_DELIMITER, RELATION, width
from .printer import NotationPrinter, macro_definitions

# A break between two factors of a product: invisible (or the \cdot between two numbers) unless
# the line breaks there, and then the continuation line starts with \times.
SOFT = r"\times"
COLUMN = 200.0  # pt: a revtex4-2 column (246 pt) less the equation number and a margin
BRACKET = 6.5   # pt: a bracket that was opened up holds fractions, so it grows past 3.9 pt
ATOM = 0.5      # a sub-expression wider than this fraction of a line is opened up
INDENT = 10.0   # \quad before continuation lines


# as LatexPrinter._print_Mul decides that two factors are numbers needing a \cdot between
_NUMBER_ENDS = re.compile(r"[0-9][} ]*$")
_NUMBER_STARTS = re.compile(r"(\{)?[0-9]|\\frac\{[0-9]")


@dataclass(frozen=True)
class Piece:
    text: str
    #: "atom"; "head" (a function's name: its bracket follows on the same line); "op" (a
    #: binary operator, a line may break before it); "soft" (see SOFT); "open", "close"
    kind: str
    width: float


class Layout:
    """Break the printer's output of an expression into lines of at most ``column`` pt.

    By default the printer is the notation printer with macros, and widths expand those
    macros as tex/macros.tex defines them."""

    def __init__(self, printer=None, macros: dict[str, str] | None = None,
                 column: float = COLUMN):
        self.printer = printer if printer is not None else NotationPrinter(macros=True)
        self.macros = macros if macros is not None else macro_definitions()
        self.column = column
        self._widths: dict[str, float] = {}
        self._printed: dict[sp.Expr, str] = {}
        self._factors: dict[sp.Expr, str] = {}

    def width(self, tex: str) -> float:
        found = self._widths.get(tex)
        if found is None:
            found = self._widths[tex] = width(tex, self.macros)
        return found

    def _tex(self, expr: sp.Expr) -> str:
        """The printer's output for ``expr``, once per expression: the breaker asks for the
        same sub-expressions at every level of nesting."""
        found = self._printed.get(expr)
        if found is None:
            found = self._printed[expr] = self.printer._print(expr)
        return found

    def _parenthesized(self, expr: sp.Expr) -> str:
        found = self._factors.get(expr)
        if found is None:
            found = self._factors[expr] = self.printer.parenthesize(expr, PRECEDENCE["Mul"])
        return found

    def _atom(self, tex: str) -> Piece:
        return Piece(tex, "atom", self.width(tex))

    # -- pieces --------------------------------------------------------------------------
    def pieces(self, expr: sp.Expr, cap: float) -> list[Piece]:
        tex = self._tex(expr)
        if self.width(tex) <= cap:
            return [Piece(tex, "atom", self.width(tex))]
        if expr.is_Add:
            return self._add(expr, cap)
        if expr.is_Mul:
            return self._mul(expr, cap)
        if isinstance(expr, PositiveCubicRoot):
            return self._cubic_root(expr, cap)
        if expr.is_Pow or isinstance(expr, (sp.Sum, sp.Function)):
            return self._factor(expr, cap)
        return [Piece(tex, "atom", self.width(tex))]

    def _bracketed(self, expr: sp.Expr, cap: float, after: str = "",
                   delimiters: str = "()") -> list[Piece]:
        """``expr`` opened up inside brackets that may span lines; ``after`` follows the
        closing bracket (an exponent)."""
        left, right = delimiters
        return [Piece(rf"\left{left}", "open", BRACKET)] + self.pieces(expr, cap) + [
            Piece(rf"\right{right}{after}", "close", BRACKET + self.width(after))]

    def _cubic_root(self, root: PositiveCubicRoot, cap: float) -> list[Piece]:
        """The printer's root_+[x^3 + p x + q], its polynomial opened up."""
        p, q = root.args[:2]
        x = sp.Symbol("x")
        head = r"\operatorname{root}_{+}"
        out = [Piece(head, "head", self.width(head))] + self._bracketed(
            x**3 + p * x + q, cap, delimiters="[]")
        if root.is_deficit:
            out = [Piece(r"\left(", "open", BRACKET), self._atom("1"),
                   Piece("-", "op", BINARY)] + out + [Piece(r"\right)", "close", BRACKET)]
        return out

    def _add(self, expr: sp.Add, cap: float) -> list[Piece]:
        out: list[Piece] = []
        for i, term in enumerate(self.printer._as_ordered_terms(expr, order=None)):
            if i > 0:
                if _coeff_isneg(term):
                    out.append(Piece("-", "op", BINARY))
                    term = -term
                else:
                    out.append(Piece("+", "op", BINARY))
            out.extend(self.pieces(term, cap))
        return out

    def _mul(self, expr: sp.Mul, cap: float) -> list[Piece]:
        if _coeff_isneg(expr):
            return [Piece("-", "atom", 7.8)] + self.pieces(-expr, cap)
        num, den = sp.fraction(expr, exact=True)
        coeff, rest = num.as_coeff_Mul()
        factors = list(rest.as_ordered_factors()) if rest.is_Mul else [rest]
        factors = [f for f in factors if f != 1]
        groups: list[list[Piece]] = []  # one per factor; a line may break between them
        den_groups: list[list[Piece]] = []
        if den != 1:
            den_tex = self._tex(den)
            if self.width(den_tex) <= 0.8 * cap:
                groups.append([self._atom(
                    rf"\frac{{{self._tex(coeff)}}}{{{den_tex}}}")])
            else:  # the narrow factors of the denominator stay under the fraction bar
                small, big = [], []
                for f in sp.Mul.make_args(den):
                    narrow = self.width(self._tex(f)) <= 0.4 * cap
                    (small if narrow else big).append(f)
                if small:
                    under = self._tex(sp.Mul(*small))
                    groups.append([self._atom(
                        rf"\frac{{{self._tex(coeff)}}}{{{under}}}")])
                elif coeff != 1:
                    groups.append([self._atom(self._tex(coeff))])
                for f in big:
                    base, e = f.as_base_exp()
                    den_groups.append(self._factor(sp.Pow(base, -e, evaluate=False), cap))
        elif coeff != 1:
            groups.append([self._atom(self._tex(coeff))])
        groups += [self._factor(f, cap) for f in factors] + den_groups
        out: list[Piece] = []
        for group in groups:
            if out:
                if _NUMBER_ENDS.search(out[-1].text) and _NUMBER_STARTS.match(group[0].text):
                    # two numbers side by side (2 3^{3/4}) read as one: the printer's \cdot
                    out.append(Piece(r"\cdot", "soft", BINARY))
                else:
                    out.append(Piece("", "soft", 0.0))
            out += group
        return out

    def _factor(self, f: sp.Expr, cap: float) -> list[Piece]:
        """A factor of a product: whole if it fits, else its brackets opened up."""
        tex = self._parenthesized(f)
        if self.width(tex) <= cap:
            return [self._atom(tex)]
        if f.is_Add:
            return self._bracketed(f, cap)
        if isinstance(f, PositiveCubicRoot):
            return self._cubic_root(f, cap)
        if f.is_Pow:
            base, e = f.as_base_exp()
            if base.is_Add or base.is_Mul or isinstance(base, (sp.Sum, sp.Function)):
                return self._bracketed(base, cap, rf"^{{{self._tex(e)}}}")
        if isinstance(f, sp.Sum) and len(f.limits) == 1:
            var, lo, hi = f.limits[0]
            head = rf"\sum_{{{self._tex(sp.Eq(var, lo))}}}^{{{self._tex(hi)}}}"
            return [Piece(head, "head", self.width(head))] + self._bracketed(f.function, cap)
        if isinstance(f, sp.Function) and len(f.args) == 1:
            head = self._function_head(f)
            if head is not None:
                return [Piece(head, "head", self.width(head))] + self._bracketed(f.args[0], cap)
        return [self._atom(tex)]

    def _function_head(self, f: sp.Function) -> str | None:
        """How the printer names ``f`` (``\\sin``, ``\\operatorname{asin}``), if it prints
        as name-then-argument."""
        dummy = sp.Symbol("vmelasticdummy")
        tex = self._tex(f.func(dummy))
        for tail in (r"{\left(vmelasticdummy \right)}", r"\left(vmelasticdummy \right)"):
            if tex.endswith(tail) and "vmelasticdummy" not in tex[:-len(tail)]:
                return tex[:-len(tail)]
        return None

    # -- packing ---------------------------------------------------------------------------
    def pack(self, pieces: list[Piece], first: float, rest: float) -> list[str]:
        """Greedy fill of ``pieces`` into lines, breaking only before an operator."""
        segments: list[list[Piece]] = [[]]
        for p in pieces:
            if p.kind in ("op", "soft"):
                segments.append([])
            segments[-1].append(p)
        lines: list[list[str]] = [[]]
        used = [0.0]
        stack = 0  # brackets open at the current position
        fresh = True  # nothing typeset on the current line yet
        for seg in segments:
            seg_width = sum(p.width for p in seg)
            cap = first if len(lines) == 1 else rest
            breaking = not fresh and used[-1] + seg_width + stack * NULL_DELIMITER > cap
            if breaking:
                if stack:
                    lines[-1].append(r"\right." * stack)
                lines.append([r"\left." * stack] if stack else [])
                used.append(stack * NULL_DELIMITER)
                fresh = True
            for p in seg:
                if p.kind == "soft":
                    if not breaking:
                        if p.text:
                            lines[-1].append(p.text)
                            used[-1] += p.width
                        continue  # juxtaposition, or \cdot between numbers
                    p = Piece(SOFT, "op", BINARY)
                # an operator opening a line keeps its binary spacing with an empty atom
                lines[-1].append(("{}" if fresh and p.kind == "op" else "") + p.text)
                used[-1] += p.width
                stack += (p.kind == "open") - (p.kind == "close")
                fresh = False
        return [" ".join(parts) for parts in lines]

    def lines(self, expr: sp.Expr, first: float, rest: float) -> list[str]:
        return self.pack(self.pieces(expr, ATOM * rest), first, rest)

    # -- equations -------------------------------------------------------------------------
    def piecewise(self, pw: sp.Piecewise, cap: float) -> str:
        """``cases``: each branch beside its condition if all fit, else each condition on a
        row of its own above its branch, the branch broken to the full width."""
        conds = [r"\text{otherwise}" if ec.cond == sp.true
                 else rf"\text{{for}}\: {self._tex(ec.cond)}" for ec in pw.args]
        texs = [self._tex(ec.expr) for ec in pw.args]
        room = cap - max(self.width(c) for c in conds) - 2 * INDENT
        if all(self.width(t) <= room for t in texs):
            rows = [f"{t} & {c}" for t, c in zip(texs, conds, strict=True)]
        else:
            rows = []
            for ec, tex, cond in zip(pw.args, texs, conds, strict=True):
                rows.append(f"{cond}:")
                width = cap - 2 * INDENT
                if self.width(tex) <= width:
                    rows.append(rf"\quad {tex}")
                    continue
                body = r"\\ &\quad ".join(self.lines(ec.expr, width, width - INDENT))
                rows.append(rf"\quad \begin{{aligned}}[t] &{body} \end{{aligned}}")
        return r"\begin{cases} " + r" \\ ".join(rows) + r" \end{cases}"

    def rows(self, lhs: str, rhs: sp.Expr, condition: str = "") -> list[str]:
        """The display's rows: one formula that fits the column, or the rows of an aligned
        display (``&`` marks the alignment point), each within the column."""
        cond = rf"\qquad ({condition})" if condition else ""
        one = f"{lhs} = {self._tex(rhs)}"
        if self.width(one + cond) <= self.column:
            return [one + cond]
        lhs_width = self.width(lhs) + RELATION
        if lhs_width <= 0.25 * self.column:
            head, first = [f"{lhs} &= "], self.column - lhs_width
            rest = first - INDENT
        else:
            head, first = [f"&{lhs} = {{}}", r"&\quad "], self.column - INDENT
            rest = first
        if isinstance(rhs, sp.Piecewise):
            lines = [self.piecewise(rhs, first)]
        else:
            lines = self.lines(rhs, first, rest)
        rows = head[:-1] + [head[-1] + lines[0]] + [r"&\quad " + line for line in lines[1:]]
        if cond:
            last = rest if len(lines) > 1 else first
            if self.width(lines[-1] + cond) <= last:
                rows[-1] += cond
            else:
                rows.append(r"&" + cond)
        return rows

    @staticmethod
    def body(rows: list[str]) -> str:
        """The body of an equation environment for ``rows``: the formula, or a ``split`` of
        the rows (an aligned one, or several)."""
        if len(rows) == 1 and "&" not in rows[0]:
            return rows[0]
        return "\\begin{split}\n  " + " \\\\\n  ".join(rows) + "\n\\end{split}"

    def equation(self, lhs: str, rhs: sp.Expr, condition: str = "") -> str:
        """The body of an equation environment: one line, or a ``split`` of several."""
        return self.body(self.rows(lhs, rhs, condition))
