"""Shared fixtures: the repository root, and the registry derived once per session."""

from __future__ import annotations

import functools
import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent


def pytest_configure(config):
    """Before any worker collects (with pytest-xdist, in the controller only): build the
    variants the derivation cache lacks, in parallel processes, so that every worker's
    collection loads the registry from the cache instead of deriving it."""
    if os.environ.get("PYTEST_XDIST_WORKER"):
        return
    from derive.core.registry import Selection
    from derive.pipeline import cache, parallel

    parallel.prebuild(None, Selection(), cache.DEFAULT_DIR, parallel.default_jobs(),
                      lambda _msg: None)


@functools.cache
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
