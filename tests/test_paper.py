"""The paper's printed expressions against the derivations (the ERRATA.md machinery)."""

from __future__ import annotations

import pytest

from derive.paper import compare_all

from .conftest import REPO


@pytest.fixture(scope="module")
def comparisons():
    return compare_all()


def test_printed_hexagon_perimeter_is_refuted_by_vertex_geometry(comparisons):
    c = comparisons["hexagon_perimeter"]
    assert not c.agrees
    assert "supports the derived form" in c.verdict
    for row in c.evidence:
        assert abs(row["derived"] - row["independent"]) < 1e-40
        assert abs(row["printed"] - row["independent"]) > 1e-3 * abs(row["independent"]) \
            or abs(float(row["theta"])) < 0.05


@pytest.mark.parametrize("name", ["isoperimetric_quotient", "polygon_area", "energy_main_text"])
def test_printed_forms_confirmed_symbolically(comparisons, name):
    c = comparisons[name]
    assert c.agrees and c.method.startswith("symbolic")


def test_appendix_energy_is_consistent_only_for_squares(comparisons):
    c = comparisons["energy_appendix"]
    assert not c.agrees
    unit = "unit edges (nu_alpha without ell0)"
    agreeing = [row["n"] for row in c.evidence if abs(row[unit] - row["independent"]) < 1e-40]
    assert agreeing == ["4"]
    assert all(abs(row["derived"] - row["independent"]) < 1e-40 for row in c.evidence)


def test_perimeter_depends_on_orientation_relative_to_shear_axis(comparisons):
    c = comparisons["orientation_invariance"]
    hexagon = [row for row in c.evidence if row["n"] == "6"]
    assert all(abs(row["p(phi = 0)"] - row["p(phi = pi/2)"]) > 1e-6 for row in hexagon)


def test_errata_file_lists_every_disagreement(comparisons):
    text = (REPO / "ERRATA.md").read_text()
    for c in comparisons.values():
        assert c.name in text
