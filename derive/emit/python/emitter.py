"""Python emitter: one NumPy module per topic, a runtime module, and the package ``__init__``.

For every variant of a family it prints the numerical stage's kernel (:mod:`derive.numeric`:
common subexpressions named ``x0, x1, ...``, roots shared by the module's helpers) as a
private function, one statement a line, constants with 17 significant digits; for every family
one public function that checks its arguments' domains, dispatches to the most specialised
kernel for the fixed arguments (an integer, an omitted argument) and broadcasts the
result. It knows quantities, domains and variants; nothing of the physics.
"""

from __future__ import annotations

import textwrap
from dataclasses import dataclass
from pathlib import Path

import sympy as sp

from ...core.ir import DEFAULT, Argument, Family, Variant
from ...core.symbols import ARGUMENTS, Domain
from ...numeric import Kernel, SharedRoots, build_kernel
from ...numeric.homogeneity import direction_degrees
from ...numeric.kernel import kernel_name
from ...numeric.rewrites import numerical_form
from .. import EmitInputs
from ..staging import Staging, environment, header_lines
from .formatting import format_python
from .printer import KernelPrinter, float_literal
from .source import Code, print_program, print_root

TEMPLATES = Path(__file__).parent / "templates"
PACKAGE = "vmelastic"
#: the runtime module the emitter copies into the package (real, linted, tested source)
RUNTIME = Path(__file__).parent / "runtime.py"


@dataclass(frozen=True)
class TermCode:
    """A printed term function of an edge sum, and the statement that sums it."""

    name: str
    var: str
    code: Code
    call: str


@dataclass(frozen=True)
class KernelCode:
    """A printed kernel (the template's record)."""

    name: str
    args: tuple[str, ...]
    summary: str
    guarded: bool
    terms: tuple[TermCode, ...]
    code: Code


@dataclass(frozen=True)
class FunctionCode:
    """A printed public function and its kernels (the template's record)."""

    name: str
    signature: str
    returns: str
    doc: str
    checks: tuple[str, ...]
    dispatch: tuple[str, ...]
    kernels: tuple[KernelCode, ...]
    #: arguments it does not depend on (its calls that pass them are told so)
    independent_of: tuple[str, ...] = ()


def print_kernel(printer: KernelPrinter, kernel: Kernel) -> KernelCode:
    terms = tuple(TermCode(t.name, printer.doprint(t.var), print_program(printer, t.body),
                           f"{printer.doprint(t.total)} = _rt.edge_sum({t.name}, "
                           f"{printer.doprint(t.lower)}, {printer.doprint(t.upper)})")
                  for t in kernel.sums)
    return KernelCode(kernel.name, kernel.args, kernel.summary, kernel.guarded, terms,
                      print_program(printer, kernel.body))


def _bound_literal(bound: sp.Expr, is_open: bool, upper: bool) -> tuple[str, bool]:
    """The float bound and whether it is excluded, as documented. An open bound stays open at
    its float even where the float lies inside the exact interval (fl(pi/2) < pi/2): the
    check enforces the documented interval, and a value that is the rounding of an excluded
    bound carries no information about where inside the interval it lies."""
    return float_literal(float(bound)), is_open


def _constant_name(arg: Argument) -> str:
    return f"_{arg.name.upper()}"


def _symbolic(bound) -> bool:
    return bound is not None and bool(sp.sympify(bound).free_symbols)


def domain_constant(arg: Argument) -> tuple[str, str]:
    """The module-level ``_rt.Domain`` of a real argument: (name, statement). Bounds that
    depend on an integer argument are left out here and set at call time (``_call_domain``)."""
    dom: Domain = arg.notation.domain
    parts = [f'"{arg.name}"']
    if dom.lower is not None and not _symbolic(dom.lower):
        lit, is_open = _bound_literal(dom.lower, dom.lower_open, upper=False)
        parts += [f"lower={lit}", f"lower_open={is_open}"]
    elif dom.lower is not None:
        parts.append(f"lower_open={dom.lower_open}")
    if dom.upper is not None and not _symbolic(dom.upper):
        lit, is_open = _bound_literal(dom.upper, dom.upper_open, upper=True)
        parts += [f"upper={lit}", f"upper_open={is_open}"]
    elif dom.upper is not None:
        parts.append(f"upper_open={dom.upper_open}")
    parts.append(f'allowed="{dom.describe()}"')
    name = _constant_name(arg)
    return name, f"{name} = _rt.Domain({', '.join(parts)})"


def _call_domain(arg: Argument, printer: KernelPrinter) -> list[str]:
    """``_<arg> = _<ARG>.at(...)`` for an argument whose bounds depend on an integer argument
    (checked before it), with the range the error message shows evaluated at its value."""
    dom: Domain = arg.notation.domain
    lines, keywords, allowed = [], [], dom.describe()
    for side, bound in (("lower", dom.lower), ("upper", dom.upper)):
        if _symbolic(bound):
            local = f"_{arg.name}_{side}"
            lines.append(f"{local} = {printer.doprint(sp.sympify(bound))}")
            keywords.append(f"{side}={local}")
            shown = sp.sstr(sp.sympify(bound))
            allowed = allowed.replace(shown, f"{shown} = {{{local}!r}}", 1)
    if not lines:
        return []
    return lines + [f'_{arg.name} = {_constant_name(arg)}.at({", ".join(keywords)}, '
                    f'allowed=f"{allowed}")']


def _domain_ref(arg: Argument) -> str:
    dom = arg.notation.domain
    return f"_{arg.name}" if _symbolic(dom.lower) or _symbolic(dom.upper) else \
        _constant_name(arg)


def _is_series(variant: Variant) -> bool:
    order = variant.fixed_map.get("order")
    return order is not None and order != DEFAULT


def _series_argument(family: Family) -> str | None:
    """The argument that is the series' parameter, when it is one argument (kappa)."""
    valid = family.series_valid
    if valid is not None and isinstance(valid.parameter, sp.Symbol):
        return valid.parameter.name
    return None


def _series_constant(family: Family) -> str:
    return f"_{family.name.upper()}_SERIES"


def series_domain(family: Family) -> tuple[str, str] | None:
    """The module-level Domain of the series' parameter argument: its domain intersected with
    |parameter| <= bound, with the range's reason in the message."""
    name = _series_argument(family)
    if name is None:
        return None
    valid = family.series_valid
    arg = next(a for a in family.args if a.name == name)
    dom: Domain = arg.notation.domain
    bound = sp.sympify(valid.bound)

    def tightest(b):  # a bound in n (-(n - 2) pi) is at its tightest for the least n
        b = sp.sympify(b)
        return sp.N(b.subs({s: ARGUMENTS[s.name].domain.lower for s in b.free_symbols}))

    lower = -bound if dom.lower is None or tightest(dom.lower) <= -bound else dom.lower
    upper = bound if dom.upper is None or tightest(dom.upper) >= bound else dom.upper
    exact = "; omit order for the exact form" if any(not _is_series(v)
                                                     for v in family.variants) else ""
    allowed = (f"{Domain(lower=lower, upper=upper).describe()}, where the truncated series "
               f"holds ({valid.why}{exact})")
    parts = [f'"{name}"', f"lower={float_literal(lower)}", f"upper={float_literal(upper)}",
             f'allowed="{allowed}"']
    const = _series_constant(family)
    return const, f"{const} = _rt.Domain({', '.join(parts)})"


def _names_in(family: Family, expr) -> list[str]:
    """The real arguments ``expr`` is made of, in the family's order."""
    names = {s.name for s in sp.sympify(expr).free_symbols}
    return [a.name for a in family.args if a.name in names and not a.notation.domain.integer]


def _check_constructor(family: Family, printer: KernelPrinter, value, bound, text: str,
                       why: str, series: bool) -> str:
    """``_rt.Check(...)`` of a precondition: checked by _rt.evaluate block by block as the
    kernel reads the arguments (no temporary as large as the arguments, and a dask array
    stays lazy), after every argument's own interval."""
    value = sp.sympify(value)
    names = _names_in(family, value)
    printed = printer.doprint(numerical_form(value))
    flags = ", series=True" if series else ""
    if family.directions and direction_degrees(family, value) == (0,) * len(
            family.directions):
        flags += ", scaled=True"
    quoted = "".join(f'"{n}", ' for n in names)
    return (f"_rt.Check(lambda {', '.join(names)}: {printed}, ({quoted.rstrip(' ')}), "
            f'{float_literal(bound)}, "{text}", "{why}"{flags})')


def _series_check(family: Family, printer: KernelPrinter) -> str | None:
    """For a series parameter that is an expression of several arguments (K_G (x^2 + y^2)):
    the Check of its values against the bound, for the variants with an order."""
    valid = family.series_valid
    if valid is None or _series_argument(family) is not None:
        return None
    return _check_constructor(family, printer, valid.parameter, valid.bound, valid.text,
                              valid.why, series=True)


def _check_lines(family: Family, printer: KernelPrinter) -> list[str]:
    """Integer arguments first (a real argument's bounds may depend on one), then each real
    argument converted (its interval is checked as the kernel reads it, in _rt.evaluate),
    then the preconditions on several arguments (``requires``, ``series``), also checked as
    the kernel reads the arguments."""
    defaulted = _defaulted(family)
    lines: list[str] = []
    ints = [a for a in family.args if a.notation.domain.integer]
    reals = [a for a in family.args if not a.notation.domain.integer]
    def unless_omitted(arg: Argument, line: str) -> list[str]:
        return [f"if {arg.name} is not None:", f"    {line}"] if arg.name in defaulted \
            else [line]

    for arg in ints:
        dom: Domain = arg.notation.domain
        upper = "" if dom.upper is None else f", upper={int(dom.upper)}"
        lines += unless_omitted(arg, f'{arg.name} = _rt.integer("{arg.name}", {arg.name}, '
                                     f'lower={int(dom.lower)}{upper})')
    for arg in reals:
        lines += unless_omitted(arg, f"{arg.name} = {_constant_name(arg)}.convert({arg.name})")
    for arg in reals:
        lines += _call_domain(arg, printer)
    if family.requires:
        lines.append("requires = (")
        for n in family.requires:
            made = _check_constructor(family, printer, n.value, n.bound, n.text, n.why,
                                      series=False)
            lines.append(f"    {made},")
        lines.append(")")
    series = _series_check(family, printer)
    if series is not None:
        lines.append(f"series = ({series},)")
    return lines


def directions_constant(family: Family, variant: Variant) -> tuple[str, str] | None:
    """The module-level ``_rt.Directions`` of a variant: the positions of each vector's
    components among the kernel's arguments, and the degree of each output in each vector."""
    if not family.directions:
        return None
    reals = [a.name for a in family.free_args(variant) if not a.notation.domain.integer]
    groups = tuple(tuple(reals.index(n) for n in g) for g in family.directions)
    outs = list(variant.expr) if isinstance(variant.expr, sp.Tuple) else [variant.expr]
    degrees = tuple(direction_degrees(family, o) for o in outs)
    name = f"{kernel_name(family, variant).upper()}_DIRECTIONS"
    return name, f"{name} = _rt.Directions({groups!r}, {degrees!r})"


def _defaulted(family: Family) -> set[str]:
    """Arguments some variant specialises at their default: omitted means 'use that variant'."""
    return {k for v in family.variants for k, val in v.fixed if val == DEFAULT}


def _annotation(arg, optional: bool) -> str:
    """The type hint of an argument: a scalar integer (n, order) or anything NumPy turns
    into a float array; ``| None`` where None selects the closed form of a default."""
    kind = "int" if arg.notation.domain.integer else "ArrayLike"
    return f"{kind} | None" if optional else kind


def _returns(family: Family) -> str:
    """float for scalar arguments, an array otherwise; a tuple of them for a bundle."""
    one = "float | np.ndarray"
    return f"tuple[{one}, ...]" if family.bundle else one


def _signature(family: Family) -> str:
    defaulted = _defaulted(family)
    positional, keyword = [], []
    for a in family.args:
        if a.default is None:
            positional.append(f"{a.name}: {_annotation(a, False)}")
        elif a.name in defaulted:
            keyword.append(f"{a.name}: {_annotation(a, True)} = None")
        elif a.notation.domain.integer:
            keyword.append(f"{a.name}: {_annotation(a, False)} = {int(a.default)}")
        else:
            keyword.append(f"{a.name}: {_annotation(a, False)} = {float_literal(a.default)}")
    # optional arguments are keyword-only, except those declared positional
    sig = list(positional)
    optional = [a for a in family.args if a.default is not None]
    sig += [k for a, k in zip(optional, keyword, strict=True) if a.positional]
    kw_only = [k for a, k in zip(optional, keyword, strict=True) if not a.positional]
    if kw_only:
        sig += ["*"] + kw_only
    return ", ".join(sig)


def _tuple(items) -> str:
    """A tuple display: ``(a, b)``, ``(a,)``; no trailing comma after several items (the
    formatter would then put each item on a line of its own)."""
    items = list(items)
    return f"({items[0]},)" if len(items) == 1 else f"({', '.join(items)})"


def _fixed_order(variant: Variant) -> tuple:
    """A variant's fixed values in their natural order: integers as numbers (3 before 10),
    the default after every value."""
    return tuple((k, 1, "") if v == DEFAULT else (k, 0, v) if isinstance(v, int) else
                 (k, 0.5, str(v)) for k, v in variant.fixed)


def _dispatch_lines(family: Family) -> list[str]:
    """if-chains from most to least specialised variant."""
    defaulted = _defaulted(family)
    lines: list[str] = []

    multi = any(isinstance(v.expr, sp.Tuple) for v in family.variants)

    series_arg = _series_argument(family)
    has_series_check = family.series_valid is not None and series_arg is None

    def call(variant: Variant) -> str:
        free = family.free_args(variant)
        reals = [a for a in free if not a.notation.domain.integer]
        ints = [a.name for a in free if a.notation.domain.integer]
        values = _tuple(a.name for a in reals)
        series = _is_series(variant)
        domains = _tuple(
            _series_constant(family) if series and a.name == series_arg else _domain_ref(a)
            for a in reals)
        tail = f", extra={_tuple(ints)}" if ints else ""
        if multi:
            tail += f", outputs={len(variant.expr)}"
        checks = (["requires"] if family.requires else []) + (
            ["series"] if series and has_series_check else [])
        if checks:
            tail += f", checks={' + '.join(checks)}"
        if family.directions:
            tail += f", directions={directions_constant(family, variant)[0]}"
        return f"return _rt.evaluate({kernel_name(family, variant)}, {values}, {domains}{tail})"

    def cond(variant: Variant) -> str:
        parts = []
        for k, v in variant.fixed:
            parts.append(f"{k} is None" if v == DEFAULT else f"{k} == {v}")
        return " and ".join(parts)

    ordered = sorted(family.variants, key=lambda v: (-len(v.fixed), _fixed_order(v)))
    with_default = [v for v in ordered if any(val == DEFAULT for _, val in v.fixed)]
    without = [v for v in ordered if v.fixed and v not in with_default]
    general = [v for v in ordered if not v.fixed]
    for v in with_default:
        lines += [f"if {cond(v)}:", f"    {call(v)}"]
    for a in family.args:
        if a.name in defaulted:
            lines += [f"if {a.name} is None:", f"    {a.name} = {float_literal(a.default)}"]
    for v in without:
        lines += [f"if {cond(v)}:", f"    {call(v)}"]
    if general:
        excluded = family.general_excludes
        if excluded is not None:
            k = excluded.argument
            lines += [f"if {k} in {_tuple(map(str, excluded.values))}:",
                      *_raise(f"{k} = {{{k}}}: {family.name} {excluded.why} and its closed "
                              "form was not emitted in this scene; derive a scene whose sides "
                              "include it", indent="    ")]
        lines.append(call(general[0]))
    else:
        # the values that choose a closed form (a defaulted argument has its default by
        # now: the message says which were emitted only with it omitted)
        keys = sorted({k for v in family.variants for k, val in v.fixed if val != DEFAULT})
        omitted_only: dict[str, set[str] | None] = {}
        for v in family.variants:
            combo = ", ".join(f"{k}={val}" for k, val in v.fixed if val != DEFAULT)
            defaults = {k for k, val in v.fixed if val == DEFAULT}
            if not defaults:
                omitted_only[combo] = None
            elif omitted_only.get(combo, set()) is not None:
                omitted_only[combo] = omitted_only.get(combo, set()) | defaults
        combos = [combo if only is None else
                  f"{combo} (with {', '.join(sorted(only))} omitted)" if combo else
                  f"{', '.join(sorted(only))} omitted"
                  for combo, only in sorted(omitted_only.items())]
        shown = ", ".join(f"{k} = {{{k}!r}}" for k in keys) or "these arguments"
        lines += _raise(f"{family.name}: no closed form emitted for {shown}; emitted: "
                        f"{'; '.join(combos)}")
    return lines


def _raise(message: str, indent: str = "") -> list[str]:
    """``raise ValueError(f"...")`` with the message as short f-string pieces (no source line
    over the limit; placeholders are never split)."""
    pieces = textwrap.wrap(message, 72, drop_whitespace=False, break_long_words=False,
                           break_on_hyphens=False)
    body = [f"{indent}    f{piece!r}" for piece in pieces]
    return [f"{indent}raise ValueError(", *body, f"{indent})"]


def _arg_doc(family: Family, arg: Argument) -> list[str]:
    dom = arg.notation.domain
    closed = sorted({val for v in family.variants for k, val in v.fixed if k == arg.name
                     and val != DEFAULT})
    if dom.integer:
        kind = "int"
    else:
        kind = "float or array_like"
    if arg.default is not None:
        shown = ("omitted" if arg.name in _defaulted(family) else
                 (str(int(arg.default)) if dom.integer else float_literal(arg.default)))
        kind += f", default {shown}"
    lines = [f"{arg.name} : {kind}", *_wrap(f"{arg.notation.description}.", indent="    "),
             f"    Domain: {dom.describe()}."]
    if arg.default is not None and arg.name in _defaulted(family):
        lines.append(f"    Omitted: {sp.sstr(arg.default)} ({arg.default_note}), evaluated in "
                     "closed form.")
    if closed:
        general = any(arg.name not in v.fixed_map for v in family.variants)
        lines.append(f"    Closed forms for {arg.name} in {closed}; other values use the "
                     "general form." if general else f"    Emitted for {arg.name} in {closed}.")
    if dom.integer:
        lines.append("    A scalar integer (not an array).")
    return lines


MATH_WIDTH = 84  # columns of a docstring's math line (LaTeX broken at spaces)


def _variant_label_lines(family: Family) -> list[str]:
    """One line per variant: what it fixes and the label of its equation in tex/."""
    lines = []
    for v in family.variants:
        if not v.fixed:
            what = "general form"
        else:
            what = ", ".join(f"{k} omitted" if val == DEFAULT else f"{k} = {val}"
                             for k, val in v.fixed)
        lines.append(f"- {what}: ``{family.label(v)}``")
    return lines


#: every public docstring's pointer to the conventions page
CONVENTIONS = ("Units and conventions (the energy's normalisation, lengths in units of sqrt(A0), "
               "per reference or current area, which size ell, how the moduli convert): the "
               "Conventions page, docs/conventions.md.")


def _shown_variant(family: Family) -> Variant:
    """The variant a docstring shows: the general form, else the one a call that leaves
    every optional argument at its default evaluates, else the first."""
    general = next((v for v in family.variants if not v.fixed), None)
    if general is not None:
        return general
    defaults = {a.name: a.default for a in family.args if a.default is not None}

    def by_default(variant: Variant) -> bool:
        return all(k in defaults and (value == DEFAULT or value == defaults[k])
                   for k, value in variant.fixed)

    return next((v for v in family.variants if by_default(v)), family.variants[0])


def _docstring(family: Family, math) -> str:
    """The public function's docstring; ``math(expr)`` writes the displayed equation."""
    general = _shown_variant(family)
    lines = [family.summary, ""]
    if not family.bundle:
        shown = textwrap.wrap(f"{family.notation[0]} = {math(general.shown)}", MATH_WIDTH,
                              break_long_words=False, break_on_hyphens=False)
        where = "" if not general.fixed else " (" + ", ".join(
            f"{k} omitted" if val == DEFAULT else f"{k} = {val}"
            for k, val in general.fixed) + ")"
        lines += [".. math::", ""] + [f"    {x}" for x in shown] + [""]
        if where:
            lines += [f"Shown{where}; every variant's equation is listed in the notes.", ""]
    lines += ["Parameters", "----------"]
    for a in family.args:
        lines += _arg_doc(family, a)
    arrays = [a.name for a in family.args if not a.notation.domain.integer]
    if family.bundle:
        count = len(family.variants[0].expr)
        what = (f"The values of {', '.join(family.depends)}, in that order"
                if count == len(family.depends) else
                f"The {count} values described above, {family.depends[0]} first")
        lines += ["", "Returns", "-------", "tuple of float or ndarray",
                  *_wrap(f"{what}, from one evaluation.", indent="    ")]
    else:
        lines += ["", "Returns", "-------", "float or ndarray"]
    if arrays:
        lines.append("    Broadcast over the array arguments; a float for scalar arguments.")
    else:
        lines.append("    A float.")
    lines += ["", "Raises", "------", "ValueError",
              "    If an argument is outside its domain or is not finite (NaN and infinities",
              "    are rejected, not propagated: mask them before calling), is beyond the",
              "    double range (a long double of 1e400), or if the array arguments do not",
              "    broadcast together. The message names the argument.",
              *[line for need in family.requires for line in _wrap(
                  f"Also where {need.text} is not > {float(need.bound):g} ({need.why}).",
                  indent="    ")],
              "TypeError",
              "    If an argument is not a real number or an array of them (a string, bytes,",
              "    a bool, None, a complex number, a date or a duration, a numpy.matrix). The",
              "    exception is also a ValueError.", "",
              "Notes", "-----"]
    if family.defined_as:
        lines += _wrap(family.defined_as.rstrip(".") + ".") + [""]
    if family.notes:
        lines += _wrap(family.notes) + [""]
    lines += _wrap(CONVENTIONS) + [""]
    lines += ["Equations in tex/ (labels):", ""] + _variant_label_lines(family) + [""]
    lines += [f"Paper: {family.paper_ref}.", f"Derived in: {family.source}."]
    first, *rest = (line.rstrip() for line in lines)
    return "\n".join([first] + [f"    {line}" if line else "" for line in rest])


def _wrap(text: str, width: int = 88, indent: str = "") -> list[str]:
    return textwrap.wrap(text, width, initial_indent=indent, subsequent_indent=indent) or [""]


class PythonEmitter:
    """One NumPy module per topic, the runtime module and the package ``__init__``.

    Its parts (one per topic, and the package files) can be emitted separately, in any
    order or process: each part's files depend on the IR alone."""

    name = "python"
    root = "generated"

    def parts(self, inputs: EmitInputs) -> list[str]:
        return [t for t, fams in inputs.registry.by_topic().items()
                if any(f.python for f in fams)] + ["__package__"]

    def emit(self, inputs: EmitInputs, staging: Staging, part: str | None = None) -> None:
        for name in [part] if part is not None else self.parts(inputs):
            if name == "__package__":
                emit_package_files(inputs.registry, staging, self.root, inputs.package,
                                   inputs.title, inputs.project)
            else:
                emit_topic(inputs.registry, name, staging, self.root, inputs.package,
                           math=inputs.math)


EMITTER = PythonEmitter()


def _bundle_source(family: Family, variant: Variant, members: dict):
    """(bundle variant, j) when this variant is output j of a bundle emitted beside it."""
    if family.name not in members:
        return None
    bundle, j = members[family.name]
    match = next((b for b in bundle.variants if b.fixed == variant.fixed), None)
    if match is None or match.expr[j] != variant.expr:
        return None
    return match, j


def emit_topic(registry, topic: str, staging: Staging, root: str = "generated",
               package: str = PACKAGE, math=None) -> None:
    """The module of one topic: a public function per family, a kernel per variant, and the
    roots its kernels share. ``math(expr)``: an expression in the paper's notation, for the
    docstrings (the emit inputs' ``math``)."""
    if math is None:
        raise ValueError("math: a function that writes an expression in the paper's notation "
                         "is needed for the docstrings; got None")
    env = environment(TEMPLATES)
    printer = KernelPrinter()
    pkg = f"{root}/{package}"
    staging.owned_dirs.add(pkg)
    families = [f for f in registry.by_topic()[topic] if f.python]
    functions = []
    domains: dict[str, str] = {}
    roots = SharedRoots()
    members = {m: (b, j) for b in families if b.bundle for j, m in enumerate(b.depends)}
    for fam in families:
        kernels = [print_kernel(printer, build_kernel(fam, v, roots,
                                                      _bundle_source(fam, v, members)))
                   for v in fam.variants]
        checks = _check_lines(fam, printer)
        for a in fam.args:
            if not a.notation.domain.integer:
                name, line = domain_constant(a)
                domains.setdefault(name, line)
        series = series_domain(fam)
        if series:
            domains.setdefault(*series)
        for v in fam.variants:
            found = directions_constant(fam, v)
            if found:
                domains.setdefault(*found)
        functions.append(FunctionCode(
            name=fam.name, signature=_signature(fam), returns=_returns(fam),
            doc=_docstring(fam, math), checks=tuple(checks),
            dispatch=tuple(_dispatch_lines(fam)), kernels=tuple(kernels),
            independent_of=fam.independent_of))
    sources = [f.source for f in families]
    text = env.get_template("module.py.jinja").render(
        header=header_lines("derive/emit/python/templates/module.py.jinja", sources),
        topic=topic, functions=functions,
        roots=[print_root(printer, r) for r in roots.all()], package=package,
        domains=[domains[k] for k in sorted(domains)])
    staging.add(f"{pkg}/{topic}.py", format_python(text, f"{topic}.py"))


#: the repository's extras the generated package keeps: its run-time options
RUNTIME_EXTRAS = ("compiled", "dask")


def _emit_standalone_project(env, staging: Staging, root: str, package: str,
                             project: dict) -> None:
    """generated/pyproject.toml (the package installable on its own, NumPy its only
    requirement, under the repository's licence) and the package's py.typed, from the
    repository's [project] table."""
    extras = project.get("optional-dependencies", {})
    licence = project.get("license")
    if not isinstance(licence, str) or not licence:
        raise ValueError("project: the repository's [project] table must state its licence as "
                         f"an SPDX expression (license = \"BSD-3-Clause\"); got {licence!r}")
    staging.add(f"{root}/pyproject.toml", env.get_template("pyproject.toml.jinja").render(
        header=header_lines("derive/emit/python/templates/pyproject.toml.jinja",
                            ["pyproject.toml"]),
        package=package, version=project["version"], description=project["description"],
        license=licence, python=project["requires-python"], dependencies=project["dependencies"],
        extras=[(name, extras[name]) for name in RUNTIME_EXTRAS if name in extras]))
    staging.add(f"{root}/{package}/py.typed", env.get_template("py.typed.jinja").render(
        header=header_lines("derive/emit/python/templates/py.typed.jinja", [])))


def runtime_text(package: str = PACKAGE) -> str:
    """The runtime module as the package ships it: :data:`RUNTIME` with the package's name
    in its first line and the provenance header after it, nothing else changed."""
    source = RUNTIME.read_text(encoding="utf-8")
    first, rest = source.split("\n", 1)
    if not first.startswith(f'"""{PACKAGE}._runtime:'):
        raise ValueError(f"{RUNTIME} must start with the line '\"\"\"{PACKAGE}._runtime: ...'")
    first = first.replace(f'"""{PACKAGE}.', f'"""{package}.', 1)
    header = header_lines("derive/emit/python/runtime.py", ["derive/core/forms.py"])
    return "\n".join([first, "", *header, rest])


def emit_package_files(registry, staging: Staging, root: str = "generated",
                       package: str = PACKAGE, title: str = "",
                       project: dict | None = None) -> None:
    """The runtime module and the package ``__init__`` exporting every public function.
    ``project``: the repository's [project] table (the emit inputs' ``project``)."""
    if project is None:
        raise ValueError("project: the repository's [project] table is needed (the version "
                         "and the requirements of the package); got None")
    env = environment(TEMPLATES)
    pkg = f"{root}/{package}"
    staging.owned_dirs.add(pkg)
    exported = [(topic, f.name) for topic, fams in registry.by_topic().items()
                for f in fams if f.python]
    _emit_standalone_project(env, staging, root, package, project)
    staging.add(f"{pkg}/_runtime.py", format_python(runtime_text(package), "_runtime.py"))
    staging.add(f"{pkg}/__init__.py", format_python(env.get_template("init.py.jinja").render(
        header=header_lines("derive/emit/python/templates/init.py.jinja",
                            [f.source for f in registry.families.values() if f.python]),
        exported=sorted(exported), sympy_version=sp.__version__, package=package,
        version=str(project["version"]),
        title=title or "derived functions"),
        "__init__.py"))
