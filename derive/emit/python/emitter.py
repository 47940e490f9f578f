"""Python emitter: one NumPy module per topic, a runtime module, and the package ``__init__``.

For every variant of a family it writes a private *kernel* (common subexpressions named
``x0, x1, ...``, one statement a line, constants with 17 significant digits); for every family
one public function that checks its arguments' domains, dispatches to the most specialised
kernel for the fixed arguments (``n``, an omitted ``phi``) and broadcasts the result.
It knows quantities, domains and variants; nothing of vertex models.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import sympy as sp

from ...forms import ConvexRoot
from ...registry import DEFAULT, Argument, Family, Registry, Variant
from ...symbols import ARGUMENTS, Domain
from ..staging import Staging, environment, header_lines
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


def _kernel_name(family: Family, variant: Variant) -> str:
    return f"_{family.name}__{variant.suffix()}"


def _cse(expr: sp.Expr, prefix: str) -> tuple[list[tuple[sp.Symbol, sp.Expr]], sp.Expr]:
    replacements, (reduced,) = sp.cse([expr], symbols=sp.numbered_symbols(prefix),
                                      order="canonical")
    return replacements, reduced


def build_kernel(family: Family, variant: Variant, printer: KernelPrinter) -> Kernel:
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
        helpers.append({
            "name": name,
            "var": printer.doprint(bound),
            "statements": [(printer.doprint(a), printer.doprint(b)) for a, b in reps],
            "result": printer.doprint(reduced),
        })
        helpers.append({"call": (f"edge_sum{k} = _rt.edge_sum({name}, {printer.doprint(lower)}, "
                                 f"{printer.doprint(upper)})")})
        placeholders[s] = sp.Symbol(f"edge_sum{k}", real=True)
    roots = sorted(expr.atoms(ConvexRoot), key=sp.default_sort_key)
    for k, node in enumerate(roots):
        fn, target, start = node.args
        (var,), body = fn.args[0], fn.args[1]
        for tag, part in (("f", body), ("df", sp.diff(body, var))):
            reps, reduced = _cse(numerical_form(part), "y")
            helpers.append({
                "name": f"_{tag}{k}",
                "var": printer.doprint(var),
                "statements": [(printer.doprint(a), printer.doprint(b)) for a, b in reps],
                "result": printer.doprint(reduced),
            })
        # the Lambda becomes a name for the helper pair; target and start stay in the tree
        # so that they share the kernel's common subexpressions
        placeholders[node] = ConvexRoot(sp.Symbol(f"fn{k}"), target, start)
    expr = expr.xreplace(placeholders)
    if isinstance(expr, sp.Tuple):  # several outputs: one CSE across all of them
        reps, outs = sp.cse(list(expr), symbols=sp.numbered_symbols("x"), order="canonical")
        reduced = sp.Tuple(*outs)
    else:
        reps, reduced = _cse(expr, "x")
    ops = int(sp.count_ops([b for _, b in reps] + [reduced]))
    ops += sum(int(sp.count_ops(s.function)) for s in sums)
    args = [a.name for a in family.free_args(variant)]
    fixed = ", ".join(f"{k} = {v}" for k, v in variant.fixed) or "none (general form)"
    return Kernel(
        name=_kernel_name(family, variant),
        args=args,
        statements=[(printer.doprint(a), printer.doprint(b)) for a, b in reps],
        result=(", ".join(printer.doprint(x) for x in reduced)
                if isinstance(reduced, sp.Tuple) else printer.doprint(reduced)),
        helpers=helpers,
        ops=ops,
        guarded=bool(variant.expr.atoms(sp.Piecewise)),
        summary=f"{family.name}, fixed: {fixed}; {ops} operations, {len(reps)} intermediates",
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
        line = f'{arg.name} = _rt.integer("{arg.name}", {arg.name}, lower={int(dom.lower)})'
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
    # optional arguments after the first defaulted one are keyword-only, except a leading
    # optional float (ell=1.0) which stays positional for convenience
    sig = list(positional)
    kw_only = [k for k in keyword if not k.startswith(("ell=",))]
    sig += [k for k in keyword if k.startswith(("ell=",))]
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
                      f"    raise ValueError(f\"n = {{n}}: {family.name} depends on the "
                      "orientation for this n and its closed form was not emitted in this "
                      "scene; derive a scene whose sides include it\")"]
        lines.append(call(general[0]))
    else:
        keys = sorted({k for v in family.variants for k, _ in v.fixed})
        shown = ", ".join(f"{k} = {{{k}!r}}" for k in keys)
        combos = sorted({", ".join(f"{k}={'omitted' if val == DEFAULT else val}"
                                   for k, val in v.fixed) for v in family.variants})
        lines.append(f"raise ValueError(f\"{family.name}: no closed form emitted for {shown}; "
                     f"emitted: {'; '.join(combos)}\")")
    return lines


def _latex(expr: sp.Expr) -> str:
    names = {x.symbol: x.latex for x in ARGUMENTS.values()}
    return sp.latex(expr, symbol_names=names)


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
    lines = [f"{arg.name} : {kind}", f"    {arg.notation.description}.",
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


def _docstring(family: Family) -> str:
    general = next((v for v in family.variants if not v.fixed), family.variants[0])
    lhs = f"{family.notation[0]}"
    lines = [f"{family.description}.", ""]
    if not isinstance(general.expr, sp.Tuple):
        lines += [".. math::", "", f"    {lhs} = {_latex(general.expr)}", ""]
    lines += ["Parameters", "----------"]
    for a in family.args:
        lines += _arg_doc(family, a)
    lines += ["", "Returns", "-------", "float or ndarray",
              "    Broadcast over the array arguments; a float for scalar arguments.", "",
              "Raises", "------", "ValueError",
              "    If an argument is outside its domain or is not finite. NaN and infinities",
              "    are rejected, not propagated: mask them before calling.", "",
              "Notes", "-----"]
    if family.notes:
        lines += _wrap(family.notes)
    lines += [f"Paper: {family.paper_ref}.", f"Derived in: {family.source}."]
    return "\n    ".join(lines)


def _wrap(text: str, width: int = 88) -> list[str]:
    import textwrap

    return textwrap.wrap(text, width) or [""]


def emit(registry: Registry, staging: Staging, root: str = "generated",
         package: str = PACKAGE) -> None:
    env = environment(TEMPLATES)
    printer = KernelPrinter()
    pkg = f"{root}/{package}"
    staging.owned_dirs.add(pkg)
    exported: list[tuple[str, str]] = []
    for topic, families in registry.by_topic().items():
        families = [f for f in families if f.python]
        if not families:
            continue
        functions = []
        for fam in families:
            kernels = [build_kernel(fam, v, printer) for v in fam.variants]
            checks = [_check_line(a, a.name in _defaulted(fam)) for a in fam.args]
            functions.append({
                "name": fam.name,
                "signature": _signature(fam),
                "doc": _docstring(fam),
                "checks": checks,
                "dispatch": _dispatch_lines(fam),
                "kernels": kernels,
            })
            exported.append((topic, fam.name))
        sources = [f.source for f in families]
        text = env.get_template("module.py.jinja").render(
            header=header_lines("derive/emit/python/templates/module.py.jinja", sources),
            topic=topic, functions=functions, package=package)
        staging.add(f"{pkg}/{topic}.py", text)
    staging.add(f"{pkg}/_runtime.py", env.get_template("runtime.py.jinja").render(
        header=header_lines("derive/emit/python/templates/runtime.py.jinja",
                            ["derive/forms.py"]), package=package))
    staging.add(f"{pkg}/__init__.py", env.get_template("init.py.jinja").render(
        header=header_lines("derive/emit/python/templates/init.py.jinja",
                            [f.source for f in registry.families.values() if f.python]),
        exported=sorted(exported), sympy_version=sp.__version__, package=package))
