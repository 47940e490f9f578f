"""The generated package reads as a person would write it: formatted, short docstring lines
with the display form and the tex labels, every root solved once per call in shared helpers,
the dispatch in natural order."""

from __future__ import annotations

import ast
import inspect
import re

import pytest

import vmelastic as vm
from derive.emit.python.formatting import format_python
from tests.conftest import REPO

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


@pytest.mark.parametrize("name", vm.__all__)
def test_public_docstring_points_at_the_conventions_and_shows_the_default_call(name):
    """Every Notes section names the conventions page (units, areas, ell, the moduli's
    conversions); a function without a general form shows the equation a call with the
    defaults evaluates (bulk_modulus(...) is n = 6, not the first variant's n = 4)."""
    function = getattr(vm, name)
    doc = inspect.getdoc(function)
    notes = doc.split("Notes\n-----", 1)[1]
    assert "docs/conventions.md" in notes
    shown = re.search(r"^Shown \((.*?)\);", doc, flags=re.M)
    parameters = inspect.signature(function).parameters
    for item in shown.group(1).split(", ") if shown else ():
        argument, _, value = item.partition(" = ")
        default = parameters[argument.split()[0]].default
        if value and default is not inspect.Parameter.empty and default is not None:
            assert value == str(default), (shown.group(0), argument, default)


def test_docstring_shows_the_compact_display_not_the_expanded_expression():
    doc = inspect.getdoc(vm.critical_strain)
    assert r"\frac{s_0}{\ell s_0^{*}\left(n\right)}" in doc  # eps* = s0/(s0* ell) - 1
    assert len(inspect.getdoc(vm.landau_bulk_modulus)) < 6000


def _kernels(path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and "__" in node.name and \
                not node.name.startswith(("_positive_cubic_root__", "_convex_root__")):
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


@pytest.mark.parametrize("module", ["moduli.py", "elasticity.py"])
def test_kernels_call_one_shared_helper_per_distinct_convex_root(module):
    tree = ast.parse((PACKAGE / module).read_text(encoding="utf-8"))
    kernels = list(_kernels(PACKAGE / module))
    helpers = [n for n in tree.body if isinstance(n, ast.FunctionDef)
               and n.name.startswith("_convex_root__")]
    assert helpers and all(_calls(h, "convex_root") == 1 for h in helpers)
    assert sum(_calls(k, "convex_root") for k in kernels) == 0
    # no kernel defines a function of its own but an edge sum's term, and no two helpers
    # solve the same equation
    assert not [k.name for k in kernels for n in ast.walk(k) if isinstance(n, ast.FunctionDef)
                and n is not k and not n.name.startswith("_term")]
    bodies = [ast.dump(ast.Module(h.body, [])) for h in helpers]
    assert len(set(bodies)) == len(bodies)
    called = {n.func.id for k in kernels for n in ast.walk(k) if isinstance(n, ast.Call)
              and isinstance(n.func, ast.Name)}
    assert {h.name for h in helpers} <= called


def test_the_compiled_kernels_solve_each_cubic_once_before_the_loop_with_the_runtime():
    text = (PACKAGE / "compiled.py").read_text(encoding="utf-8")
    tree = ast.parse(text)
    functions = {n.name: n for n in tree.body if isinstance(n, ast.FunctionDef)}
    helpers = [f for name, f in functions.items() if name.startswith("_positive_cubic_root__")]
    assert helpers and all(_calls(h, "positive_cubic_root") == 1 for h in helpers)
    assert sum(_calls(f, "positive_cubic_root") for f in functions.values()) == len(helpers)
    assert "cubic" not in " ".join(n for n in functions if n.endswith("_point")) and \
        not any(isinstance(n, ast.Name) and "cubic" in n.id
                for f in functions.values() if f.name.endswith("_point") for n in ast.walk(f))
    names = {h.name for h in helpers}
    for f in functions.values():  # a public kernel calls each of its helpers once
        calls = [n.func.id for n in ast.walk(f) if isinstance(n, ast.Call)
                 and isinstance(n.func, ast.Name) and n.func.id in names]
        assert len(calls) == len(set(calls)), f.name


def _public_functions():
    for path in MODULES:
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in tree.body:
            if isinstance(node, ast.FunctionDef) and node.name in vm.__all__:
                yield path.name, node


def test_the_dispatch_tries_integer_values_in_their_natural_order():
    checked = 0
    for _, fn in _public_functions():
        for body in [fn.body] + [n.body for n in ast.walk(fn) if isinstance(n, ast.If)]:
            values = [node.test.comparators[0].value for node in body
                      if isinstance(node, ast.If) and isinstance(node.test, ast.Compare)
                      and isinstance(node.test.ops[0], ast.Eq)
                      and isinstance(node.test.comparators[0], ast.Constant)]
            checked += len(values) > 2
            assert values == sorted(values), fn.name
    assert checked > 10


def test_an_evaluate_call_that_fits_on_a_line_is_on_one_line():
    found = 0
    for module, fn in _public_functions():
        for node in ast.walk(fn):
            if isinstance(node, ast.Return) and isinstance(node.value, ast.Call) and \
                    ast.unparse(node.value.func) == "_rt.evaluate":
                found += 1
                if node.col_offset + len(ast.unparse(node)) <= 100:
                    assert node.end_lineno == node.lineno, (module, fn.name, node.lineno)
    assert found > 100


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


def test_the_values_the_general_form_excludes_are_refused_with_the_declared_reason():
    from derive.core.ir import Excluded, Family, Variant, argument
    from derive.emit.python.emitter import _dispatch_lines

    n = argument("n").symbol
    fam = Family("toy_excluding", "geometry", (argument("s0"), argument("n")),
                 (Variant(argument("s0").symbol * n),), "a toy family", "none",
                 general_excludes=Excluded("n", (4, 10), "takes another branch for this n"))
    text = "\n".join(_dispatch_lines(fam))
    assert text.startswith("if n in (4, 10):")
    assert "toy_excluding takes another branch for this n" in "".join(
        re.findall(r"f'([^']*)'", text))
    namespace = {"_rt": None}
    exec("def f(s0, n):\n" + "\n".join(f"    {line}" for line in _dispatch_lines(fam)),
         namespace)  # noqa: S102 - the printed dispatch, run
    with pytest.raises(ValueError, match="n = 10: toy_excluding takes another branch"):
        namespace["f"](1.0, 10)
