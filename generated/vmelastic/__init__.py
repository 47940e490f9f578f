"""vmelastic: the mean-field finite elasticity of the vertex model, as NumPy functions.

Every function here is generated from a SymPy derivation (see derive/ in the repository) and
checked against a 50-digit mpmath evaluation; none imports SymPy.

This file was written by `make derive` (python -m derive); do not edit it by hand.
Template: derive/emit/python/templates/init.py.jinja
Derived in: derive.energy, derive.geometry
SymPy 1.14.0
"""

from .energy import energy
from .energy import ground_state_deficit
from .energy import ground_state_size
from .geometry import area
from .geometry import isoperimetric_quotient
from .geometry import perimeter
from .geometry import polygon_area

__all__ = [
    "energy",
    "ground_state_deficit",
    "ground_state_size",
    "area",
    "isoperimetric_quotient",
    "perimeter",
    "polygon_area",
]

#: The SymPy version the functions were derived with.
DERIVED_WITH_SYMPY = "1.14.0"
