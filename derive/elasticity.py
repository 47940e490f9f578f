"""Nonlinear elasticity of the cell: critical strain, Landau coefficients, exact minimisation
over the tilt, bulk modulus (paper: sections III and IV).

Everything here is evaluated at the ground-state size ell(s0, r; n) of :mod:`derive.energy`,
as in the paper. Derived facts the forms rest on:

* min over theta of p is p(theta = 0) = s0*(n) ell (1 + eps), for every n >= 3 and every
  orientation: p is convex in t = tan theta and dp/dt(0) = sum_alpha sin psi cos psi = 0.
  Hence the exact minimised energy is
  E_min = 1/2 (a - 1)^2 + r/2 max(s0* ell (1 + eps) - s0, 0)^2: the tilt takes up all
  perimeter tension where eps < eps* and none where eps > eps*.
* eps* = s0/(s0* ell) - 1 (alpha = 0); in the incompatible regime it is rewritten, by
  eliminating r with the ground-state cubic, as -2 (2 - u) d / (s0* D), u = 1 - ell,
  d = s0* - s0, D = r s0*^2 + 4 - 6u + 2u^2 > 0: no difference of nearly equal terms.
* the perimeter tension p0 - s0 = s0* ell (eps - eps*), which carries the cancellation near
  the transition into the single, exact subtraction eps - eps*.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from . import geometry, landau, scene
from .decide import vanishes
from .energy import SSTAR, energy_from, ground_state_cubic, ground_state_expr
from .forms import ConvexRoot, PositiveCubicRoot
from .registry import DEFAULT, Family, Variant, argument, quantity
from .symbols import STRETCH, U, ell, eps, n, phi, r, s0, strain, theta

#: n with closed forms for the Landau coefficients: the paper's, plus every n for which a
#: coefficient through theta^6 depends on the orientation (see landau.exceptional_sides).
LANDAU_SIDES = tuple(sorted(set(geometry.EXPLICIT_SIDES)
                            | {k for ks in landau.exceptional_sides().values() for k in ks}))

TENSION = sp.Symbol("Delta", real=True)  # p(theta = 0) - s0 while coefficients are formed
_D = sp.Symbol("d", positive=True)  # s0* - s0 while eps* is rewritten
_T = sp.Symbol("t", real=True)


def _sstar(sides: int | None) -> sp.Expr:
    expr = geometry.isoperimetric_quotient_expr()
    return expr if sides is None else sp.nsimplify(sp.simplify(expr.subs(n, sides)))


def _call(name: str, *args) -> sp.Expr:
    return sp.Function(name)(*args)


@cache
def critical_strain_incompatible() -> sp.Expr:
    """eps* in the incompatible regime, in terms of u = 1 - ell and d = s0* - s0 (SSTAR)."""
    cubic = ground_state_cubic()
    naive = ((s0 - SSTAR * ell) / (SSTAR * ell)).subs({ell: 1 - U, s0: SSTAR - _D})
    big_d = r * SSTAR**2 + 4 - 6 * U + 2 * U**2
    # the cubic, multiplied out: u D(u) = r s0* d; use it to remove r, then to restore d
    step = sp.factor(naive.subs(_D, U * big_d / (r * SSTAR)))
    stable = sp.factor(step * (r * SSTAR * _D) / (U * big_d))
    # check: the two forms agree on the cubic (polynomial remainder in u vanishes)
    h = sp.expand(sp.Poly(cubic["dE_dell"], ell).monic().as_expr().subs(
        {ell: 1 - U, s0: SSTAR - _D}))
    num = sp.numer(sp.together(naive - stable))
    assert sp.rem(sp.Poly(sp.expand(num), U), sp.Poly(h, U)).is_zero
    return stable


@cache
def critical_strain_expr(sides: int | None) -> sp.Expr:
    sstar = _sstar(sides)
    cubic = ground_state_cubic()
    u = PositiveCubicRoot(*(cubic[k].subs(SSTAR, sstar) for k in ("p", "q", "c")),
                          sp.Integer(1))
    stable = critical_strain_incompatible().subs({SSTAR: sstar, U: u, _D: sstar - s0})
    return sp.Piecewise(((s0 - sstar) / sstar, s0 >= sstar), (stable, True))


def _orientation(fixed: dict) -> sp.Expr | None:
    return geometry.MAIN_TEXT_PHI if fixed.get("phi") == DEFAULT else None


@cache
def energy_coefficients(sides: int | None, orientation: sp.Expr | None) -> dict[int, sp.Expr]:
    """e_m in E - E0 = sum_m e_m theta^m, in terms of the tension Delta = p0 - s0."""
    P = landau.perimeter_series(sides, orientation)
    assert sp.simplify(P[0] - _sstar(sides) * ell * STRETCH) == 0
    dp = sum(P[m] * theta**m for m in range(1, landau.ORDER + 1))
    e = sp.expand(r * TENSION * dp + r / 2 * dp**2)
    return {m: sp.factor(e.coeff(theta, m)) for m in range(1, landau.ORDER + 1)}


EPS_STAR = sp.Symbol("eps_star", real=True)  # eps* while a form is built


def _emit(pre: sp.Expr, sides: int | None) -> sp.Expr:
    """The emitted form: eps* and ell replaced by their evaluations, lambda = 1 + eps."""
    out = pre.subs(EPS_STAR, critical_strain_expr(sides)).subs(STRETCH, 1 + eps)
    return out.subs(ell, ground_state_expr(sides))


def _show(pre: sp.Expr, sides: int | None) -> sp.Expr:
    """The displayed form: ell as a symbol, eps* as a call, lambda = 1 + eps."""
    return pre.subs(EPS_STAR, _call("critical_strain", s0, r)).subs(STRETCH, 1 + eps)


def _tension_form(expr: sp.Expr, sides: int | None) -> sp.Expr:
    """Tension Delta = p0 - s0 written as s0* ell (eps - eps*): cancellation-free near eps*."""
    return expr.subs(TENSION, _sstar(sides) * ell * (eps - EPS_STAR))


def _emit_form(expr: sp.Expr, sides: int | None) -> sp.Expr:
    return _emit(_tension_form(expr, sides), sides)


def _display_form(expr: sp.Expr, sides: int | None) -> sp.Expr:
    return expr.subs(TENSION, _sstar(sides) * ell * STRETCH - s0).subs(STRETCH, 1 + eps)


LANDAU_SCALE = {2: 2, 4: 4, 6: 6, 3: 1, 5: 1}  # alpha/2, beta/4, gamma/6; odd as is

LANDAU_NAMES = {2: "landau_alpha", 4: "landau_beta", 6: "landau_gamma", 3: "landau_cubic_term",
                5: "landau_quintic_term"}


def _landau_specs() -> list[tuple[tuple, int | None]]:
    """(fixed, sides) of the variants the scene asks for, general form first."""
    specs: list[tuple[tuple, int | None]] = [((), None)] if scene.symbolic() else []
    for k in scene.sides(LANDAU_SIDES):
        if scene.orientation_wanted("free"):
            specs.append(((("n", k),), k))
        if scene.orientation_wanted("default"):
            specs.append(((("n", k), ("phi", DEFAULT)), k))
    return specs


def _general_excludes(max_order: int) -> tuple[int, ...]:
    """n for which the symbolic-n form is wrong (orientation harmonics through max_order)
    and no closed form is emitted: the general kernel must refuse them."""
    special = {k for m, ks in landau.exceptional_sides().items() if m <= max_order for k in ks}
    return tuple(sorted(special - set(scene.sides(LANDAU_SIDES))))


def _landau_variants(order: int) -> tuple[Variant, ...]:
    specs = _landau_specs()
    out = []
    for fixed, sides in specs:
        coeff = LANDAU_SCALE[order] * energy_coefficients(sides, _orientation(dict(fixed)))[order]
        out.append(Variant(_emit_form(coeff, sides), fixed,
                           display=_display_form(coeff, sides)))
    return tuple(out)


def _orientation_report(order: int) -> str:
    """Which n make the coefficient depend on phi, and where odd orders vanish (derived)."""
    sides = landau.exceptional_sides()[order]
    if order % 2:
        return (f"Odd order {order}: zero for every n except n in {sides}; for those it is "
                f"proportional to sin(k phi) harmonics (k the multiples of n up to {2 * order}),"
                " so it vanishes at phi = 0 and at the main-text orientation phi = pi/2, and "
                "not for a general orientation: there the Landau energy has an odd term.")
    if not sides:
        return f"Independent of the orientation phi for every n >= 3 at order {order}."
    return (f"Independent of the orientation phi except for n in {sides}, where harmonics "
            "cos(k phi) (k a multiple of n) enter; closed forms are emitted for those n with "
            "phi as an argument.")


def landau_args() -> tuple:
    return (argument("eps"), argument("s0"), argument("r"), argument("n", scene.default_side(6)),
            argument("phi", geometry.MAIN_TEXT_PHI, "main-text orientation"))


def _landau_family(order: int, description: str, paper_ref: str) -> Family:
    return Family(
        name=LANDAU_NAMES[order], topic="elasticity", args=landau_args(),
        variants=_landau_variants(order), description=description, paper_ref=paper_ref,
        general_excludes=_general_excludes(order),
        depends=("perimeter", "ground_state_size", "critical_strain"),
        notes=("Coefficient of the energy's expansion in theta itself (not tan theta), at "
               "the ground-state size ell(s0, r; n). " + _orientation_report(order)
               + " The general form (symbolic n) is used for every n without a closed form; "
               "it is exact for those n. Near eps* the tension p0 - s0 is evaluated as "
               "s0* ell (eps - eps*), so the coefficient keeps its relative accuracy."),
    )


@quantity("critical_strain", topic="elasticity", depends=("ground_state_size",))
def critical_strain() -> Family:
    variants = [Variant(critical_strain_expr(None),
                        display=s0 / (_call("isoperimetric_quotient", n) * ell) - 1)
                ] if scene.symbolic() else []
    variants += [Variant(critical_strain_expr(k), (("n", k),),
                         display=s0 / (_sstar(k) * ell) - 1) for k in scene.sides(LANDAU_SIDES)]
    return Family(
        name="critical_strain", topic="elasticity",
        args=(argument("s0"), argument("r"), argument("n", scene.default_side(6))),
        variants=tuple(variants),
        description="Critical strain eps*(s0, r; n) where alpha changes sign",
        paper_ref="eq. (11), eq:criticalstrain (for the hexagon; general n here)",
        depends=("ground_state_size",),
        notes=("eps* = s0/(s0*(n) ell) - 1 with ell the ground-state size: positive "
               "(dilation) in the compatible regime, where it is s0/s0* - 1 and independent "
               "of r; negative (compression) in the incompatible regime, where it depends on "
               "r through ell and tends to 0 as r grows. Evaluated without cancellation: see "
               "derive/elasticity.py. The same for every orientation phi. For n without a "
               "closed form, s0*(n) is computed at run time and its rounding adds an absolute "
               "error of about one ulp of 1 + eps*."),
    )


@quantity("critical_shape_index", topic="elasticity")
def critical_shape_index() -> Family:
    expr = geometry.isoperimetric_quotient_expr() * ell * (1 + eps)
    return Family(
        name="critical_shape_index", topic="elasticity",
        args=(argument("eps"), argument("ell", 1), argument("n", 6)),
        variants=(Variant(expr),),
        description="Effective critical shape index s0crit = s0*(n) ell (1 + eps), from alpha = 0",
        paper_ref="eq. (14), eq:curvedcriticalshape",
        depends=("isoperimetric_quotient",),
        notes="The target shape index at which alpha vanishes for a cell of size ell under "
        "strain eps; the paper sets ell = 1 (the default) for curved tissues.",
    )


@quantity("landau_alpha", topic="elasticity",
          depends=("perimeter", "ground_state_size", "critical_strain"))
def landau_alpha() -> Family:
    return _landau_family(2, "Landau coefficient alpha (theta^2 term alpha/2 theta^2)",
                          "eq. (10), eq:landauparameter")


@quantity("landau_beta", topic="elasticity",
          depends=("perimeter", "ground_state_size", "critical_strain"))
def landau_beta() -> Family:
    return _landau_family(4, "Landau coefficient beta (theta^4 term beta/4 theta^4)",
                          "section IV, beta (see ERRATA.md)")


@quantity("landau_gamma", topic="elasticity",
          depends=("perimeter", "ground_state_size", "critical_strain"))
def landau_gamma() -> Family:
    return _landau_family(6, "Landau coefficient gamma (theta^6 term gamma/6 theta^6)",
                          "section IV, the O(theta^6) remainder")


@quantity("landau_cubic_term", topic="elasticity",
          depends=("perimeter", "ground_state_size", "critical_strain"))
def landau_cubic_term() -> Family:
    return _landau_family(3, "Coefficient of theta^3 in the energy (odd order)",
                          "section IV (the paper's expansion has no odd terms)")


@quantity("landau_quintic_term", topic="elasticity",
          depends=("perimeter", "ground_state_size", "critical_strain"))
def landau_quintic_term() -> Family:
    return _landau_family(5, "Coefficient of theta^5 in the energy (odd order)",
                          "section IV (the paper's expansion has no odd terms)")


@quantity("landau_tilt", topic="elasticity", depends=("landau_alpha", "landau_beta"))
def landau_tilt() -> Family:
    variants = []
    for va in _landau_variants(2):
        sides = va.fixed_map.get("n")
        coeffs = energy_coefficients(sides, _orientation(va.fixed_map))
        a, b = (_tension_form(k * coeffs[m], sides) for k, m in ((2, 2), (4, 4)))
        pre = sp.Piecewise((0, eps >= EPS_STAR), (sp.sqrt(-a / b), b > 0), (sp.nan, True))
        expr = _emit(pre, sides)
        display = sp.Piecewise((0, sp.Symbol("alpha") >= 0),
                               (sp.sqrt(-sp.Symbol("alpha") / sp.Symbol("beta")), True))
        variants.append(Variant(expr, va.fixed, display))
    return Family(
        name="landau_tilt", topic="elasticity", args=landau_args(), variants=tuple(variants),
        general_excludes=_general_excludes(4),
        description="Tilt minimising the quartic Landau energy, theta = sqrt(-alpha/beta)",
        paper_ref="section IV, theta_min = +-sqrt(-alpha/beta)",
        depends=("landau_alpha", "landau_beta"),
        notes="The positive branch (-theta is equivalent). Zero for eps >= eps* (alpha >= 0). "
        "NaN where alpha < 0 but beta <= 0: the quartic truncation has no minimum there (for "
        "the hexagon beta changes sign at (1 + eps) s0* ell = (356/428) s0).",
    )


@cache
def _excess_identity_holds() -> bool:
    psi = sp.Symbol("psi", real=True)
    s, c = sp.sin(psi), sp.cos(psi)
    g2 = (c + _T * s) ** 2 + s**2
    return vanishes(sp.trigsimp(sp.expand(g2 - (1 + _T * s * c) ** 2 - _T**2 * s**4)))


def edge_excess(psi: sp.Expr, t: sp.Expr = _T) -> sp.Expr:
    """g - 1 - t sin psi cos psi for one unit edge, g = |F_theta nu|: non-negative, O(t^2).

    (g - 1 - tsc)(1 + tsc + g) = g^2 - (1 + tsc)^2 = t^2 s^4, so it equals t^2 s^4/(1+tsc+g)
    where 1 + tsc >= 0 and g - (1 + tsc) elsewhere; neither form subtracts nearly equal
    numbers. Summed over the edges the t sin psi cos psi terms add up to zero.
    """
    assert _excess_identity_holds()
    s, c = sp.sin(psi), sp.cos(psi)
    g = sp.sqrt((c + t * s) ** 2 + s**2)
    if s.is_number and s == 0:
        return sp.Integer(0)
    small = t**2 * s**4 / (1 + t * s * c + g)
    return sp.Piecewise((small, 1 + t * s * c >= 0), (g - 1 - t * s * c, True))


@cache
def minimising_tilt_expr(sides: int, orientation: sp.Expr | None) -> sp.Expr:
    orient = phi if orientation is None else orientation
    psis = [sp.simplify(geometry.edge_angle(a, sides, orient)) for a in range(sides)]
    assert vanishes(sp.expand(sp.expand_trig(sum(sp.sin(2 * p) for p in psis))))
    excess = sp.Add(*[edge_excess(p) for p in psis])
    # p(theta) = s0 <=> sum_alpha (g_alpha - 1) = n (eps* - eps)/(1 + eps)
    # (written so that SymPy does not distribute n over eps* - eps: that difference must be
    # formed first, exactly, or the target loses its relative accuracy near eps*)
    target = (critical_strain_expr(sides) - eps) * (sides / (1 + eps))
    curvature = sp.Add(*[sp.sin(p) ** 4 for p in psis]) / 2
    t_root = ConvexRoot(sp.Lambda(_T, excess), target,
                        sp.sqrt(sp.Max(target, 0) / curvature))
    return sp.atan(t_root)


@quantity("minimising_tilt", topic="elasticity", depends=("perimeter", "critical_strain"))
def minimising_tilt() -> Family:
    variants = []
    shown = sp.Piecewise((0, eps >= _call("critical_strain", s0, r)),
                         (sp.Symbol(r"\theta_{p = s_0}"), True))
    for fixed, k in _landau_specs():
        if k is not None:
            orient = _orientation(dict(fixed))
            variants.append(Variant(minimising_tilt_expr(k, orient), fixed, shown))
    return Family(
        name="minimising_tilt", topic="elasticity", args=landau_args(), variants=tuple(variants),
        description="Exact tilt minimising E(eps, theta): the root of p(eps, theta) = s0",
        paper_ref="eq. (6), eq:analyticalminimization",
        depends=("perimeter", "critical_strain"),
        notes="dE/dtheta = r (p - s0) dp/dtheta vanishes at theta = 0 (the minimum of p, for "
        "every n and phi) and where p = s0. For eps < eps* the minimiser is the positive root "
        "of p(theta) = s0 (-theta is the mirror image), found by Newton's method on the sum "
        "of the edges' excess lengths, a sum of non-negative terms; for eps >= eps* it is 0. "
        "Emitted for explicit n only.",
    )


def _branches(sides: int | None) -> tuple[sp.Expr, sp.Expr]:
    """E on the rigid (theta = 0) and floppy (p = s0) branches, lambda symbolic."""
    area = ell**2 * STRETCH**2
    rigid = energy_from(area, _sstar(sides) * ell * STRETCH)
    floppy = sp.Rational(1, 2) * (area - 1) ** 2
    return rigid, floppy


@cache
def minimised_energy_expr(sides: int | None) -> sp.Expr:
    sstar = _sstar(sides)
    floppy = sp.Rational(1, 2) * ((ell * (1 + eps)) ** 2 - 1) ** 2
    eps_star = EPS_STAR
    rigid = floppy + r / 2 * (sstar * ell * (eps - eps_star)) ** 2
    # the tension form agrees with the definition
    check = energy_from(ell**2 * (1 + eps) ** 2, sstar * ell * (1 + eps)) - floppy \
        - r / 2 * (sstar * ell * (eps - (s0 / (sstar * ell) - 1))) ** 2
    assert sp.simplify(check) == 0
    return sp.Piecewise((rigid, eps > eps_star), (floppy, True))


@cache
def bulk_modulus_branches(sides: int | None) -> tuple[sp.Expr, sp.Expr]:
    """(1/2 a_cell) d^2 E/d eps^2 on each branch, a_cell = ell^2 (the undeformed area)."""
    rigid, floppy = _branches(sides)
    out = []
    for branch in (rigid, floppy):
        second = sp.diff(branch.subs(STRETCH, 1 + eps), eps, 2)
        out.append(sp.simplify(second / (2 * ell**2)))
    return out[0], out[1]


@cache
def bulk_modulus_expr(sides: int | None, at: sp.Expr = eps) -> sp.Expr:
    rigid, floppy = bulk_modulus_branches(sides)
    return sp.Piecewise((rigid.subs(eps, at), at > EPS_STAR), (floppy.subs(eps, at), True))


def _per_sides(build) -> list[Variant]:
    """General and explicit-n variants of a form built with eps* and ell as symbols."""
    out = []
    general = [((), None)] if scene.symbolic() else []
    for fixed, sides in general + [((("n", k),), k) for k in scene.sides(LANDAU_SIDES)]:
        pre = build(sides)
        out.append(Variant(_emit(pre, sides), fixed, display=_show(pre, sides)))
    return out


def elastic_args() -> tuple:
    return (argument("eps"), argument("s0"), argument("r"), argument("n", scene.default_side(6)))


@quantity("minimised_energy", topic="elasticity",
          depends=("energy", "ground_state_size", "critical_strain"))
def minimised_energy() -> Family:
    return Family(
        name="minimised_energy", topic="elasticity", args=elastic_args(),
        variants=tuple(_per_sides(minimised_energy_expr)),
        description="Energy minimised over the tilt, E(eps) = min_theta E(eps, theta)",
        paper_ref="eq. (5)",
        depends=("energy", "ground_state_size", "critical_strain"),
        notes="Exact: 1/2 (a - 1)^2 + r/2 (s0* ell)^2 max(eps - eps*, 0)^2 at the ground-state "
        "size, for every n and orientation (the tilt removes all perimeter tension below "
        "eps* and none above).",
    )


@quantity("bulk_modulus", topic="elasticity",
          depends=("minimised_energy", "ground_state_size", "critical_strain"))
def bulk_modulus() -> Family:
    rigid, floppy = bulk_modulus_branches(None)
    return Family(
        name="bulk_modulus", topic="elasticity", args=elastic_args(),
        variants=tuple(_per_sides(bulk_modulus_expr)),
        description="Bulk modulus K(eps) = (1/2 a_cell) d^2/d eps^2 min_theta E, a_cell = ell^2",
        paper_ref="eq. (8), eq:Bulkmodulusmeanfield (a_cell: see ERRATA.md)",
        depends=("minimised_energy", "ground_state_size", "critical_strain"),
        notes=(f"Minimisation before differentiation. Rigid branch eps > eps*: "
               f"{sp.sstr(rigid.subs(STRETCH, 1 + eps))}; floppy branch eps <= eps*: "
               f"{sp.sstr(floppy.subs(STRETCH, 1 + eps))} (the value at eps* itself), with ell "
               "the ground-state size. The jump at eps* is r s0*(n)^2/2."),
    )


@quantity("bulk_modulus_jump", topic="elasticity", depends=("bulk_modulus",))
def bulk_modulus_jump() -> Family:
    def build(sides):
        rigid, floppy = bulk_modulus_branches(sides)
        return sp.simplify(rigid - floppy)

    return Family(
        name="bulk_modulus_jump", topic="elasticity",
        args=(argument("r"), argument("n", scene.default_side(6))),
        variants=tuple(_per_sides(build)),
        description="Jump of the bulk modulus at the critical strain, K(eps*+) - K(eps*-)",
        paper_ref="section III (the discontinuity of K)",
        depends=("bulk_modulus",),
        notes="Independent of s0 and of the cell size: the perimeter stiffness r s0*(n)^2/2 "
        "switched on (dilation, compatible regime) or off (compression, incompatible regime).",
    )


@quantity("bulk_modulus_asymmetry", topic="elasticity", depends=("bulk_modulus",))
def bulk_modulus_asymmetry() -> Family:
    def build(sides):
        # K = K_floppy + jump [eps > eps*] with a strain-independent jump, so the smooth
        # part of K(+x) - K(-x) is formed symbolically (12 ell^2 x): no cancellation at small x
        rigid, floppy = bulk_modulus_branches(sides)
        jump = sp.simplify(rigid - floppy)
        assert eps not in jump.free_symbols and STRETCH not in jump.free_symbols
        smooth = sp.factor(sp.expand(floppy.subs(eps, strain) - floppy.subs(eps, -strain)))
        step = sp.Piecewise((1, strain > EPS_STAR), (0, True)) \
            - sp.Piecewise((1, -strain > EPS_STAR), (0, True))
        return smooth + jump * step

    return Family(
        name="bulk_modulus_asymmetry", topic="elasticity",
        args=(argument("strain"), argument("s0"), argument("r"),
              argument("n", scene.default_side(6))),
        variants=tuple(_per_sides(build)),
        description="Dilation-compression asymmetry Delta K = K(+|eps|) - K(-|eps|)",
        paper_ref="section III, Fig. 2 C",
        depends=("bulk_modulus",),
        notes="Sum of the smooth part 12 ell^2 |eps| and the jump r s0*^2/2 when eps* lies "
        "between -|eps| and +|eps|.",
    )


@cache
def landau_bulk_modulus_expr(sides: int | None, orientation: sp.Expr | None) -> sp.Expr:
    """K from the quartic Landau energy: min_theta (E0 + alpha/2 theta^2 + beta/4 theta^4)
    = E0 - alpha^2/(4 beta) below eps*, E0 above; differentiated twice in eps."""
    coeffs = energy_coefficients(sides, orientation)
    sstar = _sstar(sides)
    rigid, _ = _branches(sides)
    alpha, beta = 2 * coeffs[2], 4 * coeffs[4]
    landau_e = rigid - alpha**2 / (4 * beta)
    # as a function of lambda with the tension written out, then differentiated
    explicit = landau_e.subs(TENSION, sstar * ell * STRETCH - s0)
    second = sp.diff(explicit, STRETCH, 2) / (2 * ell**2)  # d/d eps = d/d lambda
    # back to the tension form (s0 = s0* ell lambda - Delta) for a stable evaluation
    second = second.subs(s0, sstar * ell * STRETCH - TENSION)
    k_rigid, _ = bulk_modulus_branches(sides)
    pre = sp.Piecewise((k_rigid, eps >= EPS_STAR), (_tension_form(second, sides), True))
    return _emit(pre, sides)


@quantity("landau_bulk_modulus", topic="elasticity",
          depends=("landau_alpha", "landau_beta", "bulk_modulus"))
def landau_bulk_modulus() -> Family:
    a, b, e0 = sp.Symbol("alpha"), sp.Symbol("beta"), sp.Symbol("E_0")
    display = sp.Piecewise(
        (sp.Derivative(e0, eps, 2) / (2 * ell**2), eps >= _call("critical_strain", s0, r)),
        (sp.Derivative(e0 - a**2 / (4 * b), eps, 2) / (2 * ell**2), True))
    variants = [Variant(landau_bulk_modulus_expr(sides, _orientation(dict(fixed))), fixed,
                        display) for fixed, sides in _landau_specs()]
    return Family(
        name="landau_bulk_modulus", topic="elasticity", args=landau_args(),
        variants=tuple(variants),
        description="Bulk modulus of the quartic Landau energy (the approximation to K)",
        general_excludes=_general_excludes(4),
        paper_ref="section IV, the Landau route to K",
        depends=("landau_alpha", "landau_beta", "bulk_modulus"),
        notes="(1/2 a_cell) d^2/d eps^2 of E0 - alpha^2/(4 beta) below eps* and of E0 above; "
        "equal to the exact K at eps* from below and differing from it by O(eps* - eps) "
        "further away (tests/test_elasticity.py measures the rate). Meaningless where "
        "beta <= 0.",
    )
