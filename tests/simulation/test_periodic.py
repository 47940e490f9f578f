"""The flat periodic vertex model (simulation/periodic.py): its geometry against mpmath, its
gradient and Hessian against differences, its moduli three ways, the honeycomb against the
mean field and against the independent tiling of reference/tiling.py."""

from __future__ import annotations

import mpmath
import numpy as np
import pytest
from scipy.optimize import minimize

import vmelastic as vm
from reference.tiling import HexTiling
from simulation.periodic import (
    HEXAGON_SHAPE_INDEX,
    PeriodicModel,
    honeycomb,
    random_tiling,
    relax,
    sheared,
)


@pytest.fixture(scope="module")
def disordered():
    return random_tiling(16, 2, lloyd=2)


def _mp_cell(poly):
    """Area (a fan of triangles from the centroid, by Heron's formula) and perimeter of a
    convex polygon at 40 digits: no shoelace sum, no generated kernel."""
    with mpmath.workdps(40):
        pts = [(mpmath.mpf(float(x)), mpmath.mpf(float(y))) for x, y in poly]
        cx = sum(p[0] for p in pts) / len(pts)
        cy = sum(p[1] for p in pts) / len(pts)

        def dist(p, q):
            return mpmath.sqrt((p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2)

        area = perim = 0
        for i, p in enumerate(pts):
            q = pts[(i + 1) % len(pts)]
            a, b, c = dist(p, q), dist(q, (cx, cy)), dist((cx, cy), p)
            s = (a + b + c) / 2
            area += mpmath.sqrt(s * (s - a) * (s - b) * (s - c))
            perim += a
        return area, perim


def test_cell_areas_and_perimeters_match_the_mpmath_geometry(disordered):
    model = PeriodicModel(disordered, 3.8)
    area, perim = model.areas_perimeters(disordered.vertices, disordered.box)
    assert area.sum() == pytest.approx(16.0, rel=1e-14)
    for c in range(disordered.ncells):
        want_a, want_p = _mp_cell(disordered.polygon(c))
        assert abs(area[c] - float(want_a)) <= 1e-14 * float(want_a)
        assert abs(perim[c] - float(want_p)) <= 1e-14 * float(want_p)


def test_a_periodic_voronoi_tiling_is_trivalent_and_closes_up():
    tiling = random_tiling(64, 0)
    assert len(tiling.vertices) == 2 * tiling.ncells  # Euler on the torus, trivalent
    assert tiling.sides.mean() == 6.0
    counts = np.bincount(np.concatenate(tiling.corner_vertex))
    assert np.all(counts == 3)


def test_the_honeycomb_is_regular_hexagons_of_unit_area():
    tiling = honeycomb(3, 3)
    area, perim = PeriodicModel(tiling, 3.8).areas_perimeters(tiling.vertices, tiling.box)
    assert tiling.ncells == 18 and np.all(tiling.sides == 6)
    assert np.allclose(area, 1.0, rtol=1e-14)
    assert np.allclose(perim, HEXAGON_SHAPE_INDEX, rtol=1e-14)


@pytest.mark.parametrize("backend", ["numpy", "compiled"])
def test_gradient_and_hessian_match_central_differences(disordered, backend):
    model = PeriodicModel(disordered, 3.7, 2.0, backend)
    rng = np.random.default_rng(1)
    x = disordered.vertices.ravel() + 0.05 * rng.normal(size=2 * len(disordered.vertices))
    box = sheared(disordered.box * 1.03, 0.1)
    _, g = model.energy_and_gradient(x, box)
    h = model.hessian_parts(x.reshape(-1, 2), box)[0].toarray()
    step = 1e-6
    for i in range(0, len(x), 3):
        d = np.zeros_like(x)
        d[i] = step
        ep, gp = model.energy_and_gradient(x + d, box)
        em, gm = model.energy_and_gradient(x - d, box)
        assert (ep - em) / (2 * step) == pytest.approx(g[i], abs=1e-8)
        assert np.max(np.abs((gp - gm) / (2 * step) - h[:, i])) < 1e-7


def test_the_compiled_and_numpy_kernels_give_the_same_energy_and_gradient(disordered):
    x, box = disordered.vertices.ravel(), disordered.box
    e1, g1 = PeriodicModel(disordered, 3.7, 1.0, "numpy").energy_and_gradient(x, box)
    e2, g2 = PeriodicModel(disordered, 3.7, 1.0, "compiled").energy_and_gradient(x, box)
    assert e1 == pytest.approx(e2, rel=1e-14)
    assert np.max(np.abs(g1 - g2)) < 1e-13


def _finite_shear(relaxed, gamma):
    """The energy relaxed at simple shear gamma applied to the relaxed state, and its virial
    shear stress."""
    model, state = relaxed.model, relaxed.state
    f = np.array([[1.0, gamma], [0.0, 1.0]])
    out = relax(model.tiling, model.s0, model.r, f @ state.box, state.vertices @ f.T)
    return out.state.energy, out.model.virial_stress(out.state.vertices, out.state.box)[0, 1]


@pytest.mark.parametrize("s0,r,scale", [(3.6, 1.0, 1.0), (3.7, 10.0, 1.04)])
def test_the_hessian_shear_modulus_is_the_finite_shear_and_virial_slope(disordered, s0, r,
                                                                        scale):
    relaxed = relax(disordered, s0, r, disordered.box * scale)
    got = relaxed.model.moduli(relaxed.state)
    area = relaxed.model.box_area(relaxed.state.box)
    h = 2e-4
    (em, sm), (ep, sp) = _finite_shear(relaxed, -h), _finite_shear(relaxed, h)
    e0 = relaxed.state.energy
    assert got["shear_modulus"] == pytest.approx((ep - 2 * e0 + em) / h**2 / area, rel=2e-4)
    assert got["shear_modulus"] == pytest.approx((sp - sm) / (2 * h), rel=2e-5)
    assert got["shear_stress"] == pytest.approx(got["virial_shear_stress"], abs=1e-12)
    assert got["isotropic_stress"] == pytest.approx(got["virial_isotropic_stress"], abs=1e-12)
    # the bulk modulus: the isotropic stress's response to ln A, relaxed
    stress = []
    for k in (-1, 1):
        f = np.exp(k * h / 2) * np.eye(2)
        out = relax(relaxed.model.tiling, s0, r, f @ relaxed.state.box,
                    relaxed.state.vertices @ f.T)
        stress.append(out.model.moduli(out.state)["virial_isotropic_stress"])
    assert got["bulk_modulus"] == pytest.approx((stress[1] - stress[0]) / (2 * h), rel=2e-5)
    assert got["shear_modulus"] < got["affine_shear_modulus"]


@pytest.mark.parametrize("s0,r,eps", [(3.6, 1.0, 0.0), (3.65, 10.0, 0.0), (3.6, 1.0, 0.05)])
def test_the_honeycomb_shear_modulus_is_the_relaxed_18_cell_reference(s0, r, eps):
    """Against the independent tiling (reference/tiling.py: its own cells and energy) under
    finite simple shears, every vertex relaxed; at eps = 0 (no pre-stress) also against the
    mean field's non-affine modulus."""
    size = vm.ground_state_size(s0, r) * (1 + eps)
    tiling = honeycomb(3, 3)
    relaxed = relax(tiling, s0, r, size * tiling.box)
    got = relaxed.model.moduli(relaxed.state)["shear_modulus"]
    ref = HexTiling(3, 3)

    def energy(gamma):
        f = np.array([[1.0, gamma], [0.0, 1.0]])
        box = f @ np.diag(ref.box0 * size)
        res = minimize(lambda flat: ref.energy_and_gradient(flat, box, s0, r)[:2],
                       ((ref.x0 * size) @ f.T).ravel(), jac=True, method="L-BFGS-B",
                       options={"gtol": 1e-13, "ftol": 1e-16, "maxiter": 20000})
        return res.fun

    h = 3e-4
    want = (energy(-h) - 2 * energy(0.0) + energy(h)) / h**2 / (ref.ncells * size**2)
    assert got == pytest.approx(want, rel=1e-4)
    if eps == 0.0:
        assert got == pytest.approx(vm.nonaffine_shear_modulus(0.0, s0, r), rel=1e-9)


def test_relaxation_converges_from_perturbed_starts(disordered):
    base = relax(disordered, 3.6, 1.0, disordered.box)
    rng = np.random.default_rng(5)
    for _ in range(2):
        start = disordered.vertices + 0.05 * rng.normal(size=disordered.vertices.shape)
        again = relax(disordered, 3.6, 1.0, disordered.box, start)
        assert again.state.force < 1e-10
        assert again.state.energy == pytest.approx(base.state.energy, rel=1e-12)
        a1, p1 = base.model.areas_perimeters(base.state.vertices, base.state.box)
        a2, p2 = again.model.areas_perimeters(again.state.vertices, again.state.box)
        assert np.max(np.abs(a1 - a2)) < 1e-8 and np.max(np.abs(p1 - p2)) < 1e-8


def test_bad_arguments_are_refused_naming_them(disordered):
    with pytest.raises(ValueError, match="ncells = 2"):
        random_tiling(2, 0)
    with pytest.raises(TypeError, match="seed must be an integer"):
        random_tiling(16, 0.5)
    with pytest.raises(ValueError, match="s0 = -1.0"):
        PeriodicModel(disordered, -1.0)
    with pytest.raises(TypeError, match="r must be a real number"):
        PeriodicModel(disordered, 3.7, "1")
    with pytest.raises(ValueError, match="backend = 'c'"):
        PeriodicModel(disordered, 3.7, backend="c")


def test_the_sweep_table_is_the_same_whatever_the_number_of_workers():
    pytest.importorskip("distributed")
    from simulation.sweep import Plan, run

    plan = Plan(onset_cells=(), onset_lloyd_cells=(), seeds=(0, 1), rest_cells=(16,),
                rest_large=(), rest_s0=(4.8,), strain_cells=(), shear_cells=(),
                honeycomb_cells=0, backend="numpy")
    # in-process workers (threads): a worker process would import the package anew
    one = run(plan, workers=1, progress=False, processes=False)
    two = run(plan, workers=2, progress=False, processes=False)
    assert [(r["kind"], r["seed"]) for r in one] == [("rest", 0), ("rest", 1)]
    assert one == two


def test_the_honeycomb_onset_is_the_regular_hexagon():
    from simulation.sweep import Task, onset

    row = onset(Task("onset", 6, -1, backend="numpy"))[0]  # 6 hexagons
    assert row["fewest_sides"] == 6 and row["at_bound"]
    assert row["s0c_lower"] == pytest.approx(vm.isoperimetric_quotient(6), abs=1e-12)
    assert row["s0c_upper"] - row["s0c_lower"] <= 5e-3 + 1e-12


@pytest.mark.parametrize("s0,eps", [(3.9, (0.0, 0.1)), (3.6, (-0.05, 0.0))])
def test_the_honeycomb_critical_strain_is_the_mean_field_one(s0, eps):
    """The sweep's bisected critical strain of 6 hexagons (about their own rest size) brackets
    the mean field's eps*(s0, r): dilated out of the floppy state at s0 = 3.9, compressed into
    it at s0 = 3.6."""
    from simulation.sweep import Task, strain

    rows = strain(Task("strain", 6, -1, s0, 1.0, "numpy"), eps)
    critical = [row for row in rows if row["kind"] == "critical"]
    assert len(critical) == 1 and not critical[0]["rigid_below"]
    star = float(vm.critical_strain(s0, 1.0))
    assert critical[0]["eps_lower"] <= star <= critical[0]["eps_upper"]
    assert critical[0]["eps_upper"] - critical[0]["eps_lower"] <= 4e-3 + 1e-12
