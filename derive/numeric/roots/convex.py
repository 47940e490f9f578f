"""The root of a convex function equal to a target (:class:`~derive.core.forms.ConvexRoot`).

One helper per distinct function F of a module: it holds F and its derivative (each its own
common subexpressions, in the variable t and the arguments F is made of) and solves
F(t) = target by Newton's method. The target and the starting point stay in the kernel, so
that they share the kernel's common subexpressions; they are the call's first inputs.
"""

from __future__ import annotations

import sympy as sp

from ...core.forms import ConvexRoot
from ..program import cse
from ..rewrites import numerical_form
from . import Share, SharedRoot, SharedRoots, ordered_arguments, register

#: the helper's own parameters, before the arguments F is made of
INPUTS = ("target", "start")


class ConvexRoots:
    node = ConvexRoot
    name = "convex_root"

    def lift(self, node, k, lifted):
        # the function becomes a name (nothing of it enters the kernel's CSE); the target and
        # the start stay in the tree, to share the kernel's common subexpressions
        fn, target, start = node.args
        placeholder = sp.Symbol(f"fn{k}")
        lifted[placeholder] = fn
        return ConvexRoot(placeholder, target, start)

    def share(self, node, expanded, roots: SharedRoots, hint: str, lifted) -> Share:
        fn = lifted[node.args[0]]
        (var,), body = fn.args[0], fn.args[1]
        params = ordered_arguments([body], exclude=frozenset({var.name}))
        clash = set(params) & set(INPUTS)
        if clash:
            raise ValueError(f"an argument named {sorted(clash)} clashes with the helper's "
                             f"inputs {INPUTS}")

        def make(name: str) -> SharedRoot:
            programs = tuple((role, cse([numerical_form(part)], "y"))
                             for role, part in (("f", body), ("df", sp.diff(body, var))))
            return SharedRoot(self.name, name, INPUTS + params, programs, ("root",), var)

        # named by what it depends on, so that a scene that emits fewer kernels gives the
        # helpers the names the full scene gives them
        stem = "_".join([f"_{self.name}__{hint}", *params])
        helper = roots.add(self.name, sp.srepr(fn), stem, make)
        return Share(helper, (node.args[1], node.args[2],
                              *(sp.Symbol(a, real=True) for a in params)), 0)


KIND = register(ConvexRoots())
