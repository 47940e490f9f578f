"""The generated package reads as a person would write it: formatted, short docstring lines
with the display form and the tex labels, the cubic solved once per call in shared helpers."""

from __future__ import annotations

import ast
import inspect
import re

import pytest

import vmelastic as vm
from derive.emit.python.formatting import format_python

from .conftest import REPO

PACKAGE = REPO / "generated" / "vmelastic"
MODULES = sorted(PACKAGE.glob("*.py"))


@pytest.mark.parametrize("path", MODULES, ids=lambda p: p.name)
def test_generated_module_is_formatted_and_has_no_trailing_whitespace(path):
    text = path.read_text(encoding="utf-8")
    assert format_python(text, path.name) == text
    assert not [k for k, line in enumerate(text.splitlines(), 1) if line != line.rstrip()]


@pytest.mark.parametrize("name", vm.__all__)
def test_public_docstring_is_readable(name):
    doc = inspect.getdoc(getattr(vm, name))
    assert max(len(line) for line in doc.splitlines()) < 200
    assert "eq:vm:" in doc  # names the tex label of each variant
    assert "Paper:" in doc and "Domain:" in doc


def test_docstring_shows_the_compact_display_not_the_expanded_expression():
    doc = inspect.getdoc(vm.critical_strain)
    assert r"\frac{s_0}{\ell s_0^{*}\left(n\right)}" in doc  # eps* = s0/(s0* ell) - 1
    assert len(inspect.getdoc(vm.landau_bulk_modulus)) < 6000


def _kernels(path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and "__" in node.name and \
                not node.name.startswith("_positive_cubic_root__"):
            yield node


def _calls(node, attr: str) -> int:
    return sum(1 for n in ast.walk(node) if isinstance(n, ast.Call)
               and isinstance(n.func, ast.Attribute) and n.func.attr == attr)


@pytest.mark.parametrize("module", ["energy.py", "elasticity.py"])
def test_kernels_call_the_shared_root_helpers_instead_of_solving_the_cubic_inline(module):
    path = PACKAGE / module
    kernels = list(_kernels(path))
    assert kernels
    assert sum(_calls(k, "positive_cubic_root") for k in kernels) == 0
    tree = ast.parse(path.read_text(encoding="utf-8"))
    helpers = [n for n in tree.body if isinstance(n, ast.FunctionDef)
               and n.name.startswith("_positive_cubic_root__")]
    assert helpers and all(_calls(h, "positive_cubic_root") == 1 for h in helpers)


HI_LO = re.compile(r"\)\s*[-+]\s*\d\.\d+e-\d\d\b")  # (x - hi) - lo, lo a tiny correction


@pytest.mark.parametrize("path", MODULES, ids=lambda p: p.name)
def test_every_hi_lo_constant_carries_a_comment(path):
    lines = path.read_text(encoding="utf-8").splitlines()
    tree = ast.parse("\n".join(lines))
    found = 0
    for node in ast.walk(tree):
        if not isinstance(node, (ast.Assign, ast.Return)):
            continue
        source = "\n".join(lines[node.lineno - 1:node.end_lineno])
        if not HI_LO.search(source):
            continue
        found += 1
        above, k = [], node.lineno - 2
        while k >= 0 and lines[k].strip().startswith("#"):
            above.append(lines[k])
            k -= 1
        assert any("# hi + lo = " in c for c in above), f"{path.name}:{node.lineno}"
    if path.name in ("energy.py", "elasticity.py", "geometry.py"):
        assert found  # the pattern is really there to be checked


def test_the_package_version_is_the_projects():
    try:
        import tomllib
    except ModuleNotFoundError:  # Python 3.10
        import tomli as tomllib

    import vmelastic

    project = tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))
    assert vmelastic.__version__ == project["project"]["version"]


def test_make_help_lists_every_target():
    import re
    import subprocess

    makefile = (REPO / "Makefile").read_text(encoding="utf-8")
    phony = set(re.search(r"^\.PHONY:(.*)$", makefile, re.M).group(1).split())
    targets = set(re.findall(r"^([a-z][a-z-]*):", makefile, re.M))
    assert phony == targets
    shown = subprocess.run(["make", "-s", "help"], cwd=REPO, capture_output=True, text=True,
                           check=True).stdout
    listed = set(re.findall(r"^make ([a-z-]+)", shown, re.M))
    assert listed == targets


def test_constants_are_folded_to_40_digits_and_exact_zeros_vanish():
    import sympy as sp

    from derive.numeric.rewrites import freeze_constants

    x, y = sp.symbols("x y", real=True)
    zero = sp.sin(sp.pi / 7) ** 2 + sp.cos(sp.pi / 7) ** 2 - 1  # stays unevaluated
    assert zero != 0
    # a term that is exactly zero leaves the sum, a factor that is zero the product: no
    # 0.0 * x in a kernel (NaN where x is infinite)
    assert freeze_constants(zero * x + y) == y
    assert freeze_constants(x + zero) == x
    folded = freeze_constants(sp.sqrt(2) * x + sp.cos(sp.pi / 9) * y)
    floats = sorted(float(f) for f in folded.atoms(sp.Float))
    assert floats == sorted([2**0.5, float(sp.cos(sp.pi / 9).evalf(30))])
    assert all(f._prec >= 130 for f in folded.atoms(sp.Float))  # 40 digits, not a double
    # a constant cancelling far below 40 digits is decided by SymPy's adaptive evaluation
    tiny = sp.exp(sp.pi * sp.sqrt(163)) - 640320**3 - 744  # -7.5e-13, 30 digits cancel
    (value,) = freeze_constants(tiny * x).atoms(sp.Float)
    assert abs(float(value) - float(sp.N(tiny, 30))) < 1e-25
