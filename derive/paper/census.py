"""The census of the paper's source: its prose cut into sentences, the sentences that state
something checkable, and its references to equations and figures.

A sentence is checkable when it carries a number, a comparison or a claim:

* a number: a digit anywhere in it outside a ``\\cite``, ``\\ref`` or ``\\label``;
* a comparison: one of COMPARISON_WORDS (a direction, a bound, an order) or one of the
  relations <, >, \\geq, \\leq, \\sim, \\approx, \\propto;
* a claim: one of CLAIM_WORDS (a verb or adverb that asserts: shows, implies, yields, holds,
  always, only, exactly, independent, invariant, ...).

tests/paper/test_census.py fails unless each checkable sentence is a row of the claims table
(``coverage.CLAIMS``: decided, with its evidence) or of ``coverage.NOT_CLAIMS`` (why it is not
a claim the package can check: a definition, a plan, a citation of other work), every display
is a row of ``coverage.COVERAGE`` and every reference to an equation or a figure a row of
``coverage.REFERENCES``. The prose runs from ``\\begin{document}`` to the bibliography; titles,
authors, section headings and the bodies of displays are not prose, figure captions are; a
display ends the sentence before it (the text after it is a sentence of its own).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

#: words of a comparison: a direction of change, an order, a bound (matched as word starts)
COMPARISON_WORDS = (
    "more", "less", "larger", "smaller", "higher", "lower", "greater", "fewer", "bigger",
    "increas", "decreas", "rise", "rais", "fall", "drop", "jump", "shift", "upward",
    "downward", "above", "below", "exceed", "soft", "hard", "stiff", "rigidif", "reduc",
    "vanish", "asymmetr", "symmetr", "continu", "discontinu", "bound", "limit", "moderate",
    "small", "large", "best", "better", "insensitive", "sensitive", "sharp", "broad",
)
#: words of a claim: verbs and adverbs that assert (matched as word starts)
CLAIM_WORDS = (
    "show", "find", "found", "impl", "yield", "reproduc", "agree", "hold", "always", "never",
    "only", "exact", "must", "cannot", "invariant", "commut", "independent", "depend",
    "correspond", "reflect", "follow", "determin", "give", "equal", "true", "known",
    "identif", "exhibit", "predict", "approximat", "occur", "reduce", "recover", "coincid",
    "captur", "ensur", "guarantee", "requir", "restrict", "admit", "implies", "proof",
    "result", "lead", "engender", "induc", "trigger", "allow", "due to", "because", "since",
    "thus", "therefore", "hence", "so that", "explicitly", "analogous",
)
_RELATIONS = re.compile(r"(?<![a-z])(<|>|\\geq|\\leq|\\ge\b|\\le\b|\\sim|\\approx|\\propto|"
                        r"\\gg|\\ll)")
_WORDS = re.compile(r"\b(" + "|".join(re.escape(w) for w in COMPARISON_WORDS + CLAIM_WORDS)
                    + r")", re.I)
_NOISE = re.compile(r"\\(?:cite|ref|label|eqref)\{[^}]*\}")
_ABBREVIATIONS = ("Eq", "Eqs", "Fig", "Figs", "e.g", "i.e", "vs", "al", "d.o.f", "h.o.t",
                  "cf", "etc")
#: a reference to a displayed equation or a figure, by number or by \ref
REFERENCE = re.compile(r"\b(Eqs?\.|Fig\.|Fig~|figure)\s*(\\ref\{[^}]*\}|\d+)", re.I)

_DISPLAY = re.compile(r"\\begin\{(align\*?|equation\*?)\}")
_DROPPED = re.compile(r"\\(?:title|author|email|affiliation|date|preprint|section\*?|"
                      r"subsection\*?|subsubsection\*?|label|includegraphics|bibliography)"
                      r"(?:\[[^\]]*\])?\{")
_FIGURE = re.compile(r"\\begin\{(figure\*?)\}")


@dataclass(frozen=True)
class Sentence:
    line: int  # the line its first character is on
    start: int  # offsets in the source
    end: int
    text: str


def _blank(chars: list[str], start: int, end: int) -> None:
    for k in range(start, end):
        if chars[k] != "\n":
            chars[k] = " "


def _group_end(text: str, open_brace: int) -> int:
    """The offset just past the brace group that opens at ``open_brace``."""
    depth, pos = 0, open_brace
    while pos < len(text):
        if text[pos] == "\\":
            pos += 2
            continue
        depth += text[pos] == "{"
        depth -= text[pos] == "}"
        pos += 1
        if depth == 0:
            return pos
    raise ValueError(f"unbalanced braces from offset {open_brace}")


def _prose(source: str) -> tuple[str, list[int]]:
    """The source with everything that is not prose blanked (same offsets), and the offsets
    where a display breaks a sentence."""
    chars = list(re.sub(r"(?<!\\)%[^\n]*", lambda m: " " * len(m.group(0)), source))
    text = "".join(chars)
    begin = text.index("\\begin{document}")
    end = text.find("\\bibliography")
    end = len(text) if end < 0 else end
    _blank(chars, 0, begin)
    _blank(chars, end, len(chars))
    breaks: list[int] = []
    for m in _DISPLAY.finditer(text, begin, end):
        close = text.index(f"\\end{{{m.group(1)}}}", m.end()) + len(f"\\end{{{m.group(1)}}}")
        _blank(chars, m.start(), close)
        breaks.append(m.start())
    for m in _FIGURE.finditer(text, begin, end):
        close = text.index(f"\\end{{{m.group(1)}}}", m.end())
        caption = text.find("\\caption{", m.end(), close)
        keep = (caption + len("\\caption{"), _group_end(text, caption + 8) - 1) \
            if caption >= 0 else (close, close)
        _blank(chars, m.start(), keep[0])
        _blank(chars, keep[1], close + len(f"\\end{{{m.group(1)}}}"))
        breaks += [m.start(), keep[1]]
    for m in _DROPPED.finditer(text, begin, end):
        _blank(chars, m.start(), _group_end(text, m.end() - 1))
    for word in ("\\maketitle", "\\begin{document}", "\\begin{abstract}", "\\end{abstract}",
                 "\\centering"):
        for m in re.finditer(re.escape(word), text):
            _blank(chars, m.start(), m.end())
    breaks += [m.start() for m in re.finditer(r"\n[ \t]*\n", text)]
    return "".join(chars), sorted(breaks)


def sentences(source: str) -> list[Sentence]:
    """Every sentence of the prose, in order."""
    prose, breaks = _prose(source)
    out: list[Sentence] = []
    bounds = [0, *breaks, len(prose)]
    for lo, hi in zip(bounds, bounds[1:], strict=False):
        chunk_start = lo
        for m in re.finditer(r"[.?!](?=\s+[A-Z\\$(])", prose[lo:hi]):
            stop = lo + m.end()
            before = re.search(r"([A-Za-z.~]+)\.$", prose[chunk_start:stop])
            if before and before.group(1).rstrip(".~") in _ABBREVIATIONS:
                continue
            out.extend(_sentence(source, prose, chunk_start, stop))
            chunk_start = stop
        out.extend(_sentence(source, prose, chunk_start, hi))
    return out


def _sentence(source: str, prose: str, start: int, end: int) -> list[Sentence]:
    piece = prose[start:end]
    if not re.search(r"[A-Za-z]{2}", piece):
        return []
    lead = len(piece) - len(piece.lstrip())
    begin = start + lead
    text = " ".join(piece.split())
    return [Sentence(source.count("\n", 0, begin) + 1, begin, end, text)]


def checkable(sentence: Sentence) -> list[str]:
    """Why a sentence is checkable: 'number', 'comparison: <word>', 'claim: <word>' ([] if
    it is none of them)."""
    text = _NOISE.sub(" ", sentence.text)
    why = []
    if re.search(r"\d", text):
        why.append("number")
    if m := _RELATIONS.search(text):
        why.append(f"comparison: {m.group(1)}")
    for m in _WORDS.finditer(text):
        word = m.group(1).lower()
        kind = "comparison" if word in COMPARISON_WORDS else "claim"
        why.append(f"{kind}: {word}")
        break
    return why


def references(source: str) -> list[tuple[int, str]]:
    """Every reference of the prose to an equation or a figure: (line, as printed)."""
    prose, _ = _prose(source)
    return [(prose.count("\n", 0, m.start()) + 1, m.group(0))
            for m in REFERENCE.finditer(prose)]


def located(source_lines: list[str], line: int, words: str, sentence: Sentence,
            offsets: list[int]) -> bool:
    """Whether ``words`` on source line ``line`` lie inside ``sentence``."""
    column = source_lines[line - 1].find(words)
    if column < 0:
        return False
    at = offsets[line - 1] + column
    return sentence.start <= at < sentence.end
