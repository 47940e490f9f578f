"""The disordered tissue's sweep: onsets, moduli at rest against s0, and moduli against strain.

Three kinds of task, each a pure function of its parameters (a tiling is rebuilt from its
seed inside the task), so that the table is the same whatever runs them and in whatever order:

* ``onset``: a tiling's compatibility onset s0c at rest (mean cell area 1), the least s0 at
  which its relaxed energy vanishes (every cell at A = 1, P = s0). A k-gon of unit area has
  P >= s0*(k), so s0c >= s0*(k_min) of its fewest-sided cell; the task relaxes at that bound
  plus ``ONSET_STEP`` and, while that is not compatible, steps up and then bisects.
* ``rest``: at mean cell area 1 (the box of the tiling), the relaxed moduli for each s0 of a
  list (warm starts from the previous s0).
* ``strain``: about the tiling's rest size at (s0, r) (the box of zero isotropic stress, found
  by Newton steps on ln A with the relaxed bulk modulus), the relaxed moduli at isotropic
  strains eps (box side scaled by 1 + eps), each from the rest state scaled affinely.

* ``shear``: a floppy tissue at rest (E = 0 at mean cell area 1) under simple shear gamma
  (the Lees-Edwards box): the critical shears gamma*+ > 0 > gamma*- where it turns rigid
  (bisected on compatibility, E/N < E_ZERO), and the relaxed shear modulus G and shear
  stress sigma_xy just past each, for Merkel et al.'s relation G - dG = 3 sigma/gamma*.

Each task's strains are also bisected: ``strain`` rows of kind ``critical`` bracket, per
tiling, the strain where the shear modulus vanishes (to ``CRITICAL_WIDTH``).

``run`` maps the tasks onto a dask cluster (a LocalCluster of ``workers`` processes by default,
or the scheduler at ``address``), shows progress, and returns the rows sorted by task.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from .periodic import E_ZERO, PeriodicModel, honeycomb, random_tiling, relax, sheared

ONSET_STEP = 5e-3  # s0 above the fewest-sided cell's bound where compatibility is first tried
ONSET_MAXITER = 6000  # L-BFGS iterations allowed to reach E/N < E_ZERO at one s0
#: a shear modulus above this (package units) counts as rigid; a floppy state's Schur
#: complement is zero to rounding (about 1e-12 here)
RIGID_MU = 1e-6
CRITICAL_WIDTH = 4e-3  # the critical strains' brackets, per tiling
SHEAR_WIDTH = 5e-4  # the critical shears' brackets


def regular_shape_index(k: int) -> float:
    """s0*(k) = sqrt(4 k tan(pi/k)), the perimeter of the regular k-gon of unit area."""
    return math.sqrt(4 * k * math.tan(math.pi / k))


def _jittered(tiling, seed: int) -> np.ndarray:
    """The tiling's vertices moved by 1e-3 (seeded): the honeycomb's regular state is a
    critical point at every s0, where a minimiser would stay."""
    rng = np.random.default_rng(seed + 1000)
    return tiling.vertices + 1e-3 * rng.normal(size=tiling.vertices.shape)


def tiling_of(ncells: int, seed: int, lloyd: int = 0):
    """The sweep's tilings: seed -1 is the honeycomb of ncells = 2 mx my cells, mx = 3; else
    the periodic Voronoi tiling of random points, after ``lloyd`` Lloyd steps."""
    if seed < 0:
        return honeycomb(3, ncells // 6)
    return random_tiling(ncells, seed, lloyd)


@dataclass(frozen=True, order=True)
class Task:
    kind: str
    ncells: int
    seed: int
    s0: float = 0.0
    r: float = 1.0
    backend: str = "auto"  # the kernels (simulation.periodic): the same numbers either way
    lloyd: int = 0  # Lloyd steps of the random tiling (0: the raw Voronoi tiling)

    @property
    def group(self) -> str:
        """The task's group, by which figures/tissue.py reruns part of a sweep."""
        return self.kind + ("-lloyd" if self.lloyd else "")


def row_group(row: dict) -> str:
    """The group of the task a row came from (see Task.group)."""
    kind = "strain" if row["kind"] == "critical" else row["kind"]
    return kind + ("-lloyd" if row.get("lloyd") else "")


def _compatible(tiling, s0: float, r: float, start=None,
                backend: str = "auto") -> tuple[bool, float]:
    model = PeriodicModel(tiling, s0, r, backend)
    x = tiling.vertices if start is None else start
    state = model.relax(tiling.box, x, maxiter=ONSET_MAXITER,
                        stop_below=1e-2 * E_ZERO * tiling.ncells, attempts=1)
    return state.energy / tiling.ncells < E_ZERO, state.energy / tiling.ncells


def onset(task: Task) -> list[dict]:
    tiling = tiling_of(task.ncells, task.seed, task.lloyd)
    kmin = int(tiling.sides.min())
    bound = regular_shape_index(kmin)
    start = _jittered(tiling, task.seed)
    lower, upper, step = bound, bound + ONSET_STEP, ONSET_STEP
    ok, e_up = _compatible(tiling, upper, task.r, start, task.backend)
    while not ok:
        lower, step = upper, 2 * step
        upper = lower + step
        ok, e_up = _compatible(tiling, upper, task.r, start, task.backend)
    while upper - lower > ONSET_STEP + 1e-12:
        mid = 0.5 * (lower + upper)
        ok, _ = _compatible(tiling, mid, task.r, start, task.backend)
        lower, upper = (lower, mid) if ok else (mid, upper)
    return [{"kind": "onset", "ncells": task.ncells, "seed": task.seed, "lloyd": task.lloyd,
             "fewest_sides": kmin, "bound": bound, "s0c_lower": lower, "s0c_upper": upper,
             "at_bound": bool(lower == bound)}]


def _row(task: Task, relaxed, eps: float, scale: float) -> dict:
    model, state = relaxed.model, relaxed.state
    moduli = model.moduli(state)
    area, perim = model.areas_perimeters(state.vertices, state.box)
    return {"kind": task.kind, "ncells": task.ncells, "seed": task.seed, "s0": task.s0,
            "r": task.r, "lloyd": task.lloyd, "eps": eps, "scale": scale,
            "energy_per_cell": state.energy / task.ncells,
            "mean_shape_index": float(np.mean(perim / np.sqrt(area))),
            "tension": float(np.mean(np.abs(perim - task.s0))),
            "collapsed": relaxed.collapsed, "force": state.force,
            **{k: float(v) for k, v in moduli.items()}}


def rest(task: Task, s0_values: tuple[float, ...]) -> list[dict]:
    tiling = tiling_of(task.ncells, task.seed, task.lloyd)
    rows, start = [], _jittered(tiling, task.seed)
    for s0 in s0_values:
        relaxed = relax(tiling, s0, task.r, tiling.box, start, task.backend)
        start = relaxed.original_vertices()
        if task.seed < 0:  # the regular honeycomb is a critical point at every s0
            start = start + _jittered(tiling, task.seed) - tiling.vertices
        rows.append(_row(Task("rest", task.ncells, task.seed, s0, task.r, lloyd=task.lloyd),
                         relaxed, 0.0, 1.0))
    return rows


def rest_scale(tiling, s0: float, r: float, seed: int, backend: str = "auto",
               steps: int = 6):
    """The box scale of zero isotropic stress (relaxed), by Newton steps on ln A."""
    scale, start = 1.0, _jittered(tiling, seed)
    for _ in range(steps):
        box = scale * tiling.box
        relaxed = relax(tiling, s0, r, box, start, backend)
        moduli = relaxed.model.moduli(relaxed.state)
        sigma, bulk = moduli["isotropic_stress"], moduli["bulk_modulus"]
        if abs(sigma) < 1e-11 or bulk <= 0:
            break
        # d sigma / d ln A = K: ln A changes by -sigma/K, the side by half of it
        factor = math.exp(-0.5 * sigma / bulk)
        scale *= factor
        start = relaxed.original_vertices() * factor
    return scale, relaxed


def strain(task: Task, eps_values: tuple[float, ...]) -> list[dict]:
    tiling = tiling_of(task.ncells, task.seed, task.lloyd)
    scale, at_rest = rest_scale(tiling, task.s0, task.r, task.seed, task.backend)

    def at(eps):
        factor = 1.0 + eps
        start = at_rest.original_vertices() * factor
        if task.seed < 0:  # the regular honeycomb scaled is a critical point again
            start = start + _jittered(tiling, task.seed) - tiling.vertices
        return relax(tiling, task.s0, task.r, scale * factor * tiling.box, start,
                     task.backend)

    rows = [_row(task, at(eps), eps, scale) for eps in eps_values]
    rigid = [row["shear_modulus"] > RIGID_MU for row in rows]
    for i in range(len(rows) - 1):
        if rigid[i] == rigid[i + 1]:
            continue
        lower, upper = eps_values[i], eps_values[i + 1]
        while upper - lower > CRITICAL_WIDTH:
            mid = 0.5 * (lower + upper)
            relaxed = at(mid)
            if (relaxed.model.moduli(relaxed.state)["shear_modulus"] > RIGID_MU) == rigid[i]:
                lower = mid
            else:
                upper = mid
        rows.append({"kind": "critical", "ncells": task.ncells, "seed": task.seed,
                     "s0": task.s0, "r": task.r, "lloyd": task.lloyd, "scale": scale,
                     "eps_lower": lower, "eps_upper": upper,
                     "rigid_below": bool(rigid[i])})
    return rows


def _sheared_relax(tiling, task: Task, gamma: float):
    box = sheared(tiling.box, gamma)
    start = _jittered(tiling, task.seed) @ (box @ np.linalg.inv(tiling.box)).T
    return relax(tiling, task.s0, task.r, box, start, task.backend)


def _sheared_compatible(tiling, task: Task, gamma: float) -> bool:
    box = sheared(tiling.box, gamma)
    start = _jittered(tiling, task.seed) @ (box @ np.linalg.inv(tiling.box)).T
    model = PeriodicModel(tiling, task.s0, task.r, task.backend)
    state = model.relax(box, start, maxiter=ONSET_MAXITER,
                        stop_below=1e-2 * E_ZERO * tiling.ncells, attempts=1)
    return state.energy / tiling.ncells < E_ZERO


def shear(task: Task, past: tuple[float, ...], signs: tuple[float, ...] = (1.0,)) -> list[dict]:
    """Merkel et al.'s test: for each sign of the shear, the critical shear gamma* (bisected
    on compatibility from gamma = 0, where the floppy tissue is compatible) and, at gamma* +
    sign * d for each d of ``past``, the relaxed shear modulus and shear stress."""
    tiling = tiling_of(task.ncells, task.seed, task.lloyd)
    if not _sheared_compatible(tiling, task, 0.0):
        return [{"kind": "shear", "ncells": task.ncells, "seed": task.seed, "s0": task.s0,
                 "r": task.r, "lloyd": task.lloyd, "floppy_at_rest": False}]
    rows = []
    for sign in signs:
        lower, step = 0.0, 0.04
        upper = step
        while _sheared_compatible(tiling, task, sign * upper):
            lower, step = upper, 2 * step
            upper = lower + step
        while upper - lower > SHEAR_WIDTH:
            mid = 0.5 * (lower + upper)
            lower, upper = (mid, upper) if _sheared_compatible(tiling, task, sign * mid) \
                else (lower, mid)
        for d in past:
            gamma = sign * (upper + d)
            relaxed = _sheared_relax(tiling, task, gamma)
            moduli = relaxed.model.moduli(relaxed.state)
            rows.append({"kind": "shear", "ncells": task.ncells, "seed": task.seed,
                         "s0": task.s0, "r": task.r, "lloyd": task.lloyd,
                         "floppy_at_rest": True, "sign": sign,
                         "gamma_c_lower": sign * lower, "gamma_c_upper": sign * upper,
                         "gamma": gamma, "energy_per_cell": relaxed.state.energy / task.ncells,
                         "collapsed": relaxed.collapsed, "force": relaxed.state.force,
                         "shear_modulus": float(moduli["shear_modulus"]),
                         "shear_stress": float(moduli["virial_shear_stress"])})
    return rows


@dataclass(frozen=True)
class Plan:
    """What the sweep computes."""

    onset_cells: tuple[int, ...] = (64, 256, 1024)
    seeds: tuple[int, ...] = (0, 1, 2, 3, 4)
    lloyd: int = 20  # the Lloyd steps of the more regular tilings
    onset_lloyd_cells: tuple[int, ...] = (64, 256)
    rest_cells: tuple[int, ...] = (64, 256)
    rest_large: tuple[int, ...] = ()  # with the first two seeds only
    rest_s0: tuple[float, ...] = (3.5, 3.6, 3.7, 3.8, 3.9, 4.0)
    strain_cells: tuple[int, ...] = (64, 256)
    strain_seeds: tuple[int, ...] = (0, 1, 2, 3, 4)
    strain_lloyd: tuple[int, ...] = (0, 20)  # raw tilings and Lloyd-relaxed ones
    strain_s0: tuple[float, ...] = (3.6, 3.9)
    strain_r: tuple[float, ...] = (1.0, 10.0)
    eps: tuple[float, ...] = (-0.3, -0.2, -0.1, -0.06, -0.03, 0.0, 0.02, 0.04, 0.06, 0.1)
    # the larger tilings (strain_cells after the first): Lloyd only, a coarser grid (each
    # tiling's critical strain is bisected all the same)
    strain_large_lloyd: tuple[int, ...] = (20,)
    eps_large: tuple[float, ...] = (-0.15, -0.06, -0.02, 0.0, 0.02, 0.06, 0.1)
    shear_cells: tuple[int, ...] = (64,)
    shear_s0: tuple[float, ...] = (3.85, 3.9)
    shear_r: tuple[float, ...] = (1.0, 10.0)
    shear_honeycomb_s0: tuple[float, ...] = (3.73, 3.75, 3.8, 3.9)
    shear_past: tuple[float, ...] = (0.001, 0.002, 0.004, 0.008)
    honeycomb_cells: int = 18  # the control (0: none)
    backend: str = "auto"

    def tasks(self) -> list[tuple[Task, tuple]]:
        b = self.backend
        out = [(Task("onset", n, s, backend=b), ()) for n in self.onset_cells for s in self.seeds]
        if self.honeycomb_cells:
            out.append((Task("onset", self.honeycomb_cells, -1, backend=b), ()))
        out += [(Task("onset", n, s, backend=b, lloyd=self.lloyd), ())
                for n in self.onset_lloyd_cells for s in self.seeds]
        if self.honeycomb_cells and self.shear_cells:
            out += [(Task("shear", self.honeycomb_cells, -1, s0, r, b), self.shear_past)
                    for s0 in self.shear_honeycomb_s0 for r in self.shear_r]
        out += [(Task("shear", n, s, s0, r, b, self.lloyd), self.shear_past)
                for n in self.shear_cells for s in self.seeds for s0 in self.shear_s0
                for r in self.shear_r]
        if self.honeycomb_cells and self.strain_cells:
            out += [(Task("strain", self.honeycomb_cells, -1, s0, r, b), self.eps)
                    for s0 in self.strain_s0 for r in self.strain_r]
        for n in self.strain_cells:
            small = n == self.strain_cells[0]
            for lloyd in self.strain_lloyd if small else self.strain_large_lloyd:
                out += [(Task("strain", n, s, s0, r, b, lloyd),
                         self.eps if small else self.eps_large)
                        for s in self.strain_seeds for s0 in self.strain_s0
                        for r in self.strain_r]
        out += [(Task("rest", n, s, backend=b), self.rest_s0) for n in self.rest_cells
                for s in self.seeds]
        out += [(Task("rest", n, s, backend=b), self.rest_s0) for n in self.rest_large
                for s in self.seeds[:2]]
        if self.honeycomb_cells:
            out.append((Task("rest", self.honeycomb_cells, -1, backend=b), self.rest_s0))
        return out


def run_task(task: Task, values: tuple) -> list[dict]:
    if task.kind == "onset":
        return onset(task)
    if task.kind == "rest":
        return rest(task, values)
    if task.kind == "shear":
        return shear(task, values)
    return strain(task, values)


def run(plan: Plan, workers: int = 2, address: str | None = None, progress: bool = True,
        processes: bool = True, partial=None, groups: tuple[str, ...] | None = None,
        cells: tuple[int, ...] | None = None):
    """Every task of ``plan`` on dask (a LocalCluster of ``workers`` single-threaded
    processes, or threads with ``processes=False``, or the scheduler at ``address``); the rows
    sorted by task, then as each task returns them. ``partial(rows)`` is called with the
    rows so far (in the same order) as each task completes. With ``groups``, only the tasks
    of those groups (Task.group) run; with ``cells``, only those of these tilings' sizes."""
    from dask.distributed import Client, LocalCluster, as_completed

    jobs = [(t, v) for t, v in plan.tasks() if (groups is None or t.group in groups)
            and (cells is None or t.ncells in cells)]
    if address is None:
        # one BLAS and numba thread a worker process: the workers already fill the cores
        single = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "NUMBA_NUM_THREADS": "1"}
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=processes,
                               dashboard_address=None, **({"env": single} if processes else {}))
        client = Client(cluster)
    else:
        cluster, client = None, Client(address)
    try:
        futures = {client.submit(run_task, t, v, pure=False, key=f"tissue-{i}"): (i, t)
                   for i, (t, v) in enumerate(jobs)}
        results = {}
        for done, future in enumerate(as_completed(futures), 1):
            i, task = futures[future]
            results[i] = future.result()
            if partial is not None:
                partial([row for k in sorted(results) for row in results[k]])
            if progress:
                print(f"[{done}/{len(jobs)}] {task.kind} N={task.ncells} seed={task.seed}"
                      + (f" s0={task.s0} r={task.r}" if task.kind == "strain" else ""),
                      flush=True)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    return [row for i in sorted(results) for row in results[i]]


def plan_dict(plan: Plan) -> dict:
    return asdict(plan)
