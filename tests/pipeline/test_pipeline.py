"""The derive -> emit pipeline: committed outputs are current, reproducible and atomic."""

from __future__ import annotations

import difflib
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

from derive.emit.staging import MARKER
from tests.conftest import (
    FRESH_ERROR,
    FRESH_SEED,
    FRESH_TREE,
    REPO,
    cache_with_shared_variants,
    shared_comparisons,
    shared_registry,
)

OUTPUTS = ("generated/vmelastic", "tex", "ERRATA.md")


def _tree(root: Path) -> dict[str, bytes]:
    out = {}
    for item in OUTPUTS:
        path = root / item
        files = [path] if path.is_file() else sorted(p for p in path.rglob("*") if p.is_file())
        for f in files:
            rel = f.relative_to(root).as_posix()
            if "__pycache__" not in rel and not rel.endswith(".egg-info"):
                out[rel] = f.read_bytes()
    return out


@pytest.fixture(scope="module")
def fresh_trees(tmp_path_factory) -> dict[str, dict[str, bytes]]:
    """The paper scene derived from nothing into an empty folder under PYTHONHASHSEED=4242,
    in parallel processes. The committed files were written by `make derive` under a random seed,
    so comparing the two (test_committed_outputs_match_a_fresh_derive) checks two seeds of
    the whole scene, errata included; the seed test below checks two fixed seeds and worker
    counts on a smaller scene.

    On a fresh clone the session has already run that derive to fill the empty cache (see
    conftest.pytest_configure); otherwise it runs here with no cache."""
    if os.environ.get(FRESH_ERROR):
        pytest.fail("the fresh derive of the paper scene failed:\n" + os.environ[FRESH_ERROR])
    if os.environ.get(FRESH_TREE):
        return {FRESH_SEED: _tree(Path(os.environ[FRESH_TREE]))}
    out = tmp_path_factory.mktemp(f"derive_seed{FRESH_SEED}")
    proc = subprocess.run([sys.executable, "-m", "derive", "--out", str(out), "--quiet",
                           "--no-cache", "--jobs", "2"], cwd=REPO,
                          env={**os.environ, "PYTHONHASHSEED": FRESH_SEED},
                          capture_output=True, timeout=900)
    assert proc.returncode == 0, proc.stderr.decode()
    return {FRESH_SEED: _tree(out)}


@pytest.mark.xdist_group("fresh_trees")
def test_committed_outputs_match_a_fresh_derive(fresh_trees):
    committed = _tree(REPO)
    fresh = fresh_trees[FRESH_SEED]
    problems = []
    for rel in sorted(set(committed) | set(fresh)):
        if rel not in fresh:
            problems.append(f"{rel}: committed but no longer produced")
        elif rel not in committed:
            problems.append(f"{rel}: produced but not committed")
        elif committed[rel] != fresh[rel]:
            diff = difflib.unified_diff(committed[rel].decode().splitlines(),
                                        fresh[rel].decode().splitlines(),
                                        f"committed/{rel}", f"fresh/{rel}", lineterm="", n=1)
            problems.append("\n".join(list(diff)[:40]))
    assert not problems, "stale outputs; run `make derive`:\n" + "\n".join(problems)


def test_derive_is_byte_identical_whatever_the_hash_seed_and_the_workers(tmp_path):
    """A scene with derivations and both main emitters, derived with no cache at all under
    two hash seeds, by one process and by two workers, side by side."""
    procs = {}
    for seed, jobs in (("0", "1"), ("4242", "2")):
        out = tmp_path / f"seed{seed}"
        procs[seed] = (out, subprocess.Popen(
            [sys.executable, "-m", "derive", "--scene", "fig2c", "--out", str(out),
             "--no-cache", "--jobs", jobs], cwd=REPO,
            env={**os.environ, "PYTHONHASHSEED": seed}, stderr=subprocess.PIPE))
    trees = {}
    for seed, (out, proc) in procs.items():
        _, err = proc.communicate(timeout=600)
        assert proc.returncode == 0, err.decode()
        trees[seed] = _tree(out)
        # without the cache nothing is "cached": each family is reported once, as derived
        lines = err.decode().splitlines()
        assert not [line for line in lines if line.startswith("cached")]
        derived = [line.split()[1] for line in lines if line.startswith("derived ")
                   and "families in" not in line]
        assert derived and len(derived) == len(set(derived))
    a, b = trees["0"], trees["4242"]
    assert a and a.keys() == b.keys()
    assert [k for k in a if a[k] != b[k]] == []


@pytest.mark.xdist_group("fresh_trees")
def test_every_emitted_file_carries_the_provenance_header(fresh_trees):
    for rel, data in fresh_trees[FRESH_SEED].items():
        head = "\n".join(data.decode().splitlines()[:8])
        assert MARKER in head, rel
        assert "Template:" in head and "SymPy" in head, rel


def test_failing_derive_leaves_previous_outputs_intact(tmp_path, monkeypatch):
    from derive.emit.python import emitter as python_emitter
    from derive.pipeline import run as pipeline

    for item in OUTPUTS:
        src = REPO / item
        if src.is_dir():
            shutil.copytree(src, tmp_path / item)
        else:
            shutil.copy(src, tmp_path / item)
    before = _tree(tmp_path)

    # the Python emitter writes its first module for real (the smallest topic's, whichever
    # topic comes first: what is staged matters here, not which), then fails on the second
    real, calls = python_emitter.emit_topic, []

    def broken(registry, topic, staging, *args, **kwargs):
        calls.append(topic)
        if len(calls) > 1:
            raise RuntimeError("emitter failed half-way")
        before = len(staging.files)
        real(registry, "printed", staging, *args, **kwargs)
        assert len(staging.files) > before

    monkeypatch.setattr(python_emitter, "emit_topic", broken)
    # the derivation is not what fails here: reuse the session's instead of deriving again
    from derive.core.registry import Registry
    from derive.pipeline import parallel

    registry = shared_registry()
    monkeypatch.setattr(Registry, "derive", classmethod(lambda cls, *a, **k: registry))
    comparisons = shared_comparisons()
    monkeypatch.setattr(parallel, "prebuild",
                        lambda *a, sides=(), **k: [comparisons] if sides else [])
    with pytest.raises(RuntimeError, match="half-way"):
        pipeline.run(out=tmp_path, quiet=True, use_cache=False, jobs=1)
    assert len(calls) == 2  # one module staged, then the failure
    assert _tree(tmp_path) == before


def test_commit_removes_only_stale_files_it_wrote(tmp_path):
    from derive.emit.staging import Staging, header_lines

    stage = Staging(owned_dirs={"tex"})
    stage.add("tex/a.tex", "\n".join("% " + x for x in header_lines("t", ["m"])) + "\nA\n")
    (tmp_path / "tex").mkdir()
    stale = tmp_path / "tex" / "old.tex"
    stale.write_text(f"% This file was {MARKER}\nold\n")
    mine = tmp_path / "tex" / "notes.tex"
    mine.write_text("% a user's own file\n")
    changed = stage.commit(tmp_path)
    assert sorted(changed) == ["tex/a.tex", "tex/old.tex"]
    assert not stale.exists() and mine.exists()
    assert stage.commit(tmp_path) == []  # nothing changes the second time


def test_commit_sweeps_the_temporaries_an_interrupted_commit_left(tmp_path):
    from derive.emit.staging import Staging, header_lines

    stage = Staging(owned_dirs={"tex"})
    stage.add("tex/a.tex", "\n".join("% " + x for x in header_lines("t", ["m"])) + "\nA\n")
    (tmp_path / "tex" / "equations").mkdir(parents=True)
    empty = tmp_path / "tex" / "equations" / ".b.tex.k2j3.tmp"  # killed before writing
    empty.write_bytes(b"")
    half = tmp_path / "tex" / ".a.tex.x9.tmp"
    half.write_text("half a file")
    stage.commit(tmp_path)
    assert not empty.exists() and not half.exists()
    assert (tmp_path / "tex" / "a.tex").is_file()


def test_staging_refuses_files_without_header_and_invalid_python():
    from derive.emit.staging import Staging, header_lines

    stage = Staging()
    with pytest.raises(ValueError, match="header"):
        stage.add("x.py", "print(1)\n")
    stage.add("y.py", "# " + "\n# ".join(header_lines("t", ["m"])) + "\ndef (:\n")
    with pytest.raises(SyntaxError):
        stage.validate()


def test_cli_help_and_list_describe_the_pipeline():
    out = subprocess.run([sys.executable, "-m", "derive", "--help"], cwd=REPO,
                         capture_output=True, text=True, check=True).stdout
    assert "--out" in out and "generated/vmelastic" in out
    listing = subprocess.run([sys.executable, "-m", "derive", "--list"], cwd=REPO,
                             capture_output=True, text=True, check=True).stdout
    for name in ("perimeter", "energy", "ground_state_size", "isoperimetric_quotient"):
        assert name in listing
    # the columns line up whatever the longest name
    scenes_part, quantities = listing.split("quantities:\n")
    columns = {line.index("topic=") for line in quantities.splitlines()}
    assert len(columns) == 1, columns
    assert len({line.index("depends on:") for line in quantities.splitlines()}) == 1
    described = [line for line in scenes_part.splitlines()[1:] if line.strip()]
    starts = {len(line) - len(line.split(maxsplit=1)[1]) for line in described}
    assert len(starts) == 1, starts


def test_the_estimate_of_what_is_left_comes_from_the_last_run_or_is_not_made(tmp_path,
                                                                             monkeypatch):
    from derive.pipeline import parallel

    left = parallel._left
    assert left({}, ["a", "b"], 2) == "2 left, 2 never timed: no estimate"
    assert left({"a": 30.0}, ["a", "b"], 2) == "2 left, 1 never timed: no estimate"
    assert left({"a": 30.0, "b": 10.0}, ["a", "b"], 2) == "about 20 s left by the last run's times"
    assert left({"a": 30.0}, [], 2) == "done"
    # the record: written after a run's derivations, read by the next, merged with what it had
    monkeypatch.setenv("VMELASTIC_CACHE", str(tmp_path))
    parallel.remember_costs({"a": 3.0})
    parallel.remember_costs({"b": 4.5})
    assert parallel.last_costs() == {"a": 3.0, "b": 4.5}
    (tmp_path / "costs" / next(iter(os.listdir(tmp_path / "costs")))).write_text("junk")
    assert parallel.last_costs() == {}  # a bad record is no record


def _stage(n: int, text: str):
    from derive.emit.staging import Staging, header_lines

    stage = Staging(owned_dirs={"tex"})
    head = "\n".join("% " + x for x in header_lines("t", ["m"]))
    for k in range(n):
        stage.add(f"tex/f{k}.tex", f"{head}\n{text} {k}\n")
    return stage


def _snapshot(root):
    return {p.relative_to(root).as_posix(): p.read_bytes()
            for p in sorted(root.rglob("*")) if p.is_file()}


@pytest.mark.parametrize("after", [0, 1, 7, 15])
def test_a_commit_killed_mid_switch_is_finished_by_the_next_run(tmp_path, monkeypatch, after):
    import derive.emit.staging as staging_module

    old, new = _stage(16, "old"), _stage(16, "new")
    old.commit(tmp_path)
    before = _snapshot(tmp_path)
    real_replace, calls = os.replace, []

    def dying(src, dst):
        if str(src).endswith(".tex"):  # moving a file into place
            if len(calls) == after:
                raise KeyboardInterrupt  # the process dies here: nothing after it runs
            calls.append(dst)
        real_replace(src, dst)

    monkeypatch.setattr(staging_module.os, "replace", dying)
    with pytest.raises(KeyboardInterrupt):
        new.commit(tmp_path)
    monkeypatch.setattr(staging_module.os, "replace", real_replace)
    assert staging_module.recover(tmp_path) == "finished"
    assert _snapshot(tmp_path) == _snapshot_of(new, tmp_path) != before
    assert not (tmp_path / staging_module.SWITCH).exists()


def _snapshot_of(stage, root):
    return {rel: text.encode() for rel, text in stage.files.items()}


def test_a_commit_killed_before_its_journal_leaves_the_old_tree(tmp_path, monkeypatch):
    import derive.emit.staging as staging_module

    old, new = _stage(4, "old"), _stage(4, "new")
    old.commit(tmp_path)
    before = _snapshot(tmp_path)

    def dying(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(staging_module, "_fsync", dying)  # while staging the journal
    with pytest.raises(KeyboardInterrupt):
        new.commit(tmp_path)
    monkeypatch.undo()
    tree = {k: v for k, v in _snapshot(tmp_path).items()
            if not k.startswith(staging_module.SWITCH)}
    assert tree == before
    assert staging_module.recover(tmp_path) == "swept"
    assert _snapshot(tmp_path) == before


def test_a_killed_derive_leaves_the_old_or_the_new_tree(tmp_path):
    # real SIGKILLs at several moments of a run; after each, the next run's recovery (it runs
    # first, under the lock) leaves a complete tree, and a last run completes the new one
    import random

    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "derive", "--scene", "fig2b", "--out", str(out),
           "--jobs", "1", "--quiet"]
    env = {**os.environ,
           "VMELASTIC_CACHE": str(cache_with_shared_variants(tmp_path / "cache"))}
    subprocess.run(cmd, cwd=REPO, env=env, check=True, timeout=300)
    complete = _tree(out)
    rng = random.Random(5)
    for _ in range(5):
        proc = subprocess.Popen(cmd + ["--no-cache"], cwd=REPO, env=env)
        time.sleep(rng.uniform(0.3, 3.0))  # a cold run of this scene takes about 3 s
        proc.kill()
        proc.wait()
        from derive.emit.staging import recover

        recover(out)
        assert _tree(out) == complete  # the same scene: old and new trees are equal
        assert not list(out.rglob("*.tmp")) and not (out / ".derive-switch").exists()
    subprocess.run(cmd, cwd=REPO, env=env, check=True, timeout=300)
    assert _tree(out) == complete


def test_prebuild_runs_the_side_tasks_beside_the_families_and_reports_each_group(tmp_path):
    """The comparisons run as independent side tasks among the derivations: their results
    come back in the order given, whatever finished first, and the families of each finished
    group reach this process (the pipeline loads them while the others are derived)."""
    import functools

    from derive.core.registry import Selection
    from derive.pipeline import cache, parallel

    loaded = []
    sides = [functools.partial(sorted, "cba"), functools.partial(max, 3, 7)]
    out = parallel.prebuild(["edge_length", "printed_pentagon_shape_index"], Selection(), tmp_path,
                            2, lambda _msg: None, sides=sides, done_hook=loaded.extend)
    assert out == [["a", "b", "c"], 7]
    from derive.core.registry import closure, variant_specs

    # every family the two need (edge_length needs polygon_area), each reported once
    assert sorted(loaded) == sorted(closure(["edge_length", "printed_pentagon_shape_index"]))
    for decl, kwargs, _ in variant_specs(["edge_length"], Selection()):
        assert cache.has("variant", cache.variant_key(decl, kwargs), tmp_path)


def test_the_report_names_the_processes_started_not_the_ones_asked_for(tmp_path):
    """--jobs 1000 on a machine of a few cores: a stage starts one process per task at
    most, and says how many it started."""
    import functools

    from derive.core.registry import Selection
    from derive.emit.staging import MARKER, Staging
    from derive.pipeline import parallel

    lines: list[str] = []
    parallel.prebuild(["edge_length", "printed_pentagon_shape_index"], Selection(), tmp_path, 1000,
                      lines.append, sides=[functools.partial(max, 1, 2)])
    assert lines[-1].split(" processes")[0].endswith(" in 3"), lines[-1]

    class Two:
        name = "two"

        def parts(self, inputs):
            return ["a", "b"]

        def emit(self, inputs, staging, part=None):
            staging.add(f"tex/{part}.tex", f"% {MARKER}\n")

    lines.clear()
    staged = parallel.emit_all([Two()], None, 1000, lines.append)
    assert isinstance(staged, Staging) and sorted(staged.files) == ["tex/a.tex", "tex/b.tex"]
    assert lines == [lines[0]] and lines[0].endswith("(in 2 processes)"), lines


def test_each_comparison_module_is_a_part_of_the_whole_in_order():
    from derive.paper import compare_module
    from derive.paper.compare import COMPARISONS, MODULES

    with pytest.raises(ValueError, match="module = 'derive.paper.nowhere'"):
        compare_module("derive.paper.nowhere")
    owners = [make.__module__ for make in COMPARISONS.values()]
    assert set(owners) <= set(MODULES)  # every comparison is in one of the parts
    # the errata list the parts' keys in MODULES order, each part in declaration order
    assert list(shared_comparisons()) == [k for m in MODULES for k, make in
                                          COMPARISONS.items() if make.__module__ == m]


def test_a_freed_worker_takes_the_module_most_others_wait_on_then_the_largest():
    """The order ready modules start in: what most other modules wait on (directly or not),
    then the most families, then the most variants."""
    from derive.pipeline.parallel import _rank

    module = {"p": "geometry", "e": "energy", "m1": "moduli", "m2": "moduli", "m3": "moduli",
              "l1": "landau", "c1": "curvature", "c2": "curvature"}
    groups = {"geometry": ["p"], "energy": ["e"], "moduli": ["m1", "m2", "m3"],
              "landau": ["l1"], "curvature": ["c1", "c2"]}
    # everything needs geometry; moduli and landau also need energy
    needs = {"geometry": set(), "energy": {"p"}, "curvature": {"p"},
             "moduli": {"p", "e"}, "landau": {"p", "e"}}
    missing = {"p": [{}], "e": [{}], "m1": [{}], "m2": [{}], "m3": [{}],
               "l1": [{}] * 40, "c1": [{}] * 9, "c2": [{}] * 9}
    rank = _rank(groups, needs, module, missing)
    assert sorted(groups, key=rank.__getitem__) == [
        "geometry",  # four wait on it
        "energy",  # two
        "moduli",  # then three families before two, before one of 40 variants
        "curvature", "landau"]
