"""Section V's claims about cells on a sphere, decided by the vertex model on the sphere.

The evidence is the table that ``make sphere`` writes (figures/sphere_thresholds.json: the
compatibility threshold s0c of Goldberg and Voronoi tilings of N unit cells, by bisection on
the relaxed energy; simulation/). It is read as data (JSON, checked field by field), and the
models beside it are evaluated here at 50 digits: the printed eq:pentagonshift, the paper's own
model
carried out correctly (erratum 'pentagon_shift'), and the regular geodesic pentagon by
spherical trigonometry (reference.polygon).
"""

from __future__ import annotations

import json
import math
from functools import cache
from itertools import pairwise
from pathlib import Path

import mpmath
import sympy as sp

from reference import polygon as ref

from ..core.symbols import curvature_area
from ..physics import curvature as curv
from . import DATA, ROOT
from . import printed as paper
from .citations import eq
from .compare import DPS, Comparison, comparison
from .curved import pentagon_models

#: the table of thresholds (written by make sphere, committed; an input of the errata)
TABLE = ROOT / DATA[0]

_ROW_FIELDS = {"tiling": str, "kind": str, "cells": int, "s0c": float, "error": float,
               "fewest_sides": int}


def load_table(path: Path = TABLE) -> list[dict]:
    """The rows of the thresholds table, each checked: a ValueError names the file, the row
    and the field that is missing or wrong (JSON only: nothing in it can run)."""
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as err:
        raise ValueError(f"{path}: not a readable JSON table of thresholds ({err}); "
                         "make sphere writes it") from None
    rows = data.get("rows") if isinstance(data, dict) else None
    if not isinstance(rows, list) or not rows:
        raise ValueError(f"{path}: no 'rows' list of thresholds")
    for i, row in enumerate(rows):
        if not isinstance(row, dict):
            raise ValueError(f"{path}: row {i} is {type(row).__name__}, not an object")
        for name, kind in _ROW_FIELDS.items():
            value = row.get(name)
            ok = (isinstance(value, kind) and not isinstance(value, bool)) or (
                kind is float and isinstance(value, int) and not isinstance(value, bool))
            if not ok or (kind is float and not math.isfinite(value)):
                raise ValueError(f"{path}: row {i} ({row.get('tiling', '?')}): {name} = "
                                 f"{value!r} is not a finite {kind.__name__}")
        if row["kind"] not in ("ordered", "disordered"):
            raise ValueError(f"{path}: row {i}: kind = {row['kind']!r}, not 'ordered' or "
                             "'disordered'")
        if row["cells"] < 12 or row["error"] < 0:
            raise ValueError(f"{path}: row {i}: cells = {row['cells']} (at least 12) or "
                             f"error = {row['error']} (not negative) out of range")
    return rows


@cache
def leading_coefficients() -> dict[str, sp.Expr]:
    """c in s0c ~ s0*(5) (1 - c/N) for large N: the regular geodesic pentagon's (exact, from
    its derived series), the paper's model carried out correctly, and eq:pentagonshift as printed
    (whose prefactor 3.812 stands for s0*(5))."""
    sstar = sp.sqrt(20 * sp.tan(sp.pi / 5))
    geodesic = -curv.geodesic_shape_index_series(1, 5).coeff(curvature_area, 1) * 4 * sp.pi / sstar
    r2 = 1 / (5 * sp.cos(sp.pi / 5) ** 2 * sp.tan(sp.pi / 5))
    first = (7 + sp.sqrt(5)) / 144 * 4 * sp.pi * r2 / 2
    printed = (7 + sp.sqrt(5)) / 36 * 4 * sp.pi / sp.Float("2.377", DPS) / 2
    return {"geodesic": geodesic, "first": first, "printed": printed}


def _ordered(rows: list[dict]) -> list[dict]:
    return sorted((r for r in rows if r["kind"] == "ordered"), key=lambda r: r["cells"])


def _fmt(x, digits: int = 6) -> str:
    return mpmath.nstr(mpmath.mpf(x), digits)


@comparison("sphere_shift_downward")
def _sphere_downward() -> Comparison:
    rows = load_table()
    ordered = _ordered(rows)
    with mpmath.workdps(DPS):
        sstar = ref.isoperimetric_quotient(5)
        below = [r for r in ordered if r["s0c"] + r["error"] < sstar]
        falling = all(a["s0c"] < b["s0c"] for a, b in pairwise(ordered))
        bound = all(abs(r["s0c"] - pentagon_models(r["cells"])["geodesic"]) <= r["error"]
                    for r in ordered)
        coeff = {k: sp.N(v, 6) for k, v in leading_coefficients().items()}
        disordered = [r for r in rows if r["kind"] == "disordered"]
        above = sum(r["s0c"] > sstar for r in disordered)
        at_fewest = sum(abs(r["s0c"] - ref.geodesic_shape_index(
            4 * mpmath.pi / r["cells"], r["fewest_sides"])) <= r["error"] for r in disordered)
    agrees = bool(ordered) and len(below) == len(ordered) and falling
    span = f"N = {ordered[0]['cells']}..{ordered[-1]['cells']}" if ordered else "none"
    return Comparison(
        "The rigidity transition on the sphere is shifted downward by curvature",
        f"section I and section V, {eq('pentagon_shift')}", paper.STATEMENT_SPHERE_DOWNWARD,
        sp.Integer(0), sp.Integer(0), agrees=agrees,
        method=f"the vertex model on the sphere, {len(ordered)} Goldberg tilings ({span}; "
        "figures/sphere_thresholds.json, make sphere)", kind="statement",
        notes=f"Every Goldberg tiling (12 pentagons, the rest hexagons) has s0c below "
        f"s0*(5) = {_fmt(sstar)} by more than its error bar"
        f"{', and s0c rises with N' if falling else ''}; "
        f"{'each equals' if bound else 'not every one equals'} the shape index of the "
        "regular geodesic pentagon of unit area within its bisection error. Why: a tiling "
        "with three cells at each vertex has a cell of at most five sides (mean 6 - 12/N), "
        "and a geodesic k-gon of unit area has P/sqrt(A) at least the regular one's, which "
        "falls with k; so s0c >= the regular geodesic pentagon's for every such tiling, and "
        "the Goldberg tilings attain the bound. For large N, s0c ~ s0*(5) (1 - c/N) with c "
        f"= {coeff['geodesic']} (the geodesic pentagon's exact series); "
        f"{eq('pentagon_shift')} as printed "
        f"has c = {coeff['printed']} and the paper's model, carried out correctly, c = "
        f"{coeff['first']}: the direction is right, the size comes from the geometry of "
        f"geodesic cells, not from the model. Voronoi tilings of random points with fixed "
        f"topology are not shifted downward ({above} of {len(disordered)} above s0*(5)): "
        "their threshold is set by their fewest-sided cells, at the regular geodesic "
        f"polygon of that many sides for {at_fewest} of them, above it for the others, where "
        "the few-sided cells' neighbourhoods keep them from being regular (at N = 1000, a "
        "triangle beside a square).")


@comparison("fig2d_agreement")
def _fig2d() -> Comparison:
    rows = load_table()
    ordered = _ordered(rows)
    evidence, dev = [], {"printed": [], "first": []}
    with mpmath.workdps(DPS):
        for r in ordered:
            m = pentagon_models(r["cells"])
            s0c = mpmath.mpf(r["s0c"])
            for k in dev:
                dev[k].append(abs(m[k] - s0c) / max(mpmath.mpf(r["error"]), mpmath.mpf(1e-30)))
            evidence.append({"N": str(r["cells"]), "tilings s0c": _fmt(s0c, 7),
                             "error bar": mpmath.nstr(mpmath.mpf(r["error"]), 2),
                             f"{eq('pentagon_shift')} as printed": m["printed"],
                             "the paper's model, corrected": m["first"],
                             "regular geodesic pentagon": m["geodesic"]})
        exact = leading_coefficients()
        coeff = {k: sp.N(v, 6) for k, v in exact.items()}
        ratio_first = sp.N(exact["geodesic"] / exact["first"], 3)
        ratio_printed = sp.N(exact["geodesic"] / exact["printed"], 3)
    worst = {k: mpmath.nstr(max(v), 3) if v else "-" for k, v in dev.items()}
    return Comparison(
        f"Agreement of {eq('pentagon_shift')} with the vertex model on the sphere (Fig. 2 D)",
        "section V (Fig. 2 D) and section VI", paper.STATEMENT_FIG2D,
        sp.Integer(0), sp.Integer(0), agrees=False,
        method="thresholds of Goldberg tilings by the vertex model on the sphere "
        "(figures/sphere_thresholds.json, make sphere) against the models at 50 digits",
        evidence=evidence, columns=tuple(evidence[0]) if evidence else (), kind="statement",
        verdict="Sussman's data are not public, so the claim is checked against the tilings "
        "whose threshold the vertex model gives exactly. There the agreement of the printed "
        f"curve is a coincidence of errors: the paper's model, carried out correctly "
        f"(erratum 'pentagon_shift'), misses the shift by a factor {ratio_first} at large N "
        f"(c = {coeff['first']} against {coeff['geodesic']}, s0c ~ s0*(5)(1 - c/N)), up to "
        f"{worst['first']} error bars; the printed factor of 4 brings it to within a factor "
        f"{ratio_printed} (c = {coeff['printed']}), still up to {worst['printed']} error "
        "bars off. What agrees with every ordered tiling is the regular geodesic pentagon of "
        "unit area (sphere_geodesic_shape_index), the exact lower bound of the threshold.",
        notes="The tilings have fixed topology, three cells at each vertex and N = 10 T + 2 "
        "cells; error bars are the bisection's half-width.")
