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


def _row(s0v: str, rv: str, side: int) -> dict:
    s0, r = mpmath.mpf(s0v), mpmath.mpf(rv)
    eps = ref.critical_strain(s0, ref.ground_state_size(s0, r, 6), 6) + side * STEP
    c, sx, _ = ref.incremental_moduli(eps, s0, r, 6, mpmath.pi / 2)
    m = ref.voigt_moduli(c)
    return {"s0": s0v, "r": rv, "eps - eps*": f"{float(side * STEP):+.2f}",
            "K/2 (tilt relaxed)": ref.bulk_modulus(eps, s0, r, 6, mpmath.pi / 2) / 2,
            "B (tilt held)": m["B"], "mu (axes)": m["mu"], "mu_d (diagonals)": m["mu_d"],
            "mu_xy (simple shear)": sx}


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


#: (s0, r, eps): the incompatible regime at rest, and two dilated states past eps*
NONAFFINE_STATES = (("3.0", "1", "0"), ("3.4", "1", "0"), ("3.6", "1", "0"), ("3.6", "10", "0"),
                    ("3.7", "10", "0"), ("3.6", "1", "-0.1"), ("3.6", "10", "0.02"),
                    ("3.6", "1", "0.05"))


@comparison("nonaffine_softening")
def _nonaffine_softening() -> Comparison:
    from reference.tiling import HexTiling, moduli, tensors

    tiling = HexTiling(2, 2)  # 8 cells, 16 vertices: a supercell of the two-vertex honeycomb
    rows = []
    for s0v, rv, ev in NONAFFINE_STATES:
        with mpmath.workdps(DIGITS):
            s0, r, eps = mpmath.mpf(s0v), mpmath.mpf(rv), mpmath.mpf(ev)
            ell = ref.ground_state_size(s0, r, 6)
            size = float(ell * (1 + eps))
            # past eps* (compressed) the state is the tilted cell of the reference's search
            theta = (ref.minimise_over_tilt(eps, s0, r, ell, 6, mpmath.pi / 2)[0]
                     if eps < ref.critical_strain(s0, ell, 6) else 0)
        shape = [[1.0, float(mpmath.tan(theta))], [0.0, 1.0]]
        affine, relaxed = (moduli(c) for c in tensors(tiling, size, float(s0v), float(rv),
                                                      shape=shape))
        rows.append({"s0": s0v, "r": rv, "eps": ev, "B (both)": affine["B"],
                     "B change": f"{relaxed['B'] / affine['B'] - 1:.0e}",
                     "mu affine": affine["mu"], "mu relaxed": relaxed["mu"],
                     # the derived non-affine modulus, (1 - a)/2 (derive/physics/moduli.py)
                     "mu derived": (1 - size**2) / 2,
                     "ratio": f"{relaxed['mu'] / affine['mu']:.4f}",
                     "E affine": affine["E"], "E relaxed": relaxed["E"]})
    # the same at a 3 x 3 supercell (18 cells): a softer mode of longer period would show
    big = HexTiling(3, 3)
    largest = 0.0
    for row in rows[:2]:
        with mpmath.workdps(DIGITS):
            size = float(ref.ground_state_size(mpmath.mpf(row["s0"]), mpmath.mpf(row["r"]), 6))
        relaxed = moduli(tensors(big, size, float(row["s0"]), float(row["r"]))[1])
        largest = max(largest, abs(relaxed["mu"] / row["mu relaxed"] - 1))
    at_rest = [row for row in rows if row["eps"] == "0"]
    softer = all(row["mu relaxed"] < row["mu affine"] and row["E relaxed"] < row["E affine"]
                 for row in rows)
    ratios = sorted(float(row["ratio"]) for row in at_rest)
    derived_off = max(abs(row["mu relaxed"] - row["mu derived"]) / abs(row["mu affine"])
                      for row in rows)
    # the square and triangular tilings: one vertex per primitive cell, no internal mode
    from reference.tiling import SquareTiling, TriangleTiling

    others = 0.0
    for other, sides in ((SquareTiling(4, 4), 4), (TriangleTiling(4, 4), 3)):
        with mpmath.workdps(DIGITS):
            size = float(ref.ground_state_size(mpmath.mpf("3.6"), mpmath.mpf("1"), sides)
                         * mpmath.mpf("1.05"))
        affine_c, relaxed_c = tensors(other, size, 3.6, 1.0)
        others = max(others, float(abs(relaxed_c - affine_c).max() / abs(affine_c).max()))
    return Comparison(
        "Non-affine responses soften the shear and Young's moduli (incompatible regime)",
        "section II", paper.STATEMENT_NONAFFINE_SOFTER, sp.Integer(0), sp.Integer(0),
        agrees=softer,
        method="the ordered hexagonal tiling (reference/tiling.py, 8 cells, every vertex free): "
        "its elastic tensor about the regular state, affine and with the vertices relaxed "
        "(Schur complement of the vertices' Hessian, finite differences of the analytic "
        "forces)", evidence=rows, columns=tuple(rows[0]), kind="statement",
        notes=f"At rest (eps = 0) the relaxed shear modulus is {ratios[0]:.4f} to "
        f"{ratios[-1]:.4f} of the affine one (2/3 to the differences' accuracy) and Young's "
        "modulus falls with it; on the rigid branch the bulk modulus does not change "
        "(dilation moves no vertex off its affine place). Compressed past eps* (eps = -0.1, "
        "about the tilted cell, tension-free) the relaxation removes the perimeter's part of "
        "both: B = (3a - 1)/2 and mu = (1 - a)/2, the area terms alone. Dilated past eps* "
        "the internal relaxation takes more: at "
        f"s0 = 3.6, r = 1, eps = 0.05 the relaxed shear modulus is "
        f"{rows[-1]['mu relaxed']:.3g} against {rows[-1]['mu affine']:.3g} affine"
        f"{', the regular tiling unstable to shear' if rows[-1]['mu relaxed'] < 0 else ''}. "
        "An 18-cell supercell gives the same relaxed shear modulus "
        f"(relative difference {largest:.0e}): no softer mode of longer period. The affine "
        "tensor equals the mean-field cell's "
        "(tests/test_tiling.py), so the single cell overestimates the tissue's shear "
        "stiffness by 3/2 at rest. The relaxed moduli are derived in closed form "
        "(nonaffine_shear_modulus, _youngs_modulus, _poissons_ratio): relaxing the "
        "honeycomb's sublattice shift cancels the tension's second-order stiffness exactly "
        "(d^2P = G K^-1 G^T), leaving the shear modulus (1 - a)/2 of the area term, a the "
        "current cell area; the supercells agree with it to "
        f"{derived_off:.0e} of the affine modulus. The softening is the honeycomb's: the "
        "square and triangular tilings have one vertex per primitive cell and no internal "
        "mode, and relaxing every vertex of their 4 x 4 supercells leaves the affine tensor "
        "(s0 = 3.6, r = 1, eps = 0.05: relative change "
        f"{'below 1e-12' if others < 1e-12 else f'{others:.0e}'}), which is the "
        "mean-field square's and triangle's (tests/test_tiling.py).")
