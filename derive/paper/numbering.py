"""The paper's equation and figure numbers, as TeX Live compiles its source.

The numbers are read from the compiled document, not counted by hand: a copy of the source is
compiled (revtex4-2, as the source asks) with a ``\\label`` injected into every display row that
amsmath numbers (every row of an ``align`` without ``\\nonumber``/``\\notag``, the empty row that
a trailing ``\\\\`` makes included, and every ``equation``) and one into every figure, and the
numbers are read back from the ``.aux`` file. A row that carries the paper's own ``\\label``
keeps it (amsmath allows one label a row) and is read by that label. The parse of the rows is
itself checked by the compile: the numbered rows must come out 1, 2, 3, ... in source order and
their count must be the final value of the equation counter, which the injected preamble writes
to the log.

Packages that change only fonts or emphasis (``bbm``, ``newtxmath``, ``ulem``) are stubbed with
empty files where TeX Live lacks them, and ``\\includegraphics`` is a no-op (the source's figures
name no file); neither changes a number.

``python -m derive.paper.numbering --write`` compiles the source and writes the table
(``derive/paper/equation_numbers.py``); ``tests/paper/test_numbering.py`` compiles it again and
compares.
"""

from __future__ import annotations

import hashlib
import os
import re
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

from . import ROOT

SOURCE = ROOT.parent / "shared" / "paper" / "finite-elasticity-vertex-model.tex"
TABLE = Path(__file__).with_name("equation_numbers.py")

#: packages that change fonts or emphasis only: stubbed where TeX Live lacks them
STUBBABLE = ("bbm", "newtxmath", "ulem")
DISPLAYS = ("align", "align*", "equation", "equation*")
FIGURES = ("figure", "figure*")
_BEGIN = re.compile(r"\\begin\{(" + "|".join(re.escape(e) for e in DISPLAYS + FIGURES) + r")\}")
_LABEL = re.compile(r"\\label\{([^}]*)\}")
_NONUMBER = re.compile(r"\\(?:nonumber|notag)(?![A-Za-z])")


@dataclass(frozen=True)
class Row:
    """One row of a display: the line of the display's ``\\begin``, the line its own text
    starts on, the paper's label in it (or ""), whether amsmath numbers it, and the offset in
    the source where a label is injected (the row's end)."""

    display: int
    index: int  # 0, 1, ... within the display
    line: int
    label: str
    numbered: bool
    end: int


@dataclass(frozen=True)
class Figure:
    line: int
    label: str  # the paper's (or "")
    end: int  # offset of its \end{figure}


def _strip_comments(text: str) -> str:
    """The source with every comment blanked (same length, so offsets and lines stay)."""
    return re.sub(r"(?<!\\)%[^\n]*", lambda m: " " * len(m.group(0)), text)


def _line_of(text: str, offset: int) -> int:
    return text.count("\n", 0, offset) + 1


def _matching_end(text: str, name: str, start: int) -> int:
    """Offset of the ``\\end{name}`` that closes the environment whose body starts at
    ``start``."""
    depth, pos = 1, start
    pattern = re.compile(r"\\(begin|end)\{" + re.escape(name) + r"\}")
    while depth:
        m = pattern.search(text, pos)
        if m is None:
            raise ValueError(f"\\begin{{{name}}} at line {_line_of(text, start)} is never closed")
        depth += 1 if m.group(1) == "begin" else -1
        pos = m.end()
    return m.start()


def _rows(text: str, display: int, body_start: int, body_end: int, env: str) -> list[Row]:
    """The rows of a display: split at each ``\\\\`` outside braces and nested environments."""
    bounds, depth, nest, pos = [], 0, 0, body_start
    row_start = body_start
    while pos < body_end:
        ch = text[pos]
        if ch == "\\":
            if text.startswith("\\\\", pos) and depth == 0 and nest == 0:
                bounds.append((row_start, pos))
                pos += 2
                row_start = pos
                continue
            m = re.compile(r"\\(begin|end)\{[^}]*\}").match(text, pos)
            if m:
                nest += 1 if m.group(1) == "begin" else -1
                pos = m.end()
                continue
            pos += 2  # an escaped character (\{, \}, \%)
            continue
        depth += ch == "{"
        depth -= ch == "}"
        pos += 1
    bounds.append((row_start, body_end))
    rows = []
    for index, (start, end) in enumerate(bounds):
        chunk = text[start:end]
        lead = len(chunk) - len(chunk.lstrip())
        line = _line_of(text, start + lead) if chunk.strip() else _line_of(text, end)
        labels = _LABEL.findall(chunk)
        if len(labels) > 1:
            raise ValueError(f"the row at line {line} has {len(labels)} labels")
        numbered = not env.endswith("*") and not _NONUMBER.search(chunk)
        rows.append(Row(display, index, line, labels[0] if labels else "", numbered, end))
    if env.startswith("equation") and len(rows) != 1:
        raise ValueError(f"the equation at line {display} has {len(rows)} rows")
    return rows


def parse(source: str) -> tuple[list[Row], list[Figure]]:
    """Every display row and every figure of the source, in order."""
    text = _strip_comments(source)
    rows: list[Row] = []
    figures: list[Figure] = []
    pos = 0
    while m := _BEGIN.search(text, pos):
        env = m.group(1)
        end = _matching_end(text, env, m.end())
        line = _line_of(text, m.start())
        if env in FIGURES:
            labels = _LABEL.findall(text[m.end():end])
            figures.append(Figure(line, labels[0] if labels else "", end))
        else:
            rows.extend(_rows(text, line, m.end(), end, env))
        pos = end
    return rows, figures


def _injected(source: str, rows: list[Row], figures: list[Figure]) -> str:
    """The source with a label in each numbered row that has none and in each figure, the
    stubs' hooks before ``\\begin{document}``."""
    inserts = [(row.end, f"\\label{{vm:row:{row.display}:{row.index}}}") for row in rows
               if row.numbered and not row.label]
    inserts += [(fig.end, f"\\label{{vm:fig:{fig.line}}}") for fig in figures]
    out = source
    for offset, text in sorted(inserts, reverse=True):
        out = out[:offset] + text + out[offset:]
    hook = ("\\makeatletter\\AtBeginDocument{\\renewcommand\\includegraphics[2][]{}}"
            "\\AtEndDocument{\\typeout{VMELASTIC-EQUATIONS=\\arabic{equation}}"
            "\\typeout{VMELASTIC-FIGURES=\\arabic{figure}}}\\makeatother\n")
    at = out.index("\\begin{document}")
    return out[:at] + hook + out[at:]


def tex_available() -> bool:
    return bool(shutil.which("pdflatex") and shutil.which("kpsewhich")) and subprocess.run(
        ["kpsewhich", "revtex4-2.cls"], capture_output=True, text=True).stdout.strip() != ""


def compile_numbers(source_path: Path = SOURCE) -> dict:
    """Compile the source once and return the table: every row with its number (0 for an
    unnumbered row), every figure with its number, the counters' final values."""
    source = source_path.read_text(encoding="utf-8")
    rows, figures = parse(source)
    with tempfile.TemporaryDirectory(prefix="vmelastic-paper-") as tmp:
        work = Path(tmp)
        for package in STUBBABLE:
            found = subprocess.run(["kpsewhich", f"{package}.sty"], capture_output=True,
                                   text=True).stdout.strip()
            if not found:
                (work / f"{package}.sty").write_text(
                    f"\\ProvidesPackage{{{package}}}[stub: fonts or emphasis only]\n")
        (work / "paper.tex").write_text(_injected(source, rows, figures), encoding="utf-8")
        proc = subprocess.run(
            ["pdflatex", "-interaction=nonstopmode", "-draftmode", "-no-shell-escape",
             "paper.tex"], cwd=work, capture_output=True, text=True, timeout=300,
            env={**os.environ, "HOME": tmp, "max_print_line": "100000"})
        log = (work / "paper.log").read_text(errors="replace")
        errors = [m.group(0) for m in re.finditer(r"^! .*$", log, flags=re.M)]
        if errors or "VMELASTIC-EQUATIONS=" not in log:
            raise RuntimeError(f"the paper's source does not compile (exit {proc.returncode}): "
                               f"{errors[:5]}\n{log[-2000:]}")
        aux = (work / "paper.aux").read_text(errors="replace")
    labels = {m.group(1): m.group(2) for m in re.finditer(
        r"\\newlabel\{([^}]*)\}\{\{([^}]*)\}", aux)}
    total = int(re.search(r"VMELASTIC-EQUATIONS=(\d+)", log).group(1))
    figure_total = int(re.search(r"VMELASTIC-FIGURES=(\d+)", log).group(1))
    table_rows = []
    for row in rows:
        number = 0
        if row.numbered:
            number = int(labels[row.label or f"vm:row:{row.display}:{row.index}"])
        table_rows.append((row.display, row.index, row.line, row.label, number))
    table_figures = [(fig.line, fig.label, int(labels[f"vm:fig:{fig.line}"]))
                     for fig in figures]
    numbers = [row[4] for row in table_rows if row[4]]
    if numbers != list(range(1, total + 1)):
        raise RuntimeError(f"the numbered rows parsed ({len(numbers)}) do not come out "
                           f"1..{total} in order: {numbers}")
    if [f[2] for f in table_figures] != list(range(1, figure_total + 1)):
        raise RuntimeError(f"figures out of order: {table_figures}")
    from . import census

    found = census.sentences(source)
    counts = (("sentences", len(found)),
              ("checkable", sum(bool(census.checkable(x)) for x in found)),
              ("references", len(census.references(source))))
    return {"sha256": hashlib.sha256(source.encode()).hexdigest(), "rows": tuple(table_rows),
            "figures": tuple(table_figures), "equations": total, "census": counts}


def render(table: dict) -> str:
    """The table as the Python module derive/paper/equation_numbers.py."""
    rows = "\n".join(f"    {row!r}," for row in table["rows"])
    figures = "\n".join(f"    {fig!r}," for fig in table["figures"])
    return (
        '"""The paper\'s equation and figure numbers as TeX Live compiles its source (do not '
        'edit:\nwritten by `python -m derive.paper.numbering --write`; '
        'tests/paper/test_numbering.py '
        'compiles\nthe source again and compares)."""\n\n'
        "#: SHA-256 of the source the numbers were read from\n"
        f"SOURCE_SHA256 = {table['sha256']!r}\n\n"
        "#: (line of the display's \\begin, the row's index in it, the line the row starts on, "
        "the\n#: paper's label in it or \"\", its number or 0 where amsmath numbers none): every "
        "row of\n#: every display, in order\n"
        f"ROWS = (\n{rows}\n)\n\n"
        "#: (line of the figure's \\begin, the paper's label in it or \"\", its number)\n"
        f"FIGURES = (\n{figures}\n)\n\n"
        "#: the equation counter's final value\n"
        f"EQUATIONS = {table['equations']}\n\n"
        "#: the census of the prose (derive.paper.census): sentences, those with a number, a "
        "comparison\n#: or a claim, references to equations and figures\n"
        f"CENSUS = {dict(table['census'])!r}\n"
    )


def main(argv: list[str] | None = None) -> int:
    import argparse

    parser = argparse.ArgumentParser(prog="python -m derive.paper.numbering",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("--write", action="store_true",
                        help=f"write {TABLE.relative_to(ROOT)} (else print it)")
    args = parser.parse_args(argv)
    text = render(compile_numbers())
    if args.write:
        TABLE.write_text(text, encoding="utf-8")
    else:
        print(text, end="")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
