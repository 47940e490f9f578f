"""The paper's side: its expressions as printed (``printed``), and the comparisons that decide
them against the derivation and the independent references in ``reference/`` (``flat``: the
flat cell, ``curved``: curvature). Each comparison is declared under a stable key."""

from __future__ import annotations

from pathlib import Path

#: The modules the comparisons are made in (the provenance of the errata).
SOURCES = ("derive.paper", "reference.polygon")

#: The data the comparisons read, relative to the repository (inputs of the errata, so part
#: of their cache key): the tilings' thresholds that make sphere writes, and the disordered
#: periodic tissue's sweep that make tissue writes.
DATA = ("figures/sphere_thresholds.json", "figures/tissue_sweep.json")
ROOT = Path(__file__).resolve().parents[2]

#: What the comparisons compare, and what decides a disagreement (the errata's preamble).
ABOUT = (
    'Each entry compares an expression of "Finite Elasticity of the Vertex Model and its Role '
    'in Rigidity of Curved Cellular Tissues" (Hernandez, Staddon, Moshe, Marchetti), '
    "transcribed as printed in `derive/paper/printed.py`, with the same quantity derived from "
    "first definitions in `derive/physics/`. Disagreements are decided by an independent "
    "reference that shares no code with the derivation: the polygon built vertex by vertex "
    "and measured at 50 digits, and the geodesic polygon by spherical trigonometry "
    "(`reference/polygon.py`); the claims about cells on a sphere, by the vertex model on the "
    "sphere (`simulation/`, its thresholds in `figures/sphere_thresholds.json`, written by "
    "`make sphere`); the findings about a disordered tissue, by the flat periodic vertex model "
    "(`simulation/`, its sweep in `figures/tissue_sweep.json`, written by `make tissue`)."
)


def compare_all() -> dict:
    """Every comparison, by key: the modules in MODULES order (flat cell, then curvature),
    each in declaration order (whatever imported them first)."""
    from .compare import MODULES

    out: dict = {}
    for module in MODULES:
        out.update(compare_module(module))
    return out


def compare_module(module: str) -> dict:
    """The comparisons one module of MODULES declares, by key, in declaration order: a part
    of :func:`compare_all` that any process can make on its own (each comparison draws its
    points from its own seed)."""
    from dataclasses import replace

    # imported by name, so that the cache's source digest of this package covers them
    from . import claims, curved, findings, flat, moduli, sphere, tissue  # noqa: F401 - importing declares them
    from .compare import COMPARISONS, MODULES

    if module not in MODULES:
        raise ValueError(f"module = {module!r} declares no comparison; one of {MODULES}")
    return {key: replace(make(), key=key) for key, make in COMPARISONS.items()
            if make.__module__ == module}
