"""Output trees that are written whole or not at all, and the provenance headers.

Emitters render into a :class:`Staging` object in memory. Nothing touches the destination
until every emitter has finished and every Python file has compiled; then each file is written
to a temporary sibling and moved into place with ``os.replace`` (atomic per file), unchanged
files are left alone (their bytes and mtimes), and files the run no longer produces are
removed, but only inside the folders the pipeline owns and only if they carry its header.
A failing derivation therefore leaves the previous outputs intact, and an interrupted write
leaves each file either wholly old or wholly new.
"""

from __future__ import annotations

import os
import tempfile
import textwrap
from dataclasses import dataclass, field
from pathlib import Path

import jinja2
import sympy

#: Every file the pipeline writes contains this marker in its first lines.
MARKER = "written by `make derive`"


def header_lines(template: str, sources: list[str]) -> list[str]:
    """Provenance, without timestamps (the outputs must be byte-for-byte reproducible)."""
    derived = textwrap.wrap(f"Derived in: {', '.join(sorted(set(sources)))}", 92,
                            subsequent_indent="  ", break_on_hyphens=False)
    return [
        f"This file was {MARKER} (python -m derive); do not edit it by hand.",
        f"Template: {template}",
        *derived,
        f"SymPy {sympy.__version__}",
    ]


def environment(templates: Path) -> jinja2.Environment:
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(templates)),
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
        autoescape=False,
    )
    return env


@dataclass
class Staging:
    """Rendered files, keyed by path relative to the output root."""

    files: dict[str, str] = field(default_factory=dict)
    #: folders (relative) whose stale pipeline files may be deleted on commit
    owned_dirs: set[str] = field(default_factory=set)

    def add(self, relpath: str, text: str) -> None:
        if relpath in self.files:
            raise ValueError(f"two emitters wrote {relpath}")
        if MARKER not in "\n".join(text.splitlines()[:8]):
            raise ValueError(f"{relpath} lacks the provenance header")
        if not text.endswith("\n"):
            text += "\n"
        self.files[relpath] = text

    def validate(self) -> None:
        for rel, text in self.files.items():
            if rel.endswith(".py"):
                compile(text, rel, "exec")

    def sweep_temporaries(self, root: Path) -> list[Path]:
        """Remove the temporary files an interrupted commit left in the owned folders (the
        caller holds the output root's lock, so no other run is writing them)."""
        swept = []
        for owned in sorted(self.owned_dirs):
            folder = Path(root) / owned
            if folder.is_dir():
                for path in sorted(folder.rglob(".*.tmp")):
                    if path.is_file():
                        path.unlink()
                        swept.append(path)
        return swept

    def commit(self, root: Path) -> list[str]:
        """Write into ``root``; return the relative paths that changed (written or removed)."""
        self.validate()
        root = Path(root)
        changed: list[str] = []
        self.sweep_temporaries(root)
        for rel in sorted(self.files):
            dest = root / rel
            data = self.files[rel].encode("utf-8")
            if dest.exists() and dest.read_bytes() == data:
                continue
            dest.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=dest.parent, prefix=f".{dest.name}.", suffix=".tmp")
            try:
                with os.fdopen(fd, "wb") as fh:
                    fh.write(data)
                    fh.flush()
                    os.fsync(fh.fileno())
                os.replace(tmp, dest)
            except BaseException:
                Path(tmp).unlink(missing_ok=True)
                raise
            changed.append(rel)
        for owned in sorted(self.owned_dirs):
            folder = root / owned
            if not folder.is_dir():
                continue
            for path in sorted(folder.rglob("*")):
                rel = path.relative_to(root).as_posix()
                if not path.is_file() or rel in self.files or "__pycache__" in rel:
                    continue
                try:
                    head = path.read_text(encoding="utf-8", errors="replace").splitlines()[:8]
                except OSError:
                    continue
                if MARKER in "\n".join(head):
                    path.unlink()
                    changed.append(rel)
        return changed
