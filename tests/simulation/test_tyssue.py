"""tyssue, the independent vertex-model simulator, against the periodic vertex model of
simulation/periodic.py: the same starting tiling (reference/tyssue_sheet.py hands it over as
vertices and half-edges only), tyssue's own periodic geometry, energy, gradient and solver.
Skips only where tyssue is not installed (the "tyssue" extra)."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("tyssue")

from reference import tyssue_sheet  # noqa: E402
from simulation.periodic import PeriodicModel, random_tiling, relax  # noqa: E402

pytestmark = [pytest.mark.skipif(not tyssue_sheet.available(),
                                 reason="tyssue's planar solver does not import"),
              # tyssue 1.1.0's planar normals: np.cross of 2-vectors, deprecated in NumPy 2
              pytest.mark.filterwarnings("ignore:Arrays of 2-dimensional vectors")]


def test_tyssue_energy_and_gradient_are_the_models_on_a_strained_perturbed_tiling():
    tiling = random_tiling(16, 3, lloyd=2)
    box = 1.07 * tiling.box  # isotropic strain: tyssue's box is axis-aligned
    rng = np.random.default_rng(11)
    x = tiling.vertices * 1.07 + 0.05 * rng.normal(size=tiling.vertices.shape)
    for s0, r in ((3.6, 1.0), (4.1, 10.0)):
        ours_e, ours_g = PeriodicModel(tiling, s0, r, "numpy").energy_and_gradient(
            x.ravel(), box)
        theirs_e, theirs_g = tyssue_sheet.energy_and_gradient(
            tyssue_sheet.sheet(tiling, s0, r, box, x), tyssue_sheet.model())
        assert theirs_e == pytest.approx(ours_e, rel=1e-13)
        assert np.max(np.abs(theirs_g - ours_g.reshape(-1, 2))) < 1e-12


def test_tyssue_relaxes_the_same_tiling_to_the_same_energy_and_vertices():
    """A Lloyd-relaxed tiling of 64 cells at s0 = 3.6, r = 1 (rigid, no edge collapses: a
    unique minimum up to translation), both relaxed from the tiling's own vertices. The
    N = 256 tiling of make bench is compared the same way there (tyssue's relaxation of it
    costs about a minute)."""
    tiling = random_tiling(64, 0, lloyd=20)
    s0, r = 3.6, 1.0
    ours = relax(tiling, s0, r, tiling.box)
    assert ours.collapsed == 0 and ours.state.force < 1e-10
    energy, force, vertices, _ = tyssue_sheet.relax(tyssue_sheet.sheet(tiling, s0, r),
                                                    tyssue_sheet.model(), gtol=1e-9)
    assert force < 1e-7
    assert energy == pytest.approx(ours.state.energy, rel=1e-12)
    side = np.diag(tiling.box)
    diff = vertices - ours.original_vertices()
    diff -= np.rint(diff / side) * side  # tyssue wraps its vertices into the box
    diff -= diff.mean(axis=0)  # the translation both leave free
    assert np.max(np.abs(diff)) < 1e-6
