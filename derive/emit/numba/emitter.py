"""Compiled backend: numba loops over points, emitted from the same registry.

For each variant of the families a scene lists under ``compiled`` (closed forms only: no
edge sums, no iterative roots), a ``@numba.njit(error_model="numpy")`` loop evaluates the
same common subexpressions per point in scalar code; fastmath is off, so results match the
NumPy kernels to rounding. The module is ``vmelastic.compiled``; importing it needs numba,
importing ``vmelastic`` does not. The kernels are the numerical stage's (:mod:`derive.numeric`:
the same rewrites, common subexpressions and shared roots as the NumPy backend's), printed as
scalar code. A kernel's shared roots are solved before its loop, block by block, by
the module's helpers (printed as the NumPy backend prints them, calling the same runtime), and
read per point: each root once, and the same roots as the NumPy functions. The benchmark's
floor kernels (``bench/floors.py``) are built from :func:`compiled_kernels` too, and are not
shipped.
"""

from __future__ import annotations

import textwrap
from dataclasses import dataclass
from pathlib import Path

import sympy as sp
from sympy.functions.elementary.hyperbolic import HyperbolicFunction
from sympy.functions.elementary.trigonometric import (
    InverseTrigonometricFunction,
    TrigonometricFunction,
)

from ...core.forms import ConvexRoot, PositiveCubicRoot
from ...numeric import Program, SharedRoots, build_kernel
from ...numeric.homogeneity import direction_degrees
from ...numeric.program import SharedCall, targets
from ...numeric.rewrites import exact_relational, numerical_form
from .. import EmitInputs
from ..python.formatting import format_python
from ..python.printer import KernelPrinter
from ..python.source import Code, RootCode, print_program, print_root
from ..staging import Staging, environment, header_lines

TEMPLATES = Path(__file__).parent / "templates"
#: the library calls a point of a kernel makes (the shared roots are solved before the loop)
LIBRARY = (TrigonometricFunction, InverseTrigonometricFunction, HyperbolicFunction, sp.log,
           sp.exp)


@dataclass(frozen=True)
class CompiledKernel:
    """A printed compiled kernel (the template's record): ``pre`` solves its shared roots
    over the flat arrays (``flat``) before the loop, and ``roots`` are the arrays the loop
    then reads per point, after the arguments."""

    name: str
    family: str
    fixed: str
    description: str
    args: tuple[str, ...]
    roots: tuple[str, ...]
    pre: tuple[str, ...]
    helpers: tuple[str, ...]
    code: Code
    outputs: tuple[str, ...]
    prologue: tuple[str, ...]
    returned: tuple[str, ...]
    doc: tuple[str, ...]
    variant: object

    @property
    def inputs(self) -> tuple[str, ...]:
        """What the point function takes: the arguments, then the roots."""
        return self.args + self.roots


class ScalarPrinter(KernelPrinter):
    """The NumPy kernel printer, with scalar control flow for numba."""

    def _print_Piecewise(self, expr):
        pieces = list(expr.args)
        out = self._print(pieces[-1].expr)
        for piece in reversed(pieces[:-1]):
            out = f"({self._print(piece.expr)} if {self._print(piece.cond)} else {out})"
        return out

    def _print_Relational(self, expr):
        expr = exact_relational(expr)
        return f"({self._print(expr.lhs)} {expr.rel_op} {self._print(expr.rhs)})"

    def _print_Hypot(self, expr):
        # scalar code: the compiler evaluates a repeated argument once
        a, b = (self.parenthesize(x, 1000) for x in expr.args)
        return f"math.sqrt({a}*{a} + {b}*{b})"


def printed_library_calls(variant) -> list[str]:
    """The library calls of a variant's kernel, printed as the compiled code prints them
    (for the benchmark's call floors)."""
    outs = numerical_form(variant.expr)
    # a shared root is solved before the loop (its own calls with it): not a call of a point
    outs = outs.xreplace({r: sp.Dummy() for r in outs.atoms(PositiveCubicRoot)})
    return [ScalarPrinter().doprint(c) for c in library_calls(
        list(outs) if isinstance(outs, sp.Tuple) else [outs])]


def library_calls(exprs: list[sp.Expr]) -> list[sp.Expr]:
    """The outermost calls of library functions (tan, cos, acos, the cubic root...) in
    ``exprs``: work no evaluation of the kernel can skip. sqrt and abs compile to single
    instructions and are not counted."""
    calls = set()
    for e in exprs:
        calls |= {a for a in e.atoms(sp.Function) if isinstance(a, LIBRARY)}
    inner = {b for a in calls for arg in a.args for b in arg.atoms(sp.Function)
             if isinstance(b, LIBRARY)}
    return sorted(calls - inner, key=sp.default_sort_key)


def eligible(variant) -> bool:
    return not variant.expr.atoms(sp.Sum) and not variant.expr.atoms(ConvexRoot)


class NumbaEmitter:
    """vmelastic.compiled: numba loops for the families the scene lists as compiled."""

    name = "numba"
    root = "generated"

    def emit(self, inputs: EmitInputs, staging: Staging) -> None:
        emit_compiled(inputs.registry, staging, inputs.compiled, self.root, inputs.package)


EMITTER = NumbaEmitter()


def compiled_kernels(registry, names: tuple[str, ...],
                     roots: SharedRoots | None = None) -> list[CompiledKernel]:
    """The per-point kernels of the named families: the numerical stage's kernels (same
    rewrites, same CSE, roots shared in ``roots``), printed as scalar code. Closed forms over
    float arguments only."""
    printer = ScalarPrinter()
    roots = SharedRoots() if roots is None else roots
    kernels = []
    for name in names:
        fam = registry.families.get(name)
        if fam is None or not fam.python:
            continue
        for var in fam.variants:
            if not eligible(var) or any(a.notation.domain.integer for a in fam.free_args(var)):
                continue  # per-point loops over float arrays only
            kernel = build_kernel(fam, var, roots)
            calls = kernel.calls
            if calls and fam.directions:
                raise ValueError(f"{fam.name}: a family of direction vectors with a shared "
                                 "root (solved before the loop, on unscaled vectors)")
            pre, solved = [], []
            for lhs, call in calls:
                if not all(isinstance(a, sp.Symbol) and a.name in kernel.args
                           for a in call.inputs):
                    raise ValueError(f"{fam.name}: a shared root of intermediates "
                                     f"({call.helper}) cannot be solved before the loop")
                outs = [t.name for t in targets(lhs)]
                given = ", ".join(f"flat[{kernel.args.index(a.name)}]" for a in call.inputs)
                pre.append(f"{', '.join(outs)} = _by_blocks({call.helper}, {given})")
                solved += outs
            body = Program(tuple((lhs, e) for lhs, e in kernel.body.statements
                                 if not isinstance(e, SharedCall)), kernel.body.results)
            code = print_program(printer, body)
            prologue, returned = _scaled(fam, var, list(kernel.args), list(code.results))
            kernels.append(CompiledKernel(
                name=f"{fam.name}__{var.suffix()}", family=fam.name, fixed=var.suffix(),
                description=fam.description, args=kernel.args, roots=tuple(solved),
                pre=tuple(pre), helpers=tuple(kernel.helpers), code=code,
                outputs=code.results, prologue=tuple(prologue), returned=tuple(returned),
                doc=tuple(textwrap.wrap(f"{fam.name}, {var.suffix()}, compiled: "
                                        f"{fam.description[:1].lower()}"
                                        f"{fam.description[1:]}.", 88)),
                variant=var))
    return kernels


def _scaled(family, variant, args: list[str], outputs: list[str]):
    """For a family of direction vectors: the lines that scale each vector by the power of
    two that brings its largest component into [0.5, 1) (exact), and the outputs scaled back
    by 2**(degree * exponent), as the NumPy runtime does (_runtime.Directions)."""
    if not family.directions:
        return [], list(outputs)
    lines = []
    for g, group in enumerate(family.directions):
        largest = ", ".join(f"abs({a})" for a in group)
        lines += [f"_e{g} = math.frexp(max({largest}))[1]",
                  *(f"{a} = math.ldexp({a}, -_e{g})" for a in group)]
    exprs = list(variant.expr) if isinstance(variant.expr, sp.Tuple) else [variant.expr]
    returned = []
    for out, expr in zip(outputs, exprs, strict=True):
        shift = " + ".join(f"{d} * _e{g}" if d != 1 else f"_e{g}"
                           for g, d in enumerate(direction_degrees(family, expr)) if d)
        returned.append(f"math.ldexp({out}, {shift})" if shift else out)
    return lines, returned


def emit_compiled(registry, staging: Staging, names: tuple[str, ...],
                  root: str = "generated", package: str = "vmelastic") -> None:
    roots = SharedRoots()
    kernels = compiled_kernels(registry, names, roots)
    if not kernels:
        return
    helpers: list[RootCode] = [print_root(KernelPrinter(), r) for r in roots.all()]
    env = environment(TEMPLATES)
    staging.add(f"{root}/{package}/compiled.py", format_python(env.get_template(
        "compiled.py.jinja").render(
        header=header_lines("derive/emit/numba/templates/compiled.py.jinja",
                            sorted({registry.families[k.family].source for k in kernels})),
        kernels=kernels, roots=helpers, package=package), "compiled.py"))
