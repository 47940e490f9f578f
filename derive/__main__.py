"""python -m derive: derive the paper's quantities and emit generated/, tex/ and ERRATA.md."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from . import pipeline, registry


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m derive",
        description="Derive the vertex-model quantities with SymPy and emit the NumPy package "
        "(generated/vmelastic), the LaTeX equations (tex/) and the errata report (ERRATA.md). "
        "Files are written only when every step succeeded; unchanged files are not touched.",
    )
    parser.add_argument("--out", type=Path, default=pipeline.REPO,
                        help="output root (default: the repository); generated/, tex/ and "
                        "ERRATA.md are written below it")
    parser.add_argument("--list", action="store_true",
                        help="list the registered quantities and exit")
    parser.add_argument("--quiet", action="store_true", help="print nothing on success")
    args = parser.parse_args(argv)
    if args.list:
        for name, entry in sorted(registry.entries().items()):
            deps = ", ".join(entry.depends) or "-"
            print(f"{name:<26} topic={entry.topic:<9} depends on: {deps}")
        return 0
    pipeline.run(args.out, quiet=args.quiet)
    return 0


if __name__ == "__main__":
    sys.exit(main())
