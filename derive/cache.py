"""Content-addressed cache of derivations and of rendered outputs.

A family's key hashes the SymPy version, the scene's derivation settings, the source of the
physics module that builds it and of every ``derive`` module that one imports (found from
the import statements), and the keys of the families it depends on. Changing one topic's
source therefore invalidates that topic and what depends on it, nothing else. The rendered
outputs of a scene are keyed by all its family keys plus the emitters' sources and
templates, so a re-run with nothing changed does no SymPy work at all.

The cache lives in ``.cache/derive`` (override with ``VMELASTIC_CACHE``); ``--no-cache``
bypasses it. Entries are pickles written atomically; a corrupt entry is ignored.
"""

from __future__ import annotations

import ast
import hashlib
import json
import os
import pickle
import tempfile
from functools import cache
from pathlib import Path

import sympy

PACKAGE_DIR = Path(__file__).resolve().parent
DEFAULT_DIR = PACKAGE_DIR.parent / ".cache" / "derive"


def cache_dir() -> Path:
    return Path(os.environ.get("VMELASTIC_CACHE", DEFAULT_DIR))


def _module_path(name: str) -> Path:
    rel = name.split(".")[1:]  # derive.x.y -> x/y
    path = PACKAGE_DIR.joinpath(*rel)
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
            if mod.split(".")[0] != "derive":
                continue
            for alias in node.names:
                candidate = f"{mod}.{alias.name}"
                found.add(candidate if _module_path(candidate).exists() else mod)
        elif isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name.split(".")[0] == "derive")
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


def family_key(name: str, module: str, scene_fingerprint: dict, dep_keys: list[str]) -> str:
    return key("family", name, module, source_digest(module_closure(module)),
               scene_fingerprint, sorted(dep_keys))


def load(kind: str, digest: str):
    path = cache_dir() / kind / f"{digest}.pickle"
    try:
        with path.open("rb") as fh:
            return pickle.load(fh)
    except (OSError, pickle.PickleError, EOFError, AttributeError, ImportError):
        return None


def store(kind: str, digest: str, value) -> None:
    folder = cache_dir() / kind
    folder.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=folder, suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            pickle.dump(value, fh, protocol=pickle.HIGHEST_PROTOCOL)
        os.replace(tmp, folder / f"{digest}.pickle")
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
