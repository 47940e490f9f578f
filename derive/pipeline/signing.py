"""The key that signs this user's cache entries: a file outside the repository and the cache.

An entry's digest shows that its payload is intact, but anyone can compute one; an HMAC
under a key that only this user can read shows that this user's derive wrote it. The key is
32 random bytes in ``$XDG_CONFIG_HOME/vmelastic/cache-key`` (default ``~/.config``; override
with ``VMELASTIC_CACHE_KEY``), created on first use, readable and writable by its owner
alone (0600, in a 0700 folder). It never lives in the repository or in the cache folder
(whoever can write entries there must not be able to sign them). Deleting it invalidates
every entry: they are derived again.
"""

from __future__ import annotations

import contextlib
import os
import secrets
import stat
from functools import cache
from pathlib import Path

from .scene import REPO

KEY_BYTES = 32


class KeyFileError(OSError):
    """The key cannot be created or read, or is not private: names the file and the cause."""


def key_path() -> Path:
    given = os.environ.get("VMELASTIC_CACHE_KEY")
    if given:
        return Path(given)
    config = os.environ.get("XDG_CONFIG_HOME") or str(Path.home() / ".config")
    return Path(config) / "vmelastic" / "cache-key"


def check_location(path: Path, cache_folder: Path) -> None:
    """KeyFileError if the key would be readable by whoever reads the repository or the cache."""
    where = path.resolve()
    for folder, what in ((REPO, "the repository"), (cache_folder, "the cache folder")):
        if where.is_relative_to(folder.resolve()):
            raise KeyFileError(f"the cache key {path} lies in {what} ({folder}); it must live "
                            "outside both (set VMELASTIC_CACHE_KEY or XDG_CONFIG_HOME)")


#: a key of one run's own (a run without the cache signs its temporary entries with it)
_EPHEMERAL: list[bytes] = []


@contextlib.contextmanager
def ephemeral():
    """Sign and check with a fresh random key inside the block (workers forked there share
    it): a run that keeps nothing needs no key file."""
    _EPHEMERAL.append(secrets.token_bytes(KEY_BYTES))
    try:
        yield
    finally:
        _EPHEMERAL.pop()


def is_ephemeral() -> bool:
    """Whether this is a run that keeps nothing (inside :func:`ephemeral`)."""
    return bool(_EPHEMERAL)


def key() -> bytes:
    """This user's key (created on first use), or the run's own inside :func:`ephemeral`."""
    return _EPHEMERAL[-1] if _EPHEMERAL else _user_key()


@cache
def _user_key() -> bytes:
    path = key_path()
    try:
        return _read(path)
    except FileNotFoundError:
        pass
    except KeyFileError:
        raise
    except OSError as err:
        raise KeyFileError(f"cannot read the cache key {path}: {err.strerror or err}") \
            from None
    try:
        path.parent.mkdir(mode=0o700, parents=True, exist_ok=True)
        tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_CLOEXEC, 0o600)
        try:
            os.write(fd, secrets.token_bytes(KEY_BYTES))
            os.fsync(fd)
        finally:
            os.close(fd)
        try:
            os.link(tmp, path)  # atomic, and never replaces a key another run just made
        except FileExistsError:
            pass
        finally:
            tmp.unlink(missing_ok=True)
    except OSError as err:
        raise KeyFileError(f"cannot create the cache key {path}: {err.strerror or err} (set "
                           "VMELASTIC_CACHE_KEY to a file in a private folder, or derive "
                           "with --no-cache)") from None
    try:
        return _read(path)
    except KeyFileError:
        raise
    except OSError as err:
        raise KeyFileError(f"cannot read the cache key {path}: {err.strerror or err}") \
            from None


def _read(path: Path) -> bytes:
    fd = os.open(path, os.O_RDONLY | os.O_CLOEXEC | os.O_NOFOLLOW)
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode) or info.st_uid != os.getuid() or \
                info.st_mode & 0o077:
            raise KeyFileError(f"the cache key {path} is not a private file of this user "
                            f"(mode {stat.filemode(info.st_mode)}); remove it and derive "
                            "again (a new key is made)")
        data = os.read(fd, KEY_BYTES + 1)
    finally:
        os.close(fd)
    if len(data) != KEY_BYTES:
        raise KeyFileError(f"the cache key {path} is not {KEY_BYTES} bytes; remove it and "
                        "derive again (a new key is made)")
    return data
