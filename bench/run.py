"""make bench: error against run time for the emitted kernels, side by side with plain lambdify.

For each kernel, in one run: the generated NumPy function(s); ``sympy.lambdify(..., "numpy")``
on the same SymPy expressions from the registry (the baseline a user would write; for
derivatives, SymPy's own ``diff`` of the perimeter); and a trivial NumPy kernel with the same
inputs and outputs (the memory floor of a NumPy evaluation). Throughput: ns per point on 10^6
points, median of repeats with the spread. Accuracy: maximum relative error against mpmath at
50 digits on 10^3 points of a typical and of a wide domain, next to the median condition
number of the problem there, and, point by point (the first 40 points and the 40 of largest
error), the worst of the error over u times that point's own condition number. Then the
approximation ladder: Landau against the exact tilt and bulk modulus as eps* - eps shrinks,
and curvature series orders against exact geodesic geometry as R_cell/L grows. Last, the
cold derive of the paper scene (--no-cache, every core) and its slowest families. Writes
bench/results.json, bench/results.md and bench/work_precision.png.
"""

from __future__ import annotations

import json
import platform
import sys
import time
from pathlib import Path

import mpmath
import numpy as np
import sympy as sp

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT), str(ROOT / "generated")]

import vmelastic as vm  # noqa: E402
from derive.core.forms import MPMATH_FORMS  # noqa: E402
from derive.core.registry import Registry  # noqa: E402
from derive.core.symbols import ell, eps, kappa, r, s0, theta  # noqa: E402
from derive.physics import geometry  # noqa: E402
from tests.support.numerics import vertex_points  # noqa: E402
from vmelastic import _runtime  # noqa: E402

try:
    from vmelastic import compiled  # needs numba (the "compiled" extra)
except ImportError:  # pragma: no cover
    compiled = None

OUT = Path(__file__).resolve().parent
N_TIME = 10**6
N_ERR = 1000
REPEATS = 5
rng = np.random.default_rng(7)


def timed(fn, *args) -> tuple[float, float, float]:
    """(median, min, max) ns per point over REPEATS calls."""
    times = []
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        fn(*args)
        times.append((time.perf_counter() - t0) / len(args[0]) * 1e9)
    times.sort()
    return times[len(times) // 2], times[0], times[-1]


def fastest(fn, *args, warm=3, repeats=15) -> float:
    """The least ns per point over ``repeats`` calls after ``warm`` untimed ones: for the
    thread-count rows, where the threads' start-up and the other load of the machine only
    ever add time (a median of 5 calls mixed both in: a 2-thread row once read slower than
    1 thread)."""
    for _ in range(warm):
        fn(*args)
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn(*args)
        best = min(best, time.perf_counter() - t0)
    return best / len(args[0]) * 1e9


def max_rel_error(fn_outputs, ref_fn, points) -> float:
    worst = 0.0
    got = [np.atleast_1d(np.asarray(g, dtype=float)) for g in fn_outputs(*points)]
    with mpmath.workdps(50):
        for i in range(len(points[0])):
            refs = ref_fn(*[mpmath.mpf(float(p[i])) for p in points])
            for g, ref in zip(got, refs, strict=True):
                if ref == 0 or not np.isfinite(g[i]):
                    err = float("inf") if not np.isfinite(g[i]) else abs(g[i])
                else:
                    err = float(abs(mpmath.mpf(float(g[i])) - ref) / abs(ref))
                worst = max(worst, err)
    return worst


def _conditions(ref_fn, x) -> list:
    """The componentwise condition number of each output at the point ``x`` (50 digits),
    None where the output vanishes."""
    f0 = ref_fn(*x)
    out = []
    for k, value in enumerate(f0):
        if value == 0:
            out.append(None)
            continue
        tot = 0
        for j in range(len(x)):
            def g(y, j=j, k=k):
                z = list(x)
                z[j] = y
                return ref_fn(*z)[k]
            tot += abs(x[j] * mpmath.diff(g, x[j])) / abs(value)
        out.append(tot)
    return out


def condition(ref_fn, points, count=40) -> float:
    """Median componentwise condition number of the first output (50 digits)."""
    vals = []
    with mpmath.workdps(50):
        for i in range(min(count, len(points[0]))):
            cond = _conditions(ref_fn, [mpmath.mpf(float(p[i])) for p in points])[0]
            if cond is not None:
                vals.append(float(cond))
    return float(np.median(vals)) if vals else float("nan")


def _relative_errors(got, refs) -> list[float]:
    """The relative error of each output at one point (inf where the value is not finite;
    the absolute value where the reference is zero)."""
    out = []
    for g, ref in zip(got, refs, strict=True):
        if not np.isfinite(g):
            out.append(float("inf"))
        elif ref == 0:
            out.append(abs(float(g)))
        else:
            out.append(float(abs(mpmath.mpf(float(g)) - ref) / abs(ref)))
    return out


def error_in_condition_units(fn_outputs, ref_fn, points, count=40) -> float:
    """The worst, over points and outputs, of the relative error over u times that point's
    own condition number (u = 2**-53; a condition below 1 counts as 1): what a
    backward-stable evaluation keeps of order one, whatever the condition of the other
    points. Measured on the first ``count`` points and on the ``count`` of largest error (the
    condition costs a 50-digit derivative per argument)."""
    u = np.finfo(float).eps / 2
    got = [np.atleast_1d(np.asarray(g, dtype=float)) for g in fn_outputs(*points)]
    size = len(points[0])
    with mpmath.workdps(50):
        refs = [ref_fn(*[mpmath.mpf(float(p[i])) for p in points]) for i in range(size)]
        errors = [_relative_errors([g[i] for g in got], refs[i]) for i in range(size)]
        largest = sorted(range(size), key=lambda i: -max(errors[i]))[:count]
        worst = 0.0
        for i in sorted(set(range(min(count, size))) | set(largest)):
            x = [mpmath.mpf(float(p[i])) for p in points]
            for err, ref, cond in zip(errors[i], refs[i], _conditions(ref_fn, x), strict=True):
                if err == float("inf"):
                    return err
                if ref != 0 and cond is not None:
                    worst = max(worst, err / (u * max(float(cond), 1.0)))
    return worst


def kernels(reg: Registry) -> list[dict]:
    fam = reg.families
    p6 = geometry.perimeter_expr(6, geometry.MAIN_TEXT_PHI)
    naive = [p6, sp.diff(p6, eps), sp.diff(p6, theta), sp.diff(p6, theta, 2),
             sp.diff(p6, eps, theta)]

    def pick(name, **fixed):
        for v in fam[name].variants:
            if v.fixed_map == fixed:
                return v.expr
        raise KeyError(name)

    from derive.core.ir import DEFAULT

    out = []
    out.append({
        "name": "perimeter with derivatives (hexagon)", "args": (eps, theta, ell),
        "exprs": naive,
        "generated": vm.perimeter_with_derivatives,
        "kernel": (vm.perimeter_with_derivatives, "perimeter_with_derivatives__n6_phidefault"),
        "compiled": "perimeter_with_derivatives__n6_phidefault",
        "typical": [(-0.3, 0.3), (-1.2, 1.2), (0.5, 1.5)],
        "wide": [(-0.999, 10.0), "tan:1e8", (1e-3, 1e3)],
    })
    for name, args, fixed, typical, wide in [
        ("energy", (eps, theta, s0, r, ell), {"n": 6, "phi": DEFAULT},
         [(-0.3, 0.3), (-1.2, 1.2), (3.0, 4.5), (0.1, 10), (0.8, 1.1)],
         [(-0.999, 10.0), "tan:1e8", (1e-3, 100), (1e-6, 1e6), (1e-3, 1e3)]),
        ("bulk_modulus", (eps, s0, r), {"n": 6},
         [(-0.3, 0.3), (3.0, 4.5), (0.1, 10)],
         [(-0.999, 10.0), (1e-3, 100), "log:1e-6:1e8"]),
        ("landau_alpha", (eps, s0, r), {"n": 6, "phi": DEFAULT},
         [(-0.3, 0.3), (3.0, 4.5), (0.1, 10)],
         [(-0.999, 10.0), (1e-3, 100), "log:1e-6:1e8"]),
        ("landau_beta", (eps, s0, r), {"n": 6, "phi": DEFAULT},
         [(-0.3, 0.3), (3.0, 4.5), (0.1, 10)],
         [(-0.999, 10.0), (1e-3, 100), "log:1e-6:1e8"]),
        ("curved_critical_shape_index", (kappa,), {"order": 1, "n": 5},
         [(-1.0, 1.0)], ["log:1e-12:1"]),
    ]:
        kw = {k: v for k, v in fixed.items() if v != DEFAULT}
        suffix = "_".join(f"{k}{v}" for k, v in fixed.items())
        out.append({"name": name, "args": args, "exprs": [pick(name, **fixed)],
                    "generated": _bound(getattr(vm, name), kw),
                    "kernel": (getattr(vm, name), f"{name}__{suffix}"),
                    "compiled": f"{name}__{suffix}", "typical": typical, "wide": wide})
    # a modulus of the finite elasticity (no numba loop emitted for it)
    fixed = {"n": 6, "phi": DEFAULT}
    out.append({"name": "nonaffine_shear_modulus", "args": (eps, s0, r),
                "exprs": [pick("nonaffine_shear_modulus", **fixed)],
                "generated": _bound(vm.nonaffine_shear_modulus, {"n": 6}), "compiled": None,
                "kernel": (vm.nonaffine_shear_modulus, "nonaffine_shear_modulus__n6_phidefault"),
                "typical": [(0.05, 0.3), (3.0, 3.7), (0.1, 10)],
                "wide": [(0.3, 10.0), (1e-3, 3.7), "log:1e-6:1e8"]})
    return out


def _unchecked(measure):
    """``measure()`` with every domain check passing at no cost (Domain.holds returns True):
    the difference to the checked call is the checks' share of its time."""
    saved = _runtime.Domain.holds
    _runtime.Domain.holds = lambda self, arr: True
    try:
        return measure()
    finally:
        _runtime.Domain.holds = saved


#: typical values of each argument for the memory sweep (scalar integers keep defaults)
TYPICAL = {"eps": (-0.3, 0.3), "theta": (-1.2, 1.2), "ell": (0.5, 1.5), "ell0": (0.5, 2.0),
           "s0": (3.0, 4.5), "r": (0.1, 10.0), "phi": (-3.0, 3.0), "eps_abs": (0.01, 0.5),
           "x": (-0.5, 0.5), "y": (-0.5, 0.5), "xa": (-0.5, 0.5), "ya": (-0.5, 0.5),
           "xb": (0.6, 1.5), "yb": (0.6, 1.5), "curvature": (-1.0, 1.0),
           "kappa": (-1.0, 1.0), "curvature_area": (-2.0, 2.0), "radius": (0.5, 2.0),
           "cells": (50.0, 1000.0)}
N_MEMORY = 10**7




def memory(reg: Registry) -> list[dict]:
    """Peak traced memory (tracemalloc: NumPy's buffers included) of every public function
    on N_MEMORY points, against its inputs plus outputs."""
    import tracemalloc

    rows = []
    for fam in reg.families.values():
        if not fam.python:
            continue
        names = [a.name for a in fam.args if not a.notation.domain.integer
                 and a.default is None]
        if not names:
            continue
        if names[0] == "ax":  # the sphere kernels: vertices inside their domain
            points = vertex_points(rng, N_MEMORY, 0.05)
            inputs = [points[a] for a in names]
        else:
            inputs = [rng.uniform(*TYPICAL[a], N_MEMORY) for a in names]
        fn = getattr(vm, fam.name)
        # required integer arguments (n of polygon_area): the hexagon, the first moment
        ints = {a.name: (6 if a.name == "n" else 1) for a in fam.args
                if a.notation.domain.integer and a.default is None}
        probe = fn(*[a[:10] for a in inputs], **ints)  # a bundle may return more than its members
        outputs = len(probe) if isinstance(probe, tuple) else 1
        tracemalloc.start()
        t0 = time.perf_counter()
        fn(*inputs, **ints)
        seconds = time.perf_counter() - t0
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        base = (len(inputs) + outputs) * N_MEMORY * 8
        # the outputs are allocated inside the call (and counted in its peak); the inputs are not
        rows.append({"function": fam.name, "points": N_MEMORY, "arguments": len(inputs),
                     "outputs": outputs, "peak_bytes": peak,
                     "inputs_plus_outputs_bytes": base, "ratio": (peak + len(inputs)
                                                                   * N_MEMORY * 8) / base,
                     "ns_per_point": seconds / N_MEMORY * 1e9})
        print(f"memory {fam.name:<30} peak {peak / 1e6:8.1f} MB  x{rows[-1]['ratio']:.2f} of "
              f"inputs + outputs", flush=True)
        del inputs
    return rows


def cold_derive() -> dict:
    """The paper scene derived and emitted from nothing (``--no-cache``) into a temporary
    folder, on every core this machine gives the run: its wall time and the ten slowest
    families (worker seconds, from the run's own report)."""
    import subprocess
    import tempfile

    from derive.pipeline.parallel import default_jobs

    jobs = default_jobs()
    with tempfile.TemporaryDirectory(prefix="vmelastic-bench-") as folder:
        t0 = time.perf_counter()
        proc = subprocess.run([sys.executable, "-m", "derive", "--no-cache", "--out", folder,
                               "--jobs", str(jobs)], cwd=ROOT, capture_output=True, text=True,
                              check=True, timeout=1800)
        seconds = time.perf_counter() - t0
    families = []
    for line in proc.stderr.splitlines():  # the run reports on stderr
        words = line.split()
        if len(words) > 5 and words[0] == "derived" and words[5:7] == ["s", "(worker)"]:
            families.append((float(words[4]), words[1]))
    slowest = [{"family": name, "seconds": t} for t, name in sorted(families, reverse=True)[:10]]
    print(f"cold derive of the paper scene, {jobs} processes: {seconds:.1f} s", flush=True)
    return {"jobs": jobs, "seconds": seconds, "slowest": slowest}


def dask_sweep() -> dict | None:
    """bulk_modulus over a 10^8-point (s0, r, eps) grid on a local dask cluster (bounded
    memory), against the in-memory NumPy call on the largest grid that fits."""
    try:
        import dask
        import dask.array as da
    except ImportError:  # pragma: no cover - the optional extra
        return None
    side = 464  # 464^3 = 1.0e8 points
    s0 = da.linspace(3.0, 4.5, side, chunks=side).reshape(side, 1, 1)
    r = da.linspace(0.1, 10.0, side, chunks=side).reshape(1, side, 1)
    e = da.linspace(-0.3, 0.3, side, chunks=58).reshape(1, 1, side)
    lazy = vm.bulk_modulus(e, s0, r)
    from dask.diagnostics import ProgressBar

    with dask.config.set(scheduler="threads"), ProgressBar():  # progress on stdout
        t0 = time.perf_counter()
        total = float(lazy.sum().compute())
        lazy_s = time.perf_counter() - t0
    small = 215  # 215^3 = 1e7 points: in memory as NumPy arrays
    grid = np.meshgrid(np.linspace(3.0, 4.5, small), np.linspace(0.1, 10.0, small),
                       np.linspace(-0.3, 0.3, small), indexing="ij")
    s0n, rn, en = (np.ascontiguousarray(g) for g in grid)
    t0 = time.perf_counter()
    vm.bulk_modulus(en, s0n, rn)
    numpy_s = time.perf_counter() - t0
    return {"points": side**3, "chunks": int(lazy.npartitions), "seconds": lazy_s,
            "ns_per_point": lazy_s / side**3 * 1e9, "sum": total,
            "numpy_points": small**3, "numpy_ns_per_point": numpy_s / small**3 * 1e9}


def _bound(fn, extra):
    def call(*a):
        return (fn(*a, **extra),)

    return call


def sample(spec, size):
    if spec == "tan:1e8":  # |tan(theta)| up to 1e8
        return np.arctan(np.sign(rng.uniform(-1, 1, size)) * 10 ** rng.uniform(-2, 8, size))
    if isinstance(spec, str) and spec.startswith("log:"):
        lo, hi = (float(x) for x in spec.split(":")[1:])
        return 10 ** rng.uniform(np.log10(lo), np.log10(hi), size)
    return rng.uniform(*spec, size)


def run_kernels(reg: Registry) -> list[dict]:
    rows = []
    floors = None
    if compiled is not None:
        from bench import floors as floor_module

        floors = floor_module.load(reg, tuple(sorted({k.split("__")[0]
                                                      for k in compiled.__all__})))
    for k in kernels(reg):
        lam = sp.lambdify(k["args"], k["exprs"], modules=[
            {"PositiveCubicRoot": _runtime.positive_cubic_root}, "numpy"])
        ref = sp.lambdify(k["args"], k["exprs"], modules=[MPMATH_FORMS, "mpmath"])
        big = [sample(s, N_TIME) for s in k["typical"]]
        outputs = len(k["exprs"])
        floor = timed(lambda *a, m=outputs: tuple(a[0] + a[-1] for _ in range(m)), *big)
        gen_t = timed(k["generated"], *big)
        lam_t = timed(lam, *big)
        unchecked_t = _unchecked(lambda k=k, big=big: timed(k["generated"], *big))
        # the kernel's own arithmetic: one block already in cache, no checks, no copying
        public, kernel_name = k["kernel"]
        kernel = getattr(sys.modules[public.__module__], f"_{kernel_name}")
        cached = fastest(kernel, *[b[:_runtime.BLOCK] for b in big], repeats=200)
        row = {"kernel": k["name"], "outputs": len(k["exprs"]),
               "generated_ns": gen_t, "lambdify_ns": lam_t, "numpy_floor_ns": floor,
               "speedup_vs_lambdify": lam_t[0] / gen_t[0],
               "unchecked_ns": unchecked_t,
               "check_share": max(0.0, 1 - unchecked_t[0] / gen_t[0]),
               "kernel_in_cache_ns": cached,
               "speedup_bound_in_cache": lam_t[0] / cached}
        if k.get("compiled") and compiled is not None:
            fn = getattr(compiled, k["compiled"])
            fl = getattr(floors, k["compiled"] + "_floor")
            fc = getattr(floors, k["compiled"] + "_calls_floor")
            for f in (fn, fl, fc):
                f(*[a[:10] for a in big])  # compile before timing
            row["compiled_ns"] = timed(fn, *big)
            import numba

            fn(*[a[:10] for a in big], parallel=True)
            before = numba.get_num_threads()
            scaling = {}
            for threads in sorted({1, numba.config.NUMBA_NUM_THREADS}):
                numba.set_num_threads(threads)
                scaling[threads] = fastest(lambda *a, fn=fn: fn(*a, parallel=True), *big)
            numba.set_num_threads(before)
            row["compiled_parallel_ns"] = scaling
            row["compiled_parallel_per_core_over_calls_floor"] = {
                t: v * t for t, v in scaling.items()}
            row["compiled_floor_ns"] = timed(fl, *big)
            row["compiled_calls_floor_ns"] = timed(fc, *big)
            row["compiled_over_floor"] = row["compiled_ns"][0] / row["compiled_floor_ns"][0]
            row["calls_floor_over_floor"] = (row["compiled_calls_floor_ns"][0]
                                             / row["compiled_floor_ns"][0])
            row["compiled_over_calls_floor"] = (row["compiled_ns"][0]
                                                / row["compiled_calls_floor_ns"][0])
            row["compiled_parallel_per_core_over_calls_floor"] = {
                t: v / row["compiled_calls_floor_ns"][0]
                for t, v in row["compiled_parallel_per_core_over_calls_floor"].items()}
        for domain in ("typical", "wide"):
            pts = [sample(s, N_ERR) for s in k[domain]]
            row[f"{domain}_error_generated"] = max_rel_error(k["generated"], ref, pts)
            with np.errstate(all="ignore"):
                row[f"{domain}_error_lambdify"] = max_rel_error(
                    lambda *a, lam=lam: [np.broadcast_to(v, a[0].shape) for v in lam(*a)],
                    ref, pts)
            row[f"{domain}_condition"] = condition(ref, pts)
            row[f"{domain}_error_in_condition_units"] = error_in_condition_units(
                k["generated"], ref, pts)
        rows.append(row)
        print(f"{row['kernel']:<40} gen {gen_t[0]:8.1f} ns  lambdify {lam_t[0]:8.1f} ns  "
              f"x{row['speedup_vs_lambdify']:.2f}  wide err {row['wide_error_generated']:.2e}"
              f" vs {row['wide_error_lambdify']:.2e}", flush=True)
    return rows


def ladder() -> dict:
    s0v, rv = 3.6, 10.0
    estar = vm.critical_strain(s0v, rv)
    gaps = np.logspace(-8, np.log10(0.15), 30)
    e = estar - gaps
    exact_tilt, landau_tilt = vm.minimising_tilt(e, s0v, rv), vm.landau_tilt(e, s0v, rv)
    exact_k, landau_k = vm.bulk_modulus(e, s0v, rv), vm.landau_bulk_modulus(e, s0v, rv)
    big = estar - 10 ** rng.uniform(-8, -1, N_TIME)
    cost = {"minimising_tilt": timed(vm.minimising_tilt, big, np.full_like(big, s0v),
                                     np.full_like(big, rv))[0],
            "landau_tilt": timed(vm.landau_tilt, big, np.full_like(big, s0v),
                                 np.full_like(big, rv))[0],
            "bulk_modulus": timed(vm.bulk_modulus, big, np.full_like(big, s0v),
                                  np.full_like(big, rv))[0],
            "landau_bulk_modulus": timed(vm.landau_bulk_modulus, big, np.full_like(big, s0v),
                                         np.full_like(big, rv))[0]}
    kap = np.logspace(-4, 0, 25)  # the series' declared range: |kappa| <= 1
    curv = {"kappa": kap.tolist()}
    for sign, label in ((1, "sphere"), (-1, "hyperbolic")):
        ex = vm.geodesic_area_ratio(sign * kap, n=5)
        for order in (1, 2, 3, 4):
            ser = vm.geodesic_area_ratio(sign * kap, n=5, order=order)
            curv[f"{label}_order{order}"] = (np.abs(ser - ex) / ex).tolist()
    kbig = 10 ** rng.uniform(-4, 0, N_TIME)
    curv["cost_exact_ns"] = timed(lambda k: vm.geodesic_area_ratio(k, n=5), kbig)[0]
    curv["cost_order1_ns"] = timed(lambda k: vm.geodesic_area_ratio(k, n=5, order=1), kbig)[0]
    return {"landau": {"gap": gaps.tolist(),
                       "tilt_rel_error": (np.abs(landau_tilt - exact_tilt) / exact_tilt).tolist(),
                       "bulk_rel_error": (np.abs(landau_k - exact_k) / exact_k).tolist(),
                       "cost_ns": cost},
            "curvature": curv}


def markdown(rows, lad) -> str:
    lines = ["| kernel | outputs | generated ns/pt (min-max) | lambdify ns/pt | NumPy floor "
             "ns/pt | speed-up | compiled ns/pt (over memory floor) | compiled: library-call "
             "floor ns/pt (over memory floor; compiled over it) | typical max rel. error gen "
             "/ lambdify (median cond.) | wide max rel. error gen / lambdify (median cond.) | "
             "worst error / (u cond) per point, typical / wide |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r_ in rows:
        g, lmb, fl = r_["generated_ns"], r_["lambdify_ns"], r_["numpy_floor_ns"]
        lines.append(
            f"| {r_['kernel']} | {r_['outputs']} | {g[0]:.0f} ({g[1]:.0f}-{g[2]:.0f}) | "
            f"{lmb[0]:.0f} | {fl[0]:.1f} | {r_['speedup_vs_lambdify']:.2f}x | "
            + (f"{r_['compiled_ns'][0]:.1f} ({r_['compiled_over_floor']:.1f}x) | "
               f"{r_['compiled_calls_floor_ns'][0]:.1f} ({r_['calls_floor_over_floor']:.1f}x; "
               f"{r_['compiled_over_calls_floor']:.1f}x) | "
               if "compiled_ns" in r_ else "- | - | ") +
            f"{r_['typical_error_generated']:.1e} / {r_['typical_error_lambdify']:.1e} "
            f"({r_['typical_condition']:.1f}) | {r_['wide_error_generated']:.1e} / "
            f"{r_['wide_error_lambdify']:.1e} ({r_['wide_condition']:.1e}) | "
            f"{r_['typical_error_in_condition_units']:.1f} / "
            f"{r_['wide_error_in_condition_units']:.1f} |")
    c = lad["landau"]["cost_ns"]
    lines += ["", "Approximation ladder (hexagon, s0 = 3.6, r = 10): relative error of the "
              "Landau quartic against the exact minimisation",
              "", "| eps* - eps | tilt | bulk modulus |", "|---|---|---|"]
    for gap, et, ek in zip(lad["landau"]["gap"][::6], lad["landau"]["tilt_rel_error"][::6],
                           lad["landau"]["bulk_rel_error"][::6], strict=True):
        lines.append(f"| {gap:.1e} | {et:.1e} | {ek:.1e} |")
    lines += ["", f"Cost (ns/pt): exact tilt {c['minimising_tilt']:.0f}, Landau tilt "
              f"{c['landau_tilt']:.0f}; exact K {c['bulk_modulus']:.0f}, Landau K "
              f"{c['landau_bulk_modulus']:.0f}.", "",
              "Curvature ladder (pentagon): relative error of the series in kappa = K R^2 "
              "against the exact geodesic polygon", "",
              "| kappa | sphere m=1 | m=2 | m=4 | hyperbolic m=1 | m=2 | m=4 |",
              "|---|---|---|---|---|---|---|"]
    cv = lad["curvature"]
    for i in range(0, len(cv["kappa"]), 6):
        lines.append(f"| {cv['kappa'][i]:.1e} | " + " | ".join(
            f"{cv[f'{s}_order{o}'][i]:.1e}" for s in ("sphere", "hyperbolic")
            for o in (1, 2, 4)) + " |")
    lines += ["", f"Cost (ns/pt): exact {cv['cost_exact_ns']:.0f}, first order "
              f"{cv['cost_order1_ns']:.0f}."]
    return "\n".join(lines) + "\n"


def plot(rows, lad) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, bx) = plt.subplots(1, 2, figsize=(9, 3.6))
    for r_ in rows:
        for who, marker in (("generated", "o"), ("lambdify", "x")):
            t = r_[f"{who}_ns"][0]
            err = max(r_[f"wide_error_{who}"], 1e-17)
            ax.scatter(t, err, marker=marker)
            if who == "generated":
                ax.annotate(r_["kernel"].split(" (")[0], (t, err), fontsize=6)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("ns per point (10^6 points)")
    ax.set_ylabel("max relative error, wide domain")
    ax.set_title("work-precision: o generated, x lambdify", fontsize=9)
    lan = lad["landau"]
    bx.loglog(lan["gap"], lan["tilt_rel_error"], label="Landau tilt")
    bx.loglog(lan["gap"], lan["bulk_rel_error"], label="Landau K")
    cv = lad["curvature"]
    for o in (1, 2, 4):
        bx.loglog(cv["kappa"], np.maximum(cv[f"sphere_order{o}"], 1e-17), ls="--",
                  label=f"geodesic series m={o} (x = kappa)")
    bx.set_xlabel("eps* - eps   or   kappa = K R^2")
    bx.set_ylabel("relative error")
    bx.set_title("approximation ladder", fontsize=9)
    bx.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(OUT / "work_precision.png", dpi=130)


def stability(reg: Registry) -> list[dict]:
    """The named extreme cases of tests/support/stability_cases.py, reported per function."""
    sys.path.insert(0, str(ROOT))
    from derive.core.forms import ConvexRoot
    from tests.support.stability_cases import CASES, applicable, evaluate

    rows = []
    for case in CASES:
        for fam in reg.families.values():
            if not fam.python or not applicable(fam, case):
                continue
            if any(v.expr.atoms(ConvexRoot) for v in fam.variants):
                continue
            err, kap = evaluate(vm, fam, case)
            rows.append({"case": case, "function": fam.name, "error_eps": err,
                         "condition": kap})
    return rows


def tissue_against_tyssue(ncells: int = 256, seed: int = 0, lloyd: int = 20, s0: float = 3.6,
                          r: float = 1.0) -> dict | None:
    """The periodic vertex model (simulation/periodic.py) against tyssue on the same tiling
    (N = 256, Lloyd-relaxed, s0 = 3.6, r = 1, mean cell area 1: no edge collapses): one
    energy-and-gradient evaluation (median of repeats) and one full relaxation from the same
    start, each one's final energy and the largest vertex difference between them."""
    from reference import tyssue_sheet
    from simulation.periodic import PeriodicModel, random_tiling, relax

    if not tyssue_sheet.available():
        return None
    tiling = random_tiling(ncells, seed, lloyd)
    model = PeriodicModel(tiling, s0, r)
    flat = tiling.vertices.ravel()
    sheet, tmodel = tyssue_sheet.sheet(tiling, s0, r), tyssue_sheet.model()

    def ours():
        return model.energy_and_gradient(flat, tiling.box)

    def theirs():
        sheet.vert_df[["x", "y"]] = np.mod(tiling.vertices, np.diag(tiling.box))
        return tyssue_sheet.energy_and_gradient(sheet, tmodel)

    def median_seconds(fn, repeats):
        fn()
        times = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            fn()
            times.append(time.perf_counter() - t0)
        return sorted(times)[len(times) // 2]

    eval_ours, eval_theirs = median_seconds(ours, 51), median_seconds(theirs, 11)
    e_ours, e_theirs = ours()[0], theirs()[0]
    t0 = time.perf_counter()
    relaxed = relax(tiling, s0, r, tiling.box)
    relax_ours = time.perf_counter() - t0
    sheet = tyssue_sheet.sheet(tiling, s0, r)
    t0 = time.perf_counter()
    energy, force, vertices, result = tyssue_sheet.relax(sheet, tmodel, gtol=1e-9)
    relax_theirs = time.perf_counter() - t0
    side = np.diag(tiling.box)
    diff = vertices - relaxed.original_vertices()
    diff -= np.rint(diff / side) * side
    diff -= diff.mean(axis=0)  # the translation both leave free
    out = {"ncells": ncells, "seed": seed, "lloyd": lloyd, "s0": s0, "r": r,
           "collapsed": relaxed.collapsed,
           "eval_seconds": eval_ours, "tyssue_eval_seconds": eval_theirs,
           "eval_ratio": eval_theirs / eval_ours, "start_energy": e_ours,
           "tyssue_start_energy": e_theirs,
           "relax_seconds": relax_ours, "tyssue_relax_seconds": relax_theirs,
           "relax_ratio": relax_theirs / relax_ours,
           "energy": relaxed.state.energy, "tyssue_energy": energy,
           "force": relaxed.state.force, "tyssue_force": force,
           "tyssue_evaluations": int(result.nfev),
           "max_vertex_difference": float(np.max(np.abs(diff)))}
    print(f"tissue against tyssue, N = {ncells}: evaluation {eval_ours * 1e3:.2f} ms against "
          f"{eval_theirs * 1e3:.1f} ms, relaxation {relax_ours:.2f} s against "
          f"{relax_theirs:.1f} s", flush=True)
    return out


def tissue_markdown(t: dict | None) -> str:
    if not t:
        return "\nPeriodic vertex model against tyssue: not run (tyssue not installed).\n"
    return (f"\nPeriodic vertex model (`simulation/periodic.py`) against tyssue "
            f"{_tyssue_version()}, the same tiling (N = {t['ncells']}, seed {t['seed']}, "
            f"{t['lloyd']} Lloyd steps; s0 = {t['s0']}, r = {t['r']}, mean cell area 1), in "
            "one run\n\n| | this package | tyssue | ratio |\n|---|---|---|---|\n"
            f"| one energy and gradient (ms, median) | {t['eval_seconds'] * 1e3:.2f} | "
            f"{t['tyssue_eval_seconds'] * 1e3:.1f} | {t['eval_ratio']:.0f}x |\n"
            f"| energy at the start | {t['start_energy']:.15g} | "
            f"{t['tyssue_start_energy']:.15g} | |\n"
            f"| full relaxation (s) | {t['relax_seconds']:.2f} | "
            f"{t['tyssue_relax_seconds']:.1f} ({t['tyssue_evaluations']} evaluations) | "
            f"{t['relax_ratio']:.0f}x |\n"
            f"| relaxed energy | {t['energy']:.15g} | {t['tyssue_energy']:.15g} | |\n"
            f"| largest force component | {t['force']:.1e} | {t['tyssue_force']:.1e} | |\n"
            f"\nLargest difference of the relaxed vertices (modulo the box, the common "
            f"translation removed): {t['max_vertex_difference']:.1e}.\n")


def _tyssue_version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("tyssue")
    except PackageNotFoundError:  # pragma: no cover
        return "(not installed)"


def main() -> None:
    if sys.argv[1:] == ["--only", "tissue"]:  # this section alone, into the last results
        results = json.loads((OUT / "results.json").read_text())
        results["tissue"] = tissue_against_tyssue()
        (OUT / "results.json").write_text(json.dumps(results, indent=1))
        text = (OUT / "results.md").read_text()
        head, mark, _ = text.partition("\nPeriodic vertex model")
        (OUT / "results.md").write_text(head + tissue_markdown(results["tissue"]))
        return
    from derive.pipeline import cache

    reg = Registry.derive(store=cache.Store())  # variants from the content cache
    rows = run_kernels(reg)
    mem = memory(reg)
    sweep = dask_sweep()
    lad = ladder()
    stab = stability(reg)
    derive_run = cold_derive()
    tissue = tissue_against_tyssue()
    meta = {"python": platform.python_version(), "numpy": np.__version__,
            "sympy": sp.__version__, "machine": platform.machine(), "points": N_TIME,
            "repeats": REPEATS}
    (OUT / "results.json").write_text(json.dumps({"meta": meta, "kernels": rows,
                                                  "memory": mem, "dask": sweep,
                                                  "ladder": lad, "stability": stab,
                                                  "cold_derive": derive_run,
                                                  "tissue": tissue}, indent=1))
    text = markdown(rows, lad)
    text += ("\nCompiled backend on all cores (parallel=True): ns/pt by thread count (the "
             "least of 15 calls after 3 warm-up calls), and "
             "per core (ns/pt times threads) over the library-call floor\n\n| kernel | "
             "threads: ns/pt | per core over call floor |\n|---|---|---|\n")
    for r_ in rows:
        if "compiled_parallel_ns" in r_:
            text += (f"| {r_['kernel']} | " + ", ".join(
                f"{t}: {v:.1f}" for t, v in r_["compiled_parallel_ns"].items()) + " | "
                + ", ".join(f"{t}: {v:.2f}x" for t, v in
                            r_["compiled_parallel_per_core_over_calls_floor"].items()) + " |\n")
    text += ("\nDomain checks' share of a call (the same call with the checks made free), "
             "10^6 points; and the kernel's arithmetic alone (its NumPy calls on one block of "
             f"{_runtime.BLOCK} points already in cache: no checks, no reading from memory, no "
             "copying out), which bounds the speed-up any evaluation by NumPy calls of this "
             "program can reach over lambdify\n\n| kernel | checked ns/pt | unchecked ns/pt | "
             "check share | arithmetic alone ns/pt | bound on the speed-up |\n"
             "|---|---|---|---|---|---|\n")
    for r_ in rows:
        text += (f"| {r_['kernel']} | {r_['generated_ns'][0]:.1f} | {r_['unchecked_ns'][0]:.1f}"
                 f" | {100 * r_['check_share']:.0f} % | {r_['kernel_in_cache_ns']:.1f} | "
                 f"{r_['speedup_bound_in_cache']:.2f}x |\n")
    text += (f"\nPeak memory on {N_MEMORY:.0e} points (tracemalloc), over the inputs plus "
             "outputs\n\n| function | arrays in | out | peak MB | ratio | ns/pt |\n"
             "|---|---|---|---|---|---|\n")
    for m in mem:
        text += (f"| {m['function']} | {m['arguments']} | {m['outputs']} | "
                 f"{m['peak_bytes'] / 1e6:.0f} | {m['ratio']:.2f} | {m['ns_per_point']:.1f} |\n")
    text += (f"\nCold derive of the paper scene (`python -m derive --no-cache`, "
             f"{derive_run['jobs']} processes): {derive_run['seconds']:.1f} s. Slowest "
             "families (worker seconds): " + ", ".join(
                 f"{f['family']} {f['seconds']:.1f}" for f in derive_run["slowest"]) + ".\n")
    if sweep:
        text += (f"\nDask: bulk_modulus on a {sweep['points']:.1e}-point (s0, r, eps) grid, "
                 f"{sweep['chunks']} blocks, threaded scheduler: {sweep['seconds']:.1f} s, "
                 f"{sweep['ns_per_point']:.1f} ns/pt; in-memory NumPy on "
                 f"{sweep['numpy_points']:.1e} points: {sweep['numpy_ns_per_point']:.1f} "
                 f"ns/pt (ratio {sweep['ns_per_point'] / sweep['numpy_ns_per_point']:.2f}).\n")
    text += ("\nStability catalogue (tests/support/stability_cases.py): worst error per case over "
             "the functions it applies to, in double epsilons, with the condition number "
             "where the error exceeded 16 eps\n\n| case | functions | worst error (eps) | "
             "function | condition |\n|---|---|---|---|---|\n")
    for case in dict.fromkeys(r_["case"] for r_ in stab):
        mine = [r_ for r_ in stab if r_["case"] == case]
        top = max(mine, key=lambda r_: r_["error_eps"])
        text += (f"| {case} | {len(mine)} | {top['error_eps']:.1f} | {top['function']} | "
                 f"{top['condition']:.3g} |\n")
    text += tissue_markdown(tissue)  # last: --only tissue rewrites from here on
    (OUT / "results.md").write_text(text)
    plot(rows, lad)
    print((OUT / "results.md").read_text())


if __name__ == "__main__":
    main()
