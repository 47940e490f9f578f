"""The disordered periodic vertex model against the mean field (make tissue).

Runs the sweep of simulation/sweep.py on dask (a local cluster of ``--workers`` processes, or
the scheduler at ``--address``), writes figures/tissue_sweep.json and .csv (rows sorted by
task: the same whatever the number of workers), and draws figures/fig_tissue.png/.pdf: the
disordered counterpart of Fig. 2 A-B (bulk and shear moduli against strain, s0 = 3.6 and 3.9,
r = 1 and 10) beside the mean-field bulk modulus from the generated package, and the moduli at
rest against s0. ``--plot-only`` redraws from the committed table.
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import vmelastic as vm  # noqa: E402

sys.path[:0] = [str(Path(__file__).resolve().parent.parent), str(Path(__file__).resolve().parent)]
from output import save  # noqa: E402 - figures/output.py

from simulation.sweep import Plan, plan_dict, run  # noqa: E402

OUT = Path(__file__).resolve().parent
TABLE = OUT / "tissue_sweep.json"


def write(rows: list[dict], plan: Plan) -> None:
    TABLE.write_text(json.dumps({"plan": plan_dict(plan), "rows": rows}, indent=1,
                                sort_keys=True) + "\n")
    keys = sorted({k for row in rows for k in row})
    with open(OUT / "tissue_sweep.csv", "w", newline="") as handle:
        out = csv.DictWriter(handle, fieldnames=keys, lineterminator="\n")
        out.writeheader()
        for row in rows:
            out.writerow({k: (f"{v:.10g}" if isinstance(v, float) else v)
                          for k, v in row.items()})


def _paper_bulk(row: dict) -> float:
    """The paper's K = (1/2 ell^2) d^2 e/d eps^2 (e per cell, eps on the cell side) from the
    stress-response K = A d^2E/dA^2 and the isotropic stress sigma = dE/dA: 2 K + sigma."""
    return 2 * row["bulk_modulus"] + row["isotropic_stress"]


def _mean_spread(rows, key, by):
    xs = sorted({r[by] for r in rows})
    mean = [np.mean([key(r) for r in rows if r[by] == x]) for x in xs]
    spread = [np.std([key(r) for r in rows if r[by] == x]) for x in xs]
    return np.array(xs), np.array(mean), np.array(spread)


def draw(rows: list[dict]) -> None:
    strain = [r for r in rows if r["kind"] == "strain"]
    fig, axes = plt.subplots(2, 3, figsize=(12, 6.5))
    colours = {1.0: "tab:blue", 10.0: "tab:red"}
    for col, s0 in enumerate((3.6, 3.9)):
        eps = np.linspace(-0.3, 0.1, 801)
        for r, c in colours.items():
            axes[0, col].plot(eps, vm.bulk_modulus(eps, s0, r), color=c, lw=1,
                              label=f"mean field, r = {r:g}")
            axes[0, col].axvline(vm.critical_strain(s0, r), color=c, ls=":", lw=1)
            for n, marker in ((64, "s"), (256, "o")):
                sel = [q for q in strain if q["s0"] == s0 and q["r"] == r
                       and q["ncells"] == n and q["seed"] >= 0]
                if not sel:
                    continue
                x, m, sd = _mean_spread(sel, _paper_bulk, "eps")
                axes[0, col].errorbar(x, m, sd, color=c, marker=marker, ls="none", ms=4,
                                      label=f"disordered N = {n}, r = {r:g}")
                x, m, sd = _mean_spread(sel, lambda q: q["shear_modulus"], "eps")
                axes[1, col].errorbar(x, m, sd, color=c, marker=marker, ls="-", ms=4,
                                      label=f"disordered N = {n}, r = {r:g}")
            hc = [q for q in strain if q["s0"] == s0 and q["r"] == r and q["seed"] < 0]
            if hc:
                x, m, _ = _mean_spread(hc, lambda q: q["shear_modulus"], "eps")
                axes[1, col].plot(x, m, color=c, marker="*", ls="--", lw=1,
                                  label=f"honeycomb (18 cells), r = {r:g}")
        axes[0, col].set_yscale("log")
        axes[0, col].set_title(rf"bulk modulus, $s_0 = {s0}$ (paper's K; dotted: $\epsilon_*$)",
                               fontsize=9)
        axes[1, col].set_title(rf"shear modulus $\mu$ (stress response), $s_0 = {s0}$",
                               fontsize=9)
        axes[1, col].set_xlabel(r"isotropic strain $\epsilon$ about the rest size")
        for ax in axes[:, col]:
            ax.legend(fontsize=6)
    rest = [r for r in rows if r["kind"] == "rest"]
    for n, marker in ((64, "s"), (256, "o"), (1024, "^")):
        sel = [q for q in rest if q["ncells"] == n and q["seed"] >= 0]
        if sel:
            x, m, sd = _mean_spread(sel, lambda q: q["shear_modulus"], "s0")
            axes[0, 2].errorbar(x, m, sd, marker=marker, ms=4, label=f"disordered N = {n}")
            x, m, sd = _mean_spread(sel, lambda q: q["energy_per_cell"], "s0")
            axes[1, 2].errorbar(x, m, sd, marker=marker, ms=4, label=f"disordered N = {n}")
    hc = [q for q in rest if q["seed"] < 0]
    if hc:
        x, m, _ = _mean_spread(hc, lambda q: q["shear_modulus"], "s0")
        axes[0, 2].plot(x, m, "k*--", lw=1, label="honeycomb (18 cells)")
        x, m, _ = _mean_spread(hc, lambda q: q["energy_per_cell"], "s0")
        axes[1, 2].plot(x, m, "k*--", lw=1, label="honeycomb (18 cells)")
    for ax in axes[:, 2]:
        ax.axvline(vm.isoperimetric_quotient(6), color="k", ls=":", lw=1)
        ax.axvline(vm.isoperimetric_quotient(5), color="grey", ls=":", lw=1)
        ax.legend(fontsize=6)
    axes[0, 2].set_title(r"at rest (mean area 1), r = 1: $\mu$ (dotted: $s_0^*(6)$, $s_0^*(5)$)",
                         fontsize=9)
    axes[1, 2].set_title("energy per cell at rest, r = 1", fontsize=9)
    axes[1, 2].set_yscale("log")
    axes[1, 2].set_xlabel(r"$s_0$")
    fig.tight_layout()
    save(fig, OUT / "fig_tissue")
    plt.close(fig)


def summarise(rows: list[dict]) -> dict:
    """The onsets by N (mean and spread of the bracket's midpoint, and how many sit at the
    fewest-sided cell's bound) and, per (N, s0, r) of the strain sweeps, the bracket of the
    critical strain: the grid strains either side of where the shear modulus (the mean over
    seeds) vanishes."""
    out: dict = {"onset": {}, "critical_strain": {}}
    onsets = [r for r in rows if r["kind"] == "onset"]
    for n in sorted({r["ncells"] for r in onsets}):
        sel = [r for r in onsets if r["ncells"] == n]
        mid = [0.5 * (r["s0c_lower"] + r["s0c_upper"]) for r in sel]
        out["onset"][str(n) + ("-honeycomb" if sel[0]["seed"] < 0 else "")] = {
            "tilings": len(sel), "mean": float(np.mean(mid)), "spread": float(np.std(mid)),
            "fewest_sides": sorted({r["fewest_sides"] for r in sel}),
            "at_bound": sum(r["at_bound"] for r in sel)}
    strain = [r for r in rows if r["kind"] == "strain"]
    for key in sorted({(r["ncells"], r["seed"] < 0, r["s0"], r["r"]) for r in strain}):
        sel = [r for r in strain if (r["ncells"], r["seed"] < 0, r["s0"], r["r"]) == key]
        eps, mu, _ = _mean_spread(sel, lambda q: q["shear_modulus"], "eps")
        rigid = mu > 1e-6
        cross = [(float(eps[i]), float(eps[i + 1])) for i in range(len(eps) - 1)
                 if rigid[i] != rigid[i + 1]]
        name = f"N{key[0]}{'-honeycomb' if key[1] else ''}-s0{key[2]}-r{key[3]:g}"
        out["critical_strain"][name] = {
            "brackets": cross, "mean_field": float(vm.critical_strain(key[2], key[3])),
            "rest_scale": float(np.mean([r["scale"] for r in sel]))}
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=2, help="local dask worker processes")
    parser.add_argument("--address", default=None, help="a dask scheduler to use instead")
    parser.add_argument("--plot-only", action="store_true", help="redraw from the table")
    args = parser.parse_args()
    if args.plot_only:
        rows = json.loads(TABLE.read_text())["rows"]
    else:
        plan = Plan()
        start = time.perf_counter()
        rows = run(plan, workers=args.workers, address=args.address,
                   partial=lambda so_far: write(so_far, plan))
        print(f"sweep: {len(rows)} rows in {time.perf_counter() - start:.0f} s",
              file=sys.stderr)
        write(rows, plan)
    (OUT / "tissue_summary.json").write_text(json.dumps(summarise(rows), indent=1,
                                                        sort_keys=True) + "\n")
    draw(rows)


if __name__ == "__main__":
    main()
