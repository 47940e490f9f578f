"""The LaTeX output says what the code computes, and compiles in a real manuscript.

* Round trip: every equation file of tex/ is read back with SymPy's LaTeX parser
  (tests/tex_reader.py undoes only the layout and the notation macros) and compared, at 40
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
from derive.core.symbols import QUANTITY_NOTATION, eps, theta
from derive.emit.latex.emitter import equation_families, filename
from derive.emit.latex.layout import COLUMN, Layout
from derive.emit.latex.printer import EXTRA_SYMBOLS, NotationPrinter
from derive.emit.python.printer import dag_atoms

from .tex_reader import Reader, read

REPO = Path(__file__).resolve().parent.parent
TEX = REPO / "tex"
NOT_EQUATIONS = {"macros.tex", "index.tex", "demo.tex", "minimal.tex", "errata.tex"}
EQUATION_FILES = sorted(p.relative_to(TEX).as_posix() for p in (TEX / "equations").rglob("*.tex"))
DIGITS = 40
POINTS = 2

# typical values of each argument, inside its domain (symbols.py)
TYPICAL = {"eps": (-0.3, 0.4), "theta": (-1.2, 1.2), "ell": (0.6, 1.2), "ell0": (0.5, 1.5),
           "s0": (3.0, 4.5), "r": (0.1, 2.0), "phi": (0.0, 6.28), "strain": (0.05, 0.5),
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
                        and type(e).__name__ in QUANTITY_NOTATION,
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
              if "\\" in s.name or s.name not in printer.by_name | QUANTITY_NOTATION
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
    """LaTeX errors, undefined references and overfull boxes, each with its file."""
    out, current = [], None
    for m in re.finditer(r"\(\.{1,2}/([\w\-/.]+\.tex)|^(!.*|.*:\d+: .*)$|LaTeX Warning: (Reference|"
                         r"Citation) `([^']*)' on page \d+ undefined|Overfull \\hbox \(([\d.]+)"
                         r"pt too wide\)", log, flags=re.M):
        if m.group(1):
            current = m.group(1)
        elif m.group(2):
            out.append(f"error in {current}: {m.group(2)}")
        elif m.group(4):
            out.append(f"undefined {m.group(3).lower()} {m.group(4)} in {current}")
        elif m.group(5):
            out.append(f"overfull box, {m.group(5)} pt too wide, in {current}")
    return out


def test_demo_manuscript_compiles_with_no_error_undefined_reference_or_overfull_box(
        tmp_path):
    log = _compile("demo.tex", tmp_path)
    assert "Output written" in log
    assert _problems(log) == []
    pages = int(re.search(r"Output written on .*?\((\d+) pages", log, flags=re.S).group(1))
    assert pages > 10  # every equation, not an empty shell
    inputs = set(re.findall(r"\(\./([\w\-/]+)\.tex", log))
    assert {name[:-4] for name in EQUATION_FILES} <= inputs  # every equation was set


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


def _manuscript(folder: Path, tex_path: str) -> str:
    """A plain article that inputs the macros and the whole index by paths from ``folder``."""
    return (
        "\\documentclass{article}\n\\usepackage{amsmath}\n"
        f"\\input{{{tex_path}/macros}}\n"
        "\\begin{document}\n"
        f"\\input{{{tex_path}/index}}\n"
        "See Eq.~\\eqref{eq:vm:bulk_modulus:n6}.\n"
        "\\end{document}\n")


@pytest.mark.parametrize("where", ["repository root", "another folder"])
def test_index_is_usable_from_a_manuscript_in_any_folder(tmp_path, where):
    # every equation, by the path of index.tex alone: \vmtexdir defaults to its folder
    _latexmk()
    tree = tmp_path / "tree"
    shutil.copytree(TEX, tree / "tex")
    if where == "repository root":
        folder, tex_path = tree, "tex"
    else:
        folder, tex_path = tree / "papers" / "draft", "../../tex"
        folder.mkdir(parents=True)
    (folder / "manuscript.tex").write_text(_manuscript(folder, tex_path))
    log = _compile("manuscript.tex", tmp_path / "build", folder)
    problems = [p for p in _problems(log) if "overfull" not in p]  # article margins, not ours
    assert problems == []
    read = set(re.findall(r"equations/([\w\-]+/[\w\-]+)\.tex", log))
    assert {name[len("equations/"):-4] for name in EQUATION_FILES} <= read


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
