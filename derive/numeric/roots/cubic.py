"""The positive root of a depressed cubic (:class:`~derive.core.forms.PositiveCubicRoot`).

One helper per distinct cubic of a module: it forms the coefficients p, q and c = 1 + p + q
from the kernel's arguments (its own common subexpressions) and returns the root and its
deficit 1 - root from one solve. It is shared after the kernel's CSE, so that the kernel's
other statements are exactly those it would have without sharing (same operations, same
rounding); the intermediates only the coefficients used are dropped from the kernel.
"""

from __future__ import annotations

import sympy as sp

from ...core.forms import PositiveCubicRoot
from ..program import cse
from . import Share, SharedRoot, SharedRoots, ordered_arguments, register


class CubicRoots:
    node = PositiveCubicRoot
    name = "positive_cubic_root"

    def lift(self, node, k, lifted):
        return node

    def share(self, node, expanded, roots: SharedRoots, hint: str, lifted) -> Share:
        coeffs = tuple(expanded(a) for a in node.args[:3])
        params = ordered_arguments(coeffs)

        def make(name: str) -> SharedRoot:
            return SharedRoot(self.name, name, params,
                              (("coefficients", cse(list(coeffs), "x")),),
                              ("root", "deficit"))

        helper = roots.add(self.name, sp.srepr(coeffs), f"_{self.name}__{hint}", make)
        return Share(helper, tuple(sp.Symbol(a, real=True) for a in helper.params),
                     1 if node.is_deficit else 0)


KIND = register(CubicRoots())
