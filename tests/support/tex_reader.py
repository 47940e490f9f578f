"""Read an emitted equation file back into SymPy, with SymPy's own LaTeX parser.

The equation files are written for TeX, not for a parser: notation macros, line breaks of a
``split``, brackets closed with ``\\right.`` at a break, ``cases``, the vmelastic-specific
``\\operatorname{root}_{+}[...]``. This module undoes only that layout and notation (a textual
rewrite, no mathematics), then hands each expression to ``sympy.parsing.latex.parse_latex``
(the ANTLR backend). tests/emit/test_tex.py compares what it reads with the expression the file
was printed from.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import antlr4
import sympy as sp
from antlr4.atn.PredictionMode import PredictionMode
from sympy.parsing.latex import _parse_latex_antlr, parse_latex
from sympy.parsing.latex._parse_latex_antlr import (
    LaTeXLexer,
    LaTeXParser,
    MathErrorListener,
    convert_relation,
)

from derive.core.registry import quantity_notation
from derive.core.symbols import ARGUMENTS


class _SymPyWithPlainNumbers:
    """``sympy`` as the parser's conversion sees it, except ``Number(text)``: the conversion
    turns every number token into ``sympy.Number(text)``, which runs SymPy's whole expression
    parser (half a millisecond a token, a third of the reading time). A token is digits, with
    a point and an exponent for a float: Integer(text) and Float(text) give the same number,
    at the same precision."""

    def __getattr__(self, name):
        return getattr(sp, name)

    @staticmethod
    def Number(text):  # noqa: N802 - the name the conversion calls
        if isinstance(text, str):
            return sp.Integer(text) if text.isdigit() else sp.Float(text)
        return sp.Number(text)


_parse_latex_antlr.sympy = _SymPyWithPlainNumbers()

ARGUMENT_MACROS = {x.macro: x.name for x in ARGUMENTS.values()}
QUANTITY_MACROS = {macro: name for name, (_, macro) in quantity_notation().items() if macro}
FUNCTIONS = {r"\operatorname{asin}": r"\arcsin", r"\operatorname{acos}": r"\arccos",
             r"\operatorname{atan}": r"\arctan", r"\operatorname{asinh}": r"\arsinh",
             r"\operatorname{acosh}": r"\arcosh", r"\operatorname{atanh}": r"\artanh"}


def _letters(index: int) -> str:
    """The index-th symbol name the parser keeps whole inside \\mathit: capitals only (a
    lower-case d followed by a letter reads as a differential)."""
    out = ""
    while True:
        index, k = divmod(index, 26)
        out = chr(ord("A") + k) + out
        if index == 0:
            return "VM" + out
        index -= 1


@dataclass
class Reading:
    """What an equation file says: a plain expression, or branches of a piecewise one."""

    branches: list[tuple[sp.Expr, sp.Basic]] = field(default_factory=list)  # (expr, cond)
    names: dict[str, str] = field(default_factory=dict)  # what a parser name stands for
    symbols: dict[str, str] = field(default_factory=dict)  # parser name -> our symbol name
    calls: dict[str, str] = field(default_factory=dict)  # parser name -> quantity name
    roots: dict[str, sp.Expr] = field(default_factory=dict)  # name -> its cubic in x
    derivatives: dict[str, tuple[str, int]] = field(default_factory=dict)
    piecewise: dict[str, sp.Piecewise] = field(default_factory=dict)  # cases inside an expr
    lhs: str = ""  # the left-hand side as written (a quantity's name, or an equation's side)


def parse(tex: str) -> sp.Basic:
    """SymPy's LaTeX parser (its grammar and its conversion to SymPy), in ANTLR's two-stage
    mode: the fast SLL prediction first, the full LL one (``parse_latex`` itself) only if SLL
    reports a syntax error. Where SLL succeeds the two give the same tree; it is 4-5 times
    faster on the long equations."""
    text = tex.strip()
    lexer = LaTeXLexer(antlr4.InputStream(text))
    lexer.removeErrorListeners()
    parser = LaTeXParser(antlr4.CommonTokenStream(lexer))
    parser.removeErrorListeners()
    parser.addErrorListener(MathErrorListener(text))
    parser._interp.predictionMode = PredictionMode.SLL
    try:
        return convert_relation(parser.math().relation())
    except Exception:  # noqa: BLE001 - SLL's syntax error: retry in full LL
        return parse_latex(text)


def _matching(text: str, start: int, opening: str = "(", closing: str = ")") -> int:
    r"""Index just past the \right<closing> that matches the \left<opening> at ``start``."""
    depth, i = 0, start
    pattern = re.compile(r"\\left\s*\\?[(\[.{|]|\\right\s*\\?[)\].}|]")
    for m in pattern.finditer(text, start):
        token = m.group(0)
        depth += 1 if token.startswith(r"\left") else -1
        if depth == 0:
            return m.end()
        i = m.end()
    raise ValueError(f"unbalanced \\left/\\right in {text[start:start + 80]!r}... {i}")


def _split_top(text: str, sep: str) -> list[str]:
    """``text`` split at ``sep`` outside braces, brackets and environments."""
    out, depth, last, i = [], 0, 0, 0
    while i < len(text):
        if text.startswith(r"\begin{", i):
            depth += 1
        elif text.startswith(r"\end{", i):
            depth -= 1
        elif text.startswith(r"\left", i):
            depth += 1
            i += 5
            continue
        elif text.startswith(r"\right", i):
            depth -= 1
            i += 6
            continue
        elif text[i] == "\\" and not text.startswith(sep, i):
            i += 2
            continue
        elif text[i] == "{":
            depth += 1
        elif text[i] == "}":
            depth -= 1
        if depth == 0 and text.startswith(sep, i):
            out.append(text[last:i])
            i += len(sep)
            last = i
            continue
        i += 1
    out.append(text[last:])
    return out


class Reader:
    def __init__(self, opaque: dict[str, str] | None = None) -> None:
        self.reading = Reading()
        #: LaTeX of symbols that name something without a formula (theta_{p = s_0}) -> name
        self.opaque = opaque or {}

    def key(self, meaning: str) -> str:
        """The parser name for ``meaning`` (the same name each time it is asked)."""
        for k, v in self.reading.names.items():
            if v == meaning:
                return k
        k = _letters(len(self.reading.names))
        self.reading.names[k] = meaning
        return k

    # -- textual undoing of layout and notation ------------------------------------------
    def _plain(self, tex: str) -> str:
        tex = self._nested_cases(tex)
        tex = re.sub(r"\\begin\{aligned\}(\[t\])?|\\end\{aligned\}", " ", tex)
        tex = re.sub(r"\\\\", " ", tex)
        tex = tex.replace("&", " ").replace(r"\quad", " ").replace("{}", " ")
        tex = tex.replace(r"\left.", " ").replace(r"\right.", " ")
        # the parser's |x|, braced: it pairs bars of |a| b |c| as |a |b| c| otherwise
        tex = tex.replace(r"\left|", "{|").replace(r"\right|", "|}")
        # and it reads \pi (a + b) as a function pi applied to a + b
        tex = re.sub(r"\\pi(?![a-zA-Z])", r"{\\pi}", tex)
        tex = self._atan2(tex)
        for name, replacement in FUNCTIONS.items():
            tex = tex.replace(name, replacement)
        for text, name in self.opaque.items():
            # a plain name (a) only as a whole token, not the a of \frac
            pattern = (rf"(?<![\\A-Za-z]){re.escape(text)}(?![A-Za-z])" if text.isalnum()
                       else re.escape(text))
            if re.search(pattern, tex):
                key = self.key(f"symbol {name}")
                self.reading.symbols[key] = name
                tex = re.sub(pattern, lambda _m, k=key: rf"\mathit{{{k}}}", tex)
        tex = self._roots(tex)
        tex = self._derivatives(tex)
        tex = self._calls(tex)
        tex = re.sub(r"\\(vm[a-z]+)(?![a-z])", self._macro, tex)
        if "E_{0}" in tex:
            key = self.key("symbol E_0")
            tex = tex.replace("E_{0}", rf"\mathit{{{key}}}")
            self.reading.symbols[key] = "E_0"
        return tex

    def _macro(self, m: re.Match) -> str:
        macro = m.group(1)
        if macro in ARGUMENT_MACROS:
            name = ARGUMENT_MACROS[macro]
        elif macro in QUANTITY_MACROS:  # a quantity standing alone (alpha in a display)
            name = QUANTITY_MACROS[macro]
        else:
            raise ValueError(f"unknown macro \\{macro}")
        key = self.key(f"symbol {name}")
        self.reading.symbols[key] = name
        return rf"\mathit{{{key}}}"

    def _calls(self, tex: str) -> str:
        r"""\vmquantity\left(args\right) -> one symbol per call (a reference to a quantity)."""
        while True:
            m = next((m for m in re.finditer(r"\\(vm[a-z]+)\\left\(", tex)
                      if m.group(1) in QUANTITY_MACROS), None)
            if m is None:
                return tex
            end = _matching(tex, m.start(0) + len(m.group(1)) + 1)
            quantity = QUANTITY_MACROS[m.group(1)]
            key = self.key(f"call {quantity}")
            self.reading.calls[key] = quantity
            tex = tex[:m.start()] + rf" \mathit{{{key}}} " + tex[end:]

    def _nested_cases(self, tex: str) -> str:
        """A cases environment inside an expression -> a symbol, its branches read alone."""
        while r"\begin{cases}" in tex:
            start = tex.index(r"\begin{cases}")
            depth, i = 0, start
            for m in re.finditer(r"\\(begin|end)\{cases\}", tex[start:]):
                depth += 1 if m.group(1) == "begin" else -1
                if depth == 0:
                    i = start + m.end()
                    break
            key = self.key(f"cases {len(self.reading.piecewise)}")
            self.reading.piecewise[key] = sp.Piecewise(*self._rows(tex[start:i]))
            tex = tex[:start] + rf" \mathit{{{key}}} " + tex[i:]
        return tex

    def _atan2(self, tex: str) -> str:
        r"""\operatorname{atan2}\left(Y, X\right) -> 2 \arctan(Y/(\sqrt{X^2 + Y^2} + X)): the
        half-angle identity, exact in every quadrant (the parser knows no atan2) except on the
        cut X < 0, Y = 0, where no random point falls."""
        head = r"\operatorname{atan2}"
        while head in tex:
            start = tex.index(head)
            open_at = tex.index(r"\left(", start)
            end = _matching(tex, open_at)
            inner = tex[open_at + len(r"\left("):end - len(r"\right)")]
            y, x = _split_top(inner, ",")
            norm = rf"\sqrt{{\left({x}\right)^{{2}} + \left({y}\right)^{{2}}}}"
            # in parentheses: "2 atan2" would read as 22 arctan
            tex = (tex[:start] + rf"\left(2 \arctan\left(\frac{{{y}}}{{{norm} + "
                   rf"\left({x}\right)}}\right)\right)" + tex[end:])
        return tex

    def _roots(self, tex: str) -> str:
        r"""\operatorname{root}_{+}\left[P\right] -> a symbol; P is read on its own."""
        head = r"\operatorname{root}_{+}"
        while head in tex:
            start = tex.index(head)
            open_at = tex.index(r"\left[", start)
            end = _matching(tex, open_at, "[", "]")
            poly_tex = tex[open_at + len(r"\left["):end - len(r"\right]")]
            key = self.key(f"root {len(self.reading.roots)}")
            self.reading.roots[key] = self.parse(poly_tex)
            tex = tex[:start] + rf" \mathit{{{key}}} " + tex[end:]
        return tex

    def _derivatives(self, tex: str) -> str:
        r"""\frac{d^{k}}{d X^{k}} F -> D_X^k F, a symbol times F (kept as structure)."""
        pattern = re.compile(r"\\frac\{(?:d|\\partial)\^\{(\d+)\}\}\{(?:d|\\partial) "
                             r"\\(vm[a-z]+)\^\{\d+\}\}")
        while True:
            m = pattern.search(tex)
            if m is None:
                return tex
            var = ARGUMENT_MACROS[m.group(2)]
            key = self.key(f"derivative {var}")
            self.reading.derivatives[key] = (var, int(m.group(1)))
            tex = tex[:m.start()] + rf"\mathit{{{key}}}^{{{m.group(1)}}}" + tex[m.end():]

    @staticmethod
    def _group_functions(tex: str) -> str:
        r"""Brace each function application, \cos{\left(x\right)} -> {\cos{...}}: the
        parser otherwise reads \cos(x) \times y as cos(x y)."""
        head = re.compile(r"\\(sin|cos|tan|cot|sinh|cosh|tanh|arcsin|arccos|arctan|arsinh|"
                          r"arcosh|artanh|log)(?![a-z])(\^\{[^{}]*\})?\s*(\{)?\s*(?=\\left\()")
        out, i = [], 0
        while True:
            m = head.search(tex, i)
            if m is None:
                return "".join(out) + tex[i:]
            end = _matching(tex, m.end())
            if m.group(3):
                end = tex.index("}", end) + 1
            inner = Reader._group_functions(tex[m.end():end])
            out.append(tex[i:m.start()] + "{" + tex[m.start():m.end()] + inner + "}")
            i = end

    def parse(self, tex: str) -> sp.Expr:
        # the parser reads \pi as a symbol named pi, and e (SymPy prints exp(x) as e^{x}) as
        # a symbol named e; no notation of ours is named either way
        plain = self._group_functions(self._plain(tex))
        return parse(plain).xreplace({sp.Symbol("pi"): sp.pi, sp.Symbol("e"): sp.E})

    # -- the file --------------------------------------------------------------------------
    def read(self, source: str) -> Reading:
        if r"\begin{align}" in source:  # rows a page may break between, label on the last
            body = source.split(r"\begin{align}", 1)[1].rsplit(r"\end{align}", 1)[0]
            body = re.sub(r"\\label\{[^}]*\}|\\notag", " ", body)
        else:
            body = source.split(r"\label{", 1)[1].split("}", 1)[1]
            body = body.rsplit(r"\end{equation}", 1)[0]
        body = re.sub(r"\\begin\{split\}|\\end\{split\}", " ", body)
        body = re.sub(r"\\qquad \(.*\)\s*$", " ", body.strip(), flags=re.S)  # (n = 6)
        body = re.sub(r"\\\\\s*&\s*$", " ", body.strip())
        sides = _split_top(body, "=")
        lhs, rhs = sides[0], "=".join(sides[1:])
        self.reading.lhs = lhs
        rhs = re.sub(r"^(\s|\{\}|\\\\|&|\\quad)*", "", rhs)
        if rhs.startswith(r"\begin{cases}") and rhs.rstrip().endswith(r"\end{cases}") \
                and rhs.count(r"\begin{cases}") == 1:
            self._cases(rhs)
        else:
            self.reading.branches.append((self.parse(rhs), sp.true))
        return self.reading

    def _cases(self, rhs: str) -> None:
        self.reading.branches.extend(self._rows(rhs))

    def _rows(self, rhs: str) -> list[tuple[sp.Basic, sp.Basic]]:
        inner = rhs[rhs.index(r"\begin{cases}") + len(r"\begin{cases}"):
                    rhs.rindex(r"\end{cases}")]
        rows = [r.strip() for r in _split_top(inner, r"\\")]
        out = []
        pending = None
        for row in rows:
            if pending is None and row.endswith(":") and row.startswith(r"\text"):
                pending = row[:-1]  # stacked layout: the condition, its branch next
                continue
            if pending is not None:
                expr_tex, cond_tex = row, pending
                pending = None
            else:
                expr_tex, cond_tex = _split_top(row, "&")[:2]
            cond_tex = cond_tex.strip()
            if cond_tex == r"\text{otherwise}":
                cond = sp.true
            else:
                cond = self.parse(cond_tex.replace(r"\text{for}\:", ""))
            out.append((self.parse(expr_tex), cond))
        return out


def read(source: str, opaque: dict[str, str] | None = None) -> Reading:
    return Reader(opaque).read(source)
