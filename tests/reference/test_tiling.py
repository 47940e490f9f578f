"""The mean-field cell against relaxed periodic tilings (reference/tiling.py, all vertices
free): the hexagonal one (8 cells) throughout, the square and triangular ones for the elastic
tensor.

Where the single-cell affine picture is exact: for isotropic dilation of the ordered
hexagonal tiling the relaxed energy per cell equals the mean-field minimised energy on both
sides of eps*. The reason is geometric, not affine: at fixed cell area the regular hexagon
has the least perimeter (so above eps* the regular tiling is optimal), and below eps* any
perimeter >= that minimum is reachable at equal areas (so the perimeter term vanishes, as
the tilt achieves in the mean field). Where it is not: the relaxed floppy cells are not the
mean field's uniformly sheared hexagon (a uniform shear is incompatible with the fixed box);
the tests compare energies, moduli and eps*, never shapes.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

import vmelastic as vm
from reference.tiling import HexTiling


@pytest.fixture(scope="module")
def tiling():
    t = HexTiling(2, 2)
    assert t.ncells == 8
    return t


@pytest.mark.parametrize("s0,r", [(3.6, 10.0), (3.3, 1.0)])
def test_relaxed_tiling_ground_state_size_is_the_mean_field_root(tiling, s0, r):
    res = minimize_scalar(lambda k: tiling.relax(k, s0, r, noise=0.0, restarts=1)[0],
                          bounds=(0.8, 1.05), method="bounded", options={"xatol": 1e-10})
    assert res.x == pytest.approx(vm.ground_state_size(s0, r), abs=1e-7)


@pytest.mark.parametrize("s0,r", [(3.6, 10.0), (3.9, 2.0)])
def test_relaxed_tiling_energy_is_the_minimised_mean_field_energy(tiling, s0, r):
    ell = vm.ground_state_size(s0, r)
    estar = vm.critical_strain(s0, r)
    for eps in (estar - 0.05, estar - 0.005, estar + 0.005, estar + 0.05):
        e = tiling.relax(ell * (1 + eps), s0, r, restarts=3)[0]
        assert e == pytest.approx(vm.minimised_energy(eps, s0, r), rel=1e-10, abs=1e-14)


@pytest.mark.parametrize("s0,r", [(3.6, 10.0), (3.9, 2.0)])
def test_relaxed_tiling_bulk_modulus_on_both_sides_of_eps_star(tiling, s0, r):
    ell = vm.ground_state_size(s0, r)
    estar = vm.critical_strain(s0, r)
    h = 1e-4
    for eps in (estar - 0.02, estar + 0.02):
        e = [tiling.relax(ell * (1 + eps + k * h), s0, r, restarts=3)[0] for k in (-1, 0, 1)]
        k_fd = (e[0] - 2 * e[1] + e[2]) / h**2 / (2 * ell**2)
        assert k_fd == pytest.approx(vm.bulk_modulus(eps, s0, r), rel=1e-5)


def test_relaxed_tiling_loses_perimeter_tension_exactly_at_eps_star(tiling):
    s0, r = 3.6, 10.0
    ell = vm.ground_state_size(s0, r)

    def tension(eps):
        _, _, perim, _ = tiling.relax(ell * (1 + eps), s0, r, restarts=3)
        return np.max(np.abs(perim - s0))

    lo, hi = -0.05, 0.05  # tension-free below eps*, tense above
    for _ in range(30):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if tension(mid) < 1e-7 else (lo, mid)
    assert (lo + hi) / 2 == pytest.approx(vm.critical_strain(s0, r), abs=1e-6)


def test_regular_tiling_is_a_saddle_in_the_compatible_regime(tiling):
    s0, r = 3.9, 2.0
    stuck = tiling.relax(1.0, s0, r, noise=0.0, restarts=1)[0]
    assert stuck == pytest.approx(r / 2 * (vm.isoperimetric_quotient(6) - s0) ** 2, rel=1e-9)
    relaxed = tiling.relax(1.0, s0, r, restarts=3)[0]
    assert relaxed < 1e-14  # perturbed restarts find the tension-free, unit-area shapes


# --- the moduli of the tiling: affine and with the vertices relaxed ----------------------
#
# Measured as a mechanical test does, independently of the derivation: the affine response
# by central differences of the tiling's virial stress (from its vertex forces) under an
# incremental strain that moves every vertex affinely; the relaxed one by exact simple shear
# of the periodic box with every vertex relaxed (reference.tiling.simple_shear_response: the
# energy's second derivative, the virial stress's slope and the Schur complement of the
# vertices' Hessian).

STRAINS = (np.array([[1.0, 0.0], [0.0, 0.0]]), np.array([[0.0, 0.0], [0.0, 1.0]]),
           np.array([[0.0, 0.5], [0.5, 0.0]]))


def _affine_response(tiling, size, s0, r, shape=None, h=1e-6):
    """The stress-response tensor (Voigt) of the tiling with every vertex following the
    increment: d sigma/d e by central differences of its virial stress."""
    from reference.tiling import virial_stress

    shape = np.eye(2) if shape is None else np.asarray(shape, dtype=float)
    lattice0 = size * shape @ np.diag(tiling.box0)
    x0 = size * tiling.x0 @ shape.T
    b = np.empty((3, 3))
    for k, strain in enumerate(STRAINS):
        sig = []
        for sign in (1, -1):
            f = np.eye(2) + sign * h * strain
            st = virial_stress(tiling, x0 @ f.T, f @ lattice0, s0, r)
            sig.append(np.array([st[0, 0], st[1, 1], st[0, 1]]))
        b[:, k] = (sig[0] - sig[1]) / (2 * h)
    return b


@pytest.mark.parametrize("s0,r,eps", [(3.6, 1.0, 0.05), (3.6, 10.0, 0.02), (3.9, 10.0, 0.1)])
def test_the_tilings_affine_response_is_the_mean_field_cells(tiling, s0, r, eps):
    """On the rigid branch every cell of the tiling is the mean-field cell, and an affine
    deformation deforms each alike: the tiling's measured affine moduli are the derived
    ones."""
    assert eps > vm.critical_strain(s0, r)
    b = _affine_response(tiling, (1 + eps) * vm.ground_state_size(s0, r), s0, r)
    scale = abs(vm.tensor_bulk_modulus(eps, s0, r))
    assert (b[0, 0] + b[1, 1] + 2 * b[0, 1]) / 4 == pytest.approx(
        vm.tensor_bulk_modulus(eps, s0, r), abs=1e-7 * scale)
    assert (b[0, 0] + b[1, 1] - 2 * b[0, 1]) / 4 == pytest.approx(
        vm.shear_modulus(eps, s0, r), abs=1e-7 * scale)
    assert b[2, 2] == pytest.approx(vm.diagonal_shear_modulus(eps, s0, r), abs=1e-7 * scale)
    assert 1 / np.linalg.inv(b)[0, 0] == pytest.approx(vm.youngs_modulus(eps, s0, r),
                                                       abs=1e-7 * scale)


def _assert_derived_non_affine(tissue, eps, s0, r, scale, compliance=True):
    """The relaxed supercell's shear modulus, read three ways, is the derived non-affine one;
    its stress response is isotropic, with the derived bulk modulus and, with
    ``compliance``, Young's modulus and Poisson's ratio."""
    mu = vm.nonaffine_shear_modulus(eps, s0, r)
    for reading in ("energy", "virial", "hessian", "hessian_b33"):
        assert tissue[reading] == pytest.approx(mu, abs=1e-6 * scale), reading
    b = tissue["B"]
    assert (b[0, 0] + b[1, 1] - 2 * b[0, 1]) / 4 == pytest.approx(mu, abs=1e-6 * scale)
    assert tissue["bulk"] == pytest.approx(vm.nonaffine_bulk_modulus(eps, s0, r),
                                           abs=1e-6 * scale)
    if compliance:
        inverse = np.linalg.inv(b)
        assert 1 / inverse[0, 0] == pytest.approx(vm.nonaffine_youngs_modulus(eps, s0, r),
                                                  abs=1e-6 * scale)
        assert -inverse[0, 1] / inverse[0, 0] == pytest.approx(
            vm.nonaffine_poissons_ratio(eps, s0, r), abs=1e-5)


@pytest.mark.parametrize("s0,r,eps", [(3.6, 1.0, 0.05), (3.6, 10.0, 0.02), (3.0, 1.0, 0.0),
                                      (3.9, 10.0, 0.1)])
def test_the_tilings_relaxed_shear_modulus_is_the_derived_non_affine_one(s0, r, eps):
    """Every vertex of an 18-cell supercell relaxed under exact simple shear of its box: the
    shear modulus from the energy, from the virial stress's slope and from the Schur
    complement is the derived one, r D s0*/4 (positive under tension: a dilated tiling is
    stiffer, not unstable), so no mode of a longer period softens it further."""
    from reference.tiling import simple_shear_response

    assert eps >= vm.critical_strain(s0, r)
    tissue = simple_shear_response(HexTiling(3, 3), (1 + eps) * vm.ground_state_size(s0, r),
                                   s0, r)
    scale = abs(vm.tensor_bulk_modulus(eps, s0, r)) + abs(vm.shear_modulus(eps, s0, r))
    _assert_derived_non_affine(tissue, eps, s0, r, scale)
    assert tissue["virial"] > 0
    assert tissue["isotropic_stress"] == pytest.approx(vm.isotropic_stress(eps, s0, r),
                                                       abs=1e-9 * scale)


@pytest.mark.parametrize("s0,r,eps", [(3.9, 10.0, -0.05), (3.6, 1.0, -0.1), (3.9, 1.0, 0.0)])
def test_about_the_tilted_state_the_tiling_is_the_mean_field_cell_and_loses_its_shear(
        tiling, s0, r, eps):
    """Below eps*: the supercell deformed by the mean-field tilt F_theta*. Affine, it has the
    mean-field cell's anisotropic moduli; relaxed (exact simple shear, every vertex free),
    no shear stiffness at all and the area term's bulk modulus a."""
    from reference.tiling import simple_shear_response

    assert eps < vm.critical_strain(s0, r)
    shape = np.array([[1.0, np.tan(vm.minimising_tilt(eps, s0, r))], [0.0, 1.0]])
    size = (1 + eps) * vm.ground_state_size(s0, r)
    b = _affine_response(tiling, size, s0, r, shape=shape)
    scale = abs(vm.tensor_bulk_modulus(eps, s0, r)) + abs(vm.stiffest_shear_modulus(eps, s0, r))
    assert (b[0, 0] + b[1, 1] + 2 * b[0, 1]) / 4 == pytest.approx(
        vm.tensor_bulk_modulus(eps, s0, r), abs=1e-7 * scale)
    assert (b[0, 0] + b[1, 1] - 2 * b[0, 1]) / 4 == pytest.approx(
        vm.shear_modulus(eps, s0, r), abs=1e-7 * scale)
    assert b[2, 2] == pytest.approx(vm.diagonal_shear_modulus(eps, s0, r), abs=1e-7 * scale)
    tissue = simple_shear_response(HexTiling(3, 3), size, s0, r, shape=shape)
    _assert_derived_non_affine(tissue, eps, s0, r, scale, compliance=False)


@pytest.mark.parametrize("kind,sides", [("square", 4), ("triangle", 3)])
@pytest.mark.parametrize("s0,r,eps", [(3.6, 1.0, 0.05), (3.0, 1.0, 0.0), (3.9, 10.0, 0.1)])
def test_square_and_triangular_tilings_have_no_softening_internal_mode(kind, sides, s0, r,
                                                                     eps):
    """One vertex per primitive cell (and one or two cells): no internal mode of the primitive
    cell, and none of a 4 x 4 supercell (16 vertices; 32 triangles) softens the response
    either: relaxed = affine = the mean-field cell's, the vertex-built polygon's measured
    moduli at 40 digits (rigid branch; the square's two shear moduli differ, the triangle's
    response is isotropic)."""
    import mpmath

    from reference import polygon as exact
    from reference.tiling import SquareTiling, TriangleTiling, relaxed_elastic_tensors

    assert eps >= vm.critical_strain(s0, r, n=sides)
    tiling = SquareTiling(4, 4) if kind == "square" else TriangleTiling(4, 4)
    size = (1 + eps) * vm.ground_state_size(s0, r, n=sides)
    affine = _affine_response(tiling, size, s0, r)
    relaxed = relaxed_elastic_tensors(tiling, size * tiling.x0, size * np.diag(tiling.box0),
                                      s0, r)["B"]
    with mpmath.workdps(40):
        c = exact.stress_moduli(eps, s0, r, sides, mpmath.pi / 2, alphas=())["B"]
        c = np.array([[float(v) for v in row] for row in c])
    scale = np.abs(c).max()
    assert np.allclose(affine, c, rtol=0, atol=2e-6 * scale)
    assert np.allclose(relaxed, affine, rtol=0, atol=2e-6 * scale)
    if kind == "square":
        assert (affine[0, 0] + affine[1, 1] - 2 * affine[0, 1]) / 4 == pytest.approx(
            vm.shear_modulus(eps, s0, r, n=4), abs=2e-6 * scale)
        assert affine[2, 2] == pytest.approx(vm.diagonal_shear_modulus(eps, s0, r, n=4),
                                             abs=2e-6 * scale)
