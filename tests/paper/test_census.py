"""The census of the paper: every sentence that carries a number, a comparison or a claim is a
row of the claims table or of the reasoned "not a claim" list, every display a row of the
displays' table, every reference to an equation or a figure a row of the references' table,
and ERRATA.md states these counts. Needs the paper's source beside the repository (skips
without it unless VMELASTIC_REQUIRE_TEX=1)."""

from __future__ import annotations

import os

import pytest

from derive.paper import census, coverage, equation_numbers, references
from tests.conftest import REPO

SOURCE = REPO.parent / "shared" / "paper" / "finite-elasticity-vertex-model.tex"


@pytest.fixture(scope="module")
def paper():
    if not SOURCE.is_file():
        if os.environ.get("VMELASTIC_REQUIRE_TEX") == "1":
            pytest.fail(f"{SOURCE} not found but VMELASTIC_REQUIRE_TEX=1")
        pytest.skip("the paper's source is not beside the repository")
    text = SOURCE.read_text(encoding="utf-8")
    lines = text.splitlines(keepends=True)
    offsets = [0]
    for line in lines:
        offsets.append(offsets[-1] + len(line))
    return text, text.splitlines(), offsets, census.sentences(text)


def _rows():
    return [(row[0], row[1], "claim") for row in coverage.CLAIMS] + [
        (row[0], row[1], "not a claim") for row in coverage.NOT_CLAIMS]


def test_every_checkable_sentence_is_a_row_of_a_table(paper):
    text, lines, offsets, sentences = paper
    missing = []
    for s in sentences:
        if census.checkable(s) and not any(
                census.located(lines, line, words, s, offsets) for line, words, _ in _rows()):
            missing.append(f"line {s.line}: {s.text[:100]} ({census.checkable(s)})")
    assert not missing, "\n".join(missing)


def test_every_row_locates_a_sentence_and_none_is_both_claim_and_not(paper):
    text, lines, offsets, sentences = paper
    by_kind: dict[int, set[str]] = {}
    for line, words, kind in _rows():
        found = [k for k, s in enumerate(sentences)
                 if census.located(lines, line, words, s, offsets)]
        assert found, f"line {line}: {words!r} is in no sentence of that line"
        by_kind.setdefault(found[0], set()).add(kind)
    assert not [k for k, kinds in by_kind.items() if len(kinds) > 1]
    for line, _words, reason in coverage.NOT_CLAIMS:
        assert reason.strip(), line


def test_every_reference_is_a_row_of_the_references_table(paper):
    text, *_ = paper
    found = census.references(text)
    assert found == [(row[0], row[1]) for row in references.REFERENCES]


def test_every_display_is_a_row_and_the_counts_are_the_source_s(paper):
    text, _lines, _offsets, sentences = paper
    displays = sorted({row[0] for row in equation_numbers.ROWS})
    assert [row[0] for row in coverage.COVERAGE] == displays
    assert equation_numbers.CENSUS == {
        "sentences": len(sentences),
        "checkable": sum(bool(census.checkable(s)) for s in sentences),
        "references": len(census.references(text))}


def test_errata_state_what_the_census_covers():
    errata = (REPO / "ERRATA.md").read_text(encoding="utf-8")
    assert coverage.census_summary() in " ".join(errata.split()) or \
        coverage.census_summary() in errata
    rows = errata.count("\n| line ")
    assert rows == len(coverage.COVERAGE) + len(coverage.CLAIMS) + len(coverage.NOT_CLAIMS)


def test_the_word_list_flags_numbers_comparisons_and_claims_only():
    def one(text: str) -> list[str]:
        return census.checkable(census.Sentence(1, 0, len(text), text))

    assert one("We conclude with discussion in section VI.") == []
    assert one("The value is 3.812 here.")[0] == "number"
    assert one("The bulk modulus drops at the transition.") == ["comparison: drop"]
    assert one("This implies that it is so.") == ["claim: impl"]
    assert one("See \\cite{x2020} and \\ref{eq:a1}.") == []
    text = "First one. Then Eq. 3 (the energy) and Fig. 2 apply, e.g. here. Last $x$ one."
    assert [s.text for s in census.sentences(
        "\\begin{document}\n" + text + "\n\\bibliography{x}")] == [
        "First one.", "Then Eq. 3 (the energy) and Fig. 2 apply, e.g. here.",
        "Last $x$ one."]
