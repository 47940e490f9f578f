"""The LaTeX output says what the code computes, and compiles in a real manuscript.

* Round trip: every equation file of tex/ is read back with SymPy's LaTeX parser
  (tests/support/tex_reader.py undoes only the layout and the notation macros) and compared, at 40
  digits on random points of the arguments' domains, with the expression it was printed from.
* The demo manuscript (revtex4-2, two columns) and the minimal article compile with TeX Live,
  with no LaTeX error, no undefined reference and no overfull box.

The compile tests need latexmk and TeX Live; they skip without them unless
VMELASTIC_REQUIRE_TEX=1 (set by .ci/run), where a missing TeX is a failure.
"""

from __future__ import annotations

import os
import random
import re
import shutil
import subprocess
from pathlib import Path

import mpmath
import pytest
import sympy as sp
from sympy.core.function import AppliedUndef

from derive.core.forms import PositiveCubicRoot
from derive.core.registry import quantity_notation
from derive.core.symbols import eps, theta
from derive.emit.latex.emitter import equation_families, filename
from derive.emit.latex.layout import COLUMN, Layout
from derive.emit.latex.printer import EXTRA_SYMBOLS, NotationPrinter
from derive.numeric.rewrites import dag_atoms
from tests.support.tex_reader import Reader, read

REPO = Path(__file__).resolve().parents[2]
TEX = REPO / "tex"
NOT_EQUATIONS = {"macros.tex", "index.tex", "demo.tex", "minimal.tex", "errata.tex"}
EQUATION_FILES = sorted(p.relative_to(TEX).as_posix() for p in (TEX / "equations").rglob("*.tex"))
DIGITS = 40
POINTS = 2

# typical values of each argument, inside its domain (symbols.py)
TYPICAL = {"eps": (-0.3, 0.4), "theta": (-1.2, 1.2), "ell": (0.6, 1.2), "ell0": (0.5, 1.5),
           "s0": (3.0, 4.5), "r": (0.1, 2.0), "phi": (0.0, 6.28), "eps_abs": (0.05, 0.5),
           "x": (-0.4, 0.4), "y": (-0.4, 0.4), "curvature": (-0.8, 0.8),
           "kappa": (-1.5, 1.5), "curvature_area": (-1.5, 1.5), "radius": (0.5, 1.5),
           "cells": (20.0, 200.0), "landau_alpha": (-1.0, 1.0), "landau_beta": (0.5, 2.0)}
INTEGERS = {"n": (3, 9), "m": (0, 4), "order": (1, 4)}


@pytest.fixture(scope="module")
def sources(registry):
    """tex file name -> the expression it was printed from."""
    return {filename(family, variant): variant.shown
            for family in equation_families(registry) for variant in family.variants}


def test_every_equation_of_the_registry_has_its_file(sources):
    assert sorted(sources) == EQUATION_FILES


# --- evaluation of both sides, by meaning ------------------------------------------------

def _by_meaning(expr: sp.Basic) -> sp.Basic:
    """Our expression over symbols named as the reader names what it reads."""
    expr = expr.replace(lambda e: isinstance(e, sp.Derivative),
                        lambda e: sp.Mul(*[sp.Symbol(f"derivative {v.name}") ** k
                                           for v, k in e.variable_count], e.expr))
    free = {s for s in expr.free_symbols if isinstance(s, sp.Symbol)
            and not s.name.startswith("derivative ")}
    expr = expr.xreplace({s: sp.Symbol(f"symbol {s.name}") for s in free})
    return expr.replace(lambda e: isinstance(e, AppliedUndef)
                        and type(e).__name__ in quantity_notation(),
                        lambda e: sp.Symbol(f"call {type(e).__name__}"))


def _point(names: set[str], rng: random.Random) -> dict[str, sp.Float]:
    out = {}
    for meaning in sorted(names):
        kind, _, name = meaning.partition(" ")
        if kind == "symbol" and name in INTEGERS:
            out[meaning] = sp.Integer(rng.randint(*INTEGERS[name]))
            continue
        lo, hi = TYPICAL.get(name, (0.5, 1.5)) if kind == "symbol" else (0.5, 1.5)
        out[meaning] = sp.Float(rng.uniform(lo, hi), DIGITS)
    return out


def _value(expr: sp.Basic, point: dict[str, sp.Basic]) -> sp.Basic:
    """``expr`` at ``point`` to DIGITS digits (a PositiveCubicRoot by its own mpmath value)."""
    expr = expr.xreplace({sp.Symbol(k): v for k, v in point.items()})
    expr = expr.doit() if expr.has(sp.Sum) else expr
    if isinstance(expr, sp.logic.boolalg.Boolean):
        return expr
    return expr.evalf(DIGITS)


def _parsed_value(reading, expr: sp.Basic, point: dict[str, sp.Basic]) -> sp.Basic:
    rename = {sp.Symbol(k): sp.Symbol(v) for k, v in reading.names.items()}
    expr = expr.xreplace({sp.Symbol(k): pw for k, pw in reading.piecewise.items()})
    local = dict(point)
    for key, poly in reading.roots.items():
        poly = poly.xreplace(rename)
        x = sp.Symbol("symbol x")
        coeffs = sp.Poly(poly, x).all_coeffs()
        assert len(coeffs) == 4 and coeffs[0] == 1 and coeffs[1] == 0, poly
        p, q = (_value(c, local) for c in coeffs[2:])
        # the printed root_+[x^3 + p x + q]; c = 1 + p + q is its deficit cubic's constant
        with mpmath.workdps(DIGITS):
            root = PositiveCubicRoot.mpmath_value(p, q, 1 + p + q)
        local[reading.names[key]] = sp.Float(root, DIGITS)
    return _value(expr.xreplace(rename), local)


def _close(a, b, exact: bool) -> bool:
    if a in (sp.true, sp.false) or b in (sp.true, sp.false):
        return a == b
    a, b = complex(a), complex(b)
    scale = max(abs(a), abs(b), 1e-30)
    # 15 significant digits for an equation that contains floats (the printer's %.15g);
    # otherwise both sides are the same exact expression, evaluated at 40 digits
    return abs(a - b) <= (1e-30 if exact else 1e-14) * scale


# --- round trip --------------------------------------------------------------------------

@pytest.mark.parametrize("name", EQUATION_FILES)
def test_equation_reads_back_to_its_expression(name, sources):
    source = sources[name]
    # display-only symbols (C_{11}, \partial_{\gamma}^{2} W_{xy}, a: no macro of the notation)
    # are read as opaque tokens: the display states a result in terms of them
    printer = NotationPrinter(macros=True)
    opaque = {printer._print(s): s.name for s in source.free_symbols
              if "\\" in s.name or s.name not in printer.by_name | printer.quantities
              | EXTRA_SYMBOLS}
    reader = Reader(opaque)
    reading = reader.read((TEX / name).read_text(encoding="utf-8"))
    if isinstance(source, sp.Equality):  # lhs = rhs: the rhs read as usual, then the lhs
        reading.branches[0] = (reader.parse(reading.lhs) - reading.branches[0][0], sp.true)
        source = source.lhs - source.rhs
    branches = (list(source.args) if isinstance(source, sp.Piecewise)
                else [(source, sp.true)])
    assert len(reading.branches) == len(branches), name
    exact = not dag_atoms(source, sp.Float)
    rng = random.Random(name)
    for _ in range(POINTS):
        meanings = set()
        for e, c in branches:
            meanings |= {s.name for s in _by_meaning(e).free_symbols}
            meanings |= {s.name for s in _by_meaning(c).free_symbols}
        meanings |= set(reading.names.values())
        meanings = {m for m in meanings if not m.startswith(("root ", "cases "))}
        point = _point(meanings, rng)
        for (expr, cond), (parsed, parsed_cond) in zip(branches, reading.branches, strict=True):
            want = _value(_by_meaning(expr), point)
            got = _parsed_value(reading, parsed, point)
            assert _close(want, got, exact), (name, point, want, got)
            want_c = _value(_by_meaning(cond), point)
            got_c = _parsed_value(reading, parsed_cond, point)
            assert want_c == got_c, (name, cond, parsed_cond, point)


def test_layout_breaks_a_long_sum_into_lines_within_the_column():
    expr = sum(sp.sqrt(1 + (theta + k) ** 2) * sp.cos(k * eps) for k in range(1, 12))
    layout = Layout()
    body = layout.equation(r"\vmperimeter", expr)
    assert body.startswith(r"\begin{split}")
    lines = body.split("\\\\\n")
    assert len(lines) > 3
    assert all(layout.width(line.replace("&", "")) <= COLUMN for line in lines)
    reading = read("\\label{x}\n" + body + "\n\\end{equation}")
    parsed = reading.branches[0][0].xreplace(
        {sp.Symbol(k): sp.Symbol(v) for k, v in reading.names.items()})
    assert sp.expand(parsed - _by_meaning(expr)) == 0


def test_layout_keeps_an_equation_that_fits_on_one_line():
    layout = Layout()
    body = layout.equation(r"\vmarea", (1 + eps) ** 2, r"\vmsides = 6")
    assert "split" not in body and "\\\\" not in body
    assert body.endswith(r"\qquad (\vmsides = 6)")


# --- compiling ---------------------------------------------------------------------------

def _latexmk():
    found = shutil.which("latexmk") and shutil.which("pdflatex")
    if not found:
        if os.environ.get("VMELASTIC_REQUIRE_TEX") == "1":
            pytest.fail("latexmk/pdflatex not found but VMELASTIC_REQUIRE_TEX=1")
        pytest.skip("TeX Live (latexmk, pdflatex) is not installed")
    return shutil.which("latexmk")


def _compile(document: str, outdir: Path, folder: Path = TEX) -> str:
    latexmk = _latexmk()
    proc = subprocess.run(
        [latexmk, "-pdf", "-interaction=nonstopmode", "-halt-on-error", "-file-line-error",
         f"-outdir={outdir}", document], cwd=folder, capture_output=True, text=True,
        timeout=600, env={**os.environ, "max_print_line": "100000"})  # unwrapped log lines
    log = (outdir / document.replace(".tex", ".log")).read_text(errors="replace")
    assert proc.returncode == 0, log[-3000:]
    return log


def _problems(log: str) -> list[str]:
    """LaTeX errors, undefined or multiply defined labels and overfull boxes, each with its
    file (an overfull vbox: a display taller than the page, which runs off its bottom)."""
    out, current = [], None
    for m in re.finditer(r"\(\.{1,2}/([\w\-/.]+\.tex)|^(!.*|.*:\d+: .*)$|LaTeX Warning: (Reference|"
                         r"Citation) `([^']*)' on page \d+ undefined|Overfull \\hbox \(([\d.]+)"
                         r"pt too wide\)|Overfull \\vbox \(([\d.]+)pt too high\)|LaTeX Warning: "
                         r"Label `([^']*)' multiply defined", log, flags=re.M):
        if m.group(1):
            current = m.group(1)
        elif m.group(2):
            out.append(f"error in {current}: {m.group(2)}")
        elif m.group(4):
            out.append(f"undefined {m.group(3).lower()} {m.group(4)} in {current}")
        elif m.group(5):
            out.append(f"overfull box, {m.group(5)} pt too wide, in {current}")
        elif m.group(6):
            out.append(f"overfull vbox, {m.group(6)} pt too high, in {current}")
        elif m.group(7):
            out.append(f"label {m.group(7)} multiply defined")
    return out


def test_the_log_reader_sees_tall_displays_and_labels_set_twice():
    log = ("(./equations/a/a.tex\nOverfull \\vbox (1667.77pt too high) has occurred while "
           "\\output is active\n)\nLaTeX Warning: Label `eq:vm:a' multiply defined.\n")
    assert _problems(log) == ["overfull vbox, 1667.77 pt too high, in equations/a/a.tex",
                              "label eq:vm:a multiply defined"]


@pytest.fixture(scope="module")
def demo(tmp_path_factory):
    """The demo manuscript compiled once: its log and its folder."""
    outdir = tmp_path_factory.mktemp("demo")
    return _compile("demo.tex", outdir), outdir


def test_demo_manuscript_compiles_with_no_error_undefined_reference_or_overfull_box(demo):
    log, _ = demo
    assert "Output written" in log
    assert _problems(log) == []
    pages = int(re.search(r"Output written on .*?\((\d+) pages", log, flags=re.S).group(1))
    assert pages > 10  # every equation, not an empty shell
    inputs = set(re.findall(r"\(\./([\w\-/]+)\.tex", log))
    assert {name[:-4] for name in EQUATION_FILES} <= inputs  # every equation was set


def _words(pdf: Path) -> list[tuple[int, float, float, float, float, float, str]]:
    """Every word of the PDF: page, page height, and its box in bp from the top left."""
    tool = shutil.which("pdftotext")
    if tool is None:
        if os.environ.get("VMELASTIC_REQUIRE_TEX") == "1":
            pytest.fail("pdftotext (poppler-utils) not found but VMELASTIC_REQUIRE_TEX=1")
        pytest.skip("pdftotext (poppler-utils) is not installed")
    html = subprocess.run([tool, "-bbox", str(pdf), "-"], capture_output=True, text=True,
                          check=True, timeout=300).stdout
    out = []
    for number, page in enumerate(html.split("<page ")[1:], start=1):
        width, height = map(float, re.match(r'width="([\d.]+)" height="([\d.]+)"',
                                            page).groups())
        for box in re.finditer(r'xMin="([\d.-]+)" yMin="([\d.-]+)" xMax="([\d.-]+)" '
                               r'yMax="([\d.-]+)">([^<]*)<', page):
            x0, y0, x1, y1 = map(float, box.groups()[:4])
            out.append((number, width, height, x0, y0, x1, y1, box.group(5)))
    return out


def test_no_text_of_the_demo_falls_outside_the_text_block(demo):
    # revtex sets \vfuzz to \maxdimen in its output routine: a display taller than a column
    # runs off the page with no overfull vbox in the log; the PDF shows where it went
    log, outdir = demo
    found = re.search(r"vmelastic text block: ([\d.]+)pt,\s*([\d.]+)pt, ([\d.]+)pt, ([\d.]+)pt",
                      log)
    top, height, left, width = (float(x) * 72 / 72.27 for x in found.groups())  # pt to bp
    bottom, right = top + height, left + width
    outside = []
    for page, page_width, page_height, x0, y0, x1, y1, word in _words(outdir / "demo.pdf"):
        # the head (the page number) stands above the block; below it, a word may reach the
        # bottom by its descent only (a subscript, a big delimiter: under 10 bp)
        if (x0 < left - 1 or x1 > right + 1 or y0 > bottom or y1 > bottom + 10
                or y0 < 0 or x0 < 0 or x1 > page_width or y1 > page_height):
            outside.append((page, word, round(x0), round(y0), round(x1), round(y1)))
    assert outside == []


def test_minimal_article_compiles(tmp_path):
    log = _compile("minimal.tex", tmp_path)
    assert _problems(log) == []
    assert "revtex" not in log  # plain article: the embedding needs nothing but amsmath


@pytest.mark.parametrize("scene", ["curvature", "fig2d"])
def test_a_scene_demo_compiles_with_only_its_equations(tmp_path, scene):
    from derive.pipeline import run as pipeline
    from derive.pipeline import scene as scenes

    _latexmk()
    pipeline.run(scenes.load(scene), tmp_path / "out", quiet=True)
    folder = tmp_path / "out" / "tex"
    log = _compile("demo.tex", tmp_path / "build", folder)
    assert _problems(log) == []
    equations = {p.relative_to(folder).as_posix()[:-4] for p in folder.rglob("equations/*/*.tex")}
    assert equations and equations <= set(re.findall(r"\(\./([\w\-/]+)\.tex", log))


def test_index_is_usable_from_a_manuscript_in_another_folder(tmp_path):
    # every equation, by the path of index.tex alone: \vmtexdir defaults to its folder
    _latexmk()
    tree = tmp_path / "tree"
    shutil.copytree(TEX, tree / "tex")
    folder = tree / "papers" / "draft"
    folder.mkdir(parents=True)
    (folder / "manuscript.tex").write_text(
        "\\documentclass{article}\n\\usepackage{amsmath}\n\\input{../../tex/macros}\n"
        "\\begin{document}\n\\input{../../tex/index}\n"
        "See Eq.~\\eqref{eq:vm:bulk_modulus:n6}.\n\\end{document}\n")
    log = _compile("manuscript.tex", tmp_path / "build", folder)
    assert _problems(log) == []  # no overfull vbox either: long displays break across pages
    read = set(re.findall(r"equations/([\w\-]+/[\w\-]+)\.tex", log))
    assert {name[len("equations/"):-4] for name in EQUATION_FILES} <= read


def test_the_readme_manuscript_compiles_outside_the_repository_with_the_index(tmp_path):
    # the README's snippet as it stands, \vmtexdir pointed at a copy of tex/ beside the
    # manuscript's folder, then the whole index: the equation already input is not set again
    _latexmk()
    readme = (REPO / "README.md").read_text(encoding="utf-8")
    snippet = re.search(r"In a manuscript.*?```latex\n(.*?)```", readme, flags=re.S).group(1)
    definition = re.search(r"\\newcommand\{\\vmtexdir\}\{[^}]*\}", snippet).group(0)
    shutil.copytree(TEX, tmp_path / "vmelastic" / "tex")
    folder = tmp_path / "paper"
    folder.mkdir()
    body = snippet.replace(definition, "\\newcommand{\\vmtexdir}{../vmelastic/tex/}")
    first, _, rest = body.partition("\\input{\\vmtexdir macros}")
    assert rest, "the README's snippet inputs the macros through \\vmtexdir"
    (folder / "manuscript.tex").write_text(
        "\\documentclass{article}\n\\usepackage{amsmath}\n" + first
        + "\\input{\\vmtexdir macros}\n\\begin{document}\n" + rest
        + "\\input{\\vmtexdir index}\n\\end{document}\n")
    log = _compile("manuscript.tex", tmp_path / "build", folder)
    assert _problems(log) == []
    labels = re.findall(r"\\label\{([^}]*)\}", snippet)
    assert labels and all(f"\\newlabel{{{x}}}" in (tmp_path / "build" / "manuscript.aux")
                          .read_text() for x in labels)


def test_index_lists_general_forms_first_and_n_in_natural_order():
    lines = [line.split("%")[0] for line in (TEX / "index.tex").read_text().splitlines()
             if line.startswith("\\input")]
    perimeter = [line.split("/")[-1].rstrip("} ") for line in lines if "/perimeter/" in line]
    assert perimeter[0] == "perimeter"
    sides = [int(m.group(1)) for m in map(re.compile(r"-n(\d+)").search, perimeter) if m]
    assert sides == sorted(sides)
    bulk = [line for line in lines if "/bulk_modulus/" in line]
    assert bulk.index(next(x for x in bulk if "-n3}" in x)) < bulk.index(
        next(x for x in bulk if "-n10}" in x))


def _recipe(target: str) -> list[str]:
    """The command lines of a Makefile target."""
    text = (REPO / "Makefile").read_text(encoding="utf-8").replace("\\\n", " ")
    block = re.search(rf"^{re.escape(target)}:.*\n((?:\t.*\n)*)", text, flags=re.M).group(1)
    return [line.strip() for line in block.splitlines()]


def test_make_tex_writes_into_build_only_and_the_committed_picture_only_when_asked():
    # make tex leaves git status clean: latexmk writes every output into build/tex
    (compile_line,) = _recipe("tex")
    assert "-outdir=../build/tex" in compile_line and compile_line.startswith("cd tex && ")
    assert "figures/" not in compile_line
    assert any("figures/demo_page" in line for line in _recipe("demo-page"))
