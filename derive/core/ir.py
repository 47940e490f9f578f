"""The intermediate representation between physics and emitters: immutable typed records.

A :class:`Family` is one public quantity (``perimeter``) as the emitters see it: its arguments
with domains, notation, description, paper reference and dependencies, and one or more
:class:`Variant` s. A variant is the same quantity with some arguments fixed (``n = 6``;
``phi`` left at its default orientation) so that SymPy can simplify it. The general variant
(nothing fixed) may contain symbolic sums over edges; specialised variants are closed forms.

Families are assembled by the registry (:mod:`derive.core.registry`) from one declaration
each; physics modules never build them, and emitters never see a declaration.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import sympy as sp

from .symbols import ARGUMENTS, Notation

#: Marker in ``Variant.fixed``: the argument is fixed at the family's default value, and the
#: dispatcher selects this variant when the caller omits it.
DEFAULT = "default"

#: What a quantity's number is measured in (the Conventions page, docs/conventions.md: lengths
#: in units of sqrt(A0), energies of kappa_A A0^2): the phrase its docstring's first line ends
#: with. A quantity without units (a ratio, a strain, a shape index) declares none.
UNITS = {
    "energy": "in kappa_A A0^2",
    "stress": "in kappa_A A0 per current area",
    "stress per reference area": "in kappa_A A0 per reference area",
    "length": "in sqrt(A0)",
    "area": "in A0",
    "angle": "in radians",
}

#: the longest a docstring's first line may be (a line of help() in an 80-column terminal)
SUMMARY_WIDTH = 79


class QuantityNotation(NamedTuple):
    """How a quantity is written: its LaTeX, and the macro (without the backslash; "" for
    none) that tex/macros.tex defines for it. Stated in the quantity's declaration."""

    latex: str
    macro: str


@dataclass(frozen=True)
class Argument:
    """An argument of a public function."""

    notation: Notation
    default: sp.Expr | None = None  # a value the caller may omit (also keyword-only then)
    default_note: str = ""  # what the default means, for the docstring
    #: an optional argument that stays positional (``perimeter(eps, theta, ell)``); other
    #: optional arguments are keyword-only
    positional: bool = False

    @property
    def name(self) -> str:
        return self.notation.name

    @property
    def symbol(self) -> sp.Symbol:
        return self.notation.symbol


def argument(name: str, default: sp.Expr | None = None, note: str = "",
             positional: bool = False) -> Argument:
    """The argument ``name`` of the symbol table, optionally with a default value."""
    if name not in ARGUMENTS:
        raise KeyError(f"unknown argument {name!r}; known: {', '.join(sorted(ARGUMENTS))}")
    return Argument(ARGUMENTS[name], None if default is None else sp.sympify(default), note,
                    positional)


@dataclass(frozen=True)
class Variant:
    """One closed form of a family, with some arguments fixed.

    ``fixed`` maps argument names to an explicit value (an ``int`` for ``n``) or to
    :data:`DEFAULT`. ``expr`` is in terms of the remaining arguments. ``display`` is an optional
    compact form for LaTeX and docstrings (it may contain undefined functions naming other
    quantities). ``reads`` names the quantities its builder read through ``need`` (a subset of
    the declared dependencies; the registry checks that every dependency is read by some
    variant).
    """

    expr: sp.Expr
    fixed: tuple[tuple[str, object], ...] = ()
    display: sp.Expr | None = None
    reads: tuple[str, ...] = ()

    @property
    def fixed_map(self) -> dict[str, object]:
        return dict(self.fixed)

    def suffix(self) -> str:
        """A stable identifier fragment: ``n6``, ``n6_phidefault``, or ``general``."""
        if not self.fixed:
            return "general"
        return "_".join(f"{k}{v}" for k, v in self.fixed)

    @property
    def shown(self) -> sp.Expr:
        """What a reader is shown: the compact display if there is one, else the expression."""
        return self.display if self.display is not None else self.expr


@dataclass(frozen=True)
class Topic:
    """A group of families: one generated module, one section of the demo manuscript."""

    name: str
    title: str
    rank: int  # order of the sections


@dataclass(frozen=True)
class SeriesRange:
    """The range in which a family's truncated series are valid: |parameter| <= bound, with
    ``parameter`` an expression in the family's arguments (``n`` may appear), ``text`` how
    messages and docstrings name it, and ``why`` the evidence for the bound."""

    parameter: sp.Expr
    bound: sp.Expr
    text: str
    why: str = ""


@dataclass(frozen=True)
class Requires:
    """A precondition on several arguments at once: ``value > bound``, with ``value`` an
    expression in the family's real arguments, ``text`` how messages name it and ``why`` what
    fails without it. The generated function checks it over the whole array, after the
    arguments' own domains, and raises a ValueError naming the value and its index."""

    value: sp.Expr
    bound: sp.Expr
    text: str
    why: str


@dataclass(frozen=True)
class Excluded:
    """Values of an integer argument the general form does not hold for: the generated
    function refuses them where their closed forms were not emitted, saying ``why``."""

    argument: str
    values: tuple[int, ...]
    why: str  # what the family does at such a value ("depends on ... for this n")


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
    source: str = ""  # the physics module that derived it
    #: n for which the general (symbolic-n) form is not valid and no closed form is emitted
    general_excludes: Excluded | None = None
    #: several outputs in one call (a tuple); its members have equation files of their own
    bundle: bool = False
    compiled: bool = False  # a compiled (numba) kernel is wanted where the scene asks
    #: where the truncated series (variants with an explicit order) hold: |parameter| <= bound
    series_valid: SeriesRange | None = None
    #: preconditions on several arguments together (a vertex not at the origin)
    requires: tuple[Requires, ...] = ()
    #: groups of arguments that are the components of a vector of which only the direction
    #: counts (a vertex on the sphere): the functions scale each vector before evaluating
    directions: tuple[tuple[str, ...], ...] = ()
    #: as the declaration states it (None: a bundle, or a relation with its own lhs)
    declared_notation: QuantityNotation | None = None
    #: arguments a caller might pass that the quantity does not depend on: its docstring's
    #: first line says so, and so does the error of a call that passes one
    independent_of: tuple[str, ...] = ()
    #: a key of UNITS, or None for a number without units
    units: str | None = None
    #: the definition, in words and plain formulas: the first paragraph of the notes
    defined_as: str = ""

    @property
    def summary(self) -> str:
        """The docstring's first line: what the number is, its units, what it ignores."""
        return summary_line(self.description, self.units, self.independent_of)

    @property
    def notation(self) -> QuantityNotation:
        """(LaTeX, macro): the declared notation, else the name as a symbol, without macro."""
        if self.declared_notation is not None:
            return self.declared_notation
        return QuantityNotation(sp.latex(sp.Symbol(self.name)), "")

    def free_args(self, variant: Variant) -> tuple[Argument, ...]:
        fixed = variant.fixed_map
        return tuple(a for a in self.args if a.name not in fixed)

    def label(self, variant: Variant) -> str:
        """The stable equation label of a variant: ``eq:vm:<family>[:<suffix>]``."""
        if not variant.fixed:
            return f"eq:vm:{self.name}"
        return f"eq:vm:{self.name}:{variant.suffix()}"


def summary_line(description: str, units: str | None,
                 independent_of: tuple[str, ...] = ()) -> str:
    """``description``, its units' phrase and the arguments it does not depend on, as one
    sentence (see :data:`UNITS`)."""
    out = description + ("" if units is None else f", {UNITS[units]}")
    if independent_of:
        out += "; independent of " + " and ".join(independent_of)
    return out + "."
