"""The memo of the numerical stage's rewrites and CSE: a hit gives what the step computes, the
key follows the content (not the identity, not the hash seed), and a module emitted with
the memo is the module emitted without it, byte for byte."""

from __future__ import annotations

import subprocess
import sys

import sympy as sp

from derive.numeric import memo
from derive.numeric.program import cse
from derive.numeric.rewrites import numerical_form
from derive.pipeline import cache
from tests.conftest import REPO

x, y = sp.symbols("x y", real=True)


def _store(folder):
    return (lambda k: cache.load("numeric", k, folder),
            lambda k, v: cache.store("numeric", k, v, folder))


def test_the_digest_follows_content_not_identity_and_tells_apart_what_differs():
    a = sp.sqrt(1 + x**2) - 1
    b = sp.sqrt(1 + x**2) - 1  # built again: another object, the same tree
    assert memo.digest(a, "x") == memo.digest(b, "x")
    assert memo.digest(a) != memo.digest(sp.sqrt(1 + y**2) - 1)
    assert memo.digest(a) != memo.digest(sp.sqrt(1 + x**2) - 2)
    # assumptions are part of a symbol
    assert memo.digest(sp.Symbol("x")) != memo.digest(sp.Symbol("x", real=True))
    assert memo.digest((a, "x")) != memo.digest((a, "y"))
    assert memo.digest(frozenset({x, y})) == memo.digest(frozenset({y, x}))


def test_the_digest_is_the_same_under_every_hash_seed():
    code = ("import sympy as sp; from derive.numeric import memo; x = sp.Symbol('x', real=True);"
            "print(memo.digest(sp.exp(x) - 1 + sp.atan2(x, 2) * sp.Rational(1, 3), "
            "frozenset({x}), 'y'))")
    seen = {subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True,
                           text=True, check=True, env={"PYTHONHASHSEED": seed}).stdout
            for seed in ("0", "1", "4242")}
    assert len(seen) == 1


def test_a_hit_is_what_the_step_computes(tmp_path):
    expr = (sp.exp(x) - 1) / (sp.sqrt(1 + x**2 * y**2) - 1) + sp.atan2(y, x)
    alone = numerical_form(expr), cse([expr, expr**2], "x")
    calls = []
    load, store = _store(tmp_path)

    def counted_store(k, v):
        calls.append(k)
        return store(k, v)

    with memo.installed(load, counted_store, "salt"):
        first = numerical_form(expr), cse([expr, expr**2], "x")
        assert len(calls) == 2  # both computed and kept
        second = numerical_form(expr), cse([expr, expr**2], "x")
        assert len(calls) == 2  # both read
    assert first == alone and second == alone
    assert sp.srepr(second[0]) == sp.srepr(alone[0])
    assert second[1].statements == alone[1].statements
    with memo.installed(load, counted_store, "another salt"):
        numerical_form(expr)
    assert len(calls) == 3  # another salt: another key


def test_a_wrong_shape_in_the_store_is_computed_again(tmp_path):
    load, store = _store(tmp_path)
    kept = {}
    with memo.installed(lambda k: kept.get(k), lambda k, v: kept.__setitem__(k, v), "s"):
        program = cse([x + sp.sin(x + y)], "x")
        (key,) = kept
        kept[key] = ("not", "a program")
        assert cse([x + sp.sin(x + y)], "x") == program


def test_a_module_emitted_with_the_memo_is_byte_identical(registry, tmp_path):
    from derive.emit.python import emitter
    from derive.emit.staging import Staging
    from derive.pipeline.run import _math

    def emitted():
        staging = Staging()
        emitter.emit_topic(registry, "energy", staging, math=_math())
        return staging.files

    plain = emitted()
    load, store = _store(tmp_path)
    with memo.installed(load, store, "s"):
        cold = emitted()
        warm = emitted()
    assert cold == plain and warm == plain
    assert list((tmp_path / "numeric").iterdir())  # it did keep the steps
