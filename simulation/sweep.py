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

``run`` maps the tasks onto a dask cluster (a LocalCluster of ``workers`` processes by default,
or the scheduler at ``address``), shows progress, and returns the rows sorted by task.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from .periodic import E_ZERO, PeriodicModel, honeycomb, random_tiling, relax

ONSET_STEP = 5e-3  # s0 above the fewest-sided cell's bound where compatibility is first tried
ONSET_MAXITER = 6000  # L-BFGS iterations allowed to reach E/N < E_ZERO at one s0


def regular_shape_index(k: int) -> float:
    """s0*(k) = sqrt(4 k tan(pi/k)), the perimeter of the regular k-gon of unit area."""
    return math.sqrt(4 * k * math.tan(math.pi / k))


def _jittered(tiling, seed: int) -> np.ndarray:
    """The tiling's vertices moved by 1e-3 (seeded): the honeycomb's regular state is a
    critical point at every s0, where a minimiser would stay."""
    rng = np.random.default_rng(seed + 1000)
    return tiling.vertices + 1e-3 * rng.normal(size=tiling.vertices.shape)


def tiling_of(ncells: int, seed: int):
    """The sweep's tilings: seed -1 is the honeycomb of ncells = 2 mx my cells, mx = 3."""
    if seed < 0:
        return honeycomb(3, ncells // 6)
    return random_tiling(ncells, seed)


@dataclass(frozen=True, order=True)
class Task:
    kind: str
    ncells: int
    seed: int
    s0: float = 0.0
    r: float = 1.0
    backend: str = "auto"  # the kernels (simulation.periodic): the same numbers either way


def _compatible(tiling, s0: float, r: float, start=None,
                backend: str = "auto") -> tuple[bool, float]:
    model = PeriodicModel(tiling, s0, r, backend)
    x = tiling.vertices if start is None else start
    state = model.relax(tiling.box, x, maxiter=ONSET_MAXITER,
                        stop_below=1e-2 * E_ZERO * tiling.ncells, attempts=1)
    return state.energy / tiling.ncells < E_ZERO, state.energy / tiling.ncells


def onset(task: Task) -> list[dict]:
    tiling = tiling_of(task.ncells, task.seed)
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
    return [{"kind": "onset", "ncells": task.ncells, "seed": task.seed,
             "fewest_sides": kmin, "bound": bound, "s0c_lower": lower, "s0c_upper": upper,
             "at_bound": bool(lower == bound)}]


def _row(task: Task, relaxed, eps: float, scale: float) -> dict:
    model, state = relaxed.model, relaxed.state
    moduli = model.moduli(state)
    area, perim = model.areas_perimeters(state.vertices, state.box)
    return {"kind": task.kind, "ncells": task.ncells, "seed": task.seed, "s0": task.s0,
            "r": task.r, "eps": eps, "scale": scale,
            "energy_per_cell": state.energy / task.ncells,
            "mean_shape_index": float(np.mean(perim / np.sqrt(area))),
            "tension": float(np.mean(np.abs(perim - task.s0))),
            "collapsed": relaxed.collapsed, "force": state.force,
            **{k: float(v) for k, v in moduli.items()}}


def rest(task: Task, s0_values: tuple[float, ...]) -> list[dict]:
    tiling = tiling_of(task.ncells, task.seed)
    rows, start = [], _jittered(tiling, task.seed)
    for s0 in s0_values:
        relaxed = relax(tiling, s0, task.r, tiling.box, start, task.backend)
        start = relaxed.original_vertices()
        if task.seed < 0:  # the regular honeycomb is a critical point at every s0
            start = start + _jittered(tiling, task.seed) - tiling.vertices
        rows.append(_row(Task("rest", task.ncells, task.seed, s0, task.r), relaxed, 0.0, 1.0))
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
    tiling = tiling_of(task.ncells, task.seed)
    scale, at_rest = rest_scale(tiling, task.s0, task.r, task.seed, task.backend)
    rows = []
    for eps in eps_values:
        factor = 1.0 + eps
        start = at_rest.original_vertices() * factor
        if task.seed < 0:  # the regular honeycomb scaled is a critical point again
            start = start + _jittered(tiling, task.seed) - tiling.vertices
        relaxed = relax(tiling, task.s0, task.r, scale * factor * tiling.box, start,
                        task.backend)
        rows.append(_row(task, relaxed, eps, scale))
    return rows


@dataclass(frozen=True)
class Plan:
    """What the sweep computes."""

    onset_cells: tuple[int, ...] = (64, 256, 1024)
    seeds: tuple[int, ...] = (0, 1, 2, 3, 4)
    rest_cells: tuple[int, ...] = (64, 256)
    rest_large: tuple[int, ...] = ()  # with the first two seeds only
    rest_s0: tuple[float, ...] = (3.5, 3.6, 3.7, 3.8, 3.9, 4.0)
    strain_cells: tuple[int, ...] = (64,)
    strain_seeds: tuple[int, ...] = (0, 1, 2)
    strain_s0: tuple[float, ...] = (3.6, 3.9)
    strain_r: tuple[float, ...] = (1.0, 10.0)
    eps: tuple[float, ...] = (-0.3, -0.2, -0.1, -0.05, 0.0, 0.05, 0.1)
    honeycomb_cells: int = 18  # the control (0: none)
    backend: str = "auto"

    def tasks(self) -> list[tuple[Task, tuple]]:
        b = self.backend
        out = [(Task("onset", n, s, backend=b), ()) for n in self.onset_cells for s in self.seeds]
        if self.honeycomb_cells:
            out.append((Task("onset", self.honeycomb_cells, -1, backend=self.backend), ()))
        for n in self.strain_cells:
            for s in (*self.strain_seeds, -1):
                if s < 0 and (n != self.strain_cells[0] or not self.honeycomb_cells):
                    continue
                cells = self.honeycomb_cells if s < 0 else n
                out += [(Task("strain", cells, s, s0, r, self.backend), self.eps)
                        for s0 in self.strain_s0 for r in self.strain_r]
        out += [(Task("rest", n, s, backend=b), self.rest_s0) for n in self.rest_cells
                for s in self.seeds]
        out += [(Task("rest", n, s, backend=self.backend), self.rest_s0) for n in self.rest_large
                for s in self.seeds[:2]]
        if self.honeycomb_cells:
            out.append((Task("rest", self.honeycomb_cells, -1, backend=self.backend), self.rest_s0))
        return out


def run_task(task: Task, values: tuple) -> list[dict]:
    if task.kind == "onset":
        return onset(task)
    if task.kind == "rest":
        return rest(task, values)
    return strain(task, values)


def run(plan: Plan, workers: int = 2, address: str | None = None, progress: bool = True,
        processes: bool = True, partial=None):
    """Every task of ``plan`` on dask (a LocalCluster of ``workers`` single-threaded
    processes, or threads with ``processes=False``, or the scheduler at ``address``); the rows
    sorted by task, then as each task returns them. ``partial(rows)`` is called with the
    rows so far (in the same order) as each task completes."""
    from dask.distributed import Client, LocalCluster, as_completed

    jobs = plan.tasks()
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
