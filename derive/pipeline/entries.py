"""Cache entries as data that cannot run code: JSON, decoded against a whitelist.

Unpickling a file executes whatever its author chose; the cache folder can be set by an
environment variable, so its entries are untrusted input. An entry here is JSON with an
HMAC-SHA256 of its payload under this user's key (:mod:`derive.pipeline.signing`: a file
outside the repository and the cache, readable by its owner alone), so that only this
user's derive can have written it: a digest anyone can compute proves integrity, not origin,
and a rendered file taken from a forged entry would be committed into the package. Decoding
rebuilds only:

* JSON's own values, tuples, dicts and ``mpmath.mpf`` numbers;
* SymPy expressions, node by node, from classes that SymPy itself exports (and this
  package's numerical forms), with ``cls(*args)`` (SymPy's invariant
  ``expr.func(*expr.args) == expr``); symbols with their assumptions, numbers exactly
  (Float by its binary mantissa and exponent), undefined functions by name;
* the dataclass records the cache holds (variants, staged files, comparisons), by a fixed map.

Anything else (an unknown class, a malformed tree, a signature that does not match) raises
:class:`EntryError`, which the cache treats as a miss (and reports, for an entry of this
format that this user's key did not sign: :class:`UnsignedEntry`).
"""

from __future__ import annotations

import dataclasses
import hmac
import json
from functools import cache

import mpmath
import sympy as sp
from sympy.core.function import AppliedUndef

from ..core import forms
from ..core.ir import Variant
from ..emit.staging import Staging
from . import signing

FORMAT = "vmelastic-cache-4"  # 2: expressions as node tables (DAGs); 3: signed; 4: reads


class EntryError(ValueError):
    """A cache entry that is not a well-formed, untampered entry of this format."""


class UnsignedEntry(EntryError):
    """An entry of this format whose signature is not this user's: written by hand, by
    another user, or with another key."""


@cache
def _sympy_classes() -> dict[str, type]:
    out = {}
    for name in dir(sp):
        obj = getattr(sp, name)
        if isinstance(obj, type) and issubclass(obj, sp.Basic):
            out[obj.__name__] = obj
    from sympy.core import numbers, relational
    from sympy.functions.elementary import piecewise
    from sympy.logic import boolalg

    for module in (numbers, relational, piecewise, boolalg):
        for name in dir(module):
            obj = getattr(module, name)
            if isinstance(obj, type) and issubclass(obj, sp.Basic):
                out.setdefault(obj.__name__, obj)
    from sympy.codegen import cfunctions

    from ..numeric import program, rewrites

    for form in (forms.PositiveCubicRoot, forms.ConvexRoot, rewrites.Hypot, rewrites.Atan2,
                 rewrites.Reciprocal, program.SharedCall, cfunctions.expm1, cfunctions.log1p):
        out[form.__name__] = form
    return out


def _records() -> dict[str, type]:
    from ..paper.compare import Comparison

    return {"Variant": Variant, "Staging": Staging, "Comparison": Comparison}


def encode(obj):
    """A JSON-able tree for ``obj`` (see the module docstring for what may be encoded)."""
    if obj is None or isinstance(obj, (bool, str)):
        return obj
    if isinstance(obj, int):
        return {"int": str(obj)}
    if isinstance(obj, float):
        return {"float": obj.hex()}
    if isinstance(obj, mpmath.mpf):
        sign, man, exp, bc = obj._mpf_
        return {"mpf": [sign, str(man), exp, bc]}
    if isinstance(obj, (list, tuple)):
        return {"tuple" if isinstance(obj, tuple) else "list": [encode(x) for x in obj]}
    if isinstance(obj, set):
        return {"set": sorted((encode(x) for x in obj), key=json.dumps)}
    if isinstance(obj, dict):
        return {"dict": [[encode(k), encode(v)] for k, v in obj.items()]}
    if isinstance(obj, sp.Basic):
        return {"sympy": _encode_sympy(obj)}
    if dataclasses.is_dataclass(obj) and type(obj).__name__ in _records():
        fields = {f.name: encode(getattr(obj, f.name)) for f in dataclasses.fields(obj)}
        return {"record": type(obj).__name__, "fields": fields}
    raise TypeError(f"cannot store a {type(obj).__name__} in the cache")


def _encode_sympy(e: sp.Basic) -> list:
    """The expression as a node table, each distinct subtree once (a derived expression is a
    DAG: the ground-state size may occur hundreds of times in one modulus), children before
    parents, the root last. A node is a leaf ([Symbol, name, assumptions], [Integer, p],
    [Rational, p, q], [Float, ...], [Singleton, name]) or [class, [child indices]]."""
    nodes: list = []
    index: dict[int, int] = {}
    keep: list = []  # the visited objects stay alive, so their ids stay unique

    def visit(x: sp.Basic) -> int:
        found = index.get(id(x))
        if found is not None:
            return found
        node = _leaf(x)
        if node is None:
            children = [visit(a) for a in x.args]
            if isinstance(x, AppliedUndef):
                node = ["Undefined", type(x).__name__, children]
            else:
                name = type(x).__name__
                if _sympy_classes().get(name) is not type(x):
                    raise TypeError(f"cannot store the SymPy class {name} in the cache")
                node = [name, children]
        keep.append(x)
        index[id(x)] = len(nodes)
        nodes.append(node)
        return index[id(x)]

    visit(e)
    return nodes


def _leaf(e: sp.Basic) -> list | None:
    if isinstance(e, sp.Symbol):
        assumptions = {k: v for k, v in e._assumptions_orig.items() if v is not None}
        return ["Symbol", e.name, list(assumptions.items())]  # in their original order
    if isinstance(e, sp.Integer):
        return ["Integer", str(e.p)]
    if isinstance(e, sp.Rational):
        return ["Rational", str(e.p), str(e.q)]
    if isinstance(e, sp.Float):
        sign, man, exp, bc = e._mpf_
        return ["Float", sign, str(man), exp, bc, e._prec]
    if not e.args and not isinstance(e, AppliedUndef):
        name = type(e).__name__
        if _sympy_classes().get(name) is not type(e):
            raise TypeError(f"cannot store the SymPy class {name} in the cache")
        return ["Singleton", name]
    return None


def decode(tree):
    """The object ``encode`` made; EntryError for anything it would not have made."""
    try:
        return _decode(tree)
    except EntryError:
        raise
    except (TypeError, ValueError, KeyError, IndexError, AttributeError, RecursionError) as err:
        raise EntryError(f"malformed cache entry: {err}") from None


def _decode(tree):
    if tree is None or isinstance(tree, (bool, str)):
        return tree
    if not isinstance(tree, dict) or len(tree) not in (1, 2):
        raise EntryError(f"unexpected node {str(tree)[:60]!r}")
    (kind, value), *rest = tree.items()
    if kind == "int":
        return int(value)
    if kind == "float":
        return float.fromhex(value)
    if kind == "mpf":
        sign, man, exp, bc = value
        return mpmath.mp.make_mpf((int(sign), int(man), int(exp), int(bc)))  # exact
    if kind in ("tuple", "list"):
        items = [_decode(x) for x in value]
        return tuple(items) if kind == "tuple" else items
    if kind == "set":
        return {_decode(x) for x in value}
    if kind == "dict":
        return {_decode(k): _decode(v) for k, v in value}
    if kind == "sympy":
        return _decode_sympy(value)
    if kind == "record":
        cls = _records()[value]
        fields = {f.name for f in dataclasses.fields(cls)}
        given = rest[0][1] if rest and rest[0][0] == "fields" else None
        if not isinstance(given, dict) or set(given) - fields:
            raise EntryError(f"malformed {value} record")
        return cls(**{k: _decode(v) for k, v in given.items()})
    raise EntryError(f"unknown node kind {kind!r}")


def _decode_sympy(nodes):
    """The expression of a node table (see _encode_sympy); every child index must point to
    an earlier node."""
    if not isinstance(nodes, list) or not nodes:
        raise EntryError("malformed expression table")
    built: list = []
    for node in nodes:
        built.append(_decode_node(node, built))
    return built[-1]


def _children(ids, built) -> list:
    if not isinstance(ids, list) or not all(isinstance(k, int) and 0 <= k < len(built)
                                            for k in ids):
        raise EntryError("malformed expression table: a child that is not an earlier node")
    return [built[k] for k in ids]


#: classes rebuilt with evaluate=False (Min and Max compare and factor their arguments)
_AS_STORED = (sp.Pow, sp.Function, sp.Min, sp.Max)


def _decode_node(node, built):
    if not isinstance(node, list) or not node or not isinstance(node[0], str):
        raise EntryError(f"malformed expression node {str(node)[:60]!r}")
    head = node[0]
    if head == "Symbol":
        _, name, assumptions = node
        return sp.Symbol(str(name), **{str(k): bool(v) for k, v in assumptions})
    if head == "Integer":
        return sp.Integer(int(node[1]))
    if head == "Rational":
        return sp.Rational(int(node[1]), int(node[2]))
    if head == "Float":
        _, sign, man, exp, bc, prec = node
        return sp.Float._new((int(sign), int(man), int(exp), int(bc)), int(prec))
    if head == "Undefined":
        return sp.Function(str(node[1]))(*_children(node[2], built))
    if head == "Singleton":
        if node[1] not in _sympy_classes():
            raise EntryError(f"unknown SymPy class {node[1]!r}")
        return getattr(sp.S, node[1])
    cls = _sympy_classes().get(head)
    if cls is None:
        raise EntryError(f"unknown SymPy class {head!r}")
    children = _children(node[1], built)
    # the stored node was canonical when it was encoded: a sum, product or power is rebuilt
    # as it stood, without evaluating it again (evaluation, and the assumptions it queries,
    # took most of the time a registry took to load; it could also only change the node)
    if cls is sp.Add or cls is sp.Mul:
        return cls._from_args(children)
    if issubclass(cls, _AS_STORED):
        return cls(*children, evaluate=False)
    return cls(*children)


def dumps(obj, key: bytes | None = None) -> bytes:
    """The entry's bytes: format, signature of the payload (this user's key unless given),
    payload."""
    payload = json.dumps(encode(obj), separators=(",", ":"), sort_keys=False)
    return sign(payload, key)


def sign(payload: str, key: bytes | None = None) -> bytes:
    """An entry holding ``payload`` (already encoded), signed."""
    mac = hmac.new(key or signing.key(), payload.encode(), "sha256").hexdigest()
    return json.dumps({"format": FORMAT, "hmac": mac, "payload": payload}).encode()


def loads(data: bytes, key: bytes | None = None):
    """The object of an entry; EntryError if it is malformed, UnsignedEntry if this user's
    key (or ``key``) did not sign it."""
    try:
        outer = json.loads(data.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as err:
        raise EntryError(f"not a cache entry: {err}") from None
    if not isinstance(outer, dict) or outer.get("format") != FORMAT:
        raise EntryError("not a cache entry of this format")
    payload, mac = outer.get("payload"), outer.get("hmac")
    if not isinstance(payload, str):
        raise EntryError("malformed cache entry: no payload")
    want = hmac.new(key or signing.key(), payload.encode(), "sha256").hexdigest()
    if not isinstance(mac, str) or not hmac.compare_digest(mac, want):
        raise UnsignedEntry("its signature is not this user's (written by hand, by another "
                            "user or with another key)")
    try:
        tree = json.loads(payload)
    except json.JSONDecodeError as err:
        raise EntryError(f"malformed cache entry: {err}") from None
    return decode(tree)
