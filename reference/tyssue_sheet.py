"""The periodic tiling of simulation/periodic.py handed to tyssue, the independent vertex-model
simulator, and relaxed there with tyssue's own geometry, energy, gradient and solver.

Only the starting tiling is shared: its vertices (wrapped into the box) and, for each cell,
its corners counter-clockwise become tyssue's vertex table and its half-edge table (one
half-edge from each corner to the next, owned by the cell). tyssue then computes the edge
vectors with its own periodic boundaries (an axis-aligned box: the minimum image of each
edge, a cell that straddles the box's edge moved across whole), the areas from each cell's
centroid, the perimeters, and the energy

    E = sum_cells 1/2 (A - 1)^2 + r/2 (P - s0)^2

as its two effectors FaceAreaElasticity (area elasticity 1, preferred area 1) and
PerimeterElasticity (perimeter elasticity r, preferred perimeter s0), with the energy's
normalisation factor 1: the package's units. tyssue has no sheared box, so the check is at
isotropic strain (an axis-aligned box of any size).

tyssue 1.1.0's PlanarGeometry.update_all computes the edges' unit vectors before their new
lengths (from the lengths of the previous call), and its perimeter gradient uses those unit
vectors: the gradient is wrong wherever an edge's length changed since the last update, and
L-BFGS stalls on it. ``Geometry`` below runs tyssue's own update_all and then its own
update_ucoords again, with the current lengths; nothing else of tyssue is changed.
"""

from __future__ import annotations

import numpy as np


def available() -> bool:
    """Whether tyssue (with its planar geometry and effectors) imports."""
    try:
        import tyssue  # noqa: F401
        from tyssue.dynamics import effectors, model_factory  # noqa: F401
        from tyssue.solvers import QSSolver  # noqa: F401
    except ImportError:
        return False
    return True


def geometry():
    """tyssue's PlanarGeometry, its edges' unit vectors taken after their lengths."""
    from tyssue import PlanarGeometry

    class Geometry(PlanarGeometry):
        @classmethod
        def update_all(cls, the_sheet):
            PlanarGeometry.update_all(the_sheet)
            cls.update_ucoords(the_sheet)  # with this call's lengths, not the last one's

    return Geometry


def sheet(tiling, s0: float, r: float, box=None, vertices=None):
    """A tyssue Sheet of ``tiling`` (a simulation.periodic.PeriodicTiling) in the axis-aligned
    ``box`` (2 x 2 diagonal; default the tiling's), its vertices at ``vertices`` (default the
    tiling's, mapped affinely to the box), with the package's energy parameters."""
    import pandas as pd
    from tyssue import Sheet
    from tyssue.config.geometry import planar_spec

    box = np.asarray(tiling.box if box is None else box, dtype=float)
    if box[0, 1] != 0 or box[1, 0] != 0:
        raise ValueError(f"box = {box.tolist()}: tyssue's periodic box is axis-aligned")
    if vertices is None:
        vertices = tiling.vertices @ (box @ np.linalg.inv(tiling.box)).T
    side = np.diag(box)
    pos = np.mod(np.asarray(vertices, dtype=float).reshape(-1, 2), side)
    srce, trgt, face = [], [], []
    for c, ring in enumerate(tiling.corner_vertex):
        srce.extend(ring)
        trgt.extend(np.roll(ring, -1))
        face.extend([c] * len(ring))
    vert_df = pd.DataFrame({"x": pos[:, 0], "y": pos[:, 1], "is_active": 1})
    edge_df = pd.DataFrame({"srce": srce, "trgt": trgt, "face": face})
    face_df = pd.DataFrame({"x": 0.0, "y": 0.0, "is_alive": 1, "area": 1.0, "perimeter": 1.0,
                            "area_elasticity": 1.0, "prefered_area": 1.0,
                            "perimeter_elasticity": float(r),
                            "prefered_perimeter": float(s0)}, index=range(tiling.ncells))
    vert_df.index.name, edge_df.index.name, face_df.index.name = "vert", "edge", "face"
    specs = planar_spec()
    specs["settings"] = {"boundaries": {"x": [0.0, float(side[0])], "y": [0.0, float(side[1])]},
                         "nrj_norm_factor": 1.0}
    out = Sheet(tiling.name, {"vert": vert_df, "edge": edge_df, "face": face_df}, specs)
    out.specs["settings"]["nrj_norm_factor"] = 1.0
    return out


def model():
    """tyssue's model of the package's energy: area and perimeter elasticity of the faces."""
    from tyssue.dynamics import effectors, model_factory

    return model_factory([effectors.FaceAreaElasticity, effectors.PerimeterElasticity])


def energy_and_gradient(the_sheet, the_model):
    """tyssue's energy and vertex gradient (V x 2) of the sheet as it stands."""
    geometry().update_all(the_sheet)
    energy = float(the_model.compute_energy(the_sheet))
    grad = the_model.compute_gradient(the_sheet).to_numpy()
    return energy, grad


def relax(the_sheet, the_model, gtol: float = 1e-10, maxiter: int = 50000):
    """tyssue's quasistatic solver (L-BFGS over every vertex, no topology change) until the
    projected gradient's largest component is below ``gtol``; returns (energy, largest force
    component, vertex positions V x 2 in the box, the solver's result)."""
    from tyssue.solvers import QSSolver

    geom = geometry()
    geom.update_all(the_sheet)
    result = QSSolver().find_energy_min(
        the_sheet, geom, the_model,
        options={"gtol": gtol, "ftol": 0.0, "maxiter": maxiter, "maxfun": 2 * maxiter})
    energy, grad = energy_and_gradient(the_sheet, the_model)
    return energy, float(np.max(np.abs(grad))), the_sheet.vert_df[["x", "y"]].to_numpy(), result
