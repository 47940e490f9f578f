"""Errata emitter: ERRATA.md from the comparisons of derived and printed expressions."""

from __future__ import annotations

from pathlib import Path

import mpmath

from .. import EmitInputs
from ..latex.printer import latex
from ..latex.text import escape
from ..staging import Staging, environment, header_lines

TEMPLATES = Path(__file__).parent / "templates"


def _cell(value) -> str:
    if isinstance(value, str):
        return value
    return mpmath.nstr(value, 15)


class ErrataEmitter:
    """ERRATA.md and the tables of tex/errata.tex, from the comparisons."""

    name = "errata"

    def emit(self, inputs: EmitInputs, staging: Staging) -> None:
        if inputs.comparisons is None:
            raise ValueError("the errata emitter needs the comparisons (scene output 'errata')")
        emit_errata(list(inputs.comparisons.values()), staging, about=inputs.about_errata,
                    sources=list(inputs.errata_sources), coverage=inputs.coverage,
                    claims=inputs.claims, not_claims=inputs.not_claims,
                    census=inputs.census)


EMITTER = ErrataEmitter()


def _coverage_rows(coverage, errata: list[dict], agreements: list[dict]) -> list[dict]:
    """One row per display or claim ((where, what, keys, reason), or (where, words, what,
    keys, reason) for a claim): its verdicts from the entries it names (erratum E<n> or
    confirmed), or the reason none decides it. A key no comparison has is an error."""
    verdict = {e["key"]: f"erratum E{k}" for k, e in enumerate(errata, 1)}
    verdict.update({a["key"]: "confirmed" for a in agreements})
    rows = []
    for row in coverage:
        if len(row) == 4:
            where, what, keys, reason = row
        elif len(row) == 5:
            where, _words, what, keys, reason = row
        else:
            raise ValueError(f"coverage row of line {row[0] if row else '?'} has {len(row)} "
                             "fields: a display has 4 (where, what, keys, reason), a claim 5 "
                             "(where, words, what, keys, reason)")
        missing = [key for key in keys if key not in verdict]
        if missing:
            raise ValueError(f"coverage of line {where} names unknown comparisons {missing}")
        decided = "; ".join(f"{verdict[key]} (`{key}`)" for key in keys)
        text = "; ".join(part for part in (decided, reason) if part) or "-"
        rows.append({"where": f"line {where}", "what": what.replace("|", "\\|"),
                     "verdict": text.replace("|", "\\|")})
    return rows


def emit_errata(comparisons, staging: Staging, path: str = "ERRATA.md",
                table: str | None = "tex/errata.tex", about: str = "",
                sources: list[str] | None = None, coverage=(), claims=(), not_claims=(),
                census: str = "") -> None:
    sources = sources or ["derive.paper"]
    env = environment(TEMPLATES)
    env.filters["tex"] = escape
    errata, agreements, findings = [], [], []
    for c in comparisons:
        entry = {
            "key": c.key, "name": c.name, "where": c.where, "printed_latex": c.printed_latex,
            "method": c.method, "verdict": c.verdict, "notes": c.notes, "kind": c.kind,
            "columns": list(c.columns),
            "rows": [[_cell(row.get(col, "")) for col in c.columns] for row in c.evidence],
            "corrected": latex(c.corrected, macros=False) if c.corrected is not None else "",
            "max_rel_diff": "" if c.max_rel_diff is None else mpmath.nstr(c.max_rel_diff, 3),
            "max_rel_diff_short": "" if c.max_rel_diff is None else f"{float(c.max_rel_diff):.2g}",
        }
        if c.kind == "finding":
            findings.append(entry)
        else:
            (agreements if c.agrees else errata).append(entry)
    staging.add(path, env.get_template("ERRATA.md.jinja").render(
        header=header_lines("derive/emit/errata/templates/ERRATA.md.jinja",
                            sources),
        errata=errata, agreements=agreements, findings=findings, about=about,
        coverage=_coverage_rows(coverage, errata, agreements),
        claims=_coverage_rows(claims, errata, agreements),
        not_claims=[{"where": f"line {where}", "words": words.replace("|", "\\|"),
                     "why": why.replace("|", "\\|")} for where, words, why in not_claims],
        census=census,
        statements=[e for e in errata + agreements if e["kind"] == "statement"]))
    if table is not None:
        staging.add(table, env.get_template("errata.tex.jinja").render(
            header=header_lines("derive/emit/errata/templates/errata.tex.jinja",
                                sources),
            errata=errata, agreements=agreements))
