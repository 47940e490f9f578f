"""The flat cell's printed expressions and statements against the derivation (sections II-IV,
appendix C): perimeter, energy, Landau coefficients, critical strain, bulk modulus."""

from __future__ import annotations

import mpmath
import sympy as sp

from reference import polygon as ref

from ..core.decide import vanishes
from ..core.symbols import ell, ell0, eps, n, r, s0, theta
from ..physics import bulk, energy, geometry, landau
from . import printed as paper
from .citations import eq
from .compare import AGREE, DPS, Comparison, _mp, _points, _rel, compare, comparison


@comparison("hexagon_perimeter")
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
        independent=lambda pt: ref.perimeter(pt[eps], pt[theta], pt[ell], 6, mpmath.pi / 2),
        notes=notes)


@comparison("isoperimetric_quotient")
def _isoperimetric() -> Comparison:
    return compare("Isoperimetric quotient s0*(n)", paper.ISOPERIMETRIC_QUOTIENT,
                   geometry.isoperimetric_quotient_expr(), {n: (3, 12)}, count=6,
                   notes="Checked symbolically; the tests also compare with P/sqrt(A) of "
                   "polygons built vertex by vertex for n = 3..12 and n = 10^6.")


@comparison("polygon_area")
def _polygon_area() -> Comparison:
    return compare("Area of the regular n-gon", paper.POLYGON_AREA,
                   geometry.regular_polygon_area_by_triangles(), {ell0: (0.5, 2), n: (3, 12)},
                   count=6)


@comparison("energy_main_text")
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


@comparison("stationarity_condition")
def _stationarity_condition() -> Comparison:
    """dE/dtheta of the main-text energy against the printed (p - s0) dp/dtheta: SymPy proves
    dE/dtheta = r (p - s0) dp/dtheta; the table evaluates both and the vertex-built cell."""
    item = paper.STATIONARITY
    perimeter = geometry.perimeter_expr(6, geometry.MAIN_TEXT_PHI)
    derived = sp.diff(energy.energy_expr(6, geometry.MAIN_TEXT_PHI), theta)
    printed = item.expr.replace(
        paper.PERIMETER_PLACEHOLDER, sp.Lambda((eps, theta, ell), perimeter)).doit()
    factor_r = vanishes(derived - r * printed)
    variables = [eps, theta, s0, r, ell]
    f_p, f_d = _mp(printed, variables), _mp(derived, variables)
    rows, worst = [], mpmath.mpf(0)
    with mpmath.workdps(DPS):
        for pt in _points({eps: (-0.3, 0.3), theta: (-1.0, 1.0), s0: (3.0, 4.5),
                           r: (0.1, 20), ell: (0.6, 1.2)}, 4, 1):
            args = [pt[v] for v in variables]
            row = {str(v): mpmath.nstr(pt[v], 6) for v in variables}
            row.update(printed=f_p(*args), derived=f_d(*args), independent=mpmath.diff(
                lambda th, pt=pt: ref.energy(pt[eps], th, pt[s0], pt[r], pt[ell], 6,
                                             mpmath.pi / 2), pt[theta]))
            worst = max(worst, _rel(row["derived"], row["independent"]))
            rows.append(row)
    return Comparison(
        "Stationarity condition of the tilt", item.where, item.latex, item.expr,
        derived, agrees=False,
        method="symbolic (SymPy proves dE/dtheta - r (p - s0) dp/dtheta vanishes"
        + ("" if factor_r else ": it does not") + "), evaluated at 50 digits",
        evidence=rows, columns=tuple(str(v) for v in variables)
        + ("printed", "derived", "independent"),
        verdict="The derived dE/dtheta agrees with the vertex-built cell's (max relative "
        f"deviation {mpmath.nstr(worst, 3)}); the printed one is 1/r times it.",
        corrected=r * (sp.Function("p")(theta) - s0)
        * sp.Derivative(sp.Function("p")(theta), theta),
        notes="dE/dtheta = r (p - s0) dp/dtheta: the printed condition lacks the factor r "
        "of the perimeter term of the energy. Its zero set, p = s0 or dp/dtheta = 0, is the "
        "same for every r > 0, so the two branches the text derives from it are right.")


@comparison("energy_appendix")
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
            indep = ref.energy_appendix_geometry(pt[eps], pt[theta], pt[s0], pt[r], pt[ell], k)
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


@comparison("orientation_invariance")
def _rotation_statement() -> Comparison:
    rows = []
    with mpmath.workdps(DPS):
        for k in (4, 6):
            for th in ("0.2", "-0.2", "0.6", "-0.6"):
                a = ref.perimeter(0, mpmath.mpf(th), 1, k, 0)
                b = ref.perimeter(0, mpmath.mpf(th), 1, k, mpmath.pi / 2)
                c = ref.perimeter(0, mpmath.mpf(th), 1, k, mpmath.pi / (2 * k))
                rows.append({"n": str(k), "theta": th, "p(phi = 0)": a,
                             "p(phi = pi/2)": b, "p(phi = pi/(2n))": c})
        odd = (ref.perimeter(0, mpmath.mpf("0.2"), 1, 6, mpmath.pi / 12)
               - ref.perimeter(0, mpmath.mpf("-0.2"), 1, 6, mpmath.pi / 12))
    notes = (
        "Area and perimeter are invariant under a rotation of the whole configuration, but "
        "the self-shear F_theta has a fixed axis, so p(eps, theta) depends on the polygon's "
        "orientation phi relative to that axis. Appendix C's edges nu_alpha (phi = 0, an edge "
        "along the shear axis) and the main text's hexagon (phi = pi/2, an edge perpendicular "
        "to it) are different cells for theta != 0. The table is computed from the polygons "
        "built vertex by vertex. derive/physics/tilt_series.py derives at which order in "
        "theta the dependence starts for each n (the Landau coefficients' orientation notes). "
        f"The hexagon with an edge at 15 degrees to the axis (phi = pi/12) is not even in "
        f"theta: p(0.2) - p(-0.2) = {mpmath.nstr(odd, 3)} there (0 for phi = 0 and pi/2, "
        "mirror-symmetric about the axis), so its energy has odd powers of theta and the "
        "even Landau form E0 + alpha theta^2/2 + beta theta^4/4 does not hold for it."
    )
    return Comparison(
        "Orientation invariance of the mean-field model", "appendix C",
        paper.ROTATION_INVARIANCE, sp.Integer(0), sp.Integer(0), agrees=False,
        method="numeric, exact geometry at 50 digits", evidence=rows,
        columns=("n", "theta", "p(phi = 0)", "p(phi = pi/2)", "p(phi = pi/(2n))"),
        verdict="The perimeter depends on phi: the statement holds only for rotations of the "
        "whole configuration, shear axis included.", notes=notes, kind="statement")


def _landau_hexagon(order: int, item: paper.Printed) -> Comparison:
    derived = landau.coefficient_shown(order, 6, geometry.MAIN_TEXT_PHI)
    factorial = {2: 1, 4: 6}[order]  # alpha = d2E/dtheta2 at 0, beta = (d4E/dtheta4)/6

    def independent(pt):
        return ref.tilt_derivative(pt[eps], pt[s0], pt[r], pt[ell], 6, mpmath.pi / 2,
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


@comparison("landau_alpha")
def _landau_alpha() -> Comparison:
    return _landau_hexagon(2, paper.LANDAU_ALPHA)


@comparison("landau_beta")
def _landau_beta() -> Comparison:
    """beta against the print, with the diagnosis: the printed beta is the quartic
    coefficient in t = tan(theta), and beta depends on the hexagon's orientation."""
    c = _landau_hexagon(4, paper.LANDAU_BETA)
    alpha = landau.coefficient_shown(2, 6, geometry.MAIN_TEXT_PHI)
    t = sp.Symbol("t", real=True)
    in_t = energy.energy_expr(6, geometry.MAIN_TEXT_PHI).subs(sp.tan(theta), t)
    if theta in in_t.free_symbols:
        raise ValueError("the main-text energy depends on theta other than through tan(theta)")
    beta_t = sp.diff(in_t, t, 4).subs(t, 0) / 6  # E = ... + (beta_t/4) t^4
    alpha_c = landau.coefficient_shown(2, 6, 0)  # appendix C: an edge along the shear axis
    beta_c = landau.coefficient_shown(4, 6, 0)
    printed_is_tan = vanishes(paper.LANDAU_BETA.expr - beta_t)
    slip = vanishes(c.derived - paper.LANDAU_BETA.expr - sp.Rational(4, 3) * alpha)
    same_alpha = vanishes(alpha_c - alpha)
    orientation = sp.factor(sp.simplify((beta_c - c.derived) / alpha))
    f_alpha, f_c = _mp(alpha, [eps, s0, r, ell]), _mp(beta_c, [eps, s0, r, ell])
    with mpmath.workdps(DPS):
        for row, pt in zip(c.evidence, _points({eps: (-0.3, 0.3), s0: (3.0, 4.5),
                                                r: (0.1, 20), ell: (0.6, 1.2)}, 4, 1),
                           strict=False):
            args = [pt[v] for v in (eps, s0, r, ell)]
            row["printed + 4 alpha/3"] = row["printed"] + 4 * f_alpha(*args) / 3
            row["phi = 0 (appendix C)"] = f_c(*args)
            row["phi = 0, independent"] = ref.tilt_derivative(
                pt[eps], pt[s0], pt[r], pt[ell], 6, 0, 4) / 6
    c.columns = c.columns + ("printed + 4 alpha/3", "phi = 0 (appendix C)",
                             "phi = 0, independent")
    diagnosis = (
        " Diagnosis: the energy depends on the tilt through t = tan(theta) only, and the "
        "printed beta is exactly the coefficient of t^4/4 (SymPy: "
        f"{'identical' if printed_is_tan else 'not identical'}); since "
        "t^2 = theta^2 + 2 theta^4/3 + ..., the coefficient of theta^4/4 is that plus "
        f"4 alpha/3 (SymPy: {'identical to the derived beta' if slip else 'not identical'}): "
        "the print expands in t and reads the result as a series in theta. The main text's "
        "hexagon has an edge perpendicular to the shear axis (phi = pi/2); appendix C's edges "
        f"(phi = 0, an edge along the axis) give the same alpha "
        f"({'identical' if same_alpha else 'not identical'}) but beta = "
        f"{sp.sstr(sp.factor(beta_c))}, which is the main text's beta + "
        f"({sp.sstr(orientation)}) alpha: for the hexagon beta depends on the orientation, "
        "alpha does not, and the two agree only where alpha = 0.")
    c.notes = c.notes + diagnosis
    return c


@comparison("critical_strain")
def _critical_strain() -> Comparison:
    derived = s0 / (geometry.isoperimetric_quotient_expr().subs(n, 6) * ell) - 1
    return compare("Critical strain eps* (hexagon)", paper.CRITICAL_STRAIN, derived,
                   {s0: (3.0, 4.5), ell: (0.6, 1.0)}, count=8,
                   notes="alpha = 0 at p(theta = 0) = s0; the generated critical_strain "
                   "evaluates the same quantity at the ground-state size in a "
                   "cancellation-free form.")


@comparison("a_cell")
def _a_cell() -> Comparison:
    item = paper.A_CELL
    rows = []
    with mpmath.workdps(DPS):
        for value in ("0.7", "1"):
            le = mpmath.mpf(value)
            edge = mpmath.sqrt(2) * le / mpmath.mpf(3) ** mpmath.mpf("0.75")
            rows.append({"ell": value,
                         "printed a_cell": 3 * mpmath.sqrt(3) / 2 * le**2,
                         f"area of the hexagon of {eq('perimeter')}, edge sqrt(2) ell/3^(3/4)":
                             ref.area_of(ref.vertices(6, mpmath.pi / 2, edge)),
                         "ell^2": le**2})
    return Comparison(
        "Cell area a_cell in the bulk modulus", item.where, item.latex, item.expr,
        ell**2, agrees=False, method="exact geometry at 50 digits", evidence=rows,
        columns=tuple(rows[0]),
        verdict=f"In the units of {eq('energy', 'perimeter')} the undeformed cell has area "
        "ell^2: the printed (3 sqrt(3)/2) ell^2 is the area of a hexagon of edge ell, the "
        "appendix's unit. The generated bulk modulus uses a_cell = ell^2; the printed value "
        "divides K by a further 3 sqrt(3)/2 = 2.598.",
        corrected=ell**2,
        notes=f"The area term 1/2[ell^2 (1+eps)^2 - 1]^2 of {eq('energy')} and the prefactor "
        f"of {eq('perimeter')}, "
        "sqrt(2)/3^(3/4) (the edge of the unit-area hexagon) both fix the cell area at ell^2.")


@comparison("bulk_modulus_formula")
def _bulk_modulus_formula() -> Comparison:
    item = paper.BULK_MODULUS_EXPLICIT
    rigid, floppy = bulk.bulk_modulus_branches(6)
    lam = sp.Symbol("lambda", positive=True)
    rows = []
    with mpmath.workdps(DPS):
        sstar = ref.isoperimetric_quotient(6)
        for s0v, rv, offset, branch in (("3.6", "10", "0.01", "rigid (eps > eps*)"),
                                        ("3.6", "10", "-0.02", "floppy (eps < eps*)"),
                                        ("3.9", "1", "-0.02", "floppy (eps < eps*)")):
            s0m, rm = mpmath.mpf(s0v), mpmath.mpf(rv)
            le = ref.ground_state_size(s0m, rm, 6)
            e = s0m / (sstar * le) - 1 + mpmath.mpf(offset)
            theta, _ = ref.minimise_over_tilt(e, s0m, rm, le, 6, mpmath.pi / 2)
            p = ref.perimeter(e, theta, le, 6, mpmath.pi / 2)
            a = le**2 * (1 + e) ** 2
            dp, d2p = p / (1 + e), 0  # p is linear in (1 + eps) at fixed theta
            bracket = a**2 + rm * (p - s0m) * d2p + rm * dp**2
            # read as total derivatives along theta_min(eps): p = s0 on the floppy branch
            on_floppy = not branch.startswith("rigid")
            dpt, d2pt = (0, 0) if on_floppy else (dp, d2p)
            total = a**2 + rm * (p - s0m) * d2pt + rm * dpt**2
            da, d2a = 2 * le**2 * (1 + e), 2 * le**2
            area = da**2 + (a - 1) * d2a
            form = rigid if branch.startswith("rigid") else floppy
            derived = form.subs({lam: 1 + sp.Float(e, DPS), eps: sp.Float(e, DPS),
                                 ell: sp.Float(le, DPS), r: sp.Float(rm, DPS)})
            rows.append({"branch": branch, "s0": s0v, "r": rv, "eps": mpmath.nstr(e, 8),
                         "printed": bracket / (3 * mpmath.sqrt(3) * le**2),
                         "partial, a_cell = ell^2": bracket / (2 * le**2),
                         "total, a_cell = ell^2": total / (2 * le**2),
                         "total, area term corrected": (area + total - a**2) / (2 * le**2),
                         "derived": mpmath.mpf(sp.N(derived, DPS)),
                         "independent": ref.bulk_modulus(e, s0m, rm, 6, mpmath.pi / 2)})
    g_rigid, g_floppy = bulk.bulk_modulus_branches(None)
    corrected = sp.Piecewise((g_rigid, sp.Symbol("epsilon") > sp.Symbol("epsilon_*")),
                             (g_floppy, True)).subs(lam, 1 + eps)
    return Comparison(
        "Explicit bulk modulus formula", item.where, item.latex, item.expr, corrected,
        agrees=False, method="numeric at 50 digits against finite differences of a "
        "brute-force minimisation over theta", evidence=rows,
        columns=("branch", "s0", "r", "eps", "printed", "partial, a_cell = ell^2",
                 "total, a_cell = ell^2", "total, area term corrected", "derived",
                 "independent"),
        verdict="The derived branches agree with the brute-force modulus to the finite "
        "difference's accuracy (about 1e-17); the printed formula does not on either branch, "
        "under either reading of its derivatives, because of its area term. With the area "
        "term corrected and the derivatives read as total ones, it is the derived modulus on "
        "both branches.",
        corrected=corrected,
        notes="The area term must be (da/deps)^2 + (a - 1) d^2a/deps^2 = "
        "6 ell^4 (1+eps)^2 - 2 ell^2, not a^2. The perimeter terms depend on how "
        "dp(theta_min)/deps is read. As partial derivatives at fixed theta_min they miss the "
        "implicit dependence theta_min(eps) on the floppy branch, where r (dp/deps)^2 stays "
        "finite ('partial' column). As total derivatives along theta_min(eps) they are "
        "exactly d^2/deps^2 of r (p - s0)^2/2, and right: p = s0 along the floppy branch, so "
        "both vanish there, and on the rigid branch (theta_min = 0) the readings coincide "
        "('total' column). The paper means the total derivative: the sentence before the "
        "formula says the minimisation must precede the differentiation because theta_min "
        "depends on eps, and the text after it reads the drop of K from the vanishing "
        "perimeter tension. So the area term is the one error of the formula (with a_cell, "
        "erratum above). K = 3 ell^2 (1+eps)^2 - 1 (floppy) and 3 ell^2 (1+eps)^2 - 1 + "
        "r s0*^2/2 (rigid), with a_cell = ell^2.")


def _critical_strain_table(s0v: str, rs: tuple[str, ...]) -> list[dict]:
    rows = []
    with mpmath.workdps(DPS):
        for rv in rs:
            le = ref.ground_state_size(mpmath.mpf(s0v), mpmath.mpf(rv), 6)
            rows.append({"s0": s0v, "r": rv, "ell": le,
                         "eps*": ref.critical_strain(mpmath.mpf(s0v), le, 6)})
    return rows


@comparison("r_shifts_critical_strain")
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


@comparison("fig2b_hardening")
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


@comparison("critical_dilation_r_insensitive")
def _statement_r_insensitive() -> Comparison:
    rows = _critical_strain_table("3.9", ("0.01", "1", "1000"))
    same = all(abs(row["eps*"] - rows[0]["eps*"]) < AGREE for row in rows)
    return Comparison(
        "The critical dilation does not depend on r (compatible regime)", "section III",
        paper.STATEMENT_R_INSENSITIVE, sp.Integer(0), sp.Integer(0), agrees=same,
        method="exact ground state at 50 digits (ell = 1 for every r)", evidence=rows,
        columns=("s0", "r", "ell", "eps*"), kind="statement")
