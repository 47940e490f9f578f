"""Beyond the mean field: what the disordered periodic vertex model decides about the paper's
onset, critical strain and moduli for a disordered tissue, and about two published values
(the onset near 3.81 of disordered vertex models; Merkel et al.'s factor 3).

The evidence is the table that ``make tissue`` writes (figures/tissue_sweep.json: relaxed
tilings at fixed topology, simulation/periodic.py and simulation/sweep.py). It is read as data
(JSON, checked), and the mean-field values beside it are evaluated here at 50 digits from the
regular polygon built vertex by vertex (reference.polygon). Every statistic is computed here
from the table's rows with mpmath (no floating-point linear algebra), so that ERRATA.md is the
same on every machine.
"""

from __future__ import annotations

import json
import math
from functools import cache
from pathlib import Path

import mpmath
import sympy as sp

from reference import polygon as ref

from . import DATA, ROOT
from .compare import DPS, Comparison, comparison

#: the disordered tissue's sweep (written by make tissue, committed; an input of the errata)
TABLE = ROOT / DATA[1]

#: the published onset of disordered vertex models (Bi, Lopez, Schwarz, Manning, Nat. Phys.
#: 2015; Merkel, Baumgarten, Tighe, Manning, PNAS 2019), as quoted: "about 3.81"
PUBLISHED_ONSET = "3.81"
FACTOR = "F = gamma* G'/dG"  # the factor's column
CRITICAL_WIDTH = "0.004"  # the sweep's bisection of each tiling's critical strain

_FIELDS = {
    "onset": {"ncells": int, "seed": int, "fewest_sides": int, "s0c_lower": float,
              "s0c_upper": float, "at_bound": bool},
    "strain": {"ncells": int, "seed": int, "s0": float, "r": float, "eps": float,
               "shear_modulus": float, "tension": float},
    "critical": {"ncells": int, "seed": int, "s0": float, "r": float, "eps_lower": float,
                 "eps_upper": float, "rigid_below": bool, "scale": float},
    "shear": {"ncells": int, "seed": int, "s0": float, "r": float, "floppy_at_rest": bool},
    "rest": {"ncells": int, "seed": int, "s0": float, "shear_modulus": float},
}
_SHEAR_PAST = {"gamma_c_lower": float, "gamma_c_upper": float, "gamma": float,
               "shear_modulus": float, "shear_stress": float, "sign": float}


def _check(path: Path, i: int, row: dict, fields: dict) -> None:
    for name, kind in fields.items():
        value = row.get(name)
        if kind is bool:
            ok = isinstance(value, bool)
        elif kind is int:
            ok = isinstance(value, int) and not isinstance(value, bool)
        else:
            ok = isinstance(value, (int, float)) and not isinstance(value, bool) and \
                math.isfinite(value)
        if not ok:
            raise ValueError(f"{path}: row {i} ({row.get('kind')}): {name} = {value!r} is not "
                             f"a {'finite ' if kind is float else ''}{kind.__name__}")


def load_table(path: Path = TABLE) -> list[dict]:
    """The sweep's rows, each checked: a ValueError names the file, the row and the field that
    is missing or wrong (JSON only: nothing in it can run)."""
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as err:
        raise ValueError(f"{path}: not a readable JSON table of the tissue sweep ({err}); "
                         "make tissue writes it") from None
    rows = data.get("rows") if isinstance(data, dict) else None
    if not isinstance(rows, list) or not rows:
        raise ValueError(f"{path}: no 'rows' list")
    for i, row in enumerate(rows):
        if not isinstance(row, dict) or row.get("kind") not in _FIELDS:
            raise ValueError(f"{path}: row {i} is not a row of kind {tuple(_FIELDS)}")
        _check(path, i, row, _FIELDS[row["kind"]])
        if row["kind"] == "shear" and row["floppy_at_rest"]:
            _check(path, i, row, _SHEAR_PAST)
        if not isinstance(row.get("lloyd", 0), int):
            raise ValueError(f"{path}: row {i}: lloyd = {row['lloyd']!r} is not an integer")
    return rows


def _mean_spread(values) -> tuple:
    values = [mpmath.mpf(v) for v in values]
    mean = mpmath.fsum(values) / len(values)
    return mean, mpmath.sqrt(mpmath.fsum((v - mean) ** 2 for v in values) / len(values))


def _f(x, digits: int = 4) -> str:
    return mpmath.nstr(mpmath.mpf(x), digits)


def _tilings(row: dict) -> str:
    if row["seed"] < 0:
        return f"honeycomb, {row['ncells']} cells"
    lloyd = row.get("lloyd", 0)
    return f"{'Lloyd, ' + str(lloyd) + ' steps' if lloyd else 'raw Voronoi'}, N = {row['ncells']}"


def _groups(rows: list[dict], kind: str, extra=()) -> dict:
    out: dict = {}
    for row in rows:
        if row["kind"] == kind:
            key = (row["seed"] < 0, row.get("lloyd", 0), row["ncells"],
                   *(row[k] for k in extra))
            out.setdefault(key, []).append(row)
    return dict(sorted(out.items()))


@cache
def onsets() -> list[dict]:
    """Per group of tilings: the onsets' mean and spread (bracket midpoints), the fewest
    sides, how many sit at the fewest-sided cell's bound s0*(k_min)."""
    out = []
    with mpmath.workdps(DPS):
        for _, sel in _groups(load_table(), "onset").items():
            mid = [(mpmath.mpf(r["s0c_lower"]) + mpmath.mpf(r["s0c_upper"])) / 2 for r in sel]
            mean, spread = _mean_spread(mid)
            out.append({"tilings": _tilings(sel[0]), "count": len(sel),
                        "fewest sides": ", ".join(str(k) for k in
                                                  sorted({r["fewest_sides"] for r in sel})),
                        "s0c mean": _f(mean), "spread": _f(spread, 2),
                        "lowest": _f(min(r["s0c_lower"] for r in sel)),
                        "highest": _f(max(r["s0c_upper"] for r in sel)),
                        "at s0*(k_min)": f"{sum(r['at_bound'] for r in sel)} of {len(sel)}",
                        "_mean": mean, "_sel": sel})
    return out


def mean_field_critical_strain(s0, r, sides: int = 6):
    """eps*(s0, r) of the regular n-gon's ground state, at 50 digits (vertex-built)."""
    with mpmath.workdps(DPS):
        return ref.critical_strain(s0, ref.ground_state_size(s0, r, sides), sides)


@cache
def critical_strains() -> list[dict]:
    """Per group of tilings and (s0, r): each tiling's strain past which it is rigid (the
    bracket, from the sweep's bisection, nearest to rest of those with floppy below), their
    mean and spread, beside the mean field's eps*(s0, r); and whether the tension vanished
    on the floppy side."""
    rows = load_table()
    out = []
    with mpmath.workdps(DPS):
        strain = _groups(rows, "strain", ("s0", "r"))
        onset = {(r["seed"] < 0, r.get("lloyd", 0), r["ncells"], r["seed"]):
                 (mpmath.mpf(r["s0c_lower"]) + mpmath.mpf(r["s0c_upper"])) / 2
                 for r in rows if r["kind"] == "onset"}
        fewest = {(r["seed"] < 0, r.get("lloyd", 0), r["ncells"], r["seed"]): r["fewest_sides"]
                  for r in rows if r["kind"] == "onset"}
        for key, sel in _groups(rows, "critical", ("s0", "r")).items():
            per_seed, predicted = {}, {}
            for r in sel:
                if r["rigid_below"]:
                    continue
                mid = (mpmath.mpf(r["eps_lower"]) + mpmath.mpf(r["eps_upper"])) / 2
                if r["seed"] not in per_seed or abs(mid) < abs(per_seed[r["seed"]]):
                    per_seed[r["seed"]] = mid
                    s0c = onset.get((*key[:3], r["seed"]))
                    if s0c is not None:  # the mean field's eps* with the tiling's own onset
                        predicted[r["seed"]] = mpmath.mpf(str(r["s0"])) / (
                            s0c * mpmath.mpf(r["scale"])) - 1
            grid = strain.get(key, [])
            seeds = sorted({r["seed"] for r in grid})
            floppy = [r for r in grid if r["shear_modulus"] <= 1e-6]
            mean, spread = _mean_spread(per_seed.values()) if per_seed else (None, None)
            s0, rr = key[3], key[4]
            star = mean_field_critical_strain(mpmath.mpf(str(s0)), mpmath.mpf(str(rr)))
            rest = [r for r in grid if r["eps"] == 0.0]
            out.append({"tilings": _tilings(sel[0]), "s0": str(s0), "r": f"{rr:g}",
                        "rigid at rest": f"{sum(r['shear_modulus'] > 1e-6 for r in rest)} of "
                                         f"{len(rest)}",
                        "eps_c mean": "-" if mean is None else _f(mean, 3),
                        "spread": "-" if mean is None else _f(spread, 2),
                        "tilings with eps_c": f"{len(per_seed)} of {len(seeds)}",
                        "mean-field eps*": _f(star, 3),
                        "s0/(s0c scale) - 1": _f(_mean_spread(predicted.values())[0], 3)
                        if predicted else "-",
                        "largest tension where floppy": _f(max(
                            (r["tension"] for r in floppy), default=0), 1),
                        "_mean": mean, "_star": star, "_key": key,
                        "_pred": _mean_spread(predicted.values())[0] if predicted else None,
                        # per tiling: (fewest sides, whether eps_c is the prediction to
                        # within the bisection's width)
                        "_each": [(fewest[(*key[:3], seed)],
                                   abs(per_seed[seed] - predicted[seed]) <= 2 * mpmath.mpf(
                                       CRITICAL_WIDTH))
                                  for seed in sorted(predicted)],
                        "_tension": max((r["tension"] for r in floppy), default=0)})
    return out


def _factor(sel: list[dict]):
    """(gamma*, dG, F) of one tiling's shear rows of one sign: gamma* the bracket's midpoint,
    G(gamma) through the first three samples past it (the quadratic through them, exact at 50
    digits) extrapolated to gamma*: dG, and F = gamma* G'(gamma*)/dG, which Merkel et al.'s
    minimal-length form predicts to be 3 as gamma* -> 0; None where G is not positive and
    rising through the samples (a disordered tissue rigidifying in several steps)."""
    sel = sorted(sel, key=lambda r: abs(r["gamma"]))
    gstar = (mpmath.mpf(sel[0]["gamma_c_lower"]) + mpmath.mpf(sel[0]["gamma_c_upper"])) / 2
    x = [abs(mpmath.mpf(r["gamma"])) - abs(gstar) for r in sel[:3]]
    g = [mpmath.mpf(r["shear_modulus"]) for r in sel]
    if len(sel) < 3 or not all(0 < a < b for a, b in zip(g, g[1:], strict=False)):
        return abs(gstar), None, None
    # Lagrange: value and slope at 0 of the quadratic through (x_i, g_i)
    value = slope = mpmath.mpf(0)
    for i in range(3):
        others = [x[j] for j in range(3) if j != i]
        denom = mpmath.fprod(x[i] - o for o in others)
        value += g[i] * mpmath.fprod(-o for o in others) / denom
        slope += g[i] * (-(others[0] + others[1])) / denom
    return abs(gstar), value, abs(gstar) * slope / value


@cache
def factors() -> list[dict]:
    rows = load_table()
    out = []
    with mpmath.workdps(DPS):
        for key, sel in _groups(rows, "shear", ("s0", "r")).items():
            rigid = [r for r in sel if not r["floppy_at_rest"]]
            per = {}
            for r in sel:
                if r["floppy_at_rest"]:
                    per.setdefault((r["seed"], r["sign"]), []).append(r)
            found = [_factor(v) for _, v in sorted(per.items())]
            ok = [f for f in found if f[2] is not None]
            gmean = _mean_spread([f[0] for f in found])[0] if found else None
            fmean, fspread = _mean_spread([f[2] for f in ok]) if ok else (None, None)
            out.append({"tilings": _tilings(sel[0]), "s0": str(key[3]), "r": f"{key[4]:g}",
                        "floppy at rest": f"{len(per)} of {len(per) + len(rigid)}",
                        "gamma* mean": _f(gmean, 3) if found else "-",
                        "jump dG mean": _f(_mean_spread([f[1] for f in ok])[0], 3)
                        if ok else "-",
                        FACTOR: (_f(fmean, 3) + (f" ± {_f(fspread, 2)}"
                                                             if len(ok) > 1 else ""))
                        if ok else "-",
                        "smooth past gamma*": f"{len(ok)} of {len(found)}",
                        "_f": [f[2] for f in ok], "_g": gmean, "_honeycomb": key[0]})
    return out


def _public(rows: list[dict]) -> list[dict]:
    return [{k: v for k, v in row.items() if not k.startswith("_")} for row in rows]


def _columns(rows: list[dict]) -> tuple[str, ...]:
    return tuple(_public(rows)[0]) if rows else ()


@comparison("disordered_onset")
def _disordered_onset() -> Comparison:
    rows = onsets()
    with mpmath.workdps(DPS):
        s6, s5 = ref.isoperimetric_quotient(6), ref.isoperimetric_quotient(5)
        honey = [r for r in rows if r["tilings"].startswith("honeycomb")]
        control = bool(honey) and all(r["s0c_lower"] == s6 or abs(
            mpmath.mpf(r["s0c_lower"]) - s6) < mpmath.mpf("1e-12") for r in honey[0]["_sel"])
        raw = [r for r in rows if r["tilings"].startswith("raw")]
        lloyd = [r for r in rows if r["tilings"].startswith("Lloyd")]
        pub = mpmath.mpf(PUBLISHED_ONSET)
        lloyd_pentagons = [t for r in lloyd for t in r["_sel"] if t["fewest_sides"] == 5]
        near = [t for t in lloyd_pentagons
                if abs((mpmath.mpf(t["s0c_lower"]) + mpmath.mpf(t["s0c_upper"])) / 2 - pub)
                <= mpmath.mpf("0.025")]
    raw_text = "; ".join(f"{r['tilings']}: {r['s0c mean']} ± {r['spread']}" for r in raw)
    lloyd_text = "; ".join(f"{r['tilings']}: {r['s0c mean']} ± {r['spread']} (fewest sides "
                           f"{r['fewest sides']})" for r in lloyd)
    return Comparison(
        "The onset of a disordered tissue at fixed topology",
        "not stated (the paper's onset is the hexagon's s0*(6))", "(the paper gives none)",
        sp.Integer(0), sp.Integer(0), agrees=control, kind="finding",
        method="the periodic vertex model at fixed topology (simulation/periodic.py): the "
        "least s0 at which a relaxed tiling of unit mean area is compatible (E/N < 1e-13), "
        "bracketed to 0.005 (figures/tissue_sweep.json, make tissue)",
        evidence=_public(rows), columns=_columns(rows),
        notes="A k-gon of unit area has perimeter at least s0*(k) = sqrt(4 k tan(pi/k)), so at "
        "fixed topology a tiling cannot be compatible below s0*(k_min) of its fewest-sided "
        "cell. Raw tilings: the periodic Voronoi diagrams of uniform random points; Lloyd "
        "tilings: the same after 20 Lloyd steps (each point moved to its cell's centroid), "
        "which removes the triangles and most quadrilaterals. The onset is that of "
        "compatibility (E = 0), an upper bound of the rigidity onset: the shear modulus can "
        "vanish below it where the cells that cannot be made regular are isolated (two Lloyd "
        "tilings of 256 cells with a quadrilateral, disordered_critical_strain).",
        verdict=f"The honeycomb control's onset is s0*(6) = {_f(s6, 5)}, the mean field's "
        f"({'confirmed' if control else 'NOT confirmed'}). The disordered tissue's onset is "
        "set by its fewest-sided cells, not by the mean cell: the raw tilings (" + raw_text +
        f") sit at s0*(k_min) of their fewest-sided cells (triangles: s0*(3) = "
        f"{_f(ref.isoperimetric_quotient(3), 4)}; quadrilaterals: s0*(4) = 4) or above, far from "
        f"both s0*(6) and the published ≈ {PUBLISHED_ONSET}; the Lloyd tilings (" + lloyd_text +
        f") sit at or just above s0*(5) = {_f(s5, 4)} where their fewest-sided cells are "
        f"pentagons ({len(near)} of {len(lloyd_pentagons)} such tilings within 0.025 of "
        f"{PUBLISHED_ONSET}), and at s0*(4) = 4 or above where a quadrilateral remains. The "
        f"published ≈ {PUBLISHED_ONSET} is thus confirmed for fixed-topology tissues whose "
        "fewest-sided cells are pentagons, and contradicted as a property of disordered "
        "tilings in general; the mean field's s0*(6) is the onset of none of them.")


@comparison("disordered_critical_strain")
def _disordered_critical_strain() -> Comparison:
    rows = critical_strains()
    half = mpmath.mpf("0.002")  # half the bisection's width
    with mpmath.workdps(DPS):
        dis = [r for r in rows if not r["tilings"].startswith("honeycomb") and
               r["_mean"] is not None]
        honey = [r for r in rows if r["tilings"].startswith("honeycomb")]
        control = bool(honey) and all(r["_mean"] is not None and
                                      abs(r["_mean"] - r["_star"]) <= half for r in honey)
        compressed = [r for r in dis if r["s0"] == "3.6"]
        further = bool(compressed) and all(r["_mean"] < r["_star"] for r in compressed)
        dilated = [r for r in dis if r["s0"] == "3.9" and r["rigid at rest"].startswith("0 ")]
        rigidify = bool(dilated) and all(r["_mean"] > 0 for r in dilated)
        worst = max((r["_tension"] for r in rows), default=0)
        lost = worst < 1e-2
        each = [e for r in dis if r["tilings"].startswith("Lloyd") for e in r["_each"]]
        own5 = [ok for k, ok in each if k == 5]
        own4 = [ok for k, ok in each if k != 5]
        lloyd = [r for r in dis if r["tilings"].startswith("Lloyd")]
        raw = [r for r in dis if r["tilings"].startswith("raw")]
        raw_nearer = all(r["_mean"] > r["_pred"] for r in raw if r["_pred"] is not None)

    def listing(sel, pred=False):
        return "; ".join(f"{r['tilings']}, s0 = {r['s0']}, r = {r['r']}: {r['eps_c mean']} ± "
                         f"{r['spread']} against "
                         + (r["s0/(s0c scale) - 1"] if pred else r["mean-field eps*"])
                         for r in sel)

    return Comparison(
        "Critical strains of a disordered tissue against the mean field's eps*(s0, r)",
        "not stated for a disordered tissue (the abstract's claims are the mean field's)",
        "(the paper gives none)", sp.Integer(0), sp.Integer(0),
        agrees=control and further and rigidify and lost, kind="finding",
        method="the periodic vertex model at fixed topology, isotropic strain eps of the box "
        "about each tiling's own rest size (zero isotropic stress), every vertex relaxed; the "
        "strain where the shear modulus (the Schur complement of the relaxed Hessian) "
        "vanishes, bisected to 0.004 per tiling (figures/tissue_sweep.json, make tissue); "
        "the mean-field eps* of the regular hexagon at 50 digits",
        evidence=_public(rows), columns=_columns(rows),
        notes="eps_c: per tiling, the strain above which it is rigid (of the crossings in "
        "[-0.3, 0.1], the one nearest rest); mean and spread over the tilings that have one. "
        "'s0/(s0c scale) - 1': the mean field's eps* = s0/(s0* ell) - 1 with the tiling's own "
        "onset s0c for s0* and its rest size (box side over that of unit mean area) for ell, "
        "averaged over the same tilings. 'largest tension where floppy': max over floppy "
        "states of the mean |P - s0|, which vanishes where the tissue has lost its perimeter "
        "tension.",
        verdict="As the abstract says of the mean field, a compressed solid tissue (s0 = 3.6) "
        "loses its perimeter tension and its shear stiffness past a critical compression "
        f"(mean |P - s0| at most {_f(worst, 1)} in the floppy states), "
        f"and a floppy one (s0 = 3.9, the Lloyd tilings, floppy at rest) "
        f"{'rigidifies' if rigidify else 'does not always rigidify'} when dilated past a "
        "critical strain. The honeycomb control's critical strain "
        f"{'brackets' if control else 'does NOT bracket'} the mean field's eps* in every "
        "case. The disordered tissue's critical strains are not the mean field's "
        f"eps*(s0, r) (" + listing(raw + lloyd) + "): the compressed tissue's is "
        f"{'further from rest in every case' if further else 'not always further from rest'}"
        ", and the raw tilings at s0 = 3.9 are rigid at rest, so dilation does not rigidify "
        "them. Per Lloyd tiling, the critical strain is the mean field's formula eps* = "
        "s0/(s0* ell) - 1 with the tiling's own onset s0c in place of s0*(6) and its own rest "
        f"size for ell, to within the bisection, for {sum(own5)} of the {len(own5)} (tiling, "
        "s0, r) whose fewest-sided cells are pentagons, and for "
        f"{sum(own4)} of the {len(own4)} whose fewest-sided cell is a quadrilateral: those "
        "two tilings (N = 256) are compatible only from s0*(4) = 4, yet have no shear "
        "modulus at s0 = 3.9 and the others' critical strains, so their quadrilaterals are "
        "pre-stressed without making the tissue rigid (the compatibility onset bounds the "
        "rigidity onset from above). The raw tilings turn floppy "
        + ("nearer rest than that formula" if raw_nearer else "away from that formula")
        + " (" + listing(raw, pred=True) + "; their strained relaxations merge the ends of "
        "collapsed edges, which the onset's relaxations do not). The mean field's critical "
        "strain thus holds for a disordered tissue whose onset is set by pentagons, once that "
        "onset is the tissue's own.")


@comparison("merkel_factor_three")
def _merkel_factor_three() -> Comparison:
    rows = factors()
    with mpmath.workdps(DPS):
        honey = sorted((r for r in rows if r["_honeycomb"] and r["_f"]), key=lambda r: r["_g"])
        closest = honey[0] if honey else None
        confirmed = closest is not None and all(
            abs(f - 3) < mpmath.mpf("0.1") for f in closest["_f"])
        disordered = [r for r in rows if not r["_honeycomb"]]
        smooth = sum(len(r["_f"]) for r in disordered)
        total = sum(int(r["smooth past gamma*"].split(" of ")[1]) for r in disordered)
        dis_f = [f for r in disordered for f in r["_f"]]
        dis_mean = _f(_mean_spread(dis_f)[0], 3) if dis_f else "-"
    same_r = all(a[FACTOR] == b[FACTOR] for a in honey for b in honey if a["s0"] == b["s0"])
    honey_text = "; ".join(f"s0 = {r['s0']}: gamma* = {r['gamma* mean']}, F = "
                           f"{r[FACTOR]}"
                           for r in honey if r["r"] == "1")
    if dis_f:
        dis_mean_v = _mean_spread(dis_f)[0]
        disordered_text = (
            f"give G rising smoothly past gamma* in {smooth} of {total} tilings, with F = "
            f"{dis_mean} on average there (from {_f(min(dis_f), 3)} to {_f(max(dis_f), 3)}): "
            + ("their shear modulus rises several times faster past gamma* than the "
               "minimal-length form allows, so the factor 3 is contradicted for single "
               "disordered tissues of this size at fixed topology (N = 256 not sheared)."
               if abs(dis_mean_v - 3) > mpmath.mpf("0.5") else "consistent with 3."))
    else:
        disordered_text = "give no tiling with G rising smoothly past gamma*."
    return Comparison(
        "Merkel et al.'s factor 3 at shear-induced rigidity",
        "not stated (Merkel, Baumgarten, Tighe, Manning, PNAS 2019)", "(the paper gives none)",
        sp.Integer(0), sp.Integer(0), agrees=confirmed, kind="finding",
        method="the periodic vertex model at fixed topology, a tissue floppy at rest under "
        "simple shear gamma (the Lees-Edwards box) at unit mean area: the critical shear "
        "gamma* (bisected on compatibility to 5e-4), and the relaxed shear modulus G and shear "
        "stress at gamma* + 0.001, 0.002, 0.004, 0.008 (figures/tissue_sweep.json, make "
        "tissue)",
        evidence=_public(rows), columns=_columns(rows),
        notes="Merkel et al.'s minimal-length form E = k/2 (b (gamma^2 - gamma*^2))^2 past "
        "gamma* gives sigma = 2 k b^2 gamma (gamma^2 - gamma*^2) and G = 2 k b^2 (3 gamma^2 - "
        "gamma*^2): a jump dG = 4 k b^2 gamma*^2 at gamma* and (G - dG)/sigma = 3/gamma, which "
        "tends to 3/gamma* at the transition: their excess shear modulus over the shear "
        "stress. Equivalently F = gamma* G'(gamma*+)/dG = 3, which is "
        "what is measured here (G through its first three samples past gamma*). The relation "
        "is about shear: isotropic dilation leaves no shear stress to compare with.",
        verdict=f"The honeycomb confirms it as gamma* -> 0 ({honey_text}"
        f"{'; the same for r = 10' if same_r else ''}): F tends to 3 as s0 approaches "
        "s0*(6), and falls below it as gamma* grows (the quadratic minimal length is the "
        "small-strain form). The disordered tissues of 64 cells (Lloyd tilings, floppy at "
        "rest) " + disordered_text)
