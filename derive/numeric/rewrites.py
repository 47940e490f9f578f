"""The numerical rewrites applied to an expression before any backend prints it.

They change *how* an expression is evaluated, never *what* it is:

* ``sqrt(a**2 + b**2)`` is kept as a sum of two squares (``Hypot``), never expanded into
  terms that cancel;
* ``sqrt(1 + y) - 1`` becomes ``y/(sqrt(1 + y) + 1)`` (no cancellation for small y);
* ``exp(x) - 1`` and ``1 - exp(x)`` become ``expm1(x)`` and ``-expm1(x)`` (the same);
* ``cos(x + c)`` with a constant ``c`` is expanded, so that ``x`` is reduced once;
* ``atan2(y, x)`` is held inert (``Atan2``): the value is the same, but the rewrites and CSE
  that rebuild it no longer ask SymPy for the signs of its (large) arguments each time;
* every numeric subexpression that is not an integer or a simple rational (``sqrt(3)/2``,
  ``cos(2*pi/7)``) is folded into one constant, evaluated at 40 digits (a printer writes it
  with 17 significant digits, and adds its rounding error back where it is added to
  variables: the constant is represented as hi + lo);
* a negative power ``x**-k`` (k >= 2) of an argument bounded below by 1 is evaluated as
  ``(1/x)**k`` (``Reciprocal``): it underflows gracefully where ``x**k`` would overflow
  (``1/x**2`` at x > 1e154 warned and relied on 1/inf = 0);
* a comparison with a folded constant decides against the constant itself, not its float
  (``exact_relational``, applied by the printers).

Backend-neutral: every printer (NumPy, numba) prints the result of these rewrites.
"""

from __future__ import annotations

from functools import cache

import mpmath
import sympy as sp
from sympy.codegen.cfunctions import expm1

from .memo import memoised

CONSTANT_DIGITS = 40


class Hypot(sp.Function):
    """sqrt(a**2 + b**2), evaluated as numpy.hypot."""

    nargs = 2

    @classmethod
    def eval(cls, a, b):
        if a.is_number and b.is_number:
            return sp.sqrt(a**2 + b**2)
        if a.could_extract_minus_sign():
            return cls(-a, b)
        if b.could_extract_minus_sign():
            return cls(a, -b)
        return None

    def fdiff(self, argindex=1):
        return self.args[argindex - 1] / self

    def _eval_rewrite_as_sqrt(self, a, b, **kwargs):
        return sp.sqrt(a**2 + b**2)


class Atan2(sp.Function):
    """atan2(y, x) that never evaluates: SymPy's atan2 decides the signs of both arguments
    each time it is built (a second per rebuild of a modulus' principal axis), to the same
    unevaluated result. Prints as atan2 does; evaluates numerically as atan2."""

    nargs = 2

    def _eval_evalf(self, prec):
        return sp.atan2(*self.args)._eval_evalf(prec)


class Reciprocal(sp.Function):
    """1/x held inert, so that (1/x)**k is not rebuilt into x**-k: for an x bounded below by
    1 the power of the reciprocal cannot overflow, where x**k overflows for x > 1e308**(1/k).
    Prints as a parenthesised division; evaluates numerically as 1/x."""

    nargs = 1

    def fdiff(self, argindex=1):
        return -self**2

    def _eval_evalf(self, prec):
        # a number's value; a symbolic argument stays inside (evalf would undo the rewrite)
        if self.args[0].is_number:
            return sp.Pow(self.args[0], -1)._eval_evalf(prec)
        return None


def reciprocal_powers(expr: sp.Expr, large: frozenset = frozenset()) -> sp.Expr:
    """x**-k (an integer k >= 2) becomes Reciprocal(x)**k for each symbol x of ``large`` (the
    arguments whose domain is bounded below by 1)."""
    if not large:
        return expr

    def is_candidate(e):
        return e.is_Pow and e.base in large and e.exp.is_Integer and e.exp <= -2

    return dag_replace(expr, is_candidate, lambda e: Reciprocal(e.base) ** -e.exp,
                       rule=("reciprocal powers", large))


def inert_atan2(expr: sp.Expr) -> sp.Expr:
    return dag_replace(expr, lambda e: isinstance(e, sp.atan2), lambda e: Atan2(*e.args),
                       rule="atan2")


#: dag_replace's results by rewrite and subexpression, kept for the process (quantities built
#: on shared subexpressions rewrite them once): a rewrite is a pure function of the subtree
_REPLACED: dict[object, dict] = {}


def dag_replace(expr: sp.Basic, query, value, rule: object = None) -> sp.Basic:
    """``expr.replace(query, value)`` (bottom up: a node is rebuilt from its replaced
    arguments, then replaced if it matches), each distinct subtree visited once. A derived
    expression is a DAG (a root may occur hundreds of times in a modulus); SymPy's replace
    walks it as the tree written out. With ``rule`` (a key naming the rewrite and whatever
    it depends on) the results are shared with every later call of the same rule."""
    memo: dict = {} if rule is None else _REPLACED.setdefault(rule, {})

    def walk(e):
        found = memo.get(e)
        if found is not None:
            return found
        out = e
        if e.args:  # SymPy's walk, rule for rule (same results, so the same bits)
            args = tuple(walk(a) for a in e.args)
            if args != e.args:
                out = e.func(*args)
                if any(out == old and old != new
                       for old, new in zip(e.args, args, strict=True)):
                    memo[e] = out
                    return out  # already a replacement: not matched again
        if query(out):
            replaced = value(out)
            if replaced is not None and replaced != out:
                out = replaced
        memo[e] = out
        return out

    return walk(expr)


def dag_atoms(expr: sp.Basic, *types: type) -> set:
    """``expr.atoms(*types)`` visiting each distinct subtree once."""
    seen: set = set()
    found: set = set()
    stack = [expr]
    while stack:
        e = stack.pop()
        if e in seen:
            continue
        seen.add(e)
        if isinstance(e, types):
            found.add(e)
        stack.extend(e.args)
    return found


def _square_root_of(term: sp.Expr) -> sp.Expr | None:
    """x if term == x**2 (or a positive number c, giving sqrt(c)), else None."""
    if term.is_Pow and term.exp == 2:
        return term.base
    if term.is_number and term.is_positive:
        return sp.sqrt(term)
    if term.is_Mul:
        coeff, rest = term.as_coeff_Mul()
        if coeff.is_positive and rest.is_Pow and rest.exp == 2:
            return sp.sqrt(coeff) * rest.base
    return None


def to_hypot(expr: sp.Expr) -> sp.Expr:
    def is_candidate(e):
        return (e.is_Pow and e.exp == sp.Rational(1, 2) and e.base.is_Add
                and len(e.base.args) == 2
                and all(_square_root_of(t) is not None for t in e.base.args))

    def replace(e):
        a, b = (_square_root_of(t) for t in e.base.args)
        return Hypot(a, b)

    return dag_replace(expr, is_candidate, replace, rule="hypot")


@cache
def _constant(e: sp.Expr) -> sp.Expr:
    """A numeric expression at 40 digits (the same constants recur across kernels), or the
    integer 0 for one that is zero.

    Evaluated by mpmath over the expression's DAG at two working precisions (each distinct
    subexpression once, no SymPy objects built on the way). When the two agree far beyond 40
    digits, that is the value. When both vanish to their precision, relative to the largest
    intermediate value, the number is zero (the test SymPy's evalf makes, which returned
    it as a zero-mantissa Float after raising the precision to its limit: a second per
    constant, and a 0.0 * x term in the kernel, NaN where x is infinite). Otherwise (a
    cancellation deeper than the guard digits, a complex intermediate, a function not in
    the table) SymPy's adaptive evalf decides."""
    values = []
    for dps in (CONSTANT_DIGITS + 20, CONSTANT_DIGITS + 50):
        with mpmath.workdps(dps):
            values.append(_mpmath_value(e))
    (low, low_scale), (high, high_scale) = values
    if isinstance(low, mpmath.mpf) and isinstance(high, mpmath.mpf):
        with mpmath.workdps(CONSTANT_DIGITS + 50):
            if high != 0 and abs(high - low) <= abs(high) * mpmath.mpf(10) ** -(
                    CONSTANT_DIGITS + 10):
                return sp.Float(high, CONSTANT_DIGITS)
            if (abs(low) <= low_scale * mpmath.mpf(10) ** -(CONSTANT_DIGITS + 10)
                    and abs(high) <= high_scale * mpmath.mpf(10) ** -(CONSTANT_DIGITS + 40)):
                return sp.Integer(0)
    return sp.Float(sp.N(e, CONSTANT_DIGITS), CONSTANT_DIGITS)


#: the functions the mpmath evaluation of a constant knows
_MPMATH_FUNCTIONS = {sp.sin: "sin", sp.cos: "cos", sp.tan: "tan", sp.cot: "cot",
                     sp.asin: "asin", sp.acos: "acos", sp.atan: "atan", sp.exp: "exp",
                     sp.log: "log", sp.sinh: "sinh", sp.cosh: "cosh", sp.tanh: "tanh",
                     sp.Abs: "fabs"}


def _mpmath_value(e: sp.Expr) -> tuple:
    """``e`` (a number) in mpmath at the working precision and the largest magnitude of its
    subexpressions; (None, 0) where the table ends."""
    memo: dict = {}
    scale = [mpmath.mpf(0)]

    def value(x):
        found = memo.get(x)
        if found is None:
            found = memo[x] = _node(x)
            if isinstance(found, mpmath.mpf):
                scale[0] = max(scale[0], abs(found))
        return found

    def _node(x):
        if x.is_Integer:
            return mpmath.mpf(int(x))
        if x.is_Rational:
            return mpmath.mpf(int(x.p)) / int(x.q)
        if x.is_Float:
            return mpmath.mpf(x._mpf_)
        if x is sp.pi:
            return +mpmath.pi
        if x is sp.E:
            return mpmath.e()
        args = [value(a) for a in x.args]
        if any(a is None or not isinstance(a, mpmath.mpf) for a in args):
            return None
        if x.is_Add:
            return mpmath.fsum(args)
        if x.is_Mul:
            return mpmath.fprod(args)
        if x.is_Pow:
            base, exponent = args
            if x.exp.is_Integer:
                return base ** int(x.exp)
            return base ** exponent if base > 0 else None
        name = _MPMATH_FUNCTIONS.get(type(x))
        if name is None or len(args) != 1:
            return None
        return getattr(mpmath, name)(args[0])

    try:
        return value(e), scale[0]
    except (ValueError, ZeroDivisionError, TypeError):
        return None, scale[0]


def _like_terms_merged(terms: list[sp.Expr]) -> list[sp.Expr]:
    """Terms of an unevaluated sum with like terms added up: folding can turn two different
    numbers times the same factor (sqrt(5)/8 r and cos(pi/5)/(2 + 2 sqrt 5) r) into equal
    Floats times it, and an unevaluated Add keeps both; SymPy's cse then counts such a pair
    once (it rebuilt 0.91 r + 0.91 r + 1.82 r as 1.82 r + 0.91 r)."""
    coefficient: dict[sp.Expr, sp.Expr] = {}
    for term in terms:
        c, factor = term.as_coeff_Mul()
        coefficient[factor] = coefficient[factor] + c if factor in coefficient else c
    out = []
    for rest, c in coefficient.items():  # first-seen order (dicts keep it)
        if c == 1:
            out.append(rest)
        elif c != 0:
            out.append(sp.Mul(c, rest, evaluate=False) if c.is_Float else c * rest)
    return out


#: freeze_constants' results by subexpression, kept for the process: quantities built on
#: shared subexpressions have them folded once, not once per quantity and variant
_FROZEN: dict[sp.Expr, sp.Expr] = {}
_NUMBERS: dict[sp.Expr, bool] = {}


def freeze_constants(expr: sp.Expr) -> sp.Expr:
    """Fold numeric, non-rational subexpressions into 40-digit Floats (bottom-up)."""
    memo, numbers = _FROZEN, _NUMBERS

    def is_number(e) -> bool:  # Expr.is_number walks the whole subtree on every call
        found = numbers.get(e)
        if found is None:
            found = numbers[e] = (e.is_number if e.is_Atom or isinstance(e, sp.Sum)
                                  else all(is_number(a) for a in e.args))
        return found

    def fold(e):
        found = memo.get(e)
        if found is None:
            found = memo[e] = _fold(e)
        return found

    def _fold(e):
        if e.is_Atom:
            if e.is_number and not e.is_Rational:
                return _constant(e)
            return e
        if is_number(e) and not e.is_Rational and not isinstance(e, sp.Sum):
            return _constant(e)
        if isinstance(e, sp.Sum):
            return e.func(fold(e.function), *e.limits)
        if e.is_Mul or e.is_Add:
            numeric = [a for a in e.args if is_number(a)]
            rest = [fold(a) for a in e.args if not is_number(a)]
            if len(numeric) and not all(a.is_Rational for a in numeric):
                numeric = [_constant(e.func(*numeric))]
            if e.is_Mul and any(a == 0 for a in numeric + rest):
                return sp.Integer(0)  # a factor that is exactly zero
            numeric = [a for a in numeric if a != 0] if e.is_Add else numeric
            if e.is_Add:
                rest = _like_terms_merged([a for a in rest if a != 0])
            return e.func(*numeric, *rest, evaluate=False) if numeric else e.func(*rest)
        return e.func(*[fold(a) for a in e.args])

    return fold(expr)


def root_minus_one(expr: sp.Expr) -> sp.Expr:
    """sqrt(Z) - 1 becomes (Z - 1)/(sqrt(Z) + 1), with Z - 1 formed symbolically: where
    Z = 1 + y the 1 cancels exactly and nothing is subtracted at run time."""

    def is_candidate(e):
        if not e.is_Add or len(e.args) != 2 or sp.Integer(-1) not in e.args:
            return False
        other = e.args[0] if e.args[1] == -1 else e.args[1]
        return other.is_Pow and other.exp == sp.Rational(1, 2)

    def replace(e):
        root = e.args[0] if e.args[1] == -1 else e.args[1]
        return (root.base - 1) / (root + 1)

    return dag_replace(expr, is_candidate, replace, rule="sqrt - 1")


def exp_minus_one(expr: sp.Expr) -> sp.Expr:
    """exp(x) - 1 becomes expm1(x), and 1 - exp(x) becomes -expm1(x)."""
    def parts(e):
        if not e.is_Add or len(e.args) != 2:
            return None
        for one, other in ((e.args[0], e.args[1]), (e.args[1], e.args[0])):
            if one == -1 and isinstance(other, sp.exp):
                return 1, other.args[0]
            if one == 1 and other.is_Mul and len(other.args) == 2 and other.args[0] == -1 \
                    and isinstance(other.args[1], sp.exp):
                return -1, other.args[1].args[0]
        return None

    def replace(e):
        sign, arg = parts(e)
        return sign * expm1(arg)
    return dag_replace(expr, lambda e: parts(e) is not None, replace, rule="expm1")


def shifted_angles(expr: sp.Expr, exact: frozenset = frozenset()) -> sp.Expr:
    """cos(x + c), sin(x + c) with a numeric shift c become cos x cos c - sin x sin c and
    sin x cos c + cos x sin c: x is rounded and reduced once, so every term that shifts it
    sees the same perturbed angle, instead of each x + c being rounded on its own. Symbols in
    ``exact`` (integer arguments, summation indices) count as part of the shift."""

    def constant(a):
        return a.is_number or (a.free_symbols and a.free_symbols <= exact)

    def is_candidate(e):
        return (isinstance(e, (sp.sin, sp.cos)) and e.args[0].is_Add
                and any(constant(a) for a in e.args[0].args)
                and not all(constant(a) for a in e.args[0].args))

    def replace(e):
        arg = e.args[0]
        c = sp.Add(*[a for a in arg.args if constant(a)])
        x_ = sp.Add(*[a for a in arg.args if not constant(a)])
        if isinstance(e, sp.cos):
            return sp.cos(x_) * sp.cos(c) - sp.sin(x_) * sp.sin(c)
        return sp.sin(x_) * sp.cos(c) + sp.cos(x_) * sp.sin(c)

    return dag_replace(expr, is_candidate, replace, rule=("shifted angles", exact))


@memoised("numerical_form", valid=lambda kept: isinstance(kept, sp.Basic))
def numerical_form(expr: sp.Expr, exact: frozenset = frozenset(),
                   large: frozenset = frozenset()) -> sp.Expr:
    """The rewrites above, in order; ``exact``: the integer symbols (their angles are kept
    exact), ``large``: the symbols bounded below by 1 (their negative powers are taken of
    their reciprocals)."""
    # the reciprocals last: folding constants merges like terms into the powers they take
    return reciprocal_powers(freeze_constants(to_hypot(exp_minus_one(root_minus_one(
        shifted_angles(inert_atan2(expr), exact))))), large)


_FLIPPED = {">=": "<=", "<=": ">=", ">": "<", "<": ">"}


def exact_relational(expr: sp.Expr) -> sp.Expr:
    """A comparison of a computed value x with a constant c = hi + lo (40 digits, hi its
    float) that decides x against c itself, not against hi: for a float x, x >= c is x > hi
    where lo > 0 and x >= hi where lo < 0 (likewise for the other relations). Where the
    constant is an irrational threshold (x >= c), the float just below it (fl(c) < c) is on
    the side it belongs to."""
    if not isinstance(expr, sp.core.relational.Relational) or expr.rel_op not in _FLIPPED:
        return expr
    lhs, rhs, op = expr.lhs, expr.rhs, expr.rel_op
    if lhs.is_Float and not rhs.is_Float:
        lhs, rhs, op = rhs, lhs, _FLIPPED[op]
    if not rhs.is_Float or lhs.is_number:
        return expr
    hi = float(rhs)
    lo = sp.Float(rhs, CONSTANT_DIGITS) - sp.Float(hi, CONSTANT_DIGITS)
    if lo > 0:
        op = {">=": ">", "<": "<="}.get(op, op)
    elif lo < 0:
        op = {">": ">=", "<=": "<"}.get(op, op)
    return sp.Rel(lhs, sp.Float(hi, 17), op)
