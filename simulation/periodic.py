"""A flat, periodic vertex model at fixed topology: disordered tilings and the honeycomb.

A tiling is the periodic Voronoi diagram of points in a box (random points: a disordered
tissue; the triangular lattice: the honeycomb), scaled to mean cell area 1 (the preferred area
A0 = 1, the package's units). Its vertices are free; the box is a parallelogram whose two
periods are the columns of a 2 x 2 matrix B, and a cell's corner is a vertex plus an integer
combination of the periods. The energy is the paper's,

    E = sum_cells 1/2 (A - 1)^2 + r/2 (P - s0)^2,

with each cell's area and perimeter the sums, over its edges, of the generated kernels
vmelastic.tissue.flat_edge_area (the shoelace term) and flat_edge_length, taken from the cell's
first corner (so that the terms stay of the size of a cell in any box). Their gradients and
the length's second derivatives are generated too (flat_edge_area_with_gradient,
flat_edge_length_with_hessian, and their numba loops in vmelastic.compiled, used when numba is
installed); this module adds them up by the chain rule.

Deformations act on the box and the vertices alike (affinely, x -> F x, B -> F B): an isotropic
strain eps scales both by 1 + eps about the rest size; a simple shear F = [[1, gamma], [0, 1]]
turns the square box into the Lees-Edwards one. Relaxation is over every vertex (scipy's
L-BFGS with the analytic gradient) until the largest force component is below FORCE_TOL.

The moduli are those a mechanical test measures (stress-response moduli) at fixed topology,
per unit current area A of the box:

* the shear modulus mu = (1/A) d^2E/dgamma^2 along the exact simple shear, the vertices
  relaxed: E_gg - E_gx H^+ E_xg (the Schur complement over the vertices of the Hessian, H the
  vertices' Hessian, E_xg the shear derivative of the vertex gradient). It is also the slope
  d sigma_xy/d gamma of the virial stress, and (1/A) E''(gamma) of finite shears relaxed;
* the bulk modulus K = A d^2E/dA^2 along isotropic dilation, the vertices relaxed: the
  response d sigma/d(ln A) of the isotropic stress sigma = dE/dA = tr(sigma_ij)/2;
* the virial (Cauchy) stress sigma_ij = (1/A) [sum_cells (A_c - 1) A_c delta_ij +
  sum_edges r (P_c - s0) t_i t_j/|t|] (t the edge vector, each edge once for each of its
  cells): positive is tension.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import minimize
from scipy.sparse import coo_matrix, csr_matrix, identity
from scipy.sparse.csgraph import connected_components
from scipy.sparse.linalg import splu
from scipy.spatial import Voronoi, cKDTree

from vmelastic import tissue as kernels

#: relaxation stops when the largest force component |dE/dx| is below this (package units:
#: forces on vertices of cells of unit area); the moduli's Schur complement assumes it
FORCE_TOL = 1e-10

#: energy per cell below which a relaxed tiling counts as compatible (every cell at A = 1,
#: P = s0): just below the onset the minimum grows as (s0c - s0)^2, so this places s0c to
#: about 1e-6
E_ZERO = 1e-13

#: the honeycomb's cells are regular hexagons of unit area: s0*(6) = sqrt(8 sqrt 3)
HEXAGON_SHAPE_INDEX = float(np.sqrt(8 * np.sqrt(3)))


@dataclass(frozen=True)
class PeriodicTiling:
    """A trivalent periodic tiling: ``box`` (2 x 2, columns the periods), ``vertices``
    (V x 2), and for each cell its corners counter-clockwise, as vertex indices and integer
    period offsets (a corner is vertices[v] + box @ offset)."""

    name: str
    box: np.ndarray
    vertices: np.ndarray
    corner_vertex: tuple[np.ndarray, ...]
    corner_offset: tuple[np.ndarray, ...]

    @property
    def ncells(self) -> int:
        return len(self.corner_vertex)

    @property
    def sides(self) -> np.ndarray:
        return np.array([len(c) for c in self.corner_vertex])

    def polygon(self, c: int, vertices: np.ndarray | None = None,
                box: np.ndarray | None = None) -> np.ndarray:
        """Cell c's corners (k x 2), unwrapped."""
        x = self.vertices if vertices is None else vertices
        b = self.box if box is None else box
        return x[self.corner_vertex[c]] + self.corner_offset[c] @ b.T


def _check_count(name: str, value, least: int) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{name} must be an integer, got {value!r}")
    if value < least:
        raise ValueError(f"{name} = {value}: must be an integer >= {least}")
    return int(value)


def voronoi_tiling(points: np.ndarray, box: np.ndarray, name: str) -> PeriodicTiling:
    """The periodic Voronoi tiling of ``points`` in the rectangular box diag(box): the
    diagram of the points and their eight periodic images, each cell of an original point,
    its corners identified modulo the box (each vertex must be shared by exactly three
    cells: a generic set of points)."""
    lx, ly = box
    images = np.concatenate([points + [i * lx, j * ly] for i in (0, -1, 1) for j in (0, -1, 1)])
    vor = Voronoi(images)
    corners, owner = [], []
    for c in range(len(points)):
        region = vor.regions[vor.point_region[c]]
        if -1 in region or len(region) < 3:
            raise ValueError(f"{name}: the cell of point {c} is not closed by its images")
        poly = vor.vertices[region]
        angle = np.arctan2(*(poly - points[c]).T[::-1])
        corners.append(poly[np.argsort(angle)])  # counter-clockwise about its point
        owner.append(np.full(len(poly), c))
    allc = np.concatenate(corners)
    period = np.array([lx, ly])
    wrapped = np.mod(allc, period)
    wrapped[wrapped >= period] = 0.0
    pairs = cKDTree(wrapped, boxsize=period).query_pairs(1e-7 * np.sqrt(lx * ly / len(points)),
                                                         output_type="ndarray")
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])),
                       shape=(len(allc), len(allc)))
    count, label = connected_components(graph, directed=False)
    if not np.all(np.bincount(label) == 3):
        raise ValueError(f"{name}: a vertex not shared by exactly three cells (degenerate "
                         "points)")
    first = np.full(count, -1)
    for m in range(len(allc) - 1, -1, -1):
        first[label[m]] = m
    vertices = wrapped[first]
    shift = np.rint((allc - vertices[label]) / period).astype(np.int64)
    splits = np.cumsum([len(c) for c in corners])[:-1]
    return PeriodicTiling(name, np.diag([float(lx), float(ly)]), vertices,
                          tuple(np.split(label, splits)), tuple(np.split(shift, splits)))


def random_tiling(ncells: int, seed: int, lloyd: int = 0) -> PeriodicTiling:
    """The periodic Voronoi tiling of ``ncells`` uniform random points (seeded) in the square
    box of area ncells: a disordered tissue of mean cell area 1; with ``lloyd`` > 0, after
    that many Lloyd steps (each point moved to its cell's centroid), which leave fewer cells
    of few sides."""
    ncells = _check_count("ncells", ncells, 4)
    seed = _check_count("seed", seed, 0)
    lloyd = _check_count("lloyd", lloyd, 0)
    side = np.sqrt(ncells)
    box = np.array([side, side])
    points = np.random.default_rng(seed).uniform(0, side, (ncells, 2))
    name = f"voronoi-N{ncells}-seed{seed}" + (f"-lloyd{lloyd}" if lloyd else "")
    tiling = voronoi_tiling(points, box, name)
    for _ in range(lloyd):
        points = np.mod([_centroid(tiling.polygon(c)) for c in range(ncells)], side)
        tiling = voronoi_tiling(points, box, name)
    return tiling


def _centroid(poly: np.ndarray) -> np.ndarray:
    nxt = np.roll(poly, -1, axis=0)
    cross = poly[:, 0] * nxt[:, 1] - nxt[:, 0] * poly[:, 1]
    return ((poly + nxt) * cross[:, None]).sum(axis=0) / (3 * cross.sum())


def honeycomb(mx: int, my: int) -> PeriodicTiling:
    """2 mx my regular hexagons of unit area: the periodic Voronoi tiling of the triangular
    lattice (spacing a, a^2 sqrt(3)/2 = 1) in the box mx a x my a sqrt(3)."""
    mx, my = _check_count("mx", mx, 1), _check_count("my", my, 1)
    a = np.sqrt(2 / np.sqrt(3))
    points = np.array([[(i + 0.5 * (j % 2) + 0.25) * a, (j + 0.5) * a * np.sqrt(3) / 2]
                       for j in range(2 * my) for i in range(mx)])
    return voronoi_tiling(points, np.array([mx * a, my * a * np.sqrt(3)]),
                          f"honeycomb-{2 * mx * my}")


def _backend(name: str):
    """(length kernel with gradient, length kernel with Hessian, area kernel with gradient):
    "numpy" (the checked public functions), "compiled" (numba loops) or "auto" (compiled
    where numba is)."""
    if name not in ("auto", "numpy", "compiled"):
        raise ValueError(f"backend = {name!r}: one of 'auto', 'numpy', 'compiled'")
    if name != "numpy":
        try:
            from vmelastic import compiled
        except ModuleNotFoundError:
            if name == "compiled":
                raise
        else:
            return (compiled.flat_edge_length_with_gradient__general,
                    compiled.flat_edge_length_with_hessian__general,
                    compiled.flat_edge_area_with_gradient__general, False)
    return (kernels.flat_edge_length_with_gradient, kernels.flat_edge_length_with_hessian,
            kernels.flat_edge_area_with_gradient, True)


#: the simple shear's and the dilation's velocity gradients: dz/dgamma = SHEAR z, and
#: dz/d(ln A) = z/2
SHEAR = np.array([[0.0, 1.0], [0.0, 0.0]])


@dataclass(frozen=True)
class State:
    """A relaxed state: vertices, box, the energy, the largest force component, iterations."""

    vertices: np.ndarray
    box: np.ndarray
    energy: float
    force: float
    iterations: int


@dataclass
class PeriodicModel:
    """The energy of a periodic tiling, its gradient and Hessian in the vertex positions, its
    relaxations, stresses and moduli, at target shape index s0 and rigidity ratio r."""

    tiling: PeriodicTiling
    s0: float
    r: float = 1.0
    backend: str = "auto"
    evaluations: int = field(default=0, init=False)

    def __post_init__(self):
        for label, value, least in (("s0", self.s0, 0.0), ("r", self.r, 0.0)):
            if isinstance(value, bool) or not isinstance(value, (int, float, np.floating)):
                raise TypeError(f"{label} must be a real number, got {value!r}")
            if not np.isfinite(value) or value < least or (label == "s0" and value == 0):
                raise ValueError(f"{label} = {value!r}: allowed range "
                                 f"{'(0, inf)' if label == 's0' else '[0, inf)'}")
        self.s0, self.r = float(self.s0), float(self.r)
        self._length, self._length_hessian, self._area, self._checked = _backend(self.backend)
        t = self.tiling
        sizes = t.sides
        self.ncells, self.nverts = t.ncells, len(t.vertices)
        self.corner_cell = np.repeat(np.arange(self.ncells), sizes)
        self.corner_vertex = np.concatenate(t.corner_vertex)
        offset = np.concatenate(t.corner_offset).astype(float)
        start = np.concatenate([[0], np.cumsum(sizes)[:-1]])
        local = np.arange(len(self.corner_cell)) - np.repeat(start, sizes)
        self.next_corner = np.repeat(start, sizes) + (local + 1) % np.repeat(sizes, sizes)
        self.first_corner = np.repeat(start, sizes)
        # each corner's offset from its cell's first corner: corners relative to it are
        # x[v] - x[v0] + B (n - n0)
        self.corner_offset = offset - offset[self.first_corner]
        self.ref_vertex = self.corner_vertex[self.first_corner]
        m = len(self.corner_cell)
        # the vertex gradient as one sparse product over corners
        self.scatter = csr_matrix((np.ones(m), (self.corner_vertex, np.arange(m))),
                                  shape=(self.nverts, m))
        # corner pairs within a cell, for the Hessian's rank-one terms
        pa, pb = [], []
        for c in range(self.ncells):
            idx = np.arange(start[c], start[c] + sizes[c])
            pa.append(np.repeat(idx, sizes[c]))
            pb.append(np.tile(idx, sizes[c]))
        self.pair_a, self.pair_b = np.concatenate(pa), np.concatenate(pb)
        # the shoelace term is bilinear: its Hessian (constant) is its gradient at the unit
        # vectors, row k at e_k
        unit = np.eye(4)
        self._area_hessian = np.array([[float(np.asarray(v).ravel()[0]) for v in
                                        self._area(*(unit[k][:, None]))[1:]]
                                       for k in range(4)])

    # -- geometry -------------------------------------------------------------------------
    def corners(self, x: np.ndarray, box: np.ndarray) -> np.ndarray:
        """Every cell's corners relative to its first corner (M x 2)."""
        x = x.reshape(-1, 2)
        return x[self.corner_vertex] - x[self.ref_vertex] + self.corner_offset @ box.T

    def _kernels(self, z: np.ndarray, hessian: bool = False):
        w = z[self.next_corner]
        args = (z[:, 0], z[:, 1], w[:, 0], w[:, 1])
        if not self._checked and not np.all(np.sum((w - z) ** 2, axis=1) > 1e-200):
            raise ValueError("an edge of zero length")
        length = (self._length_hessian if hessian else self._length)(*args)
        area = self._area(*args)
        return length, area

    def areas_perimeters(self, x: np.ndarray, box: np.ndarray):
        z = self.corners(x, box)
        length, area = self._kernels(z)
        a = np.bincount(self.corner_cell, area[0], minlength=self.ncells)
        p = np.bincount(self.corner_cell, length[0], minlength=self.ncells)
        return a, p

    def _corner_gradient(self, z: np.ndarray, hessian: bool = False):
        """The energy, its gradient in the corners (M x 2), and the cells' areas, perimeters
        and the kernels' outputs."""
        length, area = self._kernels(z, hessian)
        a = np.bincount(self.corner_cell, area[0], minlength=self.ncells)
        p = np.bincount(self.corner_cell, length[0], minlength=self.ncells)
        da, dp = a - 1.0, p - self.s0
        energy = 0.5 * np.dot(da, da) + 0.5 * self.r * np.dot(dp, dp)
        wa, wp = da[self.corner_cell], self.r * dp[self.corner_cell]
        g = np.zeros_like(z)
        nxt = self.next_corner
        # edge (m, next m): its kernels' derivatives in (start, end)
        g[:, 0] += wa * area[1] + wp * length[1]
        g[:, 1] += wa * area[2] + wp * length[2]
        g[nxt, 0] += wa * area[3] + wp * length[3]  # nxt is a permutation: no repeats
        g[nxt, 1] += wa * area[4] + wp * length[4]
        return energy, g, a, p, length, area

    def energy_and_gradient(self, flat: np.ndarray, box: np.ndarray) -> tuple[float, np.ndarray]:
        """E and dE/dx (V x 2 flattened) at vertex positions ``flat`` in ``box``."""
        self.evaluations += 1
        z = self.corners(flat, box)
        try:
            energy, g, *_ = self._corner_gradient(z)
        except ValueError:
            # a trial step of the line search collapsed an edge: sent back
            return 1e30, np.zeros_like(flat)
        # the first corner's own shift is a translation of the cell: sum_m g_m = 0
        return float(energy), (self.scatter @ g).ravel()

    # -- relaxation -----------------------------------------------------------------------
    def edge_lengths(self, x: np.ndarray, box: np.ndarray) -> np.ndarray:
        z = self.corners(x, box)
        return np.linalg.norm(z[self.next_corner] - z, axis=1)

    def relax(self, box: np.ndarray, start: np.ndarray, maxiter: int = 50000,
              force_tol: float = FORCE_TOL, stop_below: float | None = None,
              stop_collapsed: float | None = None, attempts: int = 4) -> State:
        """Minimise over every vertex in ``box`` from ``start`` until the largest force
        component is below ``force_tol`` (or, with ``stop_below``, the energy below it; with
        ``stop_collapsed``, an edge shorter than it)."""
        box = np.asarray(box, dtype=float)
        count = [0]

        def reached(intermediate_result):
            count[0] += 1
            if stop_below is not None and intermediate_result.fun < stop_below:
                raise StopIteration
            if stop_collapsed is not None and count[0] % 25 == 0 and \
                    self.edge_lengths(intermediate_result.x, box).min() < stop_collapsed:
                raise StopIteration

        flat = np.asarray(start, dtype=float).ravel().copy()
        iterations = 0
        for _ in range(attempts):  # L-BFGS restarts when its line search stalls short of it
            res = minimize(self.energy_and_gradient, flat, args=(box,), jac=True,
                           method="L-BFGS-B", callback=reached,
                           options={"maxiter": maxiter, "maxfun": 2 * maxiter, "ftol": 0.0,
                                    "gtol": force_tol, "maxcor": 20})
            flat, iterations = res.x, iterations + res.nit
            e, g = self.energy_and_gradient(flat, box)
            force = float(np.max(np.abs(g)))
            if force <= force_tol or (stop_below is not None and e < stop_below) or (
                    stop_collapsed is not None and
                    self.edge_lengths(flat, box).min() < stop_collapsed):
                break
        return State(flat.reshape(-1, 2), box, float(e), force, iterations)

    def polish(self, state: State, steps: int = 6, force_tol: float = FORCE_TOL) -> State:
        """Newton steps on the vertices (the analytic Hessian, vertex 0 held), each kept only
        if it lowers the largest force component: where L-BFGS stalls on energy differences
        at rounding level, the forces still converge quadratically."""
        x, box = state.vertices.ravel().copy(), state.box
        e, g = self.energy_and_gradient(x, box)
        force = float(np.max(np.abs(g)))
        for _ in range(steps):
            if force <= 0.01 * force_tol:
                break
            h = self.hessian_parts(x, box)[0]
            step = np.zeros_like(x)
            step[2:] = _solve(h[2:][:, 2:], -g[2:, None])[:, 0]
            e_new, g_new = self.energy_and_gradient(x + step, box)
            f_new = float(np.max(np.abs(g_new)))
            if not f_new < force:
                break
            x, e, g, force = x + step, e_new, g_new, f_new
        return State(x.reshape(-1, 2), box, float(e), force, state.iterations)

    # -- stress and moduli ----------------------------------------------------------------
    def box_area(self, box: np.ndarray) -> float:
        return float(abs(np.linalg.det(box)))

    def virial_stress(self, x: np.ndarray, box: np.ndarray) -> np.ndarray:
        """sigma_ij = (1/A)[sum_c (A_c - 1) A_c delta_ij + sum_edges r (P_c - s0) t_i t_j/|t|]
        (the cells' pressures and their edges' tensions), from the cells' areas, perimeters
        and edge vectors alone."""
        z = self.corners(x, box)
        a, p = self.areas_perimeters(x, box)
        t = z[self.next_corner] - z
        tension = self.r * (p - self.s0)[self.corner_cell] / np.linalg.norm(t, axis=1)
        sigma = np.einsum("m,mi,mj->ij", tension, t, t) + np.dot(a - 1, a) * np.eye(2)
        return sigma / self.box_area(box)

    def hessian_parts(self, x: np.ndarray, box: np.ndarray):
        """(H, b_shear, e_shear, b_dil, e_dil, g_shear, g_dil): H the vertices' Hessian
        (2V x 2V, sparse), b = d(dE/dx)/d(strain) for the simple shear and for d(ln A), e the
        strain's second derivatives of E at fixed vertices (in the reference frame that
        deforms with the box), g its first derivatives."""
        z = self.corners(x, box)
        m = len(z)
        energy, g, a, p, length, area = self._corner_gradient(z, hessian=True)
        da, dp = a - 1.0, self.r * (p - self.s0)
        nxt = self.next_corner
        # the cells' area and perimeter gradients in their corners' coordinates
        ga = np.zeros_like(z)
        gp = np.zeros_like(z)
        for arr, kern in ((ga, area), (gp, length)):
            arr[:, 0] += kern[1]
            arr[:, 1] += kern[2]
            arr[nxt, 0] += kern[3]
            arr[nxt, 1] += kern[4]
        rows, cols, vals = [], [], []
        # rank-one terms: grad A grad A^T + r grad P grad P^T within each cell
        for i in range(2):
            for j in range(2):
                rows.append(2 * self.pair_a + i)
                cols.append(2 * self.pair_b + j)
                vals.append(ga[self.pair_a, i] * ga[self.pair_b, j]
                            + self.r * gp[self.pair_a, i] * gp[self.pair_b, j])
        # (A - 1) d2A: the shoelace term's constant Hessian, from its (linear) gradient at the
        # unit vectors; r (P - s0) d2P from the length's second derivatives
        d2area = self._area_hessian
        end = (2 * np.arange(m), 2 * np.arange(m) + 1, 2 * nxt, 2 * nxt + 1)
        upper = [(i, j) for i in range(4) for j in range(i, 4)]
        wa, wp = da[self.corner_cell], dp[self.corner_cell]
        for k, (i, j) in enumerate(upper):
            value = wa * d2area[i, j] + wp * length[5 + k]
            rows.append(end[i])
            cols.append(end[j])
            vals.append(value)
            if i != j:
                rows.append(end[j])
                cols.append(end[i])
                vals.append(value)
        hz = coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                        shape=(2 * m, 2 * m)).tocsr()
        # corners -> vertices (the first corner's shift drops out: every cell's energy is
        # translation invariant)
        sel = csr_matrix((np.ones(2 * m), (np.arange(2 * m),
                                           (2 * self.corner_vertex[:, None] + [0, 1]).ravel())),
                         shape=(2 * m, 2 * self.nverts))
        h = (sel.T @ hz @ sel).tocsr()
        w_shear = (z @ SHEAR.T).ravel()
        w_dil = 0.5 * z.ravel()
        hw_shear, hw_dil = hz @ w_shear, hz @ w_dil
        gflat = g.ravel()
        e_shear = float(w_shear @ hw_shear)  # z is linear in gamma: no gradient term
        e_dil = float(w_dil @ hw_dil + 0.5 * gflat @ w_dil)  # d2z/d(lnA)^2 = z/4 = w/2
        return (h, sel.T @ hw_shear, e_shear, sel.T @ hw_dil, e_dil,
                float(gflat @ w_shear), float(gflat @ w_dil))

    def moduli(self, state: State) -> dict[str, float]:
        """The relaxed state's shear and bulk moduli (Schur complement over the vertices),
        their affine parts (vertices held), the isotropic stress dE/dA and the virial
        stress."""
        h, b_s, e_s, b_d, e_d, g_s, g_d = self.hessian_parts(state.vertices, state.box)
        area = self.box_area(state.box)
        # the translations: vertex 0 held (b is orthogonal to them: E is translation invariant)
        keep = np.arange(2, h.shape[0])
        u = _solve(h[keep][:, keep], np.stack([b_s[keep], b_d[keep]], axis=1))
        sigma = self.virial_stress(state.vertices, state.box)
        return {
            "shear_modulus": (e_s - b_s[keep] @ u[:, 0]) / area,
            "affine_shear_modulus": e_s / area,
            "bulk_modulus": (e_d - b_d[keep] @ u[:, 1] - g_d) / area,
            "affine_bulk_modulus": (e_d - g_d) / area,
            "isotropic_stress": g_d / area,
            "shear_stress": g_s / area,
            "virial_isotropic_stress": 0.5 * float(np.trace(sigma)),
            "virial_shear_stress": float(sigma[0, 1]),
        }


def _solve(matrix, rhs: np.ndarray) -> np.ndarray:
    """matrix^-1 rhs by a sparse LU; where the matrix is singular (a floppy state: zero modes
    beyond the translations) the solution of the matrix shifted by 1e-10 of its largest entry
    (the responses along the zero modes cost nothing; the right-hand sides here are
    orthogonal to them)."""
    matrix = matrix.tocsc()
    scale = max(float(abs(matrix).max()), 1e-300)
    try:
        u = splu(matrix).solve(rhs)
        ok = bool(np.all(np.isfinite(u)))
    except RuntimeError:
        ok = False
    if ok and np.max(np.abs(matrix @ u - rhs)) <= 1e-8 * scale * max(1.0, np.max(np.abs(u))):
        return u
    return splu((matrix + 1e-10 * scale * identity(matrix.shape[0], format="csc")).tocsc()
                ).solve(rhs)


def sheared(box: np.ndarray, gamma: float) -> np.ndarray:
    """The box under the simple shear F = [[1, gamma], [0, 1]] (Lees-Edwards for a square)."""
    return np.array([[1.0, gamma], [0.0, 1.0]]) @ box


#: an edge shorter than this (cells of unit area) after a relaxation has collapsed: at fixed
#: topology an edge under tension shrinks to zero length, where its length |t| has a cusp
#: (the force on each end stays of the order of the tension); its two ends are then merged
#: into one vertex (no T1: the edge stays, of length zero), which removes the cusp
COLLAPSED = 1e-3


def merge_collapsed(tiling: PeriodicTiling, vertices: np.ndarray, box: np.ndarray,
                    tol: float = COLLAPSED) -> tuple[PeriodicTiling, np.ndarray, int, tuple]:
    """The tiling with the ends of every edge shorter than ``tol`` merged (each cell's ring
    loses the repeated corner), its vertices, the number of edges merged, and where each old
    vertex went: (new index, period shift), x_old = x_new[index] + box @ shift."""
    x = np.asarray(vertices, dtype=float).reshape(-1, 2)
    parent = list(range(len(x)))
    shift = [np.zeros(2, dtype=np.int64) for _ in range(len(x))]  # x[v] = x[root] + B shift

    def find(v):
        s = np.zeros(2, dtype=np.int64)
        while parent[v] != v:
            s = s + shift[v]
            v = parent[v]
        return v, s

    merged = 0
    for verts, offs in zip(tiling.corner_vertex, tiling.corner_offset, strict=True):
        poly = x[verts] + offs @ box.T
        nxt = np.roll(np.arange(len(verts)), -1)
        short = np.linalg.norm(poly[nxt] - poly, axis=1) < tol
        for i in np.flatnonzero(short):
            (ra, sa), (rb, sb) = find(int(verts[i])), find(int(verts[nxt[i]]))
            if ra == rb:
                continue
            # x[a] + B n_a = x[b] + B n_b, x[a] = x[ra] + B sa, x[b] = x[rb] + B sb
            parent[rb] = ra
            shift[rb] = sa + offs[i] - offs[nxt[i]] - sb
            merged += 1
    if merged == 0:
        return tiling, x, 0, (np.arange(len(x)), np.zeros((len(x), 2), dtype=np.int64))
    roots = sorted({find(v)[0] for v in range(len(x))})
    index = {v: k for k, v in enumerate(roots)}
    cells, offsets = [], []
    for verts, offs in zip(tiling.corner_vertex, tiling.corner_offset, strict=True):
        ring, ring_off = [], []
        for v, n in zip(verts, offs, strict=True):
            root, s = find(int(v))
            key, off = index[root], n + s
            if ring and ring[-1] == key and np.array_equal(ring_off[-1], off):
                continue
            ring.append(key)
            ring_off.append(off)
        if len(ring) > 1 and ring[0] == ring[-1] and np.array_equal(ring_off[0], ring_off[-1]):
            ring.pop()
            ring_off.pop()
        if len(ring) < 3:
            raise ValueError(f"{tiling.name}: a cell collapsed to fewer than three corners")
        cells.append(np.array(ring))
        offsets.append(np.array(ring_off))
    new = PeriodicTiling(tiling.name, tiling.box, x[roots], tuple(cells), tuple(offsets))
    where = [find(v) for v in range(len(x))]
    mapping = (np.array([index[w[0]] for w in where]), np.array([w[1] for w in where]))
    return new, x[roots], merged, mapping


@dataclass(frozen=True)
class Relaxed:
    """A relaxation's outcome: the model it ended with (collapsed edges merged), its state,
    and the number of edges that collapsed."""

    model: PeriodicModel
    state: State
    collapsed: int
    #: where each vertex of the tiling relaxed went: (index in the model's tiling, shift)
    mapping: tuple

    def original_vertices(self) -> np.ndarray:
        """The relaxed positions of the starting tiling's vertices (merged ones coincide)."""
        index, shift = self.mapping
        return self.state.vertices[index] + shift @ self.state.box.T


def relax(tiling: PeriodicTiling, s0: float, r: float, box: np.ndarray,
          start: np.ndarray | None = None, backend: str = "auto", rounds: int = 40,
          force_tol: float = FORCE_TOL, maxiter: int = 50000) -> Relaxed:
    """Relax every vertex of ``tiling`` in ``box`` from ``start`` (default: its vertices mapped
    affinely from the tiling's own box), merging the ends of collapsed edges and relaxing
    again until none collapses; the largest force component of the result is in its state."""
    box = np.asarray(box, dtype=float)
    if start is None:
        start = tiling.vertices @ (box @ np.linalg.inv(tiling.box)).T
    x = np.asarray(start, dtype=float).reshape(-1, 2)
    collapsed = 0
    index, shift = np.arange(len(x)), np.zeros((len(x), 2), dtype=np.int64)

    def merge(state):
        nonlocal tiling, x, collapsed, index, shift
        tiling, x, merged, (new_index, new_shift) = merge_collapsed(tiling, state.vertices, box)
        collapsed += merged
        index, shift = new_index[index], shift + new_shift[index]
        return merged

    for _ in range(rounds):
        model = PeriodicModel(tiling, s0, r, backend)
        # until no edge collapses: short runs, stopped as soon as one has (at its cusp the
        # minimiser would crawl), then the collapsed edges merged
        state = model.relax(box, x, maxiter=1000, force_tol=force_tol,
                            stop_collapsed=COLLAPSED, attempts=1)
        if merge(state):
            continue
        state = model.relax(box, x, maxiter=maxiter, force_tol=force_tol,
                            stop_collapsed=0.1 * COLLAPSED)
        if merge(state) == 0:
            return Relaxed(model, model.polish(state, force_tol=force_tol), collapsed,
                           (index, shift))
    raise RuntimeError(f"{tiling.name}: edges still collapsing after {rounds} rounds")
