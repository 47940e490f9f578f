"""The registry: one declaration per quantity, and the families built from them.

A quantity is declared once, by decorating a pure builder::

    @quantity("perimeter", topic="geometry", notation=("p", "vmperimeter"),
              args=(argument("eps"), argument("theta"), argument("ell", 1, positional=True),
                    argument("n", 6), argument("phi", MAIN_TEXT_PHI, "main-text orientation")),
              variants=(Sides(EXPLICIT_SIDES, general=True), Orientation()),
              description="...", paper_ref="...", depends=("polygon_area",))
    def perimeter(n, phi, need):
        return perimeter_expr(n, phi, need("polygon_area").expr)

The declaration states the name, topic, arguments with their domains, description, paper
reference, dependencies and the *variant axes*: which explicit ``n`` have closed forms and
whether a symbolic-n form exists (:class:`Sides`), whether the orientation is specialised
(:class:`Orientation`), which series orders (:class:`Orders`), fixed enumerations
(:class:`Values`). The builder receives one value per axis (``n=6`` or ``n=None`` for the
general form; ``phi=None`` for phi left free, or the default orientation) and returns a SymPy
expression, or a :class:`Form` with a compact display beside it. A builder that needs another
quantity asks for it with the ``need`` argument (``need("perimeter", n=n, phi=phi)``), which
the registry supplies; it never calls another builder. ``depends`` is exactly what the
builder reads so: a read of anything else is refused (:class:`DependencyError`), each variant
records what it read, and :func:`unread_dependencies` names a declared dependency that no
variant reads. ``notation`` is how equations write the quantity, and the macro that
tex/macros.tex defines for it (:func:`notation_macros`; checked by :func:`check_notation`).

The registry intersects the axes with a :class:`Selection` (what a scene asks for), builds
only those variants, memoises each one, and assembles the :class:`~derive.core.ir.Family`
records the emitters read. Physics modules never see the selection.
"""

from __future__ import annotations

import importlib
import inspect
import re
import time
from collections.abc import Callable, Collection, Iterable, Iterator
from dataclasses import dataclass, field, replace

import sympy as sp

from . import ir
from .ir import DEFAULT, Argument, Excluded, Family, QuantityNotation, SeriesRange, Topic, Variant
from .symbols import ARGUMENTS

# --- what a scene may select -----------------------------------------------------------------

ORIENTATIONS = ("default", "free")


@dataclass(frozen=True)
class Selection:
    """The variant choices of a scene; ``None`` keeps each quantity's declared values."""

    sides: tuple[int, ...] | None = None
    symbolic: bool = True
    orientations: tuple[str, ...] = ORIENTATIONS
    series_orders: tuple[int, ...] | None = None


# --- variant axes ---------------------------------------------------------------------------


@dataclass(frozen=True)
class Choice:
    """One value of an axis: what the builder receives and what ``Variant.fixed`` records."""

    value: object  # passed to the builder
    fixed: object | None  # recorded in Variant.fixed (None: the argument stays free)


class Axis:
    key: str

    def choices(self, selection: Selection, chosen: dict[str, object],
                args: dict[str, Argument]) -> list[Choice]:
        raise NotImplementedError


@dataclass(frozen=True)
class Sides(Axis):
    """The number of sides: closed forms for explicit n (a scene may choose others), and a
    symbolic-n form where ``general`` (valid for every n the family does not exclude)."""

    defaults: tuple[int, ...]
    general: bool = False
    key: str = "n"

    def choices(self, selection, chosen, args):
        out = [Choice(None, None)] if self.general and selection.symbolic else []
        sides = self.defaults if selection.sides is None else selection.sides
        return out + [Choice(k, k) for k in sides]


@dataclass(frozen=True)
class Orientation(Axis):
    """For explicit n: phi left as an argument ("free") and phi at its default ("default")."""

    key: str = "phi"

    def choices(self, selection, chosen, args):
        if chosen.get("n") is None:
            return [Choice(None, None)]
        out = []
        if "free" in selection.orientations:
            out.append(Choice(None, None))
        if "default" in selection.orientations:
            out.append(Choice(args[self.key].default, DEFAULT))
        return out


@dataclass(frozen=True)
class Orders(Axis):
    """Series orders (a scene may choose others); ``exact``: also the closed form, selected when
    the order is omitted (the builder receives ``order=None``)."""

    defaults: tuple[int, ...]
    exact: bool = False
    key: str = "order"
    #: where the truncated series hold (checked by the generated functions)
    valid: SeriesRange | None = None

    def choices(self, selection, chosen, args):
        out = [Choice(None, DEFAULT)] if self.exact else []
        orders = self.defaults if selection.series_orders is None else selection.series_orders
        return out + [Choice(k, k) for k in orders]


@dataclass(frozen=True)
class Values(Axis):
    """A fixed enumeration of an integer argument, the same in every scene."""

    key: str
    values: tuple[int, ...]

    def choices(self, selection, chosen, args):
        return [Choice(k, k) for k in self.values]


# --- declarations -----------------------------------------------------------------------------


@dataclass(frozen=True)
class Form:
    """What a builder may return: the expression and a compact display of it."""

    expr: sp.Expr
    display: sp.Expr | None = None


Text = str | Callable[[], str]


@dataclass(frozen=True)
class Declaration:
    name: str
    topic: str
    args: tuple[Argument, ...]
    axes: tuple[Axis, ...]
    description: str
    paper_ref: str
    build: Callable
    module: str
    depends: tuple[str, ...] = ()
    notes: Text = ""
    python: bool = True
    lhs: sp.Expr | None = None
    #: n for which a general form is invalid (a tuple, or a function returning one)
    general_invalid: tuple[int, ...] | Callable[[], tuple[int, ...]] = ()
    #: what the family does at such an n, for the generated function's message
    general_invalid_why: str = "has no valid general form for this n"
    bundle: bool = False
    compiled: bool = False
    requires: tuple = ()  # ir.Requires: preconditions on several arguments together
    directions: tuple = ()  # argument names of the vectors of which only the direction counts
    #: how equations and displays write the quantity (None: a bundle, or an equation with its
    #: own left-hand side)
    notation: QuantityNotation | None = None
    #: arguments of the symbol table the quantity does not depend on although a caller might
    #: expect it to (the jump of K and s0): named in its docstring's first line and in the
    #: error of a call that passes them
    independent_of: tuple[str, ...] = ()
    #: what the number is measured in (a key of ir.UNITS; None: no units)
    units: str | None = None
    #: the definition in words and plain formulas (the docstring's notes begin with it)
    defined_as: str = ""

    @property
    def wants_need(self) -> bool:
        return "need" in inspect.signature(self.build).parameters

    def specs(self, selection: Selection) -> list[tuple[dict, tuple]]:
        """(builder arguments, Variant.fixed) of every variant the selection asks for."""
        args = {a.name: a for a in self.args}
        out: list[tuple[dict, tuple]] = []

        def walk(k: int, chosen: dict, fixed: tuple) -> None:
            if k == len(self.axes):
                out.append((dict(chosen), fixed))
                return
            axis = self.axes[k]
            for choice in axis.choices(selection, chosen, args):
                more = fixed if choice.fixed is None else fixed + ((axis.key, choice.fixed),)
                walk(k + 1, {**chosen, axis.key: choice.value}, more)

        walk(0, {}, ())
        return out


_DECLARATIONS: dict[str, Declaration] = {}
_TOPICS: dict[str, Topic] = {}


def topic(name: str, title: str, rank: int) -> Topic:
    """Declare a topic (a generated module and a section of the demo manuscript)."""
    found = _TOPICS.setdefault(name, Topic(name, title, rank))
    if found != Topic(name, title, rank):
        raise ValueError(f"topic {name!r} declared twice, differently")
    return found


def quantity(name: str, *, topic: str, args: Iterable[Argument], description: str,
             paper_ref: str, variants: Iterable[Axis] = (), depends: Iterable[str] = (),
             notes: Text = "", python: bool = True, lhs: sp.Expr | None = None,
             general_invalid: tuple[int, ...] | Callable[[], tuple[int, ...]] = (),
             general_invalid_why: str = "has no valid general form for this n",
             bundle: bool = False, compiled: bool = False, requires: Iterable = (),
             directions: Iterable[Iterable[str]] = (), notation: tuple[str, str] | None = None,
             independent_of: Iterable[str] = (), units: str | None = None,
             defined_as: str = ""):
    """Declare a quantity: decorate its pure builder (see the module docstring).

    ``notation`` is (LaTeX, macro): how equations and displays write the quantity, and the
    macro (without its backslash; "" for none) that tex/macros.tex defines for it.
    ``independent_of`` names arguments of the symbol table that are not the quantity's
    although a caller might pass them (s0 to the jump of K). ``description`` says in words
    what the number is (no formula: the displayed equation and ``defined_as`` give those);
    with ``units`` (a key of :data:`~derive.core.ir.UNITS`) it makes the docstring's first
    line, which must fit :data:`~derive.core.ir.SUMMARY_WIDTH`."""

    def wrap(build: Callable) -> Callable:
        if name in _DECLARATIONS:
            raise ValueError(f"quantity {name!r} declared twice")
        axes = tuple(variants)
        params = [p for p in inspect.signature(build).parameters if p != "need"]
        if params != [a.key for a in axes]:
            raise TypeError(f"builder of {name!r} takes {params}; its axes are "
                            f"{[a.key for a in axes]}")
        names = [a.name for a in args]
        missing = [a.key for a in axes if a.key not in names]
        if missing:
            raise TypeError(f"{name!r}: axis {missing[0]!r} is not one of its arguments")
        unknown = [a for a in independent_of if a not in ARGUMENTS or a in names]
        if unknown:
            raise TypeError(f"{name!r}: independent_of names {unknown[0]!r}, which is "
                            + ("one of its arguments" if unknown[0] in names else
                               "not an argument of the symbol table"))
        check_summary(name, description, units, tuple(independent_of))
        takes_need = "need" in inspect.signature(build).parameters
        deps = tuple(depends)
        if deps and not takes_need:
            raise TypeError(f"{name!r} declares depends={deps} but its builder takes no need "
                            "argument: it can read them only through need")
        if takes_need and not deps:
            raise TypeError(f"{name!r}: its builder takes need but declares no depends")
        _DECLARATIONS[name] = Declaration(
            name=name, topic=topic, args=tuple(args), axes=axes, description=description,
            paper_ref=paper_ref, build=build, module=build.__module__,
            depends=deps, notes=notes, python=python, lhs=lhs,
            general_invalid=general_invalid, general_invalid_why=general_invalid_why,
            bundle=bundle, compiled=compiled,
            requires=tuple(requires), directions=tuple(tuple(g) for g in directions),
            notation=None if notation is None else QuantityNotation(*notation),
            independent_of=tuple(independent_of), units=units, defined_as=defined_as)
        return build

    return wrap


#: what a formula in plain text looks like (powers, equations, derivatives, roots, indices):
#: it belongs in the displayed equation or in ``defined_as``, not in the description
_FORMULA = re.compile(r"\^|=|\bd\w*/d|sqrt\(|\w_\w|\(\d|\d\)")


def check_summary(name: str, description: str, units: str | None,
                  independent_of: tuple[str, ...] = ()) -> None:
    """DeclarationError unless ``description`` is words (no plain-text formula, one
    sentence without its full stop) and the docstring's first line it makes fits."""
    if units is not None and units not in ir.UNITS:
        raise DeclarationError(f"quantity {name!r}: units {units!r} is not one of "
                               f"{sorted(ir.UNITS)}")
    found = _FORMULA.search(description)
    if found or not description or description.endswith("."):
        raise DeclarationError(
            f"quantity {name!r}: description {description!r} must say in words what the "
            "number is, without its full stop"
            + (f" (it has the formula {found.group()!r}: move it to defined_as)"
               if found else ""))
    line = ir.summary_line(description, units, independent_of)
    if len(line) > ir.SUMMARY_WIDTH:
        raise DeclarationError(f"quantity {name!r}: the docstring's first line {line!r} is "
                               f"{len(line)} characters, more than {ir.SUMMARY_WIDTH}")


#: The package whose ``MODULES`` lists the physics modules that declare quantities.
PHYSICS = "derive.physics"


class DeclarationError(ValueError):
    """A declaration that contradicts another, or what its builder does: names the quantity."""


#: the declarations whose notation has been checked (all of them, once imported)
_CHECKED: set[str] = set()


def declarations() -> dict[str, Declaration]:
    """Every declared quantity (importing the physics modules declares them)."""
    package = importlib.import_module(PHYSICS)
    for module in package.MODULES:
        importlib.import_module(f"{PHYSICS}.{module}")
    if set(_DECLARATIONS) != _CHECKED:
        check_notation(_DECLARATIONS)
        _CHECKED.update(_DECLARATIONS)
    return dict(_DECLARATIONS)


#: a TeX macro name as tex/macros.tex defines them (letters only)
_MACRO = re.compile(r"vm[a-z]+")


def check_notation(known: dict[str, Declaration]) -> None:
    """DeclarationError unless every quantity with an equation of its own states its notation,
    every macro is a TeX name, and a macro means one thing: a quantity's macro is no other
    quantity's, except with the same LaTeX, and an argument's only with the argument's LaTeX
    (the ground-state size is the argument ell)."""
    meaning = {x.macro: (x.latex, f"argument {x.name!r}") for x in ARGUMENTS.values()}
    for name, decl in known.items():
        if decl.notation is None:
            if not (decl.bundle or decl.lhs is not None):
                raise DeclarationError(
                    f"quantity {name!r} states no notation: declare notation=(LaTeX, macro)")
            continue
        tex, macro = decl.notation
        if not macro:
            continue
        if not _MACRO.fullmatch(macro):
            raise DeclarationError(f"quantity {name!r}: macro {macro!r} is not a TeX name "
                                   "of the form vm<letters>")
        found = meaning.setdefault(macro, (tex, f"quantity {name!r}"))
        if found[0] != tex:
            raise DeclarationError(f"quantity {name!r} writes \\{macro} as {tex!r}, but "
                                   f"{found[1]} writes it as {found[0]!r}")


def quantity_notation() -> dict[str, QuantityNotation]:
    """Each quantity's notation by name, for the printers (displays name other quantities)."""
    return {name: d.notation for name, d in declarations().items() if d.notation is not None}


def notation_macros() -> list[tuple[str, str, str]]:
    """(macro, definition, description) of every macro tex/macros.tex defines: the arguments'
    notation, then the quantities' in the order of their declarations (a macro that two
    declarations share is defined once). Each belongs to an argument or a quantity."""
    out = [(x.macro, x.latex, x.description) for x in ARGUMENTS.values()]
    seen = {macro for macro, _, _ in out}
    for name, note in quantity_notation().items():
        if note.macro and note.macro not in seen:
            out.append((note.macro, note.latex, name.replace("_", " ")))
            seen.add(note.macro)
    return out


def topics() -> dict[str, Topic]:
    declarations()
    return dict(_TOPICS)


def closure(names: Iterable[str]) -> list[str]:
    """The named quantities and everything they depend on, dependencies first.

    Raises ``KeyError`` naming unknown quantities and ``ValueError`` on a cycle.
    """
    known = declarations()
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
    # a bundle comes with any of its members: a member's kernel is cut from the bundle's
    # program (one CSE over all outputs), so that it gives the bundle's bits in every scene
    while True:
        bundles = [b for b, d in sorted(known.items()) if d.bundle and b not in state
                   and any(m in state for m in d.depends)]
        if not bundles:
            return order
        for name in bundles:
            visit(name, ())


def _text(value: Text) -> str:
    return value() if callable(value) else value


def _frozen(kwargs: dict) -> tuple:
    return tuple(sorted(kwargs.items()))


class VariantStore:
    """Where built variants are kept between runs (see :mod:`derive.pipeline.cache`): the one
    owner of a variant's key, asked once per variant."""

    def fetch(self, decl: Declaration, kwargs: dict, build: Callable[[], Variant]) -> Variant:
        """The stored variant, or ``build()``'s, stored (this base class keeps nothing)."""
        return build()  # pragma: no cover


class DependencyError(DeclarationError):
    """A builder that reads a quantity it does not declare in ``depends``, or that declares one
    it never reads: names the quantity, the dependency and the variant."""


class Builder:
    """Builds variants on demand, each once; supplies ``need`` to the builders and refuses a
    read of a quantity the builder does not declare in ``depends``. Each variant records
    what it read (``Variant.reads``): :func:`unread_dependencies` finds the declared
    dependencies that no variant reads."""

    def __init__(self, store: VariantStore | None = None):
        self.known = declarations()
        self.store = store
        self.memo: dict[tuple[str, tuple], Variant] = {}
        self.built = 0  # variants built here (not loaded from the store)

    def variant(self, name: str, kwargs: dict, fixed: tuple = ()) -> Variant:
        key = (name, _frozen(kwargs))
        found = self.memo.get(key)
        if found is None:
            decl = self.known[name]
            if self.store is None:
                found = self._build(decl, kwargs)
            else:
                found = self.store.fetch(decl, kwargs, lambda: self._build(decl, kwargs))
            self.memo[key] = found
        return found if found.fixed == fixed else replace(found, fixed=fixed)

    def _build(self, decl: Declaration, kwargs: dict) -> Variant:
        call = dict(kwargs)
        read: set[str] = set()
        where = ", ".join(f"{k}={v}" for k, v in kwargs.items()) or "its only variant"
        if decl.wants_need:
            def need(dep: str, **dep_kwargs) -> Variant:
                if dep not in decl.depends:
                    raise DependencyError(
                        f"quantity {decl.name!r} ({where}) reads {dep!r} through need but "
                        f"does not declare it: add it to depends={decl.depends}")
                read.add(dep)
                return self.variant(dep, dep_kwargs)

            call["need"] = need
        out = decl.build(**call)
        self.built += 1
        form = out if isinstance(out, Form) else Form(sp.sympify(out))
        return Variant(form.expr, (), form.display,
                       tuple(dep for dep in decl.depends if dep in read))


@dataclass
class Registry:
    """Families built for one selection, in dependency order, with the time each took."""

    families: dict[str, Family] = field(default_factory=dict)
    seconds: dict[str, float] = field(default_factory=dict)
    topics: dict[str, Topic] = field(default_factory=dict)

    @classmethod
    def derive(cls, names: Iterable[str] | None = None, selection: Selection | None = None,
               report: Callable[[str], None] | None = None,
               store: VariantStore | None = None,
               builder: Builder | None = None,
               reported: Collection[str] = ()) -> Registry:
        """Build the named quantities and their dependencies for ``selection`` (default:
        every declared variant), reusing variants that ``store`` holds (or that ``builder``,
        given instead, has built or loaded already). ``reported``: families whose derivation
        was already reported (by the run's workers), given no line of their own when they are
        only loaded here."""
        selection = selection or Selection()
        if builder is not None and store is not None:
            raise TypeError("store and builder are exclusive: a builder has its store")
        builder = builder or Builder(store)
        known = builder.known
        reg = cls(topics=topics())
        for name in closure(sorted(known) if names is None else names):
            start = time.perf_counter()
            built = builder.built
            family = assemble(known[name], selection, builder)
            reg.seconds[name] = time.perf_counter() - start
            reg.families[name] = family
            loaded = builder.built == built
            if report and not (loaded and name in reported):
                how = "cached " if loaded else "derived"
                report(f"{how} {name:<28} {len(family.variants):2d} variant(s) "
                       f"{reg.seconds[name]:7.2f} s")
        return reg

    def by_topic(self) -> dict[str, list[Family]]:
        out: dict[str, list[Family]] = {}
        for fam in self.families.values():
            out.setdefault(fam.topic, []).append(fam)
        rank = {t.name: (t.rank, t.name) for t in self.topics.values()}
        return dict(sorted(out.items(), key=lambda kv: rank.get(kv[0], (10**6, kv[0]))))


def assemble(decl: Declaration, selection: Selection, builder: Builder) -> Family:
    """The family of ``decl`` for ``selection``: its variants, and defaults that exist."""
    specs = decl.specs(selection)
    variants = tuple(builder.variant(decl.name, kwargs, fixed) for kwargs, fixed in specs)
    if not variants:
        raise ValueError(f"{decl.name}: the selection leaves no variant ({selection})")
    emitted: dict[str, set] = {}
    general: set[str] = set()
    for _, fixed in specs:
        fixed_keys = dict(fixed)
        for axis in decl.axes:
            if axis.key in fixed_keys:
                emitted.setdefault(axis.key, set()).add(fixed_keys[axis.key])
            elif isinstance(axis, Sides):  # n left free: the symbolic-n form
                general.add(axis.key)
    args = tuple(_default_that_exists(a, emitted, general) for a in decl.args)
    sides = {v for v in emitted.get("n", ()) if v != DEFAULT}
    invalid = _text_tuple(decl.general_invalid)
    return Family(
        name=decl.name, topic=decl.topic, args=args, variants=variants,
        description=decl.description, paper_ref=decl.paper_ref, depends=decl.depends,
        notes=_text(decl.notes), python=decl.python, lhs=decl.lhs, source=decl.module,
        general_excludes=Excluded("n", tuple(sorted(set(invalid) - sides)),
                                  decl.general_invalid_why)
        if "n" in general and set(invalid) - sides else None,
        bundle=decl.bundle, compiled=decl.compiled,
        series_valid=next((a.valid for a in decl.axes if isinstance(a, Orders)), None),
        requires=decl.requires, directions=decl.directions,
        declared_notation=decl.notation, independent_of=decl.independent_of,
        units=decl.units, defined_as=decl.defined_as)


def _text_tuple(value) -> tuple[int, ...]:
    return tuple(value()) if callable(value) else tuple(value)


def _default_that_exists(arg: Argument, emitted: dict[str, set], general: set[str]) -> Argument:
    """An axis argument's default, moved to the first emitted value when the selection emits
    neither it nor a general form (a hexagon-free scene defaults to its first n)."""
    values = emitted.get(arg.name)
    if arg.default is None or not values or arg.name in general or DEFAULT in values:
        return arg
    numbers = sorted(v for v in values if v != DEFAULT)
    if not numbers or arg.default in numbers:
        return arg
    return replace(arg, default=sp.Integer(numbers[0]))


def unread_dependencies(builder: Builder | None = None,
                        names: Iterable[str] | None = None) -> dict[str, tuple[str, ...]]:
    """The declared dependencies that no declared variant of the quantity reads, by quantity
    (every variant is built, or loaded from ``builder``'s store). A dependency may be read by
    some variants only (an odd Landau order vanishes for most n): the union over every
    variant is what must cover ``depends``, so this is decided over the declared variants,
    not a scene's selection."""
    builder = builder or Builder()
    out: dict[str, tuple[str, ...]] = {}
    for decl, kwargs, _ in variant_specs(names, Selection()):
        if decl.name not in out:
            out[decl.name] = decl.depends
        reads = builder.variant(decl.name, kwargs).reads
        out[decl.name] = tuple(d for d in out[decl.name] if d not in reads)
    return {name: unread for name, unread in out.items() if unread}


def check_dependencies(builder: Builder | None = None,
                       names: Iterable[str] | None = None) -> None:
    """DependencyError naming the first quantity that declares a dependency none of its
    variants reads."""
    for name, unread in unread_dependencies(builder, names).items():
        raise DependencyError(
            f"quantity {name!r} declares {unread[0]!r} in depends but no variant of its "
            "builder reads it: read it with need, or remove it from depends")


def variant_specs(names: Iterable[str] | None, selection: Selection
                  ) -> Iterator[tuple[Declaration, dict, tuple]]:
    """Every (declaration, builder arguments, fixed) the selection asks for."""
    known = declarations()
    for name in closure(sorted(known) if names is None else names):
        for kwargs, fixed in known[name].specs(selection):
            yield known[name], kwargs, fixed
