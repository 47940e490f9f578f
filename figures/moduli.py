"""The mean-field cell's finite elasticity beyond the bulk modulus (make figures).

The moduli a mechanical test measures (stress-response moduli of the pre-stressed state,
derive/physics/moduli.py) of the hexagon in the main-text orientation against the pre-strain
eps, in the incompatible (s0 = 3.6) and the compatible (s0 = 3.9) regime, r = 1, 10, 100; the
critical strain is dotted. Each row draws three responses:

* solid: affine, the tilt held at the state's theta* (the cell follows the tissue);
* dash-dotted: the tilt relaxed at each increment (the paper's protocol for its K);
* dashed: the honeycomb with its sublattice shift relaxed (non-affine).

Rows: the bulk modulus; the shear modulus (affine: the softest pure shear over the axis, the
stiffest in thin lines; tilt relaxed: the pure shear along the axes; non-affine); Young's
modulus and Poisson's ratio of uniaxial stress along x (affine and non-affine). Below eps* the
tilted cell has a pure shear of zero cost: the softest shear modulus is 0, Young's modulus 0
and Poisson's ratio 1. A curve is drawn only where the state's stress-response tensor is
positive semi-definite (bulk modulus and softest shear modulus >= 0); nothing is masked in
the states drawn, since the rigid branch is positive definite (K = a + r s0* (s0* - D)/4,
mu = 3 r D s0*/8 with D > 0) and the floppy one semi-definite.

From the generated package only. Writes figures/fig_moduli.png and .pdf, and the curves'
values as figures/fig_moduli.csv (tests/physics/test_moduli.py compares them with the functions).
"""

from __future__ import annotations

import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import vmelastic as vm  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from output import save  # noqa: E402 - figures/output.py

OUT = Path(__file__).resolve().parent
S0S = (3.6, 3.9)
RS = (1.0, 10.0, 100.0)
COLOURS = ("tab:blue", "tab:orange", "tab:green")
EPS = np.linspace(-0.15, 0.15, 601)
#: (row label, [(function, line style, legend)]): the functions each row draws
ROWS = (
    (r"bulk modulus $K$", [("tensor_bulk_modulus", "-", "affine (tilt held)"),
                           ("relaxed_bulk_modulus", "-.", "tilt relaxed"),
                           ("nonaffine_bulk_modulus", "--", "non-affine")]),
    (r"shear modulus $\mu$", [("softest_shear_modulus", "-", "affine, softest axis"),
                              ("stiffest_shear_modulus", "-", None),
                              ("relaxed_shear_modulus", "-.", "tilt relaxed, axes"),
                              ("nonaffine_shear_modulus", "--", "non-affine")]),
    (r"Young's modulus $E_Y$", [("youngs_modulus", "-", "affine"),
                                ("nonaffine_youngs_modulus", "--", "non-affine")]),
    (r"Poisson's ratio $\nu$", [("poissons_ratio", "-", "affine"),
                                ("nonaffine_poissons_ratio", "--", "non-affine")]),
)
COLUMNS = ("s0", "r", "eps", *(name for _, curves in ROWS for name, _, _ in curves))
#: which stability mask applies to each function: the affine or the non-affine tensor's
AFFINE_STABLE = ("tensor_bulk_modulus", "softest_shear_modulus")
NONAFFINE_STABLE = ("nonaffine_bulk_modulus", "nonaffine_shear_modulus")


def curves(s0: float, r: float, eps: np.ndarray = EPS) -> dict[str, np.ndarray]:
    """Every drawn function at (eps, s0, r), NaN where its tensor is not positive
    semi-definite."""
    out = {name: np.array(getattr(vm, name)(eps, s0, r), dtype=float)
           for _, row in ROWS for name, _, _ in row}
    stable = {kind: np.logical_and.reduce([out[name] >= 0 for name in names])
              for kind, names in (("affine", AFFINE_STABLE), ("nonaffine", NONAFFINE_STABLE))}
    for name, values in out.items():
        values[~stable["nonaffine" if name.startswith("nonaffine") else "affine"]] = np.nan
    return out


def figure(out: Path = OUT) -> None:
    fig, axes = plt.subplots(len(ROWS), 2, figsize=(7.2, 9.6), sharex=True)
    table = []
    for col, s0 in enumerate(S0S):
        for r, colour in zip(RS, COLOURS, strict=True):
            values = curves(s0, r)
            table += [[s0, r, e, *(values[name][k] for name in COLUMNS[3:])]
                      for k, e in enumerate(EPS)]
            for row, (_, drawn) in enumerate(ROWS):
                ax = axes[row, col]
                for name, style, legend in drawn:
                    thin = name == "stiffest_shear_modulus"
                    ax.plot(EPS, values[name], color=colour, ls=style, lw=0.5 if thin else 1,
                            label=legend if r == RS[0] else None)
                ax.axvline(vm.critical_strain(s0, r), color=colour, ls=":", lw=0.8)
        for row, (label, _) in enumerate(ROWS):
            ax = axes[row, col]
            ax.axhline(0, color="0.7", lw=0.6)
            ax.set_ylabel(label)
            if row < 3:
                ax.set_yscale("symlog", linthresh=0.01)
                ax.set_ylim(bottom=0)  # every drawn modulus is >= 0
            else:
                ax.set_ylim(-0.2, 1.1)
        regime = "incompatible" if s0 < vm.isoperimetric_quotient(6) else "compatible"
        axes[0, col].set_title(rf"{regime}, $s_0 = {s0}$", fontsize=9)
        axes[-1, col].set_xlabel(r"pre-strain $\epsilon$")
    for row in range(len(ROWS)):
        axes[row, 0].legend(fontsize=6, loc="best")
    fig.suptitle(r"dotted: $\epsilon_*$; blue, orange, green: $r$ = 1, 10, 100", fontsize=8)
    save(fig, out / "fig_moduli", dpi=130)
    with open(out / "fig_moduli.csv", "w", newline="") as f:
        writer = csv.writer(f, lineterminator="\n")
        writer.writerow(COLUMNS)
        writer.writerows([[repr(float(x)) for x in row] for row in table])


if __name__ == "__main__":
    figure()
    print("wrote figures/fig_moduli.png, .pdf, .csv")
