"""Periodic vertex-model tilings (hexagonal, square, triangular), relaxed over all vertex
positions.

Independent of derive/ and of the generated code: cells are the regular polygons of a tiling
in a periodic box (a rectangle, or any parallelogram: a sheared one); the energy is
sum_cells 1/2 (A - 1)^2 + r/2 (P - s0)^2 (units of A0 = 1); every vertex is free. scipy's
L-BFGS minimises it with the analytic gradient.

The moduli a mechanical test measures: ``simple_shear_response`` shears the box exactly
(Lees-Edwards, F = [[1, gamma], [0, 1]]) and relaxes every vertex (Newton on the analytic
Hessian), and reads the shear modulus from the relaxed energies, from the slope of the
virial stress (``virial_stress``) and from the Schur complement of the analytic Hessian
(``relaxed_elastic_tensors``, with the stress-response tensor B); ``dilation_bulk_modulus``
reads A d^2E/dA^2 from relaxed energies.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import minimize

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


# --- the measured shear modulus: exact simple shear of the box, every vertex relaxed -------
#
# Notation: a state is (x, lattice), x the vertices' representative positions (one row a
# vertex), lattice the 2 x 2 matrix whose columns are the box's periods; a cell's corners
# are p = x_v + lattice @ o (o its integer offset). Under a homogeneous deformation F of the
# state at fixed fractional coordinates every corner maps as p -> F p, so the energy is a
# sum of cell terms E_c(F p_c) and
#     sigma = (1/A_box) dE/dF F^T = (1/A_box) sum_cells sum_corners (dE_c/dp) (x) p,
# each cell's own virial (origin independent: a cell's corner gradients sum to zero). With
# the cell's area and perimeter gradients it is sum_cells [(A_c - 1) A_c I + r (P_c - s0)
# sum_edges L t (x) t] / A_box: the area pressure and the edges' tensions.


def _cell_terms(tiling, x, lattice, s0, r):
    """Per cell: corners p (unwrapped), area, perimeter, corner gradients of the energy and
    the corner Hessians (ncells, 2m, 2m; coordinates (x0, y0, x1, y1, ...))."""
    poly = tiling.polygons(x, lattice)
    nxt, prv = np.roll(poly, -1, axis=1), np.roll(poly, 1, axis=1)
    area = 0.5 * np.sum(poly[..., 0] * nxt[..., 1] - nxt[..., 0] * poly[..., 1], axis=1)
    edges = nxt - poly
    lengths = np.linalg.norm(edges, axis=2)
    perim = lengths.sum(axis=1)
    d_area = 0.5 * np.stack([nxt[..., 1] - prv[..., 1], prv[..., 0] - nxt[..., 0]], axis=2)
    unit = edges / lengths[..., None]
    d_perim = np.roll(unit, 1, axis=1) - unit
    grad = (area - 1)[:, None, None] * d_area + r * (perim - s0)[:, None, None] * d_perim
    nc, m = poly.shape[:2]
    ga, gp = d_area.reshape(nc, 2 * m), d_perim.reshape(nc, 2 * m)
    hess = ga[:, :, None] * ga[:, None, :] + r * gp[:, :, None] * gp[:, None, :]
    # d^2 A: the block (k, k+1) is [[0, 1/2], [-1/2, 0]], (k+1, k) its transpose
    d2a = np.zeros((2 * m, 2 * m))
    for k in range(m):
        j = (k + 1) % m
        d2a[2 * k, 2 * j + 1] += 0.5
        d2a[2 * k + 1, 2 * j] -= 0.5
    d2a = d2a + d2a.T
    hess += (area - 1)[:, None, None] * d2a
    # d^2 P: each edge (k, k+1) adds (I - t t^T)/L to the blocks (k, k) and (k+1, k+1) and
    # its negative to (k, k+1) and (k+1, k)
    proj = ((np.eye(2)[None, None] - unit[..., :, None] * unit[..., None, :])
            / lengths[..., None, None])
    d2p = np.zeros((nc, 2 * m, 2 * m))
    for k in range(m):
        j = (k + 1) % m
        for a, b, sign in ((k, k, 1), (j, j, 1), (k, j, -1), (j, k, -1)):
            d2p[:, 2 * a:2 * a + 2, 2 * b:2 * b + 2] += sign * proj[:, k]
    hess += (r * (perim - s0))[:, None, None] * d2p
    return poly, area, perim, grad, hess


def virial_stress(tiling, x, lattice, s0, r) -> np.ndarray:
    """The Cauchy stress of the periodic state (x, lattice): (1/A_box) sum over cells of the
    cells' own virials sum_corners (dE_c/dp) (x) p (see the note above)."""
    poly, _, _, grad, _ = _cell_terms(tiling, x, lattice, s0, r)
    return np.einsum("cki,ckj->ij", grad, poly) / abs(np.linalg.det(lattice))


def edge_stress(tiling, x, lattice, s0, r) -> np.ndarray:
    """The same stress written as area pressure plus edge tensions: (1/A_box) sum_cells
    [(A_c - 1) A_c I + r (P_c - s0) sum_edges L t (x) t] (a cross-check of virial_stress)."""
    poly = tiling.polygons(x, lattice)
    edges = np.roll(poly, -1, axis=1) - poly
    area = 0.5 * np.sum(poly[..., 0] * np.roll(poly, -1, axis=1)[..., 1]
                        - np.roll(poly, -1, axis=1)[..., 0] * poly[..., 1], axis=1)
    lengths = np.linalg.norm(edges, axis=2)
    perim = lengths.sum(axis=1)
    tension = np.einsum("c,cki,ckj->ij", r * (perim - s0), edges, edges / lengths[..., None])
    return (np.sum((area - 1) * area) * np.eye(2) + tension) / abs(np.linalg.det(lattice))


def _assemble(tiling, hess_cell):
    """The vertices' Hessian from the cells' corner Hessians."""
    nv = len(tiling.x0)
    idx = np.stack([2 * tiling.cells, 2 * tiling.cells + 1], axis=2).reshape(tiling.ncells, -1)
    k = np.zeros((2 * nv, 2 * nv))
    np.add.at(k, (idx[:, :, None], idx[:, None, :]), hess_cell)
    return k


def vertex_hessian(tiling, x, lattice, s0, r) -> np.ndarray:
    """d^2 E/dx dx over the vertices' coordinates (x0, y0, x1, ...), analytic."""
    return _assemble(tiling, _cell_terms(tiling, x, lattice, s0, r)[4])


def relax_vertices(tiling, x, lattice, s0, r, gtol=1e-12, maxiter=200):
    """Every vertex relaxed in the fixed box, until the largest gradient component is below
    gtol: Newton steps on the analytic gradient and Hessian K with a backtracking line
    search. The step is -V |Lambda|^+ V^T g over K's eigenpairs (the pseudo-inverse: K's null
    directions, the translations and any floppy modes, are not moved along; |Lambda|: the
    round-off negative eigenvalues of a floppy state do not turn the step uphill). From a
    saddle (an eigenvalue below -1e-4 times the largest, such as the regular tiling
    compressed past eps*), or when the line search stalls, scipy's L-BFGS first, once.
    Returns (x, energy, the largest gradient component)."""
    def fun(flat):
        e, g, _, _ = tiling.energy_and_gradient(flat, lattice, s0, r)
        return e, g

    def lbfgs(flat):
        res = minimize(fun, flat, jac=True, method="L-BFGS-B",
                       options={"gtol": 1e-10, "ftol": 1e-16, "maxiter": 20000, "maxcor": 30})
        return res.x

    flat = np.asarray(x, dtype=float).ravel()
    e, g = fun(flat)
    used_lbfgs = False
    for _ in range(maxiter):
        if np.max(np.abs(g)) < gtol:
            break
        lam, vec = np.linalg.eigh(vertex_hessian(tiling, flat.reshape(-1, 2), lattice, s0, r))
        if lam[0] < -1e-4 * lam[-1] and not used_lbfgs:
            flat, used_lbfgs = lbfgs(flat), True
            e, g = fun(flat)
            continue
        keep = np.abs(lam) > 1e-10 * lam[-1]
        step = -vec[:, keep] @ ((vec[:, keep].T @ g) / np.abs(lam[keep]))
        t = 1.0
        while t > 1e-8:
            e_new, g_new = fun(flat + t * step)
            if e_new <= e + 1e-15 * abs(e) or np.max(np.abs(g_new)) < np.max(np.abs(g)):
                break
            t /= 2
        if t <= 1e-8 and not used_lbfgs:  # Newton stalled
            flat, used_lbfgs = lbfgs(flat), True
            e, g = fun(flat)
            continue
        flat, e, g = flat + t * step, e_new, g_new
    return flat.reshape(-1, 2), e, float(np.max(np.abs(g)))


def relaxed_elastic_tensors(tiling, x, lattice, s0, r, rcond=1e-9):
    """About a relaxed state (x, lattice): the energy Hessian in the box's deformation F (at
    F = I, the vertices relaxed: the Schur complement E_FF - E_Fu K^+ E_uF, K the vertices'
    Hessian, E_Fu the F derivative of their forces, all analytic), per unit box area, as a
    4 x 4 matrix over F's entries (xx, xy, yx, yy); the Cauchy stress; and the stress-response
    tensor B (Voigt: sigma = (s_xx, s_yy, s_xy), e = (e_xx, e_yy, g_xy)) from

        d sigma_ij/d H_kl = C_ijkl + sigma_il delta_jk - sigma_ij delta_kl,

    (sigma = P F^T/det F, P = dE/dF/A_box, differentiated at F = I). Returns a dict: C, B,
    their affine parts C_affine = E_FF/A_box and B_affine (every vertex following F), the
    stress, K's eigenvalues, and null_coupling: the largest push of the box's deformation
    along K's null directions over the largest push (~1e-16 where the Schur complement is
    the relaxed response)."""
    poly, _, _, _, hess = _cell_terms(tiling, x, lattice, s0, r)
    area = abs(np.linalg.det(lattice))
    nc, m = poly.shape[:2]
    k = _assemble(tiling, hess)
    # a corner p = F (x_v + lattice o): dp_a/dF_ij = delta_ai p_j, and p is linear in F
    # E_FF[ij, kl] = sum_c sum_{p,q} h[(p,i),(q,k)] p_j q_l
    h5 = hess.reshape(nc, m, 2, m, 2)
    e_ff = np.einsum("cpiqk,cpj,cql->ijkl", h5, poly, poly).reshape(4, 4)
    # E_uF[(v, a), ij] = sum_c sum_{corners p of v} sum_q h[(p,a),(q,i)] q_j
    cross = np.einsum("cpaqi,cqj->cpaij", h5, poly).reshape(nc, m * 2, 4)
    idx = np.stack([2 * tiling.cells, 2 * tiling.cells + 1], axis=2).reshape(nc, -1)
    e_uf = np.zeros((k.shape[0], 4))
    np.add.at(e_uf, idx, cross)
    c = (e_ff - e_uf.T @ np.linalg.pinv(k, rcond=rcond, hermitian=True) @ e_uf) / area
    # the pseudo-inverse is the relaxation only if the box's deformation does not push along
    # K's null directions (the translations; on the floppy branch also the floppy modes)
    lam, vec = np.linalg.eigh(k)
    null = vec[:, np.abs(lam) <= rcond * np.max(np.abs(lam))]
    coupling = np.max(np.abs(null.T @ e_uf), initial=0.0) / np.max(np.abs(e_uf))
    sigma = virial_stress(tiling, x, lattice, s0, r)
    return {"C": c, "C_affine": e_ff / area, "B": stress_response(c, sigma),
            "B_affine": stress_response(e_ff / area, sigma), "stress": sigma,
            "hessian_eigenvalues": lam, "null_coupling": coupling}


def stress_response(c, sigma) -> np.ndarray:
    """The Voigt stress-response tensor B (sigma = (s_xx, s_yy, s_xy), e = (e_xx, e_yy,
    g_xy), H = [[e_xx, g/2], [g/2, e_yy]]) of the energy Hessian per area C (4 x 4 over F's
    entries xx, xy, yx, yy) at the stress sigma: d sigma_ij/dH_kl = C_ijkl + sigma_il
    delta_jk - sigma_ij delta_kl."""
    delta = np.eye(2)
    dsig = (np.asarray(c).reshape(2, 2, 2, 2) + np.einsum("il,jk->ijkl", sigma, delta)
            - np.einsum("ij,kl->ijkl", sigma, delta))
    b = np.empty((3, 3))
    for a, (i, j) in enumerate([(0, 0), (1, 1), (0, 1)]):
        b[a, 0] = dsig[i, j, 0, 0]
        b[a, 1] = dsig[i, j, 1, 1]
        b[a, 2] = 0.5 * (dsig[i, j, 0, 1] + dsig[i, j, 1, 0])
    return b


def _fit_derivative(steps, values, order):
    """The order-th derivative at 0 of the polynomial through (steps, values): interpolating
    up to seven points, least squares of degree 6 beyond."""
    steps = np.asarray(steps, dtype=float)
    scale = np.max(np.abs(steps))
    deg = min(len(steps) - 1, 6)
    coef = np.polynomial.polynomial.polyfit(steps / scale, np.asarray(values), deg)
    return coef[order] * math.factorial(order) / scale**order


#: seven shears, step 0.005: the degree-6 interpolation's truncation and the relaxations'
#: rounding both stay near 1e-11 relative for the rigid honeycomb (measured)
GAMMAS = (-0.015, -0.01, -0.005, 0.0, 0.005, 0.01, 0.015)


def simple_shear_response(tiling, size, s0, r, shape=None, gammas=GAMMAS, noise=0.0, seed=0,
                          gtol=1e-12) -> dict:
    """The simple-shear modulus of the periodic tiling, measured three ways.

    The state: every cell the regular polygon of area size^2, the whole tiling (vertices and
    box) deformed by ``shape`` (a 2 x 2 matrix of determinant 1, such as the mean-field tilt
    [[1, tan theta], [0, 1]]; default I), then every vertex relaxed (relax_vertices; with
    ``noise`` > 0, from positions perturbed by noise * size * a Gaussian, to leave a
    stationary state that is not a minimum). For each gamma the box's periods and the relaxed
    vertices are mapped by F = [[1, gamma], [0, 1]] (Lees-Edwards) and every vertex relaxed
    again to gtol. Reads:

    - energy: d^2E/dgamma^2/A_box of the relaxed energies (the polynomial through them);
    - virial: d sigma_xy/dgamma of the relaxed states' virial stress (virial_stress);
    - hessian: C_xyxy of relaxed_elastic_tensors at gamma = 0 (the Schur complement over the
      vertices; an exact simple shear is linear in F, so no stress correction enters), and
      hessian_b33, the stress response B33 (equal to it when the stress is hydrostatic);
      affine, the same with every vertex following F (the single cell's simple shear).

    Also the stress at gamma = 0, its isotropic part, the bulk modulus (B11 + B22 + 2 B12)/4
    of the relaxed stress response, the energies, stresses and gradient residuals per gamma,
    the eigenvalues of the vertices' Hessian and the null coupling of
    relaxed_elastic_tensors."""
    shape = np.eye(2) if shape is None else np.asarray(shape, dtype=float)
    lattice0 = size * shape @ np.diag(tiling.box0)
    x = size * tiling.x0 @ shape.T
    if noise:
        x = x + noise * size * np.random.default_rng(seed).standard_normal(x.shape)
    x0, e0, res0 = relax_vertices(tiling, x, lattice0, s0, r, gtol=gtol)
    area = abs(np.linalg.det(lattice0))
    energies, stresses, residuals = [], [], []
    for gamma in gammas:
        f = np.array([[1.0, gamma], [0.0, 1.0]])
        lattice = f @ lattice0
        if gamma == 0:
            xg, eg, resg = x0, e0, res0
        else:
            xg, eg, resg = relax_vertices(tiling, x0 @ f.T, lattice, s0, r, gtol=gtol)
        energies.append(eg)
        stresses.append(virial_stress(tiling, xg, lattice, s0, r))
        residuals.append(resg)
    t = relaxed_elastic_tensors(tiling, x0, lattice0, s0, r)
    c, b, sigma = t["C"], t["B"], t["stress"]
    sxy = [s[0, 1] for s in stresses]
    return {"energy": _fit_derivative(gammas, energies, 2) / area,
            "virial": _fit_derivative(gammas, sxy, 1),
            "hessian": c[1, 1], "hessian_b33": b[2, 2], "affine": t["C_affine"][1, 1],
            "C": c, "B": b, "C_affine": t["C_affine"], "B_affine": t["B_affine"],
            "stress": sigma, "isotropic_stress": 0.5 * np.trace(sigma),
            "bulk": 0.25 * (b[0, 0] + b[1, 1] + b[0, 1] + b[1, 0]),
            "energies": np.array(energies), "stresses": np.array(stresses),
            "residuals": np.array(residuals), "hessian_eigenvalues": t["hessian_eigenvalues"],
            "null_coupling": t["null_coupling"],
            "x": x0, "lattice": lattice0, "energy_per_cell": e0 / tiling.ncells}


def dilation_bulk_modulus(tiling, size, s0, r, shape=None, steps=(-2e-3, -1e-3, 0.0, 1e-3, 2e-3),
                          noise=0.0, seed=0, gtol=1e-12) -> float:
    """A d^2E/dA^2 of the relaxed energy under isotropic dilation of the box (the state as in
    simple_shear_response; the box and the relaxed vertices scaled by sqrt(1 + step) in
    turn, every vertex relaxed again): the bulk modulus read from energies alone."""
    shape = np.eye(2) if shape is None else np.asarray(shape, dtype=float)
    lattice0 = size * shape @ np.diag(tiling.box0)
    x = size * tiling.x0 @ shape.T
    if noise:
        x = x + noise * size * np.random.default_rng(seed).standard_normal(x.shape)
    x0, _, _ = relax_vertices(tiling, x, lattice0, s0, r, gtol=gtol)
    area = abs(np.linalg.det(lattice0))
    energies = []
    for step in steps:
        k = np.sqrt(1 + step)
        energies.append(relax_vertices(tiling, k * x0, k * lattice0, s0, r, gtol=gtol)[1])
    # E as a function of A = area (1 + step): A d^2E/dA^2 = (1/area) d^2E/dstep^2 at 0
    return _fit_derivative(steps, energies, 2) / area
