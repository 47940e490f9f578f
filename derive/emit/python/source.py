"""Python source of the numerical stage's programs and shared roots: the statements a
kernel or a root helper runs, printed once for the two backends that write Python (NumPy's
and numba's), which differ only in what surrounds them."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...numeric import Program, SharedRoot
from ...numeric.program import targets
from .printer import KernelPrinter


@dataclass(frozen=True)
class Line:
    """One printed statement, with the printer's notes (hi + lo constants) before it."""

    lhs: str
    rhs: str
    notes: tuple[str, ...] = ()


@dataclass(frozen=True)
class Code:
    """A printed program: its statements, its results, and the results' notes (once each,
    for a single return statement)."""

    lines: tuple[Line, ...]
    results: tuple[str, ...]
    result_notes: tuple[str, ...] = ()

    @property
    def result(self) -> str:
        return ", ".join(self.results)


@dataclass(frozen=True)
class RootCode:
    """A printed shared root: the helper's name, parameters and body lines (indented)."""

    name: str
    params: tuple[str, ...]
    body: tuple[str, ...]


def _lhs(printer: KernelPrinter, lhs: sp.Expr) -> str:
    return ", ".join(printer.doprint(t) for t in targets(lhs))


def print_program(printer: KernelPrinter, program: Program) -> Code:
    """The program printed, with the printer's notes (hi + lo constants) on the statement
    that made them; a result's notes come after the statements."""
    lines, notes = [], []
    printer.take_notes()
    for lhs, rhs in program.statements:
        lines.append(Line(_lhs(printer, lhs), printer.doprint(rhs)))
        lines[-1] = Line(lines[-1].lhs, lines[-1].rhs, tuple(printer.take_notes()))
    results = []
    for x in program.results:
        results.append(printer.doprint(x))
        notes += [note for note in printer.take_notes() if note not in notes]
    return Code(tuple(lines), tuple(results), tuple(notes))


def _block(code: Code, indent: str) -> list[str]:
    """The statements and the return of a printed program, as lines."""
    out = []
    for line in code.lines:
        out += [f"{indent}# {n}" for n in line.notes] + [f"{indent}{line.lhs} = {line.rhs}"]
    return out + [f"{indent}# {n}" for n in code.result_notes]


def _cubic_root_lines(printer: KernelPrinter, root: SharedRoot) -> list[str]:
    code = print_program(printer, root.program("coefficients"))
    return ["    # the positive root of a cubic shared by the kernels below, and its deficit "
            "1 - root", *_block(code, "    "),
            f"    return _rt.positive_cubic_root({', '.join(code.results)}, both=True)"]


def _convex_root_lines(printer: KernelPrinter, root: SharedRoot) -> list[str]:
    lines = ["    # the root t > 0 of f(t) = target shared by the kernels below (Newton's "
             "method from start)"]
    var = printer.doprint(root.var)
    for role in ("f", "df"):
        code = print_program(printer, root.program(role))
        lines += [f"    def _{role}({var}):", *_block(code, "        "),
                  f"        return {code.result}", ""]
    return lines + ["    return _rt.convex_root(_f, _df, target, start)"]


#: how this backend prints each kind of shared root (derive.numeric.roots)
ROOT_PRINTERS = {"positive_cubic_root": _cubic_root_lines, "convex_root": _convex_root_lines}


def print_root(printer: KernelPrinter, root: SharedRoot) -> RootCode:
    return RootCode(root.name, root.params, tuple(ROOT_PRINTERS[root.kind](printer, root)))


