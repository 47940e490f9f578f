"""The paper's symbols: one table of name, SymPy symbol, domain, notation.

Each domain is used twice: as SymPy assumptions on the symbol (so that, for example,
``sqrt(ell**2)`` simplifies to ``ell``), and by the emitters for the domain checks of the
generated functions. The LaTeX notation and the macro that carries it into ``tex/macros.tex``
are stated here once (a derived quantity states its own in its declaration).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp


@dataclass(frozen=True)
class Domain:
    """A real interval, optionally restricted to integers.

    Bounds are exact SymPy numbers (or ``None`` for unbounded), or expressions in an integer
    argument (the generated function evaluates them once that argument is checked);
    ``lower_open``/``upper_open`` say whether the bound itself is excluded.
    """

    lower: sp.Expr | None = None
    upper: sp.Expr | None = None
    lower_open: bool = False
    upper_open: bool = False
    integer: bool = False

    def assumptions(self) -> dict[str, bool]:
        """SymPy assumptions implied by the domain (the strongest ones SymPy can state)."""
        out: dict[str, bool] = {"real": True}
        if self.integer:
            out["integer"] = True
        if self.lower is not None and not sp.sympify(self.lower).free_symbols:
            lo = sp.sympify(self.lower)
            if lo > 0 or (lo == 0 and self.lower_open):
                out["positive"] = True
            elif lo == 0:
                out["nonnegative"] = True
        return out

    def at_least(self, value) -> bool:
        """Whether every value of the domain is >= ``value`` (False for a bound in n)."""
        if self.lower is None or sp.sympify(self.lower).free_symbols:
            return False
        return bool(sp.sympify(self.lower) >= value)

    def describe(self) -> str:
        """The interval in plain text, as the error messages print it."""
        if self.integer and self.lower is not None:
            lo = int(self.lower) + (1 if self.lower_open else 0)
            if self.upper is None:
                return f"integers >= {lo}"
            return f"integers from {lo} to {int(self.upper) - (1 if self.upper_open else 0)}"
        lo = "-inf" if self.lower is None else _plain(self.lower)
        hi = "inf" if self.upper is None else _plain(self.upper)
        left = "(" if (self.lower is None or self.lower_open) else "["
        right = ")" if (self.upper is None or self.upper_open) else "]"
        return f"{left}{lo}, {hi}{right}"

    def latex(self, var: str) -> str:
        """The domain as a LaTeX condition on ``var``."""
        if self.integer and self.lower is not None:
            return rf"{var} \in \mathbb{{Z}},\ {var} \geq {sp.latex(self.lower)}"
        lt, le = "<", r"\leq"
        parts = []
        if self.lower is not None:
            parts.append(f"{sp.latex(self.lower)} {lt if self.lower_open else le} ")
        parts.append(var)
        if self.upper is not None:
            parts.append(f" {lt if self.upper_open else le} {sp.latex(self.upper)}")
        return "".join(parts) if len(parts) > 1 else rf"{var} \in \mathbb{{R}}"


def _plain(value: sp.Expr) -> str:
    value = sp.sympify(value)
    if value.free_symbols:  # a bound that depends on an integer argument (n)
        return sp.sstr(value)
    return str(int(value)) if value.is_Integer else f"{str(value)} = {float(value):.17g}"


@dataclass(frozen=True)
class Notation:
    """A symbol of the paper: its Python name, SymPy symbol, domain and LaTeX notation."""

    name: str
    symbol: sp.Symbol
    domain: Domain
    latex: str
    macro: str
    description: str
    #: a parameter that selects a closed form (n, phi): equations show it as a condition, not
    #: as an argument on the left-hand side
    parameter: bool = False


def _notation(name: str, domain: Domain, latex: str, macro: str, description: str,
              parameter: bool = False) -> Notation:
    return Notation(name, sp.Symbol(name, **domain.assumptions()), domain, latex, macro,
                    description, parameter)


REALS = Domain()

EPS = _notation("eps", Domain(lower=sp.Integer(-1), lower_open=True), r"\epsilon", "vmstrain",
                "imposed isotropic strain (dilation > 0, compression < 0)")
THETA = _notation("theta", Domain(lower=-sp.pi / 2, upper=sp.pi / 2, lower_open=True,
                                  upper_open=True), r"\theta", "vmtilt",
                  "self-shear (tilt) angle of the cell, t = tan(theta)")
ELL = _notation("ell", Domain(lower=sp.Integer(0), lower_open=True), r"\ell", "vmsize",
                "rescaled cell size: the undeformed cell has area ell**2 (units of A0)")
ELL0 = _notation("ell0", Domain(lower=sp.Integer(0), lower_open=True), r"\ell_0", "vmedge",
                 "edge length of the regular polygon")
S0 = _notation("s0", Domain(lower=sp.Integer(0), lower_open=True), r"s_0", "vmshape",
               "target shape index P0/sqrt(A0)")
R = _notation("r", Domain(lower=sp.Integer(0)), r"r", "vmrigidity",
              "rigidity ratio kappa_P/(kappa_A A0)")
#: the largest n a function accepts: a general-n function sums over the n edges (about 3 s
#: at this n), and beyond it the regular polygon differs from the disc by less than 1e-11
#: (s0*(n) - 2 sqrt(pi) ~ 2 pi^(5/2)/(3 n^2))
MAX_SIDES = 1_000_000
N = _notation("n", Domain(lower=sp.Integer(3), upper=sp.Integer(MAX_SIDES), integer=True),
              r"n", "vmsides", "number of sides of the regular polygon", parameter=True)
PHI = _notation("phi", REALS, r"\varphi", "vmorient",
                "orientation of the polygon: edge alpha points along 2 pi alpha/n + phi",
                parameter=True)

# Internal symbols of the derivations (not arguments of generated functions).
T = sp.Symbol("t", real=True)  # tan(theta)
STRETCH = sp.Symbol("lambda", positive=True)  # 1 + eps
ALPHA = sp.Symbol("alpha", integer=True, nonnegative=True)  # edge index
U = sp.Symbol("u", real=True)  # deficit 1 - ell of the ground state

EPS_ABS = _notation("eps_abs", Domain(lower=sp.Integer(0), upper=sp.Integer(1), lower_open=True,
                                      upper_open=True), r"|\epsilon|", "vmstrainmag",
                    "magnitude |eps| of the imposed strain: dilation +eps_abs against "
                    "compression -eps_abs")

X = _notation("x", REALS, "x", "vmx", "first normal coordinate")
Y = _notation("y", REALS, "y", "vmy", "second normal coordinate")
GAUSS = _notation("curvature", REALS, "K_G", "vmgauss", "Gaussian curvature K_G (1/length^2)")
KAPPA = _notation("kappa", Domain(upper=sp.pi**2 / 4, upper_open=True), r"\kappa", "vmkappa",
                  "dimensionless curvature K_G R_cell^2 (R_cell the circumradius); > 0 sphere, "
                  "< 0 hyperbolic plane; below (pi/2)^2, where a regular geodesic polygon fits")
KAPPA_AREA = _notation("curvature_area", Domain(lower=-(N.symbol - 2) * sp.pi, upper=2 * sp.pi,
                                                lower_open=True, upper_open=True),
                       r"K_G A", "vmkarea",
                       "Gaussian curvature times the cell area; a regular geodesic polygon of "
                       "that area exists for -(n-2) pi < K_G A < 2 pi")
RADIUS = _notation("radius", Domain(lower=sp.Integer(0), lower_open=True), r"R_{\mathrm{cell}}",
                   "vmradius", "circumradius of the cell")
CELLS = _notation("cells", Domain(lower=sp.Integer(3)), "N", "vmcells",
                  "number of cells of unit mean area on the sphere of radius sqrt(N/(4 pi))")
ORDER = _notation("order", Domain(lower=sp.Integer(1), integer=True), "m", "vmorder",
                  "order of the series in the curvature (number of correction terms)")
MOMENT = _notation("m", Domain(lower=sp.Integer(0), integer=True), "m", "vmmoment",
                   "order of the polygon moment: the integral of |x|^(2m)")

#: Cartesian coordinates of the vertices a, b, c of an arc or a triangle on a sphere centred
#: at the origin (any non-zero vectors: only their directions matter)
VERTEX = tuple(_notation(f"{v}{k}", REALS, f"{v}_{k}", f"vm{v}{k}",
                         f"{k} coordinate of vertex {v} (only its direction from the centre "
                         "counts)") for v in "abc" for k in "xyz")

#: Cartesian coordinates of the two ends a, b of a straight edge of a flat cell (the periodic
#: vertex model's kernels)
FLAT_VERTEX = tuple(_notation(f"{k}{v}", REALS, f"{k}_{v}", f"vmflat{k}{v}",
                              f"{k} coordinate of end {v} of a flat edge")
                    for v in "ab" for k in "xy")

#: every argument, in the one order the public functions take them (a test checks each
#: declaration against it): the strain and the tilt, the material (s0, r), the sizes, the
#: coordinates and the curvature, then the parameters that select a closed form (n, phi) and
#: the orders of series and moments
ARGUMENTS: dict[str, Notation] = {x.name: x for x in (EPS, EPS_ABS, THETA, S0, R, ELL, ELL0,
                                                      X, Y, GAUSS, KAPPA, KAPPA_AREA, RADIUS,
                                                      CELLS, *VERTEX, *FLAT_VERTEX, N, PHI,
                                                      ORDER, MOMENT)}

eps, theta, ell, ell0, s0, r, n, phi, eps_abs = (
    x.symbol for x in (EPS, THETA, ELL, ELL0, S0, R, N, PHI, EPS_ABS))
x, y, curvature, kappa, curvature_area, radius, cells = (
    v.symbol for v in (X, Y, GAUSS, KAPPA, KAPPA_AREA, RADIUS, CELLS))


#: LaTeX of the symbols displays use that are neither arguments nor quantities: the larger
#: root ell_+ and the threshold sstar of the derivations, and the printed side's own
#: (derive/paper/printed.py; SymPy would print mathcal_R as \mathcal{math}_R)
SYMBOL_NOTATION = {"ell_+": r"\ell_{+}", "sstar": r"s_0^{*}", "mathcal_R": r"\mathcal{R}",
                   "R_cell": r"R_{\text{cell}}"}
