"""Where a run writes: checked before any work, and held by one run at a time.

* :func:`check` refuses an output root that is empty, not a folder, not writable, or the
  repository itself for a scene whose outputs belong elsewhere (it would overwrite the
  committed package with a pruned one), and every destination folder below it that exists
  but cannot be written (so that nothing is half-committed for want of permission).
* :func:`locked` holds an exclusive lock on the output root while a run stages and commits
  into it; a second run waits and says which process holds it.
"""

from __future__ import annotations

import contextlib
import fcntl
import os
import sys
from pathlib import Path

from .scene import REPO, Scene

#: the folders and files a run may write below its root (True: a folder)
DESTINATIONS = {"generated": True, "tex": True, "ERRATA.md": False}
LOCK = ".derive.lock"


class DestinationError(ValueError):
    """An output root a run must not write into: names the path and the problem."""


def check(scene: Scene, out: Path | str | None) -> Path:
    """The output root for ``scene`` (its default when ``out`` is None), or DestinationError."""
    if out is not None and str(out).strip() == "":
        raise DestinationError("--out is empty: name a folder (or leave it out for the "
                               "scene's default)")
    root = scene.default_out() if out is None else Path(out)
    resolved = root.resolve()
    if resolved == REPO and scene.default_out().resolve() != REPO:
        raise DestinationError(
            f"--out {root} is the repository: scene {scene.name!r} would replace the "
            "committed generated/, tex/ and ERRATA.md with its pruned outputs; its default "
            f"is {scene.default_out()}")
    if resolved.exists() and not resolved.is_dir():
        raise DestinationError(f"--out {root} is not a folder")
    parent = next(p for p in (resolved, *resolved.parents) if p.exists())
    if not os.access(parent, os.W_OK | os.X_OK):
        raise DestinationError(f"--out {root}: {parent} is not writable")
    for item, folder in DESTINATIONS.items():
        path = resolved / item
        if path.exists() and path.is_dir() != folder:
            raise DestinationError(f"--out {root}: {path} is in the way (a "
                                   f"{'file' if folder else 'folder'} where the run writes "
                                   f"a {'folder' if folder else 'file'})")
        if path.exists() and not os.access(path, os.W_OK | (os.X_OK if path.is_dir() else 0)):
            raise DestinationError(f"--out {root}: {path} exists and is not writable")
        if path.is_dir():
            for sub in path.rglob("*"):
                if sub.is_dir() and not os.access(sub, os.W_OK | os.X_OK):
                    raise DestinationError(f"--out {root}: {sub} is not writable")
    return root


@contextlib.contextmanager
def locked(root: Path, report=None):
    """Hold the output root's lock (waiting for another run that holds it)."""
    root.mkdir(parents=True, exist_ok=True)
    with open(root / LOCK, "a+", encoding="utf-8") as fh:
        try:
            fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            fh.seek(0)
            holder = fh.read().strip() or "another process"
            print(f"python -m derive: waiting for process {holder}, which is writing into "
                  f"{root}", file=sys.stderr, flush=True)
            fcntl.flock(fh, fcntl.LOCK_EX)
        fh.seek(0)
        fh.truncate()
        fh.write(str(os.getpid()))
        fh.flush()
        try:
            yield
        finally:
            fh.seek(0)
            fh.truncate()
            fcntl.flock(fh, fcntl.LOCK_UN)
