"""The benchmark's floor kernels, built from the compiled backend's kernels and imported.

Written into build/bench/floors.py from bench/templates/floors.py.jinja on each run; they are
a measuring instrument, not part of the package users install.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

from derive.emit.numba.emitter import compiled_kernels, printed_library_calls
from derive.emit.staging import environment

HERE = Path(__file__).resolve().parent
BUILD = HERE.parent / "build" / "bench"


def load(registry, names: tuple[str, ...]):
    """The floors module for the named families' compiled kernels."""
    kernels = [(k, printed_library_calls(k.variant)) for k in compiled_kernels(registry, names)]
    helpers = sorted({h for k, _ in kernels for h in k.helpers})
    text = environment(HERE / "templates").get_template("floors.py.jinja").render(
        kernels=kernels, helpers=helpers)
    BUILD.mkdir(parents=True, exist_ok=True)
    path = BUILD / "floors.py"
    path.write_text(text, encoding="utf-8")
    spec = importlib.util.spec_from_file_location("vmelastic_bench_floors", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module
