"""Errata emitter: ERRATA.md from the comparisons of derived and printed expressions."""

from __future__ import annotations

from pathlib import Path

import mpmath

from ..latex.printer import latex
from ..latex.text import escape
from ..staging import Staging, environment, header_lines

TEMPLATES = Path(__file__).parent / "templates"


def _cell(value) -> str:
    if isinstance(value, str):
        return value
    return mpmath.nstr(value, 15)


def emit(comparisons, staging: Staging, path: str = "ERRATA.md",
         table: str | None = "tex/errata.tex") -> None:
    env = environment(TEMPLATES)
    env.filters["tex"] = escape
    errata, agreements = [], []
    for c in comparisons:
        entry = {
            "name": c.name, "where": c.where, "printed_latex": c.printed_latex,
            "method": c.method, "verdict": c.verdict, "notes": c.notes, "kind": c.kind,
            "columns": list(c.columns),
            "rows": [[_cell(row.get(col, "")) for col in c.columns] for row in c.evidence],
            "corrected": latex(c.corrected, macros=False) if c.corrected is not None else "",
            "max_rel_diff": "" if c.max_rel_diff is None else mpmath.nstr(c.max_rel_diff, 3),
            "max_rel_diff_short": "" if c.max_rel_diff is None else f"{float(c.max_rel_diff):.2g}",
        }
        (agreements if c.agrees else errata).append(entry)
    staging.add(path, env.get_template("ERRATA.md.jinja").render(
        header=header_lines("derive/emit/errata/templates/ERRATA.md.jinja",
                            ["derive.errata", "derive.paper", "derive.exact"]),
        errata=errata, agreements=agreements))
    if table is not None:
        staging.add(table, env.get_template("errata.tex.jinja").render(
            header=header_lines("derive/emit/errata/templates/errata.tex.jinja",
                                ["derive.errata", "derive.paper", "derive.exact"]),
            errata=errata, agreements=agreements))
