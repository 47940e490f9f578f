"""The moduli a mechanical test measures, in the independent references: identities that a
correct stress-response modulus satisfies, checked at 40 digits on the vertex-built polygon
(reference.polygon.stress_moduli) and, in floats, on the relaxed periodic honeycomb
(reference.tiling.simple_shear_response). Nothing here reads the derived package.

For a state under hydrostatic pre-stress the shear modulus read from the stress response
(B33), from an exact simple shear (d^2E/dg^2/A) and from an exact pure shear along any axis
(d^2E/dg^2/(4A)) are one number when the state is isotropic; the bulk modulus of the stress
response is A d^2E/dA^2; the tilted (floppy) cell has a zero-cost shear axis."""

from __future__ import annotations

import mpmath
import numpy as np
import pytest

from reference import polygon as exact
from reference.tiling import (
    GAMMAS,
    HexTiling,
    dilation_bulk_modulus,
    edge_stress,
    simple_shear_response,
    vertex_hessian,
    virial_stress,
)

DIGITS = 40
TOL = mpmath.mpf(10) ** -32  # relative: 40 digits carried, numerical derivatives lose a few


def _moduli(eps, s0, r, sides=6):
    with mpmath.workdps(DIGITS):
        return exact.stress_moduli(mpmath.mpf(eps), mpmath.mpf(s0), mpmath.mpf(r), sides,
                                   mpmath.pi / 2)


def _close(a, b, scale):
    return abs(a - b) <= TOL * abs(scale)


#: regular (theta = 0) hexagons under pre-strain: dilated past eps* (tension), compressed on
#: the rigid side of eps* (s0 = 3.6 is incompatible: eps* > 0), and at rest
REGULAR = [("0.05", "3.6", "1"), ("0.06", "3.9", "1"), ("0", "3.6", "10")]
#: tilted cells: compressed past eps* (floppy), compatible and incompatible
TILTED = [("-0.1", "3.6", "1"), ("-0.05", "3.9", "1")]


@pytest.mark.parametrize("eps,s0,r", REGULAR)
def test_the_isotropic_hexagon_has_one_shear_modulus(eps, s0, r):
    m = _moduli(eps, s0, r)
    assert m["theta"] == 0
    mu = m["shear_diagonal"]
    assert mu > 0
    for name in ("shear_axes", "simple_shear", "simple_shear_transverse"):
        assert _close(m[name], mu, mu), (name, m[name], mu)
    for alpha, value in m["pure_shear"].items():
        assert _close(value, mu, mu), (alpha, value, mu)
    lo, hi = m["shear_principal"]
    assert _close(lo, mu, mu) and _close(hi, mu, mu)
    sigma = m["stress"]
    assert _close(sigma[0][0], sigma[1][1], m["bulk"]) and _close(sigma[0][1], 0, m["bulk"])


@pytest.mark.parametrize("eps,s0,r", REGULAR + TILTED)
def test_the_bulk_modulus_of_the_stress_response_is_a_d2e_da2(eps, s0, r):
    m = _moduli(eps, s0, r)
    assert m["bulk"] > 0
    assert _close(m["bulk"], m["bulk_energy"], m["bulk"])


@pytest.mark.parametrize("eps,s0,r", TILTED)
def test_the_tilted_cell_has_a_zero_cost_shear(eps, s0, r):
    m = _moduli(eps, s0, r)
    assert m["theta"] > 0
    lo, hi = m["shear_principal"]
    assert hi > 0 and abs(lo) <= TOL * hi
    assert abs(m["youngs"]) <= TOL * m["bulk"]
    # the stress is hydrostatic (P = s0: no perimeter tension), so simple shear reads B33
    assert _close(m["simple_shear"], m["shear_diagonal"], hi)
    assert _close(m["simple_shear_transverse"], m["shear_diagonal"], hi)
    # the exact pure shear along every axis is the stress response's quadratic form, and
    # lies between the principal pair
    b = m["B"]
    with mpmath.workdps(DIGITS):
        off = (b[0][2] - b[1][2] + b[2][0] - b[2][1]) / 4
        for alpha, value in m["pure_shear"].items():
            c, s = mpmath.cos(2 * alpha), mpmath.sin(2 * alpha)
            form = c * c * m["shear_axes"] + s * s * m["shear_diagonal"] + 2 * c * s * off
            assert _close(value, form, hi), (alpha, value, form)
            assert lo - TOL * hi <= value <= hi + TOL * hi


def test_the_square_is_anisotropic_and_each_shear_reads_its_own_modulus():
    """The square's response has four-fold symmetry only: the axis and diagonal pure shears
    differ, and each exact deformation reads its own entry of B."""
    m = _moduli("0.05", "3.6", "1", sides=4)
    mu_axes, mu_diag = m["shear_axes"], m["shear_diagonal"]
    assert abs(mu_axes - mu_diag) > mpmath.mpf("1e-3") * abs(mu_diag)
    pure = m["pure_shear"]
    with mpmath.workdps(DIGITS):
        assert _close(pure[0], mu_axes, mu_axes)
        quarter = [a for a in pure if abs(a - mpmath.pi / 4) < mpmath.mpf("1e-30")][0]
        assert _close(pure[quarter], mu_diag, mu_diag)
    assert _close(m["simple_shear"], mu_diag, mu_diag)


@pytest.mark.parametrize("eps,s0,r", [("0.05", "3.6", "1"), ("-0.1", "3.6", "1")])
def test_the_virial_stress_is_the_energy_derivative_in_the_deformation(eps, s0, r):
    """sigma = (1/A) dE/dF F^T at F = I, the derivative taken numerically of the energy of
    the deformed polygon: the vertex gradients are right."""
    with mpmath.workdps(DIGITS):
        s0m, rm = mpmath.mpf(s0), mpmath.mpf(r)
        _, base = exact.measured_state(mpmath.mpf(eps), s0m, rm, 6, mpmath.pi / 2)
        a = exact.area_of(base)
        sigma = exact.cauchy_stress(base, s0m, rm)
        for i in range(2):
            for j in range(2):
                def e_of(h, i=i, j=j):
                    f = [[mpmath.mpf(1), mpmath.mpf(0)], [mpmath.mpf(0), mpmath.mpf(1)]]
                    f[i][j] += h
                    verts = [(f[0][0] * x + f[0][1] * y, f[1][0] * x + f[1][1] * y)
                             for x, y in base]
                    return ((exact.area_of(verts) - 1) ** 2 / 2
                            + rm * (exact.perimeter_of(verts) - s0m) ** 2 / 2)
                want = mpmath.diff(e_of, 0) / a
                assert abs(sigma[i][j] - want) <= TOL * (abs(sigma[0][0]) + 1)


# --- the relaxed periodic honeycomb under exact simple shear (floats) ---------------------

@pytest.fixture(scope="module")
def honeycomb():
    t = HexTiling(3, 3)
    assert t.ncells == 18
    return t


def _state(s0, r, eps, star):
    """(size, shape) of the tiling's state: the ground-state size ell under (1 + eps), eps
    counted from eps* when star, the tiling sheared by the mean-field cell's tilt."""
    with mpmath.workdps(30):
        s0m, rm = mpmath.mpf(s0), mpmath.mpf(r)
        ell = exact.ground_state_size(s0m, rm, 6)
        e = mpmath.mpf(eps) + (exact.critical_strain(s0m, ell, 6) if star else 0)
        theta, _ = exact.measured_state(e, s0m, rm, 6, mpmath.pi / 2)
        return float(ell * (1 + e)), np.array([[1.0, float(mpmath.tan(theta))], [0.0, 1.0]])


def _perturbed(tiling, size, seed=1):
    rng = np.random.default_rng(seed)
    lattice = size * np.array([[1.0, 0.3], [0.1, 1.2]]) @ np.diag(tiling.box0)
    x = size * tiling.x0 @ np.array([[1.0, 0.1], [0.3, 1.2]]) + 0.05 * size * rng.standard_normal(
        tiling.x0.shape)
    return x, lattice


def test_the_virial_stress_is_the_energy_derivative_in_the_box_shape(honeycomb):
    """sigma = (1/A_box) dE/dF F^T, the vertices at fixed fractional coordinates (every corner
    maps as p -> F p), by central differences of the energy, at a state far from equilibrium
    and a sheared box; the edge-tension form agrees."""
    s0, r = 3.7, 2.0
    x, lattice = _perturbed(honeycomb, 0.97)
    area = abs(np.linalg.det(lattice))
    h = 1e-5
    want = np.empty((2, 2))
    for i in range(2):
        for j in range(2):
            step = np.zeros((2, 2))
            step[i, j] = h
            e = [honeycomb.energy_and_gradient((x @ f.T).ravel(), f @ lattice, s0, r)[0]
                 for f in (np.eye(2) + step, np.eye(2) - step)]
            want[i, j] = (e[0] - e[1]) / (2 * h) / area
    got = virial_stress(honeycomb, x, lattice, s0, r)
    scale = np.max(np.abs(want))
    assert np.max(np.abs(got - want)) < 1e-8 * scale
    assert np.max(np.abs(edge_stress(honeycomb, x, lattice, s0, r) - got)) < 1e-13 * scale


def test_the_vertex_hessian_is_the_gradients_derivative(honeycomb):
    s0, r = 3.7, 2.0
    x, lattice = _perturbed(honeycomb, 0.97, seed=2)
    k = vertex_hessian(honeycomb, x, lattice, s0, r)
    h = 1e-6
    flat = x.ravel()
    fd = np.empty_like(k)
    for i in range(flat.size):
        step = np.zeros(flat.size)
        step[i] = h
        fd[:, i] = (honeycomb.energy_and_gradient(flat + step, lattice, s0, r)[1]
                    - honeycomb.energy_and_gradient(flat - step, lattice, s0, r)[1]) / (2 * h)
    assert np.max(np.abs(k - k.T)) <= 1e-14 * np.max(np.abs(k))
    assert np.max(np.abs(k - fd)) < 1e-7 * np.max(np.abs(k))


#: rigid (regular) honeycombs: dilated past eps* (tension) at s0 = 3.6 and s0 = 3.9
RIGID = [(3.6, 1.0, 0.05, False), (3.9, 10.0, 0.02, True)]


@pytest.mark.parametrize("s0,r,eps,star", RIGID)
def test_the_relaxed_simple_shear_modulus_is_one_number_three_ways(honeycomb, s0, r, eps, star):
    """d^2E/dgamma^2/A of the relaxed energies, the slope of the relaxed virial stress and the
    Schur complement over the vertices agree; under hydrostatic stress B33 is the same."""
    size, shape = _state(s0, r, eps, star)
    assert shape[0, 1] == 0
    d = simple_shear_response(honeycomb, size, s0, r, shape=shape)
    mu = d["hessian"]
    assert mu > 0 and d["isotropic_stress"] > 0
    assert np.max(d["residuals"]) < 1e-12
    assert d["null_coupling"] < 1e-12
    assert abs(d["energy"] - mu) < 1e-9 * mu
    assert abs(d["virial"] - mu) < 1e-9 * mu
    assert abs(d["hessian_b33"] - mu) < 1e-12 * mu
    # the bulk modulus of the relaxed stress response is A d^2E/dA^2 of relaxed energies
    bulk = dilation_bulk_modulus(honeycomb, size, s0, r, shape=shape)
    assert abs(bulk - d["bulk"]) < 1e-9 * d["bulk"]


def test_the_compressed_floppy_honeycomb_shears_at_no_cost(honeycomb):
    """Compressed past eps* (s0 = 3.6, eps = -0.1), from the mean-field tilted state: the
    relaxed energy does not depend on gamma (to rounding), the virial stress stays
    hydrostatic, all three readings of the shear modulus vanish beside the bulk modulus, and
    the bulk modulus is the area term's alone;
    the vertices' Hessian has 2 N + 1 null directions (N cells) and the box's shear does not
    push along them."""
    size, shape = _state(3.6, 1.0, -0.1, False)
    assert shape[0, 1] > 0.5
    d = simple_shear_response(honeycomb, size, 3.6, 1.0, shape=shape,
                              gammas=tuple(10 * g for g in GAMMAS))
    assert np.ptp(d["energies"]) < 1e-13 * d["energies"][0]
    assert np.max(np.abs(d["stresses"][:, 0, 1])) < 1e-12
    for name in ("energy", "virial", "hessian", "hessian_b33"):
        assert abs(d[name]) < 1e-12 * d["bulk"], (name, d[name])
    # the perimeters stay at s0: only the area term resists dilation, K = A_cell
    assert abs(d["bulk"] - size**2) < 1e-10 * size**2
    lam = d["hessian_eigenvalues"]
    assert np.sum(np.abs(lam) < 1e-9 * np.max(lam)) == 2 * honeycomb.ncells + 1
    assert d["null_coupling"] < 1e-12


@pytest.mark.parametrize("s0,r,eps,star", RIGID + [(3.6, 1.0, -0.1, False)])
def test_the_affine_tiling_is_the_single_cell(honeycomb, s0, r, eps, star):
    """Every vertex following F, the tiling's stress response is the vertex-built polygon's
    at the same state (the two references share no code): the tilted one included."""
    size, shape = _state(s0, r, eps, star)
    d = simple_shear_response(honeycomb, size, s0, r, shape=shape, gammas=(-0.01, 0.0, 0.01))
    m = _moduli(mpmath.mpf(eps) + (_critical(s0, r) if star else 0), s0, r)
    want = np.array([[float(v) for v in row] for row in m["B"]])
    scale = np.max(np.abs(want))
    assert np.max(np.abs(d["B_affine"] - want)) < 1e-10 * scale
    assert abs(d["affine"] - float(m["simple_shear"])) < 1e-10 * scale
    assert np.max(np.abs(d["stress"] - np.array(m["stress"], dtype=float))) < 1e-12 * scale


def _critical(s0, r):
    with mpmath.workdps(DIGITS):
        s0m = mpmath.mpf(s0)
        return exact.critical_strain(s0m, exact.ground_state_size(s0m, mpmath.mpf(r), 6), 6)
