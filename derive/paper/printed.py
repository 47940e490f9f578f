"""The paper's expressions, transcribed exactly as printed, for comparison only.

Source: shared/paper/finite-elasticity-vertex-model.tex (Hernandez, Staddon, Moshe, Marchetti,
"Finite Elasticity of the Vertex Model and its Role in Rigidity of Curved Cellular Tissues").
Nothing here feeds generated/ or tex/: these are the claims the derivations are checked
against. Where the print is wrong it stays wrong here; the correction lives in ERRATA.md.
Each entry records where it stands in the paper and the LaTeX as printed.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..core.symbols import ALPHA, ell, ell0, eps, n, r, s0, theta
from .citations import eq

t = sp.tan(theta)


@dataclass(frozen=True)
class Printed:
    name: str
    expr: sp.Expr
    where: str
    latex: str  # as printed in the source


HEXAGON_PERIMETER = Printed(
    "hexagon_perimeter",
    sp.sqrt(2) * ell / 3 ** sp.Rational(3, 4) * (1 + eps)
    * (2 * (1 + t) + sp.sqrt(1 + (t - sp.sqrt(3)) ** 2) + sp.sqrt(1 + (t + sp.sqrt(3)) ** 2)),
    f"section II, the deformed perimeter p(epsilon, theta, ell) ({eq('perimeter')})",
    r"p(\epsilon,\theta,\ell)= \frac{\sqrt{2}\ell}{3^{3/4}}(1+\epsilon)\bigg(2\left(1+t\right)"
    r" +\sqrt{1+(t(\theta)-\sqrt{3})^{2}} +\sqrt{1+(t(\theta) +\sqrt{3})^{2}}\bigg)",
)

ISOPERIMETRIC_QUOTIENT = Printed(
    "isoperimetric_quotient",
    sp.sqrt(4 * n * sp.tan(sp.pi / n)),
    f"section I, after {eq('isoperimetric')} (eq:isoperimetric)",
    r"s_0^*=\sqrt{4n\tan\left(\frac{\pi}{n}\right)}",
)

POLYGON_AREA = Printed(
    "polygon_area",
    n / 4 * ell0**2 * sp.cot(sp.pi / n),
    "appendix C, area of the regular polygon (with det F = 1)",
    r"A = \det(\mathbf{F}) \frac{n}{4}\ell_0^2 \cot\left(\frac{\pi}{n}\right)",
)

_p = sp.Function("p")
ENERGY_MAIN_TEXT = Printed(
    "energy",
    sp.Rational(1, 2) * (ell**2 * (1 + eps) ** 2 - 1) ** 2
    + r / 2 * (_p(eps, theta, ell) - s0) ** 2,
    f"section II, the deformed energy E(epsilon, theta; s0, r) ({eq('energy')})",
    r"E(\epsilon,\theta; s_0, r) = \frac{1}{2} \left[\ell^2(1+ \epsilon)^2-1\right]^2"
    r" + \frac{r}{2}\left[p(\epsilon,t(\theta),\ell)-s_0\right]^2",
)

#: The placeholder p in ENERGY_MAIN_TEXT: the comparison substitutes a perimeter for it.
PERIMETER_PLACEHOLDER = _p

STATIONARITY = Printed(
    "stationarity",
    (_p(eps, theta, ell) - s0) * sp.Derivative(_p(eps, theta, ell), theta),
    f"section II, the stationarity condition dE/dtheta = 0 ({eq('stationarity')}, "
    "eq:analyticalminimization)",
    r"\frac{\partial E}{\partial \theta}\bigg|_{s,r,\epsilon} = \left(p-s_0\right)"
    r"\frac{\partial p}{\partial \theta}\bigg|_{s_0,r,\epsilon}=0",
)


def _appendix_edges() -> sp.Expr:
    """sum_alpha sqrt((F nu_alpha).(F nu_alpha)) with nu_alpha = ell0 (cos 2 pi alpha/n, ...)."""
    F = sp.Matrix([[1, t], [0, 1]]) * ((1 + eps) * sp.eye(2))
    nu = ell0 * sp.Matrix([sp.cos(2 * sp.pi * ALPHA / n), sp.sin(2 * sp.pi * ALPHA / n)])
    image = F * nu
    return sp.Sum(sp.sqrt(image.dot(image)), (ALPHA, 1, n))


ENERGY_APPENDIX_C = Printed(
    "energy_appendix",
    sp.Rational(1, 2) * (ell**2 * (1 + eps) ** 2 - 1) ** 2
    + r / 2 * (ell * _appendix_edges() - s0) ** 2,
    "appendix C, the energy after rescaling by kappa_A A0^2 (ell = ell0/sqrt(A0))",
    r"E = \frac12 \left(\ell^2\det (\mathbf{F})-1\right)^2+\frac{r}{2}\left(\ell\sum_{\alpha}^n"
    r" \sqrt{(\mathbf{F}\vec{\nu}_{\alpha})\cdot (\mathbf{F}\vec{\nu}_{\alpha}})-s_0\right)^2",
)

ROTATION_INVARIANCE = (
    "appendix C: 'Note that our mean field model is invariant under rotations since area and "
    "perimeter are rotationally invariant objects.'"
)

ALL = (HEXAGON_PERIMETER, ISOPERIMETRIC_QUOTIENT, POLYGON_AREA, ENERGY_MAIN_TEXT,
       ENERGY_APPENDIX_C)

_lam = 1 + eps
_sstar6 = sp.sqrt(4 * 6 * sp.tan(sp.pi / 6))  # s0*(6) as printed below eq:isoperimetric

LANDAU_ALPHA = Printed(
    "landau_alpha",
    3 ** sp.Rational(5, 4) / (2 * sp.sqrt(2)) * r * ell * _lam * (_sstar6 * ell * _lam - s0),
    f"section IV, {eq('landau_alpha')} (eq:landauparameter), hexagon",
    r"\alpha =\frac{3^\frac{5}{4}}{2\sqrt{2}}r\ell(1+\epsilon) \bigg(s_0^*(6)\ell(1+\epsilon)"
    r"-s_0\bigg)",
)

LANDAU_BETA = Printed(
    "landau_beta",
    sp.Rational(3, 128) * 3 ** sp.Rational(1, 4) * r * ell * _lam
    * (13 * sp.sqrt(2) * s0 - 28 * 3 ** sp.Rational(1, 4) * _lam * ell),
    f"section IV, the quartic coefficient beta, {eq('landau_beta')}, hexagon",
    r"\beta = \frac{3}{128}3^{\frac{1}{4}} r \ell (1+\epsilon)\bigg(13\sqrt{2}s_0-28\times "
    r"3^{\frac{1}{4}}(1+\epsilon)\ell\bigg)",
)

CRITICAL_STRAIN = Printed(
    "critical_strain",
    s0 / (ell * _sstar6) - 1,
    f"section IV, {eq('critical_strain')} (eq:criticalstrain), hexagon",
    r"\epsilon_{*}=\frac{1}{\ell}\frac{s_0}{s_0^{*}(6)}-1",
)

A_CELL = Printed(
    "a_cell",
    3 * sp.sqrt(3) / 2 * ell**2,
    f"section III, below {eq('bulk_modulus')}: the rescaled cell area in the bulk modulus",
    r"a_{\text{cell}} = \frac{3\sqrt{3}}{2} \ell^2",
)

_a, _pp = sp.Function("a")(eps), sp.Function("p")(eps)
BULK_MODULUS_EXPLICIT = Printed(
    "bulk_modulus_explicit",
    (_a**2 + r * (_pp - s0) * sp.diff(_pp, eps, 2) + r * sp.diff(_pp, eps) ** 2)
    / (2 * sp.Symbol("a_cell")),
    f"section III, {eq('bulk_modulus_explicit')}, 'writing out Eq.8 explicitly'",
    r"K =\frac{1}{2 a_{\text{cell}}} \left(a^2 + r\big(p(\theta_{min}) - s_0\big)\frac{\partial^2"
    r" p(\theta_{min})}{\partial \epsilon^2} + r\left(\frac{\partial p(\theta_{min})}"
    r"{\partial \epsilon}\right)^2\right)",
)

STATEMENT_R_SHIFT = (
    "section III: 'Larger choices of r will shift the critical strain up, reflecting how a "
    "higher perimeter tension may support higher compression before giving way to "
    "spontaneous self-shear.'"
)
STATEMENT_FIG2B = (
    "Fig. 2 caption: 'In the compatible regime, plot B shows the mean field bulk modulus "
    "hardening at a critical compression.'"
)
STATEMENT_R_INSENSITIVE = (
    "section III: 'Unlike the incompatible state, the critical dilation is insensitive to r.'"
)

# --- section V and appendices A, B: curvature ------------------------------------------------
_R = sp.Symbol("mathcal_R", real=True)  # the paper's scalar curvature, R = 2 K_G
_Rc = sp.Symbol("R_cell", positive=True)
_N = sp.Symbol("N", positive=True)
_fn = sp.cos(sp.pi / n) ** 2 * (sp.Rational(2, 3) + sp.sec(sp.pi / n) ** 2 / 3)

RIEMANN_DEFINITION = (
    "appendix A: R^i_{jkl} = d_k Gamma^i_{jl} - d_l Gamma^i_{jk} + Gamma^i_{pk} Gamma^p_{kl} "
    "+ Gamma^i_{pl} Gamma^p_{kj}"
)
METRIC_EXPANSION = (
    "appendix A: g_ij = delta_ij - (1/3) R_{ijkl} x^k x^l + O(|x|^2)"
)
RIEMANN_2D = (
    "appendix A: R_{iklj} = R (g_ik g_lj - g_ij g_kl), R = 2 K_G the Ricci scalar; "
    "R_ij = g^{kl} R_{iklj} = R g_ij"
)
METRIC_DETERMINANT = Printed(
    "metric_determinant",
    1 - _R / 3 * sp.Symbol("r2", positive=True),
    f"appendix A and section V ({eq('metric_determinant', 'metric_determinant_appendix')}): "
    "det(g) = 1 - R|x|^2/3 + O(|x|^3)",
    r"\det (g) = 1-\frac{1}{3} \mathcal{R}|x|^2  +\mathcal{O}(|x|^3)",
)
GAUSS_FROM_SCALAR = (f"section V, after det g ({eq('metric_determinant')}): 'the scalar curvature "
                     "which is twice the Gaussian curvature K_G = 2 R'")
AREA_EXPANSION = Printed(
    "area_expansion",
    1 - _R / 3 * sp.Symbol("M1_over_A", positive=True),
    "section V, 'Computing area': A = int_D d^2x - (R/3) int_D |x|^2 d^2x",
    r"A = \int_{D} d^2 x -  \frac{\mathcal{R}}{3}\int_{D} |x|^2 d^2x+ \text{h.o.t.}",
)
CURVED_AREA = Printed(
    "curved_area",
    1 - _R / 6 * _Rc**2 * _fn,
    f"section V, {eq('curved_area')} (eq:curvedarea), as A/A_flat",
    r"A = \Bar{A}\left(1- \frac{\mathcal{R}}{6}R_{\text{cell}}^2 f(n) +\mathcal{O}"
    r"(R_{\text{cell}}^4) \right)",
)
SHAPE_FACTOR = Printed(
    "curvature_shape_factor", _fn,
    f"section V, f(n) below {eq('curved_area')}",
    r"f(n)\equiv \cos^2\left(\frac{\pi}{n}\right)\left(\frac{2}{3}+\frac{1}{3}\sec^2\left("
    r"\frac{\pi}{n}\right)\right)",
)
FLAT_AREA = Printed(
    "flat_area", n * _Rc**2 * sp.cos(sp.pi / n) ** 2 * sp.tan(sp.pi / n),
    "appendix B (and section V), the flat polygon of circumradius R_cell",
    r"\int_{ D} d^2x = nR_{\text{cell}}^2 \cos\left(\frac{\pi}{n}\right)^2 \tan\left(\frac{\pi}{n}"
    r"\right)",
)
SECOND_MOMENT = Printed(
    "second_moment",
    _R / 6 * _Rc**4 * sp.cos(sp.pi / n) ** 4 * n * (sp.Rational(2, 3)
                                                   + sp.sec(sp.pi / n) ** 2 / 3)
    * sp.tan(sp.pi / n),
    "appendix B, (R/3) int_D |x|^2 d^2x",
    r"\frac{\mathcal{R}}{6}R_{\text{cell}}^4 \cos^4\left(\frac{\pi}{n}\right) n \left(\frac{2}{3}"
    r" +\frac{1}{3}\sec^2\left(\frac{\pi}{n}\right)\right)\tan \left(\frac{\pi}{n}\right)",
)
BDP_CLAIM = ("section V: 'in the limit n -> infinity the first correction yields "
             "(R/6) R_cell^2 pi which reproduces the classical result of Bertrand-Diguet-Puiseux'")
INDUCED_STRAIN_LINES = (
    -1 + sp.sqrt(1 - _R / 6 * _Rc**2 * _fn),
    -1 + sp.sqrt(1 - _fn * _R / 12 * _Rc**2),
)
INDUCED_STRAIN = Printed(
    "induced_strain", INDUCED_STRAIN_LINES[0],
    f"section V, {eq('induced_strain')}, both lines",
    r"\epsilon_{\mathcal{R}}(n)=-1+ \sqrt{1-\frac{\mathcal{R}}{6}R_{\text{cell}}^2 f(n)}"
    r"=-1+\sqrt{ 1-\cos^2\left(\frac{\pi}{n}\right)\left(\frac{2}{3}+\frac{1}{3}\sec^2\left("
    r"\frac{\pi}{n}\right)\right)\frac{\mathcal{R}}{12} R^2_{\text{cell}}}",
)
PENTAGON_SHIFT = Printed(
    "printed_pentagon_shape_index",
    sp.Float("3.812") * (1 - (7 + sp.sqrt(5)) / 36 * 4 * sp.pi / sp.Float("2.377") / _N)
    ** sp.Rational(1, 2),
    f"section V, {eq('pentagon_shift')} (eq:pentagonshift)",
    r"s_0^{\text{critical}}(n=5,K_G) \approx 3.812 \left(1-\frac{(7+\sqrt{5})}{36}"
    r"\frac{4\pi}{2.377 }\frac{1}{N}\right)^{1/2}",
)
PENTAGON_SYMBOL = _N
SCALAR_CURVATURE = _R
CELL_RADIUS = _Rc
STATEMENT_SPHERE_DOWNWARD = (
    "section I: 'a VM constrained on a sphere has a downward shifted s_0^* dependent on "
    "curvature magnitude and relative cell size'; section V, "
    f"{eq('pentagon_shift')}: the predicted "
    "critical shape index of pentagons, 3.812 (1 - (7 + sqrt 5)/36 4 pi/(2.377 N))^(1/2), "
    "below s_0^*(5) by an amount that falls as 1/N."
)
STATEMENT_FIG2D = (
    "section V: 'Comparison to simulation data is shown in Fig. 2 Plot D.'; section VI: 'We "
    "compare our result to simulation done by [Sussman 2020] and find good agreement.'"
)
STATEMENT_COMPRESSION_SOFTENS = (
    "abstract: 'Under finite compression, an initially solid VM can totally relax perimeter "
    "tension, and thereby have reduced bulk and shear modulus.'"
)
STATEMENT_DILATION_STIFFENS = (
    "abstract: 'Conversely, an initially floppy VM under dilation can rigidify and have a "
    "higher bulk and shear modulus.'"
)
STATEMENT_NONAFFINE_SOFTER = (
    "section II: 'these non-affine responses yield softer shear and Young's moduli in the "
    "incompatible regime'"
)

# Statements of the text decided in derive/paper/claims.py (as printed)
STATEMENT_GAPPED_GROUND_STATE = (
    "section II: 'If we set epsilon=0 and minimize with respect to theta we recover the "
    "previous ground states results ... where the ground state energy is gapped for s_0<s_0^* "
    "and vanishes for s_0 >= s_0^*'"
)
STATEMENT_UNIT_SIZE = (
    "section V, after the shifted critical shape index: 'Where we've set ell approx 1, which "
    "restricts our prediction near the planar critical point or large rigidity ratio r>>1.'"
)
STATEMENT_METRIC_COMPATIBILITY = (
    "appendix A: 'Symmetry of the metric implies the covariant derivative of the metric "
    "vanishes, i.e. nabla g = 0'"
)
STATEMENT_FLAT_IF_QUADRATIC_VANISHES = (
    "appendix A, after det(g): 'Higher order terms contain gradients and higher order "
    "invariants of R_ijkl, and therefore are completely determined by K. Thus it follows that "
    "if the quadratic contribution vanishes, then the metric is totally flat in the "
    "neighborhood.'"
)
STATEMENT_AFFINE_MAPS_COMMUTE = (
    "appendix C: 'Additionally, if we include other affine transformation, all their "
    "respectively matrices F will commute with one another.'"
)
