"""Roots shared once per module: one module per kind of root, each a :class:`RootKind`.

A kernel's roots (the numerical forms of :mod:`derive.core.forms` that need a solver) are
lifted out of it into module-level helpers, one per distinct root of the module, that every
kernel calls: a kernel solves each of its roots once, a module writes each solver's inputs
once. The kernel keeps a :class:`~derive.numeric.program.SharedCall` statement where the
root was. A kind says what it replaces before the common subexpressions are taken
(:meth:`RootKind.lift`) and, after them, which helper a node needs and with which inputs
(:meth:`RootKind.share`). Adding a kind: a module here that defines one and registers it in
:data:`KINDS`, and in each backend that evaluates it the printer of its helper.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import sympy as sp

from ...core.symbols import ARGUMENTS
from ..program import Program


@dataclass(frozen=True)
class SharedRoot:
    """A module-level helper that solves one root: what a backend prints.

    ``kind`` names the solver (the kind's ``name``); ``params`` are the helper's arguments;
    ``programs`` the straight-line code it evaluates before the solve, by role (the cubic's
    ``coefficients``, the convex root's ``f`` and ``df`` in ``var``); ``outputs`` what it
    returns, in order."""

    kind: str
    name: str
    params: tuple[str, ...]
    programs: tuple[tuple[str, Program], ...]
    outputs: tuple[str, ...]
    var: sp.Symbol | None = None

    def program(self, role: str) -> Program:
        return dict(self.programs)[role]


@dataclass(frozen=True)
class Share:
    """How a kernel uses one node: the helper (made or found), the call's inputs, and the
    position of the node's value among the helper's outputs."""

    helper: SharedRoot
    inputs: tuple[sp.Expr, ...]
    output: int


class RootKind(Protocol):
    #: the IR form it solves (a SymPy function class)
    node: type
    #: the solver's name, and the stem of its helpers' names
    name: str

    def lift(self, node: sp.Expr, k: int, lifted: dict) -> sp.Expr:
        """Before the kernel's CSE: the node as the kernel's CSE should see it (``k`` counts
        the kernel's nodes of this kind; ``lifted`` keeps what :meth:`share` needs)."""

    def share(self, node: sp.Expr, expanded, roots: SharedRoots, hint: str,
              lifted: dict) -> Share:
        """After the CSE: the helper the node needs (``roots.add``), and the call's inputs.
        ``expanded(e)`` writes out the kernel's intermediates in ``e``."""


@dataclass
class SharedRoots:
    """The shared roots of one module, by kind and key; names unique in the module."""

    by_key: dict[tuple[str, str], SharedRoot] = field(default_factory=dict)

    def add(self, kind: str, key: str, stem: str, make) -> SharedRoot:
        """The helper of ``key``, made by ``make(name)`` (``name`` unique in the module, from
        ``stem``) the first time it is asked for."""
        found = self.by_key.get((kind, key))
        if found is None:
            found = self.by_key[kind, key] = make(self.name(stem))
        return found

    def name(self, stem: str) -> str:
        """``stem``, or ``stem_2``, ``stem_3``... where a helper has it."""
        taken = {r.name for r in self.by_key.values()}
        name, k = stem, 1
        while name in taken:
            k += 1
            name = f"{stem}_{k}"
        return name

    def all(self) -> list[SharedRoot]:
        return list(self.by_key.values())


def ordered_arguments(exprs, exclude: frozenset = frozenset()) -> tuple[str, ...]:
    """The symbols ``exprs`` are made of (but those in ``exclude``), in the declared
    arguments' order (others last, by name)."""
    order = {a: i for i, a in enumerate(ARGUMENTS)}
    names = {s.name for e in exprs for s in sp.sympify(e).free_symbols} - exclude
    return tuple(sorted(names, key=lambda a: (order.get(a, len(order)), a)))


#: the kinds every kernel shares, in the order their nodes are looked for
KINDS: list[RootKind] = []


def register(kind: RootKind) -> RootKind:
    """Add a kind to :data:`KINDS` (once)."""
    if all(k.name != kind.name for k in KINDS):
        KINDS.append(kind)
    return kind


from . import convex, cubic  # noqa: E402,F401 - each module registers its kind
