"""The paper's references to its own equations and figures, each with what it is cited for
(the evidence of the errata's 'References to equations and figures'; tests/paper/test_census.py
finds every reference of the prose here)."""

from __future__ import annotations

#: Every reference of the prose to an equation or a figure: (line, as printed, the display
#: name (derive.paper.citations) or figure line it should point at, what it is cited for).
REFERENCES: tuple[tuple[int, str, str, str], ...] = (
    (101, "Fig~\\ref{fig:shearedhexagon}", "figure:104", "the sheared cell"),
    (146, "Eq. \\ref{eq:Bulkmodulusmeanfield}", "bulk_modulus", "the bulk modulus"),
    (148, "Eq. \\ref{eq:analyticalminimization}", "stationarity", "theta_min(eps)"),
    (150, "Fig. 2", "figure:196", "plot A, the incompatible regime"),
    (152, "Fig. 2", "figure:196", "plot B, the compatible regime"),
    (154, "Fig. 2", "figure:196", "plot C, Delta K"),
    (156, "Eq.8", "bulk_modulus", "the definition of K, written out"),
    (205, "Fig. 3", "figure:196", "the solid's linear response (plot A)"),
    (216, "Eq. \\ref{eq:landauparameter}", "landau_alpha", "alpha"),
    (223, "Eq.\\ref{eq:curvedcriticalshape}", "critical_shape_index", "s0crit"),
    (245, "Eq. 18", "metric_determinant", "det g"),
    (266, "figure 3", "figure:426", "the polygon decomposed"),
    (277, "Eq.\\ref{eq:curvedarea}", "curved_area", "the curved area"),
    (277, "Eq. 3", "energy", "the area ell^2 (1 + eps)^2 of the strained cell"),
    (314, "Fig. 2", "figure:196", "plot D"),
    (316, "Eq. \\ref{eq:pentagonshift}", "pentagon_shift", "the pentagon shift"),
    (340, "Eq. 29", "geodesic_equation", "the geodesic equation"),
    (362, "Eqs.\\ref{eq:diffconstraint}", "differential_constraint", "the constraint"),
    (386, "figure 3", "figure:426", "the polygon decomposed"),
    (419, "Fig.3", "figure:426", "the vectors a and b"),
)
