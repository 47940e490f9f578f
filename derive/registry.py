"""The registry of derived quantities: the intermediate representation between physics and emitters.

A *family* is one public quantity (``perimeter``): its arguments with domains, notation,
description, paper reference and the families it depends on. A family has one or more
*variants*: the same quantity with some arguments fixed (``n = 6``; ``phi`` left at its default
orientation) so that SymPy can simplify it. The general variant (nothing fixed) may contain
symbolic sums over edges; specialised variants are closed forms. The Python emitter turns each
variant into a kernel and each family into one public function that dispatches on the fixed
arguments; the LaTeX emitter writes one equation file per variant.

Physics modules register families through :func:`quantity`; emitters read :class:`Registry`.
Neither knows the other.
"""

from __future__ import annotations

import dataclasses
import importlib
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

import sympy as sp

from .symbols import ARGUMENTS, QUANTITY_NOTATION, Notation

#: Marker in ``Variant.fixed``: the argument is fixed at the family's default value, and the
#: dispatcher selects this variant when the caller omits it.
DEFAULT = "default"


@dataclass(frozen=True)
class Argument:
    """An argument of a public function."""

    notation: Notation
    default: sp.Expr | None = None  # a value the caller may omit (also keyword-only then)
    default_note: str = ""  # what the default means, for the docstring

    @property
    def name(self) -> str:
        return self.notation.name

    @property
    def symbol(self) -> sp.Symbol:
        return self.notation.symbol


def argument(name: str, default: sp.Expr | None = None, note: str = "") -> Argument:
    return Argument(ARGUMENTS[name], None if default is None else sp.sympify(default), note)


@dataclass(frozen=True)
class Variant:
    """One closed form of a family, with some arguments fixed.

    ``fixed`` maps argument names to an explicit value (an ``int`` for ``n``) or to
    :data:`DEFAULT`. ``expr`` is in terms of the remaining arguments. ``display`` is an optional
    compact form for LaTeX (it may contain undefined functions naming other quantities).
    """

    expr: sp.Expr
    fixed: tuple[tuple[str, object], ...] = ()
    display: sp.Expr | None = None

    @property
    def fixed_map(self) -> dict[str, object]:
        return dict(self.fixed)

    def suffix(self) -> str:
        """A stable identifier fragment: ``n6``, ``n6_phidefault``, or ``general``."""
        if not self.fixed:
            return "general"
        return "_".join(f"{k}{v}" for k, v in self.fixed)


@dataclass(frozen=True)
class Family:
    name: str
    topic: str  # the generated module it lives in ("geometry", "energy")
    args: tuple[Argument, ...]
    variants: tuple[Variant, ...]
    description: str
    paper_ref: str
    depends: tuple[str, ...] = ()
    notes: str = ""  # domain remarks, conditioning, NaN policy: goes into docstrings
    python: bool = True  # False for relations that only make sense as equations
    lhs: sp.Expr | None = None  # LaTeX left-hand side; defaults to q(args)
    source: str = ""  # the physics module that derived it (filled in by the registry)
    #: n for which the general (symbolic-n) form is not valid and no closed form is emitted
    general_excludes: tuple[int, ...] = ()

    @property
    def notation(self) -> tuple[str, str]:
        return QUANTITY_NOTATION.get(self.name, (sp.latex(sp.Symbol(self.name)), ""))

    def free_args(self, variant: Variant) -> tuple[Argument, ...]:
        fixed = variant.fixed_map
        return tuple(a for a in self.args if a.name not in fixed)


@dataclass
class Entry:
    """A registered derivation: how to build a family, and what it needs."""

    name: str
    topic: str
    depends: tuple[str, ...]
    build: Callable[[], Family]
    module: str


_ENTRIES: dict[str, Entry] = {}

#: The physics modules that register families, in the order they are imported.
TOPIC_MODULES = ("derive.geometry", "derive.energy", "derive.elasticity", "derive.curvature",
                 "derive.printed")


def quantity(name: str, topic: str, depends: Iterable[str] = ()):
    """Decorator for a physics function that builds (derives) a :class:`Family`."""

    def wrap(build: Callable[[], Family]) -> Callable[[], Family]:
        if name in _ENTRIES:
            raise ValueError(f"quantity {name!r} registered twice")
        _ENTRIES[name] = Entry(name, topic, tuple(depends), build, build.__module__)
        return build

    return wrap


def entries() -> dict[str, Entry]:
    for module in TOPIC_MODULES:
        importlib.import_module(module)
    return dict(_ENTRIES)


def closure(names: Iterable[str]) -> list[str]:
    """The named quantities and everything they depend on, dependencies first.

    Raises ``KeyError`` naming unknown quantities and ``ValueError`` on a cycle.
    """
    known = entries()
    order: list[str] = []
    state: dict[str, str] = {}

    def visit(name: str, path: tuple[str, ...]) -> None:
        if name not in known:
            where = f" (needed by {path[-1]!r})" if path else ""
            raise KeyError(f"unknown quantity {name!r}{where}; known: {', '.join(sorted(known))}")
        if state.get(name) == "done":
            return
        if state.get(name) == "visiting":
            raise ValueError("dependency cycle: " + " -> ".join(path + (name,)))
        state[name] = "visiting"
        for dep in known[name].depends:
            visit(dep, path + (name,))
        state[name] = "done"
        order.append(name)

    for name in names:
        visit(name, ())
    return order


@dataclass
class Registry:
    """Derived families, in dependency order, with the time each derivation took."""

    families: dict[str, Family] = field(default_factory=dict)
    seconds: dict[str, float] = field(default_factory=dict)

    @classmethod
    def derive(cls, names: Iterable[str] | None = None,
               report: Callable[[str], None] | None = None,
               keys: dict[str, str] | None = None) -> Registry:
        """Build the named families and their dependencies, in dependency order.

        With ``keys`` (family name -> content key, see :mod:`derive.cache`) a family whose
        key is cached is loaded instead of derived, and a derived one is stored.
        """
        from . import cache

        known = entries()
        order = closure(sorted(known) if names is None else names)
        reg = cls()
        for name in order:
            start = time.perf_counter()
            family = cache.load("family", keys[name]) if keys else None
            how = "cached "
            if family is None:
                family = known[name].build()
                if family.name != name:
                    raise ValueError(f"builder for {name!r} returned family {family.name!r}")
                family = dataclasses.replace(family, source=known[name].module)
                if keys:
                    cache.store("family", keys[name], family)
                how = "derived"
            reg.seconds[name] = time.perf_counter() - start
            reg.families[name] = family
            if report:
                nv = len(family.variants)
                report(f"{how} {name:<28} {nv:2d} variant(s) {reg.seconds[name]:7.2f} s")
        return reg

    @staticmethod
    def keys_for(names: Iterable[str] | None, fingerprint: dict) -> dict[str, str]:
        """Content keys of the named families and their dependencies."""
        from . import cache

        known = entries()
        out: dict[str, str] = {}
        for name in closure(sorted(known) if names is None else names):
            entry = known[name]
            out[name] = cache.family_key(name, entry.module, fingerprint,
                                         [out[d] for d in entry.depends])
        return out

    def by_topic(self) -> dict[str, list[Family]]:
        out: dict[str, list[Family]] = {}
        for fam in self.families.values():
            out.setdefault(fam.topic, []).append(fam)
        return dict(sorted(out.items()))
