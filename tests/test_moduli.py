"""The incremental elastic tensor of the mean-field cell against the vertex-built polygon.

reference.polygon.incremental_moduli differentiates the energy of the polygon built vertex
by vertex under (I + H) numerically at 50 digits, about the state found by brute-force
minimisation over the tilt; the emitted moduli must agree on both branches, in the
compatible and the incompatible regime, for an isotropic and an anisotropic polygon."""

from __future__ import annotations

import mpmath
import numpy as np
import pytest

import vmelastic as vm
from reference import polygon as exact

#: (s0, r, eps): compatible (s0 > s0*) and incompatible, each on both sides of eps*
STATES = [(3.9, 1.0, 0.1), (3.9, 1.0, -0.05), (3.6, 1.0, 0.02), (3.6, 10.0, -0.3)]
SIDES = [(6, None), (4, None), (5, 0.3), (4, 0.4)]
REL = 1e-9  # the tilt is a double (Newton's root), the reference's differences are exact


def _reference(eps, s0, r, sides, phi):
    with mpmath.workdps(40):
        return exact.incremental_moduli(eps, s0, r, sides,
                                        mpmath.pi / 2 if phi is None else mpmath.mpf(phi))


def _moduli(c, sx, sy):
    with mpmath.workdps(40):  # the compliance at 40 digits: 1/S11 can cancel strongly
        m = {k: float(v) for k, v in exact.voigt_moduli(c).items()}
    return {"tensor_bulk_modulus": m["B"], "shear_modulus": m["mu"],
            "diagonal_shear_modulus": m["mu_d"], "simple_shear_modulus": float(sx),
            "transverse_simple_shear_modulus": float(sy), "youngs_modulus": m["E"],
            "poissons_ratio": m["nu"]}


@pytest.mark.parametrize("sides,phi", SIDES)
@pytest.mark.parametrize("s0,r,eps", STATES)
def test_the_moduli_are_those_of_the_vertex_built_polygon(sides, phi, s0, r, eps):
    want = _moduli(*_reference(eps, s0, r, sides, phi))
    kwargs = {"n": sides} if phi is None else {"n": sides, "phi": phi}
    for name, value in want.items():
        got = getattr(vm, name)(eps, s0, r, **kwargs)
        scale = max(abs(value), 1e-3 * abs(want["tensor_bulk_modulus"]))
        assert abs(got - value) <= REL * scale, (name, got, value)


#: (eps, s0, r, n): stiff and soft perimeters, strong compression (a tilt near pi/2) and
#: dilation, both branches. Each once broke an emitted modulus: Young's modulus lost three
#: digits at r = 1e6 (the r^2 terms of det C cancelling), the pentagon's rigid bulk and
#: shear moduli were off by 7e-5 (like terms that SymPy's cse counted once), and r = 1e-30
#: gave 0/0 at a = 1 (r D lost beside -a/2 + 1/2)
EXTREME = [(-0.5, 3.0, 1e6, 6), (-0.9, 3.6, 100.0, 4), (2.0, 3.9, 1e-3, 5),
           (0.1, 3.6, 1e-14, 6), (-0.2, 3.6, 1e-30, 6), (0.3, 3.9, 1e-30, 4)]


@pytest.mark.parametrize("eps,s0,r,sides", EXTREME)
def test_the_moduli_hold_at_extreme_parameters(eps, s0, r, sides):
    want = _moduli(*_reference(eps, s0, r, sides, None))
    for name, value in want.items():
        got = getattr(vm, name)(eps, s0, r, n=sides)
        scale = max(abs(value), 1e-3 * abs(want["tensor_bulk_modulus"]))
        assert abs(got - value) <= 1e-12 * scale, (name, got, value)


def test_youngs_modulus_and_poissons_ratio_need_a_shear_stiffness():
    for fn in (vm.youngs_modulus, vm.poissons_ratio):
        with pytest.raises(ValueError, match=r"r = 0.0 must be > 0.*no shear stiffness"):
            fn(0.1, 3.6, 0.0)
    # at a tension-free area (eps = 0, ell = 1) only r is left: finite, not 0/0
    assert np.isfinite(vm.youngs_modulus(0.0, 1.0, 5e-324, n=4))


@pytest.mark.parametrize("sides", [4, 5, 6])
def test_the_relaxed_isotropic_stiffness_is_half_the_papers_bulk_modulus(sides):
    for s0, r, eps in STATES:
        got = vm.relaxed_bulk_modulus(eps, s0, r, n=sides)
        assert got == pytest.approx(vm.bulk_modulus(eps, s0, r, n=sides) / 2, rel=1e-12)


@pytest.mark.parametrize("sides", [5, 6])
def test_on_the_rigid_branch_the_tensor_is_isotropic_except_for_the_square(sides):
    s0, r = 3.6, 2.0
    eps = vm.critical_strain(s0, r, n=sides) + 0.05
    b = vm.tensor_bulk_modulus(eps, s0, r, n=sides)
    mu = vm.shear_modulus(eps, s0, r, n=sides)
    for phi in (None, 0.0, 0.7):
        kw = {"n": sides} if phi is None else {"n": sides, "phi": phi}
        assert vm.diagonal_shear_modulus(eps, s0, r, **kw) == pytest.approx(mu, rel=1e-12)
        assert vm.youngs_modulus(eps, s0, r, **kw) == pytest.approx(4 * b * mu / (b + mu),
                                                                     rel=1e-12)
        assert vm.poissons_ratio(eps, s0, r, **kw) == pytest.approx((b - mu) / (b + mu),
                                                                    rel=1e-12)


def test_the_square_has_two_shear_moduli_that_trade_places_with_its_orientation():
    s0, r = 3.6, 2.0
    eps = vm.critical_strain(s0, r, n=4) + 0.05
    along = vm.shear_modulus(eps, s0, r, n=4, phi=0.0)
    diagonal = vm.diagonal_shear_modulus(eps, s0, r, n=4, phi=0.0)
    assert abs(along - diagonal) > 1e-3 * along
    turned = vm.shear_modulus(eps, s0, r, n=4, phi=np.pi / 4)
    assert turned == pytest.approx(diagonal, rel=1e-12)


def test_relaxing_the_tilt_frees_only_what_the_tilt_is_and_softens_the_bulk():
    """Simple shear along the shear axis is a change of the tilt itself; with the tilt held
    (the cell follows the tissue) it has a positive modulus on both branches, and the bulk
    stiffness with the tilt held exceeds the relaxed one on the floppy branch only."""
    s0, r = 3.9, 1.0
    estar = vm.critical_strain(s0, r)
    for eps in (estar - 0.05, estar + 0.05):
        assert vm.simple_shear_modulus(eps, s0, r) > 0
        held, relaxed = (vm.tensor_bulk_modulus(eps, s0, r),
                         vm.relaxed_bulk_modulus(eps, s0, r))
        if eps < estar:
            assert held > relaxed * (1 + 1e-6)
        else:
            assert held == pytest.approx(relaxed, rel=1e-12)


def test_make_figures_draws_the_moduli_figure(tmp_path):
    from .conftest import script

    script("figures/moduli.py", "fig_moduli").figure(tmp_path)
    for suffix in (".png", ".pdf"):
        assert (tmp_path / f"fig_moduli{suffix}").stat().st_size > 10_000


def test_the_sublattice_shift_couples_to_shear_only_and_alike_at_every_orientation():
    import sympy as sp

    from derive.core.symbols import phi
    from derive.physics.geometry import MAIN_TEXT_PHI
    from derive.physics.moduli import sublattice_response

    m, k, _ = sublattice_response(phi)
    assert sp.simplify(m[0, 0] + m[1, 1] + 2 * m[0, 1]) == 0  # no isotropic part
    assert sp.simplify(m[2, 2] - (m[0, 0] + m[1, 1] - 2 * m[0, 1]) / 4) == 0  # isotropic
    assert m[0, 2] == m[1, 2] == 0 and not m.free_symbols
    assert k.is_diagonal() and k[0, 0] == k[1, 1] and k[0, 0].is_positive
    assert sublattice_response(MAIN_TEXT_PHI)[0] == m


def test_at_rest_the_honeycomb_keeps_two_thirds_of_its_affine_shear_modulus():
    rng = np.random.default_rng(8)
    s0 = rng.uniform(1.0, 3.7, 200)
    r = 10 ** rng.uniform(-2, 2, 200)
    ratio = vm.nonaffine_shear_modulus(0.0, s0, r) / vm.shear_modulus(0.0, s0, r)
    assert np.all(np.abs(ratio - 2 / 3) < 1e-12)
    # dilated past eps* the relaxation takes more, then all: the regular tiling goes unstable
    eps = np.linspace(0.0, 0.2, 41)
    mu = vm.nonaffine_shear_modulus(eps, 3.6, 1.0)
    assert mu[0] > 0 > mu[-1] and np.all(mu < vm.shear_modulus(eps, 3.6, 1.0))


def test_below_eps_star_the_relaxed_honeycomb_keeps_only_the_area_terms():
    """Tilted and tension-free, the relaxed shift removes the perimeter's stiffness entirely:
    B = (3a - 1)/2 and mu = (1 - a)/2, so E = 4 B mu/a and nu = (2a - 1)/a."""
    rng = np.random.default_rng(12)
    s0, r = rng.uniform(3.0, 4.5, 200), 10 ** rng.uniform(-2, 2, 200)
    eps = vm.critical_strain(s0, r) - rng.uniform(1e-3, 0.4, 200)
    area = (vm.ground_state_size(s0, r) * (1 + eps)) ** 2
    b, mu = (3 * area - 1) / 2, (1 - area) / 2
    assert np.allclose(vm.nonaffine_shear_modulus(eps, s0, r), mu, rtol=1e-13, atol=1e-15)
    assert np.allclose(vm.nonaffine_youngs_modulus(eps, s0, r), 4 * b * mu / area, rtol=1e-12,
                       atol=1e-15)
    assert np.allclose(vm.nonaffine_poissons_ratio(eps, s0, r), (2 * area - 1) / area,
                       rtol=1e-12, atol=1e-15)
    # the affine cell's softest pure shear already costs only the area term: relaxing the
    # shift makes every axis as soft as that one
    assert np.allclose(vm.softest_shear_modulus(eps, s0, r), mu, rtol=1e-13, atol=1e-15)
    assert np.all(mu < vm.stiffest_shear_modulus(eps, s0, r))


def test_relaxed_the_tension_stiffens_nothing_and_the_shear_modulus_is_the_area_term():
    from derive.core.symbols import phi
    from derive.physics.moduli import relaxed_perimeter_hessian

    assert relaxed_perimeter_hessian(phi).is_zero_matrix  # d^2P = M at every orientation
    rng = np.random.default_rng(9)
    s0, r = rng.uniform(1.0, 3.7, 100), 10 ** rng.uniform(-2, 2, 100)
    eps = vm.critical_strain(s0, r) + rng.uniform(0.0, 0.3, 100)
    area = (vm.ground_state_size(s0, r) * (1 + eps)) ** 2
    mu = vm.nonaffine_shear_modulus(eps, s0, r)
    assert np.allclose(mu, (1 - area) / 2, rtol=1e-13, atol=1e-15)


def _shear_extremes(c):
    """Brute force over the stretch axis alpha of the pure shear e = (cos 2a, -cos 2a,
    2 sin 2a) (mu(alpha) = e C e/4): a grid of 721 axes, then golden-section refinement of
    the largest; returns (largest, smallest, axis of the largest in (-pi/4, pi/4])."""
    def mu(a):
        cc, ss = mpmath.cos(2 * a), mpmath.sin(2 * a)
        e = (cc, -cc, 2 * ss)
        return sum(e[i] * c[i][j] * e[j] for i in range(3) for j in range(3)) / 4

    with mpmath.workdps(40):
        grid = [-mpmath.pi / 4 + k * mpmath.pi / 1440 for k in range(721)]
        values = [mu(a) for a in grid]
        k = max(range(len(grid)), key=values.__getitem__)
        best = mpmath.findroot(lambda a: mpmath.diff(mu, a), grid[k])
        top = mu(best)
        low = mu(best + mpmath.pi / 4)  # mu(alpha) = m + g cos 4 (alpha - alpha_s)
        assert low <= min(values) + mpmath.mpf(10) ** -30
        axis = (best + mpmath.pi / 4) % (mpmath.pi / 2) - mpmath.pi / 4
        return float(top), float(low), float(axis)


@pytest.mark.parametrize("sides,phi", SIDES + [(6, 0.3)])
@pytest.mark.parametrize("s0,r,eps", STATES)
def test_the_principal_shear_moduli_and_axis_are_the_extremes_over_every_axis(sides, phi, s0,
                                                                               r, eps):
    """Largest and smallest pure-shear modulus of the vertex-built polygon's tensor over the
    shear axis, by brute force; the axis too, except where every axis is principal: on the
    rigid branch of the pentagon and the hexagon (isotropic), where it is NaN."""
    c, _, _ = _reference(eps, s0, r, sides, phi)
    top, low, axis = _shear_extremes(c)
    kwargs = {"n": sides} if phi is None else {"n": sides, "phi": phi}
    scale = abs(top) + abs(low)
    assert vm.stiffest_shear_modulus(eps, s0, r, **kwargs) == pytest.approx(top, abs=REL * scale)
    assert vm.softest_shear_modulus(eps, s0, r, **kwargs) == pytest.approx(low, abs=REL * scale)
    got = vm.stiffest_shear_axis(eps, s0, r, **kwargs)
    if sides != 4 and eps >= vm.critical_strain(s0, r, n=sides):
        assert np.isnan(got) and top - low < 1e-12 * scale
    else:
        # axes are defined modulo pi/2 (a pure shear and its negative): -pi/4 is pi/4
        assert abs((got - axis + np.pi / 4) % (np.pi / 2) - np.pi / 4) < 1e-7, (got, axis)
        assert -np.pi / 4 < got <= np.pi / 4


def test_on_the_floppy_branch_the_softest_shear_is_the_area_term_alone():
    """The tilted cell keeps its area and its perimeter, to first order, under one pure shear:
    there only the area's pre-stress is left, (1 - a)/2, for every n, tilt and r."""
    rng = np.random.default_rng(10)
    for sides in (4, 5, 6):
        s0, r = rng.uniform(3.0, 4.5, 100), 10 ** rng.uniform(-2, 2, 100)
        eps = vm.critical_strain(s0, r, n=sides) - rng.uniform(1e-3, 0.3, 100)
        area = (vm.ground_state_size(s0, r, n=sides) * (1 + eps)) ** 2
        low = vm.softest_shear_modulus(eps, s0, r, n=sides, phi=rng.uniform(0, 7))
        assert np.allclose(low, (1 - area) / 2, rtol=1e-13, atol=1e-15)


def test_the_principal_shear_axis_needs_a_perimeter_stiffness():
    with pytest.raises(ValueError, match=r"r = 0.0 must be > 0.*no axis is principal"):
        vm.stiffest_shear_axis(-0.1, 3.9, 0.0)


def test_poissons_ratio_is_negative_only_for_cells_compressed_below_half_their_area():
    """On the rigid branch (isotropic: n = 5, 6) B = (3a - 1)/2 + r s0*^2/4 and mu = (1 - a)/2
    + r D s0*/8, so nu < 0 needs a < 1/2; the relaxed honeycomb's needs a < 1/2 - r s0*^2/8.
    On the floppy branch, where the softest shear and Young's moduli are positive, nu < 0
    only at eps <= -0.35 with r <= 1 (the ERRATA's finding)."""
    rng = np.random.default_rng(11)
    for sides in (5, 6):
        sstar = vm.isoperimetric_quotient(sides)
        s0, r = rng.uniform(1.0, 3.7, 400), 10 ** rng.uniform(-2, 2, 400)
        star = vm.critical_strain(s0, r, n=sides)
        eps = star + rng.uniform(0.0, 0.5, 400)
        area = (vm.ground_state_size(s0, r, n=sides) * (1 + eps)) ** 2
        tension = sstar * (eps - star) / (1 + eps)
        b = vm.tensor_bulk_modulus(eps, s0, r, n=sides)
        mu = vm.shear_modulus(eps, s0, r, n=sides)
        assert np.allclose(b, (3 * area - 1) / 2 + r * sstar**2 / 4, rtol=1e-12)
        assert np.allclose(mu, (1 - area) / 2 + r * tension * sstar / 8, rtol=1e-12, atol=1e-14)
        nu = vm.poissons_ratio(eps, s0, r, n=sides)
        assert np.all(area[nu < 0] < 0.5) and np.any(nu < 0) and np.any(nu > 0)
        # below -1 only where the bulk stiffness itself is negative (a < 1/3 - r s0*^2/6)
        assert np.array_equal(nu < -1, b < 0)
    s0, r = rng.uniform(1.0, 3.7, 400), 10 ** rng.uniform(-2, 0, 400)
    eps = vm.critical_strain(s0, r) + rng.uniform(0.0, 0.5, 400)
    area = (vm.ground_state_size(s0, r) * (1 + eps)) ** 2
    negative = vm.nonaffine_poissons_ratio(eps, s0, r) < 0
    assert np.array_equal(negative, area < 0.5 - r * vm.isoperimetric_quotient(6) ** 2 / 8)
    grid = np.meshgrid(np.linspace(3.0, 4.4, 57), np.array([0.1, 1.0, 10.0, 100.0]),
                       np.linspace(-0.4, 0.2, 121), indexing="ij")
    for sides in (4, 5, 6):
        s0, r, eps = grid
        floppy = eps < vm.critical_strain(s0, r, n=sides)
        stable = (floppy & (vm.softest_shear_modulus(eps, s0, r, n=sides) > 0)
                  & (vm.youngs_modulus(eps, s0, r, n=sides) > 0))
        negative = stable & (vm.poissons_ratio(eps, s0, r, n=sides) < 0)
        assert negative.any() and np.all(eps[negative] <= -0.35) and np.all(r[negative] <= 1)
