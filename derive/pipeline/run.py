"""derive -> compare -> emit -> commit: the whole run of ``python -m derive``.

A scene (:mod:`derive.pipeline.scene`) names what to derive; the registry builds the variants
its selection asks for (SymPy work, timed per quantity, each variant cached by content,
:mod:`derive.pipeline.cache`); the paper's comparisons run if the scene emits errata; every
emitter the scene asks for renders into one :class:`~derive.emit.staging.Staging`; only when
all of them succeeded are the files written (see :mod:`derive.emit.staging` for the atomicity
guarantees). A re-run with nothing changed reuses the rendered files and does no SymPy work.
"""

from __future__ import annotations

import difflib
import functools
import os
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

from ..core.registry import Builder, Registry, variant_specs
from ..emit import EmitInputs, Figure, emitters_for
from ..emit.staging import Staging, recover
from ..numeric import memo
from . import cache, destination, parallel, signing
from . import scene as scenes

REPO = scenes.REPO
EMIT_DIR = REPO / "derive" / "emit"
NUMERIC_DIR = REPO / "derive" / "numeric"


@functools.cache
def numeric_salt() -> str:
    """The numerical stage's source and the forms it rewrites: a memo of its steps is valid
    while these are unchanged."""
    return cache.key("numeric", cache.tree_digest(NUMERIC_DIR),
                     cache.tree_digest(REPO / "derive" / "core"))


TEX_ROOT = "tex"


def _project() -> dict:
    """The [project] table of the repository's pyproject.toml (read as TOML, nothing run)."""
    try:
        import tomllib
    except ModuleNotFoundError:  # Python 3.10
        import tomli as tomllib
    return tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))["project"]


def _math():
    """The paper's notation without macros, as the equation files show it (docstrings)."""
    from ..emit.latex.printer import latex

    return functools.partial(latex, macros=False)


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

    return paper.SOURCES + paper.DATA


def _errata_coverage() -> tuple:
    from ..paper.coverage import displays_numbered

    return displays_numbered()


def _errata_not_claims() -> tuple:
    from ..paper.coverage import NOT_CLAIMS

    return NOT_CLAIMS


def _errata_census() -> str:
    from ..paper.coverage import census_summary

    return census_summary()


def _errata_claims() -> tuple:
    from ..paper.coverage import CLAIMS

    return CLAIMS


def _errata_data() -> list[str]:
    """The digest of each data file the comparisons read (a missing one: its comparison
    raises, naming it)."""
    import hashlib

    from .. import paper

    return [hashlib.sha256(path.read_bytes()).hexdigest() if path.is_file() else "missing"
            for path in (paper.ROOT / rel for rel in paper.DATA)]


def comparisons_key() -> str:
    """The cache key of the comparisons with the paper: the content of every module they are
    made in and of the data they read."""
    return cache.key("errata", cache.source_digest(cache.module_closure("derive.paper")),
                     _errata_data())


def coverage_key() -> str:
    """The sources of the coverage tables and the census the errata show (not inputs of the
    comparisons: changing them re-renders the errata, it does not rerun the comparisons)."""
    return cache.source_digest(cache.module_closure("derive.paper.coverage"))


def render(scene: scenes.Scene = scenes.PAPER, use_cache: bool = True,
           report: Callable[[str], None] | None = None, jobs: int | None = None) -> Staging:
    """The scene's files, staged. ``jobs`` processes (default: the cores) derive the families
    the cache lacks and run the emitters; without the cache, a temporary one serves the run.
    The rendered files are taken from the cache when it holds them, but are stored there
    only by :func:`run`, once they are committed."""
    return _render_keyed(scene, use_cache, report, jobs)[0]


def _render_keyed(scene: scenes.Scene, use_cache: bool, report: Callable[[str], None] | None,
                  jobs: int | None) -> tuple[Staging, str | None]:
    """The staged files and the cache key to store them under (None: they came from the
    cache, or the cache is not used)."""
    report = report or (lambda _msg: None)
    jobs = parallel.default_jobs() if jobs is None else jobs
    if use_cache:
        return _render(scene, True, report, jobs, cache.cache_dir())
    # a private cache and a key of this run's own: nothing of it outlives the run
    with tempfile.TemporaryDirectory(prefix="vmelastic-derive-") as folder, \
            signing.ephemeral():
        return _render(scene, False, report, jobs, Path(folder))


def _render(scene: scenes.Scene, use_cache: bool, report: Callable[[str], None], jobs: int,
            folder: Path) -> tuple[Staging, str | None]:
    start = time.perf_counter()
    selection = scene.selection()
    emitters = emitters_for(scene.outputs, bool(scene.compiled))
    store = cache.Store(folder)  # owns each variant's key, computed here once
    variant_keys = []
    specs: dict[str, list[dict]] = {}  # each family's builder arguments
    for decl, kwargs, _ in variant_specs(scene.quantities, selection):
        variant_keys.append(store.key(decl, kwargs))
        specs.setdefault(decl.name, []).append(kwargs)
    errata_key = comparisons_key() if "errata" in scene.outputs else ""
    out_key = cache.key("outputs", scene.name, variant_keys, scene.fingerprint(),
                        cache.tree_digest(EMIT_DIR), cache.tree_digest(NUMERIC_DIR),
                        scene.outputs, scene.package,
                        scene.compiled, scene.figures, scene.example, errata_key,
                        coverage_key() if errata_key else "",
                        str(_project()["version"]))
    if use_cache:
        staged = cache.load("outputs", out_key)
        if isinstance(staged, Staging):
            report(f"scene {scene.name}: nothing changed, {len(staged.files)} cached "
                   f"file(s), {time.perf_counter() - start:.2f} s")
            return staged, None
    comparisons = None
    if "errata" in scene.outputs and use_cache:
        comparisons = cache.load("errata", errata_key)
    sides: list = []
    if "errata" in scene.outputs and not isinstance(comparisons, dict):
        from ..paper import compare_module
        from ..paper.compare import MODULES

        sides = [functools.partial(compare_module, module) for module in MODULES]
    # the families are loaded from the cache here as their workers finish them, while the
    # others are still being derived; the registry is then assembled from what is loaded
    builder = Builder(store)
    by_workers: set[str] = set()  # reported by the workers as derived: not "cached" again

    def load(names: list[str]) -> None:
        by_workers.update(names)
        for name in names:
            for kwargs in specs.get(name, ()):
                builder.variant(name, kwargs)

    t0 = time.perf_counter()
    compared = parallel.prebuild(scene.quantities, selection, store, jobs, report,
                                 sides=sides, done_hook=load)
    if sides:
        comparisons = {}
        for part in compared:
            comparisons.update(part)
        if use_cache:
            cache.store("errata", errata_key, comparisons)
        found = list(comparisons.values())
        report(f"compared with paper {time.perf_counter() - t0:7.2f} s "
               f"({sum(not c.agrees for c in found)} disagreement(s) of {len(found)}; "
               "alongside the derivations)")
    registry = Registry.derive(scene.quantities, selection, report, builder=builder,
                               reported=by_workers)
    inputs = EmitInputs(registry=registry, comparisons=comparisons, scene=scene.name,
                        package=scene.package, compiled=scene.compiled,
                        figures=_figures(scene), example=scene.example,
                        errata="errata" in scene.outputs, title=_physics_title(),
                        about_errata=_errata_about() if "errata" in scene.outputs else "",
                        errata_sources=_errata_sources(),
                        coverage=_errata_coverage() if "errata" in scene.outputs else (),
                        claims=_errata_claims() if "errata" in scene.outputs else (),
                        not_claims=_errata_not_claims() if "errata" in scene.outputs else (),
                        census=_errata_census() if "errata" in scene.outputs else "",
                        project=_project(), math=_math())
    # the numerical stage's rewrites and CSE, by the content of what they are given: the
    # same variant's kernel in another scene or run reads them (a private cache for a run
    # without the cache: nothing of it outlives the run)
    with memo.installed(lambda k: cache.load("numeric", k, folder),
                        lambda k, v: cache.store("numeric", k, v, folder), numeric_salt()):
        staging = parallel.emit_all(emitters, inputs, jobs, report)
    staging.validate()
    report(f"rendered {len(staging.files)} file(s) in {time.perf_counter() - start:.2f} s")
    return staging, out_key if use_cache else None


class EnvironmentProblem(RuntimeError):
    """Something the run needs that this machine lacks (a build tool, a usable cache
    folder): found before any derivation, said in one line."""


def preflight(scene: scenes.Scene, use_cache: bool) -> None:
    """EnvironmentProblem if the run would fail for want of something it needs, checked
    before any work: the formatter of the generated Python, and the cache folder (and
    SceneError for an ``example`` that names no equation of the scene)."""
    if scene.example and "latex" in scene.outputs:
        stems = {decl.name if not fixed else
                 f"{decl.name}-" + "_".join(f"{k}{v}" for k, v in fixed).replace("_", "-")
                 for decl, _, fixed in variant_specs(scene.quantities, scene.selection())}
        if scene.example not in stems:
            close = difflib.get_close_matches(scene.example, sorted(stems), n=1)
            raise scenes.SceneError(
                f"{scene.path or scene.name}: key 'example': no equation {scene.example!r} "
                "in the scene" + (f" (did you mean {close[0]!r}?)" if close else "") +
                "; its equation files are named <quantity>-<variant>, as in tex/equations/")
    if "python" in scene.outputs:
        from ..emit.python.formatting import formatter_problem

        problem = formatter_problem()
        if problem:
            raise EnvironmentProblem(problem)
    if use_cache:
        try:
            cache.check_folder()
        except cache.CacheFolderError as err:
            raise EnvironmentProblem(str(err)) from None


def run(scene: scenes.Scene = scenes.PAPER, out: Path | None = None, quiet: bool = False,
        use_cache: bool = True, jobs: int | None = None,
        before_commit: Callable[[], None] | None = None) -> list[str]:
    """Render the scene and commit it into ``out``. ``before_commit`` is called between the
    two and may raise to stop the run with nothing written (python -m derive re-raises there
    an interrupt that library code caught on its way)."""
    def report(msg: str) -> None:
        if not quiet:
            print(msg, file=sys.stderr, flush=True)

    out = destination.check(scene, out)
    preflight(scene, use_cache)
    with destination.locked(out):
        if recover(out) == "finished":
            report(f"finished the switch an interrupted run had begun in {out}")
        staging, out_key = _render_keyed(scene, use_cache, report, jobs)
        if before_commit is not None:
            before_commit()
        destination.confine(staging, out)
        changed = staging.commit(out)
        if out_key is not None:  # only what committed: a run that fails there leaves none
            cache.store("outputs", out_key, staging)
    report(f"wrote {len(changed)} changed file(s) of {len(staging.files)} into {out}")
    for rel in changed:
        report(f"  {rel}")
    return changed
