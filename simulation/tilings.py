"""Tilings of the sphere by N cells, as vertex positions and cells (vertex cycles).

* Goldberg polyhedra GP(h, k): 12 pentagons and 10(T - 1) hexagons, T = h^2 + h k + k^2,
  N = 10 T + 2 cells (T = 1 is the dodecahedron), built as the spherical Voronoi tiling of
  the vertices of the geodesic icosahedron {3,5+}_(h,k) (its Delaunay triangulation is the
  subdivided icosahedron, so its Voronoi cells are the Goldberg polyhedron's faces);
* disordered tilings: the spherical Voronoi tiling of N random points (uniform on the
  sphere, a seeded generator), which has cells of 3 to about 9 sides.

Every tiling is returned on the sphere of radius sqrt(N/(4 pi)) (cells of unit mean area),
cells counter-clockwise seen from outside, every vertex shared by three cells.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import SphericalVoronoi

#: the T = h^2 + h k + k^2 of the ordered tilings, with one (h, k) each (k = 0: class I,
#: h = k: class II, else the chiral class III)
GOLDBERG = {1: (1, 0), 3: (1, 1), 4: (2, 0), 7: (2, 1), 9: (3, 0), 12: (2, 2), 16: (4, 0),
            25: (5, 0), 36: (6, 0), 49: (7, 0), 64: (8, 0), 81: (9, 0), 100: (10, 0)}


@dataclass(frozen=True)
class Tiling:
    """Vertices (V, 3) on the sphere of radius ``radius``; ``cells`` a tuple of vertex-index
    arrays, each counter-clockwise seen from outside; ``name`` says how it was built."""

    vertices: np.ndarray
    cells: tuple[np.ndarray, ...]
    radius: float
    name: str

    @property
    def sides(self) -> np.ndarray:
        return np.array([len(c) for c in self.cells])

    def check(self) -> None:
        """Euler's formula, three cells at each vertex, every edge in two cells once each
        way (a closed, consistently oriented surface)."""
        v, f = len(self.vertices), len(self.cells)
        half = [(int(c[i]), int(c[(i + 1) % len(c)])) for c in self.cells for i in range(len(c))]
        e = len(half) // 2
        if v - e + f != 2:
            raise ValueError(f"{self.name}: V - E + F = {v - e + f}, not 2")
        if len(set(half)) != len(half) or set(half) != {(b, a) for a, b in half}:
            raise ValueError(f"{self.name}: edges are not shared by two cells once each way")
        degree = np.bincount(np.concatenate(self.cells), minlength=v)
        if not np.all(degree == 3):
            raise ValueError(f"{self.name}: vertex degrees {sorted(set(degree.tolist()))}")


def _icosahedron() -> tuple[np.ndarray, list[tuple[int, int, int]]]:
    g = (1 + np.sqrt(5)) / 2
    pts = np.array([(-1, g, 0), (1, g, 0), (-1, -g, 0), (1, -g, 0), (0, -1, g), (0, 1, g),
                    (0, -1, -g), (0, 1, -g), (g, 0, -1), (g, 0, 1), (-g, 0, -1), (-g, 0, 1)],
                   float)
    pts /= np.linalg.norm(pts, axis=1)[:, None]
    # the 20 faces: triples of mutually nearest vertices
    d = np.linalg.norm(pts[:, None] - pts[None], axis=2)
    edge = d[d > 1e-9].min()
    near = np.abs(d - edge) < 1e-9
    faces = [(i, j, k) for i in range(12) for j in range(i + 1, 12) for k in range(j + 1, 12)
             if near[i, j] and near[j, k] and near[i, k]]
    assert len(faces) == 20
    # counter-clockwise seen from outside: a chiral (h, k) lattice must turn the same way
    # on every face for the points on the shared edges to match
    faces = [(i, j, k) if np.cross(pts[j] - pts[i], pts[k] - pts[i]) @ pts[i] > 0
             else (i, k, j) for i, j, k in faces]
    return pts, faces


def geodesic_points(h: int, k: int) -> np.ndarray:
    """The 10 T + 2 vertices of the geodesic icosahedron {3,5+}_(h,k), unit vectors: the
    points of the triangular lattice inside each face's (h, k) master triangle, mapped
    linearly onto the face and projected onto the sphere."""
    if h < 1 or k < 0:
        raise ValueError(f"(h, k) = ({h}, {k}): need h >= 1 and k >= 0")
    pts, faces = _icosahedron()
    e1, e2 = np.array([1.0, 0.0]), np.array([0.5, np.sqrt(3) / 2])
    p1 = h * e1 + k * e2
    rot = np.array([[0.5, -np.sqrt(3) / 2], [np.sqrt(3) / 2, 0.5]])
    p2 = rot @ p1
    basis = np.column_stack([p1, p2])
    span = h + k
    lattice = np.array([i * e1 + j * e2 for i in range(-span, 2 * span + 1)
                        for j in range(-span, 2 * span + 1)])
    bary = np.linalg.solve(basis, lattice.T).T  # coordinates along (p1, p2)
    inside = (bary[:, 0] >= -1e-9) & (bary[:, 1] >= -1e-9) & (bary.sum(axis=1) <= 1 + 1e-9)
    out = []
    for a, b, c in faces:
        for s, t in bary[inside]:
            q = (1 - s - t) * pts[a] + s * pts[b] + t * pts[c]
            out.append(q / np.linalg.norm(q))
    out = np.array(out)
    # the points on shared edges and corners come from several faces: keep one of each
    _, keep = np.unique(np.round(out, 9), axis=0, return_index=True)
    result = out[np.sort(keep)]
    t_number = h * h + h * k + k * k
    if len(result) != 10 * t_number + 2:
        raise AssertionError(f"GP({h},{k}): {len(result)} points, not {10 * t_number + 2}")
    return result


def voronoi_tiling(points: np.ndarray, name: str) -> Tiling:
    """The spherical Voronoi tiling of the unit vectors ``points``, scaled to unit mean cell
    area; its vertices are the circumcentres of the Delaunay triangles."""
    cells_n = len(points)
    radius = float(np.sqrt(cells_n / (4 * np.pi)))
    sv = SphericalVoronoi(points, radius=1.0, center=np.zeros(3))
    sv.sort_vertices_of_regions()
    cells = []
    for i, region in enumerate(sv.regions):
        ring = np.array(region)
        # counter-clockwise seen from outside: (v1 - v0) x (v2 - v0) along the generator
        v = sv.vertices[ring]
        normal = np.cross(v[1] - v[0], v[2] - v[0])
        if normal @ points[i] < 0:
            ring = ring[::-1]
        cells.append(ring)
    # merge vertices closer than the Voronoi construction's rounding (degenerate points)
    tiling = Tiling(sv.vertices * radius, tuple(cells), radius, name)
    tiling.check()
    return tiling


def goldberg(t_number: int) -> Tiling:
    """The Goldberg polyhedron of the given T (a key of GOLDBERG): N = 10 T + 2 cells."""
    if t_number not in GOLDBERG:
        raise ValueError(f"T = {t_number}: known T are {sorted(GOLDBERG)}")
    h, k = GOLDBERG[t_number]
    tiling = voronoi_tiling(geodesic_points(h, k), f"GP({h},{k}), N = {10 * t_number + 2}")
    sides = tiling.sides
    if (sides == 5).sum() != 12 or not np.all((sides == 5) | (sides == 6)):
        raise AssertionError(f"{tiling.name}: sides {np.bincount(sides)}")
    return tiling


def random_tiling(cells: int, seed: int) -> Tiling:
    """The spherical Voronoi tiling of ``cells`` uniform random points (numpy's default
    generator with ``seed``)."""
    if cells < 4:
        raise ValueError(f"cells = {cells}: need at least 4")
    rng = np.random.default_rng(seed)
    pts = rng.normal(size=(cells, 3))
    pts /= np.linalg.norm(pts, axis=1)[:, None]
    return voronoi_tiling(pts, f"Voronoi, N = {cells}, seed {seed}")
