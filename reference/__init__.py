"""Independent references at high precision, sharing no code with the derivation.

``polygon``: the regular polygon built vertex by vertex in mpmath, deformed and measured, and
the geodesic polygon by spherical trigonometry. ``derive`` checks itself against these (the
errata's evidence) and so do the tests; nothing here imports ``derive``.
"""
