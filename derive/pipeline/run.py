"""derive -> compare -> emit -> commit: the whole run of ``python -m derive``.

A scene (:mod:`derive.pipeline.scene`) names what to derive; the registry builds the variants
its selection asks for (SymPy work, timed per quantity, each variant cached by content,
:mod:`derive.pipeline.cache`); the paper's comparisons run if the scene emits errata; every
emitter the scene asks for renders into one :class:`~derive.emit.staging.Staging`; only when
all of them succeeded are the files written (see :mod:`derive.emit.staging` for the atomicity
guarantees). A re-run with nothing changed reuses the rendered files and does no SymPy work.
"""

from __future__ import annotations

import os
import sys
import time
from collections.abc import Callable
from pathlib import Path

from ..core.registry import Registry, variant_specs
from ..emit import EmitInputs, Figure, emitters_for
from ..emit.staging import Staging
from . import cache
from . import scene as scenes

REPO = scenes.REPO
EMIT_DIR = REPO / "derive" / "emit"
TEX_ROOT = "tex"


def default_out(scene: scenes.Scene) -> Path:
    return scene.default_out()


def _figures(scene: scenes.Scene) -> tuple[Figure, ...]:
    """The scene's figures as the demo manuscript in its default output folder sees them."""
    tex_dir = scene.default_out() / TEX_ROOT
    return tuple(Figure(Path(os.path.relpath(REPO / path, tex_dir)).as_posix(), Path(path).stem)
                 for path in scene.figures)


def _physics_title() -> str:
    from .. import physics

    return physics.TITLE


def _errata_about() -> str:
    import textwrap

    from .. import paper

    return "\n".join(textwrap.wrap(paper.ABOUT, 96))


def _errata_sources() -> tuple[str, ...]:
    from .. import paper

    return paper.SOURCES


def render(scene: scenes.Scene = scenes.PAPER, use_cache: bool = True,
           report: Callable[[str], None] | None = None) -> Staging:
    report = report or (lambda _msg: None)
    start = time.perf_counter()
    selection = scene.selection()
    emitters = emitters_for(scene.outputs, bool(scene.compiled))
    variant_keys = [cache.variant_key(decl, kwargs)
                    for decl, kwargs, _ in variant_specs(scene.quantities, selection)]
    errata_key = cache.key("errata", cache.source_digest(
        cache.module_closure("derive.paper"))) if "errata" in scene.outputs else ""
    out_key = cache.key("outputs", variant_keys, scene.fingerprint(),
                        cache.tree_digest(EMIT_DIR), scene.outputs, scene.package,
                        scene.compiled, scene.figures, scene.example, errata_key)
    if use_cache:
        staged = cache.load("outputs", out_key)
        if isinstance(staged, Staging):
            report(f"scene {scene.name}: nothing changed, {len(staged.files)} cached "
                   f"file(s), {time.perf_counter() - start:.2f} s")
            return staged
    registry = Registry.derive(scene.quantities, selection, report,
                               cache.Store() if use_cache else None)
    comparisons = None
    if "errata" in scene.outputs:
        from ..paper import compare_all

        t0 = time.perf_counter()
        comparisons = cache.load("errata", errata_key) if use_cache else None
        if not isinstance(comparisons, dict):
            comparisons = compare_all()
            if use_cache:
                cache.store("errata", errata_key, comparisons)
        found = list(comparisons.values())
        report(f"compared with paper {time.perf_counter() - t0:7.2f} s "
               f"({sum(not c.agrees for c in found)} disagreement(s) of {len(found)})")
    inputs = EmitInputs(registry=registry, comparisons=comparisons, scene=scene.name,
                        package=scene.package, compiled=scene.compiled,
                        figures=_figures(scene), example=scene.example,
                        errata="errata" in scene.outputs, title=_physics_title(),
                        about_errata=_errata_about() if "errata" in scene.outputs else "",
                        errata_sources=_errata_sources())
    staging = Staging()
    for emitter in emitters:
        emitter.emit(inputs, staging)
        report(f"emitted {emitter.name:<12}{time.perf_counter() - start:7.2f} s (cumulative)")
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
