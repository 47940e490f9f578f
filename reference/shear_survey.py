"""The measured shear and bulk moduli at a set of states, from both references: the
vertex-built cell (polygon.stress_moduli, tilt held, 40 digits) and the relaxed periodic
honeycomb under exact simple shear (tiling.simple_shear_response). Prints Markdown tables.

    OPENBLAS_NUM_THREADS=1 python -m reference.shear_survey [mx my ...]

(the tilings' matrices are small: BLAS threads only contend on a busy machine). Each pair
mx my after the first adds a supercell HexTiling(mx, my); default 3 3 and 6 6.
"""

from __future__ import annotations

import sys

import mpmath
import numpy as np

from . import polygon as exact
from .tiling import GAMMAS, HexTiling, dilation_bulk_modulus, simple_shear_response

#: (s0, r, eps, eps counted from eps*)
STATES = [(3.6, 1, "0", False), (3.6, 10, "0", False), (3.6, 1, "0.05", False),
          (3.6, 1, "0.01", True), (3.9, 1, "0.02", True), (3.9, 10, "0.02", True),
          (3.6, 1, "-0.1", False), (3.9, 1, "-0.05", False)]


def _rel(a, b):
    return abs(a - b) / max(abs(a), abs(b))


def survey(tilings) -> None:
    print("| s0 | r | eps | eps* | theta | polygon: simple shear = B33 | min, max pure shear |"
          " iso. stress | bulk B | A d2E/dA2 | E | nu |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    rows = []
    for s0, r, eps, star in STATES:
        with mpmath.workdps(40):
            s0m, rm = mpmath.mpf(s0), mpmath.mpf(r)
            ell = exact.ground_state_size(s0m, rm, 6)
            es = exact.critical_strain(s0m, ell, 6)
            e = mpmath.mpf(eps) + (es if star else 0)
            m = exact.stress_moduli(e, s0m, rm, 6, mpmath.pi / 2)
        lo, hi = m["shear_principal"]
        print(f"| {s0} | {r} | {float(e):+.6f} | {float(es):+.6f} | {float(m['theta']):.6f} |"
              f" {float(m['simple_shear']):.10g} | {float(lo):.3g}, {float(hi):.10g} |"
              f" {float(m['isotropic_stress']):.10g} | {float(m['bulk']):.10g} |"
              f" {float(m['bulk_energy']):.10g} | {float(m['youngs']):.6g} |"
              f" {float(m['poisson']):.6g} |")
        rows.append((s0, r, e, m))
    print()
    print("| s0 | r | eps | cells | start | mu: d2E/dg2/A | virial slope | Schur C_xyxy |"
          " B33 | affine | iso. stress | bulk B | A d2E/dA2 | rel. diff (E, virial vs Schur) |"
          " E(g) spread | K null / neg. |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for s0, r, e, m in rows:
        theta = float(m["theta"])
        size = float(m["area"]) ** 0.5
        shape = np.array([[1.0, np.tan(theta)], [0.0, 1.0]])
        starts = [("tilted" if theta else "regular", {"shape": shape})]
        if theta:
            starts += [("regular", {}), ("regular + noise 0.02", {"noise": 0.02})]
        gammas = tuple(10 * g for g in GAMMAS) if theta else GAMMAS
        for tiling in tilings:
            for label, kwargs in starts:
                d = simple_shear_response(tiling, size, s0, r, gammas=gammas, **kwargs)
                bulk = dilation_bulk_modulus(tiling, size, s0, r, **kwargs)
                lam = d["hessian_eigenvalues"]
                null = int(np.sum(np.abs(lam) < 1e-9 * lam[-1]))
                neg = int(np.sum(lam < -1e-9 * lam[-1]))
                mu = d["hessian"]
                print(f"| {s0} | {r} | {float(e):+.6f} | {tiling.ncells} | {label} |"
                      f" {d['energy']:.10g} | {d['virial']:.10g} | {mu:.10g} |"
                      f" {d['hessian_b33']:.10g} | {d['affine']:.10g} |"
                      f" {d['isotropic_stress']:.10g} | {d['bulk']:.10g} | {bulk:.10g} |"
                      f" {_rel(d['energy'], mu):.1e}, {_rel(d['virial'], mu):.1e} |"
                      f" {np.ptp(d['energies']):.1e} | {null} / {neg} |")


def main(argv) -> None:
    sizes = [int(a) for a in argv] or [3, 3, 6, 6]
    survey([HexTiling(mx, my) for mx, my in zip(sizes[::2], sizes[1::2], strict=True)])


if __name__ == "__main__":
    main(sys.argv[1:])
