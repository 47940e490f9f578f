"""Work spread over processes: cold derivations by family, and the emitters side by side.

Builders are pure functions of their explicit arguments, and emitters pure functions of the
IR, so neither result depends on which process computed it or on how many there are:
``--jobs 1`` and ``--jobs 8`` write the same bytes (a test checks it).

* :func:`prebuild` builds every variant the cache does not hold yet, one physics module a
  task (its families then share the module's private helpers in one worker), in the order
  of the declared dependency graph, and stores them in the content cache; what a builder
  reads of another quantity comes through ``need``, from the cache, once the task that
  builds it has finished. The registry is then assembled from the cache in the main
  process.
* :func:`emit_all` runs each emitter in its own process and merges their staged files in the
  emitters' order.

Workers are forked (Linux): they inherit the imported modules and the hash seed.
"""

from __future__ import annotations

import os
import sys
import time
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, wait
from pathlib import Path

from ..core.registry import Builder, Selection, closure, variant_specs
from ..emit.staging import Staging
from . import cache, processes, signing


def cores() -> int:
    """The cores this process may run on."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


def default_jobs() -> int:
    """The processes a run uses unless told: the cores this process may run on, at most 8."""
    return max(1, min(8, cores()))


_BUILDER: Builder | None = None


#: Pickling a deep expression recurses once per level of nesting; a worker forked from a deep
#: call stack (a test runner's) has less of Python's default limit left.
RECURSION_LIMIT = 4000


def _start_worker(store: cache.Store | None = None, parent: int | None = None) -> None:
    global _BUILDER
    # a worker never outlives the run (a killed run leaves no process behind), and an
    # interrupt or a termination is the parent's to handle: it stops the workers
    processes.start_worker(parent)
    sys.setrecursionlimit(max(sys.getrecursionlimit(), RECURSION_LIMIT))
    if store is not None:
        _BUILDER = Builder(store)


def _build_group(task: list[tuple[str, list[dict]]]) -> list[tuple[str, int, float]]:
    """Families of one module, dependencies first, in this worker: they share the module's
    caches (the Landau coefficients share one perimeter series, the moduli one tensor)."""
    out = []
    for name, specs in task:
        start = time.perf_counter()
        for kwargs in specs:
            _BUILDER.variant(name, kwargs)
        out.append((name, len(specs), time.perf_counter() - start))
    return out


def prebuild(names, selection: Selection, folder: Path | cache.Store, jobs: int,
             report: Callable[[str], None], sides: Sequence[Callable[[], object]] = (),
             done_hook: Callable[[list[str]], None] | None = None) -> list:
    """Build, in ``jobs`` processes, the variants the cache in ``folder`` lacks, and return
    the results of ``sides`` (independent zero-argument tasks: the comparisons with the
    paper, a module each) computed in workers alongside them, in their order.

    A task is the missing families of one physics module, built in dependency order in one
    worker, so that what the module computes once for several families (its caches) is
    computed once in the run, not once per worker. A task starts once the families it
    depends on in other modules are built, so that a builder's ``need`` finds them in the
    cache instead of deriving them again. A worker that frees up takes the ready task that
    most other tasks wait on (directly or not; then the one of most families): the chain of
    modules that the longest derivations hang from is started first, and the side tasks,
    which nothing waits on, fill the gaps. (Were the modules' dependencies ever circular,
    the task with the fewest unbuilt dependencies starts when nothing else can: its worker
    then derives them itself, to the same result.) ``done_hook`` is called in this process
    with the families of each finished task, while the others run (the pipeline loads them
    then). ``folder`` is the cache folder, or the :class:`~derive.pipeline.cache.Store` that
    owns it (and the variants' keys, which the workers then inherit)."""
    store = folder if isinstance(folder, cache.Store) else cache.Store(folder)
    missing: dict[str, list[dict]] = {}
    depends: dict[str, tuple[str, ...]] = {}
    module: dict[str, str] = {}
    for decl, kwargs, _ in variant_specs(names, selection):
        depends[decl.name] = decl.depends
        module[decl.name] = decl.module
        if not store.holds(decl, kwargs):
            missing.setdefault(decl.name, []).append(kwargs)
    sides = list(sides)
    if jobs <= 1 or len(missing) + len(sides) < 2:
        return [side() for side in sides]
    groups: dict[str, list[str]] = {}
    for name in closure(missing):  # dependencies first
        if name in missing:
            groups.setdefault(module[name], []).append(name)
    needs = {g: {d for n in members for d in _closure(n, depends)
                 if d in missing and module[d] != g} for g, members in groups.items()}
    rank = _rank(groups, needs, module, missing)
    start = time.perf_counter()
    waiting = set(groups)
    done: set[str] = set()
    running: dict = {}
    pending_sides = list(range(len(sides)))
    side_results: list = [None] * len(sides)
    workers = min(jobs, len(groups) + len(sides))
    with processes.pool(workers, initializer=_start_worker,
                        initargs=(store, os.getpid())) as pool:

        def submit_ready() -> None:
            while len(running) < workers:
                ready = [g for g in waiting if needs[g] <= done]
                if not ready and not running and waiting and not pending_sides:
                    # circular: the least blocked one
                    ready = [min(waiting, key=lambda g: (len(needs[g] - done), g))]
                if ready:
                    group = min(ready, key=rank.__getitem__)
                    waiting.discard(group)
                    task = [(n, missing[n]) for n in groups[group]]
                    running[pool.submit(_build_group, task)] = ("group", group)
                elif pending_sides:
                    k = pending_sides.pop(0)
                    running[pool.submit(sides[k])] = ("side", k)
                else:
                    return

        submit_ready()
        # progress: families done of all, and what is left by what each family cost the
        # last time it was derived (the cost record of the cache)
        costs = last_costs()
        spent: dict[str, float] = {}
        while running:
            finished, _ = wait(running, return_when=FIRST_COMPLETED)
            finished_groups = []
            for future in finished:
                kind, what = running.pop(future)
                if kind == "side":
                    side_results[what] = future.result()
                    continue
                for name, count, seconds in future.result():
                    done.add(name)
                    spent[name] = seconds
                    left = _left(costs, [n for n in missing if n not in done], workers)
                    report(f"derived {name:<28} {count:2d} variant(s) {seconds:7.2f} s (worker)"
                           f"  [{len(done)}/{len(missing)} families, {left}]")
                finished_groups.append(what)
            submit_ready()  # the workers first, then this process's own work
            if done_hook is not None:
                for group in sorted(finished_groups):
                    done_hook(groups[group])
    remember_costs(spent, costs)
    report(f"derived {len(missing)} families in {workers} processes "
           f"{time.perf_counter() - start:7.2f} s")
    return side_results


#: the name of the cost record: seconds each family's derivation took the last time
COSTS = "families"


def last_costs() -> dict[str, float]:
    """Seconds each family took the last time it was derived (in the user's cache, whatever
    cache the run uses: the record is timing, never a result), or nothing (also in a run that
    keeps nothing: it has no key to read the record with)."""
    if signing.is_ephemeral():
        return {}
    try:
        found = cache.load("costs", COSTS, cache.cache_dir())
    except OSError:
        return {}
    if not isinstance(found, dict):
        return {}
    return {k: float(v) for k, v in found.items()
            if isinstance(k, str) and isinstance(v, (int, float)) and v >= 0}


def remember_costs(seconds: dict[str, float], known: dict[str, float] | None = None) -> None:
    """Update the cost record with this run's derivations (silently skipped if the cache
    cannot be written); ``known``: the record as the run read it (else read now)."""
    if not seconds or signing.is_ephemeral():
        return
    try:
        record = {**(last_costs() if known is None else known), **seconds}
        cache.store("costs", COSTS, dict(sorted(record.items())), cache.cache_dir())
    except OSError:
        pass


def _rank(groups: dict[str, list[str]], needs: dict[str, set[str]], module: dict[str, str],
          missing: dict[str, list]) -> dict[str, tuple]:
    """The key a freed worker picks the next ready group by (least first): the most other
    groups waiting on it, directly or not; then the most families (a family's cost is its
    derivation, shared by its variants: the moduli's 14 families take longer than the Landau
    coefficients' 119 variants); then the most variants; then the name."""
    waited = {g: sum(1 for h in groups if h != g and any(module[d] == g for d in needs[h]))
              for g in groups}
    return {g: (-waited[g], -len(groups[g]), -sum(len(missing[n]) for n in groups[g]), g)
            for g in groups}


def _left(costs: dict[str, float], remaining: list[str], workers: int) -> str:
    """What is left, by the families' costs the last time (shared among the workers); no
    estimate for a family never derived before, rather than a guess from the first ones."""
    if not remaining:
        return "done"
    known = [costs[n] for n in remaining if n in costs]
    if len(known) < len(remaining):
        return (f"{len(remaining)} left, {len(remaining) - len(known)} never timed: "
                "no estimate")
    return f"about {sum(known) / max(1, workers):.0f} s left by the last run's times"


def _closure(name: str, depends: dict[str, tuple[str, ...]]) -> set[str]:
    """Everything ``name`` depends on, directly or not."""
    out: set[str] = set()
    stack = list(depends.get(name, ()))
    while stack:
        dep = stack.pop()
        if dep not in out:
            out.add(dep)
            stack.extend(depends.get(dep, ()))
    return out


_EMIT: tuple | None = None


def _tasks(emitters: list, inputs) -> list[tuple[int, str | None]]:
    """(emitter, part) pairs: an emitter with ``parts`` is split into them."""
    out = []
    for k, emitter in enumerate(emitters):
        parts = emitter.parts(inputs) if hasattr(emitter, "parts") else [None]
        out += [(k, part) for part in parts]
    return out


def _emit_one(task: tuple[int, str | None]) -> tuple[dict[str, str], set[str], float]:
    emitters, inputs = _EMIT
    k, part = task
    staging = Staging()
    start = time.perf_counter()
    if part is None:
        emitters[k].emit(inputs, staging)
    else:
        emitters[k].emit(inputs, staging, part)
    return staging.files, staging.owned_dirs, time.perf_counter() - start


def emit_all(emitters: list, inputs, jobs: int,
             report: Callable[[str], None]) -> Staging:
    """Every emitter's files in one staging, the emitters (and their parts) run side by side;
    the files are merged in the emitters' and parts' order, whatever finished first."""
    global _EMIT
    staging = Staging()
    if jobs <= 1:
        for emitter in emitters:
            start = time.perf_counter()
            emitter.emit(inputs, staging)
            report(f"emitted {emitter.name:<12}{time.perf_counter() - start:7.2f} s")
        return staging
    tasks = _tasks(emitters, inputs)
    workers = min(jobs, len(tasks))
    _EMIT = (emitters, inputs)
    try:
        with processes.pool(workers, initializer=_start_worker,
                            initargs=(None, os.getpid())) as pool:
            results = processes.in_order(pool, _emit_one, tasks)
    finally:
        _EMIT = None
    seconds: dict[str, float] = {}
    for (k, _), (files, owned, spent) in zip(tasks, results, strict=True):
        for rel, text in files.items():
            staging.add(rel, text)
        staging.owned_dirs |= owned
        seconds[emitters[k].name] = seconds.get(emitters[k].name, 0.0) + spent
    for name, spent in seconds.items():
        report(f"emitted {name:<12}{spent:7.2f} s (in {workers} processes)")
    return staging
