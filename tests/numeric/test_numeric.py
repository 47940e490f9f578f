"""The numerical stage (derive/numeric) on its own: kernels, shared roots, a new kind of root.

Built from toy families (no derivation), read as neutral kernels and, where it says what the
backends do with them, printed by the NumPy and numba printers and run.
"""

from __future__ import annotations

import types

import numpy as np
import pytest
import sympy as sp

from derive.core.forms import ConvexRoot, PositiveCubicRoot
from derive.core.ir import Family, Variant, argument
from derive.emit.numba.emitter import compiled_kernels
from derive.emit.python import emitter as python_emitter
from derive.emit.python import runtime
from derive.emit.python import source as python_source
from derive.emit.python.printer import KernelPrinter
from derive.numeric import KINDS, SharedRoot, SharedRoots, build_kernel
from derive.numeric import roots as root_kinds
from derive.numeric.program import SharedCall, cse
from derive.numeric.roots import Share

EPS, S0, R, PHI = (argument(n).symbol for n in ("eps", "s0", "r", "phi"))
T = sp.Symbol("t", positive=True)
#: convex in t with F(0) = F'(0) = 0, a sum of non-negative terms
F = sp.Lambda(T, (2 + sp.cos(PHI)) * T**2 / (sp.sqrt(1 + T**2) + 1))
TILT = ConvexRoot(F, EPS**2, 1 + EPS)
CUBIC = PositiveCubicRoot(R - 1, -S0 * R, 1 - S0 * R + R - 1)


def _family(name, expr, args=("eps", "phi")):
    return Family(name, "geometry", tuple(argument(a) for a in args), (Variant(expr),),
                  "a toy family", "none")


def _calls(kernel):
    return [call for _, call in kernel.calls]


def test_two_uses_of_the_same_convex_root_share_one_helper_solved_once_per_kernel():
    roots = SharedRoots()
    one = build_kernel(_family("toy_a", sp.atan(TILT) + TILT**2), Variant(
        sp.atan(TILT) + TILT**2), roots)
    fam_b = _family("toy_b", sp.sin(TILT))
    two = build_kernel(fam_b, fam_b.variants[0], roots)
    (shared,) = roots.all()
    assert shared.kind == "convex_root" and shared.params == ("target", "start", "phi")
    assert [c.helper for c in _calls(one)] == [c.helper for c in _calls(two)] == [shared.name]
    for kernel in (one, two):  # the root is gone from the kernel: only the call solves it
        exprs = [e for _, e in kernel.body.statements] + list(kernel.body.results)
        assert not any(e.atoms(ConvexRoot) for e in exprs)


def test_a_cubic_and_a_convex_root_of_one_kernel_are_both_shared_and_called_once():
    roots = SharedRoots()
    expr = CUBIC * sp.cos(TILT) + (1 - CUBIC) + PositiveCubicRoot(*CUBIC.args, 1)
    fam = _family("toy_c", expr, args=("eps", "s0", "r", "phi"))
    kernel = build_kernel(fam, fam.variants[0], roots)
    assert sorted(r.kind for r in roots.all()) == ["convex_root", "positive_cubic_root"]
    assert len(_calls(kernel)) == 2  # the root and its deficit from one solve
    cubic = next(r for r in roots.all() if r.kind == "positive_cubic_root")
    assert cubic.outputs == ("root", "deficit") and cubic.params == ("s0", "r")


def test_numba_and_numpy_kernels_share_the_same_roots():
    fams = {f.name: f for f in (
        _family("toy_d", CUBIC + 2, args=("s0", "r")),
        _family("toy_e", sp.sqrt(CUBIC) * S0, args=("s0", "r")))}
    numpy_roots = SharedRoots()
    numpy_kernels = [build_kernel(f, f.variants[0], numpy_roots) for f in fams.values()]
    numba_roots = SharedRoots()
    compiled = compiled_kernels(types.SimpleNamespace(families=fams), tuple(fams), numba_roots)
    assert numpy_roots.all() == numba_roots.all() and len(numba_roots.all()) == 1
    assert [k.helpers for k in compiled] == [tuple(k.helpers) for k in numpy_kernels]
    for k in compiled:  # solved before the loop, read per point: no cubic in the loop
        assert len(k.pre) == 1 and k.roots == ("root0", "deficit0")
        assert "cubic" not in " ".join(f"{line.lhs} {line.rhs}" for line in k.code.lines)


def _module(kernel, roots) -> dict:
    """The printed helpers and kernel, run: the namespace they define."""
    printer = KernelPrinter()
    lines = []
    for root in roots.all():
        code = python_source.print_root(printer, root)
        lines += [f"def {code.name}({', '.join(code.params)}):", *code.body]
    code = python_emitter.print_kernel(printer, kernel)
    lines.append(f"def {code.name}({', '.join(code.args)}):")
    lines += [f"    {line.lhs} = {line.rhs}" for line in code.code.lines]
    lines.append(f"    return {code.code.result}")
    namespace = {"np": np, "_rt": runtime}
    exec("\n".join(lines), namespace)  # noqa: S102 - the printed toy module
    return namespace


def test_a_printed_shared_convex_root_solves_its_equation():
    roots = SharedRoots()
    fam = _family("toy_f", TILT)
    kernel = build_kernel(fam, fam.variants[0], roots)
    run = _module(kernel, roots)[kernel.name]
    eps, phi = np.array([1e-4, 0.3, 2.0]), np.array([0.0, 1.0, 3.0])
    t = run(eps, phi)
    f = sp.lambdify((T, PHI), F.expr)
    assert np.allclose(f(t, phi), eps**2, rtol=8e-16, atol=0)


class HalfRoot(sp.Function):
    """A toy numerical form: the positive square root of its argument, by a solver."""

    nargs = 1


class HalfRoots:
    """A toy kind of root, all a new kind needs: its node, its name, lift and share."""

    node = HalfRoot
    name = "half_root"

    def lift(self, node, k, lifted):
        return node

    def share(self, node, expanded, roots, hint, lifted):
        (a,) = (expanded(x) for x in node.args)
        params = root_kinds.ordered_arguments([a])
        helper = roots.add(self.name, sp.srepr(a), f"_half_root__{hint}", lambda name: SharedRoot(
            self.name, name, params, (("square", cse([a], "x")),), ("root",)))
        return Share(helper, tuple(sp.Symbol(p, real=True) for p in params), 0)


def _half_root_lines(printer, root):
    code = python_source.print_program(printer, root.program("square"))
    return [*(f"    {line.lhs} = {line.rhs}" for line in code.lines),
            f"    return np.sqrt({code.result})"]


def test_a_new_kind_of_root_is_one_module_and_its_printer(monkeypatch):
    monkeypatch.setattr(root_kinds, "KINDS", list(KINDS))
    monkeypatch.setattr("derive.numeric.kernel.KINDS", root_kinds.KINDS)
    monkeypatch.setitem(python_source.ROOT_PRINTERS, "half_root", _half_root_lines)
    root_kinds.register(HalfRoots())
    roots = SharedRoots()
    expr = HalfRoot(EPS**2 + 1) + 3 * HalfRoot(EPS**2 + 1) ** 2
    fam = _family("toy_g", expr, args=("eps",))
    kernel = build_kernel(fam, fam.variants[0], roots)
    (shared,) = roots.all()
    assert shared.kind == "half_root" and len(_calls(kernel)) == 1
    assert isinstance(kernel.calls[0][1], SharedCall)
    run = _module(kernel, roots)[kernel.name]
    eps = np.array([0.0, 0.5, 3.0])
    assert np.array_equal(run(eps), np.sqrt(eps**2 + 1) + 3 * np.sqrt(eps**2 + 1) ** 2)


def test_the_runtime_is_the_repository_source_copied_with_its_header():
    text = python_emitter.runtime_text("vmelastic")
    source = python_emitter.RUNTIME.read_text(encoding="utf-8")
    header = "\n".join(text.splitlines()[2:6])
    assert "written by `make derive`" in header
    assert text.replace(header + "\n\n", "", 1) == source
    with pytest.raises(ValueError, match="project"):
        python_emitter.emit_package_files(None, None, project=None)


def test_negative_powers_of_an_argument_bounded_below_by_one_are_powers_of_its_reciprocal():
    from derive.numeric.rewrites import Reciprocal

    cells, eps = argument("cells").symbol, EPS  # cells >= 3; eps is bounded below by -1
    expr = 1 + sp.Rational(1, 3) / cells**2 - 2 / cells**3 + eps**-2
    fam = _family("toy_c", expr, args=("cells", "eps"))
    kernel = build_kernel(fam, fam.variants[0], SharedRoots())
    body = [e for _, e in kernel.body.statements] + list(kernel.body.results)
    pows = {p for e in body for p in e.atoms(sp.Pow)}
    assert not any(p.base == cells and p.exp.is_negative for p in pows)  # none of cells left
    assert any(p.base == eps and p.exp == -2 for p in pows)  # eps (lower bound -1): as it was
    assert any(e.atoms(Reciprocal) for e in body)
    printer = KernelPrinter()
    lines = [f"    {lhs} = {printer.doprint(e)}\n" for lhs, e in kernel.body.statements]
    assert any("(1/cells)" in line.replace(" ", "") for line in lines)
    code = ("def k(cells, eps):\n" + "".join(lines)
            + f"    return {printer.doprint(kernel.body.results[0])}\n")
    namespace = {"numpy": np, "np": np}
    exec(compile(code, "<toy kernel>", "exec"), namespace)  # the printed kernel itself
    kernel_fn = namespace["k"]
    with np.errstate(over="raise"):
        assert kernel_fn(np.float64(1e300), np.float64(0.5)) == 1 + 4.0
    for shown, value in ((Reciprocal(EPS * cells), 1 / (0.5 * 3.0)),
                         (Reciprocal(cells / 3) ** 2, 1.0), (Reciprocal(EPS + cells), 1 / 3.5),
                         (2 * Reciprocal(cells) ** 3, 2 / 27)):  # precedence in the print
        assert eval(printer.doprint(shown), {"cells": 3.0, "eps": 0.5, "np": np}) \
            == pytest.approx(value, rel=1e-15), printer.doprint(shown)
    assert (Reciprocal(cells) ** 3).evalf().atoms(Reciprocal)  # evalf keeps the form
    assert Reciprocal(cells).diff(cells) == -Reciprocal(cells) ** 2
    assert sp.N(Reciprocal(sp.Integer(3)), 30) == sp.Float(1, 30) / 3
