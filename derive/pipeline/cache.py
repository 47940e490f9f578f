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
bypasses it. Entries are JSON decoded against a whitelist, with a digest of their payload
(:mod:`derive.pipeline.entries`): loading one cannot run code, and a corrupt, foreign or
tampered entry is a miss. Entries are written atomically.
"""

from __future__ import annotations

import ast
import hashlib
import json
import os
import tempfile
from functools import cache
from pathlib import Path

import sympy

from ..core.ir import Variant
from ..core.registry import VariantStore
from . import entries

ROOT = Path(__file__).resolve().parent.parent.parent  # the repository
DEFAULT_DIR = ROOT / ".cache" / "derive"
#: the packages whose sources a derivation may depend on
TRACKED = ("derive", "reference")


def cache_dir() -> Path:
    return Path(os.environ.get("VMELASTIC_CACHE", DEFAULT_DIR))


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
    return ((folder or cache_dir()) / kind / f"{digest}{SUFFIX}").is_file()


def load(kind: str, digest: str, folder: Path | None = None):
    """The entry, or None when it is missing or is not a well-formed entry (never raises)."""
    path = (folder or cache_dir()) / kind / f"{digest}{SUFFIX}"
    try:
        return entries.loads(path.read_bytes())
    except (OSError, entries.EntryError):
        return None


def store(kind: str, digest: str, value, folder: Path | None = None) -> None:
    folder = (folder or cache_dir()) / kind
    folder.mkdir(parents=True, exist_ok=True)
    data = entries.dumps(value)
    fd, tmp = tempfile.mkstemp(dir=folder, suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, folder / f"{digest}{SUFFIX}")
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


class Store(VariantStore):
    """Built variants in the cache folder (default: :func:`cache_dir`), keyed by
    :func:`variant_key`."""

    def __init__(self, folder: Path | None = None):
        self.folder = folder

    def load(self, decl, kwargs):
        found = load("variant", variant_key(decl, kwargs), self.folder)
        return found if isinstance(found, Variant) else None

    def store(self, decl, kwargs, variant):
        store("variant", variant_key(decl, kwargs), variant, self.folder)
