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
#: (n, s0, r, strain: above eps* by this much, or "eps = x"): at rest, dilated (auxetic with a
#: stiff perimeter), a pentagon, and the floppy branch
STATES = ((6, "3.6", "1", "eps = 0"), (6, "3.6", "1", "+0.05"), (6, "3.6", "10", "+0.5"),
          (6, "3.6", "10", "+1.0"), (6, "3.9", "100", "+1.0"), (5, "3.6", "10", "+1.0"),
          (6, "3.6", "1", "eps = -0.1"), (6, "3.9", "1", "eps = 0"))


@cache
def _rigid_moduli(sides: int):
    """(K, mu) of the derived stress-response tensor on the rigid branch (unit size), as an
    mpmath function of (ell, lambda, r, eps, eps*); checked to be exactly the forms the notes
    state, a + r s0* (s0* - D)/4 and 3 r D s0*/8 with D = s0* (eps - eps*)/lambda."""
    c = moduli.rigid_tensor(sides, MAIN_TEXT_PHI)[0]
    bulk, shear = moduli._isotropic((c,)), moduli._pure_shear((c,))
    a, sstar = ell**2 * STRETCH**2, moduli.sstar(sides)
    tension = sstar * (eps - EPS_STAR) / STRETCH
    stated = (a + r * sstar * (sstar - tension) / 4, 3 * r * tension * sstar / 8)
    if any(sp.simplify(x - y) != 0 for x, y in zip((bulk, shear), stated, strict=True)):
        raise ArithmeticError("the rigid branch's moduli are not in the stated form")
    return sp.lambdify((ell, STRETCH, r, eps, EPS_STAR), (bulk, shear), "mpmath")


def _row(sides: int, s0v: str, rv: str, where: str) -> dict:
    s0, rr = mpmath.mpf(s0v), mpmath.mpf(rv)
    size = ref.ground_state_size(s0, rr, sides)
    star = ref.critical_strain(s0, size, sides)
    eps_ = mpmath.mpf(where.split("=")[1]) if "=" in where else star + mpmath.mpf(where)
    area = (size * (1 + eps_)) ** 2
    measured = ref.stress_moduli(eps_, s0, rr, sides, mpmath.pi / 2, alphas=())
    rigid = eps_ >= star
    if rigid:  # the derived K and mu at the vertex-built state
        bulk, shear = _rigid_moduli(sides)(size, 1 + eps_, rr, eps_, star)
    return {"n": sides, "s0": s0v, "r": rv, "eps": mpmath.nstr(eps_, 4),
            "branch": "rigid" if rigid else "floppy", "a": mpmath.nstr(area, 4),
            "K (derived)": mpmath.nstr(bulk, 4) if rigid else "-",
            "mu - K (derived)": mpmath.nstr(shear - bulk, 4) if rigid else "-",
            "mu_min (vertex-built)": mpmath.nstr(measured["shear_principal"][0], 4),
            "nu (vertex-built)": mpmath.nstr(measured["poisson"], 6)}


@comparison("negative_poissons_ratio")
def _negative_poissons_ratio() -> Comparison:
    with mpmath.workdps(DIGITS):
        rows = [_row(*state) for state in STATES]
    rigid_signs = all((mpmath.mpf(row["mu - K (derived)"]) > 0)
                      == (mpmath.mpf(row["nu (vertex-built)"]) < 0)
                      for row in rows if row["branch"] == "rigid")
    auxetic = [row for row in rows if mpmath.mpf(row["nu (vertex-built)"]) < 0]
    return Comparison(
        "Where Poisson's ratio is negative", "not stated (the abstract's finite elasticity)",
        "(the paper gives no Poisson's ratio)", sp.Integer(0), sp.Integer(0),
        agrees=rigid_signs and bool(auxetic), method="derived closed forms of the rigid "
        "branch's stress-response moduli; Poisson's ratio of the vertex-built cell's stress "
        "response (its virial stress differentiated) at 40 digits",
        evidence=rows, columns=tuple(rows[0]), kind="finding",
        verdict="Auxetic only when strongly dilated with a stiff perimeter: on the rigid "
        "branch nu < 0 exactly where mu > K, that is r s0* (5 D/8 - s0*/4) > a, which needs "
        "the tension per size D > 2 s0*/5 ((eps - eps*)/(1 + eps) > 2/5). The rigid branch "
        "is stable throughout (K > 0 since D < s0*, and mu > 0 under tension), so nu stays in "
        "(-1, 1). The vertex-built cells' signs agree with the derived mu - K in every rigid "
        f"row ({len(auxetic)} auxetic). On the floppy branch the tilted cell has a pure shear "
        "of zero cost: Young's modulus along x is 0 and nu = 1.",
        notes=("On the rigid branch the stress-response tensor of the pentagon and the "
               "hexagon is isotropic, with K = a + r s0* (s0* - D)/4 and mu = 3 r D s0*/8 "
               "(derived from the tensor and checked to be exact for n = 5 and 6), D = s0* "
               "(eps - eps*)/(1 + eps) < s0* the tension per size, a the current area. The "
               "relaxed honeycomb (nonaffine_poissons_ratio) has mu = r D s0*/4 and the same "
               "K: negative nu for r s0* (2 D - s0*)/4 > a. Counted with the energy Hessian "
               "in the linear strain instead (pre-stress times the linear shear's area change "
               "taken for stiffness), Poisson's ratio came out negative for compressed cells "
               "with a soft perimeter (a < 1/2) and below -1 where that Hessian's bulk "
               "stiffness was negative: neither is a property of the measured moduli."))
