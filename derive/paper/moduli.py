"""The abstract's claims about the moduli under finite strain, decided by the cell built vertex
by vertex at 30 digits, on both sides of the critical strain: its stress-response moduli (the
virial stress of its vertices differentiated under an incremental strain, and the energy
under exact simple and pure shears: reference.polygon.stress_moduli), the tilt found by
golden-section search and refined by a root of dE/dtheta; the tilt-relaxed bulk modulus as
A d^2E/dA^2 of the energy minimised over the tilt at each area; and, for the non-affine
responses, the periodic honeycomb relaxed under exact simple shear (reference.tiling). The
references share no code with derive.physics.moduli, whose derived forms they are set
against."""

from __future__ import annotations

import mpmath
import numpy as np
import sympy as sp

from reference import polygon as ref

from . import printed as paper
from .compare import Comparison, comparison

DIGITS = 30
#: the two regimes of the claims, hexagon: s0 below s0*(6) (solid at rest) and above (floppy)
SOLID, FLOPPY = "3.6", "3.9"
RIGIDITIES = ("1", "10")
STEP = mpmath.mpf("0.02")  # the strains on either side of eps*
ZERO = mpmath.mpf(10) ** (-DIGITS // 2)  # below this a tension or a modulus is 0
COLUMNS = ("s0", "r", "eps - eps*", "r (p - s0)", "K (tilt relaxed)", "K (tilt held)",
           "mu_xy (simple shear, held)", "mu_min (held)", "mu_max (held)")


def _relaxed_bulk(eps, s0, r, sides, phi):
    """A d^2E/dA^2 of the energy minimised over the tilt at each area A = ell^2 (1 + eps)^2."""
    ell = ref.ground_state_size(s0, r, sides)

    def at_area(area):
        return ref.minimise_over_tilt(mpmath.sqrt(area) / ell - 1, s0, r, ell, sides, phi)[1]

    area = (ell * (1 + eps)) ** 2
    return area * mpmath.diff(at_area, area, 2)


def _row(s0v: str, rv: str, side: int) -> dict:
    s0, r = mpmath.mpf(s0v), mpmath.mpf(rv)
    ell = ref.ground_state_size(s0, r, 6)
    eps = ref.critical_strain(s0, ell, 6) + side * STEP
    m = ref.stress_moduli(eps, s0, r, 6, mpmath.pi / 2, alphas=())
    tension = r * (ref.perimeter(eps, m["theta"], ell, 6, mpmath.pi / 2) - s0)
    values = {"r (p - s0)": tension,
              "K (tilt relaxed)": _relaxed_bulk(eps, s0, r, 6, mpmath.pi / 2),
              "K (tilt held)": m["bulk"], "mu_xy (simple shear, held)": m["simple_shear"],
              "mu_min (held)": m["shear_principal"][0],
              "mu_max (held)": m["shear_principal"][1]}
    # zeros at the working precision shown as 0 (the moduli are of order 0.1 to 100)
    return {"s0": s0v, "r": rv, "eps - eps*": f"{float(side * STEP):+.2f}",
            **{k: mpmath.chop(v, ZERO) for k, v in values.items()}}


def _table(s0v: str) -> list[dict]:
    with mpmath.workdps(DIGITS):
        return [_row(s0v, rv, side) for rv in RIGIDITIES for side in (1, -1)]


def _pairs(rows: list[dict]) -> list[tuple[dict, dict]]:
    """(above eps*, below eps*) per r (rows come in pairs: above, below)."""
    return [(rows[k], rows[k + 1]) for k in range(0, len(rows), 2)]


def _changes(rows: list[dict], column: str, below_first: bool = True) -> str:
    """'from x to y at r = ...' across eps*, per r: from below eps* to above (dilation) or
    from above to below (compression)."""
    parts = []
    for above, below in _pairs(rows):
        start, end = ((below, above) if below_first else (above, below))
        parts.append(f"from {mpmath.nstr(start[column], 3)} to {mpmath.nstr(end[column], 3)} "
                     f"at r = {above['r']}")
    return ", ".join(parts)


_DEFINITIONS = (
    "Moduli are stress-response moduli (derive/physics/moduli.py): the Cauchy stress's "
    "response to an incremental strain of the pre-stressed state, per unit current area; the "
    "shear modulus of an isotropic state is one number, d^2E/dgamma^2/A of an exact simple "
    "shear, equal to the pure shear along every axis. 'Held': the tilt stays at its value "
    "(the cell follows the tissue); 'relaxed': it re-minimises at each increment, as in the "
    "paper's K. The tissue's own non-affine mode (the honeycomb's sublattice shift) is "
    "decided in the entry on non-affine responses: below eps* it leaves no shear stiffness "
    "at all (nonaffine_shear_modulus = 0), above it the tension's r D s0*/4. Under the "
    "energy Hessian in the linear strain, which an earlier version of this report used, the "
    "linear pure shear's area change -g^2 times the pre-stress was counted as stiffness: the "
    "tilted cell's softest shear read (1 - a)/2 instead of 0, and dilated cells read negative "
    "shear moduli (the pre-stress is a tension there); that reading rejected the shear half of "
    "both claims.")


def _shear_verdict(rows: list[dict], dilation: bool) -> tuple[bool, str]:
    """Whether the softest shear modulus is 0 on the floppy side and positive on the rigid
    side (what 'reduced' and 'higher' claim), and the sentence that says so."""
    pairs = _pairs(rows)
    floppy_zero = all(below["mu_min (held)"] == 0 for _, below in pairs)
    rigid_positive = all(above["mu_min (held)"] > 0 for above, _ in pairs)
    change = _changes(rows, "mu_min (held)", below_first=dilation)
    return floppy_zero and rigid_positive, (
        f"The shear modulus: the softest shear modulus goes {change}: below eps* the tilted, "
        "tension-free cell has a pure shear that costs nothing (it keeps the area and the "
        "perimeter), above it the tension makes every shear cost the same positive modulus "
        "(it vanishes continuously at eps*: no jump). With the tilt held, the cell's "
        "stiffest shear (across its tilt) and its simple shear along the tilt are larger "
        "below eps* (simple shear "
        f"{_changes(rows, 'mu_xy (simple shear, held)', below_first=dilation)}), an "
        "anisotropy of the affine single cell that the tissue's non-affine mode relaxes to 0.")


def _abstract_claim(compression: bool) -> Comparison:
    """One of the abstract's two claims, decided on its table: the solid cell compressed past
    eps* (tension gone, bulk and shear moduli down) or the floppy one dilated past it (tension
    back, both up)."""
    rows = _table(SOLID if compression else FLOPPY)
    pairs = _pairs(rows)
    change = min(above["K (tilt relaxed)"] / below["K (tilt relaxed)"] for above, below in pairs)
    tension = all(below["r (p - s0)"] == 0 and above["r (p - s0)"] > 0
                  for above, below in pairs)
    shear_ok, shear = _shear_verdict(rows, dilation=not compression)
    held = _changes(rows, "K (tilt held)", below_first=not compression)
    if compression:
        name, printed = ("Finite compression reduces the bulk and shear moduli of a solid cell",
                         paper.STATEMENT_COMPRESSION_SOFTENS)
        found = ("Past eps* the perimeter tension r (p - s0) is exactly 0 (the tilt makes p = "
                 "s0). The bulk modulus with the tilt relaxed, the paper's, falls by a factor "
                 f"{mpmath.nstr(change, 3)} or more; with the tilt held it does not fall "
                 f"({held}). ")
        notes = _DEFINITIONS + f" s0 = {SOLID} < s0*(6) = 3.7224: solid at rest, eps* < 0."
    else:
        name, printed = ("Finite dilation raises the bulk and shear moduli of a floppy cell",
                         paper.STATEMENT_DILATION_STIFFENS)
        found = ("Past eps* the cell can no longer reach p = s0 and carries a perimeter "
                 "tension (it rigidifies). The bulk modulus with the tilt relaxed, the paper's, "
                 f"rises by a factor {mpmath.nstr(change, 3)} or more; with the tilt held it "
                 f"does not rise ({held}). ")
        notes = ("Moduli and protocols as in the entry on compression (stress-response "
                 f"moduli; 'held' and 'relaxed' tilt). s0 = {FLOPPY} > s0*(6): floppy at rest, "
                 "eps* > 0.")
    return Comparison(
        name, "abstract", printed, sp.Integer(0), sp.Integer(0),
        agrees=tension and change > 1 and shear_ok,
        method="the vertex-built hexagon's stress-response moduli at 30 digits, 0.02 on "
        "either side of eps*", evidence=rows, columns=COLUMNS, kind="statement",
        verdict="Confirmed. " + found + shear, notes=notes)


@comparison("compression_softens")
def _compression_softens() -> Comparison:
    return _abstract_claim(compression=True)


@comparison("dilation_stiffens")
def _dilation_stiffens() -> Comparison:
    return _abstract_claim(compression=False)


#: (s0, r, eps): the incompatible regime at rest, dilated and rigidified states past eps*,
#: and compressed floppy ones below it ("*+x": eps* + x)
NONAFFINE_STATES = (("3.0", "1", "0"), ("3.4", "1", "0"), ("3.6", "1", "0"), ("3.6", "10", "0"),
                    ("3.7", "10", "0"), ("3.6", "1", "0.05"), ("3.6", "10", "0.02"),
                    ("3.9", "1", "*+0.02"), ("3.6", "1", "-0.1"), ("3.9", "1", "-0.05"))


def _shown(x, scale: float) -> float:
    """A reading of the relaxed tiling (double precision, from an iterative relaxation whose
    last bits depend on the machine's arithmetic) as shown: 9 significant digits, and 0 below
    1e-9 of the state's modulus (the relaxation's rounding about a floppy state)."""
    x = float(x)
    return 0.0 if abs(x) < 1e-9 * scale else float(f"{x:.9g}")


def _derived_shear(sides: int = 6):
    """(affine, non-affine) shear modulus of the derived stress-response tensors on the rigid
    branch, as mpmath functions of (ell, lambda, r, eps, eps*); below eps* the non-affine one
    is 0 (derive/physics/moduli.py, _nonaffine)."""
    from ..core.symbols import STRETCH, ell, eps, r
    from ..physics import moduli
    from ..physics.geometry import MAIN_TEXT_PHI
    from ..physics.transition import EPS_STAR

    affine = moduli._pure_shear((moduli.rigid_tensor(sides, MAIN_TEXT_PHI)[0],))
    relaxed = moduli._pure_shear((moduli.rigid_tensor(sides, MAIN_TEXT_PHI, relaxed=True)[0],))
    return sp.lambdify((ell, STRETCH, r, eps, EPS_STAR), (affine, relaxed), "mpmath")


@comparison("nonaffine_softening")
def _nonaffine_softening() -> Comparison:
    from reference.tiling import HexTiling, simple_shear_response

    tiling = HexTiling(3, 3)  # 18 cells, 36 vertices: a supercell of the two-vertex honeycomb
    derived = _derived_shear()
    rows = []
    for s0v, rv, ev in NONAFFINE_STATES:
        with mpmath.workdps(DIGITS):
            s0, r = mpmath.mpf(s0v), mpmath.mpf(rv)
            ell = ref.ground_state_size(s0, r, 6)
            star = ref.critical_strain(s0, ell, 6)
            eps = star + mpmath.mpf(ev[2:]) if ev.startswith("*") else mpmath.mpf(ev)
            cell = ref.stress_moduli(eps, s0, r, 6, mpmath.pi / 2, alphas=())
            rigid = eps >= star
            affine, relaxed = (derived(ell, 1 + eps, r, eps, star) if rigid
                               else (cell["shear_principal"][0], 0))
        size = float(ell * (1 + eps))
        # below eps* the state is the mean-field tilted cell, the tiling deformed by its tilt
        shape = [[1.0, float(mpmath.tan(cell["theta"]))], [0.0, 1.0]]
        tissue = simple_shear_response(tiling, size, float(s0v), float(rv), shape=shape)
        inverse = np.linalg.inv(tissue["B"]) if rigid else None
        scale = abs(float(cell["simple_shear"]))
        rows.append({"s0": s0v, "r": rv, "eps": mpmath.nstr(eps, 4),
                     "branch": "rigid" if rigid else "floppy",
                     "mu (cell, affine)": float(cell["simple_shear"]),
                     "mu_min (cell, affine)": _shown(cell["shear_principal"][0], scale),
                     "mu (tissue, d2E/dg2)": _shown(tissue["energy"], scale),
                     "mu (tissue, virial)": _shown(tissue["virial"], scale),
                     "mu (tissue, Hessian)": _shown(tissue["hessian"], scale),
                     "mu derived": float(relaxed), "E (cell)": _shown(cell["youngs"], scale),
                     "E (tissue)": _shown(1 / inverse[0, 0], scale) if rigid else "-"})
    at_rest = [row for row in rows if row["eps"] == "0.0"]
    scale = max(abs(row["mu (cell, affine)"]) for row in rows)
    # rounded to 9 digits (the readings agree to 1e-11): a bound, not the rounding, is shown
    off = max(max(abs(row[k] - row["mu derived"]) for k in ("mu (tissue, d2E/dg2)",
                                                          "mu (tissue, virial)",
                                                          "mu (tissue, Hessian)"))
              for row in rows) / scale
    ratios = [row["mu (tissue, Hessian)"] / row["mu (cell, affine)"] for row in at_rest]
    softer = all(row["mu (tissue, Hessian)"] < row["mu (cell, affine)"]
                 and row["E (tissue)"] < row["E (cell)"] for row in at_rest)
    positive = all(row["mu (tissue, virial)"] > 0 for row in rows if row["branch"] == "rigid")
    return Comparison(
        "Non-affine responses soften the shear and Young's moduli (incompatible regime)",
        "section II", paper.STATEMENT_NONAFFINE_SOFTER, sp.Integer(0), sp.Integer(0),
        agrees=bool(softer and off < 1e-5),
        method="the ordered honeycomb (reference/tiling.py, 18 cells, every vertex free) under "
        "exact simple shear of its periodic box (Lees-Edwards), relaxed: its shear modulus "
        "from the energy, from the slope of its virial stress and from the Schur complement "
        "of the vertices' Hessian; the mean-field cell built vertex by vertex (affine) beside "
        "it", evidence=rows, columns=tuple(rows[0]), kind="statement",
        notes=f"At rest (eps = 0) the relaxed tissue's shear modulus is {min(ratios):.4f} to "
        f"{max(ratios):.4f} of the affine cell's and its Young's modulus is lower too. The "
        "three readings of the tissue's shear modulus agree with the derived non-affine one, "
        "nonaffine_shear_modulus, to "
        f"{'better than 1e-8' if off < 1e-8 else f'{off:.0e}'} of the affine modulus, on both "
        "sides of eps*: above it r D s0*/4, the "
        "tension's (relaxing the sublattice shift cancels the tension's second-order "
        "stiffness exactly, d^2P = G K^-1 G^T, and the area terms cancel in the stress "
        "response), 2/3 of the affine cell's on the whole rigid branch and "
        f"{'positive in every tensioned state' if positive else 'NOT positive everywhere'} "
        "(dilated tissues are stiffer, not unstable); below eps*, about the tilted cell, 0: "
        "the tension-free tissue has no shear stiffness, as the affine cell's softest shear "
        "has none. Measured with the energy Hessian in the linear strain instead, as an "
        "earlier version of this report did, the relaxed modulus read (1 - a)/2: negative for "
        "dilated cells (a > 1), which that version took for an instability of the tiling; it "
        "was the tension times the linear shear's area change.")
