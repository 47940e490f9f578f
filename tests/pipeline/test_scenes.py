"""Scenes: derive and emit only what a figure or a use needs."""

from __future__ import annotations

import ast
import re
import subprocess
import sys

import pytest

from derive.core import registry
from derive.pipeline import cache
from derive.pipeline import run as pipeline
from derive.pipeline import scene as scenes
from tests.conftest import REPO

pytestmark = pytest.mark.xdist_group("scenes")  # one worker renders the scenes once

SMALL = ["fig2a", "fig2b", "fig2c", "fig2d", "flat_hexagon", "curvature"]


@pytest.fixture(scope="module")
def rendered():
    out = {}
    for name in SMALL:
        out[name] = pipeline.render(scenes.load(name), use_cache=True)
    return out


def _exported(text: str) -> set[str]:
    tree = ast.parse(text)
    for node in tree.body:
        if isinstance(node, ast.Assign) and node.targets[0].id == "__all__":
            return {elt.value for elt in node.value.elts}
    return set()


def _functions(text: str) -> dict[str, str]:
    tree = ast.parse(text)
    lines = text.splitlines()
    return {node.name: "\n".join(lines[node.lineno - 1:node.end_lineno])
            for node in tree.body if isinstance(node, ast.FunctionDef)}


@pytest.mark.parametrize("name", SMALL)
def test_each_shipped_scene_exports_exactly_its_dependency_closure(rendered, name):
    scene = scenes.load(name)
    files = rendered[name].files
    init = files[f"generated/{scene.package}/__init__.py"]
    wanted = {q for q in registry.closure(scene.quantities)
              if registry.declarations()[q].python}
    assert _exported(init) == wanted


def test_a_flat_scene_has_no_curvature_code_and_no_unrequested_n(rendered):
    files = rendered["flat_hexagon"].files
    assert not any("curvature" in rel for rel in files)
    code = "\n".join(text for rel, text in files.items() if rel.endswith(".py"))
    kernels = set(re.findall(r"def (_\w+__\w+)\(", code))
    emitted_n = {int(k) for k in re.findall(r"__n(\d+)", " ".join(kernels))}
    assert emitted_n == {6}
    # general kernels only for quantities that are closed forms in symbolic n already
    general = {k.split("__")[0].lstrip("_") for k in kernels if "__general" in k}
    assert general == {"area", "polygon_area", "isoperimetric_quotient"}, general


def test_bulk_modulus_pulls_in_what_it_reads_and_nothing_from_curvature():
    closure = registry.closure(["bulk_modulus"])
    assert {"ground_state_size", "critical_strain", "ground_state_deficit",
            "isoperimetric_quotient"} == set(closure) - {"bulk_modulus"}
    assert not any(registry.declarations()[q].topic == "curvature" for q in closure)


@pytest.mark.parametrize("name", SMALL)
def test_pruned_kernels_and_equations_equal_those_of_the_paper_scene(rendered, name):
    scene = scenes.load(name)
    files = rendered[name].files
    for rel, text in files.items():
        if rel.endswith(".py") and not rel.endswith(("__init__.py", "_runtime.py")):
            full = _functions((REPO / rel.replace(f"/{scene.package}/", "/vmelastic/"))
                              .read_text())
            for fname, body in _functions(text).items():
                if fname.startswith("_"):  # kernels: identical code
                    assert body == full[fname], (rel, fname)
        elif rel.startswith("tex/equations/"):
            assert text == (REPO / rel).read_text(), rel


def test_scene_runs_are_cached_by_content(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("VMELASTIC_CACHE", str(tmp_path / "cache"))
    scene = scenes.load("fig2b")
    pipeline.run(scene, tmp_path / "out")
    first = capsys.readouterr().err.splitlines()
    pipeline.run(scene, tmp_path / "out")  # the rendered files were cached at the commit
    second = capsys.readouterr().err.splitlines()
    assert any(line.startswith("derived") for line in first)
    assert not any(line.startswith("derived") for line in second)
    assert "nothing changed" in second[0]


def _variant_keys() -> dict[str, set[str]]:
    out: dict[str, set[str]] = {}
    for decl, kwargs, _ in registry.variant_specs(None, registry.Selection()):
        out.setdefault(decl.name, set()).add(cache.variant_key(decl, kwargs))
    return out


def test_a_change_to_one_topic_invalidates_only_what_depends_on_it(monkeypatch):
    before = _variant_keys()
    real = cache.source_digest

    def edited(modules):
        return real(modules) + ("edited" if "derive.physics.curvature" in modules else "")

    cache.declaration_digest.cache_clear()
    monkeypatch.setattr(cache, "source_digest", edited)
    try:
        after = _variant_keys()
    finally:
        cache.declaration_digest.cache_clear()
    changed = {q for q in before if before[q] != after[q]}
    known = registry.declarations()
    assert changed and all(known[q].topic == "curvature" for q in changed), changed
    assert before["bulk_modulus"] == after["bulk_modulus"]
    assert before["perimeter"] == after["perimeter"]


def test_a_variant_is_shared_by_every_scene_that_asks_for_it():
    # builders are pure: the key of perimeter at n = 6, phi = pi/2 does not depend on the scene
    decl = registry.declarations()["perimeter"]
    keys = {cache.variant_key(decl, kwargs) for scene in ("fig2a", "flat_hexagon", "paper")
            for d, kwargs, fixed in registry.variant_specs(["perimeter"],
                                                           scenes.load(scene).selection())
            if d.name == "perimeter" and fixed == (("n", 6), ("phi", "default"))}
    assert len(keys) == 1


def _write(tmp_path, text: str):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    return str(path)


@pytest.mark.parametrize("text,pieces", [
    ('quantities = ["bulk_modulus"]\ncolour = "red"\n', ["bad.toml", "'colour'", "unknown key"]),
    ('quantities = ["bulk_modulus", "stiffness"]\n',
     ["bad.toml", "'quantities'", "unknown quantity 'stiffness'", "--list names all"]),
    ('quantities = ["bulk_modulos"]\n', ["'quantities'", "did you mean 'bulk_modulus'?"]),
    ('quantities = ["bulk_modulus"]\nexmaple = "bulk_modulus-n6"\n',
     ["'exmaple'", "unknown key (did you mean 'example'?)"]),
    ('quantities = ["polygon_area"]\ncompiled = ["polygon_area"]\n',
     ["'compiled'", "'polygon_area' has no compiled kernel"]),
    ('quantities = ["bulk_modulus"]\ncompiled = ["bulk_modulus", "landau_alpha"]\n',
     ["'compiled'", "'landau_alpha' is not among the scene's quantities"]),
    ('package = "numpy"\n', ["'package'", "'numpy' is already importable"]),
    ('package = "json"\n', ["'package'", "standard library"]),
    ('package = "derive"\n', ["'package'", "already importable"]),
    ('sides = [1000000]\n', ["'sides'", "n = 1000000 > 24"]),
    ('series_orders = [60]\n', ["'series_orders'", "order 60 > 8"]),
    ('quantities = "bulk_modulus"\n', ["bad.toml", "'quantities'", "list of str"]),
    ('sides = [6, 2]\n', ["bad.toml", "'sides'", "n = 2 < 3"]),
    ('sides = [6.5]\n', ["bad.toml", "'sides'", "list of int"]),
    ('symbolic = "yes"\n', ["bad.toml", "'symbolic'", "must be a bool"]),
    ('outputs = ["pdf"]\n', ["bad.toml", "'outputs'", "unknown output 'pdf'"]),
    ('package = "not a name"\n', ["bad.toml", "'package'", "not a valid Python package"]),
    ('quantities = [\n', ["bad.toml", "not valid TOML"]),
    ('quantities = []\n', ["bad.toml", "'quantities'", "is empty"]),
    ('outputs = []\n', ["bad.toml", "'outputs'", "is empty"]),
    ('figures = ["../../../etc/passwd"]\n', ["bad.toml", "'figures'", "outside the repository"]),
    ('figures = ["/etc/passwd"]\n', ["bad.toml", "'figures'", "outside the repository"]),
])
def test_bad_scene_files_name_file_key_and_problem(tmp_path, text, pieces):
    with pytest.raises(scenes.SceneError) as info:
        scenes.load(_write(tmp_path, text))
    for piece in pieces:
        assert piece in str(info.value), str(info.value)


def test_an_example_that_names_no_equation_of_the_scene_is_refused_before_deriving(tmp_path):
    bad = _write(tmp_path, 'quantities = ["bulk_modulus"]\nsides = [6]\nsymbolic = false\n'
                 'orientations = ["default"]\noutputs = ["latex"]\n'
                 'example = "bulk_modulus-n7"\n')
    proc = subprocess.run([sys.executable, "-m", "derive", "--scene", bad, "--out",
                           str(tmp_path / "out"), "--no-cache"], cwd=REPO,
                          capture_output=True, text=True)
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == 2 and len(lines) == 1, proc.stderr
    assert "'example'" in lines[0] and "did you mean 'bulk_modulus-n6'?" in lines[0]


def test_unknown_scene_lists_the_valid_names():
    with pytest.raises(scenes.SceneError, match="available scenes: .*fig2a.*paper"):
        scenes.load("fig9")


def test_dependency_cycle_and_missing_dependency_are_named(tmp_path, monkeypatch):
    from dataclasses import replace

    known = registry.declarations()
    cyc = dict(known)
    cyc["area"] = replace(known["area"], depends=("perimeter",))
    cyc["perimeter"] = replace(known["perimeter"], depends=("area",))
    monkeypatch.setattr(registry, "declarations", lambda: cyc)
    with pytest.raises(scenes.SceneError, match=r"bad.toml: key 'quantities': dependency cycle"):
        scenes.load(_write(tmp_path, 'quantities = ["perimeter"]\n'))
    missing = dict(known)
    missing["area"] = replace(known["area"], depends=("pressure",))
    monkeypatch.setattr(registry, "declarations", lambda: missing)
    with pytest.raises(scenes.SceneError, match="unknown quantity 'pressure' .needed by 'area'"):
        scenes.load(_write(tmp_path, 'quantities = ["area"]\n'))


def test_cli_refuses_a_bad_scene_and_leaves_the_output_folder_untouched(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "keep.txt").write_text("mine")
    bad = _write(tmp_path, 'sides = [1]\n')
    proc = subprocess.run([sys.executable, "-m", "derive", "--scene", bad, "--out", str(out)],
                          cwd=REPO, capture_output=True, text=True)
    assert proc.returncode == 2 and "n = 1 < 3" in proc.stderr
    assert sorted(p.name for p in out.iterdir()) == ["keep.txt"]


def test_a_pruned_package_imports_on_its_own(tmp_path):
    pipeline.run(scenes.load("fig2b"), tmp_path, quiet=True)
    code = ("import vmelastic as vm; print(vm.bulk_modulus(0.06, 3.9, 10.0)); "
            "print(sorted(vm.__all__))")
    proc = subprocess.run([sys.executable, "-c", code], cwd=tmp_path / "generated",
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert "bulk_modulus" in proc.stdout and "landau_alpha" not in proc.stdout


def test_a_derive_writes_the_same_bytes_whatever_the_number_of_processes():
    # no cache at all: every variant derived afresh, by one process or by two workers
    scene = scenes.load("fig2c")
    one = pipeline.render(scene, use_cache=False, jobs=1).files
    lines: list[str] = []
    two = pipeline.render(scene, use_cache=False, jobs=2, report=lines.append).files
    assert one.keys() == two.keys() and one == two
    # the workers' progress: each family as it is built, counted, with the time left
    progress = [line for line in lines if line.startswith("derived ") and " families, " in line]
    counts = [line.split("[")[1].split(" families")[0] for line in progress]
    total = int(counts[0].split("/")[1])
    assert counts == [f"{k}/{total}" for k in range(1, total + 1)] and total > 1
    # without the cache the run has no earlier times to go by: it says so, never a guess
    assert all(line.endswith("never timed: no estimate]") for line in progress[:-1])
    assert progress[-1].endswith("done]")


def test_a_file_that_is_not_a_scene_gets_one_line_naming_it(tmp_path):
    binary = tmp_path / "binary.toml"
    binary.write_bytes(b"quantities = [\xff\xfe]\n")
    folder = tmp_path / "folder.toml"
    folder.mkdir()
    for path, piece in ((binary, "not UTF-8"), (folder, "is a directory")):
        with pytest.raises(scenes.SceneError) as info:
            scenes.load(str(path))
        assert str(path) in str(info.value) and piece in str(info.value)
        proc = subprocess.run([sys.executable, "-m", "derive", "--scene", str(path)],
                              cwd=REPO, capture_output=True, text=True)
        assert proc.returncode == 2 and len(proc.stderr.strip().splitlines()) == 1
        assert piece in proc.stderr
