"""Output trees that are written whole or not at all, and the provenance headers.

Emitters render into a :class:`Staging` object in memory. Nothing touches the destination
until every emitter has finished and every Python file has compiled. Then the changed files
are written whole into a switch folder beside the outputs, a journal of every change is put
in place with one atomic rename, and the files are moved into place (a rename each); stale
files the run no longer produces are removed, but only inside the folders the pipeline owns
and only if they carry its header. Unchanged files are left alone (their bytes and mtimes).
A run killed before the journal exists leaves the previous outputs; one killed after it is
finished by the next run (:func:`recover`), so the tree is the old one or the new one.
"""

from __future__ import annotations

import json
import os
import shutil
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


def path_problem(rel) -> str | None:
    """Why ``rel`` is not a path a run may write (relative, forward slashes, no ``..``, no
    empty or ``.`` part), or None."""
    if not isinstance(rel, str) or not rel:
        return "not a relative path"
    if "\\" in rel or "\0" in rel:
        return "a backslash or NUL in it"
    if rel.startswith("/"):
        return "an absolute path"
    if any(part in ("", ".", "..") for part in rel.split("/")):
        return "an empty, '.' or '..' part"
    return None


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
        for rel in [*self.files, *self.owned_dirs]:
            problem = path_problem(rel)
            if problem:
                raise ValueError(f"staged path {rel!r}: {problem}")
        for rel, text in self.files.items():
            if rel.endswith(".py"):
                compile(text, rel, "exec")

    def check_confined(self, root: Path) -> None:
        """ValueError unless every staged path, followed through the symlinks that exist
        below ``root``, stays inside ``root``."""
        top = Path(root).resolve()
        for rel in [*self.files, *self.owned_dirs]:
            if not (top / rel).resolve().is_relative_to(top):
                raise ValueError(f"staged path {rel!r} leads outside {root} (through a "
                                 "symbolic link); nothing was written")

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

    def changes(self, root: Path) -> tuple[dict[str, bytes], list[str]]:
        """What committing into ``root`` would do: files to write (their bytes) and stale
        pipeline files to remove (only in owned folders, only files with the header)."""
        root = Path(root)
        writes: dict[str, bytes] = {}
        for rel in sorted(self.files):
            dest = root / rel
            data = self.files[rel].encode("utf-8")
            if not (dest.is_file() and dest.read_bytes() == data):
                writes[rel] = data
        removes: list[str] = []
        for owned in sorted(self.owned_dirs):
            folder = root / owned
            if not folder.is_dir():
                continue
            for path in sorted(folder.rglob("*")):
                rel = path.relative_to(root).as_posix()
                if not path.is_file() or rel in self.files or "__pycache__" in rel:
                    continue
                if path.name.endswith(".tmp") and path.name.startswith("."):
                    continue  # swept separately
                try:
                    head = path.read_text(encoding="utf-8", errors="replace").splitlines()[:8]
                except OSError:
                    continue
                if MARKER in "\n".join(head):
                    removes.append(rel)
        return writes, removes

    def commit(self, root: Path) -> list[str]:
        """Write into ``root``; return the relative paths that changed (written or removed).

        The new files are first written whole into ``root/.derive-switch/new/`` and a
        journal naming every change is put in place atomically; only then are the files
        moved into place (a rename each) and the stale ones removed. A run killed before the
        journal exists leaves the old tree (the next commit sweeps the folder); one killed
        after it is finished by :func:`recover`, which every commit (and every run of
        ``python -m derive``, before its work) calls first. The caller holds the output
        root's lock."""
        self.validate()
        root = Path(root)
        self.check_confined(root)
        recover(root)
        self.sweep_temporaries(root)
        writes, removes = self.changes(root)
        if not writes and not removes:
            return []
        switch = root / SWITCH
        shutil.rmtree(switch, ignore_errors=True)
        for rel, data in writes.items():
            path = switch / "new" / rel
            path.parent.mkdir(parents=True, exist_ok=True)
            with open(path, "wb") as fh:
                fh.write(data)
                fh.flush()
                os.fsync(fh.fileno())
        journal = {"writes": sorted(writes), "removes": removes}
        tmp = switch / "journal.json.tmp"
        tmp.write_text(json.dumps(journal), encoding="utf-8")
        _fsync(tmp)
        os.replace(tmp, switch / JOURNAL)  # from here on the switch will be finished
        _fsync_dir(switch)
        _finish(root, journal)
        return sorted(writes) + removes


#: the folder below an output root where a commit stages its files and keeps its journal
SWITCH = ".derive-switch"
JOURNAL = "journal.json"


def _fsync(path: Path) -> None:
    with open(path, "rb") as fh:
        os.fsync(fh.fileno())


def _fsync_dir(path: Path) -> None:
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:  # pragma: no cover - a platform without directory descriptors
        return
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def _finish(root: Path, journal: dict) -> None:
    """Carry out a journaled switch (idempotent: what is done already is skipped)."""
    switch = root / SWITCH
    for rel in journal["writes"]:
        staged = switch / "new" / rel
        if staged.exists():
            dest = root / rel
            dest.parent.mkdir(parents=True, exist_ok=True)
            os.replace(staged, dest)
    for rel in journal["removes"]:
        (root / rel).unlink(missing_ok=True)
    (switch / JOURNAL).unlink(missing_ok=True)
    shutil.rmtree(switch, ignore_errors=True)


def recover(root: Path) -> str:
    """Finish a switch an interrupted commit journaled, or sweep one it never began.
    Returns what was done: "finished", "swept" or ""."""
    switch = Path(root) / SWITCH
    if not switch.is_dir():
        return ""
    journal_path = switch / JOURNAL
    if journal_path.is_file():
        try:
            journal = json.loads(journal_path.read_text(encoding="utf-8"))
            writes, removes = journal["writes"], journal["removes"]
            if not all(isinstance(x, str) and ".." not in Path(x).parts and
                       not Path(x).is_absolute() for x in [*writes, *removes]):
                raise ValueError("a path outside the output root")
        except (OSError, ValueError, KeyError, TypeError) as err:
            raise RuntimeError(f"{journal_path}: an interrupted commit left a journal that "
                               f"cannot be read ({err}); remove {switch} and derive again") \
                from None
        _finish(Path(root), {"writes": writes, "removes": removes})
        return "finished"
    shutil.rmtree(switch, ignore_errors=True)
    return "swept"
