"""A memo of the numerical stage's two costly pure steps, the rewrites and the CSE, keyed by
the content of what they are given.

A kernel built again from the same expression (the same variant in another scene, another
run, another process) then reads both results instead of computing them: they are most of a
kernel's cost, and every scene's kernels are built from variants other scenes share. Each
step is a pure function of its arguments, so a hit is what the step would compute.

The pipeline installs the store (:func:`installed`) for a run that uses the derivation cache;
without one (the default: a test, a ``--no-cache`` run) every step is computed. The key is
the step's name, the caller's salt (the digest of the stage's own source), SymPy's version
and a digest of the arguments that follows the expression's DAG (each shared subexpression
digested once), so it costs a fraction of the step.
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
from collections.abc import Callable, Iterator

import sympy as sp

#: (load, store): load(key) -> value or None; store(key, value); None when no store is in use
_STORE: tuple[Callable, Callable] | None = None
_SALT = ""


@contextlib.contextmanager
def installed(load: Callable[[str], object], store: Callable[[str, object], object],
              salt: str) -> Iterator[None]:
    """Within the block (and in the processes it forks), the steps read and fill the store."""
    global _STORE, _SALT
    before = _STORE, _SALT
    _STORE, _SALT = (load, store), salt
    try:
        yield
    finally:
        _STORE, _SALT = before


def digest(*parts) -> str:
    """A digest of SymPy expressions and the plain data around them (tuples, lists, sets,
    numbers, strings), by content: equal trees give equal digests in every process, whatever
    the hash seed. A shared subexpression is digested once (the walk remembers nodes by
    identity while it runs)."""
    memo: dict[int, bytes] = {}
    return _digest(parts, memo).hex()


def _digest(e, memo: dict[int, bytes]) -> bytes:
    found = memo.get(id(e))
    if found is not None:
        return found
    kind = type(e)
    tag = f"{kind.__module__}.{kind.__qualname__}".encode()
    if isinstance(e, sp.Basic):
        if e.args:
            body = b"".join(_digest(a, memo) for a in e.args)
            # an undefined function's class is named by the function
            out = _sha(b"F", tag, kind.__name__.encode(), body)
        else:
            out = _sha(b"A", tag, sp.srepr(e).encode())
    elif isinstance(e, (tuple, list)):
        out = _sha(b"T", tag, *(_digest(x, memo) for x in e))
    elif isinstance(e, (set, frozenset)):
        out = _sha(b"S", tag, *sorted(_digest(x, memo) for x in e))
    elif e is None or isinstance(e, (bool, int, float, str)):
        out = _sha(b"R", tag, repr(e).encode())
    else:
        raise TypeError(f"cannot digest a {kind.__name__}")
    memo[id(e)] = out
    return out


def _sha(*chunks: bytes) -> bytes:
    h = hashlib.sha256()
    for chunk in chunks:
        h.update(len(chunk).to_bytes(8, "little"))
        h.update(chunk)
    return h.digest()


def memoised(step: str, encode: Callable = lambda v: v, decode: Callable = lambda v: v,
             valid: Callable[[object], bool] = lambda v: True):
    """The step, read from the installed store when it holds the result for these arguments,
    else computed and stored. ``encode`` turns a result into what the store keeps, ``decode``
    back, and ``valid`` says whether a loaded value has the result's shape (anything else is
    computed again)."""
    def wrap(fn):
        @functools.wraps(fn)
        def run(*args, **kwargs):
            if _STORE is None:
                return fn(*args, **kwargs)
            load, store = _STORE
            given = digest(args, tuple(sorted(kwargs.items())))
            key = hashlib.sha256(
                "\0".join((step, _SALT, sp.__version__, given)).encode()).hexdigest()
            kept = load(key)
            if kept is not None and valid(kept):
                return decode(kept)
            value = fn(*args, **kwargs)
            try:
                store(key, encode(value))
            except TypeError:  # a class the store cannot keep: the result is not kept
                pass
            return value
        run.computed = fn  # the step itself, never memoised
        return run
    return wrap
