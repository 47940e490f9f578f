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
    the hexagon's: the hexagons take P = s0 > their own minimum. Just above the pentagon's
    index the tiling relaxes to zero energy; just below, isoperimetry keeps every pentagon's
    perimeter above s0 (its relaxed energy only comes down towards a positive minimum, so a
    short relaxation shows it; a bisection to the threshold is test_dodecahedron's)."""
    tiling = goldberg(t_number)
    cells = len(tiling.cells)
    pentagon = float(vm.sphere_geodesic_shape_index(cells, n=5))
    hexagon = float(vm.sphere_geodesic_shape_index(cells, n=6))
    model = SphereModel(tiling)
    above, _ = model.relax(pentagon + 1e-3, stop_below=1e-2 * E_ZERO * cells)
    assert above / cells < E_ZERO
    below, _ = model.relax(pentagon - 1e-3, maxiter=1000)
    assert below / cells > E_ZERO
    assert pentagon + 1e-3 < float(vm.isoperimetric_quotient(n=5))  # below the flat s0*(5)
    assert hexagon < pentagon - 1e-3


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


def test_the_compiled_and_numpy_kernels_give_the_same_energy_and_gradient():
    tiling = goldberg(3)
    numpy_model, compiled_model = (SphereModel(tiling, backend=b) for b in ("numpy", "compiled"))
    x = numpy_model.x0(jitter=0.05, seed=2)
    e_np, g_np = numpy_model.energy_and_gradient(x, 3.7)
    e_c, g_c = compiled_model.energy_and_gradient(x, 3.7)
    assert abs(e_np - e_c) <= 8 * np.finfo(float).eps * e_np
    assert np.max(np.abs(g_np - g_c)) <= 64 * np.finfo(float).eps * np.max(np.abs(g_np))


def test_an_unknown_backend_is_refused():
    with pytest.raises(ValueError, match="backend = 'gpu'"):
        SphereModel(goldberg(1), backend="gpu")


def test_both_backends_refuse_the_same_folded_triangle():
    """The unchecked compiled route checks the solid angle's precondition itself: the same
    triangle the checked kernel refuses gives the line search's 'too high' energy."""
    from simulation.sphere import _forward

    folded = np.array([[1.0, 0.0, 0.0], [-1.0, 0.01, 0.0], [0.0, -1.0, 0.0]])
    with pytest.raises(ValueError, match=r"1 \+ cos\(ab\)"):
        vm.sphere.triangle_solid_angle_with_gradient(*folded.ravel())
    with pytest.raises(ValueError, match="solid-angle"):
        _forward(folded, np.array([[0, 1, 2]]))
    _forward(np.eye(3), np.array([[0, 1, 2]]))  # an octant: denominator 1
    for backend in ("numpy", "compiled"):
        model = SphereModel(goldberg(1), backend=backend)
        x = model.x0().reshape(-1, 3)
        x[0] = 0.0  # a vertex at the centre has no direction
        assert model.energy_and_gradient(x.ravel(), 3.6)[0] == 1e30


def _sweep_module():
    """figures/sphere.py, importable by the pool's workers."""
    from tests.conftest import script

    return script("figures/sphere.py", "sphere_sweep")


def test_the_sweep_table_is_the_same_whatever_the_number_of_processes():
    sweep = _sweep_module()
    todo = [("ordered", 1), ("disordered", 50, 1)]
    serial = sweep.sweep(todo, jobs=1)
    assert [row["cells"] for row in serial] == [12, 50]
    assert sweep.sweep(todo, jobs=2) == serial
    assert sweep.tasks(12) == [("ordered", 1)]
    assert ("disordered", 1000, 2) in sweep.tasks(1002)


def test_the_disordered_aggregates_are_the_mean_and_spread_over_seeds():
    sweep = _sweep_module()
    rows = [{"kind": "disordered", "cells": 50, "s0c": v, "fewest_sides": k}
            for v, k in ((4.0, 4), (4.2, 3), (4.4, 3))]
    rows.append({"kind": "ordered", "cells": 50, "s0c": 1.0, "fewest_sides": 5})
    (agg,) = sweep.aggregates(rows)
    assert agg["seeds"] == 3 and agg["fewest_sides"] == {"3": 2, "4": 1}
    assert agg["mean"] == pytest.approx(4.2) and agg["std"] == pytest.approx(0.2)
    assert (agg["least"], agg["largest"]) == (4.0, 4.4)


def test_the_committed_table_puts_every_goldberg_threshold_at_the_geodesic_pentagon():
    """The table make sphere wrote (and the errata read): each ordered tiling's bracket holds
    the regular geodesic pentagon's shape index; each disordered one lies at or above its
    fewest-sided cell's regular geodesic polygon."""
    from derive.paper.sphere import load_table

    rows = load_table()
    ordered = [r for r in rows if r["kind"] == "ordered"]
    assert len(ordered) >= 5
    for row in ordered:
        pentagon = float(vm.sphere_geodesic_shape_index(row["cells"], n=5))
        assert row["lower"] - 1e-9 <= pentagon <= row["upper"] + 1e-9, row["tiling"]
    for row in rows:
        if row["kind"] == "disordered":
            fewest = float(vm.sphere_geodesic_shape_index(row["cells"], n=row["fewest_sides"]))
            assert row["upper"] >= fewest - 1e-9, row["tiling"]


@pytest.mark.parametrize(("text", "message"), [
    ("{not json", "not a readable JSON table"),
    ('{"rows": []}', "no 'rows' list"),
    ('{"rows": [{"tiling": "t", "kind": "ordered", "cells": 12, "s0c": NaN, "error": 0.1, '
     '"fewest_sides": 5}]}', "s0c = nan is not a finite float"),
    ('{"rows": [{"tiling": "t", "kind": "ordered", "cells": true, "s0c": 3.5, "error": 0.1, '
     '"fewest_sides": 5}]}', "cells = True is not a finite int"),
    ('{"rows": [{"tiling": "t", "kind": "odd", "cells": 12, "s0c": 3.5, "error": 0.1, '
     '"fewest_sides": 5}]}', "kind = 'odd'"),
    ('{"rows": [{"tiling": "t", "kind": "ordered", "cells": 3, "s0c": 3.5, "error": 0.1, '
     '"fewest_sides": 5}]}', "cells = 3"),
])
def test_a_bad_thresholds_table_is_refused_naming_the_file_and_field(tmp_path, text, message):
    from derive.paper.sphere import load_table

    path = tmp_path / "thresholds.json"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(ValueError, match="thresholds.json") as err:
        load_table(path)
    assert message in str(err.value)


def test_the_errata_cache_key_follows_the_thresholds_table(tmp_path, monkeypatch):
    import derive.paper as paper
    from derive.pipeline.run import _errata_data

    (tmp_path / "figures").mkdir()
    table = tmp_path / paper.DATA[0]
    monkeypatch.setattr(paper, "ROOT", tmp_path)
    missing = ["missing"] * len(paper.DATA)  # every data file the errata read
    assert _errata_data() == missing
    table.write_text('{"rows": []}', encoding="utf-8")
    first = _errata_data()
    assert first[0] != "missing" and first[1:] == missing[1:]
    table.write_text('{"rows": [] }', encoding="utf-8")
    assert _errata_data()[0] != first[0]


def test_the_arc_kernels_hold_at_antipodal_and_coincident_directions():
    """The half-angle form gives pi at exactly antipodal vertices (the chord form rounded
    its arcsine's argument above 1 there: NaN), and the gradient bundle refuses directions
    that coincide or are antipodal to rounding, which it once let through to divide by an
    exact 0 (b = 3 a, b = -a)."""
    a = np.array([-0.5, 0.5, 0.5])
    with np.errstate(all="raise", under="ignore"):
        assert vm.sphere.arc_angle(*a, *(-a / 2)) == pytest.approx(np.pi, rel=1e-15)
        c = np.array([1e-3, -15.0, 3.0])
        for first, second in ((a, 3 * a), (a, -a), (c, -c), (c, 3 * c)):
            with pytest.raises(ValueError, match="coincident or antipodal"):
                vm.sphere.arc_angle_with_gradient(*first, *second)
        near = vm.sphere.arc_angle_with_gradient(*a, *(-a + [1e-9, 0.0, 0.0]))
        assert all(np.isfinite(near)) and near[0] == pytest.approx(np.pi, abs=1e-8)


def test_a_partial_sweep_never_replaces_the_committed_table_unasked(tmp_path):
    sweep = _sweep_module()
    assert sweep.destination(1002, None, False) == sweep.OUT  # the full sweep: figures/
    assert sweep.destination(12, None, False) == sweep.PARTIAL_OUT
    assert sweep.destination(12, str(tmp_path), False) == tmp_path
    with pytest.raises(ValueError, match="partial sweep .* replace the committed "
                                         "sphere_thresholds.json"):
        sweep.destination(12, str(sweep.OUT), False)
    assert sweep.destination(12, str(sweep.OUT), True) == sweep.OUT


def _ignoring_interrupts() -> None:
    """What a shell's background job or a careless parent passes on through exec."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})


@pytest.mark.parametrize("inherited", [None, _ignoring_interrupts], ids=["as-is", "ignored"])
def test_an_interrupted_sweep_stops_its_workers_at_once_and_writes_nothing(tmp_path, inherited):
    import signal
    import subprocess
    import sys

    from tests.conftest import REPO

    proc = subprocess.Popen([sys.executable, "figures/sphere.py", "--max-cells", "50",
                             "--jobs", "2", "--out", str(tmp_path)], cwd=REPO,
                            stderr=subprocess.PIPE, text=True, preexec_fn=inherited)
    first = proc.stderr.readline()  # a worker is relaxing a tiling
    assert first.strip(), first
    proc.send_signal(signal.SIGINT)  # to the parent alone
    err = first + proc.stderr.read()
    assert proc.wait(timeout=60) == 130, err
    assert err.strip().splitlines()[-1] == "figures/sphere.py: interrupted; nothing written"
    assert "Traceback" not in err and list(tmp_path.iterdir()) == []
