"""The house's rules, checked: one declaration per quantity, pure builders, stages that do not
reach into each other, emitters that know no physics, references that share no code."""

from __future__ import annotations

import ast
import re
from dataclasses import replace

import pytest
import sympy as sp

from derive.core import registry
from derive.core.ir import DEFAULT
from derive.core.registry import Selection, Sides, quantity
from tests.conftest import REPO

DERIVE = REPO / "derive"


def _imports(path) -> set[str]:
    """Absolute names of the modules a file imports (relative imports resolved)."""
    package = ".".join(path.relative_to(REPO).with_suffix("").parts[:-1])
    out = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom):
            base = package.split(".")[: len(package.split(".")) - node.level + 1] \
                if node.level else []
            out.add(".".join(base + ([node.module] if node.module else [])))
        elif isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
    return out


@pytest.mark.parametrize("stage", ["physics", "paper", "core", "numeric"])
def test_physics_paper_core_and_numeric_never_import_the_pipeline_or_the_emitters(stage):
    for path in (DERIVE / stage).rglob("*.py"):
        bad = {m for m in _imports(path) if m.startswith(("derive.pipeline", "derive.emit"))}
        assert not bad, f"{path.relative_to(REPO)} imports {sorted(bad)}"


def test_the_backends_print_kernels_and_take_no_common_subexpressions_themselves():
    # the numerical stage (derive/numeric) takes them and shares the roots; a backend that
    # did either would give its kernels other bits than the others'
    for path in (DERIVE / "emit").rglob("*.py"):
        assert not re.search(r"\bcse\(", path.read_text(encoding="utf-8")), path
    assert re.search(r"\bcse\(", (DERIVE / "numeric" / "program.py").read_text())


def test_a_backend_never_imports_another_backends_emitter():
    """What two backends share is a module of its own (the Python source of programs and
    roots, which NumPy and numba both print), never one backend's emitter."""
    backends = [p.name for p in (DERIVE / "emit").iterdir() if (p / "emitter.py").is_file()]
    assert {"python", "numba", "latex", "errata"} <= set(backends)
    for backend in backends:
        for path in (DERIVE / "emit" / backend).rglob("*.py"):
            bad = {m for m in _imports(path) if m.startswith("derive.emit.")
                   and m.endswith(".emitter") and m != f"derive.emit.{backend}.emitter"}
            assert not bad, f"{path.relative_to(REPO)} imports {sorted(bad)}"


def test_the_references_share_no_code_with_the_derivation():
    for path in (REPO / "reference").rglob("*.py"):
        assert not {m for m in _imports(path) if m.startswith("derive")}, path


PHYSICS_WORDS = re.compile(
    r"vertex|hexagon|pentagon|polygon|perimeter|tilt|strain|bulk|shear|landau|curvature|"
    r"ground.state|shape.index|s0\*|orientation|ell_\+|sstar|R_cell|\bcell\b|"
    # an argument's name in code: an emitter reads the names from the IR
    r"\bif n\b|\bn ==|[\"']n[\"']|\{\{n\}\}", re.I)


@pytest.mark.parametrize("stage", ["emit", "numeric"])
def test_emitters_and_the_numerical_stage_contain_no_physics_vocabulary(stage):
    found = []
    for path in (DERIVE / stage).rglob("*"):
        if path.is_file() and path.suffix in (".py", ".jinja"):
            for k, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
                if PHYSICS_WORDS.search(line):
                    found.append(f"{path.relative_to(REPO)}:{k}: {line.strip()}")
    assert found == []


def test_every_quantity_is_one_complete_declaration():
    known = registry.declarations()
    assert len(known) >= 39
    for name, decl in known.items():
        assert decl.description and decl.paper_ref, name
        assert decl.topic in registry.topics(), name
        assert set(decl.depends) <= set(known), name
    with pytest.raises(ValueError, match="declared twice"):
        quantity("area", topic="geometry", args=(), description="x", paper_ref="y")(
            lambda: sp.Integer(1))


def test_a_builder_takes_exactly_its_axes():
    from derive.core.ir import argument

    with pytest.raises(TypeError, match="its axes are"):
        quantity("test_only_bad_builder", topic="geometry", args=(argument("n"),),
                 variants=(Sides((3,)),), description="x", paper_ref="y")(
            lambda n, phi: n)
    assert "test_only_bad_builder" not in registry.declarations()


def test_selection_prunes_variants_and_moves_defaults_that_do_not_exist():
    decl = registry.declarations()["perimeter"]
    every = decl.specs(Selection())
    assert ((), ) == tuple(f for _, f in every[:1]) and len(every) == 13
    only = decl.specs(Selection(sides=(5,), symbolic=False, orientations=("default",)))
    assert [fixed for _, fixed in only] == [(("n", 5), ("phi", DEFAULT))]
    family = registry.Registry.derive(["perimeter"], Selection(sides=(5,), symbolic=False,
                                                                 orientations=("default",)))
    n_arg = next(a for a in family.families["perimeter"].args if a.name == "n")
    assert int(n_arg.default) == 5  # the hexagon is not emitted, so n defaults to 5


def test_need_refuses_a_dependency_that_is_not_declared(monkeypatch):
    def sneaky(n, phi, need):
        return need("energy", n=n, phi=phi).expr

    decl = replace(registry.declarations()["perimeter"], build=sneaky, name="sneaky")
    monkeypatch.setitem(registry._DECLARATIONS, "sneaky", decl)
    builder = registry.Builder()
    with pytest.raises(registry.DependencyError, match="'sneaky'.*reads 'energy'.*does not "
                       "declare it"):
        builder.variant("sneaky", {"n": 6, "phi": None})


def test_a_variant_is_built_once_however_many_quantities_need_it(monkeypatch):
    calls = []
    real = registry.declarations()["perimeter"]

    def counting(n, phi, need):
        calls.append((n, phi))
        return real.build(n, phi, need)

    monkeypatch.setitem(registry._DECLARATIONS, "perimeter", replace(real, build=counting))
    registry.Registry.derive(["perimeter", "perimeter_d_eps", "energy"],
                             Selection(sides=(6,), symbolic=False, orientations=("default",)))
    assert calls == [(6, sp.pi / 2)]


PHYSICS = DERIVE / "physics"

#: building blocks that modules still take from a sibling although a quantity publishes the
#: same value (each a constant of the regular polygon or its energy at rest): s0*(n) in the
#: forms built with it, the unit-area edge scale, and the regular polygon's area and
#: perimeter in the ground-state cubic. Builders read every other quantity through need.
SHARED_BUILDING_BLOCKS = {
    "energy": {"geometry.area_expr", "geometry.perimeter_expr",
               "geometry.isoperimetric_quotient_expr"},
    "transition": {"geometry.isoperimetric_quotient_expr"},
    "curvature": {"geometry.isoperimetric_quotient_expr"},
}


def test_physics_modules_take_no_quantity_value_from_a_sibling():
    """A sibling's value helpers (``*_expr``) are neither imported nor called, except the
    building blocks listed above; another quantity's value comes through ``need``."""
    siblings = {p.stem for p in PHYSICS.glob("*.py")}
    found: dict[str, set[str]] = {}
    for path in PHYSICS.glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom) and node.level == 1 and node.module in siblings:
                names = {f"{node.module}.{a.name}" for a in node.names
                         if a.name.endswith("_expr")}
            elif (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name)
                  and node.value.id in siblings and node.attr.endswith("_expr")):
                names = {f"{node.value.id}.{node.attr}"}
            else:
                continue
            if names:
                found.setdefault(path.stem, set()).update(names)
    assert found == SHARED_BUILDING_BLOCKS


def test_builders_return_forms_with_displays_where_declared():
    reg = registry.Registry.derive(["critical_strain"], Selection(sides=(6,), symbolic=False))
    variant = reg.families["critical_strain"].variants[0]
    assert variant.display is not None and variant.display != variant.expr
