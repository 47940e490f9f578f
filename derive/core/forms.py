"""Numerical forms the registry may hold beside ordinary SymPy expressions.

These are the intermediate representation's vocabulary for quantities that are not closed
forms a printer can write term by term: a root of a polynomial, chosen by a rule, to be
evaluated by a stable algorithm. Physics modules build them with derived coefficients;
emitters print them (the Python emitter as a call into the generated runtime, the LaTeX
emitter as notation). They know nothing of vertex models.
"""

from __future__ import annotations

from functools import lru_cache

import mpmath
import sympy as sp


class PositiveCubicRoot(sp.Function):
    r"""The positive root :math:`x` of :math:`x^3 + p x + q = 0`, for :math:`q < 0`.

    With ``q < 0`` Descartes' rule of signs gives exactly one positive root, and it is simple
    (``q = 0`` with ``p < 0`` gives the root ``sqrt(-p)``). The third argument
    :math:`c = f(1) = 1 + p + q` must be supplied by the derivation *in a cancellation-free
    form*: it fixes the deficit :math:`u = 1 - x` to full relative accuracy when :math:`x` is
    close to 1, where forming ``1 + p + q`` in floating point would cancel.

    ``deficit=True`` (a fourth argument equal to 1) denotes :math:`1 - x` instead of :math:`x`.
    """

    nargs = (3, 4)
    is_real = True

    @classmethod
    def eval(cls, p, q, c, deficit=None):  # SymPy hook: never evaluates early
        return None

    @property
    def is_deficit(self) -> bool:
        return len(self.args) == 4 and bool(self.args[3])

    def fdiff(self, argindex=1):
        """Implicit differentiation of x^3 + p x + q = 0: dx/dp = -x/(3x^2 + p),
        dx/dq = -1/(3x^2 + p); c only fixes the evaluation, not the value (d/dc = 0), and
        the deficit 1 - x has the opposite signs."""
        p, q, c = self.args[:3]
        x = PositiveCubicRoot(p, q, c)
        sign = 1 if self.is_deficit else -1
        slope = 3 * x**2 + p
        if argindex == 1:
            return sign * x / slope
        if argindex == 2:
            return sign / slope
        return sp.Integer(0)

    @staticmethod
    def mpmath_value(p, q, c, deficit=0):
        """Reference value at the current mpmath precision (polynomial roots, then a polish).

        Memoised by value and precision: an expression evaluates the same root (and its
        deficit) in many places."""
        p, q, c = mpmath.mpf(p), mpmath.mpf(q), mpmath.mpf(c)
        return _cubic_reference(p, q, c, bool(deficit), mpmath.mp.prec)

    def _eval_evalf(self, prec):
        with mpmath.workprec(prec + 20):
            vals = [sp.Float(a._eval_evalf(prec + 20) if not a.is_Number else a, prec + 20)
                    for a in self.args]
            if any(not v.is_Number for v in vals):
                return None
            out = self.mpmath_value(*[mpmath.mpf(v) for v in vals[:3]],
                                    deficit=int(vals[3]) if len(vals) == 4 else 0)
        return sp.Float(out, mpmath.libmp.prec_to_dps(prec))


@lru_cache(maxsize=8192)
def _cubic_reference(p, q, c, deficit: bool, prec: int):
    with mpmath.workprec(prec):
        roots = mpmath.polyroots([1, 0, p, q], maxsteps=200, extraprec=4 * mpmath.mp.prec)
        real = [mpmath.re(z) for z in roots if abs(mpmath.im(z)) <= mpmath.mpf(10) ** (
            -mpmath.mp.dps // 2) * (1 + abs(z))]
        x = max(real)
        # deficit from the u-cubic h(u) = -u^3 + 3u^2 - (3 + p) u + c, polished at this precision
        u = 1 - x
        for _ in range(8):
            h = c + u * (-(3 + p) + u * (3 - u))
            dh = -3 * u * u + 6 * u - (3 + p)
            u = u - h / dh
        return u if deficit else 1 - u


#: Implementations of the forms for ``sympy.lambdify(..., modules=[MPMATH_FORMS, "mpmath"])``.
MPMATH_FORMS = {"PositiveCubicRoot": PositiveCubicRoot.mpmath_value}


class ConvexRoot(sp.Function):
    r"""The root :math:`t > 0` of :math:`F(t) = T`, for :math:`F` convex on :math:`t \ge 0`
    with :math:`F(0) = F'(0) = 0`; zero where :math:`T \le 0`.

    Arguments: ``Lambda(t, F(t))``, the target ``T``, a starting point ``t0 > 0``. Evaluated by
    Newton's method, which converges from any ``t0 > 0`` for such an F (after the first step
    the iterates decrease monotonically to the root). F must be supplied in a form that is
    free of cancellation near t = 0 (a sum of non-negative terms), so that the root keeps
    its relative accuracy when T is tiny.
    """

    nargs = 3
    is_real = True

    @classmethod
    def eval(cls, fn, target, start):  # SymPy hook: never evaluates early
        return None

    @property
    def function(self) -> sp.Lambda:
        return self.args[0]

    @staticmethod
    def mpmath_value(fn, target, start):
        target = mpmath.mpf(target)
        if target <= 0:
            return mpmath.mpf(0)
        t = mpmath.mpf(start)
        for _ in range(400):
            ft = fn(t) - target
            dft = mpmath.diff(fn, t)
            step = ft / dft
            t = t - step
            if abs(step) <= abs(t) * mpmath.mpf(10) ** (-mpmath.mp.dps + 3):
                break
        return t


MPMATH_FORMS["ConvexRoot"] = ConvexRoot.mpmath_value
