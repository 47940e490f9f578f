"""vmelastic._runtime: domain checks, broadcasting and numerical primitives for the kernels.

This file was written by `make derive` (python -m derive); do not edit it by hand.
Template: derive/emit/python/runtime.py
Derived in: derive/core/forms.py
SymPy 1.14.0

The primitives know nothing of the physics: a finite sum, a polynomial root.
"""

import functools
import inspect
import math
import numbers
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


#: the kinds refused outright, as their type names: text and raw bytes (a bytearray or a
#: memoryview would be read as small integers), bools, complex numbers, dates and durations
_NOT_REAL = (
    bool,
    np.bool_,
    str,
    bytes,
    bytearray,
    memoryview,
    complex,
    np.complexfloating,
    np.datetime64,
    np.timedelta64,
)

#: the most dimensions an argument may have (numpy.nditer's limit)
MAX_DIMS = 32


def _as_reals(name, value, allowed):
    """``value`` as a real array (float64, or a narrower float or integer dtype that the
    kernel converts block by block: a float32 array is never copied whole), refusing what is
    not a real number (never converting a string, a bool, a complex number or None
    silently)."""
    if value is None:
        raise _kind_error(name, allowed, "None")
    if _is_dask(value):  # stays lazy: checked block by block when computed
        if value.dtype.kind not in "fiu":
            raise _kind_error(name, allowed, f"a dask array of dtype {value.dtype}")
        if value.ndim > MAX_DIMS:
            raise _dims_error(name, value.ndim, allowed)
        return value.astype(float) if value.dtype != np.float64 else value
    if isinstance(value, np.ma.MaskedArray):
        raise _kind_error(
            name,
            allowed,
            f"a masked array of shape {value.shape} (fill or "
            "compress it first: the functions would not keep its mask)",
        )
    if isinstance(value, np.matrix):
        raise _kind_error(
            name,
            allowed,
            f"a numpy.matrix of shape {value.shape} (its * and "
            "** are matrix products: pass numpy.asarray of it)",
        )
    if isinstance(value, _NOT_REAL):
        raise _kind_error(name, allowed, f"a {type(value).__name__} {_short(value)}")
    if isinstance(value, np.ndarray) and value.dtype.kind in "fiu":
        if value.ndim > MAX_DIMS:
            raise _dims_error(name, value.ndim, allowed)
        value = np.asarray(value)  # a subclass (memmap ...) as a plain array, no copy
        if value.dtype.kind == "f" and value.dtype.itemsize > 8:
            return _from_wide(name, value, allowed)
        return value
    if isinstance(value, (float, int, np.floating, np.integer, numbers.Real)):
        return np.asarray(_real_scalar(name, value, allowed))
    try:
        arr = np.asarray(value)
    except (TypeError, ValueError) as err:
        raise _kind_error(name, allowed, f"{_short(value)}, not an array ({err})") from None
    if arr.ndim > MAX_DIMS:
        raise _dims_error(name, arr.ndim, allowed)
    if arr.dtype.kind not in "fiu":
        if arr.dtype.kind == "O":
            none = object()
            bad = next(
                (
                    v
                    for v in arr.flat
                    if isinstance(v, _NOT_REAL)
                    or not isinstance(v, (float, int, np.floating, np.integer, numbers.Real))
                ),
                none,
            )
            if bad is none:
                out = np.empty(arr.shape)
                for index, v in np.ndenumerate(arr):
                    out[index] = _real_scalar(name, v, allowed, index)
                return out
            if arr.ndim == 0:  # a scalar of a kind NumPy does not know (a Decimal)
                raise _kind_error(name, allowed, f"a {type(bad).__name__} {_short(bad)}")
            raise _kind_error(name, allowed, f"an array holding {_short(bad)}: {_short(value)}")
        kind = {
            "b": "bools",
            "U": "strings",
            "S": "bytes",
            "c": "complex numbers",
            "m": "durations (timedelta64)",
            "M": "dates (datetime64)",
        }.get(arr.dtype.kind, f"dtype {arr.dtype}")
        raise _kind_error(name, allowed, f"an array of {kind}: {_short(value)}")
    if arr.dtype.kind == "f" and arr.dtype.itemsize > 8:
        return _from_wide(name, arr, allowed)
    return arr


def _dims_error(name, ndim, allowed):
    return ValueError(
        f"{name} has {ndim} dimensions: at most {MAX_DIMS} are supported "
        f"(each value must lie in {allowed})"
    )


def _too_large(name, value, allowed, where=""):
    return ValueError(
        f"{name} = {value}{where} is too large for a float (float64): {name} must lie in {allowed}"
    )


def _real_scalar(name, value, allowed, index=None):
    """A real scalar (a float, an integer of any size, a Fraction, a long double) as a
    float, refusing one beyond the double range instead of rounding it to an infinity."""
    where = "" if index is None else f" at index {tuple(int(i) for i in index)}"
    try:
        out = float(value)
    except OverflowError:
        raise _too_large(name, _short(value), allowed, where) from None
    if not math.isfinite(out) and isinstance(value, np.floating) and np.isfinite(value):
        raise _too_large(name, _short(value), allowed, where)  # a long double beyond it
    return out


def _from_wide(name, arr, allowed):
    """A long-double array as float64, refusing values beyond the double range."""
    with np.errstate(over="ignore"):
        out = arr.astype(float)
    beyond = np.isfinite(arr) & ~np.isfinite(out)
    if beyond.any():
        where, _ = _offending(out, beyond)
        value = arr[tuple(int(i) for i in np.argwhere(beyond)[0])] if arr.ndim else arr[()]
        raise _too_large(name, value, allowed, where)
    return out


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


class Check:
    """A precondition on several arguments, checked block by block as the kernel reads them.

    ``value`` is a function of the arguments named in ``names`` (a subset of the call's, in
    that order). A series range (``series``) holds where |value| <= bound: a value that
    overflows the double range although its arguments are finite is evaluated again in
    extended precision (long double), so that an overflow is never taken for a value inside
    the range. Otherwise the check holds where value > bound (NaN fails it). ``scaled``: the
    value depends on the directions of the vector arguments only, and is evaluated on them
    scaled as the kernel sees them."""

    __slots__ = ("value", "names", "bound", "text", "why", "series", "scaled")

    def __init__(self, value, names, bound, text, why, series=False, scaled=False):
        self.value, self.names, self.bound = value, tuple(names), bound
        self.text, self.why, self.series, self.scaled = text, why, series, scaled

    def values(self, blocks):
        with np.errstate(all="ignore"):
            value = np.asarray(self.value(*blocks), dtype=float)
            if self.series and not np.isfinite(value).all():
                wide = np.asarray(self.value(*(np.asarray(b, dtype=np.longdouble) for b in blocks)))
                value = np.where(np.isfinite(value), value, wide)
        return value

    def bad(self, blocks):
        value = self.values(blocks)
        with np.errstate(all="ignore"):
            return (~(np.abs(value) <= self.bound) if self.series else ~(value > self.bound)), value

    def check(self, blocks):
        bad, value = self.bad(blocks)
        if bad.any():
            where = (
                "" if value.ndim == 0 else f" at index {tuple(int(i) for i in np.argwhere(bad)[0])}"
            )
            offending = value[()] if value.ndim == 0 else value[np.nonzero(bad)][0]
            with np.errstate(all="ignore"):
                near = float(offending)
            # a value beyond the double range (found in long double) is shown as such
            shown = (
                repr(near)
                if math.isfinite(near) or not np.isfinite(offending)
                else np.format_float_scientific(offending, precision=6, trim="-").replace(".e", "e")
            )
            if self.series:
                raise ValueError(
                    f"{self.text} = {shown}{where} is outside the range of the "
                    f"truncated series: |{self.text}| <= {self.bound!r} "
                    f"({self.why})"
                )
            raise ValueError(f"{self.text} = {shown}{where} must be > {self.bound!r} ({self.why})")


class Directions:
    """Vector arguments of which only the direction counts (a point on a sphere given by
    any vector from its centre): ``groups`` the argument positions of each vector,
    ``degrees[j][g]`` the degree of output j in vector g (0 for an angle, -1 for its gradient
    in that vector). Each vector is scaled by a power of two that brings its largest
    component into [0.5, 1) before the kernel sees it, which is exact: neither its squares
    overflow (1e155) nor underflow (1e-170), and each output is scaled back, exactly, by
    2**(degree * exponent)."""

    __slots__ = ("groups", "degrees")

    def __init__(self, groups, degrees):
        self.groups, self.degrees = groups, degrees

    def scale(self, blocks):
        blocks = list(blocks)
        exponents = []
        for group in self.groups:
            largest = np.abs(blocks[group[0]])
            for i in group[1:]:
                largest = np.maximum(largest, np.abs(blocks[i]))
            _, e = np.frexp(largest)
            for i in group:
                blocks[i] = np.ldexp(blocks[i], -e)
            exponents.append(e)
        return blocks, exponents

    def unscale(self, outputs, exponents):
        out = []
        for x, degrees in zip(outputs, self.degrees, strict=True):
            shift = sum(d * e for d, e in zip(degrees, exponents, strict=True) if d)
            out.append(x if isinstance(shift, int) else np.ldexp(x, shift))
        return out


def _lazy(kernel, args, domains, extra, outputs, checks, directions):
    """The dask route of ``evaluate``: one task per block (dask.array.map_blocks), each
    evaluated and checked by ``evaluate`` when computed, so a bad value raises the same
    ValueError at compute time. A bundle gives one lazy array per output. Dask arrays of
    unknown chunk sizes (a boolean selection) are evaluated block by block as they come,
    with the other arguments as scalars."""
    import dask.array as da

    unknown = any(_is_dask(a) and any(math.isnan(s) for s in a.shape) for a in args)
    if unknown:
        lazy = [a for a in args if _is_dask(a)]
        fixed = [i for i, a in enumerate(args) if not _is_dask(a)]
        for i in fixed:
            if args[i].ndim:
                raise ValueError(
                    f"{domains[i].name} (shape {args[i].shape}) cannot be broadcast against "
                    "a dask array of unknown chunk sizes: call compute_chunk_sizes() on the "
                    "dask array first, or pass a scalar"
                )
        if len({a.ndim for a in lazy}) > 1 or len({a.numblocks for a in lazy}) > 1:
            raise ValueError(
                "dask arrays of unknown chunk sizes must have the same blocks: "
                "call compute_chunk_sizes() on them first"
            )
        arrays = lazy
    else:
        _broadcast_shape(args, domains)
        arrays = da.broadcast_arrays(*(a if _is_dask(a) else da.asarray(a) for a in args))
        fixed = []
    meta = np.empty((0,) * arrays[0].ndim, dtype=float)

    def block(*blocks, j=None, block_info=None):
        if fixed:
            blocks = list(blocks)
            for i in fixed:
                blocks.insert(i, args[i])
        try:
            out = evaluate(
                kernel,
                [np.asarray(b, dtype=float) for b in blocks],
                domains,
                extra,
                outputs,
                checks,
                directions,
            )
        except ValueError as err:  # say where the block is in the whole array
            info = (block_info or {}).get(None) or {}
            location = info.get("array-location") or ()
            if location and not any(isinstance(lo, float) and math.isnan(lo) for lo, _ in location):
                where = f"that starts at index {tuple(lo for lo, _ in location)}"
            else:  # chunk sizes unknown: the block's number along each axis
                where = f"number {tuple(info.get('chunk-location', ('?',)))}"
            raise ValueError(f"{err}, in the dask block {where}") from None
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
    shapes = ", ".join(f"{d.name} {a.shape}" for a, d in zip(args, domains, strict=True))
    raise ValueError(f"the array arguments do not broadcast together: {shapes}")


def _check_all(args, domains):
    for a, d in zip(args, domains, strict=True):
        d.check(a)


def _positions(checks, domains):
    """For each check, the positions of its arguments among the call's."""
    names = [d.name for d in domains]
    return [[names.index(n) for n in c.names] for c in checks]


def _holds(blocks, domains, checks, where, directions):
    """Whether a block (contiguous float64 arrays) passes every check; the blocks the kernel
    is to see (scaled, with ``directions``) and their exponents."""
    if not all(d.holds(b) for b, d in zip(blocks, domains, strict=True)):
        return False, blocks, None
    for c, at in zip(checks, where, strict=True):
        if not c.scaled and c.bad([blocks[i] for i in at])[0].any():
            return False, blocks, None
    exponents = None
    if directions is not None:
        blocks, exponents = directions.scale(blocks)
    for c, at in zip(checks, where, strict=True):
        if c.scaled and c.bad([blocks[i] for i in at])[0].any():
            return False, blocks, None
    return True, blocks, exponents


def _fail(args, domains, checks, where, directions, shape):
    """The error a failed block stands for, found over the whole arguments in order: each
    argument's interval, then each check (on contiguous float64 copies, evaluated as the
    blocks were)."""
    _check_all(args, domains)
    whole = [np.array(np.broadcast_to(a, shape), dtype=float, order="C") for a in args]
    for c, at in zip(checks, where, strict=True):
        if not c.scaled:
            c.check([whole[i] for i in at])
    if directions is not None:
        whole, _ = directions.scale(whole)
    for c, at in zip(checks, where, strict=True):
        if c.scaled:
            c.check([whole[i] for i in at])
    raise AssertionError("a block failed a check that the whole arguments pass")


def _contiguous(block):
    """A block as the kernel reads it: contiguous float64 (NumPy's SIMD and scalar loops for
    sin, cos, tan ... differ in the last bit: a value must not depend on the layout or the
    strides of the array it came in). A broadcast constant comes as one element, as a scalar
    argument does."""
    if block.ndim == 1 and block.size > 1 and block.strides[0] == 0:
        block = block[:1]  # a broadcast constant: one element, which the kernel broadcasts
    if block.dtype == np.float64 and block.flags.c_contiguous:
        return block
    return np.ascontiguousarray(block, dtype=float)


def _run(kernel, blocks, extra, outputs, directions, exponents):
    """The kernel on checked blocks, its outputs as float64 arrays of the blocks' length. A
    point whose output is not finite although its arguments are (an intermediate beyond the
    double range: 3e307 times a constant 7, the square of 1e-200, the cosine of 6 x at
    x = 1e308) is evaluated again in extended precision (long double, where the platform
    has one), and that output is its rounding to float64 (an infinity where the value itself
    is beyond the double range, NaN where it has none)."""
    res = kernel(*blocks, *extra)
    res = (res,) if outputs == 1 else res
    size = np.broadcast_shapes(*(b.shape for b in blocks))[0] if blocks else 1
    res = [np.broadcast_to(np.asarray(x, dtype=float), (size,)) for x in res]
    bad = [~np.isfinite(x) for x in res]
    if any(b.any() for b in bad):
        at = np.flatnonzero(np.logical_or.reduce(bad))
        with np.errstate(all="ignore"):
            again = kernel(
                *(np.asarray(b if b.shape[0] == 1 else b[at], dtype=np.longdouble) for b in blocks),
                *extra,
            )
            again = (again,) if outputs == 1 else again
            for j, (b, y) in enumerate(zip(bad, again, strict=True)):
                if b.any():  # a copy: an output may be a view of an argument
                    x = res[j] = np.array(res[j])
                    y = np.broadcast_to(np.asarray(y), at.shape).astype(float)
                    x[at] = np.where(b[at], y, x[at])
    if directions is not None:
        res = directions.unscale(res, exponents)
    return res


def evaluate(kernel, args, domains, extra=(), outputs=1, checks=(), directions=None):
    """``kernel(*blocks, *extra)`` over the broadcast ``args``, checked against ``domains``
    and the ``checks`` (preconditions on several arguments), with the vectors of
    ``directions`` scaled first.

    Arguments of at most BLOCK points are checked whole and evaluated as one flat block;
    larger ones block by block (numpy.nditer: broadcasting without copies of the whole
    arguments, and a float32 argument converted a block at a time), each block checked as it
    is read. Every block reaches the kernel as contiguous float64 arrays, whatever the
    arguments' layout and strides. On a failed block the whole arguments are checked in
    order, so that the error is the one an unblocked check gives. Scalars are evaluated as
    1-element arrays, by the same NumPy loops as arrays: a value does not depend on how it
    was passed. Returns a float for scalar arguments, else an array of the broadcast shape
    (a tuple of them for ``outputs`` > 1)."""
    args = [
        a if isinstance(a, np.ndarray) or _is_dask(a) else np.asarray(a, dtype=float) for a in args
    ]
    if any(_is_dask(a) for a in args):
        return _lazy(kernel, args, domains, extra, outputs, checks, directions)
    shape = _broadcast_shape(args, domains)
    size = math.prod(shape)
    where = _positions(checks, domains)
    if size <= BLOCK:
        _check_all(args, domains)
        flat = [
            _contiguous(a.reshape(-1))
            if a.size == 1
            else np.ascontiguousarray(np.broadcast_to(a, shape), dtype=float).reshape(-1)
            for a in args
        ]
        ok, flat, exponents = _holds(flat, domains, checks, where, directions)
        if not ok:
            _fail(args, domains, checks, where, directions, shape)
        res = _run(kernel, flat, extra, outputs, directions, exponents)
        outs = [np.asarray(x, dtype=float).reshape(shape) for x in res]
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
            casting="same_kind",
        )
        with it:
            for ops in it:
                blocks = [_contiguous(b) for b in ops[:k]]
                ok, blocks, exponents = _holds(blocks, domains, checks, where, directions)
                if not ok:
                    _fail(args, domains, checks, where, directions, shape)
                res = _run(kernel, blocks, extra, outputs, directions, exponents)
                for o, x in zip(ops[k:], res, strict=True):
                    o[...] = x
            outs = list(it.operands[k:])
    return outs[0] if outputs == 1 else tuple(outs)


def independent_of(*names):
    """Decorate a public function that does not depend on the arguments ``names`` although a
    caller might pass them: a call with too many positional arguments, or with one of those
    names as a keyword, is a TypeError that says what the function depends on, and why the
    extra argument is refused. Other calls pass straight through."""

    def wrap(func):
        params = list(inspect.signature(func).parameters.values())
        positional = [p.name for p in params if p.kind is p.POSITIONAL_OR_KEYWORD]
        accepted = {p.name for p in params}
        shown = " or ".join(names)
        plain = inspect.Signature([p.replace(annotation=p.empty) for p in params])

        @functools.wraps(func)
        def call(*args, **kwargs):
            if len(args) > len(positional) or not accepted.issuperset(kwargs):
                count = len(positional)
                took = (
                    f"takes {count} positional argument{'s' if count != 1 else ''} "
                    f"({', '.join(positional)}) but {len(args)} were given"
                )
                if len(args) <= count:
                    extra = sorted(set(kwargs) - accepted)
                    took = f"got an unexpected keyword argument {extra[0]!r}"
                raise TypeError(
                    f"{func.__name__}() {took}: {func.__name__} does not depend on {shown}; "
                    f"call {func.__name__}{plain}"
                )
            return func(*args, **kwargs)

        return call

    return wrap


def integer(name, value, lower, upper=None):
    """A scalar integer in [lower, upper]; ArgumentTypeError for another kind, ValueError
    outside the range."""
    allowed = f">= {lower}" if upper is None else f"from {lower} to {upper}"
    if isinstance(value, (bool, np.bool_, np.timedelta64)) or value is None:
        # numpy.timedelta64 is a numpy integer: a duration is not a count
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
    kind = np.result_type(p, q, c, 1.0)  # float64, or long double when evaluated again in it
    p, q, c = np.broadcast_arrays(*(np.asarray(v, dtype=kind) for v in (p, q, c)))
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
    kind = np.result_type(target, start, 1.0)
    target, start = np.broadcast_arrays(
        np.asarray(target, dtype=kind), np.asarray(start, dtype=kind)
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
            active &= np.abs(step) > 4 * np.finfo(kind).eps * np.abs(t)
    return np.where(target > 0.0, t, 0.0)
