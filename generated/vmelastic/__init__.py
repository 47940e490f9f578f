"""vmelastic: the mean-field finite elasticity of the vertex model, as NumPy functions.

Every function here is generated from a SymPy derivation (see derive/ in the repository) and
checked against a 50-digit mpmath evaluation; none imports SymPy.

This file was written by `make derive` (python -m derive); do not edit it by hand.
Template: derive/emit/python/templates/init.py.jinja
Derived in: derive.physics.bulk, derive.physics.curvature, derive.physics.energy,
  derive.physics.geometry, derive.physics.landau, derive.physics.minimisation,
  derive.physics.moduli, derive.physics.printed, derive.physics.sphere,
  derive.physics.tissue, derive.physics.transition
SymPy 1.14.0
"""

from .curvature import area_element
from .curvature import curvature_shape_factor
from .curvature import curved_area_ratio
from .curvature import curved_critical_shape_index
from .curvature import geodesic_area_ratio
from .curvature import geodesic_shape_index
from .curvature import induced_strain
from .curvature import metric_determinant
from .curvature import polygon_moment
from .curvature import sphere_critical_shape_index
from .curvature import sphere_critical_shift
from .curvature import sphere_geodesic_shape_index
from .elasticity import bulk_modulus
from .elasticity import bulk_modulus_asymmetry
from .elasticity import bulk_modulus_jump
from .elasticity import critical_shape_index
from .elasticity import critical_strain
from .elasticity import landau_alpha
from .elasticity import landau_beta
from .elasticity import landau_bulk_modulus
from .elasticity import landau_cubic_term
from .elasticity import landau_gamma
from .elasticity import landau_quintic_term
from .elasticity import landau_tilt
from .elasticity import minimised_energy
from .elasticity import minimising_tilt
from .energy import energy
from .energy import ground_state_deficit
from .energy import ground_state_size
from .geometry import area
from .geometry import edge_length
from .geometry import isoperimetric_quotient
from .geometry import perimeter
from .geometry import perimeter_d2_eps_theta
from .geometry import perimeter_d2_theta
from .geometry import perimeter_d_eps
from .geometry import perimeter_d_theta
from .geometry import perimeter_with_derivatives
from .geometry import polygon_area
from .moduli import diagonal_shear_modulus
from .moduli import isotropic_stress
from .moduli import nonaffine_bulk_modulus
from .moduli import nonaffine_poissons_ratio
from .moduli import nonaffine_shear_modulus
from .moduli import nonaffine_youngs_modulus
from .moduli import poissons_ratio
from .moduli import relaxed_bulk_modulus
from .moduli import relaxed_shear_modulus
from .moduli import shear_modulus
from .moduli import simple_shear_modulus
from .moduli import softest_shear_modulus
from .moduli import stiffest_shear_axis
from .moduli import stiffest_shear_modulus
from .moduli import tensor_bulk_modulus
from .moduli import transverse_simple_shear_modulus
from .moduli import youngs_modulus
from .printed import printed_pentagon_shape_index
from .sphere import arc_angle
from .sphere import arc_angle_with_gradient
from .sphere import triangle_solid_angle
from .sphere import triangle_solid_angle_with_gradient
from .tissue import flat_edge_area
from .tissue import flat_edge_area_with_gradient
from .tissue import flat_edge_length
from .tissue import flat_edge_length_with_gradient
from .tissue import flat_edge_length_with_hessian

__all__ = [
    "area_element",
    "curvature_shape_factor",
    "curved_area_ratio",
    "curved_critical_shape_index",
    "geodesic_area_ratio",
    "geodesic_shape_index",
    "induced_strain",
    "metric_determinant",
    "polygon_moment",
    "sphere_critical_shape_index",
    "sphere_critical_shift",
    "sphere_geodesic_shape_index",
    "bulk_modulus",
    "bulk_modulus_asymmetry",
    "bulk_modulus_jump",
    "critical_shape_index",
    "critical_strain",
    "landau_alpha",
    "landau_beta",
    "landau_bulk_modulus",
    "landau_cubic_term",
    "landau_gamma",
    "landau_quintic_term",
    "landau_tilt",
    "minimised_energy",
    "minimising_tilt",
    "energy",
    "ground_state_deficit",
    "ground_state_size",
    "area",
    "edge_length",
    "isoperimetric_quotient",
    "perimeter",
    "perimeter_d2_eps_theta",
    "perimeter_d2_theta",
    "perimeter_d_eps",
    "perimeter_d_theta",
    "perimeter_with_derivatives",
    "polygon_area",
    "diagonal_shear_modulus",
    "isotropic_stress",
    "nonaffine_bulk_modulus",
    "nonaffine_poissons_ratio",
    "nonaffine_shear_modulus",
    "nonaffine_youngs_modulus",
    "poissons_ratio",
    "relaxed_bulk_modulus",
    "relaxed_shear_modulus",
    "shear_modulus",
    "simple_shear_modulus",
    "softest_shear_modulus",
    "stiffest_shear_axis",
    "stiffest_shear_modulus",
    "tensor_bulk_modulus",
    "transverse_simple_shear_modulus",
    "youngs_modulus",
    "printed_pentagon_shape_index",
    "arc_angle",
    "arc_angle_with_gradient",
    "triangle_solid_angle",
    "triangle_solid_angle_with_gradient",
    "flat_edge_area",
    "flat_edge_area_with_gradient",
    "flat_edge_length",
    "flat_edge_length_with_gradient",
    "flat_edge_length_with_hessian",
]

#: The package version (pyproject.toml) the functions were derived for.
__version__ = "0.1.0"

#: The SymPy version the functions were derived with.
DERIVED_WITH_SYMPY = "1.14.0"
