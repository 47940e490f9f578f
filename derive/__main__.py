"""python -m derive: derive a scene's quantities and emit its package, equations and errata."""

from __future__ import annotations

import argparse
import os
import signal
import sys

from .core import registry
from .pipeline import destination, processes
from .pipeline import run as pipeline
from .pipeline import scene as scenes


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m derive",
        description="Derive the vertex-model quantities with SymPy and emit the NumPy package "
        "(generated/vmelastic), the LaTeX equations (tex/) and the errata report (ERRATA.md). "
        "Files are written only when every step succeeded; unchanged files are not touched.",
        epilog="The scene, --out, the build tools and the cache folder are checked before any "
        "work (one line, status 2). The cache is .cache/derive, or $VMELASTIC_CACHE; its "
        "entries are signed with a key of the user's own ($VMELASTIC_CACHE_KEY, default "
        "~/.config/vmelastic/cache-key, made on first use), and an entry the key did not "
        "sign is reported and derived again. One run at a time writes into an output folder; "
        "a killed run leaves no worker behind and never blocks the next.",
    )
    parser.add_argument("--scene", default="paper",
                        help="scene name (derive/scenes/NAME.toml) or path to a scene file; "
                        "default: paper, everything, written into the repository")
    parser.add_argument("--out", default=None,
                        help="output root; generated/, tex/ and ERRATA.md are written below "
                        "it (default: the repository for 'paper', build/scenes/NAME otherwise)")
    parser.add_argument("--list", action="store_true",
                        help="list the scenes and the registered quantities, and exit")
    parser.add_argument("--no-cache", action="store_true",
                        help="derive everything afresh, reading and writing no cache")
    parser.add_argument("--jobs", type=int, default=None, metavar="N",
                        help="processes for the derivations and the emitters (default: the "
                        "cores, at most 8; never more than a stage has tasks); the output is "
                        "the same for every N")
    parser.add_argument("--quiet", action="store_true", help="print nothing on success")
    args = parser.parse_args(argv)
    if args.list:
        try:
            _list()
            sys.stdout.flush()
        except BrokenPipeError:  # `--list | head`: the reader has what it wanted
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    try:
        chosen = scenes.load(args.scene)
    except scenes.SceneError as err:
        print(f"python -m derive: {err}", file=sys.stderr)
        return 2
    if args.jobs is not None and args.jobs < 1:
        parser.error(f"--jobs must be at least 1; got {args.jobs}")
    try:
        out = destination.check(chosen, args.out)
    except destination.DestinationError as err:
        print(f"python -m derive: {err}", file=sys.stderr)
        return 2
    signal.signal(signal.SIGTERM, _terminated)
    signal.signal(signal.SIGINT, _interrupted)
    processes.take_interrupts()  # and neither is blocked, whatever the caller passed on
    try:
        pipeline.run(chosen, out, quiet=args.quiet, use_cache=not args.no_cache,
                     jobs=args.jobs, before_commit=_raise_if_signalled)
    except (pipeline.EnvironmentProblem, destination.DestinationError,
            scenes.SceneError) as err:
        print(f"python -m derive: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("python -m derive: interrupted", file=sys.stderr)
        return 130
    except _Terminated:
        print("python -m derive: terminated", file=sys.stderr)
        return 143
    return 0


def _list() -> None:
    print("scenes:")
    found = scenes.available()
    width = max((len(name) for name in found), default=0)
    for name, path in found.items():
        try:
            desc = scenes.load(str(path)).description
        except scenes.SceneError as err:
            desc = f"(invalid: {err})"
        print(f"  {name:<{width}}  {desc}")
    print("quantities:")
    declared = sorted(registry.declarations().items())
    width = max(len(name) for name, _ in declared)
    topic = max(len(decl.topic) for _, decl in declared)
    for name, decl in declared:
        deps = ", ".join(decl.depends) or "-"
        print(f"  {name:<{width}}  topic={decl.topic:<{topic}}  depends on: {deps}")


class _Terminated(BaseException):
    """SIGTERM, raised where the run is, so that it unwinds like an interrupt."""


#: the signals received: an exception raised where the run happens to be can be caught by
#: library code there (a bare except); the run checks this list again before it commits
_SIGNALLED: list[int] = []


def _terminated(signum, frame):
    _SIGNALLED.append(signum)
    raise _Terminated()


def _interrupted(signum, frame):
    _SIGNALLED.append(signum)
    raise KeyboardInterrupt


def _raise_if_signalled() -> None:
    if signal.SIGTERM in _SIGNALLED:
        raise _Terminated()
    if _SIGNALLED:
        raise KeyboardInterrupt


if __name__ == "__main__":
    sys.exit(main())
