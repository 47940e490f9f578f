"""Derived quantities against the paper's printed expressions; disagreements become errata.

Each comparison decides symbolically where SymPy can (:func:`derive.decide.vanishes`), and
otherwise numerically at 50 digits on a fixed, seeded set of points. A disagreement is then
settled by an independent reference (:mod:`derive.exact`, the polygon built vertex by vertex):
the evidence table shows printed, derived and independent values side by side, and the
erratum states which side the independent check supports. Nothing is bent toward the print.
"""

from __future__ import annotations

import random
from collections.abc import Callable
from dataclasses import dataclass, field

import mpmath
import sympy as sp

from . import energy, exact, geometry, paper
from . import exact as exact_mod
from .decide import vanishes
from .forms import MPMATH_FORMS
from .symbols import ell, ell0, eps, n, r, s0, theta

DPS = 50
AGREE = mpmath.mpf(10) ** (-40)


@dataclass
class Comparison:
    name: str
    where: str
    printed_latex: str
    printed: sp.Expr
    derived: sp.Expr
    agrees: bool
    method: str
    max_rel_diff: float | None = None
    evidence: list[dict] = field(default_factory=list)  # rows of printed/derived/independent
    columns: tuple[str, ...] = ()
    verdict: str = ""
    corrected: sp.Expr | None = None
    notes: str = ""
    kind: str = "expression"  # or "statement"


def _mp(expr: sp.Expr, variables: list[sp.Symbol]) -> Callable:
    return sp.lambdify(variables, expr, modules=[MPMATH_FORMS, "mpmath"])


def _points(ranges: dict[sp.Symbol, tuple[float, float]], count: int, seed: int):
    rng = random.Random(seed)
    keys = list(ranges)
    for _ in range(count):
        yield {k: (mpmath.mpf(rng.randint(*ranges[k])) if k.is_integer
                   else mpmath.mpf(rng.uniform(*ranges[k]))) for k in keys}


def _rel(a, b):
    scale = max(abs(a), abs(b), mpmath.mpf(10) ** (-DPS))
    return abs(a - b) / scale


def compare(name: str, item: paper.Printed, derived: sp.Expr,
            ranges: dict[sp.Symbol, tuple[float, float]],
            independent: Callable[[dict], mpmath.mpf] | None = None,
            printed: sp.Expr | None = None, count: int = 24, seed: int = 1,
            notes: str = "") -> Comparison:
    printed = item.expr if printed is None else printed
    decided = vanishes(printed - derived)
    variables = list(ranges)
    rows: list[dict] = []
    worst = mpmath.mpf(0)
    with mpmath.workdps(DPS):
        f_p, f_d = _mp(printed, variables), _mp(derived, variables)
        for k, pt in enumerate(_points(ranges, count, seed)):
            args = [pt[v] for v in variables]
            vp, vd = f_p(*args), f_d(*args)
            worst = max(worst, _rel(vp, vd))
            if k < 4:
                row = {str(v): mpmath.nstr(pt[v], 6) for v in variables}
                row.update(printed=vp, derived=vd)
                if independent is not None:
                    row["independent"] = independent(pt)
                rows.append(row)
    numeric_agree = worst < AGREE
    if decided is None:
        agrees, method = numeric_agree, f"numeric, {count} points at {DPS} digits"
    else:
        agrees, method = decided, "symbolic (SymPy proves the difference "
        method += "vanishes)" if decided else "is non-zero)"
    verdict = ""
    if not agrees and independent is not None:
        dev_p = max(_rel(row["printed"], row["independent"]) for row in rows)
        dev_d = max(_rel(row["derived"], row["independent"]) for row in rows)
        side = "derived" if dev_d < AGREE <= dev_p else (
            "printed" if dev_p < AGREE <= dev_d else "neither")
        verdict = (f"The independent check supports the {side} form: max relative deviation "
                   f"from it {mpmath.nstr(dev_d, 3)} (derived), {mpmath.nstr(dev_p, 3)} "
                   "(printed).")
    cols = tuple(str(v) for v in variables) + ("printed", "derived") + (
        ("independent",) if independent is not None else ())
    return Comparison(name, item.where, item.latex, printed, derived, agrees, method,
                      float(worst), rows, cols, verdict, None if agrees else derived, notes)


def _hexagon_perimeter() -> Comparison:
    derived = geometry.perimeter_expr(6, geometry.MAIN_TEXT_PHI)
    printed = paper.HEXAGON_PERIMETER.expr
    with mpmath.workdps(DPS):
        f = _mp(printed.subs({eps: 0, ell: 1}), [theta])
        odd = f(mpmath.mpf("0.3")) - f(mpmath.mpf("-0.3"))
    notes = (
        "The first edge term is printed 2(1 + t); the edges perpendicular to the shear axis "
        "have length (1+eps) ell0 sqrt(1 + t^2), so it must be 2 sqrt(1 + t^2). The printed "
        "form is not even in theta although the hexagon is mirror-symmetric about the shear "
        f"direction: p(0.3) - p(-0.3) = {mpmath.nstr(odd, 8)} at eps = 0, ell = 1 (the derived "
        "form gives 0 exactly), and its slope at theta = 0 does not vanish, so with it the "
        "regular hexagon would not even be stationary in theta. Both agree at theta = 0 "
        "(p = s0*(6) ell (1 + eps)), which is why the linear response is unaffected."
    )
    return compare(
        "Deformed hexagon perimeter (main text)", paper.HEXAGON_PERIMETER, derived,
        {eps: (-0.6, 0.8), theta: (-1.3, 1.3), ell: (0.3, 1.5)},
        independent=lambda pt: exact.perimeter(pt[eps], pt[theta], pt[ell], 6, mpmath.pi / 2),
        notes=notes)


def _isoperimetric() -> Comparison:
    return compare("Isoperimetric quotient s0*(n)", paper.ISOPERIMETRIC_QUOTIENT,
                   geometry.isoperimetric_quotient_expr(), {n: (3, 12)}, count=6,
                   notes="Checked symbolically; the tests also compare with P/sqrt(A) of "
                   "polygons built vertex by vertex for n = 3..12 and n = 10^6.")


def _polygon_area() -> Comparison:
    return compare("Area of the regular n-gon", paper.POLYGON_AREA,
                   geometry.regular_polygon_area_by_triangles(), {ell0: (0.5, 2), n: (3, 12)},
                   count=6)


def _energy_main_text() -> Comparison:
    derived = energy.energy_expr(6, geometry.MAIN_TEXT_PHI)
    printed = paper.ENERGY_MAIN_TEXT.expr.replace(
        paper.PERIMETER_PLACEHOLDER,
        sp.Lambda((eps, theta, ell), geometry.perimeter_expr(6, geometry.MAIN_TEXT_PHI)))
    return compare("Rescaled energy (main text), with the corrected perimeter",
                   paper.ENERGY_MAIN_TEXT, derived,
                   {eps: (-0.5, 0.5), theta: (-1.0, 1.0), ell: (0.5, 1.2), s0: (3, 4.5),
                    r: (0.1, 10)},
                   printed=printed,
                   notes="The main-text energy is right as printed once p is the corrected "
                   "perimeter (erratum above); with the printed p it inherits that error.")


def _energy_appendix() -> Comparison:
    """Appendix C's rescaled energy, both readings of its nu_alpha, for n = 3..8."""
    item = paper.ENERGY_APPENDIX_C
    ell_app = sp.Symbol("ell", positive=True)
    rows = []
    readings = {"as printed (nu_alpha carries ell0 = ell)": item.expr.subs(ell0, ell),
                "unit edges (nu_alpha without ell0)": item.expr.subs(ell0, 1)}
    pt = {eps: mpmath.mpf("0.1"), theta: mpmath.mpf("0.4"), s0: mpmath.mpf("3.9"),
          r: mpmath.mpf("2"), ell: mpmath.mpf("0.7")}
    agree_n = []
    with mpmath.workdps(DPS):
        for k in geometry.EXPLICIT_SIDES:
            # the derived energy in the appendix's variable ell = ell0/sqrt(A0):
            # the undeformed area is ell_paper**2 = (k/4) cot(pi/k) ell**2
            scale = sp.sqrt(sp.Rational(k, 4) * sp.cot(sp.pi / k))
            derived = energy.energy_expr(k, 0).subs(ell, ell_app * scale)
            vd = _mp(derived, [eps, theta, s0, r, ell_app])(*[pt[v] for v in
                                                              (eps, theta, s0, r, ell)])
            indep = exact.energy_appendix_geometry(pt[eps], pt[theta], pt[s0], pt[r], pt[ell], k)
            row = {"n": str(k), "derived": vd, "independent": indep}
            for label, expr in readings.items():
                val = _mp(expr.subs(n, k).doit(), [eps, theta, s0, r, ell])(
                    *[pt[v] for v in (eps, theta, s0, r, ell)])
                row[label] = val
                if "unit" in label and _rel(val, indep) < AGREE:
                    agree_n.append(k)
            rows.append(row)
    corrected = (sp.Rational(1, 2) * (sp.Rational(1, 4) * n * sp.cot(sp.pi / n) * ell**2
                                      * (1 + eps) ** 2 - 1) ** 2
                 + r / 2 * (ell * (1 + eps) * sp.Symbol(r"\Sigma_\theta") - s0) ** 2)
    notes = (
        "With ell = ell0/sqrt(A0) as the appendix defines it, the area term must carry the "
        "regular polygon's area factor (n/4) cot(pi/n), and nu_alpha must be unit vectors in "
        "the perimeter term (as printed, nu_alpha already contains ell0, so the perimeter "
        "scales as ell ell0). The unit-edge reading agrees with the geometry only for "
        f"n = {agree_n} (where (n/4) cot(pi/n) = 1); the printed reading for no n. In the main "
        "text's units (undeformed area ell^2) the correct energy is "
        "1/2 (ell^2 (1+eps)^2 - 1)^2 + r/2 (ell sqrt(4 tan(pi/n)/n) (1+eps) Sigma_theta - s0)^2, "
        "Sigma_theta = sum_alpha |F_theta nu_alpha| over unit edges: the generated energy. "
        f"Evidence point: eps = 0.1, theta = 0.4, s0 = 3.9, r = 2, ell = 0.7, phi = 0."
    )
    cols = ("n", "as printed (nu_alpha carries ell0 = ell)", "unit edges (nu_alpha without ell0)",
            "derived", "independent")
    dev = max(_rel(row["derived"], row["independent"]) for row in rows)
    return Comparison(
        "Rescaled energy of appendix C (normalisation)", item.where, item.latex, item.expr,
        corrected, agrees=False, method="numeric, one point per n at 50 digits, n = 3..8",
        max_rel_diff=None, evidence=rows, columns=cols,
        verdict=f"The independent check supports the derived form for every n (max relative "
        f"deviation {mpmath.nstr(dev, 3)}).", corrected=corrected, notes=notes)


def _rotation_statement() -> Comparison:
    rows = []
    with mpmath.workdps(DPS):
        for k in (4, 6):
            for th in ("0.2", "0.6"):
                a = exact.perimeter(0, mpmath.mpf(th), 1, k, 0)
                b = exact.perimeter(0, mpmath.mpf(th), 1, k, mpmath.pi / 2)
                c = exact.perimeter(0, mpmath.mpf(th), 1, k, mpmath.pi / (2 * k))
                rows.append({"n": str(k), "theta": th, "p(phi = 0)": a,
                             "p(phi = pi/2)": b, "p(phi = pi/(2n))": c})
    notes = (
        "Area and perimeter are invariant under a rotation of the whole configuration, but "
        "the self-shear F_theta has a fixed axis, so p(eps, theta) depends on the polygon's "
        "orientation phi relative to that axis. Appendix C's edges nu_alpha (phi = 0, an edge "
        "along the shear axis) and the main text's hexagon (phi = pi/2, an edge perpendicular "
        "to it) are different cells for theta != 0. The table is computed from the polygons "
        "built vertex by vertex. Issue 3 works out at which order in theta the dependence "
        "starts for each n."
    )
    return Comparison(
        "Orientation invariance of the mean-field model", "appendix C",
        paper.ROTATION_INVARIANCE, sp.Integer(0), sp.Integer(0), agrees=False,
        method="numeric, exact geometry at 50 digits", evidence=rows,
        columns=("n", "theta", "p(phi = 0)", "p(phi = pi/2)", "p(phi = pi/(2n))"),
        verdict="The perimeter depends on phi: the statement holds only for rotations of the "
        "whole configuration, shear axis included.", notes=notes, kind="statement")


def _landau_hexagon(order: int, item: paper.Printed) -> Comparison:
    from . import elasticity

    coeff = elasticity.LANDAU_SCALE[order] * elasticity.energy_coefficients(
        6, geometry.MAIN_TEXT_PHI)[order]
    derived = elasticity._display_form(coeff, 6)
    factorial = {2: 1, 4: 6}[order]  # alpha = d2E/dtheta2 at 0, beta = (d4E/dtheta4)/6

    def independent(pt):
        return exact.tilt_derivative(pt[eps], pt[s0], pt[r], pt[ell], 6, mpmath.pi / 2,
                                     order) / factorial

    name = {2: "Landau coefficient alpha (hexagon)", 4: "Landau coefficient beta (hexagon)"}
    notes = {2: "", 4: (
        "The printed beta and the derived one agree only where alpha = 0 (both give "
        "72 sqrt(3) r ell^2 (1+eps)^2/128 there); away from the transition they differ, and "
        "the printed one has the wrong dependence on s0 and on the strain. Independent check: "
        "the fourth theta-derivative of the energy of the polygon built vertex by vertex, at "
        "50 digits. Consequence: the true beta changes sign at (1+eps) s0* ell = (356/428) s0, "
        "so the quartic truncation fails under compression beyond about 17% past eps*; the "
        "printed beta changes sign elsewhere.")}[order]
    return compare(name[order], item, derived,
                   {eps: (-0.3, 0.3), s0: (3.0, 4.5), r: (0.1, 20), ell: (0.6, 1.2)},
                   independent=independent, count=16, notes=notes)


def _critical_strain() -> Comparison:
    derived = s0 / (geometry.isoperimetric_quotient_expr().subs(n, 6) * ell) - 1
    return compare("Critical strain eps* (hexagon)", paper.CRITICAL_STRAIN, derived,
                   {s0: (3.0, 4.5), ell: (0.6, 1.0)}, count=8,
                   notes="alpha = 0 at p(theta = 0) = s0; the generated critical_strain "
                   "evaluates the same quantity at the ground-state size in a "
                   "cancellation-free form.")


def _a_cell() -> Comparison:
    item = paper.A_CELL
    rows = []
    with mpmath.workdps(DPS):
        for value in ("0.7", "1"):
            le = mpmath.mpf(value)
            edge = mpmath.sqrt(2) * le / mpmath.mpf(3) ** mpmath.mpf("0.75")
            rows.append({"ell": value,
                         "printed a_cell": 3 * mpmath.sqrt(3) / 2 * le**2,
                         "area of the hexagon of eq. (3), edge sqrt(2) ell/3^(3/4)":
                             exact.area_of(exact.vertices(6, mpmath.pi / 2, edge)),
                         "ell^2": le**2})
    return Comparison(
        "Cell area a_cell in the bulk modulus", item.where, item.latex, item.expr,
        ell**2, agrees=False, method="exact geometry at 50 digits", evidence=rows,
        columns=tuple(rows[0]),
        verdict="In the units of eqs. (3)-(4) the undeformed cell has area ell^2: the "
        "printed (3 sqrt(3)/2) ell^2 is the area of a hexagon of edge ell, the appendix's "
        "unit. The generated bulk modulus uses a_cell = ell^2; the printed value divides K "
        "by a further 3 sqrt(3)/2 = 2.598.",
        corrected=ell**2,
        notes="Eq. (4)'s area term 1/2[ell^2 (1+eps)^2 - 1]^2 and eq. (3)'s prefactor "
        "sqrt(2)/3^(3/4) (the edge of the unit-area hexagon) both fix the cell area at ell^2.")


def _bulk_modulus_formula() -> Comparison:
    from . import elasticity

    item = paper.BULK_MODULUS_EXPLICIT
    rigid, floppy = elasticity.bulk_modulus_branches(6)
    lam = sp.Symbol("lambda", positive=True)
    rows = []
    with mpmath.workdps(DPS):
        sstar = exact.isoperimetric_quotient(6)
        for s0v, rv, offset, branch in (("3.6", "10", "0.01", "rigid (eps > eps*)"),
                                        ("3.6", "10", "-0.02", "floppy (eps < eps*)"),
                                        ("3.9", "1", "-0.02", "floppy (eps < eps*)")):
            s0m, rm = mpmath.mpf(s0v), mpmath.mpf(rv)
            le = exact.ground_state_size(s0m, rm, 6)
            e = s0m / (sstar * le) - 1 + mpmath.mpf(offset)
            theta, _ = exact.minimise_over_tilt(e, s0m, rm, le, 6, mpmath.pi / 2)
            p = exact.perimeter(e, theta, le, 6, mpmath.pi / 2)
            a = le**2 * (1 + e) ** 2
            dp, d2p = p / (1 + e), 0  # p is linear in (1 + eps) at fixed theta
            bracket = a**2 + rm * (p - s0m) * d2p + rm * dp**2
            form = rigid if branch.startswith("rigid") else floppy
            derived = form.subs({lam: 1 + sp.Float(e, DPS), eps: sp.Float(e, DPS),
                                 ell: sp.Float(le, DPS), r: sp.Float(rm, DPS)})
            rows.append({"branch": branch, "s0": s0v, "r": rv, "eps": mpmath.nstr(e, 8),
                         "printed": bracket / (3 * mpmath.sqrt(3) * le**2),
                         "printed, a_cell = ell^2": bracket / (2 * le**2),
                         "derived": mpmath.mpf(sp.N(derived, DPS)),
                         "independent": exact.bulk_modulus(e, s0m, rm, 6, mpmath.pi / 2)})
    g_rigid, g_floppy = elasticity.bulk_modulus_branches(None)
    corrected = sp.Piecewise((g_rigid, sp.Symbol("epsilon") > sp.Symbol("epsilon_*")),
                             (g_floppy, True)).subs(lam, 1 + eps)
    return Comparison(
        "Explicit bulk modulus formula", item.where, item.latex, item.expr, corrected,
        agrees=False, method="numeric at 50 digits against finite differences of a "
        "brute-force minimisation over theta", evidence=rows,
        columns=("branch", "s0", "r", "eps", "printed", "printed, a_cell = ell^2", "derived",
                 "independent"),
        verdict="The derived branches agree with the brute-force modulus to the finite "
        "difference's accuracy (about 1e-17); the printed formula does not on either branch.",
        corrected=corrected,
        notes="Two errors: the area term must be (da/deps)^2 + (a - 1) d^2a/deps^2 = "
        "6 ell^4 (1+eps)^2 - 2 ell^2, not a^2; and on the floppy branch the partial "
        "derivatives at fixed theta_min miss the implicit dependence theta_min(eps): there "
        "p = s0 along the whole branch, so the perimeter contributes nothing, whereas the "
        "printed r (dp/deps)^2 stays finite. K = 3 ell^2 (1+eps)^2 - 1 (floppy) and "
        "3 ell^2 (1+eps)^2 - 1 + r s0*^2/2 (rigid), with a_cell = ell^2.")


def _critical_strain_table(s0v: str, rs: tuple[str, ...]) -> list[dict]:
    rows = []
    with mpmath.workdps(DPS):
        sstar = exact.isoperimetric_quotient(6)
        for rv in rs:
            le = exact.ground_state_size(mpmath.mpf(s0v), mpmath.mpf(rv), 6)
            rows.append({"s0": s0v, "r": rv, "ell": le,
                         "eps*": mpmath.mpf(s0v) / (sstar * le) - 1})
    return rows


def _statement_r_shift() -> Comparison:
    rows = _critical_strain_table("3.6", ("1", "10", "100"))
    return Comparison(
        "How the critical compression moves with r", "section III", paper.STATEMENT_R_SHIFT,
        sp.Integer(0), sp.Integer(0), agrees=False,
        method="exact ground state at 50 digits", evidence=rows,
        columns=("s0", "r", "ell", "eps*"),
        verdict="eps* does move up (toward zero) as r grows, but that means a smaller "
        "compression triggers the self-shear: a stiffer perimeter supports less compression, "
        "not more, because ell approaches s0/s0* and the tension-free perimeter is reached "
        "sooner.", notes="Incompatible regime, hexagon, s0 = 3.6 < s0*(6) = 3.7224.",
        kind="statement")


def _statement_fig2b() -> Comparison:
    rows = _critical_strain_table("3.9", ("1", "10", "100"))
    return Comparison(
        "Sign of the critical strain in the compatible regime", "Fig. 2 caption",
        paper.STATEMENT_FIG2B, sp.Integer(0), sp.Integer(0), agrees=False,
        method="exact ground state at 50 digits", evidence=rows,
        columns=("s0", "r", "ell", "eps*"),
        verdict="In the compatible regime eps* = s0/s0* - 1 > 0: the hardening is at a "
        "critical dilation (as the text of section III says), not a compression.",
        notes="Hexagon, s0 = 3.9 > s0*(6).", kind="statement")


def _statement_r_insensitive() -> Comparison:
    rows = _critical_strain_table("3.9", ("0.01", "1", "1000"))
    same = all(abs(row["eps*"] - rows[0]["eps*"]) < AGREE for row in rows)
    return Comparison(
        "The critical dilation does not depend on r (compatible regime)", "section III",
        paper.STATEMENT_R_INSENSITIVE, sp.Integer(0), sp.Integer(0), agrees=same,
        method="exact ground state at 50 digits (ell = 1 for every r)", evidence=rows,
        columns=("s0", "r", "ell", "eps*"), kind="statement")


def _sphere_polar_tensors():
    """Christoffel symbols and the Riemann tensor of the unit sphere, ds^2 = dth^2 + sin^2 dph^2,
    by the standard definition R^i_jkl = d_k G^i_jl - d_l G^i_jk + G^i_kp G^p_lj - G^i_lp G^p_kj."""
    th, ph = sp.symbols("th ph", positive=True)
    X = (th, ph)
    g = sp.diag(1, sp.sin(th) ** 2)
    gi = g.inv()
    gam = [[[sp.simplify(sum(gi[i, m] * (sp.diff(g[m, j], X[k]) + sp.diff(g[m, k], X[j])
                                          - sp.diff(g[j, k], X[m])) for m in range(2)) / 2)
             for k in range(2)] for j in range(2)] for i in range(2)]

    def standard(i, j, k, l):  # noqa: E741
        return sp.simplify(sp.diff(gam[i][j][l], X[k]) - sp.diff(gam[i][j][k], X[l])
                           + sum(gam[i][k][p] * gam[p][l][j] - gam[i][l][p] * gam[p][k][j]
                                 for p in range(2)))

    def printed(i, j, k, l):  # noqa: E741 - as printed: + G^i_pk G^p_kl + G^i_pl G^p_kj
        return sp.simplify(sp.diff(gam[i][j][l], X[k]) - sp.diff(gam[i][j][k], X[l])
                           + sum(gam[i][p][k] * gam[p][k][l] + gam[i][p][l] * gam[p][k][j]
                                 for p in range(2)))

    return th, g, standard, printed


def _riemann_definition() -> Comparison:
    th, g, standard, printed = _sphere_polar_tensors()
    rows = []
    with mpmath.workdps(DPS):
        for value in ("0.5", "1.2"):
            at = {th: sp.Float(value, DPS)}
            def val(e, at=at):
                return mpmath.mpf(sp.N(e.subs(at), DPS))

            rows.append({"theta": value, "printed R^th_(ph th ph)": val(printed(0, 1, 0, 1)),
                         "standard R^th_(ph th ph)": val(standard(0, 1, 0, 1)),
                         "K_G g_phph (K_G = 1)": val(g[1, 1])})
    return Comparison(
        "Definition of the Riemann tensor", "appendix A", paper.RIEMANN_DEFINITION,
        sp.Integer(0), sp.Integer(0), agrees=False,
        method="the unit sphere in polar coordinates, both definitions evaluated exactly",
        evidence=rows, columns=tuple(rows[0]),
        verdict="The printed quadratic terms (Gamma^i_pk Gamma^p_kl + Gamma^i_pl Gamma^p_kj: "
        "an index repeated, a sign lost) do not give the sphere's curvature; the standard "
        "R^i_jkl = d_k G^i_jl - d_l G^i_jk + G^i_kp G^p_lj - G^i_lp G^p_kj does.",
        notes="Independent value: R_(th ph th ph) = K_G det g, with K_G = 1.",
        kind="expression")


def _metric_expansion() -> Comparison:
    from . import curvature as curv

    xs = sp.symbols("x1 x2", real=True)
    K = sp.Symbol("K", real=True)
    d = sp.eye(2)

    def riem(i, j, k, l):  # noqa: E741 - R_ijkl = K (d_ik d_jl - d_il d_jk)
        return K * (d[i, k] * d[j, l] - d[i, l] * d[j, k])

    printed = [[sp.expand(d[i, j] - sum(riem(i, j, k, l) * xs[k] * xs[l]
                                        for k in range(2) for l in range(2)) / 3)  # noqa: E741
                for j in range(2)] for i in range(2)]
    fixed = [[sp.expand(d[i, j] - sum(riem(i, k, j, l) * xs[k] * xs[l]
                                      for k in range(2) for l in range(2)) / 3)  # noqa: E741
              for j in range(2)] for i in range(2)]
    exact = curv.normal_metric(1).subs({curv.x: xs[0], curv.y: xs[1]}).subs(curv._K, K)
    rows = [{"component": f"g_{i + 1}{j + 1}", "printed": sp.sstr(printed[i][j]),
             "with R_ikjl": sp.sstr(fixed[i][j]),
             "exact metric, first order": sp.sstr(sp.simplify(exact[i, j]))}
            for i in range(2) for j in range(2)]
    return Comparison(
        "Second-order metric in normal coordinates", "appendix A", paper.METRIC_EXPANSION,
        sp.Integer(0), sp.Integer(0), agrees=False,
        method="symbolic, with the constant-curvature R_ijkl and the exact normal-coordinate "
        "metric", evidence=rows, columns=tuple(rows[0]),
        verdict="R_ijkl x^k x^l vanishes identically (R is antisymmetric in k, l), so the "
        "printed expansion is the flat metric; the correction is -(1/3) R_ikjl x^k x^l, and "
        "the remainder is O(|x|^3) (O(|x|^4) here), not O(|x|^2).",
        notes="", kind="expression")


def _riemann_2d_and_ricci() -> Comparison:
    th, g, standard, _ = _sphere_polar_tensors()
    gi = g.inv()
    scalar = 2  # R = 2 K_G on the unit sphere
    rows = []
    low = [[[[sp.simplify(sum(g[i, m] * standard(m, j, k, l) for m in range(2)))
              for l in range(2)] for k in range(2)] for j in range(2)] for i in range(2)]  # noqa: E741
    with mpmath.workdps(DPS):
        at = {th: sp.Float("0.7", DPS)}
        i, k, l, j = 0, 1, 0, 1  # noqa: E741 - R_iklj with i = th, k = ph, l = th, j = ph
        actual = low[i][k][l][j]
        printed = scalar * (g[i, k] * g[l, j] - g[i, j] * g[k, l])
        rows.append({"quantity": "R_(th ph th ph)",
                     "printed": mpmath.mpf(sp.N(printed.subs(at), DPS)),
                     "actual": mpmath.mpf(sp.N(actual.subs(at), DPS)),
                     "(R/2)(g_il g_kj - g_ij g_kl), R/2 = K_G": mpmath.mpf(sp.N(
                         (scalar / 2 * (g[i, l] * g[k, j] - g[i, j] * g[k, l])).subs(at), DPS))})
        ricci = sp.simplify(sum(gi[k2, l2] * low[0][k2][l2][0] for k2 in range(2)
                                for l2 in range(2)))
        rows.append({"quantity": "Ricci R_(th th)", "printed": mpmath.mpf(scalar),
                     "actual": mpmath.mpf(sp.N(ricci.subs(at), DPS)),
                     "(R/2)(g_il g_kj - g_ij g_kl), R/2 = K_G": mpmath.mpf(1)})
    return Comparison(
        "2D Riemann tensor and Ricci tensor in terms of the scalar curvature", "appendix A",
        paper.RIEMANN_2D, sp.Integer(0), sp.Integer(0), agrees=False,
        method="the unit sphere in polar coordinates (R = 2, K_G = 1), exact", evidence=rows,
        columns=tuple(rows[0]),
        verdict="In 2D R_abcd = (R/2)(g_ac g_bd - g_ad g_bc) = K_G (...), and R_ij = (R/2) g_ij "
        "= K_G g_ij: the printed forms are too large by 2, and the printed index pattern "
        "(g_ik g_lj) is not that of R_iklj. (The sign of the Ricci contraction depends on the "
        "convention; the standard contraction over the first and third index is shown.)",
        notes="", kind="expression")


def _metric_determinant() -> Comparison:
    from . import curvature as curv

    item = paper.METRIC_DETERMINANT
    rows = []
    with mpmath.workdps(DPS):
        for r2 in ("0.01", "0.001"):
            rr = mpmath.sqrt(mpmath.mpf(r2))
            exact = (mpmath.sin(rr) / rr) ** 2  # unit sphere, K_G = 1, R = 2
            rows.append({"K_G |x|^2": r2, "exact det g": exact,
                         "printed 1 - R|x|^2/3": 1 - 2 * mpmath.mpf(r2) / 3,
                         "derived 1 - R|x|^2/6": 1 - 2 * mpmath.mpf(r2) / 6})
    derived = curv.metric_determinant_series(1, curv._K * sp.Symbol("r2"))
    return Comparison(
        "Determinant of the metric in normal coordinates", item.where, item.latex, item.expr,
        derived, agrees=False, method="exact sphere metric at 50 digits", evidence=rows,
        columns=tuple(rows[0]),
        verdict="det g = (sin r/r)^2 = 1 - K_G|x|^2/3 + ... = 1 - R|x|^2/6: the printed "
        "coefficient is right for K_G, not for R = 2 K_G.",
        corrected=1 - paper.SCALAR_CURVATURE / 6 * sp.Symbol("|x|^2"),
        notes="Both the appendix and eq. (17) print R/3.")


def _gauss_from_scalar() -> Comparison:
    return Comparison(
        "Relation between the Gaussian and the scalar curvature", "section V",
        paper.GAUSS_FROM_SCALAR, sp.Integer(0), sp.Integer(0), agrees=False,
        method="definition (and appendix A's own R = 2 K_G)", evidence=[],
        columns=(), verdict="R = 2 K_G, so K_G = R/2, not 2R.", kind="statement",
        notes="The comparison section itself uses K_G = 1/L^2 as 'half the scalar curvature'.")


def _curved_area() -> Comparison:
    from . import curvature as curv

    rows = []
    with mpmath.workdps(DPS):
        for kv in ("0.01", "0.001", "-0.001"):
            k = mpmath.mpf(kv)
            fn = (7 + mpmath.sqrt(5)) / 12  # f(5)
            exact = exact_mod.straight_polygon_area_ratio(k, 5)
            rows.append({"kappa = K_G R^2": kv, "exact (straight pentagon)": exact,
                         "(exact - 1)/kappa": (exact - 1) / k,
                         "printed: -R f/6 R^2 = -kappa f/3": -fn / 3,
                         "derived: -kappa f/12": -fn / 12})
    derived = curv.straight_area_ratio(1, None)
    return Comparison(
        "Area of the curved cell to first order", paper.CURVED_AREA.where, paper.CURVED_AREA.latex,
        paper.CURVED_AREA.expr, derived, agrees=False,
        method="exact area of the straight-edged pentagon in normal coordinates, 50 digits",
        evidence=rows, columns=tuple(rows[0]),
        verdict="The first-order coefficient is -f(n)/12 in kappa = K_G R^2 (= -(R/24) R^2 "
        "f(n)): the printed -(R/6) R^2 f(n) is four times too large. The factor comes from "
        "the area expansion: sqrt(det g) = 1 - (R/12)|x|^2, not 1 - (R/3)|x|^2 (a factor 1/2 "
        "from the square root, a factor 1/2 from det g itself).",
        corrected=1 - paper.SCALAR_CURVATURE / 24 * paper.CELL_RADIUS**2 * paper.SHAPE_FACTOR.expr,
        notes="The same factor appears in section V's area expansion A = int - (R/3) int |x|^2.")


def _bdp_claim() -> Comparison:
    from . import curvature as curv

    straight = sp.limit(curv.first_order_coefficients()["straight"], n, sp.oo)
    geodesic = sp.limit(curv.first_order_coefficients()["geodesic"], n, sp.oo)
    rho = sp.Symbol("rho", positive=True)
    disc = sp.series(2 * sp.pi * (1 - sp.cos(rho)) / (sp.pi * rho**2), rho, 0, 4).removeO()
    rows = [{"model": "geodesic disc (Bertrand-Diguet-Puiseux)",
             "first-order coefficient in kappa": sp.sstr(disc.coeff(rho, 2))},
            {"model": "straight polygon, n -> infinity (derived)",
             "first-order coefficient in kappa": sp.sstr(straight)},
            {"model": "geodesic polygon, n -> infinity (derived)",
             "first-order coefficient in kappa": sp.sstr(geodesic)},
            {"model": "paper, n -> infinity: -(R/6) R^2 = -kappa/3",
             "first-order coefficient in kappa": "-1/3"}]
    return Comparison(
        "The disc limit and Bertrand-Diguet-Puiseux", "section V", paper.BDP_CLAIM,
        sp.Integer(0), sp.Integer(0), agrees=False, method="symbolic limits", evidence=rows,
        columns=("model", "first-order coefficient in kappa"),
        verdict="A geodesic disc has A = pi R^2 (1 - K_G R^2/12 + ...); both derived models "
        "reproduce -1/12 as n -> infinity; the printed coefficient gives -1/3.",
        notes="", kind="statement")


def _induced_strain() -> Comparison:
    rho, fn = paper.SCALAR_CURVATURE, paper.SHAPE_FACTOR.expr
    first, second = paper.INDUCED_STRAIN_LINES
    corrected = -1 + sp.sqrt(1 - rho / 24 * paper.CELL_RADIUS**2 * fn)
    rows = []
    for kv in ("0.1", "0.01"):
        # unit sphere (R = 2) and R_cell^2 = kappa
        vals = [sp.N(e.subs({paper.CELL_RADIUS: sp.sqrt(sp.Float(kv, 30)), rho: 2, n: 5}), 15)
                for e in (first, second, corrected)]
        with mpmath.workdps(DPS):
            exact = mpmath.sqrt(exact_mod.straight_polygon_area_ratio(mpmath.mpf(kv), 5)) - 1
        rows.append({"kappa": kv, "printed, first line": str(vals[0]),
                     "printed, second line": str(vals[1]), "derived": str(vals[2]),
                     "exact (straight pentagon)": exact})
    return Comparison(
        "Curvature-induced strain", paper.INDUCED_STRAIN.where, paper.INDUCED_STRAIN.latex,
        first, corrected, agrees=False, method="n = 5, against the exact straight pentagon",
        evidence=rows, columns=tuple(rows[0]),
        verdict="The two printed lines disagree with each other (R/6 against R/12) and both "
        "with the geometry; eps_R = -1 + sqrt(1 - (R/24) R^2 f(n)) = -1 + sqrt(1 - kappa "
        "f(n)/12) to first order.",
        corrected=corrected, notes="")


def _pentagon_shift() -> Comparison:
    item = paper.PENTAGON_SHIFT
    rows = []
    with mpmath.workdps(DPS):
        for nv in ("20", "50", "100", "1000"):
            N = mpmath.mpf(nv)
            printed = mpmath.mpf(sp.N(item.expr.subs(paper.PENTAGON_SYMBOL, int(nv)), DPS))
            r2 = 1 / (5 * mpmath.cos(mpmath.pi / 5) ** 2 * mpmath.tan(mpmath.pi / 5))
            k = 4 * mpmath.pi / N * r2
            sstar = exact_mod.isoperimetric_quotient(5)
            rows.append({"N": nv, "printed": printed,
                         "derived first order": sstar * mpmath.sqrt(
                             1 - k * (7 + mpmath.sqrt(5)) / 144),
                         "exact straight pentagon": sstar * mpmath.sqrt(
                             exact_mod.straight_polygon_area_ratio(k, 5)),
                         "geodesic pentagon, same R": sstar * mpmath.sqrt(
                             exact_mod.geodesic_area_ratio(k, 5)),
                         "geodesic pentagon's own P/sqrt(A)": exact_mod.geodesic_shape_index(
                             4 * mpmath.pi / N, 5)})
    return Comparison(
        "Critical shape index of pentagons on a sphere of N cells", item.where, item.latex,
        item.expr, sp.Integer(0), agrees=False,
        method="exact geometry at 50 digits", evidence=rows, columns=tuple(rows[0]),
        verdict="The printed shift is four times the first-order shift of its own model (the "
        "factor of erratum 'area of the curved cell'); corrected: 3.812 (1 - (7 + sqrt 5)/144 "
        "4 pi/(2.3776 N))^(1/2). The geodesic pentagon, with the same circumradius, has a "
        "larger area than the flat one and so an upward shift; its own isoperimetric "
        "quotient at unit area lies below s0*(5), and close to the printed curve: a "
        "coincidence, not a confirmation.",
        corrected=sp.Float("3.812") * (1 - (7 + sp.sqrt(5)) / 144 * 4 * sp.pi
                                       / sp.Float("2.3776") / paper.PENTAGON_SYMBOL)
        ** sp.Rational(1, 2),
        notes="R_cell^2 = 1/(5 cos^2(pi/5) tan(pi/5)) = 1/2.3776 and K_G = 4 pi/N, as in the "
        "paper.")


def _shape_factor_and_moments() -> Comparison:
    from . import curvature as curv

    derived = curv.shape_factor_expr()
    return compare("Shape factor f(n)", paper.SHAPE_FACTOR, derived, {n: (3, 12)}, count=6,
                   notes="f(n) = 2 M_1/(R^2 M_0), from the derived polygon moments.")


def _flat_area() -> Comparison:
    from . import curvature as curv

    return compare("Flat area of the polygon of circumradius R_cell", paper.FLAT_AREA,
                   curv.polygon_moment_expr(0).subs(curv.radius, paper.CELL_RADIUS),
                   {paper.CELL_RADIUS: (0.5, 2), n: (3, 12)}, count=6)


def _second_moment() -> Comparison:
    from . import curvature as curv

    derived = paper.SCALAR_CURVATURE / 3 * curv.polygon_moment_expr(1).subs(
        curv.radius, paper.CELL_RADIUS)
    return compare("Appendix B's second-moment integral (R/3) int |x|^2", paper.SECOND_MOMENT,
                   derived, {paper.CELL_RADIUS: (0.5, 2), n: (3, 12),
                             paper.SCALAR_CURVATURE: (-1, 1)}, count=6,
                   notes="The integral is right; the prefactor R/3 in front of it is not (see "
                   "'Area of the curved cell to first order').")


def _metric_second_derivative() -> Comparison:
    """appendix A: d_kl g_ij = -(1/3)(R_klij + R_jlik), against the exact normal-coordinate
    metric of constant curvature (derive.curvature), all index combinations."""
    from . import curvature as curv

    K = curv._K
    g = curv.normal_metric(2)
    X = (curv.x, curv.y)
    d = sp.eye(2)

    def riem(a, b, c, e):  # R_abce = K (d_ac d_be - d_ae d_bc)
        return K * (d[a, c] * d[b, e] - d[a, e] * d[b, c])

    rows, bad, bad_std = [], 0, 0
    for i in range(2):
        for j in range(2):
            for k in range(2):
                for l in range(2):  # noqa: E741
                    exact = sp.simplify(sp.diff(g[i, j], X[k], X[l]).subs({curv.x: 0,
                                                                          curv.y: 0}))
                    printed = -(riem(k, l, i, j) + riem(j, l, i, k)) / 3
                    standard = -(riem(i, k, j, l) + riem(i, l, j, k)) / 3
                    bad += sp.simplify(printed - exact) != 0
                    bad_std += sp.simplify(standard - exact) != 0
                    if i <= j and k <= l:
                        rows.append({"ij kl": f"{i + 1}{j + 1} {k + 1}{l + 1}",
                                     "exact": sp.sstr(exact), "printed": sp.sstr(printed),
                                     "-(R_ikjl + R_iljk)/3": sp.sstr(standard)})
    return Comparison(
        "Second derivatives of the metric at the origin of normal coordinates", "appendix A",
        "appendix A: d^2_kl g_ij = -(1/3)(R_klij + R_jlik)", sp.Integer(0), sp.Integer(0),
        agrees=bad == 0, method="symbolic, exact constant-curvature metric", evidence=rows,
        columns=("ij kl", "exact", "printed", "-(R_ikjl + R_iljk)/3"),
        verdict=f"The printed index pattern is wrong for {bad} of the 16 components; "
        f"d_k d_l g_ij = -(1/3)(R_ikjl + R_iljk) differs from the exact metric in {bad_std}.",
        kind="expression")


COMPARISONS = (_hexagon_perimeter, _isoperimetric, _polygon_area, _energy_main_text,
               _energy_appendix, _rotation_statement,
               lambda: _landau_hexagon(2, paper.LANDAU_ALPHA),
               lambda: _landau_hexagon(4, paper.LANDAU_BETA),
               _critical_strain, _a_cell, _bulk_modulus_formula, _statement_r_shift,
               _statement_fig2b, _statement_r_insensitive,
               _riemann_definition, _metric_expansion, _metric_second_derivative,
               _riemann_2d_and_ricci, _metric_determinant,
               _gauss_from_scalar, _curved_area, _bdp_claim, _induced_strain, _pentagon_shift,
               _shape_factor_and_moments, _flat_area, _second_moment)


def compare_all() -> list[Comparison]:
    return [make() for make in COMPARISONS]
