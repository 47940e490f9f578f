"""Results beyond the paper's statements, derived and checked like the errata: where the
paper is silent on something its abstract's "finite elasticity" implies. Each is a derived
closed form (derive.physics) with evidence from the cell built vertex by vertex
(reference.polygon), which shares no code with it."""

from __future__ import annotations

from functools import cache

import mpmath
import sympy as sp

from reference import polygon as ref

from ..core.symbols import STRETCH, ell, eps, r
from ..physics import moduli
from ..physics.geometry import MAIN_TEXT_PHI
from ..physics.transition import EPS_STAR
from .compare import Comparison, comparison

DIGITS = 40
#: (n, s0, r, strain: above eps* by this much, or "eps = x" on the floppy branch)
STATES = ((6, "2.0", "0.01", "+0.01"), (6, "2.0", "0.01", "+0.06"), (6, "2.0", "0.01", "eps = 0"),
          (6, "3.6", "1", "+0.05"), (5, "2.0", "0.01", "+0.06"), (6, "3.0", "0.1", "eps = -0.4"),
          (6, "3.9", "0.1", "eps = -0.4"), (6, "3.9", "1", "eps = -0.1"))


@cache
def _rigid_moduli(sides: int):
    """(B, mu) of the derived affine tensor on the rigid branch (unit size), as an mpmath
    function of (ell, lambda, r, eps, eps*); checked to be exactly the forms the notes state,
    (3a - 1)/2 + r s0*^2/4 and (1 - a)/2 + r D s0*/8 with D = s0* (eps - eps*)/lambda."""
    c = moduli.rigid_tensor(sides, MAIN_TEXT_PHI)[0]
    bulk, shear = moduli._isotropic((c,)), moduli._pure_shear((c,))
    a, sstar = ell**2 * STRETCH**2, moduli.sstar(sides)
    tension = sstar * (eps - EPS_STAR) / STRETCH
    stated = ((3 * a - 1) / 2 + r * sstar**2 / 4, (1 - a) / 2 + r * tension * sstar / 8)
    if any(sp.simplify(x - y) != 0 for x, y in zip((bulk, shear), stated, strict=True)):
        raise ArithmeticError("the rigid branch's moduli are not in the stated form")
    return sp.lambdify((ell, STRETCH, r, eps, EPS_STAR), (bulk, shear), "mpmath")


def _row(sides: int, s0v: str, rv: str, where: str) -> dict:
    s0, rr = mpmath.mpf(s0v), mpmath.mpf(rv)
    size = ref.ground_state_size(s0, rr, sides)
    star = ref.critical_strain(s0, size, sides)
    eps_ = mpmath.mpf(where.split("=")[1]) if "=" in where else star + mpmath.mpf(where)
    area = (size * (1 + eps_)) ** 2
    c, _, _ = ref.incremental_moduli(eps_, s0, rr, sides, mpmath.pi / 2)
    nu = ref.voigt_moduli(c)["nu"]
    rigid = eps_ >= star
    if rigid:  # the derived B and mu at the vertex-built state
        bulk, shear = _rigid_moduli(sides)(size, 1 + eps_, rr, eps_, star)
    return {"n": sides, "s0": s0v, "r": rv, "eps": mpmath.nstr(eps_, 4),
            "branch": "rigid" if rigid else "floppy", "a": mpmath.nstr(area, 4),
            "B (derived)": mpmath.nstr(bulk, 4) if rigid else "-",
            "mu - B (derived)": mpmath.nstr(shear - bulk, 4) if rigid else "-",
            "nu (vertex-built)": mpmath.nstr(nu, 6)}


@comparison("negative_poissons_ratio")
def _negative_poissons_ratio() -> Comparison:
    with mpmath.workdps(DIGITS):
        rows = [_row(*state) for state in STATES]
    rigid_signs = all((mpmath.mpf(row["mu - B (derived)"]) > 0)
                      == (mpmath.mpf(row["nu (vertex-built)"]) < 0)
                      for row in rows if row["branch"] == "rigid")
    return Comparison(
        "Where Poisson's ratio is negative", "not stated (the abstract's finite elasticity)",
        "(the paper gives no Poisson's ratio)", sp.Integer(0), sp.Integer(0),
        agrees=rigid_signs, method="derived closed forms of the rigid branch; Poisson's ratio "
        "of the vertex-built cell's tensor at 40 digits", evidence=rows, columns=tuple(rows[0]),
        kind="finding",
        verdict="Auxetic only when strongly compressed with a soft perimeter: on the rigid "
        "branch nu < 0 exactly where mu > B, which needs a < 1/2, and the tensor stays stable "
        "(B > 0, so nu > -1) only above a = 1/3 - r s0*^2/6: a window of areas between about "
        "a third and a half of the target, open for r < 4/s0*^2 (0.29 for the hexagon) and "
        "reached on the rigid branch (a >= (s0/s0*)^2 there) only for s0 < s0*/sqrt(2). "
        "The vertex-built cells' signs agree with the derived mu - B in every rigid row "
        "(the first, with B < 0, is past the window: nu < -1).",
        notes=("On the rigid branch the tensor of the pentagon and the hexagon is isotropic, "
               "with B = (3a - 1)/2 + r s0*^2/4 and mu = (1 - a)/2 + r D s0*/8 (derived from the"
               " tensor and checked to be exact for n = 5 and 6), D = s0* (eps - eps*)/(1 + eps)"
               " < s0* the tension per size, a the current area. So mu - B = 1 - 2a + (r "
               "s0*/8)(D - 2 s0*) < 1 - 2a: nu = (B - mu)/(B + mu) is negative only for a < 1/2 "
               "and r < 8 (1 - 2a)/(s0* (2 s0* - D)). The relaxed honeycomb "
               "(nonaffine_poissons_ratio) has mu = (1 - a)/2: negative for a < 1/2 - r s0*^2/8 "
               "(and B > 0 as before). On the floppy branch (tilted, anisotropic; nu of uniaxial"
               " stress along x) a scan of the emitted poissons_ratio over s0 in [3, 4.4], r = "
               "0.1 to 100 finds nu < 0, where the softest shear and Young's moduli are "
               "positive, only at eps <= -0.35 with r <= 1 (tests/test_moduli.py); near the "
               "transition nu is close to 1, the two-dimensional bound (the area term "
               "dominates). Dilated floppy cells (a > 1) have a negative softest shear modulus, "
               "where nu has poles and is no material constant."))
