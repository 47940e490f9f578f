"""The hand-written pages of the documentation site write their mathematics as mathematics:
MyST math spans ($...$ inline, $$...$$ display, rendered by imgmath), not Unicode look-alikes
in the prose. Every page of docs/ is hand-written except the folders the build writes
(docs/api, docs/catalogue, docs/examples), so a new page is covered as soon as it exists.
Nothing here needs a build."""

from __future__ import annotations

import re
import unicodedata
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
DOCS = REPO / "docs"
# the pages the build writes are in folders of their own (docs/_ext/vmdocs.py): a page at the
# top of docs/ is written by hand
PAGES = sorted(path.name for path in DOCS.glob("*.md"))

# characters that are mathematics in this project's prose; typography stays allowed
# (en and em dashes, the ellipsis, arrows between code spans, the degree sign after a number)
MATHS_CHARACTERS = set("ℓ√∂∇∫∑Σ∞∈∉≠≤≥≈≪≫±·×÷−′″‴Āā")


def is_maths(char: str) -> bool:
    """Whether ``char`` is mathematics written in Unicode: a Greek letter, a superscript or
    subscript, a vulgar fraction, a mathematical operator or a mathematical letter."""
    code = ord(char)
    return (char in MATHS_CHARACTERS
            or 0x0370 <= code <= 0x03FF or 0x1F00 <= code <= 0x1FFF  # Greek
            or char in "¹²³" or 0x2070 <= code <= 0x209F  # superscripts and subscripts
            or 0x1D2C <= code <= 0x1D6A  # modifier letters: the transpose's ᵀ
            or 0x00BC <= code <= 0x00BE or 0x2150 <= code <= 0x215F  # ½, ⅓
            or 0x2200 <= code <= 0x22FF or 0x2A00 <= code <= 0x2AFF  # operators
            or 0x1D400 <= code <= 0x1D7FF  # mathematical letters: 𝓡
            or 0x0300 <= code <= 0x036F or 0x20D0 <= code <= 0x20FF)  # combining accents


FENCE = re.compile(r"^ {0,3}(`{3,}|~{3,})")
# "2.9×": a factor, written like a unit after its number, is typography
FACTOR = re.compile(r"(?<=\d)×(?!\s*\d)")


def prose_lines(text: str) -> list[tuple[int, str]]:
    """``text`` without its fenced blocks (code, shell output, directives): the number and the
    text of each other line, fences replaced by blank lines so that paragraphs stay apart."""
    lines, fence = [], None
    for number, line in enumerate(text.splitlines(), start=1):
        match = FENCE.match(line)
        if fence is None and match:
            fence = match.group(1)
            lines.append((number, ""))
        elif fence is not None:
            if line.strip().startswith(fence[0] * len(fence)) and not line.strip().strip(
                    fence[0]):
                fence = None
            lines.append((number, ""))
        else:
            lines.append((number, line))
    return lines


def paragraphs(text: str) -> list[tuple[int, str]]:
    """The paragraphs of ``text`` outside fenced blocks, each with its first line's number."""
    found, current, start = [], [], 0
    for number, line in prose_lines(text) + [(0, "")]:
        if line.strip():
            if not current:
                start = number
            current.append(line)
        elif current:
            found.append((start, "\n".join(current)))
            current = []
    return found


def _closing(text: str, opening: str, start: int) -> int:
    """The index of the first unescaped ``opening`` (the delimiter that closes a math span)
    at or after ``start``, or -1 if the span is never closed."""
    k = start
    while True:
        k = text.find(opening, k)
        if k < 0 or text[k - 1] != "\\":
            return k
        k += 1


def split_spans(paragraph: str) -> tuple[str, list[str], list[str]]:
    """(the prose of ``paragraph`` with its code and math spans blanked out, its math spans,
    the spans left open). Scanned left to right as MyST reads it: a backtick run opens code up
    to the next run of the same length; an unescaped $$ or $ opens math up to the next."""
    prose, maths, unclosed = [], [], []
    k = 0
    while k < len(paragraph):
        char = paragraph[k]
        if char == "\\" and k + 1 < len(paragraph):
            prose.append(paragraph[k:k + 2])
            k += 2
        elif char == "`":
            run = re.match(r"`+", paragraph[k:]).group(0)
            end = re.compile(rf"(?<!`){run}(?!`)").search(paragraph, k + len(run))
            if end is None:  # no closing run: the backticks are text
                prose.append(run)
                k += len(run)
            else:
                prose.append(" ")
                k = end.end()
        elif char == "$":
            opening = "$$" if paragraph.startswith("$$", k) else "$"
            end = _closing(paragraph, opening, k + len(opening))
            if end < 0:
                unclosed.append(paragraph[k:k + 60])
                prose.append(paragraph[k + len(opening):])
                break
            maths.append(paragraph[k + len(opening):end])
            prose.append(" ")
            k = end + len(opening)
        else:
            prose.append(char)
            k += 1
    return "".join(prose), maths, unclosed


def unicode_mathematics(text: str) -> list[str]:
    """Each place in the prose of ``text`` (outside code and math) where mathematics is
    written in Unicode: its line, the characters and the line itself."""
    found = []
    for start, paragraph in paragraphs(text):
        prose, _, _ = split_spans(paragraph)
        for offset, line in enumerate(prose.split("\n")):
            chars = sorted({c for c in FACTOR.sub(" ", line) if is_maths(c)})
            if chars:
                names = ", ".join(f"{c} ({unicodedata.name(c, hex(ord(c)))})" for c in chars)
                found.append(f"line {start + offset}: {names}: {line.strip()}")
    return found


CODE_SPAN = re.compile(r"(?<!`)(`+)(?!`).+?(?<!`)\1(?!`)", re.S)


def unbalanced_dollars(text: str) -> list[str]:
    """Each paragraph of ``text`` with an odd number of unescaped $ outside code, or with a
    math span still open at its end: a stray $ would swallow the text up to the next."""
    found = []
    for start, paragraph in paragraphs(text):
        count = len(re.findall(r"(?<!\\)\$", CODE_SPAN.sub(" ", paragraph)))
        _, _, unclosed = split_spans(paragraph)
        if unclosed or count % 2:
            found.append(f"paragraph at line {start}: {count} $, left open: {unclosed}")
    return found


def test_the_pages_are_found_and_none_is_generated():
    assert {"conventions.md", "quantities.md", "errata.md", "index.md"} <= set(PAGES)
    generated = {"api", "catalogue", "examples"}
    assert not {path.parent.name for path in DOCS.glob("*.md")} & generated


@pytest.mark.parametrize("name", PAGES)
def test_a_hand_written_page_writes_its_mathematics_as_math_spans(name):
    found = unicode_mathematics((DOCS / name).read_text(encoding="utf-8"))
    assert not found, f"docs/{name}: Unicode mathematics outside $...$:\n" + "\n".join(found)


@pytest.mark.parametrize("name", PAGES)
def test_every_paragraph_of_a_page_closes_its_math_spans(name):
    found = unbalanced_dollars((DOCS / name).read_text(encoding="utf-8"))
    assert not found, f"docs/{name}:\n" + "\n".join(found)


# as the pages were written before their mathematics was converted (docs/quantities.md,
# docs/conventions.md), and the same sentences converted
UNICODE_PROSE = [
    "deformation F = F_θ·F_ε, perimeter Σ|Fν_α|",
    "| isoperimetric quotient s0*(n) = P/√A | `isoperimetric_quotient(n)` | symbolic n |",
    "  ½(a − 1)² + (r/2)(s0* ℓ)² max(ε − ε*, 0)², and K = 3ℓ²(1+ε)² − 1",
    "K_paper = 2 K_relaxed + σ,",
    "Cauchy stress σ = (1/A) ∂E/∂F Fᵀ, per unit *current* area.",
    "curvature is 𝓡 = 2K_G. Young's modulus 1/S11, S = B⁻¹",
    "the geodesic polygon has A/Ā = 1 + κ (1/6 − cos(2π/n)/4): larger than flat for n ≤ 6",
    "a $4 \\times 4$ supercell and the jump $K(\\epsilon_*^+)$, but at ε = 0",
]
CONVERTED = [
    "deformation $F = F_\\theta \\cdot F_\\epsilon$, perimeter $\\sum \\lvert F \\nu_\\alpha"
    " \\rvert$",
    "| isoperimetric quotient $s_0^*(n) = P/\\sqrt{A}$ | `isoperimetric_quotient(n)` |",
    "$$\nK_{\\mathrm{paper}} = 2 K_{\\mathrm{relaxed}} + \\sigma,\n$$",
    "speed-up 2.9×, 1.44×; the zero sum `Σ cos ψ` in code; 36° to 40°; Lees–Edwards, 3–5",
    "```python\nsigma = 0.5  # σ, ε → −1\n```",
    "a price of \\$5 and `$VMELASTIC_CACHE`",
]


@pytest.mark.parametrize("text", UNICODE_PROSE)
def test_unicode_mathematics_in_the_prose_is_found(text):
    assert unicode_mathematics(text)


@pytest.mark.parametrize("text", CONVERTED)
def test_math_spans_code_and_typography_pass(text):
    assert unicode_mathematics(text) == []
    assert unbalanced_dollars(text) == []


@pytest.mark.parametrize("text", [
    "the strain $\\epsilon$ and a stray $ that opens a span\n\nnext paragraph $x$",
    "$$\nE = \\frac{1}{2}\n",
    "one $ and `code with $` and two $$",
])
def test_a_stray_dollar_is_found(text):
    assert unbalanced_dollars(text)
