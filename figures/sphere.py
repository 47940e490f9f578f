"""The vertex model on the sphere against section V: thresholds of real tilings (make sphere).

For each tiling (Goldberg polyhedra, 12 pentagons plus hexagons; spherical Voronoi tilings
of uniform random points, several seeds) the compatibility threshold s0c by bisection
(simulation/sphere.py), beside the models at the same N: the paper's eq. (25) as printed, the
corrected first-order series and its fourth order, the exact regular geodesic pentagon, and
the flat s0*(5), s0*(6). Writes figures/sphere_thresholds.json and .csv, and
figures/fig2D_tilings.png/.pdf (Fig. 2 D with the tilings as points). Progress on stderr.

A partial sweep (``--max-cells`` below the largest tiling) writes into build/sphere unless
told otherwise (``--out``), and refuses to replace the committed full table in figures/
without ``--replace``. An interrupt (Ctrl-C) stops the workers at once and writes nothing.

The bracket of an ordered tiling starts at the regular geodesic pentagon (a lower bound by
isoperimetry); that of a disordered one at the regular geodesic k-gon of its fewest sides k.
Tilings are independent: ``--jobs`` processes share them out, and the table is the same
whatever their number (rows in a fixed order, no timings in it; timings go to stderr).
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

import vmelastic as vm

sys.path[:0] = [str(Path(__file__).resolve().parent.parent), str(Path(__file__).resolve().parent)]
from derive.pipeline import processes  # noqa: E402  (standard library only)
from simulation.sphere import E_ZERO, threshold  # noqa: E402
from simulation.tilings import GOLDBERG, goldberg, random_tiling  # noqa: E402

OUT = Path(__file__).resolve().parent
#: where a partial sweep writes unless told (the committed figures/ holds the full sweep)
PARTIAL_OUT = OUT.parent / "build" / "sphere"
#: the files a sweep writes into its output folder
WRITTEN = ("sphere_thresholds.json", "sphere_thresholds.csv", "fig2D_tilings.png",
           "fig2D_tilings.pdf")
TOL = 2.5e-4  # bisection half-width: the error bar of an ordered tiling's threshold
#: the disordered tilings' error bar: their thresholds spread over seeds by 0.1 to 0.5
DISORDERED_TOL = 1e-3
DISORDERED = (50, 100, 200, 500, 1000)  # N of the Voronoi tilings
SEEDS = (0, 1, 2)


def _models(cells: int) -> dict:
    return {"printed_eq24": float(vm.printed.printed_pentagon_shape_index(cells)),
            "first_order": float(vm.sphere_critical_shape_index(cells, order=1)),
            "fourth_order": float(vm.sphere_critical_shape_index(cells, order=4)),
            "geodesic_pentagon": float(vm.sphere_geodesic_shape_index(cells, n=5)),
            "sstar5": float(vm.isoperimetric_quotient(5)),
            "sstar6": float(vm.isoperimetric_quotient(6))}


def _row(tiling, kind: str, seed, lower_bound: float, log) -> dict:
    cells = len(tiling.cells)
    start = time.perf_counter()
    margins, tol = ((2e-2, 1e-1, 4e-1), TOL) if kind == "ordered" else (
        (5e-2, 2e-1, 6e-1), DISORDERED_TOL)
    for margin in margins:  # widen the bracket until its upper end relaxes
        try:
            found = threshold(tiling, lower_bound - 2e-3, lower_bound + margin, tol=tol,
                              progress=log)
            break
        except ValueError as err:
            if "is not compatible" not in str(err):
                raise
            log(f"{err}; widening the bracket")
    else:
        raise RuntimeError(f"{tiling.name}: no compatible s0 up to {lower_bound + margin}")
    row = {"tiling": tiling.name, "kind": kind, "cells": cells, "seed": seed,
           "fewest_sides": int(tiling.sides.min()), "most_sides": int(tiling.sides.max()),
           "s0c": found.value, "error": found.error, "lower": found.lower,
           "upper": found.upper, "regular_fewest": lower_bound,
           "shape_below_threshold": {str(k): v for k, v in found.shape_by_sides.items()},
           "evaluations": found.evaluations}
    row.update(_models(cells))
    log(f"{tiling.name}: s0c = {found.value:.5f} +- {found.error:.1e} "
        f"({time.perf_counter() - start:.1f} s, {found.evaluations} evaluations)")
    return row


def _log(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


def _one(task: tuple) -> dict:
    """One tiling's row: ``("ordered", T)`` or ``("disordered", N, seed)``."""
    if task[0] == "ordered":
        tiling = goldberg(task[1])
        bound = float(vm.sphere_geodesic_shape_index(len(tiling.cells), n=5))
        return _row(tiling, "ordered", None, bound, _log)
    _, cells, seed = task
    tiling = random_tiling(cells, seed)
    bound = float(vm.sphere_geodesic_shape_index(cells, n=int(tiling.sides.min())))
    return _row(tiling, "disordered", seed, bound, _log)


def tasks(max_cells: int) -> list[tuple]:
    """The tilings of the sweep up to ``max_cells``, in the table's order."""
    ordered = [("ordered", t) for t in sorted(GOLDBERG) if 10 * t + 2 <= max_cells]
    return ordered + [("disordered", n, seed) for n in DISORDERED if n <= max_cells
                      for seed in SEEDS]


def sweep(todo: list[tuple], jobs: int = 1) -> list[dict]:
    """The row of each tiling of ``todo`` (see :func:`tasks`), in that order, whatever the
    number of processes; the largest tilings start first. An interrupt stops the workers
    at once (it does not wait for the tilings they are relaxing)."""
    if jobs == 1:
        return [_one(t) for t in todo]
    by_size = sorted(range(len(todo)), key=lambda i: -_cells(todo[i]))
    with processes.pool(jobs) as pool:
        rows = processes.in_order(pool, _one, [todo[i] for i in by_size])
    done = dict(zip(by_size, rows, strict=True))
    return [done[i] for i in range(len(todo))]


def _cells(task: tuple) -> int:
    return 10 * task[1] + 2 if task[0] == "ordered" else task[1]


def aggregates(rows: list[dict]) -> list[dict]:
    """The disordered tilings by N: mean, standard deviation (ddof = 1), least and largest
    s0c over the seeds, and how many seeds had each fewest number of sides."""
    out = []
    for cells in sorted({r["cells"] for r in rows if r["kind"] == "disordered"}):
        group = [r for r in rows if r["kind"] == "disordered" and r["cells"] == cells]
        values = np.array([r["s0c"] for r in group])
        fewest = [r["fewest_sides"] for r in group]
        out.append({"cells": cells, "seeds": len(group), "mean": float(values.mean()),
                    "std": float(values.std(ddof=1)) if len(group) > 1 else 0.0,
                    "least": float(values.min()), "largest": float(values.max()),
                    "fewest_sides": {str(k): fewest.count(k) for k in sorted(set(fewest))}})
    return out


def write(rows: list[dict], max_cells: int, out: Path = OUT) -> None:
    meta = {"written_by": "make sphere (figures/sphere.py)", "bisection_half_width": TOL,
            "bisection_half_width_disordered": DISORDERED_TOL,
            "compatible_when_energy_per_cell_below": E_ZERO, "max_cells": max_cells}
    table = {"about": meta, "rows": rows, "disordered_by_cells": aggregates(rows)}
    (out / "sphere_thresholds.json").write_text(json.dumps(table, indent=1) + "\n",
                                                encoding="utf-8")
    keys = [k for k in rows[0] if k != "shape_below_threshold"]
    with open(out / "sphere_thresholds.csv", "w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, keys, extrasaction="ignore", lineterminator="\n")
        w.writeheader()
        w.writerows(rows)


def figure(rows: list[dict], out: Path = OUT) -> None:
    import matplotlib  # the figures extra: the sweep itself (and its tests) runs without it

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    cells = np.logspace(np.log10(12), 3, 400)
    fig, ax = plt.subplots(figsize=(4.6, 3.4))
    ax.plot(cells, vm.printed.printed_pentagon_shape_index(cells), "k--", lw=1,
            label="paper, eq. (25) as printed")
    ax.plot(cells, vm.sphere_critical_shape_index(cells, order=1), color="tab:blue", lw=1,
            label="corrected first order")
    ax.plot(cells, vm.sphere_geodesic_shape_index(cells), color="tab:green", lw=1,
            label="regular geodesic pentagon (exact)")
    ax.axhline(vm.isoperimetric_quotient(5), color="0.6", lw=0.8)
    ax.axhline(vm.isoperimetric_quotient(6), color="0.6", lw=0.8, ls=":")
    ordered = [r for r in rows if r["kind"] == "ordered"]
    ax.errorbar([r["cells"] for r in ordered], [r["s0c"] for r in ordered],
                yerr=[r["error"] for r in ordered], fmt="o", ms=3.5, color="tab:red",
                label="Goldberg tilings (vertex model)")
    dis = [r for r in rows if r["kind"] == "disordered"]
    if dis:
        ax.plot([r["cells"] for r in dis], [r["s0c"] for r in dis], "s", ms=2.5,
                color="tab:purple", alpha=0.35, ls="none")
        agg = aggregates(rows)
        ax.errorbar([a["cells"] for a in agg], [a["mean"] for a in agg],
                    yerr=[a["std"] for a in agg], fmt="s", ms=3.5, color="tab:purple",
                    capsize=2, label="Voronoi tilings, mean and s.d. over seeds")
    ax.set_xscale("log")
    ax.set_xlabel("N (cells on the sphere)")
    ax.set_ylabel(r"threshold $s_{0c}$")
    ax.set_title("D: curvature shift, with tilings of the sphere", fontsize=8)
    ax.legend(fontsize=6)
    from output import save  # figures/output.py (matplotlib: only to draw)

    save(fig, out / "fig2D_tilings")


def destination(max_cells: int, out: str | None, replace: bool) -> Path:
    """Where the sweep writes: ``out``, else figures/ for the full sweep and build/sphere for
    a partial one; ValueError (naming the files) for a partial sweep that would replace the
    committed full table without ``replace``."""
    partial = tasks(max_cells) != tasks(10**9)
    folder = (PARTIAL_OUT if partial else OUT) if out is None else Path(out)
    if folder.exists() and not folder.is_dir():
        raise ValueError(f"--out {folder} is not a folder")
    existing = [name for name in WRITTEN if (folder / name).exists()]
    if partial and folder.resolve() == OUT and existing and not replace:
        raise ValueError(f"--max-cells {max_cells} is a partial sweep ({len(tasks(max_cells))} "
                         f"of {len(tasks(10**9))} tilings); it would replace the committed "
                         f"{', '.join(existing)} in {folder}: pass --replace to do so, or "
                         "--out another folder")
    return folder


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--max-cells", type=int, default=1002,
                        help="largest N of the tilings swept (default 1002: every tiling)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                        help="processes sharing out the tilings (default: the cores)")
    parser.add_argument("--out", default=None,
                        help="folder to write the table and figure into (default: figures/ "
                        "for the full sweep, build/sphere for a partial one)")
    parser.add_argument("--replace", action="store_true",
                        help="let a partial sweep replace the committed table in figures/")
    args = parser.parse_args(argv)
    if args.max_cells < 12:
        parser.error(f"--max-cells {args.max_cells}: at least 12 (the dodecahedron)")
    if args.jobs < 1:
        parser.error(f"--jobs {args.jobs}: at least 1")
    try:
        out = destination(args.max_cells, args.out, args.replace)
    except ValueError as err:
        parser.error(str(err))
    start = time.perf_counter()
    processes.take_interrupts()  # Ctrl-C stops the sweep, whatever the caller ignored
    try:
        rows = sweep(tasks(args.max_cells), args.jobs)
    except KeyboardInterrupt:
        print("figures/sphere.py: interrupted; nothing written", file=sys.stderr)
        return 130
    out.mkdir(parents=True, exist_ok=True)
    write(rows, args.max_cells, out)
    figure(rows, out)
    print(f"wrote {', '.join(WRITTEN)} into {out} "
          f"({len(rows)} tilings, {time.perf_counter() - start:.0f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
