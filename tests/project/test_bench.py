"""`make bench` runs bench/run.py: it must at least import (its helpers moved once and the
bench broke silently) and know a typical range for every argument it sweeps."""

from __future__ import annotations

import runpy

import pytest

from derive.core.registry import declarations
from tests.conftest import REPO


@pytest.fixture(scope="module")
def bench():
    return runpy.run_path(str(REPO / "bench" / "run.py"), run_name="bench_run")


def test_the_bench_and_its_floors_import(bench):
    assert callable(bench["main"])
    floors = runpy.run_path(str(REPO / "bench" / "floors.py"), run_name="bench_floors")
    assert floors


def test_the_memory_sweep_has_a_typical_range_for_every_argument_it_draws(bench):
    """Every real argument without a default of every public function (but the sphere's
    vertices, drawn on the sphere) has its range, and each range lies in the domain."""
    typical = bench["TYPICAL"]
    for name, decl in sorted(declarations().items()):
        if not decl.python:
            continue
        drawn = [a for a in decl.args if not a.notation.domain.integer and a.default is None]
        if drawn and drawn[0].name == "ax":
            continue
        for arg in drawn:
            assert arg.name in typical, f"{name}: no typical range for {arg.name!r}"
            low, high = typical[arg.name]
            domain = arg.notation.domain
            assert low < high
            for value in (low, high):  # a bound that depends on n is checked by the call
                lower, upper = domain.lower, domain.upper
                assert lower is None or not lower.is_number or value >= float(lower), name
                assert upper is None or not upper.is_number or value <= float(upper), name
