"""The mean-field cell's finite elasticity beyond the bulk modulus (make figures).

Shear moduli (pure shear along the axes and along the diagonals), Young's modulus and
Poisson's ratio of the hexagon in the main-text orientation against the pre-strain eps, in
the incompatible (s0 = 3.6) and the compatible (s0 = 3.9) regime, r = 1, 10, 100; the
critical strain is dotted. The cell follows the tissue (affine, the tilt held at the state's
theta*): derive/physics/moduli.py. Young's modulus and Poisson's ratio have poles where
C22 C33 - C23^2 changes sign (the tensor stops being positive definite there; compatible
regime, r = 1, eps = 0.0333: checked against the vertex-built cell). Dashed: the honeycomb
with its sublattice shift relaxed (non-affine; defined for eps >= eps*, where the regular
tiling is stable to dilation; the relaxed shear modulus is (1 - a)/2 and is shared by both
shear rows). From the generated package only. Writes figures/fig_moduli.png and .pdf.
"""

from __future__ import annotations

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
RS = (1.0, 10.0, 100.0)
COLOURS = ("tab:blue", "tab:orange", "tab:green")
ROWS = (("shear_modulus", r"$\mu$ (axes)"), ("diagonal_shear_modulus", r"$\mu_d$ (diagonals)"),
        ("youngs_modulus", r"$E_Y$"), ("poissons_ratio", r"$\nu$"))
#: the non-affine counterpart of each row (the relaxed honeycomb is isotropic)
NONAFFINE = {"shear_modulus": "nonaffine_shear_modulus",
             "diagonal_shear_modulus": "nonaffine_shear_modulus",
             "youngs_modulus": "nonaffine_youngs_modulus",
             "poissons_ratio": "nonaffine_poissons_ratio"}


def figure(out: Path = OUT) -> None:
    eps = np.linspace(-0.15, 0.15, 1201)
    fig, axes = plt.subplots(len(ROWS), 2, figsize=(7.2, 9.0), sharex=True)
    for col, s0 in enumerate((3.6, 3.9)):
        for row, (name, label) in enumerate(ROWS):
            ax = axes[row, col]
            for r, c in zip(RS, COLOURS, strict=True):
                ax.plot(eps, getattr(vm, name)(eps, s0, r), color=c, lw=1, label=f"r = {r:g}")
                ax.plot(eps, getattr(vm, NONAFFINE[name])(eps, s0, r), color=c, lw=1,
                        ls="--", label="non-affine" if r == RS[-1] else None)
                ax.axvline(vm.critical_strain(s0, r), color=c, ls=":", lw=0.8)
            ax.axhline(0, color="0.7", lw=0.6)
            ax.set_ylabel(label)
            if name != "poissons_ratio":
                ax.set_yscale("symlog", linthresh=0.1)
            else:
                ax.set_ylim(-1.5, 2.5)
            if row == 0:
                regime = "incompatible" if s0 < vm.isoperimetric_quotient(6) else "compatible"
                ax.set_title(rf"{regime}, $s_0 = {s0}$ (dotted: $\epsilon_*$)", fontsize=9)
        axes[-1, col].set_xlabel(r"pre-strain $\epsilon$")
    axes[0, 0].legend(fontsize=7)
    save(fig, out / "fig_moduli", dpi=130)


if __name__ == "__main__":
    figure()
    print("wrote figures/fig_moduli.png, .pdf")
