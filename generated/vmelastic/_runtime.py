"""vmelastic._runtime: domain checks, broadcasting and numerical primitives for the kernels.

This file was written by `make derive` (python -m derive); do not edit it by hand.
Template: derive/emit/python/templates/runtime.py.jinja
Derived in: derive/core/forms.py
SymPy 1.14.0

The primitives know nothing of the physics: a finite sum, a polynomial root.
"""

import operator

import numpy as np


def _first_bad(mask):
    index = np.argwhere(mask)[0]
    return tuple(int(i) for i in index)


def real(
    name, value, lower=None, upper=None, lower_open=False, upper_open=False, allowed="(-inf, inf)"
):
    """``value`` as a float array, or ValueError naming the argument, value and range."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(
            f"{name} must be a real number or array of them; got {value!r}; allowed range {allowed}"
        ) from None
    bad = ~np.isfinite(arr)
    if lower is not None:
        bad |= (arr <= lower) if lower_open else (arr < lower)
    if upper is not None:
        bad |= (arr >= upper) if upper_open else (arr > upper)
    if bad.any():
        if arr.ndim == 0:
            where = ""
            offending = float(arr)
        else:
            index = _first_bad(bad)
            where = f" at index {index}"
            offending = float(arr[index])
        kind = "is not finite" if not np.isfinite(offending) else "is out of range"
        raise ValueError(
            f"{name} = {offending!r}{where} {kind}: {name} must lie in {allowed} "
            "(NaN and infinities are rejected)"
        )
    return arr


def integer(name, value, lower):
    """A scalar integer >= lower, or ValueError naming the argument and value."""
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be an integer >= {lower}; got {value!r}")
    try:
        out = operator.index(value)
    except TypeError:
        raise ValueError(f"{name} must be a scalar integer >= {lower}; got {value!r}") from None
    if out < lower:
        raise ValueError(f"{name} = {out} is out of range: {name} must be an integer >= {lower}")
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
