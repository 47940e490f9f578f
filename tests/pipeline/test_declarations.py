"""The declarations are the truth: ``depends`` is what each builder reads through ``need`` (both
ways), the cache key and the scheduler follow that graph, and a quantity's notation is in its
declaration (every macro tex/macros.tex defines belongs to an argument or a quantity)."""

from __future__ import annotations

import re
from dataclasses import replace

import pytest

from derive.core import registry
from derive.core.ir import QuantityNotation
from derive.core.symbols import ARGUMENTS
from derive.pipeline import cache
from tests.conftest import REPO


@pytest.fixture(scope="module")
def builder():
    """Every declared variant, loaded from the cache the session filled."""
    return registry.Builder(cache.Store(cache.DEFAULT_DIR))


def test_every_declared_dependency_is_read_by_some_variant(builder):
    assert registry.unread_dependencies(builder) == {}


def test_each_variant_records_only_what_it_declares(builder):
    for decl, kwargs, _ in registry.variant_specs(None, registry.Selection()):
        reads = builder.variant(decl.name, kwargs).reads
        assert set(reads) <= set(decl.depends), (decl.name, kwargs, reads)


def test_the_bulk_modulus_reads_the_ground_state_and_not_the_minimised_energy():
    known = registry.declarations()
    assert known["bulk_modulus"].depends == ("ground_state_size", "critical_strain")
    assert "minimised_energy" not in registry.closure(["bulk_modulus"])


def _toy(name: str, build, depends: tuple[str, ...]) -> registry.Declaration:
    area = registry.declarations()["area"]
    return replace(area, name=name, build=build, depends=depends, module=__name__)


def test_a_read_of_an_undeclared_quantity_names_the_quantity_and_the_dependency():
    def build(need):
        return need("area").expr + need("perimeter", n=6, phi=None).expr

    toy = registry.Builder()
    toy.known = {**toy.known, "toy": _toy("toy", build, ("area",))}
    with pytest.raises(registry.DependencyError, match=r"'toy'.*reads 'perimeter'.*depends"):
        toy.variant("toy", {})


def test_a_dependency_no_variant_reads_is_named(monkeypatch):
    def build(need):
        return need("area").expr

    decl = _toy("toy", build, ("area", "polygon_area"))
    monkeypatch.setitem(registry._DECLARATIONS, "toy", decl)
    monkeypatch.setattr(registry, "_CHECKED", set(registry._DECLARATIONS))
    toy = registry.Builder()
    assert registry.unread_dependencies(toy, ["toy"]) == {"toy": ("polygon_area",)}
    with pytest.raises(registry.DependencyError, match=r"'toy' declares 'polygon_area'"):
        registry.check_dependencies(toy, ["toy"])


def test_depends_and_need_come_together():
    with pytest.raises(TypeError, match="declares depends=.*no need argument"):
        registry.quantity("toy_without_need", topic="geometry", args=(), description="x",
                          paper_ref="", depends=("area",))(lambda: 0)
    with pytest.raises(TypeError, match="takes need but declares no depends"):
        registry.quantity("toy_without_depends", topic="geometry", args=(), description="x",
                          paper_ref="")(lambda need: 0)
    assert "toy_without_need" not in registry.declarations()


def _keys() -> dict[str, set[str]]:
    out: dict[str, set[str]] = {}
    for decl, kwargs, _ in registry.variant_specs(None, registry.Selection()):
        out.setdefault(decl.name, set()).add(cache.variant_key(decl, kwargs))
    return out


def _dependants(names: set[str]) -> set[str]:
    known = registry.declarations()
    return {q for q in known if set(registry.closure([q])) & names}


def test_a_change_to_a_declaration_invalidates_its_dependants_through_the_graph(monkeypatch):
    """Edit the module that declares critical_strain: its quantities and everything that
    reads them, directly or not, get new keys; of the rest, only the quantities of modules
    that import its code do, and nothing of geometry, energy, curvature or the sphere."""
    known = registry.declarations()
    edited = "derive.physics.transition"
    before = _keys()
    real = cache.source_digest

    def digest(modules):
        return real(modules) + ("edited" if edited in modules else "")

    cache.declaration_digest.cache_clear()
    monkeypatch.setattr(cache, "source_digest", digest)
    try:
        after = _keys()
    finally:
        cache.declaration_digest.cache_clear()
    changed = {q for q in before if before[q] != after[q]}
    declared_there = {q for q, d in known.items() if d.module == edited}
    graph = _dependants(declared_there)
    importers = {q for q, d in known.items() if edited in cache.module_closure(d.module)}
    assert graph <= changed <= graph | importers
    assert {"bulk_modulus", "landau_alpha", "minimising_tilt", "shear_modulus"} <= changed
    assert not changed & {q for q, d in known.items()
                          if d.topic in ("geometry", "energy", "curvature", "sphere")}


def test_the_store_computes_each_variant_key_once(monkeypatch):
    calls = []
    real = cache.variant_key
    monkeypatch.setattr(cache, "variant_key", lambda d, k: calls.append(d.name) or real(d, k))
    store = cache.Store(cache.DEFAULT_DIR)
    decl = registry.declarations()["perimeter"]
    for _ in range(3):
        store.key(decl, {"n": 6, "phi": None})
        store.holds(decl, {"n": 6, "phi": None})
    assert calls == ["perimeter"]


# --- notation ------------------------------------------------------------------------------


def _macros_tex() -> dict[str, str]:
    text = (REPO / "tex" / "macros.tex").read_text(encoding="utf-8")
    return dict(re.findall(r"\\providecommand\{\\(\w+)\}\{(.*)\}", text))


def test_every_macro_written_belongs_to_an_argument_or_a_quantity():
    written = _macros_tex()
    owners = {x.macro for x in ARGUMENTS.values()}
    owners |= {n.macro for n in registry.quantity_notation().values() if n.macro}
    assert written, "no macro found in tex/macros.tex"
    assert set(written) == owners


def test_the_orphan_shape_index_macro_is_used_nowhere():
    assert "vmshapeindex" not in _macros_tex()
    for folder in ("tex", "docs", "examples", "figures"):
        for path in (REPO / folder).rglob("*"):
            if path.is_file() and path.suffix in (".tex", ".md", ".ipynb", ".py"):
                assert "vmshapeindex" not in path.read_text(encoding="utf-8"), path
    for path in REPO.glob("*.md"):
        assert "vmshapeindex" not in path.read_text(encoding="utf-8"), path


def test_every_quantity_with_an_equation_states_its_notation():
    for name, decl in registry.declarations().items():
        assert decl.notation is not None or decl.bundle or decl.lhs is not None, name


def test_a_quantity_without_notation_and_a_macro_meaning_two_things_are_refused():
    area = registry.declarations()["area"]
    with pytest.raises(registry.DeclarationError, match="'toy' states no notation"):
        registry.check_notation({"toy": replace(area, name="toy", notation=None)})
    other = replace(area, name="toy", notation=QuantityNotation("b", "vmarea"))
    with pytest.raises(registry.DeclarationError, match=r"'toy' writes \\vmarea as 'b'"):
        registry.check_notation({"area": area, "toy": other})
    bad = replace(area, name="toy", notation=QuantityNotation("b", "vm_b"))
    with pytest.raises(registry.DeclarationError, match="not a TeX name"):
        registry.check_notation({"toy": bad})
    # the ground-state size writes the argument ell's macro with the argument's LaTeX
    registry.check_notation({"ground_state_size": registry.declarations()["ground_state_size"]})
