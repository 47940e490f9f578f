"""Periodic vertex-model tilings (hexagonal, square, triangular), relaxed over all vertex
positions.

Independent of derive/ and of the generated code: cells are the regular polygons of a tiling
in a periodic box (a rectangle, or any parallelogram: a sheared one); the energy is
sum_cells 1/2 (A - 1)^2 + r/2 (P - s0)^2 (units of A0 = 1); every vertex is free. scipy's
L-BFGS minimises it with the analytic gradient. ``tensors`` gives its incremental elastic
tensor about the regular state, affine and with the vertices relaxed (non-affine).
"""

from __future__ import annotations

import mpmath
import numpy as np
from scipy.optimize import minimize

from .polygon import voigt_moduli

EDGE_UNIT = np.sqrt(2 / (3 * np.sqrt(3)))  # edge of the regular hexagon of unit area


class Tiling:
    """The energy, its gradient and relaxations of any periodic tiling: subclasses set box0
    (the box's sides), x0 (the vertices), cells (vertex indices, counter-clockwise), offsets
    (each cell vertex's box period) and ncells."""

    def _from_points(self, cells_points: list[np.ndarray], unit: float) -> None:
        """Cells given by their unwrapped corner positions (counter-clockwise): vertices
        are identified modulo the box."""
        verts: dict[tuple, int] = {}
        positions, cells, offsets = [], [], []
        period = np.round(self.box0 / unit, 6)
        for corners in cells_points:
            ids, offs = [], []
            for p in corners:
                shift = np.floor(p / self.box0 + 1e-9)
                q = p - shift * self.box0
                key = tuple(np.round(q / unit, 6) % period)
                if key not in verts:
                    verts[key] = len(positions)
                    positions.append(q)
                ids.append(verts[key])
                offs.append(shift)
            cells.append(ids)
            offsets.append(offs)
        self.x0 = np.array(positions)
        self.cells = np.array(cells)
        self.offsets = np.array(offsets)
        self.ncells = len(cells)


    def polygons(self, x, box):
        """The cells' vertices: ``box`` the box's side lengths (a rectangle), or a 2 x 2
        matrix whose columns are its two periods (any parallelogram: a sheared box)."""
        box = np.asarray(box, dtype=float)
        if box.ndim == 2:
            return x[self.cells] + self.offsets @ box.T
        return x[self.cells] + self.offsets * box

    def energy_and_gradient(self, flat, box, s0, r):
        x = flat.reshape(-1, 2)
        poly = self.polygons(x, box)
        nxt, prv = np.roll(poly, -1, axis=1), np.roll(poly, 1, axis=1)
        area = 0.5 * np.sum(poly[..., 0] * nxt[..., 1] - nxt[..., 0] * poly[..., 1], axis=1)
        edges = nxt - poly
        lengths = np.linalg.norm(edges, axis=2)
        perim = lengths.sum(axis=1)
        e = 0.5 * np.sum((area - 1) ** 2) + 0.5 * r * np.sum((perim - s0) ** 2)
        d_area = 0.5 * np.stack([nxt[..., 1] - prv[..., 1], prv[..., 0] - nxt[..., 0]], axis=2)
        unit = edges / lengths[..., None]
        d_perim = np.roll(unit, 1, axis=1) - unit
        g_cell = (area - 1)[:, None, None] * d_area + r * (perim - s0)[:, None, None] * d_perim
        grad = np.zeros_like(x)
        np.add.at(grad, self.cells, g_cell)
        return e, grad.ravel(), area, perim

    def relax(self, scale, s0, r, seed=0, restarts=3, noise=0.05):
        """Minimum energy per cell at box = box0 * scale, over perturbed restarts."""
        box = self.box0 * scale
        rng = np.random.default_rng(seed)
        best = None
        for k in range(restarts):
            x = self.x0 * scale + (noise * EDGE_UNIT * rng.standard_normal(self.x0.shape)
                                   if k or noise else 0)

            def fun(flat):
                e, g, _, _ = self.energy_and_gradient(flat, box, s0, r)
                return e, g

            res = minimize(fun, x.ravel(), jac=True, method="L-BFGS-B",
                           options={"gtol": 1e-13, "ftol": 1e-16, "maxiter": 20000,
                                    "maxcor": 30})
            if best is None or res.fun < best.fun:
                best = res
        e, _, area, perim = self.energy_and_gradient(best.x, box, s0, r)
        return e / self.ncells, area, perim, best.x.reshape(-1, 2)


class SquareTiling(Tiling):
    """mx x my unit squares (edges along the axes): one vertex and one cell per primitive
    cell, so no internal mode of the primitive cell."""

    def __init__(self, mx: int = 3, my: int = 3):
        self.box0 = np.array([float(mx), float(my)])
        corners = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=float)
        self._from_points([corners + [i, j] for i in range(mx) for j in range(my)], 1.0)


TRIANGLE_UNIT = 2 / 3**0.25  # edge of the equilateral triangle of unit area


class TriangleTiling(Tiling):
    """Unit-area equilateral triangles, an edge along x, 2 mx my of them (my even): one vertex
    and two cells (up, down) per primitive cell, no internal mode of the primitive cell."""

    def __init__(self, mx: int = 3, my: int = 2):
        a, h = TRIANGLE_UNIT, TRIANGLE_UNIT * np.sqrt(3) / 2
        self.box0 = np.array([mx * a, my * h])

        def v(i, j):
            return np.array([(i + 0.5 * (j % 2)) * a, j * h])

        cells = []
        for i in range(mx):
            for j in range(my):
                if j % 2 == 0:
                    cells += [np.array([v(i, j), v(i + 1, j), v(i, j + 1)]),
                              np.array([v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)])]
                else:
                    cells += [np.array([v(i, j), v(i + 1, j), v(i + 1, j + 1)]),
                              np.array([v(i, j), v(i + 1, j + 1), v(i, j + 1)])]
        self._from_points(cells, a)


class HexTiling(Tiling):
    """The honeycomb: 2 mx my unit hexagons (a vertex at the top), two vertices per primitive
    cell: the sublattice shift is its internal mode."""

    def __init__(self, mx: int = 2, my: int = 2):
        a = EDGE_UNIT
        self.box0 = np.array([mx * np.sqrt(3) * a, my * 3 * a])
        clockwise = np.pi / 2 - np.arange(6) * np.pi / 3  # from the top vertex
        corners = a * np.stack([np.cos(clockwise), np.sin(clockwise)], axis=1)
        centres = [np.array([(i + 0.5 * (j % 2)) * np.sqrt(3) * a, j * 1.5 * a])
                   for i in range(mx) for j in range(2 * my)]
        self._from_points([centre + corners for centre in centres], a)
        self.cells = self.cells[:, ::-1]  # counter-clockwise
        self.offsets = self.offsets[:, ::-1]


def _voigt(e) -> np.ndarray:
    exx, eyy, g = e
    return np.array([[exx, g / 2], [g / 2, eyy]])


def tensors(tiling: HexTiling, size: float, s0: float, r: float, h: float = 2e-4,
            shape: np.ndarray | None = None):
    """(affine C, relaxed C): the Voigt tensors of the tiling about its regular state, every
    cell the regular hexagon of area size^2 (an equilibrium), per unit current area; or,
    with ``shape`` (a 2 x 2 matrix of determinant 1, such as the mean-field tilt F_theta),
    about the regular tiling deformed by it.

    Affine: every vertex follows I + H, by central second differences of the energy (step
    h). Relaxed: the affine tensor minus the internal displacements' response G^T K^+ G, K the
    vertices' Hessian and G the strain derivative of their forces, both by central
    differences of the analytic gradient (K's two null directions, the translations, are
    left out by the pseudo-inverse)."""
    shape = np.eye(2) if shape is None else np.asarray(shape, dtype=float)
    lattice0 = size * shape @ np.diag(tiling.box0)
    x0 = size * tiling.x0 @ shape.T
    area = tiling.ncells * size**2

    def energy(e):
        f = np.eye(2) + _voigt(e)
        return tiling.energy_and_gradient((x0 @ f.T).ravel(), f @ lattice0, s0, r)[0] / area

    def force(e, dx=None):
        f = np.eye(2) + _voigt(e)
        x = (x0 @ f.T).ravel() + (0 if dx is None else dx)
        return tiling.energy_and_gradient(x, f @ lattice0, s0, r)[1] / area

    if np.max(np.abs(force((0, 0, 0)))) > 1e-12:
        raise ValueError("the regular state is not an equilibrium of the tiling")
    basis = np.eye(3)
    c = np.empty((3, 3))
    for a in range(3):
        for b in range(3):
            ea, eb = basis[a] * h, basis[b] * h
            c[a, b] = (energy(ea + eb) - energy(ea - eb) - energy(eb - ea)
                       + energy(-ea - eb)) / (4 * h * h)
    n = x0.size
    k = np.empty((n, n))
    for i in range(n):
        step = np.zeros(n)
        step[i] = 1e-6
        k[:, i] = (force((0, 0, 0), step) - force((0, 0, 0), -step)) / 2e-6
    g = np.stack([(force(basis[a] * 1e-6) - force(-basis[a] * 1e-6)) / 2e-6
                  for a in range(3)])
    k = 0.5 * (k + k.T)
    return c, c - g @ np.linalg.pinv(k, rcond=1e-10) @ g.T


def moduli(c: np.ndarray) -> dict[str, float]:
    """polygon.voigt_moduli of a tiling's tensor, as floats (the compliance at 30 digits)."""
    with mpmath.workdps(30):
        return {k: float(v) for k, v in voigt_moduli(c).items()}
