"""The kernel of one variant, backend-neutral: what the NumPy and the numba backends print.

For a variant it applies the numerical rewrites, lifts each edge sum into a term function,
lets each kind of root (:mod:`.roots`) lift its nodes, takes one CSE over the outputs, and
shares every root with the module (a :class:`~derive.numeric.program.SharedCall` statement
where the root was). It knows families, variants and arguments; nothing of a printer.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..core.ir import DEFAULT, Family, Variant
from .program import Program, SharedCall, cse, needed, targets
from .rewrites import dag_atoms, numerical_form
from .roots import KINDS, SharedRoots


@dataclass(frozen=True)
class TermFunction:
    """The term of an edge sum, a function of the summation index ``var``; the kernel's
    ``total`` is its sum over ``lower..upper``."""

    name: str
    var: sp.Symbol
    body: Program
    total: sp.Symbol
    lower: sp.Expr
    upper: sp.Expr


@dataclass(frozen=True)
class Kernel:
    """The kernel of one variant: arguments (reals first, then integers), the term
    functions it evaluates first, then its program (shared roots as calls in it)."""

    name: str
    args: tuple[str, ...]
    sums: tuple[TermFunction, ...]
    body: Program
    ops: int
    summary: str
    guarded: bool  # evaluates branches that may be invalid where unused

    @property
    def calls(self) -> list[tuple[sp.Expr, SharedCall]]:
        """The statements that call a shared root."""
        return [(lhs, e) for lhs, e in self.body.statements if isinstance(e, SharedCall)]

    @property
    def helpers(self) -> list[str]:
        """The shared roots it calls, by name, in order."""
        out: list[str] = []
        for _, call in self.calls:
            if call.helper not in out:
                out.append(call.helper)
        return out


def kernel_name(family: Family, variant: Variant) -> str:
    return f"_{family.name}__{variant.suffix()}"


def integer_hint(family: Family, variant: Variant) -> str:
    """The variant's integer arguments as a name fragment (n6), or "general"."""
    integers = {a.name for a in family.args if a.notation.domain.integer}
    parts = [f"{k}{v}" for k, v in variant.fixed if k in integers and v != DEFAULT]
    return "_".join(parts) or "general"


def build_kernel(family: Family, variant: Variant, roots: SharedRoots,
                 within: tuple[Variant, int] | None = None) -> Kernel:
    """The kernel of one variant, its roots shared in ``roots`` (one per module).
    ``within = (bundle_variant, j)``: the variant is output j of a bundle; its kernel is the
    bundle's program (one CSE over every output) cut down to what output j needs, so that the
    single function and the bundle give the same bits."""
    source = variant.expr if within is None else within[0].expr
    integers = frozenset(a.symbol for a in family.free_args(variant)
                         if a.notation.domain.integer)
    integers |= frozenset(b for s in dag_atoms(source, sp.Sum) for b, *_ in s.limits)
    # arguments bounded below by 1: their negative powers are taken of their reciprocals
    large = frozenset(a.symbol for a in family.free_args(variant)
                      if not a.notation.domain.integer and a.notation.domain.at_least(1))
    expr = numerical_form(source, integers, large)
    sums = sorted(dag_atoms(expr, sp.Sum), key=sp.default_sort_key)
    placeholders: dict[sp.Expr, sp.Expr] = {}
    terms = []
    for k, s in enumerate(sums):
        (bound, lower, upper), = s.limits
        total = sp.Symbol(f"edge_sum{k}", real=True)
        terms.append(TermFunction(f"_term{k}", bound, cse([s.function], "y"), total,
                                  lower, upper))
        placeholders[s] = total
    lifted: dict = {}
    for kind in KINDS:
        for k, node in enumerate(sorted(dag_atoms(expr, kind.node), key=sp.default_sort_key)):
            new = kind.lift(node, k, lifted)
            if new != node:
                placeholders[node] = new
    expr = expr.xreplace(placeholders)
    multi = isinstance(expr, sp.Tuple)  # several outputs: one CSE across all of them
    program = cse(list(expr) if multi else [expr], "x")
    reps, outs = list(program.statements), list(program.results)
    if within is not None:  # one output of the bundle: keep what it uses, nothing else
        outs = [outs[within[1]]]
        reps = needed(reps, outs)
        used = set().union(*(e.free_symbols for _, e in reps), *(e.free_symbols for e in outs))
        terms = [t for t in terms if t.total in used]
        multi = False
    reps, outs = share_roots(reps, outs, roots, integer_hint(family, variant), lifted)
    plain = [(lhs, e) for lhs, e in reps if not isinstance(e, SharedCall)]
    inputs = [a for _, e in reps if isinstance(e, SharedCall) for a in e.inputs]
    reduced = sp.Tuple(*outs) if multi else outs[0]
    ops = int(sp.count_ops([b for _, b in plain] + inputs + [reduced]))
    ops += sum(int(sp.count_ops(s.function)) for s in sums)
    free = family.free_args(variant)
    args = ([a.name for a in free if not a.notation.domain.integer]
            + [a.name for a in free if a.notation.domain.integer])
    fixed = ", ".join(f"{k} = {v}" for k, v in variant.fixed) or "none (general form)"
    return Kernel(
        name=kernel_name(family, variant),
        args=tuple(args),
        sums=tuple(terms),
        body=Program(tuple(reps), tuple(outs)),
        ops=ops,
        summary=f"{family.name}, fixed: {fixed}; {ops} operations, {len(plain)} intermediates",
        guarded=bool(dag_atoms(variant.expr, sp.Piecewise)),
    )


def share_roots(reps: list, outs: list, roots: SharedRoots, hint: str, lifted: dict):
    """Every root node of the kernel replaced by the output of a call of its module-level
    helper (each distinct call once, placed as early as its inputs allow, in the order the
    nodes are met); the intermediates nothing uses any more (a cubic's coefficients) are
    dropped.

    Runs after CSE, so that the kernel's other statements are exactly those it would have
    without sharing (same operations, same rounding)."""
    kinds = {k.node: k for k in KINDS}
    types = tuple(kinds)
    exprs = [e for _, e in reps] + list(outs)
    if not types or not any(dag_atoms(e, *types) for e in exprs):
        return reps, outs
    defined = dict(reps)
    full: dict[sp.Symbol, sp.Expr] = {}

    def expanded(e: sp.Expr) -> sp.Expr:
        """``e`` with the CSE symbols it uses written out (only those: a kernel's other
        intermediates are not rebuilt)."""
        for sym in sorted(e.free_symbols & defined.keys() - full.keys(),
                          key=sp.default_sort_key):
            full[sym] = expanded(defined[sym])
        return e.xreplace({s: full[s] for s in e.free_symbols & full.keys()})

    swap: dict[sp.Expr, sp.Symbol] = {}
    calls: list[tuple[sp.Expr, SharedCall]] = []
    outputs_of: dict[tuple, tuple[sp.Symbol, ...]] = {}

    def visit(node: sp.Expr) -> None:
        if node in swap:
            return
        inner = set().union(*(dag_atoms(a, *types) for a in node.args))
        for found in sorted(inner, key=sp.default_sort_key):
            visit(found)
        share = kinds[type(node)].share(node, expanded, roots, hint, lifted)
        inputs = tuple(sp.sympify(a).xreplace(swap) for a in share.inputs)
        key = (share.helper.name, inputs)
        if key not in outputs_of:
            k = len(outputs_of)
            made = tuple(sp.Symbol(f"{o}{k}", real=True) for o in share.helper.outputs)
            outputs_of[key] = made
            calls.append((sp.Tuple(*made) if len(made) > 1 else made[0],
                          SharedCall(sp.Symbol(share.helper.name), *inputs)))
        swap[node] = outputs_of[key][share.output]

    for e in exprs:
        for node in sorted(dag_atoms(e, *types), key=sp.default_sort_key):
            visit(node)
    reps = [(sym, e.xreplace(swap)) for sym, e in reps]
    outs = [e.xreplace(swap) for e in outs]
    last = -1
    for lhs, call in calls:
        uses = set().union(*(sp.sympify(a).free_symbols for a in call.inputs))
        at = max([i + 1 for i, (t, _) in enumerate(reps) if uses & set(targets(t))] + [0])
        at = max(at, last + 1)
        reps.insert(at, (lhs, call))
        last = at
    return needed(reps, outs), outs
