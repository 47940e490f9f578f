"""Every displayed equation of the paper, with what decides it (the errata's coverage table).

One row per display environment (align or equation) of the LaTeX source, in its order, named
by its label or by what it states: the comparisons that decide it (their keys; the table then
says "confirmed" or "erratum E<n>"), or why it is outside what a comparison can decide (a
definition the derivation starts from, or a textbook identity used on the way). A test counts
the displays of the source against these rows, so a display cannot be skipped.
"""

from __future__ import annotations

#: (line of the display in the source, what it states, comparison keys, or the reason none)
COVERAGE: tuple[tuple[int, str, tuple[str, ...], str], ...] = (
    (67, "isoperimetric inequality, s0*(n) (eq:isoperimetric)", ("isoperimetric_quotient",), ""),
    (91, "rescaled vertex-model energy (eq:EnergyVMrescaled)", ("energy_main_text",), ""),
    (113, "deformed energy E(eps, theta; s0, r)", ("energy_main_text",), ""),
    (118, "deformed hexagon perimeter p(eps, theta, ell)", ("hexagon_perimeter",), ""),
    (130, "E = min over theta", (), "definition: the derivation's minimised_energy"),
    (134, "stationarity (p - s0) dp/dtheta = 0 (eq:analyticalminimization)", (),
     "derived: minimising_tilt is the root of p = s0, checked against brute-force "
     "minimisation (tests/test_elasticity.py)"),
    (142, "bulk modulus K (eq:Bulkmodulusmeanfield)", ("a_cell",), ""),
    (157, "explicit bulk modulus formula", ("bulk_modulus_formula",), ""),
    (166, "Landau expansion of E in theta", ("landau_alpha", "landau_beta"), ""),
    (170, "Landau coefficients alpha, beta (eq:landauparameter)", ("landau_alpha", "landau_beta"),
     ""),
    (178, "critical strain eps* (eq:criticalstrain)", ("critical_strain",), ""),
    (185, "minimised Landau energy E0 - alpha^2/(4 beta)", ("landau_alpha", "landau_beta"),
     "follows from alpha and beta; not compared on its own"),
    (211, "critical shape index where alpha = 0 (eq:curvedcriticalshape)", ("critical_strain",),
     ""),
    (231, "area as the integral of sqrt(det g)", (),
     "definition: the area element derived as area_element"),
    (240, "det g to first order in the curvature", ("metric_determinant",), ""),
    (253, "ratio C = R_cell/|L_K|", (), "a definition no result uses"),
    (260, "area expansion with (R/3) int |x|^2", ("curved_area", "second_moment"), ""),
    (269, "area of the curved cell (eq:curvedarea)", ("curved_area",), ""),
    (278, "curvature-induced strain eps_R(n), both lines", ("induced_strain",), ""),
    (287, "shifted critical shape index s0crit(n, R)", ("induced_strain",),
     "follows from eps_R with ell = 1"),
    (300, "pentagon shift in R_cell^2/L^2", ("pentagon_shift",), ""),
    (306, "pentagon shift in N (eq:pentagonshift)",
     ("pentagon_shift", "sphere_shift_downward", "fig2d_agreement"), ""),
    (329, "line element ds^2 = g_ij dx^i dx^j", (), "definition"),
    (336, "geodesic equation", (), "textbook identity (normal coordinates' definition)"),
    (341, "differential constraint on Gamma (eq:diffconstraint)", (),
     "textbook identity of normal coordinates; its consequence, the metric's second "
     "derivatives, is compared"),
    (346, "Riemann tensor definition", ("riemann_definition",), ""),
    (350, "derivative of Gamma in terms of R", ("metric_second_derivative",),
     "checked through the metric's second derivatives, which follow from it"),
    (355, "second derivatives of the metric", ("metric_second_derivative",), ""),
    (359, "metric expansion in normal coordinates", ("metric_expansion",), ""),
    (365, "2D Riemann tensor from the scalar curvature", ("riemann_2d_and_ricci",), ""),
    (370, "2D Riemann and Ricci tensors to lowest order", ("riemann_2d_and_ricci",
                                                          "gauss_from_scalar"), ""),
    (377, "2D metric expansion", ("metric_expansion",), ""),
    (381, "det g (appendix)", ("metric_determinant",), ""),
    (389, "flat area of the polygon of circumradius R_cell", ("flat_area",), ""),
    (395, "second-moment integral (R/3) int |x|^2", ("second_moment",), ""),
    (403, "edge vectors nu_alpha", ("orientation_invariance",), ""),
    (408, "perimeter of the regular polygon", (), "definition: the derivation's perimeter"),
    (412, "perimeter of the deformed polygon", ("hexagon_perimeter",), ""),
    (416, "area of the polygon, n |a x b|", ("polygon_area",), ""),
    (422, "area of the deformed polygon", ("polygon_area",), ""),
    (433, "energy with kappa_A, kappa_P", ("energy_appendix",), ""),
    (437, "target area and perimeter A0, P0", ("energy_appendix",), ""),
    (442, "rescaled energy (appendix C)", ("energy_appendix",), ""),
    (448, "ground state dE/dell = 0", (),
     "definition: the derivation's ground_state_size, checked against brute force "
     "(tests/test_ground_state.py)"),
    (456, "isotropic strain F_eps", (), "definition"),
    (464, "det F_cell = 1", (), "definition (the cell's shape change keeps its area)"),
    (468, "shear F_theta", (), "definition"),
    (478, "F = F_theta F_eps", ("orientation_invariance",), ""),
)
