"""derive -> emit -> write: the whole run of ``python -m derive``.

The registry is derived first (SymPy work, timed per quantity); then every emitter renders
into one :class:`~derive.emit.staging.Staging`; only when all of them succeeded are the files
written (see :mod:`derive.emit.staging` for the atomicity guarantees).
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from pathlib import Path

from . import errata
from .emit.errata import emitter as errata_emitter
from .emit.latex import emitter as latex_emitter
from .emit.python import emitter as python_emitter
from .emit.staging import Staging
from .registry import Registry

REPO = Path(__file__).resolve().parent.parent


def render(report: Callable[[str], None] | None = None) -> Staging:
    report = report or (lambda _msg: None)
    start = time.perf_counter()
    registry = Registry.derive(report=report)
    staging = Staging()
    python_emitter.emit(registry, staging)
    report(f"emitted Python      {time.perf_counter() - start:7.2f} s (cumulative)")
    latex_emitter.emit(registry, staging)
    report(f"emitted LaTeX       {time.perf_counter() - start:7.2f} s (cumulative)")
    t0 = time.perf_counter()
    found = errata.compare_all()
    report(f"compared with paper {time.perf_counter() - t0:7.2f} s "
           f"({sum(not c.agrees for c in found)} disagreement(s) of {len(found)})")
    errata_emitter.emit(found, staging)
    staging.validate()
    return staging


def run(out: Path = REPO, quiet: bool = False) -> list[str]:
    def report(msg: str) -> None:
        if not quiet:
            print(msg, file=sys.stderr, flush=True)

    staging = render(report)
    changed = staging.commit(Path(out))
    report(f"wrote {len(changed)} changed file(s) of {len(staging.files)} into {out}")
    for rel in changed:
        report(f"  {rel}")
    return changed
