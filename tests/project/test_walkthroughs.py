"""CONTRIBUTING.md's three walkthroughs, each done as it says and seen to work: a quantity
declared in a physics-like module reaches the package, the equations and the macros; an
erratum declared with @comparison reaches ERRATA.md and the coverage table; a backend
registered for an output kind runs when a scene names that kind."""

from __future__ import annotations

import re

import sympy as sp

from derive import emit
from derive.core import registry
from derive.core.ir import argument
from derive.core.symbols import ell, n
from derive.emit.staging import Staging, header_lines
from derive.paper import compare as paper_compare
from derive.paper import compare_module
from derive.paper.printed import Printed
from derive.pipeline import run
from derive.pipeline import scene as scenes


def _isolated_registry(monkeypatch) -> None:
    """Declarations made in a test vanish with it."""
    monkeypatch.setattr(registry, "_DECLARATIONS", dict(registry.declarations()))
    monkeypatch.setattr(registry, "_CHECKED", set(registry._CHECKED))


# --- add a quantity ------------------------------------------------------------------------


def test_a_quantity_declared_as_contributing_says_reaches_package_equations_and_macros(
        monkeypatch):
    _isolated_registry(monkeypatch)

    @registry.quantity("regular_perimeter", topic="geometry",
                       notation=("P_0", "vmregularperimeter"),
                       args=(argument("ell"), argument("n")),
                       description="Perimeter of the regular n-gon of linear size ell",
                       units="length", defined_as="n ell0, the n-gon of area ell^2",
                       paper_ref="section II", depends=("edge_length",),
                       notes="n times the edge length.")
    def regular_perimeter(need):
        return n * need("edge_length").expr

    scene = scenes.Scene(name="walkthrough", quantities=("regular_perimeter",),
                         outputs=("python", "latex"))
    files = run.render(scene, use_cache=False, jobs=1).files
    module = files["generated/vmelastic/geometry.py"]
    assert re.search(r"^def regular_perimeter\(ell: ArrayLike, n: ", module, re.M)
    assert '"regular_perimeter"' in module  # exported
    equation = files["tex/equations/regular_perimeter/regular_perimeter.tex"]
    assert r"\label{eq:vm:regular_perimeter}" in equation
    assert r"\vmregularperimeter" in equation
    assert r"\providecommand{\vmregularperimeter}{P_0}" in files["tex/macros.tex"]
    # the dependency it read came along, and nothing it does not read
    assert "tex/equations/edge_length/edge_length.tex" in files
    assert not any("perimeter_with_derivatives" in rel for rel in files)
    assert registry.unread_dependencies(names=["regular_perimeter"]) == {}
    # its value: n ell0, ell0 the edge of the regular n-gon of area ell^2
    built = registry.Builder().variant("regular_perimeter", {})
    hexagon = built.expr.subs({n: 6, ell: 1})
    assert abs(float(hexagon) - float(sp.sqrt(8 * sp.sqrt(3)))) < 1e-14


# --- add an erratum ------------------------------------------------------------------------


TOY_PRINTED = Printed("toy_square", (1 + sp.Symbol("x")) ** 2 - 1, "a toy section, no equation",
                      r"(1+x)^2 - 1")


def test_an_erratum_declared_as_contributing_says_reaches_the_errata(monkeypatch):
    import importlib

    x = sp.Symbol("x")
    # the paper's modules declare their comparisons once, on first import: imported while
    # the registry below is patched, they would declare into the copy, and leave this
    # process's real registry empty for every later test (and the comparisons cache)
    for module in paper_compare.MODULES:
        importlib.import_module(module)
    before = dict(paper_compare.COMPARISONS)
    monkeypatch.setattr(paper_compare, "COMPARISONS", dict(paper_compare.COMPARISONS))
    monkeypatch.setattr(paper_compare, "MODULES", (*paper_compare.MODULES, __name__))

    @paper_compare.comparison("toy_square_expansion")
    def toy():
        derived = x**2 + 2 * x
        return paper_compare.compare("Toy square (printed with a wrong sign)", TOY_PRINTED,
                                     derived, {x: (-2.0, 2.0)},
                                     printed=(1 - x) ** 2 - 1)

    found = compare_module(__name__)
    assert list(found) == ["toy_square_expansion"]
    assert not found["toy_square_expansion"].agrees
    staging = Staging()
    coverage = (("12", "the toy display", ("toy_square_expansion",), ""),)
    inputs = emit.EmitInputs(registry=registry.Registry(), comparisons=found, errata=True,
                             coverage=coverage, errata_sources=(__name__,))
    emit.emitters_for(("errata",), False)[0].emit(inputs, staging)
    errata = staging.files["ERRATA.md"]
    assert "Toy square (printed with a wrong sign)" in errata
    assert "erratum E1 (`toy_square_expansion`)" in errata
    monkeypatch.undo()
    assert paper_compare.COMPARISONS == before  # the real registry is whole


# --- add a backend -------------------------------------------------------------------------


class ToyEmitter:
    """A backend as CONTRIBUTING describes one: a name and emit(inputs, staging)."""

    name = "toy"

    def emit(self, inputs: emit.EmitInputs, staging: Staging) -> None:
        lines = [f"{fam.name} {len(fam.variants)}" for fam in inputs.registry.families.values()]
        header = [f"# {line}" for line in header_lines("tests/project/test_walkthroughs.py",
                                                          [type(self).__module__])]
        staging.add("toy/families.txt", "\n".join([*header, *lines]) + "\n")


EMITTER = ToyEmitter()


def test_a_backend_registered_as_contributing_says_runs_when_a_scene_names_it(
        monkeypatch, tmp_path):
    monkeypatch.setattr(emit, "BACKENDS", dict(emit.BACKENDS))
    emit.register_backend("toy", __name__)
    assert "toy" in emit.output_kinds()
    path = tmp_path / "toy.toml"
    path.write_text('quantities = ["area"]\noutputs = ["toy", "latex"]\n', encoding="utf-8")
    scene = scenes.load(str(path))
    files = run.render(scene, use_cache=False, jobs=1).files
    assert files["toy/families.txt"].splitlines()[-1] == "area 1"
    assert "tex/equations/area/area.tex" in files  # alongside the built-in backends
    # registering twice runs it once
    emit.register_backend("toy", __name__)
    assert [type(e) for e in emit.emitters_for(("toy",), False)] == [ToyEmitter]


def test_an_output_no_backend_produces_is_named(tmp_path):
    path = tmp_path / "nothing.toml"
    path.write_text('outputs = ["pdf"]\n', encoding="utf-8")
    try:
        scenes.load(str(path))
    except scenes.SceneError as err:
        assert "unknown output 'pdf'" in str(err) and "python" in str(err)
    else:
        raise AssertionError("a scene naming an unregistered output was accepted")
