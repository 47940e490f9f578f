"""Where a run writes: checked before any work, and held by one run at a time.

* :func:`check` refuses an output root that is empty, a dangling symbolic link, not a
  folder, not writable, inside the repository's generated/, tex/ or .git or inside the
  cache, or the repository itself for a scene whose outputs belong elsewhere (it would
  overwrite the committed package with a pruned one), and every destination folder below it
  that exists but cannot be written (so that nothing is half-committed for want of
  permission).
* :func:`locked` holds an exclusive lock on the output root while a run stages and commits
  into it; a second run waits and says which process holds it. The lock is this process's
  alone and ends with it: a killed run never blocks the next.
"""

from __future__ import annotations

import contextlib
import errno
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
    if root.is_symlink() and not root.exists():
        raise DestinationError(f"--out {root} is a symbolic link to {os.readlink(root)}, "
                               "which does not exist")
    try:
        resolved = root.resolve()
    except (OSError, RuntimeError) as err:  # a symlink loop
        raise DestinationError(f"--out {root} cannot be resolved ({err})") from None
    for inside, what in _reserved():
        if resolved == inside or resolved.is_relative_to(inside):
            raise DestinationError(f"--out {root} is inside {what} ({inside}); a run writes "
                                   "generated/, tex/ and ERRATA.md below its --out: name "
                                   "another folder")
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
    return resolved  # `x/../y` is y: no stray x/ is made on the way


def _reserved() -> list[tuple[Path, str]]:
    """Folders a run's output root must not lie in: the repository's own outputs, its git
    folder, and the derivation cache."""
    from . import cache

    out = [(REPO / "generated", "the repository's generated/"),
           (REPO / "tex", "the repository's tex/"), (REPO / ".git", "the repository's .git"),
           (cache.DEFAULT_DIR.parent, "the repository's cache folder")]
    given = os.environ.get("VMELASTIC_CACHE")
    try:
        if given is not None and given.strip():
            out.append((Path(given).resolve(), "the derivation cache (VMELASTIC_CACHE)"))
    except (OSError, RuntimeError):
        pass  # the cache's own check says what is wrong with it
    return [(path.resolve(), what) for path, what in out]


def confine(staging, root: Path) -> None:
    """DestinationError unless every staged file lies below one of :data:`DESTINATIONS` of
    ``root`` and stays inside it through the symlinks there (a staging taken from the cache
    is input: it must not write elsewhere)."""
    for rel in [*staging.files, *staging.owned_dirs]:
        first = rel.split("/", 1)[0] if isinstance(rel, str) else ""
        if first not in DESTINATIONS or (not DESTINATIONS[first] and rel != first):
            raise DestinationError(f"refusing to write {rel!r}: a run writes only "
                                   f"{', '.join(DESTINATIONS)} below {root}")
    try:
        staging.validate()
        staging.check_confined(root)
    except ValueError as err:
        raise DestinationError(f"refusing to commit into {root}: {err}") from None


def _start_time(pid: int) -> str | None:
    """The start time of process ``pid`` (clock ticks since boot), or None if there is none
    (with the pid, it names one process: a pid alone may have been reused)."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text(encoding="ascii", errors="replace")
    except OSError:
        return None
    return stat.rsplit(")", 1)[1].split()[19]


def _command(pid: int) -> str:
    try:
        raw = Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return ""
    return " ".join(raw.replace(b"\0", b" ").decode(errors="replace").split())


def _holder(fd: int) -> int | None:
    """The process the kernel says holds the POSIX lock on ``fd``'s file (Linux), or None."""
    st = os.fstat(fd)
    file_id = f"{os.major(st.st_dev):02x}:{os.minor(st.st_dev):02x}:{st.st_ino}"
    try:
        lines = Path("/proc/locks").read_text(encoding="ascii", errors="replace").splitlines()
    except OSError:
        return None
    for line in lines:
        parts = line.split()  # "1: POSIX  ADVISORY  WRITE 8560 fe:00:5409019 0 EOF"
        if len(parts) >= 6 and parts[1] == "POSIX" and "->" not in parts and \
                parts[5] == file_id and parts[4].isdigit():
            return int(parts[4])
    return None


def _describe(fd: int, recorded: str) -> str:
    """Who holds the lock, as the waiter reports it: the process the kernel names (its pid
    and command), and whether the record the holder wrote into the file is stale."""
    pid = _holder(fd)
    words = recorded.split()
    note = ""
    if len(words) == 2 and words[0].isdigit():
        if _start_time(int(words[0])) != words[1]:
            note = (f" (the lock file names process {words[0]}, which is no longer "
                    "running: a killed run's record)")
        elif pid is None:
            pid = int(words[0])
    if pid is None:
        return "another process" + note
    command = _command(pid)
    kind = "a derive" if "derive" in command else "not a derive"
    return f"process {pid} ({kind}: {command[:80] or 'command unknown'})" + note


@contextlib.contextmanager
def locked(root: Path, report=None):
    """Hold the output root's lock (waiting for another run that holds it).

    The lock is a POSIX record lock on ``root/.derive.lock``: it belongs to this process
    alone (a forked worker does not inherit it, and the descriptor is closed on exec), and
    the kernel releases it when this process ends, however it ends. The file records the
    holder's pid and start time; a waiter names the holder (the kernel's answer, so that a
    stale record left by a killed run is recognised and said to be one). A POSIX lock ends
    when its process closes any descriptor of the file: nothing else in the run opens it."""
    root.mkdir(parents=True, exist_ok=True)
    fd = os.open(root / LOCK, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
    try:
        try:
            fcntl.lockf(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as err:
            if err.errno not in (errno.EACCES, errno.EAGAIN):
                raise
            recorded = os.pread(fd, 200, 0).decode(errors="replace").strip()
            print(f"python -m derive: waiting for {_describe(fd, recorded)}, which holds "
                  f"the lock on {root}", file=sys.stderr, flush=True)
            fcntl.lockf(fd, fcntl.LOCK_EX)  # the kernel wakes this when the holder ends
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()} {_start_time(os.getpid())}\n".encode(), 0)
        try:
            yield
        finally:
            os.ftruncate(fd, 0)
            fcntl.lockf(fd, fcntl.LOCK_UN)
    finally:
        os.close(fd)
