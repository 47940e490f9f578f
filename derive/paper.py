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

from .symbols import ALPHA, ell, ell0, eps, n, r, s0, theta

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
    "section II, the deformed perimeter p(epsilon, theta, ell) (eq. 3)",
    r"p(\epsilon,\theta,\ell)= \frac{\sqrt{2}\ell}{3^{3/4}}(1+\epsilon)\bigg(2\left(1+t\right)"
    r" +\sqrt{1+(t(\theta)-\sqrt{3})^{2}} +\sqrt{1+(t(\theta) +\sqrt{3})^{2}}\bigg)",
)

ISOPERIMETRIC_QUOTIENT = Printed(
    "isoperimetric_quotient",
    sp.sqrt(4 * n * sp.tan(sp.pi / n)),
    "section I, after eq. (1) (eq:isoperimetric)",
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
    "section II, the deformed energy E(epsilon, theta; s0, r) (eq. 4)",
    r"E(\epsilon,\theta; s_0, r) = \frac{1}{2} \left[\ell^2(1+ \epsilon)^2-1\right]^2"
    r" + \frac{r}{2}\left[p(\epsilon,t(\theta),\ell)-s_0\right]^2",
)

#: The placeholder p in ENERGY_MAIN_TEXT: the comparison substitutes a perimeter for it.
PERIMETER_PLACEHOLDER = _p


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
