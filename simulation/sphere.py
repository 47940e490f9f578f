"""A vertex model on the sphere, and the compatibility threshold of a tiling.

N cells tile the sphere of area N (radius L = sqrt(N/(4 pi))); vertices lie on it, edges are
great-circle arcs; a cell's perimeter is L times the sum of its edges' central angles and its
area L^2 times its spherical excess (a fan of triangles from its first vertex). The energy is
the paper's, in its rescaled units:

    E = sum_cells 1/2 (A - 1)^2 + r/2 (P - s0)^2.

The per-edge and per-triangle kernels and their gradients are derived by SymPy and emitted
into the package (vmelastic.sphere: arc_angle_with_gradient,
triangle_solid_angle_with_gradient, and their numba loops in vmelastic.compiled, which the
model uses when numba is installed: the same arithmetic without the per-call argument
checks, which cost more than the kernels on small tilings; the two preconditions that matter
here, finite values and a positive solid-angle denominator, are checked by the model
itself); this module only adds them up (the chain rule
dE = sum (A - 1) dA + r (P - s0) dP) and minimises with scipy's L-BFGS. The kernels depend on
the vertices' directions only, so the vertices are free vectors in space and the minimiser
needs no constraint.

The compatibility threshold s0c of a tiling (fixed topology): the least s0 at which the
relaxed energy vanishes, every cell at A = 1 and P = s0. It is purely geometric (r only
shapes the landscape). It is found by bisection on s0 with the criterion E_min/N < E_ZERO; the
bracket's half-width is the error bar.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import minimize
from scipy.sparse import csr_matrix

from vmelastic import sphere as kernels

from .tilings import Tiling

#: energy per cell below which a relaxed tiling counts as compatible (A = 1, P = s0): at
#: s0 = s0c - d the minimum is about (r/2) c d^2 per cell with c of order one, so this
#: criterion alone places the threshold within about 1e-6
E_ZERO = 1e-13

#: iterations of one relaxation in the bisection: near the threshold the landscape is flat
#: (E ~ d^2) and L-BFGS converges slowly; 4000 left GP(1,1) above E_ZERO at s0c + 6e-5,
#: which a longer run (from the same start) brings to 1e-17. Compatible runs stop as soon
#: as they are below E_ZERO/100, so the allowance costs only the incompatible ones.
MAXITER = 20000


def _backend(name: str):
    """(arc kernel, triangle kernel, checked) of a backend: "numpy" (the checked public
    functions), "compiled" (numba loops, unchecked) or "auto" (compiled where numba is)."""
    if name not in ("auto", "numpy", "compiled"):
        raise ValueError(f"backend = {name!r}: one of 'auto', 'numpy', 'compiled'")
    if name != "numpy":
        try:
            from vmelastic import compiled
        except ModuleNotFoundError:
            if name == "compiled":
                raise
        else:
            return (compiled.arc_angle_with_gradient__general,
                    compiled.triangle_solid_angle_with_gradient__general, False)
    return kernels.arc_angle_with_gradient, kernels.triangle_solid_angle_with_gradient, True


@dataclass
class SphereModel:
    """The energy of a tiling and its gradient in the vertex vectors (V x 3, flattened)."""

    tiling: Tiling
    r: float = 1.0
    backend: str = "auto"
    evaluations: int = field(default=0, init=False)

    def __post_init__(self):
        self._arc, self._solid, self._checked = _backend(self.backend)
        t = self.tiling
        self.radius = t.radius
        self.ncells = len(t.cells)
        self.nverts = len(t.vertices)
        edges: dict[tuple[int, int], int] = {}
        hedge, hcell = [], []
        tri, tcell = [], []
        for c, ring in enumerate(t.cells):
            k = len(ring)
            for i in range(k):
                a, b = int(ring[i]), int(ring[(i + 1) % k])
                key = (min(a, b), max(a, b))
                hedge.append(edges.setdefault(key, len(edges)))
                hcell.append(c)
            for i in range(1, k - 1):
                tri.append((ring[0], ring[i], ring[i + 1]))
                tcell.append(c)
        self.edges = np.array(list(edges), dtype=np.intp)
        self.hedge, self.hcell = np.array(hedge), np.array(hcell)
        self.tri, self.tcell = np.array(tri, dtype=np.intp), np.array(tcell)
        # the two cells of each edge
        self.edge_cells = np.zeros((len(self.edges), 2), dtype=np.intp)
        filled = np.zeros(len(self.edges), dtype=int)
        for e, c in zip(self.hedge, self.hcell, strict=True):
            self.edge_cells[e, filled[e]] = c
            filled[e] += 1
        assert np.all(filled == 2)
        # the gradient as one sparse product: column block k of the kernels' outputs (edge
        # gradients in a then b, triangle gradients in p, q, s) scattered to the vertices
        ne, nt = len(self.edges), len(self.tri)
        rows = np.concatenate([self.edges[:, 0], self.edges[:, 1], *self.tri.T])
        cols = np.arange(2 * ne + 3 * nt)
        self.scatter = csr_matrix((np.ones(len(rows)), (rows, cols)),
                                  shape=(self.nverts, 2 * ne + 3 * nt))

    def x0(self, jitter: float = 1e-3, seed: int = 0) -> np.ndarray:
        """The tiling's vertices, each moved by a random ``jitter`` (relative to the mean
        edge): a symmetric tiling is a critical point of E at every s0 (the regular
        dodecahedron, for instance), where a minimiser would stay."""
        x = self.tiling.vertices
        scale = jitter * np.sqrt(4 * np.pi * self.radius**2 / self.ncells)
        noise = np.random.default_rng(seed).normal(size=x.shape) * scale
        return (x + noise).ravel()

    def geometry(self, flat: np.ndarray):
        """(areas, perimeters, edge kernel outputs, triangle kernel outputs)."""
        x = flat.reshape(-1, 3)
        a, b = x[self.edges[:, 0]], x[self.edges[:, 1]]
        p, q, s = x[self.tri[:, 0]], x[self.tri[:, 1]], x[self.tri[:, 2]]
        if not self._checked:
            _forward(x, self.tri)
        arc = self._arc(*a.T, *b.T)
        solid = self._solid(*p.T, *q.T, *s.T)
        if not self._checked and not (np.isfinite(arc).all() and np.isfinite(solid).all()):
            raise ValueError("a vertex at the origin, or two antipodal or coincident")
        lengths = self.radius * arc[0]
        perim = np.bincount(self.hcell, lengths[self.hedge], minlength=self.ncells)
        area = self.radius**2 * np.bincount(self.tcell, solid[0], minlength=self.ncells)
        return area, perim, arc, solid

    def energy_and_gradient(self, flat: np.ndarray, s0: float) -> tuple[float, np.ndarray]:
        self.evaluations += 1
        try:
            area, perim, arc, solid = self.geometry(flat)
        except ValueError:
            # a trial step of the line search folded a triangle past the kernels' domain (a
            # denominator or an edge through zero): a value above any reachable one sends it
            # back; the relaxed states themselves are far inside
            return 1e30, np.zeros_like(flat)
        da, dp = area - 1.0, perim - s0
        energy = 0.5 * np.dot(da, da) + 0.5 * self.r * np.dot(dp, dp)
        w_edge = self.r * self.radius * dp[self.edge_cells].sum(axis=1)
        w_tri = self.radius**2 * da[self.tcell]
        parts = np.empty((self.scatter.shape[1], 3))
        ne, nt = len(self.edges), len(self.tri)
        for k in range(3):
            parts[:ne, k] = w_edge * arc[1 + k]
            parts[ne:2 * ne, k] = w_edge * arc[4 + k]
            for j in range(3):
                parts[2 * ne + j * nt:2 * ne + (j + 1) * nt, k] = w_tri * solid[1 + 3 * j + k]
        return float(energy), (self.scatter @ parts).ravel()

    def relax(self, s0: float, start: np.ndarray | None = None, maxiter: int = 4000,
              stop_below: float | None = None):
        """The minimised energy at s0 and its vertex vectors (scaled back onto the sphere).
        With ``stop_below``, the minimiser stops as soon as the energy is below it (the
        question is then only whether it gets there)."""
        flat = self.x0() if start is None else start

        def reached(intermediate_result):
            if stop_below is not None and intermediate_result.fun < stop_below:
                raise StopIteration

        res = minimize(self.energy_and_gradient, flat, args=(s0,), jac=True, method="L-BFGS-B",
                       callback=reached,
                       options={"maxiter": maxiter, "maxfun": 2 * maxiter, "ftol": 1e-20,
                                "gtol": 1e-12, "maxcor": 30})
        x = res.x.reshape(-1, 3)
        x = self.radius * x / np.linalg.norm(x, axis=1)[:, None]
        return float(res.fun), x.ravel()


def _forward(x: np.ndarray, tri: np.ndarray) -> None:
    """The solid-angle kernels' precondition, 1 + cos(ab) + cos(bc) + cos(ca) > 0 on every
    triangle (the arctangent form holds there), as the checked kernels raise it."""
    with np.errstate(all="ignore"):
        u = x / np.linalg.norm(x, axis=1)[:, None]
        p, q, s = u[tri[:, 0]], u[tri[:, 1]], u[tri[:, 2]]
        denominator = 1 + np.einsum("ij,ij->i", p, q) + np.einsum("ij,ij->i", q, s) \
            + np.einsum("ij,ij->i", s, p)
    if not np.all(denominator > 1e-12):
        raise ValueError("a triangle outside the solid-angle kernels' domain")


@dataclass(frozen=True)
class Threshold:
    """s0c with its bracket: every s0 <= lower left energy per cell above E_ZERO, every
    s0 >= upper relaxed to below it."""

    tiling: str
    cells: int
    lower: float
    upper: float
    steps: int
    evaluations: int
    #: (least, largest) shape index P/sqrt(A) of the cells of each number of sides, relaxed
    #: at the lower end (just below the threshold; at and above it every cell has P/sqrt(A)
    #: = s0)
    shape_by_sides: dict

    @property
    def value(self) -> float:
        return 0.5 * (self.lower + self.upper)

    @property
    def error(self) -> float:
        return 0.5 * (self.upper - self.lower)


def threshold(tiling: Tiling, lower: float, upper: float, tol: float = 1e-4,
              r: float = 1.0, progress=None, backend: str = "auto") -> Threshold:
    """Bisection for s0c in [lower, upper] to half-width ``tol``; both ends are checked
    (lower incompatible, upper compatible), else a ValueError says which fails."""
    model = SphereModel(tiling, r, backend)
    stop = 1e-2 * E_ZERO * model.ncells

    def relax(s0, start=None):
        return model.relax(s0, start, maxiter=MAXITER, stop_below=stop)

    e_low, x_low = relax(lower)
    if e_low / model.ncells < E_ZERO:
        raise ValueError(f"{tiling.name}: s0 = {lower} is already compatible")
    # not from x_low: below the threshold a symmetric tiling relaxes to its symmetric state
    # (the regular dodecahedron), a critical point at every s0
    e_up, x_up = relax(upper)
    if e_up / model.ncells >= E_ZERO:
        raise ValueError(f"{tiling.name}: s0 = {upper} is not compatible "
                         f"(E/N = {e_up / model.ncells:.3g})")
    steps = 0
    while upper - lower > 2 * tol:
        mid = 0.5 * (lower + upper)
        e_mid, x_mid = relax(mid, x_up)
        steps += 1
        if e_mid / model.ncells < E_ZERO:
            upper, x_up = mid, x_mid
        else:
            lower, x_low = mid, x_mid
        if progress is not None:
            progress(f"{tiling.name}: s0c in [{lower:.6f}, {upper:.6f}]")
    area, perim, _, _ = model.geometry(x_low)
    shape = perim / np.sqrt(area)
    sides = tiling.sides
    by_sides = {int(k): (float(shape[sides == k].min()), float(shape[sides == k].max()))
                for k in sorted(set(sides.tolist()))}
    return Threshold(tiling.name, model.ncells, lower, upper, steps, model.evaluations,
                     by_sides)
