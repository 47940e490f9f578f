"""The paper's equation numbers are the ones TeX Live compiles its source to, and every
equation number the repository prints is one of them, cited for the display it names.

The compile (a few seconds, once per session) needs pdflatex with revtex4-2 and the paper's
source beside the repository; without either the tests that need it skip, unless
VMELASTIC_REQUIRE_TEX=1 (set by .ci/run), where a missing TeX or source is a failure.
"""

from __future__ import annotations

import functools
import os
import re
import subprocess

import pytest

from derive.paper import citations, equation_numbers, numbering
from derive.paper.references import REFERENCES
from tests.conftest import REPO

#: an equation citation as printed in prose: eq. (N), Eq. N, eqs. (N)-(M), eq.~(N), equation (N)
CITATION = re.compile(
    r"\b(?:eqs?\.|equations?)(?:~|\s|\\,)*\(?(\d+)\)?(?:\s*(?:-|–|and|to)\s*\(?(\d+)\)?)?",
    re.I)
#: files whose text is not the package's: the table itself
SKIP = {"derive/paper/equation_numbers.py"}
TEXT = (".md", ".py", ".tex", ".ipynb", ".toml", ".jinja", ".txt", ".cfg", ".rst")
WINDOW = 250  # characters either side of a citation where the display's words must appear
#: the paper's own references as printed (decided by the errata's 'cross_references')
QUOTED = {row[1] for row in REFERENCES}


def _need_tex() -> None:
    missing = []
    if not numbering.tex_available():
        missing.append("TeX Live (pdflatex, revtex4-2)")
    if not numbering.SOURCE.is_file():
        missing.append(f"the paper's source ({numbering.SOURCE})")
    if missing:
        if os.environ.get("VMELASTIC_REQUIRE_TEX") == "1":
            pytest.fail(f"{' and '.join(missing)} not found but VMELASTIC_REQUIRE_TEX=1")
        pytest.skip(f"{' and '.join(missing)} not available")


@pytest.fixture(scope="module")
def compiled():
    _need_tex()
    return numbering.compile_numbers()


def test_the_committed_table_is_what_tex_live_compiles_the_source_to(compiled):
    """Recompiled here: the rows, their numbers and the figures' numbers are the table's
    (python -m derive.paper.numbering --write rewrites it)."""
    assert compiled["sha256"] == equation_numbers.SOURCE_SHA256
    assert compiled["rows"] == equation_numbers.ROWS
    assert compiled["figures"] == equation_numbers.FIGURES
    assert compiled["equations"] == equation_numbers.EQUATIONS
    assert dict(compiled["census"]) == equation_numbers.CENSUS
    assert numbering.render(compiled) == numbering.TABLE.read_text(encoding="utf-8")


def test_the_numbers_the_paper_compiles_to_where_a_reader_checks_them(compiled):
    """The energy precedes the perimeter, and the trailing row of the 2D metric (an empty
    row, numbered) moves every later display by one."""
    assert citations.number("energy") == 3 and citations.number("perimeter") == 4
    assert citations.number("critical_strain") == 12
    assert citations.number("metric_determinant") == 18
    assert citations.number("curved_area") == 21 and citations.number("induced_strain") == 22
    assert citations.number("pentagon_shift") == 25
    assert citations.number("metric_2d_empty_row") == 37
    assert citations.display_numbers(118) == (4,)  # the perimeter's first row is \nonumber
    assert citations.display_numbers(287) == (23,)  # \nonumber after \\ moves to row 2


def test_the_row_parser_splits_at_top_level_line_breaks_only():
    source = (
        "\\begin{align}\n a &= b \\nonumber\\\\\n c &= \\begin{pmatrix} 1 & 0\\\\ 0 & 1"
        "\\end{pmatrix} \\label{x}\\\\\n\\end{align}\n\\begin{equation}\n e = {f \\\\ g}\n"
        "\\end{equation}\n% \\begin{align} x \\end{align}\n")
    rows, figures = numbering.parse(source)
    assert [(r.display, r.index, r.line, r.label, r.numbered) for r in rows] == [
        (1, 0, 2, "", False), (1, 1, 3, "x", True), (1, 2, 4, "", True),
        (5, 0, 6, "", True)]
    assert figures == []


def test_every_name_cites_a_numbered_row_and_eq_formats_ranges():
    for name in citations.NAMES:
        assert citations.number(name) >= 1, name
    assert citations.eq("energy") == "eq. (3)"
    assert citations.eq("energy", "perimeter") == "eqs. (3)-(4)"
    assert citations.eq("energy", "curved_area") == "eqs. (3), (21)"
    with pytest.raises(ValueError, match="no display"):
        citations.number("no_such_display")
    with pytest.raises(ValueError, match="line = 5"):
        citations.display_numbers(5)


def _tracked() -> list[str]:
    try:
        out = subprocess.run(["git", "ls-files"], cwd=REPO, capture_output=True, text=True,
                             check=True).stdout.split()
    except (OSError, subprocess.CalledProcessError):
        out = [p.relative_to(REPO).as_posix() for p in REPO.rglob("*") if p.is_file()
               and not {".venv", ".git", ".cache", "build"} & set(p.parts)]
    return sorted(p for p in out if p.endswith(TEXT) and p not in SKIP)


@functools.cache
def _words(value: int) -> frozenset[str]:
    """What a sentence citing eq. (value) may name: the words of the display's names
    (citations.NAMES, and the names themselves), its label, its coverage row's description."""
    from derive.paper.coverage import COVERAGE

    words: set[str] = set()
    for name in citations.names_of(value):
        words.update(citations.NAMES[name][2])
        words.update({name, name.replace("_", " ")})
    for display, _index, _line, label, number in equation_numbers.ROWS:
        if number == value:
            words.update({label} if label else set())
            words.update(what[:12] for line, what, _keys, _reason in COVERAGE
                         if line == display)
    return frozenset(w.lower() for w in words if w)


def test_every_equation_number_the_repository_prints_is_the_compiled_one_for_its_display():
    """Each "eq. (N)" in a tracked text file (docs, docstrings, paper references, tex
    comments, the generated package, ERRATA.md) is a number of the compiled paper, and the
    text around it names what that display states (citations.NAMES' words). The package's
    own citations are made by citations.eq; this also holds the hand-written ones to it."""
    wrong = []
    for path in _tracked():
        text = (REPO / path).read_text(encoding="utf-8", errors="replace")
        for m in CITATION.finditer(text):
            numbers = [int(g) for g in m.groups() if g]
            if text[m.start() - 1: m.start()] in "\"'" and m.group(0) in QUOTED:
                continue  # one of the paper's own references, quoted as printed
            around = text[max(0, m.start() - WINDOW): m.end() + WINDOW].lower()
            if any(_words(k) and any(w in around for w in _words(k)) for k in numbers):
                continue
            line = text.count("\n", 0, m.start()) + 1
            wrong.append(f"{path}:{line}: {m.group(0)!r}")
    assert not wrong, "\n".join(wrong)
