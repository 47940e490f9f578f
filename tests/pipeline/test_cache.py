"""The content cache holds data, not code: every entry round-trips exactly, and a corrupt,
foreign, tampered or hostile entry is a miss that never runs anything."""

from __future__ import annotations

import hashlib
import json
import pickle
from pathlib import Path

import pytest
import sympy as sp
from sympy.core.function import AppliedUndef

from derive.core.registry import variant_specs
from derive.pipeline import cache, entries
from derive.pipeline import run as pipeline
from derive.pipeline import scene as scenes
from tests.conftest import REPO, cache_with_shared_variants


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
    """A signed entry holding ``payload`` (as this user's derive signs): the decoder alone
    must refuse what it holds."""
    return entries.sign(payload)


def _forged(value) -> bytes:
    """An entry as anyone can write it: this format, a valid SHA-256 of the payload, and no
    key (a digest proves integrity, not origin)."""
    payload = json.dumps(entries.encode(value), separators=(",", ":"))
    return json.dumps({"format": entries.FORMAT, "sha256": hashlib.sha256(
        payload.encode()).hexdigest(), "payload": payload}).encode()


@pytest.mark.parametrize("kind", ["protocol byte 200", "a pickled 42", "a hostile pickle",
                                  "not JSON", "foreign JSON", "tampered payload",
                                  "a forged digest", "unknown class", "malformed tree",
                                  "a forward reference"])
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
        "a forged digest": _forged(sp.Integer(1)),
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


def _outputs_entry(folder) -> Path:
    found = sorted((folder / "outputs").glob(f"*{cache.SUFFIX}"))
    assert len(found) == 1, found
    return found[0]


def test_an_outputs_entry_written_by_hand_is_refused_and_the_scene_rendered_again(
        tmp_path, monkeypatch, capsys):
    """A hand-made entry with a valid digest whose files reach outside --out or plant code
    in the package: refused with one line, the scene rendered and committed afresh."""
    folder = cache_with_shared_variants(tmp_path / "cache")
    monkeypatch.setenv("VMELASTIC_CACHE", str(folder))
    scene = scenes.load("fig2b")
    out = tmp_path / "out"
    pipeline.run(scene, out, quiet=True, jobs=1)
    entry = _outputs_entry(folder)
    staged = entries.loads(entry.read_bytes())
    init = "generated/vmelastic/__init__.py"
    clean = staged.files[init]
    staged.files[init] = clean + "open(__file__ + '.planted', 'w').close()\n"
    staged.files["../escaped.txt"] = "% written by `make derive`\n"
    staged.files[str(tmp_path / "absolute.txt")] = "% written by `make derive`\n"
    entry.write_bytes(_forged(staged))
    (out / init).unlink()  # so that the run has something to write
    capsys.readouterr()
    pipeline.run(scene, out, quiet=True, jobs=1)
    warned = capsys.readouterr().err.strip().splitlines()
    assert len(warned) == 1 and "ignored the cache entry" in warned[0], warned
    assert (out / init).read_text() == clean
    assert not (tmp_path / "escaped.txt").exists() and not (tmp_path / "absolute.txt").exists()
    # and the entry is this user's again
    assert entries.loads(_outputs_entry(folder).read_bytes()).files[init] == clean


@pytest.mark.parametrize("bad", ["../escaped.txt", "/tmp/absolute.txt", "generated/../../x",
                                 "elsewhere/x.py", "ERRATA.md/x"])
def test_a_staged_path_outside_the_outputs_is_never_written(tmp_path, bad):
    from derive.emit.staging import MARKER, Staging
    from derive.pipeline import destination

    staging = Staging()
    staging.files = {"tex/a.tex": f"% {MARKER}\n", bad: f"% {MARKER}\n"}
    out = tmp_path / "out"
    out.mkdir()
    with pytest.raises(destination.DestinationError, match="refusing"):
        destination.confine(staging, out)
    if ".." in bad or bad.startswith("/"):
        with pytest.raises(ValueError):
            staging.commit(out)
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["out"]


def test_a_symbolic_link_below_the_output_root_does_not_lead_a_commit_outside(tmp_path):
    from derive.emit.staging import MARKER, Staging

    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    out = tmp_path / "out"
    out.mkdir()
    (out / "tex").symlink_to(elsewhere)
    staging = Staging()
    staging.add("tex/a.tex", f"% {MARKER}\n")
    with pytest.raises(ValueError, match="outside"):
        staging.commit(out)
    assert list(elsewhere.iterdir()) == []


def test_the_signing_key_is_private_and_outside_the_repository_and_the_cache(tmp_path,
                                                                              monkeypatch):
    from derive.pipeline import signing

    monkeypatch.setenv("VMELASTIC_CACHE_KEY", str(tmp_path / "config" / "cache-key"))
    signing._user_key.cache_clear()
    try:
        key = signing.key()
        path = tmp_path / "config" / "cache-key"
        assert len(key) == signing.KEY_BYTES and path.stat().st_mode & 0o777 == 0o600
        assert entries.loads(entries.dumps(sp.Integer(3))) == 3
        path.chmod(0o644)
        signing._user_key.cache_clear()
        with pytest.raises(signing.KeyFileError, match="not a private file"):
            signing.key()
        with pytest.raises(signing.KeyFileError, match="the repository"):
            signing.check_location(REPO / "key", tmp_path / "cache")
        with pytest.raises(signing.KeyFileError, match="the cache folder"):
            signing.check_location(tmp_path / "cache" / "key", tmp_path / "cache")
    finally:
        signing._user_key.cache_clear()


def test_the_rendered_files_are_cached_only_once_committed(tmp_path, monkeypatch):
    """A run that fails at its commit (a path the locale cannot encode, a full disk) leaves
    no rendered entry: the next run renders and commits afresh instead of failing on it."""
    from derive.emit.staging import Staging

    folder = cache_with_shared_variants(tmp_path / "cache")
    monkeypatch.setenv("VMELASTIC_CACHE", str(folder))

    def fail(self, root):
        raise UnicodeEncodeError("ascii", "\u00e9", 0, 1, "ordinal not in range(128)")

    monkeypatch.setattr(Staging, "commit", fail)
    with pytest.raises(UnicodeEncodeError):
        pipeline.run(scenes.load("fig2b"), tmp_path / "out", quiet=True, jobs=1)
    assert not (folder / "outputs").exists() or not list((folder / "outputs").iterdir())
    monkeypatch.undo()
    monkeypatch.setenv("VMELASTIC_CACHE", str(folder))
    pipeline.run(scenes.load("fig2b"), tmp_path / "out", quiet=True, jobs=1)
    _outputs_entry(folder)


def test_two_scenes_with_the_same_content_each_get_their_own_name(tmp_path, monkeypatch):
    monkeypatch.setenv("VMELASTIC_CACHE", str(cache_with_shared_variants(tmp_path / "cache")))
    text = (REPO / "derive" / "scenes" / "fig2b.toml").read_text()
    for name in ("first", "second"):
        (tmp_path / f"{name}.toml").write_text(text)
        pipeline.run(scenes.load(str(tmp_path / f"{name}.toml")), tmp_path / name,
                     quiet=True, jobs=1)
        demo = (tmp_path / name / "tex" / "demo.tex").read_text()
        assert f"scene \\texttt{{{name}}}" in demo, demo[:600]


def test_a_cache_write_that_fails_is_a_warning_and_the_run_goes_on(tmp_path, monkeypatch,
                                                                    capsys):
    import errno
    import os

    folder = cache_with_shared_variants(tmp_path / "cache")
    monkeypatch.setenv("VMELASTIC_CACHE", str(folder))
    real = os.fdopen

    def too_large(fd, *args, **kwargs):
        os.close(fd)
        raise OSError(errno.EFBIG, "File too large")

    monkeypatch.setattr(cache.os, "fdopen", too_large)
    capsys.readouterr()
    pipeline.run(scenes.load("fig2b"), tmp_path / "out", quiet=True, jobs=1)
    monkeypatch.setattr(cache.os, "fdopen", real)
    warned = capsys.readouterr().err.strip().splitlines()
    assert len(warned) == 1 and "File too large" in warned[0], warned
    assert (tmp_path / "out" / "generated" / "vmelastic" / "__init__.py").is_file()
    assert not list(folder.rglob("*.tmp"))
