"""The content cache holds data, not code: every entry round-trips exactly, and a corrupt,
foreign, tampered or hostile entry is a miss that never runs anything."""

from __future__ import annotations

import hashlib
import json
import pickle

import pytest
import sympy as sp
from sympy.core.function import AppliedUndef

from derive.core.registry import variant_specs
from derive.pipeline import cache, entries
from derive.pipeline import run as pipeline
from derive.pipeline import scene as scenes


def _identical(a, b, seen: set) -> bool:
    """a and b the same tree, atom for atom as srepr prints them (Float precision, symbol
    assumptions), each distinct pair of subtrees compared once: the moduli are DAGs whose
    srepr, written out as a tree, takes a minute."""
    key = (id(a), id(b))
    if key in seen:
        return True
    if type(a) is not type(b) or len(a.args) != len(b.args):
        return False
    if not a.args:
        same = sp.srepr(a) == sp.srepr(b)
    elif isinstance(a, AppliedUndef):
        same = a.func.__name__ == b.func.__name__ and all(
            _identical(x, y, seen) for x, y in zip(a.args, b.args, strict=True))
    else:
        same = all(_identical(x, y, seen) for x, y in zip(a.args, b.args, strict=True))
    if same:
        seen.add(key)
    return same


def test_every_variant_and_the_comparisons_round_trip_exactly(registry):
    for family in registry.families.values():
        for variant in family.variants:
            back = entries.loads(entries.dumps(variant))
            assert back.fixed == variant.fixed
            assert _identical(back.expr, variant.expr, set()), (family.name, variant.fixed)
            if variant.display is None:
                assert back.display is None
            else:
                assert _identical(back.display, variant.display, set())


class _Hostile:
    """Unpickling this would create a file: the cache must never unpickle."""

    def __init__(self, path):
        self.path = str(path)

    def __reduce__(self):
        return (open, (self.path, "w"))


def _entry_with(payload: str) -> bytes:
    digest = hashlib.sha256(payload.encode()).hexdigest()
    return json.dumps({"format": entries.FORMAT, "sha256": digest,
                       "payload": payload}).encode()


@pytest.mark.parametrize("kind", ["protocol byte 200", "a pickled 42", "a hostile pickle",
                                  "not JSON", "foreign JSON", "tampered payload",
                                  "unknown class", "malformed tree", "a forward reference"])
def test_a_bad_cache_entry_is_a_miss_and_runs_nothing(tmp_path, monkeypatch, kind):
    monkeypatch.setenv("VMELASTIC_CACHE", str(tmp_path / "cache"))
    marker = tmp_path / "executed"
    scene = scenes.load("fig2b")
    decl, kwargs, _ = next(iter(variant_specs(["perimeter"], scene.selection())))
    good = entries.dumps(sp.Integer(1))
    data = {
        "protocol byte 200": b"\x80\xc8" + b"\x00" * 20,
        "a pickled 42": pickle.dumps(42),
        "a hostile pickle": pickle.dumps(_Hostile(marker)),
        "not JSON": b"\xff\xfe not json",
        "foreign JSON": b'{"hello": "world"}',
        "tampered payload": good.replace(b"Integer", b"Integex"),
        "unknown class": _entry_with('{"sympy": [["Symbol", "ls", []], ["Popen", [0]]]}'),
        "malformed tree": _entry_with('{"sympy": [["Add", 7]]}'),
        "a forward reference": _entry_with('{"sympy": [["Add", [1, 1]], ["Integer", "2"]]}'),
    }[kind]
    folder = tmp_path / "cache" / "variant"
    folder.mkdir(parents=True)
    (folder / f"{cache.variant_key(decl, kwargs)}{cache.SUFFIX}").write_bytes(data)
    assert cache.load("variant", cache.variant_key(decl, kwargs)) is None
    staged = pipeline.render(scene, use_cache=True, jobs=1)
    assert not marker.exists()
    assert "generated/vmelastic/geometry.py" in staged.files


def test_an_entry_cannot_name_a_class_outside_the_whitelist():
    with pytest.raises(entries.EntryError):
        entries.decode({"sympy": [["Singleton", "__class__"]]})
    with pytest.raises(TypeError):
        entries.encode(object())


def test_a_shared_subexpression_is_stored_once():
    # derived expressions are DAGs (the ground-state size occurs many times in a modulus);
    # the entry grows with the distinct subtrees, not with the tree written out
    x = sp.Symbol("x", positive=True)
    inner = sp.sqrt(x + 1) + sp.sin(x) ** 3
    nested = inner
    for k in range(1, 40):
        nested = nested * inner + k
    data = entries.dumps(nested)
    assert len(data) < 20_000
    assert entries.loads(data) == nested


def test_the_errata_key_covers_every_comparison_module_and_the_references():
    closure = set(cache.module_closure("derive.paper"))
    assert {"derive.paper.flat", "derive.paper.curved", "derive.paper.printed",
            "reference.polygon"} <= closure
