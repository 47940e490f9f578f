"""Width of typeset math, estimated from its LaTeX source without running TeX.

The line breaker (layout.py) needs to know how wide a piece of an equation will be in a
two-column revtex page. Running TeX for each candidate line would make ``make derive`` depend on
a TeX installation, so the width is estimated here from the source, in points at 10 pt
(Computer Modern math, display style): glyph widths from the cmmi10/cmr10/cmsy10 metrics,
rounded up, the medium and thick spaces TeX puts around binary operators and relations, and the
script size for super- and subscripts. The estimate errs wide. tests/emit/test_tex.py compiles the
demo manuscript and fails on any overfull box, so an estimate that errs narrow is caught there.
"""

from __future__ import annotations

import re

# glyph widths (pt at 10 pt), rounded up from the TFM metrics
LETTER = 5.8      # math italic lower case (cmmi10: x 5.7, m 8.8, i 3.4; mean weighted up)
CAPITAL = 8.2     # math italic capitals (cmmi10: A 7.5, K 8.5, N 8.0, M 9.7)
DIGIT = 5.0       # cmr10 digits
BINARY = 7.8 + 2 * 2.23   # + - \cdot with \medmuskip either side
RELATION = 7.8 + 2 * 2.78  # = > < \geq with \thickmuskip either side
DELIMITER = 3.9   # ( ) [ ] at normal size; \left( grows, so this is a floor
NULL_DELIMITER = 1.2
SCRIPT = 0.75     # superscripts and subscripts (7 pt in a 10 pt formula), plus kerning

COMMANDS = {
    "pi": 5.8, "alpha": 6.4, "beta": 5.7, "gamma": 5.2, "epsilon": 4.1, "varphi": 6.0,
    "theta": 4.7, "kappa": 5.8, "ell": 4.2, "Delta": 8.4, "partial": 5.8, "infty": 10.0,
    "cdot": BINARY, "geq": RELATION, "leq": RELATION, "in": RELATION, "quad": 10.0,
    "qquad": 20.0, ",": 1.7, ":": 2.2, ";": 2.8, " ": 3.4, "!": -1.7, "sum": 14.5,
    "det": 14.0, "min": 16.5, "mathbb": 7.2, "bar": 0.0, "mathcal": 0.0,
}
OPERATOR_NAMES = {"sin", "cos", "tan", "cot", "sec", "csc", "sinh", "cosh", "tanh", "log",
                  "exp", "asin", "acos", "atan", "asinh", "acosh", "atanh"}
OPERATOR_LETTER = 4.6  # upright letters of \sin etc.
TEXT_LETTER = 5.0
GROUPING = {"mathrm", "mathit", "operatorname", "text", "mathbf"}
ZERO_ARGUMENT = {"label", "vphantom", "phantom"}


class _Reader:
    def __init__(self, source: str, macros: dict[str, str]):
        self.s = source
        self.i = 0
        self.macros = macros

    def done(self) -> bool:
        return self.i >= len(self.s)

    def group(self) -> str:
        """The next argument: a braced group or a single token."""
        self.skip_space()
        if self.done():
            return ""
        if self.s[self.i] == "{":
            depth, start = 0, self.i
            while self.i < len(self.s):
                c = self.s[self.i]
                if c == "\\":
                    self.i += 2
                    continue
                depth += c == "{"
                depth -= c == "}"
                self.i += 1
                if depth == 0:
                    return self.s[start + 1:self.i - 1]
            raise ValueError(f"unbalanced braces in {self.s!r}")
        if self.s[self.i] == "\\":
            return self.command_token()
        self.i += 1
        return self.s[self.i - 1]

    def command_token(self) -> str:
        m = re.compile(r"\\([A-Za-z]+|.)").match(self.s, self.i)
        self.i = m.end()
        return m.group(0)

    def skip_space(self) -> None:
        while not self.done() and self.s[self.i] == " ":
            self.i += 1


def width(source: str, macros: dict[str, str] | None = None) -> float:
    """Estimated width in pt of ``source`` typeset as display math at 10 pt.

    ``macros`` maps macro names (without backslash) to their definitions, as in tex/macros.tex.
    """
    return _width(source, macros or {}, previous_operand=False)


def _width(source: str, macros: dict[str, str], previous_operand: bool) -> float:
    rd = _Reader(source, macros)
    total = 0.0
    operand = previous_operand  # whether a + or - here is binary (has a left operand)
    while True:
        rd.skip_space()
        if rd.done():
            return total
        c = rd.s[rd.i]
        if c == "\\":
            token = rd.command_token()
            name = token[1:]
            if name in macros:
                total += _width(macros[name], macros, operand)
                operand = True
            elif name == "frac":
                num, den = rd.group(), rd.group()
                total += max(width(num, macros), width(den, macros)) + 2 * NULL_DELIMITER
                operand = True
            elif name == "sqrt":
                rd.skip_space()
                index = 0.0
                if not rd.done() and rd.s[rd.i] == "[":
                    end = rd.s.index("]", rd.i)
                    index = SCRIPT * width(rd.s[rd.i + 1:end], macros)
                    rd.i = end + 1
                total += 8.4 + max(index - 4.0, 0.0) + width(rd.group(), macros)
                operand = True
            elif name in ("left", "right", "bigl", "bigr", "Bigl", "Bigr"):
                delim = rd.group()
                total += NULL_DELIMITER if delim == "." else DELIMITER + 1.0
                operand = name in ("right", "bigr", "Bigr")
            elif name in OPERATOR_NAMES:
                total += OPERATOR_LETTER * len(name) + 1.7
                operand = True
            elif name in GROUPING:
                text = rd.group()
                if name in ("text", "operatorname", "mathrm"):
                    total += TEXT_LETTER * len(re.sub(r"\\.|[{}]", "", text))
                else:
                    total += width(text, macros)
                operand = True
            elif name in ZERO_ARGUMENT:
                rd.group()
            elif name in ("begin", "end"):
                rd.group()
                if not rd.done() and rd.s[rd.i] == "[":
                    rd.i = rd.s.index("]", rd.i) + 1
            elif name == "\\":
                total += 0.0
            else:
                w = COMMANDS.get(name, LETTER)
                total += w
                operand = name not in ("cdot", "geq", "leq", "in", ",", ":", ";", " ", "quad",
                                       "qquad")
        elif c in "^_":
            rd.i += 1
            total += SCRIPT * width(rd.group(), macros)
        elif c == "{":
            inner = rd.group()
            total += _width(inner, macros, operand)
            operand = operand or bool(inner.strip())
        elif c in "+-":
            rd.i += 1
            total += BINARY if operand else 7.8
            operand = False
        elif c in "=<>":
            rd.i += 1
            total += RELATION
            operand = False
        elif c in "()[]|":
            rd.i += 1
            total += DELIMITER if c != "|" else 2.8
            operand = c in ")]|"
        elif c == ",":
            rd.i += 1
            total += 2.8 + 1.7
            operand = False
        elif c == "&":
            rd.i += 1
        elif c.isdigit() or c == ".":
            rd.i += 1
            total += DIGIT if c != "." else 2.8
            operand = True
        else:
            rd.i += 1
            total += CAPITAL if c.isupper() else LETTER
            operand = True
