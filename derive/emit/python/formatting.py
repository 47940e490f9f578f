"""Deterministic formatting of emitted Python: ``ruff format`` at a pinned version.

The emitted modules are formatted as a person would read them (one statement a line, long
expressions broken inside their brackets, no trailing whitespace). Formatting must give the
same bytes on every machine, so the formatter's version is pinned (``pyproject.toml``) and
checked here, and its configuration is stated here, not read from any file.
"""

from __future__ import annotations

import subprocess
import sys
from functools import cache

#: the ruff release the committed outputs were formatted with (pinned in pyproject.toml)
RUFF_VERSION = "0.17.7"
LINE_LENGTH = 100


@cache
def formatter_problem() -> str | None:
    """Why the generated Python cannot be formatted here (ruff missing, or another release
    than the pinned one), in one line; None when it can. A run asks before it derives."""
    try:
        out = subprocess.run([sys.executable, "-m", "ruff", "--version"], capture_output=True,
                             text=True, check=True).stdout.split()
    except (OSError, subprocess.CalledProcessError):
        return (f"formatting the generated Python needs ruff {RUFF_VERSION}, which "
                f"{sys.executable} cannot run (pip install -e '.[derive]')")
    if not out or out[-1] != RUFF_VERSION:
        found = out[-1] if out else "of no known version"
        return (f"ruff {found} is installed; the generated Python is formatted with ruff "
                f"{RUFF_VERSION} (pinned in pyproject.toml) so that it is byte-identical "
                "everywhere")
    return None


def _check_version() -> None:
    problem = formatter_problem()
    if problem:
        raise RuntimeError(problem)


def format_python(text: str, name: str = "module.py") -> str:
    """``text`` formatted by ruff (isolated from any configuration file)."""
    _check_version()
    proc = subprocess.run(
        [sys.executable, "-m", "ruff", "format", "--isolated", "--line-length",
         str(LINE_LENGTH), "--target-version", "py310", "--stdin-filename", name, "-"],
        input=text, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"ruff format failed on {name}: {proc.stderr.strip()}")
    return proc.stdout
