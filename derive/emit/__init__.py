"""Emitters: the IR (families of variants, comparisons) turned into files, one backend a folder.

Every backend (``python``, ``numba``, ``latex``, ``errata``) has an ``emitter.py`` with an
object ``EMITTER`` that has a ``name`` and ``emit(inputs, staging)``, a printer where it prints
expressions, and its ``templates/`` beside it. Emitters know quantities, arguments, domains,
variants and notation, all read from the IR; they know nothing of the physics. A backend is
registered once, for the output kind a scene names (:func:`register_backend`); the pipeline
runs the list :func:`emitters_for` gives, in the kinds' order of registration, into one
:class:`~derive.emit.staging.Staging`.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

from ..core.registry import Registry
from .staging import Staging


@dataclass(frozen=True)
class Figure:
    """A figure the demo manuscript shows: its path from the tex folder, and its stem."""

    path: str
    stem: str


@dataclass(frozen=True)
class EmitInputs:
    """What the emitters read, passed explicitly from the pipeline."""

    registry: Registry
    comparisons: dict | None = None  # stable key -> Comparison, if the scene emits errata
    scene: str = "paper"
    package: str = "vmelastic"
    compiled: tuple[str, ...] = ()  # families that also get a numba kernel
    figures: tuple[Figure, ...] = ()
    example: str = ""  # the equation file the minimal manuscript shows ("" = the first)
    errata: bool = False  # whether the scene emits the errata (the demo then shows them)
    title: str = ""  # what the package and the manuscripts are about (from the physics)
    about_errata: str = ""  # what the comparisons compare, and against what (from paper/)
    errata_sources: tuple[str, ...] = ()  # the modules the comparisons come from
    #: (where, what, comparison keys, reason) per displayed equation of the source (paper/)
    coverage: tuple = ()
    #: (where, words that locate it, what it claims, comparison keys, reason) per claim of
    #: the prose (paper/)
    claims: tuple = ()
    #: (where, words that locate it, why it is not a claim) per sentence of the prose that
    #: the census finds checkable by its words but that states nothing decidable (paper/)
    not_claims: tuple = ()
    #: what the coverage tables cover, counted (paper/)
    census: str = ""
    #: the repository's [project] table (pyproject.toml): version, requirements, extras
    project: dict | None = None
    #: an expression in the paper's notation, without macros (for docstrings)
    math: Callable[[object], str] | None = None


class Emitter(Protocol):
    name: str

    def emit(self, inputs: EmitInputs, staging: Staging) -> None: ...


#: output kind -> the modules whose ``EMITTER`` produces it, kinds in registration order
BACKENDS: dict[str, tuple[str, ...]] = {}

#: the output kind that follows the python package when a scene asks for compiled kernels
COMPILED = "compiled"


def register_backend(kind: str, module: str) -> None:
    """Register ``module`` (a module path holding an ``EMITTER``) as a producer of the output
    kind ``kind``, which a scene's ``outputs`` may then name. Registering it again is a no-op;
    kinds run in the order they were first registered, a kind's modules in theirs."""
    if not kind.isidentifier():
        raise ValueError(f"output kind {kind!r} is not a name")
    if module not in BACKENDS.get(kind, ()):
        BACKENDS[kind] = (*BACKENDS.get(kind, ()), module)


for _kind, _backend in (("python", "python"), (COMPILED, "numba"), ("latex", "latex"),
                        ("errata", "errata")):
    register_backend(_kind, f"{__name__}.{_backend}.emitter")


def output_kinds() -> tuple[str, ...]:
    """The output kinds a scene may name (the compiled kernels come with ``compiled =``)."""
    return tuple(kind for kind in BACKENDS if kind != COMPILED)


def emitters_for(outputs: tuple[str, ...], compiled: bool) -> list[Emitter]:
    """The emitters for a scene's outputs (numba with Python, when it asks for compiled
    kernels), each registered module's ``EMITTER``."""
    unknown = [kind for kind in outputs if kind not in BACKENDS]
    if unknown:
        raise ValueError(f"no backend produces output {unknown[0]!r}; registered: "
                         f"{', '.join(BACKENDS)}")
    kinds = [k for k in BACKENDS
             if k in outputs or (k == COMPILED and compiled and "python" in outputs)]
    return [importlib.import_module(module).EMITTER for kind in kinds
            for module in BACKENDS[kind]]
