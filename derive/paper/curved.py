"""The curvature side's printed expressions and statements against the derivation (section V,
appendices A and B): the metric in normal coordinates, the polygon area integrals, the shifted
critical shape index."""

from __future__ import annotations

import mpmath
import sympy as sp

from reference import polygon as ref

from ..core.decide import vanishes
from ..core.symbols import n
from ..physics import curvature as curv
from ..physics.curvature import riemann
from . import printed as paper
from .citations import eq
from .compare import DPS, Comparison, compare, comparison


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


@comparison("riemann_definition")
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


@comparison("metric_expansion")
def _metric_expansion() -> Comparison:
    xs = sp.symbols("x1 x2", real=True)
    K = sp.Symbol("K", real=True)
    d = sp.eye(2)

    def riem(i, j, k, l):  # noqa: E741 - R_ijkl = K (d_ik d_jl - d_il d_jk)
        return riemann(K, i, j, k, l)

    printed = [[sp.expand(d[i, j] - sum(riem(i, j, k, l) * xs[k] * xs[l]
                                        for k in range(2) for l in range(2)) / 3)  # noqa: E741
                for j in range(2)] for i in range(2)]
    fixed = [[sp.expand(d[i, j] - sum(riem(i, k, j, l) * xs[k] * xs[l]
                                      for k in range(2) for l in range(2)) / 3)  # noqa: E741
              for j in range(2)] for i in range(2)]
    exact = curv.normal_metric(1).subs({curv.x: xs[0], curv.y: xs[1]}).subs(curv.K, K)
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


@comparison("christoffel_derivative")
def _christoffel_derivative() -> Comparison:
    """appendix A: d_l Gamma^k_ij = -(1/3)(R^k_ijl + R^k_jil) at the origin of normal
    coordinates, every component, with the paper's own Riemann definition (its quadratic
    terms vanish there, since Gamma(x0) = 0)."""
    g = curv.normal_metric(2)
    X = (curv.x, curv.y)
    gi = g.inv()
    gamma = [[[sum(gi[k, m] * (sp.diff(g[m, i], X[j]) + sp.diff(g[m, j], X[i])
                               - sp.diff(g[i, j], X[m])) for m in range(2)) / 2
               for j in range(2)] for i in range(2)] for k in range(2)]
    origin = {curv.x: 0, curv.y: 0}
    at_origin = [sp.simplify(gamma[k][i][j].subs(origin))
                 for k in range(2) for i in range(2) for j in range(2)]
    d = {(k, i, j, l): sp.simplify(sp.diff(gamma[k][i][j], X[l]).subs(origin))
         for k in range(2) for i in range(2) for j in range(2) for l in range(2)}  # noqa: E741

    def riem(a, b, c, e):  # the paper's R^a_bce at x0: d_c G^a_be - d_e G^a_bc (+ 0)
        return d[(a, b, e, c)] - d[(a, b, c, e)]

    rows, agree = [], 0
    for (k, i, j, l), value in d.items():  # noqa: E741
        printed = sp.simplify(-(riem(k, i, j, l) + riem(k, j, i, l)) / 3)
        agree += sp.simplify(printed - value) == 0
        if i <= j:
            rows.append({"k ij l": f"{k + 1} {i + 1}{j + 1} {l + 1}",
                         "d_l Gamma^k_ij (exact)": sp.sstr(value),
                         "-(R^k_ijl + R^k_jil)/3": sp.sstr(printed)})
    flat = all(v == 0 for v in at_origin)
    constraint = all(sp.simplify(d[(i, k, l, j)] + d[(i, l, j, k)] + d[(i, j, k, l)]) == 0
                     for i in range(2) for j in range(2) for k in range(2)
                     for l in range(2))  # noqa: E741 - d_j G^i_kl + d_k G^i_lj + d_l G^i_jk
    return Comparison(
        "Derivatives of the Christoffel symbols at the origin of normal coordinates",
        "appendix A", "appendix A: d_l Gamma^k_ij = -(1/3)(R^k_ijl + R^k_jil)",
        sp.Integer(0), sp.Integer(0), agrees=agree == 16 and flat and constraint,
        method="symbolic, the Christoffel symbols of the constant-curvature metric in normal "
        "coordinates (derive.physics.curvature.normal_metric), all 16 components",
        evidence=rows, columns=("k ij l", "d_l Gamma^k_ij (exact)", "-(R^k_ijl + R^k_jil)/3"),
        notes=f"Gamma(x0) = 0 in every component ({'true' if flat else 'false'}), so the "
        "quadratic terms of the paper's Riemann definition vanish at x0, whatever their "
        "indices, and R^k_ijl = d_j Gamma^k_il - d_l Gamma^k_ij there. With it the printed "
        f"relation holds in {agree} of the 16 components (the table shows those with "
        "i <= j; Gamma is symmetric in i, j), and the differential constraint before it "
        "(d_j Gamma^i_kl + d_k Gamma^i_lj + d_l Gamma^i_jk = 0 at x0) holds in every component "
        f"({'true' if constraint else 'false'}). The appendix's error starts at the next "
        "step, the metric's second derivatives.",
        kind="expression")


@comparison("metric_second_derivative")
def _metric_second_derivative() -> Comparison:
    """appendix A: d_kl g_ij = -(1/3)(R_klij + R_jlik), against the exact normal-coordinate
    metric of constant curvature (derive.curvature), all index combinations."""
    K = curv.K
    g = curv.normal_metric(2)
    X = (curv.x, curv.y)

    def riem(a, b, c, e):  # R_abce = K (d_ac d_be - d_ae d_bc)
        return riemann(K, a, b, c, e)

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


@comparison("riemann_2d_and_ricci")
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


@comparison("metric_2d")
def _metric_2d() -> Comparison:
    """appendix A, to lowest order: g_ij = delta_ij - (1/3) R (d_ik d_lj - d_ij d_kl) x^k x^l
    with R = 2 K_G, against the exact metric of constant curvature in normal coordinates."""
    xs = (curv.x, curv.y)
    K = curv.K
    scalar = 2 * K  # the paper's R = 2 K_G
    d = sp.eye(2)
    printed = sp.Matrix(2, 2, lambda i, j: sp.expand(d[i, j] - scalar / 3 * sum(
        (d[i, k] * d[l, j] - d[i, j] * d[k, l]) * xs[k] * xs[l]
        for k in range(2) for l in range(2))))  # noqa: E741
    exact = curv.normal_metric(1)
    r2 = curv.x**2 + curv.y**2
    exact = exact.applyfunc(lambda e: sp.expand(sp.simplify(e)))
    # both as delta + c (delta |x|^2 - x x^T): c from the 1,1 component at x = 0
    c_printed = sp.simplify((printed[0, 0] - 1) / curv.y**2)
    c_exact = sp.simplify((exact[0, 0] - 1) / curv.y**2)
    shape = sp.Matrix(2, 2, lambda i, j: d[i, j] * r2 - xs[i] * xs[j])
    if not (vanishes_matrix(printed - d - c_printed * shape)
            and vanishes_matrix(exact - d - c_exact * shape)):
        raise ValueError("a 2D metric of the comparison is not delta + c (delta |x|^2 - x x^T)")
    rho2 = sp.Symbol("r2", positive=True)

    def det_first_order(m):
        value = sp.expand(m.det()).subs({curv.x: sp.sqrt(rho2), curv.y: 0})
        return sp.series(value, K, 0, 2).removeO()
    rows = [{"component": f"g_{i + 1}{j + 1}", "printed (R = 2 K_G)": sp.sstr(printed[i, j]),
             "exact, first order": sp.sstr(exact[i, j])} for i in range(2) for j in range(2)]
    rows.append({"component": "det g, first order (|x|^2 = r2)",
                 "printed (R = 2 K_G)": sp.sstr(det_first_order(printed)),
                 "exact, first order": sp.sstr(det_first_order(exact))})
    ratio = sp.simplify(c_printed / c_exact)
    return Comparison(
        "Lowest-order metric of a surface in normal coordinates", "appendix A",
        "appendix A: g_ij = delta_ij - (1/3) R (delta_ik delta_lj - delta_ij delta_kl) x^k x^l "
        "+ O(|x|^3)", sp.Integer(0), sp.Integer(0), agrees=ratio == 1,
        method="symbolic, against the exact constant-curvature metric in normal coordinates",
        evidence=rows, columns=("component", "printed (R = 2 K_G)", "exact, first order"),
        verdict=f"As printed, g = delta + ({sp.sstr(c_printed)}) (delta |x|^2 - x x^T); the "
        f"sphere's is delta + ({sp.sstr(c_exact)}) (delta |x|^2 - x x^T): the printed "
        f"correction is {sp.sstr(ratio)} times it, the wrong sign and twice the size. Its "
        "determinant is 1 + R|x|^2/3, which contradicts the det g = 1 - R|x|^2/3 printed "
        "right after it (itself wrong by a factor 2, erratum 'Determinant of the metric in "
        "normal coordinates'). The erratum 'Second-order metric in normal coordinates' is "
        "about the general expansion before it, which vanishes identically as printed; this "
        "display is a separate error.", kind="expression")


def vanishes_matrix(m: sp.Matrix) -> bool:
    return all(sp.simplify(e) == 0 for e in m)


@comparison("metric_determinant")
def _metric_determinant() -> Comparison:
    item = paper.METRIC_DETERMINANT
    rows = []
    with mpmath.workdps(DPS):
        for r2 in ("0.01", "0.001"):
            rr = mpmath.sqrt(mpmath.mpf(r2))
            exact = (mpmath.sin(rr) / rr) ** 2  # unit sphere, K_G = 1, R = 2
            rows.append({"K_G |x|^2": r2, "exact det g": exact,
                         "printed 1 - R|x|^2/3": 1 - 2 * mpmath.mpf(r2) / 3,
                         "derived 1 - R|x|^2/6": 1 - 2 * mpmath.mpf(r2) / 6})
    derived = curv.metric_determinant_series(1, curv.K * sp.Symbol("r2"))
    return Comparison(
        "Determinant of the metric in normal coordinates", item.where, item.latex, item.expr,
        derived, agrees=False, method="exact sphere metric at 50 digits", evidence=rows,
        columns=tuple(rows[0]),
        verdict="det g = (sin r/r)^2 = 1 - K_G|x|^2/3 + ... = 1 - R|x|^2/6: the printed "
        "coefficient is right for K_G, not for R = 2 K_G.",
        corrected=1 - paper.SCALAR_CURVATURE / 6 * sp.Symbol("|x|^2"),
        notes=f"Both the appendix ({eq('metric_determinant_appendix')}) and section V "
        f"({eq('metric_determinant')}) print R/3.")


@comparison("gauss_from_scalar")
def _gauss_from_scalar() -> Comparison:
    return Comparison(
        "Relation between the Gaussian and the scalar curvature", "section V",
        paper.GAUSS_FROM_SCALAR, sp.Integer(0), sp.Integer(0), agrees=False,
        method="definition (and appendix A's own R = 2 K_G)", evidence=[],
        columns=(), verdict="R = 2 K_G, so K_G = R/2, not 2R.", kind="statement",
        notes="The comparison section itself uses K_G = 1/L^2 as 'half the scalar curvature'.")


@comparison("curved_area")
def _curved_area() -> Comparison:
    rows = []
    with mpmath.workdps(DPS):
        for kv in ("0.01", "0.001", "-0.001"):
            k = mpmath.mpf(kv)
            fn = (7 + mpmath.sqrt(5)) / 12  # f(5)
            exact = ref.straight_polygon_area_ratio(k, 5)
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


@comparison("bertrand_diguet_puiseux")
def _bdp_claim() -> Comparison:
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
    # the regular geodesic n-gon for every n: 5/12 - cos^2(pi/n)/2, and where it changes sign
    closed = sp.Rational(5, 12) - sp.cos(sp.pi / n) ** 2 / 2
    general = curv.first_order_coefficients()["geodesic"]
    if not vanishes(general - closed):
        raise ValueError(f"the geodesic polygon's coefficient {general} is not {closed}")
    rows.append({"model": "geodesic polygon, any n (derived)",
                 "first-order coefficient in kappa": "5/12 - cos(pi/n)^2/2"})
    signs = {}
    for k in range(3, 10):
        value = sp.nsimplify(general.subs(n, k))
        signs[k] = sp.N(value, 30) > 0
        rows.append({"model": f"geodesic polygon, n = {k}",
                     "first-order coefficient in kappa": f"{sp.N(value, 6)}"})
    last = max(k for k, positive in signs.items() if positive)
    return Comparison(
        "The disc limit and Bertrand-Diguet-Puiseux", "section V", paper.BDP_CLAIM,
        sp.Integer(0), sp.Integer(0), agrees=False, method="symbolic limits", evidence=rows,
        columns=("model", "first-order coefficient in kappa"),
        verdict="A geodesic disc has A = pi R^2 (1 - K_G R^2/12 + ...); both derived models "
        "reproduce -1/12 as n -> infinity; the printed coefficient gives -1/3. At finite n "
        "the two cell models differ even in sign: the straight-edged n-gon in normal "
        "coordinates (the paper's model) has -f(n)/12 < 0 for every n, while the regular "
        "geodesic n-gon of circumradius R has A = A_flat [1 + K_G R^2 (5/12 - cos^2(pi/n)/2) "
        f"+ O(R^4)], positive (a larger cell on the sphere) for n <= {last} and negative from "
        f"n = {last + 1} on, tending to -1/12.",
        notes="", kind="statement")


@comparison("induced_strain")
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
            exact = mpmath.sqrt(ref.straight_polygon_area_ratio(mpmath.mpf(kv), 5)) - 1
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


def pentagon_models(cells: int) -> dict:
    """The pentagon on a sphere of ``cells`` unit cells, at the working precision:
    eq:pentagonshift as printed, the paper's model carried out correctly (first order),
    kappa = K_G R_cell^2 with R_cell that of the flat unit pentagon, and the regular geodesic
    pentagon's own P/sqrt(A) at unit area."""
    N = mpmath.mpf(cells)
    printed = mpmath.mpf(sp.N(paper.PENTAGON_SHIFT.expr.subs(paper.PENTAGON_SYMBOL, cells),
                              mpmath.mp.dps))
    r2 = 1 / (5 * mpmath.cos(mpmath.pi / 5) ** 2 * mpmath.tan(mpmath.pi / 5))
    kappa = 4 * mpmath.pi / N * r2
    first = ref.isoperimetric_quotient(5) * mpmath.sqrt(1 - kappa * (7 + mpmath.sqrt(5)) / 144)
    return {"printed": printed, "first": first, "kappa": kappa,
            "geodesic": ref.geodesic_shape_index(4 * mpmath.pi / N, 5)}


@comparison("pentagon_shift")
def _pentagon_shift() -> Comparison:
    item = paper.PENTAGON_SHIFT
    rows = []
    with mpmath.workdps(DPS):
        sstar = ref.isoperimetric_quotient(5)
        for nv in ("20", "50", "100", "1000"):
            m = pentagon_models(int(nv))
            k = m["kappa"]
            rows.append({"N": nv, "printed": m["printed"], "derived first order": m["first"],
                         "exact straight pentagon": sstar * mpmath.sqrt(
                             ref.straight_polygon_area_ratio(k, 5)),
                         "geodesic pentagon, same R": sstar * mpmath.sqrt(
                             ref.geodesic_area_ratio(k, 5)),
                         "geodesic pentagon's own P/sqrt(A)": m["geodesic"]})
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


@comparison("shape_factor")
def _shape_factor_and_moments() -> Comparison:
    derived = curv.shape_factor_expr()
    return compare("Shape factor f(n)", paper.SHAPE_FACTOR, derived, {n: (3, 12)}, count=6,
                   notes="f(n) = 2 M_1/(R^2 M_0), from the derived polygon moments.")


@comparison("flat_area")
def _flat_area() -> Comparison:
    return compare("Flat area of the polygon of circumradius R_cell", paper.FLAT_AREA,
                   curv.polygon_moment_expr(0).subs(curv.radius, paper.CELL_RADIUS),
                   {paper.CELL_RADIUS: (0.5, 2), n: (3, 12)}, count=6)


@comparison("second_moment")
def _second_moment() -> Comparison:
    derived = paper.SCALAR_CURVATURE / 3 * curv.polygon_moment_expr(1).subs(
        curv.radius, paper.CELL_RADIUS)
    return compare("Appendix B's second-moment integral (R/3) int |x|^2", paper.SECOND_MOMENT,
                   derived, {paper.CELL_RADIUS: (0.5, 2), n: (3, 12),
                             paper.SCALAR_CURVATURE: (-1, 1)}, count=6,
                   notes="The integral is right; the prefactor R/3 in front of it is not (see "
                   "'Area of the curved cell to first order').")
