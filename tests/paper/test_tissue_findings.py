"""The disordered tissue's findings in ERRATA.md ("Beyond the paper"), decided in
derive/paper/tissue.py from the committed sweep (figures/tissue_sweep.json), and the figure's
data (figures/tissue_summary.json, written by figures/tissue.py from the same table with its
own code) checked against them."""

from __future__ import annotations

import json
import re

import mpmath
import pytest

from derive.paper import tissue
from derive.paper.compare import COMPARISONS
from tests.conftest import REPO

KEYS = ("disordered_onset", "disordered_critical_strain", "merkel_factor_three")


def _summary_name(label: str) -> str:
    """derive's group label -> the figure summary's key."""
    n = re.search(r"N = (\d+)|(\d+) cells", label)
    n = n.group(1) or n.group(2)
    if label.startswith("honeycomb"):
        return f"honeycomb-N{n}"
    return f"{'lloyd' if label.startswith('Lloyd') else 'raw'}-N{n}"


@pytest.fixture(scope="module")
def summary():
    return json.loads((REPO / "figures" / "tissue_summary.json").read_text())


def test_the_tissue_findings_are_beyond_the_paper_in_the_errata():
    text = (REPO / "ERRATA.md").read_text(encoding="utf-8")
    beyond = text.index("## Beyond the paper")
    for key in KEYS:
        c = COMPARISONS[key]()
        assert c.kind == "finding" and c.evidence
        assert text.index(f"*Key:* `{key}`") > beyond
        assert c.verdict.split(":")[0] in text[beyond:]


def test_the_honeycomb_control_has_the_mean_field_onset_and_factor_three():
    with mpmath.workdps(30):
        s6 = float(mpmath.sqrt(8 * mpmath.sqrt(3)))
    honey = [r for r in tissue.onsets() if r["tilings"].startswith("honeycomb")]
    assert honey and honey[0]["_sel"][0]["s0c_lower"] == pytest.approx(s6, abs=1e-12)
    assert COMPARISONS["disordered_onset"]().agrees
    rows = sorted((r for r in tissue.factors() if r["_honeycomb"]), key=lambda r: r["_g"])
    # F tends to 3 as gamma* -> 0, and falls as gamma* grows
    assert abs(float(rows[0]["_f"][0]) - 3) < 0.05
    assert float(rows[-1]["_f"][0]) < float(rows[0]["_f"][0])


def test_the_figure_data_agree_with_the_errata(summary):
    for row in tissue.onsets():
        got = summary["onset"][_summary_name(row["tilings"])]
        assert got["tilings"] == row["count"]
        assert got["mean"] == pytest.approx(float(row["_mean"]), abs=1e-9)
    for row in tissue.critical_strains():
        name = f"{_summary_name(row['tilings'])}-s0{row['s0']}-r{row['r']}"
        got = summary["critical_strain"][name]
        assert got["mean_field"] == pytest.approx(float(row["_star"]), rel=1e-12)
        if row["_mean"] is None:
            assert got["mean"] is None
        else:
            assert got["mean"] == pytest.approx(float(row["_mean"]), abs=1e-9)
    honey = {(f["s0"], f["r"]): f["factor"] for f in summary["factor_three"] if f["honeycomb"]}
    for row in tissue.factors():
        if row["_honeycomb"] and row["_f"]:
            assert honey[(float(row["s0"]), float(row["r"]))] == pytest.approx(
                float(row["_f"][0]), rel=1e-6)


def test_a_broken_table_is_refused_naming_the_row_and_field(tmp_path):
    path = tmp_path / "sweep.json"
    path.write_text(json.dumps({"rows": [{"kind": "onset", "ncells": 64, "seed": 0,
                                          "fewest_sides": 3, "s0c_lower": "4.5",
                                          "s0c_upper": 4.6, "at_bound": True}]}))
    with pytest.raises(ValueError, match=r"row 0 \(onset\): s0c_lower = '4.5'"):
        tissue.load_table(path)
    path.write_text("[1, 2]")
    with pytest.raises(ValueError, match="no 'rows' list"):
        tissue.load_table(path)
