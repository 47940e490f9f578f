"""vmelastic._runtime: domain checks, broadcasting and numerical primitives for the kernels.

This file was written by `make derive` (python -m derive); do not edit it by hand.
Template: derive/emit/python/templates/runtime.py.jinja
Derived in: derive/core/forms.py
SymPy 1.14.0

The primitives know nothing of the physics: a finite sum, a polynomial root.
"""

import math
import operator

import numpy as np


class ArgumentTypeError(TypeError, ValueError):
    """An argument of the wrong kind (a string, a bool, a complex number, None, a masked
    array). A TypeError, and a ValueError too, so that code catching ValueError for bad input
    keeps working."""


def _offending(arr, bad):
    """(" at index (i, j)", value) of the first element where ``bad`` holds; ("", value) for
    a scalar."""
    if arr.ndim == 0:
        return "", float(arr)
    index = tuple(int(i) for i in np.argwhere(bad)[0])
    return f" at index {index}", float(arr[index])


def _short(value, limit=80):
    """repr(value), cut to ``limit`` characters (an argument may be a list of 10**6 items)."""
    text = np.array2string(value, threshold=6) if isinstance(value, np.ndarray) else repr(value)
    return text if len(text) <= limit else text[: limit - 4] + " ..."


def _kind_error(name, allowed, got):
    return ArgumentTypeError(
        f"{name} must be a real number or an array of real numbers; got "
        f"{got}; allowed range {allowed}"
    )


def _is_dask(value):
    """A dask array (duck-typed: dask is an optional extra and is never imported here unless
    one is passed)."""
    return hasattr(value, "__dask_graph__") and hasattr(value, "map_blocks")


def _as_reals(name, value, allowed):
    """``value`` as a float64 array, refusing what is not a real number (never converting
    a string, a bool, a complex number or None silently)."""
    if value is None:
        raise _kind_error(name, allowed, "None")
    if _is_dask(value):  # stays lazy: checked block by block when computed
        if value.dtype.kind not in "fiu":
            raise _kind_error(name, allowed, f"a dask array of dtype {value.dtype}")
        return value.astype(float) if value.dtype != np.float64 else value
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


#: points per block: the temporaries of one block stay in a core's cache, so that a long
#: kernel costs its arithmetic rather than one pass over memory per operation, and the peak
#: memory of a call is its inputs and outputs plus a few blocks
BLOCK = 16384


class Domain:
    """An array argument's name and interval, as a function checks it.

    ``convert`` refuses what is not a real number (ArgumentTypeError); ``holds`` tests a block
    with two reductions (min and max; NaN fails both comparisons) and no temporary array;
    ``check`` raises the ValueError that names the argument, the offending value and where it
    is, and the allowed range. ``at`` gives the same argument with bounds known only at call
    time (they depend on an integer argument)."""

    __slots__ = ("name", "lower", "upper", "lower_open", "upper_open", "allowed")

    def __init__(
        self,
        name,
        lower=None,
        upper=None,
        lower_open=False,
        upper_open=False,
        allowed="(-inf, inf)",
    ):
        self.name, self.allowed = name, allowed
        self.lower, self.upper = lower, upper
        self.lower_open, self.upper_open = lower_open, upper_open

    def at(self, lower=None, upper=None, allowed=None):
        return Domain(
            self.name,
            self.lower if lower is None else lower,
            self.upper if upper is None else upper,
            self.lower_open,
            self.upper_open,
            self.allowed if allowed is None else allowed,
        )

    def convert(self, value):
        return _as_reals(self.name, value, self.allowed)

    def holds(self, arr):
        if arr.size == 0:
            return True
        lo, hi = (arr.min(), arr.max()) if arr.ndim else (arr[()], arr[()])
        if self.lower is None:
            ok = lo > -np.inf
        else:
            ok = lo > self.lower if self.lower_open else lo >= self.lower
        if self.upper is None:
            return bool(ok and hi < np.inf)
        return bool(ok and (hi < self.upper if self.upper_open else hi <= self.upper))

    def check(self, arr):
        if not self.holds(arr):
            _domain_error(
                self.name,
                arr,
                self.lower,
                self.upper,
                self.lower_open,
                self.upper_open,
                self.allowed,
            )


def _domain_error(name, arr, lower, upper, lower_open, upper_open, allowed):
    bad = ~np.isfinite(arr)
    if lower is not None:
        bad |= (arr <= lower) if lower_open else (arr < lower)
    if upper is not None:
        bad |= (arr >= upper) if upper_open else (arr > upper)
    where, offending = _offending(arr, bad)
    kind = "is not finite" if not np.isfinite(offending) else "is out of range"
    raise ValueError(
        f"{name} = {offending!r}{where} {kind}: {name} must lie in {allowed} "
        "(NaN and infinities are rejected)"
    )


def within_series(value, bound, text, why):
    """A ValueError where a truncated series' parameter exceeds ``bound`` in magnitude
    (non-finite values are the domain checks' to report)."""
    with np.errstate(all="ignore"):
        value = np.asarray(value, dtype=float)
        bad = np.isfinite(value) & (np.abs(value) > bound)
    if bad.any():
        where, offending = _offending(value, bad)
        raise ValueError(
            f"{text} = {offending!r}{where} is outside the range of the "
            f"truncated series: |{text}| <= {bound!r} ({why})"
        )


def require(value, bound, text, why):
    """A ValueError where a precondition on several arguments, ``value() > bound``, fails (a
    NaN value fails it too); ``value`` is evaluated with floating-point warnings off."""
    with np.errstate(all="ignore"):
        value = np.asarray(value(), dtype=float)
        bad = ~(value > bound)
    if bad.any():
        where, offending = _offending(value, bad)
        raise ValueError(f"{text} = {offending!r}{where} must be > {bound!r} ({why})")


def _lazy(kernel, args, domains, extra, outputs):
    """The dask route of ``evaluate``: one task per block (dask.array.map_blocks), each
    evaluated and checked by ``evaluate`` when computed, so a bad value raises the same
    ValueError at compute time. A bundle gives one lazy array per output."""
    import dask.array as da

    _broadcast_shape(args, domains)
    arrays = da.broadcast_arrays(*(a if _is_dask(a) else da.asarray(a) for a in args))
    meta = np.empty((0,) * arrays[0].ndim, dtype=float)

    def block(*blocks, j=None, block_info=None):
        try:
            out = evaluate(
                kernel, [np.asarray(b, dtype=float) for b in blocks], domains, extra, outputs
            )
        except ValueError as err:  # say where the block is in the whole array
            where = (
                tuple(lo for lo, _ in block_info[None]["array-location"])
                if (block_info and None in block_info)
                else "?"
            )
            raise ValueError(f"{err}, in the dask block that starts at index {where}") from None
        out = out if j is None else out[j]
        return np.asarray(out, dtype=float).reshape(
            np.broadcast_shapes(*(np.shape(b) for b in blocks))
        )

    if outputs == 1:
        return da.map_blocks(block, *arrays, dtype=float, meta=meta)
    return tuple(da.map_blocks(block, *arrays, j=j, dtype=float, meta=meta) for j in range(outputs))


def _broadcast_shape(args, domains):
    try:
        return np.broadcast_shapes(*(a.shape for a in args))
    except ValueError:
        pass
    for i in range(len(args)):
        for j in range(i):
            try:
                np.broadcast_shapes(args[j].shape, args[i].shape)
            except ValueError:
                raise ValueError(
                    f"{domains[j].name} (shape {args[j].shape}) and {domains[i].name} (shape "
                    f"{args[i].shape}) do not broadcast together: the array arguments must "
                    "have shapes that broadcast (NumPy's rules)"
                ) from None
    shapes = ", ".join(f"{d.name} {a.shape}" for a, d in zip(args, domains))
    raise ValueError(f"the array arguments do not broadcast together: {shapes}")


def _check_all(args, domains):
    for a, d in zip(args, domains):
        d.check(a)


def evaluate(kernel, args, domains, extra=(), outputs=1):
    """``kernel(*blocks, *extra)`` over the broadcast ``args``, checked against ``domains``.

    Arguments of at most BLOCK points are checked whole and evaluated as one flat block;
    larger ones block by block (numpy.nditer: broadcasting without copies), each block
    checked as it is read. On a failed block the whole arguments are checked in order, so
    that the error is the one an unblocked check gives. Scalars are evaluated as 1-element
    arrays, by the same NumPy loops as arrays: a value does not depend on how it was passed.
    Returns a float for scalar arguments, else an array of the broadcast shape (a tuple of
    them for ``outputs`` > 1)."""
    args = [
        a if isinstance(a, np.ndarray) or _is_dask(a) else np.asarray(a, dtype=float) for a in args
    ]
    if any(_is_dask(a) for a in args):
        return _lazy(kernel, args, domains, extra, outputs)
    shape = _broadcast_shape(args, domains)
    size = math.prod(shape)
    if size <= BLOCK:
        _check_all(args, domains)
        flat = [
            a.reshape(-1) if a.shape == shape else np.broadcast_to(a, shape).reshape(-1)
            for a in args
        ]
        res = kernel(*flat, *extra)
        res = (res,) if outputs == 1 else res
        outs = [np.broadcast_to(np.asarray(x, dtype=float), (size,)).reshape(shape) for x in res]
        outs = [float(o) if o.ndim == 0 else o for o in outs]
    else:
        k = len(args)
        it = np.nditer(
            [*args, *([None] * outputs)],
            flags=["external_loop", "buffered"],
            op_flags=[["readonly"]] * k + [["writeonly", "allocate"]] * outputs,
            op_dtypes=["float64"] * (k + outputs),
            order="C",
            buffersize=BLOCK,
        )
        with it:
            for ops in it:
                blocks = ops[:k]
                if not all(d.holds(b) for b, d in zip(blocks, domains)):
                    _check_all(args, domains)  # the error of the whole arrays, in order
                res = kernel(*blocks, *extra)
                for o, x in zip(ops[k:], (res,) if outputs == 1 else res):
                    o[...] = x
            outs = list(it.operands[k:])
    return outs[0] if outputs == 1 else tuple(outs)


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


def hypot(a, b):
    """sqrt(a*a + b*b): a sum of two squares kept as such (no cancellation), each argument
    evaluated once. Several times cheaper than numpy.hypot, which also guards overflow; the
    functions' domains keep |a| and |b| below about 1e17, far from it."""
    return np.sqrt(a * a + b * b)


#: edges per chunk of an edge sum: fixed, so that each point's sum is formed in the same
#: order whatever the number of points evaluated with it
EDGE_CHUNK = 64


def edge_sum(term, lower, upper):
    """sum(term(a) for a in lower..upper), vectorised over the edges as well as over the
    points: EDGE_CHUNK edges at a time along a new leading axis, each chunk summed pairwise
    per point (a contiguous row each), the chunks in order. The result of a point does not
    depend on the other points of the call."""
    ndim = np.ndim(term(lower))
    total = None
    for start in range(lower, upper + 1, EDGE_CHUNK):
        alpha = np.arange(start, min(start + EDGE_CHUNK, upper + 1), dtype=float)
        values = np.asarray(term(alpha.reshape((-1,) + (1,) * ndim)), dtype=float)
        values = np.broadcast_to(values, (len(alpha),) + values.shape[1:])
        part = np.moveaxis(values, 0, -1).copy().sum(axis=-1)
        total = part if total is None else total + part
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
