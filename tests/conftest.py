"""Shared fixtures: the repository root, and the registry derived once per session."""

from __future__ import annotations

import functools
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent


@functools.cache
def shared_registry():
    """Every quantity, derived once per test session without the cache (about 90 s): the
    parametrised modules need it at collection time, the fixture after."""
    from derive.registry import Registry

    return Registry.derive()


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
