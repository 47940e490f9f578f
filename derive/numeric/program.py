"""Straight-line programs: the neutral code every backend prints.

A :class:`Program` is statements ``lhs = rhs`` in order (``lhs`` a symbol, or a tuple of
symbols where a shared helper returns several values) and the results they lead to. A
:class:`SharedCall` is the call of a module-level helper inside a statement.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .memo import memoised


class SharedCall(sp.Function):
    """``helper(*inputs)``: the call of a helper shared by the kernels of a module (its first
    argument is a symbol naming it). Never evaluates; a printer writes it as a call."""

    is_real = True

    @classmethod
    def eval(cls, *args):  # SymPy hook: never evaluates early
        return None

    @property
    def helper(self) -> str:
        return self.args[0].name

    @property
    def inputs(self) -> tuple[sp.Expr, ...]:
        return self.args[1:]


@dataclass(frozen=True)
class Program:
    """Statements (lhs, rhs) in order, then the results."""

    statements: tuple[tuple[sp.Expr, sp.Expr], ...]
    results: tuple[sp.Expr, ...]


def targets(lhs: sp.Expr) -> tuple[sp.Symbol, ...]:
    """The symbols a statement defines."""
    return tuple(lhs) if isinstance(lhs, sp.Tuple) else (lhs,)


def _is_program(kept) -> bool:
    return (isinstance(kept, tuple) and len(kept) == 2
            and all(isinstance(part, tuple) for part in kept)
            and all(isinstance(s, tuple) and len(s) == 2 for s in kept[0])
            and all(isinstance(x, sp.Basic) for s in kept[0] for x in s)
            and all(isinstance(x, sp.Basic) for x in kept[1]))


@memoised("cse", encode=lambda p: (p.statements, p.results),
          decode=lambda kept: Program(*kept), valid=_is_program)
def _cse(exprs: tuple[sp.Expr, ...], prefix: str) -> Program:
    reps, reduced = sp.cse(list(exprs), symbols=sp.numbered_symbols(prefix), order="canonical")
    return Program(tuple(reps), tuple(reduced))


def cse(exprs: list[sp.Expr], prefix: str) -> Program:
    """One CSE over ``exprs`` (canonical order: the same program on every run)."""
    return _cse(tuple(exprs), prefix)


def needed(statements: list, results: list) -> list:
    """The statements the results depend on, in their order."""
    used = set().union(*(e.free_symbols for e in results))
    kept = []
    for lhs, e in reversed(statements):
        if used & set(targets(lhs)):
            kept.append((lhs, e))
            used |= e.free_symbols
    return list(reversed(kept))
