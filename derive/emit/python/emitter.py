"""Python emitter: one NumPy module per topic, a runtime module, and the package ``__init__``.

For every variant of a family it writes a private *kernel* (common subexpressions named
``x0, x1, ...``, one statement a line, constants with 17 significant digits); for every family
one public function that checks its arguments' domains, dispatches to the most specialised
kernel for the fixed arguments (an integer, an omitted argument) and broadcasts the
result. It knows quantities, domains and variants; nothing of the physics.
"""

from __future__ import annotations

import textwrap
from dataclasses import dataclass, field
from pathlib import Path

import sympy as sp

from ...core.forms import ConvexRoot, PositiveCubicRoot
from ...core.ir import DEFAULT, Argument, Family, Variant
from ...core.symbols import ARGUMENTS, Domain
from .. import EmitInputs
from ..latex.printer import latex
from ..staging import Staging, environment, header_lines
from .formatting import format_python
from .printer import KernelPrinter, float_literal, numerical_form

TEMPLATES = Path(__file__).parent / "templates"
PACKAGE = "vmelastic"


@dataclass
class Kernel:
    name: str
    args: list[str]
    statements: list[tuple[str, str]]
    result: str
    helpers: list[dict] = field(default_factory=list)  # nested edge-sum term functions
    ops: int = 0
    summary: str = ""
    guarded: bool = False  # evaluates np.where branches that may be invalid where unused
    #: one-line comments to place before statements, by statement index
    comments: dict[int, list[str]] = field(default_factory=dict)
    outputs: list[str] = field(default_factory=list)  # the result, one entry per output

    @property
    def result_notes(self) -> list[str]:
        """The notes of every output, once each (for a single return statement)."""
        out: list[str] = []
        for j in range(len(self.outputs)):
            out += [c for c in self.comments.get(len(self.statements) + j, []) if c not in out]
        return out


@dataclass
class SharedRoot:
    """A polynomial root that several kernels of a module need, solved once per call by a
    module-level helper that returns the root and its deficit 1 - root together."""

    name: str
    args: list[str]
    statements: list[tuple[str, str]]
    call: str  # the runtime call the helper returns
    comments: dict[int, list[str]] = field(default_factory=dict)

    @property
    def result_notes(self) -> list[str]:
        out: list[str] = []
        for k in sorted(k for k in self.comments if k >= len(self.statements)):
            out += [c for c in self.comments[k] if c not in out]
        return out


class SharedRoots:
    """The module's shared roots, by their coefficients."""

    def __init__(self, printer: KernelPrinter):
        self.printer = printer
        self.by_key: dict[str, SharedRoot] = {}
        self.names: set[str] = set()

    def helper(self, coeffs: tuple[sp.Expr, ...], hint: str) -> SharedRoot:
        key = sp.srepr(coeffs)
        found = self.by_key.get(key)
        if found is not None:
            return found
        name, k = f"_positive_cubic_root__{hint}", 1
        while name in self.names:
            k += 1
            name = f"_positive_cubic_root__{hint}_{k}"
        order = {a: i for i, a in enumerate(ARGUMENTS)}
        free = sorted({s.name for c in coeffs for s in c.free_symbols},
                      key=lambda a: (order.get(a, len(order)), a))
        reps, reduced = sp.cse(list(coeffs), symbols=sp.numbered_symbols("x"),
                               order="canonical")
        statements, comments, printed = _print_block(self.printer, reps, reduced)
        call = f"_rt.positive_cubic_root({', '.join(printed)}, both=True)"
        found = SharedRoot(name, free, statements, call, comments)
        self.by_key[key] = found
        self.names.add(name)
        return found

    def all(self) -> list[SharedRoot]:
        return list(self.by_key.values())


def _kernel_name(family: Family, variant: Variant) -> str:
    return f"_{family.name}__{variant.suffix()}"


def _cse(expr: sp.Expr, prefix: str) -> tuple[list[tuple[sp.Symbol, sp.Expr]], sp.Expr]:
    replacements, (reduced,) = sp.cse([expr], symbols=sp.numbered_symbols(prefix),
                                      order="canonical")
    return replacements, reduced


def _print_block(printer: KernelPrinter, reps, results) -> tuple[
        list[tuple[str, str]], dict[int, list[str]], list[str]]:
    """Printed (lhs, rhs) pairs and results, and the printer's notes (hi + lo constants) by
    statement index; result j's notes are at index len(statements) + j."""
    statements, comments = [], {}
    printer.take_notes()
    for k, (a, b) in enumerate(reps):
        statements.append((printer.doprint(a), printer.doprint(b)))
        notes = printer.take_notes()
        if notes:
            comments[k] = notes
    printed = []
    for j, x in enumerate(results):  # result j's notes at index len(statements) + j
        printed.append(printer.doprint(x))
        notes = printer.take_notes()
        if notes:
            comments[len(statements) + j] = notes
    return statements, comments, printed


def _share_roots(reps: list, outs: list, roots: SharedRoots, hint: str):
    """Polynomial roots solved once per call by a module-level helper, shared by the kernels.

    Runs after CSE, so that the kernel's other statements are exactly those it would have
    without sharing (same operations, same rounding); each root node is replaced by the
    helper's result, and the intermediates only the root's coefficients used are dropped."""
    full: dict[sp.Symbol, sp.Expr] = {}
    for sym, e in reps:
        full[sym] = e.xreplace(full)
    swap: dict[sp.Expr, sp.Symbol] = {}
    calls: list[str] = []
    helpers: dict[str, int] = {}
    for e in [e for _, e in reps] + outs:
        for node in sorted(e.atoms(PositiveCubicRoot), key=sp.default_sort_key):
            if node in swap:
                continue
            coeffs = tuple(a.xreplace(full) for a in node.args[:3])
            helper = roots.helper(coeffs, hint)
            if helper.name not in helpers:
                k = helpers[helper.name] = len(helpers)
                calls.append(f"root{k}, deficit{k} = {helper.name}({', '.join(helper.args)})")
            k = helpers[helper.name]
            swap[node] = sp.Symbol(f"deficit{k}" if node.is_deficit else f"root{k}", real=True)
    if not swap:
        return reps, outs, []
    reps = [(sym, e.xreplace(swap)) for sym, e in reps]
    outs = [e.xreplace(swap) for e in outs]
    # drop what nothing uses any more (the roots' coefficients), last to first
    used = set().union(*(e.free_symbols for e in outs))
    kept = []
    for sym, e in reversed(reps):
        if sym in used:
            kept.append((sym, e))
            used |= e.free_symbols
    return list(reversed(kept)), outs, calls


def _integer_hint(family: Family, variant: Variant) -> str:
    """The variant's integer arguments as a name fragment (n6), or "general"."""
    integers = {a.name for a in family.args if a.notation.domain.integer}
    parts = [f"{k}{v}" for k, v in variant.fixed if k in integers and v != DEFAULT]
    return "_".join(parts) or "general"


def build_kernel(family: Family, variant: Variant, printer: KernelPrinter,
                 roots: SharedRoots | None = None) -> Kernel:
    integers = frozenset(a.symbol for a in family.free_args(variant)
                         if a.notation.domain.integer)
    integers |= frozenset(b for s in variant.expr.atoms(sp.Sum) for b, *_ in s.limits)
    expr = numerical_form(variant.expr, integers)
    helpers: list[dict] = []
    sums = sorted(expr.atoms(sp.Sum), key=sp.default_sort_key)
    placeholders = {}
    for k, s in enumerate(sums):
        (bound, lower, upper), = s.limits
        reps, reduced = _cse(s.function, "y")
        name = f"_term{k}"
        statements, comments, (result,) = _print_block(printer, reps, [reduced])
        helpers.append({
            "name": name,
            "var": printer.doprint(bound),
            "statements": statements, "comments": comments,
            "result": result,
        })
        helpers.append({"call": (f"edge_sum{k} = _rt.edge_sum({name}, {printer.doprint(lower)}, "
                                 f"{printer.doprint(upper)})")})
        placeholders[s] = sp.Symbol(f"edge_sum{k}", real=True)
    nodes = sorted(expr.atoms(ConvexRoot), key=sp.default_sort_key)
    for k, node in enumerate(nodes):
        fn, target, start = node.args
        (var,), body = fn.args[0], fn.args[1]
        for tag, part in (("f", body), ("df", sp.diff(body, var))):
            reps, reduced = _cse(numerical_form(part), "y")
            statements, comments, (result,) = _print_block(printer, reps, [reduced])
            helpers.append({
                "name": f"_{tag}{k}",
                "var": printer.doprint(var),
                "statements": statements, "comments": comments,
                "result": result,
            })
        # the Lambda becomes a name for the helper pair; target and start stay in the tree
        # so that they share the kernel's common subexpressions
        placeholders[node] = ConvexRoot(sp.Symbol(f"fn{k}"), target, start)
    expr = expr.xreplace(placeholders)
    if isinstance(expr, sp.Tuple):  # several outputs: one CSE across all of them
        reps, outs = sp.cse(list(expr), symbols=sp.numbered_symbols("x"), order="canonical")
    else:
        reps, outs = _cse(expr, "x")
        outs = [outs]
    shared_calls: list[str] = []
    if roots is not None:
        reps, outs, shared_calls = _share_roots(reps, list(outs), roots,
                                                _integer_hint(family, variant))
    reduced = sp.Tuple(*outs) if isinstance(expr, sp.Tuple) else outs[0]
    ops = int(sp.count_ops([b for _, b in reps] + [reduced]))
    ops += sum(int(sp.count_ops(s.function)) for s in sums)
    args = [a.name for a in family.free_args(variant)]
    fixed = ", ".join(f"{k} = {v}" for k, v in variant.fixed) or "none (general form)"
    statements, comments, outputs = _print_block(
        printer, reps, list(reduced) if isinstance(reduced, sp.Tuple) else [reduced])
    result = ", ".join(outputs)
    if shared_calls:
        helpers += [{"call": c} for c in shared_calls]
    return Kernel(
        name=_kernel_name(family, variant),
        args=args,
        statements=statements,
        result=result,
        helpers=helpers,
        ops=ops,
        guarded=bool(variant.expr.atoms(sp.Piecewise)),
        summary=f"{family.name}, fixed: {fixed}; {ops} operations, {len(reps)} intermediates",
        comments=comments,
        outputs=outputs,
    )


def _bound_literal(bound: sp.Expr, is_open: bool, upper: bool) -> tuple[str, bool]:
    """The float bound and openness that test the exact bound correctly.

    An open bound whose float rounds *inside* the interval (fl(pi/2) < pi/2) becomes closed at
    that float: fl(pi/2) itself is a valid, finite-tangent input.
    """
    value = float(bound)
    exact = sp.nsimplify(bound)
    if is_open and not exact.is_Rational:
        inside = (sp.Float(value, 40) < sp.N(exact, 40)) if upper else \
            (sp.Float(value, 40) > sp.N(exact, 40))
        if inside:
            return float_literal(value), False
    return float_literal(value), is_open


def _check_line(arg: Argument, optional: bool) -> str:
    dom: Domain = arg.notation.domain
    if dom.integer:
        upper = "" if dom.upper is None else f", upper={int(dom.upper)}"
        line = (f'{arg.name} = _rt.integer("{arg.name}", {arg.name}, '
                f'lower={int(dom.lower)}{upper})')
        return f"if {arg.name} is not None:\n        {line}" if optional else line
    parts = [f'"{arg.name}"', arg.name]
    if dom.lower is not None:
        lit, is_open = _bound_literal(dom.lower, dom.lower_open, upper=False)
        parts += [f"lower={lit}", f"lower_open={is_open}"]
    if dom.upper is not None:
        lit, is_open = _bound_literal(dom.upper, dom.upper_open, upper=True)
        parts += [f"upper={lit}", f"upper_open={is_open}"]
    parts.append(f'allowed="{dom.describe()}"')
    line = f"{arg.name} = _rt.real({', '.join(parts)})"
    return f"if {arg.name} is not None:\n        {line}" if optional else line


def _defaulted(family: Family) -> set[str]:
    """Arguments some variant specialises at their default: omitted means 'use that variant'."""
    return {k for v in family.variants for k, val in v.fixed if val == DEFAULT}


def _signature(family: Family) -> str:
    defaulted = _defaulted(family)
    positional, keyword = [], []
    for a in family.args:
        if a.default is None:
            positional.append(a.name)
        elif a.name in defaulted:
            keyword.append(f"{a.name}=None")
        elif a.notation.domain.integer:
            keyword.append(f"{a.name}={int(a.default)}")
        else:
            keyword.append(f"{a.name}={float_literal(a.default)}")
    # optional arguments are keyword-only, except those declared positional
    sig = list(positional)
    optional = [a for a in family.args if a.default is not None]
    sig += [k for a, k in zip(optional, keyword, strict=True) if a.positional]
    kw_only = [k for a, k in zip(optional, keyword, strict=True) if not a.positional]
    if kw_only:
        sig += ["*"] + kw_only
    return ", ".join(sig)


def _dispatch_lines(family: Family) -> list[str]:
    """if-chains from most to least specialised variant."""
    defaulted = _defaulted(family)
    arrays = [a.name for a in family.args if not a.notation.domain.integer]
    lines: list[str] = []

    multi = any(isinstance(v.expr, sp.Tuple) for v in family.variants)

    def call(variant: Variant) -> str:
        args = ", ".join(a.name for a in family.free_args(variant))
        shape_args = ", ".join(arrays)
        if multi:
            return (f"return tuple(_rt.finish(out, {shape_args}) for out in "
                    f"{_kernel_name(family, variant)}({args}))")
        return f"return _rt.finish({_kernel_name(family, variant)}({args}), {shape_args})"

    def cond(variant: Variant) -> str:
        parts = []
        for k, v in variant.fixed:
            parts.append(f"{k} is None" if v == DEFAULT else f"{k} == {v}")
        return " and ".join(parts)

    ordered = sorted(family.variants, key=lambda v: (-len(v.fixed), v.suffix()))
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
        if family.general_excludes:
            excluded = ", ".join(map(str, family.general_excludes))
            lines += [f"if n in ({excluded},):",
                      *_raise(f"n = {{n}}: {family.name} depends on the orientation for this "
                              "n and its closed form was not emitted in this scene; derive a "
                              "scene whose sides include it", indent="    ")]
        lines.append(call(general[0]))
    else:
        keys = sorted({k for v in family.variants for k, _ in v.fixed})
        shown = ", ".join(f"{k} = {{{k}!r}}" for k in keys)
        combos = sorted({", ".join(f"{k}={'omitted' if val == DEFAULT else val}"
                                   for k, val in v.fixed) for v in family.variants})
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


def _latex(expr: sp.Expr) -> str:
    """The paper's notation (no macros), as the equation files show it."""
    return latex(expr, macros=False)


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
        lines.append(f"    Closed forms for {arg.name} in {closed}; other values use the "
                     "general form." if any(not v.fixed for v in family.variants) else
                     f"    Emitted for {arg.name} in {closed}.")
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


def _docstring(family: Family) -> str:
    general = next((v for v in family.variants if not v.fixed), family.variants[0])
    lines = [*_wrap(f"{family.description}."), ""]
    if not family.bundle:
        shown = textwrap.wrap(f"{family.notation[0]} = {_latex(general.shown)}", MATH_WIDTH,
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
        members = ", ".join(family.depends)
        lines += ["", "Returns", "-------", "tuple of float or ndarray",
                  *_wrap(f"The values of {members}, in that order, from one evaluation.",
                         indent="    ")]
    else:
        lines += ["", "Returns", "-------", "float or ndarray"]
    if arrays:
        lines.append("    Broadcast over the array arguments; a float for scalar arguments.")
    else:
        lines.append("    A float.")
    lines += ["", "Raises", "------", "ValueError",
              "    If an argument is outside its domain or is not finite. NaN and infinities",
              "    are rejected, not propagated: mask them before calling.", "",
              "Notes", "-----"]
    if family.notes:
        lines += _wrap(family.notes) + [""]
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
                                   inputs.title)
            else:
                emit_topic(inputs.registry, name, staging, self.root, inputs.package)


EMITTER = PythonEmitter()


def emit_topic(registry, topic: str, staging: Staging, root: str = "generated",
               package: str = PACKAGE) -> None:
    """The module of one topic: a public function per family, a kernel per variant."""
    env = environment(TEMPLATES)
    printer = KernelPrinter()
    pkg = f"{root}/{package}"
    staging.owned_dirs.add(pkg)
    families = [f for f in registry.by_topic()[topic] if f.python]
    functions = []
    roots = SharedRoots(printer)
    for fam in families:
        kernels = [build_kernel(fam, v, printer, roots) for v in fam.variants]
        checks = [_check_line(a, a.name in _defaulted(fam)) for a in fam.args]
        functions.append({
            "name": fam.name,
            "signature": _signature(fam),
            "doc": _docstring(fam),
            "checks": checks,
            "dispatch": _dispatch_lines(fam),
            "kernels": kernels,
        })
    sources = [f.source for f in families]
    text = env.get_template("module.py.jinja").render(
        header=header_lines("derive/emit/python/templates/module.py.jinja", sources),
        topic=topic, functions=functions, roots=roots.all(), package=package)
    staging.add(f"{pkg}/{topic}.py", format_python(text, f"{topic}.py"))


def emit_package_files(registry, staging: Staging, root: str = "generated",
                       package: str = PACKAGE, title: str = "") -> None:
    """The runtime module and the package ``__init__`` exporting every public function."""
    env = environment(TEMPLATES)
    pkg = f"{root}/{package}"
    staging.owned_dirs.add(pkg)
    exported = [(topic, f.name) for topic, fams in registry.by_topic().items()
                for f in fams if f.python]
    staging.add(f"{pkg}/_runtime.py", format_python(env.get_template("runtime.py.jinja").render(
        header=header_lines("derive/emit/python/templates/runtime.py.jinja",
                            ["derive/core/forms.py"]), package=package), "_runtime.py"))
    staging.add(f"{pkg}/__init__.py", format_python(env.get_template("init.py.jinja").render(
        header=header_lines("derive/emit/python/templates/init.py.jinja",
                            [f.source for f in registry.families.values() if f.python]),
        exported=sorted(exported), sympy_version=sp.__version__, package=package,
        title=title or "derived functions"),
        "__init__.py"))
