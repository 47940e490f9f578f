"""Statements of the text (not displayed equations) decided by exact computation: the ground
state's gap, where ell = 1 is a fair approximation, two claims of appendix A about the metric
and one of appendix C about the deformation gradients."""

from __future__ import annotations

import re

import mpmath
import sympy as sp

from reference import polygon as ref

from . import printed as paper
from .citations import figure_number, names_of, number
from .compare import DPS, Comparison, comparison
from .equation_numbers import FIGURES, ROWS


def _fmt(x, digits: int = 12) -> str:
    return mpmath.nstr(mpmath.mpf(x), digits)


@comparison("gapped_ground_state")
def _gapped_ground_state() -> Comparison:
    """The minimised energy at eps = 0, the polygon built vertex by vertex, minimised over
    the tilt by golden-section search: positive below s0*(6), zero at and above it."""
    rows = []
    with mpmath.workdps(DPS):
        sstar = ref.isoperimetric_quotient(6)
        energies = []
        for label, s0 in (("3.5", "3.5"), ("3.7", "3.7"), ("s0*(6)", sstar), ("3.8", "3.8"),
                          ("4.0", "4.0")):
            s0 = mpmath.mpf(s0)
            e = ref.minimised_energy(0, s0, mpmath.mpf(1), 6, mpmath.pi / 2)
            energies.append(e)
            # the zeros as a bound: the search's last digits are not a result
            rows.append({"s0": label, "s0 - s0*(6)": _fmt(s0 - sstar, 3),
                         "min E (eps = 0, r = 1)": _fmt(e, 6) if e > 1e-40 else "< 1e-40"})
    agrees = energies[0] > 0 and energies[1] > 0 and all(abs(e) < 1e-40 for e in energies[2:])
    return Comparison(
        "The ground state is gapped below s0* and has zero energy above it", "section II",
        paper.STATEMENT_GAPPED_GROUND_STATE, sp.Integer(0), sp.Integer(0), agrees=agrees,
        method="the vertex-built hexagon at its ground-state size, minimised over the tilt at "
        "50 digits", evidence=rows, columns=tuple(rows[0]), kind="statement",
        notes="At and above s0*(6) the tilt that makes p = s0 exists and the energy vanishes "
        "(ell = 1); below, the regular cell keeps both tensions.")


@comparison("unit_size_large_r")
def _unit_size_large_r() -> Comparison:
    """ell(s0, r) at 50 digits against 1 and s0/s0*(n): for r >> 1 the perimeter wins and the
    size tends to s0/s0*, not to 1."""
    rows = []
    with mpmath.workdps(DPS):
        sstar = ref.isoperimetric_quotient(5)
        s0 = mpmath.mpf("3.6")
        for r in ("0.01", "1", "100", "10000"):
            ell = ref.ground_state_size(s0, mpmath.mpf(r), 5)
            rows.append({"n": 5, "s0": "3.6", "r": r, "ell": _fmt(ell, 8),
                         "s0/s0*(5)": _fmt(s0 / sstar, 8), "1 - ell": _fmt(1 - ell, 3)})
    return Comparison(
        "Where the cell size ell is close to 1", "section V (the shifted critical shape index)",
        paper.STATEMENT_UNIT_SIZE, sp.Integer(0), sp.Integer(0), agrees=False,
        method="exact ground state at 50 digits", evidence=rows, columns=tuple(rows[0]),
        verdict="ell -> 1 near the critical point and for r << 1 (the area term wins); for "
        "r >> 1 the perimeter term wins and ell -> s0/s0*(n), which is not 1 away from the "
        "critical point: 'large rigidity ratio' should read 'small'.",
        notes="The ground state minimises (ell^2 - 1)^2/2 + r (s0* ell - s0)^2/2: ell = 1 at "
        "r = 0 and ell = s0/s0* as r -> infinity.", kind="statement")


@comparison("metric_compatibility")
def _metric_compatibility() -> Comparison:
    """A symmetric metric with a symmetric (torsion-free) connection that is not its own:
    the Euclidean plane in polar coordinates, g = diag(1, rho^2), with Gamma = 0."""
    rho = sp.Symbol("rho", positive=True)
    g = sp.diag(1, rho**2)
    coords = (rho, sp.Symbol("vartheta", real=True))
    # nabla_k g_ij = d_k g_ij - Gamma^p_ki g_pj - Gamma^p_kj g_ip, with Gamma = 0
    nabla = {(i, j, k): sp.diff(g[i, j], coords[k]) for i in range(2) for j in range(2)
             for k in range(2)}
    nonzero = {key: value for key, value in nabla.items() if value != 0}
    rows = [{"component": f"nabla_{k} g_{i}{j}", "value": sp.sstr(v)}
            for (i, j, k), v in nonzero.items()]
    return Comparison(
        "What makes the covariant derivative of the metric vanish", "appendix A",
        paper.STATEMENT_METRIC_COMPATIBILITY, sp.Integer(0), sp.Integer(0),
        agrees=not nonzero, method="exact (SymPy): a symmetric metric and a torsion-free "
        "connection that is not its Levi-Civita connection", evidence=rows,
        columns=("component", "value"),
        verdict="nabla g = 0 is not implied by the metric's symmetry: it is the condition "
        "(metric compatibility) that, with zero torsion, defines the Levi-Civita connection. "
        "The equation the appendix writes from it is right for that connection.",
        notes="The plane in polar coordinates, g = diag(1, rho^2), with the connection "
        "Gamma = 0 (symmetric, torsion-free): g is symmetric and nabla g != 0.",
        kind="statement")


@comparison("flat_if_quadratic_vanishes")
def _flat_if_quadratic_vanishes() -> Comparison:
    """The monkey saddle z = x^3 - 3 x y^2: K_G = 0 at the origin, so the metric's quadratic
    term vanishes there, and K_G < 0 at every other point near it."""
    x, y = sp.symbols("x y", real=True)
    z = x**3 - 3 * x * y**2
    zx, zy = sp.diff(z, x), sp.diff(z, y)
    gauss = sp.factor((sp.diff(z, x, 2) * sp.diff(z, y, 2) - sp.diff(z, x, y) ** 2)
                      / (1 + zx**2 + zy**2) ** 2)
    points = ((0, 0), (sp.Rational(1, 10), 0), (0, sp.Rational(1, 10)),
              (sp.Rational(-1, 20), sp.Rational(1, 20)))
    rows = [{"(x, y)": f"({px}, {py})", "K_G": _fmt(sp.N(gauss.subs({x: px, y: py}), 30), 6)}
            for px, py in points]
    flat_nearby = all(gauss.subs({x: px, y: py}) == 0 for px, py in points)
    return Comparison(
        "A vanishing quadratic term does not make the metric flat", "appendix A",
        paper.STATEMENT_FLAT_IF_QUADRATIC_VANISHES, sp.Integer(0), sp.Integer(0),
        agrees=flat_nearby, method="exact (SymPy): the Gaussian curvature of a graph surface",
        evidence=rows, columns=("(x, y)", "K_G"),
        verdict=f"K_G = {sp.sstr(gauss)} for the monkey saddle z = x^3 - 3 x y^2: zero at the "
        "origin (the metric's quadratic term vanishes there) and negative around it, so the "
        "metric is not flat in any neighbourhood. The statement holds for the surfaces of "
        "constant curvature the paper restricts to, where K_G = 0 at one point is K_G = 0 "
        "everywhere.", kind="statement")


@comparison("affine_maps_commute")
def _affine_maps_commute() -> Comparison:
    """Commutators of the self-shear F_theta with the isotropic strain, a rotation, a shear
    along the other axis and a uniaxial stretch, exactly."""
    t, c = sp.Symbol("t", real=True), sp.Symbol("c", positive=True)
    shear = sp.Matrix([[1, t], [0, 1]])
    others = {"F_eps = (1 + eps) I": (1 + sp.Symbol("epsilon", real=True)) * sp.eye(2),
              "rotation by pi/2": sp.Matrix([[0, -1], [1, 0]]),
              "shear along y": sp.Matrix([[1, 0], [c, 1]]),
              "stretch along x": sp.diag(1 + c, 1)}
    rows = []
    for name, other in others.items():
        comm = (shear * other - other * shear).applyfunc(sp.expand)
        rows.append({"F": name, "F_theta F - F F_theta": sp.sstr(comm.tolist())})
    commute = all(row["F_theta F - F F_theta"] == "[[0, 0], [0, 0]]" for row in rows)
    return Comparison(
        "The deformation gradients do not all commute", "appendix C",
        paper.STATEMENT_AFFINE_MAPS_COMMUTE, sp.Integer(0), sp.Integer(0), agrees=commute,
        method="exact (SymPy) commutators", evidence=rows, columns=("F", "F_theta F - F F_theta"),
        verdict="Only F_eps, a multiple of the identity, commutes with F_theta; a rotation, a "
        "shear along the other axis or a uniaxial stretch does not. F = F_theta F_eps is "
        "unambiguous because of F_eps's isotropy alone; it is also why the model is not "
        "rotation invariant (erratum 'Orientation invariance of the mean-field model').",
        kind="statement")


def _resolve(printed: str) -> tuple[str, int]:
    """('eq' or 'fig', the number) a reference of the prose resolves to in the compiled
    paper: a \\ref by its label, a typed number as it stands."""
    kind = "fig" if printed.lower().startswith(("fig", "figure")) else "eq"
    label = re.search(r"\\ref\{([^}]*)\}", printed)
    if label is None:
        return kind, int(re.search(r"\d+", printed).group(0))
    rows = FIGURES if kind == "fig" else [(row[3], row[4]) for row in ROWS]
    for entry in rows:
        name, value = (entry[1], entry[2]) if kind == "fig" else entry
        if name == label.group(1):
            return kind, value
    raise ValueError(f"\\ref{{{label.group(1)}}} names no label of the paper")


@comparison("cross_references")
def _cross_references() -> Comparison:
    """Every reference of the prose to an equation or a figure against what it cites, with
    the numbers TeX Live gives the source (derive/paper/equation_numbers.py)."""
    from .references import REFERENCES

    rows, wrong = [], []
    for line, printed, meant, cited_for in REFERENCES:
        kind, value = _resolve(printed)
        if meant.startswith("figure:"):
            target = figure_number(int(meant.split(":")[1]))
            shown = f"Fig. {target}"
        else:
            target = number(meant)
            shown = f"eq. ({target}), {meant}"
        got = f"Fig. {value}" if kind == "fig" else (
            f"eq. ({value}), {', '.join(names_of(value)) or 'unnamed'}")
        right = value == target
        if not right:
            wrong.append(f"line {line}, '{printed}' is {got}, cited for {cited_for} "
                         f"({shown})")
        rows.append({"source line": str(line), "as printed": printed, "points at": got,
                     "cited for": cited_for, "should be": shown,
                     "verdict": "right" if right else "wrong"})
    return Comparison(
        "References to equations and figures", "sections III, IV, V and appendix A",
        "the prose's references: Eq. N, Eq. \\ref{...}, Fig. N", sp.Integer(0), sp.Integer(0),
        agrees=not wrong, method="the source compiled by TeX Live (revtex4-2): each "
        "reference's number against the display or figure it is cited for",
        evidence=rows, columns=tuple(rows[0]),
        verdict=f"{len(rows) - len(wrong)} of {len(rows)} references are right; "
        f"{len(wrong)} point elsewhere: {'; '.join(wrong)}.",
        notes="A \\ref resolves to its label's number; a typed number is read as printed.",
        kind="statement")
