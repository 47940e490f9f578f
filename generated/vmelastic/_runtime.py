"""vmelastic._runtime: domain checks, broadcasting and numerical primitives for the kernels.

This file was written by `make derive` (python -m derive); do not edit it by hand.
Template: derive/emit/python/templates/runtime.py.jinja
Derived in: derive/core/forms.py
SymPy 1.14.0

The primitives know nothing of the physics: a finite sum, a polynomial root.
"""

import operator

import numpy as np


class ArgumentTypeError(TypeError, ValueError):
    """An argument of the wrong kind (a string, a bool, a complex number, None, a masked
    array). A TypeError, and a ValueError too, so that code catching ValueError for bad input
    keeps working."""


def _first_bad(mask):
    index = np.argwhere(mask)[0]
    return tuple(int(i) for i in index)


def _short(value, limit=80):
    """repr(value), cut to ``limit`` characters (an argument may be a list of 10**6 items)."""
    text = np.array2string(value, threshold=6) if isinstance(value, np.ndarray) else repr(value)
    return text if len(text) <= limit else text[: limit - 4] + " ..."


def _kind_error(name, allowed, got):
    return ArgumentTypeError(
        f"{name} must be a real number or an array of real numbers; got "
        f"{got}; allowed range {allowed}"
    )


def _as_reals(name, value, allowed):
    """``value`` as a float64 array, refusing what is not a real number (never converting
    a string, a bool, a complex number or None silently)."""
    if value is None:
        raise _kind_error(name, allowed, "None")
    if isinstance(value, np.ma.MaskedArray):
        raise _kind_error(
            name,
            allowed,
            f"a masked array of shape {value.shape} (fill or "
            "compress it first: the functions would not keep its mask)",
        )
    if isinstance(value, (bool, np.bool_, str, bytes, complex, np.complexfloating)):
        raise _kind_error(name, allowed, f"a {type(value).__name__} {_short(value)}")
    if isinstance(value, np.ndarray) and value.dtype.kind in "fiu":
        return value.astype(float, copy=False)
    if isinstance(value, (float, int, np.floating, np.integer)):
        try:
            return np.asarray(float(value))
        except OverflowError:
            raise ValueError(
                f"{name} = {_short(value)} is too large for a float: {name} must lie in {allowed}"
            ) from None
    try:
        arr = np.asarray(value)
    except (TypeError, ValueError) as err:
        raise _kind_error(name, allowed, f"{_short(value)}, not an array ({err})") from None
    if arr.dtype.kind not in "fiu":
        if arr.dtype.kind == "O":
            none = object()
            bad = next(
                (
                    v
                    for v in arr.flat
                    if isinstance(v, (bool, np.bool_, str, bytes))
                    or not isinstance(v, (float, int, np.floating, np.integer))
                ),
                none,
            )
            if bad is none:
                try:
                    return arr.astype(float)
                except OverflowError:
                    raise ValueError(
                        f"{name} holds an integer too large for a float: {name} "
                        f"must lie in {allowed}"
                    ) from None
            raise _kind_error(name, allowed, f"an array holding {_short(bad)}: {_short(value)}")
        kind = {"b": "bools", "U": "strings", "S": "bytes", "c": "complex numbers"}.get(
            arr.dtype.kind, f"dtype {arr.dtype}"
        )
        raise _kind_error(name, allowed, f"an array of {kind}: {_short(value)}")
    return arr.astype(float, copy=False)


def real(
    name, value, lower=None, upper=None, lower_open=False, upper_open=False, allowed="(-inf, inf)"
):
    """``value`` as a float array, or an error naming the argument, value and range.

    The domain check is two reductions (min and max; NaN propagates through both and fails
    every comparison), with no temporary array; only a failure pays for locating the
    offending element."""
    arr = _as_reals(name, value, allowed)
    if arr.size == 0:
        return arr
    lo, hi = (arr.min(), arr.max()) if arr.ndim else (arr[()], arr[()])
    if lower is None:
        ok = lo > -np.inf
    else:
        ok = lo > lower if lower_open else lo >= lower
    if upper is None:
        ok = ok and hi < np.inf
    else:
        ok = ok and (hi < upper if upper_open else hi <= upper)
    if not ok:
        _domain_error(name, arr, lower, upper, lower_open, upper_open, allowed)
    return arr


def _domain_error(name, arr, lower, upper, lower_open, upper_open, allowed):
    bad = ~np.isfinite(arr)
    if lower is not None:
        bad |= (arr <= lower) if lower_open else (arr < lower)
    if upper is not None:
        bad |= (arr >= upper) if upper_open else (arr > upper)
    if arr.ndim == 0:
        where, offending = "", float(arr)
    else:
        index = _first_bad(bad)
        where, offending = f" at index {index}", float(arr[index])
    kind = "is not finite" if not np.isfinite(offending) else "is out of range"
    raise ValueError(
        f"{name} = {offending!r}{where} {kind}: {name} must lie in {allowed} "
        "(NaN and infinities are rejected)"
    )


def integer(name, value, lower, upper=None):
    """A scalar integer in [lower, upper]; ArgumentTypeError for another kind, ValueError
    outside the range."""
    allowed = f">= {lower}" if upper is None else f"from {lower} to {upper}"
    if isinstance(value, (bool, np.bool_)) or value is None:
        raise ArgumentTypeError(f"{name} must be an integer {allowed}; got {_short(value)}")
    try:
        out = operator.index(value)
    except TypeError:
        raise ArgumentTypeError(
            f"{name} must be a scalar integer {allowed}; got {_short(value)}"
        ) from None
    if out < lower or (upper is not None and out > upper):
        raise ValueError(
            f"{name} = {_short(out)} is out of range: {name} must be an integer {allowed}"
        )
    return out


def finish(result, *arrays):
    """Broadcast ``result`` to the arguments' shape; a Python float for scalar arguments."""
    shape = np.broadcast_shapes(*(np.shape(a) for a in arrays)) if arrays else ()
    out = np.asarray(result, dtype=float)
    if out.shape != shape:
        out = np.broadcast_to(out, shape).copy()
    return float(out) if out.ndim == 0 else out


def hypot(a, b):
    """sqrt(a*a + b*b): a sum of two squares kept as such (no cancellation), each argument
    evaluated once. Several times cheaper than numpy.hypot, which also guards overflow; the
    functions' domains keep |a| and |b| below about 1e17, far from it."""
    return np.sqrt(a * a + b * b)


def edge_sum(term, lower, upper):
    """sum(term(a) for a in lower..upper), vectorised over the arrays term returns."""
    total = term(lower)
    for a in range(lower + 1, upper + 1):
        total = total + term(a)
    return total


def positive_cubic_root(p, q, c, deficit=False, both=False):
    """The positive root x of x**3 + p*x + q = 0 (q < 0; or q = 0 < -p), or 1 - x, or with
    ``both`` the pair (x, 1 - x) from one solve.

    ``c`` is the cubic's value at x = 1, 1 + p + q, supplied without cancellation. Start:
    Cardano's formula written as x = -q/(A**2 + p/3 + (p/(3A))**2), which has no difference
    of nearly equal terms for any sign of p, or the trigonometric form when there are three
    real roots (the positive one is the largest). Polish: three Newton steps, on
    f(x) = x**3 + p x + q where x < 1/2, and on h(u) = f(1 - u) = c - (3 + p) u + 3 u**2 - u**3
    where x >= 1/2, so that both x and 1 - x come out with full relative accuracy.
    """
    p, q, c = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (p, q, c)))
    with np.errstate(all="ignore"):
        third = p / 3.0
        half = -q / 2.0
        disc = half * half + third * third * third
        a = np.cbrt(half + np.sqrt(np.maximum(disc, 0.0)))
        b = np.where(a > 0.0, third / a, 0.0)
        denom = a * a + third + b * b
        one_real = np.where(denom > 0.0, 2.0 * half / denom, 0.0)
        m = np.sqrt(np.maximum(-third, 0.0))
        cosine = np.clip(np.where(m > 0.0, half / (m * m * m), 1.0), -1.0, 1.0)
        three_real = 2.0 * m * np.cos(np.arccos(cosine) / 3.0)
        x = np.where(disc >= 0.0, one_real, three_real)
        small = x < 0.5
        xs = x
        u = 1.0 - x
        for _ in range(3):
            f = q + xs * (p + xs * xs)
            df = 3.0 * xs * xs + p
            xs = np.where(df != 0.0, xs - f / df, xs)
            h = c + u * (-(3.0 + p) + u * (3.0 - u))
            dh = -3.0 * u * u + 6.0 * u - (3.0 + p)
            u = np.where(dh != 0.0, u - h / dh, u)
        if both:
            return np.where(small, xs, 1.0 - u), np.where(small, 1.0 - xs, u)
        if deficit:
            return np.where(small, 1.0 - xs, u)
        return np.where(small, xs, 1.0 - u)


def convex_root(f, df, target, start, max_steps=200):
    """The root t > 0 of f(t) = target for f convex on t >= 0 with f(0) = f'(0) = 0.

    Newton's method from ``start`` > 0: after the first step the iterates decrease
    monotonically to the root, so the iteration stops when every step is below four ulps of
    t. Where target <= 0 the result is 0.
    """
    target, start = np.broadcast_arrays(
        np.asarray(target, dtype=float), np.asarray(start, dtype=float)
    )
    active = target > 0.0
    t = np.where(active, start, 0.0)
    with np.errstate(all="ignore"):
        for _ in range(max_steps):
            if not active.any():
                break
            step = np.where(active, (f(t) - target) / df(t), 0.0)
            step = np.where(np.isfinite(step), step, 0.0)
            t = np.where(active, t - step, t)
            active &= np.abs(step) > 4 * np.finfo(float).eps * np.abs(t)
    return np.where(target > 0.0, t, 0.0)
