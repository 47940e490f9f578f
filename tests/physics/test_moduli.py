"""The measured moduli of the mean-field cell against the vertex-built polygon.

reference.polygon.stress_moduli measures the polygon built vertex by vertex at 40 digits,
about the state found by brute-force minimisation over the tilt: its Cauchy stress from the
vertex forces (virial form), differentiated under an incremental strain, and its energy
under exact simple and pure shears. The emitted moduli must agree on both branches, in the
compatible and the incompatible regime, for an isotropic and an anisotropic polygon."""

from __future__ import annotations

import csv

import mpmath
import numpy as np
import pytest

import vmelastic as vm
from reference import polygon as exact

#: (s0, r, eps): compatible (s0 > s0*) and incompatible, each on both sides of eps*
STATES = [(3.9, 1.0, 0.1), (3.9, 1.0, -0.05), (3.6, 1.0, 0.02), (3.6, 10.0, -0.3)]
SIDES = [(6, None), (4, None), (5, 0.3), (4, 0.4)]
REL = 1e-9  # the emitted tilt is a double (Newton's root), the reference's exact


def _reference(eps, s0, r, sides, phi):
    with mpmath.workdps(40):
        return exact.stress_moduli(eps, s0, r, sides,
                                   mpmath.pi / 2 if phi is None else mpmath.mpf(phi),
                                   alphas=())


def _moduli(m):
    return {"isotropic_stress": float(m["isotropic_stress"]),
            "tensor_bulk_modulus": float(m["bulk"]), "shear_modulus": float(m["shear_axes"]),
            "diagonal_shear_modulus": float(m["shear_diagonal"]),
            "simple_shear_modulus": float(m["simple_shear"]),
            "transverse_simple_shear_modulus": float(m["simple_shear_transverse"]),
            "softest_shear_modulus": float(m["shear_principal"][0]),
            "stiffest_shear_modulus": float(m["shear_principal"][1]),
            "youngs_modulus": float(m["youngs"]), "poissons_ratio": float(m["poisson"])}


@pytest.mark.parametrize("sides,phi", SIDES)
@pytest.mark.parametrize("s0,r,eps", STATES)
def test_the_moduli_are_those_of_the_vertex_built_polygon(sides, phi, s0, r, eps):
    want = _moduli(_reference(eps, s0, r, sides, phi))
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
    want = _moduli(_reference(eps, s0, r, sides, None))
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
def test_the_papers_bulk_modulus_is_twice_the_relaxed_one_plus_the_stress(sides):
    """K_paper = (1/2 ell^2) d^2 E/d eps^2 = 2 K + sigma, K the tilt-relaxed stress-response
    bulk modulus; at rest (sigma = 0) K_paper = 2 K."""
    for s0, r, eps in STATES:
        got = (2 * vm.relaxed_bulk_modulus(eps, s0, r, n=sides)
               + vm.isotropic_stress(eps, s0, r, n=sides))
        assert got == pytest.approx(vm.bulk_modulus(eps, s0, r, n=sides), rel=1e-12)
    s0, r = 3.6, 2.0
    assert abs(vm.isotropic_stress(0.0, s0, r, n=sides)) < 1e-15
    assert 2 * vm.relaxed_bulk_modulus(0.0, s0, r, n=sides) == pytest.approx(
        vm.bulk_modulus(0.0, s0, r, n=sides), rel=1e-13)


def test_the_tilt_relaxed_bulk_modulus_is_a_d2e_da2_of_the_minimised_energy():
    """The tilt re-minimised at each area: A d^2E_min/dA^2 by brute force (golden-section
    search at 30 digits), on both branches."""
    for s0, r, eps in STATES:
        with mpmath.workdps(30):
            ell = exact.ground_state_size(s0, r, 6)

            def at_area(area, ell=ell, s0=s0, r=r):
                return exact.minimise_over_tilt(mpmath.sqrt(area) / ell - 1, s0, r, ell, 6,
                                                mpmath.pi / 2)[1]

            area = (ell * (1 + mpmath.mpf(eps))) ** 2
            want = float(area * mpmath.diff(at_area, area, 2))
        assert vm.relaxed_bulk_modulus(eps, s0, r) == pytest.approx(want, rel=1e-9)


@pytest.mark.parametrize("sides", [5, 6])
def test_on_the_rigid_branch_the_tensor_is_isotropic_except_for_the_square(sides):
    """One shear modulus, whichever shear measures it: pure along any axis, simple along
    either axis; and E, nu from K and mu."""
    s0, r = 3.6, 2.0
    eps = vm.critical_strain(s0, r, n=sides) + 0.05
    k = vm.tensor_bulk_modulus(eps, s0, r, n=sides)
    mu = vm.shear_modulus(eps, s0, r, n=sides)
    for phi in (None, 0.0, 0.7):
        kw = {"n": sides} if phi is None else {"n": sides, "phi": phi}
        for name in ("diagonal_shear_modulus", "simple_shear_modulus",
                     "transverse_simple_shear_modulus", "softest_shear_modulus",
                     "stiffest_shear_modulus"):
            assert getattr(vm, name)(eps, s0, r, **kw) == pytest.approx(mu, rel=1e-12), name
        assert vm.youngs_modulus(eps, s0, r, **kw) == pytest.approx(4 * k * mu / (k + mu),
                                                                     rel=1e-12)
        assert vm.poissons_ratio(eps, s0, r, **kw) == pytest.approx((k - mu) / (k + mu),
                                                                    rel=1e-12)


def test_the_square_has_two_shear_moduli_that_trade_places_with_its_orientation():
    s0, r = 3.6, 2.0
    eps = vm.critical_strain(s0, r, n=4) + 0.05
    along = vm.shear_modulus(eps, s0, r, n=4, phi=0.0)
    diagonal = vm.diagonal_shear_modulus(eps, s0, r, n=4, phi=0.0)
    assert abs(along - diagonal) > 1e-3 * along
    turned = vm.shear_modulus(eps, s0, r, n=4, phi=np.pi / 4)
    assert turned == pytest.approx(diagonal, rel=1e-12)


@pytest.mark.parametrize("sides", [4, 5, 6])
def test_relaxing_the_tilt_frees_only_what_the_tilt_is_and_softens_the_bulk(sides):
    """With the tilt held (the cell follows the tissue) simple shear has a positive modulus on
    both branches; relaxed, the tilt keeps p = s0 below eps* (no shear costs anything, the
    bulk modulus is the area term's a) and above it couples only to the shear along its own
    axis (the pure shear along the axes keeps its affine modulus)."""
    rng = np.random.default_rng(7)
    s0, r = rng.uniform(3.0, 4.4, 50), 10 ** rng.uniform(-1, 2, 50)
    star = vm.critical_strain(s0, r, n=sides)
    for eps, floppy in ((star - rng.uniform(1e-3, 0.2, 50), True),
                        (star + rng.uniform(1e-3, 0.2, 50), False)):
        assert np.all(vm.simple_shear_modulus(eps, s0, r, n=sides) > 0)
        held, relaxed = (vm.tensor_bulk_modulus(eps, s0, r, n=sides),
                         vm.relaxed_bulk_modulus(eps, s0, r, n=sides))
        shear = vm.relaxed_shear_modulus(eps, s0, r, n=sides)
        if floppy:
            area = (vm.ground_state_size(s0, r, n=sides) * (1 + eps)) ** 2
            assert np.all(held > relaxed * (1 + 1e-6))
            assert np.allclose(relaxed, area, rtol=1e-12)
            assert np.all(shear == 0)
        else:
            assert np.allclose(held, relaxed, rtol=1e-12)
            assert np.allclose(shear, vm.shear_modulus(eps, s0, r, n=sides), rtol=1e-12)


def test_relaxed_the_tilt_absorbs_the_shear_along_its_own_axis():
    """The Schur complement of the tilt has no diagonal shear stiffness on the rigid branch
    (the simple shear along x is a change of the tilt) and no stiffness at all below eps*."""
    import sympy as sp

    from derive.physics import moduli
    from derive.physics.geometry import MAIN_TEXT_PHI

    for sides in (4, 5, 6):
        rigid = moduli.rigid_tensor(sides, MAIN_TEXT_PHI)[0]
        mixed, second = moduli.tilt_coupling(sides, MAIN_TEXT_PHI, False)[3:]
        rest = rigid[2, 2] - (moduli.r * moduli.sstar(sides) * (moduli.eps - moduli.EPS_STAR)
                              / moduli.STRETCH) * mixed[2] ** 2 / second
        assert sp.nsimplify(sp.simplify(rest)) == 0


def test_make_figures_draws_the_moduli_figure_and_its_data_are_the_functions(tmp_path):
    from tests.conftest import REPO, script

    module = script("figures/moduli.py", "fig_moduli")
    module.figure(tmp_path)
    for suffix in (".png", ".pdf"):
        assert (tmp_path / f"fig_moduli{suffix}").stat().st_size > 10_000
    # the committed figure's data are today's functions (a stale figure fails here)
    with open(REPO / "figures" / "fig_moduli.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(module.S0S) * len(module.RS) * len(module.EPS)
    for row in rows[::97]:
        s0, r, eps = (float(row[k]) for k in ("s0", "r", "eps"))
        fresh = module.curves(s0, r, np.array([eps]))
        for name in module.COLUMNS[3:]:
            want, got = float(row[name]), float(fresh[name][0])
            assert (np.isnan(want) and np.isnan(got)) or got == pytest.approx(want, rel=1e-12,
                                                                               abs=1e-14)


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


def test_on_the_rigid_branch_the_honeycomb_keeps_two_thirds_of_its_affine_shear_modulus():
    """mu^na = r D s0*/4 against the affine 3 r D s0*/8: 2/3 at rest and under any tension,
    positive wherever the tissue is under tension; the bulk modulus unchanged."""
    rng = np.random.default_rng(8)
    s0 = rng.uniform(1.0, 4.4, 300)
    r = 10 ** rng.uniform(-2, 2, 300)
    eps = vm.critical_strain(s0, r) + rng.uniform(1e-4, 0.5, 300)
    ratio = vm.nonaffine_shear_modulus(eps, s0, r) / vm.shear_modulus(eps, s0, r)
    assert np.all(np.abs(ratio - 2 / 3) < 1e-12)
    assert np.all(vm.nonaffine_shear_modulus(eps, s0, r) > 0)
    assert np.allclose(vm.nonaffine_bulk_modulus(eps, s0, r), vm.tensor_bulk_modulus(eps, s0, r),
                       rtol=1e-13)
    ratio = vm.nonaffine_shear_modulus(0.0, s0[s0 < 3.7], r[s0 < 3.7]) / vm.shear_modulus(
        0.0, s0[s0 < 3.7], r[s0 < 3.7])
    assert np.all(np.abs(ratio - 2 / 3) < 1e-12)


def test_below_eps_star_the_relaxed_honeycomb_keeps_only_the_area_terms():
    """Tilted and tension-free, the relaxed shift removes the perimeter's stiffness entirely:
    K = a and mu = 0, so E = 0 and nu = 1; the affine cell's softest pure shear already costs
    nothing."""
    rng = np.random.default_rng(12)
    s0, r = rng.uniform(3.0, 4.5, 200), 10 ** rng.uniform(-2, 2, 200)
    eps = vm.critical_strain(s0, r) - rng.uniform(1e-3, 0.4, 200)
    area = (vm.ground_state_size(s0, r) * (1 + eps)) ** 2
    assert np.all(vm.nonaffine_shear_modulus(eps, s0, r) == 0)
    assert np.allclose(vm.nonaffine_bulk_modulus(eps, s0, r), area, rtol=1e-13)
    assert np.all(vm.nonaffine_youngs_modulus(eps, s0, r) == 0)
    assert np.all(vm.nonaffine_poissons_ratio(eps, s0, r) == 1)
    assert np.all(vm.softest_shear_modulus(eps, s0, r) == 0)
    assert np.all(vm.stiffest_shear_modulus(eps, s0, r) > 0)
    assert np.allclose(vm.isotropic_stress(eps, s0, r), area - 1, rtol=1e-13, atol=1e-16)


def test_relaxed_the_tension_stiffens_nothing_and_the_shear_modulus_is_the_tensions():
    from derive.core.symbols import phi
    from derive.physics.moduli import relaxed_perimeter_hessian

    assert relaxed_perimeter_hessian(phi).is_zero_matrix  # d^2P = M at every orientation
    rng = np.random.default_rng(9)
    s0, r = rng.uniform(1.0, 3.7, 100), 10 ** rng.uniform(-2, 2, 100)
    star = vm.critical_strain(s0, r)
    eps = star + rng.uniform(0.0, 0.3, 100)
    sstar = vm.isoperimetric_quotient(6)
    tension = sstar * (eps - star) / (1 + eps)
    assert np.allclose(vm.nonaffine_shear_modulus(eps, s0, r), r * tension * sstar / 4,
                       rtol=1e-12, atol=1e-15)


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
    """Largest and smallest pure-shear modulus of the vertex-built polygon's stress-response
    tensor over the shear axis, by brute force; the axis too, except where every axis is
    principal: on the rigid branch of the pentagon and the hexagon (isotropic), where it is
    NaN."""
    c = _reference(eps, s0, r, sides, phi)["B"]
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


def test_on_the_floppy_branch_the_softest_shear_costs_nothing():
    """The tilted cell keeps its area and its perimeter, to first order, under one pure shear:
    a zero mode, for every n, tilt and r (its Young's modulus along x is then 0)."""
    rng = np.random.default_rng(10)
    for sides in (4, 5, 6):
        s0, r = rng.uniform(3.0, 4.5, 100), 10 ** rng.uniform(-2, 2, 100)
        eps = vm.critical_strain(s0, r, n=sides) - rng.uniform(1e-3, 0.3, 100)
        phi = rng.uniform(0, 7)
        assert np.all(vm.softest_shear_modulus(eps, s0, r, n=sides, phi=phi) == 0)
        assert np.all(vm.stiffest_shear_modulus(eps, s0, r, n=sides, phi=phi) > 0)


def test_the_principal_shear_axis_needs_a_perimeter_stiffness():
    with pytest.raises(ValueError, match=r"r = 0.0 must be > 0.*no axis is principal"):
        vm.stiffest_shear_axis(-0.1, 3.9, 0.0)


def test_poissons_ratio_is_negative_only_for_strongly_dilated_cells_with_a_stiff_perimeter():
    """On the rigid branch (isotropic: n = 5, 6) K = a + r s0* (s0* - D)/4 and mu = 3 r D
    s0*/8, so nu < 0 exactly where r s0* (5 D/8 - s0*/4) > a (the ERRATA's finding), and the
    tensor is positive definite throughout (-1 < nu < 1); the relaxed honeycomb's mu = r D
    s0*/4 gives nu < 0 where r s0* (2 D - s0*)/4 > a."""
    rng = np.random.default_rng(11)
    for sides in (5, 6):
        sstar = vm.isoperimetric_quotient(sides)
        s0, r = rng.uniform(1.0, 3.7, 400), 10 ** rng.uniform(-2, 2, 400)
        star = vm.critical_strain(s0, r, n=sides)
        eps = star + rng.uniform(1e-4, 3.0, 400)
        area = (vm.ground_state_size(s0, r, n=sides) * (1 + eps)) ** 2
        tension = sstar * (eps - star) / (1 + eps)
        k = vm.tensor_bulk_modulus(eps, s0, r, n=sides)
        mu = vm.shear_modulus(eps, s0, r, n=sides)
        assert np.allclose(k, area + r * sstar * (sstar - tension) / 4, rtol=1e-12)
        assert np.allclose(mu, 3 * r * tension * sstar / 8, rtol=1e-12, atol=1e-14)
        nu = vm.poissons_ratio(eps, s0, r, n=sides)
        margin = r * sstar * (5 * tension / 8 - sstar / 4) - area
        clear = np.abs(margin) > 1e-9 * area
        assert np.array_equal((nu < 0)[clear], (margin > 0)[clear])
        assert np.any(nu < 0) and np.any(nu > 0) and np.all((nu > -1) & (nu < 1))
    s0, r = rng.uniform(1.0, 3.7, 400), 10 ** rng.uniform(-2, 2, 400)
    star = vm.critical_strain(s0, r)
    eps = star + rng.uniform(1e-4, 3.0, 400)
    area = (vm.ground_state_size(s0, r) * (1 + eps)) ** 2
    sstar = vm.isoperimetric_quotient(6)
    tension = sstar * (eps - star) / (1 + eps)
    margin = r * sstar * (2 * tension - sstar) / 4 - area
    clear = np.abs(margin) > 1e-9 * area
    negative = vm.nonaffine_poissons_ratio(eps, s0, r) < 0
    assert np.array_equal(negative[clear], (margin > 0)[clear]) and negative.any()
