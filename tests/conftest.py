"""Shared fixtures: the repository root, and the registry derived once per session."""

from __future__ import annotations

import functools
import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
#: set by pytest_configure: "1" when this session derived every variant from an empty cache
FRESH_THIS_SESSION = "VMELASTIC_TEST_DERIVED_AFRESH"


def pytest_configure(config):
    """Before any worker collects (with pytest-xdist, in the controller only): build the
    variants the derivation cache lacks, in parallel processes, so that every worker's
    collection loads the registry from the cache instead of deriving it."""
    if os.environ.get("PYTEST_XDIST_WORKER"):
        return
    from derive.core.registry import Selection, variant_specs
    from derive.pipeline import cache, parallel

    keys = [cache.variant_key(d, k) for d, k, _ in variant_specs(None, Selection())]
    cold = not any(cache.has("variant", key, cache.DEFAULT_DIR) for key in keys)
    parallel.prebuild(None, Selection(), cache.DEFAULT_DIR, parallel.default_jobs(),
                      lambda _msg: None)
    # every variant was derived afresh just now (a fresh clone): the freshness test may use
    # them instead of deriving everything a second time (tests/test_pipeline.py)
    os.environ[FRESH_THIS_SESSION] = "1" if cold else "0"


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


def shared_registry():
    """Every quantity, built once per test session: the parametrised modules need it at
    collection time, the fixture after. Variants come from the derivation cache, which is
    keyed by the content of every source a builder reads (safe to share); a cold cache
    derives them (about 100 s) and fills it."""
    from derive.core.registry import Registry
    from derive.pipeline import cache

    return Registry.derive(store=cache.Store(cache.DEFAULT_DIR))


@pytest.fixture(scope="session")
def registry():
    return shared_registry()


@pytest.fixture(autouse=True, scope="session")
def _private_cache(tmp_path_factory):
    """Tests never read or write the developer's derivation cache, except the session's
    registry above (content-keyed variants, safe to share)."""

    import shutil

    from derive.pipeline import cache

    folder = tmp_path_factory.mktemp("derive-cache")
    # the derived variants are keyed by content and shared by every scene: start from them,
    # so that the scene tests derive nothing twice; rendered outputs start empty
    if (cache.DEFAULT_DIR / "variant").is_dir():
        shutil.copytree(cache.DEFAULT_DIR / "variant", folder / "variant")
    old = os.environ.get("VMELASTIC_CACHE")
    os.environ["VMELASTIC_CACHE"] = str(folder)
    yield folder
    if old is None:
        os.environ.pop("VMELASTIC_CACHE", None)
    else:
        os.environ["VMELASTIC_CACHE"] = old
