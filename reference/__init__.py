"""Independent references at high precision, sharing no code with the derivation.

``polygon``: the regular polygon built vertex by vertex in mpmath, deformed and measured, and
the geodesic polygon by spherical trigonometry, and the moduli a mechanical test measures
about the cell's state (``stress_moduli``). ``tiling``: periodic tilings relaxed over every
vertex, sheared exactly (``simple_shear_response``). ``shear_survey``: both at a set of
states, as tables. ``derive`` checks itself against these (the errata's evidence) and so do
the tests; nothing here imports ``derive``.
"""
