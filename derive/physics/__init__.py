"""Physics: one module per topic of the paper, each quantity one declaration.

Every module here derives from first definitions and declares its quantities with
:func:`derive.core.registry.quantity`; none knows which scene is being derived or how its
quantities are emitted.
"""

from ..core.registry import topic

#: What the derived quantities are, for the emitted package and manuscripts.
TITLE = "the mean-field finite elasticity of the vertex model"

#: The modules that declare quantities, in the order the registry imports them.
MODULES = ("geometry", "energy", "transition", "landau", "minimisation", "bulk", "moduli",
           "curvature", "sphere", "tissue", "printed")

topic("geometry", "Geometry of the deformed polygon", rank=1)
topic("energy", "Energy and ground state", rank=2)
topic("elasticity", "Nonlinear elasticity and the rigidity transition", rank=3)
topic("moduli", "The incremental elastic tensor: shear and Young's moduli, Poisson's ratio",
      rank=4)
topic("curvature", "Curvature", rank=5)
topic("sphere", "Geodesic cells on the sphere (the vertex-model simulation's kernels)", rank=6)
topic("tissue", "Straight edges of flat cells (the periodic vertex model's kernels)", rank=7)
topic("printed", "Expressions as printed in the paper", rank=8)
