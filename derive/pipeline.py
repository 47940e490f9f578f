"""derive -> emit -> write: the whole run of ``python -m derive``.

A scene (:mod:`derive.scene`) names what to derive; the registry derives it (SymPy work,
timed per quantity, each family cached by content, :mod:`derive.cache`); every emitter the
scene asks for renders into one :class:`~derive.emit.staging.Staging`; only when all of them
succeeded are the files written (see :mod:`derive.emit.staging` for the atomicity
guarantees). A re-run with nothing changed reuses the rendered files and does no SymPy work.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from pathlib import Path

from . import cache
from . import scene as scenes
from .emit.staging import Staging
from .registry import Registry

REPO = scenes.REPO
EMIT_DIR = Path(__file__).resolve().parent / "emit"


def default_out(scene: scenes.Scene) -> Path:
    return scene.default_out()


def render(scene: scenes.Scene = scenes.PAPER, use_cache: bool = True,
           report: Callable[[str], None] | None = None) -> Staging:
    from .emit.errata import emitter as errata_emitter
    from .emit.latex import emitter as latex_emitter
    from .emit.python import emitter as python_emitter

    report = report or (lambda _msg: None)
    start = time.perf_counter()
    with scenes.active(scene):
        keys = Registry.keys_for(scene.quantities, scene.fingerprint())
        errata_key = cache.key("errata", cache.source_digest(
            cache.module_closure("derive.errata"))) if "errata" in scene.outputs else ""
        out_key = cache.key("outputs", keys, cache.tree_digest(EMIT_DIR), scene.outputs,
                            scene.package, scene.compiled, scene.figures, errata_key)
        if use_cache:
            staged = cache.load("outputs", out_key)
            if staged is not None:
                report(f"scene {scene.name}: nothing changed, {len(staged.files)} cached "
                       f"file(s), {time.perf_counter() - start:.2f} s")
                return staged
        registry = Registry.derive(scene.quantities, report, keys if use_cache else None)
        staging = Staging()
        if "python" in scene.outputs:
            python_emitter.emit(registry, staging, package=scene.package)
            if scene.compiled:
                from .emit.numba import emitter as numba_emitter

                numba_emitter.emit(registry, staging, scene.compiled, package=scene.package)
            report(f"emitted Python      {time.perf_counter() - start:7.2f} s (cumulative)")
        if "latex" in scene.outputs:
            latex_emitter.emit(registry, staging, scene=scene)
            report(f"emitted LaTeX       {time.perf_counter() - start:7.2f} s (cumulative)")
        if "errata" in scene.outputs:
            from . import errata

            t0 = time.perf_counter()
            found = cache.load("errata", errata_key) if use_cache else None
            if found is None:
                found = errata.compare_all()
                if use_cache:
                    cache.store("errata", errata_key, found)
            report(f"compared with paper {time.perf_counter() - t0:7.2f} s "
                   f"({sum(not c.agrees for c in found)} disagreement(s) of {len(found)})")
            errata_emitter.emit(found, staging)
        staging.validate()
    if use_cache:
        cache.store("outputs", out_key, staging)
    return staging


def run(scene: scenes.Scene = scenes.PAPER, out: Path | None = None, quiet: bool = False,
        use_cache: bool = True) -> list[str]:
    def report(msg: str) -> None:
        if not quiet:
            print(msg, file=sys.stderr, flush=True)

    out = default_out(scene) if out is None else Path(out)
    staging = render(scene, use_cache, report)
    changed = staging.commit(out)
    report(f"wrote {len(changed)} changed file(s) of {len(staging.files)} into {out}")
    for rel in changed:
        report(f"  {rel}")
    return changed
