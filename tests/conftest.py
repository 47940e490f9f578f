"""Shared fixtures: the repository root, and the registry derived once per session."""

from __future__ import annotations

import functools
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent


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
    """Tests never read or write the developer's derivation cache."""
    import os

    folder = tmp_path_factory.mktemp("derive-cache")
    old = os.environ.get("VMELASTIC_CACHE")
    os.environ["VMELASTIC_CACHE"] = str(folder)
    yield folder
    if old is None:
        os.environ.pop("VMELASTIC_CACHE", None)
    else:
        os.environ["VMELASTIC_CACHE"] = old
