"""The paper's printed expressions against the derivations (the ERRATA.md machinery)."""

from __future__ import annotations

import pytest

from tests.conftest import REPO, shared_comparisons


@pytest.fixture(scope="module")
def comparisons():
    return shared_comparisons()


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


def test_leading_shift_coefficients_match_the_models_at_large_n():
    """c in s0c ~ s0*(5)(1 - c/N): the geodesic pentagon's from its exact series against the
    closed form at N = 1e8, the corrected model's against the generated first-order series,
    the printed one against the pentagon shift as printed."""
    import mpmath

    import vmelastic as vm
    from derive.paper import printed as paper
    from derive.paper.sphere import leading_coefficients
    from reference import polygon as ref

    c = {k: float(v) for k, v in leading_coefficients().items()}
    big = mpmath.mpf(10) ** 8
    with mpmath.workdps(50):
        sstar = ref.isoperimetric_quotient(5)
        geodesic = big * (1 - ref.geodesic_shape_index(4 * mpmath.pi / big, 5) / sstar)
    assert abs(float(geodesic) - c["geodesic"]) < 1e-6
    first = 1e8 * (1 - float(vm.sphere_critical_shape_index(1e8, order=1))
                   / float(vm.isoperimetric_quotient(5)))
    assert abs(first - c["first"]) < 1e-6
    printed = float(paper.PENTAGON_SHIFT.expr.subs(paper.PENTAGON_SYMBOL, 10**8))
    assert abs(1e8 * (1 - printed / 3.812) - c["printed"]) < 1e-6
    assert 4.7 < c["geodesic"] / c["first"] < 4.9 and 1.1 < c["geodesic"] / c["printed"] < 1.3


def test_sphere_claims_are_decided_by_the_tilings(comparisons):
    down = comparisons["sphere_shift_downward"]
    assert down.agrees and down.kind == "statement" and "each equals" in down.notes
    fig = comparisons["fig2d_agreement"]
    assert not fig.agrees and len(fig.evidence) >= 5
    for row in fig.evidence:  # the tilings sit at the geodesic pentagon, not at the printed shift
        s0c, bar = float(row["tilings s0c"]), float(row["error bar"])
        assert abs(s0c - float(row["regular geodesic pentagon"])) <= bar + 1e-6
        assert abs(s0c - float(row["the paper's model, corrected"])) > 10 * bar


@pytest.mark.parametrize("key", ["compression_softens", "dilation_stiffens"])
def test_the_abstracts_moduli_claims_are_decided_by_the_vertex_built_cell(comparisons, key):
    """The evidence comes from the reference; the emitted moduli must say the same, and both
    claims hold for the measured moduli: past eps* under compression the tension vanishes,
    the tilt-relaxed bulk modulus falls and the softest shear modulus falls to zero; under
    dilation the reverse."""
    import vmelastic as vm

    c = comparisons[key]
    assert c.agrees and c.verdict.startswith("Confirmed")
    for above, below in zip(c.evidence[::2], c.evidence[1::2], strict=True):
        s0, r = float(above["s0"]), float(above["r"])
        star = vm.critical_strain(s0, r)
        for row, eps in ((above, star + 0.02), (below, star - 0.02)):
            assert vm.relaxed_bulk_modulus(eps, s0, r) == pytest.approx(
                float(row["K (tilt relaxed)"]), rel=1e-9)
            assert vm.tensor_bulk_modulus(eps, s0, r) == pytest.approx(
                float(row["K (tilt held)"]), rel=1e-9)
            assert vm.simple_shear_modulus(eps, s0, r) == pytest.approx(
                float(row["mu_xy (simple shear, held)"]), rel=1e-9)
            assert vm.softest_shear_modulus(eps, s0, r) == pytest.approx(
                float(row["mu_min (held)"]), rel=1e-9, abs=1e-15)
        assert below["K (tilt relaxed)"] < above["K (tilt relaxed)"]
        assert below["r (p - s0)"] == 0 < above["r (p - s0)"]
        assert below["mu_min (held)"] == 0 < above["mu_min (held)"]
        # with the tilt held the single cell is stiffer across its tilt below eps*
        assert below["mu_max (held)"] > above["mu_max (held)"]


def test_non_affine_relaxation_softens_shear_by_a_third_on_the_rigid_branch(comparisons):
    """The relaxed honeycomb's shear modulus, read from its energy, its virial stress and its
    Hessian, is 2/3 of the affine cell's wherever the cell is rigid, positive under tension
    and 0 about the tilted state; its Young's modulus is lower at rest."""
    c = comparisons["nonaffine_softening"]
    assert c.agrees
    readings = ("mu (tissue, d2E/dg2)", "mu (tissue, virial)", "mu (tissue, Hessian)")
    for row in c.evidence:
        scale = abs(row["mu (cell, affine)"])
        for reading in readings:
            assert row[reading] == pytest.approx(row["mu derived"], abs=1e-6 * scale)
        if row["branch"] == "rigid":
            assert row["mu (tissue, virial)"] / row["mu (cell, affine)"] == pytest.approx(
                2 / 3, rel=1e-6)
            assert row["E (tissue)"] < row["E (cell)"]
        else:
            assert row["mu derived"] == 0
    assert any(float(row["eps"]) > 0 and row["branch"] == "rigid" for row in c.evidence)


def test_the_coverage_table_has_a_row_for_every_displayed_equation(comparisons):
    """Each align/equation environment of the paper's source, in order, by its first line;
    every key a row names is a comparison, and ERRATA.md shows the table."""
    import re

    from derive.paper.coverage import COVERAGE
    from tests.conftest import REPO

    source = (REPO.parent / "shared" / "paper" / "finite-elasticity-vertex-model.tex")
    if not source.is_file():
        pytest.skip("the paper's source is not beside the repository")
    lines = source.read_text(encoding="utf-8").splitlines()
    displays = [k for k, line in enumerate(lines, 1)
                if re.search(r"\\begin\{(align|equation)\*?\}", line)]
    assert [row[0] for row in COVERAGE] == displays
    for _, what, keys, reason in COVERAGE:
        assert keys or reason, what
        assert all(key in comparisons for key in keys), what
    text = (REPO / "ERRATA.md").read_text(encoding="utf-8")
    from derive.paper.coverage import CLAIMS, NOT_CLAIMS

    assert text.count("\n| line ") == len(COVERAGE) + len(CLAIMS) + len(NOT_CLAIMS)


def test_every_claim_row_names_words_of_its_line_and_a_verdict(comparisons):
    """Each prose claim's row points at a line that has its words, in the source's order, and
    is decided by comparisons that exist or says what else checks it."""
    from derive.paper.coverage import CLAIMS
    from tests.conftest import REPO

    source = (REPO.parent / "shared" / "paper" / "finite-elasticity-vertex-model.tex")
    if not source.is_file():
        pytest.skip("the paper's source is not beside the repository")
    lines = source.read_text(encoding="utf-8").splitlines()
    assert [row[0] for row in CLAIMS] == sorted(row[0] for row in CLAIMS)
    for where, words, what, keys, reason in CLAIMS:
        assert words in lines[where - 1], (where, words)
        assert keys or reason, what
        assert all(key in comparisons for key in keys), what
    # every statement the comparisons decide is some claim's or display's verdict
    from derive.paper.coverage import COVERAGE

    named = {key for row in CLAIMS + COVERAGE for key in row[-2]}
    statements = {k for k, c in comparisons.items() if c.kind == "statement"}
    assert statements <= named, statements - named


def test_a_finding_beyond_the_paper_has_its_own_section_and_evidence(comparisons):
    """Where Poisson's ratio is negative: the paper states nothing, so it is neither an
    erratum nor a confirmation; the vertex-built cells' signs agree with the derived rule."""
    from tests.conftest import REPO

    c = comparisons["negative_poissons_ratio"]
    assert c.kind == "finding" and c.agrees
    rigid = [row for row in c.evidence if row["branch"] == "rigid"]
    assert any(float(row["nu (vertex-built)"]) < 0 for row in rigid)
    assert any(float(row["nu (vertex-built)"]) > 0 for row in rigid)
    text = (REPO / "ERRATA.md").read_text(encoding="utf-8")
    beyond = text.index("## Beyond the paper")
    assert text.index("### Where Poisson's ratio is negative") > beyond
    assert "Where Poisson's ratio is negative" not in text[:beyond]


def test_a_coverage_row_of_another_shape_is_refused_not_misread():
    """A display's row is (where, what, keys, reason), a claim's (where, words, what, keys,
    reason): the errata read both by their shape, and any other is an error naming the line
    (read by position from the end, a row that grew a field would have been misread)."""
    from derive.emit.errata.emitter import _coverage_rows

    display = (12, "the perimeter", (), "shown by the tests")
    claim = (40, "small r", "ell ~ 1 for small r", (), "checked")
    rows = _coverage_rows([display, claim], [], [])
    assert [r["what"] for r in rows] == ["the perimeter", "ell ~ 1 for small r"]
    with pytest.raises(ValueError, match="line 7 has 6 fields"):
        _coverage_rows([(7, "words", "what", (), "reason", "extra")], [], [])
    with pytest.raises(ValueError, match="unknown comparisons"):
        _coverage_rows([(9, "what", ("no_such_key",), "")], [], [])


def test_the_christoffel_relation_holds_and_the_chain_breaks_at_the_metric(comparisons):
    c = comparisons["christoffel_derivative"]
    assert c.agrees and "16 of the 16" in c.notes
    assert all(row["d_l Gamma^k_ij (exact)"] == row["-(R^k_ijl + R^k_jil)/3"]
               for row in c.evidence)
    assert not comparisons["metric_second_derivative"].agrees


def test_the_printed_2d_metric_has_the_wrong_sign_and_twice_the_size(comparisons):
    c = comparisons["metric_2d"]
    assert not c.agrees and "-2 times" in c.verdict
    det = c.evidence[-1]
    assert det["printed (R = 2 K_G)"] == "2*K*r2/3 + 1"
    assert det["exact, first order"] == "-K*r2/3 + 1"


def test_the_printed_stationarity_condition_lacks_the_factor_r(comparisons):
    c = comparisons["stationarity_condition"]
    assert not c.agrees
    for row in c.evidence:
        assert abs(row["derived"] - row["independent"]) < 1e-40 * abs(row["independent"])
        assert float(row["derived"] / row["printed"]) == pytest.approx(float(row["r"]),
                                                                          rel=1e-5)


def test_the_printed_beta_is_the_quartic_coefficient_in_tan_theta(comparisons):
    """derived beta = printed + 4 alpha/3 at every point, and appendix C's orientation has
    its own beta (the vertex-built cell at phi = 0 agrees with it)."""
    c = comparisons["landau_beta"]
    assert "SymPy: identical" in c.notes and "identical to the derived beta" in c.notes
    for row in c.evidence:
        assert abs(row["printed + 4 alpha/3"] - row["derived"]) < 1e-40 * abs(row["derived"])
        assert abs(row["phi = 0 (appendix C)"] - row["phi = 0, independent"]) < 1e-30
        assert abs(row["phi = 0 (appendix C)"] - row["derived"]) > 1e-3


def test_the_hexagon_at_fifteen_degrees_is_not_even_in_theta(comparisons):
    rows = {row["theta"]: row for row in comparisons["orientation_invariance"].evidence
            if row["n"] == "6"}
    for th in ("0.2", "0.6"):
        plus, minus = rows[th], rows["-" + th]
        assert abs(plus["p(phi = pi/(2n))"] - minus["p(phi = pi/(2n))"]) > 1e-4
        assert plus["p(phi = 0)"] == minus["p(phi = 0)"]
        assert plus["p(phi = pi/2)"] == minus["p(phi = pi/2)"]


def test_the_explicit_bulk_modulus_read_with_total_derivatives_needs_only_its_area_term(
        comparisons):
    for row in comparisons["bulk_modulus_formula"].evidence:
        fixed = row["total, area term corrected"]
        assert abs(fixed - row["independent"]) < 1e-12 * abs(row["independent"])
        if row["branch"].startswith("floppy"):
            assert abs(row["partial, a_cell = ell^2"] - row["independent"]) > 1


def test_three_references_of_the_prose_point_at_the_wrong_display_or_figure(comparisons):
    c = comparisons["cross_references"]
    assert not c.agrees
    assert [row["source line"] for row in c.evidence if row["verdict"] == "wrong"] == [
        "156", "205", "340"]


def test_the_geodesic_polygon_coefficient_changes_sign_between_seven_and_eight_sides(
        comparisons):
    rows = {row["model"]: row["first-order coefficient in kappa"]
            for row in comparisons["bertrand_diguet_puiseux"].evidence}
    assert float(rows["geodesic polygon, n = 7"]) > 0 > float(rows["geodesic polygon, n = 8"])
    assert "n <= 7" in comparisons["bertrand_diguet_puiseux"].verdict
