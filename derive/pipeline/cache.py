"""Content-addressed cache of derived variants and of rendered outputs.

Builders are pure functions of their explicit arguments, so a variant's key hashes only the
SymPy version, the quantity's name, the builder's arguments (``n = 6``, ``order = 2``), the
source of the physics module that declares it and of every module that one imports (found
from the import statements), and the same digest of each quantity it depends on. Changing one
topic's source therefore invalidates that topic and what depends on it, nothing else, and a
variant is shared by every scene that asks for it. The rendered outputs of a scene are keyed
by all its variant keys plus the emitters' sources and templates, so a re-run with nothing
changed does no SymPy work at all.

The cache lives in ``.cache/derive`` (override with ``VMELASTIC_CACHE``); ``--no-cache``
bypasses it. Entries are JSON decoded against a whitelist, signed with this user's key
(:mod:`derive.pipeline.entries`, :mod:`derive.pipeline.signing`): loading one cannot run
code, and a corrupt, foreign or tampered entry is a miss (one this user's key did not sign is
also reported, once). Entries are written atomically; one that cannot be written (a full
disk, a file-size limit) is reported, once, and the run goes on without it.
"""

from __future__ import annotations

import ast
import hashlib
import json
import os
import sys
import tempfile
from functools import cache
from pathlib import Path

import sympy

from ..core.ir import Variant
from ..core.registry import VariantStore
from . import entries, signing

ROOT = Path(__file__).resolve().parent.parent.parent  # the repository
DEFAULT_DIR = ROOT / ".cache" / "derive"
#: the packages whose sources a derivation may depend on
TRACKED = ("derive", "reference")


class CacheFolderError(OSError):
    """A cache folder a run cannot use: names it and the problem."""


def cache_dir() -> Path:
    given = os.environ.get("VMELASTIC_CACHE")
    return DEFAULT_DIR if given is None else Path(given)


def check_folder() -> Path:
    """The cache folder, created if need be, or CacheFolderError saying in one line why it
    cannot serve (before any work: a run must not fail for it after deriving)."""
    given = os.environ.get("VMELASTIC_CACHE")
    name = f"VMELASTIC_CACHE={given!r}" if given is not None else f"the cache {DEFAULT_DIR}"
    if given is not None and given.strip() == "":
        raise CacheFolderError("VMELASTIC_CACHE is empty: name a folder, or unset it for "
                               f"the default {DEFAULT_DIR} (--no-cache: no cache at all)")
    folder = cache_dir()
    try:
        resolved = folder.resolve()
    except (OSError, RuntimeError) as err:  # a symlink loop
        raise CacheFolderError(f"{name}: cannot be resolved ({err})") from None
    if resolved.exists() and not resolved.is_dir():
        raise CacheFolderError(f"{name}: is not a folder")
    try:
        resolved.mkdir(parents=True, exist_ok=True)
        probe = tempfile.TemporaryFile(dir=resolved)
        probe.close()
    except OSError as err:
        raise CacheFolderError(f"{name}: cannot be used as the cache folder "
                               f"({err.strerror or err}); choose another or use --no-cache") \
            from None
    try:
        signing.check_location(signing.key_path(), resolved)
        signing.key()
    except signing.KeyFileError as err:
        raise CacheFolderError(str(err)) from None
    return folder


#: what has been reported already in this process (each problem once)
_REPORTED: set[str] = set()


def _warn(what: str, message: str) -> None:
    if what not in _REPORTED:
        _REPORTED.add(what)
        print(f"python -m derive: warning: {message}", file=sys.stderr, flush=True)


def _module_path(name: str) -> Path:
    path = ROOT.joinpath(*name.split("."))  # derive.x.y -> derive/x/y
    return path / "__init__.py" if path.is_dir() else path.with_suffix(".py")


@cache
def _imports(name: str) -> tuple[str, ...]:
    """derive modules that ``name`` imports (relative or absolute)."""
    path = _module_path(name)
    tree = ast.parse(path.read_text(encoding="utf-8"))
    package = name.rsplit(".", 1)[0] if not path.name == "__init__.py" else name
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            if mod.split(".")[0] not in TRACKED:
                continue
            for alias in node.names:
                candidate = f"{mod}.{alias.name}"
                found.add(candidate if _module_path(candidate).exists() else mod)
        elif isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name.split(".")[0] in TRACKED)
    return tuple(sorted(m for m in found if _module_path(m).exists()))


@cache
def module_closure(name: str) -> tuple[str, ...]:
    seen: set[str] = set()
    stack = [name]
    while stack:
        mod = stack.pop()
        if mod in seen:
            continue
        seen.add(mod)
        stack.extend(_imports(mod))
    return tuple(sorted(seen))


@cache
def source_digest(modules: tuple[str, ...]) -> str:
    h = hashlib.sha256()
    for mod in modules:
        h.update(mod.encode())
        h.update(_module_path(mod).read_bytes())
    return h.hexdigest()


def tree_digest(folder: Path) -> str:
    """Every file below ``folder`` (sources and templates), by relative path and content."""
    h = hashlib.sha256()
    for path in sorted(folder.rglob("*")):
        if path.is_file() and "__pycache__" not in path.parts:
            h.update(path.relative_to(folder).as_posix().encode())
            h.update(path.read_bytes())
    return h.hexdigest()


def key(*parts) -> str:
    blob = json.dumps([sympy.__version__, *parts], sort_keys=True, default=str)
    return hashlib.sha256(blob.encode()).hexdigest()[:32]


@cache
def declaration_digest(name: str) -> str:
    """The sources a quantity's builder may read: its module's closure and, recursively, the
    same for every quantity it depends on."""
    from ..core.registry import declarations

    decl = declarations()[name]
    return key("declaration", name, source_digest(module_closure(decl.module)),
               [declaration_digest(dep) for dep in decl.depends])


def variant_key(decl, kwargs: dict) -> str:
    return key("variant", decl.name, sorted((k, str(v)) for k, v in kwargs.items()),
               declaration_digest(decl.name))


SUFFIX = ".json"


def has(kind: str, digest: str, folder: Path | None = None) -> bool:
    """Whether the cache holds an entry of this format for ``digest`` (its head alone is
    read: an entry of an older format is derived again by the workers, not by this
    process one variant at a time; the signature is checked when it is loaded)."""
    path = (folder or cache_dir()) / kind / f"{digest}{SUFFIX}"
    try:
        with open(path, "rb") as fh:
            head = fh.read(64)
    except OSError:
        return False
    return f'"format": "{entries.FORMAT}"'.encode() in head


def load(kind: str, digest: str, folder: Path | None = None):
    """The entry, or None when it is missing or is not a well-formed entry (never raises)."""
    path = (folder or cache_dir()) / kind / f"{digest}{SUFFIX}"
    try:
        return entries.loads(path.read_bytes())
    except entries.UnsignedEntry as err:
        _warn(str(path), f"ignored the cache entry {path}: {err}; deriving it again")
        return None
    except (OSError, entries.EntryError):
        return None


def store(kind: str, digest: str, value, folder: Path | None = None) -> bool:
    """Write the entry (atomically); False, with a warning the first time, if it cannot be
    written: the cache is an aid, and a run that has its results does not fail for it."""
    data = entries.dumps(value)
    folder = (folder or cache_dir()) / kind
    tmp = None
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=folder, suffix=".tmp")
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, folder / f"{digest}{SUFFIX}")
    except OSError as err:
        if tmp is not None:
            Path(tmp).unlink(missing_ok=True)
        _warn("store", f"could not write to the cache {folder.parent} "
              f"({err.strerror or err}); going on without caching")
        return False
    except BaseException:
        if tmp is not None:
            Path(tmp).unlink(missing_ok=True)
        raise
    return True


class Store(VariantStore):
    """Built variants in the cache folder (default: :func:`cache_dir`): the one owner of a
    variant's key (:func:`variant_key`, computed once per variant and kept) and of its entry.
    The registry asks it once per variant (:meth:`fetch`); the run and the scheduler ask it
    for the same keys (:meth:`key`, :meth:`holds`). Forked workers inherit the keys."""

    def __init__(self, folder: Path | None = None):
        self.folder = folder
        self._keys: dict[tuple, str] = {}

    def key(self, decl, kwargs: dict) -> str:
        found = self._keys.get(ident := (decl.name, tuple(sorted(kwargs.items()))))
        if found is None:
            found = self._keys[ident] = variant_key(decl, kwargs)
        return found

    def holds(self, decl, kwargs: dict) -> bool:
        """Whether the folder has the variant's entry (its head alone is read)."""
        return has("variant", self.key(decl, kwargs), self.folder)

    def fetch(self, decl, kwargs, build):
        digest = self.key(decl, kwargs)
        found = load("variant", digest, self.folder)
        if isinstance(found, Variant):
            return found
        variant = build()
        store("variant", digest, variant, self.folder)
        return variant
