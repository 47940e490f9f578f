"""Fig. 2 A-D of the paper from the generated package only (vmelastic + matplotlib).

A: bulk modulus against compression, incompatible regime (s0 = 3.6), r = 1, 10, 100.
B: bulk modulus against dilation, compatible regime (s0 = 3.9), r = 1, 10, 100.
C: Delta K = K(+|eps|) - K(-|eps|) against s0 for several strain magnitudes (r = 10).
D: critical shape index of pentagons against N (cells of unit mean area on a sphere of
   radius sqrt(N/4 pi)): the paper's printed eq. (25), the corrected first-order formula, the
   fourth-order series of the same straight-edged model, and two exact geodesic pentagons.
   No simulation data is public, so none is shown (the paper's plot D digitised nothing we
   could check).
Hexagons in the main-text orientation for A-C; the critical strain is marked. Run: make figures.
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


def _save(fig, name: str) -> None:
    save(fig, OUT / name)


def panel_a() -> None:
    s0 = 3.6
    eps = -np.logspace(-6, -0.7, 1201)
    fig, ax = plt.subplots(figsize=(4, 3))
    for r, c in zip(RS, COLOURS, strict=True):
        ax.plot(-eps, vm.bulk_modulus(eps, s0, r), color=c, label=f"r = {r:g}")
        es = vm.critical_strain(s0, r)
        ax.axvline(-es, color=c, ls=":", lw=1)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"compression $-\epsilon$")
    ax.set_ylabel(r"$K(\epsilon)$")
    ax.set_title(rf"A: incompatible, $s_0 = {s0}$ (dotted: $\epsilon_*$)", fontsize=9)
    ax.legend(fontsize=8)
    _save(fig, "fig2A")


def panel_b() -> None:
    s0 = 3.9
    eps = np.linspace(0.0, 0.1, 801)
    fig, ax = plt.subplots(figsize=(4, 3))
    for r, c in zip(RS, COLOURS, strict=True):
        ax.plot(eps, vm.bulk_modulus(eps, s0, r), color=c, label=f"r = {r:g}")
    ax.axvline(vm.critical_strain(s0, 1.0), color="k", ls=":", lw=1,
               label=r"$\epsilon_* = s_0/s_0^* - 1$ (all r)")
    ax.set_yscale("log")
    ax.set_xlabel(r"dilation $\epsilon$")
    ax.set_ylabel(r"$K(\epsilon)$")
    ax.set_title(rf"B: compatible, $s_0 = {s0}$", fontsize=9)
    ax.legend(fontsize=8)
    _save(fig, "fig2B")


def panel_c() -> None:
    r = 10.0
    s0 = np.linspace(3.55, 3.9, 1401)
    fig, ax = plt.subplots(figsize=(4, 3))
    for strain in (0.002, 0.01, 0.03):
        ax.plot(s0, vm.bulk_modulus_asymmetry(strain, s0, r), label=rf"$|\epsilon| = {strain}$")
    ax.axvline(vm.isoperimetric_quotient(6), color="k", ls=":", lw=1, label=r"$s_0^*(6)$")
    ax.set_yscale("log")
    ax.set_xlabel(r"$s_0$")
    ax.set_ylabel(r"$\Delta K = K(|\epsilon|) - K(-|\epsilon|)$")
    ax.set_title(rf"C: asymmetry, $r = {r:g}$", fontsize=9)
    ax.legend(fontsize=8)
    _save(fig, "fig2C")


def panel_d() -> None:
    cells = np.logspace(np.log10(12), 3, 400)
    sstar = vm.isoperimetric_quotient(5)
    radius2 = 1 / vm.polygon_moment(1.0, 5, m=0)  # unit-area flat pentagon: R^2 = 1/2.3776
    kappa = 4 * np.pi / cells * radius2
    fig, ax = plt.subplots(figsize=(4.4, 3.2))
    ax.plot(cells, vm.printed.printed_pentagon_shape_index(cells), "k--",
            label="paper, eq. (25) as printed")
    ax.plot(cells, vm.sphere_critical_shape_index(cells, order=1), color="tab:blue",
            label="corrected first order")
    ax.plot(cells, vm.sphere_critical_shape_index(cells, order=4), color="tab:cyan", ls=":",
            label="same model, 4th order")
    ax.plot(cells, sstar * np.sqrt(vm.geodesic_area_ratio(kappa, n=5)), color="tab:red",
            label="geodesic pentagon, same $R$ (exact)")
    ax.plot(cells, vm.sphere_geodesic_shape_index(cells), color="tab:green",
            label="geodesic pentagon, own $P/\\sqrt{A}$ (exact)")
    ax.axhline(sstar, color="0.6", lw=0.8)
    ax.set_xscale("log")
    ax.set_xlabel("N (cells on the sphere)")
    ax.set_ylabel(r"$s_0^{\mathrm{critical}}$, pentagons")
    ax.set_title("D: curvature shift (no simulation data shown: none is public)", fontsize=8)
    ax.legend(fontsize=6.5)
    _save(fig, "fig2D")


if __name__ == "__main__":
    panel_a()
    panel_b()
    panel_c()
    panel_d()
    print("wrote", ", ".join(sorted(p.name for p in OUT.glob("fig2*.*"))))
