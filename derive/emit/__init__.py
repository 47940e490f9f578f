"""Emitters: the IR (families of variants, comparisons) turned into files, one backend a folder.

Every backend (``python``, ``numba``, ``latex``, ``errata``) has an ``emitter.py`` with an
object ``EMITTER`` that has a ``name`` and ``emit(inputs, staging)``, a printer where it prints
expressions, and its ``templates/`` beside it. Emitters know quantities, arguments, domains,
variants and notation, all read from the IR; they know nothing of the physics. The pipeline
runs the list :func:`emitters_for` gives, in order, into one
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


#: output kind -> backends that produce it, in order
BACKENDS = {"python": ("python",), "compiled": ("numba",), "latex": ("latex",),
            "errata": ("errata",)}


def emitters_for(outputs: tuple[str, ...], compiled: bool) -> list[Emitter]:
    """The emitters for a scene's outputs (numba with Python, when it asks for compiled
    kernels), each backend's ``EMITTER``."""
    kinds = [k for k in ("python", "compiled", "latex", "errata")
             if k in outputs or (k == "compiled" and compiled and "python" in outputs)]
    return [importlib.import_module(f"{__name__}.{backend}.emitter").EMITTER
            for kind in kinds for backend in BACKENDS[kind]]
