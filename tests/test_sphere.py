"""The vertex model on the sphere (simulation/): tilings, the energy's gradient, thresholds."""

from __future__ import annotations

import mpmath
import numpy as np
import pytest

import vmelastic as vm
from simulation.sphere import E_ZERO, SphereModel, threshold
from simulation.tilings import GOLDBERG, geodesic_points, goldberg, random_tiling


@pytest.mark.parametrize("t_number", sorted(GOLDBERG))
def test_goldberg_tilings_have_twelve_pentagons_and_close_up(t_number):
    tiling = goldberg(t_number)  # checks Euler's formula, degrees and edge pairing itself
    assert len(tiling.cells) == 10 * t_number + 2
    assert np.bincount(tiling.sides).tolist()[5:] == [12] + ([10 * (t_number - 1)]
                                                             if t_number > 1 else [])
    assert np.allclose(np.linalg.norm(tiling.vertices, axis=1), tiling.radius)


def test_a_bad_goldberg_index_or_tiling_size_is_refused():
    with pytest.raises(ValueError, match="T = 2"):
        goldberg(2)
    with pytest.raises(ValueError, match=r"\(h, k\) = \(0, 1\)"):
        geodesic_points(0, 1)
    with pytest.raises(ValueError, match="cells = 3"):
        random_tiling(3, 0)


def _mp_cell(vertices):
    """Area (spherical excess by the angles, law of cosines) and perimeter (acos of dot
    products) of a geodesic cell on the unit sphere, at 40 digits: formulas independent of
    the emitted chord and arctangent kernels."""
    with mpmath.workdps(40):
        u = [mpmath.matrix([mpmath.mpf(float(c)) for c in v]) for v in vertices]
        u = [w / mpmath.norm(w) for w in u]
        k = len(u)

        def side(i, j):
            return mpmath.acos(sum(u[i][m] * u[j][m] for m in range(3)))

        perimeter = sum(side(i, (i + 1) % k) for i in range(k))
        angles = 0
        for i in range(k):
            a, b = side(i, (i - 1) % k), side(i, (i + 1) % k)
            c = side((i - 1) % k, (i + 1) % k)
            angles += mpmath.acos((mpmath.cos(c) - mpmath.cos(a) * mpmath.cos(b))
                                  / (mpmath.sin(a) * mpmath.sin(b)))
        return angles - (k - 2) * mpmath.pi, perimeter


def test_cell_areas_and_perimeters_match_the_mpmath_geometry():
    tiling = random_tiling(50, 3)
    model = SphereModel(tiling)
    x = tiling.vertices.ravel()  # Voronoi cells are convex: the law of cosines gives angles
    area, perim, _, _ = model.geometry(x)
    pts = x.reshape(-1, 3)
    for c, ring in enumerate(tiling.cells):
        excess, length = _mp_cell(pts[ring])
        assert abs(area[c] - float(excess) * tiling.radius**2) <= 1e-13 * area[c]
        assert abs(perim[c] - float(length) * tiling.radius) <= 1e-13 * perim[c]
    assert abs(area.sum() - len(tiling.cells)) < 1e-10  # the cells cover the sphere


def test_gradient_matches_central_differences():
    model = SphereModel(goldberg(3), r=0.7)
    x = model.x0(jitter=0.05, seed=4)
    _, grad = model.energy_and_gradient(x, 3.9)
    rng = np.random.default_rng(1)
    for i in rng.choice(len(x), 12, replace=False):
        h = 1e-6 * model.radius
        up, down = x.copy(), x.copy()
        up[i] += h
        down[i] -= h
        fd = (model.energy_and_gradient(up, 3.9)[0] - model.energy_and_gradient(down, 3.9)[0])
        assert abs(grad[i] - fd / (2 * h)) <= 1e-7 * (1 + abs(grad[i]))
    # only the directions of the vertices count: the gradient has no radial part
    radial = np.einsum("ij,ij->i", grad.reshape(-1, 3), x.reshape(-1, 3))
    assert np.max(np.abs(radial)) <= 1e-12 * np.max(np.abs(grad)) * model.radius


def test_dodecahedron_threshold_is_the_regular_geodesic_pentagon():
    """N = 12: every cell a geodesic pentagon of area 1, whose perimeter is at least the
    regular one's (isoperimetry), which the regular dodecahedron attains."""
    exact = float(vm.sphere_geodesic_shape_index(12, n=5))
    found = threshold(goldberg(1), exact - 2e-3, exact + 2e-2, tol=2.5e-4)
    assert found.lower <= exact <= found.upper + 1e-6
    assert found.error <= 2.5e-4


@pytest.mark.parametrize("t_number", [3, 4])
def test_ordered_thresholds_are_set_by_the_pentagons(t_number):
    """N = 32, 42: s0c is the regular geodesic pentagon's shape index on that sphere, above
    the hexagon's: the hexagons take P = s0 > their own minimum."""
    tiling = goldberg(t_number)
    cells = len(tiling.cells)
    pentagon = float(vm.sphere_geodesic_shape_index(cells, n=5))
    hexagon = float(vm.sphere_geodesic_shape_index(cells, n=6))
    found = threshold(tiling, pentagon - 2e-3, pentagon + 2e-2, tol=1e-3)
    assert found.lower - 1e-6 <= pentagon <= found.upper + 1e-6
    assert found.upper < float(vm.isoperimetric_quotient(n=5))  # below the flat s0*(5)
    assert hexagon < found.lower


def test_a_disordered_tiling_is_incompatible_below_its_fewest_sided_cell():
    """Isoperimetry again: with every cell at A = 1, a cell of k sides has P at least the
    regular geodesic k-gon's, so s0c is at least that of the fewest-sided cell."""
    tiling = random_tiling(50, 0)
    cells, fewest = len(tiling.cells), int(tiling.sides.min())
    bound = float(vm.sphere_geodesic_shape_index(cells, n=fewest))
    # 1000 steps: the relaxed energy only comes down towards its minimum, about
    # (r/2) 0.01^2 per few-sided cell, far above E_ZERO
    energy, _ = SphereModel(tiling).relax(bound - 0.01, maxiter=1000)
    assert energy / cells > E_ZERO
