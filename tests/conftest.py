"""Shared fixtures: the repository root, and the registry derived once per session."""

from __future__ import annotations

import functools
import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
#: set by pytest_configure when the cache was empty: the folder of the paper scene it derived
#: afresh (tests/pipeline/test_pipeline.py compares it with the committed files), or the
#: derive's error
FRESH_TREE = "VMELASTIC_TEST_FRESH_TREE"
FRESH_ERROR = "VMELASTIC_TEST_FRESH_ERROR"
#: the hash seed of that derive (the committed files were written under another)
FRESH_SEED = "4242"


#: the kinds of cache entry the tests share with the developer's cache: keyed by the content
#: of every source that made them, so that a hit is what a fresh run would compute
SHARED_KINDS = ("variant", "errata")


def pytest_configure(config):
    """Before any worker collects (with pytest-xdist, in the controller only): build the
    variants the derivation cache lacks, in parallel processes, so that every worker's
    collection loads the registry from the cache instead of deriving it.

    On an empty cache (a fresh clone) that build is a whole derive of the paper scene into a
    temporary folder, from nothing, under a fixed hash seed: the freshness test compares its
    files with the committed ones instead of deriving and emitting everything a second time,
    and its variants fill the cache."""
    if os.environ.get("PYTEST_XDIST_WORKER"):
        return
    from derive.core.registry import Selection, variant_specs
    from derive.pipeline import cache, parallel

    # one cached variant says the cache is in use (keys are computed until the first hit)
    if not any(cache.has("variant", cache.variant_key(d, k), cache.DEFAULT_DIR)
               for d, k, _ in variant_specs(None, Selection())):
        _derive_afresh(config, parallel.default_jobs())
    parallel.prebuild(None, Selection(), cache.DEFAULT_DIR, parallel.default_jobs(),
                      lambda _msg: None)


def _derive_afresh(config, jobs: int) -> None:
    """The paper scene derived with an empty private cache into a temporary folder; the
    variants it built are then copied into the shared cache (content-keyed: safe to share)."""
    import shutil
    import subprocess
    import sys
    import tempfile

    from derive.pipeline import cache

    work = Path(tempfile.mkdtemp(prefix="vmelastic-fresh-"))
    config.add_cleanup(lambda: shutil.rmtree(work, ignore_errors=True))
    private = work / "cache"
    proc = subprocess.run(
        [sys.executable, "-m", "derive", "--out", str(work / "out"), "--quiet",
         "--jobs", str(jobs)], cwd=REPO, capture_output=True, timeout=900,
        env={**os.environ, "PYTHONHASHSEED": FRESH_SEED, "VMELASTIC_CACHE": str(private)})
    if proc.returncode != 0:  # reported by the freshness test, not by the whole session
        os.environ[FRESH_ERROR] = proc.stderr.decode(errors="replace")[-4000:]
        return
    os.environ[FRESH_TREE] = str(work / "out")
    for kind in SHARED_KINDS:
        shared = cache.DEFAULT_DIR / kind
        shared.mkdir(parents=True, exist_ok=True)
        for entry in sorted((private / kind).glob(f"*{cache.SUFFIX}")):
            if not (shared / entry.name).exists():  # whole files only: copy, then rename
                tmp = shared / f"{entry.name}.{os.getpid()}.tmp"
                shutil.copyfile(entry, tmp)
                os.replace(tmp, shared / entry.name)


@functools.cache
def script(relative: str, name: str):
    """A script of the repository (figures/*.py: not in a package) loaded as module ``name``,
    once, and registered in sys.modules (so that a process pool's workers can pickle what it
    defines)."""
    import importlib.util
    import sys

    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, REPO / relative)
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
    return sys.modules[name]


@functools.cache
def shared_registry():
    """Every quantity, built once per test session and loaded once per process: the
    parametrised modules need it at collection time, the fixture after (nothing mutates
    it). Variants come from the derivation cache, which is keyed by the content of every
    source a builder reads (safe to share); a cold cache derives them (about 65 s in one
    process) and fills it."""
    from derive.core.registry import Registry
    from derive.pipeline import cache

    return Registry.derive(store=cache.Store(cache.DEFAULT_DIR))


@functools.cache
def shared_comparisons() -> dict:
    """The comparisons with the paper, made once per test session (or loaded from the
    derivation cache, keyed by the content of the modules they are made in and the data
    they read)."""
    from derive.paper import compare_all
    from derive.pipeline import cache
    from derive.pipeline.run import comparisons_key

    key = comparisons_key()
    found = cache.load("errata", key, cache.DEFAULT_DIR)
    if not isinstance(found, dict) or not found:
        found = compare_all()
        if not found:  # the registry of comparisons is broken in this process: keep nothing
            raise RuntimeError("no comparison with the paper is declared in this process")
        cache.store("errata", key, found, cache.DEFAULT_DIR)
    return found


@pytest.fixture(scope="session")
def registry():
    return shared_registry()


def cache_with_shared_variants(folder: Path) -> Path:
    """A derivation cache in ``folder`` that starts with the shared cache's variants (keyed
    by content and shared by every scene: a run then derives nothing twice) and no rendered
    outputs (its emitters run)."""
    import shutil

    from derive.pipeline import cache

    if (cache.DEFAULT_DIR / "variant").is_dir():
        shutil.copytree(cache.DEFAULT_DIR / "variant", folder / "variant")
    return folder


@pytest.fixture(autouse=True, scope="session")
def _private_cache(tmp_path_factory):
    """Tests never read or write the developer's derivation cache, except through the
    session's registry and comparisons above (SHARED_KINDS: content-keyed, safe to share)."""
    folder = cache_with_shared_variants(tmp_path_factory.mktemp("derive-cache"))
    old = os.environ.get("VMELASTIC_CACHE")
    os.environ["VMELASTIC_CACHE"] = str(folder)
    yield folder
    if old is None:
        os.environ.pop("VMELASTIC_CACHE", None)
    else:
        os.environ["VMELASTIC_CACHE"] = old
