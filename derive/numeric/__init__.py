"""The numerical stage: the IR's families turned into backend-neutral kernels.

Between the registry (:mod:`derive.core`) and the backends (:mod:`derive.emit`). For each
variant it applies the numerical rewrites (:mod:`.rewrites`), takes the common
subexpressions, lifts edge sums into term functions and every root of a numerical form into
a helper shared by the whole module (:mod:`.roots`, one module per kind), and returns a
:class:`~derive.numeric.kernel.Kernel`: SymPy statements and results, no text. The NumPy and
the numba backends print the same kernels with their own printers; neither rewrites, nor
takes common subexpressions, nor decides what is shared.
"""

from .kernel import Kernel, Program, SharedCall, TermFunction, build_kernel
from .roots import KINDS, RootKind, SharedRoot, SharedRoots

__all__ = ["KINDS", "Kernel", "Program", "RootKind", "SharedCall", "SharedRoot",
           "SharedRoots", "TermFunction", "build_kernel"]
