"""The abstract's claims about the moduli under finite strain, decided by the cell built vertex
by vertex: its incremental elastic tensor by differentiating its energy at 30 digits
(reference.polygon.incremental_moduli, the tilt found by golden-section search), on both sides
of the critical strain. Shares no code with derive.physics.moduli."""

from __future__ import annotations

import mpmath
import sympy as sp

from reference import polygon as ref

from . import printed as paper
from .compare import Comparison, comparison

DIGITS = 30
#: the two regimes of the claims, hexagon: s0 below s0*(6) (solid at rest) and above (floppy)
SOLID, FLOPPY = "3.6", "3.9"
RIGIDITIES = ("1", "10")
STEP = mpmath.mpf("0.02")  # the strains on either side of eps*
COLUMNS = ("s0", "r", "eps - eps*", "K/2 (tilt relaxed)", "B (tilt held)", "mu (axes)",
           "mu_d (diagonals)", "mu_xy (simple shear)")


def _critical_strain(s0, r):
    """eps* = s0/(s0*(6) ell) - 1 for s0 < s0*(6) (the ground state's size ell), s0/s0* - 1
    above (ell = 1)."""
    return s0 / (ref.isoperimetric_quotient(6) * ref.ground_state_size(s0, r, 6)) - 1


def _row(s0v: str, rv: str, side: int) -> dict:
    s0, r = mpmath.mpf(s0v), mpmath.mpf(rv)
    eps = _critical_strain(s0, r) + side * STEP
    c, sx, _ = ref.incremental_moduli(eps, s0, r, 6, mpmath.pi / 2)
    return {"s0": s0v, "r": rv, "eps - eps*": f"{float(side * STEP):+.2f}",
            "K/2 (tilt relaxed)": ref.bulk_modulus(eps, s0, r, 6, mpmath.pi / 2) / 2,
            "B (tilt held)": (c[0][0] + c[1][1] + 2 * c[0][1]) / 4,
            "mu (axes)": (c[0][0] + c[1][1] - 2 * c[0][1]) / 4,
            "mu_d (diagonals)": c[2][2], "mu_xy (simple shear)": sx}


def _table(s0v: str) -> list[dict]:
    with mpmath.workdps(DIGITS):
        return [_row(s0v, rv, side) for rv in RIGIDITIES for side in (1, -1)]


def _ratios(rows: list[dict], column: str) -> list[mpmath.mpf]:
    """The column below eps* over the column above, per r (rows come in pairs: above, below)."""
    return [rows[k + 1][column] / rows[k][column] for k in range(0, len(rows), 2)]


def _changes(rows: list[dict], column: str, below_first: bool = True) -> str:
    """'from x to y at r = ...' across eps*, per r: from below eps* to above (dilation) or
    from above to below (compression)."""
    parts = []
    for k in range(0, len(rows), 2):
        above, below = rows[k][column], rows[k + 1][column]
        start, end = (below, above) if below_first else (above, below)
        parts.append(f"from {mpmath.nstr(start, 3)} to {mpmath.nstr(end, 3)} at r = "
                     f"{rows[k]['r']}")
    return ", ".join(parts)


_HELD = ("The moduli with the tilt held are the mean-field cell's affine response (the cell "
         "follows the tissue); with the tilt relaxed, simple shear along the shear axis is a "
         "change of the tilt itself and costs nothing on either side of eps*, so the tilt's "
         "relaxation cannot make a shear modulus drop at eps*. Hexagon; moduli per unit "
         "current area, pre-stress included (derive/physics/moduli.py).")


@comparison("compression_softens")
def _compression_softens() -> Comparison:
    rows = _table(SOLID)
    bulk = _ratios(rows, "K/2 (tilt relaxed)")
    diagonal = _ratios(rows, "mu_d (diagonals)")
    axes = _ratios(rows, "mu (axes)")
    return Comparison(
        "Finite compression reduces the bulk and shear moduli of a solid cell", "abstract",
        paper.STATEMENT_COMPRESSION_SOFTENS, sp.Integer(0), sp.Integer(0), agrees=False,
        method="the vertex-built hexagon's elastic tensor at 30 digits, 0.02 on either side "
        "of eps*", evidence=rows, columns=COLUMNS, kind="statement",
        verdict="The bulk modulus: confirmed, once the tilt relaxes (K/2 falls by a factor "
        f"{mpmath.nstr(1 / max(bulk), 3)} or more past eps*); with the tilt held it does not "
        "fall. The shear modulus: not supported by the mean-field cell. Past eps* the "
        f"diagonal shear modulus rises by a factor {mpmath.nstr(min(diagonal), 3)} to "
        f"{mpmath.nstr(max(diagonal), 3)}, the pure shear along the axes changes by a factor "
        f"{mpmath.nstr(min(axes), 3)} to {mpmath.nstr(max(axes), 3)}, and the simple shear "
        f"modulus rises ({_changes(rows, 'mu_xy (simple shear)', below_first=False)}): "
        "the tilted cell is anisotropic and stiffer against shear across its tilt. A softer "
        "shear response needs the tissue's non-affine modes, which the single cell lacks.",
        notes=_HELD + f" s0 = {SOLID} < s0*(6) = 3.7224: solid at rest, eps* < 0.")


@comparison("dilation_stiffens")
def _dilation_stiffens() -> Comparison:
    rows = _table(FLOPPY)
    bulk = _ratios(rows, "K/2 (tilt relaxed)")
    negative = [row for row in rows if row["mu (axes)"] < 0]
    return Comparison(
        "Finite dilation raises the bulk and shear moduli of a floppy cell", "abstract",
        paper.STATEMENT_DILATION_STIFFENS, sp.Integer(0), sp.Integer(0), agrees=False,
        method="the vertex-built hexagon's elastic tensor at 30 digits, 0.02 on either side "
        "of eps*", evidence=rows, columns=COLUMNS, kind="statement",
        verdict="The bulk modulus: confirmed (with the tilt relaxed K/2 rises by a factor "
        f"{mpmath.nstr(1 / max(bulk), 3)} or more as the cell rigidifies past eps*). The "
        "shear modulus: not supported by the mean-field cell. The diagonal shear modulus "
        f"falls as the cell rigidifies ({_changes(rows, 'mu_d (diagonals)')}), and the pure "
        "shear "
        f"along the axes is negative in {len(negative)} of the {len(rows)} states (the cell "
        "with its tilt held is unstable to it there): the floppy cell's shear stiffness "
        "comes from its tilt, which rigidification removes.",
        notes=_HELD + f" s0 = {FLOPPY} > s0*(6): floppy at rest, eps* > 0.")
