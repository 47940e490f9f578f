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

from simulation.sweep import Plan, plan_dict, row_group, run  # noqa: E402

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


_MARKERS = {(64, 0): "s", (256, 0): "o", (64, 20): "D", (256, 20): "^"}


def _label(n: int, lloyd: int) -> str:
    return f"{'Lloyd' if lloyd else 'raw'} N = {n}"


def draw(rows: list[dict]) -> None:
    strain = [r for r in rows if r["kind"] == "strain"]
    fig, axes = plt.subplots(3, 3, figsize=(13, 10))
    colours = {1.0: "tab:blue", 10.0: "tab:red"}
    for col, s0 in enumerate((3.6, 3.9)):
        eps = np.linspace(-0.3, 0.1, 801)
        for r, c in colours.items():
            axes[0, col].plot(eps, vm.bulk_modulus(eps, s0, r), color=c, lw=1,
                              label=f"mean field, r = {r:g}")
            axes[0, col].axvline(vm.critical_strain(s0, r), color=c, ls=":", lw=1)
            for (n, lloyd), marker in _MARKERS.items():
                sel = [q for q in strain if q["s0"] == s0 and q["r"] == r and q["ncells"] == n
                       and q["seed"] >= 0 and q.get("lloyd", 0) == lloyd]
                if not sel:
                    continue
                x, m, sd = _mean_spread(sel, _paper_bulk, "eps")
                axes[0, col].errorbar(x, m, sd, color=c, marker=marker, ls="none", ms=3,
                                      mfc="none" if lloyd else c,
                                      label=f"{_label(n, lloyd)}, r = {r:g}")
                x, m, sd = _mean_spread(sel, lambda q: q["shear_modulus"], "eps")
                axes[1, col].errorbar(x, m, sd, color=c, marker=marker, ls="-", ms=3, lw=0.7,
                                      mfc="none" if lloyd else c,
                                      label=f"{_label(n, lloyd)}, r = {r:g}")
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
        for ax in axes[:2, col]:
            ax.legend(fontsize=5)
    rest = [r for r in rows if r["kind"] == "rest"]
    for n, marker in ((64, "s"), (256, "o"), (1024, "^")):
        sel = [q for q in rest if q["ncells"] == n and q["seed"] >= 0]
        if sel:
            x, m, sd = _mean_spread(sel, lambda q: q["shear_modulus"], "s0")
            axes[0, 2].errorbar(x, m, sd, marker=marker, ms=4, label=f"raw N = {n}")
            x, m, sd = _mean_spread(sel, lambda q: q["energy_per_cell"], "s0")
            axes[1, 2].errorbar(x, m, sd, marker=marker, ms=4, label=f"raw N = {n}")
    hc = [q for q in rest if q["seed"] < 0]
    if hc:
        x, m, _ = _mean_spread(hc, lambda q: q["shear_modulus"], "s0")
        axes[0, 2].plot(x, m, "k*--", lw=1, label="honeycomb (18 cells)")
        x, m, _ = _mean_spread(hc, lambda q: q["energy_per_cell"], "s0")
        axes[1, 2].plot(x, m, "k*--", lw=1, label="honeycomb (18 cells)")
    for ax in axes[:2, 2]:
        ax.axvline(vm.isoperimetric_quotient(6), color="k", ls=":", lw=1)
        ax.axvline(vm.isoperimetric_quotient(5), color="grey", ls=":", lw=1)
        ax.legend(fontsize=6)
    axes[0, 2].set_title(r"at rest (mean area 1), r = 1: $\mu$ (dotted: $s_0^*(6)$, $s_0^*(5)$)",
                         fontsize=9)
    axes[1, 2].set_title("energy per cell at rest, r = 1", fontsize=9)
    axes[1, 2].set_yscale("log")
    axes[1, 2].set_xlabel(r"$s_0$")
    summary = summarise(rows)
    # the critical strains by tiling group, against the mean field's
    ax = axes[2, 0]
    names = sorted(summary["critical_strain"])
    for i, name in enumerate(names):
        c = summary["critical_strain"][name]
        if c["mean"] is None:
            continue
        colour = colours.get(c["r"], "k")
        ax.errorbar(i, c["mean"], c["spread"], marker="o", color=colour, ms=4)
        ax.plot(i, c["mean_field"], marker="_", color="k", ms=12)
    ax.set_xticks(range(len(names)), names, rotation=90, fontsize=5)
    ax.set_title(r"critical strains $\epsilon_c$ (dots) and mean-field $\epsilon_*$ (bars)",
                 fontsize=9)
    # Merkel et al.'s factor 3
    ax = axes[2, 1]
    for f in summary["factor_three"]:
        colour = colours.get(f["r"], "k")
        ax.plot(f["gamma_c"], f["factor"], "*" if f["honeycomb"] else "o", color=colour,
                ms=7 if f["honeycomb"] else 4, mfc=colour if f["honeycomb"] else "none")
    ax.axhline(3.0, color="k", ls=":", lw=1)
    ax.set_xlabel(r"critical shear $\gamma_*$")
    ax.set_title(r"$F = \gamma_* G'(\gamma_*^+)/\Delta G$ (stars: honeycomb; Merkel: 3)",
                 fontsize=9)
    # the onsets by group
    ax = axes[2, 2]
    names = sorted(summary["onset"])
    for i, name in enumerate(names):
        o = summary["onset"][name]
        ax.errorbar(i, o["mean"], o["spread"], marker="o", color="k", ms=4)
    for k, colour in ((6, "k"), (5, "grey"), (4, "tab:green"), (3, "tab:purple")):
        ax.axhline(vm.isoperimetric_quotient(k), color=colour, ls=":", lw=1)
    ax.axhline(3.81, color="tab:orange", ls="--", lw=1)
    ax.set_xticks(range(len(names)), names, rotation=90, fontsize=6)
    ax.set_title(r"onsets $s_{0c}$ (dotted: $s_0^*(k)$, k = 6..3; dashed: 3.81)", fontsize=9)
    fig.tight_layout()
    save(fig, OUT / "fig_tissue")
    plt.close(fig)


def _tilings(row: dict) -> str:
    if row["seed"] < 0:
        return f"honeycomb-N{row['ncells']}"
    return f"{'lloyd' if row.get('lloyd') else 'raw'}-N{row['ncells']}"


def _factor(sel: list[dict]):
    """(gamma*, F = gamma* G'(gamma*+)/dG) of one tiling's shear rows past gamma*: the
    quadratic through the first three samples of G, extrapolated to gamma*; None where G
    is not positive and rising."""
    sel = sorted(sel, key=lambda q: abs(q["gamma"]))
    gstar = 0.5 * abs(sel[0]["gamma_c_lower"] + sel[0]["gamma_c_upper"])
    x = np.array([abs(q["gamma"]) - gstar for q in sel[:3]])
    g = np.array([q["shear_modulus"] for q in sel])
    if len(sel) < 3 or not np.all(g > 0) or not np.all(np.diff(g) > 0):
        return gstar, None
    c2, c1, c0 = np.polyfit(x, g[:3], 2)
    return gstar, gstar * c1 / c0


def summarise(rows: list[dict]) -> dict:
    """The onsets by group of tilings (mean and spread of the bracket's midpoint, and how many
    sit at the fewest-sided cell's bound); per group and (s0, r) of the strain sweeps, the
    critical strain (per tiling, the bisected strain above which it is rigid, nearest rest),
    mean and spread, beside the mean field's; and Merkel et al.'s F per sheared tiling."""
    out: dict = {"onset": {}, "critical_strain": {}, "factor_three": []}
    onsets = [r for r in rows if r["kind"] == "onset"]
    for name in sorted({_tilings(r) for r in onsets}):
        sel = [r for r in onsets if _tilings(r) == name]
        mid = [0.5 * (r["s0c_lower"] + r["s0c_upper"]) for r in sel]
        out["onset"][name] = {
            "tilings": len(sel), "mean": float(np.mean(mid)), "spread": float(np.std(mid)),
            "fewest_sides": sorted({r["fewest_sides"] for r in sel}),
            "at_bound": sum(r["at_bound"] for r in sel)}
    critical = [r for r in rows if r["kind"] == "critical" and not r["rigid_below"]]
    strain = [r for r in rows if r["kind"] == "strain"]
    for key in sorted({(_tilings(r), r["s0"], r["r"]) for r in strain}):
        best: dict = {}
        for r in critical:
            if (_tilings(r), r["s0"], r["r"]) != key:
                continue
            mid = 0.5 * (r["eps_lower"] + r["eps_upper"])
            if r["seed"] not in best or abs(mid) < abs(best[r["seed"]]):
                best[r["seed"]] = mid
        values = list(best.values())
        out["critical_strain"][f"{key[0]}-s0{key[1]}-r{key[2]:g}"] = {
            "s0": key[1], "r": key[2], "tilings_with_eps_c": len(values),
            "mean": float(np.mean(values)) if values else None,
            "spread": float(np.std(values)) if values else None,
            "mean_field": float(vm.critical_strain(key[1], key[2]))}
    shear = [r for r in rows if r["kind"] == "shear" and r["floppy_at_rest"]]
    for key in sorted({(_tilings(r), r["seed"], r["s0"], r["r"], r["sign"]) for r in shear}):
        sel = [r for r in shear if (_tilings(r), r["seed"], r["s0"], r["r"], r["sign"]) == key]
        gstar, factor = _factor(sel)
        if factor is not None:
            out["factor_three"].append({"tilings": key[0], "seed": key[1], "s0": key[2],
                                        "r": key[3], "honeycomb": key[1] < 0,
                                        "gamma_c": gstar, "factor": float(factor)})
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=2, help="local dask worker processes")
    parser.add_argument("--address", default=None, help="a dask scheduler to use instead")
    parser.add_argument("--plot-only", action="store_true", help="redraw from the table")
    parser.add_argument("--groups", default=None,
                        help="rerun only these task groups (comma-separated: onset, "
                             "onset-lloyd, rest, strain, strain-lloyd, shear-lloyd, shear), "
                             "keeping the table's other rows")
    parser.add_argument("--cells", default=None,
                        help="with --groups: only the tasks of these tiling sizes "
                             "(comma-separated)")
    args = parser.parse_args()
    if args.plot_only:
        rows = json.loads(TABLE.read_text())["rows"]
    else:
        plan = Plan()
        groups = None if args.groups is None else tuple(args.groups.split(","))
        cells = None if args.cells is None else tuple(int(n) for n in args.cells.split(","))
        kept = [] if groups is None else [
            row for row in json.loads(TABLE.read_text())["rows"]
            if row_group(row) not in groups or (cells is not None and row["ncells"] not in cells)]
        start = time.perf_counter()
        rows = kept + run(plan, workers=args.workers, address=args.address, groups=groups,
                          cells=cells, partial=lambda so_far: write(kept + so_far, plan))
        print(f"sweep: {len(rows)} rows in {time.perf_counter() - start:.0f} s",
              file=sys.stderr)
        write(rows, plan)
    (OUT / "tissue_summary.json").write_text(json.dumps(summarise(rows), indent=1,
                                                        sort_keys=True) + "\n")
    draw(rows)


if __name__ == "__main__":
    main()
