"""Shared fixtures: the repository root, and the registry derived once per session."""

from __future__ import annotations

from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="session")
def registry():
    from derive.registry import Registry

    return Registry.derive()
